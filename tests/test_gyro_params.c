/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Gyro parameter tests: documented defaults and full validation (every
 * field, every invalid class), with the struct left as given.
 */
#include "gw_test.h"

#include <math.h>
#include <string.h>

#include <gyrowec/gyro.h>

static gw_gyro_params valid(void)
{
    gw_gyro_params g;
    gw_gyro_params_init(&g);
    g.spin_inertia = 3.07;
    g.transverse_inertia = 1.53;
    g.spin_speed = 251.3;
    return g;
}

static void test_defaults(void **state)
{
    (void)state;
    gw_gyro_params g;
    gw_assert_status(gw_gyro_params_init(NULL), GW_EINVAL);
    memset(&g, 0x77, sizeof g);
    gw_assert_ok(gw_gyro_params_init(&g));
    assert_int_equal(g.struct_size, sizeof g);
    assert_true(g.spin_inertia == 0 && g.transverse_inertia == 0 && g.spin_speed == 0);
    assert_true(g.gimbal_inertia[0] == 0 && g.gimbal_inertia[1] == 0 && g.gimbal_inertia[2] == 0);
    assert_int_equal(g.spin_mode, GW_SPIN_HELD);
    assert_int_equal(g.model, GW_GYRO_FULL);
    assert_true(isinf(g.precession_limit) && g.precession_limit > 0);
    gw_assert_status(gw_gyro_params_check(&g), GW_EINVAL); /* J = 0 */
    g = valid();
    gw_assert_ok(gw_gyro_params_check(&g));
}

static void test_invalid(void **state)
{
    (void)state;
    gw_gyro_params g;
    gw_assert_status(gw_gyro_params_check(NULL), GW_EINVAL);
    g = valid(); g.struct_size--;
    gw_assert_status(gw_gyro_params_check(&g), GW_EINVAL);
    g = valid(); g.spin_inertia = 0;
    gw_assert_status(gw_gyro_params_check(&g), GW_EINVAL);
    g = valid(); g.spin_inertia = NAN;
    gw_assert_status(gw_gyro_params_check(&g), GW_ENONFINITE);
    g = valid(); g.transverse_inertia = -0.1;
    gw_assert_status(gw_gyro_params_check(&g), GW_EINVAL);
    g = valid(); g.transverse_inertia = 0; /* I_eps = 0: gimbal has no inertia */
    gw_assert_status(gw_gyro_params_check(&g), GW_EINVAL);
    g.gimbal_inertia[0] = 0.2; /* ...unless the gimbal supplies it */
    gw_assert_ok(gw_gyro_params_check(&g));
    for (int i = 0; i < 3; ++i) {
        g = valid(); g.gimbal_inertia[i] = -1;
        gw_assert_status(gw_gyro_params_check(&g), GW_EINVAL);
        g = valid(); g.gimbal_inertia[i] = INFINITY;
        gw_assert_status(gw_gyro_params_check(&g), GW_ENONFINITE);
    }
    g = valid(); g.spin_speed = NAN;
    gw_assert_status(gw_gyro_params_check(&g), GW_ENONFINITE);
    g = valid(); g.spin_speed = -10; /* reversed spin is allowed */
    gw_assert_ok(gw_gyro_params_check(&g));
    g = valid(); g.spin_mode = (gw_spin_mode)7;
    gw_assert_status(gw_gyro_params_check(&g), GW_EINVAL);
    g = valid(); g.model = (gw_gyro_model)-1;
    gw_assert_status(gw_gyro_params_check(&g), GW_EINVAL);
    g = valid(); g.precession_limit = 0;
    gw_assert_status(gw_gyro_params_check(&g), GW_EINVAL);
    g = valid(); g.precession_limit = -1;
    gw_assert_status(gw_gyro_params_check(&g), GW_EINVAL);
    g = valid(); g.precession_limit = NAN;
    gw_assert_status(gw_gyro_params_check(&g), GW_ENONFINITE);
    g = valid(); g.precession_limit = 1.2;
    gw_assert_ok(gw_gyro_params_check(&g));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults),
        cmocka_unit_test(test_invalid),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
