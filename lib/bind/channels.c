/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Names and units of the gw_sim_run() channels, for bindings (host tier:
 * the strings stay out of the firmware's flash budget; C programs have
 * GW_SIM_CHANNEL_TABLE in sim_io.h).
 */
#include <stddef.h>

#include <gyrowec/sim_io.h>

static const char *const channel_names[GW_SIM_CHANNEL_COUNT] = {
#define GWI_CH_NAME_(name, bit, label, unit) label,
    GW_SIM_CHANNEL_TABLE(GWI_CH_NAME_)
#undef GWI_CH_NAME_
};
static const char *const channel_units[GW_SIM_CHANNEL_COUNT] = {
#define GWI_CH_UNIT_(name, bit, label, unit) unit,
    GW_SIM_CHANNEL_TABLE(GWI_CH_UNIT_)
#undef GWI_CH_UNIT_
};

const char *gw_sim_channel_name(int c, const char **unit)
{
    if (c < 0 || c >= (int)GW_SIM_CHANNEL_COUNT) return NULL;
    if (unit) *unit = channel_units[c];
    return channel_names[c];
}


gw_status gw_sim_get_channel(int c, const char **name, const char **unit)
{
    if (!name) return GW_EINVAL;
    if (c < 0 || c >= (int)GW_SIM_CHANNEL_COUNT) return GW_ESIZE;
    *name = channel_names[c];
    if (unit) *unit = channel_units[c];
    return GW_OK;
}
