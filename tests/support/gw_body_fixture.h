/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * A six-DOF test hull for the body tests (header-only, static inline): a
 * port-starboard symmetric hull (couplings only inside {surge, heave,
 * pitch} and inside {sway, roll, yaw}), a passive MIMO radiation model
 * (C = B^T, A + A^T negative definite: v^T mu >= d/dt |z|^2 / 2), paper-like
 * gyro units and mounts. Not a real vessel: every coupling is switched on so
 * that every term of the equations acts.
 */
#ifndef GW_BODY_FIXTURE_H
#define GW_BODY_FIXTURE_H

#include <math.h>
#include <string.h>

#include <gyrowec/body.h>
#include <gyrowec/cummins.h>

#define GWT_NRAD 8

/** Declares an output struct v of type T, zeroed, with struct_size set. */
#define GWT_OUT(T, v) \
    T v;              \
    memset(&v, 0, sizeof v); \
    v.struct_size = sizeof v

typedef struct gwt_rad {
    gw_real a[GWT_NRAD * GWT_NRAD], b[GWT_NRAD * 6], c[6 * GWT_NRAD];
    gw_radiation_mimo r;
} gwt_rad;

/* Hull about the reference point: CG 0.3 m below it, couplings in the
 * symmetric groups, a non-symmetric restoring term (roll-yaw). */
static inline void gwt_hull(gw_body_params *b, unsigned mask)
{
    const double m = 2000, zg = -0.3;
    const double md[6] = {m, m, m, 800, 2400, 2600};
    const double ad[6] = {300, 900, 1500, 150, 700, 250};
    const double cd[6] = {4000, 4000, 30000, 9000, 40000, 3000};
    const double bd[6] = {50, 50, 300, 80, 300, 60};
    gw_body_params_init(b);
    b->dof_mask = mask;
    for (int i = 0; i < 6; ++i) {
        b->mass[7 * i] = (gw_real)md[i];
        b->a_inf[7 * i] = (gw_real)ad[i];
        b->restoring[7 * i] = (gw_real)cd[i];
        b->damping[7 * i] = (gw_real)bd[i];
    }
    b->mass[0 * 6 + 4] = b->mass[4 * 6 + 0] = (gw_real)(m * zg);
    b->mass[1 * 6 + 3] = b->mass[3 * 6 + 1] = (gw_real)(-m * zg);
    b->a_inf[0 * 6 + 4] = b->a_inf[4 * 6 + 0] = (gw_real)60;
    b->a_inf[1 * 6 + 3] = b->a_inf[3 * 6 + 1] = (gw_real)-40;
    b->a_inf[2 * 6 + 4] = b->a_inf[4 * 6 + 2] = (gw_real)30;
    b->a_inf[3 * 6 + 5] = b->a_inf[5 * 6 + 3] = (gw_real)12;
    b->restoring[2 * 6 + 4] = b->restoring[4 * 6 + 2] = (gw_real)1500;
    b->restoring[3 * 6 + 5] = (gw_real)400; /* non-symmetric: C[5][3] = 0 */
    b->damping[2 * 6 + 4] = b->damping[4 * 6 + 2] = (gw_real)20;
}

/* Passive MIMO radiation: four 2x2 blocks [[-s, w], [-w, -s]], B mixing the
 * DOFs of one symmetry group per block, C = B^T. dense != 0: the same model
 * after an orthogonal change of state coordinates (a dense A). */
