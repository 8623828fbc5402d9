/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Prescribed excitation moment as a sum of cosines,
 * M(t) = sum_i a_i cos(w_i t + p_i): validation and evaluation.
 */
#include "common/gw_internal.h"
#include <gyrowec/wave.h>

gw_status gw_wave_check(const gw_wave *w)
{
    size_t i;
    if (!w) return GW_EINVAL;
    if (w->n > 0 && !w->components) return GW_EINVAL;
    for (i = 0; i < w->n; ++i) {
        const gw_wave_component *c = &w->components[i];
        if (!GWI_FINITE(c->amplitude) || !GWI_FINITE(c->omega) || !GWI_FINITE(c->phase))
            return GW_ENONFINITE;
        if (c->omega < GWI_R(0.0)) return GW_EINVAL;
    }
    return GW_OK;
}

gw_status gw_wave_moment(const gw_wave *w, gw_real t, gw_real *m)
{
    gw_status st;
    size_t i;
    gw_real sum = GWI_R(0.0);
    if (!m) return GW_EINVAL;
    st = gw_wave_check(w);
    if (st != GW_OK) return st;
    if (!GWI_FINITE(t)) return GW_ENONFINITE;
    for (i = 0; i < w->n; ++i) {
        const gw_wave_component *c = &w->components[i];
        sum += c->amplitude * gwi_cos(c->omega * t + c->phase);
    }
    /* finite inputs can still give an infinite sum (three 1e308 components)
       or a NaN (omega t overflows: cos(inf)) */
    if (!GWI_FINITE(sum)) return GW_ENONFINITE;
    *m = sum;
    return GW_OK;
}
