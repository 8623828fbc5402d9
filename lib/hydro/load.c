/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gw_bem_load and gw_hydro_load: the one format table (id, name, detector,
 * reader), bounded reading of regular files only, and gw_hydro_load as
 * gw_bem_load + gw_bem_pair.
 */
#include "common/gw_internal.h"
#include "readers.h"
#include "scan.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define GWI_MAX_FILE_BYTES ((size_t)512 * 1024 * 1024)

gw_status gw_hydro_load_params_init(gw_hydro_load_params *p)
{
    if (!p) return GW_EINVAL;
    memset(p, 0, sizeof *p);
    p->struct_size = sizeof *p;
    p->dof_i = 5;
    p->dof_j = 5;
    p->body = 0;
    p->rho = 0.0;
    p->g = 0.0;
    p->heading = NAN;
    p->log = NULL;
    p->log_user = NULL;
    return GW_OK;
}

/* The caller's options (NULL: defaults; any accepted struct_size, v0.2 ABI
 * rules) copied into d and checked; the DOF pair and body are checked by the
 * pair. */
static gw_status load_params_in(gw_hydro_load_params *d, const gw_hydro_load_params *src,
                                const char *path)
{
    gw_hydro_load_params_init(d);
    if (!src) return GW_OK;
    GWI_TRY(gwi_struct_in(d, sizeof *d, src, GWI_LAYOUT_SAME(gw_hydro_load_params)));
    const gw_hydro_load_params *p = d;
    if (!isfinite(p->rho) || !isfinite(p->g) || isinf(p->heading) || p->rho < 0.0 || p->g < 0.0) {
        /* name the field in the caller's log (the reader's prefix is the path) */
        gwi_reader r;
        const char *what = !isfinite(p->rho) ? "rho is not finite"
                           : !isfinite(p->g) ? "g is not finite"
                           : isinf(p->heading) ? "heading is infinite (NAN = the file's first)"
                           : p->rho < 0.0 ? "rho < 0 (0 = the file's value)"
                                          : "g < 0 (0 = the file's value)";
        gw_status st2 = (!isfinite(p->rho) || !isfinite(p->g) || isinf(p->heading)) ? GW_ENONFINITE
                                                                                     : GW_EINVAL;
        gwi_reader_init(&r, path, p);
        gwi_reader_error(&r, st2, 0, 0, "load params: %s", what);
        gwi_reader_close(&r);
        return st2;
    }
    return GW_OK;
}

/* ---- detectors ------------------------------------------------------------- */

static int has_prefix_ci(const char *s, const char *end, const char *pre)
{
    for (; *pre; ++s, ++pre)
        if (s >= end || ((*s | 0x20) != (*pre | 0x20))) return 0;
    return 1;
}

static int contains_ci(const char *s, size_t len, const char *needle)
{
    size_t m = strlen(needle);
    for (size_t i = 0; i + m <= len; ++i)
        if (has_prefix_ci(s + i, s + len, needle)) return 1;
    return 0;
}

static size_t head_len(size_t len) { return len < 8192 ? len : 8192; }

static int det_empty(const char *buf, size_t len) { (void)buf; return len == 0; }

static int contains_bytes(const char *buf, size_t len, const char *key)
{
    size_t m = strlen(key);
    for (size_t i = 0; i + m <= len; ++i)
        if (buf[i] == key[0] && memcmp(buf + i, key, m) == 0) return 1;
    return 0;
}

/* An HDF5 file naming the BEMIO group /simulation_parameters, or one of the
   pre-1.0 bemio layout (/body0/hydro/..., refused with its name by the BEMIO
   reader) that is no NetCDF dataset of Capytaine (NetCDF-4 files are HDF5
   too: they go to the Capytaine reader). */
static int det_bemio(const char *buf, size_t len)
{
    if (len < 8 || memcmp(buf, "\x89HDF\r\n\x1a\n", 8) != 0) return 0;
    if (contains_bytes(buf, len, "simulation_parameters")) return 1;
    return contains_bytes(buf, len, "body0") && contains_bytes(buf, len, "hydro") &&
           !contains_bytes(buf, len, "radiating_dof") && !contains_bytes(buf, len, "_NCProperties");
}

static int det_netcdf(const char *buf, size_t len)
{
    return len >= 4 && (memcmp(buf, "CDF\x01", 4) == 0 || memcmp(buf, "CDF\x02", 4) == 0 ||
                        memcmp(buf, "\x89HDF", 4) == 0);
}

/* A CSV: the first meaningful line is printable text with a comma (binary
   bytes later are reported by the CSV reader with their line and column). */
static int det_csv(const char *buf, size_t len)
{
    const char *s = buf, *end = buf + len;
    while (s < end) {
        const char *e = memchr(s, '\n', (size_t)(end - s));
        if (!e) e = end;
        const char *t = s;
        while (t < e && (*t == ' ' || *t == '\t' || *t == '\r')) ++t;
        if (t < e && *t != '#') {
            for (const char *q = t; q < e; ++q) {
                unsigned char c = (unsigned char)*q;
                if (c < 32 && c != '\t' && c != '\r') return 0;
            }
            return memchr(t, ',', (size_t)(e - t)) != NULL;
        }
        s = e + 1;
    }
    return 0;
}

