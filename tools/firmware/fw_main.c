/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Firmware-style main for the Cortex-M4F link check (tools/check-runtime-cross.sh):
 * the paper's AUV model stepped in a static buffer with no heap and no stdio,
 * linked against newlib nano with nosys specs. The radiation coefficients come
 * from tests/support/gw_paper.h (identified on the host by gw_radfit, embedded
 * as constants: the usual firmware flow).
 */
#include <gyrowec/sim.h>
#include "../../tests/support/gw_paper.h"

/* caller memory for the simulator, sized at compile time by the library's
 * bound for a one-component wave (gw_sim_workspace_size is checked below) */
static _Alignas(GW_SIM_ALIGN) unsigned char sim_mem[GW_SIM_WORKSPACE_BYTES(1)];
volatile gw_real fw_result[3];
volatile int fw_status;
volatile size_t fw_sim_bytes;

int main(void)
{
    gw_sim_params sp;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_pto_params pto;
    gw_wave_component comp = gw_paper_component();
    gw_wave wave = {1, &comp};
    gw_sim *sim = 0;
    size_t bytes = 0;

    gw_sim_params_init(&sp);
    gw_paper_hull(&hull);
    gw_paper_gyro(&gyro);
    gw_pto_params_init(&pto);
    gw_pto_resonant_stiffness(&gyro, comp.omega, &pto.stiffness);
    pto.damping = 40;

    fw_status = gw_sim_workspace_size(&sp, &hull, &gyro, &pto, &wave, &bytes);
    fw_sim_bytes = bytes;
    if (fw_status != GW_OK || bytes > sizeof sim_mem) return 1;
    fw_status = gw_sim_init_static(&sp, &hull, &gyro, &pto, &wave, sim_mem, sizeof sim_mem, &sim);
    if (fw_status != GW_OK) return 2;
    for (int tick = 0; tick < 1000; ++tick) { /* a fixed-rate loop: one step per tick */
        fw_status = gw_sim_step(sim, 1);
        if (fw_status != GW_OK) return 3;
    }
    gw_sim_state st = {.struct_size = sizeof(gw_sim_state)};
    gw_sim_get_state(sim, &st);
    fw_result[0] = st.pitch;
    fw_result[1] = st.precession;
    fw_result[2] = st.pto_power;
    return 0;
}
