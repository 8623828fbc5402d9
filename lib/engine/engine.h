/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The stepping engine shared by the pitch-only simulator (lib/sim) and the
 * six-DOF body (lib/body) (internal, runtime tier: libm only, no heap).
 *
 * What both simulators step with lives here once: the substep policy
 * (stiff PTO damping, stiff quadratic drag, end-stop approach, saturation
 * kinks) and its constants, the end-stop contact law, the loss model
 * (bearing friction, generator and motor efficiencies), the NaN guard,
 * the wave phasor rotation and the integrator statistics. A model (the
 * closed-form pitch model, the general six-DOF body) supplies its
 * right-hand side, its state layout and its energy terms, and calls these.
 *
 * Everything numeric is static inline with the exact operation order the
 * simulators had, so that both give the same bits as before the engine.
 */
#ifndef GW_ENGINE_H
#define GW_ENGINE_H

#include <math.h>
#include <stdint.h>

#include "common/gw_internal.h"
#include <gyrowec/pto.h>
#include "pto/pto_internal.h"
#include <gyrowec/sim.h>

/* Forced inlining of the right-hand side into the RK4 stages is what makes
 * a step fast on a host; firmware built for size (-Os defines
 * __OPTIMIZE_SIZE__) keeps one copy instead (docs/embedding.md). */
#if defined(__GNUC__) && !defined(__OPTIMIZE_SIZE__)
#  define GWI_INLINE static inline __attribute__((always_inline))
#else
#  define GWI_INLINE static inline
#endif
/* A helper with several call sites: inlined (GWI_INLINE) in a speed build,
 * one out-of-line copy in a size build (gcc -Os would inline it into each). */
#if defined(__GNUC__) && defined(__OPTIMIZE_SIZE__)
#  define GWI_INLINE_SPEED static __attribute__((noinline))
#else
#  define GWI_INLINE_SPEED GWI_INLINE
#endif

/* ---- substep policy (docs/physics.md sections 2, 4 and 10) ------------- */

/* End-stop defaults: contact frequency sqrt(k / I_eps) = GWI_STOP_W [rad/s]
 * and Hunt-Crossley damping factor. Steps during which a gimbal is at or
 * near its stop are integrated with substeps so that (contact frequency) x
 * (substep) <= GWI_STOP_WH. */
#define GWI_STOP_W GWI_R(100.0)
#define GWI_STOP_BETA GWI_R(0.3)
#define GWI_STOP_WH GWI_R(0.03)
/* Most substeps of one step (any rule). */
#define GWI_STOP_MAXSUB 256
/* Largest c(eps) h / I_eps of one RK4 (sub)step: the gimbal's damping
 * eigenvalue times the step (RK4's stability limit is 2.78); the same bound
 * for the quadratic drag's 2 b_q |v| h / (M + A_inf). */
#define GWI_DAMP_H GWI_R(0.5)
/* Substeps of a step in which a PTO saturation switches on or off. */
#define GWI_SAT_SUB 8
/* The wave phasors are advanced by exact rotation each step and recomputed
 * with libm every GWI_WAVE_RESYNC steps (rounding drift < 1e-14). */
#define GWI_WAVE_RESYNC 256u

/* What a step needs: one plain RK4, or substeps that resolve a contact, a
 * kink or stiff damping (the values are the simulators' historical ones). */
typedef enum gwi_step_kind {
    GWI_STEP_SMOOTH = 0,      /* one RK4 step was enough */
    GWI_STEP_NEAR_STOP,       /* some stage was at or near an end stop */
    GWI_STEP_SAT_SWITCH,      /* a PTO saturation switched between stages (a kink) */
    GWI_STEP_STIFF_AT_STOP,   /* stiff damping and near a stop: the contact's substeps */
    GWI_STEP_STIFF_DAMPING    /* stiff damping or drag: the damping's substeps */
} gwi_step_kind;

/* n = ceil(lam) for lam > 1, clamped to [1, GWI_STOP_MAXSUB] (NaN: 1).
 * Inline; a size build (__OPTIMIZE_SIZE__) calls one out-of-line copy
 * (engine.c) from every substep rule (the same operations: the same bits). */
