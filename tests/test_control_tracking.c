/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * control: the controller's torque law, its describing-function factor and
 * its frequency tracker, alone and inside the simulator, on the seed paper's
 * AUV (tests/support/gw_paper.h). Truth: closed forms (the documented law,
 * Bessel J1 values from tables, the tuned-gimbal rule with |Z_h| computed
 * through gw_hull_response), and the wave's own frequency.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <string.h>

#include <gyrowec/control.h>

#define GW_PI 3.14159265358979323846

static double ieps_of(const gw_gyro_params *g) { return g->transverse_inertia + g->gimbal_inertia[0]; }

/* |Z_h(w)| from the hull's own frequency response (independent of the
 * controller's path): 1/H(jw) = jw (jw M0 + K + b_v + G/(jw)), plus jw I_a. */
static double zh_mag(const gw_hull_params *h, const gw_gyro_params *g, double w)
{
    gw_real re = 0, im = 0;
    gw_assert_ok(gw_hull_response(h, (gw_real)w, &re, &im));
    double d = (double)re * re + (double)im * im;
    double inv_re = re / d, inv_im = -im / d;  /* 1/H */
    double zr = inv_im / w, zi = -inv_re / w;  /* (1/H)/(jw) */
    zi += w * (g->transverse_inertia + g->gimbal_inertia[1]);
    return hypot(zr, zi);
}

static void test_df_ratio(void **state)
{
    (void)state;
    /* J1 from Abramowitz & Stegun table 9.1 */
    const double x[5] = {0.5, 1.0, 2.0, 3.0, 5.0};
    const double j1[5] = {0.2422684577, 0.4400505857, 0.5767248078, 0.3390589585, -0.3275791376};
    gw_real f = 0;
    gw_assert_ok(gw_gyro_df_ratio(0, &f));
    gw_assert_near(f, 1.0, 0, 1e-15);
    for (int i = 0; i < 5; ++i) {
        gw_assert_ok(gw_gyro_df_ratio((gw_real)x[i], &f));
        gw_assert_near(f, 2 * j1[i] / x[i], 0, GW_TOL(2e-10, 2e-6));
    }
    f = 7;
    gw_assert_ok(gw_gyro_df_ratio(-0.5f, &f)); /* even */
    gw_assert_near(f, 2 * j1[0] / x[0], 0, GW_TOL(2e-10, 2e-6));
    f = 7;
    gw_assert_status(gw_gyro_df_ratio(13.0f, &f), GW_EINVAL); /* |x| > 4 pi */
    gw_assert_status(gw_gyro_df_ratio((gw_real)NAN, &f), GW_ENONFINITE);
    gw_assert_status(gw_gyro_df_ratio(1, NULL), GW_EINVAL);
    assert_true(f == 7);
}

