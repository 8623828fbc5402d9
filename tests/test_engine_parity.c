/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The features both simulators share through the stepping engine (issue 26),
 * each tested by reduction (physics.md section 9): the six-DOF body with the
 * pitch mask and one identity-mounted unit must give gw_sim's numbers, to
 * 1e-12 relative in double, for losses (efficiencies and bearing friction,
 * every model and spin mode), a commanded PTO torque, an end stop that is
 * hit (its constants set, its torque and dissipated energy), a saturating
 * PTO, a saturation switching inside end-stop steps, a controller, the
 * quadratic drag and the statistics. Statistics are checked against counts
 * known in advance (a stiff-damping case substeps every step, a gimbal
 * pressed into its stop resubsteps every step with the stop's substep
 * count). Drag: a free decay closes the energy balance with
 * drag_loss, and drag_loss is the quadrature of b_q |v|^3 of the samples.
 * A two-unit body: per-unit powers and energies sum to the u = nunits
 * figures, and the balance with friction and end stops closes.
 */
#include "gw_test.h"
#include "gw_paper.h"
#include "gw_body_fixture.h"

#include <math.h>
#include <string.h>

#include <gyrowec/body_io.h>
#include <gyrowec/control.h>
#include <gyrowec/sim.h>

/* the pair: a gw_sim and the same plant as a pitch-mask body */
typedef struct pair {
    gw_sim *ref;
    gw_body_sim *s;
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params p;
} pair;

typedef struct pcase {
    gw_gyro_model model;
    gw_spin_mode spin;
    double c, tmax, limit, wave; /* PTO damping, torque rating, precession limit, wave scale */
} pcase;

static void make_pair(pair *P, const pcase *pc, double dt)
{
    gw_paper_hull(&P->h);
    P->h.linear_damping = (gw_real)500;
    gwt_gyro(&P->g, pc->model, pc->spin);
    P->g.precession_limit = (gw_real)pc->limit;
    gw_pto_params_init(&P->p);
    P->p.stiffness = (gw_real)28.42;
    P->p.damping = (gw_real)pc->c;
    P->p.torque_max = (gw_real)pc->tmax;
    gw_wave_component wc[2] = {{(gw_real)(pc->wave * GW_PAPER_MOMENT), (gw_real)GW_PAPER_OMEGA, (gw_real)-1.5707963267948966},
                               {(gw_real)(pc->wave * 2000), (gw_real)3.1, (gw_real)0.7}};
    gw_wave w = {2, wc};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.dt = (gw_real)dt;
    gw_assert_ok(gw_sim_create(&sp, &P->h, &P->g, &P->p, &w, &P->ref));

    gw_body_params b;
    gw_body_params_init(&b);
    b.dof_mask = GW_DOF_PITCH;
    b.mass[4 * 7] = P->h.inertia;
    b.a_inf[4 * 7] = P->h.a_inf;
    b.restoring[4 * 7] = P->h.restoring;
    b.damping[4 * 7] = P->h.linear_damping;
    const size_t n = P->h.radiation.order;
    gw_real ra[16], rb[4 * 6], rcm[6 * 4];
    memset(rb, 0, sizeof rb);
    memset(rcm, 0, sizeof rcm);
    for (size_t i = 0; i < n * n; ++i) ra[i] = P->h.radiation.a[i];
    for (size_t k = 0; k < n; ++k) {
        rb[k * 6 + 4] = P->h.radiation.b[k];
        rcm[4 * n + k] = P->h.radiation.c[k];
    }
    gw_radiation_mimo rm = {sizeof rm, n, ra, rb, rcm};
    b.radiation = &rm;
    gw_unit_params u;
    gw_unit_params_init(&u);
    u.gyro = &P->g;
    u.pto = &P->p;
    gw_real om[2], amp[12], ph[12];
    memset(amp, 0, sizeof amp);
    memset(ph, 0, sizeof ph);
    for (int k = 0; k < 2; ++k) {
        om[k] = wc[k].omega;
        amp[6 * k + 4] = wc[k].amplitude;
        ph[6 * k + 4] = wc[k].phase;
    }
    gw_body_wave bw = {sizeof bw, 2, om, amp, ph};
    gw_assert_ok(gw_body_sim_create(&sp, &b, &u, 1, &bw, &P->s));
}

static void free_pair(pair *P)
{
    gw_sim_free(P->ref);
    gw_body_sim_free(P->s);
}

/* |a - b| <= tol * scale */
#define CLOSE(a, b, tol, scale) gw_assert_near((a), (b), 0, (tol) * (scale))

/* Step both n steps, comparing the state, the power and energy figures, the
 * end stop and the statistics at the end (tol relative to each group's scale). */
