/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Design for a site (design_impl.h gives the map of the module's files): the
 * parameters (defaults, accepted layouts, checks) and the problem, precomputed
 * from them (every sea state's wave, hull impedance and absorption bound, the
 * variable bounds).
 */
#include <complex.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "design/design_impl.h"
#include "analysis/body_lin.h"
#include "analysis/eqlin.h"
#include "pto/pto_internal.h"
#include "sweep/pool.h"
#include <lapacke.h>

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

/* the body's quadratic damping on an active DOF */
int gwi_design_body_has_drag(const gw_design_params *p)
{
    for (int i = 0; i < 6; ++i)
        if ((p->body->dof_mask & (1u << i)) && p->body_quadratic_damping[i] > 0.0) return 1;
    return 0;
}

/* A combine callback returns the records of every shard: what it returns is
   input, checked like any other (a NaN or an Inf in a record that says
   GW_OK is GW_ENONFINITE, never passed on as a result). */
int gwi_design_sea_eval_finite(const sea_eval *o)
{
    return o->status != GW_OK ||
           (isfinite(o->mean) && isfinite(o->net) && isfinite(o->prec) && isfinite(o->torque) &&
            isfinite(o->ppeak) && isfinite(o->motor) && isfinite(o->resid));
}
void gwi_design_problem_free(problem *pb)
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
void gwi_design_body_units(const gw_design_params *p, const gw_gyro_params *g, const gw_pto_params *pto,
                       gw_unit_params *us)
{
    for (size_t u = 0; u < p->n_units; ++u) {
        (void)gw_unit_params_init(&us[u]);
        us[u].gyro = g, us[u].pto = pto;
        if (p->mounts) memcpy(us[u].mount, p->mounts + 9 * u, sizeof us[u].mount);
    }
}

/* a body's inputs besides the body itself: the units, the RAO (logged here) */
gw_status gwi_design_body_check_inputs(const gw_design_params *p)
{
    gw_unit_params us[GW_MAX_UNITS];
    gw_status st;
    if (p->n_units < 1 || p->n_units > GW_MAX_UNITS) {
        GWI_DLOG(p, GW_ESIZE, "design params: n_units %zu: 1..GW_MAX_UNITS (%d)", (size_t)p->n_units, GW_MAX_UNITS);
        return GW_ESIZE;
    }
    if (p->describing_function) {
        GWI_DLOG(p, GW_EINVAL, "design: the describing-function rule is pitch-only (not with a body)");
        return GW_EINVAL;
    }
    gwi_design_body_units(p, p->gyro, NULL, us);
    for (size_t u = 0; u < p->n_units; ++u)
        if ((st = gw_unit_params_check(&us[u])) != GW_OK) {
            GWI_DLOG(p, st, "design params: unit %zu (gyro with mounts[%zu]) is refused by gw_unit_params_check (%s)",
                 u, u, gw_status_name(st));
            return st;
        }
    if (p->rao_n < 2 || !p->rao_omega || !p->rao_re || !p->rao_im) {
        GWI_DLOG(p, GW_EINVAL, "design: a body needs its excitation RAO (rao_n >= 2, rao_omega, rao_re, rao_im)");
        return GW_EINVAL;
    }
    for (size_t i = 0; i < p->rao_n; ++i) {
        if (!isfinite(p->rao_omega[i])) {
            GWI_DLOG(p, GW_ENONFINITE, "design params: rao_omega[%zu] is not finite", i);
            return GW_ENONFINITE;
        }
        if (!(p->rao_omega[i] > 0.0) || (i > 0 && !(p->rao_omega[i] > p->rao_omega[i - 1]))) {
            GWI_DLOG(p, GW_EINVAL, "design params: rao_omega[%zu] = %g: > 0 and strictly increasing", i,
                 p->rao_omega[i]);
            return GW_EINVAL;
        }
        for (int d = 0; d < 6; ++d)
            if (!isfinite(p->rao_re[6 * i + d]) || !isfinite(p->rao_im[6 * i + d])) {
                GWI_DLOG(p, GW_ENONFINITE, "design params: rao_re/rao_im[%zu] (omega %g, DOF %d) is not finite",
                     6 * i + (size_t)d, p->rao_omega[i], d + 1);
                return GW_ENONFINITE;
            }
    }
    return GW_OK;
}

/* Every refusal names the field and why in the log (issues 20, 22). */
#define BAD(st_, ...)                                                                              \
    do {                                                                                           \
        GWI_DLOG(p, (st_), "design params: " __VA_ARGS__);                                             \
        return (st_);                                                                              \
    } while (0)

/* a pitch-only hull's inputs besides the hull: an excitation (logged here) */
gw_status gwi_design_pitch_check_inputs(const gw_design_params *p)
{
    if (!p->rao && !finite_pos(p->excitation_flat)) {
        GWI_DLOG(p, GW_EINVAL, "design: no excitation: set rao or excitation_flat > 0");
        return GW_EINVAL;
    }
    return GW_OK;
}

static gw_status check_params(const gw_design_params *p)
{
    gw_status st;
    if (!p->hull && !p->body) BAD(GW_EINVAL, "hull and body are both NULL: set one");
    if (!p->gyro) BAD(GW_EINVAL, "gyro is NULL");
    if (!p->scatter) BAD(GW_EINVAL, "scatter is NULL");
    const gwi_design_hull_ops *ops = gwi_design_hull_of(p);
    st = ops->check(p);
    if (st != GW_OK) BAD(st, "%s is refused by its check (%s)", ops->name, gw_status_name(st));
    GWI_TRY(ops->check_inputs(p));
    st = gw_gyro_params_check(p->gyro);
    if (st != GW_OK) BAD(st, "gyro is refused by gw_gyro_params_check (%s)", gw_status_name(st));
    if (p->sea_kind != GW_DESIGN_SEA_SPECTRUM && p->sea_kind != GW_DESIGN_SEA_REGULAR)
        BAD(GW_EINVAL, "sea_kind %d is not a gw_design_sea_kind", p->sea_kind);
    if (p->pto_mode != GW_DESIGN_PTO_ONE && p->pto_mode != GW_DESIGN_PTO_SCHEDULE)
        BAD(GW_EINVAL, "pto_mode %d is not a gw_design_pto_mode", p->pto_mode);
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
        GWI_DLOG(p, GW_EINVAL, "design: precession limit setting range [%g, %g] is empty or not positive",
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
        GWI_DLOG(p, GW_EINVAL, "design: %s range [%g, %g] is empty or not positive", what, lo, hi);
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
            while (pd > GWI_M_PI) pd -= 2.0 * GWI_M_PI;
            while (pd <= -GWI_M_PI) pd += 2.0 * GWI_M_PI;
            *x = ((1 - t) * cabs(a) + t * cabs(b)) * cexp(I * (pa + t * pd));
            return GW_OK;
        }
    return GW_ESIZE;
}

/* sea state s of a six-DOF design: the wave components (gw_body_sea_wave, or
   one regular component), their phasors and K(jw), the flux and a reference
   power sum_i sum_d |F_d|^2 / (8 R_dd) (R = Re K + B_v on the active DOFs:
   the absorption bound of each DOF alone) for the scaling */
gw_status gwi_design_body_sea(const problem *pb, size_t s, sea_data *d)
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
        for (int k = 0; k < 6; ++k) {
            double complex x = 0;
            GWI_TRY(body_rao_at(p, k, d->wp, &x));
            d->bamp[k] = (gw_real)(0.5 * d->hs * cabs(x));
            d->bph[k] = (gw_real)carg(x);
        }
        d->bwave = (gw_body_wave){sizeof d->bwave, 1, d->bom, d->bamp, d->bph};
        d->flux = GWI_RHO_DEFAULT * GWI_G_DEFAULT * GWI_G_DEFAULT * d->hs * d->hs * d->tp / (32.0 * GWI_M_PI);
    } else {
        gw_sea_params sp;
        gw_sea_params_init(&sp);
        sp.spectrum = p->spectrum, sp.gamma = p->gamma;
        sp.hs = d->hs, sp.tp = d->tp, sp.components = d->n;
        sp.omega_min = p->band_low * d->wp, sp.omega_max = p->band_high * d->wp;
        sp.seed = p->seed + s;
        GWI_TRY(gw_body_sea_wave(&sp, p->rao_n, p->rao_omega, p->rao_re, p->rao_im, d->bom, d->bamp, d->bph,
                                 d->n, &d->bwave));
        st = gw_sea_energy_flux(&sp, GWI_RHO_DEFAULT, GWI_G_DEFAULT, &d->flux);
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
        if (b->radiation) GWI_TRY(gwi_body_radiation_kernel(b->radiation, d->w[i], K));
        else memset(K, 0, 36 * sizeof *K);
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
gw_status gwi_design_body_zeff(const problem *pb, const gw_gyro_params *g, double w, double *re, double *im)
{
    const gw_design_params *p = pb->p;
    gw_unit_params us[GW_MAX_UNITS];
    gwi_body_lin L;
    double complex K[36], Z[36], y[6], Y = 0.0;
    const double complex sw = I * w;
    lapack_int ipiv[6];
    int coupled = 0;
    gwi_design_body_units(p, g, NULL, us);
    GWI_TRY(gwi_body_lin_build(p->body, us, p->n_units, &L, 0));
    if (p->body->radiation) GWI_TRY(gwi_body_radiation_kernel(p->body->radiation, w, K));
    else memset(K, 0, sizeof K);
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
        GWI_DLOG(p, GW_EINVAL, "design: the first unit's input axis has no active rotation of the body");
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

/* problem setup, step 1: the caller's params (any accepted layout) copied and
   checked, the setting, inertia and speed ranges, the rim-speed cap */
static gw_status setup_ranges(const gw_design_params *src, problem *pb)
{
    const gw_gyro_params *g;
    const gw_design_params *p;
    memset(pb, 0, sizeof *pb);
    (void)gw_design_params_init(&pb->pc);
    GWI_TRY(design_params_in(&pb->pc, src));
    p = pb->p = &pb->pc;
    GWI_TRY(check_params(p));
    pb->ops = gwi_design_hull_of(p);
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
    GWI_TRY(range(p, p->inertia_min, p->inertia_max, (double)g->spin_inertia, &pb->j_lo, &pb->j_hi, "spin inertia"));
    GWI_TRY(range(p, p->speed_min, p->speed_max, (double)g->spin_speed, &pb->w_lo, &pb->w_hi, "spin speed"));
    if (p->rim_radius > 0.0) {
        double cap = p->rim_speed_max / p->rim_radius;
        if (cap < pb->w_lo) {
            GWI_DLOG(p, GW_EINVAL, "design: infeasible: rim speed %g m/s at radius %g m allows %g rad/s < "
                     "speed_min %g rad/s", p->rim_speed_max, p->rim_radius, cap, pb->w_lo);
            return GW_EINVAL;
        }
        if (cap < pb->w_hi) pb->w_hi = cap;
    }
    if (!(pb->ratio * pb->j_lo + pb->igx > 0.0)) return GW_EINVAL;
    return GW_OK;
}

/* problem setup, step 2: Te / Tp of the spectrum (1 unless the scatter gives Te) */
static gw_status setup_te_over_tp(const problem *pb, double *te_over_tp)
{
    const gw_design_params *p = pb->p;
    *te_over_tp = 1.0;
    if (p->scatter->kind == GW_DESIGN_PERIOD_TE && !pb->regular) {
        gw_sea_params sp;
        gw_sea_params_init(&sp);
        sp.spectrum = p->spectrum, sp.gamma = p->gamma, sp.tp = 1.0, sp.hs = 1.0;
        GWI_TRY(gw_sea_energy_period(&sp, te_over_tp));
    }
    return GW_OK;
}

/* a regular sea state on the pitch-only hull: |X| at w_p from the RAO
   columns (linear interpolation) or excitation_flat, one component */
static gw_status pitch_regular_sea(const problem *pb, sea_data *d)
{
    const gw_design_params *p = pb->p;
    double xre = p->excitation_flat, xim = 0.0;
    if (p->rao) {
        size_t n = gw_hydro_size(p->rao);
        int found = 0;
        for (size_t i = 0; i + 1 < n && !found; ++i) {
            double w0, w1, a, bb, r0, i0, r1, i1;
            if (gw_hydro_get(p->rao, i, &w0, &a, &bb) != GW_OK ||
                gw_hydro_get(p->rao, i + 1, &w1, &a, &bb) != GW_OK)
                break;
            if (d->wp >= w0 && d->wp <= w1) {
                GWI_TRY(gw_hydro_get_excitation(p->rao, i, &r0, &i0));
                GWI_TRY(gw_hydro_get_excitation(p->rao, i + 1, &r1, &i1));
                double t = (d->wp - w0) / (w1 - w0);
                xre = (1 - t) * hypot(r0, i0) + t * hypot(r1, i1);
                found = 1;
            }
        }
        if (!found) return GW_ESIZE; /* w_p outside the RAO's range */
    }
    d->w[0] = d->wp;
    d->f[0] = hypot(xre, xim) * 0.5 * d->hs;
    d->comp[0].amplitude = d->f[0], d->comp[0].omega = d->wp, d->comp[0].phase = 0.0;
    d->wave.n = 1, d->wave.components = d->comp;
    /* deep-water regular wave: J = rho g^2 H^2 T / (32 pi) */
    d->flux = GWI_RHO_DEFAULT * GWI_G_DEFAULT * GWI_G_DEFAULT * d->hs * d->hs * d->tp / (32.0 * GWI_M_PI);
    return GW_OK;
}

/* sea state s of a spectrum on the pitch-only hull: gw_sea_wave's components, the flux */
static gw_status pitch_spectrum_sea(const problem *pb, size_t s, sea_data *d)
{
    const gw_design_params *p = pb->p;
    gw_sea_params sp;
    gw_sea_params_init(&sp);
    sp.spectrum = p->spectrum, sp.gamma = p->gamma;
    sp.hs = d->hs, sp.tp = d->tp, sp.components = d->n;
    sp.omega_min = p->band_low * d->wp, sp.omega_max = p->band_high * d->wp;
    sp.seed = p->seed + s;
    GWI_TRY(gw_sea_wave(&sp, p->rao, d->comp, d->n, &d->wave));
    if (!p->rao)
        for (size_t i = 0; i < d->n; ++i) d->comp[i].amplitude *= p->excitation_flat;
    for (size_t i = 0; i < d->n; ++i) {
        d->w[i] = d->comp[i].omega;
        d->f[i] = fabs((double)d->comp[i].amplitude);
    }
    if (gw_sea_energy_flux(&sp, GWI_RHO_DEFAULT, GWI_G_DEFAULT, &d->flux) != GW_OK) d->flux = 0.0; /* Hs = 0 */
    return GW_OK;
}

/* the pitch-only hull's impedance at every component and the absorption bound */
static gw_status pitch_impedance(const problem *pb, sea_data *d)
{
    const gw_design_params *p = pb->p;
    d->bound = 0.0;
    for (size_t i = 0; i < d->n; ++i) {
        double re, im;
        GWI_TRY(gw_linear_hull_impedance(p->hull, NULL, d->w[i], &re, &im));
        if (!(re > 0.0)) {
            GWI_DLOG(p, GW_ESING, "design: hull has no damping at %g rad/s", d->w[i]);
            return GW_ESING;
        }
        d->zh0[i] = re + I * im;
        d->bound += d->f[i] * d->f[i] / (8.0 * re);
    }
    return GW_OK;
}

/* the sea-setup operation of the pitch-only hull: the wave, its impedance at every
   component and the absorption bound */
gw_status gwi_design_pitch_sea(const problem *pb, size_t s, sea_data *d)
{
    d->zh0 = malloc(d->n * sizeof *d->zh0);
    d->comp = malloc(d->n * sizeof *d->comp);
    if (!d->zh0 || !d->comp) return GW_ENOMEM;
    GWI_TRY(pb->regular ? pitch_regular_sea(pb, d) : pitch_spectrum_sea(pb, s, d));
    return pitch_impedance(pb, d);
}

/* problem setup, step 3: sea state s (wave, impedance, bound), added to the totals */
static gw_status sea_setup(problem *pb, size_t s, double te_over_tp)
{
    const gw_design_params *p = pb->p;
    sea_data *d = &pb->sea[s];
    const gwi_scatter_bin *b = &p->scatter->bins[s];
    d->hs = b->hs, d->p = b->p;
    d->tp = b->period / te_over_tp;
    d->wp = 2.0 * GWI_M_PI / d->tp;
    d->n = pb->regular ? 1 : p->components;
    d->w = malloc(d->n * sizeof *d->w);
    d->f = malloc(d->n * sizeof *d->f);
    if (!d->w || !d->f) return GW_ENOMEM;
    GWI_TRY(pb->ops->sea_setup(pb, s, d));
    pb->bound += d->p * d->bound;
    pb->flux += d->p * d->flux;
    return GW_OK;
}

/* problem setup, step 4 (the body's prepare operation): the bare hull's
   eigenvalues: how many are marginal, its slowest decay, the decay rate the
   designs must keep */
gw_status gwi_design_body_decay(problem *pb)
{
    const gw_design_params *p = pb->p;
    double re[2 * GWI_NG_MAX + GW_BODY_MAX_RAD_ORDER], im[2 * GWI_NG_MAX + GW_BODY_MAX_RAD_ORDER];
    double scale = 0.0, slow = -INFINITY, tol;
    size_t n = 0;
    GWI_TRY(gw_body_linear_eigenvalues(p->body, NULL, 0, re, im, sizeof re / sizeof re[0], &n));
    for (size_t i = 0; i < n; ++i) scale = fmax(scale, hypot(re[i], im[i]));
    tol = 1e-9 * (scale > 0.0 ? scale : 1.0);
    for (size_t i = 0; i < n; ++i) {
        if (re[i] > tol) {
            GWI_DLOG(p, GW_EUNSTABLE, "design: the body alone is unstable (Re lambda %g 1/s)", re[i]);
            return GW_EUNSTABLE;
        }
        if (re[i] >= -tol) ++pb->body_nmarg;
        else slow = fmax(slow, re[i]);
    }
    pb->body_dreq = fmin(p->min_decay_rate, slow > -INFINITY ? -0.5 * slow : p->min_decay_rate);
    if (pb->body_dreq < p->min_decay_rate)
        GWI_DLOG(p, GW_OK, "design: the body alone decays at %.4g 1/s: the designs must keep %.4g 1/s "
                 "(half of it) instead of min_decay_rate %.4g", -slow, pb->body_dreq, p->min_decay_rate);
    return GW_OK;
}

/* problem setup, step 5: the gain bounds, automatic ones from the linear
   optima at each w_p (docs/design.md) */
static gw_status setup_gain_bounds(problem *pb)
{
    const gw_design_params *p = pb->p;
    const gw_gyro_params *g = p->gyro;
    double hhi = pb->j_hi * pb->w_hi, hlo = pb->j_lo * pb->w_lo, ieps_hi = pb->ratio * pb->j_hi + pb->igx;
    double kmax = 0.0, gmax = 0.0;
    for (size_t s = 0; s < pb->ns; ++s) {
        double w = pb->sea[s].wp, re, im, az2;
        gw_gyro_params gg = *g;
        /* (the pitch-only hull's impedance does not depend on the spin speed) */
        gg.spin_inertia = pb->j_hi, gg.transverse_inertia = pb->ratio * pb->j_hi, gg.spin_speed = pb->w_hi;
        GWI_TRY(pb->ops->impedance(pb, &gg, w, &re, &im));
        az2 = re * re + im * im;
        kmax = fmax(kmax, ieps_hi * w * w);
        kmax = fmax(kmax, ieps_hi * w * w - w * fmin(hhi * hhi, hlo * hlo) * im / az2);
        kmax = fmax(kmax, ieps_hi * w * w - w * hhi * hhi * im / az2);
        gmax = fmax(gmax, 1.0 / sqrt(az2));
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
        GWI_DLOG(p, GW_EINVAL, "design: gain ranges k [%g, %g], c [%g, %g] are empty or invalid",
                 pb->k_lo, pb->k_hi, pb->c_lo, pb->c_hi);
        return GW_EINVAL;
    }
    return GW_OK;
}

/* The problem from the caller's params: on failure nothing is left allocated. */
gw_status gwi_design_problem_setup(const gw_design_params *src, problem *pb)
{
    gw_status st;
    double te_over_tp = 1.0;
    if (!src) return GW_EINVAL;
    GWI_TRY(setup_ranges(src, pb));
    GWI_TRY(setup_te_over_tp(pb, &te_over_tp));
    pb->sea = calloc(pb->ns, sizeof *pb->sea);
    pb->td = calloc(pb->ns, sizeof *pb->td);
    if (!pb->sea || !pb->td) {
        gwi_design_problem_free(pb);
        return GW_ENOMEM;
    }
    st = GW_OK;
    for (size_t s = 0; s < pb->ns && st == GW_OK; ++s) st = sea_setup(pb, s, te_over_tp);
    if (st == GW_OK && !(pb->bound > 0.0)) {
        GWI_DLOG(pb->p, GW_EINVAL, "design: every sea state has zero excitation (all Hs = 0)");
        st = GW_EINVAL;
    }
    if (st == GW_OK) st = pb->ops->prepare(pb);
    if (st == GW_OK) st = setup_gain_bounds(pb);
    if (st != GW_OK) gwi_design_problem_free(pb);
    return st;
}
