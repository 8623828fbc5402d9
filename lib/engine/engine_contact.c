/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The engine's end-stop contact integrator (docs/physics.md section 4),
 * shared by gw_sim_step and gw_body_sim_step: a step during which a gimbal
 * is at or reaches its end stop is cut where a gimbal's class changes (out
 * of contact, in contact, held by the no-pull clamp: the law is smooth
 * within a class; a PTO rating that starts or stops clipping the law is a
 * class change too) into pieces on which the right-hand side is smooth; out
 * of contact the pieces are classical RK4 steps of at most half a step, in
 * contact the law is continued smoothly across the class boundaries and
 * the contact is stepped with Butcher's seven-stage order-6 Runge-Kutta
 * method, at least GWI_CONTACT_PIECES pieces per step and more for a
 * stiffer or overdamped contact. The model supplies its right-hand side
 * through gwi_contact.rhs (a function pointer: this path runs only at the
 * stop, the plain step keeps its inlined RK4).
 */
#include <string.h>

#include "engine/engine.h"

/* Butcher's seven-stage order-6 method (J. C. Butcher, J. Austral. Math.
 * Soc. 4 (1964) 179-194; Hairer, Norsett, Wanner, Solving ODE I, II.5):
 * nodes, the lower triangle of a (row by row) and the weights. */
static const gw_real B6_C[7] = {GWI_R(0.0),       GWI_R(1.0) / GWI_R(3.0), GWI_R(2.0) / GWI_R(3.0),
                                GWI_R(1.0) / GWI_R(3.0), GWI_R(0.5),       GWI_R(0.5), GWI_R(1.0)};
static const gw_real B6_A[21] = {
    GWI_R(1.0) / GWI_R(3.0),
    GWI_R(0.0),           GWI_R(2.0) / GWI_R(3.0),
    GWI_R(1.0) / GWI_R(12.0), GWI_R(1.0) / GWI_R(3.0), GWI_R(-1.0) / GWI_R(12.0),
    GWI_R(-1.0) / GWI_R(16.0), GWI_R(9.0) / GWI_R(8.0), GWI_R(-3.0) / GWI_R(16.0), GWI_R(-3.0) / GWI_R(8.0),
    GWI_R(0.0),           GWI_R(9.0) / GWI_R(8.0), GWI_R(-3.0) / GWI_R(8.0), GWI_R(-3.0) / GWI_R(4.0), GWI_R(0.5),
    GWI_R(9.0) / GWI_R(44.0), GWI_R(-9.0) / GWI_R(11.0), GWI_R(63.0) / GWI_R(44.0), GWI_R(18.0) / GWI_R(11.0),
    GWI_R(0.0),           GWI_R(-16.0) / GWI_R(11.0)};
static const gw_real B6_B[7] = {GWI_R(11.0) / GWI_R(120.0), GWI_R(0.0), GWI_R(27.0) / GWI_R(40.0),
                                GWI_R(27.0) / GWI_R(40.0),  GWI_R(-4.0) / GWI_R(15.0),
                                GWI_R(-4.0) / GWI_R(15.0),  GWI_R(11.0) / GWI_R(120.0)};

/* The stages form only the entries a right-hand side reads, the runs
 * [0, r1) and [r2, n) (the energy integrals [wa, wb) excluded); a piece's
 * final combination forms the state and the stepped integrals, [0, s1)
 * and [r2, n) (the integrals not stepped, [ww, wb), excluded). Each entry
 * is formed by the same expression as when all were: the same bits.
 * Without integrals the first run is all of [0, n). */
typedef struct seg_runs {
    size_t r1, s1, r2;
} seg_runs;

static seg_runs runs_of(const gwi_contact *c)
{
    seg_runs r;
    r.r1 = c->wa < c->wb ? c->wa : c->n;
    r.s1 = c->wa < c->wb ? c->ww : c->n;
    r.r2 = c->wa < c->wb ? c->wb : c->n;
    return r;
}
#ifdef __OPTIMIZE_SIZE__
/* one loop that jumps the gap (the statement once: flash) */
#  define SEG_RUNS(i, e1, stmt) \
      for (i = (e1) > 0 ? 0 : sr.r2; i < n; i = i + 1 == (e1) ? sr.r2 : i + 1) stmt
