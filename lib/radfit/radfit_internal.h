/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Private interface of the radfit module: the layout of a fitted (or given)
 * radiation model, polynomial helpers (roots by LAPACK eigenvalues of a
 * balanced companion matrix, products of root factors, complex Horner) and
 * the model constructor shared by gw_radfit_from_tf and gw_radfit_identify.
 * Polynomials are stored in ASCENDING powers internally (c[0] = constant);
 * the public API uses descending powers.
 */
#ifndef GW_RADFIT_INTERNAL_H
#define GW_RADFIT_INTERNAL_H

#include <complex.h>
#include <stddef.h>
#include <gyrowec/radfit.h>
#include "common/error_private.h"
#include "common/gw_internal.h"
#include <math.h>

/* n / d, the same bits as C's complex division (libgcc's __divdc3: Smith's
   method, the power-of-two scalings it applies being exact) inline on the
   range where no scaling can change a bit: |Re n|, |Im n| zero or in
   [2^-300, 2^300], max(|Re d|, |Im d|) in [2^-300, 2^300] and the ratio of
   the smaller to the larger above 2^-300; elsewhere C's division itself.
   (The radiation models' pole sums divide millions of times per fit.)
   "The same bits" holds against GCC with libgcc; under clang (compiler-rt)
   or -fcx-limited-range C's own division is another algorithm, and the two
   agree to rounding only. */
static inline double complex gwi_cdiv(double complex n, double complex d)
{
    const double lo = 0x1p-300, hi = 0x1p300;
    double a = creal(n), b = cimag(n), c = creal(d), e = cimag(d);
    double fa = fabs(a), fb = fabs(b), fc = fabs(c), fe = fabs(e);
    if (!((fa == 0.0 || (fa >= lo && fa <= hi)) && (fb == 0.0 || (fb >= lo && fb <= hi))))
        return n / d;
    double x, y;
    if (fc < fe) {
        double r = c / e;
        if (!(fe >= lo && fe <= hi && fabs(r) >= lo))
            return n / d;
        double den = c * r + e;
        x = (a * r + b) / den;
        y = (b * r - a) / den;
    } else {
        double r = e / c;
        if (!(fc >= lo && fc <= hi && fabs(r) >= lo))
            return n / d;
        double den = e * r + c;
        x = (b * r + a) / den;
        y = (b - a * r) / den;
    }
    return CMPLX(x, y);
}

#define GWI_RF_MAX GW_MAX_RAD_ORDER

struct gw_radfit {
    size_t n;                       /* order, 1..GWI_RF_MAX */
    double num[GWI_RF_MAX];         /* P, ascending, n coefficients (degree n-1) */
    double den[GWI_RF_MAX + 1];     /* Q, ascending, monic: den[n] = 1 */
    double a_inf;                   /* [kg m^2] */
    gw_status pole_status;          /* GW_OK when poles/realisation are valid */
    double pole_re[GWI_RF_MAX], pole_im[GWI_RF_MAX]; /* pairs: +imag first, then conjugate */
    double complex residue[GWI_RF_MAX];              /* K = sum r_i/(s - p_i) (modal only) */
    int modal;                      /* 1: ss is block-diagonal modal; 0: balanced observer form */
    gw_radiation ss;                /* real realisation, D = 0 */
    int has_quality;
    gw_radfit_quality quality;
};

/* Roots of the monic polynomial sum_{k<n} c[k] s^k + s^n (c: n entries).
   Eigenvalues of the balanced companion matrix (dgebal + dhseqr), then
   Newton-polished; complex pairs are returned as exact conjugates, +imag
   first; real roots have im = 0 exactly. GW_ESING when LAPACK fails. */
gw_status gwi_poly_roots(size_t n, const double *c, double *re, double *im);

/* Monic real polynomial (ascending, n+1 entries, out[n] = 1) with the given
   roots (complex roots must come in conjugate pairs, +imag first). */
void gwi_poly_from_roots(size_t n, const double *re, const double *im, double *out);

/* p(z) for ascending coefficients c[0..deg]. */
double complex gwi_poly_eval(size_t deg, const double *c, double complex z);

/* Build a model from ascending num (n) and monic ascending den (n+1); computes
   poles and the realisation. Never fails except GW_ENOMEM. */
gw_status gwi_radfit_make(size_t n, const double *num_asc, const double *den_asc, double a_inf,
                          gw_radfit **out);

/* Passivity margin of K = num/den: min Re K / max |K| over a dense log grid on
   [wlo, whi] and at the interior minima found by the exact check; *passive is
   set by the exact check (1: Re K(jw) >= 0 for every w > 0). When wneg is
   not NULL, up to cap frequencies [rad/s] of the most negative Re K in each
   violating interval are stored there (count in *nneg); wneg may hold
   0 (violation as w -> 0) or INFINITY (as w -> infinity). */
void gwi_passivity(size_t n, const double *num, const double *den, double wlo, double whi,
                   double *margin, int *passive, double *wneg, size_t cap, size_t *nneg);

/* Options of the per-pair identification used by the MIMO fit (mimo.c).
   offdiag: the data is a coupling term K_ij, i != j: negative B is physical
   (no negative-damping point removal; the frequency scale is that of the
   largest |B|). keep_best: when no order reaches r2_min, return the best
   stable (and, if enforced, passive) order instead of GW_ENOCONV. */
typedef struct gwi_rf_opts {
    int offdiag;
    int keep_best;
    unsigned char *keep_out; /* optional, gw_hydro_size entries: 1 for the points used */
} gwi_rf_opts;

/* gw_radfit_identify with options (o NULL = the public behaviour). On GW_OK
   *accepted (optional) is 1 when the model reaches r2_min, 0 when it is the
   best kept by keep_best (logged as GW_ENOCONV). */
gw_status gwi_radfit_identify(const gw_hydro *data, const gw_radfit_params *p,
                              const gwi_rf_opts *o, gw_radfit **out, int *accepted);

/* Bad points of one pair's band data (n points, w increasing): keep[i] = 0
   for negative damping (diagonal pairs only, offdiag = 0) and isolated
   spikes (a resolved peak of a smooth response is kept), each logged
   (badpoints.c); tmp: 3 n doubles. Returns the number dropped. */
size_t gwi_radfit_bad_points(const gw_radfit_params *p, int offdiag, size_t n, const double *w,
                             const double *A, const double *B, unsigned char *keep, double *tmp);

/* Copy of the caller's fit parameters (any accepted struct_size) over the
 * defaults, validated (identify.c). */
gw_status gwi_radfit_params_in(gw_radfit_params *dst, const gw_radfit_params *src);

/* Log a formatted message through p->log (nothing when p or p->log is NULL). */
void gwi_radfit_log(const gw_radfit_params *p, gw_status s, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* (2/pi) PV int_0^inf B(v) / (w^2 - v^2) dv (= A_inf - A(w) for a causal
   pair) for B piecewise linear through (0, 0) and the data of h, zero above
   the last point; w > 0. The log|w - v_j| term of a data node v_j = w is
   omitted (it cancels between the two segments meeting there; at the last
   node the caller supplies the other half). nonparam.c. */
struct gwi_hydro_view;
double gwi_radfit_kk_term(const struct gwi_hydro_view *h, double w);

#endif /* GW_RADFIT_INTERNAL_H */
