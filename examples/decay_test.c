/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * decay_test: identify a free-decay test (gw_decay_identify) and use the
 * result in the paper's case.
 *
 * 1. A synthetic pitch decay of the paper's hull (I_tot = I_h + A_inf, C = G)
 *    with a known linear damping b1 (by default the radiation damping
 *    B(omega_n) of the paper's kernel plus an extra b_v) and quadratic damping
 *    b2, released from x0, with Gaussian noise and a mean offset, integrated
 *    here by RK4 at 1e-4 s and sampled at --rate (or a measured series read
 *    from --in FILE with gw_timeseries_load);
 * 2. gw_decay_identify: identified vs true, with standard errors and r2;
 * 3. the paper's case (9434 N m at 4.31 rad/s, the tuned PTO) with the
 *    identified drag: b_v = b1 - B(omega_n) (the radiation damping is already
 *    in the hull model) and b_q = b2, by the equivalent linearisation
 *    (gw_linear_response_drag), against the same hull without drag, over a
 *    frequency sweep;
 * 4. the same sweep in the time domain: gw_sim (the full gyro model) at
 *    every frequency through gw_sweep_run, with the identified drag
 *    (gw_sweep_params.quadratic_damping, i.e. gw_sim_set_quadratic_damping)
 *    and without it; the mean shaft power over whole periods of a steady
 *    window (the simulator's energy integral).
 *
 * Outputs in the output folder: decay.csv (t, x measured, x without noise),
 * identified.csv, power.csv (omega, power without / with drag, linear and
 * time domain, b_eq), and decay.png, power.png when gnuplot is on PATH. See
 * --help.
 */
#include <gyrowec/gyrowec.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gw_example.h"

#define PI 3.14159265358979323846

/* the paper's hull (the order-4 modal realisation of its Eq. 19 kernel) */
static void paper_hull(gw_hull_params *h)
{
    static const double a[16] = {-4.4718779429949223, 0, 0, 0, 0, -1.2864733333907805, 2.3043134828729279, 0,
                                 0, -2.3043134828729279, -1.2864733333907805, 0, 0, 0, 0, -1.1108753902235173};
    static const double b[4] = {251.49384706740949, 201.4708209797364, 0, 33.733437847208037};
    static const double c[4] = {251.49384706740949, 8.0398228803009584, 201.31033990906278, -33.733437847208037};
    gw_hull_params_init(h);
    h->inertia = 5418.0;
    h->a_inf = 4453.64;
    h->restoring = 176604.0;
    h->radiation.order = 4;
    for (int i = 0; i < 16; ++i) h->radiation.a[i] = a[i];
    for (int i = 0; i < 4; ++i) h->radiation.b[i] = b[i], h->radiation.c[i] = c[i];
}

typedef struct opts {
    const char *out, *in;
    double inertia, restoring, b1_extra, b2, x0, noise, offset, duration, rate;
    double td_duration, td_window, td_dt;
    long seed;
    int png, td;
} opts;

static void usage(FILE *o, const char *prog)
{
    fprintf(o,
            "usage: %s [options]\n"
            "Identify a free-decay test (natural frequency, inertia, linear and quadratic\n"
            "damping) and show the paper's case with and without the identified drag.\n"
            "  --out DIR          output folder (default: decay_test_out/ in the build tree)\n"
            "  --in FILE          identify this CSV (header row, then t [s], x [rad] columns)\n"
            "                     instead of the synthetic decay; needs --restoring\n"
            "  --restoring C      restoring coefficient [N m/rad] (default 176604, the paper's G)\n"
            "  --inertia I        synthetic decay: total inertia I_h + A_inf [kg m^2] (default 9871.64)\n"
            "  --b1-extra B       synthetic decay: linear damping beyond the radiation damping\n"
            "                     B(omega_n) of the paper's kernel [N m s/rad] (default 200)\n"
            "  --b2 B             synthetic decay: quadratic damping [N m s^2/rad^2] (default 20000)\n"
            "  --x0 X             synthetic decay: release angle [rad] (default 0.2)\n"
            "  --noise F          synthetic decay: Gaussian noise, fraction of x0 (default 0.01)\n"
            "  --offset M         synthetic decay: mean offset of the sensor [rad] (default 0.005)\n"
            "  --duration T       synthetic decay: record length [s] (default 60)\n"
            "  --rate R           synthetic decay: sampling rate [Hz] (default 100)\n"
            "  --seed N           synthetic decay: noise seed (default 1)\n"
            "  --td-duration T    time domain: simulated time per frequency [s] (default 120)\n"
            "  --td-window T      time domain: mean power over the last T [s], whole wave\n"
            "                     periods (default 60)\n"
            "  --td-dt H          time domain: gw_sim time step [s] (default 0.01)\n"
            "  --no-td            skip the time-domain sweep (power.csv then has no such columns)\n"
            "  --no-png           do not call gnuplot\n"
            "  --help             this text\n",
            prog);
}

static int parse(int argc, char **argv, opts *o)
{
    o->out = NULL, o->in = NULL;
    o->inertia = 9871.64, o->restoring = 176604.0, o->b1_extra = 200.0, o->b2 = 20000.0;
    o->x0 = 0.2, o->noise = 0.01, o->offset = 0.005, o->duration = 60.0, o->rate = 100.0, o->seed = 1, o->png = 1;
    o->td_duration = 120.0, o->td_window = 60.0, o->td_dt = 0.01, o->td = 1;
    for (int i = 1; i < argc; ++i) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        int bad = 0;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout, argv[0]);
            exit(0);
        } else if (!strcmp(a, "--no-png")) {
            o->png = 0;
            continue;
        } else if (!strcmp(a, "--no-td")) {
            o->td = 0;
            continue;
        }
        {
            static const char *known[] = {"--out", "--in", "--restoring", "--inertia", "--b1-extra", "--b2", "--x0",
                                          "--noise", "--offset", "--duration", "--rate", "--seed",
                                          "--td-duration", "--td-window", "--td-dt"};
            size_t q;
            for (q = 0; q < sizeof known / sizeof known[0] && strcmp(a, known[q]); ++q) {
            }
            if (q == sizeof known / sizeof known[0]) {
                fprintf(stderr, "%s: unknown option %s (see --help)\n", argv[0], a);
                return 1;
            }
        }
        if (!v) {
            bad = 1;
        } else if (!strcmp(a, "--out")) {
            o->out = v;
        } else if (!strcmp(a, "--in")) {
            o->in = v;
        } else if (!strcmp(a, "--restoring")) {
            bad = gwx_parse_double(v, 1e-300, 1e300, &o->restoring);
        } else if (!strcmp(a, "--inertia")) {
            bad = gwx_parse_double(v, 1e-300, 1e300, &o->inertia);
        } else if (!strcmp(a, "--b1-extra")) {
            bad = gwx_parse_double(v, 0.0, 1e300, &o->b1_extra);
        } else if (!strcmp(a, "--b2")) {
            bad = gwx_parse_double(v, 0.0, 1e300, &o->b2);
        } else if (!strcmp(a, "--x0")) {
            bad = gwx_parse_double(v, 1e-9, 1.5, &o->x0);
        } else if (!strcmp(a, "--noise")) {
            bad = gwx_parse_double(v, 0.0, 1.0, &o->noise);
        } else if (!strcmp(a, "--offset")) {
            bad = gwx_parse_double(v, -10.0, 10.0, &o->offset);
        } else if (!strcmp(a, "--duration")) {
            bad = gwx_parse_double(v, 1.0, 1e5, &o->duration);
        } else if (!strcmp(a, "--rate")) {
            bad = gwx_parse_double(v, 1.0, 1e5, &o->rate);
        } else if (!strcmp(a, "--seed")) {
            bad = gwx_parse_long(v, 0, 1000000000L, &o->seed);
        } else if (!strcmp(a, "--td-duration")) {
            bad = gwx_parse_double(v, 1e-3, 1e6, &o->td_duration);
        } else if (!strcmp(a, "--td-window")) {
            bad = gwx_parse_double(v, 1e-3, 1e6, &o->td_window);
        } else if (!strcmp(a, "--td-dt")) {
            bad = gwx_parse_double(v, 1e-5, 0.1, &o->td_dt);
        } else {
            fprintf(stderr, "%s: unknown option %s (see --help)\n", argv[0], a);
            return 1;
        }
        if (bad) {
            fprintf(stderr, "%s: bad or missing value for %s (see --help)\n", argv[0], a);
            return 1;
        }
        ++i;
    }
    if (o->td && !(o->td_window >= o->td_dt && o->td_window <= o->td_duration)) {
        fprintf(stderr, "%s: need --td-dt <= --td-window <= --td-duration (see --help)\n", argv[0]);
        return 1;
    }
    return 0;
}

