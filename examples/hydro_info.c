/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * hydro_info FILE: what a hydrodynamic data file holds (format, every body,
 * the DOF pairs present, headings, frequency range, A_inf, restoring,
 * excitation, fluid) and the rows of one DOF pair with units; with --fit,
 * the radiation fit of that pair. Prints to stdout only (no files).
 */
#include <gyrowec/gyrowec.h>
#include <gyrowec/bem.h>

#include "gw_example.h"
#include "gw_example_mimo.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const char *const dof_name[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

static void print_log(void *user, gw_status s, const char *msg)
{
    (void)user;
    fprintf(stderr, "%s: %s\n", s == GW_OK ? "note" : "error", msg);
}

static void usage(const char *prog)
{
    printf("usage: %s FILE [options]\n"
           "  FILE              CSV, WAMIT .out/.1, NEMOH folder (or a file in it), AQWA\n"
           "                    .AH1/.LIS, Capytaine .nc or WEC-Sim BEMIO .h5\n"
           "  --body N          body index, 0-BASED: 0 is the first body (default 0)\n"
           "  --dof I J         DOF pair, 1..6 = surge sway heave roll pitch yaw (default 5 5)\n"
           "  --heading DEG     wave heading of the excitation [deg] (default: the file's first)\n"
           "  --rows N          rows of the table (default 0 = all; elided rows are counted)\n"
           "  --fit             fit a radiation kernel K(s) to the pair\n"
           "  --band WMIN WMAX  fitting band [rad/s] (default: all frequencies)\n"
           "  --ainf MODE       auto|known|estimate: A_inf for the fit (default auto)\n"
           "  --whole-body      MIMO fit of the whole body (gw_radfit_identify_body): every\n"
           "                    significant pair i <= j of the --dofs, reciprocity K_ij = K_ji;\n"
           "                    prints per pair: fitted or dropped (negligible: max|K| < 1e-3 of\n"
           "                    the diagonals), order, R2 of A and B, stability, SISO margin;\n"
           "                    then total states, the MIMO passivity margin (>= 0 = passive)\n"
           "                    and the A_inf matrix used [kg, kg m, kg m^2]. Uses --band,\n"
           "                    --ainf, --r2; --verbose prints the fit log\n"
           "  --dofs LIST       active DOFs of --whole-body: digits 1..6, e.g. 135 or 1,3,5,\n"
           "                    or all (default all)\n"
           "  --r2 X            R^2 of A and B to accept an order (default 0.99)\n"
           "  --verbose         print the fit log (stderr)\n"
           "  --export-h5 FILE  write the whole file as a WEC-Sim BEMIO .h5 (scaled = 0,\n"
           "                    A/rho, B/(rho w), X and C/(rho g), the radiation IRF K/rho\n"
           "                    over 0..100 s) at FILE, its folder created if missing\n"
           "                    (default: no export; needs a build with libhdf5)\n"
           "  --geometry N GX GY GZ BX BY BZ V\n"
           "                    for --export-h5: body N (0-based) has its centre of gravity\n"
           "                    at (GX,GY,GZ) [m], of buoyancy at (BX,BY,BZ) [m] and displaced\n"
           "                    volume V [m^3] (WEC-Sim's buoyancy rho g V); repeat per body.\n"
           "                    Default: zeros, marked as placeholders (set them in WEC-Sim)\n"
           "  --help            this text\n",
           prog);
}

/* Units of A, B, X, C for DOFs i, j (1..6). */
static const char *unit_a(int i, int j)
{
    int r = (i > 3) + (j > 3);
    return r == 0 ? "kg" : r == 1 ? "kg m" : "kg m^2";
}
static const char *unit_b(int i, int j)
{
    int r = (i > 3) + (j > 3);
    return r == 0 ? "N s/m" : r == 1 ? "N s" : "N m s/rad";
}
static const char *unit_x(int i) { return i > 3 ? "N m/m" : "N/m"; }
static const char *unit_c(int i, int j)
{
    int r = (i > 3) + (j > 3);
    return r == 0 ? "N/m" : r == 1 ? "N/rad" : "N m/rad";
}

