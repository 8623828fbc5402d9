/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Bulk trajectories and state save/restore of the six-DOF body (body_io.h):
 * the row of channels, and the model's callbacks for the run loop and
 * saved-state frame of engine/engine_io.h, which both simulators share.
 * The saved state is the container of common/state_io.h; its payload is the
 * object's dynamic fields (step count, stop flag, external force) followed
 * by the block's persistent arrays (units, radiation, wave, state and reset
 * state; not the RK4 scratch): no pointers, relocatable. Restoring
 * recomputes the fingerprint from the payload's own arrays and checks the
 * units' laws.
 */
#include "common/error_private.h"
#include "body/body_impl.h"
#include "common/state_io.h"
#include "engine/engine_io.h"

#define GWI_BODY_STATE_MAGIC 0x53427767u /* "gwBS" */

/* ---- trajectories ------------------------------------------------------ */

/* columns of channel c */
static size_t body_ch_width(const gw_body_sim *s, int c)
{
    if (c == GW_BODY_CH_X || c == GW_BODY_CH_V) return 6;
    if (c == GW_BODY_CH_MOMENT_ON_HULL) return 3 * s->nu;
    if (c >= GW_BODY_CH_PRECESSION && c < GW_BODY_CH_MOMENT_ON_HULL) return s->nu;
    return 1;
}

#define GWI_BODY_AUX_MASK                                                                   \
    (GW_BODY_MASK(GW_BODY_CH_PTO_TORQUE) | GW_BODY_MASK(GW_BODY_CH_PTO_POWER) |              \
     GW_BODY_MASK(GW_BODY_CH_MOTOR_TORQUE) | GW_BODY_MASK(GW_BODY_CH_MOMENT_ON_HULL))

/* The channels t, x, v of mask into row; returns the columns written (a
 * function of its own: gw_body_sim_get_state links only this). */
size_t gwi_body_sample_txv(const gw_body_sim *s, unsigned long mask, gw_real *row)
{
    size_t k = 0, i;
    int c;
    if (mask & GW_BODY_MASK(GW_BODY_CH_T)) row[k++] = gwi_count_real(s->step_count) * s->dt;
    for (c = GW_BODY_CH_X; c <= GW_BODY_CH_V; ++c) {
        const size_t o = c == GW_BODY_CH_X ? s->ox : s->ov;
        if (!(mask & GW_BODY_MASK(c))) continue;
        for (i = 0; i < 6; ++i) row[k + i] = GWI_R(0.0);
        for (i = 0; i < s->na; ++i) row[k + s->act[i]] = s->y[o + i];
        k += 6;
    }
    return k;
}

void gwi_body_sample(const gw_body_sim *s, unsigned long mask, gw_real *row)
{
    gwi_uaux ua[GW_MAX_UNITS];
    const gw_real *w = s->w;
    size_t k, i, u;
    int c;
    if (mask & GWI_BODY_AUX_MASK) gwi_body_unit_aux(s, ua);
    k = gwi_body_sample_txv(s, mask, row);
    for (c = GW_BODY_CH_PRECESSION; c < (int)GW_BODY_CHANNEL_COUNT; ++c) {
        if (!(mask & GW_BODY_MASK(c))) continue;
        if (c < GW_BODY_CH_EXCITATION_WORK) {
            for (u = 0; u < s->nu; ++u) {
                const gwi_unit *un = &s->unit[u];
                const gw_real ed = s->y[s->oe + 2 * u + 1];
                switch (c) {
                case GW_BODY_CH_PRECESSION: row[k++] = s->y[s->oe + 2 * u]; break;
                case GW_BODY_CH_PRECESSION_RATE: row[k++] = ed; break;
                case GW_BODY_CH_SPIN_RATE:
                    row[k++] = un->spin_state ? un->omega0 + s->y[s->orr + un->ir] : un->omega0;
                    break;
                case GW_BODY_CH_PTO_TORQUE: row[k++] = ua[u].T; break;
                case GW_BODY_CH_PTO_POWER: row[k++] = -ua[u].T * ed; break;
                case GW_BODY_CH_MOTOR_TORQUE: row[k++] = ua[u].tm; break;
                default:
                    for (i = 0; i < 3; ++i) row[k++] = ua[u].moment[i];
                    break;
                }
            }
        } else {
            switch (c) {
            case GW_BODY_CH_EXCITATION_WORK: row[k++] = w[W_EXC]; break;
            case GW_BODY_CH_EXTERNAL_WORK: row[k++] = w[W_EXT]; break;
            case GW_BODY_CH_PTO_ENERGY: row[k++] = gwi_body_unit_w(s, s->nu, U_PTO); break;
            case GW_BODY_CH_RADIATED_ENERGY: row[k++] = w[W_RAD]; break;
            case GW_BODY_CH_DAMPING_LOSS: row[k++] = w[W_DAMP]; break;
            case GW_BODY_CH_RESTORING_WORK: row[k++] = w[W_REST]; break;
            case GW_BODY_CH_MOTOR_WORK: row[k++] = gwi_body_unit_w(s, s->nu, U_MOT); break;
            case GW_BODY_CH_ENDSTOP_LOSS: row[k++] = gwi_body_unit_w(s, s->nu, U_STOP); break;
            case GW_BODY_CH_FRICTION_LOSS: row[k++] = gwi_body_unit_w(s, s->nu, U_FRIC); break;
            default: row[k++] = gwi_body_mech_energy(s, s->y); break;
            }
        }
    }
}

