/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * analysis: the linear gyrator formulas of physics.md section 4, checked
 * against independent truth: the hull impedance against K(jw) evaluated
 * from the paper's transfer-function polynomials (not the state space);
 * the hull-alone limit against gw_hull_response; the power against the
 * energy balance Re(F v*)/2 - R_h |v|^2/2; the precession/pitch ratio
 * against the prescribed-pitch formula; the tuned and conjugate optima
 * against every neighbouring (c, k); the bound |F|^2/(8 R_h) against a
 * wide grid of gains; the minimum momentum against the response it
 * implies; the describing function against Bessel's integral; and the sea
 * sum against its components. Bad inputs leave outputs untouched.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <complex.h>
#include <math.h>
#include <string.h>
#include <gyrowec/analysis.h>
#include <gyrowec/wave.h>

#define PI 3.14159265358979323846

/* the paper's Eq. 19 kernel, descending powers */
static const double NUM[4] = {6.3731e4, 1.4265e5, 9.8207e4, 0.0};
static const double DEN[5] = {1.0, 8.1557, 26.2967, 51.6648, 34.5994};

static double complex k_poly(double w)
{
    double complex s = I * w, n = 0, d = 0;
    for (int i = 0; i < 4; ++i) n = n * s + NUM[i];
    for (int i = 0; i < 5; ++i) d = d * s + DEN[i];
    return n / d;
}

/* the paper's hull with the kernel in controllable canonical form (tests/support/gw_paper.h) */
static gw_hull_params paper_hull(void)
{
    gw_hull_params h;
    gw_paper_hull_canonical(&h);
    return h;
}

static gw_gyro_params paper_gyro(void)
{
    gw_gyro_params g;
    gw_gyro_params_init(&g);
    g.spin_inertia = 3.07;
    g.transverse_inertia = 1.53;
    g.spin_speed = 2400.0 * 2 * PI / 60.0;
    g.model = GW_GYRO_LINEAR;
    return g;
}

static gw_pto_params pto(double k, double c)
{
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = k;
    p.damping = c;
    return p;
}

static double power(const gw_hull_params *h, const gw_gyro_params *g, double k, double c, double w,
                    double f)
{
    gw_pto_params p = pto(k, c);
    gw_linear_result r = {.struct_size = sizeof(gw_linear_result)};
    gw_assert_ok(gw_linear_response(h, g, &p, w, f, &r));
    return r.mean_power;
}

static void impedance_matches_the_transfer_function(void **state)
{
    (void)state;
    gw_hull_params h = paper_hull();
    gw_gyro_params g = paper_gyro();
    g.gimbal_inertia[1] = 0.7;
    h.linear_damping = 123.0;
    for (double w = 0.3; w < 12.0; w *= 1.37) {
        double re, im;
        double complex k = k_poly(w);
        gw_assert_ok(gw_linear_hull_impedance(&h, &g, w, &re, &im));
        gw_assert_near(re, creal(k) + 123.0, 1e-10, 0.0);
        gw_assert_near(im, w * (5418.0 + 4453.64 + 1.53 + 0.7) + cimag(k) - 176604.0 / w, 1e-9,
                       1e-6);
        gw_assert_ok(gw_linear_hull_impedance(&h, NULL, w, &re, &im));
        gw_assert_near(im, w * (5418.0 + 4453.64) + cimag(k) - 176604.0 / w, 1e-9, 1e-6);
    }
    /* physics.md: B = Re K >= 0 for this passive kernel */
    for (double w = 0.05; w < 50.0; w *= 1.1) assert_true(creal(k_poly(w)) >= 0.0);
}

