/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gw_py_driver: the C side of the Python package's bit-for-bit tests
 * (test_bitwise.py). Each case builds the same model through the C API as
 * the Python test builds through the package, from the same literal inputs,
 * and prints every result as a C99 hex float (%a), which Python reads back
 * with float.fromhex: equality is then equality of the IEEE doubles.
 * Usage: gw_py_driver sizes | pitch | pitchdrag | bodyparity | body FILE | design FILE | causality [FILE]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gyrowec/gyrowec.h>
#include <gyrowec/bem.h>
#include <gyrowec/design.h>

#define PI 3.141592653589793

static int fail(const char *what, gw_status st)
{
    fprintf(stderr, "gw_py_driver: %s: %s\n", what, gw_status_name(st));
    return 1;
}

static void put(const char *key, const double *v, size_t n)
{
    printf("%s", key);
    for (size_t i = 0; i < n; ++i) printf(" %a", v[i]);
    printf("\n");
}

static void put1(const char *key, double v) { put(key, &v, 1); }

static int sizes(void)
{
#define SZ(t) printf("%s %zu\n", #t, sizeof(t))
    SZ(gw_pto_law); SZ(gw_body_params); SZ(gw_radiation_mimo); SZ(gw_unit_params); SZ(gw_body_wave);
    SZ(gw_body_state); SZ(gw_unit_state); SZ(gw_body_energy); SZ(gw_sim_power); SZ(gw_body_linear_result);
    SZ(gw_linear_stability_result); SZ(gw_control_params); SZ(gw_design_params); SZ(gw_design_result);
    SZ(gw_design_sea); SZ(gw_step_stats); SZ(gw_radfit_causality_report);
#undef SZ
    return 0;
}

/* the paper's AUV (gyrowec.paper_case) with a sine spring and reactive damping */
static int pitch(void)
{
    const double num[4] = {6.3731e04, 1.4265e05, 9.8207e04, 0.0};
    const double den[5] = {1.0, 8.1557, 26.2967, 51.6648, 34.5994};
    gw_radfit *f = NULL;
    gw_status st = gw_radfit_from_tf(4, num, den, 4453.64, &f);
    if (st) return fail("gw_radfit_from_tf", st);
    gw_hull_params h;
    gw_hull_params_init(&h);
    h.inertia = 5418.0, h.a_inf = 4453.64, h.restoring = 176604.0;
    st = gw_radfit_state_space(f, &h.radiation);
    gw_radfit_free(f);
    if (st) return fail("gw_radfit_state_space", st);
    gw_gyro_params g;
    gw_gyro_params_init(&g);
    g.spin_inertia = 3.07, g.transverse_inertia = 1.53, g.spin_speed = 2400.0 * 2 * PI / 60;
    g.model = GW_GYRO_FULL, g.spin_mode = GW_SPIN_HELD;
    gw_wave_component c = {9434.0, 4.31, -PI / 2};
    gw_wave w = {1, &c};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.dt = 0.01;
    gw_sim *s = NULL;
    st = gw_sim_create(&sp, &h, &g, NULL, &w, &s);
    if (st) return fail("gw_sim_create", st);
    gw_pto_law law;
    gw_pto_law_init(&law);
    law.spring = GW_PTO_SPRING_SINE, law.reactive = 1;
    law.stiffness = 57.02, law.damping = -0.5, law.torque_max = 500.0;
    if ((st = gw_sim_set_pto_law(s, &law))) return fail("gw_sim_set_pto_law", st);
    if ((st = gw_sim_step(s, 100))) return fail("gw_sim_step", st);
    if ((st = gw_sim_set_pto_torque(s, 10.0))) return fail("gw_sim_set_pto_torque", st);
    if ((st = gw_sim_step(s, 200))) return fail("gw_sim_step", st);
    gw_sim_state x = {.struct_size = sizeof x};
    gw_sim_energy e = {.struct_size = sizeof e};
    gw_sim_power p = {.struct_size = sizeof p};
    gw_sim_get_state(s, &x);
    gw_sim_get_energy(s, &e);
    gw_sim_get_power(s, &p);
    put("state", &x.t, 13);
    put("energy", &e.excitation_work, 6);
    put("power", &p.pto_power, 13);
    gw_sim_free(s);
    return 0;
}