/* ---- the model's callbacks for the layer of engine/engine_io.h ---------- */

static gw_status io_live(const void *o) { return gwi_body_live((const gw_body_sim *)o); }

static size_t io_width(const void *o, unsigned long mask)
{
    size_t n = 0;
    int c;
    for (c = 0; c < (int)GW_BODY_CHANNEL_COUNT; ++c)
        if (mask & GW_BODY_MASK(c)) n += body_ch_width((const gw_body_sim *)o, c);
    return n;
}

static gw_status io_step(void *o, size_t n) { return gw_body_sim_step((gw_body_sim *)o, n); }

static gw_status io_sample(const void *o, unsigned long mask, gw_real *row)
{
    gwi_body_sample((const gw_body_sim *)o, mask, row);
    return GW_OK;
}

static const gwi_run_model body_run_model = {io_live, io_width, io_step, io_sample,
                                             (unsigned long)GW_BODY_MASK_ALL};

gw_status gw_body_sim_row_width(const gw_body_sim *s, unsigned long mask, size_t *ncol)
{
    GWI_TRY(gwi_body_live(s));
    if (!ncol || !gwi_run_mask_ok(&body_run_model, mask)) return GW_EINVAL;
    *ncol = io_width(s, mask);
    return GW_OK;
}

gw_status gw_body_sim_sample(const gw_body_sim *s, unsigned long mask, gw_real *row)
{
    return gwi_run_sample(&body_run_model, s, mask, row);
}

gw_status gw_body_sim_run(gw_body_sim *s, size_t nsteps, size_t every, unsigned long mask,
                          gw_real *data, size_t capacity, size_t *rows)
{
    return gwi_run(&body_run_model, s, nsteps, every, mask, data, capacity, rows);
}

/* ---- save / restore ------------------------------------------------------ */

/* bytes of the persistent arrays: from the units to the RK4 scratch */
static size_t body_blk_bytes(const gw_body_sim *s)
{
    return (size_t)((const unsigned char *)s->yt - (const unsigned char *)s->unit);
}

/* The dynamic fields of the object (everything else in it is a creation
 * constant, covered by the fingerprint); the payload is this record
 * followed by the block's persistent arrays. */
typedef struct gwi_body_dyn {
    uint64_t step_count;
    int stopped;
    gw_real fext[6];
    gw_real bq[6];
    gwi_stats stats;
#if GWI_LONG_RUN
    gw_real wlo[GWI_NW_MAX]; /* the energy integrals' compensations */
#endif
} gwi_body_dyn;

static size_t body_payload_bytes(const gw_body_sim *s) { return sizeof(gwi_body_dyn) + body_blk_bytes(s); }

/* The creation constants of struct gw_body_sim, as (offset, size). */
#define GWI_BFP(f) {(unsigned short)offsetof(gw_body_sim, f), (unsigned short)sizeof(((gw_body_sim *)0)->f)}
static const struct {
    unsigned short off, len;
} gwi_body_fp[] = {GWI_BFP(mask), GWI_BFP(na), GWI_BFP(nu), GWI_BFP(nfree), GWI_BFP(nrad),
                   GWI_BFP(npairs), GWI_BFP(nwave), GWI_BFP(ny), GWI_BFP(nhead), GWI_BFP(modal),
                   GWI_BFP(act), GWI_BFP(dt), GWI_BFP(g0), GWI_BFP(bv), GWI_BFP(cr)};
#undef GWI_BFP

/* Fingerprint of the creation constants: the object's (the table above)
 * and those in the arrays blk (bytes laid out as the block of s, from its
 * units on: s's own block, or a payload's): the units' constants (up to
 * their law), the radiation matrices, the wave's constants and amplitudes. */
static uint64_t body_fingerprint(const gw_body_sim *s, const unsigned char *blk)
{
    const unsigned char *b0 = (const unsigned char *)s->unit;
    const size_t layout[3] = {sizeof(gw_body_sim), sizeof(gwi_unit), sizeof(gw_real)};
    uint64_t h = gwi_hash(GWI_HASH_INIT, layout, sizeof layout);
    size_t i;
    for (i = 0; i < sizeof gwi_body_fp / sizeof gwi_body_fp[0]; ++i)
        h = gwi_hash(h, (const unsigned char *)s + gwi_body_fp[i].off, gwi_body_fp[i].len);
    for (i = 0; i < s->nu; ++i) h = gwi_hash(h, blk + i * sizeof(gwi_unit), offsetof(gwi_unit, law));
    /* ra, rb, rc are contiguous up to the wave records (padding zeroed at creation) */
    h = gwi_hash(h, blk + ((const unsigned char *)s->ra - b0), (size_t)((const unsigned char *)s->wave - (const unsigned char *)s->ra));
    for (i = 0; i < s->nwave; ++i)
        h = gwi_hash(h, blk + ((const unsigned char *)&s->wave[i] - b0), 5 * sizeof(gw_real));
    h = gwi_hash(h, blk + ((const unsigned char *)s->wac - b0), (size_t)((const unsigned char *)s->y - (const unsigned char *)s->wac));
    return h;
}

