/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * bench_long_run: the paper's case (order 4, regular wave, dt 0.01 s, PTO
 * k = I_eps w^2, c = 40) run for days of simulated time in caller memory, as
 * a vehicle that charges for days would run it; built against the double
 * library (bench_long_run) and the float runtime (bench_long_run_f). At each
 * checkpoint it prints the energy-balance residual (relative to the largest
 * energy term), the pitch amplitude over the last 20 s and the mean PTO power
 * from the energy counters over the whole run. Comparing the two builds'
 * rows shows how long a float simulator runs before anything degrades
 * (docs/embedding.md).
 * Usage: bench_long_run [--days D] [--controller] [--out FILE] [--compare FILE]
 *        [--max-residual R] [--motion-tol M]
 * --controller drives the PTO by a frequency-tracking controller in caller
 * memory (gw_control_init_static + gw_sim_set_controller, started 10 % below
 * the wave frequency) and prints its filtered frequency estimate and gains;
 * --out / --compare then include the estimate (issue 25: before v0.3 the
 * float controller stopped after 1.5 days, its float time stamps no longer
 * increasing).
 * --out writes the last checkpoint's residual, pitch amplitude and mean power
 * to FILE; --compare reads such a file (the double build's) and fails (exit
 * 1) unless |residual| <= R (default 1e-5) and the amplitude and the mean
 * power are within M (relative, default 1e-4) of the file's: the ctest
 * long_run_float (label long) runs the double build with --out, then the
 * float build with --compare.
 */
#include <gyrowec/gyrowec.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../tests/support/gw_paper.h"

static _Alignas(GW_SIM_ALIGN) unsigned char mem[GW_SIM_WORKSPACE_BYTES(1)];
static _Alignas(GW_CONTROL_ALIGN) unsigned char cmem[GW_CONTROL_WORKSPACE_BYTES];

static double residual(const gw_sim_energy *e, const gw_sim_energy *e0)
{
    double dE = (double)e->mechanical_energy - (double)e0->mechanical_energy;
    double res = (double)e->excitation_work + (double)e->motor_work - dE - (double)e->pto_energy -
                 (double)e->radiated_energy - (double)e->damping_loss;
    double scale = fmax(fmax(fabs((double)e->excitation_work), fabs(dE)),
                        fmax(fabs((double)e->pto_energy), fabs((double)e->radiated_energy)));
    return scale > 0 ? res / scale : 0;
}

