/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * State snapshot hooks (declared in sim_snapshot.h) for sim_io.c. The
 * payload is the struct itself with its pointers and identity fields
 * cleared (magic, self, heap, wave, law source), followed by the wave phasors: relocatable. Restoring checks the creation
 * constants against the target (fingerprint recomputed from the payload's
 * own fields, not just the header's) and the dynamic fields that bound
 * loops (ny, nsub), then copies everything but the target's pointers.
 */
#include <stddef.h>

#include "common/state_io.h"
#include "sim/sim_impl.h"
#include "sim/sim_snapshot.h"

/* The creation constants of a simulator, as (offset, size) in struct gw_sim:
 * a table keeps the code small on firmware. */
#define GWI_FP_FIELD(f) {(unsigned short)offsetof(gw_sim, f), (unsigned short)sizeof(((gw_sim *)0)->f)}
static const struct {
    unsigned short off, len;
} gwi_fp_fields[] = {GWI_FP_FIELD(dt),       GWI_FP_FIELD(m0),        GWI_FP_FIELD(g),
                     GWI_FP_FIELD(bv),       GWI_FP_FIELD(nrad),      GWI_FP_FIELD(npairs),
                     GWI_FP_FIELD(modal),    GWI_FP_FIELD(has_gyro),  GWI_FP_FIELD(model),
                     GWI_FP_FIELD(spin_mode), GWI_FP_FIELD(J),        GWI_FP_FIELD(ieps),
                     GWI_FP_FIELD(ia),       GWI_FP_FIELD(iz),        GWI_FP_FIELD(omega_held),
                     GWI_FP_FIELD(limit),    GWI_FP_FIELD(y0),        GWI_FP_FIELD(nwave)};
#undef GWI_FP_FIELD

/* Fingerprint of the creation constants of s (the table above, the
 * radiation matrices and the wave components); the components are read
 * from wave_bytes (payload layout, possibly unaligned) when given, from
 * s->wave otherwise. */
static uint64_t fingerprint_of(const gw_sim *s, const unsigned char *wave_bytes)
{
    uint64_t h = GWI_HASH_INIT;
    const size_t layout[2] = {sizeof(gw_sim), sizeof(gw_real)};
    size_t i, n = s->nrad > GW_MAX_RAD_ORDER ? GW_MAX_RAD_ORDER : s->nrad;
    size_t na = s->modal ? 4 * s->npairs + (n - 2 * s->npairs) : n * n;
    if (na > GW_MAX_RAD_ORDER * GW_MAX_RAD_ORDER) na = 0;
    h = gwi_hash(h, layout, sizeof layout);
    for (i = 0; i < sizeof gwi_fp_fields / sizeof gwi_fp_fields[0]; ++i)
        h = gwi_hash(h, (const unsigned char *)s + gwi_fp_fields[i].off, gwi_fp_fields[i].len);
    h = gwi_hash(h, s->ra, na * sizeof(gw_real));
    h = gwi_hash(h, s->rb, n * sizeof(gw_real));
    h = gwi_hash(h, s->rc, n * sizeof(gw_real));
    for (i = 0; i < s->nwave; ++i) {
        gwi_wave_comp w;
        if (wave_bytes) memcpy(&w, wave_bytes + i * sizeof w, sizeof w);
        else w = s->wave[i];
        /* amp, omega, phase: the first three members, no padding between */
        h = gwi_hash(h, &w.amp, 3 * sizeof(gw_real));
    }
    return h;
}

int gwi_sim_has_controller(const gw_sim *s) { return gwi_sim_live(s) == GW_OK && s->law_fn != NULL; }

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
    c.self = NULL;
    c.heap = 0;
    c.wave = NULL;
    c.law_fn = NULL;
    c.law_user = NULL;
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
    if (c.ny != Y_X + c.nrad || c.nsub > GWI_STOP_MAXSUB || c.nwa > GWI_NW || (c.stopped != 0 && c.stopped != 1) ||
        (c.loss.has_fric != 0 && c.loss.has_fric != 1) || !(c.bq >= GWI_R(0.0)))
        return GW_EPARSE;
    c.magic = s->magic;
    c.self = s->self;
    c.heap = s->heap;
    c.wave = s->wave;
    c.law_fn = s->law_fn;
    c.law_user = s->law_user;
    c.rad4 = s->rad4; /* derived from the creation constants (fingerprinted) */
    c.hkc = s->hkc;
    c.jiz = s->jiz;
    memcpy(s, &c, sizeof c);
    if (s->nwave) memcpy(s->wave, wb, s->nwave * sizeof(gwi_wave_comp));
    gwi_sim_audit_span(s, 1); /* at least what the restored configuration needs */
    return GW_OK;
}
