/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * WEC-Sim BEMIO .h5 reader (through libhdf5), the file WEC-Sim's
 * writeBEMIOH5 writes. Layout (C / row-major view of the MATLAB arrays):
 *   /simulation_parameters/w          [rad/s], n values
 *   /simulation_parameters/wave_dir   [deg], nh values
 *   /simulation_parameters/rho, g     scalars
 *   /simulation_parameters/water_depth  [m] or the string "infinite"
 *   /body<k>/properties/dof, dof_start  (default 6 and 6(k-1)+1)
 *   /body<k>/hydro_coeffs/added_mass/all        (m, Ntot, n): A / rho
 *   /body<k>/hydro_coeffs/added_mass/inf_freq   (m, Ntot): A_inf / rho
 *   /body<k>/hydro_coeffs/radiation_damping/all (m, Ntot, n): B / (rho w)
 *   /body<k>/hydro_coeffs/excitation/re, im     (m, nh, n): X / (rho g)
 *   /body<k>/hydro_coeffs/linear_restoring_stiffness (6, 6): C / (rho g)
 * m = DOFs of body k (6, more with generalised body modes: only the first
 * six are kept), Ntot = all DOFs. BEMIO keeps WAMIT's e^{+iwt} convention
 * (its readers convert NEMOH, AQWA and Capytaine), so values are only
 * dimensionalised here. HDF5's own error printing is switched off while a
 * file is read (and restored after).
 */
#include "readers.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#if defined(GW_HAVE_HDF5)
#include <hdf5.h>

#define BEMIO_MAX_BODIES 1000
#define BEMIO_MAX_VALUES ((size_t)1 << 25) /* per dataset, as gw_bem's arrays */

typedef struct bemio {
    gwi_reader *r;
    gwi_acc *a;
    hid_t f;
    double *w, *dir;
    size_t n, nh, ntot;
    int nb;
    double rho, g;
    int *gmode; /* global DOF index -> 0-based mode, -1 for generalised modes */
    int transposed;  /* NEMOH through BEMIO: A, B rows are the motion, columns the force */
    int dimensional; /* 1: values are SI as stored; 0: normalised (A/rho, B/(rho w), X and C/(rho g)) */
} bemio;

/* A dataset gw_bem_write_h5 filled with zeros for data the source lacked. */
static int placeholder(bemio *b, const char *path)
{
    return H5Aexists_by_name(b->f, path, "gyrowec_placeholder", H5P_DEFAULT) > 0;
}

static double prop(bemio *b, int k, const char *name, double dflt);
static double h5_value(bemio *b, const char *path, size_t i);

/* Does every component of path exist? */
static int h5_exists(hid_t f, const char *path)
{
    char buf[256];
    size_t l = strlen(path);
    if (l >= sizeof buf) return 0;
    memcpy(buf, path, l + 1);
    for (size_t k = 1; k <= l; ++k) {
        if (buf[k] != '/' && buf[k] != '\0') continue;
        char c = buf[k];
        buf[k] = '\0';
        htri_t e = H5Lexists(f, buf, H5P_DEFAULT);
        buf[k] = c;
        if (e <= 0) return 0;
    }
    return 1;
}

/* Read a numeric dataset into a new array; dims (rank <= 4) reported. GW_EINVAL
   (silent) when optional and absent. */
