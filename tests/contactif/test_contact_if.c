/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The contact integrator's experimental integrating-factor path
 * (GWI_CONTACT_IF, lib/engine/engine_contact.c; docs/physics.md section 4,
 * "an exponential contact method, measured"): the runtime sources compiled
 * with it. Truth: (1) a gimbal alone (no spin, no PTO, no wave) bouncing
 * between two undamped stops is a free rotor and a linear oscillator taken
 * exactly by the path (exp(tau L) of the stop's spring): its speed after
 * many bounces equals its initial speed to 1e-9 relative, and each contact
 * lasts pi / w_s; (2) on the paper's hull with the gimbal driven into a
 * Hunt-Crossley stop the balance residual and the precession converge as
 * the pieces' r h bound (GWI_CONTACT_WH, a variable here: contact_wh.h)
 * is halved, although at the default path's r h <= 0.35 the residual is
 * over the 1e-6 that path holds (why it is not the default).
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <string.h>

#include <gyrowec/pto.h>
#include <gyrowec/sim.h>

static const double PI = 3.14159265358979323846;

double gw_test_contact_wh = 0.35;

/* A gimbal alone between stops at +-0.3 rad: entry speed 2 rad/s, undamped
 * stop; returns the relative change of |eps'| after 10 s and the longest
 * run of steps in contact [s] in *tc. */
static double bounce(double *tc)
{
    gw_hull_params h;
    gw_paper_hull(&h);
    h.radiation.order = 0;
    gw_gyro_params g;
    gw_gyro_params_init(&g);
    g.spin_inertia = 3.07;
    g.transverse_inertia = 1.53;
    g.spin_speed = 0; /* no gyroscopic coupling: the gimbal is a free rotor */
    g.model = GW_GYRO_LINEAR;
    g.precession_limit = 0.3;
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = 0;
    p.damping = 0;
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.precession_rate0 = 2.0;
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, &g, &p, NULL, &s));
    gw_real k = 0;
    gw_assert_ok(gw_sim_get_endstop(s, &k, NULL, NULL, NULL));
    gw_assert_ok(gw_sim_set_endstop(s, k, 0)); /* a linear spring */
    double in = 0, run = 0, last = 0, worst = 0;
    for (int i = 0; i < 1000; ++i) {
        gw_sim_state x = {.struct_size = sizeof x};
        gw_assert_ok(gw_sim_step(s, 1));
        gw_assert_ok(gw_sim_get_state(s, &x));
        if (fabs(x.precession) > 0.3) {
            run += 0.01;
            in = 1;
        } else {
            if (in) worst = fmax(worst, run);
            run = 0;
            in = 0;
            last = fabs(x.precession_rate);
        }
    }
    gw_sim_free(s);
    *tc = worst;
    return fabs(last - 2.0) / 2.0;
}

static void test_bounce_exact(void **st)
{
    (void)st;
    double tc = 0;
    const double d = bounce(&tc);
    /* w_s = 100 rad/s: a contact lasts pi / 100 = 31.4 ms, 3 or 4 steps */
    print_message("IF path, free gimbal between undamped stops: |eps'| change %.2e after 10 s, "
                  "longest contact %.2f s\n",
                  d, tc);
    assert_true(d < (GW_TEST_FLOAT ? 1e-5 : 1e-9));
    assert_true(tc > 0.025 && tc < 0.045);
}

/* Relative balance residual after 20 s at dt = 0.01 with the pieces' bound
 * r h <= wh, and the precession then: the paper's hull and gyro, resonant
 * PTO stiffness, damping 40, limit 30 deg. */
static double hc_residual(double wh, double *eps)
{
    gw_hull_params h;
    gw_paper_hull(&h);
    gw_gyro_params g;
    gw_paper_gyro(&g);
    g.precession_limit = 30 * PI / 180;
    gw_wave_component wc = {9434, 4.31, -PI / 2};
    gw_wave w = {1, &wc};
    gw_pto_params p;
    gw_pto_params_init(&p);
    gw_assert_ok(gw_pto_resonant_stiffness(&g, wc.omega, &p.stiffness));
    p.damping = 40;
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_sim *s = NULL;
    gw_test_contact_wh = wh;
    gw_assert_ok(gw_sim_create(&sp, &h, &g, &p, &w, &s));
    gw_sim_energy e0 = {.struct_size = sizeof e0}, e = {.struct_size = sizeof e};
    gw_sim_state x = {.struct_size = sizeof x};
    gw_assert_ok(gw_sim_get_energy(s, &e0));
    gw_assert_ok(gw_sim_step(s, 2000));
    gw_assert_ok(gw_sim_get_energy(s, &e));
    gw_assert_ok(gw_sim_get_state(s, &x));
    gw_real loss = 0;
    gw_assert_ok(gw_sim_get_endstop(s, NULL, NULL, NULL, &loss));
    assert_true(loss > 0); /* it reaches the stop */
    const double dE = e.mechanical_energy - e0.mechanical_energy;
    const double res =
        e.excitation_work + e.motor_work - dE - e.pto_energy - e.radiated_energy - e.damping_loss;
    const double scale = fabs(e.excitation_work) + fabs(e.motor_work) + fabs(dE) +
                         fabs(e.pto_energy) + fabs(e.radiated_energy) + fabs(e.damping_loss);
    gw_sim_free(s);
    gw_test_contact_wh = 0.35;
    *eps = x.precession;
    return fabs(res) / scale;
}

static void test_hc_converges(void **st)
{
    (void)st;
    if (GW_TEST_FLOAT) {
        print_message("[  SKIP    ] float build: convergence below float round-off\n");
        skip();
    }
    double e[4];
    const double r0 = hc_residual(0.7, &e[0]), r1 = hc_residual(0.35, &e[1]),
                 r2 = hc_residual(0.175, &e[2]);
    (void)hc_residual(0.0875, &e[3]);
    const double d1 = fabs(e[0] - e[1]), d2 = fabs(e[1] - e[2]), d3 = fabs(e[2] - e[3]);
    print_message(
        "IF path, Hunt-Crossley stop, dt 0.01: residual %.2e %.2e %.2e (r h <= 0.7, 0.35, 0.175), "
        "ratios %.1f %.1f; precession differences %.2e %.2e %.2e\n",
        r0, r1, r2, r0 / r1, r1 / r2, d1, d2, d3);
    assert_true(r1 > 1e-6); /* over the default path's tolerance: why it is not the default */
    assert_true(r0 / r1 > 2 && r1 / r2 > 4);
    assert_true(d3 < d2 / 4); /* the finer pieces converge (the coarse ones do not yet: d1 < d2) */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bounce_exact),
        cmocka_unit_test(test_hc_converges),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
