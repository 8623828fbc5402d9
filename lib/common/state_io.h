/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The saved-state container shared by the simulators (gw_sim_save_state,
 * gw_body_sim_save_state): a 40-byte header and a relocatable payload, in
 * native byte order, and the 64-bit FNV-1a hash of fingerprints and
 * checksums. Layout (offsets in bytes):
 *   0  u32 magic (one per simulator kind)
 *   4  u16 format version
 *   6  u16 sizeof(gw_real)
 *   8  u64 total length (header + payload)
 *  16  u64 fingerprint of the creation parameters
 *  24  u64 FNV-1a checksum of the payload
 *  32  u64 reserved (0)
 *  40  payload
 * Runtime tier: no heap, no I/O. Not exported.
 */
#ifndef GW_STATE_IO_H
#define GW_STATE_IO_H

#include <stdint.h>

#include "common/gw_internal.h"

#define GWI_HASH_INIT 0xcbf29ce484222325ull
#define GWI_STATE_HEADER 40u

/** FNV-1a 64 over n bytes: h = gwi_hash(h, bytes, n), starting at GWI_HASH_INIT. */
uint64_t gwi_hash(uint64_t h, const void *p, size_t n);

/** Writes the header of a state of total bytes whose payload (at b +
 *  GWI_STATE_HEADER) is already in place; the checksum is computed here. */
void gwi_state_header_put(unsigned char *b, uint32_t magic, unsigned version, size_t total,
                          uint64_t fingerprint);

/** Checks a saved state of `bytes` bytes against a target needing `need`
 *  bytes with this magic, version and fingerprint. GW_OK; GW_ESIZE (shorter
 *  than a header, truncated, or another configuration's length); GW_EPARSE
 *  (bad magic or reserved word, more bytes than the header says, checksum);
 *  GW_EUNSUP (other version or real precision); GW_EINVAL (fingerprint). */
gw_status gwi_state_header_check(const unsigned char *b, size_t bytes, uint32_t magic,
                                 unsigned version, size_t need, uint64_t fingerprint);

#endif /* GW_STATE_IO_H */
