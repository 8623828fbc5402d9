/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * sea: irregular waves from a spectrum. The same seed gives the same wave
 * bit for bit and a different seed a different one; frequencies are
 * jittered inside equal bins (so the record has no repeat period: the
 * autocorrelation at the uniform grid's period 2 pi/dw is small);
 * amplitudes follow a_i = sqrt(2 S(w_i) dw) and the variance matches the
 * band's share of m0; the excitation RAO is interpolated exactly for
 * magnitude and phase linear in omega (the phase wraps many times); real
 * BEM excitation loads; bad inputs leave buf and out untouched.
 */
#include "gw_test.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <gyrowec/hydro.h>
#include <gyrowec/sea.h>

#define PI 3.14159265358979323846
#define NMAX 4000

static gw_wave_component buf_a[NMAX], buf_b[NMAX];

static gw_sea_params sea(double hs, double tp, size_t n, unsigned long long seed)
{
    gw_sea_params p;
    gw_sea_params_init(&p);
    p.spectrum = GW_SPECTRUM_JONSWAP;
    p.hs = hs;
    p.tp = tp;
    p.components = n;
    p.seed = seed;
    return p;
}

static double wrap(double a)
{
    while (a > PI) a -= 2 * PI;
    while (a <= -PI) a += 2 * PI;
    return a;
}

static void same_seed_same_wave_other_seed_other_wave(void **state)
{
    (void)state;
    gw_sea_params p = sea(1.0, 8.0, 300, 12345);
    gw_wave wa, wb;
    gw_assert_ok(gw_sea_wave(&p, NULL, buf_a, NMAX, &wa));
    gw_assert_ok(gw_sea_wave(&p, NULL, buf_b, NMAX, &wb));
    assert_int_equal(wa.n, 300);
    assert_ptr_equal(wa.components, buf_a);
    assert_memory_equal(buf_a, buf_b, 300 * sizeof buf_a[0]);
    p.seed = 12346;
    gw_assert_ok(gw_sea_wave(&p, NULL, buf_b, NMAX, &wb));
    size_t same_w = 0, same_p = 0;
    for (size_t i = 0; i < 300; ++i) {
        same_w += buf_a[i].omega == buf_b[i].omega;
        same_p += buf_a[i].phase == buf_b[i].phase;
    }
    assert_true(same_w == 0 && same_p == 0);
    /* and the moment time series differ */
    double m1, m2;
    gw_assert_ok(gw_wave_moment(&wa, 37.0, &m1));
    gw_assert_ok(gw_wave_moment(&wb, 37.0, &m2));
    assert_true(m1 != m2);
}

static void frequencies_jittered_amplitudes_follow_the_spectrum(void **state)
{
    (void)state;
    const size_t n = 2000;
    gw_sea_params p = sea(2.0, 6.0, n, 7);
    gw_wave w;
    double lo, hi;
    gw_assert_ok(gw_sea_wave(&p, NULL, buf_a, NMAX, &w));
    gw_assert_ok(gw_sea_band(&p, &lo, &hi));
    double dw = (hi - lo) / n, var = 0.0, mean_gap = 0.0, gap2 = 0.0;
    double cre = 0.0, cim = 0.0;
    for (size_t i = 0; i < n; ++i) {
        double wi = buf_a[i].omega, s;
        assert_true(wi > lo + i * dw && wi < lo + (i + 1) * dw); /* inside bin i */
        gw_assert_ok(gw_sea_spectrum(&p, wi, &s));
        gw_assert_near(buf_a[i].amplitude, sqrt(2 * s * dw), 1e-13, 0.0);
        assert_true(buf_a[i].phase > -PI && buf_a[i].phase <= PI);
        var += 0.5 * buf_a[i].amplitude * buf_a[i].amplitude;
        cre += cos(buf_a[i].phase), cim += sin(buf_a[i].phase);
        if (i > 0) {
            double g = wi - buf_a[i - 1].omega;
            mean_gap += g, gap2 += g * g;
        }
    }
    /* random, not uniform: spacing dw (1 + u_i+1 - u_i) has std dw/sqrt(6) */
    mean_gap /= (n - 1), gap2 /= (n - 1);
    double sd = sqrt(gap2 - mean_gap * mean_gap);
    gw_assert_near(mean_gap, dw, 1e-3, 0.0);
    gw_assert_near(sd / dw, 1.0 / sqrt(6.0), 0.1, 0.0);
    /* phases uniform: |mean e^{i theta}| ~ 1/sqrt(n) = 0.022 */
    assert_true(hypot(cre, cim) / n < 0.1);
    /* variance = share of m0 in the band: PM-like tail; JONSWAP: compare with m0 minus
       the out-of-band part, computed by Simpson of S (the sum is an unbiased Monte-Carlo
       estimate per bin; its error here is << 1e-3) */
    double inband = 0.0, h = (hi - lo) / 2000;
    for (int i = 0; i <= 2000; ++i) {
        double s;
        gw_assert_ok(gw_sea_spectrum(&p, lo + i * h, &s));
        inband += (i == 0 || i == 2000) ? s : (i % 2 ? 4 * s : 2 * s);
    }
    inband *= h / 3;
    gw_assert_near(var, inband, 2e-3, 0.0);
    assert_true(inband > 0.994 * p.hs * p.hs / 16 && inband < p.hs * p.hs / 16);
    /* no repeat period: the autocorrelation rho(tau) = sum a^2 cos(w tau) / sum a^2
       at tau = 2 pi / dw (where a uniform grid repeats exactly) is small */
    double num = 0.0, den = 0.0, tau = 2 * PI / dw;
    for (size_t i = 0; i < n; ++i) {
        double a2 = buf_a[i].amplitude * buf_a[i].amplitude;
        num += a2 * cos(buf_a[i].omega * tau);
        den += a2;
    }
    assert_true(fabs(num / den) < 0.2);
}

static void time_series_variance_matches(void **state)
{
    (void)state;
    /* the time average of eta^2 over a long record equals sum a^2/2 (cross terms average
       out as 1/(T dw_ij); with 100 components over 3 rad/s and T = 2000 s that is < 1 %) */
    gw_sea_params p = sea(1.0, 4.0, 100, 99);
    gw_wave w;
    gw_assert_ok(gw_sea_wave(&p, NULL, buf_a, NMAX, &w));
    double var = 0.0, ts = 0.0, dt = 0.05;
    for (size_t i = 0; i < w.n; ++i) var += 0.5 * buf_a[i].amplitude * buf_a[i].amplitude;
    size_t nt = (size_t)(2000.0 / dt);
    for (size_t k = 0; k < nt; ++k) {
        double m;
        gw_assert_ok(gw_wave_moment(&w, k * dt, &m));
        ts += m * m;
    }
    ts /= nt;
    gw_assert_near(ts, var, 0.03, 0.0);
    gw_assert_near(4 * sqrt(ts), 1.0, 0.03, 0.0); /* Hs = 4 sigma, 99.5 % in band */
}

static void rao_interpolated_in_magnitude_and_unwrapped_phase(void **state)
{
    (void)state;
    /* X(w) = (1000 + 50 w) exp(-2 i w): magnitude and phase linear in w, so linear
       interpolation is exact; the phase runs over -20 rad (wraps 3 times) */
    enum { ND = 60 };
    double om[ND], am[ND], bd[ND], xr[ND], xi[ND];
    for (int i = 0; i < ND; ++i) {
        om[i] = 0.2 + 0.17 * i;
        am[i] = 1.0, bd[i] = 0.0;
        double mag = 1000 + 50 * om[i], ph = -2 * om[i];
        xr[i] = mag * cos(ph), xi[i] = mag * sin(ph);
    }
    gw_hydro *h = NULL;
    gw_assert_ok(gw_hydro_create(ND, om, am, bd, &h));
    gw_sea_params p = sea(1.5, 3.0, 500, 5);
    gw_wave we, wm;
    gw_assert_status(gw_sea_wave(&p, h, buf_b, NMAX, &wm), GW_ESTATE); /* no excitation yet */
    gw_assert_ok(gw_hydro_set_excitation(h, xr, xi));
    p.omega_min = 0.25, p.omega_max = 10.0;
    gw_assert_ok(gw_sea_wave(&p, NULL, buf_a, NMAX, &we));
    gw_assert_ok(gw_sea_wave(&p, h, buf_b, NMAX, &wm));
    for (size_t i = 0; i < 500; ++i) {
        double w = buf_a[i].omega;
        assert_true(buf_b[i].omega == w);
        gw_assert_near(buf_b[i].amplitude, (1000 + 50 * w) * buf_a[i].amplitude, 1e-12, 1e-12);
        gw_assert_near(wrap(buf_b[i].phase - (buf_a[i].phase - 2 * w)), 0.0, 0.0, 1e-9);
    }
    /* band outside the data: GW_ESIZE, buf and out untouched */
    memset(buf_b, 0xAB, sizeof buf_b);
    memcpy(buf_a, buf_b, sizeof buf_b);
    gw_wave keep = {77, NULL};
    p.omega_min = 0.1, p.omega_max = 5.0;
    gw_assert_status(gw_sea_wave(&p, h, buf_b, NMAX, &keep), GW_ESIZE);
    p.omega_min = 1.0, p.omega_max = 11.0;
    gw_assert_status(gw_sea_wave(&p, h, buf_b, NMAX, &keep), GW_ESIZE);
    p.omega_min = 0.0, p.omega_max = 0.0, p.tp = 40.0; /* automatic band [0.08, 0.63] */
    gw_assert_status(gw_sea_wave(&p, h, buf_b, NMAX, &keep), GW_ESIZE);
    assert_memory_equal(buf_a, buf_b, sizeof buf_b);
    assert_true(keep.n == 77 && keep.components == NULL);
    gw_hydro_free(h);
}

static void real_bem_excitation(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    char path[1024];
    assert_non_null(gw_test_data_path(path, sizeof path, "hydro/cylinder_wamit.csv"));
    gw_hydro *h = NULL;
    gw_assert_ok(gw_hydro_load(path, NULL, &h));
    gw_sea_params p = sea(0.5, 2.5, 400, 3);
    gw_wave we, wm;
    gw_assert_ok(gw_sea_wave(&p, NULL, buf_a, NMAX, &we));
    gw_assert_ok(gw_sea_wave(&p, h, buf_b, NMAX, &wm));
    /* each |X(w_i)| lies between the magnitudes of the two data rows around w_i */
    size_t n = gw_hydro_size(h), j = 0;
    for (size_t i = 0; i < 400; ++i) {
        double w = buf_a[i].omega, w0, w1, a, b, r0, i0, r1, i1;
        for (;;) {
            gw_assert_ok(gw_hydro_get(h, j + 1, &w1, &a, &b));
            if (w1 >= w || j + 2 >= n) break;
            ++j;
        }
        gw_assert_ok(gw_hydro_get(h, j, &w0, &a, &b));
        gw_assert_ok(gw_hydro_get_excitation(h, j, &r0, &i0));
        gw_assert_ok(gw_hydro_get_excitation(h, j + 1, &r1, &i1));
        double x = buf_b[i].amplitude / buf_a[i].amplitude;
        double m0 = hypot(r0, i0), m1 = hypot(r1, i1);
        assert_true(x >= fmin(m0, m1) * (1 - 1e-12) && x <= fmax(m0, m1) * (1 + 1e-12));
        double t = (w - w0) / (w1 - w0);
        gw_assert_near(x, m0 + t * (m1 - m0), 1e-12, 0.0);
    }
    gw_hydro_free(h);
    /* strip theory data without excitation: GW_ESTATE */
    assert_non_null(gw_test_data_path(path, sizeof path, "hydro/s175_veres.csv"));
    gw_assert_ok(gw_hydro_load(path, NULL, &h));
    p.tp = 10.0;
    gw_assert_status(gw_sea_wave(&p, h, buf_b, NMAX, &wm), GW_ESTATE);
    gw_hydro_free(h);
}

/* The documented range of tp holds at its ends: tp = 1e-300 s is accepted
   and gives the same wave in x = w_p / w as tp = 8 s (the spectrum is
   self-similar: a_i^2 ~ S dw does not depend on w_p), so the variance
   sum a_i^2 / 2 is the same. hs = 1e150 (hs^2 = 1e300) still fits. */
static void extreme_but_valid_inputs(void **state)
{
    (void)state;
    gw_sea_params p = sea(1.0, 8.0, 300, 5), q = sea(1.0, 1e-300, 300, 5);
    gw_wave a, b;
    double va = 0, vb = 0;
    gw_assert_ok(gw_sea_params_check(&q));
    gw_assert_ok(gw_sea_wave(&p, NULL, buf_a, NMAX, &a));
    gw_assert_ok(gw_sea_wave(&q, NULL, buf_b, NMAX, &b));
    for (size_t i = 0; i < a.n; ++i) {
        assert_true(isfinite(b.components[i].amplitude) && isfinite(b.components[i].omega));
        gw_assert_near(b.components[i].omega * 1e-300 / 8.0, a.components[i].omega, 1e-12, 0);
        va += 0.5 * a.components[i].amplitude * a.components[i].amplitude;
        vb += 0.5 * b.components[i].amplitude * b.components[i].amplitude;
    }
    gw_assert_near(vb, va, 1e-12, 0);
    gw_assert_near(va, 1.0 / 16.0, 0.05, 0); /* most of m0 = Hs^2/16 is in the band */
    q = sea(1e150, 8.0, 300, 5);
    gw_assert_ok(gw_sea_wave(&q, NULL, buf_b, NMAX, &b));
    for (size_t i = 0; i < a.n; ++i)
        gw_assert_near(b.components[i].amplitude, a.components[i].amplitude * 1e150, 1e-13, 0);
}

static void bad_inputs(void **state)
{
    (void)state;
    gw_sea_params p = sea(1.0, 8.0, 100, 1), q;
    gw_wave out = {77, NULL};
    memset(buf_b, 0xCD, sizeof buf_b);
    memcpy(buf_a, buf_b, sizeof buf_b);
    gw_assert_status(gw_sea_wave(NULL, NULL, buf_b, NMAX, &out), GW_EINVAL);
    gw_assert_status(gw_sea_wave(&p, NULL, NULL, NMAX, &out), GW_EINVAL);
    gw_assert_status(gw_sea_wave(&p, NULL, buf_b, NMAX, NULL), GW_EINVAL);
    gw_assert_status(gw_sea_wave(&p, NULL, buf_b, 99, &out), GW_ENOMEM);
    q = p, q.components = 0;
    gw_assert_status(gw_sea_wave(&q, NULL, buf_b, NMAX, &out), GW_EINVAL);
    q = p, q.struct_size = 1;
    gw_assert_status(gw_sea_wave(&q, NULL, buf_b, NMAX, &out), GW_EINVAL);
    q = p, q.hs = INFINITY;
    gw_assert_status(gw_sea_wave(&q, NULL, buf_b, NMAX, &out), GW_ENONFINITE);
    q = p, q.omega_max = NAN;
    gw_assert_status(gw_sea_wave(&q, NULL, buf_b, NMAX, &out), GW_ENONFINITE);
    /* finite inputs, overflowing result: Hs^2 for hs = 1e300 (checked before any write) */
    q = p, q.hs = 1e300;
    gw_assert_status(gw_sea_wave(&q, NULL, buf_b, NMAX, &out), GW_ENONFINITE);
    /* tp below the documented minimum 1e-300 s (a denormal): no peak frequency */
    q = p, q.tp = 4.9406564584124654e-324;
    gw_assert_status(gw_sea_params_check(&q), GW_EINVAL);
    gw_assert_status(gw_sea_wave(&q, NULL, buf_b, NMAX, &out), GW_EINVAL);
    assert_memory_equal(buf_a, buf_b, sizeof buf_b);
    assert_true(out.n == 77 && out.components == NULL);
    /* nothing allocates */
    gw_alloc_reset();
    gw_assert_ok(gw_sea_wave(&p, NULL, buf_b, NMAX, &out));
    assert_int_equal(gw_alloc_count(), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(same_seed_same_wave_other_seed_other_wave),
        cmocka_unit_test(frequencies_jittered_amplitudes_follow_the_spectrum),
        cmocka_unit_test(time_series_variance_matches),
        cmocka_unit_test(rao_interpolated_in_magnitude_and_unwrapped_phase),
        cmocka_unit_test(real_bem_excitation),
        cmocka_unit_test(extreme_but_valid_inputs),
        cmocka_unit_test(bad_inputs),
    };
    return gw_run_tests(tests);
}
