/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The six-DOF firmware case shared by tools/firmware/fw_body.c (the
 * Cortex-M4F link check) and tools/m4count/m4_bench.c (the instruction
 * count): a heave-roll-pitch hull with a twin pair of gyro units and
 * FW_BODY_NRAD radiation states in static memory, sized at compile time with
 * GW_BODY_WORKSPACE_BYTES; no heap, no stdio.
 */
#ifndef GW_FW_BODY_CASE_H
#define GW_FW_BODY_CASE_H

#include <gyrowec/body.h>

#define FW_BODY_NRAD 8
#define FW_R(x) ((gw_real)(x))

static unsigned char fw_body_mem[GW_BODY_WORKSPACE_BYTES(FW_BODY_NRAD, 2, 1)]
    __attribute__((aligned(GW_BODY_ALIGN)));

/* Places the case's simulator in fw_body_mem; the status of gw_body_sim_init_static. */
static gw_status fw_body_case(gw_body_sim **s)
{
    static gw_real rad_a[FW_BODY_NRAD * FW_BODY_NRAD], rad_b[FW_BODY_NRAD * 6], rad_c[6 * FW_BODY_NRAD];
    static gw_real om[1] = {FW_R(4.31)};
    static gw_real amp[6] = {0, 0, FW_R(5000.0), 0, FW_R(9434.0), 0};
    static gw_real ph[6] = {0, 0, 0, 0, FW_R(-1.5707963), 0};
    gw_body_wave w = {sizeof w, 1, om, amp, ph};
    gw_sim_params sp;
    gw_body_params b;
    gw_gyro_params g;
    gw_pto_params p;
    gw_unit_params u[2];
    int i;

    gw_sim_params_init(&sp);
    gw_body_params_init(&b);
    b.dof_mask = GW_DOF_HEAVE | GW_DOF_ROLL | GW_DOF_PITCH;
    b.mass[14] = FW_R(2000.0);
    b.mass[21] = FW_R(900.0);
    b.mass[28] = FW_R(5418.0);
    b.a_inf[14] = FW_R(1500.0);
    b.a_inf[28] = FW_R(4453.64);
    b.restoring[14] = FW_R(30000.0);
    b.restoring[21] = FW_R(9000.0);
    b.restoring[28] = FW_R(176604.0);
    for (i = 0; i < FW_BODY_NRAD / 2; ++i) {
        rad_a[(2 * i) * FW_BODY_NRAD + 2 * i] = rad_a[(2 * i + 1) * FW_BODY_NRAD + 2 * i + 1] = FW_R(-1.0);
        rad_a[(2 * i) * FW_BODY_NRAD + 2 * i + 1] = (gw_real)(1 + i);
        rad_a[(2 * i + 1) * FW_BODY_NRAD + 2 * i] = (gw_real)(-1 - i);
        rad_b[(2 * i) * 6 + 4] = rad_c[4 * FW_BODY_NRAD + 2 * i] = FW_R(100.0);
        rad_b[(2 * i + 1) * 6 + 2] = rad_c[2 * FW_BODY_NRAD + 2 * i + 1] = FW_R(50.0);
    }
    gw_radiation_mimo r = {sizeof r, FW_BODY_NRAD, rad_a, rad_b, rad_c};
    b.radiation = &r;
    gw_gyro_params_init(&g);
    g.spin_inertia = FW_R(3.07);
    g.transverse_inertia = FW_R(1.53);
    g.spin_speed = FW_R(251.327);
    gw_pto_params_init(&p);
    p.stiffness = FW_R(28.42);
    p.damping = FW_R(40.0);
    for (i = 0; i < 2; ++i) {
        gw_unit_params_init(&u[i]);
        u[i].gyro = &g;
        u[i].pto = &p;
    }
    u[1].mount[4] = u[1].mount[8] = FW_R(-1.0); /* twin */
    return gw_body_sim_init_static(&sp, &b, u, 2, &w, fw_body_mem, sizeof fw_body_mem, s);
}

#endif /* GW_FW_BODY_CASE_H */
