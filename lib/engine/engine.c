/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The stepping engine's out-of-line parts (engine.h): the loss model's
 * parameter checks, the statistics record and, in a size build, the
 * substep rules' one ceiling (gwi_ceil_sub).
 */
#include <string.h>

#include "common/error_private.h"
#include "common/reason_private.h"
#include "engine/engine.h"

/* Non-finite first, then ranges (the plain check's statuses); fields
 * relative to gw_sim_set_losses' argument "loss". */
#define LOSS_REALS(X, A)                                                                     \
    X(A, generator_efficiency, 0) X(A, motor_efficiency, 0) X(A, bearing_viscous, 0)           \
    X(A, bearing_coulomb, 0) X(A, coulomb_smoothing, 0)
GWI_REAL_FIELDS(loss_reals, gw_sim_loss_params, "loss.", LOSS_REALS);
_Static_assert(sizeof(gw_sim_loss_params) <= 256, "gwi_real_fields offsets");

#define LOSS_RANGES(X, A)                                                                  \
    X(A, generator_efficiency, GWI_B_0 | GWI_B_X, GWI_B_1, "must be in (0, 1]")             \
    X(A, motor_efficiency, GWI_B_0 | GWI_B_X, GWI_B_1, "must be in (0, 1]")                 \
    X(A, bearing_viscous, GWI_B_0, GWI_B_INF, "must be >= 0")                               \
    X(A, bearing_coulomb, GWI_B_0, GWI_B_INF, "must be >= 0")                               \
    X(A, coulomb_smoothing, GWI_B_0 | GWI_B_X, GWI_B_INF, "must be > 0")
GWI_REAL_RANGES(loss_ranges, gw_sim_loss_params, "loss.", LOSS_RANGES);

static gw_status loss_validate(const gw_sim_loss_params *p, gw_reason *why)
{
    GWI_TRY(gwi_check_reals(p, &loss_reals, why));
    return gwi_check_ranges(p, &loss_ranges, 0, 5, why);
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

gw_status gwi_loss_params_in_why(gw_sim_loss_params *dst, const gw_sim_loss_params *src, gw_reason *why)
{
    (void)gw_sim_loss_params_init(dst); /* NULL: GW_EINVAL, nothing written */
    GWI_TRY(GWI_PARAMS_IN(dst, src, GWI_LAYOUT_SAME(gw_sim_loss_params), why, "loss",
                          "loss.struct_size", "must be sizeof(gw_sim_loss_params) (set by gw_sim_loss_params_init)"));
    return loss_validate(dst, why);
}

gw_status gwi_loss_params_in(gw_sim_loss_params *dst, const gw_sim_loss_params *src)
{
    return gwi_loss_params_in_why(dst, src, NULL);
}

gw_status gw_sim_loss_params_check(const gw_sim_loss_params *p)
{
    gw_sim_loss_params tmp;
    return gwi_loss_params_in(&tmp, p);
}

gw_status gw_sim_loss_params_check_reason(const gw_sim_loss_params *loss, gw_reason *why)
{
    gwi_why_clear(why);
    gw_sim_loss_params tmp;
    return gwi_loss_params_in_why(&tmp, loss, why);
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
    o.rhs_evaluations = 4 * plain + st->rhs;
    o.max_rhs_in_step = st->max_rhs > 4 || plain == 0 ? st->max_rhs : 4;
    return gwi_struct_out(out, &o, sizeof o);
}

#ifdef __OPTIMIZE_SIZE__
size_t gwi_ceil_sub(gw_real lam) { return gwi_ceil_sub_inl(lam); }
#endif
