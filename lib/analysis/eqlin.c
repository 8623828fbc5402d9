/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Fixed points of the equivalent linearisation of quadratic damping
 * (lib/analysis/eqlin.h; docs/drag.md section 2).
 */
#include <math.h>
#include <string.h>

#include "analysis/eqlin.h"
#include "common/error_private.h"

gw_status gwi_eqlin_solve(gwi_eqlin_fn f, void *user, double k, double *b_out, unsigned *iters)
{
    double v, lo = 0.0, hi, b, bp = NAN, gp = NAN;
    unsigned it;
    if (iters) *iters = 0;
    GWI_TRY(f(user, 0.0, &v));
    hi = k * v;
    if (!isfinite(hi)) return GW_ENONFINITE;
    if (!(hi > 0.0)) { /* no drag or no motion */
        *b_out = 0.0;
        if (iters) *iters = 1;
        return GW_OK;
    }
    b = hi;
    for (it = 1; it < GWI_EQLIN_MAX_IT; ++it) {
        double g, phi, w = 0.5, bn;
        GWI_TRY(f(user, b, &v));
        g = k * v;
        if (!isfinite(g)) return GW_ENONFINITE;
        phi = b - g;
        if (fabs(phi) <= GWI_EQLIN_RTOL * b) {
            *b_out = b;
            if (iters) *iters = it + 1;
            return GW_OK;
        }
        if (phi < 0.0) lo = b;
        else hi = b;
        if (!isnan(bp) && b != bp) {
            const double slope = (g - gp) / (b - bp); /* g' <= 0 for a monotone V */
            if (slope < 1.0) w = fmin(1.0, fmax(0.02, 1.0 / (1.0 - slope)));
        }
        bn = b + w * (g - b);
        if (!(bn > lo && bn < hi)) bn = 0.5 * (lo + hi);
        if (hi - lo <= GWI_EQLIN_RTOL * hi) { /* bracket exhausted: the fixed point to round-off */
            *b_out = 0.5 * (lo + hi);
            if (iters) *iters = it + 1;
            return GW_OK;
        }
        bp = b, gp = g;
        b = bn;
    }
    return GW_ENOCONV;
}

gw_status gwi_eqlin_solve_vec(gwi_eqlin_vec_fn f, void *user, size_t n, const double *k, double *b_out,
                              unsigned *iters)
{
    double b[6] = {0, 0, 0, 0, 0, 0}, v[6], g[6], res_prev = INFINITY, w = 0.5;
    unsigned it;
    size_t i;
    if (n > 6) return GW_EINVAL;
    if (iters) *iters = 0;
    for (it = 0; it < 4 * GWI_EQLIN_MAX_IT; ++it) {
        double res = 0.0, bmax = 0.0;
        GWI_TRY(f(user, b, v));
        for (i = 0; i < n; ++i) {
            g[i] = k[i] * v[i];
            if (!isfinite(g[i])) return GW_ENONFINITE;
            res = fmax(res, fabs(g[i] - b[i]));
            bmax = fmax(bmax, fmax(b[i], g[i]));
        }
        if (res <= GWI_EQLIN_RTOL * bmax || bmax == 0.0) {
            memcpy(b_out, b, n * sizeof *b);
            if (iters) *iters = it + 1;
            return GW_OK;
        }
        if (it == 0) { /* the first iterate: the undamped motion's damping */
            memcpy(b, g, n * sizeof *b);
            res_prev = res;
            continue;
        }
        if (res > res_prev && w > 1.0 / 64.0) w *= 0.5;
        res_prev = res;
        for (i = 0; i < n; ++i) b[i] += w * (g[i] - b[i]);
    }
    return GW_ENOCONV;
}
