/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * fit_radiation: identify a stable, passive radiation kernel K(s) = P(s)/Q(s)
 * from hydrodynamic data, print it (transfer function, poles, A_inf, fit
 * quality, Ogilvie cross-check, the data's Kramers-Kronig causality
 * residual), and optionally write a CSV of data vs fit
 * and a PNG plot (through gnuplot, when it is on PATH).
 *
 * With --whole-body, the MIMO fit of the whole body (gw_radfit_identify_body):
 * the pair table, the MIMO passivity margin, per diagonal pair the data's
 * causality residual next to the fit error, and a CSV + PNG of the diagonal
 * terms (data vs fit, dropped points marked) in the --out folder.
 *
 * Usage: fit_radiation FILE [--body N] [--dof I J] [--heading DEG]
 *                           [--whole-body [--dofs LIST] [--out DIR]]
 *                           [--order-min N] [--order-max N] [--band WMIN WMAX]
 *                           [--ainf auto|known|estimate] [--r2 X] [--iterations N]
 *                           [--no-stability] [--no-passivity] [--verbose]
 *                           [--csv OUT.csv] [--png OUT.png]   (see --help)
 */
#include <gyrowec/gyrowec.h>

#include "gw_example.h"
#include "gw_example_mimo.h"

#include <ctype.h>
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