static void put_stats(const char *key, const gw_step_stats *st)
{
    printf("%s %llu %llu %llu %llu %llu %llu %llu\n", key, (unsigned long long)st->steps,
           (unsigned long long)st->substeps, (unsigned long long)st->max_substeps_in_step,
           (unsigned long long)st->resubstepped_damping, (unsigned long long)st->resubstepped_stop,
           (unsigned long long)st->resubstepped_saturation, (unsigned long long)st->rk4_steps);
}

/* the paper's AUV with quadratic hull drag, losses and a commanded torque
 * (test_bitwise.PitchDrag) */
static int pitchdrag(void)
{
    const double num[4] = {6.3731e04, 1.4265e05, 9.8207e04, 0.0};
    const double den[5] = {1.0, 8.1557, 26.2967, 51.6648, 34.5994};
    gw_radfit *f = NULL;
    gw_status st = gw_radfit_from_tf(4, num, den, 4453.64, &f);
    if (st) return fail("gw_radfit_from_tf", st);
    gw_hull_params h;
    gw_hull_params_init(&h);
    h.inertia = 5418.0, h.a_inf = 4453.64, h.restoring = 176604.0;
    st = gw_radfit_state_space(f, &h.radiation);
    gw_radfit_free(f);
    if (st) return fail("gw_radfit_state_space", st);
    gw_gyro_params g;
    gw_gyro_params_init(&g);
    g.spin_inertia = 3.07, g.transverse_inertia = 1.53, g.spin_speed = 2400.0 * 2 * PI / 60;
    g.model = GW_GYRO_FULL, g.spin_mode = GW_SPIN_HELD;
    gw_wave_component c = {9434.0, 4.31, -PI / 2};
    gw_wave w = {1, &c};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.dt = 0.01;
    gw_sim *s = NULL;
    if ((st = gw_sim_create(&sp, &h, &g, NULL, &w, &s))) return fail("gw_sim_create", st);
    gw_pto_law law;
    gw_pto_law_init(&law);
    law.stiffness = 57.02, law.damping = 40.0;
    if ((st = gw_sim_set_pto_law(s, &law))) return fail("gw_sim_set_pto_law", st);
    gw_sim_loss_params lp;
    gw_sim_loss_params_init(&lp);
    lp.generator_efficiency = 0.92, lp.motor_efficiency = 0.88, lp.bearing_viscous = 0.002;
    if ((st = gw_sim_set_losses(s, &lp))) return fail("gw_sim_set_losses", st);
    if ((st = gw_sim_set_quadratic_damping(s, 2.0e4))) return fail("gw_sim_set_quadratic_damping", st);
    if ((st = gw_sim_step(s, 200))) return fail("gw_sim_step", st);
    if ((st = gw_sim_set_pto_torque(s, -12.5))) return fail("gw_sim_set_pto_torque", st);
    if ((st = gw_sim_step(s, 300))) return fail("gw_sim_step", st);
    gw_sim_state x = {.struct_size = sizeof x};
    gw_sim_energy e = {.struct_size = sizeof e};
    gw_sim_power p = {.struct_size = sizeof p};
    gw_step_stats ss = {.struct_size = sizeof ss};
    gw_sim_get_state(s, &x);
    gw_sim_get_energy(s, &e);
    gw_sim_get_power(s, &p);
    gw_sim_get_stats(s, &ss);
    put("state", &x.t, 13);
    put("energy", &e.excitation_work, 7);
    put("power", &p.pto_power, 13);
    put_stats("stats", &ss);
    gw_sim_free(s);
    return 0;
}

/* a six-DOF body without radiation, two units: losses on unit 0, a close end
 * stop on unit 1, commanded torques on both, quadratic drag per DOF
 * (test_bitwise.BodyParity) */
