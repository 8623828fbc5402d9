/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The minimal (Gilbert 1963) realisation of a shared-pole MIMO model and
 * the rank reduction of GW_RADFIT_VECFIT (lib/radfit/mimo_rank.c), on a
 * synthetic kernel over surge, heave, pitch with known shared poles and
 * residue matrices of known rank (tests/support/gw_mimo.h, its M_m made
 * rank 1 and rank 2, positive semidefinite: passive by construction):
 * - the Takagi factorisation of a complex symmetric 3x3 reproduces it to
 *   1e-12 with singular values descending;
 * - the exact residues realised: states = sum over poles of 2 rank(R_k)
 *   (+ rank for a real pole; one indefinite real-pole term added to reach
 *   the sign branch) against DOFs x poles for the per-column realisation,
 *   A block diagonal (1x1 / 2x2), C (jwI - A)^{-1} B equal to the residue
 *   model to 1e-10 of max|K| on a grid;
 * - the repair's map from the terms' scalars to the residue parameters
 *   (a reduced group beside a free one) reproduces t u u^T exactly;
 * - the whole fit, noise-free, with vf_rank_tol = 1e-5: the fitted residues'
 *   negligible terms dropped and the kept scalars refitted, states = sum of
 *   the true ranks (6, against 12 per column), the state space within 1e-6
 *   of the truth's max|K| (stated tolerance; measured 1.4e-15), passive; the
 *   default (lossless, vf_rank_tol = 0) reproduces its residue model to
 *   1e-10 (measured: 6 states there too, the fit's residues being rank
 *   deficient to 1e-9 relative).
 */
#include "gw_test.h"
#include "gw_mimo.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>
#include <gyrowec/radfit.h>
#include "radfit/mimo_internal.h"

static void test_takagi(void **state)
{
    (void)state;
    double complex R[9], U[9];
    double sig[3];
    const double re[9] = {1.0, 0.3, -0.7, 0.3, 2.0, 0.25, -0.7, 0.25, 0.5};
    const double im[9] = {0.2, -0.4, 0.1, -0.4, 0.9, 0.6, 0.1, 0.6, -1.1};
    for (int k = 0; k < 9; ++k)
        R[k] = re[k] + I * im[k];
    assert_int_equal(gwi_mimo_takagi(3, R, 0, sig, U), 0);
    assert_true(sig[0] >= sig[1] && sig[1] >= sig[2] && sig[2] >= 0.0);
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            double complex v = 0.0;
            for (int i = 0; i < 3; ++i)
                v += sig[i] * U[a + i * 3] * U[b + i * 3];
            assert_true(cabs(v - R[a + b * 3]) <= 1e-12 * sig[0]);
        }
}

/* the truth with M_0 = v v^T (rank 1), M_1 = rank 2 (PSD) */
static void low_rank_truth(gwt_truth *t)
{
    gwt_truth_init(t, 1.0);
    const double v[3] = {1.0, 2.5, 8.0};
    const double L[6] = {0.8, 0.0, -0.5, 2.0, -5.0, 3.0}; /* 3 x 2 */
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            t->M[0][i * 3 + j] = v[i] * v[j];
            t->M[1][i * 3 + j] = L[i * 2] * L[j * 2] + L[i * 2 + 1] * L[j * 2 + 1];
        }
}

/* the residue model of f: max |K| and the largest |K_ss - K_f| on a grid */
static void ss_vs_model(const gw_radfit_mimo *f, double *kmax, double *dmax)
{
    gw_radiation_mimo v = {.struct_size = sizeof v};
    assert_int_equal(gw_radfit_mimo_radiation(f, &v), GW_OK);
    *kmax = 0.0;
    *dmax = 0.0;
    for (int g = 0; g <= 400; ++g) {
        double w = 0.01 * pow(2000.0, g / 400.0), re[36], im[36];
        double complex K[36];
        assert_int_equal(gw_radfit_mimo_eval(f, w, re, im), GW_OK);
        gwt_ss_eval(&v, w, K);
        for (int e = 0; e < 36; ++e) {
            *kmax = fmax(*kmax, hypot(re[e], im[e]));
            *dmax = fmax(*dmax, cabs(K[e] - (re[e] + I * im[e])));
        }
    }
}