static void usage(FILE *o, const char *prog)
{
    fprintf(o,
            "usage: %s FILE [options]\n"
            "  FILE               hydrodynamic data: CSV, WAMIT, NEMOH, AQWA, Capytaine, BEMIO .h5\n"
            "  Prints the fit (transfer function, poles, A_inf, R2, passivity) and the data's\n"
            "  causality: max |w (A - A_KK)| / max|K| [%%] with its frequency [rad/s] and RMS [%%]\n"
            "  (Kramers-Kronig, gw_radfit_causality, on the fitted band), for the pair or, with\n"
            "  --whole-body, per fitted diagonal pair next to its fit error\n"
            "  --body N           body index, 0-BASED: 0 is the first body (default 0)\n"
            "  --dof I J          DOF pair, 1..6 = surge sway heave roll pitch yaw (default 5 5)\n"
            "  --heading DEG      wave heading [deg] of the excitation read (default: file's first)\n"
            "  --whole-body       MIMO fit of the whole body (gw_radfit_identify_body): every\n"
            "                     significant pair i <= j of the --dofs (K_ij = K_ji), negligible\n"
            "                     pairs (max|K| < 1e-3 of the diagonals) dropped; prints per pair\n"
            "                     order, R2 of A and B, stability, SISO margin; total states,\n"
            "                     MIMO passivity margin (>= 0 = passive), A_inf used; writes\n"
            "                     DIR/whole_body_<file>_b<body>_d<dofs>_diag.csv (one per input\n"
            "                     file, body and DOF set: runs on other cases are kept; omega\n"
            "                     [rad/s]; per diagonal DOF A data\n"
            "                     and fit [kg or kg m^2], B data and fit [N s/m or N m s/rad],\n"
            "                     used flag: 1 fitted, 0 outside the band, -1 dropped by the fit)\n"
            "                     and the same name .png (gnuplot, when on PATH).\n"
            "                     --dof, --heading, --csv, --png are not used\n"
            "  --method M         method of --whole-body: per-pair (each pair its own SISO fit,\n"
            "                     default) or vecfit (one pole set per coupled DOF group,\n"
            "                     relaxed vector fitting; fewer states, see docs/radfit.md)\n"
            "  --dofs LIST        active DOFs of --whole-body: digits 1..6, e.g. 135 or 1,3,5,\n"
            "                     or all (default all)\n"
            "  --out DIR          output folder of --whole-body (default fit_radiation_out/\n"
            "                     under the build tree's examples folder)\n"
            "  --order-min N      lowest order tried (default 2)\n"
            "  --order-max N      highest order tried (default 12)\n"
            "  --band WMIN WMAX   fitting band [rad/s] (default 0 0 = all frequencies)\n"
            "  --ainf MODE        auto|known|estimate: A_inf from the file or fitted (default auto)\n"
            "  --r2 X             R^2 of A and B to accept an order (default 0.99)\n"
            "  --iterations N     Sanathanan-Koerner iterations (default 20)\n"
            "  --no-stability     do not enforce stable poles\n"
            "  --no-passivity     do not enforce a passive kernel\n"
            "  --verbose          print the fit log\n"
            "  --csv OUT.csv      write omega [rad/s], A, B (data and fit, SI) and in-band flags\n"
            "                     (default: no CSV; its folder is created if missing)\n"
            "  --png OUT.png      plot the CSV with gnuplot (needs --csv; default: no plot)\n"
            "  --help             this text\n\n"
            "  BLAS runs one thread unless OPENBLAS_NUM_THREADS (or OMP_NUM_THREADS) is set:\n"
            "  the fits' matrices are small (docs/user-guide.md, section 4)\n",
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

/* The data's Kramers-Kronig residual (gw_radfit_causality) next to the fit
   error of each fitted diagonal pair of a whole-body fit, on the pair's band. */
static void causality_table(const gw_bem *b, size_t body, unsigned dofs, const gw_radfit_mimo *f)
{
    printf("\n  data causality (Kramers-Kronig, gw_radfit_causality; docs/radfit.md): e = w (A - A_KK)\n"
           "  pair  DOF     fit error   data max|e|/max|K|  at [rad/s]  rms      A_inf (KK fit)\n");
    for (int d = 1; d <= 6; ++d) {
        gw_radfit_mimo_pair_report pr = {.struct_size = sizeof pr};
        gw_radfit_quality q = {.struct_size = sizeof q};
        if (!(dofs & (1u << (d - 1))) || gw_radfit_mimo_get_pair_report(f, d, d, &pr) != GW_OK ||
            gw_radfit_mimo_pair_quality(f, d, d, &q) != GW_OK)
            continue;
        gw_hydro *h = NULL;
        gw_radfit_causality_report r = {.struct_size = sizeof r};
        gw_status st = gw_bem_pair(b, body, d, d, NAN, &h);
        if (st == GW_OK)
            st = gw_radfit_causality(h, q.omega_min, q.omega_max, &r, 0, NULL);
        gw_hydro_free(h);
        if (st != GW_OK) {
            printf("  %d%d    %-6s  %8.2f%%   (causality check: %s)\n", d, d, gwx_dof_name[d - 1],
                   100.0 * pr.error, gw_status_name(st));
            continue;
        }
        printf("  %d%d    %-6s  %8.2f%%   %17.2f%%  %10.3f  %6.2f%%  %.6g %s\n", d, d,
               gwx_dof_name[d - 1], 100.0 * pr.error, 100.0 * r.residual_max, r.omega_at_max,
               100.0 * r.residual_rms, r.a_inf, gwx_unit_a(d, d));
    }
    printf("  (no causal model can follow a pair's data closer than about half its max|e|, a heuristic;\n"
           "  the fit error is on the points the fit used, the check takes every point of the band)\n");
}

/* CSV and PNG of the diagonal terms of a whole-body fit. */
static void write_diag(const char *file, const gw_bem *b, size_t body, unsigned dofs,
                       const gw_radfit_mimo *f, const gwx_mimo_log *lg, const char *dir)
{
    size_t n = gw_bem_frequencies(b);
    double *w = malloc(n * sizeof *w), *A = malloc(36 * n * sizeof *A), *B = malloc(36 * n * sizeof *B);
    if (!w || !A || !B || gw_bem_get_omega(b, w) != GW_OK ||
        gw_bem_get_radiation(b, body, body, A, B) != GW_OK) {
        fprintf(stderr, "cannot read the radiation data for the plot\n");
        free(w), free(A), free(B);
        return;
    }
    int diag[6], nd = 0;
    double wlo[6], whi[6];
    for (int d = 0; d < 6; ++d) {
        gw_radfit_quality q = {.struct_size = sizeof q};
        if ((dofs & (1u << d)) && gw_radfit_mimo_pair_quality(f, d + 1, d + 1, &q) == GW_OK) {
            wlo[nd] = q.omega_min;
            whi[nd] = q.omega_max;
            diag[nd++] = d;
        }
    }
    double ai[36];
    (void)gw_radfit_mimo_ainf(f, ai);
    /* outputs named after the input, the body and the DOFs: a run on
       another file or DOF set never overwrites an earlier one; a rerun of
       the same case replaces its own files and says so */
    char csv[4600], png[4600], stem[512], dl[8] = {0};
    const char *bn = strrchr(file, '/');
    bn = bn ? bn + 1 : file;
    for (int d = 0, m = 0; d < 6; ++d)
        if (dofs & (1u << d)) dl[m++] = (char)('1' + d);
    snprintf(stem, sizeof stem, "whole_body_%s_b%zu_d%s", bn, body, dl);
    for (char *c = stem; *c; ++c)
        if (!isalnum((unsigned char)*c) && *c != '_' && *c != '-') *c = '_';
    if (gwx_fmt(csv, sizeof csv, "%s/%s_diag.csv", dir, stem) ||
        gwx_fmt(png, sizeof png, "%s/%s_diag.png", dir, stem))
        return;
    FILE *prev = fopen(csv, "r");
    if (prev) {
        fclose(prev);
        printf("\n  (replacing the files of an earlier run of the same case: %s)\n", csv);
    }
    FILE *o = fopen(csv, "w");
    if (!o) {
        fprintf(stderr, "cannot write %s\n", csv);
        free(w), free(A), free(B);
        return;
    }
    fprintf(o, "# fit_radiation --whole-body %s, body %zu (0-based): diagonal terms, SI; "
               "used: 1 fitted, 0 outside the band, -1 dropped by the fit\n", file, body);
    fprintf(o, "omega_rad_s");
    for (int k = 0; k < nd; ++k) {
        int d = diag[k] + 1;
        fprintf(o, ",A%d%d_data,A%d%d_fit,B%d%d_data,B%d%d_fit,used%d%d", d, d, d, d, d, d, d, d,
                d, d);
    }
    fprintf(o, "\n");
    for (size_t i = 0; i < n; ++i) {
        double re[36], im[36];
        int ok = gw_radfit_mimo_eval(f, w[i], re, im) == GW_OK;
        fprintf(o, "%.9g", w[i]);
        for (int k = 0; k < nd; ++k) {
            size_t e = (size_t)(7 * diag[k]);
            int used = w[i] < wlo[k] || w[i] > whi[k] ? 0 : gwx_mimo_dropped(lg, diag[k], w[i]) ? -1 : 1;
            fprintf(o, ",%.9g,%.9g,%.9g,%.9g,%d", A[36 * i + e], ok ? ai[e] + im[e] / w[i] : NAN,
                    B[36 * i + e], ok ? re[e] : NAN, used);
        }
        fprintf(o, "\n");
    }
    fclose(o);
    printf("\n  wrote %s\n", csv);
    free(w), free(A), free(B);
    if (nd == 0 || !have_gnuplot()) {
        if (nd) printf("  gnuplot not on PATH: no PNG\n");
        return;
    }
    FILE *g = popen("gnuplot", "w");
    if (!g) return;
    fprintf(g, "set terminal pngcairo size 1200,%d noenhanced\n", 60 + 300 * nd);
    fprintf(g, "set output '%s'\nset datafile separator ','\n", png);
    const char *base = strrchr(file, '/');
    base = base ? base + 1 : file;
    fprintf(g, "set multiplot layout %d,2 title 'MIMO fit, %s body %zu: diagonal terms (dots: "
               "data used, open: outside the band, x: dropped by the fit)'\n",
            nd, base, body);
    fprintf(g, "set logscale x\nset grid\nset key bottom left opaque box font ',9'\nset xlabel 'omega [rad/s]'\n");
    for (int k = 0; k < nd; ++k) {
        int d = diag[k] + 1, c = 2 + 5 * k; /* columns A_data, A_fit, B_data, B_fit, used */
        for (int ab = 0; ab < 2; ++ab) {
            int cd = c + 2 * ab, cf = cd + 1, cu = c + 4;
            if (k + ab > 0) fprintf(g, "unset key\n"); /* the markers are in the title and the first key */
            fprintf(g, "set ylabel '%s%d%d (%s) [%s]'\n", ab ? "B" : "A", d, d, gwx_dof_name[d - 1],
                    ab ? gwx_unit_b(d, d) : gwx_unit_a(d, d));
            fprintf(g, "plot '%s' skip 2 using 1:($%d==1?$%d:1/0) with points pt 7 ps 0.6 lc rgb "
                       "'#1f77b4' title 'data', '' skip 2 using 1:($%d==0?$%d:1/0) with points pt 6 "
                       "ps 0.6 lc rgb '#7f7f7f' title 'outside band', '' skip 2 using "
                       "1:($%d==-1?$%d:1/0) with points pt 2 ps 1.2 lc rgb '#d62728' title "
                       "'dropped', '' skip 2 using 1:%d with lines lw 2 lc rgb '#ff7f0e' title 'fit'\n",
                    csv, cu, cd, cu, cd, cu, cd, cf);
        }
    }
    fprintf(g, "unset multiplot\n");
    if (pclose(g) == 0) printf("  wrote %s\n", png);
    else fprintf(stderr, "gnuplot failed\n");
}

/* --whole-body: the MIMO fit of one body, its table, CSV and PNG. */
static int whole_body(const char *file, int body, unsigned dofs, const gw_radfit_params *p0,
                      gw_radfit_method method, const char *outdir)
{
    char dir[4096];
    if (gwx_out_dir("fit_radiation", outdir, dir, sizeof dir) != 0) return 1;
    gw_hydro_load_params lp;
    gw_hydro_load_params_init(&lp);
    lp.log = print_log;
    gw_bem *b = NULL;
    gw_status st = gw_bem_load(file, &lp, &b);
    if (st != GW_OK) {
        fprintf(stderr, "%s: %s (%s)\n", file, gw_strerror(st), gw_status_name(st));
        return 1;
    }
    if ((size_t)body >= gw_bem_bodies(b)) {
        fprintf(stderr, "--body %d: body indices are 0-based; this file has %zu bod%s (0..%zu)\n",
                body, gw_bem_bodies(b), gw_bem_bodies(b) == 1 ? "y" : "ies", gw_bem_bodies(b) - 1);
        gw_bem_free(b);
        return 2;
    }
    gwx_mimo_log lg;
    memset(&lg, 0, sizeof lg);
    lg.verbose = verbose;
    gw_radfit_params p = *p0;
    p.log = gwx_mimo_log_fn;
    p.log_user = &lg;
    printf("gyrowec %s whole-body radiation fit: %s, body %d (0-based), DOFs", gw_version_string(),
           file, body);
    for (int d = 0; d < 6; ++d)
        if (dofs & (1u << d)) printf(" %d", d + 1);
    printf(", r2_min %g, orders %d..%d, method %s\n", p.r2_min, p.order_min, p.order_max,
           method == GW_RADFIT_VECFIT ? "vecfit (shared poles)" : "per-pair");
    gw_radfit_body_params bp;
    gw_radfit_body_params_init(&bp);
    bp.method = method;
    gw_radfit_mimo *f = NULL;
    st = gw_radfit_body_identify(b, (size_t)body, dofs, &p, &bp, &f);
    if (st != GW_OK) {
        fprintf(stderr, "whole-body identification failed: %s (%s)%s\n", gw_strerror(st),
                gw_status_name(st), verbose ? "" : "; rerun with --verbose for the log");
        gw_bem_free(b);
        return 1;
    }
    int ok = gwx_mimo_report(stdout, f, dofs, &lg);
    causality_table(b, (size_t)body, dofs, f);
    write_diag(file, b, (size_t)body, dofs, f, &lg, dir);
    gw_radfit_mimo_free(f);
    gw_bem_free(b);
    return ok ? 0 : 1;
}

int main(int argc, char **argv)
{
    if (argc < 2 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        usage(argc < 2 ? stderr : stdout, argv[0]);
        return argc < 2 ? 2 : 0;
    }
    const char *file = argv[1], *csv = NULL, *png = NULL;
    const char *outdir = NULL;
    unsigned dofs = GW_DOF_ALL;
    int body = 0, di = 5, dj = 5, whole = 0;
    gw_radfit_method method = GW_RADFIT_PER_PAIR;
    double heading = NAN;
    gw_radfit_params p;
    gw_radfit_params_init(&p);
    p.log = print_log;
    gwx_blas_one_thread(); /* unless OPENBLAS_NUM_THREADS is set: gw_example.h */
    for (int i = 2; i < argc; ++i) {
        const char *a = argv[i];
        int more = argc - i - 1;
        if (strcmp(a, "--body") == 0 && more >= 1) {
            if (gwx_arg_int(argv[0], a, argv[++i], &body)) return 2;
        } else if (strcmp(a, "--dof") == 0 && more >= 2) {
            if (gwx_arg_int(argv[0], a, argv[++i], &di) || gwx_arg_int(argv[0], a, argv[++i], &dj))
                return 2;
        } else if (strcmp(a, "--heading") == 0 && more >= 1) {
            if (gwx_arg_double(argv[0], a, argv[++i], &heading)) return 2;
            heading *= 3.14159265358979323846 / 180.0;
        } else if (strcmp(a, "--whole-body") == 0) {
            whole = 1;
        } else if (strcmp(a, "--method") == 0 && more >= 1) {
            const char *m = argv[++i];
            if (strcmp(m, "vecfit") == 0)
                method = GW_RADFIT_VECFIT;
            else if (strcmp(m, "per-pair") == 0)
                method = GW_RADFIT_PER_PAIR;
            else {
                fprintf(stderr, "--method wants per-pair or vecfit, not '%s'\n", m);
                return 2;
            }
        } else if (strcmp(a, "--dofs") == 0 && more >= 1) {
            if (gwx_parse_dofs(argv[++i], &dofs) != 0) {
                fprintf(stderr, "--dofs wants DOF digits 1..6 (e.g. 135) or all, not '%s'\n",
                        argv[i]);
                return 2;
            }
        } else if (strcmp(a, "--out") == 0 && more >= 1) {
            outdir = argv[++i];
        } else if (strcmp(a, "--order-min") == 0 && more >= 1) {
            if (gwx_arg_int(argv[0], a, argv[++i], &p.order_min)) return 2;
        } else if (strcmp(a, "--order-max") == 0 && more >= 1) {
            if (gwx_arg_int(argv[0], a, argv[++i], &p.order_max)) return 2;
        } else if (strcmp(a, "--band") == 0 && more >= 2) {
            if (gwx_arg_double(argv[0], a, argv[++i], &p.omega_min) ||
                gwx_arg_double(argv[0], a, argv[++i], &p.omega_max))
                return 2;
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
            if (gwx_arg_double(argv[0], a, argv[++i], &p.r2_min)) return 2;
        } else if (strcmp(a, "--iterations") == 0 && more >= 1) {
            if (gwx_arg_int(argv[0], a, argv[++i], &p.iterations)) return 2;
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
            usage(stderr, argv[0]);
            return 2;
        }
    }

    if (body < 0) {
        fprintf(stderr, "--body %d: body indices are 0-based (0 = the first body)\n", body);
        return 2;
    }
    if (whole)
        return whole_body(file, body, dofs, &p, method, outdir);
    if (png && !csv) {
        fprintf(stderr, "--png needs --csv (the plot reads it)\n");
        return 2;
    }
    gw_hydro_load_params lp;
    gw_hydro_load_params_init(&lp);
    lp.log = print_log;
    lp.body = body;
    lp.dof_i = di;
    lp.dof_j = dj;
    lp.heading = heading;
    gw_hydro *h = NULL;
    gw_status st = gw_hydro_load(file, &lp, &h);
    if (st != GW_OK) {
        fprintf(stderr, "%s, body %d (0-based), DOF pair (%d,%d): %s (%s)\n", file, body, di, dj,
                gw_strerror(st), gw_status_name(st));
        return 1;
    }
    int rot = (di > 3) + (dj > 3);
    const char *ua = rot == 0 ? "kg" : rot == 1 ? "kg m" : "kg m^2";
    const char *ub = rot == 0 ? "N s/m" : rot == 1 ? "N s" : "N m s/rad";
    size_t n = gw_hydro_size(h);
    double w0, w1, tmp, data_ainf;
    (void)gw_hydro_get(h, 0, &w0, &tmp, &tmp);
    (void)gw_hydro_get(h, n - 1, &w1, &tmp, &tmp);
    int has_ainf = gw_hydro_ainf(h, &data_ainf);
    printf("gyrowec %s radiation fit: %s, body %d (0-based), DOF pair (%d,%d)\n",
           gw_version_string(), file, body, di, dj);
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
    printf("\nA_inf        %.6g %s (%s)", gw_radfit_ainf(f), ua, mode_known ? "known" : "estimated");
    if (has_ainf && !mode_known)
        printf(", file %.6g (%+.3f %%)", data_ainf,
               100.0 * (gw_radfit_ainf(f) - data_ainf) / data_ainf);
    printf("\n  Ogilvie    %.6g %s (non-parametric, median over the band)\n", og, ua);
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
    printf("  k(0+)      %.6g %s/s (impulse response at t = 0+)\n", k0, ub);
    gw_radfit_causality_report cr = {.struct_size = sizeof cr};
    st = gw_radfit_causality(h, q.omega_min, q.omega_max, &cr, 0, NULL);
    if (st == GW_OK)
        printf("  causality  data: max |w (A - A_KK)| = %.2f %% of max|K| at %.4g rad/s, rms %.2f %%\n"
               "             (Kramers-Kronig, gw_radfit_causality; a causal fit's worst error is at\n"
               "             least about half the max, a heuristic; KK A_inf %.6g %s)\n",
               100.0 * cr.residual_max, cr.omega_at_max, 100.0 * cr.residual_rms, cr.a_inf, ua);
    else
        printf("  causality  not checked: %s (%s)\n", gw_strerror(st), gw_status_name(st));

    int rc = 0;
    if (csv) {
        /* the CSV's folder is created, as --out and hydro_info --export-h5 do */
        FILE *o = NULL;
        if (gwx_mkdirs_for(csv) != 0)
            fprintf(stderr, "cannot create the folder of %s: %s\n", csv, strerror(errno));
        else if ((o = fopen(csv, "w")) == NULL)
            fprintf(stderr, "cannot write %s: %s\n", csv, strerror(errno));
        if (!o) {
            rc = 1;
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
    if (png && rc == 0) {
        if (!have_gnuplot()) {
            fprintf(stderr, "gnuplot not on PATH: no %s\n", png);
        } else {
            FILE *g = popen("gnuplot", "w");
            if (g) {
                fprintf(g, "set terminal pngcairo size 1000,800 noenhanced\n");
                fprintf(g, "set output '%s'\nset datafile separator ','\n", png);
                fprintf(g, "set multiplot layout 2,1 title '%s: order %zu'\n", file, ord);
                fprintf(g, "set logscale x\nset grid\nset key right top\n");
                fprintf(g, "set ylabel 'A%d%d [%s]'\n", di, dj, ua);
                fprintf(g, "plot '%s' skip 2 using 1:2 with points pt 7 ps 0.6 title 'data', "
                           "'' skip 2 using 1:4 with lines lw 2 title 'fit'\n", csv);
                fprintf(g, "set ylabel 'B%d%d [%s]'\nset xlabel 'omega [rad/s]'\n", di, dj, ub);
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
    return rc;
}
