/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * NEMOH reader (v2, v3 and the 2013 release): a run folder (or any file in
 * it) with
 *   Nemoh.cal                       rho, g, depth, bodies and their DOF/force definitions
 *   [results/|Results/]RadiationCoefficients.tec   one Tecplot zone per
 *                                   (body, DoF) of motion; columns w, then
 *                                   (A, B) pairs per force of every body
 *   [results/|Results/]ExcitationForce.tec   one zone per heading; columns w,
 *                                   then (abs, angle [rad]) pairs per force
 *   [mesh/|Mesh/|Mechanics/]KH.dat  6x6 hydrostatic stiffness; KH_<b>.dat
 *                                   (or Kh_<b>.dat) for body b, 0-based
 * NEMOH is dimensional SI; its e^{-iwt} phase is converted to e^{+iwt} by
 * negating the angle: X = abs * exp(-i angle).
 */
#include "readers.h"
#include "scan.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


#define NEMOH_MAX_BODIES 100
#define NEMOH_MAX_DOF 64

typedef struct nemoh_cal {
    int ok;
    double rho, g;
    int nbodies;
    int ndof[NEMOH_MAX_BODIES], nforce[NEMOH_MAX_BODIES];
    /* mode 1..6 of each DOF / force of a body (0 = not a unit axis) */
    int dof_mode[NEMOH_MAX_BODIES][NEMOH_MAX_DOF], force_mode[NEMOH_MAX_BODIES][NEMOH_MAX_DOF];
    int v3;        /* "Freq type" on the frequency line */
    double depth;
} nemoh_cal;

/* Next line that is neither blank nor a '---' separator. */
static int cal_next(gwi_lines *L, const char **s, const char **e)
{
    while (gwi_lines_next(L, s, e)) {
        const char *t = *s;
        while (t < *e && (*t == ' ' || *t == '\t')) ++t;
        if (t == *e) continue;
        if (*e - t >= 3 && t[0] == '-' && t[1] == '-' && t[2] == '-') continue;
        return 1;
    }
    return 0;
}

static int cal_first_double(gwi_reader *r, gwi_lines *L, const char *what, double *v)
{
    const char *s, *e;
    gwi_tok t[1];
    if (!cal_next(L, &s, &e)) {
        gwi_reader_error(r, GW_EPARSE, L->line, 0, "file ends before %s", what);
        return 0;
    }
    if (gwi_tokens(s, s, e, t, 1) < 1) return 0;
    return gwi_tok_double(r, &t[0], L->line, what, v);
}

static int cal_first_int(gwi_reader *r, gwi_lines *L, const char *what, long lo, long hi, long *v)
{
    const char *s, *e;
    gwi_tok t[1];
    if (!cal_next(L, &s, &e)) {
        gwi_reader_error(r, GW_EPARSE, L->line, 0, "file ends before %s", what);
        return 0;
    }
    if (gwi_tokens(s, s, e, t, 1) < 1) return 0;
    return gwi_tok_int(r, &t[0], L->line, what, lo, hi, v);
}

/* "type x y z x0 y0 z0": 1..6 for unit axes, 0 otherwise, -1 on error. */
static int cal_motion(gwi_reader *r, gwi_lines *L, const char *what)
{
    const char *s, *e;
    gwi_tok t[7];
    if (!cal_next(L, &s, &e)) {
        gwi_reader_error(r, GW_EPARSE, L->line, 0, "file ends before %s", what);
        return -1;
    }
    size_t n = gwi_tokens(s, s, e, t, 7);
    if (n < 4) {
        gwi_reader_error(r, GW_EPARSE, L->line, 0,
                         "%s: expected 'type x y z [x0 y0 z0]', found %zu fields", what, n);
        return -1;
    }
    long type;
    double d[3];
    if (!gwi_tok_int(r, &t[0], L->line, "DOF type", 1, 2, &type)) return -1;
    for (int k = 0; k < 3; ++k)
        if (!gwi_tok_double(r, &t[1 + k], L->line, "direction", &d[k])) return -1;
    int axis = 0;
    for (int k = 0; k < 3; ++k) {
        int others_zero = 1;
        for (int q = 0; q < 3; ++q)
            if (q != k && d[q] != 0.0) others_zero = 0;
        if (d[k] == 1.0 && others_zero) axis = k + 1;
    }
    if (!axis) return 0;
    return (int)(type == 1 ? axis : axis + 3);
}

