/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Site design (gw_design_optimize, gw_design_evaluate) on the paper's hull:
 * - regular sea: the optimiser recovers the analytic optima of physics.md
 *   section 4 (conjugate c*, k* and the bound F^2/(8 R_h); tuned c = H^2/|Z_h|
 *   at k = I_eps w^2 and F^2/(4(|Z_h| + R_h))) to 1e-4; a schedule recovers
 *   the conjugate gains of each sea state;
 * - SCHEDULE mode's inner solve on a precession-limited ridge: at least the
 *   best feasible point of a dense grid, and relaxing a rating never lowers it;
 * - the unstable conjugate case (paper flywheel at 5 rad/s, H ~ 2 H_max) is
 *   refused by gw_design_evaluate and the optimiser returns a stable design
 *   (eigenvalues checked here);
 * - small irregular scatter: the optimum is at least as good as the best
 *   feasible point of a dense grid over the same variables; after the
 *   time-domain refinement every constraint holds in the time domain;
 * - a schedule refined in the time domain: each sea state's gains at least
 *   as good as the stage-1 schedule's in the time domain, constraints held,
 *   gw_design_evaluate agrees, the same on 1 and 2 threads;
 * - the precession limit setting as a decision variable (limiting damping)
 *   and a PTO that holds its power rating: constraints hold in the time
 *   domain, the setting acts, gw_design_evaluate agrees;
 * - the first v0.2.0 gw_design_params layout is accepted (defaults for the
 *   new fields);
 * - same inputs, same optimum, bit for bit;
 * - infeasible constraints: GW_ENOFEASIBLE (linear stage, time domain),
 *   inverted bounds and bad values: GW_EINVAL / GW_ENONFINITE; nothing written.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <gyrowec/analysis.h>
#include <gyrowec/design.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PI 3.14159265358979323846

static gw_hull_params hull;
static gw_gyro_params gyro;

static int setup(void **state)
{
    (void)state;
    gw_paper_hull(&hull);
    gw_paper_gyro(&gyro);
    return 0;
}

static gw_design_scatter *one_bin(double height, double period)
{
    gw_design_scatter *s = NULL;
    double p = 1.0;
    gw_assert_ok(gw_design_scatter_create(1, &height, &period, &p, GW_DESIGN_PERIOD_TP, NULL, NULL, &s));
    return s;
}

static void regular_params(gw_design_params *p, const gw_design_scatter *s)
{
    gw_assert_ok(gw_design_params_init(p));
    p->hull = &hull, p->gyro = &gyro, p->scatter = s;
    p->sea_kind = GW_DESIGN_SEA_REGULAR;
    p->excitation_flat = GW_PAPER_MOMENT; /* H = 2 m: F = 9434 N m */
}

static void test_regular_conjugate(void **state)
{
    (void)state;
    const double w = GW_PAPER_OMEGA;
    gw_design_scatter *s = one_bin(2.0, 2 * PI / w);
    gw_design_params p;
    regular_params(&p, s);
    gw_linear_optimum o = {.struct_size = sizeof o};
    gw_assert_ok(gw_linear_optimize(&hull, &gyro, w, GW_PAPER_MOMENT, INFINITY, &o));
    gw_design_result r;
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    gw_assert_ok(gw_design_optimize(&p, &r, NULL, 0));
    print_message("conjugate: k %.8g (%.8g), c %.8g (%.8g), P %.8g W (bound %.8g W), %zu evaluations\n",
                  r.stiffness, o.k_conjugate, r.damping, o.c_conjugate, r.mean_net_power, o.power_bound,
                  r.evaluations_linear);
    gw_assert_near(r.stiffness, o.k_conjugate, 1e-4, 0);
    gw_assert_near(r.damping, o.c_conjugate, 1e-4, 0);
    gw_assert_near(r.mean_net_power, o.power_bound, 1e-8, 0);
    gw_assert_near(r.spin_inertia, gyro.spin_inertia, 0, 0);
    gw_assert_near(r.spin_speed, gyro.spin_speed, 0, 0);
    assert_true(r.max_real_eig < 0.0);
    assert_int_equal(r.refined, 0);
    assert_int_equal(r.active, 0);
    /* the tuned optimum: k fixed at I_eps w^2 */
    p.stiffness_min = p.stiffness_max = o.k_resonant;
    gw_assert_ok(gw_design_optimize(&p, &r, NULL, 0));
    gw_assert_near(r.stiffness, o.k_resonant, 1e-15, 0);
    gw_assert_near(r.damping, o.c_tuned, 1e-4, 0);
    gw_assert_near(r.mean_net_power, o.power_tuned, 1e-8, 0);
    print_message("tuned: c %.8g (%.8g), P %.8g W (%.8g W)\n", r.damping, o.c_tuned, r.mean_net_power,
                  o.power_tuned);
    gw_design_scatter_free(s);
}

