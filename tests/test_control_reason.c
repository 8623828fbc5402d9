/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Reasons of the controller's checks (issue 20): gw_control_params_check_reason
 * and gw_control_check_reason give exactly the status of the call they mirror
 * (gw_control_params_check, gw_control_create), the offending field relative
 * to the arguments and a reason; GW_OK gives ""; the inputs stay untouched.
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
    /* H^2 overflows (float: 1e20 squared) */
    gb = g; gb.spin_inertia = (gw_real)1e20; gb.spin_speed = (gw_real)1e20;
    {
        gw_control *c = NULL;
        gw_status st = gw_control_create(&p, &h, &gb, &c);
        gw_control_free(c);
        if (st == GW_ENONFINITE) expect_create(&p, &h, &gb, GW_ENONFINITE, "gyro.spin_speed");
    }
    /* |Z_h| = 0 at omega_init: a hull with no inertia, damping or radiation
     * tuned to resonance (G = m w^2 with m = I_gy + I, the gyro's share) */
    hb = h;
    hb.radiation.order = 0;
    hb.inertia = 0;
    hb.a_inf = 0;
    hb.linear_damping = 0;
    {
        gw_real m = g.transverse_inertia + g.gimbal_inertia[1];
        gw_control *c = NULL;
        gw_status st;
        p.omega_init = 2;
        hb.restoring = m * p.omega_init * p.omega_init;
        st = gw_control_create(&p, &hb, &g, &c);
        gw_control_free(c);
        if (st == GW_ESING) expect_create(&p, &hb, &g, GW_ESING, "p.omega_init");
        else print_message("singular-hull case not singular here (%s): skipped\n", gw_status_name(st));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_params_reason),
        cmocka_unit_test(test_create_reason),
    };
    return gw_run_tests(tests);
}
