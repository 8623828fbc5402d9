/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Coupled hull + gyro + PTO simulator: one classical RK4 over the hull
 * (pitch, pitch rate), the gimbal (precession, precession rate), the spin
 * rate (FREE mode), the radiation states and the energy integrals, so the
 * energy balance closes to the integrator's truncation error
 * (docs/physics.md sections 2 and 5). The radiation state space is stepped
 * block by block when A is block diagonal with 1x1/2x2 blocks (cost linear
 * in the order), densely otherwise. The object and the copied wave live in
 * one caller- or malloc-provided block; stepping never allocates.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "common/gw_internal.h"
#include "cummins/cummins_internal.h"
#include "engine/engine.h"
#include "pto/pto_internal.h"
#include "sim/sim_internal.h"

#define GWI_SIM_MAGIC 0x67775331u /* "gwS1" */

/* Energy integrals, offset from Y_EN. The fixed head y[0 .. Y_X) has a
 * compile-time length, so the RK4 loops over it are unrolled. */
enum { W_EXC = 0, W_PTO, W_RAD, W_LOSS, W_MOT, W_STOP, W_FRIC, W_DRAG, W_GEN, W_MEL, W_COUNT };
/* Only the first s->nwa integrals are stepped (audit_span): the others are
 * identically zero in the simulator's configuration (no stop, no friction,
 * no drag), or, with lossless electrics, W_GEN and W_MEL equal W_PTO and
 * W_MOT bit for bit (eta = 1: eta P+ + (P - P+) / eta = P) and are read
 * from them. */
/* W_FRIC: bearing friction loss (also inside W_LOSS); W_GEN: generator
 * electrical energy; W_MEL: spin-motor electrical energy; W_DRAG: the
 * quadratic drag's loss (a term of its own). Firmware built with
 * GW_NO_ENERGY_AUDIT carries none of them (docs/embedding.md): the state is
 * the mechanics and the radiation only. */
#ifdef GW_NO_ENERGY_AUDIT
#  define GWI_NW 0
#  define GWI_NWA(s) ((void)(s), (size_t)0)
#else
#  define GWI_NW W_COUNT
#  define GWI_NWA(s) ((s)->nwa) /* the integrals stepped (audit_span) */
#endif

/* State vector layout. */
enum {
    Y_D = 0,   /* pitch delta [rad] */
    Y_DD = 1,  /* pitch rate [rad/s] */
    Y_E = 2,   /* precession eps [rad] */
    Y_ED = 3,  /* precession rate [rad/s] */
    Y_W = 4,   /* spin rate phi' relative to the gimbal, as the deviation from its initial
                  value (omega_held) [rad/s]: a small state rounds finely in float */
    Y_EN = 5,  /* the energy integrals (GWI_NW of them) */
    Y_X = 5 + GWI_NW /* radiation states (order of them) */
};
_Static_assert(Y_EN + GWI_NW == Y_X, "state layout");
#define GWI_NY_MAX (Y_X + GW_MAX_RAD_ORDER)

/* The substep constants (GWI_STOP_*, GWI_DAMP_H, GWI_SAT_SUB) are the engine's (engine/engine.h). */

typedef struct gwi_wave_comp {
    gw_real amp, omega, phase;
    gw_real ch, sh; /* cos, sin of omega dt/2 */
    gw_real c1, s1; /* cos, sin of omega dt */
    gw_real cn, sn; /* cos, sin of omega t_k + phase at the current step k */
} gwi_wave_comp;


/* Quantities derived in the right-hand side besides the derivatives. */
typedef struct gwi_aux {
    gw_real mu, hull_force, pto_torque, stop_torque, motor_torque, pitch_acc;
    gw_real pto_damping, fric_torque, spin, motor_power;
} gwi_aux;

struct gw_sim {
    unsigned magic;
    const struct gw_sim *self; /* == this object: a block copied with memcpy is detected */
    int heap;         /* 1: made by gw_sim_create (gw_sim_free frees it) */
    int stopped;      /* non-finite state seen: stays stopped until reset */
    int has_gyro;
    int model, spin_mode;
    int modal;
    size_t nrad, npairs, ny, nwave;
    uint64_t step_count; /* 64-bit: no wrap on a 32-bit target (497 days at dt 0.01) */
    gw_real dt;
    /* hull */
    gw_real m0, inv_m0, g, bv;
    /* gyro */
    gw_real ieps, inv_ieps, J, ia, iz, kc, mr, inv_mr, omega_held, H, limit;
    gw_real stop_k, stop_beta;
    size_t nsub; /* RK4 substeps per step while in (or near) contact */
    /* PTO: the law in effect, and the law the simulator was told
     * (gw_sim_set_pto / gw_sim_set_pto_law); a law source (the controller
     * glue, lib/control/control_sim.c) may replace the law at each step */
    gw_pto_law law, told;
    gwi_law_fn law_fn;
    void *law_user;
    int restart; /* reset since the law source last ran */
    /* losses (the engine's loss model), quadratic hull drag */
    gwi_loss loss;
    gw_real bq;
    gw_real ext_moment;
    gw_real ext_torque; /* commanded PTO torque added to the law (gw_sim_set_pto_torque) */
    /* radiation: modal form (pairs first, then 1x1) or dense A */
    gw_real ra[GW_MAX_RAD_ORDER * GW_MAX_RAD_ORDER];
    gw_real rb[GW_MAX_RAD_ORDER], rc[GW_MAX_RAD_ORDER];
    gw_real y[GWI_NY_MAX], y0[GWI_NY_MAX];
    /* compensations of the energy integrals y[Y_EN ..] (engine.h
     * gwi_acc_add; 0 in the double build) */
    gw_real wlo[GWI_NW > 0 ? GWI_NW : 1];
    size_t nwa; /* energy integrals stepped (audit_span) */
    gwi_stats stats;
    gwi_wave_comp *wave;
};

