/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gw_radfit_identify on every shared BEM / strip-theory dataset: each model
 * must be stable and passive with R^2 >= 0.99 for A and for B on a sensible
 * band; the FPSO A_inf estimate must match the WAMIT value (3.9154e11) within
 * 0.5 % (Perez & Fossen 2008 published 3.919e11); the cylinder and ellipsoid
 * estimates must match the WAMIT A_inf of the same body; the S175 data, on
 * which an unconstrained fit is unstable at every order 4..7, must give a
 * stable passive model; NEMOH's irregular-frequency spike and negative
 * damping must be reported and removed. The reported R^2 is recomputed here
 * from gw_radfit_eval, and k_hat(t) is compared with the non-parametric k(t).
 */
#include "gw_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gyrowec/radfit.h>

static gw_hydro *load(const char *rel)
{
    char path[1024];
    assert_non_null(gw_test_data_path(path, sizeof(path), rel));
    gw_hydro_load_params lp;
    gw_assert_ok(gw_hydro_load_params_init(&lp));
    gw_hydro *h = NULL;
    gw_assert_ok(gw_hydro_load(path, &lp, &h));
    return h;
}

typedef struct expect {
    const char *file;
    double wmax;       /* band top, 0 = all */
    gw_ainf_mode mode;
    double ainf_ref;   /* reference A_inf (WAMIT of the same body), 0 = none */
    double ainf_rtol;
} expect;

/* R^2 of A and B recomputed from gw_radfit_eval on the band's points that
   carry physical damping (B >= 0). */
static void recompute_r2(const gw_hydro *h, const gw_radfit *f, double wlo, double whi,
                         double *r2a, double *r2b, size_t *cnt)
{
    size_t n = gw_hydro_size(h), m = 0;
    double ma = 0, mb = 0;
    for (size_t i = 0; i < n; ++i) {
        double w, a, b;
        gw_assert_ok(gw_hydro_get(h, i, &w, &a, &b));
        if (w < wlo || w > whi || b < 0)
            continue;
        ma += a;
        mb += b;
        m++;
    }
    ma /= (double)m;
    mb /= (double)m;
    double sa = 0, sb = 0, ea = 0, eb = 0;
    for (size_t i = 0; i < n; ++i) {
        double w, a, b, am, bm;
        gw_assert_ok(gw_hydro_get(h, i, &w, &a, &b));
        if (w < wlo || w > whi || b < 0)
            continue;
        gw_assert_ok(gw_radfit_eval(f, w, &am, &bm));
        sa += (a - ma) * (a - ma);
        sb += (b - mb) * (b - mb);
        ea += (a - am) * (a - am);
        eb += (b - bm) * (b - bm);
    }
    *r2a = 1 - ea / sa;
    *r2b = 1 - eb / sb;
    *cnt = m;
}

static gw_radfit *fit(const expect *e, gw_hydro **hout, gw_test_log *lg)
{
    gw_hydro *h = load(e->file);
    gw_radfit_params p;
    gw_assert_ok(gw_radfit_params_init(&p));
    p.omega_max = e->wmax;
    p.ainf_mode = e->mode;
    p.log = gw_test_log_fn;
    p.log_user = lg;
    gw_radfit *f = NULL;
    gw_status st = gw_radfit_identify(h, &p, &f);
    if (st != GW_OK)
        print_message("%s\n", lg->text);
    gw_assert_ok(st);
    gw_radfit_quality q = {.struct_size = sizeof(gw_radfit_quality)};
    gw_assert_ok(gw_radfit_get_quality(f, &q));
    print_message("  %-26s %-5s order %2zu  R2_A %.5f  R2_B %.5f  max Re p %.3g  margin %.2g  "
                  "pts %zu  band %.3g..%.3g  A_inf %.6g\n",
                  e->file, e->mode == GW_AINF_ESTIMATE ? "est" : e->mode == GW_AINF_KNOWN ? "known" : "auto", gw_radfit_order(f),
                  q.r2_added_mass, q.r2_damping, q.max_pole_real, q.passivity_margin,
                  q.points_used, q.omega_min, q.omega_max, gw_radfit_ainf(f));
    assert_true(q.max_pole_real < 0.0);
    assert_true(q.passivity_margin >= 0.0);
    assert_true(q.r2_added_mass >= 0.99);
    assert_true(q.r2_damping >= 0.99);
    double pr[GW_MAX_RAD_ORDER], pi[GW_MAX_RAD_ORDER];
    gw_assert_ok(gw_radfit_poles(f, pr, pi));
    for (size_t i = 0; i < gw_radfit_order(f); ++i)
        assert_true(pr[i] < 0.0);
    if (e->ainf_ref > 0.0)
        gw_assert_near(gw_radfit_ainf(f), e->ainf_ref, e->ainf_rtol, 0);
    /* quality report against an independent recomputation */
    double r2a, r2b;
    size_t cnt;
    recompute_r2(h, f, q.omega_min, q.omega_max, &r2a, &r2b, &cnt);
    if (cnt == q.points_used) {
        gw_assert_near(r2a, q.r2_added_mass, 1e-9, 1e-12);
        gw_assert_near(r2b, q.r2_damping, 1e-9, 1e-12);
    } else {
        /* spikes were removed: the recomputation includes them */
        assert_true(r2a >= 0.95 && r2b >= 0.95);
    }
    *hout = h;
    return f;
}

