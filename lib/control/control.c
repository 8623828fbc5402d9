/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * PTO controller: fixed PD or frequency tracking with the tuned-gimbal rule
 * k = I_eps w^2, c = H_eff^2/|Z_h(w)| (physics.md section 4, describing-
 * function H_eff = H 2 J1(eps0)/eps0), precession limiting by a damping
 * multiplier that grows as (|eps| - x0)^3, and torque/power saturation.
 * The frequency estimator measures half periods between zero crossings
 * (confirmed with hysteresis) of the pitch or precession rate, averages them
 * in a fixed ring buffer and low-pass filters the result; all filters are
 * first order with exact discretisation (alpha = 1 - exp(-dt/tau)), so any
 * sample rate works. Fixed-size object, no heap after creation, no I/O.
 */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "common/error_private.h"
#include "common/reason_private.h"
#include "control/control_internal.h"
#include "cummins/cummins_internal.h"
#include "gyro/gyro_internal.h"

#define GWI_CONTROL_MAGIC 0x67774331u /* "gwC1" */

/* Inlined into each caller (the per-tick path of gw_control_update is counted
 * on the Cortex-M4F, tools/m4count): the hint alone leaves two-caller helpers
 * out of line. */
#if defined(__GNUC__) && !defined(__OPTIMIZE_SIZE__)
#  define CTL_INLINE static inline __attribute__((always_inline))
#else
#  define CTL_INLINE static inline
#endif
/* first zero of J1: 2 J1(x)/x >= 0 below it */
#define GWI_J1_ZERO GWI_R(3.8317059702075123)

/*
 * The controller's clock. It never needs absolute time, only intervals (the
 * filter factors) and the times between zero crossings (the half periods),
 * so its stamps are kept where their differences stay exact: in the double
 * build a gw_real (its historical arithmetic, bit for bit); in the float
 * build a 32-bit count of whole seconds plus a float fraction in [0, 1),
 * the way the simulator keeps time (an integer step count; lib/engine), so a
 * half period measured after 30 days is as good as one measured after 30 s
 * (a float t has an ulp of 0.25 s at 30 days, above a 0.01 s tick after
 * 1.5 days). docs/embedding.md, "Long runs in float".
 */
#ifdef GW_USE_FLOAT
typedef struct gwi_stamp {
    uint32_t s; /* whole seconds, modulo 2^32 (136 years: differences stay exact) */
    gw_real f;  /* fraction, [0, 1) */
} gwi_stamp;
static const gwi_stamp stamp_zero = {0u, GWI_R(0.0)};
/* a + d, d >= 0 finite */
CTL_INLINE gwi_stamp stamp_add(gwi_stamp a, gw_real d)
{
    gw_real f = a.f + d;
    if (f >= GWI_R(1.0)) {
        if (f < GWI_R(2.0)) { /* a tick crossing a whole second */
            a.s += 1u;
            f -= GWI_R(1.0);
        } else if (f < GWI_R(2147483648.0)) { /* a longer interval */
            const uint32_t k = (uint32_t)f;       /* f > 0: truncation = floor, exact */
            a.s += k;
            f -= (gw_real)k;
        } else { /* 68 years or more in one interval: counted as 2^31 - 1 s */
            a.s += 2147483647u;
            f = GWI_R(0.0);
        }
    }
    a.f = f;
    return a;
}
/* a - b [s], |a - b| < 2^31 s (exact in its whole seconds) */
static inline gw_real stamp_diff(gwi_stamp a, gwi_stamp b)
{
    return (gw_real)(int32_t)(a.s - b.s) + (a.f - b.f);
}
#else
typedef gw_real gwi_stamp;
static const gwi_stamp stamp_zero = GWI_R(0.0);
static inline gwi_stamp stamp_add(gwi_stamp a, gw_real d) { return a + d; }
static inline gw_real stamp_diff(gwi_stamp a, gwi_stamp b) { return a - b; }
#endif

/* Everything that changes after creation (saved and restored by a failing
 * gw_control_update). */
typedef struct gwi_control_dyn {
    gw_pto_law law;
    int started, side, have_last; /* started first after the law (init_state) */
    gw_real t_last, s_prev;              /* t_last: the caller's last time stamp */
    gwi_stamp t_prev, t_up, t_dn, t_cross; /* the controller's clock (above) */
    gw_real rms2, amp2;
    size_t ring_n, ring_pos;
    gw_real w_est, w_f, df, zmag;
    unsigned long crossings, rejected;
    /* last: gw_control_update saves everything above and the one ring slot
     * an update can write (ring[ring_pos]), not the whole ring */
    gw_real ring[GW_CONTROL_MAX_HALF_PERIODS];
} gwi_control_dyn;
_Static_assert(offsetof(gwi_control_dyn, started) == sizeof(gw_pto_law), "init_state zeroes all after the law");