_Static_assert(sizeof(gwi_wave_comp) <= 9u * sizeof(gw_real), "GW_SIM_WORKSPACE_BYTES per component");

#define GWI_ALIGN_UP(x) (((x) + (size_t)(GW_SIM_ALIGN - 1)) & ~(size_t)(GW_SIM_ALIGN - 1))

_Static_assert(GWI_ALIGN_UP(sizeof(gw_sim)) <= GW_SIM_WORKSPACE_BYTES(0), "GW_SIM_WORKSPACE_BYTES base");

/* ------------------------------------------------------------------ */
/* right-hand side                                                       */

/* Radiation x' = A x + B v (modal blocks or dense); returns mu = C x. */
GWI_INLINE gw_real rad_rhs(const gw_sim *restrict s, const gw_real *restrict x, gw_real v, gw_real *restrict dx)
{
    const size_t n = s->nrad;
    gw_real mu = GWI_R(0.0);
    size_t k;
#ifndef __OPTIMIZE_SIZE__ /* a size build keeps the loops only */
    if (s->modal && n == 4 && (s->npairs == 1 || s->npairs == 2)) {
        /* order 4 with one or two pairs (the paper's case: one pair, two
         * real poles): unrolled, the same operations in the same order as
         * the loops below (same bits) */
        const gw_real *a = s->ra, *rb = s->rb, *rc = s->rc;
        const gw_real x0 = x[0], x1 = x[1], x2 = x[2], x3 = x[3];
        dx[0] = a[0] * x0 + a[1] * x1 + rb[0] * v;
        dx[1] = a[2] * x0 + a[3] * x1 + rb[1] * v;
        if (s->npairs == 2) {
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

/* Right-hand side at state y with excitation tau; sn, cs = sin, cos of
 * y[Y_E] (used by the FULL and REDUCED models). */
GWI_INLINE void rhs(const gw_sim *restrict s, const gw_real *restrict y, gw_real tau, gw_real sn,
                    gw_real cs, gw_real *restrict dy, gwi_aux *restrict aux, int *restrict saturated)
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

    mu = rad_rhs(s, x, v, dx);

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
        T = gwi_pto_law_eval(&s->law, e, ed, &ceff, saturated) + s->ext_torque;
        /* bearing friction on the spin axis (relative rate w) */
        if (s->loss.has_fric) {
            w = (s->spin_mode == GW_SPIN_FREE) ? s->omega_held + y[Y_W] : s->omega_held;
            tf = gwi_friction(&s->loss, w);
            pfric = -tf * w;
        }
        /* end stop: Hunt-Crossley contact beyond |eps| = limit */
        gwi_endstop(e, ed, s->limit, s->stop_k, s->stop_beta, &ts, &diss);
        if (s->model == GW_GYRO_FULL) {
            gw_real Jw;
            w = s->spin_mode == GW_SPIN_FREE ? s->omega_held + y[Y_W] : s->omega_held;
            Jw = s->J * w;
            gw_real sc = sn * cs;
            gw_real num = hull_f - s->kc * sc * ed * v + Jw * ed * cs;
            eacc = (T + ts + GWI_R(0.5) * s->kc * sc * v * v - Jw * v * cs) * s->inv_ieps;
            if (s->spin_mode == GW_SPIN_FREE) {
                gw_real meff = s->m0 + s->ia * cs * cs + s->iz * sn * sn;
                num += s->J * sc * v * ed;
                if (s->loss.has_fric) num += tf * sn;
                vdot = num / meff;
                wdot = vdot * sn + v * ed * cs;
                if (s->loss.has_fric) wdot += tf / s->J;
            } else {
                gw_real meff = s->m0 + s->ia * cs * cs + (s->J + s->iz) * sn * sn;
                vdot = num / meff;
                tm = -s->J * (vdot * sn + v * ed * cs);
                if (s->loss.has_fric) tm -= tf;
                pmot = tm * w;
            }
        } else {
            /* REDUCED / LINEAR: H = J spin_speed, except a FREE spin that
             * bearing friction decelerates (J w' = T_f); a HELD spin's
             * motor supplies the friction torque */
            gw_real Hn = s->H;
            if (s->loss.has_fric) {
                if (s->spin_mode == GW_SPIN_FREE) {
                    Hn = s->J * w;
                    wdot = tf / s->J;
                } else {
                    tm = -tf;
                    pmot = tm * w;
                }
            }
            if (s->model == GW_GYRO_REDUCED) {
                vdot = (hull_f + Hn * ed * cs) * s->inv_mr;
                eacc = (T + ts - Hn * v * cs) * s->inv_ieps;
            } else if (s->model == GW_GYRO_LINEAR) {
                vdot = (hull_f + Hn * ed) * s->inv_mr;
                eacc = (T + ts - Hn * v) * s->inv_ieps;
            } else { /* GWI_SIM_MODEL_ONE_SIDED_COS (tests only, sim_internal.h) */
                vdot = (hull_f + Hn * ed * cs) * s->inv_mr;
                eacc = (T + ts - Hn * v) * s->inv_ieps;
            }
        }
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
    /* the integrands of the integrals not stepped are not needed, except
     * by the getters (aux given) */
    if (aux || s->nwa > W_MOT + 1) {
        dw[W_STOP] = diss;
        dw[W_FRIC] = pfric;
        dw[W_DRAG] = pdrag;
        /* electrical: eta P while generating, P / eta while supplying power */
        gwi_electrical(&s->loss, -T * ed, pmot, &pel, &mel);
        dw[W_GEN] = pel;
        dw[W_MEL] = mel;
    } else {
        (void)pel, (void)mel;
    }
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

/* Kinetic + potential energy of the state (PTO spring excluded: its energy
 * is in the PTO's shaft energy; end-stop spring included). */
#ifndef GW_NO_ENERGY_AUDIT
static gw_real mech_energy(const gw_sim *s, const gw_real *y)
{
    const gw_real d = y[Y_D], v = y[Y_DD], e = y[Y_E], ed = y[Y_ED];
    gw_real E = GWI_R(0.5) * s->g * d * d;
    gw_real pen;
    if (!s->has_gyro) return E + GWI_R(0.5) * s->m0 * v * v;
    pen = gwi_fabs(e) - s->limit;
    if (pen > GWI_R(0.0)) E += GWI_R(0.5) * s->stop_k * pen * pen;
    E += GWI_R(0.5) * s->ieps * ed * ed;
    if (s->model == GW_GYRO_FULL) {
        gw_real sn = gwi_sin(e), cs = gwi_cos(e);
        /* spin energy 1/2 J (W0 + r)^2 with r = dW - delta' sin(eps) small:
           expanded so that changes are not lost against 1/2 J W0^2 */
        gw_real r = (s->spin_mode == GW_SPIN_FREE ? y[Y_W] : GWI_R(0.0)) - v * sn;
        E += GWI_R(0.5) * (s->m0 + s->ia * cs * cs + s->iz * sn * sn) * v * v;
        E += s->J * r * (s->omega_held + GWI_R(0.5) * r);
        E += GWI_R(0.5) * s->J * s->omega_held * s->omega_held;
    } else {
        gw_real r = s->spin_mode == GW_SPIN_FREE ? y[Y_W] : GWI_R(0.0);
        E += GWI_R(0.5) * s->mr * v * v + s->J * r * (s->omega_held + GWI_R(0.5) * r);
        E += GWI_R(0.5) * s->J * s->omega_held * s->omega_held;
    }
    return E;
}
#endif /* GW_NO_ENERGY_AUDIT */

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
        const gw_real rc = gwi_cos(w->omega * hh), rs = gwi_sin(w->omega * hh);
        gw_real c, sn;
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
            c = gwi_cos(th), sn = gwi_sin(th);
        }
        for (q = 0; q < nq; ++q) {
            tq[q] += w->amp * c;
            gwi_rotate(&c, &sn, rc, rs);
        }
    }
}

