/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Hull model tests: parameter defaults and validation, the radiation kernel
 * K(jw) of modal and dense state spaces against the closed form of a known
 * kernel, and gw_hull_response against the analytic hull impedance.
 */
#include "gw_test.h"

#include <complex.h>
#include <math.h>
#include <string.h>

#include <gyrowec/cummins.h>

/* Known kernel: K(s) = al s / (s^2 + 2 z wr s + wr^2) + be / (s + a1). */
static const double AL = 3.0, WR = 2.0, ZR = 0.4, BE = 1.5, A1 = 0.7;

static double complex kernel_exact(double w)
{
    double complex s = I * w;
    return AL * s / (s * s + 2 * ZR * WR * s + WR * WR) + BE / (s + A1);
}

/* Modal realisation: a 2x2 companion block then a 1x1 block (swap = 1: 1x1 first). */
static void modal_rad(gw_radiation *r, int swap)
{
    memset(r, 0, sizeof *r);
    r->order = 3;
    size_t p = swap ? 1 : 0, q = swap ? 0 : 2; /* pair start, single index */
    r->a[p * 3 + p + 1] = 1.0;
    r->a[(p + 1) * 3 + p] = -WR * WR;
    r->a[(p + 1) * 3 + p + 1] = -2 * ZR * WR;
    r->b[p + 1] = 1.0;
    r->c[p + 1] = AL;
    r->a[q * 3 + q] = -A1;
    r->b[q] = 1.0;
    r->c[q] = BE;
}

/* Same kernel in a dense (non block-diagonal) basis: A' = T A T^-1. */
static void dense_rad(gw_radiation *r)
{
    gw_radiation m;
    modal_rad(&m, 0);
    const double T[9] = {1, 0.3, -0.2, 0.5, 1, 0.1, 0.2, -0.4, 1};
    double Ti[9], det;
    Ti[0] = T[4] * T[8] - T[5] * T[7];
    Ti[1] = T[2] * T[7] - T[1] * T[8];
    Ti[2] = T[1] * T[5] - T[2] * T[4];
    Ti[3] = T[5] * T[6] - T[3] * T[8];
    Ti[4] = T[0] * T[8] - T[2] * T[6];
    Ti[5] = T[2] * T[3] - T[0] * T[5];
    Ti[6] = T[3] * T[7] - T[4] * T[6];
    Ti[7] = T[1] * T[6] - T[0] * T[7];
    Ti[8] = T[0] * T[4] - T[1] * T[3];
    det = T[0] * Ti[0] + T[1] * Ti[3] + T[2] * Ti[6];
    for (int i = 0; i < 9; ++i) Ti[i] /= det;
    memset(r, 0, sizeof *r);
    r->order = 3;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            double acc = 0;
            for (int k = 0; k < 3; ++k)
                for (int l = 0; l < 3; ++l) acc += T[i * 3 + k] * m.a[k * 3 + l] * Ti[l * 3 + j];
            r->a[i * 3 + j] = acc;
        }
    for (int i = 0; i < 3; ++i) {
        double b = 0, c = 0;
        for (int k = 0; k < 3; ++k) {
            b += T[i * 3 + k] * m.b[k];
            c += m.c[k] * Ti[k * 3 + i];
        }
        r->b[i] = b;
        r->c[i] = c;
    }
}

