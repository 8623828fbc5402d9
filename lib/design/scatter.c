/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Scatter diagrams for site design: the object (bins of Hs, period and
 * probability), made from arrays or read from a CSV in long format
 * (hs,tp,p rows, header optional, columns named in any order) or matrix
 * format (a header row of periods after a label cell, then Hs and one
 * weight per period). Weights are normalised to probabilities; zero bins
 * are dropped; negative weights and empty diagrams are refused.
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common/file_io.h"
#include "common/error_private.h"
#include "common/gw_internal.h"
#include "design/design_internal.h"

#define GWI_SC_MAXCOLS 256
#define GWI_SC_LINE 8192

/* the log lines through the host tier's one formatter (lib/io/log.c) */
#define logf_(...) ((void)gwi_logf(__VA_ARGS__))

gw_status gw_design_scatter_create(size_t n, const double *hs, const double *period,
                                   const double *weight, int kind, gw_log_fn log, void *log_user,
                                   gw_design_scatter **out)
{
    double sum = 0.0, wmax = 0.0;
    size_t m = 0;
    gw_design_scatter *s;
    if (!out || !hs || !period || !weight) return GW_EINVAL;
    if (n == 0) {
        logf_(log, log_user, GW_EINVAL, "scatter: no sea states");
        return GW_EINVAL;
    }
    /* more bins than the address space holds cannot be the caller's arrays: not read */
    if (n > SIZE_MAX / sizeof(double)) {
        logf_(log, log_user, GW_EINVAL, "scatter: %zu bins do not fit the address space", n);
        return GW_EINVAL;
    }
    if (kind != GW_DESIGN_PERIOD_TP && kind != GW_DESIGN_PERIOD_TE) {
        logf_(log, log_user, GW_EINVAL, "scatter: kind %d is not GW_DESIGN_PERIOD_TP or _TE", kind);
        return GW_EINVAL;
    }
    for (size_t i = 0; i < n; ++i) {
        if (!isfinite(hs[i]) || !isfinite(period[i]) || !isfinite(weight[i])) {
            logf_(log, log_user, GW_ENONFINITE, "scatter: bin %zu is not finite", i);
            return GW_ENONFINITE;
        }
        if (hs[i] < 0.0 || !(period[i] > 0.0) || weight[i] < 0.0) {
            logf_(log, log_user, GW_EINVAL,
                  "scatter: bin %zu (Hs %g, period %g, weight %g): %s", i, hs[i], period[i], weight[i],
                  weight[i] < 0.0 ? "negative probability" : hs[i] < 0.0 ? "negative Hs" : "period <= 0");
            return GW_EINVAL;
        }
        if (weight[i] > wmax) wmax = weight[i];
        if (weight[i] > 0.0) ++m;
    }
    /* Sum of weight / wmax (each <= 1, the sum <= n): weights near DBL_MAX
       cannot overflow it, and tiny (subnormal) ones keep their ratios. */
    for (size_t i = 0; m > 0 && i < n; ++i) sum += weight[i] / wmax;
    if (!(sum > 0.0) || m == 0) {
        logf_(log, log_user, GW_EINVAL, "scatter: every weight is 0 (empty diagram)");
        return GW_EINVAL;
    }
    s = calloc(1, sizeof *s);
    if (!s) return GW_ENOMEM;
    s->bins = malloc(m * sizeof *s->bins);
    if (!s->bins) {
        free(s);
        return GW_ENOMEM;
    }
    s->n = 0;
    s->kind = kind;
    for (size_t i = 0; i < n; ++i) {
        if (!(weight[i] > 0.0)) continue;
        s->bins[s->n].hs = hs[i];
        s->bins[s->n].period = period[i];
        s->bins[s->n].p = (weight[i] / wmax) / sum;
        ++s->n;
    }
    sum *= wmax; /* the weights' own sum (may be +Inf for weights near DBL_MAX; only logged) */
    if (fabs(sum - 1.0) > 1e-9)
        logf_(log, log_user, GW_OK,
              "scatter: weights sum to %.10g, normalised to probabilities (%zu bins%s)", sum, s->n,
              fabs(sum - 8766.0) < 0.02 * 8766.0 ? "; hours per year?" : "");
    if (m < n) logf_(log, log_user, GW_OK, "scatter: %zu bins of weight 0 dropped", n - m);
    *out = s;
    return GW_OK;
}

size_t gw_design_scatter_size(const gw_design_scatter *s) { return s ? s->n : 0; }

int gw_design_scatter_period(const gw_design_scatter *s) { return s ? s->kind : -1; }

