/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * irregular_control: PTO control strategies for the seed paper's gyroscopic
 * AUV in irregular (JONSWAP) seas, judged by mean mechanical PTO power and
 * mean NET electrical power (generator electrical minus spin-motor
 * electrical) under a precession limit and generator ratings
 * (docs/control.md).
 *
 * Plant: the paper's hull (I55 = 5418, G = 176604, Eq. 19 kernel,
 * A_inf = 4453.64), FULL gyro J = 3.07, I = 1.53 held at 2400 rpm, end stop
 * at 85 deg. Losses: generator and spin-motor efficiencies 0.9, spin
 * bearing viscous 6.3e-4 N m s/rad + Coulomb 0.05 N m (about 52 W at
 * 2400 rpm).
 *
 * Excitation (assumption): the paper gives only the regular-wave moment
 * 9434 sin(4.31 t). We take a FLAT excitation RAO |X(w)| = 9434 N m per metre
 * of wave amplitude, phase 0, so that a 1 m amplitude regular wave at
 * 4.31 rad/s gives the paper's 9434 N m at every frequency. (A real hull's
 * |X| varies with w; the paper's waves are far too steep for its size, so
 * the moment is treated as a prescribed input, docs/physics.md section 10.)
 * Sea states: JONSWAP gamma 3.3 from gw_sea_wave (sea.h) with 200 components
 * on [0.5 w_p, 4 w_p].
 *
 * Strategies:
 *   fixed        k = I_eps w_p^2, c = H^2/|Z_h(w_p)| (tuned to Tp, no limits)
 *   tracking     frequency tracking + describing function, no limits
 *   track+limit  tracking + precession limiting at L = 70 deg
 *   track+lim+sat tracking + limiting + ratings T_max = 500 N m, P_max = 3000 W
 *   fixed+lim+sat the fixed PD with the same limiting and ratings
 *   band         tracking with the irregular-sea rule (impedance_band 0.3,
 *                reactive_scale 0.5; docs/control.md section 2), no limits
 *   band+limit   the same with precession limiting at L = 70 deg
 * Each run: 100 s warm-up, then statistics over MEASURE seconds. The runs
 * (strategy x sea x seed, 42 per seed) are independent and shared among
 * --threads POSIX threads (the sweep module cannot run a controller or
 * losses, so the example hands out runs itself); progress goes to stderr.
 * Default: 2 seeds x 200 s (about 30 s on two idle cores); --full: the
 * table of docs/control.md, 3 seeds x 500 s (about 4x longer).
 *
 * Run `irregular_control --help` for the options. Writes DIR/irregular_control.dat
 * (seed-mean net power per strategy and sea) and, when gnuplot is on PATH,
 * DIR/irregular_control.png; DIR defaults to irregular_control_out/ in the
 * build tree (examples/gw_example.h).
 */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gyrowec/gyrowec.h>

#include "gw_example.h"

#define PI 3.14159265358979323846
#define DT 0.01
#define WARMUP 100.0
#define NCOMP 200
#define X_RAO 9434.0        /* |X| [N m/m], flat */
#define LIMIT_DEG 70.0      /* allowed precession */
#define STOP_DEG 85.0       /* mechanical end stop */
#define TMAX 500.0
#define PMAX 3000.0

typedef struct strategy {
    const char *name;
    int tracking, limit, sat, band; /* band: the irregular-sea rule (impedance_band, reactive_scale) */
} strategy;

static const strategy STRATS[] = {
    {"fixed", 0, 0, 0, 0},         {"tracking", 1, 0, 0, 0},      {"track+limit", 1, 1, 0, 0},
    {"track+lim+sat", 1, 1, 1, 0}, {"fixed+lim+sat", 0, 1, 1, 0}, {"band", 1, 0, 0, 1},
    {"band+limit", 1, 1, 0, 1},
};
#define NSTRAT (sizeof STRATS / sizeof STRATS[0])

static const double HS[] = {1.0, 2.0};
static const double TP[] = {1.2, 1.46, 1.8};
#define NHS (sizeof HS / sizeof HS[0])
#define NTP (sizeof TP / sizeof TP[0])

typedef struct result {
    double mean_power, mean_net, max_prec_deg, peak_torque;
} result;

#define MAXSEEDS 16

/* the run list shared by the worker threads */
typedef struct pool {
    const gw_hull_params *hull;
    const gw_gyro_params *gyro;
    const gw_hydro *rao;
    double measure;
    int nseeds, quiet, rc;
    size_t njobs, next, done;
    result (*res)[NHS][NTP][MAXSEEDS];
    pthread_mutex_t mu;
} pool;

