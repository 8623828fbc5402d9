/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Free-decay identification (include/gyrowec/decay.h, docs/drag.md): the peak-decrement method (Krylov-Bogoliubov averaging)
 * gives a start for a Levenberg-Marquardt fit of the ODE solution
 *   y'' + beta_1 y' + beta_2 |y'| y' + w^2 y = 0,   x = y + m,
 * (beta = b / I_tot, I_tot = C / w^2) to the series itself. Host tier:
 * LAPACKE for the 6 x 6 normal equations and their condition number.
 */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "common/gw_internal.h"
#include "common/error_private.h"
#include <gyrowec/decay.h>

#define DK_MIN_SAMPLES 16
#define DK_NP 6             /* w, beta_1, beta_2, y0, v0, m */
#define DK_STEP 0.04        /* RK4 substep <= DK_STEP / w */
#define DK_MAX_IT 200
#define DK_MAX_STEPS 50000000.0

typedef struct dk_ext {
    double t, a; /* time of the extremum, signed value of x - m */
    double tc;   /* the zero crossing that starts its lobe */
    size_t i;    /* sample index of the largest |x - m| of its lobe */
} dk_ext;

/* median of a (n >= 1), which is reordered (quickselect, O(n)) */
static double select_k(double *a, size_t n, size_t k)
{
    size_t lo = 0, hi = n - 1;
    while (lo < hi) {
        const double piv = a[lo + (hi - lo) / 2];
        size_t i = lo, j = hi;
        while (i <= j) {
            while (a[i] < piv) ++i;
            while (a[j] > piv) --j;
            if (i <= j) {
                const double tmp = a[i];
                a[i] = a[j], a[j] = tmp;
                ++i;
                if (j == 0) break;
                --j;
            }
        }
        if (k <= j) hi = j;
        else if (k >= i) lo = i;
        else return a[k];
    }
    return a[k];
}

static double median(double *a, size_t n)
{
    const double hi = select_k(a, n, n / 2);
    double lo;
    size_t i;
    if (n % 2) return hi;
    /* the largest of the lower half */
    lo = a[0];
    for (i = 1; i < n / 2; ++i) lo = a[i] > lo ? a[i] : lo;
    return 0.5 * (lo + hi);
}

/* Noise sigma from each interior sample's deviation from the linear
   interpolant of its neighbours, normalised to unit variance for white
   noise, by the median absolute deviation. */
static double noise_sigma(const double *t, const double *x, size_t n, double *work)
{
    size_t i, k = 0;
    for (i = 1; i + 1 < n; ++i) {
        const double h1 = t[i] - t[i - 1], h2 = t[i + 1] - t[i];
        const double w1 = h2 / (h1 + h2), w2 = h1 / (h1 + h2);
        const double r = x[i] - (w1 * x[i - 1] + w2 * x[i + 1]);
        work[k++] = fabs(r) / sqrt(1.0 + w1 * w1 + w2 * w2);
    }
    return median(work, k) / 0.6744897501960817;
}

/* Extrema of y = x - m between the switches of a Schmitt trigger of band h,
   each with the zero crossing that starts its lobe (linear interpolation of
   the last sign change before the lobe's switch). Lobe 0 (from the start of
   the series to the first switch after a crossing: the release) and the
   last, open lobe are not returned. Returns the number of extrema in e (cap). */
