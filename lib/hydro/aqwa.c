/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * AQWA readers: the .AH1 hydrodynamic database (header with bodies,
 * headings and frequencies, then keyword sections GENERAL, HYDSTIFFNESS,
 * ADDEDMASS, DAMPING, ADDEDMASS_HF, FORCERAO, ...) and the .LIS listing
 * (wave frequency and direction tables of every structure, per-frequency
 * ADDED  MASS / DAMPING matrices, FROUDE KRYLOV + DIFFRACTION force tables
 * with one or several headings (a heading per table, or several in one
 * table separated by blank lines as AQWA 2023 R1 prints them), and the
 * hydrostatic stiffness: "TOTAL HYDROSTATIC STIFFNESS" (Z RX RY RZ columns,
 * 2020 R1 and later) or "STIFFNESS MATRIX AT THE CENTRE OF GRAVITY" (Z RX RY
 * columns, 19.1)).
 * AQWA is dimensional SI about the CoG. Its phase (degrees) is negated to
 * get e^{+iwt}: X = amp * exp(-i phase). AQWA has no A_inf; the added mass
 * at 100 rad/s (LHFR option) is reported separately, never as A_inf.
 */
#include "readers.h"
#include "scan.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>


#define AQWA_MAX_FREQ 100000L
#define AQWA_OMEGA_HF 100.0

static int is_keyword_line(const char *s, const char *e)
{
    return s < e && ((*s >= 'A' && *s <= 'Z') || (*s >= 'a' && *s <= 'z'));
}

static void note_dimensional(gwi_reader *r, double rho, double g)
{
    const gw_hydro_load_params *p = r->params;
    if ((p->rho > 0 && p->rho != rho) || (p->g > 0 && p->g != g))
        gwi_reader_note(r, "AQWA output is dimensional: its rho = %g, g = %g are kept (the "
                           "requested rho/g are not applied)",
                        rho, g);
}

/* ---- .AH1 ------------------------------------------------------------------ */

typedef struct ah1 {
    gwi_reader *r;
    gwi_acc *a;
    long nb, nh, nf;      /* from the header block(s) */
    double *heads, *freqs;
    size_t *hk;           /* accumulator heading index of each AH1 heading */
    int blocks;           /* header blocks (one per structure in multi-body files) */
    int have_c, have_hf;
} ah1;

/* One header block "n nh nf headings... frequencies..." starting on line (s,e). */
static gw_status ah1_header_block(ah1 *h, gwi_lines *L, const char **s, const char **e)
{
    gwi_reader *r = h->r;
    gwi_tok t[12];
    long v[3] = {-1, -1, -1};
    size_t nv = 0, got = 0, want = 0;
    double *hd = NULL, *fq = NULL;
    gw_status st = GW_OK;
    for (;;) {
        size_t n = gwi_tokens(*s, *s, *e, t, 12);
        for (size_t k = 0; k < n && k < 12; ++k) {
            if (nv < 3) {
                static const char *const what[3] = {"structure/bodies", "number of headings",
                                                    "number of frequencies"};
                if (!gwi_tok_int(r, &t[k], L->line, what[nv], 1, AQWA_MAX_FREQ, &v[nv]))
                    GWI_CHECK(st, GW_EPARSE);
                if (++nv == 3) {
                    want = (size_t)(v[1] + v[2]);
                    hd = malloc((size_t)v[1] * sizeof *hd);
                    fq = malloc((size_t)v[2] * sizeof *fq);
                    if (!hd || !fq) GWI_CHECK(st, GW_ENOMEM);
                }
                continue;
            }
            if (got >= want)
                GWI_FAIL(r, st, GW_EPARSE, L->line, t[k].col,
                         "extra number: the header announces %ld headings and %ld frequencies",
                         v[1], v[2]);
            double x;
            if (!gwi_tok_double(r, &t[k], L->line, got < (size_t)v[1] ? "heading" : "frequency",
                                &x))
                GWI_CHECK(st, GW_EPARSE);
            if (got < (size_t)v[1]) hd[got] = x;
            else fq[got - (size_t)v[1]] = x;
            ++got;
        }
        if (nv == 3 && got == want) break;
        if (!gwi_lines_next(L, s, e) || is_keyword_line(*s, *e)) break;
    }
    if (nv < 3 || got != want)
        GWI_FAIL(r, st, GW_EPARSE, L->line, 0,
                 "incomplete header: expected 'bodies headings frequencies', the headings [deg] "
                 "and the frequencies [rad/s]");
    if (h->blocks == 0) {
        h->nb = v[0];
        h->nh = v[1];
        h->nf = v[2];
        h->heads = hd;
        h->freqs = fq;
        hd = fq = NULL;
    } else if (v[1] != h->nh || v[2] != h->nf ||
               memcmp(hd, h->heads, (size_t)v[1] * sizeof *hd) != 0 ||
               memcmp(fq, h->freqs, (size_t)v[2] * sizeof *fq) != 0) {
        GWI_FAIL(r, st, GW_EUNSUP, L->line, 0,
                 "header block %d: headings or frequencies differ from the first block (not "
                 "supported)",
                 h->blocks + 1);
    }
    h->blocks++;
    if (h->blocks > h->nb) h->nb = h->blocks;
done:
    free(hd);
    free(fq);
    return st;
}