static int check(gw_status st, const char *what)
{
    if (st != GW_OK) {
        fprintf(stderr, "irregular_control: %s failed: %s (%s)\n", what, gw_status_name(st), gw_strerror(st));
        return 1;
    }
    return 0;
}

static double hull_impedance(const gw_hull_params *h, const gw_gyro_params *g, double w)
{
    double kre = 0, kim = 0;
    (void)gw_radiation_kernel(&h->radiation, w, &kre, &kim);
    double re = kre + h->linear_damping;
    double im = w * (h->inertia + h->a_inf + g->transverse_inertia + g->gimbal_inertia[1]) + kim - h->restoring / w;
    return hypot(re, im);
}

static int run_one(const gw_hull_params *hull, const gw_gyro_params *gyro, const gw_hydro *rao,
                   const strategy *sg, double hs, double tp, unsigned seed, double measure, result *out)
{
    gw_wave_component comps[NCOMP]; /* per run: runs execute on several threads */
    gw_sea_params sea;
    gw_wave wave;
    gw_sim_params sp;
    gw_control_params cp;
    gw_sim_loss_params lp;
    gw_control *ctrl = NULL;
    gw_sim *s = NULL;
    gw_sim_power p0, p1;
    const double wp = 2 * PI / tp;
    const double ieps = gyro->transverse_inertia + gyro->gimbal_inertia[0];
    const double H = gyro->spin_inertia * gyro->spin_speed;
    size_t nwarm = (size_t)(WARMUP / DT + 0.5), nmeas = (size_t)(measure / DT + 0.5), i;
    int rc = 0;

    gw_sea_params_init(&sea);
    sea.hs = hs;
    sea.tp = tp;
    sea.components = NCOMP;
    sea.seed = seed;
    if (check(gw_sea_wave(&sea, rao, comps, NCOMP, &wave), "gw_sea_wave")) return 1;

    gw_control_params_init(&cp);
    cp.mode = sg->tracking ? GW_CONTROL_TRACKING : GW_CONTROL_FIXED;
    cp.stiffness = ieps * wp * wp;
    cp.damping = H * H / hull_impedance(hull, gyro, wp);
    cp.omega_init = wp;
    if (sg->limit) cp.precession_limit = LIMIT_DEG * PI / 180;
    if (sg->band) {
        cp.impedance_band = 0.3;
        cp.reactive_scale = 0.5;
    }
    if (sg->sat) {
        cp.torque_max = TMAX;
        cp.power_max = PMAX;
    }
    if (check(gw_control_create(&cp, hull, gyro, &ctrl), "gw_control_create")) return 1;

    gw_sim_params_init(&sp);
    sp.dt = DT;
    if (check(gw_sim_create(&sp, hull, gyro, NULL, &wave, &s), "gw_sim_create")) {
        gw_control_free(ctrl);
        return 1;
    }
    gw_sim_loss_params_init(&lp);
    lp.generator_efficiency = 0.9;
    lp.motor_efficiency = 0.9;
    lp.bearing_viscous = 6.3e-4;
    lp.bearing_coulomb = 0.05;
    rc |= check(gw_sim_set_losses(s, &lp), "gw_sim_set_losses");
    rc |= check(gw_sim_set_controller(s, ctrl), "gw_sim_set_controller");
    memset(out, 0, sizeof *out);
    p0.struct_size = p1.struct_size = sizeof(gw_sim_power);
    for (i = 0; i < nwarm + nmeas && !rc; ++i) {
        gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
        if (i == nwarm) rc |= check(gw_sim_get_power(s, &p0), "gw_sim_get_power");
        rc |= check(gw_sim_step(s, 1), "gw_sim_step");
        rc |= check(gw_sim_get_state(s, &x), "gw_sim_get_state");
        out->max_prec_deg = fmax(out->max_prec_deg, fabs(x.precession) * 180 / PI);
        out->peak_torque = fmax(out->peak_torque, fabs(x.pto_torque));
    }
    rc |= check(gw_sim_get_power(s, &p1), "gw_sim_get_power");
    out->mean_power = (p1.pto_energy - p0.pto_energy) / measure;
    out->mean_net = (p1.net_electrical_energy - p0.net_electrical_energy) / measure;
    gw_sim_free(s);
    gw_control_free(ctrl);
    return rc;
}

