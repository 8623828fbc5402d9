/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gw_radfit_identify: rational radiation kernel K(s) = s P'(s) / Q(s) from
 * frequency-domain data (docs/physics.md section 3, docs/radfit.md). Frequencies are scaled by a
 * reference frequency and K by max |K|; Levy's linearisation is followed by
 * Sanathanan-Koerner re-weighting, each step a real stacked least-squares
 * problem solved by column-equilibrated QR (LAPACK dgels, with the condition
 * number of R checked by dtrcon and a rank-revealing dgelsy fallback).
 * (The QR is dgeqrf + dormqr + dtrtrs, i.e. what dgels does without its
 * norm-based rescaling pass, which costs more than the solve at these sizes.)
 * Rows are weighted so that the objective is (1 - R^2_A) + (1 - R^2_B).
 * After every step unstable poles are reflected and the numerator (and, for
 * the estimated A_inf, A_inf itself) is refitted exactly for the fixed
 * denominator. Passivity is checked exactly (sign of the polynomial
 * Re(P(jw) Q(jw)*) in w^2) and repaired by an active-set sequence of
 * equality-constrained least-squares problems on the numerator (dgglse).
 * The order is raised from order_min until both R^2 reach r2_min.
 * This file holds the stages (arguments -> band and bad points -> scales ->
 * workspace -> order search -> model); the fit of one order is in
 * identify_sk.c (shared types in identify_impl.h), the bad-point rule in
 * badpoints.c.
 */
#include "radfit/identify_impl.h"
#include "common/gw_internal.h"
#include "hydro/hydro_view.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>


gw_status gw_radfit_params_init(gw_radfit_params *p)
{
    if (!p)
        return GW_EINVAL;
    memset(p, 0, sizeof(*p));
    p->struct_size = sizeof(*p);
    p->order_min = 2;
    p->order_max = 12;
    p->r2_min = 0.99;
    p->iterations = 20;
    p->omega_min = 0.0;
    p->omega_max = 0.0;
    p->ainf_mode = GW_AINF_AUTO;
    p->enforce_stability = 1;
    p->enforce_passivity = 1;
    p->log = NULL;
    p->log_user = NULL;
    return GW_OK;
}

/* ------------------------------------------------------------------------ */


void gwi_radfit_log(const gw_radfit_params *p, gw_status s, const char *fmt, ...)
{
    if (!p || !p->log)
        return;
    va_list ap;
    va_start(ap, fmt);
    gwi_vlogf(p->log, p->log_user, s, fmt, ap);
    va_end(ap);
}


/* ------------------------------------------------------------------------ */

/* Every refusal names the field in the caller's log (issues 20, 22). */
static gw_status rf_bad(const gw_radfit_params *p, gw_status st, const char *what)
{
    if (p->log) {
        char msg[256];
        snprintf(msg, sizeof msg, "radfit params: %s", what);
        p->log(p->log_user, st, msg);
    }
    return st;
}

static gw_status radfit_validate(const gw_radfit_params *p)
{
    if (!isfinite(p->r2_min)) return rf_bad(p, GW_ENONFINITE, "r2_min is not finite");
    if (!isfinite(p->omega_min) || !isfinite(p->omega_max))
        return rf_bad(p, GW_ENONFINITE, "omega_min or omega_max is not finite (0 = no bound)");
    if (p->order_min < 1 || p->order_max < p->order_min || p->order_max > GWI_RF_MAX)
        return rf_bad(p, GW_EINVAL, "order_min, order_max: need 1 <= order_min <= order_max <= "
                                    "GW_MAX_RAD_ORDER");
    if (p->order_max < 2)
        return rf_bad(p, GW_EINVAL, "order_max < 2: order 1 cannot have both K(0) = 0 and "
                                    "relative degree 1");
    if (!(p->r2_min > 0.0 && p->r2_min <= 1.0)) return rf_bad(p, GW_EINVAL, "r2_min: (0, 1]");
    if (p->iterations < 1 || p->iterations > 10000)
        return rf_bad(p, GW_EINVAL, "iterations: 1..10000");
    if (p->omega_min < 0.0 || p->omega_max < 0.0)
        return rf_bad(p, GW_EINVAL, "omega_min, omega_max: >= 0 (0 = no bound)");
    if (p->omega_max > 0.0 && p->omega_max <= p->omega_min)
        return rf_bad(p, GW_EINVAL, "omega_max <= omega_min: the band is empty");
    if (p->ainf_mode != GW_AINF_AUTO && p->ainf_mode != GW_AINF_KNOWN &&
        p->ainf_mode != GW_AINF_ESTIMATE)
        return rf_bad(p, GW_EINVAL, "ainf_mode is not a gw_ainf_mode");
    /* the 0/1 flags, checked alike (as gw_pto_law.reactive, gw_design_params') */
    if (p->enforce_stability != 0 && p->enforce_stability != 1)
        return rf_bad(p, GW_EINVAL, "enforce_stability: a 0/1 flag");
    if (p->enforce_passivity != 0 && p->enforce_passivity != 1)
        return rf_bad(p, GW_EINVAL, "enforce_passivity: a 0/1 flag");
    return GW_OK;
}

