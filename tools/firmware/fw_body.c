/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Firmware-style main for the Cortex-M4F link check of the six-DOF body
 * (tools/check-runtime-cross.sh): the case of fw_body_case.h (heave-roll-pitch
 * hull, twin gyro units, 8 radiation states) stepped in static memory; no
 * heap, no stdio; linked against newlib nano with nosys specs.
 */
#include "fw_body_case.h"

volatile gw_real fw_result[3];
volatile int fw_status;

int main(void)
{
    gw_body_sim *s = 0;
    fw_status = fw_body_case(&s);
    if (fw_status != GW_OK) return 1;
    for (int tick = 0; tick < 1000; ++tick) {
        fw_status = gw_body_sim_step(s, 1);
        if (fw_status != GW_OK) return 2;
    }
    gw_body_state x = {sizeof x, 0, {0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0}};
    gw_body_sim_get_state(s, &x);
    fw_result[0] = x.x[2];
    fw_result[1] = x.x[3];
    fw_result[2] = x.x[4];
    return 0;
}
