/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The PTO law (pto.h) in the simulator: the sine spring against independent
 * references (its potential k (1 - cos eps), the pendulum period from the
 * complete elliptic integral, the linear spring at small amplitude),
 * negative (reactive) damping and its energy balance, the v0.1.0 layout of
 * gw_pto_params, and live-handle checks (a memcpy'd simulator, a zeroed
 * static controller: GW_ESTATE).
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <string.h>

#include <gyrowec/control.h>
#include <gyrowec/sim.h>

#define PI 3.14159265358979323846

/* A gimbal that does not couple to the hull: no spin (H = 0), hull at rest,
 * no wave. Then I_eps eps'' = T_pto: a pendulum for the sine spring. */
static gw_sim *gimbal_alone(const gw_pto_params *pto, double eps0, double dt)
{
    gw_hull_params h;
    gw_gyro_params g;
    gw_sim_params sp;
    gw_sim *s = NULL;
    gw_paper_hull_canonical(&h);
    gw_paper_gyro(&g);
    g.spin_speed = 0;
    gw_sim_params_init(&sp);
    sp.dt = (gw_real)dt;
    sp.precession0 = (gw_real)eps0;
    gw_assert_ok(gw_sim_create(&sp, &h, &g, pto, NULL, &s));
    return s;
}

/* the same gimbal told a law (sine spring, reactive damping: gw_pto_law only) */
static gw_sim *gimbal_law(const gw_pto_law *law, double eps0, double dt)
{
    gw_pto_params p;
    gw_pto_params_init(&p);
    gw_sim *s = gimbal_alone(&p, eps0, dt);
    gw_assert_ok(gw_sim_set_pto_law(s, law));
    return s;
}

/* complete elliptic integral K(m), m = k^2, by the arithmetic-geometric mean */
static double ellip_k(double m)
{
    double a = 1.0, b = sqrt(1.0 - m);
    for (int i = 0; i < 40; ++i) {
        double an = 0.5 * (a + b);
        b = sqrt(a * b);
        a = an;
    }
    return PI / (2.0 * a);
}

static void test_sine_spring_is_a_pendulum(void **state)
{
    (void)state;
    const double k = 30.0, ieps = 1.53, eps0 = 2.0, dt = 0.002;
    gw_pto_law l;
    gw_pto_law_init(&l);
    l.stiffness = (gw_real)k;
    l.spring = GW_PTO_SPRING_SINE;
    gw_sim *s = gimbal_law(&l, eps0, dt);
    gw_sim_state x = {.struct_size = sizeof x};
    gw_sim_energy e = {.struct_size = sizeof e}, e0 = {.struct_size = sizeof e0};
    gw_assert_ok(gw_sim_get_energy(s, &e0));
    double prev = eps0, t_first = -1, t_last = -1, worst = 0;
    int crossings = 0;
    for (int i = 1; i <= 10000; ++i) {
        gw_assert_ok(gw_sim_step(s, 1));
        gw_assert_ok(gw_sim_get_state(s, &x));
        gw_assert_ok(gw_sim_get_energy(s, &e));
        /* the PTO's shaft energy is the spring's potential change k (1 - cos eps) */
        double pot = k * (1.0 - cos(x.precession)) - k * (1.0 - cos(eps0));
        worst = fmax(worst, fabs(e.pto_energy - pot) / (k * (1.0 - cos(eps0))));
        /* and kinetic + potential is conserved */
        double etot = 0.5 * ieps * x.precession_rate * x.precession_rate + k * (1.0 - cos(x.precession));
        gw_assert_near(etot, k * (1.0 - cos(eps0)), GW_TOL(1e-9, 2e-4), 0.0);
        assert_true(fabs(x.pitch) == 0.0); /* no coupling: the hull stays at rest */
        if (prev > 0 && x.precession <= 0) {
            double tc = x.t - dt * x.precession / (x.precession - prev);
            if (t_first < 0) t_first = tc;
            t_last = tc;
            crossings++;
        }
        prev = x.precession;
    }
    /* period of the pendulum: 4 K(sin^2(eps0/2)) sqrt(I/k) (linear: 2 pi sqrt(I/k)) */
    double period = (t_last - t_first) / (crossings - 1);
    double ref = 4.0 * ellip_k(pow(sin(0.5 * eps0), 2)) * sqrt(ieps / k);
    print_message("sine spring: period %.9f s, elliptic %.9f s (linear %.6f s); potential error %.2e\n",
                  period, ref, 2 * PI * sqrt(ieps / k), worst);
    assert_true(crossings > 10);
    gw_assert_near(period, ref, GW_TOL(1e-6, 1e-4), 0.0);
    assert_true(fabs(period - 2 * PI * sqrt(ieps / k)) > 0.1); /* not the linear spring */
    assert_true(worst < GW_TOL(1e-9, 2e-4));
    gw_sim_free(s);
}

