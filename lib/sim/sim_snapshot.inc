/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * State snapshot hooks (declared in sim_snapshot.h), included at the end of
 * sim.c so that they see struct gw_sim. The payload is the struct itself
 * with its pointers and identity fields cleared (magic, heap, wave, ctrl),
 * followed by the wave phasors: relocatable. Restoring checks the creation
 * constants against the target (fingerprint recomputed from the payload's
 * own fields, not just the header's) and the dynamic fields that bound
 * loops (ny, nsub), then copies everything but the target's pointers.
 */
#include "sim/sim_snapshot.h"

#define GWI_FNV_PRIME 0x100000001b3ull

uint64_t gwi_sim_hash(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    size_t i;
    for (i = 0; i < n; ++i) {
        h ^= b[i];
        h *= GWI_FNV_PRIME;
    }
    return h;
}

/* Fingerprint of the creation constants of s; the wave components are read
 * from wave_bytes (payload layout, possibly unaligned) when given, from
 * s->wave otherwise. Hashed as a few arrays (compact code on firmware). */
static uint64_t fingerprint_of(const gw_sim *s, const unsigned char *wave_bytes)
{
    uint64_t h = GWI_SIM_HASH_INIT;
    size_t i, n = s->nrad > GW_MAX_RAD_ORDER ? GW_MAX_RAD_ORDER : s->nrad;
    const size_t na = s->modal ? 4 * s->npairs + (n - 2 * s->npairs) : n * n;
    const size_t z[9] = {sizeof(gw_sim), sizeof(gw_real), s->nrad, s->npairs, s->nwave,
                         (size_t)s->modal, (size_t)s->has_gyro, (size_t)s->model, (size_t)s->spin_mode};
    const gw_real r[10] = {s->dt, s->m0, s->g, s->bv, s->J, s->ieps, s->ia, s->iz, s->omega_held, s->limit};
    h = gwi_sim_hash(h, z, sizeof z);
    h = gwi_sim_hash(h, r, sizeof r);
    h = gwi_sim_hash(h, s->ra, (na <= GW_MAX_RAD_ORDER * GW_MAX_RAD_ORDER ? na : 0) * sizeof(gw_real));
    h = gwi_sim_hash(h, s->rb, n * sizeof(gw_real));
    h = gwi_sim_hash(h, s->rc, n * sizeof(gw_real));
    h = gwi_sim_hash(h, s->y0, sizeof s->y0);
    for (i = 0; i < s->nwave; ++i) {
        gwi_wave_comp w;
        gw_real c[3];
        if (wave_bytes) memcpy(&w, wave_bytes + i * sizeof w, sizeof w);
        else w = s->wave[i];
        c[0] = w.amp;
        c[1] = w.omega;
        c[2] = w.phase;
        h = gwi_sim_hash(h, c, sizeof c);
    }
    return h;
}

int gwi_sim_live(const gw_sim *s) { return valid(s); }

int gwi_sim_has_controller(const gw_sim *s) { return valid(s) && s->ctrl != NULL; }

size_t gwi_sim_payload_size(const gw_sim *s)
{
    return sizeof(gw_sim) + s->nwave * sizeof(gwi_wave_comp);
}

uint64_t gwi_sim_fingerprint(const gw_sim *s) { return fingerprint_of(s, NULL); }

void gwi_sim_payload_write(const gw_sim *s, unsigned char *dst)
{
    gw_sim c;
    memcpy(&c, s, sizeof c);
    c.magic = 0;
    c.heap = 0;
    c.wave = NULL;
    c.ctrl = NULL;
    memcpy(dst, &c, sizeof c);
    if (s->nwave) memcpy(dst + sizeof c, s->wave, s->nwave * sizeof(gwi_wave_comp));
}

gw_status gwi_sim_payload_read(gw_sim *s, const unsigned char *src)
{
    gw_sim c;
    const unsigned char *wb = src + sizeof c;
    memcpy(&c, src, sizeof c);
    if (c.magic != 0 || c.heap != 0 || c.nwave != s->nwave || c.nrad != s->nrad ||
        c.nrad > GW_MAX_RAD_ORDER || 2 * c.npairs > c.nrad)
        return c.magic != 0 || c.heap != 0 ? GW_EPARSE : GW_EINVAL;
    if (fingerprint_of(&c, wb) != fingerprint_of(s, NULL)) return GW_EINVAL;
    if (c.ny != Y_X + c.nrad || c.nsub > GWI_STOP_MAXSUB || (c.stopped != 0 && c.stopped != 1) ||
        (c.has_fric != 0 && c.has_fric != 1))
        return GW_EPARSE;
    c.magic = s->magic;
    c.heap = s->heap;
    c.wave = s->wave;
    c.ctrl = s->ctrl;
    memcpy(s, &c, sizeof c);
    if (s->nwave) memcpy(s->wave, wb, s->nwave * sizeof(gwi_wave_comp));
    return GW_OK;
}
