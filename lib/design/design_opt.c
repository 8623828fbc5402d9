/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Design for a site: the optimiser glue (NLopt). The outer search over the
 * device (GN_DIRECT_L, then LN_BOBYQA / LN_COBYLA), a schedule's inner
 * solve per sea state, the time-domain refinement, gw_design_optimize.
 */
#include <complex.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#ifdef GW_HAVE_NLOPT
#include <nlopt.h>
#endif

#include "design/design_impl.h"
#include "analysis/body_lin.h"
#include "analysis/eqlin.h"
#include "pto/pto_internal.h"
#include "sweep/pool.h"
#include <lapacke.h>

#ifdef GW_HAVE_NLOPT
/* ---- the map from the unit box to the physical variables ------------------------------- */
typedef struct point {
    double j, w, k, c, L;
} point;

/* (k, c) from their unit-box coordinates x[0], x[1] for the device (j, w) */
static void gains_of(const problem *pb, double j, double w, const double *x, double *k, double *c)
{
    double cc = pb->c_lo + (pb->c_hi - pb->c_lo) * x[1];
    *k = pb->k_lo + (pb->k_hi - pb->k_lo) * x[0];
    *c = pb->c_scaled ? cc * (j * w) * (j * w) : cc;
}

/* the outer problem's point: [J?, speed?, k, c (one set), L? (stage 2, one set)] */
static point decode(const problem *pb, const double *x)
{
    point q;
    int i = 0;
    q.j = pb->free_j ? pb->j_lo * pow(pb->j_hi / pb->j_lo, x[i++]) : pb->j_lo;
    q.w = pb->free_w ? pb->w_lo + (pb->w_hi - pb->w_lo) * x[i++] : pb->w_lo;
    if (pb->p->pto_mode == GW_DESIGN_PTO_ONE) {
        gains_of(pb, q.j, q.w, &x[i], &q.k, &q.c);
        i += 2;
    } else {
        q.k = q.c = NAN;
    }
    q.L = pb->l0;
    if (pb->free_l && pb->stage == 2 && pb->p->pto_mode == GW_DESIGN_PTO_ONE)
        q.L = pb->l_lo + (pb->l_hi - pb->l_lo) * x[i++];
    return q;
}

/* a negative NLopt result other than a forced stop or the roundoff limit */
static int nlopt_failed(nlopt_result r)
{
    return r < 0 && r != NLOPT_ROUNDOFF_LIMITED && r != NLOPT_FORCED_STOP;
}

/* log a failed NLopt call of the named stage (on the caller's thread); GW_ENOMEM or GW_ENOCONV */
static gw_status nlopt_fail(const gw_design_params *p, const char *stage, size_t s, nlopt_result r)
{
    const gw_status st = r == NLOPT_OUT_OF_MEMORY ? GW_ENOMEM : GW_ENOCONV;
    if (s == SIZE_MAX)
        GWI_DLOG(p, st, "design: NLopt %s failed (%d, %s)", stage, (int)r, nlopt_result_to_string(r));
    else
        GWI_DLOG(p, st, "design: NLopt %s of sea state %zu failed (%d, %s)", stage, s, (int)r,
                 nlopt_result_to_string(r));
    return st;
}

/* ---- schedule: best (k, c) of one sea state for a given device (linear) ----------------- */
typedef struct inner_ctx {
    const problem *pb;
    size_t s;
    double j, w;
} inner_ctx;

static double inner_obj(unsigned n, const double *x, double *grad, void *data)
{
    const inner_ctx *ic = data;
    const problem *pb = ic->pb;
    sea_eval o;
    double g[NCON], pen = 0, mre, k, c;
    (void)n, (void)grad;
    gains_of(pb, ic->j, ic->w, x, &k, &c);
    gwi_design_eval_linear(pb, ic->s, ic->j, ic->w, k, c, &o);
    gwi_design_constraints(pb, &o, 1, g);
    for (int i = 0; i < NCON; ++i) pen += fmax(g[i], 0.0);
    pen += fmax(gwi_design_stability_margin(pb, ic->j, ic->w, k, c, &mre), 0.0);
    return -o.net / pb->sea[ic->s].bound + 10.0 * pen;
}

/* the inner problem with its constraints kept apart (for COBYLA): the
   objective alone, and one constraint function per rating and the stability
   margin, each <= 0 when met */
typedef struct inner_pctx {
    const inner_ctx *ic;
    double x[2], v, g[NCON + 1]; /* the last point evaluated (COBYLA asks objective and */
    int have;                    /* each constraint at the same point in turn) */
} inner_pctx;

typedef struct inner_con {
    inner_pctx *pc;
    int i; /* 0..NCON-1: a rating; NCON: the stability margin */
} inner_con;

