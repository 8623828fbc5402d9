/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Design for a site: a full design evaluated (linear or time domain), the
 * outputs written (gw_design_result, gw_design_sea), gw_design_evaluate.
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

#define GWI_HOURS_PER_YEAR 8766.0
#define GWI_ACTIVE_TOL 1e-3
#define GWI_RESID_NOTE 1e-4 /* energy residual above which the log says the runs are inexact */

/* evaluate a full design (linear or time domain) into per-sea records */
gw_status gwi_design_eval(problem *pb, int stage, double j, double w, const double *k, const double *c,
                             double L, size_t ngain, sea_eval *o)
{
    if (stage == 2) return pb->ops->eval_td(pb, j, w, k, c, L, ngain, o);
    for (size_t s = 0; s < pb->ns; ++s) gwi_design_eval_linear(pb, s, j, w, k[ngain == 1 ? 0 : s], c[ngain == 1 ? 0 : s], &o[s]);
    return GW_OK;
}

double gwi_design_total_net(const problem *pb, const sea_eval *o)
{
    double t = 0;
    for (size_t s = 0; s < pb->ns; ++s) t += pb->sea[s].p * o[s].net;
    return t;
}

/* ---- write the outputs -------------------------------------------------------------- */
void gwi_design_write_outputs(problem *pb, int stage, double j, double w, const double *k, const double *c,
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
        (void)gwi_design_stability_margin(pb, j, w, k[gi], c[gi], &mre);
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
        GWI_DLOG(p, GW_OK, "design: a time-domain run closes its energy balance only to %.3g (relative): its "
             "figures are that uncertain; a smaller dt helps (stiff damping, saturation kinks, end stops)", res);
    r.mean_net_power = gwi_design_total_net(pb, o);
    r.aep_kwh = r.mean_net_power * GWI_HOURS_PER_YEAR / 1000.0;
    r.mean_absorbed_power = absorbed;
    r.mean_net_power_linear = gwi_design_total_net(pb, lin);
    r.linear_optimum_power = lin_opt;
    r.mean_flux = pb->flux;
    r.capture_width = pb->flux > 0 ? absorbed / pb->flux : 0.0;
    r.max_precession = maxp;
    {
        int saved = pb->stage;
        pb->stage = stage;
        gwi_design_constraints(pb, o, pb->ns, g);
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

gw_status gwi_design_check_outputs(const problem *pb, const gw_design_result *out, const gw_design_sea *seas,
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
    GWI_TRY(gwi_design_problem_setup(p, &pb));
    p = pb.p; /* the copy (any accepted layout) */
    st = gwi_design_check_outputs(&pb, out, seas, cap);
    if (st == GW_OK && n_gains != 1 && n_gains != pb.ns) {
        GWI_DLOG(p, GW_EINVAL, "design evaluate: n_gains %zu: 1 or the scatter's %zu sea states", n_gains, pb.ns);
        st = GW_EINVAL;
    }
    for (size_t i = 0; st == GW_OK && i < n_gains; ++i) {
        double mre;
        if (!isfinite(stiffness[i]) || !isfinite(damping[i])) {
            GWI_DLOG(p, GW_ENONFINITE, "design evaluate: stiffness[%zu] %g or damping[%zu] %g is not finite", i,
                 stiffness[i], i, damping[i]);
            st = GW_ENONFINITE;
        } else if (damping[i] < 0.0) {
            GWI_DLOG(p, GW_EINVAL, "design evaluate: damping[%zu] %g < 0", i, damping[i]);
            st = GW_EINVAL;
        } else if (gwi_design_stability_margin(&pb, spin_inertia, spin_speed, stiffness[i], damping[i], &mre) >= 1.0) {
            GWI_DLOG(p, GW_EUNSTABLE, "design: gains k %g, c %g are not stable (max Re lambda %g 1/s)",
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
    if (st == GW_OK) st = gwi_design_eval(&pb, 1, spin_inertia, spin_speed, stiffness, damping, pb.l0, n_gains, lin);
    if (st == GW_OK && stage == 2) {
        pb.stage = 2;
        st = gwi_design_eval(&pb, 2, spin_inertia, spin_speed, stiffness, damping, pb.l0, n_gains, o);
    } else if (st == GW_OK) {
        memcpy(o, lin, pb.ns * sizeof *o);
    }
    if (st == GW_OK)
        gwi_design_write_outputs(&pb, stage, spin_inertia, spin_speed, stiffness, damping, ls, n_gains, o, lin,
                      gwi_design_total_net(&pb, lin), out, seas, 0, stage == 2 ? 1 : 0);
    free(o), free(lin), free(ls);
    gwi_design_problem_free(&pb);
    return st;
}
