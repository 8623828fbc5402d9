/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Passivity check of a MIMO radiation model (docs/radfit.md; split from
 * mimo.c): the Hermitian part of K(jw) (LAPACK zheev on D K D, D the
 * diagonal scaling) on a dense log grid refined around each local minimum
 * and each lightly damped pole, plus the exact limits w -> 0 and
 * w -> infinity (both leading matrix coefficients are linear in the
 * residues).
 */
#include "radfit/mimo_impl.h"
#include "common/gw_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

/* spectral norm of a k x k (col-major) matrix (zgesvd) */
static gw_status spec_norm(int k, const double complex *K, double *nrm)
{
    double complex C[36], work[64];
    double sv[6], rw5[5 * 6];
    memcpy(C, K, sizeof(double complex) * (size_t)(k * k));
    lapack_int info = LAPACKE_zgesvd_work(LAPACK_COL_MAJOR, 'N', 'N', k, k, (lapack_complex_double *)C, k,
                                          sv, NULL, 1, NULL, 1, (lapack_complex_double *)work, 64, rw5);
    if (info != 0)
        return GW_ESING;
    *nrm = sv[0];
    return GW_OK;
}

/* eigenvalues of the Hermitian k x k H (lower part, col-major), no vectors:
   zheev's own steps (zhetrd, then dsterf) without its workspace query and
   machine-constant calls, so the same bits, on the matrices zheev would not
   rescale (every |Re|, |Im| within [1e-140, 1e140]: zheev scales outside
   about [1e-146, 1e146]); -1: not done (then zheev itself) */
static lapack_int heev_direct(int k, double complex *H, double *ev, double complex *work,
                              double *rwork)
{
    double m = 0.0;
    for (int b = 0; b < k; ++b)
        for (int a = b; a < k; ++a)
            m = fmax(m, fmax(fabs(creal(H[a + b * k])), fabs(cimag(H[a + b * k]))));
    if (k < 2 || !(m >= 1e-140 && m <= 1e140))
        return -1;
    lapack_int info = LAPACKE_zhetrd_work(LAPACK_COL_MAJOR, 'L', k, (lapack_complex_double *)H, k, ev,
                                          rwork, (lapack_complex_double *)work,
                                          (lapack_complex_double *)(work + k), 64 - k);
    if (info != 0)
        return info > 0 ? info : 1;
    return LAPACKE_dsterf_work(k, ev, rwork);
}

/* Eigenvalues of the Hermitian part of a k x k (col-major) matrix K (LAPACK
   zheev, ascending): lambda_min in *lam; all eigenvalues in ev (optional) and
   the eigenvectors as the columns of u (optional, k x k); the spectral norm
   of K in *nrm (optional, zgesvd). */
gw_status gwi_mimo_herm_eig(int k, const double complex *K, double *lam, double *evs,
                          double complex *u, double *nrm)
{
    double complex H[36];
    double ev[6], rwork[3 * 6];
    double complex work[64];
    if (k < 1 || k > 6)
        return GW_ESIZE;
    for (int a = 0; a < k; ++a)
        for (int b = 0; b < k; ++b)
            H[a + b * k] = 0.5 * (K[a + b * k] + conj(K[b + a * k]));
    lapack_int info = u ? -1 : heev_direct(k, H, ev, work, rwork);
    if (info < 0)
        info = LAPACKE_zheev_work(LAPACK_COL_MAJOR, u ? 'V' : 'N', 'L', k, (lapack_complex_double *)H,
                                  k, ev, (lapack_complex_double *)work, 64, rwork);
    if (info != 0)
        return GW_ESING;
    *lam = ev[0];
    if (evs)
        memcpy(evs, ev, sizeof(double) * (size_t)k);
    if (u)
        memcpy(u, H, sizeof(double complex) * (size_t)(k * k));
    return nrm ? spec_norm(k, K, nrm) : GW_OK;
}

gw_status gwi_mimo_herm_min(int k, const double complex *K, double *lam, double complex *u,
                          double *nrm)
{
    double complex V[36];
    gw_status st = gwi_mimo_herm_eig(k, K, lam, NULL, u ? V : NULL, nrm);
    if (st == GW_OK && u)
        memcpy(u, V, sizeof(double complex) * (size_t)k);
    return st;
}

/* ------------------------------------------------------------------------ */
/* passivity check                                                           */


