/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * figure7_sweep: the seed paper's Figure 7, done right. Mean absorbed power
 * of the paper's AUV (hull of Table 3 with the Eq. 19 radiation kernel, the
 * 3.07 / 1.53 kg m^2 flywheel) over PTO damping c and flywheel speed, at four
 * wave frequencies in 1-6 rad/s, with the corrected resonant stiffness
 * k = I_eps w^2 and with the paper's k = J w^2. The excitation is the paper's
 * prescribed moment, 9434 N m at every frequency. Each point is a full
 * nonlinear (FULL model, held spin) time-domain run; the linear theory's
 * power is written beside it.
 *
 * Output (in --out DIR): figure7_resonant.csv, figure7_paper_k.csv (one row
 * per point), figure7_*.dat (gnuplot blocks) and, when gnuplot is on PATH,
 * figure7_resonant.png, figure7_paper_k.png (heat maps) and
 * figure7_curves.png (power against c at 2400 rpm).
 *
 * Usage: figure7_sweep [--out DIR] [--full] [--threads N]
 *                      [--model full|reduced|linear] [--limit DEG] [--quiet]
 *   (all options with units and defaults: --help)
 *   --full   40 x 30 grid, 200 s runs (about 20 s on two cores);
 *            the default is 12 x 8 with 100 s runs (a few seconds).
 *   --limit  gimbal end stop at +-DEG (default: none, the gimbal may tumble).
 * DIR defaults to figure7_sweep_out/ in the build tree (examples/gw_example.h).
 */
#include <gyrowec/gyrowec.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gw_example.h"

#define PI 3.14159265358979323846
#define NW 4

static const double OMEGAS[NW] = {1.5, 3.0, 4.31, 6.0};


static int quiet;
static const char *label;

static void progress(void *user, size_t done, size_t total)
{
    (void)user;
    if (quiet) return;
    if (done == total || done % 16 == 0)
        fprintf(stderr, "\rfigure7 [%s]: %zu/%zu points%s", label, done, total,
                done == total ? "\n" : "");
}

static void usage(FILE *f, const char *prog)
{
    fprintf(f,
            "usage: %s [--out DIR] [--full] [--threads N] [--model full|reduced|linear] [--limit DEG] [--quiet]\n"
            "The seed paper's Figure 7 done right: mean absorbed power of the paper's AUV over PTO damping c\n"
            "and flywheel speed at w = 1.5, 3, 4.31, 6 rad/s (moment 9434 N m), with the resonant\n"
            "k = I_eps w^2 and with the paper's k = J w^2; time-domain runs beside the linear theory.\n"
            "  --out DIR      output folder, created if needed (default: figure7_sweep_out/ in the build tree):\n"
            "                 figure7_resonant.csv, figure7_paper_k.csv, figure7_*.dat and, with gnuplot,\n"
            "                 figure7_resonant.png, figure7_paper_k.png, figure7_curves.png\n"
            "  --full         40 c x 30 speeds, 200 s runs (100 s window); default 12 x 8, 100 s (40 s window)\n"
            "                 c is log-spaced on [2, 400] N m s/rad; speeds in steps of 300 (--full) or 600 rpm\n"
            "  --threads N    worker threads, 0..256 (default 0: online processors)\n"
            "  --model M      gyro model: full (default), reduced or linear\n"
            "  --limit DEG    gimbal end stop at +-DEG [deg], 0..180 (default 0: none, the gimbal may tumble)\n"
            "  --quiet        no progress on stderr\n"
            "  --help         this text\n",
            prog);
}

