/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Independent check of the six-DOF equations (physics.md section 9) for
 * tilted mounts with all six DOFs active: the test builds each unit's
 * kinetic energy its own way (FULL: gimbal and flywheel angular velocities
 * from rotation matrices, G = R_u Rx(eps), no a/b/l formulas; REDUCED and
 * LINEAR: the kinetic energies of section 9 as written), takes every
 * derivative of the Lagrangian by finite differences, and checks that the
 * library's accelerations (from two short RK4 steps, Richardson
 * extrapolated) satisfy
 *   hull:    (M + A_inf) v' + B_v v + C x - f_ext = sum_u -(dP_u/dt + w_h x P_u),  P_u = dT_u/dw_h
 *   gimbal:  d/dt dT/d eps' - dT/d eps = T_pto
 *   spin:    d/dt dT/d phi' = T_m (HELD: the library's motor torque; FREE: 0)
 * and that the library's moment on the hull is -(dP/dt + w_h x P).
 */
#include "gw_test.h"
#include "gw_body_fixture.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define NU 2

typedef struct unit_def {
    double R[9];
    double ie_fly, J, ig[3], W0;
    gw_gyro_model model;
} unit_def;

/* T_u(w_h [hull axes], eps, eps', phi') built independently. */
static double T_unit(const unit_def *u, const double wh[3], double e, double ed, double phid)
{
    const double c = cos(e), s = sin(e);
    if (u->model == GW_GYRO_FULL) {
        /* G = R Rx(eps): gimbal axes in hull axes (columns) */
        const double rx[9] = {1, 0, 0, 0, c, -s, 0, s, c};
        double G[9];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                double acc = 0;
                for (int k = 0; k < 3; ++k) acc += u->R[3 * i + k] * rx[3 * k + j];
                G[3 * i + j] = acc;
            }
        /* gimbal angular velocity in hull axes: w_h + eps' p, p = R e1 */
        const double wg[3] = {wh[0] + ed * u->R[0], wh[1] + ed * u->R[3], wh[2] + ed * u->R[6]};
        double og[3];
        for (int j = 0; j < 3; ++j) og[j] = G[j] * wg[0] + G[3 + j] * wg[1] + G[6 + j] * wg[2];
        const double tg = 0.5 * (u->ig[0] * og[0] * og[0] + u->ig[1] * og[1] * og[1] + u->ig[2] * og[2] * og[2]);
        const double of[3] = {og[0], og[1], og[2] + phid};
        const double tf = 0.5 * (u->ie_fly * (of[0] * of[0] + of[1] * of[1]) + u->J * of[2] * of[2]);
        return tg + tf;
    }
    double w[3];
    for (int j = 0; j < 3; ++j) w[j] = u->R[j] * wh[0] + u->R[3 + j] * wh[1] + u->R[6 + j] * wh[2];
    const double Ie = u->ie_fly + u->ig[0], Iy = u->ie_fly + u->ig[1], Iz = u->ig[2] + u->J;
    const double H = u->J * u->W0;
    double T = 0.5 * Ie * (w[0] + ed) * (w[0] + ed) + 0.5 * Iy * w[1] * w[1] + 0.5 * Iz * w[2] * w[2];
    if (u->model == GW_GYRO_REDUCED) T += H * (-w[1] * s + w[2] * c);
    else T += H * (w[2] - w[1] * e);
    return T;
}

/* P = dT/dw_h (exact central difference: T is quadratic in the velocities). */
static void P_unit(const unit_def *u, const double wh[3], double e, double ed, double phid, double P[3])
{
    for (int k = 0; k < 3; ++k) {
        double a[3] = {wh[0], wh[1], wh[2]}, b[3] = {wh[0], wh[1], wh[2]};
        a[k] += 1.0;
        b[k] -= 1.0;
        P[k] = 0.5 * (T_unit(u, a, e, ed, phid) - T_unit(u, b, e, ed, phid));
    }
}

static double Ped(const unit_def *u, const double wh[3], double e, double ed, double phid)
{
    return 0.5 * (T_unit(u, wh, e, ed + 1, phid) - T_unit(u, wh, e, ed - 1, phid));
}

static double Pphi(const unit_def *u, const double wh[3], double e, double ed, double phid)
{
    return 0.5 * (T_unit(u, wh, e, ed, phid + 1) - T_unit(u, wh, e, ed, phid - 1));
}

typedef struct snap {
    double x[6], v[6], e[NU], ed[NU], phid[NU], tpto[NU], tm[NU], mom[NU][3];
} snap;

