/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Reasons for refused input in the runtime tier (gw_reason, common.h).
 *
 * A check written once serves both the plain check and its _reason variant:
 *
 *     static gw_status pto_check(const gw_pto_params *p, gw_reason *why)
 *     {
 *         gwi_why_clear(why);
 *         if (!(p->damping >= 0))
 *             return GWI_WHY(why, GW_EINVAL, "pto.damping", "must be finite and >= 0");
 *         return GW_OK;
 *     }
 *     gw_status gw_pto_params_check(const gw_pto_params *p) { return pto_check(p, NULL); }
 *
 * why may be NULL. Under GW_NO_REASONS (firmware builds that want the flash)
 * the strings are not compiled in, nothing is recorded and both fields read
 * "" (every public *_check_reason starts with gwi_why_clear(why)).
 * Field names are C expressions relative to the public call's arguments
 * ("pto.damping", "hull.radiation.B[3]", "units[1].gyro.J"); reasons say what
 * the value must be ("must be finite and > 0", "must be 0 or 1").
 */
#ifndef GW_REASON_PRIVATE_H
#define GW_REASON_PRIVATE_H

#include <stddef.h>

#include <gyrowec/common.h>

#ifdef GW_NO_REASONS
#  define GWI_REASON_STR(s) ""
#else
#  define GWI_REASON_STR(s) (s)
#endif

/* Both fields "" (why may be NULL). */
static inline void gwi_why_clear(gw_reason *why)
{
    if (why) why->field = why->reason = "";
}

/* Record (field, reason) in why (may be NULL) and return st. Under
 * GW_NO_REASONS nothing is recorded (the public _check_reason functions
 * clear why on entry, so it reads "" on failure too) and a failure site
 * costs no code beyond its status. */
#ifndef GW_NO_REASONS
static inline gw_status gwi_why_set(gw_reason *why, gw_status st, const char *field, const char *reason)
{
    if (why) {
        why->field = field;
        why->reason = reason;
    }
    return st;
}
#else
static inline gw_status gwi_why_set(gw_reason *why, gw_status st, const char *field, const char *reason)
{
    (void)why;
    (void)field;
    (void)reason;
    return st;
}
#endif

#define GWI_WHY(why, st, field, reason) gwi_why_set((why), (st), GWI_REASON_STR(field), GWI_REASON_STR(reason))

/* The start every gwi_*_params_in_why shares (struct_io.c): why cleared,
 * then GW_EINVAL for a NULL dst, a NULL src (field name, "must not be
 * NULL") and a struct_size gwi_struct_in refuses (field sname, reason
 * sreason); dst (size bytes) must hold its defaults already, layout is
 * gwi_struct_in's old_size, old_end (GWI_LAYOUT_SAME, GWI_LAYOUT_V010). */
#ifndef GW_NO_REASONS
gw_status gwi_params_in(void *dst, size_t size, const void *src, size_t old_size, size_t old_end,
                        gw_reason *why, const char *name, const char *sname, const char *sreason);
#  define GWI_PARAMS_IN(dst, src, layout, why, name, sname, sreason) \
      gwi_params_in((dst), sizeof *(dst), (src), layout, (why), (name), (sname), (sreason))
#else
gw_status gwi_params_in(void *dst, size_t size, const void *src, size_t old_size, size_t old_end,
                        gw_reason *why);
#  define GWI_PARAMS_IN(dst, src, layout, why, name, sname, sreason) \
      gwi_params_in((dst), sizeof *(dst), (src), layout, (why))
#endif

#endif /* GW_REASON_PRIVATE_H */
