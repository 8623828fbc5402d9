/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Wave tests: the cosine sum against direct evaluation, the paper's
 * 9434 sin(4.31 t) as {9434, 4.31, -pi/2}, and bad inputs.
 */
#include "gw_test.h"

#include <float.h>
#include <math.h>

#include <gyrowec/wave.h>

static const double PI = 3.14159265358979323846;

static void test_moment(void **state)
{
    (void)state;
    gw_wave_component paper = {9434.0, 4.31, -PI / 2};
    gw_wave w = {1, &paper};
    gw_assert_ok(gw_wave_check(&w));
    for (double t = 0; t < 5; t += 0.37) {
        gw_real m;
        gw_assert_ok(gw_wave_moment(&w, t, &m));
        gw_assert_near(m, 9434.0 * sin(4.31 * t), 0, GW_TOL(1e-9, 5e-2)); /* float: 5e-6 of the amplitude */
    }
    gw_wave_component c[3] = {{1.0, 0.5, 0.1}, {-2.0, 1.5, 2.0}, {0.25, 0.0, 0.3}};
    gw_wave w3 = {3, c};
    gw_real m;
    gw_assert_ok(gw_wave_moment(&w3, 1.7, &m));
    gw_assert_near(m, cos(0.85 + 0.1) - 2.0 * cos(2.55 + 2.0) + 0.25 * cos(0.3), GW_TOL(1e-15, 1e-6), GW_TOL(1e-15, 1e-6));
    gw_wave empty = {0, NULL};
    gw_assert_ok(gw_wave_moment(&empty, 3.0, &m));
    assert_true(m == 0.0);
}

static void test_bad(void **state)
{
    (void)state;
    gw_wave_component c = {1.0, 1.0, 0.0};
    gw_wave w = {1, &c};
    gw_real m = 123;
    gw_assert_status(gw_wave_moment(NULL, 0, &m), GW_EINVAL);
    gw_assert_status(gw_wave_moment(&w, 0, NULL), GW_EINVAL);
    gw_assert_status(gw_wave_moment(&w, NAN, &m), GW_ENONFINITE);
    gw_assert_status(gw_wave_check(NULL), GW_EINVAL);
    gw_wave nul = {2, NULL};
    gw_assert_status(gw_wave_check(&nul), GW_EINVAL);
    gw_assert_status(gw_wave_moment(&nul, 0, &m), GW_EINVAL);
    c.omega = -1;
    gw_assert_status(gw_wave_check(&w), GW_EINVAL);
    c.omega = 1;
    c.amplitude = INFINITY;
    gw_assert_status(gw_wave_check(&w), GW_ENONFINITE);
    gw_assert_status(gw_wave_moment(&w, 0, &m), GW_ENONFINITE);
    c.amplitude = 1;
    c.phase = NAN;
    gw_assert_status(gw_wave_check(&w), GW_ENONFINITE);
    assert_true(m == 123);
}

/* Finite inputs, infinite result: the result is checked, not only the inputs. */
static void test_overflow(void **state)
{
    (void)state;
    /* 0.6 of the largest gw_real: each component finite, the sum of three is not */
    const gw_real big = (gw_real)(0.6 * (GW_TEST_FLOAT ? (double)FLT_MAX : DBL_MAX));
    gw_wave_component c[3] = {{big, 0.0, 0.0}, {big, 0.0, 0.0}, {big, 0.0, 0.0}};
    gw_wave w = {3, c};
    gw_real m = 123;
    gw_assert_ok(gw_wave_check(&w));
    gw_assert_status(gw_wave_moment(&w, 0.0, &m), GW_ENONFINITE);
    assert_true(m == 123);
    /* two of them still fit: 1.2 max overflows too; one is fine */
    w.n = 1;
    gw_assert_ok(gw_wave_moment(&w, 0.0, &m));
    gw_assert_near(m, big, 1e-15, 0);
    /* omega t overflows: cos(inf) is NaN */
    c[0].amplitude = 1.0;
    c[0].omega = big;
    m = 123;
    gw_assert_status(gw_wave_moment(&w, big, &m), GW_ENONFINITE);
    assert_true(m == 123);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_moment),
        cmocka_unit_test(test_bad),
        cmocka_unit_test(test_overflow),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