static void run(const expect *e)
{
    gw_test_log lg;
    memset(&lg, 0, sizeof(lg));
    gw_hydro *h = NULL;
    gw_radfit *f = fit(e, &h, &lg);
    gw_radfit_free(f);
    gw_hydro_free(h);
}

static void test_fpso(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    const expect k = {"hydro/fpso_wamit.csv", 0, GW_AINF_KNOWN, 3.915368e11, 0};
    run(&k);
    /* WAMIT A_inf 3.9154e11; Perez & Fossen 2008 Table 3 estimate 3.919e11 */
    const expect e = {"hydro/fpso_wamit.csv", 0, GW_AINF_ESTIMATE, 3.9154e11, 0.005};
    run(&e);
}

static void test_tanker(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    const expect k = {"hydro/tanker_wamit.csv", 3.2, GW_AINF_AUTO, 5.801047e11, 0};
    run(&k);
    const expect e = {"hydro/tanker_wamit.csv", 3.2, GW_AINF_ESTIMATE, 5.801047e11, 0.01};
    run(&e);
}

static void test_cylinders(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    const double ainf_wamit = 14.27116; /* WAMIT PER=0, rho = 1025 */
    const expect w1 = {"hydro/cylinder_wamit.csv", 0, GW_AINF_KNOWN, ainf_wamit, 0};
    run(&w1);
    const expect w2 = {"hydro/cylinder_wamit.csv", 0, GW_AINF_ESTIMATE, ainf_wamit, 0.01};
    run(&w2);
    /* AQWA (rho 1025) has no A_inf: the estimate must match WAMIT's */
    const expect a = {"hydro/cylinder_aqwa.csv", 0, GW_AINF_AUTO, ainf_wamit, 0.01};
    run(&a);
    /* NEMOH (rho 1000) below its first irregular frequency */
    const expect n = {"hydro/cylinder_nemoh.csv", 10.0, GW_AINF_AUTO, ainf_wamit * 1000.0 / 1025.0,
                      0.02};
    run(&n);
}

/* NEMOH on its whole range: the irregular-frequency spike at 10.36 rad/s and
   the 38 negative-damping points are removed and reported through the log. */
static void test_nemoh_bad_points(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    gw_test_log lg;
    memset(&lg, 0, sizeof(lg));
    const expect e = {"hydro/cylinder_nemoh.csv", 0, GW_AINF_AUTO, 14.27116 * 1000.0 / 1025.0,
                      0.02};
    gw_hydro *h = NULL;
    gw_radfit *f = fit(&e, &h, &lg);
    assert_true(gw_test_log_contains(&lg, "w = 10.36 rad/s: negative damping"));
    int neg = 0;
    for (const char *c = lg.text; (c = strstr(c, "negative damping")) != NULL; ++c)
        neg++;
    assert_int_equal(neg, 38);
    gw_radfit_quality q = {.struct_size = sizeof(gw_radfit_quality)};
    gw_assert_ok(gw_radfit_get_quality(f, &q));
    assert_true(q.points_used <= 525 - 38);
    gw_radfit_free(f);
    gw_hydro_free(h);
}

static void test_ellipsoid(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    /* Capytaine (rho 1000) vs the WAMIT run of the same geometry, 2.0990e5 */
    const expect e = {"hydro/ellipsoid_capytaine.csv", 0, GW_AINF_AUTO, 2.098975e5, 0.02};
    run(&e);
}

/* S175 strip theory: an unconstrained fit has an unstable pole at every order
   4..7 (as the data README reports); the enforced fit is stable and passive. */
static void test_s175(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    gw_hydro *h = load("hydro/s175_veres.csv");
    for (int o = 4; o <= 7; ++o) {
        gw_radfit_params p;
        gw_assert_ok(gw_radfit_params_init(&p));
        p.order_min = p.order_max = o;
        p.enforce_stability = 0;
        p.enforce_passivity = 0;
        p.r2_min = 0.5;
        gw_radfit *f = NULL;
        gw_assert_ok(gw_radfit_identify(h, &p, &f));
        gw_radfit_quality q = {.struct_size = sizeof(gw_radfit_quality)};
        gw_assert_ok(gw_radfit_get_quality(f, &q));
        print_message("  s175 naive order %d: max Re p = %.3g rad/s\n", o, q.max_pole_real);
        assert_true(q.max_pole_real > 0.0);
        gw_radfit_free(f);
    }
    gw_hydro_free(h);
    /* the Ogilvie estimate of the same data, as an independent reference */
    h = load("hydro/s175_veres.csv");
    double med;
    gw_assert_ok(gw_radfit_ogilvie_ainf(h, 0.3, 0, NULL, &med));
    gw_hydro_free(h);
    const expect e = {"hydro/s175_veres.csv", 0, GW_AINF_AUTO, med, 0.05};
    run(&e);
}

