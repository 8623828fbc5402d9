/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Site design on the six-DOF body (gw_design_params.body):
 * - the pitch mask with one unit mounted with the identity is the pitch-only
 *   hull: in a regular sea the optimiser recovers the conjugate gains of
 *   physics.md section 4 (gw_linear_optimize) and the pitch-only design's
 *   optimum; on a small irregular scatter the linear and the time-domain
 *   optima equal the pitch-only design's (the body simulator reproduces
 *   gw_sim to rounding);
 * - a coupled body (heave, roll, pitch, yaw; MIMO radiation; twin units on
 *   tilted mounts): the linear stage's power at the optimum equals
 *   gw_body_linear_sea_power (an independent superposition), the returned
 *   design is stable by gw_body_linear_stability with the required margin
 *   (the bare hull decays slower than min_decay_rate: half its rate),
 *   and after the time-domain refinement every constraint holds there; a
 *   schedule at a fixed device is stable per sea state and at least as good
 *   as the best single set;
 * - bad input: a body without RAO, the describing function, a unit axis
 *   with no active rotation: GW_EINVAL, nothing written.
 */
#include "gw_test.h"
#include "gw_paper.h"
#include "gw_body_fixture.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gyrowec/analysis.h>
#include <gyrowec/body_analysis.h>
#include <gyrowec/design.h>

#define PI 3.14159265358979323846
#define NRAO 60

static gw_hull_params hull;
static gw_gyro_params gyro;
static gwt_pitch_body pbody;
static double rao_w[NRAO], rao_re[6 * NRAO], rao_im[6 * NRAO];

/* a flat pitch RAO |X| = 9434 N m/m (the paper's), nothing on the other DOFs */
static int setup_pitch(void **state)
{
    (void)state;
    gw_paper_hull(&hull);
    gw_paper_gyro(&gyro);
    gwt_pitch_body_of(&hull, &pbody);
    memset(rao_re, 0, sizeof rao_re), memset(rao_im, 0, sizeof rao_im);
    for (int i = 0; i < NRAO; ++i) {
        rao_w[i] = 0.1 + 0.5 * i;
        rao_re[6 * i + 4] = GW_PAPER_MOMENT; /* per metre of amplitude: H = 2 m gives 9434 N m */
    }
    return 0;
}

static void body_params(gw_design_params *p, const gw_design_scatter *s)
{
    p->hull = NULL;
    p->body = &pbody.b;
    p->n_units = 1;
    p->rao_n = NRAO, p->rao_omega = rao_w, p->rao_re = rao_re, p->rao_im = rao_im;
    (void)s;
}

static void test_pitch_mask_regular_conjugate(void **state)
{
    (void)state;
    const double w = GW_PAPER_OMEGA, height = 2.0, period = 2 * PI / w, pr = 1.0;
    gw_design_scatter *s = NULL;
    gw_assert_ok(gw_design_scatter_create(1, &height, &period, &pr, GW_DESIGN_PERIOD_TP, NULL, NULL, &s));
    gw_design_params p;
    gw_assert_ok(gw_design_params_init(&p));
    p.hull = &hull, p.gyro = &gyro, p.scatter = s;
    p.sea_kind = GW_DESIGN_SEA_REGULAR;
    p.excitation_flat = GW_PAPER_MOMENT;
    gw_design_result a = {.struct_size = sizeof a}, b = {.struct_size = sizeof b};
    gw_assert_ok(gw_design_optimize(&p, &a, NULL, 0));
    body_params(&p, s);
    gw_assert_ok(gw_design_optimize(&p, &b, NULL, 0));
    gw_linear_optimum o = {.struct_size = sizeof o};
    gw_assert_ok(gw_linear_optimize(&hull, &gyro, w, GW_PAPER_MOMENT, INFINITY, &o));
    print_message("regular, pitch-mask body: k %.9g c %.9g P %.9g W; pitch-only design k %.9g c %.9g P %.9g W; "
                  "conjugate k* %.9g c* %.9g bound %.9g W\n",
                  b.stiffness, b.damping, b.mean_net_power, a.stiffness, a.damping, a.mean_net_power,
                  o.k_conjugate, o.c_conjugate, o.power_bound);
    gw_assert_near(b.stiffness, o.k_conjugate, 1e-4, 0);
    gw_assert_near(b.damping, o.c_conjugate, 1e-4, 0);
    gw_assert_near(b.mean_net_power, o.power_bound, 1e-8, 0);
    gw_assert_near(b.stiffness, a.stiffness, 1e-6, 0);
    gw_assert_near(b.damping, a.damping, 1e-6, 0);
    gw_assert_near(b.max_real_eig, a.max_real_eig, 1e-6, 0); /* at gains 5e-8 apart */
    gw_design_scatter_free(s);
}

