/*
 * Shared machinery of the BEM-code readers: bounded line/token scanning,
 * number fields with file:line:column errors, the frequency-row accumulator
 * that sorts, checks and builds the gw_hydro (so no reader can leave a
 * half-built object), heading and rho/g selection, and neighbour paths.
 */
#include "bem.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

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

/* ---- rows ---------------------------------------------------------------- */

void gwi_result_init(gwi_result *res, const char *format, const gwi_reader *r)
{
    memset(res, 0, sizeof *res);
    res->src.format = format;
    res->src.dof_i = r->params->dof_i;
    res->src.dof_j = r->params->dof_j;
    res->src.body = r->params->body;
}

void gwi_result_free(gwi_result *res)
{
    free(res->rows);
    res->rows = NULL;
    res->n = res->cap = 0;
}

gwi_row *gwi_result_add(gwi_result *res)
{
    if (res->n == res->cap) {
        size_t ncap = res->cap ? res->cap * 2 : 64;
        if (ncap > ((size_t)-1) / sizeof(gwi_row)) return NULL;
        gwi_row *nr = realloc(res->rows, ncap * sizeof *nr);
        if (!nr) return NULL;
        res->rows = nr;
        res->cap = ncap;
    }
    gwi_row *row = &res->rows[res->n++];
    memset(row, 0, sizeof *row);
    return row;
}

void gwi_result_add_heading(gwi_result *res, double rad)
{
    if (res->src.n_headings < GWI_MAX_HEADINGS) res->src.headings[res->src.n_headings] = rad;
    res->src.n_headings++;
}

static int cmp_row(const void *a, const void *b)
{
    const gwi_row *x = a, *y = b;
    if (x->w < y->w) return -1;
    if (x->w > y->w) return 1;
    return (x->line > y->line) - (x->line < y->line);
}

gw_status gwi_result_finish(gwi_reader *r, gwi_result *res, const char *what_x, gw_hydro **out)
{
    size_t n = res->n;
    gw_status st = GW_OK;
    size_t nx = 0;
    for (size_t i = 0; i < n; ++i) {
        gwi_row *row = &res->rows[i];
        if (!(row->flags & GWI_ROW_AB)) {
            gwi_reader_error(r, GW_EPARSE, row->line, 0,
                             "omega = %.8g rad/s has excitation but no added mass/damping", row->w);
            st = GW_EPARSE;
        }
        if (!isfinite(row->w) || !(row->w > 0.0)) {
            gwi_reader_error(r, GW_EPARSE, row->line, 0, "frequency %.8g: expected > 0", row->w);
            st = GW_EPARSE;
        }
        if (!isfinite(row->a) || !isfinite(row->b) || !isfinite(row->xr) || !isfinite(row->xi)) {
            gwi_reader_error(r, GW_EPARSE, row->line, 0,
                             "omega = %.8g rad/s: value overflows after scaling to SI", row->w);
            st = GW_EPARSE;
        }
        if (row->flags & GWI_ROW_X) ++nx;
    }
    if (st != GW_OK) goto fail;
    if (nx != 0 && nx != n) {
        for (size_t i = 0; i < n; ++i)
            if (!(res->rows[i].flags & GWI_ROW_X)) {
                gwi_reader_error(r, GW_EPARSE, res->rows[i].line, 0,
                                 "omega = %.8g rad/s: no excitation in %s (it has %zu of %zu "
                                 "frequencies)",
                                 res->rows[i].w, what_x ? what_x : "the file", nx, n);
                break;
            }
        st = GW_EPARSE;
        goto fail;
    }
    if (n > 1) qsort(res->rows, n, sizeof *res->rows, cmp_row);
    for (size_t i = 1; i < n; ++i)
        if (!(res->rows[i].w > res->rows[i - 1].w)) {
            gwi_reader_error(r, GW_EPARSE, res->rows[i].line, 0,
                             "frequency %.10g rad/s appears twice (also line %zu)", res->rows[i].w,
                             res->rows[i - 1].line);
            st = GW_EPARSE;
            goto fail;
        }
    if (n < GW_HYDRO_MIN_POINTS) {
        gwi_reader_error(r, GW_EPARSE, 0, 0,
                         "%zu frequencies with added mass and damping; at least %d are needed", n,
                         GW_HYDRO_MIN_POINTS);
        st = GW_EPARSE;
        goto fail;
    }
    if ((res->has_ainf && !isfinite(res->ainf)) || (res->has_c && !isfinite(res->c))) {
        gwi_reader_error(r, GW_EPARSE, 0, 0, "A_inf or restoring overflows after scaling to SI");
        st = GW_EPARSE;
        goto fail;
    }
    double *cols = malloc(5 * n * sizeof(double));
    if (!cols) {
        st = GW_ENOMEM;
        goto fail;
    }
    for (size_t i = 0; i < n; ++i) {
        cols[i] = res->rows[i].w;
        cols[n + i] = res->rows[i].a;
        cols[2 * n + i] = res->rows[i].b;
        cols[3 * n + i] = res->rows[i].xr;
        cols[4 * n + i] = res->rows[i].xi;
    }
    gw_hydro *h = NULL;
    st = gwi_hydro_build(n, cols, cols + n, cols + 2 * n, nx ? cols + 3 * n : NULL,
                         nx ? cols + 4 * n : NULL, &h);
    free(cols);
    if (st != GW_OK) {
        gwi_reader_error(r, st, 0, 0, "invalid data: %s", gw_strerror(st));
        goto fail;
    }
    if (res->has_ainf) h->a_inf = res->ainf, h->has_ainf = 1;
    if (res->has_c) h->restoring = res->c, h->has_restoring = 1;
    h->src = res->src;
    if (!nx) h->src.has_heading = 0;
    gwi_result_free(res);
    *out = h;
    return GW_OK;
fail:
    gwi_result_free(res);
    return st;
}

