/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Design for a site: the flywheel (J, spin speed) and the PTO gains that
 * maximise the annual mean net electrical power over a scatter diagram
 * within the ratings, by a deterministic global search (NLopt GN_DIRECT_L)
 * and a local polish (LN_BOBYQA / LN_COBYLA) on the linear frequency-domain
 * model, then an optional local refinement (LN_COBYLA) on the time-domain
 * model through gw_sweep_run_law (one sweep of every sea state per
 * evaluation for one PTO set; one COBYLA per sea state, on threads, for a
 * schedule). Only asymptotically stable gains
 * (gw_linear_stability) are accepted. docs/design.md gives every formula:
 * the Gaussian-product estimate of the generator's reactive losses, the
 * peak estimates of the linear stage and the automatic bounds.
 */
#include <complex.h>
#include <math.h>
#include <pthread.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <stdio.h>

#ifdef GW_HAVE_NLOPT
#include <nlopt.h>
#endif

#include "common/gw_internal.h"
#include "design/design_internal.h"
#include "analysis/body_lin.h"
#include "analysis/eqlin.h"
#include "pto/pto_internal.h"
#include "sweep/pool.h"
#include <gyrowec/body_analysis.h>
#include <lapacke.h>
#include <gyrowec/analysis.h>
#include <gyrowec/sweep.h>

#define GWI_PI 3.14159265358979323846
#define GWI_RHO 1025.0
#define GWI_G 9.81
#define GWI_HOURS_PER_YEAR 8766.0
#define GWI_ACTIVE_TOL 1e-3
#define GWI_RESID_NOTE 1e-4 /* energy residual above which the log says the runs are inexact */

