/**
 * @file hydro.h
 * @brief Frequency-domain hydrodynamic data of one DOF pair (host tier).
 *
 * A gw_hydro holds added mass A(w), radiation damping B(w) and, optionally,
 * the excitation moment per metre of wave amplitude X(w), the
 * infinite-frequency added mass A_inf and the hydrostatic restoring
 * coefficient, for one (dof_i, dof_j) pair of one body. It is built from
 * arrays (gw_hydro_create) or read from a file (gw_hydro_load).
 *
 * SI units: omega [rad/s], added mass [kg m^2] (rotational) or [kg],
 * damping [N m s/rad] or [N s/m], excitation [N m/m] or [N/m] per metre of
 * wave amplitude, with phase convention e^{+i w t} (WAMIT).
 *
 * @note Memory: create/load allocate one block; gw_hydro_free releases it.
 * @note Threads: a gw_hydro may be read from several threads at once;
 *       setters need exclusive access.
 */
#ifndef GYROWEC_HYDRO_H
#define GYROWEC_HYDRO_H

#if defined(GW_BUILDING_RUNTIME)
#  error "hydro.h is host tier: the runtime tier must not include it"
#endif

#include "common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Opaque handle to frequency-domain data of one DOF pair. */
typedef struct gw_hydro gw_hydro;

/** Smallest number of frequencies gw_hydro_create accepts. */
#define GW_HYDRO_MIN_POINTS 4

/**
 * @brief Build a data set from arrays (copied).
 * @param n          number of frequencies, >= GW_HYDRO_MIN_POINTS.
 * @param omega      n frequencies [rad/s]: finite, > 0, strictly increasing.
 * @param added_mass n values of A(w), finite.
 * @param damping    n values of B(w), finite.
 * @param out        receives the new handle; untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL pointer, omega <= 0 or not strictly
 *         increasing); GW_ESIZE (n too small); GW_ENONFINITE (NaN/Inf in any
 *         array); GW_ENOMEM.
 */
GW_API gw_status gw_hydro_create(size_t n, const double *omega, const double *added_mass,
                                              const double *damping, gw_hydro **out);

/**
 * @brief Set the known infinite-frequency added mass A_inf.
 * @return GW_OK; GW_EINVAL (h NULL); GW_ENONFINITE. On failure h is unchanged.
 */
GW_API gw_status gw_hydro_set_ainf(gw_hydro *h, double a_inf);

/**
 * @brief Set the excitation moment per metre of wave amplitude at each omega.
 * @param re, im n values each (n = gw_hydro_size(h)), finite; phase e^{+iwt}.
 * @return GW_OK; GW_EINVAL (NULL); GW_ENONFINITE. On failure h is unchanged.
 */
GW_API gw_status gw_hydro_set_excitation(gw_hydro *h, const double *re, const double *im);

/**
 * @brief Set the hydrostatic restoring coefficient [N m/rad] (may be negative:
 *        a statically unstable body as modelled).
 * @return GW_OK; GW_EINVAL (h NULL); GW_ENONFINITE.
 */
GW_API gw_status gw_hydro_set_restoring(gw_hydro *h, double c);

/** @brief Number of frequencies; 0 when h is NULL. Cannot fail. */
GW_API size_t gw_hydro_size(const gw_hydro *h);

/**
 * @brief Row i of the data.
 * @param i 0 <= i < gw_hydro_size(h).
 * @param omega, added_mass, damping outputs, all required; untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL); GW_ESIZE (i out of range).
 */
GW_API gw_status gw_hydro_get(const gw_hydro *h, size_t i, double *omega, double *added_mass,
                              double *damping);

/**
 * @brief Known A_inf.
 * @return 1 and writes *a_inf (when a_inf is not NULL) if A_inf is known;
 *         0 otherwise, or when h is NULL. Cannot fail.
 */
GW_API int gw_hydro_ainf(const gw_hydro *h, double *a_inf);

/**
 * @brief Known hydrostatic restoring coefficient.
 * @return 1 and writes *c (when c is not NULL) if known; 0 otherwise or h NULL.
 */
GW_API int gw_hydro_restoring(const gw_hydro *h, double *c);

/** @brief 1 if the data has excitation columns, 0 otherwise or h NULL. */
GW_API int gw_hydro_has_excitation(const gw_hydro *h);

/**
 * @brief Excitation at row i, per metre of wave amplitude, phase e^{+iwt}.
 * @return GW_OK; GW_EINVAL (NULL); GW_ESIZE (i out of range); GW_ESTATE (the
 *         data has no excitation). Outputs untouched on failure.
 */
GW_API gw_status gw_hydro_get_excitation(const gw_hydro *h, size_t i, double *re, double *im);

/** Options of gw_hydro_load; fill with gw_hydro_load_params_init(). */
typedef struct gw_hydro_load_params {
    size_t struct_size;   /**< sizeof(gw_hydro_load_params), set by init */
    int dof_i, dof_j;     /**< 1..6 (surge..yaw); default 5, 5 (pitch-pitch) */
    int body;             /**< 0-based body index in multi-body files; default 0 */
    double rho, g;        /**< [kg/m^3], [m/s^2] where the format is nondimensional;
                               0 = file's value, else 1025, 9.81; >= 0, finite */
    double heading;       /**< wave heading [rad] for excitation; NAN (default) = file's first */
    gw_log_fn log;        /**< optional: receives every parse error (file:line:column: ...) */
    void *log_user;       /**< passed to log */
} gw_hydro_load_params;

/**
 * @brief Fill p with defaults (dof 5,5; body 0; rho = g = 0; heading NAN; no log).
 * @return GW_OK; GW_EINVAL (p NULL).
 */
GW_API gw_status gw_hydro_load_params_init(gw_hydro_load_params *p);

/**
 * @brief Read a data file; the format is detected from its content.
 *
 * Formats: the CSV of shared/data/hydro (`#` comment lines, one header row,
 * rows `omega,A,B[,Fexc_re,Fexc_im]`; comment lines of the form
 * `# Aij_inf = <number>` and `# Cij = <number>` give A_inf and restoring).
 * WAMIT, NEMOH, AQWA and Capytaine files are recognised and return
 * GW_EUNSUP until their readers land.
 *
 * @param path file path (UTF-8 / native), not NULL.
 * @param p    options, or NULL for the defaults.
 * @param out  receives the new handle; untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL path/out, bad params, or the file holds
 *         another DOF pair than requested); GW_EIO (cannot open or read);
 *         GW_EPARSE (malformed content: every error is logged with
 *         file:line:column); GW_EUNSUP (recognised but unsupported format);
 *         GW_ENOMEM.
 */
GW_API gw_status gw_hydro_load(const char *path, const gw_hydro_load_params *p,
                                            gw_hydro **out);

/** @brief Release h; NULL is a no-op. */
GW_API void gw_hydro_free(gw_hydro *h);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_HYDRO_H */
