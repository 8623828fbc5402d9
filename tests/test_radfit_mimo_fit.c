/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The MIMO radiation fit core (gwi_radfit_mimo_fit) on synthetic data from
 * a known passive MIMO kernel K(s) = sum_m M_m k_m(s), with k_m(s) =
 * a_m s / (s^2 + 2 z_m w_m s + w_m^2) passive SISO kernels and M_m
 * symmetric positive definite 3x3 matrices (surge, heave, pitch;
 * tests/support/gw_mimo.h), so
 * Re K(jw) = sum_m Re k_m(jw) M_m is positive definite for every w > 0:
 * - round trip: every pair's poles within 1e-6 relative, K(jw) within 1e-6
 *   of the truth, margin >= 0, no repair;
 * - gw_radfit_mimo_eval equals C (jwI - A)^{-1} B of the stacked state space
 *   (LAPACK zgesv, gwt_ss_eval), A is 1x1/2x2 block diagonal, B has one input per state;
 * - a model with each K_ii passive but the Hermitian part indefinite (one
 *   coupling scaled up): the check finds it (enforce_passivity = 0 reports a
 *   negative margin) and the repair fixes it (margin >= 0, lambda_min >= 0 on
 *   an independent grid, the diagonal pairs still R2 >= 0.98);
 * - a noisy coupling pair that cannot reach r2_min: kept, reported, warned;
 * - a pair model with a repeated pole (no modal residues) keeps its K(jw);
 * - bad input: statuses, outputs untouched, allocation failures.
 */
#include "gw_test.h"
#include "gw_mimo.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gyrowec/radfit.h>
#include "radfit/mimo_internal.h"

static void params(gw_radfit_params *p, double r2)
{
    gw_radfit_params_init(p);
    p->r2_min = r2;
    p->order_max = 8;
    p->ainf_mode = GW_AINF_KNOWN;
}

static void test_round_trip(void **state)
{
    (void)state;
    gwt_truth t;
    gwt_truth_init(&t, 1.0);
    gwt_data *d = gwt_data_new(&t);
    gw_radfit_params p;
    params(&p, 0.999999);
    gw_test_log lg;
    GW_TEST_LOG_INTO(p, lg);
    gw_radfit_mimo *f = NULL;
    assert_int_equal(gwt_fit(d, &t, &p, NULL, &f), GW_OK);
    assert_true(gw_test_log_contains(&lg, "MIMO passivity holds"));
    assert_false(f->repaired);
    double margin;
    assert_int_equal(gw_radfit_mimo_margin(f, &margin), GW_OK);
    assert_true(margin > 0.0);

    /* poles of every pair: the union of the two modes' poles */
    double complex tp[4];
    gwt_true_poles(&t, tp);
    for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) {
            const gwi_mimo_pair *pp = &f->pair[gwi_pair_index(gwt_dofs[a], gwt_dofs[b])];
            assert_int_equal(pp->state, GWI_PAIR_FITTED);
            assert_int_equal(pp->n, 4);
            for (int k = 0; k < 4; ++k) {
                double best = INFINITY;
                for (size_t m = 0; m < pp->n; ++m)
                    best = fmin(best, cabs(pp->pole[m] - tp[k]) / cabs(tp[k]));
                assert_true(best < 1e-6);
            }
            gw_radfit_quality q = {.struct_size = sizeof q};
            assert_int_equal(
                gw_radfit_mimo_pair_quality(f, gwt_dofs[a] + 1, gwt_dofs[b] + 1, &q), GW_OK);
            assert_true(q.r2_added_mass > 0.999999 && q.r2_damping > 0.999999);
            assert_true(q.max_pole_real < 0.0);
        }
    /* pairs outside the mask are reported dropped */
    gw_radfit_quality q = {.struct_size = sizeof q};
    assert_int_equal(gw_radfit_mimo_pair_quality(f, 2, 2, &q), GW_ESTATE);
    assert_int_equal(gw_radfit_mimo_pair_quality(f, 1, 2, &q), GW_ESTATE);
    assert_int_equal(gw_radfit_mimo_pair_quality(f, 0, 2, &q), GW_ESIZE);
    assert_int_equal(gw_radfit_mimo_pair_quality(f, 1, 7, &q), GW_ESIZE);

    /* K(jw) against the truth, and against the stacked state space */
    gw_radiation_mimo v;
    memset(&v, 0, sizeof(v));
    v.struct_size = sizeof(v);
    assert_int_equal(gw_radfit_mimo_radiation(f, &v), GW_OK);
    assert_int_equal(v.order, 3 * 4 + 3 * 2 * 4); /* 3 diagonal + 3 coupling pairs (two copies) */
    for (size_t r = 0; r < v.order; ++r) {
        int nb = 0;
        for (size_t c = 0; c < 6; ++c)
            nb += v.b[r * 6 + c] != 0.0;
        assert_true(nb <= 1); /* each state is driven by one DOF velocity */
        for (size_t c = 0; c < v.order; ++c) {
            size_t lo = r > 0 && v.a[r * v.order + r - 1] != 0.0 ? r - 1 : r;
            if (c + 1 < lo || c > r + 1)
                assert_true(v.a[r * v.order + c] == 0.0); /* 1x1 / 2x2 blocks only */
        }
    }
    for (int g = 0; g < 41; ++g) {
        double w = 0.01 * pow(10.0, g / 10.0);
        double re[36], im[36];
        assert_int_equal(gw_radfit_mimo_eval(f, w, re, im), GW_OK);
        double complex Kss[36];
        gwt_ss_eval(&v, w, Kss);
        double kn = 0.0;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                kn = fmax(kn, cabs(gwt_kt(&t, a, b, I * w)));
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) {
                double complex ke = re[i * 6 + j] + I * im[i * 6 + j];
                double complex tr = 0.0;
                int ai = -1, bj = -1;
                for (int a = 0; a < 3; ++a) {
                    if (gwt_dofs[a] == i)
                        ai = a;
                    if (gwt_dofs[a] == j)
                        bj = a;
                }
                if (ai >= 0 && bj >= 0)
                    tr = gwt_kt(&t, ai, bj, I * w);
                assert_true(cabs(ke - tr) <= 1e-6 * kn);
                assert_true(cabs(ke - Kss[i * 6 + j]) <= 1e-10 * kn);
            }
    }
    double ai[36];
    assert_int_equal(gw_radfit_mimo_ainf(f, ai), GW_OK);
    for (int e = 0; e < 36; ++e)
        assert_true(ai[e] == t.ainf[e]);
    gw_radfit_mimo_free(f);
    free(d);
}

