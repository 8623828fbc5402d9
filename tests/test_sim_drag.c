/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gw_sim's quadratic damping (gw_sim_set_quadratic_damping, physics.md
 * section 10) in free decay, against two independent truths:
 * - the averaged (Krylov-Bogoliubov) amplitude equation at small damping,
 *   da/dt = -(b1 / 2I) a - (4 b2 w / (3 pi I)) a^2, whose solution is
 *   a(t) = al a0 e^{-al t} / (al + ga a0 (1 - e^{-al t})): the hull alone
 *   without fluid memory (a pure oscillator), peaks refined by a parabola;
 * - a tight-tolerance reference integration written here (Dormand-Prince
 *   5(4), adaptive, 1e-13 per step) of the paper's hull WITH its radiation
 *   state space, linear and quadratic damping, released from 0.2 rad: gw_sim's
 *   RK4 error and its convergence order (4 without drag, about 3 with it: the
 *   right-hand side |v| v is C1 only: gw_sim equals a plain RK4 written here to
 *   rounding, so that is RK4's order, not the simulator's), and the energy
 *   balance with
 *   drag_loss (the decay's energy goes to radiation, linear and quadratic
 *   damping).
 * The tests run in double and in float (GW_TOL).
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <string.h>

#include <gyrowec/sim.h>

#define PI 3.14159265358979323846

/* ---- the averaged equation --------------------------------------------------------- */
/* I = 1, C = 4 (w = 2 rad/s), b1 = 0.01, b2 = 0.02: zeta_lin = 0.0025, and at
   a0 = 0.3 the quadratic term's equivalent zeta is 0.0025 too */
static void test_krylov_bogoliubov(void **state)
{
    (void)state;
    const double I = 1.0, C = 4.0, b1 = 0.01, b2 = 0.02, a0 = 0.3, w = 2.0, dt = 1e-3;
    const double al = b1 / (2.0 * I), ga = 4.0 * b2 * w / (3.0 * PI * I);
    gw_hull_params h;
    gw_sim_params sp;
    gw_sim *s = NULL;
    double prev[3] = {0, 0, 0}, tprev[3] = {0, 0, 0}, peaks[80], tpk[80], worst = 0.0, worst0 = 0.0;
    size_t np = 0;
    gw_hull_params_init(&h);
    h.inertia = (gw_real)I, h.restoring = (gw_real)C, h.linear_damping = (gw_real)b1;
    gw_sim_params_init(&sp);
    sp.dt = (gw_real)dt, sp.pitch0 = (gw_real)a0;
    gw_assert_ok(gw_sim_create(&sp, &h, NULL, NULL, NULL, &s));
    gw_assert_ok(gw_sim_set_quadratic_damping(s, (gw_real)b2));
    peaks[np] = a0, tpk[np++] = 0.0;
    for (long i = 1; i <= 200000 && np < 80; ++i) {
        gw_sim_state x = {.struct_size = sizeof x};
        gw_assert_ok(gw_sim_step(s, 1));
        gw_assert_ok(gw_sim_get_state(s, &x));
        prev[0] = prev[1], prev[1] = prev[2], prev[2] = fabs((double)x.pitch);
        tprev[0] = tprev[1], tprev[1] = tprev[2], tprev[2] = (double)i * dt;
        if (i >= 3 && prev[1] > prev[0] && prev[1] >= prev[2]) {
            const double d = prev[0] - 2.0 * prev[1] + prev[2], u = 0.5 * (prev[0] - prev[2]) / d;
            peaks[np] = prev[1] - 0.25 * (prev[0] - prev[2]) * u;
            tpk[np++] = tprev[1] + u * dt;
        }
    }
    gw_sim_free(s);
    assert_true(np >= 70); /* 35 periods: the amplitude falls to about a third */
    for (size_t k = 0; k < np; ++k) {
        const double e = exp(-al * tpk[k]);
        const double a = al * a0 * e / (al + ga * a0 * (1.0 - e));
        worst = fmax(worst, fabs(peaks[k] / a - 1.0));
        worst0 = fmax(worst0, fabs(peaks[k] / (a0 * e) - 1.0)); /* the linear decay alone */
    }
    print_message("  KB envelope: worst relative error %.2e over %zu peaks (%.3f -> %.3f rad); "
                  "without the quadratic term %.2e\n",
                  worst, np, peaks[0], peaks[np - 1], worst0);
    /* the averaged equation's error at the peaks is second order in the damping,
       zeta_eq^2 ~ 2.5e-5 (measured 1.2e-7 in double); in float the rounding of
       the 1e5 steps (measured 9.5e-6) */
    assert_true(worst < GW_TOL(2.5e-5, 1e-4));
    assert_true(worst0 > 0.2); /* the quadratic damping is what it tests */
}