static void response_identities(void **state)
{
    (void)state;
    gw_hull_params h = paper_hull();
    gw_gyro_params g = paper_gyro();
    const double F = 9434.0, H = 3.07 * g.spin_speed;
    const double ks[] = {28.42, 57.02, -10.0, 500.0};
    const double cs[] = {1.0, 40.0, 772.0, 1e4};
    for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
            for (double w = 1.0; w <= 6.0; w += 1.25) {
                gw_pto_params p = pto(ks[a], cs[b]);
                gw_linear_result r = {.struct_size = sizeof(gw_linear_result)};
                gw_assert_ok(gw_linear_response(&h, &g, &p, w, F, &r));
                /* prescribed-pitch ratio: eps0/delta0 = H w / sqrt((k - I w^2)^2 + c^2 w^2) */
                double ratio = H * w / hypot(ks[a] - 1.53 * w * w, cs[b] * w);
                gw_assert_near(r.precession_amp / r.pitch_amp, ratio, 1e-12, 0.0);
                /* power: excitation input minus hull dissipation, with v from the 2x2 system
                   [Zh -H; H Zp] [v; u] = [F; 0] solved here independently */
                double complex zh = I * w * (5418.0 + 4453.64 + 1.53) + k_poly(w) +
                                    176604.0 / (I * w);
                double complex zp = cs[b] + I * (w * 1.53 - ks[a] / w);
                double complex v = F * zp / (zh * zp + H * H);
                double pin = 0.5 * creal(F * conj(v)), phull = 0.5 * creal(zh) * cabs(v) * cabs(v);
                gw_assert_near(r.mean_power, pin - phull, 1e-9, 1e-9 * pin);
                gw_assert_near(r.pitch_amp, cabs(v) / w, 1e-12, 0.0);
                gw_assert_near(r.peak_power, 2 * r.mean_power, 1e-14, 0.0);
                gw_assert_near(r.mean_power,
                               0.5 * cs[b] * w * w * r.precession_amp * r.precession_amp, 1e-12, 0.0);
                /* linear in F: power scales with F^2 */
                gw_linear_result r2 = {.struct_size = sizeof(gw_linear_result)};
                gw_assert_ok(gw_linear_response(&h, &g, &p, w, 0.5 * F, &r2));
                gw_assert_near(r2.mean_power, 0.25 * r.mean_power, 1e-13, 0.0);
            }
}

static void hull_alone_limit(void **state)
{
    (void)state;
    /* no spin: the gyro decouples and the hull with its added inertia I + I_gy = 0
       responds as gw_hull_response (implemented separately in cummins) */
    gw_hull_params h = paper_hull();
    gw_gyro_params g = paper_gyro();
    g.spin_speed = 0.0;
    g.transverse_inertia = 0.0, g.gimbal_inertia[0] = 2.0; /* I_eps > 0 */
    gw_pto_params p = pto(50.0, 40.0);
    for (double w = 0.5; w < 10.0; w += 0.7) {
        gw_linear_result r = {.struct_size = sizeof(gw_linear_result)};
        gw_real re, im;
        gw_assert_ok(gw_linear_response(&h, &g, &p, w, 9434.0, &r));
        gw_assert_ok(gw_hull_response(&h, w, &re, &im));
        gw_assert_near(r.pitch_amp, 9434.0 * hypot(re, im), 1e-10, 0.0);
        assert_true(r.precession_amp == 0.0 && r.mean_power == 0.0);
    }
    /* the paper's no-gyro pitch amplitude 10.63 deg at 4.31 rad/s (A_inf chosen for it) */
    gw_linear_result r = {.struct_size = sizeof(gw_linear_result)};
    gw_assert_ok(gw_linear_response(&h, &g, &p, 4.31, 9434.0, &r));
    gw_assert_near(r.pitch_amp * 180 / PI, 10.63, 2e-3, 0.0);
}

