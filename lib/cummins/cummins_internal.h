/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Private helpers of the hull model shared with the simulator: validation
 * of a radiation state space and detection of its block-diagonal (modal)
 * structure, which lets the simulator and gw_hull_response work block by
 * block (1x1 and 2x2 blocks) at a cost linear in the order.
 */
#ifndef GW_CUMMINS_INTERNAL_H
#define GW_CUMMINS_INTERNAL_H

#include <gyrowec/cummins.h>

/** Block structure of a radiation A matrix. */
typedef struct gwi_rad_blocks {
    size_t nblocks;                         /**< number of diagonal blocks (modal case) */
    int modal;                              /**< 1: block diagonal with blocks of size 1 or 2 */
    unsigned char start[GW_MAX_RAD_ORDER];  /**< first state of each block */
    unsigned char size[GW_MAX_RAD_ORDER];   /**< 1 or 2 */
} gwi_rad_blocks;

/** Validates order and finiteness of the used entries (GW_OK, GW_EINVAL, GW_ENONFINITE). */
gw_status gwi_radiation_check(const gw_radiation *r);

/** The checks of a hull set where it is, without copying it (its one
 *  accepted layout is the current one, struct_size == sizeof), naming a
 *  refused field in why (may be NULL): "hull.inertia", "hull.radiation.a",
 *  "hull.struct_size", "hull" (NULL). */
gw_status gwi_hull_params_check_why(const gw_hull_params *src, gw_reason *why);

/** Detects the block-diagonal structure of r->a (r must be valid). */
void gwi_radiation_blocks(const gw_radiation *r, gwi_rad_blocks *out);

/** K(jw) of a valid radiation model with its block structure bl (no checks;
 *  omega >= 0 finite). GW_OK or GW_ESING. */
gw_status gwi_radiation_kernel(const gw_radiation *r, const gwi_rad_blocks *bl, gw_real omega,
                               gw_real *re, gw_real *im);

/** The one hull impedance: Z_h(w) = jw mass + K(jw) + b_v + G/(jw) = re + j im
 *  [N m s/rad] (mass = I_h + A_inf + the inertia the hull carries), of a
 *  valid model (no checks; omega > 0 finite). GW_OK or GW_ESING. */
gw_status gwi_hull_impedance(const gw_radiation *r, const gwi_rad_blocks *bl, gw_real mass,
                             gw_real bv, gw_real g, gw_real omega, gw_real *re, gw_real *im);

#endif /* GW_CUMMINS_INTERNAL_H */