static void test_sine_spring_small_amplitude_is_linear(void **state)
{
    (void)state;
    const double eps0 = 1e-3;
    gw_pto_params lin;
    gw_pto_law sine;
    gw_pto_params_init(&lin);
    lin.stiffness = 30;
    gw_assert_ok(gw_pto_law_from_params(&lin, &sine));
    sine.spring = GW_PTO_SPRING_SINE;
    gw_sim *a = gimbal_alone(&lin, eps0, 0.01), *b = gimbal_law(&sine, eps0, 0.01);
    double worst = 0;
    for (int i = 0; i < 500; ++i) {
        gw_sim_state xa = {.struct_size = sizeof xa}, xb = {.struct_size = sizeof xb};
        gw_assert_ok(gw_sim_step(a, 1));
        gw_assert_ok(gw_sim_step(b, 1));
        gw_assert_ok(gw_sim_get_state(a, &xa));
        gw_assert_ok(gw_sim_get_state(b, &xb));
        worst = fmax(worst, fabs(xa.precession - xb.precession));
    }
    /* sin(e) = e (1 - e^2/6): the frequency differs by eps0^2/16 relative; over
     * 5 s (~22 rad of phase) that moves eps by < eps0 * 22 * eps0^2/16 */
    print_message("small amplitude: max |eps_sine - eps_linear| = %.3e rad (eps0 = %g)\n", worst, eps0);
    assert_true(worst < 3e-8);
    if (!GW_TEST_FLOAT) assert_true(worst > 1e-12); /* the sine spring is really used */
    gw_sim_free(a);
    gw_sim_free(b);
}

static void test_reactive_damping(void **state)
{
    (void)state;
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = 30;
    p.damping = -2;
    gw_assert_status(gw_pto_params_check(&p), GW_EINVAL); /* a parameter set is never reactive */
    gw_pto_law l;
    gw_pto_law_init(&l);
    l.stiffness = 30;
    l.damping = -2;
    gw_assert_status(gw_pto_law_check(&l), GW_EINVAL); /* not asked for */
    l.reactive = 2;
    gw_assert_status(gw_pto_law_check(&l), GW_EINVAL);
    l.reactive = 1;
    gw_assert_ok(gw_pto_law_check(&l));
    /* free gimbal: power flows into it, the energy grows, the balance closes */
    gw_sim *s = gimbal_law(&l, 0.1, 0.005);
    gw_sim_energy e0 = {.struct_size = sizeof e0}, e = {.struct_size = sizeof e};
    gw_sim_state x = {.struct_size = sizeof x};
    gw_assert_ok(gw_sim_get_energy(s, &e0));
    gw_assert_ok(gw_sim_step(s, 1000));
    gw_assert_ok(gw_sim_get_energy(s, &e));
    gw_assert_ok(gw_sim_get_state(s, &x));
    double egimbal = 0.5 * 1.53 * x.precession_rate * x.precession_rate + 0.5 * 30 * x.precession * x.precession;
    double egimbal0 = 0.5 * 30 * 0.1 * 0.1;
    print_message("reactive: gimbal energy %.4f -> %.4f J, W_pto %.4f J\n", egimbal0, egimbal, e.pto_energy);
    /* closed form of I eps'' + c eps' + k eps = 0 (c < 0: growing), eps(0) = 0.1, eps'(0) = 0 */
    double sg = 2.0 / (2 * 1.53), wd = sqrt(30 / 1.53 - sg * sg), t5 = 5.0;
    double ref = exp(sg * t5) * 0.1 * (cos(wd * t5) - sg / wd * sin(wd * t5));
    gw_assert_near(x.precession, ref, GW_TOL(1e-7, 1e-3), 0.0);
    assert_true(egimbal > 100 * egimbal0);
    /* the balance: pto_energy (absorbed, spring included) = -(change of the
     * mechanical energy, which excludes the PTO spring) = -kinetic change */
    double ke = 0.5 * 1.53 * x.precession_rate * x.precession_rate;
    gw_assert_near(e.pto_energy, -(e.mechanical_energy - e0.mechanical_energy), 0.0, GW_TOL(1e-9, 1e-4) * egimbal);
    gw_assert_near(e.pto_energy, -ke, 0.0, GW_TOL(1e-9, 1e-4) * egimbal);
    /* its damping part c int eps'^2 = W_pto - spring change: negative, the power
     * fed into the gimbal, equal to the gimbal's energy growth */
    double w_damp = e.pto_energy - 0.5 * 30 * (x.precession * x.precession - 0.1 * 0.1);
    gw_assert_near(w_damp, -(egimbal - egimbal0), GW_TOL(1e-6, 1e-3), 1e-9);
    assert_true(w_damp < 0);
    /* the law evaluated alone */
    gw_real T = 0;
    gw_assert_ok(gw_pto_law_torque(&l, (gw_real)0.1, (gw_real)0.5, &T, NULL));
    gw_assert_near(T, -30 * 0.1 + 2 * 0.5, GW_TOL(1e-15, 1e-6), 0.0);
    l.reactive = 0;
    gw_assert_status(gw_pto_law_check(&l), GW_EINVAL);
    gw_assert_status(gw_sim_set_pto_law(s, &l), GW_EINVAL);
    gw_sim_free(s);
}

