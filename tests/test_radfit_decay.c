/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Free-decay identification (gw_decay_identify, physics.md section 10):
 * synthetic decays of I x'' + b1 x' + b2 |x'| x' + C x = 0 generated here by
 * an adaptive Dormand-Prince 5(4) integration at rtol 1e-12 (not the
 * identifier's fixed-step RK4), with Gaussian noise of 0, 1 and 5 % of the
 * initial amplitude, uneven sampling, a mean offset and a messy release;
 * the Krylov-Bogoliubov amplitude decay the peak-decrement stage relies on;
 * every failure status; the time-series CSV reader.
 */
#include "gw_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gyrowec/decay.h>

#define PI 3.14159265358979323846

/* ---- reference integration: Dormand-Prince 5(4), error per step control -------- */
typedef struct osc {
    double I, b1, b2, C;
} osc;

static void f_osc(const osc *o, const double z[2], double dz[2])
{
    dz[0] = z[1];
    dz[1] = -(o->b1 * z[1] + o->b2 * fabs(z[1]) * z[1] + o->C * z[0]) / o->I;
}

/* advance z from t0 to t1 with rtol/atol control (step sizes adapted, the
   last step clipped to land on t1) */
static void dp45(const osc *o, double *z, double t0, double t1, double *hp)
{
    static const double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
    static const double a21 = 1.0 / 5, a31 = 3.0 / 40, a32 = 9.0 / 40, a41 = 44.0 / 45, a42 = -56.0 / 15,
                        a43 = 32.0 / 9, a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                        a54 = -212.0 / 729, a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                        a64 = 49.0 / 176, a65 = -5103.0 / 18656, b1 = 35.0 / 384, b3 = 500.0 / 1113,
                        b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84, e1 = 71.0 / 57600,
                        e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200, e6 = 22.0 / 525,
                        e7 = -1.0 / 40;
    double t = t0, h = *hp;
    (void)c2, (void)c3, (void)c4, (void)c5;
    while (t < t1) {
        double k1[2], k2[2], k3[2], k4[2], k5[2], k6[2], k7[2], y[2], zn[2], err = 0.0;
        int i;
        if (t + h > t1) h = t1 - t;
        f_osc(o, z, k1);
        for (i = 0; i < 2; ++i) y[i] = z[i] + h * a21 * k1[i];
        f_osc(o, y, k2);
        for (i = 0; i < 2; ++i) y[i] = z[i] + h * (a31 * k1[i] + a32 * k2[i]);
        f_osc(o, y, k3);
        for (i = 0; i < 2; ++i) y[i] = z[i] + h * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
        f_osc(o, y, k4);
        for (i = 0; i < 2; ++i) y[i] = z[i] + h * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
        f_osc(o, y, k5);
        for (i = 0; i < 2; ++i)
            y[i] = z[i] + h * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
        f_osc(o, y, k6);
        for (i = 0; i < 2; ++i) zn[i] = z[i] + h * (b1 * k1[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i]);
        f_osc(o, zn, k7);
        for (i = 0; i < 2; ++i) {
            const double ei = h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
            const double sc = 1e-14 + 1e-12 * fmax(fabs(z[i]), fabs(zn[i]));
            err = fmax(err, fabs(ei) / sc);
        }
        if (err <= 1.0) {
            t += h;
            z[0] = zn[0], z[1] = zn[1];
        }
        h *= fmin(5.0, fmax(0.2, 0.9 * pow(err > 0 ? err : 1e-10, -0.2)));
    }
    *hp = h;
}

/* deterministic Gaussian noise (xorshift64* + Box-Muller) */
static unsigned long long rng_state;
static double urand(void)
{
    rng_state ^= rng_state >> 12, rng_state ^= rng_state << 25, rng_state ^= rng_state >> 27;
    return (double)((rng_state * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}
static double grand(void)
{
    double u1 = urand(), u2 = urand();
    if (u1 < 1e-300) u1 = 1e-300;
    return sqrt(-2.0 * log(u1)) * cos(2.0 * PI * u2);
}

/* the default test hull: omega_n = 2 rad/s, zeta_lin = 0.03, b2 comparable
   to b1 at the initial amplitude (8/(3 pi)) b2 omega x0 = 1.13 b1 */
static const osc HULL = {2.5e5, 3.0e4, 1.0e5, 1.0e6};
#define X0 0.2

/* samples of x(t) + offset + noise; t_i = t0 + i dt (+ jitter dt, uniform) */
static void make_decay(const osc *o, double x0, double v0, size_t n, double dt, double jitter, double offset,
                       double noise, unsigned long long seed, double *t, double *x)
{
    double z[2] = {x0, v0}, h = 1e-3, tp = 0.0;
    size_t i;
    rng_state = seed;
    for (i = 0; i < n; ++i) {
        t[i] = (double)i * dt + (jitter > 0.0 && i > 0 ? jitter * dt * (urand() - 0.5) : 0.0);
        dp45(o, z, tp, t[i], &h);
        tp = t[i];
        x[i] = z[0] + offset;
    }
    for (i = 0; i < n; ++i) x[i] += noise * x0 * grand();
}

static void identify_ok(const double *t, const double *x, size_t n, gw_decay_result *r)
{
    memset(r, 0, sizeof *r);
    r->struct_size = sizeof *r;
    gw_assert_ok(gw_decay_identify(t, x, n, HULL.C, r));
    print_message("  omega_n %.6f (se %.2e) b1 %.5g (se %.2e) b2 %.5g (se %.2e) I %.5g r2 %.6f half %zu\n",
                  r->natural_frequency, r->natural_frequency_se, r->linear_damping, r->linear_damping_se,
                  r->quadratic_damping, r->quadratic_damping_se, r->inertia, r->r2, r->half_cycles);
}

#define N60 6000 /* 60 s at 100 Hz */

/* noise 0: the fit reproduces the reference integration; what is left is
   the RK4 truncation (substeps 0.04 / omega_n: (omega h)^4 ~ 3e-6) */
static void test_noise_free(void **state)
{
    (void)state;
    static double t[N60], x[N60];
    gw_decay_result r;
    const double wn = sqrt(HULL.C / HULL.I);
    make_decay(&HULL, X0, 0.0, N60, 0.01, 0.0, 0.0, 0.0, 1, t, x);
    identify_ok(t, x, N60, &r);
    gw_assert_near(r.natural_frequency, wn, 1e-6, 0.0);
    gw_assert_near(r.inertia, HULL.I, 2e-6, 0.0);
    gw_assert_near(r.linear_damping, HULL.b1, 1e-4, 0.0);
    gw_assert_near(r.quadratic_damping, HULL.b2, 1e-4, 0.0);
    assert_true(r.r2 > 1.0 - 1e-10);
    assert_true(r.half_cycles >= 10);
}

/* 1 % and 5 % noise (Gaussian, of the initial amplitude): within 4 standard
   errors and within the stated relative bounds, with standard errors below
   half of those bounds. Bounds from a 200-seed Monte Carlo of this very
   set-up (seeds 1000..1199): the standard errors are calibrated (RMS of
   (estimate - truth) / se = 1.02..1.03, mean 0.06 +- 0.07: no bias), the
   worst relative errors were b1 1.5 %, b2 3.9 % at 1 % noise and b1 7.5 %,
   b2 20 % at 5 % noise; the bounds are 5 % and 25 %. */
static void noisy(double noise, double rel_b, double rel_w)
{
    static double t[N60], x[N60];
    const double wn = sqrt(HULL.C / HULL.I);
    unsigned long long seed;
    for (seed = 11; seed < 14; ++seed) {
        gw_decay_result r;
        make_decay(&HULL, X0, 0.0, N60, 0.01, 0.0, 0.0, noise, seed, t, x);
        identify_ok(t, x, N60, &r);
        assert_true(fabs(r.natural_frequency - wn) <= 4.0 * r.natural_frequency_se);
        assert_true(fabs(r.linear_damping - HULL.b1) <= 4.0 * r.linear_damping_se);
        assert_true(fabs(r.quadratic_damping - HULL.b2) <= 4.0 * r.quadratic_damping_se);
        gw_assert_near(r.natural_frequency, wn, rel_w, 0.0);
        gw_assert_near(r.linear_damping, HULL.b1, rel_b, 0.0);
        gw_assert_near(r.quadratic_damping, HULL.b2, rel_b, 0.0);
        assert_true(r.linear_damping_se < 0.5 * rel_b * HULL.b1);
        assert_true(r.quadratic_damping_se < 0.5 * rel_b * HULL.b2);
        /* r2 of a fit to noise sigma: about 1 - sigma^2 / var(x) */
        assert_true(r.r2 > 0.9);
        /* more precisely 1 - R^2 = SSR / SST on the samples fitted: those
           from the first returned extremum (lobe 1, the first trough: the
           smallest sample of the first period) to the end, SSR = sigma^2
           (n - i0 - 5) in expectation (five parameters: omega_n, beta_1,
           beta_2 and the state at i0; the model error ~1e-6 of the noise-free
           test is negligible), relative spread sqrt(2 / n) = 1.8 % */
        size_t i0 = 0;
        for (size_t i = 1; t[i] < 2.0 * PI / wn; ++i)
            if (x[i] < x[i0]) i0 = i;
        double mean = 0.0, sst = 0.0, sg = noise * X0;
        for (size_t i = i0; i < N60; ++i) mean += x[i] / (double)(N60 - i0);
        for (size_t i = i0; i < N60; ++i) sst += (x[i] - mean) * (x[i] - mean);
        double want = sg * sg * (double)(N60 - i0 - 5) / sst;
        print_message("  1 - R^2 %.5g, sigma^2 (n - i0 - 5) / SST %.5g (i0 %zu)\n", 1.0 - r.r2, want, i0);
        gw_assert_near(1.0 - r.r2, want, 0.08, 0.0);
    }
}
static void test_noise_1pct(void **state)
{
    (void)state;
    noisy(0.01, 0.05, 1e-3);
}
static void test_noise_5pct(void **state)
{
    (void)state;
    noisy(0.05, 0.25, 5e-3);
}

/* pure linear decay: b2 ~ 0 with its standard error covering 0 (2 se; the
   Monte Carlo above with b2 = 0: RMS of b2 / se 1.07 over 200 seeds), and
   noise-free b2 below 1e-4 of the scale b1 / (omega x0) */
static void test_linear_decay(void **state)
{
    (void)state;
    static double t[N60], x[N60];
    const osc lin = {HULL.I, HULL.b1, 0.0, HULL.C};
    const double wn = sqrt(HULL.C / HULL.I);
    gw_decay_result r;
    unsigned long long seed;
    make_decay(&lin, X0, 0.0, N60, 0.01, 0.0, 0.0, 0.0, 1, t, x);
    identify_ok(t, x, N60, &r);
    assert_true(fabs(r.quadratic_damping) < 1e-4 * HULL.b1 / (wn * X0));
    gw_assert_near(r.linear_damping, HULL.b1, 1e-5, 0.0);
    for (seed = 21; seed < 24; ++seed) {
        make_decay(&lin, X0, 0.0, N60, 0.01, 0.0, 0.0, 0.01, seed, t, x);
        identify_ok(t, x, N60, &r);
        assert_true(fabs(r.quadratic_damping) <= 2.0 * r.quadratic_damping_se);
        assert_true(r.quadratic_damping_se < 0.1 * HULL.b1 / (wn * X0));
        gw_assert_near(r.linear_damping, HULL.b1, 0.05, 0.0);
    }
}

/* uneven sampling (jitter of +-0.4 dt and a stretch sampled at 20 Hz), a mean
   offset of 0.03 rad, and a messy release (held, then let go with a velocity):
   noise-free recovery to 1e-4 */
static void test_uneven_offset_release(void **state)
{
    (void)state;
    static double t[N60], x[N60], t2[N60], x2[N60];
    gw_decay_result r;
    size_t i, m = 0;
    const double wn = sqrt(HULL.C / HULL.I);
    make_decay(&HULL, X0, 0.0, N60, 0.01, 0.8, 0.03, 0.0, 5, t, x);
    /* keep every 5th sample between 20 s and 40 s */
    for (i = 0; i < N60; ++i)
        if (t[i] < 20.0 || t[i] > 40.0 || i % 5 == 0) t2[m] = t[i], x2[m] = x[i], ++m;
    identify_ok(t2, x2, m, &r);
    gw_assert_near(r.natural_frequency, wn, 1e-6, 0.0);
    gw_assert_near(r.linear_damping, HULL.b1, 1e-4, 0.0);
    gw_assert_near(r.quadratic_damping, HULL.b2, 1e-4, 0.0);
    /* held at x0 for 1 s with the offset, then released with v0 = -0.3 rad/s:
       the first half cycle is not the model's free decay from rest */
    {
        double z[2] = {X0, -0.3}, h = 1e-3, tp = 0.0;
        for (i = 0; i < N60; ++i) {
            t[i] = 0.01 * (double)i;
            if (t[i] <= 1.0) {
                x[i] = X0 + 0.03;
                continue;
            }
            dp45(&HULL, z, tp, t[i] - 1.0, &h);
            tp = t[i] - 1.0;
            x[i] = z[0] + 0.03;
        }
        identify_ok(t, x, N60, &r);
        gw_assert_near(r.natural_frequency, wn, 1e-6, 0.0);
        gw_assert_near(r.linear_damping, HULL.b1, 1e-4, 0.0);
        gw_assert_near(r.quadratic_damping, HULL.b2, 1e-4, 0.0);
    }
}

/* The averaged (Krylov-Bogoliubov) equation da/dt = -(b1/2I) a - (4 b2 w/(3 pi I)) a^2
   has a(t) = al a0 e^{-al t} / (al + ga a0 (1 - e^{-al t})). At small damping
   (zeta ~ 0.005) the peaks of the tight integration follow it to O(zeta),
   and the per-half-cycle decrement follows physics.md's straight line. */
static void test_krylov_bogoliubov(void **state)
{
    (void)state;
    const osc o = {1.0, 0.01, 0.02, 4.0}; /* w = 2, zeta_lin = 0.0025 */
    const double w = 2.0, al = o.b1 / (2.0 * o.I), ga = 4.0 * o.b2 * w / (3.0 * PI * o.I), a0 = 0.3;
    double z[2] = {a0, 0.0}, h = 1e-3, tp = 0.0, prev[3] = {0, 0, 0}, tprev[3] = {0, 0, 0};
    double peaks[64], tpk[64], worst = 0.0, worst_d = 0.0;
    size_t np = 0, i, k;
    peaks[np] = a0, tpk[np++] = 0.0;
    for (i = 1; i <= 200000 && np < 64; ++i) {
        const double tt = 1e-3 * (double)i;
        dp45(&o, z, tp, tt, &h);
        tp = tt;
        prev[0] = prev[1], prev[1] = prev[2], prev[2] = z[0];
        tprev[0] = tprev[1], tprev[1] = tprev[2], tprev[2] = tt;
        if (i >= 3 && fabs(prev[1]) > fabs(prev[0]) && fabs(prev[1]) >= fabs(prev[2])) {
            /* parabola through three samples */
            const double y0 = fabs(prev[0]), y1 = fabs(prev[1]), y2 = fabs(prev[2]);
            const double d = y0 - 2.0 * y1 + y2, u = 0.5 * (y0 - y2) / d;
            peaks[np] = y1 - 0.25 * (y0 - y2) * u;
            tpk[np++] = tprev[1] + u * 1e-3;
        }
    }
    assert_true(np >= 60);
    for (k = 0; k < np; ++k) {
        const double e = exp(-al * tpk[k]);
        const double a = al * a0 * e / (al + ga * a0 * (1.0 - e));
        worst = fmax(worst, fabs(peaks[k] / a - 1.0));
    }
    for (k = 0; k + 1 < np; ++k) {
        const double dl = log(peaks[k] / peaks[k + 1]), ak = 0.5 * (peaks[k] + peaks[k + 1]);
        const double pred = PI * o.b1 / (2.0 * o.I * w) + 4.0 / 3.0 * o.b2 * ak / o.I;
        worst_d = fmax(worst_d, fabs(dl / pred - 1.0));
    }
    print_message("  KB envelope: worst relative error %.2e over %zu peaks; decrement %.2e\n", worst, np, worst_d);
    /* at the peaks the averaged equation's error is second order, zeta_eq^2 ~ 2.5e-5
       (measured 9e-8 envelope, 3.5e-6 decrement) */
    assert_true(worst < 2.5e-5);
    assert_true(worst_d < 2.5e-5);
    /* and it is the averaged equation that is tested: a decay with b2 left out misses by far more */
    {
        const double e = exp(-al * tpk[np - 1]);
        assert_true(fabs(peaks[np - 1] / (a0 * e) - 1.0) > 0.2);
    }
}

/* ---- failures ------------------------------------------------------------------------ */
static void test_failures(void **state)
{
    (void)state;
    static double t[N60], x[N60], xc[N60];
    gw_decay_result r, fill;
    size_t i;
    make_decay(&HULL, X0, 0.0, N60, 0.01, 0.0, 0.0, 0.0, 1, t, x);
    memset(&fill, 0xAB, sizeof fill);
    fill.struct_size = sizeof fill;
    r = fill;
#define UNTOUCHED() assert_memory_equal(&r, &fill, sizeof r)
    gw_assert_status(gw_decay_identify(NULL, x, N60, HULL.C, &r), GW_EINVAL);
    gw_assert_status(gw_decay_identify(t, NULL, N60, HULL.C, &r), GW_EINVAL);
    gw_assert_status(gw_decay_identify(t, x, N60, HULL.C, NULL), GW_EINVAL);
    gw_assert_status(gw_decay_identify(t, x, 15, HULL.C, &r), GW_EINVAL);
    gw_assert_status(gw_decay_identify(t, x, N60, 0.0, &r), GW_EINVAL);
    gw_assert_status(gw_decay_identify(t, x, N60, -1.0, &r), GW_EINVAL);
    gw_assert_status(gw_decay_identify(t, x, N60, NAN, &r), GW_ENONFINITE);
    gw_assert_status(gw_decay_identify(t, x, N60, INFINITY, &r), GW_ENONFINITE);
    UNTOUCHED();
    {
        gw_decay_result z = fill;
        z.struct_size = 0;
        gw_assert_status(gw_decay_identify(t, x, N60, HULL.C, &z), GW_EINVAL);
    }
    t[100] = t[99];
    gw_assert_status(gw_decay_identify(t, x, N60, HULL.C, &r), GW_EINVAL);
    t[100] = t[99] - 0.001;
    gw_assert_status(gw_decay_identify(t, x, N60, HULL.C, &r), GW_EINVAL);
    t[100] = 1.0;
    x[200] = NAN;
    gw_assert_status(gw_decay_identify(t, x, N60, HULL.C, &r), GW_ENONFINITE);
    x[200] = INFINITY;
    gw_assert_status(gw_decay_identify(t, x, N60, HULL.C, &r), GW_ENONFINITE);
    t[300] = -INFINITY;
    gw_assert_status(gw_decay_identify(t, x, N60, HULL.C, &r), GW_ENONFINITE);
    UNTOUCHED();
    make_decay(&HULL, X0, 0.0, N60, 0.01, 0.0, 0.0, 0.0, 1, t, x);
    /* too short: 2.5 s (under two half cycles after the release) */
    gw_assert_status(gw_decay_identify(t, x, 250, HULL.C, &r), GW_ENOCONV);
    /* no decay: an undamped oscillation, with and without noise; a growing one */
    {
        const osc und = {HULL.I, 0.0, 0.0, HULL.C}, grow = {HULL.I, -3.0e3, 0.0, HULL.C};
        make_decay(&und, X0, 0.0, N60, 0.01, 0.0, 0.0, 0.0, 1, t, xc);
        gw_assert_status(gw_decay_identify(t, xc, N60, HULL.C, &r), GW_ENOCONV);
        make_decay(&und, X0, 0.0, N60, 0.01, 0.0, 0.0, 0.01, 3, t, xc);
        gw_assert_status(gw_decay_identify(t, xc, N60, HULL.C, &r), GW_ENOCONV);
        make_decay(&grow, X0, 0.0, N60, 0.01, 0.0, 0.0, 0.0, 1, t, xc);
        gw_assert_status(gw_decay_identify(t, xc, N60, HULL.C, &r), GW_ENOCONV);
        /* pure noise */
        rng_state = 99;
        for (i = 0; i < N60; ++i) xc[i] = grand();
        gw_assert_status(gw_decay_identify(t, xc, N60, HULL.C, &r), GW_ENOCONV);
    }
    /* clipped: a sensor saturating at 60 % of the release amplitude */
    for (i = 0; i < N60; ++i) xc[i] = fmax(fmin(x[i], 0.6 * X0), -0.6 * X0);
    gw_assert_status(gw_decay_identify(t, xc, N60, HULL.C, &r), GW_ENOCONV);
    /* clipped on one side only */
    for (i = 0; i < N60; ++i) xc[i] = fmax(x[i], -0.5 * X0);
    gw_assert_status(gw_decay_identify(t, xc, N60, HULL.C, &r), GW_ENOCONV);
    UNTOUCHED();
    /* any units of x: the identifier works on the series' own scale, so x in
       units 1e300 or 1e-300 times smaller gives b2 scaled by 1e-300 / 1e300
       (b2 has units of 1/x; b1 and omega_n do not change) */
    {
        gw_decay_result big = fill, tiny = fill, one = fill;
        gw_assert_ok(gw_decay_identify(t, x, N60, HULL.C, &one));
        for (i = 0; i < N60; ++i) xc[i] = 1e300 * x[i];
        gw_assert_ok(gw_decay_identify(t, xc, N60, HULL.C, &big));
        for (i = 0; i < N60; ++i) xc[i] = 1e-300 * x[i];
        gw_assert_ok(gw_decay_identify(t, xc, N60, HULL.C, &tiny));
        gw_assert_near(big.linear_damping, one.linear_damping, 1e-9, 0);
        gw_assert_near(tiny.natural_frequency, one.natural_frequency, 1e-12, 0);
        gw_assert_near(big.quadratic_damping * 1e300, one.quadratic_damping, 1e-9, 0);
        gw_assert_near(tiny.quadratic_damping * 1e-300, one.quadratic_damping, 1e-9, 0);
        /* a constant series, and a range beyond double */
        for (i = 0; i < N60; ++i) xc[i] = 0.25;
        gw_assert_status(gw_decay_identify(t, xc, N60, HULL.C, &r), GW_ENOCONV);
        for (i = 0; i < N60; ++i) xc[i] = i < 3500 ? -1.7e308 : 1.7e308; /* x - median overflows */
        gw_assert_status(gw_decay_identify(t, xc, N60, HULL.C, &r), GW_ENONFINITE);
        UNTOUCHED();
    }
    /* but a quantised (16-bit) record is not clipped */
    for (i = 0; i < N60; ++i) xc[i] = round(x[i] / (X0 / 32768.0)) * (X0 / 32768.0);
    r.struct_size = sizeof r;
    gw_assert_ok(gw_decay_identify(t, xc, N60, HULL.C, &r));
    gw_assert_near(r.quadratic_damping, HULL.b2, 0.01, 0.0);
#undef UNTOUCHED
}

/* each allocation failing in turn: GW_ENOMEM, nothing leaked, *out untouched */
static void test_no_memory(void **state)
{
    (void)state;
    static double t[N60], x[N60];
    gw_decay_result r, fill;
    long k;
    make_decay(&HULL, X0, 0.0, N60, 0.01, 0.0, 0.0, 0.0, 1, t, x);
    memset(&fill, 0x77, sizeof fill);
    fill.struct_size = sizeof fill;
    for (k = 1; k <= 3; ++k) {
        r = fill;
        gw_alloc_reset();
        gw_alloc_fail_nth(k);
        gw_assert_status(gw_decay_identify(t, x, N60, HULL.C, &r), GW_ENOMEM);
        gw_alloc_fail_nth(0);
        assert_int_equal(gw_alloc_count() - 1, gw_free_count());
        assert_memory_equal(&r, &fill, sizeof r);
    }
    gw_alloc_reset();
    gw_assert_ok(gw_decay_identify(t, x, N60, HULL.C, &r));
    assert_int_equal(gw_alloc_count(), 3);
    assert_int_equal(gw_free_count(), 3);
}

/* an older (shorter) output layout receives only the fields that fit */
static void test_struct_size(void **state)
{
    (void)state;
    static double t[N60], x[N60];
    gw_decay_result r;
    const size_t small = offsetof(gw_decay_result, inertia);
    make_decay(&HULL, X0, 0.0, N60, 0.01, 0.0, 0.0, 0.0, 1, t, x);
    memset(&r, 0xCD, sizeof r);
    r.struct_size = small;
    gw_assert_ok(gw_decay_identify(t, x, N60, HULL.C, &r));
    assert_int_equal(r.struct_size, small);
    gw_assert_near(r.natural_frequency, 2.0, 1e-6, 0.0);
    {
        unsigned char cd[sizeof r];
        memset(cd, 0xCD, sizeof cd);
        assert_memory_equal((unsigned char *)&r + small, cd, sizeof r - small);
    }
}

/* ---- the CSV reader ------------------------------------------------------------------ */
static const char *write_tmp(const char *name, const char *text, char *path, size_t cap)
{
    FILE *f;
    snprintf(path, cap, "%s/%s", gw_test_tmp_dir(), name);
    f = fopen(path, "wb");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    return path;
}

static void test_csv(void **state)
{
    (void)state;
    char path[1024];
    gw_test_log log;
    gw_timeseries ts = {sizeof ts, 0, NULL, NULL}, keep;
    memset(&log, 0, sizeof log);
    write_tmp("decay_ok.csv", "# a decay test\n t [s] , pitch [rad], extra\n0,0.1,7\n\n0.01, 0.099 ,8\n# mid\n0.03,0.095,9\n",
              path, sizeof path);
    gw_assert_ok(gw_timeseries_load(path, gw_test_log_fn, &log, &ts));
    assert_int_equal(ts.n, 3);
    gw_assert_near(ts.t[2], 0.03, 0, 0);
    gw_assert_near(ts.x[1], 0.099, 0, 0);
    gw_timeseries_free(&ts);
    assert_null(ts.t);
    assert_int_equal(ts.n, 0);
    gw_timeseries_free(NULL);
    keep = ts;
    /* errors: file:line:column, every bad row reported, output untouched */
    write_tmp("decay_bad.csv", "t,x\n0,1\n0.1,abc\n0.2,3,4\n0.15,2\n0.3,nan\n", path, sizeof path);
    gw_assert_status(gw_timeseries_load(path, gw_test_log_fn, &log, &ts), GW_EPARSE);
    assert_memory_equal(&ts, &keep, sizeof ts);
    {
        char want[1100];
        snprintf(want, sizeof want, "%s:3:5: field 2: expected a number", path);
        assert_true(gw_test_log_contains(&log, want));
        snprintf(want, sizeof want, "%s:4:", path);
        assert_true(gw_test_log_contains(&log, want));
        snprintf(want, sizeof want, "%s:5:1: t = 0.15 is not greater than 0.2", path);
        /* line 4 was refused, so the previous accepted t is 0.1 on line 2... */
        assert_false(gw_test_log_contains(&log, want));
        snprintf(want, sizeof want, "%s:6:5: field 2: non-finite", path);
        assert_true(gw_test_log_contains(&log, want));
    }
    memset(&log, 0, sizeof log);
    write_tmp("decay_order.csv", "t,x\n0,1\n0.2,3\n0.15,2\n", path, sizeof path);
    gw_assert_status(gw_timeseries_load(path, gw_test_log_fn, &log, &ts), GW_EPARSE);
    assert_true(gw_test_log_contains(&log, ":4:1: t = 0.15 is not greater than 0.2 on line 3"));
    write_tmp("decay_nohead.csv", "0,1\n0.2,3\n", path, sizeof path);
    gw_assert_status(gw_timeseries_load(path, gw_test_log_fn, &log, &ts), GW_EPARSE);
    assert_true(gw_test_log_contains(&log, ":1:1: expected a header row"));
    write_tmp("decay_one.csv", "t\n0\n", path, sizeof path);
    gw_assert_status(gw_timeseries_load(path, NULL, NULL, &ts), GW_EPARSE);
    write_tmp("decay_empty.csv", "# nothing\n", path, sizeof path);
    gw_assert_status(gw_timeseries_load(path, NULL, NULL, &ts), GW_EPARSE);
    gw_assert_status(gw_timeseries_load("/nonexistent/decay.csv", gw_test_log_fn, &log, &ts), GW_EIO);
    assert_true(gw_test_log_contains(&log, "/nonexistent/decay.csv: cannot open"));
    gw_assert_status(gw_timeseries_load(NULL, NULL, NULL, &ts), GW_EINVAL);
    gw_assert_status(gw_timeseries_load(path, NULL, NULL, NULL), GW_EINVAL);
    ts.struct_size = 0;
    gw_assert_status(gw_timeseries_load(path, NULL, NULL, &ts), GW_EINVAL);
    assert_memory_equal(&ts.n, &keep.n, sizeof ts.n);
    /* allocation failure: ENOMEM, nothing leaks */
    ts.struct_size = sizeof ts;
    write_tmp("decay_ok2.csv", "t,x\n0,1\n0.1,2\n", path, sizeof path);
    gw_alloc_reset();
    gw_alloc_fail_nth(2);
    gw_assert_status(gw_timeseries_load(path, NULL, NULL, &ts), GW_ENOMEM);
    gw_alloc_fail_nth(0);
    assert_int_equal(gw_alloc_count() - 1, gw_free_count());
}

/* hostile files: random bytes, random printable CSV-ish text, a header of 100
   columns, a line of 100000 digits: a status, never a crash or a leak */
static void test_csv_hostile(void **state)
{
    (void)state;
    static char buf[200001];
    char path[1024];
    int k;
    rng_state = 4242;
    snprintf(path, sizeof path, "%s/decay_hostile.csv", gw_test_tmp_dir());
    for (k = 0; k < 300; ++k) {
        const size_t len = (size_t)(urand() * 2000.0);
        static const char alpha[] = "0123456789.,-+eE \t#\nnaif,t,x,\r";
        size_t i;
        FILE *f;
        gw_timeseries ts = {sizeof ts, 0, NULL, NULL};
        gw_status st;
        if (k < 40) {
            for (i = 0; i < len; ++i) buf[i] = (char)(urand() * 256.0);
        } else {
            memcpy(buf, "t,x\n", 4);
            for (i = 4; i < len; ++i) buf[i] = alpha[(size_t)(urand() * (sizeof alpha - 1))];
        }
        f = fopen(path, "wb");
        assert_non_null(f);
        fwrite(buf, 1, len, f);
        fclose(f);
        gw_alloc_reset();
        st = gw_timeseries_load(path, NULL, NULL, &ts);
        assert_true(st == GW_OK || st == GW_EPARSE);
        if (st == GW_OK) {
            assert_true(ts.n >= 2);
            for (i = 1; i < ts.n; ++i) assert_true(ts.t[i] > ts.t[i - 1]);
            gw_timeseries_free(&ts);
        }
        assert_int_equal(gw_alloc_count(), gw_free_count());
    }
    {
        FILE *f = fopen(path, "wb");
        gw_timeseries ts = {sizeof ts, 0, NULL, NULL};
        int c;
        assert_non_null(f);
        for (c = 0; c < 100; ++c) fprintf(f, "%sc%d", c ? "," : "", c);
        fputs("\n", f);
        for (c = 0; c < 100000; ++c) fputc('1', f);
        fputs(",2\n", f);
        fclose(f);
        gw_assert_status(gw_timeseries_load(path, NULL, NULL, &ts), GW_EPARSE);
    }
    (void)buf;
}

/* a file round trip into the identifier */
static void test_csv_identify(void **state)
{
    (void)state;
    static double t[N60], x[N60];
    char path[1024];
    FILE *f;
    size_t i;
    gw_timeseries ts = {sizeof ts, 0, NULL, NULL};
    gw_decay_result r;
    make_decay(&HULL, X0, 0.0, N60, 0.01, 0.0, 0.0, 0.0, 1, t, x);
    snprintf(path, sizeof path, "%s/decay_series.csv", gw_test_tmp_dir());
    f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "t,x\n");
    for (i = 0; i < N60; ++i) fprintf(f, "%.17g,%.17g\n", t[i], x[i]);
    fclose(f);
    gw_assert_ok(gw_timeseries_load(path, NULL, NULL, &ts));
    assert_int_equal(ts.n, N60);
    identify_ok(ts.t, ts.x, ts.n, &r);
    gw_assert_near(r.quadratic_damping, HULL.b2, 1e-4, 0.0);
    gw_timeseries_free(&ts);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_noise_free),
        cmocka_unit_test(test_noise_1pct),
        cmocka_unit_test(test_noise_5pct),
        cmocka_unit_test(test_linear_decay),
        cmocka_unit_test(test_uneven_offset_release),
        cmocka_unit_test(test_krylov_bogoliubov),
        cmocka_unit_test(test_failures),
        cmocka_unit_test(test_struct_size),
        cmocka_unit_test(test_no_memory),
        cmocka_unit_test(test_csv),
        cmocka_unit_test(test_csv_hostile),
        cmocka_unit_test(test_csv_identify),
    };
    return gw_run_tests(tests);
}
