/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file analysis.h
 * @brief Linear frequency-domain design analysis of the gyroscopic WEC:
 *        response to a regular wave, the optimal PTO, the absorption bound,
 *        the flywheel momentum needed for a precession limit, the
 *        describing-function rule for large precession, and the mean power
 *        in an irregular sea (host tier).
 *
 * Model (physics.md section 2, LINEAR variant; section 4), phasors
 * x(t) = Re{X e^{jwt}}, pitch rate v = jw delta, precession rate u = jw eps:
 *
 *   hull:   Z_h v = F + H u        gimbal:  Z_p u = -H v
 *
 *   Z_h(w) = jw (I_h + A_inf + I + I_gy) + K(jw) + b_v + G/(jw) = R_h + j X_h  [N m s/rad]
 *   Z_p(w) = c + j (w I_eps - k/w)                                            [N m s/rad]
 *
 * with K(jw) = C (jwI - A)^{-1} B the hull's radiation state space
 * (Re K = B(w), Im K = w (A(w) - A_inf), so jw A(w) + B(w) = jw A_inf + K),
 * H = J Omega [N m s] the flywheel momentum, I_eps = I + I_gx [kg m^2].
 * The gyro is a gyrator of ratio H: the hull sees Z_L = H^2 / Z_p, and
 *
 *   v = F Z_p / (Z_h Z_p + H^2),    u = -H F / (Z_h Z_p + H^2),
 *   delta_0 = |v|/w,  eps_0 = |u|/w,  P = c |u|^2 / 2 = c w^2 eps_0^2 / 2.
 *
 * All functions ignore the gyro model, spin mode and end stop (the theory
 * is the LINEAR model), the PTO torque limit, and gyro->precession_limit;
 * see docs/analysis.md for every formula, its units and its derivation.
 *
 * @note Threads: every function is reentrant and reads only its arguments.
 * @note Memory: nothing allocates except gw_linear_sea_response (one
 *       temporary index array, freed before returning).
 */
#ifndef GYROWEC_ANALYSIS_H
#define GYROWEC_ANALYSIS_H

#if defined(GW_BUILDING_RUNTIME)
#  error "analysis.h is host tier: the runtime tier must not include it"
#endif
#if defined(GW_USE_FLOAT) && !defined(GW_BUILDING_LIBRARY)
#  error "analysis.h is host tier (double): it is not part of the float runtime libgyrowec_f"
#endif

#include "common.h"
#include "cummins.h"
#include "gyro.h"
#include "pto.h"
#include "wave.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Steady response to a regular excitation moment F cos(w t + p)
 *  (output: set struct_size before the call). */
typedef struct gw_linear_result {
    size_t struct_size;          /**< set by the caller (sizeof, or an older layout's size): the library writes only the fields that fit */
    double pitch_amp;       /**< delta_0 = |v|/w [rad] */
    double precession_amp;  /**< eps_0 = |u|/w [rad] */
    double mean_power;      /**< P = c w^2 eps_0^2 / 2 [W], mean absorbed power */
    double peak_power;      /**< c w^2 eps_0^2 [W]: peak of the damping power c eps'^2
                                 (the shaft power -T eps' also carries k eps eps') */
} gw_linear_result;

/**
 * @brief Hull impedance Z_h(w) = R_h + j X_h [N m s/rad], including the
 *        flywheel and gimbal inertia I + I_gy carried by the hull.
 * @param hull  hull parameters (checked as gw_hull_params_check).
 * @param gyro  gyro parameters, or NULL for the hull alone.
 * @param omega [rad/s], finite, > 0.
 * @param re, im receive R_h and X_h; untouched on failure.
 * @return GW_OK; GW_EINVAL; GW_ENONFINITE; GW_ESING (the radiation kernel is
 *         singular at omega).
 */
GW_API gw_status gw_linear_hull_impedance(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                          double omega, double *re, double *im);

/**
 * @brief Linear steady response to a regular moment of amplitude moment_amp.
 * @param hull       hull parameters.
 * @param gyro       gyro parameters (H = spin_inertia * spin_speed; may be 0).
 * @param pto        PTO gains k [N m/rad], c [N m s/rad] (torque_max ignored).
 * @param omega      wave frequency [rad/s], finite, > 0.
 * @param moment_amp excitation moment amplitude F [N m], finite, >= 0.
 * @param out        receives the response; untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL, invalid parameter sets, omega <= 0,
 *         moment_amp < 0); GW_ENONFINITE (an input not finite, or a result
 *         overflows, e.g. the power for F = 1e300); GW_ESING (Z_h Z_p + H^2 = 0:
 *         an undamped resonance).
 */
