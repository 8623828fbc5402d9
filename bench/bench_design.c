/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * bench_design: time of the site optimiser (gw_design_optimize) on a
 * 10 x 10 scatter (Hs 0.2..2 m, Tp 1..3.25 s, the synthetic site law of
 * examples/design_site.c), the paper's hull, one PTO set, J and speed free.
 * - linear stage: DIRECT_L (600) + COBYLA (400) on the frequency-domain model
 *   (64 components per sea state); target < 1 s;
 * - time-domain refinement: COBYLA on gw_sweep_run of all 100 sea states per
 *   evaluation (FULL model, dt 0.01 s); target < 5 min on 2 cores.
 *   --quick (default): 10 evaluations of 100 s runs; --full: 40 of 200 s.
 * Prints wall-clock seconds (median of 3 for the linear stage). Never run by ctest.
 * Usage: bench_design [--quick | --full] [--threads N]
 */
#include <gyrowec/gyrowec.h>

#include "gw_example.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define PI 3.14159265358979323846

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    int full = 0;
    unsigned threads = 2;
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--full")) full = 1;
        else if (!strcmp(argv[i], "--quick")) full = 0;
        else if (!strcmp(argv[i], "--threads") && i + 1 < argc) threads = (unsigned)atoi(argv[++i]);
        else {
            printf("usage: %s [--quick (default: 10 refinement runs of 100 s) | --full (40 of 200 s)] "
                   "[--threads N (default 2)]\n", argv[0]);
            return !strcmp(argv[i], "--help") ? 0 : 2;
        }
    }
    gw_hull_params hull;
    gw_gyro_params gyro;
    if (gwx_paper_hull(&hull) != 0) return 1;
    gw_gyro_params_init(&gyro);
    gyro.spin_inertia = 3.07, gyro.transverse_inertia = 1.535, gyro.spin_speed = 2400 * PI / 30;

    double hs[100], tp[100], w[100];
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j) {
            double h = 0.2 * (i + 1), t = 1.0 + 0.25 * j, tm = 1.6 + 0.6 * h, l = log(t / tm);
            hs[10 * i + j] = h, tp[10 * i + j] = t;
            w[10 * i + j] = h / 0.25 * exp(-h * h / 0.5) * exp(-l * l / (2 * 0.25 * 0.25));
        }
    gw_design_scatter *sc = NULL;
    if (gw_design_scatter_create(100, hs, tp, w, GW_DESIGN_PERIOD_TP, NULL, NULL, &sc) != GW_OK) return 1;

    gw_design_params p;
    gw_design_params_init(&p);
    p.hull = &hull, p.gyro = &gyro, p.scatter = sc;
    p.excitation_flat = 9434.0;
    p.inertia_min = 1.5, p.inertia_max = 6.0;
    p.speed_min = 1000 * PI / 30, p.speed_max = 3000 * PI / 30;
    p.precession_limit = 60 * PI / 180;
    p.power_max = 3000, p.motor_power_max = 5000;
    p.generator_efficiency = 0.9, p.motor_efficiency = 0.85;
    p.threads = threads;

    gw_design_result r;
    r.struct_size = sizeof r;
    double t[3];
    for (int k = 0; k < 3; ++k) {
        double t0 = now();
        if (gw_design_optimize(&p, &r, NULL, 0) != GW_OK) return 1;
        t[k] = now() - t0;
    }
    qsort(t, 3, sizeof t[0], cmp);
    printf("linear stage, 10x10 scatter, 64 components: %.3f s (median of 3), %zu evaluations, "
           "%.4g W (J %.4g, %.0f rpm, k %.4g, c %.4g)\n",
           t[1], r.evaluations_linear, r.mean_net_power, r.spin_inertia, r.spin_speed * 30 / PI, r.stiffness,
           r.damping);
    fflush(stdout);
    p.refine = 1;
    p.refine_evals = full ? 40 : 10;
    p.duration = full ? 200.0 : 100.0;
    p.window = 0.75 * p.duration;
    double t0 = now();
    if (gw_design_optimize(&p, &r, NULL, 0) != GW_OK) return 1;
    double t1 = now() - t0;
    printf("time-domain refinement (%s: %u evaluations of 100 x %.0f s, %u threads): %.1f s total "
           "(%.1f s per evaluation), %.4g W time domain (linear optimum %.4g W)\n",
           full ? "full" : "quick", (unsigned)r.evaluations_time, p.duration, threads, t1 - t[1],
           (t1 - t[1]) / (double)r.evaluations_time, r.mean_net_power, r.linear_optimum_power);
    gw_design_scatter_free(sc);
    return 0;
}