static void run_compare(pair *P, int n, double tol, const char *what)
{
    double ep = 0, ee = 0, sp_ = 0, se = 0;
    for (int i = 0; i < n; ++i) {
        gw_assert_ok(gw_sim_step(P->ref, 1));
        gw_assert_ok(gw_body_sim_step(P->s, 1));
        gw_sim_state a = {.struct_size = sizeof a};
        gw_assert_ok(gw_sim_get_state(P->ref, &a));
        GWT_OUT(gw_body_state, x);
        gw_assert_ok(gw_body_sim_get_state(P->s, &x));
        GWT_OUT(gw_unit_state, us);
        gw_assert_ok(gw_body_sim_get_unit(P->s, 0, &us));
        sp_ = fmax(sp_, fabs(a.pitch));
        ep = fmax(ep, fabs((double)x.x[4] - (double)a.pitch));
        se = fmax(se, fabs(a.precession));
        ee = fmax(ee, fabs((double)us.precession - (double)a.precession));
    }
    gw_sim_power pa = {.struct_size = sizeof pa}, pb = {.struct_size = sizeof pb}, pt = {.struct_size = sizeof pt};
    gw_assert_ok(gw_sim_get_power(P->ref, &pa));
    gw_assert_ok(gw_body_sim_get_power(P->s, 0, &pb));
    gw_assert_ok(gw_body_sim_get_power(P->s, 1, &pt)); /* u = nunits: the sum (one unit) */
    gw_sim_energy ea = {.struct_size = sizeof ea};
    gw_assert_ok(gw_sim_get_energy(P->ref, &ea));
    GWT_OUT(gw_body_energy, eb);
    gw_assert_ok(gw_body_sim_get_energy(P->s, &eb));
    print_message("%s: |pitch| %.3g err %.2e, |eps| %.3g err %.2e; W_pto %.9g vs %.9g, W_gen %.9g vs %.9g, "
                  "W_fric %.6g, W_drag %.6g\n",
                  what, sp_, ep, se, ee, (double)pa.pto_energy, (double)pb.pto_energy,
                  (double)pa.generator_energy, (double)pb.generator_energy, (double)pa.friction_loss,
                  (double)ea.drag_loss);
    assert_true(ep <= tol * fmax(sp_, 1e-3));
    assert_true(ee <= tol * fmax(se, 1e-3));
    /* energies: on the scale of the works done (at least 1 J: the spin alone
     * holds 1e5 J); powers: of the largest power */
    const double es = fmax(fabs(ea.excitation_work) + fabs(pa.pto_energy) + fabs(pa.motor_work) +
                               fabs(ea.damping_loss), 1.0);
    CLOSE(pb.pto_energy, pa.pto_energy, tol, es);
    CLOSE(pb.generator_energy, pa.generator_energy, tol, es);
    CLOSE(pb.motor_work, pa.motor_work, tol, es);
    CLOSE(pb.motor_electrical_energy, pa.motor_electrical_energy, tol, es);
    CLOSE(pb.friction_loss, pa.friction_loss, tol, es);
    CLOSE(pb.net_electrical_energy, pa.net_electrical_energy, tol, es);
    const double ps = fabs(pa.pto_power) + fabs(pa.motor_power) + fabs(pa.generator_power) + 1.0;
    CLOSE(pb.pto_power, pa.pto_power, tol * 1e2, ps);
    CLOSE(pb.generator_power, pa.generator_power, tol * 1e2, ps);
    CLOSE(pb.motor_power, pa.motor_power, tol * 1e2, ps);
    CLOSE(pb.motor_electrical_power, pa.motor_electrical_power, tol * 1e2, ps);
    CLOSE(pb.friction_power, pa.friction_power, tol * 1e2, ps);
    CLOSE(pb.friction_torque, pa.friction_torque, tol * 1e2, fabs(pa.friction_torque) + 1e-6);
    CLOSE(pb.net_electrical_power, pa.net_electrical_power, tol * 1e2, ps);
    assert_memory_equal(&pt, &pb, sizeof pt); /* one unit: the sum is that unit */
    CLOSE(eb.excitation_work, ea.excitation_work, tol, es);
    CLOSE(eb.pto_energy, ea.pto_energy, tol, es);
    CLOSE(eb.motor_work, ea.motor_work, tol, es);
    CLOSE(eb.drag_loss, ea.drag_loss, tol, es);
    CLOSE(eb.friction_loss, pa.friction_loss, tol, es);
    /* gw_sim's damping_loss holds b_v, the stop and the friction */
    CLOSE((double)eb.damping_loss + (double)eb.endstop_loss + (double)eb.friction_loss, ea.damping_loss, tol, es);
    CLOSE(eb.mechanical_energy, ea.mechanical_energy, tol, fabs(ea.mechanical_energy) + es);
    gw_real k1, b1, t1, l1, k2, b2, t2, l2;
    gw_assert_ok(gw_sim_get_endstop(P->ref, &k1, &b1, &t1, &l1));
    gw_assert_ok(gw_body_sim_get_endstop(P->s, 0, &k2, &b2, &t2, &l2));
    assert_true(k1 == k2 && b1 == b2);
    CLOSE(l2, l1, tol, es);
    CLOSE(t2, t1, tol * 1e2, fabs(t1) + 1);
    gw_step_stats sa = {.struct_size = sizeof sa}, sb = {.struct_size = sizeof sb};
    gw_assert_ok(gw_sim_get_stats(P->ref, &sa));
    gw_assert_ok(gw_body_sim_get_stats(P->s, &sb));
    print_message("  stats: steps %llu substeps %llu max %llu damping %llu stop %llu saturation %llu rk4 %llu\n",
                  (unsigned long long)sa.steps, (unsigned long long)sa.substeps,
                  (unsigned long long)sa.max_substeps_in_step, (unsigned long long)sa.resubstepped_damping,
                  (unsigned long long)sa.resubstepped_stop, (unsigned long long)sa.resubstepped_saturation,
                  (unsigned long long)sa.rk4_steps);
    /* the same substep decisions (float: a kink or a stop approach may be
     * detected one step apart by rounding) */
    if (!GW_TEST_FLOAT) assert_memory_equal(&sa, &sb, sizeof sa);
    assert_true(sa.steps == sb.steps);
}

/* The bound of a step at the stop, counted: the Cortex-M4F case of
 * tools/m4count (paper hull and wave, limit 30 deg, no PTO damping: the
 * gyroscopic torque drives the gimbal up to 0.09 rad into the stop, an
 * overdamped contact). Every step's right-hand sides from the statistics:
 * plain steps 4, steps at the stop at least 3 order-6 pieces (21) less the
 * part before a located entry, at most 60 (measured 57 in double;
 * docs/physics.md section 4), and the total is the sum of the steps'.
 * Deterministic: no timing. */
