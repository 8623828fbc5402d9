/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Capytaine NetCDF reader (through libnetcdf, opened from memory): the
 * dataset written by capytaine's assemble_dataset/export_dataset, with
 * variables addressed by dimension NAME (any order):
 *   added_mass, radiation_damping (omega, radiating_dof, influenced_dof)
 *   excitation_force              (omega, wave_direction, influenced_dof, complex)
 *     (else diffraction_force + Froude_Krylov_force)
 *   hydrostatic_stiffness         (influenced_dof, radiating_dof), or Capytaine
 *                                 1.2's (hydrostatic_S): S33 S34 S35 S44 S45 S55
 *                                 (labels from the hydrostatic_S coordinate when
 *                                 it has them, else that order), made symmetric
 *   omega [rad/s], wave_direction [rad], rho, g, water_depth (inf = deep);
 *   DOF names from radiating_dof ("Pitch" or "<body>__Pitch" for several
 *   bodies), as a char array or NetCDF-4 variable-length strings (NC_STRING).
 * Capytaine 1.2 with bodies solved separately: every coefficient variable
 * has a body_name dimension of length N > 1 and the DOF names have no body
 * prefix: body b's 6x6 blocks come from body_name[b]; there are no
 * coupling blocks (they stay absent and the reader says so).
 * Capytaine is dimensional SI with e^{-iwt}: the excitation is conjugated.
 * omega = inf (when present) gives A_inf; omega = 0 is dropped; a frequency
 * whose added mass or damping is NaN (Capytaine 2.x leaves unsolved rows as
 * NaN) is skipped with a message. Extra dimensions of length 1 (such as
 * Capytaine 1.2's body_name of one body) are accepted.
 * Without libnetcdf at build time the reader returns GW_EUNSUP.
 */
#include "readers.h"
#include "scan.h"
#include "netcdf_check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


#if defined(GW_HAVE_NETCDF)
#include <netcdf.h>
#include <netcdf_mem.h>

#define CAPY_MAX_DIMS 8
#define CAPY_MAX_DOFS 600

typedef struct capy_var {
    int id, ndims;
    int dims[CAPY_MAX_DIMS];
    size_t len[CAPY_MAX_DIMS], total;
    double *v;
} capy_var;

static int dim_index(int nc, const capy_var *v, const char *name)
{
    for (int k = 0; k < v->ndims; ++k) {
        char n[NC_MAX_NAME + 1];
        if (nc_inq_dimname(nc, v->dims[k], n) == NC_NOERR && strcmp(n, name) == 0) return k;
    }
    return -1;
}

static gw_status get_var(gwi_reader *r, int nc, const char *name, int required, capy_var *v)
{
    memset(v, 0, sizeof *v);
    int st = nc_inq_varid(nc, name, &v->id);
    if (st != NC_NOERR) {
        if (required)
            gwi_reader_error(r, GW_EPARSE, 0, 0, "no variable '%s': not a Capytaine dataset",
                             name);
        return required ? GW_EPARSE : GW_EINVAL;
    }
    nc_type t;
    if (nc_inq_vartype(nc, v->id, &t) != NC_NOERR || nc_inq_varndims(nc, v->id, &v->ndims) != NC_NOERR ||
        v->ndims > CAPY_MAX_DIMS || nc_inq_vardimid(nc, v->id, v->dims) != NC_NOERR) {
        return gwi_fail(r, GW_EPARSE, 0, 0, "variable '%s': cannot read its shape", name);
    }
    if (t != NC_DOUBLE && t != NC_FLOAT) {
        return gwi_fail(r, GW_EPARSE, 0, 0, "variable '%s': expected float or double values",
                         name);
    }
    v->total = 1;
    for (int k = 0; k < v->ndims; ++k) {
        if (nc_inq_dimlen(nc, v->dims[k], &v->len[k]) != NC_NOERR) return GW_EPARSE;
        if (v->len[k] == 0 || v->total > ((size_t)1 << 28) / v->len[k]) {
            return gwi_fail(r, GW_EPARSE, 0, 0, "variable '%s': empty or too large", name);
        }
        v->total *= v->len[k];
    }
    v->v = malloc(v->total * sizeof(double));
    if (!v->v) return GW_ENOMEM;
    if (nc_get_var_double(nc, v->id, v->v) != NC_NOERR) {
        gwi_reader_error(r, GW_EPARSE, 0, 0, "variable '%s': cannot read its values", name);
        free(v->v);
        v->v = NULL;
        return GW_EPARSE;
    }
    return GW_OK;
}

/* Value at named indices (names[k] -> idx[k]); every dimension must be named. */
static int at(int nc, const capy_var *v, size_t nn, const char *const *names, const size_t *idx,
              double *out)
{
    size_t off = 0, named = 0;
    for (int k = 0; k < v->ndims; ++k) {
        char n[NC_MAX_NAME + 1];
        if (nc_inq_dimname(nc, v->dims[k], n) != NC_NOERR) return 0;
        size_t q = 0;
        while (q < nn && strcmp(n, names[q]) != 0) ++q;
        if (q == nn) {
            if (v->len[k] != 1) return 0; /* e.g. body_name of one body */
            continue;
        }
        if (idx[q] >= v->len[k]) return 0;
        off = off * v->len[k] + idx[q];
        ++named;
    }
    if (named != nn) return 0;
    *out = v->v[off];
    return 1;
}

static const char *const capy_dof_names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

#define CAPY_NAME_MAX 128

/* The n strings of variable var (a 2-D char array (n, strlen) or a 1-D
   NetCDF-4 variable-length string array (n)) into names[n][CAPY_NAME_MAX]
   (truncated, NUL-terminated). GW_OK, GW_ENOMEM or GW_EPARSE (logged). */
static gw_status str_list(gwi_reader *r, int nc, const char *var, size_t n,
                          char (*names)[CAPY_NAME_MAX], const char *what)
{
    int id, ndims, dims[2];
    nc_type t;
    if (nc_inq_varid(nc, var, &id) != NC_NOERR || nc_inq_vartype(nc, id, &t) != NC_NOERR ||
        nc_inq_varndims(nc, id, &ndims) != NC_NOERR) {
        return gwi_fail(r, GW_EPARSE, 0, 0, "no variable '%s' (%s)", var, what);
    }
    if (ndims < 1 || ndims > 2 || nc_inq_vardimid(nc, id, dims) != NC_NOERR)
        return gwi_fail(r, GW_EPARSE, 0, 0, "'%s': unexpected shape", var);
    size_t n0, sl = 0;
    if (nc_inq_dimlen(nc, dims[0], &n0) != NC_NOERR || n0 != n ||
        (ndims == 2 && (nc_inq_dimlen(nc, dims[1], &sl) != NC_NOERR || sl == 0 || sl > 4096)))
        return gwi_fail(r, GW_EPARSE, 0, 0, "'%s': unexpected shape", var);
    if (t == NC_STRING && ndims == 1) {
        char **p = calloc(n ? n : 1, sizeof *p);
        if (!p) return GW_ENOMEM;
        if (nc_get_var_string(nc, id, p) != NC_NOERR) {
            free(p);
            return gwi_fail(r, GW_EPARSE, 0, 0, "'%s': cannot read", var);
        }
        for (size_t k = 0; k < n; ++k) {
            size_t l = 0;
            if (p[k])
                while (l + 1 < CAPY_NAME_MAX && p[k][l]) names[k][l] = p[k][l], ++l;
            names[k][l] = '\0';
        }
        nc_free_string(n, p);
        free(p);
        return GW_OK;
    }
    if (t != NC_CHAR || ndims != 2) {
        return gwi_fail(r, GW_EPARSE, 0, 0,
                         "'%s': expected %s as a char array or NetCDF-4 strings", var, what);
    }
    char *txt = malloc(n * sl + 1);
    if (!txt) return GW_ENOMEM;
    if (nc_get_var_text(nc, id, txt) != NC_NOERR) {
        free(txt);
        return gwi_fail(r, GW_EPARSE, 0, 0, "'%s': cannot read", var);
    }
    for (size_t k = 0; k < n; ++k) {
        const char *q = txt + k * sl;
        size_t l = 0;
        while (l < sl && l + 1 < CAPY_NAME_MAX && q[l]) names[k][l] = q[l], ++l;
        names[k][l] = '\0';
    }
    free(txt);
    return GW_OK;
}

/* DOF names: nd strings of radiating_dof / influenced_dof. Fills dof (1..6, 0 other) and body index. */
static gw_status dof_names(gwi_reader *r, int nc, const char *var, size_t nd, int *dof, int *body,
                           int *nbodies)
{
    char prefixes[8][CAPY_NAME_MAX];
    int np = 0;
    char (*nm)[CAPY_NAME_MAX] = malloc((nd ? nd : 1) * sizeof *nm);
    if (!nm) return GW_ENOMEM;
    gw_status st = str_list(r, nc, var, nd, nm, "DOF names");
    if (st != GW_OK) {
        free(nm);
        return st;
    }
    for (size_t k = 0; k < nd; ++k) {
        const char *s = nm[k];
        size_t l = strlen(s);
        /* body prefix = text before the last "__" */
        size_t cut = 0, name_at = 0;
        for (size_t q = 0; q + 1 < l; ++q)
            if (s[q] == '_' && s[q + 1] == '_') cut = q, name_at = q + 2;
        dof[k] = 0;
        for (int d = 0; d < 6; ++d) {
            size_t m = strlen(capy_dof_names[d]);
            if (l - name_at == m) {
                size_t q = 0;
                while (q < m && (s[name_at + q] | 0x20) == capy_dof_names[d][q]) ++q;
                if (q == m) dof[k] = d + 1;
            }
        }
        int b = 0;
        while (b < np && !(strncmp(prefixes[b], s, cut) == 0 && prefixes[b][cut] == '\0')) ++b;
        if (b == np) {
            if (np == 8) {
                free(nm);
                return gwi_fail(r, GW_EUNSUP, 0, 0, "more than 8 bodies are not supported");
            }
            memcpy(prefixes[np], s, cut);
            prefixes[np][cut] = '\0';
            ++np;
        }
        body[k] = b;
    }
    free(nm);
    *nbodies = np;
    return GW_OK;
}

/* The value of a variable holding one number (0-D, or every dimension of
   length 1); 1 if read (the value may be non-finite). */
static int one_value(int nc, const char *name, double *v)
{
    int id, nd, dims[CAPY_MAX_DIMS];
    if (nc_inq_varid(nc, name, &id) != NC_NOERR || nc_inq_varndims(nc, id, &nd) != NC_NOERR ||
        nd > CAPY_MAX_DIMS || nc_inq_vardimid(nc, id, dims) != NC_NOERR)
        return 0;
    for (int k = 0; k < nd; ++k) {
        size_t l;
        if (nc_inq_dimlen(nc, dims[k], &l) != NC_NOERR || l != 1) return 0;
    }
    return nc_get_var_double(nc, id, v) == NC_NOERR;
}

static int scalar(int nc, const char *name, double *v)
{
    return one_value(nc, name, v) && isfinite(*v);
}

/* Named dimensions of v, ignoring extra dimensions of length 1 (and
   body_name of any length when sep: bodies solved separately). */
static int shape_is(int nc, const capy_var *v, size_t nn, const char *const *names, int sep)
{
    size_t named = 0;
    for (size_t q = 0; q < nn; ++q)
        if (dim_index(nc, v, names[q]) >= 0) ++named;
    size_t extra = 0;
    for (int k = 0; k < v->ndims; ++k) {
        char n[NC_MAX_NAME + 1];
        if (nc_inq_dimname(nc, v->dims[k], n) != NC_NOERR) return 0;
        size_t q = 0;
        while (q < nn && strcmp(n, names[q]) != 0) ++q;
        if (q == nn && v->len[k] != 1 && !(sep && strcmp(n, "body_name") == 0)) ++extra;
    }
    return named == nn && extra == 0;
}

typedef struct capy {
    gwi_reader *r;
    gwi_acc *a;
    int nc;
    capy_var om, am, bd, ex, fk, df, hs, wd;
    int rdof[CAPY_MAX_DOFS], rbody[CAPY_MAX_DOFS], idof[CAPY_MAX_DOFS], ibody[CAPY_MAX_DOFS];
    size_t nrd, nid;
    size_t nsep; /* length of body_name on added_mass (> 1: bodies solved separately) */
    int nb, have_x, xsum;
    size_t *hk;
} capy;

static const char *const an[3] = {"omega", "radiating_dof", "influenced_dof"};
static const char *const xn[4] = {"omega", "wave_direction", "influenced_dof", "complex"};

static int mode_of(int body, int dof) { return dof > 0 ? 6 * body + dof - 1 : -1; }

/* Length of v's body_name dimension (1 when it has none). */
static size_t body_len(const capy *c, const capy_var *v)
{
    int k = dim_index(c->nc, v, "body_name");
    return k < 0 ? 1 : v->len[k];
}

/* at() on slice body_name[b] when the bodies were solved separately. */
static int atb(const capy *c, const capy_var *v, size_t nn, const char *const *names,
               const size_t *idx, size_t b, double *out)
{
    if (c->nsep > 1 && dim_index(c->nc, v, "body_name") >= 0 && nn < CAPY_MAX_DIMS) {
        const char *nm[CAPY_MAX_DIMS];
        size_t ix[CAPY_MAX_DIMS];
        for (size_t q = 0; q < nn; ++q) nm[q] = names[q], ix[q] = idx[q];
        nm[nn] = "body_name";
        ix[nn] = b;
        return at(c->nc, v, nn + 1, nm, ix, out);
    }
    return at(c->nc, v, nn, names, idx, out);
}

/* Global mode of DOF k (influenced: inf = 1) in body slice b. */
static int mode_k(const capy *c, int inf, size_t k, size_t b)
{
    const int *dof = inf ? c->idof : c->rdof, *body = inf ? c->ibody : c->rbody;
    return mode_of(c->nsep > 1 ? (int)b : body[k], dof[k]);
}

/* 1 if var is a char array (n, len) or a string array (n): names to read. */
static int is_name_list(int nc, const char *var, size_t n)
{
    int id, nd, dims[2];
    nc_type t;
    size_t l0;
    if (nc_inq_varid(nc, var, &id) != NC_NOERR || nc_inq_vartype(nc, id, &t) != NC_NOERR ||
        nc_inq_varndims(nc, id, &nd) != NC_NOERR || nd < 1 || nd > 2 ||
        nc_inq_vardimid(nc, id, dims) != NC_NOERR || nc_inq_dimlen(nc, dims[0], &l0) != NC_NOERR)
        return 0;
    return l0 == n && ((t == NC_CHAR && nd == 2) || (t == NC_STRING && nd == 1));
}

/* Provenance for gw_bem_get_writer/_get_body_name: Capytaine writes its
   version as the global attribute capytaine_version (when it does); the
   writer is Capytaine by the dataset's layout. */
static void capy_provenance(capy *c)
{
    nc_type t;
    size_t len = 0;
    char v[64];
    gwi_acc_text(c->a->writer, sizeof c->a->writer, "Capytaine");
    if (nc_inq_att(c->nc, NC_GLOBAL, "capytaine_version", &t, &len) == NC_NOERR && t == NC_CHAR &&
        len > 0 && len < sizeof v && nc_get_att_text(c->nc, NC_GLOBAL, "capytaine_version", v) == NC_NOERR) {
        v[len] = '\0';
        gwi_acc_text(c->a->version, sizeof c->a->version, v);
    }
}

/* Say that the bodies were solved separately (with their names when the file has them). */
static void note_separate(capy *c)
{
    char msg[512] = "";
    size_t used = 0;
    char(*nm)[CAPY_NAME_MAX] = malloc(c->nsep * sizeof *nm);
    if (nm && is_name_list(c->nc, "body_name", c->nsep) &&
        str_list(c->r, c->nc, "body_name", c->nsep, nm, "body names") == GW_OK) {
        size_t cap = sizeof msg - 2; /* room for ")" */
        for (size_t b = 0; b < c->nsep; ++b) (void)gwi_acc_body_name(c->a, b, nm[b]);
        for (size_t b = 0; b < c->nsep && used < cap; ++b) {
            int w = snprintf(msg + used, cap - used, "%s'%s'", b ? ", " : " (", nm[b]);
            if (w < 0 || (size_t)w >= cap - used) {
                used = strlen(msg);
                break;
            }
            used += (size_t)w;
        }
        memcpy(msg + used, ")", 2);
    }
    free(nm);
    gwi_reader_note(c->r,
                    "body_name has %zu bodies%s, solved separately (DOF names without a body "
                    "prefix): loaded as %zu bodies without coupling blocks (the added mass and "
                    "damping between different bodies are absent)",
                    c->nsep, msg, c->nsep);
}

static gw_status capy_shapes(capy *c)
{
    gwi_reader *r = c->r;
    gw_status st = GW_OK;
    GWI_CHECK(st, get_var(r, c->nc, "omega", 1, &c->om));
    GWI_CHECK(st, get_var(r, c->nc, "added_mass", 1, &c->am));
    GWI_CHECK(st, get_var(r, c->nc, "radiation_damping", 1, &c->bd));
    if (c->om.ndims != 1 || dim_index(c->nc, &c->om, "omega") != 0)
        GWI_FAIL(r, st, GW_EUNSUP, 0, 0,
                 "'omega' is not the frequency dimension (datasets indexed by period or "
                 "wavenumber are not supported)");
    c->nsep = body_len(c, &c->am);
    if (c->nsep > 8) GWI_FAIL(r, st, GW_EUNSUP, 0, 0, "more than 8 bodies are not supported");
    if (!shape_is(c->nc, &c->am, 3, an, c->nsep > 1) ||
        !shape_is(c->nc, &c->bd, 3, an, c->nsep > 1) || body_len(c, &c->bd) != c->nsep)
        GWI_FAIL(r, st, GW_EPARSE, 0, 0,
                 "added_mass, radiation_damping: expected dimensions (omega, radiating_dof, "
                 "influenced_dof), or (body_name, omega, radiating_dof, influenced_dof)");
    c->nrd = c->am.len[dim_index(c->nc, &c->am, "radiating_dof")];
    c->nid = c->am.len[dim_index(c->nc, &c->am, "influenced_dof")];
    if (c->nrd > CAPY_MAX_DOFS || c->nid > CAPY_MAX_DOFS)
        GWI_FAIL(r, st, GW_EUNSUP, 0, 0, "more than %d DOFs", CAPY_MAX_DOFS);
    int nbi = 0;
    GWI_CHECK(st, dof_names(r, c->nc, "radiating_dof", c->nrd, c->rdof, c->rbody, &c->nb));
    GWI_CHECK(st, dof_names(r, c->nc, "influenced_dof", c->nid, c->idof, c->ibody, &nbi));
    if (nbi > c->nb) c->nb = nbi;
    if (c->nsep > 1) {
        if (c->nb > 1)
            GWI_FAIL(r, st, GW_EUNSUP, 0, 0,
                     "body_name of length %zu and DOF names with body prefixes: not a "
                     "supported layout (expected one or the other)",
                     c->nsep);
        c->nb = (int)c->nsep;
        note_separate(c);
    }
done:
    return st;
}

static gw_status capy_excitation_vars(capy *c)
{
    gw_status st = GW_OK;
    if (get_var(c->r, c->nc, "excitation_force", 0, &c->ex) == GW_OK) {
        c->have_x = 1;
    } else if (get_var(c->r, c->nc, "diffraction_force", 0, &c->df) == GW_OK &&
               get_var(c->r, c->nc, "Froude_Krylov_force", 0, &c->fk) == GW_OK) {
        c->have_x = c->xsum = 1;
    }
    if (!c->have_x) {
        gwi_reader_note(c->r, "no excitation_force: no excitation");
        return GW_OK;
    }
    const capy_var *xv = c->xsum ? &c->df : &c->ex;
    int sep = c->nsep > 1;
    if (!shape_is(c->nc, xv, 4, xn, sep) || (c->xsum && !shape_is(c->nc, &c->fk, 4, xn, sep)))
        GWI_FAIL(c->r, st, GW_EUNSUP, 0, 0,
                 "excitation: expected dimensions (omega, wave_direction, influenced_dof, "
                 "complex)");
    if (sep && (body_len(c, xv) != c->nsep || (c->xsum && body_len(c, &c->fk) != c->nsep))) {
        gwi_reader_note(c->r, "bodies solved separately but the excitation has no body_name "
                              "dimension of length %zu: no excitation",
                        c->nsep);
        c->have_x = 0;
        return GW_OK;
    }
    GWI_CHECK(st, get_var(c->r, c->nc, "wave_direction", 1, &c->wd));
    c->hk = malloc(c->wd.total * sizeof *c->hk);
    if (!c->hk) GWI_CHECK(st, GW_ENOMEM);
    for (size_t k = 0; k < c->wd.total; ++k)
        GWI_CHECK(st, gwi_acc_heading(c->a, c->wd.v[k] * 180.0 / GWI_M_PI, &c->hk[k]));
done:
    return st;
}

/* DOF pair (1-based) of a hydrostatic_S label "S34" (any case, blanks around); 0 if none. */
static int s_label(const char *s, int *i, int *j)
{
    while (*s == ' ') ++s;
    if ((*s | 0x20) != 's' || s[1] < '1' || s[1] > '6' || s[2] < '1' || s[2] > '6') return 0;
    const char *q = s + 3;
    while (*q == ' ') ++q;
    if (*q) return 0;
    *i = s[1] - '0';
    *j = s[2] - '0';
    return 1;
}

/* Capytaine 1.2: hydrostatic_stiffness([body_name,] hydrostatic_S), the
   upper triangle of the heave/roll/pitch block, made symmetric. */
static gw_status capy_restoring_s(capy *c)
{
    static const int def[6][2] = {{3, 3}, {3, 4}, {3, 5}, {4, 4}, {4, 5}, {5, 5}};
    int kd = dim_index(c->nc, &c->hs, "hydrostatic_S");
    size_t ns = c->hs.len[kd], nbv = body_len(c, &c->hs);
    int pair[64][2];
    if (ns > 64) {
        gwi_reader_note(c->r, "hydrostatic_S has %zu entries: not understood, no restoring", ns);
        return GW_OK;
    }
    int id, labelled = 0;
    nc_type t;
    if (nc_inq_varid(c->nc, "hydrostatic_S", &id) == NC_NOERR &&
        nc_inq_vartype(c->nc, id, &t) == NC_NOERR && (t == NC_CHAR || t == NC_STRING)) {
        char(*nm)[CAPY_NAME_MAX] = malloc(ns * sizeof *nm);
        if (!nm) return GW_ENOMEM;
        gw_status st = str_list(c->r, c->nc, "hydrostatic_S", ns, nm, "stiffness labels");
        if (st != GW_OK) {
            free(nm);
            return st;
        }
        for (size_t k = 0; k < ns; ++k)
            if (!s_label(nm[k], &pair[k][0], &pair[k][1])) {
                gwi_reader_error(c->r, GW_EPARSE, 0, 0,
                                 "hydrostatic_S[%zu] = '%s': expected a label S<i><j> "
                                 "(i, j = 1..6)",
                                 k, nm[k]);
                free(nm);
                return GW_EPARSE;
            }
        free(nm);
        labelled = 1;
    } else if (ns == 6) {
        memcpy(pair, def, sizeof def);
    } else {
        gwi_reader_note(c->r, "hydrostatic_S of length %zu without labels: no restoring", ns);
        return GW_OK;
    }
    if (nbv != (size_t)c->nb && nbv != 1) {
        gwi_reader_note(c->r, "hydrostatic_stiffness has %zu bodies, the dataset %d: no "
                              "restoring",
                        nbv, c->nb);
        return GW_OK;
    }
    if (!labelled)
        gwi_reader_note(c->r, "hydrostatic_S has no labels: read as S33 S34 S35 S44 S45 S55");
    static const char *const sn[2] = {"hydrostatic_S", "body_name"};
    for (size_t b = 0; b < nbv; ++b)
        for (size_t k = 0; k < ns; ++k) {
            size_t idx[2] = {k, b};
            double v;
            if (!at(c->nc, &c->hs, nbv > 1 ? 2 : 1, sn, idx, &v) || !isfinite(v)) continue;
            int bi = 6 * (int)b, i = pair[k][0] - 1, j = pair[k][1] - 1;
            gw_status st = gwi_acc_rest(c->a, 0, bi + i, bi + j, v);
            if (st == GW_OK && i != j) st = gwi_acc_rest(c->a, 0, bi + j, bi + i, v);
            GWI_TRY(st);
        }
    return GW_OK;
}

static gw_status capy_restoring(capy *c)
{
    if (get_var(c->r, c->nc, "hydrostatic_stiffness", 0, &c->hs) != GW_OK) {
        gwi_reader_note(c->r, "no hydrostatic_stiffness: no restoring");
        return GW_OK;
    }
    if (dim_index(c->nc, &c->hs, "hydrostatic_S") >= 0) return capy_restoring_s(c);
    static const char *const hn[2] = {"influenced_dof", "radiating_dof"};
    size_t nbv = c->nsep > 1 ? c->nsep : 1;
    if (c->nsep > 1 && body_len(c, &c->hs) != c->nsep) {
        gwi_reader_note(c->r, "bodies solved separately but hydrostatic_stiffness has no "
                              "body_name dimension of length %zu: no restoring",
                        c->nsep);
        return GW_OK;
    }
    int any = 0;
    for (size_t b = 0; b < nbv; ++b)
        for (size_t i = 0; i < c->nid; ++i)
            for (size_t j = 0; j < c->nrd; ++j) {
                size_t idx[2] = {i, j};
                double v;
                int I = mode_k(c, 1, i, b), J = mode_k(c, 0, j, b);
                if (I < 0 || J < 0 || !atb(c, &c->hs, 2, hn, idx, b, &v) || !isfinite(v))
                    continue;
                GWI_TRY(gwi_acc_rest(c->a, 0, I, J, v));
                any = 1;
            }
    if (!any)
        gwi_reader_note(c->r, "hydrostatic_stiffness: dimensions not understood (expected "
                              "(influenced_dof, radiating_dof) or (hydrostatic_S)): no "
                              "restoring");
    return GW_OK;
}

/* 1 if every added mass and damping of frequency f is finite. */
static int capy_row_finite(const capy *c, size_t f)
{
    for (size_t b = 0; b < c->nsep; ++b)
        for (size_t j = 0; j < c->nrd; ++j)
            for (size_t i = 0; i < c->nid; ++i) {
                size_t idx[3] = {f, j, i};
                double a, bb;
                if (!atb(c, &c->am, 3, an, idx, b, &a) || !atb(c, &c->bd, 3, an, idx, b, &bb) ||
                    !isfinite(a) || !isfinite(bb))
                    return 0;
            }
    return 1;
}

static gw_status capy_excitation_row(capy *c, size_t f, double w)
{
    const capy_var *xv = c->xsum ? &c->df : &c->ex;
    for (size_t b = 0; b < c->nsep; ++b)
        for (size_t h = 0; h < c->wd.total; ++h)
            for (size_t i = 0; i < c->nid; ++i) {
                int I = mode_k(c, 1, i, b);
                double re, im, re2 = 0, im2 = 0;
                size_t i0[4] = {f, h, i, 0}, i1[4] = {f, h, i, 1};
                if (!atb(c, xv, 4, xn, i0, b, &re) || !atb(c, xv, 4, xn, i1, b, &im) ||
                    (c->xsum && (!atb(c, &c->fk, 4, xn, i0, b, &re2) ||
                                 !atb(c, &c->fk, 4, xn, i1, b, &im2)))) {
                    return gwi_fail(c->r, GW_EPARSE, 0, 0, "excitation: unexpected shape");
                }
                if (I < 0) continue;
                /* e^{-iwt} -> e^{+iwt}: conjugate */
                GWI_TRY(gwi_acc_exc(c->a, f + 1, w, c->hk[h], I, re + re2, -(im + im2)));
            }
    return GW_OK;
}

static gw_status capy_frequency(capy *c, size_t f)
{
    double w = c->om.v[f];
    if (isnan(w) || w < 0) {
        return gwi_fail(c->r, GW_EPARSE, 0, 0, "omega[%zu] = %g: expected >= 0", f, w);
    }
    if (w == 0.0) return GW_OK;
    if (!isinf(w) && !capy_row_finite(c, f)) {
        gwi_reader_note(c->r, "omega[%zu] = %g rad/s: added mass or damping is NaN (not solved): "
                              "frequency skipped",
                        f, w);
        return GW_OK;
    }
    for (size_t b = 0; b < c->nsep; ++b)
        for (size_t j = 0; j < c->nrd; ++j)
            for (size_t i = 0; i < c->nid; ++i) {
                size_t idx[3] = {f, j, i};
                double a, bb;
                int I = mode_k(c, 1, i, b), J = mode_k(c, 0, j, b);
                if (!atb(c, &c->am, 3, an, idx, b, &a) || !atb(c, &c->bd, 3, an, idx, b, &bb)) {
                    return gwi_fail(c->r, GW_EPARSE, 0, 0,
                                     "radiation_damping: shape differs from added_mass");
                }
                if (I < 0 || J < 0) continue;
                GWI_TRY(isinf(w) ? (isfinite(a) ? gwi_acc_ainf(c->a, 0, I, J, a) : GW_OK)
                                        : gwi_acc_rad(c->a, f + 1, w, I, J, a, bb));
            }
    return (c->have_x && !isinf(w)) ? capy_excitation_row(c, f, w) : GW_OK;
}

static void capy_free(capy *c)
{
    capy_var *vs[8] = {&c->om, &c->am, &c->bd, &c->ex, &c->fk, &c->df, &c->hs, &c->wd};
    for (int k = 0; k < 8; ++k) free(vs[k]->v);
    free(c->hk);
    if (c->nc >= 0) nc_close(c->nc);
}

static gw_status capy_open(gwi_reader *r, const char *buf, size_t len, char **copy, int *nc)
{
    if (len >= 3 && memcmp(buf, "CDF", 3) == 0) {
        /* libnetcdf trusts header counts: check them before it allocates */
        char why[256];
        if (!gwi_netcdf_classic_check(buf, len, why, sizeof why)) {
            return gwi_fail(r, GW_EPARSE, 0, 0, "malformed NetCDF file: %s", why);
        }
    }
    *copy = malloc(len ? len : 1);
    if (!*copy) return GW_ENOMEM;
    memcpy(*copy, buf, len);
    int ncst = nc_open_mem("gyrowec.nc", NC_NOWRITE, len, *copy, nc);
    if (ncst != NC_NOERR) {
        gwi_reader_error(r, GW_EPARSE, 0, 0, "not a readable NetCDF file: %s", nc_strerror(ncst));
        *nc = -1;
        return GW_EPARSE;
    }
    return GW_OK;
}

gw_status gwi_read_capytaine(gwi_reader *r, const char *buf, size_t len, gwi_acc *a)
{
    capy c;
    memset(&c, 0, sizeof c);
    c.r = r;
    c.a = a;
    c.nc = -1;
    char *copy = NULL;
    a->format = "Capytaine NetCDF";
    a->what_x = "excitation_force";
    gw_status st = capy_open(r, buf, len, &copy, &c.nc);
    if (st != GW_OK) goto done;
    GWI_CHECK(st, capy_shapes(&c));
    a->nbodies = c.nb;
    capy_provenance(&c);
    double rho = NAN, g = NAN;
    if (scalar(c.nc, "rho", &rho) && scalar(c.nc, "g", &g)) {
        gwi_acc_fluid(a, rho, g);
        const gw_hydro_load_params *p = r->params;
        if ((p->rho > 0 && p->rho != rho) || (p->g > 0 && p->g != g))
            gwi_reader_note(r, "Capytaine output is dimensional: rho = %g, g = %g of the file are "
                               "kept (the requested rho/g are not applied)",
                            rho, g);
    }
    double depth;
    if (one_value(c.nc, "water_depth", &depth) && !isnan(depth))
        a->depth = depth > 0 ? depth : INFINITY; /* inf (deep water) stays +inf */
    GWI_CHECK(st, capy_excitation_vars(&c));
    GWI_CHECK(st, capy_restoring(&c));
    for (size_t f = 0; f < c.om.total; ++f) GWI_CHECK(st, capy_frequency(&c, f));
done:
    capy_free(&c);
    free(copy);
    return st;
}

#else /* !GW_HAVE_NETCDF */

gw_status gwi_read_capytaine(gwi_reader *r, const char *buf, size_t len, gwi_acc *a)
{
    (void)buf;
    (void)len;
    (void)a;
    return gwi_fail(r, GW_EUNSUP, 0, 0,
                     "NetCDF (Capytaine) file: this gyrowec was built without libnetcdf "
                     "(install libnetcdf-dev and rebuild)");
}

#endif
