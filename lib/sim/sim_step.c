/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The pitch-only simulator's stepping (the firmware path): the right-hand
 * side, the classical RK4 step, the substeps (stiff damping, the end stop,
 * saturation kinks) and gw_sim_step. The right-hand side and the RK4 step
 * stay in the translation unit of gw_sim_step so that they inline into it
 * (its speed and its instruction count on a Cortex-M4F, tools/m4count).
 * Layout: sim_impl.h; creation: sim.c; setters and getters: sim_api.c.
 */
#include "sim/sim_impl.h"

/* ------------------------------------------------------------------ */
/* right-hand side                                                       */

/* Radiation x' = A x + B v (modal blocks or dense); returns mu = C x. rad4:
 * s->rad4 as a constant, or -1 (read s->rad4). Out of line in a size build
 * (inlined into the rhs, its loops cost the rhs registers: 20 B more). */
GWI_INLINE_SPEED gw_real rad_rhs(const gw_sim *restrict s, const gw_real *restrict x, gw_real v,
                                 gw_real *restrict dx, const int rad4)
{
    const size_t n = s->nrad;
    gw_real mu = GWI_R(0.0);
    size_t k;
#ifndef __OPTIMIZE_SIZE__ /* a size build keeps the loops only */
    const int r4 = rad4 < 0 ? s->rad4 : rad4;
    if (r4) {
        /* order 4 with one or two pairs (the paper's case: one pair, two
         * real poles): unrolled, the same operations in the same order as
         * the loops below (same bits) */
        const gw_real *a = s->ra, *rb = s->rb, *rc = s->rc;
        const gw_real x0 = x[0], x1 = x[1], x2 = x[2], x3 = x[3];
        dx[0] = a[0] * x0 + a[1] * x1 + rb[0] * v;
        dx[1] = a[2] * x0 + a[3] * x1 + rb[1] * v;
        if (r4 == 2) {
            dx[2] = a[4] * x2 + a[5] * x3 + rb[2] * v;
            dx[3] = a[6] * x2 + a[7] * x3 + rb[3] * v;
        } else {
            dx[2] = a[4] * x2 + rb[2] * v;
            dx[3] = a[5] * x3 + rb[3] * v;
        }
        mu += rc[0] * x0;
        mu += rc[1] * x1;
        mu += rc[2] * x2;
        mu += rc[3] * x3;
        return mu;
    }
#else
    (void)rad4;
#endif
    if (s->modal) {
        const size_t np = s->npairs;
        for (k = 0; k < np; ++k) {
            const gw_real *a = &s->ra[4 * k];
            gw_real x1 = x[2 * k], x2 = x[2 * k + 1];
            dx[2 * k] = a[0] * x1 + a[1] * x2 + s->rb[2 * k] * v;
            dx[2 * k + 1] = a[2] * x1 + a[3] * x2 + s->rb[2 * k + 1] * v;
        }
        for (k = 2 * np; k < n; ++k) dx[k] = s->ra[4 * np + k - 2 * np] * x[k] + s->rb[k] * v;
    } else {
        size_t j;
        for (k = 0; k < n; ++k) {
            gw_real acc = s->rb[k] * v;
            for (j = 0; j < n; ++j) acc += s->ra[k * n + j] * x[j];
            dx[k] = acc;
        }
    }
    for (k = 0; k < n; ++k) mu += s->rc[k] * x[k];
    return mu;
}

/* The FULL model's pitch and gimbal accelerations (physics.md section 2),
 * with Tt = PTO + end-stop torque and tf the bearing friction: *vdot,
 * *eacc, the FREE spin's *wdot or the HELD spin's motor torque *tm and
 * power *pmot, and the spin rate *w. */