static void test_repair(void **state)
{
    (void)state;
    gwt_truth t;
    gwt_truth_init(&t, 2.5);
    gwt_data *d = gwt_data_new(&t);
    /* the truth is diagonally passive but not MIMO passive */
    double tmin = INFINITY;
    for (int g = 0; g < 400; ++g) {
        double w = 0.01 * pow(10.0, g / 100.0);
        double re[36] = {0}, im[36] = {0}, nrm;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
                double complex k = gwt_kt(&t, a, b, I * w);
                re[gwt_dofs[a] * 6 + gwt_dofs[b]] = creal(k);
                im[gwt_dofs[a] * 6 + gwt_dofs[b]] = cimag(k);
                if (a == b)
                    assert_true(creal(k) > 0.0);
            }
        tmin = fmin(tmin, gwt_herm_min(re, im, GWT_MASK, &nrm) / nrm);
    }
    print_message("  truth: min lambda / ||K|| = %.3g\n", tmin);
    assert_true(tmin < -1e-3);

    gw_radfit_params p;
    params(&p, 0.999);
    p.enforce_passivity = 0;
    gw_radfit_mimo *f = NULL;
    assert_int_equal(gwt_fit(d, &t, &p, NULL, &f), GW_OK);
    double margin;
    assert_int_equal(gw_radfit_mimo_margin(f, &margin), GW_OK);
    print_message("  unrepaired fit: margin %.3g\n", margin);
    assert_true(margin < -1e-3); /* the check finds it */
    gw_radfit_mimo_free(f);

    p.enforce_passivity = 1;
    gw_test_log lg;
    GW_TEST_LOG_INTO(p, lg);
    f = NULL;
    assert_int_equal(gwt_fit(d, &t, &p, NULL, &f), GW_OK);
    assert_true(gw_test_log_contains(&lg, "VIOLATED"));
    assert_true(f->repaired);
    assert_int_equal(gw_radfit_mimo_margin(f, &margin), GW_OK);
    assert_true(margin >= 0.0);
    double lmin = INFINITY, kmax = 0.0;
    for (int g = 0; g < 3001; ++g) {
        double w = 0.0003 * pow(1000.0 / 0.0003, g / 3000.0);
        double re[36], im[36], nrm;
        assert_int_equal(gw_radfit_mimo_eval(f, w, re, im), GW_OK);
        lmin = fmin(lmin, gwt_herm_min(re, im, GWT_MASK, &nrm));
        kmax = fmax(kmax, nrm);
    }
    assert_true(lmin >= 0.0);
    for (int a = 0; a < 3; ++a) {
        gw_radfit_quality q = {.struct_size = sizeof q};
        assert_int_equal(gw_radfit_mimo_pair_quality(f, gwt_dofs[a] + 1, gwt_dofs[a] + 1, &q),
                         GW_OK);
        print_message("  repaired (%d,%d): R2_A %.5f R2_B %.5f\n", gwt_dofs[a] + 1, gwt_dofs[a] + 1,
                      q.r2_added_mass, q.r2_damping);
        assert_true(q.r2_added_mass >= 0.98 && q.r2_damping >= 0.98); /* physics.md section 9 */
        assert_true(q.passivity_margin >= 0.0);
    }
    gw_radfit_quality q = {.struct_size = sizeof q};
    assert_int_equal(gw_radfit_mimo_pair_quality(f, 1, 5, &q), GW_OK);
    print_message("  repaired (1,5): R2_A %.5f R2_B %.5f\n", q.r2_added_mass, q.r2_damping);
    assert_true(q.r2_damping < 0.999); /* the indefinite coupling had to change */
    gw_radfit_mimo_free(f);
    free(d);
}