/* Wave phasors at step s->step_count (exact). */
static void wave_sync(gw_sim *s)
{
    size_t i;
    for (i = 0; i < s->nwave; ++i) {
        gwi_wave_comp *w = &s->wave[i];
        gw_real th = gwi_wave_phase(w->omega, s->dt, w->phase, s->step_count);
        w->cn = gwi_cos(th);
        w->sn = gwi_sin(th);
    }
}

/* Advance the wave phasors to the new s->step_count. */
static void wave_advance(gw_sim *s)
{
    size_t i;
    if (s->step_count % GWI_WAVE_RESYNC == 0) {
        wave_sync(s);
        return;
    }
    for (i = 0; i < s->nwave; ++i) {
        gwi_wave_comp *w = &s->wave[i];
        gwi_rotate(&w->cn, &w->sn, w->c1, w->s1);
    }
}

/* The energy integrals the configuration needs stepped (see W_COUNT);
 * grow: never fewer than now (a running audit keeps what it has). When
 * W_GEN and W_MEL start to be stepped they start from W_PTO and W_MOT,
 * whose values they had. */
static void audit_span(gw_sim *s, int grow)
{
#ifndef GW_NO_ENERGY_AUDIT
    size_t n;
    if (!(s->loss.eta_g == GWI_R(1.0) && s->loss.eta_m == GWI_R(1.0))) n = W_COUNT;
    else if (s->bq > GWI_R(0.0)) n = W_DRAG + 1;
    else if (s->loss.has_fric) n = W_FRIC + 1;
    else if (s->limit < (gw_real)INFINITY) n = W_STOP + 1;
    else n = W_MOT + 1;
    if (grow && n < s->nwa) n = s->nwa;
    if (s->nwa <= W_GEN && n > W_GEN) {
        s->y[Y_EN + W_GEN] = s->y[Y_EN + W_PTO];
        s->wlo[W_GEN] = s->wlo[W_PTO];
        s->y[Y_EN + W_MEL] = s->y[Y_EN + W_MOT];
        s->wlo[W_MEL] = s->wlo[W_MOT];
    }
    s->nwa = n;
#else
    (void)grow;
    s->nwa = 0;
#endif
}

/* W_GEN and W_MEL as stepped or as their lossless equals. */
#ifndef GW_NO_ENERGY_AUDIT
static gw_real w_gen(const gw_sim *s) { return s->y[Y_EN + (s->nwa > W_GEN ? W_GEN : W_PTO)]; }
static gw_real w_mel(const gw_sim *s) { return s->y[Y_EN + (s->nwa > W_MEL ? W_MEL : W_MOT)]; }
#endif

/* ------------------------------------------------------------------ */
/* creation                                                              */