/* Header: one block, or one per structure (multi-body files); stops on the first keyword. */
static gw_status ah1_header(ah1 *h, gwi_lines *L, const char **s, const char **e, int *more)
{
    gw_status st = GW_OK;
    *more = 0;
    while (gwi_lines_next(L, s, e)) {
        const char *q = *s;
        while (q < *e && *q == ' ') ++q;
        if (q == *e || *q == '*') continue;
        if (is_keyword_line(*s, *e)) {
            *more = 1;
            break;
        }
        GWI_CHECK(st, ah1_header_block(h, L, s, e));
        if (*s < *e && is_keyword_line(*s, *e)) {
            *more = 1;
            break;
        }
    }
    if (h->blocks == 0)
        GWI_FAIL(h->r, st, GW_EPARSE, L->line, 0,
                 "incomplete header: expected 'bodies headings frequencies', the headings [deg] "
                 "and the frequencies [rad/s]");
    h->hk = malloc((size_t)h->nh * sizeof *h->hk);
    if (!h->hk) GWI_CHECK(st, GW_ENOMEM);
    for (long k = 0; k < h->nh; ++k) GWI_CHECK(st, gwi_acc_heading(h->a, h->heads[k], &h->hk[k]));
done:
    return st;
}

/* GENERAL: "n depth rho g ..." (18.2 and later) or "depth rho g ..." (older): g
   is the value near 9.8 and rho the one before it. */
static gw_status ah1_general(ah1 *h, const gwi_tok *t, size_t n, size_t line)
{
    double v[8];
    size_t nv = n < 8 ? n : 8;
    for (size_t k = 0; k < nv; ++k)
        if (!gwi_tok_double(h->r, &t[k], line, "GENERAL value", &v[k])) return GW_EPARSE;
    for (size_t k = 1; k < nv; ++k)
        if (v[k] > 9.0 && v[k] < 10.5 && v[k - 1] > 500.0 && v[k - 1] < 2000.0) {
            gwi_acc_fluid(h->a, v[k - 1], v[k]);
            note_dimensional(h->r, v[k - 1], v[k]);
            if (k >= 2) h->a->depth = v[k - 2] > 0.0 ? v[k - 2] : NAN;
            return GW_OK;
        }
    return gwi_fail(h->r, GW_EPARSE, line, 0,
                     "GENERAL: expected '[n] depth rho g' (rho ~ 1000 kg/m^3, g ~ 9.8 m/s^2)");
}

/* The 6 (or 2) rows of a matrix record; the first row's values follow nint indices. */
static gw_status ah1_matrix(ah1 *h, gwi_lines *L, const gwi_tok *t0, size_t nint, size_t nrow,
                            const char *kw, double m[6][6])
{
    gwi_tok t[12];
    const char *s, *e;
    for (size_t row = 0; row < nrow; ++row) {
        const gwi_tok *tt = t0 + nint;
        if (row > 0) {
            if (!gwi_lines_next(L, &s, &e)) {
                return gwi_fail(h->r, GW_EPARSE, L->line, 0, "%s: file ends inside a matrix",
                                 kw);
            }
            size_t n = gwi_tokens(s, s, e, t, 12);
            if (n != 6) {
                return gwi_fail(h->r, GW_EPARSE, L->line, 0,
                                 "%s: %zu fields: expected 6 values (row %zu)", kw, n, row + 1);
            }
            tt = t;
        }
        for (size_t k = 0; k < 6; ++k)
            if (!gwi_tok_double(h->r, &tt[k], L->line, kw, &m[row][k])) return GW_EPARSE;
    }
    return GW_OK;
}

enum { AH_OTHER, AH_STIFF, AH_A, AH_B, AH_HF, AH_X, AH_GENERAL };

static gw_status ah1_store(ah1 *h, int kind, const long *idx, double m[6][6], size_t line)
{
    gw_status st = GW_OK;
    int bi = 6 * (int)(idx[0] - 1), bj = 6 * (int)(idx[1] - 1);
    for (int i = 0; i < 6 && st == GW_OK; ++i)
        for (int j = 0; j < 6 && st == GW_OK; ++j) {
            if (kind == AH_STIFF) st = gwi_acc_rest(h->a, line, bi + i, bi + j, m[i][j]);
            else if (kind == AH_HF) st = gwi_acc_hf(h->a, AQWA_OMEGA_HF, bi + i, bj + j, m[i][j]);
            else if (kind == AH_A || kind == AH_B) {
                double w = h->freqs[idx[2] - 1];
                st = gwi_acc_rad_part(h->a, line, w, bi + i, bj + j, kind == AH_A ? 1u : 2u,
                                      m[i][j]);
            }
        }
    if (kind == AH_STIFF) h->have_c = 1;
    if (kind == AH_HF) h->have_hf = 1;
    if (kind == AH_X) {
        double w = h->freqs[idx[2] - 1];
        size_t k = h->hk[idx[1] - 1];
        for (int i = 0; i < 6 && st == GW_OK; ++i)
            st = gwi_acc_exc(h->a, line, w, k, bi + i, m[0][i] * cos(m[1][i] * GWI_M_PI / 180.0),
                             -m[0][i] * sin(m[1][i] * GWI_M_PI / 180.0));
    }
    return st;
}

