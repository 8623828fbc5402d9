/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Flywheel and gimbal parameters: defaults and full validation (what
 * gw_sim_create checks). The equations that use them live in lib/sim.
 */
#include <string.h>

#include "common/error_private.h"
#include "common/reason_private.h"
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

/* The finite fields, in check order (gwi_check_reals). */
#define GYRO_REALS(X, A)                                                                      \
    X(A, spin_inertia, 0) X(A, transverse_inertia, 0) X(A, spin_speed, 0) X(A, gimbal_inertia[0], 0) \
    X(A, gimbal_inertia[1], 0) X(A, gimbal_inertia[2], 0)
GWI_REAL_FIELDS(gyro_reals, gw_gyro_params, "gyro.", GYRO_REALS);
_Static_assert(sizeof(gw_gyro_params) <= 256, "gwi_real_fields offsets");

/* Non-finite first, then ranges (the plain check's statuses); fields
 * relative to the argument "gyro" (gw_sim_create's and gw_control_create's). */
static gw_status gyro_validate(const gw_gyro_params *p, gw_reason *why)
{
    static const char *const gimbal[3] = {GWI_REASON_STR("gyro.gimbal_inertia[0]"),
                                          GWI_REASON_STR("gyro.gimbal_inertia[1]"),
                                          GWI_REASON_STR("gyro.gimbal_inertia[2]")};
    int i;
    GWI_TRY(gwi_check_reals(p, &gyro_reals, why));
    if (isnan(p->precession_limit))
        return GWI_WHY(why, GW_ENONFINITE, "gyro.precession_limit", "must not be NaN (INFINITY: no end stop)");
    if (!(p->spin_inertia > GWI_R(0.0))) return GWI_WHY(why, GW_EINVAL, "gyro.spin_inertia", "must be > 0");
    if (p->transverse_inertia < GWI_R(0.0))
        return GWI_WHY(why, GW_EINVAL, "gyro.transverse_inertia", "must be >= 0");
    for (i = 0; i < 3; ++i)
        if (p->gimbal_inertia[i] < GWI_R(0.0))
            return gwi_why_set(why, GW_EINVAL, gimbal[i], GWI_REASON_STR("must be >= 0"));
    /* the precession axis needs inertia: I_eps = I + I_gx > 0 */
    if (!(p->transverse_inertia + p->gimbal_inertia[0] > GWI_R(0.0)))
        return GWI_WHY(why, GW_EINVAL, "gyro.transverse_inertia",
                       "transverse_inertia + gimbal_inertia[0] (the precession inertia) must be > 0");
    if (p->spin_mode != GW_SPIN_HELD && p->spin_mode != GW_SPIN_FREE)
        return GWI_WHY(why, GW_EINVAL, "gyro.spin_mode", "must be GW_SPIN_HELD or GW_SPIN_FREE");
    if (p->model != GW_GYRO_FULL && p->model != GW_GYRO_REDUCED && p->model != GW_GYRO_LINEAR)
        return GWI_WHY(why, GW_EINVAL, "gyro.model", "must be GW_GYRO_FULL, GW_GYRO_REDUCED or GW_GYRO_LINEAR");
    if (!(p->precession_limit > GWI_R(0.0)))
        return GWI_WHY(why, GW_EINVAL, "gyro.precession_limit", "must be > 0 (INFINITY: no end stop)");
    return GW_OK;
}

gw_status gwi_gyro_params_in_why(gw_gyro_params *dst, const gw_gyro_params *src, gw_reason *why)
{
    (void)gw_gyro_params_init(dst); /* NULL: GW_EINVAL, nothing written */
    GWI_TRY(GWI_PARAMS_IN(dst, src, GWI_LAYOUT_SAME(gw_gyro_params), why, "gyro",
                          "gyro.struct_size", "must be sizeof(gw_gyro_params) (set by gw_gyro_params_init)"));
    return gyro_validate(dst, why);
}

/* Copy of the caller's set (any accepted struct_size) over the defaults, validated. */
gw_status gwi_gyro_params_in(gw_gyro_params *dst, const gw_gyro_params *src)
{
    return gwi_gyro_params_in_why(dst, src, NULL);
}

gw_status gw_gyro_params_check(const gw_gyro_params *p)
{
    gw_gyro_params tmp;
    return gwi_gyro_params_in(&tmp, p);
}

gw_status gw_gyro_params_check_reason(const gw_gyro_params *gyro, gw_reason *why)
{
    gwi_why_clear(why);
    gw_gyro_params tmp;
    return gwi_gyro_params_in_why(&tmp, gyro, why);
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
