/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * radfit model object without identification: gw_radfit_from_tf and the
 * accessors, checked against independent truth (the paper's Eq. 19 kernel:
 * Vieta relations and residuals for the poles, the transfer function itself
 * for the state-space realisation, initial value and Laplace transform for
 * the impulse response, a closed form for a repeated pole), plus bad inputs.
 */
#include "gw_test.h"

#include <complex.h>
#include <math.h>
#include <string.h>
#include <gyrowec/radfit.h>

static const double eq19_num[4] = {6.3731e04, 1.4265e05, 9.8207e04, 0.0};
static const double eq19_den[5] = {1.0, 8.1557, 26.2967, 51.6648, 34.5994};
static const double eq19_ainf = 4453.64;

/* independent evaluation of a descending-power polynomial */
static double complex polyval_desc(size_t deg, const double *c, double complex z)
{
    double complex v = 0.0;
    for (size_t k = 0; k <= deg; ++k)
        v = v * z + c[k];
    return v;
}

/* C (sI - A)^{-1} B by Gaussian elimination with partial pivoting (complex) */
static double complex ss_eval(const gw_radiation *r, double complex s)
{
    size_t n = r->order;
    double complex m[GW_MAX_RAD_ORDER][GW_MAX_RAD_ORDER + 1];
    for (size_t i = 0; i < n; ++i) {
        for (size_t j = 0; j < n; ++j)
            m[i][j] = (i == j ? s : 0.0) - r->a[i * n + j];
        m[i][n] = r->b[i];
    }
    for (size_t k = 0; k < n; ++k) {
        size_t p = k;
        for (size_t i = k + 1; i < n; ++i)
            if (cabs(m[i][k]) > cabs(m[p][k]))
                p = i;
        for (size_t j = 0; j <= n; ++j) {
            double complex t = m[k][j];
            m[k][j] = m[p][j];
            m[p][j] = t;
        }
        for (size_t i = k + 1; i < n; ++i) {
            double complex l = m[i][k] / m[k][k];
            for (size_t j = k; j <= n; ++j)
                m[i][j] -= l * m[k][j];
        }
    }
    double complex x[GW_MAX_RAD_ORDER];
    for (size_t i = n; i-- > 0;) {
        double complex v = m[i][n];
        for (size_t j = i + 1; j < n; ++j)
            v -= m[i][j] * x[j];
        x[i] = v / m[i][i];
    }
    double complex y = 0.0;
    for (size_t i = 0; i < n; ++i)
        y += r->c[i] * x[i];
    return y;
}

static void test_eq19_tf_roundtrip(void **state)
{
    (void)state;
    gw_radfit *f = NULL;
    gw_assert_ok(gw_radfit_from_tf(4, eq19_num, eq19_den, eq19_ainf, &f));
    assert_int_equal(gw_radfit_order(f), 4);
    gw_assert_near(gw_radfit_ainf(f), eq19_ainf, 0, 0);
    double num[4], den[5];
    gw_assert_ok(gw_radfit_tf(f, num, den));
    for (int k = 0; k < 4; ++k)
        gw_assert_near(num[k], eq19_num[k], 1e-15, 0);
    for (int k = 0; k < 5; ++k)
        gw_assert_near(den[k], eq19_den[k], 1e-15, 0);
    gw_radfit_free(f);

    /* non-monic denominator is normalised */
    double num2[4], den2[5];
    for (int k = 0; k < 4; ++k)
        num2[k] = 3.0 * eq19_num[k];
    for (int k = 0; k < 5; ++k)
        den2[k] = 3.0 * eq19_den[k];
    gw_assert_ok(gw_radfit_from_tf(4, num2, den2, eq19_ainf, &f));
    gw_assert_ok(gw_radfit_tf(f, num, den));
    for (int k = 0; k < 4; ++k)
        gw_assert_near(num[k], eq19_num[k], 1e-15, 0);
    gw_assert_near(den[0], 1.0, 0, 0);
    gw_radfit_free(f);
}