#ifdef __OPTIMIZE_SIZE__
size_t gwi_ceil_sub(gw_real lam);
#else
#  define gwi_ceil_sub gwi_ceil_sub_inl
#endif
static inline size_t gwi_ceil_sub_inl(gw_real lam)
{
    size_t n;
    if (!(lam > GWI_R(1.0))) return 1;
    if (!(lam < (gw_real)GWI_STOP_MAXSUB)) return GWI_STOP_MAXSUB;
    n = (size_t)lam;
    if ((gw_real)n < lam) n++;
    return n;
}

/* Substeps that resolve an end-stop contact whose squared frequency is
 * ws2 = k / I_eps (> 0, finite or +INFINITY): w_s (dt / nsub) <= GWI_STOP_WH,
 * nsub = ceil(w_s dt / GWI_STOP_WH) in [1, GWI_STOP_MAXSUB] (w_s dt is never
 * NaN here, so gwi_ceil_sub's NaN rule does not apply). */
static inline size_t gwi_stop_substeps(gw_real ws2, gw_real dt)
{
    return gwi_ceil_sub(gwi_sqrt(ws2) * dt / GWI_STOP_WH);
}

/* Substeps one gimbal's PTO damping needs: c(eps) h / I_eps <= GWI_DAMP_H
 * with eps bounded by |eps| + h |eps'| (limiting damping included). */
GWI_INLINE size_t gwi_damping_substeps(const gw_pto_law *l, gw_real e, gw_real ed, gw_real h,
                                       gw_real inv_ie)
{
    const gw_real c = gwi_pto_law_damping(l, gwi_fabs(e) + h * gwi_fabs(ed));
    return gwi_ceil_sub(c * h * inv_ie / GWI_DAMP_H);
}

/* Substeps a quadratic drag b_q |v| v on a DOF of mass m = 1 / inv_m needs:
 * its linearised rate 2 b_q |v| / m times the substep <= GWI_DAMP_H
 * (physics.md section 10). 1 without drag. */
GWI_INLINE size_t gwi_drag_substeps(gw_real bq, gw_real v, gw_real h, gw_real inv_m)
{
    if (!(bq > GWI_R(0.0))) return 1;
    return gwi_ceil_sub(GWI_R(2.0) * bq * gwi_fabs(v) * h * inv_m / GWI_DAMP_H);
}

/* ---- stage trigonometry ---------------------------------------------------- */

/* sin and cos of e = e0 + d from those of e0 (s0, c0): angle addition with
 * Taylor polynomials of d to d^11 / d^12 (constant coefficients: no
 * division; truncation < 1e-16 for |d| <= 0.3); libm otherwise. One libm
 * pair per gimbal and step instead of four. */
