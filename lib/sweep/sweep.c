/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Parameter sweeps: the grid (wave x spin speed x PTO stiffness x PTO
 * damping), one deterministic gw_sim run per point with the power
 * statistics of docs/physics.md section 8 over a steady window, the points
 * handed out to threads by the host tier's work queue (pool.h). Each point depends only
 * on its inputs, so results are bit-identical for any thread count, shard
 * layout or schedule. Shards (index % shard_count == shard_index) let a
 * launcher such as MPI split a sweep across processes without this library
 * linking MPI.
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "common/error_private.h"
#include "common/gw_internal.h"
#include "pto/pto_internal.h"
#include "sweep/pool.h"
#include <gyrowec/sweep.h>


/* A checked sweep: the caller's gw_sweep_params (any accepted struct_size)
 * with copies of the sets it points to (internal; the code below reads
 * these, never the caller's structs). */
typedef struct sweep_in {
    gw_sim_params sim;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_pto_params pto;
    gw_pto_law law;    /* gw_sweep_run_law: the base law (checked copy) */
    const gw_pto_law *plaw; /* &law, or NULL: the law of pto */
    gw_sweep_params q; /* the caller's scalars, arrays and callback */
} sweep_in;

static void params_defaults(gw_sweep_params *p)
{
    memset(p, 0, sizeof *p);
    p->struct_size = sizeof *p;
    p->sim = NULL;
    p->hull = NULL;
    p->gyro = NULL;
    p->pto = NULL;
    p->k_rule = GW_SWEEP_K_LIST;
    p->duration = 60.0;
    p->window = 20.0;
    p->threads = 0;
    p->shard_index = 0;
    p->shard_count = 1;
    p->quadratic_damping = 0.0;
}

/* The v0.2 layout (unchanged since v0.1.0) ended with progress_user; quadratic_damping
   starts where its sizeof ended. */
#define GWI_SWEEP_V02_END (offsetof(gw_sweep_params, progress_user) + sizeof(void *))
#define GWI_SWEEP_V02_SIZE offsetof(gw_sweep_params, quadratic_damping)
_Static_assert(GWI_SWEEP_V02_SIZE ==
                   (GWI_SWEEP_V02_END + _Alignof(gw_sweep_params) - 1) / _Alignof(gw_sweep_params) *
                       _Alignof(gw_sweep_params),
               "the v0.2 gw_sweep_params layout is a prefix of this one");

gw_status gw_sweep_params_init_sized(gw_sweep_params *p, size_t size)
{
    gw_sweep_params d;
    size_t end;
    if (!p) return GW_EINVAL;
    if (size == sizeof d) end = sizeof d;
    else if (size == GWI_SWEEP_V02_SIZE) end = GWI_SWEEP_V02_END;
    else return GW_EINVAL;
    params_defaults(&d);
    d.struct_size = size;
    memcpy(p, &d, end); /* the fields of that layout only (not its tail padding) */
    return GW_OK;
}

/* the v0.2 symbol: a program built against v0.2 headers calls it with a v0.2-sized struct */
gw_status(gw_sweep_params_init)(gw_sweep_params *p)
{
    return gw_sweep_params_init_sized(p, GWI_SWEEP_V02_SIZE);
}

/* ---- grid ------------------------------------------------------------------------ */
typedef struct grid {
    size_t nw, ns, nk, nc, count;
} grid;

static size_t axis_speed(const gw_sweep_params *p) { return p->n_speeds ? p->n_speeds : 1; }
static size_t axis_stiff(const gw_sweep_params *p)
{
    return (p->k_rule == GW_SWEEP_K_LIST && p->n_stiffness) ? p->n_stiffness : 1;
}
static size_t axis_damp(const gw_sweep_params *p) { return p->n_damping ? p->n_damping : 1; }

static int mul_ok(size_t a, size_t b, size_t *r)
{
    if (a != 0 && b > SIZE_MAX / a) return 0;
    *r = a * b;
    return 1;
}

static gw_status check_list(size_t n, const double *v, int nonneg)
{
    size_t i;
    if (n > 0 && !v) return GW_EINVAL;
    /* more values than the address space holds cannot be the caller's array: not read */
    if (n > SIZE_MAX / sizeof(double)) return GW_ESIZE;
    for (i = 0; i < n; ++i) {
        if (!isfinite(v[i])) return GW_ENONFINITE;
        if (nonneg && v[i] < 0.0) return GW_EINVAL;
    }
    return GW_OK;
}

/* Copies the caller's sweep and its sets into *in (defaults for sim and pto
 * when NULL; hull and gyro are required). */
