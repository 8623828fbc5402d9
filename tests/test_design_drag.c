/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Site design with the hull's quadratic damping (gw_design_params
 * quadratic_damping / body_quadratic_damping, v0.3): the linear stage is the
 * equivalent linearisation of analysis.h (regular and irregular seas give
 * gw_linear_response_drag / gw_linear_sea_response_drag's power for the same
 * wave); the optimum with drag is the optimum of the hull with drag (better,
 * evaluated with drag, than the drag-free optimum and than a grid); the
 * pitch-mask body with drag equals the pitch-only design; the v0.2 and first
 * v0.2.0 layouts are accepted; bad values are refused. The time-domain stage
 * with drag: gw_design_evaluate agrees with a direct gw_sim run with
 * gw_sim_set_quadratic_damping; the refined optimum keeps its constraints in
 * the time domain and beats the drag-free optimum's gains under drag; drag 0
 * is the v0.2 layout's result bit for bit; the pitch-mask body's time domain
 * with drag equals the pitch-only one.
 */
#include "gw_test.h"
#include "gw_paper.h"
#include "gw_body_fixture.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gyrowec/analysis.h>
#include <gyrowec/design.h>
#include <gyrowec/sea.h>

#define PI 3.14159265358979323846
#define BQ 20000.0
#define NRAO 60

static gw_hull_params hull;
static gw_gyro_params gyro;
static gwt_pitch_body pbody;
static double rao_w[NRAO], rao_re[6 * NRAO], rao_im[6 * NRAO];

static int setup(void **state)
{
    (void)state;
    gw_paper_hull(&hull);
    gw_paper_gyro(&gyro);
    gwt_pitch_body_of(&hull, &pbody);
    memset(rao_re, 0, sizeof rao_re), memset(rao_im, 0, sizeof rao_im);
    for (int i = 0; i < NRAO; ++i) {
        rao_w[i] = 0.1 + 0.5 * i;
        rao_re[6 * i + 4] = GW_PAPER_MOMENT;
    }
    return 0;
}

static gw_design_scatter *one_bin(double height, double period)
{
    gw_design_scatter *s = NULL;
    double p = 1.0;
    gw_assert_ok(gw_design_scatter_create(1, &height, &period, &p, GW_DESIGN_PERIOD_TP, NULL, NULL, &s));
    return s;
}

static void base_params(gw_design_params *p, const gw_design_scatter *s, int kind)
{
    gw_assert_ok(gw_design_params_init(p));
    p->hull = &hull, p->gyro = &gyro, p->scatter = s;
    p->sea_kind = kind;
    p->excitation_flat = GW_PAPER_MOMENT; /* per metre of amplitude */
    p->components = 32;
    p->quadratic_damping = BQ;
}

static double eval_power(const gw_design_params *p, double k, double c)
{
    gw_design_result r = {.struct_size = sizeof r};
    gw_assert_ok(gw_design_evaluate(p, (double)gyro.spin_inertia, (double)gyro.spin_speed, 1, &k, &c,
                                    GW_DESIGN_STAGE_LINEAR, &r, NULL, 0));
    return r.mean_absorbed_power;
}