static void inner_at(inner_pctx *pc, const double *x)
{
    const inner_ctx *ic = pc->ic;
    const problem *pb = ic->pb;
    sea_eval o;
    double k, c, mre;
    if (pc->have && pc->x[0] == x[0] && pc->x[1] == x[1]) return;
    gains_of(pb, ic->j, ic->w, x, &k, &c);
    gwi_design_eval_linear(pb, ic->s, ic->j, ic->w, k, c, &o);
    gwi_design_constraints(pb, &o, 1, pc->g);
    pc->g[NCON] = gwi_design_stability_margin(pb, ic->j, ic->w, k, c, &mre);
    pc->v = o.net / pb->sea[ic->s].bound;
    pc->x[0] = x[0], pc->x[1] = x[1], pc->have = 1;
}

static double inner_plain_obj(unsigned n, const double *x, double *grad, void *data)
{
    inner_pctx *pc = data;
    (void)n, (void)grad;
    inner_at(pc, x);
    return -pc->v;
}

static double inner_con_fn(unsigned n, const double *x, double *grad, void *data)
{
    const inner_con *cc = data;
    (void)n, (void)grad;
    inner_at(cc->pc, x);
    return isfinite(cc->pc->g[cc->i]) ? cc->pc->g[cc->i] : 1e30;
}

/* net of x when every constraint holds, else -INFINITY */
static double inner_feasible_net(inner_pctx *pc, const double *x)
{
    inner_at(pc, x);
    for (int i = 0; i <= NCON; ++i)
        if (!(pc->g[i] <= 0.0)) return -INFINITY;
    return isfinite(pc->v) ? pc->v : -INFINITY;
}

/* Polish on the constraint boundary: the penalised BOBYQA stops partway along
   a flat ridge where a rating is active (issue 27: Hs 1.25 m, Tp 3 s gave
   73.0 W of 74.2 W); COBYLA with the constraints themselves walks it. x is
   replaced only by a feasible point with a larger net. */
static nlopt_result inner_polish(const inner_ctx *ic, double *x)
{
    double lb[2] = {0, 0}, ub[2] = {1, 1}, y[2] = {x[0], x[1]}, f = 0, best;
    inner_pctx pc = {ic, {0, 0}, 0, {0}, 0};
    inner_con cc[NCON + 1];
    nlopt_opt o;
    best = inner_feasible_net(&pc, x);
    nlopt_result res;
    o = nlopt_create(NLOPT_LN_COBYLA, 2);
    if (!o) return NLOPT_OUT_OF_MEMORY;
    nlopt_set_lower_bounds(o, lb), nlopt_set_upper_bounds(o, ub);
    nlopt_set_min_objective(o, inner_plain_obj, &pc);
    for (int i = 0; i <= NCON; ++i) {
        cc[i].pc = &pc, cc[i].i = i;
        nlopt_add_inequality_constraint(o, inner_con_fn, &cc[i], 0.0);
    }
    nlopt_set_maxeval(o, 200);
    nlopt_set_xtol_rel(o, ic->pb->p->xtol_rel);
    nlopt_set_initial_step1(o, 0.05);
    res = nlopt_optimize(o, y, &f);
    if (res > 0) {
        double v = inner_feasible_net(&pc, y);
        if (v > best) x[0] = y[0], x[1] = y[1];
    }
    nlopt_destroy(o);
    return nlopt_failed(res) ? res : NLOPT_SUCCESS;
}

/* A failed NLopt call of the inner solve (the first sea state's that failed):
   kept by the workers, logged by the caller's thread (gw_log_fn's rule).
   hard: the DIRECT search failed (no start for the local steps). */
typedef struct inner_fail {
    size_t s; /* SIZE_MAX: none */
    nlopt_result res;
    const char *what;
    int hard;
} inner_fail;

static void inner_note(inner_fail *f, size_t s, nlopt_result res, const char *what, int hard)
{
    if (nlopt_failed(res) && s < f->s) f->s = s, f->res = res, f->what = what, f->hard = hard;
}

/* reentrant: reads pb only (the sea states run on threads); a failed NLopt
   call goes into *fl (the BOBYQA step and the polish fall back to the point
   before them, a failed DIRECT search is a failure of the design) */
static void inner_best(const problem *pb, size_t s, double j, double w, double *k, double *c, inner_fail *fl)
{
    inner_ctx ic = {pb, s, j, w};
    double x[2] = {0.5, 0.5}, f = 0, xg[2];
    double lb[2] = {0, 0}, ub[2] = {1, 1};
    nlopt_opt o = nlopt_create(NLOPT_GN_DIRECT_L, 2);
    if (o) {
        nlopt_set_lower_bounds(o, lb), nlopt_set_upper_bounds(o, ub);
        nlopt_set_min_objective(o, inner_obj, &ic);
        nlopt_set_maxeval(o, 150);
        inner_note(fl, s, nlopt_optimize(o, x, &f), "schedule inner search (GN_DIRECT_L)", 1);
        nlopt_destroy(o);
    } else {
        inner_note(fl, s, NLOPT_OUT_OF_MEMORY, "schedule inner search (GN_DIRECT_L)", 1);
    }
    xg[0] = x[0], xg[1] = x[1];
    o = nlopt_create(NLOPT_LN_BOBYQA, 2);
    if (o) {
        nlopt_set_lower_bounds(o, lb), nlopt_set_upper_bounds(o, ub);
        nlopt_set_min_objective(o, inner_obj, &ic);
        nlopt_set_maxeval(o, 200);
        nlopt_set_xtol_rel(o, pb->p->xtol_rel);
        double f2 = f;
        nlopt_result res = nlopt_optimize(o, x, &f2);
        if (res < 0 || !(f2 <= f)) x[0] = xg[0], x[1] = xg[1];
        else f = f2;
        nlopt_destroy(o);
        inner_note(fl, s, res, "schedule inner step (LN_BOBYQA; its start kept)", 0);
    }
    inner_note(fl, s, inner_polish(&ic, x), "schedule inner polish (LN_COBYLA; its start kept)", 0);
    gains_of(pb, j, w, x, k, c);
}

