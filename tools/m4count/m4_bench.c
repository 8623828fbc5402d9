/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The Cortex-M4F instruction-count benchmark image (tools/m4count): each
 * measured call stands between gw_m4_begin(region) and gw_m4_end(region);
 * m4count.py runs the image under Unicorn and counts what executes between
 * the two markers. Regions:
 *   1  gw_sim_step, the paper's case (tools/firmware/fw_main.c), steady state
 *   2  gw_sim_step driven into the end stop (limit 30 deg, no PTO damping)
 *   3  gw_body_sim_step, tools/firmware/fw_body.c's case (heave, roll,
 *      pitch; twin units; 8 radiation states)
 *   4  gw_control_update, frequency tracking on the paper's plant, after a
 *      60 s warm-up (steady ticks; the ticks with a zero crossing included)
 *   0  an empty region: the markers' own cost, subtracted by the script
 * main() returns 0 on success; any other value names the failing call.
 */
#include <gyrowec/body.h>
#include <gyrowec/control.h>
#include <gyrowec/sim.h>

#include <math.h>

#include "../../tests/support/gw_paper.h"
#include "../firmware/fw_body_case.h"

void gw_m4_begin(unsigned region);
void gw_m4_end(unsigned region);

#define R_(x) ((gw_real)(x))
#define SIM_STEPS 600  /* > 2 x 256: the 256-step phasor renormalisation is seen */
#define STOP_STEPS 400
#define BODY_STEPS 100
#define CTRL_TICKS 600
#define CTRL_WARMUP 6000 /* 60 s: the frequency estimate has settled (steady ticks) */

static _Alignas(GW_SIM_ALIGN) unsigned char sim_mem[GW_SIM_WORKSPACE_BYTES(1)];
static _Alignas(GW_CONTROL_ALIGN) unsigned char ctrl_mem[GW_CONTROL_WORKSPACE_BYTES];
volatile gw_real m4_result[4];

static int paper_sim(gw_sim **sim, gw_real damping, gw_real limit, gw_real amp_scale)
{
    gw_sim_params sp;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_pto_params pto;
    static gw_wave_component comp;
    static gw_wave wave;
    size_t bytes = 0;

    comp = gw_paper_component();
    comp.amplitude *= amp_scale;
    wave.n = 1;
    wave.components = &comp;
    gw_sim_params_init(&sp);
    gw_paper_hull(&hull);
    gw_paper_gyro(&gyro);
    gyro.precession_limit = limit;
    gw_pto_params_init(&pto);
    if (gw_pto_resonant_stiffness(&gyro, comp.omega, &pto.stiffness) != GW_OK) return 1;
    pto.damping = damping;
    if (gw_sim_workspace_size(&sp, &hull, &gyro, &pto, &wave, &bytes) != GW_OK || bytes > sizeof sim_mem)
        return 1;
    return gw_sim_init_static(&sp, &hull, &gyro, &pto, &wave, sim_mem, sizeof sim_mem, sim) != GW_OK;
}

static int bench_sim(void)
{
    gw_sim *sim = 0;
    if (paper_sim(&sim, R_(40.0), R_(INFINITY), R_(1.0))) return 10;
    for (int i = 0; i < SIM_STEPS; ++i) {
        gw_m4_begin(1);
        gw_status st = gw_sim_step(sim, 1);
        gw_m4_end(1);
        if (st != GW_OK) return 11;
    }
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
    gw_sim_get_state(sim, &x);
    m4_result[0] = x.pitch;
    return 0;
}

static int bench_stop(void)
{
    gw_sim *sim = 0;
    if (paper_sim(&sim, R_(0.0), R_(0.5235987756), R_(1.0))) return 20;
    for (int i = 0; i < STOP_STEPS; ++i) {
        gw_m4_begin(2);
        gw_status st = gw_sim_step(sim, 1);
        gw_m4_end(2);
        if (st != GW_OK) return 21;
    }
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
    gw_sim_get_state(sim, &x);
    m4_result[1] = x.precession;
    return 0;
}

static int bench_body(void)
{
    gw_body_sim *s = 0;
    if (fw_body_case(&s) != GW_OK) return 30;
    for (int tick = 0; tick < BODY_STEPS; ++tick) {
        gw_m4_begin(3);
        gw_status st = gw_body_sim_step(s, 1);
        gw_m4_end(3);
        if (st != GW_OK) return 31;
    }
    gw_body_state x = {sizeof x, 0, {0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0}};
    gw_body_sim_get_state(s, &x);
    m4_result[2] = x.x[4];
    return 0;
}

static int bench_control(void)
{
    gw_sim *plant = 0;
    gw_control *ctrl = 0;
    gw_control_params cp;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};

    if (paper_sim(&plant, R_(40.0), R_(INFINITY), R_(1.0))) return 40;
    gw_paper_hull(&hull);
    gw_paper_gyro(&gyro);
    gw_control_params_init(&cp);
    cp.mode = GW_CONTROL_TRACKING;
    cp.omega_init = R_(3.5);
    cp.torque_max = R_(400.0);
    cp.precession_limit = R_(1.3089969); /* 75 deg */
    if (gw_control_init_static(&cp, &hull, &gyro, ctrl_mem, sizeof ctrl_mem, &ctrl) != GW_OK) return 41;
    for (int tick = 0; tick < CTRL_WARMUP + CTRL_TICKS; ++tick) {
        gw_real torque = 0;
        const int measured = tick >= CTRL_WARMUP;
        if (gw_sim_get_state(plant, &x) != GW_OK) return 42;
        if (measured) gw_m4_begin(4);
        gw_status st = gw_control_update(ctrl, x.t, x.precession, x.precession_rate, x.pitch_rate, &torque);
        if (measured) gw_m4_end(4);
        if (st != GW_OK) return 43;
        if (gw_sim_set_pto_torque(plant, torque) != GW_OK || gw_sim_step(plant, 1) != GW_OK) return 44;
    }
    m4_result[3] = x.precession;
    return 0;
}

int main(void)
{
    int rc;
    for (int i = 0; i < 8; ++i) {
        gw_m4_begin(0);
        gw_m4_end(0);
    }
    if ((rc = bench_sim()) != 0) return rc;
    if ((rc = bench_stop()) != 0) return rc;
    if ((rc = bench_body()) != 0) return rc;
    if ((rc = bench_control()) != 0) return rc;
    return 0;
}
