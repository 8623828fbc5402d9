/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The PTO torque law's only implementation, inline so that the simulator
 * evaluates it at every RK4 stage without a call (lib/sim, lib/control and
 * the six-DOF units use it). The law must be valid (gw_pto_law_check).
 */
#ifndef GW_PTO_INTERNAL_H
#define GW_PTO_INTERNAL_H

#include "common/gw_internal.h"
#include <gyrowec/pto.h>

/* The limiting damping c(|eps|) = c (1 + g_L u^3), u = max(0, (ae - x0) / (L - x0)),
 * at |eps| = ae: the library's one copy of the formula (the law below, the
 * simulators' substep rule in engine/engine.h). Inline; in a size build
 * (__OPTIMIZE_SIZE__) its callers share one out-of-line copy in pto.c
 * (the same operations: the same bits). */
#ifdef __OPTIMIZE_SIZE__
gw_real gwi_pto_law_damping(const gw_pto_law *l, gw_real ae);
#else
#  define gwi_pto_law_damping gwi_pto_law_damping_inl
#endif
static inline gw_real gwi_pto_law_damping_inl(const gw_pto_law *l, gw_real ae)
{
    gw_real c = l->damping;
    if (ae > l->limit_onset) {
        gw_real u = (ae - l->limit_onset) * l->limit_inv_span;
        c = c * (GWI_R(1.0) + l->limit_gain * u * u * u);
    }
    return c;
}

/* Evaluates the law at (e, ed). *ceff receives c(eps); *sat is set to 1 when
 * a rating clips the torque (left alone otherwise). */
static inline gw_real gwi_pto_law_eval(const gw_pto_law *l, gw_real e, gw_real ed, gw_real *ceff,
                                       int *sat)
{
    gw_real c = gwi_pto_law_damping(l, gwi_fabs(e)), T;
    T = (l->spring == GW_PTO_SPRING_SINE ? -l->stiffness * gwi_sin(e) : -l->stiffness * e) - c * ed;
    if (T > l->torque_max) {
        T = l->torque_max;
        *sat = 1;
    } else if (T < -l->torque_max) {
        T = -l->torque_max;
        *sat = 1;
    }
    if (gwi_fabs(T * ed) > l->power_max) {
        T = (T > GWI_R(0.0) ? l->power_max : -l->power_max) / gwi_fabs(ed);
        *sat = 1;
    }
    *ceff = c;
    return T;
}

/* gwi_pto_law_eval out of line (pto.c): the one copy that the callers off
 * the simulators' RK4 path (gw_pto_law_torque, lib/control) share in a
 * size build (-Os, __OPTIMIZE_SIZE__); they inline gwi_pto_law_eval
 * otherwise. The same operations: the same bits either way. */
gw_real gwi_pto_law_eval_call(const gw_pto_law *l, gw_real e, gw_real ed, gw_real *ceff, int *sat);
#ifdef __OPTIMIZE_SIZE__
#  define GWI_PTO_LAW_EVAL_COLD gwi_pto_law_eval_call
#else
#  define GWI_PTO_LAW_EVAL_COLD gwi_pto_law_eval
#endif

/** Copy of a caller's law (any accepted struct_size), validated, with
 *  limit_inv_span derived from limit_angle when that is set (not 0)
 *  (gwi_pto_law_derive). Every call that accepts a law goes through it. */
gw_status gwi_pto_law_in(gw_pto_law *dst, const gw_pto_law *src);
/** As gwi_pto_law_in; why (may be NULL) names the field ("law.damping"). */
gw_status gwi_pto_law_in_why(gw_pto_law *dst, const gw_pto_law *src, gw_reason *why);

/** limit_inv_span = 1 / (limit_angle - limit_onset) when limit_angle is
 *  set (not 0; the one place the library forms it); left alone otherwise. */
void gwi_pto_law_derive(gw_pto_law *l);

/** As gwi_pto_params_in (gw_internal.h); why (may be NULL) names the field ("pto.damping"). */
gw_status gwi_pto_params_in_why(gw_pto_params *dst, const gw_pto_params *src, gw_reason *why);

/** The law of a validated gw_pto_params (no checks). */
void gwi_pto_law_of(const gw_pto_params *p, gw_pto_law *law);

#endif /* GW_PTO_INTERNAL_H */
