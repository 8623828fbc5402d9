/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The gw_radfit model object: construction from a transfer function, the
 * accessors (transfer function, A_inf, poles, K(jw), A(w)/B(w)), the
 * analytic impulse response and the real state-space realisation for the
 * runtime tier. The realisation is block-diagonal modal (1x1 blocks for real
 * poles, 2x2 real blocks [s w; -w s] for complex pairs, B and C scaled to
 * equal norms per block); when poles are (nearly) repeated, so that modal
 * residues are ill-conditioned, it falls back to the observer canonical form
 * balanced by a diagonal similarity (LAPACK dgebal). Also the exact
 * passivity check shared with the identification.
 */
#include "radfit/radfit_internal.h"
#include "common/gw_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

/* ------------------------------------------------------------------------ */
/* realisation                                                               */

static void realise_modal(gw_radfit *f)
{
    size_t n = f->n;
    gw_radiation *r = &f->ss;
    memset(r, 0, sizeof(*r));
    r->order = n;
    size_t i = 0;
    while (i < n) {
        double complex p = f->pole_re[i] + I * f->pole_im[i];
        double complex res = f->residue[i];
        if (f->pole_im[i] == 0.0) {
            double rr = creal(res);
            double g = sqrt(fabs(rr));
            if (g == 0.0)
                g = 1.0;
            r->a[i * n + i] = (gw_real)creal(p);
            r->b[i] = (gw_real)g;
            r->c[i] = (gw_real)(rr / g);
            i += 1;
        } else {
            double sg = creal(p), w = cimag(p);
            double al = creal(res), be = cimag(res);
            double g = sqrt(2.0 * cabs(res));
            if (g == 0.0)
                g = 1.0;
            r->a[i * n + i] = (gw_real)sg;
            r->a[i * n + i + 1] = (gw_real)w;
            r->a[(i + 1) * n + i] = (gw_real)(-w);
            r->a[(i + 1) * n + i + 1] = (gw_real)sg;
            r->b[i] = (gw_real)g;
            r->b[i + 1] = 0;
            r->c[i] = (gw_real)(2.0 * al / g);
            r->c[i + 1] = (gw_real)(2.0 * be / g);
            i += 2;
        }
    }
}

/* Observer canonical form, balanced: A(i,0) = -q_{n-1-i}, A(i,i+1) = 1,
   B(i) = p_{n-1-i}, C = e_1; then D^-1 A D, D^-1 B, C D from dgebal. */
static gw_status realise_balanced(gw_radfit *f)
{
    size_t n = f->n;
    double a[GWI_RF_MAX * GWI_RF_MAX], scale[GWI_RF_MAX];
    memset(a, 0, sizeof(a));
    for (size_t i = 0; i < n; ++i) {
        a[i * n + 0] = -f->den[n - 1 - i]; /* row-major */
        if (i + 1 < n)
            a[i * n + i + 1] = 1.0;
    }
    lapack_int ilo, ihi;
    if (LAPACKE_dgebal_work(LAPACK_ROW_MAJOR, 'S', (lapack_int)n, a, (lapack_int)n, &ilo, &ihi,
                            scale) != 0)
        return GW_ESING;
    gw_radiation *r = &f->ss;
    memset(r, 0, sizeof(*r));
    r->order = n;
    for (size_t i = 0; i < n * n; ++i)
        r->a[i] = (gw_real)a[i];
    for (size_t i = 0; i < n; ++i) {
        r->b[i] = (gw_real)(f->num[n - 1 - i] / scale[i]);
        r->c[i] = (gw_real)((i == 0 ? 1.0 : 0.0) * scale[i]);
    }
    return GW_OK;
}