static void test_linear_stage_is_the_drag_analysis(void **state)
{
    (void)state;
    gw_design_params p;
    gw_pto_params pto;
    const double k = 60.0, c = 120.0, w = GW_PAPER_OMEGA;
    gw_pto_params_init(&pto);
    pto.stiffness = (gw_real)k, pto.damping = (gw_real)c;
    /* regular: H = 2 m, F = 9434 N m */
    {
        gw_design_scatter *s = one_bin(2.0, 2.0 * PI / w);
        gw_linear_result lr = {.struct_size = sizeof lr};
        base_params(&p, s, GW_DESIGN_SEA_REGULAR);
        gw_assert_ok(gw_linear_response_drag(&hull, &gyro, &pto, w, GW_PAPER_MOMENT, BQ, &lr, NULL));
        gw_assert_near(eval_power(&p, k, c), lr.mean_power, 1e-11, 0);
        p.quadratic_damping = 0.0;
        gw_assert_ok(gw_linear_response(&hull, &gyro, &pto, w, GW_PAPER_MOMENT, &lr));
        gw_assert_near(eval_power(&p, k, c), lr.mean_power, 1e-11, 0);
        gw_design_scatter_free(s);
    }
    /* irregular: the design's wave of the bin (gw_sea_wave, seed 1, band 0.5..3 w_p) */
    {
        const double hs = 1.0, tp = 1.5, wp = 2.0 * PI / tp;
        gw_design_scatter *s = one_bin(hs, tp);
        gw_sea_params sp;
        gw_wave_component comp[32];
        gw_wave wave;
        gw_linear_sea_result sr = {.struct_size = sizeof sr};
        double b_eq = 0.0;
        base_params(&p, s, GW_DESIGN_SEA_SPECTRUM);
        gw_sea_params_init(&sp);
        sp.hs = hs, sp.tp = tp, sp.components = 32, sp.seed = 1;
        sp.omega_min = 0.5 * wp, sp.omega_max = 3.0 * wp;
        gw_assert_ok(gw_sea_wave(&sp, NULL, comp, 32, &wave));
        for (int i = 0; i < 32; ++i) comp[i].amplitude *= (gw_real)GW_PAPER_MOMENT;
        gw_assert_ok(gw_linear_sea_response_drag(&hull, &gyro, &pto, &wave, BQ, &sr, &b_eq));
        {
            gw_design_result r = {.struct_size = sizeof r};
            gw_design_sea se = {.struct_size = sizeof se};
            double kk = k, cc = c;
            gw_assert_ok(gw_design_evaluate(&p, (double)gyro.spin_inertia, (double)gyro.spin_speed, 1, &kk, &cc,
                                            GW_DESIGN_STAGE_LINEAR, &r, &se, 1));
            print_message("  irregular: design %.6f W, analysis %.6f W (b_eq %.1f)\n", se.absorbed_power,
                          sr.mean_power, b_eq);
            gw_assert_near(se.absorbed_power, sr.mean_power, 1e-10, 0);
            gw_assert_near(se.precession, p.peak_factor * sr.precession_rms, 1e-10, 0);
        }
        gw_design_scatter_free(s);
    }
}

/* the optimum with drag is the optimum of the hull with drag */
static void test_optimum_with_drag(void **state)
{
    (void)state;
    if (gw_design_optimize(NULL, NULL, NULL, 0) == GW_EUNSUP) skip(); /* built without NLopt */
    const double w = GW_PAPER_OMEGA;
    gw_design_scatter *s = one_bin(2.0, 2.0 * PI / w);
    gw_design_params p;
    gw_design_result rd = {.struct_size = sizeof rd}, r0 = {.struct_size = sizeof r0};
    double best = -INFINITY, p_d, p_0;
    base_params(&p, s, GW_DESIGN_SEA_REGULAR);
    gw_assert_ok(gw_design_optimize(&p, &rd, NULL, 0));
    p.quadratic_damping = 0.0;
    gw_assert_ok(gw_design_optimize(&p, &r0, NULL, 0));
    p.quadratic_damping = BQ;
    p_d = eval_power(&p, rd.stiffness, rd.damping);
    p_0 = eval_power(&p, r0.stiffness, r0.damping);
    for (int i = 1; i <= 40; ++i)
        for (int j = 1; j <= 40; ++j) {
            gw_design_result g = {.struct_size = sizeof g};
            double k = 2.0 * rd.stiffness * i / 40.0, c = 2.0 * rd.damping * j / 40.0;
            gw_status st = gw_design_evaluate(&p, (double)gyro.spin_inertia, (double)gyro.spin_speed, 1, &k, &c,
                                              GW_DESIGN_STAGE_LINEAR, &g, NULL, 0);
            if (st == GW_EUNSTABLE) continue;
            gw_assert_ok(st);
            best = fmax(best, g.mean_absorbed_power);
        }
    print_message("  with drag: k %.5g c %.5g P %.5g W; drag-free optimum k %.5g c %.5g gives %.5g W with drag "
                  "(%.5g W without); grid best %.5g W\n",
                  rd.stiffness, rd.damping, p_d, r0.stiffness, r0.damping, p_0, r0.mean_absorbed_power, best);
    gw_assert_near(rd.mean_absorbed_power, p_d, 1e-12, 0);
    assert_true(p_d >= best);
    assert_true(p_d > p_0 * (1.0 + 1e-3)); /* the drag moves the optimum */
    assert_true(r0.mean_absorbed_power > 1.2 * p_d); /* and costs power */
    gw_design_scatter_free(s);
}