static int det_binary(const char *buf, size_t len)
{
    for (size_t i = 0; i < head_len(len); ++i) {
        unsigned char c = (unsigned char)buf[i];
        if (c == 0 || (c < 32 && c != '\n' && c != '\r' && c != '\t' && c != '\f')) return 1;
    }
    return 0;
}

static int det_ah1(const char *buf, size_t len)
{
    return len >= 1 && buf[0] == '*' && contains_ci(buf, len < 1024 ? len : 1024, "AQWA");
}
static int det_lis(const char *buf, size_t len) { return contains_ci(buf, head_len(len), "AQWA"); }
static int det_tec(const char *buf, size_t len)
{
    return contains_ci(buf, head_len(len), "VARIABLES") && contains_ci(buf, head_len(len), "ZONE");
}
static int det_cal(const char *buf, size_t len)
{
    return contains_ci(buf, head_len(len), "--- Environment") &&
           contains_ci(buf, head_len(len), "RHO");
}
static int det_wamit_out(const char *buf, size_t len)
{
    return contains_ci(buf, head_len(len), "WAMIT");
}

/* Token classes of one line: number of fields, bit k = field k is an integer. */
static int line_shape(const char *t, const char *e, int *nf, int *intpos)
{
    int bad = 0;
    *nf = 0;
    *intpos = 0;
    while (t < e) {
        while (t < e && (*t == ' ' || *t == '\t' || *t == '\r')) ++t;
        if (t >= e) break;
        const char *a = t;
        int isint = 1, isnum = 1;
        for (; t < e && *t != ' ' && *t != '\t' && *t != '\r'; ++t) {
            char c = *t;
            if (!(c >= '0' && c <= '9') && !(c == '-' || c == '+')) isint = 0;
            if (!((c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'E' ||
                  c == 'e' || c == 'D' || c == 'd'))
                isnum = 0;
        }
        if (!isnum || t == a) bad = 1;
        if (isint && *nf < 8) *intpos |= 1 << *nf;
        ++*nf;
    }
    return !bad;
}

static int shape_of(int nf, int intpos)
{
    if ((nf == 4 || nf == 5) && (intpos & 6) == 6) return 1; /* .1 */
    if (nf == 7 && (intpos & 4)) return 3;                   /* .3 */
    if (nf == 3 && (intpos & 3) == 3) return 4;              /* .hst */
    if (nf == 6) return 6;                                   /* KH.dat */
    return 0;
}

/* Shape shared by the first numeric rows (one text line allowed first; a
   text line makes a 6-column table not a KH.dat); 0 = none. */
static int numeric_shape(const char *buf, size_t len)
{
    const char *s = buf, *end = buf + len;
    int rows = 0, shape = -1, text = 0;
    while (s < end && rows < 6) {
        const char *e = memchr(s, '\n', (size_t)(end - s));
        if (!e) e = end;
        int nf, ip, ok = line_shape(s, e, &nf, &ip);
        s = e + 1;
        if (nf == 0) continue;
        if (!ok) {
            if (rows == 0 && !text) {
                text = 1;
                continue;
            }
            return 0;
        }
        int sh = shape_of(nf, ip);
        if (sh == 0 || (shape >= 0 && shape != sh)) return 0;
        shape = sh;
        ++rows;
    }
    if (rows == 0 || shape <= 0 || (shape == 6 && text)) return 0;
    return shape;
}

static int det_dot1(const char *b, size_t n) { return numeric_shape(b, n) == 1; }
static int det_dot3(const char *b, size_t n) { return numeric_shape(b, n) == 3; }
static int det_hst(const char *b, size_t n) { return numeric_shape(b, n) == 4; }
static int det_kh(const char *b, size_t n) { return numeric_shape(b, n) == 6; }
static int det_any(const char *b, size_t n) { (void)b; (void)n; return 1; }

/* Priority order: the first detector that accepts the content wins. */
static const gwi_format_desc formats[] = {
    {GWI_FMT_EMPTY, "empty file", det_empty, NULL},
    {GWI_FMT_BEMIO_H5, "WEC-Sim BEMIO .h5", det_bemio, gwi_read_bemio},
    {GWI_FMT_NETCDF, "NetCDF (Capytaine)", det_netcdf, gwi_read_capytaine},
    {GWI_FMT_CSV, "gyrowec CSV", det_csv, gwi_read_csv_acc},
    {GWI_FMT_BINARY, "binary data", det_binary, NULL},
    {GWI_FMT_AQWA_AH1, "AQWA .AH1 database", det_ah1, gwi_read_aqwa_ah1},
    {GWI_FMT_AQWA, "AQWA .LIS listing", det_lis, gwi_read_aqwa_lis},
    {GWI_FMT_NEMOH_TEC, "NEMOH Tecplot", det_tec, gwi_read_nemoh_file},
    {GWI_FMT_NEMOH_CAL, "NEMOH Nemoh.cal", det_cal, gwi_read_nemoh_file},
    {GWI_FMT_WAMIT_NUMERIC, "WAMIT numeric .1", det_dot1, gwi_read_wamit_numeric},
    {GWI_FMT_WAMIT_3, "WAMIT numeric .3", det_dot3, gwi_read_wamit_companion},
    {GWI_FMT_WAMIT_HST, "WAMIT numeric .hst", det_hst, gwi_read_wamit_companion},
    {GWI_FMT_NEMOH_KH, "NEMOH KH.dat", det_kh, gwi_read_nemoh_file},
    {GWI_FMT_WAMIT_OUT, "WAMIT .out", det_wamit_out, gwi_read_wamit_out},
    {GWI_FMT_UNKNOWN, "unknown", det_any, NULL},
};

const gwi_format_desc *gwi_detect(const char *buf, size_t len)
{
    size_t k = 0;
    while (!formats[k].detect(buf, len)) ++k;
    return &formats[k];
}

/* ---- loading ---------------------------------------------------------------- */

static gw_status read_regular(gwi_reader *r, gwi_acc *a)
{
    /* gwi_read_file refuses a device, pipe, socket or a file over the cap
       on the opened descriptor (common/file_io.h): no stat/open race. */
    char *buf = NULL;
    size_t len = 0;
    gw_status st = gwi_read_file(r, &buf, &len, GWI_MAX_FILE_BYTES);
    GWI_TRY(st);
    const gwi_format_desc *f = gwi_detect(buf, len);
    if (f->read) {
        st = f->read(r, buf, len, a);
    } else if (f->id == GWI_FMT_EMPTY) {
        gwi_reader_error(r, GW_EPARSE, 0, 0, "empty file: no header row and no data");
        st = GW_EPARSE;
    } else {
        gwi_reader_error(r, GW_EPARSE, 1, 0,
                         "unrecognised content (%s): expected CSV, WAMIT, NEMOH, AQWA, "
                         "Capytaine NetCDF or BEMIO .h5",
                         f->name);
        st = GW_EPARSE;
    }
    free(buf);
    return st;
}

static gw_status load_bem(gwi_reader *r, gw_bem **out)
{
    struct stat sb;
    gwi_acc a;
    if (stat(r->path, &sb) != 0) {
        return gwi_fail(r, GW_EIO, 0, 0, "cannot open: no such file or directory");
    }
    gwi_acc_init(&a, r, "unknown");
    gw_status st = S_ISDIR(sb.st_mode) ? gwi_read_nemoh_dir(r, &a) : read_regular(r, &a);
    if (st != GW_OK) {
        gwi_acc_free(&a);
        return st;
    }
    return gwi_acc_finish(&a, out);
}

/* body and the DOF pair, checked alike by both loaders (gw_bem_load uses
   the pair for a header-less CSV; an impossible pair is never replaced by
   pitch-pitch in silence): GW_EINVAL, logged naming the field. */
static gw_status check_pair_fields(gwi_reader *r, const gw_hydro_load_params *p)
{
    if (p->body < 0)
        return gwi_fail(r, GW_EINVAL, 0, 0,
                        "body %d: body indices are 0-based (0 = the first body)", p->body);
    if (p->dof_i < 1 || p->dof_i > 6 || p->dof_j < 1 || p->dof_j > 6)
        return gwi_fail(r, GW_EINVAL, 0, 0,
                        "DOF pair (%d,%d) is impossible: DOFs are 1..6 (dof_i, dof_j: surge, "
                        "sway, heave, roll, pitch, yaw)",
                        p->dof_i, p->dof_j);
    return GW_OK;
}

gw_status gw_bem_load(const char *path, const gw_hydro_load_params *p_in, gw_bem **out)
{
    gw_hydro_load_params pc;
    const gw_hydro_load_params *p = &pc;
    if (!path || !out) return GW_EINVAL;
    gw_status st = load_params_in(&pc, p_in, path);
    GWI_TRY(st);
    gwi_reader r;
    gwi_reader_init(&r, path, p);
    st = check_pair_fields(&r, p);
    if (st == GW_OK) st = load_bem(&r, out);
    gwi_reader_close(&r);
    return st;
}

gw_status gw_hydro_load(const char *path, const gw_hydro_load_params *p_in, gw_hydro **out)
{
    gw_hydro_load_params pc;
    const gw_hydro_load_params *p = &pc;
    if (!path || !out) return GW_EINVAL;
    gw_status st = load_params_in(&pc, p_in, path);
    GWI_TRY(st);
    gwi_reader r;
    gwi_reader_init(&r, path, p);
    if ((st = check_pair_fields(&r, p)) != GW_OK) {
        gwi_reader_close(&r);
        return st;
    }
    gw_bem *b = NULL;
    r.pair_requested = 1;
    st = load_bem(&r, &b);
    if (st == GW_OK) st = gwi_bem_pair(b, &r, p->body, p->dof_i, p->dof_j, p->heading, out);
    gw_bem_free(b);
    gwi_reader_close(&r);
    return st;
}
