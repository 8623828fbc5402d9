/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file wave.h
 * @brief Prescribed excitation moment as a sum of cosines (runtime tier).
 *
 * M(t) = sum_i a_i cos(w_i t + p_i). The paper's 9434 sin(4.31 t) is one
 * component {9434, 4.31, -pi/2}. Irregular seas are built host-side (sea.h).
 */
#ifndef GYROWEC_WAVE_H
#define GYROWEC_WAVE_H

#include "common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** One cosine: amplitude [N m], angular frequency [rad/s], phase [rad]. */
typedef struct gw_wave_component {
    gw_real amplitude, omega, phase;
} gw_wave_component;

/** Excitation moment M(t) = sum a_i cos(w_i t + p_i). */
typedef struct gw_wave {
    size_t n;                                /**< number of components (0 = no moment) */
    const gw_wave_component *components;     /**< caller's array of n; gw_sim_* copy it */
} gw_wave;

/**
 * @brief Check a wave: components non-NULL when n > 0, all finite, omega >= 0.
 * @return GW_OK; GW_EINVAL (also n beyond the address space: nothing read);
 *         GW_ENONFINITE.
 */
GW_API gw_status gw_wave_check(const gw_wave *w);

/**
 * @brief gw_wave_check() that also says which field it refused and why (v0.3).
 * @param wave the wave to check.
 * @param why  receives the first offending field relative to the argument
 *             ("wave.components", "wave.components.omega": the component's
 *             index is not named; "wave" when NULL) and the reason; both ""
 *             on GW_OK. May be NULL.
 * @return exactly the status of gw_wave_check(wave).
 */
GW_API gw_status gw_wave_check_reason(const gw_wave *wave, gw_reason *why);

/**
 * @brief Moment at time t [s].
 * @return GW_OK; GW_EINVAL (NULL, components NULL with n > 0);
 *         GW_ENONFINITE (t or a component not finite, or the moment is not:
 *         the sum overflows, e.g. three components of 1e308 N m, or
 *         omega t does). *m untouched on failure.
 */
GW_API gw_status gw_wave_moment(const gw_wave *w, gw_real t, gw_real *m);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_WAVE_H */
