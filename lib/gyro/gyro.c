/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Flywheel and gimbal parameters: defaults and full validation (what
 * gw_sim_create checks). The equations that use them live in lib/sim.
 */
#include <string.h>

#include "gyro/gyro_internal.h"

gw_status gw_gyro_params_init(gw_gyro_params *p)
{
    if (!p) return GW_EINVAL;
    memset(p, 0, sizeof *p);
    p->struct_size = sizeof *p;
    p->spin_mode = GW_SPIN_HELD;
    p->model = GW_GYRO_FULL;
    p->precession_limit = (gw_real)INFINITY;
    return GW_OK;
}

static gw_status gyro_validate(const gw_gyro_params *p)
{
    int i;
    if (!GWI_FINITE(p->spin_inertia) || !GWI_FINITE(p->transverse_inertia) ||
        !GWI_FINITE(p->spin_speed))
        return GW_ENONFINITE;
    for (i = 0; i < 3; ++i)
        if (!GWI_FINITE(p->gimbal_inertia[i])) return GW_ENONFINITE;
    if (isnan(p->precession_limit)) return GW_ENONFINITE;
    if (!(p->spin_inertia > GWI_R(0.0)) || p->transverse_inertia < GWI_R(0.0)) return GW_EINVAL;
    for (i = 0; i < 3; ++i)
        if (p->gimbal_inertia[i] < GWI_R(0.0)) return GW_EINVAL;
    /* the precession axis needs inertia: I_eps = I + I_gx > 0 */
    if (!(p->transverse_inertia + p->gimbal_inertia[0] > GWI_R(0.0))) return GW_EINVAL;
    if (p->spin_mode != GW_SPIN_HELD && p->spin_mode != GW_SPIN_FREE) return GW_EINVAL;
    if (p->model != GW_GYRO_FULL && p->model != GW_GYRO_REDUCED && p->model != GW_GYRO_LINEAR)
        return GW_EINVAL;
    if (!(p->precession_limit > GWI_R(0.0))) return GW_EINVAL;
    return GW_OK;
}

/* Copy of the caller's set (any accepted struct_size) over the defaults, validated. */
gw_status gwi_gyro_params_in(gw_gyro_params *dst, const gw_gyro_params *src)
{
    gw_status st;
    if (!dst || !src) return GW_EINVAL;
    (void)gw_gyro_params_init(dst);
    st = gwi_struct_in(dst, sizeof *dst, src, GWI_LAYOUT_SAME(gw_gyro_params));
    if (st != GW_OK) return st;
    return gyro_validate(dst);
}

gw_status gw_gyro_params_check(const gw_gyro_params *p)
{
    gw_gyro_params tmp;
    return gwi_gyro_params_in(&tmp, p);
}

/* 2 J1(x)/x = sum_m (-1)^m (x^2/4)^m / (m! (m+1)!), summed until the terms no
 * longer change the sum (and past the largest term, m > x). */
gw_real gwi_df_ratio(gw_real x)
{
    gw_real q = GWI_R(0.25) * x * x, term = GWI_R(1.0), sum = GWI_R(1.0);
    int m;
    for (m = 0; m < 80; ++m) {
        term = -term * q / ((gw_real)(m + 1) * (gw_real)(m + 2));
        sum += term;
        if (gwi_fabs(term) < GWI_R(1e-17) * gwi_fabs(sum) && (gw_real)m > x) break;
    }
    return sum;
}

gw_status gw_gyro_df_ratio(gw_real eps0, gw_real *ratio)
{
    gw_real r;
    if (!ratio) return GW_EINVAL;
    if (!GWI_FINITE(eps0)) return GW_ENONFINITE;
    if (gwi_fabs(eps0) > GWI_R(4.0) * GWI_R(3.14159265358979323846)) return GW_EINVAL;
    r = gwi_df_ratio(eps0);
    if (!GWI_FINITE(r)) return GW_ENONFINITE;
    *ratio = r;
    return GW_OK;
}
