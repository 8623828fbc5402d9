/*
 * hydro_info FILE: what a hydrodynamic data file holds (frequency range,
 * A_inf, restoring, excitation) and a short table of its rows.
 * Usage: hydro_info FILE [--dof I J]
 */
#include <gyrowec/gyrowec.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void print_log(void *user, gw_status s, const char *msg)
{
    (void)user;
    fprintf(stderr, "%s: %s\n", s == GW_OK ? "note" : "error", msg);
}

int main(int argc, char **argv)
{
    if (argc < 2 || strcmp(argv[1], "--help") == 0) {
        fprintf(stderr, "usage: %s FILE [--dof I J]\n", argv[0]);
        return argc < 2 ? 2 : 0;
    }
    gw_hydro_load_params lp;
    gw_hydro_load_params_init(&lp);
    lp.log = print_log;
    for (int i = 2; i < argc; ++i) {
        if (strcmp(argv[i], "--dof") == 0 && i + 2 < argc) {
            lp.dof_i = atoi(argv[i + 1]);
            lp.dof_j = atoi(argv[i + 2]);
            i += 2;
        } else {
            fprintf(stderr, "unknown option %s\n", argv[i]);
            return 2;
        }
    }
    gw_hydro *h = NULL;
    gw_status st = gw_hydro_load(argv[1], &lp, &h);
    if (st != GW_OK) {
        fprintf(stderr, "%s: %s (%s)\n", argv[1], gw_strerror(st), gw_status_name(st));
        return 1;
    }
    size_t n = gw_hydro_size(h);
    double w0, a0, b0, w1, a1, b1, ainf, c;
    (void)gw_hydro_get(h, 0, &w0, &a0, &b0);
    (void)gw_hydro_get(h, n - 1, &w1, &a1, &b1);
    printf("gyrowec %s: %s\n", gw_version_string(), argv[1]);
    printf("  DOF pair        (%d,%d)\n", lp.dof_i, lp.dof_j);
    printf("  frequencies     %zu, %.6g .. %.6g rad/s\n", n, w0, w1);
    if (gw_hydro_ainf(h, &ainf))
        printf("  A_inf           %.6e\n", ainf);
    else
        printf("  A_inf           not in file (estimate it with gw_radfit, GW_AINF_ESTIMATE)\n");
    if (gw_hydro_restoring(h, &c))
        printf("  restoring       %.6e\n", c);
    else
        printf("  restoring       not in file\n");
    printf("  excitation      %s\n", gw_hydro_has_excitation(h) ? "yes" : "no");
    double bmax = 0, bmin = 0;
    for (size_t i = 0; i < n; ++i) {
        double w, a, b;
        (void)gw_hydro_get(h, i, &w, &a, &b);
        if (b > bmax) bmax = b;
        if (b < bmin) bmin = b;
    }
    printf("  max B           %.6e\n", bmax);
    if (bmin < 0) printf("  min B           %.6e  (negative damping: check the data)\n", bmin);
    printf("\n  %12s %14s %14s\n", "omega", "A", "B");
    size_t step = n > 10 ? n / 10 : 1;
    for (size_t i = 0; i < n; i += step) {
        double w, a, b;
        (void)gw_hydro_get(h, i, &w, &a, &b);
        printf("  %12.6g %14.6e %14.6e\n", w, a, b);
    }
    gw_hydro_free(h);
    return 0;
}