/* with the describing-function rule the optimum is gw_linear_optimize_df's conjugate one */
static void test_regular_describing_function(void **state)
{
    (void)state;
    const double w = GW_PAPER_OMEGA, f = 0.5 * GW_PAPER_MOMENT;
    gw_design_scatter *s = one_bin(1.0, 2 * PI / w);
    gw_design_params p;
    regular_params(&p, s);
    p.describing_function = 1;
    gw_linear_optimum o = {.struct_size = sizeof o}, ol = {.struct_size = sizeof ol};
    gw_assert_ok(gw_linear_optimize_df(&hull, &gyro, w, f, INFINITY, &o));
    gw_assert_ok(gw_linear_optimize(&hull, &gyro, w, f, INFINITY, &ol));
    gw_design_result r;
    r.struct_size = sizeof r;
    gw_design_sea sea;
    sea.struct_size = sizeof sea;
    gw_assert_ok(gw_design_optimize(&p, &r, &sea, 1));
    print_message("describing function: k %.8g (%.8g; linear %.8g), c %.8g (%.8g; linear %.8g), eps0 %.4f rad, "
                  "P %.8g W (bound %.8g W)\n",
                  r.stiffness, o.k_conjugate, ol.k_conjugate, r.damping, o.c_conjugate, ol.c_conjugate,
                  r.max_precession, r.mean_net_power, o.power_bound);
    gw_assert_near(r.stiffness, o.k_conjugate, 1e-4, 0);
    gw_assert_near(r.damping, o.c_conjugate, 1e-4, 0);
    gw_assert_near(r.mean_net_power, o.power_bound, 1e-8, 0);
    /* the DF gains differ from the linear ones (the test can fail) */
    assert_true(fabs(o.c_conjugate / ol.c_conjugate - 1.0) > 0.05);
    /* 2 J1(eps0) = F |Z_h| / (2 R_h w H) at the optimum */
    double re, im, ratio;
    gw_assert_ok(gw_linear_hull_impedance(&hull, &gyro, w, &re, &im));
    gw_assert_ok(gw_gyro_df_ratio(r.max_precession, &ratio));
    gw_assert_near(ratio * r.max_precession, f * hypot(re, im) / (2 * re * w * gyro.spin_inertia * gyro.spin_speed),
                   1e-6, 0);
    gw_design_scatter_free(s);
}

static void test_regular_schedule(void **state)
{
    (void)state;
    const double w[3] = {3.5, 4.31, 4.0}, hgt[3] = {2.0, 1.0, 0.5}, pr[3] = {0.2, 0.5, 0.3};
    double per[3];
    for (int i = 0; i < 3; ++i) per[i] = 2 * PI / w[i];
    gw_design_scatter *s = NULL;
    gw_assert_ok(gw_design_scatter_create(3, hgt, per, pr, GW_DESIGN_PERIOD_TP, NULL, NULL, &s));
    gw_design_params p;
    regular_params(&p, s);
    p.pto_mode = GW_DESIGN_PTO_SCHEDULE;
    gw_design_result r;
    r.struct_size = sizeof r;
    gw_design_sea seas[3];
    for (int i = 0; i < 3; ++i) seas[i].struct_size = sizeof seas[i];
    gw_assert_ok(gw_design_optimize(&p, &r, seas, 3));
    double total = 0;
    for (int i = 0; i < 3; ++i) {
        gw_linear_optimum o = {.struct_size = sizeof o};
        const double f = GW_PAPER_MOMENT * hgt[i] / 2;
        gw_assert_ok(gw_linear_optimize(&hull, &gyro, w[i], f, INFINITY, &o));
        gw_assert_near(seas[i].tp, per[i], 1e-15, 0);
        gw_assert_near(seas[i].stiffness, o.k_conjugate, 1e-4, 0);
        gw_assert_near(seas[i].damping, o.c_conjugate, 1e-4, 0);
        gw_assert_near(seas[i].net_power, o.power_bound, 1e-8, 0);
        total += pr[i] * o.power_bound;
    }
    gw_assert_near(r.mean_net_power, total, 1e-8, 0);
    gw_assert_near(r.aep_kwh, total * 8.766, 1e-12, 0);
    /* with a precession limit below the conjugate amplitude of the largest sea
       state, that sea's gains change and its precession sits at the limit;
       the others keep their conjugate gains */
    gw_linear_optimum o0 = {.struct_size = sizeof o0};
    gw_assert_ok(gw_linear_optimize(&hull, &gyro, w[0], GW_PAPER_MOMENT, INFINITY, &o0));
    gw_linear_result lr = {.struct_size = sizeof lr};
    gw_pto_params pt;
    gw_pto_params_init(&pt);
    pt.stiffness = o0.k_conjugate, pt.damping = o0.c_conjugate;
    gw_assert_ok(gw_linear_response(&hull, &gyro, &pt, w[0], GW_PAPER_MOMENT, &lr));
    p.precession_limit = 0.8 * lr.precession_amp;
    gw_assert_ok(gw_design_optimize(&p, &r, seas, 3));
    gw_assert_near(seas[0].precession, p.precession_limit, 1e-6, 0);
    assert_true(seas[0].net_power < o0.power_bound);
    assert_true(r.active & GW_DESIGN_ACTIVE_PRECESSION);
    for (int i = 1; i < 3; ++i) {
        gw_linear_optimum o = {.struct_size = sizeof o};
        gw_assert_ok(gw_linear_optimize(&hull, &gyro, w[i], GW_PAPER_MOMENT * hgt[i] / 2, INFINITY, &o));
        assert_true(seas[i].precession < p.precession_limit);
        gw_assert_near(seas[i].damping, o.c_conjugate, 1e-4, 0);
    }
    print_message("schedule with a precession limit %.4f rad: sea 0 at %.6f rad, %.6g W of %.6g W\n",
                  p.precession_limit, seas[0].precession, seas[0].net_power, o0.power_bound);
    gw_design_scatter_free(s);
}

/* SCHEDULE mode's per-sea inner solve against an independent dense grid, on
   the precession-limited ridge of issue 27 (Hs 1.25 m, Tp 3 s, design_site's
   ratings, its stage-1 device J 5.999 kg m^2 at 2998.6 rpm): the penalised
   BOBYQA alone stopped partway along the ridge (73.0 W where 74.2 W is
   feasible); the result must be at least the best feasible grid point, and
   relaxing the power and motor ratings (a larger feasible set) must never
   lower it. */
