/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The finiteness checks of the runtime parameter sets, table-driven
 * (GWI_REAL_FIELDS, gw_internal.h): one loop shared by every module
 * instead of a compare-and-branch per field (float -Os flash, issue 26).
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
