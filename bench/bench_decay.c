/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * bench_decay: milliseconds per free-decay identification (gw_decay_identify)
 * of a 60 s decay sampled at 100 Hz (6000 samples), target < 10 ms.
 * The decay (omega_n = 2 rad/s, zeta_lin = 0.03, b2 = 1e5 N m s^2/rad^2,
 * x0 = 0.2 rad: tests/test_radfit_decay.c's hull) is generated here by RK4
 * at 1e-4 s with Gaussian noise of 0, 1 and 5 % of x0; median of 31
 * repeats of the process CPU time (one thread). Usage: bench_decay
 */
#include <gyrowec/decay.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define N 6000
#define REPS 31

/* process CPU time: the machine is shared, wall time measures the neighbours */
static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void f(const double *z, double *dz)
{
    const double I = 2.5e5, b1 = 3.0e4, b2 = 1.0e5, C = 1.0e6;
    dz[0] = z[1];
    dz[1] = -(b1 * z[1] + b2 * fabs(z[1]) * z[1] + C * z[0]) / I;
}

int main(void)
{
    static double t[N], x0[N], x[N];
    const double noise[3] = {0.0, 0.01, 0.05};
    double z[2] = {0.2, 0.0};
    unsigned long long s = 12345;
    int i, k, c;
    for (i = 0; i < N; ++i) {
        t[i] = 0.01 * i;
        x0[i] = z[0];
        for (k = 0; k < 100; ++k) { /* RK4, h = 1e-4 s */
            double k1[2], k2[2], k3[2], k4[2], y[2];
            const double h = 1e-4;
            f(z, k1);
            y[0] = z[0] + 0.5 * h * k1[0], y[1] = z[1] + 0.5 * h * k1[1];
            f(y, k2);
            y[0] = z[0] + 0.5 * h * k2[0], y[1] = z[1] + 0.5 * h * k2[1];
            f(y, k3);
            y[0] = z[0] + h * k3[0], y[1] = z[1] + h * k3[1];
            f(y, k4);
            z[0] += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
            z[1] += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
        }
    }
    printf("| noise [%% of x0] | CPU ms per identification (median of %d) | omega_n [rad/s] | b1 | b2 | half cycles |\n",
           REPS);
    printf("|---:|---:|---:|---:|---:|---:|\n");
    for (c = 0; c < 3; ++c) {
        double ms[REPS];
        gw_decay_result r;
        for (i = 0; i < N; ++i) {
            double u1, u2;
            s ^= s >> 12, s ^= s << 25, s ^= s >> 27;
            u1 = (double)((s * 2685821657736338717ULL) >> 11) / 9007199254740992.0 + 1e-300;
            s ^= s >> 12, s ^= s << 25, s ^= s >> 27;
            u2 = (double)((s * 2685821657736338717ULL) >> 11) / 9007199254740992.0;
            x[i] = x0[i] + noise[c] * 0.2 * sqrt(-2.0 * log(u1)) * cos(6.283185307179586 * u2);
        }
        for (k = 0; k < REPS; ++k) {
            double t0 = now_ms();
            gw_status st;
            memset(&r, 0, sizeof r);
            r.struct_size = sizeof r;
            st = gw_decay_identify(t, x, N, 1.0e6, &r);
            ms[k] = now_ms() - t0;
            if (st != GW_OK) {
                fprintf(stderr, "bench_decay: %s\n", gw_strerror(st));
                return 1;
            }
        }
        qsort(ms, REPS, sizeof ms[0], cmp);
        printf("| %g | %.2f | %.6f | %.5g | %.5g | %zu |\n", 100.0 * noise[c], ms[REPS / 2], r.natural_frequency,
               r.linear_damping, r.quadratic_damping, r.half_cycles);
    }
    return 0;
}