static gw_status h5_read(bemio *b, const char *path, int required, double **v, size_t *total,
                         hsize_t dims[4], int *rank)
{
    gw_status st = GW_OK;
    hid_t d = -1, sp = -1, ty = -1;
    *v = NULL;
    if (!h5_exists(b->f, path)) {
        if (required) gwi_reader_error(b->r, GW_EPARSE, 0, 0, "no dataset %s: not a BEMIO file", path);
        return required ? GW_EPARSE : GW_EINVAL;
    }
    d = H5Dopen2(b->f, path, H5P_DEFAULT);
    sp = d >= 0 ? H5Dget_space(d) : -1;
    ty = d >= 0 ? H5Dget_type(d) : -1;
    int rk = sp >= 0 ? H5Sget_simple_extent_ndims(sp) : -1;
    if (d < 0 || sp < 0 || ty < 0 || rk < 0 || rk > 4)
        GWI_FAIL(b->r, st, GW_EPARSE, 0, 0, "%s: cannot read its shape", path);
    H5T_class_t cl = H5Tget_class(ty);
    if (cl != H5T_FLOAT && cl != H5T_INTEGER) {
        st = GW_EUNSUP; /* e.g. the string "infinite": the caller decides */
        goto done;
    }
    hsize_t dd[4] = {1, 1, 1, 1};
    H5Sget_simple_extent_dims(sp, dd, NULL);
    size_t tot = 1;
    for (int k = 0; k < rk; ++k) {
        if (dd[k] == 0 || tot > BEMIO_MAX_VALUES / dd[k])
            GWI_FAIL(b->r, st, GW_EPARSE, 0, 0, "%s: empty or too large", path);
        tot *= (size_t)dd[k];
        if (dims) dims[k] = dd[k];
    }
    *v = malloc(tot * sizeof **v);
    if (!*v) GWI_CHECK(st, GW_ENOMEM);
    if (H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, *v) < 0) {
        free(*v);
        *v = NULL;
        GWI_FAIL(b->r, st, GW_EPARSE, 0, 0, "%s: cannot read its values", path);
    }
    for (size_t k = 0; k < tot; ++k)
        if (!isfinite((*v)[k])) {
            free(*v);
            *v = NULL;
            GWI_FAIL(b->r, st, GW_EPARSE, 0, 0, "%s: value %zu is not finite", path, k);
        }
    *total = tot;
    if (rank) *rank = rk;
done:
    if (ty >= 0) H5Tclose(ty);
    if (sp >= 0) H5Sclose(sp);
    if (d >= 0) H5Dclose(d);
    return st;
}

static gw_status h5_scalar(bemio *b, const char *path, double *out)
{
    double *v = NULL;
    size_t n = 0;
    gw_status st = h5_read(b, path, 1, &v, &n, NULL, NULL);
    if (st == GW_OK && n != 1) {
        gwi_reader_error(b->r, GW_EPARSE, 0, 0, "%s: expected one value, found %zu", path, n);
        st = GW_EPARSE;
    }
    if (st == GW_OK) *out = v[0];
    free(v);
    return st;
}

/* The text of a string dataset (fixed length or variable length, scalar or
   one element) or, with attr, of that attribute of the object at path.
   1 = read into out (NUL-terminated, truncated to cap). */