GWI_INLINE void gwi_sincos_near(gw_real s0, gw_real c0, gw_real e, gw_real d, gw_real *sn, gw_real *cs)
{
#ifdef GW_USE_FLOAT
    /* float: to d^7 / d^8 (truncation |d|^9 / 9! < 6e-11 and |d|^10 / 10! < 2e-12
     * for |d| <= 0.3, far below float's 6e-8): four terms fewer */
    if (gwi_fabs(d) <= GWI_R(0.3)) {
        const gw_real d2 = d * d;
        const gw_real sd =
            d * (GWI_R(1.0) + d2 * (GWI_R(-1.0) / GWI_R(6.0) +
                                   d2 * (GWI_R(1.0) / GWI_R(120.0) + d2 * (GWI_R(-1.0) / GWI_R(5040.0)))));
        const gw_real cd =
            GWI_R(1.0) +
            d2 * (GWI_R(-0.5) +
                  d2 * (GWI_R(1.0) / GWI_R(24.0) + d2 * (GWI_R(-1.0) / GWI_R(720.0) + d2 * (GWI_R(1.0) / GWI_R(40320.0)))));
        *sn = s0 * cd + c0 * sd;
        *cs = c0 * cd - s0 * sd;
        return;
    }
    *sn = gwi_sin(e);
    *cs = gwi_cos(e);
#else
    if (gwi_fabs(d) <= GWI_R(0.3)) {
        const gw_real d2 = d * d;
        const gw_real sd =
            d * (GWI_R(1.0) +
                 d2 * (GWI_R(-1.0) / GWI_R(6.0) +
                       d2 * (GWI_R(1.0) / GWI_R(120.0) +
                             d2 * (GWI_R(-1.0) / GWI_R(5040.0) +
                                   d2 * (GWI_R(1.0) / GWI_R(362880.0) + d2 * (GWI_R(-1.0) / GWI_R(39916800.0)))))));
        const gw_real cd =
            GWI_R(1.0) +
            d2 * (GWI_R(-0.5) +
                  d2 * (GWI_R(1.0) / GWI_R(24.0) +
                        d2 * (GWI_R(-1.0) / GWI_R(720.0) +
                              d2 * (GWI_R(1.0) / GWI_R(40320.0) +
                                    d2 * (GWI_R(-1.0) / GWI_R(3628800.0) + d2 * (GWI_R(1.0) / GWI_R(479001600.0)))))));
        *sn = s0 * cd + c0 * sd;
        *cs = c0 * cd - s0 * sd;
    } else {
        *sn = gwi_sin(e);
        *cs = gwi_cos(e);
    }
#endif
}

/* ---- end stop, losses --------------------------------------------------- */

/* Hunt-Crossley stop beyond |e| = limit: torque *ts on the precession axis
 * and dissipated power *diss; no-op (outputs untouched) out of contact. */
GWI_INLINE void gwi_endstop(gw_real e, gw_real ed, gw_real limit, gw_real k, gw_real beta,
                            gw_real *ts, gw_real *diss)
{
    const gw_real pen = gwi_fabs(e) - limit;
    if (pen > GWI_R(0.0)) {
        gw_real sg = e > GWI_R(0.0) ? GWI_R(1.0) : GWI_R(-1.0);
        gw_real vout = sg * ed;
        gw_real f = k * pen * (GWI_R(1.0) + beta * vout);
        if (f < GWI_R(0.0)) f = GWI_R(0.0);
        *ts = -sg * f;
        *diss = f * vout - k * pen * vout;
    }
}

/* ---- the end-stop contact integrator (engine_contact.c) ------------------ */

/* The stop law a right-hand side applies to a unit (gwi_endstop_mode):
 * AUTO the law as it is (gwi_endstop), OFF no stop torque, CLAMP the law
 * where its no-pull clamp holds (p > 0, 1 + beta v_out <= 0: zero torque,
 * the spring's energy dissipated, continued for any p), POS / NEG the
 * law continued smoothly on the + / - side: k p (1 + beta v_out) for any
 * sign of p and of 1 + beta v_out (the contact integrator locates where
 * either changes sign: there the law's kinks are). */
enum { GWI_STOP_AUTO = 0, GWI_STOP_OFF = 1, GWI_STOP_POS = 2, GWI_STOP_NEG = 3, GWI_STOP_CLAMP = 4 };

/* Order-6 pieces per step in contact, events located per step (after
 * them the rest of the step takes the law as it is in the stop's uniform
 * RK4 substeps), samples of the event search per piece, the smallest piece
 * fraction cut, most units. */
#ifndef GWI_CONTACT_PIECES
#  define GWI_CONTACT_PIECES 3
#endif
#define GWI_CONTACT_EVENTS 3
/* Saturation switches located per step (beyond them: the uniform rest) */
#define GWI_CONTACT_SAT_EVENTS 4
#define GWI_CONTACT_SAMPLES 8
/* The contact's rate times an order-6 piece (docs/physics.md section 4). */
#ifndef GWI_CONTACT_WH
#  define GWI_CONTACT_WH GWI_R(0.35)
#endif
/* Most order-6 pieces of a step: as many right-hand sides as the stop's
 * uniform RK4 substeps would take (nuni of them). */
