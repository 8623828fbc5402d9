/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gw_hydro: frequency-domain data of one DOF pair. Creation validates the
 * arrays in full (sizes, ordering, finiteness) before anything is allocated,
 * and copies them into a single block owned by the handle.
 */
#include "hydro_internal.h"
#include "hydro_view.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int all_finite(size_t n, const double *x)
{
    for (size_t i = 0; i < n; ++i)
        if (!isfinite(x[i])) return 0;
    return 1;
}

gw_status gwi_hydro_build(size_t n, const double *omega, const double *added_mass,
                          const double *damping, const double *exc_re, const double *exc_im,
                          gw_hydro **out)
{
    if (!omega || !added_mass || !damping || !out) return GW_EINVAL;
    if ((exc_re == NULL) != (exc_im == NULL)) return GW_EINVAL;
    if (n < GW_HYDRO_MIN_POINTS) return GW_ESIZE;
    if (n > ((size_t)-1) / (5 * sizeof(double)) - 1) return GW_ESIZE;
    if (!all_finite(n, omega) || !all_finite(n, added_mass) || !all_finite(n, damping))
        return GW_ENONFINITE;
    if (exc_re && (!all_finite(n, exc_re) || !all_finite(n, exc_im))) return GW_ENONFINITE;
    if (!(omega[0] > 0.0)) return GW_EINVAL;
    for (size_t i = 1; i < n; ++i)
        if (!(omega[i] > omega[i - 1])) return GW_EINVAL;

    gw_hydro *h = malloc(sizeof *h);
    double *block = malloc(5 * n * sizeof(double));
    if (!h || !block) {
        free(h);
        free(block);
        return GW_ENOMEM;
    }
    memset(h, 0, sizeof *h);
    h->n = n;
    h->omega = block;
    h->added_mass = block + n;
    h->damping = block + 2 * n;
    h->exc_re = block + 3 * n;
    h->exc_im = block + 4 * n;
    memcpy(h->omega, omega, n * sizeof(double));
    memcpy(h->added_mass, added_mass, n * sizeof(double));
    memcpy(h->damping, damping, n * sizeof(double));
    if (exc_re) {
        memcpy(h->exc_re, exc_re, n * sizeof(double));
        memcpy(h->exc_im, exc_im, n * sizeof(double));
        h->has_excitation = 1;
    } else {
        memset(h->exc_re, 0, 2 * n * sizeof(double));
    }
    *out = h;
    return GW_OK;
}

gw_status gw_hydro_create(size_t n, const double *omega, const double *added_mass,
                          const double *damping, gw_hydro **out)
{
    return gwi_hydro_build(n, omega, added_mass, damping, NULL, NULL, out);
}

gw_status gw_hydro_set_ainf(gw_hydro *h, double a_inf)
{
    if (!h) return GW_EINVAL;
    if (!isfinite(a_inf)) return GW_ENONFINITE;
    h->a_inf = a_inf;
    h->has_ainf = 1;
    return GW_OK;
}

gw_status gw_hydro_set_excitation(gw_hydro *h, const double *re, const double *im)
{
    if (!h || !re || !im) return GW_EINVAL;
    if (!all_finite(h->n, re) || !all_finite(h->n, im)) return GW_ENONFINITE;
    memmove(h->exc_re, re, h->n * sizeof(double));
    memmove(h->exc_im, im, h->n * sizeof(double));
    h->has_excitation = 1;
    return GW_OK;
}

gw_status gw_hydro_set_restoring(gw_hydro *h, double c)
{
    if (!h) return GW_EINVAL;
    if (!isfinite(c)) return GW_ENONFINITE;
    h->restoring = c;
    h->has_restoring = 1;
    return GW_OK;
}

size_t gw_hydro_size(const gw_hydro *h) { return h ? h->n : 0; }

gw_status gw_hydro_get(const gw_hydro *h, size_t i, double *omega, double *added_mass,
                       double *damping)
{
    if (!h || !omega || !added_mass || !damping) return GW_EINVAL;
    if (i >= h->n) return GW_ESIZE;
    *omega = h->omega[i];
    *added_mass = h->added_mass[i];
    *damping = h->damping[i];
    return GW_OK;
}

int gw_hydro_ainf(const gw_hydro *h, double *a_inf)
{
    if (!h || !h->has_ainf) return 0;
    if (a_inf) *a_inf = h->a_inf;
    return 1;
}

int gw_hydro_restoring(const gw_hydro *h, double *c)
{
    if (!h || !h->has_restoring) return 0;
    if (c) *c = h->restoring;
    return 1;
}

int gw_hydro_has_excitation(const gw_hydro *h) { return h ? h->has_excitation : 0; }

gw_status gw_hydro_get_excitation(const gw_hydro *h, size_t i, double *re, double *im)
{
    if (!h || !re || !im) return GW_EINVAL;
    if (i >= h->n) return GW_ESIZE;
    if (!h->has_excitation) return GW_ESTATE;
    *re = h->exc_re[i];
    *im = h->exc_im[i];
    return GW_OK;
}

void gw_hydro_free(gw_hydro *h)
{
    if (!h) return;
    free(h->omega);
    free(h);
}

/* ---- provenance of loaded data (zero/"arrays" for gw_hydro_create) ------- */

const char *gw_hydro_source_format(const gw_hydro *h)
{
    if (!h) return "none";
    return h->src.format ? h->src.format : "arrays";
}