/* Copy of the caller's set (any accepted struct_size) over the defaults, validated. */
gw_status gwi_radfit_params_in(gw_radfit_params *dst, const gw_radfit_params *src)
{
    if (!dst || !src) return GW_EINVAL;
    (void)gw_radfit_params_init(dst);
    GWI_TRY(gwi_struct_in(dst, sizeof *dst, src, GWI_LAYOUT_SAME(gw_radfit_params)));
    return radfit_validate(dst);
}

static gw_status build_model(const rf_work *wk, const order_fit *of, gw_radfit **out)
{
    size_t n = of->n;
    double num[GWI_RF_MAX], den[GWI_RF_MAX + 1];
    double P[GWI_RF_MAX];
    gwi_rf_full_num(n, of->pp, P);
    for (size_t k = 0; k < n; ++k) {
        double sc = pow(wk->ws, (double)(n - k));
        den[k] = of->q[k] * sc;
        num[k] = wk->ks * P[k] * sc;
    }
    den[n] = 1.0;
    gw_radfit *f = NULL;
    double ainf = wk->known ? wk->ainf_exact : of->ahat * wk->ks / wk->ws;
    GWI_TRY(gwi_radfit_make(n, num, den, ainf, &f));
    f->has_quality = 1;
    f->quality.r2_added_mass = of->r2a;
    f->quality.r2_damping = of->r2b;
    f->quality.iterations = of->iterations;
    f->quality.points_used = wk->m;
    f->quality.omega_min = wk->w[0];
    f->quality.omega_max = wk->w[wk->m - 1];
    f->quality.passivity_margin = of->margin;
    double mx = -INFINITY;
    if (f->pole_status == GW_OK)
        for (size_t i = 0; i < n; ++i)
            mx = fmax(mx, f->pole_re[i]);
    else
        mx = of->maxre;
    f->quality.max_pole_real = mx;
    *out = f;
    return GW_OK;
}

gw_status gw_radfit_identify(const gw_hydro *hdata, const gw_radfit_params *p, gw_radfit **out)
{
    return gwi_radfit_identify(hdata, p, NULL, out, NULL);
}

/* arguments: finite data; the A_inf mode -> *known and *ainf */
static gw_status rf_args(const gwi_hydro_view *data, const gw_radfit_params *p, int *known_out,
                         double *ainf_out)
{
    size_t N = data->n;
    if (N < 1 || !data->omega || !data->added_mass || !data->damping)
        return GW_EINVAL;
    for (size_t i = 0; i < N; ++i)
        if (!isfinite(data->omega[i]) || !isfinite(data->added_mass[i]) ||
            !isfinite(data->damping[i]))
            return GW_ENONFINITE;
    int known;
    double ainf = 0.0;
    switch (p->ainf_mode) {
    case GW_AINF_KNOWN:
        if (!data->has_ainf) {
            gwi_radfit_log(p, GW_ESTATE, "radfit: GW_AINF_KNOWN but the data has no A_inf");
            return GW_ESTATE;
        }
        known = 1;
        break;
    case GW_AINF_ESTIMATE:
        known = 0;
        break;
    default:
        known = data->has_ainf;
        break;
    }
    if (known) {
        ainf = data->a_inf;
        if (!isfinite(ainf))
            return GW_ENONFINITE;
    }
    *known_out = known;
    *ainf_out = ainf;
    return GW_OK;
}

/* the band [omega_min, omega_max], then its bad points dropped: keep[] (N
   flags), *m points kept; enough for order nmin? pts: 6 N + 16 scratch */