static int h5_text(hid_t f, const char *path, const char *attr, char *out, size_t cap)
{
    int ok = 0;
    hid_t o = -1, ty = -1, sp = -1, mt = -1;
    out[0] = '\0';
    if (cap < 2 || !h5_exists(f, path)) return 0;
    if (attr) {
        if (H5Aexists_by_name(f, path, attr, H5P_DEFAULT) <= 0) return 0;
        o = H5Aopen_by_name(f, path, attr, H5P_DEFAULT, H5P_DEFAULT);
        ty = o >= 0 ? H5Aget_type(o) : -1;
        sp = o >= 0 ? H5Aget_space(o) : -1;
    } else {
        hid_t ob = H5Oopen(f, path, H5P_DEFAULT);
        int isd = ob >= 0 && H5Iget_type(ob) == H5I_DATASET;
        if (ob >= 0) H5Oclose(ob);
        if (!isd) return 0;
        o = H5Dopen2(f, path, H5P_DEFAULT);
        ty = o >= 0 ? H5Dget_type(o) : -1;
        sp = o >= 0 ? H5Dget_space(o) : -1;
    }
    if (o < 0 || ty < 0 || sp < 0 || H5Tget_class(ty) != H5T_STRING ||
        H5Sget_simple_extent_npoints(sp) != 1)
        goto done;
    mt = H5Tcopy(H5T_C_S1);
    if (mt < 0) goto done;
    if (H5Tis_variable_str(ty) > 0) {
        char *v = NULL;
        if (H5Tset_size(mt, H5T_VARIABLE) < 0) goto done;
        herr_t e = attr ? H5Aread(o, mt, &v) : H5Dread(o, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, &v);
        if (e >= 0 && v) {
            size_t l = strlen(v);
            if (l >= cap) l = cap - 1;
            memcpy(out, v, l);
            out[l] = '\0';
            ok = 1;
        }
        if (e >= 0) H5Dvlen_reclaim(mt, sp, H5P_DEFAULT, &v);
    } else {
        size_t sz = H5Tget_size(ty);
        char *v = sz > 0 && sz < 65536 ? calloc(sz + 1, 1) : NULL;
        if (!v || H5Tset_size(mt, sz + 1) < 0) {
            free(v);
            goto done;
        }
        herr_t e = attr ? H5Aread(o, mt, v) : H5Dread(o, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
        if (e >= 0) {
            v[sz] = '\0';
            size_t l = strlen(v);
            if (l >= cap) l = cap - 1;
            memcpy(out, v, l);
            out[l] = '\0';
            ok = 1;
        }
        free(v);
    }
done:
    if (mt >= 0) H5Tclose(mt);
    if (sp >= 0) H5Sclose(sp);
    if (ty >= 0) H5Tclose(ty);
    if (o >= 0) (attr ? H5Aclose(o) : H5Dclose(o));
    return ok;
}

/* Who wrote the file, from what: /bem_data/code (the BEM solver), the
   Python bemio's /bemio_information/version, gyrowec's root attributes;
   MATLAB's writeBEMIOH5 states no version (its layout is recognised). NEMOH
   data went through BEMIO's readNEMOH, which stores A and B as (motion,
   force): read transposed. */
static void bemio_origin(bemio *b)
{
    char t[256];
    gwi_acc *a = b->a;
    if (h5_text(b->f, "/bem_data/code", NULL, t, sizeof t)) {
        gwi_acc_text(a->solver, sizeof a->solver, t);
        if (strncmp(a->solver, "NEMOH", 5) == 0 || strncmp(a->solver, "Nemoh", 5) == 0 ||
            strncmp(a->solver, "nemoh", 5) == 0) {
            b->transposed = 1;
            gwi_reader_note(b->r, "/bem_data/code = %s: BEMIO's NEMOH reader stores added mass "
                                  "and damping as (motion, force); read transposed to (force, "
                                  "motion)",
                            a->solver);
        }
    }
    if (h5_text(b->f, "/", "writer", t, sizeof t)) {
        gwi_acc_text(a->writer, sizeof a->writer, t);
        if (h5_text(b->f, "/", "writer_version", t, sizeof t))
            gwi_acc_text(a->version, sizeof a->version, t);
    } else if (h5_exists(b->f, "/bemio_information/version")) {
        gwi_acc_text(a->writer, sizeof a->writer, "bemio (Python)");
        if (h5_text(b->f, "/bemio_information/version", NULL, t, sizeof t))
            gwi_acc_text(a->version, sizeof a->version, t);
        else {
            double v = h5_value(b, "/bemio_information/version", 0);
            snprintf(t, sizeof t, "%g", v);
            gwi_acc_text(a->version, sizeof a->version, t);
        }
    } else if (h5_exists(b->f, "/simulation_parameters/scaled") &&
               h5_exists(b->f, "/body1/properties/dof_start")) {
        gwi_acc_text(a->writer, sizeof a->writer, "WEC-Sim BEMIO (writeBEMIOH5)");
    }
    for (int k = 1; k <= b->nb; ++k) {
        char path[96];
        snprintf(path, sizeof path, "/body%d/properties/name", k);
        if (h5_text(b->f, path, NULL, t, sizeof t) && t[0])
            if (gwi_acc_body_name(a, (size_t)k - 1, t) != GW_OK) break;
    }
}

/* Simulation parameters: frequencies, headings, rho, g, depth. */
static gw_status bemio_parameters(bemio *b)
{
    gw_status st = GW_OK;
    double depth = NAN;
    GWI_CHECK(st, h5_read(b, "/simulation_parameters/w", 1, &b->w, &b->n, NULL, NULL));
    st = h5_read(b, "/simulation_parameters/wave_dir", 0, &b->dir, &b->nh, NULL, NULL);
    if (st == GW_EINVAL) b->nh = 0, st = GW_OK;
    if (st == GW_OK && b->nh > 0 && placeholder(b, "/simulation_parameters/wave_dir")) b->nh = 0;
    GWI_CHECK(st, st);
    GWI_CHECK(st, h5_scalar(b, "/simulation_parameters/rho", &b->rho));
    GWI_CHECK(st, h5_scalar(b, "/simulation_parameters/g", &b->g));
    if (!(b->rho > 0.0) || !(b->g > 0.0))
        GWI_FAIL(b->r, st, GW_EPARSE, 0, 0, "rho = %g, g = %g: expected > 0", b->rho, b->g);
    if (h5_exists(b->f, "/simulation_parameters/water_depth")) {
        st = h5_scalar(b, "/simulation_parameters/water_depth", &depth);
        if (st == GW_EUNSUP) { /* a string: "infinite" (WEC-Sim), else not stated */
            char t[64];
            st = GW_OK;
            if (h5_text(b->f, "/simulation_parameters/water_depth", NULL, t, sizeof t) &&
                (t[0] | 0x20) == 'i' && (t[1] | 0x20) == 'n' && (t[2] | 0x20) == 'f') {
                depth = INFINITY;
            } else {
                depth = NAN;
                gwi_reader_note(b->r, "/simulation_parameters/water_depth = '%s': depth not stated", t);
            }
        }
        GWI_CHECK(st, st);
    }
    gwi_acc_fluid(b->a, b->rho, b->g);
    b->a->depth = depth;
done:
    return st;
}


/* A scalar flag of any HDF5 class a writer uses for it: float, integer, h5py's
   bool (an enum of int8) or a string ("True"/"False", "1"/"0"). 1 = read. */
static int h5_flag(hid_t f, const char *path, int *flag)
{
    int ok = 0;
    if (!h5_exists(f, path)) return 0;
    hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
    hid_t sp = d >= 0 ? H5Dget_space(d) : -1;
    hid_t ty = d >= 0 ? H5Dget_type(d) : -1;
    if (d < 0 || sp < 0 || ty < 0 || H5Sget_simple_extent_npoints(sp) != 1) goto done;
    H5T_class_t cl = H5Tget_class(ty);
    if (cl == H5T_FLOAT || cl == H5T_INTEGER) {
        double v = 0.0;
        if (H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &v) >= 0 && isfinite(v)) {
            *flag = v != 0.0;
            ok = 1;
        }
    } else if (cl == H5T_ENUM) {
        /* read the raw enum value through its own (native) type */
        hid_t nt = H5Tget_native_type(ty, H5T_DIR_ASCEND);
        size_t sz = nt >= 0 ? H5Tget_size(nt) : 0;
        unsigned char raw[16] = {0};
        if (sz > 0 && sz <= sizeof raw && H5Dread(d, nt, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw) >= 0) {
            int any = 0;
            for (size_t k = 0; k < sz; ++k) any |= raw[k] != 0;
            *flag = any;
            ok = 1;
        }
        if (nt >= 0) H5Tclose(nt);
    } else if (cl == H5T_STRING && !H5Tis_variable_str(ty)) {
        char s[64] = {0};
        size_t sz = H5Tget_size(ty);
        hid_t mt = H5Tcopy(H5T_C_S1);
        if (sz > 0 && sz < sizeof s && mt >= 0 && H5Tset_size(mt, sz) >= 0 &&
            H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, s) >= 0) {
            char c = (char)(s[0] | 0x20);
            if (c == 't' || c == '1' || c == 'y') *flag = 1, ok = 1;
            else if (c == 'f' || c == '0' || c == 'n') *flag = 0, ok = 1;
        }
        if (mt >= 0) H5Tclose(mt);
    }