/* ---- choices ---------------------------------------------------------------- */

gw_status gwi_pick_heading(gwi_reader *r, const double *deg, size_t n, const char *where,
                           size_t *idx)
{
    double want = r->params->heading;
    if (n == 0) {
        gwi_reader_error(r, GW_EPARSE, 0, 0, "%s: no wave headings", where);
        return GW_EPARSE;
    }
    if (isnan(want)) {
        *idx = 0;
        return GW_OK;
    }
    double wd = want * 180.0 / M_PI;
    for (size_t k = 0; k < n; ++k)
        if (fabs(deg[k] - wd) <= 0.01) {
            *idx = k;
            return GW_OK;
        }
    for (size_t k = 0; k < n; ++k) {
        double d = fmod(fabs(deg[k] - wd), 360.0);
        if (d <= 0.01 || d >= 360.0 - 0.01) {
            *idx = k;
            return GW_OK;
        }
    }
    char list[400];
    size_t used = 0;
    list[0] = '\0';
    for (size_t k = 0; k < n && used + 24 < sizeof list; ++k) {
        int w = snprintf(list + used, sizeof list - used, "%s%g", k ? ", " : "", deg[k]);
        if (w < 0) break;
        used += (size_t)w;
    }
    if (used + 24 >= sizeof list) snprintf(list + used, sizeof list - used, ", ...");
    gwi_reader_error(r, GW_EINVAL, 0, 0,
                     "heading %g deg (%g rad) requested: %s has headings [%s] deg", wd, want, where,
                     list);
    return GW_EINVAL;
}

double gwi_pick_rho(const gwi_reader *r, double file_rho)
{
    if (r->params->rho > 0.0) return r->params->rho;
    if (isfinite(file_rho) && file_rho > 0.0) return file_rho;
    return 1025.0;
}

double gwi_pick_g(const gwi_reader *r, double file_g)
{
    if (r->params->g > 0.0) return r->params->g;
    if (isfinite(file_g) && file_g > 0.0) return file_g;
    return 9.81;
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

int gwi_is_dir(const char *path)
{
    struct stat sb;
    return path && stat(path, &sb) == 0 && S_ISDIR(sb.st_mode);
}

int gwi_ends_with_ci(const char *path, const char *suffix)
{
    size_t a = strlen(path), b = strlen(suffix);
    if (b > a) return 0;
    for (size_t i = 0; i < b; ++i)
        if (lower((unsigned char)path[a - b + i]) != lower((unsigned char)suffix[i])) return 0;
    return 1;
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
