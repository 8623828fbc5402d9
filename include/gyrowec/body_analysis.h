/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file body_analysis.h
 * @brief Six-DOF linear frequency-domain response of a hull with LINEAR gyro
 *        units, and irregular six-DOF excitation from a sea spectrum and
 *        per-DOF excitation RAOs (host tier).
 *
 * Model (docs/body.md, physics.md section 9, the LINEAR variant linearised
 * about rest), phasors x(t) = Re{X e^{jwt}}, s = jw, active DOFs only:
 *
 *   hull:   [s^2 G + s (K(s) + B_v + Gy) + C] X - s H_u q_u E_u ... = F
 *   unit:   s^2 I_eps p_u . X_rot + s H_u q_u . X_rot + (s^2 I_eps + s c + k) E_u = 0
 *
 * with G = M + A_inf + sum_u R_u diag(I_eps, I + I_gy, I_gz + J) R_u^T (on the
 * rotations), the unit coupling s^2 I_eps p_u in the hull rows, Gy =
 * sum_u H_u (p_u q_u^T - q_u p_u^T) the gyroscopic matrix of the spinning
 * rotors carried by the hull, p_u, q_u the first two columns of R_u, H_u =
 * J Omega, and K(s) = C (sI - A)^{-1} B the MIMO radiation of the body.
 * Every unit is treated with these LINEAR equations (its model, spin mode,
 * end stop and PTO torque limit are ignored). Mean PTO power of a unit:
 * c w^2 |E|^2 / 2.
 *
 * @note Threads: reentrant. Memory: gw_body_linear_response allocates
 *       temporaries (freed before returning) when the body has radiation.
 */
#ifndef GYROWEC_BODY_ANALYSIS_H
#define GYROWEC_BODY_ANALYSIS_H

#if defined(GW_BUILDING_RUNTIME)
#  error "body_analysis.h is host tier: the runtime tier must not include it"
#endif
#if defined(GW_USE_FLOAT) && !defined(GW_BUILDING_LIBRARY)
#  error "body_analysis.h is host tier (double): it is not part of the float runtime libgyrowec_f"
#endif

#include "analysis.h"
#include "body.h"
#include "sea.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Result of gw_body_linear_response (output struct: the caller sets struct_size). */
typedef struct gw_body_linear_result {
    size_t struct_size;                    /**< caller sets sizeof(gw_body_linear_result) */
    double x_re[6], x_im[6];               /**< hull displacement phasors [m, rad] (0 for inactive DOFs) */
    double precession_re[GW_MAX_UNITS];    /**< precession phasor of each unit [rad] */
    double precession_im[GW_MAX_UNITS];
    double unit_power[GW_MAX_UNITS];       /**< mean PTO power of each unit [W] */
    double mean_power;                     /**< sum of unit_power [W] */
} gw_body_linear_result;

/**
 * @brief Steady response to the excitation phasor F = exc_re + j exc_im
 *        (per DOF, e^{+jwt}) at omega; with F per metre of wave amplitude
 *        (gw_bem_get_excitation), x_re/x_im are the RAOs.
 * @param body    hull (gw_body_params_check); its radiation gives K(jw).
 * @param units   nunits units (gw_unit_params_check); NULL when nunits = 0.
 * @param nunits  0..GW_MAX_UNITS.
 * @param omega   [rad/s], > 0.
 * @param exc_re  6 values [N, N m] (inactive DOFs ignored).
 * @param exc_im  6 values.
 * @param out     receives the result (only the fields that fit struct_size).
 * @return GW_OK; GW_EINVAL (NULL, bad parameters, omega <= 0, struct_size
 *         < sizeof(size_t)); GW_ENONFINITE (NaN/Inf input, or a response or
 *         power that overflows, e.g. excitation 1e300); GW_ESIZE; GW_ENOMEM; GW_ESING
 *         (the dynamic matrix is singular at omega, e.g. an undamped
 *         resonance). *out untouched on failure.
 */