#define GWI_CONTACT_MAXP(nuni) ((nuni) * 4u / 7u > GWI_CONTACT_PIECES ? (nuni) * 4u / 7u : GWI_CONTACT_PIECES)
#define GWI_CONTACT_EPS GWI_R(1e-6)
#define GWI_CONTACT_UNITS 4
/* Work vectors of the integrated vector's length a contact step needs. */
#define GWI_CONTACT_VECS 10

/* dy = f(t + tau, y) for the step starting at t, with unit u's stop law
 * mode[u] (GWI_STOP_*). */
typedef void (*gwi_contact_rhs)(void *ctx, gw_real tau, const gw_real *y, gw_real *dy, const unsigned char *mode);

/* A model for the contact integrator: its right-hand side, the length n
 * of the integrated vector (the state and the energy integrals stepped,
 * as increments from 0), nu units whose precession is y[oe + se u] (its
 * rate the entry after) and their limits. The energy integrals are the
 * entries [wa, wb), which no right-hand side reads: the stages do not form
 * them (a piece's final combination does); of them [ww, wb) are not
 * stepped at all (never formed, out's are left as they are; their
 * derivatives need not be written). wa <= ww <= wb <= n. */
typedef struct gwi_contact {
    gwi_contact_rhs rhs;
    void *ctx;
    size_t n, nu, oe, se;
    size_t nuni; /* the stop's uniform substeps per step (after the events) */
    size_t maxp; /* most order-6 pieces per step (GWI_CONTACT_MAXP) */
    /* per unit: limit, Hunt-Crossley beta, contact frequency sqrt(k / I_eps) */
    gw_real limit[GWI_CONTACT_UNITS], beta[GWI_CONTACT_UNITS], rate[GWI_CONTACT_UNITS];
    size_t wa, ww, wb; /* the energy integrals: stepped [wa, ww), not stepped [ww, wb) */
    /* per unit: its PTO law when a rating can clip it (whether one clips
     * it is then part of the unit's class: a switch is a located event),
     * NULL otherwise */
    const gw_pto_law *law[GWI_CONTACT_UNITS];
} gwi_contact;

/* The law of a unit for gwi_contact.law: l if a rating is finite, else NULL. */
GWI_INLINE const gw_pto_law *gwi_contact_law(const gw_pto_law *l)
{
    return l->torque_max < (gw_real)INFINITY || l->power_max < (gw_real)INFINITY ? l : NULL;
}

/* What a contact step did: right-hand sides evaluated, pieces, events. */
typedef struct gwi_contact_count {
    size_t rhs, pieces, events;
} gwi_contact_count;

/* One step of size h from y0 into out (n entries each; out's [ww, wb)
 * are not written), with GWI_CONTACT_VECS n reals of work space ws; y0
 * and out may be ws + GWI_CONTACT_IO n (no copy), or lie outside ws. */
#define GWI_CONTACT_IO 8
void gwi_contact_step(const gwi_contact *c, gw_real h, const gw_real *y0, gw_real *out, gw_real *ws,
                      gwi_contact_count *cnt);

/* gwi_endstop with the contact integrator's law mode (GWI_STOP_*). */
GWI_INLINE void gwi_endstop_mode(gw_real e, gw_real ed, gw_real limit, gw_real k, gw_real beta,
                                 unsigned mode, gw_real *ts, gw_real *diss)
{
    gw_real sg, pen, vout, f;
    if (mode == GWI_STOP_AUTO) {
        gwi_endstop(e, ed, limit, k, beta, ts, diss);
        return;
    }
    if (mode == GWI_STOP_OFF) return;
    if (mode == GWI_STOP_CLAMP) {
        /* held by the no-pull clamp: no torque, the spring's energy
         * dissipated (continued for any sign of p) */
        sg = e > GWI_R(0.0) ? GWI_R(1.0) : GWI_R(-1.0);
        *diss = -k * (sg * e - limit) * (sg * ed);
        return;
    }
    sg = mode == GWI_STOP_POS ? GWI_R(1.0) : GWI_R(-1.0);
    pen = sg * e - limit;
    vout = sg * ed;
    f = k * pen * (GWI_R(1.0) + beta * vout);
    *ts = -sg * f;
    *diss = f * vout - k * pen * vout;
}