/* Pure functions of their inputs, cached so a steady tick skips them (the
 * same bits as recomputing): the filter factors 1 - exp(-dt/tau) of the last
 * dt, and the rule impedance at the last frequency it was evaluated at. */
typedef struct gwi_control_cache {
    gw_real dt, a_amp, a_rms, a_freq; /* dt < 0: empty */
    gw_real w, z, react;              /* w < 0: empty */
} gwi_control_cache;

struct gw_control {
    unsigned magic;
    const struct gw_control *self; /* == this object: a memcpy'd block is detected */
    int heap;
    gw_control_params p;
    /* plant constants */
    gw_real ieps, H, m_hull, bv, g;   /* m_hull = I_h + A_inf + I_a */
    int has_hull;
    gw_real k0, c0;                   /* gains after creation */
    gwi_control_cache cache;
    gwi_control_dyn d;
    /* last: the radiation model (1.2 KB in float) would put everything after
     * it beyond the +-1020 B reach of the FPU's load/store offsets (an extra
     * address add per access on the Cortex-M4F) */
    gwi_rad_blocks bl;                /* block structure of rad (found once) */
    gw_radiation rad;
};

_Static_assert(sizeof(gw_control) <= GW_CONTROL_WORKSPACE_BYTES, "GW_CONTROL_WORKSPACE_BYTES");

/* ------------------------------------------------------------------ */

gw_status gw_control_params_init(gw_control_params *p)
{
    if (!p) return GW_EINVAL;
    memset(p, 0, sizeof *p);
    p->struct_size = sizeof *p;
    p->mode = GW_CONTROL_FIXED;
    p->torque_max = (gw_real)INFINITY;
    p->power_max = (gw_real)INFINITY;
    p->precession_limit = (gw_real)INFINITY;
    p->limit_onset = GWI_R(0.7);
    p->limit_gain = GWI_R(50.0);
    p->source = GW_CONTROL_SOURCE_PITCH_RATE;
    p->omega_init = GWI_R(0.0);
    p->omega_min = GWI_R(0.2);
    p->omega_max = GWI_R(20.0);
    p->half_periods = 16;
    p->hysteresis = GWI_R(0.3);
    p->rms_time = GWI_R(5.0);
    p->frequency_time = GWI_R(5.0);
    p->amplitude_time = GWI_R(5.0);
    p->damping_scale = GWI_R(1.0);
    p->describing_function = 1;
    p->df_min = GWI_R(0.5);
    p->impedance_band = GWI_R(0.0);
    p->reactive_scale = GWI_R(0.0);
    return GW_OK;
}

#define CTL_BAD(st, field, reason) GWI_WHY(why, (st), "p." field, (reason))

/* The gw_real fields in check order (1: INFINITY accepted, NaN refused). */
#define CTL_REALS(X, A)                                                                             \
    X(A, stiffness, 0) X(A, damping, 0) X(A, torque_max, 1) X(A, power_max, 1) X(A, precession_limit, 1) \
    X(A, limit_onset, 0) X(A, limit_gain, 0) X(A, omega_init, 0) X(A, omega_min, 0) X(A, omega_max, 0)   \
    X(A, hysteresis, 0) X(A, rms_time, 0) X(A, frequency_time, 0) X(A, amplitude_time, 0)              \
    X(A, damping_scale, 0) X(A, df_min, 0) X(A, impedance_band, 0) X(A, reactive_scale, 0)
GWI_REAL_FIELDS(ctl_reals, gw_control_params, "p.", CTL_REALS);
_Static_assert(sizeof(gw_control_params) <= 256, "gwi_real_fields offsets");

/* The range checks of single gw_real fields, from a table (GWI_REAL_RANGES,
 * gw_internal.h), in check order in three runs between the checks of
 * other kinds. */
