/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Loading a two-body, 260-frequency WAMIT .out (12 modes, all 144 pairs,
 * 3 headings): gw_bem_load (everything) and gw_hydro_load (one pair, which
 * reads the same way). Target (issue #11): < 0.5 s. The file is generated
 * into the current build directory (or argv[1]).
 */
#include <gyrowec/bem.h>
#include <gyrowec/hydro.h>

#include <math.h>
#include <stdio.h>
#include <time.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define NB 2
#define NM (6 * NB)
#define NF 260
#define NH 3

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int gen(const char *path)
{
    FILE *fp = fopen(path, "w");
    if (!fp) return 0;
    fprintf(fp, " WAMIT  Version 7.2 (bench_bem)\n\n Gravity:     9.80665                Length "
                "scale:        1.00000\n Water depth:        infinite\n\n");
    for (int b = 0; b < NB; ++b)
        fprintf(fp, " Hydrostatic and gravitational restoring coefficients: \n"
                    " C(3,3),C(3,4),C(3,5):  1.0 0.0 0.0\n C(4,4),C(4,5),C(4,6):  0.1 0.0 0.0\n"
                    "        C(5,5),C(5,6):  0.2 0.0\n");
    for (int f = 0; f < NF; ++f) {
        double w = 0.05 + 0.02 * f, per = 2.0 * M_PI / w;
        fprintf(fp, "\n ************************************************************************\n\n"
                    " Wave period (sec) =  %.6E        Wavenumber (kL) =  1.0E+00\n"
                    " ------------------------------------------------------------------------\n\n\n"
                    "    ADDED-MASS AND DAMPING COEFFICIENTS\n     I     J         A(I,J)         "
                    "B(I,J)\n\n",
                per);
        for (int i = 1; i <= NM; ++i)
            for (int j = 1; j <= NM; ++j)
                fprintf(fp, " %5d %5d   %.6E   %.6E\n", i, j, 1.0 / (i + j + w), 0.1 * w / (i + j));
        fprintf(fp, "\n\n    DIFFRACTION EXCITING FORCES AND MOMENTS\n\n");
        for (int h = 0; h < NH; ++h) {
            fprintf(fp, "  Wave Heading (deg) :      %d\n\n     I     Mod[Xh(I)]     Pha[Xh(I)]\n\n",
                    45 * h);
            for (int i = 1; i <= NM; ++i) fprintf(fp, " %5d   %.6E   %d\n", i, 1.0 / i, 10 * i);
            fprintf(fp, "\n");
        }
    }
    return fclose(fp) == 0;
}

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "bench_bem_two_body.out";
    if (!gen(path)) {
        fprintf(stderr, "bench_bem: cannot write %s\n", path);
        return 1;
    }
    double best_bem = INFINITY, best_pair = INFINITY;
    for (int rep = 0; rep < 5; ++rep) {
        gw_bem *b = NULL;
        double t0 = now();
        gw_status st = gw_bem_load(path, NULL, &b);
        double t1 = now();
        if (st != GW_OK || gw_bem_bodies(b) != NB || gw_bem_frequencies(b) != NF) {
            fprintf(stderr, "bench_bem: gw_bem_load failed: %s\n", gw_strerror(st));
            return 1;
        }
        gw_bem_free(b);
        gw_hydro *h = NULL;
        double t2 = now();
        st = gw_hydro_load(path, NULL, &h);
        double t3 = now();
        gw_hydro_free(h);
        if (st != GW_OK) return 1;
        if (t1 - t0 < best_bem) best_bem = t1 - t0;
        if (t3 - t2 < best_pair) best_pair = t3 - t2;
    }
    printf("two-body WAMIT .out, %d frequencies, %d modes, %d headings (%s)\n", NF, NM, NH, path);
    printf("gw_bem_load   (all pairs): %.3f s (best of 5; target < 0.5 s)\n", best_bem);
    printf("gw_hydro_load (one pair) : %.3f s (best of 5)\n", best_pair);
    return best_bem < 0.5 ? 0 : 2;
}
