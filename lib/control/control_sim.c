/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Glue between a controller and a simulator: the controller computes a PTO
 * law once per step from the simulator's state at the step start and tells
 * the simulator that law. The simulator only sees a law source
 * (sim_internal.h); it has no dependency on lib/control.
 */
#include "control/control_internal.h"
#include "sim/sim_internal.h"

static gw_status control_law_source(void *user, const gwi_sim_sample *x, gw_pto_law *law)
{
    gw_control *c = user;
    gw_status st = gwi_control_live(c);
    if (st != GW_OK) return GW_ESTATE;
    if (x->restart) (void)gw_control_reset(c);
    st = gwi_control_adapt(c, x->t, x->precession, x->precession_rate, x->pitch_rate);
    if (st != GW_OK) return st == GW_EINVAL ? GW_ESTATE : st; /* updated elsewhere later */
    *law = *gwi_control_law_get(c);
    return GW_OK;
}

gw_status gw_sim_set_controller(gw_sim *s, gw_control *ctrl)
{
    gw_status st = gwi_sim_live(s);
    if (st != GW_OK) return st;
    if (ctrl && (st = gwi_control_live(ctrl)) != GW_OK) return st;
    return gwi_sim_set_law_source(s, ctrl ? control_law_source : NULL, ctrl,
                                  ctrl ? gwi_control_law_get(ctrl) : NULL);
}
