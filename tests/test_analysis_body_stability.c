/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Stability of the coupled LINEAR six-DOF body (gw_body_linear_eigenvalues,
 * gw_body_linear_stability) against independent truth:
 * - the pitch mask with one unit mounted with the identity is the pitch-only
 *   model: the same eigenvalues as gw_linear_eigenvalues (1e-9), the same
 *   verdict, for a stable PTO and for the unstable conjugate case;
 * - a coupled body (heave, roll, pitch, yaw; tilted mount, MIMO radiation):
 *   the LINEAR time-domain simulator grows (or decays) at the largest real
 *   part, measured from the log of the state norm over the last seconds;
 * - bad input: NULL, cap too small, a singular mass: clear statuses, outputs
 *   untouched.
 */
#include "gw_test.h"
#include "gw_paper.h"
#include "gw_body_fixture.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gyrowec/analysis.h>
#include <gyrowec/body_analysis.h>

#define NMAX (2 * (6 + GW_MAX_UNITS) + GW_MAX_RAD_ORDER + 64)

static int cmp_eig(const void *a, const void *b)
{
    const double *x = a, *y = b;
    if (x[0] != y[0]) return x[0] < y[0] ? -1 : 1;
    return (x[1] > y[1]) - (x[1] < y[1]);
}

static void compare_pitch(double speed, double k, double c, int want_verdict)
{
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params p;
    gw_paper_hull(&h);
    h.linear_damping = (gw_real)500;
    gwt_gyro(&g, GW_GYRO_LINEAR, GW_SPIN_HELD);
    g.spin_speed = (gw_real)speed;
    gw_pto_params_init(&p);
    p.stiffness = (gw_real)k, p.damping = (gw_real)c;
    static gwt_pitch_body pb;
    gwt_pitch_body_of(&h, &pb);
    gw_unit_params u;
    gw_unit_params_init(&u);
    u.gyro = &g, u.pto = &p;
    double re1[NMAX], im1[NMAX], re2[NMAX], im2[NMAX], e1[2 * NMAX], e2[2 * NMAX];
    size_t n1 = 0, n2 = 0;
    gw_assert_ok(gw_linear_eigenvalues(&h, &g, &p, re1, im1, NMAX, &n1));
    gw_assert_ok(gw_body_linear_eigenvalues(&pb.b, &u, 1, re2, im2, NMAX, &n2));
    assert_int_equal(n1, n2);
    double scale = 0;
    for (size_t i = 0; i < n1; ++i) {
        e1[2 * i] = re1[i], e1[2 * i + 1] = im1[i];
        e2[2 * i] = re2[i], e2[2 * i + 1] = im2[i];
        scale = fmax(scale, hypot(re1[i], im1[i]));
    }
    qsort(e1, n1, 2 * sizeof(double), cmp_eig);
    qsort(e2, n2, 2 * sizeof(double), cmp_eig);
    double err = 0;
    for (size_t i = 0; i < n1; ++i)
        err = fmax(err, hypot(e1[2 * i] - e2[2 * i], e1[2 * i + 1] - e2[2 * i + 1]));
    GWT_OUT(gw_linear_stability_result, s1);
    GWT_OUT(gw_linear_stability_result, s2);
    gw_assert_ok(gw_linear_stability(&h, &g, &p, &s1));
    gw_assert_ok(gw_body_linear_stability(&pb.b, &u, 1, &s2));
    print_message("pitch mask, speed %.4g rad/s, k %.4g, c %.4g: %zu eigenvalues, max |diff| %.3g "
                  "(|lambda| <= %.3g), max Re %.6g / %.6g, verdict %d\n",
                  speed, k, c, n1, err, scale, s1.max_real, s2.max_real, s2.verdict);
    assert_true(err <= 1e-9 * scale);
    assert_int_equal(s2.verdict, want_verdict);
    assert_int_equal(s1.verdict, s2.verdict);
    assert_int_equal(s1.n_unstable, s2.n_unstable);
    assert_int_equal(s2.order, n2);
    gw_assert_near(s2.max_real, s1.max_real, 1e-9, 1e-9 * scale);
}

static void test_pitch_mask_is_the_pitch_model(void **state)
{
    (void)state;
    compare_pitch(251.32741228718345, 28.42, 40.0, GW_STABILITY_STABLE);
    /* a large momentum above the pitch resonance with a negative spring: a real positive root */
    compare_pitch(251.32741228718345, -113.3, 40.0, GW_STABILITY_UNSTABLE);
}

/* the coupled body of the fixture, one tilted unit */
typedef struct coupled {
    gw_body_params b;
    gwt_rad rad;
    gw_gyro_params g;
    gw_pto_params p;
    gw_unit_params u;
} coupled;

static void make_coupled(coupled *m, double k, double c)
{
    memset(m, 0, sizeof *m);
    gwt_hull(&m->b, GW_DOF_HEAVE | GW_DOF_ROLL | GW_DOF_PITCH | GW_DOF_YAW);
    gwt_radiation(&m->rad, 0);
    m->b.radiation = &m->rad.r;
    gwt_gyro(&m->g, GW_GYRO_LINEAR, GW_SPIN_HELD);
    gw_pto_params_init(&m->p);
    m->p.stiffness = (gw_real)k, m->p.damping = (gw_real)c;
    gw_unit_params_init(&m->u);
    m->u.gyro = &m->g, m->u.pto = &m->p;
    gwt_mount(m->u.mount, 0.3, 0.2, 0.5);
}