static gw_status parse_cal(gwi_reader *r, const char *buf, size_t len, nemoh_cal *c)
{
    gwi_lines L;
    long nb, v;
    double x;
    gwi_lines_init(&L, buf, len);
    memset(c, 0, sizeof *c);
    if (!cal_first_double(r, &L, "RHO", &c->rho) || !cal_first_double(r, &L, "G", &c->g) ||
        !cal_first_double(r, &L, "DEPTH", &c->depth) ||
        !cal_first_double(r, &L, "wave measurement point", &x) ||
        !cal_first_int(r, &L, "number of bodies", 1, NEMOH_MAX_BODIES, &nb))
        return GW_EPARSE;
    if (!(c->rho > 0.0) || !(c->g > 0.0)) {
        return gwi_fail(r, GW_EPARSE, 1, 0, "RHO = %g, G = %g: expected > 0", c->rho, c->g);
    }
    c->nbodies = (int)nb;
    for (int b = 0; b < c->nbodies; ++b) {
        const char *s, *e;
        if (!cal_next(&L, &s, &e)) { /* mesh file name */
            return gwi_fail(r, GW_EPARSE, L.line, 0, "file ends in body %d", b + 1);
        }
        if (!cal_first_double(r, &L, "number of points", &x) ||
            !cal_first_int(r, &L, "number of degrees of freedom", 0, NEMOH_MAX_DOF, &v))
            return GW_EPARSE;
        c->ndof[b] = (int)v;
        for (int k = 0; k < c->ndof[b]; ++k) {
            int m = cal_motion(r, &L, "degree of freedom");
            if (m < 0) return GW_EPARSE;
            c->dof_mode[b][k] = m;
        }
        if (!cal_first_int(r, &L, "number of generalised forces", 0, NEMOH_MAX_DOF, &v))
            return GW_EPARSE;
        c->nforce[b] = (int)v;
        for (int k = 0; k < c->nforce[b]; ++k) {
            int m = cal_motion(r, &L, "generalised force");
            if (m < 0) return GW_EPARSE;
            c->force_mode[b][k] = m;
        }
        if (!cal_first_int(r, &L, "number of lines of additional information", 0, 10000, &v))
            return GW_EPARSE;
        for (long k = 0; k < v; ++k)
            if (!cal_next(&L, &s, &e)) {
                return gwi_fail(r, GW_EPARSE, L.line, 0, "file ends in additional information");
            }
    }
    c->v3 = gwi_find_ci(buf, buf + len, "Freq type") != NULL;
    c->ok = 1;
    return GW_OK;
}

/* ---- Tecplot --------------------------------------------------------------- */

typedef struct tec_zone {
    size_t line;       /* of the Zone header */
    int body, dof;     /* radiation: body and DoF numbers (1-based) */
    double beta;       /* excitation: heading [deg] */
    size_t nrows;
    const char *data;  /* first byte after the zone header line */
} tec_zone;

typedef struct tec_file {
    gwi_reader sub;    /* messages name the .tec */
    char *buf;
    size_t len, ncol;
    int freq_unit;     /* 0 rad/s, 1 Hz, 2 s */
    int no_deg;        /* excitation zone titles without " deg" (NEMOH 2013) */
    tec_zone *z;
    size_t nz, cap;
} tec_file;

static int parse_int_after(const char *s, const char *e, const char *key, long *v)
{
    const char *p = gwi_find_ci(s, e, key);
    if (!p) return 0;
    p += strlen(key);
    while (p < e && (*p == ' ' || *p == '=')) ++p;
    long x = 0;
    int nd = 0;
    while (p < e && *p >= '0' && *p <= '9' && nd < 10) x = x * 10 + (*p++ - '0'), ++nd;
    if (!nd || (p < e && *p >= '0' && *p <= '9')) return 0;
    *v = x;
    return 1;
}

