/*
 * AQWA readers: the .AH1 hydrodynamic database (header with bodies,
 * headings and frequencies, then keyword sections GENERAL, HYDSTIFFNESS,
 * ADDEDMASS, DAMPING, ADDEDMASS_HF, FORCERAO, ...) and the .LIS listing
 * (wave frequency table, per-frequency ADDED  MASS / DAMPING matrices,
 * FROUDE KRYLOV + DIFFRACTION force tables, total hydrostatic stiffness).
 * AQWA is dimensional SI about the CoG. Its phase (degrees) is negated to
 * get e^{+iwt}: X = amp * exp(-i phase). AQWA has no A_inf; the added mass
 * at 100 rad/s (LHFR option) is reported separately, never as A_inf.
 */
#include "bem.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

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

gw_status gwi_read_aqwa_ah1(gwi_reader *r, const char *buf, size_t len, gw_hydro **out)
{
    const gw_hydro_load_params *p = r->params;
    gwi_lines L;
    const char *s, *e;
    gwi_tok t[12];
    gw_status st = GW_OK;
    long nb = -1, nh = -1, nf = -1;
    size_t got = 0; /* header numbers after nb nh nf */
    double *heads = NULL, *freqs = NULL, *A = NULL, *B = NULL, *XA = NULL, *XP = NULL;
    unsigned char *fl = NULL;
    double rho = NAN, g = NAN, c = 0.0, ahf = 0.0;
    int have_c = 0, have_hf = 0;
    size_t hi = 0;
    gwi_result res;
    gwi_result_init(&res, "AQWA .AH1", r);
    int di = p->dof_i, dj = p->dof_j, body = p->body + 1;

    gwi_lines_init(&L, buf, len);
    /* header */
    while (gwi_lines_next(&L, &s, &e)) {
        const char *q = s;
        while (q < e && *q == ' ') ++q;
        if (q == e || *q == '*') continue;
        if (is_keyword_line(s, e)) break;
        size_t n = gwi_tokens(s, s, e, t, 12);
        if (n > 12) n = 12;
        for (size_t k = 0; k < n; ++k) {
            long v;
            if (nb < 0 || nh < 0 || nf < 0) {
                const char *what = nb < 0 ? "number of bodies" : nh < 0 ? "number of headings"
                                                                        : "number of frequencies";
                if (!gwi_tok_int(r, &t[k], L.line, what, 1, AQWA_MAX_FREQ, &v)) {
                    st = GW_EPARSE;
                    goto done;
                }
                if (nb < 0) nb = v;
                else if (nh < 0) nh = v;
                else {
                    nf = v;
                    heads = malloc((size_t)nh * sizeof *heads);
                    freqs = malloc((size_t)nf * sizeof *freqs);
                    if (!heads || !freqs) {
                        st = GW_ENOMEM;
                        goto done;
                    }
                }
                continue;
            }
            double x;
            if (got >= (size_t)(nh + nf)) {
                gwi_reader_error(r, GW_EPARSE, L.line, t[k].col,
                                 "extra number: the header announces %ld headings and %ld "
                                 "frequencies",
                                 nh, nf);
                st = GW_EPARSE;
                goto done;
            }
            if (!gwi_tok_double(r, &t[k], L.line, got < (size_t)nh ? "heading" : "frequency", &x)) {
                st = GW_EPARSE;
                goto done;
            }
            if (got < (size_t)nh) heads[got] = x;
            else freqs[got - (size_t)nh] = x;
            ++got;
        }
    }
    if (nf < 0 || got != (size_t)(nh + nf)) {
        gwi_reader_error(r, GW_EPARSE, L.line, 0,
                         "incomplete header: expected 'bodies headings frequencies', the "
                         "headings [deg] and the frequencies [rad/s]");
        st = GW_EPARSE;
        goto done;
    }
    if (body > nb) {
        gwi_reader_error(r, GW_EINVAL, 0, 0, "body %d requested: the file has %ld", p->body, nb);
        st = GW_EINVAL;
        goto done;
    }
    st = gwi_pick_heading(r, heads, (size_t)nh, "the .AH1", &hi);
    if (st != GW_OK) goto done;
    A = calloc((size_t)nf, sizeof *A);
    B = calloc((size_t)nf, sizeof *B);
    XA = calloc((size_t)nf, sizeof *XA);
    XP = calloc((size_t)nf, sizeof *XP);
    fl = calloc((size_t)nf, 1);
    if (!A || !B || !XA || !XP || !fl) {
        st = GW_ENOMEM;
        goto done;
    }
    /* sections; L is on the first keyword line */
    for (;;) {
        char kw[32];
        size_t kl = 0;
        while (s + kl < e && kl < sizeof kw - 1 && s[kl] != ' ' && s[kl] != '\t') {
            kw[kl] = s[kl];
            ++kl;
        }
        kw[kl] = '\0';
        size_t kw_line = L.line;
        int kind = 0; /* 1 stiff, 2 A, 3 B, 4 A_HF, 5 FORCERAO, 6 GENERAL */
        if (strcmp(kw, "HYDSTIFFNESS") == 0) kind = 1;
        else if (strcmp(kw, "ADDEDMASS") == 0) kind = 2;
        else if (strcmp(kw, "DAMPING") == 0) kind = 3;
        else if (strcmp(kw, "ADDEDMASS_HF") == 0) kind = 4;
        else if (strcmp(kw, "FORCERAO") == 0) kind = 5;
        else if (strcmp(kw, "GENERAL") == 0) kind = 6;
        int more = 0;
        /* records of the section */
        while ((more = gwi_lines_next(&L, &s, &e)) != 0) {
            if (gwi_blank(s, e)) continue;
            if (is_keyword_line(s, e)) break;
            size_t n = gwi_tokens(s, s, e, t, 12);
            if (kind == 0) continue;
            if (kind == 6) {
                if (n < 4) {
                    gwi_reader_error(r, GW_EPARSE, L.line, 0,
                                     "GENERAL: expected 'n depth rho g', found %zu fields", n);
                    st = GW_EPARSE;
                    goto done;
                }
                if (!gwi_tok_double(r, &t[2], L.line, "rho", &rho) ||
                    !gwi_tok_double(r, &t[3], L.line, "g", &g)) {
                    st = GW_EPARSE;
                    goto done;
                }
                continue;
            }
            size_t nint = kind == 1 ? 1 : kind == 4 ? 2 : 3;
            size_t nrow = kind == 5 ? 2 : 6;
            if (n != nint + 6) {
                gwi_reader_error(r, GW_EPARSE, L.line, 0,
                                 "%s: %zu fields: expected %zu indices and 6 values", kw, n, nint);
                st = GW_EPARSE;
                goto done;
            }
            long idx[3] = {0, 0, 0};
            static const char *const iname[3] = {"body", "index", "frequency index"};
            for (size_t k = 0; k < nint; ++k) {
                long hiv = (k == 0) ? nb : (kind == 5 && k == 1) ? nh : (k == 2) ? nf : nb;
                if (!gwi_tok_int(r, &t[k], L.line, iname[k], 1, hiv, &idx[k])) {
                    st = GW_EPARSE;
                    goto done;
                }
            }
            double m[6][6];
            for (size_t row = 0; row < nrow; ++row) {
                size_t off = 0;
                if (row > 0) {
                    if (!gwi_lines_next(&L, &s, &e)) {
                        gwi_reader_error(r, GW_EPARSE, L.line, 0,
                                         "%s: file ends inside a matrix (line %zu)", kw, kw_line);
                        st = GW_EPARSE;
                        goto done;
                    }
                    n = gwi_tokens(s, s, e, t, 12);
                    if (n != 6) {
                        gwi_reader_error(r, GW_EPARSE, L.line, 0,
                                         "%s: %zu fields: expected 6 values (row %zu)", kw, n,
                                         row + 1);
                        st = GW_EPARSE;
                        goto done;
                    }
                } else {
                    off = nint;
                }
                for (size_t k = 0; k < 6; ++k)
                    if (!gwi_tok_double(r, &t[off + k], L.line, kw, &m[row][k])) {
                        st = GW_EPARSE;
                        goto done;
                    }
            }
            int mine = idx[0] == body && (kind == 1 || kind == 5 || idx[1] == body);
            if (!mine) continue;
            if (kind == 1) {
                c = m[di - 1][dj - 1];
                have_c = 1;
            } else if (kind == 4) {
                ahf = m[di - 1][dj - 1];
                have_hf = 1;
            } else if (kind == 2 || kind == 3) {
                size_t f = (size_t)idx[2] - 1;
                (kind == 2 ? A : B)[f] = m[di - 1][dj - 1];
                fl[f] |= (unsigned char)(kind == 2 ? 1 : 2);
            } else if (kind == 5 && (size_t)idx[1] - 1 == hi) {
                size_t f = (size_t)idx[2] - 1;
                XA[f] = m[0][di - 1];
                XP[f] = m[1][di - 1];
                fl[f] |= 4;
            }
        }
        if (!more) break;
    }
    res.src.n_bodies = (int)nb;
    res.src.n_dofs = 6;
    for (long k = 0; k < nh; ++k) gwi_result_add_heading(&res, heads[k] * M_PI / 180.0);
    int anyx = 0;
    for (long f = 0; f < nf; ++f) anyx |= (fl[f] & 4) != 0;
    if (anyx) {
        res.src.has_heading = 1;
        res.src.heading = heads[hi] * M_PI / 180.0;
    }
    for (long f = 0; f < nf; ++f) {
        if ((fl[f] & 3) != 3) {
            gwi_reader_error(r, GW_EPARSE, 0, 0,
                             "frequency %ld (%g rad/s): no %s matrix for body %d", f + 1,
                             freqs[f], (fl[f] & 1) ? "DAMPING" : "ADDEDMASS", p->body + 1);
            st = GW_EPARSE;
            goto done;
        }
        gwi_row *row = gwi_result_add(&res);
        if (!row) {
            st = GW_ENOMEM;
            goto done;
        }
        row->w = freqs[f];
        row->a = A[f];
        row->b = B[f];
        row->line = (size_t)f + 1;
        row->flags = GWI_ROW_AB;
        if (fl[f] & 4) {
            row->xr = XA[f] * cos(XP[f] * M_PI / 180.0);
            row->xi = -XA[f] * sin(XP[f] * M_PI / 180.0);
            row->flags |= GWI_ROW_X;
        }
    }
    if (isfinite(rho) && isfinite(g)) {
        res.src.has_fluid = 1;
        res.src.rho = rho;
        res.src.g = g;
        note_dimensional(r, rho, g);
    }
    if (have_c) res.has_c = 1, res.c = c;
    if (have_hf) {
        res.src.has_hf = 1;
        res.src.omega_hf = AQWA_OMEGA_HF;
        res.src.a_hf = ahf;
        gwi_reader_note(r,
                        "ADDEDMASS_HF (A at %g rad/s) = %.6g is not A_inf: not used as A_inf "
                        "(gw_hydro_ainf_high_frequency reports it)",
                        AQWA_OMEGA_HF, ahf);
    }
    if (!have_c) gwi_reader_note(r, "no HYDSTIFFNESS for body %d: no restoring", p->body + 1);
    st = gwi_result_finish(r, &res, "FORCERAO", out);
done:
    gwi_result_free(&res);
    free(heads);
    free(freqs);
    free(A);
    free(B);
    free(XA);
    free(XP);
    free(fl);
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
            gwi_reader_error(r, GW_EPARSE, L->line, 0, "%s: file ends inside the matrix", what);
            return GW_EPARSE;
        }
        if (gwi_blank(s, e)) continue;
        size_t n = gwi_tokens(s, s, e, t, 8);
        int d = lis_dof_label(&t[0]);
        if (!d) {
            if (t[0].s[0] == '-') continue; /* underline */
            gwi_reader_error(r, GW_EPARSE, L->line, t[0].col,
                             "%s: expected a row 'X|Y|Z|RX|RY|RZ' and 6 numbers", what);
            return GW_EPARSE;
        }
        if (n >= 2 && lis_dof_label(&t[1])) continue; /* column header */
        if (n != 7) {
            gwi_reader_error(r, GW_EPARSE, L->line, 0, "%s: %zu fields: expected a label and 6 "
                                                       "numbers", what, n);
            return GW_EPARSE;
        }
        if (seen & (1u << d)) {
            gwi_reader_error(r, GW_EPARSE, L->line, t[0].col, "%s: row %.*s given twice", what,
                             (int)t[0].len, t[0].s);
            return GW_EPARSE;
        }
        seen |= 1u << d;
        for (int k = 0; k < 6; ++k)
            if (!gwi_tok_double(r, &t[1 + k], L->line, what, &m[d - 1][k])) return GW_EPARSE;
        ++rows;
    }
    return GW_OK;
}

