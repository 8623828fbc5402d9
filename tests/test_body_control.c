/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * control: a controller driving the PTO law of one unit of the six-DOF body
 * (gw_body_sim_set_controller, lib/control/control_body.c). Truth: the
 * pitch-only simulator with the same controller (pitch mask + one unit with
 * identity mount reduces to it, physics.md section 9), the energy balance
 * of the body with two controlled units, and the told law after detaching.
 */
#include "gw_test.h"
#include "gw_paper.h"
#include "gw_body_fixture.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#include <gyrowec/body_io.h>
#include <gyrowec/control.h>

/* The paper's hull as a pitch-only body (radiation on pitch). */
static void pitch_body(const gw_hull_params *h, gw_body_params *b, gw_radiation_mimo *rm, gw_real *ra,
                       gw_real *rb, gw_real *rc)
{
    const size_t n = h->radiation.order;
    gw_body_params_init(b);
    b->dof_mask = GW_DOF_PITCH;
    b->mass[4 * 7] = h->inertia;
    b->a_inf[4 * 7] = h->a_inf;
    b->restoring[4 * 7] = h->restoring;
    b->damping[4 * 7] = h->linear_damping;
    memset(rb, 0, n * 6 * sizeof *rb);
    memset(rc, 0, n * 6 * sizeof *rc);
    for (size_t i = 0; i < n * n; ++i) ra[i] = h->radiation.a[i];
    for (size_t k = 0; k < n; ++k) {
        rb[k * 6 + 4] = h->radiation.b[k];
        rc[4 * n + k] = h->radiation.c[k];
    }
    rm->struct_size = sizeof *rm;
    rm->order = n;
    rm->a = ra;
    rm->b = rb;
    rm->c = rc;
    b->radiation = rm;
}

/* Pitch mask + identity mount + a TRACKING controller (fed by the pitch rate
 * or the precession rate) in an irregular three-component sea, with a reset
 * half way: gw_body_sim equals gw_sim with a twin controller to rounding. */