GWI_INLINE void full_model(const gw_sim *restrict s, const gw_real *restrict y, gw_real hull_f, gw_real Tt,
                           gw_real tf, gw_real sn, gw_real cs, gw_real *restrict vdot, gw_real *restrict eacc,
                           gw_real *restrict wdot, gw_real *restrict tm, gw_real *restrict pmot,
                           gw_real *restrict w)
{
    const gw_real v = y[Y_DD], ed = y[Y_ED], sc = sn * cs;
    const int free_spin = s->spin_mode == GW_SPIN_FREE;
    const gw_real wr = free_spin ? s->omega_held + y[Y_W] : s->omega_held;
    const gw_real Jw = free_spin ? s->J * wr : s->H; /* H = J omega_held */
    gw_real num = hull_f - s->kc * sc * ed * v + Jw * ed * cs;
    *w = wr;
    *eacc = (Tt + s->hkc * sc * v * v - Jw * v * cs) * s->inv_ieps;
    if (free_spin) {
        gw_real meff = s->m0 + s->ia * cs * cs + s->iz * sn * sn;
        num += s->J * sc * v * ed;
        if (s->loss.has_fric) num += tf * sn;
        *vdot = num / meff;
        *wdot = *vdot * sn + v * ed * cs;
        if (s->loss.has_fric) *wdot += tf / s->J;
    } else {
        gw_real meff = s->m0 + s->ia * cs * cs + s->jiz * sn * sn;
        *vdot = num / meff;
        *tm = -s->J * (*vdot * sn + v * ed * cs);
        if (s->loss.has_fric) *tm -= tf;
        *pmot = *tm * wr;
    }
}

/* REDUCED / LINEAR (and the tests' one-sided variant), arguments as
 * full_model's: H = J spin_speed, except a FREE spin that bearing friction
 * decelerates (J w' = T_f); a HELD spin's motor supplies the friction
 * torque. */
GWI_INLINE void reduced_model(const gw_sim *restrict s, gw_real v, gw_real ed, gw_real hull_f, gw_real Tt,
                              gw_real tf, gw_real w, gw_real cs, gw_real *restrict vdot,
                              gw_real *restrict eacc, gw_real *restrict wdot, gw_real *restrict tm,
                              gw_real *restrict pmot)
{
    gw_real Hn = s->H;
    if (s->loss.has_fric) {
        if (s->spin_mode == GW_SPIN_FREE) {
            Hn = s->J * w;
            *wdot = tf / s->J;
        } else {
            *tm = -tf;
            *pmot = *tm * w;
        }
    }
    if (s->model == GW_GYRO_REDUCED) {
        *vdot = (hull_f + Hn * ed * cs) * s->inv_mr;
        *eacc = (Tt - Hn * v * cs) * s->inv_ieps;
    } else if (s->model == GW_GYRO_LINEAR) {
        *vdot = (hull_f + Hn * ed) * s->inv_mr;
        *eacc = (Tt - Hn * v) * s->inv_ieps;
    } else { /* GWI_SIM_MODEL_ONE_SIDED_COS (tests only, sim_internal.h) */
        *vdot = (hull_f + Hn * ed * cs) * s->inv_mr;
        *eacc = (Tt - Hn * v) * s->inv_ieps;
    }
}

/* Right-hand side at state y with excitation tau; sn, cs = sin, cos of
 * y[Y_E] (used by the FULL and REDUCED models). *saturated (not NULL) is
 * set to 1 when a rating clips the PTO torque, left alone otherwise. */
