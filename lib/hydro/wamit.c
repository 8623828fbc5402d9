/*
 * WAMIT readers: the numeric .1 (added mass, damping) with the .3
 * (diffraction excitation) and .hst (restoring) found beside it, and the
 * formatted .out listing. WAMIT output is nondimensional (manual ch. 4):
 *   A = rho Abar L^k,  B = rho omega Bbar L^k,  k = 3 + (#rotational of i,j)
 *   X = rho g Xbar L^m (per unit amplitude),    m = 2 + (i rotational)
 *   C = rho g Cbar L^m,                          m = 2 + (#rotational of i,j)
 * L = ULEN from the .out (else 1). Phases are already e^{+iwt}. PER = -1 is
 * omega = 0 (dropped) and PER = 0 is omega = infinity (A_inf). Mode indices
 * of body b are 6b+1 .. 6b+6.
 */
#include "bem.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define WAMIT_MAX_MODE 6000L /* 1000 bodies */

typedef struct wamit_scale {
    double rho, g, ulen;
    int have_file_g, have_file_rho, have_ulen;
    double file_g, file_rho;
} wamit_scale;

static int is_rot(int mode) { return ((mode - 1) % 6) >= 3; }

static double lpow(double l, int k)
{
    double v = 1.0;
    for (int i = 0; i < k; ++i) v *= l;
    return v;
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

/* Gravity, Length scale and water density from an .out text. */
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
        if (!sc->have_file_rho && gwi_find_ci(s, e, "density") &&
            number_after(r, s, e, "density", &v) && v > 0) {
            sc->file_rho = v;
            sc->have_file_rho = 1;
        }
        if (gwi_find(s, e, "Wave period")) break; /* header done */
    }
}

static void finish_scale(const gwi_reader *r, wamit_scale *sc)
{
    if (!sc->have_ulen) sc->ulen = 1.0;
    sc->rho = gwi_pick_rho(r, sc->have_file_rho ? sc->file_rho : 0.0);
    sc->g = gwi_pick_g(r, sc->have_file_g ? sc->file_g : 0.0);
}

static void set_fluid(gwi_result *res, const wamit_scale *sc)
{
    res->src.has_fluid = 1;
    res->src.rho = sc->rho;
    res->src.g = sc->g;
}

/* ---- numeric .1 ------------------------------------------------------------ */

