/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Reader for the gyrowec CSV format (the checked CSVs of shared/data/hydro):
 *   '#' comment lines (anywhere), one header row, then rows
 *   omega,A,B            or   omega,A,B,Fexc_re,Fexc_im
 * Comment lines "# Aij_inf = <number>" and "# Cij = <number>" give A_inf and
 * the restoring coefficient. A header naming a DOF pair (A55, B33, ...)
 * says which pair the file holds; without one it holds the requested pair
 * (default 5,5). The file is one body. Every malformed field is reported with
 * file:line:column; the whole file is checked before anything is built.
 */
#include "readers.h"
#include "scan.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CSV_MAX_FIELDS 5

typedef struct field {
    const char *s;
    size_t len, col; /* col is 1-based */
} field;

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f'; }

/* Split [s, e) on commas, trimming blanks. Returns the number of fields (may exceed max). */
static size_t split(const char *line, const char *e, field *f, size_t max)
{
    size_t n = 0;
    const char *s = line;
    for (;;) {
        const char *c = memchr(s, ',', (size_t)(e - s));
        const char *fe = c ? c : e;
        const char *a = s, *b = fe;
        while (a < b && is_space(*a)) ++a;
        while (b > a && is_space(b[-1])) --b;
        if (n < max) {
            f[n].s = a;
            f[n].len = (size_t)(b - a);
            f[n].col = (size_t)(a - line) + 1;
        }
        ++n;
        if (!c) break;
        s = c + 1;
    }
    return n;
}

/* "# A55_inf = 1.2e3 ..." / "# C55 = ..." -> which = 'A' or 'C', pair, value text. */
static void parse_meta(gwi_reader *r, const char *s, const char *e, size_t line, double *ainf,
                       int *has_ainf, double *c55, int *has_c)
{
    while (s < e && (*s == '#' || is_space(*s))) ++s;
    if (e - s < 4) return;
    char kind = s[0];
    if (kind != 'A' && kind != 'C') return;
    if (!(s[1] >= '1' && s[1] <= '6' && s[2] >= '1' && s[2] <= '6')) return;
    int di = s[1] - '0', dj = s[2] - '0';
    const char *t = s + 3;
    if (kind == 'A') {
        if (e - t < 4 || memcmp(t, "_inf", 4) != 0) return;
        t += 4;
    }
    while (t < e && is_space(*t)) ++t;
    if (t >= e || *t != '=') return;
    ++t;
    while (t < e && is_space(*t)) ++t;
    const char *v = t;
    while (t < e && !is_space(*t) && *t != ',' && *t != ';' && *t != '(') ++t;
    if (di != r->params->dof_i || dj != r->params->dof_j) return;
    double x;
    if (gwi_parse_double(r, v, (size_t)(t - v), &x) != GWI_NUM_OK) {
        gwi_reader_note(r, "line %zu: header value of %c%d%d%s is not a number; ignored", line,
                        kind, di, dj, kind == 'A' ? "_inf" : "");
        return;
    }
    if (kind == 'A') {
        *ainf = x;
        *has_ainf = 1;
    } else {
        *c55 = x;
        *has_c = 1;
    }
}

/* Header column "A55"/"B55"/"Fexc_re55"...: returns 1 and the pair if it names one. */
static int header_pair(const field *f, int *di, int *dj)
{
    if (f->len < 3) return 0;
    const char *s = f->s;
    if ((s[0] == 'A' || s[0] == 'B') && s[1] >= '1' && s[1] <= '6' && s[2] >= '1' && s[2] <= '6' &&
        (f->len == 3 || s[3] == '_' || s[3] == ' ' || s[3] == '[')) {
        *di = s[1] - '0';
        *dj = s[2] - '0';
        return 1;
    }
    return 0;
}

typedef struct csv_state {
    gwi_reader *r;
    double *data; /* rows x 5, row-major */
    size_t rows, cap, ncols, prev_line;
    int hi, hj, header_seen, has_ainf, has_c;
    double ainf, c55;
} csv_state;