GWI_INLINE void rhs(const gw_sim *restrict s, const gw_real *restrict y, gw_real tau, gw_real sn,
                    gw_real cs, gw_real *restrict dy, gwi_aux *restrict aux, int *restrict saturated,
                    const int rad4, const unsigned smode)
{
    const gw_real *x = y + Y_X;
    gw_real *dx = dy + Y_X;
#ifndef GW_NO_ENERGY_AUDIT
    gw_real *dw = dy + Y_EN;
#endif
    const gw_real d = y[Y_D], v = y[Y_DD], e = y[Y_E], ed = y[Y_ED];
    gw_real mu, hull_f, vdot, eacc = GWI_R(0.0), wdot = GWI_R(0.0);
    gw_real T = GWI_R(0.0), ts = GWI_R(0.0), diss = GWI_R(0.0), tm = GWI_R(0.0), pmot = GWI_R(0.0);
    gw_real ceff = GWI_R(0.0), tf = GWI_R(0.0), pfric = GWI_R(0.0), w = s->omega_held, pel, mel;
    gw_real pdrag = GWI_R(0.0);

    mu = rad_rhs(s, x, v, dx, rad4);

    hull_f = tau - mu - s->bv * v - s->g * d;
    if (s->bq != GWI_R(0.0)) {
        /* quadratic drag -b_q |v| v (physics.md section 10) */
        const gw_real fq = s->bq * gwi_fabs(v) * v;
        hull_f -= fq;
        pdrag = fq * v;
    }

    if (!s->has_gyro) {
        vdot = hull_f * s->inv_m0;
    } else {
        /* PTO law (spring-damper, limiting damping, torque/power ratings) */
        T = GWI_PTO_LAW_EVAL_COLD(&s->law, e, ed, &ceff, saturated) + s->ext_torque;
        /* bearing friction on the spin axis (relative rate w) */
        if (s->loss.has_fric) {
            w = (s->spin_mode == GW_SPIN_FREE) ? s->omega_held + y[Y_W] : s->omega_held;
            tf = gwi_friction(&s->loss, w);
            pfric = -tf * w;
        }
        /* end stop: Hunt-Crossley contact beyond |eps| = limit */
        gwi_endstop_mode(e, ed, s->limit, s->stop_k, s->stop_beta, smode, &ts, &diss);
        if (s->model == GW_GYRO_FULL)
            full_model(s, y, hull_f, T + ts, tf, sn, cs, &vdot, &eacc, &wdot, &tm, &pmot, &w);
        else
            reduced_model(s, v, ed, hull_f, T + ts, tf, w, cs, &vdot, &eacc, &wdot, &tm, &pmot);
    }

    dy[Y_D] = v;
    dy[Y_DD] = vdot;
    dy[Y_E] = ed;
    dy[Y_ED] = eacc;
    dy[Y_W] = wdot;
#ifndef GW_NO_ENERGY_AUDIT
    dw[W_EXC] = tau * v;
    dw[W_PTO] = -T * ed;
    dw[W_RAD] = mu * v;
    dw[W_LOSS] = s->bv * v * v + diss + pfric;
    dw[W_MOT] = pmot;
    /* the integrands of the integrals not stepped (audit_span: the first
     * nwa are) are not needed, except by the getters (aux given) */
    if (aux || s->nwa > W_STOP) {
        dw[W_STOP] = diss;
        if (aux || s->nwa > W_FRIC) {
            dw[W_FRIC] = pfric;
            dw[W_DRAG] = pdrag;
            if (aux || s->nwa > W_GEN) {
                /* electrical: eta P while generating, P / eta while supplying power */
                gwi_electrical(&s->loss, -T * ed, pmot, &pel, &mel);
                dw[W_GEN] = pel;
                dw[W_MEL] = mel;
            }
        }
    }
    (void)pel, (void)mel;
#else /* the audit's terms are not needed */
    (void)pel, (void)mel, (void)pfric, (void)pdrag, (void)pmot, (void)diss;
#endif
    if (aux) {
        aux->mu = mu;
        aux->hull_force = hull_f;
        aux->pto_torque = T;
        aux->stop_torque = ts;
        aux->motor_torque = tm;
        aux->pitch_acc = vdot;
        aux->pto_damping = ceff;
        aux->fric_torque = tf;
        aux->spin = w;
        aux->motor_power = pmot;
    }
}

/* *sn, *cs = sin, cos of x (libm): one out-of-line copy of the pair in a
 * size build; the two calls in place otherwise (x has no side effects). */
#ifdef __OPTIMIZE_SIZE__
GWI_INLINE_SPEED void sin_cos(gw_real x, gw_real *sn, gw_real *cs)
{
    *sn = gwi_sin(x);
    *cs = gwi_cos(x);
}
#else
#  define sin_cos(x, sn, cs) (*(cs) = gwi_cos(x), *(sn) = gwi_sin(x))
#endif

/* Excitation at the current step time: the phasors are at s->step_count. */
static gw_real moment_now(const gw_sim *s)
{
    gw_real m = s->ext_moment;
    size_t i;
    for (i = 0; i < s->nwave; ++i) m += s->wave[i].amp * s->wave[i].cn;
    return m;
}

/* Substeps of a step that starts at t: the moments at the half-substep
 * points t + (j0 + q/2) hs, q = 0..2 nsub (nsub <= GWI_SUB_CHUNK), into tq.
 * Each component's phasor is rotated by omega hs/2 from its value at the
 * chunk's first point (the step's phasor when j0 = 0): two sines and cosines
 * per component and chunk instead of three cosines per substep (rounding
 * drift < 2 GWI_SUB_CHUNK ulp). */
