/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Energy balance of the simulator (docs/physics.md section 5):
 *   W_exc + W_motor = dE_mech + W_pto + W_rad + W_loss
 * to < 1e-6 of the largest term at dt = 0.01 for every gyro model, both
 * spin modes, with PTO saturation and with the end stop engaged; and, with
 * no radiation, no PTO and no excitation, conservation of the mechanical
 * energy to truncation error (the drift falls ~16x when dt halves); and a
 * gimbal hammering its stop, whose residual at dt = 0.01 is over 1e-6
 * (docs/physics.md section 4), converges with dt: truncation, not a leak.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gyrowec/sim.h>

static const double PI = 3.14159265358979323846;

/* The paper's hull (physics.md section 7) with Eq. 19 in controllable
 * canonical form (a dense A: exercises the dense radiation path too). */
static void paper_hull(gw_hull_params *h, int dense)
{
    gw_paper_hull_canonical(h);
    (void)dense;
}

static void paper_gyro(gw_gyro_params *g, gw_gyro_model model, gw_spin_mode spin, double limit)
{
    gw_gyro_params_init(g);
    g->spin_inertia = 3.07;
    g->transverse_inertia = 1.53;
    g->gimbal_inertia[0] = 0.3; /* gimbal inertias on, so every term of the FULL model acts */
    g->gimbal_inertia[1] = 0.4;
    g->gimbal_inertia[2] = 0.5;
    g->spin_speed = 2400 * 2 * PI / 60;
    g->model = model;
    g->spin_mode = spin;
    g->precession_limit = limit;
}

typedef struct run_result {
    double rel_residual, max_abs_torque, max_abs_eps;
    gw_real stop_loss;
} run_result;

/* The balance case: the paper hull with viscous damping 800, the gyro
   (model, spin, limit), the PTO spring 28.42 and damping 40 with torque_max
   tmax, the paper's wave; dt > 0 sets the step, else the default (*dt_used,
   if not NULL, gets the step taken). */
static gw_sim *balance_sim(gw_gyro_model model, gw_spin_mode spin, double limit, double tmax, double dt,
                           double *dt_used)
{
    gw_hull_params h;
    paper_hull(&h, 1);
    h.linear_damping = 800; /* viscous damping on */
    gw_gyro_params g;
    paper_gyro(&g, model, spin, limit);
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = 28.42;
    p.damping = 40;
    p.torque_max = tmax;
    gw_wave_component wc = {9434, 4.31, -PI / 2};
    gw_wave w = {1, &wc};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    if (dt > 0) sp.dt = dt;
    if (dt_used) *dt_used = sp.dt;
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, &g, &p, &w, &s));
    return s;
}

/* The energy balance's residual W_exc + W_mot - dE - W_pto - W_rad -
   W_loss between e0 and e, relative to its largest term. */
static double balance_rel(const gw_sim_energy *e0, const gw_sim_energy *e)
{
    double dE = e->mechanical_energy - e0->mechanical_energy;
    double res = e->excitation_work + e->motor_work - dE - e->pto_energy - e->radiated_energy - e->damping_loss;
    double scale = fmax(fmax(fabs(e->excitation_work), fabs(e->motor_work)),
                        fmax(fmax(fabs(dE), fabs(e->pto_energy)), fmax(fabs(e->radiated_energy), fabs(e->damping_loss))));
    return fabs(res) / scale;
}