static gw_status rf_band(const gwi_hydro_view *data, const gw_radfit_params *p, int offdiag,
                         int known, size_t nmin, const gwi_rf_opts *o, unsigned char *keep,
                         double *pts, size_t *m_out, size_t *dropped_out)
{
    size_t N = data->n;
    double wlo = p->omega_min, whi = p->omega_max > 0.0 ? p->omega_max : INFINITY;
    size_t inband = 0;
    for (size_t i = 0; i < N; ++i) {
        double w = data->omega[i];
        keep[i] = (w >= wlo && w <= whi);
        inband += keep[i];
    }
    if (inband == 0) {
        gwi_radfit_log(p, GW_ESIZE, "radfit: no data points in the band [%g, %g] rad/s", wlo, whi);
        return GW_ESIZE;
    }
    size_t dropped = 0;
    {
        /* compact the band, then look for bad points among the band's points */
        double *cw = pts, *ca = pts + N, *cb = pts + 2 * N;
        size_t *idx = malloc(sizeof(size_t) * N);
        unsigned char *ck = malloc(N);
        if (!idx || !ck) {
            free(idx);
            free(ck);
            return GW_ENOMEM;
        }
        size_t c = 0;
        for (size_t i = 0; i < N; ++i)
            if (keep[i]) {
                cw[c] = data->omega[i];
                ca[c] = data->added_mass[i];
                cb[c] = data->damping[i];
                ck[c] = 1;
                idx[c++] = i;
            }
        dropped = gwi_radfit_bad_points(p, offdiag, c, cw, ca, cb, ck, pts + 3 * N);
        for (size_t j = 0; j < c; ++j)
            keep[idx[j]] = ck[j];
        free(idx);
        free(ck);
    }
    size_t m = 0;
    for (size_t i = 0; i < N; ++i)
        m += keep[i];
    if (o && o->keep_out)
        memcpy(o->keep_out, keep, N);
    size_t need = known ? 2 * nmin - 1 : 2 * nmin;
    /* 2m real rows; ask for at least one more point than unknowns */
    if (m < need + 1) {
        gwi_radfit_log(p, GW_ESIZE,
               "radfit: %zu usable points in the band (%zu dropped) are too few for order %zu "
               "(need %zu)",
               m, dropped, nmin, need + 1);
        return GW_ESIZE;
    }
    *m_out = m;
    *dropped_out = dropped;
    return GW_OK;
}

/* the kept points into wk (wk->w, a, b, x set, wk->m points), scaled:
   ws = frequency of the largest damping, ks = max |K|; the R^2 weights */
static gw_status rf_scale(rf_work *wk, const gwi_hydro_view *data, const unsigned char *keep,
                          int offdiag, double ainf)
{
    const gw_radfit_params *p = wk->p;
    size_t m = wk->m;
    int known = wk->known;
    {
        size_t j = 0;
        for (size_t i = 0; i < data->n; ++i)
            if (keep[i]) {
                wk->w[j] = data->omega[i];
                wk->a[j] = data->added_mass[i];
                wk->b[j] = data->damping[i];
                j++;
            }
    }
    size_t imax = 0;
    for (size_t i = 0; i < m; ++i)
        if ((offdiag ? fabs(wk->b[i]) > fabs(wk->b[imax]) : wk->b[i] > wk->b[imax]))
            imax = i;
    wk->ws = wk->w[imax];
    double aref = known ? ainf : wk->a[m - 1];
    double ks = 0.0;
    for (size_t i = 0; i < m; ++i)
        {
        double kr = wk->b[i], ki = wk->w[i] * (wk->a[i] - aref);
        ks = fmax(ks, sqrt(kr * kr + ki * ki));
    }
    if (!(ks > 0.0) || !(wk->ws > 0.0)) {
        gwi_radfit_log(p, GW_ESING, "radfit: the data has no radiation (K = 0 on the band)");
        return GW_ESING;
    }
    wk->ks = ks;
    double ma = 0.0, mb = 0.0;
    for (size_t i = 0; i < m; ++i) {
        wk->x[i] = wk->w[i] / wk->ws;
        wk->a[i] *= wk->ws / ks;
        wk->b[i] /= ks;
        ma += wk->a[i];
        mb += wk->b[i];
    }
    ma /= (double)m;
    mb /= (double)m;
    double sa = 0.0, sb = 0.0;
    for (size_t i = 0; i < m; ++i) {
        sa += (wk->a[i] - ma) * (wk->a[i] - ma);
        sb += (wk->b[i] - mb) * (wk->b[i] - mb);
    }
    if (!(sa > 0.0) || !(sb > 0.0)) {
        gwi_radfit_log(p, GW_ESING, "radfit: A or B is constant on the band; R^2 is undefined");
        return GW_ESING;
    }
    wk->wa = 1.0 / sqrt(sa);
    wk->wb = 1.0 / sqrt(sb);
    wk->ainf = known ? ainf * wk->ws / ks : 0.0;
    wk->ainf_exact = ainf;
    return GW_OK;
}