static void schedule_one_sea(gw_design_params *p, const gw_design_scatter *s, gw_gyro_params *g)
{
    gw_assert_ok(gw_design_params_init(p));
    *g = gyro;
    g->spin_inertia = 5.999;
    g->transverse_inertia = 5.999 * gyro.transverse_inertia / gyro.spin_inertia;
    g->spin_speed = 2998.6 * 2 * PI / 60;
    p->hull = &hull, p->gyro = g, p->scatter = s;
    p->excitation_flat = GW_PAPER_MOMENT; /* 9434 N m per m of amplitude, as design_site */
    p->pto_mode = GW_DESIGN_PTO_SCHEDULE;
    p->stiffness_min = 0, p->stiffness_max = 400;
    p->damping_min = 0, p->damping_max = 400;
    p->precession_limit = 60 * PI / 180;
    p->power_max = 3000, p->motor_power_max = 5000;
    p->generator_efficiency = 0.9, p->motor_efficiency = 0.85;
    p->threads = 1;
}

static void test_schedule_inner_solve_on_the_ridge(void **state)
{
    (void)state;
    gw_design_scatter *s = one_bin(1.25, 3.0);
    gw_design_params p;
    gw_gyro_params g;
    schedule_one_sea(&p, s, &g);
    gw_design_result r = {.struct_size = sizeof r}, e = {.struct_size = sizeof e};
    gw_design_sea sea = {.struct_size = sizeof sea}, es = {.struct_size = sizeof es};
    gw_assert_ok(gw_design_optimize(&p, &r, &sea, 1));
    /* the grid: every feasible (k, c) of a 41 x 41 lattice over the box, then
       two finer 41 x 41 lattices over +-2 cells around the best point so far */
    double best = -INFINITY, bk = 200, bc = 200, h = 400.0 / 40, k0 = 0, c0 = 0;
    for (int level = 0; level < 3; ++level) {
        if (level > 0) h /= 10, k0 = bk - 20 * h, c0 = bc - 20 * h;
        for (int i = 0; i <= 40; ++i)
            for (int j = 0; j <= 40; ++j) {
                double k = k0 + h * i, c = c0 + h * j;
                if (k < 0 || c < 0 || k > 400 || c > 400) continue;
                if (gw_design_evaluate(&p, g.spin_inertia, g.spin_speed, 1, &k, &c, GW_DESIGN_STAGE_LINEAR, &e,
                                       &es, 1) != GW_OK)
                    continue;
                if (es.precession > p.precession_limit || es.peak_power > p.power_max ||
                    es.motor_peak_power > p.motor_power_max || e.max_real_eig > -p.min_decay_rate)
                    continue;
                if (es.net_power > best) best = es.net_power, bk = k, bc = c;
            }
    }
    print_message("inner solve %.6f W (k %.4g, c %.4g); best feasible grid point %.6f W (k %.4g, c %.4g)\n",
                  sea.net_power, sea.stiffness, sea.damping, best, bk, bc);
    assert_true(best > 0);
    /* the penalised BOBYQA alone stopped at 73.170 W here, 4e-4 below */
    assert_true(sea.net_power >= best * (1 - 2e-5));
    assert_true(sea.precession <= p.precession_limit * (1 + 1e-6));
    /* a larger feasible set never gives less */
    gw_design_result r2 = {.struct_size = sizeof r2};
    gw_design_sea sea2 = {.struct_size = sizeof sea2};
    p.power_max = p.motor_power_max = INFINITY;
    gw_assert_ok(gw_design_optimize(&p, &r2, &sea2, 1));
    print_message("without the power and motor ratings: %.6f W\n", sea2.net_power);
    assert_true(sea2.net_power >= sea.net_power * (1 - 1e-12));
    p.precession_limit = INFINITY;
    gw_design_result r3 = {.struct_size = sizeof r3};
    gw_design_sea sea3 = {.struct_size = sizeof sea3};
    gw_assert_ok(gw_design_optimize(&p, &r3, &sea3, 1));
    print_message("without any rating: %.6f W\n", sea3.net_power);
    assert_true(sea3.net_power >= sea2.net_power * (1 - 1e-12));
    gw_design_scatter_free(s);
}

static void test_unstable_case_refused_and_avoided(void **state)
{
    (void)state;
    const double w = 5.0;
    gw_design_scatter *s = one_bin(2.0, 2 * PI / w);
    gw_design_params p;
    regular_params(&p, s);
    gw_linear_optimum o = {.struct_size = sizeof o};
    gw_assert_ok(gw_linear_optimize(&hull, &gyro, w, GW_PAPER_MOMENT, INFINITY, &o));
    assert_true(o.k_conjugate < 0); /* H > H_max: the conjugate optimum is unstable */
    gw_design_result r, keep;
    memset(&r, 0x77, sizeof r);
    r.struct_size = sizeof r;
    keep = r;
    double k = o.k_conjugate, c = o.c_conjugate;
    gw_assert_status(gw_design_evaluate(&p, gyro.spin_inertia, gyro.spin_speed, 1, &k, &c,
                                        GW_DESIGN_STAGE_LINEAR, &r, NULL, 0),
                     GW_EUNSTABLE);
    assert_memory_equal(&r, &keep, sizeof r);
    /* the optimiser, even allowed negative stiffness, returns a stable design */
    p.stiffness_min = 2.0 * o.k_conjugate;
    p.stiffness_max = 2.0 * o.k_resonant;
    gw_assert_ok(gw_design_optimize(&p, &r, NULL, 0));
    gw_gyro_params g = gyro;
    gw_pto_params pt;
    gw_pto_params_init(&pt);
    pt.stiffness = r.stiffness, pt.damping = r.damping;
    double re[20], im[20];
    size_t n = 0;
    gw_assert_ok(gw_linear_eigenvalues(&hull, &g, &pt, re, im, 20, &n));
    double mx = -INFINITY;
    for (size_t i = 0; i < n; ++i) mx = fmax(mx, re[i]);
    print_message("unstable conjugate k* = %.4g; returned k %.4g, c %.4g, P %.6g W of bound %.6g W, max Re %.3g\n",
                  o.k_conjugate, r.stiffness, r.damping, r.mean_net_power, o.power_bound, mx);
    assert_true(mx <= -p.min_decay_rate * (1 - 1e-9));
    assert_true(r.stiffness > 0.0);
    gw_assert_near(r.max_real_eig, mx, 1e-12, 1e-12);
    assert_true(r.mean_net_power < o.power_bound);
    assert_true(r.mean_net_power > 0.5 * o.power_bound);
    gw_design_scatter_free(s);
}

