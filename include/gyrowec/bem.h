/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file bem.h
 * @brief Everything a BEM output file holds: all bodies, all 6Nb x 6Nb
 *        radiation pairs per frequency, A_inf, restoring, excitation per
 *        body and heading, fluid properties (host tier).
 *
 * Contract: design/API.md "v0.2 additions". Matrices are row-major 6x6 per
 * frequency; DOF order surge, sway, heave, roll, pitch, yaw; body indices are
 * 0-based; excitation uses e^{+iwt} and is per metre of wave amplitude.
 * A gw_bem is immutable after gw_bem_load and may be shared read-only
 * between threads.
 *
 * (Contract skeleton: declarations from API.md; the BEM-files work fills in
 * the documentation of statuses and the implementation.)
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

/** Load a BEM file; same formats and detection as gw_hydro_load.
 *  dof_i, dof_j and body of p are ignored (NULL p = defaults). */
GW_API gw_status gw_bem_load(const char *path, const gw_hydro_load_params *p, gw_bem **out);
/** Number of bodies (0 for NULL). */
GW_API size_t gw_bem_bodies(const gw_bem *b);
/** Number of frequencies (0 for NULL). */
GW_API size_t gw_bem_frequencies(const gw_bem *b);
/** Number of wave headings (0 for NULL or a file without excitation). */
GW_API size_t gw_bem_headings(const gw_bem *b);
/** The n frequencies [rad/s], strictly increasing, into omega[n]. */
GW_API gw_status gw_bem_get_omega(const gw_bem *b, double *omega);
/** Heading k [rad]. */
GW_API gw_status gw_bem_get_heading(const gw_bem *b, size_t k, double *beta);
/** Radiation block (body_i rows, body_j columns): added_mass and damping
 *  each n x 36, row-major 6x6 per frequency, SI. Either pointer may be NULL. */
GW_API gw_status gw_bem_get_radiation(const gw_bem *b, size_t body_i, size_t body_j,
                                      double *added_mass, double *damping);
/** Infinite-frequency added mass of the block; GW_ESTATE when the file has none. */
GW_API gw_status gw_bem_get_ainf(const gw_bem *b, size_t body_i, size_t body_j, double a_inf[36]);
/** Hydrostatic restoring of one body (6x6, SI); GW_ESTATE when the file has none. */
GW_API gw_status gw_bem_get_restoring(const gw_bem *b, size_t body, double c[36]);
/** Excitation of one body at heading k: re, im each n x 6 (per m of wave
 *  amplitude, e^{+iwt}); GW_ESTATE when the file has none. */
GW_API gw_status gw_bem_get_excitation(const gw_bem *b, size_t body, size_t heading,
                                       double *re, double *im);
/** Fluid density [kg/m^3], gravity [m/s^2], water depth [m] (INFINITY = deep). */
GW_API gw_status gw_bem_get_fluid(const gw_bem *b, double *rho, double *g, double *depth);
/** One DOF pair of one body as a gw_hydro (dof 1..6, heading [rad] or NAN
 *  for the file's first). */
GW_API gw_status gw_bem_pair(const gw_bem *b, size_t body, int dof_i, int dof_j,
                             double heading, gw_hydro **out);
/** Free; NULL is a no-op. */
GW_API void gw_bem_free(gw_bem *b);

#ifdef __cplusplus
}
#endif

#endif /* GYROWEC_BEM_H */
