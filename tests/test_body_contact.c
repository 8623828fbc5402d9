/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The six-DOF body's setters mid-run at the end stops: whatever the
 * end-stop contact integrator takes from the configuration (the end
 * stop's rate and damping, whether a PTO rating can clip a unit's torque,
 * the stepped integrals) must follow every change (written for a cache of
 * those fields, 9ed6b4a, since reverted: the body fills them at each step
 * at the stop; the tests hold either way). Truth: a body
 * whose end stops and PTO laws are changed mid-run, while it is pressed
 * into its stops, continues bit for bit as a fresh simulator that restores
 * the state saved right after the change (its model filled from the
 * restored values), also after a controller (a law source) is detached;
 * a PTO law set before the first step gives the bits of the same law
 * given at creation. Each case checks that the change does
 * change the trajectory (a stale model would show).
 */
#include "gw_test.h"
#include "gw_body_fixture.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gyrowec/body_io.h>
#include <gyrowec/control.h>

/* The two-unit six-DOF fixture with end stops on both units, driven hard
 * into them; tmax: unit 1's PTO torque rating (INFINITY: none). */
static gw_body_sim *make(double tmax)
{
    gw_body_params b;
    gwt_hull(&b, GW_DOF_ALL);
    gwt_rad R;
    gwt_radiation(&R, 0);
    b.radiation = &R.r;
    gw_gyro_params g[2];
    gwt_gyro(&g[0], GW_GYRO_FULL, GW_SPIN_FREE);
    gwt_gyro(&g[1], GW_GYRO_REDUCED, GW_SPIN_HELD);
    g[0].precession_limit = (gw_real)0.5;
    g[1].precession_limit = (gw_real)0.6;
    gw_pto_params p[2];
    gw_unit_params u[2];
    for (int k = 0; k < 2; ++k) {
        gw_pto_params_init(&p[k]);
        p[k].stiffness = (gw_real)20;
        p[k].damping = (gw_real)30;
        gw_unit_params_init(&u[k]);
        u[k].gyro = &g[k];
        u[k].pto = &p[k];
    }
    p[0].torque_max = (gw_real)25;
    p[1].torque_max = (gw_real)tmax;
    gwt_mount(u[1].mount, 0.3, 0.2, 1.1);
    gw_real om[2] = {(gw_real)2.5, (gw_real)1.7}, amp[12], ph[12];
    const double a0[6] = {2000, 1500, 8000, 3000, 9000, 1000};
    for (int k = 0; k < 6; ++k) {
        amp[k] = (gw_real)(3 * a0[k]);
        amp[6 + k] = (gw_real)(1.5 * a0[5 - k]);
        ph[k] = (gw_real)k;
        ph[6 + k] = (gw_real)(0.5 * k);
    }
    gw_body_wave bw = {sizeof bw, 2, om, amp, ph};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_body_sim *s = NULL;
    gw_assert_ok(gw_body_sim_create(&sp, &b, u, 2, &bw, &s));
    return s;
}

/* Everything the getters report, for bitwise comparison (padding zeroed). */
typedef struct snap {
    gw_body_state x;
    gw_body_energy e;
    gw_unit_state u[2];
    gw_step_stats st;
} snap;

static void take(const gw_body_sim *s, snap *o)
{
    memset(o, 0, sizeof *o);
    o->x.struct_size = sizeof o->x;
    o->e.struct_size = sizeof o->e;
    o->st.struct_size = sizeof o->st;
    gw_assert_ok(gw_body_sim_get_state(s, &o->x));
    gw_assert_ok(gw_body_sim_get_energy(s, &o->e));
    gw_assert_ok(gw_body_sim_get_stats(s, &o->st));
    for (size_t k = 0; k < 2; ++k) {
        o->u[k].struct_size = sizeof o->u[k];
        gw_assert_ok(gw_body_sim_get_unit(s, k, &o->u[k]));
    }
}