static void realise(gw_radfit *f)
{
    size_t n = f->n;
    f->pole_status = gwi_poly_roots(n, f->den, f->pole_re, f->pole_im);
    if (f->pole_status != GW_OK)
        return;
    /* modal residues r_i = P(p_i) / prod_{j != i} (p_i - p_j) */
    int modal = 1;
    double pmax = 0.0;
    for (size_t i = 0; i < n; ++i)
        pmax = fmax(pmax, hypot(f->pole_re[i], f->pole_im[i]));
    for (size_t i = 0; i < n && modal; ++i) {
        double complex pi = f->pole_re[i] + I * f->pole_im[i];
        double complex d = 1.0;
        for (size_t j = 0; j < n; ++j) {
            if (j == i)
                continue;
            double complex pj = f->pole_re[j] + I * f->pole_im[j];
            double complex diff = pi - pj;
            if (cabs(diff) <= 1e-7 * fmax(pmax, 1e-300)) {
                modal = 0;
                break;
            }
            d *= diff;
        }
        if (!modal)
            break;
        f->residue[i] = gwi_poly_eval(n - 1, f->num, pi) / d;
        if (!isfinite(creal(f->residue[i])) || !isfinite(cimag(f->residue[i])))
            modal = 0;
    }
    f->modal = modal;
    if (modal)
        realise_modal(f);
    else
        f->pole_status = realise_balanced(f);
}

gw_status gwi_radfit_make(size_t n, const double *num_asc, const double *den_asc, double a_inf,
                          gw_radfit **out)
{
    gw_radfit *f = calloc(1, sizeof(*f));
    if (!f)
        return GW_ENOMEM;
    f->n = n;
    for (size_t k = 0; k < n; ++k)
        f->num[k] = num_asc[k];
    for (size_t k = 0; k < n; ++k)
        f->den[k] = den_asc[k];
    f->den[n] = 1.0;
    f->a_inf = a_inf;
    realise(f);
    *out = f;
    return GW_OK;
}

/* ------------------------------------------------------------------------ */
/* public: construction and accessors                                        */

gw_status gw_radfit_from_tf(size_t order, const double *num, const double *den, double a_inf,
                            gw_radfit **out)
{
    if (!num || !den || !out || order < 1 || order > GWI_RF_MAX)
        return GW_EINVAL;
    for (size_t k = 0; k < order; ++k)
        if (!isfinite(num[k]))
            return GW_ENONFINITE;
    for (size_t k = 0; k <= order; ++k)
        if (!isfinite(den[k]))
            return GW_ENONFINITE;
    if (!isfinite(a_inf))
        return GW_ENONFINITE;
    if (den[0] == 0.0)
        return GW_EINVAL;
    double na[GWI_RF_MAX], da[GWI_RF_MAX + 1];
    for (size_t k = 0; k < order; ++k)
        na[k] = num[order - 1 - k] / den[0];
    for (size_t k = 0; k <= order; ++k)
        da[k] = den[order - k] / den[0];
    for (size_t k = 0; k <= order; ++k)
        if (!isfinite(da[k]) || (k < order && !isfinite(na[k])))
            return GW_ENONFINITE;
    gw_radfit *f = NULL;
    GWI_TRY(gwi_radfit_make(order, na, da, a_inf, &f));
    *out = f;
    return GW_OK;
}

size_t gw_radfit_order(const gw_radfit *f)
{
    return f ? f->n : 0;
}

gw_status gw_radfit_tf(const gw_radfit *f, double *num, double *den)
{
    if (!f || !num || !den)
        return GW_EINVAL;
    size_t n = f->n;
    for (size_t k = 0; k < n; ++k)
        num[k] = f->num[n - 1 - k];
    for (size_t k = 0; k <= n; ++k)
        den[k] = f->den[n - k];
    return GW_OK;
}

double gw_radfit_ainf(const gw_radfit *f)
{
    return f ? f->a_inf : NAN;
}

/* the getter grammar (issue 27); gw_radfit_order and gw_radfit_ainf are their API.md aliases */
gw_status gw_radfit_get_order(const gw_radfit *f, size_t *order)
{
    if (!f || !order) return GW_EINVAL;
    *order = f->n;
    return GW_OK;
}

gw_status gw_radfit_get_ainf(const gw_radfit *f, double *a_inf)
{
    if (!f || !a_inf) return GW_EINVAL;
    *a_inf = f->a_inf;
    return GW_OK;
}