static void optima_beat_their_neighbours_and_the_bound_holds(void **state)
{
    (void)state;
    gw_hull_params h = paper_hull();
    gw_gyro_params g = paper_gyro();
    const double F = 9434.0;
    for (double w = 1.0; w <= 6.0; w += 0.5) {
        gw_linear_optimum o = {.struct_size = sizeof(gw_linear_optimum)};
        gw_assert_ok(gw_linear_optimize(&h, &g, w, F, INFINITY, &o));
        double re, im;
        gw_assert_ok(gw_linear_hull_impedance(&h, &g, w, &re, &im));
        gw_assert_near(o.k_resonant, 1.53 * w * w, 1e-15, 0.0);
        gw_assert_near(o.power_bound, F * F / (8 * re), 1e-15, 0.0);
        assert_true(o.min_momentum == 0.0);
        /* the responses at the optimal gains reach the stated powers */
        double pt = power(&h, &g, o.k_resonant, o.c_tuned, w, F);
        double pc = power(&h, &g, o.k_conjugate, o.c_conjugate, w, F);
        gw_assert_near(pt, o.power_tuned, 1e-9, 0.0);
        gw_assert_near(pc, o.power_bound, 1e-9, 0.0);
        assert_true(o.power_tuned <= o.power_bound);
        /* tuned: best c at k = I w^2 (neighbours in c at +-0.1 % and +-10 %) */
        for (int s = -1; s <= 1; s += 2)
            for (int m = 0; m < 2; ++m) {
                double f = 1 + s * (m ? 0.1 : 1e-3);
                assert_true(power(&h, &g, o.k_resonant, o.c_tuned * f, w, F) < pt);
            }
        /* conjugate: best over every neighbouring (c, k) */
        double dk = 1e-3 * fmax(fabs(o.k_conjugate), 1.53 * w * w), dc = 1e-3 * o.c_conjugate;
        for (int i = -1; i <= 1; ++i)
            for (int j = -1; j <= 1; ++j) {
                if (i == 0 && j == 0) continue;
                for (double sc = 1; sc <= 100; sc *= 10)
                    assert_true(power(&h, &g, o.k_conjugate + sc * i * dk,
                                      o.c_conjugate + sc * j * dc, w, F) < pc);
            }
        /* the bound is never exceeded: c over 1e-3..1e6, k over -1e4..1e4 */
        for (double c = 1e-3; c < 1e6; c *= 1.9)
            for (double k = -1e4; k <= 1e4; k += 97.3)
                assert_true(power(&h, &g, k, c, w, F) <= o.power_bound * (1 + 1e-12));
    }
}

static void minimum_momentum_meets_the_precession_limit(void **state)
{
    (void)state;
    gw_hull_params h = paper_hull();
    gw_gyro_params g = paper_gyro();
    const double F = 9434.0, w = 4.31, lim = 60 * PI / 180;
    gw_linear_optimum o = {.struct_size = sizeof(gw_linear_optimum)}, o2 = {.struct_size = sizeof(gw_linear_optimum)};
    gw_assert_ok(gw_linear_optimize(&h, &g, w, F, lim, &o));
    /* conjugate precession eps0 = F |Z_h| / (2 R_h w H) for the paper's H */
    double re, im;
    gw_assert_ok(gw_linear_hull_impedance(&h, &g, w, &re, &im));
    double H = 3.07 * g.spin_speed;
    gw_pto_params p = pto(o.k_conjugate, o.c_conjugate);
    gw_linear_result r = {.struct_size = sizeof(gw_linear_result)};
    gw_assert_ok(gw_linear_response(&h, &g, &p, w, F, &r));
    gw_assert_near(r.precession_amp, F * hypot(re, im) / (2 * re * w * H), 1e-9, 0.0);
    /* a flywheel of exactly min_momentum reaches the bound at exactly the limit */
    g.spin_speed = o.min_momentum / 3.07;
    gw_assert_ok(gw_linear_optimize(&h, &g, w, F, lim, &o2));
    gw_assert_near(o2.min_momentum, o.min_momentum, 1e-14, 0.0);
    p = pto(o2.k_conjugate, o2.c_conjugate);
    gw_assert_ok(gw_linear_response(&h, &g, &p, w, F, &r));
    gw_assert_near(r.precession_amp, lim, 1e-9, 0.0);
    gw_assert_near(r.mean_power, o.power_bound, 1e-9, 0.0);
    /* the optimal powers do not depend on H; the gains scale with H^2 */
    gw_assert_near(o2.power_tuned, o.power_tuned, 1e-14, 0.0);
    double s2 = pow(o.min_momentum / H, 2);
    gw_assert_near(o2.c_tuned, o.c_tuned * s2, 1e-12, 0.0);
    gw_assert_near(o2.c_conjugate, o.c_conjugate * s2, 1e-12, 0.0);
}