gw_status gw_sim_params_init(gw_sim_params *p)
{
    if (!p) return GW_EINVAL;
    memset(p, 0, sizeof *p);
    p->struct_size = sizeof *p;
    p->dt = GWI_R(0.01);
    return GW_OK;
}

static gw_status sim_validate(const gw_sim_params *p)
{
    if (!GWI_FINITE(p->dt) || !GWI_FINITE(p->pitch0) || !GWI_FINITE(p->pitch_rate0) ||
        !GWI_FINITE(p->precession0) || !GWI_FINITE(p->precession_rate0))
        return GW_ENONFINITE;
    if (!(p->dt > GWI_R(0.0))) return GW_EINVAL;
    return GW_OK;
}

gw_status gwi_sim_params_in(gw_sim_params *dst, const gw_sim_params *src)
{
    gw_status st;
    if (!dst || !src) return GW_EINVAL;
    (void)gw_sim_params_init(dst);
    st = gwi_struct_in(dst, sizeof *dst, src, GWI_LAYOUT_SAME(gw_sim_params));
    if (st != GW_OK) return st;
    return sim_validate(dst);
}

/* The caller's sets copied (any accepted struct_size) and validated; gyro
 * and pto point into it or are NULL. */
typedef struct sim_in {
    gw_sim_params p;
    gw_hull_params hull;
    gw_gyro_params gyro_v;
    gw_pto_params pto_v;
    const gw_gyro_params *gyro;
    const gw_pto_params *pto;
} sim_in;

static gw_status check_all(const gw_sim_params *p, const gw_hull_params *hull,
                           const gw_gyro_params *gyro, const gw_pto_params *pto,
                           const gw_wave *wave, size_t *bytes, sim_in *in)
{
    gw_status st;
    st = gwi_sim_params_in(&in->p, p);
    if (st != GW_OK) return st;
    st = gwi_hull_params_in(&in->hull, hull);
    if (st != GW_OK) return st;
    in->gyro = NULL;
    in->pto = NULL;
    if (gyro) {
        st = gwi_gyro_params_in(&in->gyro_v, gyro);
        if (st != GW_OK) return st;
        in->gyro = &in->gyro_v;
    }
    if (pto) {
        st = gwi_pto_params_in(&in->pto_v, pto);
        if (st != GW_OK) return st;
        in->pto = &in->pto_v;
    }
    if (wave) {
        st = gw_wave_check(wave);
        if (st != GW_OK) return st;
        if (wave->n > (SIZE_MAX - 2 * GW_SIM_ALIGN - sizeof(gw_sim)) / sizeof(gwi_wave_comp))
            return GW_ESIZE;
    }
    *bytes = GWI_ALIGN_UP(sizeof(gw_sim)) + (wave ? wave->n : 0) * sizeof(gwi_wave_comp);
    return GW_OK;
}

gw_status gw_sim_workspace_size(const gw_sim_params *p, const gw_hull_params *hull,
                                const gw_gyro_params *gyro, const gw_pto_params *pto,
                                const gw_wave *wave, size_t *bytes)
{
    size_t b = 0;
    gw_status st;
    sim_in in;
    if (!bytes) return GW_EINVAL;
    st = check_all(p, hull, gyro, pto, wave, &b, &in);
    if (st != GW_OK) return st;
    *bytes = b;
    return GW_OK;
}

/* Copies the radiation model into s, in modal (pairs first) or dense form. */
static void setup_radiation(gw_sim *s, const gw_radiation *r)
{
    gwi_rad_blocks bl;
    size_t n = r->order, k, pos = 0;
    s->nrad = n;
    s->npairs = 0;
    s->modal = 1;
    if (n == 0) return;
    gwi_radiation_blocks(r, &bl);
    if (!bl.modal) {
        s->modal = 0;
        memcpy(s->ra, r->a, n * n * sizeof(gw_real));
        memcpy(s->rb, r->b, n * sizeof(gw_real));
        memcpy(s->rc, r->c, n * sizeof(gw_real));
        return;
    }
    for (k = 0; k < bl.nblocks; ++k) {
        size_t i = bl.start[k];
        if (bl.size[k] != 2) continue;
        s->ra[4 * s->npairs + 0] = r->a[i * n + i];
        s->ra[4 * s->npairs + 1] = r->a[i * n + i + 1];
        s->ra[4 * s->npairs + 2] = r->a[(i + 1) * n + i];
        s->ra[4 * s->npairs + 3] = r->a[(i + 1) * n + i + 1];
        s->rb[pos] = r->b[i];
        s->rc[pos] = r->c[i];
        s->rb[pos + 1] = r->b[i + 1];
        s->rc[pos + 1] = r->c[i + 1];
        pos += 2;
        s->npairs++;
    }
    for (k = 0; k < bl.nblocks; ++k) {
        size_t i = bl.start[k];
        if (bl.size[k] != 1) continue;
        s->ra[4 * s->npairs + (pos - 2 * s->npairs)] = r->a[i * n + i];
        s->rb[pos] = r->b[i];
        s->rc[pos] = r->c[i];
        pos++;
    }
}

/* Substeps that resolve the contact: w_s (dt / nsub) <= GWI_STOP_WH. */
static size_t stop_substeps(const gw_sim *s) { return gwi_stop_substeps(s->stop_k * s->inv_ieps, s->dt); }

/* The law of a (validated) PTO set, or the free gimbal's (NULL). */
static void set_pto_gains(gw_sim *s, const gw_pto_params *pto)
{
    if (pto) gwi_pto_law_of(pto, &s->told);
    else (void)gw_pto_law_init(&s->told);
    if (!s->law_fn) s->law = s->told;
}