/* the getter grammar (issue 27); the v0.2 names above and below stay as aliases */
gw_status gw_design_scatter_count(const gw_design_scatter *s, size_t *n)
{
    if (!s || !n) return GW_EINVAL;
    *n = s->n;
    return GW_OK;
}

gw_status gw_design_scatter_get_period(const gw_design_scatter *s, int *kind)
{
    if (!s || !kind) return GW_EINVAL;
    *kind = s->kind;
    return GW_OK;
}

gw_status gw_design_scatter_get_bin(const gw_design_scatter *s, size_t i, double *hs, double *period,
                                    double *probability)
{
    return gw_design_scatter_get(s, i, hs, period, probability);
}

gw_status gw_design_scatter_get(const gw_design_scatter *s, size_t i, double *hs, double *period,
                                double *probability)
{
    if (!s) return GW_EINVAL;
    if (i >= s->n) return GW_ESIZE;
    if (hs) *hs = s->bins[i].hs;
    if (period) *period = s->bins[i].period;
    if (probability) *probability = s->bins[i].p;
    return GW_OK;
}

void gw_design_scatter_free(gw_design_scatter *s)
{
    if (!s) return;
    free(s->bins);
    free(s);
}

/* ---- CSV reader ------------------------------------------------------------------ */
typedef struct rows {
    double *hs, *t, *w;
    size_t n, cap;
} rows;

static int rows_push(rows *r, double hs, double t, double w)
{
    if (r->n == r->cap) {
        size_t nc = r->cap ? 2 * r->cap : 64;
        double *a = realloc(r->hs, nc * sizeof *a);
        if (!a) return 0;
        r->hs = a;
        a = realloc(r->t, nc * sizeof *a);
        if (!a) return 0;
        r->t = a;
        a = realloc(r->w, nc * sizeof *a);
        if (!a) return 0;
        r->w = a;
        r->cap = nc;
    }
    r->hs[r->n] = hs, r->t[r->n] = t, r->w[r->n] = w;
    ++r->n;
    return 1;
}

/* split a line at , ; tab or blanks; returns the number of fields */
static size_t split(char *line, char **f, size_t maxf)
{
    size_t n = 0;
    char *p = line;
    int sep_comma = strpbrk(line, ",;\t") != NULL;
    while (*p && n < maxf) {
        while (*p == ' ' || (!sep_comma && *p == '\t')) ++p;
        f[n++] = p;
        if (sep_comma) {
            while (*p && *p != ',' && *p != ';' && *p != '\t') ++p;
        } else {
            while (*p && *p != ' ' && *p != '\t') ++p;
        }
        char *end = p;
        while (end > f[n - 1] && isspace((unsigned char)end[-1])) --end;
        if (*p) {
            *p = '\0';
            ++p;
            if (!sep_comma)
                while (*p == ' ' || *p == '\t') ++p;
        }
        *end = '\0';
        if (!sep_comma && !*p) break;
    }
    return n;
}

static int number(const char *s, double *v)
{
    char *end;
    if (!*s) return 0;
    errno = 0;
    *v = strtod(s, &end);
    while (isspace((unsigned char)*end)) ++end;
    return *end == '\0' && end != s;
}

/* case-insensitive: s contains w (anywhere, or at the start when prefix) */
static int has_word_(const char *s, const char *w, int prefix)
{
    char low[128];
    size_t i;
    for (i = 0; s[i] && i + 1 < sizeof low; ++i) low[i] = (char)tolower((unsigned char)s[i]);
    low[i] = '\0';
    if (prefix) {
        const size_t n = strlen(w);
        return i >= n && memcmp(low, w, n) == 0;
    }
    return strstr(low, w) != NULL;
}
static int has_word(const char *s, const char *w) { return has_word_(s, w, 0); }
static int starts(const char *s, const char *w) { return has_word_(s, w, 1); }

