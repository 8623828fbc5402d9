/*
 * gw_hydro_load: detect a file's format from its content (not its name) and
 * hand it to the matching reader. Readers report every problem through the
 * reader context (file:line:column) and never leave a half-built object.
 */
#include "hydro_internal.h"
#include "readers.h"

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

static gw_status check_params(const gw_hydro_load_params *p)
{
    if (p->struct_size != sizeof *p) return GW_EINVAL;
    if (p->dof_i < 1 || p->dof_i > 6 || p->dof_j < 1 || p->dof_j > 6) return GW_EINVAL;
    if (p->body < 0) return GW_EINVAL;
    if (!isfinite(p->rho) || !isfinite(p->g)) return GW_ENONFINITE;
    if (p->rho < 0.0 || p->g < 0.0) return GW_EINVAL;
    if (isinf(p->heading)) return GW_ENONFINITE;
    return GW_OK;
}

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

gwi_format gwi_detect_format(const char *buf, size_t len)
{
    if (len == 0) return GWI_FMT_EMPTY;
    if (len >= 4 && (memcmp(buf, "CDF\x01", 4) == 0 || memcmp(buf, "CDF\x02", 4) == 0 ||
                     memcmp(buf, "\x89HDF", 4) == 0))
        return GWI_FMT_NETCDF;
    size_t head = len < 8192 ? len : 8192;
    /* A CSV is recognised by its first meaningful line (printable text with a
       comma); binary bytes later in the file are then reported by the CSV
       reader with their line and column. */
    const char *s = buf, *end = buf + len;
    while (s < end) {
        const char *e = memchr(s, '\n', (size_t)(end - s));
        if (!e) e = end;
        const char *t = s;
        while (t < e && (*t == ' ' || *t == '\t' || *t == '\r')) ++t;
        if (t < e && *t != '#') {
            int printable = 1;
            for (const char *q = t; q < e; ++q) {
                unsigned char c = (unsigned char)*q;
                if (c < 32 && c != '\t' && c != '\r') printable = 0;
            }
            if (printable && memchr(t, ',', (size_t)(e - t))) return GWI_FMT_CSV;
            break;
        }
        s = e + 1;
    }
    for (size_t i = 0; i < head; ++i) {
        unsigned char c = (unsigned char)buf[i];
        if (c == 0 || (c < 32 && c != '\n' && c != '\r' && c != '\t' && c != '\f')) return GWI_FMT_BINARY;
    }
    if (head >= 1 && buf[0] == '*' && contains_ci(buf, head < 1024 ? head : 1024, "AQWA"))
        return GWI_FMT_AQWA_AH1;
    if (contains_ci(buf, head, "AQWA")) return GWI_FMT_AQWA;
    if (contains_ci(buf, head, "VARIABLES") && contains_ci(buf, head, "ZONE")) return GWI_FMT_NEMOH_TEC;
    if (contains_ci(buf, head, "--- Environment") && contains_ci(buf, head, "RHO"))
        return GWI_FMT_NEMOH_CAL;
    /* numeric tables: classify by the shape of the first rows (one text line allowed first) */
    {
        int rows = 0, shape = -1, text_lines = 0;
        s = buf;
        while (s < end && rows < 6) {
            const char *e = memchr(s, '\n', (size_t)(end - s));
            if (!e) e = end;
            const char *t = s;
            int nf = 0, nint = 0, intpos = 0, bad = 0;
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
                if (isint && nf < 8) intpos |= 1 << nf, ++nint;
                ++nf;
            }
            s = e + 1;
            if (nf == 0) continue;
            if (bad) {
                if (rows == 0 && text_lines == 0) {
                    text_lines = 1;
                    continue;
                }
                shape = -2;
                break;
            }
            int sh = 0;
            if ((nf == 4 || nf == 5) && (intpos & 6) == 6) sh = 1;
            else if (nf == 7 && (intpos & 4)) sh = 3;
            else if (nf == 3 && (intpos & 3) == 3) sh = 4;
            else if (nf == 6) sh = 6;
            if (sh == 0 || (shape >= 0 && shape != sh && !(shape == 1 && sh == 1))) {
                shape = -2;
                break;
            }
            shape = sh;
            ++rows;
        }
        if (rows > 0 && shape > 0) {
            if (shape == 1) return GWI_FMT_WAMIT_NUMERIC;
            if (shape == 3) return GWI_FMT_WAMIT_3;
            if (shape == 4) return GWI_FMT_WAMIT_HST;
            if (shape == 6 && !text_lines) return GWI_FMT_NEMOH_KH;
        }
    }
    if (contains_ci(buf, head, "WAMIT")) return GWI_FMT_WAMIT_OUT;
    return GWI_FMT_UNKNOWN;
}