done:
    if (ty >= 0) H5Tclose(ty);
    if (sp >= 0) H5Sclose(sp);
    if (d >= 0) H5Dclose(d);
    return ok;
}

/* One value v[i] of a dataset read whole (0 when absent or unreadable). */
static double h5_value(bemio *b, const char *path, size_t i)
{
    double *v = NULL, out = 0.0;
    size_t n = 0;
    int save = b->r->max_messages;
    b->r->max_messages = -1; /* silent: this is evidence, not data */
    int errs = b->r->errors;
    if (h5_exists(b->f, path) && h5_read(b, path, 0, &v, &n, NULL, NULL) == GW_OK && i < n)
        out = v[i];
    b->r->errors = errs;
    b->r->max_messages = save;
    free(v);
    return out;
}

/* Are the coefficients normalised (WEC-Sim's writeBEMIOH5: scaled = 0) or
   dimensional SI (the Python bemio with scaling on, scaled = 1, or v1.0-era
   files without the flag)? The flag decides when present; without it the
   order of magnitude does, from body 1's heave (DOF 3):
     A33 / disp_vol    about 0.1..3 normalised, rho times that dimensional;
     A33 / C33^(3/2)   about 0.3 normalised, 0.3 / (sqrt(rho) g^(3/2)) dimensional;
     C33 / disp_vol^(2/3)  about 1 normalised, rho g times that dimensional;
   each split at the geometric mean of the two expectations. The decision
   and its basis are logged. */