typedef struct opts {
    int body, di, dj, fit, whole, verbose;
    const char *export_h5;
    int ngeo;               /* --geometry given for bodies 0..ngeo-1 (some) */
    int geo_body[64];
    double geo[64][7];
    unsigned dofs;
    double heading_deg;
    size_t rows;
    gw_radfit_params fp;
} opts;

static int parse(int argc, char **argv, opts *o)
{
    o->body = 0;
    o->di = o->dj = 5;
    o->heading_deg = NAN;
    o->rows = 0;
    o->dofs = GW_DOF_ALL;
    gw_radfit_params_init(&o->fp);
    o->fp.log = print_log;
    for (int i = 2; i < argc; ++i) {
        const char *a = argv[i];
        int more = argc - i - 1;
        if (strcmp(a, "--dof") == 0 && more >= 2) {
            if (gwx_arg_int(argv[0], a, argv[i + 1], &o->di) || gwx_arg_int(argv[0], a, argv[i + 2], &o->dj))
                return 0;
            i += 2;
        } else if (strcmp(a, "--body") == 0 && more >= 1) {
            if (gwx_arg_int(argv[0], a, argv[++i], &o->body)) return 0;
        } else if (strcmp(a, "--heading") == 0 && more >= 1) {
            if (gwx_arg_double(argv[0], a, argv[++i], &o->heading_deg)) return 0;
        } else if (strcmp(a, "--rows") == 0 && more >= 1) {
            unsigned r;
            if (gwx_arg_uint(argv[0], a, argv[++i], 1000000000u, &r)) return 0;
            o->rows = r;
        } else if (strcmp(a, "--fit") == 0) {
            o->fit = 1;
        } else if (strcmp(a, "--whole-body") == 0) {
            o->whole = 1;
        } else if (strcmp(a, "--dofs") == 0 && more >= 1) {
            if (gwx_parse_dofs(argv[++i], &o->dofs) != 0) {
                fprintf(stderr, "--dofs wants DOF digits 1..6 (e.g. 135) or all, not '%s'\n",
                        argv[i]);
                return 0;
            }
        } else if (strcmp(a, "--r2") == 0 && more >= 1) {
            if (gwx_arg_double(argv[0], a, argv[++i], &o->fp.r2_min)) return 0;
        } else if (strcmp(a, "--geometry") == 0 && more >= 8) {
            if (o->ngeo >= 64) {
                fprintf(stderr, "--geometry: at most 64 bodies\n");
                return 0;
            }
            if (gwx_arg_int(argv[0], a, argv[++i], &o->geo_body[o->ngeo])) return 0;
            for (int q = 0; q < 7; ++q)
                if (gwx_arg_double(argv[0], a, argv[++i], &o->geo[o->ngeo][q])) return 0;
            o->ngeo++;
        } else if (strcmp(a, "--export-h5") == 0 && more >= 1) {
            o->export_h5 = argv[++i];
        } else if (strcmp(a, "--verbose") == 0) {
            o->verbose = 1;
        } else if (strcmp(a, "--band") == 0 && more >= 2) {
            if (gwx_arg_double(argv[0], a, argv[++i], &o->fp.omega_min) ||
                gwx_arg_double(argv[0], a, argv[++i], &o->fp.omega_max))
                return 0;
            o->fit = 1;
        } else if (strcmp(a, "--ainf") == 0 && more >= 1) {
            const char *m = argv[++i];
            o->fp.ainf_mode = strcmp(m, "known") == 0      ? GW_AINF_KNOWN
                              : strcmp(m, "estimate") == 0 ? GW_AINF_ESTIMATE
                                                           : GW_AINF_AUTO;
            if (strcmp(m, "known") && strcmp(m, "estimate") && strcmp(m, "auto")) {
                fprintf(stderr, "--ainf wants auto, known or estimate, not '%s'\n", m);
                return 0;
            }
        } else {
            fprintf(stderr, "unknown or incomplete option '%s' (see --help)\n", a);
            return 0;
        }
    }
    return 1;
}

