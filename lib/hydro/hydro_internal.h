/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Private interface of the hydro module, shared by gw_hydro itself and the
 * file readers (CSV, WAMIT, NEMOH, AQWA, Capytaine, BEMIO HDF5; the format
 * table is in readers.h, the formats in docs/formats.md): the
 * object layout, a builder that validates and copies, whole-file reading,
 * locale-independent number parsing and the file:line:column logger.
 */
#ifndef GW_HYDRO_INTERNAL_H
#define GW_HYDRO_INTERNAL_H

#include <stdarg.h>
#include <stddef.h>
#include <gyrowec/hydro.h>
#include "common/error_private.h"
#include "common/gw_internal.h"

/* Largest number of wave headings remembered per data set (more are counted). */
#define GWI_MAX_HEADINGS 128

/* What a loaded file held besides the chosen pair (all zero for gw_hydro_create). */
typedef struct gwi_source {
    const char *format;      /* static string; NULL = built from arrays */
    int dof_i, dof_j, body;  /* the pair read (1-based DOFs, 0-based body); 0,0,0 unknown */
    int n_bodies, n_dofs;    /* in the file (n_dofs per body); 0 = unknown */
    size_t n_headings;       /* in the file (may exceed GWI_MAX_HEADINGS) */
    double headings[GWI_MAX_HEADINGS]; /* [rad], file order */
    int has_heading;         /* heading of the excitation is known */
    double heading;          /* [rad] */
    int has_fluid;           /* rho and g known (used or stated by the file) */
    double rho, g;
    int has_hf;              /* AQWA-style high-frequency added mass (not A_inf) */
    double omega_hf, a_hf;
} gwi_source;

struct gw_hydro {
    size_t n;
    double *omega, *added_mass, *damping; /* n each, in one block with exc_* */
    double *exc_re, *exc_im;              /* n each; valid when has_excitation */
    int has_excitation, has_ainf, has_restoring;
    double a_inf, restoring;
    gwi_source src;                       /* provenance (zero when built from arrays) */
};

/* Validate (as gw_hydro_create) and build; exc_re/exc_im may both be NULL. */
gw_status gwi_hydro_build(size_t n, const double *omega, const double *added_mass,
                          const double *damping, const double *exc_re, const double *exc_im,
                          gw_hydro **out);

/* Reader context: where messages go and how many errors were reported. */
typedef struct gwi_reader {
    const char *path;
    const gw_hydro_load_params *params; /* never NULL inside readers */
    int errors;                         /* error messages reported */
    int max_messages;                   /* stop logging after this many (a summary follows) */
    void *locale;                       /* C numeric locale where available */
    int pair_requested;                 /* gw_hydro_load: params' DOF pair is wanted */
} gwi_reader;

void gwi_reader_init(gwi_reader *r, const char *path, const gw_hydro_load_params *p);
void gwi_reader_close(gwi_reader *r);

/* Report an error "path:line:col: message" (line/col 0 = omitted). Counts it. */
void gwi_reader_error(gwi_reader *r, gw_status s, size_t line, size_t col, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;
/* Fail-and-log: gwi_reader_error(r, s, line, col, ...), then returns s. */
gw_status gwi_fail(gwi_reader *r, gw_status s, size_t line, size_t col, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;
/* Informational/warning message (not counted as an error). */
void gwi_reader_note(gwi_reader *r, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Whole file into a NUL-terminated heap buffer (caller frees). GW_EIO on
   failure (logged), GW_ENOMEM. max_bytes caps the size accepted. */
gw_status gwi_read_file(gwi_reader *r, char **buf, size_t *len, size_t max_bytes);

/* Locale-independent strict number parsing of s[0..len). */
typedef enum gwi_num_result {
    GWI_NUM_OK = 0,
    GWI_NUM_SYNTAX,    /* not a number */
    GWI_NUM_RANGE,     /* overflows double (1e999) */
    GWI_NUM_NONFINITE  /* nan, inf written in the file */
} gwi_num_result;
gwi_num_result gwi_parse_double(const gwi_reader *r, const char *s, size_t len, double *out);

#endif /* GW_HYDRO_INTERNAL_H */
