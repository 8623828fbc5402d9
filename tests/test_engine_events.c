/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Where the end-stop contact integrator (lib/engine/engine_contact.c)
 * locates a class change, against the analytic instant: a gimbal under a
 * constant acceleration (spin 0, no PTO torque, no wave: e'' = a in each
 * stop law), whose RK4 piece extension and the order-6 pieces' Hermite
 * interpolant are exact (e quadratic in t), so the located instant may
 * differ from the true one only by the search's tolerance. Each class
 * boundary: the entry (p = e - L > 0, on an RK4 piece's extension), the
 * exit and the no-pull clamp (1 + beta e' <= 0) on an order-6 piece's
 * interpolant, the clamp's exit on an RK4 piece's, a torque and a power
 * rating starting to clip the PTO law (the located saturation switch and
 * its second pass).
 * The instant is the start of the piece after the change (a right-hand
 * side evaluated at a piece's start, not at a stage). The bound is what
 * the bisection leaves, 2^-30 of the bracket (1/8 of a
 * piece: 0.6-1.2e-12 s here; the second pass of a saturation switch 2^-30
 * of its piece), in double; in float 1.5e-7 s (the rounding of the
 * margins: the Hermite derivative differences e0 - e1 over 5 ms; the
 * bisection: up to 7.5e-8 s here). Measured in double: the bisection
 * 3.3e-13 .. 1.0e-12 s; a regula falsi on the boundary's margin (the
 * evsearch branch, tag evsearch-experiment, not merged: +740 B of float
 * -Os flash) 3e-17 .. 1.1e-15 s.
 */
#include "gw_test.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "engine/engine.h"

#define TWO_M30 9.31322574615478515625e-10
/* how far before the analytic instant a located one may be: rounding */
#define SLACK GW_TOL(1e-15, 1e-7)

typedef struct tmodel {
    double acc_out, acc_in;   /* e'' out of contact (OFF, AUTO) and in the stop laws (POS, NEG, CLAMP) */
    const gw_real *yt;        /* the stage vector: a call with another y starts a piece */
    double start[256];        /* the pieces' start times */
    unsigned char smode[256]; /* and the law there */
    size_t ns;
} tmodel;

static void trhs(void *ctx, gw_real tau, const gw_real *y, gw_real *dy, const unsigned char *mode)
{
    tmodel *m = ctx;
    const int in = mode[0] == GWI_STOP_POS || mode[0] == GWI_STOP_NEG || mode[0] == GWI_STOP_CLAMP;
    dy[0] = y[1];
    dy[1] = (gw_real)(in ? m->acc_in : m->acc_out);
    if (y != m->yt && m->ns < 256) {
        m->start[m->ns] = (double)tau;
        m->smode[m->ns++] = mode[0];
    }
}

/* One contact step of h from (e0, v0) with limit L, beta; law (may be
 * NULL). Returns the events counted; *m the pieces' starts. */
static size_t run(tmodel *m, double h, double e0, double v0, double L, double beta, const gw_pto_law *law)
{
    gw_real ws[GWI_CONTACT_VECS * 2], y0[2], out[2];
    gwi_contact c;
    gwi_contact_count cnt;
    memset(&c, 0, sizeof c);
    c.rhs = trhs;
    c.ctx = m;
    c.n = 2;
    c.nu = 1;
    c.oe = 0;
    c.se = 2;
    c.wa = c.ww = c.wb = 2;
    c.limit[0] = (gw_real)L;
    c.beta[0] = (gw_real)beta;
    c.rate[0] = (gw_real)100.0;
    c.nuni = 8;
    c.maxp = GWI_CONTACT_MAXP(8);
    c.law[0] = law;
    m->yt = ws + 7 * 2;
    m->ns = 0;
    y0[0] = (gw_real)e0;
    y0[1] = (gw_real)v0;
    gwi_contact_step(&c, (gw_real)h, y0, out, ws, &cnt);
    return cnt.events;
}

/* The first piece start at or after t (less the rounding of tau), its
 * distance from t; fails when none. */
static double located(const tmodel *m, double t)
{
    double best = INFINITY;
    for (size_t i = 0; i < m->ns; ++i)
        if (m->start[i] >= t - SLACK && m->start[i] - t < best) best = m->start[i] - t;
    assert_true(isfinite(best));
    return best;
}

/* The smaller root of a t^2 + b t + c = 0 with b^2 > 4ac, b > 0 (stable). */
static double root(double a, double b, double c)
{
    return -2.0 * c / (b + sqrt(b * b - 4.0 * a * c));
}

static void check(double err, double bound)
{
    const double lim = GW_TOL(bound, 1.5e-7);
    (void)bound;
    printf("  located %.3e s after the analytic instant (bound %.3e)\n", err, lim);
    assert_true(err >= -SLACK);
    assert_true(err <= lim);
}

/* Entry: e = 0.49 + 2 t - 15 t^2 reaches L = 0.5 at 0.0052 s, in the first
 * RK4 piece (dt/2 = 0.01 s) out of contact. */
static void test_entry(void **state)
{
    (void)state;
    tmodel m = {.acc_out = -30.0, .acc_in = -30.0};
    const double t = root(-15.0, 2.0, -0.01);
    assert_int_equal(run(&m, 0.02, 0.49, 2.0, 0.5, 0.0, NULL), 1);
    check(located(&m, t), 0.01 / 8 * TWO_M30 + 1e-15);
    /* the law after it is the contact's */
    for (size_t i = 0; i < m.ns; ++i)
        if (m.start[i] > t + SLACK) assert_int_equal(m.smode[i], GWI_STOP_POS);
}

/* Exit: in contact, p = 0.001 - 0.5 t - 10 t^2 falls to 0 at 1.93e-3 s, in
 * the first of the step's order-6 pieces (4 of 5 ms). */
static void test_exit(void **state)
{
    (void)state;
    tmodel m = {.acc_out = 0.0, .acc_in = -20.0};
    const double t = root(10.0, 0.5, -0.001);
    assert_int_equal(run(&m, 0.02, 0.501, -0.5, 0.5, 0.0, NULL), 1);
    check(located(&m, t), 0.005 / 8 * TWO_M30 + 1e-15);
    for (size_t i = 0; i < m.ns; ++i)
        if (m.start[i] > t + SLACK) assert_int_equal(m.smode[i], GWI_STOP_OFF);
}

/* The no-pull clamp: in contact with beta 0.5, 1 + beta e' reaches 0 at
 * e' = -2: e' = -1.5 - 70 t at 7.14e-3 s (p = 7.5e-3 there), in the
 * second order-6 piece; then held, the gimbal leaves the stop (p =
 * 0.02 - 1.5 t - 35 t^2 = 0) at 1.07e-2 s, on an RK4 piece's extension
 * (the clamp is not in contact: dt/2 pieces). */
static void test_clamp(void **state)
{
    (void)state;
    tmodel m = {.acc_out = -70.0, .acc_in = -70.0};
    const double t = 0.5 / 70.0, t2 = root(35.0, 1.5, -0.02);
    assert_true(0.02 - 1.5 * t - 35.0 * t * t > 0.0);
    assert_int_equal(run(&m, 0.02, 0.52, -1.5, 0.5, 0.5, NULL), 2);
    check(located(&m, t), 0.005 / 8 * TWO_M30 + 1e-15);
    check(located(&m, t2), 0.01 / 8 * TWO_M30 + 1e-15);
    for (size_t i = 0; i < m.ns; ++i) {
        if (m.start[i] > t2 + SLACK) assert_int_equal(m.smode[i], GWI_STOP_OFF);
        else if (m.start[i] > t + SLACK && m.start[i] < t2 - SLACK) assert_int_equal(m.smode[i], GWI_STOP_CLAMP);
    }
}

/* A rating starts to clip: T = -10 e' with e' = -1 - 20 t, no stop (L
 * 10 rad): torque_max 10.7 N m at 3.5e-3 s; power_max 11.5 W, |T e'| =
 * 10 + 400 t + 4000 t^2, at 3.62e-3 s. Out of contact: the switch located
 * on the RK4 piece, then once more on the piece redone to it (its bracket
 * one piece of about 3.5 ms: 2^-30 of that). */
static void sat_case(double tmax, double pmax, double t)
{
    tmodel m = {.acc_out = -20.0, .acc_in = -20.0};
    gw_pto_law law;
    assert_int_equal(gw_pto_law_init(&law), GW_OK);
    law.damping = (gw_real)10.0;
    law.torque_max = (gw_real)tmax;
    law.power_max = (gw_real)pmax;
    assert_int_equal(gw_pto_law_check(&law), GW_OK);
    assert_non_null(gwi_contact_law(&law));
    assert_int_equal(run(&m, 0.02, 0.0, -1.0, 10.0, 0.0, &law), 1);
    check(located(&m, t), 0.01 * TWO_M30 + 1e-15);
}

static void test_torque_rating(void **state)
{
    (void)state;
    sat_case(10.7, INFINITY, 0.7 / 200.0);
}

static void test_power_rating(void **state)
{
    (void)state;
    sat_case(INFINITY, 11.5, root(4000.0, 400.0, -1.5));
}

/* The stage trigonometry (gwi_sincos_near): sin and cos of e0 + d from
 * those of e0 by angle addition with Taylor polynomials of d, claimed
 * exact to rounding for |d| <= 0.3 (truncation < 1e-16; float: < 6e-11),
 * libm beyond. Truth: sinl / cosl of e0 + d in long double. A wrong
 * coefficient of the d^7 term (8.7e-8 at |d| = 0.3) survived every other
 * test: the stages' d = h eps' is small in the simulators' cases. */
static void test_sincos_near(void **state)
{
    (void)state;
    const double e0s[] = {-2.5, -1.0, -0.3, 0.0, 0.4, 1.2, 3.0};
    double worst = 0;
    for (size_t i = 0; i < sizeof e0s / sizeof e0s[0]; ++i) {
        const gw_real e0 = (gw_real)e0s[i], s0 = (gw_real)sin((double)e0), c0 = (gw_real)cos((double)e0);
        for (int j = -32; j <= 32; ++j) {
            /* |d| up to 0.3 exactly, then the libm side (0.31, 0.32) */
            const gw_real d = j == -31 || j == 31 ? (gw_real)(j < 0 ? -0.3 : 0.3) : (gw_real)(0.01 * j);
            const gw_real e = e0 + d;
            gw_real sn = 2, cs = 2;
            gwi_sincos_near(s0, c0, e, e - e0, &sn, &cs);
            const long double x = (long double)e;
            const double es = fabs((double)((long double)sn - sinl(x))), ec = fabs((double)((long double)cs - cosl(x)));
            worst = fmax(worst, fmax(es, ec));
        }
    }
    print_message("sincos_near: worst error %.3g over |d| <= 0.32\n", worst);
    assert_true(worst < GW_TOL(1e-15, 5e-7));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_entry),         cmocka_unit_test(test_exit),
        cmocka_unit_test(test_clamp),         cmocka_unit_test(test_torque_rating),
        cmocka_unit_test(test_power_rating),  cmocka_unit_test(test_sincos_near),
    };
    return gw_run_tests(tests);
}