gw_status gw_sim_init_static(const gw_sim_params *p, const gw_hull_params *hull,
                             const gw_gyro_params *gyro, const gw_pto_params *pto,
                             const gw_wave *wave, void *mem, size_t bytes, gw_sim **out)
{
    size_t need = 0, i;
    gw_status st;
    gw_sim *s;
    if (!mem || !out) return GW_EINVAL;
    if (((uintptr_t)mem & (uintptr_t)(GW_SIM_ALIGN - 1)) != 0) return GW_EINVAL;
    sim_in in;
    st = check_all(p, hull, gyro, pto, wave, &need, &in);
    if (st != GW_OK) return st;
    if (bytes < need) return GW_ENOMEM;
    p = &in.p;
    hull = &in.hull;
    gyro = in.gyro;
    pto = in.pto;

    s = (gw_sim *)mem;
    memset(s, 0, sizeof *s);
    s->dt = p->dt;
    s->m0 = hull->inertia + hull->a_inf;
    s->inv_m0 = GWI_R(1.0) / s->m0;
    s->g = hull->restoring;
    s->bv = hull->linear_damping;
    setup_radiation(s, &hull->radiation);
    s->ny = Y_X + s->nrad;
    s->limit = (gw_real)INFINITY;
    (void)gw_pto_law_init(&s->told);
    s->law = s->told;
    gwi_loss_default(&s->loss);
    if (gyro) {
        s->has_gyro = 1;
        s->model = (int)gyro->model;
        s->spin_mode = (int)gyro->spin_mode;
        s->J = gyro->spin_inertia;
        s->ieps = gyro->transverse_inertia + gyro->gimbal_inertia[0];
        s->inv_ieps = GWI_R(1.0) / s->ieps;
        s->ia = gyro->transverse_inertia + gyro->gimbal_inertia[1];
        s->iz = gyro->gimbal_inertia[2];
        s->kc = GWI_R(2.0) * (s->J + s->iz - s->ia);
        s->mr = s->m0 + s->ia;
        s->inv_mr = GWI_R(1.0) / s->mr;
        s->omega_held = gyro->spin_speed;
        s->H = s->J * gyro->spin_speed;
        s->limit = gyro->precession_limit;
        s->stop_k = s->ieps * GWI_STOP_W * GWI_STOP_W;
        s->stop_beta = GWI_STOP_BETA;
        s->nsub = stop_substeps(s);
        set_pto_gains(s, pto);
    }
    s->nwave = wave ? wave->n : 0;
    s->wave = (gwi_wave_comp *)(void *)((unsigned char *)mem + GWI_ALIGN_UP(sizeof(gw_sim)));
    for (i = 0; i < s->nwave; ++i) {
        const gw_wave_component *c = &wave->components[i];
        gwi_wave_comp *w = &s->wave[i];
        w->amp = c->amplitude;
        w->omega = c->omega;
        w->phase = c->phase;
        w->ch = gwi_cos(GWI_R(0.5) * c->omega * p->dt);
        w->sh = gwi_sin(GWI_R(0.5) * c->omega * p->dt);
        w->c1 = gwi_cos(c->omega * p->dt);
        w->s1 = gwi_sin(c->omega * p->dt);
    }
    s->y0[Y_D] = p->pitch0;
    s->y0[Y_DD] = p->pitch_rate0;
    if (gyro) {
        s->y0[Y_E] = p->precession0;
        s->y0[Y_ED] = p->precession_rate0;
        s->y0[Y_W] = GWI_R(0.0); /* deviation from omega_held = spin_speed */
    }
    memcpy(s->y, s->y0, sizeof s->y);
    audit_span(s, 0);
    wave_sync(s);
    s->magic = GWI_SIM_MAGIC;
    s->self = s;
    *out = s;
    return GW_OK;
}

gw_status gw_sim_create(const gw_sim_params *p, const gw_hull_params *hull,
                        const gw_gyro_params *gyro, const gw_pto_params *pto,
                        const gw_wave *wave, gw_sim **out)
{
    size_t bytes = 0;
    gw_status st;
    void *mem;
    gw_sim *s = NULL;
    sim_in in;
    if (!out) return GW_EINVAL;
    st = check_all(p, hull, gyro, pto, wave, &bytes, &in);
    if (st != GW_OK) return st;
    if (!GWI_HAVE_HEAP) return GW_EUNSUP; /* GW_NO_HEAP build: use gw_sim_init_static */
    /* malloc's alignment (>= 16 on the supported ABIs) satisfies GW_SIM_ALIGN */
    mem = gwi_malloc(bytes);
    if (!mem) return GW_ENOMEM;
    st = gw_sim_init_static(p, hull, gyro, pto, wave, mem, bytes, &s);
    if (st != GW_OK) {
        gwi_free(mem);
        return st;
    }
    s->heap = 1;
    *out = s;
    return GW_OK;
}

void gw_sim_free(gw_sim *s)
{
    if (gwi_sim_live(s) != GW_OK || !s->heap) return;
    s->magic = 0;
    s->self = NULL;
    gwi_free(s);
}

/* ------------------------------------------------------------------ */
/* stepping                                                              */

gw_status gwi_sim_live(const gw_sim *s)
{
    if (!s) return GW_EINVAL;
    return (s->magic == GWI_SIM_MAGIC && s->self == s) ? GW_OK : GW_ESTATE;
}

/* 1 if the gimbal is in contact with the stop, or may reach it within h. */
GWI_INLINE int near_stop(const gw_sim *restrict s, const gw_real *restrict y, gw_real h)
{
    return gwi_fabs(y[Y_E]) + h * gwi_fabs(y[Y_ED]) > s->limit;
}

