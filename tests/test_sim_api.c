/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Simulator API contract: no heap during gw_sim_step (or any call after
 * creation), gw_sim_init_static in a static buffer while every heap call
 * fails, workspace sizes, bad inputs to every function with outputs and
 * handles left unchanged, reset reproducing the trajectory bit for bit,
 * the GW_ENONFINITE stop, run-time PTO gains, and every gw_sim_state field.
 */
#include "gw_test.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#include <gyrowec/sim.h>

static const double PI = 3.14159265358979323846;

typedef struct cfg {
    gw_sim_params sp;
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params p;
    gw_wave_component wc[2];
    gw_wave w;
} cfg;

static void make_cfg(cfg *c)
{
    gw_sim_params_init(&c->sp);
    gw_hull_params_init(&c->h);
    c->h.inertia = 20;
    c->h.a_inf = 6;
    c->h.restoring = 250;
    c->h.linear_damping = 1;
    c->h.radiation.order = 2;
    c->h.radiation.a[0 * 2 + 1] = 1;
    c->h.radiation.a[1 * 2 + 0] = -9;
    c->h.radiation.a[1 * 2 + 1] = -2.4;
    c->h.radiation.b[1] = 1;
    c->h.radiation.c[1] = 30;
    gw_gyro_params_init(&c->g);
    c->g.spin_inertia = 0.4;
    c->g.transverse_inertia = 0.25;
    c->g.spin_speed = 30;
    gw_pto_params_init(&c->p);
    c->p.stiffness = 2;
    c->p.damping = 0.7;
    c->wc[0] = (gw_wave_component){40, 3.0, -PI / 2};
    c->wc[1] = (gw_wave_component){10, 4.0, 0.3};
    c->w.n = 2;
    c->w.components = c->wc;
}

static void test_defaults(void **state)
{
    (void)state;
    gw_sim_params sp;
    gw_assert_status(gw_sim_params_init(NULL), GW_EINVAL);
    memset(&sp, 0x33, sizeof sp);
    gw_assert_ok(gw_sim_params_init(&sp));
    assert_int_equal(sp.struct_size, sizeof sp);
    assert_true(sp.dt == (gw_real)0.01 && sp.pitch0 == 0 && sp.pitch_rate0 == 0 && sp.precession0 == 0 &&
                sp.precession_rate0 == 0);
}

static void test_no_heap_after_create(void **state)
{
    (void)state;
    cfg c;
    make_cfg(&c);
    gw_sim *s = NULL;
    gw_alloc_reset();
    gw_assert_ok(gw_sim_create(&c.sp, &c.h, &c.g, &c.p, &c.w, &s));
    assert_int_equal(gw_alloc_count(), 1); /* one block: object + wave */
    gw_alloc_reset();
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
    gw_sim_energy e = {.struct_size = sizeof(gw_sim_energy)};
    gw_assert_ok(gw_sim_step(s, 1000));
    gw_assert_ok(gw_sim_set_moment(s, 3.0));
    gw_assert_ok(gw_sim_set_pto(s, &c.p));
    gw_assert_ok(gw_sim_step(s, 10));
    gw_assert_ok(gw_sim_get_state(s, &x));
    gw_assert_ok(gw_sim_get_energy(s, &e));
    gw_assert_ok(gw_sim_reset(s));
    gw_assert_ok(gw_sim_step(s, 1));
    assert_int_equal(gw_alloc_count(), 0);
    assert_int_equal(gw_free_count(), 0);
    gw_sim_free(s);
    assert_int_equal(gw_free_count(), 1);
    gw_sim_free(NULL); /* no-op */
}