static void test_eq19_poles(void **state)
{
    (void)state;
    gw_radfit *f = NULL;
    gw_assert_ok(gw_radfit_from_tf(4, eq19_num, eq19_den, eq19_ainf, &f));
    double re[4], im[4];
    gw_assert_ok(gw_radfit_poles(f, re, im));
    double complex sum = 0, prod = 1;
    for (int i = 0; i < 4; ++i) {
        double complex p = re[i] + I * im[i];
        assert_true(re[i] < 0.0);
        /* residual relative to the size of the terms */
        double scale = 0;
        for (int k = 0; k <= 4; ++k)
            scale += fabs(eq19_den[k]) * pow(cabs(p), 4 - k);
        assert_true(cabs(polyval_desc(4, eq19_den, p)) <= 1e-13 * scale);
        sum += p;
        prod *= p;
    }
    gw_assert_near(creal(sum), -eq19_den[1], 1e-13, 0);
    gw_assert_near(cimag(sum), 0.0, 0, 1e-13);
    gw_assert_near(creal(prod), eq19_den[4], 1e-13, 0);
    /* pairs are exact conjugates, +imag first */
    for (int i = 0; i < 4; ++i)
        if (im[i] > 0.0) {
            assert_true(i + 1 < 4);
            gw_assert_near(re[i + 1], re[i], 0, 0);
            gw_assert_near(im[i + 1], -im[i], 0, 0);
        }
    gw_radfit_quality q = {.struct_size = sizeof(gw_radfit_quality)};
    gw_assert_ok(gw_radfit_get_quality(f, &q));
    assert_true(q.max_pole_real < 0.0);
    assert_true(isnan(q.r2_added_mass));
    assert_true(q.passivity_margin >= 0.0); /* Eq. 19 is passive */
    gw_radfit_free(f);
}

static void test_eq19_state_space(void **state)
{
    (void)state;
    gw_radfit *f = NULL;
    gw_assert_ok(gw_radfit_from_tf(4, eq19_num, eq19_den, eq19_ainf, &f));
    gw_radiation r;
    memset(&r, 0xff, sizeof(r));
    gw_assert_ok(gw_radfit_state_space(f, &r));
    assert_int_equal(r.order, 4);
    /* block-diagonal modal: every entry outside the 2x2/1x1 blocks is zero */
    double re[4], im[4];
    gw_assert_ok(gw_radfit_poles(f, re, im));
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = 0; j < 4; ++j) {
            size_t bi = (im[i] < 0.0) ? i - 1 : i, bj = (im[j] < 0.0) ? j - 1 : j;
            if (bi != bj)
                gw_assert_near(r.a[i * 4 + j], 0.0, 0, 0);
        }
    double maxerr = 0.0;
    for (int g = 0; g <= 200; ++g) {
        double w = 0.01 * pow(10.0, 4.0 * g / 200.0);
        double complex s = I * w;
        double complex kt = polyval_desc(3, eq19_num, s) / polyval_desc(4, eq19_den, s);
        double complex ks = ss_eval(&r, s);
        double kr, ki;
        gw_assert_ok(gw_radfit_kernel(f, w, &kr, &ki));
        maxerr = fmax(maxerr, cabs(ks - kt) / cabs(kt));
        gw_assert_near(kr, creal(kt), 1e-13, 1e-13 * cabs(kt));
        gw_assert_near(ki, cimag(kt), 1e-13, 1e-13 * cabs(kt));
        double a, b;
        gw_assert_ok(gw_radfit_eval(f, w, &a, &b));
        gw_assert_near(b, creal(kt), 1e-13, 1e-13 * cabs(kt));
        gw_assert_near(a, eq19_ainf + cimag(kt) / w, 1e-13, 1e-13 * cabs(kt) / w);
    }
    print_message("Eq. 19 modal realisation: max |K_ss - K_tf| / |K_tf| = %.3g\n", maxerr);
    assert_true(maxerr < 1e-12);
    gw_radfit_free(f);
}

