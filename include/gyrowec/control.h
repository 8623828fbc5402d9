/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file control.h
 * @brief PTO controller for regular and irregular seas: fixed PD, online
 *        frequency tracking with the tuned-gimbal rule and its
 *        describing-function correction, precession limiting, torque and
 *        power saturation (runtime tier).
 *
 * The controller sets the torque on the precession axis from the measured
 * precession angle eps [rad] and rate eps' [rad/s] (and the pitch rate when
 * it is measured). Its torque law, a function of (eps, eps') with gains
 * that change only at update calls, is (docs/control.md):
 *
 *   c(eps)  = c (1 + g_L s(|eps|)),  s(x) = max(0, (x - x0)/(L - x0))^3,
 *             x0 = limit_onset L      (s = 0 when L = INFINITY)
 *   T_raw   = -k eps - c(eps) eps'
 *   T_1     = clamp(T_raw, -torque_max, torque_max)
 *   T       = T_1, or sign(T_1) power_max / |eps'| when |T_1 eps'| > power_max
 *
 * Modes:
 * - GW_CONTROL_FIXED: k = stiffness, c = damping (today's PD law).
 * - GW_CONTROL_TRACKING: the dominant frequency w is estimated online from
 *   the zero crossings (with hysteresis) of the pitch rate or the precession
 *   rate, averaged over a ring of half periods, then low-pass filtered; the
 *   gains follow the tuned-gimbal rule of physics.md section 4,
 *     k = I_eps w^2,   c = damping_scale H_eff^2 / |Z_h(w)|
 *   (irregular-sea variant: |Z_h| as an RMS over a band around w, and k
 *   lowered by a fraction of the conjugate-optimum reactive term; see
 *   impedance_band and reactive_scale),
 *     H_eff = H 2 J1(eps0)/eps0 (describing function gw_gyro_df_ratio, eps0
 *             the measured precession amplitude, factor bounded below by df_min),
 *   with Z_h(w) = jw(I_h + A_inf + I + I_gy) + K(jw) + b_v + G/(jw) from a
 *   copy of the hull parameters taken at creation.
 *
 * Use alone (firmware): call gw_control_update() once per sample; it adapts
 * and returns the torque. Use in the simulator: gw_sim_set_controller() (sim.h);
 * the simulator adapts once per step from the state at the step start and
 * evaluates the law at every RK4 stage.
 *
 * Memory (zstd static mode): gw_control_create() = malloc +
 * gw_control_init_static(); the object has a fixed size (bounded ring
 * buffer); nothing allocates after creation.
 * @note Threads: one gw_control belongs to one thread at a time; different
 *       controllers run concurrently. No I/O, libm only.
 */
#ifndef GYROWEC_CONTROL_H
#define GYROWEC_CONTROL_H

#include "common.h"
#include "cummins.h"
#include "gyro.h"
#include "pto.h"
#include "sim.h"
#include "body.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Controller mode. */
typedef enum gw_control_mode {
    GW_CONTROL_FIXED = 0,    /**< fixed PD: k = stiffness, c = damping */
    GW_CONTROL_TRACKING = 1  /**< frequency tracking with the tuned-gimbal rule */
} gw_control_mode;

/** Signal whose zero crossings give the frequency estimate (TRACKING). */
typedef enum gw_control_source {
    GW_CONTROL_SOURCE_PITCH_RATE = 0,      /**< the hull pitch rate (default) */
    GW_CONTROL_SOURCE_PRECESSION_RATE = 1  /**< the precession rate (no pitch sensor needed) */
} gw_control_source;

/** Largest number of half periods the estimator can average. */
#define GW_CONTROL_MAX_HALF_PERIODS 64

/** Controller parameters; fill with gw_control_params_init(). */
typedef struct gw_control_params {
    size_t struct_size;          /**< sizeof(gw_control_params), set by init */
    gw_control_mode mode;        /**< default GW_CONTROL_FIXED */
    gw_real stiffness;           /**< k of FIXED mode [N m/rad], finite; default 0 */
    gw_real damping;             /**< c of FIXED mode [N m s/rad], >= 0; default 0 */
    gw_real torque_max;          /**< |T| rating [N m], > 0; default INFINITY */
    gw_real power_max;           /**< |T eps'| rating [W], > 0; default INFINITY */
    gw_real precession_limit;    /**< allowed |eps| L [rad], > 0; default INFINITY (no limiting) */
    gw_real limit_onset;         /**< x0 / L, in [0, 1); default 0.7 */
    gw_real limit_gain;          /**< g_L: damping multiplier growth at |eps| = L, >= 0; default 50 */
    /* TRACKING */
    gw_control_source source;    /**< default GW_CONTROL_SOURCE_PITCH_RATE */
    gw_real omega_init;          /**< initial frequency estimate [rad/s], > 0 (required for
                                      TRACKING; default 0 = unset) */
    gw_real omega_min;           /**< accepted frequency band [rad/s]: half periods outside
                                      [pi/omega_max, pi/omega_min] are rejected; default 0.2 */
    gw_real omega_max;           /**< default 20 */
    size_t half_periods;         /**< ring length N, even, 2..GW_CONTROL_MAX_HALF_PERIODS;
                                      default 16 (8 periods) */
    gw_real hysteresis;          /**< crossing confirmed when the signal passes
                                      +- hysteresis x its running RMS, in [0, 2]; default 0.3 */
    gw_real rms_time;            /**< time constant of the signal's running RMS [s], > 0; default 5 */
    gw_real frequency_time;      /**< time constant of the frequency low-pass [s], >= 0; default 5 */
    gw_real amplitude_time;      /**< time constant of the precession-amplitude estimate
                                      eps0 = sqrt(2) RMS(eps) [s], > 0; default 5 */
    gw_real damping_scale;       /**< multiplies the tuned c, > 0; default 1 */
    int describing_function;     /**< 1: use H_eff (default), 0: H */
    gw_real df_min;              /**< lower bound of 2 J1(eps0)/eps0, in (0, 1]; default 0.5; the factor is df_min
                                      itself for eps0 past J1's first zero, 3.83 rad */
    /* TRACKING, irregular-sea rule (docs/control.md sections 2 and 7); both 0 = the
       tuned-gimbal rule above. Measured on the paper's AUV in JONSWAP seas:
       impedance_band = 0.3 with reactive_scale = 0.5. */
    gw_real impedance_band;      /**< b in [0, 0.9]: Z_h is sampled at the 5 frequencies
                                      w (1 + b j/2), j = -2..2; c uses the RMS of |Z_h| over
                                      them instead of |Z_h(w)|; default 0 (at w only) */
    gw_real reactive_scale;      /**< kappa in [0, 1]: fraction of the conjugate-optimum
                                      stiffness correction, k = I_eps w^2 - kappa H_eff^2
                                      mean(w_j X_h(w_j)/|Z_h(w_j)|^2) over the same samples,
                                      bounded below by 0; default 0 (k = I_eps w^2) */
} gw_control_params;

/**
 * @brief Fill p with defaults (FIXED, k = c = 0, no ratings, no limit; the
 *        tracking defaults listed on each field).
 * @return GW_OK; GW_EINVAL (p NULL).
 */
GW_API gw_status gw_control_params_init(gw_control_params *p);

/**
 * @brief Check a controller parameter set in full.
 * @return GW_OK; GW_EINVAL (NULL, wrong struct_size, unknown enum, a value
 *         out of its documented range, omega_init unset in TRACKING);
 *         GW_ENONFINITE (NaN anywhere, or an infinite value where a finite
 *         one is required).
 */
GW_API gw_status gw_control_params_check(const gw_control_params *p);

/**
 * @brief gw_control_params_check() that also says which field it refused and why (v0.3).
 * @param why receives the first offending field, relative to the argument
 *            ("p.damping", "p.omega_init", "p.struct_size"; "p" when NULL),
 *            and the reason; both "" on GW_OK. May be NULL.
 * @return exactly the status of gw_control_params_check(p).
 */
GW_API gw_status gw_control_params_check_reason(const gw_control_params *p, gw_reason *why);

/**
 * @brief Would gw_control_create(p, hull, gyro, &out) succeed? Its status
 *        for these inputs (v0.3), with the first offending field and why;
 *        allocates nothing and builds no scratch controller: it computes
 *        what creation computes beyond the checks (H^2, the rule's |Z_h| at
 *        omega_init) from the sets where they are. Stack on a Cortex-M4F
 *        (-Os, GW_NO_REASONS, arm-none-eabi-gcc 12.2.1, 2026-12-24): a 224 B static frame
 *        in float (368 B in double; tools/check-runtime-cross.sh holds the
 *        float frame to 240 B), 312 B (676 B) for the whole call with libm,
 *        the paper hull; it was 3104 B (6032 B) of frame before v0.3's
 *        fix, 4624 B (9148 B) in all, too much for a small task stack.
 * @param why receives the field ("p.damping", "hull" (NULL in TRACKING),
 *            "gyro.spin_speed" (H^2 overflows), "p.omega_init" (|Z_h| singular
 *            there), the gyro and hull fields as their checks name them) and the
 *            reason; both "" on GW_OK. May be NULL.
 * @return the status gw_control_create() returns for these inputs (GW_EUNSUP in a
 *         GW_NO_HEAP build), except GW_ENOMEM (an allocation that fails).
 */
GW_API gw_status gw_control_check_reason(const gw_control_params *p, const gw_hull_params *hull,
                                         const gw_gyro_params *gyro, gw_reason *why);

/** Opaque controller handle. */
typedef struct gw_control gw_control;

/** Alignment required of the memory given to gw_control_init_static(). */
#define GW_CONTROL_ALIGN 16

/**
 * Compile-time upper bound of gw_control_workspace_size() (a constant: the
 * object has a fixed size), for a static buffer in firmware:
 *   static _Alignas(GW_CONTROL_ALIGN) unsigned char mem[GW_CONTROL_WORKSPACE_BYTES];
 * The library checks at build time that its object fits.
 */
#define GW_CONTROL_WORKSPACE_BYTES                                                        \
    ((size_t)256 + ((size_t)GW_MAX_RAD_ORDER * GW_MAX_RAD_ORDER + 2u * GW_MAX_RAD_ORDER + \
                    GW_CONTROL_MAX_HALF_PERIODS + 64u) * sizeof(gw_real))

/**
 * @brief Bytes gw_control_init_static() needs (a constant: the ring buffer
 *        is a fixed array).
 * @param p    controller parameters.
 * @param hull hull parameters (copied; required for TRACKING, may be NULL for FIXED).
 * @param gyro gyro parameters (required): I_eps = I + I_gx, I_a = I + I_gy, H = J spin_speed.
 * @param bytes receives the size.
 * @return GW_OK; GW_EINVAL / GW_ENONFINITE (invalid parameters).
 */
GW_API gw_status gw_control_workspace_size(const gw_control_params *p, const gw_hull_params *hull,
                                           const gw_gyro_params *gyro, size_t *bytes);

/**
 * @brief Place a controller in caller memory (no heap). Stack on a
 *        Cortex-M4F (-Os, GW_NO_REASONS, arm-none-eabi-gcc 12.2.1,
 *        2026-12-24): a 184 B static frame in float (328 B in double; held
 *        to 200 B by tools/check-runtime-cross.sh), 344 B (764 B) for the
 *        whole call with the rule's |Z_h| and libm, the paper hull; 1360 B
 *        of frame, 1520 B in all, before v0.3's fix (a stack copy of the
 *        hull set).
 * @param mem   at least gw_control_workspace_size() bytes, aligned to
 *              GW_CONTROL_ALIGN; must outlive the controller; never freed by
 *              gyrowec; must not overlap p, hull or gyro (the sets are read,
 *              the hull's where it is, after mem is cleared).
 * @return GW_OK; GW_EINVAL (NULL, misaligned, invalid parameters);
 *         GW_ENONFINITE; GW_ENOMEM (bytes too small); GW_ESING (|Z_h(omega_init)| = 0).
 *         *out untouched on failure.
 */
GW_API gw_status gw_control_init_static(const gw_control_params *p, const gw_hull_params *hull,
                                        const gw_gyro_params *gyro, void *mem, size_t bytes,
                                        gw_control **out);

/**
 * @brief Create a controller on the heap (malloc + gw_control_init_static()).
 * @return as gw_control_init_static(); GW_ENOMEM; GW_EUNSUP (a GW_NO_HEAP
 *         firmware build: use gw_control_init_static()).
 */
GW_API gw_status gw_control_create(const gw_control_params *p, const gw_hull_params *hull,
                                   const gw_gyro_params *gyro, gw_control **out);

/** @brief Free a gw_control_create() handle; NULL and static controllers are left alone. */
GW_API void gw_control_free(gw_control *c);

/**
 * @brief Back to the state after creation (initial gains, empty estimator).
 * @return GW_OK; GW_EINVAL.
 */
GW_API gw_status gw_control_reset(gw_control *c);

/**
 * @brief One controller sample: adapt (TRACKING: estimator, filters, gains),
 *        then evaluate the torque law at (eps, eps_dot).
 * @param t          sample time [s], finite, strictly greater than the previous
 *                   call's (any value on the first call after create/reset).
 *                   In float, a stamp t = k dt stops increasing once ulp(t)
 *                   exceeds dt (from 2^17 s, 1.5 days, at dt 0.01 s): use
 *                   gw_control_update_dt() for longer runs (docs/embedding.md).
 * @param eps        precession angle [rad], finite.
 * @param eps_dot    precession rate [rad/s], finite.
 * @param pitch_rate hull pitch rate [rad/s]: finite when source is PITCH_RATE
 *                   in TRACKING; ignored otherwise (NaN allowed: not measured).
 * @param torque     receives T [N m] on the precession axis (positive along +eps).
 * @return GW_OK; GW_EINVAL (NULL, t not increasing); GW_ENONFINITE;
 *         GW_ESTATE (c not a live controller).
 *         On failure the controller and *torque are unchanged.
 */
GW_API gw_status gw_control_update(gw_control *c, gw_real t, gw_real eps, gw_real eps_dot,
                                   gw_real pitch_rate, gw_real *torque);

/**
 * @brief gw_control_update() told the interval since the previous sample
 *        instead of a time stamp (v0.3): for a firmware that counts ticks.
 *
 * The controller uses only intervals and the times between zero crossings,
 * which it keeps on its own clock (float build: whole seconds as an integer
 * plus a float fraction), so this runs indefinitely in float; a float time
 * stamp t stops increasing once its ulp exceeds the tick (2^17 s = 1.5 days
 * at 0.01 s), and gw_control_update() then refuses it. Mixing the two is
 * allowed: a later gw_control_update(t) needs t > the previous stamp plus the
 * intervals given here.
 * @param dt [s] since the previous sample, finite, > 0 (on the first call
 *           after create/reset its value is not used: it must still be
 *           finite, any sign).
 * @return GW_OK; GW_EINVAL (NULL, dt <= 0); GW_ENONFINITE (also when the
 *         controller's clock plus dt overflows); GW_ESTATE (c not a live
 *         controller). On failure the controller and *torque are unchanged.
 */
GW_API gw_status gw_control_update_dt(gw_control *c, gw_real dt, gw_real eps, gw_real eps_dot,
                                      gw_real pitch_rate, gw_real *torque);

/**
 * @brief Evaluate the torque law with the current gains, without adapting.
 * @return GW_OK; GW_EINVAL; GW_ENONFINITE. *torque untouched on failure.
 */
GW_API gw_status gw_control_torque(const gw_control *c, gw_real eps, gw_real eps_dot, gw_real *torque);

/** Controller internals for logging and tests; set struct_size (sizeof, or an
 *  older layout's size) before the call: the library writes only the fields that fit. */
typedef struct gw_control_status {
    size_t struct_size;          /**< caller sets sizeof(gw_control_status) */
    gw_real omega_estimate;      /**< ring-buffer frequency estimate [rad/s] (omega_init until measured) */
    gw_real omega_filtered;      /**< low-passed frequency used by the gains [rad/s] */
    gw_real precession_amplitude;/**< eps0 = sqrt(2) RMS(eps) [rad] */
    gw_real describing_factor;   /**< H_eff / H used (1 without the describing function) */
    gw_real stiffness;           /**< k in effect [N m/rad] */
    gw_real damping;             /**< base c in effect (before the limit multiplier) [N m s/rad] */
    gw_real impedance;           /**< |Z_h(omega_filtered)| [N m s/rad], the band RMS when
                                      impedance_band > 0 (0 in FIXED) */
    size_t half_periods;         /**< half periods in the ring (0..N) */
    unsigned long crossings;     /**< confirmed zero crossings since reset */
    unsigned long rejected;      /**< half periods rejected as out of band */
} gw_control_status;

/** @brief Current controller internals. @return GW_OK; GW_EINVAL (NULL, struct_size < sizeof(size_t)). */
GW_API gw_status gw_control_get_status(const gw_control *c, gw_control_status *out);

/* ---- driving a simulator (lib/control/control_sim.c) ------------------ */

/**
 * @brief Let a controller drive the PTO of a simulator; NULL detaches it
 *        (back to the law told with gw_sim_set_pto / gw_sim_set_pto_law).
 *
 * At the start of each gw_sim_step() step the controller adapts once from the
 * state at the step start (t, eps, eps', pitch rate) and tells the simulator
 * its law (k, c(eps), ratings), which is evaluated at every RK4 stage, so the
 * energy integrals stay exact. A step in which a rating starts or stops
 * clipping is substepped like a PTO saturation. After gw_sim_reset() the
 * controller is reset at the next step (the simulator itself never calls
 * the controller: this glue does).
 * @param ctrl a live controller (not owned: it must outlive its use here,
 *             and nothing else may update it meanwhile), or NULL.
 * @return GW_OK; GW_EINVAL (s NULL); GW_ESTATE (s or ctrl not live, no gyro).
 *         gw_sim_step() returns GW_ESTATE if the controller was updated
 *         elsewhere with a later time, or is no longer a live controller.
 */
GW_API gw_status gw_sim_set_controller(gw_sim *s, gw_control *ctrl);

/**
 * @brief Drive the PTO law of one gyro unit of a six-DOF body by a controller
 *        (NULL detaches: the unit is back to its told law, gw_body_sim_set_pto_law).
 *
 * As gw_sim_set_controller(): at the start of each gw_body_sim_step() step
 * the controller adapts once from the state at the step start (t, the unit's
 * precession eps and rate eps', and the hull angular velocity on the unit's
 * q axis, the mount's second column: the pitch rate for an identity mount)
 * and its law (k, c(eps), ratings) is the unit's law for that step, evaluated
 * at every RK4 stage. After gw_body_sim_reset() the controller is reset at
 * the next step. gw_body_sim_get_pto_law() reports the law in effect. While
 * any unit is driven, gw_body_sim_save_state() and _restore_state() return
 * GW_EUNSUP (the controller's state is not saved). Each unit needs its own
 * controller.
 * @param s    a live body simulator.
 * @param unit the unit, 0..nunits-1.
 * @param ctrl a live controller (not owned: it must outlive its use here, and
 *             nothing else may update it meanwhile), or NULL.
 * @return GW_OK; GW_EINVAL (s NULL); GW_ESTATE (s or ctrl not live);
 *         GW_ESIZE (unit out of range). gw_body_sim_step() returns GW_ESTATE
 *         if the controller was updated elsewhere with a later time, or is no
 *         longer a live controller.
 */
GW_API gw_status gw_body_sim_set_controller(gw_body_sim *s, size_t unit, gw_control *ctrl);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_CONTROL_H */