#define GWI_SUB_CHUNK 16u
static void moments_sub(const gw_sim *s, gw_real t, gw_real hs, size_t j0, size_t nsub, gw_real *tq)
{
    const size_t nq = 2 * nsub + 1;
    const gw_real hh = GWI_R(0.5) * hs, t0 = t + (gw_real)j0 * hs;
    size_t i, q;
    for (q = 0; q < nq; ++q) tq[q] = s->ext_moment;
    for (i = 0; i < s->nwave; ++i) {
        const gwi_wave_comp *w = &s->wave[i];
        gw_real rc, rs, c, sn;
        sin_cos(w->omega * hh, &rs, &rc);
        if (j0 == 0) {
            c = w->cn, sn = w->sn;
        } else {
#if GWI_LONG_RUN
            /* the exact phase of the step, plus the part within it */
            const gw_real th = gwi_wave_phase(w->omega, s->dt, w->phase, s->step_count) +
                               w->omega * ((gw_real)j0 * hs);
            (void)t0;
#else
            const gw_real th = w->omega * t0 + w->phase;
#endif
            sin_cos(th, &sn, &c);
        }
        for (q = 0; q < nq; ++q) {
            tq[q] += w->amp * c;
            gwi_rotate(&c, &sn, rc, rs);
        }
    }
}

/* Wave phasors at step s->step_count (exact). */
void gwi_sim_wave_sync(gw_sim *s)
{
    size_t i;
    for (i = 0; i < s->nwave; ++i) {
        gwi_wave_comp *w = &s->wave[i];
        gw_real th = gwi_wave_phase(w->omega, s->dt, w->phase, s->step_count);
        sin_cos(th, &w->sn, &w->cn);
    }
}

/* Advance the wave phasors to the new s->step_count. */
static void wave_advance(gw_sim *s)
{
    size_t i;
    if (s->step_count % GWI_WAVE_RESYNC == 0) {
        gwi_sim_wave_sync(s);
        return;
    }
    for (i = 0; i < s->nwave; ++i) {
        gwi_wave_comp *w = &s->wave[i];
        gwi_rotate(&w->cn, &w->sn, w->c1, w->s1);
    }
}

gw_real gwi_sim_rhs_now(const gw_sim *s, gw_real *dy, gwi_aux *aux)
{
    int sat_unread = 0; /* the law evaluator's target (contact_rhs) */
    const gw_real tau = moment_now(s);
    gw_real sn, cs;
    sin_cos(s->y[Y_E], &sn, &cs);
    rhs(s, s->y, tau, sn, cs, dy, aux, &sat_unread, -1, GWI_STOP_AUTO);
    return tau;
}


/* ------------------------------------------------------------------ */
/* stepping                                                              */

gw_status gwi_sim_live(const gw_sim *s)
{
    if (!s) return GW_EINVAL;
    return (s->magic == GWI_SIM_MAGIC && s->self == s) ? GW_OK : GW_ESTATE;
}

/* Full unrolling of the state loops of a speed build (GCC; other
 * compilers and size builds keep the loops). */
#if defined(__GNUC__) && !defined(__clang__) && !defined(__OPTIMIZE_SIZE__)
#  define GWI_UNROLL _Pragma("GCC unroll 16")
#else
#  define GWI_UNROLL
#endif

/* 1 if the gimbal is in contact with the stop, or may reach it within h.
 * One copy in a size build (gcc -Os inlines it into its five callers). */
GWI_INLINE_SPEED int near_stop(const gw_sim *restrict s, const gw_real *restrict y, gw_real h)
{
    return gwi_fabs(y[Y_E]) + h * gwi_fabs(y[Y_ED]) > s->limit;
}

/* GCC at -O3 cannot see that rhs writes every energy integrand the loop
 * below reads (the first GWI_NWA(s) of them: all W_COUNT when nwa > W_MOT + 1,
 * else the first five) and warns that k may be used uninitialized. */
#if defined(__GNUC__) && !defined(__clang__)
#  pragma GCC diagnostic push
#  pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
/* One classical RK4 step of size h from y into out, with the excitation
 * tau0, tau1, tau2 at t, t + h/2 and t + h; out[Y_EN .. Y_X) gets the
 * increments of the energy integrals (y's are not read). Returns GWI_STEP_NEAR_STOP,
 * GWI_STEP_SAT_SWITCH or GWI_STEP_SMOOTH. */
/* Inlined in every build: a size build has one call (rk4, below), which
 * gcc -Os left out of line with its wrapper (12 B more). */