/* ---- the reference integration --------------------------------------------------------- */
typedef struct decay_model {
    double m, bv, bq, g;
    const gw_radiation *rad;
} decay_model;

enum { NZ = 2 + GW_MAX_RAD_ORDER };

/* z = (delta, delta', x_rad...) */
static void rhs(const decay_model *p, const double *z, double *dz)
{
    const size_t n = p->rad->order;
    double mu = 0.0;
    for (size_t i = 0; i < n; ++i) mu += (double)p->rad->c[i] * z[2 + i];
    dz[0] = z[1];
    dz[1] = (-mu - p->bv * z[1] - p->bq * fabs(z[1]) * z[1] - p->g * z[0]) / p->m;
    for (size_t i = 0; i < n; ++i) {
        double a = (double)p->rad->b[i] * z[1];
        for (size_t j = 0; j < n; ++j) a += (double)p->rad->a[i * n + j] * z[2 + j];
        dz[2 + i] = a;
    }
}

/* Dormand-Prince 5(4) from t0 to t1, error per step <= tol (mixed), step h kept */
static void dp45(const decay_model *p, double *z, double t0, double t1, double *hp, double tol)
{
    static const double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
    static const double a21 = 1.0 / 5, a31 = 3.0 / 40, a32 = 9.0 / 40, a41 = 44.0 / 45, a42 = -56.0 / 15,
                        a43 = 32.0 / 9, a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                        a54 = -212.0 / 729, a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                        a64 = 49.0 / 176, a65 = -5103.0 / 18656, b1 = 35.0 / 384, b3 = 500.0 / 1113,
                        b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84, e1 = 71.0 / 57600,
                        e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200, e6 = 22.0 / 525,
                        e7 = -1.0 / 40;
    const size_t nz = 2 + p->rad->order;
    double t = t0, h = *hp;
    (void)c2, (void)c3, (void)c4, (void)c5; /* autonomous system */
    while (t < t1) {
        double k1[NZ], k2[NZ], k3[NZ], k4[NZ], k5[NZ], k6[NZ], k7[NZ], y[NZ], zn[NZ], err = 0.0;
        int last = 0;
        if (t + h >= t1) h = t1 - t, last = 1;
        rhs(p, z, k1);
        for (size_t i = 0; i < nz; ++i) y[i] = z[i] + h * a21 * k1[i];
        rhs(p, y, k2);
        for (size_t i = 0; i < nz; ++i) y[i] = z[i] + h * (a31 * k1[i] + a32 * k2[i]);
        rhs(p, y, k3);
        for (size_t i = 0; i < nz; ++i) y[i] = z[i] + h * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
        rhs(p, y, k4);
        for (size_t i = 0; i < nz; ++i) y[i] = z[i] + h * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
        rhs(p, y, k5);
        for (size_t i = 0; i < nz; ++i)
            y[i] = z[i] + h * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
        rhs(p, y, k6);
        for (size_t i = 0; i < nz; ++i)
            zn[i] = z[i] + h * (b1 * k1[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i]);
        rhs(p, zn, k7);
        for (size_t i = 0; i < nz; ++i) {
            const double ei = h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
            err = fmax(err, fabs(ei) / (tol * (1.0 + fabs(zn[i]))));
        }
        if (err <= 1.0) {
            t = last ? t1 : t + h;
            memcpy(z, zn, nz * sizeof *z);
        }
        h *= fmin(5.0, fmax(0.2, 0.9 * pow(fmax(err, 1e-16), -0.2)));
        if (last && err <= 1.0) break;
    }
    *hp = h;
}