#ifndef WS
#define WS 0.2
#endif
static void test_reduces_to_sim(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_paper_hull(&h);
    gw_gyro_params g;
    gw_paper_gyro(&g);
    g.precession_limit = (gw_real)1.3;
    gw_wave_component wc[3] = {{(gw_real)(WS * GW_PAPER_MOMENT), (gw_real)GW_PAPER_OMEGA, (gw_real)-1.5707963267948966},
                               {(gw_real)(0.3 * WS * GW_PAPER_MOMENT), (gw_real)3.3, (gw_real)0.7},
                               {(gw_real)(0.15 * WS * GW_PAPER_MOMENT), (gw_real)5.2, (gw_real)2.1}};
    gw_wave w = {3, wc};
    gw_real om[3], amp[18] = {0}, ph[18] = {0};
    for (int k = 0; k < 3; ++k) {
        om[k] = wc[k].omega;
        amp[6 * k + 4] = wc[k].amplitude;
        ph[6 * k + 4] = wc[k].phase;
    }
    gw_body_wave bw = {sizeof bw, 3, om, amp, ph};
    gw_real ra[16], rb[24], rc[24];
    gw_radiation_mimo rm;
    gw_body_params b;
    pitch_body(&h, &b, &rm, ra, rb, rc);
    for (int src = 0; src < 2; ++src) {
        gw_control_params cp;
        gw_assert_ok(gw_control_params_init(&cp));
        cp.mode = GW_CONTROL_TRACKING;
        cp.source = src ? GW_CONTROL_SOURCE_PRECESSION_RATE : GW_CONTROL_SOURCE_PITCH_RATE;
        cp.omega_init = (gw_real)(0.8 * GW_PAPER_OMEGA);
        cp.torque_max = (gw_real)120;
        cp.precession_limit = (gw_real)1.1;
        gw_control *c1 = NULL, *c2 = NULL;
        gw_assert_ok(gw_control_create(&cp, &h, &g, &c1));
        gw_assert_ok(gw_control_create(&cp, &h, &g, &c2));
        gw_sim_params sp;
        gw_sim_params_init(&sp);
        gw_sim *ref = NULL;
        gw_assert_ok(gw_sim_create(&sp, &h, &g, NULL, &w, &ref));
        gw_unit_params u;
        gw_unit_params_init(&u);
        u.gyro = &g;
        gw_body_sim *s = NULL;
        gw_assert_ok(gw_body_sim_create(&sp, &b, &u, 1, &bw, &s));
        gw_assert_ok(gw_sim_set_controller(ref, c1));
        gw_assert_ok(gw_body_sim_set_controller(s, 0, c2));
        double maxd = 0, maxe = 0, errd = 0, erre = 0, errk = 0, maxk = 0;
        gw_alloc_reset();
        for (int i = 0; i < 16000; ++i) {
            if (i == 9000) { /* the controllers are reset at the next step */
                gw_assert_ok(gw_sim_reset(ref));
                gw_assert_ok(gw_body_sim_reset(s));
            }
            gw_assert_ok(gw_sim_step(ref, 1));
            gw_assert_ok(gw_body_sim_step(s, 1));
            gw_sim_state a = {.struct_size = sizeof a};
            gw_assert_ok(gw_sim_get_state(ref, &a));
            GWT_OUT(gw_body_state, x);
            gw_assert_ok(gw_body_sim_get_state(s, &x));
            GWT_OUT(gw_unit_state, us);
            gw_assert_ok(gw_body_sim_get_unit(s, 0, &us));
            maxd = fmax(maxd, fabs(a.pitch));
            errd = fmax(errd, fabs((double)x.x[4] - (double)a.pitch));
            maxe = fmax(maxe, fabs(a.precession));
            erre = fmax(erre, fabs((double)us.precession - (double)a.precession));
            gw_control_status s1, s2;
            s1.struct_size = s2.struct_size = sizeof s1;
            gw_assert_ok(gw_control_get_status(c1, &s1));
            gw_assert_ok(gw_control_get_status(c2, &s2));
            maxk = fmax(maxk, fabs(s1.stiffness));
            errk = fmax(errk, fabs((double)s1.stiffness - (double)s2.stiffness));
        }
        assert_true(gw_alloc_count() == 0);
        gw_sim_energy e = {.struct_size = sizeof e};
        gw_assert_ok(gw_sim_get_energy(ref, &e));
        GWT_OUT(gw_body_energy, be);
        gw_assert_ok(gw_body_sim_get_energy(s, &be));
        gw_control_status s2;
        s2.struct_size = sizeof s2;
        gw_assert_ok(gw_control_get_status(c2, &s2));
        print_message("source %d: |pitch| %.4g err %.2e; |eps| %.4g err %.2e; k %.4g err %.2e; "
                      "W_pto %.6g vs %.6g; omega_est %.4f (crossings %lu)\n",
                      src, maxd, errd, maxe, erre, maxk, errk, (double)be.pto_energy, (double)e.pto_energy,
                      (double)s2.omega_estimate, s2.crossings);
        /* the controller really adapted (else the test could not fail on the feed) */
        assert_true(s2.crossings > 20);
        assert_true(fabs((double)s2.omega_estimate / (0.8 * GW_PAPER_OMEGA) - 1) > 0.02);
        const double tol = GW_TOL(1e-9, 3e-3);
        assert_true(errd <= tol * maxd);
        assert_true(erre <= tol * maxe);
        assert_true(errk <= GW_TOL(1e-9, 3e-3) * maxk);
        gw_assert_near(be.pto_energy, e.pto_energy, 0, tol * fabs(e.excitation_work));
        gw_assert_near(be.excitation_work, e.excitation_work, 0, tol * fabs(e.excitation_work));
        gw_sim_free(ref);
        gw_body_sim_free(s);
        gw_control_free(c1);
        gw_control_free(c2);
    }
}