/* ---- the synthetic decay ------------------------------------------------------------- */
typedef struct osc {
    double I, b1, b2, C;
} osc;

static void f_osc(const osc *o, const double *z, double *dz)
{
    dz[0] = z[1];
    dz[1] = -(o->b1 * z[1] + o->b2 * fabs(z[1]) * z[1] + o->C * z[0]) / o->I;
}

static unsigned long long rng = 1;
static double urand(void)
{
    rng ^= rng >> 12, rng ^= rng << 25, rng ^= rng >> 27;
    return (double)((rng * 2685821657736338717ULL) >> 11) / 9007199254740992.0;
}
static double grand(void)
{
    const double u1 = urand() + 1e-300, u2 = urand();
    return sqrt(-2.0 * log(u1)) * cos(2.0 * PI * u2);
}

static void synth(const osc *o, const opts *op, size_t n, double *t, double *x, double *xt)
{
    double z[2] = {op->x0, 0.0};
    const double h = 1e-4, dt = 1.0 / op->rate;
    double tz = 0.0;
    rng = 0x9E3779B97F4A7C15ULL ^ (unsigned long long)op->seed;
    for (size_t i = 0; i < n; ++i) {
        t[i] = (double)i * dt;
        while (tz < t[i] - 1e-12) {
            double k1[2], k2[2], k3[2], k4[2], y[2];
            const double hh = fmin(h, t[i] - tz);
            f_osc(o, z, k1);
            y[0] = z[0] + 0.5 * hh * k1[0], y[1] = z[1] + 0.5 * hh * k1[1];
            f_osc(o, y, k2);
            y[0] = z[0] + 0.5 * hh * k2[0], y[1] = z[1] + 0.5 * hh * k2[1];
            f_osc(o, y, k3);
            y[0] = z[0] + hh * k3[0], y[1] = z[1] + hh * k3[1];
            f_osc(o, y, k4);
            z[0] += hh / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
            z[1] += hh / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
            tz += hh;
        }
        xt[i] = z[0];
        x[i] = z[0] + op->offset + op->noise * op->x0 * grand();
    }
}

