/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * control: strategies in irregular seas on the seed paper's AUV
 * (tests/support/gw_paper.h), short records, one seed each:
 *  - stationary JONSWAP seas: frequency tracking is within 3 % of the fixed
 *    PD tuned to Tp (k = I_eps w_p^2, c = H^2/|Z_h(w_p)|), or better;
 *  - with a precession limit set, |eps| stays inside it in every sea;
 *  - a sea whose peak frequency drifts by a factor 1.5 over the record:
 *    tracking beats the fixed PD tuned to the initial Tp.
 * Every tracking run uses the irregular-sea rule (impedance_band 0.3,
 * reactive_scale 0.5, docs/control.md sections 2 and 7); with the plain
 * tuned-gimbal rule tracking loses 5 % on the drifting sea.
 * The JONSWAP components are built here (no host tier, so the test also runs
 * in float): flat excitation RAO 9434 N m per metre (docs/control.md).
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <string.h>

#include <gyrowec/control.h>

#define GW_PI 3.14159265358979323846
#define NC 100
#define DT 0.01
#define WARM 100.0
#define MEAS 300.0

static unsigned long long rng_state;
static double urand(void) /* splitmix64 -> [0, 1) */
{
    unsigned long long z = (rng_state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}

/* JONSWAP (gamma 3.3) moment components on [0.5 wp, 4 wp], band variance
 * scaled to Hs^2/16, times the flat RAO. */
static void jonswap(double hs, double tp, unsigned long long seed, double *om, double *amp, double *ph)
{
    const double wp = 2 * GW_PI / tp, w0 = 0.5 * wp, w1 = 4 * wp, dw = (w1 - w0) / NC;
    double var = 0;
    rng_state = seed;
    for (int i = 0; i < NC; ++i) {
        double w = w0 + (i + urand()) * dw;
        double sig = w <= wp ? 0.07 : 0.09;
        double r = exp(-(w - wp) * (w - wp) / (2 * sig * sig * wp * wp));
        double S = pow(wp / w, 5) * exp(-1.25 * pow(wp / w, 4)) * pow(3.3, r);
        om[i] = w;
        amp[i] = sqrt(2 * S * dw);
        ph[i] = 2 * GW_PI * urand();
        var += 0.5 * amp[i] * amp[i];
    }
    for (int i = 0; i < NC; ++i) amp[i] *= GW_PAPER_MOMENT * sqrt(hs * hs / 16 / var);
}

typedef struct res {
    double power, max_eps;
} res;

/* drift: frequencies scaled by s(t) = 1 + (f - 1) t / T (phase = w (t + (f-1) t^2 / (2T))) */
static res run(const double *om, const double *amp, const double *ph, int tracking, double wp,
               double limit, double drift, double seconds)
{
    gw_hull_params h;
    gw_gyro_params g;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    g.precession_limit = (gw_real)(85 * GW_PI / 180);
    gw_control_params p;
    gw_control_params_init(&p);
    p.mode = tracking ? GW_CONTROL_TRACKING : GW_CONTROL_FIXED;
    p.omega_init = (gw_real)wp;
    p.stiffness = (gw_real)((g.transverse_inertia + g.gimbal_inertia[0]) * wp * wp);
    gw_control *c = NULL;
    { /* the fixed PD: c = H^2/|Z_h(w_p)|, the controller's own initial rule */
        gw_control_params q = p;
        q.mode = GW_CONTROL_TRACKING;
        gw_assert_ok(gw_control_create(&q, &h, &g, &c));
        gw_control_status st;
        st.struct_size = sizeof st;
        gw_assert_ok(gw_control_get_status(c, &st));
        p.damping = st.damping;
        gw_control_free(c);
    }
    p.precession_limit = (gw_real)limit;
    if (tracking) { /* the irregular-sea rule (the fixed PD above keeps c = H^2/|Z_h(w_p)|) */
        p.impedance_band = (gw_real)0.3;
        p.reactive_scale = (gw_real)0.5;
    }
    gw_assert_ok(gw_control_create(&p, &h, &g, &c));
    gw_wave_component wc[NC];
    for (int i = 0; i < NC; ++i) {
        wc[i].amplitude = (gw_real)amp[i];
        wc[i].omega = (gw_real)om[i];
        wc[i].phase = (gw_real)ph[i];
    }
    gw_wave w = {NC, wc};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, &g, NULL, drift > 0 ? NULL : &w, &s));
    gw_assert_ok(gw_sim_set_controller(s, c));
    const size_t nw = (size_t)(WARM / DT + 0.5), n = nw + (size_t)(seconds / DT + 0.5);
    gw_sim_energy e0 = {.struct_size = sizeof(gw_sim_energy)}, e1 = {.struct_size = sizeof(gw_sim_energy)};
    res r = {0, 0};
    gw_alloc_reset();
    for (size_t i = 0; i < n; ++i) {
        if (i == nw) gw_assert_ok(gw_sim_get_energy(s, &e0));
        if (drift > 0) {
            double t = (i + 0.5) * DT, T = n * DT, m = 0;
            double tau = t + (drift - 1) * t * t / (2 * T);
            for (int k = 0; k < NC; ++k) m += amp[k] * cos(om[k] * tau + ph[k]);
            gw_assert_ok(gw_sim_set_moment(s, (gw_real)m));
        }
        gw_assert_ok(gw_sim_step(s, 1));
        gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
        gw_assert_ok(gw_sim_get_state(s, &x));
        r.max_eps = fmax(r.max_eps, fabs(x.precession));
    }
    assert_true(gw_alloc_count() == 0);
    gw_assert_ok(gw_sim_get_energy(s, &e1));
    r.power = (e1.pto_energy - e0.pto_energy) / seconds;
    gw_sim_free(s);
    gw_control_free(c);
    return r;
}

