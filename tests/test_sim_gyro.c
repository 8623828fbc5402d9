/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Gyro behaviour in the simulator: FREE spin conserves the absolute spin
 * p = phi' - delta' sin(eps) while phi' itself varies; HELD spin keeps
 * phi' fixed and its motor torque matches -J (delta'' sin eps +
 * delta' eps' cos eps) (delta'' by finite differences) and its integrated
 * work; the end stop keeps |eps| within the limit plus a small overshoot
 * where the free gimbal would go far beyond it, and its dissipation is
 * reported and included in damping_loss.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <string.h>

#include <gyrowec/sim.h>

static const double PI = 3.14159265358979323846;

static void paper_hull(gw_hull_params *h)
{
    gw_paper_hull_canonical(h);
}

static gw_sim *paper_sim_dt(gw_spin_mode spin, double limit, double c, double spin_speed, double dt)
{
    gw_hull_params h;
    paper_hull(&h);
    gw_gyro_params g;
    gw_gyro_params_init(&g);
    g.spin_inertia = 3.07;
    g.transverse_inertia = 1.53;
    g.gimbal_inertia[1] = 0.2;
    g.spin_speed = spin_speed;
    g.spin_mode = spin;
    g.precession_limit = limit;
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = 28.42;
    p.damping = c;
    static const gw_wave_component wc = {9434, 4.31, -3.14159265358979323846 / 2};
    gw_wave w = {1, &wc};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.dt = dt;
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, &g, &p, &w, &s));
    return s;
}

static gw_sim *paper_sim(gw_spin_mode spin, double limit, double c, double spin_speed)
{
    return paper_sim_dt(spin, limit, c, spin_speed, 0.01);
}

/* max |p - p0| / p0 over 60 s, and the range of phi' */
static double free_spin_dev(double dt, double *range)
{
    const double w0 = 30.0; /* slow flywheel: delta' sin(eps) is a visible fraction of phi' */
    gw_sim *s = paper_sim_dt(GW_SPIN_FREE, INFINITY, 10, w0, dt);
    double p0 = w0, maxdev = 0, spin_min = w0, spin_max = w0;
    size_t n = (size_t)(60 / dt + 0.5);
    for (size_t i = 0; i < n; ++i) {
        gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
        gw_assert_ok(gw_sim_step(s, 1));
        gw_sim_get_state(s, &x);
        double p = x.spin_speed - x.pitch_rate * sin(x.precession);
        maxdev = fmax(maxdev, fabs(p - p0));
        spin_min = fmin(spin_min, x.spin_speed);
        spin_max = fmax(spin_max, x.spin_speed);
        assert_true(x.motor_torque == 0);
    }
    gw_sim_energy e = {.struct_size = sizeof(gw_sim_energy)};
    gw_sim_get_energy(s, &e);
    assert_true(e.motor_work == 0);
    gw_sim_free(s);
    *range = spin_max - spin_min;
    return maxdev / p0;
}

static void test_free_spin_momentum(void **state)
{
    (void)state;
    double r1, r2;
    double d1 = free_spin_dev(0.01, &r1), d2 = free_spin_dev(0.005, &r2);
    print_message("FREE: phi' varies over %.4f rad/s; max |p - p0| / p0 = %.2e (dt 0.01), %.2e (dt 0.005), ratio %.1f\n",
                  r1, d1, d2, d1 / d2);
    assert_true(r1 > 0.5);    /* phi' really varies (by ~3 %)... */
    assert_true(d1 < GW_TOL(1e-6, 1e-5)); /* ...while p is conserved to RK4 truncation error: */
    if (!GW_TEST_FLOAT) assert_true(d1 / d2 > 10); /* it falls ~2^4 when dt halves (float: round-off floor) */
}

static void test_held_spin_motor(void **state)
{
    (void)state;
    const double W = 2400 * 2 * PI / 60, J = 3.07, dt = 0.01;
    gw_sim *s = paper_sim(GW_SPIN_HELD, INFINITY, 40, W);
    gw_sim_state prev = {.struct_size = sizeof(gw_sim_state)}, cur = {.struct_size = sizeof(gw_sim_state)}, next = {.struct_size = sizeof(gw_sim_state)};
    gw_assert_ok(gw_sim_step(s, 5000));
    gw_sim_get_state(s, &prev);
    gw_sim_step(s, 1);
    gw_sim_get_state(s, &cur);
    gw_sim_energy e0 = {.struct_size = sizeof(gw_sim_energy)}, e1 = {.struct_size = sizeof(gw_sim_energy)};
    gw_sim_get_energy(s, &e0);
    double tq[1001], peak = 0;
    tq[0] = cur.motor_torque;
    for (int i = 0; i < 1000; ++i) {
        gw_sim_step(s, 1);
        gw_sim_get_state(s, &next);
        assert_true(cur.spin_speed == (gw_real)W);
        double dd = (next.pitch_rate - prev.pitch_rate) / (2 * dt); /* delta'' */
        double tm = -J * (dd * sin(cur.precession) + cur.pitch_rate * cur.precession_rate * cos(cur.precession));
        gw_assert_near(cur.motor_torque, tm, 1e-3, 1e-3 * 10);
        tq[i + 1] = next.motor_torque;
        peak = fmax(peak, fabs(cur.motor_torque));
        prev = cur;
        cur = next;
    }
    double simpson = 0; /* independent quadrature of T_m * Omega */
    double gross = 0; /* int |T_m Omega| dt: the quadrature error scales with it */
    for (int i = 0; i < 1000; i += 2) simpson += (tq[i] + 4 * tq[i + 1] + tq[i + 2]) * W * dt / 3;
    for (int i = 0; i < 1000; ++i) gross += fabs(tq[i]) * W * dt;
    gw_sim_get_energy(s, &e1);
    print_message("HELD: motor torque peak %.2f N m; motor work over 10 s %.4f J (Simpson %.4f J)\n", peak,
                  e1.motor_work - e0.motor_work, simpson);
    assert_true(peak > 1);
    gw_assert_near(e1.motor_work - e0.motor_work, simpson, 0, 1e-5 * gross);
    assert_true(gross > 10 * fabs(simpson)); /* mean motor power ~ 0, peaks large */
    gw_sim_free(s);
}