static gw_status read_dot1(gwi_reader *r, const char *buf, size_t len, int ti, int tj,
                           const wamit_scale *sc, gwi_result *res)
{
    gwi_lines L;
    const char *s, *e;
    gwi_tok t[6];
    long max_mode = 0;
    int k = 3 + is_rot(ti) + is_rot(tj);
    double fa = sc->rho * lpow(sc->ulen, k);
    int first = 1, in_group = 0, group_has = 0, any_pos = 0;
    double group_per = 0.0;
    size_t group_line = 0, target_rows = 0;
    gwi_lines_init(&L, buf, len);
    while (gwi_lines_next(&L, &s, &e)) {
        if (gwi_blank(s, e)) continue;
        size_t n = gwi_tokens(s, s, e, t, 6);
        if (first) {
            first = 0;
            if (n >= 1 && !gwi_tok_is_double(r, &t[0], NULL)) continue; /* v7 text header */
        }
        if (n != 4 && n != 5) {
            gwi_reader_error(r, GW_EPARSE, L.line, n > 5 ? t[5].col : (size_t)(e - s) + 1,
                             "%zu fields: expected 'PER I J A [B]' (4 or 5 numbers)", n);
            return GW_EPARSE;
        }
        double per, a, b = 0.0;
        long i, j;
        if (!gwi_tok_double(r, &t[0], L.line, "PER", &per) ||
            !gwi_tok_int(r, &t[1], L.line, "mode I", 1, WAMIT_MAX_MODE, &i) ||
            !gwi_tok_int(r, &t[2], L.line, "mode J", 1, WAMIT_MAX_MODE, &j) ||
            !gwi_tok_double(r, &t[3], L.line, "A", &a) ||
            (n == 5 && !gwi_tok_double(r, &t[4], L.line, "B", &b)))
            return GW_EPARSE;
        if (i > max_mode) max_mode = i;
        if (j > max_mode) max_mode = j;
        int target = (i == ti && j == tj);
        if (per < 0.0) continue; /* omega = 0 */
        if (per == 0.0) {
            if (target) {
                res->has_ainf = 1;
                res->ainf = fa * a;
            }
            continue;
        }
        if (n != 5) {
            gwi_reader_error(r, GW_EPARSE, L.line, (size_t)(e - s) + 1,
                             "PER = %g: expected 'PER I J A B' (5 numbers), found 4", per);
            return GW_EPARSE;
        }
        if (!in_group || per != group_per) {
            if (in_group && !group_has && target_rows > 0) {
                gwi_reader_error(r, GW_EPARSE, group_line, 0,
                                 "PER = %g: no row for modes (%d,%d)", group_per, ti, tj);
                return GW_EPARSE;
            }
            in_group = 1;
            group_has = 0;
            group_per = per;
            group_line = L.line;
            any_pos = 1;
        }
        if (!target) continue;
        if (group_has) {
            gwi_reader_error(r, GW_EPARSE, L.line, 1, "PER = %g: modes (%d,%d) given twice", per,
                             ti, tj);
            return GW_EPARSE;
        }
        if (target_rows == 0 && res->n == 0 && group_line != L.line) {
            /* fine: the pair is simply not first in its group */
        }
        group_has = 1;
        ++target_rows;
        gwi_row *row = gwi_result_add(res);
        if (!row) return GW_ENOMEM;
        row->w = 2.0 * M_PI / per;
        row->key = per;
        row->a = fa * a;
        row->b = fa * row->w * b;
        row->line = L.line;
        row->flags = GWI_ROW_AB;
    }
    if (max_mode == 0) {
        gwi_reader_error(r, GW_EPARSE, L.line, 0, "no data rows: expected 'PER I J A [B]'");
        return GW_EPARSE;
    }
    res->src.n_bodies = (int)((max_mode + 5) / 6);
    res->src.n_dofs = 6;
    if (target_rows == 0) {
        gwi_reader_error(r, GW_EINVAL, 0, 0,
                         "modes (%d,%d) (DOF pair (%d,%d) of body %d) are not in the file: "
                         "it has modes 1..%ld (%d bod%s; WAMIT omits pairs that are zero by "
                         "symmetry)",
                         ti, tj, r->params->dof_i, r->params->dof_j, r->params->body, max_mode,
                         res->src.n_bodies, res->src.n_bodies == 1 ? "y" : "ies");
        return GW_EINVAL;
    }
    if (in_group && !group_has) {
        gwi_reader_error(r, GW_EPARSE, group_line, 0, "PER = %g: no row for modes (%d,%d)",
                         group_per, ti, tj);
        return GW_EPARSE;
    }
    (void)any_pos;
    return GW_OK;
}

/* ---- numeric .3 ------------------------------------------------------------ */