static gw_status load(const gw_sweep_params *src, sweep_in *in)
{
    if (!src) return GW_EINVAL;
    in->plaw = NULL;
    params_defaults(&in->q);
    GWI_TRY(gwi_struct_in(&in->q, sizeof in->q, src, GWI_SWEEP_V02_SIZE, GWI_SWEEP_V02_END));
    if (!in->q.hull || !in->q.gyro) return GW_EINVAL;
    (void)gw_sim_params_init(&in->sim);
    (void)gw_pto_params_init(&in->pto);
    if (in->q.sim) GWI_TRY(gwi_sim_params_in(&in->sim, in->q.sim));
    GWI_TRY(gwi_hull_params_in(&in->hull, in->q.hull));
    GWI_TRY(gwi_gyro_params_in(&in->gyro, in->q.gyro));
    if (in->q.pto) GWI_TRY(gwi_pto_params_in(&in->pto, in->q.pto));
    in->q.sim = &in->sim;
    in->q.hull = &in->hull;
    in->q.gyro = &in->gyro;
    in->q.pto = &in->pto;
    return GW_OK;
}

static gw_status check_all(const gw_sweep_params *src, sweep_in *in, grid *g)
{
    size_t i, bytes, c;
    gw_pto_params pto;
    const gw_sweep_params *p = &in->q;
    GWI_TRY(load(src, in));
    if (p->n_waves < 1 || !p->waves) return GW_EINVAL;
    if (p->n_waves > SIZE_MAX / sizeof(gw_wave)) return GW_ESIZE; /* not read */
    if (p->k_rule != GW_SWEEP_K_LIST && p->k_rule != GW_SWEEP_K_RESONANT &&
        p->k_rule != GW_SWEEP_K_SPIN_INERTIA)
        return GW_EINVAL;
    GWI_TRY(check_list(p->n_speeds, p->speeds, 0));
    if (p->k_rule == GW_SWEEP_K_LIST) GWI_TRY(check_list(p->n_stiffness, p->stiffness, 0));
    GWI_TRY(check_list(p->n_damping, p->damping, 1));
    if (p->wave_omega) GWI_TRY(check_list(p->n_waves, p->wave_omega, 1));
    if (!isfinite(p->duration) || !isfinite(p->window)) return GW_ENONFINITE;
    if (!isfinite(p->quadratic_damping)) return GW_ENONFINITE;
    if (p->quadratic_damping < 0.0) return GW_EINVAL;
    if (p->shard_count < 1 || p->shard_index >= p->shard_count) return GW_EINVAL;
    /* base sets and every wave, as the simulator checks them (a permissive PTO stands
       in for the swept gains, which were checked above) */
    pto = in->pto;
    pto.stiffness = 0.0, pto.damping = 0.0;
    for (i = 0; i < p->n_waves; ++i)
        GWI_TRY(gw_sim_workspace_size(&in->sim, &in->hull, &in->gyro, &pto, &p->waves[i], &bytes));
    if (!(in->sim.dt > 0.0)) return GW_EINVAL;
    if (!(p->duration >= in->sim.dt) || !(p->window >= in->sim.dt) || !(p->window <= p->duration))
        return GW_EINVAL;
    if (p->duration / in->sim.dt > 1e15) return GW_EINVAL;
    g->nw = p->n_waves, g->ns = axis_speed(p), g->nk = axis_stiff(p), g->nc = axis_damp(p);
    if (!mul_ok(g->nw, g->ns, &c) || !mul_ok(c, g->nk, &c) || !mul_ok(c, g->nc, &c))
        return GW_ESIZE;
    g->count = c;
    return GW_OK;
}

gw_status gw_sweep_check(const gw_sweep_params *p, size_t *count)
{
    grid g;
    sweep_in in;
    if (!p) return GW_EINVAL;
    GWI_TRY(check_all(p, &in, &g));
    if (count) *count = g.count;
    return GW_OK;
}

/* ---- statistics ------------------------------------------------------------------ */
typedef struct stats {
    gwi_peak pitch_hi, pitch_lo, eps_hi, eps_lo, eps_abs, pow_hi, dpow_hi, mot;
    double sum_p2;
    size_t n;
} stats;

