/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The finiteness and range checks of the runtime parameter sets,
 * table-driven (GWI_REAL_FIELDS, GWI_REAL_RANGES, gw_internal.h): one loop
 * each instead of a compare-and-branch per field (float -Os flash, issue 26).
 */
#include <string.h>

#include "common/gw_internal.h"
#include "common/reason_private.h"

gw_status gwi_check_reals(const void *base, const gwi_real_fields *t, gw_reason *why)
{
    size_t i;
    for (i = 0; i < t->n; ++i) {
        gw_real v;
        const unsigned o = t->off[i];
        const int inf_ok = (int)(o & 1u);
        memcpy(&v, (const unsigned char *)base + (o & ~1u), sizeof v);
        if (!GWI_FINITE(v) && (!inf_ok || isnan(v)))
            return gwi_why_set(why, GW_ENONFINITE, GWI_REAL_FIELD_NAME(t, i),
                               inf_ok ? GWI_REASON_STR("must not be NaN") : GWI_REASON_STR("must be finite"));
    }
    return GW_OK;
}

/* The bounds of GWI_REAL_RANGES (GWI_B_*). */
static const gw_real gwi_bound[] = {GWI_R(0.0), GWI_R(1.0), GWI_R(2.0), GWI_R(0.9),
                                    (gw_real)INFINITY};

gw_status gwi_check_ranges(const void *base, const gwi_real_ranges *t, size_t i0, size_t i1,
                           gw_reason *why)
{
    size_t i;
    for (i = i0; i < i1; ++i) {
        const unsigned lo = t->r[i][1], hi = t->r[i][2];
        const gw_real l = gwi_bound[lo & 7u], h = gwi_bound[hi & 7u];
        gw_real x;
        memcpy(&x, (const unsigned char *)base + t->r[i][0], sizeof x);
        if (((lo & GWI_B_X) ? !(x > l) : x < l) || ((hi & GWI_B_X) ? !(x < h) : x > h))
#ifndef GW_NO_REASONS
            return gwi_why_set(why, GW_EINVAL, t->field[i], t->reason[i]);
#else
            return gwi_why_set(why, GW_EINVAL, "", "");
#endif
    }
    return GW_OK;
}
