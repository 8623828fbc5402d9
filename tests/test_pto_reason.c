/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Reasons of the PTO checks (issue 20): each bad field gives the status the
 * plain check gives, the field named relative to the argument and a
 * reason; GW_OK gives "" and ""; the input is left untouched. And the
 * limiting damping's derived 1/(L - x0) (issue 27): a law told L gives the
 * torque of a law whose limit_inv_span was set by hand, bit for bit.
 */
#include "gw_test.h"

#include <math.h>
#include <string.h>

#include <gyrowec/pto.h>

static void expect_params(const gw_pto_params *p, gw_status st, const char *field)
{
    gw_reason why = {"x", "x"};
    gw_pto_params copy = *p;
    gw_assert_status(gw_pto_params_check(p), st);
    gw_assert_status(gw_pto_params_check_reason(p, &why), st);
    assert_string_equal(why.field, field);
    if (st == GW_OK)
        assert_string_equal(why.reason, "");
    else
        assert_true(strlen(why.reason) > 5);
    assert_memory_equal(&copy, p, sizeof copy);
    gw_assert_status(gw_pto_params_check_reason(p, NULL), st);
}

static void test_params_reason(void **state)
{
    (void)state;
    gw_pto_params p, q;
    gw_reason why = {"x", "x"};
    gw_pto_params_init(&p);
    p.stiffness = 28.42;
    p.damping = 40;
    expect_params(&p, GW_OK, "");
    q = p; q.damping = -1;
    expect_params(&q, GW_EINVAL, "pto.damping");
    q = p; q.damping = NAN;
    expect_params(&q, GW_ENONFINITE, "pto.damping");
    q = p; q.stiffness = INFINITY;
    expect_params(&q, GW_ENONFINITE, "pto.stiffness");
    q = p; q.torque_max = 0;
    expect_params(&q, GW_EINVAL, "pto.torque_max");
    q = p; q.torque_max = NAN;
    expect_params(&q, GW_ENONFINITE, "pto.torque_max");
    q = p; q.struct_size = 3;
    expect_params(&q, GW_EINVAL, "pto.struct_size");
    /* non-finite before range, as the plain check: NaN k with c < 0 is GW_ENONFINITE */
    q = p; q.stiffness = NAN; q.damping = -1;
    expect_params(&q, GW_ENONFINITE, "pto.stiffness");
    gw_assert_status(gw_pto_params_check_reason(NULL, &why), GW_EINVAL);
    assert_string_equal(why.field, "pto");
}

static void expect_law(const gw_pto_law *l, gw_status st, const char *field)
{
    gw_reason why = {"x", "x"};
    gw_pto_law copy = *l;
    gw_assert_status(gw_pto_law_check(l), st);
    gw_assert_status(gw_pto_law_check_reason(l, &why), st);
    assert_string_equal(why.field, field);
    if (st == GW_OK)
        assert_string_equal(why.reason, "");
    else
        assert_true(strlen(why.reason) > 5);
    assert_memory_equal(&copy, l, sizeof copy);
}

static void test_law_reason(void **state)
{
    (void)state;
    gw_pto_law l, q;
    gw_reason why = {"x", "x"};
    gw_pto_law_init(&l);
    l.stiffness = 10;
    l.damping = 5;
    expect_law(&l, GW_OK, "");
    q = l; q.damping = -1;
    expect_law(&q, GW_EINVAL, "law.damping");
    q.reactive = 1;
    expect_law(&q, GW_OK, "");
    q = l; q.reactive = 2;
    expect_law(&q, GW_EINVAL, "law.reactive");
    q = l; q.spring = (gw_pto_spring)7;
    expect_law(&q, GW_EINVAL, "law.spring");
    q = l; q.power_max = -3;
    expect_law(&q, GW_EINVAL, "law.power_max");
    q = l; q.power_max = NAN;
    expect_law(&q, GW_ENONFINITE, "law.power_max");
    q = l; q.limit_onset = 0;
    expect_law(&q, GW_EINVAL, "law.limit_onset");
    q = l; q.limit_inv_span = -1;
    expect_law(&q, GW_EINVAL, "law.limit_inv_span");
    q = l; q.limit_inv_span = INFINITY;
    expect_law(&q, GW_ENONFINITE, "law.limit_inv_span");
    q = l; q.limit_gain = -1;
    expect_law(&q, GW_EINVAL, "law.limit_gain");
    q = l; q.limit_angle = NAN;
    expect_law(&q, GW_ENONFINITE, "law.limit_angle");
    q = l; q.limit_angle = INFINITY;
    expect_law(&q, GW_ENONFINITE, "law.limit_angle");
    q = l; q.limit_angle = -1;
    expect_law(&q, GW_EINVAL, "law.limit_angle");
    q = l; q.limit_onset = 0.5; q.limit_angle = 0.5; /* L must exceed x0 */
    expect_law(&q, GW_EINVAL, "law.limit_angle");
    q = l; q.limit_angle = 1.0; /* no onset: L without x0 is refused */
    expect_law(&q, GW_EINVAL, "law.limit_angle");
    q = l; q.struct_size = 0;
    expect_law(&q, GW_EINVAL, "law.struct_size");
    gw_assert_status(gw_pto_law_check_reason(NULL, &why), GW_EINVAL);
    assert_string_equal(why.field, "law");
}

