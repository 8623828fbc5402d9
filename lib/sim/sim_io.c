/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Bulk trajectories (gw_sim_run, gw_sim_sample) and state save/restore of
 * the pitch-only simulator, on the public stepping API and the snapshot
 * hooks of sim_snapshot.h. Runtime tier: no heap, no I/O.
 *
 * Saved-state layout: the container of common/state_io.h (40-byte header:
 * magic "gwSS" (0x53537767 read as little-endian bytes g w S S),
 * GW_SIM_STATE_VERSION, sizeof(gw_real), length, fingerprint, checksum),
 * then the payload of sim_snapshot.c.
 */
#include <stdint.h>
#include <string.h>

#include "common/error_private.h"
#include "common/gw_internal.h"
#include "common/state_io.h"
#include "sim/sim_internal.h"
#include "sim/sim_snapshot.h"
#include <gyrowec/sim_io.h>

/* Output structs are zeroed and sized (caller-set struct_size, v0.2 ABI
 * rule) before the getters fill them. */
#define GWI_OUT_INIT(x) (memset(&(x), 0, sizeof(x)), (x).struct_size = sizeof(x))

#define GWI_STATE_MAGIC 0x53537767u

static int mask_ok(unsigned long mask) { return mask != 0 && (mask & ~(unsigned long)GW_SIM_MASK_ALL) == 0; }

static size_t popcount(unsigned long m)
{
    size_t n = 0;
    for (; m; m &= m - 1) ++n;
    return n;
}

/* energy channels need gw_sim_get_energy (a sin/cos for the mechanical energy) */
#define GWI_ENERGY_MASK                                                                       \
    (GW_SIM_MASK(GW_SIM_CH_PTO_ENERGY) | GW_SIM_MASK(GW_SIM_CH_EXCITATION_WORK) |            \
     GW_SIM_MASK(GW_SIM_CH_RADIATED_ENERGY) | GW_SIM_MASK(GW_SIM_CH_DAMPING_LOSS) |          \
     GW_SIM_MASK(GW_SIM_CH_MOTOR_WORK) | GW_SIM_MASK(GW_SIM_CH_MECHANICAL_ENERGY))

static gw_status sample(const gw_sim *s, unsigned long mask, gw_real *row)
{
    gw_sim_state x;
    gw_sim_energy e;
    gw_real v[GW_SIM_CHANNEL_COUNT];
    size_t k = 0;
    int c;
    GWI_OUT_INIT(x);
    GWI_OUT_INIT(e);
    GWI_TRY(gw_sim_get_state(s, &x));
    if (mask & GWI_ENERGY_MASK) {
        GWI_TRY(gw_sim_get_energy(s, &e));
    }
    v[GW_SIM_CH_T] = x.t;
    v[GW_SIM_CH_PITCH] = x.pitch;
    v[GW_SIM_CH_PITCH_RATE] = x.pitch_rate;
    v[GW_SIM_CH_PRECESSION] = x.precession;
    v[GW_SIM_CH_PRECESSION_RATE] = x.precession_rate;
    v[GW_SIM_CH_SPIN_SPEED] = x.spin_speed;
    v[GW_SIM_CH_EXCITATION_MOMENT] = x.excitation_moment;
    v[GW_SIM_CH_RADIATION_MOMENT] = x.radiation_moment;
    v[GW_SIM_CH_GYRO_MOMENT] = x.gyro_moment;
    v[GW_SIM_CH_PTO_TORQUE] = x.pto_torque;
    v[GW_SIM_CH_PTO_POWER] = x.pto_power;
    v[GW_SIM_CH_PTO_DAMPING_POWER] = x.pto_damping_power;
    v[GW_SIM_CH_MOTOR_TORQUE] = x.motor_torque;
    v[GW_SIM_CH_PTO_ENERGY] = e.pto_energy;
    v[GW_SIM_CH_EXCITATION_WORK] = e.excitation_work;
    v[GW_SIM_CH_RADIATED_ENERGY] = e.radiated_energy;
    v[GW_SIM_CH_DAMPING_LOSS] = e.damping_loss;
    v[GW_SIM_CH_MOTOR_WORK] = e.motor_work;
    v[GW_SIM_CH_MECHANICAL_ENERGY] = e.mechanical_energy;
    for (c = 0; c < (int)GW_SIM_CHANNEL_COUNT; ++c)
        if (mask & GW_SIM_MASK(c)) row[k++] = v[c];
    return GW_OK;
}

