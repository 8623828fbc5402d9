/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * struct_size handling of the public structs (docs/user-guide.md,
 * "Versioning"): input structs of any released layout are copied into a
 * defaulted local of the current layout; output structs are written only as
 * far as the caller's struct_size says. The one copy of these rules.
 */
#include <string.h>

#include "common/error_private.h"
#include "common/gw_internal.h"
#include "common/reason_private.h"

gw_status gwi_struct_in(void *dst, size_t dst_size, const void *src, size_t old_size, size_t old_end)
{
    size_t n;
    if (!dst || !src || dst_size < sizeof(size_t)) return GW_EINVAL;
    memcpy(&n, src, sizeof n);
    if (n == dst_size) {
        memcpy(dst, src, dst_size);
        return GW_OK;
    }
    /* an older released layout: its fields, the newer ones keep dst's defaults
     * (old_end excludes the old layout's tail padding, which may overlap a
     * newer field) */
    if (n != old_size || old_size >= dst_size || old_end > old_size || old_end < sizeof(size_t))
        return GW_EINVAL; /* unset (0), smaller, larger or unknown size */
    memcpy((unsigned char *)dst + sizeof(size_t), (const unsigned char *)src + sizeof(size_t),
           old_end - sizeof(size_t));
    return GW_OK;
}

gw_status gwi_struct_out_check(const void *dst)
{
    size_t n;
    if (!dst) return GW_EINVAL;
    memcpy(&n, dst, sizeof n);
    return n < sizeof(size_t) ? GW_EINVAL : GW_OK;
}

gw_status gwi_struct_out(void *dst, const void *src, size_t src_size)
{
    size_t n;
    GWI_TRY(gwi_struct_out_check(dst));
    memcpy(&n, dst, sizeof n);
    if (n > src_size) n = src_size;
    if (n > sizeof(size_t))
        memcpy((unsigned char *)dst + sizeof(size_t), (const unsigned char *)src + sizeof(size_t),
               n - sizeof(size_t));
    return GW_OK;
}

#ifndef GW_NO_REASONS
gw_status gwi_params_in(void *dst, size_t size, const void *src, size_t old_size, size_t old_end,
                        gw_reason *why, const char *name, const char *sname, const char *sreason)
{
    gwi_why_clear(why);
    if (!dst) return GW_EINVAL;
    if (!src) return gwi_why_set(why, GW_EINVAL, name, "must not be NULL");
    if (gwi_struct_in(dst, size, src, old_size, old_end) != GW_OK)
        return gwi_why_set(why, GW_EINVAL, sname, sreason);
    return GW_OK;
}
#else
gw_status gwi_params_in(void *dst, size_t size, const void *src, size_t old_size, size_t old_end,
                        gw_reason *why)
{
    gwi_why_clear(why);
    if (!dst || !src) return GW_EINVAL;
    return gwi_struct_in(dst, size, src, old_size, old_end) != GW_OK ? GW_EINVAL : GW_OK;
}
#endif
