/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * WAMIT readers: the numeric .1 (added mass, damping) with the .3
 * (diffraction excitation) and .hst (restoring) found beside it, and the
 * formatted .out listing; every mode pair of every body goes to the
 * accumulator. WAMIT output is nondimensional (manual ch. 4):
 *   A = rho Abar L^k,  B = rho omega Bbar L^k,  k = 3 + (#rotational of i,j)
 *   X = rho g Xbar L^m (per unit amplitude),    m = 2 + (i rotational)
 *   C = rho g Cbar L^m,                          m = 2 + (#rotational of i,j)
 * L = ULEN from the .out (else 1). Phases are already e^{+iwt}. PER = -1 is
 * omega = 0 (dropped) and PER = 0 is omega = infinity (A_inf). Mode indices
 * of body b are 6b+1 .. 6b+6.
 */
#include "readers.h"
#include "scan.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>


#define WAMIT_MAX_MODE 6000L /* 1000 bodies */

typedef struct wamit_scale {
    double rho, g, ulen, depth;
    int have_file_g, have_file_rho, have_ulen;
    double file_g, file_rho;
} wamit_scale;

/* 0-based mode: rotational? */
static int rot(int m0) { return (m0 % 6) >= 3; }

static double lpow(double l, int k)
{
    double v = 1.0;
    for (int i = 0; i < k; ++i) v *= l;
    return v;
}

static double fa(const wamit_scale *sc, int i, int j)
{
    return sc->rho * lpow(sc->ulen, 3 + rot(i) + rot(j));
}
static double fx(const wamit_scale *sc, int i) { return sc->rho * sc->g * lpow(sc->ulen, 2 + rot(i)); }
static double fc(const wamit_scale *sc, int i, int j)
{
    return sc->rho * sc->g * lpow(sc->ulen, 2 + rot(i) + rot(j));
}

/* The number after the first ':' or '=' following label on [s,e); 1 if found. */
static int number_after(const gwi_reader *r, const char *s, const char *e, const char *label,
                        double *v)
{
    const char *p = gwi_find_ci(s, e, label);
    if (!p) return 0;
    size_t ll = strlen(label);
    p += ll;
    if (label[ll - 1] != ':' && label[ll - 1] != '=') {
        while (p < e && *p != ':' && *p != '=') ++p;
        if (p >= e) return 0;
        ++p;
    }
    gwi_tok t[1];
    if (gwi_tokens(s, p, e, t, 1) < 1) return 0;
    return gwi_tok_is_double(r, &t[0], v);
}

/* Gravity, length scale, water depth and density from an .out text. */
static void scan_out_header(const gwi_reader *r, const char *buf, size_t len, wamit_scale *sc)
{
    gwi_lines L;
    const char *s, *e;
    gwi_lines_init(&L, buf, len);
    while (gwi_lines_next(&L, &s, &e)) {
        double v;
        if (!sc->have_file_g && number_after(r, s, e, "Gravity:", &v) && v > 0) {
            sc->file_g = v;
            sc->have_file_g = 1;
        }
        if (!sc->have_ulen && number_after(r, s, e, "Length scale:", &v) && v > 0) {
            sc->ulen = v;
            sc->have_ulen = 1;
        }
        if (gwi_find_ci(s, e, "Water depth:")) {
            if (number_after(r, s, e, "Water depth:", &v) && v > 0) sc->depth = v;
            else if (gwi_find_ci(s, e, "infinite")) sc->depth = INFINITY;
        }
        if (!sc->have_file_rho && gwi_find_ci(s, e, "density") &&
            number_after(r, s, e, "density", &v) && v > 0) {
            sc->file_rho = v;
            sc->have_file_rho = 1;
        }
        if (gwi_find(s, e, "Wave period")) break; /* header done */
    }
}

static void finish_scale(const gwi_reader *r, wamit_scale *sc, gwi_acc *a)
{
    if (!sc->have_ulen) sc->ulen = 1.0;
    sc->rho = gwi_pick_rho(r, sc->have_file_rho ? sc->file_rho : 0.0);
    sc->g = gwi_pick_g(r, sc->have_file_g ? sc->file_g : 0.0);
    gwi_acc_fluid(a, sc->rho, sc->g);
    a->depth = sc->depth;
}

/* First line of a numeric file may be a text header (WAMIT v7). */
static int skip_text_header(const gwi_reader *r, int *first, const gwi_tok *t, size_t n)
{
    if (!*first) return 0;
    *first = 0;
    return n >= 1 && !gwi_tok_is_double(r, &t[0], NULL) && !gwi_tok_is_int(&t[0], NULL);
}

/* ---- the numeric files: one row per line, a text header line allowed ---- */

/* One data row t[0..n) (n within the file's field counts) into a. */
typedef gw_status (*wamit_row_fn)(gwi_reader *r, const gwi_tok *t, size_t n, size_t line,
                                  const wamit_scale *sc, gwi_acc *a);

typedef struct wamit_numeric {
    size_t nmin, nmax;   /* fields per row (nmax <= 7) */
    const char *layout;  /* the row as the messages name it */
    const char *count;   /* "7 numbers" */
    wamit_row_fn row;
    int need_rows;       /* a file without data rows is an error */
} wamit_numeric;

static gw_status read_numeric(gwi_reader *r, const char *buf, size_t len, const wamit_scale *sc,
                              gwi_acc *a, const wamit_numeric *f)
{
    gwi_lines L;
    const char *s, *e;
    gwi_tok t[8];
    int first = 1;
    size_t rows = 0;
    gw_status st = GW_OK;
    gwi_lines_init(&L, buf, len);
    while (gwi_lines_next(&L, &s, &e)) {
        if (gwi_blank(s, e)) continue;
        size_t n = gwi_tokens(s, s, e, t, f->nmax + 1);
        if (skip_text_header(r, &first, t, n)) continue;
        if (n < f->nmin || n > f->nmax)
            GWI_FAIL(r, st, GW_EPARSE, L.line, n > f->nmax ? t[f->nmax].col : (size_t)(e - s) + 1,
                     "%zu fields: expected '%s' (%s)", n, f->layout, f->count);
        GWI_CHECK(st, f->row(r, t, n, L.line, sc, a));
        ++rows;
    }
    if (f->need_rows && rows == 0)
        GWI_FAIL(r, st, GW_EPARSE, L.line, 0, "no data rows: expected '%s'", f->layout);
done:
    return st;
}

/* ---- numeric .1 ------------------------------------------------------------ */

static gw_status dot1_row(gwi_reader *r, const gwi_tok *t, size_t n, size_t line,
                          const wamit_scale *sc, gwi_acc *a)
{
    double per, am, b = 0.0;
    long i, j;
    if (!gwi_tok_double(r, &t[0], line, "PER", &per) ||
        !gwi_tok_int(r, &t[1], line, "mode I", 1, WAMIT_MAX_MODE, &i) ||
        !gwi_tok_int(r, &t[2], line, "mode J", 1, WAMIT_MAX_MODE, &j) ||
        !gwi_tok_double(r, &t[3], line, "A", &am) ||
        (n == 5 && !gwi_tok_double(r, &t[4], line, "B", &b)))
        return GW_EPARSE;
    int i0 = (int)i - 1, j0 = (int)j - 1;
    if (per < 0.0) return GW_OK; /* omega = 0 */
    if (per == 0.0) return gwi_acc_ainf(a, line, i0, j0, fa(sc, i0, j0) * am);
    if (n != 5) {
        return gwi_fail(r, GW_EPARSE, line, t[3].col + t[3].len,
                         "PER = %g: expected 'PER I J A B' (5 numbers), found 4", per);
    }
    double w = 2.0 * GWI_M_PI / per;
    return gwi_acc_rad(a, line, w, i0, j0, fa(sc, i0, j0) * am, fa(sc, i0, j0) * w * b);
}

static const wamit_numeric wamit_dot1 = {4, 5, "PER I J A [B]", "4 or 5 numbers", dot1_row, 1};

/* ---- numeric .3 ------------------------------------------------------------ */

static gw_status dot3_row(gwi_reader *r, const gwi_tok *t, size_t n, size_t line,
                          const wamit_scale *sc, gwi_acc *a)
{
    static const char *const names[7] = {"PER", "BETA", "I", "Mod", "Pha", "Re", "Im"};
    double v[7];
    long mode;
    (void)n;
    for (int q = 0; q < 7; ++q) {
        if (q == 2) {
            if (!gwi_tok_int(r, &t[2], line, "mode I", 1, WAMIT_MAX_MODE, &mode)) return GW_EPARSE;
            continue;
        }
        if (!gwi_tok_double(r, &t[q], line, names[q], &v[q])) return GW_EPARSE;
    }
    size_t k;
    gw_status st = gwi_acc_heading(a, v[1], &k);
    if (st != GW_OK || !(v[0] > 0.0)) return st;
    int i0 = (int)mode - 1;
    return gwi_acc_exc(a, line, 2.0 * GWI_M_PI / v[0], k, i0, fx(sc, i0) * v[5], fx(sc, i0) * v[6]);
}

static const wamit_numeric wamit_dot3 = {7, 7, "PER BETA I Mod Pha Re Im", "7 numbers", dot3_row,
                                         1};

/* ---- numeric .hst ---------------------------------------------------------- */

static gw_status hst_row(gwi_reader *r, const gwi_tok *t, size_t n, size_t line,
                         const wamit_scale *sc, gwi_acc *a)
{
    long i, j;
    double c;
    (void)n;
    if (!gwi_tok_int(r, &t[0], line, "mode I", 1, WAMIT_MAX_MODE, &i) ||
        !gwi_tok_int(r, &t[1], line, "mode J", 1, WAMIT_MAX_MODE, &j) ||
        !gwi_tok_double(r, &t[2], line, "C", &c))
        return GW_EPARSE;
    int i0 = (int)i - 1, j0 = (int)j - 1;
    return gwi_acc_rest(a, line, i0, j0, fc(sc, i0, j0) * c);
}

static const wamit_numeric wamit_hst = {3, 3, "I J C", "3 numbers", hst_row, 0};

/* Read the neighbour numeric file path (layout f), or note what is missing. */
static gw_status read_part(gwi_reader *r, const char *path, const wamit_numeric *f,
                           const wamit_scale *sc, gwi_acc *a, const char *missing)
{
    if (!gwi_is_file(path)) {
        gwi_reader_note(r, "%s", missing);
        return GW_OK;
    }
    gwi_reader sub;
    char *nb = NULL;
    size_t nlen = 0;
    gw_status st = gwi_read_neighbour(r, path, &sub, &nb, &nlen);
    if (st == GW_OK) st = read_numeric(&sub, nb, nlen, sc, a, f);
    gwi_neighbour_done(r, &sub);
    free(nb);
    return st;
}

static gw_status scale_from_out(gwi_reader *r, const char *pout, wamit_scale *sc)
{
    if (!gwi_is_file(pout)) return GW_OK;
    gwi_reader sub;
    char *nb = NULL;
    size_t nlen = 0;
    gw_status st = gwi_read_neighbour(r, pout, &sub, &nb, &nlen);
    if (st == GW_OK) scan_out_header(&sub, nb, nlen, sc);
    gwi_neighbour_done(r, &sub);
    free(nb);
    return st;
}

gw_status gwi_read_wamit_numeric(gwi_reader *r, const char *buf, size_t len, gwi_acc *a)
{
    wamit_scale sc;
    memset(&sc, 0, sizeof sc);
    sc.depth = NAN;
    gw_status st = GW_OK;
    a->format = "WAMIT numeric (.1/.3/.hst)";
    a->rescaled = 1;
    a->scaling = "WAMIT nondimensional (scaled by rho, g, ULEN)";
    gwi_acc_text(a->solver, sizeof a->solver, "WAMIT");
    char *pout = gwi_path_with_ext(r->path, ".out");
    char *p3 = gwi_path_with_ext(r->path, ".3");
    char *phst = gwi_path_with_ext(r->path, ".hst");
    if (!pout || !p3 || !phst) {
        st = GW_ENOMEM;
        goto done;
    }
    GWI_CHECK(st, scale_from_out(r, pout, &sc));
    finish_scale(r, &sc, a);
    if (!sc.have_ulen)
        gwi_reader_note(r, "no .out beside it: ULEN = 1, g = %g, rho = %g", sc.g, sc.rho);
    GWI_CHECK(st, read_numeric(r, buf, len, &sc, a, &wamit_dot1));
    a->what_x = "the .3 file";
    GWI_CHECK(st, read_part(r, p3, &wamit_dot3, &sc, a, "no .3 beside it: no excitation"));
    GWI_CHECK(st, read_part(r, phst, &wamit_hst, &sc, a,
                          "no .hst beside it: no restoring coefficients"));
done:
    free(pout);
    free(p3);
    free(phst);
    return st;
}

/* A .3 / .2 / .hst was given: read the .1 beside it (with its .3/.hst). */
gw_status gwi_read_wamit_companion(gwi_reader *r, const char *buf, size_t len, gwi_acc *a)
{
    (void)buf;
    (void)len;
    gw_status st = GW_OK;
    char *p1 = gwi_path_with_ext(r->path, ".1");
    if (!p1) return GW_ENOMEM;
    if (!gwi_is_file(p1))
        GWI_FAIL(r, st, GW_EPARSE, 0, 0,
                 "WAMIT numeric file without a .1 beside it (%s): the .1 holds the added mass "
                 "and damping; pass the .1",
                 p1);
    gwi_reader sub;
    char *b = NULL;
    size_t n = 0;
    st = gwi_read_neighbour(r, p1, &sub, &b, &n);
    if (st == GW_OK) st = gwi_read_wamit_numeric(&sub, b, n, a);
    gwi_neighbour_done(r, &sub);
    free(b);
done:
    free(p1);
    return st;
}

/* ---- .out ------------------------------------------------------------------- */

enum { SEC_NONE, SEC_AB, SEC_A, SEC_X, SEC_XOTHER, SEC_HST };
enum { BLK_NONE, BLK_ZERO, BLK_INF, BLK_FREQ };

typedef struct out_state {
    gwi_reader *r;
    gwi_acc *a;
    const wamit_scale *sc;
    int sec, blk, use_haskind, have_k, hst_body;
    double per, w;
    size_t k; /* current heading index */
    long max_mode;
} out_state;

/* "Wave period = ..." opens a block. */
static gw_status out_period(out_state *o, const char *s, const char *e, size_t line)
{
    o->sec = SEC_NONE;
    o->have_k = 0;
    if (gwi_find(s, e, "Wave period = infinite")) {
        o->blk = BLK_ZERO;
        return GW_OK;
    }
    if (gwi_find(s, e, "Wave period = zero")) {
        o->blk = BLK_INF;
        return GW_OK;
    }
    double per;
    const char *q = gwi_find(s, e, "=");
    gwi_tok pt[1];
    if (!q || gwi_tokens(s, q + 1, e, pt, 1) < 1 ||
        !gwi_tok_double(o->r, &pt[0], line, "wave period", &per))
        return GW_EPARSE;
    if (!(per > 0.0)) {
        return gwi_fail(o->r, GW_EPARSE, line, pt[0].col, "wave period %g: expected > 0", per);
    }
    o->blk = BLK_FREQ;
    o->per = per;
    o->w = 2.0 * GWI_M_PI / per;
    return GW_OK;
}

/* Section titles and headings; 1 if the line was one. */
static int out_title(out_state *o, const char *s, const char *e, size_t line, gw_status *st)
{
    if (gwi_find(s, e, "ADDED-MASS AND DAMPING COEFFICIENTS")) o->sec = SEC_AB;
    else if (gwi_find(s, e, "ADDED-MASS COEFFICIENTS")) o->sec = SEC_A;
    else if (gwi_find(s, e, "DIFFRACTION EXCITING FORCES"))
        o->sec = o->use_haskind ? SEC_XOTHER : SEC_X;
    else if (gwi_find(s, e, "HASKIND EXCITING FORCES"))
        o->sec = o->use_haskind ? SEC_X : SEC_XOTHER;
    else if (gwi_find(s, e, "Hydrostatic and gravitational restoring")) {
        o->sec = SEC_HST;
        o->hst_body++;
    } else if (gwi_find(s, e, "Wave Heading")) {
        double hd;
        if (!number_after(o->r, s, e, "Wave Heading (deg)", &hd)) {
            gwi_reader_error(o->r, GW_EPARSE, line, 0, "expected 'Wave Heading (deg) : <number>'");
            *st = GW_EPARSE;
            return 1;
        }
        o->have_k = 0;
        if (o->sec == SEC_X) {
            *st = gwi_acc_heading(o->a, hd, &o->k);
            o->have_k = 1;
        }
    } else {
        return 0;
    }
    o->have_k = o->sec == SEC_X ? o->have_k : 0;
    return 1;
}

/* "C(3,3),C(3,4),C(3,5):  v v v" of body hst_body. */
static gw_status out_hst_line(out_state *o, const char *s, const char *e, size_t line)
{
    const char *colon = memchr(s, ':', (size_t)(e - s));
    if (!colon || !gwi_find(s, colon, "C(")) {
        o->sec = SEC_NONE;
        return GW_OK;
    }
    gwi_tok vt[8];
    size_t nv = gwi_tokens(s, colon + 1, e, vt, 8), idx = 0;
    const char *q = s;
    int base = 6 * (o->hst_body - 1);
    while ((q = gwi_find(q, colon, "C(")) != NULL) {
        if (!(q + 6 <= colon && q[2] >= '1' && q[2] <= '6' && q[3] == ',' && q[4] >= '1' &&
              q[4] <= '6' && q[5] == ')')) {
            return gwi_fail(o->r, GW_EPARSE, line, (size_t)(q - s) + 1,
                             "expected a label C(i,j) with i, j in 1..6");
        }
        int ci = base + q[2] - '1', cj = base + q[4] - '1';
        if (idx >= nv || idx >= 8) {
            return gwi_fail(o->r, GW_EPARSE, line, (size_t)(e - s) + 1,
                             "%zu labels but %zu values", idx + 1, nv);
        }
        double v;
        if (!gwi_tok_double(o->r, &vt[idx], line, "restoring coefficient", &v)) return GW_EPARSE;
        gw_status st = gwi_acc_rest(o->a, line, ci, cj, fc(o->sc, ci, cj) * v);
        if (st == GW_OK && ci != cj) st = gwi_acc_rest(o->a, line, cj, ci, fc(o->sc, ci, cj) * v);
        GWI_TRY(st);
        ++idx;
        q += 6;
    }
    return GW_OK;
}

static gw_status out_ab_row(out_state *o, const gwi_tok *t, size_t n, const char *s,
                            const char *e, size_t line)
{
    gwi_reader *r = o->r;
    size_t want = o->sec == SEC_AB ? 4 : 3;
    if (n != want || o->blk == BLK_NONE) {
        return gwi_fail(r, GW_EPARSE, line, n > want ? t[want].col : (size_t)(e - s) + 1,
                         "%zu fields: expected '%s'", n,
                         o->sec == SEC_AB ? "I J A(I,J) B(I,J)" : "I J A(I,J)");
    }
    long i, j;
    double am, b = 0;
    if (!gwi_tok_int(r, &t[0], line, "mode I", 1, WAMIT_MAX_MODE, &i) ||
        !gwi_tok_int(r, &t[1], line, "mode J", 1, WAMIT_MAX_MODE, &j) ||
        !gwi_tok_double(r, &t[2], line, "A(I,J)", &am) ||
        (o->sec == SEC_AB && !gwi_tok_double(r, &t[3], line, "B(I,J)", &b)))
        return GW_EPARSE;
    if (i > o->max_mode) o->max_mode = i;
    if (j > o->max_mode) o->max_mode = j;
    int i0 = (int)i - 1, j0 = (int)j - 1;
    double f = fa(o->sc, i0, j0);
    if (o->blk == BLK_INF) return gwi_acc_ainf(o->a, line, i0, j0, f * am);
    if (o->blk == BLK_FREQ && o->sec == SEC_AB)
        return gwi_acc_rad(o->a, line, o->w, i0, j0, f * am, f * o->w * b);
    return GW_OK;
}

static gw_status out_x_row(out_state *o, const gwi_tok *t, size_t n, const char *s,
                           const char *e, size_t line)
{
    gwi_reader *r = o->r;
    if (n != 3) {
        return gwi_fail(r, GW_EPARSE, line, n > 3 ? t[3].col : (size_t)(e - s) + 1,
                         "%zu fields: expected 'I Mod[X] Pha[X]'", n);
    }
    long i;
    double mod, pha;
    if (!gwi_tok_int(r, &t[0], line, "mode I", 1, WAMIT_MAX_MODE, &i) ||
        !gwi_tok_double(r, &t[1], line, "Mod", &mod) ||
        !gwi_tok_double(r, &t[2], line, "Pha", &pha))
        return GW_EPARSE;
    if (o->sec != SEC_X || !o->have_k || o->blk != BLK_FREQ) return GW_OK;
    int i0 = (int)i - 1;
    double f = fx(o->sc, i0);
    return gwi_acc_exc(o->a, line, o->w, o->k, i0, f * mod * cos(pha * GWI_M_PI / 180.0),
                       f * mod * sin(pha * GWI_M_PI / 180.0));
}

static gw_status out_line(out_state *o, const char *s, const char *e, size_t line)
{
    gw_status st = GW_OK;
    if (gwi_find(s, e, "Wave period")) return out_period(o, s, e, line);
    if (out_title(o, s, e, line, &st)) return st;
    if (o->sec == SEC_HST) return out_hst_line(o, s, e, line);
    gwi_tok t[8];
    size_t n = gwi_tokens(s, s, e, t, 8);
    if (n == 0) return GW_OK;
    if (!gwi_tok_is_int(&t[0], NULL)) {
        /* a title or column header: 'I J A(I,J)' keeps the section */
        if (!(t[0].len == 1 && t[0].s[0] == 'I')) o->sec = SEC_NONE;
        return GW_OK;
    }
    if (o->sec == SEC_AB || o->sec == SEC_A) return out_ab_row(o, t, n, s, e, line);
    if (o->sec == SEC_X || o->sec == SEC_XOTHER) return out_x_row(o, t, n, s, e, line);
    return GW_OK; /* period table, RAOs, drift forces are not read */
}

/* Last blank-separated token of [s, e) into out. */
static void last_token(const char *s, const char *e, char *out, size_t cap)
{
    while (e > s && (e[-1] == ' ' || e[-1] == '\r' || e[-1] == '\t')) --e;
    const char *t = e;
    while (t > s && t[-1] != ' ' && t[-1] != '\t') --t;
    char buf[256];
    size_t l = (size_t)(e - t) < sizeof buf - 1 ? (size_t)(e - t) : sizeof buf - 1;
    memcpy(buf, t, l);
    buf[l] = '\0';
    gwi_acc_text(out, cap, buf);
}

/* Provenance of a .out: the "WAMIT  Version x.y" banner and the body names
   of "Input from Geometric Data File(s):" (gw_bem_get_writer, _body_name). */
static void out_origin(const char *buf, size_t len, gwi_acc *a)
{
    const char *end = buf + len, *head = buf + (len < 8192 ? len : 8192);
    gwi_acc_text(a->solver, sizeof a->solver, "WAMIT");
    gwi_acc_text(a->writer, sizeof a->writer, "WAMIT");
    const char *v = gwi_find(buf, head, "Version");
    if (v) {
        const char *s = v + 7, *e = s;
        while (s < head && *s == ' ') ++s;
        e = s;
        while (e < head && *e != ' ' && *e != '\n' && *e != '\r') ++e;
        char t[64];
        size_t l = (size_t)(e - s) < sizeof t - 1 ? (size_t)(e - s) : sizeof t - 1;
        memcpy(t, s, l);
        t[l] = '\0';
        gwi_acc_text(a->version, sizeof a->version, t);
    }
    const char *g = gwi_find(buf, end, "Input from Geometric Data File");
    if (!g || g + 32 > end) return;
    const char *eol = memchr(g, '\n', (size_t)(end - g));
    if (!eol) eol = end;
    if (g[30] == ':') { /* one body: the name on this line */
        char nm[256];
        last_token(g + 31, eol, nm, sizeof nm);
        if (nm[0]) gwi_acc_body_name(a, 0, nm);
        return;
    }
    /* several: "N=  k  name" lines follow */
    const char *s = eol + 1;
    for (int k = 0, lines = 0; s < end && lines < 40; ++lines) {
        const char *e = memchr(s, '\n', (size_t)(end - s));
        if (!e) e = end;
        const char *n = gwi_find(s, e, "N=");
        if (n) {
            char nm[256];
            last_token(n, e, nm, sizeof nm);
            if (nm[0] && gwi_acc_body_name(a, (size_t)k, nm) != GW_OK) return;
            ++k;
        }
        s = e + 1;
    }
}

gw_status gwi_read_wamit_out(gwi_reader *r, const char *buf, size_t len, gwi_acc *a)
{
    wamit_scale sc;
    memset(&sc, 0, sizeof sc);
    sc.depth = NAN;
    a->format = "WAMIT .out";
    a->what_x = "the .out";
    a->rescaled = 1;
    a->scaling = "WAMIT nondimensional (scaled by rho, g, ULEN)";
    out_origin(buf, len, a);
    scan_out_header(r, buf, len, &sc);
    finish_scale(r, &sc, a);
    if (!sc.have_file_g) gwi_reader_note(r, "no 'Gravity:' in the header: g = %g", sc.g);
    out_state o;
    memset(&o, 0, sizeof o);
    o.r = r;
    o.a = a;
    o.sc = &sc;
    o.use_haskind = gwi_find(buf, buf + len, "DIFFRACTION EXCITING FORCES") == NULL;
    gwi_lines L;
    const char *s, *e;
    gw_status st = GW_OK;
    gwi_lines_init(&L, buf, len);
    while (gwi_lines_next(&L, &s, &e))
        if (!gwi_blank(s, e)) GWI_CHECK(st, out_line(&o, s, e, L.line));
    if (o.max_mode == 0)
        GWI_FAIL(r, st, GW_EPARSE, 0, 0,
                 "no ADDED-MASS AND DAMPING COEFFICIENTS tables: not a WAMIT FORCE output");
    if (a->nh == 0) gwi_reader_note(r, "no exciting-force tables: no excitation");
done:
    return st;
}
