/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The row accumulator (what every reader feeds) and gw_bem (what it builds):
 * all bodies, the 6Nb x 6Nb radiation matrices per frequency, A_inf,
 * restoring per body, excitation per mode and heading, fluid properties.
 */
#include "acc.h"
#include "common/gw_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/* Largest radiation array (n x 6Nb x 6Nb values) a file may ask for. */
#define GWI_BEM_MAX_VALUES ((size_t)1 << 25)

struct gw_bem {
    const char *format;
    size_t nb, nm, n, nh;          /* bodies, modes (6 nb), frequencies, headings */
    int headings_known;            /* 0: excitation of an unstated heading (CSV) */
    double *omega;                 /* n */
    double *head_rad, *head_deg;   /* nh */
    double *A, *B;                 /* n x nm x nm: [f][i][j] */
    double *ainf, *hf;             /* nm x nm */
    double *C;                     /* nb x 36 */
    double *xr, *xi;               /* nh x n x nm: [k][f][i] */
    unsigned char *has_rad, *has_ainf, *has_hf; /* nm x nm */
    unsigned char *has_c;          /* nb */
    unsigned char *has_x;          /* nh x nm */
    double omega_hf;
    int has_fluid;
    double rho, g, depth;
    int rescaled;
    const char *scaling;            /* static */
    char writer[96], version[64], solver[64];
    char **names;                   /* nb entries or NULL */
};

/* ---- accumulator ---------------------------------------------------------- */

void gwi_acc_init(gwi_acc *a, gwi_reader *r, const char *format)
{
    memset(a, 0, sizeof *a);
    a->r = r;
    a->format = format;
    a->what_x = "the file";
    a->depth = NAN;
}

static void free_names(char **names, size_t n)
{
    if (!names) return;
    for (size_t k = 0; k < n; ++k) free(names[k]);
    free(names);
}

void gwi_acc_free(gwi_acc *a)
{
    free(a->e);
    free(a->heads);
    free_names(a->names, a->nnames);
    a->e = NULL;
    a->heads = NULL;
    a->names = NULL;
    a->n = a->cap = a->nh = a->caph = a->nnames = 0;
}

void gwi_acc_text(char *dst, size_t cap, const char *s)
{
    size_t k = 0;
    if (cap == 0) return;
    while (s && *s == ' ') ++s;
    for (; s && s[k] && k + 1 < cap; ++k) {
        unsigned char c = (unsigned char)s[k];
        dst[k] = (c < 32 || c == 127) ? ' ' : (char)c;
    }
    while (k > 0 && dst[k - 1] == ' ') --k;
    dst[k] = '\0';
}

gw_status gwi_acc_body_name(gwi_acc *a, size_t body, const char *name)
{
    if (body >= 100000) return GW_OK; /* beyond any body count gw_bem accepts */
    if (body >= a->nnames) {
        char **nn = realloc(a->names, (body + 1) * sizeof *nn);
        if (!nn) return GW_ENOMEM;
        for (size_t k = a->nnames; k <= body; ++k) nn[k] = NULL;
        a->names = nn;
        a->nnames = body + 1;
    }
    char buf[256];
    gwi_acc_text(buf, sizeof buf, name);
    size_t l = strlen(buf);
    char *c = malloc(l + 1);
    if (!c) return GW_ENOMEM;
    memcpy(c, buf, l + 1);
    free(a->names[body]);
    a->names[body] = c;
    return GW_OK;
}

static gw_status push(gwi_acc *a, int kind, size_t line, double w, int i, int j, double v1,
                      double v2)
{
    if (a->n == a->cap) {
        size_t ncap = a->cap ? a->cap * 2 : 256;
        if (ncap > ((size_t)-1) / sizeof(gwi_entry)) return GW_ENOMEM;
        gwi_entry *ne = realloc(a->e, ncap * sizeof *ne);
        if (!ne) return GW_ENOMEM;
        a->e = ne;
        a->cap = ncap;
    }
    gwi_entry *e = &a->e[a->n++];
    e->w = w;
    e->v1 = v1;
    e->v2 = v2;
    e->line = line;
    e->kind = kind;
    e->i = i;
    e->j = j;
    e->part = 3;
    return GW_OK;
}

gw_status gwi_acc_rad(gwi_acc *a, size_t line, double w, int i, int j, double am, double b)
{
    return push(a, GWI_E_RAD, line, w, i, j, am, b);
}

gw_status gwi_acc_rad_part(gwi_acc *a, size_t line, double w, int i, int j, unsigned part,
                           double v)
{
    gw_status st = push(a, GWI_E_RAD, line, w, i, j, part == 1 ? v : 0.0, part == 2 ? v : 0.0);
    if (st == GW_OK) a->e[a->n - 1].part = part;
    return st;
}

gw_status gwi_acc_ainf(gwi_acc *a, size_t line, int i, int j, double am)
{
    return push(a, GWI_E_AINF, line, INFINITY, i, j, am, 0.0);
}

gw_status gwi_acc_exc(gwi_acc *a, size_t line, double w, size_t heading, int i, double re,
                      double im)
{
    return push(a, GWI_E_EXC, line, w, i, (int)heading, re, im);
}