static int ah1_kind(const char *s, const char *e, char *kw, size_t cap)
{
    size_t kl = 0;
    while (s + kl < e && kl < cap - 1 && s[kl] != ' ' && s[kl] != '\t') {
        kw[kl] = s[kl];
        ++kl;
    }
    kw[kl] = '\0';
    static const char *const names[] = {"HYDSTIFFNESS", "ADDEDMASS", "DAMPING",
                                        "ADDEDMASS_HF", "FORCERAO",  "GENERAL"};
    for (int k = 0; k < 6; ++k)
        if (strcmp(kw, names[k]) == 0) return k + 1;
    return AH_OTHER;
}

/* One record of section kind on line (s,e). */
static gw_status ah1_record(ah1 *h, gwi_lines *L, int kind, const char *kw, const char *s,
                            const char *e)
{
    gwi_tok t[12];
    size_t n = gwi_tokens(s, s, e, t, 12);
    if (kind == AH_GENERAL) return ah1_general(h, t, n, L->line);
    size_t nint = kind == AH_STIFF ? 1 : kind == AH_HF ? 2 : 3;
    if (n != nint + 6) {
        return gwi_fail(h->r, GW_EPARSE, L->line, 0,
                         "%s: %zu fields: expected %zu indices and 6 values", kw, n, nint);
    }
    long idx[3] = {1, 1, 1};
    static const char *const iname[3] = {"body", "index", "frequency index"};
    for (size_t k = 0; k < nint; ++k) {
        long hiv = (k == 0) ? h->nb : (kind == AH_X && k == 1) ? h->nh : (k == 2) ? h->nf : h->nb;
        if (!gwi_tok_int(h->r, &t[k], L->line, iname[k], 1, hiv, &idx[k])) return GW_EPARSE;
    }
    if (kind == AH_STIFF) idx[1] = idx[0];
    double m[6][6];
    size_t line = L->line;
    gw_status st = ah1_matrix(h, L, t, nint, kind == AH_X ? 2 : 6, kw, m);
    return st == GW_OK ? ah1_store(h, kind, idx, m, line) : st;
}

static gw_status ah1_sections(ah1 *h, gwi_lines *L, const char *s, const char *e)
{
    gw_status st = GW_OK;
    for (;;) {
        char kw[32];
        int kind = ah1_kind(s, e, kw, sizeof kw), more = 0;
        while ((more = gwi_lines_next(L, &s, &e)) != 0) {
            if (gwi_blank(s, e)) continue;
            if (is_keyword_line(s, e)) break;
            if (kind != AH_OTHER) GWI_CHECK(st, ah1_record(h, L, kind, kw, s, e));
        }
        if (!more) break;
    }
done:
    return st;
}

gw_status gwi_read_aqwa_ah1(gwi_reader *r, const char *buf, size_t len, gwi_acc *a)
{
    ah1 h;
    memset(&h, 0, sizeof h);
    h.r = r;
    h.a = a;
    a->format = "AQWA .AH1";
    a->what_x = "FORCERAO";
    gwi_lines L;
    const char *s = NULL, *e = NULL;
    int more;
    gwi_lines_init(&L, buf, len);
    gw_status st = ah1_header(&h, &L, &s, &e, &more);
    if (st == GW_OK && more) st = ah1_sections(&h, &L, s, e);
    if (st == GW_OK) {
        a->nbodies = (int)h.nb;
        if (h.have_hf)
            gwi_reader_note(r, "ADDEDMASS_HF (A at %g rad/s) is not A_inf: not used as A_inf "
                               "(gw_hydro_ainf_high_frequency reports it)",
                            AQWA_OMEGA_HF);
        if (!h.have_c) gwi_reader_note(r, "no HYDSTIFFNESS: no restoring");
    }
    free(h.heads);
    free(h.freqs);
    free(h.hk);
    return st;
}

/* ---- .LIS ------------------------------------------------------------------ */

/* Number N after "S T R U C T U R E" (digits may be spaced); 0 if none. */
static long lis_structure(const char *s, const char *e)
{
    const char *q = gwi_find(s, e, "S T R U C T U R E");
    if (!q) return 0;
    q += 17;
    while (q < e && *q == ' ') ++q;
    long v = 0;
    int nd = 0;
    while (q < e && nd < 6) {
        if (*q >= '0' && *q <= '9') {
            v = v * 10 + (*q - '0');
            ++nd;
            ++q;
        } else if (*q == ' ' && q + 1 < e && q[1] >= '0' && q[1] <= '9') {
            ++q;
        } else {
            break;
        }
    }
    return nd ? v : 0;
}

