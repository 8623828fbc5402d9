/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Scanning helpers of the BEM-code readers (WAMIT, NEMOH, AQWA): bounded
 * line and token scanning of an in-memory text, number fields with
 * file:line:column errors, rho/g selection and neighbour-file paths
 * (fpso.1 -> fpso.3).
 */
#ifndef GW_HYDRO_SCAN_H
#define GW_HYDRO_SCAN_H

#include "hydro_internal.h"

/* ---- lines and tokens ---------------------------------------------------- */
typedef struct gwi_lines {
    const char *p, *end;
    size_t line; /* number of the line last returned (1-based) */
} gwi_lines;

void gwi_lines_init(gwi_lines *L, const char *buf, size_t len);
/* Next line [*s, *e) without '\n' / trailing '\r'. Returns 0 at the end. */
int gwi_lines_next(gwi_lines *L, const char **s, const char **e);

typedef struct gwi_tok {
    const char *s;
    size_t len, col; /* col 1-based within the line */
} gwi_tok;

/* Whitespace-separated tokens of [s, e); returns the count (may exceed max;
   only the first max are stored). line is the start of the line (for col). */
size_t gwi_tokens(const char *line, const char *s, const char *e, gwi_tok *t, size_t max);

/* 1 if [s,e) is blank. */
int gwi_blank(const char *s, const char *e);
/* Case-insensitive search of needle in [s, e); returns the match or NULL. */
const char *gwi_find_ci(const char *s, const char *e, const char *needle);
/* Case-sensitive search. */
const char *gwi_find(const char *s, const char *e, const char *needle);

/* Number fields: on failure log "file:line:col: <what>: expected a number ..." and return 0. */
int gwi_tok_double(gwi_reader *r, const gwi_tok *t, size_t line, const char *what, double *out);
/* Integer field (digits with optional sign; a Fortran real like "1.0" is not an integer). */
int gwi_tok_int(gwi_reader *r, const gwi_tok *t, size_t line, const char *what, long lo,
                long hi, long *out);
/* Quiet variants: 1 if the token is a number / integer. */
int gwi_tok_is_double(const gwi_reader *r, const gwi_tok *t, double *out);
int gwi_tok_is_int(const gwi_tok *t, long *out);

/* ---- choices ---------------------------------------------------------------- */
/* rho, g to dimensionalise with: params (> 0), else file (> 0), else 1025 / 9.81. */
double gwi_pick_rho(const gwi_reader *r, double file_rho);
double gwi_pick_g(const gwi_reader *r, double file_g);

/* ---- neighbour files -------------------------------------------------------- */
/* path with its extension (after the last '.' of the last component) replaced
   by ext (which includes the dot); heap string or NULL. */
char *gwi_path_with_ext(const char *path, const char *ext);
/* dir + "/" + name; heap string or NULL. */
char *gwi_path_join(const char *dir, const char *name);
/* Directory part of path ("." when none); heap string or NULL. */
char *gwi_path_dir(const char *path);
/* Last component of path (points into path). */
const char *gwi_path_base(const char *path);
/* 1 if path names an existing regular file. */
int gwi_is_file(const char *path);

/* Read a neighbour file with messages naming it: a sub-reader shares params
   and the error count with the parent. */
gw_status gwi_read_neighbour(gwi_reader *parent, const char *path, gwi_reader *sub, char **buf,
                             size_t *len);
void gwi_neighbour_done(gwi_reader *parent, gwi_reader *sub);

#define GWI_NEIGHBOUR_MAX_BYTES ((size_t)256 * 1024 * 1024)

#endif /* GW_HYDRO_SCAN_H */
