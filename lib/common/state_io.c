/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The saved-state header and hash shared by lib/sim and lib/body
 * (state_io.h): one copy of the format rules.
 */
#include <string.h>

#include "common/state_io.h"

#define GWI_FNV_PRIME 0x100000001b3ull

uint64_t gwi_hash(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    size_t i;
    for (i = 0; i < n; ++i) {
        h ^= b[i];
        h *= GWI_FNV_PRIME;
    }
    return h;
}

static uint64_t get_u64(const unsigned char *p)
{
    uint64_t v;
    memcpy(&v, p, sizeof v);
    return v;
}

void gwi_state_header_put(unsigned char *b, uint32_t magic, unsigned version, size_t total,
                          uint64_t fingerprint)
{
    const uint16_t ver = (uint16_t)version, rs = (uint16_t)sizeof(gw_real);
    const uint64_t len = (uint64_t)total, zero = 0u;
    const uint64_t sum = gwi_hash(GWI_HASH_INIT, b + GWI_STATE_HEADER, total - GWI_STATE_HEADER);
    memcpy(b + 0, &magic, 4);
    memcpy(b + 4, &ver, 2);
    memcpy(b + 6, &rs, 2);
    memcpy(b + 8, &len, 8);
    memcpy(b + 16, &fingerprint, 8);
    memcpy(b + 24, &sum, 8);
    memcpy(b + 32, &zero, 8);
}

gw_status gwi_state_header_check(const unsigned char *b, size_t bytes, uint32_t magic,
                                 unsigned version, size_t need, uint64_t fingerprint)
{
    uint32_t m;
    uint16_t ver, rs;
    if (bytes < GWI_STATE_HEADER) return GW_ESIZE;
    memcpy(&m, b, 4);
    memcpy(&ver, b + 4, 2);
    memcpy(&rs, b + 6, 2);
    if (m != magic || get_u64(b + 32) != 0u) return GW_EPARSE;
    if (ver != version || rs != sizeof(gw_real)) return GW_EUNSUP;
    if (get_u64(b + 8) > (uint64_t)bytes) return GW_ESIZE;  /* truncated */
    if (get_u64(b + 8) != (uint64_t)bytes) return GW_EPARSE; /* header and length disagree */
    if (bytes != need) return GW_ESIZE;                      /* another configuration */
    if (get_u64(b + 16) != fingerprint) return GW_EINVAL;
    if (get_u64(b + 24) != gwi_hash(GWI_HASH_INIT, b + GWI_STATE_HEADER, need - GWI_STATE_HEADER))
        return GW_EPARSE;
    return GW_OK;
}
