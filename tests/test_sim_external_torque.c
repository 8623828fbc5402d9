/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * sim: a PTO torque commanded from outside (gw_sim_set_pto_torque), as
 * firmware or a host controller drives the plant. With the flywheel not
 * spinning there is no gyroscopic coupling, so the gimbal alone obeys
 * I_eps eps'' = T: eps(t) = T t^2 / (2 I_eps), which RK4 integrates exactly.
 * With the paper's spinning flywheel, an external PD command reproduces the
 * internal PD law to the order of the zero-order hold, and the energy balance
 * closes with the commanded torque counted as PTO work.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>

static void gimbal_alone_follows_the_commanded_torque(void **state)
{
    (void)state;
    gw_sim_params sp;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_sim_params_init(&sp);
    gw_hull_params_init(&hull);
    hull.inertia = 100;
    hull.restoring = 1000;
    gw_gyro_params_init(&gyro);
    gyro.spin_inertia = 3.07;
    gyro.transverse_inertia = 1.53;
    gyro.gimbal_inertia[0] = 0.47; /* I_eps = 2 */
    gyro.spin_speed = 0;            /* H = 0: no coupling */
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, &hull, &gyro, NULL, NULL, &s));
    gw_assert_ok(gw_sim_set_pto_torque(s, 0.5));
    gw_assert_ok(gw_sim_step(s, 100));
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
    gw_assert_ok(gw_sim_get_state(s, &x));
    const double t = x.t, a = 0.5 / 2.0;
    gw_assert_near(x.precession, 0.5 * a * t * t, GW_TOL(1e-12, 1e-6), 0);
    gw_assert_near(x.precession_rate, a * t, GW_TOL(1e-12, 1e-6), 0);
    gw_assert_near(x.pto_torque, 0.5, GW_TOL(1e-15, 1e-7), 0);
    gw_assert_near(x.pto_power, -0.5 * x.precession_rate, GW_TOL(1e-14, 1e-6), 0);
    gw_assert_near(x.pitch, 0, 0, 1e-15); /* nothing reaches the hull */
    gw_sim_energy e = {.struct_size = sizeof(gw_sim_energy)};
    gw_assert_ok(gw_sim_get_energy(s, &e));
    /* the PTO did work on the gimbal: absorbed energy = -kinetic energy gained */
    gw_assert_near(e.pto_energy, -0.5 * 2.0 * x.precession_rate * x.precession_rate, GW_TOL(1e-12, 1e-5), 0);
    /* reset keeps the command, like gw_sim_set_moment */
    gw_assert_ok(gw_sim_reset(s));
    gw_assert_ok(gw_sim_step(s, 100));
    gw_sim_state y = {.struct_size = sizeof(gw_sim_state)};
    gw_assert_ok(gw_sim_get_state(s, &y));
    assert_true(y.precession == x.precession);
    gw_sim_free(s);
}

static void external_pd_matches_internal_pd(void **state)
{
    (void)state;
    gw_sim_params sp;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_pto_params pto;
    gw_wave_component comp = gw_paper_component();
    gw_wave wave = {1, &comp};
    gw_sim_params_init(&sp);
    gw_paper_hull(&hull);
    gw_paper_gyro(&gyro);
    gw_pto_params_init(&pto);
    pto.stiffness = 28.42;
    pto.damping = 40;
    gw_sim *in = NULL, *ex = NULL;
    gw_assert_ok(gw_sim_create(&sp, &hull, &gyro, &pto, &wave, &in));
    gw_assert_ok(gw_sim_create(&sp, &hull, &gyro, NULL, &wave, &ex));
    gw_sim_energy e0 = {.struct_size = sizeof(gw_sim_energy)};
    gw_assert_ok(gw_sim_get_energy(ex, &e0)); /* E_mech(0) = the flywheel's spin energy */
    double pmin = 1e9, pmax = -1e9, qmin = 1e9, qmax = -1e9;
    for (int i = 0; i < 6000; ++i) { /* 60 s */
        gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
        gw_assert_ok(gw_sim_get_state(ex, &x));
        gw_real T;
        gw_assert_ok(gw_pto_torque(&pto, x.precession, x.precession_rate, &T));
        gw_assert_ok(gw_sim_set_pto_torque(ex, T)); /* sampled, held over the step */
        gw_assert_ok(gw_sim_step(ex, 1));
        gw_assert_ok(gw_sim_step(in, 1));
        if (i >= 4000) {
            gw_sim_state a = {.struct_size = sizeof(gw_sim_state)}, b = {.struct_size = sizeof(gw_sim_state)};
            gw_sim_get_state(in, &a);
            gw_sim_get_state(ex, &b);
            pmin = fmin(pmin, a.precession), pmax = fmax(pmax, a.precession);
            qmin = fmin(qmin, b.precession), qmax = fmax(qmax, b.precession);
        }
    }
    gw_sim_energy ei = {.struct_size = sizeof(gw_sim_energy)}, ee = {.struct_size = sizeof(gw_sim_energy)};
    gw_sim_get_energy(in, &ei);
    gw_sim_get_energy(ex, &ee);
    double amp_in = 0.5 * (pmax - pmin), amp_ex = 0.5 * (qmax - qmin);
    print_message("precession amplitude: internal law %.5f rad, external ZOH command %.5f rad; "
                  "PTO energy %.1f J vs %.1f J\n", amp_in, amp_ex, ei.pto_energy, ee.pto_energy);
    /* zero-order hold at dt = 0.01 s: a delay of dt/2 on a 1.46 s period (~1 %) */
    gw_assert_near(amp_ex, amp_in, 0.03, 0);
    gw_assert_near(ee.pto_energy, ei.pto_energy, 0.05, 0);
    double dE = ee.mechanical_energy - e0.mechanical_energy;
    double res = ee.excitation_work + ee.motor_work - dE - ee.pto_energy - ee.radiated_energy - ee.damping_loss;
    assert_true(fabs(res) / ee.excitation_work < GW_TOL(1e-6, 1e-4));
    gw_sim_free(in);
    gw_sim_free(ex);
}

static void bad_calls(void **state)
{
    (void)state;
    gw_assert_status(gw_sim_set_pto_torque(NULL, 1), GW_EINVAL);
    gw_sim_params sp;
    gw_hull_params hull;
    gw_sim_params_init(&sp);
    gw_hull_params_init(&hull);
    hull.inertia = 1;
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, &hull, NULL, NULL, NULL, &s));
    gw_assert_status(gw_sim_set_pto_torque(s, 1), GW_ESTATE); /* no gyro */
    gw_sim_free(s);
    gw_gyro_params gyro;
    gw_paper_gyro(&gyro);
    gw_assert_ok(gw_sim_create(&sp, &hull, &gyro, NULL, NULL, &s));
    gw_assert_status(gw_sim_set_pto_torque(s, NAN), GW_ENONFINITE);
    gw_assert_status(gw_sim_set_pto_torque(s, INFINITY), GW_ENONFINITE);
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
    gw_assert_ok(gw_sim_step(s, 1));
    gw_assert_ok(gw_sim_get_state(s, &x));
    assert_true(x.pto_torque == 0); /* the failed calls left the command at 0 */
    gw_sim_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(gimbal_alone_follows_the_commanded_torque),
        cmocka_unit_test(external_pd_matches_internal_pd),
        cmocka_unit_test(bad_calls),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