static inline void gwt_radiation(gwt_rad *R, int dense)
{
    const double sg[4] = {0.8, 1.5, 0.6, 1.1}, wg[4] = {1.2, 2.5, 1.6, 0.9};
    double a[GWT_NRAD * GWT_NRAD] = {0}, b[GWT_NRAD * 6] = {0};
    memset(R, 0, sizeof *R);
    for (int k = 0; k < 4; ++k) {
        a[(2 * k) * GWT_NRAD + 2 * k] = -sg[k];
        a[(2 * k) * GWT_NRAD + 2 * k + 1] = wg[k];
        a[(2 * k + 1) * GWT_NRAD + 2 * k] = -wg[k];
        a[(2 * k + 1) * GWT_NRAD + 2 * k + 1] = -sg[k];
    }
    /* even group: surge 0, heave 2, pitch 4 (states 0..3); odd: sway 1, roll 3, yaw 5 */
    const double be[4][3] = {{12, 30, 25}, {5, -20, 18}, {8, 14, -30}, {-6, 25, 10}};
    const double bo[4][3] = {{20, 9, 6}, {-7, 12, 4}, {10, -5, 8}, {4, 7, -9}};
    for (int k = 0; k < 4; ++k) {
        b[k * 6 + 0] = be[k][0];
        b[k * 6 + 2] = be[k][1];
        b[k * 6 + 4] = be[k][2];
        b[(k + 4) * 6 + 1] = bo[k][0];
        b[(k + 4) * 6 + 3] = bo[k][1];
        b[(k + 4) * 6 + 5] = bo[k][2];
    }
    if (dense) {
        /* z' = Q z with Q a rotation mixing states (0, 3) and (1, 2) */
        double q[GWT_NRAD * GWT_NRAD] = {0}, t[GWT_NRAD * GWT_NRAD], a2[GWT_NRAD * GWT_NRAD], b2[GWT_NRAD * 6];
        for (int i = 0; i < GWT_NRAD; ++i) q[i * GWT_NRAD + i] = 1;
        const double c1 = cos(0.7), s1 = sin(0.7), c2 = cos(-0.4), s2 = sin(-0.4);
        q[0 * GWT_NRAD + 0] = c1; q[0 * GWT_NRAD + 3] = -s1; q[3 * GWT_NRAD + 0] = s1; q[3 * GWT_NRAD + 3] = c1;
        q[1 * GWT_NRAD + 1] = c2; q[1 * GWT_NRAD + 2] = -s2; q[2 * GWT_NRAD + 1] = s2; q[2 * GWT_NRAD + 2] = c2;
        /* A' = Q A Q^T, B' = Q B */
        for (int i = 0; i < GWT_NRAD; ++i)
            for (int j = 0; j < GWT_NRAD; ++j) {
                double acc = 0;
                for (int k = 0; k < GWT_NRAD; ++k) acc += a[i * GWT_NRAD + k] * q[j * GWT_NRAD + k];
                t[i * GWT_NRAD + j] = acc;
            }
        for (int i = 0; i < GWT_NRAD; ++i)
            for (int j = 0; j < GWT_NRAD; ++j) {
                double acc = 0;
                for (int k = 0; k < GWT_NRAD; ++k) acc += q[i * GWT_NRAD + k] * t[k * GWT_NRAD + j];
                a2[i * GWT_NRAD + j] = acc;
            }
        for (int i = 0; i < GWT_NRAD; ++i)
            for (int j = 0; j < 6; ++j) {
                double acc = 0;
                for (int k = 0; k < GWT_NRAD; ++k) acc += q[i * GWT_NRAD + k] * b[k * 6 + j];
                b2[i * 6 + j] = acc;
            }
        memcpy(a, a2, sizeof a);
        memcpy(b, b2, sizeof b);
    }
    for (int i = 0; i < GWT_NRAD * GWT_NRAD; ++i) R->a[i] = (gw_real)a[i];
    for (int k = 0; k < GWT_NRAD; ++k)
        for (int j = 0; j < 6; ++j) {
            R->b[k * 6 + j] = (gw_real)b[k * 6 + j];
            R->c[j * GWT_NRAD + k] = (gw_real)b[k * 6 + j];
        }
    R->r.struct_size = sizeof R->r;
    R->r.order = GWT_NRAD;
    R->r.a = R->a;
    R->r.b = R->b;
    R->r.c = R->c;
}

/* A pitch-only hull as a pitch-mask body (its radiation on pitch): with one
 * unit mounted with the identity it is the pitch-only model. */
typedef struct gwt_pitch_body {
    gw_body_params b;
    gw_real ra[GW_MAX_RAD_ORDER * GW_MAX_RAD_ORDER], rb[GW_MAX_RAD_ORDER * 6], rc[6 * GW_MAX_RAD_ORDER];
    gw_radiation_mimo rm;
} gwt_pitch_body;