#else
/* two loops (no test per entry) */
#  define SEG_RUNS(i, e1, stmt)               \
      do {                                    \
          for (i = 0; i < (e1); ++i) stmt;    \
          for (i = sr.r2; i < n; ++i) stmt;   \
      } while (0)
#endif
#define SEG_READ(i, stmt) SEG_RUNS(i, sr.r1, stmt)
#define SEG_STEP(i, stmt) SEG_RUNS(i, sr.s1, stmt)

/* One Butcher order-6 step (order6) or classical RK4 step of size hp
 * from y (at tau) into out; k: 7 n (RK4: 4 n, kept for the dense output),
 * yt: n. A size build (-Os) forms either method's stages by one loop over
 * its tableau (RK4's as one: the same bits, below); otherwise the stages
 * are written out with their non-zero coefficients only. The two give the
 * same bits for finite stages: a zero term adds an exact zero, the sums
 * run in the same order, and the weights are grouped alike. */
#ifdef __OPTIMIZE_SIZE__
/* RK4's tableau for the loop: its stage y + a k_{j-1} (a = hp/2, hp/2,
 * hp) is formed as y + hp (0 + 0 k_0 + ... + c k_{j-1}) with c = 1/2, 1/2,
 * 1: the zero terms add exact zeros and the halving is exact (for a
 * normal c k), so the same bits. */
static const gw_real RK4_C[4] = {GWI_R(0.0), GWI_R(0.5), GWI_R(0.5), GWI_R(1.0)};
static const gw_real RK4_A[6] = {GWI_R(0.5), GWI_R(0.0), GWI_R(0.5), GWI_R(0.0), GWI_R(0.0), GWI_R(1.0)};
static void rk_step(const gwi_contact *c, gw_real tau, gw_real hp, const gw_real *y, gw_real *out,
                    gw_real *k, gw_real *yt, const unsigned char *mode, int order6)
{
    const size_t n = c->n, ns = order6 ? 7 : 4;
    const gw_real *A = order6 ? B6_A : RK4_A, *C = order6 ? B6_C : RK4_C;
    const seg_runs sr = runs_of(c);
    size_t st, j, i, a = 0;
    c->rhs(c->ctx, tau, y, k, mode);
    for (st = 1; st < ns; ++st) {
        SEG_READ(i, {
            gw_real acc = GWI_R(0.0);
            for (j = 0; j < st; ++j) acc += A[a + j] * k[j * n + i];
            yt[i] = y[i] + hp * acc;
        });
        a += st;
        c->rhs(c->ctx, tau + C[st] * hp, yt, k + st * n, mode);
    }
    /* the final combination, one loop for both: order 6 with the weights
     * grouped as the written-out form groups them (b2 = 0, b3 = b4, b5 =
     * b6, b1 = b7), so that both builds give the same bits; RK4's */
    {
        const gw_real sc = order6 ? hp : hp / GWI_R(6.0);
        SEG_STEP(i, {
            const gw_real *ki = k + i;
            const gw_real d = order6 ? B6_B[0] * (ki[0] + ki[6 * n]) + B6_B[2] * (ki[2 * n] + ki[3 * n]) +
                                           B6_B[4] * (ki[4 * n] + ki[5 * n])
                                     : ki[0] + GWI_R(2.0) * (ki[n] + ki[2 * n]) + ki[3 * n];
            out[i] = y[i] + sc * d;
        });
    }
}
#  define b6_step(c, tau, hp, y, out, k, yt, mode) rk_step(c, tau, hp, y, out, k, yt, mode, 1)
#  define rk4_step(c, tau, hp, y, out, k, yt, mode) rk_step(c, tau, hp, y, out, k, yt, mode, 0)
#else
static void b6_step(const gwi_contact *c, gw_real tau, gw_real hp, const gw_real *y, gw_real *out,
                    gw_real *k, gw_real *yt, const unsigned char *mode)
{
    const size_t n = c->n;
    const seg_runs sr = runs_of(c);
    const gw_real *k1 = k, *k2 = k + n, *k3 = k + 2 * n, *k4 = k + 3 * n, *k5 = k + 4 * n, *k6 = k + 5 * n,
                  *k7 = k + 6 * n;
    const gw_real *A = B6_A;
    size_t i;
    c->rhs(c->ctx, tau, y, k, mode);
    SEG_READ(i, yt[i] = y[i] + hp * (A[0] * k1[i]));
    c->rhs(c->ctx, tau + B6_C[1] * hp, yt, k + n, mode);
    SEG_READ(i, yt[i] = y[i] + hp * (A[2] * k2[i]));
    c->rhs(c->ctx, tau + B6_C[2] * hp, yt, k + 2 * n, mode);
    SEG_READ(i, yt[i] = y[i] + hp * (A[3] * k1[i] + A[4] * k2[i] + A[5] * k3[i]));
    c->rhs(c->ctx, tau + B6_C[3] * hp, yt, k + 3 * n, mode);
    SEG_READ(i,
             yt[i] = y[i] + hp * (A[6] * k1[i] + A[7] * k2[i] + A[8] * k3[i] + A[9] * k4[i]));
    c->rhs(c->ctx, tau + B6_C[4] * hp, yt, k + 4 * n, mode);
    SEG_READ(i,
             yt[i] = y[i] + hp * (A[11] * k2[i] + A[12] * k3[i] + A[13] * k4[i] + A[14] * k5[i]));
    c->rhs(c->ctx, tau + B6_C[5] * hp, yt, k + 5 * n, mode);
    SEG_READ(i, yt[i] = y[i] + hp * (A[15] * k1[i] + A[16] * k2[i] + A[17] * k3[i] + A[18] * k4[i] +
                                     A[20] * k6[i]));
    c->rhs(c->ctx, tau + B6_C[6] * hp, yt, k + 6 * n, mode);
    /* b2 = 0, b3 = b4, b5 = b6, b1 = b7 */
    SEG_STEP(i, out[i] = y[i] + hp * (B6_B[0] * (k1[i] + k7[i]) + B6_B[2] * (k3[i] + k4[i]) +
                                      B6_B[4] * (k5[i] + k6[i])));
}