static void test_body_pitch_mask_equals_pitch(void **state)
{
    (void)state;
    const double hs[2] = {0.5, 1.0}, tp[2] = {1.5, 2.0}, pr[2] = {0.6, 0.4};
    gw_design_scatter *s = NULL;
    gw_design_params p;
    gw_design_result a = {.struct_size = sizeof a}, b = {.struct_size = sizeof b};
    gw_design_sea sa[2], sb[2];
    double k = 80.0, c = 150.0;
    gw_assert_ok(gw_design_scatter_create(2, hs, tp, pr, GW_DESIGN_PERIOD_TP, NULL, NULL, &s));
    base_params(&p, s, GW_DESIGN_SEA_SPECTRUM);
    for (int i = 0; i < 2; ++i) sa[i].struct_size = sb[i].struct_size = sizeof sa[i];
    gw_assert_ok(gw_design_evaluate(&p, (double)gyro.spin_inertia, (double)gyro.spin_speed, 1, &k, &c,
                                    GW_DESIGN_STAGE_LINEAR, &a, sa, 2));
    p.hull = NULL, p.body = &pbody.b, p.n_units = 1;
    p.rao_n = NRAO, p.rao_omega = rao_w, p.rao_re = rao_re, p.rao_im = rao_im;
    p.quadratic_damping = 0.0; /* not used with a body */
    p.body_quadratic_damping[4] = BQ;
    p.body_quadratic_damping[0] = 1e9; /* an inactive DOF: ignored */
    gw_assert_ok(gw_design_evaluate(&p, (double)gyro.spin_inertia, (double)gyro.spin_speed, 1, &k, &c,
                                    GW_DESIGN_STAGE_LINEAR, &b, sb, 2));
    gw_assert_near(b.mean_absorbed_power, a.mean_absorbed_power, 1e-9, 0);
    gw_assert_near(b.mean_net_power, a.mean_net_power, 1e-9, 0);
    for (int i = 0; i < 2; ++i) gw_assert_near(sb[i].precession, sa[i].precession, 1e-9, 0);
    /* and the drag acts on the body */
    p.body_quadratic_damping[4] = 0.0;
    {
        gw_design_result z = {.struct_size = sizeof z};
        gw_assert_ok(gw_design_evaluate(&p, (double)gyro.spin_inertia, (double)gyro.spin_speed, 1, &k, &c,
                                        GW_DESIGN_STAGE_LINEAR, &z, NULL, 0));
        assert_true(z.mean_absorbed_power > 1.1 * b.mean_absorbed_power);
    }
    gw_design_scatter_free(s);
}

