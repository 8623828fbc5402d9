/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gw_bem_write_h5: any gw_bem as a WEC-Sim BEMIO .h5, the layout of WEC-Sim's
 * writeBEMIOH5 and every dataset its readBEMIOH5 reads without a `try`
 * (C / row-major view of the MATLAB arrays, m = 6 DOFs of the body, Ntot =
 * 6 Nb, n frequencies, nh headings):
 *   /simulation_parameters/scaled = 0 (values normalised, as WEC-Sim wants)
 *   /simulation_parameters/rho, g (1,1); w, T (n,1); wave_dir (nh,1) [deg];
 *     water_depth (1,1) [m] or the string "infinite" (or "unknown")
 *   /bem_data/code   the solver (gw_bem_get_solver) or the format
 *   /body<k>/properties/name, body_number, cg, cb (3,1), disp_vol, dof,
 *     dof_start, dof_end
 *   /body<k>/hydro_coeffs/added_mass/all (m,Ntot,n) = A/rho, inf_freq
 *     (m,Ntot) = A_inf/rho; radiation_damping/all (m,Ntot,n) = B/(rho w);
 *     excitation/re, im, mag, phase (m,nh,n) = X/(rho g);
 *     linear_restoring_stiffness (6,6) = C/(rho g)
 *   /body<k>/hydro_coeffs/radiation_damping/impulse_response_fun/K
 *     (m,Ntot,nt) = K(t)/rho, t (nt,1): K(t) = (2/pi) int B(w) cos(wt) dw,
 *     exact for B piecewise linear between the file's frequencies, 0..100 s.
 * cg, cb, disp_vol come from gw_bem_write_h5_bodies (a gw_bem holds no
 * geometry). What the gw_bem lacks (A_inf, restoring, excitation) and
 * geometry not given is
 * written as zeros, so WEC-Sim's reader finds every dataset; those datasets
 * carry the attribute gyrowec_placeholder, and gyrowec's reader skips them
 * (read(write(x)) == x). Root attributes: writer = "gyrowec",
 * writer_version, source_format. Without rho/g in the gw_bem, 1025 and
 * 9.81 are stated and used.
 */
#include <gyrowec/bem.h>
#include <gyrowec/version.h>
#include "common/error_private.h"
#include "common/gw_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


#if defined(GW_HAVE_HDF5)
#include <hdf5.h>

#define IRF_N 1001
#define IRF_T_END 100.0

typedef struct wr {
    hid_t f;
    int bad;
} wr;

static hid_t lcpl_new(void)
{
    hid_t l = H5Pcreate(H5P_LINK_CREATE);
    if (l >= 0) H5Pset_create_intermediate_group(l, 1);
    return l;
}

static void put_attr_text(hid_t obj, const char *name, const char *text, int *bad)
{
    hid_t ty = H5Tcopy(H5T_C_S1), sp = H5Screate(H5S_SCALAR), at = -1;
    if (ty < 0 || sp < 0 || H5Tset_size(ty, strlen(text) ? strlen(text) : 1) < 0) goto done;
    at = H5Acreate2(obj, name, ty, sp, H5P_DEFAULT, H5P_DEFAULT);
    if (at < 0 || H5Awrite(at, ty, strlen(text) ? text : " ") < 0) *bad = 1;
done:
    if (at >= 0) H5Aclose(at);
    else *bad = 1;
    if (sp >= 0) H5Sclose(sp);
    if (ty >= 0) H5Tclose(ty);
}

/* A double dataset with its description and units (as writeBEMIOH5). */
static void put(wr *w, const char *path, int rank, const hsize_t *dims, const double *v,
                const char *desc, const char *units, int placeholder)
{
    hid_t l = lcpl_new(), sp = H5Screate_simple(rank, dims, NULL), d = -1;
    if (l >= 0 && sp >= 0)
        d = H5Dcreate2(w->f, path, H5T_IEEE_F64LE, sp, l, H5P_DEFAULT, H5P_DEFAULT);
    if (d < 0 || H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0) w->bad = 1;
    if (d >= 0) {
        if (desc) put_attr_text(d, "description", desc, &w->bad);
        if (units) put_attr_text(d, "units", units, &w->bad);
        if (placeholder)
            put_attr_text(d, "gyrowec_placeholder",
                          "not in the source data: zeros, for WEC-Sim's reader", &w->bad);
        H5Dclose(d);
    }
    if (sp >= 0) H5Sclose(sp);
    if (l >= 0) H5Pclose(l);
}