/* max |delta_sim - delta_ref| / x0 over 20 s sampled at every step of dt, and the energy
   balance of the run */
static double decay_error(const gw_hull_params *h, double bq, double x0, double dt, double *bal, double *drag)
{
    const decay_model p = {(double)h->inertia + (double)h->a_inf, (double)h->linear_damping, bq,
                           (double)h->restoring, &h->radiation};
    double z[NZ] = {0}, hh = 1e-3, err = 0.0;
    const long n = (long)llround(20.0 / dt);
    gw_sim_params sp;
    gw_sim *s = NULL;
    gw_sim_energy e0 = {.struct_size = sizeof e0}, e1 = e0;
    gw_sim_params_init(&sp);
    sp.dt = (gw_real)dt, sp.pitch0 = (gw_real)x0;
    gw_assert_ok(gw_sim_create(&sp, h, NULL, NULL, NULL, &s));
    gw_assert_ok(gw_sim_set_quadratic_damping(s, (gw_real)bq));
    gw_assert_ok(gw_sim_get_energy(s, &e0));
    z[0] = x0;
    for (long i = 1; i <= n; ++i) {
        gw_sim_state x = {.struct_size = sizeof x};
        gw_assert_ok(gw_sim_step(s, 1));
        gw_assert_ok(gw_sim_get_state(s, &x));
        dp45(&p, z, (double)(i - 1) * dt, (double)i * dt, &hh, 1e-13);
        err = fmax(err, fabs((double)x.pitch - z[0]) / x0);
    }
    gw_assert_ok(gw_sim_get_energy(s, &e1));
    gw_sim_free(s);
    *bal = fabs((double)e0.mechanical_energy - (double)e1.mechanical_energy - (double)e1.radiated_energy -
                (double)e1.damping_loss - (double)e1.drag_loss) /
           (double)e0.mechanical_energy;
    *drag = (double)e1.drag_loss / (double)e0.mechanical_energy;
    return err;
}

/* gw_sim is the classic RK4 on a hull without memory: a plain RK4 of the same
   equation, written here, agrees to rounding (so the order-3 convergence with drag
   measured below is RK4's with a C1 right-hand side, not the simulator's) */