static void test_layouts_and_bad_input(void **state)
{
    (void)state;
    if (gw_design_optimize(NULL, NULL, NULL, 0) == GW_EUNSUP) skip(); /* built without NLopt */
    const double w = GW_PAPER_OMEGA;
    gw_design_scatter *s = one_bin(2.0, 2.0 * PI / w);
    gw_design_params p, old;
    gw_design_result a = {.struct_size = sizeof a}, b = {.struct_size = sizeof b}, keep;
    double k = 60.0, c = 120.0;
    base_params(&p, s, GW_DESIGN_SEA_REGULAR);
    p.quadratic_damping = 0.0;
    gw_assert_ok(gw_design_evaluate(&p, (double)gyro.spin_inertia, (double)gyro.spin_speed, 1, &k, &c,
                                    GW_DESIGN_STAGE_LINEAR, &a, NULL, 0));
    /* the v0.2 layout (before quadratic_damping): the drag fields are not read */
    old = p;
    old.struct_size = offsetof(gw_design_params, quadratic_damping);
    old.quadratic_damping = -5.0, old.body_quadratic_damping[4] = NAN;
    gw_assert_ok(gw_design_evaluate(&old, (double)gyro.spin_inertia, (double)gyro.spin_speed, 1, &k, &c,
                                    GW_DESIGN_STAGE_LINEAR, &b, NULL, 0));
    assert_memory_equal(&a, &b, sizeof a);
    /* the first v0.2.0 layout too */
    old.struct_size = offsetof(gw_design_params, setting_min);
    memset(&b, 0, sizeof b);
    b.struct_size = sizeof b;
    gw_assert_ok(gw_design_evaluate(&old, (double)gyro.spin_inertia, (double)gyro.spin_speed, 1, &k, &c,
                                    GW_DESIGN_STAGE_LINEAR, &b, NULL, 0));
    assert_memory_equal(&a, &b, sizeof a);
    /* a size in between: refused */
    old.struct_size = offsetof(gw_design_params, quadratic_damping) + sizeof(double);
    gw_assert_status(gw_design_evaluate(&old, (double)gyro.spin_inertia, (double)gyro.spin_speed, 1, &k, &c,
                                        GW_DESIGN_STAGE_LINEAR, &b, NULL, 0),
                     GW_EINVAL);
    memset(&b, 0x5a, sizeof b);
    b.struct_size = sizeof b;
    keep = b;
    p.quadratic_damping = -1.0;
    gw_assert_status(gw_design_evaluate(&p, (double)gyro.spin_inertia, (double)gyro.spin_speed, 1, &k, &c,
                                        GW_DESIGN_STAGE_LINEAR, &b, NULL, 0),
                     GW_EINVAL);
    p.quadratic_damping = NAN;
    gw_assert_status(gw_design_optimize(&p, &b, NULL, 0), GW_ENONFINITE);
    p.quadratic_damping = 0.0, p.body_quadratic_damping[2] = -1.0;
    gw_assert_status(gw_design_optimize(&p, &b, NULL, 0), GW_EINVAL);
    p.body_quadratic_damping[2] = 0.0;
    assert_memory_equal(&b, &keep, sizeof b);
    gw_design_scatter_free(s);
}

/* the v0.2 symbol writes the v0.2 layout only; the macro (sized) the whole struct */
static void test_init_sized(void **state)
{
    (void)state;
    gw_design_params p;
    unsigned char ee[sizeof p];
    const size_t v02 = offsetof(gw_design_params, quadratic_damping);
    memset(&p, 0xEE, sizeof p);
    memset(ee, 0xEE, sizeof ee);
    gw_assert_ok((gw_design_params_init)(&p));
    assert_int_equal(p.struct_size, v02);
    assert_memory_equal((unsigned char *)&p + v02, ee + v02, sizeof p - v02);
    gw_assert_near(p.gamma, 3.3, 0, 0);
    assert_int_equal(p.n_units, 1);
    memset(&p, 0xEE, sizeof p);
    gw_assert_ok(gw_design_params_init(&p));
    assert_int_equal(p.struct_size, sizeof p);
    assert_true(p.quadratic_damping == 0.0 && p.body_quadratic_damping[5] == 0.0);
    memset(&p, 0xEE, sizeof p);
    gw_assert_ok(gw_design_params_init_sized(&p, offsetof(gw_design_params, setting_min)));
    assert_int_equal(p.struct_size, offsetof(gw_design_params, setting_min));
    assert_memory_equal((unsigned char *)&p + offsetof(gw_design_params, setting_min),
                        ee + offsetof(gw_design_params, setting_min),
                        sizeof p - offsetof(gw_design_params, setting_min));
    gw_assert_status(gw_design_params_init_sized(&p, sizeof p - 8), GW_EINVAL);
    gw_assert_status(gw_design_params_init_sized(NULL, sizeof p), GW_EINVAL);
}

