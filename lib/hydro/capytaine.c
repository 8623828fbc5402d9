/*
 * Capytaine NetCDF reader (through libnetcdf, opened from memory): the
 * dataset written by capytaine's assemble_dataset/export_dataset, with
 * variables addressed by dimension NAME (any order):
 *   added_mass, radiation_damping (omega, radiating_dof, influenced_dof)
 *   excitation_force              (omega, wave_direction, influenced_dof, complex)
 *     (else diffraction_force + Froude_Krylov_force)
 *   hydrostatic_stiffness         (influenced_dof, radiating_dof)
 *   omega [rad/s], wave_direction [rad], rho, g; DOF names from radiating_dof
 *   ("Pitch" or "<body>__Pitch" for several bodies).
 * Capytaine is dimensional SI with e^{-iwt}: the excitation is conjugated.
 * omega = inf (when present) gives A_inf; omega = 0 is dropped.
 * Without libnetcdf at build time the reader returns GW_EUNSUP.
 */
#include "bem.h"
#include "netcdf_check.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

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
        gwi_reader_error(r, GW_EPARSE, 0, 0, "variable '%s': cannot read its shape", name);
        return GW_EPARSE;
    }
    if (t != NC_DOUBLE && t != NC_FLOAT) {
        gwi_reader_error(r, GW_EPARSE, 0, 0, "variable '%s': expected float or double values",
                         name);
        return GW_EPARSE;
    }
    v->total = 1;
    for (int k = 0; k < v->ndims; ++k) {
        if (nc_inq_dimlen(nc, v->dims[k], &v->len[k]) != NC_NOERR) return GW_EPARSE;
        if (v->len[k] == 0 || v->total > ((size_t)1 << 28) / v->len[k]) {
            gwi_reader_error(r, GW_EPARSE, 0, 0, "variable '%s': empty or too large", name);
            return GW_EPARSE;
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
    size_t off = 0;
    if ((size_t)v->ndims != nn) return 0;
    for (int k = 0; k < v->ndims; ++k) {
        char n[NC_MAX_NAME + 1];
        if (nc_inq_dimname(nc, v->dims[k], n) != NC_NOERR) return 0;
        size_t q = 0;
        while (q < nn && strcmp(n, names[q]) != 0) ++q;
        if (q == nn || idx[q] >= v->len[k]) return 0;
        off = off * v->len[k] + idx[q];
    }
    *out = v->v[off];
    return 1;
}

static const char *const capy_dof_names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

/* DOF names: nd strings of radiating_dof / influenced_dof. Fills dof (1..6, 0 other) and body index. */
static gw_status dof_names(gwi_reader *r, int nc, const char *var, size_t nd, int *dof, int *body,
                           int *nbodies)
{
    int id, ndims, dims[2];
    nc_type t;
    char prefixes[8][64];
    int np = 0;
    if (nc_inq_varid(nc, var, &id) != NC_NOERR || nc_inq_vartype(nc, id, &t) != NC_NOERR ||
        nc_inq_varndims(nc, id, &ndims) != NC_NOERR) {
        gwi_reader_error(r, GW_EPARSE, 0, 0, "no variable '%s' (DOF names)", var);
        return GW_EPARSE;
    }
    if (t != NC_CHAR || ndims != 2 || nc_inq_vardimid(nc, id, dims) != NC_NOERR) {
        gwi_reader_error(r, GW_EPARSE, 0, 0, "'%s': expected a char array of DOF names", var);
        return GW_EPARSE;
    }
    size_t n0, sl;
    if (nc_inq_dimlen(nc, dims[0], &n0) != NC_NOERR || nc_inq_dimlen(nc, dims[1], &sl) != NC_NOERR ||
        n0 != nd || sl == 0 || sl > 4096) {
        gwi_reader_error(r, GW_EPARSE, 0, 0, "'%s': unexpected shape", var);
        return GW_EPARSE;
    }
    char *txt = malloc(nd * sl + 1);
    if (!txt) return GW_ENOMEM;
    if (nc_get_var_text(nc, id, txt) != NC_NOERR) {
        free(txt);
        gwi_reader_error(r, GW_EPARSE, 0, 0, "'%s': cannot read", var);
        return GW_EPARSE;
    }
    for (size_t k = 0; k < nd; ++k) {
        const char *s = txt + k * sl;
        size_t l = 0;
        while (l < sl && s[l]) ++l;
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
        size_t pl = cut < 63 ? cut : 63;
        int b = 0;
        while (b < np && !(strncmp(prefixes[b], s, pl) == 0 && prefixes[b][pl] == '\0')) ++b;
        if (b == np) {
            if (np == 8) {
                free(txt);
                gwi_reader_error(r, GW_EUNSUP, 0, 0, "more than 8 bodies are not supported");
                return GW_EUNSUP;
            }
            memcpy(prefixes[np], s, pl);
            prefixes[np][pl] = '\0';
            ++np;
        }
        body[k] = b;
    }
    free(txt);
    *nbodies = np;
    return GW_OK;
}

static int scalar(int nc, const char *name, double *v)
{
    int id, nd;
    if (nc_inq_varid(nc, name, &id) != NC_NOERR || nc_inq_varndims(nc, id, &nd) != NC_NOERR ||
        nd != 0)
        return 0;
    return nc_get_var_double(nc, id, v) == NC_NOERR && isfinite(*v);
}

gw_status gwi_read_capytaine(gwi_reader *r, const char *buf, size_t len, gw_hydro **out)
{
    const gw_hydro_load_params *p = r->params;
    gw_status st = GW_OK;
    int nc = -1;
    capy_var om, am, bd, ex, fk, df, hs, wd;
    int rdof[CAPY_MAX_DOFS], rbody[CAPY_MAX_DOFS], idof[CAPY_MAX_DOFS], ibody[CAPY_MAX_DOFS];
    int nb = 0, nbi = 0;
    gwi_result res;
    memset(&om, 0, sizeof om);
    am = bd = ex = fk = df = hs = wd = om;
    gwi_result_init(&res, "Capytaine NetCDF", r);
    if (len >= 3 && memcmp(buf, "CDF", 3) == 0) {
        /* libnetcdf trusts header counts: check them before it allocates */
        char why[256];
        if (!gwi_netcdf_classic_check(buf, len, why, sizeof why)) {
            gwi_reader_error(r, GW_EPARSE, 0, 0, "malformed NetCDF file: %s", why);
            return GW_EPARSE;
        }
    }
    char *copy = malloc(len ? len : 1);
    if (!copy) return GW_ENOMEM;
    memcpy(copy, buf, len);
    int ncst = nc_open_mem("gyrowec.nc", NC_NOWRITE, len, copy, &nc);
    if (ncst != NC_NOERR) {
        gwi_reader_error(r, GW_EPARSE, 0, 0, "not a readable NetCDF file: %s", nc_strerror(ncst));
        free(copy);
        return GW_EPARSE;
    }
    if ((st = get_var(r, nc, "omega", 1, &om)) != GW_OK) goto done;
    if ((st = get_var(r, nc, "added_mass", 1, &am)) != GW_OK) goto done;
    if ((st = get_var(r, nc, "radiation_damping", 1, &bd)) != GW_OK) goto done;
    if (om.ndims != 1 || dim_index(nc, &om, "omega") != 0) {
        gwi_reader_error(r, GW_EUNSUP, 0, 0,
                         "'omega' is not the frequency dimension (datasets indexed by period or "
                         "wavenumber are not supported)");
        st = GW_EUNSUP;
        goto done;
    }
    int kr = dim_index(nc, &am, "radiating_dof"), ki = dim_index(nc, &am, "influenced_dof");
    if (kr < 0 || ki < 0 || dim_index(nc, &am, "omega") < 0 || am.ndims != 3) {
        gwi_reader_error(r, GW_EPARSE, 0, 0,
                         "added_mass: expected dimensions (omega, radiating_dof, influenced_dof)");
        st = GW_EPARSE;
        goto done;
    }
    size_t nrd = am.len[kr], nid = am.len[ki];
    if (nrd > CAPY_MAX_DOFS || nid > CAPY_MAX_DOFS) {
        gwi_reader_error(r, GW_EUNSUP, 0, 0, "more than %d DOFs", CAPY_MAX_DOFS);
        st = GW_EUNSUP;
        goto done;
    }
    if ((st = dof_names(r, nc, "radiating_dof", nrd, rdof, rbody, &nb)) != GW_OK) goto done;
    if ((st = dof_names(r, nc, "influenced_dof", nid, idof, ibody, &nbi)) != GW_OK) goto done;
    size_t jr = nrd, ii = nid;
    for (size_t k = 0; k < nrd; ++k)
        if (rbody[k] == p->body && rdof[k] == p->dof_j) { jr = k; break; }
    for (size_t k = 0; k < nid; ++k)
        if (ibody[k] == p->body && idof[k] == p->dof_i) { ii = k; break; }
    res.src.n_bodies = nb;
    res.src.n_dofs = nb > 0 ? (int)(nrd / (size_t)nb) : 0;
    if (p->body >= nb || jr == nrd || ii == nid) {
        gwi_reader_error(r, GW_EINVAL, 0, 0,
                         "DOF pair (%d,%d) of body %d not in the file (%d bod%s, %zu radiating "
                         "DOFs)",
                         p->dof_i, p->dof_j, p->body, nb, nb == 1 ? "y" : "ies", nrd);
        st = GW_EINVAL;
        goto done;
    }
    double rho = NAN, g = NAN;
    if (scalar(nc, "rho", &rho) && scalar(nc, "g", &g)) {
        res.src.has_fluid = 1;
        res.src.rho = rho;
        res.src.g = g;
        if ((p->rho > 0 && p->rho != rho) || (p->g > 0 && p->g != g))
            gwi_reader_note(r, "Capytaine output is dimensional: rho = %g, g = %g of the file are "
                               "kept (the requested rho/g are not applied)",
                            rho, g);
    }
    /* excitation */
    int have_x = 0, xsum = 0;
    if (get_var(r, nc, "excitation_force", 0, &ex) == GW_OK) {
        have_x = 1;
    } else if (get_var(r, nc, "diffraction_force", 0, &df) == GW_OK &&
               get_var(r, nc, "Froude_Krylov_force", 0, &fk) == GW_OK) {
        have_x = 1;
        xsum = 1;
    }
    size_t hi = 0;
    const capy_var *xv = xsum ? &df : &ex;
    if (have_x) {
        if (dim_index(nc, xv, "complex") < 0 || dim_index(nc, xv, "wave_direction") < 0 ||
            dim_index(nc, xv, "influenced_dof") < 0 || dim_index(nc, xv, "omega") < 0 ||
            xv->ndims != 4) {
            gwi_reader_error(r, GW_EUNSUP, 0, 0,
                             "excitation: expected dimensions (omega, wave_direction, "
                             "influenced_dof, complex)");
            st = GW_EUNSUP;
            goto done;
        }
        if ((st = get_var(r, nc, "wave_direction", 1, &wd)) != GW_OK) goto done;
        double heads[GWI_MAX_HEADINGS];
        size_t nh = wd.total < GWI_MAX_HEADINGS ? wd.total : GWI_MAX_HEADINGS;
        for (size_t k = 0; k < nh; ++k) {
            heads[k] = wd.v[k] * 180.0 / M_PI;
            gwi_result_add_heading(&res, wd.v[k]);
        }
        res.src.n_headings = wd.total;
        if ((st = gwi_pick_heading(r, heads, nh, "wave_direction", &hi)) != GW_OK) goto done;
        res.src.has_heading = 1;
        res.src.heading = wd.v[hi];
    } else {
        gwi_reader_note(r, "no excitation_force: no excitation");
    }
    /* restoring */
    if (get_var(r, nc, "hydrostatic_stiffness", 0, &hs) == GW_OK) {
        static const char *const hn[2] = {"influenced_dof", "radiating_dof"};
        size_t idx[2] = {ii, jr};
        double c;
        if (at(nc, &hs, 2, hn, idx, &c) && isfinite(c)) {
            res.has_c = 1;
            res.c = c;
        }
    }
    static const char *const an[3] = {"omega", "radiating_dof", "influenced_dof"};
    static const char *const xn[4] = {"omega", "wave_direction", "influenced_dof", "complex"};
    for (size_t f = 0; f < om.total; ++f) {
        double w = om.v[f], a, b;
        size_t idx[3] = {f, jr, ii};
        if (!at(nc, &am, 3, an, idx, &a) || !at(nc, &bd, 3, an, idx, &b)) {
            gwi_reader_error(r, GW_EPARSE, 0, 0, "radiation_damping: shape differs from added_mass");
            st = GW_EPARSE;
            goto done;
        }
        if (isnan(w) || w < 0) {
            gwi_reader_error(r, GW_EPARSE, 0, 0, "omega[%zu] = %g: expected >= 0", f, w);
            st = GW_EPARSE;
            goto done;
        }
        if (w == 0.0) continue;
        if (isinf(w)) {
            if (isfinite(a)) res.has_ainf = 1, res.ainf = a;
            continue;
        }
        if (!isfinite(a) || !isfinite(b)) {
            gwi_reader_error(r, GW_EPARSE, 0, 0,
                             "omega = %g rad/s: added mass or damping missing (fill value)", w);
            st = GW_EPARSE;
            goto done;
        }
        gwi_row *row = gwi_result_add(&res);
        if (!row) {
            st = GW_ENOMEM;
            goto done;
        }
        row->w = w;
        row->a = a;
        row->b = b;
        row->line = f + 1;
        row->flags = GWI_ROW_AB;
        if (have_x) {
            double re, im, re2 = 0, im2 = 0;
            size_t i0[4] = {f, hi, ii, 0}, i1[4] = {f, hi, ii, 1};
            if (!at(nc, xv, 4, xn, i0, &re) || !at(nc, xv, 4, xn, i1, &im) ||
                (xsum && (!at(nc, &fk, 4, xn, i0, &re2) || !at(nc, &fk, 4, xn, i1, &im2)))) {
                gwi_reader_error(r, GW_EPARSE, 0, 0, "excitation: unexpected shape");
                st = GW_EPARSE;
                goto done;
            }
            row->xr = re + re2;
            row->xi = -(im + im2); /* e^{-iwt} -> e^{+iwt} */
            row->flags |= GWI_ROW_X;
        }
    }
    st = gwi_result_finish(r, &res, "excitation_force", out);
done:
    gwi_result_free(&res);
    free(om.v);
    free(am.v);
    free(bd.v);
    free(ex.v);
    free(fk.v);
    free(df.v);
    free(hs.v);
    free(wd.v);
    if (nc >= 0) nc_close(nc);
    free(copy);
    return st;
}

#else /* !GW_HAVE_NETCDF */

gw_status gwi_read_capytaine(gwi_reader *r, const char *buf, size_t len, gw_hydro **out)
{
    (void)buf;
    (void)len;
    (void)out;
    gwi_reader_error(r, GW_EUNSUP, 0, 0,
                     "NetCDF (Capytaine) file: this gyrowec was built without libnetcdf "
                     "(install libnetcdf-dev and rebuild)");
    return GW_EUNSUP;
}

#endif
