/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * power_matrix: mean absorbed power of the seed paper's AUV over significant
 * wave height Hs x peak period Tp (JONSWAP, gamma 3.3) with a chosen
 * flywheel, and the capture width P / J (the width of wave front whose
 * energy flux the device absorbs), with the deep-water energy flux
 * J = rho g^2 Hs^2 Te / (64 pi) [W/m] (gw_sea_energy_flux; Te = energy period).
 *
 * Excitation RAO: the paper gives one number, 9434 N m for its regular wave
 * at 4.31 rad/s, and its hull has no BEM excitation data. By default the RAO
 * is taken flat: |X(w)| = 9434 N m per metre of wave amplitude at every
 * frequency, phase 0 (an assumption, see docs/analysis.md: a real slender
 * hull's pitch moment falls for waves much longer or much shorter than the
 * hull). --rao FILE uses the excitation columns of a BEM CSV instead.
 *
 * Each point is a FULL-model time-domain run (default 300 s, statistics over
 * the last 240 s) of a sea built with gw_sea_wave on the band
 * [0.5, 3] w_p (>= 98.5 % of m0); the PTO is tuned to the peak:
 * k = I_eps w_p^2 and c = H^2/|Z_h(w_p)| (the linear tuned optimum), unless
 * --c is given. The linear frequency-domain power is written beside it.
 *
 * Output (in --out DIR, default power_matrix_out/ in the build tree):
 * power_matrix.csv, power_matrix.dat (the grid by index, for the plot) and,
 * with gnuplot on PATH, power_matrix.png.
 * Usage: power_matrix [--out DIR] [--full] [--rpm R] [--c C] [--rao FILE]
 *                     [--model full|reduced|linear] [--threads N] [--seed S] [--quiet]
 *   (all options with units and defaults: --help)
 */
#include <gyrowec/gyrowec.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gw_example.h"

#define PI 3.14159265358979323846
#define RHO 1025.0
#define GRAV 9.81
#define X_FLAT 9434.0 /* N m per m of wave amplitude (assumption) */

static int quiet;
static size_t done_before, grand_total;

static void progress(void *user, size_t done, size_t total)
{
    (void)user, (void)total;
    if (!quiet)
        fprintf(stderr, "\rpower_matrix: %zu/%zu sea states", done_before + done, grand_total);
}

static void usage(FILE *f, const char *prog)
{
    fprintf(f,
            "usage: %s [--out DIR] [--full] [--rpm R] [--c C] [--rao FILE] [--model full|reduced|linear]\n"
            "       [--threads N] [--seed S] [--quiet]\n"
            "Mean absorbed power and capture width of the paper's AUV over Hs x Tp (JONSWAP gamma 3.3),\n"
            "FULL-model time-domain runs, PTO tuned to the peak (k = I_eps w_p^2, c = H^2/|Z_h(w_p)|).\n"
            "  --out DIR       output folder, created if needed (default: power_matrix_out/ in the build tree):\n"
            "                  power_matrix.csv, power_matrix.dat and, with gnuplot, power_matrix.png\n"
            "  --full          10 Hs (0.25..2.5 m) x 21 Tp (1..6 s), 200 components, 1200 s runs;\n"
            "                  default 5 Hs (0.25..1, 1.5 m) x 8 Tp (1..4 s), 80 components, 300 s runs\n"
            "                  (statistics over the run minus its first 60 s)\n"
            "  --rpm R         flywheel speed [rpm], 1..100000 (default 2400)\n"
            "  --c C           fixed PTO damping [N m s/rad], >= 0 (default: tuned to each Tp)\n"
            "  --rao FILE      excitation RAO from a BEM file's excitation columns [N m/m]\n"
            "                  (default: flat |X| = 9434 N m/m, phase 0)\n"
            "  --model M       gyro model: full (default), reduced or linear\n"
            "  --threads N     worker threads, 0..256 (default 0: online processors)\n"
            "  --seed S        random seed of the sea realisations, integer >= 0 (default 1)\n"
            "  --quiet         no progress on stderr\n"
            "  --help          this text\n",
            prog);
}

