/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Causality of frequency-domain radiation data (issue 24): the
 * Kramers-Kronig residual e(w) = w (A(w) - A_KK(w)) with
 *   A_KK(w) = c0 + c1 w^2 + (2/pi) PV int_0^inf B(v) / (v^2 - w^2) dv.
 * B is piecewise linear through (0, 0) and the data (closed form of
 * nonparam.c, gwi_radfit_kk_term) and continued beyond the last point
 * Omega by B(Omega) (Omega / v)^2 (closed form below); c0, c1 absorb the
 * smooth error of that assumed tail and the unknown A_inf (least squares,
 * LAPACK dgels). docs/radfit.md, "Causality of the data".
 */
#include "radfit/radfit_internal.h"
#include "hydro/hydro_view.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* (2/pi) bt W^2 int_W^inf dv / (v^2 (v^2 - w^2)), 0 < w <= W: the tail
   B(v) = bt (W / v)^2 in A - A_inf. With x = w / W it is
   (2/pi) (bt / W) S(x), S(x) = (atanh(x) / x - 1) / x^2 = sum_k x^(2k) / (2k + 3)
   (the series below x = 0.1, where the closed form cancels). At w = W the
   -log|W - w| of atanh is omitted: it cancels the +log|w - W| that
   gwi_radfit_kk_term omits for its last segment (B is continuous there). */
static double tail_term(double bt, double W, double w)
{
    double x = w / W, s;
    if (x < 0.1) {
        double x2 = x * x, p = 1.0;
        s = 0.0;
        for (int k = 0; k < 14; ++k, p *= x2)
            s += p / (2.0 * k + 3.0);
    } else {
        double lm = w < W ? log(W - w) : 0.0;
        /* atanh(x) = (log(W + w) - log(W - w)) / 2 for w < W */
        double at = 0.5 * (log(W + w) - lm);
        s = (at / x - 1.0) / (x * x);
    }
    return 2.0 / GWI_M_PI * bt / W * s;
}

/* the KK prediction of A - A_inf at w (tail included) */
static double kk_pred(const gwi_hydro_view *h, double w)
{
    double W = h->omega[h->n - 1];
    return -gwi_radfit_kk_term(h, w) + tail_term(h->damping[h->n - 1], W, w);
}

gw_status gw_radfit_causality(const gw_hydro *hdata, double omega_min, double omega_max,
                              gw_radfit_causality_report *r, size_t n, double *residual)
{
    if (!hdata || !r || gwi_struct_out_check(r) != GW_OK)
        return GW_EINVAL;
    if (!isfinite(omega_min) || !isfinite(omega_max))
        return GW_ENONFINITE;
    if (omega_min < 0.0 || omega_max < 0.0 || (omega_max > 0.0 && omega_max <= omega_min))
        return GW_EINVAL;
    gwi_hydro_view h;
    gwi_hydro_view_of(hdata, &h);
    if (residual && n != h.n)
        return GW_ESIZE;
    double hi = omega_max > 0.0 ? omega_max : INFINITY;
    size_t m = 0;
    for (size_t i = 0; i < h.n; ++i)
        if (h.omega[i] >= omega_min && h.omega[i] <= hi)
            m++;
    if (m < GW_HYDRO_MIN_POINTS)
        return GW_ESIZE;

    /* d = A - A_KK on the band's points (m), w, the design matrix (m x 2) */
    double *blk = malloc(sizeof(double) * (5 * m));
    if (!blk)
        return GW_ENOMEM;
    double *wb = blk, *d = wb + m, *M = d + m, *rhs = M + 2 * m;
    size_t k = 0;
    for (size_t i = 0; i < h.n; ++i) {
        double w = h.omega[i];
        if (w < omega_min || w > hi)
            continue;
        wb[k] = w;
        d[k] = h.added_mass[i] - kk_pred(&h, w);
        k++;
    }
    /* least squares d ~ c0 + c1 w^2, the w^2 column scaled by the band's top */
    double wr = wb[m - 1];
    for (k = 0; k < m; ++k) {
        M[k] = 1.0;
        M[m + k] = (wb[k] / wr) * (wb[k] / wr);
        rhs[k] = d[k];
    }
    lapack_int info = LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', (lapack_int)m, 2, 1, M, (lapack_int)m,
                                    rhs, (lapack_int)m);
    double c0 = rhs[0], c1 = rhs[1] / (wr * wr);
    if (info != 0 || !isfinite(c0) || !isfinite(c1)) {
        free(blk);
        return GW_ESING;
    }
    /* scale, residual */
    double scale = 0.0, ref = 0.0, emax = -1.0, wmax = NAN, sum2 = 0.0, efin = 0.0;
    k = 0;
    for (size_t i = 0; i < h.n; ++i) {
        double w = h.omega[i];
        if (w < omega_min || w > hi)
            continue;
        double kk = hypot(h.damping[i], w * (h.added_mass[i] - c0));
        if (kk > scale)
            scale = kk;
        ref = fmax(ref, hypot(h.damping[i], w * h.added_mass[i]));
        double e = w * (d[k] - c0 - c1 * w * w);
        d[k] = e;
        if (fabs(e) > emax) {
            emax = fabs(e);
            wmax = w;
        }
        efin += e; /* NaN/Inf if any e is */
        k++;
    }
    /* no radiation on the band (A = A_inf, B = 0, to rounding): nothing to check */
    if (!(scale > 1e-12 * ref) || !isfinite(scale) || !isfinite(efin)) {
        free(blk);
        return GW_ESING;
    }
    /* the mean square in units of scale: neither overflows for large data
       (e^2 beyond DBL_MAX) nor underflows to 0 for tiny data */
    for (k = 0; k < m; ++k)
        sum2 += (d[k] / scale) * (d[k] / scale);
    gw_radfit_causality_report out;
    memset(&out, 0, sizeof out);
    out.struct_size = sizeof out;
    out.residual_max = emax / scale;
    out.omega_at_max = wmax;
    out.residual_rms = sqrt(sum2 / (double)m);
    out.scale = scale;
    out.a_inf = c0;
    out.tail_c1 = c1;
    out.tail_b = h.damping[h.n - 1];
    out.omega_min = wb[0];
    out.omega_max = wb[m - 1];
    out.points = m;
    if (residual) {
        k = 0;
        for (size_t i = 0; i < h.n; ++i) {
            double w = h.omega[i];
            residual[i] = (w < omega_min || w > hi) ? NAN : d[k++];
        }
    }
    free(blk);
    return gwi_struct_out(r, &out, sizeof out);
}