static void bemio_scaling(bemio *b)
{
    int flag = 0, have = h5_flag(b->f, "/simulation_parameters/scaled", &flag);
    double V = h5_value(b, "/body1/properties/disp_vol", 0);
    double dof = prop(b, 1, "dof", 6.0), start = prop(b, 1, "dof_start", 1.0);
    size_t ntot = b->ntot, n = b->n;
    double a33 = 0.0;
    if (dof >= 3 && start >= 1 && start - 1 + 2 < (double)ntot) {
        double *A = NULL;
        size_t na = 0;
        hsize_t da[4] = {0, 0, 0, 0};
        int ra = 0, save = b->r->max_messages, errs = b->r->errors;
        b->r->max_messages = -1;
        if (h5_read(b, "/body1/hydro_coeffs/added_mass/all", 0, &A, &na, da, &ra) == GW_OK &&
            ra == 3 && da[1] == ntot && da[2] == n && da[0] >= 3) {
            size_t J = (size_t)start - 1 + 2;
            for (size_t f = 0; f < n; ++f) {
                double v = fabs(A[(2 * ntot + J) * n + f]);
                if (v > a33) a33 = v;
            }
        }
        b->r->errors = errs;
        b->r->max_messages = save;
        free(A);
    }
    double c33 = 0.0;
    {
        double *C = NULL;
        size_t nc = 0;
        hsize_t dc[4] = {0, 0, 0, 0};
        int rc = 0, save = b->r->max_messages, errs = b->r->errors;
        b->r->max_messages = -1;
        if (h5_read(b, "/body1/hydro_coeffs/linear_restoring_stiffness", 0, &C, &nc, dc, &rc) ==
                GW_OK &&
            rc == 2 && dc[0] >= 3 && dc[1] >= 3)
            c33 = fabs(C[2 * dc[1] + 2]);
        b->r->errors = errs;
        b->r->max_messages = save;
        free(C);
    }
    double rho = b->rho, g = b->g;
    int mag = -1; /* -1 no evidence, 0 normalised, 1 dimensional */
    char why[200] = "";
    if (V > 0 && a33 > 0) {
        double r = a33 / V;
        mag = r > sqrt(rho);
        snprintf(why, sizeof why, "A33 / disp_vol = %.4g (normalised about 1, dimensional about %g)",
                 r, rho);
        b->a->scaling = mag ? "dimensional by A33 / disp_vol" : "normalised by A33 / disp_vol";
    } else if (a33 > 0 && c33 > 0) {
        double q = a33 / pow(c33, 1.5), split = 0.3 / (pow(rho, 0.25) * pow(g, 0.75));
        mag = q < split;
        snprintf(why, sizeof why,
                 "A33 / C33^1.5 = %.4g (normalised about 0.3, dimensional about %.3g)", q,
                 0.3 / (sqrt(rho) * pow(g, 1.5)));
        b->a->scaling = mag ? "dimensional by A33 / C33^1.5" : "normalised by A33 / C33^1.5";
    } else if (V > 0 && c33 > 0) {
        double r = c33 / pow(V, 2.0 / 3.0);
        mag = r > sqrt(rho * g);
        snprintf(why, sizeof why,
                 "C33 / disp_vol^(2/3) = %.4g (normalised about 1, dimensional about %g)", r,
                 rho * g);
        b->a->scaling = mag ? "dimensional by C33 / disp_vol^(2/3)" : "normalised by C33 / disp_vol^(2/3)";
    }
    if (have) {
        b->dimensional = flag;
        b->a->scaling = flag ? "/simulation_parameters/scaled = 1" : "/simulation_parameters/scaled = 0";
        gwi_reader_note(b->r, "/simulation_parameters/scaled = %d: the coefficients are %s", flag,
                        flag ? "dimensional SI (read as they are)"
                             : "normalised (multiplied by rho, rho*omega, rho*g)");
        if (mag >= 0 && mag != flag)
            gwi_reader_note(b->r, "warning: the flag says %s but %s: the flag is followed",
                            flag ? "dimensional" : "normalised", why);
    } else if (mag >= 0) {
        b->dimensional = mag;
        gwi_reader_note(b->r, "no /simulation_parameters/scaled: the coefficients are taken as %s "
                              "from their order of magnitude, %s",
                        mag ? "dimensional SI (read as they are)"
                            : "normalised (multiplied by rho, rho*omega, rho*g)",
                        why);
    } else {
        b->dimensional = 0;
        b->a->scaling = "normalised (no flag, no evidence: WEC-Sim's convention)";
        gwi_reader_note(b->r, "no /simulation_parameters/scaled and no heave added mass, restoring "
                              "or displaced volume to judge by: the coefficients are taken as "
                              "normalised (WEC-Sim's convention) and multiplied by rho, rho*omega, "
                              "rho*g");
    }
    b->a->rescaled = !b->dimensional;
    const gw_hydro_load_params *p = b->r->params;
    if ((p->rho > 0 && p->rho != b->rho) || (p->g > 0 && p->g != b->g))
        gwi_reader_note(b->r, "BEMIO states rho = %g, g = %g: those are used (the requested rho/g "
                              "are not applied)",
                        b->rho, b->g);
}