/* NUL or control bytes anywhere: binary junk, one message, stop. */
static gw_status csv_binary(csv_state *c, const char *s, const char *e, size_t line)
{
    for (const char *t = s; t < e; ++t) {
        unsigned char ch = (unsigned char)*t;
        if (ch == 0 || (ch < 32 && ch != '\t' && ch != '\r' && ch != '\f')) {
            return gwi_fail(c->r, GW_EPARSE, line, (size_t)(t - s) + 1,
                             "binary data (byte 0x%02x): not a text CSV file", ch);
        }
    }
    return GW_OK;
}

static gw_status csv_header(csv_state *c, const field *f, size_t nf, size_t line)
{
    gwi_reader *r = c->r;
    double dummy;
    c->header_seen = 1;
    if (nf >= 1 && gwi_parse_double(r, f[0].s, f[0].len, &dummy) == GWI_NUM_OK) {
        return gwi_fail(r, GW_EPARSE, line, 1,
                         "expected a header row (omega,A,B[,Fexc_re,Fexc_im]) before the data");
    }
    if (nf != 3 && nf != 5) {
        gwi_reader_error(r, GW_EPARSE, line, 1,
                         "header has %zu columns; expected 3 (omega,A,B) or 5 "
                         "(omega,A,B,Fexc_re,Fexc_im)",
                         nf);
        return GW_EPARSE;
    }
    c->ncols = nf;
    for (size_t k = 1; k < 3; ++k) {
        int di, dj;
        if (!header_pair(&f[k], &di, &dj)) continue;
        if (r->pair_requested && (di != r->params->dof_i || dj != r->params->dof_j)) {
            gwi_reader_error(r, GW_EINVAL, line, f[k].col,
                             "file holds DOF pair (%d,%d); (%d,%d) was requested", di, dj,
                             r->params->dof_i, r->params->dof_j);
            return GW_EINVAL;
        }
        c->hi = di;
        c->hj = dj;
    }
    return GW_OK;
}

/* One data row; GW_EPARSE (logged) lets the caller go on to report more rows. */
static gw_status csv_row(csv_state *c, const field *f, size_t nf, size_t linelen, size_t line)
{
    gwi_reader *r = c->r;
    size_t ncols = c->ncols;
    if (nf != ncols) {
        return gwi_fail(r, GW_EPARSE, line, nf < ncols ? linelen + 1 : f[ncols].col,
                         "%s row: %zu fields, the header has %zu", nf < ncols ? "short" : "long",
                         nf, ncols);
    }
    if (c->rows == c->cap) {
        size_t ncap = c->cap ? c->cap * 2 : 256;
        double *nd = realloc(c->data, ncap * 5 * sizeof(double));
        if (!nd) return GW_ENOMEM;
        c->data = nd;
        c->cap = ncap;
    }
    double *row = c->data + c->rows * 5;
    int row_ok = 1;
    for (size_t k = 0; k < ncols; ++k) {
        gwi_num_result res = gwi_parse_double(r, f[k].s, f[k].len, &row[k]);
        if (res != GWI_NUM_OK) {
            int shown = (int)(f[k].len > 40 ? 40 : f[k].len);
            gwi_reader_error(r, GW_EPARSE, line, f[k].col, "field %zu: %s '%.*s'", k + 1,
                             res == GWI_NUM_RANGE       ? "number out of range of double"
                             : res == GWI_NUM_NONFINITE ? "non-finite value"
                                                        : "expected a number, found",
                             shown, f[k].s);
            row_ok = 0;
        }
    }
    if (!row_ok) return GW_EPARSE;
    if (ncols == 3) row[3] = row[4] = 0.0;
    if (!(row[0] > 0.0)) {
        return gwi_fail(r, GW_EPARSE, line, f[0].col, "omega = %g: must be > 0", row[0]);
    }
    if (c->rows > 0 && !(row[0] > c->data[(c->rows - 1) * 5])) {
        return gwi_fail(r, GW_EPARSE, line, f[0].col,
                         "omega = %.10g is not greater than %.10g on line %zu (rows must be "
                         "strictly increasing in omega)",
                         row[0], c->data[(c->rows - 1) * 5], c->prev_line);
    }
    c->prev_line = line;
    ++c->rows;
    return GW_OK;
}

