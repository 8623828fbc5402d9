/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file decay.h
 * @brief Free-decay test identification (host tier): natural frequency,
 *        total inertia, linear and quadratic damping of one DOF from a
 *        measured free-decay time series, and a CSV reader for time series.
 *
 * Model (docs/drag.md), one DOF released with no wave:
 *
 *   I_tot x'' + b_1 x' + b_2 |x'| x' + C (x - m) = 0,   I_tot = C / omega_n^2,
 *
 * C the known restoring coefficient, m the mean offset of the measurement.
 * Method: (1) the peak-decrement method: extrema of x - m between the
 * zero crossings, the logarithmic decrement per half cycle
 * delta_k = ln(|x_k| / |x_k+1|) against the mean amplitude
 * a_k = (|x_k| + |x_k+1|) / 2 is a straight line (Krylov-Bogoliubov averaging)
 *
 *   delta_k = pi b_1 / (2 I_tot omega_n) + (4 / 3) b_2 a_k / I_tot,
 *
 * fitted by weighted least squares (weights a_k^2: the decrement's noise
 * scales as 1 / a_k); the zero-crossing period gives the damped frequency,
 * corrected to omega_n by sqrt(1 - zeta^2); (2) a Levenberg-Marquardt fit of
 * the ODE solution itself (RK4 on the sample grid with substeps of at most
 * 0.04 / omega_n, forward sensitivities for the Jacobian, LAPACKE for the
 * normal equations) with unknowns omega_n, b_1, b_2, x(t_s), x'(t_s), m,
 * started from (1). Standard errors from s^2 (J^T J)^-1 (s^2 = SSR/(N - 6)),
 * propagated to b_1 = beta_1 I_tot, b_2 = beta_2 I_tot.
 *
 * The series: t strictly increasing (uneven spacing allowed), any number of
 * samples >= 16. The part before the first extremum that follows a zero
 * crossing (the release and its first transient half cycle) is not used:
 * the fit starts at that extremum t_s and runs to the end of the series.
 * Peaks are used while they stand clear of the noise (|x_k - m| >= 2 h, h =
 * max(3 sigma, 1e-3 max|x - m|) the band of the zero-crossing trigger, sigma
 * estimated from the deviations of each sample from its neighbours'
 * interpolant) and no lobe is lost in it. The series is worked on in units
 * of its own range, so any unit of x may be used (b_2 scales as 1/x).
 *
 * @note Threads: reentrant, reads only its arguments. Memory: allocates
 *       work arrays (O(n)) and frees them before returning.
 */
#ifndef GYROWEC_DECAY_H
#define GYROWEC_DECAY_H

#if defined(GW_BUILDING_RUNTIME)
#  error "decay.h is host tier: the runtime tier must not include it"
#endif
#if defined(GW_USE_FLOAT) && !defined(GW_BUILDING_LIBRARY)
#  error "decay.h is host tier (double): it is not part of the float runtime libgyrowec_f"
#endif

#include "common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Result of gw_decay_identify (output struct: the caller sets struct_size;
 *  the library writes only the fields that fit and keeps struct_size). */
typedef struct gw_decay_result {
    size_t struct_size;        /**< set by the caller (sizeof, or an older layout's size) */
    double natural_frequency;  /**< omega_n [rad/s] (undamped) */
    double inertia;            /**< I_tot = restoring / omega_n^2 [kg m^2 or kg] */
    double linear_damping;     /**< b_1 [N m s/rad or N s/m] */
    double quadratic_damping;  /**< b_2 [N m s^2/rad^2 or N s^2/m^2] (may come out slightly
                                    negative from noisy data: compare with its standard error) */
    double linear_damping_se, quadratic_damping_se, natural_frequency_se; /**< standard errors */
    double r2;                 /**< 1 - SSR/SST of the time-series fit on the samples fitted */
    size_t half_cycles;        /**< half-cycle decrements used by the peak-decrement stage */
} gw_decay_result;

/**
 * @brief Identify omega_n, I_tot, b_1, b_2 from a free-decay series (see the
 *        file comment for the model and the method).
 * @param t          n sample times [s], finite, strictly increasing.
 * @param x          n samples [rad or m] (units consistent with restoring), finite.
 * @param n          samples, >= 16 (and no more than the address space holds).
 * @param restoring  C [N m/rad or N/m], finite, > 0.
 * @param out        receives the result; untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL, n < 16 or more samples than the address
 *         space holds: nothing read, restoring <= 0, t not strictly
 *         increasing, out->struct_size < sizeof(size_t)); GW_ENONFINITE (NaN
 *         or Inf in t, x or restoring, or a range of x beyond double);
 *         GW_ENOCONV (a constant x, fewer than three half
 *         cycles above the noise, a series that does not decay, clipped
 *         (flat-topped) peaks, or the least-squares fit failed: singular
 *         Jacobian or no convergence in 200 iterations); GW_ENOMEM.
 */
GW_API gw_status gw_decay_identify(const double *t, const double *x, size_t n, double restoring,
                                   gw_decay_result *out);

/** A time series read by gw_timeseries_load (the library allocates t and x;
 *  release them with gw_timeseries_free). */
typedef struct gw_timeseries {
    size_t struct_size; /**< set by the caller to sizeof(gw_timeseries) */
    size_t n;           /**< samples */
    double *t;          /**< n times [s], strictly increasing */
    double *x;          /**< n values */
} gw_timeseries;

/**
 * @brief Read a time-series CSV: '#' comment lines anywhere, blank lines
 *        ignored, one header row (two or more column names, e.g. "t,x"),
 *        then rows of as many numbers as the header has columns; the first
 *        column is t [s] (finite, strictly increasing), the second x (finite);
 *        further columns are checked as numbers and ignored. The whole file is
 *        checked first; every malformed field is reported to log as
 *        "path:line:column: reason" (at most 20 messages, then a count).
 * @param path   file to read.
 * @param log    optional log callback (may be NULL); log_user is passed to it.
 * @param out    out->struct_size = sizeof(gw_timeseries); receives n, t, x;
 *               untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL path or out, wrong struct_size); GW_EIO
 *         (cannot open or read; not a regular file: a device, FIFO, socket
 *         or folder is refused without blocking; larger than 1 GiB); GW_EPARSE (no header, a malformed row, a
 *         non-finite number, t not increasing, fewer than 2 rows); GW_ENOMEM.
 */
GW_API gw_status gw_timeseries_load(const char *path, gw_log_fn log, void *log_user,
                                    gw_timeseries *out);

/** @brief Free the arrays of a series read by gw_timeseries_load and set n = 0,
 *         t = x = NULL; NULL is a no-op. @note Cannot fail. */
GW_API void gw_timeseries_free(gw_timeseries *ts);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_DECAY_H */
