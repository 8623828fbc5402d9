/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Equivalent linearisation of the hull's quadratic damping (physics.md
 * section 10): gw_linear_response_drag and gw_linear_sea_response_drag
 * against a time-domain integration of the LINEAR pitch-only model with
 * b_q |delta'| delta' written here (RK4 of hull + radiation state space +
 * gimbal; not gw_sim, which gets its drag from another branch), in a regular
 * wave (steady first harmonic) and an irregular sea (long-run statistics);
 * the fixed point property; b_q = 0 bit-identical to the plain functions;
 * argument checks. The six-DOF counterpart. Last, the regular-wave rule
 * against gw_sim itself with drag (gw_sim_set_quadratic_damping) and the
 * pitch-mask gw_body_sim with the same drag, which equals gw_sim (1e-12).
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gyrowec/analysis.h>
#include <gyrowec/body_analysis.h>
#include <gyrowec/body.h>
#include <gyrowec/sea.h>
#include <gyrowec/sim.h>

#define PI 3.14159265358979323846

/* ---- the time-domain reference -------------------------------------------------------- */
typedef struct pitch_model {
    double m, b_v, b_q, g;      /* M = I_h + A_inf + I + I_gy, b_v, b_q, G */
    const gw_radiation *rad;
    double h, ieps, k, c;       /* gyro momentum, I_eps, PTO */
    const gw_wave_component *wave;
    size_t nwave;
} pitch_model;

/* z = (delta, delta', eps, eps', x_rad...) */
static void pitch_rhs(const pitch_model *p, double t, const double *z, double *dz)
{
    const size_t n = p->rad->order;
    double mu = 0.0, f = 0.0;
    size_t i, j;
    for (i = 0; i < n; ++i) mu += (double)p->rad->c[i] * z[4 + i];
    for (i = 0; i < p->nwave; ++i)
        f += (double)p->wave[i].amplitude * cos((double)p->wave[i].omega * t + (double)p->wave[i].phase);
    dz[0] = z[1];
    dz[1] = (f - mu - p->b_v * z[1] - p->b_q * fabs(z[1]) * z[1] - p->g * z[0] + p->h * z[3]) / p->m;
    dz[2] = z[3];
    dz[3] = (-p->k * z[2] - p->c * z[3] - p->h * z[1]) / p->ieps;
    for (i = 0; i < n; ++i) {
        double a = (double)p->rad->b[i] * z[1];
        for (j = 0; j < n; ++j) a += (double)p->rad->a[i * n + j] * z[4 + j];
        dz[4 + i] = a;
    }
}