/* gw_pto_params as a v0.1.0 caller laid it out: the current layout (it must
 * never grow: a v0.1 binary's gw_pto_params_init fills exactly this) */
typedef struct pto_v010 {
    size_t struct_size;
    gw_real stiffness, damping, torque_max;
} pto_v010;

static void test_v010_layout_accepted(void **state)
{
    (void)state;
    union {
        pto_v010 old;
        unsigned char bytes[sizeof(gw_pto_params) + 16];
    } u;
    assert_int_equal(sizeof(pto_v010), sizeof(gw_pto_params));
    memset(u.bytes, 0x7f, sizeof u.bytes); /* garbage past the struct */
    u.old.struct_size = sizeof(pto_v010);
    u.old.stiffness = 28;
    u.old.damping = 40;
    u.old.torque_max = (gw_real)INFINITY;
    const gw_pto_params *p = (const gw_pto_params *)(const void *)u.bytes;
    gw_assert_ok(gw_pto_params_check(p));
    gw_real T = 0;
    gw_assert_ok(gw_pto_torque(p, (gw_real)0.5, (gw_real)0.25, &T));
    gw_assert_near(T, -28 * 0.5 - 40 * 0.25, GW_TOL(1e-15, 1e-6), 0.0); /* linear: defaults */
    gw_pto_params cur;
    gw_pto_params_init(&cur);
    cur.stiffness = 28, cur.damping = 40;
    gw_sim *a = gimbal_alone(p, 0.3, 0.01), *b = gimbal_alone(&cur, 0.3, 0.01);
    gw_assert_ok(gw_sim_step(a, 300));
    gw_assert_ok(gw_sim_step(b, 300));
    gw_sim_state xa = {.struct_size = sizeof xa}, xb = {.struct_size = sizeof xb};
    gw_assert_ok(gw_sim_get_state(a, &xa));
    gw_assert_ok(gw_sim_get_state(b, &xb));
    assert_memory_equal(&xa, &xb, sizeof xa);
    gw_sim_free(a);
    gw_sim_free(b);
    /* sizes that are no released layout */
    const size_t bad[4] = {0, sizeof(pto_v010) - sizeof(gw_real), sizeof(gw_pto_params) + 8, 1};
    for (int i = 0; i < 4; ++i) {
        u.old.struct_size = bad[i];
        gw_assert_status(gw_pto_params_check(p), GW_EINVAL);
    }
    /* output structs: a short one gets only what fits */
    gw_sim *s = gimbal_alone(&cur, 0.3, 0.01);
    gw_sim_state xs;
    memset(&xs, 0x55, sizeof xs);
    xs.struct_size = offsetof(gw_sim_state, pitch_rate);
    gw_sim_state keep = xs;
    gw_assert_ok(gw_sim_get_state(s, &xs));
    assert_true(xs.t == 0 && xs.pitch == 0 && xs.struct_size == keep.struct_size);
    assert_memory_equal(&xs.pitch_rate, &keep.pitch_rate, sizeof xs - offsetof(gw_sim_state, pitch_rate));
    xs.struct_size = sizeof(size_t) - 1;
    gw_assert_status(gw_sim_get_state(s, &xs), GW_EINVAL);
    gw_sim_free(s);
}