static void test_eq19_impulse(void **state)
{
    (void)state;
    gw_radfit *f = NULL;
    gw_assert_ok(gw_radfit_from_tf(4, eq19_num, eq19_den, eq19_ainf, &f));
    double k0;
    gw_assert_ok(gw_radfit_impulse(f, 0.0, &k0));
    gw_assert_near(k0, eq19_num[0], 1e-12, 0); /* k(0+) = lim s K(s) */
    /* Laplace transform at s = 1 and s = 2 by composite Simpson on [0, 40] */
    for (int sv = 1; sv <= 2; ++sv) {
        const int m = 40000;
        const double T = 40.0, h = T / m;
        double acc = 0.0;
        for (int i = 0; i <= m; ++i) {
            double t = i * h, k;
            gw_assert_ok(gw_radfit_impulse(f, t, &k));
            double wgt = (i == 0 || i == m) ? 1.0 : (i % 2 ? 4.0 : 2.0);
            acc += wgt * k * exp(-sv * t);
        }
        acc *= h / 3.0;
        double complex kt = polyval_desc(3, eq19_num, sv) / polyval_desc(4, eq19_den, sv);
        gw_assert_near(acc, creal(kt), 1e-9, 0);
    }
    gw_radfit_free(f);
}

/* K(s) = s/(s+1)^2 has a double pole: k(t) = e^{-t}(1 - t); the realisation
   falls back from modal to a balanced form and must still be exact. */
static void test_repeated_pole(void **state)
{
    (void)state;
    const double num[2] = {1.0, 0.0}, den[3] = {1.0, 2.0, 1.0};
    gw_radfit *f = NULL;
    gw_assert_ok(gw_radfit_from_tf(2, num, den, 1.0, &f));
    for (int i = 0; i <= 50; ++i) {
        double t = 0.2 * i, k;
        gw_assert_ok(gw_radfit_impulse(f, t, &k));
        gw_assert_near(k, exp(-t) * (1.0 - t), 1e-10, 1e-13);
    }
    gw_radiation r;
    gw_assert_ok(gw_radfit_state_space(f, &r));
    for (int g = 0; g <= 40; ++g) {
        double w = 0.01 * pow(10.0, 4.0 * g / 40.0);
        double complex s = I * w, kt = s / ((s + 1.0) * (s + 1.0));
        double complex ks = ss_eval(&r, s);
        assert_true(cabs(ks - kt) <= 1e-13 * cabs(kt) + 1e-300);
    }
    gw_radfit_free(f);
}

