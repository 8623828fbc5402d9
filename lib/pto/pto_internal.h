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

/* Evaluates the law at (e, ed). *ceff receives c(eps); *sat is set to 1 when
 * a rating clips the torque (left alone otherwise). */
static inline gw_real gwi_pto_law_eval(const gw_pto_law *l, gw_real e, gw_real ed, gw_real *ceff,
                                       int *sat)
{
    gw_real c = l->damping, T, ae = gwi_fabs(e);
    if (ae > l->limit_onset) {
        gw_real u = (ae - l->limit_onset) * l->limit_inv_span;
        c = c * (GWI_R(1.0) + l->limit_gain * u * u * u);
    }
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

/** Copy of a caller's law (any accepted struct_size), validated. */
gw_status gwi_pto_law_in(gw_pto_law *dst, const gw_pto_law *src);

/** The law of a validated gw_pto_params (no checks). */
void gwi_pto_law_of(const gw_pto_params *p, gw_pto_law *law);

#endif /* GW_PTO_INTERNAL_H */
