/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Twin units (physics.md section 9): on a port-starboard symmetric hull in
 * head seas (excitation in surge, heave and pitch only), all six DOFs
 * active, a single unit (identity mount) puts a yaw moment of twice the
 * wave frequency on the hull and makes it yaw and roll; a counter-rotating
 * twin pair (R2 = R1 diag(1, -1, -1)) mirrors its precession (eps2 = -eps1),
 * adds the pitch moments and cancels the yaw and roll moments, so sway,
 * roll and yaw stay at zero to rounding.
 */
#include "gw_test.h"
#include "gw_body_fixture.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

typedef struct twin_out {
    double pitch_amp, sway_max, roll_max, yaw_max;
    double yaw_m1, yaw_sum, pitch_m1, pitch_diff, eps_sum, eps_max;
    double yaw_w1, yaw_w2; /* amplitude of unit 1's yaw moment at w and 2w */
    double power;
} twin_out;

static void run(int twin, gw_gyro_model model, twin_out *o)
{
    const double w = 2.2;
    gw_body_params b;
    gwt_rad R;
    gwt_hull(&b, GW_DOF_ALL);
    gwt_radiation(&R, 0);
    b.radiation = &R.r;
    gw_gyro_params g;
    gwt_gyro(&g, model, GW_SPIN_HELD);
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = (gw_real)((1.53 + 0.3) * w * w);
    p.damping = (gw_real)150;
    gw_unit_params u[2];
    for (int k = 0; k < 2; ++k) {
        gw_unit_params_init(&u[k]);
        u[k].gyro = &g;
        u[k].pto = &p;
    }
    gwt_twin(u[0].mount, u[1].mount);
    gw_real om[1] = {(gw_real)w};
    gw_real amp[6] = {750, 0, 2000, 0, 1500, 0}, ph[6] = {0.3, 0, -1.0, 0, 0.5, 0};
    gw_body_wave bw = {sizeof bw, 1, om, amp, ph};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_body_sim *s = NULL;
    gw_assert_ok(gw_body_sim_create(&sp, &b, u, twin ? 2 : 1, &bw, &s));
    memset(o, 0, sizeof *o);
    gw_sine_fit f1, f2, fp;
    gw_sine_fit_init(&f1);
    gw_sine_fit_init(&f2);
    gw_sine_fit_init(&fp);
    GWT_OUT(gw_body_energy, e0);
    const size_t n0 = 6000, n = 12000; /* 60 s transient, then 60 s */
    for (size_t i = 0; i < n; ++i) {
        gw_assert_ok(gw_body_sim_step(s, 1));
        GWT_OUT(gw_body_state, x);
        gw_assert_ok(gw_body_sim_get_state(s, &x));
        GWT_OUT(gw_unit_state, a);
        GWT_OUT(gw_unit_state, c);
        gw_assert_ok(gw_body_sim_get_unit(s, 0, &a));
        if (twin) gw_assert_ok(gw_body_sim_get_unit(s, 1, &c));
        if (i + 1 == n0) gw_assert_ok(gw_body_sim_get_energy(s, &e0));
        if (i < n0) continue;
        const double t = (double)x.t;
        gw_sine_fit_add(&fp, w, t, x.x[4]);
        o->sway_max = fmax(o->sway_max, fabs(x.x[1]));
        o->roll_max = fmax(o->roll_max, fabs(x.x[3]));
        o->yaw_max = fmax(o->yaw_max, fabs(x.x[5]));
        o->yaw_m1 = fmax(o->yaw_m1, fabs(a.moment_on_hull[2]));
        o->pitch_m1 = fmax(o->pitch_m1, fabs(a.moment_on_hull[1]));
        o->eps_max = fmax(o->eps_max, fabs(a.precession));
        gw_sine_fit_add(&f1, w, t, a.moment_on_hull[2]);
        gw_sine_fit_add(&f2, 2 * w, t, a.moment_on_hull[2]);
        if (twin) {
            o->yaw_sum = fmax(o->yaw_sum, fabs((double)a.moment_on_hull[2] + (double)c.moment_on_hull[2]));
            o->pitch_diff = fmax(o->pitch_diff, fabs((double)a.moment_on_hull[1] - (double)c.moment_on_hull[1]));
            o->eps_sum = fmax(o->eps_sum, fabs((double)a.precession + (double)c.precession));
        }
    }
    GWT_OUT(gw_body_energy, e1);
    gw_assert_ok(gw_body_sim_get_energy(s, &e1));
    o->power = ((double)e1.pto_energy - (double)e0.pto_energy) / 60.0;
    double ca, sa;
    gw_sine_fit_solve(&fp, &ca, &sa, NULL);
    o->pitch_amp = hypot(ca, sa);
    gw_sine_fit_solve(&f1, &ca, &sa, NULL);
    o->yaw_w1 = hypot(ca, sa);
    gw_sine_fit_solve(&f2, &ca, &sa, NULL);
    o->yaw_w2 = hypot(ca, sa);
    print_message("%s model %d: pitch %.4g rad, sway %.3g m, roll %.3g rad, yaw %.3g rad; |eps| %.3g; unit 1: "
                  "|M_yaw| %.4g N m (at w %.3g, at 2w %.4g), |M_pitch| %.4g; twin: |M_yaw1 + M_yaw2| %.3g, "
                  "|M_pitch1 - M_pitch2| %.3g, |eps1 + eps2| %.3g; power %.4g W\n",
                  twin ? "twin  " : "single", (int)model, o->pitch_amp, o->sway_max, o->roll_max, o->yaw_max,
                  o->eps_max, o->yaw_m1, o->yaw_w1, o->yaw_w2, o->pitch_m1, o->yaw_sum, o->pitch_diff,
                  o->eps_sum, o->power);
    gw_body_sim_free(s);
}

static void check_model(gw_gyro_model model)
{
    twin_out a, b;
    run(0, model, &a);
    run(1, model, &b);
    /* single unit: a large yaw moment, mostly at 2w, that yaws and rolls the hull */
    assert_true(a.eps_max > 0.3);
    assert_true(a.yaw_m1 > 0.05 * a.pitch_m1);
    assert_true(a.yaw_w2 > 3 * a.yaw_w1);
    assert_true(a.yaw_max > 1e-4 * a.pitch_amp);
    assert_true(a.roll_max > 1e-4 * a.pitch_amp);
    /* twin: mirrored precession, equal pitch moments, cancelled yaw moment,
     * no asymmetric motion (rounding; float: its own rounding) */
    const double r = GW_TOL(1e-9, 1e-4);
    assert_true(b.eps_sum < r * b.eps_max);
    assert_true(b.yaw_sum < r * b.yaw_m1);
    assert_true(b.pitch_diff < r * b.pitch_m1);
    assert_true(b.sway_max < r * b.pitch_amp);
    assert_true(b.roll_max < r * b.pitch_amp);
    assert_true(b.yaw_max < r * b.pitch_amp);
    assert_true(b.power > 0 && a.power > 0);
}

static void test_twin_full(void **st)
{
    (void)st;
    check_model(GW_GYRO_FULL);
}

static void test_twin_reduced(void **st)
{
    (void)st;
    check_model(GW_GYRO_REDUCED);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_twin_full),
        cmocka_unit_test(test_twin_reduced),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