static void test_pitch_mask_scatter_equals_pitch_design(void **state)
{
    (void)state;
    const double hs[3] = {0.5, 1.0, 1.0}, tp[3] = {1.5, 1.5, 2.0}, pr[3] = {0.5, 0.3, 0.2};
    gw_design_scatter *s = NULL;
    gw_assert_ok(gw_design_scatter_create(3, hs, tp, pr, GW_DESIGN_PERIOD_TP, NULL, NULL, &s));
    gw_design_params p;
    gw_assert_ok(gw_design_params_init(&p));
    p.hull = &hull, p.gyro = &gyro, p.scatter = s;
    p.excitation_flat = GW_PAPER_MOMENT;
    p.components = 24;
    p.speed_min = 150.0, p.speed_max = 300.0;
    p.precession_limit = 60.0 * PI / 180.0;
    p.refine = 1, p.refine_evals = 6;
    p.duration = 40.0, p.window = 30.0;
    p.threads = 2;
    gw_design_result a = {.struct_size = sizeof a}, b = {.struct_size = sizeof b};
    gw_design_sea sa[3], sb[3];
    for (int i = 0; i < 3; ++i) sa[i].struct_size = sb[i].struct_size = sizeof sa[i];
    gw_assert_ok(gw_design_optimize(&p, &a, sa, 3));
    body_params(&p, s);
    gw_assert_ok(gw_design_optimize(&p, &b, sb, 3));
    print_message("scatter: pitch-only %.9g W (linear %.9g W, speed %.6g, k %.6g, c %.6g); pitch-mask body "
                  "%.9g W (linear %.9g W, speed %.6g, k %.6g, c %.6g)\n",
                  a.mean_net_power, a.linear_optimum_power, a.spin_speed, a.stiffness, a.damping, b.mean_net_power,
                  b.linear_optimum_power, b.spin_speed, b.stiffness, b.damping);
    assert_int_equal(b.refined, 1);
    gw_assert_near(b.linear_optimum_power, a.linear_optimum_power, 1e-8, 0);
    gw_assert_near(b.mean_net_power, a.mean_net_power, 1e-6, 0);
    gw_assert_near(b.spin_speed, a.spin_speed, 1e-6, 0);
    for (int i = 0; i < 3; ++i) {
        gw_assert_near(sb[i].precession, sa[i].precession, 1e-6, 0);
        gw_assert_near(sb[i].absorbed_power, sa[i].absorbed_power, 1e-6, 0);
    }
    assert_true(b.max_energy_residual < 1e-6);
    gw_design_scatter_free(s);
}

/* the fixture's coupled body with twin units on tilted mounts and a
   synthetic per-DOF RAO */
static gw_body_params cbody;
static gwt_rad crad;
static gw_real mounts[18];