static int bodyparity(void)
{
    gw_body_params b;
    gw_body_params_init(&b);
    b.dof_mask = GW_DOF_ALL;
    const double mass[6] = {1.0e4, 1.0e4, 1.0e4, 2.0e4, 2.0e4, 2.0e4};
    const double rest[6] = {1.0e4, 1.0e4, 1.0e5, 1.0e5, 1.0e5, 1.0e4};
    for (int d = 0; d < 6; ++d) {
        b.mass[7 * d] = mass[d];
        b.a_inf[7 * d] = 1.0e3;
        b.restoring[7 * d] = rest[d];
        b.damping[7 * d] = 1.0e3;
    }
    gw_gyro_params g;
    gw_gyro_params_init(&g);
    g.spin_inertia = 200.0, g.transverse_inertia = 100.0, g.gimbal_inertia[0] = 50.0;
    g.spin_speed = 150.0, g.precession_limit = 0.2;
    const gw_real m[18] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 0, -1, 0, 0, 0, -1};
    gw_unit_params u[2];
    for (int i = 0; i < 2; ++i) {
        gw_unit_params_init(&u[i]);
        u[i].gyro = &g;
        memcpy(u[i].mount, m + 9 * i, 9 * sizeof(gw_real));
    }
    double om = 1.5;
    const double amp[6] = {2.0e3, 0.0, 1.0e4, 0.0, 3.0e4, 0.0}, ph[6] = {0.0, 0.0, 0.3, 0.0, -0.5, 0.0};
    gw_body_wave w = {sizeof w, 1, &om, amp, ph};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.dt = 0.01;
    gw_body_sim *s = NULL;
    gw_status st = gw_body_sim_create(&sp, &b, u, 2, &w, &s);
    if (st) return fail("gw_body_sim_create", st);
    double k = 0;
    gw_pto_resonant_stiffness(&g, 1.5, &k);
    gw_pto_law law;
    gw_pto_law_init(&law);
    law.stiffness = k, law.damping = 3000.0;
    gw_body_sim_set_pto_law(s, 0, &law);
    gw_body_sim_set_pto_law(s, 1, &law);
    gw_sim_loss_params lp;
    gw_sim_loss_params_init(&lp);
    lp.generator_efficiency = 0.9, lp.motor_efficiency = 0.85, lp.bearing_viscous = 0.02, lp.bearing_coulomb = 1.0;
    if ((st = gw_body_sim_set_losses(s, 0, &lp))) return fail("gw_body_sim_set_losses", st);
    if ((st = gw_body_sim_set_endstop(s, 1, 2.0e5, 0.2))) return fail("gw_body_sim_set_endstop", st);
    const gw_real bq[6] = {50.0, 0.0, 2.0e3, 0.0, 5.0e4, 0.0};
    if ((st = gw_body_sim_set_quadratic_damping(s, bq))) return fail("gw_body_sim_set_quadratic_damping", st);
    if ((st = gw_body_sim_step(s, 300))) return fail("gw_body_sim_step", st);
    gw_body_sim_set_pto_torque(s, 0, 150.0);
    gw_body_sim_set_pto_torque(s, 1, -80.0);
    if ((st = gw_body_sim_step(s, 300))) return fail("gw_body_sim_step", st);
    gw_body_state x = {.struct_size = sizeof x};
    gw_body_energy e = {.struct_size = sizeof e};
    gw_step_stats ss = {.struct_size = sizeof ss};
    gw_body_sim_get_state(s, &x);
    gw_body_sim_get_energy(s, &e);
    gw_body_sim_get_stats(s, &ss);
    put("state", &x.t, 13);
    put("energy", &e.excitation_work, 11);
    for (size_t i = 0; i <= 2; ++i) {
        gw_sim_power p = {.struct_size = sizeof p};
        if ((st = gw_body_sim_get_power(s, i, &p))) return fail("gw_body_sim_get_power", st);
        const char *key[3] = {"power0", "power1", "power_sum"};
        put(key[i], &p.pto_power, 13);
    }
    for (size_t i = 0; i < 2; ++i) {
        double es[4];
        if ((st = gw_body_sim_get_endstop(s, i, &es[0], &es[1], &es[2], &es[3])))
            return fail("gw_body_sim_get_endstop", st);
        put(i ? "endstop1" : "endstop0", es, 4);
        gw_unit_state us = {.struct_size = sizeof us};
        gw_body_sim_get_unit(s, i, &us);
        put(i ? "unit1" : "unit0", &us.precession, 9);
    }
    put_stats("stats", &ss);
    gw_body_sim_free(s);
    return 0;
}

typedef struct body_case {
    gw_bem *bem;
    gw_radfit_mimo *mimo;
    gw_radiation_mimo rad;
    gw_body_params b;
    gw_gyro_params g;
    gw_pto_law law;
    gw_real mounts[18];
    size_t nf, k;
    double *omega, *xre, *xim;
} body_case;

