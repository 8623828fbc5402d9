/*
 * NEMOH v3 reader: a run folder (or any file in it) with
 *   Nemoh.cal                       rho, g, bodies and their DOF/force definitions
 *   [results/]RadiationCoefficients.tec   one Tecplot zone per (body, DoF) of motion;
 *                                   columns w, then (A, B) pairs per force
 *   [results/]ExcitationForce.tec   one zone per heading; columns w, then
 *                                   (abs, angle [rad]) pairs per force
 *   [mesh/]KH.dat                   6x6 hydrostatic stiffness (KH_<b>.dat for body b > 0)
 * NEMOH is dimensional SI; its e^{-iwt} phase is converted to e^{+iwt} by
 * negating the angle: X = abs * exp(-i angle).
 */
#include "bem.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define NEMOH_MAX_BODIES 100
#define NEMOH_MAX_DOF 64

typedef struct nemoh_cal {
    int ok;
    double rho, g;
    int nbodies;
    int ndof[NEMOH_MAX_BODIES], nforce[NEMOH_MAX_BODIES];
    /* index (0-based within the body) of DOF/force 1..6, -1 if absent */
    int dof_idx[NEMOH_MAX_BODIES][7], force_idx[NEMOH_MAX_BODIES][7];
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
        !cal_first_double(r, &L, "DEPTH", &x) ||
        !cal_first_double(r, &L, "wave measurement point", &x) ||
        !cal_first_int(r, &L, "number of bodies", 1, NEMOH_MAX_BODIES, &nb))
        return GW_EPARSE;
    if (!(c->rho > 0.0) || !(c->g > 0.0)) {
        gwi_reader_error(r, GW_EPARSE, 1, 0, "RHO = %g, G = %g: expected > 0", c->rho, c->g);
        return GW_EPARSE;
    }
    c->nbodies = (int)nb;
    for (int b = 0; b < c->nbodies; ++b) {
        const char *s, *e;
        for (int k = 0; k < 7; ++k) c->dof_idx[b][k] = c->force_idx[b][k] = -1;
        if (!cal_next(&L, &s, &e)) { /* mesh file name */
            gwi_reader_error(r, GW_EPARSE, L.line, 0, "file ends in body %d", b + 1);
            return GW_EPARSE;
        }
        if (!cal_first_double(r, &L, "number of points", &x) ||
            !cal_first_int(r, &L, "number of degrees of freedom", 0, NEMOH_MAX_DOF, &v))
            return GW_EPARSE;
        c->ndof[b] = (int)v;
        for (int k = 0; k < c->ndof[b]; ++k) {
            int m = cal_motion(r, &L, "degree of freedom");
            if (m < 0) return GW_EPARSE;
            if (m > 0 && c->dof_idx[b][m] < 0) c->dof_idx[b][m] = k;
        }
        if (!cal_first_int(r, &L, "number of generalised forces", 0, NEMOH_MAX_DOF, &v))
            return GW_EPARSE;
        c->nforce[b] = (int)v;
        for (int k = 0; k < c->nforce[b]; ++k) {
            int m = cal_motion(r, &L, "generalised force");
            if (m < 0) return GW_EPARSE;
            if (m > 0 && c->force_idx[b][m] < 0) c->force_idx[b][m] = k;
        }
        if (!cal_first_int(r, &L, "number of lines of additional information", 0, 10000, &v))
            return GW_EPARSE;
        for (long k = 0; k < v; ++k)
            if (!cal_next(&L, &s, &e)) {
                gwi_reader_error(r, GW_EPARSE, L.line, 0, "file ends in additional information");
                return GW_EPARSE;
            }
    }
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
    size_t ncol;
    int freq_unit;     /* 0 rad/s, 1 Hz, 2 s */
    tec_zone *z;
    size_t nz;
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