static void coupled_setup(void)
{
    gwt_hull(&cbody, GW_DOF_HEAVE | GW_DOF_ROLL | GW_DOF_PITCH | GW_DOF_YAW);
    gwt_radiation(&crad, 0);
    cbody.radiation = &crad.r;
    gwt_mount(mounts, 0.0, 0.2, 0.3);
    gwt_twin(mounts, mounts + 9);
    const double amp[6] = {0, 0, 6000, 900, 3000, 400}, ph[6] = {0, 0, 0.3, -1.0, 1.2, 0.5};
    for (int i = 0; i < NRAO; ++i) {
        rao_w[i] = 0.1 + 0.5 * i;
        for (int d = 0; d < 6; ++d) {
            const double m = amp[d] / (1.0 + 0.05 * rao_w[i] * rao_w[i]), a = ph[d] - 0.1 * rao_w[i];
            rao_re[6 * i + d] = m * cos(a), rao_im[6 * i + d] = m * sin(a);
        }
    }
}

static const double c_hs[3] = {0.5, 1.0, 1.0}, c_tp[3] = {2.0, 2.5, 3.0}, c_pr[3] = {0.5, 0.3, 0.2};

/* the coupled body's site (3 bins), FULL twin units, 24 components, 60 deg, 2 threads */
static void coupled_problem(gw_design_scatter **s, gw_gyro_params *g, gw_design_params *p)
{
    coupled_setup();
    gw_assert_ok(gw_design_scatter_create(3, c_hs, c_tp, c_pr, GW_DESIGN_PERIOD_TP, NULL, NULL, s));
    gwt_gyro(g, GW_GYRO_FULL, GW_SPIN_HELD);
    gw_assert_ok(gw_design_params_init(p));
    p->gyro = g, p->scatter = *s;
    p->body = &cbody, p->n_units = 2, p->mounts = mounts;
    p->rao_n = NRAO, p->rao_omega = rao_w, p->rao_re = rao_re, p->rao_im = rao_im;
    p->components = 24;
    p->precession_limit = 60.0 * PI / 180.0;
    p->threads = 2;
}

