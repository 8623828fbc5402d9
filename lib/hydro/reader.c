/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Shared machinery of the hydro file readers: the file:line:column logger,
 * bounded whole-file reading and strict, locale-independent parsing of
 * numbers (a host program's setlocale(LC_NUMERIC, ...) must not change what
 * a data file means).
 */
#define _GNU_SOURCE 1
#include "hydro_internal.h"
#include "common/file_io.h"
#include "common/error_private.h"

#include <errno.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if defined(__GLIBC__) || defined(__APPLE__) || defined(__FreeBSD__)
#  define GWI_HAVE_STRTOD_L 1
#  if defined(__APPLE__)
#    include <xlocale.h>
#  endif
#endif

void gwi_reader_init(gwi_reader *r, const char *path, const gw_hydro_load_params *p)
{
    r->path = path;
    r->params = p;
    r->errors = 0;
    r->max_messages = 20;
    r->locale = NULL;
    r->pair_requested = 0;
#ifdef GWI_HAVE_STRTOD_L
    locale_t loc = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
    r->locale = (void *)loc;
#endif
}

void gwi_reader_close(gwi_reader *r)
{
#ifdef GWI_HAVE_STRTOD_L
    if (r->locale) freelocale((locale_t)r->locale);
#endif
    r->locale = NULL;
}

static void emit(const gwi_reader *r, gw_status s, const char *text)
{
    if (r->params) gwi_logf(r->params->log, r->params->log_user, s, "%s", text);
}

static void verror(gwi_reader *r, gw_status s, size_t line, size_t col, const char *fmt,
                   va_list ap)
{
    r->errors++;
    if (r->errors > r->max_messages) {
        if (r->errors == r->max_messages + 1) {
            char msg[512];
            snprintf(msg, sizeof msg, "%s: too many errors; further errors not reported", r->path);
            emit(r, s, msg);
        }
        return;
    }
    char head[512], body[768], msg[1400];
    if (line && col)
        snprintf(head, sizeof head, "%s:%zu:%zu", r->path, line, col);
    else if (line)
        snprintf(head, sizeof head, "%s:%zu", r->path, line);
    else
        snprintf(head, sizeof head, "%s", r->path);
    vsnprintf(body, sizeof body, fmt, ap);
    snprintf(msg, sizeof msg, "%s: %s", head, body);
    emit(r, s, msg);
}

void gwi_reader_error(gwi_reader *r, gw_status s, size_t line, size_t col, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    verror(r, s, line, col, fmt, ap);
    va_end(ap);
}

gw_status gwi_fail(gwi_reader *r, gw_status s, size_t line, size_t col, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    verror(r, s, line, col, fmt, ap);
    va_end(ap);
    return s;
}

void gwi_reader_note(gwi_reader *r, const char *fmt, ...)
{
    char body[768], msg[1400];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(body, sizeof body, fmt, ap);
    va_end(ap);
    snprintf(msg, sizeof msg, "%s: %s", r->path, body);
    emit(r, GW_OK, msg);
}

gw_status gwi_read_file(gwi_reader *r, char **buf, size_t *len, size_t max_bytes)
{
    char why[256];
    gw_status st = gwi_read_regular(r->path, max_bytes, buf, len, why, sizeof why);
    if (st == GW_EIO || st == GW_EINVAL) gwi_reader_error(r, st, 0, 0, "%s", why);
    return st;
}

/* Strict syntax: [+-]? (d+ [. d*] | . d+) ([eEdD] [+-]? d+)?  (Fortran 'D' exponents allowed). */
static int valid_number_syntax(const char *s, size_t len)
{
    size_t i = 0, digits = 0;
    if (i < len && (s[i] == '+' || s[i] == '-')) ++i;
    while (i < len && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
    if (i < len && s[i] == '.') {
        ++i;
        while (i < len && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
    }
    if (digits == 0) return 0;
    if (i < len && (s[i] == 'e' || s[i] == 'E' || s[i] == 'd' || s[i] == 'D')) {
        ++i;
        if (i < len && (s[i] == '+' || s[i] == '-')) ++i;
        size_t ed = 0;
        while (i < len && s[i] >= '0' && s[i] <= '9') ++i, ++ed;
        if (ed == 0) return 0;
    }
    return i == len;
}

static int looks_nonfinite(const char *s, size_t len)
{
    size_t i = 0;
    if (i < len && (s[i] == '+' || s[i] == '-')) ++i;
    if (len - i < 3) return 0;
    char a = (char)(s[i] | 0x20), b = (char)(s[i + 1] | 0x20), c = (char)(s[i + 2] | 0x20);
    return (a == 'n' && b == 'a' && c == 'n') || (a == 'i' && b == 'n' && c == 'f');
}

gwi_num_result gwi_parse_double(const gwi_reader *r, const char *s, size_t len, double *out)
{
    char tmp[128];
    if (len == 0) return GWI_NUM_SYNTAX;
    if (looks_nonfinite(s, len)) return GWI_NUM_NONFINITE;
    if (len >= sizeof tmp || !valid_number_syntax(s, len)) return GWI_NUM_SYNTAX;
    memcpy(tmp, s, len);
    tmp[len] = '\0';
    for (size_t i = 0; i < len; ++i)
        if (tmp[i] == 'd' || tmp[i] == 'D') tmp[i] = 'e';
    char *end = NULL;
    errno = 0;
    double v;
#ifdef GWI_HAVE_STRTOD_L
    if (r && r->locale)
        v = strtod_l(tmp, &end, (locale_t)r->locale);
    else
        v = strtod(tmp, &end);
#else
    (void)r;
    v = strtod(tmp, &end);
#endif
    if (end != tmp + len) return GWI_NUM_SYNTAX;
    if (errno == ERANGE && (isinf(v) || v == HUGE_VAL || v == -HUGE_VAL)) return GWI_NUM_RANGE;
    if (!isfinite(v)) return GWI_NUM_RANGE;
    /* Underflow to a subnormal or zero is accepted: the value is representable as written. */
    *out = v;
    return GWI_NUM_OK;
}