gw_status gwi_acc_rest(gwi_acc *a, size_t line, int i, int j, double c)
{
    return push(a, GWI_E_REST, line, 0.0, i, j, c, 0.0);
}

gw_status gwi_acc_hf(gwi_acc *a, double w, int i, int j, double am)
{
    return push(a, GWI_E_HF, 0, w, i, j, am, 0.0);
}

gw_status gwi_acc_heading(gwi_acc *a, double deg, size_t *k)
{
    for (size_t q = 0; q < a->nh; ++q)
        if (a->heads[q] == deg) {
            *k = q;
            return GW_OK;
        }
    if (a->nh == a->caph) {
        size_t ncap = a->caph ? a->caph * 2 : 16;
        double *nh = realloc(a->heads, ncap * sizeof *nh);
        if (!nh) return GW_ENOMEM;
        a->heads = nh;
        a->caph = ncap;
    }
    a->heads[a->nh] = deg;
    *k = a->nh++;
    return GW_OK;
}

void gwi_acc_fluid(gwi_acc *a, double rho, double g)
{
    a->has_fluid = 1;
    a->rho = rho;
    a->g = g;
}

/* ---- finish --------------------------------------------------------------- */

static int cmp_double(const void *x, const void *y)
{
    double a = *(const double *)x, b = *(const double *)y;
    return (a > b) - (a < b);
}

/* Index of w in omega[n] within rel tol; n if absent. */
static size_t find_w(const double *omega, size_t n, double w, double rel)
{
    size_t lo = 0, hi = n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (omega[mid] < w) lo = mid + 1;
        else hi = mid;
    }
    for (size_t k = lo > 0 ? lo - 1 : 0; k < n && k <= lo; ++k)
        if (fabs(omega[k] - w) <= rel * fabs(w)) return k;
    return n;
}

void gw_bem_free(gw_bem *b)
{
    if (!b) return;
    free(b->omega);
    free(b->A);
    free(b->has_rad);
    free_names(b->names, b->nb);
    free(b);
}

/* Frequencies of the radiation entries, sorted and distinct. */
static gw_status collect_omega(gwi_acc *a, gw_bem *b)
{
    gwi_reader *r = a->r;
    size_t nr = 0, ninf = 0;
    for (size_t k = 0; k < a->n; ++k) {
        const gwi_entry *e = &a->e[k];
        if (e->kind == GWI_E_AINF) ++ninf;
        if (e->kind != GWI_E_RAD) continue;
        if (!isfinite(e->w) || !(e->w > 0.0)) {
            return gwi_fail(r, GW_EPARSE, e->line, 0, "frequency %.8g rad/s: expected > 0",
                             e->w);
        }
        ++nr;
    }
    if (nr == 0) {
        if (ninf > 0 || a->n > 0)
            gwi_reader_error(r, GW_EPARSE, 0, 0,
                             "no finite frequency with added mass and damping: the file has "
                             "only %s rows",
                             ninf ? "zero- and infinite-frequency" : "excitation or restoring");
        else
            return gwi_fail(r, GW_EPARSE, 0, 0, "no added mass or damping found");
    }
    double *w = malloc(nr * sizeof *w);
    if (!w) return GW_ENOMEM;
    size_t q = 0;
    for (size_t k = 0; k < a->n; ++k)
        if (a->e[k].kind == GWI_E_RAD) w[q++] = a->e[k].w;
    qsort(w, nr, sizeof *w, cmp_double);
    size_t n = 0;
    for (size_t k = 0; k < nr; ++k)
        if (n == 0 || w[k] != w[n - 1]) w[n++] = w[k];
    if (n < GW_HYDRO_MIN_POINTS) {
        gwi_reader_error(r, GW_EPARSE, 0, 0,
                         "%zu frequencies with added mass and damping; at least %d are needed", n,
                         GW_HYDRO_MIN_POINTS);
        free(w);
        return GW_EPARSE;
    }
    b->omega = w;
    b->n = n;
    return GW_OK;
}

static size_t count_modes(const gwi_acc *a)
{
    int m = -1;
    for (size_t k = 0; k < a->n; ++k) {
        const gwi_entry *e = &a->e[k];
        if (e->i > m) m = e->i;
        if (e->kind != GWI_E_EXC && e->j > m) m = e->j;
    }
    size_t nb = (size_t)(m + 6) / 6;
    if (a->nbodies > 0 && (size_t)a->nbodies > nb) nb = (size_t)a->nbodies;
    return nb ? nb : 1;
}