static void test_stats_stop_bound(void **st)
{
    (void)st;
    gw_sim_params sp;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_pto_params pto;
    gw_wave_component comp = gw_paper_component();
    gw_wave wave = {1, &comp};
    gw_sim *s = NULL;
    uint64_t prev = 0, sum = 0, worst = 0, at21 = 0, nstop = 0, pstop = 0;
    gw_sim_params_init(&sp);
    gw_paper_hull(&hull);
    gw_paper_gyro(&gyro);
    gyro.precession_limit = (gw_real)0.5235987756;
    gw_pto_params_init(&pto);
    gw_assert_ok(gw_pto_resonant_stiffness(&gyro, comp.omega, &pto.stiffness));
    pto.damping = 0;
    gw_assert_ok(gw_sim_create(&sp, &hull, &gyro, &pto, &wave, &s));
    for (int i = 0; i < 400; ++i) {
        gw_step_stats x = {.struct_size = sizeof x};
        uint64_t d;
        gw_assert_ok(gw_sim_step(s, 1));
        gw_assert_ok(gw_sim_get_stats(s, &x));
        d = x.rhs_evaluations - prev;
        prev = x.rhs_evaluations;
        sum += d;
        if (d > worst) worst = d;
        at21 += d == 21;
        if (x.resubstepped_stop > pstop) {
            /* a step at the stop: a piece out of contact (4) at least */
            assert_true(d >= 4 && d <= 60);
            nstop++;
        } else {
            assert_true(d == 4); /* a plain step */
        }
        pstop = x.resubstepped_stop;
    }
    {
        gw_step_stats x = {.struct_size = sizeof x};
        gw_assert_ok(gw_sim_get_stats(s, &x));
        print_message("  paper stop case: %llu steps at the stop, %llu of 21 rhs, worst %llu rhs\n",
                      (unsigned long long)nstop, (unsigned long long)at21, (unsigned long long)worst);
        assert_true(x.rhs_evaluations == sum && x.max_rhs_in_step == worst);
        assert_true(x.resubstepped_stop == nstop && nstop > 200 && at21 > 100);
        assert_true(worst <= 60 && worst > 21);
    }
    gw_sim_free(s);
}

static void losses(gw_sim_loss_params *l)
{
    gw_assert_ok(gw_sim_loss_params_init(l));
    l->generator_efficiency = (gw_real)0.85;
    l->motor_efficiency = (gw_real)0.8;
    l->bearing_viscous = (gw_real)2e-3;
    l->bearing_coulomb = (gw_real)0.08;
    l->coulomb_smoothing = (gw_real)2;
}

/* losses on, every model and spin mode, a commanded torque from step 300 */
static void test_losses_and_torque(void **st)
{
    (void)st;
    const gw_gyro_model models[3] = {GW_GYRO_FULL, GW_GYRO_REDUCED, GW_GYRO_LINEAR};
    for (int m = 0; m < 3; ++m)
        for (int sp = 0; sp < 2; ++sp) {
            const pcase pc = {models[m], sp ? GW_SPIN_FREE : GW_SPIN_HELD, 40, INFINITY, INFINITY, 1};
            pair P;
            make_pair(&P, &pc, 0.01);
            gw_sim_loss_params l;
            losses(&l);
            gw_assert_ok(gw_sim_set_losses(P.ref, &l));
            gw_assert_ok(gw_body_sim_set_losses(P.s, 0, &l));
            run_compare(&P, 300, GW_TOL(1e-12, 1e-3), "losses");
            gw_assert_ok(gw_sim_set_pto_torque(P.ref, (gw_real)-35));
            gw_assert_ok(gw_body_sim_set_pto_torque(P.s, 0, (gw_real)-35));
            run_compare(&P, 300, GW_TOL(1e-12, 1e-3), "losses + commanded torque");
            /* reset keeps the commanded torque, the losses, clears the statistics */
            gw_assert_ok(gw_sim_reset(P.ref));
            gw_assert_ok(gw_body_sim_reset(P.s));
            gw_step_stats z = {.struct_size = sizeof z};
            gw_assert_ok(gw_body_sim_get_stats(P.s, &z));
            assert_true(z.steps == 0 && z.substeps == 0 && z.max_substeps_in_step == 0);
            run_compare(&P, 200, GW_TOL(1e-12, 1e-3), "after reset");
            free_pair(&P);
        }
}

/* an end stop that is hit (constants set in both), a saturating PTO, stiff damping */
static void test_stop_saturation(void **st)
{
    (void)st;
    {
        const pcase pc = {GW_GYRO_FULL, GW_SPIN_HELD, 5, INFINITY, 0.6, 1};
        pair P;
        make_pair(&P, &pc, 0.01);
        gw_assert_ok(gw_sim_set_endstop(P.ref, (gw_real)4e3, (gw_real)0.5));
        gw_assert_ok(gw_body_sim_set_endstop(P.s, 0, (gw_real)4e3, (gw_real)0.5));
        run_compare(&P, 800, GW_TOL(1e-12, 1e-3), "stop hit");
        gw_real loss = 0;
        gw_assert_ok(gw_body_sim_get_endstop(P.s, 0, NULL, NULL, NULL, &loss));
        assert_true(loss > 0); /* the stop was hit and dissipated */
        free_pair(&P);
    }
    {
        const pcase pc = {GW_GYRO_FULL, GW_SPIN_FREE, 40, 150, INFINITY, 1};
        pair P;
        make_pair(&P, &pc, 0.01);
        run_compare(&P, 800, GW_TOL(1e-12, 1e-3), "saturation");
        gw_step_stats sa = {.struct_size = sizeof sa};
        gw_assert_ok(gw_sim_get_stats(P.ref, &sa));
        assert_true(sa.resubstepped_saturation > 0);
        free_pair(&P);
    }
}

/* Steps P's gw_sim n steps (its twin body is not stepped) and counts the stop
 * steps (gw_step_stats.resubstepped_stop) whose ends differ in saturation
 * (|T| at torque_max, or |T eps'| at power_max, at one end only). */