static int lis_dof_label(const gwi_tok *t)
{
    static const char *const lab[6] = {"X", "Y", "Z", "RX", "RY", "RZ"};
    for (int k = 0; k < 6; ++k)
        if (t->len == strlen(lab[k]) && memcmp(t->s, lab[k], t->len) == 0) return k + 1;
    return 0;
}

/* Read a labelled 6x6 matrix (rows "X v v v v v v" ... "RZ ..."). */
static gw_status lis_matrix(gwi_reader *r, gwi_lines *L, const char *what, double m[6][6])
{
    const char *s, *e;
    gwi_tok t[8];
    int rows = 0;
    unsigned seen = 0;
    while (rows < 6) {
        if (!gwi_lines_next(L, &s, &e)) {
            return gwi_fail(r, GW_EPARSE, L->line, 0, "%s: file ends inside the matrix", what);
        }
        if (gwi_blank(s, e)) continue;
        size_t n = gwi_tokens(s, s, e, t, 8);
        int d = lis_dof_label(&t[0]);
        if (!d) {
            if (t[0].s[0] == '-') continue; /* underline */
            return gwi_fail(r, GW_EPARSE, L->line, t[0].col,
                             "%s: expected a row 'X|Y|Z|RX|RY|RZ' and 6 numbers", what);
        }
        if (n >= 2 && lis_dof_label(&t[1])) continue; /* column header */
        if (n != 7) {
            return gwi_fail(r, GW_EPARSE, L->line, 0, "%s: %zu fields: expected a label and 6 "
                                                       "numbers", what, n);
        }
        if (seen & (1u << d)) {
            return gwi_fail(r, GW_EPARSE, L->line, t[0].col, "%s: row %.*s given twice", what,
                             (int)t[0].len, t[0].s);
        }
        seen |= 1u << d;
        for (int k = 0; k < 6; ++k)
            if (!gwi_tok_double(r, &t[1 + k], L->line, what, &m[d - 1][k])) return GW_EPARSE;
        ++rows;
    }
    return GW_OK;
}

/* Frequencies of each structure's table (rad/s, 7 digits). */
typedef struct lis_table {
    long st;
    double w;
} lis_table;

typedef struct lis {
    gwi_reader *r;
    gwi_acc *a;
    lis_table *tab;
    size_t nt, capt;
    lis_table *dirs, *xseen; /* (structure, direction [deg]): listed / with a force table */
    size_t nd, capd, nx, capx;
    long cur, max_struct;
    int lh_mode, lh_struct;
    double lh_freq, cur_w;
    size_t cur_w_line;
    unsigned char have_c[1000];
    int have_hf, any_rad;
    double rho, g;
} lis;

static gw_status lis_push(lis_table **tab, size_t *n, size_t *cap, long st, double w)
{
    if (*n == *cap) {
        size_t ncap = *cap ? *cap * 2 : 64;
        if (ncap > (size_t)AQWA_MAX_FREQ) return GW_EPARSE;
        lis_table *nt = realloc(*tab, ncap * sizeof *nt);
        if (!nt) return GW_ENOMEM;
        *tab = nt;
        *cap = ncap;
    }
    (*tab)[*n].st = st;
    (*tab)[*n].w = w;
    (*n)++;
    return GW_OK;
}

static gw_status lis_add_table(lis *L, long st, double w)
{
    return lis_push(&L->tab, &L->nt, &L->capt, st, w);
}

/* 1 if (st, deg) is in tab (within 0.01 deg). */
static int lis_has(const lis_table *tab, size_t n, long st, double deg)
{
    for (size_t k = 0; k < n; ++k)
        if (tab[k].st == st && fabs(tab[k].w - deg) <= 0.01) return 1;
    return 0;
}

/* The table frequency of structure st nearest w (within tol), or the by_row-th
   one; NAN if none. A structure the table does not list uses the first
   structure's frequencies (they are the same for all structures). */
static double lis_table_w(const lis *L, long st, double w, double tol, size_t row, int by_row)
{
    size_t k = 0;
    double best = INFINITY, bw = NAN;
    int listed = 0;
    for (size_t q = 0; q < L->nt && !listed; ++q) listed = L->tab[q].st == st;
    if (!listed && L->nt > 0) st = L->tab[0].st;
    for (size_t q = 0; q < L->nt; ++q) {
        if (L->tab[q].st != st) continue;
        if (by_row) {
            if (k++ == row) return fabs(L->tab[q].w - w) <= tol ? L->tab[q].w : NAN;
            continue;
        }
        if (fabs(L->tab[q].w - w) < best) best = fabs(L->tab[q].w - w), bw = L->tab[q].w;
    }
    return best <= tol ? bw : NAN;
}