static void stats_push(stats *s, const gw_sim_state *x, double c)
{
    double p = x->pto_power;
    gwi_peak_push(&s->pitch_hi, x->pitch);
    gwi_peak_push(&s->pitch_lo, -x->pitch);
    gwi_peak_push(&s->eps_hi, x->precession);
    gwi_peak_push(&s->eps_lo, -x->precession);
    gwi_peak_push(&s->eps_abs, fabs(x->precession));
    gwi_peak_push(&s->pow_hi, p);
    gwi_peak_push(&s->dpow_hi, c * x->precession_rate * x->precession_rate);
    gwi_peak_push(&s->mot, fabs(x->motor_torque));
    s->sum_p2 += p * p;
    s->n++;
}

/* ---- one point ---------------------------------------------------------------------- */
static double design_omega(const gw_sweep_params *p, size_t iw)
{
    const gw_wave *w = &p->waves[iw];
    double best = -1.0, om = 0.0;
    size_t i;
    if (p->wave_omega) return p->wave_omega[iw];
    for (i = 0; i < w->n; ++i)
        if (fabs(w->components[i].amplitude) > best) {
            best = fabs(w->components[i].amplitude);
            om = w->components[i].omega;
        }
    return om;
}

static void set_nan(gw_sweep_result *r)
{
    r->mean_power = r->rms_power = r->peak_power = r->damping_peak_power = NAN;
    r->pitch_amp = r->precession_amp = r->precession_max = r->motor_torque_peak = NAN;
    r->energy_residual = NAN;
}

/* Computes point `index` of a checked sweep into *r (padding zeroed). */
static void compute_point(const gw_sweep_params *p, const gw_pto_law *law, const grid *g, size_t index,
                          gw_sweep_result *r)
{
    gw_gyro_params gyro = *p->gyro;
    gw_pto_params pto = *p->pto;
    gw_sim *sim = NULL;
    gw_sim_energy e0 = {.struct_size = sizeof(gw_sim_energy)}, e1 = e0, ebeg = e0;
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
    stats s;
    size_t rem = index, ntot, nwin, k;
    double wd, ieps, denom;
    gw_status st = GW_OK;

    memset(r, 0, sizeof *r);
    memset(&s, 0, sizeof s);
    r->struct_size = sizeof *r;
    r->index = index;
    r->i_damping = rem % g->nc, rem /= g->nc;
    r->i_stiffness = rem % g->nk, rem /= g->nk;
    r->i_speed = rem % g->ns, rem /= g->ns;
    r->i_wave = rem;
    wd = design_omega(p, r->i_wave);
    r->omega = wd;
    if (p->n_speeds) gyro.spin_speed = (gw_real)p->speeds[r->i_speed];
    r->spin_speed = gyro.spin_speed;
    ieps = gyro.transverse_inertia + gyro.gimbal_inertia[0];
    switch (p->k_rule) {
    case GW_SWEEP_K_RESONANT: pto.stiffness = (gw_real)(ieps * wd * wd); break;
    case GW_SWEEP_K_SPIN_INERTIA: pto.stiffness = (gw_real)(gyro.spin_inertia * wd * wd); break;
    default:
        if (p->n_stiffness) pto.stiffness = (gw_real)p->stiffness[r->i_stiffness];
        break;
    }
    if (p->n_damping) pto.damping = (gw_real)p->damping[r->i_damping];
    r->stiffness = pto.stiffness;
    r->damping = pto.damping;

    /* steps: total, and a window of whole periods of w_d when there is one */
    gwi_run_steps(p->duration, p->window, p->sim->dt, wd, &ntot, &nwin);
    r->window = (double)nwin * p->sim->dt;

    GWI_CHECK(st, gw_sim_create(p->sim, p->hull, &gyro, &pto, &p->waves[r->i_wave], &sim));
    if (law) {
        /* the point's gains in the caller's law (ratings, limiting, spring) */
        gw_pto_law l = *law;
        l.stiffness = pto.stiffness, l.damping = pto.damping;
        GWI_CHECK(st, gw_sim_set_pto_law(sim, &l));
    }
    if (p->quadratic_damping > 0.0) GWI_CHECK(st, gw_sim_set_quadratic_damping(sim, (gw_real)p->quadratic_damping));
    GWI_CHECK(st, gw_sim_get_energy(sim, &ebeg));
    GWI_CHECK(st, gw_sim_step(sim, ntot - nwin));
    GWI_CHECK(st, gw_sim_get_energy(sim, &e0));
    GWI_CHECK(st, gw_sim_get_state(sim, &x));
    stats_push(&s, &x, pto.damping);
    for (k = 0; k < nwin; ++k) {
        GWI_CHECK(st, gw_sim_step(sim, 1));
        GWI_CHECK(st, gw_sim_get_state(sim, &x));
        stats_push(&s, &x, pto.damping);
    }
    GWI_CHECK(st, gw_sim_get_energy(sim, &e1));
done:
    gw_sim_free(sim);
    r->status = st;
    if (st != GW_OK) {
        set_nan(r);
        return;
    }
    r->mean_power = (e1.pto_energy - e0.pto_energy) / r->window;
    r->rms_power = sqrt(s.sum_p2 / (double)s.n);
    r->peak_power = s.pow_hi.best;
    /* a rated law holds |T eps'| <= power_max at every instant; the parabolic
       refinement of the sampled peak would overshoot its flat top */
    if (law && r->peak_power > law->power_max) r->peak_power = law->power_max;
    r->damping_peak_power = s.dpow_hi.best;
    r->pitch_amp = 0.5 * (s.pitch_hi.best + s.pitch_lo.best);
    r->precession_amp = 0.5 * (s.eps_hi.best + s.eps_lo.best);
    r->precession_max = s.eps_abs.best;
    r->motor_torque_peak = s.mot.best;
    denom = fmax(fabs(e1.excitation_work), fabs(e1.pto_energy));
    r->energy_residual =
        denom > 0.0 ? fabs(e1.excitation_work + e1.motor_work -
                           (e1.mechanical_energy - ebeg.mechanical_energy) - e1.pto_energy -
                           e1.radiated_energy - e1.damping_loss - e1.drag_loss) /
                          denom
                    : 0.0;
}