/* Bodies, the DOF pairs each holds, headings, fluid. */
static void overview(const char *file, const gw_bem *b)
{
    size_t nb = gw_bem_bodies(b), n = gw_bem_frequencies(b), nh = gw_bem_headings(b);
    double *w = malloc(n * sizeof *w), *A = malloc(36 * n * sizeof *A);
    double *xr = malloc(6 * n * sizeof *xr), *xi = malloc(6 * n * sizeof *xi);
    if (!w || !A || !xr || !xi) exit(1);
    gw_bem_get_omega(b, w);
    printf("gyrowec %s: %s\n", gw_version_string(), file);
    printf("  bodies          %zu (indices 0..%zu; --body is 0-based)\n", nb, nb - 1);
    const char *fmt = NULL, *wr = NULL, *ver = NULL, *sol = NULL, *basis = NULL, *nm = NULL;
    int rs = 0;
    gw_bem_get_format(b, &fmt);
    printf("  format          %s\n", fmt);
    if (gw_bem_get_writer(b, &wr, &ver) == GW_OK)
        printf("  written by      %s%s%s\n", wr[0] ? wr : "(not stated)", ver[0] ? " version " : "",
               ver);
    if (gw_bem_get_solver(b, &sol) == GW_OK) printf("  BEM solver      %s\n", sol);
    gw_bem_get_rescaled(b, &rs, &basis);
    printf("  values          %s (%s)\n", rs ? "normalised in the file, scaled to SI" : "SI as stored",
           basis);
    for (size_t k = 0; k < nb; ++k)
        if (gw_bem_get_body_name(b, k, &nm) == GW_OK) printf("  body %zu name     %s\n", k, nm);
    printf("  frequencies     %zu, %.6g .. %.6g rad/s\n", n, w[0], w[n - 1]);
    if (nh > 0) {
        printf("  headings        %zu:", nh);
        for (size_t k = 0; k < nh; ++k) {
            double beta;
            if (gw_bem_get_heading(b, k, &beta) == GW_OK) printf(" %g", beta * 180.0 / M_PI);
        }
        printf(" deg\n");
    } else {
        printf("  headings        none (no excitation in the file)\n");
    }
    double rho, g, depth;
    if (gw_bem_get_fluid(b, &rho, &g, &depth) == GW_OK)
    {
        char dtxt[48];
        if (isinf(depth)) snprintf(dtxt, sizeof dtxt, "infinite (deep water)");
        else if (isnan(depth)) snprintf(dtxt, sizeof dtxt, "not stated");
        else snprintf(dtxt, sizeof dtxt, "%.6g m", depth);
        printf("  fluid           rho %g kg/m^3, g %g m/s^2, depth %s\n", rho, g, dtxt);
    }
    for (size_t k = 0; k < nb; ++k) {
        double C[36], ai[36];
        gw_bem_get_radiation(b, k, k, A, NULL);
        printf("  body %zu         radiation pairs (i,j) with data:", k);
        int any = 0;
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) {
                int nz = 0;
                for (size_t f = 0; f < n && !nz; ++f) nz = A[36 * f + 6 * i + j] != 0.0;
                if (nz) printf(" %d%d", i + 1, j + 1), any = 1;
            }
        printf("%s\n", any ? "" : " none");
        printf("                  A_inf %s, restoring %s, excitation %s\n",
               gw_bem_get_ainf(b, k, k, ai) == GW_OK ? "given" : "not given",
               gw_bem_get_restoring(b, k, C) == GW_OK ? "given" : "not given",
               nh > 0 && gw_bem_get_excitation(b, k, 0, xr, xi) == GW_OK ? "given" : "none");
    }
    free(w);
    free(A);
    free(xr);
    free(xi);
}

static void table(const gw_hydro *h, const opts *o)
{
    size_t n = gw_hydro_size(h);
    int hx = gw_hydro_has_excitation(h);
    size_t shown = o->rows == 0 || o->rows >= n ? n : o->rows;
    size_t step = shown == n ? 1 : (n + shown - 1) / shown;
    char ua[32], ub[32], ux[32];
    snprintf(ua, sizeof ua, "A%d%d [%s]", o->di, o->dj, unit_a(o->di, o->dj));
    snprintf(ub, sizeof ub, "B%d%d [%s]", o->di, o->dj, unit_b(o->di, o->dj));
    snprintf(ux, sizeof ux, "|X%d| [%s]", o->di, unit_x(o->di));
    printf("\n  %14s %16s %18s", "omega [rad/s]", ua, ub);
    if (hx) printf(" %16s %14s", ux, "arg X [deg]");
    printf("\n");
    size_t printed = 0;
    for (size_t i = 0; i < n; i += step) {
        double w, a, b, xr = 0, xi = 0;
        (void)gw_hydro_get(h, i, &w, &a, &b);
        printf("  %14.6g %16.6e %18.6e", w, a, b);
        if (hx) {
            (void)gw_hydro_get_excitation(h, i, &xr, &xi);
            printf(" %16.6e %14.2f", hypot(xr, xi), atan2(xi, xr) * 180.0 / M_PI);
        }
        printf("\n");
        ++printed;
    }
    if (printed < n)
        printf("  (%zu of %zu rows shown, every %zu-th; --rows 0 shows all)\n", printed, n, step);
    else
        printf("  (all %zu rows)\n", n);
}

