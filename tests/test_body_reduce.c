/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Reduction (physics.md section 9): pitch mask + one unit mounted with the
 * identity is the pitch-only model of section 2, so the body simulator must
 * reproduce gw_sim (same RK4, same dt, same substep rules) to rounding for
 * FULL, REDUCED, LINEAR, HELD and FREE spin, with the paper's radiation,
 * PTO saturation and the end stop, the PTO law of pto.h (sine spring,
 * reactive damping, power rating, limiting damping); and with no unit, the
 * hull alone.
 */
#include "gw_test.h"
#include "gw_paper.h"
#include "gw_body_fixture.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gyrowec/sim.h>

typedef struct rcase {
    gw_gyro_model model;
    gw_spin_mode spin;
    double tmax, limit, c;
    int dense, nogyro;
    int spring, reactive; /* the PTO law: GW_PTO_SPRING_*, reactive (c < 0) */
} rcase;

static void compare(const rcase *rc)
{
    gw_hull_params h;
    if (rc->dense) gw_paper_hull_canonical(&h);
    else gw_paper_hull(&h);
    h.linear_damping = (gw_real)500;
    gw_gyro_params g;
    gwt_gyro(&g, rc->model, rc->spin);
    g.precession_limit = (gw_real)rc->limit;
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = (gw_real)28.42;
    p.damping = (gw_real)(rc->reactive ? 0.0 : rc->c); /* a parameter set is never reactive */
    p.torque_max = (gw_real)rc->tmax;
    /* the sine spring and reactive damping are told as a law after creation */
    gw_pto_law l0;
    gw_assert_ok(gw_pto_law_from_params(&p, &l0));
    l0.damping = (gw_real)rc->c;
    l0.spring = (gw_pto_spring)rc->spring;
    l0.reactive = rc->reactive;
    const int told = rc->spring != GW_PTO_SPRING_LINEAR || rc->reactive;
    /* reactive cases: a tenth of the paper's wave (the gimbal would go over the top) */
    const double ws = rc->reactive ? 0.1 : 1.0;
    gw_wave_component wc[2] = {{(gw_real)(ws * GW_PAPER_MOMENT), (gw_real)GW_PAPER_OMEGA, (gw_real)-1.5707963267948966},
                               {(gw_real)(ws * 2000), (gw_real)3.1, (gw_real)0.7}};
    gw_wave w = {2, wc};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_sim *ref = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, rc->nogyro ? NULL : &g, rc->nogyro ? NULL : &p, &w, &ref));

    /* the same hull as a body: pitch row/column only, radiation on pitch */
    gw_body_params b;
    gw_body_params_init(&b);
    b.dof_mask = GW_DOF_PITCH;
    b.mass[4 * 7] = h.inertia;
    b.a_inf[4 * 7] = h.a_inf;
    b.restoring[4 * 7] = h.restoring;
    b.damping[4 * 7] = h.linear_damping;
    /* fill the other DOFs with junk that the mask must hide */
    b.mass[0] = (gw_real)1e3;
    b.restoring[2 * 7] = (gw_real)-5;
    b.damping[1] = (gw_real)7;
    const size_t n = h.radiation.order;
    gw_real ra[16], rb[4 * 6], rcm[6 * 4];
    memset(rb, 0, sizeof rb);
    memset(rcm, 0, sizeof rcm);
    for (size_t i = 0; i < n * n; ++i) ra[i] = h.radiation.a[i];
    for (size_t k = 0; k < n; ++k) {
        rb[k * 6 + 4] = h.radiation.b[k];
        rb[k * 6 + 2] = (gw_real)3; /* input from an inactive DOF: must not matter */
        rcm[4 * n + k] = h.radiation.c[k];
        rcm[0 * n + k] = (gw_real)9; /* output on an inactive DOF */
    }
    gw_radiation_mimo rm = {sizeof rm, n, ra, rb, rcm};
    b.radiation = &rm;
    gw_unit_params u;
    gw_unit_params_init(&u);
    u.gyro = &g;
    u.pto = &p;
    gw_real om[2], amp[12], ph[12];
    memset(amp, 0, sizeof amp);
    memset(ph, 0, sizeof ph);
    for (int k = 0; k < 2; ++k) {
        om[k] = wc[k].omega;
        amp[6 * k + 4] = wc[k].amplitude;
        ph[6 * k + 4] = wc[k].phase;
        amp[6 * k + 0] = (gw_real)1e4; /* surge excitation: masked out */
    }
    gw_body_wave bw = {sizeof bw, 2, om, amp, ph};
    gw_body_sim *s = NULL;
    gw_assert_ok(gw_body_sim_create(&sp, &b, rc->nogyro ? NULL : &u, rc->nogyro ? 0 : 1, &bw, &s));
    if (told && !rc->nogyro) {
        gw_assert_ok(gw_sim_set_pto_law(ref, &l0));
        gw_assert_ok(gw_body_sim_set_pto_law(s, 0, &l0));
    }

    double maxd = 0, maxe = 0, errd = 0, erre = 0, errm = 0, maxm = 0;
    gw_pto_params p2 = p;
    p2.stiffness = (gw_real)10;
    p2.damping = (gw_real)(rc->reactive ? 0.0 : rc->c * 1.5);
    for (int i = 0; i < 6000; ++i) {
        if (i == 3000 && !rc->nogyro && isinf(rc->tmax) && isinf(rc->limit)) {
            /* new PTO gains from the next step, in both (not in the cases with
             * kinks: the second half would tumble the gimbal, a chaotic motion) */
            if (rc->spring == GW_PTO_SPRING_LINEAR && !rc->reactive) {
                gw_assert_ok(gw_sim_set_pto(ref, &p2));
                gw_assert_ok(gw_body_sim_set_pto(s, 0, &p2));
            } else {
                /* the law as a value, with a power rating and limiting damping */
                gw_pto_law l, back;
                gw_assert_ok(gw_pto_law_init(&l));
                gw_assert_ok(gw_pto_law_from_params(&p2, &l));
                l.damping = (gw_real)(rc->c * 1.5);
                l.spring = l0.spring;
                l.reactive = l0.reactive;
                l.power_max = (gw_real)400;
                l.limit_onset = (gw_real)0.4;
                l.limit_inv_span = (gw_real)2;
                l.limit_gain = (gw_real)3;
                gw_assert_ok(gw_sim_set_pto_law(ref, &l));
                gw_assert_ok(gw_body_sim_set_pto_law(s, 0, &l));
                memset(&back, 0, sizeof back);
                back.struct_size = sizeof back;
                gw_assert_ok(gw_body_sim_get_pto_law(s, 0, &back));
                assert_memory_equal(&back, &l, sizeof l);
            }
        }
        gw_assert_ok(gw_sim_step(ref, 1));
        gw_assert_ok(gw_body_sim_step(s, 1));
        gw_sim_state a = {.struct_size = sizeof a};
        gw_assert_ok(gw_sim_get_state(ref, &a));
        GWT_OUT(gw_body_state, x);
        gw_assert_ok(gw_body_sim_get_state(s, &x));
        maxd = fmax(maxd, fabs(a.pitch));
        errd = fmax(errd, fabs((double)x.x[4] - (double)a.pitch));

        for (int k = 0; k < 6; ++k)
            if (k != 4) assert_true(x.x[k] == 0 && x.v[k] == 0);
        if (!rc->nogyro && i % 7 == 0) {
            GWT_OUT(gw_unit_state, us);
            gw_assert_ok(gw_body_sim_get_unit(s, 0, &us));
            maxe = fmax(maxe, fabs(a.precession));
            erre = fmax(erre, fabs((double)us.precession - (double)a.precession));
            maxm = fmax(maxm, fabs(a.gyro_moment));
            errm = fmax(errm, fabs((double)us.moment_on_hull[1] - (double)a.gyro_moment));
            gw_assert_near(us.pto_torque, a.pto_torque, GW_TOL(1e-7, 2e-2), GW_TOL(1e-9, 1e-2) * fabs((double)p.damping));
            gw_assert_near(us.spin_rate, a.spin_speed, GW_TOL(1e-12, 1e-5), 0);
            gw_assert_near(us.motor_torque, a.motor_torque, GW_TOL(1e-6, 2e-2), GW_TOL(1e-6, 2e-2) * maxm);
        }
    }
    gw_sim_energy e = {.struct_size = sizeof e};
    gw_assert_ok(gw_sim_get_energy(ref, &e));
    GWT_OUT(gw_body_energy, be);
    gw_assert_ok(gw_body_sim_get_energy(s, &be));
    print_message("model %d spin %d tmax %g limit %g dense %d nogyro %d: |pitch| %.4g err %.2e; "
                  "|eps| %.4g err %.2e; |gyro moment| %.4g err %.2e; W_pto %.6g vs %.6g\n",
                  (int)rc->model, (int)rc->spin, rc->tmax, rc->limit, rc->dense, rc->nogyro, maxd, errd,
                  maxe, erre, maxm, errm, (double)be.pto_energy, (double)e.pto_energy);
    /* rounding: 1e-9 of the amplitude over 6000 steps (the operations are the
     * same up to order; float: the float build's own rounding). The cases
     * avoid a tumbling gimbal (a torque limit far below the PD torque lets
     * it go over the top: chaotic, rounding differences grow exponentially). */
    const double tol = GW_TOL(1e-9, 3e-3);
    assert_true(errd <= tol * maxd);
    if (!rc->nogyro) {
        assert_true(erre <= tol * fmax(maxe, 1e-3));
        assert_true(errm <= GW_TOL(1e-7, 3e-2) * maxm);
    }
    const double esc = fabs(e.excitation_work);
    gw_assert_near(be.excitation_work, e.excitation_work, 0, tol * esc);
    gw_assert_near(be.pto_energy, e.pto_energy, 0, tol * esc);
    gw_assert_near(be.radiated_energy, e.radiated_energy, 0, tol * esc);
    gw_assert_near(be.motor_work, e.motor_work, 0, tol * esc);
    gw_assert_near((double)be.damping_loss + (double)be.endstop_loss, e.damping_loss, 0, tol * esc);
    gw_assert_near(be.mechanical_energy, e.mechanical_energy, 0, GW_TOL(1e-9, 1e-4) * fabs(e.mechanical_energy));
    gw_sim_free(ref);
    gw_body_sim_free(s);
}

