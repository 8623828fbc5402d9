/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The simulator's saved states (sim_snapshot.c, which includes sim_impl.h
 * so that it sees struct gw_sim): its table of callbacks for the
 * saved-state frame of engine/engine_io.h; sim_io.c's public calls use it.
 * Not exported from the shared library.
 */
#ifndef GW_SIM_SNAPSHOT_H
#define GW_SIM_SNAPSHOT_H

#include "engine/engine_io.h"

/** Saved states of a gw_sim: magic "gwSS" (0x53537767), GW_SIM_STATE_VERSION;
 *  the payload is the struct with its pointers and identity fields cleared,
 *  then the wave phasors; restoring checks the payload's own creation
 *  constants and the dynamic fields that bound loops, then copies
 *  everything but the target's pointers (sim_snapshot.c). */
extern const gwi_state_model gwi_sim_state_model;

#endif /* GW_SIM_SNAPSHOT_H */