int main(int argc, char **argv)
{
    const char *given = NULL, *rao_path = NULL;
    char out[4096];
    int full = 0;
    double rpm = 2400.0, c_fixed = -1.0;
    unsigned threads = 0;
    unsigned long long seed = 1;
    gw_gyro_model model = GW_GYRO_FULL;
    for (int i = 1; i < argc; ++i) {
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        long l;
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            usage(stdout, argv[0]);
            return 0;
        } else if (!strcmp(argv[i], "--out") && v) given = v, ++i;
        else if (!strcmp(argv[i], "--full")) full = 1;
        else if (!strcmp(argv[i], "--rpm") && !gwx_parse_double(v, 1, 1e5, &rpm)) ++i;
        else if (!strcmp(argv[i], "--c") && !gwx_parse_double(v, 0, 1e12, &c_fixed)) ++i;
        else if (!strcmp(argv[i], "--rao") && v) rao_path = v, ++i;
        else if (!strcmp(argv[i], "--threads") && !gwx_parse_long(v, 0, 256, &l)) threads = (unsigned)l, ++i;
        else if (!strcmp(argv[i], "--seed") && !gwx_parse_long(v, 0, 2147483647L, &l))
            seed = (unsigned long long)l, ++i;
        else if (!strcmp(argv[i], "--quiet")) quiet = 1;
        else if (!strcmp(argv[i], "--model") && v &&
                 (!strcmp(v, "full") || !strcmp(v, "reduced") || !strcmp(v, "linear"))) {
            model = !strcmp(v, "linear") ? GW_GYRO_LINEAR : !strcmp(v, "reduced") ? GW_GYRO_REDUCED : GW_GYRO_FULL;
            ++i;
        } else {
            fprintf(stderr, "power_matrix: bad option or value: %s%s%s\n", argv[i], v ? " " : "", v ? v : "");
            usage(stderr, argv[0]);
            return 2;
        }
    }
    if (gwx_out_dir("power_matrix", given, out, sizeof out)) return 1;
    gw_hydro *rao = NULL;
    if (rao_path && gw_hydro_load(rao_path, NULL, &rao) != GW_OK) {
        fprintf(stderr, "cannot read %s\n", rao_path);
        return 1;
    }

    /* the paper's AUV */
    gw_sweep_params p;
    static gw_sim_params sw_sim;
    static gw_hull_params sw_hull;
    static gw_gyro_params sw_gyro;
    static gw_pto_params sw_pto;
    if (gwx_paper_sweep(&p, &sw_sim, &sw_hull, &sw_gyro, &sw_pto) != 0)
        return 1;
    sw_gyro.spin_speed = rpm * 2 * PI / 60;
    sw_gyro.model = model;
    p.k_rule = GW_SWEEP_K_RESONANT;
    p.duration = full ? 1200.0 : 300.0;
    p.window = p.duration - 60.0;
    p.threads = threads;
    p.progress = progress;

    const size_t nh = full ? 10 : 5, nt = full ? 21 : 8, ncomp = full ? 200 : 80;
    double hs[10], tp[21];
    for (size_t i = 0; i < nh; ++i) hs[i] = full ? 0.25 * (double)(i + 1) : (i < 4 ? 0.25 * (double)(i + 1) : 1.5);
    static const double tp_short[8] = {1.0, 1.25, 1.5, 1.75, 2.0, 2.5, 3.0, 4.0};
    for (size_t i = 0; i < nt; ++i) tp[i] = full ? 1.0 + 0.25 * (double)i : tp_short[i];
    grand_total = nh * nt;

    gw_wave_component *comp = malloc(nh * ncomp * sizeof *comp);
    gw_wave *waves = malloc(nh * sizeof *waves);
    double *wd = malloc(nh * sizeof *wd);
    gw_sweep_result *res = malloc(nh * sizeof *res);
    if (res && nh) res[0].struct_size = sizeof *res; /* the array's stride */
    if (!comp || !waves || !wd || !res) return 1;

    char path[4200], dpath[4200];
    snprintf(path, sizeof path, "%s/power_matrix.csv", out);
    snprintf(dpath, sizeof dpath, "%s/power_matrix.dat", out);
    FILE *csv = fopen(path, "w");
    if (!csv) {
        fprintf(stderr, "cannot write %s\n", path);
        return 1;
    }
    fprintf(csv, "hs_m,tp_s,te_s,flux_W_m,mean_power_W,linear_fd_power_W,capture_width_m,"
                 "rms_power_W,peak_power_W,pitch_amp_deg,precession_max_deg,c_Nms_rad,k_Nm_rad,status\n");
    printf("power matrix: %zu Hs x %zu Tp, JONSWAP gamma 3.3, %zu components, %.0f s runs, %.0f rpm\n",
           nh, nt, ncomp, p.duration, rpm);
    printf("mean absorbed power [W] (FULL model, time domain)\n%8s", "Hs\\Tp");
    for (size_t j = 0; j < nt; ++j) printf(" %7.2f", tp[j]);
    printf("\n");
    double *table = malloc(nh * nt * sizeof *table), *cw = malloc(nh * nt * sizeof *cw);
    if (!table || !cw) return 1;

    for (size_t j = 0; j < nt; ++j) {
        const double wp = 2 * PI / tp[j];
        gw_sea_params sp;
        gw_sea_params_init(&sp);
        sp.spectrum = GW_SPECTRUM_JONSWAP;
        sp.gamma = 3.3;
        sp.tp = tp[j];
        sp.components = ncomp;
        sp.omega_min = 0.5 * wp, sp.omega_max = 3.0 * wp;
        for (size_t i = 0; i < nh; ++i) {
            sp.hs = hs[i];
            sp.seed = seed + 1000 * j + i;
            gw_status st = gw_sea_wave(&sp, rao, comp + i * ncomp, ncomp, &waves[i]);
            if (st != GW_OK) {
                fprintf(stderr, "\nsea state Hs %.2f Tp %.2f: %s (is the band inside the RAO data?)\n",
                        hs[i], tp[j], gw_strerror(st));
                return 1;
            }
            if (!rao)
                for (size_t k = 0; k < ncomp; ++k) comp[i * ncomp + k].amplitude *= X_FLAT;
            wd[i] = wp;
        }
        /* tuned PTO at the peak */
        double c = c_fixed;
        if (c < 0) {
            gw_linear_optimum o = {.struct_size = sizeof(gw_linear_optimum)};
            if (gw_linear_optimize(&sw_hull, &sw_gyro, wp, 1.0, INFINITY, &o) != GW_OK) return 1;
            c = o.c_tuned;
        }
        p.damping = &c, p.n_damping = 1;
        p.waves = waves, p.n_waves = nh, p.wave_omega = wd;
        done_before = j * nh;
        gw_status st = gw_sweep_run(&p, res, nh);
        if (st != GW_OK) {
            fprintf(stderr, "\nsweep: %s\n", gw_strerror(st));
            return 1;
        }
        for (size_t i = 0; i < nh; ++i) {
            gw_sea_params s2 = sp;
            s2.hs = hs[i];
            double te = NAN, flux = NAN, fd = NAN;
            gw_pto_params pt = sw_pto;
            pt.stiffness = res[i].stiffness, pt.damping = res[i].damping;
            (void)gw_sea_energy_period(&s2, &te);
            (void)gw_sea_energy_flux(&s2, RHO, GRAV, &flux);
            (void)gw_linear_sea_power(&sw_hull, &sw_gyro, &pt, &waves[i], &fd);
            table[i * nt + j] = res[i].mean_power;
            cw[i * nt + j] = res[i].mean_power / flux;
            fprintf(csv, "%.3f,%.3f,%.4f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.5g,%.5g,%.6g,%.6g,%s\n",
                    hs[i], tp[j], te, flux, res[i].mean_power, fd, res[i].mean_power / flux,
                    res[i].rms_power, res[i].peak_power, res[i].pitch_amp * 180 / PI,
                    res[i].precession_max * 180 / PI, res[i].damping, res[i].stiffness,
                    gw_status_name(res[i].status));
        }
    }
    fclose(csv);
    if (!quiet) fprintf(stderr, "\n");
    for (size_t i = 0; i < nh; ++i) {
        printf("%8.2f", hs[i]);
        for (size_t j = 0; j < nt; ++j) printf(" %7.1f", table[i * nt + j]);
        printf("\n");
    }
    printf("-> %s\n", path);

    /* the grid by index (the Tp and Hs steps are uneven): one cell per point,
       whole cells at the edges, the value printed in each */
    FILE *dat = fopen(dpath, "w");
    if (!dat) {
        fprintf(stderr, "cannot write %s\n", dpath);
        return 1;
    }
    fprintf(dat, "# i_tp i_hs tp_s hs_m mean_power_W capture_width_m\n");
    for (size_t i = 0; i < nh; ++i)
        for (size_t j = 0; j < nt; ++j)
            fprintf(dat, "%zu %zu %.3f %.3f %.6g %.6g\n", j, i, tp[j], hs[i], table[i * nt + j], cw[i * nt + j]);
    fclose(dat);
    if (gwx_have_gnuplot()) {
        FILE *gp = popen("gnuplot", "w");
        if (gp) {
            fprintf(gp, "set terminal pngcairo noenhanced size %d,%d font ',11'\nset output '%s/power_matrix.png'\n"
                        "set multiplot layout 1,2 title "
                        "'Paper AUV, %.0f rpm, JONSWAP gamma 3.3; |X| = %s'\n"
                        "set xlabel 'peak period Tp [s]'\nset ylabel 'significant wave height Hs [m]'\n"
                        "set palette rgb 33,13,10\nunset key\nset tics out\nset lmargin 9\nset rmargin 9\n"
                        "set xrange [-0.5:%zu.5]\nset yrange [-0.5:%zu.5]\n",
                    full ? 1800 : 1300, full ? 700 : 560, out, rpm, rao_path ? rao_path : "9434 N m/m flat",
                    nt - 1, nh - 1);
            fprintf(gp, "set xtics (");
            for (size_t j = 0; j < nt; ++j) fprintf(gp, "%s'%g' %zu", j ? ", " : "", tp[j], j);
            fprintf(gp, ")\nset ytics (");
            for (size_t i = 0; i < nh; ++i) fprintf(gp, "%s'%g' %zu", i ? ", " : "", hs[i], i);
            fprintf(gp, ")\n");
            fprintf(gp, "set title 'mean absorbed power [W]'\nset cblabel 'W'\n"
                        "plot '%s' using 1:2:5 with image, '' using 1:2:(sprintf('%%.%df', $5)) with labels\n"
                        "set title 'capture width P/J [m]'\nset cblabel 'm'\n"
                        "plot '%s' using 1:2:6 with image, '' using 1:2:(sprintf('%%.3f', $6)) with labels\n"
                        "unset multiplot\n",
                    dpath, full ? 0 : 1, dpath);
            if (pclose(gp) == 0) printf("plot: %s/power_matrix.png\n", out);
        }
    }
    free(cw), free(table), free(comp), free(waves), free(wd), free(res);
    gw_hydro_free(rao);
    return 0;
}
