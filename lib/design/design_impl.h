/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Private header of the design optimiser, shared by its stages:
 *
 *   design_hull.c    the hull behind one table of operations (pitch-only,
 *                    six-DOF body), gwi_design_hull_of
 *   design_setup.c   the parameters (defaults, accepted layouts, checks) and
 *                    the problem precomputed from them (problem, sea_data)
 *   design_linear.c  the linear frequency-domain model of one sea state, the
 *                    constraints and the stability margin
 *   design_td.c      the time-domain model of every sea state (sweep or
 *                    gw_body_sim, shards, combine)
 *   design_opt.c     the optimiser glue (NLopt): outer search, a schedule's
 *                    inner solve, the time-domain refinement, gw_design_optimize
 *   design_out.c     a full design evaluated, the outputs, gw_design_evaluate
 *
 * Every function here is hidden (gwi_ prefix, the default visibility of the
 * library); docs/design.md gives the formulas.
 */
#ifndef GW_DESIGN_IMPL_H
#define GW_DESIGN_IMPL_H

#include <complex.h>
#include <stddef.h>

#include "common/error_private.h"
#include "common/gw_internal.h"
#include "design/design_internal.h"
#include <gyrowec/analysis.h>
#include <gyrowec/body_analysis.h>
#include <gyrowec/sweep.h>

/* the design's log line through the host tier's one formatter (a NULL log is silent) */
#define GWI_DLOG(p, st, ...) ((void)gwi_logf((p)->log, (p)->log_user, (st), __VA_ARGS__))

/* the number of rating constraints (precession, torque, power, motor power) */
#define NCON 4

/* ---- the problem, precomputed -------------------------------------------------- */
typedef struct sea_data {
    double hs, tp, p, wp, flux, bound;
    size_t n;
    double *w, *f;                /* component frequency [rad/s], |F| [N m] */
    double complex *zh0;          /* hull impedance without the gyro's inertia */
    gw_wave_component *comp;      /* time-domain wave */
    gw_wave wave;
    /* six-DOF hull: per component the excitation phasors (6) and K(jw) (6 x 6),
       and the time-domain wave */
    double complex *f6, *k36;
    gw_real *bom, *bamp, *bph;
    gw_body_wave bwave;
} sea_data;

struct problem;
struct sea_eval;

/* The hull behind the design (after CVODE's linear-solver interface, cvode_ls.c):
   the pitch-only hull (gw_hull_params, gw_sweep) and the six-DOF body
   (gw_body_params, gw_body_sim) each fill this table once (design_hull.c),
   and the stages call through pb->ops; p->body is tested in one place,
   gwi_design_hull_of. */
typedef struct gwi_design_hull_ops {
    const char *name; /* "hull" / "body": the params field, for the log */
    /* the hull or body struct itself (logged by the caller, naming the field) */
    gw_status (*check)(const gw_design_params *p);
    /* the inputs that go with it (excitation; units and RAO), logged here */
    gw_status (*check_inputs)(const gw_design_params *p);
    /* sea setup: sea state s's wave, per component |F| and what the model
       needs, d->bound and d->flux (d->hs, tp, wp, n, w, f set/allocated) */
    gw_status (*sea_setup)(const struct problem *pb, size_t s, struct sea_data *d);
    /* after every sea state (the body's bare-hull decay) */
    gw_status (*prepare)(struct problem *pb);
    /* impedance the (first) unit sees at w [N m s/rad], with the gyro g */
    gw_status (*impedance)(const struct problem *pb, const gw_gyro_params *g, double w, double *re, double *im);
    /* linear evaluation of sea state s (h: the momentum the rule uses) */
    void (*linear)(const struct problem *pb, size_t s, double j, double w, double h, double k, double c,
                   struct sea_eval *o);
    /* stability margin (<= 0: the design decays fast enough), max Re lambda */
    double (*margin)(const struct problem *pb, const gw_gyro_params *g, const gw_pto_params *pt, double *max_re);
    /* time-domain evaluation: one sea state on the calling thread, and every
       sea state (this process's shard on the threads, then the combine) */
    gw_status (*td_one)(const struct problem *pb, size_t s, double j, double w, double k, double c, double L,
                        struct sea_eval *o);
    gw_status (*eval_td)(struct problem *pb, double j, double w, const double *k, const double *c, double L,
                         size_t ngain, struct sea_eval *o);
} gwi_design_hull_ops;