/* 2 x 2 irregular scatter, J and speed free */
static gw_design_scatter *small_scatter(void)
{
    const double hs[4] = {0.5, 0.5, 1.0, 1.0}, tp[4] = {1.5, 2.0, 1.5, 2.0}, pr[4] = {0.4, 0.3, 0.2, 0.1};
    gw_design_scatter *s = NULL;
    gw_assert_ok(gw_design_scatter_create(4, hs, tp, pr, GW_DESIGN_PERIOD_TP, NULL, NULL, &s));
    return s;
}

static void site_params(gw_design_params *p, const gw_design_scatter *s)
{
    gw_assert_ok(gw_design_params_init(p));
    p->hull = &hull, p->gyro = &gyro, p->scatter = s;
    p->excitation_flat = GW_PAPER_MOMENT;
    p->components = 32;
    p->inertia_min = 1.5, p->inertia_max = 4.0;
    p->speed_min = 100.0, p->speed_max = 300.0;
    p->precession_limit = 60.0 * PI / 180.0;
    p->generator_efficiency = 0.9;
}

/* gw_design_optimize of p on one thread gives *r bit for bit */
static void same_on_one_thread(gw_design_params *p, const gw_design_result *r)
{
    gw_design_result r1 = {.struct_size = sizeof r1};
    p->threads = 1;
    gw_assert_ok(gw_design_optimize(p, &r1, NULL, 0));
    assert_memory_equal(&r1, r, sizeof *r);
}

/* site_params with a 1500 W power rating and a short time-domain refinement on 2 threads */
static void refine_params(gw_design_params *p, const gw_design_scatter *s)
{
    site_params(p, s);
    p->power_max = 1500.0;
    p->refine = 1;
    p->refine_evals = 12;
    p->duration = 80.0, p->window = 60.0;
    p->threads = 2;
}

static void test_scatter_beats_dense_grid(void **state)
{
    (void)state;
    gw_design_scatter *s = small_scatter();
    gw_design_params p;
    site_params(&p, s);
    gw_design_result r;
    r.struct_size = sizeof r;
    gw_assert_ok(gw_design_optimize(&p, &r, NULL, 0));
    /* dense grid over the same box: J (log), speed, k, c; feasible (precession) and stable only */
    gw_design_result g;
    g.struct_size = sizeof g;
    double best = -INFINITY, bj = 0, bw = 0, bk = 0, bc = 0;
    const int n = 9;
    const double kmax = 2.5 * r.stiffness, cmax = 2.5 * r.damping;
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
            for (int i = 1; i <= n; ++i)
                for (int j = 1; j <= n; ++j) {
                    double jj = 1.5 * pow(4.0 / 1.5, a / (n - 1.0)), ww = 100.0 + 200.0 * b / (n - 1.0);
                    double k = kmax * i / n, c = cmax * j / n * pow(jj * ww / (r.spin_inertia * r.spin_speed), 2);
                    gw_status st = gw_design_evaluate(&p, jj, ww, 1, &k, &c, GW_DESIGN_STAGE_LINEAR, &g, NULL, 0);
                    if (st == GW_EUNSTABLE) continue;
                    gw_assert_ok(st);
                    if (g.max_precession > p.precession_limit) continue;
                    if (g.mean_net_power > best) best = g.mean_net_power, bj = jj, bw = ww, bk = k, bc = c;
                }
    print_message("optimum %.6g W (J %.4g, speed %.4g, k %.4g, c %.4g, active 0x%x, %zu evals); "
                  "best of a %d^4 grid %.6g W (J %.4g, speed %.4g, k %.4g, c %.4g)\n",
                  r.mean_net_power, r.spin_inertia, r.spin_speed, r.stiffness, r.damping, r.active,
                  r.evaluations_linear, n, best, bj, bw, bk, bc);
    assert_true(isfinite(best));
    assert_true(r.mean_net_power >= best);
    assert_true(r.max_precession <= p.precession_limit * (1 + 1e-9));
    assert_true(r.max_real_eig < 0);
    gw_design_scatter_free(s);
}