gw_status gw_sweep_point(const gw_sweep_params *p, size_t index, gw_sweep_result *out)
{
    grid g;
    gw_sweep_result r;
    sweep_in in;
    if (!p || !out) return GW_EINVAL;
    GWI_TRY(gwi_struct_out_check(out));
    GWI_TRY(check_all(p, &in, &g));
    if (index >= g.count) return GW_ESIZE;
    compute_point(&in.q, NULL, &g, index, &r);
    if (r.status == GW_ENOMEM) return GW_ENOMEM;
    return gwi_struct_out(out, &r, sizeof r);
}

/* ---- the points on the host tier's work queue (pool.h) ---------------------------------- */
typedef struct run_job {
    const gw_sweep_params *p;
    const gw_pto_law *law;
    const grid *g;
    unsigned char *res; /* the caller's array */
    size_t stride;      /* its entries' size: results[0].struct_size */
    size_t nshard;
} run_job;

/* item k of this process's shard: point shard_index + k shard_count into its entry */
static gw_status run_item(void *arg, size_t k)
{
    run_job *w = arg;
    const size_t idx = w->p->shard_index + k * w->p->shard_count;
    gw_sweep_result r;
    unsigned char *e = w->res + idx * w->stride;
    compute_point(w->p, w->law, w->g, idx, &r);
    memcpy(e, &w->stride, sizeof w->stride);
    (void)gwi_struct_out(e, &r, sizeof r);
    /* a failed point is reported in its entry; only running out of memory fails the run */
    return r.status == GW_ENOMEM ? GW_ENOMEM : GW_OK;
}

static void run_done(void *arg, size_t k, gw_status st, size_t ndone)
{
    const run_job *w = arg;
    (void)k, (void)st;
    if (w->p->progress) w->p->progress(w->p->progress_user, ndone, w->nshard);
}

static gw_status run(const gw_sweep_params *p, const gw_pto_law *law, gw_sweep_result *results, size_t cap)
{
    grid g;
    size_t stride;
    sweep_in in;
    if (!p || !results) return GW_EINVAL;
    GWI_TRY(gwi_struct_out_check(results));
    stride = results[0].struct_size;
    GWI_TRY(check_all(p, &in, &g));
    if (law) {
        GWI_TRY(gwi_pto_law_in(&in.law, law));
        in.plaw = &in.law;
    }
    if (cap < g.count) return GW_ENOMEM;
    if (g.count > 0 && g.count - 1 > SIZE_MAX / stride) return GW_ESIZE;
    p = &in.q;
    run_job w = {p, in.plaw, &g, (unsigned char *)results, stride,
                 gwi_shard_items(g.count, p->shard_index, p->shard_count)};
    return gwi_pool_for(p->threads, w.nshard, run_item, run_done, &w);
}

gw_status gw_sweep_run(const gw_sweep_params *p, gw_sweep_result *results, size_t cap)
{
    return run(p, NULL, results, cap);
}

gw_status gw_sweep_run_law(const gw_sweep_params *p, const gw_pto_law *law, gw_sweep_result *results,
                           size_t cap)
{
    if (!law) return GW_EINVAL;
    return run(p, law, results, cap);
}