static void test_gilbert_exact(void **state)
{
    (void)state;
    gwt_truth t;
    low_rank_truth(&t);
    gw_radfit_mimo *f = calloc(1, sizeof(*f));
    assert_non_null(f);
    f->mask = GWT_MASK;
    double complex tp[4];
    gwt_true_poles(&t, tp);
    /* a real pole with an indefinite rank-one residue -2 u u^T (only the
       realisation's sign branch; passivity is not the point here) */
    const double u[3] = {0.5, -1.0, 2.0};
    for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) {
            gwi_mimo_pair *pp = &f->pair[gwi_pair_index(gwt_dofs[a], gwt_dofs[b])];
            pp->state = GWI_PAIR_FITTED;
            pp->n = 5;
            pp->group = 0;
            for (int m = 0; m < 4; ++m) {
                int mode = m / 2;
                pp->pole[m] = tp[m];
                pp->res[m] = t.M[mode][a * 3 + b] * t.a[mode] * tp[m] / (tp[m] - conj(tp[m]));
            }
            pp->pole[4] = -3.0;
            pp->res[4] = -2.0e4 * u[a] * u[b];
        }
    for (int i = 0; i < 6; ++i)
        f->ds[i] = 1.0;
    assert_int_equal(gwi_mimo_stack_gilbert(f), GW_OK);
    /* 2 x 1 + 2 x 2 + 1 = 7 states; per column 3 DOFs x 5 poles */
    assert_int_equal(f->order, 7);
    assert_int_equal(f->order_columns, 15);
    /* block diagonal A: 1x1 / 2x2 */
    size_t n = f->order;
    for (size_t r = 0; r < n; ++r)
        for (size_t c = 0; c < n; ++c)
            if (r / 2 != c / 2 || r >= 6 || c >= 6)
                if (r != c)
                    assert_true(f->a[r * n + c] == 0.0);
    double kmax, dmax;
    ss_vs_model(f, &kmax, &dmax);
    print_message("exact residues: 7 states, max|K_ss - K| / max|K| = %.3g\n", dmax / kmax);
    assert_true(dmax <= 1e-10 * kmax);
    gw_radfit_mimo_free(f);
}

static void test_rank_fit(void **state)
{
    (void)state;
    gwt_truth t;
    low_rank_truth(&t);
    gwt_data *d = gwt_data_new(&t);
    gw_radfit_params p;
    gw_radfit_params_init(&p);
    p.r2_min = 0.999;
    p.order_min = 4;
    p.order_max = 4;
    p.ainf_mode = GW_AINF_KNOWN;
    gwi_mimo_opts o;
    gwi_mimo_opts_init(&o);
    o.method = GW_RADFIT_VECFIT;
    gw_radfit_mimo *f = NULL;
    /* default: lossless, the fit's residues are numerically full rank */
    assert_int_equal(gwt_fit(d, &t, &p, &o, &f), GW_OK);
    gw_radfit_mimo_quality q = {.struct_size = sizeof q};
    assert_int_equal(gw_radfit_mimo_get_quality(f, &q), GW_OK);
    size_t lossless = q.states;
    double kmax, dmax;
    ss_vs_model(f, &kmax, &dmax);
    assert_true(dmax <= 1e-10 * kmax);
    gw_radfit_mimo_free(f);
    f = NULL;
    /* the rank reduction */
    o.vf_rank_tol = 1e-5;
    assert_int_equal(gwt_fit(d, &t, &p, &o, &f), GW_OK);
    assert_int_equal(gw_radfit_mimo_get_quality(f, &q), GW_OK);
    print_message("rank-reduced fit: %zu states (lossless %zu, per column 12)\n", q.states, lossless);
    assert_int_equal(q.states, 6);
    assert_true(q.margin >= 0.0);
    gw_radiation_mimo v = {.struct_size = sizeof v};
    assert_int_equal(gw_radfit_mimo_radiation(f, &v), GW_OK);
    double em = 0.0, km = 0.0;
    for (int g = 0; g <= 400; ++g) {
        double w = 0.05 * pow(200.0, g / 400.0);
        double complex K[36];
        gwt_ss_eval(&v, w, K);
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
                double complex kt = gwt_kt(&t, a, b, I * w);
                km = fmax(km, cabs(kt));
                em = fmax(em, cabs(K[gwt_dofs[a] * 6 + gwt_dofs[b]] - kt));
            }
    }
    print_message("rank-reduced fit: max|K_ss - K_true| / max|K_true| = %.3g\n", em / km);
    assert_true(em <= 1e-6 * km);
    gw_radfit_mimo_free(f);
    free(d);
}

