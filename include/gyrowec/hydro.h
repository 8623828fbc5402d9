/* SPDX-License-Identifier: BSD-3-Clause */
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
#if defined(GW_USE_FLOAT) && !defined(GW_BUILDING_LIBRARY)
#  error "hydro.h is host tier (double): it is not part of the float runtime libgyrowec_f"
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

/** @brief Number of frequencies; 0 when h is NULL. Cannot fail.
 *  @note API.md name, kept: gw_hydro_frequency_count is the same count in the
 *        getter grammar (docs/code.md). */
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
 * @brief Known A_inf (API.md name, kept; gw_hydro_get_ainf in the getter grammar).
 * @return 1 and writes *a_inf (when a_inf is not NULL) if A_inf is known;
 *         0 otherwise, or when h is NULL. Cannot fail.
 */
GW_API int gw_hydro_ainf(const gw_hydro *h, double *a_inf);

/**
 * @brief Known hydrostatic restoring coefficient (API.md name, kept;
 *        gw_hydro_get_restoring in the getter grammar).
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
 * WAMIT `.out` and numeric `.1` (with `.3` and `.hst` found beside it),
 * NEMOH v2/v3/2013 results (the run folder or any file in it; results/ or
 * Results/, mesh/, Mesh/ or Mechanics/ beside it), AQWA `.LIS` and
 * `.AH1`, and Capytaine NetCDF (needs a build with libnetcdf, else
 * GW_EUNSUP). docs/formats.md lists what is read from each, the unit and
 * phase conversions (excitation always ends up in e^{+iwt}) and the
 * detection rules. Nondimensional WAMIT data is scaled with p->rho, p->g
 * (when > 0), else the file's values, else 1025 and 9.81, and ULEN from the
 * `.out` (else 1). Frequencies are sorted ascending; zero and infinite
 * frequency rows become A(0) (dropped) and A_inf.
 *
 * It is gw_bem_load (bem.h) followed by gw_bem_pair: every refusal (a body
 * index that is not 0-based in range, an impossible DOF pair, a pair or
 * heading the file does not hold) is logged.
 *
 * @param path file path (UTF-8 / native), not NULL.
 * @param p    options, or NULL for the defaults.
 * @param out  receives the new handle; untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL path/out, bad params, or the file does not
 *         hold the requested DOF pair, body or heading); GW_EIO (cannot open or read);
 *         GW_EPARSE (malformed content: every error is logged with
 *         file:line:column); GW_EUNSUP (recognised but unsupported format);
 *         GW_ENOMEM.
 */
GW_API gw_status gw_hydro_load(const char *path, const gw_hydro_load_params *p,
                                            gw_hydro **out);

/**
 * @name Provenance of loaded data
 * What gw_hydro_load found in the file besides the chosen pair. For data
 * built with gw_hydro_create these report "arrays", 0 or "unknown".
 * All are read-only and may be called from several threads at once.
 * @{
 */

/**
 * @brief Name of the format the data came from.
 * @return a static string, never NULL: "gyrowec CSV", "WAMIT .out",
 *         "WAMIT numeric (.1/.3/.hst)", "NEMOH v3 results", "NEMOH v2 results",
 *         "NEMOH 2013 results", "NEMOH results" (no Nemoh.cal), "AQWA .LIS",
 *         "AQWA .AH1", "Capytaine NetCDF"; "arrays" for gw_hydro_create;
 *         "none" when h is NULL.
 */
GW_API const char *gw_hydro_source_format(const gw_hydro *h);

/**
 * @brief The DOF pair and body that were read.
 * @param dof_i, dof_j receive 1..6; body receives the 0-based body index;
 *        each may be NULL.
 * @return 1 if known (loaded data), 0 otherwise or h NULL.
 */
GW_API int gw_hydro_dof_pair(const gw_hydro *h, int *dof_i, int *dof_j, int *body);

/** @brief Number of bodies in the source file; 0 if unknown or h NULL. */
GW_API int gw_hydro_body_count(const gw_hydro *h);

/** @brief Number of DOFs per body in the source file (usually 6); 0 if unknown. */
GW_API int gw_hydro_dof_count(const gw_hydro *h);

/** @brief Number of wave headings in the source file; 0 if none/unknown or h NULL. */
GW_API size_t gw_hydro_heading_count(const gw_hydro *h);

/**
 * @brief Wave heading k of the source file [rad], in file order.
 * @param k 0 <= k < gw_hydro_heading_count(h) (at most the first 128 are kept).
 * @return GW_OK; GW_EINVAL (NULL); GW_ESIZE (k out of range). *heading
 *         untouched on failure.
 */
GW_API gw_status gw_hydro_get_heading(const gw_hydro *h, size_t k, double *heading);

/**
 * @brief Heading of the excitation held [rad].
 * @return 1 and writes *heading (if not NULL) when the data has excitation
 *         of a known heading; 0 otherwise or h NULL.
 */
GW_API int gw_hydro_excitation_heading(const gw_hydro *h, double *heading);

/**
 * @brief Water density [kg/m^3] and gravity [m/s^2] of the data: the values
 *        used to dimensionalise it (WAMIT) or stated by the file.
 * @return 1 and writes *rho, *g (each may be NULL) if known; 0 otherwise.
 */
GW_API int gw_hydro_fluid(const gw_hydro *h, double *rho, double *g);