static void test_time_domain_refinement_constraints_hold(void **state)
{
    (void)state;
    gw_design_scatter *s = small_scatter();
    gw_design_params p;
    refine_params(&p, s);
    gw_design_result r;
    gw_design_sea seas[4];
    r.struct_size = sizeof r;
    for (int i = 0; i < 4; ++i) seas[i].struct_size = sizeof seas[i];
    gw_assert_ok(gw_design_optimize(&p, &r, seas, 4));
    assert_int_equal(r.refined, 1);
    print_message("refined: %.6g W (linear optimum %.6g W; linear model at the refined design %.6g W), "
                  "J %.4g speed %.4g k %.4g c %.4g, max precession %.2f deg, active 0x%x, %zu runs\n",
                  r.mean_net_power, r.linear_optimum_power, r.mean_net_power_linear, r.spin_inertia,
                  r.spin_speed, r.stiffness, r.damping, r.max_precession * 180 / PI, r.active,
                  r.evaluations_time);
    /* check it again independently through gw_design_evaluate in the time domain */
    gw_design_result e;
    gw_design_sea es[4];
    e.struct_size = sizeof e;
    for (int i = 0; i < 4; ++i) es[i].struct_size = sizeof es[i];
    gw_assert_ok(gw_design_evaluate(&p, r.spin_inertia, r.spin_speed, 1, &r.stiffness, &r.damping,
                                    GW_DESIGN_STAGE_TIME_DOMAIN, &e, es, 4));
    assert_true(e.mean_net_power == r.mean_net_power); /* the same runs, bit for bit */
    /* the runs' own accuracy check: the energy balance closes (FULL model, dt 0.01 s) */
    print_message("max energy residual %.3g\n", r.max_energy_residual);
    assert_true(r.max_energy_residual > 0.0 && r.max_energy_residual < 1e-6);
    assert_true(e.max_energy_residual == r.max_energy_residual);
    for (int i = 0; i < 4; ++i) {
        assert_true(es[i].energy_residual <= r.max_energy_residual);
        assert_int_equal(es[i].status, GW_OK);
        assert_true(es[i].precession <= p.precession_limit);
        assert_true(es[i].peak_power <= p.power_max);
        gw_assert_near(es[i].absorbed_power, seas[i].absorbed_power, 1e-12, 0);
        assert_true(es[i].net_power <= es[i].absorbed_power); /* eta_g < 1 */
    }
    assert_true(r.max_real_eig < 0);
    same_on_one_thread(&p, &r); /* bit for bit on one thread instead of two */
    gw_design_scatter_free(s);
}

static void test_reproducible(void **state)
{
    (void)state;
    gw_design_scatter *s = small_scatter();
    gw_design_params p;
    site_params(&p, s);
    gw_design_result r1, r2;
    gw_design_sea s1[4], s2[4];
    memset(&r1, 0, sizeof r1), memset(&r2, 0xff, sizeof r2);
    memset(s1, 0, sizeof s1), memset(s2, 0xff, sizeof s2);
    r1.struct_size = r2.struct_size = sizeof r1;
    for (int i = 0; i < 4; ++i) s1[i].struct_size = s2[i].struct_size = sizeof s1[i];
    /* a PTO power rating at half the unconstrained optimum's peak power */
    gw_assert_ok(gw_design_optimize(&p, &r1, s1, 4));
    double pk = 0;
    for (int i = 0; i < 4; ++i) pk = fmax(pk, s1[i].peak_power);
    p.power_max = 0.5 * pk;
    memset(s1, 0, sizeof s1);
    for (int i = 0; i < 4; ++i) s1[i].struct_size = sizeof s1[i];
    gw_assert_ok(gw_design_optimize(&p, &r1, s1, 4));
    gw_assert_ok(gw_design_optimize(&p, &r2, s2, 4));
    assert_memory_equal(&r1, &r2, offsetof(gw_design_result, evaluations_time) + sizeof(size_t));
    for (int i = 0; i < 4; ++i) {
        assert_memory_equal(&s1[i].stiffness, &s2[i].stiffness, sizeof(double));
        assert_memory_equal(&s1[i].net_power, &s2[i].net_power, sizeof(double));
    }
    assert_true(r1.active & GW_DESIGN_ACTIVE_POWER);
    for (int i = 0; i < 4; ++i) assert_true(s1[i].peak_power <= p.power_max * (1 + 1e-9));
    print_message("power rating %.4g W: %.6g W, active 0x%x (twice bit-identical)\n", p.power_max,
                  r1.mean_net_power, r1.active);
    gw_design_scatter_free(s);
}

static void test_schedule_refined_in_the_time_domain(void **state)
{
    (void)state;
    gw_design_scatter *s = small_scatter();
    gw_design_params p;
    site_params(&p, s);
    p.pto_mode = GW_DESIGN_PTO_SCHEDULE;
    p.global_evals = 60, p.local_evals = 40; /* the outer (J, speed) search: each evaluation solves 4 seas */
    p.power_max = 1500.0;
    p.duration = 80.0, p.window = 60.0;
    p.threads = 2;
    p.refine_evals = 10;
    gw_design_result r0 = {.struct_size = sizeof r0}, r = {.struct_size = sizeof r}, e = {.struct_size = sizeof e};
    gw_design_sea s0[4], sr[4], es[4];
    for (int i = 0; i < 4; ++i)
        s0[i].struct_size = sr[i].struct_size = es[i].struct_size = sizeof(gw_design_sea);
    gw_assert_ok(gw_design_optimize(&p, &r0, s0, 4)); /* stage 1 only */
    double k0[4], c0[4], k[4], c[4];
    for (int i = 0; i < 4; ++i) k0[i] = s0[i].stiffness, c0[i] = s0[i].damping;
    /* the stage-1 schedule in the time domain: the refinement's start */
    gw_assert_ok(gw_design_evaluate(&p, r0.spin_inertia, r0.spin_speed, 4, k0, c0, GW_DESIGN_STAGE_TIME_DOMAIN,
                                    &e, es, 4));
    p.refine = 1;
    gw_assert_ok(gw_design_optimize(&p, &r, sr, 4));
    assert_int_equal(r.refined, 1);
    assert_true(r.spin_inertia == r0.spin_inertia && r.spin_speed == r0.spin_speed);
    assert_true(r.evaluations_time >= 4 && r.evaluations_time <= 4 * p.refine_evals);
    print_message("schedule: stage 1 %.6g W (time domain %.6g W), refined %.6g W in %zu runs\n",
                  r0.mean_net_power, e.mean_net_power, r.mean_net_power, r.evaluations_time);
    for (int i = 0; i < 4; ++i) {
        print_message("  sea %d: k %.4g -> %.4g, c %.4g -> %.4g, net %.5g -> %.5g W, eps %.1f deg\n", i, k0[i],
                      sr[i].stiffness, c0[i], sr[i].damping, es[i].net_power, sr[i].net_power,
                      sr[i].precession * 180 / PI);
        assert_true(isnan(sr[i].setting));
        assert_int_equal(sr[i].status, GW_OK);
        /* the start is evaluated and only a strictly better feasible point replaces it */
        if (es[i].precession <= p.precession_limit && es[i].peak_power <= p.power_max)
            assert_true(sr[i].net_power >= es[i].net_power);
        assert_true(sr[i].precession <= p.precession_limit);
        assert_true(sr[i].peak_power <= p.power_max);
        k[i] = sr[i].stiffness, c[i] = sr[i].damping;
    }
    assert_true(r.mean_net_power > e.mean_net_power);
    /* the refined schedule evaluated independently */
    gw_assert_ok(gw_design_evaluate(&p, r.spin_inertia, r.spin_speed, 4, k, c, GW_DESIGN_STAGE_TIME_DOMAIN, &e,
                                    es, 4));
    gw_assert_near(e.mean_net_power, r.mean_net_power, 1e-12, 0);
    for (int i = 0; i < 4; ++i) gw_assert_near(es[i].net_power, sr[i].net_power, 1e-12, 0);
    same_on_one_thread(&p, &r);
    gw_design_scatter_free(s);
}