/* Header lines: the quoted variable names (and the frequency unit of the first). */
static gw_status tec_header_line(tec_file *tf, const char *s, const char *e, size_t line,
                                 size_t *quotes)
{
    if (line == 1 && !gwi_find_ci(s, e, "VARIABLES")) {
        return gwi_fail(&tf->sub, GW_EPARSE, 1, 1, "expected a Tecplot 'VARIABLES=' line");
    }
    for (const char *q = s; q < e; ++q) {
        if (*q != '"') continue;
        const char *q2 = memchr(q + 1, '"', (size_t)(e - q - 1));
        if (!q2) {
            return gwi_fail(&tf->sub, GW_EPARSE, line, (size_t)(q - s) + 1,
                             "unterminated quoted variable name");
        }
        if (*quotes == 0) {
            if (gwi_find_ci(q, q2, "(hz)")) tf->freq_unit = 1;
            else if (gwi_find_ci(q, q2, "(s)")) tf->freq_unit = 2;
        }
        ++*quotes;
        q = q2;
    }
    return GW_OK;
}

/* "beta = 30.000 deg" or (2013) "beta =  30.000\",I=": the number after "beta =". */
static int zone_beta(const gwi_reader *r, const char *s, const char *e, double *beta, int *deg)
{
    const char *p = gwi_find_ci(s, e, "beta =");
    if (!p) return 0;
    p += 6;
    while (p < e && *p == ' ') ++p;
    const char *a = p;
    while (p < e && strchr("0123456789+-.eEdD", *p)) ++p;
    gwi_tok t = {a, (size_t)(p - a), (size_t)(a - s) + 1};
    *deg = gwi_find_ci(p, e, "deg") != NULL;
    return t.len > 0 && gwi_tok_is_double(r, &t, beta);
}

static gw_status tec_zone_line(tec_file *tf, int excitation, const char *s, const char *e,
                               gwi_lines *L)
{
    gwi_reader *r = &tf->sub;
    if (tf->nz == tf->cap) {
        size_t ncap = tf->cap ? tf->cap * 2 : 16;
        if (ncap > 100000) {
            return gwi_fail(r, GW_EPARSE, L->line, 1, "too many zones");
        }
        tec_zone *nzp = realloc(tf->z, ncap * sizeof *nzp);
        if (!nzp) return GW_ENOMEM;
        tf->z = nzp;
        tf->cap = ncap;
    }
    tec_zone *z = &tf->z[tf->nz];
    memset(z, 0, sizeof *z);
    z->line = L->line;
    z->data = L->p;
    long ni, a, b;
    const char *ip = gwi_find_ci(s, e, ",I=");
    if (!ip || !parse_int_after(ip + 1, e, "I", &ni) || ni < 1) {
        return gwi_fail(r, GW_EPARSE, L->line, 0, "zone header: expected ',I= <rows>'");
    }
    if ((size_t)ni > tf->len / 4 + 1) {
        return gwi_fail(r, GW_EPARSE, L->line, 0, "I = %ld rows cannot fit in the file", ni);
    }
    z->nrows = (size_t)ni;
    if (excitation) {
        int deg = 1;
        if (!zone_beta(r, s, e, &z->beta, &deg)) {
            return gwi_fail(r, GW_EPARSE, L->line, 0, "zone header: expected 'beta = <deg>'");
        }
        if (!deg) tf->no_deg = 1;
    } else {
        if (!parse_int_after(s, e, "body", &a) || !parse_int_after(s, e, "DoF", &b)) {
            return gwi_fail(r, GW_EPARSE, L->line, 0,
                             "zone header: expected 'Motion of body <n> in DoF <k>'");
        }
        z->body = (int)a;
        z->dof = (int)b;
    }
    tf->nz++;
    return GW_OK;
}