static void print_log(void *user, gw_status s, const char *m)
{
    (void)user, (void)s;
    fprintf(stderr, "  %s\n", m);
}

static void plot(const char *dir, int have_true, int td)
{
    char cmd[8192];
    FILE *g;
    if (!gwx_have_gnuplot()) {
        printf("gnuplot not on PATH: no PNG\n");
        return;
    }
    g = popen("gnuplot", "w");
    if (!g) return;
    if (gwx_fmt(cmd, sizeof cmd,
             "set terminal pngcairo size 1000,600\nset datafile separator ','\n"
             "set output '%s/decay.png'\nset xlabel 't [s]'\nset ylabel 'pitch [rad]'\nset grid\n"
             "plot '%s/decay.csv' skip 1 u 1:2 w l lw 1 t 'measured'%s\n"
             "set output '%s/power.png'\nset xlabel 'omega [rad/s]'\nset ylabel 'mean power [W]'\n"
             "plot '%s/power.csv' skip 1 u 1:2 w l lw 2 t 'without drag (linear)', '' skip 1 u 1:3 w l lw 2 t "
             "'with the identified drag (equivalent linearisation)'%s\n",
             dir, dir, have_true ? ", '' skip 1 u 1:3 w l lw 2 t 'without noise'" : "", dir, dir,
             td ? ", '' skip 1 u 1:5 w p pt 6 t 'without drag (gw\\_sim)', '' skip 1 u 1:6 w p pt 7 t "
                  "'with the identified drag (gw\\_sim)'"
                : "")) {
        pclose(g);
        return;
    }
    fputs(cmd, g);
    if (pclose(g) == 0) printf("wrote %s/decay.png, %s/power.png\n", dir, dir);
    else fprintf(stderr, "gnuplot failed\n");
}