/* every sea state's inner problem for the device (j, w), on the work queue */
typedef struct inner_job {
    const problem *pb;
    double j, w, *ks, *cs;
    inner_fail *fail; /* per sea state */
} inner_job;

static gw_status inner_item(void *arg, size_t s)
{
    inner_job *ij = arg;
    ij->fail[s] = (inner_fail){SIZE_MAX, NLOPT_SUCCESS, NULL, 0};
    inner_best(ij->pb, s, ij->j, ij->w, &ij->ks[s], &ij->cs[s], &ij->fail[s]);
    return GW_OK;
}

/* every sea state's inner problem; the first (lowest) sea state's failed NLopt call in *fl */
static void inner_all(const problem *pb, double j, double w, double *ks, double *cs, inner_fail *fl)
{
    inner_job ij = {pb, j, w, ks, cs, malloc(pb->ns * sizeof(inner_fail))};
    *fl = (inner_fail){SIZE_MAX, NLOPT_SUCCESS, NULL, 0};
    if (!ij.fail) { /* no room for the records: in order on this thread */
        for (size_t s = 0; s < pb->ns; ++s) inner_best(pb, s, j, w, &ks[s], &cs[s], fl);
        return;
    }
    (void)gwi_pool_for(pb->p->threads, pb->ns, inner_item, NULL, &ij);
    for (size_t s = 0; s < pb->ns; ++s) inner_note(fl, ij.fail[s].s, ij.fail[s].res, ij.fail[s].what, ij.fail[s].hard);
    free(ij.fail);
}
#endif

#ifndef GW_HAVE_NLOPT
gw_status gw_design_optimize(const gw_design_params *p, gw_design_result *out, gw_design_sea *seas,
                             size_t cap)
{
    (void)out, (void)seas, (void)cap;
    if (p && p->log) p->log(p->log_user, GW_EUNSUP, "design: gyrowec was built without NLopt");
    return GW_EUNSUP;
}
#else
/* ---- the outer optimisation ------------------------------------------------------------- */
typedef struct outer_ctx {
    problem *pb;
    sea_eval *o;
    double *ks, *cs;   /* schedule gains of the current evaluation */
    double *best_ks, *best_cs;
    double cons[NCON + 1];
    double last_x[5];
    sea_eval *best_o;  /* the sea states of the best feasible point */
    int last_valid;
} outer_ctx;