/* Scan header and zone headers (data is read later). */
static gw_status tec_scan(gwi_reader *r, const char *buf, size_t len, int excitation,
                          tec_file *tf)
{
    gwi_lines L;
    const char *s, *e;
    size_t quotes = 0, cap = 0;
    int in_header = 1, first_label = 1;
    memset(tf, 0, sizeof *tf);
    gwi_lines_init(&L, buf, len);
    while (gwi_lines_next(&L, &s, &e)) {
        const char *t = s;
        while (t < e && (*t == ' ' || *t == '\t')) ++t;
        if (t == e) continue;
        int is_zone = (e - t >= 4 && gwi_find_ci(t, t + 4, "zone") == t);
        if (in_header && !is_zone) {
            if (L.line == 1 && !gwi_find_ci(s, e, "VARIABLES")) {
                gwi_reader_error(r, GW_EPARSE, 1, 1, "expected a Tecplot 'VARIABLES=' line");
                return GW_EPARSE;
            }
            for (const char *q = s; q < e; ++q)
                if (*q == '"') {
                    const char *q2 = memchr(q + 1, '"', (size_t)(e - q - 1));
                    if (!q2) {
                        gwi_reader_error(r, GW_EPARSE, L.line, (size_t)(q - s) + 1,
                                         "unterminated quoted variable name");
                        return GW_EPARSE;
                    }
                    if (first_label) {
                        first_label = 0;
                        if (gwi_find_ci(q, q2, "(hz)")) tf->freq_unit = 1;
                        else if (gwi_find_ci(q, q2, "(s)")) tf->freq_unit = 2;
                    }
                    ++quotes;
                    q = q2;
                }
            continue;
        }
        if (!is_zone) continue; /* data lines */
        in_header = 0;
        if (tf->nz == cap) {
            size_t ncap = cap ? cap * 2 : 16;
            if (ncap > 100000) {
                gwi_reader_error(r, GW_EPARSE, L.line, 1, "too many zones");
                return GW_EPARSE;
            }
            tec_zone *nzp = realloc(tf->z, ncap * sizeof *nzp);
            if (!nzp) return GW_ENOMEM;
            tf->z = nzp;
            cap = ncap;
        }
        tec_zone *z = &tf->z[tf->nz];
        memset(z, 0, sizeof *z);
        z->line = L.line;
        z->data = L.p;
        long ni, a, b;
        const char *ip = gwi_find_ci(s, e, ",I=");
        if (!ip || !parse_int_after(ip + 1, e, "I", &ni) || ni < 1) {
            gwi_reader_error(r, GW_EPARSE, L.line, 0, "zone header: expected ',I= <rows>'");
            return GW_EPARSE;
        }
        z->nrows = (size_t)ni;
        if (excitation) {
            const char *bp = gwi_find_ci(s, e, "beta =");
            gwi_tok bt[1];
            if (!bp || gwi_tokens(s, bp + 6, e, bt, 1) < 1 ||
                !gwi_tok_double(r, &bt[0], L.line, "beta", &z->beta))
                return GW_EPARSE;
        } else {
            if (!parse_int_after(s, e, "body", &a) || !parse_int_after(s, e, "DoF", &b)) {
                gwi_reader_error(r, GW_EPARSE, L.line, 0,
                                 "zone header: expected 'Motion of body <n> in DoF <k>'");
                return GW_EPARSE;
            }
            z->body = (int)a;
            z->dof = (int)b;
        }
        tf->nz++;
    }
    if (quotes < 3 || quotes % 2 == 0) {
        gwi_reader_error(r, GW_EPARSE, 1, 0,
                         "%zu variable names: expected the frequency then pairs of columns",
                         quotes);
        return GW_EPARSE;
    }
    if (tf->nz == 0) {
        gwi_reader_error(r, GW_EPARSE, L.line, 0, "no 'Zone' found");
        return GW_EPARSE;
    }
    tf->ncol = quotes;
    return GW_OK;
}

static double tec_omega(const tec_file *tf, double v)
{
    if (tf->freq_unit == 1) return 2.0 * M_PI * v;
    if (tf->freq_unit == 2) return v > 0.0 ? 2.0 * M_PI / v : -1.0;
    return v;
}

