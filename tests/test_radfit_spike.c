/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The bad-point rule's spike test (lib/radfit/badpoints.c, reached by the
 * SISO fit and by every pair of the MIMO fit) against a genuine, lightly
 * damped resonance. The kernel is passive by construction,
 * K(s) = a0 s / (s^2 + 2 z0 w0 s + w0^2) + a1 s / (s^2 + 2 z1 w1 s + w1^2),
 * a broad mode (z0 = 0.4) plus a sharp one (z1 = 0.01, 0.02, 0.05),
 * sampled uniformly (a BEM-like grid) so that 1-3 samples fall within the
 * sharp mode's half-power band [w1 - z1 w1, w1 + z1 w1]:
 * - every point is kept (the rule before v0.3 dropped the peak and the
 *   samples beside it as spikes: 4 points in each case), and
 *   gw_radfit_identify recovers the four poles and their residues to 1e-6
 *   relative from all of them;
 * - one sample perturbed (in B, in A, or in both) at the peak or beside it
 *   by 20 % of the range is dropped, and only it: the peak's other samples
 *   stay (the rule before v0.3 dropped them too); on the smooth part (at
 *   4 rad/s) by 7 %;
 * - a large spike on the smooth part (at 4 and at 5 rad/s; 2, 5 and 20
 *   times the 5 % threshold of the unperturbed range, in B, in A, or in
 *   both) is dropped, and only it: the samples beside it, whose plain
 *   cubics pass through it (2/3 of it beside it, 1/6 two samples away),
 *   are re-tested with cubics that leave it out (the rule until
 *   2026-12-24 dropped them too from 1.5 x the threshold: 3 points at 2x
 *   and 5x, 5 at 20x);
 * - an unresolved resonance (half-power band 0.3 spacings: from its
 *   samples alone indistinguishable from a solver's irregular frequency)
 *   still has its peak dropped, which is the rule's stated limit;
 * - a resolved dip (a negative-residue term, the shape of NEMOH's irregular
 *   frequency in B) is dropped on a diagonal pair (passive: no such peak)
 *   and kept on a coupling.
 */
#include "gw_test.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gyrowec/radfit.h>
#include "radfit/radfit_internal.h"

#define NMAX 400
#define AINF 5.0e4

typedef struct reso {
    double a1, z1, w1, dw; /* the sharp mode and the grid spacing */
    size_t n;
    double w[NMAX], A[NMAX], B[NMAX];
} reso;

static const double a0 = 1.0e5, z0 = 0.4, w0 = 0.8, a1_peak = 2.0e4;

static double complex kmode(double a, double z, double wn, double complex s)
{
    return a * s / (s * s + 2.0 * z * wn * s + wn * wn);
}

static double complex ktrue(const reso *r, double w)
{
    return kmode(a0, z0, w0, I * w) + kmode(r->a1, r->z1, r->w1, I * w);
}

/* the grid dw, 2 dw, ... up to 6 rad/s, with the resonance 0.3 spacings
   past a sample (not on one) */
static void reso_make(reso *r, double z1, double w1, double dw)
{
    memset(r, 0, sizeof *r);
    r->a1 = a1_peak;
    r->z1 = z1;
    r->dw = dw;
    r->w1 = (floor(w1 / dw) + 0.3) * dw;
    for (size_t q = 0; q < NMAX && (double)(q + 1) * dw <= 6.0; ++q) {
        double w = (double)(q + 1) * dw;
        double complex k = ktrue(r, w);
        r->w[q] = w;
        r->B[q] = creal(k);
        r->A[q] = AINF + cimag(k) / w;
        r->n = q + 1;
    }
    assert_true(r->n >= 100);
}

/* samples within the half-power band of the sharp mode */
static int in_band(const reso *r)
{
    int c = 0;
    for (size_t q = 0; q < r->n; ++q)
        c += fabs(r->w[q] - r->w1) <= r->z1 * r->w1;
    return c;
}

static size_t nearest(const reso *r, double w)
{
    size_t b = 0;
    for (size_t q = 1; q < r->n; ++q)
        if (fabs(r->w[q] - w) < fabs(r->w[b] - w))
            b = q;
    return b;
}

/* the rule on the data (a diagonal pair unless offdiag): keep[] and the
   count dropped */
static size_t bad_points_of(const reso *r, int offdiag, unsigned char *keep, gw_test_log *lg)
{
    double tmp[3 * NMAX + 16];
    gw_radfit_params p;
    gw_assert_ok(gw_radfit_params_init(&p));
    memset(lg, 0, sizeof *lg);
    GW_TEST_LOG_INTO(p, *lg);
    memset(keep, 1, r->n);
    return gwi_radfit_bad_points(&p, offdiag, r->n, r->w, r->A, r->B, keep, tmp);
}

static size_t bad_points(const reso *r, unsigned char *keep, gw_test_log *lg)
{
    return bad_points_of(r, 0, keep, lg);
}

static const double cases[3][3] = {
    /* z1, w1 [rad/s], dw [rad/s]: half-power band 2 z1 w1 = 1.6, 2.0, 2.4 dw */
    {0.01, 2.0, 0.025},
    {0.02, 1.5, 0.03},
    {0.05, 1.2, 0.05},
};

/* residue of K at pole p: a p / (p - conj p) for the mode it belongs to */
static double complex true_res(const reso *r, double complex p)
{
    const double a[2] = {a0, r->a1}, z[2] = {z0, r->z1}, wn[2] = {w0, r->w1};
    for (int m = 0; m < 2; ++m) {
        double complex pm = -z[m] * wn[m] + I * wn[m] * sqrt(1.0 - z[m] * z[m]);
        if (cabs(p - pm) < 1e-3 * wn[m] || cabs(p - conj(pm)) < 1e-3 * wn[m])
            return a[m] * p / (p - conj(p));
    }
    return NAN;
}

static void test_resonance_kept(void **state)
{
    (void)state;
    for (int c = 0; c < 3; ++c) {
        reso *r = malloc(sizeof *r);
        assert_non_null(r);
        reso_make(r, cases[c][0], cases[c][1], cases[c][2]);
        int nb = in_band(r);
        unsigned char keep[NMAX];
        gw_test_log lg;
        size_t dr = bad_points(r, keep, &lg);
        print_message("  z1 = %.2f, w1 = %.4f, dw = %.3f: %d samples in the half-power band, "
                      "%zu dropped\n%s", r->z1, r->w1, r->dw, nb, dr, lg.text);
        assert_true(nb >= 1 && nb <= 3);
        assert_int_equal(dr, 0);
        /* the fit sees every point and finds the true poles and residues */
        gw_hydro *h = NULL;
        gw_assert_ok(gw_hydro_create(r->n, r->w, r->A, r->B, &h));
        gw_assert_ok(gw_hydro_set_ainf(h, AINF));
        gw_radfit_params p;
        gw_assert_ok(gw_radfit_params_init(&p));
        p.r2_min = 1.0 - 1e-10;
        p.ainf_mode = GW_AINF_KNOWN;
        gw_radfit *f = NULL;
        gw_assert_ok(gw_radfit_identify(h, &p, &f));
        gw_radfit_quality q = {.struct_size = sizeof q};
        gw_assert_ok(gw_radfit_get_quality(f, &q));
        assert_int_equal(q.points_used, r->n);
        assert_int_equal(gw_radfit_order(f), 4);
        double pr[4], pim[4], num[4], den[5];
        gw_assert_ok(gw_radfit_poles(f, pr, pim));
        gw_assert_ok(gw_radfit_tf(f, num, den));
        double pe = 0.0, re = 0.0;
        for (int k = 0; k < 4; ++k) {
            double complex pk = pr[k] + I * pim[k];
            double complex rt = true_res(r, pk);
            assert_false(isnan(creal(rt)));
            /* true pole nearest the fitted one; residue num(p) / den'(p) */
            double complex best = 0.0;
            const double z[2] = {z0, r->z1}, wn[2] = {w0, r->w1};
            for (int m = 0; m < 2; ++m)
                for (int sg = -1; sg <= 1; sg += 2) {
                    double complex pt = -z[m] * wn[m] + sg * I * wn[m] * sqrt(1.0 - z[m] * z[m]);
                    if (cabs(pt - pk) < cabs(best - pk))
                        best = pt;
                }
            double complex nv = ((num[0] * pk + num[1]) * pk + num[2]) * pk + num[3];
            double complex dd = ((4.0 * den[0] * pk + 3.0 * den[1]) * pk + 2.0 * den[2]) * pk + den[3];
            pe = fmax(pe, cabs(pk - best) / cabs(best));
            re = fmax(re, cabs(nv / dd - rt) / cabs(rt));
        }
        print_message("    order %zu, poles within %.2g, residues within %.2g relative\n",
                      gw_radfit_order(f), pe, re);
        assert_true(pe <= 1e-6);
        assert_true(re <= 1e-6);
        gw_radfit_free(f);
        gw_hydro_free(h);
        free(r);
    }
}

/* one sample perturbed by frac of the range: in B (kind 1), A (2), both (3) */
static void perturb(reso *r, size_t q, int kind, double frac)
{
    double bmax = 0.0, amin = INFINITY, amax = -INFINITY;
    for (size_t i = 0; i < r->n; ++i) {
        bmax = fmax(bmax, r->B[i]);
        amin = fmin(amin, r->A[i]);
        amax = fmax(amax, r->A[i]);
    }
    if (kind & 1)
        r->B[q] += frac * bmax; /* up: stays positive */
    if (kind & 2)
        r->A[q] -= frac * (amax - amin);
}

static void test_spike_dropped(void **state)
{
    (void)state;
    for (int c = 0; c < 3; ++c)
        for (int where = 0; where < 3; ++where)
            for (int kind = 1; kind <= 3; ++kind) {
                reso *r = malloc(sizeof *r);
                assert_non_null(r);
                reso_make(r, cases[c][0], cases[c][1], cases[c][2]);
                size_t pk = nearest(r, r->w1);
                /* at the peak, beside it (20 % of the range), on the smooth
                   part (4 rad/s; 7 %: see the top of the file) */
                size_t q = where == 0 ? pk : where == 1 ? pk + 1 : nearest(r, 4.0);
                perturb(r, q, kind, where < 2 ? 0.2 : 0.07);
                unsigned char keep[NMAX];
                gw_test_log lg;
                size_t dr = bad_points(r, keep, &lg);
                if (dr != 1 || keep[q])
                    print_message("  case %d, sample %zu (w = %.4g), kind %d: %zu dropped\n%s", c, q,
                                  r->w[q], kind, dr, lg.text);
                assert_int_equal(dr, 1);
                assert_int_equal(keep[q], 0);
                free(r);
            }
}

/* a large isolated spike on the smooth part takes only itself */
static void test_large_spike_alone(void **state)
{
    (void)state;
    static const double times[3] = {2.0, 5.0, 20.0}; /* x the 5 % threshold */
    static const double at[2] = {4.0, 5.0};
    for (int c = 0; c < 3; ++c)
        for (int t = 0; t < 3; ++t)
            for (int a = 0; a < 2; ++a)
                for (int kind = 1; kind <= 3; ++kind) {
                    reso *r = malloc(sizeof *r);
                    assert_non_null(r);
                    reso_make(r, cases[c][0], cases[c][1], cases[c][2]);
                    size_t q = nearest(r, at[a]);
                    perturb(r, q, kind, 0.05 * times[t]);
                    unsigned char keep[NMAX];
                    gw_test_log lg;
                    size_t dr = bad_points(r, keep, &lg);
                    if (dr != 1 || keep[q])
                        print_message("  case %d, %gx spike at sample %zu (w = %.4g), kind %d: "
                                      "%zu dropped\n%s", c, times[t], q, r->w[q], kind, dr,
                                      lg.text);
                    assert_int_equal(dr, 1);
                    assert_int_equal(keep[q], 0);
                    free(r);
                }
}

/* an unresolved resonance: half-power band 2 z1 w1 = 0.3 dw; its peak
   sample stands alone, like an irregular frequency's, and is dropped */
static void test_unresolved_dropped(void **state)
{
    (void)state;
    reso *r = malloc(sizeof *r);
    assert_non_null(r);
    reso_make(r, 0.003, 2.0, 0.04);
    /* the peak nearest the sample: the worst case for one isolated point */
    r->w1 = r->w[nearest(r, 2.0)] + 0.1 * r->dw;
    for (size_t q = 0; q < r->n; ++q) {
        double complex k = ktrue(r, r->w[q]);
        r->B[q] = creal(k);
        r->A[q] = AINF + cimag(k) / r->w[q];
    }
    unsigned char keep[NMAX];
    gw_test_log lg;
    size_t dr = bad_points(r, keep, &lg);
    print_message("  unresolved (band %.2f spacings): %zu dropped\n%s", 2.0 * r->z1 * r->w1 / r->dw,
                  dr, lg.text);
    assert_true(dr >= 1);
    assert_int_equal(keep[nearest(r, r->w1)], 0);
    free(r);
}

/* a resolved dip: the sharp term with a negative residue (a1 = -2400,
   z1 = 0.02 at 1 rad/s: B falls by half there, 38 % of its range, and
   stays positive; half-power band 1.6 spacings), the shape of NEMOH's
   irregular frequency in B. A diagonal
   pair is passive, so this is no peak of it: dropped. The same curve as a
   coupling, whose K has no sign, is a resolved feature and kept. */
static void test_resolved_dip(void **state)
{
    (void)state;
    reso *r = malloc(sizeof *r);
    assert_non_null(r);
    reso_make(r, 0.02, 1.0, 0.025);
    r->a1 = -2400.0;
    double bmin = INFINITY;
    for (size_t q = 0; q < r->n; ++q) {
        double complex k = ktrue(r, r->w[q]);
        r->B[q] = creal(k);
        r->A[q] = AINF + cimag(k) / r->w[q];
        bmin = fmin(bmin, r->B[q]);
    }
    assert_true(bmin > 0.0);
    unsigned char keep[NMAX];
    gw_test_log lg;
    size_t dr = bad_points_of(r, 0, keep, &lg);
    print_message("  dip, diagonal: %zu dropped\n%s", dr, lg.text);
    assert_true(dr >= 1);
    assert_int_equal(keep[nearest(r, r->w1)], 0);
    dr = bad_points_of(r, 1, keep, &lg);
    print_message("  dip, coupling: %zu dropped\n", dr);
    assert_int_equal(dr, 0);
    free(r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_resonance_kept),
        cmocka_unit_test(test_spike_dropped),
        cmocka_unit_test(test_large_spike_alone),
        cmocka_unit_test(test_unresolved_dropped),
        cmocka_unit_test(test_resolved_dip),
    };
    return gw_run_tests(tests);
}
