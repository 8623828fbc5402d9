/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * sim: the seed paper's AUV case, run the way firmware runs it: the
 * simulator in a static buffer while every heap call fails. Built in double
 * and in float (test_sim_paper_f). Checks
 *  - the no-gyro pitch amplitude against the hull's linear frequency
 *    response (gw_hull_response; independent of the time stepping);
 *  - with the gyro (k = 57.02 and the resonant k = I_eps w^2, c = 40), the
 *    mean power stays below the bound |F|^2/(8 R_h) and the energy balance
 *    closes;
 *  - float against double: the statistics of the float build are within
 *    0.5 % of the double build's (reference values below, printed by the
 *    double build of this test).
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <string.h>

#define DT 0.01
#define NSTEPS 20000 /* 200 s */
#define NPER 20      /* steady window: the last 20 wave periods */
#define GW_PI 3.14159265358979323846

/* Statistics of the double build (this test prints them; a change in the
 * double results must be explained before these are updated). */
static const double REF_NO_GYRO_PITCH_DEG = 10.6299994;
static const double REF[2][3] = {
    /* pitch amp [deg], precession amp [deg], mean power [W] */
    {6.80307617, 77.1764424, 884.99471},  /* k = 57.02 */
    {6.41763036, 78.2018746, 911.596811}, /* k = I_eps w^2 = 28.4214 */
};

static unsigned char mem[4096] __attribute__((aligned(GW_SIM_ALIGN)));

typedef struct stats {
    double pitch_amp, prec_amp, p_mean, residual;
} stats;

static stats run(const gw_gyro_params *gyro, const gw_pto_params *pto)
{
    gw_sim_params sp;
    gw_hull_params hull;
    gw_wave_component comp = gw_paper_component();
    gw_wave wave = {1, &comp};
    gw_assert_ok(gw_sim_params_init(&sp));
    gw_paper_hull(&hull);
    size_t bytes = 0;
    gw_assert_ok(gw_sim_workspace_size(&sp, &hull, gyro, pto, &wave, &bytes));
    assert_true(bytes <= sizeof mem);
    /* firmware budget: an order-4 simulator in under 2 KiB of RAM (float build) */
    if (GW_TEST_FLOAT) assert_true(bytes < 2048);

    gw_alloc_reset();
    gw_alloc_set_fail(1); /* firmware: there is no heap */
    gw_sim *s = NULL;
    gw_status st = gw_sim_init_static(&sp, &hull, gyro, pto, &wave, mem, sizeof mem, &s);
    const double period = 2 * GW_PI / GW_PAPER_OMEGA;
    const size_t kwin = NSTEPS - (size_t)(NPER * period / DT + 0.5);
    double pmin = 1e9, pmax = -1e9, emin = 1e9, emax = -1e9;
    gw_sim_energy e0 = {.struct_size = sizeof(gw_sim_energy)}, ea = {.struct_size = sizeof(gw_sim_energy)}, eb = {.struct_size = sizeof(gw_sim_energy)};
    if (st == GW_OK) st = gw_sim_get_energy(s, &e0);
    for (size_t i = 1; st == GW_OK && i <= NSTEPS; ++i) {
        st = gw_sim_step(s, 1);
        if (i == kwin) gw_sim_get_energy(s, &ea);
        if (i > kwin) {
            gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
            gw_sim_get_state(s, &x);
            pmin = fmin(pmin, x.pitch), pmax = fmax(pmax, x.pitch);
            emin = fmin(emin, x.precession), emax = fmax(emax, x.precession);
        }
    }
    gw_alloc_set_fail(0);
    gw_assert_ok(st);
    assert_int_equal(gw_alloc_count(), 0); /* not one heap call */
    gw_assert_ok(gw_sim_get_energy(s, &eb));
    stats r;
    r.pitch_amp = 0.5 * (pmax - pmin) * 180 / GW_PI;
    r.prec_amp = 0.5 * (emax - emin) * 180 / GW_PI;
    r.p_mean = (eb.pto_energy - ea.pto_energy) / ((double)(NSTEPS - kwin) * DT);
    double dE = eb.mechanical_energy - e0.mechanical_energy;
    r.residual = fabs(eb.excitation_work + eb.motor_work - dE - eb.pto_energy - eb.radiated_energy -
                      eb.damping_loss) /
                 eb.excitation_work;
    return r;
}

static void test_hull_alone_matches_frequency_response(void **state)
{
    (void)state;
    gw_hull_params hull;
    gw_paper_hull(&hull);
    gw_real re, im;
    gw_assert_ok(gw_hull_response(&hull, (gw_real)GW_PAPER_OMEGA, &re, &im));
    double linear = GW_PAPER_MOMENT * hypot(re, im) * 180 / GW_PI;
    stats r = run(NULL, NULL);
    print_message("no gyro: pitch %.9g deg (time domain), %.9g deg (gw_hull_response), paper 10.63\n",
                  r.pitch_amp, linear);
    gw_assert_near(r.pitch_amp, linear, GW_TOL(2e-4, 1e-3), 0); /* start-up transient decayed */
    gw_assert_near(r.pitch_amp, REF_NO_GYRO_PITCH_DEG, GW_TOL(1e-5, 5e-3), 0);
    gw_assert_near(r.pitch_amp, 10.63, 0, 0.01); /* A_inf = 4453.64 reproduces the paper */
}

static void test_gyro_cases_bound_balance_and_float(void **state)
{
    (void)state;
    gw_gyro_params gyro;
    gw_paper_gyro(&gyro);
    gw_real k_res;
    gw_assert_ok(gw_pto_resonant_stiffness(&gyro, (gw_real)GW_PAPER_OMEGA, &k_res));
    const gw_real ks[2] = {(gw_real)57.02, k_res};
    /* bound |F|^2/(8 R_h), R_h = B(w) from the radiation kernel (no viscous damping) */
    gw_hull_params hull;
    gw_paper_hull(&hull);
    gw_real kr, ki;
    gw_assert_ok(gw_radiation_kernel(&hull.radiation, (gw_real)GW_PAPER_OMEGA, &kr, &ki));
    const double bound = GW_PAPER_MOMENT * GW_PAPER_MOMENT / (8 * kr);
    for (int i = 0; i < 2; ++i) {
        gw_pto_params pto;
        gw_pto_params_init(&pto);
        pto.stiffness = ks[i];
        pto.damping = 40;
        stats r = run(&gyro, &pto);
        print_message("k = %.4f: pitch %.9g deg, precession %.9g deg, mean power %.9g W (bound %.1f W), "
                      "balance %.1e\n",
                      (double)ks[i], r.pitch_amp, r.prec_amp, r.p_mean, bound, r.residual);
        assert_true(r.p_mean < bound);
        assert_true(r.residual < GW_TOL(1e-6, 1e-4));
        /* float within 0.5 % of double; double reproduces its own reference */
        gw_assert_near(r.pitch_amp, REF[i][0], GW_TOL(1e-5, 5e-3), 0);
        gw_assert_near(r.prec_amp, REF[i][1], GW_TOL(1e-5, 5e-3), 0);
        gw_assert_near(r.p_mean, REF[i][2], GW_TOL(1e-5, 5e-3), 0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hull_alone_matches_frequency_response),
        cmocka_unit_test(test_gyro_cases_bound_balance_and_float),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