/* 1 if the token has a decimal point or an exponent (a real, not an index). */
static int tok_is_real(const gwi_reader *r, const gwi_tok *t)
{
    long v;
    return !gwi_tok_is_int(t, &v) && gwi_tok_is_double(r, t, NULL);
}

/* The wave frequency / direction section, from its "(RAD/SEC)  (HERTZ)"
   header to the next section: frequency rows "[struct] idx freq ...", the
   "STRUCTURE  DIRECTIONS" table ("struct deg deg ...", continued by lines of
   degrees), page marks, repeated headings and underlines. Multi-structure
   listings (AQWA 2023 R1) print a structure's directions before the next
   structure's frequencies. The line that ends the section is left unread. */
static gw_status lis_freq_table(lis *L, gwi_lines *lines)
{
    const char *s, *e;
    gwi_tok t[20];
    long tab_struct = 0, dir_struct = 0;
    int in_dirs = 0;
    for (;;) {
        gwi_lines save = *lines;
        if (!gwi_lines_next(lines, &s, &e)) break;
        size_t n = gwi_tokens(s, s, e, t, 20);
        long a, b2;
        if (n == 0 || t[0].s[0] == '-') continue; /* blank, underline */
        if (n == 1 && t[0].len == 1 && t[0].s[0] == '1') continue; /* page mark */
        if (gwi_find(s, e, "* * * *")) {
            if (gwi_find(s, e, "W A V E   F R E Q U E N C I E S")) continue;
            *lines = save;
            break;
        }
        if (gwi_find(s, e, "DIRECTIONS")) {
            in_dirs = 1;
            continue;
        }
        if (gwi_find(s, e, "STRUCTURE") || gwi_find(s, e, "(RAD/SEC)")) continue; /* headings */
        if (in_dirs && n >= 2 && gwi_tok_is_int(&t[0], &a) && tok_is_real(L->r, &t[1])) {
            dir_struct = a; /* "struct deg deg ..." */
        } else if (in_dirs && dir_struct > 0 && tok_is_real(L->r, &t[0])) {
            /* continuation: degrees only */
        } else if (n >= 3 && gwi_tok_is_int(&t[0], &a) && gwi_tok_is_int(&t[1], &b2)) {
            in_dirs = 0;
            tab_struct = a;
            double w;
            if (!gwi_tok_double(L->r, &t[2], lines->line, "frequency", &w)) return GW_EPARSE;
            gw_status st = lis_add_table(L, tab_struct, w);
            if (st == GW_EPARSE)
                gwi_reader_error(L->r, GW_EPARSE, lines->line, 0, "too many frequencies");
            GWI_TRY(st);
            continue;
        } else if (!in_dirs && n >= 2 && gwi_tok_is_int(&t[0], &a)) {
            double w;
            if (!gwi_tok_double(L->r, &t[1], lines->line, "frequency", &w)) return GW_EPARSE;
            gw_status st = lis_add_table(L, tab_struct ? tab_struct : 1, w);
            if (st == GW_EPARSE)
                gwi_reader_error(L->r, GW_EPARSE, lines->line, 0, "too many frequencies");
            GWI_TRY(st);
            continue;
        } else {
            *lines = save; /* not part of the section */
            break;
        }
        /* a direction row: every real after the structure number */
        for (size_t k = tok_is_real(L->r, &t[0]) ? 0 : 1; k < n && k < 20; ++k) {
            double deg;
            if (!gwi_tok_double(L->r, &t[k], lines->line, "wave direction", &deg))
                return GW_EPARSE;
            if (lis_has(L->dirs, L->nd, dir_struct, deg)) continue;
            gw_status st = lis_push(&L->dirs, &L->nd, &L->capd, dir_struct, deg);
            if (st == GW_EPARSE)
                gwi_reader_error(L->r, GW_EPARSE, lines->line, 0, "too many directions");
            GWI_TRY(st);
        }
    }
    return GW_OK;
}

static void lis_value_after_eq(lis *L, const char *s, const char *e, size_t line,
                               const char *what, double *v)
{
    gwi_tok t[2];
    const char *q = gwi_find(s, e, "=");
    double x;
    if (q && gwi_tokens(s, q + 1, e, t, 2) == 1 && gwi_tok_double(L->r, &t[0], line, what, &x))
        *v = x;
}

/* Structure headings and low/high-frequency section marks; 1 if the line was one. */
static int lis_marks(lis *L, const char *s, const char *e)
{
    long sn = lis_structure(s, e);
    if (sn > 0) {
        L->cur = sn;
        if (sn > L->max_struct) L->max_struct = sn;
        if (gwi_find(s, e, "L O W   &   H I G H")) L->lh_mode = 1;
        else if (gwi_find(s, e, "* * * *")) L->lh_mode = 0;
        if (L->lh_mode) L->lh_struct = (int)sn;
        return 1;
    }
    if (gwi_find(s, e, "* * * *")) {
        L->lh_mode = gwi_find(s, e, "L O W   &   H I G H") != NULL;
        L->lh_struct = 0;
        return 1;
    }
    return 0;
}

