/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file cummins.h
 * @brief Hull pitch model: Cummins equation with the fluid-memory convolution
 *        replaced by a state-space radiation model (runtime tier).
 *
 * (I_h + A_inf) d'' + mu + b_v d' + G d = tau_exc,   mu = C x,
 * x' = A x + B d'  (d = pitch angle [rad]). See docs/physics.md section 3.
 *
 * @note Plain C structs (ctypes and cffi parse them; MATLAB loadlibrary cannot
 *       pass gw_hull_params, which nests gw_radiation); no allocation, no I/O;
 *       every function is reentrant.
 */
#ifndef GYROWEC_CUMMINS_H
#define GYROWEC_CUMMINS_H

#include "common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Largest radiation state-space order a gw_radiation can hold. */
#define GW_MAX_RAD_ORDER 16

/**
 * Radiation state space x' = A x + B v, mu = C x, with v the pitch rate
 * [rad/s] and mu the fluid-memory moment [N m]. D = 0 by construction.
 */
typedef struct gw_radiation {
    size_t order;                                     /**< 0..GW_MAX_RAD_ORDER; 0 = no fluid memory */
    gw_real a[GW_MAX_RAD_ORDER * GW_MAX_RAD_ORDER];   /**< A(i,j) = a[i*order + j] (row-major, packed by order) */
    gw_real b[GW_MAX_RAD_ORDER];                      /**< B, order entries */
    gw_real c[GW_MAX_RAD_ORDER];                      /**< C, order entries */
} gw_radiation;

/** Hull pitch parameters; fill with gw_hull_params_init(). */
typedef struct gw_hull_params {
    size_t struct_size;       /**< sizeof(gw_hull_params), set by init */
    gw_real inertia;          /**< rigid-body pitch inertia I55 [kg m^2], > 0 */
    gw_real a_inf;            /**< infinite-frequency added inertia [kg m^2], >= 0 */
    gw_real restoring;        /**< G [N m/rad] */
    gw_real linear_damping;   /**< extra viscous damping b_v [N m s/rad], >= 0; default 0 */
    gw_radiation radiation;   /**< order 0 = no fluid memory (default) */
} gw_hull_params;

/**
 * @brief Fill p with defaults: everything 0, radiation order 0.
 * @return GW_OK; GW_EINVAL (p NULL).
 */
GW_API gw_status gw_hull_params_init(gw_hull_params *p);

/**
 * @brief Check a hull parameter set in full (what gw_sim_create checks).
 * @return GW_OK; GW_EINVAL (NULL, wrong struct_size, inertia + a_inf <= 0,
 *         negative damping, radiation order > GW_MAX_RAD_ORDER);
 *         GW_ENONFINITE.
 */
GW_API gw_status gw_hull_params_check(const gw_hull_params *p);

/**
 * @brief gw_hull_params_check() that also says which field it refused and
 *        why (v0.3).
 * @param hull the set to check.
 * @param why  receives the first offending field relative to the argument
 *             ("hull.inertia", "hull.radiation.order", "hull.radiation.a":
 *             the entry is not named; "hull.struct_size"; "hull" when NULL)
 *             and the reason; both "" on GW_OK. May be NULL.
 * @return exactly the status of gw_hull_params_check(hull).
 */
GW_API gw_status gw_hull_params_check_reason(const gw_hull_params *hull, gw_reason *why);

/**
 * @brief Linear frequency response of the hull alone: complex pitch
 *        amplitude per unit excitation moment amplitude [rad/(N m)],
 *        delta = Re{H(jw) F e^{jwt}}.
 *
 * H(jw) = 1 / (-w^2 (I_h + A_inf) + jw (K(jw) + b_v) + G), with K(jw) =
 * C (jwI - A)^{-1} B from the radiation state space.
 *
 * @param omega [rad/s], finite, > 0.
 * @return GW_OK; GW_EINVAL; GW_ENONFINITE; GW_ESING (the response is
 *         singular at omega). Outputs untouched on failure.
 */
GW_API gw_status gw_hull_response(const gw_hull_params *p, gw_real omega, gw_real *re, gw_real *im);

/**
 * @brief Radiation kernel of the state space, K(jw) = C (jwI - A)^{-1} B
 *        [N m s/rad]; B(w) = Re K, A(w) - A_inf = Im K / w.
 *
 * Block-diagonal A (1x1 and 2x2 blocks) is evaluated block by block in
 * closed form; any other A by complex Gaussian elimination with partial
 * pivoting (on the stack, no heap).
 * @param omega [rad/s], finite, >= 0.
 * @return GW_OK; GW_EINVAL; GW_ENONFINITE; GW_ESING.
 */
GW_API gw_status gw_radiation_kernel(const gw_radiation *r, gw_real omega, gw_real *re, gw_real *im);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_CUMMINS_H */