/* the Capytaine ellipsoid with twin units (test_bitwise.BODY) */
static int body_setup(const char *path, body_case *B)
{
    gw_hydro_load_params lp;
    gw_hydro_load_params_init(&lp);
    gw_status st = gw_bem_load(path, &lp, &B->bem);
    if (st) return fail("gw_bem_load", st);
    gw_radfit_params rp;
    gw_radfit_params_init(&rp);
    if ((st = gw_radfit_identify_body(B->bem, 0, GW_DOF_ALL, &rp, &B->mimo))) return fail("identify_body", st);
    B->rad.struct_size = sizeof B->rad;
    gw_radfit_mimo_radiation(B->mimo, &B->rad);
    gw_body_params_init(&B->b);
    B->b.dof_mask = GW_DOF_ALL;
    const double mass[6] = {76340.0, 76340.0, 76340.0, 247341.6, 247341.6, 477125.0};
    const double moor[6] = {2.0e4, 2.0e4, 0, 0, 0, 2.0e5};
    double a[36], c[36];
    gw_radfit_mimo_ainf(B->mimo, a);
    gw_bem_get_restoring(B->bem, 0, c);
    for (int i = 0; i < 36; ++i) B->b.a_inf[i] = a[i], B->b.restoring[i] = c[i];
    for (int d = 0; d < 6; ++d) {
        B->b.mass[7 * d] = mass[d];
        B->b.restoring[7 * d] += moor[d];
        B->b.damping[7 * d] = moor[d];
    }
    B->b.radiation = &B->rad;
    gw_gyro_params_init(&B->g);
    B->g.spin_inertia = 200.0, B->g.transverse_inertia = 100.0, B->g.gimbal_inertia[0] = 50.0;
    B->g.spin_speed = 150.0;
    double k = 0;
    gw_pto_resonant_stiffness(&B->g, 2.2, &k);
    gw_pto_law_init(&B->law);
    B->law.stiffness = k, B->law.damping = 4000.0;
    const gw_real m[18] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 0, -1, 0, 0, 0, -1};
    memcpy(B->mounts, m, sizeof m);
    B->nf = gw_bem_frequencies(B->bem);
    B->omega = malloc(B->nf * sizeof(double));
    B->xre = malloc(6 * B->nf * sizeof(double));
    B->xim = malloc(6 * B->nf * sizeof(double));
    gw_bem_get_omega(B->bem, B->omega);
    gw_bem_get_excitation(B->bem, 0, 0, B->xre, B->xim);
    B->k = 0; /* the file's frequency nearest 2.2 rad/s */
    for (size_t i = 0; i < B->nf; ++i)
        if (fabs(B->omega[i] - 2.2) < fabs(B->omega[B->k] - 2.2)) B->k = i;
    return 0;
}

