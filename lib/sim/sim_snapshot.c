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

/* Field f of a simulator image b (a live object, or a payload: possibly
 * unaligned) into v, of f's size: neither write nor read needs a whole
 * gw_sim on the stack (1.8 KB in float on a Cortex-M4F, -Os, until
 * session 8). */
#define GWI_FIELD_OF(v, b, f)                                                                     \
    do {                                                                                          \
        _Static_assert(sizeof(v) == sizeof(((gw_sim *)0)->f), "field size");                      \
        memcpy(&(v), (b) + offsetof(gw_sim, f), sizeof(v));                                       \
    } while (0)

/* Fingerprint of the creation constants of the simulator image b (the
 * table above, the radiation matrices and the wave components); the
 * components are read from wave_bytes (payload layout, possibly unaligned)
 * when given, from the image's wave pointer otherwise (a live object). */
static uint64_t fingerprint_of(const unsigned char *b, const unsigned char *wave_bytes)
{
    uint64_t h = GWI_HASH_INIT;
    const size_t layout[2] = {sizeof(gw_sim), sizeof(gw_real)};
    size_t i, nrad, npairs, nwave, n, na;
    int modal;
    GWI_FIELD_OF(nrad, b, nrad);
    GWI_FIELD_OF(npairs, b, npairs);
    GWI_FIELD_OF(nwave, b, nwave);
    GWI_FIELD_OF(modal, b, modal);
    n = nrad > GW_MAX_RAD_ORDER ? GW_MAX_RAD_ORDER : nrad;
    na = modal ? 4 * npairs + (n - 2 * npairs) : n * n;
    if (na > GW_MAX_RAD_ORDER * GW_MAX_RAD_ORDER) na = 0;
    h = gwi_hash(h, layout, sizeof layout);
    for (i = 0; i < sizeof gwi_fp_fields / sizeof gwi_fp_fields[0]; ++i)
        h = gwi_hash(h, b + gwi_fp_fields[i].off, gwi_fp_fields[i].len);
    h = gwi_hash(h, b + offsetof(gw_sim, ra), na * sizeof(gw_real));
    h = gwi_hash(h, b + offsetof(gw_sim, rb), n * sizeof(gw_real));
    h = gwi_hash(h, b + offsetof(gw_sim, rc), n * sizeof(gw_real));
    if (!wave_bytes && nwave) {
        const gwi_wave_comp *wv;
        GWI_FIELD_OF(wv, b, wave);
        wave_bytes = (const unsigned char *)wv;
    }
    for (i = 0; i < nwave; ++i) {
        gwi_wave_comp w;
        memcpy(&w, wave_bytes + i * sizeof w, sizeof w);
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

static uint64_t snap_fingerprint(const void *o) { return fingerprint_of((const unsigned char *)o, NULL); }

/* Clears field f of the payload image dst (pointers to NULL: all bits zero
 * on every target gyrowec supports, as the struct copy it replaces). */
#define GWI_CLEAR_FIELD(dst, f) memset((dst) + offsetof(gw_sim, f), 0, sizeof(((gw_sim *)0)->f))

static void snap_write(const void *o, unsigned char *dst)
{
    const gw_sim *s = (const gw_sim *)o;
    memcpy(dst, s, sizeof *s);
    GWI_CLEAR_FIELD(dst, magic);
    GWI_CLEAR_FIELD(dst, self);
    GWI_CLEAR_FIELD(dst, heap);
    GWI_CLEAR_FIELD(dst, wave);
    GWI_CLEAR_FIELD(dst, law_fn);
    GWI_CLEAR_FIELD(dst, law_user);
    if (s->nwave) memcpy(dst + sizeof *s, s->wave, s->nwave * sizeof(gwi_wave_comp));
}

/* Checks the payload against s (same creation constants: fp is the
 * fingerprint of s; sane dynamic fields) and, if it passes, makes it the
 * state of s. GW_EINVAL (other parameters); GW_EPARSE (insane contents);
 * s unchanged on failure. The checks read the payload's fields where they
 * are; s keeps its identity, pointers and derived fields. */
static gw_status snap_read(void *o, const unsigned char *src, uint64_t fp)
{
    gw_sim *s = (gw_sim *)o;
    const unsigned char *wb = src + sizeof(gw_sim);
    unsigned magic;
    int heap, stopped, has_fric;
    size_t nwave, nrad, npairs, ny, nsub, nwa;
    gw_real bq;
    GWI_FIELD_OF(magic, src, magic);
    GWI_FIELD_OF(heap, src, heap);
    GWI_FIELD_OF(nwave, src, nwave);
    GWI_FIELD_OF(nrad, src, nrad);
    GWI_FIELD_OF(npairs, src, npairs);
    if (magic != 0 || heap != 0 || nwave != s->nwave || nrad != s->nrad || nrad > GW_MAX_RAD_ORDER ||
        2 * npairs > nrad)
        return magic != 0 || heap != 0 ? GW_EPARSE : GW_EINVAL;
    if (fingerprint_of(src, wb) != fp) return GW_EINVAL;
    GWI_FIELD_OF(ny, src, ny);
    GWI_FIELD_OF(nsub, src, nsub);
    GWI_FIELD_OF(nwa, src, nwa);
    GWI_FIELD_OF(stopped, src, stopped);
    GWI_FIELD_OF(has_fric, src, loss.has_fric);
    GWI_FIELD_OF(bq, src, bq);
    if (ny != Y_X + nrad || nsub > GWI_STOP_MAXSUB || nwa > GWI_NW || (stopped != 0 && stopped != 1) ||
        (has_fric != 0 && has_fric != 1) || !(bq >= GWI_R(0.0)))
        return GW_EPARSE;
    {
        /* what s keeps: its identity and pointers, and the fields derived
         * from the creation constants (fingerprinted) */
        const unsigned k_magic = s->magic;
        const gw_sim *const k_self = s->self;
        const int k_heap = s->heap, k_rad4 = s->rad4;
        gwi_wave_comp *const k_wave = s->wave;
        const gwi_law_fn k_law_fn = s->law_fn;
        void *const k_law_user = s->law_user;
        const gw_real k_hkc = s->hkc, k_jiz = s->jiz;
        memcpy(s, src, sizeof *s);
        s->magic = k_magic;
        s->self = k_self;
        s->heap = k_heap;
        s->wave = k_wave;
        s->law_fn = k_law_fn;
        s->law_user = k_law_user;
        s->rad4 = k_rad4;
        s->hkc = k_hkc;
        s->jiz = k_jiz;
    }
    if (s->nwave) memcpy(s->wave, wb, s->nwave * sizeof(gwi_wave_comp));
    gwi_sim_audit_span(s, 1); /* at least what the restored configuration needs */
    return GW_OK;
}

#define GWI_STATE_MAGIC 0x53537767u /* "gwSS" */

const gwi_state_model gwi_sim_state_model = {snap_live,  snap_has_source, snap_payload_size, snap_fingerprint,
                                             snap_write, snap_read,       GWI_STATE_MAGIC,   GW_SIM_STATE_VERSION};
