/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * sea: the spectra. Both integrate to Hs^2/16 and peak at 2 pi/Tp (checked
 * by an independent Simpson quadrature in ln omega, not by the library's
 * own quadrature in x = w_p/w); PM values and moments match their closed
 * forms (Gamma functions); JONSWAP reduces to PM at gamma = 1, its peak
 * ratio is alpha*gamma, and alpha is near the DNV approximation;
 * the energy period and flux follow; bad inputs give their statuses with
 * the outputs untouched.
 */
#include "gw_test.h"

#include <math.h>
#include <string.h>
#include <gyrowec/sea.h>

#define PI 3.14159265358979323846

static gw_sea_params sea(gw_spectrum s, double hs, double tp, double gamma)
{
    gw_sea_params p;
    gw_sea_params_init(&p);
    p.spectrum = s;
    p.hs = hs;
    p.tp = tp;
    p.gamma = gamma;
    return p;
}

/* Composite Simpson of w^k S(w) dw = w^(k+1) S(w) du in u = ln w on [wlo, whi], n (even)
 * intervals: independent of the library's Gauss-Legendre quadrature in x = w_p/w. */
static double simpson_log(const gw_sea_params *p, int k, double wlo, double whi, int n)
{
    double a = log(wlo), h = (log(whi) - a) / n, sum = 0.0;
    for (int i = 0; i <= n; ++i) {
        double w = exp(a + i * h), s;
        gw_assert_ok(gw_sea_spectrum(p, w, &s));
        double f = pow(w, k + 1) * s;
        sum += (i == 0 || i == n) ? f : (i % 2 ? 4.0 * f : 2.0 * f);
    }
    return sum * h / 3.0;
}

static void spectra_integrate_to_hs2_over_16(void **state)
{
    (void)state;
    const struct { gw_spectrum s; double hs, tp, gamma; } cases[] = {
        {GW_SPECTRUM_PM, 1.0, 8.0, 3.3},      {GW_SPECTRUM_PM, 2.5, 1.46, 1.0},
        {GW_SPECTRUM_JONSWAP, 1.0, 8.0, 3.3}, {GW_SPECTRUM_JONSWAP, 0.3, 1.46, 3.3},
        {GW_SPECTRUM_JONSWAP, 4.0, 12.0, 1.0}, {GW_SPECTRUM_JONSWAP, 2.0, 6.0, 7.0},
        {GW_SPECTRUM_JONSWAP, 2.0, 6.0, 20.0},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
        gw_sea_params p = sea(cases[c].s, cases[c].hs, cases[c].tp, cases[c].gamma);
        double wp = 2 * PI / p.tp;
        /* S < 1e-40 below 0.15 wp; the PM tail beyond 60 wp holds 1 - exp(-1.25/60^4) = 1e-7 */
        double m0 = simpson_log(&p, 0, 0.15 * wp, 60 * wp, 1200);
        gw_assert_near(m0, p.hs * p.hs / 16.0, 1e-4, 0.0);
        double lib;
        gw_assert_ok(gw_sea_moment(&p, 0, &lib));
        gw_assert_near(lib, p.hs * p.hs / 16.0, 1e-10, 0.0);
    }
}

static void spectra_peak_at_the_peak_frequency(void **state)
{
    (void)state;
    const gw_spectrum kinds[] = {GW_SPECTRUM_PM, GW_SPECTRUM_JONSWAP};
    const double tps[] = {1.46, 8.0};
    for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
            gw_sea_params p = sea(kinds[a], 1.5, tps[b], 3.3);
            double wp = 2 * PI / p.tp, best = -1, wbest = 0;
            /* coarse grid (step 1e-3 wp), then a fine one (1e-5 wp) around the best point */
            for (int i = 0; i <= 3000; ++i) {
                double w = wp * (0.2 + 1e-3 * i), s;
                gw_assert_ok(gw_sea_spectrum(&p, w, &s));
                if (s > best) best = s, wbest = w;
            }
            double centre = wbest;
            for (int i = -200; i <= 200; ++i) {
                double w = centre + 1e-5 * wp * i, s;
                gw_assert_ok(gw_sea_spectrum(&p, w, &s));
                if (s > best) best = s, wbest = w;
            }
            gw_assert_near(wbest, wp, 1e-4, 0.0);
        }
}

