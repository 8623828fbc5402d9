/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Law sources of the six-DOF body (internal, not exported): the hook the
 * controller glue (lib/control/control_body.c) uses, as gwi_sim_set_law_source
 * for gw_sim. The body has no dependency on lib/control.
 */
#ifndef GW_BODY_INTERNAL_H
#define GW_BODY_INTERNAL_H

#include <gyrowec/body.h>

/** What a unit's law source sees at the start of each step: time, the
 *  unit's precession and rate, and the hull angular velocity on the unit's
 *  q axis (the mount's second column; the pitch rate for an identity mount). */
typedef struct gwi_body_sample {
    gw_real t, pitch_rate, precession, precession_rate;
    int restart; /* 1 on the first step after gw_body_sim_reset() */
} gwi_body_sample;

/** A unit's law source: sets *law to the law for the step about to be taken
 *  (the pointed law must stay unchanged until the next call); a status other
 *  than GW_OK stops gw_body_sim_step with that status. */
typedef gw_status (*gwi_body_law_fn)(void *user, const gwi_body_sample *x, const gw_pto_law **law);

/** Attach (fn non-NULL, law in effect = *initial until the next step) or
 *  detach (fn NULL: back to the told law) unit u's law source.
 *  GW_EINVAL (s NULL; fn without initial), GW_ESTATE (not live), GW_ESIZE
 *  (u out of range). */
gw_status gwi_body_set_law_source(gw_body_sim *s, size_t u, gwi_body_law_fn fn, void *user,
                                  const gw_pto_law *initial);

#endif /* GW_BODY_INTERNAL_H */
