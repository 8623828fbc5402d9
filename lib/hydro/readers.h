/*
 * Format detection and the reader entry points. Each reader parses a whole
 * in-memory file, reports problems through the gwi_reader, and on success
 * builds the gw_hydro with gwi_hydro_build (plus A_inf/restoring setters).
 */
#ifndef GW_HYDRO_READERS_H
#define GW_HYDRO_READERS_H

#include "hydro_internal.h"

typedef enum gwi_format {
    GWI_FMT_UNKNOWN,
    GWI_FMT_EMPTY,
    GWI_FMT_BINARY,
    GWI_FMT_CSV,
    GWI_FMT_WAMIT_OUT,
    GWI_FMT_WAMIT_NUMERIC,
    GWI_FMT_NEMOH_TEC,
    GWI_FMT_NEMOH_DIR,
    GWI_FMT_AQWA,
    GWI_FMT_NETCDF
} gwi_format;

gwi_format gwi_detect_format(const char *buf, size_t len);
const char *gwi_format_name(gwi_format f);

/* The CSV of shared/data/hydro. */
gw_status gwi_read_csv(gwi_reader *r, const char *buf, size_t len, gw_hydro **out);
/* Formats other than CSV (WAMIT, NEMOH, AQWA, NetCDF): GW_EUNSUP until their readers land. */
gw_status gwi_read_other(gwi_reader *r, gwi_format fmt, const char *buf, size_t len, gw_hydro **out);
/* A directory (NEMOH run folder). */
gw_status gwi_read_dir(gwi_reader *r, gw_hydro **out);

#endif /* GW_HYDRO_READERS_H */
