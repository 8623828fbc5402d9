/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The end stop's Hunt-Crossley law as the getters and the substepped
 * steps apply it (gw_sim_set_endstop's contract, docs/physics.md section 4):
 * torque -sign(eps) k p max(0, 1 + beta v) with p = |eps| - limit and
 * v = sign(eps) eps', zero under the no-pull clamp; dissipation
 * k beta p v^2 >= 0, so the stop's dissipated energy never decreases.
 * The contact integrator's laws (POS / NEG / CLAMP) are covered by
 * test_sim_energy; these cases reach the law as it is (the engine's
 * gwi_endstop): gw_sim_get_endstop's torque at a state in contact, and
 * steps whose PTO damping is stiff at the stop (the stop's uniform RK4
 * substeps, gw_step_stats.resubstepped_stop). Found by the mutation round
 * (rv_mut_rt): a flipped stop torque sign in gwi_endstop, its no-pull
 * clamp removed or its spring power counted as dissipation survived every
 * other test.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <string.h>

#include <gyrowec/sim.h>

static const double LIMIT = 0.5;

/* The paper's hull, the paper's gyro with the stop at LIMIT and the
 * precession (e0, ed0) at t0, a PTO damper c (no spring), no wave. */
static gw_sim *stop_sim(double e0, double ed0, double c)
{
    gw_hull_params h;
    gw_paper_hull(&h);
    gw_gyro_params g;
    gw_paper_gyro(&g);
    g.model = GW_GYRO_REDUCED;
    g.precession_limit = LIMIT;
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = 0;
    p.damping = c;
    gw_wave w = {0, NULL};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.precession0 = e0;
    sp.precession_rate0 = ed0;
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, &g, &p, &w, &s));
    return s;
}

/* gw_sim_get_endstop's torque at states in contact on either side,
 * moving in and out, and under the no-pull clamp (1 + beta v <= 0). */
static void test_stop_torque_law(void **state)
{
    (void)state;
    const double k = 5000, beta = 0.3, pen = 0.06;
    const double rates[] = {2.0, 0.5, 0.0, -1.0, -3.0, -4.0, -6.0};
    for (int side = -1; side <= 1; side += 2) {
        for (size_t i = 0; i < sizeof rates / sizeof rates[0]; ++i) {
            /* outward rate v = sign(eps) eps' = rates[i] */
            const double e = side * (LIMIT + pen), ed = side * rates[i];
            gw_sim *s = stop_sim(e, ed, 10);
            gw_assert_ok(gw_sim_set_endstop(s, k, beta));
            gw_real ts = 99, kk = 0, bb = 0, loss = 99;
            gw_assert_ok(gw_sim_get_endstop(s, &kk, &bb, &ts, &loss));
            const double q = 1 + beta * rates[i];
            const double want = -side * k * pen * (q > 0 ? q : 0);
            /* the float build holds e = 0.56 to 3e-8 (p to 5e-7 relative) */
            gw_assert_near(ts, want, GW_TOL(1e-12, 2e-6), GW_TOL(1e-9, 1e-3));
            assert_true(kk == (gw_real)k && bb == (gw_real)beta);
            assert_true(loss == 0);
            if (q <= 0) assert_true(ts == 0); /* the clamp: no pull */
            gw_sim_free(s);
        }
    }
    /* out of contact: no torque */
    gw_sim *s = stop_sim(LIMIT - 0.01, 3.0, 10);
    gw_real ts = 99;
    gw_assert_ok(gw_sim_get_endstop(s, NULL, NULL, &ts, NULL));
    assert_true(ts == 0);
    gw_sim_free(s);
}

/* Released in contact at rest, the gimbal is pushed out by the stop
 * against a stiff PTO damper (c dt / I_eps > 0.5 with dt = 0.01: the
 * damping rule's substeps, and at the stop the stop's 34 uniform RK4
 * substeps). The stop's dissipated energy rises monotonically (its
 * integrand k beta p v^2 is >= 0 at every stage, so each RK4 increment is
 * >= 0), stays below the spring energy it started with, and the energy
 * balance closes at every step, mid-contact too (the spring energy k p^2/2
 * is in mechanical_energy, not in the stop's dissipation). */
