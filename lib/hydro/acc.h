/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The one row accumulator of the hydro readers. A reader pushes every value
 * it finds (radiation A/B of any mode pair at any frequency, A_inf,
 * excitation per mode and heading, restoring, high-frequency added mass,
 * fluid properties), already in SI and e^{+iwt}; gwi_acc_finish sorts,
 * checks and builds the gw_bem in one place, so no reader can leave a
 * half-built object and every reader gets the same checks.
 *
 * Modes are 0-based and global: mode = 6 * body + dof - 1.
 */
#ifndef GW_HYDRO_ACC_H
#define GW_HYDRO_ACC_H

#include "hydro_internal.h"

#include <gyrowec/bem.h>

enum { GWI_E_RAD, GWI_E_AINF, GWI_E_EXC, GWI_E_REST, GWI_E_HF };

typedef struct gwi_entry {
    double w;      /* rad/s (RAD, EXC, HF) */
    double v1, v2; /* A,B | A_inf | re,im | C | A_hf */
    size_t line;   /* where it came from (0 = unknown) */
    int kind;
    int i, j;      /* modes; EXC: i = mode, j = heading index */
    unsigned part; /* RAD: 1 = A only, 2 = B only, 3 = both */
} gwi_entry;

typedef struct gwi_acc {
    gwi_reader *r;
    const char *format;  /* static name, e.g. "WAMIT .out" */
    const char *what_x;  /* where excitation came from, for messages */
    gwi_entry *e;
    size_t n, cap;
    double *heads;       /* [deg], file order */
    size_t nh, caph;
    int nbodies;         /* declared by the file (0 = from the modes seen) */
    int has_fluid;
    double rho, g, depth; /* depth: INFINITY = deep, NAN = not stated */
    int no_heading;      /* excitation of an unstated heading (CSV) */
    int skipped_exc;     /* excitation rows at frequencies without radiation */
    /* provenance (gw_bem_get_body_name, _get_writer, _get_solver, _get_rescaled) */
    int rescaled;        /* 1: the file's values were normalised and are scaled to SI here */
    const char *scaling; /* static: what decided it (NULL: the format's rule) */
    char writer[96], version[64], solver[64]; /* "" = not stated */
    char **names;        /* nnames body names (heap, "" = none) */
    size_t nnames;
} gwi_acc;

void gwi_acc_init(gwi_acc *a, gwi_reader *r, const char *format);
void gwi_acc_free(gwi_acc *a);
/* Each returns GW_OK or GW_ENOMEM. */
gw_status gwi_acc_rad(gwi_acc *a, size_t line, double w, int i, int j, double am, double b);
/* Added mass (part 1) or damping (part 2) alone, for formats that list them apart. */
gw_status gwi_acc_rad_part(gwi_acc *a, size_t line, double w, int i, int j, unsigned part,
                           double v);
gw_status gwi_acc_ainf(gwi_acc *a, size_t line, int i, int j, double am);
gw_status gwi_acc_exc(gwi_acc *a, size_t line, double w, size_t heading, int i, double re,
                      double im);
gw_status gwi_acc_rest(gwi_acc *a, size_t line, int i, int j, double c);
gw_status gwi_acc_hf(gwi_acc *a, double w, int i, int j, double am);
/* Index of heading deg (exact match) or a new one; GW_ENOMEM. */
gw_status gwi_acc_heading(gwi_acc *a, double deg, size_t *k);
void gwi_acc_fluid(gwi_acc *a, double rho, double g);
/* Name of body (0-based) as the file states it (copied, at most 255 bytes kept). */
gw_status gwi_acc_body_name(gwi_acc *a, size_t body, const char *name);
/* Copy s into a provenance field (truncated, trailing blanks dropped). */
void gwi_acc_text(char *dst, size_t cap, const char *s);
/* Check and build (the accumulator is freed either way). Logs every problem. */
gw_status gwi_acc_finish(gwi_acc *a, gw_bem **out);

/* gw_bem_pair with messages through r (r may be NULL: silent). */
gw_status gwi_bem_pair(const gw_bem *b, gwi_reader *r, int body, int dof_i, int dof_j,
                       double heading, gw_hydro **out);
/* The one pair (di, dj) of h as body 0 (the CSV; heading unstated). */
gw_status gwi_acc_push_hydro(gwi_acc *a, const gw_hydro *h, int di, int dj);

/* Fail-and-log: report (file:line:col) with status s and jump to done. */
#define GWI_FAIL(r, st, s, line, col, ...)                                                   \
    do {                                                                                      \
        gwi_reader_error((r), (s), (line), (col), __VA_ARGS__);                               \
        (st) = (s);                                                                           \
        goto done;                                                                            \
    } while (0)
/* Propagate a failed status (already logged) to done: GWI_CHECK
   (common/error_private.h). */

#endif /* GW_HYDRO_ACC_H */