static void test_end_stop(void **state)
{
    (void)state;
    const double W = 2400 * 2 * PI / 60, lim = 0.6;
    /* without a stop, this lightly braked gimbal precesses far beyond 0.6 rad */
    gw_sim *f = paper_sim(GW_SPIN_HELD, INFINITY, 5, W);
    gw_sim *s = paper_sim(GW_SPIN_HELD, lim, 5, W);
    double max_free = 0, max_stop = 0, max_stop_torque = 0, max_rate = 0;
    for (int i = 0; i < 6000; ++i) {
        gw_sim_state a = {.struct_size = sizeof(gw_sim_state)}, b = {.struct_size = sizeof(gw_sim_state)};
        gw_assert_ok(gw_sim_step(f, 1));
        gw_assert_ok(gw_sim_step(s, 1));
        gw_sim_get_state(f, &a);
        gw_sim_get_state(s, &b);
        max_free = fmax(max_free, fabs(a.precession));
        max_stop = fmax(max_stop, fabs(b.precession));
        max_rate = fmax(max_rate, fabs(b.precession_rate));
        gw_real ts;
        gw_assert_ok(gw_sim_get_endstop(s, NULL, NULL, &ts, NULL));
        if (fabs(b.precession) <= lim) assert_true(ts == 0);
        else assert_true(ts * b.precession <= 0); /* pushes back */
        max_stop_torque = fmax(max_stop_torque, fabs(ts));
    }
    gw_real k, beta, loss;
    gw_assert_ok(gw_sim_get_endstop(s, &k, &beta, NULL, &loss));
    gw_sim_energy e = {.struct_size = sizeof(gw_sim_energy)};
    gw_sim_get_energy(s, &e);
    print_message("end stop %.2f rad: max |eps| %.4f rad (free gimbal %.3f rad), stop torque peak %.0f N m, "
                  "k %.0f N m/rad, loss %.1f J, max |eps'| %.2f rad/s\n", lim, max_stop, max_free, max_stop_torque, k, loss, max_rate);
    assert_true(max_free > 2 * lim);
    assert_true(max_stop > lim);           /* it did hit the stop */
    /* the overshoot is small: below the undamped stopping distance
     * v_max / w_s of a contact of frequency w_s = sqrt(k / I_eps) = 100 rad/s */
    assert_true(max_stop - lim < max_rate / 100.0);
    assert_true(max_stop - lim < 0.1);
    assert_true(loss > 0);
    gw_assert_near(e.damping_loss, loss, 1e-12, 0); /* b_v = 0: all of damping_loss is the stop */
    gw_assert_near(k, 1.53 * 100 * 100, 1e-12, 0);  /* default: I_eps (100 rad/s)^2 */
    /* a stiffer stop gives a smaller overshoot */
    gw_sim_reset(s);
    gw_assert_ok(gw_sim_set_endstop(s, 4 * k, beta));
    double max_stiff = 0;
    for (int i = 0; i < 6000; ++i) {
        gw_sim_state b = {.struct_size = sizeof(gw_sim_state)};
        gw_assert_ok(gw_sim_step(s, 1));
        gw_sim_get_state(s, &b);
        max_stiff = fmax(max_stiff, fabs(b.precession));
    }
    assert_true(max_stiff - lim < 0.7 * (max_stop - lim));
    gw_assert_status(gw_sim_set_endstop(s, 0, beta), GW_EINVAL);
    gw_assert_status(gw_sim_set_endstop(s, k, -1), GW_EINVAL);
    gw_assert_status(gw_sim_set_endstop(s, NAN, beta), GW_ENONFINITE);
    gw_assert_status(gw_sim_set_endstop(NULL, k, beta), GW_EINVAL);
    gw_assert_status(gw_sim_get_endstop(NULL, &k, NULL, NULL, NULL), GW_EINVAL);
    gw_sim_free(f);
    gw_sim_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_free_spin_momentum),
        cmocka_unit_test(test_held_spin_motor),
        cmocka_unit_test(test_end_stop),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