/* One allocation for the doubles, one for the flags. */
static gw_status alloc_bem(gwi_acc *a, gw_bem *b)
{
    size_t n = b->n, nm = b->nm, nh = a->nh, nb = b->nb;
    if (nm > 100000 || n * nm * nm / nm / nm != n || n * nm * nm > GWI_BEM_MAX_VALUES ||
        (nh && nh * n * nm > GWI_BEM_MAX_VALUES)) {
        return gwi_fail(a->r, GW_EPARSE, 0, 0,
                         "%zu bodies x %zu frequencies x %zu headings: more data than gyrowec "
                         "accepts (%zu values per array)",
                         nb, n, nh, GWI_BEM_MAX_VALUES);
    }
    size_t nd = 2 * n * nm * nm + 2 * nm * nm + 36 * nb + 2 * nh * n * nm + 2 * nh;
    size_t nf = 3 * nm * nm + nb + nh * nm;
    double *d = calloc(nd, sizeof *d);
    unsigned char *f = calloc(nf ? nf : 1, 1);
    if (!d || !f) {
        free(d);
        free(f);
        return GW_ENOMEM;
    }
    b->A = d;
    b->B = b->A + n * nm * nm;
    b->ainf = b->B + n * nm * nm;
    b->hf = b->ainf + nm * nm;
    b->C = b->hf + nm * nm;
    b->xr = b->C + 36 * nb;
    b->xi = b->xr + nh * n * nm;
    b->head_rad = b->xi + nh * n * nm;
    b->head_deg = b->head_rad + nh;
    b->has_rad = f;
    b->has_ainf = f + nm * nm;
    b->has_hf = b->has_ainf + nm * nm;
    b->has_c = b->has_hf + nm * nm;
    b->has_x = b->has_c + nb;
    b->nh = nh;
    for (size_t k = 0; k < nh; ++k) {
        b->head_deg[k] = a->heads[k];
        b->head_rad[k] = a->heads[k] * GWI_M_PI / 180.0;
    }
    return GW_OK;
}

static int finite_entry(const gwi_entry *e) { return isfinite(e->v1) && isfinite(e->v2); }

/* Radiation values into the dense arrays; duplicates and gaps are errors. */
static gw_status fill_radiation(gwi_acc *a, gw_bem *b, unsigned char *seen)
{
    gwi_reader *r = a->r;
    size_t nm = b->nm, mm = nm * nm;
    for (size_t k = 0; k < a->n; ++k) {
        const gwi_entry *e = &a->e[k];
        if (e->kind != GWI_E_RAD) continue;
        size_t f = find_w(b->omega, b->n, e->w, 0.0);
        size_t idx = f * mm + (size_t)e->i * nm + (size_t)e->j;
        if (seen[idx] & e->part) {
            return gwi_fail(r, GW_EPARSE, e->line, 0,
                             "omega = %.8g rad/s: %s of modes (%d,%d) given twice", e->w,
                             e->part == 2 ? "damping" : "added mass", e->i + 1, e->j + 1);
        }
        seen[idx] |= (unsigned char)e->part;
        if (e->part & 1) b->A[idx] = e->v1;
        if (e->part & 2) b->B[idx] = e->v2;
        b->has_rad[(size_t)e->i * nm + (size_t)e->j] = 1;
    }
    for (size_t p = 0; p < mm; ++p) {
        if (!b->has_rad[p]) continue;
        for (size_t f = 0; f < b->n; ++f)
            if (seen[f * mm + p] != 3) {
                return gwi_fail(r, GW_EPARSE, 0, 0,
                                 "omega = %.8g rad/s: no %s for modes (%zu,%zu) (body %zu, "
                                 "0-based), which other frequencies have",
                                 b->omega[f], seen[f * mm + p] == 1 ? "damping"
                                              : seen[f * mm + p] == 2 ? "added mass"
                                                                      : "added mass/damping",
                                 p / nm + 1, p % nm + 1, p / nm / 6);
            }
    }
    return GW_OK;
}

static gw_status fill_excitation(gwi_acc *a, gw_bem *b, unsigned char *seen)
{
    gwi_reader *r = a->r;
    size_t n = b->n, nm = b->nm;
    memset(seen, 0, b->nh * n * nm);
    for (size_t k = 0; k < a->n; ++k) {
        const gwi_entry *e = &a->e[k];
        if (e->kind != GWI_E_EXC) continue;
        size_t f = find_w(b->omega, n, e->w, 1e-9);
        if (f == n) {
            a->skipped_exc++;
            continue;
        }
        size_t h = (size_t)e->j, idx = (h * n + f) * nm + (size_t)e->i;
        if (seen[idx]) {
            return gwi_fail(r, GW_EPARSE, e->line, 0,
                             "omega = %.8g rad/s, heading %g deg: excitation of mode %d given "
                             "twice",
                             e->w, a->heads[h], e->i + 1);
        }
        seen[idx] = 1;
        b->xr[idx] = e->v1;
        b->xi[idx] = e->v2;
        b->has_x[h * nm + (size_t)e->i] = 1;
    }
    for (size_t h = 0; h < b->nh; ++h)
        for (size_t i = 0; i < nm; ++i) {
            if (!b->has_x[h * nm + i]) continue;
            size_t got = 0, miss = n;
            for (size_t f = 0; f < n; ++f) {
                if (seen[(h * n + f) * nm + i]) ++got;
                else if (miss == n) miss = f;
            }
            if (got != n) {
                return gwi_fail(r, GW_EPARSE, 0, 0,
                                 "omega = %.8g rad/s: no excitation of mode %zu at heading %g "
                                 "deg in %s (it has %zu of %zu frequencies)",
                                 b->omega[miss], i + 1, b->head_deg[h], a->what_x, got, n);
            }
        }
    if (a->skipped_exc)
        gwi_reader_note(r, "%d excitation values at frequencies without added mass/damping "
                           "were not used",
                        a->skipped_exc);
    return GW_OK;
}