/* The controller alone gives the law documented in control.h. */
static void test_alone_documented_torque(void **state)
{
    (void)state;
    gw_gyro_params g;
    gw_paper_gyro(&g);
    gw_control_params p;
    gw_assert_ok(gw_control_params_init(&p));
    p.stiffness = 28;
    p.damping = 40;
    p.precession_limit = 1.2;
    p.limit_onset = 0.5;
    p.limit_gain = 20;
    p.torque_max = 300;
    p.power_max = 900;
    gw_control *c = NULL;
    gw_assert_ok(gw_control_create(&p, NULL, &g, &c));
    const double pts[][2] = {{0.1, 0.5},  {-0.3, -1.0}, {0.8, 2.0}, {-1.0, 0.7},
                             {0.2, 6.0},  {0.2, -9.0},  {1.3, -0.1}, {0, 0}};
    double t = 0;
    for (size_t i = 0; i < sizeof pts / sizeof pts[0]; ++i) {
        double e = pts[i][0], ed = pts[i][1];
        double ae = fabs(e), x0 = 0.6, cc = 40;
        if (ae > x0) cc *= 1 + 20 * pow((ae - x0) / (1.2 - x0), 3);
        double T = -28 * e - cc * ed;
        if (T > 300) T = 300;
        if (T < -300) T = -300;
        if (fabs(T * ed) > 900) T = (T > 0 ? 900 : -900) / fabs(ed);
        gw_real got = 0, got2 = 0;
        gw_assert_ok(gw_control_update(c, (gw_real)t, (gw_real)e, (gw_real)ed, (gw_real)NAN, &got));
        gw_assert_ok(gw_control_torque(c, (gw_real)e, (gw_real)ed, &got2));
        gw_assert_near(got, T, GW_TOL(1e-13, 1e-5), 1e-9);
        assert_true(got == got2);
        t += 0.01;
    }
    gw_control_free(c);

    /* TRACKING before any crossing: k = I_eps w0^2, c = H^2/|Z_h(w0)| */
    gw_hull_params h;
    gw_paper_hull(&h);
    gw_assert_ok(gw_control_params_init(&p));
    p.mode = GW_CONTROL_TRACKING;
    p.omega_init = 3.7;
    gw_assert_ok(gw_control_create(&p, &h, &g, &c));
    double H = g.spin_inertia * g.spin_speed;
    double k0 = ieps_of(&g) * 3.7 * 3.7, c0 = H * H / zh_mag(&h, &g, 3.7);
    gw_real T = 0;
    gw_assert_ok(gw_control_torque(c, 0.3f, -0.7f, &T));
    gw_assert_near(T, -k0 * 0.3f - c0 * -0.7f, GW_TOL(1e-12, 1e-5), 0);
    gw_control_status st;
    st.struct_size = sizeof st;
    gw_assert_ok(gw_control_get_status(c, &st));
    gw_assert_near(st.stiffness, k0, GW_TOL(1e-14, 1e-6), 0);
    gw_assert_near(st.damping, c0, GW_TOL(1e-12, 1e-5), 0);
    print_message("tracking at w0 = 3.7: k0 %.4f c0 %.4f |Z_h| %.1f\n", k0, c0, (double)st.impedance);
    gw_control_free(c);
}

/* Regular paper wave, estimate started 30 % low: k reaches I_eps w^2 within
 * 1 % and stays there. */
static void test_converges_regular(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    for (int src = 0; src < 2; ++src) {
        gw_control_params p;
        gw_control_params_init(&p);
        p.mode = GW_CONTROL_TRACKING;
        p.source = src ? GW_CONTROL_SOURCE_PRECESSION_RATE : GW_CONTROL_SOURCE_PITCH_RATE;
        p.omega_init = (gw_real)(0.7 * GW_PAPER_OMEGA);
        gw_control *c = NULL;
        gw_assert_ok(gw_control_create(&p, &h, &g, &c));
        gw_sim_params sp;
        gw_sim_params_init(&sp);
        gw_wave_component wc = gw_paper_component();
        gw_wave w = {1, &wc};
        gw_sim *s = NULL;
        gw_assert_ok(gw_sim_create(&sp, &h, &g, NULL, &w, &s));
        gw_assert_ok(gw_sim_set_controller(s, c));
        gw_alloc_reset();
        const double kt = ieps_of(&g) * GW_PAPER_OMEGA * GW_PAPER_OMEGA;
        const double period = 2 * GW_PI / GW_PAPER_OMEGA;
        double t_in = -1;
        const int nper_bound = 40;
        for (int i = 1; i <= 12000; ++i) { /* 120 s = 82 periods */
            gw_assert_ok(gw_sim_step(s, 1));
            gw_control_status st;
            st.struct_size = sizeof st;
            gw_assert_ok(gw_control_get_status(c, &st));
            double err = fabs(st.stiffness / kt - 1);
            if (err <= 0.01 && t_in < 0) t_in = i * 0.01;
            if (err > 0.01) t_in = -1;
        }
        assert_true(gw_alloc_count() == 0);
        print_message("source %d: k within 1 %% of I_eps w^2 = %.3f from t = %.2f s (%.1f periods) on\n", src,
                      kt, t_in, t_in / period);
        assert_true(t_in > 0 && t_in < nper_bound * period);
        gw_sim_free(s);
        gw_control_free(c);
    }
}

