/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Power take-off on the precession axis: parameters, the torque law value
 * (linear or sine spring, damping, limiting damping, torque and power
 * ratings; evaluated by gwi_pto_law_eval in pto_internal.h, the only
 * implementation) and the stiffness that tunes the gimbal to a wave
 * frequency, k = I_eps w^2 (I_eps = I + I_gx).
 * Each check is written once, taking a gw_reason (may be NULL): the plain
 * check passes NULL, its _reason variant the caller's.
 */
#include <string.h>

#include "common/error_private.h"
#include "common/reason_private.h"
#include "pto/pto_internal.h"

gw_status gw_pto_params_init(gw_pto_params *p)
{
    if (!p) return GW_EINVAL;
    memset(p, 0, sizeof *p);
    p->struct_size = sizeof *p;
    p->torque_max = (gw_real)INFINITY;
    return GW_OK;
}

#define PTO_REALS(X, A) X(A, stiffness, 0) X(A, damping, 0) X(A, torque_max, 1)
GWI_REAL_FIELDS(pto_reals, gw_pto_params, "pto.", PTO_REALS);
/* the law's, but for limit_angle ("0: not set", checked after them) */
#define LAW_REALS(X, A)                                                                        \
    X(A, stiffness, 0) X(A, damping, 0) X(A, torque_max, 1) X(A, power_max, 1) X(A, limit_onset, 1) \
    X(A, limit_inv_span, 0) X(A, limit_gain, 0)
GWI_REAL_FIELDS(law_reals, gw_pto_law, "law.", LAW_REALS);
_Static_assert(sizeof(gw_pto_params) <= 256 && sizeof(gw_pto_law) <= 256, "gwi_real_fields offsets");

/* The set's fields in the order the law's check visits them (non-finite
 * first, then ranges), so the status is the one its law would get. */
static gw_status pto_validate(const gw_pto_params *p, gw_reason *why)
{
    GWI_TRY(gwi_check_reals(p, &pto_reals, why));
    if (p->damping < GWI_R(0.0))
        return GWI_WHY(why, GW_EINVAL, "pto.damping", "must be >= 0 (reactive damping: gw_pto_law.reactive)");
    if (!(p->torque_max > GWI_R(0.0))) return GWI_WHY(why, GW_EINVAL, "pto.torque_max", "must be > 0");
    return GW_OK;
}

gw_status gwi_pto_params_in_why(gw_pto_params *dst, const gw_pto_params *src, gw_reason *why)
{
    (void)gw_pto_params_init(dst); /* NULL: GW_EINVAL, nothing written */
    GWI_TRY(GWI_PARAMS_IN(dst, src, GWI_LAYOUT_SAME(gw_pto_params), why, "pto", "pto.struct_size",
                          "must be sizeof(gw_pto_params) (set by gw_pto_params_init)"));
    return pto_validate(dst, why);
}

gw_status gwi_pto_params_in(gw_pto_params *dst, const gw_pto_params *src)
{
    return gwi_pto_params_in_why(dst, src, NULL);
}

gw_status gw_pto_params_check(const gw_pto_params *p)
{
    gw_pto_params tmp;
    return gwi_pto_params_in(&tmp, p);
}

gw_status gw_pto_params_check_reason(const gw_pto_params *pto, gw_reason *why)
{
    gwi_why_clear(why);
    gw_pto_params tmp;
    return gwi_pto_params_in_why(&tmp, pto, why);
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
    law->limit_angle = GWI_R(0.0);
    return GW_OK;
}

/* v0.2's layout of gw_pto_law (no limit_angle), still accepted: its callers
 * set limit_inv_span by hand. In the float build it has the same sizeof as
 * today's (limit_angle sits in its tail padding, which v0.2's
 * gw_pto_law_init zeroed: 0 = unset, the v0.2 meaning). */
typedef struct gwi_pto_law_v020 {
    size_t struct_size;
    gw_pto_spring spring;
    int reactive;
    gw_real stiffness, damping, torque_max, power_max, limit_onset, limit_inv_span, limit_gain;
} gwi_pto_law_v020;

void gwi_pto_law_derive(gw_pto_law *l)
{
    if (l->limit_angle != GWI_R(0.0)) l->limit_inv_span = GWI_R(1.0) / (l->limit_angle - l->limit_onset);
}

#define LAW_RANGES(X, A)                                                                   \
    X(A, torque_max, GWI_B_0 | GWI_B_X, GWI_B_INF, "must be > 0")                           \
    X(A, power_max, GWI_B_0 | GWI_B_X, GWI_B_INF, "must be > 0")                            \
    X(A, limit_onset, GWI_B_0 | GWI_B_X, GWI_B_INF, "must be > 0 or INFINITY")              \
    X(A, limit_inv_span, GWI_B_0, GWI_B_INF, "must be >= 0")                                \
    X(A, limit_gain, GWI_B_0, GWI_B_INF, "must be >= 0")
