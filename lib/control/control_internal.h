/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Private interface of the PTO controller shared with its simulator glue
 * (control_sim.c): the once-per-sample adaptation and the law in effect, a
 * gw_pto_law evaluated by the one implementation in pto/pto_internal.h.
 */
#ifndef GW_CONTROL_INTERNAL_H
#define GW_CONTROL_INTERNAL_H

#include "common/gw_internal.h"
#include "pto/pto_internal.h"
#include <gyrowec/control.h>

/** GW_OK if c is a live controller; GW_EINVAL (NULL); GW_ESTATE (not a
 *  controller: zeroed, freed, or a copy of one made with memcpy). */
gw_status gwi_control_live(const gw_control *c);

/** Adaptation step (no argument checks beyond finiteness; t must increase).
 *  Returns GW_OK, GW_EINVAL (t not increasing) or GW_ENONFINITE. */
gw_status gwi_control_adapt(gw_control *c, gw_real t, gw_real eps, gw_real eps_dot, gw_real pitch_rate);

/** As gwi_control_adapt, told the interval dt [s] since the previous sample
 *  (> 0; ignored on the first) instead of forming it from t: the float
 *  build's simulators pass their exact step (a float t = k dt stops
 *  increasing after 1.5 days at dt 0.01). t is still recorded and must not
 *  decrease (GW_EINVAL). */
gw_status gwi_control_adapt_dt(gw_control *c, gw_real t, gw_real dt, gw_real eps, gw_real eps_dot,
                               gw_real pitch_rate);

/** The law currently in effect. */
const gw_pto_law *gwi_control_law_get(const gw_control *c);

#endif /* GW_CONTROL_INTERNAL_H */