/* The v0.2 layout of gw_pto_law (no limit_angle): still accepted, its
 * limit_inv_span used as given. */
typedef struct law_v020 {
    size_t struct_size;
    gw_pto_spring spring;
    int reactive;
    gw_real stiffness, damping, torque_max, power_max, limit_onset, limit_inv_span, limit_gain;
} law_v020;

static void test_limit_derived(void **state)
{
    (void)state;
    const gw_real L = ((gw_real)0.8), x0 = ((gw_real)0.7) * L;
    gw_pto_law hand, told, wrong;
    law_v020 old;
    gw_real e[] = {((gw_real)0.1), ((gw_real)0.6), ((gw_real)0.75), ((gw_real)0.79), ((gw_real)-0.78)};
    gw_pto_law_init(&hand);
    hand.stiffness = 12;
    hand.damping = 30;
    hand.limit_onset = x0;
    hand.limit_gain = 50;
    told = hand;
    hand.limit_inv_span = ((gw_real)1.0) / (L - x0); /* the v0.2 way, by hand */
    told.limit_angle = L;                              /* v0.3: told L, derived */
    wrong = told;
    wrong.limit_inv_span = 1234; /* a stale cache is overwritten */
    memset(&old, 0, sizeof old);
    old.struct_size = sizeof old;
    old.spring = GW_PTO_SPRING_LINEAR;
    old.stiffness = hand.stiffness;
    old.damping = hand.damping;
    old.torque_max = old.power_max = (gw_real)INFINITY;
    old.limit_onset = x0;
    old.limit_inv_span = hand.limit_inv_span;
    old.limit_gain = hand.limit_gain;
    for (size_t i = 0; i < sizeof e / sizeof e[0]; ++i) {
        gw_real th, tt, tw, to, ch, ct;
        gw_assert_ok(gw_pto_law_torque(&hand, e[i], ((gw_real)0.4), &th, &ch));
        gw_assert_ok(gw_pto_law_torque(&told, e[i], ((gw_real)0.4), &tt, &ct));
        gw_assert_ok(gw_pto_law_torque(&wrong, e[i], ((gw_real)0.4), &tw, NULL));
        gw_assert_ok(gw_pto_law_torque((const gw_pto_law *)(const void *)&old, e[i], ((gw_real)0.4), &to, NULL));
        assert_true(th == tt && th == tw && th == to && ch == ct);
        /* independent truth: c (1 + g u^3), u = (|e| - x0)/(L - x0) */
        {
            double ae = fabs((double)e[i]), u = ae > (double)x0 ? (ae - (double)x0) / ((double)L - (double)x0) : 0.0;
            double c = 30.0 * (1.0 + 50.0 * u * u * u);
            gw_assert_near(ch, c, GW_TOL(1e-12, 1e-4), 0);
            gw_assert_near(th, -12.0 * (double)e[i] - c * 0.4, GW_TOL(1e-12, 1e-4), 0);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_params_reason),
        cmocka_unit_test(test_law_reason),
        cmocka_unit_test(test_limit_derived),
    };
    return gw_run_tests(tests);
}