/* Scan header and zone headers (data is read later). */
static gw_status tec_scan(tec_file *tf, int excitation)
{
    gwi_lines L;
    const char *s, *e;
    size_t quotes = 0;
    int in_header = 1;
    gw_status st = GW_OK;
    gwi_lines_init(&L, tf->buf, tf->len);
    while (gwi_lines_next(&L, &s, &e)) {
        const char *t = s;
        while (t < e && (*t == ' ' || *t == '\t')) ++t;
        if (t == e) continue;
        int is_zone = (e - t >= 4 && gwi_find_ci(t, t + 4, "zone") == t);
        if (in_header && !is_zone) GWI_CHECK(st, tec_header_line(tf, s, e, L.line, &quotes));
        if (!is_zone) continue; /* data lines */
        in_header = 0;
        GWI_CHECK(st, tec_zone_line(tf, excitation, s, e, &L));
    }
    if (quotes < 3 || quotes % 2 == 0)
        GWI_FAIL(&tf->sub, st, GW_EPARSE, 1, 0,
                 "%zu variable names: expected the frequency then pairs of columns", quotes);
    if (tf->nz == 0) GWI_FAIL(&tf->sub, st, GW_EPARSE, L.line, 0, "no 'Zone' found");
    tf->ncol = quotes;
done:
    return st;
}

static double tec_omega(const tec_file *tf, double v)
{
    if (tf->freq_unit == 1) return 2.0 * GWI_M_PI * v;
    if (tf->freq_unit == 2) return v > 0.0 ? 2.0 * GWI_M_PI / v : -1.0;
    return v;
}

/* Zone z's values: nrows x ncol, row-major, into v (column 0 as omega). */
static gw_status tec_read_zone(tec_file *tf, const tec_zone *z, double *v)
{
    gwi_reader *r = &tf->sub;
    gwi_lines L;
    const char *s, *e;
    gwi_tok t[1];
    L.p = z->data;
    L.end = tf->buf + tf->len;
    L.line = z->line;
    size_t row = 0, col = 0;
    while (row < z->nrows) {
        if (!gwi_lines_next(&L, &s, &e)) {
            return gwi_fail(r, GW_EPARSE, L.line, 0,
                             "file ends in the zone of line %zu: %zu of %zu rows read", z->line,
                             row, z->nrows);
        }
        const char *p = s;
        while (p < e && row < z->nrows) {
            if (gwi_tokens(s, p, e, t, 1) == 0) break;
            double x;
            if (!gwi_tok_double(r, &t[0], L.line, "zone value", &x)) return GW_EPARSE;
            v[row * tf->ncol + col] = col == 0 ? tec_omega(tf, x) : x;
            if (++col == tf->ncol) col = 0, ++row;
            p = t[0].s + t[0].len;
        }
    }
    return GW_OK;
}

/* ---- mapping columns and zones to modes -------------------------------------- */

typedef struct nemoh_map {
    const nemoh_cal *cal; /* NULL: 6 DOFs and forces per body in surge..yaw order */
    int nbodies;
} nemoh_map;

/* 0-based global mode of force column pair p; -1 if not a unit axis or beyond. */
static int force_mode(const nemoh_map *m, size_t p)
{
    if (!m->cal) return (int)p;
    for (int b = 0; b < m->cal->nbodies; ++b) {
        if (p < (size_t)m->cal->nforce[b]) {
            int fm = m->cal->force_mode[b][p];
            return fm > 0 ? 6 * b + fm - 1 : -1;
        }
        p -= (size_t)m->cal->nforce[b];
    }
    return -1;
}

/* 0-based global mode of zone (body, dof), 1-based inputs; body 2 of NEMOH 2013
   numbers its DoFs 7..12 (after body 1's). -1 if unknown. */
static int motion_mode(const nemoh_map *m, int body, int dof)
{
    if (body < 1 || dof < 1) return -1;
    int nd = m->cal ? (body <= m->cal->nbodies ? m->cal->ndof[body - 1] : 0) : 6;
    if (dof > nd) {
        int before = 0;
        for (int q = 1; q < body; ++q) before += m->cal ? m->cal->ndof[q - 1] : 6;
        dof -= before;
    }
    if (dof < 1 || dof > nd) return -1;
    int dm = m->cal ? m->cal->dof_mode[body - 1][dof - 1] : dof;
    return dm > 0 ? 6 * (body - 1) + dm - 1 : -1;
}

