/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * bench_sizes: the memory a runtime object needs, as docs/embedding.md
 * quotes it (section 1): gw_sim_workspace_size for the paper's hull (order-4
 * radiation) with 1, 10 and 200 wave components, and
 * gw_control_workspace_size. Built twice: bench_sizes (double, libgyrowec)
 * and bench_sizes_f (float, libgyrowec_f). Prints a table; the numbers in the
 * docs are this program's output on the machine named there.
 */
#include <stdio.h>

#include <gyrowec/gyrowec.h>

static const double A[16] = {-4.4718779429949223, 0, 0, 0, 0, -1.2864733333907805, 2.3043134828729279, 0,
                             0, -2.3043134828729279, -1.2864733333907805, 0, 0, 0, 0, -1.1108753902235173};
static const double B[4] = {251.49384706740949, 201.4708209797364, 0, 33.733437847208037};
static const double C[4] = {251.49384706740949, 8.0398228803009584, 201.31033990906278, -33.733437847208037};

int main(void)
{
    gw_sim_params sp;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_pto_params pto;
    gw_control_params cp;
    static gw_wave_component comp[200];
    const size_t ns[3] = {1, 10, 200};
    size_t bytes = 0, i;
    gw_sim_params_init(&sp);
    gw_hull_params_init(&hull);
    hull.inertia = (gw_real)5418.0;
    hull.a_inf = (gw_real)4453.64;
    hull.restoring = (gw_real)176604.0;
    hull.radiation.order = 4;
    for (i = 0; i < 16; ++i) hull.radiation.a[i] = (gw_real)A[i];
    for (i = 0; i < 4; ++i) hull.radiation.b[i] = (gw_real)B[i], hull.radiation.c[i] = (gw_real)C[i];
    gw_gyro_params_init(&gyro);
    gyro.spin_inertia = (gw_real)3.07;
    gyro.transverse_inertia = (gw_real)1.53;
    gyro.spin_speed = (gw_real)251.32741228718345;
    gw_pto_params_init(&pto);
    pto.stiffness = (gw_real)28.42;
    pto.damping = (gw_real)40.0;
    for (i = 0; i < 200; ++i) {
        comp[i].amplitude = (gw_real)9434.0;
        comp[i].omega = (gw_real)(1.0 + 0.01 * (double)i);
        comp[i].phase = (gw_real)0.0;
    }
    printf("gyrowec %s, gw_real = %s (%zu B), sizeof(void *) = %zu B\n", gw_version_string(),
           gw_real_size() == sizeof(float) ? "float" : "double", gw_real_size(), sizeof(void *));
    for (i = 0; i < 3; ++i) {
        gw_wave w = {ns[i], comp};
        if (gw_sim_workspace_size(&sp, &hull, &gyro, &pto, &w, &bytes) != GW_OK) return 1;
        printf("gw_sim_workspace_size, order-4 radiation, %3zu wave component(s): %6zu B\n", ns[i], bytes);
    }
    gw_control_params_init(&cp);
    cp.mode = GW_CONTROL_TRACKING;
    cp.stiffness = (gw_real)28.42;
    cp.damping = (gw_real)40.0;
    cp.omega_init = (gw_real)4.31;
    if (gw_control_workspace_size(&cp, &hull, &gyro, &bytes) != GW_OK) return 1;
    printf("gw_control_workspace_size, tracking:                        %6zu B\n", bytes);
    printf("alignment: GW_SIM_ALIGN = %d, GW_CONTROL_ALIGN = %d\n", (int)GW_SIM_ALIGN, (int)GW_CONTROL_ALIGN);
    return 0;
}