static void test_coupled_body(void **state)
{
    (void)state;
    gw_design_scatter *s = NULL;
    gw_gyro_params g;
    gw_design_params p;
    coupled_problem(&s, &g, &p);
    p.inertia_min = 1.5, p.inertia_max = 4.0;
    p.speed_min = 150.0, p.speed_max = 300.0;
    gw_test_log log;
    memset(&log, 0, sizeof log);
    p.log = gw_test_log_fn, p.log_user = &log;
    gw_design_result r = {.struct_size = sizeof r};
    gw_status rst = gw_design_optimize(&p, &r, NULL, 0);
    if (rst != GW_OK) print_message("log: %s\n", log.text);
    gw_assert_ok(rst);
    /* the linear power at the optimum, independently: the superposition of
       gw_body_linear_response over the same wave components */
    gw_gyro_params gg = g;
    gg.spin_inertia = r.spin_inertia, gg.transverse_inertia = r.transverse_inertia, gg.spin_speed = r.spin_speed;
    gw_pto_params pt;
    gw_pto_params_init(&pt);
    pt.stiffness = r.stiffness, pt.damping = r.damping;
    gw_unit_params us[2];
    for (int u = 0; u < 2; ++u) {
        gw_unit_params_init(&us[u]);
        us[u].gyro = &gg, us[u].pto = &pt;
        memcpy(us[u].mount, mounts + 9 * u, sizeof us[u].mount);
    }
    double total = 0;
    for (size_t i = 0; i < 3; ++i) {
        gw_sea_params sp;
        gw_sea_params_init(&sp);
        sp.spectrum = p.spectrum, sp.gamma = p.gamma, sp.hs = c_hs[i], sp.tp = c_tp[i], sp.components = p.components;
        sp.omega_min = p.band_low * 2 * PI / c_tp[i], sp.omega_max = p.band_high * 2 * PI / c_tp[i];
        sp.seed = p.seed + i;
        gw_real om[24], am[6 * 24], ph[6 * 24];
        gw_body_wave bw;
        gw_assert_ok(gw_body_sea_wave(&sp, NRAO, rao_w, rao_re, rao_im, om, am, ph, 24, &bw));
        double pw = 0;
        gw_assert_ok(gw_body_linear_sea_power(&cbody, us, 2, &bw, NULL, &pw));
        total += c_pr[i] * pw;
    }
    GWT_OUT(gw_linear_stability_result, st);
    gw_assert_ok(gw_body_linear_stability(&cbody, us, 2, &st));
    print_message("coupled body, twin units: %.6g W linear (superposition %.6g W), J %.4g, speed %.5g, "
                  "k %.5g, c %.5g, max precession %.1f deg, active 0x%x; max Re %.4g (design %.4g)\n",
                  r.mean_absorbed_power, total, r.spin_inertia, r.spin_speed, r.stiffness, r.damping,
                  r.max_precession * 180 / PI, r.active, st.max_real, r.max_real_eig);
    gw_assert_near(r.mean_absorbed_power, total, 1e-9, 0);
    assert_int_equal(st.verdict, GW_STABILITY_STABLE);
    /* the margin: min(min_decay_rate, half the bare hull's slowest decay) */
    GWT_OUT(gw_linear_stability_result, bare);
    gw_assert_ok(gw_body_linear_stability(&cbody, NULL, 0, &bare));
    assert_true(bare.max_real < 0.0);
    assert_true(st.max_real <= -fmin(p.min_decay_rate, -0.5 * bare.max_real) * (1 - 1e-9));
    assert_true(gw_test_log_contains(&log, "the body alone decays"));
    gw_assert_near(r.max_real_eig, st.max_real, 1e-12, 1e-14);
    assert_true(r.max_precession <= p.precession_limit * (1 + 1e-9));
    /* refined in the time domain (FULL units): the constraints hold there */
    p.refine = 1, p.refine_evals = 6;
    p.duration = 60.0, p.window = 40.0;
    gw_design_result t = {.struct_size = sizeof t};
    gw_design_sea se[3];
    for (int i = 0; i < 3; ++i) se[i].struct_size = sizeof se[i];
    gw_assert_ok(gw_design_optimize(&p, &t, se, 3));
    print_message("  refined: %.6g W time domain (linear %.6g W), max precession %.1f deg, residual %.2g\n",
                  t.mean_net_power, t.linear_optimum_power, t.max_precession * 180 / PI, t.max_energy_residual);
    assert_int_equal(t.refined, 1);
    for (int i = 0; i < 3; ++i) {
        assert_int_equal(se[i].status, GW_OK);
        assert_true(se[i].precession <= p.precession_limit);
    }
    assert_true(t.max_energy_residual < 1e-5);
    /* the same on one thread, bit for bit */
    gw_design_result t1 = {.struct_size = sizeof t1};
    p.threads = 1;
    gw_assert_ok(gw_design_optimize(&p, &t1, NULL, 0));
    assert_memory_equal(&t1, &t, sizeof t);
    gw_design_scatter_free(s);
}

/* a schedule on the coupled body at a fixed device: each sea state's gains
   stable, and the schedule at least as good as the best single set */