GWI_REAL_RANGES(law_ranges, gw_pto_law, "law.", LAW_RANGES);

static gw_status law_validate(const gw_pto_law *l, gw_reason *why)
{
    GWI_TRY(gwi_check_reals(l, &law_reals, why));
    if (!GWI_FINITE(l->limit_angle))
        return GWI_WHY(why, GW_ENONFINITE, "law.limit_angle", "must be finite (0: not set)");
    if (l->reactive != 0 && l->reactive != 1) return GWI_WHY(why, GW_EINVAL, "law.reactive", "must be 0 or 1");
    if (l->spring != GW_PTO_SPRING_LINEAR && l->spring != GW_PTO_SPRING_SINE)
        return GWI_WHY(why, GW_EINVAL, "law.spring", "must be GW_PTO_SPRING_LINEAR or GW_PTO_SPRING_SINE");
    if (!l->reactive && l->damping < GWI_R(0.0))
        return GWI_WHY(why, GW_EINVAL, "law.damping", "must be >= 0 unless law.reactive = 1");
    GWI_TRY(gwi_check_ranges(l, &law_ranges, 0, 5, why));
    if (l->limit_angle != GWI_R(0.0) && !(l->limit_angle > l->limit_onset))
        return GWI_WHY(why, GW_EINVAL, "law.limit_angle", "must be > law.limit_onset, or 0 (not set)");
    return GW_OK;
}

gw_status gwi_pto_law_in_why(gw_pto_law *dst, const gw_pto_law *src, gw_reason *why)
{
    (void)gw_pto_law_init(dst); /* NULL: GW_EINVAL, nothing written */
    GWI_TRY(GWI_PARAMS_IN(dst, src, GWI_LAYOUT_V010(gwi_pto_law_v020, limit_gain), why, "law",
                          "law.struct_size", "must be sizeof(gw_pto_law) (set by gw_pto_law_init)"));
    GWI_TRY(law_validate(dst, why));
    gwi_pto_law_derive(dst);
    /* L - x0 so small that 1/(L - x0) overflows (float) */
    if (!GWI_FINITE(dst->limit_inv_span))
        return GWI_WHY(why, GW_ENONFINITE, "law.limit_angle", "too close to law.limit_onset: 1/(L - x0) overflows");
    return GW_OK;
}

gw_status gwi_pto_law_in(gw_pto_law *dst, const gw_pto_law *src)
{
    return gwi_pto_law_in_why(dst, src, NULL);
}

gw_status gw_pto_law_check(const gw_pto_law *law)
{
    gw_pto_law tmp;
    return gwi_pto_law_in(&tmp, law);
}

gw_status gw_pto_law_check_reason(const gw_pto_law *law, gw_reason *why)
{
    gwi_why_clear(why);
    gw_pto_law tmp;
    return gwi_pto_law_in_why(&tmp, law, why);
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
    if (!law) return GW_EINVAL;
    GWI_TRY(gwi_pto_params_in(&lp, p));
    gwi_pto_law_of(&lp, law);
    return GW_OK;
}

gw_status gw_pto_law_torque(const gw_pto_law *law, gw_real angle, gw_real rate, gw_real *torque,
                            gw_real *damping_used)
{
    gw_pto_law l;
    gw_real t, c = GWI_R(0.0);
    int sat = 0;
    if (!torque) return GW_EINVAL;
    GWI_TRY(gwi_pto_law_in(&l, law));
    if (!GWI_FINITE(angle) || !GWI_FINITE(rate)) return GW_ENONFINITE;
    t = GWI_PTO_LAW_EVAL_COLD(&l, angle, rate, &c, &sat);
    if (!GWI_FINITE(t) || !GWI_FINITE(c)) return GW_ENONFINITE;
    *torque = t;
    if (damping_used) *damping_used = c;
    return GW_OK;
}

gw_status gw_pto_torque(const gw_pto_params *p, gw_real angle, gw_real rate, gw_real *torque)
{
    gw_pto_law l;
    if (!torque) return GW_EINVAL;
    GWI_TRY(gw_pto_law_from_params(p, &l));
    return gw_pto_law_torque(&l, angle, rate, torque, NULL);
}

gw_status gw_pto_resonant_stiffness(const gw_gyro_params *g, gw_real omega, gw_real *k)
{
    gw_gyro_params lg;
    if (!k) return GW_EINVAL;
    GWI_TRY(gwi_gyro_params_in(&lg, g));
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

gw_real gwi_pto_law_eval_call(const gw_pto_law *l, gw_real e, gw_real ed, gw_real *ceff, int *sat)
{
    return gwi_pto_law_eval(l, e, ed, ceff, sat);
}

#ifdef __OPTIMIZE_SIZE__
/* not inlined into gwi_pto_law_eval_call above either: one copy (flash) */
__attribute__((noinline)) gw_real gwi_pto_law_damping(const gw_pto_law *l, gw_real ae)
{
    return gwi_pto_law_damping_inl(l, ae);
}
#endif
