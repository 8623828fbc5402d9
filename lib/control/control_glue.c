/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Glue between a controller and a simulator, one for both: the controller
 * computes a PTO law once per step from the state at the step start
 * (engine/engine.h gwi_law_sample) and hands the simulator that law
 * (gwi_law_fn). gw_sim and each unit of a gw_body_sim only see a law
 * source (sim_internal.h, body_internal.h); neither depends on lib/control.
 */
#include "common/error_private.h"
#include "body/body_internal.h"
#include "control/control_internal.h"
#include "sim/sim_internal.h"

static gw_status control_law_source(void *user, const gwi_law_sample *x, const gw_pto_law **law)
{
    gw_control *c = user;
    gw_status st = gwi_control_live(c);
    if (st != GW_OK) return GW_ESTATE;
    if (x->restart) (void)gw_control_reset(c);
#ifdef GW_USE_FLOAT
    /* the simulator's exact step, not the difference of float stamps k dt,
     * which stops increasing after 1.5 days at dt 0.01 (issue 25) */
    st = gwi_control_adapt_dt(c, x->t, x->dt, x->precession, x->precession_rate, x->pitch_rate);
#else
    st = gwi_control_adapt(c, x->t, x->precession, x->precession_rate, x->pitch_rate);
#endif
    if (st != GW_OK) return st == GW_EINVAL ? GW_ESTATE : st; /* updated elsewhere later */
    *law = gwi_control_law_get(c);
    return GW_OK;
}

gw_status gw_sim_set_controller(gw_sim *s, gw_control *ctrl)
{
    gw_status st;
    GWI_TRY(st = gwi_sim_live(s));
    if (ctrl && (st = gwi_control_live(ctrl)) != GW_OK) return st;
    return gwi_sim_set_law_source(s, ctrl ? control_law_source : NULL, ctrl,
                                  ctrl ? gwi_control_law_get(ctrl) : NULL);
}

gw_status gw_body_sim_set_controller(gw_body_sim *s, size_t unit, gw_control *ctrl)
{
    gw_status st;
    if (!s) return GW_EINVAL;
    if (ctrl && (st = gwi_control_live(ctrl)) != GW_OK) return st;
    return gwi_body_set_law_source(s, unit, ctrl ? control_law_source : NULL, ctrl,
                                   ctrl ? gwi_control_law_get(ctrl) : NULL);
}