/* J1(x) = (1/pi) int_0^pi cos(t - x sin t) dt; the trapezoid rule is spectrally accurate */
static double bessel_j1(double x)
{
    const int n = 200;
    double s = 0;
    for (int i = 0; i <= n; ++i) {
        double t = PI * i / n, f = cos(t - x * sin(t));
        s += (i == 0 || i == n) ? 0.5 * f : f;
    }
    return s / n;
}

static void describing_function(void **state)
{
    (void)state;
    double r;
    gw_assert_ok(gw_gyro_df_ratio(0.0, &r));
    assert_true(r == 1.0);
    for (double x = 0.05; x < 4 * PI; x += 0.31) {
        gw_assert_ok(gw_gyro_df_ratio(x, &r));
        gw_assert_near(r, 2 * bessel_j1(x) / x, 1e-10, 1e-12);
        gw_assert_ok(gw_gyro_df_ratio(-x, &r)); /* even */
        gw_assert_near(r, 2 * bessel_j1(x) / x, 1e-10, 1e-12);
    }
    gw_assert_ok(gw_gyro_df_ratio(1.8411837813406593, &r));
    gw_assert_near(r * 1.8411837813406593, 2 * bessel_j1(1.8411837813406593), 1e-12, 0.0);
    gw_assert_ok(gw_gyro_df_ratio(3.8317059702075123, &r));
    gw_assert_near(r, 0.0, 0.0, 1e-12);
    r = 5;
    gw_assert_status(gw_gyro_df_ratio(NAN, &r), GW_ENONFINITE);
    gw_assert_status(gw_gyro_df_ratio(13.0, &r), GW_EINVAL);
    gw_assert_status(gw_gyro_df_ratio(1.0, NULL), GW_EINVAL);
    assert_true(r == 5);

    /* the DF response is self-consistent: eps0 = eps_lin(H 2 J1(eps0)/eps0) */
    gw_hull_params h = paper_hull();
    gw_gyro_params g = paper_gyro();
    gw_pto_params p = pto(28.42, 40.0);
    gw_linear_result lin = {.struct_size = sizeof(gw_linear_result)}, df = {.struct_size = sizeof(gw_linear_result)}, chk = {.struct_size = sizeof(gw_linear_result)};
    gw_assert_ok(gw_linear_response(&h, &g, &p, 4.31, 9434.0, &lin));
    gw_assert_ok(gw_linear_response_df(&h, &g, &p, 4.31, 9434.0, &df));
    gw_gyro_params ge = g;
    ge.spin_speed = g.spin_speed * 2 * bessel_j1(df.precession_amp) / df.precession_amp;
    gw_assert_ok(gw_linear_response(&h, &ge, &p, 4.31, 9434.0, &chk));
    gw_assert_near(chk.precession_amp, df.precession_amp, 1e-9, 0.0);
    gw_assert_near(chk.mean_power, df.mean_power, 1e-9, 0.0);
    assert_true(df.precession_amp < lin.precession_amp); /* H_eff < H */
    /* small amplitude: DF = linear */
    gw_assert_ok(gw_linear_response(&h, &g, &p, 4.31, 1.0, &lin));
    gw_assert_ok(gw_linear_response_df(&h, &g, &p, 4.31, 1.0, &df));
    gw_assert_near(df.precession_amp, lin.precession_amp, 1e-7, 0.0);

    /* DF optimum: at its conjugate gains the DF response absorbs the bound, with
       2 J1(eps0) = F |Z_h| / (2 R_h w H) */
    gw_linear_optimum o = {.struct_size = sizeof(gw_linear_optimum)}, ol = {.struct_size = sizeof(gw_linear_optimum)};
    const double w = 4.31, F = 9434.0;
    /* the paper's flywheel needs eps0 = 1.43 rad at the linear optimum, beyond
       max 2 J1 = 1.164: by the DF rule it cannot reach either optimum at 4.31 rad/s */
    gw_assert_ok(gw_linear_optimize_df(&h, &g, w, F, INFINITY, &o));
    assert_true(isnan(o.c_conjugate) && isnan(o.c_tuned) && isnan(o.power_tuned));
    assert_true(isfinite(o.power_bound) && isfinite(o.k_resonant));
    g.spin_speed *= 2.0; /* twice the momentum: eps0 = 0.72 rad (linear) */
    const double H = 3.07 * g.spin_speed;
    gw_assert_ok(gw_linear_optimize(&h, &g, w, F, INFINITY, &ol));
    gw_assert_ok(gw_linear_optimize_df(&h, &g, w, F, INFINITY, &o));
    gw_assert_near(o.power_bound, ol.power_bound, 1e-15, 0.0);
    gw_assert_near(o.power_tuned, ol.power_tuned, 1e-15, 0.0);
    double re, im;
    gw_assert_ok(gw_linear_hull_impedance(&h, &g, w, &re, &im));
    double qc = F * hypot(re, im) / (2 * re * w * H);
    assert_true(qc < 1.16);
    p = pto(o.k_conjugate, o.c_conjugate);
    gw_assert_ok(gw_linear_response_df(&h, &g, &p, w, F, &df));
    gw_assert_near(df.mean_power, o.power_bound, 1e-8, 0.0);
    gw_assert_near(2 * bessel_j1(df.precession_amp), qc, 1e-8, 0.0);
    p = pto(o.k_resonant, o.c_tuned);
    gw_assert_ok(gw_linear_response_df(&h, &g, &p, w, F, &df));
    gw_assert_near(df.mean_power, o.power_tuned, 1e-8, 0.0);
    assert_true(o.c_conjugate < ol.c_conjugate); /* H_eff < H */
    /* a flywheel too small for the bound at any amplitude: NAN gains */
    gw_gyro_params gs = g;
    gs.spin_speed = g.spin_speed * qc / 1.2;
    gw_assert_ok(gw_linear_optimize_df(&h, &gs, w, F, INFINITY, &o));
    assert_true(isnan(o.c_conjugate) && isnan(o.k_conjugate));
    /* min momentum with the DF: F |Z| / (2 R w 2 J1(lim)) */
    gw_assert_ok(gw_linear_optimize_df(&h, &g, w, F, 1.0, &o));
    gw_assert_near(o.min_momentum, F * hypot(re, im) / (2 * re * w * 2 * bessel_j1(1.0)), 1e-10, 0.0);
    gw_assert_ok(gw_linear_optimize_df(&h, &g, w, F, 2.5, &o)); /* beyond the maximum of 2 J1 */
    gw_assert_near(o.min_momentum, F * hypot(re, im) / (2 * re * w * 1.1637304484960267), 1e-10, 0.0);
}