static void test_reduce_full(void **st)
{
    (void)st;
    const rcase a = {GW_GYRO_FULL, GW_SPIN_HELD, INFINITY, INFINITY, 40, 0, 0, 0, 0};
    compare(&a);
    const rcase b = {GW_GYRO_FULL, GW_SPIN_FREE, INFINITY, INFINITY, 40, 1, 0, 0, 0};
    compare(&b);
}

static void test_reduce_reduced_linear(void **st)
{
    (void)st;
    const rcase a = {GW_GYRO_REDUCED, GW_SPIN_HELD, INFINITY, INFINITY, 40, 0, 0, 0, 0};
    compare(&a);
    const rcase b = {GW_GYRO_LINEAR, GW_SPIN_HELD, INFINITY, INFINITY, 40, 1, 0, 0, 0};
    compare(&b);
    const rcase c = {GW_GYRO_REDUCED, GW_SPIN_FREE, INFINITY, INFINITY, 40, 0, 0, 0, 0};
    compare(&c);
}

static void test_reduce_saturation_stop_stiff(void **st)
{
    (void)st;
    const rcase a = {GW_GYRO_FULL, GW_SPIN_HELD, 250, INFINITY, 40, 0, 0, 0, 0};
    compare(&a);
    const rcase b = {GW_GYRO_FULL, GW_SPIN_HELD, INFINITY, 0.6, 5, 0, 0, 0, 0};
    compare(&b);
    const rcase c = {GW_GYRO_FULL, GW_SPIN_FREE, 20, 0.6, 5, 0, 0, 0, 0};
    compare(&c);
    /* stiff PTO damping: c dt / I_eps > 0.5 (damping substeps) */
    const rcase d = {GW_GYRO_REDUCED, GW_SPIN_HELD, INFINITY, INFINITY, 400, 0, 0, 0, 0};
    compare(&d);
}