static size_t lobes(const double *t, const double *x, size_t n, double m, double h, dk_ext *e, size_t cap)
{
    int state = 0;
    size_t i, ne = 0, last_sw = 0;
    double tc_cur = NAN;
    for (i = 0; i < n; ++i) {
        const double y = x[i] - m;
        int ns = state;
        if (state >= 0 && y < -h) ns = -1;
        if (state <= 0 && y > h) ns = 1;
        if (ns == state) continue;
        if (state != 0) {
            /* the lobe [last_sw, i) of sign state is complete */
            size_t j, jm = last_sw;
            double best = -INFINITY, tc_new = NAN;
            for (j = last_sw; j < i; ++j) {
                const double v = state * (x[j] - m);
                if (v > best) best = v, jm = j;
            }
            if (!isnan(tc_cur) && ne < cap) {
                e[ne].t = t[jm];
                e[ne].a = x[jm] - m;
                e[ne].tc = tc_cur;
                e[ne].i = jm;
                ++ne;
            }
            /* the crossing that starts the next lobe */
            for (j = i; j > last_sw; --j) {
                const double y0 = x[j - 1] - m, y1 = x[j] - m;
                if ((y0 > 0.0) != (y1 > 0.0) || y0 == 0.0) {
                    tc_new = y0 == y1 ? t[j - 1] : t[j - 1] + (t[j] - t[j - 1]) * y0 / (y0 - y1);
                    break;
                }
            }
            tc_cur = tc_new;
        }
        state = ns;
        last_sw = i;
    }
    return ne;
}

/* The extrema to use: from the first on, while each stands clear of the noise
   (|a| >= 2 h) and its lobe is no longer than 1.5 times the median half
   period (a longer one has a lobe lost in the noise). Returns the count. */
static size_t usable(const dk_ext *e, size_t ne, double h, double *work)
{
    size_t k, nu;
    double med;
    for (nu = 0; nu < ne && fabs(e[nu].a) >= 2.0 * h; ++nu) {
    }
    if (nu < 3) return nu;
    for (k = 0; k + 1 < nu; ++k) work[k] = e[k + 1].tc - e[k].tc;
    med = median(work, nu - 1);
    for (k = 0; k + 1 < nu; ++k)
        if (!(e[k + 1].tc - e[k].tc <= 1.5 * med && e[k + 1].tc - e[k].tc >= med / 1.5)) return k + 1;
    return nu;
}

/* Refine an extremum by a least-squares parabola over |t - t_j| <= half_w
   (at least 5 samples; otherwise the sample itself). Sets clipped when the
   extreme sample is at the series' own maximum or minimum (xlo, xhi: where
   a saturating sensor stops) and the lobe has a plateau there: 3 or more
   samples equal to it (to 1e-9 of the amplitude) spanning >= 2 % of a half
   period. (A quantised record has plateaus at its small peaks, not at its
   extremes.) */
static void refine_peak(const double *t, const double *x, size_t n, double m, double half_w,
                        double half_period, double xlo, double xhi, dk_ext *e, int *clipped)
{
    const size_t j = e->i;
    const double a = e->a, s = a > 0.0 ? 1.0 : -1.0, tol = 1e-9 * fabs(a);
    size_t lo = j, hi = j, k, cnt = 0;
    double t_first = t[j], t_last = t[j];
    double S[5] = {0, 0, 0, 0, 0}, R[3] = {0, 0, 0};
    while (lo > 0 && t[j] - t[lo - 1] <= half_w) --lo;
    while (hi + 1 < n && t[hi + 1] - t[j] <= half_w) ++hi;
    if (fabs(x[j] - (s > 0.0 ? xhi : xlo)) <= tol) {
        for (k = lo; k <= hi; ++k) {
            if (fabs(x[k] - x[j]) <= tol) {
                ++cnt;
                t_first = fmin(t_first, t[k]), t_last = fmax(t_last, t[k]);
            }
        }
        if (cnt >= 3 && t_last - t_first >= 0.02 * half_period) *clipped = 1;
    }
    if (hi - lo + 1 < 5) return;
    for (k = lo; k <= hi; ++k) {
        const double u = (t[k] - t[j]) / half_w, y = x[k] - m;
        double p = 1.0;
        int q;
        for (q = 0; q < 5; ++q) S[q] += p, p *= u;
        R[0] += y, R[1] += y * u, R[2] += y * u * u;
    }
    {
        /* [S0 S1 S2; S1 S2 S3; S2 S3 S4] c = R by Cramer's rule */
        const double a11 = S[0], a12 = S[1], a13 = S[2], a22 = S[2], a23 = S[3], a33 = S[4];
        const double det = a11 * (a22 * a33 - a23 * a23) - a12 * (a12 * a33 - a23 * a13) +
                           a13 * (a12 * a23 - a22 * a13);
        double c0, c1, c2, u0, v;
        if (!(fabs(det) > 1e-300)) return;
        c0 = (R[0] * (a22 * a33 - a23 * a23) - a12 * (R[1] * a33 - a23 * R[2]) +
              a13 * (R[1] * a23 - a22 * R[2])) / det;
        c1 = (a11 * (R[1] * a33 - R[2] * a23) - R[0] * (a12 * a33 - a23 * a13) +
              a13 * (a12 * R[2] - R[1] * a13)) / det;
        c2 = (a11 * (a22 * R[2] - a23 * R[1]) - a12 * (a12 * R[2] - R[1] * a13) +
              R[0] * (a12 * a23 - a22 * a13)) / det;
        if (!(s * c2 < 0.0)) return;
        u0 = -c1 / (2.0 * c2);
        if (fabs(u0) > 1.0) return;
        v = c0 - c1 * c1 / (4.0 * c2);
        if (!isfinite(v) || s * v < s * a) return;
        e->a = v;
        e->t = t[j] + u0 * half_w;
    }
}