static void sea_sum_of_components(void **state)
{
    (void)state;
    gw_hull_params h = paper_hull();
    gw_gyro_params g = paper_gyro();
    gw_pto_params p = pto(28.42, 300.0);
    gw_wave_component c[5] = {{1000, 3.0, 0.3}, {2000, 4.31, -1.0}, {500, 5.5, 2.0},
                              {-700, 6.0, 0.0}, {300, 0.0, 0.0}};
    gw_wave w = {5, c};
    gw_linear_sea_result s = {.struct_size = sizeof(gw_linear_sea_result)};
    gw_assert_ok(gw_linear_sea_response(&h, &g, &p, &w, &s));
    double sum = 0, d2 = 0, e2 = 0;
    for (int i = 0; i < 4; ++i) {
        gw_linear_result r = {.struct_size = sizeof(gw_linear_result)};
        gw_assert_ok(gw_linear_response(&h, &g, &p, c[i].omega, fabs(c[i].amplitude), &r));
        sum += r.mean_power, d2 += r.pitch_amp * r.pitch_amp / 2, e2 += r.precession_amp * r.precession_amp / 2;
    }
    gw_assert_near(s.mean_power, sum, 1e-14, 0.0);
    gw_assert_near(s.pitch_rms, sqrt(d2), 1e-14, 0.0);
    gw_assert_near(s.precession_rms, sqrt(e2), 1e-14, 0.0);
    /* order does not matter (the unsorted path sorts) */
    gw_wave_component r[5] = {c[3], c[0], c[4], c[2], c[1]};
    gw_wave wr = {5, r};
    double pm;
    gw_assert_ok(gw_linear_sea_power(&h, &g, &p, &wr, &pm));
    gw_assert_near(pm, sum, 1e-14, 0.0);
    /* equal frequencies interfere: opposite phases cancel, equal phases give 4x */
    gw_wave_component e[2] = {{1000, 4.0, 0.5}, {1000, 4.0, 0.5 + PI}};
    gw_wave we = {2, e};
    gw_assert_ok(gw_linear_sea_power(&h, &g, &p, &we, &pm));
    gw_assert_near(pm, 0.0, 0.0, 1e-9 * sum);
    e[1].phase = 0.5;
    gw_assert_ok(gw_linear_sea_power(&h, &g, &p, &we, &pm));
    gw_assert_near(pm, 4 * power(&h, &g, 28.42, 300.0, 4.0, 1000.0), 1e-12, 0.0);
    /* allocation failure on the unsorted path is clean */
    pm = 42;
    gw_alloc_set_fail(1);
    gw_assert_status(gw_linear_sea_power(&h, &g, &p, &wr, &pm), GW_ENOMEM);
    gw_alloc_set_fail(0);
    assert_true(pm == 42);
    gw_wave empty = {0, NULL};
    gw_assert_ok(gw_linear_sea_power(&h, &g, &p, &empty, &pm));
    assert_true(pm == 0.0);
}

