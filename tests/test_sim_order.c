/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Observed convergence order of the simulator: the differences between
 * solutions at dt, dt/2 and dt/4 must shrink by 2^p with p in [3.8, 4.2]
 * (classical RK4), for the FULL model (HELD and FREE spin) with modal
 * radiation, PTO, gimbal inertias and a two-component wave, and for the
 * energy integrals too.
 */
#include "gw_test.h"

#include <math.h>
#include <string.h>

#include <gyrowec/sim.h>

#define NV 6

static void final_state(double dt, gw_spin_mode spin, double out[NV])
{
    gw_hull_params h;
    gw_hull_params_init(&h);
    h.inertia = 20;
    h.a_inf = 6;
    h.restoring = 250;
    h.linear_damping = 2;
    gw_radiation *r = &h.radiation; /* 2x2 block + 1x1 block */
    r->order = 3;
    r->a[0 * 3 + 1] = 1;
    r->a[1 * 3 + 0] = -9;
    r->a[1 * 3 + 1] = -2.4;
    r->b[1] = 1;
    r->c[1] = 30;
    r->a[2 * 3 + 2] = -1.5;
    r->b[2] = 1;
    r->c[2] = 10;
    gw_gyro_params g;
    gw_gyro_params_init(&g);
    g.spin_inertia = 0.4;
    g.transverse_inertia = 0.25;
    g.gimbal_inertia[0] = 0.05;
    g.gimbal_inertia[1] = 0.1;
    g.gimbal_inertia[2] = 0.08;
    g.spin_speed = 30;
    g.spin_mode = spin;
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = 3;
    p.damping = 0.8;
    gw_wave_component wc[2] = {{60, 3.0, 0.2}, {25, 4.4, -1.0}};
    gw_wave w = {2, wc};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.dt = dt;
    sp.pitch0 = 0.05;
    sp.precession0 = 0.3;
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, &g, &p, &w, &s));
    gw_assert_ok(gw_sim_step(s, (size_t)(5.0 / dt + 0.5)));
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
    gw_sim_energy e = {.struct_size = sizeof(gw_sim_energy)};
    gw_sim_get_state(s, &x);
    gw_sim_get_energy(s, &e);
    gw_assert_near(x.t, 5.0, 1e-12, 0);
    assert_true(fabs(x.precession) > 0.2); /* nonlinear regime: cos(eps) matters */
    out[0] = x.pitch / 0.1;
    out[1] = x.pitch_rate / 0.5;
    out[2] = x.precession;
    out[3] = x.precession_rate / 3.0;
    out[4] = e.pto_energy;
    out[5] = e.excitation_work;
    gw_sim_free(s);
}

static double order_for(gw_spin_mode spin, int idx_lo, int idx_hi)
{
    double a[NV], b[NV], c[NV];
    const double dt = 0.01;
    final_state(dt, spin, a);
    final_state(dt / 2, spin, b);
    final_state(dt / 4, spin, c);
    double e1 = 0, e2 = 0;
    for (int i = idx_lo; i <= idx_hi; ++i) {
        e1 += (a[i] - b[i]) * (a[i] - b[i]);
        e2 += (b[i] - c[i]) * (b[i] - c[i]);
    }
    e1 = sqrt(e1);
    e2 = sqrt(e2);
    double p = log2(e1 / e2);
    print_message("spin %d, components %d..%d: |y(dt)-y(dt/2)| = %.3e, |y(dt/2)-y(dt/4)| = %.3e, order %.3f\n",
                  (int)spin, idx_lo, idx_hi, e1, e2, p);
    assert_true(e2 > 1e-12); /* well above roundoff */
    return p;
}

static void test_order(void **state)
{
    GW_SKIP_IN_FLOAT("float round-off (~1e-7 relative) is above the RK4 truncation error at dt/4");
    (void)state;
    for (int sp = 0; sp < 2; ++sp) {
        double p = order_for((gw_spin_mode)sp, 0, 3);
        assert_true(p >= 3.8 && p <= 4.2);
        p = order_for((gw_spin_mode)sp, 4, 5); /* energy integrals */
        assert_true(p >= 3.8 && p <= 4.2);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_order),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