GW_API gw_status gw_linear_response(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                    const gw_pto_params *pto, double omega, double moment_amp,
                                    gw_linear_result *out);

/** Optimal PTO gains and the powers they reach at one frequency
 *  (output: set struct_size before the call). */
typedef struct gw_linear_optimum {
    size_t struct_size;          /**< set by the caller (sizeof, or an older layout's size): the library writes only the fields that fit */
    double k_resonant;   /**< I_eps w^2 [N m/rad]: tunes the gimbal (not J w^2) */
    double c_tuned;      /**< H^2 / |Z_h| [N m s/rad]: best c with k = k_resonant */
    double power_tuned;  /**< F^2 / (4 (|Z_h| + R_h)) [W] at (k_resonant, c_tuned) */
    double c_conjugate;  /**< H^2 R_h / |Z_h|^2 [N m s/rad]: Z_L = Z_h* */
    double k_conjugate;  /**< I_eps w^2 - w H^2 X_h / |Z_h|^2 [N m/rad] */
    double power_bound;  /**< F^2 / (8 R_h) [W]: no PTO absorbs more; reached at the conjugate gains */
    double min_momentum; /**< F |Z_h| / (2 R_h w eps_max) [N m s]: smallest H whose
                              conjugate optimum keeps eps_0 <= precession_limit
                              (0 when the limit is infinite) */
} gw_linear_optimum;

/**
 * @brief Tuned and conjugate optima, the absorption bound and the minimum
 *        momentum for a precession limit, in the linear model.
 *
 * At the conjugate optimum eps_0 = F |Z_h| / (2 R_h w H), which is where
 * min_momentum comes from. The optimal powers do not depend on H; the gains
 * scale with H^2. For large precession use gw_linear_optimize_df().
 *
 * @param hull             hull parameters (R_h must be > 0: radiation or b_v).
 * @param gyro             gyro parameters (H = J Omega > 0).
 * @param omega            [rad/s], finite, > 0.
 * @param moment_amp       F [N m], finite, >= 0.
 * @param precession_limit eps_max [rad], > 0 (INFINITY allowed).
 * @param out              receives the optimum; untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL, invalid sets, H = 0, omega <= 0, F < 0,
 *         limit <= 0 or NaN); GW_ENONFINITE (an input not finite, or a result
 *         overflows: the powers for F = 1e300, min_momentum for a denormal
 *         limit); GW_ESING (R_h <= 0: a hull
 *         without damping has no bound and no conjugate optimum).
 */
GW_API gw_status gw_linear_optimize(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                    double omega, double moment_amp, double precession_limit,
                                    gw_linear_optimum *out);

/**
 * @brief Response with the describing-function rule: the linear response with
 *        H replaced by H_eff(eps0) = H 2 J1(eps0)/eps0, where eps0 is the
 *        smallest positive solution of eps0 = eps_lin(H_eff(eps0))
 *        (found by a scan and bisection on (0, 3.8317)). The model's
 *        nonlinear (FULL/REDUCED) precession is closer to this than to the
 *        linear one when eps0 is large. Other branches (jumps) may exist.
 * @return as gw_linear_response.
 */
GW_API gw_status gw_linear_response_df(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                       const gw_pto_params *pto, double omega, double moment_amp,
                                       gw_linear_result *out);

/**
 * @brief Optima with the describing-function rule (physics.md section 4).
 *
 * The powers are those of gw_linear_optimize (they do not depend on H). Each
 * optimum's gains use H_eff at its own precession amplitude: the conjugate
 * one solves 2 J1(eps0) = F |Z_h| / (2 R_h w H), the tuned one
 * 2 J1(eps0) = F |Z_h| / (w H sqrt(2 |Z_h| (|Z_h| + R_h))), on the rising
 * branch eps0 <= 1.84118 rad. When the right-hand side exceeds
 * max 2 J1 = 1.16363 the flywheel is too small to reach that optimum at any
 * amplitude: its gains (and power) are set to NAN. min_momentum =
 * F |Z_h| / (2 R_h w 2 J1(min(eps_max, 1.84118))).
 * @return as gw_linear_optimize.
 */
GW_API gw_status gw_linear_optimize_df(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                       double omega, double moment_amp, double precession_limit,
                                       gw_linear_optimum *out);

/** Linear statistics in an irregular sea (a sum of cosines)
 *  (output: set struct_size before the call). */