/* the pitch-only time-domain run of one regular sea state at (k, c), written here with
   gw_sim (the sweep's steps: the window of whole periods, the energy integral): the mean
   shaft power and the largest |eps| sampled at every step */
static void direct_run(const gw_design_params *p, double H, double T, double k, double c, double bq,
                       double *mean, double *emax)
{
    const double wp = 2.0 * PI / T;
    gw_sim_params sp;
    gw_gyro_params g = gyro;
    gw_pto_params pto;
    gw_pto_law law;
    gw_wave_component comp = {(gw_real)(p->excitation_flat * 0.5 * H), (gw_real)wp, 0.0};
    gw_wave wave = {.n = 1, .components = &comp};
    gw_sim *sim = NULL;
    gw_sim_energy e0 = {.struct_size = sizeof e0}, e1 = e0;
    gw_sim_state x = {.struct_size = sizeof x};
    gw_sim_params_init(&sp);
    sp.dt = p->dt;
    g.transverse_inertia = (gw_real)((double)gyro.transverse_inertia / (double)gyro.spin_inertia *
                                     (double)gyro.spin_inertia);
    gw_pto_params_init(&pto);
    pto.stiffness = (gw_real)k, pto.damping = (gw_real)c;
    gw_pto_law_init(&law);
    law.torque_max = p->torque_max, law.stiffness = k, law.damping = c;
    gw_assert_ok(gw_sim_create(&sp, &hull, &g, &pto, &wave, &sim));
    gw_assert_ok(gw_sim_set_pto_law(sim, &law));
    if (bq > 0.0) gw_assert_ok(gw_sim_set_quadratic_damping(sim, (gw_real)bq));
    const size_t ntot = (size_t)llround(p->duration / p->dt);
    const size_t nwin = (size_t)llround(floor(p->window / T + 1e-9) * T / p->dt);
    gw_assert_ok(gw_sim_step(sim, ntot - nwin));
    gw_assert_ok(gw_sim_get_energy(sim, &e0));
    gw_assert_ok(gw_sim_get_state(sim, &x));
    *emax = fabs((double)x.precession);
    for (size_t i = 0; i < nwin; ++i) {
        gw_assert_ok(gw_sim_step(sim, 1));
        gw_assert_ok(gw_sim_get_state(sim, &x));
        *emax = fmax(*emax, fabs((double)x.precession));
    }
    gw_assert_ok(gw_sim_get_energy(sim, &e1));
    assert_true(bq > 0.0 ? e1.drag_loss > 0.0 : e1.drag_loss == 0.0);
    gw_sim_free(sim);
    *mean = ((double)e1.pto_energy - (double)e0.pto_energy) / ((double)nwin * p->dt);
}

/* The time-domain stage with drag: gw_design_evaluate (time domain) agrees with a direct
   gw_sim run with the same drag; the refined optimum with drag keeps its constraints in
   the time domain and, evaluated with drag, beats the drag-free refined optimum's gains;
   drag 0 gives the v0.2 layout's results bit for bit. */
