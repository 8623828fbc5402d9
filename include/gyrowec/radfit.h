/**
 * @file radfit.h
 * @brief Radiation identification: a stable, passive rational kernel
 *        K(s) = P(s)/Q(s) fitted to A(w), B(w) (host tier).
 *
 * K(jw) = B(w) + jw (A(w) - A_inf). deg Q = n (monic), deg P = n-1,
 * P(0) = 0. Levy then Sanathanan-Koerner iterations, real stacked least
 * squares by QR (LAPACK), stability enforced inside the iteration,
 * passivity checked exactly and repaired. See docs/physics.md section 3.
 *
 * @note Threads: a fitted gw_radfit is immutable and may be shared read-only.
 */
#ifndef GYROWEC_RADFIT_H
#define GYROWEC_RADFIT_H

#if defined(GW_BUILDING_RUNTIME)
#  error "radfit.h is host tier: the runtime tier must not include it"
#endif

#include "common.h"
#include "hydro.h"
#include "cummins.h"

#ifdef __cplusplus
extern "C" {
#endif

/** How A_inf is obtained. */
typedef enum gw_ainf_mode {
    GW_AINF_AUTO,      /**< KNOWN if the data has A_inf, else ESTIMATE */
    GW_AINF_KNOWN,     /**< use the data's A_inf (GW_ESTATE if it has none) */
    GW_AINF_ESTIMATE   /**< estimate A_inf jointly with K(s) */
} gw_ainf_mode;

/** Identification options; fill with gw_radfit_params_init(). */
typedef struct gw_radfit_params {
    size_t struct_size;        /**< sizeof(gw_radfit_params), set by init */
    int order_min, order_max;  /**< 1 <= min <= max <= GW_MAX_RAD_ORDER; default 2, 12 */
    double r2_min;             /**< R^2 of BOTH A and B must reach it; (0, 1]; default 0.99 */
    int iterations;            /**< Sanathanan-Koerner iterations >= 1; default 20 */
    double omega_min, omega_max; /**< fitting band [rad/s]; 0 = whole data range */
    gw_ainf_mode ainf_mode;    /**< default GW_AINF_AUTO */
    int enforce_stability;     /**< default 1 */
    int enforce_passivity;     /**< default 1 */
    gw_log_fn log;             /**< optional progress and bad-point reports */
    void *log_user;
} gw_radfit_params;

/** @brief Fill p with defaults. @return GW_OK; GW_EINVAL. */
GW_API gw_status gw_radfit_params_init(gw_radfit_params *p);

/** Opaque fitted (or given) radiation model. */
typedef struct gw_radfit gw_radfit;

/**
 * @brief Identify K(s) from data.
 * @return GW_OK; GW_EINVAL (NULL, bad params); GW_ENONFINITE; GW_ESIZE (too
 *         few points in the band for the order); GW_ESTATE (KNOWN without
 *         A_inf); GW_ESING; GW_ENOCONV (no order reaches r2_min: *out is
 *         untouched; see the log for the best order); GW_ENOMEM.
 */
GW_API gw_status gw_radfit_identify(const gw_hydro *data, const gw_radfit_params *p, gw_radfit **out);

/**
 * @brief Build a model from a transfer function.
 * @param order n, 1..GW_MAX_RAD_ORDER.
 * @param num   n coefficients of P, descending powers (degree n-1).
 * @param den   n+1 coefficients of Q, descending powers; normalised to monic.
 * @param a_inf infinite-frequency added mass [kg m^2], finite.
 * @return GW_OK; GW_EINVAL (NULL, order out of range, den[0] == 0);
 *         GW_ENONFINITE; GW_ENOMEM.
 */
GW_API gw_status gw_radfit_from_tf(size_t order, const double *num, const double *den, double a_inf,
                                   gw_radfit **out);

/** @brief Order n of the model; 0 when f is NULL. */
GW_API size_t gw_radfit_order(const gw_radfit *f);

/** @brief Transfer function: num (n values), den (n+1 values, monic). @return GW_OK; GW_EINVAL. */
GW_API gw_status gw_radfit_tf(const gw_radfit *f, double *num, double *den);

/** @brief A_inf, known or estimated [kg m^2]; NAN when f is NULL. */
GW_API double gw_radfit_ainf(const gw_radfit *f);

/** @brief Poles (n entries each). @return GW_OK; GW_EINVAL; GW_ESING. */
GW_API gw_status gw_radfit_poles(const gw_radfit *f, double *re, double *im);

/** @brief K(jw) [N m s/rad]. @return GW_OK; GW_EINVAL; GW_ENONFINITE. */
GW_API gw_status gw_radfit_kernel(const gw_radfit *f, double omega, double *re, double *im);

/** @brief A(w) = A_inf + Im K / w and B(w) = Re K at omega > 0. @return GW_OK; GW_EINVAL; GW_ENONFINITE. */
GW_API gw_status gw_radfit_eval(const gw_radfit *f, double omega, double *added_mass, double *damping);

/** @brief Impulse response k(t) [N m/rad], t >= 0, analytic from the realisation. */
GW_API gw_status gw_radfit_impulse(const gw_radfit *f, double t, double *k);

/** Fit quality. */
typedef struct gw_radfit_quality {
    double r2_added_mass, r2_damping;  /**< on the fitting band */
    double max_pole_real;              /**< < 0 when stable [rad/s] */
    double passivity_margin;           /**< min Re K(jw) / max |K(jw)| on a dense grid
                                            spanning 0.01x..100x the band; >= 0 passive */
    int iterations;                    /**< SK iterations performed at the chosen order */
    size_t points_used;                /**< data points in the band after bad-point removal */
    double omega_min, omega_max;       /**< band actually fitted [rad/s] */
} gw_radfit_quality;

/** @brief Quality of an identified model (zeros/NaN where not applicable). @return GW_OK; GW_EINVAL. */
GW_API gw_status gw_radfit_get_quality(const gw_radfit *f, gw_radfit_quality *q);

/**
 * @brief Real state-space realisation (block-diagonal modal or balanced,
 *        well conditioned) into a gw_radiation for the runtime tier.
 * @return GW_OK; GW_EINVAL; GW_ESIZE (order > GW_MAX_RAD_ORDER); GW_ESING.
 */
GW_API gw_status gw_radfit_state_space(const gw_radfit *f, gw_radiation *out);

/** @brief Release f; NULL is a no-op. */
GW_API void gw_radfit_free(gw_radfit *f);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_RADFIT_H */