int main(int argc, char **argv)
{
    double days = 30, max_res = 1e-5, motion_tol = 1e-4;
    int use_ctrl = 0;
    const char *out_path = NULL, *cmp_path = NULL;
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            printf("usage: %s [--days D] [--controller] [--out FILE] [--compare FILE] [--max-residual R]\n"
                   "       [--motion-tol M]\n"
                   "The paper's case for D days of simulated time at dt 0.01 s (default 30; 0 < D <= 400);\n"
                   "prints the energy-balance residual, the pitch amplitude [deg] over the last 20 s and the\n"
                   "mean PTO power [W] from the energy counters at 200 s, 2.4 h, 1, 3, 10, 30, 100, 400 days\n"
                   "(checkpoints up to D days).\n"
                   "  --controller     the PTO driven by a frequency-tracking controller (gw_control, started\n"
                   "                   at 0.9 x the wave frequency); prints its estimate w [rad/s], k, c;\n"
                   "                   --out/--compare include w. Default: the fixed PTO k = I_eps w^2, c = 40\n"
                   "  --out FILE       write the last checkpoint's residual, amplitude [deg], mean power [W]\n"
                   "                   to FILE (give a path in a build or output folder); default: no file\n"
                   "  --compare FILE   compare the last checkpoint with FILE (another build's --out): exit 1\n"
                   "                   unless |residual| <= R and amplitude and mean power are within M\n"
                   "  --max-residual R energy-balance residual bound [-] (default 1e-5)\n"
                   "  --motion-tol M   relative bound on the amplitude and mean power differences [-]\n"
                   "                   (default 1e-4)\n"
                   "Built as bench_long_run (double) and bench_long_run_f (float runtime).\n",
                   argv[0]);
            return 0;
        } else if (!strcmp(argv[i], "--days") && i + 1 < argc) {
            days = atof(argv[++i]);
        } else if (!strcmp(argv[i], "--controller")) {
            use_ctrl = 1;
        } else if (!strcmp(argv[i], "--out") && i + 1 < argc) {
            out_path = argv[++i];
        } else if (!strcmp(argv[i], "--compare") && i + 1 < argc) {
            cmp_path = argv[++i];
        } else if (!strcmp(argv[i], "--max-residual") && i + 1 < argc) {
            max_res = atof(argv[++i]);
        } else if (!strcmp(argv[i], "--motion-tol") && i + 1 < argc) {
            motion_tol = atof(argv[++i]);
        } else {
            fprintf(stderr, "bench_long_run: unknown option %s (see --help)\n", argv[i]);
            return 2;
        }
    }
    if (!(days > 0 && days <= 400)) {
        fprintf(stderr, "bench_long_run: --days must be in (0, 400]\n");
        return 2;
    }
    gw_sim_params sp;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_pto_params pto;
    gw_wave_component comp = gw_paper_component();
    gw_wave wave = {1, &comp};
    gw_sim *sim = NULL;
    gw_sim_params_init(&sp);
    gw_paper_hull(&hull);
    gw_paper_gyro(&gyro);
    gw_pto_params_init(&pto);
    if (gw_pto_resonant_stiffness(&gyro, comp.omega, &pto.stiffness) != GW_OK) return 1;
    pto.damping = 40;
    if (gw_sim_init_static(&sp, &hull, &gyro, &pto, &wave, mem, sizeof mem, &sim) != GW_OK) {
        fprintf(stderr, "bench_long_run: init failed\n");
        return 1;
    }
    gw_control *ctrl = NULL;
    if (use_ctrl) {
        gw_control_params cp;
        gw_control_params_init(&cp);
        cp.mode = GW_CONTROL_TRACKING;
        cp.omega_init = (gw_real)(0.9 * (double)comp.omega);
        if (gw_control_init_static(&cp, &hull, &gyro, cmem, sizeof cmem, &ctrl) != GW_OK ||
            gw_sim_set_controller(sim, ctrl) != GW_OK) {
            fprintf(stderr, "bench_long_run: controller init failed\n");
            return 1;
        }
    }
    const double dt = (double)sp.dt;
    const double checkpoints[] = {200, 8640, 86400, 3 * 86400, 10 * 86400, 30 * 86400, 100 * 86400, 400 * 86400};
    gw_sim_energy e0 = {.struct_size = sizeof(gw_sim_energy)}, e = e0;
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
    gw_sim_get_energy(sim, &e0);
    printf("gyrowec %s, %s build, dt %g s%s\n", gw_version_string(), sizeof(gw_real) == 4 ? "float" : "double", dt,
           use_ctrl ? ", tracking controller" : "");
    printf("%14s %14s %16s %14s", "t [s]", "residual", "pitch amp [deg]", "mean P [W]");
    if (use_ctrl) printf(" %14s %12s %12s", "w est [rad/s]", "k", "c");
    printf("\n");
    unsigned long long step = 0;
    double last_res = 0, last_amp = 0, last_p = 0, last_w = 0;
    for (size_t c = 0; c < sizeof checkpoints / sizeof checkpoints[0] && checkpoints[c] <= days * 86400 + 1; ++c) {
        const unsigned long long end = (unsigned long long)(checkpoints[c] / dt + 0.5);
        const unsigned long long win = (unsigned long long)(20.0 / dt + 0.5);
        double amp = 0;
        while (step < end) {
            unsigned long long chunk = end - win > step ? end - win - step : 1;
            if (chunk > 100000) chunk = 100000;
            gw_status st = gw_sim_step(sim, (size_t)chunk);
            if (st != GW_OK) {
                fprintf(stderr, "bench_long_run: step failed (%s) in the %llu steps after step %llu (t %.0f s)\n",
                        gw_status_name(st), chunk, step, (double)step * dt);
                return 1;
            }
            step += chunk;
            if (step + win > end) {
                gw_sim_get_state(sim, &x);
                amp = fmax(amp, fabs((double)x.pitch));
            }
        }
        gw_sim_get_energy(sim, &e);
        last_res = residual(&e, &e0);
        last_amp = amp * 180 / 3.14159265358979323846;
        last_p = (double)e.pto_energy / checkpoints[c];
        printf("%14.0f %14.3e %16.6f %14.3f", checkpoints[c], last_res, last_amp, last_p);
        if (ctrl) {
            gw_control_status cs = {.struct_size = sizeof cs};
            gw_control_get_status(ctrl, &cs);
            last_w = (double)cs.omega_filtered;
            printf(" %14.9f %12.6f %12.6f", last_w, (double)cs.stiffness, (double)cs.damping);
        }
        printf("\n");
        fflush(stdout);
    }
    if (out_path) {
        FILE *f = fopen(out_path, "w");
        if (!f || fprintf(f, "%.9e %.9e %.9e %.9e\n", last_res, last_amp, last_p, last_w) < 0 || fclose(f) != 0) {
            fprintf(stderr, "bench_long_run: cannot write %s\n", out_path);
            return 1;
        }
    }
    if (cmp_path) {
        double r0, a0, p0, w0 = 0;
        FILE *f = fopen(cmp_path, "r");
        if (!f || fscanf(f, "%lf %lf %lf %lf", &r0, &a0, &p0, &w0) != 4) {
            fprintf(stderr, "bench_long_run: cannot read %s\n", cmp_path);
            if (f) fclose(f);
            return 1;
        }
        fclose(f);
        const double da = fabs(last_amp - a0) / fabs(a0), dp = fabs(last_p - p0) / fabs(p0);
        const double dw = ctrl ? fabs(last_w - w0) / fabs(w0) : 0;
        printf("against %s: residual %.3e (bound %.1e), amplitude %.3e, mean power %.3e, frequency estimate "
               "%.3e relative (bound %.1e)\n", cmp_path, last_res, max_res, da, dp, dw, motion_tol);
        if (!(fabs(last_res) <= max_res) || !(da <= motion_tol) || !(dp <= motion_tol) || !(dw <= motion_tol)) {
            fprintf(stderr, "bench_long_run: FAILED against %s\n", cmp_path);
            return 1;
        }
    }
    return 0;
}