static gw_status rad_zone(tec_file *tf, const tec_zone *z, const nemoh_map *m, gwi_acc *a,
                          double *v)
{
    gw_status st = tec_read_zone(tf, z, v);
    GWI_TRY(st);
    int J = motion_mode(m, z->body, z->dof);
    if (J < 0) {
        gwi_reader_note(&tf->sub, "line %zu: zone of body %d DoF %d is not a rigid-body mode: "
                                  "not read",
                        z->line, z->body, z->dof);
        return GW_OK;
    }
    for (size_t p = 0; 2 + 2 * p < tf->ncol && st == GW_OK; ++p) {
        int I = force_mode(m, p);
        if (I < 0) continue;
        for (size_t i = 0; i < z->nrows && st == GW_OK; ++i) {
            const double *row = v + i * tf->ncol;
            st = gwi_acc_rad(a, z->line + 1 + i, row[0], I, J, row[1 + 2 * p], row[2 + 2 * p]);
        }
    }
    return st;
}

static gw_status exc_zone(tec_file *tf, const tec_zone *z, const nemoh_map *m, gwi_acc *a,
                          double *v)
{
    gw_status st = tec_read_zone(tf, z, v);
    size_t k = 0;
    if (st == GW_OK) st = gwi_acc_heading(a, z->beta, &k);
    for (size_t p = 0; 2 + 2 * p < tf->ncol && st == GW_OK; ++p) {
        int I = force_mode(m, p);
        if (I < 0) continue;
        for (size_t i = 0; i < z->nrows && st == GW_OK; ++i) {
            const double *row = v + i * tf->ncol;
            double mag = row[1 + 2 * p], ang = row[2 + 2 * p];
            st = gwi_acc_exc(a, z->line + 1 + i, row[0], k, I, mag * cos(ang), -mag * sin(ang));
        }
    }
    return st;
}

/* Read a .tec and push every zone; rows with omega <= 0 are dropped by the reader. */
static gw_status read_tec(gwi_reader *r, const char *path, int excitation, const nemoh_map *m,
                          gwi_acc *a, int *no_deg)
{
    tec_file tf;
    memset(&tf, 0, sizeof tf);
    double *v = NULL;
    gw_status st = gwi_read_neighbour(r, path, &tf.sub, &tf.buf, &tf.len);
    if (st == GW_OK) st = tec_scan(&tf, excitation);
    for (size_t k = 0; k < tf.nz && st == GW_OK; ++k) {
        if (tf.z[k].nrows > tf.len / 2 / tf.ncol + 1) {
            /* every value takes at least two bytes: the zone cannot be in the file */
            gwi_reader_error(&tf.sub, GW_EPARSE, tf.z[k].line, 0,
                             "I = %zu rows of %zu columns cannot fit in the file", tf.z[k].nrows,
                             tf.ncol);
            st = GW_EPARSE;
            break;
        }
        free(v);
        v = malloc(tf.z[k].nrows * tf.ncol * sizeof *v);
        if (!v) {
            st = GW_ENOMEM;
            break;
        }
        st = excitation ? exc_zone(&tf, &tf.z[k], m, a, v) : rad_zone(&tf, &tf.z[k], m, a, v);
    }
    if (no_deg) *no_deg = tf.no_deg;
    gwi_neighbour_done(r, &tf.sub);
    free(v);
    free(tf.buf);
    free(tf.z);
    return st;
}

/* ---- KH.dat ----------------------------------------------------------------- */

