/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The LINEAR model against the coupled frequency-domain solution of
 * docs/physics.md section 4 (the gyro as a gyrator of ratio H loading the
 * hull with H^2/Z_p): pitch and precession amplitudes and mean PTO power
 * within 1e-3; FULL and REDUCED agree at small amplitude; the mean power
 * never exceeds |F|^2/(8 R_h) and reaches it at the conjugate optimum.
 * A deliberately inconsistent coupling (cos eps on the hull side only,
 * through an internal test hook) must break both the bound and the energy
 * balance on the paper's case, so these checks can fail.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <complex.h>
#include <math.h>
#include <string.h>

#include <gyrowec/sim.h>
#include "sim/sim_internal.h"

static const double PI = 3.14159265358979323846;

/* hull: 2x2 block 30 s/(s^2 + 2.4 s + 9) and 1x1 block 10/(s + 1.5) */
static void small_hull(gw_hull_params *h)
{
    gw_hull_params_init(h);
    h->inertia = 20;
    h->a_inf = 6;
    h->restoring = 250;
    h->linear_damping = 2;
    gw_radiation *r = &h->radiation;
    r->order = 3;
    r->a[0 * 3 + 1] = 1;
    r->a[1 * 3 + 0] = -9;
    r->a[1 * 3 + 1] = -2.4;
    r->b[1] = 1;
    r->c[1] = 30;
    r->a[2 * 3 + 2] = -1.5;
    r->b[2] = 1;
    r->c[2] = 10;
}
static double complex small_kernel(double w)
{
    double complex s = I * w;
    return 30 * s / (s * s + 2.4 * s + 9) + 10 / (s + 1.5);
}

static void small_gyro(gw_gyro_params *g, gw_gyro_model model)
{
    gw_gyro_params_init(g);
    g->spin_inertia = 0.4;
    g->transverse_inertia = 0.25;
    g->gimbal_inertia[0] = 0.05;
    g->gimbal_inertia[1] = 0.1;
    g->gimbal_inertia[2] = 0.08;
    g->spin_speed = 30;
    g->model = model;
}

typedef struct lin { double pitch, prec, power, bound; double complex zh, zp; } lin;

/* physics.md section 4 */
static lin freq_domain(const gw_hull_params *h, const gw_gyro_params *g, double k, double c,
                       double w, double F)
{
    double Ieps = g->transverse_inertia + g->gimbal_inertia[0];
    double H = g->spin_inertia * g->spin_speed;
    lin o;
    o.zh = I * w * (h->inertia + h->a_inf + g->transverse_inertia + g->gimbal_inertia[1]) +
           small_kernel(w) + h->linear_damping + h->restoring / (I * w);
    o.zp = c + I * (w * Ieps - k / w);
    double complex v = F / (o.zh + H * H / o.zp);
    o.pitch = cabs(v) / w;
    o.prec = H * cabs(v) / (w * cabs(o.zp));
    o.power = 0.5 * c * H * H * cabs(v) * cabs(v) / (cabs(o.zp) * cabs(o.zp));
    o.bound = F * F / (8 * creal(o.zh));
    return o;
}

/* amplitude of x at w by least squares a cos + b sin + c0 over samples */
static double fit_amp(const gw_sine_fit *f)
{
    double a, b;
    gw_sine_fit_solve(f, &a, &b, NULL);
    return hypot(a, b);
}

typedef struct simres { double pitch, prec, power, residual; } simres;

/* Simulate to steady state; amplitudes by fit, mean power over whole periods. */
static simres simulate(const gw_hull_params *h, const gw_gyro_params *g, double k, double c,
                       double w, double F, double settle, double window_periods, unsigned flags)
{
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = k;
    p.damping = c;
    gw_wave_component wc = {F, w, -PI / 2};
    gw_wave wave = {1, &wc};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, h, g, &p, &wave, &s));
    if (flags) gw_assert_ok(gwi_sim_set_test_flags(s, flags));
    gw_sim_energy e0 = {.struct_size = sizeof(gw_sim_energy)}, ea = {.struct_size = sizeof(gw_sim_energy)}, eb = {.struct_size = sizeof(gw_sim_energy)};
    gw_sim_get_energy(s, &e0);
    gw_assert_ok(gw_sim_step(s, (size_t)(settle / sp.dt + 0.5)));
    size_t nwin = (size_t)(window_periods * 2 * PI / w / sp.dt + 0.5);
    gw_sine_fit fp, fe;
    gw_sine_fit_init(&fp);
    gw_sine_fit_init(&fe);
    gw_sim_get_energy(s, &ea);
    for (size_t i = 0; i < nwin; ++i) {
        gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
        gw_assert_ok(gw_sim_step(s, 1));
        gw_sim_get_state(s, &x);
        gw_sine_fit_add(&fp, w, x.t, x.pitch);
        gw_sine_fit_add(&fe, w, x.t, x.precession);
    }
    gw_sim_get_energy(s, &eb);
    simres r;
    r.pitch = fit_amp(&fp);
    r.prec = fit_amp(&fe);
    r.power = (eb.pto_energy - ea.pto_energy) / ((double)nwin * sp.dt);
    double res = eb.excitation_work + eb.motor_work - (eb.mechanical_energy - e0.mechanical_energy) -
                 eb.pto_energy - eb.radiated_energy - eb.damping_loss;
    r.residual = fabs(res) / fabs(eb.excitation_work);
    gw_sim_free(s);
    return r;
}