static const double SEAS[][2] = {{1.0, 1.2}, {1.0, 1.46}, {1.0, 1.8}, {2.0, 1.46}};

static void test_stationary(void **state)
{
    (void)state;
    double om[NC], amp[NC], ph[NC];
    for (int k = 0; k < 4; ++k) {
        jonswap(SEAS[k][0], SEAS[k][1], 11 + k, om, amp, ph);
        double wp = 2 * GW_PI / SEAS[k][1];
        res f = run(om, amp, ph, 0, wp, INFINITY, 0, MEAS);
        res t = run(om, amp, ph, 1, wp, INFINITY, 0, MEAS);
        print_message("Hs %.1f Tp %.2f: fixed %.2f W, tracking %.2f W (%+.2f %%); max eps %.1f / %.1f deg\n",
                      SEAS[k][0], SEAS[k][1], f.power, t.power, 100 * (t.power / f.power - 1),
                      f.max_eps * 180 / GW_PI, t.max_eps * 180 / GW_PI);
        assert_true(t.power >= 0.97 * f.power);
    }
}

static void test_limit_holds(void **state)
{
    (void)state;
    double om[NC], amp[NC], ph[NC];
    const double L = 70 * GW_PI / 180;
    for (int k = 0; k < 4; ++k) {
        jonswap(SEAS[k][0], SEAS[k][1], 11 + k, om, amp, ph);
        double wp = 2 * GW_PI / SEAS[k][1];
        res free_ = run(om, amp, ph, 1, wp, INFINITY, 0, MEAS);
        res t = run(om, amp, ph, 1, wp, L, 0, MEAS);
        res f = run(om, amp, ph, 0, wp, L, 0, MEAS);
        print_message("Hs %.1f Tp %.2f, L = 70 deg: max eps tracking %.1f (unlimited %.1f), fixed %.1f deg; "
                      "power %.2f / %.2f W\n",
                      SEAS[k][0], SEAS[k][1], t.max_eps * 180 / GW_PI, free_.max_eps * 180 / GW_PI,
                      f.max_eps * 180 / GW_PI, t.power, f.power);
        assert_true(t.max_eps < L);
        assert_true(f.max_eps < L);
    }
}

static void test_drifting_sea(void **state)
{
    (void)state;
    double om[NC], amp[NC], ph[NC];
    const double tp0 = 1.8, wp = 2 * GW_PI / tp0;
    jonswap(1.0, tp0, 5, om, amp, ph);
    res f = run(om, amp, ph, 0, wp, INFINITY, 1.5, MEAS);
    res t = run(om, amp, ph, 1, wp, INFINITY, 1.5, MEAS);
    print_message("drift Tp 1.8 -> 1.2 s over %g s: fixed (tuned to 1.8 s) %.2f W, tracking %.2f W (%+.1f %%)\n",
                  WARM + MEAS, f.power, t.power, 100 * (t.power / f.power - 1));
    /* measured +0.9 % (seeds 5..10 of this sea: +0.6 ... +1.2 %, docs/control.md section 7) */
    assert_true(t.power > f.power);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_stationary),
        cmocka_unit_test(test_limit_holds),
        cmocka_unit_test(test_drifting_sea),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