static void put1(wr *w, const char *path, double v, const char *desc, const char *units)
{
    hsize_t d[2] = {1, 1};
    put(w, path, 2, d, &v, desc, units, 0);
}

/* A scalar fixed-length string dataset (writeBEMIOH5's writeH5Text). */
static void put_text(wr *w, const char *path, const char *text)
{
    hid_t l = lcpl_new(), ty = H5Tcopy(H5T_C_S1), sp = H5Screate(H5S_SCALAR), d = -1;
    size_t n = strlen(text) ? strlen(text) : 1;
    if (l >= 0 && ty >= 0 && sp >= 0 && H5Tset_size(ty, n) >= 0)
        d = H5Dcreate2(w->f, path, ty, sp, l, H5P_DEFAULT, H5P_DEFAULT);
    if (d < 0 || H5Dwrite(d, ty, H5S_ALL, H5S_ALL, H5P_DEFAULT, strlen(text) ? text : " ") < 0)
        w->bad = 1;
    if (d >= 0) H5Dclose(d);
    if (sp >= 0) H5Sclose(sp);
    if (ty >= 0) H5Tclose(ty);
    if (l >= 0) H5Pclose(l);
}

/* (2/pi) int_{w0}^{wn} B(w) cos(w t) dw, B linear between the nodes. */
static double irf(const double *w, const double *B, size_t n, size_t stride, double t)
{
    double s = 0.0;
    for (size_t k = 0; k + 1 < n; ++k) {
        double w0 = w[k], w1 = w[k + 1], b0 = B[k * stride], b1 = B[(k + 1) * stride];
        if (t == 0.0) {
            s += 0.5 * (b0 + b1) * (w1 - w0);
        } else {
            double sl = (b1 - b0) / (w1 - w0);
            s += (b1 * sin(w1 * t) - b0 * sin(w0 * t)) / t +
                 sl * (cos(w1 * t) - cos(w0 * t)) / (t * t);
        }
    }
    return 2.0 / GWI_M_PI * s;
}

typedef struct all {
    size_t nb, nm, n, nh;
    double rho, g, depth;
    double *w, *A, *B, *ainf, *C, *xr, *xi, *heads; /* gw_bem_create's layout */
    int has_ainf, has_x;
    unsigned char *has_c;
} all;

static void all_free(all *a)
{
    free(a->w);
    free(a->A);
    free(a->B);
    free(a->ainf);
    free(a->C);
    free(a->xr);
    free(a->xi);
    free(a->heads);
    free(a->has_c);
}

/* Every array of b through the public getters. */
static gw_status gather(const gw_bem *b, all *a)
{
    a->nb = gw_bem_bodies(b);
    a->nm = 6 * a->nb;
    a->n = gw_bem_frequencies(b);
    a->nh = gw_bem_headings(b);
    size_t nm = a->nm, n = a->n, nh = a->nh, nn = a->n * a->nm * a->nm;
    a->rho = GWI_RHO_DEFAULT, a->g = GWI_G_DEFAULT, a->depth = NAN;
    if (gw_bem_get_fluid(b, &a->rho, &a->g, &a->depth) != GW_OK) a->rho = GWI_RHO_DEFAULT, a->g = GWI_G_DEFAULT;
    a->w = malloc(n * sizeof *a->w);
    a->A = malloc(nn * sizeof *a->A);
    a->B = malloc(nn * sizeof *a->B);
    a->ainf = calloc(nm * nm, sizeof *a->ainf);
    a->C = calloc(36 * a->nb, sizeof *a->C);
    a->xr = calloc((nh ? nh : 1) * n * nm, sizeof *a->xr);
    a->xi = calloc((nh ? nh : 1) * n * nm, sizeof *a->xi);
    a->heads = calloc(nh ? nh : 1, sizeof *a->heads);
    a->has_c = calloc(a->nb, 1);
    double *blkA = malloc(36 * n * sizeof *blkA), *blkB = malloc(36 * n * sizeof *blkB);
    double *re = malloc(6 * n * sizeof *re), *im = malloc(6 * n * sizeof *im), m36[36];
    gw_status st = GW_OK;
    if (!a->w || !a->A || !a->B || !a->ainf || !a->C || !a->xr || !a->xi || !a->heads ||
        !a->has_c || !blkA || !blkB || !re || !im) {
        st = GW_ENOMEM;
        goto done;
    }
    gw_bem_get_omega(b, a->w);
    a->has_ainf = 1;
    for (size_t bi = 0; bi < a->nb; ++bi)
        for (size_t bj = 0; bj < a->nb; ++bj) {
            gw_bem_get_radiation(b, bi, bj, blkA, blkB);
            for (size_t f = 0; f < n; ++f)
                for (size_t k = 0; k < 36; ++k) {
                    size_t o = (f * nm + 6 * bi + k / 6) * nm + 6 * bj + k % 6;
                    a->A[o] = blkA[36 * f + k];
                    a->B[o] = blkB[36 * f + k];
                }
            if (gw_bem_get_ainf(b, bi, bj, m36) == GW_OK) {
                for (size_t k = 0; k < 36; ++k)
                    a->ainf[(6 * bi + k / 6) * nm + 6 * bj + k % 6] = m36[k];
            } else {
                a->has_ainf = 0;
            }
        }
    for (size_t bb = 0; bb < a->nb; ++bb)
        a->has_c[bb] = gw_bem_get_restoring(b, bb, a->C + 36 * bb) == GW_OK;
    a->has_x = nh > 0;
    for (size_t h = 0; h < nh; ++h) {
        gw_bem_get_heading(b, h, &a->heads[h]);
        for (size_t bb = 0; bb < a->nb; ++bb) {
            if (gw_bem_get_excitation(b, bb, h, re, im) != GW_OK) continue;
            for (size_t f = 0; f < n; ++f)
                for (size_t d = 0; d < 6; ++d) {
                    a->xr[(h * n + f) * nm + 6 * bb + d] = re[6 * f + d];
                    a->xi[(h * n + f) * nm + 6 * bb + d] = im[6 * f + d];
                }
        }
    }
done:
    free(blkA);
    free(blkB);
    free(re);
    free(im);
    return st;
}