/* asymptotic leading coefficients: C0 = lim Re K / w^2 (w -> 0) = sum Re(r/p^3),
   Cinf = lim w^2 Re K (w -> inf) = -sum Re(r p) */
static void asym_mat(const gw_radfit_mimo *f, const int *act, int k, int which, int scaled,
                     double complex *Cm)
{
    for (int a = 0; a < k; ++a)
        for (int b = a; b < k; ++b) {
            const gwi_mimo_pair *pp = &f->pair[gwi_pair_index(act[a], act[b])];
            double v = 0.0;
            if (pp->state == GWI_PAIR_FITTED)
                for (size_t m = 0; m < pp->n; ++m) {
                    double complex p = pp->pole[m];
                    v += which == 0 ? creal(pp->res[m] / (p * p * p)) : -creal(pp->res[m] * p);
                }
            if (scaled)
                v *= f->ds[act[a]] * f->ds[act[b]];
            Cm[a + b * k] = v;
            Cm[b + a * k] = v;
        }
}

static void add_viol(gwi_mimo_chk *c, double w, double lam, double target, const double complex *u, int k)
{
    /* keep the NVIOL most negative, distinct frequencies */
    for (size_t i = 0; i < c->nv; ++i)
        if (c->v[i].w == w || (isfinite(w) && fabs(c->v[i].w - w) <= 1e-6 * w)) {
            double complex ov = 0.0;
            double n1 = 0.0, n2 = 0.0;
            for (int a = 0; a < k; ++a) {
                ov += conj(c->v[i].u[a]) * u[a];
                n1 += creal(conj(c->v[i].u[a]) * c->v[i].u[a]);
                n2 += creal(conj(u[a]) * u[a]);
            }
            if (cabs(ov) > 0.99 * sqrt(n1 * n2))
                return;
        }
    size_t slot = c->nv;
    if (c->nv == NVIOL) {
        size_t worst = 0;
        for (size_t i = 1; i < NVIOL; ++i)
            if (c->v[i].lam - c->v[i].target > c->v[worst].lam - c->v[worst].target)
                worst = i;
        if (c->v[worst].lam - c->v[worst].target <= lam - target)
            return;
        slot = worst;
    } else {
        c->nv++;
    }
    c->v[slot].w = w;
    c->v[slot].lam = lam;
    c->v[slot].target = target;
    memcpy(c->v[slot].u, u, sizeof(double complex) * (size_t)k);
}

typedef struct lam_eval {
    const gw_radfit_mimo *f;
    const int *act;
    int k, scaled;
} lam_eval;

static gw_status lam_at(const lam_eval *le, double w, double *lam, double complex *u, double *nrm)
{
    double complex K[36];
    gwi_mimo_kmat(le->f, le->act, le->k, w, le->scaled, K);
    return gwi_mimo_herm_min(le->k, K, lam, u, nrm);
}

static gw_status norm_at(const lam_eval *le, double w, double *nrm)
{
    double complex K[36];
    gwi_mimo_kmat(le->f, le->act, le->k, w, le->scaled, K);
    return spec_norm(le->k, K, nrm);
}

/* lambda_min at w and the Frobenius norm of K(w) (an upper bound of its
   spectral norm) */
static gw_status lam_fro(const lam_eval *le, double w, double *lam, double *fro)
{
    double complex K[36];
    gwi_mimo_kmat(le->f, le->act, le->k, w, le->scaled, K);
    double s = 0.0;
    for (int a = 0; a < le->k * le->k; ++a)
        s += creal(K[a]) * creal(K[a]) + cimag(K[a]) * cimag(K[a]);
    *fro = sqrt(s);
    return gwi_mimo_herm_min(le->k, K, lam, NULL, NULL);
}

/* max over the grid of ||K(w)||_2 (zgesvd) from fewer SVDs: first at the
   largest Frobenius norm (an upper bound of the spectral norm), then only
   at the points whose bound, with room for the rounding of both norms, is
   not below the maximum so far: the points skipped cannot raise it, so the
   maximum is the one over every point, bit for bit */
static gw_status grid_kmax(const lam_eval *le, size_t ng, const double *gw, const double *gf,
                           double *kmax)
{
    size_t top = 0;
    for (size_t g = 1; g < ng; ++g)
        if (!(gf[g] <= gf[top]))
            top = g;
    double nrm = 0.0;
    GWI_TRY(norm_at(le, gw[top], &nrm));
    *kmax = fmax(*kmax, nrm);
    for (size_t g = 0; g < ng; ++g) {
        if (g == top || gf[g] * (1.0 + 1e-8) < *kmax)
            continue;
        nrm = 0.0;
        GWI_TRY(norm_at(le, gw[g], &nrm));
        *kmax = fmax(*kmax, nrm);
    }
    return GW_OK;
}