static gw_status read_dot3(gwi_reader *r, const char *buf, size_t len, int ti,
                           const wamit_scale *sc, gwi_result *res)
{
    gwi_lines L;
    const char *s, *e;
    gwi_tok t[8];
    double heads[GWI_MAX_HEADINGS];
    size_t nh = 0, nh_total = 0;
    int m = 2 + is_rot(ti);
    double fx = sc->rho * sc->g * lpow(sc->ulen, m);
    /* pass 1: syntax and headings */
    int first = 1;
    size_t rows = 0;
    gwi_lines_init(&L, buf, len);
    while (gwi_lines_next(&L, &s, &e)) {
        if (gwi_blank(s, e)) continue;
        size_t n = gwi_tokens(s, s, e, t, 8);
        if (first) {
            first = 0;
            if (n >= 1 && !gwi_tok_is_double(r, &t[0], NULL)) continue;
        }
        if (n != 7) {
            gwi_reader_error(r, GW_EPARSE, L.line, n > 7 ? t[7].col : (size_t)(e - s) + 1,
                             "%zu fields: expected 'PER BETA I Mod Pha Re Im' (7 numbers)", n);
            return GW_EPARSE;
        }
        double v[7];
        long mode;
        static const char *const names[7] = {"PER", "BETA", "I", "Mod", "Pha", "Re", "Im"};
        for (int q = 0; q < 7; ++q) {
            if (q == 2) {
                if (!gwi_tok_int(r, &t[2], L.line, "mode I", 1, WAMIT_MAX_MODE, &mode))
                    return GW_EPARSE;
                continue;
            }
            if (!gwi_tok_double(r, &t[q], L.line, names[q], &v[q])) return GW_EPARSE;
        }
        ++rows;
        size_t h = 0;
        while (h < nh && heads[h] != v[1]) ++h;
        if (h == nh) {
            ++nh_total;
            if (nh < GWI_MAX_HEADINGS) heads[nh++] = v[1];
        }
    }
    if (rows == 0) {
        gwi_reader_error(r, GW_EPARSE, L.line, 0,
                         "no data rows: expected 'PER BETA I Mod Pha Re Im'");
        return GW_EPARSE;
    }
    size_t hi;
    gw_status st = gwi_pick_heading(r, heads, nh, "the .3 file", &hi);
    if (st != GW_OK) return st;
    res->src.n_headings = 0;
    for (size_t h = 0; h < nh; ++h) gwi_result_add_heading(res, heads[h] * M_PI / 180.0);
    res->src.n_headings = nh_total;
    res->src.has_heading = 1;
    res->src.heading = heads[hi] * M_PI / 180.0;
    /* pass 2: values of the chosen heading and mode */
    first = 1;
    size_t matched = 0;
    gwi_lines_init(&L, buf, len);
    while (gwi_lines_next(&L, &s, &e)) {
        if (gwi_blank(s, e)) continue;
        size_t n = gwi_tokens(s, s, e, t, 8);
        if (first) {
            first = 0;
            if (n >= 1 && !gwi_tok_is_double(r, &t[0], NULL)) continue;
        }
        double per, beta, re, im;
        long mode;
        if (n != 7 || !gwi_tok_is_double(r, &t[0], &per) || !gwi_tok_is_double(r, &t[1], &beta) ||
            !gwi_tok_is_int(&t[2], &mode) || !gwi_tok_is_double(r, &t[5], &re) ||
            !gwi_tok_is_double(r, &t[6], &im))
            continue; /* cannot happen after pass 1 */
        if (beta != heads[hi] || mode != ti || !(per > 0.0)) continue;
        for (size_t q = 0; q < res->n; ++q) {
            gwi_row *row = &res->rows[q];
            if (fabs(row->key - per) <= 1e-9 * per) {
                if (row->flags & GWI_ROW_X) {
                    gwi_reader_error(r, GW_EPARSE, L.line, 1,
                                     "PER = %g, BETA = %g, I = %d given twice", per, beta, ti);
                    return GW_EPARSE;
                }
                row->xr = fx * re;
                row->xi = fx * im;
                row->flags |= GWI_ROW_X;
                ++matched;
                break;
            }
        }
    }
    if (matched == 0) {
        gwi_reader_error(r, GW_EINVAL, 0, 0, "no excitation for mode %d at heading %g deg", ti,
                         heads[hi]);
        return GW_EINVAL;
    }
    return GW_OK;
}

/* ---- numeric .hst ---------------------------------------------------------- */

