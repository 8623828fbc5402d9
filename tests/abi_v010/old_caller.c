/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The paper case (examples/auv_paper: FULL model, held spin 2400 rpm,
 * 9434 sin(4.31 t), k = 57.02, c = 40, dt = 0.01 s, 200 s) through calls
 * whose structs are laid out compatibly since v0.1.0. Built against the
 * frozen v0.1.0 headers (tests/abi_v010/gyrowec) and against the current
 * ones; both runs must print the same numbers.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gyrowec/gyrowec.h>

#define PI 3.14159265358979323846

static int fail(const char *what, gw_status st)
{
    fprintf(stderr, "old_caller: %s: %s\n", what, gw_strerror(st));
    return 1;
}

int main(void)
{
    const double num[4] = {6.3731e04, 1.4265e05, 9.8207e04, 0.0};
    const double den[5] = {1.0, 8.1557, 26.2967, 51.6648, 34.5994};
    gw_radfit *fit = NULL;
    gw_hull_params hull;
    gw_gyro_params g;
    gw_pto_params p;
    gw_sim_params sp;
    gw_sim *s = NULL;
    gw_sim_power pw, pa;
    const gw_wave_component wc = {9434.0, 4.31, -PI / 2};
    const gw_wave wave = {1, &wc};
    const size_t nsteps = 20000, nwin = (size_t)(20 * 2 * PI / 4.31 / 0.01 + 0.5);
    double peak = 0, sum2 = 0;
    gw_status st;
    size_t i;

    gw_hull_params_init(&hull);
    hull.inertia = 5418.0;
    hull.a_inf = 4453.64;
    hull.restoring = 176604.0;
    if ((st = gw_radfit_from_tf(4, num, den, hull.a_inf, &fit)) != GW_OK) return fail("gw_radfit_from_tf", st);
    if ((st = gw_radfit_state_space(fit, &hull.radiation)) != GW_OK) return fail("gw_radfit_state_space", st);
    gw_radfit_free(fit);
    gw_gyro_params_init(&g);
    g.spin_inertia = 3.07;
    g.transverse_inertia = 1.53;
    g.spin_speed = 2400.0 * 2 * PI / 60;
    gw_pto_params_init(&p);
    p.stiffness = 57.02;
    p.damping = 40.0;
    gw_sim_params_init(&sp);
    sp.dt = 0.01;
    if ((st = gw_sim_create(&sp, &hull, &g, &p, &wave, &s)) != GW_OK) return fail("gw_sim_create", st);
    memset(&pw, 0, sizeof pw);
    memset(&pa, 0, sizeof pa);
    pw.struct_size = sizeof pw;
    pa.struct_size = sizeof pa;
    for (i = 1; i <= nsteps; ++i) {
        if ((st = gw_sim_step(s, 1)) != GW_OK) return fail("gw_sim_step", st);
        if ((st = gw_sim_get_power(s, &pw)) != GW_OK) return fail("gw_sim_get_power", st);
        if (i == nsteps - nwin) pa = pw;
        if (i > nsteps - nwin) {
            peak = fmax(peak, pw.pto_power);
            sum2 += pw.pto_power * pw.pto_power;
        }
    }
    gw_sim_free(s);
    printf("library %s, headers %s, sizeof(gw_pto_params) %zu\n", gw_version_string(), GW_VERSION_STRING,
           sizeof(gw_pto_params));
    printf("mean absorbed power over the last 20 periods: %.9e W\n",
           (pw.pto_energy - pa.pto_energy) / ((double)nwin * 0.01));
    printf("RMS of -T eps': %.9e W, peak %.9e W\n", sqrt(sum2 / (double)nwin), peak);
    printf("W_pto %.12e J, W_motor %.12e J\n", pw.pto_energy, pw.motor_work);
    return 0;
}
