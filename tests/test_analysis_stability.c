/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Stability of the coupled linear hull-gyro-PTO system (gw_linear_stability,
 * gw_linear_eigenvalues, gw_linear_momentum_max) on the paper's hull:
 * - H_max is where the conjugate stiffness k* of gw_linear_optimize crosses 0;
 * - the paper's flywheel (H = 771.6 N m s) at w = 5 rad/s (X_h > 0, H ~ 2 H_max)
 *   with the conjugate gains has a positive real root (+2.7 1/s) which is a
 *   root of the characteristic equation
 *   (M s^2 + s K(s) + G)(I_eps s^2 + c s + k) + H^2 s^2 = 0, K(s) computed here
 *   independently from the state space; the product of the eigenvalues is
 *   det = G k det(A_rad) / (M I_eps);
 * - the LINEAR time domain (gw_sim, GW_GYRO_LINEAR, no wave, a small initial
 *   precession) grows at exactly that rate when the verdict is UNSTABLE and
 *   decays when it is STABLE, over a scan of momenta and frequencies;
 * - bad arguments give clear statuses and leave outputs untouched.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <gyrowec/analysis.h>
#include <gyrowec/sim.h>

#include <math.h>
#include <string.h>

static void conjugate(const gw_hull_params *h, const gw_gyro_params *g, double w, gw_pto_params *p)
{
    gw_linear_optimum o = {.struct_size = sizeof o};
    gw_assert_ok(gw_linear_optimize(h, g, w, 1.0, INFINITY, &o));
    gw_pto_params_init(p);
    p->stiffness = o.k_conjugate;
    p->damping = o.c_conjugate;
}

/* K(s) = C (sI - A)^-1 B for real s by Gaussian elimination (independent of the library) */
static double kernel_real(const gw_radiation *r, double s)
{
    const size_t n = r->order;
    double m[16][17], y[16];
    for (size_t i = 0; i < n; ++i) {
        for (size_t j = 0; j < n; ++j) m[i][j] = (i == j ? s : 0.0) - r->a[i * n + j];
        m[i][n] = r->b[i];
    }
    for (size_t k = 0; k < n; ++k) {
        size_t piv = k;
        for (size_t i = k + 1; i < n; ++i)
            if (fabs(m[i][k]) > fabs(m[piv][k])) piv = i;
        for (size_t j = 0; j <= n; ++j) {
            double t = m[k][j];
            m[k][j] = m[piv][j], m[piv][j] = t;
        }
        for (size_t i = k + 1; i < n; ++i) {
            double f = m[i][k] / m[k][k];
            for (size_t j = k; j <= n; ++j) m[i][j] -= f * m[k][j];
        }
    }
    for (size_t i = n; i-- > 0;) {
        double t = m[i][n];
        for (size_t j = i + 1; j < n; ++j) t -= m[i][j] * y[j];
        y[i] = t / m[i][i];
    }
    double k = 0.0;
    for (size_t i = 0; i < n; ++i) k += r->c[i] * y[i];
    return k;
}

static void test_momentum_max_is_where_k_star_vanishes(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    double hm = 0, re, im;
    /* below the pitch resonance X_h < 0: no limit */
    gw_assert_ok(gw_linear_hull_impedance(&h, &g, 4.31, &re, &im));
    assert_true(im < 0);
    gw_assert_ok(gw_linear_momentum_max(&h, &g, 4.31, &hm));
    assert_true(isinf(hm));
    /* above it: closed form, and k* of the optimiser is 0 there */
    const double w = 5.0, ieps = 1.53;
    gw_assert_ok(gw_linear_hull_impedance(&h, &g, w, &re, &im));
    assert_true(im > 0);
    gw_assert_ok(gw_linear_momentum_max(&h, &g, w, &hm));
    gw_assert_near(hm, sqrt(ieps * w * (re * re + im * im) / im), 1e-14, 0);
    gw_gyro_params g2 = g;
    g2.spin_speed = hm / g.spin_inertia;
    gw_linear_optimum o = {.struct_size = sizeof o};
    gw_assert_ok(gw_linear_optimize(&h, &g2, w, 1.0, INFINITY, &o));
    gw_assert_near(o.k_conjugate / o.k_resonant, 0.0, 0, 1e-12);
    /* 1 % above: k* < 0; 1 % below: k* > 0 */
    g2.spin_speed = 1.01 * hm / g.spin_inertia;
    gw_assert_ok(gw_linear_optimize(&h, &g2, w, 1.0, INFINITY, &o));
    assert_true(o.k_conjugate < 0);
    g2.spin_speed = 0.99 * hm / g.spin_inertia;
    gw_assert_ok(gw_linear_optimize(&h, &g2, w, 1.0, INFINITY, &o));
    assert_true(o.k_conjugate > 0);
    print_message("H_max(5 rad/s) = %.3f N m s, paper H = %.3f N m s\n", hm,
                  g.spin_inertia * g.spin_speed);
}

