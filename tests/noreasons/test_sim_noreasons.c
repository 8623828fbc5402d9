/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The firmware option GW_NO_REASONS (docs/embedding.md): the runtime
 * sources compiled without the reason strings. Every _check_reason function
 * of the simulator side still returns the status of the check it mirrors;
 * both strings read "" on failure as on success.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <string.h>

#include <gyrowec/sim.h>

#ifndef GW_NO_REASONS
#  error "this test is built with GW_NO_REASONS"
#endif

static void expect_empty(const gw_reason *why)
{
    assert_string_equal(why->field, "");
    assert_string_equal(why->reason, "");
}

static void test_statuses_without_strings(void **state)
{
    (void)state;
    gw_reason why = {"x", "x"};
    gw_hull_params h;
    gw_gyro_params g;
    gw_sim_params p;
    gw_sim_loss_params l;
    gw_pto_params pto;
    gw_wave_component c = gw_paper_component();
    gw_wave w = {1, &c};
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    gw_sim_params_init(&p);
    gw_sim_loss_params_init(&l);
    gw_pto_params_init(&pto);

    gw_assert_ok(gw_sim_check_reason(&p, &h, &g, &pto, &w, &why));
    expect_empty(&why);

    h.radiation.a[0] = NAN;
    why.field = why.reason = "x";
    gw_assert_status(gw_hull_params_check_reason(&h, &why), GW_ENONFINITE);
    gw_assert_status(gw_hull_params_check(&h), GW_ENONFINITE);
    expect_empty(&why);
    gw_paper_hull(&h);

    g.model = (gw_gyro_model)9;
    why.field = why.reason = "x";
    gw_assert_status(gw_gyro_params_check_reason(&g, &why), GW_EINVAL);
    expect_empty(&why);
    gw_paper_gyro(&g);

    c.omega = -1;
    why.field = why.reason = "x";
    gw_assert_status(gw_wave_check_reason(&w, &why), GW_EINVAL);
    expect_empty(&why);
    c = gw_paper_component();

    p.dt = 0;
    why.field = why.reason = "x";
    gw_assert_status(gw_sim_params_check_reason(&p, &why), GW_EINVAL);
    expect_empty(&why);
    why.field = why.reason = "x";
    gw_assert_status(gw_sim_check_reason(&p, &h, &g, &pto, &w, &why), GW_EINVAL);
    expect_empty(&why);
    gw_sim_params_init(&p);

    l.coulomb_smoothing = INFINITY;
    why.field = why.reason = "x";
    gw_assert_status(gw_sim_loss_params_check_reason(&l, &why), GW_ENONFINITE);
    expect_empty(&why);

    why.field = why.reason = "x";
    gw_assert_status(gw_sim_check_reason(&p, NULL, &g, &pto, &w, &why), GW_EINVAL);
    expect_empty(&why);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_statuses_without_strings),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