gw_status gw_design_scatter_load(const char *path, gw_log_fn log, void *log_user,
                                 gw_design_scatter **out)
{
    char line[GWI_SC_LINE], *f[GWI_SC_MAXCOLS], why[256], *text = NULL;
    size_t text_len = 0, pos = 0;
    double periods[GWI_SC_MAXCOLS];
    size_t np = 0, lineno = 0;
    int layout = 0; /* 0 unknown, 1 long, 2 matrix */
    int col_hs = 0, col_t = 1, col_w = 2, kind = GW_DESIGN_PERIOD_TP;
    rows r = {0};
    gw_status st = GW_OK;
    if (!path || !out) return GW_EINVAL;
    /* regular files only, size-capped (a device or FIFO would never end) */
    st = gwi_read_regular(path, GWI_TEXT_MAX_BYTES, &text, &text_len, why, sizeof why);
    if (st != GW_OK) {
        if (st != GW_ENOMEM) logf_(log, log_user, st, "%s: %s", path, why);
        return st;
    }
    while (st == GW_OK && pos < text_len) {
        const char *ls = text + pos, *nl = memchr(ls, '\n', text_len - pos);
        size_t len = nl ? (size_t)(nl - ls) : text_len - pos, n;
        pos += len + (nl ? 1 : 0);
        ++lineno;
        if (len >= sizeof line) {
            logf_(log, log_user, GW_EPARSE, "%s:%zu: line too long (over %zu bytes)", path, lineno,
                  sizeof line - 1);
            st = GW_EPARSE;
            break;
        }
        if (memchr(ls, '\0', len)) {
            logf_(log, log_user, GW_EPARSE, "%s:%zu: NUL byte: not a text file", path, lineno);
            st = GW_EPARSE;
            break;
        }
        memcpy(line, ls, len);
        line[len] = '\0';
        char *p = line;
        while (isspace((unsigned char)*p)) ++p;
        if (*p == '\0' || *p == '#' || *p == '%') continue;
        n = split(p, f, GWI_SC_MAXCOLS);
        double v[GWI_SC_MAXCOLS];
        int numeric_tail = n >= 2, numeric_all;
        for (size_t i = 1; i < n; ++i)
            if (!number(f[i], &v[i])) numeric_tail = 0;
        numeric_all = numeric_tail && number(f[0], &v[0]);
        if (layout == 0) {
            if (numeric_all) {
                if (n != 3) {
                    logf_(log, log_user, GW_EPARSE,
                          "%s:%zu: %zu numbers without a header: expected hs,tp,p (long format) or "
                          "a header row of periods (matrix format)", path, lineno, n);
                    st = GW_EPARSE;
                    break;
                }
                layout = 1; /* long, no header: hs, tp, weight */
            } else if (numeric_tail && n >= 2) {
                layout = 2; /* matrix: label cell, then periods */
                if (has_word(f[0], "te") && !has_word(f[0], "tp")) kind = GW_DESIGN_PERIOD_TE;
                np = n - 1;
                for (size_t i = 1; i < n; ++i) periods[i - 1] = v[i];
                continue;
            } else {
                /* long format header */
                col_hs = col_t = col_w = -1;
                for (size_t i = 0; i < n; ++i) {
                    if (starts(f[i], "hs") || has_word(f[i], "height")) col_hs = (int)i;
                    else if (starts(f[i], "te")) col_t = (int)i, kind = GW_DESIGN_PERIOD_TE;
                    else if (starts(f[i], "tp") || has_word(f[i], "period")) col_t = (int)i;
                    else col_w = (int)i; /* p, prob, probability, hours, occurrence, count */
                }
                if (col_hs < 0 || col_t < 0 || col_w < 0 || n != 3) {
                    logf_(log, log_user, GW_EPARSE,
                          "%s:%zu: header must name three columns: hs, tp (or te), and a weight "
                          "(p, probability, hours)", path, lineno);
                    st = GW_EPARSE;
                    break;
                }
                layout = 1;
                continue;
            }
        }
        if (!numeric_all) {
            logf_(log, log_user, GW_EPARSE, "%s:%zu: a field is not a number", path, lineno);
            st = GW_EPARSE;
            break;
        }
        if (layout == 1) {
            if (n != 3) {
                logf_(log, log_user, GW_EPARSE, "%s:%zu: expected 3 fields, found %zu", path, lineno, n);
                st = GW_EPARSE;
                break;
            }
            if (!rows_push(&r, v[col_hs], v[col_t], v[col_w])) st = GW_ENOMEM;
        } else {
            if (n != np + 1) {
                logf_(log, log_user, GW_EPARSE, "%s:%zu: expected Hs and %zu weights, found %zu fields",
                      path, lineno, np, n);
                st = GW_EPARSE;
                break;
            }
            for (size_t i = 0; i < np && st == GW_OK; ++i)
                if (!rows_push(&r, v[0], periods[i], v[i + 1])) st = GW_ENOMEM;
        }
    }
    free(text);
    if (st == GW_OK && r.n == 0) {
        logf_(log, log_user, GW_EINVAL, "%s: no sea states (empty scatter diagram)", path);
        st = GW_EINVAL;
    }
    if (st == GW_OK) st = gw_design_scatter_create(r.n, r.hs, r.t, r.w, kind, log, log_user, out);
    free(r.hs), free(r.t), free(r.w);
    return st;
}