/* Columns for the builder, then the gw_hydro. */
static gw_status csv_build(csv_state *c, gw_hydro **out)
{
    size_t rows = c->rows;
    double *cols = malloc(rows * 5 * sizeof(double));
    if (!cols) return GW_ENOMEM;
    for (size_t i = 0; i < rows; ++i)
        for (size_t k = 0; k < 5; ++k) cols[k * rows + i] = c->data[i * 5 + k];
    gw_hydro *h = NULL;
    int x = c->ncols == 5;
    gw_status st = gwi_hydro_build(rows, cols, cols + rows, cols + 2 * rows,
                                   x ? cols + 3 * rows : NULL, x ? cols + 4 * rows : NULL, &h);
    free(cols);
    if (st != GW_OK) {
        gwi_reader_error(c->r, st, 0, 0, "invalid data: %s", gw_strerror(st));
        return st;
    }
    if (c->has_ainf) (void)gw_hydro_set_ainf(h, c->ainf);
    if (c->has_c) (void)gw_hydro_set_restoring(h, c->c55);
    *out = h;
    return GW_OK;
}

gw_status gwi_read_csv(gwi_reader *r, const char *buf, size_t len, int *pair_i, int *pair_j,
                       gw_hydro **out)
{
    csv_state c;
    memset(&c, 0, sizeof c);
    c.r = r;
    c.hi = r->params->dof_i;
    c.hj = r->params->dof_j;
    if (c.hi < 1 || c.hi > 6 || c.hj < 1 || c.hj > 6) c.hi = c.hj = 5;
    const char *p = buf, *end = buf + len;
    size_t line = 0;
    gw_status st = GW_OK, s1;
    field f[CSV_MAX_FIELDS + 1]; /* one more than a row may have, to locate a long row's extra field */
    while (p < end) {
        const char *e = memchr(p, '\n', (size_t)(end - p));
        if (!e) e = end;
        ++line;
        const char *s = p;
        p = e + 1;
        if ((s1 = csv_binary(&c, s, e, line)) != GW_OK) GWI_CHECK(st, s1);
        const char *t = s;
        while (t < e && is_space(*t)) ++t;
        if (t == e) continue; /* blank */
        if (*t == '#') {
            parse_meta(r, t, e, line, &c.ainf, &c.has_ainf, &c.c55, &c.has_c);
            continue;
        }
        size_t nf = split(s, e, f, CSV_MAX_FIELDS + 1);
        if (!c.header_seen) {
            if ((s1 = csv_header(&c, f, nf, line)) != GW_OK) GWI_CHECK(st, s1);
            continue;
        }
        s1 = csv_row(&c, f, nf, (size_t)(e - s), line);
        if (s1 == GW_ENOMEM) GWI_CHECK(st, s1);
        if (s1 != GW_OK) st = s1; /* keep reporting the other rows */
    }
    if (!c.header_seen) GWI_FAIL(r, st, GW_EPARSE, line, 0, "no header row and no data");
    if (st == GW_OK && c.rows < GW_HYDRO_MIN_POINTS)
        GWI_FAIL(r, st, GW_EPARSE, line, 0, "%zu data rows; at least %d are needed", c.rows,
                 GW_HYDRO_MIN_POINTS);
    if (st == GW_OK) st = csv_build(&c, out);
    if (st == GW_OK) {
        *pair_i = c.hi;
        *pair_j = c.hj;
    }
done:
    free(c.data);
    return st;
}

gw_status gwi_read_csv_acc(gwi_reader *r, const char *buf, size_t len, gwi_acc *a)
{
    gw_hydro *h = NULL;
    int di = 5, dj = 5;
    gw_status st = gwi_read_csv(r, buf, len, &di, &dj, &h);
    GWI_TRY(st);
    st = gwi_acc_push_hydro(a, h, di, dj);
    gw_hydro_free(h);
    return st;
}