static void test_coupled_body_schedule(void **state)
{
    (void)state;
    gw_design_scatter *s = NULL;
    gw_gyro_params g;
    gw_design_params p;
    coupled_problem(&s, &g, &p);
    gw_design_result one = {.struct_size = sizeof one}, sch = {.struct_size = sizeof sch};
    gw_assert_ok(gw_design_optimize(&p, &one, NULL, 0)); /* J and speed fixed: (k, c) only */
    p.pto_mode = GW_DESIGN_PTO_SCHEDULE;
    gw_design_sea se[3];
    for (int i = 0; i < 3; ++i) se[i].struct_size = sizeof se[i];
    gw_assert_ok(gw_design_optimize(&p, &sch, se, 3));
    print_message("coupled body at a fixed device: one set %.6g W (k %.5g, c %.5g), schedule %.6g W\n",
                  one.mean_net_power, one.stiffness, one.damping, sch.mean_net_power);
    assert_true(sch.mean_net_power >= one.mean_net_power * (1 - 1e-9));
    for (int i = 0; i < 3; ++i) {
        gw_pto_params pt;
        gw_pto_params_init(&pt);
        pt.stiffness = se[i].stiffness, pt.damping = se[i].damping;
        gw_unit_params us[2];
        for (int u = 0; u < 2; ++u) {
            gw_unit_params_init(&us[u]);
            us[u].gyro = &g, us[u].pto = &pt;
            memcpy(us[u].mount, mounts + 9 * u, sizeof us[u].mount);
        }
        GWT_OUT(gw_linear_stability_result, st);
        gw_assert_ok(gw_body_linear_stability(&cbody, us, 2, &st));
        assert_int_equal(st.verdict, GW_STABILITY_STABLE);
        assert_true(se[i].precession <= p.precession_limit * (1 + 1e-9));
    }
    gw_design_scatter_free(s);
}

static void test_bad_input(void **state)
{
    (void)state;
    coupled_setup();
    const double hs = 1.0, tp = 2.0, pr = 1.0;
    gw_design_scatter *s = NULL;
    gw_assert_ok(gw_design_scatter_create(1, &hs, &tp, &pr, GW_DESIGN_PERIOD_TP, NULL, NULL, &s));
    gw_gyro_params g;
    gwt_gyro(&g, GW_GYRO_FULL, GW_SPIN_HELD);
    gw_design_params p;
    gw_assert_ok(gw_design_params_init(&p));
    p.gyro = &g, p.scatter = s, p.body = &cbody, p.n_units = 2, p.mounts = mounts;
    gw_test_log log;
    memset(&log, 0, sizeof log);
    p.log = gw_test_log_fn, p.log_user = &log;
    gw_design_result r;
    memset(&r, 0x5a, sizeof r);
    r.struct_size = sizeof r;
    gw_design_result keep = r;
    gw_assert_status(gw_design_optimize(&p, &r, NULL, 0), GW_EINVAL); /* no RAO */
    assert_true(gw_test_log_contains(&log, "RAO"));
    p.rao_n = NRAO, p.rao_omega = rao_w, p.rao_re = rao_re, p.rao_im = rao_im;
    p.describing_function = 1;
    gw_assert_status(gw_design_optimize(&p, &r, NULL, 0), GW_EINVAL);
    assert_true(gw_test_log_contains(&log, "pitch-only"));
    p.describing_function = 0;
    p.n_units = 0;
    gw_assert_status(gw_design_optimize(&p, &r, NULL, 0), GW_ESIZE);
    p.n_units = 2;
    rao_re[6 * 3 + 2] = NAN;
    gw_assert_status(gw_design_optimize(&p, &r, NULL, 0), GW_ENONFINITE);
    rao_re[6 * 3 + 2] = 1.0;
    cbody.dof_mask = GW_DOF_HEAVE; /* no rotation: the units cannot couple */
    gw_assert_status(gw_design_optimize(&p, &r, NULL, 0), GW_EINVAL);
    assert_true(gw_test_log_contains(&log, "input axis"));
    assert_memory_equal(&r, &keep, sizeof r);
    gw_design_scatter_free(s);
}

int main(void)
{
    if (gw_design_optimize(NULL, NULL, NULL, 0) == GW_EUNSUP) {
        printf("[  SKIP    ] gyrowec was built without NLopt\n");
        return 77;
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup(test_pitch_mask_regular_conjugate, setup_pitch),
        cmocka_unit_test_setup(test_pitch_mask_scatter_equals_pitch_design, setup_pitch),
        cmocka_unit_test(test_coupled_body),
        cmocka_unit_test(test_coupled_body_schedule),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