/* evaluates x: fills ctx->o, ctx->cons, returns the net power (or -inf) */
static double outer_eval(outer_ctx *cx, const double *x)
{
    problem *pb = cx->pb;
    point q = decode(pb, x);
    size_t ngain = 1;
    double mre, net;
    gw_status st;
    int d = pb->dim;
    if (cx->last_valid && memcmp(cx->last_x, x, (size_t)d * sizeof *x) == 0) return gwi_design_total_net(pb, cx->o);
    if (pb->p->pto_mode == GW_DESIGN_PTO_SCHEDULE) {
        inner_fail fl;
        ngain = pb->ns;
        inner_all(pb, q.j, q.w, cx->ks, cx->cs, &fl);
        if (fl.s != SIZE_MAX && (fl.hard || fl.res == NLOPT_OUT_OF_MEMORY)) {
            if (pb->fail == GW_OK) pb->fail = nlopt_fail(pb->p, fl.what, fl.s, fl.res);
            for (int i = 0; i <= NCON; ++i) cx->cons[i] = INFINITY;
            cx->last_valid = 0;
            return -INFINITY;
        }
        if (fl.s != SIZE_MAX && !pb->nlopt_noted) { /* logged once per optimisation */
            pb->nlopt_noted = 1;
            (void)nlopt_fail(pb->p, fl.what, fl.s, fl.res);
        }
        cx->cons[NCON] = -1.0;
        for (size_t s = 0; s < pb->ns; ++s)
            cx->cons[NCON] = fmax(cx->cons[NCON], gwi_design_stability_margin(pb, q.j, q.w, cx->ks[s], cx->cs[s], &mre));
    } else {
        cx->ks[0] = q.k, cx->cs[0] = q.c;
        cx->cons[NCON] = gwi_design_stability_margin(pb, q.j, q.w, q.k, q.c, &mre);
    }
    st = gwi_design_eval(pb, pb->stage, q.j, q.w, cx->ks, cx->cs, q.L, ngain, cx->o);
    if (st != GW_OK) {
        if (pb->fail == GW_OK) pb->fail = st;
        for (int i = 0; i <= NCON; ++i) cx->cons[i] = INFINITY;
        cx->last_valid = 0;
        return -INFINITY;
    }
    gwi_design_constraints(pb, cx->o, pb->ns, cx->cons);
    net = gwi_design_total_net(pb, cx->o);
    if (!isfinite(net)) {
        for (int i = 0; i <= NCON; ++i) cx->cons[i] = INFINITY;
        net = -INFINITY;
    }
    memcpy(cx->last_x, x, (size_t)d * sizeof *x);
    cx->last_valid = 1;
    ++pb->nevals;
    if (pb->stage == 2) ++pb->nevals_td;
    else ++pb->nevals_total_lin;
    if (pb->p->progress) pb->p->progress(pb->p->progress_user, pb->stage, pb->nevals, pb->budget);
    /* keep the best feasible point (strictly better only: deterministic) */
    {
        int feas = 1;
        for (int i = 0; i <= NCON; ++i)
            if (!(cx->cons[i] <= 0.0)) feas = 0;
        if (feas && (!pb->have_best || net > pb->best_f)) {
            pb->best_f = net;
            pb->have_best = 1;
            memcpy(pb->best_x, x, (size_t)d * sizeof *x);
            memcpy(cx->best_ks, cx->ks, ngain * sizeof *cx->ks);
            memcpy(cx->best_cs, cx->cs, ngain * sizeof *cx->cs);
            memcpy(cx->best_o, cx->o, pb->ns * sizeof *cx->o);
        }
    }
    return net;
}

static double obj_penalised(unsigned n, const double *x, double *grad, void *data)
{
    outer_ctx *cx = data;
    double net = outer_eval(cx, x), pen = 0;
    (void)n, (void)grad;
    if (!isfinite(net)) return 1e3;
    for (int i = 0; i <= NCON; ++i) pen += fmax(cx->cons[i], 0.0);
    return -net / cx->pb->bound + 10.0 * pen;
}

static double obj_plain(unsigned n, const double *x, double *grad, void *data)
{
    outer_ctx *cx = data;
    double net = outer_eval(cx, x);
    (void)n, (void)grad;
    return isfinite(net) ? -net / cx->pb->bound : 1e3;
}

typedef struct con_ctx {
    outer_ctx *cx;
    int i;
} con_ctx;

static double con_fn(unsigned n, const double *x, double *grad, void *data)
{
    con_ctx *cc = data;
    (void)n, (void)grad;
    (void)outer_eval(cc->cx, x);
    return fmin(cc->cx->cons[cc->i], 1e3);
}

static int any_constraint(const problem *pb)
{
    const gw_design_params *p = pb->p;
    return !isinf(p->precession_limit) || !isinf(p->torque_max) || !isinf(p->power_max) ||
           !isinf(p->motor_power_max);
}

static gw_status local_stage(outer_ctx *cx, double *x, unsigned budget, double step, int plain_ok)
{
    problem *pb = cx->pb;
    const unsigned d = (unsigned)pb->dim;
    double lb[5] = {0, 0, 0, 0, 0}, ub[5] = {1, 1, 1, 1, 1}, f = 0, dx[5];
    con_ctx cc[NCON + 1];
    int constrained = any_constraint(pb) || pb->stage == 2;
    nlopt_opt o = nlopt_create(constrained || !plain_ok ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA, d);
    if (!o) return GW_ENOMEM;
    nlopt_set_lower_bounds(o, lb);
    nlopt_set_upper_bounds(o, ub);
    if (constrained || !plain_ok) {
        nlopt_set_min_objective(o, obj_plain, cx);
        for (int i = 0; i <= NCON; ++i) {
            cc[i].cx = cx, cc[i].i = i;
            nlopt_add_inequality_constraint(o, con_fn, &cc[i], 1e-9);
        }
    } else {
        nlopt_set_min_objective(o, obj_penalised, cx);
    }
    nlopt_set_maxeval(o, (int)budget);
    nlopt_set_xtol_rel(o, pb->p->xtol_rel);
    nlopt_set_xtol_abs1(o, pb->p->xtol_rel);
    for (unsigned i = 0; i < d; ++i) dx[i] = step;
    nlopt_set_initial_step(o, dx);
    for (unsigned i = 0; i < d; ++i) x[i] = fmin(fmax(x[i], 0.0), 1.0);
    nlopt_result res = nlopt_optimize(o, x, &f);
    nlopt_destroy(o);
    if (pb->fail != GW_OK) return pb->fail;
    if (res < 0 && res != NLOPT_ROUNDOFF_LIMITED && res != NLOPT_FORCED_STOP) {
        GWI_DLOG(pb->p, GW_ENOCONV, "design: NLopt local stage failed (%d)", (int)res);
        return GW_ENOCONV;
    }
    return GW_OK;
}

