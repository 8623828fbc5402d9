/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gw_struct_size(): sizes of the public structs as compiled into the
 * library, so bindings (python/gyrowec) check their mirrored layouts at
 * load time. Host tier (it needs the host headers); libgyrowec only.
 */
#include <gyrowec/gyrowec.h>
#include <gyrowec/sim_io.h>

gw_status gw_struct_size(int id, size_t *size)
{
    size_t n;
    if (!size) return GW_EINVAL;
    switch (id) {
    case GW_STRUCT_HULL_PARAMS: n = sizeof(gw_hull_params); break;
    case GW_STRUCT_RADIATION: n = sizeof(gw_radiation); break;
    case GW_STRUCT_GYRO_PARAMS: n = sizeof(gw_gyro_params); break;
    case GW_STRUCT_PTO_PARAMS: n = sizeof(gw_pto_params); break;
    case GW_STRUCT_WAVE_COMPONENT: n = sizeof(gw_wave_component); break;
    case GW_STRUCT_WAVE: n = sizeof(gw_wave); break;
    case GW_STRUCT_SIM_PARAMS: n = sizeof(gw_sim_params); break;
    case GW_STRUCT_SIM_STATE: n = sizeof(gw_sim_state); break;
    case GW_STRUCT_SIM_ENERGY: n = sizeof(gw_sim_energy); break;
    case GW_STRUCT_SIM_LOSS_PARAMS: n = sizeof(gw_sim_loss_params); break;
    case GW_STRUCT_SIM_POWER: n = sizeof(gw_sim_power); break;
    case GW_STRUCT_CONTROL_PARAMS: n = sizeof(gw_control_params); break;
    case GW_STRUCT_HYDRO_LOAD_PARAMS: n = sizeof(gw_hydro_load_params); break;
    case GW_STRUCT_RADFIT_PARAMS: n = sizeof(gw_radfit_params); break;
    case GW_STRUCT_RADFIT_QUALITY: n = sizeof(gw_radfit_quality); break;
    case GW_STRUCT_SEA_PARAMS: n = sizeof(gw_sea_params); break;
    default: return GW_ESIZE;
    }
    *size = n;
    return GW_OK;
}
