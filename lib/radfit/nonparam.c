/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Non-parametric cross-checks on the frequency-domain data, independent of
 * any fitted model: the retardation function k(t) = (2/pi) int B(w) cos(wt)
 * dw and Ogilvie's A_inf = A(w) + (1/w) int_0^inf k(t) sin(wt) dt. B is taken
 * piecewise linear between the data points, rising linearly from B(0) = 0 to
 * the first point and zero beyond the last one; every segment is integrated
 * in closed form, so neither result has a quadrature error beyond that
 * interpolation and the truncation at the last frequency.
 */
#include "radfit/radfit_internal.h"
#include "hydro/hydro_view.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>


/* nodes: (0, 0), then the data */
static void node(const gwi_hydro_view *h, size_t j, double *w, double *b)
{
    if (j == 0) {
        *w = 0.0;
        *b = 0.0;
    } else {
        *w = h->omega[j - 1];
        *b = h->damping[j - 1];
    }
}

static double impulse_np(const gwi_hydro_view *h, double t)
{
    size_t nn = h->n + 1;
    double acc = 0.0;
    double wmax = h->omega[h->n - 1];
    if (t * wmax < 1e-4) {
        /* cos(wt) = 1 - (wt)^2/2 + O((wt)^4): integrate B and B w^2 exactly */
        double i0 = 0.0, i2 = 0.0;
        for (size_t j = 0; j + 1 < nn; ++j) {
            double w0, b0, w1, b1;
            node(h, j, &w0, &b0);
            node(h, j + 1, &w1, &b1);
            double d = w1 - w0, s = (b1 - b0) / d, a = b0 - s * w0;
            i0 += a * d + s * (w1 * w1 - w0 * w0) / 2.0;
            i2 += a * (pow(w1, 3) - pow(w0, 3)) / 3.0 + s * (pow(w1, 4) - pow(w0, 4)) / 4.0;
        }
        acc = i0 - 0.5 * t * t * i2;
    } else {
        for (size_t j = 0; j + 1 < nn; ++j) {
            double w0, b0, w1, b1;
            node(h, j, &w0, &b0);
            node(h, j + 1, &w1, &b1);
            double s = (b1 - b0) / (w1 - w0);
            /* int (a + s w) cos(wt) dw = B(w) sin(wt)/t + s cos(wt)/t^2 */
            acc += (b1 * sin(w1 * t) - b0 * sin(w0 * t)) / t +
                   s * (cos(w1 * t) - cos(w0 * t)) / (t * t);
        }
    }
    return 2.0 / GWI_M_PI * acc;
}

gw_status gw_radfit_impulse_from_data(const gw_hydro *hdata, size_t nt, const double *t, double *k)
{
    gwi_hydro_view dv;
    const gwi_hydro_view *data = &dv;
    if (hdata) gwi_hydro_view_of(hdata, &dv);
    if (!hdata || (nt > 0 && (!t || !k)))
        return GW_EINVAL;
    for (size_t i = 0; i < nt; ++i) {
        if (!isfinite(t[i]))
            return GW_ENONFINITE;
        if (t[i] < 0.0)
            return GW_EINVAL;
    }
    for (size_t i = 0; i < nt; ++i)
        k[i] = impulse_np(data, t[i]);
    return GW_OK;
}

/* (2/pi) PV int_0^inf B(v) / (w^2 - v^2) dv for piecewise-linear B, with
   1/(w^2 - v^2) = (1/(2w)) [1/(w - v) + 1/(w + v)] and
   (a + s v)/(w -+ v) = (a +- s w)/(w -+ v) -+ s integrated in closed form;
   the log|w - v| terms at v = w cancel between the two adjacent segments
   (principal value) and are omitted (also shared by causality.c). */
double gwi_radfit_kk_term(const gwi_hydro_view *h, double w)
{
    size_t nn = h->n + 1;
    double acc = 0.0;
    for (size_t j = 0; j + 1 < nn; ++j) {
        double v0, b0, v1, b1;
        node(h, j, &v0, &b0);
        node(h, j + 1, &v1, &b1);
        double s = (b1 - b0) / (v1 - v0), a = b0 - s * v0;
        /* int (a + s v)/(w - v) dv = -(a + s w) log|w - v| - s v */
        double l1 = fabs(w - v1) > 0.0 ? log(fabs(w - v1)) : 0.0;
        double l0 = fabs(w - v0) > 0.0 ? log(fabs(w - v0)) : 0.0;
        double im = -(a + s * w) * (l1 - l0) - s * (v1 - v0);
        /* int (a + s v)/(w + v) dv = (a - s w) log(w + v) + s v */
        double ip = (a - s * w) * (log(w + v1) - log(w + v0)) + s * (v1 - v0);
        acc += (im + ip) / (2.0 * w);
    }
    return 2.0 / GWI_M_PI * acc;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

gw_status gw_radfit_ogilvie_ainf(const gw_hydro *hdata, double omega_min, double omega_max,
                                 double *ainf, double *median)
{
    gwi_hydro_view dv;
    const gwi_hydro_view *data = &dv;
    if (hdata) gwi_hydro_view_of(hdata, &dv);
    if (!hdata || (!ainf && !median))
        return GW_EINVAL;
    if (!isfinite(omega_min) || !isfinite(omega_max))
        return GW_ENONFINITE;
    if (omega_min < 0.0 || omega_max < 0.0 || (omega_max > 0.0 && omega_max <= omega_min))
        return GW_EINVAL;
    size_t n = data->n;
    double hi = omega_max > 0.0 ? omega_max : INFINITY;
    double *v = malloc(sizeof(double) * n);
    if (!v)
        return GW_ENOMEM;
    size_t cnt = 0;
    for (size_t i = 0; i < n; ++i) {
        double w = data->omega[i];
        double est = NAN;
        /* the last point sits on the truncation discontinuity: no estimate */
        if (i + 1 < n && w >= omega_min && w <= hi)
            est = data->added_mass[i] + gwi_radfit_kk_term(data, w);
        v[i] = est;
        if (isfinite(est))
            cnt++;
    }
    if (cnt == 0) {
        free(v);
        return GW_ESIZE;
    }
    if (ainf)
        memcpy(ainf, v, sizeof(double) * n);
    if (median) {
        size_t c = 0;
        for (size_t i = 0; i < n; ++i)
            if (isfinite(v[i]))
                v[c++] = v[i];
        qsort(v, c, sizeof(double), cmp_d);
        *median = (c % 2) ? v[c / 2] : 0.5 * (v[c / 2 - 1] + v[c / 2]);
    }
    free(v);
    return GW_OK;
}
