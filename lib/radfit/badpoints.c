/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Bad points of one pair's band data (docs/radfit.md, "Identification",
 * step 1), used by the SISO fit (identify.c) and by every pair of the MIMO
 * fit (mimo_vf.c):
 * - negative diagonal damping;
 * - isolated spikes: a point whose A or B lies more than 5 % of the range,
 *   and more than 50 times the median such deviation, off the cubic through
 *   its two neighbours on each side is a candidate; the worst candidate
 *   is decided first, and once it is dropped the points beside it are
 *   re-tested with the cubic that leaves it (one dropped point) out, so
 *   that a large isolated spike takes only itself (2026-12-24);
 * - a candidate is kept when it is a resolved peak of a smooth response.
 *   A local model of one complex pole plus a quadratic background,
 *   K(x) = c0 + c1 x + c2 x^2 + r / (x - q), x = (w - w_i) / h (h the
 *   local spacing), is fitted to the complex K = B + j w (A - a0) of each
 *   seven of the candidate's eight nearest other points (so that a spike
 *   among them is left out by one of the fits; the best fit is used). The
 *   candidate is kept when that fit passes within 0.2 of the spike
 *   thresholds at its seven points, its pole is stable, within 4 spacings
 *   and resolved (Im q >= 1/2: a half-power band 2 Im q of at least one
 *   spacing), on a diagonal pair passive (the pole's own term raises B at
 *   its peak: a dip is no peak of a passive K_ii), and it predicts the
 *   candidate's A and B both within 0.4 of the thresholds. An isolated
 *   spike is off the trend its neighbours follow, whatever that trend is,
 *   and stays dropped; so is an unresolved peak, which its samples cannot
 *   tell from a solver's irregular frequency (those of the shared BEM
 *   files fit as half-power bands of at most 0.63 spacings, and on the
 *   diagonals mostly as dips; measured margins in docs/radfit.md).
 * The local fit is Levy's linearisation with two Sanathanan-Koerner
 * re-weightings, each a 14 x 10 real least-squares problem (LAPACK dgelsy,
 * workspace on the stack); it runs for the candidates only.
 */
#include "radfit/radfit_internal.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

#define PK_NB 8           /* neighbours of a candidate in the local pole fit */
#define PK_FIT_TOL 0.2    /* neighbours fitted to this fraction of the thresholds */
#define PK_PRED_TOL 0.4   /* candidate predicted to this fraction of the thresholds */
#define PK_IMQ_MIN 0.5    /* resolved: half-power band 2 Im q >= 1 spacing */
#define PK_Q_MAX 4.0      /* the pole within the neighbourhood (spacings) */
#define PK_SK_STEPS 2     /* Sanathanan-Koerner re-weightings after Levy */
#define PK_NUM 4          /* numerator coefficients: a quadratic background */
#define PK_COLS (2 + 2 * PK_NUM)
#define SP_SKIP 1         /* a re-tested cubic leaves out one dropped point */
#define SP_REACH (2 + SP_SKIP)
#define SP_OPEN 0         /* spike test states of a point */
#define SP_DROPPED 1
#define SP_KEPT 2

