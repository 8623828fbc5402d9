/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * bench_sweep: throughput of gw_sweep_run in simulated seconds per wall
 * second, on 1 thread and on every online processor (or --threads N), and
 * the speed-up between them. The grid is the paper's AUV (FULL model, held
 * spin, Eq. 19 radiation, dt 0.01 s): a regular 4.31 rad/s wave (and, with
 * --sea, a 100-component JONSWAP sea) over 8 speeds x 8 dampings.
 * Best of --repeat runs (default 3). Also checks that the results are
 * bit-identical across thread counts. Timing is printed, never asserted.
 *
 * Usage: bench_sweep [--threads N] [--repeat R] [--duration S] [--sea]
 */
#include <gyrowec/gyrowec.h>

#include "gw_example.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define PI 3.14159265358979323846

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double best_time(const gw_sweep_params *p, gw_sweep_result *r, size_t n, int repeat)
{
    double best = INFINITY;
    for (int i = 0; i < repeat; ++i) {
        double t0 = now();
        if (gw_sweep_run(p, r, n) != GW_OK) return NAN;
        double t = now() - t0;
        if (t < best) best = t;
    }
    return best;
}

int main(int argc, char **argv)
{
    unsigned threads = 0;
    int repeat = 3, sea = 0;
    double duration = 100.0;
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--threads") && i + 1 < argc) threads = (unsigned)atoi(argv[++i]);
        else if (!strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--duration") && i + 1 < argc) duration = atof(argv[++i]);
        else if (!strcmp(argv[i], "--sea")) sea = 1;
    }
    if (threads == 0) {
        long n = sysconf(_SC_NPROCESSORS_ONLN);
        threads = n > 0 ? (unsigned)n : 1;
    }
    gw_sweep_params p;
    static gw_sim_params sw_sim;
    static gw_hull_params sw_hull;
    static gw_gyro_params sw_gyro;
    static gw_pto_params sw_pto;
    if (gwx_paper_sweep(&p, &sw_sim, &sw_hull, &sw_gyro, &sw_pto) != 0)
        return 1;
    static gw_wave_component comp[100];
    gw_wave w;
    double wd = 4.31;
    if (sea) {
        gw_sea_params sp;
        gw_sea_params_init(&sp);
        sp.hs = 1.0, sp.tp = 2 * PI / 4.31, sp.components = 100;
        sp.omega_min = 2.0, sp.omega_max = 12.0;
        if (gw_sea_wave(&sp, NULL, comp, 100, &w) != GW_OK) return 1;
        for (int i = 0; i < 100; ++i) comp[i].amplitude *= 9434.0;
    } else {
        comp[0].amplitude = 9434.0, comp[0].omega = 4.31, comp[0].phase = -PI / 2;
        w.n = 1, w.components = comp;
    }
    double speeds[8], cs[8];
    for (int i = 0; i < 8; ++i) speeds[i] = 600.0 * (i + 1) * 2 * PI / 60, cs[i] = 5.0 * pow(1.8, i);
    p.waves = &w, p.n_waves = 1, p.wave_omega = &wd;
    p.speeds = speeds, p.n_speeds = 8;
    p.damping = cs, p.n_damping = 8;
    p.k_rule = GW_SWEEP_K_RESONANT;
    p.duration = duration, p.window = duration / 2;
    size_t n = 0;
    if (gw_sweep_check(&p, &n) != GW_OK) return 1;
    gw_sweep_result *r1 = calloc(n, sizeof *r1), *rn = calloc(n, sizeof *rn);
    if (r1 && rn && n) r1[0].struct_size = rn[0].struct_size = sizeof *r1; /* the arrays' stride */
    if (!r1 || !rn) return 1;

    p.threads = 1;
    double t1 = best_time(&p, r1, n, repeat);
    p.threads = threads;
    double tn = best_time(&p, rn, n, repeat);
    double simulated = (double)n * p.duration;
    printf("bench_sweep: %zu points x %.0f s (dt %.3g s, %zu wave component%s, FULL model)\n", n,
           p.duration, sw_sim.dt, w.n, w.n == 1 ? "" : "s");
    printf("  1 thread : %8.3f s wall  %10.0f simulated s / wall s  (%.2f Msteps/s)\n", t1,
           simulated / t1, simulated / sw_sim.dt / t1 * 1e-6);
    printf("  %u threads: %8.3f s wall  %10.0f simulated s / wall s  (%.2f Msteps/s)\n", threads, tn,
           simulated / tn, simulated / sw_sim.dt / tn * 1e-6);
    printf("  speed-up 1 -> %u threads: %.2fx\n", threads, t1 / tn);
    printf("  results bit-identical across thread counts: %s\n",
           memcmp(r1, rn, n * sizeof *r1) == 0 ? "yes" : "NO");
    free(r1), free(rn);
    return 0;
}