static gw_status write_all(wr *w, const gw_bem *b, const all *a, const double *cg,
                           const double *cb, const double *vol)
{
    size_t nb = a->nb, nm = a->nm, n = a->n, nh = a->nh, nhw = nh ? nh : 1;
    double rho = a->rho, g = a->g, rg = rho * g;
    const char *fmt = "arrays", *solver = NULL, *name = NULL;
    gw_bem_get_format(b, &fmt);
    put_attr_text(w->f, "writer", "gyrowec", &w->bad);
    put_attr_text(w->f, "writer_version", GW_VERSION_STRING, &w->bad);
    put_attr_text(w->f, "source_format", fmt, &w->bad);
    put_text(w, "/bem_data/code", gw_bem_get_solver(b, &solver) == GW_OK ? solver : fmt);
    put1(w, "/simulation_parameters/scaled", 0.0, "", "");
    put1(w, "/simulation_parameters/g", g, "Gravitational acceleration", "m/s^2");
    put1(w, "/simulation_parameters/rho", rho, "Water density", "kg/m^3");
    if (isinf(a->depth)) put_text(w, "/simulation_parameters/water_depth", "infinite");
    else if (isnan(a->depth)) put_text(w, "/simulation_parameters/water_depth", "unknown");
    else put1(w, "/simulation_parameters/water_depth", a->depth, "Water depth", "m");
    size_t big = 6 * nm * (n > IRF_N ? n : IRF_N);
    if (6 * nhw * n > big) big = 6 * nhw * n;
    if (n > big) big = n;
    if (nhw > big) big = nhw;
    double *v = malloc(big * sizeof *v), *v2 = malloc(big * sizeof *v2);
    if (!v || !v2) {
        free(v);
        free(v2);
        return GW_ENOMEM;
    }
    hsize_t dn[2] = {n, 1}, dh[2] = {nhw, 1};
    put(w, "/simulation_parameters/w", 2, dn, a->w, "Wave frequencies", "rad/s", 0);
    for (size_t f = 0; f < n; ++f) v[f] = 2.0 * GWI_M_PI / a->w[f];
    put(w, "/simulation_parameters/T", 2, dn, v, "Wave periods", "s", 0);
    for (size_t h = 0; h < nhw; ++h) v[h] = nh ? a->heads[h] * 180.0 / GWI_M_PI : 0.0;
    put(w, "/simulation_parameters/wave_dir", 2, dh, v, "Wave direction", "deg", !nh);
    for (size_t k = 0; k < nb; ++k) {
        char p[160], def[32];
        int K = (int)k + 1;
        snprintf(def, sizeof def, "body%d", K);
        snprintf(p, sizeof p, "/body%d/properties/name", K);
        put_text(w, p, gw_bem_get_body_name(b, k, &name) == GW_OK ? name : def);
#define PROP(field, val, desc, units)                                                         \
    do {                                                                                      \
        snprintf(p, sizeof p, "/body%d/properties/" field, K);                                \
        put1(w, p, (val), desc, units);                                                       \
    } while (0)
        PROP("body_number", (double)K, "Number of rigid body from the BEM simulation", "");
        snprintf(p, sizeof p, "/body%d/properties/disp_vol", K);
        {
            double vk = vol ? vol[k] : 0.0;
            hsize_t d11[2] = {1, 1};
            put(w, p, 2, d11, &vk, vol ? "Displaced volume" : "Displaced volume (not given: 0)",
                "m^3", !vol);
        }
        PROP("dof", 6.0, "Degrees of freedom", "");
        PROP("dof_start", 6.0 * (double)k + 1.0, "Degrees of freedom", "");
        PROP("dof_end", 6.0 * (double)k + 6.0, "Degrees of freedom", "");
#undef PROP
        double z3[3] = {0, 0, 0};
        hsize_t d3[2] = {3, 1};
        snprintf(p, sizeof p, "/body%d/properties/cg", K);
        put(w, p, 2, d3, cg ? cg + 3 * k : z3,
            cg ? "Center of gravity" : "Center of gravity (not given: 0)", "m", !cg);
        snprintf(p, sizeof p, "/body%d/properties/cb", K);
        put(w, p, 2, d3, cb ? cb + 3 * k : z3,
            cb ? "Center of buoyancy" : "Center of buoyancy (not given: 0)", "m", !cb);
        /* restoring */
        for (size_t q = 0; q < 36; ++q) v[q] = a->C[36 * k + q] / rg;
        hsize_t d66[2] = {6, 6};
        snprintf(p, sizeof p, "/body%d/hydro_coeffs/linear_restoring_stiffness", K);
        put(w, p, 2, d66, v, "Hydrostatic stiffness matrix (normalized by rho*g)", "N/m",
            !a->has_c[k]);
        /* added mass, damping */
        hsize_t dr[3] = {6, nm, n}, di[2] = {6, nm};
        for (size_t i = 0; i < 6; ++i)
            for (size_t j = 0; j < nm; ++j) {
                v2[i * nm + j] = a->ainf[(6 * k + i) * nm + j] / rho;
                for (size_t f = 0; f < n; ++f) {
                    size_t src = (f * nm + 6 * k + i) * nm + j;
                    v[(i * nm + j) * n + f] = a->A[src] / rho;
                }
            }
        snprintf(p, sizeof p, "/body%d/hydro_coeffs/added_mass/all", K);
        put(w, p, 3, dr, v, "Added mass (normalized by rho)", "kg", 0);
        snprintf(p, sizeof p, "/body%d/hydro_coeffs/added_mass/inf_freq", K);
        put(w, p, 2, di, v2, "Infinite frequency added mass (normalized by rho)", "kg",
            !a->has_ainf);
        for (size_t i = 0; i < 6; ++i)
            for (size_t j = 0; j < nm; ++j)
                for (size_t f = 0; f < n; ++f)
                    v[(i * nm + j) * n + f] = a->B[(f * nm + 6 * k + i) * nm + j] / (rho * a->w[f]);
        snprintf(p, sizeof p, "/body%d/hydro_coeffs/radiation_damping/all", K);
        put(w, p, 3, dr, v, "Radiation damping (normalized by rho*w)", "N-s/m", 0);
        /* radiation IRF, K / rho */
        hsize_t dk[3] = {6, nm, IRF_N}, dt[2] = {IRF_N, 1};
        for (size_t i = 0; i < 6; ++i)
            for (size_t j = 0; j < nm; ++j)
                for (size_t q = 0; q < IRF_N; ++q) {
                    double t = IRF_T_END * (double)q / (IRF_N - 1);
                    v[(i * nm + j) * IRF_N + q] =
                        irf(a->w, a->B + (6 * k + i) * nm + j, n, nm * nm, t) / rho;
                }
        snprintf(p, sizeof p, "/body%d/hydro_coeffs/radiation_damping/impulse_response_fun/K", K);
        put(w, p, 3, dk, v, "Impulse response function (gyrowec: B piecewise linear)", "", 0);
        for (size_t q = 0; q < IRF_N; ++q) v[q] = IRF_T_END * (double)q / (IRF_N - 1);
        snprintf(p, sizeof p, "/body%d/hydro_coeffs/radiation_damping/impulse_response_fun/t", K);
        put(w, p, 2, dt, v, "Time vector for the impulse resonse function", "s", 0);
        snprintf(p, sizeof p, "/body%d/hydro_coeffs/radiation_damping/impulse_response_fun/w", K);
        put(w, p, 2, dn, a->w, "Frequencies the impulse response function was computed from",
            "rad/s", 0);
        /* excitation: re, im, then mag, phase */
        hsize_t dx[3] = {6, nhw, n};
        static const char *const part[4] = {"re", "im", "mag", "phase"};
        static const char *const desc[4] = {
            "Real component of excitation force (normalized by rho*g)",
            "Imaginary component of excitation force (normalized by rho*g)",
            "Magnitude of excitation force (normalized by rho*g)", "Phase angle of excitation force"};
        for (int c = 0; c < 4; ++c) {
            for (size_t i = 0; i < 6; ++i)
                for (size_t h = 0; h < nhw; ++h)
                    for (size_t f = 0; f < n; ++f) {
                        size_t src = (h * n + f) * nm + 6 * k + i;
                        double re = nh ? a->xr[src] / rg : 0.0, im = nh ? a->xi[src] / rg : 0.0;
                        v[(i * nhw + h) * n + f] = c == 0 ? re : c == 1 ? im
                                                   : c == 2 ? hypot(re, im) : atan2(im, re);
                    }
            snprintf(p, sizeof p, "/body%d/hydro_coeffs/excitation/%s", K, part[c]);
            put(w, p, 3, dx, v, desc[c], c == 3 ? "rad" : "N", !nh);
        }
    }
    free(v);
    free(v2);
    return w->bad ? GW_EIO : GW_OK;
}