static int same(const snap *a, const snap *b)
{
    return memcmp(&a->x, &b->x, sizeof a->x) == 0 && memcmp(&a->e, &b->e, sizeof a->e) == 0 &&
           memcmp(a->u, b->u, sizeof a->u) == 0;
}

static unsigned char *save(const gw_body_sim *s, size_t *bytes)
{
    gw_assert_ok(gw_body_sim_state_size(s, bytes));
    unsigned char *buf = malloc(*bytes);
    assert_non_null(buf);
    gw_assert_ok(gw_body_sim_save_state(s, buf, *bytes));
    return buf;
}

/* Steps at the stop since the last call (resubstepped_stop grew). */
static uint64_t stop_steps(const gw_body_sim *s, uint64_t *last)
{
    GWT_OUT(gw_step_stats, st);
    gw_assert_ok(gw_body_sim_get_stats(s, &st));
    const uint64_t d = st.resubstepped_stop - *last;
    *last = st.resubstepped_stop;
    return d;
}

/* The changes a setter makes to the contact model's inputs. */
enum { CH_ENDSTOP, CH_PTO, CH_PTO_LAW };

static void change(gw_body_sim *s, int kind)
{
    if (kind == CH_ENDSTOP) {
        /* stiffer and more damped stops: the contact rates, damping and
         * substep counts */
        gw_assert_ok(gw_body_sim_set_endstop(s, 0, (gw_real)4000, (gw_real)0.5));
        gw_assert_ok(gw_body_sim_set_endstop(s, 1, (gw_real)900, (gw_real)2));
    } else if (kind == CH_PTO) {
        /* unit 1 gets a rating that clips: its model gets the law (a
         * saturation switch becomes a located event) */
        gw_pto_params p;
        gw_pto_params_init(&p);
        p.stiffness = (gw_real)20;
        p.damping = (gw_real)30;
        p.torque_max = (gw_real)12;
        gw_assert_ok(gw_body_sim_set_pto(s, 1, &p));
    } else {
        GWT_OUT(gw_pto_law, l);
        gw_assert_ok(gw_body_sim_get_pto_law(s, 1, &l));
        l.torque_max = (gw_real)15;
        l.power_max = (gw_real)20;
        gw_assert_ok(gw_body_sim_set_pto_law(s, 1, &l));
    }
}

/* End stop or PTO law changed mid-run (one setter, kind): the run goes on
 * as a fresh simulator restored from the state saved right after the
 * change, and not as the run without the change. */
static void mid_run(int kind)
{
    gw_body_sim *a = make((double)INFINITY), *b = make((double)INFINITY), *c = make((double)INFINITY);
    uint64_t last = 0;
    gw_assert_ok(gw_body_sim_step(a, 300));
    assert_true(stop_steps(a, &last) > 100); /* the model has been used */
    size_t n0 = 0, n1 = 0;
    unsigned char *before = save(a, &n0);
    change(a, kind);
    unsigned char *after = save(a, &n1);
    gw_assert_ok(gw_body_sim_step(a, 300));
    assert_true(stop_steps(a, &last) > 100);
    GWT_OUT(gw_step_stats, sa);
    gw_assert_ok(gw_body_sim_get_stats(a, &sa));

    /* the fresh simulator (created with the old values) restores the new ones */
    gw_assert_ok(gw_body_sim_restore_state(b, after, n1));
    gw_assert_ok(gw_body_sim_step(b, 300));
    /* the run without the change */
    gw_assert_ok(gw_body_sim_restore_state(c, before, n0));
    gw_assert_ok(gw_body_sim_step(c, 300));
    snap ra, rb, rc;
    take(a, &ra);
    take(b, &rb);
    take(c, &rc);
    assert_true(same(&ra, &rb));
    assert_memory_equal(&ra.st, &rb.st, sizeof ra.st);
    assert_false(same(&ra, &rc));
    print_message("change %d mid-run: %llu stop steps, %llu rhs; eps1 %.6f (unchanged run %.6f)\n", kind,
                  (unsigned long long)sa.resubstepped_stop, (unsigned long long)sa.rhs_evaluations,
                  (double)ra.u[1].precession, (double)rc.u[1].precession);
    free(before);
    free(after);
    gw_body_sim_free(a);
    gw_body_sim_free(b);
    gw_body_sim_free(c);
}

