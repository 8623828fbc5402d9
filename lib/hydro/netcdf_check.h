/* SPDX-License-Identifier: BSD-3-Clause */
/* Structural check of a classic NetCDF header before libnetcdf parses it
 * (see netcdf_check.c). Returns 1 if sane; else 0 with a reason in why. */
#ifndef GW_NETCDF_CHECK_H
#define GW_NETCDF_CHECK_H
#include <stddef.h>
int gwi_netcdf_classic_check(const void *buf, size_t len, char *why, size_t whycap);
#endif