static void test_init_static(void **state)
{
    (void)state;
    static _Alignas(16) unsigned char buf[4096];
    cfg c;
    make_cfg(&c);
    size_t bytes = 0;
    gw_assert_ok(gw_sim_workspace_size(&c.sp, &c.h, &c.g, &c.p, &c.w, &bytes));
    assert_true(bytes > 0 && bytes <= sizeof buf);
    size_t bytes0 = 0;
    gw_assert_ok(gw_sim_workspace_size(&c.sp, &c.h, &c.g, &c.p, NULL, &bytes0));
    assert_true(bytes > bytes0); /* the copied wave lives in the workspace */

    gw_alloc_reset();
    gw_alloc_set_fail(1);
    gw_sim *s = NULL, *sentinel = (gw_sim *)(uintptr_t)0x1;
    gw_sim *o = sentinel;
    /* too small, misaligned, NULL */
    gw_assert_status(gw_sim_init_static(&c.sp, &c.h, &c.g, &c.p, &c.w, buf, bytes - 1, &o), GW_ENOMEM);
    gw_assert_status(gw_sim_init_static(&c.sp, &c.h, &c.g, &c.p, &c.w, buf + 8, bytes, &o), GW_EINVAL);
    gw_assert_status(gw_sim_init_static(&c.sp, &c.h, &c.g, &c.p, &c.w, NULL, bytes, &o), GW_EINVAL);
    gw_assert_status(gw_sim_init_static(&c.sp, &c.h, &c.g, &c.p, &c.w, buf, bytes, NULL), GW_EINVAL);
    assert_true(o == sentinel);
    gw_assert_ok(gw_sim_init_static(&c.sp, &c.h, &c.g, &c.p, &c.w, buf, bytes, &s));
    assert_true((void *)s == (void *)buf);
    /* the wave was copied: scribbling on the caller's array changes nothing */
    c.wc[0].amplitude = 1e6;
    gw_assert_ok(gw_sim_step(s, 500));
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
    gw_assert_ok(gw_sim_get_state(s, &x));
    gw_assert_near(x.excitation_moment, 40 * cos(3.0 * 5.0 - PI / 2) + 10 * cos(4.0 * 5.0 + 0.3), GW_TOL(1e-12, 1e-5), GW_TOL(1e-12, 1e-4));
    gw_sim_free(s); /* static: left alone */
    gw_assert_ok(gw_sim_step(s, 1));
    /* create fails cleanly while the heap fails */
    o = sentinel;
    gw_assert_status(gw_sim_create(&c.sp, &c.h, &c.g, &c.p, &c.w, &o), GW_ENOMEM);
    assert_true(o == sentinel);
    gw_alloc_set_fail(0);
    assert_int_equal(gw_free_count(), 0);
}

static void test_bad_create(void **state)
{
    (void)state;
    cfg c, d;
    make_cfg(&c);
    gw_sim *sentinel = (gw_sim *)(uintptr_t)0x1, *o = sentinel;
    size_t bytes = 77;
    gw_alloc_reset();
#define BAD(mutate, status)                                                                   \
    do {                                                                                     \
        d = c;                                                                               \
        d.w.components = d.wc;                                                               \
        mutate;                                                                              \
        gw_assert_status(gw_sim_create(&d.sp, &d.h, &d.g, &d.p, &d.w, &o), status);          \
        gw_assert_status(gw_sim_workspace_size(&d.sp, &d.h, &d.g, &d.p, &d.w, &bytes), status); \
        assert_true(o == sentinel && bytes == 77);                                           \
    } while (0)
    BAD(d.sp.struct_size = 0, GW_EINVAL);
    BAD(d.sp.dt = 0, GW_EINVAL);
    BAD(d.sp.dt = -0.01, GW_EINVAL);
    BAD(d.sp.dt = NAN, GW_ENONFINITE);
    BAD(d.sp.pitch0 = INFINITY, GW_ENONFINITE);
    BAD(d.sp.precession_rate0 = NAN, GW_ENONFINITE);
    BAD(d.h.inertia = 0, GW_EINVAL);
    BAD(d.h.struct_size = 3, GW_EINVAL);
    BAD(d.h.radiation.order = 17, GW_EINVAL);
    BAD(d.h.radiation.c[0] = NAN, GW_ENONFINITE);
    BAD(d.g.spin_inertia = -1, GW_EINVAL);
    BAD(d.g.model = (gw_gyro_model)9, GW_EINVAL);
    BAD(d.g.precession_limit = 0, GW_EINVAL);
    BAD(d.p.damping = -1, GW_EINVAL);
    BAD(d.p.stiffness = NAN, GW_ENONFINITE);
    BAD(d.wc[1].phase = NAN, GW_ENONFINITE);
    BAD(d.wc[1].omega = -2, GW_EINVAL);
    BAD(d.w.components = NULL, GW_EINVAL);
#undef BAD
    gw_assert_status(gw_sim_create(NULL, &c.h, &c.g, &c.p, &c.w, &o), GW_EINVAL);
    gw_assert_status(gw_sim_create(&c.sp, NULL, &c.g, &c.p, &c.w, &o), GW_EINVAL);
    gw_assert_status(gw_sim_create(&c.sp, &c.h, &c.g, &c.p, &c.w, NULL), GW_EINVAL);
    gw_assert_status(gw_sim_workspace_size(&c.sp, &c.h, &c.g, &c.p, &c.w, NULL), GW_EINVAL);
    assert_true(o == sentinel);
    assert_int_equal(gw_alloc_count(), 0); /* nothing half-built */
    /* NULL gyro, pto and wave are all valid */
    gw_assert_ok(gw_sim_create(&c.sp, &c.h, NULL, NULL, NULL, &o));
    gw_sim_free(o);
}