#define CTL_RANGES(X, A)                                                                   \
    X(A, damping, GWI_B_0, GWI_B_INF, "must be >= 0")                                     \
    X(A, torque_max, GWI_B_0 | GWI_B_X, GWI_B_INF, "must be > 0")                          \
    X(A, power_max, GWI_B_0 | GWI_B_X, GWI_B_INF, "must be > 0")                           \
    X(A, precession_limit, GWI_B_0 | GWI_B_X, GWI_B_INF, "must be > 0 or INFINITY")        \
    X(A, limit_onset, GWI_B_0, GWI_B_1 | GWI_B_X, "must be in [0, 1)")                     \
    X(A, limit_gain, GWI_B_0, GWI_B_INF, "must be >= 0")                                   \
    X(A, omega_min, GWI_B_0 | GWI_B_X, GWI_B_INF, "must be > 0")                           \
    /* run 2 (after omega_max and half_periods) */                                          \
    X(A, hysteresis, GWI_B_0, GWI_B_2, "must be in [0, 2]")                                \
    X(A, rms_time, GWI_B_0 | GWI_B_X, GWI_B_INF, "must be > 0")                            \
    X(A, frequency_time, GWI_B_0, GWI_B_INF, "must be >= 0")                               \
    X(A, amplitude_time, GWI_B_0 | GWI_B_X, GWI_B_INF, "must be > 0")                      \
    X(A, damping_scale, GWI_B_0 | GWI_B_X, GWI_B_INF, "must be > 0")                       \
    /* run 3 (after describing_function) */                                                 \
    X(A, df_min, GWI_B_0 | GWI_B_X, GWI_B_1, "must be in (0, 1]")                          \
    X(A, impedance_band, GWI_B_0, GWI_B_09, "must be in [0, 0.9]")                         \
    X(A, reactive_scale, GWI_B_0, GWI_B_1, "must be in [0, 1]")
GWI_REAL_RANGES(ctl_ranges, gw_control_params, "p.", CTL_RANGES);
enum { CTL_RUN2 = 7, CTL_RUN3 = 12, CTL_NRANGES = 15 };
_Static_assert(sizeof ctl_ranges_r / sizeof ctl_ranges_r[0] == CTL_NRANGES, "ctl_ranges runs");

/* Written once: gw_control_params_check passes why NULL, _check_reason the
 * caller's. Fields are named relative to the argument p ("p.damping"). */
static gw_status control_validate(const gw_control_params *p, gw_reason *why)
{
    if (p->mode != GW_CONTROL_FIXED && p->mode != GW_CONTROL_TRACKING)
        return CTL_BAD(GW_EINVAL, "mode", "must be GW_CONTROL_FIXED or GW_CONTROL_TRACKING");
    if (p->source != GW_CONTROL_SOURCE_PITCH_RATE && p->source != GW_CONTROL_SOURCE_PRECESSION_RATE)
        return CTL_BAD(GW_EINVAL, "source",
                       "must be GW_CONTROL_SOURCE_PITCH_RATE or GW_CONTROL_SOURCE_PRECESSION_RATE");
    GWI_TRY(gwi_check_reals(p, &ctl_reals, why));
    GWI_TRY(gwi_check_ranges(p, &ctl_ranges, 0, CTL_RUN2, why));
    if (!(p->omega_max > p->omega_min)) return CTL_BAD(GW_EINVAL, "omega_max", "must be > p.omega_min");
    if (p->half_periods < 2 || p->half_periods > GW_CONTROL_MAX_HALF_PERIODS || (p->half_periods & 1u))
        return CTL_BAD(GW_EINVAL, "half_periods", "must be even, 2..GW_CONTROL_MAX_HALF_PERIODS");
    GWI_TRY(gwi_check_ranges(p, &ctl_ranges, CTL_RUN2, CTL_RUN3, why));
    if (p->describing_function != 0 && p->describing_function != 1)
        return CTL_BAD(GW_EINVAL, "describing_function", "must be 0 or 1");
    GWI_TRY(gwi_check_ranges(p, &ctl_ranges, CTL_RUN3, CTL_NRANGES, why));
    if (p->mode == GW_CONTROL_TRACKING &&
        (!(p->omega_init >= p->omega_min) || !(p->omega_init <= p->omega_max)))
        return CTL_BAD(GW_EINVAL, "omega_init", "must be in [p.omega_min, p.omega_max] in GW_CONTROL_TRACKING");
    return GW_OK;
}

#undef CTL_BAD

/* Copy of the caller's set (any accepted struct_size) over the defaults, validated. */
static gw_status control_params_in(gw_control_params *dst, const gw_control_params *src, gw_reason *why)
{
    (void)gw_control_params_init(dst); /* NULL: GW_EINVAL, nothing written */
    GWI_TRY(GWI_PARAMS_IN(dst, src, GWI_LAYOUT_SAME(gw_control_params), why, "p", "p.struct_size",
                          "must be sizeof(gw_control_params) (set by gw_control_params_init)"));
    return control_validate(dst, why);
}

gw_status gw_control_params_check(const gw_control_params *p)
{
    gw_control_params tmp;
    return control_params_in(&tmp, p, NULL);
}

gw_status gw_control_params_check_reason(const gw_control_params *p, gw_reason *why)
{
    gwi_why_clear(why);
    gw_control_params tmp;
    return control_params_in(&tmp, p, why);
}

