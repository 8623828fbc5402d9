/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * design_site: size the flywheel and tune the PTO of the seed paper's AUV
 * for a site (gw_design_optimize): the largest annual mean net electrical
 * power over a scatter diagram within the precession limit, the spin-speed
 * range, the PTO power rating and the spin-motor rating; one PTO set or a
 * schedule per sea state (--schedule), optionally with the precession limit
 * setting of the PTO's limiting damping (--setting-min/--setting-max).
 *
 * Hull: the paper's (I55 = 5418 kg m^2, A_inf = 4453.64 kg m^2,
 * G = 176604 N m/rad, radiation kernel of its Eq. 19). Flywheel: J free in
 * [--j-min, --j-max] with I = J/2 (a disc, like the paper's 3.07/1.53),
 * speed free in [--rpm-min, --rpm-max]. Excitation RAO: flat,
 * |X| = 9434 N m per m of wave amplitude (the paper's single number; the
 * same assumption as examples/power_matrix.c, docs/analysis.md). Seas:
 * JONSWAP gamma 3.3, 64 components on [0.5, 3] w_p, seed 1.
 *
 * Synthetic scatter (used unless --scatter FILE): 6 x 6 bins, Hs = 0.25 ..
 * 1.5 m (step 0.25), Tp = 1.0 .. 3.5 s (step 0.5), probability
 *   p(Hs, Tp) ~ (Hs / 0.5^2) exp(-Hs^2 / (2 0.5^2))          (Rayleigh, mode 0.5 m)
 *             x exp(-(ln(Tp / T_m))^2 / (2 0.25^2)),  T_m = 1.6 + 0.6 Hs  [s]
 * normalised to sum 1 (a sheltered site with short, steep seas; Tp grows with Hs).
 *
 * Output (--out DIR, default design_site_out/ in the build tree): a table on
 * stdout (or `name,value` lines with --csv), design_site_seas.csv (the power
 * matrix and gains), design_site_objective.csv, and with gnuplot
 * design_site_power_matrix.png and design_site_objective.png. Progress on stderr.
 */
#include <gyrowec/gyrowec.h>

#include "gw_example.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#ifndef GW_EXAMPLE_OUT_DEFAULT
#define GW_EXAMPLE_OUT_DEFAULT "design_site_out"
#endif

#define PI 3.14159265358979323846
#define RPM (2.0 * PI / 60.0)

static int quiet;

static void progress(void *user, int stage, size_t done, size_t budget)
{
    (void)user;
    if (quiet) return;
    if (stage == 1 && done % 100 != 0) return;
    fprintf(stderr, "\rdesign_site: %s stage, %zu/%zu evaluations   ", stage == 1 ? "linear" : "time-domain",
            done, budget);
}

static void log_fn(void *user, gw_status s, const char *m)
{
    (void)user;
    if (!quiet || s != GW_OK) fprintf(stderr, "\n%s: %s\n", s == GW_OK ? "note" : gw_status_name(s), m);
}

static void usage(FILE *f, const char *argv0)
{
    fprintf(f,
            "usage: %s [options]\n"
            "  --scatter FILE        scatter diagram CSV (docs/design.md); default: the synthetic 6x6 site\n"
            "  --out DIR             output folder; default %s\n"
            "  --csv                 print name,value lines instead of the table\n"
            "  --j-min X, --j-max X  flywheel spin inertia range [kg m^2]; default 1.5, 6\n"
            "  --rpm-min X, --rpm-max X  spin speed range [rpm]; default 1000, 3000\n"
            "  --rim-radius R, --rim-speed V  rim limit speed <= V/R [m], [m/s]; default none\n"
            "  --precession-limit D  peak precession [deg]; default 60\n"
            "  --power-max W         PTO power rating (peak shaft power) [W]; default 3000\n"
            "  --torque-max T        PTO torque rating [N m]; default none\n"
            "  --motor-power-max W   spin-motor rating (peak electrical) [W]; default 5000\n"
            "  --eta-g X, --eta-m X  generator, motor efficiency (0, 1]; default 0.9, 0.85\n"
            "  --schedule            PTO gains per sea state (a controller schedule; refined per sea state)\n"
            "  --setting-min D, --setting-max D  precession limit setting range of the PTO's limiting\n"
            "                        damping [deg] (time domain; free when min < max); default none\n"
            "  --power-saturates     the PTO clips its power at --power-max (time domain) instead of\n"
            "                        the rating being a constraint; default off\n"
            "  --df                  linear stage with the describing-function rule (analysis.h)\n"
            "  --no-refine           skip the time-domain refinement\n"
            "  --refine-evals N      time-domain refinement budget [runs of all sea states; with\n"
            "                        --schedule: runs per sea state], 0..100000; default 25\n"
            "  --duration S          time-domain run length [s] (statistics over the last 3/4); default 160\n"
            "  --model M             time-domain model full|reduced|linear; default full\n"
            "  --threads N           threads for the time domain and the schedule's sea states;\n"
            "                        0..256, default 0 = all processors\n"
            "  --quiet               no progress\n"
            "  --help                this text\n\n"
            "  BLAS runs one thread unless OPENBLAS_NUM_THREADS (or OMP_NUM_THREADS) is set:\n"
            "  the fits' matrices are small (docs/user-guide.md, section 4)\n",
            argv0, GW_EXAMPLE_OUT_DEFAULT);
}

int main(int argc, char **argv)
{
    const char *scatter_path = NULL, *out = GW_EXAMPLE_OUT_DEFAULT;
    int csv = 0, schedule = 0, refine = 1, dfrule = 0, psat = 0;
    double set_min = NAN, set_max = NAN;
    double jmin = 1.5, jmax = 6.0, rpm_min = 1000, rpm_max = 3000, rim_r = 0, rim_v = 0;
    double prec_deg = 60, pmax = 3000, tmax = INFINITY, mmax = 5000, eta_g = 0.9, eta_m = 0.85, dur = 160;
    unsigned refine_evals = 25, threads = 0;
    gw_gyro_model model = GW_GYRO_FULL;
    /* the number options (the setting limits in degrees here, in radians
     * after the loop) */
    const gwx_num_opt num[] = {
        {"--j-min", &jmin},
        {"--j-max", &jmax},
        {"--rpm-min", &rpm_min},
        {"--rpm-max", &rpm_max},
        {"--rim-radius", &rim_r},
        {"--rim-speed", &rim_v},
        {"--precession-limit", &prec_deg},
        {"--power-max", &pmax},
        {"--torque-max", &tmax},
        {"--motor-power-max", &mmax},
        {"--eta-g", &eta_g},
        {"--eta-m", &eta_m},
        {"--setting-min", &set_min},
        {"--setting-max", &set_max},
        {"--duration", &dur}};
    gwx_blas_one_thread(); /* unless OPENBLAS_NUM_THREADS is set: gw_example.h */
    for (int i = 1; i < argc; ++i) {
        const char *a = argv[i];
        int more = i + 1 < argc;
        const int nr = gwx_num_option("design_site", num, sizeof num / sizeof num[0], argc, argv, &i);
        if (nr < 0) return 2;
        if (nr > 0) continue;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout, argv[0]);
            return 0;
        } else if (!strcmp(a, "--scatter") && more) scatter_path = argv[++i];
        else if (!strcmp(a, "--out") && more) out = argv[++i];
        else if (!strcmp(a, "--csv")) csv = 1;
        else if (!strcmp(a, "--schedule")) schedule = 1;
        else if (!strcmp(a, "--power-saturates")) psat = 1;
        else if (!strcmp(a, "--df")) dfrule = 1;
        else if (!strcmp(a, "--no-refine")) refine = 0;
        else if (!strcmp(a, "--refine-evals") && more) {
            if (gwx_arg_uint("design_site", a, argv[++i], 100000u, &refine_evals)) return 2;
        }
        else if (!strcmp(a, "--threads") && more) {
            if (gwx_arg_uint("design_site", a, argv[++i], 256u, &threads)) return 2;
        }
        else if (!strcmp(a, "--quiet")) quiet = 1;
        else if (!strcmp(a, "--model") && more) {
            const char *m = argv[++i];
            if (!strcmp(m, "linear")) model = GW_GYRO_LINEAR;
            else if (!strcmp(m, "reduced")) model = GW_GYRO_REDUCED;
            else if (!strcmp(m, "full")) model = GW_GYRO_FULL;
            else {
                fprintf(stderr, "design_site: --model wants full, reduced or linear, not '%s'\n", m);
                return 2;
            }
        } else {
            usage(stderr, argv[0]);
            return 2;
        }
    }
    set_min *= PI / 180; /* NAN (not given) stays NAN */
    set_max *= PI / 180;
    if (gwx_mkdirs(out) != 0) {
        fprintf(stderr, "design_site: cannot create %s: %s\n", out, strerror(errno));
        return 1;
    }

    /* the paper's hull */
    gw_hull_params hull;
    gw_gyro_params gyro;
    if (gwx_paper_hull(&hull) != 0) return 1;
    gw_gyro_params_init(&gyro);
    gyro.spin_inertia = 3.07, gyro.transverse_inertia = 1.535; /* I = J/2 */
    gyro.spin_speed = 2400 * RPM;
    gyro.model = model;

    /* the site */
    gw_design_scatter *sc = NULL;
    gw_status st;
    if (scatter_path) {
        st = gw_design_scatter_load(scatter_path, log_fn, NULL, &sc);
    } else {
        double hs[36], tp[36], w[36];
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) {
                double h = 0.25 * (i + 1), t = 1.0 + 0.5 * j, tm = 1.6 + 0.6 * h, l = log(t / tm);
                hs[6 * i + j] = h, tp[6 * i + j] = t;
                w[6 * i + j] = h / 0.25 * exp(-h * h / 0.5) * exp(-l * l / (2 * 0.25 * 0.25));
            }
        st = gw_design_scatter_create(36, hs, tp, w, GW_DESIGN_PERIOD_TP, NULL, NULL, &sc);
    }
    if (st != GW_OK) {
        fprintf(stderr, "design_site: scatter: %s\n", gw_strerror(st));
        return 1;
    }
    const size_t ns = gw_design_scatter_size(sc);

    gw_design_params p;
    gw_design_params_init(&p);
    p.hull = &hull, p.gyro = &gyro, p.scatter = sc;
    p.excitation_flat = 9434.0;
    p.inertia_min = jmin, p.inertia_max = jmax;
    p.speed_min = rpm_min * RPM, p.speed_max = rpm_max * RPM;
    p.rim_radius = rim_r, p.rim_speed_max = rim_v;
    p.precession_limit = prec_deg * PI / 180;
    p.power_max = pmax, p.torque_max = tmax, p.motor_power_max = mmax;
    p.generator_efficiency = eta_g, p.motor_efficiency = eta_m;
    p.pto_mode = schedule ? GW_DESIGN_PTO_SCHEDULE : GW_DESIGN_PTO_ONE;
    p.refine = refine;
    p.setting_min = set_min, p.setting_max = set_max;
    p.power_saturates = psat;
    p.describing_function = dfrule;
    p.refine_evals = refine_evals;
    p.duration = dur, p.window = 0.75 * dur;
    p.threads = threads;
    p.log = log_fn, p.progress = progress;

    gw_design_sea *seas = calloc(ns, sizeof *seas), *seas_lin = calloc(ns, sizeof *seas),
                  *seas_tdl = calloc(ns, sizeof *seas);
    if (!seas || !seas_lin || !seas_tdl) return 1;
    for (size_t i = 0; i < ns; ++i)
        seas[i].struct_size = seas_lin[i].struct_size = seas_tdl[i].struct_size = sizeof *seas;
    gw_design_result r, rl, rtd;
    r.struct_size = rl.struct_size = rtd.struct_size = sizeof r;
    st = gw_design_optimize(&p, &r, seas, ns);
    if (!quiet) fprintf(stderr, "\n");
    if (st != GW_OK) {
        fprintf(stderr, "design_site: %s\n", gw_strerror(st));
        return 1;
    }
    /* the linear optimum alone, and that design in the time domain (how far apart) */
    int have_td_of_lin = 0;
    if (p.refine) {
        gw_design_params pl = p;
        pl.refine = 0, pl.progress = NULL;
        double *kl = calloc(ns, sizeof *kl), *cl = calloc(ns, sizeof *cl);
        if (kl && cl && gw_design_optimize(&pl, &rl, seas_lin, ns) == GW_OK) {
            for (size_t i = 0; i < ns; ++i) kl[i] = seas_lin[i].stiffness, cl[i] = seas_lin[i].damping;
            if (gw_design_evaluate(&p, rl.spin_inertia, rl.spin_speed, schedule ? ns : 1, kl, cl,
                                   GW_DESIGN_STAGE_TIME_DOMAIN, &rtd, seas_tdl, ns) == GW_OK)
                have_td_of_lin = 1;
        }
        free(kl), free(cl);
    }

    const double deg = 180 / PI;
    if (csv) {
        printf("aep_kwh,%.6g\nmean_net_power_w,%.6g\nmean_absorbed_power_w,%.6g\nspin_inertia,%.6g\n"
               "spin_speed,%.6g\nspin_speed_rpm,%.6g\nstiffness,%.6g\ndamping,%.6g\nmax_precession_deg,%.6g\n"
               "capture_width_m,%.6g\nmean_flux_w_m,%.6g\nactive,0x%x\nrefined,%d\nmax_real_eig,%.6g\n"
               "linear_optimum_power_w,%.6g\nsetting_deg,%.6g\nmax_energy_residual,%.3g\n",
               r.aep_kwh, r.mean_net_power, r.mean_absorbed_power, r.spin_inertia, r.spin_speed,
               r.spin_speed / RPM, r.stiffness, r.damping, r.max_precession * deg, r.capture_width, r.mean_flux,
               r.active, r.refined, r.max_real_eig, r.linear_optimum_power, r.setting * deg,
               r.max_energy_residual);
        if (have_td_of_lin) printf("linear_optimum_time_domain_power_w,%.6g\n", rtd.mean_net_power);
    } else {
        printf("design for the site: %zu sea states (%s), paper hull, flat RAO 9434 N m/m, JONSWAP 3.3\n", ns,
               scatter_path ? scatter_path : "synthetic scatter");
        printf("%-44s %12s %12s\n", "", "linear opt.", refine ? "refined (TD)" : "");
        const gw_design_result *a = p.refine ? &rl : &r;
        printf("%-44s %12.4g %12.4g\n", "spin inertia J [kg m^2]", a->spin_inertia, r.spin_inertia);
        printf("%-44s %12.1f %12.1f\n", "spin speed [rpm]", a->spin_speed / RPM, r.spin_speed / RPM);
        printf("%-44s %12.4g %12.4g\n", "PTO stiffness k [N m/rad] (mean if schedule)", a->stiffness, r.stiffness);
        printf("%-44s %12.4g %12.4g\n", "PTO damping c [N m s/rad]", a->damping, r.damping);
        printf("%-44s %12.4g %12.4g\n", "mean net electrical power, linear model [W]", a->mean_net_power_linear,
               r.mean_net_power_linear);
        if (p.refine)
            printf("%-44s %12.4g %12.4g\n", "mean net electrical power, time domain [W]",
                   have_td_of_lin ? rtd.mean_net_power : NAN, r.mean_net_power);
        if (p.refine && have_td_of_lin) {
            /* say why the refined number is lower where it is printed: the
               linear optimum, run in the time domain, breaks a rating */
            double pk = 0, pr = 0, pm = 0;
            size_t ipk = 0, ipr = 0, ipm = 0;
            for (size_t i = 0; i < ns; ++i) {
                if (seas_tdl[i].peak_power > pk) pk = seas_tdl[i].peak_power, ipk = i;
                if (seas_tdl[i].precession > pr) pr = seas_tdl[i].precession, ipr = i;
                if (seas_tdl[i].motor_peak_power > pm) pm = seas_tdl[i].motor_peak_power, ipm = i;
            }
            const int over_p = !p.power_saturates && pk > p.power_max * (1 + 1e-9);
            const int over_e = pr > p.precession_limit * (1 + 1e-9);
            const int over_m = pm > p.motor_power_max * (1 + 1e-9);
            if (over_p || over_e || over_m) {
                const char *sep = "";
                printf("why the refined power is lower: in the time domain the linear optimum breaks");
                if (over_p)
                    printf(" the %.0f W PTO power rating (peak shaft power %.4g W, sea state %zu)", p.power_max, pk,
                           ipk), sep = ",";
                if (over_m)
                    printf("%s the %.0f W motor rating (peak %.4g W, sea state %zu)", sep, p.motor_power_max, pm,
                           ipm), sep = ",";
                if (over_e)
                    printf("%s the %.0f deg precession limit (peak %.1f deg, sea state %zu)", sep,
                           p.precession_limit * deg, pr * deg, ipr);
                printf(": it is not a feasible design; the refined one is the best that keeps every rating "
                       "in the time domain\n");
            } else if (r.mean_net_power < rtd.mean_net_power) {
                printf("note: the linear optimum keeps the ratings in the time domain here and makes more "
                       "power there (%.4g W > %.4g W): the refinement's budget (--refine-evals) was too small\n",
                       rtd.mean_net_power, r.mean_net_power);
            } else if (r.mean_net_power < a->mean_net_power_linear) {
                printf("why the time-domain power is lower than the linear model's: the nonlinear gyro and the "
                       "limits acting on the time series (describing-function effect), not a broken rating\n");
            }
        }
        printf("%-44s %12.4g %12.4g\n", "energy per year [kWh]", a->aep_kwh, r.aep_kwh);
        printf("%-44s %12.4g %12.4g\n", "max peak precession [deg]", a->max_precession * deg,
               r.max_precession * deg);
        printf("%-44s %12.4g %12.4g\n", "capture width (absorbed / flux) [m]", a->capture_width, r.capture_width);
        if (!isnan(r.setting))
            printf("%-44s %12.4g %12.4g\n", "precession limit setting [deg] (mean if schedule)",
                   a->setting * deg, r.setting * deg);
        printf("%-44s %12.3g %12.3g\n", "slowest decay max Re(lambda) [1/s]", a->max_real_eig, r.max_real_eig);
        printf("active constraints: 0x%x%s%s%s%s%s%s%s\n", r.active,
               r.active & GW_DESIGN_ACTIVE_PRECESSION ? " precession" : "",
               r.active & GW_DESIGN_ACTIVE_TORQUE ? " torque" : "", r.active & GW_DESIGN_ACTIVE_POWER ? " power" : "",
               r.active & GW_DESIGN_ACTIVE_MOTOR ? " motor" : "", r.active & GW_DESIGN_ACTIVE_SPEED ? " max-speed" : "",
               r.active & GW_DESIGN_ACTIVE_INERTIA ? " inertia-bound" : "",
               r.active & GW_DESIGN_ACTIVE_GAINS ? " gain-bound" : "");
        if (r.active & GW_DESIGN_ACTIVE_SETTING) printf("  (and the precession limit setting at a bound)\n");
        if (r.refined)
            printf("time-domain accuracy: energy balance closes to %.2g (relative, worst sea state)\n",
                   r.max_energy_residual);
        if (schedule)
            printf("evaluations: %zu linear, %zu time-domain (single sea-state runs)\n", r.evaluations_linear,
                   r.evaluations_time);
        else
            printf("evaluations: %zu linear, %zu time-domain (each all %zu sea states)\n", r.evaluations_linear,
                   r.evaluations_time, ns);
    }

    /* per sea state: the power matrix */
    char path[2048], path2[2048];
    snprintf(path, sizeof path, "%s/design_site_seas.csv", out);
    FILE *f = fopen(path, "w");
    if (!f) {
        fprintf(stderr, "design_site: cannot write %s\n", path);
        return 1;
    }
    fprintf(f, "hs_m,tp_s,probability,stiffness_Nm_rad,damping_Nms_rad,absorbed_W,net_W,net_linear_W,flux_W_m,"
               "capture_width_m,precession_deg,peak_power_W,motor_peak_W,status,setting_deg\n");
    for (size_t i = 0; i < ns; ++i)
        fprintf(f, "%.4g,%.4g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.4g,%.6g,%.6g,%s,%.6g\n", seas[i].hs,
                seas[i].tp, seas[i].probability, seas[i].stiffness, seas[i].damping, seas[i].absorbed_power,
                seas[i].net_power, seas[i].net_power_linear, seas[i].flux, seas[i].capture_width,
                seas[i].precession * deg, seas[i].peak_power, seas[i].motor_peak_power,
                gw_status_name((gw_status)seas[i].status), seas[i].setting * deg);
    fclose(f);

    /* the objective around the optimum (linear model): k and c scaled 0.2..2 x */
    snprintf(path2, sizeof path2, "%s/design_site_objective.csv", out);
    f = fopen(path2, "w");
    if (!f) return 1;
    fprintf(f, "k_over_kopt,c_over_copt,net_W,precession_over_limit\n");
    if (!schedule) {
        const int n = 31;
        for (int a = 0; a < n; ++a) {
            for (int b = 0; b < n; ++b) {
                double fk = 0.2 + 1.8 * a / (n - 1), fc = 0.2 + 1.8 * b / (n - 1);
                double k = fk * r.stiffness, c = fc * r.damping;
                gw_design_result e;
                e.struct_size = sizeof e;
                double v = NAN, q = NAN;
                if (gw_design_evaluate(&p, r.spin_inertia, r.spin_speed, 1, &k, &c, GW_DESIGN_STAGE_LINEAR, &e,
                                       NULL, 0) == GW_OK)
                    v = e.mean_net_power, q = e.max_precession / p.precession_limit;
                fprintf(f, "%.4f,%.4f,%.6g,%.6g\n", fk, fc, v, q);
            }
            fprintf(f, "\n");
        }
    }
    fclose(f);
    if (!csv) printf("-> %s, %s\n", path, path2);

    if (system("command -v gnuplot >/dev/null 2>&1") == 0) {
        FILE *gp = popen("gnuplot", "w");
        if (gp) {
            fprintf(gp,
                    "set terminal pngcairo noenhanced size 1000,700\nset output '%s/design_site_power_matrix.png'\n"
                    "set datafile separator ','\nset title 'net electrical power per sea state [W] at the optimum "
                    "(J %.3g kg m^2, %.0f rpm, k %.4g, c %.4g)'\n"
                    "set xlabel 'Tp [s]'\nset ylabel 'Hs [m]'\nset palette rgb 33,13,10\nset cblabel 'W'\nunset key\n"
                    "plot '%s' skip 1 using 2:1:7 with points pt 5 ps 6 palette, '' skip 1 using 2:1:(sprintf('%%.0f', $7)) "
                    "with labels offset 0,1.6 font ',9'\n",
                    out, r.spin_inertia, r.spin_speed / RPM, r.stiffness, r.damping, path);
            if (!schedule)
                fprintf(gp,
                        "set output '%s/design_site_objective.png'\nset title 'mean net power [W], linear model, "
                        "around the optimum'\nset xlabel 'k / k_opt'\nset ylabel 'c / c_opt'\n"
                        "set view map\nset contour base\nset cntrparam levels 12\nunset surface\nset pm3d at b\n"
                        "set key off\nset label 1 'optimum' at 1,1,0 point pt 2 ps 3 lc rgb 'black' tc rgb 'black' "
                        "offset 1,1 front\nset label 2 'white: precession limit exceeded (infeasible)' at graph "
                        "0.02,0.04 front\nsplot '%s' skip 1 using 1:2:($4 > 1.000001 ? 1/0 : $3) with lines lc rgb 'black'\n",
                        out, path2);
            if (pclose(gp) == 0 && !csv) printf("plots: %s/design_site_power_matrix.png, %s/design_site_objective.png\n", out, out);
        }
    }
    free(seas), free(seas_lin), free(seas_tdl);
    gw_design_scatter_free(sc);
    return 0;
}
