/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gw_radfit_identify on synthetic data generated from known stable, passive
 * kernels of orders 2..8 (including the paper's Eq. 19): the search must stop
 * at the true order with poles within 1e-6 relative, for known and estimated
 * A_inf (A_inf within 1e-4); with 1 % noise the fit must stay stable and
 * passive. Also the non-parametric cross-checks against the exact k(t) and
 * A_inf, the model evaluation against the data, and every bad input.
 */
#include "gw_test.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gyrowec/radfit.h>

static const double eq19_num[4] = {6.3731e04, 1.4265e05, 9.8207e04, 0.0};
static const double eq19_den[5] = {1.0, 8.1557, 26.2967, 51.6648, 34.5994};
static const double eq19_ainf = 4453.64;

typedef struct sys {
    size_t n;
    double num[16], den[17]; /* descending */
    double ainf;
} sys;

static double complex pval(size_t deg, const double *c, double complex z)
{
    double complex v = 0.0;
    for (size_t k = 0; k <= deg; ++k)
        v = v * z + c[k];
    return v;
}

/* descending polynomial product */
static size_t pmul(const double *a, size_t da, const double *b, size_t db, double *out)
{
    double t[40] = {0};
    for (size_t i = 0; i <= da; ++i)
        for (size_t j = 0; j <= db; ++j)
            t[i + j] += a[i] * b[j];
    memcpy(out, t, sizeof(double) * (da + db + 1));
    return da + db;
}

/* add descending polynomials of possibly different degrees (aligned at the constant) */
static void padd(double *acc, size_t dacc, const double *b, size_t db)
{
    for (size_t k = 0; k <= db; ++k)
        acc[dacc - k] += b[db - k];
}

/* Passive by construction: every term r s / (quadratic) or a sum of terms
   r s / ((s+a)(s+b)) sharing poles has Re K(jw) >= 0.
   even n: sum of n/2 lightly to moderately damped sections;
   odd n: r1 s/((s+a)(s+b)) + r2 s/((s+a)(s+c)) times the sections' common
   denominator, plus (n-3)/2 sections. */
static sys make_sys(size_t n)
{
    sys s;
    memset(&s, 0, sizeof(s));
    s.n = n;
    s.ainf = 1000.0 * (double)n;
    const double wn[4] = {0.5, 1.3, 2.9, 6.0}, zeta[4] = {0.35, 0.25, 0.3, 0.4},
                 r[4] = {800.0, 1500.0, 900.0, 2500.0};
    size_t nsec = n / 2;
    double terms_num[6][17], terms_den[6][17];
    size_t dn[6], dd[6], nt = 0;
    if (n % 2 == 1) {
        nsec = (n - 3) / 2;
        /* s [r1 (s + c) + r2 (s + b)] / ((s+a)(s+b)(s+c)) */
        const double a = 0.4, b = 1.1, c = 3.0, r1 = 1200.0, r2 = 700.0;
        double num[3] = {r1 + r2, r1 * c + r2 * b, 0.0};
        double f1[2] = {1, a}, f2[2] = {1, b}, f3[2] = {1, c}, t[4];
        size_t d = pmul(f1, 1, f2, 1, t);
        d = pmul(t, d, f3, 1, terms_den[nt]);
        memcpy(terms_num[nt], num, sizeof(num));
        dn[nt] = 2;
        dd[nt] = d;
        nt++;
    }
    for (size_t i = 0; i < nsec; ++i) {
        size_t j = (n % 2 == 1) ? i + 1 : i;
        terms_num[nt][0] = r[j];
        terms_num[nt][1] = 0.0;
        terms_den[nt][0] = 1.0;
        terms_den[nt][1] = 2.0 * zeta[j] * wn[j];
        terms_den[nt][2] = wn[j] * wn[j];
        dn[nt] = 1;
        dd[nt] = 2;
        nt++;
    }
    /* common denominator */
    double den[17] = {1.0};
    size_t dden = 0;
    for (size_t t = 0; t < nt; ++t)
        dden = pmul(den, dden, terms_den[t], dd[t], den);
    double num[17] = {0};
    for (size_t t = 0; t < nt; ++t) {
        double prod[17] = {0}, other[17] = {1.0};
        size_t dother = 0;
        for (size_t u = 0; u < nt; ++u)
            if (u != t)
                dother = pmul(other, dother, terms_den[u], dd[u], other);
        size_t dp = pmul(terms_num[t], dn[t], other, dother, prod);
        padd(num, dden - 1, prod, dp);
    }
    assert_int_equal(dden, n);
    memcpy(s.num, num, sizeof(double) * n);
    memcpy(s.den, den, sizeof(double) * (n + 1));
    return s;
}

static sys eq19_sys(void)
{
    sys s;
    memset(&s, 0, sizeof(s));
    s.n = 4;
    memcpy(s.num, eq19_num, sizeof(eq19_num));
    memcpy(s.den, eq19_den, sizeof(eq19_den));
    s.ainf = eq19_ainf;
    return s;
}

/* deterministic standard normal (LCG + Box-Muller) */
static double gauss(unsigned long *st)
{
    *st = *st * 6364136223846793005UL + 1442695040888963407UL;
    double u1 = ((double)(*st >> 11) + 0.5) / 9007199254740992.0;
    *st = *st * 6364136223846793005UL + 1442695040888963407UL;
    double u2 = ((double)(*st >> 11) + 0.5) / 9007199254740992.0;
    return sqrt(-2.0 * log(u1)) * cos(6.283185307179586 * u2);
}

static gw_hydro *make_data(const sys *s, double wlo, double whi, size_t npts, double noise,
                           int with_ainf)
{
    double *w = malloc(sizeof(double) * npts), *a = malloc(sizeof(double) * npts),
           *b = malloc(sizeof(double) * npts);
    unsigned long st = 12345;
    for (size_t i = 0; i < npts; ++i) {
        w[i] = wlo * pow(whi / wlo, (double)i / (double)(npts - 1));
        double complex k = pval(s->n - 1, s->num, I * w[i]) / pval(s->n, s->den, I * w[i]);
        b[i] = creal(k) * (1.0 + noise * gauss(&st));
        a[i] = s->ainf + cimag(k) / w[i] * (1.0 + noise * gauss(&st));
    }
    gw_hydro *h = NULL;
    gw_assert_ok(gw_hydro_create(npts, w, a, b, &h));
    if (with_ainf)
        gw_assert_ok(gw_hydro_set_ainf(h, s->ainf));
    free(w);
    free(a);
    free(b);
    return h;
}

/* every true pole has an identified pole within rtol relative */
static void check_poles(const gw_radfit *f, const sys *s, double rtol)
{
    gw_radfit *t = NULL;
    gw_assert_ok(gw_radfit_from_tf(s->n, s->num, s->den, s->ainf, &t));
    double tr[16], ti[16], fr[16], fi[16];
    gw_assert_ok(gw_radfit_poles(t, tr, ti));
    gw_assert_ok(gw_radfit_poles(f, fr, fi));
    double worst = 0.0;
    for (size_t i = 0; i < s->n; ++i) {
        double best = INFINITY;
        for (size_t j = 0; j < s->n; ++j)
            best = fmin(best, hypot(fr[j] - tr[i], fi[j] - ti[i]) / hypot(tr[i], ti[i]));
        worst = fmax(worst, best);
    }
    print_message("  order %zu: worst relative pole error %.3g\n", s->n, worst);
    assert_true(worst < rtol);
    gw_radfit_free(t);
}

static void roundtrip(const sys *s, gw_ainf_mode mode)
{
    gw_hydro *h = make_data(s, 0.02, 60.0, 120, 0.0, mode == GW_AINF_KNOWN);
    gw_radfit_params p;
    gw_assert_ok(gw_radfit_params_init(&p));
    p.r2_min = 1.0 - 1e-9; /* noise-free: only the true order can reach it */
    p.order_max = 10;
    p.ainf_mode = mode;
    gw_radfit *f = NULL;
    gw_assert_ok(gw_radfit_identify(h, &p, &f));
    assert_int_equal(gw_radfit_order(f), s->n);
    check_poles(f, s, 1e-6);
    if (mode == GW_AINF_ESTIMATE) {
        print_message("  order %zu: A_inf %.9g (true %.9g)\n", s->n, gw_radfit_ainf(f), s->ainf);
        gw_assert_near(gw_radfit_ainf(f), s->ainf, 1e-4, 0);
    } else {
        gw_assert_near(gw_radfit_ainf(f), s->ainf, 0, 0);
    }
    gw_radfit_quality q = {.struct_size = sizeof(gw_radfit_quality)};
    gw_assert_ok(gw_radfit_get_quality(f, &q));
    assert_true(q.max_pole_real < 0.0);
    assert_true(q.passivity_margin >= 0.0);
    assert_true(q.r2_added_mass >= p.r2_min && q.r2_damping >= p.r2_min);
    assert_int_equal(q.points_used, 120);
    /* _eval reproduces the data */
    for (size_t i = 0; i < 120; i += 7) {
        double w, a, b, am, bm;
        gw_assert_ok(gw_hydro_get(h, i, &w, &a, &b));
        gw_assert_ok(gw_radfit_eval(f, w, &am, &bm));
        double complex k = pval(s->n - 1, s->num, I * w) / pval(s->n, s->den, I * w);
        gw_assert_near(bm, b, 1e-5, 1e-6 * cabs(k));
        gw_assert_near(am, a, 1e-5, 1e-6 * cabs(k) / w);
    }
    gw_radfit_free(f);
    gw_hydro_free(h);
}

static void test_roundtrip_known(void **state)
{
    (void)state;
    for (size_t n = 2; n <= 8; ++n) {
        sys s = make_sys(n);
        roundtrip(&s, GW_AINF_KNOWN);
    }
    sys e = eq19_sys();
    roundtrip(&e, GW_AINF_KNOWN);
}

static void test_roundtrip_estimate(void **state)
{
    (void)state;
    for (size_t n = 2; n <= 8; ++n) {
        sys s = make_sys(n);
        roundtrip(&s, GW_AINF_ESTIMATE);
    }
    sys e = eq19_sys();
    roundtrip(&e, GW_AINF_ESTIMATE);
}

/* 1 % multiplicative noise on B and on A - A_inf: the fit at the true order
   stays stable and passive and still explains the data. */
static void test_noise(void **state)
{
    (void)state;
    for (size_t n = 2; n <= 8; n += 1) {
        sys s = n == 4 ? eq19_sys() : make_sys(n);
        for (int mode = 0; mode < 2; ++mode) {
            gw_hydro *h = make_data(&s, 0.02, 60.0, 120, 0.01, mode == 0);
            gw_radfit_params p;
            gw_assert_ok(gw_radfit_params_init(&p));
            p.order_min = p.order_max = (int)n;
            p.r2_min = 0.98;
            p.ainf_mode = mode == 0 ? GW_AINF_KNOWN : GW_AINF_ESTIMATE;
            gw_radfit *f = NULL;
            gw_assert_ok(gw_radfit_identify(h, &p, &f));
            gw_radfit_quality q = {.struct_size = sizeof(gw_radfit_quality)};
            gw_assert_ok(gw_radfit_get_quality(f, &q));
            print_message("  noisy order %zu %s: R2 %.4f/%.4f, max Re p %.3g, margin %.3g, A_inf %.6g\n",
                          n, mode ? "est" : "known", q.r2_added_mass, q.r2_damping,
                          q.max_pole_real, q.passivity_margin, gw_radfit_ainf(f));
            assert_true(q.max_pole_real < 0.0);
            assert_true(q.passivity_margin >= 0.0);
            if (mode == 1)
                gw_assert_near(gw_radfit_ainf(f), s.ainf, 0.01, 0);
            gw_radfit_free(f);
            gw_hydro_free(h);
        }
    }
}

/* R^2 = 1 - SSE/SST of A and of B of fit f over the npts points of h
   (radfit.h's definition), recomputed from the data and gw_radfit_eval. */
static void r2_recomputed(const gw_hydro *h, const gw_radfit *f, size_t npts, double *r2a, double *r2b)
{
    double ma = 0.0, mb = 0.0, ea = 0.0, eb = 0.0, sa = 0.0, sb = 0.0;
    for (size_t i = 0; i < npts; ++i) {
        double w, a, b;
        gw_assert_ok(gw_hydro_get(h, i, &w, &a, &b));
        ma += a / (double)npts;
        mb += b / (double)npts;
    }
    for (size_t i = 0; i < npts; ++i) {
        double w, a, b, am, bm;
        gw_assert_ok(gw_hydro_get(h, i, &w, &a, &b));
        gw_assert_ok(gw_radfit_eval(f, w, &am, &bm));
        ea += (a - am) * (a - am);
        eb += (b - bm) * (b - bm);
        sa += (a - ma) * (a - ma);
        sb += (b - mb) * (b - mb);
    }
    *r2a = 1.0 - ea / sa;
    *r2b = 1.0 - eb / sb;
}

/* The reported R^2 are 1 - SSE/SST of A and of B on the points used
   (radfit.h), recomputed here from the data and gw_radfit_eval. The fits are
   of too low an order (2 or 4 for a true order 6 or 8) and of noisy data,
   so that 1 - R^2 is far from 0 and R2_A differs from R2_B: a report that
   swaps or mixes the two, or takes SST about a wrong mean, is off by far
   more than the rounding (1e-9). */
static void test_r2_truth(void **state)
{
    (void)state;
    static const struct {
        size_t n_true;
        int order;
        double noise;
        gw_ainf_mode mode;
    } cases[] = {
        {6, 2, 0.0, GW_AINF_KNOWN},    {8, 4, 0.0, GW_AINF_KNOWN}, {8, 2, 0.0, GW_AINF_ESTIMATE},
        {6, 6, 0.02, GW_AINF_KNOWN}, {6, 4, 0.02, GW_AINF_ESTIMATE},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
        sys s = make_sys(cases[c].n_true);
        const size_t npts = 90;
        gw_hydro *h = make_data(&s, 0.05, 30.0, npts, cases[c].noise, cases[c].mode == GW_AINF_KNOWN);
        gw_radfit_params p;
        gw_assert_ok(gw_radfit_params_init(&p));
        p.order_min = p.order_max = cases[c].order;
        p.r2_min = 0.01;
        p.ainf_mode = cases[c].mode;
        gw_radfit *f = NULL;
        gw_assert_ok(gw_radfit_identify(h, &p, &f));
        gw_radfit_quality q = {.struct_size = sizeof(gw_radfit_quality)};
        gw_assert_ok(gw_radfit_get_quality(f, &q));
        assert_int_equal(q.points_used, npts);
        double r2a, r2b;
        r2_recomputed(h, f, npts, &r2a, &r2b);
        print_message("  true order %zu, fit %d%s: R2_A %.9f (recomputed %.9f), R2_B %.9f (%.9f)\n",
                      cases[c].n_true, cases[c].order, cases[c].noise > 0 ? " noisy" : "",
                      q.r2_added_mass, r2a, q.r2_damping, r2b);
        assert_true(r2a < 1.0 - 1e-6 || r2b < 1.0 - 1e-6); /* not a trivial exact fit */
        gw_assert_near(q.r2_added_mass, r2a, 1e-9, 1e-7 * (1.0 - r2a));
        gw_assert_near(q.r2_damping, r2b, 1e-9, 1e-7 * (1.0 - r2b));
        gw_radfit_free(f);
        gw_hydro_free(h);
    }
}

/* The order search stops at the first order where BOTH R^2 reach r2_min
   (radfit.h). On a true order 8 kernel the fourth-order fit has R2_A 0.997
   but R2_B 0.93 (test_r2_truth): with r2_min 0.99 the search must go on,
   and the chosen fit's two R^2 (recomputed from the data) both reach it. */
static void test_both_r2(void **state)
{
    (void)state;
    sys s = make_sys(8);
    const size_t npts = 90;
    gw_hydro *h = make_data(&s, 0.05, 30.0, npts, 0.0, 1);
    gw_radfit_params p;
    gw_assert_ok(gw_radfit_params_init(&p));
    p.order_min = 2;
    p.order_max = 10;
    p.r2_min = 0.99;
    p.ainf_mode = GW_AINF_KNOWN;
    gw_radfit *f = NULL;
    gw_assert_ok(gw_radfit_identify(h, &p, &f));
    gw_radfit_quality q = {.struct_size = sizeof(gw_radfit_quality)};
    gw_assert_ok(gw_radfit_get_quality(f, &q));
    double r2a, r2b;
    r2_recomputed(h, f, npts, &r2a, &r2b);
    print_message("  order %zu: R2_A %.6f, R2_B %.6f (recomputed %.6f, %.6f)\n", gw_radfit_order(f),
                  q.r2_added_mass, q.r2_damping, r2a, r2b);
    assert_true(gw_radfit_order(f) > 4);
    assert_true(r2a >= p.r2_min);
    assert_true(r2b >= p.r2_min);
    gw_radfit_free(f);
    gw_hydro_free(h);
}

/* Non-parametric k(t) from B and Ogilvie's A_inf against the exact kernel,
   and the identified model's k_hat(t) against the non-parametric one. */
static void test_nonparametric(void **state)
{
    (void)state;
    sys s = eq19_sys();
    gw_hydro *h = make_data(&s, 0.005, 400.0, 4000, 0.0, 0);
    gw_radfit *exact = NULL;
    gw_assert_ok(gw_radfit_from_tf(4, s.num, s.den, s.ainf, &exact));
    double t[41], knp[41];
    for (int i = 0; i <= 40; ++i)
        t[i] = 0.25 * i;
    gw_assert_ok(gw_radfit_impulse_from_data(h, 41, t, knp));
    double k0 = eq19_num[0];
    /* at t = 0 the data misses the tail (2/pi) int_400^inf B dw, with
       B ~ c / w^2, c = p_3 q_3 - p_2 (relative degree 1): 0.94 % of k(0) */
    double c = eq19_num[0] * eq19_den[1] - eq19_num[1];
    double tail0 = 2.0 / 3.141592653589793 * c / 400.0;
    for (int i = 0; i <= 40; ++i) {
        double ke;
        gw_assert_ok(gw_radfit_impulse(exact, t[i], &ke));
        gw_assert_near(knp[i], ke - (i == 0 ? tail0 : 0.0), 0, 1e-4 * k0);
    }
    double med;
    double *est = malloc(sizeof(double) * 4000);
    gw_assert_ok(gw_radfit_ogilvie_ainf(h, 0.05, 50.0, est, &med));
    print_message("  Ogilvie A_inf (Eq. 19, median on 0.05..50 rad/s): %.6g (true %.6g)\n", med,
                  s.ainf);
    gw_assert_near(med, s.ainf, 1e-4, 0);
    assert_true(isnan(est[0]) && isnan(est[3999]));
    free(est);

    /* identified model from band-limited data vs the non-parametric k(t) */
    gw_hydro *hb = make_data(&s, 0.05, 20.0, 60, 0.0, 1);
    gw_radfit_params p;
    gw_assert_ok(gw_radfit_params_init(&p));
    p.r2_min = 0.999;
    gw_radfit *f = NULL;
    gw_assert_ok(gw_radfit_identify(hb, &p, &f));
    for (int i = 0; i <= 40; ++i) {
        double kh;
        gw_assert_ok(gw_radfit_impulse(f, t[i], &kh));
        gw_assert_near(kh, knp[i] + (i == 0 ? tail0 : 0.0), 0, 1e-3 * k0);
    }
    gw_radfit_free(f);
    gw_hydro_free(hb);
    gw_radfit_free(exact);
    gw_hydro_free(h);
}

static void test_bad_inputs(void **state)
{
    (void)state;
    sys s = eq19_sys();
    gw_hydro *h = make_data(&s, 0.05, 20.0, 60, 0.0, 0);
    gw_radfit_params p;
    gw_assert_status(gw_radfit_params_init(NULL), GW_EINVAL);
    gw_assert_ok(gw_radfit_params_init(&p));
    assert_int_equal(p.order_min, 2);
    assert_int_equal(p.order_max, 12);
    assert_int_equal(p.iterations, 20);
    gw_radfit *f = (gw_radfit *)0x1;
    gw_assert_status(gw_radfit_identify(NULL, &p, &f), GW_EINVAL);
    gw_assert_status(gw_radfit_identify(h, NULL, &f), GW_EINVAL);
    gw_assert_status(gw_radfit_identify(h, &p, NULL), GW_EINVAL);
    gw_radfit_params b = p;
    b.struct_size = 3;
    gw_assert_status(gw_radfit_identify(h, &b, &f), GW_EINVAL);
    b = p;
    b.order_max = GW_MAX_RAD_ORDER + 1;
    gw_assert_status(gw_radfit_identify(h, &b, &f), GW_EINVAL);
    b = p;
    b.order_min = 5;
    b.order_max = 4;
    gw_assert_status(gw_radfit_identify(h, &b, &f), GW_EINVAL);
    b = p;
    b.order_min = 0;
    gw_assert_status(gw_radfit_identify(h, &b, &f), GW_EINVAL);
    b = p;
    b.r2_min = NAN;
    gw_assert_status(gw_radfit_identify(h, &b, &f), GW_ENONFINITE);
    b = p;
    b.omega_max = INFINITY;
    gw_assert_status(gw_radfit_identify(h, &b, &f), GW_ENONFINITE);
    b = p;
    b.r2_min = 1.5;
    gw_assert_status(gw_radfit_identify(h, &b, &f), GW_EINVAL);
    b = p;
    b.iterations = 0;
    gw_assert_status(gw_radfit_identify(h, &b, &f), GW_EINVAL);
    b = p;
    b.omega_min = 3.0;
    b.omega_max = 2.0;
    gw_assert_status(gw_radfit_identify(h, &b, &f), GW_EINVAL);
    /* empty band */
    gw_test_log lg;
    memset(&lg, 0, sizeof(lg));
    b = p;
    b.log = gw_test_log_fn;
    b.log_user = &lg;
    b.omega_min = 100.0;
    b.omega_max = 200.0;
    gw_assert_status(gw_radfit_identify(h, &b, &f), GW_ESIZE);
    assert_true(gw_test_log_contains(&lg, "no data points in the band"));
    /* too few points for the order */
    b.omega_min = 1.0;
    b.omega_max = 1.5;
    b.order_min = b.order_max = 4;
    gw_assert_status(gw_radfit_identify(h, &b, &f), GW_ESIZE);
    assert_true(gw_test_log_contains(&lg, "too few for order 4"));
    /* KNOWN without A_inf */
    b = p;
    b.ainf_mode = GW_AINF_KNOWN;
    gw_assert_status(gw_radfit_identify(h, &b, &f), GW_ESTATE);
    /* no order reaches the target: ENOCONV, best order logged */
    memset(&lg, 0, sizeof(lg));
    b = p;
    b.log = gw_test_log_fn;
    b.log_user = &lg;
    b.order_max = 3;
    b.r2_min = 0.99999;
    gw_assert_status(gw_radfit_identify(h, &b, &f), GW_ENOCONV);
    assert_true(gw_test_log_contains(&lg, "best order"));
    assert_ptr_equal(f, (gw_radfit *)0x1);
    /* allocation failures anywhere: ENOMEM and out untouched (leaks: ASan) */
    for (long k = 1; k <= 8; ++k) {
        gw_alloc_reset();
        gw_alloc_fail_nth(k);
        gw_status st = gw_radfit_identify(h, &p, &f);
        gw_alloc_fail_nth(0);
        if (st == GW_OK) {
            gw_radfit_free(f);
            f = (gw_radfit *)0x1;
        } else {
            gw_assert_status(st, GW_ENOMEM);
            assert_ptr_equal(f, (gw_radfit *)0x1);
        }
    }
    /* NaN in the data is refused where the data is created */
    double w[5] = {1, 2, 3, 4, 5}, a[5] = {1, 1, NAN, 1, 1}, bb[5] = {0, 1, 1, 1, 0};
    gw_hydro *hn = NULL;
    gw_assert_status(gw_hydro_create(5, w, a, bb, &hn), GW_ENONFINITE);
    /* non-parametric helpers */
    double tt[2] = {0.0, -1.0}, kk[2] = {7, 7}, med = 9;
    gw_assert_status(gw_radfit_impulse_from_data(h, 2, tt, kk), GW_EINVAL);
    tt[1] = NAN;
    gw_assert_status(gw_radfit_impulse_from_data(h, 2, tt, kk), GW_ENONFINITE);
    gw_assert_near(kk[0], 7, 0, 0);
    gw_assert_status(gw_radfit_impulse_from_data(NULL, 1, tt, kk), GW_EINVAL);
    gw_assert_status(gw_radfit_ogilvie_ainf(h, 0, 0, NULL, NULL), GW_EINVAL);
    gw_assert_status(gw_radfit_ogilvie_ainf(h, 50, 60, NULL, &med), GW_ESIZE);
    gw_assert_status(gw_radfit_ogilvie_ainf(h, NAN, 0, NULL, &med), GW_ENONFINITE);
    gw_assert_near(med, 9, 0, 0);
    gw_hydro_free(h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_roundtrip_known), cmocka_unit_test(test_roundtrip_estimate),
        cmocka_unit_test(test_noise),           cmocka_unit_test(test_nonparametric),
        cmocka_unit_test(test_bad_inputs),        cmocka_unit_test(test_r2_truth), cmocka_unit_test(test_both_r2),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