static void test_copied_and_zeroed_handles(void **state)
{
    (void)state;
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = 30;
    gw_sim *s = gimbal_alone(&p, 0.1, 0.01);
    /* a simulator block copied with memcpy: detected, not stepped */
    size_t bytes = 0;
    gw_hull_params h;
    gw_gyro_params g;
    gw_sim_params sp;
    gw_paper_hull_canonical(&h);
    gw_paper_gyro(&g);
    gw_sim_params_init(&sp);
    gw_assert_ok(gw_sim_workspace_size(&sp, &h, &g, &p, NULL, &bytes));
    assert_true(bytes <= GW_SIM_WORKSPACE_BYTES(0));
    static _Alignas(GW_SIM_ALIGN) unsigned char mem[GW_SIM_WORKSPACE_BYTES(0)], copy[GW_SIM_WORKSPACE_BYTES(0)];
    gw_sim *st = NULL;
    gw_assert_ok(gw_sim_init_static(&sp, &h, &g, &p, NULL, mem, sizeof mem, &st));
    memcpy(copy, mem, sizeof mem);
    gw_sim *cp = (gw_sim *)(void *)copy;
    gw_sim_state x = {.struct_size = sizeof x};
    gw_assert_status(gw_sim_step(cp, 1), GW_ESTATE);
    gw_assert_status(gw_sim_get_state(cp, &x), GW_ESTATE);
    gw_assert_status(gw_sim_reset(cp), GW_ESTATE);
    gw_assert_ok(gw_sim_step(st, 1)); /* the original still works */
    memset(mem, 0, sizeof mem); /* zeroed after use */
    gw_assert_status(gw_sim_step(st, 1), GW_ESTATE);
    gw_assert_status(gw_sim_step(NULL, 1), GW_EINVAL);
    /* a static controller whose memory is zeroed after attaching */
    gw_control_params cp_;
    gw_control_params_init(&cp_);
    cp_.stiffness = 30, cp_.damping = 5;
    size_t cb = 0;
    gw_assert_ok(gw_control_workspace_size(&cp_, NULL, &g, &cb));
    assert_true(cb <= GW_CONTROL_WORKSPACE_BYTES);
    static _Alignas(GW_CONTROL_ALIGN) unsigned char cmem[GW_CONTROL_WORKSPACE_BYTES];
    gw_control *c = NULL;
    gw_assert_ok(gw_control_init_static(&cp_, NULL, &g, cmem, sizeof cmem, &c));
    gw_assert_ok(gw_sim_set_controller(s, c));
    gw_assert_ok(gw_sim_step(s, 5));
    memset(cmem, 0, sizeof cmem);
    gw_assert_status(gw_sim_step(s, 1), GW_ESTATE);
    gw_real T = 123;
    gw_assert_status(gw_control_update(c, 1, 0, 0, 0, &T), GW_ESTATE);
    gw_assert_status(gw_control_torque(c, 0, 0, &T), GW_ESTATE);
    assert_true(T == 123);
    gw_assert_ok(gw_sim_set_controller(s, NULL));
    gw_assert_ok(gw_sim_step(s, 1));
    gw_sim_free(s);
}