/* 1 if a unit's law comes from a law source (a controller): its state is
 * not saved (gw_sim's rule), so save and restore refuse. */
static int io_has_source(const void *o)
{
    const gw_body_sim *s = (const gw_body_sim *)o;
    size_t u;
    for (u = 0; u < s->nu; ++u)
        if (s->unit[u].law_fn) return 1;
    return 0;
}

static size_t io_payload_size(const void *o) { return body_payload_bytes((const gw_body_sim *)o); }

static uint64_t io_fingerprint(const void *o)
{
    const gw_body_sim *s = (const gw_body_sim *)o;
    return body_fingerprint(s, (const unsigned char *)s->unit);
}

static void io_write(const void *o, unsigned char *dst)
{
    const gw_body_sim *s = (const gw_body_sim *)o;
    gwi_body_dyn d;
    memset(&d, 0, sizeof d);
    d.step_count = s->step_count;
    d.stopped = s->stopped;
    memcpy(d.fext, s->fext, sizeof d.fext);
    memcpy(d.bq, s->bq, sizeof d.bq);
    d.stats = s->stats;
#if GWI_LONG_RUN
    memcpy(d.wlo, s->wlo, sizeof d.wlo);
#endif
    memcpy(dst, &d, sizeof d);
    memcpy(dst + sizeof d, s->unit, body_blk_bytes(s));
}

/* fp: the target's fingerprint (the header's word matched it) */
static gw_status io_read(void *o, const unsigned char *src, uint64_t fp)
{
    gw_body_sim *s = (gw_body_sim *)o;
    const unsigned char *blk = src + sizeof(gwi_body_dyn);
    gwi_body_dyn d;
    size_t u;
    memcpy(&d, src, sizeof d);
    if (d.stopped != 0 && d.stopped != 1) return GW_EPARSE;
    /* the payload's own constants must be the target's (not only the header's word) */
    if (body_fingerprint(s, blk) != fp) return GW_EINVAL;
    for (u = 0; u < s->nu; ++u) {
        gwi_unit un;
        gw_pto_law l;
        memcpy(&un, blk + u * sizeof un, sizeof un);
        if (un.law.struct_size != sizeof un.law || gwi_pto_law_in(&l, &un.law) != GW_OK) return GW_EPARSE;
        if (un.nsub < 1 || un.nsub > GWI_STOP_MAXSUB || !(un.stop_k > GWI_R(0.0)) || !GWI_FINITE(un.stop_k) ||
            !(un.stop_beta >= GWI_R(0.0)) || !GWI_FINITE(un.stop_beta) || !GWI_FINITE(un.ext_torque) ||
            (un.loss.has_fric != 0 && un.loss.has_fric != 1))
            return GW_EPARSE;
    }
    for (u = 0; u < 6; ++u) /* before any field is written: a refused buffer leaves s untouched */
        if (!(d.bq[u] >= GWI_R(0.0)) || !GWI_FINITE(d.bq[u])) return GW_EPARSE;
    s->step_count = d.step_count;
    s->stopped = d.stopped;
    memcpy(s->fext, d.fext, sizeof d.fext);
    memcpy(s->bq, d.bq, sizeof d.bq);
    s->stats = d.stats;
#if GWI_LONG_RUN
    memcpy(s->wlo, d.wlo, sizeof s->wlo);
#endif
    memcpy(s->unit, blk, body_blk_bytes(s));
    for (u = 0; u < s->nu; ++u) { /* no law source here (checked above): none from the buffer */
        s->unit[u].law_fn = NULL;
        s->unit[u].law_user = NULL;
        s->unit[u].eff = NULL;
        s->unit[u].restart = 0;
    }
    gwi_body_audit_span(s); /* the buffer may bring losses, a force or drag */
    return GW_OK;
}

static const gwi_state_model body_state_model = {io_live,  io_has_source, io_payload_size,      io_fingerprint,
                                                 io_write, io_read,       GWI_BODY_STATE_MAGIC, GW_BODY_STATE_VERSION};

gw_status gw_body_sim_state_size(const gw_body_sim *s, size_t *bytes)
{
    return gwi_state_size(&body_state_model, s, bytes);
}

gw_status gw_body_sim_save_state(const gw_body_sim *s, void *buf, size_t bytes)
{
    return gwi_state_save(&body_state_model, s, buf, bytes);
}

gw_status gw_body_sim_restore_state(gw_body_sim *s, const void *buf, size_t bytes)
{
    return gwi_state_restore(&body_state_model, s, buf, bytes);
}