/* golden-section minimum of lambda_min over log w in [w0, w1] */
static gw_status golden(const lam_eval *le, double w0, double w1, double *wbest, double *lbest)
{
    const double gr = 0.6180339887498949;
    double a = log(w0), b = log(w1);
    double x1 = b - gr * (b - a), x2 = a + gr * (b - a), f1, f2;
    gw_status st = lam_at(le, exp(x1), &f1, NULL, NULL);
    if (st == GW_OK)
        st = lam_at(le, exp(x2), &f2, NULL, NULL);
    for (int it = 0; it < 30 && st == GW_OK; ++it) {
        if (f1 < f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - gr * (b - a);
            st = lam_at(le, exp(x1), &f1, NULL, NULL);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + gr * (b - a);
            st = lam_at(le, exp(x2), &f2, NULL, NULL);
        }
    }
    GWI_TRY(st);
    *wbest = f1 < f2 ? exp(x1) : exp(x2);
    *lbest = fmin(f1, f2);
    return GW_OK;
}

/* record a candidate minimum (w, l): margin bookkeeping and, when below the
   local target trel ||K(w)||, a violation with its eigenvector */
static gw_status candidate(const lam_eval *le, gwi_mimo_chk *c, double w, double l, double trel,
                           double *lmin, double *wmin)
{
    if (l < *lmin) {
        *lmin = l;
        *wmin = w;
    }
    if (!isfinite(trel))
        return GW_OK;
    /* every eigenvector below the target (repeated eigenvalues of
       symmetric bodies need all of theirs) */
    double complex K[36], V[36];
    double lu, ev[6];
    gwi_mimo_kmat(le->f, le->act, le->k, w, le->scaled, K);
    GWI_TRY(gwi_mimo_herm_eig(le->k, K, &lu, ev, V, NULL));
    /* target relative to the spectral radius of the Hermitian part there */
    double t = trel * fmax(fabs(ev[0]), fabs(ev[le->k - 1]));
    for (int e = 0; e < le->k && ev[e] < t; ++e) {
        double complex *u = V + e * le->k;
        if (le->scaled)
            for (int a = 0; a < le->k; ++a)
                u[a] *= le->f->ds[le->act[a]];
        add_viol(c, w, ev[e], t, u, le->k);
    }
    return GW_OK;
}

/* the minima near each lightly damped pole in [wa, wb] (golden section
   over wd -+ 3 sigma), each a candidate; a pole met again (the pairs of a
   vecfit group share theirs) gives the same search: its result reused */
static gw_status pole_minima(const lam_eval *le, gwi_mimo_chk *c, double trel, double wa, double wb,
                             double *lmin, double *wmin)
{
    double seen[21 * GW_MAX_RAD_ORDER][4]; /* sigma, wd; w, l found */
    size_t nseen = 0;
    gw_status st = GW_OK;
    for (size_t pi = 0; pi < 21 && st == GW_OK; ++pi) {
        const gwi_mimo_pair *pp = &le->f->pair[pi];
        if (pp->state != GWI_PAIR_FITTED)
            continue;
        for (size_t m = 0; m < pp->n && st == GW_OK; ++m) {
            double sg = fabs(creal(pp->pole[m])), wd = cimag(pp->pole[m]);
            if (!(wd > 0.0) || sg > 0.2 * wd || wd < wa || wd > wb)
                continue;
            size_t t = 0;
            while (t < nseen && !(seen[t][0] == sg && seen[t][1] == wd))
                t++;
            if (t == nseen) {
                seen[t][0] = sg;
                seen[t][1] = wd;
                st = golden(le, fmax(wd - 3.0 * sg, 0.5 * wd), wd + 3.0 * sg, &seen[t][2], &seen[t][3]);
                nseen++;
            }
            if (st == GW_OK)
                st = candidate(le, c, seen[t][2], seen[t][3], trel, lmin, wmin);
        }
    }
    return st;
}