gw_status gw_sim_sample(const gw_sim *s, unsigned long mask, gw_real *row)
{
    if (gwi_sim_live(s) != GW_OK) return gwi_sim_live(s);
    if (!row || !mask_ok(mask)) return GW_EINVAL;
    return sample(s, mask, row);
}

gw_status gw_sim_run(gw_sim *s, size_t nsteps, size_t every, unsigned long mask, gw_real *data,
                     size_t capacity, size_t *rows)
{
    size_t nrow, ncol, j, done = 0;
    gw_status st = GW_OK;
    if (gwi_sim_live(s) != GW_OK) return gwi_sim_live(s);
    if (!rows || every == 0 || !mask_ok(mask)) return GW_EINVAL;
    nrow = nsteps / every;
    ncol = popcount(mask);
    if (nrow > 0 && !data) return GW_EINVAL;
    if (capacity < nrow) return GW_ENOMEM;
    for (j = 0; j < nrow; ++j) {
        size_t k;
        for (k = 0; k < every; ++k) {
            st = gw_sim_step(s, 1);
            if (st != GW_OK) break;
        }
        if (st != GW_OK) break;
        st = sample(s, mask, data + j * ncol);
        if (st != GW_OK) break;
        ++done;
    }
    if (st == GW_OK) {
        /* the steps after the last row */
        size_t rest = nsteps - nrow * every;
        if (rest) st = gw_sim_step(s, rest);
    }
    *rows = done;
    return st;
}

/* ------------------------------------------------------------------ */
/* save / restore (the container of common/state_io.h)                   */

gw_status gw_sim_state_size(const gw_sim *s, size_t *bytes)
{
    if (gwi_sim_live(s) != GW_OK) return gwi_sim_live(s);
    if (!bytes) return GW_EINVAL;
    *bytes = GWI_STATE_HEADER + gwi_sim_payload_size(s);
    return GW_OK;
}

gw_status gw_sim_save_state(const gw_sim *s, void *buf, size_t bytes)
{
    unsigned char *b = (unsigned char *)buf;
    size_t need;
    if (gwi_sim_live(s) != GW_OK) return gwi_sim_live(s);
    if (!buf) return GW_EINVAL;
    if (gwi_sim_has_controller(s)) return GW_EUNSUP;
    need = GWI_STATE_HEADER + gwi_sim_payload_size(s);
    if (bytes < need) return GW_ENOMEM;
    gwi_sim_payload_write(s, b + GWI_STATE_HEADER);
    gwi_state_header_put(b, GWI_STATE_MAGIC, GW_SIM_STATE_VERSION, need, gwi_sim_fingerprint(s));
    return GW_OK;
}

gw_status gw_sim_restore_state(gw_sim *s, const void *buf, size_t bytes)
{
    const unsigned char *b = (const unsigned char *)buf;
    gw_status st;
    if (gwi_sim_live(s) != GW_OK) return gwi_sim_live(s);
    if (!buf) return GW_EINVAL;
    if (gwi_sim_has_controller(s)) return GW_EUNSUP;
    st = gwi_state_header_check(b, bytes, GWI_STATE_MAGIC, GW_SIM_STATE_VERSION,
                                GWI_STATE_HEADER + gwi_sim_payload_size(s), gwi_sim_fingerprint(s));
    if (st != GW_OK) return st;
    return gwi_sim_payload_read(s, b + GWI_STATE_HEADER);
}