static void dlog(const gw_design_params *p, gw_status st, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static void dlog(const gw_design_params *p, gw_status st, const char *fmt, ...)
{
    char buf[512];
    va_list ap;
    if (!p->log) return;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    p->log(p->log_user, st, buf);
}

static gw_status params_defaults(gw_design_params *p)
{
    if (!p) return GW_EINVAL;
    memset(p, 0, sizeof *p);
    p->struct_size = sizeof *p;
    p->sea_kind = GW_DESIGN_SEA_SPECTRUM;
    p->spectrum = GW_SPECTRUM_JONSWAP;
    p->gamma = 3.3;
    p->components = 64;
    p->band_low = 0.5;
    p->band_high = 3.0;
    p->seed = 1;
    p->inertia_min = p->inertia_max = NAN;
    p->speed_min = p->speed_max = NAN;
    p->transverse_ratio = NAN;
    p->pto_mode = GW_DESIGN_PTO_ONE;
    p->stiffness_min = p->stiffness_max = NAN;
    p->damping_min = p->damping_max = NAN;
    p->precession_limit = INFINITY;
    p->torque_max = INFINITY;
    p->power_max = INFINITY;
    p->motor_power_max = INFINITY;
    p->generator_efficiency = 1.0;
    p->motor_efficiency = 1.0;
    p->peak_factor = 3.5;
    p->min_decay_rate = 0.05;
    p->global_evals = 600;
    p->local_evals = 400;
    p->xtol_rel = 1e-10;
    p->refine = 0;
    p->refine_evals = 40;
    p->dt = 0.01;
    p->duration = 200.0;
    p->window = 150.0;
    p->threads = 0;
    p->shard_index = 0;
    p->shard_count = 1;
    p->setting_min = p->setting_max = NAN;
    p->limit_onset = 0.7;
    p->limit_gain = 50.0;
    p->power_saturates = 0;
    p->body = NULL;
    p->n_units = 1;
    p->mounts = NULL;
    p->rao_n = 0;
    p->rao_omega = p->rao_re = p->rao_im = NULL;
    p->quadratic_damping = 0.0;
    for (int i = 0; i < 6; ++i) p->body_quadratic_damping[i] = 0.0;
    return GW_OK;
}

/* The first v0.2.0 layout ended with progress_user; setting_min (a double)
   starts where its sizeof ended. */
#define GWI_DESIGN_OLD_END (offsetof(gw_design_params, progress_user) + sizeof(void *))
#define GWI_DESIGN_OLD_SIZE offsetof(gw_design_params, setting_min)
_Static_assert(GWI_DESIGN_OLD_SIZE ==
                   (GWI_DESIGN_OLD_END + _Alignof(gw_design_params) - 1) / _Alignof(gw_design_params) *
                       _Alignof(gw_design_params),
               "the first v0.2.0 gw_design_params layout is a prefix of this one");

/* The v0.2 layout ended with rao_im; quadratic_damping starts where its sizeof ended. */
#define GWI_DESIGN_V02_END_ (offsetof(gw_design_params, rao_im) + sizeof(const double *))

gw_status gw_design_params_init_sized(gw_design_params *p, size_t size)
{
    gw_design_params d;
    size_t end;
    if (!p) return GW_EINVAL;
    if (size == sizeof d) end = sizeof d;
    else if (size == offsetof(gw_design_params, quadratic_damping)) end = GWI_DESIGN_V02_END_;
    else if (size == offsetof(gw_design_params, setting_min))
        end = offsetof(gw_design_params, progress_user) + sizeof(void *);
    else return GW_EINVAL;
    (void)params_defaults(&d);
    d.struct_size = size;
    memcpy(p, &d, end); /* the fields of that layout only (not its tail padding) */
    return GW_OK;
}

/* the v0.2 symbol: a program built against v0.2 headers calls it with a v0.2-sized struct */
gw_status(gw_design_params_init)(gw_design_params *p)
{
    return gw_design_params_init_sized(p, offsetof(gw_design_params, quadratic_damping));
}

#define GWI_DESIGN_V02_END (offsetof(gw_design_params, rao_im) + sizeof(const double *))
#define GWI_DESIGN_V02_SIZE offsetof(gw_design_params, quadratic_damping)
_Static_assert(GWI_DESIGN_V02_SIZE ==
                   (GWI_DESIGN_V02_END + _Alignof(gw_design_params) - 1) / _Alignof(gw_design_params) *
                       _Alignof(gw_design_params),
               "the v0.2 gw_design_params layout is a prefix of this one");

/* the caller's params of any accepted layout over the defaults in dst */
static gw_status design_params_in(gw_design_params *dst, const gw_design_params *src)
{
    size_t n;
    memcpy(&n, src, sizeof n);
    if (n == GWI_DESIGN_V02_SIZE) {
        memcpy((unsigned char *)dst + sizeof(size_t), (const unsigned char *)src + sizeof(size_t),
               GWI_DESIGN_V02_END - sizeof(size_t));
        return GW_OK;
    }
    return gwi_struct_in(dst, sizeof *dst, src, GWI_DESIGN_OLD_SIZE, GWI_DESIGN_OLD_END);
}

/* quadratic damping anywhere (pitch-only b_q, or the body's on an active DOF) */
static int has_drag(const gw_design_params *p)
{
    if (!p->body) return p->quadratic_damping > 0.0;
    for (int i = 0; i < 6; ++i)
        if ((p->body->dof_mask & (1u << i)) && p->body_quadratic_damping[i] > 0.0) return 1;
    return 0;
}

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

typedef struct problem {
    const gw_design_params *p;    /* &pc */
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

/* A combine callback returns the records of every shard: what it returns is
   input, checked like any other (a NaN or an Inf in a record that says
   GW_OK is GW_ENONFINITE, never passed on as a result). */
static int sea_eval_finite(const sea_eval *o)
{
    return o->status != GW_OK ||
           (isfinite(o->mean) && isfinite(o->net) && isfinite(o->prec) && isfinite(o->torque) &&
            isfinite(o->ppeak) && isfinite(o->motor) && isfinite(o->resid));
}

static int sweep_result_finite(const gw_sweep_result *r)
{
    return r->status != GW_OK ||
           (isfinite(r->mean_power) && isfinite(r->rms_power) && isfinite(r->peak_power) &&
            isfinite(r->precession_max) && isfinite(r->motor_torque_peak) &&
            isfinite(r->energy_residual));
}

static void problem_free(problem *pb)
{
    if (pb->sea)
        for (size_t s = 0; s < pb->ns; ++s)
            free(pb->sea[s].w), free(pb->sea[s].f), free(pb->sea[s].zh0), free(pb->sea[s].comp),
                free(pb->sea[s].f6), free(pb->sea[s].k36), free(pb->sea[s].bom), free(pb->sea[s].bamp),
                free(pb->sea[s].bph);
    free(pb->sea);
    free(pb->td);
    pb->sea = NULL;
    pb->td = NULL;
}

static int finite_pos(double x) { return isfinite(x) && x > 0.0; }

/* the units of a six-DOF design: p->gyro (or g) on each mount with the PTO pto */
static void body_units(const gw_design_params *p, const gw_gyro_params *g, const gw_pto_params *pto,
                       gw_unit_params *us)
{
    for (size_t u = 0; u < p->n_units; ++u) {
        (void)gw_unit_params_init(&us[u]);
        us[u].gyro = g, us[u].pto = pto;
        if (p->mounts) memcpy(us[u].mount, p->mounts + 9 * u, sizeof us[u].mount);
    }
}

static gw_status check_body(const gw_design_params *p)
{
    gw_unit_params us[GW_MAX_UNITS];
    gw_status st = gw_body_params_check(p->body);
    if (st != GW_OK) return st; /* logged by check_params, naming body */
    if (p->n_units < 1 || p->n_units > GW_MAX_UNITS) {
        dlog(p, GW_ESIZE, "design params: n_units %zu: 1..GW_MAX_UNITS (%d)", (size_t)p->n_units, GW_MAX_UNITS);
        return GW_ESIZE;
    }
    if (p->describing_function) {
        dlog(p, GW_EINVAL, "design: the describing-function rule is pitch-only (not with a body)");
        return GW_EINVAL;
    }
    body_units(p, p->gyro, NULL, us);
    for (size_t u = 0; u < p->n_units; ++u)
        if ((st = gw_unit_params_check(&us[u])) != GW_OK) {
            dlog(p, st, "design params: unit %zu (gyro with mounts[%zu]) is refused by gw_unit_params_check (%s)",
                 u, u, gw_status_name(st));
            return st;
        }
    if (p->rao_n < 2 || !p->rao_omega || !p->rao_re || !p->rao_im) {
        dlog(p, GW_EINVAL, "design: a body needs its excitation RAO (rao_n >= 2, rao_omega, rao_re, rao_im)");
        return GW_EINVAL;
    }
    for (size_t i = 0; i < p->rao_n; ++i) {
        if (!isfinite(p->rao_omega[i])) {
            dlog(p, GW_ENONFINITE, "design params: rao_omega[%zu] is not finite", i);
            return GW_ENONFINITE;
        }
        if (!(p->rao_omega[i] > 0.0) || (i > 0 && !(p->rao_omega[i] > p->rao_omega[i - 1]))) {
            dlog(p, GW_EINVAL, "design params: rao_omega[%zu] = %g: > 0 and strictly increasing", i,
                 p->rao_omega[i]);
            return GW_EINVAL;
        }
        for (int d = 0; d < 6; ++d)
            if (!isfinite(p->rao_re[6 * i + d]) || !isfinite(p->rao_im[6 * i + d])) {
                dlog(p, GW_ENONFINITE, "design params: rao_re/rao_im[%zu] (omega %g, DOF %d) is not finite",
                     6 * i + (size_t)d, p->rao_omega[i], d + 1);
                return GW_ENONFINITE;
            }
    }
    return GW_OK;
}

/* Every refusal names the field and why in the log (issues 20, 22). */
#define BAD(st_, ...)                                                                              \
    do {                                                                                           \
        dlog(p, (st_), "design params: " __VA_ARGS__);                                             \
        return (st_);                                                                              \
    } while (0)

static gw_status check_params(const gw_design_params *p)
{
    gw_status st;
    if (!p->hull && !p->body) BAD(GW_EINVAL, "hull and body are both NULL: set one");
    if (!p->gyro) BAD(GW_EINVAL, "gyro is NULL");
    if (!p->scatter) BAD(GW_EINVAL, "scatter is NULL");
    st = p->body ? check_body(p) : gw_hull_params_check(p->hull);
    if (st != GW_OK) BAD(st, "%s is refused by its check (%s)", p->body ? "body" : "hull", gw_status_name(st));
    st = gw_gyro_params_check(p->gyro);
    if (st != GW_OK) BAD(st, "gyro is refused by gw_gyro_params_check (%s)", gw_status_name(st));
    if (p->sea_kind != GW_DESIGN_SEA_SPECTRUM && p->sea_kind != GW_DESIGN_SEA_REGULAR)
        BAD(GW_EINVAL, "sea_kind %d is not a gw_design_sea_kind", p->sea_kind);
    if (p->pto_mode != GW_DESIGN_PTO_ONE && p->pto_mode != GW_DESIGN_PTO_SCHEDULE)
        BAD(GW_EINVAL, "pto_mode %d is not a gw_design_pto_mode", p->pto_mode);
    if (!p->body && !p->rao && !finite_pos(p->excitation_flat)) {
        dlog(p, GW_EINVAL, "design: no excitation: set rao or excitation_flat > 0");
        return GW_EINVAL;
    }
    if (p->sea_kind == GW_DESIGN_SEA_SPECTRUM) {
        if (p->components < 1 || p->components > 4096)
            BAD(GW_EINVAL, "components %zu: 1..4096", (size_t)p->components);
        if (!isfinite(p->band_low) || !isfinite(p->band_high))
            BAD(GW_ENONFINITE, "band_low %g, band_high %g: not finite", p->band_low, p->band_high);
        if (!(p->band_low > 0.0) || !(p->band_high > p->band_low))
            BAD(GW_EINVAL, "band [%g, %g]: needs 0 < band_low < band_high", p->band_low, p->band_high);
    }
    {
        static const char *const nm[4] = {"precession_limit", "torque_max", "power_max", "motor_power_max"};
        const double v[4] = {p->precession_limit, p->torque_max, p->power_max, p->motor_power_max};
        for (int i = 0; i < 4; ++i) {
            if (isnan(v[i])) BAD(GW_ENONFINITE, "%s is NaN (INFINITY = no limit)", nm[i]);
            if (!(v[i] > 0.0)) BAD(GW_EINVAL, "%s %g: must be > 0 (INFINITY = no limit)", nm[i], v[i]);
        }
    }
    if (isnan(p->generator_efficiency) || isnan(p->motor_efficiency) || !isfinite(p->peak_factor) ||
        !isfinite(p->min_decay_rate))
        BAD(GW_EINVAL, "generator_efficiency %g, motor_efficiency %g, peak_factor %g, min_decay_rate %g: "
            "a value is not finite", p->generator_efficiency, p->motor_efficiency, p->peak_factor,
            p->min_decay_rate);
    if (!(p->generator_efficiency > 0.0 && p->generator_efficiency <= 1.0))
        BAD(GW_EINVAL, "generator_efficiency %g: (0, 1]", p->generator_efficiency);
    if (!(p->motor_efficiency > 0.0 && p->motor_efficiency <= 1.0))
        BAD(GW_EINVAL, "motor_efficiency %g: (0, 1]", p->motor_efficiency);
    if (!finite_pos(p->peak_factor)) BAD(GW_EINVAL, "peak_factor %g: must be > 0", p->peak_factor);
    if (p->min_decay_rate < 0.0) BAD(GW_EINVAL, "min_decay_rate %g: must be >= 0", p->min_decay_rate);
    if (!finite_pos(p->xtol_rel)) BAD(GW_EINVAL, "xtol_rel %g: finite, > 0", p->xtol_rel);
    if (!finite_pos(p->dt)) BAD(GW_EINVAL, "dt %g s: finite, > 0", p->dt);
    if (!finite_pos(p->duration)) BAD(GW_EINVAL, "duration %g s: finite, > 0", p->duration);
    if (!finite_pos(p->window)) BAD(GW_EINVAL, "window %g s: finite, > 0", p->window);
    if (p->window > p->duration) BAD(GW_EINVAL, "window %g s > duration %g s", p->window, p->duration);
    if (p->dt > p->window) BAD(GW_EINVAL, "dt %g s > window %g s", p->dt, p->window);
    if (p->shard_count < 1) BAD(GW_EINVAL, "shard_count %zu: must be >= 1", (size_t)p->shard_count);
    if (p->shard_index >= p->shard_count)
        BAD(GW_EINVAL, "shard_index %zu >= shard_count %zu", (size_t)p->shard_index, (size_t)p->shard_count);
    if (p->shard_count > 1 && !p->combine) BAD(GW_EINVAL, "shard_count > 1 needs a combine callback");
    if (p->rim_radius < 0.0 || isnan(p->rim_radius))
        BAD(GW_EINVAL, "rim_radius %g m: >= 0 (0 = no rim-speed limit)", p->rim_radius);
    if (p->rim_radius > 0.0 && !finite_pos(p->rim_speed_max))
        BAD(GW_EINVAL, "rim_speed_max %g m/s: finite, > 0 when rim_radius > 0", p->rim_speed_max);
    if ((!isnan(p->setting_min) && !finite_pos(p->setting_min)) ||
        (!isnan(p->setting_max) && !finite_pos(p->setting_max)) ||
        (!isnan(p->setting_min) && !isnan(p->setting_max) && p->setting_min > p->setting_max)) {
        dlog(p, GW_EINVAL, "design: precession limit setting range [%g, %g] is empty or not positive",
             p->setting_min, p->setting_max);
        return isinf(p->setting_min) || isinf(p->setting_max) ? GW_ENONFINITE : GW_EINVAL;
    }
    if (isnan(p->limit_onset) || isnan(p->limit_gain))
        BAD(GW_ENONFINITE, "limit_onset %g, limit_gain %g: NaN", p->limit_onset, p->limit_gain);
    if (!(p->limit_onset > 0.0 && p->limit_onset < 1.0))
        BAD(GW_EINVAL, "limit_onset %g: (0, 1)", p->limit_onset);
    if (!isfinite(p->limit_gain) || p->limit_gain < 0.0)
        BAD(GW_EINVAL, "limit_gain %g: finite, >= 0", p->limit_gain);
    /* the 0/1 flags, all checked alike */
    if (p->describing_function != 0 && p->describing_function != 1)
        BAD(GW_EINVAL, "describing_function %d: a 0/1 flag", p->describing_function);
    if (p->refine != 0 && p->refine != 1) BAD(GW_EINVAL, "refine %d: a 0/1 flag", p->refine);
    if (p->power_saturates != 0 && p->power_saturates != 1)
        BAD(GW_EINVAL, "power_saturates %d: a 0/1 flag", p->power_saturates);
    if (!isfinite(p->quadratic_damping))
        BAD(GW_ENONFINITE, "quadratic_damping %g: not finite", p->quadratic_damping);
    if (p->quadratic_damping < 0.0) BAD(GW_EINVAL, "quadratic_damping %g: >= 0", p->quadratic_damping);
    for (int i = 0; i < 6; ++i) {
        if (!isfinite(p->body_quadratic_damping[i]))
            BAD(GW_ENONFINITE, "body_quadratic_damping[%d] %g: not finite", i, p->body_quadratic_damping[i]);
        if (p->body_quadratic_damping[i] < 0.0)
            BAD(GW_EINVAL, "body_quadratic_damping[%d] %g: >= 0", i, p->body_quadratic_damping[i]);
    }
    return GW_OK;
}
#undef BAD

static gw_status range(const gw_design_params *p, double lo, double hi, double base, double *rlo,
                       double *rhi, const char *what)
{
    if (isnan(lo) && isnan(hi)) lo = hi = base;
    else if (isnan(lo)) lo = base < hi ? base : hi;
    else if (isnan(hi)) hi = base > lo ? base : lo;
    if (!isfinite(lo) || !isfinite(hi)) return GW_ENONFINITE;
    if (!(lo > 0.0) || lo > hi) {
        dlog(p, GW_EINVAL, "design: %s range [%g, %g] is empty or not positive", what, lo, hi);
        return GW_EINVAL;
    }
    *rlo = lo, *rhi = hi;
    return GW_OK;
}

/* RAO of DOF dof at w: magnitude and unwrapped phase interpolated linearly
   (as gw_body_sea_wave); GW_ESIZE outside the RAO's range */
static gw_status body_rao_at(const gw_design_params *p, int dof, double w, double complex *x)
{
    for (size_t i = 0; i + 1 < p->rao_n; ++i)
        if (w >= p->rao_omega[i] && w <= p->rao_omega[i + 1]) {
            const double t = (w - p->rao_omega[i]) / (p->rao_omega[i + 1] - p->rao_omega[i]);
            const double complex a = p->rao_re[6 * i + dof] + I * p->rao_im[6 * i + dof];
            const double complex b = p->rao_re[6 * (i + 1) + dof] + I * p->rao_im[6 * (i + 1) + dof];
            double pa = carg(a), pd = carg(b) - pa;
            while (pd > GWI_PI) pd -= 2.0 * GWI_PI;
            while (pd <= -GWI_PI) pd += 2.0 * GWI_PI;
            *x = ((1 - t) * cabs(a) + t * cabs(b)) * cexp(I * (pa + t * pd));
            return GW_OK;
        }
    return GW_ESIZE;
}

/* sea state s of a six-DOF design: the wave components (gw_body_sea_wave, or
   one regular component), their phasors and K(jw), the flux and a reference
   power sum_i sum_d |F_d|^2 / (8 R_dd) (R = Re K + B_v on the active DOFs:
   the absorption bound of each DOF alone) for the scaling */
static gw_status body_sea_setup(const problem *pb, size_t s, sea_data *d)
{
    const gw_design_params *p = pb->p;
    const gw_body_params *b = p->body;
    gw_status st = GW_OK;
    d->f6 = malloc(6 * d->n * sizeof *d->f6);
    d->k36 = malloc(36 * d->n * sizeof *d->k36);
    d->bom = malloc(d->n * sizeof *d->bom);
    d->bamp = malloc(6 * d->n * sizeof *d->bamp);
    d->bph = malloc(6 * d->n * sizeof *d->bph);
    if (!d->f6 || !d->k36 || !d->bom || !d->bamp || !d->bph) return GW_ENOMEM;
    if (pb->regular) {
        d->bom[0] = (gw_real)d->wp;
        for (int k = 0; k < 6 && st == GW_OK; ++k) {
            double complex x = 0;
            st = body_rao_at(p, k, d->wp, &x);
            d->bamp[k] = (gw_real)(0.5 * d->hs * cabs(x));
            d->bph[k] = (gw_real)carg(x);
        }
        if (st != GW_OK) return st;
        d->bwave = (gw_body_wave){sizeof d->bwave, 1, d->bom, d->bamp, d->bph};
        d->flux = GWI_RHO * GWI_G * GWI_G * d->hs * d->hs * d->tp / (32.0 * GWI_PI);
    } else {
        gw_sea_params sp;
        gw_sea_params_init(&sp);
        sp.spectrum = p->spectrum, sp.gamma = p->gamma;
        sp.hs = d->hs, sp.tp = d->tp, sp.components = d->n;
        sp.omega_min = p->band_low * d->wp, sp.omega_max = p->band_high * d->wp;
        sp.seed = p->seed + s;
        st = gw_body_sea_wave(&sp, p->rao_n, p->rao_omega, p->rao_re, p->rao_im, d->bom, d->bamp, d->bph, d->n,
                              &d->bwave);
        if (st != GW_OK) return st;
        st = gw_sea_energy_flux(&sp, GWI_RHO, GWI_G, &d->flux);
        if (st != GW_OK) d->flux = 0.0, st = GW_OK; /* Hs = 0 */
    }
    d->bound = 0.0;
    for (size_t i = 0; i < d->n; ++i) {
        double complex *K = &d->k36[36 * i];
        d->w[i] = (double)d->bom[i];
        d->f[i] = 0.0;
        for (int k = 0; k < 6; ++k) {
            d->f6[6 * i + k] = (double)d->bamp[6 * i + k] * cexp(I * (double)d->bph[6 * i + k]);
            d->f[i] = fmax(d->f[i], cabs(d->f6[6 * i + k]));
        }
        if (b->radiation) st = gwi_body_radiation_kernel(b->radiation, d->w[i], K);
        else memset(K, 0, 36 * sizeof *K);
        if (st != GW_OK) return st;
        for (int k = 0; k < 6; ++k) {
            const double r = creal(K[7 * k]) + (double)b->damping[7 * k];
            if ((b->dof_mask & (1u << k)) && r > 0.0) d->bound += creal(d->f6[6 * i + k] * conj(d->f6[6 * i + k])) / (8.0 * r);
        }
    }
    return GW_OK;
}

/* The impedance the first unit sees, Z_eff = 1 / (jw q^T Z_hh(jw)^-1 q) [N m s/rad]
   (Z_hh: the hull block of the coupled matrix with the units' rotor inertia
   and gyroscopic terms, q: the unit's input axis on the active rotations):
   the body's equivalent of gw_linear_hull_impedance, equal to it for the
   pitch mask and an identity mount. */
static gw_status body_zeff(const problem *pb, const gw_gyro_params *g, double w, double *re, double *im)
{
    const gw_design_params *p = pb->p;
    gw_unit_params us[GW_MAX_UNITS];
    gwi_body_lin L;
    double complex K[36], Z[36], y[6], Y = 0.0;
    const double complex sw = I * w;
    lapack_int ipiv[6];
    int coupled = 0;
    body_units(p, g, NULL, us);
    gw_status st = gwi_body_lin_build(p->body, us, p->n_units, &L, 0);
    if (st == GW_OK && p->body->radiation) st = gwi_body_radiation_kernel(p->body->radiation, w, K);
    else memset(K, 0, sizeof K);
    if (st != GW_OK) return st;
    const size_t na = L.na;
    for (size_t i = 0; i < na; ++i) {
        for (size_t j = 0; j < na; ++j) {
            const size_t e = i * GWI_NG_MAX + j;
            Z[i * na + j] = sw * sw * L.M2[e] + sw * (K[6 * L.act[i] + L.act[j]] + L.D1[e]) + L.K0[e];
        }
        y[i] = L.act[i] >= 3 ? (double)us[0].mount[3 * (L.act[i] - 3) + 1] : 0.0;
        if (y[i] != 0.0) coupled = 1;
    }
    if (!coupled) {
        dlog(p, GW_EINVAL, "design: the first unit's input axis has no active rotation of the body");
        return GW_EINVAL;
    }
    double complex q[6];
    memcpy(q, y, sizeof q);
    if (LAPACKE_zgesv(LAPACK_ROW_MAJOR, (lapack_int)na, 1, (lapack_complex_double *)Z, (lapack_int)na, ipiv,
                      (lapack_complex_double *)y, 1) != 0)
        return GW_ESING;
    for (size_t i = 0; i < na; ++i) Y += q[i] * y[i];
    Y *= sw;
    if (!(cabs(Y) > 0.0) || !isfinite(creal(Y)) || !isfinite(cimag(Y))) return GW_ESING;
    *re = creal(1.0 / Y), *im = cimag(1.0 / Y);
    return GW_OK;
}

static gw_status problem_setup(const gw_design_params *src, problem *pb)
{
    gw_status st;
    const gw_gyro_params *g;
    const gw_design_params *p;
    double te_over_tp = 1.0;
    if (!src) return GW_EINVAL;
    memset(pb, 0, sizeof *pb);
    (void)gw_design_params_init(&pb->pc);
    st = design_params_in(&pb->pc, src);
    if (st != GW_OK) return st;
    p = pb->p = &pb->pc;
    st = check_params(p);
    if (st != GW_OK) return st;
    g = p->gyro;
    pb->l_lo = isnan(p->setting_min) ? p->setting_max : p->setting_min;
    pb->l_hi = isnan(p->setting_max) ? p->setting_min : p->setting_max;
    pb->free_l = !isnan(pb->l_lo) && pb->l_hi > pb->l_lo;
    pb->l0 = isnan(pb->l_lo) ? NAN : fmin(fmax(p->precession_limit, pb->l_lo), pb->l_hi);
    pb->ns = p->scatter->n;
    pb->regular = p->sea_kind == GW_DESIGN_SEA_REGULAR;
    pb->ratio = isnan(p->transverse_ratio) ? (double)g->transverse_inertia / (double)g->spin_inertia
                                           : p->transverse_ratio;
    if (!isfinite(pb->ratio) || pb->ratio < 0.0) return GW_EINVAL;
    pb->igx = (double)g->gimbal_inertia[0];
    pb->igy = (double)g->gimbal_inertia[1];
    st = range(p, p->inertia_min, p->inertia_max, (double)g->spin_inertia, &pb->j_lo, &pb->j_hi, "spin inertia");
    if (st == GW_OK)
        st = range(p, p->speed_min, p->speed_max, (double)g->spin_speed, &pb->w_lo, &pb->w_hi, "spin speed");
    if (st != GW_OK) return st;
    if (p->rim_radius > 0.0) {
        double cap = p->rim_speed_max / p->rim_radius;
        if (cap < pb->w_lo) {
            dlog(p, GW_EINVAL, "design: infeasible: rim speed %g m/s at radius %g m allows %g rad/s < "
                 "speed_min %g rad/s", p->rim_speed_max, p->rim_radius, cap, pb->w_lo);
            return GW_EINVAL;
        }
        if (cap < pb->w_hi) pb->w_hi = cap;
    }
    if (!(pb->ratio * pb->j_lo + pb->igx > 0.0)) return GW_EINVAL;
    if (p->scatter->kind == GW_DESIGN_PERIOD_TE && !pb->regular) {
        gw_sea_params sp;
        gw_sea_params_init(&sp);
        sp.spectrum = p->spectrum, sp.gamma = p->gamma, sp.tp = 1.0, sp.hs = 1.0;
        st = gw_sea_energy_period(&sp, &te_over_tp);
        if (st != GW_OK) return st;
    }
    pb->sea = calloc(pb->ns, sizeof *pb->sea);
    pb->td = calloc(pb->ns, sizeof *pb->td);
    if (!pb->sea || !pb->td) {
        problem_free(pb);
        return GW_ENOMEM;
    }
    for (size_t s = 0; s < pb->ns && st == GW_OK; ++s) {
        sea_data *d = &pb->sea[s];
        const gwi_scatter_bin *b = &p->scatter->bins[s];
        d->hs = b->hs, d->p = b->p;
        d->tp = b->period / te_over_tp;
        d->wp = 2.0 * GWI_PI / d->tp;
        d->n = pb->regular ? 1 : p->components;
        d->w = malloc(d->n * sizeof *d->w);
        d->f = malloc(d->n * sizeof *d->f);
        if (!p->body) { /* the pitch-only hull's impedance and wave */
            d->zh0 = malloc(d->n * sizeof *d->zh0);
            d->comp = malloc(d->n * sizeof *d->comp);
        }
        if (!d->w || !d->f || (!p->body && (!d->zh0 || !d->comp))) {
            st = GW_ENOMEM;
            break;
        }
        if (p->body) {
            st = body_sea_setup(pb, s, d);
        } else if (pb->regular) {
            double xre = p->excitation_flat, xim = 0.0;
            if (p->rao) {
                /* |X| at w_p from the RAO columns (linear interpolation) */
                size_t n = gw_hydro_size(p->rao);
                int found = 0;
                for (size_t i = 0; i + 1 < n && !found; ++i) {
                    double w0, w1, a, bb, r0, i0, r1, i1;
                    if (gw_hydro_get(p->rao, i, &w0, &a, &bb) != GW_OK ||
                        gw_hydro_get(p->rao, i + 1, &w1, &a, &bb) != GW_OK)
                        break;
                    if (d->wp >= w0 && d->wp <= w1) {
                        st = gw_hydro_get_excitation(p->rao, i, &r0, &i0);
                        if (st == GW_OK) st = gw_hydro_get_excitation(p->rao, i + 1, &r1, &i1);
                        if (st != GW_OK) break;
                        double t = (d->wp - w0) / (w1 - w0);
                        xre = (1 - t) * hypot(r0, i0) + t * hypot(r1, i1);
                        found = 1;
                    }
                }
                if (st == GW_OK && !found) st = GW_ESIZE;
                if (st != GW_OK) break;
            }
            d->w[0] = d->wp;
            d->f[0] = hypot(xre, xim) * 0.5 * d->hs;
            d->comp[0].amplitude = d->f[0], d->comp[0].omega = d->wp, d->comp[0].phase = 0.0;
            d->wave.n = 1, d->wave.components = d->comp;
            /* deep-water regular wave: J = rho g^2 H^2 T / (32 pi) */
            d->flux = GWI_RHO * GWI_G * GWI_G * d->hs * d->hs * d->tp / (32.0 * GWI_PI);
        } else {
            gw_sea_params sp;
            gw_sea_params_init(&sp);
            sp.spectrum = p->spectrum, sp.gamma = p->gamma;
            sp.hs = d->hs, sp.tp = d->tp, sp.components = d->n;
            sp.omega_min = p->band_low * d->wp, sp.omega_max = p->band_high * d->wp;
            sp.seed = p->seed + s;
            st = gw_sea_wave(&sp, p->rao, d->comp, d->n, &d->wave);
            if (st != GW_OK) break;
            if (!p->rao)
                for (size_t i = 0; i < d->n; ++i) d->comp[i].amplitude *= p->excitation_flat;
            for (size_t i = 0; i < d->n; ++i) {
                d->w[i] = d->comp[i].omega;
                d->f[i] = fabs((double)d->comp[i].amplitude);
            }
            st = gw_sea_energy_flux(&sp, GWI_RHO, GWI_G, &d->flux);
            if (st != GW_OK) d->flux = 0.0, st = GW_OK; /* Hs = 0 */
        }
        if (!p->body) d->bound = 0.0;
        for (size_t i = 0; i < d->n && st == GW_OK && !p->body; ++i) {
            double re, im;
            st = gw_linear_hull_impedance(p->hull, NULL, d->w[i], &re, &im);
            if (st != GW_OK) break;
            if (!(re > 0.0)) {
                dlog(p, GW_ESING, "design: hull has no damping at %g rad/s", d->w[i]);
                st = GW_ESING;
                break;
            }
            d->zh0[i] = re + I * im;
            d->bound += d->f[i] * d->f[i] / (8.0 * re);
        }
        pb->bound += d->p * d->bound;
        pb->flux += d->p * d->flux;
    }
    if (st == GW_OK && !(pb->bound > 0.0)) {
        dlog(p, GW_EINVAL, "design: every sea state has zero excitation (all Hs = 0)");
        st = GW_EINVAL;
    }
    if (st != GW_OK) {
        problem_free(pb);
        return st;
    }
    if (p->body) {
        /* the bare hull's eigenvalues: how many are marginal, its slowest decay */
        double re[2 * GWI_NG_MAX + GW_BODY_MAX_RAD_ORDER], im[2 * GWI_NG_MAX + GW_BODY_MAX_RAD_ORDER];
        double scale = 0.0, slow = -INFINITY, tol;
        size_t n = 0;
        st = gw_body_linear_eigenvalues(p->body, NULL, 0, re, im, sizeof re / sizeof re[0], &n);
        if (st != GW_OK) {
            problem_free(pb);
            return st;
        }
        for (size_t i = 0; i < n; ++i) scale = fmax(scale, hypot(re[i], im[i]));
        tol = 1e-9 * (scale > 0.0 ? scale : 1.0);
        for (size_t i = 0; i < n; ++i) {
            if (re[i] > tol) {
                dlog(p, GW_EUNSTABLE, "design: the body alone is unstable (Re lambda %g 1/s)", re[i]);
                problem_free(pb);
                return GW_EUNSTABLE;
            }
            if (re[i] >= -tol) ++pb->body_nmarg;
            else slow = fmax(slow, re[i]);
        }
        pb->body_dreq = fmin(p->min_decay_rate, slow > -INFINITY ? -0.5 * slow : p->min_decay_rate);
        if (pb->body_dreq < p->min_decay_rate)
            dlog(p, GW_OK, "design: the body alone decays at %.4g 1/s: the designs must keep %.4g 1/s "
                 "(half of it) instead of min_decay_rate %.4g", -slow, pb->body_dreq, p->min_decay_rate);
    }
    /* gain bounds: automatic ones from the linear optima at each w_p (docs/design.md) */
    {
        double hhi = pb->j_hi * pb->w_hi, hlo = pb->j_lo * pb->w_lo, ieps_hi = pb->ratio * pb->j_hi + pb->igx;
        double kmax = 0.0, gmax = 0.0;
        for (size_t s = 0; s < pb->ns; ++s) {
            double w = pb->sea[s].wp, re, im, az2;
            gw_gyro_params gg = *g;
            gg.spin_inertia = pb->j_hi, gg.transverse_inertia = pb->ratio * pb->j_hi;
            if (p->body) {
                gg.spin_speed = pb->w_hi;
                st = body_zeff(pb, &gg, w, &re, &im);
            } else {
                st = gw_linear_hull_impedance(p->hull, &gg, w, &re, &im);
            }
            if (st != GW_OK) break;
            az2 = re * re + im * im;
            kmax = fmax(kmax, ieps_hi * w * w);
            kmax = fmax(kmax, ieps_hi * w * w - w * fmin(hhi * hhi, hlo * hlo) * im / az2);
            kmax = fmax(kmax, ieps_hi * w * w - w * hhi * hhi * im / az2);
            gmax = fmax(gmax, 1.0 / sqrt(az2));
        }
        if (st != GW_OK) {
            problem_free(pb);
            return st;
        }
        pb->k_lo = isnan(p->stiffness_min) ? 1e-9 * kmax : p->stiffness_min;
        pb->k_hi = isnan(p->stiffness_max) ? 2.0 * kmax : p->stiffness_max;
        if (isnan(p->damping_min) && isnan(p->damping_max)) {
            pb->c_scaled = 1;
            pb->c_lo = 0.0;
            pb->c_hi = 4.0 * gmax; /* c / H^2 */
        } else {
            pb->c_lo = isnan(p->damping_min) ? 0.0 : p->damping_min;
            pb->c_hi = isnan(p->damping_max) ? 4.0 * gmax * hhi * hhi : p->damping_max;
        }
        if (!isfinite(pb->k_lo) || !isfinite(pb->k_hi) || !isfinite(pb->c_lo) || !isfinite(pb->c_hi) ||
            pb->k_lo > pb->k_hi || pb->c_lo < 0.0 || pb->c_lo > pb->c_hi) {
            dlog(p, GW_EINVAL, "design: gain ranges k [%g, %g], c [%g, %g] are empty or invalid",
                 pb->k_lo, pb->k_hi, pb->c_lo, pb->c_hi);
            problem_free(pb);
            return GW_EINVAL;
        }
    }
    return GW_OK;
}

/* ---- electrical power from mean and RMS of P(t) --------------------------------- */
/* Generator: eta P while absorbing (P > 0), P / eta while driving. Sinusoid
   P = a + b cos x: E[P+] = (a x0 + b sin x0)/pi, x0 = acos(-a/b). */
static double net_sine(double a, double b, double eta)
{
    double pp;
    if (b <= fabs(a)) return a >= 0.0 ? eta * a : a / eta;
    double x0 = acos(-a / b);
    pp = (a * x0 + b * sin(x0)) / GWI_PI;
    return eta * pp + (a - pp) / eta;
}
/* Product of zero-mean jointly Gaussian T, u with sigma_T sigma_u = s and
   E[T u] = m = rho s: E|Tu| = (2 s / pi)(sqrt(1 - rho^2) + rho asin rho). */
static double net_gauss(double m, double s, double eta)
{
    if (!(s > fabs(m))) return m >= 0.0 ? eta * m : m / eta;
    double rho = m / s, eabs = 2.0 * s / GWI_PI * (sqrt(1.0 - rho * rho) + rho * asin(rho));
    double pp = 0.5 * (m + eabs), pn = 0.5 * (m - eabs);
    return eta * pp + pn / eta;
}

/* ---- linear model of one sea state -------------------------------------------------- */
/* The linear model of one sea state on the six-DOF body: the coupled solve at
   every component; each unit's statistics as the pitch-only model's (below),
   summed (mean, net) or the worst unit (peaks). */
static void eval_linear_body0(const problem *pb, size_t s, double j, double w, double k, double c,
                              const double *b_add, sea_eval *o, double *vmeas)
{
    const sea_data *d = &pb->sea[s];
    const gw_design_params *p = pb->p;
    const size_t nu = p->n_units;
    gw_gyro_params g = *p->gyro;
    gw_pto_params pto;
    gw_unit_params us[GW_MAX_UNITS];
    gwi_body_lin L;
    double m[GW_MAX_UNITS] = {0}, se[GW_MAX_UNITS] = {0}, su[GW_MAX_UNITS] = {0}, sx[GW_MAX_UNITS] = {0};
    double sv[GW_MAX_UNITS] = {0}, sa[GW_MAX_UNITS] = {0}, rb[GW_MAX_UNITS] = {0}, ru[GW_MAX_UNITS] = {0};
    double rv[GW_MAX_UNITS] = {0}, rx[GW_MAX_UNITS] = {0};
    g.spin_inertia = j, g.transverse_inertia = pb->ratio * j, g.spin_speed = w;
    (void)gw_pto_params_init(&pto);
    pto.stiffness = k, pto.damping = c;
    body_units(p, &g, &pto, us);
    memset(o, 0, sizeof *o);
    double sv2[6] = {0, 0, 0, 0, 0, 0};
    if (gwi_body_lin_build(p->body, us, nu, &L, 0) != GW_OK) goto bad;
    if (b_add) /* equivalent linear drag on the active diagonal */
        for (size_t a = 0; a < L.na; ++a) L.D1[a * GWI_NG_MAX + a] += b_add[a];
    for (size_t i = 0; i < d->n; ++i) {
        const double wi = d->w[i];
        double complex q[GWI_NG_MAX];
        if (gwi_body_lin_solve(&L, &d->k36[36 * i], wi, &d->f6[6 * i], q) != GW_OK) goto bad;
        if (vmeas)
            for (size_t a = 0; a < L.na; ++a) {
                const double v2 = wi * wi * creal(q[a] * conj(q[a]));
                if (pb->regular) sv2[a] = v2;          /* amplitude^2 of the one component */
                else sv2[a] += 0.5 * v2;               /* variance */
            }
        for (size_t u = 0; u < nu; ++u) {
            const double complex uu = I * wi * q[L.na + u]; /* precession rate */
            double complex vv = 0.0;                        /* hull rate about the input axis */
            for (size_t a = 0; a < L.na; ++a)
                if (L.act[a] >= 3) vv += (double)us[u].mount[3 * (L.act[a] - 3) + 1] * q[a];
            vv *= I * wi;
            const double u2 = creal(uu * conj(uu)), v2 = creal(vv * conj(vv)), zz = c * c + k * k / (wi * wi);
            m[u] += 0.5 * c * u2;
            su[u] += 0.5 * u2;
            se[u] += 0.5 * u2 / (wi * wi);
            sx[u] += 0.5 * zz * u2;
            sv[u] += 0.5 * v2;
            sa[u] += 0.5 * v2 * wi * wi;
            ru[u] = sqrt(u2), rv[u] = sqrt(v2), rx[u] = sqrt(zz * u2), rb[u] = 0.5 * sqrt(zz) * u2;
        }
    }
    o->status = GW_OK;
    for (size_t u = 0; u < nu; ++u) {
        double net, prec, torque, ppeak, motor;
        if (pb->regular) {
            const double wi = d->w[0];
            net = net_sine(m[u], rb[u], p->generator_efficiency);
            prec = ru[u] / wi, torque = rx[u], ppeak = m[u] + rb[u];
            motor = j * w * rv[u] * ru[u] / p->motor_efficiency;
        } else {
            const double pf = p->peak_factor, s_tu = sqrt(sx[u] * su[u]);
            const double rho = s_tu > 0.0 ? m[u] / s_tu : 1.0;
            net = net_gauss(m[u], s_tu, p->generator_efficiency);
            prec = pf * sqrt(se[u]), torque = pf * sqrt(sx[u]);
            ppeak = pf * pf * s_tu * 0.5 * (1.0 + rho);
            motor = j * w * 0.5 * pf * pf * (sqrt(sa[u] * se[u]) + sqrt(sv[u] * su[u])) / p->motor_efficiency;
        }
        o->mean += m[u], o->net += net;
        o->prec = fmax(o->prec, prec), o->torque = fmax(o->torque, torque);
        o->ppeak = fmax(o->ppeak, ppeak), o->motor = fmax(o->motor, motor);
    }
    if (vmeas)
        for (size_t a = 0; a < L.na; ++a) vmeas[a] = sqrt(sv2[a]);
    return;
bad:
    o->mean = o->net = o->prec = o->torque = o->ppeak = o->motor = NAN;
    o->status = GW_ESING;
}

static void eval_linear_h0(const problem *pb, size_t s, double j, double w, double h, double k, double c,
                           double b_add, sea_eval *o, double *vmeas)
{
    const sea_data *d = &pb->sea[s];
    const gw_design_params *p = pb->p;
    const double ii = pb->ratio * j, ieps = ii + pb->igx, extra = ii + pb->igy;
    double m = 0, se = 0, su = 0, sx = 0, sv = 0, sa = 0;
    double reg_b = 0, reg_u = 0, reg_v = 0, reg_x = 0;
    for (size_t i = 0; i < d->n; ++i) {
        const double wi = d->w[i];
        double complex zh = d->zh0[i] + I * wi * extra;
        double complex zp = c + I * (wi * ieps - k / wi);
        if (b_add != 0.0) zh += b_add; /* equivalent linear drag */
        double complex den = zh * zp + h * h;
        double complex u = -h * d->f[i] / den, v = d->f[i] * zp / den;
        double u2 = creal(u * conj(u)), v2 = creal(v * conj(v));
        double zt2 = c * c + k * k / (wi * wi); /* |k/(jw) + c|^2: torque per precession rate */
        m += 0.5 * c * u2;
        su += 0.5 * u2;
        se += 0.5 * u2 / (wi * wi);
        sx += 0.5 * zt2 * u2;
        sv += 0.5 * v2;
        sa += 0.5 * v2 * wi * wi;
        reg_u = sqrt(u2), reg_v = sqrt(v2), reg_x = sqrt(zt2 * u2), reg_b = 0.5 * sqrt(zt2) * u2;
    }
    o->mean = m;
    o->resid = 0.0;
    o->status = GW_OK;
    if (pb->regular) {
        const double wi = d->w[0];
        o->net = net_sine(m, reg_b, p->generator_efficiency);
        o->prec = reg_u / wi;
        o->torque = reg_x;
        o->ppeak = m + reg_b;
        /* T_m = -J d/dt(delta' sin eps) ~ -J d/dt(delta' eps): amplitude J w^2 delta0 eps0 */
        o->motor = j * w * reg_v * reg_u / p->motor_efficiency;
    } else {
        const double pf = p->peak_factor, s_tu = sqrt(sx * su);
        double rho = s_tu > 0.0 ? m / s_tu : 1.0;
        o->net = net_gauss(m, s_tu, p->generator_efficiency);
        o->prec = pf * sqrt(se);
        o->torque = pf * sqrt(sx);
        o->ppeak = pf * pf * s_tu * 0.5 * (1.0 + rho);
        o->motor = j * w * 0.5 * pf * pf * (sqrt(sa * se) + sqrt(sv * su)) / p->motor_efficiency;
    }
    if (vmeas) *vmeas = pb->regular ? reg_v : sqrt(sv);
}

/* ---- the linear stage with quadratic damping: equivalent linearisation ----------------- */
typedef struct drag_eval {
    const problem *pb;
    size_t s;
    double j, w, h, k, c;
    sea_eval *o;
} drag_eval;

static gw_status drag_v_pitch(void *user, double b, double *v)
{
    drag_eval *e = user;
    eval_linear_h0(e->pb, e->s, e->j, e->w, e->h, e->k, e->c, b, e->o, v);
    if (e->o->status != GW_OK) return (gw_status)e->o->status;
    return isfinite(*v) ? GW_OK : GW_ENONFINITE;
}

static gw_status drag_v_body(void *user, const double *b, double *v)
{
    drag_eval *e = user;
    eval_linear_body0(e->pb, e->s, e->j, e->w, e->k, e->c, b, e->o, v);
    return (gw_status)e->o->status;
}

static void eval_bad(sea_eval *o, gw_status st)
{
    o->mean = o->net = o->prec = o->torque = o->ppeak = o->motor = NAN;
    o->status = st;
}

static void eval_linear_body(const problem *pb, size_t s, double j, double w, double k, double c, sea_eval *o)
{
    const gw_design_params *p = pb->p;
    if (!has_drag(p)) {
        eval_linear_body0(pb, s, j, w, k, c, NULL, o, NULL);
        return;
    }
    {
        drag_eval e = {pb, s, j, w, 0.0, k, c, o};
        double kq[6], b[6] = {0, 0, 0, 0, 0, 0}, v[6];
        size_t na = 0;
        gw_status st;
        for (int i = 0; i < 6; ++i)
            if (p->body->dof_mask & (1u << i))
                kq[na++] = (pb->regular ? GWI_EQLIN_REGULAR : GWI_EQLIN_GAUSS) * p->body_quadratic_damping[i];
        st = gwi_eqlin_solve_vec(drag_v_body, &e, na, kq, b, NULL);
        if (st == GW_OK) st = drag_v_body(&e, b, v);
        if (st != GW_OK) eval_bad(o, st);
    }
}

static void eval_linear_h(const problem *pb, size_t s, double j, double w, double h, double k, double c,
                          sea_eval *o)
{
    if (pb->p->body) {
        (void)h; /* no describing function with a body */
        eval_linear_body(pb, s, j, w, k, c, o);
        return;
    }
    if (!(pb->p->quadratic_damping > 0.0)) {
        eval_linear_h0(pb, s, j, w, h, k, c, 0.0, o, NULL);
        return;
    }
    {
        drag_eval e = {pb, s, j, w, h, k, c, o};
        double b = 0.0, v;
        const double kq = (pb->regular ? GWI_EQLIN_REGULAR : GWI_EQLIN_GAUSS) * pb->p->quadratic_damping;
        gw_status st = gwi_eqlin_solve(drag_v_pitch, &e, kq, &b, NULL);
        if (st == GW_OK) st = drag_v_pitch(&e, b, &v); /* the evaluation at the fixed point */
        if (st != GW_OK) eval_bad(o, st);
    }
}

/* equivalent precession amplitude of a linear evaluation */
static double eps_amp(const problem *pb, const sea_eval *o)
{
    return pb->regular ? o->prec : sqrt(2.0) * o->prec / pb->p->peak_factor;
}

/* 2 J1(x)/x (x >= 0, < 4 pi) through the analysis module */
static double df(double x)
{
    gw_real r = 1.0;
    if (gw_gyro_df_ratio(x, &r) != GW_OK) r = 0.0;
    return r;
}

/* linear model, or with the describing-function rule: the smallest eps_a > 0
   with eps_a = eps_lin(H 2 J1(eps_a)/eps_a), by a scan and bisection on
   (0, 3.8317) (the first zero of J1); the eps_lin(H) branch when none */
static void eval_linear(const problem *pb, size_t s, double j, double w, double k, double c, sea_eval *o)
{
    const double h = j * w, xz = 3.8317059702075123;
    if (!pb->p->describing_function) {
        eval_linear_h(pb, s, j, w, h, k, c, o);
        return;
    }
    sea_eval t;
    double lo = 0.0, glo, hi = 0.0, ghi = 0.0;
    eval_linear_h(pb, s, j, w, h, k, c, &t);
    glo = 0.0 - eps_amp(pb, &t); /* g(0) = -eps_lin(H) <= 0 */
    int found = 0;
    for (int i = 1; i <= 24 && !found; ++i) {
        double x = xz * i / 25.0;
        eval_linear_h(pb, s, j, w, h * df(x), k, c, &t);
        double g = x - eps_amp(pb, &t);
        if (g >= 0.0) hi = x, ghi = g, found = 1;
        else lo = x, glo = g;
    }
    if (!found || glo == 0.0) {
        eval_linear_h(pb, s, j, w, h, k, c, o);
        return;
    }
    (void)ghi;
    for (int it = 0; it < 40; ++it) {
        double x = 0.5 * (lo + hi);
        eval_linear_h(pb, s, j, w, h * df(x), k, c, &t);
        if (x - eps_amp(pb, &t) >= 0.0) hi = x;
        else lo = x;
    }
    eval_linear_h(pb, s, j, w, h * df(hi), k, c, o);
}

/* ---- time-domain model ------------------------------------------------------------------ */
/* The time-domain PTO law without its gains: the torque rating, the power
   rating when it saturates, the limiting damping of setting L (NAN: none). */
static void td_law(const problem *pb, double L, gw_pto_law *law)
{
    const gw_design_params *p = pb->p;
    (void)gw_pto_law_init(law);
    law->torque_max = p->torque_max;
    if (p->power_saturates) law->power_max = p->power_max;
    if (!isnan(L)) {
        law->limit_onset = p->limit_onset * L;
        law->limit_inv_span = 1.0 / (L - law->limit_onset);
        law->limit_gain = p->limit_gain;
    }
}

typedef struct td_setup {
    gw_sweep_params sp;
    gw_sim_params sim;
    gw_gyro_params gyro;
    gw_pto_law law;
} td_setup;

static void td_prepare(const problem *pb, double j, double w, double L, td_setup *t)
{
    const gw_design_params *p = pb->p;
    gw_sweep_params_init(&t->sp);
    gw_sim_params_init(&t->sim);
    t->sim.dt = p->dt;
    t->gyro = *p->gyro;
    t->gyro.spin_inertia = j;
    t->gyro.transverse_inertia = pb->ratio * j;
    t->gyro.spin_speed = w;
    td_law(pb, L, &t->law);
    t->sp.sim = &t->sim, t->sp.hull = p->hull, t->sp.gyro = &t->gyro, t->sp.pto = NULL;
    t->sp.duration = p->duration;
    t->sp.window = p->window;
    t->sp.threads = p->threads;
    t->sp.quadratic_damping = p->quadratic_damping; /* 0: the drag-free runs bit for bit */
}

/* sea state s of a time-domain result r into *o */
static void td_convert(const problem *pb, size_t s, const gw_sweep_result *r, double j, double w, double k,
                       double c, sea_eval *o)
{
    const gw_design_params *p = pb->p;
    sea_eval lin;
    eval_linear(pb, s, j, w, k, c, &lin);
    o->status = r->status;
    if (r->status != GW_OK) {
        o->mean = o->net = o->prec = o->ppeak = o->motor = o->resid = NAN;
        o->torque = lin.torque;
        return;
    }
    o->mean = r->mean_power;
    if (pb->regular) {
        double b2 = 2.0 * (r->rms_power * r->rms_power - r->mean_power * r->mean_power);
        o->net = net_sine(r->mean_power, sqrt(fmax(b2, 0.0)), p->generator_efficiency);
    } else {
        double s2 = r->rms_power * r->rms_power - 2.0 * r->mean_power * r->mean_power;
        o->net = net_gauss(r->mean_power, sqrt(fmax(s2, 0.0)), p->generator_efficiency);
    }
    o->prec = r->precession_max;
    o->ppeak = r->peak_power;
    o->resid = r->energy_residual;
    o->torque = fmin(lin.torque, p->torque_max); /* the simulator saturates it */
    o->motor = r->motor_torque_peak * fabs(w) / p->motor_efficiency;
}

/* One sea state of a six-DOF design in the time domain (reentrant):
   gw_body_sim with every unit's law, the sweep's statistics (a window of
   whole periods of w_p, the peak estimator), the net power per unit. A
   failed run is reported in o->status (GW_ENOMEM is returned). */
static gw_status td_one_body(const problem *pb, size_t s, double j, double w, double k, double c, double L,
                             sea_eval *o)
{
    const gw_design_params *p = pb->p;
    const sea_data *d = &pb->sea[s];
    const size_t nu = p->n_units;
    gw_gyro_params g = *p->gyro;
    gw_pto_params pto;
    gw_pto_law law;
    gw_unit_params us[GW_MAX_UNITS];
    gw_sim_params sp;
    gw_body_sim *sim = NULL;
    gw_body_energy eb = {.struct_size = sizeof eb}, e0 = eb, e1 = eb;
    gwi_peak pk_p[GW_MAX_UNITS], pk_e[GW_MAX_UNITS], pk_m[GW_MAX_UNITS];
    double sum[GW_MAX_UNITS] = {0}, sum2[GW_MAX_UNITS] = {0};
    size_t ntot, nwin, n = 0;
    double win;
    sea_eval lin;
    gw_status st;
    memset(pk_p, 0, sizeof pk_p), memset(pk_e, 0, sizeof pk_e), memset(pk_m, 0, sizeof pk_m);
    g.spin_inertia = j, g.transverse_inertia = pb->ratio * j, g.spin_speed = w;
    (void)gw_pto_params_init(&pto);
    pto.stiffness = k, pto.damping = c, pto.torque_max = p->torque_max;
    body_units(p, &g, &pto, us);
    td_law(pb, L, &law);
    law.stiffness = k, law.damping = c;
    gw_sim_params_init(&sp);
    sp.dt = p->dt;
    eval_linear(pb, s, j, w, k, c, &lin);
    gwi_run_steps(p->duration, p->window, p->dt, d->wp, &ntot, &nwin);
    win = (double)nwin * p->dt;
    st = gw_body_sim_create(&sp, p->body, us, nu, &d->bwave, &sim);
    for (size_t u = 0; u < nu && st == GW_OK; ++u) st = gw_body_sim_set_pto_law(sim, u, &law);
    if (st == GW_OK && has_drag(p)) {
        /* the hull's quadratic damping on its active DOFs (inactive ones ignored, as in
           the linear stage); none set without drag: the drag-free runs bit for bit */
        gw_real bq[6];
        for (int i = 0; i < 6; ++i)
            bq[i] = (p->body->dof_mask & (1u << i)) ? (gw_real)p->body_quadratic_damping[i] : (gw_real)0;
        st = gw_body_sim_set_quadratic_damping(sim, bq);
    }
    if (st == GW_OK) st = gw_body_sim_get_energy(sim, &eb);
    if (st == GW_OK) st = gw_body_sim_step(sim, ntot - nwin);
    if (st == GW_OK) st = gw_body_sim_get_energy(sim, &e0);
    for (size_t i = 0; i <= nwin && st == GW_OK; ++i) {
        if (i > 0) st = gw_body_sim_step(sim, 1);
        for (size_t u = 0; u < nu && st == GW_OK; ++u) {
            gw_unit_state x = {.struct_size = sizeof x};
            st = gw_body_sim_get_unit(sim, u, &x);
            const double pw = (double)x.pto_power;
            sum[u] += pw, sum2[u] += pw * pw;
            gwi_peak_push(&pk_p[u], pw);
            gwi_peak_push(&pk_e[u], fabs((double)x.precession));
            gwi_peak_push(&pk_m[u], fabs((double)x.motor_torque));
        }
        ++n;
    }
    if (st == GW_OK) st = gw_body_sim_get_energy(sim, &e1);
    gw_body_sim_free(sim);
    memset(o, 0, sizeof *o);
    o->torque = fmin(lin.torque, p->torque_max); /* the law saturates it */
    o->status = st;
    if (st != GW_OK) {
        o->mean = o->net = o->prec = o->ppeak = o->motor = o->resid = NAN;
        return st == GW_ENOMEM ? GW_ENOMEM : GW_OK;
    }
    {
        double ms = 0.0, f;
        o->mean = ((double)e1.pto_energy - (double)e0.pto_energy) / win;
        for (size_t u = 0; u < nu; ++u) ms += sum[u] / (double)n;
        f = ms != 0.0 ? o->mean / ms : 1.0; /* the sampled split of the exact mean */
        for (size_t u = 0; u < nu; ++u) {
            const double mu = f * sum[u] / (double)n, r2 = sum2[u] / (double)n;
            if (pb->regular) {
                const double b2 = 2.0 * (r2 - mu * mu);
                o->net += net_sine(mu, sqrt(fmax(b2, 0.0)), p->generator_efficiency);
            } else {
                const double s2 = r2 - 2.0 * mu * mu;
                o->net += net_gauss(mu, sqrt(fmax(s2, 0.0)), p->generator_efficiency);
            }
            o->prec = fmax(o->prec, pk_e[u].best);
            o->ppeak = fmax(o->ppeak, p->power_saturates ? fmin(pk_p[u].best, p->power_max) : pk_p[u].best);
            o->motor = fmax(o->motor, pk_m[u].best * fabs(w) / p->motor_efficiency);
        }
    }
    {
        const double in = (double)e1.excitation_work + (double)e1.external_work + (double)e1.motor_work;
        const double out = (double)e1.mechanical_energy - (double)eb.mechanical_energy + (double)e1.pto_energy +
                           (double)e1.radiated_energy + (double)e1.damping_loss + (double)e1.restoring_work +
                           (double)e1.endstop_loss + (double)e1.friction_loss + (double)e1.drag_loss;
        const double den = fmax(fabs((double)e1.excitation_work), fabs((double)e1.pto_energy));
        o->resid = den > 0.0 ? fabs(in - out) / den : 0.0;
    }
    return GW_OK;
}

/* all sea states of a six-DOF design in the time domain: this process's
   shard on the threads, then the combine */
typedef struct body_pool {
    const problem *pb;
    double j, w, L;
    const double *k, *c;
    size_t ngain, next, mine;
    sea_eval *o;
    gw_status fail;
    pthread_mutex_t mu;
} body_pool;

/* A worker's next sea state of this process's shard (the mine items are
   handed out through the counter next under mu), SIZE_MAX when none is left. */
static size_t next_sea(pthread_mutex_t *mu, size_t *next, size_t mine, const gw_design_params *p)
{
    size_t k;
    pthread_mutex_lock(mu);
    k = *next < mine ? (*next)++ : mine;
    pthread_mutex_unlock(mu);
    return k < mine ? p->shard_index + k * p->shard_count : SIZE_MAX;
}

static void *body_worker(void *arg)
{
    body_pool *bp = arg;
    for (;;) {
        const size_t s = next_sea(&bp->mu, &bp->next, bp->mine, bp->pb->p);
        if (s == SIZE_MAX) break;
        const size_t gi = bp->ngain == 1 ? 0 : s;
        gw_status st = td_one_body(bp->pb, s, bp->j, bp->w, bp->k[gi], bp->c[gi], bp->L, &bp->o[s]);
        if (st != GW_OK) {
            pthread_mutex_lock(&bp->mu);
            if (bp->fail == GW_OK) bp->fail = st;
            pthread_mutex_unlock(&bp->mu);
        }
    }
    return NULL;
}

static gw_status eval_td_body(problem *pb, double j, double w, const double *k, const double *c, double L,
                              size_t ngain, sea_eval *o)
{
    const gw_design_params *p = pb->p;
    body_pool bp;
    memset(&bp, 0, sizeof bp);
    memset(o, 0, pb->ns * sizeof *o); /* zero outside this shard: the shards combine by OR */
    bp.pb = pb, bp.j = j, bp.w = w, bp.L = L, bp.k = k, bp.c = c, bp.ngain = ngain, bp.o = o;
    bp.mine = pb->ns > p->shard_index ? (pb->ns - p->shard_index + p->shard_count - 1) / p->shard_count : 0;
    if (pthread_mutex_init(&bp.mu, NULL) != 0) return GW_ENOMEM;
    gwi_pool_run(p->threads, bp.mine, body_worker, &bp);
    pthread_mutex_destroy(&bp.mu);
    if (p->shard_count > 1) {
        if (bp.fail != GW_OK)
            for (size_t s = p->shard_index; s < pb->ns; s += p->shard_count) o[s].status = bp.fail;
        gw_status cs = p->combine(p->combine_user, o, pb->ns * sizeof *o);
        if (cs != GW_OK) return cs;
        for (size_t s = 0; s < pb->ns; ++s)
            if (!sea_eval_finite(&o[s])) {
                dlog(p, GW_ENONFINITE, "design: combine: sea state %zu comes back with status GW_OK and "
                     "a non-finite value", s);
                return GW_ENONFINITE;
            }
        for (size_t s = 0; s < pb->ns; ++s)
            if (o[s].status == GW_ENOMEM) return GW_ENOMEM;
        return GW_OK;
    }
    return bp.fail;
}

#ifdef GW_HAVE_NLOPT
/* One sea state in the time domain on the calling thread (reentrant; the
   schedule's refinement). */
static gw_status td_one(const problem *pb, size_t s, double j, double w, double k, double c, double L,
                        sea_eval *o)
{
    if (pb->p->body) return td_one_body(pb, s, j, w, k, c, L, o);
    td_setup t;
    gw_sweep_result r = {.struct_size = sizeof r};
    gw_status st;
    td_prepare(pb, j, w, L, &t);
    t.sp.threads = 1;
    t.sp.n_waves = 1, t.sp.waves = &pb->sea[s].wave, t.sp.wave_omega = &pb->sea[s].wp;
    t.sp.n_stiffness = 1, t.sp.stiffness = &k, t.sp.n_damping = 1, t.sp.damping = &c;
    st = gw_sweep_run_law(&t.sp, &t.law, &r, 1);
    if (st != GW_OK) return st;
    td_convert(pb, s, &r, j, w, k, c, o);
    return GW_OK;
}
#endif

/* All sea states in the time domain: one sweep (one PTO set) or one run per
   sea state (a schedule), this process's shard, then the combine. */
static gw_status eval_td(problem *pb, double j, double w, const double *k, const double *c, double L,
                         size_t ngain, sea_eval *o)
{
    const gw_design_params *p = pb->p;
    td_setup t;
    gw_status st;
    if (p->body) return eval_td_body(pb, j, w, k, c, L, ngain, o);
    td_prepare(pb, j, w, L, &t);
    double *wd = malloc(pb->ns * sizeof *wd);
    gw_wave *waves = malloc(pb->ns * sizeof *waves);
    if (!wd || !waves) {
        free(wd), free(waves);
        return GW_ENOMEM;
    }
    for (size_t s = 0; s < pb->ns; ++s) wd[s] = pb->sea[s].wp, waves[s] = pb->sea[s].wave;
    st = GW_OK;
    /* zero-filled so that the shards of several processes combine by OR */
    memset(pb->td, 0, pb->ns * sizeof *pb->td);
    for (size_t s = 0; s < pb->ns; ++s) pb->td[s].struct_size = sizeof pb->td[s]; /* the stride */
    if (ngain == 1) {
        t.sp.n_waves = pb->ns, t.sp.waves = waves, t.sp.wave_omega = wd;
        t.sp.n_stiffness = 1, t.sp.stiffness = k, t.sp.n_damping = 1, t.sp.damping = c;
        t.sp.shard_index = p->shard_index, t.sp.shard_count = p->shard_count;
        st = gw_sweep_run_law(&t.sp, &t.law, pb->td, pb->ns);
    } else {
        for (size_t s = 0; s < pb->ns && st == GW_OK; ++s) {
            if (s % p->shard_count != p->shard_index) continue;
            t.sp.n_waves = 1, t.sp.waves = &waves[s], t.sp.wave_omega = &wd[s];
            t.sp.n_stiffness = 1, t.sp.stiffness = &k[s], t.sp.n_damping = 1, t.sp.damping = &c[s];
            st = gw_sweep_run_law(&t.sp, &t.law, &pb->td[s], 1);
        }
    }
    free(wd), free(waves);
    /* every process must take part in the combine, even after a local failure:
       a failed shard is marked so that all processes see it */
    if (p->shard_count > 1) {
        if (st != GW_OK)
            for (size_t s = p->shard_index; s < pb->ns; s += p->shard_count) pb->td[s].status = st;
        gw_status cs = p->combine(p->combine_user, pb->td, pb->ns * sizeof *pb->td);
        if (cs != GW_OK) return cs;
        for (size_t s = 0; s < pb->ns; ++s)
            if (!sweep_result_finite(&pb->td[s])) {
                dlog(p, GW_ENONFINITE, "design: combine: sea state %zu comes back with status GW_OK and "
                     "a non-finite value", s);
                return GW_ENONFINITE;
            }
        st = GW_OK;
        for (size_t s = 0; s < pb->ns; ++s)
            if (pb->td[s].status == GW_ENOMEM) st = GW_ENOMEM;
    }
    if (st != GW_OK) return st;
    for (size_t s = 0; s < pb->ns; ++s)
        td_convert(pb, s, &pb->td[s], j, w, k[ngain == 1 ? 0 : s], c[ngain == 1 ? 0 : s], &o[s]);
    return GW_OK;
}

/* constraint values g <= 0 (relative), over the n sea-state records o[0..n) */
#define NCON 4
static void constraints(const problem *pb, const sea_eval *o, size_t n, double g[NCON])
{
    const gw_design_params *p = pb->p;
    double mp = 0, mt = 0, mw = 0, mm = 0;
    for (size_t s = 0; s < n; ++s) {
        if (o[s].status != GW_OK) {
            mp = mt = mw = mm = INFINITY;
            break;
        }
        mp = fmax(mp, o[s].prec), mt = fmax(mt, o[s].torque);
        mw = fmax(mw, o[s].ppeak), mm = fmax(mm, o[s].motor);
    }
    g[0] = isinf(p->precession_limit) ? -1.0 : mp / p->precession_limit - 1.0;
    /* the time domain saturates the torque at the rating: not a constraint there */
    g[1] = isinf(p->torque_max) || pb->stage == 2 ? -1.0 : mt / p->torque_max - 1.0;
    /* a saturating PTO holds its power rating: not a constraint then */
    g[2] = isinf(p->power_max) || p->power_saturates ? -1.0 : mw / p->power_max - 1.0;
    g[3] = isinf(p->motor_power_max) ? -1.0 : mm / p->motor_power_max - 1.0;
    for (int i = 0; i < NCON; ++i)
        if (isnan(g[i])) g[i] = INFINITY;
}

/* The body's margin: no eigenvalue right of the marginal band, no more
   eigenvalues in the band than the bare hull has (free surge, sway or yaw
   stay marginal; a gimbal that never re-centres is refused), and every other
   one with Re <= -d_req, d_req = min(min_decay_rate, half the bare hull's
   slowest decay): the units may not make the body drift back slower than
   that (docs/design.md). */
static double body_margin(const problem *pb, const gw_gyro_params *g, const gw_pto_params *pt, double *max_re)
{
    gw_unit_params us[GW_MAX_UNITS];
    double re[2 * GWI_NG_MAX + GW_BODY_MAX_RAD_ORDER], im[2 * GWI_NG_MAX + GW_BODY_MAX_RAD_ORDER];
    double scale = 0.0, top = -INFINITY, slow = -INFINITY, tol;
    size_t n = 0, nm = 0;
    body_units(pb->p, g, pt, us);
    if (gw_body_linear_eigenvalues(pb->p->body, us, pb->p->n_units, re, im, sizeof re / sizeof re[0], &n) !=
        GW_OK) {
        *max_re = NAN;
        return 1.0;
    }
    for (size_t i = 0; i < n; ++i) scale = fmax(scale, hypot(re[i], im[i]));
    tol = 1e-9 * (scale > 0.0 ? scale : 1.0);
    for (size_t i = 0; i < n; ++i) {
        top = fmax(top, re[i]);
        if (fabs(re[i]) <= tol) ++nm;
        else slow = fmax(slow, re[i]);
    }
    *max_re = top;
    if (top > tol) return 1.0 + top;
    if (nm > pb->body_nmarg) return 1.0;
    if (!(slow > -INFINITY)) return -1.0;
    return (slow + pb->body_dreq) / fmax(pb->body_dreq, 1.0);
}

static double stability_margin(const problem *pb, double j, double w, double k, double c, double *max_re)
{
    gw_gyro_params g = *pb->p->gyro;
    gw_pto_params pt;
    gw_linear_stability_result r;
    g.spin_inertia = j, g.transverse_inertia = pb->ratio * j, g.spin_speed = w;
    gw_pto_params_init(&pt);
    pt.stiffness = k, pt.damping = c;
    r.struct_size = sizeof r;
    gw_status st;
    if (pb->p->body) return body_margin(pb, &g, &pt, max_re);
    st = gw_linear_stability(pb->p->hull, &g, &pt, &r);
    if (st != GW_OK) {
        *max_re = NAN;
        return 1.0;
    }
    *max_re = r.max_real;
    if (r.verdict != GW_STABILITY_STABLE) return 1.0 + fmax(r.max_real, 0.0);
    /* <= 0 when Re(lambda) <= -min_decay_rate everywhere */
    return (r.max_real + pb->p->min_decay_rate) / fmax(pb->p->min_decay_rate, 1.0);
}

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
    eval_linear(pb, ic->s, ic->j, ic->w, k, c, &o);
    constraints(pb, &o, 1, g);
    for (int i = 0; i < NCON; ++i) pen += fmax(g[i], 0.0);
    pen += fmax(stability_margin(pb, ic->j, ic->w, k, c, &mre), 0.0);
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
    eval_linear(pb, ic->s, ic->j, ic->w, k, c, &o);
    constraints(pb, &o, 1, pc->g);
    pc->g[NCON] = stability_margin(pb, ic->j, ic->w, k, c, &mre);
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
static void inner_polish(const inner_ctx *ic, double *x)
{
    double lb[2] = {0, 0}, ub[2] = {1, 1}, y[2] = {x[0], x[1]}, f = 0, best;
    inner_pctx pc = {ic, {0, 0}, 0, {0}, 0};
    inner_con cc[NCON + 1];
    nlopt_opt o;
    best = inner_feasible_net(&pc, x);
    o = nlopt_create(NLOPT_LN_COBYLA, 2);
    if (!o) return;
    nlopt_set_lower_bounds(o, lb), nlopt_set_upper_bounds(o, ub);
    nlopt_set_min_objective(o, inner_plain_obj, &pc);
    for (int i = 0; i <= NCON; ++i) {
        cc[i].pc = &pc, cc[i].i = i;
        nlopt_add_inequality_constraint(o, inner_con_fn, &cc[i], 0.0);
    }
    nlopt_set_maxeval(o, 200);
    nlopt_set_xtol_rel(o, ic->pb->p->xtol_rel);
    nlopt_set_initial_step1(o, 0.05);
    if (nlopt_optimize(o, y, &f) > 0) {
        double v = inner_feasible_net(&pc, y);
        if (v > best) x[0] = y[0], x[1] = y[1];
    }
    nlopt_destroy(o);
}

/* reentrant: reads pb only (the sea states run on threads) */
static void inner_best(const problem *pb, size_t s, double j, double w, double *k, double *c)
{
    inner_ctx ic = {pb, s, j, w};
    double x[2] = {0.5, 0.5}, f = 0, xg[2];
    double lb[2] = {0, 0}, ub[2] = {1, 1};
    nlopt_opt o = nlopt_create(NLOPT_GN_DIRECT_L, 2);
    if (o) {
        nlopt_set_lower_bounds(o, lb), nlopt_set_upper_bounds(o, ub);
        nlopt_set_min_objective(o, inner_obj, &ic);
        nlopt_set_maxeval(o, 150);
        (void)nlopt_optimize(o, x, &f);
        nlopt_destroy(o);
    }
    xg[0] = x[0], xg[1] = x[1];
    o = nlopt_create(NLOPT_LN_BOBYQA, 2);
    if (o) {
        nlopt_set_lower_bounds(o, lb), nlopt_set_upper_bounds(o, ub);
        nlopt_set_min_objective(o, inner_obj, &ic);
        nlopt_set_maxeval(o, 200);
        nlopt_set_xtol_rel(o, pb->p->xtol_rel);
        double f2 = f;
        if (nlopt_optimize(o, x, &f2) < 0 || !(f2 <= f)) x[0] = xg[0], x[1] = xg[1];
        else f = f2;
        nlopt_destroy(o);
    }
    inner_polish(&ic, x);
    gains_of(pb, j, w, x, k, c);
}

/* every sea state's inner problem for the device (j, w), on threads */
typedef struct inner_pool {
    const problem *pb;
    double j, w, *ks, *cs;
    size_t next;
    pthread_mutex_t mu;
} inner_pool;

static void *inner_worker(void *arg)
{
    inner_pool *ip = arg;
    for (;;) {
        size_t s;
        pthread_mutex_lock(&ip->mu);
        s = ip->next++;
        pthread_mutex_unlock(&ip->mu);
        if (s >= ip->pb->ns) break;
        inner_best(ip->pb, s, ip->j, ip->w, &ip->ks[s], &ip->cs[s]);
    }
    return NULL;
}

static void inner_all(const problem *pb, double j, double w, double *ks, double *cs)
{
    inner_pool ip;
    memset(&ip, 0, sizeof ip);
    ip.pb = pb, ip.j = j, ip.w = w, ip.ks = ks, ip.cs = cs;
    if (pb->p->threads == 1 || pthread_mutex_init(&ip.mu, NULL) != 0) {
        for (size_t s = 0; s < pb->ns; ++s) inner_best(pb, s, j, w, &ks[s], &cs[s]);
        return;
    }
    gwi_pool_run(pb->p->threads, pb->ns, inner_worker, &ip);
    pthread_mutex_destroy(&ip.mu);
}
#endif

/* evaluate a full design (linear or time domain) into per-sea records */
static gw_status eval_design(problem *pb, int stage, double j, double w, const double *k, const double *c,
                             double L, size_t ngain, sea_eval *o)
{
    if (stage == 2) return eval_td(pb, j, w, k, c, L, ngain, o);
    for (size_t s = 0; s < pb->ns; ++s) eval_linear(pb, s, j, w, k[ngain == 1 ? 0 : s], c[ngain == 1 ? 0 : s], &o[s]);
    return GW_OK;
}

static double total_net(const problem *pb, const sea_eval *o)
{
    double t = 0;
    for (size_t s = 0; s < pb->ns; ++s) t += pb->sea[s].p * o[s].net;
    return t;
}

/* ---- write the outputs -------------------------------------------------------------- */
static void write_outputs(problem *pb, int stage, double j, double w, const double *k, const double *c,
                          const double *ls, size_t ngain, const sea_eval *o, const sea_eval *lin,
                          double lin_opt, gw_design_result *out, gw_design_sea *seas, size_t evl, size_t evt)
{
    const gw_design_params *p = pb->p;
    gw_design_result r;
    double absorbed = 0, maxp = 0, maxre = -INFINITY, kk = 0, cc = 0, ll = 0, res = 0, g[NCON];
    memset(&r, 0, sizeof r);
    for (size_t s = 0; s < pb->ns; ++s) {
        double mre;
        size_t gi = ngain == 1 ? 0 : s;
        (void)stability_margin(pb, j, w, k[gi], c[gi], &mre);
        maxre = fmax(maxre, mre);
        absorbed += pb->sea[s].p * o[s].mean;
        maxp = fmax(maxp, o[s].prec);
        res = fmax(res, o[s].resid);
        kk += pb->sea[s].p * k[gi], cc += pb->sea[s].p * c[gi], ll += pb->sea[s].p * ls[gi];
    }
    r.struct_size = out->struct_size;
    r.spin_inertia = j, r.spin_speed = w, r.transverse_inertia = pb->ratio * j;
    /* one set: the gains themselves (a weighted mean of equal values is not exact) */
    r.stiffness = ngain == 1 ? k[0] : kk, r.damping = ngain == 1 ? c[0] : cc;
    r.setting = ngain == 1 ? ls[0] : ll;
    r.max_energy_residual = res;
    if (stage == 2 && res > GWI_RESID_NOTE)
        dlog(p, GW_OK, "design: a time-domain run closes its energy balance only to %.3g (relative): its "
             "figures are that uncertain; a smaller dt helps (stiff damping, saturation kinks, end stops)", res);
    r.mean_net_power = total_net(pb, o);
    r.aep_kwh = r.mean_net_power * GWI_HOURS_PER_YEAR / 1000.0;
    r.mean_absorbed_power = absorbed;
    r.mean_net_power_linear = total_net(pb, lin);
    r.linear_optimum_power = lin_opt;
    r.mean_flux = pb->flux;
    r.capture_width = pb->flux > 0 ? absorbed / pb->flux : 0.0;
    r.max_precession = maxp;
    {
        int saved = pb->stage;
        pb->stage = stage;
        constraints(pb, o, pb->ns, g);
        pb->stage = saved;
        /* the torque rating in the time domain: active if the linear estimate reaches it */
        if (stage == 2 && !isinf(p->torque_max)) {
            double mt = 0;
            for (size_t s = 0; s < pb->ns; ++s) mt = fmax(mt, lin[s].torque);
            g[1] = mt / p->torque_max - 1.0;
        }
    }
    if (p->power_saturates && !isinf(p->power_max)) {
        /* a saturating rating is active when some sea state reaches it */
        double mw = 0;
        for (size_t s = 0; s < pb->ns; ++s) mw = fmax(mw, o[s].ppeak);
        g[2] = mw / p->power_max - 1.0;
    }
    for (int i = 0; i < NCON; ++i)
        if (g[i] > -GWI_ACTIVE_TOL) r.active |= 1u << i;
    if (pb->free_l && stage == 2)
        for (size_t i = 0; i < ngain; ++i)
            if (ls[i] - pb->l_lo < GWI_ACTIVE_TOL * (pb->l_hi - pb->l_lo) ||
                pb->l_hi - ls[i] < GWI_ACTIVE_TOL * (pb->l_hi - pb->l_lo))
                r.active |= GW_DESIGN_ACTIVE_SETTING;
    if (pb->w_hi > pb->w_lo && w >= pb->w_hi * (1 - GWI_ACTIVE_TOL)) r.active |= GW_DESIGN_ACTIVE_SPEED;
    if (pb->j_hi > pb->j_lo && (j >= pb->j_hi * (1 - GWI_ACTIVE_TOL) || j <= pb->j_lo * (1 + GWI_ACTIVE_TOL)))
        r.active |= GW_DESIGN_ACTIVE_INERTIA;
    for (size_t i = 0; i < ngain; ++i) {
        double h2 = (j * w) * (j * w), cs = pb->c_scaled ? c[i] / h2 : c[i];
        double kr = pb->k_hi - pb->k_lo, cr = pb->c_hi - pb->c_lo;
        if ((kr > 0 && (k[i] - pb->k_lo < GWI_ACTIVE_TOL * kr || pb->k_hi - k[i] < GWI_ACTIVE_TOL * kr)) ||
            (cr > 0 && (cs - pb->c_lo < GWI_ACTIVE_TOL * cr || pb->c_hi - cs < GWI_ACTIVE_TOL * cr)))
            r.active |= GW_DESIGN_ACTIVE_GAINS;
    }
    r.refined = stage == 2;
    r.max_real_eig = maxre;
    r.evaluations_linear = evl;
    r.evaluations_time = evt;
    memcpy(out, &r, out->struct_size < sizeof r ? out->struct_size : sizeof r);
    if (seas) {
        const size_t stride = seas[0].struct_size;
        for (size_t s = 0; s < pb->ns; ++s) {
            gw_design_sea e;
            gw_design_sea *dst = (gw_design_sea *)(void *)((unsigned char *)seas + s * stride);
            size_t gi = ngain == 1 ? 0 : s;
            memset(&e, 0, sizeof e);
            e.struct_size = stride;
            e.hs = pb->sea[s].hs, e.tp = pb->sea[s].tp, e.probability = pb->sea[s].p;
            e.stiffness = k[gi], e.damping = c[gi];
            e.absorbed_power = o[s].mean;
            e.net_power = o[s].net;
            e.net_power_linear = lin[s].net;
            e.flux = pb->sea[s].flux;
            e.capture_width = e.flux > 0 ? o[s].mean / e.flux : 0.0;
            e.precession = o[s].prec;
            e.peak_torque = o[s].torque;
            e.peak_power = o[s].ppeak;
            e.motor_peak_power = o[s].motor;
            e.status = o[s].status;
            e.setting = ls[gi];
            e.energy_residual = o[s].resid;
            memcpy(dst, &e, stride < sizeof e ? stride : sizeof e);
        }
    }
}

static gw_status check_outputs(const problem *pb, const gw_design_result *out, const gw_design_sea *seas,
                               size_t cap)
{
    if (!out || out->struct_size < sizeof(size_t)) return GW_EINVAL;
    if (seas) {
        size_t stride = seas[0].struct_size;
        if (stride < sizeof(size_t) || stride % sizeof(double) != 0 || cap < pb->ns) return GW_EINVAL;
        for (size_t s = 1; s < pb->ns; ++s)
            if (((const gw_design_sea *)(const void *)((const unsigned char *)seas + s * stride))->struct_size !=
                stride)
                return GW_EINVAL;
    }
    return GW_OK;
}

gw_status gw_design_evaluate(const gw_design_params *p, double spin_inertia, double spin_speed,
                             size_t n_gains, const double *stiffness, const double *damping, int stage,
                             gw_design_result *out, gw_design_sea *seas, size_t cap)
{
    problem pb;
    gw_status st;
    sea_eval *o = NULL, *lin = NULL;
    double *ls = NULL;
    if (!stiffness || !damping || (stage != GW_DESIGN_STAGE_LINEAR && stage != GW_DESIGN_STAGE_TIME_DOMAIN))
        return GW_EINVAL;
    if (!isfinite(spin_inertia) || !isfinite(spin_speed)) return GW_ENONFINITE;
    if (!(spin_inertia > 0.0)) return GW_EINVAL;
    st = problem_setup(p, &pb);
    if (st != GW_OK) return st;
    p = pb.p; /* the copy (any accepted layout) */
    st = check_outputs(&pb, out, seas, cap);
    if (st == GW_OK && n_gains != 1 && n_gains != pb.ns) {
        dlog(p, GW_EINVAL, "design evaluate: n_gains %zu: 1 or the scatter's %zu sea states", n_gains, pb.ns);
        st = GW_EINVAL;
    }
    for (size_t i = 0; st == GW_OK && i < n_gains; ++i) {
        double mre;
        if (!isfinite(stiffness[i]) || !isfinite(damping[i])) {
            dlog(p, GW_ENONFINITE, "design evaluate: stiffness[%zu] %g or damping[%zu] %g is not finite", i,
                 stiffness[i], i, damping[i]);
            st = GW_ENONFINITE;
        } else if (damping[i] < 0.0) {
            dlog(p, GW_EINVAL, "design evaluate: damping[%zu] %g < 0", i, damping[i]);
            st = GW_EINVAL;
        } else if (stability_margin(&pb, spin_inertia, spin_speed, stiffness[i], damping[i], &mre) >= 1.0) {
            dlog(p, GW_EUNSTABLE, "design: gains k %g, c %g are not stable (max Re lambda %g 1/s)",
                 stiffness[i], damping[i], mre);
            st = GW_EUNSTABLE;
        }
    }
    if (st == GW_OK) {
        o = calloc(pb.ns, sizeof *o);
        lin = calloc(pb.ns, sizeof *lin);
        ls = malloc(n_gains * sizeof *ls);
        if (!o || !lin || !ls) st = GW_ENOMEM;
        else
            for (size_t i = 0; i < n_gains; ++i) ls[i] = pb.l0;
    }
    if (st == GW_OK) st = eval_design(&pb, 1, spin_inertia, spin_speed, stiffness, damping, pb.l0, n_gains, lin);
    if (st == GW_OK && stage == 2) {
        pb.stage = 2;
        st = eval_design(&pb, 2, spin_inertia, spin_speed, stiffness, damping, pb.l0, n_gains, o);
    } else if (st == GW_OK) {
        memcpy(o, lin, pb.ns * sizeof *o);
    }
    if (st == GW_OK)
        write_outputs(&pb, stage, spin_inertia, spin_speed, stiffness, damping, ls, n_gains, o, lin,
                      total_net(&pb, lin), out, seas, 0, stage == 2 ? 1 : 0);
    free(o), free(lin), free(ls);
    problem_free(&pb);
    return st;
}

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
    if (cx->last_valid && memcmp(cx->last_x, x, (size_t)d * sizeof *x) == 0) return total_net(pb, cx->o);
    if (pb->p->pto_mode == GW_DESIGN_PTO_SCHEDULE) {
        ngain = pb->ns;
        inner_all(pb, q.j, q.w, cx->ks, cx->cs);
        cx->cons[NCON] = -1.0;
        for (size_t s = 0; s < pb->ns; ++s)
            cx->cons[NCON] = fmax(cx->cons[NCON], stability_margin(pb, q.j, q.w, cx->ks[s], cx->cs[s], &mre));
    } else {
        cx->ks[0] = q.k, cx->cs[0] = q.c;
        cx->cons[NCON] = stability_margin(pb, q.j, q.w, q.k, q.c, &mre);
    }
    st = eval_design(pb, pb->stage, q.j, q.w, cx->ks, cx->cs, q.L, ngain, cx->o);
    if (st != GW_OK) {
        if (pb->fail == GW_OK) pb->fail = st;
        for (int i = 0; i <= NCON; ++i) cx->cons[i] = INFINITY;
        cx->last_valid = 0;
        return -INFINITY;
    }
    constraints(pb, cx->o, pb->ns, cx->cons);
    net = total_net(pb, cx->o);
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
        dlog(pb->p, GW_ENOCONV, "design: NLopt local stage failed (%d)", (int)res);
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
} sched_rec;

typedef struct sched_pool {
    const problem *pb;
    double j, w;
    const double *k0, *c0; /* the stage-1 schedule */
    sched_rec *rec;
    size_t next, done, mine;
    pthread_mutex_t mu;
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
    st = td_one(pb, sc->s, q.j, q.w, q.k, q.c, q.L, &sc->o);
    ++sc->evals;
    memcpy(sc->last_x, x, sc->dim * sizeof *x);
    sc->last_valid = 1;
    if (st != GW_OK) {
        if (sc->fail == GW_OK) sc->fail = st;
        for (int i = 0; i <= NCON; ++i) sc->cons[i] = INFINITY;
        sc->o.net = -INFINITY;
        return -INFINITY;
    }
    constraints(pb, &sc->o, 1, sc->cons);
    sc->cons[NCON] = stability_margin(pb, q.j, q.w, q.k, q.c, &mre);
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
            if (sc.fail == GW_OK && res < 0 && res != NLOPT_ROUNDOFF_LIMITED && res != NLOPT_FORCED_STOP)
                sc.fail = GW_ENOCONV;
        }
    }
    *rec = sc.best;
    rec->evals = sc.evals;
    rec->fail = sc.fail;
}