/* The loss model of one gyro unit (gw_sim_loss_params, validated). */
typedef struct gwi_loss {
    gw_real eta_g, eta_m, inv_eta_g, inv_eta_m, fric_b, fric_c, fric_w;
    int has_fric, pad_;
} gwi_loss;

/* Lossless defaults. */
static inline void gwi_loss_default(gwi_loss *l)
{
    l->eta_g = l->eta_m = l->inv_eta_g = l->inv_eta_m = GWI_R(1.0);
    l->fric_b = l->fric_c = GWI_R(0.0);
    l->fric_w = GWI_R(1.0);
    l->has_fric = 0;
    l->pad_ = 0;
}

/* Copy of the caller's set over the defaults, validated (gw_sim_loss_params_check). */
gw_status gwi_loss_params_in(gw_sim_loss_params *dst, const gw_sim_loss_params *src);
/* The same, naming a refused field in why (may be NULL; gw_reason, common.h). */
gw_status gwi_loss_params_in_why(gw_sim_loss_params *dst, const gw_sim_loss_params *src, gw_reason *why);

/* The model's constants of a validated set. */
void gwi_loss_set(gwi_loss *l, const gw_sim_loss_params *p);

/* Bearing friction torque on the flywheel at relative spin rate w. */
GWI_INLINE gw_real gwi_friction(const gwi_loss *l, gw_real w)
{
    return -(l->fric_b * w + l->fric_c * w / gwi_sqrt(w * w + l->fric_w * l->fric_w));
}

/* Electrical powers: generator output *pel of the PTO's shaft power pp
 * (eta P while generating, P / eta while supplying power) and spin-motor
 * input *mel of its mechanical power pm; branch-free (the signs alternate
 * every half wave: branches would mispredict). */
GWI_INLINE void gwi_electrical(const gwi_loss *l, gw_real pp, gw_real pm, gw_real *pel, gw_real *mel)
{
    gw_real ppos = pp > GWI_R(0.0) ? pp : GWI_R(0.0);
    gw_real mpos = pm > GWI_R(0.0) ? pm : GWI_R(0.0);
    *pel = l->eta_g * ppos + l->inv_eta_g * (pp - ppos);
    *mel = l->inv_eta_m * mpos + l->eta_m * (pm - mpos);
}

/* ---- NaN guard ----------------------------------------------------------- */

/* 1 if some y[i], i < n, is not finite (one sum of y[i] * 0: 0 iff all finite). */
GWI_INLINE int gwi_nonfinite(const gw_real *y, size_t n)
{
    gw_real bad = GWI_R(0.0);
    size_t i;
    for (i = 0; i < n; ++i) bad += y[i] * GWI_R(0.0);
    return bad != GWI_R(0.0) || !GWI_FINITE(bad);
}

/* ---- wave phasors ------------------------------------------------------- */

/* Rotate the phasor (c, s) by the angle whose cosine and sine are rc, rs. */
GWI_INLINE void gwi_rotate(gw_real *c, gw_real *s, gw_real rc, gw_real rs)
{
    const gw_real c0 = *c, s0 = *s;
    *c = c0 * rc - s0 * rs;
    *s = s0 * rc + c0 * rs;
}

/* ---- long runs in float (docs/embedding.md "Long runs in float") ---------- */

/* The float build keeps its energy integrals as compensated (Kahan) sums and
 * forms the wave phase of step k from k exactly (below); the double build
 * keeps its historical plain sums and omega (k dt) + phase, bit for bit.
 * Define GWI_LONG_RUN to 0 or 1 to override. */
#ifndef GWI_LONG_RUN
#  ifdef GW_USE_FLOAT
#    define GWI_LONG_RUN 1
#  else
#    define GWI_LONG_RUN 0
#  endif
#endif