/* The mean shaft power of gw_sim at each frequency ws[i] (9434 N m, the paper's
   excitation moment, flat), with the hull's quadratic damping bq, through one
   gw_sweep_run (a wave axis; the window holds whole periods). */
static int td_sweep(const opts *op, const gw_hull_params *hull, const gw_gyro_params *gyro,
                    const gw_pto_params *pto, double bq, const double *ws, size_t n, double *power)
{
    gw_wave_component *c = malloc(n * sizeof *c);
    gw_wave *w = malloc(n * sizeof *w);
    gw_sweep_result *r = calloc(n, sizeof *r);
    gw_sim_params sp;
    gw_sweep_params p;
    gw_status st;
    int bad = 0;
    if (!c || !w || !r) {
        free(c), free(w), free(r);
        return 1;
    }
    for (size_t i = 0; i < n; ++i) {
        c[i].amplitude = 9434.0, c[i].omega = ws[i], c[i].phase = -PI / 2;
        w[i].n = 1, w[i].components = &c[i];
    }
    gw_sim_params_init(&sp);
    sp.dt = op->td_dt;
    gw_sweep_params_init(&p);
    p.sim = &sp, p.hull = hull, p.gyro = gyro, p.pto = pto;
    p.n_waves = n, p.waves = w, p.wave_omega = ws;
    p.duration = op->td_duration, p.window = op->td_window;
    p.quadratic_damping = bq;
    r[0].struct_size = sizeof *r;
    st = gw_sweep_run(&p, r, n);
    if (st != GW_OK) {
        fprintf(stderr, "decay_test: time-domain sweep: %s\n", gw_strerror(st));
        bad = 1;
    }
    for (size_t i = 0; i < n && !bad; ++i) {
        if (r[i].status != GW_OK) {
            fprintf(stderr, "decay_test: time domain at %.4g rad/s: %s\n", ws[i], gw_strerror(r[i].status));
            bad = 1;
        }
        power[i] = r[i].mean_power;
    }
    free(c), free(w), free(r);
    return bad;
}