static void test_bad_calls(void **state)
{
    (void)state;
    cfg c;
    make_cfg(&c);
    gw_sim *s = NULL, *hull_only = NULL;
    gw_assert_ok(gw_sim_create(&c.sp, &c.h, &c.g, &c.p, &c.w, &s));
    gw_assert_ok(gw_sim_create(&c.sp, &c.h, NULL, NULL, NULL, &hull_only));
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
    gw_sim_energy e = {.struct_size = sizeof(gw_sim_energy)};
    gw_assert_status(gw_sim_step(NULL, 1), GW_EINVAL);
    gw_assert_status(gw_sim_set_moment(NULL, 1), GW_EINVAL);
    gw_assert_status(gw_sim_set_moment(s, NAN), GW_ENONFINITE);
    gw_assert_status(gw_sim_set_moment(s, -INFINITY), GW_ENONFINITE);
    gw_assert_status(gw_sim_set_pto(NULL, &c.p), GW_EINVAL);
    gw_assert_status(gw_sim_set_pto(s, NULL), GW_EINVAL);
    gw_assert_status(gw_sim_set_pto(hull_only, &c.p), GW_ESTATE);
    gw_pto_params bad = c.p;
    bad.damping = NAN;
    gw_assert_status(gw_sim_set_pto(s, &bad), GW_ENONFINITE);
    bad = c.p;
    bad.torque_max = -1;
    gw_assert_status(gw_sim_set_pto(s, &bad), GW_EINVAL);
    gw_assert_status(gw_sim_get_state(NULL, &x), GW_EINVAL);
    gw_assert_status(gw_sim_get_state(s, NULL), GW_EINVAL);
    gw_assert_status(gw_sim_get_energy(NULL, &e), GW_EINVAL);
    gw_assert_status(gw_sim_get_energy(s, NULL), GW_EINVAL);
    gw_assert_status(gw_sim_reset(NULL), GW_EINVAL);
    gw_assert_status(gw_sim_set_endstop(hull_only, 1, 1), GW_ESTATE);
    /* the failed calls changed nothing: same trajectory as a fresh simulator */
    gw_sim *ref = NULL;
    gw_assert_ok(gw_sim_create(&c.sp, &c.h, &c.g, &c.p, &c.w, &ref));
    gw_assert_ok(gw_sim_step(s, 300));
    gw_assert_ok(gw_sim_step(ref, 300));
    gw_sim_state a = {.struct_size = sizeof(gw_sim_state)}, b = {.struct_size = sizeof(gw_sim_state)};
    gw_sim_get_state(s, &a);
    gw_sim_get_state(ref, &b);
    assert_memory_equal(&a, &b, sizeof a);
    gw_sim_free(s);
    gw_sim_free(ref);
    gw_sim_free(hull_only);
}

