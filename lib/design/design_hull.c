/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Design for a site: the hull behind one table of operations (design_impl.h,
 * gwi_design_hull_ops), after the way CVODE keeps its linear-solver
 * interface (cvode_ls.c) apart from the integrator. The pitch-only hull
 * (gw_hull_params, its closed-form impedance, gw_sweep in the time domain)
 * and the six-DOF body (gw_body_params with its units, the coupled linear
 * solve, gw_body_sim) each fill the table once; the stages (setup, linear,
 * time domain, optimiser, outputs) call through pb->ops and never test which
 * hull it is. A new hull model is one more table here.
 */
#include <stddef.h>

#include "design/design_impl.h"

/* ---- the pitch-only hull --------------------------------------------------------- */
static gw_status pitch_check(const gw_design_params *p) { return gw_hull_params_check(p->hull); }

/* the hull's impedance with the gyro's transverse and gimbal inertia (not its spin) */
static gw_status pitch_impedance(const problem *pb, const gw_gyro_params *g, double w, double *re, double *im)
{
    return gw_linear_hull_impedance(pb->p->hull, g, w, re, im);
}

static gw_status pitch_prepare(problem *pb)
{
    (void)pb;
    return GW_OK;
}

static const gwi_design_hull_ops pitch_ops = {
    "hull",
    pitch_check,
    gwi_design_pitch_check_inputs,
    gwi_design_pitch_sea,
    pitch_prepare,
    pitch_impedance,
    gwi_design_pitch_linear,
    gwi_design_pitch_margin,
    gwi_design_pitch_td_one,
    gwi_design_pitch_eval_td,
};

/* ---- the six-DOF body ------------------------------------------------------------ */
static gw_status body_check(const gw_design_params *p) { return gw_body_params_check(p->body); }

static const gwi_design_hull_ops body_ops = {
    "body",
    body_check,
    gwi_design_body_check_inputs,
    gwi_design_body_sea,
    gwi_design_body_decay,
    gwi_design_body_zeff,
    gwi_design_body_linear,
    gwi_design_body_margin,
    gwi_design_body_td_one,
    gwi_design_body_eval_td,
};

/* the one place the design asks which hull it has */
const gwi_design_hull_ops *gwi_design_hull_of(const gw_design_params *p)
{
    return p->body ? &body_ops : &pitch_ops;
}