static void test_kernel_modal_and_dense(void **state)
{
    (void)state;
    gw_radiation rm, rs, rd;
    modal_rad(&rm, 0);
    modal_rad(&rs, 1);
    dense_rad(&rd);
    const double ws[] = {0.0, 0.05, 0.5, 1.9, 2.0, 3.3, 10.0, 200.0};
    for (size_t i = 0; i < sizeof ws / sizeof ws[0]; ++i) {
        double complex k = kernel_exact(ws[i]);
        gw_real re, im;
        gw_assert_ok(gw_radiation_kernel(&rm, ws[i], &re, &im));
        gw_assert_near(re, creal(k), GW_TOL(1e-12, 2e-5), GW_TOL(1e-14, 1e-6));
        gw_assert_near(im, cimag(k), GW_TOL(1e-12, 2e-5), GW_TOL(1e-14, 1e-6));
        gw_assert_ok(gw_radiation_kernel(&rs, ws[i], &re, &im));
        gw_assert_near(re, creal(k), GW_TOL(1e-12, 2e-5), GW_TOL(1e-14, 1e-6));
        gw_assert_near(im, cimag(k), GW_TOL(1e-12, 2e-5), GW_TOL(1e-14, 1e-6));
        gw_assert_ok(gw_radiation_kernel(&rd, ws[i], &re, &im));
        gw_assert_near(re, creal(k), GW_TOL(1e-10, 2e-5), GW_TOL(1e-12, 1e-6));
        gw_assert_near(im, cimag(k), GW_TOL(1e-10, 2e-5), GW_TOL(1e-12, 1e-6));
    }
    /* order 0: no fluid memory */
    gw_radiation r0;
    memset(&r0, 0, sizeof r0);
    gw_real re = 1, im = 1;
    gw_assert_ok(gw_radiation_kernel(&r0, 1.0, &re, &im));
    assert_true(re == 0.0 && im == 0.0);
}

static void test_kernel_errors(void **state)
{
    (void)state;
    gw_radiation r;
    modal_rad(&r, 0);
    gw_real re = 42, im = 43;
    gw_assert_status(gw_radiation_kernel(NULL, 1.0, &re, &im), GW_EINVAL);
    gw_assert_status(gw_radiation_kernel(&r, 1.0, NULL, &im), GW_EINVAL);
    gw_assert_status(gw_radiation_kernel(&r, 1.0, &re, NULL), GW_EINVAL);
    gw_assert_status(gw_radiation_kernel(&r, -1.0, &re, &im), GW_EINVAL);
    gw_assert_status(gw_radiation_kernel(&r, NAN, &re, &im), GW_ENONFINITE);
    gw_assert_status(gw_radiation_kernel(&r, INFINITY, &re, &im), GW_ENONFINITE);
    r.order = GW_MAX_RAD_ORDER + 1;
    gw_assert_status(gw_radiation_kernel(&r, 1.0, &re, &im), GW_EINVAL);
    modal_rad(&r, 0);
    r.c[1] = NAN;
    gw_assert_status(gw_radiation_kernel(&r, 1.0, &re, &im), GW_ENONFINITE);
    /* pure integrator at w = 0: singular (modal and dense paths) */
    memset(&r, 0, sizeof r);
    r.order = 1;
    r.b[0] = r.c[0] = 1;
    gw_assert_status(gw_radiation_kernel(&r, 0.0, &re, &im), GW_ESING);
    memset(&r, 0, sizeof r);
    r.order = 3; /* rotation in the (0,2) plane: not block diagonal, eigenvalues 0, +-j */
    r.a[0 * 3 + 2] = 1;
    r.a[2 * 3 + 0] = -1;
    r.b[0] = r.c[0] = 1;
    gw_assert_status(gw_radiation_kernel(&r, 1.0, &re, &im), GW_ESING);
    assert_true(re == 42 && im == 43);
}