/* One classical RK4 step of size h from y into out, with the excitation
 * tau0, tau1, tau2 at t, t + h/2 and t + h; out[Y_EN .. Y_X) gets the
 * increments of the energy integrals (y's are not read). Returns GWI_STEP_NEAR_STOP,
 * GWI_STEP_SAT_SWITCH or GWI_STEP_SMOOTH. */
static gwi_step_kind rk4(const gw_sim *restrict s, const gw_real *restrict y, gw_real h, gw_real tau0,
               gw_real tau1, gw_real tau2, gw_real *restrict out)
{
    gw_real k1[GWI_NY_MAX], k2[GWI_NY_MAX], k3[GWI_NY_MAX], k4[GWI_NY_MAX], yt[GWI_NY_MAX];
    const size_t ny = s->ny;
    const gw_real hh = GWI_R(0.5) * h, h6 = h / GWI_R(6.0);
    /* no stop (limit infinite): no stage can be near one */
    const int stop = s->limit < (gw_real)INFINITY;
    int near = stop && near_stop(s, y, h);
    int sat[4] = {0, 0, 0, 0};
    const int trig = s->has_gyro && s->model != GW_GYRO_LINEAR;
    gw_real s0 = GWI_R(0.0), c0 = GWI_R(1.0), sn = GWI_R(0.0), cs = GWI_R(1.0);
    size_t i;
    /* the mechanical head (fixed size) and the radiation tail: the stages
     * do not read the energy integrals, so they are not formed */
#define GWI_AXPY(dst, a, k)                                        \
    do {                                                           \
        for (i = 0; i < Y_EN; ++i) dst[i] = y[i] + (a) * (k)[i];  \
        for (i = Y_X; i < ny; ++i) dst[i] = y[i] + (a) * (k)[i];  \
    } while (0)
    if (trig) {
        s0 = gwi_sin(y[Y_E]);
        c0 = gwi_cos(y[Y_E]);
    }
    rhs(s, y, tau0, s0, c0, k1, NULL, &sat[0]);
    GWI_AXPY(yt, hh, k1);
    near |= stop && near_stop(s, yt, h);
    if (trig) gwi_sincos_near(s0, c0, yt[Y_E], yt[Y_E] - y[Y_E], &sn, &cs);
    rhs(s, yt, tau1, sn, cs, k2, NULL, &sat[1]);
    GWI_AXPY(yt, hh, k2);
    near |= stop && near_stop(s, yt, h);
    if (trig) gwi_sincos_near(s0, c0, yt[Y_E], yt[Y_E] - y[Y_E], &sn, &cs);
    rhs(s, yt, tau1, sn, cs, k3, NULL, &sat[2]);
    GWI_AXPY(yt, h, k3);
    near |= stop && near_stop(s, yt, h);
    if (trig) gwi_sincos_near(s0, c0, yt[Y_E], yt[Y_E] - y[Y_E], &sn, &cs);
    rhs(s, yt, tau2, sn, cs, k4, NULL, &sat[3]);
#undef GWI_AXPY
    for (i = 0; i < Y_EN; ++i) out[i] = y[i] + h6 * (k1[i] + GWI_R(2.0) * (k2[i] + k3[i]) + k4[i]);
    /* the energy integrals: out holds their increments (the caller adds them) */
    for (i = Y_EN; i < Y_EN + GWI_NWA(s); ++i) out[i] = h6 * (k1[i] + GWI_R(2.0) * (k2[i] + k3[i]) + k4[i]);
    for (i = Y_X; i < ny; ++i) out[i] = y[i] + h6 * (k1[i] + GWI_R(2.0) * (k2[i] + k3[i]) + k4[i]);
    near |= stop && near_stop(s, out, h);
    if (near) return GWI_STEP_NEAR_STOP;
    return (sat[0] | sat[1] | sat[2] | sat[3]) != (sat[0] & sat[1] & sat[2] & sat[3]) ? GWI_STEP_SAT_SWITCH
                                                                                      : GWI_STEP_SMOOTH;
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
        gw_real bad = GWI_R(0.0);
        size_t mdamp, m, nrk = 1;
        int why;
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
        } else {
            ev = rk4(s, s->y, h, tau0, tau1, tau2, yn);
        }
        m = gwi_step_substeps(ev, s->nsub, mdamp, &why);
        if (why != GWI_WHY_NONE) {
            /* stiff contact, a saturation switch or stiff damping: redo the
             * step with substeps that resolve it (the contact's period, the
             * kink, or the damping's time constant) */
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
                for (i = Y_EN; i < Y_EN + GWI_NWA(s); ++i) {
                    gwi_acc_add(&yn[i], &lo[i - Y_EN], ys[i]);
                    ys[i] = yn[i];
                }
                for (; i < Y_X; ++i) ys[i] = yn[i];
                memcpy(yn, ys, ny * sizeof(gw_real));
            }
            sub = 1;
        }
        {
            /* NaN iff some yn[i] is not finite (independent partial sums) */
            gw_real b1 = GWI_R(0.0), b2 = GWI_R(0.0);
            for (i = 0; i < Y_EN; i += 2) {
                bad += yn[i] * GWI_R(0.0);
                if (i + 1 < Y_EN) b1 += yn[i + 1] * GWI_R(0.0);
            }
            for (i = Y_EN; i < Y_EN + GWI_NWA(s); ++i) b1 += yn[i] * GWI_R(0.0);
            for (i = Y_X; i < ny; ++i) b2 += yn[i] * GWI_R(0.0);
            bad += b1 + b2;
        }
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
            for (i = Y_EN; i < Y_EN + GWI_NWA(s); ++i) gwi_acc_add(&s->y[i], &s->wlo[i - Y_EN], yn[i]);
            memcpy(s->y + Y_X, yn + Y_X, (ny - Y_X) * sizeof(gw_real));
        }
        s->step_count++;
        wave_advance(s);
        if (why != GWI_WHY_NONE) gwi_stats_step(&s->stats, m, why, nrk + m);
    }
    return GW_OK;
}