static void test_time_domain_with_drag(void **state)
{
    (void)state;
    if (gw_design_optimize(NULL, NULL, NULL, 0) == GW_EUNSUP) skip(); /* built without NLopt */
    const double w = GW_PAPER_OMEGA, T = 2.0 * PI / w, H = 2.0;
    const double J = (double)gyro.spin_inertia, W = (double)gyro.spin_speed;
    gw_design_scatter *s = one_bin(H, T);
    gw_design_params p;
    base_params(&p, s, GW_DESIGN_SEA_REGULAR);
    p.duration = 80.0, p.window = 60.0;
    p.threads = 1;

    /* evaluate against the direct run, with and without drag */
    double k = 60.0, c = 120.0, mean, emax, mean0, emax0;
    gw_design_result e = {.struct_size = sizeof e}, e0 = e;
    gw_design_sea es = {.struct_size = sizeof es};
    gw_assert_ok(gw_design_evaluate(&p, J, W, 1, &k, &c, GW_DESIGN_STAGE_TIME_DOMAIN, &e, &es, 1));
    direct_run(&p, H, T, k, c, BQ, &mean, &emax);
    p.quadratic_damping = 0.0;
    gw_assert_ok(gw_design_evaluate(&p, J, W, 1, &k, &c, GW_DESIGN_STAGE_TIME_DOMAIN, &e0, NULL, 0));
    direct_run(&p, H, T, k, c, 0.0, &mean0, &emax0);
    p.quadratic_damping = BQ;
    print_message("  time domain at k %g c %g: %.6g W with drag (direct gw_sim %.6g W), %.6g W without "
                  "(direct %.6g W); max precession %.4f rad (direct sampled %.4f)\n",
                  k, c, e.mean_absorbed_power, mean, e0.mean_absorbed_power, mean0, es.precession, emax);
    gw_assert_near(e.mean_absorbed_power, mean, 1e-12, 0);
    gw_assert_near(e0.mean_absorbed_power, mean0, 1e-12, 0);
    gw_assert_near(es.absorbed_power, mean, 1e-12, 0);
    /* the parabolic peak refinement: between the sampled maximum and its sinusoid bound */
    assert_true(es.precession >= emax && es.precession <= emax * (1 + w * w * p.dt * p.dt / 8));
    assert_true(e.max_energy_residual > 0.0 && e.max_energy_residual < 1e-6); /* with drag_loss */
    assert_true(mean < 0.9 * mean0);

    /* drag 0: the v0.2 layout's time-domain results bit for bit */
    {
        gw_design_params old = p;
        gw_design_result z = {.struct_size = sizeof z};
        old.quadratic_damping = 0.0;
        gw_assert_ok(gw_design_evaluate(&old, J, W, 1, &k, &c, GW_DESIGN_STAGE_TIME_DOMAIN, &z, NULL, 0));
        assert_memory_equal(&z, &e0, sizeof z);
        old.struct_size = offsetof(gw_design_params, quadratic_damping);
        old.quadratic_damping = BQ; /* past the layout: not read */
        memset(&z, 0, sizeof z);
        z.struct_size = sizeof z;
        gw_assert_ok(gw_design_evaluate(&old, J, W, 1, &k, &c, GW_DESIGN_STAGE_TIME_DOMAIN, &z, NULL, 0));
        assert_memory_equal(&z, &e0, sizeof z);
    }

    /* the refined optimum with drag, a precession limit below the unconstrained motion */
    gw_design_result rd = {.struct_size = sizeof rd}, r0 = rd, x = rd;
    gw_design_sea sd = {.struct_size = sizeof sd}, sx = sd;
    p.precession_limit = 1.0;
    p.refine = 1, p.refine_evals = 16;
    gw_assert_ok(gw_design_optimize(&p, &rd, &sd, 1));
    assert_int_equal(rd.refined, 1);
    p.quadratic_damping = 0.0;
    gw_assert_ok(gw_design_optimize(&p, &r0, NULL, 0));
    assert_int_equal(r0.refined, 1);
    p.quadratic_damping = BQ;
    /* both checked again in the time domain with drag */
    gw_assert_ok(gw_design_evaluate(&p, J, W, 1, &rd.stiffness, &rd.damping, GW_DESIGN_STAGE_TIME_DOMAIN, &x,
                                    &sx, 1));
    assert_true(x.mean_net_power == rd.mean_net_power); /* the same run, bit for bit */
    assert_true(sx.precession <= p.precession_limit);
    assert_true(sx.precession == sd.precession);
    {
        gw_design_result y = {.struct_size = sizeof y};
        gw_design_sea sy = {.struct_size = sizeof sy};
        double dmean, demax;
        gw_assert_ok(gw_design_evaluate(&p, J, W, 1, &r0.stiffness, &r0.damping, GW_DESIGN_STAGE_TIME_DOMAIN,
                                        &y, &sy, 1));
        direct_run(&p, H, T, rd.stiffness, rd.damping, BQ, &dmean, &demax);
        print_message("  refined with drag: k %.5g c %.5g, %.6g W (linear optimum %.6g W), precession %.4f rad "
                      "(limit %.2f), direct gw_sim %.6g W, max |eps| %.4f rad; drag-free refined: k %.5g c %.5g "
                      "%.6g W without drag, %.6g W with drag (precession %.4f rad)\n",
                      rd.stiffness, rd.damping, rd.mean_absorbed_power, rd.linear_optimum_power, sd.precession,
                      p.precession_limit, dmean, demax, r0.stiffness, r0.damping, r0.mean_absorbed_power,
                      y.mean_absorbed_power, sy.precession);
        gw_assert_near(rd.mean_absorbed_power, dmean, 1e-12, 0);
        assert_true(demax <= p.precession_limit);
        /* the drag-free gains under drag: worse, or infeasible */
        assert_true(sy.precession > p.precession_limit || y.mean_net_power < rd.mean_net_power);
        assert_true(r0.mean_absorbed_power > 1.1 * rd.mean_absorbed_power); /* drag costs power */
    }
    gw_design_scatter_free(s);
}

