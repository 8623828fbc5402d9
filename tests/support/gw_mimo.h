/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Shared set-ups of the MIMO radiation-fit tests (header-only, static
 * inline):
 * - gwt_herm_min: lambda_min of the Hermitian part of the active block of
 *   a 6x6 K(jw) and its spectral norm (LAPACK zheev/zgesvd), the
 *   independent passivity check every MIMO test makes;
 * - the synthetic passive MIMO kernel K(s) = sum_m M_m k_m(s), k_m(s) =
 *   a_m s / (s^2 + 2 z_m w_m s + w_m^2), M_m symmetric positive definite
 *   3x3 over surge, heave, pitch (test_radfit_mimo_fit, test_radfit_vecfit):
 *   the truth, its sampled A(w), B(w), the fit on them and the stacked state
 *   space evaluated as C (jwI - A)^{-1} B;
 * - the shared raw six-DOF BEM files loaded pair by pair with gw_hydro_load
 *   (dof_i, dof_j = 1..6) into n x 36 arrays (test_radfit_mimo_data,
 *   test_radfit_vecfit_data).
 */
#ifndef GW_MIMO_H
#define GW_MIMO_H

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

#include "gw_test.h"
#include <gyrowec/body.h>
#include <gyrowec/hydro.h>
#include <gyrowec/radfit.h>
#include "radfit/mimo_internal.h" /* lib/ is on the tests' include path */

/* ---- passivity check ------------------------------------------------------ */

/** lambda_min of the Hermitian part (K + K^H) / 2 of the block of K = re + j im
 *  (6x6, row-major) over the DOFs in mask, in increasing DOF order; *nrm gets
 *  the block's largest singular value ||K||_2. */
static inline double gwt_herm_min(const double *re, const double *im, unsigned mask, double *nrm)
{
    int act[6], k = 0;
    for (int i = 0; i < 6; ++i)
        if (mask & (1u << i))
            act[k++] = i;
    lapack_complex_double H[36], K[36];
    double ev[6], sv[6], sup[6];
    for (int a = 0; a < k; ++a)
        for (int b = 0; b < k; ++b) {
            double complex kab = re[act[a] * 6 + act[b]] + I * im[act[a] * 6 + act[b]];
            double complex kba = re[act[b] * 6 + act[a]] + I * im[act[b] * 6 + act[a]];
            H[a + b * k] = 0.5 * (kab + conj(kba));
            K[a + b * k] = kab;
        }
    assert_int_equal(LAPACKE_zheev(LAPACK_COL_MAJOR, 'N', 'U', k, H, k, ev), 0);
    assert_int_equal(
        LAPACKE_zgesvd(LAPACK_COL_MAJOR, 'N', 'N', k, k, K, k, sv, NULL, 1, NULL, 1, sup), 0);
    *nrm = sv[0];
    return ev[0];
}

/** 1 when the pair (i, j) (1-based DOFs) is in a list like "15 24". */
static inline int gwt_pair_listed(const char *list, int i, int j)
{
    for (const char *c = list; c[0] && c[1]; c += (c[2] ? 3 : 2))
        if (c[0] - '0' == i && c[1] - '0' == j)
            return 1;
    return 0;
}

/* ---- the synthetic passive MIMO kernel ------------------------------------ */

#define GWT_NW 240 /* frequencies of the synthetic data */
/* the active DOFs: surge, heave, pitch */
#define GWT_MASK (GW_DOF_SURGE | GW_DOF_HEAVE | GW_DOF_PITCH)
static const int gwt_dofs[3] = {0, 2, 4};

typedef struct gwt_truth {
    double a[2], z[2], w[2];
    double M[2][9]; /* symmetric PD, over gwt_dofs[] */
    double ainf[36];
} gwt_truth;

/** The two-mode truth; coupling_boost scales the surge-pitch coupling of
 *  both M_m (1: passive; each K_ii stays passive whatever the boost, the
 *  Hermitian part turns indefinite when it is large enough). */