/* Two tilted units on the six-DOF hull, each with its own controller (one
 * TRACKING from the hull rate on its q axis with a torque rating, one FIXED
 * with precession limiting), radiation: the energy
 * balance closes (the law changes only between steps, evaluated at every
 * stage, so the PTO energy integral stays exact). */
static void test_two_units_energy(void **state)
{
    (void)state;
    gw_body_params b;
    gwt_rad R;
    gwt_hull(&b, GW_DOF_ALL);
    gwt_radiation(&R, 0);
    b.radiation = &R.r;
    gw_gyro_params g[2];
    gw_unit_params u[2];
    for (int k = 0; k < 2; ++k) {
        gwt_gyro(&g[k], k ? GW_GYRO_REDUCED : GW_GYRO_FULL, k ? GW_SPIN_HELD : GW_SPIN_FREE);
        g[k].precession_limit = (gw_real)INFINITY; /* no end stop: float rounding at a stiff contact */
        gw_unit_params_init(&u[k]);
        u[k].gyro = &g[k];
    }
    gwt_mount(u[0].mount, 0.3, -0.2, 0.5);
    gwt_mount(u[1].mount, -0.7, 0.4, 2.0);
    gw_hull_params h;
    gw_paper_hull(&h); /* the controller's plant model (not the body: a model error) */
    gw_control_params cp[2];
    gw_control *c[2] = {NULL, NULL};
    gw_assert_ok(gw_control_params_init(&cp[0]));
    cp[0].mode = GW_CONTROL_TRACKING;
    cp[0].source = GW_CONTROL_SOURCE_PITCH_RATE; /* the hull rate on the unit's q axis */
    cp[0].omega_init = (gw_real)1.5;
    cp[0].torque_max = (gw_real)40;
    gw_assert_ok(gw_control_params_init(&cp[1]));
    cp[1].stiffness = (gw_real)35;
    cp[1].damping = (gw_real)45;
    cp[1].precession_limit = (gw_real)1.0;
    cp[1].limit_gain = (gw_real)10;
    for (int k = 0; k < 2; ++k) gw_assert_ok(gw_control_create(&cp[k], &h, &g[k], &c[k]));
    const double om_d[2] = {1.3, 2.1};
    const double amp_d[12] = {800, 500, 3000, 900, 2500, 400, 300, 200, 1500, 600, 1200, 300};
    const double ph_d[12] = {0.1, 0.5, -0.3, 1.2, 0.7, -1.0, 2.0, -0.2, 0.4, 0.9, -0.6, 1.5};
    gw_real om[2], amp[12], ph[12];
    for (int i = 0; i < 2; ++i) om[i] = (gw_real)om_d[i];
    for (int i = 0; i < 12; ++i) {
        amp[i] = (gw_real)amp_d[i];
        ph[i] = (gw_real)ph_d[i];
    }
    gw_body_wave w = {sizeof w, 2, om, amp, ph};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_body_sim *s = NULL;
    gw_assert_ok(gw_body_sim_create(&sp, &b, u, 2, &w, &s));
    gw_assert_ok(gw_body_sim_set_unit_state(s, 0, (gw_real)0.2, (gw_real)-0.5));
    for (int k = 0; k < 2; ++k) gw_assert_ok(gw_body_sim_set_controller(s, (size_t)k, c[k]));
    GWT_OUT(gw_body_energy, e0);
    GWT_OUT(gw_body_energy, e);
    gw_assert_ok(gw_body_sim_get_energy(s, &e0));
    gw_alloc_reset();
    double me = 0;
    for (int i = 0; i < 30000; ++i) {
        gw_assert_ok(gw_body_sim_step(s, 1));
        GWT_OUT(gw_unit_state, us);
        gw_assert_ok(gw_body_sim_get_unit(s, 1, &us));
        me = fmax(me, fabs(us.precession));
    }
    assert_true(gw_alloc_count() == 0);
    gw_assert_ok(gw_body_sim_get_energy(s, &e));
    double sc = 0;
    const double res = gwt_balance(&e, e0.mechanical_energy, &sc);
    gw_control_status st;
    st.struct_size = sizeof st;
    gw_assert_ok(gw_control_get_status(c[0], &st));
    print_message("two controlled units, 300 s: residual %.3e of %.4g J (pto %.4g stop %.4g), max|eps1| %.3g, "
                  "unit 0 omega_est %.4f k %.4g c %.4g\n",
                  res, sc, (double)e.pto_energy, (double)e.endstop_loss, me, (double)st.omega_estimate,
                  (double)st.stiffness, (double)st.damping);
    assert_true(e.pto_energy > 0);
    assert_true(st.crossings > 20); /* unit 0's controller adapted */
    assert_true(res < GW_TOL(1e-6, 1e-3));
    gw_body_sim_free(s);
    for (int k = 0; k < 2; ++k) gw_control_free(c[k]);
}

