/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * hydro_info FILE: what a hydrodynamic data file holds (format, bodies,
 * DOFs, headings, frequency range, A_inf, restoring, excitation) and a short
 * table of its rows; with --fit, the radiation fit of the chosen pair.
 * Usage: hydro_info FILE [--dof I J] [--body N] [--heading DEG] [--fit]
 */
#include <gyrowec/gyrowec.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static void print_log(void *user, gw_status s, const char *msg)
{
    (void)user;
    fprintf(stderr, "%s: %s\n", s == GW_OK ? "note" : "error", msg);
}

int main(int argc, char **argv)
{
    if (argc < 2 || strcmp(argv[1], "--help") == 0) {
        fprintf(stderr, "usage: %s FILE [--dof I J] [--body N] [--heading DEG] [--fit]\n",
                argv[0]);
        return argc < 2 ? 2 : 0;
    }
    gw_hydro_load_params lp;
    gw_hydro_load_params_init(&lp);
    lp.log = print_log;
    int fit = 0;
    for (int i = 2; i < argc; ++i) {
        if (strcmp(argv[i], "--dof") == 0 && i + 2 < argc) {
            lp.dof_i = atoi(argv[i + 1]);
            lp.dof_j = atoi(argv[i + 2]);
            i += 2;
        } else if (strcmp(argv[i], "--body") == 0 && i + 1 < argc) {
            lp.body = atoi(argv[++i]);
        } else if (strcmp(argv[i], "--heading") == 0 && i + 1 < argc) {
            lp.heading = atof(argv[++i]) * M_PI / 180.0;
        } else if (strcmp(argv[i], "--fit") == 0) {
            fit = 1;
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
    printf("  format          %s\n", gw_hydro_source_format(h));
    if (gw_hydro_body_count(h) > 0)
        printf("  bodies          %d (%d DOFs each); reading body %d\n", gw_hydro_body_count(h),
               gw_hydro_dof_count(h), lp.body);
    printf("  DOF pair        (%d,%d)\n", lp.dof_i, lp.dof_j);
    size_t nh = gw_hydro_heading_count(h);
    if (nh > 0) {
        printf("  headings        %zu:", nh);
        for (size_t k = 0; k < nh && k < 12; ++k) {
            double hd;
            if (gw_hydro_heading_get(h, k, &hd) == GW_OK) printf(" %g", hd * 180.0 / M_PI);
        }
        printf("%s deg\n", nh > 12 ? " ..." : "");
    }
    double rho, g, whf, ahf, hdx;
    if (gw_hydro_fluid(h, &rho, &g)) printf("  rho, g          %g kg/m^3, %g m/s^2\n", rho, g);
    printf("  frequencies     %zu, %.6g .. %.6g rad/s\n", n, w0, w1);
    if (gw_hydro_ainf(h, &ainf))
        printf("  A_inf           %.6e\n", ainf);
    else
        printf("  A_inf           not in file (estimate it with gw_radfit, GW_AINF_ESTIMATE)\n");
    if (gw_hydro_restoring(h, &c))
        printf("  restoring       %.6e\n", c);
    else
        printf("  restoring       not in file\n");
    if (gw_hydro_ainf_high_frequency(h, &whf, &ahf))
        printf("  A(%g rad/s)     %.6e  (high-frequency value, not A_inf)\n", whf, ahf);
    if (gw_hydro_excitation_heading(h, &hdx))
        printf("  excitation      yes, heading %g deg\n", hdx * 180.0 / M_PI);
    else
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
    if (fit) {
        gw_radfit_params fp;
        gw_radfit *rf = NULL;
        gw_status fs = gw_radfit_params_init(&fp);
        if (fs == GW_OK) {
            fp.log = print_log;
            fs = gw_radfit_identify(h, &fp, &rf);
        }
        if (fs != GW_OK) {
            printf("\n  radiation fit   failed: %s (%s)\n", gw_strerror(fs), gw_status_name(fs));
        } else {
            gw_radfit_quality q = {.struct_size = sizeof(gw_radfit_quality)};
            printf("\n  radiation fit   order %zu, A_inf %.6e\n", gw_radfit_order(rf),
                   gw_radfit_ainf(rf));
            if (gw_radfit_get_quality(rf, &q) == GW_OK)
                printf("                  R2(A) %.4f, R2(B) %.4f, max Re(pole) %.3g, passivity "
                       "margin %.3g, %zu points on %.4g..%.4g rad/s\n",
                       q.r2_added_mass, q.r2_damping, q.max_pole_real, q.passivity_margin,
                       q.points_used, q.omega_min, q.omega_max);
            gw_radfit_free(rf);
        }
    }
    gw_hydro_free(h);
    return 0;
}