gw_status gw_radfit_poles(const gw_radfit *f, double *re, double *im)
{
    if (!f || !re || !im)
        return GW_EINVAL;
    if (f->pole_status != GW_OK)
        return GW_ESING;
    for (size_t i = 0; i < f->n; ++i) {
        re[i] = f->pole_re[i];
        im[i] = f->pole_im[i];
    }
    return GW_OK;
}

gw_status gw_radfit_kernel(const gw_radfit *f, double omega, double *re, double *im)
{
    if (!f || !re || !im)
        return GW_EINVAL;
    if (!isfinite(omega))
        return GW_ENONFINITE;
    double complex s = I * omega;
    double complex q = gwi_poly_eval(f->n, f->den, s);
    double complex k = gwi_poly_eval(f->n - 1, f->num, s) / q;
    if (!isfinite(creal(k)) || !isfinite(cimag(k)))
        return GW_ENONFINITE;
    *re = creal(k);
    *im = cimag(k);
    return GW_OK;
}

gw_status gw_radfit_eval(const gw_radfit *f, double omega, double *added_mass, double *damping)
{
    if (!f || !added_mass || !damping)
        return GW_EINVAL;
    if (!isfinite(omega))
        return GW_ENONFINITE;
    if (!(omega > 0.0))
        return GW_EINVAL;
    double kr, ki;
    GWI_TRY(gw_radfit_kernel(f, omega, &kr, &ki));
    double a = f->a_inf + ki / omega;
    if (!isfinite(a))
        return GW_ENONFINITE;
    *added_mass = a;
    *damping = kr;
    return GW_OK;
}

/* v = expm(A t) b for the (row-major, n x n) realisation: scaling and
   squaring with a Taylor series (used only for the non-modal fallback). */
static double impulse_expm(const gw_radiation *r, double t)
{
    size_t n = r->order;
    double m[GWI_RF_MAX * GWI_RF_MAX], e[GWI_RF_MAX * GWI_RF_MAX], term[GWI_RF_MAX * GWI_RF_MAX],
        tmp[GWI_RF_MAX * GWI_RF_MAX];
    double nrm = 0.0;
    for (size_t i = 0; i < n; ++i) {
        double rs = 0.0;
        for (size_t j = 0; j < n; ++j)
            rs += fabs((double)r->a[i * n + j]) * t;
        nrm = fmax(nrm, rs);
    }
    int sq = 0;
    if (nrm > 0.5)
        sq = (int)ceil(log2(nrm / 0.5));
    double sc = ldexp(t, -sq);
    for (size_t i = 0; i < n * n; ++i) {
        m[i] = (double)r->a[i] * sc;
        e[i] = 0.0;
        term[i] = 0.0;
    }
    for (size_t i = 0; i < n; ++i) {
        e[i * n + i] = 1.0;
        term[i * n + i] = 1.0;
    }
    for (int k = 1; k <= 18; ++k) {
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j < n; ++j) {
                double v = 0.0;
                for (size_t l = 0; l < n; ++l)
                    v += term[i * n + l] * m[l * n + j];
                tmp[i * n + j] = v / k;
            }
        for (size_t i = 0; i < n * n; ++i) {
            term[i] = tmp[i];
            e[i] += tmp[i];
        }
    }
    for (int s = 0; s < sq; ++s) {
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j < n; ++j) {
                double v = 0.0;
                for (size_t l = 0; l < n; ++l)
                    v += e[i * n + l] * e[l * n + j];
                tmp[i * n + j] = v;
            }
        memcpy(e, tmp, sizeof(double) * n * n);
    }
    double k = 0.0;
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; ++j)
            k += (double)r->c[i] * e[i * n + j] * (double)r->b[j];
    return k;
}

