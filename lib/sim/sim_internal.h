/*
 * Test hooks of the simulator (internal, not exported from the shared
 * library). They exist so tests can prove properties that the public API
 * cannot reach: which radiation stepping form was chosen, and a deliberately
 * inconsistent gyroscopic coupling that must break the power bound.
 */
#ifndef GW_SIM_INTERNAL_H
#define GW_SIM_INTERNAL_H

#include <gyrowec/sim.h>

/** Test flag: REDUCED model with cos(eps) on the hull side only (the gimbal
 *  gets -H delta' without cos eps, as with the paper's Eq. 21 on one side).
 *  Not power conserving: it creates H eps' delta' (cos eps - 1) > 0. */
#define GWI_SIM_TEST_ONE_SIDED_COS 1u

/** Sets test flags (0 = normal physics). Returns GW_EINVAL for s NULL. */
gw_status gwi_sim_set_test_flags(gw_sim *s, unsigned flags);

/** 1 if the radiation is stepped block by block (modal), 0 if dense, -1 if s invalid. */
int gwi_sim_radiation_modal(const gw_sim *s);

#endif /* GW_SIM_INTERNAL_H */
