/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * PTO tests: the spring-damper law with saturation on both sides, the
 * resonant stiffness k = I_eps w^2 (the paper's case gives 28.42, not its
 * 57.02 = J w^2), defaults and bad inputs.
 */
#include "gw_test.h"

#include <math.h>
#include <string.h>

#include <gyrowec/pto.h>

static void test_law(void **state)
{
    (void)state;
    gw_pto_params p;
    gw_assert_status(gw_pto_params_init(NULL), GW_EINVAL);
    memset(&p, 0x11, sizeof p);
    gw_assert_ok(gw_pto_params_init(&p));
    assert_int_equal(p.struct_size, sizeof p);
    assert_true(p.stiffness == 0 && p.damping == 0 && isinf(p.torque_max) && p.torque_max > 0);
    p.stiffness = 28.42;
    p.damping = 40;
    gw_real t;
    gw_assert_ok(gw_pto_torque(&p, 0.3, -2.0, &t));
    gw_assert_near(t, -28.42 * 0.3 + 80.0, GW_TOL(1e-15, 1e-6), 0);
    p.torque_max = 50;
    gw_assert_ok(gw_pto_torque(&p, 0.3, -2.0, &t));
    gw_assert_near(t, 50.0, 0, 0);
    gw_assert_ok(gw_pto_torque(&p, -0.3, 2.0, &t));
    gw_assert_near(t, -50.0, 0, 0);
    gw_assert_ok(gw_pto_torque(&p, 0.1, 0.5, &t)); /* below the limit */
    gw_assert_near(t, -2.842 - 20.0, GW_TOL(1e-15, 1e-6), 0);
    p.stiffness = -5; /* negative stiffness is allowed (reactive control) */
    gw_assert_ok(gw_pto_params_check(&p));
}

static void test_bad(void **state)
{
    (void)state;
    gw_pto_params p, q;
    gw_pto_params_init(&p);
    p.stiffness = 1;
    p.damping = 2;
    gw_real t = 99;
    gw_assert_status(gw_pto_torque(NULL, 0, 0, &t), GW_EINVAL);
    gw_assert_status(gw_pto_torque(&p, 0, 0, NULL), GW_EINVAL);
    gw_assert_status(gw_pto_torque(&p, NAN, 0, &t), GW_ENONFINITE);
    gw_assert_status(gw_pto_torque(&p, 0, INFINITY, &t), GW_ENONFINITE);
    q = p; q.struct_size = 1;
    gw_assert_status(gw_pto_torque(&q, 0, 0, &t), GW_EINVAL);
    gw_assert_status(gw_pto_params_check(&q), GW_EINVAL);
    gw_assert_status(gw_pto_params_check(NULL), GW_EINVAL);
    q = p; q.damping = -1;
    gw_assert_status(gw_pto_params_check(&q), GW_EINVAL);
    q = p; q.torque_max = 0;
    gw_assert_status(gw_pto_params_check(&q), GW_EINVAL);
    q = p; q.torque_max = NAN;
    gw_assert_status(gw_pto_params_check(&q), GW_ENONFINITE);
    q = p; q.stiffness = INFINITY;
    gw_assert_status(gw_pto_params_check(&q), GW_ENONFINITE);
    q = p; q.damping = NAN;
    gw_assert_status(gw_pto_params_check(&q), GW_ENONFINITE);
    assert_true(t == 99);
}

static void test_resonant(void **state)
{
    (void)state;
    gw_gyro_params g;
    gw_gyro_params_init(&g);
    g.spin_inertia = 3.07;
    g.transverse_inertia = 1.53;
    gw_real k = -1;
    gw_assert_ok(gw_pto_resonant_stiffness(&g, 4.31, &k));
    gw_assert_near(k, 1.53 * 4.31 * 4.31, GW_TOL(1e-15, 1e-6), 0);
    gw_assert_near(k, 28.42, 0, 5e-3);           /* not the paper's 57.02 */
    assert_true(fabs(k - 3.07 * 4.31 * 4.31) > 20); /* which is J w^2 */
    g.gimbal_inertia[0] = 0.4; /* I_eps = I + I_gx; I_gy, I_gz do not count */
    g.gimbal_inertia[1] = 7;
    g.gimbal_inertia[2] = 9;
    gw_assert_ok(gw_pto_resonant_stiffness(&g, 2.0, &k));
    gw_assert_near(k, (1.53 + 0.4) * 4.0, GW_TOL(1e-15, 1e-6), 0);
    k = 77;
    gw_assert_status(gw_pto_resonant_stiffness(NULL, 2.0, &k), GW_EINVAL);
    gw_assert_status(gw_pto_resonant_stiffness(&g, 2.0, NULL), GW_EINVAL);
    gw_assert_status(gw_pto_resonant_stiffness(&g, -2.0, &k), GW_EINVAL);
    gw_assert_status(gw_pto_resonant_stiffness(&g, NAN, &k), GW_ENONFINITE);
    g.spin_inertia = 0;
    gw_assert_status(gw_pto_resonant_stiffness(&g, 2.0, &k), GW_EINVAL);
    assert_true(k == 77);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_law),
        cmocka_unit_test(test_bad),
        cmocka_unit_test(test_resonant),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