static double prop(bemio *b, int k, const char *name, double dflt)
{
    char path[96];
    double v = dflt;
    snprintf(path, sizeof path, "/body%d/properties/%s", k, name);
    if (h5_exists(b->f, path) && h5_scalar(b, path, &v) != GW_OK) v = dflt;
    return v;
}

/* Bodies and the global DOF -> mode map. */
static gw_status bemio_bodies(bemio *b)
{
    char path[64];
    int nb = 0;
    size_t ntot = 0;
    for (;;) {
        snprintf(path, sizeof path, "/body%d", nb + 1);
        if (nb >= BEMIO_MAX_BODIES || !h5_exists(b->f, path)) break;
        double dof = prop(b, nb + 1, "dof", 6.0);
        if (!(dof >= 1.0 && dof <= 1000.0)) {
            return gwi_fail(b->r, GW_EPARSE, 0, 0, "/body%d/properties/dof = %g", nb + 1, dof);
        }
        ntot += (size_t)dof;
        ++nb;
    }
    if (nb == 0) {
        return gwi_fail(b->r, GW_EPARSE, 0, 0, "no /body1 group: not a BEMIO file");
    }
    b->nb = nb;
    b->ntot = ntot;
    b->gmode = malloc(ntot * sizeof *b->gmode);
    if (!b->gmode) return GW_ENOMEM;
    for (size_t j = 0; j < ntot; ++j) b->gmode[j] = -1;
    for (int k = 1; k <= nb; ++k) {
        double dof = prop(b, k, "dof", 6.0), start = prop(b, k, "dof_start", 6.0 * (k - 1) + 1);
        for (int d = 0; d < 6 && d < (int)dof; ++d) {
            double g0 = start - 1 + d;
            if (g0 >= 0 && g0 < (double)ntot) b->gmode[(size_t)g0] = 6 * (k - 1) + d;
        }
        if (dof > 6) gwi_reader_note(b->r, "body%d: %g DOFs: the generalised modes beyond the six "
                                           "rigid-body DOFs are not read", k, dof);
    }
    return GW_OK;
}

static int shape_ok(bemio *b, const char *what, int k, int rank, const hsize_t *d, int want_rank,
                    size_t d0, size_t d1, size_t d2)
{
    size_t want[3] = {d0, d1, d2};
    int ok = rank == want_rank;
    for (int q = 0; ok && q < want_rank; ++q) ok = d[q] == want[q];
    if (!ok)
        gwi_reader_error(b->r, GW_EPARSE, 0, 0,
                         "/body%d/hydro_coeffs/%s: dimensions do not match (%zu DOFs of the body, "
                         "%zu in all, %zu frequencies, %zu headings)",
                         k, what, d0, b->ntot, b->n, b->nh);
    return ok;
}