/* Phase-continuous step of the wave frequency 4.31 -> 3.5 rad/s at 100 s,
 * through gw_sim_set_moment (zero-order hold at the step midpoint). */
static void test_follows_step(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    gw_control_params p;
    gw_control_params_init(&p);
    p.mode = GW_CONTROL_TRACKING;
    p.omega_init = (gw_real)GW_PAPER_OMEGA;
    gw_control *c = NULL;
    gw_assert_ok(gw_control_create(&p, &h, &g, &c));
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, &g, NULL, NULL, &s));
    gw_assert_ok(gw_sim_set_controller(s, c));
    const double w1 = GW_PAPER_OMEGA, w2 = 3.5, ts = 100, dt = 0.01;
    double kend = 0, t_in = -1;
    for (int i = 0; i < 20000; ++i) {
        double tm = (i + 0.5) * dt;
        double th = tm < ts ? w1 * tm : w1 * ts + w2 * (tm - ts);
        gw_assert_ok(gw_sim_set_moment(s, (gw_real)(GW_PAPER_MOMENT * sin(th))));
        gw_assert_ok(gw_sim_step(s, 1));
        gw_control_status st;
        st.struct_size = sizeof st;
        gw_assert_ok(gw_control_get_status(c, &st));
        const double kt = ieps_of(&g) * (tm < ts ? w1 * w1 : w2 * w2);
        double err = fabs(st.stiffness / kt - 1);
        if (tm > ts) {
            if (err <= 0.01 && t_in < 0) t_in = tm - ts;
            if (err > 0.01) t_in = -1;
        }
        kend = st.stiffness;
    }
    print_message("step 4.31 -> 3.5 rad/s: k within 1 %% of %.3f from %.2f s (%.1f periods) after the step; "
                  "final k %.4f\n",
                  ieps_of(&g) * w2 * w2, t_in, t_in * w2 / (2 * GW_PI), kend);
    assert_true(t_in > 0 && t_in < 40 * 2 * GW_PI / w2);
    gw_sim_free(s);
    gw_control_free(c);
}

