/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * fit_radiation: identify a stable, passive radiation kernel K(s) = P(s)/Q(s)
 * from hydrodynamic data, print it (transfer function, poles, A_inf, fit
 * quality, Ogilvie cross-check), and optionally write a CSV of data vs fit
 * and a PNG plot (through gnuplot, when it is on PATH).
 *
 * Usage: fit_radiation FILE [--order-min N] [--order-max N] [--band WMIN WMAX]
 *                           [--ainf auto|known|estimate] [--r2 X] [--iterations N]
 *                           [--no-stability] [--no-passivity] [--verbose]
 *                           [--csv OUT.csv] [--png OUT.png]
 */
#include <gyrowec/gyrowec.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int verbose = 0;

static void print_log(void *user, gw_status s, const char *msg)
{
    (void)user;
    if (verbose || s != GW_OK)
        fprintf(stderr, "  %s %s\n", s == GW_OK ? "." : "!", msg);
}

static void usage(const char *prog)
{
    fprintf(stderr,
            "usage: %s FILE [--order-min N] [--order-max N] [--band WMIN WMAX]\n"
            "       [--ainf auto|known|estimate] [--r2 X] [--iterations N]\n"
            "       [--no-stability] [--no-passivity] [--verbose]\n"
            "       [--csv OUT.csv] [--png OUT.png]\n",
            prog);
}

static void print_poly(const char *name, const double *c, size_t deg)
{
    printf("  %s(s) = ", name);
    int first = 1;
    for (size_t k = 0; k <= deg; ++k) {
        double v = c[k];
        size_t p = deg - k;
        if (v == 0.0)
            continue;
        printf("%s", first ? (v < 0 ? "-" : "") : (v < 0 ? " - " : " + "));
        if (fabs(v) != 1.0 || p == 0)
            printf("%.6g%s", fabs(v), p > 0 ? " " : "");
        if (p == 1)
            printf("s");
        else if (p > 1)
            printf("s^%zu", p);
        first = 0;
    }
    printf("%s\n", first ? "0" : "");
}

static int have_gnuplot(void)
{
    FILE *p = popen("command -v gnuplot >/dev/null 2>&1 && echo yes", "r");
    if (!p)
        return 0;
    char buf[8] = {0};
    int ok = fgets(buf, sizeof(buf), p) != NULL && strncmp(buf, "yes", 3) == 0;
    pclose(p);
    return ok;
}