int main(int argc, char **argv)
{
    const char *given = NULL;
    char out[4096];
    int full = 0;
    unsigned threads = 0;
    double limit_deg = 0.0;
    gw_gyro_model model = GW_GYRO_FULL;
    for (int i = 1; i < argc; ++i) {
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        long l;
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            usage(stdout, argv[0]);
            return 0;
        } else if (!strcmp(argv[i], "--out") && v) given = v, ++i;
        else if (!strcmp(argv[i], "--full")) full = 1;
        else if (!strcmp(argv[i], "--threads") && !gwx_parse_long(v, 0, 256, &l)) threads = (unsigned)l, ++i;
        else if (!strcmp(argv[i], "--limit") && !gwx_parse_double(v, 0, 180, &limit_deg)) ++i;
        else if (!strcmp(argv[i], "--quiet")) quiet = 1;
        else if (!strcmp(argv[i], "--model") && v &&
                 (!strcmp(v, "full") || !strcmp(v, "reduced") || !strcmp(v, "linear"))) {
            model = !strcmp(v, "linear") ? GW_GYRO_LINEAR : !strcmp(v, "reduced") ? GW_GYRO_REDUCED : GW_GYRO_FULL;
            ++i;
        } else {
            fprintf(stderr, "figure7_sweep: bad option or value: %s%s%s\n", argv[i], v ? " " : "", v ? v : "");
            usage(stderr, argv[0]);
            return 2;
        }
    }
    if (gwx_out_dir("figure7_sweep", given, out, sizeof out)) return 1;

    /* grid: c log-spaced, speeds in rpm steps that include the paper's 2400 rpm */
    const size_t nc = full ? 40 : 12, ns = full ? 30 : 8;
    const double rpm_step = full ? 300.0 : 600.0;
    double *cs = malloc(nc * sizeof *cs), *speeds = malloc(ns * sizeof *speeds);
    if (!cs || !speeds) return 1;
    for (size_t i = 0; i < nc; ++i) cs[i] = 2.0 * pow(200.0, (double)i / (double)(nc - 1));
    for (size_t i = 0; i < ns; ++i) speeds[i] = rpm_step * (double)(i + 1) * 2 * PI / 60.0;

    gw_sweep_params p;
    gw_sweep_params_init(&p);
    static gw_sim_params sw_sim;
    static gw_hull_params sw_hull;
    static gw_gyro_params sw_gyro;
    static gw_pto_params sw_pto;
    gw_sim_params_init(&sw_sim);
    gw_hull_params_init(&sw_hull);
    gw_gyro_params_init(&sw_gyro);
    gw_pto_params_init(&sw_pto);
    p.sim = &sw_sim, p.hull = &sw_hull, p.gyro = &sw_gyro, p.pto = &sw_pto;
    if (gwx_paper_hull(&sw_hull) != 0) {
        fprintf(stderr, "cannot build the paper's radiation model\n");
        return 1;
    }
    sw_gyro.spin_inertia = 3.07;      /* J [kg m^2] */
    sw_gyro.transverse_inertia = 1.53; /* I [kg m^2] */
    sw_gyro.model = model;
    if (limit_deg > 0) sw_gyro.precession_limit = limit_deg * PI / 180.0;
    gw_wave_component comp[NW];
    gw_wave waves[NW];
    for (int i = 0; i < NW; ++i) {
        comp[i].amplitude = 9434.0, comp[i].omega = OMEGAS[i], comp[i].phase = -PI / 2;
        waves[i].n = 1, waves[i].components = &comp[i];
    }
    p.waves = waves, p.n_waves = NW;
    p.speeds = speeds, p.n_speeds = ns;
    p.damping = cs, p.n_damping = nc;
    p.duration = full ? 200.0 : 100.0;
    p.window = full ? 100.0 : 40.0;
    p.threads = threads;
    p.progress = progress;

    const gw_sweep_k_rule rules[2] = {GW_SWEEP_K_RESONANT, GW_SWEEP_K_SPIN_INERTIA};
    const char *names[2] = {"resonant", "paper_k"};
    const char *titles[2] = {"k = I_eps w^2 (resonant)", "k = J w^2 (paper)"};
    size_t n = 0;
    if (gw_sweep_check(&p, &n) != GW_OK) return 1;
    gw_sweep_result *res[2] = {malloc(n * sizeof(gw_sweep_result)), malloc(n * sizeof(gw_sweep_result))};
    if (res[0]) res[0][0].struct_size = sizeof(gw_sweep_result); /* the array's stride */
    if (res[1]) res[1][0].struct_size = sizeof(gw_sweep_result);
    if (!res[0] || !res[1]) return 1;
    printf("Figure 7: %zu points per stiffness rule (%zu c x %zu speeds x %d frequencies), %.0f s runs\n",
           n, nc, ns, NW, p.duration);
    for (int r = 0; r < 2; ++r) {
        p.k_rule = rules[r];
        label = names[r];
        gw_status st = gw_sweep_run(&p, res[r], n);
        if (st != GW_OK) {
            fprintf(stderr, "sweep failed: %s\n", gw_strerror(st));
            return 1;
        }
        char path[4200], dpath[4200];
        snprintf(path, sizeof path, "%s/figure7_%s.csv", out, names[r]);
        snprintf(dpath, sizeof dpath, "%s/figure7_%s.dat", out, names[r]);
        FILE *f = fopen(path, "w"), *d = fopen(dpath, "w");
        if (!f || !d) {
            fprintf(stderr, "cannot write %s\n", path);
            return 1;
        }
        fprintf(f, "omega_rad_s,rpm,c_Nms_rad,k_Nm_rad,mean_power_W,rms_power_W,peak_power_W,"
                   "pitch_amp_deg,precession_amp_deg,precession_max_deg,linear_power_W,status\n");
        for (size_t i = 0; i < n; ++i) {
            const gw_sweep_result *x = &res[r][i];
            gw_gyro_params g = sw_gyro;
            gw_pto_params pt = sw_pto;
            gw_linear_result lin = {sizeof(gw_linear_result), NAN, NAN, NAN, NAN};
            g.spin_speed = x->spin_speed, pt.stiffness = x->stiffness, pt.damping = x->damping;
            (void)gw_linear_response(&sw_hull, &g, &pt, x->omega, 9434.0, &lin);
            fprintf(f, "%.4f,%.1f,%.6g,%.6g,%.6g,%.6g,%.6g,%.5g,%.5g,%.5g,%.6g,%s\n", x->omega,
                    x->spin_speed * 60 / (2 * PI), x->damping, x->stiffness, x->mean_power,
                    x->rms_power, x->peak_power, x->pitch_amp * 180 / PI,
                    x->precession_amp * 180 / PI, x->precession_max * 180 / PI, lin.mean_power,
                    gw_status_name(x->status));
            /* gnuplot: one index block per frequency, one scan per speed */
            fprintf(d, "%.6g %.1f %.6g\n", x->damping, x->spin_speed * 60 / (2 * PI), x->mean_power);
            if (x->i_damping + 1 == nc) fprintf(d, "\n");
            if (x->i_damping + 1 == nc && x->i_speed + 1 == ns) fprintf(d, "\n");
        }
        fclose(f);
        fclose(d);
        printf("  %-28s -> %s\n", titles[r], path);
    }

    /* summary: best point per frequency and rule, against the linear bound */
    printf("\n%-8s %-10s %12s %8s %10s %12s %14s\n", "w[rad/s]", "rule", "best P[W]", "rpm",
           "c[Nms]", "eps_max[deg]", "bound[W] (lin)");
    for (int w = 0; w < NW; ++w)
        for (int r = 0; r < 2; ++r) {
            const gw_sweep_result *best = NULL;
            for (size_t i = 0; i < n; ++i) {
                const gw_sweep_result *x = &res[r][i];
                if (x->i_wave != (size_t)w || x->status != GW_OK) continue;
                if (!best || x->mean_power > best->mean_power) best = x;
            }
            gw_linear_optimum o = {.struct_size = sizeof(gw_linear_optimum)};
            gw_gyro_params g = sw_gyro;
            g.spin_speed = 2400 * 2 * PI / 60;
            double bound = NAN;
            if (gw_linear_optimize(&sw_hull, &g, OMEGAS[w], 9434.0, INFINITY, &o) == GW_OK)
                bound = o.power_bound;
            if (best)
                printf("%-8.2f %-10s %12.1f %8.0f %10.3g %12.1f %14.1f\n", OMEGAS[w], names[r],
                       best->mean_power, best->spin_speed * 60 / (2 * PI), best->damping,
                       best->precession_max * 180 / PI, bound);
        }

    if (gwx_have_gnuplot()) {
        FILE *gp = popen("gnuplot", "w");
        if (gp) {
            for (int r = 0; r < 2; ++r) {
                fprintf(gp, "set terminal pngcairo noenhanced size 1200,900\nset output '%s/figure7_%s.png'\n",
                        out, names[r]);
                fprintf(gp, "set multiplot layout 2,2 title 'Mean absorbed power [W], %s, FULL model'\n",
                        titles[r]);
                /* margins wide enough for the y label and the colour-bar label; axes
                   tight to the grid (no empty band around the data) */
                fprintf(gp, "set view map\nset logscale x\nset xlabel 'PTO damping c [N m s/rad]'\n"
                            "set ylabel 'flywheel speed [rpm]'\nset palette rgb 33,13,10\nunset key\n"
                            "set lmargin 12\nset rmargin 11\nset autoscale xfix\nset autoscale yfix\n"
                            "set cblabel 'mean power [W]'\nset format x '%%g'\n");
                for (int w = 0; w < NW; ++w)
                    fprintf(gp, "set title 'w = %.2f rad/s'\nsplot '%s/figure7_%s.dat' index %d "
                                "using 1:2:3 with pm3d\n", OMEGAS[w], out, names[r], w);
                fprintf(gp, "unset multiplot\nunset view\nunset logscale\nunset cblabel\n"
                            "set lmargin -1\nset rmargin -1\nset autoscale x\nset autoscale y\n");
            }
            /* curves at 2400 rpm from the CSVs */
            fprintf(gp, "set terminal pngcairo noenhanced size 1000,700\nset output '%s/figure7_curves.png'\n"
                        "set datafile separator ','\nset logscale x\nset key outside right\nset format x '%%g'\n"
                        "set xrange [1.5:500]\nset grid\n"
                        "set xlabel 'PTO damping c [N m s/rad]'\nset ylabel 'mean power [W]'\n"
                        "set title 'Mean power at 2400 rpm: resonant k (solid) vs paper k (dashed)'\n",
                    out);
            fprintf(gp, "plot ");
            for (int w = 0; w < NW; ++w) {
                fprintf(gp, "%s'%s/figure7_resonant.csv' using ($2==2400 && abs($1-%.4f)<1e-3 ? $3 : 1/0):5 "
                            "with linespoints lc %d dt 1 title 'w=%.2f resonant', "
                            "'%s/figure7_paper_k.csv' using ($2==2400 && abs($1-%.4f)<1e-3 ? $3 : 1/0):5 "
                            "with linespoints lc %d dt 2 title 'w=%.2f paper k'",
                        w ? ", " : "", out, OMEGAS[w], w + 1, OMEGAS[w], out, OMEGAS[w], w + 1,
                        OMEGAS[w]);
            }
            fprintf(gp, "\n");
            if (pclose(gp) == 0) printf("\nplots: %s/figure7_resonant.png, figure7_paper_k.png, figure7_curves.png\n", out);
        }
    }
    free(res[0]), free(res[1]), free(cs), free(speeds);
    return 0;
}