typedef struct problem {
    const gw_design_params *p;    /* &pc */
    const gwi_design_hull_ops *ops; /* the hull's operations (gwi_design_hull_of(p)) */
    gw_design_params pc;          /* the caller's params (any accepted layout) */
    size_t ns;
    sea_data *sea;
    double ratio, igx, igy;
    double j_lo, j_hi, w_lo, w_hi;
    double k_lo, k_hi, c_lo, c_hi; /* c bounds; when c_scaled, bounds of c / H^2 */
    int c_scaled;
    int regular;
    double l_lo, l_hi;            /* precession limit setting range (NAN: none) */
    double l0;                    /* its start / evaluation value: precession_limit clamped to it */
    int free_l;                   /* the setting is a time-domain decision variable */
    size_t body_nmarg;            /* six-DOF: marginal eigenvalues of the bare hull */
    double body_dreq;             /* six-DOF: the decay rate the design must keep [1/s] */
    double bound;                 /* sum p_s (absorption bound of sea s) [W] */
    double flux;                  /* sum p_s flux_s */
    /* optimiser state */
    int stage;                    /* 1 linear, 2 time domain */
    int free_j, free_w, dim;      /* which variables are free */
    size_t nevals, budget, nevals_total_lin, nevals_td;
    gw_status fail;               /* first hard failure inside a callback */
    int nlopt_noted;              /* a recovered NLopt failure has been logged */
    /* best feasible point seen (deterministic: strict improvement only) */
    double best_f;
    double best_x[5];
    int have_best;
    gw_sweep_result *td;          /* time-domain results, ns */
} problem;

typedef struct sea_eval {
    double mean, net, prec, torque, ppeak, motor; /* [W] [W] [rad] [N m] [W] [W] */
    double resid;                                 /* energy residual of the run (0: linear) */
    int status;
} sea_eval;

/* design_hull.c: the two tables */
const gwi_design_hull_ops *gwi_design_hull_of(const gw_design_params *p);
/* design_setup.c */
int gwi_design_body_has_drag(const gw_design_params *p);
gw_status gwi_design_pitch_check_inputs(const gw_design_params *p);
gw_status gwi_design_body_check_inputs(const gw_design_params *p);
gw_status gwi_design_pitch_sea(const problem *pb, size_t s, sea_data *d);
gw_status gwi_design_body_sea(const problem *pb, size_t s, sea_data *d);
gw_status gwi_design_body_zeff(const problem *pb, const gw_gyro_params *g, double w, double *re, double *im);
gw_status gwi_design_body_decay(problem *pb);
int gwi_design_sea_eval_finite(const sea_eval *o);
void gwi_design_problem_free(problem *pb);
void gwi_design_body_units(const gw_design_params *p, const gw_gyro_params *g, const gw_pto_params *pto,
                       gw_unit_params *us);
gw_status gwi_design_problem_setup(const gw_design_params *src, problem *pb);
/* design_linear.c */
double gwi_design_net_sine(double a, double b, double eta);
double gwi_design_net_gauss(double m, double s, double eta);
void gwi_design_eval_linear(const problem *pb, size_t s, double j, double w, double k, double c, sea_eval *o);
void gwi_design_constraints(const problem *pb, const sea_eval *o, size_t n, double g[NCON]);
double gwi_design_stability_margin(const problem *pb, double j, double w, double k, double c, double *max_re);
void gwi_design_pitch_linear(const problem *pb, size_t s, double j, double w, double h, double k, double c,
                             sea_eval *o);
void gwi_design_body_linear(const problem *pb, size_t s, double j, double w, double h, double k, double c,
                            sea_eval *o);
double gwi_design_pitch_margin(const problem *pb, const gw_gyro_params *g, const gw_pto_params *pt, double *max_re);
double gwi_design_body_margin(const problem *pb, const gw_gyro_params *g, const gw_pto_params *pt, double *max_re);
/* design_td.c */
gw_status gwi_design_pitch_td_one(const problem *pb, size_t s, double j, double w, double k, double c, double L,
                                  sea_eval *o);
gw_status gwi_design_body_td_one(const problem *pb, size_t s, double j, double w, double k, double c, double L,
                                 sea_eval *o);
gw_status gwi_design_pitch_eval_td(problem *pb, double j, double w, const double *k, const double *c, double L,
                                   size_t ngain, sea_eval *o);
gw_status gwi_design_body_eval_td(problem *pb, double j, double w, const double *k, const double *c, double L,
                                  size_t ngain, sea_eval *o);
/* design_out.c */
gw_status gwi_design_eval(problem *pb, int stage, double j, double w, const double *k, const double *c,
                             double L, size_t ngain, sea_eval *o);
double gwi_design_total_net(const problem *pb, const sea_eval *o);
void gwi_design_write_outputs(problem *pb, int stage, double j, double w, const double *k, const double *c,
                          const double *ls, size_t ngain, const sea_eval *o, const sea_eval *lin,
                          double lin_opt, gw_design_result *out, gw_design_sea *seas, size_t evl, size_t evt);
gw_status gwi_design_check_outputs(const problem *pb, const gw_design_result *out, const gw_design_sea *seas,
                               size_t cap);

#endif