GWI_INLINE_ONE gwi_step_kind rk4_n(const gw_sim *restrict s, const gw_real *restrict y, gw_real h,
                                   gw_real tau0, gw_real tau1, gw_real tau2, gw_real *restrict out,
                                   const size_t ny, const int rad4)
{
    gw_real k[4][GWI_NY_MAX], yt[GWI_NY_MAX];
    const gw_real hh = GWI_R(0.5) * h, h6 = h / GWI_R(6.0);
    /* no stop (limit infinite): no stage can be near one */
    const int stop = s->limit < (gw_real)INFINITY;
    int near = stop && near_stop(s, y, h);
    int sat[4] = {0, 0, 0, 0};
    const int trig = s->has_gyro && s->model != GW_GYRO_LINEAR;
    gw_real s0 = GWI_R(0.0), c0 = GWI_R(1.0), sn = GWI_R(0.0), cs = GWI_R(1.0);
    size_t i, j;
    if (trig) sin_cos(y[Y_E], &s0, &c0);
    rhs(s, y, tau0, s0, c0, k[0], NULL, &sat[0], rad4, GWI_STOP_AUTO);
    /* stages 2 to 4 at y + (h/2, h/2, h) k_{j-1}, excitation tau1, tau1,
     * tau2; the mechanical head (fixed size) and the radiation tail only:
     * the stages do not read the energy integrals, so they are not formed */
    GWI_UNROLL for (j = 1; j < 4; ++j) {
        const gw_real a = j < 3 ? hh : h;
        const gw_real *kp = k[j - 1];
#ifndef __OPTIMIZE_SIZE__
        GWI_UNROLL for (i = 0; i < Y_EN; ++i) yt[i] = y[i] + a * kp[i];
        GWI_UNROLL for (i = Y_X; i < ny; ++i) yt[i] = y[i] + a * kp[i];
#else /* one loop over both runs */
        for (i = 0; i < ny; ++i)
            if (i < Y_EN || i >= Y_X) yt[i] = y[i] + a * kp[i];
#endif
        near |= stop && near_stop(s, yt, h);
        if (trig) gwi_sincos_near(s0, c0, yt[Y_E], yt[Y_E] - y[Y_E], &sn, &cs);
        rhs(s, yt, j < 3 ? tau1 : tau2, sn, cs, k[j], NULL, &sat[j], rad4, GWI_STOP_AUTO);
    }
#ifndef __OPTIMIZE_SIZE__
    GWI_UNROLL for (i = 0; i < Y_EN; ++i)
        out[i] = y[i] + h6 * (k[0][i] + GWI_R(2.0) * (k[1][i] + k[2][i]) + k[3][i]);
    /* the energy integrals: out holds their increments (the caller adds them) */
    for (i = Y_EN; i < Y_EN + GWI_NWA(s); ++i) out[i] = h6 * (k[0][i] + GWI_R(2.0) * (k[1][i] + k[2][i]) + k[3][i]);
    GWI_UNROLL for (i = Y_X; i < ny; ++i)
        out[i] = y[i] + h6 * (k[0][i] + GWI_R(2.0) * (k[1][i] + k[2][i]) + k[3][i]);
#else /* the same, one loop (the unstepped integrals skipped) */
    for (i = 0; i < ny; ++i) {
        gw_real d;
        if (i >= Y_EN + GWI_NWA(s) && i < Y_X) continue;
        d = h6 * (k[0][i] + GWI_R(2.0) * (k[1][i] + k[2][i]) + k[3][i]);
        out[i] = i >= Y_EN && i < Y_X ? d : y[i] + d;
    }
#endif
    near |= stop && near_stop(s, out, h);
    if (near) return GWI_STEP_NEAR_STOP;
    return (sat[0] | sat[1] | sat[2] | sat[3]) != (sat[0] & sat[1] & sat[2] & sat[3]) ? GWI_STEP_SAT_SWITCH
                                                                                      : GWI_STEP_SMOOTH;
}

#if defined(__GNUC__) && !defined(__clang__)
#  pragma GCC diagnostic pop
#endif

/* rk4_n over the s->ny states. For radiation of order 4 with one pair (the
 * paper's case) the state length and the radiation form are constants, so that the loops over it unroll fully
 * (GWI_UNROLL: no loop overhead on a Cortex-M4F; the same operations in the
 * same order, so the same bits). A size build keeps one copy, with loops. */