/* the least-squares matrices and LAPACK workspace for the largest order
   (*blk, *jp: the caller frees them) */
static gw_status rf_alloc(rf_work *wk, double **blk_out, lapack_int **jp_out)
{
    size_t ncolmax = 2 * (size_t)wk->p->order_max + 1;
    size_t rows = 2 * wk->m;
    double qwork = 0.0, qw2 = 0.0, qw3 = 0.0;
    double dummy[1] = {0};
    lapack_int dj[1] = {0}, rk = 0;
    /* workspace queries: LDB >= max(M, N) even when the band has few points */
    size_t ldq = rows > ncolmax ? rows : ncolmax;
    LAPACKE_dgels_work(LAPACK_COL_MAJOR, 'N', (lapack_int)rows, (lapack_int)ncolmax, 1, dummy,
                       (lapack_int)rows, dummy, (lapack_int)ldq, &qwork, -1);
    LAPACKE_dgelsy_work(LAPACK_COL_MAJOR, (lapack_int)rows, (lapack_int)ncolmax, 1, dummy,
                        (lapack_int)rows, dummy, (lapack_int)ldq, dj, 1e-13, &rk, &qw2, -1);
    LAPACKE_dgglse_work(LAPACK_COL_MAJOR, (lapack_int)rows, (lapack_int)ncolmax,
                        (lapack_int)(ncolmax - 1), dummy, (lapack_int)rows, dummy,
                        (lapack_int)(ncolmax - 1), dummy, dummy, dummy, &qw3, -1);
    size_t lwork = (size_t)fmax(fmax(qwork, qw2), fmax(qw3, (double)(rows + 4 * ncolmax))) + 64;
    size_t tot = 2 * rows * ncolmax + 2 * rows + 2 * ncolmax * ncolmax + lwork;
    double *blk = *blk_out = malloc(sizeof(double) * tot);
    lapack_int *jp = *jp_out = malloc(sizeof(lapack_int) * (ncolmax + 1));
    if (!blk || !jp)
        return GW_ENOMEM;
    wk->mat = blk;
    wk->mcopy = wk->mat + rows * ncolmax;
    wk->rhs = wk->mcopy + rows * ncolmax;
    wk->rcopy = wk->rhs + rows;
    wk->con = wk->rcopy + rows;
    wk->dcon = wk->con + ncolmax * ncolmax;
    wk->work = wk->dcon + ncolmax * ncolmax;
    wk->lwork = (lapack_int)lwork;
    wk->jpvt = jp;
    wk->rcond_min = INFINITY;
    return GW_OK;
}

/* order search from nmin up: the first order that reaches r2_min (stable and
   passive as asked) is accepted; else the best stable (passive) one is kept
   when keep_best (GW_OK, *accepted 0), or GW_ENOCONV */