static run_result run_balance(gw_gyro_model model, gw_spin_mode spin, double limit, double tmax,
                              double seconds)
{
    double dt;
    gw_sim *s = balance_sim(model, spin, limit, tmax, 0, &dt);
    gw_sim_energy e0 = {.struct_size = sizeof(gw_sim_energy)}, e = {.struct_size = sizeof(gw_sim_energy)};
    gw_assert_ok(gw_sim_get_energy(s, &e0));
    run_result rr = {0, 0, 0, 0};
    size_t n = (size_t)(seconds / dt + 0.5);
    for (size_t i = 0; i < n; ++i) {
        gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
        gw_assert_ok(gw_sim_step(s, 1));
        gw_assert_ok(gw_sim_get_state(s, &x));
        rr.max_abs_torque = fmax(rr.max_abs_torque, fabs(x.pto_torque));
        rr.max_abs_eps = fmax(rr.max_abs_eps, fabs(x.precession));
    }
    gw_assert_ok(gw_sim_get_energy(s, &e));
    double dE = e.mechanical_energy - e0.mechanical_energy;
    rr.rel_residual = balance_rel(&e0, &e);
    gw_assert_ok(gw_sim_get_endstop(s, NULL, NULL, NULL, &rr.stop_loss));
    print_message("model %d spin %d limit %g tmax %g: W_exc %.6e W_mot %.3e dE %.3e W_pto %.6e "
                  "W_rad %.6e W_loss %.6e (stop %.3e) residual %.2e relative\n",
                  (int)model, (int)spin, limit, tmax, e.excitation_work, e.motor_work, dE,
                  e.pto_energy, e.radiated_energy, e.damping_loss, rr.stop_loss, rr.rel_residual);
    assert_true(e.pto_energy > 0 && e.radiated_energy > 0 && e.damping_loss > 0);
    gw_sim_free(s);
    return rr;
}

static void test_balance_all_models(void **state)
{
    (void)state;
    const gw_gyro_model models[3] = {GW_GYRO_FULL, GW_GYRO_REDUCED, GW_GYRO_LINEAR};
    const gw_spin_mode spins[2] = {GW_SPIN_HELD, GW_SPIN_FREE};
    for (int m = 0; m < 3; ++m)
        for (int sp = 0; sp < 2; ++sp) {
            /* no stop, no saturation */
            run_result r = run_balance(models[m], spins[sp], INFINITY, INFINITY, 60);
            assert_true(r.rel_residual < GW_TOL(1e-6, 2e-5));
            assert_true(r.stop_loss == 0);
            /* saturated PTO */
            r = run_balance(models[m], spins[sp], INFINITY, 220, 60); /* 150 N m would let the gimbal tumble */
            assert_true(r.rel_residual < GW_TOL(1e-6, 2e-5));
            gw_assert_near(r.max_abs_torque, 220, GW_TOL(1e-12, 1e-6), 0); /* saturation was reached */
            /* end stop at 0.9 rad (the free precession exceeds 1.2 rad) */
            r = run_balance(models[m], spins[sp], 0.9, INFINITY, 60);
            /* float: ~30 RK4 substeps per contact step accumulate round-off in the
               energy integrals (~1e5 J each, ulp ~1e-2 J): measured 1e-4 */
            assert_true(r.rel_residual < GW_TOL(1e-6, 2e-4));
            assert_true(r.stop_loss > 0);
            assert_true(r.max_abs_eps > 0.9);
        }
}

/* Conservative system: no radiation, no PTO, no wave; E(t) = E(0) (FREE spin
 * or reduced models) or E(t) = E(0) + W_motor (HELD, FULL). */
static double drift(gw_gyro_model model, gw_spin_mode spin, double dt, double *scale_out)
{
    gw_hull_params h;
    gw_hull_params_init(&h);
    h.inertia = 20;
    h.a_inf = 5;
    h.restoring = 300;
    gw_gyro_params g;
    paper_gyro(&g, model, spin, INFINITY);
    g.spin_speed = 10; /* nutation ~4.5 rad/s: omega dt ~ 0.05 */
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.dt = dt;
    sp.pitch0 = 0.2;
    sp.precession_rate0 = 1.5;
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, &g, NULL, NULL, &s));
    gw_sim_energy e0 = {.struct_size = sizeof(gw_sim_energy)}, e = {.struct_size = sizeof(gw_sim_energy)};
    gw_sim_get_energy(s, &e0);
    double maxd = 0;
    size_t n = (size_t)(20.0 / dt + 0.5);
    double spin_e = 0.5 * g.spin_inertia * g.spin_speed * g.spin_speed;
    double exch = e0.mechanical_energy - spin_e; /* exchangeable part at t = 0 */
    for (size_t i = 0; i < n; ++i) {
        gw_assert_ok(gw_sim_step(s, 1));
        gw_sim_get_energy(s, &e);
        assert_true(e.excitation_work == 0 && e.pto_energy == 0 && e.radiated_energy == 0 && e.damping_loss == 0);
        maxd = fmax(maxd, fabs(e.mechanical_energy - e0.mechanical_energy - e.motor_work));
    }
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
    gw_sim_get_state(s, &x);
    assert_true(fabs(x.precession) > 0.1); /* the gyro really moved */
    *scale_out = exch;
    gw_sim_free(s);
    return maxd / exch;
}

