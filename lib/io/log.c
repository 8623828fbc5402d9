/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The host tier's one log formatter (common/error_private.h): printf-style
 * into a bounded buffer, handed to the caller's gw_log_fn.
 */
#include <stdio.h>

#include "common/error_private.h"

gw_status gwi_vlogf(gw_log_fn log, void *user, gw_status st, const char *fmt, va_list ap)
{
    char buf[GWI_LOG_MAX];
    if (!log || !fmt)
        return st;
    vsnprintf(buf, sizeof buf, fmt, ap);
    log(user, st, buf);
    return st;
}

gw_status gwi_logf(gw_log_fn log, void *user, gw_status st, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    gwi_vlogf(log, user, st, fmt, ap);
    va_end(ap);
    return st;
}
