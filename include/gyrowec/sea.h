/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file sea.h
 * @brief Sea states: wave spectra and irregular excitation moments built
 *        from a spectrum and an excitation RAO (host tier).
 *
 * Spectra (one-sided, in angular frequency, S(w) [m^2 s]), both normalised
 * so that m0 = int_0^inf S dw = Hs^2/16 exactly (docs/analysis.md):
 *
 * - Pierson-Moskowitz / Bretschneider (Hs, Tp), w_p = 2 pi / Tp:
 *   S_PM(w) = (5/16) Hs^2 w_p^4 w^-5 exp(-5/4 (w_p/w)^4).
 *   Closed form: its m0 is Hs^2/16 analytically.
 * - JONSWAP (Hs, Tp, gamma): S_J(w) = alpha(gamma) S_PM(w) gamma^r(w),
 *   r = exp(-(w - w_p)^2 / (2 sigma^2 w_p^2)), sigma = 0.07 (w <= w_p),
 *   0.09 (w > w_p). alpha is computed numerically (Gauss-Legendre quadrature
 *   in x = w_p/w, where the integrand is smooth and decays like
 *   exp(-1.25 x^4)) so that m0 = Hs^2/16 to ~1e-12; it is close to the
 *   DNV-RP-C205 approximation 1 - 0.287 ln(gamma).
 *
 * Irregular wave (physics.md section 5): the band [omega_min, omega_max] is
 * cut into N = components bins of equal width dw; component i has a random
 * frequency w_i uniform inside bin i (so the record never repeats: no common
 * period), amplitude a_i = sqrt(2 S(w_i) dw) and a uniform random phase
 * theta_i in [0, 2 pi). The excitation moment component is
 *   M_i(t) = |X(w_i)| a_i cos(w_i t + arg X(w_i) + theta_i),
 * with X the excitation moment per metre of wave amplitude (phase e^{+iwt}).
 * The random numbers come from a splitmix64 generator seeded by
 * gw_sea_params.seed: the same parameters give bit-identical components on
 * every call and thread; there is no global state.
 *
 * @note Threads: every function is reentrant and touches only its arguments.
 * @note Memory: nothing allocates; gw_sea_wave fills a caller buffer.
 */
#ifndef GYROWEC_SEA_H
#define GYROWEC_SEA_H

#if defined(GW_BUILDING_RUNTIME)
#  error "sea.h is host tier: the runtime tier must not include it"
#endif
#if defined(GW_USE_FLOAT) && !defined(GW_BUILDING_LIBRARY)
#  error "sea.h is host tier (double): it is not part of the float runtime libgyrowec_f"
#endif

#include "common.h"
#include "hydro.h"
#include "wave.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Spectrum shape. */
typedef enum gw_spectrum {
    GW_SPECTRUM_PM,       /**< Pierson-Moskowitz / Bretschneider (Hs, Tp) */
    GW_SPECTRUM_JONSWAP   /**< JONSWAP (Hs, Tp, gamma), sigma 0.07 / 0.09 */
} gw_spectrum;

/** Largest number of components gw_sea_wave accepts. */
#define GW_SEA_MAX_COMPONENTS 1000000u

/** Sea-state parameters; fill with gw_sea_params_init(). */
typedef struct gw_sea_params {
    size_t struct_size;        /**< sizeof(gw_sea_params), set by init */
    gw_spectrum spectrum;      /**< default GW_SPECTRUM_JONSWAP */
    double hs;                 /**< significant wave height Hs = 4 sqrt(m0) [m], >= 0; default 1 */
    double tp;                 /**< peak period [s], >= 1e-300 (smaller, e.g. denormal, values
                                    have no representable peak frequency: GW_EINVAL); default 8 */
    double gamma;              /**< JONSWAP peak enhancement, 1..20 (1 = PM); default 3.3;
                                    must be finite, range checked only for JONSWAP */
    size_t components;         /**< number of wave components, 1..GW_SEA_MAX_COMPONENTS; default 200 */
    double omega_min;          /**< band lower edge [rad/s], >= 0; both 0 (default) = automatic */
    double omega_max;          /**< band upper edge [rad/s], > omega_min; both 0 = automatic:
                                    [0.5 w_p, 4 w_p], which holds > 99.4 % of m0 for PM */
    unsigned long long seed;   /**< random frequencies and phases; default 1 */
} gw_sea_params;

/**
 * @brief Fill p with defaults: JONSWAP, Hs 1 m, Tp 8 s, gamma 3.3,
 *        200 components, automatic band, seed 1.
 * @return GW_OK; GW_EINVAL (p NULL).
 */