/* the PTO law of pto.h through both simulators: sine spring, reactive
 * (negative) damping, then (from step 3000) power rating and limiting
 * damping. The reactive PTO feeds the gimbal (W_pto < 0) until it turns
 * over and over (|eps| ~ 1e3 rad): a smooth, non-chaotic motion, so the two
 * simulators still agree to rounding. */
static void test_reduce_pto_law(void **st)
{
    (void)st;
    const rcase a = {GW_GYRO_FULL, GW_SPIN_HELD, INFINITY, INFINITY, 40, 0, 0, GW_PTO_SPRING_SINE, 0};
    compare(&a);
    const rcase b = {GW_GYRO_FULL, GW_SPIN_HELD, INFINITY, INFINITY, -1, 0, 0, GW_PTO_SPRING_LINEAR, 1};
    compare(&b);
    const rcase c = {GW_GYRO_REDUCED, GW_SPIN_HELD, INFINITY, INFINITY, -1, 0, 0, GW_PTO_SPRING_SINE, 1};
    compare(&c);
}

static void test_reduce_hull_only(void **st)
{
    (void)st;
    const rcase a = {GW_GYRO_FULL, GW_SPIN_HELD, INFINITY, INFINITY, 40, 0, 1, 0, 0};
    compare(&a);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reduce_full),
        cmocka_unit_test(test_reduce_reduced_linear),
        cmocka_unit_test(test_reduce_saturation_stop_stiff),
        cmocka_unit_test(test_reduce_pto_law),
        cmocka_unit_test(test_reduce_hull_only),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