GW_API gw_status gw_body_linear_response(const gw_body_params *body, const gw_unit_params *units,
                                         size_t nunits, double omega, const double exc_re[6],
                                         const double exc_im[6], gw_body_linear_result *out);

/**
 * @brief Mean PTO power in an irregular sea by linear superposition: the sum
 *        over the wave components k of gw_body_linear_response's mean power
 *        for F_i = amplitude[6k+i] e^{j phase[6k+i]} at omega[k] (components
 *        at distinct frequencies are orthogonal over a long record).
 * @param wave  per-DOF excitation (e.g. from gw_body_sea_wave), every omega > 0.
 * @param unit_power NULL or nunits values: each unit's mean power [W].
 * @param power receives the total mean power [W].
 * @return as gw_body_linear_response; GW_EINVAL (wave NULL, wrong
 *         struct_size, arrays NULL with n > 0); GW_ESIZE also for wave->n
 *         beyond the address space (nothing read); GW_ENONFINITE also when
 *         the sum over the components overflows. Outputs untouched on failure.
 */
GW_API gw_status gw_body_linear_sea_power(const gw_body_params *body, const gw_unit_params *units,
                                          size_t nunits, const gw_body_wave *wave, double *unit_power,
                                          double *power);

/**
 * @brief gw_body_linear_response with a diagonal quadratic damping
 *        f_i = -b_q,i |v_i| v_i per active DOF (physics.md section 10; what
 *        gw_body_sim_set_quadratic_damping adds in the time domain) replaced by
 *        B_v,ii + (8 / (3 pi)) b_q,i omega |X_i| (the regular-wave rule of
 *        analysis.h), iterated to the fixed point of the coupled DOFs: b <- b +
 *        w (g(b) - b), w = 1/2, halved (to 1/64 at least) whenever the residual
 *        max_i |g_i - b_i| grows; converged when it is <= 1e-12 max_i b_i;
 *        GW_ENOCONV after 800 evaluations. No drag on any active DOF gives
 *        gw_body_linear_response's result bit for bit.
 * @param quadratic_damping 6 values b_q,i [N s^2/m^2, N m s^2/rad^2], finite,
 *                  >= 0 (inactive DOFs ignored).
 * @param b_eq      NULL or receives 6 values: the equivalent diagonal damping
 *                  B_v,ii + b_i (B_v,ii for inactive DOFs).
 * @return as gw_body_linear_response; GW_EINVAL (quadratic_damping NULL or a
 *         value < 0); GW_ENONFINITE; GW_ENOCONV. Outputs untouched on failure.
 */
GW_API gw_status gw_body_linear_response_drag(const gw_body_params *body, const gw_unit_params *units,
                                              size_t nunits, double omega, const double exc_re[6],
                                              const double exc_im[6], const double quadratic_damping[6],
                                              gw_body_linear_result *out, double b_eq[6]);

/**
 * @brief gw_body_linear_sea_power with the diagonal quadratic damping
 *        linearised by the irregular-sea rule B_v,ii + sqrt(8 / pi) b_q,i
 *        sigma_v,i, sigma_v,i^2 = sum_k omega_k^2 |X_i(omega_k)|^2 / 2, iterated
 *        as gw_body_linear_response_drag.
 * @return as gw_body_linear_sea_power; GW_EINVAL (quadratic_damping NULL or a
 *         value < 0); GW_ENONFINITE; GW_ENOCONV. Outputs untouched on failure.
 */
GW_API gw_status gw_body_linear_sea_power_drag(const gw_body_params *body, const gw_unit_params *units,
                                               size_t nunits, const gw_body_wave *wave,
                                               const double quadratic_damping[6], double *unit_power,
                                               double *power, double b_eq[6]);