/* Read zone z's rows: column 0 and columns c1, c2 into w, v1, v2 (nrows each). */
static gw_status tec_read_zone(gwi_reader *r, const char *buf, size_t len, const tec_file *tf,
                               const tec_zone *z, size_t c1, size_t c2, double *w, double *v1,
                               double *v2)
{
    gwi_lines L;
    const char *s, *e;
    gwi_tok t[1];
    L.p = z->data;
    L.end = buf + len;
    L.line = z->line;
    size_t row = 0, col = 0;
    while (row < z->nrows) {
        if (!gwi_lines_next(&L, &s, &e)) {
            gwi_reader_error(r, GW_EPARSE, L.line, 0,
                             "file ends in the zone of line %zu: %zu of %zu rows read", z->line,
                             row, z->nrows);
            return GW_EPARSE;
        }
        const char *p = s;
        while (p < e && row < z->nrows) {
            size_t n = gwi_tokens(s, p, e, t, 1);
            if (n == 0) break;
            double v;
            if (!gwi_tok_double(r, &t[0], L.line, "zone value", &v)) {
                if (t[0].len >= 4 && gwi_find_ci(t[0].s, t[0].s + 4, "zone"))
                    gwi_reader_note(r, "line %zu: zone of line %zu has %zu rows, %zu expected",
                                    L.line, z->line, row, z->nrows);
                return GW_EPARSE;
            }
            if (col == 0) w[row] = tec_omega(tf, v);
            if (col == c1) v1[row] = v;
            if (col == c2) v2[row] = v;
            if (++col == tf->ncol) col = 0, ++row;
            p = t[0].s + t[0].len;
        }
    }
    if (col != 0) {
        gwi_reader_error(r, GW_EPARSE, L.line, 0, "incomplete row");
        return GW_EPARSE;
    }
    return GW_OK;
}

/* ---- KH.dat ----------------------------------------------------------------- */