static void grab(gw_body_sim *s, snap *o)
{
    GWT_OUT(gw_body_state, b);
    gw_assert_ok(gw_body_sim_get_state(s, &b));
    for (int i = 0; i < 6; ++i) {
        o->x[i] = b.x[i];
        o->v[i] = b.v[i];
    }
    for (int u = 0; u < NU; ++u) {
        GWT_OUT(gw_unit_state, us);
        gw_assert_ok(gw_body_sim_get_unit(s, (size_t)u, &us));
        o->e[u] = us.precession;
        o->ed[u] = us.precession_rate;
        o->phid[u] = us.spin_rate;
        o->tpto[u] = us.pto_torque;
        o->tm[u] = us.motor_torque;
        for (int k = 0; k < 3; ++k) o->mom[u][k] = us.moment_on_hull[k];
    }
}

static void check(gw_gyro_model model, gw_spin_mode spin, unsigned mask)
{
    gw_body_params b;
    gwt_hull(&b, mask);
    gw_gyro_params g[NU];
    gw_pto_params p[NU];
    gw_unit_params up[NU];
    unit_def ud[NU];
    const double ang[NU][3] = {{0.3, -0.2, 0.5}, {-0.7, 0.4, 2.0}};
    for (int u = 0; u < NU; ++u) {
        gwt_gyro(&g[u], model, spin);
        gw_pto_params_init(&p[u]);
        p[u].stiffness = (gw_real)(20 + 10 * u);
        p[u].damping = (gw_real)(30 + 15 * u);
        gw_unit_params_init(&up[u]);
        up[u].gyro = &g[u];
        up[u].pto = &p[u];
        gwt_mount(up[u].mount, ang[u][0], ang[u][1], ang[u][2]);
        for (int i = 0; i < 9; ++i) ud[u].R[i] = up[u].mount[i];
        ud[u].ie_fly = g[u].transverse_inertia;
        ud[u].J = g[u].spin_inertia;
        for (int k = 0; k < 3; ++k) ud[u].ig[k] = g[u].gimbal_inertia[k];
        ud[u].W0 = g[u].spin_speed;
        ud[u].model = model;
    }
    const gw_real x0[6] = {0.01, -0.02, 0.03, 0.02, -0.01, 0.015};
    const gw_real v0[6] = {0.02, 0.01, -0.03, 0.05, 0.04, -0.03};
    const gw_real e0[NU] = {0.4, -1.1}, ed0[NU] = {1.5, -0.8};
    const gw_real fx[6] = {100, -50, 200, 30, -80, 20};
    const double h = 1e-5;
    snap s0, s1, s2;
    for (int pass = 0; pass < 3; ++pass) {
        gw_sim_params sp;
        gw_sim_params_init(&sp);
        sp.dt = (gw_real)(pass == 2 ? 2 * h : h);
        gw_body_sim *s = NULL;
        gw_assert_ok(gw_body_sim_create(&sp, &b, up, NU, NULL, &s));
        gw_assert_ok(gw_body_sim_set_state(s, x0, v0));
        for (int u = 0; u < NU; ++u) gw_assert_ok(gw_body_sim_set_unit_state(s, (size_t)u, e0[u], ed0[u]));
        gw_assert_ok(gw_body_sim_set_force(s, fx));
        if (pass == 0) grab(s, &s0);
        else {
            gw_assert_ok(gw_body_sim_step(s, 1));
            grab(s, pass == 1 ? &s1 : &s2);
        }
        gw_body_sim_free(s);
    }
    /* accelerations, Richardson: 2 D(h) - D(2h) */
    double a[6], ea[NU], pa[NU];
    for (int i = 0; i < 6; ++i) a[i] = 2 * (s1.v[i] - s0.v[i]) / h - (s2.v[i] - s0.v[i]) / (2 * h);
    for (int u = 0; u < NU; ++u) {
        ea[u] = 2 * (s1.ed[u] - s0.ed[u]) / h - (s2.ed[u] - s0.ed[u]) / (2 * h);
        pa[u] = 2 * (s1.phid[u] - s0.phid[u]) / h - (s2.phid[u] - s0.phid[u]) / (2 * h);
    }
    /* unit moments from the Lagrangian */
    const double wh[3] = {s0.v[3], s0.v[4], s0.v[5]}, wa[3] = {a[3], a[4], a[5]};
    double fu[6] = {0, 0, 0, 0, 0, 0};
    const double tau = 1e-4;
    double worst = 0;
    for (int u = 0; u < NU; ++u) {
        const unit_def *d = &ud[u];
        const double e = s0.e[u], ed = s0.ed[u], ph = s0.phid[u];
        double P[3], Pp[3], Pm[3];
        double whp[3], whm[3];
        for (int k = 0; k < 3; ++k) {
            whp[k] = wh[k] + tau * wa[k];
            whm[k] = wh[k] - tau * wa[k];
        }
        P_unit(d, wh, e, ed, ph, P);
        P_unit(d, whp, e + tau * ed, ed + tau * ea[u], ph + tau * pa[u], Pp);
        P_unit(d, whm, e - tau * ed, ed - tau * ea[u], ph - tau * pa[u], Pm);
        double m[3];
        const double wxP[3] = {wh[1] * P[2] - wh[2] * P[1], wh[2] * P[0] - wh[0] * P[2], wh[0] * P[1] - wh[1] * P[0]};
        double msc = 0;
        for (int k = 0; k < 3; ++k) {
            m[k] = -((Pp[k] - Pm[k]) / (2 * tau) + wxP[k]);
            fu[3 + k] += m[k];
            msc = fmax(msc, fabs(m[k]));
        }
        /* the library's moment on the hull */
        for (int k = 0; k < 3; ++k) {
            const double r = fabs(s0.mom[u][k] - m[k]) / msc;
            worst = fmax(worst, r);
            assert_true(r < 1e-6);
        }
        /* gimbal: d/dt dT/deps' - dT/deps = T_pto */
        const double dpe = (Ped(d, whp, e + tau * ed, ed + tau * ea[u], ph + tau * pa[u]) -
                            Ped(d, whm, e - tau * ed, ed - tau * ea[u], ph - tau * pa[u])) / (2 * tau);
        const double de = 1e-5;
        const double dTde = (T_unit(d, wh, e + de, ed, ph) - T_unit(d, wh, e - de, ed, ph)) / (2 * de);
        const double gres = dpe - dTde - s0.tpto[u];
        const double gsc = fmax(fabs(dpe), fmax(fabs(dTde), fabs(s0.tpto[u])));
        worst = fmax(worst, fabs(gres) / gsc);
        assert_true(fabs(gres) < 1e-6 * gsc);
        /* spin: d/dt dT/dphi' = T_m */
        if (model == GW_GYRO_FULL) {
            const double dpp = (Pphi(d, whp, e + tau * ed, ed + tau * ea[u], ph + tau * pa[u]) -
                                Pphi(d, whm, e - tau * ed, ed - tau * ea[u], ph - tau * pa[u])) / (2 * tau);
            const double tm = spin == GW_SPIN_HELD ? s0.tm[u] : 0.0;
            const double ssc = fabs(d->J * pa[u]) + fabs(tm); /* J phi'' (FREE) or T_m (HELD) */
            assert_true(ssc > 1e-3);
            worst = fmax(worst, fabs(dpp - tm) / ssc);
            assert_true(fabs(dpp - tm) < 1e-6 * ssc);
            if (spin == GW_SPIN_HELD) assert_true(fabs(pa[u]) < 1e-6); /* phi' held */
        }
    }
    /* hull: (M + A_inf) a + B_v v + C x - f = f_u on the active DOFs; a = 0 elsewhere */
    for (int i = 0; i < 6; ++i) {
        if (!(mask & (1u << i))) {
            assert_true(a[i] == 0 && s0.v[i] == 0 && s0.x[i] == 0);
            continue;
        }
        double lhs = 0, sc = fabs(fu[i]) + fabs((double)fx[i]);
        for (int j = 0; j < 6; ++j) {
            const double mij = (double)b.mass[6 * i + j] + (double)b.a_inf[6 * i + j];
            lhs += mij * a[j] + (double)b.damping[6 * i + j] * s0.v[j] + (double)b.restoring[6 * i + j] * s0.x[j];
            sc = fmax(sc, fabs(mij * a[j]));
        }
        lhs -= fx[i];
        const double r = fabs(lhs - fu[i]) / sc;
        worst = fmax(worst, r);
        if (!(r < 1e-6)) print_message("DOF %d: lhs %.10g, unit moments %.10g\n", i, lhs, fu[i]);
        assert_true(r < 1e-6);
    }
    print_message("model %d spin %d mask 0x%02x: worst relative residual %.2e\n", (int)model, (int)spin, mask,
                  worst);
}

