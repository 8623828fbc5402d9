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

gw_status gwi_read_csv(gwi_reader *r, const char *buf, size_t len, int *pair_i, int *pair_j,
                       gw_hydro **out)
{
    int hi = r->params->dof_i, hj = r->params->dof_j;
    if (hi < 1 || hi > 6 || hj < 1 || hj > 6) hi = hj = 5;
    const char *p = buf, *end = buf + len;
    size_t line = 0, ncols = 0, rows = 0, cap = 0;
    double *data = NULL; /* rows x 5, row-major */
    double ainf = 0, c55 = 0;
    int has_ainf = 0, has_c = 0, header_seen = 0;
    size_t prev_line = 0;
    gw_status st = GW_OK;
    field f[CSV_MAX_FIELDS + 1]; /* one more than a row may have, to locate a long row's extra field */

    while (p < end) {
        const char *e = memchr(p, '\n', (size_t)(end - p));
        if (!e) e = end;
        ++line;
        const char *s = p;
        p = e + 1;
        /* NUL or control bytes anywhere: binary junk, one message, stop. */
        for (const char *t = s; t < e; ++t) {
            unsigned char ch = (unsigned char)*t;
            if (ch == 0 || (ch < 32 && ch != '\t' && ch != '\r' && ch != '\f')) {
                gwi_reader_error(r, GW_EPARSE, line, (size_t)(t - s) + 1,
                                 "binary data (byte 0x%02x): not a text CSV file", ch);
                free(data);
                return GW_EPARSE;
            }
        }
        const char *t = s;
        while (t < e && is_space(*t)) ++t;
        if (t == e) continue; /* blank */
        if (*t == '#') {
            parse_meta(r, t, e, line, &ainf, &has_ainf, &c55, &has_c);
            continue;
        }
        size_t nf = split(s, e, f, CSV_MAX_FIELDS + 1);
        if (!header_seen) {
            header_seen = 1;
            double dummy;
            if (nf >= 1 && gwi_parse_double(r, f[0].s, f[0].len, &dummy) == GWI_NUM_OK) {
                gwi_reader_error(r, GW_EPARSE, line, 1,
                                 "expected a header row (omega,A,B[,Fexc_re,Fexc_im]) before the data");
                free(data);
                return GW_EPARSE;
            }
            if (nf != 3 && nf != 5) {
                gwi_reader_error(r, GW_EPARSE, line, 1,
                                 "header has %zu columns; expected 3 (omega,A,B) or 5 (omega,A,B,Fexc_re,Fexc_im)",
                                 nf);
                free(data);
                return GW_EPARSE;
            }
            ncols = nf;
            for (size_t k = 1; k < 3; ++k) {
                int di, dj;
                if (!header_pair(&f[k], &di, &dj)) continue;
                if (r->pair_requested && (di != r->params->dof_i || dj != r->params->dof_j)) {
                    gwi_reader_error(r, GW_EINVAL, line, f[k].col,
                                     "file holds DOF pair (%d,%d); (%d,%d) was requested", di, dj,
                                     r->params->dof_i, r->params->dof_j);
                    free(data);
                    return GW_EINVAL;
                }
                hi = di, hj = dj;
            }
            continue;
        }
        if (nf != ncols) {
            gwi_reader_error(r, GW_EPARSE, line, nf < ncols ? (size_t)(e - s) + 1 : f[ncols].col,
                             "%s row: %zu fields, the header has %zu", nf < ncols ? "short" : "long",
                             nf, ncols);
            st = GW_EPARSE;
            continue;
        }
        if (rows == cap) {
            size_t ncap = cap ? cap * 2 : 256;
            double *nd = realloc(data, ncap * 5 * sizeof(double));
            if (!nd) {
                free(data);
                return GW_ENOMEM;
            }
            data = nd;
            cap = ncap;
        }
        double *row = data + rows * 5;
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
        if (!row_ok) {
            st = GW_EPARSE;
            continue;
        }
        if (ncols == 3) row[3] = row[4] = 0.0;
        if (!(row[0] > 0.0)) {
            gwi_reader_error(r, GW_EPARSE, line, f[0].col, "omega = %g: must be > 0", row[0]);
            st = GW_EPARSE;
            continue;
        }
        if (rows > 0 && !(row[0] > data[(rows - 1) * 5])) {
            gwi_reader_error(r, GW_EPARSE, line, f[0].col,
                             "omega = %.10g is not greater than %.10g on line %zu (rows must be "
                             "strictly increasing in omega)",
                             row[0], data[(rows - 1) * 5], prev_line);
            st = GW_EPARSE;
            continue;
        }
        prev_line = line;
        ++rows;
    }
    if (!header_seen) {
        gwi_reader_error(r, GW_EPARSE, line, 0, "no header row and no data");
        free(data);
        return GW_EPARSE;
    }
    if (st == GW_OK && rows < GW_HYDRO_MIN_POINTS) {
        gwi_reader_error(r, GW_EPARSE, line, 0, "%zu data rows; at least %d are needed", rows,
                         GW_HYDRO_MIN_POINTS);
        st = GW_EPARSE;
    }
    if (st != GW_OK) {
        free(data);
        return st;
    }
    /* transpose into columns for the builder */
    double *cols = malloc(rows * 5 * sizeof(double));
    if (!cols) {
        free(data);
        return GW_ENOMEM;
    }
    for (size_t i = 0; i < rows; ++i)
        for (size_t k = 0; k < 5; ++k) cols[k * rows + i] = data[i * 5 + k];
    free(data);
    gw_hydro *h = NULL;
    st = gwi_hydro_build(rows, cols, cols + rows, cols + 2 * rows, ncols == 5 ? cols + 3 * rows : NULL,
                         ncols == 5 ? cols + 4 * rows : NULL, &h);
    free(cols);
    if (st != GW_OK) {
        gwi_reader_error(r, st, 0, 0, "invalid data: %s", gw_strerror(st));
        return st;
    }
    if (has_ainf) (void)gw_hydro_set_ainf(h, ainf);
    if (has_c) (void)gw_hydro_set_restoring(h, c55);
    *out = h;
    *pair_i = hi;
    *pair_j = hj;
    return GW_OK;
}

gw_status gwi_read_csv_acc(gwi_reader *r, const char *buf, size_t len, gwi_acc *a)
{
    gw_hydro *h = NULL;
    int di = 5, dj = 5;
    gw_status st = gwi_read_csv(r, buf, len, &di, &dj, &h);
    if (st != GW_OK) return st;
    st = gwi_acc_push_hydro(a, h, di, dj);
    gw_hydro_free(h);
    return st;
}