gw_status gw_radfit_impulse(const gw_radfit *f, double t, double *k)
{
    if (!f || !k)
        return GW_EINVAL;
    if (!isfinite(t))
        return GW_ENONFINITE;
    if (t < 0.0)
        return GW_EINVAL;
    if (f->pole_status != GW_OK)
        return GW_ESING;
    const gw_radiation *r = &f->ss;
    size_t n = f->n;
    double v = 0.0;
    if (f->modal) {
        size_t i = 0;
        while (i < n) {
            if (f->pole_im[i] == 0.0) {
                v += (double)r->c[i] * (double)r->b[i] * exp((double)r->a[i * n + i] * t);
                i += 1;
            } else {
                double sg = (double)r->a[i * n + i], w = (double)r->a[i * n + i + 1];
                double cs = cos(w * t), sn = sin(w * t), ex = exp(sg * t);
                double b1 = (double)r->b[i], b2 = (double)r->b[i + 1];
                double c1 = (double)r->c[i], c2 = (double)r->c[i + 1];
                v += ex * (c1 * (cs * b1 + sn * b2) + c2 * (-sn * b1 + cs * b2));
                i += 2;
            }
        }
    } else {
        v = impulse_expm(r, t);
    }
    if (!isfinite(v))
        return GW_ENONFINITE;
    *k = v;
    return GW_OK;
}

gw_status gw_radfit_state_space(const gw_radfit *f, gw_radiation *out)
{
    if (!f || !out)
        return GW_EINVAL;
    if (f->n > GW_MAX_RAD_ORDER)
        return GW_ESIZE;
    if (f->pole_status != GW_OK)
        return GW_ESING;
    *out = f->ss;
    return GW_OK;
}

void gw_radfit_free(gw_radfit *f)
{
    free(f);
}

/* ------------------------------------------------------------------------ */
/* passivity                                                                 */

/* P(jw)/Q(jw) by real arithmetic on P * conj(Q) / |Q|^2 */
static double complex k_at(size_t n, const double *num, const double *den, double w)
{
    double complex s = I * w;
    double complex pv = gwi_poly_eval(n - 1, num, s), qv = gwi_poly_eval(n, den, s);
    double qr = creal(qv), qi = cimag(qv), d = qr * qr + qi * qi;
    double pr = creal(pv), pi = cimag(pv);
    return (pr * qr + pi * qi) / d + I * ((pi * qr - pr * qi) / d);
}