/* the repair's parameter map: a reduced group {surge, pitch} (one pole
   pair, one rank-one term: 2 scalars) beside a free heave pair (its own 2
   residue parameters): 4 columns; T t reproduces the residue parameters of
   t u u^T exactly; a term whose pairs are only partly parameters turns the
   structure off (0 columns) */
static void test_term_map(void **state)
{
    (void)state;
    gw_radfit_mimo *f = calloc(1, sizeof(*f));
    assert_non_null(f);
    const double complex p = -0.4 + 1.1 * I;
    const int g[2] = {0, 4};
    for (int a = 0; a < 2; ++a)
        for (int b = a; b < 2; ++b) {
            gwi_mimo_pair *pp = &f->pair[gwi_pair_index(g[a], g[b])];
            pp->state = GWI_PAIR_FITTED;
            pp->n = 2;
            pp->pole[0] = p;
            pp->pole[1] = conj(p);
        }
    gwi_mimo_pair *ph = &f->pair[gwi_pair_index(2, 2)];
    ph->state = GWI_PAIR_FITTED;
    ph->n = 2;
    ph->pole[0] = -1.0 + 2.0 * I;
    ph->pole[1] = conj(ph->pole[0]);
    f->nterm = 1;
    f->term[0].group = 0;
    f->term[0].m = 0;
    f->term[0].dofs = (1u << 0) | (1u << 4);
    f->term[0].u[0] = 0.6 + 0.2 * I;
    f->term[0].u[4] = -0.3 + 0.7 * I;
    size_t off[21], npar = 0;
    for (size_t pi = 0; pi < 21; ++pi) {
        off[pi] = SIZE_MAX;
        if (f->pair[pi].state == GWI_PAIR_FITTED) {
            off[pi] = npar;
            npar += f->pair[pi].n;
        }
    }
    assert_int_equal(npar, 8);
    double *T = calloc(npar * (npar + 2 * GWI_MIMO_TERMS), sizeof(double));
    assert_non_null(T);
    size_t nt = gwi_mimo_term_map(f, off, npar, T);
    assert_int_equal(nt, 4);
    /* t = 1.5 - 0.5j on the term, (0.3, -0.2) on heave's parameters */
    const double t[4] = {1.5, -0.5, 0.3, -0.2};
    double th[8] = {0};
    for (size_t r = 0; r < npar; ++r)
        for (size_t c = 0; c < nt; ++c)
            th[r] += T[r + c * npar] * t[c];
    for (int a = 0; a < 2; ++a)
        for (int b = a; b < 2; ++b) {
            size_t o = off[gwi_pair_index(g[a], g[b])];
            double complex r = (1.5 - 0.5 * I) * f->term[0].u[g[a]] * f->term[0].u[g[b]];
            assert_true(fabs(th[o] - creal(r)) <= 1e-15 && fabs(th[o + 1] - cimag(r)) <= 1e-15);
        }
    size_t oh = off[gwi_pair_index(2, 2)];
    assert_true(th[oh] == 0.3 && th[oh + 1] == -0.2);
    /* pitch-pitch not a parameter: the term applies to part of its pairs */
    off[gwi_pair_index(4, 4)] = SIZE_MAX;
    assert_int_equal(gwi_mimo_term_map(f, off, npar, T), 0);
    free(T);
    gw_radfit_mimo_free(f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_takagi),
        cmocka_unit_test(test_gilbert_exact),
        cmocka_unit_test(test_rank_fit),
        cmocka_unit_test(test_term_map),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
