/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * sim: losses (generator and spin-motor efficiencies, spin-bearing
 * friction) and the controller inside the simulator, on the seed paper's AUV.
 *  - the energy balance W_exc + W_mot = dE + W_pto + W_rad + W_loss (friction
 *    inside W_loss) closes to < 1e-6 for every model and spin mode, with a
 *    tracking + limiting + saturating controller and all losses on;
 *  - FREE spin decays as the closed form of J w' = -b w; HELD spin: the motor
 *    supplies exactly the friction torque;
 *  - electrical energies follow the two-sided efficiency rule (checked
 *    against an independent quadrature of the sampled powers);
 *  - a FIXED controller reproduces the gw_pto_params law bit for bit;
 *  - no heap after creation; bad inputs.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include <gyrowec/control.h>

#define GW_PI 3.14159265358979323846

/* loss constants as gw_real (the expectations use the same rounded values) */
static const gw_real ETA_G = 0.85f, ETA_M = 0.8f, BV = 2e-3f, TC = 0.08f, WC = 2;

static void losses(gw_sim_loss_params *l)
{
    gw_assert_ok(gw_sim_loss_params_init(l));
    l->generator_efficiency = ETA_G;
    l->motor_efficiency = ETA_M;
    l->bearing_viscous = BV;
    l->bearing_coulomb = TC;
    l->coulomb_smoothing = WC;
}

static void test_balance_with_losses(void **state)
{
    (void)state;
    const gw_gyro_model models[3] = {GW_GYRO_FULL, GW_GYRO_REDUCED, GW_GYRO_LINEAR};
    for (int m = 0; m < 3; ++m)
        for (int sp_ = 0; sp_ < 2; ++sp_) {
            gw_hull_params h;
            gw_gyro_params g;
            gw_paper_hull(&h);
            h.linear_damping = 800;
            gw_paper_gyro(&g);
            g.gimbal_inertia[0] = 0.3f;
            g.gimbal_inertia[1] = 0.4f;
            g.gimbal_inertia[2] = 0.5f;
            g.model = models[m];
            g.spin_mode = sp_ ? GW_SPIN_FREE : GW_SPIN_HELD;
            g.precession_limit = 1.4f; /* the ratings defeat the limiting: the stop catches it */
            gw_control_params cp;
            gw_control_params_init(&cp);
            cp.mode = GW_CONTROL_TRACKING;
            cp.omega_init = 3.5f;
            cp.precession_limit = 1.0f;
            cp.torque_max = 260;
            cp.power_max = 1500;
            gw_control *c = NULL;
            gw_assert_ok(gw_control_create(&cp, &h, &g, &c));
            gw_sim_params sp;
            gw_sim_params_init(&sp);
            gw_wave_component wc = gw_paper_component();
            gw_wave w = {1, &wc};
            gw_sim *s = NULL;
            gw_assert_ok(gw_sim_create(&sp, &h, &g, NULL, &w, &s));
            gw_sim_loss_params l;
            losses(&l);
            gw_assert_ok(gw_sim_set_losses(s, &l));
            gw_assert_ok(gw_sim_set_controller(s, c));
            gw_sim_energy e0 = {.struct_size = sizeof(gw_sim_energy)}, e = {.struct_size = sizeof(gw_sim_energy)};
            gw_assert_ok(gw_sim_get_energy(s, &e0));
            gw_alloc_reset();
            double maxeps = 0;
            for (int i = 0; i < 6000; ++i) {
                gw_assert_ok(gw_sim_step(s, 1));
                gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
                gw_assert_ok(gw_sim_get_state(s, &x));
                maxeps = fmax(maxeps, fabs(x.precession));
            }
            assert_true(gw_alloc_count() == 0);
            gw_assert_ok(gw_sim_get_energy(s, &e));
            gw_sim_power pw;
            pw.struct_size = sizeof pw;
            gw_assert_ok(gw_sim_get_power(s, &pw));
            double dE = e.mechanical_energy - e0.mechanical_energy;
            double res = e.excitation_work + e.motor_work - dE - e.pto_energy - e.radiated_energy - e.damping_loss;
            double scale = fmax(fmax(fabs(e.excitation_work), fabs(e.motor_work)),
                                fmax(fabs(dE), fmax(fabs(e.pto_energy), fabs(e.radiated_energy))));
            print_message("model %d spin %d: W_exc %.5e W_mot %.4e dE %.3e W_pto %.5e W_loss %.4e "
                          "(friction %.4e) net elec %.4e, max eps %.3f; residual %.2e\n",
                          m, sp_, e.excitation_work, e.motor_work, dE, e.pto_energy, e.damping_loss,
                          pw.friction_loss, pw.net_electrical_energy, maxeps, fabs(res) / scale);
            /* float: round-off of the energy integrals over ~30 RK4
             * substeps per contact step: up to 2.2e-4 measured (the spin is
             * stepped as its deviation from the initial value; as an
             * absolute ~251 rad/s state it rounded to 1.3e-2) */
            assert_true(fabs(res) / scale < GW_TOL(1e-6, 5e-4));
            assert_true(pw.friction_loss > 0);
            assert_true(e.damping_loss > pw.friction_loss);
            gw_assert_near(pw.pto_energy, e.pto_energy, 0, 0);
            gw_assert_near(pw.motor_work, e.motor_work, 0, 0);
            /* the generator never returns more than eta_g of the shaft energy */
            assert_true(pw.generator_energy < 0.85 * pw.pto_energy);
            gw_sim_free(s);
            gw_control_free(c);
        }
}