static void fill_others(gwi_acc *a, gw_bem *b)
{
    size_t nm = b->nm;
    int cross = 0;
    for (size_t k = 0; k < a->n; ++k) {
        const gwi_entry *e = &a->e[k];
        size_t p = (size_t)e->i * nm + (size_t)e->j;
        if (e->kind == GWI_E_AINF) {
            b->ainf[p] = e->v1;
            b->has_ainf[p] = 1;
        } else if (e->kind == GWI_E_HF) {
            b->hf[p] = e->v1;
            b->has_hf[p] = 1;
            b->omega_hf = e->w;
        } else if (e->kind == GWI_E_REST) {
            int bi = e->i / 6, bj = e->j / 6;
            if (bi != bj) {
                cross = 1;
                continue;
            }
            b->C[(size_t)bi * 36 + (size_t)(e->i % 6) * 6 + (size_t)(e->j % 6)] = e->v1;
            b->has_c[bi] = 1;
        }
    }
    if (cross)
        gwi_reader_note(a->r, "restoring between different bodies is not kept (gw_bem holds "
                              "one 6x6 restoring matrix per body)");
}

static gw_status check_finite(gwi_acc *a)
{
    for (size_t k = 0; k < a->n; ++k)
        if (!finite_entry(&a->e[k])) {
            /* every number parsed as a finite double: the overflow comes from
               the scaling (rho, g, ULEN), not from a malformed file */
            return gwi_fail(a->r, GW_ENONFINITE, a->e[k].line, 0,
                             "a value overflows after scaling to SI (modes %d,%d): rho = %g, "
                             "g = %g", a->e[k].i + 1, a->e[k].j + 1, a->rho, a->g);
        }
    return GW_OK;
}

gw_status gwi_acc_finish(gwi_acc *a, gw_bem **out)
{
    gw_status st = GW_OK;
    unsigned char *seen = NULL;
    gw_bem *b = calloc(1, sizeof *b);
    if (!b) {
        gwi_acc_free(a);
        return GW_ENOMEM;
    }
    b->format = a->format;
    b->headings_known = !a->no_heading;
    GWI_CHECK(st, check_finite(a));
    GWI_CHECK(st, collect_omega(a, b));
    b->nb = count_modes(a);
    b->nm = 6 * b->nb;
    GWI_CHECK(st, alloc_bem(a, b));
    size_t ns = b->n * b->nm * b->nm;
    if (b->nh * b->n * b->nm > ns) ns = b->nh * b->n * b->nm;
    seen = calloc(ns ? ns : 1, 1);
    if (!seen) {
        st = GW_ENOMEM;
        goto done;
    }
    GWI_CHECK(st, fill_radiation(a, b, seen));
    GWI_CHECK(st, fill_excitation(a, b, seen));
    {
        int any = 0;
        for (size_t k = 0; k < b->nh * b->nm; ++k) any |= b->has_x[k];
        if (!any) b->nh = 0; /* headings without excitation: none to choose from */
    }
    fill_others(a, b);
    b->has_fluid = a->has_fluid;
    b->rho = a->rho;
    b->g = a->g;
    b->depth = a->depth;
    b->rescaled = a->rescaled;
    b->scaling = a->scaling ? a->scaling
                 : a->rescaled ? "normalised in the format (scaled to SI)"
                               : "dimensional SI in the format";
    if (!a->solver[0] && a->format) { /* the solver a native format implies */
        static const char *const fam[] = {"NEMOH", "AQWA", "Capytaine", "WAMIT"};
        for (size_t k = 0; k < sizeof fam / sizeof fam[0]; ++k)
            if (strncmp(a->format, fam[k], strlen(fam[k])) == 0)
                gwi_acc_text(a->solver, sizeof a->solver, fam[k]);
    }
    memcpy(b->writer, a->writer, sizeof b->writer);
    memcpy(b->version, a->version, sizeof b->version);
    memcpy(b->solver, a->solver, sizeof b->solver);
    b->writer[sizeof b->writer - 1] = b->version[sizeof b->version - 1] =
        b->solver[sizeof b->solver - 1] = '\0';
    if (a->nnames > 0) {
        b->names = calloc(b->nb, sizeof *b->names);
        if (!b->names) {
            st = GW_ENOMEM;
            goto done;
        }
        for (size_t k = 0; k < a->nnames && k < b->nb; ++k) {
            b->names[k] = a->names[k];
            a->names[k] = NULL;
        }
    }
done:
    free(seen);
    gwi_acc_free(a);
    if (st != GW_OK) {
        gw_bem_free(b);
        return st;
    }
    *out = b;
    return GW_OK;
}

