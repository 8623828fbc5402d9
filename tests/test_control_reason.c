/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Reasons of the controller's checks (issue 20): gw_control_params_check_reason
 * and gw_control_check_reason give exactly the status of the call they mirror
 * (gw_control_params_check, gw_control_create), the offending field relative
 * to the arguments and a reason; GW_OK gives ""; the inputs stay untouched.
 * And gw_control_update_dt, the controller told intervals (issue 25).
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <string.h>

#include <gyrowec/control.h>

static void expect_params(const gw_control_params *p, gw_status st, const char *field)
{
    gw_reason why = {"x", "x"};
    gw_control_params copy = *p;
    gw_assert_status(gw_control_params_check(p), st);
    gw_assert_status(gw_control_params_check_reason(p, &why), st);
    assert_string_equal(why.field, field);
    if (st == GW_OK)
        assert_string_equal(why.reason, "");
    else
        assert_true(strlen(why.reason) > 5);
    assert_memory_equal(&copy, p, sizeof copy);
}

static void test_params_reason(void **state)
{
    (void)state;
    gw_control_params p, q;
    gw_reason why;
    gw_control_params_init(&p);
    expect_params(&p, GW_OK, "");
    q = p; q.damping = -1;
    expect_params(&q, GW_EINVAL, "p.damping");
    q = p; q.damping = NAN;
    expect_params(&q, GW_ENONFINITE, "p.damping");
    q = p; q.mode = (gw_control_mode)5;
    expect_params(&q, GW_EINVAL, "p.mode");
    q = p; q.source = (gw_control_source)5;
    expect_params(&q, GW_EINVAL, "p.source");
    q = p; q.precession_limit = NAN;
    expect_params(&q, GW_ENONFINITE, "p.precession_limit");
    q = p; q.limit_onset = 1;
    expect_params(&q, GW_EINVAL, "p.limit_onset");
    q = p; q.half_periods = 7;
    expect_params(&q, GW_EINVAL, "p.half_periods");
    q = p; q.omega_max = q.omega_min;
    expect_params(&q, GW_EINVAL, "p.omega_max");
    q = p; q.hysteresis = 3;
    expect_params(&q, GW_EINVAL, "p.hysteresis");
    q = p; q.df_min = 0;
    expect_params(&q, GW_EINVAL, "p.df_min");
    q = p; q.reactive_scale = 2;
    expect_params(&q, GW_EINVAL, "p.reactive_scale");
    q = p; q.describing_function = 2;
    expect_params(&q, GW_EINVAL, "p.describing_function");
    q = p; q.mode = GW_CONTROL_TRACKING; /* omega_init unset */
    expect_params(&q, GW_EINVAL, "p.omega_init");
    q.omega_init = 3;
    expect_params(&q, GW_OK, "");
    q = p; q.struct_size = 8;
    expect_params(&q, GW_EINVAL, "p.struct_size");
    gw_assert_status(gw_control_params_check_reason(NULL, &why), GW_EINVAL);
    assert_string_equal(why.field, "p");
}

/* The create mirror: the status gw_control_create returns, and no handle. */
static void expect_create(const gw_control_params *p, const gw_hull_params *h, const gw_gyro_params *g,
                          gw_status st, const char *field)
{
    gw_reason why = {"x", "x"};
    gw_control *c = NULL;
    gw_status got = gw_control_create(p, h, g, &c);
    gw_assert_status(got, st);
    gw_control_free(c);
    gw_assert_status(gw_control_check_reason(p, h, g, &why), st);
    gw_assert_status(gw_control_check_reason(p, h, g, NULL), st);
    if (field[0] == '*') /* the field's prefix only (another module names the rest) */
        assert_true(strncmp(why.field, field + 1, strlen(field + 1)) == 0);
    else
        assert_string_equal(why.field, field);
    if (st == GW_OK)
        assert_string_equal(why.reason, "");
    else
        assert_true(strlen(why.reason) > 5);
}

