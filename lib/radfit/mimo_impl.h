/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Private to the MIMO fit's files (not for tests): what mimo.c (arguments,
 * pair fits, qualities, per-pair realisation, accessors), mimo_check.c (the
 * passivity check), mimo_repair.c (the residue repair), mimo_vf.c (the
 * shared-pole groups of GW_RADFIT_VECFIT) and mimo_rank.c (their rank
 * reduction and minimal realisation) share. Every symbol is gwi_ and
 * hidden.
 */
#ifndef GW_RADFIT_MIMO_IMPL_H
#define GW_RADFIT_MIMO_IMPL_H

#include <stdlib.h>

#include "radfit/mimo_internal.h"

#define MIMO_DELTA 1e-5        /* repaired lambda_min target, fraction of the local spectral
                                  radius of the Hermitian part of D K D */
#define MIMO_ROUNDS 40         /* repair rounds */
#define MIMO_CON_MAX 400       /* constraints in the repair */
#define MIMO_PER_DECADE 60     /* margin grid density outside the band [points/decade] */
#define MIMO_BAND_PER_DECADE 400 /* ... on the band */

/* per-pair log prefix for the SISO identification's messages */
typedef struct gwi_mimo_pair_log {
    const gw_radfit_params *p;
    int i, j;
} gwi_mimo_pair_log;

typedef struct gwi_mimo_viol {
    double w;                 /* [rad/s]; 0: the w -> 0 asymptote, INFINITY: w -> infinity */
    double lam;               /* lambda_min there (asymptote: of the leading coefficient) */
    double target;            /* value u^H H u should reach */
    double complex u[6];      /* eigenvector over the active DOFs (unscaled: D u~) */
} gwi_mimo_viol;

#define NVIOL 24

typedef struct gwi_mimo_chk {
    double margin;            /* min lambda_min / max ||K|| */
    double wmin;              /* where the minimum is */
    double kmax;              /* max ||K|| on the grid */
    int passive;              /* lambda_min >= 0 everywhere, asymptotes included */
    size_t nv;                /* violations stored */
    gwi_mimo_viol v[NVIOL];
} gwi_mimo_chk;

/* The fit takes the realisation A (order x order), B, C: one allocation
 * that starts at A (B and C inside it), replacing the previous one. */
static inline void gwi_mimo_take(gw_radfit_mimo *f, gw_real *A, gw_real *B, gw_real *C, size_t order)
{
    free(f->a);
    f->a = A;
    f->b = B;
    f->c = C;
    f->order = order;
}

/* the SISO identification's messages with a "mimo pair (i,j)" prefix
   (user: a gwi_mimo_pair_log) */
void gwi_mimo_pair_log_fn(void *user, gw_status s, const char *msg);

/* ------------------------------------------------------------------------ */
/* model evaluation                                                          */

static inline double complex gwi_mimo_pair_eval(const gwi_mimo_pair *pp, double complex s)
{
    double complex k = 0.0;
    for (size_t m = 0; m < pp->n; ++m)
        k += gwi_cdiv(pp->res[m], s - pp->pole[m]);
    return k;
}

/* K(jw) of the active block (k x k, col-major, act[] the DOFs); scaled:
   D K D with D = diag(ds) (congruence: same PSD-ness, consistent units) */
static inline void gwi_mimo_kmat(const gw_radfit_mimo *f, const int *act, int k, double w, int scaled,
                        double complex *K)
{
    for (int a = 0; a < k; ++a)
        for (int b = a; b < k; ++b) {
            const gwi_mimo_pair *pp = &f->pair[gwi_pair_index(act[a], act[b])];
            double complex v = pp->state == GWI_PAIR_FITTED ? gwi_mimo_pair_eval(pp, I * w) : 0.0;
            if (scaled)
                v *= f->ds[act[a]] * f->ds[act[b]];
            K[a + b * k] = v;
            K[b + a * k] = v;
        }
}

static inline int gwi_mimo_active(unsigned mask, int *act)
{
    int k = 0;
    for (int i = 0; i < 6; ++i)
        if (mask & (1u << i))
            act[k++] = i;
    return k;
}

/* Eigenvalues of the Hermitian part of a k x k matrix (mimo_check.c). */
gw_status gwi_mimo_herm_eig(int k, const double complex *K, double *lam, double *evs,
                          double complex *u, double *nrm);
gw_status gwi_mimo_herm_min(int k, const double complex *K, double *lam, double complex *u,
                          double *nrm);
/* The MIMO passivity check of f (mimo_check.c): scaled D K D when scaled,
   violations below trel of the local spectral radius collected in c. */
gw_status gwi_mimo_check(const gw_radfit_mimo *f, int scaled, double trel, gwi_mimo_chk *c);
/* mimo_repair.c: weight of pair (a, b) in u^H H u; the DOFs of pair index
   pi; the residue repair for fixed poles (c: the check that failed). */
double gwi_mimo_pair_weight_u(int a, int b, const double complex *u);
void gwi_mimo_pair_dofs(size_t pi, int *i, int *j);
gw_status gwi_mimo_repair(gw_radfit_mimo *f, const gw_radfit_params *p, size_t nall,
                             const double *wall, const unsigned char *keep, gwi_mimo_chk *c);
/* mimo_repair.c: the residue parameters theta (n reals per pair: a real
   pole carries Re r, a pair (p, conj p) carries (Re r, Im r)): the complex
   basis of K(jw) = sum_c theta_c phi_c(jw), and theta -> residues. */
void gwi_mimo_basis_k(const gwi_mimo_pair *pp, double w, double complex *phi);
void gwi_mimo_theta_set(gwi_mimo_pair *pp, const double *th);
/* mimo.c: R^2 of A and B of pair pp on the points kept. */
void gwi_mimo_pair_r2(const gwi_mimo_pair *pp, double ainf, size_t nall, const double *w,
                    const unsigned char *keep, const double *A, const double *B, double *r2a,
                    double *r2b);
/* mimo_vf.c: the GW_RADFIT_VECFIT fit of every coupled group and its
   realisation. */
gw_status gwi_mimo_vf_groups(gw_radfit_mimo *f, const gw_radfit_params *p, size_t n,
                           const double *omega, const double *added_mass, const double *damping,
                           const double *a_inf, size_t q0, size_t m, unsigned char *keepbuf,
                           const int *act, int k, const gwi_mimo_opts *od);
gw_status gwi_mimo_stack_groups(gw_radfit_mimo *f);
/* mimo_rank.c: the rank reduction of one group (pairs pis[0..ne-1], group
   index grp; sym: symmetrised A, B per pair): the residue matrices of the
   pre-repair fit (res0) factored (Takagi), terms whose peak contribution is
   below tol (of max|K_ii|, scaled) dropped, the kept terms' scalars refitted
   by weighted LS with K(0) = 0 (dgglse; lawson: Lawson steps towards the
   minimax; gn: Gauss-Newton steps that also move the
   rank-one terms' vectors), res and res0 set; the terms appended to f->term. *nst_out: the
   states the kept terms need; when some are dropped but that is >= nst_max
   or == nst_skip, no refit and no terms (f->term unchanged). */
gw_status gwi_mimo_rank_group(gw_radfit_mimo *f, const gw_radfit_params *p, size_t n,
                              const double *omega, const double *sym,
                              const unsigned char *keepbuf, const size_t *pis, size_t ne,
                              size_t grp, double tol, int lawson, int gn, size_t nst_max,
                              size_t nst_skip, size_t *nst_out);

#endif /* GW_RADFIT_MIMO_IMPL_H */