int gw_hydro_body_count(const gw_hydro *h) { return h ? h->src.n_bodies : 0; }

int gw_hydro_dof_count(const gw_hydro *h) { return h ? h->src.n_dofs : 0; }

size_t gw_hydro_heading_count(const gw_hydro *h) { return h ? h->src.n_headings : 0; }

gw_status gw_hydro_get_heading(const gw_hydro *h, size_t k, double *heading)
{
    if (!h || !heading) return GW_EINVAL;
    if (k >= h->src.n_headings || k >= GWI_MAX_HEADINGS) return GW_ESIZE;
    *heading = h->src.headings[k];
    return GW_OK;
}

int gw_hydro_excitation_heading(const gw_hydro *h, double *heading)
{
    if (!h || !h->has_excitation || !h->src.has_heading) return 0;
    if (heading) *heading = h->src.heading;
    return 1;
}

int gw_hydro_fluid(const gw_hydro *h, double *rho, double *g)
{
    if (!h || !h->src.has_fluid) return 0;
    if (rho) *rho = h->src.rho;
    if (g) *g = h->src.g;
    return 1;
}

int gw_hydro_ainf_high_frequency(const gw_hydro *h, double *omega, double *added_mass)
{
    if (!h || !h->src.has_hf) return 0;
    if (omega) *omega = h->src.omega_hf;
    if (added_mass) *added_mass = h->src.a_hf;
    return 1;
}

int gw_hydro_dof_pair(const gw_hydro *h, int *dof_i, int *dof_j, int *body)
{
    if (!h || h->src.dof_i == 0) return 0;
    if (dof_i) *dof_i = h->src.dof_i;
    if (dof_j) *dof_j = h->src.dof_j;
    if (body) *body = h->src.body;
    return 1;
}

void gwi_hydro_view_of(const gw_hydro *h, gwi_hydro_view *v)
{
    v->n = h->n;
    v->omega = h->omega;
    v->added_mass = h->added_mass;
    v->damping = h->damping;
    v->has_ainf = h->has_ainf;
    v->a_inf = h->a_inf;
}

/* ---- the getter grammar (issue 27): counts gw_hydro_<thing>_count, getters
   gw_hydro_get_<thing>, both returning a status; the names above stay as the
   API.md / v0.2 aliases. "Not known" is GW_ESTATE, as gw_hydro_get_excitation. */
gw_status gw_hydro_frequency_count(const gw_hydro *h, size_t *n)
{
    if (!h || !n) return GW_EINVAL;
    *n = h->n;
    return GW_OK;
}

gw_status gw_hydro_get_radiation(const gw_hydro *h, size_t i, double *omega, double *added_mass,
                                 double *damping)
{
    return gw_hydro_get(h, i, omega, added_mass, damping);
}

gw_status gw_hydro_get_ainf(const gw_hydro *h, double *a_inf)
{
    if (!h || !a_inf) return GW_EINVAL;
    if (!h->has_ainf) return GW_ESTATE;
    *a_inf = h->a_inf;
    return GW_OK;
}

gw_status gw_hydro_get_restoring(const gw_hydro *h, double *c)
{
    if (!h || !c) return GW_EINVAL;
    if (!h->has_restoring) return GW_ESTATE;
    *c = h->restoring;
    return GW_OK;
}

gw_status gw_hydro_get_source_format(const gw_hydro *h, const char **format)
{
    if (!h || !format) return GW_EINVAL;
    *format = gw_hydro_source_format(h);
    return GW_OK;
}

gw_status gw_hydro_get_dof_pair(const gw_hydro *h, int *dof_i, int *dof_j, int *body)
{
    if (!h) return GW_EINVAL;
    if (h->src.dof_i == 0) return GW_ESTATE;
    (void)gw_hydro_dof_pair(h, dof_i, dof_j, body);
    return GW_OK;
}

gw_status gw_hydro_source_body_count(const gw_hydro *h, size_t *n)
{
    if (!h || !n) return GW_EINVAL;
    *n = h->src.n_bodies > 0 ? (size_t)h->src.n_bodies : 0;
    return GW_OK;
}

gw_status gw_hydro_source_dof_count(const gw_hydro *h, size_t *n)
{
    if (!h || !n) return GW_EINVAL;
    *n = h->src.n_dofs > 0 ? (size_t)h->src.n_dofs : 0;
    return GW_OK;
}

gw_status gw_hydro_source_heading_count(const gw_hydro *h, size_t *n)
{
    if (!h || !n) return GW_EINVAL;
    *n = h->src.n_headings;
    return GW_OK;
}

gw_status gw_hydro_get_excitation_heading(const gw_hydro *h, double *heading)
{
    if (!h || !heading) return GW_EINVAL;
    if (!gw_hydro_excitation_heading(h, heading)) return GW_ESTATE;
    return GW_OK;
}

gw_status gw_hydro_get_fluid(const gw_hydro *h, double *rho, double *g)
{
    if (!h) return GW_EINVAL;
    if (!gw_hydro_fluid(h, rho, g)) return GW_ESTATE;
    return GW_OK;
}

gw_status gw_hydro_get_ainf_high_frequency(const gw_hydro *h, double *omega, double *added_mass)
{
    if (!h) return GW_EINVAL;
    if (!gw_hydro_ainf_high_frequency(h, omega, added_mass)) return GW_ESTATE;
    return GW_OK;
}