gw_status gw_sim_set_moment(gw_sim *s, gw_real m)
{
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    if (!GWI_FINITE(m)) return GW_ENONFINITE;
    s->ext_moment = m;
    return GW_OK;
}

gw_status gw_sim_set_pto_torque(gw_sim *s, gw_real torque)
{
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    if (!GWI_FINITE(torque)) return GW_ENONFINITE;
    if (!s->has_gyro) return GW_ESTATE;
    s->ext_torque = torque;
    return GW_OK;
}

gw_status gw_sim_set_pto(gw_sim *s, const gw_pto_params *pto)
{
    gw_status st;
    gw_pto_params lp;
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    st = gwi_pto_params_in(&lp, pto);
    if (st != GW_OK) return st;
    if (!s->has_gyro) return GW_ESTATE;
    set_pto_gains(s, &lp);
    return GW_OK;
}

gw_status gw_sim_set_endstop(gw_sim *s, gw_real stiffness, gw_real damping)
{
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    if (!GWI_FINITE(stiffness) || !GWI_FINITE(damping)) return GW_ENONFINITE;
    if (!(stiffness > GWI_R(0.0)) || damping < GWI_R(0.0)) return GW_EINVAL;
    if (!s->has_gyro) return GW_ESTATE;
    s->stop_k = stiffness;
    s->stop_beta = damping;
    s->nsub = stop_substeps(s);
    return GW_OK;
}

gw_status gw_sim_get_endstop(const gw_sim *s, gw_real *stiffness, gw_real *damping,
                             gw_real *torque, gw_real *loss)
{
    gwi_aux aux;
    gw_real dy[GWI_NY_MAX];
    int sat = 0;
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    memset(&aux, 0, sizeof aux);
    if (s->has_gyro) rhs(s, s->y, moment_now(s), gwi_sin(s->y[Y_E]),
                        gwi_cos(s->y[Y_E]), dy, &aux, &sat);
    if (stiffness) *stiffness = s->stop_k;
    if (damping) *damping = s->stop_beta;
    if (torque) *torque = aux.stop_torque;
#ifndef GW_NO_ENERGY_AUDIT
    if (loss) *loss = s->y[Y_EN + W_STOP];
#else
    if (loss) *loss = GWI_R(0.0); /* no energy audit in this build */
#endif
    return GW_OK;
}

