/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Reader of time-series CSVs (include/gyrowec/decay.h, docs/formats.md
 * "Time series"): '#' comments, one header row, rows t,x[,more]; the hydro
 * readers' file:line:column messages and locale-independent numbers. The
 * whole file is checked before anything is returned.
 */
#include "hydro_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gyrowec/decay.h>

#define TS_MAX_BYTES ((size_t)1024 * 1024 * 1024)
#define TS_MAX_COLS 64

static int ts_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f'; }

typedef struct ts_field {
    const char *s;
    size_t len, col;
} ts_field;

static size_t ts_split(const char *line, const char *e, ts_field *f, size_t max)
{
    size_t n = 0;
    const char *s = line;
    for (;;) {
        const char *c = memchr(s, ',', (size_t)(e - s));
        const char *fe = c ? c : e, *a = s, *b = fe;
        while (a < b && ts_space(*a)) ++a;
        while (b > a && ts_space(b[-1])) --b;
        if (n < max) f[n].s = a, f[n].len = (size_t)(b - a), f[n].col = (size_t)(a - line) + 1;
        ++n;
        if (!c) break;
        s = c + 1;
    }
    return n;
}

gw_status gw_timeseries_load(const char *path, gw_log_fn log, void *log_user, gw_timeseries *out)
{
    gw_hydro_load_params lp;
    gwi_reader r;
    char *buf = NULL;
    size_t len = 0, line = 0, ncols = 0, rows = 0, cap = 0, prev_line = 0;
    double *tv = NULL, *xv = NULL;
    gw_status st;
    const char *p, *end;
    ts_field f[TS_MAX_COLS + 1];
    if (!path || !out || out->struct_size != sizeof(gw_timeseries)) return GW_EINVAL;
    (void)gw_hydro_load_params_init(&lp);
    lp.log = log, lp.log_user = log_user;
    gwi_reader_init(&r, path, &lp);
    st = gwi_read_file(&r, &buf, &len, TS_MAX_BYTES);
    if (st != GW_OK) {
        gwi_reader_close(&r);
        return st;
    }
    p = buf, end = buf + len;
    while (p < end && st != GW_ENOMEM) {
        const char *e = memchr(p, '\n', (size_t)(end - p)), *s = p, *q;
        size_t nf, k;
        if (!e) e = end;
        ++line;
        p = e + 1;
        for (q = s; q < e; ++q) {
            const unsigned char ch = (unsigned char)*q;
            if (ch == 0 || (ch < 32 && ch != '\t' && ch != '\r' && ch != '\f')) break;
        }
        if (q < e) {
            st = gwi_fail(&r, GW_EPARSE, line, (size_t)(q - s) + 1,
                          "binary data (byte 0x%02x): not a text CSV file", (unsigned char)*q);
            break;
        }
        for (q = s; q < e && ts_space(*q); ++q) {
        }
        if (q == e || *q == '#') continue; /* blank or comment */
        nf = ts_split(s, e, f, TS_MAX_COLS + 1);
        if (ncols == 0) { /* the header */
            double dummy;
            if (gwi_parse_double(&r, f[0].s, f[0].len, &dummy) == GWI_NUM_OK) {
                st = gwi_fail(&r, GW_EPARSE, line, 1, "expected a header row (t,x) before the data");
                break;
            }
            if (nf < 2 || nf > TS_MAX_COLS) {
                st = gwi_fail(&r, GW_EPARSE, line, 1, "header has %zu columns; expected 2 to %d (t,x,...)",
                              nf, TS_MAX_COLS);
                break;
            }
            ncols = nf;
            continue;
        }
        if (nf != ncols) {
            st = gwi_fail(&r, GW_EPARSE, line, nf < ncols ? (size_t)(e - s) + 1 : f[ncols].col,
                          "%s row: %zu fields, the header has %zu", nf < ncols ? "short" : "long", nf, ncols);
            continue;
        }
        {
            double v[2] = {0.0, 0.0};
            int ok = 1;
            for (k = 0; k < ncols; ++k) {
                double y;
                gwi_num_result res = gwi_parse_double(&r, f[k].s, f[k].len, &y);
                if (res != GWI_NUM_OK) {
                    const int shown = (int)(f[k].len > 40 ? 40 : f[k].len);
                    gwi_reader_error(&r, GW_EPARSE, line, f[k].col, "field %zu: %s '%.*s'", k + 1,
                                     res == GWI_NUM_RANGE       ? "number out of range of double"
                                     : res == GWI_NUM_NONFINITE ? "non-finite value"
                                                                : "expected a number, found",
                                     shown, f[k].s);
                    ok = 0;
                } else if (k < 2) {
                    v[k] = y;
                }
            }
            if (!ok) {
                st = GW_EPARSE;
                continue;
            }
            if (rows > 0 && !(v[0] > tv[rows - 1])) {
                st = gwi_fail(&r, GW_EPARSE, line, f[0].col,
                              "t = %.10g is not greater than %.10g on line %zu (t must be strictly "
                              "increasing)",
                              v[0], tv[rows - 1], prev_line);
                continue;
            }
            if (rows == cap) {
                const size_t ncap = cap ? 2 * cap : 1024;
                double *nt = realloc(tv, ncap * sizeof *nt), *nx;
                if (!nt) {
                    st = GW_ENOMEM;
                    break;
                }
                tv = nt;
                nx = realloc(xv, ncap * sizeof *nx);
                if (!nx) {
                    st = GW_ENOMEM;
                    break;
                }
                xv = nx;
                cap = ncap;
            }
            tv[rows] = v[0], xv[rows] = v[1];
            ++rows;
            prev_line = line;
        }
    }
    if (st == GW_OK && ncols == 0) st = gwi_fail(&r, GW_EPARSE, 0, 0, "no header row and no data");
    if (st == GW_OK && rows < 2) st = gwi_fail(&r, GW_EPARSE, 0, 0, "%zu data rows; at least 2 needed", rows);
    if (st == GW_OK && r.errors > 0) st = GW_EPARSE;
    free(buf);
    gwi_reader_close(&r);
    if (st != GW_OK) {
        free(tv);
        free(xv);
        return st;
    }
    if (rows < cap) { /* trim (a failed shrink keeps the larger block) */
        double *nt = realloc(tv, rows * sizeof *nt), *nx = realloc(xv, rows * sizeof *nx);
        if (nt) tv = nt;
        if (nx) xv = nx;
    }
    out->n = rows;
    out->t = tv;
    out->x = xv;
    return GW_OK;
}

void gw_timeseries_free(gw_timeseries *ts)
{
    if (!ts) return;
    free(ts->t);
    free(ts->x);
    ts->t = ts->x = NULL;
    ts->n = 0;
}