static void test_bad_inputs(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    gw_control_params p, q;
    gw_assert_status(gw_control_params_init(NULL), GW_EINVAL);
    gw_assert_ok(gw_control_params_init(&p));
    gw_assert_ok(gw_control_params_check(&p));
    gw_assert_status(gw_control_params_check(NULL), GW_EINVAL);
#define BAD(field, value, status)                                   \
    do {                                                            \
        q = p;                                                      \
        q.field = value;                                            \
        gw_assert_status(gw_control_params_check(&q), status);      \
    } while (0)
    BAD(struct_size, 3, GW_EINVAL);
    BAD(mode, (gw_control_mode)7, GW_EINVAL);
    BAD(source, (gw_control_source)7, GW_EINVAL);
    BAD(stiffness, (gw_real)NAN, GW_ENONFINITE);
    BAD(stiffness, (gw_real)INFINITY, GW_ENONFINITE);
    BAD(damping, -1, GW_EINVAL);
    BAD(damping, (gw_real)NAN, GW_ENONFINITE);
    BAD(torque_max, 0, GW_EINVAL);
    BAD(torque_max, (gw_real)NAN, GW_ENONFINITE);
    BAD(power_max, -5, GW_EINVAL);
    BAD(power_max, (gw_real)NAN, GW_ENONFINITE);
    BAD(precession_limit, 0, GW_EINVAL);
    BAD(precession_limit, (gw_real)NAN, GW_ENONFINITE);
    BAD(limit_onset, 1, GW_EINVAL);
    BAD(limit_onset, -0.1f, GW_EINVAL);
    BAD(limit_gain, -1, GW_EINVAL);
    BAD(omega_min, 0, GW_EINVAL);
    BAD(omega_max, 0.1f, GW_EINVAL);
    BAD(half_periods, 0, GW_EINVAL);
    BAD(half_periods, 7, GW_EINVAL);
    BAD(half_periods, GW_CONTROL_MAX_HALF_PERIODS + 2, GW_EINVAL);
    BAD(hysteresis, -0.1f, GW_EINVAL);
    BAD(hysteresis, 3, GW_EINVAL);
    BAD(rms_time, 0, GW_EINVAL);
    BAD(frequency_time, -1, GW_EINVAL);
    BAD(amplitude_time, 0, GW_EINVAL);
    BAD(damping_scale, 0, GW_EINVAL);
    BAD(describing_function, 2, GW_EINVAL);
    BAD(df_min, 0, GW_EINVAL);
    BAD(df_min, 1.5f, GW_EINVAL);
    BAD(omega_init, (gw_real)NAN, GW_ENONFINITE);
    BAD(mode, GW_CONTROL_TRACKING, GW_EINVAL); /* omega_init unset */
#undef BAD
    gw_control *c = (gw_control *)&q, *c0 = c;
    size_t bytes = 0;
    gw_assert_status(gw_control_create(NULL, NULL, &g, &c), GW_EINVAL);
    gw_assert_status(gw_control_create(&p, NULL, NULL, &c), GW_EINVAL);
    gw_assert_status(gw_control_create(&p, NULL, &g, NULL), GW_EINVAL);
    gw_gyro_params gb = g;
    gb.spin_inertia = -1;
    gw_assert_status(gw_control_create(&p, NULL, &gb, &c), GW_EINVAL);
    gw_hull_params hb = h;
    hb.inertia = (gw_real)NAN;
    gw_assert_status(gw_control_create(&p, &hb, &g, &c), GW_ENONFINITE);
    q = p;
    q.mode = GW_CONTROL_TRACKING;
    q.omega_init = 4;
    gw_assert_status(gw_control_create(&q, NULL, &g, &c), GW_EINVAL); /* TRACKING needs a hull */
    assert_true(c == c0);
    gw_assert_status(gw_control_workspace_size(&p, NULL, &g, NULL), GW_EINVAL);
    gw_assert_status(gw_control_workspace_size(NULL, NULL, &g, &bytes), GW_EINVAL);
    gw_assert_ok(gw_control_workspace_size(&q, &h, &g, &bytes));
    static unsigned char mem[8192] __attribute__((aligned(GW_CONTROL_ALIGN)));
    assert_true(bytes <= sizeof mem - 1);
    gw_assert_status(gw_control_init_static(&q, &h, &g, mem + 1, bytes, &c), GW_EINVAL);
    gw_assert_status(gw_control_init_static(&q, &h, &g, mem, bytes - 1, &c), GW_ENOMEM);
    gw_assert_status(gw_control_init_static(&q, &h, &g, NULL, bytes, &c), GW_EINVAL);
    assert_true(c == c0);

    /* static placement with no heap at all */
    gw_alloc_reset();
    gw_alloc_set_fail(1);
    gw_assert_ok(gw_control_init_static(&q, &h, &g, mem, bytes, &c));
    gw_alloc_set_fail(0);
    assert_true(gw_alloc_count() == 0);
    gw_real T = 123;
    gw_assert_status(gw_control_update(NULL, 0, 0, 0, 0, &T), GW_EINVAL);
    gw_assert_status(gw_control_update(c, 0, 0, 0, 0, NULL), GW_EINVAL);
    gw_assert_ok(gw_control_update(c, 1, 0.1f, 0.2f, 0.3f, &T));
    gw_control_status s0, s1;
    s0.struct_size = s1.struct_size = sizeof s0;
    gw_assert_ok(gw_control_get_status(c, &s0));
    T = 123;
    gw_assert_status(gw_control_update(c, 1, 0.1f, 0.2f, 0.3f, &T), GW_EINVAL);   /* t not increasing */
    gw_assert_status(gw_control_update(c, 0.5f, 0.1f, 0.2f, 0.3f, &T), GW_EINVAL);
    gw_assert_status(gw_control_update(c, 2, (gw_real)NAN, 0.2f, 0.3f, &T), GW_ENONFINITE);
    gw_assert_status(gw_control_update(c, 2, 0.1f, (gw_real)INFINITY, 0.3f, &T), GW_ENONFINITE);
    gw_assert_status(gw_control_update(c, 2, 0.1f, 0.2f, (gw_real)NAN, &T), GW_ENONFINITE); /* pitch source */
    gw_assert_status(gw_control_update(c, (gw_real)NAN, 0.1f, 0.2f, 0.3f, &T), GW_ENONFINITE);
    assert_true(T == 123);
    gw_assert_ok(gw_control_get_status(c, &s1));
    assert_true(memcmp(&s0, &s1, sizeof s0) == 0); /* failing calls changed nothing */
    gw_assert_status(gw_control_torque(NULL, 0, 0, &T), GW_EINVAL);
    gw_assert_status(gw_control_torque(c, 0, 0, NULL), GW_EINVAL);
    gw_assert_status(gw_control_torque(c, (gw_real)NAN, 0, &T), GW_ENONFINITE);
    s1.struct_size = 1;
    gw_assert_status(gw_control_get_status(c, &s1), GW_EINVAL);
    gw_assert_status(gw_control_get_status(NULL, &s0), GW_EINVAL);
    gw_assert_status(gw_control_get_status(c, NULL), GW_EINVAL);
    gw_assert_status(gw_control_reset(NULL), GW_EINVAL);
    gw_assert_ok(gw_control_reset(c));
    gw_assert_ok(gw_control_update(c, 0, 0.1f, 0.2f, 0.3f, &T)); /* any t after reset */
    gw_control_free(c); /* static: left alone */
    gw_control_free(NULL);
    gw_assert_ok(gw_control_torque(c, 0, 0, &T));

    /* heap creation failure */
    gw_alloc_set_fail(1);
    c = c0;
    gw_assert_status(gw_control_create(&p, NULL, &g, &c), GW_ENOMEM);
    gw_alloc_set_fail(0);
    assert_true(c == c0);

    /* sim attachment */
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_sim *s = NULL, *sh = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, &g, NULL, NULL, &s));
    gw_assert_ok(gw_sim_create(&sp, &h, NULL, NULL, NULL, &sh));
    gw_assert_status(gw_sim_set_controller(NULL, NULL), GW_EINVAL);
    gw_assert_status(gw_sim_set_controller(s, (gw_control *)&q), GW_ESTATE);
    gw_control *ch = NULL;
    gw_assert_ok(gw_control_create(&p, NULL, &g, &ch));
    gw_assert_status(gw_sim_set_controller(sh, ch), GW_ESTATE);
    gw_assert_ok(gw_sim_set_controller(s, ch));
    gw_assert_ok(gw_sim_step(s, 10));
    gw_assert_ok(gw_control_update(ch, 100, 0, 0, 0, &T)); /* updated elsewhere, later */
    gw_assert_status(gw_sim_step(s, 1), GW_ESTATE);
    gw_assert_ok(gw_sim_reset(s)); /* resets the controller too */
    gw_assert_ok(gw_sim_step(s, 1));
    gw_assert_ok(gw_sim_set_controller(s, NULL));
    gw_sim_free(s);
    gw_sim_free(sh);
    gw_control_free(ch);
}