/* added_mass/all, radiation_damping/all, added_mass/inf_freq of body k. */
static gw_status bemio_radiation(bemio *b, int k, size_t m, size_t start)
{
    char pa[128], pb[128], pi[128];
    double *A = NULL, *B = NULL, *Ai = NULL;
    size_t na, nbv, ni;
    hsize_t da[4], db[4], di[4];
    int ra, rb, ri;
    gw_status st = GW_OK;
    snprintf(pa, sizeof pa, "/body%d/hydro_coeffs/added_mass/all", k);
    snprintf(pb, sizeof pb, "/body%d/hydro_coeffs/radiation_damping/all", k);
    snprintf(pi, sizeof pi, "/body%d/hydro_coeffs/added_mass/inf_freq", k);
    double sa = b->dimensional ? 1.0 : b->rho;
    GWI_CHECK(st, h5_read(b, pa, 1, &A, &na, da, &ra));
    GWI_CHECK(st, h5_read(b, pb, 1, &B, &nbv, db, &rb));
    if (!shape_ok(b, "added_mass/all", k, ra, da, 3, m, b->ntot, b->n) ||
        !shape_ok(b, "radiation_damping/all", k, rb, db, 3, m, b->ntot, b->n))
        GWI_CHECK(st, GW_EPARSE);
    for (size_t i = 0; i < m && i < 6; ++i) {
        int I = b->gmode[start + i];
        for (size_t j = 0; j < b->ntot && I >= 0; ++j) {
            int J = b->gmode[j];
            for (size_t f = 0; f < b->n && J >= 0; ++f) {
                size_t o = (i * b->ntot + j) * b->n + f;
                GWI_CHECK(st, gwi_acc_rad(b->a, 0, b->w[f], b->transposed ? J : I,
                                        b->transposed ? I : J, sa * A[o],
                                        sa * (b->dimensional ? 1.0 : b->w[f]) * B[o]));
            }
        }
    }
    st = placeholder(b, pi) ? GW_EINVAL : h5_read(b, pi, 0, &Ai, &ni, di, &ri);
    if (st == GW_EINVAL) {
        st = GW_OK;
        goto done;
    }
    GWI_CHECK(st, st);
    if (!shape_ok(b, "added_mass/inf_freq", k, ri, di, 2, m, b->ntot, 0)) GWI_CHECK(st, GW_EPARSE);
    for (size_t i = 0; i < m && i < 6; ++i)
        for (size_t j = 0; j < b->ntot; ++j)
            if (b->gmode[start + i] >= 0 && b->gmode[j] >= 0)
                GWI_CHECK(st, gwi_acc_ainf(b->a, 0, b->transposed ? b->gmode[j] : b->gmode[start + i],
                                         b->transposed ? b->gmode[start + i] : b->gmode[j],
                                         sa * Ai[i * b->ntot + j]));
done:
    free(A);
    free(B);
    free(Ai);
    return st;
}

/* excitation re/im and the restoring matrix of body k. */
static gw_status bemio_excitation(bemio *b, int k, size_t m, size_t start)
{
    char pr[128], pm[128], pc[128];
    double *re = NULL, *im = NULL, *C = NULL;
    size_t nr, ni, nc;
    hsize_t dr[4], dm[4], dc[4];
    int rr, ri, rc;
    gw_status st = GW_OK;
    snprintf(pr, sizeof pr, "/body%d/hydro_coeffs/excitation/re", k);
    snprintf(pm, sizeof pm, "/body%d/hydro_coeffs/excitation/im", k);
    snprintf(pc, sizeof pc, "/body%d/hydro_coeffs/linear_restoring_stiffness", k);
    double rg = b->dimensional ? 1.0 : b->rho * b->g;
    if (b->nh > 0 && h5_exists(b->f, pr) && h5_exists(b->f, pm) && !placeholder(b, pr)) {
        GWI_CHECK(st, h5_read(b, pr, 1, &re, &nr, dr, &rr));
        GWI_CHECK(st, h5_read(b, pm, 1, &im, &ni, dm, &ri));
        if (!shape_ok(b, "excitation/re", k, rr, dr, 3, m, b->nh, b->n) ||
            !shape_ok(b, "excitation/im", k, ri, dm, 3, m, b->nh, b->n))
            GWI_CHECK(st, GW_EPARSE);
        for (size_t h = 0; h < b->nh; ++h) {
            size_t hk;
            GWI_CHECK(st, gwi_acc_heading(b->a, b->dir[h], &hk));
            for (size_t i = 0; i < m && i < 6; ++i)
                for (size_t f = 0; f < b->n && b->gmode[start + i] >= 0; ++f) {
                    size_t o = (i * b->nh + h) * b->n + f;
                    GWI_CHECK(st, gwi_acc_exc(b->a, 0, b->w[f], hk, b->gmode[start + i],
                                            rg * re[o], rg * im[o]));
                }
        }
    }
    st = placeholder(b, pc) ? GW_EINVAL : h5_read(b, pc, 0, &C, &nc, dc, &rc);
    if (st == GW_EINVAL) {
        st = GW_OK;
        goto done;
    }
    GWI_CHECK(st, st);
    if (rc != 2 || dc[0] < 6 || dc[1] < 6)
        GWI_FAIL(b->r, st, GW_EPARSE, 0, 0, "%s: expected a 6x6 matrix", pc);
    for (size_t i = 0; i < 6; ++i)
        for (size_t j = 0; j < 6; ++j)
            GWI_CHECK(st, gwi_acc_rest(b->a, 0, 6 * (k - 1) + (int)i, 6 * (k - 1) + (int)j,
                                     rg * C[i * dc[1] + j]));
done:
    free(re);
    free(im);
    free(C);
    return st;
}