static gw_status rf_search(rf_work *wk, size_t nmin, int keep_best, order_fit *best_out,
                           int *accepted_out)
{
    const gw_radfit_params *p = wk->p;
    size_t m = wk->m;
    int known = wk->known;
    order_fit best, cur;
    memset(&best, 0, sizeof(best));
    double bestscore = -INFINITY;
    int accepted = 0;
    gw_status st = GW_OK;
    for (size_t n = nmin; n <= (size_t)p->order_max; ++n) {
        size_t unk = known ? 2 * n - 1 : 2 * n;
        if (m < unk + 1) {
            gwi_radfit_log(p, GW_OK, "radfit: order %zu needs %zu points, only %zu: search stops", n,
                   unk + 1, m);
            break;
        }
        wk->rank_def = 0;
        wk->rcond_min = INFINITY;
        gw_status s2 = gwi_rf_fit_order(wk, n, &cur);
        if (s2 != GW_OK) {
            gwi_radfit_log(p, s2, "radfit: order %zu: least-squares failure (%s)", n, gw_strerror(s2));
            if (s2 == GW_ENOMEM) {
                st = s2;
                break;
            }
            continue;
        }
        int ok = cur.r2a >= p->r2_min && cur.r2b >= p->r2_min &&
                 (!p->enforce_stability || cur.stable) &&
                 (!p->enforce_passivity || cur.passive);
        gwi_radfit_log(p, GW_OK,
               "radfit: order %zu: R2_A = %.5f, R2_B = %.5f, max Re(pole) = %.3g rad/s%s, "
               "%s (margin %.2g%s), %d SK iterations, min rcond %.2g%s, A_inf %s %.6g",
               n, cur.r2a, cur.r2b, cur.maxre,
               cur.reflected ? " (unstable poles reflected in the iteration)" : "",
               cur.passive ? (cur.ncon ? "passive after repair" : "passive")
                           : (cur.ncon ? "NOT passive (the repair did not reach passivity)"
                                       : "NOT passive"),
               cur.margin, "", cur.iterations, wk->rcond_min,
               wk->rank_def ? " (rank-deficient, dgelsy)" : "", known ? "known" : "estimate",
               cur.ahat * wk->ks / wk->ws);
        double score = fmin(cur.r2a, cur.r2b);
        if (((cur.stable || !p->enforce_stability) && (cur.passive || !p->enforce_passivity) &&
             score > bestscore)) {
            bestscore = score;
            best = cur;
        }
        if (ok) {
            best = cur;
            accepted = 1;
            break;
        }
    }
    if (st == GW_OK && !accepted && keep_best && isfinite(bestscore)) {
        gwi_radfit_log(p, GW_ENOCONV,
               "radfit: no order in %d..%d reaches R^2 >= %g for A and B; keeping the best "
               "stable%s fit, order %zu (R2_A = %.5f, R2_B = %.5f)",
               p->order_min, p->order_max, p->r2_min, p->enforce_passivity ? ", passive" : "",
               best.n, best.r2a, best.r2b);
    } else if (st == GW_OK && !accepted) {
        if (isfinite(bestscore))
            gwi_radfit_log(p, GW_ENOCONV,
                   "radfit: no order in %d..%d reaches R^2 >= %g for A and B; best order %zu "
                   "(R2_A = %.5f, R2_B = %.5f)",
                   p->order_min, p->order_max, p->r2_min, best.n, best.r2a, best.r2b);
        else
            gwi_radfit_log(p, GW_ENOCONV, "radfit: no stable passive fit at orders %d..%d",
                   p->order_min, p->order_max);
        st = GW_ENOCONV;
    }
    *best_out = best;
    *accepted_out = accepted;
    return st;
}

/* SISO identification, one stage per function: arguments -> band and bad
   points -> scales -> workspace -> order search -> model */
gw_status gwi_radfit_identify(const gw_hydro *hdata, const gw_radfit_params *p,
                              const gwi_rf_opts *o, gw_radfit **out, int *accepted_out)
{
    gwi_hydro_view dv;
    if (!hdata || !out)
        return GW_EINVAL;
    const int offdiag = o ? o->offdiag : 0;
    const int keep_best = o ? o->keep_best : 0;
    gw_radfit_params p_in;
    gw_status st = gwi_radfit_params_in(&p_in, p);
    p = &p_in;
    GWI_TRY(st);
    gwi_hydro_view_of(hdata, &dv);
    int known = 0;
    double ainf = 0.0;
    GWI_TRY(rf_args(&dv, p, &known, &ainf));
    size_t N = dv.n;
    size_t nmin = (size_t)(p->order_min < 2 ? 2 : p->order_min);
    size_t m = 0, dropped = 0;
    unsigned char *keep = calloc(N, 1);
    double *pts = malloc(sizeof(double) * (6 * N + 16));
    double *blk = NULL;
    lapack_int *jp = NULL;
    rf_work wk;
    order_fit best;
    int accepted = 0;
    gw_radfit *f = NULL;
    if (!keep || !pts)
        GWI_FAIL_GOTO(st, GW_ENOMEM);
    GWI_CHECK(st, rf_band(&dv, p, offdiag, known, nmin, o, keep, pts, &m, &dropped));
    memset(&wk, 0, sizeof(wk));
    wk.p = p;
    wk.m = m;
    wk.w = pts;
    wk.x = pts + m;
    wk.a = pts + 2 * m;
    wk.b = pts + 3 * m;
    wk.known = known;
    GWI_CHECK(st, rf_scale(&wk, &dv, keep, offdiag, ainf));
    GWI_CHECK(st, rf_alloc(&wk, &blk, &jp));
    gwi_radfit_log(p, GW_OK,
           "radfit: %zu points on [%.4g, %.4g] rad/s (%zu dropped), A_inf %s, scales w = %.4g rad/s, |K| = %.4g",
           m, wk.w[0], wk.w[m - 1], dropped, known ? "known" : "estimated", wk.ws, wk.ks);
    GWI_CHECK(st, rf_search(&wk, nmin, keep_best, &best, &accepted));
    GWI_CHECK(st, build_model(&wk, &best, &f));
    *out = f;
    if (accepted_out)
        *accepted_out = accepted;
done:
    free(blk);
    free(jp);
    free(pts);
    free(keep);
    return st;
}