static inline void gwt_truth_init(gwt_truth *t, double coupling_boost)
{
    memset(t, 0, sizeof(*t));
    t->a[0] = 2.0e5;
    t->z[0] = 0.45;
    t->w[0] = 0.9;
    t->a[1] = 7.0e4;
    t->z[1] = 0.3;
    t->w[1] = 2.1;
    /* M = L L^T with scales 1 (surge), 3 (heave), 10 (pitch, a lever arm) */
    const double L0[9] = {1.0, 0.0, 0.0, 0.4, 2.8, 0.0, 6.0, 1.5, 7.0};
    const double L1[9] = {0.8, 0.0, 0.0, -0.5, 2.0, 0.0, -5.0, 3.0, 6.0};
    for (int m = 0; m < 2; ++m) {
        const double *L = m ? L1 : L0;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                double v = 0.0;
                for (int k = 0; k < 3; ++k)
                    v += L[i * 3 + k] * L[j * 3 + k];
                t->M[m][i * 3 + j] = v;
            }
    }
    for (int m = 0; m < 2; ++m) {
        t->M[m][0 * 3 + 2] *= coupling_boost;
        t->M[m][2 * 3 + 0] *= coupling_boost;
    }
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            t->ainf[gwt_dofs[i] * 6 + gwt_dofs[j]] = 1.0e4 * (i == j ? 3.0 + i : 0.5);
}

/** K_ij(s) of the truth, i, j indexing gwt_dofs[]. */
static inline double complex gwt_kt(const gwt_truth *t, int i, int j, double complex s)
{
    double complex v = 0.0;
    for (int m = 0; m < 2; ++m)
        v += t->M[m][i * 3 + j] * t->a[m] * s /
             (s * s + 2.0 * t->z[m] * t->w[m] * s + t->w[m] * t->w[m]);
    return v;
}

/** The truth's four poles: -z_m w_m +- j w_m sqrt(1 - z_m^2), m = 0, 1. */
static inline void gwt_true_poles(const gwt_truth *t, double complex pole[4])
{
    for (int m = 0; m < 2; ++m) {
        double sg = t->z[m] * t->w[m], wd = t->w[m] * sqrt(1.0 - t->z[m] * t->z[m]);
        pole[2 * m] = -sg + I * wd;
        pole[2 * m + 1] = -sg - I * wd;
    }
}

typedef struct gwt_data {
    double omega[GWT_NW], A[GWT_NW * 36], B[GWT_NW * 36];
} gwt_data;

/** The truth sampled at GWT_NW log-spaced frequencies 0.05..10 rad/s:
 *  B = Re K, A = A_inf + Im K / w over the active DOFs, zero elsewhere.
 *  Heap-allocated (free() it); fails the test when out of memory. */
static inline gwt_data *gwt_data_new(const gwt_truth *t)
{
    gwt_data *d = malloc(sizeof(*d));
    assert_non_null(d);
    memset(d, 0, sizeof(*d));
    for (int q = 0; q < GWT_NW; ++q) {
        double w = 0.05 * pow(10.0 / 0.05, q / (double)(GWT_NW - 1));
        d->omega[q] = w;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                double complex k = gwt_kt(t, i, j, I * w);
                size_t e = (size_t)q * 36 + (size_t)(gwt_dofs[i] * 6 + gwt_dofs[j]);
                d->B[e] = creal(k);
                d->A[e] = t->ainf[gwt_dofs[i] * 6 + gwt_dofs[j]] + cimag(k) / w;
            }
    }
    return d;
}

/** K(jw) (6x6, row-major) of a stacked state space: C (jwI - A)^{-1} B. */
static inline void gwt_ss_eval(const gw_radiation_mimo *v, double w, double complex *K)
{
    size_t n = v->order;
    lapack_complex_double *M = calloc(n * n, sizeof(*M)), *X = calloc(n * 6, sizeof(*X));
    lapack_int *piv = calloc(n, sizeof(*piv));
    assert_non_null(M);
    assert_non_null(X);
    assert_non_null(piv);
    for (size_t r = 0; r < n; ++r) {
        for (size_t c = 0; c < n; ++c)
            M[r + c * n] = (r == c ? I * w : 0.0) - v->a[r * n + c];
        for (size_t c = 0; c < 6; ++c)
            X[r + c * n] = v->b[r * 6 + c];
    }
    assert_int_equal(LAPACKE_zgesv(LAPACK_COL_MAJOR, (lapack_int)n, 6, M, (lapack_int)n, piv, X,
                                   (lapack_int)n),
                     0);
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
            double complex s = 0.0;
            for (size_t r = 0; r < n; ++r)
                s += v->c[(size_t)i * n + r] * X[r + (size_t)j * n];
            K[i * 6 + j] = s;
        }
    free(M);
    free(X);
    free(piv);
}

