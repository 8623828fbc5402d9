/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Private helpers of the gyro module shared with control and analysis: the
 * one describing-function factor 2 J1(x)/x of the gyroscopic coupling.
 */
#ifndef GW_GYRO_INTERNAL_H
#define GW_GYRO_INTERNAL_H

#include "common/gw_internal.h"
#include <gyrowec/gyro.h>

/** 2 J1(x)/x by its power series (no checks; |x| <= 4 pi; relative error
 *  < 1e-12 in double for |x| <= 6). */
gw_real gwi_df_ratio(gw_real x);

/** gwi_gyro_params_in (gw_internal.h) naming a refused field in why (may be
 *  NULL): "gyro.spin_inertia", "gyro.struct_size", "gyro" for NULL. */
gw_status gwi_gyro_params_in_why(gw_gyro_params *dst, const gw_gyro_params *src, gw_reason *why);

#endif /* GW_GYRO_INTERNAL_H */