/* the six-DOF body's time domain with drag (gw_body_sim_set_quadratic_damping): the pitch
   mask with b_q on pitch equals the pitch-only time domain with the same drag (the
   simulators agree to rounding, docs/api-changes.md), and the drag acts */
static void test_body_time_domain_with_drag(void **state)
{
    (void)state;
    const double w = GW_PAPER_OMEGA, T = 2.0 * PI / w, H = 2.0;
    const double J = (double)gyro.spin_inertia, W = (double)gyro.spin_speed;
    gw_design_scatter *s = one_bin(H, T);
    gw_design_params p;
    gw_design_result a = {.struct_size = sizeof a}, b = a, z = a;
    gw_design_sea sa = {.struct_size = sizeof sa}, sb = sa;
    double k = 60.0, c = 120.0;
    base_params(&p, s, GW_DESIGN_SEA_REGULAR);
    p.duration = 60.0, p.window = 40.0;
    p.threads = 1;
    gw_assert_ok(gw_design_evaluate(&p, J, W, 1, &k, &c, GW_DESIGN_STAGE_TIME_DOMAIN, &a, &sa, 1));
    p.hull = NULL, p.body = &pbody.b, p.n_units = 1;
    p.rao_n = NRAO, p.rao_omega = rao_w, p.rao_re = rao_re, p.rao_im = rao_im;
    p.quadratic_damping = 0.0; /* not used with a body */
    p.body_quadratic_damping[4] = BQ;
    p.body_quadratic_damping[2] = 1e9; /* an inactive DOF: ignored */
    gw_assert_ok(gw_design_evaluate(&p, J, W, 1, &k, &c, GW_DESIGN_STAGE_TIME_DOMAIN, &b, &sb, 1));
    p.body_quadratic_damping[4] = 0.0;
    gw_assert_ok(gw_design_evaluate(&p, J, W, 1, &k, &c, GW_DESIGN_STAGE_TIME_DOMAIN, &z, NULL, 0));
    print_message("  body time domain: %.9g W with drag (pitch-only %.9g W), %.6g W without; residual %.3g\n",
                  b.mean_absorbed_power, a.mean_absorbed_power, z.mean_absorbed_power, b.max_energy_residual);
    gw_assert_near(b.mean_absorbed_power, a.mean_absorbed_power, 1e-9, 0);
    gw_assert_near(sb.precession, sa.precession, 1e-9, 0);
    assert_true(b.max_energy_residual > 0.0 && b.max_energy_residual < 1e-6); /* with drag_loss */
    assert_true(z.mean_absorbed_power > 1.1 * b.mean_absorbed_power);
    gw_design_scatter_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup(test_linear_stage_is_the_drag_analysis, setup),
        cmocka_unit_test_setup(test_optimum_with_drag, setup),
        cmocka_unit_test_setup(test_body_pitch_mask_equals_pitch, setup),
        cmocka_unit_test_setup(test_layouts_and_bad_input, setup),
        cmocka_unit_test(test_init_sized),
        cmocka_unit_test_setup(test_time_domain_with_drag, setup),
        cmocka_unit_test_setup(test_body_time_domain_with_drag, setup),
    };
    return gw_run_tests(tests);
}