static gwi_step_kind rk4(const gw_sim *restrict s, const gw_real *restrict y, gw_real h, gw_real tau0,
                         gw_real tau1, gw_real tau2, gw_real *restrict out)
{
#ifndef __OPTIMIZE_SIZE__
    if (s->rad4 == 1) return rk4_n(s, y, h, tau0, tau1, tau2, out, Y_X + 4, 1);
#endif
    return rk4_n(s, y, h, tau0, tau1, tau2, out, s->ny, -1);
}

/* Substeps a step needs so that the PTO damping and the quadratic drag are
 * resolved (the engine's rules; 1 when they already are, at most
 * GWI_STOP_MAXSUB). Plain RK4 is unstable for c h / I_eps > 2.78 and
 * inaccurate well before. */
static size_t damping_substeps(const gw_sim *s, const gw_real *y, gw_real h)
{
    size_t n = 1, nd;
    if (s->has_gyro) n = gwi_damping_substeps(&s->law, y[Y_E], y[Y_ED], h, s->inv_ieps);
    nd = gwi_drag_substeps(s->bq, y[Y_DD], h, s->inv_m0);
    return nd > n ? nd : n;
}

/* The contact integrator's view of the model (engine.h gwi_contact): the
 * right-hand side at t + tau with the excitation of the phasors rotated by
 * omega tau and the stage sin/cos from those of the step's start. The
 * excitation of the last two tau is kept: an order-6 piece's stages
 * repeat the nodes 1/3 and 1/2 and its last one is the next piece's first
 * (the same tau bit for bit), an RK4 piece's repeat 1/2. */
typedef struct sim_contact_ctx {
    const gw_sim *s;
    gw_real e0, s0, c0;
    gw_real mt[2], mv[2]; /* tau and excitation of the last two */
    int trig;
    int mi; /* the slot written last */
} sim_contact_ctx;

/* The excitation at t + tau. */
static gw_real contact_moment(sim_contact_ctx *x, gw_real tau)
{
    const gw_sim *s = x->s;
    gw_real m = s->ext_moment;
    size_t i;
    if (tau == x->mt[0]) return x->mv[0];
    if (tau == x->mt[1]) return x->mv[1];
    for (i = 0; i < s->nwave; ++i) {
        const gwi_wave_comp *w = &s->wave[i];
        const gw_real a = w->omega * tau;
        gw_real rs, rc;
        gwi_sincos_near(GWI_R(0.0), GWI_R(1.0), a, a, &rs, &rc);
        m += w->amp * (w->cn * rc - w->sn * rs);
    }
    x->mi ^= 1;
    x->mt[x->mi] = tau;
    x->mv[x->mi] = m;
    return m;
}

static void contact_rhs(void *ctx, gw_real tau, const gw_real *y, gw_real *dy, const unsigned char *mode)
{
    sim_contact_ctx *x = (sim_contact_ctx *)ctx;
    const gw_sim *s = x->s;
    const gw_real m = contact_moment(x, tau);
    gw_real sn = GWI_R(0.0), cs = GWI_R(1.0);
    /* never read (a saturation switch is one of the contact integrator's
     * located events, gwi_contact.law), but rhs hands it to the PTO law
     * evaluator, which writes it: no NULL there (each NULL-tolerant form
     * measured cost M4F instructions or -Os flash; issue 26) */
    int sat_unread = 0;
    if (x->trig) gwi_sincos_near(x->s0, x->c0, y[Y_E], y[Y_E] - x->e0, &sn, &cs);
    rhs(s, y, m, sn, cs, dy, NULL, &sat_unread, -1, mode[0]);
}

/* A step at the end stop by the engine's contact integrator: yn gets the
 * state and, in yn[Y_EN ..], the stepped energy integrals' increments (the
 * others are not written). A PTO saturation switch is one of the
 * integrator's located events (gwi_contact.law). */
/* Out of line in a speed build: inlined into gw_sim_step, it cost the
 * plain step 2 M4F instructions (register pressure). */