static void pm_matches_its_closed_form(void **state)
{
    (void)state;
    gw_sea_params p = sea(GW_SPECTRUM_PM, 2.0, 7.0, 3.3);
    double wp = 2 * PI / 7.0, s;
    gw_assert_ok(gw_sea_spectrum(&p, wp, &s));
    gw_assert_near(s, 5.0 / 16.0 * 4.0 / wp * exp(-1.25), 1e-13, 0.0);
    gw_assert_ok(gw_sea_spectrum(&p, 2 * wp, &s));
    gw_assert_near(s, 5.0 / 16.0 * 4.0 * pow(wp, 4) / pow(2 * wp, 5) * exp(-1.25 / 16), 1e-13, 0.0);
    gw_assert_ok(gw_sea_spectrum(&p, 0.0, &s));
    assert_true(s == 0.0);
    gw_assert_ok(gw_sea_spectrum(&p, 1e-300, &s)); /* no inf * 0 */
    assert_true(s == 0.0);
    /* m_k = Hs^2 wp^k (5/16) Gamma((4-k)/4) / (4 * 1.25^((4-k)/4)) */
    for (int k = -4; k <= 3; ++k) {
        double m, e = (4.0 - k) / 4.0;
        gw_assert_ok(gw_sea_moment(&p, k, &m));
        gw_assert_near(m, 4.0 * pow(wp, k) * (5.0 / 16.0) * tgamma(e) / (4.0 * pow(1.25, e)), 1e-9,
                       0.0);
    }
    double te;
    gw_assert_ok(gw_sea_energy_period(&p, &te));
    gw_assert_near(te, 7.0 * pow(1.25, -0.25) * tgamma(1.25), 1e-9, 0.0); /* 0.8572 Tp */
    gw_assert_near(te / 7.0, 0.8572, 1e-4, 0.0);
}

static void jonswap_shape_and_normalisation(void **state)
{
    (void)state;
    /* gamma = 1 is PM exactly */
    gw_sea_params pm = sea(GW_SPECTRUM_PM, 1.2, 5.0, 3.3);
    gw_sea_params j1 = sea(GW_SPECTRUM_JONSWAP, 1.2, 5.0, 1.0);
    for (double w = 0.3; w < 6.0; w += 0.37) {
        double a, b;
        gw_assert_ok(gw_sea_spectrum(&pm, w, &a));
        gw_assert_ok(gw_sea_spectrum(&j1, w, &b));
        gw_assert_near(b, a, 1e-14, 0.0);
    }
    /* gamma = 3.3: S_J(wp) = alpha gamma S_PM(wp); far from the peak S_J = alpha S_PM */
    gw_sea_params j = sea(GW_SPECTRUM_JONSWAP, 1.2, 5.0, 3.3);
    double wp = 2 * PI / 5.0, sj, sp, sj2, sp2, sj3, sp3;
    gw_assert_ok(gw_sea_spectrum(&j, wp, &sj));
    gw_assert_ok(gw_sea_spectrum(&pm, wp, &sp));
    gw_assert_ok(gw_sea_spectrum(&j, 3 * wp, &sj2));
    gw_assert_ok(gw_sea_spectrum(&pm, 3 * wp, &sp2));
    double alpha = sj2 / sp2;
    gw_assert_near(sj / sp, alpha * 3.3, 1e-12, 0.0);
    /* DNV-RP-C205 (3.5.5.4): alpha ~ 1 - 0.287 ln(gamma), "good approximation" */
    gw_assert_near(alpha, 1.0 - 0.287 * log(3.3), 0.02, 0.0);
    /* sigma: at w = wp (1 + 0.09) above the peak, r = exp(-1/2) */
    gw_assert_ok(gw_sea_spectrum(&j, 1.09 * wp, &sj3));
    gw_assert_ok(gw_sea_spectrum(&pm, 1.09 * wp, &sp3));
    gw_assert_near(sj3 / sp3, alpha * pow(3.3, exp(-0.5)), 1e-12, 0.0);
    gw_assert_ok(gw_sea_spectrum(&j, 0.93 * wp, &sj3));
    gw_assert_ok(gw_sea_spectrum(&pm, 0.93 * wp, &sp3));
    gw_assert_near(sj3 / sp3, alpha * pow(3.3, exp(-0.5)), 1e-12, 0.0);
    /* moments of JONSWAP against the Simpson rule */
    for (int k = -2; k <= 2; ++k) {
        double m;
        gw_assert_ok(gw_sea_moment(&j, k, &m));
        gw_assert_near(m, simpson_log(&j, k, 0.15 * wp, 60 * wp, 1200), k == 2 ? 2e-3 : 1e-5, 0.0);
    }
}

static void energy_flux_is_rho_g2_hs2_te_over_64pi(void **state)
{
    (void)state;
    gw_sea_params p = sea(GW_SPECTRUM_JONSWAP, 2.0, 8.0, 3.3);
    double te, j;
    gw_assert_ok(gw_sea_energy_period(&p, &te));
    gw_assert_ok(gw_sea_energy_flux(&p, 1025.0, 9.81, &j));
    gw_assert_near(j, 1025.0 * 9.81 * 9.81 * 4.0 * te / (64 * PI), 1e-12, 0.0);
    /* textbook: Hs 2 m, Te ~ 7 s -> ~ 14 kW/m (0.49 Hs^2 Te kW/m) */
    gw_assert_near(j / 1000.0, 0.4906 * 4.0 * te, 1e-3, 0.0);
}