/* FREE spin, nothing else moving: J w' = -b w - T_c w / sqrt(w^2 + wc^2).
 * With T_c = 0 the solution is w0 exp(-b t / J). */
static void test_free_spin_decay(void **state)
{
    (void)state;
    const gw_gyro_model models[3] = {GW_GYRO_FULL, GW_GYRO_REDUCED, GW_GYRO_LINEAR};
    for (int m = 0; m < 3; ++m) {
        gw_hull_params h;
        gw_gyro_params g;
        gw_paper_hull(&h);
        gw_paper_gyro(&g);
        g.model = models[m];
        g.spin_mode = GW_SPIN_FREE;
        gw_sim_params sp;
        gw_sim_params_init(&sp);
        gw_sim *s = NULL;
        gw_assert_ok(gw_sim_create(&sp, &h, &g, NULL, NULL, &s));
        gw_sim_loss_params l;
        gw_sim_loss_params_init(&l);
        const gw_real b = 0.05f;
        l.bearing_viscous = b;
        gw_assert_ok(gw_sim_set_losses(s, &l));
        gw_assert_ok(gw_sim_step(s, 1000));
        gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
        gw_assert_ok(gw_sim_get_state(s, &x));
        double want = (double)g.spin_speed * exp(-(double)b * 10 / (double)g.spin_inertia);
        gw_assert_near(x.spin_speed, want, GW_TOL(1e-10, 1e-5), 0);
        gw_sim_power pw;
        pw.struct_size = sizeof pw;
        gw_assert_ok(gw_sim_get_power(s, &pw));
        double w0 = g.spin_speed, lost = 0.5 * (double)g.spin_inertia * (w0 * w0 - want * want);
        gw_assert_near(pw.friction_loss, lost, GW_TOL(1e-9, 1e-4), 0);
        gw_assert_near(pw.friction_torque, -(double)b * want, GW_TOL(1e-9, 1e-5), 0);
        assert_true(pw.motor_work == 0 && pw.motor_electrical_energy == 0);
        gw_sim_free(s);
    }
}

/* HELD spin at rest: the motor supplies the friction torque, T_m = -T_f,
 * and its electrical input is T_m w / eta_m. */
