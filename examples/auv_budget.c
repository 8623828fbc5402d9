/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * auv_budget: what the harvested power buys an AUV. Mean absorbed power of
 * the seed paper's gyroscopic harvester (FULL model, time domain) in the
 * paper's regular wave and in three JONSWAP sea states, set against the
 * vehicles (Table 1: demand, battery energy, endurance) and the sensors
 * (Table 4) of the paper's data: which loads it covers, and how much longer
 * each vehicle lasts when the harvest offsets its demand:
 *   endurance' = E / (P_demand - P_harvest), or indefinite when P_harvest >= P_demand.
 * The mean absorbed power is "the power". Beside it, named as in auv_paper and
 * docs/physics.md section 8: the RMS of P_shaft(t) = -T eps' (the PTO shaft
 * power) and the RMS of P_d(t) = c eps'^2 (the paper's P_d, whose RMS is the
 * paper's "1300 W"); neither RMS is a power level.
 *
 * Caveat: the harvest is that of the paper's 7 m, 1703 kg hull for every
 * vehicle (as the paper compares); a smaller hull would harvest less. Sea
 * states use a flat excitation RAO of 9434 N m per metre of wave amplitude
 * (see power_matrix and docs/analysis.md).
 *
 * Usage: auv_budget [DATA_DIR] [--case N] [--rpm R]  (see --help)
 *   DATA_DIR holds auv_vehicles.csv and auv_sensors.csv (default: the shared
 *   data the build was configured with, GW_DATA_DIR/paper);
 *   --case 0..4 selects the harvest used for the endurance and sensor tables
 *   (default 3: JONSWAP Hs 1 m, Tp 1.5 s). Writes no files.
 */
#include <gyrowec/gyrowec.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gw_example.h"
#include "common/file_io.h" /* the library's own guard, compiled in (lib/io/file_io.c) */

#ifndef GW_EXAMPLES_DATA_DIR
#  define GW_EXAMPLES_DATA_DIR "../shared/data"
#endif

#define PI 3.14159265358979323846
#define NCASE 5
#define MAXROWS 64

typedef struct vehicle {
    char name[64];
    double mass, energy_kwh, endurance_h, power_w;
} vehicle;

typedef struct sensor {
    char name[96], mode[48];
    double pmin, pmax;
} sensor;

/* Splits a CSV line in place (no quoted fields in these files). */
static int split(char *line, char **f, int max)
{
    int n = 0;
    char *s = line;
    while (n < max) {
        f[n++] = s;
        char *c = strchr(s, ',');
        if (!c) break;
        *c = '\0';
        s = c + 1;
    }
    char *nl = strpbrk(f[n - 1], "\r\n");
    if (nl) *nl = '\0';
    return n;
}

static int read_rows(const char *path, int want, char rows[][256], int max)
{
    /* a regular file only, size-capped (common/file_io.h): a FIFO or
       /dev/zero given as the table would block or never end */
    FILE *f = gwi_fopen_regular(path, GWI_TEXT_MAX_BYTES, NULL, NULL, NULL, 0);
    char line[512];
    int n = 0, header = 0;
    if (!f) return -1;
    while (fgets(line, sizeof line, f) && n < max) {
        if (line[0] == '#' || line[0] == '\n') continue;
        if (!header) { header = 1; continue; }
        char tmp[512];
        char *fl[16];
        memcpy(tmp, line, sizeof tmp);
        if (split(tmp, fl, 16) < want) continue;
        size_t len = strlen(line);
        if (len > 255) len = 255;
        memcpy(rows[n], line, len);
        rows[n++][len] = '\0';
    }
    fclose(f);
    return n;
}

/* One case as gw_sweep_point computes it (same duration, whole-period
 * window, samples at every step of the window including its start), with the
 * two RMS of section 8 of docs/physics.md. */
typedef struct harvest_stats {
    double mean, rms_shaft, rms_d;
} harvest_stats;

static int run_case(const gw_sweep_params *p, const gw_wave *w, double wd, harvest_stats *out)
{
    const double dt = p->sim->dt;
    size_t ntot = (size_t)llround(p->duration / dt), nwin, k;
    double win = floor(p->window / (2 * PI / wd) + 1e-9) * (2 * PI / wd), s2 = 0, d2 = 0;
    gw_sim *sim = NULL;
    gw_sim_energy e0 = {.struct_size = sizeof e0}, e1 = {.struct_size = sizeof e1};
    gw_sim_state x = {.struct_size = sizeof x};
    nwin = (size_t)llround(win / dt);
    if (gw_sim_create(p->sim, p->hull, p->gyro, p->pto, w, &sim) != GW_OK) return 1;
    int bad = gw_sim_step(sim, ntot - nwin) != GW_OK || gw_sim_get_energy(sim, &e0) != GW_OK;
    for (k = 0; k <= nwin && !bad; ++k) {
        if (k > 0) bad |= gw_sim_step(sim, 1) != GW_OK;
        bad |= gw_sim_get_state(sim, &x) != GW_OK;
        s2 += x.pto_power * x.pto_power;
        d2 += x.pto_damping_power * x.pto_damping_power;
    }
    bad |= gw_sim_get_energy(sim, &e1) != GW_OK;
    gw_sim_free(sim);
    if (bad) return 1;
    out->mean = (e1.pto_energy - e0.pto_energy) / ((double)nwin * dt);
    out->rms_shaft = sqrt(s2 / (double)(nwin + 1));
    out->rms_d = sqrt(d2 / (double)(nwin + 1));
    return 0;
}