static void test_hull_params(void **state)
{
    (void)state;
    gw_hull_params p;
    gw_assert_status(gw_hull_params_init(NULL), GW_EINVAL);
    memset(&p, 0x5a, sizeof p);
    gw_assert_ok(gw_hull_params_init(&p));
    assert_int_equal(p.struct_size, sizeof p);
    assert_true(p.inertia == 0 && p.a_inf == 0 && p.restoring == 0 && p.linear_damping == 0);
    assert_int_equal(p.radiation.order, 0);
    gw_assert_status(gw_hull_params_check(&p), GW_EINVAL); /* inertia 0 */
    p.inertia = 10;
    gw_assert_ok(gw_hull_params_check(&p));
    gw_assert_status(gw_hull_params_check(NULL), GW_EINVAL);
    gw_hull_params q = p;
    q.struct_size = 8;
    gw_assert_status(gw_hull_params_check(&q), GW_EINVAL);
    q = p; q.inertia = -1;
    gw_assert_status(gw_hull_params_check(&q), GW_EINVAL);
    q = p; q.a_inf = -1;
    gw_assert_status(gw_hull_params_check(&q), GW_EINVAL);
    q = p; q.linear_damping = -1;
    gw_assert_status(gw_hull_params_check(&q), GW_EINVAL);
    q = p; q.restoring = NAN;
    gw_assert_status(gw_hull_params_check(&q), GW_ENONFINITE);
    q = p; q.inertia = INFINITY;
    gw_assert_status(gw_hull_params_check(&q), GW_ENONFINITE);
    q = p; q.radiation.order = 17;
    gw_assert_status(gw_hull_params_check(&q), GW_EINVAL);
    q = p; modal_rad(&q.radiation, 0); q.radiation.a[0] = INFINITY;
    gw_assert_status(gw_hull_params_check(&q), GW_ENONFINITE);
}

static void test_hull_response(void **state)
{
    (void)state;
    gw_hull_params p;
    gw_hull_params_init(&p);
    p.inertia = 2.0;
    p.a_inf = 0.7;
    p.restoring = 9.0;
    p.linear_damping = 0.25;
    modal_rad(&p.radiation, 0);
    const double ws[] = {0.1, 1.0, 1.8, 2.5, 7.0};
    for (size_t i = 0; i < sizeof ws / sizeof ws[0]; ++i) {
        double w = ws[i];
        double complex z = -w * w * (p.inertia + p.a_inf) + I * w * (kernel_exact(w) + p.linear_damping) + p.restoring;
        double complex h = 1.0 / z;
        gw_real re, im;
        gw_assert_ok(gw_hull_response(&p, w, &re, &im));
        gw_assert_near(re, creal(h), GW_TOL(1e-12, 2e-5), GW_TOL(1e-15, 1e-9));
        gw_assert_near(im, cimag(h), GW_TOL(1e-12, 2e-5), GW_TOL(1e-15, 1e-9));
    }
    /* undamped hull at its natural frequency: singular; outputs untouched */
    gw_hull_params u;
    gw_hull_params_init(&u);
    u.inertia = 1.0;
    u.restoring = 4.0;
    gw_real re = 5, im = 6;
    gw_assert_status(gw_hull_response(&u, 2.0, &re, &im), GW_ESING);
    gw_assert_status(gw_hull_response(&u, 0.0, &re, &im), GW_EINVAL);
    gw_assert_status(gw_hull_response(&u, -1.0, &re, &im), GW_EINVAL);
    gw_assert_status(gw_hull_response(&u, NAN, &re, &im), GW_ENONFINITE);
    gw_assert_status(gw_hull_response(NULL, 1.0, &re, &im), GW_EINVAL);
    gw_assert_status(gw_hull_response(&u, 1.0, NULL, &im), GW_EINVAL);
    gw_assert_status(gw_hull_response(&u, 1.0, &re, NULL), GW_EINVAL);
    u.struct_size = 0;
    gw_assert_status(gw_hull_response(&u, 1.0, &re, &im), GW_EINVAL);
    assert_true(re == 5 && im == 6);
    /* an undamped hull away from resonance is fine: 1 / (G - w^2 I) */
    u.struct_size = sizeof u;
    gw_assert_ok(gw_hull_response(&u, 1.0, &re, &im));
    gw_assert_near(re, 1.0 / 3.0, GW_TOL(1e-15, 1e-6), 0);
    gw_assert_near(im, 0.0, 0, GW_TOL(1e-15, 1e-7));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_kernel_modal_and_dense),
        cmocka_unit_test(test_kernel_errors),
        cmocka_unit_test(test_hull_params),
        cmocka_unit_test(test_hull_response),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