static void test_conservation(void **state)
{
    (void)state;
    const gw_gyro_model models[3] = {GW_GYRO_FULL, GW_GYRO_REDUCED, GW_GYRO_LINEAR};
    for (int m = 0; m < 3; ++m)
        for (int sp = 0; sp < 2; ++sp) {
            double sc;
            double d1 = drift(models[m], (gw_spin_mode)sp, 0.01, &sc);
            double d2 = drift(models[m], (gw_spin_mode)sp, 0.005, &sc);
            print_message("model %d spin %d: max |E - E0 - W_mot| / E_exch = %.2e (dt 0.01), %.2e (dt 0.005), ratio %.1f\n",
                          m, sp, d1, d2, d1 / d2);
            /* float: E includes the flywheel's ~1e5 J kinetic energy, whose round-off
               (~1e-2 J per evaluation) is what float costs against E_exch (measured 3e-5) */
            assert_true(d1 < GW_TOL(1e-6, 1e-4));
            /* truncation error, not a modelling defect: falls ~2^4 (roundoff floor allowed);
               in float the round-off floor (~1e-5) is above the truncation error */
            if (!GW_TEST_FLOAT) assert_true(d1 / d2 > 10 || d2 < 1e-13);
        }
}

/* A gimbal hammering its stop (docs/physics.md section 4, "A gimbal
 * hammering its stop"; bench/bench_stop's "no radiation, Igx 0.3" cases):
 * the hull without radiation, the paper's gyro with I_gx = 0.3 kg m^2, the
 * resonant PTO stiffness, 50 s of the paper's wave moment. At dt = 0.01 the
 * balance residual is over the 1e-6 the milder stop cases above hold
 * (measured 4.4e-6, 3.4e-6, 1.1e-5), for the uniform substeps of v0.2 as
 * well. Both it and the precession converge as dt falls: the residual is
 * under 1e-6 at dt = 0.005 (measured 3.8e-7, 1.5e-7, 1.6e-7) and under
 * 1e-6 / 2^6 at dt = 0.00125 (third order from there; measured 1.9e-9,
 * 6.8e-10, 9.3e-9), and the precession's successive differences at t = 50 s
 * fall at least 6x per halving (order >= 2.6; measured 7.6-61x). */
static double hammer(double damping, double limit_deg, double dt, double *eps)
{
    gw_hull_params h;
    paper_hull(&h, 1);
    h.radiation.order = 0;
    gw_gyro_params g;
    gw_gyro_params_init(&g);
    g.spin_inertia = 3.07;
    g.transverse_inertia = 1.53;
    g.spin_speed = 2400 * 2 * PI / 60;
    g.gimbal_inertia[0] = 0.3;
    g.precession_limit = limit_deg * PI / 180;
    gw_wave_component wc = {9434, 4.31, -PI / 2};
    gw_wave w = {1, &wc};
    gw_pto_params p;
    gw_pto_params_init(&p);
    gw_assert_ok(gw_pto_resonant_stiffness(&g, wc.omega, &p.stiffness));
    p.damping = damping;
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.dt = dt;
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, &g, &p, &w, &s));
    gw_sim_energy e0 = {.struct_size = sizeof e0}, e = {.struct_size = sizeof e};
    gw_sim_state x = {.struct_size = sizeof x};
    gw_assert_ok(gw_sim_get_energy(s, &e0));
    gw_assert_ok(gw_sim_step(s, (size_t)(50.0 / dt + 0.5)));
    gw_assert_ok(gw_sim_get_energy(s, &e));
    gw_assert_ok(gw_sim_get_state(s, &x));
    gw_real stop_loss = 0;
    gw_assert_ok(gw_sim_get_endstop(s, NULL, NULL, NULL, &stop_loss));
    double dE = e.mechanical_energy - e0.mechanical_energy;
    double res = e.excitation_work + e.motor_work - dE - e.pto_energy - e.radiated_energy - e.damping_loss;
    double scale = fabs(e.excitation_work) + fabs(e.motor_work) + fabs(dE) + fabs(e.pto_energy) +
                   fabs(e.radiated_energy) + fabs(e.damping_loss);
    assert_true(stop_loss > 0.05 * e.damping_loss || (damping == 0 && stop_loss > 0)); /* it hammers */
    *eps = x.precession;
    gw_sim_free(s);
    return fabs(res) / scale;
}

