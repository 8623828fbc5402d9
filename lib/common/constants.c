/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Compile-time constants as functions, for bindings that load the library
 * at run time (ctypes, MEX, FMI): they check their copies against these.
 */
#include <gyrowec/cummins.h>
#include <gyrowec/sim_io.h>

size_t gw_max_rad_order(void) { return (size_t)GW_MAX_RAD_ORDER; }

int gw_status_count(void)
{
    int n = 0;
#define GWI_COUNT_(code, value, msg) ++n;
    GW_STATUS_TABLE(GWI_COUNT_)
#undef GWI_COUNT_
    return n;
}

int gw_sim_channel_count(void) { return (int)GW_SIM_CHANNEL_COUNT; }