/* Pass 0: fluid and frequency tables. */
static gw_status lis_pass0(lis *L, const char *buf, size_t len)
{
    gwi_lines lines;
    const char *s, *e;
    gw_status st = GW_OK;
    gwi_lines_init(&lines, buf, len);
    while (gwi_lines_next(&lines, &s, &e)) {
        if (gwi_blank(s, e) || lis_marks(L, s, e)) continue;
        if (gwi_find(s, e, "DENSITY  OF  WATER"))
            lis_value_after_eq(L, s, e, lines.line, "density", &L->rho);
        else if (gwi_find(s, e, "ACCELERATION  DUE  TO GRAVITY"))
            lis_value_after_eq(L, s, e, lines.line, "gravity", &L->g);
        else if (gwi_find(s, e, "WATER  DEPTH"))
            lis_value_after_eq(L, s, e, lines.line, "water depth", &L->a->depth);
        else if (gwi_find(s, e, "(RAD/SEC)  (HERTZ)"))
            GWI_CHECK(st, lis_freq_table(L, &lines));
    }
    if (L->max_struct < 1)
        GWI_FAIL(L->r, st, GW_EPARSE, 0, 0,
                 "no 'S T R U C T U R E' sections: not an AQWA-LINE listing");
    if (L->max_struct > 999)
        GWI_FAIL(L->r, st, GW_EUNSUP, 0, 0, "%ld structures: at most 999", L->max_struct);
done:
    return st;
}

/* 1 if the n tokens are the first row of a heading: "PERIOD FREQ DIRECTION" and
   6 amplitude/phase pairs, all numbers. */
static int lis_heading_row(const lis *L, const gwi_tok *t, size_t n)
{
    if (n != 15) return 0;
    for (size_t k = 0; k < 15; ++k)
        if (!gwi_tok_is_double(L->r, &t[k], NULL)) return 0;
    return 1;
}

/* One row "PERIOD FREQ [DIRECTION] amp pha x 6" of a force table; k is the
   row within the current heading (reset when a row states another direction). */
static gw_status lis_force_row(lis *L, const gwi_tok *t, size_t n, size_t line, size_t *k,
                               double *dir, size_t *hk)
{
    size_t off = n == 15 ? 3 : 2;
    double w, v[12], d = *dir;
    if (!gwi_tok_double(L->r, &t[1], line, "frequency", &w) ||
        (n == 15 && !gwi_tok_double(L->r, &t[2], line, "direction", &d)))
        return GW_EPARSE;
    if (isnan(d)) {
        return gwi_fail(L->r, GW_EPARSE, line, 0,
                         "expected 'PERIOD FREQ DIRECTION' and 6 amplitude/phase pairs in the "
                         "first row");
    }
    if (n == 15 && (isnan(*dir) || d != *dir)) {
        gw_status st = gwi_acc_heading(L->a, d, hk);
        GWI_TRY(st);
        if (!isnan(*dir)) *k = 0; /* another heading in the same table */
        *dir = d;
        if (!lis_has(L->xseen, L->nx, L->cur, d)) {
            st = lis_push(&L->xseen, &L->nx, &L->capx, L->cur, d);
            if (st == GW_EPARSE)
                gwi_reader_error(L->r, GW_EPARSE, line, 0, "too many force tables");
            GWI_TRY(st);
        }
    }
    for (size_t q = 0; q < 12; ++q)
        if (!gwi_tok_double(L->r, &t[off + q], line, q % 2 ? "phase" : "amplitude", &v[q]))
            return GW_EPARSE;
    double wt = lis_table_w(L, L->cur, w, 6e-4 + 1e-3 * fabs(w), *k, L->nt > 0);
    if (L->nt == 0) wt = w;
    if (isnan(wt)) {
        return gwi_fail(L->r, GW_EPARSE, line, t[1].col,
                         "frequency %g rad/s: row %zu of the force table (direction %g deg) "
                         "does not match the frequency table",
                         w, *k + 1, *dir);
    }
    int base = 6 * (int)(L->cur - 1);
    for (int q = 0; q < 6; ++q) {
        double amp = v[2 * q], ph = v[2 * q + 1] * GWI_M_PI / 180.0;
        GWI_TRY(gwi_acc_exc(L->a, line, wt, *hk, base + q, amp * cos(ph), -amp * sin(ph)));
    }
    ++*k;
    return GW_OK;
}

/* A force table: after its "(SECS)" heading line, the rows of one heading or
   of several, each heading's block starting with a row that states its
   direction; blocks may be separated by blank lines (AQWA 2023 R1). */