/* The caller's control and gyro sets copied (any accepted struct_size) and
 * validated. The hull's (1.2 KB in float, 2.3 KB in double: its radiation
 * model) is validated where it is, not copied onto the stack: its one
 * accepted layout is the current one, so a copy would hold the caller's bits
 * (gwi_hull_params_check_why). */
typedef struct ctl_in {
    gw_control_params p;
    gw_gyro_params gyro;
} ctl_in;

/* The gyro and hull sets are checked by their modules (lib/gyro,
 * lib/cummins), which name the field ("gyro.spin_speed", "hull.inertia"). */
static gw_status check_all(const gw_control_params *p, const gw_hull_params *hull,
                           const gw_gyro_params *gyro, ctl_in *in, gw_reason *why)
{
    GWI_TRY(control_params_in(&in->p, p, why));
    GWI_TRY(gwi_gyro_params_in_why(&in->gyro, gyro, why));
    if (hull) {
        GWI_TRY(gwi_hull_params_check_why(hull, why));
    } else if (in->p.mode == GW_CONTROL_TRACKING) {
        return GWI_WHY(why, GW_EINVAL, "hull", "must not be NULL in GW_CONTROL_TRACKING");
    }
    return GW_OK;
}

gw_status gw_control_workspace_size(const gw_control_params *p, const gw_hull_params *hull,
                                    const gw_gyro_params *gyro, size_t *bytes)
{
    ctl_in in;
    if (!bytes) return GW_EINVAL;
    GWI_TRY(check_all(p, hull, gyro, &in, NULL));
    *bytes = sizeof(gw_control);
    return GW_OK;
}

/* The inertia the hull carries with it: I_h + A_inf + the gyro's about the
 * pitch axis (m_hull). */
CTL_INLINE gw_real hull_mass(const gw_hull_params *hull, const gw_gyro_params *gyro)
{
    return hull->inertia + hull->a_inf + gyro->transverse_inertia + gyro->gimbal_inertia[1];
}

/* |Z_h(w)| and *xh = Im Z_h (gwi_hull_impedance) of a validated radiation
 * model rad with its blocks bl, carried inertia m, damping bv, restoring g:
 * the controller's (rule_impedance) or, before any controller exists, the
 * caller's sets (gw_control_check_reason). */
CTL_INLINE gw_status hull_impedance(const gw_radiation *rad, const gwi_rad_blocks *bl, gw_real m, gw_real bv,
                                    gw_real g, gw_real w, gw_real *mag, gw_real *xh)
{
    gw_real re, im, z;
    GWI_TRY(gwi_hull_impedance(rad, bl, m, bv, g, w, &re, &im));
    z = gwi_hypot(re, im);
    if (!GWI_FINITE(z) || !(z > GWI_R(0.0))) return GW_ESING;
    *mag = z;
    *xh = im;
    return GW_OK;
}

/* The spin's angular momentum H = J Omega of a validated gyro set into *H;
 * GW_ENONFINITE when H^2 overflows (what creation refuses beyond the
 * checks, and check_reason reports). */
CTL_INLINE gw_status spin_momentum(const gw_gyro_params *gyro, gw_real *H)
{
    *H = gyro->spin_inertia * gyro->spin_speed;
    return GWI_FINITE(*H * *H) ? GW_OK : GW_ENONFINITE;
}

/* The rule's samples of band b about w: w_j = w (1 + b j/2), j = -n..n,
 * n = rule_n(b) (one sample, w, for band 0). */
CTL_INLINE int rule_n(gw_real b) { return b > GWI_R(0.0) ? 2 : 0; }
CTL_INLINE gw_real rule_w(gw_real w, gw_real b, int j) { return w * (GWI_R(1.0) + GWI_R(0.5) * b * (gw_real)j); }

/* The rule's impedance at w: |Z_h(w)| (band 0), or the RMS of |Z_h| at the
 * 5 samples w_j = w (1 + b j/2), j = -2..2 (for a flat band, the resistive
 * load H^2/c that maximises the summed linear power is near this RMS).
 * *react receives mean(w_j X_h(w_j)/|Z_h(w_j)|^2), the conjugate-optimum
 * reactive term of physics.md section 4 averaged over the same samples.
 * It fails (the status of the first failing sample) exactly where
 * rule_check does. */
static gw_status rule_impedance(const gw_control *c, gw_real w, gw_real *mag, gw_real *react)
{
    const gw_real b = c->p.impedance_band;
    gw_real z, x, z2 = GWI_R(0.0), r = GWI_R(0.0);
    int j, n = rule_n(b);
    for (j = -n; j <= n; ++j) {
        gw_real wj = rule_w(w, b, j);
        GWI_TRY(hull_impedance(&c->rad, &c->bl, c->m_hull, c->bv, c->g, wj, &z, &x));
        z2 += z * z;
        r += wj * x / (z * z);
    }
    *mag = n ? gwi_sqrt(z2 / (gw_real)(2 * n + 1)) : z;
    *react = r / (gw_real)(2 * n + 1);
    return GW_OK;
}