/* ---- the ODE, its forward sensitivities and the normal equations ---------------- */
typedef struct dk_fit {
    const double *t, *x;
    size_t i0, n;  /* samples i0..n-1 are fitted */
    double h_max;  /* RK4 substep [s] */
    double span;   /* t[n-1] - t[i0] [s] */
} dk_fit;

/* z = (y, v, then (s_y, s_v) for w, beta_1, beta_2, y0, v0) */
static void rhs(const double *p, const double *z, double *dz, int sens)
{
    const double w2 = p[0] * p[0], y = z[0], v = z[1], av = fabs(v);
    dz[0] = v;
    dz[1] = -p[1] * v - p[2] * av * v - w2 * y;
    if (sens) {
        const double dv = -(p[1] + 2.0 * p[2] * av);
        const double g[5] = {-2.0 * p[0] * y, -v, -av * v, 0.0, 0.0};
        int q;
        for (q = 0; q < 5; ++q) {
            dz[2 + 2 * q] = z[3 + 2 * q];
            dz[3 + 2 * q] = dv * z[3 + 2 * q] - w2 * z[2 + 2 * q] + g[q];
        }
    }
}

static void rk4(const double *p, double *z, double h, int sens)
{
    const int nz = sens ? 12 : 2;
    double k1[12], k2[12], k3[12], k4[12], zt[12];
    int q;
    rhs(p, z, k1, sens);
    for (q = 0; q < nz; ++q) zt[q] = z[q] + 0.5 * h * k1[q];
    rhs(p, zt, k2, sens);
    for (q = 0; q < nz; ++q) zt[q] = z[q] + 0.5 * h * k2[q];
    rhs(p, zt, k3, sens);
    for (q = 0; q < nz; ++q) zt[q] = z[q] + h * k3[q];
    rhs(p, zt, k4, sens);
    for (q = 0; q < nz; ++q) z[q] += h / 6.0 * (k1[q] + 2.0 * k2[q] + 2.0 * k3[q] + k4[q]);
}

/* Sum of squared residuals at p; with A, g: J^T J and J^T r (J = d model / d p).
   Returns 0 when the solution is not finite. */