/* a coupling pair with 3 % noise cannot reach r2_min: kept with its quality
   and a warning, the rest of the fit unaffected */
static void test_noisy_coupling(void **state)
{
    (void)state;
    gwt_truth t;
    gwt_truth_init(&t, 1.0);
    gwt_data *d = gwt_data_new(&t);
    unsigned long long x = 12345u;
    double smax = 0.0;
    for (int q = 0; q < GWT_NW; ++q)
        smax = fmax(smax, cabs(gwt_kt(&t, 1, 2, I * d->omega[q])));
    for (int q = 0; q < GWT_NW; ++q)
        for (int c = 0; c < 2; ++c) {
            x = x * 6364136223846793005ull + 1442695040888963407ull;
            double u = (double)(x >> 11) / 9007199254740992.0 - 0.5;
            double dv = 0.06 * smax * u;
            size_t e1 = (size_t)q * 36 + 2 * 6 + 4, e2 = (size_t)q * 36 + 4 * 6 + 2;
            if (c == 0) {
                d->B[e1] += dv;
                d->B[e2] += dv;
            } else {
                d->A[e1] += dv / d->omega[q];
                d->A[e2] += dv / d->omega[q];
            }
        }
    gw_radfit_params p;
    params(&p, 0.999);
    gw_test_log lg;
    GW_TEST_LOG_INTO(p, lg);
    gw_radfit_mimo *f = NULL;
    assert_int_equal(gwt_fit(d, &t, &p, NULL, &f), GW_OK);
    assert_true(gw_test_log_contains(&lg, "WARNING pair (3,5)"));
    gw_radfit_quality q = {.struct_size = sizeof q};
    assert_int_equal(gw_radfit_mimo_pair_quality(f, 3, 5, &q), GW_OK);
    print_message("  noisy (3,5): R2_A %.4f R2_B %.4f\n", q.r2_added_mass, q.r2_damping);
    assert_true(fmin(q.r2_added_mass, q.r2_damping) < 0.999);
    assert_true(q.max_pole_real < 0.0);
    for (int a = 0; a < 3; ++a) {
        assert_int_equal(gw_radfit_mimo_pair_quality(f, gwt_dofs[a] + 1, gwt_dofs[a] + 1, &q),
                         GW_OK);
        assert_true(q.r2_added_mass >= 0.999 && q.r2_damping >= 0.999);
    }
    double margin;
    assert_int_equal(gw_radfit_mimo_margin(f, &margin), GW_OK);
    assert_true(margin >= 0.0);
    gw_radfit_mimo_free(f);
    free(d);
}

/* a pair model with a repeated pole (no modal residues): poles separated,
   residues fitted, K(jw) kept */
static void test_repeated_pole(void **state)
{
    (void)state;
    const double num[3] = {5.0, 15.0, 0.0};      /* 5 s^2 + 15 s */
    const double den[4] = {1.0, 4.0, 5.0, 2.0};  /* (s + 1)^2 (s + 2) */
    gw_radfit *g = NULL;
    assert_int_equal(gw_radfit_from_tf(3, num, den, 0.0, &g), GW_OK);
    assert_int_equal(g->modal, 0); /* the branch under test */
    double w[60];
    for (int i = 0; i < 60; ++i)
        w[i] = 0.05 * pow(400.0, i / 59.0);
    gwi_mimo_pair pp;
    memset(&pp, 0, sizeof(pp));
    assert_int_equal(gwi_mimo_pair_from_radfit(g, 60, w, &pp), GW_OK);
    assert_int_equal(pp.n, 3);
    double worst = 0.0;
    for (int i = 0; i < 200; ++i) {
        double om = 0.01 * pow(1e4, i / 199.0), kr, ki;
        assert_int_equal(gw_radfit_kernel(g, om, &kr, &ki), GW_OK);
        double complex k = 0.0;
        for (size_t m = 0; m < pp.n; ++m)
            k += pp.res[m] / (I * om - pp.pole[m]);
        worst = fmax(worst, cabs(k - (kr + I * ki)) / cabs(kr + I * ki));
    }
    print_message("  repeated pole: max relative error of K %.2g\n", worst);
    assert_true(worst < 1e-5); /* poles moved by 1e-6 relative */
    gw_radfit_free(g);
}

