/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Bulk trajectories (gw_sim_run, gw_sim_sample) and state save/restore of
 * the pitch-only simulator: the row of channels and the model's callbacks
 * (on the public stepping API) for the run loop of engine/engine_io.h, and
 * the saved-state frame of engine/engine_io.h on the table of
 * sim_snapshot.c; both simulators share that layer. Runtime tier: no heap,
 * no I/O.
 *
 * Saved-state layout: the container of common/state_io.h (40-byte header:
 * magic "gwSS" (0x53537767 read as little-endian bytes g w S S),
 * GW_SIM_STATE_VERSION, sizeof(gw_real), length, fingerprint, checksum),
 * then the payload of sim_snapshot.c.
 */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "common/error_private.h"
#include "common/gw_internal.h"
#include "common/state_io.h"
#include "engine/engine_io.h"
#include "sim/sim_internal.h"
#include "sim/sim_snapshot.h"
#include <gyrowec/sim_io.h>

/* Output structs are zeroed and sized (caller-set struct_size, v0.2 ABI
 * rule) before the getters fill them. */
#define GWI_OUT_INIT(x) (memset(&(x), 0, sizeof(x)), (x).struct_size = sizeof(x))

/* energy channels need gw_sim_get_energy (a sin/cos for the mechanical energy) */
#define GWI_ENERGY_MASK                                                                       \
    (GW_SIM_MASK(GW_SIM_CH_PTO_ENERGY) | GW_SIM_MASK(GW_SIM_CH_EXCITATION_WORK) |            \
     GW_SIM_MASK(GW_SIM_CH_RADIATED_ENERGY) | GW_SIM_MASK(GW_SIM_CH_DAMPING_LOSS) |          \
     GW_SIM_MASK(GW_SIM_CH_MOTOR_WORK) | GW_SIM_MASK(GW_SIM_CH_MECHANICAL_ENERGY))

/* io_sample copies runs of channels: the fields between the ends are gw_reals */
_Static_assert(offsetof(gw_sim_state, motor_torque) - offsetof(gw_sim_state, t) ==
                   (GW_SIM_CH_MOTOR_TORQUE - GW_SIM_CH_T) * sizeof(gw_real) &&
                   offsetof(gw_sim_energy, mechanical_energy) - offsetof(gw_sim_energy, radiated_energy) ==
                   (GW_SIM_CH_MECHANICAL_ENERGY - GW_SIM_CH_RADIATED_ENERGY) * sizeof(gw_real),
               "sim_io channel runs");

/* one row of mask (valid) at the current state */
static gw_status io_sample(const void *o, unsigned long mask, gw_real *row)
{
    const gw_sim *s = (const gw_sim *)o;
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
    /* channels t .. motor_torque are gw_sim_state's fields in order, the
     * energy channels gw_sim_energy's but for the first two (swapped) */
    memcpy(&v[GW_SIM_CH_T], &x.t, (GW_SIM_CH_MOTOR_TORQUE + 1) * sizeof(gw_real));
    v[GW_SIM_CH_PTO_ENERGY] = e.pto_energy;
    v[GW_SIM_CH_EXCITATION_WORK] = e.excitation_work;
    memcpy(&v[GW_SIM_CH_RADIATED_ENERGY], &e.radiated_energy,
           (GW_SIM_CH_MECHANICAL_ENERGY - GW_SIM_CH_RADIATED_ENERGY + 1) * sizeof(gw_real));
    for (c = 0; c < (int)GW_SIM_CHANNEL_COUNT; ++c)
        if (mask & GW_SIM_MASK(c)) row[k++] = v[c];
    return GW_OK;
}

/* ---- the model's callbacks for the layer of engine/engine_io.h ---------- */

static gw_status io_live(const void *o) { return gwi_sim_live((const gw_sim *)o); }

/* one column a channel */
static size_t io_width(const void *o, unsigned long m)
{
    size_t n = 0;
    (void)o;
    for (; m; m &= m - 1) ++n;
    return n;
}

static gw_status io_step(void *o, size_t n) { return gw_sim_step((gw_sim *)o, n); }

static const gwi_run_model sim_run_model = {io_live, io_width, io_step, io_sample,
                                            (unsigned long)GW_SIM_MASK_ALL};

/* ---- public calls ------------------------------------------------------- */

gw_status gw_sim_sample(const gw_sim *s, unsigned long mask, gw_real *row)
{
    return gwi_run_sample(&sim_run_model, s, mask, row);
}

gw_status gw_sim_run(gw_sim *s, size_t nsteps, size_t every, unsigned long mask, gw_real *data,
                     size_t capacity, size_t *rows)
{
    return gwi_run(&sim_run_model, s, nsteps, every, mask, data, capacity, rows);
}

gw_status gw_sim_state_size(const gw_sim *s, size_t *bytes) { return gwi_state_size(&gwi_sim_state_model, s, bytes); }

gw_status gw_sim_save_state(const gw_sim *s, void *buf, size_t bytes)
{
    return gwi_state_save(&gwi_sim_state_model, s, buf, bytes);
}

gw_status gw_sim_restore_state(gw_sim *s, const void *buf, size_t bytes)
{
    return gwi_state_restore(&gwi_sim_state_model, s, buf, bytes);
}