static void pitch_rk4(const pitch_model *p, double t, double *z, double h)
{
    enum { NZ = 4 + GW_MAX_RAD_ORDER };
    double k1[NZ], k2[NZ], k3[NZ], k4[NZ], y[NZ] = {0};
    const size_t nz = 4 + p->rad->order;
    size_t i;
    pitch_rhs(p, t, z, k1);
    for (i = 0; i < nz; ++i) y[i] = z[i] + 0.5 * h * k1[i];
    pitch_rhs(p, t + 0.5 * h, y, k2);
    for (i = 0; i < nz; ++i) y[i] = z[i] + 0.5 * h * k2[i];
    pitch_rhs(p, t + 0.5 * h, y, k3);
    for (i = 0; i < nz; ++i) y[i] = z[i] + h * k3[i];
    pitch_rhs(p, t + h, y, k4);
    for (i = 0; i < nz; ++i) z[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

static pitch_model model_of(const gw_hull_params *hull, const gw_gyro_params *g, const gw_pto_params *pto,
                            double b_q, const gw_wave_component *w, size_t nw)
{
    pitch_model p;
    p.m = (double)hull->inertia + (double)hull->a_inf + (double)g->transverse_inertia + (double)g->gimbal_inertia[1];
    p.b_v = (double)hull->linear_damping, p.b_q = b_q, p.g = (double)hull->restoring;
    p.rad = &hull->radiation;
    p.h = (double)g->spin_inertia * (double)g->spin_speed;
    p.ieps = (double)g->transverse_inertia + (double)g->gimbal_inertia[0];
    p.k = (double)pto->stiffness, p.c = (double)pto->damping;
    p.wave = w, p.nwave = nw;
    return p;
}

/* the paper's hull and gyro, the tuned PTO at 4.31 rad/s, b_q = 20000 N m s^2/rad^2
   (extra damping of the order of the radiation damping at the motion reached) */
#define BQ 20000.0
static void paper_case(gw_hull_params *h, gw_gyro_params *g, gw_pto_params *pto)
{
    gw_linear_optimum o = {.struct_size = sizeof o};
    gw_paper_hull(h);
    gw_paper_gyro(g);
    gw_pto_params_init(pto);
    gw_assert_ok(gw_linear_optimize(h, g, GW_PAPER_OMEGA, GW_PAPER_MOMENT, INFINITY, &o));
    pto->stiffness = (gw_real)o.k_resonant;
    pto->damping = (gw_real)o.c_tuned;
}

/* regular wave: steady first harmonic of delta and eps, and the mean PTO power,
   over the last 60 periods of 400 (dt = T / 400) */
static void td_regular(const pitch_model *p, double w, double *pitch, double *prec, double *power, double *h3)
{
    const double T = 2.0 * PI / w, dt = T / 400.0;
    const long nper = 400, nlast = 60, spp = 400;
    double z[4 + GW_MAX_RAD_ORDER] = {0}, t = 0.0, pw = 0.0;
    gw_sine_fit fd, fe, fd3;
    double a, b;
    long i;
    gw_sine_fit_init(&fd), gw_sine_fit_init(&fe), gw_sine_fit_init(&fd3);
    for (i = 0; i < nper * spp; ++i) {
        pitch_rk4(p, t, z, dt);
        t = (double)(i + 1) * dt;
        if (i >= (nper - nlast) * spp) {
            gw_sine_fit_add(&fd, w, t, z[0]);
            gw_sine_fit_add(&fe, w, t, z[2]);
            gw_sine_fit_add(&fd3, 3.0 * w, t, z[0]);
            pw += p->c * z[3] * z[3];
        }
    }
    gw_sine_fit_solve(&fd, &a, &b, NULL);
    *pitch = hypot(a, b);
    gw_sine_fit_solve(&fe, &a, &b, NULL);
    *prec = hypot(a, b);
    gw_sine_fit_solve(&fd3, &a, &b, NULL);
    *h3 = hypot(a, b);
    *power = pw / (double)(nlast * spp);
}

static void test_regular_vs_time_domain(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params pto;
    gw_linear_result r = {.struct_size = sizeof r}, r0 = r;
    gw_wave_component wc = gw_paper_component();
    double b_eq = 0.0, pitch, prec, power, h3, pitch0, prec0, power0, h30;
    paper_case(&h, &g, &pto);
    gw_assert_ok(gw_linear_response_drag(&h, &g, &pto, GW_PAPER_OMEGA, GW_PAPER_MOMENT, BQ, &r, &b_eq));
    gw_assert_ok(gw_linear_response(&h, &g, &pto, GW_PAPER_OMEGA, GW_PAPER_MOMENT, &r0));
    {
        const pitch_model p = model_of(&h, &g, &pto, BQ, &wc, 1), p0 = model_of(&h, &g, &pto, 0.0, &wc, 1);
        td_regular(&p, GW_PAPER_OMEGA, &pitch, &prec, &power, &h3);
        td_regular(&p0, GW_PAPER_OMEGA, &pitch0, &prec0, &power0, &h30);
    }
    print_message("  b_eq %.1f N m s/rad; linear: pitch %.5f prec %.5f P %.2f W; time domain: pitch %.5f "
                  "prec %.5f P %.2f W (3rd harmonic %.2e rad)\n  without drag: linear P %.2f W, time domain %.2f W\n",
                  b_eq, r.pitch_amp, r.precession_amp, r.mean_power, pitch, prec, power, h3, r0.mean_power, power0);
    /* the time-domain model without drag is the linear one (the integration's own error) */
    gw_assert_near(power0, r0.mean_power, 1e-4, 0.0);
    gw_assert_near(pitch0, r0.pitch_amp, 1e-4, 0.0);
    /* with drag: the first-harmonic balance is what the rule imposes; what it
       leaves out is the drag force's third harmonic, which drives a third
       harmonic of the pitch of 0.34 % of the fundamental here and feeds back on
       the fundamental at second order. Measured: pitch 1e-4, precession 1.6e-4,
       power 4e-4 relative; bounds 2e-3, 2e-3, 4e-3 (below h3 / pitch). */
    assert_true(h3 < 0.01 * pitch);
    gw_assert_near(r.pitch_amp, pitch, 2e-3, 0.0);
    gw_assert_near(r.precession_amp, prec, 2e-3, 0.0);
    gw_assert_near(r.mean_power, power, 4e-3, 0.0);
    /* and drag matters here: far more than that error (-34 % of the power) */
    assert_true(r0.mean_power > 1.3 * r.mean_power);
}

static void test_fixed_point(void **state)
{
    (void)state;
    gw_hull_params h, h2;
    gw_gyro_params g;
    gw_pto_params pto;
    gw_linear_result r = {.struct_size = sizeof r}, r2 = r;
    double b_eq = 0.0;
    paper_case(&h, &g, &pto);
    h.linear_damping = 300.0;
    gw_assert_ok(gw_linear_response_drag(&h, &g, &pto, 4.0, GW_PAPER_MOMENT, BQ, &r, &b_eq));
    gw_assert_near(b_eq, 300.0 + 8.0 / (3.0 * PI) * BQ * 4.0 * r.pitch_amp, 1e-11, 0.0);
    h2 = h;
    h2.linear_damping = (gw_real)b_eq;
    gw_assert_ok(gw_linear_response(&h2, &g, &pto, 4.0, GW_PAPER_MOMENT, &r2));
    gw_assert_near(r.pitch_amp, r2.pitch_amp, 1e-14, 0.0);
    gw_assert_near(r.mean_power, r2.mean_power, 1e-14, 0.0);
    /* very strong drag still converges (b_eq >> radiation) and the amplitude falls
       like F / (b_eq w) ~ sqrt(F / b_q) / w */
    {
        double b1, b2;
        gw_linear_result ra = r, rb = r;
        gw_assert_ok(gw_linear_response_drag(&h, &g, &pto, GW_PAPER_OMEGA, GW_PAPER_MOMENT, 1e8, &ra, &b1));
        gw_assert_ok(gw_linear_response_drag(&h, &g, &pto, GW_PAPER_OMEGA, GW_PAPER_MOMENT, 4e8, &rb, &b2));
        gw_assert_near(ra.pitch_amp / rb.pitch_amp, 2.0, 0.02, 0.0);
    }
}

static void test_zero_is_bit_identical(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params pto;
    gw_linear_result r = {.struct_size = sizeof r}, r0 = r;
    gw_linear_sea_result s = {.struct_size = sizeof s}, s0 = s;
    gw_sea_params sp;
    gw_wave_component comp[64];
    gw_wave wave;
    double b_eq = -1.0;
    paper_case(&h, &g, &pto);
    h.linear_damping = 123.0;
    gw_assert_ok(gw_linear_response_drag(&h, &g, &pto, 3.7, 5000.0, 0.0, &r, &b_eq));
    gw_assert_ok(gw_linear_response(&h, &g, &pto, 3.7, 5000.0, &r0));
    assert_memory_equal(&r, &r0, sizeof r);
    assert_true(b_eq == 123.0);
    gw_sea_params_init(&sp);
    sp.hs = 1.0, sp.tp = 1.6, sp.components = 64;
    gw_assert_ok(gw_sea_wave(&sp, NULL, comp, 64, &wave));
    for (int i = 0; i < 64; ++i) comp[i].amplitude *= (gw_real)20000.0;
    b_eq = -1.0;
    gw_assert_ok(gw_linear_sea_response_drag(&h, &g, &pto, &wave, 0.0, &s, &b_eq));
    gw_assert_ok(gw_linear_sea_response(&h, &g, &pto, &wave, &s0));
    assert_memory_equal(&s, &s0, sizeof s);
    assert_true(b_eq == 123.0);
}

/* irregular sea: the statistical rule against a long time-domain run (2 x 1200 s
   after 100 s of start-up, 64 components; the run's own sampling error is
   checked on the run without drag, where linear theory is exact) */
static void test_sea_vs_time_domain(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params pto;
    gw_linear_sea_result s = {.struct_size = sizeof s}, s0 = s;
    gw_sea_params sp;
    gw_wave_component comp[64];
    gw_wave wave;
    double b_eq = 0.0, res[2][3];
    int pass;
    paper_case(&h, &g, &pto);
    gw_sea_params_init(&sp);
    sp.hs = 1.0, sp.tp = 2.0 * PI / GW_PAPER_OMEGA, sp.components = 64, sp.seed = 7;
    gw_assert_ok(gw_sea_wave(&sp, NULL, comp, 64, &wave));
    for (int i = 0; i < 64; ++i) comp[i].amplitude *= (gw_real)(2.0 * GW_PAPER_MOMENT); /* flat RAO */
    gw_assert_ok(gw_linear_sea_response_drag(&h, &g, &pto, &wave, BQ, &s, &b_eq));
    gw_assert_ok(gw_linear_sea_response(&h, &g, &pto, &wave, &s0));
    for (pass = 0; pass < 2; ++pass) {
        const pitch_model p = model_of(&h, &g, &pto, pass ? BQ : 0.0, comp, 64);
        double z[4 + GW_MAX_RAD_ORDER] = {0}, t = 0.0, pw = 0.0, d2 = 0.0, e2 = 0.0;
        const double dt = 0.005;
        long i, nrec = 0;
        for (i = 0; i < 500000; ++i) {
            pitch_rk4(&p, t, z, dt);
            t = (double)(i + 1) * dt;
            if (t > 100.0) {
                pw += p.c * z[3] * z[3], d2 += z[0] * z[0], e2 += z[2] * z[2];
                ++nrec;
            }
        }
        res[pass][0] = pw / (double)nrec, res[pass][1] = sqrt(d2 / (double)nrec), res[pass][2] = sqrt(e2 / (double)nrec);
    }
    print_message("  b_eq %.1f; linear P %.2f W pitch rms %.5f; time domain P %.2f W pitch rms %.5f\n"
                  "  without drag: linear P %.2f W, time domain %.2f W\n",
                  b_eq, s.mean_power, s.pitch_rms, res[1][0], res[1][1], s0.mean_power, res[0][0]);
    /* the record reproduces the linear statistics without drag (sampling error) */
    gw_assert_near(res[0][0], s0.mean_power, 0.01, 0.0);
    gw_assert_near(res[0][1], s0.pitch_rms, 0.01, 0.0);
    /* with drag: statistical linearisation (Gaussian response assumed; the drag
       makes it slightly non-Gaussian). Measured: power -1.4 %, pitch RMS -0.8 %
       against a sampling error of 0.25 % (the run without drag); bound 3 % */
    gw_assert_near(s.mean_power, res[1][0], 0.03, 0.0);
    gw_assert_near(s.pitch_rms, res[1][1], 0.03, 0.0);
    gw_assert_near(s.precession_rms, res[1][2], 0.03, 0.0);
    assert_true(s0.mean_power > 1.2 * s.mean_power);
}

static void test_arguments(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params pto;
    gw_linear_result r, fill;
    gw_linear_sea_result s = {.struct_size = sizeof s};
    gw_wave wave = {0, NULL};
    double b_eq = 7.0;
    paper_case(&h, &g, &pto);
    memset(&fill, 0x5A, sizeof fill);
    fill.struct_size = sizeof fill;
    r = fill;
    gw_assert_status(gw_linear_response_drag(&h, &g, &pto, 4.0, 1.0, -1.0, &r, &b_eq), GW_EINVAL);
    gw_assert_status(gw_linear_response_drag(&h, &g, &pto, 4.0, 1.0, NAN, &r, &b_eq), GW_ENONFINITE);
    gw_assert_status(gw_linear_response_drag(&h, &g, &pto, 4.0, 1.0, INFINITY, &r, &b_eq), GW_ENONFINITE);
    gw_assert_status(gw_linear_response_drag(NULL, &g, &pto, 4.0, 1.0, 1.0, &r, &b_eq), GW_EINVAL);
    gw_assert_status(gw_linear_response_drag(&h, &g, &pto, 4.0, 1.0, 1.0, NULL, &b_eq), GW_EINVAL);
    gw_assert_status(gw_linear_response_drag(&h, &g, &pto, -4.0, 1.0, 1.0, &r, &b_eq), GW_EINVAL);
    gw_assert_status(gw_linear_response_drag(&h, &g, &pto, 4.0, NAN, 1.0, &r, &b_eq), GW_ENONFINITE);
    assert_memory_equal(&r, &fill, sizeof r);
    assert_true(b_eq == 7.0);
    gw_assert_status(gw_linear_sea_response_drag(&h, &g, &pto, &wave, -1.0, &s, &b_eq), GW_EINVAL);
    gw_assert_status(gw_linear_sea_response_drag(&h, &g, &pto, NULL, 1.0, &s, &b_eq), GW_EINVAL);
    assert_true(b_eq == 7.0);
    /* no wave: no motion, b_eq = b_v */
    gw_assert_ok(gw_linear_sea_response_drag(&h, &g, &pto, &wave, 1.0, &s, &b_eq));
    assert_true(b_eq == (double)h.linear_damping);
    /* b_eq may be NULL */
    r.struct_size = sizeof r;
    gw_assert_ok(gw_linear_response_drag(&h, &g, &pto, 4.0, 1.0, 1.0, &r, NULL));
}

/* ---- six DOF ---------------------------------------------------------------------------- */
/* the paper's hull as a pitch-mask body with its radiation on DOF 5 */
typedef struct body_case {
    gw_body_params b;
    gw_real ra[16], rb[24], rc[24];
    gw_radiation_mimo rm;
} body_case;

static void body_of(const gw_hull_params *h, body_case *bc)
{
    memset(bc, 0, sizeof *bc);
    gw_body_params_init(&bc->b);
    bc->b.mass[28] = h->inertia;
    bc->b.a_inf[28] = h->a_inf;
    bc->b.restoring[28] = h->restoring;
    bc->b.damping[28] = h->linear_damping;
    for (int i = 0; i < 16; ++i) bc->ra[i] = h->radiation.a[i];
    for (int k = 0; k < 4; ++k) {
        bc->rb[k * 6 + 4] = h->radiation.b[k];
        bc->rc[4 * 4 + k] = h->radiation.c[k];
    }
    bc->rm = (gw_radiation_mimo){sizeof bc->rm, 4, bc->ra, bc->rb, bc->rc};
    bc->b.radiation = &bc->rm;
}

/* the pitch-mask body with one unit on the identity mount is the pitch-only model:
   the same fixed point (regular and irregular) */
static void test_body_pitch_equals_pitch_only(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params pto;
    gw_unit_params u;
    body_case bc;
    const double bq6[6] = {0, 0, 0, 0, BQ, 0};
    paper_case(&h, &g, &pto);
    h.linear_damping = 150.0;
    body_of(&h, &bc);
    gw_unit_params_init(&u);
    u.gyro = &g, u.pto = &pto;
    for (double w = 3.0; w < 6.0; w += 0.61) {
        gw_linear_result lr = {.struct_size = sizeof lr};
        gw_body_linear_result br;
        const double fre[6] = {0, 0, 0, 0, GW_PAPER_MOMENT, 0}, fim[6] = {0, 0, 0, 0, 0, 0};
        double beq = 0.0, beq6[6];
        memset(&br, 0, sizeof br);
        br.struct_size = sizeof br;
        gw_assert_ok(gw_linear_response_drag(&h, &g, &pto, w, GW_PAPER_MOMENT, BQ, &lr, &beq));
        gw_assert_ok(gw_body_linear_response_drag(&bc.b, &u, 1, w, fre, fim, bq6, &br, beq6));
        gw_assert_near(hypot(br.x_re[4], br.x_im[4]), lr.pitch_amp, 1e-9, 0);
        gw_assert_near(br.mean_power, lr.mean_power, 1e-9, 0);
        gw_assert_near(beq6[4], beq, 1e-9, 0);
        assert_true(beq6[0] == 0.0);
    }
    {
        gw_sea_params sp;
        gw_wave_component comp[48];
        gw_wave wave;
        gw_real om[48], amp[6 * 48] = {0}, ph[6 * 48] = {0};
        gw_body_wave bw;
        gw_linear_sea_result sr = {.struct_size = sizeof sr};
        double beq = 0.0, beq6[6], power = 0.0, up[1] = {0.0};
        gw_sea_params_init(&sp);
        sp.hs = 1.0, sp.tp = 1.5, sp.components = 48;
        gw_assert_ok(gw_sea_wave(&sp, NULL, comp, 48, &wave));
        for (int i = 0; i < 48; ++i) {
            comp[i].amplitude *= (gw_real)(2.0 * GW_PAPER_MOMENT);
            om[i] = comp[i].omega;
            amp[6 * i + 4] = (gw_real)fabs((double)comp[i].amplitude);
            ph[6 * i + 4] = comp[i].phase;
        }
        bw = (gw_body_wave){sizeof bw, 48, om, amp, ph};
        gw_assert_ok(gw_linear_sea_response_drag(&h, &g, &pto, &wave, BQ, &sr, &beq));
        gw_assert_ok(gw_body_linear_sea_power_drag(&bc.b, &u, 1, &bw, bq6, up, &power, beq6));
        gw_assert_near(power, sr.mean_power, 1e-9, 0);
        gw_assert_near(up[0], power, 1e-15, 0);
        gw_assert_near(beq6[4], beq, 1e-9, 0);
    }
}

/* heave and pitch coupled (off-diagonal mass and restoring), drag on both: the
   fixed point holds per DOF, b_q = 0 is the plain response bit for bit, bad input */
static void test_body_coupled(void **state)
{
    (void)state;
    gw_body_params b;
    gw_body_linear_result r, r0, fill;
    const double fre[6] = {0, 0, 3e4, 0, 2e4, 0}, fim[6] = {0, 0, 0, 0, 5e3, 0};
    const double bq[6] = {0, 0, 8e4, 0, 3e4, 0}, zero[6] = {0, 0, 0, 0, 0, 0}, bad[6] = {0, 0, -1, 0, 0, 0};
    const double nanq[6] = {0, NAN, 0, 0, 0, 0};
    double beq[6], w = 1.3;
    gw_body_params_init(&b);
    b.dof_mask = GW_DOF_HEAVE | GW_DOF_PITCH;
    b.mass[14] = 2e4, b.mass[28] = 5e4, b.mass[16] = b.mass[26] = 3e3;
    b.a_inf[14] = 1e4, b.a_inf[28] = 2e4;
    b.restoring[14] = 6e4, b.restoring[28] = 1.2e5, b.restoring[16] = b.restoring[26] = 5e3;
    b.damping[14] = 2e3, b.damping[28] = 4e3;
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    r0 = r;
    gw_assert_ok(gw_body_linear_response_drag(&b, NULL, 0, w, fre, fim, bq, &r, beq));
    gw_assert_near(beq[2], 2e3 + 8.0 / (3.0 * PI) * bq[2] * w * hypot(r.x_re[2], r.x_im[2]), 1e-10, 0);
    gw_assert_near(beq[4], 4e3 + 8.0 / (3.0 * PI) * bq[4] * w * hypot(r.x_re[4], r.x_im[4]), 1e-10, 0);
    {
        gw_body_params b2 = b;
        gw_body_linear_result r2;
        memset(&r2, 0, sizeof r2);
        r2.struct_size = sizeof r2;
        b2.damping[14] = (gw_real)beq[2], b2.damping[28] = (gw_real)beq[4];
        gw_assert_ok(gw_body_linear_response(&b2, NULL, 0, w, fre, fim, &r2));
        gw_assert_near(r2.x_re[4], r.x_re[4], 1e-12, 1e-15);
        gw_assert_near(r2.x_im[2], r.x_im[2], 1e-12, 1e-15);
    }
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    gw_assert_ok(gw_body_linear_response_drag(&b, NULL, 0, w, fre, fim, zero, &r, beq));
    gw_assert_ok(gw_body_linear_response(&b, NULL, 0, w, fre, fim, &r0));
    assert_memory_equal(&r, &r0, sizeof r);
    assert_true(beq[2] == 2e3 && beq[4] == 4e3);
    /* drag on an inactive DOF is ignored */
    {
        const double off[6] = {5e4, 0, 0, 0, 0, 0};
        memset(&r, 0, sizeof r);
        r.struct_size = sizeof r;
        gw_assert_ok(gw_body_linear_response_drag(&b, NULL, 0, w, fre, fim, off, &r, NULL));
        assert_memory_equal(&r, &r0, sizeof r);
    }
    memset(&fill, 0x3C, sizeof fill);
    fill.struct_size = sizeof fill;
    r = fill;
    gw_assert_status(gw_body_linear_response_drag(&b, NULL, 0, w, fre, fim, bad, &r, beq), GW_EINVAL);
    gw_assert_status(gw_body_linear_response_drag(&b, NULL, 0, w, fre, fim, nanq, &r, beq), GW_ENONFINITE);
    gw_assert_status(gw_body_linear_response_drag(&b, NULL, 0, w, fre, fim, NULL, &r, beq), GW_EINVAL);
    gw_assert_status(gw_body_linear_response_drag(NULL, NULL, 0, w, fre, fim, bq, &r, beq), GW_EINVAL);
    assert_memory_equal(&r, &fill, sizeof r);
    {
        double p = 5.0;
        gw_body_wave bw = {sizeof bw, 0, NULL, NULL, NULL};
        gw_assert_status(gw_body_linear_sea_power_drag(&b, NULL, 0, &bw, bad, NULL, &p, NULL), GW_EINVAL);
        gw_assert_status(gw_body_linear_sea_power_drag(&b, NULL, 0, NULL, bq, NULL, &p, NULL), GW_EINVAL);
        assert_true(p == 5.0);
        gw_assert_ok(gw_body_linear_sea_power_drag(&b, NULL, 0, &bw, bq, NULL, &p, NULL));
        assert_true(p == 0.0);
    }
}

/* ---- against the library's simulators ----------------------------------------------- */
/* steady first harmonic of pitch and precession (last 60 of 400 periods, dt = T / 400)
   and the mean PTO power from the simulator's energy integral over those periods */
typedef struct td_steady {
    double pitch, prec, power, h3;
    double psamp;             /* mean of the sampled P_shaft over the window */
    double e_pto, e_drag;     /* the energy integrals at the end */
} td_steady;

static void steady_of(gw_sine_fit *fd, gw_sine_fit *fe, gw_sine_fit *f3, double w_pto, td_steady *o)
{
    double a, b;
    gw_sine_fit_solve(fd, &a, &b, NULL);
    o->pitch = hypot(a, b);
    gw_sine_fit_solve(fe, &a, &b, NULL);
    o->prec = hypot(a, b);
    gw_sine_fit_solve(f3, &a, &b, NULL);
    o->h3 = hypot(a, b);
    o->power = w_pto;
}

static void sim_regular(const gw_hull_params *h, const gw_gyro_params *g, const gw_pto_params *pto, double bq,
                        double w, td_steady *o)
{
    const double T = 2.0 * PI / w;
    const long nper = 400, nlast = 60, spp = 400;
    gw_wave_component wc = gw_paper_component();
    gw_wave wave = {1, &wc};
    gw_sim_params sp;
    gw_sim *sim = NULL;
    gw_sim_energy e0 = {.struct_size = sizeof e0}, e1 = e0;
    gw_sine_fit fd, fe, f3;
    double ps = 0.0;
    gw_sine_fit_init(&fd), gw_sine_fit_init(&fe), gw_sine_fit_init(&f3);
    gw_sim_params_init(&sp);
    sp.dt = (gw_real)(T / (double)spp);
    gw_assert_ok(gw_sim_create(&sp, h, g, pto, &wave, &sim));
    gw_assert_ok(gw_sim_set_quadratic_damping(sim, (gw_real)bq));
    gw_assert_ok(gw_sim_step(sim, (size_t)((nper - nlast) * spp)));
    gw_assert_ok(gw_sim_get_energy(sim, &e0));
    for (long i = 0; i < nlast * spp; ++i) {
        gw_sim_state x = {.struct_size = sizeof x};
        gw_assert_ok(gw_sim_step(sim, 1));
        gw_assert_ok(gw_sim_get_state(sim, &x));
        gw_sine_fit_add(&fd, w, (double)x.t, (double)x.pitch);
        gw_sine_fit_add(&fe, w, (double)x.t, (double)x.precession);
        gw_sine_fit_add(&f3, 3.0 * w, (double)x.t, (double)x.pitch);
        ps += (double)x.pto_power;
    }
    gw_assert_ok(gw_sim_get_energy(sim, &e1));
    gw_sim_free(sim);
    steady_of(&fd, &fe, &f3, ((double)e1.pto_energy - (double)e0.pto_energy) / ((double)nlast * T), o);
    o->psamp = ps / (double)(nlast * spp);
    o->e_pto = (double)e1.pto_energy, o->e_drag = (double)e1.drag_loss;
}

/* the same plant as a pitch-mask gw_body_sim (radiation on DOF 5, one unit on the
   identity mount), b_q on pitch only (and a value on an inactive DOF, ignored) */
static void body_regular(const gw_hull_params *h, const gw_gyro_params *g, const gw_pto_params *pto, double bq,
                         double w, td_steady *o)
{
    const double T = 2.0 * PI / w;
    const long nper = 400, nlast = 60, spp = 400;
    gw_wave_component wc = gw_paper_component();
    gw_real om[1] = {wc.omega}, amp[6] = {0, 0, 0, 0, wc.amplitude, 0}, ph[6] = {0, 0, 0, 0, wc.phase, 0};
    gw_body_wave bw = {sizeof bw, 1, om, amp, ph};
    gw_real bq6[6] = {0, 0, (gw_real)1e9, 0, (gw_real)bq, 0};
    body_case bc;
    gw_unit_params u;
    gw_sim_params sp;
    gw_body_sim *sim = NULL;
    gw_body_energy e0 = {.struct_size = sizeof e0}, e1 = e0;
    gw_sine_fit fd, fe, f3;
    double ps = 0.0;
    gw_sine_fit_init(&fd), gw_sine_fit_init(&fe), gw_sine_fit_init(&f3);
    body_of(h, &bc);
    bc.b.dof_mask = GW_DOF_PITCH;
    gw_unit_params_init(&u);
    u.gyro = g, u.pto = pto;
    gw_sim_params_init(&sp);
    sp.dt = (gw_real)(T / (double)spp);
    gw_assert_ok(gw_body_sim_create(&sp, &bc.b, &u, 1, &bw, &sim));
    gw_assert_ok(gw_body_sim_set_quadratic_damping(sim, bq6));
    gw_assert_ok(gw_body_sim_step(sim, (size_t)((nper - nlast) * spp)));
    gw_assert_ok(gw_body_sim_get_energy(sim, &e0));
    for (long i = 0; i < nlast * spp; ++i) {
        gw_body_state x = {.struct_size = sizeof x};
        gw_unit_state us = {.struct_size = sizeof us};
        gw_assert_ok(gw_body_sim_step(sim, 1));
        gw_assert_ok(gw_body_sim_get_state(sim, &x));
        gw_assert_ok(gw_body_sim_get_unit(sim, 0, &us));
        gw_sine_fit_add(&fd, w, (double)x.t, (double)x.x[4]);
        gw_sine_fit_add(&fe, w, (double)x.t, (double)us.precession);
        gw_sine_fit_add(&f3, 3.0 * w, (double)x.t, (double)x.x[4]);
        ps += (double)us.pto_power;
    }
    gw_assert_ok(gw_body_sim_get_energy(sim, &e1));
    assert_true(e1.drag_loss > 0.0);
    gw_body_sim_free(sim);
    steady_of(&fd, &fe, &f3, ((double)e1.pto_energy - (double)e0.pto_energy) / ((double)nlast * T), o);
    o->psamp = ps / (double)(nlast * spp);
    o->e_pto = (double)e1.pto_energy, o->e_drag = (double)e1.drag_loss;
}

/* Equivalent linearisation against gw_sim itself with drag (regular wave): the
   paper's case with the LINEAR gyro model (cos eps -> 1, so that the simulator
   integrates exactly the model the analysis linearises; the precession reaches
   1.15 rad), b_q = 20000. The steady first harmonic and the mean power of gw_sim
   against gw_linear_response_drag's b_eq response, within the method's known
   error: the describing function drops the third harmonic of the drag force, which
   drives a pitch third harmonic h3 (0.34 % of the fundamental here) and feeds back
   on the fundamental at second order, so the error is bounded by h3 / pitch, and
   the bounds (2e-3, 2e-3, 4e-3) are those of the independent RK4 reference above,
   which gw_sim must also match (same equations, same step; to 1e-6). The
   pitch-mask gw_body_sim with the same drag equals gw_sim (a reduction, 1e-12). */
static void test_regular_gw_sim_vs_linear(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params pto;
    gw_linear_result r = {.struct_size = sizeof r}, r0 = r;
    gw_wave_component wc = gw_paper_component();
    double b_eq = 0.0, pitch, prec, power, h3;
    td_steady ts, tb, t0;
    paper_case(&h, &g, &pto);
    g.model = GW_GYRO_LINEAR;
    gw_assert_ok(gw_linear_response_drag(&h, &g, &pto, GW_PAPER_OMEGA, GW_PAPER_MOMENT, BQ, &r, &b_eq));
    gw_assert_ok(gw_linear_response(&h, &g, &pto, GW_PAPER_OMEGA, GW_PAPER_MOMENT, &r0));
    sim_regular(&h, &g, &pto, BQ, GW_PAPER_OMEGA, &ts);
    sim_regular(&h, &g, &pto, 0.0, GW_PAPER_OMEGA, &t0);
    body_regular(&h, &g, &pto, BQ, GW_PAPER_OMEGA, &tb);
    {
        const pitch_model p = model_of(&h, &g, &pto, BQ, &wc, 1);
        td_regular(&p, GW_PAPER_OMEGA, &pitch, &prec, &power, &h3);
    }
    print_message("  gw_sim with drag: pitch %.6f prec %.6f P %.3f W (h3 %.2e rad); linear b_eq %.1f: pitch %.6f "
                  "prec %.6f P %.3f W; reference RK4: pitch %.6f P %.3f W\n"
                  "  body (pitch mask): pitch %.9f prec %.9f P %.6f W (gw_sim %.9f %.9f %.6f)\n"
                  "  gw_sim without drag P %.3f W (linear %.3f W)\n",
                  ts.pitch, ts.prec, ts.power, ts.h3, b_eq, r.pitch_amp, r.precession_amp, r.mean_power, pitch,
                  power, tb.pitch, tb.prec, tb.power, ts.pitch, ts.prec, ts.power, t0.power, r0.mean_power);
    /* gw_sim integrates the reference's equations (RK4, same step) */
    gw_assert_near(ts.pitch, pitch, 1e-6, 0.0);
    gw_assert_near(ts.prec, prec, 1e-6, 0.0);
    gw_assert_near(ts.power, power, 1e-6, 0.0);
    /* without drag gw_sim is the linear response (its own integration error) */
    gw_assert_near(t0.power, r0.mean_power, 1e-4, 0.0);
    /* the method's known error, with drag */
    assert_true(ts.h3 < 0.01 * ts.pitch);
    gw_assert_near(r.pitch_amp, ts.pitch, 2e-3, 0.0);
    gw_assert_near(r.precession_amp, ts.prec, 2e-3, 0.0);
    gw_assert_near(r.mean_power, ts.power, 4e-3, 0.0);
    assert_true(t0.power > 1.3 * ts.power);
    /* the pitch-mask body is the pitch-only simulator with the same drag: the
       sampled motion and power, and the energy integrals over the whole run
       (the window's mean power, a difference of two integrals 7x larger than it,
       agrees to 2e-12: the integrals' rounding, amplified by that cancellation) */
    print_message("  body - gw_sim: pitch %.1e prec %.1e sampled P %.1e, W_pto %.1e, W_drag %.1e, windowed P %.1e "
                  "(relative)\n",
                  tb.pitch / ts.pitch - 1, tb.prec / ts.prec - 1, tb.psamp / ts.psamp - 1, tb.e_pto / ts.e_pto - 1,
                  tb.e_drag / ts.e_drag - 1, tb.power / ts.power - 1);
    gw_assert_near(tb.pitch, ts.pitch, 1e-12, 0.0);
    gw_assert_near(tb.prec, ts.prec, 1e-12, 0.0);
    gw_assert_near(tb.psamp, ts.psamp, 1e-12, 0.0);
    gw_assert_near(tb.e_pto, ts.e_pto, 1e-12, 0.0);
    gw_assert_near(tb.e_drag, ts.e_drag, 1e-12, 0.0);
    gw_assert_near(tb.h3, ts.h3, 1e-9, 0.0);
    gw_assert_near(ts.psamp, ts.power, 1e-6, 0.0); /* sampled mean = the integral's (whole periods) */
    /* and the six-DOF analysis's rule against the body's own time domain */
    {
        body_case bc;
        gw_unit_params u;
        gw_body_linear_result br;
        const double fre[6] = {0, 0, 0, 0, GW_PAPER_MOMENT, 0}, fim[6] = {0}, bq6[6] = {0, 0, 0, 0, BQ, 0};
        double beq6[6];
        body_of(&h, &bc);
        bc.b.dof_mask = GW_DOF_PITCH;
        gw_unit_params_init(&u);
        u.gyro = &g, u.pto = &pto;
        memset(&br, 0, sizeof br);
        br.struct_size = sizeof br;
        gw_assert_ok(gw_body_linear_response_drag(&bc.b, &u, 1, GW_PAPER_OMEGA, fre, fim, bq6, &br, beq6));
        gw_assert_near(beq6[4], b_eq, 1e-9, 0.0);
        gw_assert_near(hypot(br.x_re[4], br.x_im[4]), tb.pitch, 2e-3, 0.0);
        gw_assert_near(br.mean_power, tb.power, 4e-3, 0.0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_regular_vs_time_domain),
        cmocka_unit_test(test_fixed_point),
        cmocka_unit_test(test_zero_is_bit_identical),
        cmocka_unit_test(test_sea_vs_time_domain),
        cmocka_unit_test(test_arguments),
        cmocka_unit_test(test_body_pitch_equals_pitch_only),
        cmocka_unit_test(test_body_coupled),
        cmocka_unit_test(test_regular_gw_sim_vs_linear),
    };
    return gw_run_tests(tests);
}