/* Check lambda_min(Hermitian part) >= 0 on a 60/decade log grid over
   [0.01 wlo, 100 whi], refined (golden section) at each local minimum and
   at each lightly damped pole, plus the exact asymptotes. scaled: on D K D
   (violations and the passive flag); else the public margin. Violations
   below trel x the local norm are collected (trel = -INFINITY: none). */
gw_status gwi_mimo_check(const gw_radfit_mimo *f, int scaled, double trel, gwi_mimo_chk *c)
{
    int act[6];
    int k = gwi_mimo_active(f->fitmask, act);
    lam_eval le = {f, act, k, scaled};
    memset(c, 0, sizeof(*c));
    c->passive = 1;
    double wa = 0.01 * f->wlo, wb = 100.0 * f->whi;
    /* log grid: MIMO_PER_DECADE outside the band, MIMO_BAND_PER_DECADE on it */
    size_t n1 = (size_t)ceil(MIMO_PER_DECADE * 2.0), n3 = n1;
    size_t n2 = (size_t)ceil(MIMO_BAND_PER_DECADE * log10(f->whi / f->wlo)) + 1;
    size_t ng = n1 + n2 + n3;
    double *gw = malloc(sizeof(double) * 3 * ng);
    if (!gw)
        return GW_ENOMEM;
    double *gl = gw + ng, *gf = gl + ng;
    for (size_t g = 0; g < n1; ++g)
        gw[g] = wa * pow(f->wlo / wa, (double)g / (double)n1);
    for (size_t g = 0; g < n2; ++g)
        gw[n1 + g] = n2 > 1 ? f->wlo * pow(f->whi / f->wlo, (double)g / (double)(n2 - 1)) : f->wlo;
    for (size_t g = 1; g <= n3; ++g)
        gw[n1 + n2 + g - 1] = f->whi * pow(wb / f->whi, (double)g / (double)n3);
    gw_status st = GW_OK;
    double lmin = INFINITY, wmin = NAN;
    for (size_t g = 0; g < ng && st == GW_OK; ++g)
        st = lam_fro(&le, gw[g], &gl[g], &gf[g]);
    if (st == GW_OK)
        st = grid_kmax(&le, ng, gw, gf, &c->kmax);
    for (size_t g = 0; g < ng && st == GW_OK; ++g) {
        int locmin = (g == 0 || gl[g] <= gl[g - 1]) && (g + 1 == ng || gl[g] <= gl[g + 1]);
        if (!locmin)
            continue;
        double w = gw[g], l = gl[g];
        if (g > 0 && g + 1 < ng) {
            double w2, l2;
            st = golden(&le, gw[g - 1], gw[g + 1], &w2, &l2);
            if (st == GW_OK && l2 < l) {
                w = w2;
                l = l2;
            }
        }
        if (st == GW_OK)
            st = candidate(&le, c, w, l, trel, &lmin, &wmin);
    }
    if (st == GW_OK)
        st = pole_minima(&le, c, trel, wa, wb, &lmin, &wmin);
    free(gw);
    GWI_TRY(st);
    /* asymptotes (exact): the leading coefficient matrices must be PSD */
    for (int which = 0; which < 2 && st == GW_OK; ++which) {
        double complex Cm[36], V[36];
        asym_mat(f, act, k, which, scaled, Cm);
        double l, ev[6];
        st = gwi_mimo_herm_eig(k, Cm, &l, ev, V, NULL);
        if (st != GW_OK)
            break;
        if (l < 0.0)
            c->passive = 0;
        double rho = fmax(fabs(ev[0]), fabs(ev[k - 1]));
        for (int e = 0; e < k && isfinite(trel) && ev[e] < fabs(trel) * rho; ++e) {
            double complex *u = V + e * k;
            if (scaled)
                for (int a = 0; a < k; ++a)
                    u[a] *= f->ds[act[a]];
            add_viol(c, which == 0 ? 0.0 : INFINITY, ev[e], fabs(trel) * rho, u, k);
        }
    }
    if (lmin < 0.0)
        c->passive = 0;
    c->margin = c->kmax > 0.0 ? lmin / c->kmax : 0.0;
    c->wmin = wmin;
    return st;
}

gw_status gwi_mimo_margin(const gw_radfit_mimo *f, double *margin, double *wmin)
{
    gwi_mimo_chk c;
    GWI_TRY(gwi_mimo_check(f, 0, -INFINITY, &c));
    *margin = c.margin;
    if (wmin)
        *wmin = c.wmin;
    return GW_OK;
}