const char *gwi_format_name(gwi_format f)
{
    switch (f) {
    case GWI_FMT_CSV: return "gyrowec CSV";
    case GWI_FMT_WAMIT_OUT: return "WAMIT .out";
    case GWI_FMT_WAMIT_NUMERIC: return "WAMIT numeric .1";
    case GWI_FMT_WAMIT_3: return "WAMIT numeric .3";
    case GWI_FMT_WAMIT_HST: return "WAMIT numeric .hst";
    case GWI_FMT_NEMOH_TEC: return "NEMOH Tecplot";
    case GWI_FMT_NEMOH_DIR: return "NEMOH run folder";
    case GWI_FMT_NEMOH_CAL: return "NEMOH Nemoh.cal";
    case GWI_FMT_NEMOH_KH: return "NEMOH KH.dat";
    case GWI_FMT_AQWA: return "AQWA .LIS listing";
    case GWI_FMT_AQWA_AH1: return "AQWA .AH1 database";
    case GWI_FMT_NETCDF: return "NetCDF (Capytaine)";
    case GWI_FMT_EMPTY: return "empty file";
    case GWI_FMT_BINARY: return "binary data";
    case GWI_FMT_UNKNOWN: break;
    }
    return "unknown";
}

gw_status gw_hydro_load(const char *path, const gw_hydro_load_params *p, gw_hydro **out)
{
    gw_hydro_load_params defaults;
    if (!path || !out) return GW_EINVAL;
    if (!p) {
        gw_hydro_load_params_init(&defaults);
        p = &defaults;
    }
    gw_status st = check_params(p);
    if (st != GW_OK) return st;

    gwi_reader r;
    gwi_reader_init(&r, path, p);

    struct stat sb;
    if (stat(path, &sb) != 0) {
        gwi_reader_error(&r, GW_EIO, 0, 0, "cannot open: no such file or directory");
        gwi_reader_close(&r);
        return GW_EIO;
    }
    if (S_ISDIR(sb.st_mode)) {
        st = gwi_read_dir(&r, out);
        gwi_reader_close(&r);
        return st;
    }

    char *buf = NULL;
    size_t len = 0;
    st = gwi_read_file(&r, &buf, &len, GWI_MAX_FILE_BYTES);
    if (st != GW_OK) {
        gwi_reader_close(&r);
        return st;
    }
    gwi_format fmt = gwi_detect_format(buf, len);
    switch (fmt) {
    case GWI_FMT_CSV:
        st = gwi_read_csv(&r, buf, len, out);
        if (st == GW_OK) {
            (*out)->src.format = "gyrowec CSV";
            (*out)->src.dof_i = p->dof_i;
            (*out)->src.dof_j = p->dof_j;
            (*out)->src.body = p->body;
        }
        break;
    case GWI_FMT_EMPTY:
        gwi_reader_error(&r, GW_EPARSE, 0, 0, "empty file: no header row and no data");
        st = GW_EPARSE;
        break;
    case GWI_FMT_BINARY:
    case GWI_FMT_UNKNOWN:
        gwi_reader_error(&r, GW_EPARSE, 1, 0,
                         "unrecognised content (%s): expected CSV, WAMIT, NEMOH, AQWA or NetCDF",
                         gwi_format_name(fmt));
        st = GW_EPARSE;
        break;
    default:
        st = gwi_read_other(&r, fmt, buf, len, out);
        break;
    }
    free(buf);
    gwi_reader_close(&r);
    return st;
}