/* The one pair of a gw_hydro (the CSV) into the accumulator. */
gw_status gwi_acc_push_hydro(gwi_acc *a, const gw_hydro *h, int di, int dj)
{
    gw_status st = GW_OK;
    size_t k0 = 0;
    int xi = h->has_excitation;
    a->format = "gyrowec CSV";
    a->no_heading = 1;
    if (xi) GWI_CHECK(st, gwi_acc_heading(a, 0.0, &k0));
    for (size_t f = 0; f < h->n; ++f) {
        GWI_CHECK(st, gwi_acc_rad(a, 0, h->omega[f], di - 1, dj - 1, h->added_mass[f],
                                h->damping[f]));
        if (xi)
            GWI_CHECK(st, gwi_acc_exc(a, 0, h->omega[f], k0, di - 1, h->exc_re[f], h->exc_im[f]));
    }
    if (h->has_ainf) GWI_CHECK(st, gwi_acc_ainf(a, 0, di - 1, dj - 1, h->a_inf));
    if (h->has_restoring) GWI_CHECK(st, gwi_acc_rest(a, 0, di - 1, dj - 1, h->restoring));
done:
    return st;
}

/* ---- from caller arrays ---------------------------------------------------- */

gw_status gw_bem_arrays_init(gw_bem_arrays *a)
{
    if (!a) return GW_EINVAL;
    memset(a, 0, sizeof *a);
    a->struct_size = sizeof *a;
    a->rho = 0.0;
    a->g = 0.0;
    a->depth = NAN;
    return GW_OK;
}

static int finite_all(size_t n, const double *x)
{
    for (size_t i = 0; i < n; ++i)
        if (!isfinite(x[i])) return 0;
    return 1;
}

/* Everything gw_bem_create checks, before anything is allocated. */
static gw_status arrays_check(const gw_bem_arrays *p)
{
    size_t nb = p->n_bodies, n = p->n_frequencies, nh = p->n_headings;
    if (nb == 0 || nb > 1000) return GW_ESIZE;
    size_t nm = 6 * nb;
    if (n < GW_HYDRO_MIN_POINTS || n > GWI_BEM_MAX_VALUES / (nm * nm)) return GW_ESIZE;
    if (nh > GWI_MAX_HEADINGS * 64 || (nh && nh > GWI_BEM_MAX_VALUES / (n * nm))) return GW_ESIZE;
    if (!p->omega || !p->added_mass || !p->damping) return GW_EINVAL;
    if ((p->exc_re == NULL) != (p->exc_im == NULL)) return GW_EINVAL;
    if (nh > 0 && (!p->headings || !p->exc_re)) return GW_EINVAL;
    if (nh == 0 && (p->headings || p->exc_re)) return GW_EINVAL; /* n_headings forgotten */
    if (!finite_all(n, p->omega) || !finite_all(n * nm * nm, p->added_mass) ||
        !finite_all(n * nm * nm, p->damping))
        return GW_ENONFINITE;
    if (p->a_inf && !finite_all(nm * nm, p->a_inf)) return GW_ENONFINITE;
    if (p->restoring && !finite_all(36 * nb, p->restoring)) return GW_ENONFINITE;
    if (nh > 0 && (!finite_all(nh, p->headings) || !finite_all(nh * n * nm, p->exc_re) ||
                   !finite_all(nh * n * nm, p->exc_im)))
        return GW_ENONFINITE;
    if (!(p->omega[0] > 0.0)) return GW_EINVAL;
    for (size_t k = 1; k < n; ++k)
        if (!(p->omega[k] > p->omega[k - 1])) return GW_EINVAL;
    for (size_t k = 0; k < nh; ++k)
        for (size_t q = 0; q < k; ++q)
            if (p->headings[q] == p->headings[k]) return GW_EINVAL;
    if (!isfinite(p->rho) || !isfinite(p->g)) return GW_ENONFINITE;
    if (p->rho < 0.0 || p->g < 0.0 || ((p->rho > 0.0) != (p->g > 0.0))) return GW_EINVAL;
    if (!isnan(p->depth) && !(p->depth > 0.0)) return GW_EINVAL;
    if (p->body_names)
        for (size_t k = 0; k < nb; ++k)
            if (!p->body_names[k]) return GW_EINVAL;
    return GW_OK;
}

