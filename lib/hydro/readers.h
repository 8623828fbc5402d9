/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The format table of gw_bem_load: each format has an id, a name, a
 * detector (on the file's content, never its name) and a reader that feeds
 * the row accumulator (acc.h). The readers live in csv.c, wamit.c, nemoh.c,
 * aqwa.c, capytaine.c and bemio.c.
 */
#ifndef GW_HYDRO_READERS_H
#define GW_HYDRO_READERS_H

#include "acc.h"

typedef enum gwi_format {
    GWI_FMT_UNKNOWN,
    GWI_FMT_EMPTY,
    GWI_FMT_BINARY,
    GWI_FMT_CSV,
    GWI_FMT_WAMIT_OUT,
    GWI_FMT_WAMIT_NUMERIC, /* .1: PER I J A [B] */
    GWI_FMT_WAMIT_3,       /* .3 / .2: PER BETA I Mod Pha Re Im */
    GWI_FMT_WAMIT_HST,     /* .hst: I J C */
    GWI_FMT_NEMOH_TEC,
    GWI_FMT_NEMOH_CAL,     /* Nemoh.cal */
    GWI_FMT_NEMOH_KH,      /* KH.dat: 6x6 numbers */
    GWI_FMT_AQWA,          /* .LIS listing */
    GWI_FMT_AQWA_AH1,      /* .AH1 database */
    GWI_FMT_NETCDF,        /* Capytaine (NetCDF classic or NetCDF-4) */
    GWI_FMT_BEMIO_H5       /* WEC-Sim BEMIO .h5 */
} gwi_format;

typedef gw_status (*gwi_read_fn)(gwi_reader *r, const char *buf, size_t len, gwi_acc *a);

typedef struct gwi_format_desc {
    gwi_format id;
    const char *name;
    int (*detect)(const char *buf, size_t len);
    gwi_read_fn read; /* NULL: recognised but not readable (message) */
} gwi_format_desc;

/* The entry whose detector accepts buf first (never NULL: "unknown" last). */
const gwi_format_desc *gwi_detect(const char *buf, size_t len);

gw_status gwi_read_csv_acc(gwi_reader *r, const char *buf, size_t len, gwi_acc *a);
gw_status gwi_read_csv(gwi_reader *r, const char *buf, size_t len, int *di, int *dj,
                       gw_hydro **out);
gw_status gwi_read_wamit_numeric(gwi_reader *r, const char *buf, size_t len, gwi_acc *a);
gw_status gwi_read_wamit_companion(gwi_reader *r, const char *buf, size_t len, gwi_acc *a);
gw_status gwi_read_wamit_out(gwi_reader *r, const char *buf, size_t len, gwi_acc *a);
/* NEMOH: any file of a run folder (the folder is the file's directory). */
gw_status gwi_read_nemoh_file(gwi_reader *r, const char *buf, size_t len, gwi_acc *a);
/* NEMOH run folder; r->path is the folder. */
gw_status gwi_read_nemoh_dir(gwi_reader *r, gwi_acc *a);
gw_status gwi_read_aqwa_ah1(gwi_reader *r, const char *buf, size_t len, gwi_acc *a);
gw_status gwi_read_aqwa_lis(gwi_reader *r, const char *buf, size_t len, gwi_acc *a);
gw_status gwi_read_capytaine(gwi_reader *r, const char *buf, size_t len, gwi_acc *a);
/* WEC-Sim BEMIO .h5 (reads r->path through libhdf5; GW_EUNSUP without it). */
gw_status gwi_read_bemio(gwi_reader *r, const char *buf, size_t len, gwi_acc *a);

#endif /* GW_HYDRO_READERS_H */
