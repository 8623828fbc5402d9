/*
 * Dispatch of the BEM-code formats (WAMIT, NEMOH, AQWA, Capytaine) to their
 * readers, including the files that only make sense with their neighbours:
 * a WAMIT .3/.hst leads to the .1 beside it, and any file of a NEMOH run
 * folder (Nemoh.cal, KH.dat, a .tec) leads to the folder.
 */
#include "bem.h"

#include <stdlib.h>

gw_status gwi_read_other(gwi_reader *r, gwi_format fmt, const char *buf, size_t len, gw_hydro **out)
{
    switch (fmt) {
    case GWI_FMT_WAMIT_OUT: return gwi_read_wamit_out(r, buf, len, out);
    case GWI_FMT_WAMIT_NUMERIC: return gwi_read_wamit_numeric(r, buf, len, out);
    case GWI_FMT_WAMIT_3:
    case GWI_FMT_WAMIT_HST: return gwi_read_wamit_companion(r, out);
    case GWI_FMT_AQWA: return gwi_read_aqwa_lis(r, buf, len, out);
    case GWI_FMT_AQWA_AH1: return gwi_read_aqwa_ah1(r, buf, len, out);
    case GWI_FMT_NETCDF: return gwi_read_capytaine(r, buf, len, out);
    case GWI_FMT_NEMOH_TEC:
    case GWI_FMT_NEMOH_CAL:
    case GWI_FMT_NEMOH_KH: {
        char *dir = gwi_path_dir(r->path);
        if (!dir) return GW_ENOMEM;
        gw_status st = gwi_read_nemoh(r, dir, out);
        free(dir);
        return st;
    }
    default: break;
    }
    gwi_reader_error(r, GW_EUNSUP, 0, 0, "%s files are not supported", gwi_format_name(fmt));
    return GW_EUNSUP;
}

gw_status gwi_read_dir(gwi_reader *r, gw_hydro **out) { return gwi_read_nemoh(r, r->path, out); }