static void test_plain_rk4(void **state)
{
    (void)state;
    const decay_model p = {9871.64, 12000.0, 2e4, 176604.0, NULL};
    const gw_radiation none = {0};
    decay_model q = p;
    gw_hull_params h;
    gw_sim_params sp;
    gw_sim *s = NULL;
    double z[2] = {0.2, 0.0}, dmax = 0.0;
    const double dt = 0.01;
    q.rad = &none;
    gw_hull_params_init(&h);
    h.inertia = (gw_real)p.m, h.restoring = (gw_real)p.g, h.linear_damping = (gw_real)p.bv;
    gw_sim_params_init(&sp);
    sp.dt = (gw_real)dt, sp.pitch0 = (gw_real)0.2;
    gw_assert_ok(gw_sim_create(&sp, &h, NULL, NULL, NULL, &s));
    gw_assert_ok(gw_sim_set_quadratic_damping(s, (gw_real)p.bq));
    for (int i = 0; i < 2000; ++i) {
        double k1[2], k2[2], k3[2], k4[2], y[2];
        gw_sim_state x = {.struct_size = sizeof x};
        rhs(&q, z, k1);
        for (int j = 0; j < 2; ++j) y[j] = z[j] + 0.5 * dt * k1[j];
        rhs(&q, y, k2);
        for (int j = 0; j < 2; ++j) y[j] = z[j] + 0.5 * dt * k2[j];
        rhs(&q, y, k3);
        for (int j = 0; j < 2; ++j) y[j] = z[j] + dt * k3[j];
        rhs(&q, y, k4);
        for (int j = 0; j < 2; ++j) z[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        gw_assert_ok(gw_sim_step(s, 1));
        gw_assert_ok(gw_sim_get_state(s, &x));
        dmax = fmax(dmax, fabs((double)x.pitch - z[0]));
    }
    gw_sim_free(s);
    print_message("  max |gw_sim - plain RK4| over 20 s: %.1e rad\n", dmax);
    assert_true(dmax < GW_TOL(1e-15, 1e-6)); /* measured 3e-17 (double), 3.5e-8 (float) */
}

/* least-squares slope of log(err) against log(dt) */
static double order_of(const double *dt, const double *err, int n)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int i = 0; i < n; ++i) {
        const double x = log(dt[i]), y = log(err[i]);
        sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

/* the paper's hull (radiation order 4), b_v = 200, b_q = 20000 from 0.2 rad: the
   decay_test example's case (the drag takes about half the released energy) */
static void test_reference_integration(void **state)
{
    (void)state;
    gw_hull_params h;
    double dts[5], ed[5], e0[5], bal[5], fd[5], bal0, fd0;
    gw_paper_hull(&h);
    h.linear_damping = (gw_real)200.0;
    for (int k = 0; k < 5; ++k) {
        dts[k] = 0.02 / (double)(1 << k);
        ed[k] = decay_error(&h, 2e4, 0.2, dts[k], &bal[k], &fd[k]);
        e0[k] = decay_error(&h, 0.0, 0.2, dts[k], &bal0, &fd0);
        assert_true(fd0 == 0.0);
    }
    const double pd = order_of(dts, ed, 5), p0 = order_of(dts, e0, 5);
    print_message("  max |delta - ref| / x0 over 20 s, dt 0.02 .. 0.00125: with drag %.2e %.2e %.2e %.2e %.2e "
                  "(order %.2f); without %.2e .. %.2e (order %.2f)\n"
                  "  drag share of the released energy %.4f; balance residual %.1e (dt 0.01), %.1e (dt 0.005)\n",
                  ed[0], ed[1], ed[2], ed[3], ed[4], pd, e0[0], e0[4], p0, fd[1], bal[1], bal[2]);
    /* RK4 at w dt = 0.042 (dt 0.01): measured 6e-8 with drag, 9e-8 without (double);
       float: its rounding, measured 2.4e-7 */
    assert_true(ed[1] < GW_TOL(1e-6, 5e-6));
    assert_true(e0[1] < GW_TOL(1e-6, 5e-6));
    if (GW_TOL(1, 0)) {
        /* without drag RK4's fourth order (measured 4.00); with drag the right-hand
           side b_q |v| v is only C1 (its second derivative jumps where v = 0, twice a
           period), so a step across a turning point errs by O(dt^3) and the global
           order is about 3 (measured 3.1; the ratio between neighbouring steps
           depends on where the turning points fall in them, 5.6 to 11) */
        assert_true(p0 > 3.9 && p0 < 4.1);
        assert_true(pd > 2.8);
    }
    /* the drag matters in this decay, and the balance closes with drag_loss at RK4's
       rate (measured 1.1e-7, 6.8e-9; float 1.2e-6, 2.3e-6) */
    assert_true(fd[1] > 0.2 && fd[1] < 0.9);
    gw_assert_near(fd[2], fd[1], GW_TOL(1e-6, 1e-4), 0);
    assert_true(bal[1] < GW_TOL(1e-6, 2e-5));
    assert_true(bal[2] < GW_TOL(1e-7, 2e-5));
    if (GW_TOL(1, 0)) assert_true(bal[2] < bal[1] / 8.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_krylov_bogoliubov),
        cmocka_unit_test(test_plain_rk4),
        cmocka_unit_test(test_reference_integration),
    };
    return gw_run_tests(tests);
}