/* Job k -> (strategy, Hs, Tp, seed); the worker loop of the pool. */
static void *worker(void *arg)
{
    pool *w = arg;
    for (;;) {
        size_t k, a, b, c;
        int sd, rc;
        pthread_mutex_lock(&w->mu);
        k = w->rc ? w->njobs : w->next;
        if (k < w->njobs) w->next++;
        pthread_mutex_unlock(&w->mu);
        if (k >= w->njobs) return NULL;
        sd = (int)(k % (size_t)w->nseeds);
        k /= (size_t)w->nseeds;
        c = k % NTP, k /= NTP;
        b = k % NHS, k /= NHS;
        a = k;
        rc = run_one(w->hull, w->gyro, w->rao, &STRATS[a], HS[b], TP[c], (unsigned)(sd + 1), w->measure,
                     &w->res[a][b][c][sd]);
        pthread_mutex_lock(&w->mu);
        w->rc |= rc;
        w->done++;
        if (!w->quiet)
            fprintf(stderr, "\rirregular_control: %zu/%zu runs", w->done, w->njobs);
        pthread_mutex_unlock(&w->mu);
    }
}

static void plot(const char *dir, const char *dat, const double ylo[NHS], const double yhi[NHS])
{
    char gp[4096], png[4096], cmd[8300];
    FILE *f;
    size_t b;
    if (!gwx_have_gnuplot()) {
        printf("gnuplot not on PATH: no plot\n");
        return;
    }
    if (gwx_fmt(png, sizeof png, "%s/irregular_control.png", dir) ||
        gwx_fmt(gp, sizeof gp, "%s/irregular_control.gp", dir))
        return;
    f = fopen(gp, "w");
    if (!f) return;
    /* one panel per Hs, each on its own scale (Hs = 2 m gives ~6x the power
       of Hs = 1 m: on one axis the Hs = 1 m bars were too small to compare) */
    fprintf(f,
            "set terminal pngcairo size 1300,620 font ',11' noenhanced\nset output '%s'\n"
            "set multiplot layout 1,%d title 'Gyro WEC (paper AUV) in JONSWAP seas: mean NET electrical power "
            "per strategy (seed mean)'\n"
            "set style data histograms\nset style histogram clustered gap 1.5\n"
            "set style fill solid 0.85 border -1\nset boxwidth 0.9\n"
            "set ylabel 'mean net electrical power [W]'\nset xlabel 'peak period Tp [s]'\n"
            "set grid ytics\nset xzeroaxis lt -1 lw 1.5\nset key off\n"
            "set lmargin 10\nset bmargin 5\n",
            png, (int)NHS);
    for (b = 0; b < NHS; ++b) {
        if (b + 1 == NHS)
            fprintf(f, "set key outside right top vertical title 'strategy'\n");
        fprintf(f, "set title 'Hs = %g m'\nset yrange [%g:%g]\n", HS[b], ylo[b], yhi[b]);
        fprintf(f, "plot for [i=2:%d] '%s' index %zu using i:xtic(1) title columnheader(i)\n",
                (int)NSTRAT + 1, dat, b);
    }
    fprintf(f, "unset multiplot\n");
    fclose(f);
    if (gwx_fmt(cmd, sizeof cmd, "gnuplot '%s'", gp)) return;
    if (system(cmd) == 0) printf("plot: %s\n", png);
    else printf("gnuplot failed: no plot\n");
}

static void usage(FILE *f, const char *prog)
{
    fprintf(f,
            "usage: %s [--full] [--seeds N] [--measure S] [--threads N] [--csv] [--out DIR] [--quiet]\n"
            "PTO strategies for the paper's gyro AUV in JONSWAP seas (Hs 1, 2 m x Tp 1.2, 1.46, 1.8 s):\n"
            "mean mechanical and net electrical power (docs/control.md).\n"
            "  --full        the docs table: 3 seeds x 500 s (default 2 seeds x 200 s)\n"
            "  --seeds N     random sea realisations per sea state, 1..%d (default 2; --full 3)\n"
            "  --measure S   statistics window after the %g s warm-up [s], >= 10 (default 200; --full 500)\n"
            "  --threads N   worker threads, 1..256 (default: online processors)\n"
            "  --csv         one CSV line per run on stdout instead of the table:\n"
            "                strategy,hs_m,tp_s,seed,mean_power_W,mean_net_power_W,max_precession_deg,peak_torque_Nm\n"
            "  --out DIR     output folder (default: irregular_control_out/ in the build tree):\n"
            "                irregular_control.dat and, with gnuplot, irregular_control.png\n"
            "  --quiet       no progress on stderr\n"
            "  --help        this text\n",
            prog, MAXSEEDS, WARMUP);
}

