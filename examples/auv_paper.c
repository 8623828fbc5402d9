/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * auv_paper: reproduces the seed paper's gyroscopic AUV case
 * (docs/physics.md section 9) with gyrowec and prints the paper's numbers
 * beside gyrowec's. The hull is I55 = 5418 kg m^2, G = 176604 N m/rad, the
 * radiation kernel of the paper's Eq. 19 (realised by gw_radfit_from_tf +
 * gw_radfit_state_space) and A_inf = 4453.64 kg m^2; the gyro is J = 3.07,
 * I = 1.53 kg m^2 held at 2400 rpm; the excitation is 9434 sin(4.31 t) N m.
 * Three 200 s runs at dt = 0.01 s from rest: without the gyro, with the
 * paper's PTO (k = 57.02 = J w^2, c = 40) and with the resonant
 * k = I_eps w^2 = 28.42 (c = 40). Amplitudes are half peak-to-peak over the
 * last 20 whole wave periods; the mean power is the PTO energy over those
 * periods. Two instantaneous powers are reported, named everywhere alike
 * (docs/physics.md section 8):
 *   P_shaft(t) = -T eps'   the PTO shaft power, the physical one (its mean is
 *                          "the power"; its RMS includes the reactive k eps eps');
 *   P_d(t)     = c eps'^2  the damping term alone, the paper's P_d (the
 *                          paper's "rms 1300 W" and peak 3085 W are of P_d).
 * Over whole periods both have the same mean.
 *
 * Usage: auv_paper [--out DIR] (see --help). Writes DIR/auv_paper.csv and,
 * when gnuplot is on PATH, DIR/auv_paper.png; DIR defaults to auv_paper_out/
 * in the build tree (examples/gw_example.h).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gyrowec/gyrowec.h>

#include "gw_example.h"

#define PI 3.14159265358979323846
#define DT 0.01
#define NSTEPS 20000 /* 200 s */
#define OMEGA 4.31
#define NPER 20 /* steady window: the last 20 whole wave periods */

typedef struct run {
    const char *label;
    double k, c;
    int gyro;
    /* results */
    double pitch_amp, prec_amp, pd_peak, p_mean, pd_rms, shaft_rms, motor_peak, shaft_peak, max_eps;
    double energy_residual;
    /* time series (NSTEPS + 1 samples) */
    float *pitch, *prec, *power, *shaft, *motor;
} run;

static int check(gw_status st, const char *what)
{
    if (st != GW_OK) {
        fprintf(stderr, "auv_paper: %s failed: %s (%s)\n", what, gw_status_name(st), gw_strerror(st));
        return 1;
    }
    return 0;
}

static int simulate(const gw_hull_params *hull, run *r)
{
    gw_gyro_params g;
    gw_pto_params p;
    gw_sim_params sp;
    gw_sim *s = NULL;
    gw_sim_energy e0 = {.struct_size = sizeof(gw_sim_energy)}, ea = {.struct_size = sizeof(gw_sim_energy)}, eb = {.struct_size = sizeof(gw_sim_energy)};
    const gw_wave_component wc = {9434.0, OMEGA, -PI / 2}; /* 9434 sin(4.31 t) */
    const gw_wave wave = {1, &wc};
    const size_t nwin = (size_t)(NPER * 2 * PI / OMEGA / DT + 0.5);
    const size_t kwin = NSTEPS - nwin;
    double pmax = -1e300, pmin = 1e300, emax = -1e300, emin = 1e300, sum2 = 0, sum2s = 0;
    size_t i, nw = 0;

    gw_gyro_params_init(&g);
    g.spin_inertia = 3.07;
    g.transverse_inertia = 1.53;
    g.spin_speed = 2400.0 * 2 * PI / 60;
    g.model = GW_GYRO_FULL;
    g.spin_mode = GW_SPIN_HELD;
    gw_pto_params_init(&p);
    p.stiffness = r->k;
    p.damping = r->c;
    gw_sim_params_init(&sp);
    sp.dt = DT;
    if (check(gw_sim_create(&sp, hull, r->gyro ? &g : NULL, r->gyro ? &p : NULL, &wave, &s), "gw_sim_create"))
        return 1;
    gw_sim_get_energy(s, &e0);
    r->pd_peak = r->motor_peak = r->shaft_peak = r->max_eps = 0;
    for (i = 0; i <= NSTEPS; ++i) {
        gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
        if (i > 0 && check(gw_sim_step(s, 1), "gw_sim_step")) {
            gw_sim_free(s);
            return 1;
        }
        gw_sim_get_state(s, &x);
        r->pitch[i] = (float)(x.pitch * 180 / PI);
        r->prec[i] = (float)(x.precession * 180 / PI);
        r->power[i] = (float)x.pto_damping_power;
        r->shaft[i] = (float)x.pto_power;
        r->motor[i] = (float)x.motor_torque;
        if (fabs(x.precession) > r->max_eps) r->max_eps = fabs(x.precession);
        if (i == kwin) gw_sim_get_energy(s, &ea);
        if (i > kwin) { /* samples of the window (kwin, NSTEPS] */
            pmax = fmax(pmax, x.pitch);
            pmin = fmin(pmin, x.pitch);
            emax = fmax(emax, x.precession);
            emin = fmin(emin, x.precession);
            sum2 += x.pto_damping_power * x.pto_damping_power;
            sum2s += x.pto_power * x.pto_power;
            r->pd_peak = fmax(r->pd_peak, x.pto_damping_power);
            r->shaft_peak = fmax(r->shaft_peak, x.pto_power);
            r->motor_peak = fmax(r->motor_peak, fabs(x.motor_torque));
            nw++;
        }
    }
    gw_sim_get_energy(s, &eb);
    r->pitch_amp = 0.5 * (pmax - pmin) * 180 / PI;
    r->prec_amp = r->gyro ? 0.5 * (emax - emin) * 180 / PI : 0;
    r->p_mean = (eb.pto_energy - ea.pto_energy) / ((double)nwin * DT);
    r->pd_rms = sqrt(sum2 / (double)nw);
    r->shaft_rms = sqrt(sum2s / (double)nw);
    {
        double res = eb.excitation_work + eb.motor_work - (eb.mechanical_energy - e0.mechanical_energy) -
                     eb.pto_energy - eb.radiated_energy - eb.damping_loss;
        r->energy_residual = fabs(res) / fabs(eb.excitation_work);
    }
    gw_sim_free(s);
    return 0;
}

static int write_csv(const char *path, run *runs, int nrun)
{
    FILE *f = fopen(path, "w");
    int i, j;
    if (!f) {
        fprintf(stderr, "auv_paper: cannot write %s: %s\n", path, strerror(errno));
        return 1;
    }
    fprintf(f, "# gyrowec auv_paper: FULL model, held spin 2400 rpm, tau = 9434 sin(4.31 t) N m, dt %.2f s\n", DT);
    fprintf(f, "t_s,pitch_nogyro_deg");
    for (j = 1; j < nrun; ++j)
        fprintf(f, ",pitch_%s_deg,precession_%s_deg,p_d_%s_W,p_shaft_%s_W,motor_torque_%s_Nm", runs[j].label,
                runs[j].label, runs[j].label, runs[j].label, runs[j].label);
    fprintf(f, "\n");
    for (i = 0; i <= NSTEPS; ++i) {
        fprintf(f, "%.2f,%.6g", i * DT, runs[0].pitch[i]);
        for (j = 1; j < nrun; ++j)
            fprintf(f, ",%.6g,%.6g,%.6g,%.6g,%.6g", runs[j].pitch[i], runs[j].prec[i], runs[j].power[i],
                    runs[j].shaft[i], runs[j].motor[i]);
        fprintf(f, "\n");
    }
    if (fclose(f) != 0) {
        fprintf(stderr, "auv_paper: error writing %s\n", path);
        return 1;
    }
    return 0;
}

static void plot(const char *dir, const char *csv)
{
    char gp[4096], png[4096], cmd[8400];
    FILE *f;
    if (!gwx_have_gnuplot()) {
        printf("gnuplot not on PATH: no plot\n");
        return;
    }
    if (gwx_fmt(gp, sizeof gp, "%s/auv_paper.gp", dir) || gwx_fmt(png, sizeof png, "%s/auv_paper.png", dir))
        return;
    f = fopen(gp, "w");
    if (!f) return;
    /* CSV columns: 1 t, 2 pitch (no gyro); k57: 3 pitch 4 precession 5 P_d 6 P_shaft 7 T_m;
       k28: 8 9 10 11 12. Keys sit above each panel (never over the curves),
       the same margins keep the three time axes aligned. */
    fprintf(f,
            "set terminal pngcairo size 1000,1000 noenhanced font ',11'\n"
            "set output '%s'\n"
            "set datafile separator ','\n"
            "set multiplot layout 3,1 title 'gyrowec: seed paper AUV case, last 10 s of 200 s (FULL model, 2400 rpm)'\n"
            "set xrange [190:200]\nset grid\nset lmargin 12\nset rmargin 4\n"
            "set key outside top center horizontal samplen 3\n"
            "set ylabel 'pitch [deg]'\n"
            "plot '%s' u 1:2 w l lw 2 lc rgb '#777777' t 'no gyro', '' u 1:3 w l lw 2 lc rgb '#0060c0' t 'k = 57.02 (paper)', "
            "'' u 1:8 w l lw 2 lc rgb '#d04000' t 'k = 28.42 (resonant)'\n"
            "set ylabel 'precession [deg]'\n"
            "plot '%s' u 1:4 w l lw 2 lc rgb '#0060c0' t 'k = 57.02 (paper)', '' u 1:9 w l lw 2 lc rgb '#d04000' t 'k = 28.42 (resonant)'\n"
            "set ylabel 'power [W]'\nset xlabel 't [s]'\n"
            "plot '%s' u 1:5 w l lw 2 lc rgb '#0060c0' t 'P_d = c eps''^2, k = 57.02', "
            "'' u 1:10 w l lw 2 lc rgb '#d04000' t 'P_d, k = 28.42', "
            "'' u 1:6 w l lw 1.5 dt 2 lc rgb 'black' t 'P_shaft = -T eps'', k = 57.02'\n"
            "unset multiplot\n",
            png, csv, csv, csv);
    fclose(f);
    if (gwx_fmt(cmd, sizeof cmd, "gnuplot '%s'", gp)) return;
    if (system(cmd) == 0) printf("plot:  %s\n", png);
    else printf("gnuplot failed: no plot\n");
}

static void usage(FILE *f, const char *prog)
{
    fprintf(f,
            "usage: %s [--out DIR]\n"
            "The seed paper's gyroscopic AUV (docs/physics.md section 9): three 200 s runs at dt = 0.01 s\n"
            "(no gyro; paper's PTO k = 57.02 N m/rad, c = 40 N m s/rad; resonant k = 28.42 N m/rad),\n"
            "the paper's numbers beside gyrowec's. No other inputs: the case is fixed.\n"
            "  --out DIR   output folder, created if needed (default: auv_paper_out/ in the build tree):\n"
            "              auv_paper.csv (time series: t [s], pitch and precession [deg], P_d and P_shaft [W],\n"
            "              spin-motor torque [N m]) and, with gnuplot on PATH, auv_paper.png\n"
            "  --help      this text\n",
            prog);
}

int main(int argc, char **argv)
{
    const char *given = NULL;
    const double num[4] = {6.3731e04, 1.4265e05, 9.8207e04, 0.0};
    const double den[5] = {1.0, 8.1557, 26.2967, 51.6648, 34.5994};
    const double a_inf = 4453.64;
    gw_radfit *fit = NULL;
    gw_hull_params hull;
    gw_gyro_params g;
    double k_res, kre, kim, bound;
    char csv[4200], dir[4096];
    run runs[3];
    int i, rc = 0;

    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
            given = argv[++i];
        } else if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            usage(stdout, argv[0]);
            return 0;
        } else {
            fprintf(stderr, "auv_paper: unknown option %s\n", argv[i]);
            usage(stderr, argv[0]);
            return 2;
        }
    }
    if (gwx_out_dir("auv_paper", given, dir, sizeof dir)) return 1;

    /* hull: the paper's Eq. 19 kernel realised as a state space */
    gw_hull_params_init(&hull);
    hull.inertia = 5418.0;
    hull.a_inf = a_inf;
    hull.restoring = 176604.0;
    if (check(gw_radfit_from_tf(4, num, den, a_inf, &fit), "gw_radfit_from_tf")) return 1;
    rc = check(gw_radfit_state_space(fit, &hull.radiation), "gw_radfit_state_space");
    gw_radfit_free(fit);
    if (rc) return 1;

    gw_gyro_params_init(&g);
    g.spin_inertia = 3.07;
    g.transverse_inertia = 1.53;
    if (check(gw_pto_resonant_stiffness(&g, OMEGA, &k_res), "gw_pto_resonant_stiffness")) return 1;
    if (check(gw_radiation_kernel(&hull.radiation, OMEGA, &kre, &kim), "gw_radiation_kernel")) return 1;
    bound = 9434.0 * 9434.0 / (8 * kre);

    memset(runs, 0, sizeof runs);
    runs[0].label = "nogyro";
    runs[1].label = "k57";
    runs[1].k = 57.02;
    runs[1].c = 40;
    runs[1].gyro = 1;
    runs[2].label = "k28";
    runs[2].k = k_res;
    runs[2].c = 40;
    runs[2].gyro = 1;
    for (i = 0; i < 3; ++i) {
        runs[i].pitch = malloc((NSTEPS + 1) * sizeof(float));
        runs[i].prec = malloc((NSTEPS + 1) * sizeof(float));
        runs[i].power = malloc((NSTEPS + 1) * sizeof(float));
        runs[i].shaft = malloc((NSTEPS + 1) * sizeof(float));
        runs[i].motor = malloc((NSTEPS + 1) * sizeof(float));
        if (!runs[i].pitch || !runs[i].prec || !runs[i].power || !runs[i].shaft || !runs[i].motor) {
            fprintf(stderr, "auv_paper: out of memory\n");
            rc = 1;
            goto done;
        }
        if (simulate(&hull, &runs[i])) {
            rc = 1;
            goto done;
        }
    }

    printf("gyrowec %s: the seed paper's AUV case (docs/physics.md section 9)\n", gw_version_string());
    printf("FULL gyro model, spin held at 2400 rpm, tau = 9434 sin(4.31 t) N m, dt = %.2f s, 200 s from rest\n", DT);
    printf("radiation: paper's Eq. 19 (order %zu state space), A_inf = %.2f kg m^2, B(4.31) = %.1f N m s/rad\n",
           hull.radiation.order, a_inf, kre);
    printf("statistics over the last %d wave periods (%.2f s); amplitude = half peak-to-peak;\n", NPER,
           NPER * 2 * PI / OMEGA);
    printf("P_shaft(t) = -T eps' (PTO shaft power), P_d(t) = c eps'^2 (the paper's P_d); "
           "mean absorbed power = PTO energy / window\n\n");
    printf("%-40s %-5s %9s %12s %12s\n", "quantity", "unit", "paper", "gyrowec", "gyrowec");
    printf("%-40s %-5s %9s %12s %12s\n", "", "", "", "k = 57.02", "k = 28.42");
    printf("%-40s %-5s %9s %12s %12s\n", "", "", "", "(paper's)", "(I_eps w^2)");
    printf("%-40s %-5s %9s %12.2f %12s\n", "pitch amplitude, without gyro", "deg", "10.63", runs[0].pitch_amp,
           "(same)");
    printf("%-40s %-5s %9s %12.2f %12.2f\n", "pitch amplitude, with gyro", "deg", "6.65", runs[1].pitch_amp,
           runs[2].pitch_amp);
    printf("%-40s %-5s %9s %12.1f %12.1f\n", "precession amplitude", "deg", "72.7", runs[1].prec_amp,
           runs[2].prec_amp);
    printf("%-40s %-5s %9s %12.0f %12.0f\n", "MEAN absorbed power (the power)", "W", "-", runs[1].p_mean,
           runs[2].p_mean);
    printf("%-40s %-5s %9s %12.0f %12.0f\n", "peak of P_d(t) = c eps'^2", "W", "3085", runs[1].pd_peak,
           runs[2].pd_peak);
    printf("%-40s %-5s %9s %12.0f %12.0f\n", "RMS of P_d(t) = c eps'^2", "W", "1300*", runs[1].pd_rms,
           runs[2].pd_rms);
    printf("%-40s %-5s %9s %12.0f %12.0f\n", "peak of P_shaft(t) = -T eps'", "W", "-", runs[1].shaft_peak,
           runs[2].shaft_peak);
    printf("%-40s %-5s %9s %12.0f %12.0f\n", "RMS of P_shaft(t) = -T eps'", "W", "-", runs[1].shaft_rms,
           runs[2].shaft_rms);
    printf("%-40s %-5s %9s %12.1f %12.1f\n", "spin-motor peak torque (held spin)", "N m", "-", runs[1].motor_peak,
           runs[2].motor_peak);
    printf("\n* the paper calls the RMS of P_d \"the power\"; the mean is the power, and no RMS is a power\n"
           "  level (docs/physics.md section 8).\n");
    printf("upper bound on the mean power for any PTO, |F|^2/(8 R_h): %.0f W\n", bound);
    printf("energy balance residual |W_exc + W_mot - dE - W_pto - W_rad - W_loss| / W_exc: %.1e, %.1e, %.1e\n",
           runs[0].energy_residual, runs[1].energy_residual, runs[2].energy_residual);

    if (gwx_fmt(csv, sizeof csv, "%s/auv_paper.csv", dir) || write_csv(csv, runs, 3)) {
        rc = 1;
        goto done;
    }
    printf("\ndata:  %s\n", csv);
    plot(dir, csv);
done:
    for (i = 0; i < 3; ++i) {
        free(runs[i].pitch);
        free(runs[i].prec);
        free(runs[i].power);
        free(runs[i].shaft);
        free(runs[i].motor);
    }
    return rc;
}
