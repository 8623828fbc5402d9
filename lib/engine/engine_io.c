/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The run/save/restore layer of both simulators (engine_io.h): the bulk
 * run loop and the saved-state frame, once.
 */
#include "common/error_private.h"
#include "common/state_io.h"
#include "engine/engine_io.h"

gw_status gwi_run_sample(const gwi_run_model *m, const void *obj, unsigned long mask, gw_real *row)
{
    GWI_TRY(m->live(obj));
    if (!row || !gwi_run_mask_ok(m, mask)) return GW_EINVAL;
    return m->sample(obj, mask, row);
}

gw_status gwi_run(const gwi_run_model *m, void *obj, size_t nsteps, size_t every, unsigned long mask,
                  gw_real *data, size_t capacity, size_t *rows)
{
    size_t nrow, ncol, j, done = 0;
    gw_status st = GW_OK;
    GWI_TRY(m->live(obj));
    if (!rows || every == 0 || !gwi_run_mask_ok(m, mask)) return GW_EINVAL;
    nrow = nsteps / every;
    ncol = m->width(obj, mask);
    if (nrow > 0 && !data) return GW_EINVAL;
    if (capacity < nrow) return GW_ENOMEM;
    for (j = 0; j < nrow; ++j) {
        st = m->step(obj, every);
        if (st != GW_OK) break;
        st = m->sample(obj, mask, data + j * ncol);
        if (st != GW_OK) break;
        ++done;
    }
    /* the steps after the last row */
    if (st == GW_OK && nsteps > nrow * every) st = m->step(obj, nsteps - nrow * every);
    *rows = done;
    return st;
}

gw_status gwi_state_size(const gwi_state_model *m, const void *obj, size_t *bytes)
{
    GWI_TRY(m->live(obj));
    if (!bytes) return GW_EINVAL;
    *bytes = GWI_STATE_HEADER + m->payload_size(obj);
    return GW_OK;
}

gw_status gwi_state_save(const gwi_state_model *m, const void *obj, void *buf, size_t bytes)
{
    unsigned char *b = (unsigned char *)buf;
    size_t need;
    GWI_TRY(m->live(obj));
    if (!buf) return GW_EINVAL;
    if (m->has_source(obj)) return GW_EUNSUP;
    need = GWI_STATE_HEADER + m->payload_size(obj);
    if (bytes < need) return GW_ENOMEM;
    m->payload_write(obj, b + GWI_STATE_HEADER);
    gwi_state_header_put(b, m->magic, m->version, need, m->fingerprint(obj));
    return GW_OK;
}

gw_status gwi_state_restore(const gwi_state_model *m, void *obj, const void *buf, size_t bytes)
{
    const unsigned char *b = (const unsigned char *)buf;
    uint64_t fp;
    GWI_TRY(m->live(obj));
    if (!buf) return GW_EINVAL;
    if (m->has_source(obj)) return GW_EUNSUP;
    fp = m->fingerprint(obj);
    GWI_TRY(gwi_state_header_check(b, bytes, m->magic, m->version, GWI_STATE_HEADER + m->payload_size(obj), fp));
    return m->payload_read(obj, b + GWI_STATE_HEADER, fp);
}
