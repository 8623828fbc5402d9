/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Design for a site: the time-domain model (gw_sweep_run_law for the
 * pitch-only hull, gw_body_sim per sea state for a body), this process's
 * shard on threads, then the combine.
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
        law->limit_angle = L; /* limit_inv_span derived by the law's check */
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
    gwi_design_eval_linear(pb, s, j, w, k, c, &lin);
    o->status = r->status;
    if (r->status != GW_OK) {
        o->mean = o->net = o->prec = o->ppeak = o->motor = o->resid = NAN;
        o->torque = lin.torque;
        return;
    }
    o->mean = r->mean_power;
    if (pb->regular) {
        double b2 = 2.0 * (r->rms_power * r->rms_power - r->mean_power * r->mean_power);
        o->net = gwi_design_net_sine(r->mean_power, sqrt(fmax(b2, 0.0)), p->generator_efficiency);
    } else {
        double s2 = r->rms_power * r->rms_power - 2.0 * r->mean_power * r->mean_power;
        o->net = gwi_design_net_gauss(r->mean_power, sqrt(fmax(s2, 0.0)), p->generator_efficiency);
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
gw_status gwi_design_body_td_one(const problem *pb, size_t s, double j, double w, double k, double c, double L,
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
    gwi_design_body_units(p, &g, &pto, us);
    td_law(pb, L, &law);
    law.stiffness = k, law.damping = c;
    gw_sim_params_init(&sp);
    sp.dt = p->dt;
    gwi_design_eval_linear(pb, s, j, w, k, c, &lin);
    gwi_run_steps(p->duration, p->window, p->dt, d->wp, &ntot, &nwin);
    win = (double)nwin * p->dt;
    st = gw_body_sim_create(&sp, p->body, us, nu, &d->bwave, &sim);
    for (size_t u = 0; u < nu && st == GW_OK; ++u) st = gw_body_sim_set_pto_law(sim, u, &law);
    if (st == GW_OK && gwi_design_body_has_drag(p)) {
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
                o->net += gwi_design_net_sine(mu, sqrt(fmax(b2, 0.0)), p->generator_efficiency);
            } else {
                const double s2 = r2 - 2.0 * mu * mu;
                o->net += gwi_design_net_gauss(mu, sqrt(fmax(s2, 0.0)), p->generator_efficiency);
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

static int sweep_result_finite(const gw_sweep_result *r)
{
    return r->status != GW_OK ||
           (isfinite(r->mean_power) && isfinite(r->rms_power) && isfinite(r->peak_power) &&
            isfinite(r->precession_max) && isfinite(r->motor_torque_peak) &&
            isfinite(r->energy_residual));
}

typedef struct body_job {
    const problem *pb;
    double j, w, L;
    const double *k, *c;
    size_t ngain;
    sea_eval *o;
} body_job;

/* item k of this process's shard: sea state shard_index + k shard_count */
static gw_status body_item(void *arg, size_t k)
{
    const body_job *bj = arg;
    const gw_design_params *p = bj->pb->p;
    const size_t s = p->shard_index + k * p->shard_count, gi = bj->ngain == 1 ? 0 : s;
    return gwi_design_body_td_one(bj->pb, s, bj->j, bj->w, bj->k[gi], bj->c[gi], bj->L, &bj->o[s]);
}

gw_status gwi_design_body_eval_td(problem *pb, double j, double w, const double *k, const double *c, double L,
                                  size_t ngain, sea_eval *o)
{
    const gw_design_params *p = pb->p;
    memset(o, 0, pb->ns * sizeof *o); /* zero outside this shard: the shards combine by OR */
    body_job bj = {pb, j, w, L, k, c, ngain, o};
    const gw_status fail = gwi_pool_for(p->threads, gwi_shard_items(pb->ns, p->shard_index, p->shard_count),
                                        body_item, NULL, &bj);
    if (p->shard_count > 1) {
        if (fail != GW_OK)
            for (size_t s = p->shard_index; s < pb->ns; s += p->shard_count) o[s].status = fail;
        GWI_TRY(p->combine(p->combine_user, o, pb->ns * sizeof *o));
        for (size_t s = 0; s < pb->ns; ++s)
            if (!gwi_design_sea_eval_finite(&o[s])) {
                GWI_DLOG(p, GW_ENONFINITE, "design: combine: sea state %zu comes back with status GW_OK and "
                     "a non-finite value", s);
                return GW_ENONFINITE;
            }
        for (size_t s = 0; s < pb->ns; ++s)
            if (o[s].status == GW_ENOMEM) return GW_ENOMEM;
        return GW_OK;
    }
    return fail;
}

/* The pitch-only hull's time-domain operation for one sea state, on the calling
   thread (reentrant; the schedule's refinement). */
gw_status gwi_design_pitch_td_one(const problem *pb, size_t s, double j, double w, double k, double c, double L,
                                  sea_eval *o)
{
    td_setup t;
    gw_sweep_result r = {.struct_size = sizeof r};
    td_prepare(pb, j, w, L, &t);
    t.sp.threads = 1;
    t.sp.n_waves = 1, t.sp.waves = &pb->sea[s].wave, t.sp.wave_omega = &pb->sea[s].wp;
    t.sp.n_stiffness = 1, t.sp.stiffness = &k, t.sp.n_damping = 1, t.sp.damping = &c;
    GWI_TRY(gw_sweep_run_law(&t.sp, &t.law, &r, 1));
    td_convert(pb, s, &r, j, w, k, c, o);
    return GW_OK;
}

/* The pitch-only hull's time-domain operation for all sea states: one sweep
   (one PTO set) or one run per sea state (a schedule), this process's shard,
   then the combine. */
gw_status gwi_design_pitch_eval_td(problem *pb, double j, double w, const double *k, const double *c, double L,
                                   size_t ngain, sea_eval *o)
{
    const gw_design_params *p = pb->p;
    td_setup t;
    gw_status st;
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
        GWI_TRY(p->combine(p->combine_user, pb->td, pb->ns * sizeof *pb->td));
        for (size_t s = 0; s < pb->ns; ++s)
            if (!sweep_result_finite(&pb->td[s])) {
                GWI_DLOG(p, GW_ENONFINITE, "design: combine: sea state %zu comes back with status GW_OK and "
                     "a non-finite value", s);
                return GW_ENONFINITE;
            }
        st = GW_OK;
        for (size_t s = 0; s < pb->ns; ++s)
            if (pb->td[s].status == GW_ENOMEM) st = GW_ENOMEM;
    }
    GWI_TRY(st);
    for (size_t s = 0; s < pb->ns; ++s)
        td_convert(pb, s, &pb->td[s], j, w, k[ngain == 1 ? 0 : s], c[ngain == 1 ? 0 : s], &o[s]);
    return GW_OK;
}