/* One classical RK4 step of size hp from y (at tau) into out, keeping the
 * stages in k (4 n) for the dense output; yt: n. */
static void rk4_step(const gwi_contact *c, gw_real tau, gw_real hp, const gw_real *y, gw_real *out,
                     gw_real *k, gw_real *yt, const unsigned char *mode)
{
    const size_t n = c->n;
    const seg_runs sr = runs_of(c);
    const gw_real hh = GWI_R(0.5) * hp, h6 = hp / GWI_R(6.0);
    size_t i;
    c->rhs(c->ctx, tau, y, k, mode);
    SEG_READ(i, yt[i] = y[i] + hh * k[i]);
    c->rhs(c->ctx, tau + hh, yt, k + n, mode);
    SEG_READ(i, yt[i] = y[i] + hh * k[n + i]);
    c->rhs(c->ctx, tau + hh, yt, k + 2 * n, mode);
    SEG_READ(i, yt[i] = y[i] + hp * k[2 * n + i]);
    c->rhs(c->ctx, tau + hp, yt, k + 3 * n, mode);
    SEG_STEP(i, out[i] = y[i] + h6 * (k[i] + GWI_R(2.0) * (k[n + i] + k[2 * n + i]) + k[3 * n + i]));
}
#endif

/* RK4's continuous extension (third order) at theta in [0, 1]: the
 * weights b1..b4(theta) of the stages k (Hairer, Norsett, Wanner II.6). */