static void test_bad_input(void **state)
{
    (void)state;
    gwt_truth t;
    gwt_truth_init(&t, 1.0);
    gwt_data *d = gwt_data_new(&t);
    gw_radfit_params p;
    params(&p, 0.99);
    gw_radfit_mimo *sentinel = (gw_radfit_mimo *)&p, *f = sentinel;
    assert_int_equal(gwi_radfit_mimo_fit(GWT_NW, NULL, d->A, d->B, t.ainf, GWT_MASK, &p, NULL, &f),
                     GW_EINVAL);
    assert_int_equal(gwt_fit(d, &t, NULL, NULL, &f), GW_EINVAL);
    assert_int_equal(gwi_radfit_mimo_fit(GWT_NW, d->omega, d->A, d->B, t.ainf, 0, &p, NULL, &f),
                     GW_EINVAL);
    assert_int_equal(gwi_radfit_mimo_fit(GWT_NW, d->omega, d->A, d->B, t.ainf, 0x40, &p, NULL, &f),
                     GW_EINVAL);
    assert_int_equal(gwi_radfit_mimo_fit(3, d->omega, d->A, d->B, t.ainf, GWT_MASK, &p, NULL, &f),
                     GW_ESIZE);
    assert_int_equal(
        gwi_radfit_mimo_fit(GWT_NW, d->omega, d->A, d->B, NULL, GWT_MASK, &p, NULL, &f), GW_ESTATE);
    gw_radfit_params bad = p;
    bad.struct_size = 3;
    assert_int_equal(gwt_fit(d, &t, &bad, NULL, &f), GW_EINVAL);
    bad = p;
    bad.r2_min = 2.0;
    assert_int_equal(gwt_fit(d, &t, &bad, NULL, &f), GW_EINVAL);
    double keep = d->B[10 * 36 + 2 * 6 + 4];
    d->B[10 * 36 + 2 * 6 + 4] = NAN; /* heave-pitch, active */
    assert_int_equal(gwt_fit(d, &t, &p, NULL, &f), GW_ENONFINITE);
    d->B[10 * 36 + 2 * 6 + 4] = keep;
    d->B[10 * 36 + 1 * 6 + 1] = NAN; /* sway: not active, not read */
    keep = d->omega[7];
    d->omega[7] = d->omega[6];
    assert_int_equal(gwt_fit(d, &t, &p, NULL, &f), GW_EINVAL);
    d->omega[7] = keep;
    assert_ptr_equal(f, sentinel);

    /* allocation failures: a clean status, nothing returned */
    gw_status st = GW_ENOMEM;
    for (long k = 1; st == GW_ENOMEM && k < 5000; k += 7) {
        f = sentinel;
        gw_alloc_fail_nth(k);
        st = gwi_radfit_mimo_fit(GWT_NW, d->omega, d->A, d->B, t.ainf, GW_DOF_HEAVE | GW_DOF_PITCH,
                                 &p, NULL, &f);
        gw_alloc_fail_nth(0);
        if (st == GW_ENOMEM)
            assert_ptr_equal(f, sentinel);
    }
    assert_int_equal(st, GW_OK);
    assert_true(f != sentinel);

    /* accessors */
    double re[36], im[36], m;
    gw_radiation_mimo v;
    memset(&v, 0, sizeof(v));
    assert_int_equal(gw_radfit_mimo_radiation(f, &v), GW_EINVAL); /* struct_size unset */
    assert_int_equal(gw_radfit_mimo_radiation(NULL, &v), GW_EINVAL);
    assert_int_equal(gw_radfit_mimo_eval(f, NAN, re, im), GW_ENONFINITE);
    assert_int_equal(gw_radfit_mimo_eval(NULL, 1.0, re, im), GW_EINVAL);
    assert_int_equal(gw_radfit_mimo_eval(f, 1.0, NULL, im), GW_EINVAL);
    assert_int_equal(gw_radfit_mimo_margin(NULL, &m), GW_EINVAL);
    assert_int_equal(gw_radfit_mimo_margin(f, NULL), GW_EINVAL);
    assert_int_equal(gw_radfit_mimo_ainf(f, NULL), GW_EINVAL);
    assert_int_equal(gw_radfit_mimo_pair_quality(f, 3, 5, NULL), GW_EINVAL);
    gw_radfit_mimo_free(f);
    gw_radfit_mimo_free(NULL);
    free(d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round_trip),
        cmocka_unit_test(test_repair),
        cmocka_unit_test(test_noisy_coupling),
        cmocka_unit_test(test_repeated_pole),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