/* Would rule_impedance at p->omega_init fail for a controller created from
 * these validated sets (TRACKING, hull not NULL)? Its samples, evaluated
 * from the caller's sets where they are (no scratch controller): its
 * status. */
static gw_status rule_check(const gw_control_params *p, const gw_hull_params *hull, const gw_gyro_params *gyro)
{
    gwi_rad_blocks bl;
    gw_real z, x;
    const gw_real m = hull_mass(hull, gyro), b = p->impedance_band;
    int j, n = rule_n(b);
    gwi_radiation_blocks(&hull->radiation, &bl);
    for (j = -n; j <= n; ++j)
        GWI_TRY(hull_impedance(&hull->radiation, &bl, m, hull->linear_damping, hull->restoring,
                               rule_w(p->omega_init, b, j), &z, &x));
    return GW_OK;
}

/* Tuned gains at w for the effective ratio he = H_eff. One copy in a size
 * build (gcc -Os would inline it into both callers, +44 B float). */
#if defined(__GNUC__) && defined(__OPTIMIZE_SIZE__)
__attribute__((noinline))
#endif
static void tuned_gains(const gw_control *c, gw_real w, gw_real he, gw_real z, gw_real react,
                        gw_real *k, gw_real *cd)
{
    gw_real kk = c->ieps * w * w;
    if (c->p.reactive_scale > GWI_R(0.0)) {
        kk -= c->p.reactive_scale * he * he * react;
        if (kk < GWI_R(0.0)) kk = GWI_R(0.0);
    }
    *k = kk;
    *cd = c->p.damping_scale * he * he / z;
}

/* Describing-function factor for amplitude a, bounded below by df_min. */
static gw_real df_of(const gw_control *c, gw_real a)
{
    gw_real f = GWI_R(0.0);
    if (!c->p.describing_function) return GWI_R(1.0);
    if (a < GWI_J1_ZERO) f = gwi_df_ratio(a);
    return f > c->p.df_min ? f : c->p.df_min;
}

/* Tuned gains at the filtered frequency and amplitude; keeps the old gains
 * if |Z_h| is singular there. */
static void retune(gw_control *c)
{
    gw_real z, r;
    if (c->cache.w == c->d.w_f) {
        z = c->cache.z;
        r = c->cache.react;
    } else {
        if (rule_impedance(c, c->d.w_f, &z, &r) != GW_OK) return;
        c->cache.w = c->d.w_f;
        c->cache.z = z;
        c->cache.react = r;
    }
    c->d.zmag = z;
    tuned_gains(c, c->d.w_f, c->H * c->d.df, z, r, &c->d.law.stiffness, &c->d.law.damping);
}

static void init_state(gw_control *c)
{
    const gw_control_params *p = &c->p;
    /* everything after the law zero (flags, counts, sums, the ring; the
     * stamps: stamp_zero is all bits zero), then the rest */
    memset(&c->d.started, 0, sizeof c->d - offsetof(gwi_control_dyn, started));
    c->d.df = GWI_R(1.0);
    c->d.law.stiffness = c->k0;
    c->d.law.damping = c->c0;
    c->d.w_est = c->d.w_f = p->mode == GW_CONTROL_TRACKING ? p->omega_init : GWI_R(0.0);
    if (p->mode == GW_CONTROL_TRACKING) {
        gw_real r;
        (void)rule_impedance(c, c->d.w_f, &c->d.zmag, &r);
    } else {
        c->d.zmag = GWI_R(0.0);
    }
}