static void usage(FILE *f, const char *prog)
{
    fprintf(f,
            "usage: %s [DATA_DIR] [--case N] [--rpm R]\n"
            "Mean harvested power of the paper's gyro AUV (FULL model, 300 s runs, 240 s window) in its\n"
            "regular wave and three JONSWAP seas, against the vehicles and sensors of the paper's tables.\n"
            "  DATA_DIR   folder with auv_vehicles.csv and auv_sensors.csv\n"
            "             (default %s/paper)\n"
            "  --case N   harvest used for the endurance and sensor tables, 0..4 (default 3):\n"
            "             0 paper wave + paper gains, 1 paper wave + tuned gains,\n"
            "             2..4 JONSWAP Hs 0.5, 1.0, 1.5 m, Tp 1.5 s (flat RAO 9434 N m/m)\n"
            "  --rpm R    flywheel speed [rpm], 100..10000 (default 2400)\n"
            "  --help     this text\n"
            "Writes no files (the tables go to stdout).\n",
            prog, GW_EXAMPLES_DATA_DIR);
}

int main(int argc, char **argv)
{
    char dirbuf[4096];
    const char *dir = NULL;
    int sel = 3;
    double rpm = 2400.0;
    for (int i = 1; i < argc; ++i) {
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        double d;
        long l;
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            usage(stdout, argv[0]);
            return 0;
        } else if (!strcmp(argv[i], "--case") && !gwx_parse_long(v, 0, NCASE - 1, &l)) sel = (int)l, ++i;
        else if (!strcmp(argv[i], "--rpm") && !gwx_parse_double(v, 100, 10000, &d)) rpm = d, ++i;
        else if (argv[i][0] != '-' && !dir) dir = argv[i];
        else {
            fprintf(stderr, "auv_budget: bad option or value: %s%s%s\n", argv[i], v ? " " : "", v ? v : "");
            usage(stderr, argv[0]);
            return 2;
        }
    }
    if (!dir) {
        snprintf(dirbuf, sizeof dirbuf, "%s/paper", GW_EXAMPLES_DATA_DIR);
        dir = dirbuf;
    }

    /* ---- data ---- */
    static char rows[MAXROWS][256];
    vehicle veh[MAXROWS];
    sensor sen[MAXROWS];
    char path[4200];
    snprintf(path, sizeof path, "%s/auv_vehicles.csv", dir);
    int nv = read_rows(path, 7, rows, MAXROWS);
    if (nv < 0) {
        fprintf(stderr, "cannot read %s (give the data directory as the first argument)\n", path);
        return 1;
    }
    for (int i = 0; i < nv; ++i) {
        char *f[16] = {0};
        if (split(rows[i], f, 16) < 7) return 1; /* read_rows kept only complete rows */
        snprintf(veh[i].name, sizeof veh[i].name, "%.*s", (int)sizeof veh[i].name - 1, f[0]);
        veh[i].mass = atof(f[1]);
        veh[i].energy_kwh = atof(f[4]);
        veh[i].endurance_h = atof(f[5]);
        veh[i].power_w = atof(f[6]);
    }
    snprintf(path, sizeof path, "%s/auv_sensors.csv", dir);
    int ns = read_rows(path, 4, rows, MAXROWS);
    if (ns < 0) {
        fprintf(stderr, "cannot read %s\n", path);
        return 1;
    }
    for (int i = 0; i < ns; ++i) {
        char *f[16] = {0};
        if (split(rows[i], f, 16) < 4) return 1; /* read_rows kept only complete rows */
        snprintf(sen[i].name, sizeof sen[i].name, "%.*s", (int)sizeof sen[i].name - 1, f[0]);
        snprintf(sen[i].mode, sizeof sen[i].mode, "%.*s", (int)sizeof sen[i].mode - 1, f[1]);
        sen[i].pmin = atof(f[2]);
        sen[i].pmax = atof(f[3]);
    }

    /* ---- harvest: the paper's AUV ---- */
    gw_sweep_params p;
    static gw_sim_params sw_sim;
    static gw_hull_params sw_hull;
    static gw_gyro_params sw_gyro;
    static gw_pto_params sw_pto;
    if (gwx_paper_sweep(&p, &sw_sim, &sw_hull, &sw_gyro, &sw_pto) != 0)
        return 1;
    sw_gyro.spin_speed = rpm * 2 * PI / 60;
    p.duration = 300.0, p.window = 240.0;
    p.threads = 1;

    const char *cname[NCASE] = {"paper wave, paper gains", "paper wave, tuned", "JONSWAP Hs 0.5 Tp 1.5",
                                "JONSWAP Hs 1.0 Tp 1.5", "JONSWAP Hs 1.5 Tp 1.5"};
    double harvest[NCASE], rms_shaft[NCASE], rms_d[NCASE];
    static gw_wave_component comp[3][150];
    gw_wave_component reg = {9434.0, 4.31, -PI / 2};
    const double wp = 2 * PI / 1.5;
    for (int c = 0; c < NCASE; ++c) {
        gw_wave w = {1, &reg};
        double wd = 4.31;
        gw_linear_optimum o = {.struct_size = sizeof(gw_linear_optimum)};
        if (c >= 2) {
            gw_sea_params sp;
            gw_sea_params_init(&sp);
            sp.hs = c == 2 ? 0.5 : c == 3 ? 1.0 : 1.5;
            sp.tp = 1.5;
            sp.components = 150;
            sp.omega_min = 0.5 * wp, sp.omega_max = 3 * wp;
            sp.seed = 7;
            if (gw_sea_wave(&sp, NULL, comp[c - 2], 150, &w) != GW_OK) return 1;
            for (int k = 0; k < 150; ++k) comp[c - 2][k].amplitude *= 9434.0;
            wd = wp;
        }
        if (gw_linear_optimize(&sw_hull, &sw_gyro, wd, 1.0, INFINITY, &o) != GW_OK) return 1;
        sw_pto.stiffness = c == 0 ? 57.02 : o.k_resonant;
        sw_pto.damping = c == 0 ? 40.0 : o.c_tuned;
        p.waves = &w, p.n_waves = 1, p.wave_omega = &wd;
        harvest_stats hsx;
        if (run_case(&p, &w, wd, &hsx)) {
            fprintf(stderr, "auv_budget: the run of case %d failed\n", c);
            return 1;
        }
        harvest[c] = hsx.mean;
        rms_shaft[c] = hsx.rms_shaft;
        rms_d[c] = hsx.rms_d;
    }

    printf("Harvested power, paper AUV, %.0f rpm (FULL model, %.0f s window of whole periods)\n", rpm,
           p.window);
    printf("  %-30s %12s %16s %13s\n", "case", "MEAN [W]", "RMS P_shaft [W]", "RMS P_d [W]");
    printf("  %-30s %12s %16s %13s\n", "", "(the power)", "(-T eps')", "(c eps'^2)");
    for (int c = 0; c < NCASE; ++c)
        printf("  [%d] %-26s %12.1f %16.1f %13.1f%s\n", c, cname[c], harvest[c], rms_shaft[c], rms_d[c],
               c == sel ? "  <- used below" : "");
    printf("  (paper: \"1300 W\" for its regular wave is the RMS of P_d, not the mean; docs/physics.md 8-9)\n\n");

    printf("%-18s %8s %8s %9s %9s | coverage P_h / P_demand per case [%%]\n", "vehicle", "P [W]",
           "E [kWh]", "end. [h]", "E/P [h]");
    for (int i = 0; i < nv; ++i) {
        printf("%-18s %8.0f %8.1f %9.1f %9.1f |", veh[i].name, veh[i].power_w, veh[i].energy_kwh,
               veh[i].endurance_h, 1000 * veh[i].energy_kwh / veh[i].power_w);
        for (int c = 0; c < NCASE; ++c) printf(" %6.0f", 100 * harvest[c] / veh[i].power_w);
        printf("\n");
    }
    const double ph = harvest[sel];
    printf("\nEndurance with case [%d] (%.1f W): E / (P_demand - P_harvest)\n", sel, ph);
    printf("%-18s %10s %12s %8s\n", "vehicle", "E/P [h]", "with [h]", "gain");
    for (int i = 0; i < nv; ++i) {
        double e = 1000 * veh[i].energy_kwh, base = e / veh[i].power_w;
        if (ph >= veh[i].power_w)
            printf("%-18s %10.1f %12s %8s\n", veh[i].name, base, "indefinite", "-");
        else {
            double with = e / (veh[i].power_w - ph);
            printf("%-18s %10.1f %12.1f %7.0f%%\n", veh[i].name, base, with, 100 * (with / base - 1));
        }
    }
    printf("\nSensor loads covered by case [%d] (%.1f W), by their maximum power:\n", sel, ph);
    double total_typ = 0.0;
    int covered = 0;
    for (int i = 0; i < ns; ++i) {
        int ok = sen[i].pmax <= ph;
        covered += ok;
        if (!strncmp(sen[i].mode, "typ", 3)) total_typ += sen[i].pmax;
        printf("  %-3s %-46s %-22s %7.3g W\n", ok ? "yes" : "no", sen[i].name, sen[i].mode, sen[i].pmax);
    }
    printf("%d of %d sensor modes covered; all 'typ' modes together need %.1f W (%s)\n", covered, ns,
           total_typ, total_typ <= ph ? "covered" : "not covered");
    return 0;
}
