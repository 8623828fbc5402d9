/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Prescribed excitation moment as a sum of cosines,
 * M(t) = sum_i a_i cos(w_i t + p_i): validation and evaluation.
 */
#include "common/error_private.h"
#include "common/gw_internal.h"
#include "common/reason_private.h"
#include <gyrowec/wave.h>

#include <stdint.h>

#define WAVE_REALS(X, A) X(A, amplitude, 0) X(A, omega, 0) X(A, phase, 0)
GWI_REAL_FIELDS(wave_reals, gw_wave_component, "wave.components.", WAVE_REALS);
_Static_assert(sizeof(gw_wave_component) <= 256, "gwi_real_fields offsets");

/* Per component: non-finite first, then omega's range (the plain check's
 * statuses); fields relative to the argument "wave" (the component's index
 * is not named). */
static gw_status wave_check(const gw_wave *w, gw_reason *why)
{
    size_t i;
    gwi_why_clear(why);
    if (!w) return GWI_WHY(why, GW_EINVAL, "wave", "must not be NULL");
    if (w->n > 0 && !w->components)
        return GWI_WHY(why, GW_EINVAL, "wave.components", "must not be NULL when n > 0");
    /* more components than the address space holds cannot be the caller's array: not read */
    if (w->n > SIZE_MAX / sizeof(gw_wave_component))
        return GWI_WHY(why, GW_EINVAL, "wave.n", "must fit the address space");
    for (i = 0; i < w->n; ++i) {
        const gw_wave_component *c = &w->components[i];
        GWI_TRY(gwi_check_reals(c, &wave_reals, why));
        if (c->omega < GWI_R(0.0)) return GWI_WHY(why, GW_EINVAL, "wave.components.omega", "must be >= 0");
    }
    return GW_OK;
}

gw_status gw_wave_check(const gw_wave *w) { return wave_check(w, NULL); }

gw_status gw_wave_check_reason(const gw_wave *wave, gw_reason *why) { gwi_why_clear(why); return wave_check(wave, why); }

gw_status gw_wave_moment(const gw_wave *w, gw_real t, gw_real *m)
{
    size_t i;
    gw_real sum = GWI_R(0.0);
    if (!m) return GW_EINVAL;
    GWI_TRY(gw_wave_check(w));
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