static size_t switching_stop_steps(gw_sim *s, int n, double tmax, double pmax, size_t *stop_steps)
{
    size_t sw = 0, ns = 0;
    gw_sim_state x0 = {.struct_size = sizeof x0}, x = {.struct_size = sizeof x};
    gw_assert_ok(gw_sim_get_state(s, &x0));
    for (int i = 0; i < n; ++i) {
        gw_step_stats a = {.struct_size = sizeof a}, b = {.struct_size = sizeof b};
        gw_assert_ok(gw_sim_get_stats(s, &a));
        gw_assert_ok(gw_sim_step(s, 1));
        gw_assert_ok(gw_sim_get_stats(s, &b));
        gw_assert_ok(gw_sim_get_state(s, &x));
        const int s0 = fabs((double)x0.pto_torque) > tmax * (1 - 1e-6) ||
                       fabs((double)x0.pto_torque * (double)x0.precession_rate) > pmax * (1 - 1e-6);
        const int s1 = fabs((double)x.pto_torque) > tmax * (1 - 1e-6) ||
                       fabs((double)x.pto_torque * (double)x.precession_rate) > pmax * (1 - 1e-6);
        if (b.resubstepped_stop > a.resubstepped_stop) {
            ns++;
            sw += s0 != s1;
        }
        x0 = x;
    }
    *stop_steps = ns;
    return sw;
}

static void sat_stop_pair(pair *P, double tmax, double pmax, double limit)
{
    const pcase pc = {GW_GYRO_FULL, GW_SPIN_HELD, 40, tmax, limit, 1};
    make_pair(P, &pc, 0.01);
    if (isfinite(pmax)) {
        gw_pto_law law;
        gw_assert_ok(gw_pto_law_init(&law));
        gw_assert_ok(gw_sim_get_pto_law(P->ref, &law));
        law.power_max = (gw_real)pmax;
        gw_assert_ok(gw_sim_set_pto_law(P->ref, &law));
        gw_assert_ok(gw_body_sim_set_pto_law(P->s, 0, &law));
    }
}

/* A PTO saturation switching inside end-stop steps (the located event of
 * the contact integrator, docs/physics.md section 4, "Saturation inside a
 * contact step"): the stop at 0.9 rad (0.6 rad), PTO damping 40 N m s/rad,
 * torque_max 250 N m and power_max 600 W, 20 s. The body gives gw_sim's
 * numbers to 1e-12 and the same statistics; the case does what it is for:
 * counted on a twin gw_sim, measured 26 (27) of 1208 (1408) stop steps
 * switch. */
static void test_stop_saturation_inside(void **st)
{
    (void)st;
    const double cases[2][3] = {{250, 600, 0.9}, {250, 600, 0.6}};
    for (int k = 0; k < 2; ++k) {
        pair P, Q;
        sat_stop_pair(&Q, cases[k][0], cases[k][1], cases[k][2]);
        size_t ns = 0, sw = switching_stop_steps(Q.ref, 2000, cases[k][0], cases[k][1], &ns);
        print_message("stop %g + saturation: %zu stop steps, %zu switching\n", cases[k][2], ns, sw);
        assert_true(sw > 15 && ns > 1000); /* measured 26 of 1208, 27 of 1408 */
        free_pair(&Q);
        sat_stop_pair(&P, cases[k][0], cases[k][1], cases[k][2]);
        run_compare(&P, 2000, GW_TOL(1e-12, 1e-3), "stop + saturation switching inside contact steps");
        gw_step_stats sa = {.struct_size = sizeof sa};
        gw_assert_ok(gw_sim_get_stats(P.ref, &sa));
        assert_true(sa.resubstepped_stop == ns);
        gw_real loss = 0;
        gw_assert_ok(gw_body_sim_get_endstop(P.s, 0, NULL, NULL, NULL, &loss));
        assert_true(loss > 0);
        free_pair(&P);
    }
}

/* a controller (tracking, limiting, torque rating) on both */
static void test_controller(void **st)
{
    (void)st;
    /* half the paper's wave: the gimbal does not tumble (a chaotic motion
     * would amplify the rounding differences) */
    const pcase pc = {GW_GYRO_FULL, GW_SPIN_HELD, 40, INFINITY, INFINITY, 0.5};
    pair P;
    make_pair(&P, &pc, 0.01);
    gw_control_params cp;
    gw_assert_ok(gw_control_params_init(&cp));
    cp.mode = GW_CONTROL_TRACKING;
    cp.omega_init = (gw_real)(0.8 * GW_PAPER_OMEGA);
    cp.torque_max = (gw_real)120;
    cp.precession_limit = (gw_real)1.1;
    gw_control *c1 = NULL, *c2 = NULL;
    gw_assert_ok(gw_control_create(&cp, &P.h, &P.g, &c1));
    gw_assert_ok(gw_control_create(&cp, &P.h, &P.g, &c2));
    gw_assert_ok(gw_sim_set_controller(P.ref, c1));
    gw_assert_ok(gw_body_sim_set_controller(P.s, 0, c2));
    gw_sim_loss_params l;
    losses(&l);
    gw_assert_ok(gw_sim_set_losses(P.ref, &l));
    gw_assert_ok(gw_body_sim_set_losses(P.s, 0, &l));
    run_compare(&P, 1000, GW_TOL(1e-12, 1e-3), "controller");
    free_pair(&P);
    gw_control_free(c1);
    gw_control_free(c2);
}

/* Known counts: c dt / I_eps = 400 x 0.01 / 1.83 = 2.19 > 0.5 at every
 * step: ceil(2.19 / 0.5) = 5 damping substeps each, no trial step. */
static void test_stats_damping(void **st)
{
    (void)st;
    const pcase pc = {GW_GYRO_REDUCED, GW_SPIN_HELD, 400, INFINITY, INFINITY, 1};
    pair P;
    make_pair(&P, &pc, 0.01);
    const double lam = 400 * 0.01 / (1.53 + 0.3) / 0.5;
    const uint64_t m = (uint64_t)ceil(lam);
    assert_true(m == 5);
    run_compare(&P, 100, GW_TOL(1e-12, 1e-3), "stiff damping");
    gw_step_stats s = {.struct_size = sizeof s};
    gw_assert_ok(gw_sim_get_stats(P.ref, &s));
    assert_true(s.steps == 100 && s.resubstepped_damping == 100 && s.substeps == 100 * m);
    assert_true(s.max_substeps_in_step == m && s.rk4_steps == 100 * m);
    assert_true(s.resubstepped_stop == 0 && s.resubstepped_saturation == 0);
    /* an older, shorter layout: only what fits is written */
    gw_step_stats o;
    memset(&o, 0xab, sizeof o);
    o.struct_size = offsetof(gw_step_stats, max_substeps_in_step);
    gw_assert_ok(gw_body_sim_get_stats(P.s, &o));
    assert_true(o.steps == 100 && o.substeps == 100 * m && o.max_substeps_in_step == 0xababababababababull);
    free_pair(&P);
}