/* ---- schedule: each sea state's (k, c[, L]) in the time domain ------------------------ */
/* One sea state's result, written by the process that owns it (zero
   elsewhere: the shards combine by OR). */
typedef struct sched_rec {
    double k, c, L;
    sea_eval o;
    size_t evals;
    int feasible;
    gw_status fail;
    int nlopt_res; /* a failed NLopt result of its refinement (0: none) */
} sched_rec;

typedef struct sched_pool {
    const problem *pb;
    double j, w;
    const double *k0, *c0; /* the stage-1 schedule */
    sched_rec *rec;
    size_t mine;           /* this process's sea states */
} sched_pool;

typedef struct sea_ctx {
    const problem *pb;
    size_t s;
    double j, w;
    unsigned dim;
    double cons[NCON + 1];
    sea_eval o;
    double last_x[3];
    int last_valid;
    sched_rec best;
    double best_f;
    size_t evals;
    gw_status fail;
    int nlopt_res;
} sea_ctx;

static point sea_decode(const sea_ctx *sc, const double *x)
{
    const problem *pb = sc->pb;
    point q;
    q.j = sc->j, q.w = sc->w;
    gains_of(pb, q.j, q.w, x, &q.k, &q.c);
    q.L = sc->dim == 3 ? pb->l_lo + (pb->l_hi - pb->l_lo) * x[2] : pb->l0;
    return q;
}

static double sea_eval_x(sea_ctx *sc, const double *x)
{
    const problem *pb = sc->pb;
    point q = sea_decode(sc, x);
    double mre;
    gw_status st;
    if (sc->last_valid && memcmp(sc->last_x, x, sc->dim * sizeof *x) == 0) return sc->o.net;
    st = pb->ops->td_one(pb, sc->s, q.j, q.w, q.k, q.c, q.L, &sc->o);
    ++sc->evals;
    memcpy(sc->last_x, x, sc->dim * sizeof *x);
    sc->last_valid = 1;
    if (st != GW_OK) {
        if (sc->fail == GW_OK) sc->fail = st;
        for (int i = 0; i <= NCON; ++i) sc->cons[i] = INFINITY;
        sc->o.net = -INFINITY;
        return -INFINITY;
    }
    gwi_design_constraints(pb, &sc->o, 1, sc->cons);
    sc->cons[NCON] = gwi_design_stability_margin(pb, q.j, q.w, q.k, q.c, &mre);
    if (!isfinite(sc->o.net)) {
        for (int i = 0; i <= NCON; ++i) sc->cons[i] = INFINITY;
        sc->o.net = -INFINITY;
    }
    {
        int feas = 1;
        for (int i = 0; i <= NCON; ++i)
            if (!(sc->cons[i] <= 0.0)) feas = 0;
        if (feas && (!sc->best.feasible || sc->o.net > sc->best_f)) {
            sc->best_f = sc->o.net;
            sc->best.feasible = 1;
            sc->best.k = q.k, sc->best.c = q.c, sc->best.L = q.L;
            sc->best.o = sc->o;
        }
    }
    return sc->o.net;
}

static double sea_obj(unsigned n, const double *x, double *grad, void *data)
{
    sea_ctx *sc = data;
    double net = sea_eval_x(sc, x);
    (void)n, (void)grad;
    return isfinite(net) ? -net / fmax(sc->pb->sea[sc->s].bound, 1e-300) : 1e3;
}

typedef struct sea_con {
    sea_ctx *sc;
    int i;
} sea_con;

static double sea_con_fn(unsigned n, const double *x, double *grad, void *data)
{
    sea_con *cc = data;
    (void)n, (void)grad;
    (void)sea_eval_x(cc->sc, x);
    return fmin(cc->sc->cons[cc->i], 1e3);
}