static void pair_summary(const gw_hydro *h, const opts *o)
{
    double ainf, c, whf, ahf, hdx;
    printf("\n  body %d (0-based), DOF pair (%d,%d) = %s-%s, format %s\n", o->body, o->di, o->dj,
           dof_name[o->di - 1], dof_name[o->dj - 1], gw_hydro_source_format(h));
    if (gw_hydro_ainf(h, &ainf)) printf("  A_inf           %.6e %s\n", ainf, unit_a(o->di, o->dj));
    else printf("  A_inf           not in file (estimate it with --fit --ainf estimate)\n");
    if (gw_hydro_restoring(h, &c)) printf("  restoring       %.6e %s\n", c, unit_c(o->di, o->dj));
    else printf("  restoring       not in file\n");
    if (gw_hydro_ainf_high_frequency(h, &whf, &ahf))
        printf("  A(%g rad/s)     %.6e %s (high-frequency value, not A_inf)\n", whf, ahf,
               unit_a(o->di, o->dj));
    if (gw_hydro_excitation_heading(h, &hdx))
        printf("  excitation      heading %g deg, per metre of wave amplitude, e^{+iwt}\n",
               hdx * 180.0 / M_PI);
    double bmin = 0;
    for (size_t i = 0; i < gw_hydro_size(h); ++i) {
        double w, a, b;
        (void)gw_hydro_get(h, i, &w, &a, &b);
        if (b < bmin) bmin = b;
    }
    if (bmin < 0 && o->di == o->dj)
        printf("  min B           %.6e %s (negative diagonal damping: check the data)\n", bmin,
               unit_b(o->di, o->dj));
}

static void fit(const gw_hydro *h, const opts *o)
{
    gw_radfit *rf = NULL;
    gw_status fs = gw_radfit_identify(h, &o->fp, &rf);
    if (fs != GW_OK) {
        printf("\n  radiation fit   failed: %s (%s)\n", gw_strerror(fs), gw_status_name(fs));
        return;
    }
    gw_radfit_quality q = {.struct_size = sizeof q};
    printf("\n  radiation fit   order %zu, A_inf %.6e %s\n", gw_radfit_order(rf),
           gw_radfit_ainf(rf), unit_a(o->di, o->dj));
    if (gw_radfit_get_quality(rf, &q) == GW_OK)
        printf("                  R2(A) %.4f, R2(B) %.4f, max Re(pole) %.3g rad/s, passivity "
               "margin %.3g, %zu points on %.4g..%.4g rad/s\n",
               q.r2_added_mass, q.r2_damping, q.max_pole_real, q.passivity_margin,
               q.points_used, q.omega_min, q.omega_max);
    gw_radfit_free(rf);
}

/* --whole-body: the MIMO fit of the body and its pair table. */
static int whole_body(const gw_bem *b, const opts *o)
{
    gwx_mimo_log lg;
    memset(&lg, 0, sizeof lg);
    lg.verbose = o->verbose;
    gw_radfit_params p = o->fp;
    p.log = gwx_mimo_log_fn;
    p.log_user = &lg;
    printf("\n  whole-body fit  body %d (0-based), DOFs", o->body);
    for (int d = 0; d < 6; ++d)
        if (o->dofs & (1u << d)) printf(" %d", d + 1);
    printf(" (gw_radfit_identify_body, r2_min %g)\n", p.r2_min);
    gw_radfit_mimo *f = NULL;
    gw_status st = gw_radfit_identify_body(b, (size_t)o->body, o->dofs, &p, &f);
    if (st != GW_OK) {
        printf("  whole-body fit  failed: %s (%s)%s\n", gw_strerror(st), gw_status_name(st),
               o->verbose ? "" : "; rerun with --verbose for the log");
        return 1;
    }
    int ok = gwx_mimo_report(stdout, f, o->dofs, &lg);
    gw_radfit_mimo_free(f);
    return ok ? 0 : 1;
}