typedef struct gw_linear_sea_result {
    size_t struct_size;          /**< set by the caller (sizeof, or an older layout's size): the library writes only the fields that fit */
    double mean_power;     /**< sum_i c w_i^2 eps_i^2 / 2 [W] */
    double pitch_rms;      /**< sqrt(sum_i delta_i^2 / 2) [rad] */
    double precession_rms; /**< sqrt(sum_i eps_i^2 / 2) [rad] */
} gw_linear_sea_result;

/**
 * @brief Frequency-domain statistics of the linear model in a wave
 *        M(t) = sum a_i cos(w_i t + p_i): each component is a regular
 *        response; the mean power and the variances add over distinct
 *        frequencies. Components of equal frequency are combined coherently
 *        (phasors summed) first; components with w = 0 (a static moment)
 *        add no power and are ignored.
 * @param wave the wave (as gw_wave_check; n may be 0: all zero).
 * @return GW_OK; GW_EINVAL; GW_ENONFINITE (also when a sum overflows);
 *         GW_ESING; GW_ENOMEM. *out untouched on failure.
 */
GW_API gw_status gw_linear_sea_response(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                        const gw_pto_params *pto, const gw_wave *wave,
                                        gw_linear_sea_result *out);

/**
 * @brief Mean absorbed power of the linear model in a wave [W]
 *        (gw_linear_sea_response's mean_power).
 * @return as gw_linear_sea_response; *mean_power untouched on failure.
 */
GW_API gw_status gw_linear_sea_power(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                     const gw_pto_params *pto, const gw_wave *wave,
                                     double *mean_power);

/* ---- quadratic (viscous) damping by equivalent linearisation (v0.3) ------------- */
/*
 * The hull's quadratic damping b_q |delta'| delta' [N m s^2/rad^2] (physics.md
 * section 10; what gw_sim_set_quadratic_damping adds in the time domain) is
 * replaced by the linear damping b_eq delta' with
 *   regular wave:   b_eq = b_v + (8 / (3 pi)) b_q omega |X|   (equal dissipation per cycle)
 *   irregular sea:  b_eq = b_v + sqrt(8 / pi) b_q sigma_v     (equal mean dissipation, Gaussian)
 * (|X| = pitch_amp, sigma_v the pitch-rate standard deviation). The response
 * depends on b_eq, so b_eq is the fixed point of b -> b_v + k V(b); V falls as b
 * grows, so the fixed point is unique. Convergence rule: a damped fixed-point
 * iteration b <- b + w (g(b) - b), w = 1 / (1 - g') from the last two iterates
 * (the secant method on b - g(b)), safeguarded by bisection in the bracket
 * [b_v, g(b_v)]; converged when |g(b) - b| <= 1e-12 (b - b_v); GW_ENOCONV after
 * 200 evaluations (not reached for a passive hull: the bracket halves at least
 * every other step). b_q = 0 gives the plain function's result bit for bit.
 * Error against the time-domain steady state: a few per cent of the drag
 * force's third harmonic, less in the motion (docs/drag.md gives the measured
 * figures).
 */

/**
 * @brief gw_linear_response with the hull's quadratic damping linearised
 *        (regular-wave rule, above).
 * @param quadratic_damping b_q [N m s^2/rad^2], finite, >= 0.
 * @param b_eq  NULL or receives b_eq [N m s/rad] (b_v when b_q = 0).
 * @return as gw_linear_response; GW_EINVAL (b_q < 0); GW_ENONFINITE (b_q not
 *         finite); GW_ENOCONV (the fixed point was not reached). Outputs
 *         untouched on failure.
 */
GW_API gw_status gw_linear_response_drag(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                         const gw_pto_params *pto, double omega, double moment_amp,
                                         double quadratic_damping, gw_linear_result *out, double *b_eq);

/**
 * @brief gw_linear_sea_response with the hull's quadratic damping linearised
 *        (irregular-sea rule, above: sigma_v^2 = sum_i omega_i^2 delta_i^2 / 2).
 * @param quadratic_damping b_q [N m s^2/rad^2], finite, >= 0.
 * @param b_eq  NULL or receives b_eq [N m s/rad].
 * @return as gw_linear_sea_response; GW_EINVAL (b_q < 0); GW_ENONFINITE;
 *         GW_ENOCONV. Outputs untouched on failure.
 */
GW_API gw_status gw_linear_sea_response_drag(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                             const gw_pto_params *pto, const gw_wave *wave,
                                             double quadratic_damping, gw_linear_sea_result *out,
                                             double *b_eq);

/* ---- stability of the coupled linear system (v0.2) ------------------------------ */