/* COBYLA on one sea state from the stage-1 gains (the setting at its top) */
static void sched_refine_one(sched_pool *sp, size_t s, sched_rec *rec)
{
    const problem *pb = sp->pb;
    sea_ctx sc;
    sea_con cc[NCON + 1];
    double x[3], lb[3] = {0, 0, 0}, ub[3] = {1, 1, 1}, dx[3] = {0.02, 0.02, 0.02}, f = 0;
    memset(&sc, 0, sizeof sc);
    sc.pb = pb, sc.s = s, sc.j = sp->j, sc.w = sp->w;
    const double h2 = (sp->j * sp->w) * (sp->j * sp->w);
    sc.dim = pb->free_l ? 3u : 2u;
    x[0] = pb->k_hi > pb->k_lo ? (sp->k0[s] - pb->k_lo) / (pb->k_hi - pb->k_lo) : 0.0;
    x[1] = pb->c_hi > pb->c_lo
               ? ((pb->c_scaled ? sp->c0[s] / h2 : sp->c0[s]) - pb->c_lo) / (pb->c_hi - pb->c_lo)
               : 0.0;
    x[2] = pb->free_l ? (pb->l0 - pb->l_lo) / (pb->l_hi - pb->l_lo) : 0.0;
    for (int i = 0; i < 3; ++i) x[i] = fmin(fmax(x[i], 0.0), 1.0);
    (void)sea_eval_x(&sc, x); /* the start point */
    if (sc.fail == GW_OK && pb->p->refine_evals > 1) {
        nlopt_opt o = nlopt_create(NLOPT_LN_COBYLA, sc.dim);
        if (!o) {
            sc.fail = GW_ENOMEM;
        } else {
            nlopt_set_lower_bounds(o, lb);
            nlopt_set_upper_bounds(o, ub);
            nlopt_set_min_objective(o, sea_obj, &sc);
            for (int i = 0; i <= NCON; ++i) {
                cc[i].sc = &sc, cc[i].i = i;
                nlopt_add_inequality_constraint(o, sea_con_fn, &cc[i], 1e-9);
            }
            nlopt_set_maxeval(o, (int)pb->p->refine_evals - 1);
            nlopt_set_xtol_rel(o, pb->p->xtol_rel);
            nlopt_set_xtol_abs1(o, pb->p->xtol_rel);
            nlopt_set_initial_step(o, dx);
            nlopt_result res = nlopt_optimize(o, x, &f);
            nlopt_destroy(o);
            if (sc.fail == GW_OK && nlopt_failed(res)) {
                sc.fail = res == NLOPT_OUT_OF_MEMORY ? GW_ENOMEM : GW_ENOCONV;
                sc.nlopt_res = (int)res;
            }
        }
    }
    *rec = sc.best;
    rec->evals = sc.evals;
    rec->fail = sc.fail;
    rec->nlopt_res = sc.nlopt_res;
}

/* item k of this process's shard: sea state shard_index + k shard_count (its
   failure is in its record) */
static gw_status sched_item(void *arg, size_t k)
{
    sched_pool *sp = arg;
    const gw_design_params *p = sp->pb->p;
    const size_t s = p->shard_index + k * p->shard_count;
    sched_refine_one(sp, s, &sp->rec[s]);
    return GW_OK;
}

static void sched_done(void *arg, size_t k, gw_status st, size_t ndone)
{
    const sched_pool *sp = arg;
    const gw_design_params *p = sp->pb->p;
    (void)k, (void)st;
    if (p->progress) p->progress(p->progress_user, 2, ndone, sp->mine);
}

/* Stage 2 of a schedule: rec[s] for every sea state (this process computes
   its shard on p->threads threads; the combine gives every process all). */
static gw_status sched_refine(problem *pb, double j, double w, const double *k0, const double *c0,
                              sched_rec *rec)
{
    const gw_design_params *p = pb->p;
    gw_status st = GW_OK;
    memset(rec, 0, pb->ns * sizeof *rec);
    sched_pool sp = {pb, j, w, k0, c0, rec, gwi_shard_items(pb->ns, p->shard_index, p->shard_count)};
    (void)gwi_pool_for(p->threads, sp.mine, sched_item, sched_done, &sp);
    if (p->shard_count > 1) {
        GWI_TRY(p->combine(p->combine_user, rec, pb->ns * sizeof *rec));
        for (size_t s = 0; s < pb->ns; ++s)
            if (rec[s].fail == GW_OK && rec[s].feasible && (!isfinite(rec[s].k) || !isfinite(rec[s].c) || !isfinite(rec[s].L) ||
                                         !gwi_design_sea_eval_finite(&rec[s].o))) {
                GWI_DLOG(p, GW_ENONFINITE, "design: combine: sea state %zu comes back with a non-finite "
                     "schedule or result", s);
                return GW_ENONFINITE;
            }
    }
    for (size_t s = 0; s < pb->ns; ++s)
        if (rec[s].fail != GW_OK && st == GW_OK) {
            st = rec[s].fail;
            if (rec[s].nlopt_res < 0)
                (void)nlopt_fail(p, "time-domain refinement (LN_COBYLA)", s, (nlopt_result)rec[s].nlopt_res);
        }
    return st;
}

/* the optimiser's work arrays: the sea states of the current and the best
   point, the linear stage's sea states, the schedule gains and settings */
static gw_status opt_alloc(const problem *pb, outer_ctx *cx, size_t ngain, sea_eval **lin, double **ls)
{
    cx->o = calloc(pb->ns, sizeof *cx->o);
    cx->best_o = calloc(pb->ns, sizeof *cx->best_o);
    *lin = calloc(pb->ns, sizeof **lin);
    *ls = malloc(ngain * sizeof **ls);
    cx->ks = calloc(ngain, sizeof *cx->ks), cx->cs = calloc(ngain, sizeof *cx->cs);
    cx->best_ks = calloc(ngain, sizeof *cx->ks), cx->best_cs = calloc(ngain, sizeof *cx->cs);
    if (!cx->o || !cx->best_o || !*lin || !*ls || !cx->ks || !cx->cs || !cx->best_ks || !cx->best_cs)
        return GW_ENOMEM;
    for (size_t i = 0; i < ngain; ++i) (*ls)[i] = pb->l0;
    return GW_OK;
}

