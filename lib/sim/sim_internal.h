/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Test hooks of the simulator (internal, not exported from the shared
 * library). They exist so tests can prove properties that the public API
 * cannot reach: which radiation stepping form was chosen, and a deliberately
 * inconsistent gyroscopic coupling that must break the power bound.
 */
#ifndef GW_SIM_INTERNAL_H
#define GW_SIM_INTERNAL_H

#include <gyrowec/sim.h>

#include "engine/engine.h"

/** Test flag: REDUCED model with cos(eps) on the hull side only (the gimbal
 *  gets -H delta' without cos eps, as with the paper's Eq. 21 on one side).
 *  Not power conserving: it creates H eps' delta' (cos eps - 1) > 0. */
#define GWI_SIM_TEST_ONE_SIDED_COS 1u

/** The internal model id the flag selects (REDUCED simulators only): the
 *  right-hand side tests no flags, it dispatches on the model. */
#define GWI_SIM_MODEL_ONE_SIDED_COS 100

/** GW_OK if s is a live simulator; GW_EINVAL (NULL); GW_ESTATE (not a
 *  simulator: zeroed, freed, or a block copied with memcpy). */
gw_status gwi_sim_live(const gw_sim *s);

/** Attach (fn non-NULL, law in effect = *initial until the next step) or
 *  detach (fn NULL: back to the told law) a law source. GW_EINVAL,
 *  GW_ESTATE (not live, or no gyro). The simulator knows nothing else of it. */
gw_status gwi_sim_set_law_source(gw_sim *s, gwi_law_fn fn, void *user, const gw_pto_law *initial);

/** Sets test flags (0 = normal physics) on a REDUCED simulator (no effect
 *  on the others). Returns GW_EINVAL for s NULL, GW_ESTATE if not live. */
gw_status gwi_sim_set_test_flags(gw_sim *s, unsigned flags);

/** 1 if the radiation is stepped block by block (modal), 0 if dense, -1 if s invalid. */
int gwi_sim_radiation_modal(const gw_sim *s);

#endif /* GW_SIM_INTERNAL_H */