#if defined(__GNUC__) && !defined(__OPTIMIZE_SIZE__)
__attribute__((noinline))
#endif
static void contact_step(const gw_sim *s, gw_real h, gw_real *yn, gwi_contact_count *cnt)
{
    gw_real ws[GWI_CONTACT_VECS * GWI_NY_MAX], *y0 = ws + GWI_CONTACT_IO * s->ny;
    sim_contact_ctx x;
    gwi_contact c;
    size_t i;
    /* the state, and the stepped integrals' increments from 0 */
    memcpy(y0, s->y, s->ny * sizeof(gw_real));
    for (i = Y_EN; i < Y_EN + GWI_NWA(s); ++i) y0[i] = GWI_R(0.0);
    x.s = s;
    x.e0 = y0[Y_E];
    x.trig = s->has_gyro && s->model != GW_GYRO_LINEAR;
    x.s0 = GWI_R(0.0);
    x.c0 = GWI_R(1.0);
    if (x.trig) sin_cos(x.e0, &x.s0, &x.c0);
    x.mt[0] = x.mt[1] = GWI_R(-1.0); /* no tau (tau >= 0): mv is not read */
    x.mi = 0;
    c.rhs = contact_rhs;
    c.ctx = &x;
    c.n = s->ny;
    c.nu = 1;
    c.oe = Y_E;
    c.se = 2;
    /* the energy integrals: no rhs reads them; those not stepped are not
     * formed (gw_sim_step reads none of them) */
    c.wa = Y_EN;
    c.ww = Y_EN + GWI_NWA(s);
    c.wb = Y_X;
    c.limit[0] = s->limit;
    c.nuni = s->nsub;
    c.maxp = GWI_CONTACT_MAXP(s->nsub);
    c.rate[0] = gwi_sqrt(s->stop_k * s->inv_ieps);
    c.beta[0] = s->stop_beta;
    c.law[0] = s->has_gyro ? gwi_contact_law(&s->law) : NULL;
    gwi_contact_step(&c, h, y0, yn, ws, cnt);
}

/* sum[i] += inc[i] for the n stepped energy integrals, compensated
 * (gwi_acc_add; comp[i] their compensations). */
GWI_INLINE_SPEED void acc_run(gw_real *restrict sum, gw_real *restrict comp, const gw_real *restrict inc,
                              size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) gwi_acc_add(&sum[i], &comp[i], inc[i]);
}

/* NaN iff some yn[i] is not finite: a sum of yn[i] * 0, whose order does
 * not change that (independent partial sums in a speed build; one sum over
 * the written entries in a size build). */
GWI_INLINE gw_real nonfinite_sum(const gw_sim *s, const gw_real *yn)
{
    const size_t ny = s->ny;
    gw_real bad = GWI_R(0.0);
    size_t i;
#ifndef __OPTIMIZE_SIZE__
    gw_real b1 = GWI_R(0.0), b2 = GWI_R(0.0);
    for (i = 0; i < Y_EN; i += 2) {
        bad += yn[i] * GWI_R(0.0);
        if (i + 1 < Y_EN) b1 += yn[i + 1] * GWI_R(0.0);
    }
    for (i = Y_EN; i < Y_EN + GWI_NWA(s); ++i) b1 += yn[i] * GWI_R(0.0);
    for (i = Y_X; i < ny; ++i) b2 += yn[i] * GWI_R(0.0);
    bad += b1 + b2;
#else
    for (i = 0; i < ny; ++i)
        if (i < Y_EN + GWI_NWA(s) || i >= Y_X) bad += yn[i] * GWI_R(0.0); /* not the unstepped integrals */
#endif
    return bad;
}