static int body(const char *path)
{
    body_case B;
    if (body_setup(path, &B)) return 1;
    /* the MIMO fit */
    printf("order %zu\n", B.rad.order);
    put("A", B.rad.a, B.rad.order * B.rad.order);
    put("B", B.rad.b, B.rad.order * 6);
    put("C", B.rad.c, 6 * B.rad.order);
    double ai[36], margin = 0;
    gw_radfit_mimo_ainf(B.mimo, ai);
    gw_radfit_mimo_margin(B.mimo, &margin);
    put("a_inf", ai, 36);
    put1("margin", margin);
    for (int i = 1; i <= 6; ++i)
        for (int j = i; j <= 6; ++j) {
            gw_radfit_quality q = {.struct_size = sizeof q};
            if (gw_radfit_mimo_pair_quality(B.mimo, i, j, &q) == GW_OK) {
                char key[32];
                snprintf(key, sizeof key, "r2_%d%d", i, j);
                const double r2[2] = {q.r2_added_mass, q.r2_damping};
                put(key, r2, 2);
            }
        }
    /* a regular wave of 0.25 m at the file's frequency nearest 2.2 rad/s */
    double om = B.omega[B.k], amp[6], ph[6];
    for (int d = 0; d < 6; ++d) {
        double re = B.xre[6 * B.k + (size_t)d], im = B.xim[6 * B.k + (size_t)d];
        amp[d] = 0.25 * hypot(re, im);
        ph[d] = atan2(im, re);
    }
    gw_body_wave w = {sizeof w, 1, &om, amp, ph};
    gw_unit_params u[2];
    for (int i = 0; i < 2; ++i) {
        gw_unit_params_init(&u[i]);
        u[i].gyro = &B.g;
        memcpy(u[i].mount, B.mounts + 9 * i, 9 * sizeof(gw_real));
    }
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.dt = 0.01;
    gw_body_sim *s = NULL;
    gw_status st = gw_body_sim_create(&sp, &B.b, u, 2, &w, &s);
    if (st) return fail("gw_body_sim_create", st);
    gw_pto_law l1 = B.law;
    l1.spring = GW_PTO_SPRING_SINE, l1.reactive = 1, l1.damping = -50.0;
    gw_body_sim_set_pto_law(s, 0, &B.law);
    gw_body_sim_set_pto_law(s, 1, &B.law);
    if ((st = gw_body_sim_step(s, 1000))) return fail("gw_body_sim_step", st);
    gw_body_sim_set_pto_law(s, 1, &l1); /* unit 1: sine spring, reactive damping */
    if ((st = gw_body_sim_step(s, 300))) return fail("gw_body_sim_step", st);
    gw_body_state x = {.struct_size = sizeof x};
    gw_body_energy e = {.struct_size = sizeof e};
    gw_body_sim_get_state(s, &x);
    gw_body_sim_get_energy(s, &e);
    put("state", &x.t, 13);
    put("energy", &e.excitation_work, 10);
    for (size_t i = 0; i < 2; ++i) {
        gw_unit_state us = {.struct_size = sizeof us};
        gw_body_sim_get_unit(s, i, &us);
        put(i ? "unit1" : "unit0", &us.precession, 9);
    }
    /* linear response (both units' k, c) */
    gw_pto_params pp;
    gw_pto_params_init(&pp);
    pp.stiffness = B.law.stiffness, pp.damping = B.law.damping;
    u[0].pto = u[1].pto = &pp;
    const double er[6] = {B.xre[6 * B.k], B.xre[6 * B.k + 1], B.xre[6 * B.k + 2], B.xre[6 * B.k + 3],
                          B.xre[6 * B.k + 4], B.xre[6 * B.k + 5]};
    const double ei[6] = {B.xim[6 * B.k], B.xim[6 * B.k + 1], B.xim[6 * B.k + 2], B.xim[6 * B.k + 3],
                          B.xim[6 * B.k + 4], B.xim[6 * B.k + 5]};
    gw_body_linear_result r = {.struct_size = sizeof r};
    if ((st = gw_body_linear_response(&B.b, u, 2, om, er, ei, &r))) return fail("linear_response", st);
    put("linear", r.x_re, 12);
    put1("linear_power", r.mean_power);
    gw_body_sim_free(s);
    return 0;
}

static int design(const char *path)
{
    body_case B;
    if (body_setup(path, &B)) return 1;
    const double hs[3] = {0.5, 1.0, 1.5}, tp[3] = {3.0, 4.0, 5.0}, wt[3] = {0.2, 0.5, 0.3};
    gw_design_scatter *sc = NULL;
    gw_status st = gw_design_scatter_create(3, hs, tp, wt, GW_DESIGN_PERIOD_TP, NULL, NULL, &sc);
    if (st) return fail("gw_design_scatter_create", st);
    gw_design_params p;
    gw_design_params_init(&p);
    p.gyro = &B.g, p.scatter = sc;
    p.body = &B.b, p.n_units = 2, p.mounts = B.mounts;
    p.rao_n = B.nf, p.rao_omega = B.omega, p.rao_re = B.xre, p.rao_im = B.xim;
    p.inertia_min = 100, p.inertia_max = 400, p.transverse_ratio = 0.5;
    p.speed_min = 100, p.speed_max = 200;
    p.precession_limit = 1.0;
    p.global_evals = 40, p.local_evals = 40;
    gw_design_result r = {.struct_size = sizeof r};
    gw_design_sea se[3];
    for (int i = 0; i < 3; ++i) se[i].struct_size = sizeof se[i];
    const double k = B.law.stiffness, c = B.law.damping;
    if ((st = gw_design_evaluate(&p, 200.0, 150.0, 1, &k, &c, GW_DESIGN_STAGE_LINEAR, &r, se, 3)))
        return fail("gw_design_evaluate", st);
    put("eval", &r.spin_inertia, 13);
    for (int i = 0; i < 3; ++i) put("eval_sea", &se[i].hs, 14);
    if ((st = gw_design_optimize(&p, &r, se, 3))) return fail("gw_design_optimize", st);
    put("opt", &r.spin_inertia, 13);
    for (int i = 0; i < 3; ++i) put("opt_sea", &se[i].hs, 14);
    gw_design_scatter_free(sc);
    return 0;
}

