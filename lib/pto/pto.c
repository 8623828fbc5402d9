/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Power take-off on the precession axis: parameters, the torque law value
 * (linear or sine spring, damping, limiting damping, torque and power
 * ratings; evaluated by gwi_pto_law_eval in pto_internal.h, the only
 * implementation) and the stiffness that tunes the gimbal to a wave
 * frequency, k = I_eps w^2 (I_eps = I + I_gx).
 */
#include <string.h>

#include "pto/pto_internal.h"

gw_status gw_pto_params_init(gw_pto_params *p)
{
    if (!p) return GW_EINVAL;
    memset(p, 0, sizeof *p);
    p->struct_size = sizeof *p;
    p->torque_max = (gw_real)INFINITY;
    return GW_OK;
}


/* Copy of the caller's set (any accepted struct_size) over the defaults, validated. */
static gw_status law_validate(const gw_pto_law *l);

gw_status gwi_pto_params_in(gw_pto_params *dst, const gw_pto_params *src)
{
    gw_pto_law l;
    gw_status st;
    if (!dst || !src) return GW_EINVAL;
    (void)gw_pto_params_init(dst);
    st = gwi_struct_in(dst, sizeof *dst, src, GWI_LAYOUT_SAME(gw_pto_params));
    if (st != GW_OK) return st;
    gwi_pto_law_of(dst, &l); /* the set is valid iff its law is */
    return law_validate(&l);
}

gw_status gw_pto_params_check(const gw_pto_params *p)
{
    gw_pto_params tmp;
    return gwi_pto_params_in(&tmp, p);
}

/* ---- the law ---------------------------------------------------------------- */

gw_status gw_pto_law_init(gw_pto_law *law)
{
    if (!law) return GW_EINVAL;
    memset(law, 0, sizeof *law);
    law->struct_size = sizeof *law;
    law->spring = GW_PTO_SPRING_LINEAR;
    law->torque_max = (gw_real)INFINITY;
    law->power_max = (gw_real)INFINITY;
    law->limit_onset = (gw_real)INFINITY;
    law->limit_inv_span = GWI_R(0.0);
    law->limit_gain = GWI_R(0.0);
    return GW_OK;
}

static gw_status law_validate(const gw_pto_law *l)
{
    if (!GWI_FINITE(l->stiffness) || !GWI_FINITE(l->damping) || isnan(l->torque_max) ||
        isnan(l->power_max) || isnan(l->limit_onset) || !GWI_FINITE(l->limit_inv_span) ||
        !GWI_FINITE(l->limit_gain))
        return GW_ENONFINITE;
    if (l->reactive != 0 && l->reactive != 1) return GW_EINVAL;
    if (l->spring != GW_PTO_SPRING_LINEAR && l->spring != GW_PTO_SPRING_SINE) return GW_EINVAL;
    if (!l->reactive && l->damping < GWI_R(0.0)) return GW_EINVAL;
    if (!(l->torque_max > GWI_R(0.0)) || !(l->power_max > GWI_R(0.0))) return GW_EINVAL;
    if (!(l->limit_onset > GWI_R(0.0)) || l->limit_inv_span < GWI_R(0.0) || l->limit_gain < GWI_R(0.0))
        return GW_EINVAL;
    return GW_OK;
}

gw_status gwi_pto_law_in(gw_pto_law *dst, const gw_pto_law *src)
{
    gw_status st;
    if (!dst || !src) return GW_EINVAL;
    (void)gw_pto_law_init(dst);
    st = gwi_struct_in(dst, sizeof *dst, src, GWI_LAYOUT_SAME(gw_pto_law));
    if (st != GW_OK) return st;
    return law_validate(dst);
}

gw_status gw_pto_law_check(const gw_pto_law *law)
{
    gw_pto_law tmp;
    return gwi_pto_law_in(&tmp, law);
}

void gwi_pto_law_of(const gw_pto_params *p, gw_pto_law *law)
{
    (void)gw_pto_law_init(law);
    law->spring = GW_PTO_SPRING_LINEAR;
    law->reactive = 0;
    law->stiffness = p->stiffness;
    law->damping = p->damping;
    law->torque_max = p->torque_max;
}

gw_status gw_pto_law_from_params(const gw_pto_params *p, gw_pto_law *law)
{
    gw_pto_params lp;
    gw_status st;
    if (!law) return GW_EINVAL;
    st = gwi_pto_params_in(&lp, p);
    if (st != GW_OK) return st;
    gwi_pto_law_of(&lp, law);
    return GW_OK;
}

gw_status gw_pto_law_torque(const gw_pto_law *law, gw_real angle, gw_real rate, gw_real *torque,
                            gw_real *damping_used)
{
    gw_pto_law l;
    gw_real t, c = GWI_R(0.0);
    int sat = 0;
    gw_status st;
    if (!torque) return GW_EINVAL;
    st = gwi_pto_law_in(&l, law);
    if (st != GW_OK) return st;
    if (!GWI_FINITE(angle) || !GWI_FINITE(rate)) return GW_ENONFINITE;
    t = gwi_pto_law_eval(&l, angle, rate, &c, &sat);
    if (!GWI_FINITE(t) || !GWI_FINITE(c)) return GW_ENONFINITE;
    *torque = t;
    if (damping_used) *damping_used = c;
    return GW_OK;
}

gw_status gw_pto_torque(const gw_pto_params *p, gw_real angle, gw_real rate, gw_real *torque)
{
    gw_pto_law l;
    gw_status st;
    if (!torque) return GW_EINVAL;
    st = gw_pto_law_from_params(p, &l);
    if (st != GW_OK) return st;
    return gw_pto_law_torque(&l, angle, rate, torque, NULL);
}

gw_status gw_pto_resonant_stiffness(const gw_gyro_params *g, gw_real omega, gw_real *k)
{
    gw_status st;
    gw_gyro_params lg;
    if (!k) return GW_EINVAL;
    st = gwi_gyro_params_in(&lg, g);
    if (st != GW_OK) return st;
    g = &lg;
    if (!GWI_FINITE(omega)) return GW_ENONFINITE;
    if (omega < GWI_R(0.0)) return GW_EINVAL;
    {
        /* a finite omega and inertia can still overflow (omega 1e300):
           GW_ENONFINITE and *k untouched, never an Inf with GW_OK */
        const gw_real kk = (g->transverse_inertia + g->gimbal_inertia[0]) * omega * omega;
        if (!GWI_FINITE(kk)) return GW_ENONFINITE;
        *k = kk;
    }
    return GW_OK;
}