static gw_status lis_forces(lis *L, gwi_lines *lines)
{
    const char *s, *e;
    gwi_tok t[20];
    int in_data = 0;
    size_t k = 0, hk = 0;
    double dir = NAN;
    while (gwi_lines_next(lines, &s, &e)) {
        size_t n = gwi_tokens(s, s, e, t, 20);
        if (!in_data) {
            if (n > 0 && gwi_find(s, e, "(SECS)")) in_data = 1;
            if (n > 0 && gwi_find(s, e, "* * * *")) break;
            continue;
        }
        if (n == 0) {
            if (k == 0) continue;
            /* blank line after rows: the table goes on if a heading's first row follows */
            gwi_lines save = *lines;
            size_t m = 0;
            while (gwi_lines_next(lines, &s, &e)) {
                m = gwi_tokens(s, s, e, t, 20);
                if (m != 0 && t[0].s[0] != '-') break;
                m = 0;
            }
            if (m == 0 || !lis_heading_row(L, t, m)) {
                *lines = save;
                break;
            }
            n = m;
        }
        if (t[0].s[0] == '-') continue;
        if (n != 14 && n != 15) break;
        GWI_TRY(lis_force_row(L, t, n, lines->line, &k, &dir, &hk));
    }
    return GW_OK;
}

static gw_status lis_matrix_section(lis *L, gwi_lines *lines, int is_damp, int two_space)
{
    double m[6][6];
    gw_status st = lis_matrix(L->r, lines, is_damp ? "DAMPING" : "ADDED MASS", m);
    GWI_TRY(st);
    if (L->lh_mode) {
        if (!is_damp && L->lh_struct > 0 && L->lh_freq > 10.0) {
            int b = 6 * (L->lh_struct - 1);
            for (int i = 0; i < 6 && st == GW_OK; ++i)
                for (int j = 0; j < 6 && st == GW_OK; ++j)
                    st = gwi_acc_hf(L->a, L->lh_freq, b + i, b + j, m[i][j]);
            L->have_hf = 1;
        }
        return st;
    }
    if (L->cur < 1 || L->cur_w <= 0 || (!is_damp && !two_space)) return GW_OK;
    double w = L->nt ? lis_table_w(L, L->cur, L->cur_w, 6e-5 + 1e-6 * L->cur_w, 0, 0) : L->cur_w;
    if (isnan(w)) {
        return gwi_fail(L->r, GW_EPARSE, L->cur_w_line, 0,
                         "wave frequency %g rad/s is not in the frequency table", L->cur_w);
    }
    int b = 6 * (int)(L->cur - 1);
    for (int i = 0; i < 6 && st == GW_OK; ++i)
        for (int j = 0; j < 6 && st == GW_OK; ++j)
            st = gwi_acc_rad_part(L->a, L->cur_w_line, w, b + i, b + j, is_damp ? 2u : 1u,
                                  m[i][j]);
    L->any_rad = 1;
    return st;
}

/* Rows HEAVE( Z) / ROLL (RX) / PITCH(RY) = v v v v (columns Z RX RY RZ, the
   TOTAL HYDROSTATIC STIFFNESS of 2020 R1 and later) or = v v v (columns Z RX
   RY, the STIFFNESS MATRIX AT THE CENTRE OF GRAVITY of 19.1), within a few
   lines of the title. */
static gw_status lis_stiffness(lis *L, gwi_lines *lines)
{
    const char *s, *e;
    gwi_tok t[8];
    long body = L->cur > 0 ? L->cur : 1; /* a listing may print it before any heading */
    int rows = 0, cols = 0, skipped = 0;
    size_t title = lines->line;
    double cm[6][6];
    memset(cm, 0, sizeof cm);
    while (rows < 3 && skipped < 12 && gwi_lines_next(lines, &s, &e)) {
        const char *eq = memchr(s, '=', (size_t)(e - s));
        int ri = gwi_find(s, e, "HEAVE") ? 2 : gwi_find(s, e, "ROLL") ? 3
               : gwi_find(s, e, "PITCH")                           ? 4 : -1;
        if (ri < 0 || !eq) {
            ++skipped;
            continue;
        }
        size_t nv = gwi_tokens(s, eq + 1, e, t, 8);
        if ((nv != 4 && nv != 3) || (cols && nv != (size_t)cols)) {
            return gwi_fail(L->r, GW_EPARSE, lines->line, 0,
                             "hydrostatic stiffness: %zu values, expected 4 (Z RX RY RZ) or 3 "
                             "(Z RX RY) on every row",
                             nv);
        }
        cols = (int)nv;
        for (size_t k = 0; k < nv; ++k)
            if (!gwi_tok_double(L->r, &t[k], lines->line, "stiffness", &cm[ri][2 + k]))
                return GW_EPARSE;
        ++rows;
    }
    if (rows != 3) {
        return gwi_fail(L->r, GW_EPARSE, title, 0,
                         "hydrostatic stiffness: expected HEAVE, ROLL and PITCH rows after the "
                         "title");
    }
    if (L->have_c[body]) return GW_OK; /* the first table of a structure is the total */
    L->have_c[body] = 1;
    gw_status st = GW_OK;
    int b = 6 * (int)(body - 1);
    for (int i = 0; i < 6 && st == GW_OK; ++i)
        for (int j = 0; j < 6 && st == GW_OK; ++j)
            st = gwi_acc_rest(L->a, lines->line, b + i, b + j, cm[i][j]);
    return st;
}