static void bad_inputs_leave_outputs_untouched(void **state)
{
    (void)state;
    gw_sea_params p = sea(GW_SPECTRUM_JONSWAP, 1.0, 8.0, 3.3), q;
    double s = 42.0;
    gw_assert_status(gw_sea_params_init(NULL), GW_EINVAL);
    gw_assert_status(gw_sea_spectrum(NULL, 1.0, &s), GW_EINVAL);
    gw_assert_status(gw_sea_spectrum(&p, 1.0, NULL), GW_EINVAL);
    gw_assert_status(gw_sea_spectrum(&p, -1.0, &s), GW_EINVAL);
    gw_assert_status(gw_sea_spectrum(&p, NAN, &s), GW_ENONFINITE);
    gw_assert_status(gw_sea_spectrum(&p, INFINITY, &s), GW_ENONFINITE);
    q = p, q.struct_size = 0;
    gw_assert_status(gw_sea_spectrum(&q, 1.0, &s), GW_EINVAL);
    q = p, q.hs = -1;
    gw_assert_status(gw_sea_spectrum(&q, 1.0, &s), GW_EINVAL);
    q = p, q.hs = NAN;
    gw_assert_status(gw_sea_spectrum(&q, 1.0, &s), GW_ENONFINITE);
    q = p, q.tp = 0;
    gw_assert_status(gw_sea_spectrum(&q, 1.0, &s), GW_EINVAL);
    q = p, q.tp = INFINITY;
    gw_assert_status(gw_sea_spectrum(&q, 1.0, &s), GW_ENONFINITE);
    q = p, q.gamma = 0.5;
    gw_assert_status(gw_sea_spectrum(&q, 1.0, &s), GW_EINVAL);
    q = p, q.gamma = 25;
    gw_assert_status(gw_sea_spectrum(&q, 1.0, &s), GW_EINVAL);
    q = p, q.spectrum = (gw_spectrum)7;
    gw_assert_status(gw_sea_spectrum(&q, 1.0, &s), GW_EINVAL);
    q = p, q.components = 0;
    gw_assert_status(gw_sea_params_check(&q), GW_EINVAL);
    q = p, q.omega_min = 1.0; /* only one edge */
    gw_assert_status(gw_sea_params_check(&q), GW_EINVAL);
    q = p, q.omega_min = 2.0, q.omega_max = 1.0;
    gw_assert_status(gw_sea_params_check(&q), GW_EINVAL);
    q = p, q.omega_min = -1.0, q.omega_max = 1.0;
    gw_assert_status(gw_sea_params_check(&q), GW_EINVAL);
    assert_true(s == 42.0);
    /* PM ignores gamma's range (it must still be finite) */
    q = p, q.spectrum = GW_SPECTRUM_PM, q.gamma = 0.0;
    gw_assert_ok(gw_sea_params_check(&q));
    q.gamma = NAN;
    gw_assert_status(gw_sea_params_check(&q), GW_ENONFINITE);

    double m = 42.0;
    gw_assert_status(gw_sea_moment(&p, 4, &m), GW_EINVAL);
    gw_assert_status(gw_sea_moment(&p, -5, &m), GW_EINVAL);
    gw_assert_status(gw_sea_moment(&p, 0, NULL), GW_EINVAL);
    q = p, q.hs = 0;
    gw_assert_status(gw_sea_energy_period(&q, &m), GW_EINVAL);
    gw_assert_status(gw_sea_energy_flux(&p, 0.0, 9.81, &m), GW_EINVAL);
    gw_assert_status(gw_sea_energy_flux(&p, 1025, NAN, &m), GW_ENONFINITE);
    assert_true(m == 42.0);
    double lo = 1, hi = 2;
    gw_assert_status(gw_sea_band(&q, NULL, &hi), GW_EINVAL);
    q = p, q.tp = -1;
    gw_assert_status(gw_sea_band(&q, &lo, &hi), GW_EINVAL);
    assert_true(lo == 1 && hi == 2);
    gw_assert_ok(gw_sea_band(&p, &lo, &hi));
    gw_assert_near(lo, 0.5 * 2 * PI / 8.0, 1e-15, 0.0);
    gw_assert_near(hi, 4.0 * 2 * PI / 8.0, 1e-15, 0.0);
    /* a calm sea is legal: S = 0 */
    q = p, q.hs = 0;
    gw_assert_ok(gw_sea_spectrum(&q, 1.0, &s));
    assert_true(s == 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(spectra_integrate_to_hs2_over_16),
        cmocka_unit_test(spectra_peak_at_the_peak_frequency),
        cmocka_unit_test(pm_matches_its_closed_form),
        cmocka_unit_test(jonswap_shape_and_normalisation),
        cmocka_unit_test(energy_flux_is_rho_g2_hs2_te_over_64pi),
        cmocka_unit_test(bad_inputs_leave_outputs_untouched),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
