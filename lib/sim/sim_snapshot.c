/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * State snapshots of the simulator: the model's table for the saved-state
 * frame of engine/engine_io.h (gwi_sim_state_model, sim_snapshot.h), which
 * sim_io.c's public calls use. The payload is the struct itself with its
 * pointers and identity fields cleared (magic, self, heap, wave, law
 * source), followed by the wave phasors: relocatable. Restoring checks the
 * creation constants against the target (fingerprint recomputed from the
 * payload's own fields, not just the header's) and the dynamic fields that
 * bound loops (ny, nsub), then copies everything but the target's pointers.
 */
#include <stddef.h>

#include "common/state_io.h"
#include "engine/engine_io.h"
#include "sim/sim_impl.h"
#include "sim/sim_snapshot.h"
#include <gyrowec/sim_io.h>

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

/* The callbacks of the saved-state frame (engine/engine_io.h); the frame
 * has checked that the object is live. */

static gw_status snap_live(const void *o) { return gwi_sim_live((const gw_sim *)o); }

/* 1 if a law source (the controller glue) is attached (its state is not part of a snapshot) */
static int snap_has_source(const void *o) { return ((const gw_sim *)o)->law_fn != NULL; }

/* the struct and the wave phasors */
static size_t snap_payload_size(const void *o)
{
    return sizeof(gw_sim) + ((const gw_sim *)o)->nwave * sizeof(gwi_wave_comp);
}

static uint64_t snap_fingerprint(const void *o) { return fingerprint_of((const gw_sim *)o, NULL); }

static void snap_write(const void *o, unsigned char *dst)
{
    const gw_sim *s = (const gw_sim *)o;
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

/* Checks the payload against s (same creation constants: fp is the
 * fingerprint of s; sane dynamic fields) and, if it passes, makes it the
 * state of s. GW_EINVAL (other parameters); GW_EPARSE (insane contents);
 * s unchanged on failure. */
static gw_status snap_read(void *o, const unsigned char *src, uint64_t fp)
{
    gw_sim *s = (gw_sim *)o;
    gw_sim c;
    const unsigned char *wb = src + sizeof c;
    memcpy(&c, src, sizeof c);
    if (c.magic != 0 || c.heap != 0 || c.nwave != s->nwave || c.nrad != s->nrad ||
        c.nrad > GW_MAX_RAD_ORDER || 2 * c.npairs > c.nrad)
        return c.magic != 0 || c.heap != 0 ? GW_EPARSE : GW_EINVAL;
    if (fingerprint_of(&c, wb) != fp) return GW_EINVAL;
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

#define GWI_STATE_MAGIC 0x53537767u /* "gwSS" */

const gwi_state_model gwi_sim_state_model = {snap_live,  snap_has_source, snap_payload_size, snap_fingerprint,
                                             snap_write, snap_read,       GWI_STATE_MAGIC,   GW_SIM_STATE_VERSION};