static int evaluate(const dk_fit *f, const double *p, double *ssr, double *A, double *g)
{
    const int sens = A != NULL;
    double z[12] = {0};
    double s = 0.0;
    size_t i;
    int a, b;
    z[0] = p[3], z[1] = p[4];
    if (sens) {
        memset(A, 0, DK_NP * DK_NP * sizeof *A);
        memset(g, 0, DK_NP * sizeof *g);
        z[2 + 2 * 3] = 1.0; /* d y / d y0 */
        z[3 + 2 * 4] = 1.0; /* d v / d v0 */
    }
    for (i = f->i0; i < f->n; ++i) {
        if (i > f->i0) {
            const double dt = f->t[i] - f->t[i - 1];
            const double ns = ceil(dt / f->h_max);
            const long nsub = ns < 1.0 ? 1 : (long)ns;
            const double h = dt / (double)nsub;
            long k;
            for (k = 0; k < nsub; ++k) rk4(p, z, h, sens);
            if (!isfinite(z[0]) || !isfinite(z[1])) return 0;
        }
        {
            const double r = z[0] + p[5] - f->x[i];
            s += r * r;
            if (sens) {
                const double J[DK_NP] = {z[2], z[4], z[6], z[8], z[10], 1.0};
                for (a = 0; a < DK_NP; ++a) {
                    g[a] += J[a] * r;
                    for (b = 0; b <= a; ++b) A[a * DK_NP + b] += J[a] * J[b];
                }
            }
        }
    }
    if (sens)
        for (a = 0; a < DK_NP; ++a)
            for (b = a + 1; b < DK_NP; ++b) A[a * DK_NP + b] = A[b * DK_NP + a];
    *ssr = s;
    if (!isfinite(s)) return 0;
    if (sens)
        for (a = 0; a < DK_NP * DK_NP; ++a)
            if (!isfinite(A[a])) return 0;
    return 1;
}

/* Levenberg-Marquardt on the column-scaled normal equations. On success p is
   the minimiser, A = J^T J there, *ssr its residual sum of squares. */
static gw_status levmar(dk_fit *f, double *p, double *A, double *ssr)
{
    double g[DK_NP], At[DK_NP * DK_NP], gt[DK_NP], pt[DK_NP], M[DK_NP * DK_NP], d[DK_NP], D[DK_NP];
    double lambda = 1e-3, cost, cost_t, h_save;
    const double w_ref = p[0];
    int it, a, b, converged = 0;
    if (!evaluate(f, p, &cost, A, g)) return GW_ENOCONV;
    for (it = 0; it < DK_MAX_IT && !converged; ++it) {
        double dn = 0.0, pn = 0.0;
        for (a = 0; a < DK_NP; ++a) {
            D[a] = sqrt(A[a * DK_NP + a]);
            if (!(D[a] > 0.0)) return GW_ENOCONV; /* a parameter without influence */
        }
        for (a = 0; a < DK_NP; ++a) {
            for (b = 0; b < DK_NP; ++b) M[a * DK_NP + b] = A[a * DK_NP + b] / (D[a] * D[b]);
            M[a * DK_NP + a] += lambda;
            d[a] = -g[a] / D[a];
        }
        if (LAPACKE_dposv(LAPACK_ROW_MAJOR, 'L', DK_NP, 1, M, DK_NP, d, 1) != 0) {
            lambda *= 4.0;
            if (lambda > 1e12) return GW_ENOCONV;
            continue;
        }
        for (a = 0; a < DK_NP; ++a) {
            pt[a] = p[a] + d[a] / D[a];
            dn += d[a] * d[a];
            pn += p[a] * p[a] * D[a] * D[a];
        }
        if (!(pt[0] > 0.0)) {
            lambda *= 4.0;
            continue;
        }
        /* a much higher frequency needs finer substeps (fixed otherwise, so
           that the model does not change between iterations); a trial whose
           substeps would exceed the work cap is refused */
        h_save = f->h_max;
        if (pt[0] > 1.25 * w_ref) f->h_max = fmin(f->h_max, DK_STEP / pt[0]);
        if (f->span / f->h_max > DK_MAX_STEPS) {
            f->h_max = h_save;
            lambda *= 4.0;
            if (lambda > 1e12) return GW_ENOCONV;
            continue;
        }
        if (evaluate(f, pt, &cost_t, At, gt) && cost_t < cost) {
            const double drop = cost - cost_t;
            memcpy(p, pt, sizeof pt);
            memcpy(A, At, sizeof At);
            memcpy(g, gt, sizeof gt);
            cost = cost_t;
            lambda = fmax(lambda / 3.0, 1e-12);
            if (drop <= 1e-10 * cost || dn <= 1e-20 * pn) converged = 1;
        } else {
            f->h_max = h_save;
            lambda *= 4.0;
            /* no descent left at any step length: a minimum to round-off */
            if (lambda > 1e8) converged = 1;
        }
    }
    if (!converged) return GW_ENOCONV;
    *ssr = cost;
    return GW_OK;
}