static gw_status read_hst(gwi_reader *r, const char *buf, size_t len, int ti, int tj,
                          const wamit_scale *sc, gwi_result *res)
{
    gwi_lines L;
    const char *s, *e;
    gwi_tok t[4];
    int m = 2 + is_rot(ti) + is_rot(tj);
    double fc = sc->rho * sc->g * lpow(sc->ulen, m);
    int first = 1, found = 0;
    gwi_lines_init(&L, buf, len);
    while (gwi_lines_next(&L, &s, &e)) {
        if (gwi_blank(s, e)) continue;
        size_t n = gwi_tokens(s, s, e, t, 4);
        if (first) {
            first = 0;
            if (n >= 1 && !gwi_tok_is_int(&t[0], NULL) && !gwi_tok_is_double(r, &t[0], NULL))
                continue;
        }
        if (n != 3) {
            gwi_reader_error(r, GW_EPARSE, L.line, n > 3 ? t[3].col : (size_t)(e - s) + 1,
                             "%zu fields: expected 'I J C' (3 numbers)", n);
            return GW_EPARSE;
        }
        long i, j;
        double c;
        if (!gwi_tok_int(r, &t[0], L.line, "mode I", 1, WAMIT_MAX_MODE, &i) ||
            !gwi_tok_int(r, &t[1], L.line, "mode J", 1, WAMIT_MAX_MODE, &j) ||
            !gwi_tok_double(r, &t[2], L.line, "C", &c))
            return GW_EPARSE;
        if (i == ti && j == tj) {
            res->has_c = 1;
            res->c = fc * c;
            found = 1;
        }
    }
    if (!found) gwi_reader_note(r, "no restoring coefficient for modes (%d,%d)", ti, tj);
    return GW_OK;
}

/* Read an optional neighbour and hand it to fn-like code; returns status (GW_OK if absent). */
gw_status gwi_read_wamit_numeric(gwi_reader *r, const char *buf, size_t len, gw_hydro **out)
{
    const gw_hydro_load_params *p = r->params;
    int ti = 6 * p->body + p->dof_i, tj = 6 * p->body + p->dof_j;
    wamit_scale sc;
    memset(&sc, 0, sizeof sc);
    gwi_result res;
    gwi_result_init(&res, "WAMIT numeric (.1/.3/.hst)", r);
    gw_status st = GW_OK;
    char *p3 = NULL, *phst = NULL, *pout = NULL, *nb = NULL;
    gwi_reader sub;

    if (p->body > 999) {
        gwi_reader_error(r, GW_EINVAL, 0, 0, "body %d: out of range", p->body);
        return GW_EINVAL;
    }
    pout = gwi_path_with_ext(r->path, ".out");
    p3 = gwi_path_with_ext(r->path, ".3");
    phst = gwi_path_with_ext(r->path, ".hst");
    if (!pout || !p3 || !phst) {
        st = GW_ENOMEM;
        goto done;
    }
    if (gwi_is_file(pout)) {
        size_t nlen;
        st = gwi_read_neighbour(r, pout, &sub, &nb, &nlen);
        if (st == GW_OK) {
            scan_out_header(&sub, nb, nlen, &sc);
            free(nb);
            nb = NULL;
        }
        gwi_neighbour_done(r, &sub);
        if (st != GW_OK) goto done;
    }
    finish_scale(r, &sc);
    set_fluid(&res, &sc);
    if (!sc.have_ulen)
        gwi_reader_note(r, "no .out beside it: ULEN = 1, g = %g, rho = %g", sc.g, sc.rho);
    st = read_dot1(r, buf, len, ti, tj, &sc, &res);
    if (st != GW_OK) goto done;
    if (gwi_is_file(p3)) {
        size_t nlen;
        st = gwi_read_neighbour(r, p3, &sub, &nb, &nlen);
        if (st == GW_OK) st = read_dot3(&sub, nb, nlen, ti, &sc, &res);
        gwi_neighbour_done(r, &sub);
        free(nb);
        nb = NULL;
        if (st != GW_OK) goto done;
    } else {
        gwi_reader_note(r, "no .3 beside it: no excitation");
    }
    if (gwi_is_file(phst)) {
        size_t nlen;
        st = gwi_read_neighbour(r, phst, &sub, &nb, &nlen);
        if (st == GW_OK) st = read_hst(&sub, nb, nlen, ti, tj, &sc, &res);
        gwi_neighbour_done(r, &sub);
        free(nb);
        nb = NULL;
        if (st != GW_OK) goto done;
    } else {
        gwi_reader_note(r, "no .hst beside it: no restoring coefficient");
    }
    if (p->body >= res.src.n_bodies) {
        gwi_reader_error(r, GW_EINVAL, 0, 0, "body %d requested: the file has %d", p->body,
                         res.src.n_bodies);
        st = GW_EINVAL;
        goto done;
    }
    st = gwi_result_finish(r, &res, p3, out);
done:
    gwi_result_free(&res);
    free(pout);
    free(p3);
    free(phst);
    return st;
}

