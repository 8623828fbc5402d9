/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file bem.h
 * @brief Everything a BEM output file holds: all bodies, all 6Nb x 6Nb
 *        radiation pairs per frequency, A_inf, restoring, excitation per
 *        body and heading, fluid properties (host tier).
 *
 * Added in v0.2 (docs/api-changes.md; readers and datasets in docs/bem.md
 * and docs/formats.md). Matrices are row-major 6x6 per
 * frequency; DOF order surge, sway, heave, roll, pitch, yaw; body indices are
 * 0-based; excitation uses e^{+iwt} and is per metre of wave amplitude.
 * A gw_bem is immutable after gw_bem_load and may be shared read-only
 * between threads.
 * @note Memory: gw_bem_load allocates; gw_bem_free releases. Getters copy
 *       into caller arrays of the documented lengths.
 */
#ifndef GYROWEC_BEM_H
#define GYROWEC_BEM_H

#include "common.h"
#include "hydro.h"

#ifdef __cplusplus
extern "C" {
#endif

/** All bodies, DOFs, frequencies and headings of one BEM file. */
typedef struct gw_bem gw_bem;

/**
 * @brief Load a BEM file whole: same formats and content detection as
 *        gw_hydro_load (CSV, WAMIT .out / .1+.3+.hst, NEMOH run folder,
 *        AQWA .AH1 / .LIS, Capytaine NetCDF), every body and DOF pair.
 *
 * Values are SI and e^{+iwt} (docs/formats.md lists each format's
 * conversions). Modes omitted by the file (WAMIT leaves out pairs that are
 * zero by symmetry) read as 0. A CSV holds one pair of one body: the pair
 * its header names (A55...), else p->dof_i, p->dof_j. Only regular files
 * (or a NEMOH folder) are read, at most 512 MiB. Loads are reentrant, except
 * that BEMIO .h5 files go through libhdf5, which (as Debian builds it) is not
 * thread-safe: do not load .h5 files from several threads at once.
 * @param path file or NEMOH run folder, not NULL.
 * @param p    options (rho, g for nondimensional WAMIT data, log); dof_i,
 *             dof_j (1..6) name the pair of a header-less CSV; body (>= 0)
 *             and heading are not used but checked as gw_hydro_load checks
 *             them. NULL = defaults.
 * @param out  receives the new object; untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL path/out, bad params, e.g. dof_i 0 or 7,
 *         body < 0: logged naming the field); GW_ENONFINITE (rho, g or
 *         heading not finite; a value that overflows once scaled to SI, e.g.
 *         a WAMIT .1 with rho = 1e300); GW_EIO (cannot open or read, not a
 *         regular file, too large); GW_EPARSE (malformed content, every
 *         problem logged with file:line:column); GW_EUNSUP (a format or
 *         layout this build cannot read, e.g. NetCDF without libnetcdf);
 *         GW_ENOMEM.
 */
GW_API gw_status gw_bem_load(const char *path, const gw_hydro_load_params *p, gw_bem **out);

/**
 * Caller arrays for gw_bem_create (v0.3): SI, e^{+iwt}, per metre of wave
 * amplitude, the layout the getters use across all bodies. Modes are
 * m = 6 * body + dof - 1 (0-based), Nm = 6 Nb. Fill with gw_bem_arrays_init.
 */
typedef struct gw_bem_arrays {
    size_t struct_size;        /**< sizeof(gw_bem_arrays), set by init */
    size_t n_bodies;           /**< Nb, 1..1000 */
    size_t n_frequencies;      /**< n >= GW_HYDRO_MIN_POINTS */
    const double *omega;       /**< n [rad/s]: finite, > 0, strictly increasing */
    const double *added_mass;  /**< n x Nm x Nm, [f*Nm*Nm + i*Nm + j]: force mode i, motion mode j */
    const double *damping;     /**< same layout, [N s/m], [N s], [N m s/rad] */
    const double *a_inf;       /**< Nm x Nm [i*Nm + j], or NULL (none) */
    const double *restoring;   /**< Nb x 36 [body*36 + 6*(i-1) + (j-1)], or NULL (none) */
    size_t n_headings;         /**< nh; 0 = no excitation */
    const double *headings;    /**< nh [rad], distinct; NULL when nh = 0 */
    const double *exc_re;      /**< nh x n x Nm [(k*n + f)*Nm + i], or NULL when nh = 0 */
    const double *exc_im;      /**< same layout */
    double rho, g;             /**< [kg/m^3], [m/s^2]: both > 0, or both 0 (not stated; default) */
    double depth;              /**< [m] > 0, INFINITY (deep) or NAN (not stated; default) */
    const char *const *body_names; /**< Nb strings, or NULL; each is copied as the file readers
                                        copy names: leading and trailing blanks dropped, control
                                        characters made blanks, cut after its first 255 bytes */
} gw_bem_arrays;

/**
 * @brief Defaults: every pointer NULL, counts 0, rho = g = 0, depth NAN.
 * @return GW_OK; GW_EINVAL (NULL).
 */
GW_API gw_status gw_bem_arrays_init(gw_bem_arrays *a);

/**
 * @brief Build a gw_bem from arrays a program holds in memory (copied), so
 *        the getters, gw_bem_pair, gw_radfit_identify_body and
 *        gw_bem_write_h5 work on them as on a loaded file. Every pair is
 *        present (zeros where the caller has none); gw_bem_get_format says
 *        "arrays", gw_bem_get_rescaled 0. (One DOF pair: gw_hydro_create.)
 * @param arrays see gw_bem_arrays; struct_size as set by gw_bem_arrays_init.
 * @param out receives the new object; untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL, bad struct_size, a required array NULL,
 *         omega not > 0 increasing, repeated heading, excitation given with
 *         n_headings = 0 or the reverse, rho/g negative or only one of them,
 *         depth <= 0, a NULL body name); GW_ESIZE (Nb, n or nh out of range,
 *         more than 2^25 values per array); GW_ENONFINITE (NaN/Inf in an
 *         array, rho or g); GW_ENOMEM.
 */
GW_API gw_status gw_bem_create(const gw_bem_arrays *arrays, gw_bem **out);

/** @brief Number of bodies Nb (0 for NULL). Cannot fail.
 *  @note API.md names, kept: gw_bem_bodies, gw_bem_frequencies and gw_bem_headings
 *        are the aliases of gw_bem_body_count, gw_bem_frequency_count and
 *        gw_bem_heading_count below (the getter grammar, docs/code.md). */
GW_API size_t gw_bem_bodies(const gw_bem *b);

/** @brief Number of frequencies n (0 for NULL); at least GW_HYDRO_MIN_POINTS. Cannot fail. */
GW_API size_t gw_bem_frequencies(const gw_bem *b);

/** @brief Number of wave headings (0 for NULL or a file without excitation). Cannot fail. */
GW_API size_t gw_bem_headings(const gw_bem *b);

/**
 * @brief The counts in the getter grammar (v0.3, issue 27): bodies Nb,
 *        frequencies n, wave headings (0 for a file without excitation).
 * @return GW_OK; GW_EINVAL (NULL). *n untouched on failure.
 */
GW_API gw_status gw_bem_body_count(const gw_bem *b, size_t *n);
GW_API gw_status gw_bem_frequency_count(const gw_bem *b, size_t *n); /**< @copydoc gw_bem_body_count */
GW_API gw_status gw_bem_heading_count(const gw_bem *b, size_t *n);   /**< @copydoc gw_bem_body_count */

/**
 * @brief The n frequencies [rad/s], strictly increasing, finite, > 0.
 * @param omega caller array of gw_bem_frequencies(b) values.
 * @return GW_OK; GW_EINVAL (NULL).
 */
GW_API gw_status gw_bem_get_omega(const gw_bem *b, double *omega);

/**
 * @brief Heading k [rad], in file order (0 = waves travelling along +x).
 * @return GW_OK; GW_EINVAL (NULL); GW_ESIZE (k >= gw_bem_headings(b)).
 *         *beta untouched on failure.
 */
GW_API gw_status gw_bem_get_heading(const gw_bem *b, size_t k, double *beta);

/**
 * @brief Radiation block of body_i (force rows) and body_j (motion columns).
 * @param added_mass, damping caller arrays of n x 36 values each, row-major
 *        6x6 per frequency (entry [f*36 + 6*(i-1) + (j-1)] for DOFs i, j in
 *        1..6): [kg], [kg m], [kg m^2] and [N s/m], [N s], [N m s/rad].
 *        Either may be NULL.
 * @return GW_OK; GW_EINVAL (b NULL); GW_ESIZE (a body index >= Nb; 0-based).
 */
GW_API gw_status gw_bem_get_radiation(const gw_bem *b, size_t body_i, size_t body_j,
                                      double *added_mass, double *damping);

/**
 * @brief Infinite-frequency added mass of the block (6x6 row-major, SI).
 * @return GW_OK; GW_EINVAL (NULL); GW_ESIZE (body index out of range);
 *         GW_ESTATE (the file gives no A_inf for this block). a_inf is
 *         untouched on failure.
 */
GW_API gw_status gw_bem_get_ainf(const gw_bem *b, size_t body_i, size_t body_j, double a_inf[36]);

/**
 * @brief Hydrostatic restoring of one body (6x6 row-major: [N/m], [N/rad],
 *        [N m/rad]), as the file gives it (may include gravity terms).
 * @return GW_OK; GW_EINVAL (NULL); GW_ESIZE (body >= Nb); GW_ESTATE (the
 *         file gives no restoring for this body).
 */
GW_API gw_status gw_bem_get_restoring(const gw_bem *b, size_t body, double c[36]);

/**
 * @brief Excitation of one body at heading k, per metre of wave amplitude,
 *        e^{+iwt}: force [N/m] or moment [N m/m] of DOF d at frequency f in
 *        re[f*6 + d-1], im[f*6 + d-1].
 * @param re, im caller arrays of n x 6 values each, not NULL.
 * @return GW_OK; GW_EINVAL (NULL); GW_ESIZE (body or heading out of range);
 *         GW_ESTATE (no excitation for this body / the file has none).
 */
GW_API gw_status gw_bem_get_excitation(const gw_bem *b, size_t body, size_t heading,
                                       double *re, double *im);

/**
 * @brief Fluid density [kg/m^3], gravity [m/s^2] and water depth [m]
 *        (INFINITY = deep water, NAN = not stated by the file): the values
 *        the file states or, for nondimensional WAMIT data, the ones used.
 *        Each output may be NULL.
 * @return GW_OK; GW_EINVAL (b NULL); GW_ESTATE (the file states neither
 *         rho nor g, e.g. a NEMOH folder without Nemoh.cal or a CSV).
 */
GW_API gw_status gw_bem_get_fluid(const gw_bem *b, double *rho, double *g, double *depth);

/**
 * @name What a conversion is checked with (v0.3)
 * Borrowed strings stay valid until gw_bem_free; all may be called from
 * several threads at once.
 * @{
 */

/**
 * @brief Name of a body as the file states it (BEMIO /body<k>/properties/name,
 *        WAMIT's geometry file names, Capytaine's body_name, gw_bem_create's).
 * @param body 0-based.
 * @param name receives a NUL-terminated string owned by b.
 * @return GW_OK; GW_EINVAL (NULL); GW_ESIZE (body >= Nb); GW_ESTATE (the file
 *         names no body). *name untouched on failure.
 */
GW_API gw_status gw_bem_get_body_name(const gw_bem *b, size_t body, const char **name);

/**
 * @brief The format read, as gw_hydro_source_format names it ("WAMIT .out",
 *        "WEC-Sim BEMIO .h5", ...; "arrays" for gw_bem_create).
 * @return GW_OK; GW_EINVAL (NULL).
 */
GW_API gw_status gw_bem_get_format(const gw_bem *b, const char **format);

/**
 * @brief The program that wrote the file and its version, as the file states
 *        them: "WAMIT" and "7.2(x64)" from a .out banner; "bemio (Python)" and
 *        /bemio_information/version; "WEC-Sim BEMIO (writeBEMIOH5)" (no
 *        version: recognised by its layout); "gyrowec" and its version for
 *        files gw_bem_write_h5 wrote. "" where one of the two is not stated.
 * @param writer, version each may be NULL.
 * @return GW_OK; GW_EINVAL (b NULL); GW_ESTATE (the file states neither).
 */
GW_API gw_status gw_bem_get_writer(const gw_bem *b, const char **writer, const char **version);

/**
 * @brief The BEM solver that computed the data: "WAMIT", "NEMOH", "AQWA",
 *        "Capytaine" for native files, /bem_data/code for BEMIO files.
 * @return GW_OK; GW_EINVAL (NULL); GW_ESTATE (not known: a CSV, a BEMIO file
 *         without /bem_data/code, gw_bem_create).
 */
GW_API gw_status gw_bem_get_solver(const gw_bem *b, const char **solver);

/**
 * @brief Whether the file's values were normalised and scaled to SI on
 *        reading (WAMIT: rho, g, ULEN; BEMIO with scaled = 0: rho, rho*omega,
 *        rho*g), and what decided it (for BEMIO files without the scaled
 *        flag: the order of magnitude, e.g. "dimensional by A33 / C33^1.5").
 * @param rescaled receives 1 (scaled here) or 0 (SI in the file); may be NULL.
 * @param basis    receives a static string; may be NULL.
 * @return GW_OK; GW_EINVAL (b NULL).
 */
GW_API gw_status gw_bem_get_rescaled(const gw_bem *b, int *rescaled, const char **basis);

/** @} */

/**
 * @brief One DOF pair of one body as a gw_hydro (what gw_hydro_load returns).
 * @param body    0-based body index.
 * @param dof_i, dof_j 1..6 (surge, sway, heave, roll, pitch, yaw).
 * @param heading [rad] for the excitation (within 0.01 deg, modulo 360), or
 *        NAN for the file's first.
 * @param out receives the new object; untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL, the pair is not in the file, heading
 *         infinite or not in the file); GW_ESIZE (body >= Nb or a DOF outside
 *         1..6: an index out of range, v0.3; was GW_EINVAL); GW_ENOMEM.
 *         gw_hydro_load reports the same refusals through its log.
 */
GW_API gw_status gw_bem_pair(const gw_bem *b, size_t body, int dof_i, int dof_j,
                             double heading, gw_hydro **out);

/**
 * @brief Write b as a WEC-Sim BEMIO .h5 (v0.3): the layout of WEC-Sim's
 *        writeBEMIOH5 with /simulation_parameters/scaled = 0 (A/rho,
 *        B/(rho w), excitation and restoring /(rho g), as WEC-Sim expects),
 *        every dataset WEC-Sim's readBEMIOH5 reads outside a `try`, and the
 *        radiation impulse response K(t)/rho over 0..100 s. Data b lacks
 *        (A_inf, restoring, excitation; cg, cb, disp_vol, which only
 *        gw_bem_write_h5_bodies writes) is written as zeros
 *        marked with the attribute gyrowec_placeholder, which gw_bem_load
 *        skips, so gw_bem_load of the file gives back b's numbers (to
 *        rounding). Without rho/g in b, 1025 and 9.81 are used and stated.
 *        docs/formats.md lists every dataset. libhdf5 is not thread-safe as
 *        Debian builds it: no other .h5 load or write at the same time.
 * @param path the file to create (replaced if it exists); removed again
 *        when writing fails.
 * @return GW_OK; GW_EINVAL (NULL or empty path); GW_EIO (cannot create or
 *         write); GW_ENOMEM; GW_EUNSUP (built without libhdf5).
 */
GW_API gw_status gw_bem_write_h5(const gw_bem *b, const char *path);

/**
 * @brief gw_bem_write_h5 with each body's geometry, which a gw_bem does not
 *        hold and WEC-Sim takes from the file: its centre of gravity and of
 *        buoyancy [m] and displaced volume [m^3] (WEC-Sim's buoyancy rho g V
 *        and 'equilibrium' mass rho V use disp_vol). Read them from the BEM
 *        run (WAMIT .out "Volumes", "Center of Buoyancy"; NEMOH
 *        Hydrostatics.dat; Capytaine's mesh).
 * @param cg, cb    3 Nb values [x y z per body], or NULL (zeros, marked placeholders).
 * @param disp_vol  Nb values >= 0, or NULL (zeros, marked placeholders).
 * @return as gw_bem_write_h5; also GW_ENONFINITE (NaN/Inf in cg, cb or
 *         disp_vol), GW_EINVAL (a negative volume). No file is written then.
 */
GW_API gw_status gw_bem_write_h5_bodies(const gw_bem *b, const char *path, const double *cg,
                                        const double *cb, const double *disp_vol);

/** @brief Free; NULL is a no-op. */
GW_API void gw_bem_free(gw_bem *b);

#ifdef __cplusplus
}
#endif

#endif /* GYROWEC_BEM_H */