static void test_stiff_damping_at_stop(void **state)
{
    (void)state;
    const double pen = 0.06, c = 200;
    gw_sim *s = stop_sim(LIMIT + pen, 0.0, c);
    gw_real k = 0, beta = 0;
    gw_assert_ok(gw_sim_get_endstop(s, &k, &beta, NULL, NULL));
    const double espring = 0.5 * k * pen * pen;
    gw_sim_energy e0 = {.struct_size = sizeof e0};
    gw_assert_ok(gw_sim_get_energy(s, &e0));
    double wprev = 0, worst = 0, wmax = 0;
    int in_contact_steps = 0;
    for (int i = 0; i < 100; ++i) {
        gw_assert_ok(gw_sim_step(s, 1));
        gw_real wstop = -1;
        gw_sim_energy e = {.struct_size = sizeof e};
        gw_sim_state x = {.struct_size = sizeof x};
        gw_assert_ok(gw_sim_get_endstop(s, NULL, NULL, NULL, &wstop));
        gw_assert_ok(gw_sim_get_energy(s, &e));
        gw_assert_ok(gw_sim_get_state(s, &x));
        if (fabs(x.precession) > LIMIT) in_contact_steps++;
        /* never decreasing (rounding of the sum only) */
        assert_true(wstop >= wprev - 1e-12 * espring);
        wprev = wstop;
        wmax = fmax(wmax, wstop);
        double dE = e.mechanical_energy - e0.mechanical_energy;
        double res = e.excitation_work + e.motor_work - dE - e.pto_energy - e.radiated_energy - e.damping_loss -
                     e.drag_loss;
        worst = fmax(worst, fabs(res));
    }
    print_message("stiff damping at the stop: %d steps in contact, stop loss %.6e J of %.6e J spring energy, "
                  "worst balance residual %.2e J\n",
                  in_contact_steps, wmax, espring, worst);
    assert_true(in_contact_steps >= 1);
    /* the stop took a part of the spring energy, the damper the rest */
    assert_true(wmax > 1e-3 * espring && wmax < espring);
    assert_true(worst < GW_TOL(1e-6, 1e-3) * espring);
    /* the stop's rule counted: steps at the stop taken as its 34 uniform
     * RK4 substeps (sqrt(k / I_eps) dt / 0.03 = 100 x 0.01 / 0.03 -> 34),
     * 4 right-hand sides each, and no discarded trial step */
    gw_step_stats st = {.struct_size = sizeof st};
    gw_assert_ok(gw_sim_get_stats(s, &st));
    print_message("stats: steps %llu substeps %llu max %llu damping %llu stop %llu sat %llu rk4 %llu rhs %llu "
                  "max rhs %llu\n",
                  (unsigned long long)st.steps, (unsigned long long)st.substeps,
                  (unsigned long long)st.max_substeps_in_step, (unsigned long long)st.resubstepped_damping,
                  (unsigned long long)st.resubstepped_stop, (unsigned long long)st.resubstepped_saturation,
                  (unsigned long long)st.rk4_steps, (unsigned long long)st.rhs_evaluations,
                  (unsigned long long)st.max_rhs_in_step);
    assert_true(st.steps == 100);
    assert_true(st.resubstepped_stop >= 1);
    assert_true(st.resubstepped_saturation == 0);
    assert_true(st.resubstepped_stop + st.resubstepped_damping == 100); /* c dt / I_eps > 0.5 throughout */
    assert_true(st.max_substeps_in_step == 34);
    assert_true(st.rk4_steps == st.substeps);
    assert_true(st.rhs_evaluations == 4 * st.substeps);
    assert_true(st.max_rhs_in_step == 4 * 34);
    gw_sim_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_stop_torque_law),
        cmocka_unit_test(test_stiff_damping_at_stop),
    };
    return gw_run_tests(tests);
}