/** gwi_radfit_mimo_fit on the synthetic data: every point, the truth's
 *  A_inf (known), the GWT_MASK DOFs; o may be NULL (the defaults). */
static inline gw_status gwt_fit(const gwt_data *d, const gwt_truth *t, const gw_radfit_params *p,
                                const gwi_mimo_opts *o, gw_radfit_mimo **f)
{
    return gwi_radfit_mimo_fit(GWT_NW, d->omega, d->A, d->B, t->ainf, GWT_MASK, p, o, f);
}

/* ---- the raw six-DOF BEM files, pair by pair ------------------------------ */

typedef struct gwt_bem_data {
    size_t n;
    double *omega, *A, *B; /* n, n x 36, n x 36 */
    double ainf[36];
    int has_ainf;
} gwt_bem_data;

/** Loads ../shared/data/<rel> pair by pair (a pair the file lacks is zero by
 *  symmetry, gw_hydro_load's GW_EINVAL). Returns 0, d zeroed, when the file
 *  is absent or needs a reader this build lacks (GW_EUNSUP): treat as absent
 *  data. Free with gwt_bem_data_free. */
static inline int gwt_bem_data_load(const char *rel, gwt_bem_data *d)
{
    char path[1024];
    if (!gw_test_data_path(path, sizeof(path), rel))
        return 0;
    memset(d, 0, sizeof(*d));
    for (int i = 1; i <= 6; ++i)
        for (int j = 1; j <= 6; ++j) {
            gw_hydro_load_params lp;
            gw_hydro_load_params_init(&lp);
            lp.dof_i = i;
            lp.dof_j = j;
            gw_hydro *h = NULL;
            gw_status st = gw_hydro_load(path, &lp, &h);
            if (st == GW_EUNSUP) { /* a NetCDF file in a build without libnetcdf */
                free(d->omega), free(d->A), free(d->B);
                memset(d, 0, sizeof(*d));
                return 0;
            }
            if (st != GW_OK) {
                /* pair absent from the file: zero by symmetry */
                assert_int_equal(st, GW_EINVAL);
                continue;
            }
            size_t n = gw_hydro_size(h);
            if (!d->omega) {
                d->n = n;
                d->omega = calloc(n, sizeof(double));
                d->A = calloc(n * 36, sizeof(double));
                d->B = calloc(n * 36, sizeof(double));
                assert_non_null(d->omega);
                assert_non_null(d->A);
                assert_non_null(d->B);
            }
            assert_int_equal(n, d->n);
            for (size_t q = 0; q < n; ++q) {
                double w, a, b;
                assert_int_equal(gw_hydro_get(h, q, &w, &a, &b), GW_OK);
                if (d->omega[q] != 0.0)
                    assert_true(d->omega[q] == w);
                d->omega[q] = w;
                d->A[q * 36 + (size_t)((i - 1) * 6 + j - 1)] = a;
                d->B[q * 36 + (size_t)((i - 1) * 6 + j - 1)] = b;
            }
            double ai;
            if (gw_hydro_ainf(h, &ai)) {
                d->ainf[(i - 1) * 6 + j - 1] = ai;
                d->has_ainf = 1;
            }
            gw_hydro_free(h);
        }
    assert_non_null(d->omega);
    return 1;
}

static inline void gwt_bem_data_free(gwt_bem_data *d)
{
    free(d->omega);
    free(d->A);
    free(d->B);
}

#endif /* GW_MIMO_H */