int main(int argc, char **argv)
{
    opts op;
    char dir[4096], path[4200];
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_pto_params pto;
    gw_decay_result r;
    double *t = NULL, *x = NULL, *xt = NULL, wn_true = 0.0, b1_true = 0.0, brad = 0.0, kre, kim;
    size_t n;
    gw_timeseries ts = {sizeof ts, 0, NULL, NULL};
    gw_status st;
    FILE *f;
    if (parse(argc, argv, &op)) return 2;
    if (gwx_out_dir("decay_test", op.out, dir, sizeof dir)) return 1;
    paper_hull(&hull);
    if (op.in) {
        st = gw_timeseries_load(op.in, print_log, NULL, &ts);
        if (st != GW_OK) {
            fprintf(stderr, "decay_test: %s: %s\n", op.in, gw_strerror(st));
            return 1;
        }
        n = ts.n, t = ts.t, x = ts.x;
        printf("decay series: %s, %zu samples over %.3f s\n", op.in, n, t[n - 1] - t[0]);
    } else {
        osc o;
        wn_true = sqrt(op.restoring / op.inertia);
        if (gw_radiation_kernel(&hull.radiation, wn_true, &kre, &kim) != GW_OK) return 1;
        brad = kre;
        b1_true = brad + op.b1_extra;
        o = (osc){op.inertia, b1_true, op.b2, op.restoring};
        n = (size_t)floor(op.duration * op.rate) + 1;
        t = malloc(n * sizeof *t), x = malloc(n * sizeof *x), xt = malloc(n * sizeof *xt);
        if (!t || !x || !xt) return 1;
        synth(&o, &op, n, t, x, xt);
        printf("synthetic decay: I %.6g kg m^2, C %.6g N m/rad (omega_n %.5f rad/s), b1 %.5g N m s/rad "
               "(B(omega_n) %.5g + %.5g), b2 %.5g N m s^2/rad^2, x0 %.3g rad, noise %.3g %% of x0, offset %.3g rad, "
               "%zu samples at %.6g Hz\n",
               op.inertia, op.restoring, wn_true, b1_true, brad, op.b1_extra, op.b2, op.x0, 100.0 * op.noise,
               op.offset, n, op.rate);
    }
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    st = gw_decay_identify(t, x, n, op.restoring, &r);
    if (st != GW_OK) {
        fprintf(stderr, "decay_test: identification failed: %s%s\n", gw_strerror(st),
                st == GW_ENOCONV ? " (fewer than three half cycles above the noise, a series that does not "
                                   "decay, clipped peaks, or the least-squares fit failed)"
                                 : "");
        return 1;
    }
    if (op.in) { /* no truth to compare with */
        printf("\n%-28s %14s %12s\n", "", "identified", "std. error");
        printf("%-28s %14.6f %12.2e\n", "omega_n [rad/s]", r.natural_frequency, r.natural_frequency_se);
        printf("%-28s %14.6g\n", "I_tot [kg m^2]", r.inertia);
        printf("%-28s %14.6g %12.2e\n", "b_1 [N m s/rad]", r.linear_damping, r.linear_damping_se);
        printf("%-28s %14.6g %12.2e\n", "b_2 [N m s^2/rad^2]", r.quadratic_damping, r.quadratic_damping_se);
    } else {
        printf("\n%-28s %14s %14s %12s\n", "", "true", "identified", "std. error");
        printf("%-28s %14.6f %14.6f %12.2e\n", "omega_n [rad/s]", wn_true, r.natural_frequency,
               r.natural_frequency_se);
        printf("%-28s %14.6g %14.6g\n", "I_tot [kg m^2]", op.inertia, r.inertia);
        printf("%-28s %14.6g %14.6g %12.2e\n", "b_1 [N m s/rad]", b1_true, r.linear_damping, r.linear_damping_se);
        printf("%-28s %14.6g %14.6g %12.2e\n", "b_2 [N m s^2/rad^2]", op.b2, r.quadratic_damping,
               r.quadratic_damping_se);
    }
    printf("r2 of the fit %.6f over %zu half cycles of the decrement stage\n", r.r2, r.half_cycles);

    if (gwx_fmt(path, sizeof path, "%s/decay.csv", dir) || !(f = fopen(path, "w"))) return 1;
    fprintf(f, op.in ? "t [s],x [rad]\n" : "t [s],x [rad],x without noise and offset [rad]\n");
    for (size_t i = 0; i < n; ++i) {
        if (op.in) fprintf(f, "%.9g,%.9g\n", t[i], x[i]);
        else fprintf(f, "%.9g,%.9g,%.9g\n", t[i], x[i], xt[i]);
    }
    fclose(f);
    if (gwx_fmt(path, sizeof path, "%s/identified.csv", dir) || !(f = fopen(path, "w"))) return 1;
    fprintf(f, "quantity,true,identified,standard error\n");
    fprintf(f, "omega_n [rad/s],%.9g,%.9g,%.3g\n", op.in ? NAN : wn_true, r.natural_frequency, r.natural_frequency_se);
    fprintf(f, "I_tot [kg m^2],%.9g,%.9g,\n", op.in ? NAN : op.inertia, r.inertia);
    fprintf(f, "b_1 [N m s/rad],%.9g,%.9g,%.3g\n", op.in ? NAN : b1_true, r.linear_damping, r.linear_damping_se);
    fprintf(f, "b_2 [N m s^2/rad^2],%.9g,%.9g,%.3g\n", op.in ? NAN : op.b2, r.quadratic_damping,
            r.quadratic_damping_se);
    fprintf(f, "r2,,%.9g,\n", r.r2);
    fclose(f);

    /* the paper's case with the identified drag */
    {
        double bv, bq = fmax(r.quadratic_damping, 0.0), b_eq = 0.0;
        gw_linear_result l0 = {.struct_size = sizeof l0}, l1 = {.struct_size = sizeof l1};
        gw_linear_optimum opt = {.struct_size = sizeof opt};
        gw_radiation_kernel(&hull.radiation, r.natural_frequency, &kre, &kim);
        bv = fmax(r.linear_damping - kre, 0.0);
        gw_gyro_params_init(&gyro);
        gyro.spin_inertia = 3.07, gyro.transverse_inertia = 1.53, gyro.spin_speed = 2400.0 * 2.0 * PI / 60.0;
        gw_pto_params_init(&pto);
        if (gw_linear_optimize(&hull, &gyro, 4.31, 9434.0, INFINITY, &opt) != GW_OK) return 1;
        pto.stiffness = opt.k_resonant, pto.damping = opt.c_tuned;
        printf("\nthe paper's case (9434 N m at 4.31 rad/s, tuned PTO k %.4g N m/rad, c %.4g N m s/rad);\n"
               "extra linear damping b_v = b_1 - B(omega_n) = %.5g - %.5g = %.5g N m s/rad, b_q = %.5g N m s^2/rad^2\n",
               (double)pto.stiffness, (double)pto.damping, r.linear_damping, kre, bv, bq);
        if (gw_linear_response(&hull, &gyro, &pto, 4.31, 9434.0, &l0) != GW_OK) return 1;
        hull.linear_damping = bv;
        if (gw_linear_response_drag(&hull, &gyro, &pto, 4.31, 9434.0, bq, &l1, &b_eq) != GW_OK) return 1;
        printf("  without drag:  mean power %8.2f W, pitch %.4f rad, precession %.4f rad\n", l0.mean_power,
               l0.pitch_amp, l0.precession_amp);
        printf("  with drag:     mean power %8.2f W, pitch %.4f rad, precession %.4f rad (b_eq %.5g N m s/rad)\n",
               l1.mean_power, l1.pitch_amp, l1.precession_amp, b_eq);
        printf("  (equivalent linearisation)\n");
        {
            enum { NW = 101 };
            double ws[NW], td0[NW], td1[NW];
            for (int i = 0; i < NW; ++i) ws[i] = 2.0 + 5.0 * i / (NW - 1.0), td0[i] = td1[i] = NAN;
            if (op.td) {
                gw_hull_params h0 = hull;
                h0.linear_damping = 0.0;
                const double wp = 4.31;
                double p0, p1;
                if (td_sweep(&op, &h0, &gyro, &pto, 0.0, &wp, 1, &p0) ||
                    td_sweep(&op, &hull, &gyro, &pto, bq, &wp, 1, &p1) ||
                    td_sweep(&op, &h0, &gyro, &pto, 0.0, ws, NW, td0) ||
                    td_sweep(&op, &hull, &gyro, &pto, bq, ws, NW, td1))
                    return 1;
                printf("  time domain (gw_sim, full gyro model, %.4g s per run, mean over the last %.4g s):\n"
                       "  without drag:  mean power %8.2f W\n"
                       "  with drag:     mean power %8.2f W (%.1f %% less)\n",
                       op.td_duration, op.td_window, p0, p1, 100.0 * (1.0 - p1 / p0));
            }
            if (gwx_fmt(path, sizeof path, "%s/power.csv", dir) || !(f = fopen(path, "w"))) return 1;
            fprintf(f, "omega [rad/s],power without drag [W],power with drag [W],b_eq [N m s/rad]%s\n",
                    op.td ? ",time domain without drag [W],time domain with drag [W]" : "");
            for (int i = 0; i < NW; ++i) {
                const double w = ws[i];
                gw_hull_params h0 = hull;
                h0.linear_damping = 0.0;
                if (gw_linear_response(&h0, &gyro, &pto, w, 9434.0, &l0) != GW_OK ||
                    gw_linear_response_drag(&hull, &gyro, &pto, w, 9434.0, bq, &l1, &b_eq) != GW_OK)
                    return 1;
                fprintf(f, "%.6g,%.9g,%.9g,%.9g", w, l0.mean_power, l1.mean_power, b_eq);
                if (op.td) fprintf(f, ",%.9g,%.9g", td0[i], td1[i]);
                fprintf(f, "\n");
            }
            fclose(f);
        }
    }
    printf("\nwrote %s/decay.csv, identified.csv, power.csv\n", dir);
    if (op.png) plot(dir, !op.in, op.td);
    if (op.in) gw_timeseries_free(&ts);
    else free(t), free(x), free(xt);
    return 0;
}
