/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * An outside program against the installed float runtime (libgyrowec_f):
 * built with -DGW_USE_FLOAT (from gyrowec_f.pc or gyrowec::gyrowec_f), it
 * checks that the loaded library is the float build and steps a small hull
 * in caller memory.
 */
#include <gyrowec/gyrowec.h>

#include <stdio.h>

static unsigned char mem[4096] __attribute__((aligned(GW_SIM_ALIGN)));

int main(void)
{
    if (gw_real_size() != sizeof(float) || sizeof(gw_real) != sizeof(float)) {
        fprintf(stderr, "consumer_f: expected the float runtime, gw_real is %zu bytes\n", gw_real_size());
        return 1;
    }
    gw_sim_params sp;
    gw_hull_params hull;
    gw_sim_params_init(&sp);
    gw_hull_params_init(&hull);
    hull.inertia = 10.0f;
    hull.restoring = 1000.0f;
    gw_sim *s = NULL;
    gw_status st = gw_sim_init_static(&sp, &hull, NULL, NULL, NULL, mem, sizeof mem, &s);
    if (st == GW_OK) st = gw_sim_set_moment(s, 10.0f);
    if (st == GW_OK) st = gw_sim_step(s, 100);
    if (st != GW_OK) {
        fprintf(stderr, "consumer_f: %s\n", gw_strerror(st));
        return 1;
    }
    printf("consumer_f: gyrowec %s (float runtime) OK\n", gw_version_string());
    return 0;
}