GW_API gw_status gw_sea_params_init(gw_sea_params *p);

/**
 * @brief Check a sea-state parameter set in full.
 * @return GW_OK; GW_EINVAL (NULL, wrong struct_size, unknown spectrum,
 *         hs < 0, tp < 1e-300 (including tp <= 0 and denormal tp), gamma out of 1..20 for JONSWAP, components 0 or
 *         too many, band edges negative, only one edge set, or
 *         omega_max <= omega_min); GW_ENONFINITE (NaN/Inf anywhere).
 */
GW_API gw_status gw_sea_params_check(const gw_sea_params *p);

/**
 * @brief Spectral density S(omega) [m^2 s] (one-sided, angular frequency).
 * @param p     sea state (the band and seed are not used).
 * @param omega [rad/s], finite, >= 0 (S(0) = 0).
 * @param s     receives S; untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL, invalid p, omega < 0); GW_ENONFINITE.
 * @note JONSWAP recomputes its normalisation (~400 exp) on each call;
 *       gw_sea_wave computes it once.
 */
GW_API gw_status gw_sea_spectrum(const gw_sea_params *p, double omega, double *s);

/**
 * @brief Spectral moment m_k = int_0^inf w^k S(w) dw over the whole spectrum
 *        (not the band) [m^2 (rad/s)^k].
 * @param k -4..3 (m_4 diverges for both spectra: S ~ w^-5).
 * @return GW_OK; GW_EINVAL (NULL, invalid p, k out of range).
 *         *m untouched on failure.
 */
GW_API gw_status gw_sea_moment(const gw_sea_params *p, int k, double *m);

/**
 * @brief Energy period Te = 2 pi m_{-1} / m0 [s] (PM: Te = 0.8572 Tp).
 * @return GW_OK; GW_EINVAL (NULL, invalid p, hs == 0). *te untouched on failure.
 */
GW_API gw_status gw_sea_energy_period(const gw_sea_params *p, double *te);

/**
 * @brief Deep-water wave energy flux per metre of crest [W/m]:
 *        J = rho g^2 m_{-1} / 2 = rho g^2 Hs^2 Te / (64 pi)
 *        (group velocity g / (2 w), deep-water dispersion w^2 = g kappa).
 * @param rho water density [kg/m^3], > 0 (e.g. 1025).
 * @param g   gravity [m/s^2], > 0 (e.g. 9.81).
 * @return GW_OK; GW_EINVAL; GW_ENONFINITE. *flux untouched on failure.
 */
GW_API gw_status gw_sea_energy_flux(const gw_sea_params *p, double rho, double g, double *flux);

/**
 * @brief Resolve the frequency band actually used by gw_sea_wave
 *        (the automatic band when both edges are 0).
 * @return GW_OK; GW_EINVAL (invalid p). Outputs untouched on failure.
 */
GW_API gw_status gw_sea_band(const gw_sea_params *p, double *omega_min, double *omega_max);

/**
 * @brief Build the irregular excitation moment of a sea state.
 *
 * Component i of the result: amplitude |X(w_i)| a_i [N m], frequency w_i
 * [rad/s], phase arg X(w_i) + theta_i [rad] (see the file comment), so that
 * gw_wave_moment(out, t) is the excitation moment M(t) [N m]. X(w) is
 * interpolated linearly in frequency, separately in magnitude and in
 * (unwrapped) phase, from the excitation columns of rao.
 *
 * @param p   sea state.
 * @param rao hydrodynamic data with excitation columns (moment per metre of
 *            wave amplitude), or NULL for a unit RAO: the components are
 *            then the wave elevation eta(t) [m] itself (multiply the
 *            amplitudes by a constant |X| [N m/m] for a flat RAO).
 * @param buf caller array of cap components, receives p->components entries.
 * @param cap number of entries in buf.
 * @param out receives n = p->components and components = buf.
 * @return GW_OK; GW_EINVAL (NULL, invalid p); GW_ENONFINITE (an input not
 *         finite, or a component's amplitude overflows, e.g. hs = 1e300);
 *         GW_ESTATE (rao has no excitation columns);
 *         GW_ESIZE (the band is not inside rao's frequency range);
 *         GW_ENOMEM (cap < p->components).
 *         On failure buf and out are untouched.
 * @note The components are deterministic functions of p (and rao): the same
 *       seed gives the same wave, bit for bit. The band-limited variance is
 *       sum a_i^2 / 2, close to (not exactly) the band's share of Hs^2/16.
 */
GW_API gw_status gw_sea_wave(const gw_sea_params *p, const gw_hydro *rao, gw_wave_component *buf,
                             size_t cap, gw_wave *out);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_SEA_H */