static void test_create_reason(void **state)
{
    (void)state;
    gw_control_params p;
    gw_hull_params h, hb;
    gw_gyro_params g, gb;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    gw_control_params_init(&p);
    expect_create(&p, NULL, &g, GW_OK, "");
    p.mode = GW_CONTROL_TRACKING;
    p.omega_init = 3.7;
    expect_create(&p, &h, &g, GW_OK, "");
    expect_create(&p, NULL, &g, GW_EINVAL, "hull");
    expect_create(&p, &h, NULL, GW_EINVAL, "gyro");
    gb = g; gb.spin_inertia = -1;
    expect_create(&p, &h, &gb, GW_EINVAL, "*gyro");
    hb = h; hb.inertia = NAN;
    expect_create(&p, &hb, &g, GW_ENONFINITE, "*hull");
    p.damping_scale = 0;
    expect_create(&p, &h, &g, GW_EINVAL, "p.damping_scale");
    p.damping_scale = 1;
    /* H = J spin_speed so large that H^2 overflows */
    gb = g;
    gb.spin_inertia = (gw_real)(GW_TEST_FLOAT ? 1e20 : 1e160);
    gb.spin_speed = (gw_real)(GW_TEST_FLOAT ? 1e20 : 1e160);
    expect_create(&p, &h, &gb, GW_ENONFINITE, "gyro.spin_speed");
    hb = h;
    hb.struct_size = 8;
    expect_create(&p, &hb, &g, GW_EINVAL, "hull.struct_size");
    /* |Z_h| zero at a sample of the rule: no radiation memory or damping and
     * G = m w^2 at w = 1, m = I_h + I_eps = 2.5 + 1.5 = 4 (all exact), so
     * Z_h(1) = j (1 m - G/1) = 0 exactly in both precisions */
    {
        gw_hull_params hz;
        gw_gyro_params gz = g;
        _Alignas(GW_CONTROL_ALIGN) static unsigned char mem[GW_CONTROL_WORKSPACE_BYTES];
        gw_control *c = (gw_control *)&p; /* a sentinel: must stay */
        gw_hull_params_init(&hz);
        hz.inertia = (gw_real)2.5;
        hz.restoring = 4;
        gz.transverse_inertia = (gw_real)1.5;
        gz.gimbal_inertia[1] = 0;
        p.omega_init = 1;
        expect_create(&p, &hz, &gz, GW_ESING, "p.omega_init");
        gw_assert_status(gw_control_init_static(&p, &hz, &gz, mem, sizeof mem, &c), GW_ESING);
        assert_ptr_equal(c, (gw_control *)&p);
        /* a band of 0.5: the sample w (1 + 0.5) = 1.5 is the resonance of
         * G = 9 (1.5 m = 6 = 9/1.5), the others are not */
        hz.restoring = 9;
        expect_create(&p, &hz, &gz, GW_OK, "");
        p.impedance_band = (gw_real)0.5;
        expect_create(&p, &hz, &gz, GW_ESING, "p.omega_init");
        p.impedance_band = (gw_real)0.25; /* samples 0.75..1.25: none singular */
        expect_create(&p, &hz, &gz, GW_OK, "");
        /* FIXED mode evaluates no impedance */
        p.mode = GW_CONTROL_FIXED;
        p.impedance_band = (gw_real)0.5;
        expect_create(&p, &hz, &gz, GW_OK, "");
    }
}

/* gw_control_update_dt: the controller told intervals. Truth: a pitch rate
 * sin(w t) gives the estimate w. In float its clock (whole seconds plus a
 * fraction) keeps the half periods exact after 12 days of elapsed time,
 * where float time stamps t = 2^20 + k dt no longer increase at dt 0.01. */
static void test_update_dt(void **state)
{
    (void)state;
    gw_control_params p;
    gw_hull_params h;
    gw_gyro_params g;
    gw_control *c = NULL, *ct = NULL;
    gw_control_status st0 = {.struct_size = sizeof st0}, st1 = {.struct_size = sizeof st1};
    const double w = 3.0, dt = 0.01, t0 = 1048576.0; /* 2^20 s, 12 days */
    gw_real T = 0, T2 = 7;
    int refused = 0;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    gw_control_params_init(&p);
    p.mode = GW_CONTROL_TRACKING;
    p.omega_init = (gw_real)2.5;
    gw_assert_ok(gw_control_create(&p, &h, &g, &c));
    gw_assert_ok(gw_control_create(&p, &h, &g, &ct));
    /* first call: dt ignored; then 12 days in one interval */
    gw_assert_ok(gw_control_update_dt(c, 0, 0, 0, 0, &T));
    gw_assert_ok(gw_control_update_dt(c, (gw_real)t0, 0, 0, 0, &T));
    gw_assert_ok(gw_control_update(ct, (gw_real)t0, 0, 0, 0, &T));
    for (long k = 1; k <= 12000; ++k) { /* 120 s */
        const double tk = (double)k * dt;
        const gw_real s = (gw_real)sin(w * tk);
        gw_assert_ok(gw_control_update_dt(c, (gw_real)dt, 0, 0, s, &T));
        if (!refused && gw_control_update(ct, (gw_real)(t0 + tk), 0, 0, s, &T2) == GW_EINVAL) refused = 1;
    }
    gw_assert_ok(gw_control_get_status(c, &st0));
    print_message("estimate after 12 days + 120 s: %.9f rad/s (truth %.1f), %lu crossings\n",
                  (double)st0.omega_estimate, w, st0.crossings);
    gw_assert_near(st0.omega_estimate, w, GW_TOL(1e-5, 1e-4), 0);
    assert_true(st0.crossings >= 110); /* 2 per period: 114 in 120 s at 3 rad/s */
    /* float stamps of 2^20 s + k 0.01 s collide (ulp 0.125 s): gw_control_update refuses them */
    assert_int_equal(refused, GW_TEST_FLOAT);
    /* failures: statuses, controller and torque unchanged */
    T = 5;
    gw_assert_status(gw_control_update_dt(c, 0, 0, 0, 0, &T), GW_EINVAL);
    gw_assert_status(gw_control_update_dt(c, -1, 0, 0, 0, &T), GW_EINVAL);
    gw_assert_status(gw_control_update_dt(c, (gw_real)NAN, 0, 0, 0, &T), GW_ENONFINITE);
    gw_assert_status(gw_control_update_dt(c, (gw_real)dt, (gw_real)INFINITY, 0, 0, &T), GW_ENONFINITE);
    gw_assert_status(gw_control_update_dt(c, (gw_real)dt, 0, 0, 0, NULL), GW_EINVAL);
    gw_assert_status(gw_control_update_dt(NULL, (gw_real)dt, 0, 0, 0, &T), GW_EINVAL);
    assert_true(T == 5);
    gw_assert_ok(gw_control_get_status(c, &st1));
    assert_memory_equal(&st0, &st1, sizeof st0);
    gw_control_free(c);
    gw_control_free(ct);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_params_reason),
        cmocka_unit_test(test_create_reason),
        cmocka_unit_test(test_update_dt),
    };
    return gw_run_tests(tests);
}