static void bad_inputs_leave_outputs_untouched(void **state)
{
    (void)state;
    gw_hull_params h = paper_hull(), hb;
    gw_gyro_params g = paper_gyro(), gb;
    gw_pto_params p = pto(28.0, 40.0), pb;
    gw_linear_result r = {.struct_size = sizeof(gw_linear_result)}, keep = {.struct_size = sizeof(gw_linear_result)};
    memset(&r, 0x5A, sizeof r);
    keep = r;
    gw_assert_status(gw_linear_response(NULL, &g, &p, 4.0, 1.0, &r), GW_EINVAL);
    gw_assert_status(gw_linear_response(&h, NULL, &p, 4.0, 1.0, &r), GW_EINVAL);
    gw_assert_status(gw_linear_response(&h, &g, NULL, 4.0, 1.0, &r), GW_EINVAL);
    gw_assert_status(gw_linear_response(&h, &g, &p, 4.0, 1.0, NULL), GW_EINVAL);
    gw_assert_status(gw_linear_response(&h, &g, &p, 0.0, 1.0, &r), GW_EINVAL);
    gw_assert_status(gw_linear_response(&h, &g, &p, -1.0, 1.0, &r), GW_EINVAL);
    gw_assert_status(gw_linear_response(&h, &g, &p, NAN, 1.0, &r), GW_ENONFINITE);
    gw_assert_status(gw_linear_response(&h, &g, &p, 4.0, -1.0, &r), GW_EINVAL);
    gw_assert_status(gw_linear_response(&h, &g, &p, 4.0, INFINITY, &r), GW_ENONFINITE);
    hb = h, hb.struct_size = 3;
    gw_assert_status(gw_linear_response(&hb, &g, &p, 4.0, 1.0, &r), GW_EINVAL);
    hb = h, hb.inertia = NAN;
    gw_assert_status(gw_linear_response(&hb, &g, &p, 4.0, 1.0, &r), GW_ENONFINITE);
    gb = g, gb.spin_inertia = 0;
    gw_assert_status(gw_linear_response(&h, &gb, &p, 4.0, 1.0, &r), GW_EINVAL);
    pb = p, pb.damping = -1;
    gw_assert_status(gw_linear_response(&h, &g, &pb, 4.0, 1.0, &r), GW_EINVAL);
    /* undamped gimbal at resonance with a lossless hull: singular */
    hb = h, hb.radiation.order = 0;
    gb = g, gb.spin_speed = 0;
    pb = pto(1.53 * 16.0, 0.0);
    gw_assert_status(gw_linear_response(&hb, &gb, &pb, 4.0, 1.0, &r), GW_ESING);
    assert_memory_equal(&r, &keep, sizeof r);

    gw_linear_optimum o = {.struct_size = sizeof(gw_linear_optimum)}, ko = {.struct_size = sizeof(gw_linear_optimum)};
    memset(&o, 0x5A, sizeof o);
    ko = o;
    gw_assert_status(gw_linear_optimize(&h, &g, 4.0, 1.0, 1.0, NULL), GW_EINVAL);
    gw_assert_status(gw_linear_optimize(&h, &g, 4.0, 1.0, 0.0, &o), GW_EINVAL);
    gw_assert_status(gw_linear_optimize(&h, &g, 4.0, 1.0, NAN, &o), GW_ENONFINITE);
    gw_assert_status(gw_linear_optimize(&h, &g, 4.0, -1.0, 1.0, &o), GW_EINVAL);
    gw_assert_status(gw_linear_optimize(&h, &g, 0.0, 1.0, 1.0, &o), GW_EINVAL);
    gb = g, gb.spin_speed = 0;
    gw_assert_status(gw_linear_optimize(&h, &gb, 4.0, 1.0, 1.0, &o), GW_EINVAL);
    hb = h, hb.radiation.order = 0; /* R_h = 0: no bound */
    gw_assert_status(gw_linear_optimize(&hb, &g, 4.0, 1.0, 1.0, &o), GW_ESING);
    gw_assert_status(gw_linear_optimize_df(&hb, &g, 4.0, 1.0, 1.0, &o), GW_ESING);
    hb.linear_damping = 10.0; /* viscous damping alone gives one */
    gw_assert_ok(gw_linear_optimize(&hb, &g, 4.0, 1.0, 1.0, &ko));
    gw_assert_near(ko.power_bound, 1.0 / 80.0, 1e-15, 0.0);
    memcpy(&ko, &o, sizeof o);
    gw_assert_status(gw_linear_optimize_df(&h, &g, 4.0, 1.0, -1.0, &o), GW_EINVAL);
    assert_memory_equal(&o, &ko, sizeof o);

    double re = 7, im = 7;
    gw_assert_status(gw_linear_hull_impedance(&h, NULL, 0.0, &re, &im), GW_EINVAL);
    gw_assert_status(gw_linear_hull_impedance(&h, NULL, 1.0, NULL, &im), GW_EINVAL);
    assert_true(re == 7 && im == 7);

    gw_linear_sea_result s = {.struct_size = sizeof(gw_linear_sea_result)}, ks = {.struct_size = sizeof(gw_linear_sea_result)};
    memset(&s, 0x5A, sizeof s);
    ks = s;
    gw_wave_component c[1] = {{1, NAN, 0}};
    gw_wave w = {1, c};
    gw_assert_status(gw_linear_sea_response(&h, &g, &p, &w, &s), GW_ENONFINITE);
    gw_wave wn = {1, NULL};
    gw_assert_status(gw_linear_sea_response(&h, &g, &p, &wn, &s), GW_EINVAL);
    gw_assert_status(gw_linear_sea_response(&h, &g, &p, NULL, &s), GW_EINVAL);
    assert_memory_equal(&s, &ks, sizeof s);
}