static void test_limit_setting_and_power_saturation(void **state)
{
    (void)state;
    gw_design_scatter *s = small_scatter();
    gw_design_params p;
    refine_params(&p, s);
    gw_design_result a = {.struct_size = sizeof a}, b = {.struct_size = sizeof b}, e = {.struct_size = sizeof e};
    gw_assert_ok(gw_design_optimize(&p, &a, NULL, 0)); /* no setting, power rating as a constraint */
    assert_true(isnan(a.setting));
    /* the setting free in [30, 60] deg */
    p.setting_min = 30.0 * PI / 180.0, p.setting_max = p.precession_limit;
    gw_design_sea sb[4];
    for (int i = 0; i < 4; ++i) sb[i].struct_size = sizeof sb[i];
    gw_assert_ok(gw_design_optimize(&p, &b, sb, 4));
    print_message("setting: none %.6g W (k %.4g c %.4g); free %.6g W (k %.4g c %.4g, L %.2f deg, max eps %.2f "
                  "deg, active 0x%x)\n",
                  a.mean_net_power, a.stiffness, a.damping, b.mean_net_power, b.stiffness, b.damping,
                  b.setting * 180 / PI, b.max_precession * 180 / PI, b.active);
    assert_true(b.setting >= p.setting_min && b.setting <= p.setting_max);
    assert_true(b.max_precession <= p.precession_limit);
    for (int i = 0; i < 4; ++i) {
        assert_true(sb[i].setting == b.setting);
        assert_true(sb[i].peak_power <= p.power_max);
    }
    /* evaluated at that setting: the same; without it: the limiting damping acted */
    gw_design_params q = p;
    q.setting_min = q.setting_max = b.setting;
    gw_assert_ok(gw_design_evaluate(&q, b.spin_inertia, b.spin_speed, 1, &b.stiffness, &b.damping,
                                    GW_DESIGN_STAGE_TIME_DOMAIN, &e, NULL, 0));
    gw_assert_near(e.mean_net_power, b.mean_net_power, 1e-12, 0);
    assert_true(e.setting == b.setting);
    q.setting_min = q.setting_max = NAN;
    gw_assert_ok(gw_design_evaluate(&q, b.spin_inertia, b.spin_speed, 1, &b.stiffness, &b.damping,
                                    GW_DESIGN_STAGE_TIME_DOMAIN, &e, NULL, 0));
    print_message("  at the same gains without limiting damping: %.6g W, max eps %.2f deg\n", e.mean_net_power,
                  e.max_precession * 180 / PI);
    if (b.max_precession > p.limit_onset * b.setting) assert_true(e.max_precession > b.max_precession);
    else assert_true(e.max_precession == b.max_precession);

    /* a PTO that holds its power rating (clips |T eps'|): where it clips, the
       gimbal is braked less and runs past the precession limit (measured:
       122 deg in Hs 1 m, Tp 1.5 s at a rating 9 % below the unrated peak),
       so the site is infeasible in the time domain: a clear status, nothing
       written. A rating it never reaches changes nothing. */
    gw_design_params r = p;
    r.setting_min = r.setting_max = NAN;
    gw_test_log log;
    memset(&log, 0, sizeof log);
    r.log = gw_test_log_fn, r.log_user = &log;
    gw_design_result c = {.struct_size = sizeof c}, d = {.struct_size = sizeof d};
    gw_design_sea sc[4];
    for (int i = 0; i < 4; ++i) sc[i].struct_size = sizeof sc[i];
    r.refine = 0;
    r.power_max = INFINITY;
    gw_assert_ok(gw_design_optimize(&r, &d, sc, 4));
    double pk = 0;
    for (int i = 0; i < 4; ++i) pk = fmax(pk, sc[i].peak_power);
    r.power_max = 0.91 * pk, r.power_saturates = 1;
    gw_assert_ok(gw_design_optimize(&r, &c, NULL, 0));
    assert_memory_equal(&c, &d, offsetof(gw_design_result, active)); /* the linear stage ignores it */
    gw_assert_ok(gw_design_evaluate(&r, c.spin_inertia, c.spin_speed, 1, &c.stiffness, &c.damping,
                                    GW_DESIGN_STAGE_TIME_DOMAIN, &e, sc, 4));
    print_message("power rating %.4g W held by the PTO: max eps %.1f deg at the linear optimum\n", r.power_max,
                  e.max_precession * 180 / PI);
    assert_true(e.max_precession > r.precession_limit);
    assert_true(e.active & GW_DESIGN_ACTIVE_POWER);
    for (int i = 0; i < 4; ++i) assert_true(sc[i].peak_power <= r.power_max);
    r.refine = 1;
    memset(&c, 0x77, sizeof c);
    c.struct_size = sizeof c;
    gw_design_result keep = c;
    gw_assert_status(gw_design_optimize(&r, &c, NULL, 0), GW_ENOFEASIBLE);
    assert_true(gw_test_log_contains(&log, "infeasible in the time domain"));
    assert_memory_equal(&c, &keep, sizeof c);
    /* a rating above every peak: the same refined design as without one */
    r.power_max = 10.0 * pk;
    gw_assert_ok(gw_design_optimize(&r, &c, NULL, 0));
    r.power_max = INFINITY, r.power_saturates = 0;
    gw_assert_ok(gw_design_optimize(&r, &d, NULL, 0));
    assert_true(c.mean_net_power == d.mean_net_power && c.damping == d.damping);
    gw_design_scatter_free(s);
}