/* the LINEAR simulator from a small disturbance: d ln|z| / dt over [t1, t2] */
static double growth_rate(const coupled *m, double t1, double t2)
{
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.dt = (gw_real)0.002;
    gw_body_sim *s = NULL;
    gw_assert_ok(gw_body_sim_create(&sp, &m->b, &m->u, 1, NULL, &s));
    const gw_real x0[6] = {0, 0, (gw_real)1e-8, (gw_real)2e-9, (gw_real)1e-9, (gw_real)-1e-9};
    const gw_real v0[6] = {0, 0, 0, 0, 0, 0};
    gw_assert_ok(gw_body_sim_set_state(s, x0, v0));
    gw_assert_ok(gw_body_sim_set_unit_state(s, 0, (gw_real)1e-8, (gw_real)0));
    double l1 = 0, l2 = 0;
    const size_t n1 = (size_t)(t1 / 0.002 + 0.5), n2 = (size_t)(t2 / 0.002 + 0.5);
    for (size_t i = 0; i <= n2; ++i) {
        if (i == n1 || i == n2) {
            GWT_OUT(gw_unit_state, us);
            gw_assert_ok(gw_body_sim_get_unit(s, 0, &us));
            /* the unit's precession and rate (the unstable mode involves the gimbal) */
            double r = log(hypot((double)us.precession, (double)us.precession_rate));
            if (i == n1) l1 = r;
            else l2 = r;
        }
        if (i < n2) gw_assert_ok(gw_body_sim_step(s, 1));
    }
    gw_body_sim_free(s);
    return (l2 - l1) / (t2 - t1);
}

static void test_coupled_body_grows_at_the_largest_real_part(void **state)
{
    (void)state;
    static coupled m;
    /* a negative spring on the gimbal: unstable; then a stabilising PTO */
    const double ks[2] = {-150.0, 40.0}, cs[2] = {20.0, 60.0};
    for (int i = 0; i < 2; ++i) {
        make_coupled(&m, ks[i], cs[i]);
        GWT_OUT(gw_linear_stability_result, r);
        gw_assert_ok(gw_body_linear_stability(&m.b, &m.u, 1, &r));
        assert_int_equal(r.order, 2 * (4 + 1) + GWT_NRAD);
        /* from 1e-8: the real dominant root grows cleanly, e^(2.3 x 7) x 1e-8 = 0.1 rad
           stays linear and inside the end stop */
        const double t1 = 4.0, t2 = 7.0;
        double rate = growth_rate(&m, t1, t2);
        print_message("coupled body, k %.4g, c %.4g: verdict %d, max Re %.6g (Im %.4g), %zu unstable; "
                      "time domain %.6g 1/s\n",
                      ks[i], cs[i], r.verdict, r.max_real, r.max_real_imag, r.n_unstable, rate);
        if (i == 0) {
            assert_int_equal(r.verdict, GW_STABILITY_UNSTABLE);
            assert_true(r.max_real_imag == 0.0); /* a real root: no beating in the rate */
            gw_assert_near(rate, r.max_real, 1e-3, 0);
        } else {
            assert_int_equal(r.verdict, GW_STABILITY_STABLE);
            assert_true(rate < 0.0);
        }
    }
}

static void test_bad_input(void **state)
{
    (void)state;
    static coupled m;
    make_coupled(&m, 40.0, 60.0);
    double re[NMAX], im[NMAX];
    size_t n = 99;
    memset(re, 0x5a, sizeof re);
    gw_assert_status(gw_body_linear_eigenvalues(NULL, &m.u, 1, re, im, NMAX, &n), GW_EINVAL);
    gw_assert_status(gw_body_linear_eigenvalues(&m.b, &m.u, 1, NULL, im, NMAX, &n), GW_EINVAL);
    gw_assert_status(gw_body_linear_eigenvalues(&m.b, &m.u, 1, re, im, 5, &n), GW_ENOMEM);
    gw_assert_status(gw_body_linear_eigenvalues(&m.b, NULL, 1, re, im, NMAX, &n), GW_EINVAL);
    gw_assert_status(gw_body_linear_eigenvalues(&m.b, &m.u, GW_MAX_UNITS + 1, re, im, NMAX, &n), GW_ESIZE);
    assert_true(n == 99);
    gw_linear_stability_result r;
    memset(&r, 0x3c, sizeof r);
    r.struct_size = sizeof r;
    gw_linear_stability_result keep = r;
    gw_assert_status(gw_body_linear_stability(&m.b, &m.u, 1, NULL), GW_EINVAL);
    m.b.mass[2 * 7] = NAN;
    gw_assert_status(gw_body_linear_stability(&m.b, &m.u, 1, &r), GW_ENONFINITE);
    r.struct_size = 0;
    m.b.mass[2 * 7] = 2000;
    gw_assert_status(gw_body_linear_stability(&m.b, &m.u, 1, &r), GW_EINVAL);
    r.struct_size = sizeof r;
    assert_memory_equal(&r, &keep, sizeof r);
    /* no units: the hull alone, 2 na + order states, stable (damped, passive radiation) */
    gw_assert_ok(gw_body_linear_stability(&m.b, NULL, 0, &r));
    assert_int_equal(r.order, 2 * 4 + GWT_NRAD);
    assert_int_equal(r.verdict, GW_STABILITY_STABLE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_pitch_mask_is_the_pitch_model),
        cmocka_unit_test(test_coupled_body_grows_at_the_largest_real_part),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