static gw_status read_kh(gwi_reader *r, const char *path, int body, gwi_acc *a)
{
    gwi_reader sub;
    char *buf = NULL;
    size_t len = 0, rows = 0;
    gw_status st = gwi_read_neighbour(r, path, &sub, &buf, &len);
    gwi_lines L;
    const char *s, *e;
    gwi_tok t[7];
    if (st != GW_OK) goto done;
    gwi_lines_init(&L, buf, len);
    while (gwi_lines_next(&L, &s, &e)) {
        if (gwi_blank(s, e)) continue;
        size_t n = gwi_tokens(s, s, e, t, 7);
        if (n != 6) GWI_FAIL(&sub, st, GW_EPARSE, L.line, 0, "%zu fields: expected 6 numbers (KH row)", n);
        if (rows >= 6)
            GWI_FAIL(&sub, st, GW_EPARSE, L.line, 1, "more than 6 rows: expected a 6x6 matrix");
        for (size_t k = 0; k < 6; ++k) {
            double v;
            if (!gwi_tok_double(&sub, &t[k], L.line, "KH value", &v)) GWI_CHECK(st, GW_EPARSE);
            GWI_CHECK(st, gwi_acc_rest(a, L.line, 6 * body + (int)rows, 6 * body + (int)k, v));
        }
        ++rows;
    }
    if (rows != 6) GWI_FAIL(&sub, st, GW_EPARSE, L.line, 0, "%zu rows: expected a 6x6 matrix", rows);
done:
    gwi_neighbour_done(r, &sub);
    free(buf);
    return st;
}

/* ---- folder ------------------------------------------------------------------- */

static char *first_existing(const char *dir, const char *const *rel, size_t n, int *oom)
{
    for (size_t k = 0; k < n; ++k) {
        char *p = gwi_path_join(dir, rel[k]);
        if (!p) {
            *oom = 1;
            return NULL;
        }
        if (gwi_is_file(p)) return p;
        free(p);
    }
    return NULL;
}

static char *find_results(const char *dir, const char *name, int *oom)
{
    static const char *const sub[] = {"", "results/", "Results/", "../results/", "../Results/"};
    char rel[5][64];
    const char *list[5];
    for (int k = 0; k < 5; ++k) {
        snprintf(rel[k], sizeof rel[k], "%s%s", sub[k], name);
        list[k] = rel[k];
    }
    return first_existing(dir, list, 5, oom);
}

/* KH file of body b (0-based) in a folder of nb bodies: KH_<b>.dat (any case of
   the h) first; KH.dat only for a single body or when body 0 has no KH_0.dat. */
static char *find_kh(const char *dir, int b, int nb, int *oom)
{
    static const char *const sub[] = {"", "mesh/", "Mesh/", "Mechanics/", "../mesh/", "../Mesh/",
                                      "../Mechanics/"};
    static const char *const stem[] = {"KH", "Kh", "kh"};
    char rel[2 * 7 * 3][48];
    const char *list[2 * 7 * 3];
    size_t n = 0;
    for (int pass = 0; pass < 2; ++pass) {
        if (pass == 1 && b > 0 && nb > 1) break;
        for (int d = 0; d < 7; ++d)
            for (int k = 0; k < 3; ++k) {
                if (pass == 0 && nb > 1) snprintf(rel[n], sizeof rel[n], "%s%s_%d.dat", sub[d], stem[k], b);
                else if (pass == 0) snprintf(rel[n], sizeof rel[n], "%s%s.dat", sub[d], stem[k]);
                else if (nb > 1) snprintf(rel[n], sizeof rel[n], "%s%s.dat", sub[d], stem[k]);
                else snprintf(rel[n], sizeof rel[n], "%s%s_%d.dat", sub[d], stem[k], b);
                list[n] = rel[n];
                ++n;
            }
    }
    return first_existing(dir, list, n, oom);
}

typedef struct nemoh_files {
    char *rad, *exc, *cal;
} nemoh_files;

static gw_status read_cal(gwi_reader *r, const char *path, nemoh_cal *cal, gwi_acc *a)
{
    gwi_reader sub;
    char *b = NULL;
    size_t blen = 0;
    gw_status st = gwi_read_neighbour(r, path, &sub, &b, &blen);
    if (st == GW_OK) st = parse_cal(&sub, b, blen, cal);
    gwi_neighbour_done(r, &sub);
    free(b);
    GWI_TRY(st);
    gwi_acc_fluid(a, cal->rho, cal->g);
    a->depth = cal->depth > 0.0 ? cal->depth : INFINITY;
    a->nbodies = cal->nbodies;
    const gw_hydro_load_params *p = r->params;
    if ((p->rho > 0 && p->rho != cal->rho) || (p->g > 0 && p->g != cal->g))
        gwi_reader_note(r, "NEMOH output is dimensional: rho = %g, g = %g of Nemoh.cal are kept "
                           "(the requested rho/g are not applied)",
                        cal->rho, cal->g);
    return GW_OK;
}