/* Order 1 and an order-8 product of well-separated sections. */
static void test_real_poles_and_high_order(void **state)
{
    (void)state;
    const double n1[1] = {2.0}, d1[2] = {1.0, 3.0};
    gw_radfit *f = NULL;
    gw_assert_ok(gw_radfit_from_tf(1, n1, d1, 0.0, &f));
    double k;
    gw_assert_ok(gw_radfit_impulse(f, 0.7, &k));
    gw_assert_near(k, 2.0 * exp(-2.1), 1e-14, 0);
    double re, im;
    gw_assert_ok(gw_radfit_poles(f, &re, &im));
    gw_assert_near(re, -3.0, 1e-15, 0);
    gw_assert_near(im, 0.0, 0, 0);
    gw_radfit_free(f);

    /* Q = prod (s^2 + 2 z w s + w^2), w = 0.3, 0.8, 1.7, 3.5; P = s (s+1)^2 (s+2)^2 (s+4) (s + 0.5) */
    const double wn[4] = {0.3, 0.8, 1.7, 3.5}, z = 0.3;
    double q[9] = {1}, p[8] = {1};
    size_t dq = 0, dp = 0;
    for (int i = 0; i < 4; ++i) {
        double c1 = 2 * z * wn[i], c0 = wn[i] * wn[i];
        double t[9] = {0};
        for (size_t kk = 0; kk <= dq; ++kk) {
            t[kk] += q[kk];
            t[kk + 1] += c1 * q[kk];
            t[kk + 2] += c0 * q[kk];
        }
        dq += 2;
        memcpy(q, t, sizeof(t));
    }
    const double zr[6] = {-1, -1, -2, -2, -4, -0.5};
    for (int i = 0; i < 6; ++i) {
        double t[8] = {0};
        for (size_t kk = 0; kk <= dp; ++kk) {
            t[kk] += p[kk];
            t[kk + 1] -= zr[i] * p[kk];
        }
        dp += 1;
        memcpy(p, t, sizeof(t));
    }
    p[7] = 0.0; /* times s */
    gw_assert_ok(gw_radfit_from_tf(8, p, q, 0.0, &f));
    double pr[8], pi[8];
    gw_assert_ok(gw_radfit_poles(f, pr, pi));
    for (int i = 0; i < 8; ++i) {
        double mag = hypot(pr[i], pi[i]);
        int found = 0;
        for (int j = 0; j < 4; ++j)
            if (fabs(mag - wn[j]) < 1e-10 * wn[j] && fabs(-pr[i] / mag - z) < 1e-10)
                found = 1;
        assert_true(found);
    }
    gw_radiation r;
    gw_assert_ok(gw_radfit_state_space(f, &r));
    for (int g = 0; g <= 60; ++g) {
        double w = 0.01 * pow(10.0, 4.0 * g / 60.0);
        double complex kt = polyval_desc(7, p, I * w) / polyval_desc(8, q, I * w);
        assert_true(cabs(ss_eval(&r, I * w) - kt) <= 1e-11 * cabs(kt));
    }
    gw_radfit_free(f);
}

static void test_bad_inputs(void **state)
{
    (void)state;
    gw_radfit *f = (gw_radfit *)0x1;
    double num[4], den[5];
    memcpy(num, eq19_num, sizeof(num));
    memcpy(den, eq19_den, sizeof(den));
    gw_assert_status(gw_radfit_from_tf(0, num, den, 1.0, &f), GW_EINVAL);
    gw_assert_status(gw_radfit_from_tf(GW_MAX_RAD_ORDER + 1, num, den, 1.0, &f), GW_EINVAL);
    gw_assert_status(gw_radfit_from_tf(4, NULL, den, 1.0, &f), GW_EINVAL);
    gw_assert_status(gw_radfit_from_tf(4, num, NULL, 1.0, &f), GW_EINVAL);
    gw_assert_status(gw_radfit_from_tf(4, num, den, 1.0, NULL), GW_EINVAL);
    gw_assert_status(gw_radfit_from_tf(4, num, den, NAN, &f), GW_ENONFINITE);
    den[0] = 0.0;
    gw_assert_status(gw_radfit_from_tf(4, num, den, 1.0, &f), GW_EINVAL);
    den[0] = 1.0;
    num[1] = INFINITY;
    gw_assert_status(gw_radfit_from_tf(4, num, den, 1.0, &f), GW_ENONFINITE);
    num[1] = eq19_num[1];
    den[3] = NAN;
    gw_assert_status(gw_radfit_from_tf(4, num, den, 1.0, &f), GW_ENONFINITE);
    assert_ptr_equal(f, (gw_radfit *)0x1); /* untouched on failure */

    gw_alloc_set_fail(1);
    gw_assert_status(gw_radfit_from_tf(4, eq19_num, eq19_den, 1.0, &f), GW_ENOMEM);
    gw_alloc_set_fail(0);
    assert_ptr_equal(f, (gw_radfit *)0x1);

    gw_assert_ok(gw_radfit_from_tf(4, eq19_num, eq19_den, 1.0, &f));
    double a = 7.0, b = 8.0;
    gw_assert_status(gw_radfit_eval(f, 0.0, &a, &b), GW_EINVAL);
    gw_assert_status(gw_radfit_eval(f, -1.0, &a, &b), GW_EINVAL);
    gw_assert_status(gw_radfit_eval(f, NAN, &a, &b), GW_ENONFINITE);
    gw_assert_status(gw_radfit_eval(NULL, 1.0, &a, &b), GW_EINVAL);
    gw_assert_status(gw_radfit_kernel(f, INFINITY, &a, &b), GW_ENONFINITE);
    gw_assert_status(gw_radfit_impulse(f, -1.0, &a), GW_EINVAL);
    gw_assert_status(gw_radfit_impulse(f, NAN, &a), GW_ENONFINITE);
    gw_assert_near(a, 7.0, 0, 0);
    gw_assert_near(b, 8.0, 0, 0);
    gw_assert_status(gw_radfit_poles(f, NULL, &a), GW_EINVAL);
    gw_assert_status(gw_radfit_tf(f, num, NULL), GW_EINVAL);
    gw_assert_status(gw_radfit_state_space(f, NULL), GW_EINVAL);
    gw_assert_status(gw_radfit_get_quality(f, NULL), GW_EINVAL);
    gw_radfit_free(f);
    assert_int_equal(gw_radfit_order(NULL), 0);
    assert_true(isnan(gw_radfit_ainf(NULL)));
    gw_radfit_free(NULL);
}