/* stage 1 on the linear model: the global search (GN_DIRECT_L) from x, then
   the local polish; GW_ENOFEASIBLE when no feasible point was seen */
static gw_status opt_linear(problem *pb, outer_ctx *cx, double *x)
{
    const gw_design_params *p = pb->p;
    gw_status st = GW_OK;
    if (pb->dim == 0) {
        /* schedule with a fixed device: one evaluation */
        (void)outer_eval(cx, x);
        st = pb->fail;
    } else {
        if (p->global_evals > 0) {
            double lb[5] = {0, 0, 0, 0, 0}, ub[5] = {1, 1, 1, 1, 1}, f = 0;
            nlopt_opt o = nlopt_create(NLOPT_GN_DIRECT_L, (unsigned)pb->dim);
            if (!o) st = GW_ENOMEM;
            else {
                nlopt_set_lower_bounds(o, lb);
                nlopt_set_upper_bounds(o, ub);
                nlopt_set_min_objective(o, obj_penalised, cx);
                nlopt_set_maxeval(o, (int)p->global_evals);
                nlopt_result res = nlopt_optimize(o, x, &f);
                nlopt_destroy(o);
                st = pb->fail;
                if (st == GW_OK && nlopt_failed(res))
                    st = nlopt_fail(p, "global search (GN_DIRECT_L)", SIZE_MAX, res);
            }
            if (st == GW_OK && pb->have_best) memcpy(x, pb->best_x, 5 * sizeof *x);
        }
        if (st == GW_OK && p->local_evals > 0) st = local_stage(cx, x, p->local_evals, 0.05, 1);
    }
    if (st == GW_OK && !pb->have_best) {
        GWI_DLOG(p, GW_ENOFEASIBLE, "design: infeasible: no stable design within the bounds meets the constraints "
                 "(%zu linear evaluations)", pb->nevals_total_lin);
        st = GW_ENOFEASIBLE;
    }
    return st;
}

/* the linear optimum: its unit-box point lin_x, its design *q, its sea states lin and net *lin_opt */
static gw_status opt_linear_result(problem *pb, outer_ctx *cx, size_t ngain, double *lin_x, point *q,
                                   sea_eval *lin, double *lin_opt)
{
    const gw_design_params *p = pb->p;
    gw_status st;
    memcpy(lin_x, pb->best_x, 5 * sizeof *lin_x);
    *q = decode(pb, lin_x);
    if (p->pto_mode == GW_DESIGN_PTO_ONE) cx->best_ks[0] = q->k, cx->best_cs[0] = q->c;
    memcpy(cx->ks, cx->best_ks, ngain * sizeof *cx->ks);
    memcpy(cx->cs, cx->best_cs, ngain * sizeof *cx->cs);
    st = gwi_design_eval(pb, 1, q->j, q->w, cx->ks, cx->cs, q->L, ngain, lin);
    *lin_opt = gwi_design_total_net(pb, lin);
    GWI_DLOG(p, GW_OK, "design: linear optimum %.6g W (J %g kg m^2, speed %g rad/s) after %zu evaluations",
             *lin_opt, q->j, q->w, pb->nevals_total_lin);
    return st;
}

/* stage 2 of one PTO set: time-domain refinement from the linear optimum
   lin_x (the setting, when free, starts at l0), then the outputs */
static gw_status opt_refine_one(problem *pb, outer_ctx *cx, const double *lin_x, double *ls, double lin_opt,
                                gw_design_result *out, gw_design_sea *seas)
{
    const gw_design_params *p = pb->p;
    double x[5];
    point q;
    gw_status st;
    pb->stage = 2;
    pb->have_best = 0;
    pb->nevals = 0;
    pb->budget = p->refine_evals;
    pb->dim += pb->free_l;
    cx->last_valid = 0;
    memcpy(x, lin_x, sizeof x);
    if (pb->free_l) x[pb->dim - 1] = (pb->l0 - pb->l_lo) / (pb->l_hi - pb->l_lo);
    (void)outer_eval(cx, x); /* the start point */
    st = pb->fail;
    if (st == GW_OK && p->refine_evals > 1) st = local_stage(cx, x, p->refine_evals - 1, 0.02, 0);
    if (st == GW_OK && !pb->have_best) {
        GWI_DLOG(p, GW_ENOFEASIBLE, "design: infeasible in the time domain: no evaluated design met every "
                 "constraint (%zu runs of all sea states)", pb->nevals_td);
        st = GW_ENOFEASIBLE;
    }
    if (st == GW_OK) {
        sea_eval *lin2 = calloc(pb->ns, sizeof *lin2);
        q = decode(pb, pb->best_x);
        cx->best_ks[0] = q.k, cx->best_cs[0] = q.c, ls[0] = q.L;
        if (!lin2) st = GW_ENOMEM;
        else {
            /* the best point's sea states were kept: no re-run */
            (void)gwi_design_eval(pb, 1, q.j, q.w, cx->best_ks, cx->best_cs, q.L, 1, lin2);
            gwi_design_write_outputs(pb, 2, q.j, q.w, cx->best_ks, cx->best_cs, ls, 1, cx->best_o, lin2, lin_opt,
                                     out, seas, pb->nevals_total_lin, pb->nevals_td);
            free(lin2);
        }
    }
    return st;
}

