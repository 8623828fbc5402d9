/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gw_radfit_causality, the Kramers-Kronig residual of frequency-domain data:
 * (1) a causal kernel (gw_radfit_from_tf of the passive fourth-order K(s) of
 *     the paper's Eq. 19, sampled by gw_radfit_eval): the residual is small
 *     and falls as h^2 with the grid step h (B piecewise linear: O(h^2)
 *     interpolation error, and the principal value of it is O(h^2) at the
 *     nodes); A_inf is recovered;
 * (2) the same data with a Gaussian bump added to B only: the residual is
 *     the bump's missing added mass, known in closed form through Dawson's
 *     function, with its largest value 0.61 x the bump height at 0.92
 *     bump widths from the bump's centre;
 * (3) the shared Capytaine ellipsoid through the library's reader: heave's
 *     A, B are not a causal pair (5.6 % of max|K_33| at 4.47 rad/s), surge's
 *     are (< 1 %); cross-checked against an independent evaluation in the
 *     way of the numpy check of docs/radfit.md (trapezoid on 2e5 points, B
 *     zero beyond the band, the top 5 % left out);
 * (4) argument errors, failing calls leaving the outputs unchanged.
 */
#include "gw_test.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <gyrowec/gyrowec.h>

/* Eq. 19 (descending powers): stable, passive */
static const double eq19_num[4] = {6.3731e04, 1.4265e05, 9.8207e04, 0.0};
static const double eq19_den[5] = {1.0, 8.1557, 26.2967, 51.6648, 34.5994};
static const double eq19_ainf = 4453.64;

#define PI 3.14159265358979323846

typedef struct grid {
    size_t n;
    double *w, *a, *b;
} grid;

/* w_i = i h, i = 1..n, A and B of the model */
static grid sample(const gw_radfit *f, double h, size_t n)
{
    grid g = {n, malloc(n * sizeof(double)), malloc(n * sizeof(double)), malloc(n * sizeof(double))};
    assert_non_null(g.w);
    assert_non_null(g.a);
    assert_non_null(g.b);
    for (size_t i = 0; i < n; ++i) {
        g.w[i] = h * (double)(i + 1);
        gw_assert_ok(gw_radfit_eval(f, g.w[i], &g.a[i], &g.b[i]));
    }
    return g;
}

static void grid_free(grid *g)
{
    free(g->w), free(g->a), free(g->b);
}

static gw_hydro *hydro_of(const grid *g)
{
    gw_hydro *h = NULL;
    gw_assert_ok(gw_hydro_create(g->n, g->w, g->a, g->b, &h));
    return h;
}

static gw_radfit *eq19(void)
{
    gw_radfit *f = NULL;
    gw_assert_ok(gw_radfit_from_tf(4, eq19_num, eq19_den, eq19_ainf, &f));
    gw_radfit_quality q = {.struct_size = sizeof q};
    gw_assert_ok(gw_radfit_get_quality(f, &q));
    assert_true(q.max_pole_real < 0.0);
    assert_true(q.passivity_margin >= 0.0); /* causal and passive: the premise of the test */
    return f;
}

/* (1) causal data: small residual, falling as h^2 */
static void test_causal_convergence(void **state)
{
    (void)state;
    gw_radfit *f = eq19();
    const double top = 40.0; /* rad/s, 10x the largest pole modulus */
    double hs[4] = {0.1, 0.05, 0.025, 0.0125}, res[4], rms[4];
    for (int k = 0; k < 4; ++k) {
        size_t n = (size_t)lround(top / hs[k]);
        grid g = sample(f, hs[k], n);
        gw_hydro *h = hydro_of(&g);
        gw_radfit_causality_report r = {.struct_size = sizeof r};
        double *e = malloc(n * sizeof(double));
        assert_non_null(e);
        /* the residual on the band where K lives (0..10 rad/s); the integral uses all data */
        gw_assert_ok(gw_radfit_causality(h, 0.0, 10.0, &r, n, e));
        res[k] = r.residual_max;
        rms[k] = r.residual_rms;
        print_message("  h %.4g rad/s (%zu points): max %.3e at %.3g rad/s, rms %.3e, A_inf %.6g "
                      "(true %.6g), c1 %.3g, scale %.5g\n",
                      hs[k], n, r.residual_max, r.omega_at_max, r.residual_rms, r.a_inf, eq19_ainf,
                      r.tail_c1, r.scale);
        assert_int_equal(r.points, (size_t)lround(10.0 / hs[k]));
        gw_assert_near(r.omega_min, hs[k], 1e-12, 0);
        gw_assert_near(r.omega_max, 10.0, 1e-9, 0);
        gw_assert_near(r.tail_b, g.b[n - 1], 0, 0);
        /* the per-point residual is the reported one: its max, its rms over
           the band's points (radfit.h: sqrt(mean e^2) / scale) and the
           scale max |B + jw (A - a_inf)| on the band */
        double emax = 0.0, e2 = 0.0, kmax = 0.0;
        size_t nb = 0;
        for (size_t i = 0; i < n; ++i) {
            if (g.w[i] > 10.0 + 1e-9) {
                assert_true(isnan(e[i]));
                continue;
            }
            emax = fmax(emax, fabs(e[i]));
            e2 += e[i] * e[i];
            nb++;
            kmax = fmax(kmax, hypot(g.b[i], g.w[i] * (g.a[i] - r.a_inf)));
        }
        assert_int_equal(nb, r.points);
        gw_assert_near(emax, r.residual_max * r.scale, 1e-12, 0);
        gw_assert_near(r.scale, kmax, 1e-12, 0);
        gw_assert_near(r.residual_rms, sqrt(e2 / (double)nb) / r.scale, 1e-10, 0);
        /* A_inf within 0.1 % already at the coarsest grid */
        gw_assert_near(r.a_inf, eq19_ainf, 1e-3, 0);
        if (k == 3) {
            assert_true(r.residual_max < 1e-4);
            gw_assert_near(r.a_inf, eq19_ainf, 2e-5, 0);
        }
        free(e);
        gw_hydro_free(h);
        grid_free(&g);
    }
    /* observed order: 2 (B's interpolation error) */
    for (int k = 0; k + 1 < 4; ++k) {
        double p = log2(res[k] / res[k + 1]), q = log2(rms[k] / rms[k + 1]);
        print_message("  order %.4g -> %.4g: max %.3f, rms %.3f\n", hs[k], hs[k + 1], p, q);
        assert_true(p > 1.8 && p < 2.2);
        assert_true(q > 1.8 && q < 2.2);
    }
    gw_radfit_free(f);
}

/* the stated tail handling: data cut at Omega. The assumed tail
   B(Omega) (Omega/v)^2 differs from Eq. 19's c/v^2 + d/v^4 + ... by
   d (Omega^2 - v^2) / (Omega^2 v^4): zero at Omega but with a slope, so the
   error concentrates at the top of the band, where it is
   w (2/pi) d / (3 Omega^5) ~ Omega^-4 of A; a band ending below the top
   leaves most of it out */
static void test_truncated_tail(void **state)
{
    (void)state;
    gw_radfit *f = eq19();
    const double h = 0.0125, tops[3] = {5.0, 10.0, 20.0};
    double full[3], cut[3];
    for (int k = 0; k < 3; ++k) {
        size_t n = (size_t)lround(tops[k] / h);
        grid g = sample(f, h, n);
        gw_hydro *hy = hydro_of(&g);
        gw_radfit_causality_report r = {.struct_size = sizeof r}, rc = {.struct_size = sizeof rc};
        gw_assert_ok(gw_radfit_causality(hy, 0.0, 0.0, &r, 0, NULL));
        gw_assert_ok(gw_radfit_causality(hy, 0.0, 0.8 * tops[k], &rc, 0, NULL));
        full[k] = r.residual_max;
        cut[k] = rc.residual_max;
        print_message("  data to %.3g rad/s: max %.3e at %.4g rad/s (A_inf %.6g); band to 0.8 of "
                      "it: max %.3e at %.4g\n",
                      tops[k], r.residual_max, r.omega_at_max, r.a_inf, rc.residual_max,
                      rc.omega_at_max);
        /* the top point is the worst, and a band below it is better by 5x or more */
        gw_assert_near(r.omega_at_max, g.w[n - 1], 1e-12, 0);
        assert_true(cut[k] < 0.2 * full[k]);
        gw_hydro_free(hy);
        grid_free(&g);
    }
    /* 1.3 % with the data ending near the dynamics (|p| up to 3.3 rad/s), then
       falling towards Omega^-4 */
    assert_true(full[0] > 0.01 && full[0] < 0.016);
    double p1 = log2(full[0] / full[1]), p2 = log2(full[1] / full[2]);
    print_message("  observed order in Omega: %.2f, %.2f\n", p1, p2);
    assert_true(p1 > 2.8 && p1 < 4.5);
    assert_true(p2 > 3.2 && p2 < 4.5);
    gw_radfit_free(f);
}

/* Dawson's function D(x) = exp(-x^2) int_0^x exp(t^2) dt: Simpson for
   |x| < 10 (the integrand is <= 1), the asymptotic series beyond */
static double dawson(double x)
{
    double ax = fabs(x), s;
    if (ax < 10.0) {
        const int m = 4000;
        double hh = ax / m, acc = 0.0;
        for (int i = 0; i <= m; ++i) {
            double t = i * hh, c = (i == 0 || i == m) ? 1.0 : (i % 2 ? 4.0 : 2.0);
            acc += c * exp(t * t - ax * ax);
        }
        s = acc * hh / 3.0;
    } else {
        double y = 1.0 / (ax * ax);
        s = 0.5 / ax * (1.0 + y * (0.5 + y * (0.75 + y * (1.875 + y * 6.5625))));
    }
    return x < 0 ? -s : s;
}

/* (2) a bump on B only: detected where and as large as it must be */
static void test_bump(void **state)
{
    (void)state;
    gw_radfit *f = eq19();
    const double h = 0.0125, top = 40.0, wb = 2.0, sig = 0.15;
    size_t n = (size_t)lround(top / h);
    grid g = sample(f, h, n);
    gw_hydro *h0 = hydro_of(&g);
    gw_radfit_causality_report r0 = {.struct_size = sizeof r0};
    gw_assert_ok(gw_radfit_causality(h0, 0.0, 10.0, &r0, 0, NULL));
    double beta = 0.05 * r0.scale; /* 5 % of max|K| */
    for (size_t i = 0; i < n; ++i)
        g.b[i] += beta * exp(-pow((g.w[i] - wb) / sig, 2));
    gw_hydro *h1 = hydro_of(&g);
    gw_radfit_causality_report r = {.struct_size = sizeof r};
    double *e = malloc(n * sizeof(double)), *x = malloc(n * sizeof(double));
    assert_non_null(e);
    assert_non_null(x);
    gw_assert_ok(gw_radfit_causality(h1, 0.0, 10.0, &r, n, e));

    /* expected: e = -w (dA - c0' - c1' w^2), dA = (2/pi) PV int g / (v^2 - w^2) dv
       = -(2 beta / (sqrt(pi) w)) [D((w - wb)/sig) + D((w + wb)/sig)], less its
       least-squares part in 1, w^2 on the band (the tail fit absorbs that) */
    size_t m = r.points;
    double s00 = 0, s01 = 0, s11 = 0, t0 = 0, t1 = 0;
    for (size_t i = 0; i < m; ++i) {
        double w = g.w[i];
        x[i] = -2.0 * beta / (sqrt(PI) * w) * (dawson((w - wb) / sig) + dawson((w + wb) / sig));
        double q = w * w;
        s00 += 1, s01 += q, s11 += q * q, t0 += x[i], t1 += q * x[i];
    }
    double det = s00 * s11 - s01 * s01;
    double c0 = (s11 * t0 - s01 * t1) / det, c1 = (s00 * t1 - s01 * t0) / det;
    double xmax = 0, wx = 0, dev = 0;
    for (size_t i = 0; i < m; ++i) {
        double w = g.w[i], ex = -w * (x[i] - c0 - c1 * w * w);
        if (fabs(ex) > xmax)
            xmax = fabs(ex), wx = w;
        dev = fmax(dev, fabs(e[i] - ex));
    }
    print_message("  bump %.4g (5 %% of max|K|) at %.3g rad/s, width %.3g: residual max %.4g at "
                  "%.4g rad/s (%.3f %% of max|K|); expected %.4g at %.4g; worst deviation from "
                  "the expected curve %.3g (%.3f %% of the bump); causal data alone %.3g %%\n",
                  beta, wb, sig, r.residual_max * r.scale, r.omega_at_max, 100 * r.residual_max,
                  xmax, wx, dev, 100 * dev / beta, 100 * r0.residual_max);
    /* the closed form: the near term (2/sqrt(pi)) D peaks at 0.6105 beta at 0.924 sig
       from the centre; the far term D((w + wb)/sig) ~ sig / (2 (w + wb)) and the tail
       fit's share add a few hundredths */
    assert_true(xmax > 0.61 * beta && xmax < 0.70 * beta);
    assert_true(fabs(fabs(wx - wb) - 0.924 * sig) < 0.1 * sig);
    /* the function finds it: where, how large, and the whole curve */
    assert_true(fabs(r.omega_at_max - wx) <= 1.01 * h);
    gw_assert_near(r.residual_max * r.scale, xmax, 0.01, 0);
    assert_true(dev < 0.005 * beta);
    free(e);
    free(x);
    gw_hydro_free(h0);
    gw_hydro_free(h1);
    grid_free(&g);
    gw_radfit_free(f);
}

/* the numpy check's method (docs/radfit.md), written independently: B
   linear between the points on 2e5 + 1 points of [w_0, w_N], the pole
   subtracted, trapezoid, the analytic PV of the subtracted constant on
   [w_0, w_N] (no tail), c0 + c1 w^2 by least squares on w < 0.95 w_N,
   max|K| with A_inf = A(w_N) */
static void numpy_way(size_t n, const double *w, const double *A, const double *B, double *rmax,
                      double *wmax)
{
    const size_t nf = 200001;
    double *vf = malloc(nf * sizeof(double)), *bf = malloc(nf * sizeof(double));
    double *d = malloc(n * sizeof(double));
    assert_non_null(vf);
    assert_non_null(bf);
    assert_non_null(d);
    double a = w[0], bb = w[n - 1], dv = (bb - a) / (double)(nf - 1);
    size_t j = 0;
    for (size_t k = 0; k < nf; ++k) {
        double v = k + 1 == nf ? bb : a + dv * (double)k;
        while (j + 2 < n && w[j + 1] < v)
            j++;
        vf[k] = v;
        bf[k] = B[j] + (B[j + 1] - B[j]) * (v - w[j]) / (w[j + 1] - w[j]);
    }
    size_t m = 0;
    double s00 = 0, s01 = 0, s11 = 0, t0 = 0, t1 = 0;
    for (size_t i = 1; i + 1 < n; ++i) {
        if (!(w[i] < 0.95 * bb))
            continue;
        double wi = w[i], acc = 0.0, prev = 0.0;
        for (size_t k = 0; k < nf; ++k) {
            double den = vf[k] * vf[k] - wi * wi;
            double fk = fabs(den) > 1e-12 ? (bf[k] - B[i]) / den : 0.0;
            if (k > 0)
                acc += 0.5 * (fk + prev) * (vf[k] - vf[k - 1]);
            prev = fk;
        }
        acc += B[i] / (2 * wi) * log(fabs((bb - wi) * (a + wi) / ((bb + wi) * (a - wi))));
        d[i] = A[i] - 2.0 / PI * acc;
        double q = wi * wi;
        s00 += 1, s01 += q, s11 += q * q, t0 += d[i], t1 += q * d[i];
        m++;
    }
    double det = s00 * s11 - s01 * s01;
    double c0 = (s11 * t0 - s01 * t1) / det, c1 = (s00 * t1 - s01 * t0) / det;
    double sc = 0, em = 0;
    for (size_t i = 0; i < n; ++i)
        sc = fmax(sc, hypot(B[i], w[i] * (A[i] - A[n - 1])));
    for (size_t i = 1; i + 1 < n; ++i) {
        if (!(w[i] < 0.95 * bb))
            continue;
        double e = fabs(w[i] * (d[i] - c0 - c1 * w[i] * w[i]));
        if (e > em)
            em = e, *wmax = w[i];
    }
    *rmax = em / sc;
    assert_true(m > 100);
    free(vf), free(bf), free(d);
}

/* (3) the shared Capytaine ellipsoid */
static void test_ellipsoid(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    char path[4096];
    assert_non_null(gw_test_data_path(path, sizeof path,
                                      "hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc"));
    gw_bem *b = NULL;
    gw_status st = gw_bem_load(path, NULL, &b);
    if (st == GW_EUNSUP) {
        /* a build without NetCDF reads no Capytaine .nc */
        print_message("[  SKIP    ] built without NetCDF: the Capytaine .nc is not readable: %s\n", __func__);
        skip();
    }
    gw_assert_ok(st);
    /* measured (docs/radfit.md, "Causality of the data"): max, at, rms [%] */
    static const struct {
        int dof;
        double lo, hi, wlo, whi;
    } want[] = {
        {1, 0.0, 1.2, 4.8, 5.1},   /* surge: 0.96 % at 4.95 */
        {3, 5.4, 5.9, 4.4, 4.6},   /* heave: 5.62 % at 4.47 */
        {5, 2.0, 2.5, 4.7, 4.9},   /* pitch: 2.23 % at 4.80 */
    };
    for (size_t c = 0; c < sizeof want / sizeof want[0]; ++c) {
        int d = want[c].dof;
        gw_hydro *h = NULL;
        gw_assert_ok(gw_bem_pair(b, 0, d, d, NAN, &h));
        gw_radfit_causality_report r = {.struct_size = sizeof r};
        gw_assert_ok(gw_radfit_causality(h, 0.0, 0.0, &r, 0, NULL));
        print_message("  (%d,%d): max %.3f %% of max|K| (%.5g) at %.3f rad/s, rms %.3f %%, A_inf "
                      "%.6g, c1 %.4g, %zu points %.3g..%.3g rad/s\n",
                      d, d, 100 * r.residual_max, r.scale, r.omega_at_max, 100 * r.residual_rms,
                      r.a_inf, r.tail_c1, r.points, r.omega_min, r.omega_max);
        assert_true(100 * r.residual_max > want[c].lo && 100 * r.residual_max < want[c].hi);
        assert_true(r.omega_at_max > want[c].wlo && r.omega_at_max < want[c].whi);
        if (d == 1)
            assert_true(r.residual_max < 0.02);
        if (d == 3)
            assert_true(r.residual_max > 0.04);
        if (d != 1) {
            /* the independent evaluation agrees where the worst point is
               inside the band (surge's numpy figure, 2.7 % at 8.76 rad/s, is
               the edge of a B cut to zero at 9.24 rad/s, which the tail here
               removes: not compared) */
            size_t n = gw_hydro_size(h);
            double *w = malloc(n * sizeof(double)), *A = malloc(n * sizeof(double)),
                   *B = malloc(n * sizeof(double));
            assert_non_null(w);
            assert_non_null(A);
            assert_non_null(B);
            for (size_t i = 0; i < n; ++i)
                gw_assert_ok(gw_hydro_get(h, i, &w[i], &A[i], &B[i]));
            double rm = 0, wm = 0;
            numpy_way(n, w, A, B, &rm, &wm);
            print_message("        numpy's way: %.3f %% at %.3f rad/s\n", 100 * rm, wm);
            assert_true(fabs(rm - r.residual_max) < 0.003);
            assert_true(fabs(wm - r.omega_at_max) < 0.1);
            free(w), free(A), free(B);
        }
        gw_hydro_free(h);
    }
    gw_bem_free(b);
}

/* (4) argument errors; a failing call leaves the outputs as they were */
static void test_errors(void **state)
{
    (void)state;
    gw_radfit *f = eq19();
    grid g = sample(f, 0.1, 100);
    gw_hydro *h = hydro_of(&g);
    gw_radfit_causality_report r, r0;
    memset(&r, 0x5a, sizeof r);
    r.struct_size = sizeof r;
    r0 = r;
    double e[100], e0[100];
    for (int i = 0; i < 100; ++i)
        e[i] = e0[i] = 1234.5;
#define UNCHANGED()                                                \
    do {                                                           \
        assert_memory_equal(&r, &r0, sizeof r);                    \
        assert_memory_equal(e, e0, sizeof e);                      \
    } while (0)
    gw_assert_status(gw_radfit_causality(NULL, 0, 0, &r, 100, e), GW_EINVAL);
    UNCHANGED();
    gw_assert_status(gw_radfit_causality(h, 0, 0, NULL, 100, e), GW_EINVAL);
    UNCHANGED();
    gw_radfit_causality_report rz;
    memset(&rz, 0x5a, sizeof rz);
    rz.struct_size = 0;
    gw_assert_status(gw_radfit_causality(h, 0, 0, &rz, 100, e), GW_EINVAL);
    UNCHANGED();
    gw_assert_status(gw_radfit_causality(h, NAN, 0, &r, 100, e), GW_ENONFINITE);
    gw_assert_status(gw_radfit_causality(h, 0, INFINITY, &r, 100, e), GW_ENONFINITE);
    gw_assert_status(gw_radfit_causality(h, -1.0, 0, &r, 100, e), GW_EINVAL);
    gw_assert_status(gw_radfit_causality(h, 0, -1.0, &r, 100, e), GW_EINVAL);
    gw_assert_status(gw_radfit_causality(h, 5.0, 5.0, &r, 100, e), GW_EINVAL);
    gw_assert_status(gw_radfit_causality(h, 5.0, 4.0, &r, 100, e), GW_EINVAL);
    UNCHANGED();
    /* residual of the wrong size */
    gw_assert_status(gw_radfit_causality(h, 0, 0, &r, 99, e), GW_ESIZE);
    gw_assert_status(gw_radfit_causality(h, 0, 0, &r, 0, e), GW_ESIZE);
    UNCHANGED();
    /* too few points in the band: 3 (0.95..1.25 holds 1.0, 1.1, 1.2), none above the data */
    gw_assert_status(gw_radfit_causality(h, 0.95, 1.25, &r, 100, e), GW_ESIZE);
    gw_assert_status(gw_radfit_causality(h, 20.0, 0, &r, 100, e), GW_ESIZE);
    UNCHANGED();
    /* 4 points are enough */
    gw_assert_ok(gw_radfit_causality(h, 0.95, 1.35, &r0, 0, NULL));
    assert_int_equal(r0.points, 4);
    r = r0;
    /* no radiation at all: K = 0 on the band */
    {
        double w[6] = {1, 2, 3, 4, 5, 6}, a[6] = {7, 7, 7, 7, 7, 7}, z[6] = {0};
        gw_hydro *hz = NULL;
        gw_assert_ok(gw_hydro_create(6, w, a, z, &hz));
        gw_assert_status(gw_radfit_causality(hz, 0, 0, &r, 0, NULL), GW_ESING);
        UNCHANGED();
        gw_hydro_free(hz);
    }
    /* out of memory */
    gw_alloc_set_fail(1);
    gw_status st = gw_radfit_causality(h, 0, 0, &r, 100, e);
    gw_alloc_set_fail(0);
    gw_assert_status(st, GW_ENOMEM);
    UNCHANGED();
    /* an older, smaller report: only the fields that fit are written */
    gw_radfit_causality_report rs;
    memset(&rs, 0x5a, sizeof rs);
    rs.struct_size = offsetof(gw_radfit_causality_report, omega_at_max);
    gw_radfit_causality_report rs0 = rs;
    gw_assert_ok(gw_radfit_causality(h, 0, 0, &rs, 0, NULL));
    assert_true(isfinite(rs.residual_max) && rs.residual_max >= 0.0);
    assert_memory_equal((const char *)&rs + offsetof(gw_radfit_causality_report, omega_at_max),
                        (const char *)&rs0 + offsetof(gw_radfit_causality_report, omega_at_max),
                        sizeof rs - offsetof(gw_radfit_causality_report, omega_at_max));
    assert_int_equal(rs.struct_size, offsetof(gw_radfit_causality_report, omega_at_max));
#undef UNCHANGED
    gw_hydro_free(h);
    grid_free(&g);
    gw_radfit_free(f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_causal_convergence),
        cmocka_unit_test(test_truncated_tail),
        cmocka_unit_test(test_bump),
        cmocka_unit_test(test_ellipsoid),
        cmocka_unit_test(test_errors),
    };
    return gw_run_tests(tests);
}
