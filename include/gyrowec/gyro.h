/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file gyro.h
 * @brief Flywheel and gimbal parameters of the gyroscopic WEC (runtime tier).
 *
 * Frames and sign convention (docs/physics.md section 1): hull pitch delta
 * about Y, gimbal precession eps about the hull's x axis (the PTO axis),
 * flywheel spin phi about the gimbal's z axis. Spin along +z_g; a positive
 * pitch rate drives precession negative. Inertias: flywheel diag(I, I, J),
 * gimbal diag(I_gx, I_gy, I_gz); I_eps = I + I_gx about the precession axis.
 */
#ifndef GYROWEC_GYRO_H
#define GYROWEC_GYRO_H

#include "common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Equations of motion used for the gyro (all conserve energy exactly). */
typedef enum gw_gyro_model {
    GW_GYRO_FULL,     /**< full Lagrangian equations (physics.md section 2) */
    GW_GYRO_REDUCED,  /**< gyroscopic pair with cos(eps) on both sides, frozen hull inertia */
    GW_GYRO_LINEAR    /**< cos(eps) -> 1: the linear gyrator */
} gw_gyro_model;

/** How the flywheel spin is driven. */
typedef enum gw_spin_mode {
    GW_SPIN_HELD,     /**< a motor holds phi' = spin_speed constant (default) */
    GW_SPIN_FREE      /**< no motor: absolute spin phi' - delta' sin(eps) is conserved */
} gw_spin_mode;

/** Gyro parameters; fill with gw_gyro_params_init(). */
typedef struct gw_gyro_params {
    size_t struct_size;            /**< sizeof(gw_gyro_params), set by init */
    gw_real spin_inertia;          /**< J about the spin axis [kg m^2], > 0 */
    gw_real transverse_inertia;    /**< I of the flywheel about a diameter [kg m^2], >= 0 */
    gw_real gimbal_inertia[3];     /**< I_gx (precession axis), I_gy, I_gz [kg m^2], >= 0; default 0 */
    gw_real spin_speed;            /**< [rad/s]: held value, or initial value for FREE */
    gw_spin_mode spin_mode;        /**< default GW_SPIN_HELD; only the FULL model has spin
                                        dynamics (REDUCED/LINEAR keep H = J spin_speed) */
    gw_gyro_model model;           /**< default GW_GYRO_FULL */
    gw_real precession_limit;      /**< end stop |eps| [rad], > 0; default INFINITY (none);
                                        contact model: gw_sim_set_endstop() in sim.h */
} gw_gyro_params;

/**
 * @brief Fill p with defaults: inertias 0, spin 0, HELD, FULL, no end stop.
 * @return GW_OK; GW_EINVAL (p NULL).
 */
GW_API gw_status gw_gyro_params_init(gw_gyro_params *p);

/**
 * @brief Check a gyro parameter set in full (what gw_sim_create checks).
 * @return GW_OK; GW_EINVAL (NULL, wrong struct_size, J <= 0, negative
 *         inertia, I + I_gx = 0, unknown enum, limit <= 0); GW_ENONFINITE
 *         (a non-finite inertia or spin speed, NaN limit).
 */
GW_API gw_status gw_gyro_params_check(const gw_gyro_params *p);

/**
 * @brief gw_gyro_params_check() that also says which field it refused and
 *        why (v0.3).
 * @param gyro the set to check.
 * @param why  receives the first offending field relative to the argument
 *             ("gyro.spin_inertia", "gyro.gimbal_inertia[2]", "gyro.model",
 *             "gyro.struct_size"; "gyro" when NULL) and the reason; both ""
 *             on GW_OK. May be NULL.
 * @return exactly the status of gw_gyro_params_check(gyro).
 */
GW_API gw_status gw_gyro_params_check_reason(const gw_gyro_params *gyro, gw_reason *why);

/**
 * @brief Describing-function ratio 2 J1(eps0)/eps0 of the gyroscopic coupling
 *        (1 at eps0 = 0): for eps = eps0 sin(wt) the fundamental of sin(eps)
 *        is 2 J1(eps0) sin(wt), so H eps' cos(eps) = H d/dt sin(eps) acts at
 *        the wave frequency like a gyrator of ratio H 2 J1(eps0)/eps0.
 *        Maximum of 2 J1: 1.16363 at eps0 = 1.84118 rad; the ratio's first
 *        zero is at 3.83171 rad. Power series (relative error < 1e-12 in
 *        double for |eps0| <= 6).
 * @param eps0  precession amplitude [rad], finite, |eps0| <= 4 pi (even function).
 * @param ratio receives the ratio; untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL, out of range); GW_ENONFINITE.
 */
GW_API gw_status gw_gyro_df_ratio(gw_real eps0, gw_real *ratio);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_GYRO_H */
