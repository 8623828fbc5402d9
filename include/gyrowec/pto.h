/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file pto.h
 * @brief Power take-off on the precession axis: the PTO torque law (runtime
 *        tier). The one implementation of the law, used by the simulator at
 *        every RK4 stage, by the controller and by six-DOF units.
 *
 * T = sat_P(sat_T(-k s(eps) - c(eps) eps')) with
 *   s(eps) = eps (linear spring) or sin(eps) (sine spring, potential k (1 - cos eps)),
 *   c(eps) = c (1 + g_L u^3), u = max(0, (|eps| - x0) / (L - x0)) (limiting damping; off
 *            unless set), sat_T: |T| <= torque_max, sat_P: |T eps'| <= power_max.
 * Shaft power absorbed: -T eps' (< 0 while the PTO drives the gimbal: reactive power).
 * c < 0 (power fed into the gimbal on average) is refused unless the caller
 * asks for reactive control (gw_pto_law.reactive = 1).
 */
#ifndef GYROWEC_PTO_H
#define GYROWEC_PTO_H

#include "common.h"
#include "gyro.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Spring term of the PTO law. */
typedef enum gw_pto_spring {
    GW_PTO_SPRING_LINEAR = 0,   /**< -k eps (default) */
    GW_PTO_SPRING_SINE = 1      /**< -k sin(eps): potential k (1 - cos eps); = linear for small eps */
} gw_pto_spring;

/** PTO parameters; fill with gw_pto_params_init(). The layout is v0.1.0's and
 *  stays so: a v0.1 binary's gw_pto_params_init() fills exactly these fields.
 *  The sine spring and reactive (negative) damping are properties of the law
 *  (gw_pto_law, gw_sim_set_pto_law), not of this set. */
typedef struct gw_pto_params {
    size_t struct_size;     /**< sizeof(gw_pto_params), set by init */
    gw_real stiffness;      /**< k [N m/rad], finite (may be negative): linear spring -k eps */
    gw_real damping;        /**< c [N m s/rad], >= 0 */
    gw_real torque_max;     /**< |T| limit [N m], > 0; default INFINITY */
} gw_pto_params;

/**
 * @brief Fill p with defaults: k = c = 0, no torque limit.
 * @return GW_OK; GW_EINVAL (p NULL).
 */
GW_API gw_status gw_pto_params_init(gw_pto_params *p);

/**
 * @brief Check a PTO parameter set in full.
 * @return GW_OK; GW_EINVAL (NULL; struct_size not sizeof(gw_pto_params) (0 = unset,
 *         smaller, larger); c < 0; torque_max <= 0);
 *         GW_ENONFINITE (k or c not finite; torque_max NaN).
 */
GW_API gw_status gw_pto_params_check(const gw_pto_params *p);

/**
 * @brief gw_pto_params_check() that also says which field it refused and why (v0.3).
 * @param pto the set to check.
 * @param why receives the first offending field, a C expression relative to
 *            the argument ("pto.damping", "pto.struct_size"; "pto" when NULL),
 *            and the reason; both "" on GW_OK. May be NULL.
 * @return exactly the status of gw_pto_params_check(pto).
 */
GW_API gw_status gw_pto_params_check_reason(const gw_pto_params *pto, gw_reason *why);

/**
 * @brief PTO torque on the precession axis T = sat(-k s(angle) - c rate) [N m].
 * @return GW_OK; GW_EINVAL; GW_ENONFINITE. *torque untouched on failure.
 */
GW_API gw_status gw_pto_torque(const gw_pto_params *p, gw_real angle, gw_real rate, gw_real *torque);

/**
 * @brief Stiffness that tunes the gimbal to omega: k = I_eps omega^2 with
 *        I_eps = transverse_inertia + gimbal_inertia[0] (physics.md section 4;
 *        not J omega^2 as in the seed paper).
 * @return GW_OK; GW_EINVAL; GW_ENONFINITE (NaN/Inf input, or k overflows:
 *         omega or I of 1e300). *k untouched on failure.
 */
GW_API gw_status gw_pto_resonant_stiffness(const gw_gyro_params *g, gw_real omega, gw_real *k);

/**
 * The PTO torque law as a value: what a simulator is told (gw_sim_set_pto_law)
 * and evaluates at every RK4 stage, what the controller computes. Build it
 * with gw_pto_law_init() + gw_pto_law_from_params(), or edit the fields
 * (then gw_pto_law_check()). Input struct: struct_size first, set by init.
 *
 * Limiting damping: set limit_onset x0, limit_angle L and limit_gain;
 * limit_inv_span = 1/(L - x0) is then derived by every call that accepts
 * the law (gw_pto_law_check, gw_pto_law_torque, gw_sim_set_pto_law,
 * gw_body_sim_set_pto_law, gw_sweep_run_law; the getters report the derived
 * value), and a value set by hand is overwritten. With limit_angle 0 (the
 * default: not set, and always so in the v0.2 layout of this struct, which
 * is still accepted) limit_inv_span is taken as given, as in v0.2.
 */
typedef struct gw_pto_law {
    size_t struct_size;      /**< sizeof(gw_pto_law), set by init */
    gw_pto_spring spring;    /**< spring term; default linear */
    int reactive;            /**< 1: c < 0 allowed; default 0 */
    gw_real stiffness;       /**< k [N m/rad], finite */
    gw_real damping;         /**< base c [N m s/rad], finite, >= 0 unless reactive */
    gw_real torque_max;      /**< |T| rating [N m], > 0; default INFINITY */
    gw_real power_max;       /**< |T eps'| rating [W], > 0; default INFINITY */
    gw_real limit_onset;     /**< x0 [rad], > 0 or INFINITY (default: no limiting damping) */
    gw_real limit_inv_span;  /**< 1 / (L - x0) [1/rad], finite, >= 0; derived from limit_angle
                                  when that is set (a cache: do not compute it by hand);
                                  otherwise as given (v0.2); default 0 */
    gw_real limit_gain;      /**< g_L >= 0: c(eps) = c (1 + g_L u^3); default 0 */
    gw_real limit_angle;     /**< L [rad]: the allowed |eps|, finite and > limit_onset, or 0
                                  (default: not set, limit_inv_span as given). v0.3, appended
                                  (in the float build it fills the v0.2 layout's tail padding,
                                  which v0.2's gw_pto_law_init zeroed) */
} gw_pto_law;

/** @brief Defaults: k = c = 0, linear, no ratings, no limiting. @return GW_OK; GW_EINVAL (NULL). */
GW_API gw_status gw_pto_law_init(gw_pto_law *law);

/**
 * @brief Check a law in full.
 * @return GW_OK; GW_EINVAL (NULL, wrong struct_size, out of range as documented
 *         on each field); GW_ENONFINITE (NaN, or infinite where finite is required,
 *         or 1/(limit_angle - limit_onset) not finite).
 */
GW_API gw_status gw_pto_law_check(const gw_pto_law *law);

/**
 * @brief gw_pto_law_check() that also says which field it refused and why (v0.3).
 * @param law the law to check.
 * @param why receives the first offending field ("law.damping",
 *            "law.limit_angle"; "law" when NULL) and the reason; both "" on
 *            GW_OK. May be NULL.
 * @return exactly the status of gw_pto_law_check(law).
 */
GW_API gw_status gw_pto_law_check_reason(const gw_pto_law *law, gw_reason *why);

/**
 * @brief The law of a gw_pto_params set (linear spring k, damping c, torque_max;
 *        not reactive, no power rating, no limiting damping).
 * @return GW_OK; the statuses of gw_pto_params_check. *law untouched on failure.
 */
GW_API gw_status gw_pto_law_from_params(const gw_pto_params *p, gw_pto_law *law);

/**
 * @brief Evaluate the law: torque T [N m] at precession angle [rad] and rate [rad/s].
 * @param damping_used receives c(eps) [N m s/rad] (NULL: not wanted).
 * @return GW_OK; GW_EINVAL; GW_ENONFINITE (inputs or result). Outputs untouched on failure.
 */
GW_API gw_status gw_pto_law_torque(const gw_pto_law *law, gw_real angle, gw_real rate,
                                   gw_real *torque, gw_real *damping_used);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_PTO_H */