#if defined(__GNUC__) && defined(__OPTIMIZE_SIZE__)
__attribute__((noinline)) /* one copy in a size build (gcc -Os inlines it into its callers) */
#endif
static void rk4_weights(gw_real th, gw_real *b)
{
    const gw_real t2 = th * th, t3 = t2 * th;
    b[0] = th - GWI_R(1.5) * t2 + (GWI_R(2.0) / GWI_R(3.0)) * t3;
    b[1] = b[2] = t2 - (GWI_R(2.0) / GWI_R(3.0)) * t3;
    b[3] = GWI_R(-0.5) * t2 + (GWI_R(2.0) / GWI_R(3.0)) * t3;
}

/* Component i of the RK4 piece's continuous extension with the weights b
 * (rk4_weights) of its theta. */
#ifdef __OPTIMIZE_SIZE__
static gw_real rk4_dense_at(
#else
GWI_INLINE gw_real rk4_dense_at(
#endif
const gw_real *y, const gw_real *k, size_t n, gw_real hp, const gw_real *b, size_t i)
{
    return y[i] + hp * (b[0] * k[i] + b[1] * k[n + i] + b[2] * k[2 * n + i] + b[3] * k[3 * n + i]);
}

/* Cubic Hermite interpolant of e over a piece (e, e' at both ends). */
static gw_real hermite(gw_real e0, gw_real d0, gw_real e1, gw_real d1, gw_real hp, gw_real th)
{
    const gw_real t2 = th * th, t3 = t2 * th;
    return (GWI_R(2.0) * t3 - GWI_R(3.0) * t2 + GWI_R(1.0)) * e0 + (t3 - GWI_R(2.0) * t2 + th) * hp * d0 +
           (GWI_R(-2.0) * t3 + GWI_R(3.0) * t2) * e1 + (t3 - t2) * hp * d1;
}

/* Unit u's class at (e, e'): 0 out of contact (p <= 0), 1 held by the
 * no-pull clamp (p > 0, 1 + beta v_out <= 0: zero torque, the spring's
 * energy dissipated), 2 / 3 in contact on the + / - side; plus 4 while a
 * rating clips the unit's PTO law (c->law[u] given). The law is smooth
 * within a class; the contact integrator cuts where it changes. */
static int cls_of(const gwi_contact *c, size_t u, gw_real e, gw_real ed)
{
    const gw_real sg = e > GWI_R(0.0) ? GWI_R(1.0) : GWI_R(-1.0);
    int r = 0;
    if (c->law[u]) {
        gw_real ceff;
        (void)GWI_PTO_LAW_EVAL_COLD(c->law[u], e, ed, &ceff, &r);
        r <<= 2;
    }
    if (!(sg * e - c->limit[u] > GWI_R(0.0))) return r;
    if (!(GWI_R(1.0) + c->beta[u] * sg * ed > GWI_R(0.0))) return r | 1;
    return r | (e > GWI_R(0.0) ? 2 : 3);
}

static int cls_at(const gwi_contact *c, const gw_real *y, size_t u)
{
    return cls_of(c, u, y[c->oe + c->se * u], y[c->oe + c->se * u + 1]);
}

/* The rate of unit u's contact at y [1/s]: the largest eigenvalue modulus
 * of the gimbal against the stop linearised there, p'' = -w_s^2 q p -
 * d p' with q = 1 + beta v_out and the Hunt-Crossley damping rate
 * d = beta w_s^2 p: w_s sqrt(q) while it rings (w_s at least), the fast
 * root d/2 + sqrt(d^2/4 - w_s^2 q) once it is overdamped (deep in the
 * stop, where the damping part of the torque dominates). */
static gw_real contact_rate(const gwi_contact *c, const gw_real *y, size_t u, unsigned char mode)
{
    const gw_real sg = mode == GWI_STOP_POS ? GWI_R(1.0) : GWI_R(-1.0);
    const gw_real p = sg * y[c->oe + c->se * u] - c->limit[u];
    const gw_real q = GWI_R(1.0) + c->beta[u] * sg * y[c->oe + c->se * u + 1];
    const gw_real w = c->rate[u], w2q = w * w * (q > GWI_R(1.0) ? q : GWI_R(1.0));
    const gw_real hd = GWI_R(0.5) * c->beta[u] * w * w * p;
    const gw_real disc = hd * hd - w2q;
    const gw_real rs = gwi_sqrt(w2q);
    const gw_real rb = disc > GWI_R(0.0) ? hd + gwi_sqrt(disc) : GWI_R(0.0);
    return rb > rs ? rb : rs;
}

/* The stop law of a class. */
static unsigned char cls_mode(int cl)
{
    cl &= 3;
    return cl == 2 ? GWI_STOP_POS : (cl == 3 ? GWI_STOP_NEG : (cl == 1 ? GWI_STOP_CLAMP : GWI_STOP_OFF));
}

/* Unit u's class at theta of the current piece: dense: the RK4 piece's
 * extension (k given), else the cubic Hermite interpolant of e between
 * ya and yb (and its derivative). */
typedef struct ev_ctx {
    const gwi_contact *c;
    const gw_real *ya, *yb, *k;
    const int *cls0; /* each unit's class at the piece's start */
    gw_real hp;
    int dense;
} ev_ctx;

static int ev_cls(const ev_ctx *x, size_t u, gw_real th)
{
    const gwi_contact *c = x->c;
    const size_t ie = c->oe + c->se * u;
    gw_real e, ed;
    if (x->dense) {
        gw_real b[4];
        rk4_weights(th, b); /* once for both components */
        e = rk4_dense_at(x->ya, x->k, c->n, x->hp, b, ie);
        ed = rk4_dense_at(x->ya, x->k, c->n, x->hp, b, ie + 1);
    } else {
        const gw_real e0 = x->ya[ie], d0 = x->ya[ie + 1], e1 = x->yb[ie], d1 = x->yb[ie + 1], t2 = th * th;
        e = hermite(e0, d0, e1, d1, x->hp, th);
        ed = (GWI_R(6.0) * (t2 - th)) * (e0 - e1) / x->hp + (GWI_R(3.0) * t2 - GWI_R(4.0) * th + GWI_R(1.0)) * d0 +
             (GWI_R(3.0) * t2 - GWI_R(2.0) * th) * d1;
    }
    return cls_of(c, u, e, ed);
}

/* Bisection of unit u's class change on the piece between lo (the class
 * at the piece's start) and hi (another, *ncls) to 2^-30, or until float
 * cannot halve the bracket any more; *ncls: the class at the returned hi. */
static gw_real ev_bisect(const ev_ctx *x, size_t u, gw_real lo, gw_real hi, int *ncls)
{
    const int c0 = x->cls0[u];
    int i, cl = *ncls;
    for (i = 0; i < 30; ++i) {
        const gw_real m = GWI_R(0.5) * (lo + hi);
        int cm;
        /* lo and hi adjacent (float, after some 24 halvings): the rest of
         * the bisection would not move them (the classes at both are known:
         * the same bits as going on) */
        if (m == lo || m == hi) break;
        cm = ev_cls(x, u, m);
        if (cm != c0) {
            hi = m;
            cl = cm;
        } else {
            lo = m;
        }
    }
    *ncls = cl;
    return hi;
}

/* The first theta in (0, 1] at which unit u's class changes on the piece
 * (GWI_CONTACT_SAMPLES samples, then ev_bisect), or 2 if none; *ncls: the
 * class after the change. */
static gw_real ev_first(const ev_ctx *x, size_t u, int *ncls)
{
    gw_real lo = GWI_R(0.0), hi = GWI_R(2.0);
    const int c0 = x->cls0[u];
    int i, cl = c0;
    for (i = 1; i <= GWI_CONTACT_SAMPLES; ++i) {
        const gw_real th = (gw_real)i / (gw_real)GWI_CONTACT_SAMPLES;
        cl = ev_cls(x, u, th);
        if (cl != c0) {
            hi = th;
            break;
        }
        lo = th;
    }
    if (hi > GWI_R(1.0)) return hi;
    *ncls = cl;
    return ev_bisect(x, u, lo, hi, ncls);
}

/* The earliest class change of the piece over the units: its theta (2:
 * none), unit and new class. */
static gw_real ev_earliest(const ev_ctx *x, const unsigned char *mode, size_t *unit, int *ncls)
{
    gw_real best = GWI_R(2.0);
    size_t u;
    for (u = 0; u < x->c->nu; ++u) {
        gw_real th;
        int cl = 0;
        if (mode[u] == GWI_STOP_AUTO) continue;
        th = ev_first(x, u, &cl);
        if (th < best) {
            best = th;
            *unit = u;
            *ncls = cl;
        }
    }
    return best;
}

/* Order-6 pieces for the rest rem of the step in contact: r hp <=
 * GWI_CONTACT_WH with the contact's rate r at ya, at least
 * GWI_CONTACT_PIECES per step, at most c->maxp. */
static size_t contact_pieces(const gwi_contact *c, gw_real h, gw_real rem, const gw_real *ya,
                             const unsigned char *mode)
{
    gw_real m = (gw_real)GWI_CONTACT_PIECES * rem / h;
    size_t u, left;
    for (u = 0; u < c->nu; ++u) {
        if (mode[u] == GWI_STOP_POS || mode[u] == GWI_STOP_NEG) {
            const gw_real r = contact_rate(c, ya, u, mode[u]) * rem / GWI_CONTACT_WH;
            if (r > m) m = r;
        }
    }
    if (!(m < (gw_real)c->maxp)) m = (gw_real)c->maxp;
    left = (size_t)m;
    if ((gw_real)left < m - GWI_CONTACT_EPS) left++;
    return left < 1 ? 1 : left;
}

/* A contact step in progress: the state ya at tau (the caller's y0, then
 * one of the two work vectors), the vector yb a piece is formed into (the
 * other), the stage work space, each unit's class and law, the pieces of
 * the current run in contact still to take (0: none planned), counts. */
typedef struct cstep {
    const gw_real *ya;
    gw_real *yb, *v0, *v1, *k, *yt;
    gw_real tau;
    size_t left, nev, nsat, rhs, pieces;
    int cls[GWI_CONTACT_UNITS];
    unsigned char mode[GWI_CONTACT_UNITS];
} cstep;

/* The piece just formed in yb is taken: it becomes ya (no copy). */
static void take(cstep *w)
{
    w->ya = w->yb;
    w->yb = w->yb == w->v0 ? w->v1 : w->v0;
}

/* One piece of size hp from ya (at tau) into yb: order 6 or RK4. */
static void piece(const gwi_contact *c, cstep *w, gw_real hp, int order6)
{
    if (order6) {
        b6_step(c, w->tau, hp, w->ya, w->yb, w->k, w->yt, w->mode);
        w->rhs += 7;
    } else {
        rk4_step(c, w->tau, hp, w->ya, w->yb, w->k, w->yt, w->mode);
        w->rhs += 4;
    }
    w->pieces++;
}

/* The piece just formed in yb ends at a class change hs after tau: take
 * it and switch unit eu to its new class ncl. */
static void event_taken(cstep *w, gw_real hs, size_t eu, int ncl)
{
    take(w);
    w->tau += hs;
    /* a saturation switch alone, or a stop event */
    if ((w->cls[eu] ^ ncl) & 3)
        w->nev++;
    else
        w->nsat++;
    w->cls[eu] = ncl;
    w->mode[eu] = cls_mode(ncl);
    w->left = 0;
}

/* A class change located at th of the piece of size hp: redo the piece up
 * to it (out of contact the RK4 extension's state there is only third
 * order: at a fast gimbal its energy is off by more than the balance
 * allows; in contact the order-6 piece), take it, and switch unit eu to
 * its new class ncl. */
static void redo_to_event(const gwi_contact *c, cstep *w, gw_real hp, gw_real th, int order6, size_t eu, int ncl)
{
    piece(c, w, th * hp, order6);
    event_taken(w, th * hp, eu, ncl);
}

/* The events spent: the rest of the step, from tau, with the law as it is,
 * in the uniform substeps of the stop's rule (c->nuni per step). */
static void uniform_rest(const gwi_contact *c, gw_real h, cstep *w)
{
    const gw_real tau = w->tau, rem = h - tau, mr = (gw_real)c->nuni * rem / h;
    size_t m = (size_t)mr, j, u;
    if ((gw_real)m < mr - GWI_CONTACT_EPS) m++;
    if (m < 1) m = 1;
    for (u = 0; u < c->nu; ++u) w->mode[u] = GWI_STOP_AUTO;
    for (j = 0; j < m; ++j) {
        const gw_real hs = rem / (gw_real)m;
        rk4_step(c, tau + (gw_real)j * hs, hs, w->ya, w->yb, w->k, w->yt, w->mode);
        take(w);
    }
    w->rhs += 4 * m;
    w->pieces += m;
}

/* A saturation switch located at th of the RK4 piece of size hp from ya:
 * the piece's stages straddle the law's kink, so its extension places the
 * switch only to O(hp^2) (a torque or power rating clips a law that is
 * continuous there, with a kink), and the redone piece then straddles it
 * by that much: an O(hp^3) error per switch, the pitch-only torque_max
 * case's 6.6-8x per halving (docs/physics.md section 4, satconv). The
 * piece is redone to th (P1) and the switch placed once more on P1's
 * extension: P1 ends short of it (P1's stages all on one side of the
 * kink): on the extension continued past P1's end (up to twice P1, within
 * hp), whose state there is taken (next to P1's end it is P1's order-4
 * state: no right-hand side more); P1 passed it (only P1's last stage
 * beyond the kink): inside P1, then redone to it (4 right-hand sides
 * more). Either way the switch to O(hp^4). Returns 1 when the switch is
 * taken (else *th: where to redo the piece to). */
static int sat_refine(const gwi_contact *c, cstep *w, gw_real hp, gw_real *th, size_t eu, int *ncl)
{
    const size_t n = c->n;
    const seg_runs sr = runs_of(c);
    const gw_real h1 = *th * hp;
    const ev_ctx x = {c, w->ya, NULL, w->k, w->cls, h1, 1};
    const int c0 = w->cls[eu];
    gw_real b[4], lo, hi;
    size_t i;
    int passed, cl;
    piece(c, w, h1, 0);
    passed = cls_at(c, w->yb, eu) != c0;
    lo = passed ? GWI_R(0.0) : GWI_R(1.0);
    hi = passed || hp / h1 > GWI_R(2.0) ? lo + GWI_R(1.0) : hp / h1;
    cl = ev_cls(&x, eu, hi);
    if (cl != c0) {
        *ncl = cl;
        hi = ev_bisect(&x, eu, lo, hi, ncl);
        if (passed) {
            *th *= hi;
            return 0;
        }
        rk4_weights(hi, b);
        SEG_STEP(i, w->yb[i] = rk4_dense_at(w->ya, w->k, n, h1, b, i));
    } else {
        /* not bracketed: the switch at P1's end (as before satconv) */
        hi = GWI_R(1.0);
    }
    event_taken(w, hi * h1, eu, *ncl);
    return 1;
}

/* Out of contact: an RK4 piece of at most half a step (a gimbal that
 * reaches the stop is fast: a whole-step RK4 piece would leave more
 * balance error than the contact), cut at the first class change located
 * on its continuous extension. Returns 1 when the step is done. */
static int free_piece(const gwi_contact *c, gw_real h, cstep *w)
{
    const gw_real rem = h - w->tau;
    const gw_real hp = rem > GWI_R(0.5) * h * (GWI_R(1.0) + GWI_CONTACT_EPS) ? GWI_R(0.5) * h : rem;
    ev_ctx x = {c, w->ya, NULL, w->k, w->cls, hp, 1};
    size_t eu = 0;
    int ncl = 0;
    gw_real th;
    piece(c, w, hp, 0);
    th = ev_earliest(&x, w->mode, &eu, &ncl);
    if (th <= GWI_R(1.0) && th < GWI_R(1.0) - GWI_CONTACT_EPS) {
        if (!((w->cls[eu] ^ ncl) & 3) && sat_refine(c, w, hp, &th, eu, &ncl)) return 0;
        redo_to_event(c, w, hp, th, 0, eu, ncl);
        return 0;
    }
    take(w);
    if (hp == rem) return 1;
    w->tau += hp;
    return 0;
}

/* In contact: an order-6 piece of the run planned for the rest of the step
 * (contact_pieces), cut at a located exit or entry. Returns 1 when the
 * step is done. */
static int contact_piece(const gwi_contact *c, gw_real h, cstep *w)
{
    const gw_real rem = h - w->tau;
    gw_real hp, th = GWI_R(2.0);
    size_t eu = 0, u;
    int ncl = 0, any = 0, cend[GWI_CONTACT_UNITS];
    if (w->left == 0) w->left = contact_pieces(c, h, rem, w->ya, w->mode);
    hp = rem / (gw_real)w->left;
    piece(c, w, hp, 1);
    /* an exit shows as a negative continued penetration at the piece's
     * end (cend: the classes there, -1 not formed), an entry on the
     * interpolant */
    for (u = 0; u < c->nu; ++u) {
        cend[u] = -1;
        if (w->mode[u] == GWI_STOP_POS || w->mode[u] == GWI_STOP_NEG) {
            cend[u] = cls_at(c, w->yb, u);
            any |= cend[u] != w->cls[u];
        } else if (w->mode[u] == GWI_STOP_OFF || w->mode[u] == GWI_STOP_CLAMP) {
            any = 1;
        }
    }
    if (any) {
        ev_ctx x = {c, w->ya, w->yb, NULL, w->cls, hp, 0};
        th = ev_earliest(&x, w->mode, &eu, &ncl);
    }
    if (th < GWI_R(1.0) - GWI_CONTACT_EPS) {
        redo_to_event(c, w, hp, th, 1, eu, ncl);
        return 0;
    }
    take(w);
    /* an event at the piece's very end: the next piece takes the new law */
    for (u = 0; u < c->nu; ++u) {
        w->cls[u] = cend[u] >= 0 ? cend[u] : cls_at(c, w->ya, u);
        w->mode[u] = cls_mode(w->cls[u]);
    }
    if (--w->left == 0) return 1;
    w->tau += hp;
    return 0;
}

void gwi_contact_step(const gwi_contact *c, gw_real h, const gw_real *y0, gw_real *out, gw_real *ws,
                      gwi_contact_count *cnt)
{
    const size_t n = c->n;
    cstep w;
    size_t u;
    w.ya = y0;
    w.v0 = ws + GWI_CONTACT_IO * n;
    w.v1 = ws + (GWI_CONTACT_IO + 1) * n;
    w.yb = w.v1;
    w.k = ws;
    w.yt = ws + 7 * n;
    w.tau = GWI_R(0.0);
    w.left = w.nev = w.nsat = w.rhs = w.pieces = 0;
    for (u = 0; u < c->nu; ++u) {
        w.cls[u] = cls_at(c, y0, u);
        w.mode[u] = cls_mode(w.cls[u]);
    }
    for (;;) {
        int contact = 0;
        if (w.nev >= GWI_CONTACT_EVENTS || w.nsat >= GWI_CONTACT_SAT_EVENTS) {
            uniform_rest(c, h, &w);
            break;
        }
        for (u = 0; u < c->nu; ++u) contact |= w.mode[u] == GWI_STOP_POS || w.mode[u] == GWI_STOP_NEG;
        if (contact ? contact_piece(c, h, &w) : free_piece(c, h, &w)) break;
    }
    if (out != w.ya) {
        /* the state and the stepped integrals */
        memcpy(out, w.ya, c->ww * sizeof(gw_real));
        memcpy(out + c->wb, w.ya + c->wb, (n - c->wb) * sizeof(gw_real));
    }
    cnt->rhs = w.rhs;
    cnt->pieces = w.pieces;
    cnt->events = w.nev + w.nsat;
}