/* "WAVE PERIOD = .. WAVE FREQUENCY = w" (and in the low/high section "(..)"). */
static gw_status lis_wave_frequency(lis *L, const char *s, const char *e, size_t line)
{
    gwi_tok t[1];
    const char *q = gwi_find(s, e, "WAVE FREQUENCY =");
    const char *q2 = L->lh_mode ? gwi_find(q, e, "(") : NULL;
    double *dst = L->lh_mode ? &L->lh_freq : &L->cur_w;
    if (gwi_tokens(s, q + 16, q2 ? q2 : e, t, 1) != 1 ||
        !gwi_tok_double(L->r, &t[0], line, "wave frequency", dst))
        return GW_EPARSE;
    if (!L->lh_mode) L->cur_w_line = line;
    return GW_OK;
}

static gw_status lis_line1(lis *L, gwi_lines *lines, const char *s, const char *e)
{
    if (gwi_find(s, e, "FROUDE KRYLOV + DIFFRACTION FORCES-VARIATION WITH WAVE PERIOD"))
        return L->cur > 0 ? lis_forces(L, lines) : GW_OK;
    if (gwi_find(s, e, "WAVE FREQUENCY =") &&
        (L->lh_mode || gwi_find(s, e, "WAVE PERIOD =")))
        return lis_wave_frequency(L, s, e, lines->line);
    if (gwi_find(s, e, "TOTAL HYDROSTATIC STIFFNESS") ||
        gwi_find(s, e, "STIFFNESS MATRIX AT THE CENTRE OF GRAVITY"))
        return lis_stiffness(L, lines);
    gwi_tok t[4];
    size_t n = gwi_tokens(s, s, e, t, 4);
    int is_am2 = n == 2 && t[0].len == 5 && memcmp(t[0].s, "ADDED", 5) == 0 && t[1].len == 4 &&
                 memcmp(t[1].s, "MASS", 4) == 0;
    int is_damp = n == 1 && t[0].len == 7 && memcmp(t[0].s, "DAMPING", 7) == 0;
    if (!is_am2 && !is_damp) return GW_OK;
    return lis_matrix_section(L, lines, is_damp, gwi_find(s, e, "ADDED  MASS") != NULL);
}

/* Directions the listing announces for a structure but gives no force table for. */
static void lis_note_directions(lis *L)
{
    for (size_t k = 0; k < L->nd; ++k) {
        long st = L->dirs[k].st;
        size_t first = 0;
        while (L->dirs[first].st != st) ++first;
        if (first != k) continue; /* one message per structure */
        size_t listed = 0, found = 0;
        for (size_t q = k; q < L->nd; ++q) {
            if (L->dirs[q].st != st) continue;
            ++listed;
            found += (size_t)lis_has(L->xseen, L->nx, st, L->dirs[q].w);
        }
        if (found < listed && L->nx > 0)
            gwi_reader_note(L->r, "structure %ld: force tables for %zu of the %zu wave directions "
                                  "the listing announces (the others have no excitation)",
                            st, found, listed);
    }
}

gw_status gwi_read_aqwa_lis(gwi_reader *r, const char *buf, size_t len, gwi_acc *a)
{
    lis L;
    memset(&L, 0, sizeof L);
    L.r = r;
    L.a = a;
    L.rho = L.g = NAN;
    a->format = "AQWA .LIS";
    a->what_x = "the force tables";
    gw_status st = lis_pass0(&L, buf, len);
    if (st != GW_OK) goto done;
    gwi_lines lines;
    const char *s, *e;
    L.cur = 0;
    L.lh_mode = 0;
    gwi_lines_init(&lines, buf, len);
    while (gwi_lines_next(&lines, &s, &e)) {
        if (gwi_blank(s, e) || lis_marks(&L, s, e)) continue;
        GWI_CHECK(st, lis_line1(&L, &lines, s, e));
    }
    if (!L.any_rad)
        GWI_FAIL(r, st, GW_EPARSE, 0, 0, "no HYDRODYNAMIC PARAMETERS (ADDED  MASS / DAMPING)");
    a->nbodies = (int)L.max_struct;
    if (isfinite(L.rho) && isfinite(L.g)) {
        gwi_acc_fluid(a, L.rho, L.g);
        note_dimensional(r, L.rho, L.g);
    }
    if (L.have_hf)
        gwi_reader_note(r, "high-frequency added mass (A at %g rad/s) is not A_inf: not used "
                           "as A_inf (gw_hydro_ainf_high_frequency reports it)",
                        L.lh_freq);
    int anyc = 0;
    for (int k = 0; k < 1000; ++k) anyc |= L.have_c[k];
    if (!anyc)
        gwi_reader_note(r, "no TOTAL HYDROSTATIC STIFFNESS or STIFFNESS MATRIX AT THE CENTRE OF "
                           "GRAVITY table: no restoring");
    lis_note_directions(&L);
done:
    free(L.tab);
    free(L.dirs);
    free(L.xseen);
    return st;
}