gw_status gw_control_init_static(const gw_control_params *p, const gw_hull_params *hull,
                                 const gw_gyro_params *gyro, void *mem, size_t bytes,
                                 gw_control **out)
{
    gw_status st;
    gw_control *c;
    gw_real ieps, H, z = GWI_R(0.0), r = GWI_R(0.0);
    if (!mem || !out) return GW_EINVAL;
    if (((uintptr_t)mem & (uintptr_t)(GW_CONTROL_ALIGN - 1)) != 0) return GW_EINVAL;
    ctl_in in;
    GWI_TRY(st = check_all(p, hull, gyro, &in, NULL));
    p = &in.p;
    gyro = &in.gyro; /* hull: the caller's set, validated where it is (check_all) */
    if (bytes < sizeof(gw_control)) return GW_ENOMEM;
    ieps = gyro->transverse_inertia + gyro->gimbal_inertia[0];
    GWI_TRY(spin_momentum(gyro, &H));

    c = (gw_control *)mem;
    memset(c, 0, sizeof *c);
    c->p = *p;
    c->cache.dt = c->cache.w = GWI_R(-1.0);
    c->ieps = ieps;
    c->H = H;
    if (hull) {
        c->has_hull = 1;
        c->m_hull = hull_mass(hull, gyro);
        c->bv = hull->linear_damping;
        c->g = hull->restoring;
        c->rad = hull->radiation;
        gwi_radiation_blocks(&c->rad, &c->bl);
    }
    (void)gw_pto_law_init(&c->d.law);
    c->d.law.stiffness = p->stiffness;
    c->d.law.damping = p->damping;
    c->d.law.torque_max = p->torque_max;
    c->d.law.power_max = p->power_max;
    if (p->precession_limit < (gw_real)INFINITY) {
        c->d.law.limit_onset = p->limit_onset * p->precession_limit;
        c->d.law.limit_angle = p->precession_limit;
        gwi_pto_law_derive(&c->d.law); /* limit_inv_span = 1 / (L - x0) */
        c->d.law.limit_gain = p->limit_gain;
    }
    if (p->mode == GW_CONTROL_TRACKING) {
        c->d.w_f = p->omega_init;
        st = rule_impedance(c, p->omega_init, &z, &r);
        if (st != GW_OK) {
            memset(c, 0, sizeof *c);
            return st;
        }
        tuned_gains(c, p->omega_init, H, z, r, &c->k0, &c->c0);
    } else {
        c->k0 = p->stiffness;
        c->c0 = p->damping;
    }
    init_state(c);
    c->magic = GWI_CONTROL_MAGIC;
    c->self = c;
    *out = c;
    return GW_OK;
}

gw_status gw_control_create(const gw_control_params *p, const gw_hull_params *hull,
                            const gw_gyro_params *gyro, gw_control **out)
{
    gw_status st;
    void *mem;
    gw_control *c = NULL;
    ctl_in in;
    if (!out) return GW_EINVAL;
    GWI_TRY(st = check_all(p, hull, gyro, &in, NULL));
    if (!GWI_HAVE_HEAP) return GW_EUNSUP; /* GW_NO_HEAP build: use gw_control_init_static */
    mem = gwi_malloc(sizeof(gw_control));
    if (!mem) return GW_ENOMEM;
    st = gw_control_init_static(p, hull, gyro, mem, sizeof(gw_control), &c);
    if (st != GW_OK) {
        gwi_free(mem);
        return st;
    }
    c->heap = 1;
    *out = c;
    return GW_OK;
}

gw_status gw_control_check_reason(const gw_control_params *p, const gw_hull_params *hull,
                                  const gw_gyro_params *gyro, gw_reason *why)
{
    gw_status st;
    gw_real H;
    ctl_in in;
    gwi_why_clear(why);
    GWI_TRY(st = check_all(p, hull, gyro, &in, why));
    /* what creation computes beyond the checks (gw_control_init_static),
     * from the validated sets: no scratch controller */
    if (spin_momentum(&in.gyro, &H) != GW_OK)
        return GWI_WHY(why, GW_ENONFINITE, "gyro.spin_speed", "H = spin_inertia spin_speed so large that H^2 overflows");
    /* TRACKING: hull is not NULL (check_all) */
    if (in.p.mode == GW_CONTROL_TRACKING && (st = rule_check(&in.p, hull, &in.gyro)) != GW_OK)
        return GWI_WHY(why, st, "p.omega_init", "|Z_h| of the hull is 0 or not finite there");
    if (!GWI_HAVE_HEAP)
        return GWI_WHY(why, GW_EUNSUP, "gw_control_create", "GW_NO_HEAP build: use gw_control_init_static");
    return GW_OK;
}

gw_status gwi_control_live(const gw_control *c)
{
    if (!c) return GW_EINVAL;
    return (c->magic == GWI_CONTROL_MAGIC && c->self == c) ? GW_OK : GW_ESTATE;
}

void gw_control_free(gw_control *c)
{
    if (gwi_control_live(c) != GW_OK || !c->heap) return;
    c->magic = 0;
    c->self = NULL;
    gwi_free(c);
}

gw_status gw_control_reset(gw_control *c)
{
    GWI_TRY(gwi_control_live(c));
    init_state(c);
    return GW_OK;
}

const gw_pto_law *gwi_control_law_get(const gw_control *c) { return &c->d.law; }

/* ------------------------------------------------------------------ */
/* adaptation                                                          */

static gw_real lp_alpha(gw_real dt, gw_real tau)
{
    if (!(tau > GWI_R(0.0))) return GWI_R(1.0);
    return GWI_R(1.0) - gwi_exp(-dt / tau);
}