static void test_first_v020_layout_accepted(void **state)
{
    (void)state;
    gw_design_scatter *s = small_scatter();
    gw_design_params p;
    site_params(&p, s);
    p.global_evals = 60, p.local_evals = 40;
    gw_design_result a = {.struct_size = sizeof a}, b = {.struct_size = sizeof b};
    gw_assert_ok(gw_design_optimize(&p, &a, NULL, 0));
    gw_design_params old = p;
    old.struct_size = offsetof(gw_design_params, setting_min);
    old.setting_min = old.setting_max = 1.0, old.power_saturates = 7; /* beyond the old size: not read */
    gw_assert_ok(gw_design_optimize(&old, &b, NULL, 0));
    assert_memory_equal(&a, &b, sizeof a);
    old.struct_size = offsetof(gw_design_params, setting_min) - sizeof(double);
    memset(&b, 0x5a, sizeof b);
    b.struct_size = sizeof b;
    gw_design_result keep = b;
    gw_assert_status(gw_design_optimize(&old, &b, NULL, 0), GW_EINVAL);
    assert_memory_equal(&b, &keep, sizeof b);
    gw_design_scatter_free(s);
}

static void test_infeasible_and_bad_input(void **state)
{
    (void)state;
    gw_design_scatter *s = small_scatter();
    gw_design_params p;
    site_params(&p, s);
    gw_test_log log;
    memset(&log, 0, sizeof log);
    p.log = gw_test_log_fn, p.log_user = &log;
    gw_design_result r, keep;
    gw_design_sea seas[4], seas_keep[4];
    memset(&r, 0x3c, sizeof r);
    r.struct_size = sizeof r;
    keep = r;
    memset(seas, 0x3c, sizeof seas);
    for (int i = 0; i < 4; ++i) seas[i].struct_size = sizeof seas[i];
    memcpy(seas_keep, seas, sizeof seas);
    /* a motor rating no spinning flywheel can meet */
    p.motor_power_max = 1e-9;
    gw_assert_status(gw_design_optimize(&p, &r, seas, 4), GW_ENOFEASIBLE);
    assert_true(gw_test_log_contains(&log, "infeasible"));
    assert_memory_equal(&r, &keep, sizeof r);
    assert_memory_equal(seas, seas_keep, sizeof seas);
    /* the same in a schedule (its outer search over the device) */
    p.pto_mode = GW_DESIGN_PTO_SCHEDULE;
    p.global_evals = 20, p.local_evals = 10;
    gw_assert_status(gw_design_optimize(&p, &r, seas, 4), GW_ENOFEASIBLE);
    assert_memory_equal(&r, &keep, sizeof r);
    assert_memory_equal(seas, seas_keep, sizeof seas);
    site_params(&p, s);
    p.log = gw_test_log_fn, p.log_user = &log;
    p.motor_power_max = INFINITY;
    /* rim speed below the minimum speed */
    p.rim_radius = 0.2, p.rim_speed_max = 10.0;
    gw_assert_status(gw_design_optimize(&p, &r, seas, 4), GW_EINVAL);
    p.rim_radius = 0;
    /* inverted bounds, bad values */
    p.inertia_min = 5.0;
    gw_assert_status(gw_design_optimize(&p, &r, seas, 4), GW_EINVAL);
    p.inertia_min = 1.5;
    p.damping_min = 10, p.damping_max = 1;
    gw_assert_status(gw_design_optimize(&p, &r, seas, 4), GW_EINVAL);
    p.damping_min = p.damping_max = NAN;
    p.precession_limit = NAN;
    gw_assert_status(gw_design_optimize(&p, &r, seas, 4), GW_ENONFINITE);
    p.precession_limit = 1.0;
    p.generator_efficiency = 1.5;
    gw_assert_status(gw_design_optimize(&p, &r, seas, 4), GW_EINVAL);
    p.generator_efficiency = 1.0;
    p.excitation_flat = 0.0;
    gw_assert_status(gw_design_optimize(&p, &r, seas, 4), GW_EINVAL);
    p.excitation_flat = GW_PAPER_MOMENT;
    /* the precession limit setting and the time-domain PTO */
    p.setting_min = 1.0, p.setting_max = 0.5; /* inverted */
    gw_assert_status(gw_design_optimize(&p, &r, seas, 4), GW_EINVAL);
    assert_true(gw_test_log_contains(&log, "setting"));
    p.setting_min = -0.1, p.setting_max = 0.5;
    gw_assert_status(gw_design_optimize(&p, &r, seas, 4), GW_EINVAL);
    p.setting_min = 0.1, p.setting_max = INFINITY;
    gw_assert_status(gw_design_optimize(&p, &r, seas, 4), GW_ENONFINITE);
    p.setting_min = p.setting_max = NAN;
    p.limit_onset = 1.0;
    gw_assert_status(gw_design_optimize(&p, &r, seas, 4), GW_EINVAL);
    p.limit_onset = NAN;
    gw_assert_status(gw_design_optimize(&p, &r, seas, 4), GW_ENONFINITE);
    p.limit_onset = 0.7;
    p.limit_gain = -1.0;
    gw_assert_status(gw_design_optimize(&p, &r, seas, 4), GW_EINVAL);
    p.limit_gain = 50.0;
    p.power_saturates = 2;
    gw_assert_status(gw_design_optimize(&p, &r, seas, 4), GW_EINVAL);
    p.power_saturates = 0;
    gw_assert_status(gw_design_optimize(&p, &r, seas, 3), GW_EINVAL);  /* cap too small */
    gw_assert_status(gw_design_optimize(NULL, &r, seas, 4), GW_EINVAL);
    gw_assert_status(gw_design_optimize(&p, NULL, seas, 4), GW_EINVAL);
    p.struct_size = 8;
    gw_assert_status(gw_design_optimize(&p, &r, seas, 4), GW_EINVAL);
    p.struct_size = sizeof p;
    assert_memory_equal(&r, &keep, sizeof r);
    assert_memory_equal(seas, seas_keep, sizeof seas);
    double k = 100, c = -1;
    gw_assert_status(gw_design_evaluate(&p, 3.0, 200.0, 1, &k, &c, GW_DESIGN_STAGE_LINEAR, &r, NULL, 0),
                     GW_EINVAL);
    c = 1;
    gw_assert_status(gw_design_evaluate(&p, 3.0, 200.0, 2, &k, &c, GW_DESIGN_STAGE_LINEAR, &r, NULL, 0),
                     GW_EINVAL);
    gw_assert_status(gw_design_evaluate(&p, 3.0, 200.0, 1, &k, &c, 7, &r, NULL, 0), GW_EINVAL);
    assert_memory_equal(&r, &keep, sizeof r);
    gw_design_scatter_free(s);
}