/* Lagrange cubic through 4 neighbours, evaluated at xi */
static double lagr4(const double *xs, const double *ys, double xi)
{
    double v = 0.0;
    for (int a = 0; a < 4; ++a) {
        double l = 1.0;
        for (int b = 0; b < 4; ++b)
            if (b != a)
                l *= (xi - xs[b]) / (xs[a] - xs[b]);
        v += l * ys[a];
    }
    return v;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* the local data of candidate i: x (scaled offsets), K (scaled), w */
typedef struct pk_local {
    size_t m;                      /* points in the neighbourhood */
    double x[PK_NB], w[PK_NB];
    double complex k[PK_NB];
    double complex ki;             /* the candidate's own K */
    double wi;
    double tb, ta;                 /* thresholds of B and A, in the units of k */
} pk_local;

/* one local pole model: K(x) = (n0 + n1 x + n2 x^2 + n3 x^3) / (x - q) */
typedef struct pk_model {
    double complex q, n[PK_NUM];
} pk_model;

/* the numerator at z */
static double complex pk_num(const pk_model *md, double complex z)
{
    double complex v = 0.0;
    for (int c = PK_NUM; c-- > 0;)
        v = v * z + md->n[c];
    return v;
}

static double complex pk_eval(const pk_model *md, double x)
{
    return pk_num(md, x) / (x - md->q);
}

/* the spike thresholds of B and A, and whether the pair is a coupling */
typedef struct pk_thr {
    double b, a;
    int offdiag;
} pk_thr;

/* largest deviation of K from the model at (x, w), in units of the
   thresholds (B: Re K, A: Im K / w) */
static double pk_dev(const pk_local *L, const pk_model *md, double x, double w,
                     double complex k)
{
    double complex d = k - pk_eval(md, x);
    return fmax(fabs(creal(d)) / L->tb, fabs(cimag(d)) / (w * L->ta));
}

/* Levy + SK fit of the model to the neighbourhood points but skip (skip =
   L->m: none); *res: the largest deviation over the points fitted (units of
   the thresholds). Returns 0 when the least squares fail. */
static int pk_fit(const pk_local *L, size_t skip, pk_model *md, double *res)
{
    double complex qprev = 0.0;
    int have_prev = 0;
    for (int step = 0; step <= PK_SK_STEPS; ++step) {
        double M[2 * PK_NB * PK_COLS], rhs[2 * PK_NB], work[256];
        lapack_int jpvt[PK_COLS] = {0}, rank = 0;
        size_t rows = 0, mr = 2 * (L->m - (skip < L->m));
        for (size_t j = 0; j < L->m; ++j) {
            if (j == skip)
                continue;
            double x = L->x[j], kr = creal(L->k[j]), kim = cimag(L->k[j]);
            double wt = have_prev ? 1.0 / fmax(cabs(x - qprev), 1e-6) : 1.0;
            /* K x = q K + sum n_c x^c: columns Re q, Im q, then Re n_c, Im n_c */
            M[rows] = wt * kr;
            M[rows + 1] = wt * kim;
            M[rows + mr] = -wt * kim;
            M[rows + 1 + mr] = wt * kr;
            double xc = 1.0;
            for (int c = 0; c < PK_NUM; ++c, xc *= x) {
                size_t c0 = (size_t)(2 + 2 * c) * mr, c1 = c0 + mr;
                M[rows + c0] = wt * xc;
                M[rows + 1 + c0] = 0.0;
                M[rows + c1] = 0.0;
                M[rows + 1 + c1] = wt * xc;
            }
            rhs[rows] = wt * kr * x;
            rhs[rows + 1] = wt * kim * x;
            rows += 2;
        }
        if (LAPACKE_dgelsy_work(LAPACK_COL_MAJOR, (lapack_int)rows, PK_COLS, 1, M, (lapack_int)rows,
                                rhs, (lapack_int)rows, jpvt, 1e-12, &rank, work, 256) != 0)
            return 0;
        md->q = rhs[0] + I * rhs[1];
        for (int c = 0; c < PK_NUM; ++c)
            md->n[c] = rhs[2 + 2 * c] + I * rhs[3 + 2 * c];
        qprev = md->q;
        have_prev = 1;
    }
    double r = 0.0;
    for (size_t j = 0; j < L->m; ++j)
        if (j != skip)
            r = fmax(r, pk_dev(L, md, L->x[j], L->w[j], L->k[j]));
    *res = isfinite(r) ? r : INFINITY;
    return isfinite(creal(md->q)) && isfinite(cimag(md->q));
}

/* the neighbourhood of candidate i (2 <= i < n - 2, n >= 9): the PK_NB
   nearest other points, K scaled by its largest modulus there */
static void pk_gather(size_t n, const double *w, const double *A, const double *B, size_t i,
                      double thr_b, double thr_a, pk_local *L)
{
    size_t lo = i >= PK_NB / 2 ? i - PK_NB / 2 : 0;
    if (lo + PK_NB >= n)
        lo = n - 1 - PK_NB;
    double h = 0.5 * (w[i + 1] - w[i - 1]), a0 = 0.0, ks = 0.0;
    L->m = 0;
    for (size_t j = lo; j <= lo + PK_NB; ++j)
        if (j != i)
            a0 += A[j] / PK_NB;
    for (size_t j = lo; j <= lo + PK_NB; ++j) {
        double complex k = B[j] + I * w[j] * (A[j] - a0);
        if (j == i) {
            L->ki = k;
            continue;
        }
        L->x[L->m] = (w[j] - w[i]) / h;
        L->w[L->m] = w[j];
        L->k[L->m++] = k;
        ks = fmax(ks, cabs(k));
    }
    if (!(ks > 0.0))
        ks = 1.0;
    for (size_t j = 0; j < L->m; ++j)
        L->k[j] /= ks;
    L->ki /= ks;
    L->wi = w[i];
    L->tb = thr_b / ks;
    L->ta = thr_a / ks;
}

/* 1 when candidate i is a resolved peak of a smooth response (see the top
   of the file); *wp, *zeta: the local pole's frequency and damping ratio */
static int pk_resolved_peak(size_t n, const double *w, const double *A, const double *B, size_t i,
                            const pk_thr *t, double *wp, double *zeta, double *band)
{
    pk_local L;
    memset(&L, 0, sizeof L);
    pk_gather(n, w, A, B, i, t->b, t->a, &L);
    if (!(L.tb > 0.0) || !(L.ta > 0.0))
        return 0;
    pk_model md, best;
    memset(&best, 0, sizeof best);
    double res = INFINITY, r = INFINITY;
    /* each seven of the eight: a spike among them is left out by one */
    for (size_t k = 0; k < L.m; ++k)
        if (pk_fit(&L, k, &md, &r) && r < res) {
            res = r;
            best = md;
        }
    if (!(res <= PK_FIT_TOL))
        return 0;
    double h = 0.5 * (w[i + 1] - w[i - 1]);
    if (!(cimag(best.q) >= PK_IMQ_MIN) || !(cabs(best.q) <= PK_Q_MAX))
        return 0;
    /* a diagonal pair is passive: its peak's own term raises B there. In
       s = jw the residue is j h N(q), its term at the peak j h N(q) / sigma:
       Re > 0 <=> Im N(q) < 0 (a dip, as NEMOH's irregular frequency makes
       in B, is no resolved peak of a diagonal) */
    if (!t->offdiag && !(cimag(pk_num(&best, best.q)) < 0.0))
        return 0;
    if (!(pk_dev(&L, &best, 0.0, L.wi, L.ki) <= PK_PRED_TOL))
        return 0;
    /* pole of r / (jw - p) at w = w_i + h q: p = j (w_i + h q) */
    double complex p = I * (L.wi + h * best.q);
    *wp = cabs(p);
    *zeta = -creal(p) / cabs(p);
    *band = 2.0 * cimag(best.q);
    return 1;
}

/* cubic deviations of y at 2..n-3 into dev[0..n-4), their median */
static double spike_dev(size_t n, const double *w, const double *y, double *dev, double *sorted)
{
    size_t cnt = 0;
    for (size_t i = 2; i + 2 < n; ++i) {
        double xs[4] = {w[i - 2], w[i - 1], w[i + 1], w[i + 2]};
        double ys[4] = {y[i - 2], y[i - 1], y[i + 1], y[i + 2]};
        dev[cnt++] = fabs(y[i] - lagr4(xs, ys, w[i]));
    }
    memcpy(sorted, dev, sizeof(double) * cnt);
    qsort(sorted, cnt, sizeof(double), cmp_double);
    return sorted[cnt / 2];
}

/* the deviation of y at i (2 <= i < n - 2) that the spike test uses once
   some points are dropped (keep[j] == 0: negative damping; sp[j] ==
   SP_DROPPED: a spike): the smaller of the plain cubic's (through i - 2,
   i - 1, i + 1, i + 2) and that of the cubic through the two nearest
   remaining points on each side, when that cubic leaves out at most
   SP_SKIP dropped points (an isolated bad point beside i; a cubic across
   a run of bad points, an irregular frequency's band, is not trusted) */
static double clean_dev(size_t n, const double *w, const double *y, const unsigned char *keep,
                        const unsigned char *sp, size_t i)
{
    double xs[4], ys[4];
    size_t c = 0, lo = 0, hi = 0, skip = 0;
    for (size_t j = i; j-- > 0 && i - j <= SP_REACH && lo < 2;) {
        if (!keep[j] || sp[j] == SP_DROPPED) {
            skip++;
            continue;
        }
        xs[1 - lo] = w[j];
        ys[1 - lo] = y[j];
        lo++;
    }
    for (size_t j = i + 1; j < n && j - i <= SP_REACH && hi < 2; ++j) {
        if (!keep[j] || sp[j] == SP_DROPPED) {
            skip++;
            continue;
        }
        xs[2 + hi] = w[j];
        ys[2 + hi] = y[j];
        hi++;
    }
    double d = INFINITY;
    if (lo == 2 && hi == 2 && skip <= SP_SKIP)
        d = fabs(y[i] - lagr4(xs, ys, w[i]));
    for (size_t j = i - 2; j <= i + 2; ++j)
        if (j != i) {
            xs[c] = w[j];
            ys[c++] = y[j];
        }
    return fmin(d, fabs(y[i] - lagr4(xs, ys, w[i])));
}

/* how far d lies past thr, in units of thr (> 1: a candidate) */
static double excess(double d, double thr)
{
    return thr > 0.0 ? d / thr : d > 0.0 ? INFINITY : 0.0;
}

/* the spike test of A and B with the resolved-peak exception. The worst
   candidate (the largest deviation in units of its threshold) is decided
   first; when it is dropped, the points whose cubics passed through it
   are re-tested (clean_dev) with a cubic that leaves it out, so that a
   large isolated spike takes only itself (its genuine neighbours' plain
   cubics pass through it: 2/3 of it beside it, 1/6 two samples away). A
   point is dropped only when it is off both its plain cubic and that one,
   so no point is dropped that the plain test keeps; the thresholds stay
   those of the plain deviations. Each point is decided once. */
static size_t drop_spikes(const gw_radfit_params *p, int offdiag, size_t n, const double *w,
                          const double *A, const double *B, double range_b, double range_a,
                          unsigned char *keep, double *tmp)
{
    size_t dropped = 0;
    double *dev_b = tmp, *dev_a = tmp + n, *sorted = tmp + 2 * n;
    double thr_b = fmax(50.0 * spike_dev(n, w, B, dev_b, sorted), 0.05 * range_b);
    double thr_a = fmax(50.0 * spike_dev(n, w, A, dev_a, sorted), 0.05 * range_a);
    /* the sorted copy is no longer needed: its storage holds each point's
       state (SP_OPEN, SP_DROPPED, SP_KEPT) */
    unsigned char *sp = (unsigned char *)sorted;
    memset(sp, SP_OPEN, n);
    const pk_thr t = {thr_b, thr_a, offdiag};
    for (;;) {
        size_t i = n;
        double worst = 1.0;
        for (size_t q = 2; q + 2 < n; ++q) {
            double e = fmax(excess(dev_b[q - 2], thr_b), excess(dev_a[q - 2], thr_a));
            if (keep[q] && sp[q] == SP_OPEN && e > worst) {
                worst = e;
                i = q;
            }
        }
        if (i == n)
            break;
        /* named by B when B is past its threshold (as the test of B ran first before) */
        int which = !(dev_b[i - 2] > thr_b);
        double d = which ? dev_a[i - 2] : dev_b[i - 2], range = which ? range_a : range_b;
        double wp = 0.0, z = 0.0, hb = 0.0;
        if (pk_resolved_peak(n, w, A, B, i, &t, &wp, &z, &hb)) {
            sp[i] = SP_KEPT;
            gwi_radfit_log(p, GW_OK,
                           "radfit: kept w = %.6g rad/s: %s off its neighbours' cubic by %.3g "
                           "(%.2g %% of range), but a resolved peak (a local pole at %.4g "
                           "rad/s, damping ratio %.3g, half-power band %.2g spacings, "
                           "explains it)",
                           w[i], which ? "A" : "B", d, 100.0 * d / range, wp, z, hb);
            continue;
        }
        sp[i] = SP_DROPPED;
        keep[i] = 0;
        dropped++;
        gwi_radfit_log(p, GW_OK,
                       "radfit: dropped w = %.6g rad/s: %s spike (%.3g off its neighbours, %.2g %% of range)",
                       w[i], which ? "added-mass" : "damping", d, 100.0 * d / range);
        /* re-test the points whose cubics may reach it, without the
           points dropped so far: a point stays a candidate only while it
           is one both ways (the smaller deviation counts), so that no point
           is dropped which the plain test keeps */
        size_t lo = i >= 2 + SP_REACH ? i - SP_REACH : 2;
        for (size_t q = lo; q <= i + SP_REACH && q + 2 < n; ++q)
            if (sp[q] == SP_OPEN) {
                dev_b[q - 2] = clean_dev(n, w, B, keep, sp, q);
                dev_a[q - 2] = clean_dev(n, w, A, keep, sp, q);
            }
    }
    return dropped;
}

size_t gwi_radfit_bad_points(const gw_radfit_params *p, int offdiag, size_t n, const double *w,
                             const double *A, const double *B, unsigned char *keep, double *tmp)
{
    size_t dropped = 0;
    double bmax = 0.0, amin = INFINITY, amax = -INFINITY;
    for (size_t i = 0; i < n; ++i) {
        bmax = fmax(bmax, offdiag ? fabs(B[i]) : B[i]);
        amin = fmin(amin, A[i]);
        amax = fmax(amax, A[i]);
    }
    for (size_t i = 0; i < n && !offdiag; ++i) {
        if (keep[i] && B[i] < 0.0) {
            keep[i] = 0;
            dropped++;
            gwi_radfit_log(p, GW_OK, "radfit: dropped w = %.6g rad/s: negative damping B = %.4g (%.2g %% of max B)",
                   w[i], B[i], 100.0 * B[i] / bmax);
        }
    }
    if (n < 9)
        return dropped;
    return dropped + drop_spikes(p, offdiag, n, w, A, B, bmax, amax - amin, keep, tmp);
}