/* The precession-amplitude estimate is a first-order low pass discretised
 * exactly (control.c: alpha = 1 - exp(-dt / tau)): held at a constant eps
 * from an empty estimator, its eps0^2 / 2 follows the continuous step
 * response eps^2 (1 - exp(-t / tau)) at every sample, however coarse the
 * tick (dt = tau / 5 here: the forward-Euler alpha = dt / tau is off by 9 %
 * after one tick). The first sample only starts the clock (its dt unused). */
static void test_amplitude_filter_exact(void **state)
{
    (void)state;
    gw_gyro_params g;
    gw_paper_gyro(&g);
    gw_control_params p;
    gw_assert_ok(gw_control_params_init(&p));
    p.stiffness = 28;
    p.damping = 40;
    p.amplitude_time = 0.5;
    gw_control *c = NULL;
    gw_assert_ok(gw_control_create(&p, NULL, &g, &c));
    const double e = 0.3, dt = 0.1;
    gw_real T = 0;
    for (int n = 0; n <= 20; ++n) {
        gw_assert_ok(gw_control_update_dt(c, (gw_real)dt, (gw_real)e, (gw_real)0.2, (gw_real)NAN, &T));
        gw_control_status st;
        memset(&st, 0, sizeof st);
        st.struct_size = sizeof st;
        gw_assert_ok(gw_control_get_status(c, &st));
        const double want = sqrt(2 * e * e * (1 - exp(-n * dt / 0.5)));
        gw_assert_near(st.precession_amplitude, want, GW_TOL(1e-12, 1e-5), GW_TOL(1e-15, 1e-6));
    }
    gw_control_free(c);
}

