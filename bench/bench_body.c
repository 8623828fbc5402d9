/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * bench_body: nanoseconds per RK4 step of gw_body_sim_step, in one run:
 *   A. pitch only, one unit (identity mount), order-4 radiation (the paper's
 *      case as a body),
 *   B. six DOF, two tilted FULL units, 16 MIMO radiation states,
 *   C. gw_sim_step on the pitch-only case A (the firmware path),
 * the ratios B/A (issue 12 target <= 8), A/C (issue 26: <= 1.5) and B/C
 * (issue 26: <= 6), and the workspace of a
 * six-DOF body with two units and 32 radiation states (target <= 8 KiB).
 * Each figure is the median of repeated timed runs. Never run by ctest;
 * results go to docs/benchmarks.md, section "body".
 *
 * Usage: bench_body [steps_per_repeat (default 100000)] [repeats (default 9)]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gyrowec/body.h>
#include <gyrowec/sim.h>

#define PI 3.14159265358979323846

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static void gyro(gw_gyro_params *g)
{
    gw_gyro_params_init(g);
    g->spin_inertia = 3.07;
    g->transverse_inertia = 1.53;
    g->gimbal_inertia[0] = 0.3;
    g->gimbal_inertia[1] = 0.4;
    g->gimbal_inertia[2] = 0.5;
    g->spin_speed = 2400 * 2 * PI / 60;
}

static void mount(gw_real R[9], double roll, double pitch, double yaw)
{
    const double cr = cos(roll), sr = sin(roll), cp = cos(pitch), sp = sin(pitch), cy = cos(yaw), sy = sin(yaw);
    const double m[9] = {cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
                         sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
                         -sp, cp * sr, cp * cr};
    for (int i = 0; i < 9; ++i) R[i] = m[i];
}

/* modal radiation of order n (2x2 blocks), coupling every DOF */
static void radiation(gw_real *a, gw_real *b, gw_real *c, size_t n)
{
    memset(a, 0, n * n * sizeof *a);
    for (size_t k = 0; k < n / 2; ++k) {
        const double s = 0.5 + 0.1 * (double)k, w = 1.0 + 0.4 * (double)k;
        a[(2 * k) * n + 2 * k] = a[(2 * k + 1) * n + 2 * k + 1] = -s;
        a[(2 * k) * n + 2 * k + 1] = w;
        a[(2 * k + 1) * n + 2 * k] = -w;
    }
    for (size_t k = 0; k < n; ++k)
        for (size_t j = 0; j < 6; ++j) b[k * 6 + j] = c[j * n + k] = 10.0 + (double)((k * 7 + j * 3) % 11);
}

static double time_body(gw_body_sim *s, size_t steps)
{
    double t0;
    gw_body_sim_reset(s);
    t0 = now_ns();
    if (gw_body_sim_step(s, steps) != GW_OK) return NAN;
    return (now_ns() - t0) / (double)steps;
}

static double time_sim(gw_sim *s, size_t steps)
{
    double t0;
    gw_sim_reset(s);
    t0 = now_ns();
    if (gw_sim_step(s, steps) != GW_OK) return NAN;
    return (now_ns() - t0) / (double)steps;
}