static void put_causality(const char *key, const gw_radfit_causality_report *r, size_t n, const double *e)
{
    char k[64];
    const double v[10] = {r->residual_max, r->omega_at_max, r->residual_rms, r->scale, r->a_inf,
                          r->tail_c1,      r->tail_b,       r->omega_min,    r->omega_max, (double)r->points};
    snprintf(k, sizeof k, "%s_report", key);
    put(k, v, 10);
    snprintf(k, sizeof k, "%s_residual", key);
    put(k, e, n);
}

/* the Kramers-Kronig check of the data (test_bitwise.Causality): the paper's
   Eq. 19 kernel sampled at w_i = 0.05 i, i = 1..240, alone and with a
   Gaussian bump 400 exp(-x^2), x = (w - 2) / 0.2, N m s/rad on B; band 0.3..9 rad/s.
   With FILE: the heave pair of its body 0 (gw_bem_pair, the file's first
   heading), whole band. */
static int causality(const char *path)
{
    gw_radfit_causality_report r = {.struct_size = sizeof r};
    gw_status st;
    if (path) {
        gw_hydro_load_params lp;
        gw_hydro_load_params_init(&lp);
        gw_bem *b = NULL;
        gw_hydro *h = NULL;
        if ((st = gw_bem_load(path, &lp, &b))) return fail("gw_bem_load", st);
        if ((st = gw_bem_pair(b, 0, 3, 3, NAN, &h))) return fail("gw_bem_pair", st);
        size_t n = gw_hydro_size(h);
        double *e = malloc(n * sizeof(double));
        if (!e) return fail("malloc", GW_ENOMEM);
        if ((st = gw_radfit_causality(h, 0.0, 0.0, &r, n, e))) return fail("gw_radfit_causality", st);
        put_causality("heave", &r, n, e);
        free(e);
        gw_hydro_free(h);
        gw_bem_free(b);
        return 0;
    }
    const double num[4] = {6.3731e04, 1.4265e05, 9.8207e04, 0.0};
    const double den[5] = {1.0, 8.1557, 26.2967, 51.6648, 34.5994};
    enum { N = 240 };
    double w[N], a[N], b[N], e[N];
    gw_radfit *f = NULL;
    if ((st = gw_radfit_from_tf(4, num, den, 4453.64, &f))) return fail("gw_radfit_from_tf", st);
    for (int i = 0; i < N; ++i) {
        w[i] = 0.05 * (i + 1);
        if ((st = gw_radfit_eval(f, w[i], &a[i], &b[i]))) return fail("gw_radfit_eval", st);
    }
    gw_radfit_free(f);
    for (int pass = 0; pass < 2; ++pass) {
        if (pass)
            for (int i = 0; i < N; ++i) {
                double x = (w[i] - 2.0) / 0.2;
                b[i] += 400.0 * exp(-(x * x));
            }
        gw_hydro *h = NULL;
        if ((st = gw_hydro_create(N, w, a, b, &h))) return fail("gw_hydro_create", st);
        st = gw_radfit_causality(h, 0.3, 9.0, &r, N, e);
        gw_hydro_free(h);
        if (st) return fail("gw_radfit_causality", st);
        put_causality(pass ? "bump" : "causal", &r, N, e);
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc >= 2 && !strcmp(argv[1], "sizes")) return sizes();
    if (argc >= 2 && !strcmp(argv[1], "pitch")) return pitch();
    if (argc >= 2 && !strcmp(argv[1], "pitchdrag")) return pitchdrag();
    if (argc >= 2 && !strcmp(argv[1], "bodyparity")) return bodyparity();
    if (argc >= 3 && !strcmp(argv[1], "body")) return body(argv[2]);
    if (argc >= 3 && !strcmp(argv[1], "design")) return design(argv[2]);
    if (argc >= 2 && !strcmp(argv[1], "causality")) return causality(argc >= 3 ? argv[2] : NULL);
    fprintf(stderr, "usage: gw_py_driver sizes | pitch | pitchdrag | bodyparity | body FILE | design FILE | "
            "causality [FILE]\n");
    return 2;
}
