/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * bench_radfit: microseconds per radiation identification.
 *  1. a fixed order-4 fit of 100 points (the paper's Eq. 19 kernel sampled on
 *     0.05..20 rad/s, A_inf known and estimated), target < 100 us;
 *  2. the full order search (defaults: orders 2..12 until R^2 >= 0.99) on each
 *     shared dataset.
 * Median of repeats on one core. Usage: bench_radfit [DATA_DIR]
 * (default: $GW_DATA_DIR, else ../shared/data beside the source tree).
 */
#include <gyrowec/gyrowec.h>

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e6 + (double)ts.tv_nsec * 1e-3;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* median time [us] of `reps` identifications (each run `inner` times) */
static double time_fit(const gw_hydro *h, const gw_radfit_params *p, int reps, int inner,
                       size_t *order, gw_status *st)
{
    double *t = malloc(sizeof(double) * (size_t)reps);
    for (int r = 0; r < reps; ++r) {
        double t0 = now_us();
        for (int i = 0; i < inner; ++i) {
            gw_radfit *f = NULL;
            *st = gw_radfit_identify(h, p, &f);
            if (*st == GW_OK)
                *order = gw_radfit_order(f);
            gw_radfit_free(f);
        }
        t[r] = (now_us() - t0) / inner;
    }
    qsort(t, (size_t)reps, sizeof(double), cmp);
    double m = t[reps / 2];
    free(t);
    return m;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : getenv("GW_DATA_DIR");
    char def[2048];
    if (!dir) {
        /* <source tree>/../shared/data, from this file's path */
        snprintf(def, sizeof(def), "%s", __FILE__);
        char *slash = strrchr(def, '/');
        if (slash)
            *slash = '\0';
        strncat(def, "/../../shared/data", sizeof(def) - strlen(def) - 1);
        dir = def;
    }
    /* 1: fixed order 4, 100 points */
    const double num[4] = {6.3731e04, 1.4265e05, 9.8207e04, 0.0};
    const double den[5] = {1.0, 8.1557, 26.2967, 51.6648, 34.5994};
    const double ainf = 4453.64;
    double w[100], a[100], b[100];
    for (int i = 0; i < 100; ++i) {
        w[i] = 0.05 * pow(400.0, i / 99.0);
        double complex s = I * w[i], pn = 0, qd = 0;
        for (int k = 0; k < 4; ++k)
            pn = pn * s + num[k];
        for (int k = 0; k < 5; ++k)
            qd = qd * s + den[k];
        double complex kk = pn / qd;
        b[i] = creal(kk);
        a[i] = ainf + cimag(kk) / w[i];
    }
    gw_hydro *h = NULL;
    if (gw_hydro_create(100, w, a, b, &h) != GW_OK || gw_hydro_set_ainf(h, ainf) != GW_OK) {
        fprintf(stderr, "cannot build the synthetic data\n");
        return 1;
    }
    gw_radfit_params p;
    gw_radfit_params_init(&p);
    p.order_min = p.order_max = 4;
    size_t order = 0;
    gw_status st = GW_OK;
    printf("radfit benchmark (median of 51 repeats, one core)\n\n");
    printf("%-44s %8s %6s\n", "case", "us/fit", "order");
    double us = time_fit(h, &p, 51, 20, &order, &st);
    printf("%-44s %8.1f %6zu  %s\n", "Eq. 19, order 4, 100 pts, A_inf known", us, order,
           gw_status_name(st));
    p.ainf_mode = GW_AINF_ESTIMATE;
    us = time_fit(h, &p, 51, 20, &order, &st);
    printf("%-44s %8.1f %6zu  %s\n", "Eq. 19, order 4, 100 pts, A_inf estimated", us, order,
           gw_status_name(st));
    gw_hydro_free(h);

    /* 2: full order search on each dataset */
    struct {
        const char *file;
        double wmax;
        gw_ainf_mode mode;
    } ds[] = {
        {"fpso_wamit.csv", 0, GW_AINF_KNOWN},       {"fpso_wamit.csv", 0, GW_AINF_ESTIMATE},
        {"tanker_wamit.csv", 3.2, GW_AINF_KNOWN},   {"s175_veres.csv", 0, GW_AINF_ESTIMATE},
        {"cylinder_wamit.csv", 0, GW_AINF_KNOWN},   {"cylinder_aqwa.csv", 0, GW_AINF_ESTIMATE},
        {"cylinder_nemoh.csv", 10, GW_AINF_ESTIMATE}, {"ellipsoid_capytaine.csv", 0, GW_AINF_ESTIMATE},
    };
    printf("\nfull order search (orders 2..12 until R^2_A and R^2_B >= 0.99)\n");
    for (size_t i = 0; i < sizeof(ds) / sizeof(ds[0]); ++i) {
        char path[2048];
        int np = snprintf(path, sizeof(path), "%s/hydro/%s", dir, ds[i].file);
        if (np < 0 || (size_t)np >= sizeof(path)) {
            fprintf(stderr, "bench_radfit: data path too long: %s\n", dir);
            return 1;
        }
        gw_hydro_load_params lp;
        gw_hydro_load_params_init(&lp);
        gw_hydro *hd = NULL;
        if (gw_hydro_load(path, &lp, &hd) != GW_OK) {
            printf("%-44s  (not found: %s)\n", ds[i].file, path);
            continue;
        }
        gw_radfit_params q;
        gw_radfit_params_init(&q);
        q.omega_max = ds[i].wmax;
        q.ainf_mode = ds[i].mode;
        char name[96];
        snprintf(name, sizeof(name), "%s%s, %s (%zu pts)", ds[i].file,
                 ds[i].wmax > 0 ? " <= band" : "",
                 ds[i].mode == GW_AINF_KNOWN ? "known" : "est.", gw_hydro_size(hd));
        us = time_fit(hd, &q, 15, 2, &order, &st);
        printf("%-44s %8.1f %6zu  %s\n", name, us, order, gw_status_name(st));
        gw_hydro_free(hd);
    }
    return 0;
}