gw_status gw_bem_create(const gw_bem_arrays *arrays, gw_bem **out)
{
    gw_bem_arrays pc;
    if (!arrays || !out) return GW_EINVAL;
    gw_bem_arrays_init(&pc);
    gw_status st = gwi_struct_in(&pc, sizeof pc, arrays, GWI_LAYOUT_SAME(gw_bem_arrays));
    GWI_TRY(st);
    const gw_bem_arrays *p = &pc;
    GWI_TRY(arrays_check(p));
    size_t nb = p->n_bodies, nm = 6 * nb, n = p->n_frequencies, nh = p->n_headings;
    gwi_acc a;
    gwi_acc_init(&a, NULL, "arrays");
    gw_bem *b = calloc(1, sizeof *b);
    double *heads = nh ? malloc(nh * sizeof *heads) : NULL;
    if (!b || (nh && !heads)) {
        free(b);
        free(heads);
        return GW_ENOMEM;
    }
    for (size_t k = 0; k < nh; ++k) heads[k] = p->headings[k] * 180.0 / GWI_M_PI;
    a.heads = heads;
    a.nh = a.caph = nh;
    b->format = "arrays";
    b->headings_known = 1;
    b->nb = nb;
    b->nm = nm;
    b->n = n;
    b->omega = malloc(n * sizeof *b->omega);
    if (!b->omega) GWI_CHECK(st, GW_ENOMEM);
    memcpy(b->omega, p->omega, n * sizeof *b->omega);
    GWI_CHECK(st, alloc_bem(&a, b)); /* sizes checked above: only GW_ENOMEM */
    memcpy(b->A, p->added_mass, n * nm * nm * sizeof *b->A);
    memcpy(b->B, p->damping, n * nm * nm * sizeof *b->B);
    memset(b->has_rad, 1, nm * nm);
    if (p->a_inf) {
        memcpy(b->ainf, p->a_inf, nm * nm * sizeof *b->ainf);
        memset(b->has_ainf, 1, nm * nm);
    }
    if (p->restoring) {
        memcpy(b->C, p->restoring, 36 * nb * sizeof *b->C);
        memset(b->has_c, 1, nb);
    }
    if (nh) {
        memcpy(b->xr, p->exc_re, nh * n * nm * sizeof *b->xr);
        memcpy(b->xi, p->exc_im, nh * n * nm * sizeof *b->xi);
        memset(b->has_x, 1, nh * nm);
        for (size_t k = 0; k < nh; ++k) b->head_rad[k] = p->headings[k];
    }
    b->has_fluid = p->rho > 0.0;
    b->rho = p->rho;
    b->g = p->g;
    b->depth = p->depth;
    b->rescaled = 0;
    b->scaling = "SI arrays (gw_bem_create)";
    if (p->body_names) {
        b->names = calloc(nb, sizeof *b->names);
        if (!b->names) GWI_CHECK(st, GW_ENOMEM);
        for (size_t k = 0; k < nb; ++k) {
            char t[256];
            gwi_acc_text(t, sizeof t, p->body_names[k]);
            size_t l = strlen(t);
            b->names[k] = malloc(l + 1);
            if (!b->names[k]) GWI_CHECK(st, GW_ENOMEM);
            memcpy(b->names[k], t, l + 1);
        }
    }
done:
    gwi_acc_free(&a);
    if (st != GW_OK) {
        gw_bem_free(b);
        return st;
    }
    *out = b;
    return GW_OK;
}

/* ---- getters -------------------------------------------------------------- */

size_t gw_bem_bodies(const gw_bem *b) { return b ? b->nb : 0; }
size_t gw_bem_frequencies(const gw_bem *b) { return b ? b->n : 0; }
size_t gw_bem_headings(const gw_bem *b) { return b ? b->nh : 0; }

/* the counts in the getter grammar (issue 27); the three above are their API.md aliases */
gw_status gw_bem_body_count(const gw_bem *b, size_t *n)
{
    if (!b || !n) return GW_EINVAL;
    *n = b->nb;
    return GW_OK;
}

gw_status gw_bem_frequency_count(const gw_bem *b, size_t *n)
{
    if (!b || !n) return GW_EINVAL;
    *n = b->n;
    return GW_OK;
}

gw_status gw_bem_heading_count(const gw_bem *b, size_t *n)
{
    if (!b || !n) return GW_EINVAL;
    *n = b->nh;
    return GW_OK;
}

gw_status gw_bem_get_omega(const gw_bem *b, double *omega)
{
    if (!b || !omega) return GW_EINVAL;
    memcpy(omega, b->omega, b->n * sizeof *omega);
    return GW_OK;
}

gw_status gw_bem_get_heading(const gw_bem *b, size_t k, double *beta)
{
    if (!b || !beta) return GW_EINVAL;
    if (k >= b->nh) return GW_ESIZE;
    *beta = b->head_rad[k];
    return GW_OK;
}

static int block_any(const unsigned char *has, size_t nm, size_t bi, size_t bj)
{
    for (size_t i = 0; i < 6; ++i)
        for (size_t j = 0; j < 6; ++j)
            if (has[(6 * bi + i) * nm + 6 * bj + j]) return 1;
    return 0;
}

gw_status gw_bem_get_radiation(const gw_bem *b, size_t body_i, size_t body_j,
                               double *added_mass, double *damping)
{
    if (!b) return GW_EINVAL;
    if (body_i >= b->nb || body_j >= b->nb) return GW_ESIZE;
    size_t nm = b->nm;
    for (size_t f = 0; f < b->n; ++f)
        for (size_t i = 0; i < 6; ++i)
            for (size_t j = 0; j < 6; ++j) {
                size_t src = f * nm * nm + (6 * body_i + i) * nm + 6 * body_j + j;
                if (added_mass) added_mass[f * 36 + i * 6 + j] = b->A[src];
                if (damping) damping[f * 36 + i * 6 + j] = b->B[src];
            }
    return GW_OK;
}

gw_status gw_bem_get_ainf(const gw_bem *b, size_t body_i, size_t body_j, double a_inf[36])
{
    if (!b || !a_inf) return GW_EINVAL;
    if (body_i >= b->nb || body_j >= b->nb) return GW_ESIZE;
    if (!block_any(b->has_ainf, b->nm, body_i, body_j)) return GW_ESTATE;
    for (size_t i = 0; i < 6; ++i)
        for (size_t j = 0; j < 6; ++j)
            a_inf[i * 6 + j] = b->ainf[(6 * body_i + i) * b->nm + 6 * body_j + j];
    return GW_OK;
}