static void test_paper_flywheel_unstable_root(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params p;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    const double w = 5.0, hm0 = 387.614;
    conjugate(&h, &g, w, &p);
    assert_true(p.stiffness < 0);
    gw_linear_stability_result r;
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    gw_assert_ok(gw_linear_stability(&h, &g, &p, &r));
    assert_int_equal(r.verdict, GW_STABILITY_UNSTABLE);
    assert_int_equal(r.n_unstable, 1);
    assert_int_equal(r.order, 8);
    assert_true(r.max_real_imag == 0.0);
    assert_true(r.max_real > 2.6 && r.max_real < 2.8); /* the +2.7 1/s of the issue */
    assert_true(g.spin_inertia * g.spin_speed > 1.9 * hm0);
    print_message("paper flywheel, conjugate gains at 5 rad/s: root +%.4f 1/s\n", r.max_real);

    /* the root solves the characteristic equation (independent K(s)) */
    const double s = r.max_real, m = 5418.0 + 4453.64 + 1.53, ieps = 1.53, hh = g.spin_inertia * g.spin_speed;
    const double hull_term = m * s * s + s * kernel_real(&h.radiation, s) + 176604.0;
    const double gim = ieps * s * s + p.damping * s + p.stiffness;
    const double d = hull_term * gim + hh * hh * s * s;
    gw_assert_near(d / (hh * hh * s * s), 0.0, 0, 1e-9);

    /* product of the eigenvalues = det of the state matrix */
    double re[20], im[20];
    size_t n = 0;
    gw_assert_ok(gw_linear_eigenvalues(&h, &g, &p, re, im, 20, &n));
    assert_int_equal(n, 8);
    double complex_re = 1.0, complex_im = 0.0;
    for (size_t i = 0; i < n; ++i) {
        double a = complex_re * re[i] - complex_im * im[i];
        complex_im = complex_re * im[i] + complex_im * re[i];
        complex_re = a;
    }
    /* det(A_rad) = product of the radiation poles */
    gw_pto_params p0;
    gw_pto_params_init(&p0);
    double detrad = 1.0;
    {
        /* modal blocks of gw_paper_hull: -4.4719, -1.2865 +- 2.3043 j, -1.1109 */
        const double *a = h.radiation.a;
        detrad = a[0] * (a[5] * a[10] - a[6] * a[9]) * a[15];
    }
    gw_assert_near(complex_re, 176604.0 * p.stiffness * detrad / (m * ieps), 1e-9, 0);
    gw_assert_near(complex_im, 0.0, 0, 1e-9 * fabs(complex_re));
}

/* growth rate of the LINEAR time domain from a small initial precession */
static double sim_growth(const gw_hull_params *h, const gw_gyro_params *g0, const gw_pto_params *p,
                         double *final_amp)
{
    gw_gyro_params g = *g0;
    g.model = GW_GYRO_LINEAR;
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.dt = 0.001;
    sp.precession0 = 1e-6;
    gw_sim *sim = NULL;
    gw_assert_ok(gw_sim_create(&sp, h, &g, p, NULL, &sim));
    gw_assert_ok(gw_sim_set_moment(sim, 0.0));
    gw_sim_state x = {.struct_size = sizeof x};
    double e1 = 0, e2 = 0;
    /* envelope (max |eps|, |delta|) over [4, 5] s and [9, 10] s */
    for (int k = 0; k < 10000; ++k) {
        gw_assert_ok(gw_sim_step(sim, 1));
        gw_assert_ok(gw_sim_get_state(sim, &x));
        double a = fmax(fabs(x.precession), fabs(x.pitch));
        if (k >= 4000 && k < 5000) e1 = fmax(e1, a);
        if (k >= 9000) e2 = fmax(e2, a);
    }
    gw_sim_free(sim);
    *final_amp = e2;
    return log(e2 / e1) / 5.0;
}