/* the decrements delta_k = ln(|x_k| / |x_k+1|) = alpha + beta a_k of the ne
   extrema (weights a_k^2) and the damped and natural frequencies; GW_ENOCONV
   when the series does not decay above its noise sigma */
static gw_status dk_decrements(const dk_ext *ex, size_t ne, double sigma, double half_period,
                               double *alpha, double *beta, double *wd, double *wn)
{
    const size_t nd = ne - 1;
    double sw = 0, swa = 0, swaa = 0, swd = 0, swad = 0, det, dtot, dmean;
    size_t k;
    for (k = 0; k < nd; ++k) {
        const double p0 = fabs(ex[k].a), p1 = fabs(ex[k + 1].a);
        const double dl = log(p0 / p1), a = 0.5 * (p0 + p1), w = a * a;
        sw += w, swa += w * a, swaa += w * a * a, swd += w * dl, swad += w * a * dl;
    }
    det = sw * swaa - swa * swa;
    if (det > 1e-12 * sw * swaa) {
        *alpha = (swaa * swd - swa * swad) / det;
        *beta = (sw * swad - swa * swd) / det;
    } else {
        *alpha = swd / sw;
        *beta = 0.0;
    }
    dmean = swd / sw;
    dtot = log(fabs(ex[0].a) / fabs(ex[nd].a));
    /* no decay: the total decrement over the extrema used is nil or
       negative, or not three times what the noise of its two ends gives */
    if (!(dtot > 1e-4 * (double)nd) ||
        !(dtot > 3.0 * sigma * sqrt(1.0 / (ex[0].a * ex[0].a) + 1.0 / (ex[nd].a * ex[nd].a)))) {
        return GW_ENOCONV;
    }
    *wd = GWI_M_PI / half_period;
    double zeta = dmean / sqrt(GWI_M_PI * GWI_M_PI + dmean * dmean);
    if (!(zeta < 0.95)) {
        return GW_ENOCONV;
    }
    *wn = *wd / sqrt(1.0 - zeta * zeta);
    return GW_OK;
}

/* the least-squares fit of the decay ODE from the first used extremum's
   sample (levmar), its covariance and the result in the caller's units */
