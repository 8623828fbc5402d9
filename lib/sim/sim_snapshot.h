/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Internal hooks of the simulator for state save/restore (sim_io.c). They
 * live in sim_snapshot.c, which includes sim_impl.h so that they
 * see struct gw_sim; sim_io.c adds the header, checksum and the public API.
 * Not exported from the shared library.
 */
#ifndef GW_SIM_SNAPSHOT_H
#define GW_SIM_SNAPSHOT_H

#include <stdint.h>
#include <gyrowec/sim.h>

/** 1 if a law source (the controller glue) is attached (its state is not part of a snapshot). */
int gwi_sim_has_controller(const gw_sim *s);

/** Bytes of the payload of a snapshot of s (struct + wave phasors). */
size_t gwi_sim_payload_size(const gw_sim *s);

/** 64-bit FNV-1a fingerprint of the creation constants of s (hull,
 *  radiation, gyro, wave, dt, initial state, precision, layout size). */
uint64_t gwi_sim_fingerprint(const gw_sim *s);

/** Writes the payload (gwi_sim_payload_size bytes, no pointers) to dst. */
void gwi_sim_payload_write(const gw_sim *s, unsigned char *dst);

/** Checks a payload of gwi_sim_payload_size(s) bytes against s (same
 *  creation constants, sane dynamic fields) and, if it passes, makes it the
 *  state of s. GW_OK; GW_EINVAL (other parameters); GW_EPARSE (insane
 *  contents). s unchanged on failure. */
gw_status gwi_sim_payload_read(gw_sim *s, const unsigned char *src);

#endif /* GW_SIM_SNAPSHOT_H */