/* A .3 / .2 / .hst was given: read the .1 beside it (with its .3/.hst). */
gw_status gwi_read_wamit_companion(gwi_reader *r, gw_hydro **out)
{
    char *p1 = gwi_path_with_ext(r->path, ".1");
    if (!p1) return GW_ENOMEM;
    if (!gwi_is_file(p1)) {
        gwi_reader_error(r, GW_EPARSE, 0, 0,
                         "WAMIT numeric file without a .1 beside it (%s): the .1 holds the "
                         "added mass and damping; pass the .1",
                         p1);
        free(p1);
        return GW_EPARSE;
    }
    gwi_reader sub;
    char *b = NULL;
    size_t n = 0;
    gw_status st = gwi_read_neighbour(r, p1, &sub, &b, &n);
    if (st == GW_OK) st = gwi_read_wamit_numeric(&sub, b, n, out);
    gwi_neighbour_done(r, &sub);
    free(b);
    free(p1);
    return st;
}

/* ---- .out ------------------------------------------------------------------- */

enum { SEC_NONE, SEC_AB, SEC_A, SEC_XD, SEC_XH, SEC_HST };
enum { BLK_NONE, BLK_ZERO, BLK_INF, BLK_FREQ };

typedef struct out_state {
    int ti, tj;
    int use_haskind; /* no DIFFRACTION section anywhere */
    double want_heading; /* deg; NAN in pass 1 */
    /* current block */
    int blk, have_ab, have_x;
    double per, a, b, xr, xi, cur_heading;
    int heading_ok;
    size_t blk_line;
    size_t n_freq_blocks, n_target_blocks;
    long max_mode;
    int hst_body; /* restoring blocks seen */
    int c_found, c_block_seen;
    double c;
} out_state;

static gw_status out_close_block(gwi_reader *r, out_state *o, const wamit_scale *sc,
                                 gwi_result *res, int pass)
{
    if (o->blk == BLK_FREQ && pass == 1) {
        o->n_freq_blocks++;
        if (o->have_ab) {
            o->n_target_blocks++;
            int k = 3 + is_rot(o->ti) + is_rot(o->tj);
            double fa = sc->rho * lpow(sc->ulen, k);
            gwi_row *row = gwi_result_add(res);
            if (!row) return GW_ENOMEM;
            row->w = 2.0 * M_PI / o->per;
            row->key = o->per;
            row->a = fa * o->a;
            row->b = fa * row->w * o->b;
            row->line = o->blk_line;
            row->flags = GWI_ROW_AB;
            if (o->have_x) {
                double fx = sc->rho * sc->g * lpow(sc->ulen, 2 + is_rot(o->ti));
                row->xr = fx * o->xr;
                row->xi = fx * o->xi;
                row->flags |= GWI_ROW_X;
            }
        } else if (o->n_target_blocks > 0) {
            gwi_reader_error(r, GW_EPARSE, o->blk_line, 0,
                             "wave period %g s: no added-mass/damping row for modes (%d,%d)",
                             o->per, o->ti, o->tj);
            return GW_EPARSE;
        }
    }
    o->blk = BLK_NONE;
    o->have_ab = o->have_x = 0;
    return GW_OK;
}