gw_status gw_sim_get_state(const gw_sim *s, gw_sim_state *out)
{
    gwi_aux aux;
    gw_real dy[GWI_NY_MAX];
    gw_real t, tau;
    int sat = 0;
    gw_sim_state o;
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    if (!out || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
    t = gwi_count_real(s->step_count) * s->dt;
    tau = moment_now(s);
    rhs(s, s->y, tau, gwi_sin(s->y[Y_E]), gwi_cos(s->y[Y_E]), dy, &aux, &sat);
    memset(&o, 0, sizeof o);
    o.t = t;
    o.pitch = s->y[Y_D];
    o.pitch_rate = s->y[Y_DD];
    o.precession = s->y[Y_E];
    o.precession_rate = s->y[Y_ED];
    o.spin_speed = s->has_gyro ? (s->spin_mode == GW_SPIN_FREE ? s->omega_held + s->y[Y_W] : s->omega_held)
                               : GWI_R(0.0);
    o.excitation_moment = tau;
    o.radiation_moment = aux.mu;
    /* moment of the gyro on the hull: (I_h + A_inf) delta'' = hull_force + gyro_moment */
    o.gyro_moment = s->has_gyro ? s->m0 * aux.pitch_acc - aux.hull_force : GWI_R(0.0);
    o.pto_torque = aux.pto_torque;
    o.pto_power = -aux.pto_torque * s->y[Y_ED];
    o.pto_damping_power = s->has_gyro ? aux.pto_damping * s->y[Y_ED] * s->y[Y_ED] : GWI_R(0.0);
    o.motor_torque = aux.motor_torque;
    return gwi_struct_out(out, &o, sizeof o);
}

gw_status gw_sim_get_energy(const gw_sim *s, gw_sim_energy *out)
{
    const gw_real *w;
    gw_sim_energy o;
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    if (!out || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
#ifdef GW_NO_ENERGY_AUDIT
    (void)w;
    (void)o;
    return GW_EUNSUP; /* firmware build without the energy audit */
#else
    w = s->y + Y_EN;
    memset(&o, 0, sizeof o);
    o.excitation_work = w[W_EXC];
    o.pto_energy = w[W_PTO];
    o.radiated_energy = w[W_RAD];
    o.damping_loss = w[W_LOSS];
    o.motor_work = w[W_MOT];
    o.mechanical_energy = mech_energy(s, s->y);
    o.drag_loss = w[W_DRAG];
    return gwi_struct_out(out, &o, sizeof o);
#endif
}

gw_status gw_sim_reset(gw_sim *s)
{
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    memcpy(s->y, s->y0, sizeof s->y);
    memset(s->wlo, 0, sizeof s->wlo);
    s->nwa = 0;
    audit_span(s, 0);
    s->step_count = 0;
    s->stopped = 0;
    memset(&s->stats, 0, sizeof s->stats);
    wave_sync(s);
    if (s->law_fn) s->restart = 1; /* the law source is told at the next step */
    else s->law = s->told;
    return GW_OK;
}

/* ------------------------------------------------------------------ */
/* controller, losses and electrical power                               */

gw_status gwi_sim_set_law_source(gw_sim *s, gwi_law_fn fn, void *user, const gw_pto_law *initial)
{
    gw_status st = gwi_sim_live(s);
    if (st != GW_OK) return st;
    if (!s->has_gyro) return GW_ESTATE;
    s->law_fn = fn;
    s->law_user = fn ? user : NULL;
    s->restart = 0;
    s->law = (fn && initial) ? *initial : s->told;
    return GW_OK;
}

gw_status gw_sim_set_pto_law(gw_sim *s, const gw_pto_law *law)
{
    gw_pto_law l;
    gw_status st = gwi_sim_live(s);
    if (st != GW_OK) return st;
    st = gwi_pto_law_in(&l, law);
    if (st != GW_OK) return st;
    if (!s->has_gyro) return GW_ESTATE;
    s->told = l;
    if (!s->law_fn) s->law = l;
    return GW_OK;
}

gw_status gw_sim_get_pto_law(const gw_sim *s, gw_pto_law *law)
{
    gw_status st = gwi_sim_live(s);
    if (st != GW_OK) return st;
    if (!law || gwi_struct_out_check(law) != GW_OK) return GW_EINVAL;
    return gwi_struct_out(law, &s->law, sizeof s->law);
}

gw_status gw_sim_set_losses(gw_sim *s, const gw_sim_loss_params *loss)
{
    gw_status st;
    gw_sim_loss_params ll;
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    st = gwi_loss_params_in(&ll, loss);
    if (st != GW_OK) return st;
    if (!s->has_gyro) return GW_ESTATE;
    gwi_loss_set(&s->loss, &ll);
    audit_span(s, 1);
    return GW_OK;
}

gw_status gw_sim_get_stats(const gw_sim *s, gw_step_stats *out)
{
    gw_status st = gwi_sim_live(s);
    if (st != GW_OK) return st;
    return gwi_stats_out(&s->stats, s->step_count, out);
}

gw_status gw_sim_set_quadratic_damping(gw_sim *s, gw_real b_q)
{
    gw_status st = gwi_sim_live(s);
    if (st != GW_OK) return st;
    if (!GWI_FINITE(b_q)) return GW_ENONFINITE;
    if (b_q < GWI_R(0.0)) return GW_EINVAL;
    s->bq = b_q;
    audit_span(s, 1);
    return GW_OK;
}

gw_status gw_sim_get_power(const gw_sim *s, gw_sim_power *out)
{
    gwi_aux aux;
    gw_real dy[GWI_NY_MAX];
    const gw_real *w;
    gw_sim_power o;
    int sat = 0;
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    if (!out || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
#ifdef GW_NO_ENERGY_AUDIT
    (void)aux;
    (void)dy;
    (void)w;
    (void)o;
    (void)sat;
    return GW_EUNSUP; /* firmware build without the energy audit */
#else
    memset(&aux, 0, sizeof aux);
    memset(dy, 0, sizeof dy);
    rhs(s, s->y, moment_now(s), gwi_sin(s->y[Y_E]), gwi_cos(s->y[Y_E]),
        dy, &aux, &sat);
    w = s->y + Y_EN;
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    o.pto_power = dy[Y_EN + W_PTO];
    o.generator_power = dy[Y_EN + W_GEN];
    o.motor_power = dy[Y_EN + W_MOT];
    o.motor_electrical_power = dy[Y_EN + W_MEL];
    o.friction_torque = aux.fric_torque;
    o.friction_power = dy[Y_EN + W_FRIC];
    o.net_electrical_power = o.generator_power - o.motor_electrical_power;
    o.pto_energy = w[W_PTO];
    o.generator_energy = w_gen(s);
    o.motor_work = w[W_MOT];
    o.motor_electrical_energy = w_mel(s);
    o.friction_loss = w[W_FRIC];
    o.net_electrical_energy = o.generator_energy - o.motor_electrical_energy;
    return gwi_struct_out(out, &o, sizeof o);
#endif
}

/* ------------------------------------------------------------------ */
/* test hooks (internal)                                                 */

gw_status gwi_sim_set_test_flags(gw_sim *s, unsigned flags)
{
    gw_status st = gwi_sim_live(s);
    if (st != GW_OK) return st;
    /* the test variant is a model of its own, chosen here once, so the
     * right-hand side tests no flags */
    if ((flags & GWI_SIM_TEST_ONE_SIDED_COS) && s->model == GW_GYRO_REDUCED)
        s->model = GWI_SIM_MODEL_ONE_SIDED_COS;
    else if (!(flags & GWI_SIM_TEST_ONE_SIDED_COS) && s->model == GWI_SIM_MODEL_ONE_SIDED_COS)
        s->model = GW_GYRO_REDUCED;
    return GW_OK;
}

int gwi_sim_radiation_modal(const gw_sim *s)
{
    if (gwi_sim_live(s) != GW_OK) return -1;
    return s->modal;
}

/* state snapshot hooks for sim_io.c (they need struct gw_sim) */
#include "sim/sim_snapshot.inc"