typedef struct lis_freq {
    double w;
    double a, b, xa, xp;
    unsigned flags; /* 1 A, 2 B, 4 X */
    size_t line;
} lis_freq;

gw_status gwi_read_aqwa_lis(gwi_reader *r, const char *buf, size_t len, gw_hydro **out)
{
    const gw_hydro_load_params *p = r->params;
    gwi_lines L;
    const char *s, *e;
    gwi_tok t[20];
    gw_status st = GW_OK;
    int di = p->dof_i, dj = p->dof_j;
    long body = p->body + 1, cur_struct = 0, max_struct = 0;
    double rho = NAN, g = NAN, c = 0.0, ahf = 0.0;
    int have_c = 0, have_hf = 0, lh_mode = 0, lh_struct = 0;
    double lh_freq = 0.0, cur_w = -1.0, w_hf = AQWA_OMEGA_HF;
    size_t cur_w_line = 0;
    lis_freq *fq = NULL;
    size_t nf = 0, capf = 0;
    double heads[GWI_MAX_HEADINGS];
    size_t nh = 0, nh_total = 0, hi = 0;
    int have_table = 0;
    gwi_result res;
    gwi_result_init(&res, "AQWA .LIS", r);

    for (int pass = 0; pass < 2; ++pass) {
        gwi_lines_init(&L, buf, len);
        cur_struct = 0;
        lh_mode = 0;
        while (gwi_lines_next(&L, &s, &e)) {
            if (gwi_blank(s, e)) continue;
            long sn = lis_structure(s, e);
            if (sn > 0) {
                cur_struct = sn;
                if (sn > max_struct) max_struct = sn;
                if (gwi_find(s, e, "L O W   &   H I G H")) lh_mode = 1;
                else if (gwi_find(s, e, "* * * *")) lh_mode = 0;
                if (lh_mode) lh_struct = (int)sn;
                continue;
            }
            if (gwi_find(s, e, "* * * *")) {
                lh_mode = gwi_find(s, e, "L O W   &   H I G H") != NULL;
                lh_struct = 0;
                continue;
            }
            if (pass == 0) {
                double v;
                if (gwi_find(s, e, "DENSITY  OF  WATER")) {
                    const char *q = gwi_find(s, e, "=");
                    if (q && gwi_tokens(s, q + 1, e, t, 1) == 1 &&
                        gwi_tok_double(r, &t[0], L.line, "density", &v))
                        rho = v;
                    continue;
                }
                if (gwi_find(s, e, "ACCELERATION  DUE  TO GRAVITY")) {
                    const char *q = gwi_find(s, e, "=");
                    if (q && gwi_tokens(s, q + 1, e, t, 1) == 1 &&
                        gwi_tok_double(r, &t[0], L.line, "gravity", &v))
                        g = v;
                    continue;
                }
                if (gwi_find(s, e, "(RAD/SEC)  (HERTZ)")) {
                    /* frequency table: "-----" then rows [struct] idx freq ... */
                    long tab_struct = 0;
                    while (gwi_lines_next(&L, &s, &e)) {
                        size_t n = gwi_tokens(s, s, e, t, 20);
                        if (n == 0) break;
                        if (t[0].s[0] == '-') continue;
                        long a, b2;
                        size_t fi;
                        if (n >= 3 && gwi_tok_is_int(&t[0], &a) && gwi_tok_is_int(&t[1], &b2)) {
                            tab_struct = a;
                            fi = 2;
                        } else if (n >= 2 && gwi_tok_is_int(&t[0], &a)) {
                            b2 = a;
                            fi = 1;
                        } else {
                            break;
                        }
                        double w;
                        if (!gwi_tok_double(r, &t[fi], L.line, "frequency", &w)) {
                            st = GW_EPARSE;
                            goto done;
                        }
                        if (tab_struct != body) continue;
                        if (nf == capf) {
                            size_t ncap = capf ? capf * 2 : 64;
                            if (ncap > (size_t)AQWA_MAX_FREQ) {
                                gwi_reader_error(r, GW_EPARSE, L.line, 0, "too many frequencies");
                                st = GW_EPARSE;
                                goto done;
                            }
                            lis_freq *nfq = realloc(fq, ncap * sizeof *nfq);
                            if (!nfq) {
                                st = GW_ENOMEM;
                                goto done;
                            }
                            fq = nfq;
                            capf = ncap;
                        }
                        memset(&fq[nf], 0, sizeof fq[nf]);
                        fq[nf].w = w;
                        fq[nf].line = L.line;
                        ++nf;
                        have_table = 1;
                    }
                    continue;
                }
            }
            if (gwi_find(s, e, "FROUDE KRYLOV + DIFFRACTION FORCES-VARIATION WITH WAVE PERIOD")) {
                if (cur_struct != body) continue;
                /* skip to the data: after the line starting "(SECS)" and its underline */
                int in_data = 0;
                size_t k = 0;
                double dir = NAN;
                while (gwi_lines_next(&L, &s, &e)) {
                    size_t n = gwi_tokens(s, s, e, t, 20);
                    if (!in_data) {
                        if (n > 0 && gwi_find(s, e, "(SECS)")) in_data = 1;
                        if (L.line > 0 && n > 0 && gwi_find(s, e, "* * * *")) break;
                        continue;
                    }
                    if (n == 0) {
                        if (k > 0) break;
                        continue;
                    }
                    if (t[0].s[0] == '-') continue;
                    if (n != 14 && n != 15) break;
                    size_t off = n == 15 ? 3 : 2;
                    double w, amp, ph;
                    if (!gwi_tok_double(r, &t[1], L.line, "frequency", &w) ||
                        (n == 15 && !gwi_tok_double(r, &t[2], L.line, "direction", &dir)) ||
                        !gwi_tok_double(r, &t[off + 2 * (size_t)(di - 1)], L.line, "amplitude",
                                        &amp) ||
                        !gwi_tok_double(r, &t[off + 2 * (size_t)(di - 1) + 1], L.line, "phase",
                                        &ph)) {
                        st = GW_EPARSE;
                        goto done;
                    }
                    if (isnan(dir)) {
                        gwi_reader_error(r, GW_EPARSE, L.line, 0,
                                         "expected 'PERIOD FREQ DIRECTION' and 6 amplitude/phase "
                                         "pairs in the first row");
                        st = GW_EPARSE;
                        goto done;
                    }
                    if (k == 0 && pass == 0) {
                        size_t h = 0;
                        while (h < nh && heads[h] != dir) ++h;
                        if (h == nh) {
                            ++nh_total;
                            if (nh < GWI_MAX_HEADINGS) heads[nh++] = dir;
                        }
                    }
                    if (pass == 1 && nh > 0 && dir == heads[hi]) {
                        if (k >= nf || fabs(fq[k].w - w) > 6e-4 + 1e-3 * fabs(w)) {
                            gwi_reader_error(r, GW_EPARSE, L.line, t[1].col,
                                             "frequency %g rad/s: row %zu of the force table "
                                             "does not match the frequency table",
                                             w, k + 1);
                            st = GW_EPARSE;
                            goto done;
                        }
                        if (!(fq[k].flags & 4)) {
                            fq[k].xa = amp;
                            fq[k].xp = ph;
                            fq[k].flags |= 4;
                        }
                    }
                    ++k;
                }
                continue;
            }
            if (pass == 0) continue;
            /* pass 1: hydrodynamic parameters and stiffness of the chosen structure */
            if (gwi_find(s, e, "WAVE PERIOD =") && gwi_find(s, e, "WAVE FREQUENCY =")) {
                const char *q = gwi_find(s, e, "WAVE FREQUENCY =");
                if (gwi_tokens(s, q + 16, e, t, 1) != 1 ||
                    !gwi_tok_double(r, &t[0], L.line, "wave frequency", &cur_w)) {
                    st = GW_EPARSE;
                    goto done;
                }
                cur_w_line = L.line;
                continue;
            }
            if (lh_mode && gwi_find(s, e, "WAVE FREQUENCY =")) {
                const char *q = gwi_find(s, e, "WAVE FREQUENCY =");
                const char *q2 = gwi_find(q, e, "(");
                if (gwi_tokens(s, q + 16, q2 ? q2 : e, t, 1) != 1 ||
                    !gwi_tok_double(r, &t[0], L.line, "wave frequency", &lh_freq)) {
                    st = GW_EPARSE;
                    goto done;
                }
                continue;
            }
            size_t n = gwi_tokens(s, s, e, t, 4);
            int is_am2 = n == 2 && t[0].len == 5 && memcmp(t[0].s, "ADDED", 5) == 0 &&
                         t[1].len == 4 && memcmp(t[1].s, "MASS", 4) == 0;
            int is_damp = n == 1 && t[0].len == 7 && memcmp(t[0].s, "DAMPING", 7) == 0;
            if ((is_am2 || is_damp) && !lh_mode && cur_struct == body && cur_w > 0 &&
                gwi_find(s, e, "ADDED  MASS") == NULL && is_am2) {
                /* "ADDED MASS" with one space outside the low/high section: not ours */
                continue;
            }
            if (is_am2 || is_damp) {
                double m[6][6];
                int two_space = gwi_find(s, e, "ADDED  MASS") != NULL;
                st = lis_matrix(r, &L, is_damp ? "DAMPING" : "ADDED MASS", m);
                if (st != GW_OK) goto done;
                if (lh_mode) {
                    if (is_am2 && lh_struct == body && lh_freq > 10.0) {
                        ahf = m[di - 1][dj - 1];
                        w_hf = lh_freq;
                        have_hf = 1;
                    }
                    continue;
                }
                if (cur_struct != body || cur_w <= 0) continue;
                if (is_am2 && !two_space) continue;
                size_t k = 0;
                double best = INFINITY;
                for (size_t q = 0; q < nf; ++q)
                    if (fabs(fq[q].w - cur_w) < best) best = fabs(fq[q].w - cur_w), k = q;
                if (!have_table) {
                    /* no frequency table: use the printed (4-decimal) frequency */
                    if (nf == capf) {
                        size_t ncap = capf ? capf * 2 : 64;
                        if (ncap > (size_t)AQWA_MAX_FREQ) {
                            st = GW_EPARSE;
                            goto done;
                        }
                        lis_freq *nfq = realloc(fq, ncap * sizeof *nfq);
                        if (!nfq) {
                            st = GW_ENOMEM;
                            goto done;
                        }
                        fq = nfq;
                        capf = ncap;
                    }
                    if (nf == 0 || fq[nf - 1].w != cur_w) {
                        memset(&fq[nf], 0, sizeof fq[nf]);
                        fq[nf].w = cur_w;
                        fq[nf].line = cur_w_line;
                        ++nf;
                    }
                    k = nf - 1;
                    best = 0;
                }
                if (best > 6e-5 + 1e-6 * cur_w) {
                    gwi_reader_error(r, GW_EPARSE, cur_w_line, 0,
                                     "wave frequency %g rad/s is not in the frequency table",
                                     cur_w);
                    st = GW_EPARSE;
                    goto done;
                }
                unsigned bit = is_damp ? 2u : 1u;
                if (!(fq[k].flags & bit)) {
                    if (is_damp) fq[k].b = m[di - 1][dj - 1];
                    else fq[k].a = m[di - 1][dj - 1];
                    fq[k].flags |= bit;
                    fq[k].line = cur_w_line;
                }
                continue;
            }
            if (gwi_find(s, e, "TOTAL HYDROSTATIC STIFFNESS") && cur_struct == body && !have_c) {
                /* rows HEAVE( Z) / ROLL (RX) / PITCH(RY) = v v v v (columns Z RX RY RZ) */
                int rows = 0;
                double cm[7][7];
                memset(cm, 0, sizeof cm);
                while (rows < 3 && gwi_lines_next(&L, &s, &e)) {
                    const char *eq = memchr(s, '=', (size_t)(e - s));
                    int ri = gwi_find(s, e, "HEAVE") ? 3 : gwi_find(s, e, "ROLL") ? 4
                           : gwi_find(s, e, "PITCH")                            ? 5 : 0;
                    if (!ri || !eq) continue;
                    size_t nv = gwi_tokens(s, eq + 1, e, t, 8);
                    if (nv != 4) {
                        gwi_reader_error(r, GW_EPARSE, L.line, 0,
                                         "hydrostatic stiffness: %zu values, expected 4 (Z RX RY "
                                         "RZ)",
                                         nv);
                        st = GW_EPARSE;
                        goto done;
                    }
                    for (int k = 0; k < 4; ++k)
                        if (!gwi_tok_double(r, &t[k], L.line, "stiffness", &cm[ri][3 + k])) {
                            st = GW_EPARSE;
                            goto done;
                        }
                    ++rows;
                }
                if (rows != 3) {
                    gwi_reader_error(r, GW_EPARSE, L.line, 0,
                                     "hydrostatic stiffness: expected HEAVE, ROLL and PITCH rows");
                    st = GW_EPARSE;
                    goto done;
                }
                c = cm[di][dj];
                have_c = 1;
                continue;
            }
        }
        if (pass == 0) {
            if (max_struct < 1) {
                gwi_reader_error(r, GW_EPARSE, 0, 0,
                                 "no 'S T R U C T U R E' sections: not an AQWA-LINE listing");
                st = GW_EPARSE;
                goto done;
            }
            if (body > max_struct) {
                gwi_reader_error(r, GW_EINVAL, 0, 0,
                                 "body %d requested: the listing has %ld structure(s)", p->body,
                                 max_struct);
                st = GW_EINVAL;
                goto done;
            }
            if (nh > 0) {
                st = gwi_pick_heading(r, heads, nh, "the listing", &hi);
                if (st != GW_OK) goto done;
            }
        }
    }
    res.src.n_bodies = (int)max_struct;
    res.src.n_dofs = 6;
    for (size_t h = 0; h < nh; ++h) gwi_result_add_heading(&res, heads[h] * M_PI / 180.0);
    res.src.n_headings = nh_total;
    if (nh > 0) {
        res.src.has_heading = 1;
        res.src.heading = heads[hi] * M_PI / 180.0;
    }
    if (nf == 0) {
        gwi_reader_error(r, GW_EPARSE, 0, 0,
                         "no HYDRODYNAMIC PARAMETERS (ADDED  MASS / DAMPING) for structure %ld",
                         body);
        st = GW_EPARSE;
        goto done;
    }
    for (size_t k = 0; k < nf; ++k) {
        if ((fq[k].flags & 3) != 3) {
            gwi_reader_error(r, GW_EPARSE, fq[k].line, 0,
                             "frequency %g rad/s: no %s matrix for structure %ld", fq[k].w,
                             (fq[k].flags & 1) ? "DAMPING" : "ADDED  MASS", body);
            st = GW_EPARSE;
            goto done;
        }
        gwi_row *row = gwi_result_add(&res);
        if (!row) {
            st = GW_ENOMEM;
            goto done;
        }
        row->w = fq[k].w;
        row->a = fq[k].a;
        row->b = fq[k].b;
        row->line = fq[k].line;
        row->flags = GWI_ROW_AB;
        if (fq[k].flags & 4) {
            row->xr = fq[k].xa * cos(fq[k].xp * M_PI / 180.0);
            row->xi = -fq[k].xa * sin(fq[k].xp * M_PI / 180.0);
            row->flags |= GWI_ROW_X;
        }
    }
    if (isfinite(rho) && isfinite(g)) {
        res.src.has_fluid = 1;
        res.src.rho = rho;
        res.src.g = g;
        note_dimensional(r, rho, g);
    }
    if (have_c) res.has_c = 1, res.c = c;
    else gwi_reader_note(r, "no TOTAL HYDROSTATIC STIFFNESS: no restoring");
    if (have_hf) {
        res.src.has_hf = 1;
        res.src.omega_hf = w_hf;
        res.src.a_hf = ahf;
        gwi_reader_note(r,
                        "high-frequency added mass (A at %g rad/s) = %.6g is not A_inf: not used "
                        "as A_inf (gw_hydro_ainf_high_frequency reports it)",
                        w_hf, ahf);
    }
    st = gwi_result_finish(r, &res, "the force tables", out);
done:
    gwi_result_free(&res);
    free(fq);
    return st;
}