static gw_status parse_out(gwi_reader *r, const char *buf, size_t len, out_state *o,
                           const wamit_scale *sc, gwi_result *res, int pass, double *heads,
                           size_t *nh, size_t *nh_total, int *have_diffraction)
{
    gwi_lines L;
    const char *s, *e;
    gwi_tok t[8];
    int sec = SEC_NONE;
    gw_status st;
    gwi_lines_init(&L, buf, len);
    while (gwi_lines_next(&L, &s, &e)) {
        if (gwi_blank(s, e)) continue;
        if (gwi_find(s, e, "Wave period")) {
            if ((st = out_close_block(r, o, sc, res, pass)) != GW_OK) return st;
            sec = SEC_NONE;
            o->blk_line = L.line;
            if (gwi_find(s, e, "Wave period = infinite")) {
                o->blk = BLK_ZERO;
            } else if (gwi_find(s, e, "Wave period = zero")) {
                o->blk = BLK_INF;
            } else {
                double per;
                const char *q = gwi_find(s, e, "=");
                gwi_tok pt[1];
                if (!q || gwi_tokens(s, q + 1, e, pt, 1) < 1 ||
                    !gwi_tok_double(r, &pt[0], L.line, "wave period", &per))
                    return GW_EPARSE;
                if (!(per > 0.0)) {
                    gwi_reader_error(r, GW_EPARSE, L.line, pt[0].col,
                                     "wave period %g: expected > 0", per);
                    return GW_EPARSE;
                }
                o->blk = BLK_FREQ;
                o->per = per;
            }
            continue;
        }
        if (gwi_find(s, e, "ADDED-MASS AND DAMPING COEFFICIENTS")) { sec = SEC_AB; continue; }
        if (gwi_find(s, e, "ADDED-MASS COEFFICIENTS")) { sec = SEC_A; continue; }
        if (gwi_find(s, e, "DIFFRACTION EXCITING FORCES")) {
            sec = SEC_XD;
            *have_diffraction = 1;
            continue;
        }
        if (gwi_find(s, e, "HASKIND EXCITING FORCES")) { sec = SEC_XH; continue; }
        if (gwi_find(s, e, "Hydrostatic and gravitational restoring")) {
            sec = SEC_HST;
            o->hst_body++;
            if (o->hst_body - 1 == r->params->body) o->c_block_seen = 1;
            continue;
        }
        if (gwi_find(s, e, "Wave Heading")) {
            double hd;
            if (!number_after(r, s, e, "Wave Heading (deg)", &hd)) {
                gwi_reader_error(r, GW_EPARSE, L.line, 0,
                                 "expected 'Wave Heading (deg) : <number>'");
                return GW_EPARSE;
            }
            o->cur_heading = hd;
            if ((sec == SEC_XD || sec == SEC_XH) && pass == 0) {
                size_t h = 0;
                while (h < *nh && heads[h] != hd) ++h;
                if (h == *nh && (sec == SEC_XD || !*have_diffraction)) {
                    ++*nh_total;
                    if (*nh < GWI_MAX_HEADINGS) heads[(*nh)++] = hd;
                }
            }
            o->heading_ok = (pass == 1 && fabs(hd - o->want_heading) < 1e-9);
            continue;
        }
        size_t n = gwi_tokens(s, s, e, t, 8);
        if (sec == SEC_HST) {
            /* "C(3,3),C(3,4),C(3,5):  v v v" */
            const char *colon = memchr(s, ':', (size_t)(e - s));
            if (!colon || !gwi_find(s, colon, "C(")) { sec = SEC_NONE; continue; }
            gwi_tok vt[8];
            size_t nv = gwi_tokens(s, colon + 1, e, vt, 8);
            const char *q = s;
            size_t idx = 0;
            while ((q = gwi_find(q, colon, "C(")) != NULL) {
                int ci = 0, cj = 0;
                if (q + 6 <= colon && q[2] >= '1' && q[2] <= '6' && q[3] == ',' && q[4] >= '1' &&
                    q[4] <= '6' && q[5] == ')') {
                    ci = q[2] - '0';
                    cj = q[4] - '0';
                } else {
                    gwi_reader_error(r, GW_EPARSE, L.line, (size_t)(q - s) + 1,
                                     "expected a label C(i,j) with i, j in 1..6");
                    return GW_EPARSE;
                }
                if (idx >= nv || idx >= 8) {
                    gwi_reader_error(r, GW_EPARSE, L.line, (size_t)(e - s) + 1,
                                     "%zu labels but %zu values", idx + 1, nv);
                    return GW_EPARSE;
                }
                double v;
                if (!gwi_tok_double(r, &vt[idx], L.line, "restoring coefficient", &v))
                    return GW_EPARSE;
                int di = r->params->dof_i, dj = r->params->dof_j;
                if (pass == 1 && o->hst_body - 1 == r->params->body &&
                    ((ci == di && cj == dj) || (ci == dj && cj == di))) {
                    o->c = v;
                    o->c_found = 1;
                }
                ++idx;
                q += 6;
            }
            continue;
        }
        if (n == 0) continue;
        long i, j;
        if (!gwi_tok_is_int(&t[0], &i)) {
            /* a title or column header: 'I J A(I,J)' keeps the section */
            if (!(t[0].len == 1 && t[0].s[0] == 'I')) sec = SEC_NONE;
            continue;
        }
        if (sec == SEC_AB || sec == SEC_A) {
            size_t want = sec == SEC_AB ? 4 : 3;
            if (n != want || o->blk == BLK_NONE) {
                gwi_reader_error(r, GW_EPARSE, L.line, n > want ? t[want].col : (size_t)(e - s) + 1,
                                 "%zu fields: expected '%s'", n,
                                 sec == SEC_AB ? "I J A(I,J) B(I,J)" : "I J A(I,J)");
                return GW_EPARSE;
            }
            double a, b = 0;
            if (!gwi_tok_int(r, &t[0], L.line, "mode I", 1, WAMIT_MAX_MODE, &i) ||
                !gwi_tok_int(r, &t[1], L.line, "mode J", 1, WAMIT_MAX_MODE, &j) ||
                !gwi_tok_double(r, &t[2], L.line, "A(I,J)", &a) ||
                (sec == SEC_AB && !gwi_tok_double(r, &t[3], L.line, "B(I,J)", &b)))
                return GW_EPARSE;
            if (i > o->max_mode) o->max_mode = i;
            if (j > o->max_mode) o->max_mode = j;
            if (pass == 1 && i == o->ti && j == o->tj) {
                if (o->blk == BLK_INF) {
                    int k = 3 + is_rot(o->ti) + is_rot(o->tj);
                    res->has_ainf = 1;
                    res->ainf = sc->rho * lpow(sc->ulen, k) * a;
                } else if (o->blk == BLK_FREQ && sec == SEC_AB) {
                    if (o->have_ab) {
                        gwi_reader_error(r, GW_EPARSE, L.line, 1, "modes (%d,%d) given twice",
                                         o->ti, o->tj);
                        return GW_EPARSE;
                    }
                    o->a = a;
                    o->b = b;
                    o->have_ab = 1;
                }
            }
            continue;
        }
        if (sec == SEC_XD || sec == SEC_XH) {
            if (n != 3) {
                gwi_reader_error(r, GW_EPARSE, L.line, n > 3 ? t[3].col : (size_t)(e - s) + 1,
                                 "%zu fields: expected 'I Mod[X] Pha[X]'", n);
                return GW_EPARSE;
            }
            double mod, pha;
            if (!gwi_tok_int(r, &t[0], L.line, "mode I", 1, WAMIT_MAX_MODE, &i) ||
                !gwi_tok_double(r, &t[1], L.line, "Mod", &mod) ||
                !gwi_tok_double(r, &t[2], L.line, "Pha", &pha))
                return GW_EPARSE;
            int wanted = (sec == SEC_XD) || o->use_haskind;
            if (pass == 1 && wanted && o->heading_ok && i == o->ti && o->blk == BLK_FREQ) {
                o->xr = mod * cos(pha * M_PI / 180.0);
                o->xi = mod * sin(pha * M_PI / 180.0);
                o->have_x = 1;
            }
            continue;
        }
        /* numeric rows elsewhere (period table, RAOs, drift forces) are not read */
    }
    return out_close_block(r, o, sc, res, pass);
}