static void test_endstop_mid_run(void **st)
{
    (void)st;
    mid_run(CH_ENDSTOP);
}

static void test_pto_mid_run(void **st)
{
    (void)st;
    mid_run(CH_PTO);
}

static void test_pto_law_mid_run(void **st)
{
    (void)st;
    mid_run(CH_PTO_LAW);
}

/* A controller (a law source) drives unit 0 at the stops and is detached:
 * the unit's own law (another rating) is its model's law again; the run
 * goes on as a fresh simulator restored from the state saved right after
 * the detach. */
static void test_controller_detach(void **st)
{
    (void)st;
    gw_body_sim *a = make((double)INFINITY), *b = make((double)INFINITY), *c = make((double)INFINITY);
    gw_gyro_params g;
    gwt_gyro(&g, GW_GYRO_FULL, GW_SPIN_FREE);
    gw_control_params cp;
    gw_assert_ok(gw_control_params_init(&cp));
    cp.stiffness = (gw_real)70;
    cp.damping = (gw_real)5;
    cp.torque_max = (gw_real)8;
    gw_control *ctl = NULL;
    gw_assert_ok(gw_control_create(&cp, NULL, &g, &ctl));
    gw_assert_ok(gw_body_sim_set_controller(a, 0, ctl));
    uint64_t last = 0;
    gw_assert_ok(gw_body_sim_step(a, 300));
    assert_true(stop_steps(a, &last) > 100);
    gw_assert_ok(gw_body_sim_set_controller(a, 0, NULL));
    gw_control_free(ctl);
    size_t n = 0;
    unsigned char *after = save(a, &n);
    gw_assert_ok(gw_body_sim_step(a, 300));
    assert_true(stop_steps(a, &last) > 100);
    gw_assert_ok(gw_body_sim_restore_state(b, after, n));
    gw_assert_ok(gw_body_sim_step(b, 300));
    gw_assert_ok(gw_body_sim_step(c, 600)); /* never driven */
    snap ra, rb, rc;
    take(a, &ra);
    take(b, &rb);
    take(c, &rc);
    assert_true(same(&ra, &rb));
    assert_memory_equal(&ra.st, &rb.st, sizeof ra.st);
    assert_false(same(&ra, &rc));
    free(after);
    gw_body_sim_free(a);
    gw_body_sim_free(b);
    gw_body_sim_free(c);
}

/* A rating told before the first step (set_pto_law) gives the bits of the
 * same rating given at creation; without it the run differs. */
static void test_law_before_first_step(void **st)
{
    (void)st;
    gw_body_sim *a = make(15), *b = make((double)INFINITY), *c = make((double)INFINITY);
    GWT_OUT(gw_pto_law, l);
    gw_assert_ok(gw_body_sim_get_pto_law(a, 1, &l));
    gw_assert_ok(gw_body_sim_set_pto_law(b, 1, &l));
    uint64_t last = 0;
    gw_assert_ok(gw_body_sim_step(a, 400));
    assert_true(stop_steps(a, &last) > 100);
    gw_assert_ok(gw_body_sim_step(b, 400));
    gw_assert_ok(gw_body_sim_step(c, 400));
    snap ra, rb, rc;
    take(a, &ra);
    take(b, &rb);
    take(c, &rc);
    assert_true(same(&ra, &rb));
    assert_memory_equal(&ra.st, &rb.st, sizeof ra.st);
    assert_false(same(&ra, &rc));
    gw_body_sim_free(a);
    gw_body_sim_free(b);
    gw_body_sim_free(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_endstop_mid_run),
        cmocka_unit_test(test_pto_mid_run),
        cmocka_unit_test(test_pto_law_mid_run),
        cmocka_unit_test(test_controller_detach),
        cmocka_unit_test(test_law_before_first_step),
    };
    return gw_run_tests(tests);
}