/**
 * @brief High-frequency added mass that is NOT the infinite-frequency limit,
 *        such as AQWA's ADDEDMASS_HF (A at 100 rad/s, LHFR option).
 *
 * gw_hydro_load never stores such a value as A_inf (gw_hydro_ainf); it is
 * reported here (and noted through the log callback) so a caller may
 * choose to use it.
 * @param omega      receives the frequency it was computed at [rad/s]; may be NULL.
 * @param added_mass receives A(omega); may be NULL.
 * @return 1 if the file had one, 0 otherwise or h NULL.
 */
GW_API int gw_hydro_ainf_high_frequency(const gw_hydro *h, double *omega, double *added_mass);

/** @} */

/**
 * @name The getter grammar (v0.3, issue 27)
 * Counts are gw_hydro_<thing>_count and getters gw_hydro_get_<thing>, both
 * returning a gw_status with the value in an out-parameter; an index out of
 * range is GW_ESIZE, a value the data does not have is GW_ESTATE. The
 * functions above that return an int or a value are the API.md / v0.2 names
 * of the same accessors and stay, as documented aliases:
 *
 * | alias (kept)                    | getter grammar                        |
 * |---------------------------------|---------------------------------------|
 * | gw_hydro_size                   | gw_hydro_frequency_count              |
 * | gw_hydro_get                    | gw_hydro_get_radiation                |
 * | gw_hydro_ainf                   | gw_hydro_get_ainf                     |
 * | gw_hydro_restoring              | gw_hydro_get_restoring                |
 * | gw_hydro_source_format          | gw_hydro_get_source_format            |
 * | gw_hydro_dof_pair               | gw_hydro_get_dof_pair                 |
 * | gw_hydro_body_count             | gw_hydro_source_body_count            |
 * | gw_hydro_dof_count              | gw_hydro_source_dof_count             |
 * | gw_hydro_heading_count          | gw_hydro_source_heading_count         |
 * | gw_hydro_excitation_heading     | gw_hydro_get_excitation_heading       |
 * | gw_hydro_fluid                  | gw_hydro_get_fluid                    |
 * | gw_hydro_ainf_high_frequency    | gw_hydro_get_ainf_high_frequency      |
 *
 * (The three source counts could not take the plain _count names: the v0.2
 * functions of those names return the count itself.) gw_hydro_has_excitation
 * is a predicate, not a getter, and is unchanged. All are read-only and may
 * be called from several threads at once; outputs are untouched on failure.
 * @{
 */

/** @brief Number of frequencies n. @return GW_OK; GW_EINVAL (NULL). */
GW_API gw_status gw_hydro_frequency_count(const gw_hydro *h, size_t *n);

/**
 * @brief Row i: omega [rad/s], A(omega) and B(omega) of the pair (as gw_hydro_get).
 * @param i 0 <= i < the frequency count.
 * @return GW_OK; GW_EINVAL (NULL); GW_ESIZE (i out of range).
 */
GW_API gw_status gw_hydro_get_radiation(const gw_hydro *h, size_t i, double *omega, double *added_mass,
                                        double *damping);

/** @brief A_inf of the pair. @return GW_OK; GW_EINVAL (NULL); GW_ESTATE (not known). */
GW_API gw_status gw_hydro_get_ainf(const gw_hydro *h, double *a_inf);

/** @brief Hydrostatic restoring [N m/rad] (pitch pair; SI of the pair otherwise).
 *  @return GW_OK; GW_EINVAL (NULL); GW_ESTATE (not known). */
GW_API gw_status gw_hydro_get_restoring(const gw_hydro *h, double *c);

/** @brief The format name of gw_hydro_source_format (a static string).
 *  @return GW_OK; GW_EINVAL (NULL). */
GW_API gw_status gw_hydro_get_source_format(const gw_hydro *h, const char **format);

/** @brief The DOF pair (1..6) and 0-based body read; each output may be NULL.
 *  @return GW_OK; GW_EINVAL (h NULL); GW_ESTATE (not loaded from a file). */
GW_API gw_status gw_hydro_get_dof_pair(const gw_hydro *h, int *dof_i, int *dof_j, int *body);

/** @brief Number of bodies in the source file (0: unknown). @return GW_OK; GW_EINVAL (NULL). */
GW_API gw_status gw_hydro_source_body_count(const gw_hydro *h, size_t *n);

/** @brief Number of DOFs per body in the source file (0: unknown). @return GW_OK; GW_EINVAL (NULL). */
GW_API gw_status gw_hydro_source_dof_count(const gw_hydro *h, size_t *n);

/** @brief Number of wave headings in the source file (0: none or unknown); gw_hydro_get_heading
 *         reads the first 128. @return GW_OK; GW_EINVAL (NULL). */
GW_API gw_status gw_hydro_source_heading_count(const gw_hydro *h, size_t *n);

/** @brief Heading of the excitation held [rad].
 *  @return GW_OK; GW_EINVAL (NULL); GW_ESTATE (no excitation, or its heading is not known). */
GW_API gw_status gw_hydro_get_excitation_heading(const gw_hydro *h, double *heading);

/** @brief rho [kg/m^3] and g [m/s^2] of the data (each output may be NULL).
 *  @return GW_OK; GW_EINVAL (h NULL); GW_ESTATE (not known). */
GW_API gw_status gw_hydro_get_fluid(const gw_hydro *h, double *rho, double *g);

/** @brief The high-frequency added mass of gw_hydro_ainf_high_frequency (each output may be NULL).
 *  @return GW_OK; GW_EINVAL (h NULL); GW_ESTATE (the file had none). */
GW_API gw_status gw_hydro_get_ainf_high_frequency(const gw_hydro *h, double *omega, double *added_mass);

/** @} */

/** @brief Release h; NULL is a no-op. */
GW_API void gw_hydro_free(gw_hydro *h);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_HYDRO_H */
