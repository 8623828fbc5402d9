/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Energy balance of the six-DOF body (physics.md section 9, body.h):
 *   W_exc + W_ext + W_motor = dE_mech + W_pto + W_rad + W_damp + W_rest + W_stop
 * to < 1e-6 of the largest term over long runs, for every variant (FULL
 * HELD / FREE, REDUCED, LINEAR), all six DOFs, two tilted units, with and
 * without radiation (modal and dense), PTO saturation, end stops and an
 * external force; no heap call while stepping; a saturation switching inside
 * end-stop steps (balance and precession converging with dt, the worst
 * step's right-hand sides bounded); and, with every source and
 * sink off, conservation of the mechanical energy with fourth-order
 * convergence in dt (an error in any gyroscopic term breaks it at O(1)).
 */
#include "gw_test.h"
#include "gw_body_fixture.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

typedef struct cfg {
    gw_gyro_model model;
    gw_spin_mode spin;
    int rad;          /* 0 none, 1 modal, 2 dense */
    int pto;          /* 0 none, 1 PD, 2 PD with saturation, 3 unit 0 sine spring and unit 1
                         reactive (c < 0) with a power rating (gw_body_sim_set_pto_law) */
    double limit;     /* end stop [rad] (INFINITY: none) */
    double seconds;
    double dt;        /* 0: default 0.01 s */
} cfg;

static const double W_OMEGA[2] = {1.3, 2.1};
/* per-DOF amplitudes (N, N m) and phases of the two components */
static const double W_AMP[12] = {800, 500, 3000, 900, 2500, 400, 300, 200, 1500, 600, 1200, 300};
static const double W_PH[12] = {0.1, 0.5, -0.3, 1.2, 0.7, -1.0, 2.0, -0.2, 0.4, 0.9, -0.6, 1.5};

/* The test wave (W_OMEGA, W_AMP, W_PH) in gw_real arrays the caller owns. */
static gw_body_wave wave_of(gw_real om[2], gw_real amp[12], gw_real ph[12])
{
    for (int i = 0; i < 2; ++i) om[i] = (gw_real)W_OMEGA[i];
    for (int i = 0; i < 12; ++i) {
        amp[i] = (gw_real)W_AMP[i];
        ph[i] = (gw_real)W_PH[i];
    }
    gw_body_wave w = {sizeof w, 2, om, amp, ph};
    return w;
}

static double run(const cfg *c, long *allocs, double *max_eps, double *stop_loss)
{
    gw_body_params b;
    gwt_rad R;
    gw_gyro_params g[2];
    gw_pto_params p[2];
    gw_unit_params u[2];
    gw_real om[2], amp[12], ph[12];
    gw_body_wave w = wave_of(om, amp, ph);
    gwt_hull(&b, GW_DOF_ALL);
    if (c->rad) {
        gwt_radiation(&R, c->rad == 2);
        b.radiation = &R.r;
    }
    for (int k = 0; k < 2; ++k) {
        gwt_gyro(&g[k], c->model, c->spin);
        g[k].precession_limit = (gw_real)c->limit;
        gw_pto_params_init(&p[k]);
        p[k].stiffness = (gw_real)(k == 0 ? 20.0 : 35.0);
        p[k].damping = (gw_real)(k == 0 ? 30.0 : 45.0);
        if (c->pto == 2) p[k].torque_max = (gw_real)25.0;
        gw_unit_params_init(&u[k]);
        u[k].gyro = &g[k];
        u[k].pto = c->pto ? &p[k] : NULL;
    }
    gwt_mount(u[0].mount, 0.3, -0.2, 0.5);
    gwt_mount(u[1].mount, -0.7, 0.4, 2.0);
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    if (c->dt > 0) sp.dt = (gw_real)c->dt;
    gw_body_sim *s = NULL;
    gw_assert_ok(gw_body_sim_create(&sp, &b, u, 2, &w, &s));
    const gw_real x0[6] = {0.01, -0.02, 0.03, 0.02, -0.01, 0.015};
    const gw_real v0[6] = {0.02, 0.01, -0.03, 0.05, 0.04, -0.03};
    gw_assert_ok(gw_body_sim_set_state(s, x0, v0));
    gw_assert_ok(gw_body_sim_set_unit_state(s, 0, (gw_real)(c->pto == 3 ? 1.4 : 0.2), (gw_real)-0.5));
    if (c->pto == 3) {
        gw_pto_law l0; /* unit 0: the sine spring, told as a law */
        gw_assert_ok(gw_pto_law_from_params(&p[0], &l0));
        l0.spring = GW_PTO_SPRING_SINE;
        gw_assert_ok(gw_body_sim_set_pto_law(s, 0, &l0));
        gw_pto_law l;
        gw_assert_ok(gw_pto_law_init(&l));
        l.stiffness = (gw_real)35.0;
        l.damping = (gw_real)-3.0;
        gw_assert_status(gw_body_sim_set_pto_law(s, 1, &l), GW_EINVAL); /* not asked for */
        l.reactive = 1;
        l.power_max = (gw_real)60.0;
        gw_assert_ok(gw_body_sim_set_pto_law(s, 1, &l));
    }
    const gw_real fx[6] = {100, -50, 200, 30, -80, 20};
    gw_assert_ok(gw_body_sim_set_force(s, fx));
    GWT_OUT(gw_body_energy, e0);
    GWT_OUT(gw_body_energy, e);
    gw_assert_ok(gw_body_sim_get_energy(s, &e0));
    size_t n = (size_t)(c->seconds / (double)sp.dt + 0.5);
    gw_alloc_reset();
    double me = 0;
    for (size_t i = 0; i < n; ++i) {
        gw_assert_ok(gw_body_sim_step(s, 1));
        if (i % 10 == 0) {
            GWT_OUT(gw_unit_state, us);
            gw_assert_ok(gw_body_sim_get_unit(s, 1, &us));
            me = fmax(me, fabs(us.precession));
        }
    }
    *allocs = gw_alloc_count();
    gw_assert_ok(gw_body_sim_get_energy(s, &e));
    double sc = 0;
    double res = gwt_balance(&e, e0.mechanical_energy, &sc);
    if (max_eps) *max_eps = me;
    if (stop_loss) *stop_loss = e.endstop_loss;
    print_message("max|eps1| %.3g dt %g; model %d spin %d rad %d pto %d limit %g: residual %.3e of %.4g J "
                  "(exc %.4g ext %.4g pto %.4g rad %.4g damp %.4g rest %.4g mot %.4g stop %.4g)\n",
                  me, (double)sp.dt, (int)c->model, (int)c->spin, c->rad, c->pto, c->limit, res, sc, (double)e.excitation_work,
                  (double)e.external_work, (double)e.pto_energy, (double)e.radiated_energy,
                  (double)e.damping_loss, (double)e.restoring_work, (double)e.motor_work,
                  (double)e.endstop_loss);
    /* physical signs: passive radiation, positive damping */
    if (c->rad) assert_true(e.radiated_energy > 0);
    assert_true(e.damping_loss > 0);
    gw_body_sim_free(s);
    return res;
}

static void check_cfg(const cfg *c)
{
    long allocs = -1;
    double me = 0, sl = 0;
    double res = run(c, &allocs, &me, &sl);
    /* float: the energy integrals accumulate round-off over n steps (~n eps_f
     * per flow, eps_f = 6e-8), so the float bound grows with the run length */
    assert_true(res < GW_TOL(1e-6, fmax(1e-3, 2e-7 * c->seconds / 0.01)));
    assert_int_equal(allocs, 0);
    if (isfinite(c->limit)) {
        assert_true(me > c->limit); /* the stop was reached */
        assert_true(sl > 0);
    }
}

static void test_balance_full_held(void **st)
{
    (void)st;
    for (int rad = 0; rad <= 2; ++rad) {
        cfg c = {GW_GYRO_FULL, GW_SPIN_HELD, rad, 1, INFINITY, 100, 0};
        check_cfg(&c);
    }
    /* a long run: 600 s (60000 steps) */
    cfg l = {GW_GYRO_FULL, GW_SPIN_HELD, 1, 2, 0.9, 600, 0};
    check_cfg(&l);
}

static void test_balance_full_free(void **st)
{
    (void)st;
    cfg c = {GW_GYRO_FULL, GW_SPIN_FREE, 1, 1, INFINITY, 100, 0};
    check_cfg(&c);
    cfg d = {GW_GYRO_FULL, GW_SPIN_FREE, 0, 1, INFINITY, 60, 0};
    check_cfg(&d);
}

static void test_balance_reduced_linear(void **st)
{
    (void)st;
    cfg c = {GW_GYRO_REDUCED, GW_SPIN_HELD, 1, 1, INFINITY, 100, 0};
    check_cfg(&c);
    cfg d = {GW_GYRO_LINEAR, GW_SPIN_HELD, 2, 1, INFINITY, 100, 0};
    check_cfg(&d);
    cfg e = {GW_GYRO_LINEAR, GW_SPIN_HELD, 0, 1, INFINITY, 60, 0};
    check_cfg(&e);
}

/* the PTO law of pto.h: a sine spring (potential k (1 - cos eps), inside
 * pto_energy as in gw_sim) from a large precession, and a reactive unit
 * (negative damping under a power rating: it feeds power into its gimbal) */
static void test_balance_sine_reactive(void **st)
{
    (void)st;
    const gw_gyro_model m[3] = {GW_GYRO_FULL, GW_GYRO_REDUCED, GW_GYRO_LINEAR};
    for (int k = 0; k < 3; ++k) {
        /* dt 0.005: the tumbling reactive gimbal (|eps| > 2 pi) makes the
         * truncation error 1.6e-6 at 0.01 s (FULL), 8.6e-8 at 0.005 s (ratio
         * 19: fourth order, measured) */
        cfg c = {m[k], GW_SPIN_HELD, 1, 3, INFINITY, 60, 0.005};
        check_cfg(&c);
    }
    cfg f = {GW_GYRO_FULL, GW_SPIN_FREE, 2, 3, 1.2, 60, 0};
    check_cfg(&f);
}

static void test_balance_saturation_endstop(void **st)
{
    (void)st;
    const gw_gyro_model m[3] = {GW_GYRO_FULL, GW_GYRO_REDUCED, GW_GYRO_LINEAR};
    for (int k = 0; k < 3; ++k) {
        cfg c = {m[k], GW_SPIN_HELD, 1, 2, INFINITY, 60, 0};
        check_cfg(&c);
        /* a free gimbal against the stops */
        cfg d = {m[k], GW_SPIN_HELD, 1, 0, 0.35, 60, 0};
        check_cfg(&d);
    }
    cfg f = {GW_GYRO_FULL, GW_SPIN_FREE, 1, 2, 0.35, 60, 0};
    check_cfg(&f);
}

/* Balance residual [J] with no sources or sinks but the spin motor (HELD),
 * after T seconds at dt; *scale: the kinetic energy exchanged. */
static double drift(gw_gyro_model model, gw_spin_mode spin, double dt, double T, double *E0)
{
    gw_body_params b;
    gwt_hull(&b, GW_DOF_ALL);
    memset(b.damping, 0, sizeof b.damping);
    b.restoring[3 * 6 + 5] = b.restoring[5 * 6 + 3]; /* symmetric C: no restoring work */
    gw_gyro_params g[2];
    gw_unit_params u[2];
    for (int k = 0; k < 2; ++k) {
        gwt_gyro(&g[k], model, spin);
        gw_unit_params_init(&u[k]);
        u[k].gyro = &g[k];
    }
    gwt_mount(u[0].mount, 0.3, -0.2, 0.5);
    gwt_mount(u[1].mount, -0.7, 0.4, 2.0);
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.dt = (gw_real)dt;
    gw_body_sim *s = NULL;
    gw_assert_ok(gw_body_sim_create(&sp, &b, u, 2, NULL, &s));
    const gw_real x0[6] = {0.01, -0.02, 0.03, 0.02, -0.01, 0.015};
    const gw_real v0[6] = {0.02, 0.01, -0.03, 0.05, 0.04, -0.03};
    gw_assert_ok(gw_body_sim_set_state(s, x0, v0));
    gw_assert_ok(gw_body_sim_set_unit_state(s, 0, (gw_real)0.4, (gw_real)1.5));
    gw_assert_ok(gw_body_sim_set_unit_state(s, 1, (gw_real)-0.3, (gw_real)-1.0));
    GWT_OUT(gw_body_energy, e0);
    GWT_OUT(gw_body_energy, e);
    gw_assert_ok(gw_body_sim_get_energy(s, &e0));
    gw_assert_ok(gw_body_sim_step(s, (size_t)(T / dt + 0.5)));
    gw_assert_ok(gw_body_sim_get_energy(s, &e));
    gw_body_sim_free(s);
    assert_true(e.excitation_work == 0 && e.external_work == 0 && e.damping_loss == 0 &&
                e.restoring_work == 0 && e.pto_energy == 0);
    double sc = 0;
    double r = gwt_balance(&e, e0.mechanical_energy, &sc);
    /* scale: the hull and gimbal energy (without the spins' 1/2 J W0^2) for a
     * conservative system, the motor work for a HELD FULL spin */
    const double espin = 2 * 0.5 * 3.07 * 251.32741228718345 * 251.32741228718345;
    *E0 = model == GW_GYRO_FULL && spin == GW_SPIN_HELD ? sc : fabs((double)e0.mechanical_energy - espin);
    return r * sc;
}

static void test_conservation_order(void **st)
{
    (void)st;
    GW_SKIP_IN_FLOAT("a fourth-order drift is below float round-off");
    const gw_gyro_model m[3] = {GW_GYRO_FULL, GW_GYRO_REDUCED, GW_GYRO_LINEAR};
    for (int k = 0; k < 4; ++k) {
        gw_gyro_model model = k < 3 ? m[k] : GW_GYRO_FULL;
        gw_spin_mode spin = k < 3 ? GW_SPIN_HELD : GW_SPIN_FREE;
        double E0 = 0;
        double d1 = drift(model, spin, 0.01, 20, &E0);
        double d2 = drift(model, spin, 0.005, 20, &E0);
        double d3 = drift(model, spin, 0.0025, 20, &E0);
        print_message("model %d spin %d: residual %.3e, %.3e, %.3e J at dt 0.01, 0.005, 0.0025 "
                      "(ratios %.1f, %.1f), largest term %.4g J\n", (int)model, (int)spin, d1, d2, d3,
                      d1 / d2, d2 / d3, E0);
        assert_true(E0 > 1.0);
        assert_true(d3 < 1e-6 * E0);
        /* fourth order: the ratio tends to 16 (pre-asymptotic at dt = 0.01
         * for the fast gimbal-hull nutation of the tilted units) */
        assert_true(fmax(d1 / d2, d2 / d3) > 11.0);
        assert_true(d1 / d3 > 40.0);
    }
}

/* A PTO saturation switching inside end-stop steps, six DOFs (docs/physics.md
 * section 4, "Saturation inside a contact step"; the body's counterpart of
 * tests/test_sim_energy.c test_stop_saturation_event): run()'s two tilted
 * FULL, HELD units with modal radiation and the external force, torque_max
 * 25 N m on both and the stop at 0.9 rad (the cfg {FULL, HELD, 1, 2, 0.9}
 * of test_balance_full_held), 20 s. Measured (double, host, 2026-12-24):
 * 993 stop steps at dt = 0.01, 103 of them switching (a unit's |T| at
 * torque_max at one end of the step only); balance residual 7.2e-8 /
 * 1.8e-9 / 5.9e-11 at dt 0.01 / 0.005 / 0.0025; the worst step 63 / 49 / 49
 * right-hand sides; the largest precession error of either unit against
 * the run at dt / 64, 1.83e-5 / 2.03e-6 / 1.84e-7 rad (9.0x, 11.0x per
 * halving). Before conv6 a saturation switch in a step away from the stop
 * was retaken in 8 uniform RK4 substeps across the kink (locally second
 * order, its error's sign and size set by where the kink falls in its
 * substep): 2.85e-5 / 1.54e-5 / 2.50e-6 rad, only 1.85x at the first
 * halving, the error's sign alternating with dt; the contact's own pieces
 * made no difference (4x finer: 2.90e-5 / 1.50e-5 / 2.51e-6; docs/physics.md
 * section 4). Before the satevent merge (the uniform redo at the stop too):
 * residual 8.9e-8 / 7.8e-9 / 6.6e-10, precession error 2.82e-5 / 1.51e-5 /
 * 1.78e-6 rad, the worst step 185 / 103 / 57 right-hand sides. */
typedef struct sat_run {
    double rel, *eps; /* balance residual; both units' precession every `every` steps */
    size_t n, switching, stop_steps;
    uint64_t max_rhs, rhs, sat_steps;
} sat_run;

/* the case at dt with the stop at limit (INFINITY: none) */
/* The saturation cases' two units (FULL, HELD spin; PTO 20 / 35 N m/rad,
 * 30 / 45 N m s/rad, torque_max tmax, end stop at limit) and their mounts. */
static void sat_units(gw_gyro_params g[2], gw_pto_params p[2], gw_unit_params u[2], double limit, double tmax)
{
    for (int k = 0; k < 2; ++k) {
        gwt_gyro(&g[k], GW_GYRO_FULL, GW_SPIN_HELD);
        g[k].precession_limit = (gw_real)limit;
        gw_pto_params_init(&p[k]);
        p[k].stiffness = (gw_real)(k == 0 ? 20.0 : 35.0);
        p[k].damping = (gw_real)(k == 0 ? 30.0 : 45.0);
        p[k].torque_max = (gw_real)tmax;
        gw_unit_params_init(&u[k]);
        u[k].gyro = &g[k];
        u[k].pto = &p[k];
    }
    gwt_mount(u[0].mount, 0.3, -0.2, 0.5);
    gwt_mount(u[1].mount, -0.7, 0.4, 2.0);
}

static sat_run sat_run_at(double limit, double dt, int every)
{
    const double tmax = 25, secs = 20;
    gw_body_params b;
    gwt_rad R;
    gw_gyro_params g[2];
    gw_pto_params p[2];
    gw_unit_params u[2];
    gw_real om[2], amp[12], ph[12];
    gw_body_wave w = wave_of(om, amp, ph);
    gwt_hull(&b, GW_DOF_ALL);
    gwt_radiation(&R, 0);
    b.radiation = &R.r;
    sat_units(g, p, u, limit, tmax);
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.dt = (gw_real)dt;
    gw_body_sim *s = NULL;
    gw_assert_ok(gw_body_sim_create(&sp, &b, u, 2, &w, &s));
    const gw_real x0[6] = {0.01, -0.02, 0.03, 0.02, -0.01, 0.015};
    const gw_real v0[6] = {0.02, 0.01, -0.03, 0.05, 0.04, -0.03};
    gw_assert_ok(gw_body_sim_set_state(s, x0, v0));
    gw_assert_ok(gw_body_sim_set_unit_state(s, 0, (gw_real)0.2, (gw_real)-0.5));
    const gw_real fx[6] = {100, -50, 200, 30, -80, 20};
    gw_assert_ok(gw_body_sim_set_force(s, fx));
    GWT_OUT(gw_body_energy, e0);
    GWT_OUT(gw_body_energy, e);
    gw_assert_ok(gw_body_sim_get_energy(s, &e0));
    sat_run r = {0, NULL, 0, 0, 0, 0, 0, 0};
    const size_t n = (size_t)(secs / dt + 0.5);
    r.n = n / (size_t)every;
    r.eps = test_malloc(2 * r.n * sizeof(double));
    GWT_OUT(gw_step_stats, a);
    GWT_OUT(gw_step_stats, st);
    int sat0[2];
    for (size_t k = 0; k < 2; ++k) {
        GWT_OUT(gw_unit_state, us);
        gw_assert_ok(gw_body_sim_get_unit(s, k, &us));
        sat0[k] = fabs((double)us.pto_torque) > tmax * (1 - 1e-6);
    }
    for (size_t i = 0; i < n; ++i) {
        gw_assert_ok(gw_body_sim_get_stats(s, &a));
        gw_assert_ok(gw_body_sim_step(s, 1));
        gw_assert_ok(gw_body_sim_get_stats(s, &st));
        int sw = 0;
        for (size_t k = 0; k < 2; ++k) {
            GWT_OUT(gw_unit_state, us);
            gw_assert_ok(gw_body_sim_get_unit(s, k, &us));
            /* the rating holds at one end of the step only */
            const int s1 = fabs((double)us.pto_torque) > tmax * (1 - 1e-6);
            sw |= s1 != sat0[k];
            sat0[k] = s1;
            if ((i + 1) % (size_t)every == 0) r.eps[2 * ((i + 1) / (size_t)every - 1) + k] = us.precession;
        }
        if (st.resubstepped_stop > a.resubstepped_stop) {
            r.stop_steps++;
            if (sw) r.switching++;
        }
        if (st.resubstepped_saturation > a.resubstepped_saturation && !isfinite(limit) && sw) r.switching++;
    }
    r.max_rhs = st.max_rhs_in_step;
    r.rhs = st.rhs_evaluations;
    r.sat_steps = st.resubstepped_saturation;
    gw_assert_ok(gw_body_sim_get_energy(s, &e));
    double sc = 0;
    r.rel = gwt_balance(&e, e0.mechanical_energy, &sc);
    assert_true(isfinite(limit) ? e.endstop_loss > 0 : e.endstop_loss == 0);
    print_message("%s dt %g: residual %.2e of %.4g J, %zu stop steps, %zu switching, "
                  "max rhs in a step %llu\n",
                  isfinite(limit) ? "stop + saturation" : "saturation, no stop", dt, r.rel, sc, r.stop_steps,
                  r.switching, (unsigned long long)r.max_rhs);
    gw_body_sim_free(s);
    return r;
}

static sat_run stop_sat_run(double dt, int every) { return sat_run_at(0.9, dt, every); }

static void test_stop_saturation_event(void **st)
{
    (void)st;
    sat_run r0 = stop_sat_run(0.01, 1);
    /* the case does what it is for (measured 103 switching stop steps, float too) */
    assert_true(r0.switching > 50);
    /* measured 7.2e-8 (double), 9.7e-7 (float: the bound of check_cfg) */
    assert_true(r0.rel < GW_TOL(1e-6, 1e-3));
    /* the contact pieces and the located events' redone pieces (measured 63,
     * float 63; the uniform redo of main before the satevent merge took 185) */
    assert_true(r0.max_rhs <= 100);
    if (!GW_TEST_FLOAT) {
        /* convergence against dt / 64 (below float round-off in float:
         * measured 5e-4 rad at every dt) */
        sat_run ref = stop_sat_run(0.01 / 64, 64), r1 = stop_sat_run(0.005, 2), r2 = stop_sat_run(0.0025, 4);
        double d[3] = {0, 0, 0};
        const sat_run *rs[3] = {&r0, &r1, &r2};
        for (int k = 0; k < 3; ++k)
            for (size_t i = 0; i < 2 * ref.n; ++i) d[k] = fmax(d[k], fabs(rs[k]->eps[i] - ref.eps[i]));
        print_message("stop + saturation: precession error vs dt/64 %.2e %.2e %.2e rad, residual %.2e %.2e %.2e "
                      "(dt 0.01, 0.005, 0.0025; ref %.1e), max rhs %llu %llu %llu\n",
                      d[0], d[1], d[2], r0.rel, r1.rel, r2.rel, ref.rel, (unsigned long long)r0.max_rhs,
                      (unsigned long long)r1.max_rhs, (unsigned long long)r2.max_rhs);
        /* the residual falls >= 10x per halving (measured 40x, 31x) */
        assert_true(r1.rel < r0.rel / 10 && r2.rel < r1.rel / 10);
        /* the precession error: under 1e-4 rad at dt = 0.01 (measured 1.83e-5),
         * falling >= 4x per halving (measured 9.0x, 11.0x; 1.85x and 6.2x with
         * the uniform substeps across a kink away from the stop, see above) */
        assert_true(d[0] < 1e-4);
        assert_true(d[1] < d[0] / 4 && d[2] < d[1] / 4);
        assert_true(r1.switching > 50 && r2.switching > 50); /* measured 99, 93 */
        assert_true(r1.max_rhs <= 100 && r2.max_rhs <= 100); /* measured 49, 49 */
        test_free(ref.eps);
        test_free(r1.eps);
        test_free(r2.eps);
    }
    test_free(r0.eps);
}

/* The same case without the stop (precession_limit infinite, the
 * default): the gimbals go over the top (5.5 rad), a step whose stages see
 * torque_max start or stop clipping is taken by the contact integrator,
 * which locates the switch (docs/physics.md section 4). Measured (double,
 * host, 2026-12-24) at dt 0.01 / 0.005 / 0.0025: 117 / 117 / 118 switching
 * steps; the largest precession error of either unit against the run at
 * dt / 64 5.85e-4 / 4.08e-5 / 2.61e-6 rad (14.3x, 15.6x per halving);
 * balance residual 6.0e-7 / 4.2e-8 / 2.7e-9; the worst step 28 right-hand
 * sides, 9888 in all at dt 0.01. Before (8 uniform RK4 substeps across
 * the kink without a stop): 5.07e-4 / 3.77e-5 / 1.07e-5 rad (13.5x, 3.5x),
 * the same residuals to 2 digits, the worst step 36, 11744 in all. */
static void test_saturation_no_stop(void **st)
{
    (void)st;
    sat_run r0 = sat_run_at(INFINITY, 0.01, 1);
    assert_true(r0.switching > 100); /* the case does what it is for (measured 117) */
    assert_true(r0.stop_steps == 0);
    assert_true(r0.rel < GW_TOL(1e-6, 1e-3)); /* measured 6.0e-7 */
    assert_true(r0.max_rhs <= 32);            /* measured 28 (36 with the uniform substeps) */
    if (!GW_TEST_FLOAT) {
        sat_run ref = sat_run_at(INFINITY, 0.01 / 64, 64), r1 = sat_run_at(INFINITY, 0.005, 2),
                r2 = sat_run_at(INFINITY, 0.0025, 4);
        double d[3] = {0, 0, 0};
        const sat_run *rs[3] = {&r0, &r1, &r2};
        for (int k = 0; k < 3; ++k)
            for (size_t i = 0; i < 2 * ref.n; ++i) d[k] = fmax(d[k], fabs(rs[k]->eps[i] - ref.eps[i]));
        print_message("saturation, no stop: precession error vs dt/64 %.2e %.2e %.2e rad (%.1fx, %.1fx), "
                      "residual %.2e %.2e %.2e (dt 0.01, 0.005, 0.0025; ref %.1e), switching %zu %zu %zu, "
                      "rhs %llu %llu %llu, max rhs %llu %llu %llu\n",
                      d[0], d[1], d[2], d[0] / d[1], d[1] / d[2], r0.rel, r1.rel, r2.rel, ref.rel, r0.switching,
                      r1.switching, r2.switching, (unsigned long long)r0.rhs, (unsigned long long)r1.rhs,
                      (unsigned long long)r2.rhs, (unsigned long long)r0.max_rhs, (unsigned long long)r1.max_rhs,
                      (unsigned long long)r2.max_rhs);
        /* >= 8x per halving (measured 14.3x, 15.6x; 13.5x, 3.5x with the
         * uniform substeps), under 1e-3 rad at dt 0.01 */
        assert_true(d[1] < d[0] / 8 && d[2] < d[1] / 8);
        assert_true(d[0] < 1e-3);
        assert_true(r1.rel < r0.rel / 10 && r2.rel < r1.rel / 10); /* measured 14x, 15x */
        test_free(ref.eps);
        test_free(r1.eps);
        test_free(r2.eps);
    }
    test_free(r0.eps);
}

/* The rule of docs/physics.md section 4 (satloc): a saturation switch is
 * located when the body has the contact integrator's work space (a finite
 * stop or torque_max at creation) or its integrated vector (ny + the
 * stepped integrals) is at most 32 long (the vectors then on the stack);
 * a body with neither, given the rating after creation, keeps its size and
 * the 8 uniform substeps per switching step. The case of
 * test_saturation_no_stop, 2 s, with its 8 radiation states or with 32
 * (big: 16 lightly damped modal pairs added to no DOF's B, C row). */
static void body_no_stop(double tmax_create, int big, gw_body_sim **out, size_t *bytes)
{
    enum { N = 32 };
    static gw_real ra[N * N], rb[N * 6], rc[6 * N];
    gw_body_params b;
    gwt_rad R;
    gw_gyro_params g[2];
    gw_pto_params p[2];
    gw_unit_params u[2];
    static gw_real om[2], amp[12], ph[12];
    gw_body_wave w = wave_of(om, amp, ph);
    gwt_hull(&b, GW_DOF_ALL);
    gwt_radiation(&R, 0);
    b.radiation = &R.r;
    gw_radiation_mimo rbig = {sizeof rbig, N, ra, rb, rc};
    if (big) {
        memset(ra, 0, sizeof ra);
        memset(rb, 0, sizeof rb);
        memset(rc, 0, sizeof rc);
        for (int k = 0; k < N / 2; ++k) {
            ra[(2 * k) * N + 2 * k] = ra[(2 * k + 1) * N + 2 * k + 1] = (gw_real)-1;
            ra[(2 * k) * N + 2 * k + 1] = (gw_real)(1 + k);
            ra[(2 * k + 1) * N + 2 * k] = (gw_real)-(1 + k);
        }
        b.radiation = &rbig;
    }
    sat_units(g, p, u, INFINITY, tmax_create);
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_assert_ok(gw_body_sim_workspace_size(&sp, &b, u, 2, &w, bytes));
    gw_assert_ok(gw_body_sim_create(&sp, &b, u, 2, &w, out));
    const gw_real x0[6] = {0.01, -0.02, 0.03, 0.02, -0.01, 0.015};
    const gw_real v0[6] = {0.02, 0.01, -0.03, 0.05, 0.04, -0.03};
    gw_assert_ok(gw_body_sim_set_state(*out, x0, v0));
    gw_assert_ok(gw_body_sim_set_unit_state(*out, 0, (gw_real)0.2, (gw_real)-0.5));
    for (size_t k = 0; k < 2; ++k) {
        gw_pto_law law;
        gw_assert_ok(gw_pto_law_init(&law));
        gw_assert_ok(gw_body_sim_get_pto_law(*out, k, &law));
        law.torque_max = (gw_real)25;
        gw_assert_ok(gw_body_sim_set_pto_law(*out, k, &law));
    }
}

static void test_saturation_rule(void **st)
{
    (void)st;
    for (int big = 0; big < 2; ++big) {
        gw_body_sim *a = NULL, *b = NULL;
        size_t ba = 0, bb = 0;
        body_no_stop(25, big, &a, &ba);       /* the rating at creation */
        body_no_stop(INFINITY, big, &b, &bb); /* set only after creation */
        /* 10 (ny + nw) reals more with the rating at creation (measured
         * 8208 against 4848 B in double, 4560 against 2880 B in float, 8
         * radiation states); without, the size of before */
        print_message("%d radiation states: workspace with the rating at creation %zu B, without %zu B\n",
                      big ? 32 : 8, ba, bb);
        assert_true(ba >= bb + 10 * (big ? 48 : 24) * sizeof(gw_real)); /* ny */
        gw_assert_ok(gw_body_sim_step(a, 200));
        gw_assert_ok(gw_body_sim_step(b, 200));
        GWT_OUT(gw_step_stats, sa);
        GWT_OUT(gw_step_stats, sb);
        gw_assert_ok(gw_body_sim_get_stats(a, &sa));
        gw_assert_ok(gw_body_sim_get_stats(b, &sb));
        print_message("2 s: saturation steps %llu / %llu, substeps %llu / %llu, max substeps %llu / %llu\n",
                      (unsigned long long)sa.resubstepped_saturation, (unsigned long long)sb.resubstepped_saturation,
                      (unsigned long long)sa.substeps, (unsigned long long)sb.substeps,
                      (unsigned long long)sa.max_substeps_in_step, (unsigned long long)sb.max_substeps_in_step);
        assert_true(sa.resubstepped_saturation > 5 && sb.resubstepped_saturation > 5);
        assert_true(sa.resubstepped_stop == 0 && sb.resubstepped_stop == 0 && sb.resubstepped_damping == 0);
        /* at creation: located, a few pieces of at most dt / 2 (measured 14
         * switching steps, at most 4 pieces in one) */
        assert_true(sa.max_substeps_in_step < 8);
        if (big) {
            /* later, 48 + integrals > 32: every switching step in 8 uniform substeps */
            assert_true(sb.substeps == 200 - sb.resubstepped_saturation + 8 * sb.resubstepped_saturation);
            assert_true(sb.max_substeps_in_step == 8);
        } else {
            /* later, 24 + integrals <= 32: located with the vectors on the stack, the same steps */
            assert_true(sb.substeps == sa.substeps && sb.max_substeps_in_step == sa.max_substeps_in_step);
            GWT_OUT(gw_body_state, xa);
            GWT_OUT(gw_body_state, xb);
            gw_assert_ok(gw_body_sim_get_state(a, &xa));
            gw_assert_ok(gw_body_sim_get_state(b, &xb));
            assert_true(memcmp(&xa, &xb, sizeof xa) == 0);
        }
        gw_body_sim_free(a);
        gw_body_sim_free(b);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_balance_full_held),
        cmocka_unit_test(test_balance_full_free),
        cmocka_unit_test(test_balance_reduced_linear),
        cmocka_unit_test(test_balance_sine_reactive),
        cmocka_unit_test(test_balance_saturation_endstop),
        cmocka_unit_test(test_conservation_order),
        cmocka_unit_test(test_stop_saturation_event),
        cmocka_unit_test(test_saturation_no_stop),
        cmocka_unit_test(test_saturation_rule),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