/** Verdict of gw_linear_stability(). */
typedef enum gw_stability_verdict {
    GW_STABILITY_STABLE = 0,   /**< every eigenvalue has Re < -tolerance */
    GW_STABILITY_MARGINAL = 1, /**< the rightmost eigenvalue is within tolerance of the
                                    imaginary axis (e.g. k = 0: the gimbal angle drifts) */
    GW_STABILITY_UNSTABLE = 2  /**< some eigenvalue has Re > tolerance: the LINEAR time
                                    domain grows without bound */
} gw_stability_verdict;

/** Stability of the coupled linear hull-gyro-PTO system (output struct:
 *  the caller sets struct_size = sizeof(gw_linear_stability_result); the
 *  library writes only the fields that fit and keeps struct_size). */
typedef struct gw_linear_stability_result {
    size_t struct_size;       /**< set by the caller */
    int verdict;              /**< a gw_stability_verdict */
    double max_real;          /**< largest Re(lambda) [1/s] (> 0: growth rate of the instability) */
    double max_real_imag;     /**< |Im(lambda)| of that eigenvalue [rad/s] (0: a real root) */
    size_t order;             /**< number of states: 4 + radiation order */
    size_t n_unstable;        /**< eigenvalues with Re > tolerance */
    double tolerance;         /**< 1e-9 max|lambda| [1/s]: the marginal band */
} gw_linear_stability_result;

/**
 * @brief Eigenvalues of the state matrix of the coupled LINEAR model
 *        (physics.md section 2) with the radiation state space and the PTO
 *        spring-damper: states (delta, delta', x_rad, eps, eps'),
 *        M delta'' = -G delta - b_v delta' - C x + H eps', x' = A x + B delta',
 *        I_eps eps'' = -k eps - c eps' - H delta', M = I_h + A_inf + I + I_gy.
 *        Computed with LAPACK dgeev (balanced, no eigenvectors).
 * @param hull,gyro,pto parameter sets (checked in full; torque_max, the gyro
 *                  model, spin mode and end stop are ignored: the theory is linear).
 * @param re,im     receive the n eigenvalues [1/s] (LAPACK order: conjugate
 *                  pairs adjacent, positive imaginary part first).
 * @param cap       entries in re and im; 4 + GW_MAX_RAD_ORDER always suffices.
 * @param n         receives the number of eigenvalues (4 + radiation order).
 * @return GW_OK; GW_EINVAL (NULL, invalid sets); GW_ENONFINITE; GW_ENOMEM
 *         (cap < n); GW_ENOCONV (the QR algorithm failed). Outputs untouched
 *         on failure.
 * @note Reentrant; no heap (the matrix is on the stack).
 */
GW_API gw_status gw_linear_eigenvalues(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                       const gw_pto_params *pto, double *re, double *im, size_t cap,
                                       size_t *n);

/**
 * @brief Stability verdict of the coupled linear system (see
 *        gw_linear_eigenvalues): asymptotically stable, marginal or unstable.
 *
 * With G > 0, a passive radiation kernel and c > 0 the system is stable
 * exactly when k > 0 (the stored energy 1/2 M delta'^2 + 1/2 G delta^2 +
 * 1/2 I_eps eps'^2 + 1/2 k eps^2 + radiation is then positive definite and
 * dissipated); k < 0 makes the constant term G k of the characteristic
 * polynomial negative, hence a positive real root. This is what happens to the
 * conjugate optimum when H > H_max (gw_linear_momentum_max).
 * @param out output struct, out->struct_size set by the caller (>= sizeof(size_t)).
 * @return GW_OK; the statuses of gw_linear_eigenvalues except GW_ENOMEM;
 *         GW_EINVAL (out NULL or struct_size too small). *out untouched on failure.
 */
GW_API gw_status gw_linear_stability(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                     const gw_pto_params *pto, gw_linear_stability_result *out);

/**
 * @brief Largest flywheel momentum whose conjugate optimum at omega is stable:
 *        H_max = sqrt(I_eps w |Z_h|^2 / X_h) [N m s], where the conjugate
 *        stiffness k* = I_eps w^2 - w H^2 X_h / |Z_h|^2 crosses zero.
 *        INFINITY when X_h <= 0 (the hull is mass-like: k* > I_eps w^2 > 0).
 * @param hull  hull parameters.
 * @param gyro  gyro parameters (I_eps = I + I_gx; J and spin speed not used).
 * @param omega [rad/s], finite, > 0.
 * @param h_max receives H_max; untouched on failure.
 * @return GW_OK; the statuses of gw_linear_hull_impedance; GW_EINVAL (NULL); GW_ENONFINITE (the bound overflows a double, e.g. a transverse inertia of 1e300).
 */
GW_API gw_status gw_linear_momentum_max(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                        double omega, double *h_max);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_ANALYSIS_H */