/* Known counts: the gimbal starts at its stop and a commanded torque
 * presses it in (no wave): every step is at the stop, so every step is
 * taken by the engine's contact integrator (docs/physics.md section 4).
 * The first one starts exactly at the limit (not yet in contact, and
 * not near it: |eps| + dt |eps'| = limit): its plain RK4 trial is
 * discarded (4 right-hand sides), its first piece (RK4, half a step: 4)
 * finds the entry and is redone up to it (4), the rest of the step is 3
 * order-6 pieces (21): 33.
 * Once the contact's ringing has decayed every step is 3 order-6 pieces
 * (w_s dt = 1: the rate rule gives 3), 21 right-hand sides, no trial. */
static void test_stats_stop(void **st)
{
    (void)st;
    const pcase pc = {GW_GYRO_FULL, GW_SPIN_HELD, 5, INFINITY, 0.5, 0};
    pair P;
    make_pair(&P, &pc, 0.01);
    gw_assert_ok(gw_sim_set_pto_torque(P.ref, (gw_real)30));
    gw_assert_ok(gw_body_sim_set_pto_torque(P.s, 0, (gw_real)30));
    gw_assert_ok(gw_body_sim_set_unit_state(P.s, 0, (gw_real)0.5, 0));
    gw_sim_free(P.ref);
    {
        gw_sim_params sp;
        gw_sim_params_init(&sp);
        sp.precession0 = (gw_real)0.5;
        gw_assert_ok(gw_sim_create(&sp, &P.h, &P.g, &P.p, NULL, &P.ref));
        gw_assert_ok(gw_sim_set_pto_torque(P.ref, (gw_real)30));
    }
    /* the body has the wave of make_pair at scale 0: zero excitation, as the NULL wave */
    run_compare(&P, 200, GW_TOL(1e-12, 1e-3), "pressed into the stop");
    gw_step_stats s = {.struct_size = sizeof s};
    gw_assert_ok(gw_sim_get_stats(P.ref, &s));
    print_message("  stop stats: substeps %llu max %llu rk4 %llu rhs %llu max rhs %llu\n",
                  (unsigned long long)s.substeps, (unsigned long long)s.max_substeps_in_step,
                  (unsigned long long)s.rk4_steps, (unsigned long long)s.rhs_evaluations,
                  (unsigned long long)s.max_rhs_in_step);
    assert_true(s.steps == 200 && s.resubstepped_stop == 200);
    assert_true(s.resubstepped_damping == 0 && s.resubstepped_saturation == 0);
    /* the first step: trial + RK4 piece + its redo + 3 pieces; none costs more */
    assert_true(s.max_rhs_in_step == 33 && s.rk4_steps == s.substeps + 1);
    assert_true(s.substeps >= 3 * 200 && s.rhs_evaluations >= 21 * 200 + 8);
    {
        /* 100 more steps, settled: exactly 3 pieces and 21 right-hand sides each */
        gw_step_stats s2 = {.struct_size = sizeof s2};
        gw_assert_ok(gw_sim_step(P.ref, 100));
        gw_assert_ok(gw_sim_get_stats(P.ref, &s2));
        print_message("  +100: substeps %llu rhs %llu rk4 %llu\n", (unsigned long long)(s2.substeps - s.substeps),
                      (unsigned long long)(s2.rhs_evaluations - s.rhs_evaluations),
                      (unsigned long long)(s2.rk4_steps - s.rk4_steps));
        assert_true(s2.resubstepped_stop == 300 && s2.substeps - s.substeps == 300);
        assert_true(s2.rhs_evaluations - s.rhs_evaluations == 2100 && s2.rk4_steps - s.rk4_steps == 300);
        assert_true(s2.max_rhs_in_step == 33);
    }
    gw_sim_state a = {.struct_size = sizeof a};
    gw_assert_ok(gw_sim_get_state(P.ref, &a));
    /* pressed into the stop: k (eps - 0.5) + k_pto eps = 30 with k = I_eps 1e4
     * (the contact ringing decays with Hunt-Crossley damping k beta p:
     * about 7 % of the static penetration 8.6e-4 rad is left after 2 s) */
    const double kst = 1.83e4, est = (0.5 * kst + 30) / (kst + 28.42);
    gw_assert_near(a.precession, est, 0, 1.5e-4);
    assert_true(a.precession > 0.5);
    free_pair(&P);
}

/* Quadratic drag: pitch-mask reduction, then a free decay of the hull alone
 * (no gyro): the balance closes with drag_loss, drag_loss = int b_q |v|^3. */