gw_status gwi_read_wamit_out(gwi_reader *r, const char *buf, size_t len, gw_hydro **out)
{
    const gw_hydro_load_params *p = r->params;
    if (p->body > 999) {
        gwi_reader_error(r, GW_EINVAL, 0, 0, "body %d: out of range", p->body);
        return GW_EINVAL;
    }
    wamit_scale sc;
    memset(&sc, 0, sizeof sc);
    scan_out_header(r, buf, len, &sc);
    finish_scale(r, &sc);
    if (!sc.have_file_g)
        gwi_reader_note(r, "no 'Gravity:' in the header: g = %g", sc.g);
    gwi_result res;
    gwi_result_init(&res, "WAMIT .out", r);
    set_fluid(&res, &sc);
    out_state o;
    memset(&o, 0, sizeof o);
    o.ti = 6 * p->body + p->dof_i;
    o.tj = 6 * p->body + p->dof_j;
    o.want_heading = NAN;
    double heads[GWI_MAX_HEADINGS];
    size_t nh = 0, nh_total = 0;
    int have_diff = 0;
    gw_status st = parse_out(r, buf, len, &o, &sc, &res, 0, heads, &nh, &nh_total, &have_diff);
    if (st != GW_OK) goto fail;
    if (o.max_mode == 0) {
        gwi_reader_error(r, GW_EPARSE, 0, 0,
                         "no ADDED-MASS AND DAMPING COEFFICIENTS tables: not a WAMIT FORCE "
                         "output");
        st = GW_EPARSE;
        goto fail;
    }
    res.src.n_bodies = (int)((o.max_mode + 5) / 6);
    res.src.n_dofs = 6;
    if (p->body >= res.src.n_bodies || o.ti > o.max_mode || o.tj > o.max_mode) {
        gwi_reader_error(r, GW_EINVAL, 0, 0,
                         "DOF pair (%d,%d) of body %d (modes %d,%d) not in the file: it has "
                         "modes 1..%ld (%d bod%s)",
                         p->dof_i, p->dof_j, p->body, o.ti, o.tj, o.max_mode, res.src.n_bodies,
                         res.src.n_bodies == 1 ? "y" : "ies");
        st = GW_EINVAL;
        goto fail;
    }
    if (nh > 0) {
        size_t hi;
        st = gwi_pick_heading(r, heads, nh, "the .out", &hi);
        if (st != GW_OK) goto fail;
        for (size_t h = 0; h < nh; ++h) gwi_result_add_heading(&res, heads[h] * M_PI / 180.0);
        res.src.n_headings = nh_total;
        res.src.has_heading = 1;
        res.src.heading = heads[hi] * M_PI / 180.0;
        o.want_heading = heads[hi];
    } else {
        gwi_reader_note(r, "no exciting-force tables: no excitation");
    }
    o.use_haskind = !have_diff;
    o.hst_body = 0;
    o.max_mode = 0;
    o.blk = BLK_NONE;
    st = parse_out(r, buf, len, &o, &sc, &res, 1, heads, &nh, &nh_total, &have_diff);
    if (st != GW_OK) goto fail;
    if (o.n_target_blocks == 0) {
        gwi_reader_error(r, GW_EINVAL, 0, 0, "modes (%d,%d) not in any frequency block", o.ti,
                         o.tj);
        st = GW_EINVAL;
        goto fail;
    }
    if (o.c_block_seen) {
        int m = 2 + is_rot(p->dof_i) + is_rot(p->dof_j);
        res.has_c = 1;
        res.c = o.c_found ? sc.rho * sc.g * lpow(sc.ulen, m) * o.c : 0.0;
    }
    return gwi_result_finish(r, &res, "the .out", out);
fail:
    gwi_result_free(&res);
    return st;
}