/* a law told to the simulator is the law in effect; a controller's replaces it */
static void test_told_law(void **state)
{
    (void)state;
    gw_pto_params p;
    gw_pto_params_init(&p);
    gw_sim *s = gimbal_alone(&p, 0.4, 0.01);
    gw_pto_law l, got;
    gw_assert_ok(gw_pto_law_init(&l));
    l.spring = GW_PTO_SPRING_SINE, l.stiffness = 25, l.damping = 3, l.torque_max = 4;
    l.power_max = 7, l.limit_onset = (gw_real)0.3, l.limit_inv_span = 5, l.limit_gain = 2;
    gw_assert_ok(gw_sim_set_pto_law(s, &l));
    gw_assert_ok(gw_pto_law_init(&got));
    gw_assert_ok(gw_sim_get_pto_law(s, &got));
    assert_memory_equal(&got, &l, sizeof l);
    /* the torque the simulator reports is the law's at the state */
    gw_sim_state x = {.struct_size = sizeof x};
    gw_assert_ok(gw_sim_get_state(s, &x));
    gw_real T = 0, c = 0;
    gw_assert_ok(gw_pto_law_torque(&l, x.precession, x.precession_rate, &T, &c));
    assert_true(x.pto_torque == T);
    gw_assert_near(T, -4.0, 0.0, 1e-6); /* -25 sin(0.4) = -9.7: clipped at torque_max */
    /* a controller's law replaces it while attached, and it returns after */
    gw_gyro_params g;
    gw_paper_gyro(&g);
    gw_control_params cp;
    gw_control_params_init(&cp);
    cp.stiffness = 11, cp.damping = 2;
    gw_control *c0 = NULL;
    gw_assert_ok(gw_control_create(&cp, NULL, &g, &c0));
    gw_assert_ok(gw_sim_set_controller(s, c0));
    gw_assert_ok(gw_sim_step(s, 3));
    gw_assert_ok(gw_sim_get_pto_law(s, &got));
    assert_true(got.stiffness == 11 && got.damping == 2 && got.spring == GW_PTO_SPRING_LINEAR);
    gw_assert_ok(gw_sim_set_controller(s, NULL));
    gw_assert_ok(gw_sim_get_pto_law(s, &got));
    assert_memory_equal(&got, &l, sizeof l);
    got.struct_size = 0;
    gw_assert_status(gw_sim_get_pto_law(s, &got), GW_EINVAL);
    gw_control_free(c0);
    gw_sim_free(s);
}

/* the compile-time bounds hold for the largest radiation order and any wave length */
static void test_workspace_bounds(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params p;
    gw_sim_params sp;
    gw_hull_params_init(&h);
    h.inertia = 5418, h.a_inf = 4453.64, h.restoring = 176604;
    h.radiation.order = GW_MAX_RAD_ORDER;
    for (size_t i = 0; i < GW_MAX_RAD_ORDER; ++i) {
        h.radiation.a[i * GW_MAX_RAD_ORDER + i] = (gw_real)(-1.0 - (double)i);
        h.radiation.b[i] = 1, h.radiation.c[i] = 10;
    }
    h.radiation.a[1] = (gw_real)0.5; /* not block diagonal: the dense form */
    gw_paper_gyro(&g);
    gw_pto_params_init(&p);
    gw_sim_params_init(&sp);
    static gw_wave_component wc[200];
    for (size_t n = 0; n < 200; n += 37) {
        for (size_t i = 0; i < n; ++i) wc[i] = gw_paper_component();
        gw_wave w = {n, wc};
        size_t bytes = 0;
        gw_assert_ok(gw_sim_workspace_size(&sp, &h, &g, &p, &w, &bytes));
        assert_true(bytes <= GW_SIM_WORKSPACE_BYTES(n));
        gw_assert_ok(gw_sim_workspace_size(&sp, &h, NULL, NULL, &w, &bytes));
        assert_true(bytes <= GW_SIM_WORKSPACE_BYTES(n));
    }
    gw_control_params cp;
    gw_control_params_init(&cp);
    cp.mode = GW_CONTROL_TRACKING, cp.omega_init = 4.31f;
    size_t cb = 0;
    gw_assert_ok(gw_control_workspace_size(&cp, &h, &g, &cb));
    assert_true(cb <= GW_CONTROL_WORKSPACE_BYTES);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sine_spring_is_a_pendulum),
        cmocka_unit_test(test_sine_spring_small_amplitude_is_linear),
        cmocka_unit_test(test_reactive_damping),
        cmocka_unit_test(test_v010_layout_accepted),
        cmocka_unit_test(test_copied_and_zeroed_handles),
        cmocka_unit_test(test_workspace_bounds),
        cmocka_unit_test(test_told_law),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
