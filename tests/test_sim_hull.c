/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Simulator, hull alone: the steady response to a regular moment equals
 * gw_hull_response (amplitude and phase, 1e-4), a dense realisation of the
 * radiation gives the same trajectory as the modal one, and a constant
 * co-simulation moment from gw_sim_set_moment settles at M / G.
 */
#include "gw_test.h"

#include <math.h>
#include <string.h>

#include <gyrowec/sim.h>
#include "sim/sim_internal.h"

static const double AL = 3.0, WR = 2.0, ZR = 0.4, BE = 1.5, A1 = 0.7;

/* K(s) = AL s/(s^2 + 2 ZR WR s + WR^2) + BE/(s + A1), modal: 2x2 block, 1x1 block. */
static void hull_modal(gw_hull_params *p)
{
    gw_hull_params_init(p);
    p->inertia = 2.0;
    p->a_inf = 0.7;
    p->restoring = 9.0;
    p->linear_damping = 0.25;
    gw_radiation *r = &p->radiation;
    r->order = 3;
    r->a[0 * 3 + 1] = 1.0;
    r->a[1 * 3 + 0] = -WR * WR;
    r->a[1 * 3 + 1] = -2 * ZR * WR;
    r->b[1] = 1.0;
    r->c[1] = AL;
    r->a[2 * 3 + 2] = -A1;
    r->b[2] = 1.0;
    r->c[2] = BE;
}

/* The same kernel with states mixed by x' = T x, T = [[1,1,0],[0,1,1],[1,0,1]]/..:
 * A' = T A T^-1, B' = T B, C' = C T^-1 (T^-1 of this T is known in closed form). */
static void hull_dense(gw_hull_params *p)
{
    gw_hull_params m;
    hull_modal(&m);
    *p = m;
    const double T[9] = {1, 1, 0, 0, 1, 1, 1, 0, 1};
    const double Ti[9] = {0.5, -0.5, 0.5, 0.5, 0.5, -0.5, -0.5, 0.5, 0.5};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            double acc = 0;
            for (int k = 0; k < 3; ++k)
                for (int l = 0; l < 3; ++l) acc += T[i * 3 + k] * m.radiation.a[k * 3 + l] * Ti[l * 3 + j];
            p->radiation.a[i * 3 + j] = acc;
        }
    for (int i = 0; i < 3; ++i) {
        double b = 0, c = 0;
        for (int k = 0; k < 3; ++k) {
            b += T[i * 3 + k] * m.radiation.b[k];
            c += m.radiation.c[k] * Ti[k * 3 + i];
        }
        p->radiation.b[i] = b;
        p->radiation.c[i] = c;
    }
}

static void test_steady_response(void **state)
{
    (void)state;
    const double F = 1.3, W = 1.2, PH = 0.4;
    gw_hull_params h;
    hull_modal(&h);
    gw_wave_component wc = {F, W, PH};
    gw_wave wave = {1, &wc};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, NULL, NULL, &wave, &s));
    assert_int_equal(gwi_sim_radiation_modal(s), 1);
    gw_assert_ok(gw_sim_step(s, 8000)); /* 80 s: transients decay below 1e-7 */
    gw_sine_fit f;
    gw_sine_fit_init(&f);
    for (int i = 0; i < 2000; ++i) {
        gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
        gw_assert_ok(gw_sim_step(s, 1));
        gw_assert_ok(gw_sim_get_state(s, &x));
        gw_sine_fit_add(&f, W, x.t, x.pitch);
    }
    double a, b, c0;
    gw_sine_fit_solve(&f, &a, &b, &c0);
    /* expected: pitch = Re{H F e^{j(wt + p)}} = a cos wt + b sin wt */
    gw_real hre, him;
    gw_assert_ok(gw_hull_response(&h, W, &hre, &him));
    double zre = F * (hre * cos(PH) - him * sin(PH)), zim = F * (hre * sin(PH) + him * cos(PH));
    double amp = hypot(a, b), amp_ref = hypot(zre, zim);
    double ph = atan2(-b, a), ph_ref = atan2(zim, zre);
    gw_assert_near(amp, amp_ref, 1e-4, 0);
    gw_assert_near(ph, ph_ref, 0, 1e-4);
    gw_assert_near(c0, 0.0, 0, 1e-4 * amp_ref);
    gw_sim_free(s);
}

static void test_dense_equals_modal(void **state)
{
    (void)state;
    gw_hull_params hm, hd;
    hull_modal(&hm);
    hull_dense(&hd);
    gw_wave_component wc[2] = {{1.3, 1.2, 0.4}, {0.5, 3.1, -1.0}};
    gw_wave wave = {2, wc};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.pitch0 = 0.05;
    gw_sim *sm = NULL, *sd = NULL;
    gw_assert_ok(gw_sim_create(&sp, &hm, NULL, NULL, &wave, &sm));
    gw_assert_ok(gw_sim_create(&sp, &hd, NULL, NULL, &wave, &sd));
    assert_int_equal(gwi_sim_radiation_modal(sm), 1);
    assert_int_equal(gwi_sim_radiation_modal(sd), 0);
    gw_assert_ok(gw_sim_step(sm, 3000));
    gw_assert_ok(gw_sim_step(sd, 3000));
    gw_sim_state a = {.struct_size = sizeof(gw_sim_state)}, b = {.struct_size = sizeof(gw_sim_state)};
    gw_sim_get_state(sm, &a);
    gw_sim_get_state(sd, &b);
    gw_assert_near(b.pitch, a.pitch, GW_TOL(1e-9, 2e-4), GW_TOL(1e-12, 1e-9));
    gw_assert_near(b.pitch_rate, a.pitch_rate, GW_TOL(1e-9, 2e-4), GW_TOL(1e-12, 1e-9));
    gw_assert_near(b.radiation_moment, a.radiation_moment, GW_TOL(1e-9, 2e-4), GW_TOL(1e-12, 1e-9));
    gw_sim_energy ea = {.struct_size = sizeof(gw_sim_energy)}, eb = {.struct_size = sizeof(gw_sim_energy)};
    gw_sim_get_energy(sm, &ea);
    gw_sim_get_energy(sd, &eb);
    gw_assert_near(eb.radiated_energy, ea.radiated_energy, GW_TOL(1e-9, 1e-5), GW_TOL(1e-12, 1e-9));
    gw_sim_free(sm);
    gw_sim_free(sd);
}

static void test_cosim_constant_moment(void **state)
{
    (void)state;
    gw_hull_params h;
    hull_modal(&h);
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, NULL, NULL, NULL, &s));
    gw_assert_ok(gw_sim_set_moment(s, 4.5));
    for (int i = 0; i < 8000; ++i) gw_assert_ok(gw_sim_step(s, 1)); /* host loop */
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
    gw_assert_ok(gw_sim_get_state(s, &x));
    gw_assert_near(x.pitch, 4.5 / 9.0, 1e-7, 0);
    gw_assert_near(x.excitation_moment, 4.5, 0, 0);
    gw_assert_near(x.t, 80.0, GW_TOL(1e-12, 1e-6), 0);
    /* work of a constant moment = M * (delta - delta0) */
    gw_sim_energy e = {.struct_size = sizeof(gw_sim_energy)};
    gw_assert_ok(gw_sim_get_energy(s, &e));
    gw_assert_near(e.excitation_work, 4.5 * x.pitch, GW_TOL(1e-9, 1e-5), 0);
    gw_sim_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_steady_response),
        cmocka_unit_test(test_dense_equals_modal),
        cmocka_unit_test(test_cosim_constant_moment),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