/* *sum += x, with the rounding error of the sum carried in *comp (Kahan's
 * compensated summation: the error of a sum of N increments stays at a few
 * ulp of the sum instead of growing as N ulp; an increment smaller than
 * the sum's ulp is not lost). Plain *sum += x when GWI_LONG_RUN is 0. */
GWI_INLINE void gwi_acc_add(gw_real *sum, gw_real *comp, gw_real x)
{
#if GWI_LONG_RUN
    const gw_real y = x - *comp;
    const gw_real t = *sum + y;
    *comp = (t - *sum) - y;
    *sum = t;
#else
    (void)comp;
    *sum += x;
#endif
}

#if GWI_LONG_RUN
/* x / (2 pi) as a 64-bit two's-complement binary fraction of a turn
 * (2^64 = one turn), exact to 2^-62 of a turn for |x| < 2^24: x = m 2^e with
 * a 24-bit integer m times a 128-bit 2^128 / (2 pi), integer arithmetic. */
static inline uint64_t gwi_turns(float x)
{
    static const uint32_t k[4] = {0x7d4d3770u, 0x7f09d5f4u, 0x9391054au, 0x28be60dbu};
    uint32_t p[7] = {0, 0, 0, 0, 0, 0, 0}, m, lo, hi;
    uint64_t c = 0;
    int ex = 0, sh, q, b, i;
    const float f = frexpf(x, &ex);
    const int neg = f < 0.0f;
    m = (uint32_t)ldexpf(neg ? -f : f, 24); /* |x| = m 2^(ex - 24), m < 2^24 */
    if (m == 0) return 0;
    for (i = 0; i < 4; ++i) {
        c += (uint64_t)m * k[i];
        p[i] = (uint32_t)c;
        c >>= 32;
    }
    p[4] = (uint32_t)c;
    /* x 2^64 / (2 pi) = m K 2^(ex - 24 - 64): bits sh .. sh + 63 of m K */
    sh = 88 - ex;
    if (sh >= 160) return 0;
    if (sh < 0) return 0; /* |x| >= 2^88: no phase information left */
    q = sh / 32; /* <= 4 */
    b = sh % 32;
    /* the two 32-bit words of bits sh .. sh + 63 (p[5], p[6] are 0) */
    lo = p[q] >> b;
    hi = p[q + 1] >> b;
    if (b) {
        lo |= p[q + 1] << (32 - b);
        hi |= p[q + 2] << (32 - b);
    }
    c = (uint64_t)hi << 32 | lo;
    return neg ? (uint64_t)0 - c : c;
}
#endif

/* A step count as a real: (gw_real)k, without the soft-float helper a
 * 64-bit conversion to float needs on a 32-bit FPU (two hardware
 * conversions; exact below 2^24 steps, one more rounding above). */
GWI_INLINE gw_real gwi_count_real(uint64_t k)
{
#ifdef GW_USE_FLOAT
    return (float)(uint32_t)(k >> 32) * 4294967296.0f + (float)(uint32_t)k;
#else
    return (gw_real)k;
#endif
}

/* The wave phase omega k dt + phase of step k, in [-pi, pi) + phase in the
 * float build: omega dt = hi + lo exactly (fmaf), each turned into a 64-bit
 * fraction of a turn, times k modulo one turn in integer arithmetic, so the
 * phase of step 2^32 is as good as that of step 1 (2e-7 rad); no drift, no
 * state. The double build: omega (k dt) + phase (its historical form). */
static inline gw_real gwi_wave_phase(gw_real omega, gw_real dt, gw_real phase, uint64_t k)
{
#if GWI_LONG_RUN
    const float hi = omega * dt, lo = fmaf(omega, dt, -hi);
    const uint64_t t = k * (gwi_turns(hi) + gwi_turns(lo));
    /* the top 32 bits as a signed fraction of a turn: [-1/2, 1/2) */
    return (float)(int32_t)(uint32_t)(t >> 32) * (6.28318530717958647692f / 4294967296.0f) + phase;
#else
    return omega * ((gw_real)k * dt) + phase;
#endif
}

/* ---- PTO law sources (the controller glue) --------------------------------- */

