/**
 * @file pto.h
 * @brief Power take-off on the precession axis: spring-damper (PD) law with
 *        torque saturation (runtime tier).
 *
 * T = sat(-k eps - c eps', torque_max). Shaft power absorbed: -T eps'.
 */
#ifndef GYROWEC_PTO_H
#define GYROWEC_PTO_H

#include "common.h"
#include "gyro.h"

#ifdef __cplusplus
extern "C" {
#endif

/** PTO parameters; fill with gw_pto_params_init(). */
typedef struct gw_pto_params {
    size_t struct_size;     /**< sizeof(gw_pto_params), set by init */
    gw_real stiffness;      /**< k [N m/rad], finite (may be negative) */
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
 * @return GW_OK; GW_EINVAL (NULL, wrong struct_size, c < 0, torque_max <= 0);
 *         GW_ENONFINITE (k or c not finite; torque_max NaN).
 */
GW_API gw_status gw_pto_params_check(const gw_pto_params *p);

/**
 * @brief PTO torque on the precession axis T = sat(-k angle - c rate) [N m].
 * @return GW_OK; GW_EINVAL; GW_ENONFINITE. *torque untouched on failure.
 */
GW_API gw_status gw_pto_torque(const gw_pto_params *p, gw_real angle, gw_real rate, gw_real *torque);

/**
 * @brief Stiffness that tunes the gimbal to omega: k = I_eps omega^2 with
 *        I_eps = transverse_inertia + gimbal_inertia[0] (physics.md section 4;
 *        not J omega^2 as in the seed paper).
 * @return GW_OK; GW_EINVAL; GW_ENONFINITE.
 */
GW_API gw_status gw_pto_resonant_stiffness(const gw_gyro_params *g, gw_real omega, gw_real *k);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_PTO_H */