int main(int argc, char **argv)
{
    if (argc < 2 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        usage(argv[0]);
        return argc < 2 ? 2 : 0;
    }
    const char *file = argv[1], *csv = NULL, *png = NULL;
    gw_radfit_params p;
    gw_radfit_params_init(&p);
    p.log = print_log;
    for (int i = 2; i < argc; ++i) {
        const char *a = argv[i];
        int more = argc - i - 1;
        if (strcmp(a, "--order-min") == 0 && more >= 1) {
            p.order_min = atoi(argv[++i]);
        } else if (strcmp(a, "--order-max") == 0 && more >= 1) {
            p.order_max = atoi(argv[++i]);
        } else if (strcmp(a, "--band") == 0 && more >= 2) {
            p.omega_min = atof(argv[++i]);
            p.omega_max = atof(argv[++i]);
        } else if (strcmp(a, "--ainf") == 0 && more >= 1) {
            const char *m = argv[++i];
            if (strcmp(m, "known") == 0)
                p.ainf_mode = GW_AINF_KNOWN;
            else if (strcmp(m, "estimate") == 0)
                p.ainf_mode = GW_AINF_ESTIMATE;
            else if (strcmp(m, "auto") == 0)
                p.ainf_mode = GW_AINF_AUTO;
            else {
                fprintf(stderr, "--ainf wants auto, known or estimate, not '%s'\n", m);
                return 2;
            }
        } else if (strcmp(a, "--r2") == 0 && more >= 1) {
            p.r2_min = atof(argv[++i]);
        } else if (strcmp(a, "--iterations") == 0 && more >= 1) {
            p.iterations = atoi(argv[++i]);
        } else if (strcmp(a, "--no-stability") == 0) {
            p.enforce_stability = 0;
        } else if (strcmp(a, "--no-passivity") == 0) {
            p.enforce_passivity = 0;
        } else if (strcmp(a, "--verbose") == 0 || strcmp(a, "-v") == 0) {
            verbose = 1;
        } else if (strcmp(a, "--csv") == 0 && more >= 1) {
            csv = argv[++i];
        } else if (strcmp(a, "--png") == 0 && more >= 1) {
            png = argv[++i];
        } else {
            fprintf(stderr, "unknown or incomplete option '%s'\n", a);
            usage(argv[0]);
            return 2;
        }
    }

    gw_hydro_load_params lp;
    gw_hydro_load_params_init(&lp);
    lp.log = print_log;
    gw_hydro *h = NULL;
    gw_status st = gw_hydro_load(file, &lp, &h);
    if (st != GW_OK) {
        fprintf(stderr, "%s: %s (%s)\n", file, gw_strerror(st), gw_status_name(st));
        return 1;
    }
    size_t n = gw_hydro_size(h);
    double w0, w1, tmp, data_ainf;
    (void)gw_hydro_get(h, 0, &w0, &tmp, &tmp);
    (void)gw_hydro_get(h, n - 1, &w1, &tmp, &tmp);
    int has_ainf = gw_hydro_ainf(h, &data_ainf);
    printf("gyrowec %s radiation fit: %s\n", gw_version_string(), file);
    printf("  data        %zu frequencies, %.4g .. %.4g rad/s; A_inf %s\n", n, w0, w1,
           has_ainf ? "given in the file" : "not given");

    gw_radfit *f = NULL;
    st = gw_radfit_identify(h, &p, &f);
    if (st != GW_OK) {
        fprintf(stderr, "identification failed: %s (%s)%s\n", gw_strerror(st),
                gw_status_name(st), verbose ? "" : "; rerun with --verbose for the log");
        gw_hydro_free(h);
        return 1;
    }
    size_t ord = gw_radfit_order(f);
    double num[GW_MAX_RAD_ORDER], den[GW_MAX_RAD_ORDER + 1];
    double pr[GW_MAX_RAD_ORDER], pi[GW_MAX_RAD_ORDER];
    gw_radfit_quality q = {.struct_size = sizeof(gw_radfit_quality)};
    (void)gw_radfit_tf(f, num, den);
    (void)gw_radfit_get_quality(f, &q);
    int mode_known = p.ainf_mode == GW_AINF_KNOWN || (p.ainf_mode == GW_AINF_AUTO && has_ainf);

    printf("\nK(s) = P(s) / Q(s), order %zu\n", ord);
    print_poly("P", num, ord - 1);
    print_poly("Q", den, ord);
    printf("\npoles [rad/s]                          w_n [rad/s]   zeta\n");
    if (gw_radfit_poles(f, pr, pi) == GW_OK) {
        for (size_t i = 0; i < ord; ++i) {
            double wn = hypot(pr[i], pi[i]);
            if (pi[i] < 0.0)
                continue; /* print each pair once */
            if (pi[i] > 0.0)
                printf("  %12.6g %+12.6g j (pair)    %10.4g  %8.4f\n", pr[i], pi[i], wn, -pr[i] / wn);
            else
                printf("  %12.6g  (real)                %10.4g  %8.4f\n", pr[i], wn, 1.0);
        }
    }
    double og = NAN;
    (void)gw_radfit_ogilvie_ainf(h, q.omega_min, q.omega_max, NULL, &og);
    printf("\nA_inf        %.6g kg m^2 (%s)", gw_radfit_ainf(f), mode_known ? "known" : "estimated");
    if (has_ainf && !mode_known)
        printf(", file %.6g (%+.3f %%)", data_ainf,
               100.0 * (gw_radfit_ainf(f) - data_ainf) / data_ainf);
    printf("\n  Ogilvie    %.6g kg m^2 (non-parametric, median over the band)\n", og);
    printf("\nquality on the band %.4g .. %.4g rad/s (%zu points used)\n", q.omega_min,
           q.omega_max, q.points_used);
    printf("  R^2 A      %.5f\n  R^2 B      %.5f\n", q.r2_added_mass, q.r2_damping);
    printf("  max Re(p)  %.4g rad/s (%s)\n", q.max_pole_real,
           q.max_pole_real < 0 ? "stable" : "UNSTABLE");
    printf("  passivity  margin min Re K / max |K| = %.3g on %.3g .. %.3g rad/s (%s)\n",
           q.passivity_margin, 0.01 * q.omega_min, 100.0 * q.omega_max,
           q.passivity_margin >= 0 ? "passive" : "NOT passive");
    printf("  SK iterations at this order: %d\n", q.iterations);
    double k0 = NAN;
    (void)gw_radfit_impulse(f, 0.0, &k0);
    printf("  k(0+)      %.6g N m/rad\n", k0);

    if (csv) {
        FILE *o = fopen(csv, "w");
        if (!o) {
            fprintf(stderr, "cannot write %s\n", csv);
        } else {
            fprintf(o, "# fit_radiation %s: order %zu, A_inf %.9g\n", file, ord, gw_radfit_ainf(f));
            fprintf(o, "omega_rad_s,A_data,B_data,A_fit,B_fit,in_band\n");
            for (size_t i = 0; i < n; ++i) {
                double w, a, b, af, bf;
                (void)gw_hydro_get(h, i, &w, &a, &b);
                (void)gw_radfit_eval(f, w, &af, &bf);
                fprintf(o, "%.9g,%.9g,%.9g,%.9g,%.9g,%d\n", w, a, b, af, bf,
                        w >= q.omega_min && w <= q.omega_max);
            }
            fclose(o);
            printf("\nwrote %s\n", csv);
        }
    }
    if (png) {
        if (!csv) {
            fprintf(stderr, "--png needs --csv (the plot reads it)\n");
        } else if (!have_gnuplot()) {
            fprintf(stderr, "gnuplot not on PATH: no %s\n", png);
        } else {
            FILE *g = popen("gnuplot", "w");
            if (g) {
                fprintf(g, "set terminal pngcairo size 1000,800 noenhanced\n");
                fprintf(g, "set output '%s'\nset datafile separator ','\n", png);
                fprintf(g, "set multiplot layout 2,1 title '%s: order %zu'\n", file, ord);
                fprintf(g, "set logscale x\nset grid\nset key right top\n");
                fprintf(g, "set ylabel 'A [kg m^2]'\n");
                fprintf(g, "plot '%s' skip 2 using 1:2 with points pt 7 ps 0.6 title 'data', "
                           "'' skip 2 using 1:4 with lines lw 2 title 'fit'\n", csv);
                fprintf(g, "set ylabel 'B [N m s]'\nset xlabel 'omega [rad/s]'\n");
                fprintf(g, "plot '%s' skip 2 using 1:3 with points pt 7 ps 0.6 title 'data', "
                           "'' skip 2 using 1:5 with lines lw 2 title 'fit'\n", csv);
                fprintf(g, "unset multiplot\n");
                if (pclose(g) == 0)
                    printf("wrote %s\n", png);
                else
                    fprintf(stderr, "gnuplot failed\n");
            }
        }
    }
    gw_radfit_free(f);
    gw_hydro_free(h);
    return 0;
}