static void test_time_domain_diverges_exactly_when_unstable(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    static const double ws[] = {4.31, 5.0, 6.0, 7.0};
    static const double ratio[] = {0.5, 0.9, 1.1, 1.5, 2.0, 3.0};
    int n_unstable = 0, n_stable = 0;
    for (size_t i = 0; i < sizeof ws / sizeof ws[0]; ++i) {
        double hm;
        gw_assert_ok(gw_linear_momentum_max(&h, &g, ws[i], &hm));
        for (size_t j = 0; j < sizeof ratio / sizeof ratio[0]; ++j) {
            gw_gyro_params g2 = g;
            /* below resonance (H_max infinite) scale the paper's momentum instead */
            g2.spin_speed = ratio[j] * (isinf(hm) ? 771.575 : hm) / g.spin_inertia;
            gw_pto_params p;
            conjugate(&h, &g2, ws[i], &p);
            gw_linear_stability_result r;
            r.struct_size = sizeof r;
            gw_assert_ok(gw_linear_stability(&h, &g2, &p, &r));
            double amp, rate = sim_growth(&h, &g2, &p, &amp);
            print_message("w %.2f H/H_max %.2f k %9.3f: verdict %d max Re %+8.4f, time domain rate %+8.4f\n",
                          ws[i], isinf(hm) ? 0.0 : ratio[j], p.stiffness, r.verdict, r.max_real, rate);
            if (r.verdict == GW_STABILITY_UNSTABLE) {
                ++n_unstable;
                assert_true(p.stiffness < 0);
                assert_true(amp > 1e-5); /* grew from 1e-6 */
                gw_assert_near(rate, r.max_real, 0.01, 0);
            } else {
                assert_int_equal(r.verdict, GW_STABILITY_STABLE);
                ++n_stable;
                assert_true(p.stiffness > 0);
                assert_true(rate < 0.0);
                assert_true(amp < 1e-6);
                /* decays at the slowest mode's rate or faster */
                assert_true(rate < 0.5 * r.max_real);
            }
        }
    }
    assert_true(n_unstable >= 6 && n_stable >= 6);
}

static void test_marginal_and_bad_input(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params p;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    gw_pto_params_init(&p); /* k = c = 0: the gimbal angle is free */
    gw_linear_stability_result r, keep;
    memset(&r, 0x5a, sizeof r);
    r.struct_size = sizeof r;
    gw_assert_ok(gw_linear_stability(&h, &g, &p, &r));
    assert_int_equal(r.verdict, GW_STABILITY_MARGINAL);
    assert_int_equal(r.struct_size, sizeof r);
    /* a short struct: only the fields that fit are written */
    memset(&r, 0x5a, sizeof r);
    r.struct_size = offsetof(gw_linear_stability_result, max_real);
    gw_assert_ok(gw_linear_stability(&h, &g, &p, &r));
    assert_int_equal(r.verdict, GW_STABILITY_MARGINAL);
    unsigned char pattern[sizeof(double)];
    memset(pattern, 0x5a, sizeof pattern);
    assert_memory_equal(&r.max_real, pattern, sizeof pattern);
    /* bad input leaves the output untouched */
    memset(&r, 0x33, sizeof r);
    r.struct_size = sizeof r;
    keep = r;
    gw_assert_status(gw_linear_stability(NULL, &g, &p, &r), GW_EINVAL);
    gw_assert_status(gw_linear_stability(&h, NULL, &p, &r), GW_EINVAL);
    gw_assert_status(gw_linear_stability(&h, &g, NULL, &r), GW_EINVAL);
    gw_assert_status(gw_linear_stability(&h, &g, &p, NULL), GW_EINVAL);
    p.damping = NAN;
    gw_assert_status(gw_linear_stability(&h, &g, &p, &r), GW_ENONFINITE);
    p.damping = 1.0;
    r.struct_size = 0;
    gw_assert_status(gw_linear_stability(&h, &g, &p, &r), GW_EINVAL);
    r.struct_size = sizeof r;
    assert_memory_equal(&r, &keep, sizeof r);
    double re[20], im[20], hm = -1;
    size_t n = 99;
    gw_assert_status(gw_linear_eigenvalues(&h, &g, &p, re, im, 7, &n), GW_ENOMEM);
    assert_int_equal(n, 99);
    gw_assert_status(gw_linear_eigenvalues(&h, &g, &p, NULL, im, 20, &n), GW_EINVAL);
    gw_assert_status(gw_linear_momentum_max(&h, &g, 0.0, &hm), GW_EINVAL);
    gw_assert_status(gw_linear_momentum_max(&h, &g, NAN, &hm), GW_ENONFINITE);
    gw_assert_status(gw_linear_momentum_max(&h, NULL, 5.0, &hm), GW_EINVAL);
    assert_true(hm == -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_momentum_max_is_where_k_star_vanishes),
        cmocka_unit_test(test_paper_flywheel_unstable_root),
        cmocka_unit_test(test_time_domain_diverges_exactly_when_unstable),
        cmocka_unit_test(test_marginal_and_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