static void test_stop_hammer_converges(void **state)
{
    (void)state;
    if (GW_TEST_FLOAT) {
        /* the float round-off floor (~1e-5, test_conservation) is above the
           truncation error this test follows */
        print_message("[  SKIP    ] float build: convergence below float round-off\n");
        skip();
    }
    static const double cases[3][2] = {{0.0, 30.0}, {40.0, 30.0}, {0.0, 60.0}};
    for (int c = 0; c < 3; ++c) {
        double r[4], e[4], dt = 0.01;
        for (int k = 0; k < 4; ++k, dt /= 2) r[k] = hammer(cases[c][0], cases[c][1], dt, &e[k]);
        double d1 = fabs(e[0] - e[1]), d2 = fabs(e[1] - e[2]), d3 = fabs(e[2] - e[3]);
        print_message("hammer c %g L %g: residual %.2e %.2e %.2e %.2e (dt 0.01 .. 0.00125); "
                      "precession differences %.2e %.2e %.2e (ratios %.1f %.1f)\n",
                      cases[c][0], cases[c][1], r[0], r[1], r[2], r[3], d1, d2, d3, d1 / d2, d2 / d3);
        assert_true(r[1] < 1e-6);
        assert_true(r[3] < 1e-6 / 64);
        assert_true(d2 < d1 / 6 && d3 < d2 / 6);
    }
}

/* A PTO saturation switching inside end-stop steps (docs/physics.md
 * section 4, "Saturation inside a contact step"): the paper case of
 * run_balance with the stop at 0.9 rad, torque_max 250 N m and power_max
 * 600 W, which engage and release while the gimbal is at or near the stop
 * (27 stop steps in 20 s by the test's count). The contact integrator locates
 * the switch as an event. At dt = 0.01 the balance residual is under 1e-6
 * (measured 6.8e-7; 6.5e-7 with v0.3's uniform redo), and against a run at
 * dt / 64 the precession error falls at least 8x per halving (measured
 * 1.26e-5, 9.3e-7, 6.3e-8 rad since conv6 locates a switch away from the
 * stop too; 3.3e-5, 5.8e-6, 1.3e-6 before) and the residual too (2.1e-7,
 * 1.5e-8); the
 * worst step's right-hand sides stay those of the contact pieces and the
 * located events (measured 71; the uniform redo took 200). */
typedef struct sat_run {
    double rel, *eps;
    size_t n, switching;
    uint64_t max_rhs, rhs, sat_steps;
} sat_run;

/* the case at dt with the stop at limit (INFINITY: none); eps every `every` steps */
static sat_run sat_run_tp(double limit, double tmax, double pmax, double dt, int every)
{
    const double secs = 20;
    gw_sim *s = balance_sim(GW_GYRO_FULL, GW_SPIN_HELD, limit, tmax, dt, NULL);
    gw_pto_law law;
    gw_assert_ok(gw_pto_law_init(&law));
    gw_assert_ok(gw_sim_get_pto_law(s, &law));
    law.power_max = pmax;
    gw_assert_ok(gw_sim_set_pto_law(s, &law));
    gw_sim_energy e0 = {.struct_size = sizeof e0}, e = {.struct_size = sizeof e};
    gw_assert_ok(gw_sim_get_energy(s, &e0));
    sat_run r = {0, NULL, 0, 0, 0, 0, 0};
    const size_t n = (size_t)(secs / dt + 0.5);
    r.n = n / (size_t)every;
    r.eps = test_malloc(r.n * sizeof(double));
    gw_step_stats a = {.struct_size = sizeof a}, b = {.struct_size = sizeof b};
    gw_sim_state x0 = {.struct_size = sizeof x0}, x = {.struct_size = sizeof x};
    gw_assert_ok(gw_sim_get_state(s, &x0));
    for (size_t i = 0; i < n; ++i) {
        gw_assert_ok(gw_sim_get_stats(s, &a));
        gw_assert_ok(gw_sim_step(s, 1));
        gw_assert_ok(gw_sim_get_stats(s, &b));
        gw_assert_ok(gw_sim_get_state(s, &x));
        /* a stop step whose ends differ in saturation (a rating holds at one only) */
        const int s0 = fabs(x0.pto_torque) > tmax * (1 - 1e-6) || fabs(x0.pto_torque * x0.precession_rate) > pmax * (1 - 1e-6);
        const int s1 = fabs(x.pto_torque) > tmax * (1 - 1e-6) || fabs(x.pto_torque * x.precession_rate) > pmax * (1 - 1e-6);
        if (b.resubstepped_stop > a.resubstepped_stop && s0 != s1) r.switching++;
        x0 = x;
        if ((i + 1) % (size_t)every == 0) r.eps[(i + 1) / (size_t)every - 1] = x.precession;
    }
    r.max_rhs = b.max_rhs_in_step;
    r.rhs = b.rhs_evaluations;
    r.sat_steps = b.resubstepped_saturation;
    gw_assert_ok(gw_sim_get_energy(s, &e));
    r.rel = balance_rel(&e0, &e);
    gw_sim_free(s);
    return r;
}

