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
 *   5  gw_sim_step at the end stop with a saturating PTO: region 2's case
 *      with a power rating (power_max 10 W) that switches on and off
 *      inside contact steps (a located event of the contact integrator,
 *      docs/physics.md section 4): the worst step a firmware must plan for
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
#define SAT_POWER_MAX 10.0 /* [W]: switches inside contact steps (checked below) */
#define BODY_STEPS 100
#define CTRL_TICKS 600
#define CTRL_WARMUP 6000 /* 60 s: the frequency estimate has settled (steady ticks) */

static _Alignas(GW_SIM_ALIGN) unsigned char sim_mem[GW_SIM_WORKSPACE_BYTES(1)];
static _Alignas(GW_CONTROL_ALIGN) unsigned char ctrl_mem[GW_CONTROL_WORKSPACE_BYTES];
volatile gw_real m4_result[5];
volatile unsigned long m4_sat_switches; /* region 5: contact steps whose saturation switched */

/* power_max: INFINITY, or a power rating [W] set with the PTO's law, which
 * is then written to *law (when law is not NULL). */
static int paper_sim(gw_sim **sim, gw_real damping, gw_real limit, gw_real amp_scale, gw_real power_max,
                     gw_pto_law *law)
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
    if (gw_sim_init_static(&sp, &hull, &gyro, &pto, &wave, sim_mem, sizeof sim_mem, sim) != GW_OK) return 1;
    if (isfinite(power_max)) {
        gw_pto_law rated;
        if (gw_pto_law_from_params(&pto, &rated) != GW_OK) return 1;
        rated.power_max = power_max;
        if (gw_sim_set_pto_law(*sim, &rated) != GW_OK) return 1;
        if (law) *law = rated;
    }
    return 0;
}

static int bench_sim(void)
{
    gw_sim *sim = 0;
    if (paper_sim(&sim, R_(40.0), R_(INFINITY), R_(1.0), R_(INFINITY), 0)) return 10;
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

static int bench_stop(uint64_t *rhs)
{
    gw_sim *sim = 0;
    gw_step_stats ss = {.struct_size = sizeof(gw_step_stats)};
    if (paper_sim(&sim, R_(0.0), R_(0.5235987756), R_(1.0), R_(INFINITY), 0)) return 20;
    for (int i = 0; i < STOP_STEPS; ++i) {
        gw_m4_begin(2);
        gw_status st = gw_sim_step(sim, 1);
        gw_m4_end(2);
        if (st != GW_OK) return 21;
    }
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
    gw_sim_get_state(sim, &x);
    m4_result[1] = x.precession;
    if (gw_sim_get_stats(sim, &ss) != GW_OK) return 22;
    *rhs = ss.rhs_evaluations;
    return 0;
}

/* Region 2's case with a power rating. A step counts as a switch inside
 * contact when the gimbal is beyond the limit at its start or end and the
 * rating binds (the unrated law's |T eps'| above power_max) at one end
 * only; main() fails when there is none, or when the rated run takes no
 * more right-hand sides than region 2's (then the rating changed nothing
 * and the region would be region 2). The law is evaluated from the state
 * (gw_sim_get_power is not in the GW_NO_ENERGY_AUDIT build). */
static int sat_bound(gw_sim *sim, const gw_pto_law *law, gw_sim_state *x, int *bound)
{
    gw_pto_law unrated = *law;
    gw_real torque = 0;
    unrated.power_max = R_(INFINITY);
    if (gw_sim_get_state(sim, x) != GW_OK) return 1;
    if (gw_pto_law_torque(&unrated, x->precession, x->precession_rate, &torque, 0) != GW_OK) return 1;
    *bound = fabs((double)torque * (double)x->precession_rate) > (double)law->power_max;
    return 0;
}

static int bench_stop_sat(uint64_t unrated_rhs)
{
    gw_sim *sim = 0;
    const gw_real limit = R_(0.5235987756);
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
    gw_step_stats ss = {.struct_size = sizeof(gw_step_stats)};
    int bound0 = 0, bound1 = 0, in0 = 0;
    unsigned long switches = 0;
    gw_pto_law law;

    if (paper_sim(&sim, R_(0.0), limit, R_(1.0), R_(SAT_POWER_MAX), &law)) return 50;
    if (sat_bound(sim, &law, &x, &bound0)) return 52;
    in0 = fabs((double)x.precession) > (double)limit;
    for (int i = 0; i < STOP_STEPS; ++i) {
        gw_m4_begin(5);
        gw_status st = gw_sim_step(sim, 1);
        gw_m4_end(5);
        if (st != GW_OK) return 51;
        if (sat_bound(sim, &law, &x, &bound1)) return 52;
        const int in1 = fabs((double)x.precession) > (double)limit;
        if ((in0 || in1) && bound0 != bound1) ++switches;
        bound0 = bound1;
        in0 = in1;
    }
    if (gw_sim_get_stats(sim, &ss) != GW_OK) return 52;
    m4_sat_switches = switches;
    m4_result[4] = x.precession;
    if (switches == 0) return 53;                     /* the rating never switched in contact */
    if (ss.rhs_evaluations <= unrated_rhs) return 54; /* the rating cost nothing: region 2's case */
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

    if (paper_sim(&plant, R_(40.0), R_(INFINITY), R_(1.0), R_(INFINITY), 0)) return 40;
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
    uint64_t stop_rhs = 0;
    for (int i = 0; i < 8; ++i) {
        gw_m4_begin(0);
        gw_m4_end(0);
    }
    if ((rc = bench_sim()) != 0) return rc;
    if ((rc = bench_stop(&stop_rhs)) != 0) return rc;
    if ((rc = bench_stop_sat(stop_rhs)) != 0) return rc;
    if ((rc = bench_body()) != 0) return rc;
    if ((rc = bench_control()) != 0) return rc;
    return 0;
}