/* What a law source sees at the start of each step, in both simulators:
 * time, the gimbal's precession and rate, and the hull angular velocity on
 * the gimbal's q axis (the pitch rate for the pitch model or an identity
 * mount). */
typedef struct gwi_law_sample {
    gw_real t, pitch_rate, precession, precession_rate;
    int restart; /* 1 on the first step after a reset */
    gw_real dt;  /* the step [s] (exact; t = k dt rounded loses it in float on long runs) */
} gwi_law_sample;

/* A law source (lib/control/control_glue.c): sets *law to the law for the
 * step about to be taken (the pointed law stays unchanged until the next
 * call); a status other than GW_OK stops the step with that status. */
typedef gw_status (*gwi_law_fn)(void *user, const gwi_law_sample *x, const gw_pto_law **law);

/* ---- statistics ----------------------------------------------------------- */

/* Why a step was substepped (the rule that set its substep count). */
enum { GWI_WHY_NONE = 0, GWI_WHY_DAMPING, GWI_WHY_STOP, GWI_WHY_SATURATION };

/* Only the substepped steps are recorded (a plain step costs nothing
 * here): steps, substeps and rk4 count those steps, their substeps and
 * their RK4 (sub)steps; gwi_stats_out adds the plain ones from the
 * simulator's step count (each: one substep, one RK4 step). */
typedef struct gwi_stats {
    uint64_t steps, substeps, max_sub;
    uint64_t damping, stop, saturation; /* in GWI_WHY_* order (gwi_stats_step) */
    uint64_t rk4;
    uint64_t rhs, max_rhs; /* right-hand sides of those steps, most in one step */
} gwi_stats;
_Static_assert(GWI_WHY_STOP == GWI_WHY_DAMPING + 1 && GWI_WHY_SATURATION == GWI_WHY_DAMPING + 2 &&
                   offsetof(gwi_stats, stop) == offsetof(gwi_stats, damping) + sizeof(uint64_t) &&
                   offsetof(gwi_stats, saturation) == offsetof(gwi_stats, damping) + 2 * sizeof(uint64_t),
               "gwi_stats_step indexes the reason counters");

/* Count one accepted substepped step (why != GWI_WHY_NONE) of m substeps,
 * with rk4 RK (sub)steps executed (a discarded trial step included) and
 * nrhs right-hand sides evaluated. */
GWI_INLINE void gwi_stats_step(gwi_stats *st, size_t m, int why, size_t rk4, size_t nrhs)
{
    st->steps++;
    st->substeps += m;
    if (m > st->max_sub) st->max_sub = m;
    (&st->damping)[why - GWI_WHY_DAMPING]++; /* damping, stop or saturation */
    st->rk4 += rk4;
    st->rhs += nrhs;
    if (nrhs > st->max_rhs) st->max_rhs = nrhs;
}

/* The substep count and reason of a step whose kind is ev (stop substeps
 * nsub, damping substeps mdamp); m = 1 and GWI_WHY_NONE for a plain step.
 * A GWI_STEP_NEAR_STOP step never comes here: both simulators hand it to
 * the contact integrator (gwi_contact_step). */
GWI_INLINE size_t gwi_step_substeps(gwi_step_kind ev, size_t nsub, size_t mdamp, int *why)
{
    if (ev == GWI_STEP_STIFF_AT_STOP) {
        *why = GWI_WHY_STOP;
        return nsub;
    }
    if (ev == GWI_STEP_SAT_SWITCH) {
        *why = GWI_WHY_SATURATION;
        return GWI_SAT_SUB;
    }
    if (ev == GWI_STEP_STIFF_DAMPING) {
        *why = GWI_WHY_DAMPING;
        return mdamp;
    }
    *why = GWI_WHY_NONE;
    return 1;
}

/* The public record of st after nsteps accepted steps since the last
 * reset (struct_size rules: only what fits is written). */
gw_status gwi_stats_out(const gwi_stats *st, uint64_t nsteps, gw_step_stats *out);

#endif /* GW_ENGINE_H */