static sat_run stop_sat_run(double dt, int every) { return sat_run_tp(0.9, 250, 600, dt, every); }

static void test_stop_saturation_event(void **state)
{
    (void)state;
    sat_run r0 = stop_sat_run(0.01, 1);
    print_message("stop + saturation: residual %.2e at dt 0.01, %zu switching stop steps, max rhs in a step %llu\n",
                  r0.rel, r0.switching, (unsigned long long)r0.max_rhs);
    assert_true(r0.switching > 20); /* the case does what it is for */
    assert_true(r0.rel < GW_TOL(1e-6, 2e-4));
    /* the contact pieces (at most GWI_CONTACT_MAXP of 7) and the located
       events' redone pieces: well under the uniform redo's 200 */
    assert_true(r0.max_rhs <= 100);
    if (!GW_TEST_FLOAT) {
        /* convergence of the motion against dt / 64 (below float round-off in float) */
        sat_run ref = stop_sat_run(0.01 / 64, 64), r1 = stop_sat_run(0.005, 2), r2 = stop_sat_run(0.0025, 4);
        double d[3] = {0, 0, 0};
        const sat_run *rs[3] = {&r0, &r1, &r2};
        for (int k = 0; k < 3; ++k)
            for (size_t i = 0; i < ref.n; ++i) d[k] = fmax(d[k], fabs(rs[k]->eps[i] - ref.eps[i]));
        print_message("stop + saturation: precession error vs dt/64 %.2e %.2e %.2e rad, residual %.2e %.2e %.2e "
                      "(dt 0.01, 0.005, 0.0025; ref %.1e)\n",
                      d[0], d[1], d[2], r0.rel, r1.rel, r2.rel, ref.rel);
        /* >= 8x per halving: measured 13.5x, 14.8x (1.26e-5 / 9.34e-7 /
         * 6.33e-8 rad); 5.7x, 4.3x (3.32e-5 / 5.78e-6 / 1.33e-6) while a
         * saturation switch away from the stop was retaken in 8 uniform RK4
         * substeps across the kink (docs/physics.md section 4) */
        assert_true(d[1] < d[0] / 8 && d[2] < d[1] / 8);
        assert_true(r1.rel < r0.rel && r2.rel < r1.rel / 3);
        assert_true(d[0] < 1e-4);
        test_free(ref.eps);
        test_free(r1.eps);
        test_free(r2.eps);
    }
    test_free(r0.eps);
}

/* PTO ratings without an end stop (precession_limit infinite, the
 * default): the paper case of run_balance, 20 s, (a) torque_max 250 N m
 * (the gimbal swings to 1.53 rad), (b) torque_max 300 N m and power_max
 * 800 W (it goes over the top: 3.5 rad). A step whose RK4 stages see a
 * rating start or stop clipping is taken by the contact integrator, which
 * locates the switch (docs/physics.md section 4). Measured (double, host,
 * 2026-12-24), precession error against the run at dt / 64 at dt 0.01 /
 * 0.005 / 0.0025: (a) 2.39e-6 / 3.01e-7 / 4.54e-8 rad (7.9x, 6.6x per
 * halving), (b) 8.13e-5 / 8.06e-6 / 4.62e-7 (10.1x, 17.5x); balance
 * residual (a) 4.6e-7 / 3.0e-8 / 1.9e-9, (b) 3.1e-6 / 2.0e-7 / 1.2e-8; 50
 * and 73 saturation steps at dt 0.01, the worst step 20 right-hand sides,
 * 8800 and 9160 in all. Before (8 uniform RK4 substeps across the kink
 * without a stop): (a) 1.24e-5 / 4.12e-6 / 1.35e-6 rad (3.0x, 3.1x), (b)
 * 1.96e-4 / 3.86e-5 / 1.53e-5 (5.1x, 2.5x), the worst step 36, 9600 and
 * 10336 in all; the residuals the same to 2 digits. The same case without
 * ratings: 1.07e-6 / 6.45e-8 / 3.95e-9 rad (16.6x, 16.3x). */