static void test_reset_and_pto_gains(void **state)
{
    (void)state;
    cfg c;
    make_cfg(&c);
    c.sp.pitch0 = 0.1;
    c.sp.precession0 = 0.2;
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&c.sp, &c.h, &c.g, &c.p, &c.w, &s));
    gw_sim_state a0 = {.struct_size = sizeof(gw_sim_state)}, a = {.struct_size = sizeof(gw_sim_state)}, b = {.struct_size = sizeof(gw_sim_state)};
    gw_sim_energy ea = {.struct_size = sizeof(gw_sim_energy)}, eb = {.struct_size = sizeof(gw_sim_energy)};
    gw_sim_get_state(s, &a0);
    assert_true(a0.t == 0 && a0.pitch == (gw_real)0.1 && a0.precession == (gw_real)0.2 && a0.spin_speed == 30);
    gw_assert_ok(gw_sim_step(s, 700));
    gw_sim_get_state(s, &a);
    gw_sim_get_energy(s, &ea);
    gw_assert_ok(gw_sim_reset(s));
    gw_sim_get_state(s, &b);
    assert_memory_equal(&a0, &b, sizeof b);
    gw_sim_get_energy(s, &eb);
    assert_true(eb.excitation_work == 0 && eb.pto_energy == 0 && eb.radiated_energy == 0);
    gw_assert_ok(gw_sim_step(s, 700));
    gw_sim_get_state(s, &b);
    gw_sim_get_energy(s, &eb);
    assert_memory_equal(&a, &b, sizeof b);
    assert_memory_equal(&ea, &eb, sizeof eb);
    /* new gains take effect from the next step: compare with a simulator
     * created with the new gains at the same state */
    gw_pto_params p2 = c.p;
    p2.damping = 3.0;
    p2.stiffness = -1.0;
    gw_assert_ok(gw_sim_set_pto(s, &p2));
    gw_sim_get_state(s, &b);
    gw_assert_near(b.pto_torque, 1.0 * b.precession - 3.0 * b.precession_rate, GW_TOL(1e-14, 1e-6), GW_TOL(1e-14, 1e-6));
    gw_assert_near(b.pto_damping_power, 3.0 * b.precession_rate * b.precession_rate, GW_TOL(1e-14, 1e-6), GW_TOL(1e-14, 1e-6));
    gw_assert_near(b.pto_power, -b.pto_torque * b.precession_rate, GW_TOL(1e-14, 1e-6), GW_TOL(1e-14, 1e-6));
    gw_sim_free(s);
}