void gwi_passivity(size_t n, const double *num, const double *den, double wlo, double whi,
                   double *margin, int *passive, double *wneg, size_t cap, size_t *nneg)
{
    size_t cnt = 0;
    /* dense grid */
    double kmax = 0.0, rmin = INFINITY;
    double l0 = log(wlo), l1 = log(whi);
    size_t ng = (size_t)(60.0 * (l1 - l0) / log(10.0)) + 2;
    if (ng > 4000)
        ng = 4000;
    for (size_t g = 0; g < ng; ++g) {
        double w = exp(l0 + (l1 - l0) * (double)g / (double)(ng - 1));
        double complex k = k_at(n, num, den, w);
        double kr = creal(k), ki = cimag(k), a2 = kr * kr + ki * ki;
        if (a2 > kmax)
            kmax = a2;
        if (kr < rmin)
            rmin = kr;
    }
    /* exact: F(y) = Re(P(jw) conj Q(jw)) = sum f_l y^l, y = w^2, scaled y = (w/w0)^2 */
    double w0 = 1.0;
    if (den[0] != 0.0)
        w0 = pow(fabs(den[0]), 1.0 / (double)n);
    double fc[GWI_RF_MAX + 1];
    size_t deg = 0;
    double fmaxc = 0.0;
    for (size_t l = 0; l < n; ++l) {
        double v = 0.0;
        for (size_t k = 0; k < n && k <= 2 * l; ++k) {
            size_t m = 2 * l - k;
            if (m > n)
                continue;
            size_t d = k > m ? k - m : m - k;
            double sgn = ((d / 2) % 2) ? -1.0 : 1.0;
            v += sgn * num[k] * den[m];
        }
        fc[l] = v * pow(w0, 2.0 * (double)l);
        fmaxc = fmax(fmaxc, fabs(fc[l]));
    }
    int pas = 1;
    if (fmaxc == 0.0) {
        deg = 0; /* K identically zero on the axis real part: passive */
    } else {
        deg = n - 1;
        while (deg > 0 && fabs(fc[deg]) <= 1e-13 * fmaxc)
            deg--;
        size_t low = 0;
        while (low < deg && fc[low] == 0.0)
            low++;
        double tol = 1e-12 * sqrt(kmax);
        /* candidates: positive real roots of F / y^low */
        double cand[GWI_RF_MAX + 2];
        size_t nc = 0;
        size_t dd = deg - low;
        if (dd > 0) {
            double c[GWI_RF_MAX], rr[GWI_RF_MAX], ri[GWI_RF_MAX];
            for (size_t k = 0; k < dd; ++k)
                c[k] = fc[low + k] / fc[deg];
            if (gwi_poly_roots(dd, c, rr, ri) == GW_OK) {
                for (size_t k = 0; k < dd; ++k)
                    if (rr[k] > 0.0 && fabs(ri[k]) <= 1e-6 * hypot(rr[k], ri[k]))
                        cand[nc++] = rr[k];
            } else {
                pas = 0; /* cannot certify */
            }
        }
        /* sort candidates */
        for (size_t a = 1; a < nc; ++a)
            for (size_t b = a; b > 0 && cand[b - 1] > cand[b]; --b) {
                double t = cand[b];
                cand[b] = cand[b - 1];
                cand[b - 1] = t;
            }
        /* sign as y -> 0 and y -> inf from the extreme coefficients */
        if (fc[low] < 0.0) {
            pas = 0;
            if (wneg && cnt < cap)
                wneg[cnt++] = 0.0;
        }
        if (fc[deg] < 0.0) {
            pas = 0;
            if (wneg && cnt < cap)
                wneg[cnt++] = INFINITY;
        }
        /* interior intervals between consecutive candidates (and the outer
           ones): sample each in log y, the minimum decides */
        for (size_t a = 0; a + 1 <= nc + 1 && nc > 0; ++a) {
            double ya = a == 0 ? cand[0] * 1e-3 : cand[a - 1];
            double yb = a == nc ? cand[nc - 1] * 1e3 : cand[a];
            if (!(yb > ya))
                continue;
            double best = INFINITY, wbest = 0.0;
            for (int g = 1; g < 24; ++g) {
                double y = ya * pow(yb / ya, (double)g / 24.0);
                double w = w0 * sqrt(y);
                double v = creal(k_at(n, num, den, w));
                if (v < best) {
                    best = v;
                    wbest = w;
                }
            }
            if (best < -tol) {
                pas = 0;
                if (wneg && cnt < cap)
                    wneg[cnt++] = wbest;
            }
            if (wbest >= wlo && wbest <= whi)
                rmin = fmin(rmin, best);
        }
    }
    kmax = sqrt(kmax);
    if (margin)
        *margin = kmax > 0.0 ? rmin / kmax : 0.0;
    if (passive)
        *passive = pas;
    if (nneg)
        *nneg = cnt;
}

gw_status gw_radfit_get_quality(const gw_radfit *f, gw_radfit_quality *q)
{
    if (!f || !q)
        return GW_EINVAL;
    gw_radfit_quality r;
    if (gwi_struct_out_check(q) != GW_OK)
        return GW_EINVAL;
    memset(&r, 0, sizeof r);
    if (f->has_quality) {
        r = f->quality;
    } else {
        r.r2_added_mass = NAN;
        r.r2_damping = NAN;
        r.iterations = 0;
        r.points_used = 0;
        r.omega_min = NAN;
        r.omega_max = NAN;
        r.max_pole_real = NAN;
        r.passivity_margin = NAN;
        if (f->pole_status == GW_OK) {
            double mx = -INFINITY, pmin = INFINITY, pmax = 0.0;
            for (size_t i = 0; i < f->n; ++i) {
                double a = hypot(f->pole_re[i], f->pole_im[i]);
                mx = fmax(mx, f->pole_re[i]);
                if (a > 0.0)
                    pmin = fmin(pmin, a);
                pmax = fmax(pmax, a);
            }
            r.max_pole_real = mx;
            if (pmax > 0.0) {
                int pas;
                gwi_passivity(f->n, f->num, f->den, 0.01 * pmin, 100.0 * pmax,
                              &r.passivity_margin, &pas, NULL, 0, NULL);
            }
        }
    }
    return gwi_struct_out(q, &r, sizeof r);
}