/* The reactive term (reactive_scale kappa > 0): k = I_eps w^2 - kappa H^2
 * w X_h / |Z_h|^2 at the initial frequency (no crossing yet), never below
 * zero (control.h reactive_scale: bounded below by 0). Z_h from the
 * hull's own frequency response as zh_mag; kappa = 1 over a frequency
 * sweep of the paper hull: below its resonance X_h < 0 raises k, above it
 * (5 and 6 rad/s) the reactive term exceeds I_eps w^2 and k is held at 0. */
static void test_reactive_stiffness_clamped(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    const double H = g.spin_inertia * g.spin_speed, ie = ieps_of(&g);
    const double ws[] = {0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 12.0};
    int clamped = 0, raised = 0;
    for (size_t i = 0; i < sizeof ws / sizeof ws[0]; ++i) {
        const double w = ws[i];
        gw_control_params p;
        gw_assert_ok(gw_control_params_init(&p));
        p.mode = GW_CONTROL_TRACKING;
        p.omega_init = (gw_real)w;
        p.reactive_scale = 1;
        gw_control *c = NULL;
        gw_assert_ok(gw_control_create(&p, &h, &g, &c));
        /* Z_h = (1/H(jw)) / (jw) + jw I_a, as zh_mag */
        gw_real re = 0, im = 0;
        gw_assert_ok(gw_hull_response(&h, (gw_real)w, &re, &im));
        const double d = (double)re * re + (double)im * im, inv_re = re / d, inv_im = -im / d;
        const double zr = inv_im / w, zi = -inv_re / w + w * (g.transverse_inertia + g.gimbal_inertia[1]);
        const double react = H * H * w * zi / (zr * zr + zi * zi);
        const double kk = ie * w * w - react, want = kk > 0 ? kk : 0;
        gw_control_status st;
        memset(&st, 0, sizeof st);
        st.struct_size = sizeof st;
        gw_assert_ok(gw_control_get_status(c, &st));
        print_message("w %.1f: I_eps w^2 %.4g, reactive %.4g, k %.6g (want %.6g)\n", w, ie * w * w, react,
                      (double)st.stiffness, want);
        gw_assert_near(st.stiffness, want, 0, GW_TOL(1e-10, 1e-5) * (ie * w * w + fabs(react)));
        assert_true(st.stiffness >= 0);
        gw_real T = 0;
        gw_assert_ok(gw_control_torque(c, (gw_real)0.2, 0, &T));
        gw_assert_near(T, -0.2 * want, 0, GW_TOL(1e-10, 1e-5) * (ie * w * w + fabs(react)));
        clamped += kk < 0;
        raised += react < 0;
        gw_control_free(c);
    }
    assert_true(clamped >= 1 && raised >= 1); /* both sides of the resonance */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_df_ratio),
        cmocka_unit_test(test_alone_documented_torque),
        cmocka_unit_test(test_converges_regular),
        cmocka_unit_test(test_follows_step),
        cmocka_unit_test(test_bad_inputs),
        cmocka_unit_test(test_amplitude_filter_exact),
        cmocka_unit_test(test_reactive_stiffness_clamped),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