/* Detaching restores the told law; a law told while attached is kept for
 * then; save/restore refuse while a controller drives a unit. */
static void test_detach_and_save(void **state)
{
    (void)state;
    gw_body_params b;
    gwt_hull(&b, GW_DOF_ALL);
    gw_gyro_params g;
    gwt_gyro(&g, GW_GYRO_FULL, GW_SPIN_HELD);
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = (gw_real)20;
    p.damping = (gw_real)30;
    gw_unit_params u[2];
    for (int k = 0; k < 2; ++k) {
        gw_unit_params_init(&u[k]);
        u[k].gyro = &g;
        u[k].pto = &p;
    }
    gwt_mount(u[1].mount, 0.2, 0.1, -0.4);
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_body_sim *s = NULL;
    gw_assert_ok(gw_body_sim_create(&sp, &b, u, 2, NULL, &s));
    gw_assert_ok(gw_body_sim_set_unit_state(s, 1, (gw_real)0.3, (gw_real)0));
    gw_control_params cp;
    gw_assert_ok(gw_control_params_init(&cp));
    cp.stiffness = (gw_real)70;
    cp.damping = (gw_real)5;
    gw_control *c = NULL;
    gw_assert_ok(gw_control_create(&cp, NULL, &g, &c));
    size_t bytes = 0;
    gw_assert_ok(gw_body_sim_state_size(s, &bytes));
    unsigned char *buf = test_malloc(bytes);
    gw_assert_ok(gw_body_sim_save_state(s, buf, bytes));

    gw_pto_law told, got, other;
    gw_assert_ok(gw_pto_law_from_params(&p, &told));
    gw_assert_ok(gw_body_sim_set_controller(s, 1, c));
    gw_assert_status(gw_body_sim_save_state(s, buf, bytes), GW_EUNSUP);
    gw_assert_status(gw_body_sim_restore_state(s, buf, bytes), GW_EUNSUP);
    gw_assert_ok(gw_body_sim_step(s, 10));
    memset(&got, 0, sizeof got);
    got.struct_size = sizeof got;
    gw_assert_ok(gw_body_sim_get_pto_law(s, 1, &got));
    assert_true(got.stiffness == (gw_real)70 && got.damping == (gw_real)5);
    GWT_OUT(gw_unit_state, us);
    gw_assert_ok(gw_body_sim_get_unit(s, 1, &us));
    /* the controller's law acts: T = -70 eps - 5 eps' */
    gw_assert_near(us.pto_torque, -70 * (double)us.precession - 5 * (double)us.precession_rate, GW_TOL(1e-12, 1e-5),
                   GW_TOL(1e-12, 1e-5));
    /* a law told meanwhile waits for the detach */
    gw_assert_ok(gw_pto_law_init(&other));
    other.stiffness = (gw_real)11;
    other.damping = (gw_real)13;
    gw_assert_ok(gw_body_sim_set_pto_law(s, 1, &other));
    gw_assert_ok(gw_body_sim_get_pto_law(s, 1, &got));
    assert_true(got.stiffness == (gw_real)70);
    gw_assert_ok(gw_body_sim_set_controller(s, 1, NULL));
    gw_assert_ok(gw_body_sim_get_pto_law(s, 1, &got));
    assert_memory_equal(&got, &other, sizeof got);
    gw_assert_ok(gw_body_sim_get_unit(s, 1, &us));
    gw_assert_near(us.pto_torque, -11 * (double)us.precession - 13 * (double)us.precession_rate, GW_TOL(1e-12, 1e-5),
                   GW_TOL(1e-12, 1e-5));
    /* unit 0 never attached: its told law */
    gw_assert_ok(gw_body_sim_get_pto_law(s, 0, &got));
    assert_memory_equal(&got, &told, sizeof got);
    /* detached: save/restore work again */
    gw_assert_ok(gw_body_sim_restore_state(s, buf, bytes));
    gw_assert_ok(gw_body_sim_save_state(s, buf, bytes));
    test_free(buf);
    gw_body_sim_free(s);
    gw_control_free(c);
}