static gw_status dk_fit_series(const double *t, const double *x, size_t n, const dk_ext *ex,
                               double m, double wn, double wd, double alpha, double beta,
                               double restoring, double x_scale, gw_decay_result *r)
{
    double p[DK_NP], A[DK_NP * DK_NP], ssr = 0.0, inertia;
    size_t i;
    dk_fit f;
    const size_t i0 = ex[0].i;
    const double tau = t[i0] - ex[0].t;
    double cov[DK_NP * DK_NP], Ms[DK_NP * DK_NP], Dg[DK_NP], anorm = 0.0, rcond = 0.0, mean = 0.0, sst = 0.0;
    double s2, gb1[DK_NP] = {0}, gb2[DK_NP] = {0}, v1 = 0.0, v2 = 0.0;
    double span;
    int a, b;
    if (n - i0 < DK_NP + 2) {
        return GW_ENOCONV;
    }
    span = t[n - 1] - t[i0];
    f.t = t, f.x = x, f.i0 = i0, f.n = n, f.h_max = DK_STEP / wn, f.span = span;
    if (span / f.h_max + (double)(n - i0) > DK_MAX_STEPS) {
        return GW_ENOCONV; /* an absurd span for the frequency */
    }
    p[0] = wn;
    p[1] = alpha * 2.0 * wn / GWI_M_PI;  /* b_1 / I */
    p[2] = 0.75 * beta;               /* b_2 / I */
    p[3] = ex[0].a * cos(wd * tau);
    p[4] = -ex[0].a * wd * sin(wd * tau);
    p[5] = m;
    GWI_TRY(levmar(&f, p, A, &ssr));
    if (!(p[0] > 0.0) || !isfinite(p[0])) {
        return GW_ENOCONV;
    }
    /* covariance s^2 (J^T J)^-1 through the scaled matrix and its condition */
    for (a = 0; a < DK_NP; ++a) Dg[a] = sqrt(A[a * DK_NP + a]);
    for (a = 0; a < DK_NP; ++a)
        for (b = 0; b < DK_NP; ++b) Ms[a * DK_NP + b] = A[a * DK_NP + b] / (Dg[a] * Dg[b]);
    for (a = 0; a < DK_NP; ++a) {
        double rs = 0.0;
        for (b = 0; b < DK_NP; ++b) rs += fabs(Ms[a * DK_NP + b]);
        anorm = fmax(anorm, rs);
    }
    if (LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'L', DK_NP, Ms, DK_NP) != 0 ||
        LAPACKE_dpocon(LAPACK_ROW_MAJOR, 'L', DK_NP, Ms, DK_NP, anorm, &rcond) != 0 ||
        !(rcond > 1e-15) || LAPACKE_dpotri(LAPACK_ROW_MAJOR, 'L', DK_NP, Ms, DK_NP) != 0) {
        return GW_ENOCONV; /* singular: the series does not determine the parameters */
    }
    for (a = 0; a < DK_NP; ++a)
        for (b = 0; b <= a; ++b) {
            const double c = Ms[a * DK_NP + b] / (Dg[a] * Dg[b]);
            cov[a * DK_NP + b] = cov[b * DK_NP + a] = c;
        }
    s2 = ssr / (double)(n - i0 - DK_NP);
    inertia = restoring / (p[0] * p[0]);
    /* b_i = beta_i C / w^2 */
    gb1[0] = -2.0 * p[1] * inertia / p[0], gb1[1] = inertia;
    gb2[0] = -2.0 * p[2] * inertia / p[0], gb2[2] = inertia;
    for (a = 0; a < DK_NP; ++a)
        for (b = 0; b < DK_NP; ++b) {
            v1 += gb1[a] * cov[a * DK_NP + b] * gb1[b];
            v2 += gb2[a] * cov[a * DK_NP + b] * gb2[b];
        }
    for (i = i0; i < n; ++i) mean += x[i];
    mean /= (double)(n - i0);
    for (i = i0; i < n; ++i) sst += (x[i] - mean) * (x[i] - mean);
    r->struct_size = sizeof *r;
    r->natural_frequency = p[0];
    r->inertia = inertia;
    r->linear_damping = p[1] * inertia;
    /* beta_2 is per unit of the scaled x: back to the caller's units */
    r->quadratic_damping = p[2] * inertia / x_scale;
    r->natural_frequency_se = sqrt(s2 * cov[0]);
    r->linear_damping_se = sqrt(s2 * fmax(v1, 0.0));
    r->quadratic_damping_se = sqrt(s2 * fmax(v2, 0.0)) / x_scale;
    r->r2 = sst > 0.0 ? 1.0 - ssr / sst : 0.0;
    if (!isfinite(r->inertia) || !isfinite(r->linear_damping) || !isfinite(r->quadratic_damping) ||
        !isfinite(r->natural_frequency_se) || !isfinite(r->linear_damping_se) ||
        !isfinite(r->quadratic_damping_se) || !isfinite(r->r2)) {
        return GW_ENOCONV;
    }
    return GW_OK;
}