/**
 * @brief Eigenvalues of the state matrix of the coupled LINEAR body model
 *        (the equations of this file's header, with the MIMO radiation state
 *        space and each unit's PTO spring-damper k, c): states (q, q', x_rad),
 *        q = (active DOFs, unit precessions), M2 q'' = -K0 q - D1 q' - C_r x_rad,
 *        x_rad' = A x_rad + B_r q'_hull, where Z(s) = s^2 M2 + s D1 + K0 is
 *        gw_body_linear_response's matrix without the radiation. LAPACK dgeev
 *        (balanced, no eigenvectors). The units' models, spin modes, end stops
 *        and torque limits are ignored (linear theory).
 * @param re,im  receive the n eigenvalues [1/s] (LAPACK order: conjugate pairs
 *               adjacent, positive imaginary part first).
 * @param cap    entries in re and im; 2 (6 + nunits) + radiation order suffices.
 * @param n      receives the number of eigenvalues, 2 (active DOFs + nunits) + order.
 * @return GW_OK; the statuses of gw_body_params_check / gw_unit_params_check;
 *         GW_EINVAL (NULL); GW_ESIZE (nunits > GW_MAX_UNITS); GW_ENOMEM (cap
 *         too small, or no memory); GW_ESING (the generalised mass matrix is
 *         singular); GW_ENONFINITE; GW_ENOCONV (dgeev failed). Outputs
 *         untouched on failure.
 */
GW_API gw_status gw_body_linear_eigenvalues(const gw_body_params *body, const gw_unit_params *units,
                                            size_t nunits, double *re, double *im, size_t cap, size_t *n);

/**
 * @brief Stability verdict of the coupled LINEAR body model (the eigenvalues
 *        of gw_body_linear_eigenvalues, classified as gw_linear_stability
 *        does: MARGINAL within 1e-9 max|lambda| of the imaginary axis).
 *        order is the number of states. Reduces to gw_linear_stability for a
 *        pitch mask and one unit mounted with the identity.
 * @param out  output struct: the caller sets struct_size; only the fields that fit are written.
 * @return as gw_body_linear_eigenvalues; GW_EINVAL (out NULL or struct_size < sizeof(size_t)).
 *         *out untouched on failure.
 */
GW_API gw_status gw_body_linear_stability(const gw_body_params *body, const gw_unit_params *units,
                                          size_t nunits, gw_linear_stability_result *out);

/**
 * @brief Irregular six-DOF excitation from a sea spectrum and per-DOF
 *        excitation RAOs at one heading: the same wave components (a_k,
 *        w_k, theta_k) as gw_sea_wave() for the same gw_sea_params, for all
 *        DOFs, f_i(t) = sum_k a_k |X_i(w_k)| cos(w_k t + arg X_i(w_k) + theta_k)
 *        (physics.md section 9), X_i interpolated linearly in magnitude and
 *        unwrapped phase (as gw_sea_wave does).
 * @param sea       sea state (gw_sea_params_check); sea->components = n.
 * @param nfreq     frequencies of the RAO, >= 2.
 * @param omega     nfreq values [rad/s], strictly increasing, finite, > 0;
 *                  the band of the sea must lie inside [omega[0], omega[nfreq-1]].
 * @param exc_re    nfreq x 6 row-major (as gw_bem_get_excitation returns) [N/m, N m/m].
 * @param exc_im    nfreq x 6.
 * @param omega_out caller array of cap values: component frequencies.
 * @param amp_out   caller array of 6 cap values: amplitudes (component-major).
 * @param phase_out caller array of 6 cap values: phases [rad].
 * @param cap       capacity in components (>= sea->components).
 * @param out       receives struct_size, n and the three pointers.
 * @return GW_OK; GW_EINVAL (NULL, invalid sea, omega not increasing);
 *         GW_ENONFINITE (NaN/Inf in the RAO, or an amplitude that overflows);
 *         GW_ESIZE (nfreq < 2, band
 *         outside the RAO's range); GW_ENOMEM (cap too small or no memory).
 *         Outputs untouched on failure.
 */
GW_API gw_status gw_body_sea_wave(const gw_sea_params *sea, size_t nfreq, const double *omega,
                                  const double *exc_re, const double *exc_im, gw_real *omega_out,
                                  gw_real *amp_out, gw_real *phase_out, size_t cap, gw_body_wave *out);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_BODY_ANALYSIS_H */
