/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The stepping engine's out-of-line parts (engine.h): the loss model's
 * parameter checks and the statistics record.
 */
#include <string.h>

#include "engine/engine.h"

static gw_status loss_validate(const gw_sim_loss_params *p)
{
    if (!GWI_FINITE(p->generator_efficiency) || !GWI_FINITE(p->motor_efficiency) ||
        !GWI_FINITE(p->bearing_viscous) || !GWI_FINITE(p->bearing_coulomb) ||
        !GWI_FINITE(p->coulomb_smoothing))
        return GW_ENONFINITE;
    if (!(p->generator_efficiency > GWI_R(0.0)) || p->generator_efficiency > GWI_R(1.0) ||
        !(p->motor_efficiency > GWI_R(0.0)) || p->motor_efficiency > GWI_R(1.0))
        return GW_EINVAL;
    if (p->bearing_viscous < GWI_R(0.0) || p->bearing_coulomb < GWI_R(0.0) ||
        !(p->coulomb_smoothing > GWI_R(0.0)))
        return GW_EINVAL;
    return GW_OK;
}

gw_status gw_sim_loss_params_init(gw_sim_loss_params *p)
{
    if (!p) return GW_EINVAL;
    memset(p, 0, sizeof *p);
    p->struct_size = sizeof *p;
    p->generator_efficiency = GWI_R(1.0);
    p->motor_efficiency = GWI_R(1.0);
    p->coulomb_smoothing = GWI_R(1.0);
    return GW_OK;
}

gw_status gwi_loss_params_in(gw_sim_loss_params *dst, const gw_sim_loss_params *src)
{
    gw_status st;
    if (!dst || !src) return GW_EINVAL;
    (void)gw_sim_loss_params_init(dst);
    st = gwi_struct_in(dst, sizeof *dst, src, GWI_LAYOUT_SAME(gw_sim_loss_params));
    if (st != GW_OK) return st;
    return loss_validate(dst);
}

gw_status gw_sim_loss_params_check(const gw_sim_loss_params *p)
{
    gw_sim_loss_params tmp;
    return gwi_loss_params_in(&tmp, p);
}

void gwi_loss_set(gwi_loss *l, const gw_sim_loss_params *p)
{
    l->eta_g = p->generator_efficiency;
    l->eta_m = p->motor_efficiency;
    l->inv_eta_g = GWI_R(1.0) / l->eta_g;
    l->inv_eta_m = GWI_R(1.0) / l->eta_m;
    l->fric_b = p->bearing_viscous;
    l->fric_c = p->bearing_coulomb;
    l->fric_w = p->coulomb_smoothing;
    l->has_fric = p->bearing_viscous > GWI_R(0.0) || p->bearing_coulomb > GWI_R(0.0);
}

gw_status gwi_stats_out(const gwi_stats *st, uint64_t nsteps, gw_step_stats *out)
{
    gw_step_stats o;
    const uint64_t plain = nsteps > st->steps ? nsteps - st->steps : 0;
    if (!out || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    o.steps = plain + st->steps;
    o.substeps = plain + st->substeps;
    o.max_substeps_in_step = st->max_sub > 0 ? st->max_sub : (plain > 0 ? 1 : 0);
    o.resubstepped_damping = st->damping;
    o.resubstepped_stop = st->stop;
    o.resubstepped_saturation = st->saturation;
    o.rk4_steps = plain + st->rk4;
    return gwi_struct_out(out, &o, sizeof o);
}
