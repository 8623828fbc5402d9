/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Scanning helpers of the BEM-code readers: bounded line/token scanning,
 * number fields with file:line:column errors, rho/g selection and
 * neighbour paths.
 */
#include "scan.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>


/* ---- lines and tokens ---------------------------------------------------- */

void gwi_lines_init(gwi_lines *L, const char *buf, size_t len)
{
    L->p = buf;
    L->end = buf + len;
    L->line = 0;
}

int gwi_lines_next(gwi_lines *L, const char **s, const char **e)
{
    if (L->p >= L->end) return 0;
    const char *a = L->p;
    const char *nl = memchr(a, '\n', (size_t)(L->end - a));
    const char *b = nl ? nl : L->end;
    L->p = nl ? nl + 1 : L->end;
    while (b > a && b[-1] == '\r') --b;
    ++L->line;
    *s = a;
    *e = b;
    return 1;
}

static int is_ws(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

size_t gwi_tokens(const char *line, const char *s, const char *e, gwi_tok *t, size_t max)
{
    size_t n = 0;
    while (s < e) {
        while (s < e && is_ws(*s)) ++s;
        if (s >= e) break;
        const char *a = s;
        while (s < e && !is_ws(*s)) ++s;
        if (n < max) {
            t[n].s = a;
            t[n].len = (size_t)(s - a);
            t[n].col = (size_t)(a - line) + 1;
        }
        ++n;
    }
    return n;
}

int gwi_blank(const char *s, const char *e)
{
    for (; s < e; ++s)
        if (!is_ws(*s)) return 0;
    return 1;
}

static int lower(int c) { return (c >= 'A' && c <= 'Z') ? c + 32 : c; }

const char *gwi_find_ci(const char *s, const char *e, const char *needle)
{
    size_t m = strlen(needle);
    if (m == 0) return s;
    for (; s < e && (size_t)(e - s) >= m; ++s) {
        size_t k = 0;
        while (k < m && lower((unsigned char)s[k]) == lower((unsigned char)needle[k])) ++k;
        if (k == m) return s;
    }
    return NULL;
}

const char *gwi_find(const char *s, const char *e, const char *needle)
{
    size_t m = strlen(needle);
    if (m == 0) return s;
    for (; s < e && (size_t)(e - s) >= m; ++s)
        if (*s == *needle && memcmp(s, needle, m) == 0) return s;
    return NULL;
}

int gwi_tok_is_double(const gwi_reader *r, const gwi_tok *t, double *out)
{
    double v;
    if (gwi_parse_double(r, t->s, t->len, &v) != GWI_NUM_OK) return 0;
    if (out) *out = v;
    return 1;
}

int gwi_tok_is_int(const gwi_tok *t, long *out)
{
    size_t i = 0;
    int neg = 0;
    if (t->len == 0 || t->len > 12) return 0;
    if (t->s[0] == '+' || t->s[0] == '-') {
        neg = t->s[0] == '-';
        ++i;
    }
    if (i == t->len) return 0;
    long v = 0;
    for (; i < t->len; ++i) {
        if (t->s[i] < '0' || t->s[i] > '9') return 0;
        v = v * 10 + (t->s[i] - '0');
    }
    if (out) *out = neg ? -v : v;
    return 1;
}

int gwi_tok_double(gwi_reader *r, const gwi_tok *t, size_t line, const char *what, double *out)
{
    gwi_num_result res = gwi_parse_double(r, t->s, t->len, out);
    if (res == GWI_NUM_OK) return 1;
    int shown = (int)(t->len > 40 ? 40 : t->len);
    gwi_reader_error(r, GW_EPARSE, line, t->col, "%s: %s '%.*s'", what,
                     res == GWI_NUM_RANGE       ? "number out of range of double"
                     : res == GWI_NUM_NONFINITE ? "non-finite value"
                                                : "expected a number, found",
                     shown, t->s);
    return 0;
}

int gwi_tok_int(gwi_reader *r, const gwi_tok *t, size_t line, const char *what, long lo,
                long hi, long *out)
{
    long v;
    int shown = (int)(t->len > 40 ? 40 : t->len);
    if (!gwi_tok_is_int(t, &v)) {
        gwi_reader_error(r, GW_EPARSE, line, t->col, "%s: expected an integer, found '%.*s'", what,
                         shown, t->s);
        return 0;
    }
    if (v < lo || v > hi) {
        gwi_reader_error(r, GW_EPARSE, line, t->col, "%s = %ld: expected %ld..%ld", what, v, lo,
                         hi);
        return 0;
    }
    *out = v;
    return 1;
}

/* ---- choices ---------------------------------------------------------------- */

double gwi_pick_rho(const gwi_reader *r, double file_rho)
{
    if (r->params->rho > 0.0) return r->params->rho;
    if (isfinite(file_rho) && file_rho > 0.0) return file_rho;
    return GWI_RHO_DEFAULT;
}

double gwi_pick_g(const gwi_reader *r, double file_g)
{
    if (r->params->g > 0.0) return r->params->g;
    if (isfinite(file_g) && file_g > 0.0) return file_g;
    return GWI_G_DEFAULT;
}

/* ---- paths ------------------------------------------------------------------ */

const char *gwi_path_base(const char *path)
{
    const char *b = strrchr(path, '/');
    return b ? b + 1 : path;
}

char *gwi_path_with_ext(const char *path, const char *ext)
{
    const char *base = gwi_path_base(path);
    const char *dot = strrchr(base, '.');
    size_t stem = dot && dot != base ? (size_t)(dot - path) : strlen(path);
    size_t el = strlen(ext);
    char *s = malloc(stem + el + 1);
    if (!s) return NULL;
    memcpy(s, path, stem);
    memcpy(s + stem, ext, el + 1);
    return s;
}

char *gwi_path_join(const char *dir, const char *name)
{
    size_t a = strlen(dir), b = strlen(name);
    char *s = malloc(a + b + 2);
    if (!s) return NULL;
    memcpy(s, dir, a);
    size_t k = a;
    if (k == 0 || s[k - 1] != '/') s[k++] = '/';
    memcpy(s + k, name, b + 1);
    return s;
}

char *gwi_path_dir(const char *path)
{
    const char *b = strrchr(path, '/');
    if (!b) {
        char *s = malloc(2);
        if (s) memcpy(s, ".", 2);
        return s;
    }
    size_t n = (size_t)(b - path);
    if (n == 0) n = 1; /* "/x" -> "/" */
    char *s = malloc(n + 1);
    if (!s) return NULL;
    memcpy(s, path, n);
    s[n] = '\0';
    return s;
}

int gwi_is_file(const char *path)
{
    struct stat sb;
    return path && stat(path, &sb) == 0 && S_ISREG(sb.st_mode);
}

gw_status gwi_read_neighbour(gwi_reader *parent, const char *path, gwi_reader *sub, char **buf,
                             size_t *len)
{
    gwi_reader_init(sub, path, parent->params);
    sub->errors = 0;
    sub->max_messages = parent->max_messages - parent->errors;
    if (sub->max_messages < 1) sub->max_messages = 1;
    return gwi_read_file(sub, buf, len, GWI_NEIGHBOUR_MAX_BYTES);
}

void gwi_neighbour_done(gwi_reader *parent, gwi_reader *sub)
{
    parent->errors += sub->errors;
    gwi_reader_close(sub);
}