gw_status gw_bem_get_restoring(const gw_bem *b, size_t body, double c[36])
{
    if (!b || !c) return GW_EINVAL;
    if (body >= b->nb) return GW_ESIZE;
    if (!b->has_c[body]) return GW_ESTATE;
    memcpy(c, b->C + 36 * body, 36 * sizeof *c);
    return GW_OK;
}

gw_status gw_bem_get_excitation(const gw_bem *b, size_t body, size_t heading, double *re,
                                double *im)
{
    if (!b || !re || !im) return GW_EINVAL;
    if (body >= b->nb) return GW_ESIZE;
    if (b->nh == 0) return GW_ESTATE;
    if (heading >= b->nh) return GW_ESIZE;
    int any = 0;
    for (size_t d = 0; d < 6; ++d) any |= b->has_x[heading * b->nm + 6 * body + d];
    if (!any) return GW_ESTATE;
    for (size_t f = 0; f < b->n; ++f)
        for (size_t d = 0; d < 6; ++d) {
            size_t src = (heading * b->n + f) * b->nm + 6 * body + d;
            re[f * 6 + d] = b->xr[src];
            im[f * 6 + d] = b->xi[src];
        }
    return GW_OK;
}

gw_status gw_bem_get_fluid(const gw_bem *b, double *rho, double *g, double *depth)
{
    if (!b) return GW_EINVAL;
    if (!b->has_fluid) return GW_ESTATE;
    if (rho) *rho = b->rho;
    if (g) *g = b->g;
    if (depth) *depth = b->depth;
    return GW_OK;
}

gw_status gw_bem_get_body_name(const gw_bem *b, size_t body, const char **name)
{
    if (!b || !name) return GW_EINVAL;
    if (body >= b->nb) return GW_ESIZE;
    if (!b->names || !b->names[body] || !b->names[body][0]) return GW_ESTATE;
    *name = b->names[body];
    return GW_OK;
}

gw_status gw_bem_get_format(const gw_bem *b, const char **format)
{
    if (!b || !format) return GW_EINVAL;
    *format = b->format ? b->format : "arrays";
    return GW_OK;
}

gw_status gw_bem_get_writer(const gw_bem *b, const char **writer, const char **version)
{
    if (!b) return GW_EINVAL;
    if (!b->writer[0] && !b->version[0]) return GW_ESTATE;
    if (writer) *writer = b->writer;
    if (version) *version = b->version;
    return GW_OK;
}

gw_status gw_bem_get_solver(const gw_bem *b, const char **solver)
{
    if (!b || !solver) return GW_EINVAL;
    if (!b->solver[0]) return GW_ESTATE;
    *solver = b->solver;
    return GW_OK;
}

gw_status gw_bem_get_rescaled(const gw_bem *b, int *rescaled, const char **basis)
{
    if (!b) return GW_EINVAL;
    if (rescaled) *rescaled = b->rescaled;
    if (basis) *basis = b->scaling ? b->scaling : "dimensional SI in the format";
    return GW_OK;
}

/* ---- one pair ------------------------------------------------------------- */

/* Heading index within 0.01 deg (then modulo 360); nh when absent. */
static size_t pick_heading(const gw_bem *b, double want)
{
    if (isnan(want)) return 0;
    double wd = want * 180.0 / GWI_M_PI;
    for (size_t k = 0; k < b->nh; ++k)
        if (fabs(b->head_deg[k] - wd) <= 0.01) return k;
    for (size_t k = 0; k < b->nh; ++k) {
        double d = fmod(fabs(b->head_deg[k] - wd), 360.0);
        if (d <= 0.01 || d >= 360.0 - 0.01) return k;
    }
    return b->nh;
}

static void heading_list(const gw_bem *b, char *list, size_t cap)
{
    size_t used = 0;
    list[0] = '\0';
    for (size_t k = 0; k < b->nh && used + 24 < cap; ++k) {
        int w = snprintf(list + used, cap - used, "%s%g", k ? ", " : "", b->head_deg[k]);
        if (w < 0) break;
        used += (size_t)w;
    }
    if (used + 24 >= cap) snprintf(list + used, cap - used, ", ...");
}

static void log_err(gwi_reader *r, gw_status s, const char *fmt, const char *a)
{
    if (r) gwi_reader_error(r, s, 0, 0, fmt, a);
}