gw_status gwi_read_kh(gwi_reader *r, const char *buf, size_t len, int di, int dj, double *c)
{
    gwi_lines L;
    const char *s, *e;
    gwi_tok t[7];
    size_t rows = 0;
    gwi_lines_init(&L, buf, len);
    while (gwi_lines_next(&L, &s, &e)) {
        if (gwi_blank(s, e)) continue;
        size_t n = gwi_tokens(s, s, e, t, 7);
        if (n != 6) {
            gwi_reader_error(r, GW_EPARSE, L.line, 0, "%zu fields: expected 6 numbers (KH row)",
                             n);
            return GW_EPARSE;
        }
        if (rows >= 6) {
            gwi_reader_error(r, GW_EPARSE, L.line, 1, "more than 6 rows: expected a 6x6 matrix");
            return GW_EPARSE;
        }
        for (size_t k = 0; k < 6; ++k) {
            double v;
            if (!gwi_tok_double(r, &t[k], L.line, "KH value", &v)) return GW_EPARSE;
            if ((int)rows == di - 1 && (int)k == dj - 1) *c = v;
        }
        ++rows;
    }
    if (rows != 6) {
        gwi_reader_error(r, GW_EPARSE, L.line, 0, "%zu rows: expected a 6x6 matrix", rows);
        return GW_EPARSE;
    }
    return GW_OK;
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

static gw_status load_file(gwi_reader *r, const char *path, gwi_reader *sub, char **buf,
                           size_t *len)
{
    return gwi_read_neighbour(r, path, sub, buf, len);
}

gw_status gwi_read_nemoh(gwi_reader *r, const char *dir, gw_hydro **out)
{
    const gw_hydro_load_params *p = r->params;
    static const char *const rad_rel[] = {"RadiationCoefficients.tec",
                                          "results/RadiationCoefficients.tec",
                                          "../results/RadiationCoefficients.tec"};
    static const char *const exc_rel[] = {"ExcitationForce.tec", "results/ExcitationForce.tec",
                                          "../results/ExcitationForce.tec"};
    static const char *const cal_rel[] = {"Nemoh.cal", "../Nemoh.cal"};
    char kh0[32], kh1[40], kh2[40], kh3[40];
    gw_status st = GW_OK;
    char *prad = NULL, *pexc = NULL, *pcal = NULL, *pkh = NULL;
    char *b = NULL;
    size_t blen = 0;
    gwi_reader sub;
    nemoh_cal cal;
    tec_file rt, et;
    double *w = NULL, *v1 = NULL, *v2 = NULL;
    gwi_result res;
    memset(&rt, 0, sizeof rt);
    memset(&et, 0, sizeof et);
    memset(&cal, 0, sizeof cal);
    gwi_result_init(&res, "NEMOH v3 results", r);

    int oom = 0;
    prad = first_existing(dir, rad_rel, 3, &oom);
    pexc = first_existing(dir, exc_rel, 3, &oom);
    pcal = first_existing(dir, cal_rel, 2, &oom);
    if (oom) {
        st = GW_ENOMEM;
        goto done;
    }
    if (!prad) {
        gwi_reader_error(r, GW_EIO, 0, 0,
                         "NEMOH run folder %s: no RadiationCoefficients.tec in it or in "
                         "results/",
                         dir);
        st = GW_EIO;
        goto done;
    }
    /* Nemoh.cal */
    if (pcal) {
        st = load_file(r, pcal, &sub, &b, &blen);
        if (st == GW_OK) st = parse_cal(&sub, b, blen, &cal);
        gwi_neighbour_done(r, &sub);
        free(b);
        b = NULL;
        if (st != GW_OK) goto done;
        res.src.has_fluid = 1;
        res.src.rho = cal.rho;
        res.src.g = cal.g;
        if ((p->rho > 0 && p->rho != cal.rho) || (p->g > 0 && p->g != cal.g))
            gwi_reader_note(r, "NEMOH output is dimensional: rho = %g, g = %g of Nemoh.cal are "
                               "kept (the requested rho/g are not applied)",
                            cal.rho, cal.g);
    } else {
        gwi_reader_note(r, "no Nemoh.cal found: assuming 6 DOFs and 6 forces per body in "
                           "surge..yaw order");
    }
    int body = p->body;
    int nb = cal.ok ? cal.nbodies : 0;
    int zone_dof, pair;
    if (cal.ok) {
        if (body >= nb) {
            gwi_reader_error(r, GW_EINVAL, 0, 0, "body %d requested: Nemoh.cal has %d", body, nb);
            st = GW_EINVAL;
            goto done;
        }
        if (cal.dof_idx[body][p->dof_j] < 0 || cal.force_idx[body][p->dof_i] < 0) {
            gwi_reader_error(r, GW_EINVAL, 0, 0,
                             "DOF pair (%d,%d) of body %d: Nemoh.cal defines no such %s", p->dof_i,
                             p->dof_j, body,
                             cal.dof_idx[body][p->dof_j] < 0 ? "degree of freedom"
                                                             : "generalised force");
            st = GW_EINVAL;
            goto done;
        }
        zone_dof = cal.dof_idx[body][p->dof_j] + 1;
        pair = cal.force_idx[body][p->dof_i];
        for (int q = 0; q < body; ++q) pair += cal.nforce[q];
        res.src.n_bodies = nb;
        res.src.n_dofs = cal.ndof[body];
    } else {
        zone_dof = p->dof_j;
        pair = 6 * body + p->dof_i - 1;
    }
    /* radiation */
    st = load_file(r, prad, &sub, &b, &blen);
    if (st == GW_OK) st = tec_scan(&sub, b, blen, 0, &rt);
    if (st == GW_OK) {
        const tec_zone *z = NULL;
        int maxbody = 0;
        for (size_t k = 0; k < rt.nz; ++k) {
            if (rt.z[k].body > maxbody) maxbody = rt.z[k].body;
            if (!z && rt.z[k].body == body + 1 && rt.z[k].dof == zone_dof) z = &rt.z[k];
        }
        if (!cal.ok) {
            res.src.n_bodies = maxbody;
            res.src.n_dofs = 6;
        }
        size_t ca = 1 + 2 * (size_t)pair;
        if (!z || ca + 1 >= rt.ncol) {
            gwi_reader_error(&sub, GW_EINVAL, 0, 0,
                             "DOF pair (%d,%d) of body %d not in the file (zone for body %d DoF "
                             "%d, column %zu of %zu)",
                             p->dof_i, p->dof_j, body, body + 1, zone_dof, ca + 1, rt.ncol);
            st = GW_EINVAL;
        } else if (z->nrows > blen / 4 + 1) {
            gwi_reader_error(&sub, GW_EPARSE, z->line, 0, "I = %zu rows cannot fit in the file",
                             z->nrows);
            st = GW_EPARSE;
        } else {
            w = malloc(z->nrows * sizeof *w);
            v1 = malloc(z->nrows * sizeof *v1);
            v2 = malloc(z->nrows * sizeof *v2);
            if (!w || !v1 || !v2) st = GW_ENOMEM;
            if (st == GW_OK) st = tec_read_zone(&sub, b, blen, &rt, z, ca, ca + 1, w, v1, v2);
            for (size_t i = 0; st == GW_OK && i < z->nrows; ++i) {
                gwi_row *row = gwi_result_add(&res);
                if (!row) {
                    st = GW_ENOMEM;
                    break;
                }
                row->w = w[i];
                row->key = w[i];
                row->a = v1[i];
                row->b = v2[i];
                row->line = z->line + 1 + i;
                row->flags = GWI_ROW_AB;
            }
        }
    }
    gwi_neighbour_done(r, &sub);
    free(b);
    b = NULL;
    free(w);
    free(v1);
    free(v2);
    w = v1 = v2 = NULL;
    if (st != GW_OK) goto done;
    /* excitation */
    if (pexc) {
        st = load_file(r, pexc, &sub, &b, &blen);
        if (st == GW_OK) st = tec_scan(&sub, b, blen, 1, &et);
        if (st == GW_OK) {
            double heads[GWI_MAX_HEADINGS];
            size_t nh = et.nz < GWI_MAX_HEADINGS ? et.nz : GWI_MAX_HEADINGS, hi = 0;
            for (size_t k = 0; k < nh; ++k) heads[k] = et.z[k].beta;
            st = gwi_pick_heading(&sub, heads, nh, "ExcitationForce.tec", &hi);
            size_t ca = 1 + 2 * (size_t)pair;
            const tec_zone *z = st == GW_OK ? &et.z[hi] : NULL;
            if (z && ca + 1 >= et.ncol) {
                gwi_reader_error(&sub, GW_EINVAL, 0, 0,
                                 "force %d of body %d not in the file (column %zu of %zu)",
                                 p->dof_i, body, ca + 1, et.ncol);
                st = GW_EINVAL;
            } else if (z && z->nrows > blen / 4 + 1) {
                gwi_reader_error(&sub, GW_EPARSE, z->line, 0,
                                 "I = %zu rows cannot fit in the file", z->nrows);
                st = GW_EPARSE;
            } else if (z) {
                for (size_t k = 0; k < nh; ++k) gwi_result_add_heading(&res, heads[k] * M_PI / 180.0);
                res.src.n_headings = et.nz;
                res.src.has_heading = 1;
                res.src.heading = heads[hi] * M_PI / 180.0;
                w = malloc(z->nrows * sizeof *w);
                v1 = malloc(z->nrows * sizeof *v1);
                v2 = malloc(z->nrows * sizeof *v2);
                if (!w || !v1 || !v2) st = GW_ENOMEM;
                if (st == GW_OK) st = tec_read_zone(&sub, b, blen, &et, z, ca, ca + 1, w, v1, v2);
                for (size_t i = 0; st == GW_OK && i < z->nrows; ++i) {
                    size_t q = 0;
                    while (q < res.n && !(fabs(res.rows[q].key - w[i]) <= 1e-9 * fabs(w[i])))
                        ++q;
                    if (q == res.n) continue;
                    res.rows[q].xr = v1[i] * cos(v2[i]);
                    res.rows[q].xi = -v1[i] * sin(v2[i]);
                    res.rows[q].flags |= GWI_ROW_X;
                }
            }
        }
        gwi_neighbour_done(r, &sub);
        free(b);
        b = NULL;
        if (st != GW_OK) goto done;
    } else {
        gwi_reader_note(r, "no ExcitationForce.tec found: no excitation");
    }
    /* restoring */
    snprintf(kh0, sizeof kh0, "KH_%d.dat", body);
    snprintf(kh1, sizeof kh1, "mesh/KH_%d.dat", body);
    snprintf(kh2, sizeof kh2, "../mesh/KH_%d.dat", body);
    snprintf(kh3, sizeof kh3, "%s", body == 0 ? "KH.dat" : kh0);
    {
        const char *kh_rel[] = {kh3, "mesh/KH.dat", "../mesh/KH.dat", kh0, kh1, kh2};
        const char *const *list = kh_rel;
        size_t nlist = 6;
        const char *kh_rel_b[] = {kh0, kh1, kh2};
        if (body > 0) list = kh_rel_b, nlist = 3;
        pkh = first_existing(dir, list, nlist, &oom);
    }
    if (oom) {
        st = GW_ENOMEM;
        goto done;
    }
    if (pkh) {
        double c = 0.0;
        st = load_file(r, pkh, &sub, &b, &blen);
        if (st == GW_OK) st = gwi_read_kh(&sub, b, blen, p->dof_i, p->dof_j, &c);
        gwi_neighbour_done(r, &sub);
        free(b);
        b = NULL;
        if (st != GW_OK) goto done;
        res.has_c = 1;
        res.c = c;
    } else {
        gwi_reader_note(r, "no KH.dat found: no restoring coefficient");
    }
    st = gwi_result_finish(r, &res, pexc ? pexc : "ExcitationForce.tec", out);
done:
    free(w);
    free(v1);
    free(v2);
    gwi_result_free(&res);
    free(rt.z);
    free(et.z);
    free(prad);
    free(pexc);
    free(pcal);
    free(pkh);
    return st;
}