/* Ogilvie's A_inf and the identified k_hat(t) against the non-parametric
   k(t) on the FPSO. */
static void test_fpso_nonparametric(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    gw_test_log lg;
    memset(&lg, 0, sizeof(lg));
    const expect e = {"hydro/fpso_wamit.csv", 0, GW_AINF_KNOWN, 3.915368e11, 0};
    gw_hydro *h = NULL;
    gw_radfit *f = fit(&e, &h, &lg);
    double med;
    gw_assert_ok(gw_radfit_ogilvie_ainf(h, 0, 0, NULL, &med));
    print_message("  FPSO Ogilvie A_inf (median): %.6g (WAMIT 3.9154e11)\n", med);
    gw_assert_near(med, 3.915368e11, 0.005, 0);
    /* k_hat(t) vs the non-parametric k(t) in the L2 sense on 0..60 s. By
       Parseval ||k_hat - k||_2 = sqrt(2/pi) ||B_hat - B||_2, so the relative
       error follows the B misfit (R2_B) plus the model's 1/w^2 tail above the
       data (relative degree 1: k_hat(0+) = p_{n-1} != 0), which shows at t = 0. */
    enum { NT = 601 };
    double t[NT], k[NT];
    for (int i = 0; i < NT; ++i)
        t[i] = 0.1 * i;
    gw_assert_ok(gw_radfit_impulse_from_data(h, NT, t, k));
    double num = 0, den = 0;
    for (int i = 0; i < NT; ++i) {
        double kh;
        gw_assert_ok(gw_radfit_impulse(f, t[i], &kh));
        num += (kh - k[i]) * (kh - k[i]);
        den += k[i] * k[i];
    }
    double rel = sqrt(num / den);
    /* the same norm from the frequency side, (2/pi) int (B_hat - B_lin)^2 dw
       over [0, inf) with B_lin the piecewise-linear data (0 above the last
       point), relative to (2/pi) int B_lin^2 dw */
    size_t n = gw_hydro_size(h);
    double fn = 0, fd = 0, wp = 0, bp = 0;
    for (size_t i = 0; i < n; ++i) {
        double w, a, b;
        gw_assert_ok(gw_hydro_get(h, i, &w, &a, &b));
        for (int j = 1; j <= 40; ++j) {
            double u0 = wp + (w - wp) * (j - 1) / 40.0, u1 = wp + (w - wp) * j / 40.0;
            double l0 = bp + (b - bp) * (j - 1) / 40.0, l1 = bp + (b - bp) * j / 40.0;
            double am, b0 = 0, b1;
            if (u0 > 0)
                gw_assert_ok(gw_radfit_eval(f, u0, &am, &b0));
            gw_assert_ok(gw_radfit_eval(f, u1, &am, &b1));
            fn += 0.5 * (u1 - u0) * ((b0 - l0) * (b0 - l0) + (b1 - l1) * (b1 - l1));
            fd += 0.5 * (u1 - u0) * (l0 * l0 + l1 * l1);
        }
        wp = w;
        bp = b;
    }
    for (int j = 0; j < 4000; ++j) {
        double u0 = wp * pow(1000.0, j / 4000.0), u1 = wp * pow(1000.0, (j + 1) / 4000.0);
        double am, b0, b1;
        gw_assert_ok(gw_radfit_eval(f, u0, &am, &b0));
        gw_assert_ok(gw_radfit_eval(f, u1, &am, &b1));
        fn += 0.5 * (u1 - u0) * (b0 * b0 + b1 * b1);
    }
    double relw = sqrt(fn / fd);
    print_message("  FPSO ||k_hat - k|| / ||k||: %.4g from k(t) on 0..60 s, %.4g from B (Parseval)\n",
                  rel, relw);
    gw_assert_near(rel, relw, 0.05, 0);
    assert_true(rel < 0.1);
    gw_radfit_free(f);
    gw_hydro_free(h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fpso),      cmocka_unit_test(test_tanker),
        cmocka_unit_test(test_cylinders), cmocka_unit_test(test_nemoh_bad_points),
        cmocka_unit_test(test_ellipsoid), cmocka_unit_test(test_s175),
        cmocka_unit_test(test_fpso_nonparametric),
    };
    return gw_run_tests(tests);
}