/* every allocation of the library can fail: a clear GW_ENOMEM, nothing written, nothing leaked */
static void test_allocation_failures(void **state)
{
    (void)state;
    gw_design_scatter *s = small_scatter();
    gw_design_params p;
    site_params(&p, s);
    p.global_evals = 20, p.local_evals = 10;
    gw_design_result r, keep;
    gw_design_sea seas[4];
    memset(&r, 0x21, sizeof r);
    r.struct_size = sizeof r;
    keep = r;
    for (int i = 0; i < 4; ++i) seas[i].struct_size = sizeof seas[i];
    gw_alloc_reset();
    gw_assert_ok(gw_design_optimize(&p, &r, seas, 4));
    const long n = gw_alloc_count();
    assert_int_equal(gw_alloc_count(), gw_free_count());
    assert_true(n > 0);
    int failures = 0;
    for (long k = 1; k <= n; ++k) {
        gw_design_result t = keep;
        gw_alloc_reset();
        gw_alloc_fail_nth(k);
        gw_status st = gw_design_optimize(&p, &t, seas, 4);
        gw_alloc_fail_nth(0);
        /* the failed call returned NULL (counted, never freed); everything else was freed */
        assert_int_equal(gw_alloc_count(), gw_free_count() + 1);
        if (st != GW_OK) {
            gw_assert_status(st, GW_ENOMEM);
            assert_memory_equal(&t, &keep, sizeof t);
            ++failures;
        }
    }
    assert_true(failures > 0);
    print_message("%ld allocations per run; each failed once: %d runs returned GW_ENOMEM\n", n, failures);
    gw_design_scatter_free(s);
}

int main(void)
{
    /* built without NLopt: the optimiser is GW_EUNSUP; skip visibly (ctest SKIP_RETURN_CODE 77) */
    if (gw_design_optimize(NULL, NULL, NULL, 0) == GW_EUNSUP) {
        printf("[  SKIP    ] gyrowec was built without NLopt (libnlopt-dev): gw_design_optimize unsupported\n");
        return 77;
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup(test_regular_conjugate, setup),
        cmocka_unit_test_setup(test_regular_describing_function, setup),
        cmocka_unit_test_setup(test_regular_schedule, setup),
        cmocka_unit_test_setup(test_schedule_inner_solve_on_the_ridge, setup),
        cmocka_unit_test_setup(test_unstable_case_refused_and_avoided, setup),
        cmocka_unit_test_setup(test_scatter_beats_dense_grid, setup),
        cmocka_unit_test_setup(test_time_domain_refinement_constraints_hold, setup),
        cmocka_unit_test_setup(test_schedule_refined_in_the_time_domain, setup),
        cmocka_unit_test_setup(test_limit_setting_and_power_saturation, setup),
        cmocka_unit_test_setup(test_first_v020_layout_accepted, setup),
        cmocka_unit_test_setup(test_reproducible, setup),
        cmocka_unit_test_setup(test_infeasible_and_bad_input, setup),
        cmocka_unit_test_setup(test_allocation_failures, setup),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
