/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Law sources of the six-DOF body (internal, not exported): the hook the
 * controller glue (lib/control/control_body.c) uses, as gwi_sim_set_law_source
 * for gw_sim. The body has no dependency on lib/control.
 */
#ifndef GW_BODY_INTERNAL_H
#define GW_BODY_INTERNAL_H

#include <gyrowec/body.h>

#include "engine/engine.h" /* gwi_law_fn, gwi_law_sample: the law-source contract of both simulators */

/** Attach (fn non-NULL, law in effect = *initial until the next step) or
 *  detach (fn NULL: back to the told law) unit u's law source.
 *  GW_EINVAL (s NULL; fn without initial), GW_ESTATE (not live), GW_ESIZE
 *  (u out of range). */
gw_status gwi_body_set_law_source(gw_body_sim *s, size_t u, gwi_law_fn fn, void *user,
                                  const gw_pto_law *initial);

#endif /* GW_BODY_INTERNAL_H */
