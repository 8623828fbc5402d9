/*
 * Power take-off on the precession axis: the spring-damper law with torque
 * saturation, T = sat(-k eps - c eps'), and the stiffness that tunes the
 * gimbal to a wave frequency, k = I_eps w^2 (I_eps = I + I_gx).
 */
#include <string.h>

#include "common/gw_internal.h"
#include <gyrowec/pto.h>

gw_status gw_pto_params_init(gw_pto_params *p)
{
    if (!p) return GW_EINVAL;
    memset(p, 0, sizeof *p);
    p->struct_size = sizeof *p;
    p->torque_max = (gw_real)INFINITY;
    return GW_OK;
}

static gw_status pto_validate(const gw_pto_params *p)
{
    if (!GW_FINITE(p->stiffness) || !GW_FINITE(p->damping) || isnan(p->torque_max))
        return GW_ENONFINITE;
    if (p->damping < GW_R(0.0) || !(p->torque_max > GW_R(0.0))) return GW_EINVAL;
    return GW_OK;
}

/* Copy of the caller's set (any accepted struct_size) over the defaults, validated. */
gw_status gwi_pto_params_in(gw_pto_params *dst, const gw_pto_params *src)
{
    gw_status st;
    if (!dst || !src) return GW_EINVAL;
    (void)gw_pto_params_init(dst);
    st = gwi_struct_in(dst, sizeof *dst, src, GWI_LAYOUT_SAME(gw_pto_params));
    if (st != GW_OK) return st;
    return pto_validate(dst);
}

gw_status gw_pto_params_check(const gw_pto_params *p)
{
    gw_pto_params tmp;
    return gwi_pto_params_in(&tmp, p);
}

gw_status gw_pto_torque(const gw_pto_params *p, gw_real angle, gw_real rate, gw_real *torque)
{
    gw_status st;
    gw_real t;
    gw_pto_params lp;
    if (!torque) return GW_EINVAL;
    st = gwi_pto_params_in(&lp, p);
    if (st != GW_OK) return st;
    p = &lp;
    if (!GW_FINITE(angle) || !GW_FINITE(rate)) return GW_ENONFINITE;
    t = -p->stiffness * angle - p->damping * rate;
    if (!GW_FINITE(t)) return GW_ENONFINITE;
    if (t > p->torque_max) t = p->torque_max;
    if (t < -p->torque_max) t = -p->torque_max;
    *torque = t;
    return GW_OK;
}

gw_status gw_pto_resonant_stiffness(const gw_gyro_params *g, gw_real omega, gw_real *k)
{
    gw_status st;
    gw_gyro_params lg;
    if (!k) return GW_EINVAL;
    st = gwi_gyro_params_in(&lg, g);
    if (st != GW_OK) return st;
    g = &lg;
    if (!GW_FINITE(omega)) return GW_ENONFINITE;
    if (omega < GW_R(0.0)) return GW_EINVAL;
    *k = (g->transverse_inertia + g->gimbal_inertia[0]) * omega * omega;
    return GW_OK;
}