int main(int argc, char **argv)
{
    size_t steps = argc > 1 ? (size_t)strtoul(argv[1], NULL, 10) : 100000;
    int reps = argc > 2 ? atoi(argv[2]) : 9;
    if (steps == 0 || reps < 1 || reps > 101) {
        fprintf(stderr, "usage: bench_body [steps_per_repeat] [repeats 1..101]\n");
        return 2;
    }
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_gyro_params g;
    gyro(&g);
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = 28.42;
    p.damping = 40;

    /* A: pitch only, paper-like hull, order-4 modal radiation */
    gw_real a4[16], b4[24], c4[24];
    radiation(a4, b4, c4, 4);
    gw_radiation_mimo r4 = {sizeof r4, 4, a4, b4, c4};
    gw_body_params bA;
    gw_body_params_init(&bA);
    bA.mass[28] = 5418;
    bA.a_inf[28] = 4453.64;
    bA.restoring[28] = 176604;
    bA.radiation = &r4;
    gw_unit_params u[2];
    for (int k = 0; k < 2; ++k) {
        gw_unit_params_init(&u[k]);
        u[k].gyro = &g;
        u[k].pto = &p;
    }
    gw_real om[1] = {4.31}, amp[6] = {0, 0, 0, 0, 9434, 0}, ph[6] = {0, 0, 0, 0, -PI / 2, 0};
    gw_body_wave bw = {sizeof bw, 1, om, amp, ph};
    gw_body_sim *sA = NULL;
    if (gw_body_sim_create(&sp, &bA, u, 1, &bw, &sA) != GW_OK) return 1;

    /* B: six DOF, two tilted units, 16 radiation states */
    gw_real a16[256], b16[96], c16[96];
    radiation(a16, b16, c16, 16);
    gw_radiation_mimo r16 = {sizeof r16, 16, a16, b16, c16};
    gw_body_params bB;
    gw_body_params_init(&bB);
    bB.dof_mask = GW_DOF_ALL;
    const double md[6] = {2e4, 2e4, 2e4, 3000, 5418, 6000}, cd[6] = {1e4, 1e4, 2e5, 5e4, 176604, 1e4};
    for (int i = 0; i < 6; ++i) {
        bB.mass[7 * i] = md[i];
        bB.a_inf[7 * i] = 0.5 * md[i];
        bB.restoring[7 * i] = cd[i];
        bB.damping[7 * i] = 100;
    }
    bB.radiation = &r16;
    gw_real amp6[6] = {2000, 500, 8000, 1000, 9434, 700}, ph6[6] = {0.1, 0.2, 0.3, 0.4, -PI / 2, 0.6};
    gw_body_wave bw6 = {sizeof bw6, 1, om, amp6, ph6};
    mount(u[0].mount, 0.2, -0.1, 0.3);
    mount(u[1].mount, -0.2, 0.1, -0.3);
    gw_body_sim *sB = NULL;
    if (gw_body_sim_create(&sp, &bB, u, 2, &bw6, &sB) != GW_OK) return 1;

    /* C: gw_sim on case A */
    gw_hull_params h;
    gw_hull_params_init(&h);
    h.inertia = 5418;
    h.a_inf = 4453.64;
    h.restoring = 176604;
    h.radiation.order = 4;
    for (int i = 0; i < 16; ++i) h.radiation.a[i] = a4[i];
    for (int k = 0; k < 4; ++k) {
        h.radiation.b[k] = b4[k * 6 + 4];
        h.radiation.c[k] = c4[4 * 4 + k];
    }
    gw_wave_component wc = {9434, 4.31, -PI / 2};
    gw_wave w = {1, &wc};
    gw_sim *sC = NULL;
    if (gw_sim_create(&sp, &h, &g, &p, &w, &sC) != GW_OK) return 1;

    double tA[101], tB[101], tC[101];
    for (int r = 0; r < reps; ++r) {
        tA[r] = time_body(sA, steps);
        tB[r] = time_body(sB, steps);
        tC[r] = time_sim(sC, steps);
    }
    const double mA = median(tA, reps), mB = median(tB, reps), mC = median(tC, reps);
    printf("bench_body: %zu steps x %d repeats, median ns/step\n", steps, reps);
    printf("  A  body, pitch only, 1 unit, 4 radiation states:      %8.1f ns\n", mA);
    printf("  B  body, 6 DOF, 2 tilted units, 16 radiation states:  %8.1f ns\n", mB);
    printf("  C  gw_sim, pitch only (case A):                       %8.1f ns\n", mC);
    printf("  B / A = %.2f (target <= 8);  A / C = %.2f (issue 26: <= 1.5);  B / C = %.2f (issue 26: <= 6)\n",
           mB / mA, mA / mC, mB / mC);

    /* workspace: 6 DOF, 2 units, 32 radiation states */
    static gw_real a32[32 * 32], b32[192], c32[192];
    radiation(a32, b32, c32, 32);
    gw_radiation_mimo r32 = {sizeof r32, 32, a32, b32, c32};
    bB.radiation = &r32;
    size_t ws = 0, ws16 = 0;
    if (gw_body_sim_workspace_size(&sp, &bB, u, 2, NULL, &ws) != GW_OK) return 1;
    bB.radiation = &r16;
    if (gw_body_sim_workspace_size(&sp, &bB, u, 2, NULL, &ws16) != GW_OK) return 1;
    printf("  workspace, 6 DOF, 2 units, 32 radiation states: %zu B (target <= 8192); 16 states: %zu B;"
           " GW_BODY_WORKSPACE_BYTES(32, 2, 0) = %zu B\n",
           ws, ws16, (size_t)GW_BODY_WORKSPACE_BYTES(32, 2, 0));
    gw_body_sim_free(sA);
    gw_body_sim_free(sB);
    gw_sim_free(sC);
    return 0;
}
