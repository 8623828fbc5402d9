/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The six-DOF body's right-hand side (physics.md section 9: the unit rows,
 * the hull forces, the accelerations solve), the wave phasors, the RK4 and
 * the step with its substeps (end stop, saturation switch, stiff damping;
 * the pitch-only simulator's rules, engine/engine.h).
 */
#include "body/body_impl.h"

/* the contact integrator's per-unit arrays and the 3-bit stop modes packed
   into one unsigned hold every unit of a body */
_Static_assert(GWI_CONTACT_UNITS >= GW_MAX_UNITS && 3 * GW_MAX_UNITS <= 32, "contact units");

/* ------------------------------------------------------------------ */
/* right-hand side                                                       */

/* The right-hand side's sizes: active DOFs, units, translational and
 * rotational active DOFs (s->na, s->nu, s->nt, s->nrot), passed by value so
 * that rhs can instantiate the inlined code for a fixed layout (rhs). */
typedef struct gwi_dims {
    size_t na, nu, nt, nr;
} gwi_dims;

/* The state's offsets from the sizes (body.c: x, v, then eps, eps' per
 * unit, then the spin states; s->ox, s->ov, s->oe, s->orr): constants in a
 * fixed-layout instance. The radiation states start at s->oz. */
#define GWI_OV(d) ((d).na)
#define GWI_OE(d) (2 * (d).na)
#define GWI_ORR(d) (2 * (d).na + 2 * (d).nu)

/* Radiation z' = A z + B v, mu = C z (active DOFs). */
GWI_INLINE void rad_rhs(const gw_body_sim *restrict s, const gw_real *restrict z, const gw_real *restrict v,
                        gw_real *restrict dz, gw_real *restrict mu, const size_t na)
{
    const size_t nr = s->nrad;
    const gw_real *rb = s->rb, *rc = s->rc;
    /* the forces summed in a local array (registers where na is a constant),
     * stored once: no store-to-load round trip per state */
    gw_real m[6] = {GWI_R(0.0), GWI_R(0.0), GWI_R(0.0), GWI_R(0.0), GWI_R(0.0), GWI_R(0.0)};
    size_t i, j, k;
    /* one pass over the states: A z + B v and the force terms C z (summed
     * in state order, as a separate loop would); B and C both state-major */
    if (s->modal) {
        const size_t np = s->npairs;
        for (k = 0; k < np; ++k) {
            const gw_real *a = &s->ra[4 * k], *b1 = &rb[2 * k * na], *b2 = b1 + na;
            const gw_real *c1 = &rc[2 * k * na], *c2 = c1 + na;
            const gw_real z1 = z[2 * k], z2 = z[2 * k + 1];
            gw_real d1 = a[0] * z1 + a[1] * z2, d2 = a[2] * z1 + a[3] * z2;
            for (i = 0; i < na; ++i) {
                d1 += b1[i] * v[i];
                d2 += b2[i] * v[i];
                m[i] += c1[i] * z1;
                m[i] += c2[i] * z2;
            }
            dz[2 * k] = d1;
            dz[2 * k + 1] = d2;
        }
        for (k = 2 * np; k < nr; ++k) {
            const gw_real *b = &rb[k * na], *c = &rc[k * na];
            gw_real acc = s->ra[2 * np + k] * z[k];
            for (i = 0; i < na; ++i) {
                acc += b[i] * v[i];
                m[i] += c[i] * z[k];
            }
            dz[k] = acc;
        }
    } else {
        for (k = 0; k < nr; ++k) {
            const gw_real *b = &rb[k * na], *c = &rc[k * na];
            gw_real acc = GWI_R(0.0);
            for (j = 0; j < nr; ++j) acc += s->ra[k * nr + j] * z[j];
            for (i = 0; i < na; ++i) {
                acc += b[i] * v[i];
                m[i] += c[i] * z[k];
            }
            dz[k] = acc;
        }
    }
    for (i = 0; i < na; ++i) mu[i] = m[i];
}

/* What one unit's stage evaluation passes from the mass matrix assembly to
 * the spin and moment outputs. */
typedef struct gwi_ustage {
    gw_real c, sn, a, q[3], T, ts, diss, tf, w, ceff;
} gwi_ustage;

/* R^T a_h of a unit from the rotational active components a (nr of them;
 * the other hull components are zero) through the rows of R they multiply
 * (P[ps i + k], P = R + s->poff, ps = s->pstr): the sums R[k] a_0 +
 * R[3 + k] a_1 + R[6 + k] a_2 in the same order, without the inactive
 * DOFs' zero terms. */
GWI_INLINE void unit_rot(const gw_real *restrict P, const size_t ps, const gw_real *restrict a, const size_t nr,
                         gw_real *restrict o1, gw_real *restrict o2, gw_real *restrict o3)
{
    gw_real x1 = GWI_R(0.0), x2 = GWI_R(0.0), x3 = GWI_R(0.0);
    size_t i;
    if (nr > 0) {
        x1 = P[0] * a[0];
        x2 = P[1] * a[0];
        x3 = P[2] * a[0];
    }
    for (i = 1; i < nr; ++i) {
        x1 += P[ps * i] * a[i];
        x2 += P[ps * i + 1] * a[i];
        x3 += P[ps * i + 2] * a[i];
    }
    *o1 = x1;
    *o2 = x2;
    *o3 = x3;
}

/* Unit u at a stage: its PTO law (the one evaluator of lib/pto, plus the
 * commanded torque), end stop (the engine's contact), bearing friction,
 * angular momentum l and q = beta + w x l; adds its rows to G (row na + u,
 * and the FULL model's rotational inertia) and its moments to r. */
GWI_INLINE void unit_rhs(const gw_body_sim *restrict s, size_t u, const gw_real *restrict y,
                         const gw_real *restrict trig, const gw_real *restrict vr, gw_real *restrict S,
                         gw_real *restrict r, gwi_ustage *restrict us, unsigned *restrict sat, const gwi_dims d,
                         const unsigned smode)
{
    const size_t na = d.na, iu = na + u, nt = d.nt, nr = d.nr;
    const gwi_unit *un = &s->unit[u];
    const gw_real *P = un->R + s->poff; /* the rotational active rows of R, stride ps */
    const size_t ps = s->pstr;
    const size_t oe = GWI_OE(d), orr = GWI_ORR(d);
    const gw_real e = y[oe + 2 * u], ed = y[oe + 2 * u + 1];
    gw_real w1, w2, w3, l1, l2, l3, b1 = GWI_R(0.0), b2, b3, gb, T, ts = GWI_R(0.0), diss = GWI_R(0.0);
    gw_real q1, q2, q3, tf = GWI_R(0.0), ws = un->omega0;
    size_t i, j;
    int clip = 0;
    unit_rot(P, ps, vr, nr, &w1, &w2, &w3); /* w = R^T w_h */
    T = gwi_pto_law_eval(GWI_LAW(un), e, ed, &us->ceff, &clip) + un->ext_torque;
    if (clip && sat) *sat |= 1u << u;
    gwi_endstop_mode(e, ed, un->limit, un->stop_k, un->stop_beta, (smode >> (3u * u)) & 7u, &ts, &diss);
    if (un->loss.has_fric) {
        /* bearing friction on the spin axis (relative rate ws) */
        ws = un->spin_state ? un->omega0 + y[orr + un->ir] : un->omega0;
        tf = gwi_friction(&un->loss, ws);
    }
    l1 = un->ie * (w1 + ed);
    if (un->model == GW_GYRO_FULL) {
        const gw_real sn = trig[2 * u], c = trig[2 * u + 1];
        const gw_real a = w2 * c + w3 * sn, b = -w2 * sn + w3 * c;
        const gw_real of = un->free_spin ? un->omega0 + y[orr + un->ir] + b : un->omega0 + b;
        const gw_real gy = un->iy * a, gz = un->igz * b + un->J * of;
        const gw_real ka = ed * (un->iy * b - gz), kb = ed * (gy - un->izs * a);
        /* hull-axis directions of the gimbal's y and z axes (active rotational rows) */
        gw_real al[3], be[3];
        for (i = 0; i < nr; ++i) {
            al[i] = c * P[ps * i + 1] + sn * P[ps * i + 2];
            be[i] = -sn * P[ps * i + 1] + c * P[ps * i + 2];
        }
        l2 = c * gy - sn * gz;
        l3 = sn * gy + c * gz;
        b2 = ka * c - kb * sn;
        b3 = ka * sn + kb * c;
        if (un->free_spin && un->loss.has_fric) {
            /* J Of' = T_f along the gimbal's z axis */
            b2 -= sn * tf;
            b3 += c * tf;
        }
        gb = (un->iy - un->igz) * a * b - un->J * of * a;
        us->c = c;
        us->sn = sn;
        us->a = a;
        /* R I~ R^T = I_eps p p^T + I_y' al al^T + I_z* be be^T on the
         * rotational rows; I_eps p p^T cancels in the solve (solve_acc) */
        for (i = 0; i < nr; ++i)
            for (j = 0; j <= i; ++j) S[3 * i + j] += un->iy * al[i] * al[j] + un->izs * be[i] * be[j];
    } else {
        /* REDUCED / LINEAR: H = J spin_speed, except a FREE spin that bearing
         * friction decelerates (H = J phi', as gw_sim) */
        const gw_real Hn = (un->spin_state && un->loss.has_fric) ? un->J * ws : un->H;
        if (un->model == GW_GYRO_REDUCED) {
            const gw_real sn = trig[2 * u], c = trig[2 * u + 1];
            l2 = un->iy * w2 - Hn * sn;
            l3 = un->izs * w3 + Hn * c;
            b2 = -Hn * c * ed;
            b3 = -Hn * sn * ed;
            gb = -Hn * (w2 * c + w3 * sn);
            us->c = c;
            us->sn = sn;
        } else {
            l2 = un->iy * w2 - Hn * e;
            l3 = un->izs * w3 + Hn;
            b2 = -Hn * ed;
            b3 = GWI_R(0.0);
            gb = -Hn * w2;
            us->c = GWI_R(1.0);
            us->sn = GWI_R(0.0);
        }
        us->a = GWI_R(0.0);
    }
    /* q = beta + w x l (unit axes); the hull gets -R (I~ w' + I_eps e1 eps'' + q) */
    q1 = b1 + w2 * l3 - w3 * l2;
    q2 = b2 + w3 * l1 - w1 * l3;
    q3 = b3 + w1 * l2 - w2 * l1;
    for (i = 0; i < nr; ++i) r[nt + i] -= P[ps * i] * q1 + P[ps * i + 1] * q2 + P[ps * i + 2] * q3;
    r[iu] = T + ts + gb;
    us->q[0] = q1;
    us->q[1] = q2;
    us->q[2] = q3;
    us->T = T;
    us->ts = ts;
    us->diss = diss;
    us->tf = tf;
    us->w = ws;
}

/* Solve the symmetric positive definite n x n (n <= 3) system S x = z by
 * its adjugate: one division. S: the lower triangle (row stride 3). NaN when S is not
 * positive definite (the NaN guard then stops the step). */
GWI_INLINE void solve_sym3(const gw_real *restrict S, const gw_real *restrict z, gw_real *restrict x, size_t n)
{
    if (n == 3) {
        const gw_real s00 = S[0], s01 = S[3], s02 = S[6], s11 = S[4], s12 = S[7], s22 = S[8];
        const gw_real c00 = s11 * s22 - s12 * s12, c01 = s12 * s02 - s01 * s22, c02 = s01 * s12 - s11 * s02;
        const gw_real c11 = s00 * s22 - s02 * s02, c12 = s01 * s02 - s00 * s12, c22 = s00 * s11 - s01 * s01;
        const gw_real det = s00 * c00 + s01 * c01 + s02 * c02;
        gw_real inv;
        if (!(s00 > GWI_R(0.0)) || !(c22 > GWI_R(0.0)) || !(det > GWI_R(0.0))) {
            x[0] = x[1] = x[2] = (gw_real)NAN;
            return;
        }
        inv = GWI_R(1.0) / det;
        x[0] = (c00 * z[0] + c01 * z[1] + c02 * z[2]) * inv;
        x[1] = (c01 * z[0] + c11 * z[1] + c12 * z[2]) * inv;
        x[2] = (c02 * z[0] + c12 * z[1] + c22 * z[2]) * inv;
    } else if (n == 2) {
        const gw_real s00 = S[0], s01 = S[3], s11 = S[4];
        const gw_real det = s00 * s11 - s01 * s01;
        gw_real inv;
        if (!(s00 > GWI_R(0.0)) || !(det > GWI_R(0.0))) {
            x[0] = x[1] = (gw_real)NAN;
            return;
        }
        inv = GWI_R(1.0) / det;
        x[0] = (s11 * z[0] - s01 * z[1]) * inv;
        x[1] = (s00 * z[1] - s01 * z[0]) * inv;
    } else if (n == 1) {
        x[0] = S[0] > GWI_R(0.0) ? z[0] / S[0] : (gw_real)NAN;
    }
}

/* The accelerations (physics.md section 9) from the hull rows r[0..na)
 * and the unit rows r[na + u] = I_eps (p_u . w_h' + eps_u''), in place.
 * Each gimbal row is solved directly, eps'' = r_u / I_eps - p_u . a_rot,
 * so the units' I_eps p p^T cancels from the hull's rotational block S
 * (srr0 + the FULL units' terms); the constant translational block is
 * folded in at creation: S a_rot = r_rot - sum_u p_u r_u - kk^T r_t, then
 * a_t = tinv r_t - kk a_rot. The hull's accelerations go to acc[0..na),
 * the gimbals' to r[na + u]. */
GWI_INLINE void solve_acc(const gw_body_sim *restrict s, gw_real *restrict S, gw_real *restrict r,
                          gw_real *restrict acc_out, const gwi_dims d)
{
    const size_t nt = d.nt, nr = d.nr, na = d.na, nu = d.nu;
    gw_real z[3], *ar = acc_out + nt; /* the rotational accelerations, solved in place */
    size_t i, j, u;
    for (u = 0; u < nu; ++u) {
        const gw_real *P = s->unit[u].R + s->poff, ru = r[na + u];
        for (i = 0; i < nr; ++i) r[nt + i] -= P[s->pstr * i] * ru;
    }
    for (i = 0; i < nr; ++i) {
        gw_real acc = r[nt + i];
        for (j = 0; j < nt; ++j) acc -= s->kk[3 * j + i] * r[j];
        z[i] = acc;
    }
    solve_sym3(S, z, ar, nr);
    for (j = 0; j < nt; ++j) {
        gw_real acc = GWI_R(0.0);
        for (i = 0; i < nt; ++i) acc += s->tinv[3 * j + i] * r[i];
        for (i = 0; i < nr; ++i) acc -= s->kk[3 * j + i] * ar[i];
        acc_out[j] = acc;
    }
    for (u = 0; u < nu; ++u) {
        const gwi_unit *un = &s->unit[u];
        gw_real acc = r[na + u] * un->inv_ie;
        for (i = 0; i < nr; ++i) acc -= un->R[s->poff + s->pstr * i] * ar[i];
        r[na + u] = acc;
    }
}

/* Unit u after the solve: precession derivatives, the spin (FREE: phi'' =
 * -b' + T_f / J; HELD: motor T_m = J b' - T_f, b' = be . w' - eps' a), the
 * unit's powers (into du, its GWI_UW integrands) and, when ua is given,
 * its moment on the hull -R (l' + w x l). */
GWI_INLINE void unit_out(const gw_body_sim *restrict s, size_t u, const gw_real *restrict y,
                         const gw_real *restrict ar, const gw_real *restrict r,
                         const gwi_ustage *restrict us, gw_real *restrict dy, gw_real *restrict du,
                         gwi_uaux *restrict ua, const gwi_dims d)
{
    const size_t na = d.na, nr = d.nr, oe = GWI_OE(d), orr = GWI_ORR(d);
    const gwi_unit *un = &s->unit[u];
    const gw_real *R = un->R;
    const gw_real ed = y[oe + 2 * u + 1], eacc = r[na + u];
    gw_real wd1, wd2, wd3, tm = GWI_R(0.0), pmot = GWI_R(0.0);
    dy[oe + 2 * u] = ed;
    dy[oe + 2 * u + 1] = eacc;
    unit_rot(R + s->poff, s->pstr, ar, nr, &wd1, &wd2, &wd3); /* w' = R^T w_h' */
    if (un->model == GW_GYRO_FULL) {
        const gw_real bd = -wd2 * us->sn + wd3 * us->c - ed * us->a;
        if (un->free_spin) {
            dy[orr + un->ir] = -bd;
            if (un->loss.has_fric) dy[orr + un->ir] += us->tf / un->J;
        } else {
            tm = un->J * bd;
            if (un->loss.has_fric) tm -= us->tf;
            pmot = tm * un->omega0;
        }
    } else if (un->spin_state) {
        dy[orr + un->ir] = un->loss.has_fric ? us->tf / un->J : GWI_R(0.0);
    } else if (un->loss.has_fric) {
        tm = -us->tf;
        pmot = tm * un->omega0;
    }
    du[U_PTO] = -us->T * ed;
    du[U_MOT] = pmot;
    du[U_STOP] = us->diss;
    du[U_FRIC] = -us->tf * us->w;
    /* the electrical powers where their energies are stepped or reported
     * (a lossless unit's equal du[U_PTO], pmot: audit_mirror) */
    if (ua || (s->wneed & (1u << (W_HULL + GWI_UW * u + U_GEN))))
        gwi_electrical(&un->loss, du[U_PTO], pmot, &du[U_GEN], &du[U_MEL]);
    if (ua) {
        /* l' = I~ w' + I_eps e1 eps'' + beta; moment = -R (l' + w x l) */
        gw_real m1, m2, m3;
        m1 = un->ie * (wd1 + eacc);
        if (un->model == GW_GYRO_FULL) {
            const gw_real c = us->c, sn = us->sn;
            const gw_real pa = un->iy * (wd2 * c + wd3 * sn);
            const gw_real pb = un->izs * (-wd2 * sn + wd3 * c);
            m2 = c * pa - sn * pb;
            m3 = sn * pa + c * pb;
        } else {
            m2 = un->iy * wd2;
            m3 = un->izs * wd3;
        }
        m1 += us->q[0];
        m2 += us->q[1];
        m3 += us->q[2];
        ua[u].moment[0] = -(R[0] * m1 + R[1] * m2 + R[2] * m3);
        ua[u].moment[1] = -(R[3] * m1 + R[4] * m2 + R[5] * m3);
        ua[u].moment[2] = -(R[6] * m1 + R[7] * m2 + R[8] * m3);
        ua[u].tm = tm;
        ua[u].T = us->T;
        ua[u].ts = us->ts;
        ua[u].ceff = us->ceff;
        ua[u].tf = us->tf;
        ua[u].pfric = du[U_FRIC];
        ua[u].pmot = pmot;
        ua[u].pel = du[U_GEN];
        ua[u].mel = du[U_MEL];
    }
}

/* Right-hand side at y with the active-DOF excitation f; trig holds
 * sin, cos of each unit's precession (2 per unit); ua (NULL or nu entries)
 * receives per-unit torques, powers and the moment on the hull; *sat gets
 * bit u set when unit u's PTO saturates (sat NULL: not reported). */
GWI_INLINE void rhs_at(const gw_body_sim *restrict s, const gw_real *restrict y, const gw_real *restrict f,
                       const gw_real *restrict trig, gw_real *restrict dy, gw_real *restrict dw,
                       gwi_uaux *restrict ua, unsigned *restrict sat, const gwi_dims d, const unsigned smode)
{
    const size_t na = d.na, nu = d.nu;
    const gw_real *x = y, *v = y + GWI_OV(d); /* x at s->ox = 0 */
    gw_real S[9], r[GWI_NG_MAX];
    gw_real mu[6], F;
    gwi_ustage us[GW_MAX_UNITS];
    gw_real p_exc = GWI_R(0.0), p_ext = GWI_R(0.0), p_rad = GWI_R(0.0), p_damp = GWI_R(0.0);
    gw_real p_rest = GWI_R(0.0), p_drag = GWI_R(0.0);
    /* the external work's integrand only where it is stepped */
    const int wext = (s->wneed & (1u << W_EXT)) != 0u;
    size_t i, j, u;

    rad_rhs(s, y + s->oz, v, dy + s->oz, mu, na);

    /* hull: the rotational block of the mass matrix (lower triangle) and
     * forces; B_v and the non-symmetric part of C are skipped when zero
     * (their terms are then +0 exactly) */
    for (i = 0; i < d.nr; ++i)
        for (j = 0; j <= i; ++j) S[3 * i + j] = s->srr0[3 * i + j];
    for (i = 0; i < na; ++i) {
        gw_real bvv = GWI_R(0.0), cx = GWI_R(0.0), cax = GWI_R(0.0);
        dy[i] = v[i];
        for (j = 0; j < na; ++j) cx += s->cr[i * na + j] * x[j];
        if (s->has_bv) {
            for (j = 0; j < na; ++j) bvv += s->bv[i * na + j] * v[j];
            p_damp += bvv * v[i];
        }
        if (s->has_ca) {
            for (j = 0; j < na; ++j) cax += GWI_R(0.5) * (s->cr[i * na + j] - s->cr[j * na + i]) * x[j];
            p_rest += cax * v[i];
        }
        F = f[i] + s->fext[s->act[i]] - mu[i] - bvv - cx;
        if (s->bq[i] != GWI_R(0.0)) {
            /* quadratic drag -b_q |v| v (physics.md section 10) */
            const gw_real fq = s->bq[i] * gwi_fabs(v[i]) * v[i];
            F -= fq;
            p_drag += fq * v[i];
        }
        r[i] = F;
        p_exc += f[i] * v[i];
        if (wext) p_ext += s->fext[s->act[i]] * v[i];
        p_rad += mu[i] * v[i];
    }

    for (u = 0; u < nu; ++u) unit_rhs(s, u, y, trig, v + d.nt, S, r, &us[u], sat, d, smode);

    /* the accelerations: gimbal rows direct, one division for the hull */
    solve_acc(s, S, r, dy + GWI_OV(d), d);

    if (nu > 0) {
        for (u = 0; u < nu; ++u)
            unit_out(s, u, y, dy + GWI_OV(d) + d.nt, r, &us[u], dy, dw + W_HULL + GWI_UW * u, ua, d);
    } else {
        for (i = 0; i < GWI_UW; ++i) dw[W_HULL + i] = GWI_R(0.0);
    }
    dw[W_EXC] = p_exc;
    dw[W_EXT] = p_ext;
    dw[W_RAD] = p_rad;
    dw[W_DAMP] = p_damp;
    dw[W_REST] = p_rest;
    dw[W_DRAG] = p_drag;
}

/* The layout of the parity case with gw_sim (pitch mask, one unit): one
 * rotational DOF, no translational one, one unit. */
#define GWI_D1_LAYOUT(s) ((s)->na == 1 && (s)->nt == 0 && (s)->nu == 1)

/* GCC's vectoriser packs the rhs's independent scalar chains into pairs of
 * doubles (SLP): on x86-64 the shuffles, and the stage states stored as
 * scalars and reloaded as pairs (no store-to-load forwarding), lengthen the
 * step's dependent chain. Measured with it off (docs/benchmarks.md,
 * maskspeed): the pitch-mask step 11 % faster, the six-DOF one 6 %, the
 * same bits (it changes which instructions compute, not the operations).
 * GWI_HOST_X86: GCC on x86 (not -Os), the hosts measured; a Cortex-M4F
 * has no vector unit, and there the pitch-mask instance (rk4_d1) would
 * only add its test to every other layout's step (+12 instructions in the
 * fw_body step, tools/check-m4-count.sh). */
#if defined(__GNUC__) && !defined(__clang__) && !defined(__OPTIMIZE_SIZE__) &&                     \
    (defined(__x86_64__) || defined(__i386__))
#  define GWI_HOST_X86 1
#  define GWI_SCALAR __attribute__((optimize("no-tree-vectorize")))
#else
#  define GWI_HOST_X86 0
#  define GWI_SCALAR
#endif

/* The right-hand side at y (rhs_at). Hosts (not -Os) get a second copy of
 * it instantiated for the parity case's layout (GWI_D1_LAYOUT): its loops
 * fold to straight code. The same operations in the same order: the same
 * results. smode: each unit's stop law, 3 bits per unit (GWI_STOP_*,
 * engine.h; 0: the law as it is, the plain step's), set by the contact
 * integrator. */
GWI_SCALAR static void rhs(const gw_body_sim *restrict s, const gw_real *restrict y,
                           const gw_real *restrict f, const gw_real *restrict trig,
                           gw_real *restrict dy, gw_real *restrict dw, gwi_uaux *restrict ua,
                           unsigned *restrict sat, const unsigned smode)
{
#if defined(__GNUC__) && !defined(__OPTIMIZE_SIZE__)
    if (GWI_D1_LAYOUT(s)) {
        const gwi_dims d1 = {1, 1, 0, 1};
        rhs_at(s, y, f, trig, dy, dw, ua, sat, d1, smode);
        return;
    }
#endif
    {
        const gwi_dims d = {s->na, s->nu, s->nt, s->nrot};
        rhs_at(s, y, f, trig, dy, dw, ua, sat, d, smode);
    }
}

/* sin and cos of each unit's precession by libm. */
static void trig_exact(const gw_body_sim *s, const gw_real *y, gw_real *trig)
{
    size_t u;
    for (u = 0; u < s->nu; ++u) {
        const gw_real e = y[s->oe + 2 * u];
        trig[2 * u] = gwi_sin(e);
        trig[2 * u + 1] = gwi_cos(e);
    }
}

/* sin, cos of each unit's precession at a stage from those at the step
 * start (the engine's angle addition, as gw_sim). */
GWI_INLINE void trig_near_n(const gw_body_sim *restrict s, const gw_real *restrict y0,
                            const gw_real *restrict y, const gw_real *restrict t0,
                            gw_real *restrict t, const size_t nu)
{
    size_t u;
    for (u = 0; u < nu; ++u) {
        const gw_real e = y[s->oe + 2 * u];
        gwi_sincos_near(t0[2 * u], t0[2 * u + 1], e, e - y0[s->oe + 2 * u], &t[2 * u], &t[2 * u + 1]);
    }
}

GWI_INLINE void trig_near(const gw_body_sim *restrict s, const gw_real *restrict y0,
                          const gw_real *restrict y, const gw_real *restrict t0,
                          gw_real *restrict t)
{
    trig_near_n(s, y0, y, t0, t, s->nu);
}

/* Kinetic + potential energy (PTO spring excluded: its energy is in the
 * PTO's shaft energy, as in gw_sim; end-stop springs included). */
gw_real gwi_body_mech_energy(const gw_body_sim *s, const gw_real *y)
{
    const size_t na = s->na;
    const gw_real *x = y + s->ox, *v = y + s->ov;
    gw_real E = GWI_R(0.0), wh[3] = {GWI_R(0.0), GWI_R(0.0), GWI_R(0.0)};
    size_t i, j, u;
    for (i = 0; i < na; ++i) {
        gw_real mv = GWI_R(0.0), cx = GWI_R(0.0);
        for (j = 0; j < na; ++j) {
            mv += s->g0[i * na + j] * v[j];
            cx += (s->cr[i * na + j] - GWI_R(0.5) * (s->cr[i * na + j] - s->cr[j * na + i])) * x[j];
        }
        E += GWI_R(0.5) * (v[i] * mv + x[i] * cx);
        if (s->rot[i] >= 0) wh[s->rot[i]] = v[i];
    }
    for (u = 0; u < s->nu; ++u) {
        const gwi_unit *un = &s->unit[u];
        const gw_real *R = un->R;
        const gw_real e = y[s->oe + 2 * u], ed = y[s->oe + 2 * u + 1];
        const gw_real w1 = R[0] * wh[0] + R[3] * wh[1] + R[6] * wh[2];
        const gw_real w2 = R[1] * wh[0] + R[4] * wh[1] + R[7] * wh[2];
        const gw_real w3 = R[2] * wh[0] + R[5] * wh[1] + R[8] * wh[2];
        const gw_real pen = gwi_fabs(e) - un->limit;
        if (pen > GWI_R(0.0)) E += GWI_R(0.5) * un->stop_k * pen * pen;
        E += GWI_R(0.5) * un->J * un->omega0 * un->omega0;
        if (un->model == GW_GYRO_FULL) {
            E += GWI_R(0.5) * un->ie * (w1 + ed) * (w1 + ed);
            const gw_real c = gwi_cos(e), sn = gwi_sin(e);
            const gw_real a = w2 * c + w3 * sn, b = -w2 * sn + w3 * c;
            /* 1/2 J Of^2 = 1/2 J W0^2 + J rho (W0 + rho/2), rho = Of - W0 small */
            const gw_real rho = b + (un->free_spin ? y[s->orr + un->ir] : GWI_R(0.0));
            E += GWI_R(0.5) * (un->iy * a * a + un->igz * b * b) + un->J * rho * (un->omega0 + GWI_R(0.5) * rho);
        } else {
            /* the quadratic form in w is in g0 (1/2 v' g0 v above) */
            E += un->ie * ed * (w1 + GWI_R(0.5) * ed);
            if (un->spin_state) {
                /* a FREE spin's deviation r (bearing friction): J r (W0 + r/2), as gw_sim */
                const gw_real rs = y[s->orr + un->ir];
                E += un->J * rs * (un->omega0 + GWI_R(0.5) * rs);
            }
        }
    }
    return E;
}

/* Excitation of the active DOFs at the current step time (the phasors are
 * at s->step_count). */
static void force_now(const gw_body_sim *s, gw_real *f)
{
    size_t i, k;
    for (i = 0; i < s->na; ++i) f[i] = GWI_R(0.0);
    for (k = 0; k < s->nwave; ++k) {
        const gw_real c = s->wave[k].cn, sn = s->wave[k].sn;
        for (i = 0; i < s->na; ++i) f[i] += s->wac[k * s->na + i] * c - s->was[k * s->na + i] * sn;
    }
}

/* Substeps of a step that starts at t: the excitation at the half-substep
 * points t + (j0 + q/2) hs, q = 0..2 nsub (nsub <= GWI_SUB_CHUNK), into
 * fq[6 q + i]. Each component's phasor is rotated by omega hs/2 from its
 * value at the chunk's first point (the step's phasor when j0 = 0): two
 * sines and cosines per component and chunk instead of six per substep. */
#define GWI_SUB_CHUNK 4u
static void force_sub(const gw_body_sim *s, gw_real t, gw_real hs, size_t j0, size_t nsub, gw_real *fq)
{
    const size_t nq = 2 * nsub + 1, na = s->na;
    const gw_real hh = GWI_R(0.5) * hs, t0 = t + (gw_real)j0 * hs;
    size_t i, k, q;
    for (q = 0; q < nq; ++q)
        for (i = 0; i < na; ++i) fq[6 * q + i] = GWI_R(0.0);
    for (k = 0; k < s->nwave; ++k) {
        const gwi_wcomp *w = &s->wave[k];
        const gw_real rc = gwi_cos(w->omega * hh), rs = gwi_sin(w->omega * hh);
        const gw_real *ac = &s->wac[k * na], *as = &s->was[k * na];
        gw_real c, sn;
        if (j0 == 0) {
            c = w->cn, sn = w->sn;
        } else {
#if GWI_LONG_RUN
            /* the exact phase of the step (engine.h), plus the part within it */
            const gw_real th = gwi_wave_phase(w->omega, s->dt, GWI_R(0.0), s->step_count) +
                               w->omega * ((gw_real)j0 * hs);
            (void)t0;
            c = gwi_cos(th), sn = gwi_sin(th);
#else
            c = gwi_cos(w->omega * t0), sn = gwi_sin(w->omega * t0);
#endif
        }
        for (q = 0; q < nq; ++q) {
            for (i = 0; i < na; ++i) fq[6 * q + i] += ac[i] * c - as[i] * sn;
            gwi_rotate(&c, &sn, rc, rs);
        }
    }
}

void gwi_body_wave_sync(gw_body_sim *s)
{
    size_t k;
    for (k = 0; k < s->nwave; ++k) {
        gwi_wcomp *w = &s->wave[k];
#if GWI_LONG_RUN
        const gw_real th = gwi_wave_phase(w->omega, s->dt, GWI_R(0.0), s->step_count);
#else
        const gw_real th = w->omega * (gwi_count_real(s->step_count) * s->dt);
#endif
        w->cn = gwi_cos(th);
        w->sn = gwi_sin(th);
    }
}

static void wave_advance(gw_body_sim *s)
{
    size_t k;
    if (s->step_count % GWI_WAVE_RESYNC == 0) {
        gwi_body_wave_sync(s);
        return;
    }
    for (k = 0; k < s->nwave; ++k) {
        gwi_wcomp *w = &s->wave[k];
        gwi_rotate(&w->cn, &w->sn, w->c1, w->s1);
    }
}

/* ------------------------------------------------------------------ */
/* stepping                                                              */

GWI_INLINE int near_stop_n(const gw_body_sim *restrict s, const gw_real *restrict y, gw_real h,
                           const size_t nu)
{
    size_t u;
    for (u = 0; u < nu; ++u)
        if (gwi_fabs(y[s->oe + 2 * u]) + h * gwi_fabs(y[s->oe + 2 * u + 1]) > s->unit[u].limit) return 1;
    return 0;
}

GWI_INLINE int near_stop(const gw_body_sim *restrict s, const gw_real *restrict y, gw_real h)
{
    return near_stop_n(s, y, h, s->nu);
}

/* One stage's right-hand side: the parity layout's instance of rhs_at
 * inlined (d1), or rhs. */
GWI_INLINE void stage_rhs(const gw_body_sim *restrict s, const gw_real *restrict y,
                          const gw_real *restrict f, const gw_real *restrict trig,
                          gw_real *restrict dy, gw_real *restrict dw, unsigned *restrict sat,
                          const int d1)
{
    if (d1) {
        const gwi_dims dd = {1, 1, 0, 1};
        rhs_at(s, y, f, trig, dy, dw, NULL, sat, dd, 0u);
    } else {
        rhs(s, y, f, trig, dy, dw, NULL, sat, 0u);
    }
}

/* One RK4 step of size h from y into out (out != y) with the excitation at
 * t, t + h/2, t + h; w and wout hold the stepped energy integrals only
 * (s->wsel order, s->nws of them); yt, k: ny scratch states. Returns 1 near
 * an end stop, 2 when a PTO saturation switched between stages, 0
 * otherwise (lib/sim's rule). nu: s->nu, or 1 as a constant with d1 (the
 * parity layout, GWI_D1_LAYOUT, whose rhs instance then inlines). */
GWI_INLINE gwi_step_kind rk4_n(gw_body_sim *restrict s, const gw_real *restrict y,
                               const gw_real *restrict w, gw_real h, const gw_real *f0,
                               const gw_real *f1, const gw_real *f2, gw_real *restrict out,
                               gw_real *restrict wout, gw_real *restrict yt, gw_real *restrict k,
                               const size_t ny, const size_t nu, const int d1)
{
    gw_real kw[GWI_NW_MAX];
    const unsigned char *sel = s->wsel;
    const size_t nw = s->nws;
    const gw_real hh = GWI_R(0.5) * h, h6 = h / GWI_R(6.0), h3 = h / GWI_R(3.0);
    unsigned sat[4] = {0u, 0u, 0u, 0u};
    int near = near_stop_n(s, y, h, nu);
    gw_real t0[2 * GW_MAX_UNITS], t[2 * GW_MAX_UNITS]; /* filled for the nu units */
    size_t i;
    trig_exact(s, y, t0);
    stage_rhs(s, y, f0, t0, k, kw, &sat[0], d1);
    for (i = 0; i < ny; ++i) {
        out[i] = y[i] + h6 * k[i];
        yt[i] = y[i] + hh * k[i];
    }
#if GWI_LONG_RUN
    /* wout gets the increments (the caller adds them, compensated) */
    (void)w;
    for (i = 0; i < nw; ++i) wout[i] = h6 * kw[sel[i]];
#else
    for (i = 0; i < nw; ++i) wout[i] = w[i] + h6 * kw[sel[i]];
#endif
    near |= near_stop_n(s, yt, h, nu);
    trig_near_n(s, y, yt, t0, t, nu);
    stage_rhs(s, yt, f1, t, k, kw, &sat[1], d1);
    for (i = 0; i < ny; ++i) {
        out[i] += h3 * k[i];
        yt[i] = y[i] + hh * k[i];
    }
    for (i = 0; i < nw; ++i) wout[i] += h3 * kw[sel[i]];
    near |= near_stop_n(s, yt, h, nu);
    trig_near_n(s, y, yt, t0, t, nu);
    stage_rhs(s, yt, f1, t, k, kw, &sat[2], d1);
    for (i = 0; i < ny; ++i) {
        out[i] += h3 * k[i];
        yt[i] = y[i] + h * k[i];
    }
    for (i = 0; i < nw; ++i) wout[i] += h3 * kw[sel[i]];
    near |= near_stop_n(s, yt, h, nu);
    trig_near_n(s, y, yt, t0, t, nu);
    stage_rhs(s, yt, f2, t, k, kw, &sat[3], d1);
    for (i = 0; i < ny; ++i) out[i] += h6 * k[i];
    for (i = 0; i < nw; ++i) wout[i] += h6 * kw[sel[i]];
    near |= near_stop_n(s, out, h, nu);
    if (near) return GWI_STEP_NEAR_STOP;
    return (sat[0] | sat[1] | sat[2] | sat[3]) != (sat[0] & sat[1] & sat[2] & sat[3]) ? GWI_STEP_SAT_SWITCH
                                                                                      : GWI_STEP_SMOOTH;
}

/* rk4_n for the parity layout (GWI_D1_LAYOUT) on GWI_HOST_X86: its rhs
 * instance and everything it calls inlined into the stages (flatten), so
 * that the stage states pass in registers and no call splits the chain,
 * and not vectorised (GWI_SCALAR). The same operations in the same order:
 * the same bits (docs/benchmarks.md, maskspeed: 18 % less time per step). */
#if GWI_HOST_X86
__attribute__((flatten, noinline)) GWI_SCALAR static gwi_step_kind
rk4_d1(gw_body_sim *restrict s, const gw_real *restrict y, const gw_real *restrict w, gw_real h,
       const gw_real *f0, const gw_real *f1, const gw_real *f2, gw_real *restrict out,
       gw_real *restrict wout)
{
    return rk4_n(s, y, w, h, f0, f1, f2, out, wout, s->yt, s->yk, s->ny, 1, 1);
}
#endif

/* One RK4 step (rk4_n) for any layout; the parity layout's own instance on
 * GWI_HOST_X86. Other targets and a size build keep one copy. */
static gwi_step_kind rk4(gw_body_sim *restrict s, const gw_real *restrict y,
                         const gw_real *restrict w, gw_real h, const gw_real *f0, const gw_real *f1,
                         const gw_real *f2, gw_real *restrict out, gw_real *restrict wout)
{
#if GWI_HOST_X86
    if (GWI_D1_LAYOUT(s)) return rk4_d1(s, y, w, h, f0, f1, f2, out, wout);
#endif
    return rk4_n(s, y, w, h, f0, f1, f2, out, wout, s->yt, s->yk, s->ny, s->nu, 0);
}

/* The engine's rules: per unit c(eps) h / I_eps <= GWI_DAMP_H with c(eps)
 * of the law at |eps| + h |eps'| (limiting damping included), per DOF
 * 2 b_q |v| h / (M + A_inf)_ii <= GWI_DAMP_H. */
static size_t damping_substeps(const gw_body_sim *s, const gw_real *y, gw_real h)
{
    size_t u, i, best = 1;
    for (u = 0; u < s->nu; ++u) {
        const size_t n = gwi_damping_substeps(GWI_LAW(&s->unit[u]), y[s->oe + 2 * u], y[s->oe + 2 * u + 1], h,
                                              s->unit[u].inv_ie);
        if (n > best) best = n;
    }
    for (i = 0; i < s->na; ++i) {
        const size_t n = gwi_drag_substeps(s->bq[i], y[s->ov + i], h, s->inv_md[i]);
        if (n > best) best = n;
    }
    return best;
}

static size_t max_nsub(const gw_body_sim *s)
{
    size_t u, n = 1;
    for (u = 0; u < s->nu; ++u)
        if (s->unit[u].nsub > n) n = s->unit[u].nsub;
    return n;
}

/* The energy integrals the configuration needs stepped: the hull's when
 * their integrand can be non-zero (excitation: a wave; radiation: its
 * states; external work: a non-zero external force; damping: B_v; the
 * restoring work: a non-symmetric C; drag: a non-zero b_q), per unit the
 * PTO's always, the motor's for a FULL model with HELD spin or with
 * friction, the end stop's with a finite limit, friction's with friction,
 * the generator's and motor's electrical energies with an efficiency < 1
 * (lossless: copied from the PTO's and the motor's). Grows only: an
 * integral once stepped stays stepped until a reset. Called wherever the
 * configuration changes (init_static, reset, set_losses, set_force,
 * set_quadratic_damping, restore), never from the step. */
void gwi_body_audit_span(gw_body_sim *s)
{
    uint32_t need = 0u;
    size_t i, u, n = 0;
    if (s->nwave > 0) need |= 1u << W_EXC;
    if (s->nrad > 0) need |= 1u << W_RAD;
    if (s->has_bv) need |= 1u << W_DAMP;
    if (s->has_ca) need |= 1u << W_REST;
    for (i = 0; i < s->na; ++i) {
        if (s->fext[s->act[i]] != GWI_R(0.0)) need |= 1u << W_EXT;
        if (s->bq[i] != GWI_R(0.0)) need |= 1u << W_DRAG;
    }
    for (u = 0; u < s->nu; ++u) {
        const gwi_unit *un = &s->unit[u];
        const unsigned o = (unsigned)(W_HULL + GWI_UW * u);
        need |= 1u << (o + U_PTO);
        if ((un->model == GW_GYRO_FULL && !un->free_spin) || un->loss.has_fric) need |= 1u << (o + U_MOT);
        if (un->limit < (gw_real)INFINITY) need |= 1u << (o + U_STOP);
        if (un->loss.has_fric) need |= 1u << (o + U_FRIC);
        if (!(un->loss.eta_g == GWI_R(1.0) && un->loss.eta_m == GWI_R(1.0)))
            need |= (1u << (o + U_GEN)) | (1u << (o + U_MEL));
    }
    if ((need & ~s->wneed) == 0u) return;
    need |= s->wneed;
    for (i = 0; i < s->nw; ++i)
        if (need & (1u << i)) s->wsel[n++] = (unsigned char)i;
    s->wneed = need;
    s->nws = n;
}

/* A lossless unit's electrical energies: its shaft energies (eta = 1). */
static void audit_mirror(gw_body_sim *s)
{
    size_t u;
    for (u = 0; u < s->nu; ++u) {
        const size_t o = W_HULL + GWI_UW * u;
        if (s->wneed & (1u << (o + U_GEN))) continue;
        s->w[o + U_GEN] = s->w[o + U_PTO];
        s->w[o + U_MEL] = s->w[o + U_MOT];
#if GWI_LONG_RUN
        s->wlo[o + U_GEN] = s->wlo[o + U_PTO];
        s->wlo[o + U_MEL] = s->wlo[o + U_MOT];
#endif
    }
}

/* The contact integrator's view of the body (engine.h gwi_contact): the
 * integrated vector is the state (ny) then the stepped energy integrals
 * (nws, as increments); the excitation at t + tau from the phasors rotated
 * by omega tau, the stage sin/cos from those of the step's start. */
typedef struct body_contact_ctx {
    const gw_body_sim *s;
    const gw_real *y0;
    gw_real t0[2 * GW_MAX_UNITS];
} body_contact_ctx;

static void contact_rhs(void *ctx, gw_real tau, const gw_real *y, gw_real *dy, const unsigned char *mode)
{
    body_contact_ctx *x = (body_contact_ctx *)ctx;
    const gw_body_sim *s = x->s;
    const size_t na = s->na, ny = s->ny;
    gw_real f[6], trig[2 * GW_MAX_UNITS], kw[GWI_NW_MAX];
    unsigned smode = 0u; /* 3 bits per unit: GWI_STOP_* */
    size_t i, k;
    for (i = 0; i < na; ++i) f[i] = GWI_R(0.0);
    for (k = 0; k < s->nwave; ++k) {
        const gwi_wcomp *w = &s->wave[k];
        const gw_real a = w->omega * tau;
        const gw_real *ac = &s->wac[k * na], *as = &s->was[k * na];
        gw_real rs, rc, c, sn;
        gwi_sincos_near(GWI_R(0.0), GWI_R(1.0), a, a, &rs, &rc);
        c = w->cn * rc - w->sn * rs;
        sn = w->sn * rc + w->cn * rs;
        for (i = 0; i < na; ++i) f[i] += ac[i] * c - as[i] * sn;
    }
    for (k = 0; k < s->nu; ++k) smode |= (unsigned)mode[k] << (3u * k);
    trig_near(s, x->y0, y, x->t0, trig);
    /* no saturation flag: a switch is one of the contact integrator's
     * located events (gwi_contact.law) */
    rhs(s, y, f, trig, dy, kw, NULL, NULL, smode);
    for (i = 0; i < s->nws; ++i) dy[ny + i] = kw[s->wsel[i]];
}

/* The body as a model for the contact integrator (engine.h gwi_contact):
 * the state (ny) then the stepped integrals (nws), no rhs reads them. Out
 * of line in a speed build (inlined, it cost the plain step's register
 * allocation an instruction). */
#if defined(__GNUC__) && !defined(__OPTIMIZE_SIZE__)
__attribute__((noinline))
#endif
static void contact_model(const gw_body_sim *s, body_contact_ctx *x, gwi_contact *c)
{
    size_t u;
    c->rhs = contact_rhs;
    c->ctx = x;
    c->n = s->ny + s->nws;
    c->wa = s->ny;
    c->ww = c->wb = c->n;
    c->nu = s->nu;
    c->oe = s->oe;
    c->se = 2;
    for (u = 0; u < s->nu; ++u) c->limit[u] = s->unit[u].limit;
    c->nuni = max_nsub(s);
    c->maxp = GWI_CONTACT_MAXP(c->nuni);
    for (u = 0; u < s->nu; ++u) c->rate[u] = gwi_sqrt(s->unit[u].stop_k * s->unit[u].inv_ie);
    for (u = 0; u < s->nu; ++u) c->beta[u] = s->unit[u].stop_beta;
    for (u = 0; u < s->nu; ++u) c->law[u] = gwi_contact_law(GWI_LAW(&s->unit[u]));
}

/* A step at the end stop by the engine's contact integrator: yn gets the
 * state, inc the stepped integrals' increments (a PTO saturation switch is
 * one of its located events). */
static void contact_step(gw_body_sim *s, gw_real h, gw_real *yn, gw_real *inc, gwi_contact_count *cnt,
                         gw_real *ws)
{
    const size_t ny = s->ny, n = ny + s->nws;
    gw_real *y0 = ws + GWI_CONTACT_IO * n, *out = y0;
    body_contact_ctx x;
    gwi_contact c;
    size_t u;
    memcpy(y0, s->y, ny * sizeof(gw_real));
    for (u = ny; u < n; ++u) y0[u] = GWI_R(0.0);
    x.s = s;
    x.y0 = s->y;
    trig_exact(s, s->y, x.t0);
    contact_model(s, &x, &c);
    gwi_contact_step(&c, h, y0, out, ws, cnt);
    memcpy(yn, out, ny * sizeof(gw_real));
    memcpy(inc, out + ny, s->nws * sizeof(gw_real));
}

/* contact_step in the body's work space: the contact vectors follow ys
 * (body.c's layout; s->cws) */
static void contact_step_cws(gw_body_sim *s, gw_real h, gw_real *yn, gw_real *inc, gwi_contact_count *cnt)
{
    const size_t al = GW_BODY_ALIGN / sizeof(gw_real);
    contact_step(s, h, yn, inc, cnt, s->ys + (s->ny + al - 1) / al * al);
}

/* contact_step with its vectors on the stack, for a saturation switch in a
 * body without that work space whose integrated vector (ny + nws) is at
 * most GWI_BODY_CONTACT_STACK long (as gw_sim keeps its contact vectors:
 * 10 x 32 reals, 2.5 KB in double, only during such a step) */
#define GWI_BODY_CONTACT_STACK 32
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static void contact_step_stack(gw_body_sim *s, gw_real h, gw_real *yn, gw_real *inc, gwi_contact_count *cnt)
{
    gw_real ws[GWI_CONTACT_VECS * GWI_BODY_CONTACT_STACK];
    contact_step(s, h, yn, inc, cnt, ws);
}

/* A step the stop's contact integrator takes (engine_contact.c: located
 * entries, exits and saturation switches, order-6 pieces in contact), in
 * the work space or on the stack: the state into yn, the stepped integrals
 * into wa (their increments in a long-run build), its pieces into *m and
 * right-hand sides into *nrhs. */
static void contact_take(gw_body_sim *s, gw_real h, gw_real *yn, gw_real *wa, size_t *m, size_t *nrhs)
{
    gwi_contact_count cc;
    if (s->cws)
        contact_step_cws(s, h, yn, wa, &cc);
    else
        contact_step_stack(s, h, yn, wa, &cc);
#if !GWI_LONG_RUN
    {
        size_t i;
        for (i = 0; i < s->nws; ++i) wa[i] += s->w[s->wsel[i]];
    }
#endif
    *m = cc.pieces;
    *nrhs = cc.rhs;
}

/* Each unit with a law source sets its law once per step from the state at
 * the step's start t; the first status other than GW_OK is returned. */
static gw_status sample_laws(gw_body_sim *s, gw_real t)
{
    size_t i, k;
    for (k = 0; k < s->nu; ++k) {
        gwi_unit *un = &s->unit[k];
        gw_real w = GWI_R(0.0);
        gwi_law_sample x;
        gw_status cst;
        if (!un->law_fn) continue;
        for (i = 0; i < s->na; ++i)
            if (s->rot[i] >= 0) w += un->R[3 * s->rot[i] + 1] * s->y[s->ov + i];
        x.t = t;
        x.pitch_rate = w;
        x.precession = s->y[s->oe + 2 * k];
        x.precession_rate = s->y[s->oe + 2 * k + 1];
        x.restart = un->restart;
        x.dt = s->dt;
        cst = un->law_fn(un->law_user, &x, &un->eff);
        if (cst != GW_OK) return cst;
        un->restart = 0;
    }
    return GW_OK;
}

/* The wave forces at the step's start, middle and end (f0, f1, f2 on the
 * active DOFs) from the phasors at the step's start. */
static void force_step(const gw_body_sim *s, gw_real *f0, gw_real *f1, gw_real *f2)
{
    const size_t na = s->na;
    size_t i, k;
    for (i = 0; i < na; ++i) f0[i] = f1[i] = f2[i] = GWI_R(0.0);
    for (k = 0; k < s->nwave; ++k) {
        const gwi_wcomp *w = &s->wave[k];
        const gw_real c0 = w->cn, s0 = w->sn;
        const gw_real c1 = c0 * w->ch - s0 * w->sh, s1 = s0 * w->ch + c0 * w->sh;
        const gw_real c2 = c0 * w->c1 - s0 * w->s1, s2 = s0 * w->c1 + c0 * w->s1;
        const gw_real *ac = &s->wac[k * na], *as = &s->was[k * na];
        for (i = 0; i < na; ++i) {
            f0[i] += ac[i] * c0 - as[i] * s0;
            f1[i] += ac[i] * c1 - as[i] * s1;
            f2[i] += ac[i] * c2 - as[i] * s2;
        }
    }
}

gw_status gw_body_sim_step(gw_body_sim *s, size_t nsteps)
{
    size_t st, i;
    gw_real h;
    gw_status lv = gwi_body_live(s);
    if (lv != GW_OK) return lv;
    if (s->stopped) return GW_ENONFINITE;
    h = s->dt;
    for (st = 0; st < nsteps; ++st) {
        const size_t ny = s->ny;
        const gw_real t = gwi_count_real(s->step_count) * h;
        gw_real f0[6], f1[6], f2[6], fq[6 * (2 * GWI_SUB_CHUNK + 1)];
        gw_real *yn = s->yo, wa[GWI_NW_MAX], wb[GWI_NW_MAX], *wn = wa;
        const unsigned char *sel = s->wsel;
        const size_t nws = s->nws;
        size_t mdamp, nsub, m, nrk = 1, nrhs;
        int why, sub = 0, contact;
        gwi_step_kind ev;
#if GWI_LONG_RUN
        gw_real lo[GWI_NW_MAX];
#endif
        gw_status cst = sample_laws(s, t);
        if (cst != GW_OK) return cst;
        nsub = max_nsub(s);
        force_step(s, f0, f1, f2);
        mdamp = damping_substeps(s, s->y, h);
        if (mdamp > 1) {
            ev = near_stop(s, s->y, h) && nsub > mdamp ? GWI_STEP_STIFF_AT_STOP : GWI_STEP_STIFF_DAMPING;
            nrk = 0;
        } else if (near_stop(s, s->y, h)) {
            /* at or near a stop from the start: no trial step */
            ev = GWI_STEP_NEAR_STOP;
            nrk = 0;
        } else {
#if GWI_LONG_RUN
            ev = rk4(s, s->y, NULL, h, f0, f1, f2, yn, wn); /* wn: increments */
#else
            for (i = 0; i < nws; ++i) wb[i] = s->w[sel[i]];
            ev = rk4(s, s->y, wb, h, f0, f1, f2, yn, wn);
#endif
        }
        /* the contact integrator takes a step at the stop, and one whose
         * PTO rating starts or stops clipping (with or without a stop) in a
         * body with its work space (body.c: a finite stop or torque_max at
         * creation) or a short enough state for it on the stack; else
         * that one takes uniform substeps across the kink (physics.md
         * section 4) */
        contact = ev == GWI_STEP_NEAR_STOP ||
                  (ev == GWI_STEP_SAT_SWITCH && (s->cws || ny + nws <= GWI_BODY_CONTACT_STACK));
        if (contact) {
            contact_take(s, h, yn, wa, &m, &nrhs);
            wn = wa;
            why = ev == GWI_STEP_SAT_SWITCH ? GWI_WHY_SATURATION : GWI_WHY_STOP;
            nrhs += 4 * nrk;
            nrk += m;
        } else {
            m = gwi_step_substeps(ev, nsub, mdamp, &why);
            nrhs = 4 * (nrk + m);
            nrk += m;
        }
        if (why != GWI_WHY_NONE && !contact) {
            const gw_real hs = h / (gw_real)m;
            size_t j;
            gw_real *cur = s->ys, *nxt = s->yo, *wc = wa, *wx = wb;
            memcpy(cur, s->y, ny * sizeof(gw_real));
            for (i = 0; i < nws; ++i) wc[i] = s->w[sel[i]];
#if GWI_LONG_RUN
            for (i = 0; i < nws; ++i) lo[i] = s->wlo[sel[i]];
#endif
            for (j = 0; j < m; ++j) {
                const size_t q = 2 * (j % GWI_SUB_CHUNK);
                gw_real *tmp;
                if (q == 0) force_sub(s, t, hs, j, m - j < GWI_SUB_CHUNK ? m - j : GWI_SUB_CHUNK, fq);
                (void)rk4(s, cur, wc, hs, &fq[6 * q], &fq[6 * (q + 1)], &fq[6 * (q + 2)], nxt, wx);
                tmp = cur;
                cur = nxt;
                nxt = tmp;
#if GWI_LONG_RUN
                for (i = 0; i < nws; ++i) gwi_acc_add(&wc[i], &lo[i], wx[i]);
#else
                tmp = wc;
                wc = wx;
                wx = tmp;
#endif
            }
            yn = cur;
            wn = wc;
            sub = 1;
        }
        if (gwi_nonfinite(yn, ny) || gwi_nonfinite(wn, nws)) {
            s->stopped = 1;
            return GW_ENONFINITE;
        }
        memcpy(s->y, yn, ny * sizeof(gw_real));
#if GWI_LONG_RUN
        if (sub) {
            for (i = 0; i < nws; ++i) {
                s->w[sel[i]] = wn[i];
                s->wlo[sel[i]] = lo[i];
            }
        } else {
            for (i = 0; i < nws; ++i) gwi_acc_add(&s->w[sel[i]], &s->wlo[sel[i]], wn[i]);
        }
#else
        (void)sub;
        for (i = 0; i < nws; ++i) s->w[sel[i]] = wn[i];
#endif
        audit_mirror(s);
        s->step_count++;
        wave_advance(s);
        if (why != GWI_WHY_NONE) gwi_stats_step(&s->stats, m, why, nrk, nrhs);
    }
    return GW_OK;
}

/* Per-unit torques and moments at the current state and time (the
 * right-hand side evaluated in the scratch s->yk). */
void gwi_body_unit_aux(const gw_body_sim *s, gwi_uaux *ua)
{
    gw_real f[6], trig[2 * GW_MAX_UNITS];
    force_now(s, f);
    memset(ua, 0, GW_MAX_UNITS * sizeof *ua);
    trig_exact(s, s->y, trig);
    gw_real kw[GWI_NW_MAX];
    rhs(s, s->y, f, trig, s->yk, kw, ua, NULL, 0u);
}
