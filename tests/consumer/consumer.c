/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * A minimal outside program, built against the *installed* gyrowec only
 * (tools/check-install.sh): checks the loaded library's version against the
 * headers and runs the paper's case through the API.md names: radiation
 * from the transfer function (radfit), the hull with and without the gyro
 * (sim), the resonant PTO stiffness (pto), and a hydro data set.
 */
#include <gyrowec/gyrowec.h>

#include <math.h>
#include <stdio.h>

static int fail(const char *what, gw_status st)
{
    fprintf(stderr, "consumer: %s: %s\n", what, gw_strerror(st));
    return 1;
}

int main(void)
{
    if (gw_version_number() != GW_VERSION_NUMBER) {
        fprintf(stderr, "consumer: header %s but library %s\n", GW_VERSION_STRING, gw_version_string());
        return 1;
    }
    const double w[4] = {0.5, 1.0, 2.0, 4.0}, a[4] = {3, 2, 1.5, 1.2}, b[4] = {0.1, 0.5, 0.4, 0.2};
    gw_hydro *h = NULL;
    gw_status st = gw_hydro_create(4, w, a, b, &h);
    if (st != GW_OK || gw_hydro_size(h) != 4) return fail("gw_hydro_create", st);
    gw_hydro_free(h);

    const double num[4] = {6.3731e04, 1.4265e05, 9.8207e04, 0}, den[5] = {1, 8.1557, 26.2967, 51.6648, 34.5994};
    gw_radfit *f = NULL;
    if ((st = gw_radfit_from_tf(4, num, den, 4453.64, &f)) != GW_OK) return fail("gw_radfit_from_tf", st);
    gw_hull_params hull;
    gw_hull_params_init(&hull);
    hull.inertia = 5418;
    hull.a_inf = gw_radfit_ainf(f);
    hull.restoring = 176604;
    if ((st = gw_radfit_state_space(f, &hull.radiation)) != GW_OK) return fail("gw_radfit_state_space", st);
    gw_radfit_free(f);

    gw_gyro_params gyro;
    gw_gyro_params_init(&gyro);
    gyro.spin_inertia = 3.07;
    gyro.transverse_inertia = 1.53;
    gyro.spin_speed = 2400 * 2 * 3.14159265358979323846 / 60;
    gw_pto_params pto;
    gw_pto_params_init(&pto);
    pto.damping = 40;
    if ((st = gw_pto_resonant_stiffness(&gyro, 4.31, &pto.stiffness)) != GW_OK) return fail("resonant k", st);
    gw_wave_component c = {9434, 4.31, -3.14159265358979323846 / 2};
    gw_wave wave = {1, &c};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    double amp[2];
    for (int g = 0; g < 2; ++g) {
        gw_sim *s = NULL;
        if ((st = gw_sim_create(&sp, &hull, g ? &gyro : NULL, g ? &pto : NULL, &wave, &s)) != GW_OK)
            return fail("gw_sim_create", st);
        double lo = 1e9, hi = -1e9;
        for (int i = 0; i < 20000; ++i) {
            gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
            if ((st = gw_sim_step(s, 1)) != GW_OK) return fail("gw_sim_step", st);
            gw_sim_get_state(s, &x);
            if (i >= 17000) lo = fmin(lo, x.pitch), hi = fmax(hi, x.pitch);
        }
        amp[g] = 0.5 * (hi - lo) * 180 / 3.14159265358979323846;
        gw_sim_free(s);
    }
    if (fabs(amp[0] - 10.63) > 0.02 || !(amp[1] < amp[0])) {
        fprintf(stderr, "consumer: pitch amplitude %.3f (no gyro), %.3f (gyro) deg\n", amp[0], amp[1]);
        return 1;
    }
    printf("consumer: gyrowec %s OK (paper case: pitch %.2f deg without, %.2f deg with the gyro; k = %.2f)\n",
           gw_version_string(), amp[0], amp[1], (double)pto.stiffness);
    return 0;
}