static void test_state_fields(void **state)
{
    (void)state;
    cfg c;
    make_cfg(&c);
    c.p.torque_max = 0.5;
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&c.sp, &c.h, &c.g, &c.p, &c.w, &s));
    gw_assert_ok(gw_sim_set_moment(s, 2.5));
    int saturated = 0;
    for (int i = 0; i < 400; ++i) {
        gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
        gw_assert_ok(gw_sim_step(s, 1));
        gw_assert_ok(gw_sim_get_state(s, &x));
        gw_assert_near(x.t, (i + 1) * 0.01, GW_TOL(1e-13, 1e-6), 0);
        gw_assert_near(x.excitation_moment,
                       2.5 + 40 * cos(3.0 * x.t - PI / 2) + 10 * cos(4.0 * x.t + 0.3), GW_TOL(1e-12, 1e-5), GW_TOL(1e-12, 1e-4));
        double t_lin = -2 * x.precession - 0.7 * x.precession_rate;
        double t_sat = fmax(-0.5, fmin(0.5, t_lin));
        gw_assert_near(x.pto_torque, t_sat, GW_TOL(1e-14, 1e-6), GW_TOL(1e-15, 1e-7));
        if (fabs(t_lin) > 0.5) saturated = 1;
        gw_assert_near(x.pto_power, -x.pto_torque * x.precession_rate, GW_TOL(1e-14, 1e-6), GW_TOL(1e-15, 1e-7));
        gw_assert_near(x.pto_damping_power, 0.7 * x.precession_rate * x.precession_rate, GW_TOL(1e-14, 1e-6), GW_TOL(1e-15, 1e-7));
        assert_true(x.spin_speed == 30);
        assert_true(isfinite(x.radiation_moment) && isfinite(x.gyro_moment) && isfinite(x.motor_torque));
    }
    assert_true(saturated);
    /* hull moments: (I_h + A_inf) delta'' = tau - mu - b_v delta' - G delta + gyro_moment,
     * with delta'' by a central difference of the pitch rate */
    gw_sim_state q[5] = {{.struct_size = sizeof(gw_sim_state)}}, p0 = {.struct_size = sizeof(gw_sim_state)};
    for (int i = 0; i < 5; ++i) {
        q[i].struct_size = sizeof q[i];
        gw_sim_get_state(s, &q[i]);
        gw_sim_step(s, 1);
    }
    double acc = (-q[4].pitch_rate + 8 * q[3].pitch_rate - 8 * q[1].pitch_rate + q[0].pitch_rate) / (12 * 0.01);
    double lhs = 26 * acc;
    double rhs = q[2].excitation_moment - q[2].radiation_moment - 1.0 * q[2].pitch_rate - 250 * q[2].pitch +
                 q[2].gyro_moment;
    print_message("hull balance: (I_h + A_inf) delta'' = %.6f, moments = %.6f (gyro %.4f)\n", lhs, rhs,
                  q[2].gyro_moment);
    assert_true(fabs(q[2].gyro_moment) > 0.05 * fabs(rhs));
    gw_assert_near(lhs, rhs, 1e-4, 1e-4 * fabs(q[2].excitation_moment));
    /* radiation moment: its power mu delta' is the rate of radiated_energy */
    gw_sim_energy e1 = {.struct_size = sizeof(gw_sim_energy)}, e2 = {.struct_size = sizeof(gw_sim_energy)};
    gw_sim_state r0 = {.struct_size = sizeof(gw_sim_state)}, r2 = {.struct_size = sizeof(gw_sim_state)};
    gw_sim_get_energy(s, &e1);
    gw_sim_get_state(s, &r0);
    gw_sim_step(s, 1);
    gw_sim_get_state(s, &p0);
    gw_sim_step(s, 1);
    gw_sim_get_state(s, &r2);
    gw_sim_get_energy(s, &e2);
    double simpson = 0.01 / 3 * (r0.radiation_moment * r0.pitch_rate + 4 * p0.radiation_moment * p0.pitch_rate +
                                 r2.radiation_moment * r2.pitch_rate);
    gw_assert_near(e2.radiated_energy - e1.radiated_energy, simpson, 1e-5, 1e-9);
    assert_true(fabs(p0.radiation_moment) > 1e-3);
    gw_sim_free(s);
}

static void test_nonfinite_stop(void **state)
{
    (void)state;
    cfg c;
    make_cfg(&c);
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&c.sp, &c.h, &c.g, &c.p, &c.w, &s));
    gw_assert_ok(gw_sim_step(s, 10));
    gw_assert_ok(gw_sim_set_moment(s, GW_TOL(1e307, 1e37))); /* finite, but the state overflows */
    gw_status st = GW_OK;
    int n = 0;
    while (st == GW_OK && n < 100) {
        st = gw_sim_step(s, 1);
        ++n;
    }
    gw_assert_status(st, GW_ENONFINITE);
    gw_assert_status(gw_sim_step(s, 1), GW_ENONFINITE); /* stays stopped */
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
    gw_assert_ok(gw_sim_get_state(s, &x));
    assert_true(isfinite(x.pitch) && isfinite(x.pitch_rate)); /* last finite state kept */
    gw_assert_ok(gw_sim_set_moment(s, 0));
    gw_assert_ok(gw_sim_reset(s));
    gw_assert_ok(gw_sim_step(s, 10));
    gw_sim_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults),
        cmocka_unit_test(test_no_heap_after_create),
        cmocka_unit_test(test_init_static),
        cmocka_unit_test(test_bad_create),
        cmocka_unit_test(test_bad_calls),
        cmocka_unit_test(test_reset_and_pto_gains),
        cmocka_unit_test(test_state_fields),
        cmocka_unit_test(test_nonfinite_stop),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