/* The margin of a model from gw_radfit_from_tf: min Re K(jw) / max |K(jw)| on
   0.01 min|p| .. 100 max|p| (radfit.h), recomputed on a fine log grid. Eq. 19
   with its s^2 coefficient negated (same stable poles) is not passive: Re K
   dips below zero inside the band, where the exact check locates the
   minimum; Eq. 19 itself is passive (margin >= 0, at the band's ends). */
static void test_margin_truth(void **state)
{
    (void)state;
    double num[4];
    memcpy(num, eq19_num, sizeof num);
    num[1] = -num[1];
    gw_radfit *f = NULL;
    gw_assert_ok(gw_radfit_from_tf(4, num, eq19_den, eq19_ainf, &f));
    gw_radfit_quality q = {.struct_size = sizeof q};
    gw_assert_ok(gw_radfit_get_quality(f, &q));
    double re[4], im[4], pmin = INFINITY, pmax = 0.0;
    gw_assert_ok(gw_radfit_poles(f, re, im));
    for (int k = 0; k < 4; ++k) {
        pmin = fmin(pmin, hypot(re[k], im[k]));
        pmax = fmax(pmax, hypot(re[k], im[k]));
    }
    assert_true(q.max_pole_real < 0.0);
    double lo = 0.01 * pmin, hi = 100.0 * pmax, mn = INFINITY, mk = 0.0;
    for (int g = 0; g <= 200000; ++g) {
        double w = lo * pow(hi / lo, g / 200000.0), kr, ki;
        gw_assert_ok(gw_radfit_kernel(f, w, &kr, &ki));
        mn = fmin(mn, kr);
        mk = fmax(mk, hypot(kr, ki));
    }
    print_message("  margin %.8g (recomputed %.8g: min Re K %.6g, max |K| %.6g)\n",
                  q.passivity_margin, mn / mk, mn, mk);
    assert_true(mn < 0.0);
    gw_assert_near(q.passivity_margin, mn / mk, 1e-4, 0); /* measured 6e-6: max |K| on 60 points/decade */
    gw_radfit_free(f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_eq19_tf_roundtrip), cmocka_unit_test(test_eq19_poles),
        cmocka_unit_test(test_eq19_state_space),  cmocka_unit_test(test_eq19_impulse),
        cmocka_unit_test(test_repeated_pole),     cmocka_unit_test(test_real_poles_and_high_order),
        cmocka_unit_test(test_bad_inputs),        cmocka_unit_test(test_margin_truth),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