static void test_drag(void **st)
{
    (void)st;
    {
        const pcase pc = {GW_GYRO_FULL, GW_SPIN_HELD, 40, INFINITY, INFINITY, 1};
        pair P;
        make_pair(&P, &pc, 0.01);
        gw_real bq[6] = {5, 5, 5, 5, (gw_real)4e4, 5};
        gw_assert_ok(gw_sim_set_quadratic_damping(P.ref, bq[4]));
        gw_assert_ok(gw_body_sim_set_quadratic_damping(P.s, bq));
        run_compare(&P, 1000, GW_TOL(1e-12, 1e-3), "drag");
        /* stiff drag: 2 b_q |v| dt / m > 0.5 substeps (damping rule) */
        gw_assert_ok(gw_sim_set_quadratic_damping(P.ref, (gw_real)4e6));
        bq[4] = (gw_real)4e6;
        gw_assert_ok(gw_body_sim_set_quadratic_damping(P.s, bq));
        run_compare(&P, 300, GW_TOL(1e-12, 1e-3), "stiff drag");
        gw_step_stats s = {.struct_size = sizeof s};
        gw_assert_ok(gw_sim_get_stats(P.ref, &s));
        assert_true(s.resubstepped_damping > 0);
        /* bad values: unchanged */
        gw_assert_status(gw_sim_set_quadratic_damping(P.ref, (gw_real)-1), GW_EINVAL);
        gw_assert_status(gw_sim_set_quadratic_damping(P.ref, (gw_real)NAN), GW_ENONFINITE);
        gw_assert_status(gw_sim_set_quadratic_damping(NULL, 1), GW_EINVAL);
        bq[4] = (gw_real)-1;
        gw_assert_status(gw_body_sim_set_quadratic_damping(P.s, bq), GW_EINVAL);
        bq[4] = (gw_real)INFINITY;
        gw_assert_status(gw_body_sim_set_quadratic_damping(P.s, bq), GW_ENONFINITE);
        bq[4] = (gw_real)4e6;
        bq[0] = (gw_real)NAN; /* inactive DOF: ignored */
        gw_assert_ok(gw_body_sim_set_quadratic_damping(P.s, bq));
        gw_assert_status(gw_body_sim_set_quadratic_damping(P.s, NULL), GW_EINVAL);
        run_compare(&P, 50, GW_TOL(1e-12, 1e-3), "after refused calls");
        free_pair(&P);
    }
    {
        /* free decay of the hull alone from 0.2 rad */
        gw_hull_params h;
        gw_paper_hull(&h);
        gw_sim_params sp;
        gw_sim_params_init(&sp);
        sp.pitch0 = (gw_real)0.2;
        sp.dt = (gw_real)0.005;
        gw_sim *s = NULL;
        gw_assert_ok(gw_sim_create(&sp, &h, NULL, NULL, NULL, &s));
        const double bq = 2e4;
        gw_assert_ok(gw_sim_set_quadratic_damping(s, (gw_real)bq));
        gw_sim_energy e0 = {.struct_size = sizeof e0};
        gw_assert_ok(gw_sim_get_energy(s, &e0));
        double quad = 0, vprev = 0.0;
        const int n = 4000;
        for (int i = 0; i < n; ++i) {
            gw_assert_ok(gw_sim_step(s, 1));
            gw_sim_state x = {.struct_size = sizeof x};
            gw_assert_ok(gw_sim_get_state(s, &x));
            const double v = x.pitch_rate;
            quad += 0.5 * sp.dt * bq * (fabs(vprev) * vprev * vprev + fabs(v) * v * v); /* trapezoid */
            vprev = v;
        }
        gw_sim_energy e = {.struct_size = sizeof e};
        gw_assert_ok(gw_sim_get_energy(s, &e));
        const double bal = (double)e.excitation_work - ((double)e.mechanical_energy - (double)e0.mechanical_energy) -
                           (double)e.pto_energy - (double)e.radiated_energy - (double)e.damping_loss -
                           (double)e.drag_loss;
        print_message("free decay: E0 %.6g, drag_loss %.6g (trapezoid %.6g), radiated %.6g, residual %.2e\n",
                      (double)e0.mechanical_energy, (double)e.drag_loss, quad, (double)e.radiated_energy, bal);
        assert_true(e.drag_loss > 0.05 * e0.mechanical_energy); /* drag matters in this decay */
        assert_true(fabs(bal) <= GW_TOL(1e-8, 1e-3) * e0.mechanical_energy);
        gw_assert_near(e.drag_loss, quad, GW_TOL(1e-4, 1e-3), 0);
        /* reset keeps b_q: the same decay again */
        gw_assert_ok(gw_sim_reset(s));
        gw_assert_ok(gw_sim_step(s, (size_t)n));
        gw_sim_energy e2 = {.struct_size = sizeof e2};
        gw_assert_ok(gw_sim_get_energy(s, &e2));
        assert_true(e2.drag_loss == e.drag_loss);
        gw_sim_free(s);
    }
}

/* Two units on the six-DOF fixture hull: per-unit figures sum to the
 * totals, and the balance with losses, stops and drag closes. */