gw_status gw_sim_step(gw_sim *s, size_t nsteps)
{
    gw_real yn[GWI_NY_MAX];
    gw_real lo[GWI_NW > 0 ? GWI_NW : 1];
    size_t ny, i, st;
    gw_real h;
    gw_status live = gwi_sim_live(s);
    if (live != GW_OK) return live;
    if (s->stopped) return GW_ENONFINITE;
    ny = s->ny;
    h = s->dt;
    for (st = 0; st < nsteps; ++st) {
        const gw_real t = gwi_count_real(s->step_count) * h;
        int sub = 0;
        gw_real tau0 = s->ext_moment, tau1 = s->ext_moment, tau2 = s->ext_moment;
        size_t mdamp, m, nrk = 1, nrhs;
        int why, contact;
        gwi_step_kind ev;
        if (s->law_fn) {
            /* the law source sets the law once per step from the state at its start */
            const gwi_law_sample x = {t, s->y[Y_DD], s->y[Y_E], s->y[Y_ED], s->restart, h};
            const gw_pto_law *lp = &s->law;
            gw_status cst = s->law_fn(s->law_user, &x, &lp);
            if (cst != GW_OK) return cst;
            s->law = *lp;
            s->restart = 0;
        }
        for (i = 0; i < s->nwave; ++i) {
            const gwi_wave_comp *w = &s->wave[i];
            const gw_real c0 = w->cn, s0 = w->sn;
            tau0 += w->amp * c0;
            tau1 += w->amp * (c0 * w->ch - s0 * w->sh);
            tau2 += w->amp * (c0 * w->c1 - s0 * w->s1);
        }
        mdamp = damping_substeps(s, s->y, h);
        if (mdamp > 1) {
            /* stiff PTO damping (c(eps) dt / I_eps > GWI_DAMP_H): substeps */
            ev = near_stop(s, s->y, h) && s->nsub > mdamp ? GWI_STEP_STIFF_AT_STOP : GWI_STEP_STIFF_DAMPING;
            nrk = 0;
        } else if (s->has_gyro && s->limit < (gw_real)INFINITY && near_stop(s, s->y, h)) {
            /* at or near the stop from the start: no trial step */
            ev = GWI_STEP_NEAR_STOP;
            nrk = 0;
        } else {
            ev = rk4(s, s->y, h, tau0, tau1, tau2, yn);
        }
        /* the engine's contact integrator (engine_contact.c) takes a step at
         * the stop and one whose PTO rating starts or stops clipping, with
         * or without a stop: located entries, exits and switches, order-6
         * pieces in contact (its vectors on contact_step's stack; not uniform
         * substeps across the kink: physics.md section 4) */
        contact = ev == GWI_STEP_NEAR_STOP || ev == GWI_STEP_SAT_SWITCH;
        if (contact) {
            gwi_contact_count cc;
            contact_step(s, h, yn, &cc);
            why = ev == GWI_STEP_SAT_SWITCH ? GWI_WHY_SATURATION : GWI_WHY_STOP;
            m = cc.pieces;
            nrhs = 4 * nrk + cc.rhs;
            nrk += m;
        } else {
            m = gwi_step_substeps(ev, s->nsub, mdamp, &why);
            nrhs = 4 * (nrk + m);
            nrk += m;
        }
        if (why != GWI_WHY_NONE && !contact) {
            /* stiff damping (at the stop or not): redo the step with
             * substeps that resolve its time constant */
            const gw_real hs = h / (gw_real)m;
            gw_real tq[2 * GWI_SUB_CHUNK + 1];
            size_t j;
            memcpy(yn, s->y, ny * sizeof(gw_real));
            memcpy(lo, s->wlo, sizeof lo);
            for (j = 0; j < m; ++j) {
                const size_t q = 2 * (j % GWI_SUB_CHUNK);
                gw_real ys[GWI_NY_MAX];
                if (q == 0) moments_sub(s, t, hs, j, m - j < GWI_SUB_CHUNK ? m - j : GWI_SUB_CHUNK, tq);
                (void)rk4(s, yn, hs, tq[q], tq[q + 1], tq[q + 2], ys);
                acc_run(yn + Y_EN, lo, ys + Y_EN, GWI_NWA(s));
                for (i = Y_EN; i < Y_X; ++i) ys[i] = yn[i];
                memcpy(yn, ys, ny * sizeof(gw_real));
            }
            sub = 1;
        }
        const gw_real bad = nonfinite_sum(s, yn);
        if (bad != GWI_R(0.0) || !GWI_FINITE(bad)) {
            s->stopped = 1; /* keep the last finite state */
            return GW_ENONFINITE;
        }
        if (sub) {
            /* yn holds the integrals themselves, lo their compensations */
            memcpy(s->y, yn, ny * sizeof(gw_real));
            memcpy(s->wlo, lo, sizeof lo);
        } else {
            /* yn holds the integrals' increments */
            memcpy(s->y, yn, Y_EN * sizeof(gw_real));
            acc_run(s->y + Y_EN, s->wlo, yn + Y_EN, GWI_NWA(s));
            memcpy(s->y + Y_X, yn + Y_X, (ny - Y_X) * sizeof(gw_real));
        }
        s->step_count++;
        wave_advance(s);
        if (why != GWI_WHY_NONE) gwi_stats_step(&s->stats, m, why, nrk, nrhs);
    }
    return GW_OK;
}
