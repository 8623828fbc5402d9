/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The library's private error idiom (after zstd's lib/common/error_private.h):
 * every internal function returns a gw_status, and a caller either forwards
 * a failure at once or, when it owns memory, jumps to one cleanup label.
 *
 *   GWI_TRY(expr)                  forward: evaluate expr (a gw_status) and
 *                                  return it from the enclosing function
 *                                  unless it is GW_OK. Use it where nothing
 *                                  needs freeing. (It does not touch any
 *                                  local `st`.)
 *   GWI_CHECK(st, expr)            the cleanup shape: st = expr; on failure
 *                                  goto done. The function keeps one
 *                                  `gw_status st = GW_OK;`, one label `done`
 *                                  that frees whatever was taken (free(NULL)
 *                                  is harmless, so every pointer starts
 *                                  NULL), and ends `return st;`:
 *
 *                                      gw_status st = GW_OK;
 *                                      double *a = NULL, *b = NULL;
 *                                      a = malloc(..); b = malloc(..);
 *                                      if (!a || !b) { st = GW_ENOMEM; goto done; }
 *                                      GWI_CHECK(st, step_one(a));
 *                                      GWI_CHECK(st, step_two(a, b));
 *                                    done:
 *                                      free(b); free(a);
 *                                      return st;
 *
 *   GWI_FAIL_GOTO(st, s)           st = s; goto done (a failure found by a
 *                                  test rather than returned by a call).
 *   GWI_FAIL_LOG(log, user, st, fmt, ...)
 *                                  host tier: format a message through the
 *                                  caller's gw_log_fn (if any) and return st.
 *
 * gwi_logf / gwi_vlogf (host tier, lib/io/log.c) are the one log formatter:
 * printf-style into a bounded buffer, then log(user, st, message); a NULL
 * log is silent. They return st so that a failure can be logged and
 * returned in one statement. The library never prints. The hydro readers
 * specialise the same shape with a file:line:column message (GWI_FAIL in
 * hydro/acc.h, through gwi_reader_error, which ends in gwi_logf).
 */
#ifndef GW_COMMON_ERROR_PRIVATE_H
#define GW_COMMON_ERROR_PRIVATE_H

#include <gyrowec/common.h>

#define GWI_TRY(expr)                              \
    do {                                           \
        gw_status gwi_try_st_ = (expr);            \
        if (gwi_try_st_ != GW_OK)                  \
            return gwi_try_st_;                    \
    } while (0)

#define GWI_CHECK(st, expr)                        \
    do {                                           \
        if (((st) = (expr)) != GW_OK)              \
            goto done;                             \
    } while (0)

/* Set st and go to done (a failure found by a test, not by a call). */
#define GWI_FAIL_GOTO(st, s)                       \
    do {                                           \
        (st) = (s);                                \
        goto done;                                 \
    } while (0)

#ifndef GW_BUILDING_RUNTIME
#include <stdarg.h>

/** Longest message (bytes, with the NUL) gwi_logf passes on; longer ones are cut. */
#define GWI_LOG_MAX 1400

gw_status gwi_logf(gw_log_fn log, void *user, gw_status st, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
gw_status gwi_vlogf(gw_log_fn log, void *user, gw_status st, const char *fmt, va_list ap)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 0)))
#endif
    ;

#define GWI_FAIL_LOG(log, user, st, ...) return gwi_logf((log), (user), (st), __VA_ARGS__)
#endif /* !GW_BUILDING_RUNTIME */

#endif /* GW_COMMON_ERROR_PRIVATE_H */