static void test_two_units(void **st)
{
    (void)st;
    gw_body_params b;
    gwt_hull(&b, GW_DOF_ALL);
    gwt_rad R;
    gwt_radiation(&R, 0);
    b.radiation = &R.r;
    gw_gyro_params g[2];
    gwt_gyro(&g[0], GW_GYRO_FULL, GW_SPIN_FREE);
    gwt_gyro(&g[1], GW_GYRO_REDUCED, GW_SPIN_HELD);
    g[0].precession_limit = (gw_real)0.5;
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = (gw_real)20;
    p.damping = (gw_real)30;
    gw_unit_params u[2];
    for (int k = 0; k < 2; ++k) {
        gw_unit_params_init(&u[k]);
        u[k].gyro = &g[k];
        u[k].pto = &p;
    }
    gwt_mount(u[1].mount, 0.3, 0.2, 1.1);
    gw_real om[1] = {(gw_real)2.5}, amp[6] = {2000, 1500, 8000, 3000, 9000, 1000}, ph[6] = {0, 1, 2, 3, 4, 5};
    gw_body_wave bw = {sizeof bw, 1, om, amp, ph};
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_body_sim *s = NULL;
    gw_assert_ok(gw_body_sim_create(&sp, &b, u, 2, &bw, &s));
    gw_sim_loss_params l;
    losses(&l);
    for (size_t k = 0; k < 2; ++k) gw_assert_ok(gw_body_sim_set_losses(s, k, &l));
    gw_assert_ok(gw_body_sim_set_pto_torque(s, 1, (gw_real)5));
    const gw_real bq[6] = {100, 100, 300, 500, 800, 200};
    gw_assert_ok(gw_body_sim_set_quadratic_damping(s, bq));
    GWT_OUT(gw_body_energy, e0);
    gw_assert_ok(gw_body_sim_get_energy(s, &e0));
    gw_assert_ok(gw_body_sim_step(s, 2000));
    GWT_OUT(gw_body_energy, e);
    gw_assert_ok(gw_body_sim_get_energy(s, &e));
    gw_sim_power pw[3];
    for (size_t k = 0; k < 3; ++k) {
        memset(&pw[k], 0, sizeof pw[k]);
        pw[k].struct_size = sizeof pw[k];
        gw_assert_ok(gw_body_sim_get_power(s, k, &pw[k]));
    }
    const double es = fabs(e.excitation_work);
    /* sums of two rounded figures against the total: a few ulp (float: 1e-6,
     * 1e-14 is below float's epsilon) */
    CLOSE(pw[0].pto_energy + pw[1].pto_energy, pw[2].pto_energy, GW_TOL(1e-14, 1e-6), es);
    CLOSE(pw[0].generator_energy + pw[1].generator_energy, pw[2].generator_energy, GW_TOL(1e-14, 1e-6), es);
    CLOSE(pw[0].friction_loss + pw[1].friction_loss, pw[2].friction_loss, GW_TOL(1e-14, 1e-6), es);
    CLOSE(pw[0].net_electrical_power + pw[1].net_electrical_power, pw[2].net_electrical_power, GW_TOL(1e-14, 1e-6),
          fabs(pw[2].generator_power) + fabs(pw[2].motor_electrical_power) + 1);
    CLOSE(pw[2].pto_energy, e.pto_energy, GW_TOL(1e-15, 1e-6), es);
    CLOSE(pw[2].friction_loss, e.friction_loss, GW_TOL(1e-15, 1e-6), es);
    CLOSE(pw[2].motor_work, e.motor_work, GW_TOL(1e-15, 1e-6), es);
    assert_true(pw[0].friction_loss > 0 && pw[1].friction_loss > 0 && e.drag_loss > 0);
    /* the instantaneous figures: the total (u = nu) is the sum of the units,
     * and each unit's against the loss model of losses() (independent of the
     * library's: T_f = -b_s w - T_c w / sqrt(w^2 + w_c^2) at the unit's spin
     * rate, eta_g P generating and P / eta_g supplying, P_m / eta_m driving
     * the spin and eta_m P_m braking it) */
    {
        const double ps = fabs(pw[0].pto_power) + fabs(pw[1].pto_power) + fabs(pw[0].motor_power) +
                          fabs(pw[1].motor_power) + fabs(pw[0].friction_power) + fabs(pw[1].friction_power) + 1;
        CLOSE(pw[0].pto_power + pw[1].pto_power, pw[2].pto_power, GW_TOL(1e-14, 1e-6), ps);
        CLOSE(pw[0].generator_power + pw[1].generator_power, pw[2].generator_power, GW_TOL(1e-14, 1e-6), ps);
        CLOSE(pw[0].motor_power + pw[1].motor_power, pw[2].motor_power, GW_TOL(1e-14, 1e-6), ps);
        CLOSE(pw[0].motor_electrical_power + pw[1].motor_electrical_power, pw[2].motor_electrical_power,
              GW_TOL(1e-14, 1e-6), ps);
        CLOSE(pw[0].friction_torque + pw[1].friction_torque, pw[2].friction_torque, GW_TOL(1e-14, 1e-6),
              fabs(pw[0].friction_torque) + fabs(pw[1].friction_torque));
        CLOSE(pw[0].friction_power + pw[1].friction_power, pw[2].friction_power, GW_TOL(1e-14, 1e-6), ps);
        for (size_t k = 0; k < 2; ++k) {
            GWT_OUT(gw_unit_state, us);
            gw_assert_ok(gw_body_sim_get_unit(s, k, &us));
            const double w = us.spin_rate, wc = l.coulomb_smoothing;
            const double tf = -(l.bearing_viscous * w + l.bearing_coulomb * w / sqrt(w * w + wc * wc));
            const double pp = us.pto_power, pm = pw[k].motor_power;
            const double pel = pp > 0 ? l.generator_efficiency * pp : pp / l.generator_efficiency;
            const double mel = pm > 0 ? pm / l.motor_efficiency : l.motor_efficiency * pm;
            print_message("unit %zu: spin %.6g rad/s, T_f %.6g N m, P_pto %.6g W, P_gen %.6g W, P_mot %.6g W, "
                          "P_mel %.6g W\n",
                          k, w, (double)pw[k].friction_torque, pp, (double)pw[k].generator_power, pm,
                          (double)pw[k].motor_electrical_power);
            assert_true(fabs(pp) > 0 && (k == 0 || fabs(pm) > 0)); /* unit 0: a FREE spin, no motor */
            CLOSE(pw[k].friction_torque, tf, GW_TOL(1e-12, 1e-5), fabs(tf));
            CLOSE(pw[k].friction_power, -tf * w, GW_TOL(1e-12, 1e-5), fabs(tf * w));
            CLOSE(pw[k].pto_power, pp, GW_TOL(1e-14, 1e-6), fabs(pp));
            CLOSE(pw[k].generator_power, pel, GW_TOL(1e-12, 1e-5), fabs(pp));
            CLOSE(pw[k].motor_electrical_power, mel, GW_TOL(1e-12, 1e-5), fabs(pm));
            CLOSE(pw[k].net_electrical_power, pel - mel, GW_TOL(1e-12, 1e-5), fabs(pp) + fabs(pm));
        }
    }
    /* efficiency < 1: less electrical energy than shaft energy on the generating side */
    assert_true(pw[2].generator_energy < pw[2].pto_energy);
    gw_real sl0 = 0, sl1 = 0;
    gw_assert_ok(gw_body_sim_get_endstop(s, 0, NULL, NULL, NULL, &sl0));
    gw_assert_ok(gw_body_sim_get_endstop(s, 1, NULL, NULL, NULL, &sl1));
    CLOSE((double)sl0 + (double)sl1, e.endstop_loss, 1e-14, es);
    const double lhs = (double)e.excitation_work + (double)e.external_work + (double)e.motor_work;
    const double rhs = ((double)e.mechanical_energy - (double)e0.mechanical_energy) + (double)e.pto_energy +
                       (double)e.radiated_energy + (double)e.damping_loss + (double)e.restoring_work +
                       (double)e.endstop_loss + (double)e.friction_loss + (double)e.drag_loss;
    print_message("two units: W_exc %.6g, residual %.2e; friction %.4g, drag %.4g, stop %.4g, gen %.6g of %.6g\n",
                  es, lhs - rhs, (double)e.friction_loss, (double)e.drag_loss, (double)e.endstop_loss,
                  (double)pw[2].generator_energy, (double)pw[2].pto_energy);
    assert_true(fabs(lhs - rhs) <= GW_TOL(1e-6, 1e-2) * es);
    /* argument checks */
    gw_assert_status(gw_body_sim_get_power(s, 3, &pw[0]), GW_ESIZE);
    gw_assert_status(gw_body_sim_set_losses(s, 2, &l), GW_ESIZE);
    gw_assert_status(gw_body_sim_set_pto_torque(s, 2, 1), GW_ESIZE);
    gw_assert_status(gw_body_sim_set_pto_torque(s, 0, (gw_real)NAN), GW_ENONFINITE);
    gw_assert_status(gw_body_sim_set_endstop(s, 2, 1, 1), GW_ESIZE);
    gw_assert_status(gw_body_sim_set_endstop(s, 0, 0, 1), GW_EINVAL);
    gw_assert_status(gw_body_sim_set_endstop(s, 0, 1, -1), GW_EINVAL);
    gw_assert_status(gw_body_sim_set_endstop(s, 0, (gw_real)INFINITY, 1), GW_ENONFINITE);
    gw_assert_status(gw_body_sim_get_endstop(s, 2, NULL, NULL, NULL, NULL), GW_ESIZE);
    gw_assert_status(gw_body_sim_get_endstop(NULL, 0, NULL, NULL, NULL, NULL), GW_EINVAL);
    gw_assert_status(gw_body_sim_get_stats(s, NULL), GW_EINVAL);
    gw_assert_status(gw_sim_get_stats(NULL, NULL), GW_EINVAL);
    l.generator_efficiency = (gw_real)1.5;
    gw_assert_status(gw_body_sim_set_losses(s, 0, &l), GW_EINVAL);
    gw_assert_status(gw_body_sim_set_losses(s, 0, NULL), GW_EINVAL);
    gw_body_sim_free(s);
}