static void test_linear_equals_frequency_domain(void **state)
{
    (void)state;
    gw_hull_params h;
    small_hull(&h);
    gw_gyro_params g;
    small_gyro(&g, GW_GYRO_LINEAR);
    const double w = 3.2, F = 40;
    const double Ieps = 0.3, H = 12;
    lin ref0 = freq_domain(&h, &g, 0, 1, w, F);
    double R = creal(ref0.zh), X = cimag(ref0.zh), Z2 = R * R + X * X;
    double cases[4][2] = {
        {Ieps * w * w, 1.0},                               /* tuned gimbal */
        {0.0, 3.0},                                        /* no spring */
        {Ieps * w * w - w * H * H * X / Z2, H * H * R / Z2}, /* conjugate optimum */
        {5.0, 0.4},
    };
    for (int i = 0; i < 4; ++i) {
        lin ref = freq_domain(&h, &g, cases[i][0], cases[i][1], w, F);
        simres r = simulate(&h, &g, cases[i][0], cases[i][1], w, F, 60, 20, 0);
        print_message("k %.4f c %.4f: pitch %.6e (fd %.6e) prec %.6e (fd %.6e) power %.6e (fd %.6e) bound %.6e\n",
                      cases[i][0], cases[i][1], r.pitch, ref.pitch, r.prec, ref.prec, r.power, ref.power, ref.bound);
        gw_assert_near(r.pitch, ref.pitch, 1e-3, 0);
        gw_assert_near(r.prec, ref.prec, 1e-3, 0);
        gw_assert_near(r.power, ref.power, 1e-3, 0);
        assert_true(r.power <= ref.bound * (1 + 1e-3));
        if (i == 2) gw_assert_near(r.power, ref.bound, 1e-3, 0); /* the bound is reached */
    }
}

static void test_nonlinear_models_small_amplitude(void **state)
{
    (void)state;
    gw_hull_params h;
    small_hull(&h);
    const double w = 3.2, F = 0.5; /* precession ~ 0.01 rad */
    const gw_gyro_model models[2] = {GW_GYRO_FULL, GW_GYRO_REDUCED};
    for (int m = 0; m < 2; ++m)
        for (int spin = 0; spin < 2; ++spin) {
            gw_gyro_params g;
            small_gyro(&g, models[m]);
            g.spin_mode = (gw_spin_mode)spin;
            lin ref = freq_domain(&h, &g, 0.3 * w * w, 1.0, w, F);
            simres r = simulate(&h, &g, 0.3 * w * w, 1.0, w, F, 60, 20, 0);
            assert_true(ref.prec < 0.02);
            gw_assert_near(r.pitch, ref.pitch, 1e-3, 0);
            gw_assert_near(r.prec, ref.prec, 1e-3, 0);
            gw_assert_near(r.power, ref.power, 1e-3, 0);
        }
}

/* The paper's case (physics.md section 7) with Eq. 19 in canonical form. */
static void paper_hull(gw_hull_params *h)
{
    gw_paper_hull_canonical(h);
}

static void test_inconsistent_coupling_breaks_bound(void **state)
{
    (void)state;
    gw_hull_params h;
    paper_hull(&h);
    gw_gyro_params g;
    gw_gyro_params_init(&g);
    g.spin_inertia = 3.07;
    g.transverse_inertia = 1.53;
    g.spin_speed = 2400 * 2 * PI / 60;
    g.model = GW_GYRO_REDUCED;
    const double w = 4.31, F = 9434, k = 1.53 * w * w, c = 40;
    gw_real kre, kim;
    gw_assert_ok(gw_radiation_kernel(&h.radiation, w, &kre, &kim));
    double bound = F * F / (8 * (kre + h.linear_damping));
    simres ok = simulate(&h, &g, k, c, w, F, 120, 40, 0);
    simres bad = simulate(&h, &g, k, c, w, F, 120, 40, GWI_SIM_TEST_ONE_SIDED_COS);
    print_message("paper case REDUCED: bound %.1f W; consistent %.1f W (precession %.1f deg, residual %.1e);"
                  " cos on one side %.1f W (residual %.1e)\n",
                  bound, ok.power, ok.prec * 180 / PI, ok.residual, bad.power, bad.residual);
    assert_true(ok.prec > 1.0);        /* large precession: cos(eps) far from 1 */
    assert_true(ok.power <= bound);    /* the physical model respects the bound */
    assert_true(ok.residual < 1e-6);
    assert_true(bad.power > 1.3 * bound); /* the inconsistent one does not... */
    assert_true(bad.residual > 1e-2);     /* ...and its energy balance fails */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_linear_equals_frequency_domain),
        cmocka_unit_test(test_nonlinear_models_small_amplitude),
        cmocka_unit_test(test_inconsistent_coupling_breaks_bound),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