static void test_saturation_no_stop(void **state)
{
    (void)state;
    static const double tp[2][3] = {{250, INFINITY, 12}, {300, 800, 10}}; /* tmax, pmax, ratio asserted */
    static const double dmax[2] = {2e-6, 1.5e-4};
    for (int c = 0; c < 2; ++c) {
        sat_run r0 = sat_run_tp(INFINITY, tp[c][0], tp[c][1], 0.01, 1);
        print_message("saturation, no stop (%g N m, %g W): residual %.2e at dt 0.01, %llu saturation steps, "
                      "rhs %llu, max rhs in a step %llu\n",
                      tp[c][0], tp[c][1], r0.rel, (unsigned long long)r0.sat_steps, (unsigned long long)r0.rhs,
                      (unsigned long long)r0.max_rhs);
        assert_true(r0.sat_steps > 40); /* the case does what it is for (measured 50, 73) */
        assert_true(r0.rel < GW_TOL(1e-5, 1e-4));
        /* the located switch's pieces: 20 (8 uniform substeps took 36) */
        assert_true(r0.max_rhs <= 24);
        if (!GW_TEST_FLOAT) {
            sat_run ref = sat_run_tp(INFINITY, tp[c][0], tp[c][1], 0.01 / 64, 64),
                    r1 = sat_run_tp(INFINITY, tp[c][0], tp[c][1], 0.005, 2),
                    r2 = sat_run_tp(INFINITY, tp[c][0], tp[c][1], 0.0025, 4);
            double d[3] = {0, 0, 0};
            const sat_run *rs[3] = {&r0, &r1, &r2};
            for (int k = 0; k < 3; ++k)
                for (size_t i = 0; i < ref.n; ++i) d[k] = fmax(d[k], fabs(rs[k]->eps[i] - ref.eps[i]));
            print_message("saturation, no stop: precession error vs dt/64 %.2e %.2e %.2e rad (%.1fx, %.1fx), "
                          "residual %.2e %.2e %.2e (dt 0.01, 0.005, 0.0025; ref %.1e)\n",
                          d[0], d[1], d[2], d[0] / d[1], d[1] / d[2], r0.rel, r1.rel, r2.rel, ref.rel);
            /* (a) >= 12x, (b) >= 10x per halving: measured 16.8x, 16.8x;
             * 13.2x, 20.0x with the switch located once more on the piece
             * redone to it (satconv; physics.md section 4); 7.9x, 6.6x;
             * 10.1x, 17.5x with the switch placed by the extension of a
             * piece straddling the kink (O(h^2)); the uniform substeps
             * gave 3.0x, 3.1x; 5.1x, 2.5x */
            assert_true(d[1] < d[0] / tp[c][2] && d[2] < d[1] / tp[c][2]);
            /* measured 1.33e-6, 8.29e-5 (2.39e-6, 8.13e-5 placed by the
             * straddling piece; 1.24e-5, 1.96e-4 by the substeps) */
            assert_true(d[0] < dmax[c]);
            assert_true(r1.rel < r0.rel / 8 && r2.rel < r1.rel / 8); /* measured 15x, 16x */
            test_free(ref.eps);
            test_free(r1.eps);
            test_free(r2.eps);
        }
        test_free(r0.eps);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_balance_all_models),
        cmocka_unit_test(test_conservation),
        cmocka_unit_test(test_stop_hammer_converges),
        cmocka_unit_test(test_stop_saturation_event),
        cmocka_unit_test(test_saturation_no_stop),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
