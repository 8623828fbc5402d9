/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The firmware option GW_NO_ENERGY_AUDIT (docs/embedding.md): the pitch-only
 * simulator built from the runtime sources without its energy integrals.
 * Truth: a hull alone without radiation is the damped oscillator
 * (I + A) d'' + b d' + G d = 0, whose closed form the RK4 (dt = 0.01, far
 * below the period) follows to 1e-8; with the paper's gyro, PTO and wave the
 * run stays finite and counts its steps; the audit getters say GW_EUNSUP.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <string.h>

#include <gyrowec/sim.h>

/* largest error against the closed form over 10 s at step dt */
static double decay_err(double dt)
{
    gw_hull_params h;
    gw_hull_params_init(&h);
    h.inertia = 5418;
    h.a_inf = 4453.64;
    h.restoring = 176604;
    h.linear_damping = 2000;
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.pitch0 = 0.1;
    sp.dt = dt;
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, NULL, NULL, NULL, &s));
    const double m = 5418 + 4453.64, k = 176604, b = 2000;
    const double wn = sqrt(k / m), z = b / (2 * sqrt(k * m)), wd = wn * sqrt(1 - z * z);
    const int n = (int)lround(10.0 / dt);
    double err = 0;
    for (int i = 1; i <= n; ++i) {
        gw_assert_ok(gw_sim_step(s, 1));
        gw_sim_state x = {.struct_size = sizeof x};
        gw_assert_ok(gw_sim_get_state(s, &x));
        const double t = dt * i;
        const double ex = 0.1 * exp(-z * wn * t) * (cos(wd * t) + z * wn / wd * sin(wd * t));
        err = fmax(err, fabs(x.pitch - ex));
    }
    gw_sim_energy e = {.struct_size = sizeof e};
    gw_assert_status(gw_sim_get_energy(s, &e), GW_EUNSUP);
    gw_sim_free(s);
    return err;
}

/* fourth order: halving dt divides the error by about 16 */
static void test_decay(void **st)
{
    (void)st;
    const double e1 = decay_err(0.01), e2 = decay_err(0.005);
    print_message("no-audit build: decay error %.2e (dt 0.01), %.2e (dt 0.005), ratio %.2f\n", e1, e2, e1 / e2);
    assert_true(e1 < 1e-6);
    assert_true(e1 / e2 > 13 && e1 / e2 < 19);
}

static void test_paper_case(void **st)
{
    (void)st;
    gw_hull_params h;
    gw_paper_hull(&h);
    gw_gyro_params g;
    gw_paper_gyro(&g);
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = 28.42;
    p.damping = 40;
    gw_wave_component c = gw_paper_component();
    gw_wave w = {1, &c};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, &g, &p, &w, &s));
    gw_assert_ok(gw_sim_step(s, 3000));
    gw_sim_state x = {.struct_size = sizeof x};
    gw_assert_ok(gw_sim_get_state(s, &x));
    /* the paper's steady pitch amplitude is about 0.13 rad (test_sim_paper) */
    assert_true(isfinite(x.pitch) && fabs(x.pitch) < 0.3 && fabs(x.precession) < 2);
    gw_step_stats t = {.struct_size = sizeof t};
    gw_assert_ok(gw_sim_get_stats(s, &t));
    assert_true(t.steps == 3000 && t.substeps == 3000);
    gw_sim_power pw = {.struct_size = sizeof pw};
    gw_assert_status(gw_sim_get_power(s, &pw), GW_EUNSUP);
    gw_real loss = 1;
    gw_assert_ok(gw_sim_get_endstop(s, NULL, NULL, NULL, &loss));
    assert_true(loss == 0);
    gw_sim_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_decay),
        cmocka_unit_test(test_paper_case),
    };
    return gw_run_tests(tests);
}