/* The body steps only the energy integrals its configuration can make
 * non-zero (gwi_body_audit_span): the others read exactly zero, a lossless
 * unit's electrical energies equal its shaft energies exactly; losses set
 * mid-run are picked up (gw_sim's numbers), and so are losses that a
 * restored state brings into a simulator that was stepping without them. */
static void test_audit_span(void **st)
{
    (void)st;
    const pcase pc = {GW_GYRO_FULL, GW_SPIN_HELD, 40, INFINITY, INFINITY, 1};
    pair P, Q;
    make_pair(&P, &pc, 0.01);
    run_compare(&P, 200, GW_TOL(1e-12, 1e-3), "lossless");
    GWT_OUT(gw_body_energy, e);
    gw_assert_ok(gw_body_sim_get_energy(P.s, &e));
    assert_true(e.external_work == 0 && e.endstop_loss == 0 && e.friction_loss == 0 && e.drag_loss == 0);
    assert_true(e.restoring_work == 0);
    assert_true(fabs(e.pto_energy) > 0 && fabs(e.motor_work) > 0 && fabs(e.excitation_work) > 0);
    gw_sim_power pw = {.struct_size = sizeof pw};
    gw_assert_ok(gw_body_sim_get_power(P.s, 0, &pw));
    assert_true(pw.generator_energy == pw.pto_energy && pw.motor_electrical_energy == pw.motor_work);
    /* losses from step 200 on, in both */
    gw_sim_loss_params l;
    losses(&l);
    gw_assert_ok(gw_sim_set_losses(P.ref, &l));
    gw_assert_ok(gw_body_sim_set_losses(P.s, 0, &l));
    run_compare(&P, 200, GW_TOL(1e-12, 1e-3), "losses mid-run");
    gw_assert_ok(gw_body_sim_get_power(P.s, 0, &pw));
    assert_true(pw.generator_energy < pw.pto_energy && pw.friction_loss > 0);
    /* Q steps lossless, then takes P's state (its losses with it): both go on the same bits */
    make_pair(&Q, &pc, 0.01);
    gw_assert_ok(gw_body_sim_step(Q.s, 50));
    size_t nb = 0;
    gw_assert_ok(gw_body_sim_state_size(P.s, &nb));
    unsigned char *buf = test_malloc(nb);
    gw_assert_ok(gw_body_sim_save_state(P.s, buf, nb));
    gw_assert_ok(gw_body_sim_restore_state(Q.s, buf, nb));
    test_free(buf);
    gw_assert_ok(gw_body_sim_step(P.s, 100));
    gw_assert_ok(gw_body_sim_step(Q.s, 100));
    gw_sim_power qw = {.struct_size = sizeof qw};
    gw_assert_ok(gw_body_sim_get_power(P.s, 0, &pw));
    gw_assert_ok(gw_body_sim_get_power(Q.s, 0, &qw));
    assert_true(qw.generator_energy == pw.generator_energy && qw.motor_electrical_energy == pw.motor_electrical_energy);
    assert_true(qw.friction_loss == pw.friction_loss && qw.pto_energy == pw.pto_energy);
    assert_true(qw.generator_energy != qw.pto_energy);
    free_pair(&Q);
    free_pair(&P);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_losses_and_torque),
        cmocka_unit_test(test_stop_saturation),
        cmocka_unit_test(test_stop_saturation_inside),
        cmocka_unit_test(test_controller),
        cmocka_unit_test(test_stats_damping),
        cmocka_unit_test(test_stats_stop),
        cmocka_unit_test(test_stats_stop_bound),
        cmocka_unit_test(test_drag),
        cmocka_unit_test(test_two_units),
        cmocka_unit_test(test_audit_span),
    };
    return gw_run_tests(tests);
}