/* A confirmed crossing at time tc: the half period since the previous one
 * enters the ring when it is inside the accepted band. */
static void crossing(gw_control *c, gwi_stamp tc)
{
    c->d.crossings++;
    if (c->d.have_last) {
        gw_real hp = stamp_diff(tc, c->d.t_cross);
        if (hp >= ((gw_real)GWI_M_PI) / c->p.omega_max && hp <= ((gw_real)GWI_M_PI) / c->p.omega_min) {
            c->d.ring[c->d.ring_pos] = hp;
            c->d.ring_pos = (c->d.ring_pos + 1) % c->p.half_periods;
            if (c->d.ring_n < c->p.half_periods) c->d.ring_n++;
        } else {
            c->d.rejected++;
        }
    }
    c->d.t_cross = tc;
    c->d.have_last = 1;
}

/* One sample at clock stamp now, dt after the previous one (0 on the
 * first); t is the caller's stamp, kept for its monotonicity check. The
 * inputs are checked by the callers. */
CTL_INLINE void adapt(gw_control *c, gw_real t, gwi_stamp now, gw_real dt, gw_real eps, gw_real eps_dot,
                  gw_real pitch_rate)
{
    const int track = c->p.mode == GW_CONTROL_TRACKING;
    const gw_real s = c->p.source == GW_CONTROL_SOURCE_PITCH_RATE ? pitch_rate : eps_dot;
    gw_real a;
    if (dt != c->cache.dt) {
        c->cache.dt = dt;
        c->cache.a_amp = lp_alpha(dt, c->p.amplitude_time);
        c->cache.a_rms = lp_alpha(dt, c->p.rms_time);
        c->cache.a_freq = lp_alpha(dt, c->p.frequency_time);
    }

    /* precession amplitude eps0 = sqrt(2) RMS(eps) */
    a = c->cache.a_amp;
    c->d.amp2 += a * (eps * eps - c->d.amp2);

    if (track) {
        gw_real h;
        unsigned long ring_before = c->d.crossings - c->d.rejected;
        int ring_changed;
        a = c->cache.a_rms;
        c->d.rms2 += a * (s * s - c->d.rms2);
        if (c->d.started) {
            /* candidate zero crossings, linearly interpolated */
            if (c->d.s_prev < GWI_R(0.0) && s >= GWI_R(0.0))
                c->d.t_up = stamp_add(c->d.t_prev, dt * (-c->d.s_prev) / (s - c->d.s_prev));
            else if (c->d.s_prev >= GWI_R(0.0) && s < GWI_R(0.0))
                c->d.t_dn = stamp_add(c->d.t_prev, dt * c->d.s_prev / (c->d.s_prev - s));
            h = c->p.hysteresis * gwi_sqrt(c->d.rms2);
            if (c->d.side <= 0 && s > h) {
                if (c->d.side < 0) crossing(c, c->d.t_up);
                c->d.side = 1;
            } else if (c->d.side >= 0 && s < -h) {
                if (c->d.side > 0) crossing(c, c->d.t_dn);
                c->d.side = -1;
            }
        }
        ring_changed = c->d.crossings - c->d.rejected != ring_before;
        if (c->d.ring_n >= 2 && ring_changed) {
            gw_real sum = GWI_R(0.0);
            size_t i;
            for (i = 0; i < c->d.ring_n; ++i) sum += c->d.ring[i];
            c->d.w_est = ((gw_real)GWI_M_PI) * (gw_real)c->d.ring_n / sum;
        }
        a = c->cache.a_freq;
        c->d.w_f += a * (c->d.w_est - c->d.w_f);
        c->d.df = df_of(c, gwi_sqrt(GWI_R(2.0) * c->d.amp2));
        retune(c);
    }
    c->d.s_prev = track ? s : GWI_R(0.0);
    c->d.t_prev = now;
    c->d.t_last = t;
    c->d.started = 1;
}

/* One sample, checked: by the caller's stamp t (by_dt 0: dt = t - the
 * previous t) or by the interval dt (by_dt 1; t recorded, must not
 * decrease). Inlined into each caller on a host, one copy under -Os. */