static gw_status check_pair(const gw_bem *b, gwi_reader *r, int body, int di, int dj)
{
    char msg[400];
    if (body < 0 || (size_t)body >= b->nb) {
        snprintf(msg, sizeof msg,
                 "body %d requested: body indices are 0-based and the file has %zu bod%s "
                 "(0..%zu)",
                 body, b->nb, b->nb == 1 ? "y" : "ies", b->nb - 1);
        log_err(r, GW_EINVAL, "%s", msg);
        return GW_EINVAL;
    }
    if (di < 1 || di > 6 || dj < 1 || dj > 6) {
        snprintf(msg, sizeof msg,
                 "DOF pair (%d,%d) is impossible: DOFs are 1..6 (surge, sway, heave, roll, "
                 "pitch, yaw)",
                 di, dj);
        log_err(r, GW_EINVAL, "%s", msg);
        return GW_EINVAL;
    }
    size_t I = 6 * (size_t)body + (size_t)di - 1, J = 6 * (size_t)body + (size_t)dj - 1;
    if (!b->has_rad[I * b->nm + J]) {
        snprintf(msg, sizeof msg,
                 "DOF pair (%d,%d) of body %d (0-based; modes %zu,%zu) is not in the file "
                 "(%s, %zu bod%s%s)",
                 di, dj, body, I + 1, J + 1, b->format, b->nb, b->nb == 1 ? "y" : "ies",
                 strncmp(b->format, "WAMIT", 5) == 0 ? "; WAMIT omits pairs that are zero by "
                                                       "symmetry"
                                                     : "");
        log_err(r, GW_EINVAL, "%s", msg);
        return GW_EINVAL;
    }
    return GW_OK;
}

static void fill_source(const gw_bem *b, gw_hydro *h, int body, int di, int dj)
{
    size_t I = 6 * (size_t)body + (size_t)di - 1, J = 6 * (size_t)body + (size_t)dj - 1;
    gwi_source *s = &h->src;
    s->format = b->format;
    s->dof_i = di;
    s->dof_j = dj;
    s->body = body;
    s->n_bodies = (int)b->nb;
    s->n_dofs = 6;
    if (b->headings_known) {
        s->n_headings = b->nh;
        for (size_t k = 0; k < b->nh && k < GWI_MAX_HEADINGS; ++k) s->headings[k] = b->head_rad[k];
    }
    s->has_fluid = b->has_fluid;
    s->rho = b->rho;
    s->g = b->g;
    if (b->has_hf[I * b->nm + J]) {
        s->has_hf = 1;
        s->omega_hf = b->omega_hf;
        s->a_hf = b->hf[I * b->nm + J];
    }
    if (b->has_ainf[I * b->nm + J]) {
        h->has_ainf = 1;
        h->a_inf = b->ainf[I * b->nm + J];
    }
    if (b->has_c[body]) {
        h->has_restoring = 1;
        h->restoring = b->C[36 * (size_t)body + (size_t)(di - 1) * 6 + (size_t)(dj - 1)];
    }
}

gw_status gwi_bem_pair(const gw_bem *b, gwi_reader *r, int body, int di, int dj,
                       double heading, gw_hydro **out)
{
    if (!b || !out || isinf(heading)) return GW_EINVAL;
    gw_status st = check_pair(b, r, body, di, dj);
    GWI_TRY(st);
    size_t hi = 0, n = b->n, nm = b->nm;
    size_t I = 6 * (size_t)body + (size_t)di - 1, J = 6 * (size_t)body + (size_t)dj - 1;
    if (b->nh > 0 && b->headings_known) {
        hi = pick_heading(b, heading);
        if (hi == b->nh) {
            char list[400], msg[600];
            heading_list(b, list, sizeof list);
            snprintf(msg, sizeof msg, "heading %g deg (%g rad) requested: the file has headings "
                                      "[%s] deg",
                     heading * 180.0 / GWI_M_PI, heading, list);
            log_err(r, GW_EINVAL, "%s", msg);
            return GW_EINVAL;
        }
    }
    int hx = b->nh > 0 && b->has_x[hi * nm + I];
    double *cols = malloc(5 * n * sizeof *cols);
    if (!cols) return GW_ENOMEM;
    for (size_t f = 0; f < n; ++f) {
        cols[f] = b->omega[f];
        cols[n + f] = b->A[f * nm * nm + I * nm + J];
        cols[2 * n + f] = b->B[f * nm * nm + I * nm + J];
        cols[3 * n + f] = hx ? b->xr[(hi * n + f) * nm + I] : 0.0;
        cols[4 * n + f] = hx ? b->xi[(hi * n + f) * nm + I] : 0.0;
    }
    gw_hydro *h = NULL;
    st = gwi_hydro_build(n, cols, cols + n, cols + 2 * n, hx ? cols + 3 * n : NULL,
                         hx ? cols + 4 * n : NULL, &h);
    free(cols);
    GWI_TRY(st);
    fill_source(b, h, body, di, dj);
    if (hx && b->headings_known) {
        h->src.has_heading = 1;
        h->src.heading = b->head_rad[hi];
    }
    *out = h;
    return GW_OK;
}

gw_status gw_bem_pair(const gw_bem *b, size_t body, int dof_i, int dof_j, double heading,
                      gw_hydro **out)
{
    if (!b || !out) return GW_EINVAL;
    /* an index out of range is GW_ESIZE (the getter grammar, issue 27); gw_hydro_load's
       params fields keep GW_EINVAL, through gwi_bem_pair */
    if (body >= b->nb || dof_i < 1 || dof_i > 6 || dof_j < 1 || dof_j > 6) return GW_ESIZE;
    return gwi_bem_pair(b, NULL, (int)body, dof_i, dof_j, heading, out);
}