/* Finite inputs whose results overflow: GW_ENONFINITE, outputs untouched
   (the results are checked, not only the inputs). */
static void overflowing_results_are_refused(void **state)
{
    (void)state;
    gw_hull_params h = paper_hull();
    gw_gyro_params g = paper_gyro();
    gw_pto_params p = pto(28.0, 40.0);
    gw_linear_optimum o1 = {.struct_size = sizeof o1}, o, keep;
    gw_assert_ok(gw_linear_optimize(&h, &g, 4.31, 1.0, 1.0, &o1));
    memset(&o, 0x5A, sizeof o);
    o.struct_size = sizeof o;
    keep = o;
    /* F = 1e300: F^2 overflows */
    gw_assert_status(gw_linear_optimize(&h, &g, 4.31, 1e300, 1.0, &o), GW_ENONFINITE);
    gw_assert_status(gw_linear_optimize_df(&h, &g, 4.31, 1e300, 1.0, &o), GW_ENONFINITE);
    /* a denormal precession limit: min_momentum = F |Z_h| / (2 R_h w eps_max) overflows */
    gw_assert_status(gw_linear_optimize(&h, &g, 4.31, 1.0, 4.9406564584124654e-324, &o), GW_ENONFINITE);
    gw_assert_status(gw_linear_optimize_df(&h, &g, 4.31, 1.0, 4.9406564584124654e-324, &o), GW_ENONFINITE);
    assert_memory_equal(&o, &keep, sizeof o);
    /* just inside the range the results are finite and scale as they must:
       powers with F^2, min_momentum with F / eps_max */
    gw_assert_ok(gw_linear_optimize(&h, &g, 4.31, 1e150, 1e-10, &o));
    gw_assert_near(o.power_bound, o1.power_bound * 1e300, 1e-13, 0);
    gw_assert_near(o.power_tuned, o1.power_tuned * 1e300, 1e-13, 0);
    gw_assert_near(o.min_momentum, o1.min_momentum * 1e160, 1e-13, 0);
    gw_assert_near(o.c_conjugate, o1.c_conjugate, 1e-15, 0);

    gw_linear_result r, kr;
    memset(&r, 0x5A, sizeof r);
    r.struct_size = sizeof r;
    kr = r;
    gw_assert_status(gw_linear_response(&h, &g, &p, 4.31, 1e300, &r), GW_ENONFINITE);
    gw_assert_status(gw_linear_response_df(&h, &g, &p, 4.31, 1e300, &r), GW_ENONFINITE);
    assert_memory_equal(&r, &kr, sizeof r);

    gw_linear_sea_result sr, ks;
    memset(&sr, 0x5A, sizeof sr);
    sr.struct_size = sizeof sr;
    ks = sr;
    gw_wave_component c[2] = {{1e300, 4.0, 0.0}, {1e300, 5.0, 0.0}};
    gw_wave w = {2, c};
    gw_assert_status(gw_linear_sea_response(&h, &g, &p, &w, &sr), GW_ENONFINITE);
    assert_memory_equal(&sr, &ks, sizeof sr);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(overflowing_results_are_refused),
        cmocka_unit_test(impedance_matches_the_transfer_function),
        cmocka_unit_test(response_identities),
        cmocka_unit_test(hull_alone_limit),
        cmocka_unit_test(optima_beat_their_neighbours_and_the_bound_holds),
        cmocka_unit_test(minimum_momentum_meets_the_precession_limit),
        cmocka_unit_test(describing_function),
        cmocka_unit_test(sea_sum_of_components),
        cmocka_unit_test(bad_inputs_leave_outputs_untouched),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