static void *sched_worker(void *arg)
{
    sched_pool *sp = arg;
    const gw_design_params *p = sp->pb->p;
    for (;;) {
        const size_t s = next_sea(&sp->mu, &sp->next, sp->mine, p);
        if (s == SIZE_MAX) break;
        sched_refine_one(sp, s, &sp->rec[s]);
        pthread_mutex_lock(&sp->mu);
        sp->done++;
        if (p->progress) p->progress(p->progress_user, 2, sp->done, sp->mine);
        pthread_mutex_unlock(&sp->mu);
    }
    return NULL;
}

/* Stage 2 of a schedule: rec[s] for every sea state (this process computes
   its shard on p->threads threads; the combine gives every process all). */
static gw_status sched_refine(problem *pb, double j, double w, const double *k0, const double *c0,
                              sched_rec *rec)
{
    const gw_design_params *p = pb->p;
    sched_pool sp;
    gw_status st = GW_OK;
    memset(rec, 0, pb->ns * sizeof *rec);
    memset(&sp, 0, sizeof sp);
    sp.pb = pb, sp.j = j, sp.w = w, sp.k0 = k0, sp.c0 = c0, sp.rec = rec;
    sp.mine = pb->ns > p->shard_index ? (pb->ns - p->shard_index + p->shard_count - 1) / p->shard_count : 0;
    if (pthread_mutex_init(&sp.mu, NULL) != 0) return GW_ENOMEM;
    gwi_pool_run(p->threads, sp.mine, sched_worker, &sp);
    pthread_mutex_destroy(&sp.mu);
    if (p->shard_count > 1) {
        gw_status cs = p->combine(p->combine_user, rec, pb->ns * sizeof *rec);
        if (cs != GW_OK) return cs;
        for (size_t s = 0; s < pb->ns; ++s)
            if (rec[s].fail == GW_OK && rec[s].feasible && (!isfinite(rec[s].k) || !isfinite(rec[s].c) || !isfinite(rec[s].L) ||
                                         !sea_eval_finite(&rec[s].o))) {
                dlog(p, GW_ENONFINITE, "design: combine: sea state %zu comes back with a non-finite "
                     "schedule or result", s);
                return GW_ENONFINITE;
            }
    }
    for (size_t s = 0; s < pb->ns; ++s)
        if (rec[s].fail != GW_OK && st == GW_OK) st = rec[s].fail;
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
    st = problem_setup(p, &pb);
    if (st != GW_OK) return st;
    p = pb.p; /* the copy (any accepted layout) */
    st = check_outputs(&pb, out, seas, cap);
    if (st != GW_OK) {
        problem_free(&pb);
        return st;
    }
    ngain = p->pto_mode == GW_DESIGN_PTO_SCHEDULE ? pb.ns : 1;
    memset(&cx, 0, sizeof cx);
    cx.pb = &pb;
    cx.o = calloc(pb.ns, sizeof *cx.o);
    cx.best_o = calloc(pb.ns, sizeof *cx.best_o);
    lin = calloc(pb.ns, sizeof *lin);
    ls = malloc(ngain * sizeof *ls);
    cx.ks = calloc(ngain, sizeof *cx.ks), cx.cs = calloc(ngain, sizeof *cx.cs);
    cx.best_ks = calloc(ngain, sizeof *cx.ks), cx.best_cs = calloc(ngain, sizeof *cx.cs);
    if (!cx.o || !cx.best_o || !lin || !ls || !cx.ks || !cx.cs || !cx.best_ks || !cx.best_cs) st = GW_ENOMEM;
    else
        for (size_t i = 0; i < ngain; ++i) ls[i] = pb.l0;
    pb.free_j = pb.j_hi > pb.j_lo;
    pb.free_w = pb.w_hi > pb.w_lo;
    pb.dim = pb.free_j + pb.free_w + (p->pto_mode == GW_DESIGN_PTO_ONE ? 2 : 0);
    pb.stage = 1;
    pb.budget = (size_t)p->global_evals + p->local_evals;

    if (st == GW_OK && pb.dim == 0) {
        /* schedule with a fixed device: one evaluation */
        (void)outer_eval(&cx, x);
        st = pb.fail;
    } else if (st == GW_OK) {
        if (p->global_evals > 0) {
            double lb[5] = {0, 0, 0, 0, 0}, ub[5] = {1, 1, 1, 1, 1}, f = 0;
            nlopt_opt o = nlopt_create(NLOPT_GN_DIRECT_L, (unsigned)pb.dim);
            if (!o) st = GW_ENOMEM;
            else {
                nlopt_set_lower_bounds(o, lb);
                nlopt_set_upper_bounds(o, ub);
                nlopt_set_min_objective(o, obj_penalised, &cx);
                nlopt_set_maxeval(o, (int)p->global_evals);
                (void)nlopt_optimize(o, x, &f);
                nlopt_destroy(o);
                st = pb.fail;
            }
            if (st == GW_OK && pb.have_best) memcpy(x, pb.best_x, sizeof x);
        }
        if (st == GW_OK && p->local_evals > 0) st = local_stage(&cx, x, p->local_evals, 0.05, 1);
    }
    if (st == GW_OK && !pb.have_best) {
        dlog(p, GW_EINVAL, "design: infeasible: no stable design within the bounds meets the constraints "
             "(%zu linear evaluations)", pb.nevals_total_lin);
        st = GW_EINVAL;
    }
    point q = {0, 0, 0, 0, NAN};
    if (st == GW_OK) {
        memcpy(lin_x, pb.best_x, sizeof lin_x);
        q = decode(&pb, lin_x);
        if (p->pto_mode == GW_DESIGN_PTO_ONE) cx.best_ks[0] = q.k, cx.best_cs[0] = q.c;
        memcpy(cx.ks, cx.best_ks, ngain * sizeof *cx.ks);
        memcpy(cx.cs, cx.best_cs, ngain * sizeof *cx.cs);
        st = eval_design(&pb, 1, q.j, q.w, cx.ks, cx.cs, q.L, ngain, lin);
        lin_opt = total_net(&pb, lin);
        dlog(p, GW_OK, "design: linear optimum %.6g W (J %g kg m^2, speed %g rad/s) after %zu evaluations",
             lin_opt, q.j, q.w, pb.nevals_total_lin);
    }
    if (st == GW_OK && p->refine && p->pto_mode == GW_DESIGN_PTO_ONE) {
        /* stage 2: time-domain refinement from the linear optimum (the
           setting, when free, starts at l0) */
        pb.stage = 2;
        pb.have_best = 0;
        pb.nevals = 0;
        pb.budget = p->refine_evals;
        pb.dim += pb.free_l;
        cx.last_valid = 0;
        memcpy(x, lin_x, sizeof x);
        if (pb.free_l) x[pb.dim - 1] = (pb.l0 - pb.l_lo) / (pb.l_hi - pb.l_lo);
        (void)outer_eval(&cx, x); /* the start point */
        st = pb.fail;
        if (st == GW_OK && p->refine_evals > 1) st = local_stage(&cx, x, p->refine_evals - 1, 0.02, 0);
        if (st == GW_OK && !pb.have_best) {
            dlog(p, GW_EINVAL, "design: infeasible in the time domain: no evaluated design met every "
                 "constraint (%zu runs of all sea states)", pb.nevals_td);
            st = GW_EINVAL;
        }
        if (st == GW_OK) {
            sea_eval *lin2 = calloc(pb.ns, sizeof *lin2);
            q = decode(&pb, pb.best_x);
            cx.best_ks[0] = q.k, cx.best_cs[0] = q.c, ls[0] = q.L;
            if (!lin2) st = GW_ENOMEM;
            else {
                /* the best point's sea states were kept: no re-run */
                (void)eval_design(&pb, 1, q.j, q.w, cx.best_ks, cx.best_cs, q.L, 1, lin2);
                write_outputs(&pb, 2, q.j, q.w, cx.best_ks, cx.best_cs, ls, 1, cx.best_o, lin2, lin_opt, out,
                              seas, pb.nevals_total_lin, pb.nevals_td);
                free(lin2);
            }
        }
    } else if (st == GW_OK && p->refine) {
        /* stage 2 of a schedule: each sea state's gains at the stage-1 device */
        sched_rec *rec = calloc(pb.ns, sizeof *rec);
        sea_eval *lin2 = calloc(pb.ns, sizeof *lin2);
        size_t evt = 0, bad = pb.ns;
        pb.stage = 2;
        if (!rec || !lin2) st = GW_ENOMEM;
        else st = sched_refine(&pb, q.j, q.w, cx.best_ks, cx.best_cs, rec);
        if (st == GW_OK) {
            for (size_t s = 0; s < pb.ns; ++s) {
                evt += rec[s].evals;
                if (!rec[s].feasible && bad == pb.ns) bad = s;
                cx.best_ks[s] = rec[s].k, cx.best_cs[s] = rec[s].c, ls[s] = rec[s].L;
                cx.o[s] = rec[s].o;
            }
            if (bad < pb.ns) {
                dlog(p, GW_EINVAL, "design: infeasible in the time domain: no evaluated gains of sea state "
                     "%zu (Hs %g m, Tp %g s) met every constraint (%zu runs)", bad, pb.sea[bad].hs,
                     pb.sea[bad].tp, rec[bad].evals);
                st = GW_EINVAL;
            }
        }
        if (st == GW_OK) {
            (void)eval_design(&pb, 1, q.j, q.w, cx.best_ks, cx.best_cs, pb.l0, ngain, lin2);
            write_outputs(&pb, 2, q.j, q.w, cx.best_ks, cx.best_cs, ls, ngain, cx.o, lin2, lin_opt, out, seas,
                          pb.nevals_total_lin, evt);
        }
        free(rec), free(lin2);
    } else if (st == GW_OK) {
        write_outputs(&pb, 1, q.j, q.w, cx.best_ks, cx.best_cs, ls, ngain, lin, lin, lin_opt, out, seas,
                      pb.nevals_total_lin, 0);
    }
    free(cx.o), free(cx.best_o), free(lin), free(ls), free(cx.ks), free(cx.cs), free(cx.best_ks),
        free(cx.best_cs);
    problem_free(&pb);
    return st;
}
#endif
