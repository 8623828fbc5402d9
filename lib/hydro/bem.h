/*
 * Shared machinery of the BEM-code readers (WAMIT, NEMOH, AQWA, Capytaine):
 * bounded line and token scanning of an in-memory text, number fields with
 * file:line:column errors, an accumulator of frequency rows that sorts,
 * validates and builds the gw_hydro in one place, heading selection, and
 * neighbour-file paths (fpso.1 -> fpso.3).
 */
#ifndef GW_HYDRO_BEM_H
#define GW_HYDRO_BEM_H

#include "readers.h"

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

/* ---- rows ---------------------------------------------------------------- */
#define GWI_ROW_AB 1u
#define GWI_ROW_X 2u

typedef struct gwi_row {
    double w, a, b, xr, xi;
    double key;     /* reader's matching key (e.g. the WAMIT period as written) */
    size_t line;    /* where the row's A/B came from (for messages) */
    unsigned flags; /* GWI_ROW_AB | GWI_ROW_X */
} gwi_row;

typedef struct gwi_result {
    gwi_row *rows;
    size_t n, cap;
    int has_ainf, has_c;
    double ainf, c;
    gwi_source src;
} gwi_result;

void gwi_result_init(gwi_result *res, const char *format, const gwi_reader *r);
void gwi_result_free(gwi_result *res);
/* Append a zeroed row; NULL on out of memory (the caller returns GW_ENOMEM). */
gwi_row *gwi_result_add(gwi_result *res);
/* Add a heading [rad] to src (counted; kept while room). */
void gwi_result_add_heading(gwi_result *res, double rad);
/* Sort by omega, check (every row has A/B; excitation on all rows or none;
   omega > 0 finite and distinct; at least GW_HYDRO_MIN_POINTS), build, set
   A_inf / restoring / provenance, and free the rows. Logs every problem.
   what_x names the excitation source for messages. */
gw_status gwi_result_finish(gwi_reader *r, gwi_result *res, const char *what_x, gw_hydro **out);

/* ---- choices ---------------------------------------------------------------- */
/* Index of the heading to use among n headings [deg] (file order): p->heading
   NAN = 0; else the one within 0.01 deg (then modulo 360). GW_EINVAL, logged
   with the list, when absent. */
gw_status gwi_pick_heading(gwi_reader *r, const double *deg, size_t n, const char *where,
                           size_t *idx);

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
/* 1 if path names an existing regular file / directory. */
int gwi_is_file(const char *path);
int gwi_is_dir(const char *path);
/* Case-insensitive: does the path end with suffix? */
int gwi_ends_with_ci(const char *path, const char *suffix);

/* Read a neighbour file with messages naming it: a sub-reader shares params
   and the error count with the parent. */
gw_status gwi_read_neighbour(gwi_reader *parent, const char *path, gwi_reader *sub, char **buf,
                             size_t *len);
void gwi_neighbour_done(gwi_reader *parent, gwi_reader *sub);

#define GWI_NEIGHBOUR_MAX_BYTES ((size_t)256 * 1024 * 1024)

#endif /* GW_HYDRO_BEM_H */