static void test_held_motor_supplies_friction(void **state)
{
    (void)state;
    const gw_gyro_model models[3] = {GW_GYRO_FULL, GW_GYRO_REDUCED, GW_GYRO_LINEAR};
    for (int m = 0; m < 3; ++m) {
        gw_hull_params h;
        gw_gyro_params g;
        gw_paper_hull(&h);
        gw_paper_gyro(&g);
        g.model = models[m];
        gw_sim_params sp;
        gw_sim_params_init(&sp);
        gw_sim *s = NULL;
        gw_assert_ok(gw_sim_create(&sp, &h, &g, NULL, NULL, &s));
        gw_sim_loss_params l;
        losses(&l);
        gw_assert_ok(gw_sim_set_losses(s, &l));
        gw_assert_ok(gw_sim_step(s, 500));
        const double w = g.spin_speed;
        const double tf = -((double)BV * w + (double)TC * w / sqrt(w * w + (double)WC * WC));
        gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
        gw_sim_power pw;
        pw.struct_size = sizeof pw;
        gw_assert_ok(gw_sim_get_state(s, &x));
        gw_assert_ok(gw_sim_get_power(s, &pw));
        gw_assert_near(x.motor_torque, -tf, GW_TOL(1e-12, 1e-5), 0);
        gw_assert_near(pw.friction_torque, tf, GW_TOL(1e-12, 1e-5), 0);
        gw_assert_near(pw.motor_power, -tf * w, GW_TOL(1e-12, 1e-5), 0);
        gw_assert_near(pw.motor_electrical_power, -tf * w / (double)ETA_M, GW_TOL(1e-12, 1e-5), 0);
        gw_assert_near(pw.net_electrical_power, tf * w / (double)ETA_M, GW_TOL(1e-12, 1e-5), 0);
        gw_assert_near(pw.friction_loss, -tf * w * 5, GW_TOL(1e-9, 1e-4), 0);
        gw_assert_near(pw.motor_electrical_energy, -tf * w * 5 / (double)ETA_M, GW_TOL(1e-9, 1e-4), 0);
        gw_sim_free(s);
    }
}

/* Electrical integrals against an independent trapezoid quadrature of the
 * sampled instantaneous powers (fine dt), and eta = 1 gives them exactly. */
static void test_electrical_rule(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = 20; /* off resonance: the PTO also drives, P < 0 at times */
    p.damping = 40;
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.dt = 0.0025f;
    gw_wave_component wc = gw_paper_component();
    gw_wave w = {1, &wc};
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, &g, &p, &w, &s));
    gw_sim_loss_params l;
    losses(&l);
    gw_assert_ok(gw_sim_set_losses(s, &l));
    gw_sim_power a, b;
    a.struct_size = b.struct_size = sizeof a;
    double qg = 0, qm = 0, qneg = 0;
    gw_assert_ok(gw_sim_get_power(s, &a));
    for (int i = 0; i < 8000; ++i) {
        gw_assert_ok(gw_sim_step(s, 1));
        gw_assert_ok(gw_sim_get_power(s, &b));
        /* the rule applied by the test to the mechanical powers */
        double ga = a.pto_power >= 0 ? (double)ETA_G * a.pto_power : a.pto_power / (double)ETA_G;
        double gb = b.pto_power >= 0 ? (double)ETA_G * b.pto_power : b.pto_power / (double)ETA_G;
        double ma = a.motor_power >= 0 ? a.motor_power / (double)ETA_M : (double)ETA_M * a.motor_power;
        double mb = b.motor_power >= 0 ? b.motor_power / (double)ETA_M : (double)ETA_M * b.motor_power;
        gw_assert_near(b.generator_power, gb, GW_TOL(1e-6, 1e-3), 1e-6);
        qg += 0.5 * sp.dt * (ga + gb);
        qm += 0.5 * sp.dt * (ma + mb);
        if (b.pto_power < 0) qneg += 1;
        a = b;
    }
    print_message("generator energy %.6e (quadrature %.6e), motor electrical %.6e (%.6e), "
                  "%.0f %% of samples with P < 0\n",
                  b.generator_energy, qg, b.motor_electrical_energy, qm, 100 * qneg / 8000);
    assert_true(qneg > 0);
    gw_assert_near(b.generator_energy, qg, GW_TOL(1e-4, 2e-3), 0);
    gw_assert_near(b.motor_electrical_energy, qm, GW_TOL(1e-3, 5e-3), 1e-3 * fabs(qm));
    gw_assert_near(b.net_electrical_energy, b.generator_energy - b.motor_electrical_energy, 1e-12, 0);

    /* lossless: the electrical integrals are the mechanical ones */
    gw_sim_loss_params l1;
    gw_sim_loss_params_init(&l1);
    gw_assert_ok(gw_sim_set_losses(s, &l1));
    gw_assert_ok(gw_sim_reset(s));
    gw_assert_ok(gw_sim_step(s, 2000));
    gw_assert_ok(gw_sim_get_power(s, &b));
    assert_true(b.generator_energy == b.pto_energy);
    assert_true(b.motor_electrical_energy == b.motor_work);

    /* losses switched on mid-run: the electrical integrals, read from the
     * mechanical ones while lossless, start stepping from their values and
     * then follow the rule (the same quadrature as above, from the switch) */
    gw_assert_ok(gw_sim_set_losses(s, &l));
    gw_assert_ok(gw_sim_get_power(s, &a));
    assert_true(a.generator_energy == b.pto_energy && a.motor_electrical_energy == b.motor_work);
    const double g0 = a.generator_energy, m0 = a.motor_electrical_energy;
    qg = qm = 0;
    for (int i = 0; i < 4000; ++i) {
        gw_assert_ok(gw_sim_step(s, 1));
        gw_assert_ok(gw_sim_get_power(s, &b));
        double ga = a.pto_power >= 0 ? (double)ETA_G * a.pto_power : a.pto_power / (double)ETA_G;
        double gb = b.pto_power >= 0 ? (double)ETA_G * b.pto_power : b.pto_power / (double)ETA_G;
        double ma = a.motor_power >= 0 ? a.motor_power / (double)ETA_M : (double)ETA_M * a.motor_power;
        double mb = b.motor_power >= 0 ? b.motor_power / (double)ETA_M : (double)ETA_M * b.motor_power;
        qg += 0.5 * sp.dt * (ga + gb);
        qm += 0.5 * sp.dt * (ma + mb);
        a = b;
    }
    gw_assert_near(b.generator_energy - g0, qg, GW_TOL(1e-4, 2e-3), 0);
    gw_assert_near(b.motor_electrical_energy - m0, qm, GW_TOL(1e-3, 5e-3), 1e-3 * fabs(qm));
    assert_true(b.generator_energy < b.pto_energy); /* eta < 1 since the switch */

    /* and off again without a reset: still stepped, now with the
     * mechanical increments (the lossy history is kept) */
    const double gs = b.generator_energy, ps = b.pto_energy;
    gw_assert_ok(gw_sim_set_losses(s, &l1));
    gw_assert_ok(gw_sim_step(s, 2000));
    gw_assert_ok(gw_sim_get_power(s, &b));
    gw_assert_near(b.generator_energy - gs, b.pto_energy - ps, GW_TOL(1e-9, 1e-4), 0);
    assert_true(b.generator_energy < b.pto_energy);
    gw_sim_free(s);
}