/* stage 2 of a schedule: each sea state's gains at the stage-1 device q, then the outputs */
static gw_status opt_refine_schedule(problem *pb, outer_ctx *cx, point q, size_t ngain, double *ls,
                                     double lin_opt, gw_design_result *out, gw_design_sea *seas)
{
    const gw_design_params *p = pb->p;
    gw_status st;
    sched_rec *rec = calloc(pb->ns, sizeof *rec);
    sea_eval *lin2 = calloc(pb->ns, sizeof *lin2);
    size_t evt = 0, bad = pb->ns;
    pb->stage = 2;
    if (!rec || !lin2) st = GW_ENOMEM;
    else st = sched_refine(pb, q.j, q.w, cx->best_ks, cx->best_cs, rec);
    if (st == GW_OK) {
        for (size_t s = 0; s < pb->ns; ++s) {
            evt += rec[s].evals;
            if (!rec[s].feasible && bad == pb->ns) bad = s;
            cx->best_ks[s] = rec[s].k, cx->best_cs[s] = rec[s].c, ls[s] = rec[s].L;
            cx->o[s] = rec[s].o;
        }
        if (bad < pb->ns) {
            GWI_DLOG(p, GW_ENOFEASIBLE, "design: infeasible in the time domain: no evaluated gains of sea state "
                     "%zu (Hs %g m, Tp %g s) met every constraint (%zu runs)", bad, pb->sea[bad].hs,
                     pb->sea[bad].tp, rec[bad].evals);
            st = GW_ENOFEASIBLE;
        }
    }
    if (st == GW_OK) {
        (void)gwi_design_eval(pb, 1, q.j, q.w, cx->best_ks, cx->best_cs, pb->l0, ngain, lin2);
        gwi_design_write_outputs(pb, 2, q.j, q.w, cx->best_ks, cx->best_cs, ls, ngain, cx->o, lin2, lin_opt, out,
                                 seas, pb->nevals_total_lin, evt);
    }
    free(rec), free(lin2);
    return st;
}

gw_status gw_design_optimize(const gw_design_params *p, gw_design_result *out, gw_design_sea *seas,
                             size_t cap)
{
    problem pb;
    outer_ctx cx;
    gw_status st;
    double x[5] = {0.5, 0.5, 0.5, 0.5, 0.5}, lin_opt = 0, lin_x[5];
    size_t ngain;
    sea_eval *lin = NULL;
    double *ls = NULL;
    point q = {0, 0, 0, 0, NAN};
    GWI_TRY(gwi_design_problem_setup(p, &pb));
    p = pb.p; /* the copy (any accepted layout) */
    st = gwi_design_check_outputs(&pb, out, seas, cap);
    if (st != GW_OK) {
        gwi_design_problem_free(&pb);
        return st;
    }
    ngain = p->pto_mode == GW_DESIGN_PTO_SCHEDULE ? pb.ns : 1;
    memset(&cx, 0, sizeof cx);
    cx.pb = &pb;
    st = opt_alloc(&pb, &cx, ngain, &lin, &ls);
    pb.free_j = pb.j_hi > pb.j_lo;
    pb.free_w = pb.w_hi > pb.w_lo;
    pb.dim = pb.free_j + pb.free_w + (p->pto_mode == GW_DESIGN_PTO_ONE ? 2 : 0);
    pb.stage = 1;
    pb.budget = (size_t)p->global_evals + p->local_evals;
    if (st == GW_OK) st = opt_linear(&pb, &cx, x);
    if (st == GW_OK) st = opt_linear_result(&pb, &cx, ngain, lin_x, &q, lin, &lin_opt);
    if (st == GW_OK && p->refine && p->pto_mode == GW_DESIGN_PTO_ONE)
        st = opt_refine_one(&pb, &cx, lin_x, ls, lin_opt, out, seas);
    else if (st == GW_OK && p->refine)
        st = opt_refine_schedule(&pb, &cx, q, ngain, ls, lin_opt, out, seas);
    else if (st == GW_OK)
        gwi_design_write_outputs(&pb, 1, q.j, q.w, cx.best_ks, cx.best_cs, ls, ngain, lin, lin, lin_opt, out,
                                 seas, pb.nevals_total_lin, 0);
    free(cx.o), free(cx.best_o), free(lin), free(ls), free(cx.ks), free(cx.cs), free(cx.best_ks),
        free(cx.best_cs);
    gwi_design_problem_free(&pb);
    return st;
}
#endif