static inline void gwt_pitch_body_of(const gw_hull_params *h, gwt_pitch_body *pb)
{
    const size_t n = h->radiation.order;
    memset(pb, 0, sizeof *pb);
    gw_body_params_init(&pb->b);
    pb->b.dof_mask = GW_DOF_PITCH;
    pb->b.mass[4 * 7] = h->inertia;
    pb->b.a_inf[4 * 7] = h->a_inf;
    pb->b.restoring[4 * 7] = h->restoring;
    pb->b.damping[4 * 7] = h->linear_damping;
    for (size_t i = 0; i < n * n; ++i) pb->ra[i] = h->radiation.a[i];
    for (size_t k = 0; k < n; ++k) {
        pb->rb[k * 6 + 4] = h->radiation.b[k];
        pb->rc[4 * n + k] = h->radiation.c[k];
    }
    pb->rm.struct_size = sizeof pb->rm;
    pb->rm.order = n;
    pb->rm.a = pb->ra, pb->rm.b = pb->rb, pb->rm.c = pb->rc;
    pb->b.radiation = &pb->rm;
}

/* The paper's flywheel with gimbal inertias (every FULL term acts). */
static inline void gwt_gyro(gw_gyro_params *g, gw_gyro_model model, gw_spin_mode spin)
{
    gw_gyro_params_init(g);
    g->spin_inertia = (gw_real)3.07;
    g->transverse_inertia = (gw_real)1.53;
    g->gimbal_inertia[0] = (gw_real)0.3;
    g->gimbal_inertia[1] = (gw_real)0.4;
    g->gimbal_inertia[2] = (gw_real)0.5;
    g->spin_speed = (gw_real)251.32741228718345;
    g->model = model;
    g->spin_mode = spin;
}

/* Mount R = Rz(yaw) Ry(pitch) Rx(roll), row-major. */
static inline void gwt_mount(gw_real R[9], double roll, double pitch, double yaw)
{
    const double cr = cos(roll), sr = sin(roll), cp = cos(pitch), sp = sin(pitch), cy = cos(yaw), sy = sin(yaw);
    const double m[9] = {cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
                         sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
                         -sp, cp * sr, cp * cr};
    for (int i = 0; i < 9; ++i) R[i] = (gw_real)m[i];
}

/* R2 = R1 diag(1, -1, -1): the twin of a unit. */
static inline void gwt_twin(const gw_real R1[9], gw_real R2[9])
{
    for (int i = 0; i < 3; ++i) {
        R2[3 * i] = R1[3 * i];
        R2[3 * i + 1] = -R1[3 * i + 1];
        R2[3 * i + 2] = -R1[3 * i + 2];
    }
}

/* Energy balance residual |in - out| / max term of a gw_body_energy, with
 * the mechanical energy at the start e0. */
/* The six-DOF hull with the dense-free radiation of gwt_radiation and two
 * FULL, HELD units (PTO damping 40 N m s/rad), the second mounted at roll
 * 0.2, pitch 0.1, yaw -0.3 rad: the body tests' common set-up. */
static inline void gwt_body_twin(gw_sim_params *sp, gw_body_params *b, gwt_rad *R, gw_gyro_params g[2],
                                 gw_pto_params p[2], gw_unit_params u[2])
{
    gw_sim_params_init(sp);
    gwt_hull(b, GW_DOF_ALL);
    gwt_radiation(R, 0);
    b->radiation = &R->r;
    for (int k = 0; k < 2; ++k) {
        gwt_gyro(&g[k], GW_GYRO_FULL, GW_SPIN_HELD);
        gw_pto_params_init(&p[k]);
        p[k].damping = (gw_real)40;
        gw_unit_params_init(&u[k]);
        u[k].gyro = &g[k];
        u[k].pto = &p[k];
    }
    gwt_mount(u[1].mount, 0.2, 0.1, -0.3);
}

static inline double gwt_balance(const gw_body_energy *e, double e0, double *scale_out)
{
    const double in = (double)e->excitation_work + (double)e->external_work + (double)e->motor_work;
    const double dE = (double)e->mechanical_energy - e0;
    const double out = dE + (double)e->pto_energy + (double)e->radiated_energy + (double)e->damping_loss +
                       (double)e->restoring_work + (double)e->endstop_loss + (double)e->friction_loss;
    double sc = fabs(e->excitation_work);
    const double t[9] = {e->external_work, e->motor_work, dE, e->pto_energy, e->radiated_energy,
                         e->damping_loss, e->restoring_work, e->endstop_loss, e->mechanical_energy - e0};
    for (int i = 0; i < 9; ++i) sc = fmax(sc, fabs(t[i]));
    if (scale_out) *scale_out = sc;
    return fabs(in - out) / sc;
}

#endif /* GW_BODY_FIXTURE_H */
