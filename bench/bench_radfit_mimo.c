/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * bench_radfit_mimo: seconds per MIMO radiation fit of a six-DOF body (all
 * significant pairs, passivity check and repair), target < 1 s. The shared
 * raw files (FPSO WAMIT .1/.3/.hst, cylinder WAMIT .out, ellipsoid Capytaine
 * .nc) are loaded pair by pair with gw_hydro_load into n x 36 arrays (not
 * timed) and fitted by the array core of gw_radfit_identify_body with
 * r2_min = 0.98, order_max = 10. Median of 5 repeats on one core.
 * Usage: bench_radfit_mimo [DATA_DIR] (default: $GW_DATA_DIR, else
 * ../shared/data beside the source tree).
 */
#include <gyrowec/gyrowec.h>
#include "radfit/mimo_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

typedef struct body {
    size_t n;
    double *omega, *A, *B, ainf[36];
    int has_ainf;
} body;

static int load(const char *path, body *d)
{
    memset(d, 0, sizeof(*d));
    for (int i = 1; i <= 6; ++i)
        for (int j = 1; j <= 6; ++j) {
            gw_hydro_load_params lp;
            gw_hydro_load_params_init(&lp);
            lp.dof_i = i;
            lp.dof_j = j;
            gw_hydro *h = NULL;
            if (gw_hydro_load(path, &lp, &h) != GW_OK)
                continue; /* pair absent: zero */
            size_t n = gw_hydro_size(h);
            if (!d->omega) {
                d->n = n;
                d->omega = calloc(n, sizeof(double));
                d->A = calloc(36 * n, sizeof(double));
                d->B = calloc(36 * n, sizeof(double));
                if (!d->omega || !d->A || !d->B)
                    return 0;
            }
            if (n != d->n)
                return 0;
            for (size_t q = 0; q < n; ++q) {
                double w, a, b;
                gw_hydro_get(h, q, &w, &a, &b);
                d->omega[q] = w;
                d->A[q * 36 + (size_t)((i - 1) * 6 + j - 1)] = a;
                d->B[q * 36 + (size_t)((i - 1) * 6 + j - 1)] = b;
            }
            double ai;
            if (gw_hydro_ainf(h, &ai)) {
                d->ainf[(i - 1) * 6 + j - 1] = ai;
                d->has_ainf = 1;
            }
            gw_hydro_free(h);
        }
    return d->omega != NULL;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : getenv("GW_DATA_DIR");
    char def[2048];
    if (!dir) {
        snprintf(def, sizeof(def), "%s", __FILE__);
        char *slash = strrchr(def, '/');
        if (slash)
            *slash = '\0';
        strncat(def, "/../../shared/data", sizeof(def) - strlen(def) - 1);
        dir = def;
    }
    const char *files[3] = {"hydro/raw/wamit_numeric_fpso/fpso.1",
                            "hydro/raw/wamit_out_cylinder/cyl.out",
                            "hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc"};
    printf("| body | points | pairs fitted / dropped | states | repaired | margin | min diagonal R2 | s per fit |\n");
    printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
    int worst = 0;
    for (int fi = 0; fi < 3; ++fi) {
        char path[4096];
        snprintf(path, sizeof(path), "%s/%s", dir, files[fi]);
        body d;
        if (!load(path, &d)) {
            fprintf(stderr, "cannot load %s\n", path);
            return 1;
        }
        gw_radfit_params p;
        gw_radfit_params_init(&p);
        p.r2_min = 0.98;
        p.order_max = 10;
        double t[5];
        gw_radfit_mimo *keep = NULL;
        for (int r = 0; r < 5; ++r) {
            gw_radfit_mimo *f = NULL;
            double t0 = now_s();
            gw_status st = gwi_radfit_mimo_fit(d.n, d.omega, d.A, d.B, d.has_ainf ? d.ainf : NULL,
                                               GW_DOF_ALL, &p, NULL, &f);
            t[r] = now_s() - t0;
            if (st != GW_OK) {
                fprintf(stderr, "%s: %s\n", files[fi], gw_strerror(st));
                return 1;
            }
            if (r == 0)
                keep = f;
            else
                gw_radfit_mimo_free(f);
        }
        qsort(t, 5, sizeof(double), cmp);
        size_t nf = 0, nd = 0;
        double r2 = 1.0, margin = 0.0;
        for (size_t pi = 0; pi < 21; ++pi) {
            nf += keep->pair[pi].state == GWI_PAIR_FITTED;
            nd += keep->pair[pi].state == GWI_PAIR_DROPPED;
        }
        for (int i = 1; i <= 6; ++i) {
            gw_radfit_quality q = {.struct_size = sizeof q};
            if (gw_radfit_mimo_pair_quality(keep, i, i, &q) == GW_OK)
                r2 = fmin(r2, fmin(q.r2_added_mass, q.r2_damping));
        }
        gw_radfit_mimo_margin(keep, &margin);
        printf("| %s | %zu | %zu / %zu | %zu | %s | %.2g | %.4f | %.3f |\n", files[fi], d.n, nf, nd,
               keep->order, keep->repaired ? "yes" : "no", margin, r2, t[2]);
        if (t[2] >= 1.0)
            worst = 1;
        gw_radfit_mimo_free(keep);
        free(d.omega);
        free(d.A);
        free(d.B);
    }
    printf(worst ? "target < 1 s: MISSED\n" : "target < 1 s: met\n");
    return 0;
}