/* ---- the public call ---------------------------------------------------------------- */
gw_status gw_decay_identify(const double *t, const double *x_in, size_t n, double restoring,
                            gw_decay_result *out)
{
    double *xs = NULL, x_mid, x_scale = 0.0;
    const double *x;
    gw_status st = GW_OK;
    double *work = NULL;
    dk_ext *ex = NULL;
    size_t i, ne = 0, cap;
    double sigma, m, h, amax = 0.0, half_period, wd, wn, alpha, beta;
    int clipped = 0, pass;
    gw_decay_result r;

    if (!t || !x_in || !out || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
    /* more samples than the address space holds cannot be the caller's
       arrays (and would wrap the work sizes): refused before any is read */
    if (n < DK_MIN_SAMPLES || n > SIZE_MAX / sizeof(dk_ext)) return GW_EINVAL;
    if (!isfinite(restoring)) return GW_ENONFINITE;
    if (!(restoring > 0.0)) return GW_EINVAL;
    for (i = 0; i < n; ++i)
        if (!isfinite(t[i]) || !isfinite(x_in[i])) return GW_ENONFINITE;
    for (i = 1; i < n; ++i)
        if (!(t[i] > t[i - 1])) return GW_EINVAL;

    cap = n / 2 + 2;
    work = malloc(n * sizeof *work);
    xs = malloc(n * sizeof *xs);
    ex = malloc(cap * sizeof *ex);
    if (!work || !xs || !ex) {
        st = GW_ENOMEM;
        goto done;
    }
    /* work in units of the series' own range about its median (scale-free:
       the fit neither overflows nor underflows for any units of x) */
    memcpy(work, x_in, n * sizeof *work);
    x_mid = median(work, n);
    for (i = 0; i < n; ++i) x_scale = fmax(x_scale, fabs(x_in[i] - x_mid));
    if (!isfinite(x_scale)) {
        st = GW_ENONFINITE; /* a range beyond double */
        goto done;
    }
    if (!(x_scale > 0.0)) {
        st = GW_ENOCONV; /* no motion */
        goto done;
    }
    for (i = 0; i < n; ++i) xs[i] = (x_in[i] - x_mid) / x_scale;
    x = xs;
    sigma = noise_sigma(t, x, n, work);
    memcpy(work, x, n * sizeof *work);
    m = median(work, n);
    /* pass 0 with the median as the offset, pass 1 with the offset of the
       extrema (p_k + 2 p_k+1 + p_k+2) / 4 (biased by A (1 - r)^2 / 4 only) */
    for (pass = 0; pass < 2; ++pass) {
        amax = 0.0;
        for (i = 0; i < n; ++i) amax = fmax(amax, fabs(x[i] - m));
        h = fmin(fmax(3.0 * sigma, 1e-3 * amax), 0.25 * amax);
        ne = lobes(t, x, n, m, h, ex, cap);
        ne = usable(ex, ne, h, work);
        if (pass == 0 && ne >= 3) {
            size_t k;
            for (k = 0; k + 2 < ne; ++k) work[k] = m + 0.25 * (ex[k].a + 2.0 * ex[k + 1].a + ex[k + 2].a);
            m = median(work, ne - 2);
        }
    }
    if (ne < 4) {
        st = GW_ENOCONV; /* fewer than three half cycles above the noise */
        goto done;
    }
    half_period = (ex[ne - 1].tc - ex[0].tc) / (double)(ne - 1);
    if (!(half_period > 0.0)) {
        st = GW_ENOCONV;
        goto done;
    }
    {
        double xlo = x[ex[0].i], xhi = x[ex[0].i];
        for (i = ex[0].i; i < n; ++i) xlo = fmin(xlo, x[i]), xhi = fmax(xhi, x[i]);
        for (i = 0; i < ne; ++i)
            refine_peak(t, x, n, m, 0.25 * half_period, half_period, xlo, xhi, &ex[i], &clipped);
    }
    if (clipped) {
        st = GW_ENOCONV;
        goto done;
    }
    GWI_CHECK(st, dk_decrements(ex, ne, sigma, half_period, &alpha, &beta, &wd, &wn));
    r.half_cycles = ne - 1;
    GWI_CHECK(st, dk_fit_series(t, x, n, ex, m, wn, wd, alpha, beta, restoring, x_scale, &r));
    st = gwi_struct_out(out, &r, sizeof r);
done:
    free(work);
    free(xs);
    free(ex);
    return st;
}