/* A FIXED controller without limits is the gw_pto_params law, bit for bit. */
static void test_fixed_controller_is_pd(void **state)
{
    (void)state;
    gw_hull_params h;
    gw_gyro_params g;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = 28.42f;
    p.damping = 40;
    p.torque_max = 230;
    gw_control_params cp;
    gw_control_params_init(&cp);
    cp.stiffness = p.stiffness;
    cp.damping = p.damping;
    cp.torque_max = p.torque_max;
    gw_control *c = NULL;
    gw_assert_ok(gw_control_create(&cp, NULL, &g, &c));
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_wave_component wc = gw_paper_component();
    gw_wave w = {1, &wc};
    gw_sim *s1 = NULL, *s2 = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, &g, &p, &w, &s1));
    gw_assert_ok(gw_sim_create(&sp, &h, &g, NULL, &w, &s2));
    gw_assert_ok(gw_sim_set_controller(s2, c));
    gw_assert_ok(gw_sim_step(s1, 3000));
    gw_assert_ok(gw_sim_step(s2, 3000));
    gw_sim_state x1 = {.struct_size = sizeof(gw_sim_state)}, x2 = {.struct_size = sizeof(gw_sim_state)};
    gw_sim_energy e1 = {.struct_size = sizeof(gw_sim_energy)}, e2 = {.struct_size = sizeof(gw_sim_energy)};
    gw_assert_ok(gw_sim_get_state(s1, &x1));
    gw_assert_ok(gw_sim_get_state(s2, &x2));
    gw_assert_ok(gw_sim_get_energy(s1, &e1));
    gw_assert_ok(gw_sim_get_energy(s2, &e2));
    assert_true(memcmp(&x1, &x2, sizeof x1) == 0);
    assert_true(memcmp(&e1, &e2, sizeof e1) == 0);
    assert_true(fabs(x1.pto_torque) > 0);
    gw_sim_free(s1);
    gw_sim_free(s2);
    gw_control_free(c);
}