CTL_INLINE gw_status adapt_in(gw_control *c, int by_dt, gw_real t, gw_real dt, gw_real eps, gw_real eps_dot,
                              gw_real pitch_rate)
{
    const int track = c->p.mode == GW_CONTROL_TRACKING;
    const gw_real s = c->p.source == GW_CONTROL_SOURCE_PITCH_RATE ? pitch_rate : eps_dot;
    gwi_stamp now;
    if (!GWI_FINITE(eps) || !GWI_FINITE(eps_dot) || (track && !GWI_FINITE(s)) || !GWI_FINITE(t) ||
        !GWI_FINITE(dt))
        return GW_ENONFINITE;
    if (by_dt) {
        if (c->d.started && (!(dt > GWI_R(0.0)) || t < c->d.t_last)) return GW_EINVAL;
    } else {
        if (c->d.started && !(t > c->d.t_last)) return GW_EINVAL;
        dt = t - c->d.t_last;
    }
    if (!c->d.started) dt = GWI_R(0.0);
#ifndef GW_USE_FLOAT
    if (!by_dt) now = t; /* the historical arithmetic: stamps are the caller's times */
    else
#endif
        now = c->d.started ? stamp_add(c->d.t_prev, dt) : stamp_zero;
    adapt(c, t, now, dt, eps, eps_dot, pitch_rate);
    return GW_OK;
}

gw_status gwi_control_adapt(gw_control *c, gw_real t, gw_real eps, gw_real eps_dot, gw_real pitch_rate)
{
    return adapt_in(c, 0, t, GWI_R(0.0), eps, eps_dot, pitch_rate);
}

gw_status gwi_control_adapt_dt(gw_control *c, gw_real t, gw_real dt, gw_real eps, gw_real eps_dot,
                               gw_real pitch_rate)
{
    return adapt_in(c, 1, t, dt, eps, eps_dot, pitch_rate);
}

/* gw_control_update and _update_dt: adapt (by t, or by dt when by_dt), then
 * the law at (eps, eps_dot); on failure the controller is as before. */
CTL_INLINE gw_status update(gw_control *c, int by_dt, gw_real t, gw_real dt, gw_real eps, gw_real eps_dot,
                        gw_real pitch_rate, gw_real *torque)
{
    gwi_control_dyn save; /* all but the ring, and the one slot an update can write */
    gw_real ceff, T, slot;
    size_t pos;
    int sat = 0;
    gw_status st;
    GWI_TRY(st = gwi_control_live(c));
    if (!torque) return GW_EINVAL;
    memcpy(&save, &c->d, offsetof(gwi_control_dyn, ring));
    pos = c->d.ring_pos;
    slot = c->d.ring[pos];
    st = adapt_in(c, by_dt, by_dt ? (c->d.started ? c->d.t_last + dt : GWI_R(0.0)) : t, dt, eps, eps_dot,
                  pitch_rate);
    if (st == GW_OK) {
        T = GWI_PTO_LAW_EVAL_COLD(&c->d.law, eps, eps_dot, &ceff, &sat);
        if (!GWI_FINITE(T)) st = GW_ENONFINITE;
    }
    if (st != GW_OK) {
        memcpy(&c->d, &save, offsetof(gwi_control_dyn, ring));
        c->d.ring[pos] = slot;
        return st;
    }
    *torque = T;
    return GW_OK;
}

gw_status gw_control_update(gw_control *c, gw_real t, gw_real eps, gw_real eps_dot,
                            gw_real pitch_rate, gw_real *torque)
{
    return update(c, 0, t, GWI_R(0.0), eps, eps_dot, pitch_rate, torque);
}

gw_status gw_control_update_dt(gw_control *c, gw_real dt, gw_real eps, gw_real eps_dot,
                               gw_real pitch_rate, gw_real *torque)
{
    return update(c, 1, GWI_R(0.0), dt, eps, eps_dot, pitch_rate, torque);
}

gw_status gw_control_torque(const gw_control *c, gw_real eps, gw_real eps_dot, gw_real *torque)
{
    gw_real ceff, T;
    int sat = 0;
    GWI_TRY(gwi_control_live(c));
    if (!torque) return GW_EINVAL;
    if (!GWI_FINITE(eps) || !GWI_FINITE(eps_dot)) return GW_ENONFINITE;
    T = GWI_PTO_LAW_EVAL_COLD(&c->d.law, eps, eps_dot, &ceff, &sat);
    if (!GWI_FINITE(T)) return GW_ENONFINITE;
    *torque = T;
    return GW_OK;
}

gw_status gw_control_get_status(const gw_control *c, gw_control_status *out)
{
    gw_control_status o;
    GWI_TRY(gwi_control_live(c));
    if (!out || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    o.omega_estimate = c->d.w_est;
    o.omega_filtered = c->d.w_f;
    o.precession_amplitude = gwi_sqrt(GWI_R(2.0) * c->d.amp2);
    o.describing_factor = c->p.mode == GW_CONTROL_TRACKING ? c->d.df : GWI_R(1.0);
    o.stiffness = c->d.law.stiffness;
    o.damping = c->d.law.damping;
    o.impedance = c->d.zmag;
    o.half_periods = c->d.ring_n;
    o.crossings = c->d.crossings;
    o.rejected = c->d.rejected;
    return gwi_struct_out(out, &o, sizeof o);
}
