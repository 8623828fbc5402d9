/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Firmware-style main for the Cortex-M4F link check of the six-DOF body
 * (tools/check-runtime-cross.sh): a heave-roll-pitch hull with a twin pair of
 * gyro units and 8 radiation states, stepped in a static buffer sized at
 * compile time with GW_BODY_WORKSPACE_BYTES; no heap, no stdio; linked
 * against newlib nano with nosys specs.
 */
#include <gyrowec/body.h>

#define NRAD 8
#define R_(x) ((gw_real)(x))
static unsigned char body_mem[GW_BODY_WORKSPACE_BYTES(NRAD, 2, 1)] __attribute__((aligned(GW_BODY_ALIGN)));
static gw_real rad_a[NRAD * NRAD], rad_b[NRAD * 6], rad_c[6 * NRAD];
volatile gw_real fw_result[3];
volatile int fw_status;

int main(void)
{
    gw_sim_params sp;
    gw_body_params b;
    gw_gyro_params g;
    gw_pto_params p;
    gw_unit_params u[2];
    gw_body_sim *s = 0;
    gw_real om[1] = {R_(4.31)};
    gw_real amp[6] = {0, 0, R_(5000.0), 0, R_(9434.0), 0}, ph[6] = {0, 0, 0, 0, R_(-1.5707963), 0};
    gw_body_wave w = {sizeof w, 1, om, amp, ph};
    int i;

    gw_sim_params_init(&sp);
    gw_body_params_init(&b);
    b.dof_mask = GW_DOF_HEAVE | GW_DOF_ROLL | GW_DOF_PITCH;
    b.mass[14] = R_(2000.0);
    b.mass[21] = R_(900.0);
    b.mass[28] = R_(5418.0);
    b.a_inf[14] = R_(1500.0);
    b.a_inf[28] = R_(4453.64);
    b.restoring[14] = R_(30000.0);
    b.restoring[21] = R_(9000.0);
    b.restoring[28] = R_(176604.0);
    for (i = 0; i < NRAD / 2; ++i) {
        rad_a[(2 * i) * NRAD + 2 * i] = rad_a[(2 * i + 1) * NRAD + 2 * i + 1] = R_(-1.0);
        rad_a[(2 * i) * NRAD + 2 * i + 1] = (gw_real)(1 + i);
        rad_a[(2 * i + 1) * NRAD + 2 * i] = (gw_real)(-1 - i);
        rad_b[(2 * i) * 6 + 4] = rad_c[4 * NRAD + 2 * i] = R_(100.0);
        rad_b[(2 * i + 1) * 6 + 2] = rad_c[2 * NRAD + 2 * i + 1] = R_(50.0);
    }
    gw_radiation_mimo r = {sizeof r, NRAD, rad_a, rad_b, rad_c};
    b.radiation = &r;
    gw_gyro_params_init(&g);
    g.spin_inertia = R_(3.07);
    g.transverse_inertia = R_(1.53);
    g.spin_speed = R_(251.327);
    gw_pto_params_init(&p);
    p.stiffness = R_(28.42);
    p.damping = R_(40.0);
    for (i = 0; i < 2; ++i) {
        gw_unit_params_init(&u[i]);
        u[i].gyro = &g;
        u[i].pto = &p;
    }
    u[1].mount[4] = u[1].mount[8] = R_(-1.0); /* twin */
    fw_status = gw_body_sim_init_static(&sp, &b, u, 2, &w, body_mem, sizeof body_mem, &s);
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