int main(int argc, char **argv)
{
    if (argc < 2 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        usage(argv[0]);
        return argc < 2 ? 2 : 0;
    }
    opts o;
    memset(&o, 0, sizeof o);
    if (!parse(argc, argv, &o)) return 2;
    gw_hydro_load_params lp;
    gw_hydro_load_params_init(&lp);
    lp.log = print_log;
    gw_bem *b = NULL;
    gw_status st = gw_bem_load(argv[1], &lp, &b);
    if (st != GW_OK) {
        fprintf(stderr, "%s: %s (%s)\n", argv[1], gw_strerror(st), gw_status_name(st));
        return 1;
    }
    overview(argv[1], b);
    if (o.export_h5) {
        if (gwx_mkdirs_for(o.export_h5) != 0)
            fprintf(stderr, "--export-h5: cannot create the folder of %s: %s\n", o.export_h5, strerror(errno));
        size_t nbb = gw_bem_bodies(b);
        double *cg = calloc(3 * nbb, sizeof *cg), *cb = calloc(3 * nbb, sizeof *cb),
               *vol = calloc(nbb, sizeof *vol);
        if (!cg || !cb || !vol) exit(1);
        for (int q = 0; q < o.ngeo; ++q) {
            int k = o.geo_body[q];
            if (k < 0 || (size_t)k >= nbb) {
                fprintf(stderr, "--geometry %d: body indices are 0-based; this file has %zu\n", k,
                        nbb);
                gw_bem_free(b);
                return 2;
            }
            for (int c = 0; c < 3; ++c) cg[3 * k + c] = o.geo[q][c], cb[3 * k + c] = o.geo[q][3 + c];
            vol[k] = o.geo[q][6];
        }
        st = o.ngeo ? gw_bem_write_h5_bodies(b, o.export_h5, cg, cb, vol)
                    : gw_bem_write_h5(b, o.export_h5);
        free(cg);
        free(cb);
        free(vol);
        if (st != GW_OK) {
            fprintf(stderr, "--export-h5 %s: %s (%s)%s\n", o.export_h5, gw_strerror(st),
                    gw_status_name(st),
                    st == GW_EUNSUP ? ": this gyrowec was built without libhdf5" : "");
            gw_bem_free(b);
            return 1;
        }
        printf("  exported        %s (WEC-Sim BEMIO .h5, scaled = 0)\n", o.export_h5);
    }
    if (o.body < 0 || (size_t)o.body >= gw_bem_bodies(b)) {
        fprintf(stderr, "--body %d: body indices are 0-based; this file has %zu bod%s (0..%zu)\n",
                o.body, gw_bem_bodies(b), gw_bem_bodies(b) == 1 ? "y" : "ies",
                gw_bem_bodies(b) - 1);
        gw_bem_free(b);
        return 2;
    }
    if (o.di < 1 || o.di > 6 || o.dj < 1 || o.dj > 6) {
        fprintf(stderr, "--dof %d %d: DOFs are 1..6 (surge sway heave roll pitch yaw)\n", o.di,
                o.dj);
        gw_bem_free(b);
        return 2;
    }
    gw_hydro *h = NULL;
    double hd = isnan(o.heading_deg) ? NAN : o.heading_deg * M_PI / 180.0;
    st = gw_bem_pair(b, (size_t)o.body, o.di, o.dj, hd, &h);
    if (st != GW_OK) {
        fprintf(stderr, "body %d (0-based), DOF pair (%d,%d)%s: not in the file (%s)\n", o.body,
                o.di, o.dj, isnan(hd) ? "" : " at that heading", gw_strerror(st));
        if (!o.whole) {
            gw_bem_free(b);
            return 1;
        }
    } else {
        pair_summary(h, &o);
        table(h, &o);
        if (o.fit) fit(h, &o);
    }
    int rc = 0;
    if (o.whole) rc = whole_body(b, &o);
    gw_hydro_free(h);
    gw_bem_free(b);
    return rc;
}
