/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Firmware-style main for the Cortex-M4F link check (tools/check-runtime-cross.sh):
 * the pitch-only simulator with the PTO controller in the loop, as a
 * hardware-in-the-loop rig or a model-in-the-loop firmware runs it. The
 * paper's AUV model (tests/support/gw_paper.h) and a frequency-tracking
 * controller (gw_control, impedance rule, precession limit, torque rating)
 * in static buffers: no heap, no stdio; newlib nano with nosys specs. Each
 * tick the controller reads the simulated sensors (gw_sim_get_state), returns
 * the torque command (gw_control_update_dt) and the simulator applies it
 * (gw_sim_set_pto_torque) over one step, as the real drive would.
 * The linked image's text is what such firmware flashes; the script prints
 * the share of it that is the runtime tier (from the map file).
 */
#include <gyrowec/control.h>
#include <gyrowec/sim.h>
#include "../../tests/support/gw_paper.h"

static _Alignas(GW_SIM_ALIGN) unsigned char sim_mem[GW_SIM_WORKSPACE_BYTES(1)];
static _Alignas(GW_CONTROL_ALIGN) unsigned char ctl_mem[GW_CONTROL_WORKSPACE_BYTES];
volatile gw_real fw_result[4];
volatile int fw_status;

int main(void)
{
    gw_sim_params sp;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_control_params cp;
    gw_wave_component comp = gw_paper_component();
    gw_wave wave = {1, &comp};
    gw_sim *sim = 0;
    gw_control *ctl = 0;
    gw_sim_state st = {.struct_size = sizeof(gw_sim_state)};
    gw_control_status cs = {.struct_size = sizeof(gw_control_status)};
    gw_real torque = 0;

    gw_sim_params_init(&sp);
    gw_paper_hull(&hull);
    gw_paper_gyro(&gyro);
    gw_control_params_init(&cp);
    cp.mode = GW_CONTROL_TRACKING;
    cp.omega_init = comp.omega;
    cp.precession_limit = 1;
    cp.torque_max = 5000;

    fw_status = gw_sim_init_static(&sp, &hull, &gyro, 0, &wave, sim_mem, sizeof sim_mem, &sim);
    if (fw_status != GW_OK) return 1;
    fw_status = gw_control_init_static(&cp, &hull, &gyro, ctl_mem, sizeof ctl_mem, &ctl);
    if (fw_status != GW_OK) return 2;
    for (int tick = 0; tick < 1000; ++tick) { /* a fixed-rate loop: one step per tick */
        fw_status = gw_sim_get_state(sim, &st);
        if (fw_status == GW_OK)
            fw_status = gw_control_update_dt(ctl, sp.dt, st.precession, st.precession_rate, st.pitch_rate, &torque);
        if (fw_status == GW_OK) fw_status = gw_sim_set_pto_torque(sim, torque);
        if (fw_status == GW_OK) fw_status = gw_sim_step(sim, 1);
        if (fw_status != GW_OK) return 3;
    }
    gw_control_get_status(ctl, &cs);
    fw_result[0] = st.pitch;
    fw_result[1] = st.precession;
    fw_result[2] = st.pto_power;
    fw_result[3] = cs.omega_filtered;
    return 0;
}