static gw_status read_restoring(gwi_reader *r, const char *dir, int nb, gwi_acc *a)
{
    int found = 0, oom = 0;
    for (int b = 0; b < nb; ++b) {
        char *pkh = find_kh(dir, b, nb, &oom);
        if (oom) return GW_ENOMEM;
        if (!pkh) continue;
        gw_status st = read_kh(r, pkh, b, a);
        free(pkh);
        GWI_TRY(st);
        ++found;
    }
    if (found < nb)
        gwi_reader_note(r, "KH.dat (KH_<body>.dat) found for %d of %d bodies: no restoring for "
                           "the others",
                        found, nb);
    return GW_OK;
}

static const char *version_name(const nemoh_cal *cal, int no_deg)
{
    if (no_deg) return "NEMOH 2013 results";
    if (cal->ok) return cal->v3 ? "NEMOH v3 results" : "NEMOH v2 results";
    return "NEMOH results";
}

gw_status gwi_read_nemoh_dir(gwi_reader *r, gwi_acc *a)
{
    const char *dir = r->path;
    gw_status st = GW_OK;
    int oom = 0, no_deg = 0;
    nemoh_files f = {find_results(dir, "RadiationCoefficients.tec", &oom),
                     find_results(dir, "ExcitationForce.tec", &oom), NULL};
    static const char *const cal_rel[] = {"Nemoh.cal", "../Nemoh.cal"};
    f.cal = first_existing(dir, cal_rel, 2, &oom);
    nemoh_cal *cal = calloc(1, sizeof *cal);
    if (oom || !cal) GWI_CHECK(st, GW_ENOMEM);
    a->format = "NEMOH results";
    if (!f.rad && !f.cal)
        GWI_FAIL(r, st, GW_EIO, 0, 0,
                 "a folder without BEM output: gyrowec reads a folder only as a NEMOH run "
                 "folder (RadiationCoefficients.tec in it or in results/); pass a file");
    if (!f.rad)
        GWI_FAIL(r, st, GW_EIO, 0, 0,
                 "NEMOH run folder (Nemoh.cal found): no RadiationCoefficients.tec in it or in "
                 "results/ or Results/ (has NEMOH been run?)");
    if (f.cal) GWI_CHECK(st, read_cal(r, f.cal, cal, a));
    else gwi_reader_note(r, "no Nemoh.cal found: assuming 6 DOFs and 6 forces per body in "
                            "surge..yaw order");
    nemoh_map m = {cal->ok ? cal : NULL, cal->ok ? cal->nbodies : 0};
    GWI_CHECK(st, read_tec(r, f.rad, 0, &m, a, NULL));
    a->what_x = "ExcitationForce.tec";
    if (f.exc) GWI_CHECK(st, read_tec(r, f.exc, 1, &m, a, &no_deg));
    else gwi_reader_note(r, "no ExcitationForce.tec found: no excitation");
    int nb = a->nbodies;
    for (size_t k = 0; k < a->n; ++k)
        if (a->e[k].i / 6 + 1 > nb) nb = a->e[k].i / 6 + 1;
    GWI_CHECK(st, read_restoring(r, dir, nb, a));
    a->format = version_name(cal, no_deg);
done:
    free(f.rad);
    free(f.exc);
    free(f.cal);
    free(cal);
    return st;
}

/* Any file of a run folder (Nemoh.cal, KH.dat, a .tec) leads to the folder. */
gw_status gwi_read_nemoh_file(gwi_reader *r, const char *buf, size_t len, gwi_acc *a)
{
    (void)buf;
    (void)len;
    char *dir = gwi_path_dir(r->path);
    if (!dir) return GW_ENOMEM;
    gwi_reader sub = *r;
    sub.path = dir;
    gw_status st = gwi_read_nemoh_dir(&sub, a);
    r->errors = sub.errors;
    free(dir);
    return st;
}