static gw_status bemio_read(bemio *b)
{
    gw_status st = GW_OK;
    GWI_CHECK(st, bemio_parameters(b));
    GWI_CHECK(st, bemio_bodies(b));
    bemio_scaling(b);
    bemio_origin(b);
    b->a->nbodies = b->nb;
    size_t start = 0;
    for (int k = 1; k <= b->nb; ++k) {
        /* whole numbers in range before the conversion (a float outside size_t is undefined) */
        const double dm = prop(b, k, "dof", 6.0), ds = prop(b, k, "dof_start", (double)start + 1.0);
        if (!(dm >= 0.0 && dm <= 1e6 && dm == floor(dm)) || !(ds >= 1.0 && ds <= 1e6 && ds == floor(ds)))
            GWI_FAIL(b->r, st, GW_EPARSE, 0, 0, "/body%d: dof %g, dof_start %g: not whole numbers in range",
                     k, dm, ds);
        size_t m = (size_t)dm;
        start = (size_t)(ds - 1.0);
        if (start + m > b->ntot)
            GWI_FAIL(b->r, st, GW_EPARSE, 0, 0, "/body%d: DOFs %zu..%zu beyond the %zu in all", k,
                     start + 1, start + m, b->ntot);
        GWI_CHECK(st, bemio_radiation(b, k, m, start));
        GWI_CHECK(st, bemio_excitation(b, k, m, start));
        start += m;
    }
done:
    return st;
}

gw_status gwi_read_bemio(gwi_reader *r, const char *buf, size_t len, gwi_acc *a)
{
    (void)buf;
    (void)len;
    H5E_auto2_t old_fn = NULL;
    void *old_data = NULL;
    H5Eget_auto2(H5E_DEFAULT, &old_fn, &old_data);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    bemio b;
    memset(&b, 0, sizeof b);
    b.r = r;
    b.a = a;
    a->format = "WEC-Sim BEMIO .h5";
    a->what_x = "excitation/re, im";
    gw_status st = GW_OK;
    b.f = H5Fopen(r->path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (b.f < 0) {
        gwi_reader_error(r, GW_EPARSE, 0, 0, "not a readable HDF5 file");
        st = GW_EPARSE;
    } else {
        if (!h5_exists(b.f, "/simulation_parameters") && h5_exists(b.f, "/body0")) {
            a->format = "bemio .h5 (pre-1.0 layout)";
            gwi_reader_error(r, GW_EUNSUP, 0, 0,
                             "a pre-1.0 bemio .h5 (groups /body0/hydro/..., the Python bemio's "
                             "layout before v1.0%s): not read; gyrowec reads the WEC-Sim BEMIO "
                             "layout (/simulation_parameters, /body1/hydro_coeffs/...): "
                             "re-export the BEM output with WEC-Sim's BEMIO (writeBEMIOH5)",
                             h5_exists(b.f, "/body0/hydro/am") ? ", /body0/hydro/am found" : "");
            st = GW_EUNSUP;
        } else {
            st = bemio_read(&b);
        }
        H5Fclose(b.f);
    }
    free(b.w);
    free(b.dir);
    free(b.gmode);
    H5Eset_auto2(H5E_DEFAULT, old_fn, old_data);
    return st;
}

#else /* !GW_HAVE_HDF5 */

gw_status gwi_read_bemio(gwi_reader *r, const char *buf, size_t len, gwi_acc *a)
{
    (void)buf;
    (void)len;
    (void)a;
    return gwi_fail(r, GW_EUNSUP, 0, 0,
                     "WEC-Sim BEMIO .h5 file: this gyrowec was built without libhdf5 (install "
                     "libhdf5-dev and rebuild)");
}

#endif
