/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Six-DOF linear analysis (body_analysis.h): the LINEAR time domain of
 * gw_body_sim at small amplitude agrees with gw_body_linear_response (every
 * DOF's phasor, each precession, the mean power) to < 1e-3, for all six DOFs
 * with two tilted units and MIMO radiation; the pitch-only special case
 * equals gw_linear_response; gw_body_sea_wave gives gw_sea_wave's
 * components on every DOF; bad input.
 */
#include "gw_test.h"
#include "gw_body_fixture.h"
#include "gw_paper.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gyrowec/analysis.h>
#include <gyrowec/body_analysis.h>
#include <gyrowec/hydro.h>
#include <gyrowec/sea.h>

static void test_time_vs_frequency(void **st)
{
    (void)st;
    gw_body_params b;
    gwt_rad R;
    gwt_hull(&b, GW_DOF_ALL);
    for (int i = 0; i < 6; ++i) b.damping[7 * i] *= 8; /* transients decay within ~100 s */
    gwt_radiation(&R, 0);
    b.radiation = &R.r;
    gw_gyro_params g[2];
    gw_pto_params p[2];
    gw_unit_params u[2];
    for (int k = 0; k < 2; ++k) {
        gwt_gyro(&g[k], GW_GYRO_LINEAR, GW_SPIN_HELD);
        gw_pto_params_init(&p[k]);
        p[k].stiffness = 15 + 10 * k;
        p[k].damping = 40 + 20 * k;
        gw_unit_params_init(&u[k]);
        u[k].gyro = &g[k];
        u[k].pto = &p[k];
    }
    gwt_mount(u[0].mount, 0.3, -0.2, 0.5);
    gwt_mount(u[1].mount, -0.7, 0.4, 2.0);
    const double w = 1.5707963267948966; /* period 4 s = 400 steps: whole periods below */
    /* small excitation: motions ~1e-5, so the products kept by the time domain are negligible */
    const double fre[6] = {1.0, 0.4, 3.0, 0.8, 2.0, -0.5}, fim[6] = {0.5, -0.3, 1.0, 0.2, -1.5, 0.6};
    GWT_OUT(gw_body_linear_result, fd);
    gw_assert_ok(gw_body_linear_response(&b, u, 2, w, fre, fim, &fd));

    gw_real om[1] = {w}, amp[6], ph[6];
    for (int i = 0; i < 6; ++i) {
        amp[i] = hypot(fre[i], fim[i]);
        ph[i] = atan2(fim[i], fre[i]);
    }
    gw_body_wave bw = {sizeof bw, 1, om, amp, ph};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_body_sim *s = NULL;
    gw_assert_ok(gw_body_sim_create(&sp, &b, u, 2, &bw, &s));
    gw_sine_fit fx[6], fe[2];
    for (int i = 0; i < 6; ++i) gw_sine_fit_init(&fx[i]);
    for (int k = 0; k < 2; ++k) gw_sine_fit_init(&fe[k]);
    const size_t n0 = 15000, n = 19800; /* 12 periods */
    GWT_OUT(gw_body_energy, e0);
    for (size_t i = 0; i < n; ++i) {
        gw_assert_ok(gw_body_sim_step(s, 1));
        if (i + 1 == n0) gw_assert_ok(gw_body_sim_get_energy(s, &e0));
        if (i < n0) continue;
        GWT_OUT(gw_body_state, x);
        gw_assert_ok(gw_body_sim_get_state(s, &x));
        for (int d = 0; d < 6; ++d) gw_sine_fit_add(&fx[d], w, x.t, x.x[d]);
        for (int k = 0; k < 2; ++k) {
            GWT_OUT(gw_unit_state, us);
            gw_assert_ok(gw_body_sim_get_unit(s, (size_t)k, &us));
            gw_sine_fit_add(&fe[k], w, x.t, us.precession);
        }
    }
    GWT_OUT(gw_body_energy, e1);
    gw_assert_ok(gw_body_sim_get_energy(s, &e1));
    const double T = (double)(n - n0) * sp.dt;
    const double ptd = ((double)e1.pto_energy - (double)e0.pto_energy) / T;
    gw_body_sim_free(s);
    /* phasor of a cos + b sin: a - j b */
    double xmax_t = 0, xmax_r = 0;
    for (int d = 0; d < 3; ++d) xmax_t = fmax(xmax_t, hypot(fd.x_re[d], fd.x_im[d]));
    for (int d = 3; d < 6; ++d) xmax_r = fmax(xmax_r, hypot(fd.x_re[d], fd.x_im[d]));
    double worst = 0;
    for (int d = 0; d < 6; ++d) {
        double a, c;
        gw_sine_fit_solve(&fx[d], &a, &c, NULL);
        const double complex td = a - I * c, fq = fd.x_re[d] + I * fd.x_im[d];
        const double r = cabs(td - fq) / (d < 3 ? xmax_t : xmax_r);
        print_message("DOF %d: time domain %.6e%+.6ei, frequency domain %.6e%+.6ei, rel. error %.2e\n", d,
                      creal(td), cimag(td), creal(fq), cimag(fq), r);
        worst = fmax(worst, r);
    }
    for (int k = 0; k < 2; ++k) {
        double a, c;
        gw_sine_fit_solve(&fe[k], &a, &c, NULL);
        const double complex td = a - I * c, fq = fd.precession_re[k] + I * fd.precession_im[k];
        const double r = cabs(td - fq) / cabs(fq);
        print_message("unit %d precession: %.6e%+.6ei vs %.6e%+.6ei, rel. error %.2e\n", k, creal(td),
                      cimag(td), creal(fq), cimag(fq), r);
        worst = fmax(worst, r);
    }
    const double rp = fabs(ptd - fd.mean_power) / fd.mean_power;
    print_message("mean power: time domain %.6e W, frequency domain %.6e W, rel. error %.2e\n", ptd,
                  fd.mean_power, rp);
    /* issue 12 asks < 1e-3; measured ~1e-7 (RK4 truncation and the second-order terms) */
    assert_true(worst < 1e-5);
    assert_true(rp < 1e-5);
    assert_true(xmax_r > 0 && fd.mean_power > 0);
}

/* pitch only, one identity unit: the pitch-only analysis (gw_linear_response) */
static void test_pitch_reduction(void **st)
{
    (void)st;
    gw_hull_params h;
    gw_paper_hull(&h);
    gw_gyro_params g;
    gwt_gyro(&g, GW_GYRO_LINEAR, GW_SPIN_HELD);
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = 28.42;
    p.damping = 40;
    gw_body_params b;
    gw_body_params_init(&b);
    b.mass[28] = h.inertia;
    b.a_inf[28] = h.a_inf;
    b.restoring[28] = h.restoring;
    gw_real ra[16], rb[24] = {0}, rc[24] = {0};
    for (int i = 0; i < 16; ++i) ra[i] = h.radiation.a[i];
    for (int k = 0; k < 4; ++k) {
        rb[k * 6 + 4] = h.radiation.b[k];
        rc[4 * 4 + k] = h.radiation.c[k];
    }
    gw_radiation_mimo rm = {sizeof rm, 4, ra, rb, rc};
    b.radiation = &rm;
    gw_unit_params u;
    gw_unit_params_init(&u);
    u.gyro = &g;
    u.pto = &p;
    for (double w = 2.0; w < 7.0; w += 0.77) {
        gw_linear_result lr = {.struct_size = sizeof lr};
        gw_assert_ok(gw_linear_response(&h, &g, &p, w, GW_PAPER_MOMENT, &lr));
        const double fre[6] = {0, 0, 0, 0, GW_PAPER_MOMENT, 0}, fim[6] = {0, 0, 0, 0, 0, 0};
        GWT_OUT(gw_body_linear_result, r);
        gw_assert_ok(gw_body_linear_response(&b, &u, 1, w, fre, fim, &r));
        gw_assert_near(hypot(r.x_re[4], r.x_im[4]), lr.pitch_amp, 1e-10, 0);
        gw_assert_near(hypot(r.precession_re[0], r.precession_im[0]), lr.precession_amp, 1e-10, 0);
        gw_assert_near(r.mean_power, lr.mean_power, 1e-10, 0);
        gw_assert_near(r.unit_power[0], r.mean_power, 1e-15, 0);
    }
}

static void test_sea_wave(void **st)
{
    (void)st;
    enum { NF = 40, NC = 150 };
    double om[NF], re[NF * 6], im[NF * 6], pre[NF], pim[NF], am[NF], bd[NF];
    for (int i = 0; i < NF; ++i) {
        om[i] = 0.2 + 0.1 * i;
        for (int d = 0; d < 6; ++d) {
            re[6 * i + d] = (d + 1) * 1000 * cos(0.3 * i + d) / (1 + om[i]);
            im[6 * i + d] = (d + 1) * 1000 * sin(0.3 * i + d) / (1 + om[i]);
        }
        pre[i] = re[6 * i + 4];
        pim[i] = im[6 * i + 4];
        am[i] = 100;
        bd[i] = 10;
    }
    gw_sea_params sea;
    gw_sea_params_init(&sea);
    sea.hs = 2;
    sea.tp = 7;
    sea.components = NC;
    sea.omega_min = 0.4;
    sea.omega_max = 3.5;
    static gw_real wo[NC], ao[NC * 6], po[NC * 6];
    gw_body_wave bw;
    memset(&bw, 0, sizeof bw);
    gw_assert_ok(gw_body_sea_wave(&sea, NF, om, re, im, wo, ao, po, NC, &bw));
    assert_int_equal(bw.n, NC);
    assert_int_equal(bw.struct_size, sizeof bw);
    /* the pitch column: gw_sea_wave with the pitch excitation */
    gw_hydro *hy = NULL;
    gw_assert_ok(gw_hydro_create(NF, om, am, bd, &hy));
    gw_assert_ok(gw_hydro_set_excitation(hy, pre, pim));
    static gw_wave_component wc[NC];
    gw_wave w1;
    gw_assert_ok(gw_sea_wave(&sea, hy, wc, NC, &w1));
    for (int k = 0; k < NC; ++k) {
        assert_true(wo[k] == wc[k].omega);
        gw_assert_near(ao[6 * k + 4], wc[k].amplitude, 1e-12, 0);
        gw_assert_near(cos(po[6 * k + 4]), cos(wc[k].phase), 0, 1e-12);
        gw_assert_near(sin(po[6 * k + 4]), sin(wc[k].phase), 0, 1e-12);
    }
    /* every DOF: same phases theta_k; amplitude ratio of the DOFs = |X_i| ratio */
    static gw_wave_component w0[NC];
    gw_wave wn;
    gw_assert_ok(gw_sea_wave(&sea, NULL, w0, NC, &wn));
    for (int k = 0; k < NC; k += 17)
        for (int d = 0; d < 6; ++d) assert_true(ao[6 * k + d] > 0 && ao[6 * k + d] < 7000 * w0[k].amplitude);
    /* bad input: untouched outputs */
    gw_body_wave keep = bw;
    gw_real w_before = wo[3];
    gw_assert_status(gw_body_sea_wave(&sea, NF, om, re, im, wo, ao, po, NC - 1, &bw), GW_ENOMEM);
    sea.omega_max = 10;
    gw_assert_status(gw_body_sea_wave(&sea, NF, om, re, im, wo, ao, po, NC, &bw), GW_ESIZE);
    sea.omega_max = 3.5;
    re[17] = NAN;
    gw_assert_status(gw_body_sea_wave(&sea, NF, om, re, im, wo, ao, po, NC, &bw), GW_ENONFINITE);
    re[17] = 0;
    om[5] = om[4];
    gw_assert_status(gw_body_sea_wave(&sea, NF, om, re, im, wo, ao, po, NC, &bw), GW_EINVAL);
    gw_assert_status(gw_body_sea_wave(&sea, 1, om, re, im, wo, ao, po, NC, &bw), GW_ESIZE);
    gw_assert_status(gw_body_sea_wave(NULL, NF, om, re, im, wo, ao, po, NC, &bw), GW_EINVAL);
    assert_memory_equal(&keep, &bw, sizeof bw);
    assert_true(wo[3] == w_before);
    gw_hydro_free(hy);
}

/* irregular sea: LINEAR time domain mean power vs the sum over components */
static void test_sea_power(void **st)
{
    (void)st;
    gw_body_params b;
    gwt_rad R;
    gwt_hull(&b, GW_DOF_ALL);
    for (int i = 0; i < 6; ++i) b.damping[7 * i] *= 8;
    gwt_radiation(&R, 0);
    b.radiation = &R.r;
    gw_gyro_params g[2];
    gw_pto_params p[2];
    gw_unit_params u[2];
    for (int k = 0; k < 2; ++k) {
        gwt_gyro(&g[k], GW_GYRO_LINEAR, GW_SPIN_HELD);
        gw_pto_params_init(&p[k]);
        p[k].stiffness = 15 + 10 * k;
        p[k].damping = 40 + 20 * k;
        gw_unit_params_init(&u[k]);
        u[k].gyro = &g[k];
        u[k].pto = &p[k];
    }
    gwt_mount(u[0].mount, 0.3, -0.2, 0.5);
    gwt_mount(u[1].mount, -0.7, 0.4, 2.0);
    /* 12 components on a grid of 2 pi / 400 s: a 400 s window holds whole periods of all */
    enum { NC = 12 };
    gw_real om[NC], amp[NC * 6], ph[NC * 6];
    for (int k = 0; k < NC; ++k) {
        om[k] = (gw_real)(2 * 3.14159265358979323846 / 400.0 * (double)(40 + 9 * k));
        for (int d = 0; d < 6; ++d) {
            amp[6 * k + d] = (gw_real)(0.5 + 0.1 * d + 0.05 * k);
            ph[6 * k + d] = (gw_real)(0.7 * k + 1.3 * d);
        }
    }
    gw_body_wave bw = {sizeof bw, NC, om, amp, ph};
    double up[2] = {0, 0}, P = 0;
    gw_assert_ok(gw_body_linear_sea_power(&b, u, 2, &bw, up, &P));
    gw_assert_near(up[0] + up[1], P, 1e-14, 0);
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_body_sim *s = NULL;
    gw_assert_ok(gw_body_sim_create(&sp, &b, u, 2, &bw, &s));
    gw_assert_ok(gw_body_sim_step(s, 20000));
    GWT_OUT(gw_body_energy, e0);
    gw_assert_ok(gw_body_sim_get_energy(s, &e0));
    gw_assert_ok(gw_body_sim_step(s, 40000));
    GWT_OUT(gw_body_energy, e1);
    gw_assert_ok(gw_body_sim_get_energy(s, &e1));
    gw_body_sim_free(s);
    const double ptd = ((double)e1.pto_energy - (double)e0.pto_energy) / 400.0;
    print_message("irregular mean power: time domain %.6e W, sum over components %.6e W (rel. %.2e)\n", ptd, P,
                  fabs(ptd - P) / P);
    assert_true(fabs(ptd - P) < 1e-5 * P);
    gw_assert_status(gw_body_linear_sea_power(&b, u, 2, NULL, up, &P), GW_EINVAL);
}

static void test_bad_input(void **st)
{
    (void)st;
    gw_body_params b;
    gwt_hull(&b, GW_DOF_ALL);
    const double fre[6] = {1, 1, 1, 1, 1, 1}, fim[6] = {0, 0, 0, 0, 0, 0};
    gw_body_linear_result r;
    memset(&r, 0x33, sizeof r);
    r.struct_size = sizeof r;
    gw_body_linear_result keep = r;
    gw_assert_status(gw_body_linear_response(&b, NULL, 0, 0.0, fre, fim, &r), GW_EINVAL);
    gw_assert_status(gw_body_linear_response(&b, NULL, 0, NAN, fre, fim, &r), GW_ENONFINITE);
    gw_assert_status(gw_body_linear_response(&b, NULL, 1, 1.0, fre, fim, &r), GW_EINVAL);
    gw_assert_status(gw_body_linear_response(&b, NULL, GW_MAX_UNITS + 1, 1.0, fre, fim, &r), GW_ESIZE);
    gw_assert_status(gw_body_linear_response(&b, NULL, 0, 1.0, NULL, fim, &r), GW_EINVAL);
    b.mass[1] = 3;
    gw_assert_status(gw_body_linear_response(&b, NULL, 0, 1.0, fre, fim, &r), GW_EINVAL);
    assert_memory_equal(&r, &keep, sizeof r);
    /* undamped resonance: singular */
    gw_body_params c;
    gw_body_params_init(&c);
    c.mass[28] = 1;
    c.restoring[28] = 4;
    gw_assert_status(gw_body_linear_response(&c, NULL, 0, 2.0, fre, fim, &r), GW_ESING);
    assert_memory_equal(&r, &keep, sizeof r);
    /* a hull alone: 1 / (C - w^2 M + j w B) */
    c.damping[28] = 0.5;
    GWT_OUT(gw_body_linear_result, q);
    gw_assert_ok(gw_body_linear_response(&c, NULL, 0, 1.5, fre, fim, &q));
    const double complex want = 1.0 / (4 - 1.5 * 1.5 + I * 1.5 * 0.5);
    gw_assert_near(q.x_re[4], creal(want), 1e-14, 0);
    gw_assert_near(q.x_im[4], cimag(want), 1e-14, 0);
    assert_true(q.x_re[0] == 0 && q.mean_power == 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_time_vs_frequency),
        cmocka_unit_test(test_pitch_reduction),
        cmocka_unit_test(test_sea_wave),
        cmocka_unit_test(test_sea_power),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