static gw_status check_geometry(const gw_bem *b, const double *cg, const double *cb,
                                const double *vol)
{
    size_t nb = gw_bem_bodies(b);
    for (size_t k = 0; k < 3 * nb; ++k)
        if ((cg && !isfinite(cg[k])) || (cb && !isfinite(cb[k]))) return GW_ENONFINITE;
    for (size_t k = 0; vol && k < nb; ++k) {
        if (!isfinite(vol[k])) return GW_ENONFINITE;
        if (vol[k] < 0.0) return GW_EINVAL;
    }
    return GW_OK;
}

gw_status gw_bem_write_h5(const gw_bem *b, const char *path)
{
    return gw_bem_write_h5_bodies(b, path, NULL, NULL, NULL);
}

gw_status gw_bem_write_h5_bodies(const gw_bem *b, const char *path, const double *cg,
                                 const double *cb, const double *disp_vol)
{
    if (!b || !path || !path[0]) return GW_EINVAL;
    if (gw_bem_bodies(b) == 0 || gw_bem_frequencies(b) == 0) return GW_EINVAL;
    GWI_TRY(check_geometry(b, cg, cb, disp_vol));
    all a;
    memset(&a, 0, sizeof a);
    gw_status st = gather(b, &a);
    if (st != GW_OK) {
        all_free(&a);
        return st;
    }
    H5E_auto2_t old_fn = NULL;
    void *old_data = NULL;
    H5Eget_auto2(H5E_DEFAULT, &old_fn, &old_data);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    wr w = {-1, 0};
    w.f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (w.f < 0) {
        st = GW_EIO;
    } else {
        st = write_all(&w, b, &a, cg, cb, disp_vol);
        if (H5Fclose(w.f) < 0 && st == GW_OK) st = GW_EIO;
        if (st != GW_OK) remove(path); /* no half-written file left behind */
    }
    H5Eset_auto2(H5E_DEFAULT, old_fn, old_data);
    all_free(&a);
    return st;
}

#else /* !GW_HAVE_HDF5 */

gw_status gw_bem_write_h5(const gw_bem *b, const char *path)
{
    return gw_bem_write_h5_bodies(b, path, NULL, NULL, NULL);
}

gw_status gw_bem_write_h5_bodies(const gw_bem *b, const char *path, const double *cg,
                                 const double *cb, const double *disp_vol)
{
    (void)cg;
    (void)cb;
    (void)disp_vol;
    if (!b || !path || !path[0]) return GW_EINVAL;
    return GW_EUNSUP;
}

#endif