int main(int argc, char **argv)
{
    const double num[4] = {6.3731e04, 1.4265e05, 9.8207e04, 0.0};
    const double den[5] = {1.0, 8.1557, 26.2967, 51.6648, 34.5994};
    int csv = 0, nseeds = -1, quiet = 0, rc = 0;
    double measure = -1;
    long threads = sysconf(_SC_NPROCESSORS_ONLN);
    const char *given = NULL;
    char dir[4096];
    gw_radfit *fit = NULL;
    gw_hull_params hull;
    gw_gyro_params g;
    gw_hydro *rao = NULL;
    double om[64], am[64], bd[64], xr[64], xi[64];
    static result res[NSTRAT][NHS][NTP][MAXSEEDS];
    size_t a, b, c, i;
    int sd, full = 0;

    for (i = 1; i < (size_t)argc; ++i) {
        const char *o = argv[i], *v = i + 1 < (size_t)argc ? argv[i + 1] : NULL;
        long l;
        if (!strcmp(o, "--help") || !strcmp(o, "-h")) {
            usage(stdout, argv[0]);
            return 0;
        } else if (!strcmp(o, "--csv")) csv = 1;
        else if (!strcmp(o, "--full")) full = 1;
        else if (!strcmp(o, "--quiet")) quiet = 1;
        else if (!strcmp(o, "--seeds") && !gwx_parse_long(v, 1, MAXSEEDS, &l)) nseeds = (int)l, ++i;
        else if (!strcmp(o, "--measure") && !gwx_parse_double(v, 10, 1e6, &measure)) ++i;
        else if (!strcmp(o, "--threads") && !gwx_parse_long(v, 1, 256, &threads)) ++i;
        else if (!strcmp(o, "--out") && v) given = v, ++i;
        else {
            fprintf(stderr, "irregular_control: bad option or value: %s%s%s\n", o, v ? " " : "", v ? v : "");
            usage(stderr, argv[0]);
            return 2;
        }
    }
    if (nseeds < 0) nseeds = full ? 3 : 2;
    if (measure < 0) measure = full ? 500 : 200;
    if (threads < 1) threads = 1;
    if (threads > 256) threads = 256;
    if (gwx_out_dir("irregular_control", given, dir, sizeof dir)) return 1;

    gw_hull_params_init(&hull);
    hull.inertia = 5418;
    hull.a_inf = 4453.64;
    hull.restoring = 176604;
    if (check(gw_radfit_from_tf(4, num, den, hull.a_inf, &fit), "gw_radfit_from_tf") ||
        check(gw_radfit_state_space(fit, &hull.radiation), "gw_radfit_state_space"))
        return 1;
    /* the RAO object: hydrodynamic columns from the kernel (not used by
     * gw_sea_wave), a flat excitation of 9434 N m/m */
    for (i = 0; i < 64; ++i) {
        om[i] = 0.5 + 29.5 * (double)i / 63;
        if (check(gw_radfit_eval(fit, om[i], &am[i], &bd[i]), "gw_radfit_eval")) return 1;
        xr[i] = X_RAO;
        xi[i] = 0;
    }
    if (check(gw_hydro_create(64, om, am, bd, &rao), "gw_hydro_create") ||
        check(gw_hydro_set_excitation(rao, xr, xi), "gw_hydro_set_excitation"))
        return 1;

    gw_gyro_params_init(&g);
    g.spin_inertia = 3.07;
    g.transverse_inertia = 1.53;
    g.spin_speed = 2400 * 2 * PI / 60;
    g.precession_limit = STOP_DEG * PI / 180;

    {
        pool w;
        pthread_t th[256];
        long t, started = 0;
        memset(&w, 0, sizeof w);
        w.hull = &hull, w.gyro = &g, w.rao = rao, w.measure = measure, w.nseeds = nseeds, w.quiet = quiet;
        w.njobs = NSTRAT * NHS * NTP * (size_t)nseeds;
        w.res = res;
        pthread_mutex_init(&w.mu, NULL);
        if (!quiet)
            fprintf(stderr, "irregular_control: %zu runs of %g s (%d seed(s)) on %ld thread(s)\n", w.njobs,
                    WARMUP + measure, nseeds, threads);
        for (t = 0; t < threads; ++t)
            if (pthread_create(&th[t], NULL, worker, &w) == 0) started++;
        if (started == 0) worker(&w); /* no thread could start: run here */
        for (t = 0; t < started; ++t) pthread_join(th[t], NULL);
        pthread_mutex_destroy(&w.mu);
        if (!quiet) fprintf(stderr, "\n");
        rc = w.rc;
    }
    if (csv && !rc) {
        printf("strategy,hs_m,tp_s,seed,mean_power_W,mean_net_power_W,max_precession_deg,peak_torque_Nm\n");
        for (a = 0; a < NSTRAT; ++a)
            for (b = 0; b < NHS; ++b)
                for (c = 0; c < NTP; ++c)
                    for (sd = 0; sd < nseeds; ++sd) {
                        const result *r = &res[a][b][c][sd];
                        printf("%s,%g,%g,%d,%.2f,%.2f,%.2f,%.2f\n", STRATS[a].name, HS[b], TP[c], sd + 1,
                               r->mean_power, r->mean_net, r->max_prec_deg, r->peak_torque);
                    }
    }
    if (rc) return 1;

    if (!csv) {
        printf("Gyro WEC (paper's AUV) in JONSWAP seas, flat RAO |X| = %g N m/m; %d seed(s), %g s measured "
               "after %g s\n",
               X_RAO, nseeds, measure, WARMUP);
        printf("limit %g deg (end stop %g deg); ratings %g N m, %g W; eta_g = eta_m = 0.9, bearing ~52 W\n",
               LIMIT_DEG, STOP_DEG, TMAX, PMAX);
        printf("%-14s %4s %5s | %9s %9s %9s %9s | %s\n", "strategy", "Hs", "Tp", "P_mech", "P_net",
               "max_eps", "peak_T", "P_net vs fixed");
        printf("%-14s %4s %5s | %9s %9s %9s %9s |\n", "", "[m]", "[s]", "[W]", "[W]", "[deg]", "[N m]");
        for (b = 0; b < NHS; ++b)
            for (c = 0; c < NTP; ++c)
                for (a = 0; a < NSTRAT; ++a) {
                    double pm = 0, pn = 0, me = 0, pt = 0, pf = 0;
                    for (sd = 0; sd < nseeds; ++sd) {
                        const result *r = &res[a][b][c][sd];
                        pm += r->mean_power / nseeds;
                        pn += r->mean_net / nseeds;
                        pf += res[0][b][c][sd].mean_net / nseeds;
                        me = fmax(me, r->max_prec_deg);
                        pt = fmax(pt, r->peak_torque);
                    }
                    printf("%-14s %4.1f %5.2f | %9.1f %9.1f %9.1f %9.1f | %+6.1f %%\n", STRATS[a].name, HS[b],
                           TP[c], pm, pn, me, pt, 100 * (pn / pf - 1));
                }
    }
    {
        char dat[4096];
        FILE *f;
        f = snprintf(dat, sizeof dat, "%s/irregular_control.dat", dir) < (int)sizeof dat ? fopen(dat, "w") : NULL;
        if (f) {
            /* one block per Hs (gnuplot index b), each with its header line */
            for (b = 0; b < NHS; ++b) {
                if (b) fprintf(f, "\n\n");
                fprintf(f, "# Hs = %g m: seed-mean net electrical power [W] per strategy\n\"Tp [s]\"", HS[b]);
                for (a = 0; a < NSTRAT; ++a) fprintf(f, " \"%s\"", STRATS[a].name);
                fprintf(f, "\n");
                for (c = 0; c < NTP; ++c) {
                    fprintf(f, "\"%g\"", TP[c]);
                    for (a = 0; a < NSTRAT; ++a) {
                        double pn = 0;
                        for (sd = 0; sd < nseeds; ++sd) pn += res[a][b][c][sd].mean_net / nseeds;
                        fprintf(f, " %.2f", pn);
                    }
                    fprintf(f, "\n");
                }
            }
            fclose(f);
            if (!csv) {
                /* bars start at 0: each panel's range holds 0 and every bar, 8 % margin */
                double ylo[NHS], yhi[NHS];
                for (b = 0; b < NHS; ++b) {
                    double lo = 0, hi = 0;
                    for (c = 0; c < NTP; ++c)
                        for (a = 0; a < NSTRAT; ++a) {
                            double pn = 0;
                            for (sd = 0; sd < nseeds; ++sd) pn += res[a][b][c][sd].mean_net / nseeds;
                            lo = fmin(lo, pn), hi = fmax(hi, pn);
                        }
                    ylo[b] = lo - 0.08 * (hi - lo), yhi[b] = hi + 0.08 * (hi - lo);
                    if (lo == 0) ylo[b] = 0;
                }
                printf("data: %s\n", dat);
                plot(dir, dat, ylo, yhi);
            }
        }
    }
    gw_hydro_free(rao);
    gw_radfit_free(fit);
    return 0;
}