static void test_bad_input(void **state)
{
    (void)state;
    gw_body_params b;
    gwt_hull(&b, GW_DOF_PITCH);
    gw_gyro_params g;
    gwt_gyro(&g, GW_GYRO_REDUCED, GW_SPIN_HELD);
    gw_unit_params u;
    gw_unit_params_init(&u);
    u.gyro = &g;
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_body_sim *s = NULL;
    gw_assert_ok(gw_body_sim_create(&sp, &b, &u, 1, NULL, &s));
    gw_control_params cp;
    gw_assert_ok(gw_control_params_init(&cp));
    cp.stiffness = (gw_real)10;
    size_t bytes = 0;
    gw_assert_ok(gw_control_workspace_size(&cp, NULL, &g, &bytes));
    void *mem = test_malloc(bytes + GW_CONTROL_ALIGN);
    void *al = (void *)(((uintptr_t)mem + GW_CONTROL_ALIGN - 1) & ~(uintptr_t)(GW_CONTROL_ALIGN - 1));
    gw_control *c = NULL;
    gw_assert_ok(gw_control_init_static(&cp, NULL, &g, al, bytes, &c));

    gw_assert_status(gw_body_sim_set_controller(NULL, 0, c), GW_EINVAL);
    gw_assert_status(gw_body_sim_set_controller(NULL, 0, NULL), GW_EINVAL);
    gw_assert_status(gw_body_sim_set_controller(s, 1, c), GW_ESIZE);
    gw_assert_status(gw_body_sim_set_controller(s, (size_t)-1, NULL), GW_ESIZE);
    unsigned char dead[64] = {0};
    gw_assert_status(gw_body_sim_set_controller(s, 0, (gw_control *)dead), GW_ESTATE);
    gw_assert_status(gw_body_sim_set_controller((gw_body_sim *)dead, 0, c), GW_ESTATE);
    gw_assert_status(gw_body_sim_set_controller((gw_body_sim *)dead, 0, NULL), GW_ESTATE);
    /* nothing attached by the failures: save works */
    gw_assert_ok(gw_body_sim_state_size(s, &bytes));
    unsigned char *buf = test_malloc(bytes);
    gw_assert_ok(gw_body_sim_save_state(s, buf, bytes));

    /* updated elsewhere with a later time: the step stops with GW_ESTATE */
    gw_assert_ok(gw_body_sim_set_controller(s, 0, c));
    gw_assert_ok(gw_body_sim_step(s, 5));
    gw_real T = 0;
    gw_assert_ok(gw_control_update(c, (gw_real)100, 0, 0, 0, &T));
    gw_assert_status(gw_body_sim_step(s, 1), GW_ESTATE);
    /* the controller dies (its block zeroed): GW_ESTATE, not a crash */
    memset(al, 0, bytes);
    gw_assert_status(gw_body_sim_step(s, 1), GW_ESTATE);
    /* detaching always works */
    gw_assert_ok(gw_body_sim_set_controller(s, 0, NULL));
    gw_assert_ok(gw_body_sim_step(s, 1));
    test_free(buf);
    test_free(mem);
    gw_body_sim_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reduces_to_sim),
        cmocka_unit_test(test_two_units_energy),
        cmocka_unit_test(test_detach_and_save),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
