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
    GWI_FMT_WAMIT_NUMERIC, /* .1: PER I J A [B] */
    GWI_FMT_NEMOH_TEC,
    GWI_FMT_NEMOH_DIR,
    GWI_FMT_AQWA,          /* .LIS listing */
    GWI_FMT_NETCDF,
    GWI_FMT_WAMIT_3,       /* .3 / .2: PER BETA I Mod Pha Re Im */
    GWI_FMT_WAMIT_HST,     /* .hst: I J C */
    GWI_FMT_NEMOH_CAL,     /* Nemoh.cal */
    GWI_FMT_NEMOH_KH,      /* KH.dat: 6x6 numbers */
    GWI_FMT_AQWA_AH1       /* .AH1 database */
} gwi_format;

gwi_format gwi_detect_format(const char *buf, size_t len);
const char *gwi_format_name(gwi_format f);

/* The CSV of shared/data/hydro. */
gw_status gwi_read_csv(gwi_reader *r, const char *buf, size_t len, gw_hydro **out);
/* Formats other than CSV: dispatch to the readers below (r->path is the file). */
gw_status gwi_read_other(gwi_reader *r, gwi_format fmt, const char *buf, size_t len, gw_hydro **out);
/* A directory (NEMOH run folder); r->path is the directory. */
gw_status gwi_read_dir(gwi_reader *r, gw_hydro **out);

/* The readers (wamit.c, nemoh.c, aqwa.c, capytaine.c). */
gw_status gwi_read_wamit_numeric(gwi_reader *r, const char *buf, size_t len, gw_hydro **out);
gw_status gwi_read_wamit_companion(gwi_reader *r, gw_hydro **out);
gw_status gwi_read_wamit_out(gwi_reader *r, const char *buf, size_t len, gw_hydro **out);
gw_status gwi_read_nemoh(gwi_reader *r, const char *dir, gw_hydro **out);
gw_status gwi_read_kh(gwi_reader *r, const char *buf, size_t len, int di, int dj, double *c);
gw_status gwi_read_aqwa_ah1(gwi_reader *r, const char *buf, size_t len, gw_hydro **out);
gw_status gwi_read_aqwa_lis(gwi_reader *r, const char *buf, size_t len, gw_hydro **out);
gw_status gwi_read_capytaine(gwi_reader *r, const char *buf, size_t len, gw_hydro **out);

#endif /* GW_HYDRO_READERS_H */