static void test_bad_inputs(void **state)
{
    (void)state;
    gw_sim_loss_params l, q;
    gw_assert_status(gw_sim_loss_params_init(NULL), GW_EINVAL);
    gw_assert_ok(gw_sim_loss_params_init(&l));
    gw_assert_ok(gw_sim_loss_params_check(&l));
    gw_assert_status(gw_sim_loss_params_check(NULL), GW_EINVAL);
#define BAD(field, value, status)                              \
    do {                                                       \
        q = l;                                                 \
        q.field = value;                                       \
        gw_assert_status(gw_sim_loss_params_check(&q), status);    \
    } while (0)
    BAD(struct_size, 0, GW_EINVAL);
    BAD(generator_efficiency, 0, GW_EINVAL);
    BAD(generator_efficiency, 1.1f, GW_EINVAL);
    BAD(generator_efficiency, (gw_real)NAN, GW_ENONFINITE);
    BAD(motor_efficiency, -0.5f, GW_EINVAL);
    BAD(motor_efficiency, (gw_real)INFINITY, GW_ENONFINITE);
    BAD(bearing_viscous, -1, GW_EINVAL);
    BAD(bearing_viscous, (gw_real)NAN, GW_ENONFINITE);
    BAD(bearing_coulomb, -1, GW_EINVAL);
    BAD(coulomb_smoothing, 0, GW_EINVAL);
    BAD(coulomb_smoothing, (gw_real)INFINITY, GW_ENONFINITE);
#undef BAD
    gw_hull_params h;
    gw_gyro_params g;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_sim *s = NULL, *sh = NULL;
    gw_assert_ok(gw_sim_create(&sp, &h, &g, NULL, NULL, &s));
    gw_assert_ok(gw_sim_create(&sp, &h, NULL, NULL, NULL, &sh));
    gw_assert_status(gw_sim_set_losses(NULL, &l), GW_EINVAL);
    gw_assert_status(gw_sim_set_losses(s, NULL), GW_EINVAL);
    q = l;
    q.motor_efficiency = 2;
    gw_assert_status(gw_sim_set_losses(s, &q), GW_EINVAL);
    gw_assert_status(gw_sim_set_losses(sh, &l), GW_ESTATE);
    gw_sim_power pw, pw0;
    memset(&pw, 0x5a, sizeof pw);
    pw.struct_size = sizeof(size_t) - 1; /* smaller than the struct_size field */
    pw0 = pw;
    gw_assert_status(gw_sim_get_power(s, &pw), GW_EINVAL);
    assert_true(memcmp(&pw, &pw0, sizeof pw) == 0);
    /* a short (older or mirrored) struct: only the fields that fit are written */
    pw.struct_size = offsetof(gw_sim_power, net_electrical_energy);
    pw0 = pw;
    gw_assert_ok(gw_sim_get_power(s, &pw));
    assert_true(pw.struct_size == pw0.struct_size && pw.pto_power == 0);
    assert_true(memcmp(&pw.net_electrical_energy, &pw0.net_electrical_energy, sizeof pw.net_electrical_energy) == 0);
    pw.struct_size = sizeof(size_t); /* nothing but the size: nothing written */
    memset((char *)&pw + sizeof(size_t), 0x5a, sizeof pw - sizeof(size_t));
    pw0 = pw;
    gw_assert_ok(gw_sim_get_power(s, &pw));
    assert_true(memcmp(&pw, &pw0, sizeof pw) == 0);
    gw_assert_status(gw_sim_get_power(NULL, &pw), GW_EINVAL);
    gw_assert_status(gw_sim_get_power(s, NULL), GW_EINVAL);
    pw.struct_size = sizeof pw;
    gw_assert_ok(gw_sim_get_power(sh, &pw)); /* hull alone: all zero */
    assert_true(pw.pto_power == 0 && pw.net_electrical_energy == 0);
    gw_sim_free(s);
    gw_sim_free(sh);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_balance_with_losses),
        cmocka_unit_test(test_free_spin_decay),
        cmocka_unit_test(test_held_motor_supplies_friction),
        cmocka_unit_test(test_electrical_rule),
        cmocka_unit_test(test_fixed_controller_is_pd),
        cmocka_unit_test(test_bad_inputs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
