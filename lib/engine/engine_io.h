/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The run/save/restore layer shared by the pitch-only simulator
 * (lib/sim/sim_io.c) and the six-DOF body (lib/body/body_io.c) (internal,
 * runtime tier: no heap, no I/O; issue 26).
 *
 * A model describes itself once in two constant tables of callbacks: what
 * a bulk run needs (liveness, row width, step, sample) and what a saved
 * state needs (magic, version, payload size, fingerprint, payload write and
 * read). The public calls of both simulators are these functions on their
 * table; the argument checks, the statuses, the partial-row rule and the
 * container of common/state_io.h are written here once. Function pointers
 * are fine at this level: a run makes one indirect call per row (the step
 * call takes `every` steps), not one per RK4 stage.
 */
#ifndef GW_ENGINE_IO_H
#define GW_ENGINE_IO_H

#include <stdint.h>

#include "common/gw_internal.h"

/* What a bulk run (gw_sim_run, gw_body_sim_run) needs of a model. */
typedef struct gwi_run_model {
    /* GW_OK for a live object; its status otherwise (GW_EINVAL, GW_ESTATE) */
    gw_status (*live)(const void *obj);
    /* columns of one row of a valid mask */
    size_t (*width)(const void *obj, unsigned long mask);
    /* n steps (the public step call: on failure the state of the last good step) */
    gw_status (*step)(void *obj, size_t n);
    /* one row of the channels of a valid mask at the current state */
    gw_status (*sample)(const void *obj, unsigned long mask, gw_real *row);
    /* every channel bit of the model (a valid mask: nonzero, within it) */
    unsigned long mask_all;
} gwi_run_model;

/* 1 if mask is a valid channel mask of m. */
static inline int gwi_run_mask_ok(const gwi_run_model *m, unsigned long mask)
{
    return mask != 0 && (mask & ~m->mask_all) == 0;
}

/** One row of mask at the current state into row. GW_OK; the liveness
 *  status; GW_EINVAL (row NULL, bad mask). */
gw_status gwi_run_sample(const gwi_run_model *m, const void *obj, unsigned long mask, gw_real *row);

/** nsteps steps, a row of mask every `every` steps into data (rows of
 *  width(mask), nsteps / every of them, capacity rows available), then the
 *  nsteps % every remaining steps. *rows = the rows written (also on a
 *  step's failure: the rows before it, the state that of the last good
 *  step). GW_OK; the liveness status; GW_EINVAL (rows NULL, every 0, bad
 *  mask, data NULL with rows to write); GW_ENOMEM (capacity too small:
 *  nothing done); a step's status. */
gw_status gwi_run(const gwi_run_model *m, void *obj, size_t nsteps, size_t every, unsigned long mask,
                  gw_real *data, size_t capacity, size_t *rows);

/* What a saved state (the container of common/state_io.h) needs of a model. */
typedef struct gwi_state_model {
    gw_status (*live)(const void *obj);
    /* 1 if a law source (a controller) is attached: its state is not
     * saved, so save and restore return GW_EUNSUP */
    int (*has_source)(const void *obj);
    /* bytes of the payload (after the header) */
    size_t (*payload_size)(const void *obj);
    /* fingerprint of the object's creation constants */
    uint64_t (*fingerprint)(const void *obj);
    /* the payload (payload_size bytes, any alignment) */
    void (*payload_write)(const void *obj, unsigned char *dst);
    /* check a payload whose header passed (fingerprint fp, the object's)
     * and make it the object's state; the object unchanged on failure */
    gw_status (*payload_read)(void *obj, const unsigned char *src, uint64_t fp);
    uint32_t magic;
    unsigned version;
} gwi_state_model;

/** Bytes of a saved state. GW_OK; the liveness status; GW_EINVAL (bytes NULL). */
gw_status gwi_state_size(const gwi_state_model *m, const void *obj, size_t *bytes);

/** Saves the state into buf. GW_OK; the liveness status; GW_EINVAL (buf
 *  NULL); GW_EUNSUP (a law source); GW_ENOMEM (bytes too small). */
gw_status gwi_state_save(const gwi_state_model *m, const void *obj, void *buf, size_t bytes);

/** Restores a saved state. GW_OK; the liveness status; GW_EINVAL (buf
 *  NULL, another object's fingerprint); GW_EUNSUP (a law source, other
 *  version or precision); the statuses of gwi_state_header_check and of
 *  the model's payload_read. */
gw_status gwi_state_restore(const gwi_state_model *m, void *obj, const void *buf, size_t bytes);

#endif /* GW_ENGINE_IO_H */