static void test_full(void **st)
{
    (void)st;
    GW_SKIP_IN_FLOAT("finite differences of the Lagrangian need double");
    check(GW_GYRO_FULL, GW_SPIN_HELD, GW_DOF_ALL);
    check(GW_GYRO_FULL, GW_SPIN_FREE, GW_DOF_ALL);
}

static void test_reduced_linear(void **st)
{
    (void)st;
    GW_SKIP_IN_FLOAT("finite differences of the Lagrangian need double");
    check(GW_GYRO_REDUCED, GW_SPIN_HELD, GW_DOF_ALL);
    check(GW_GYRO_LINEAR, GW_SPIN_HELD, GW_DOF_ALL);
}

static void test_masks(void **st)
{
    (void)st;
    GW_SKIP_IN_FLOAT("finite differences of the Lagrangian need double");
    check(GW_GYRO_FULL, GW_SPIN_HELD, GW_DOF_HEAVE | GW_DOF_ROLL | GW_DOF_YAW);
    check(GW_GYRO_FULL, GW_SPIN_FREE, GW_DOF_SWAY | GW_DOF_PITCH);
    check(GW_GYRO_REDUCED, GW_SPIN_HELD, GW_DOF_ROLL | GW_DOF_PITCH);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_full),
        cmocka_unit_test(test_reduced_linear),
        cmocka_unit_test(test_masks),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
