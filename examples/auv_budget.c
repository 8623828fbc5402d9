/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * auv_budget: what the harvested power buys an AUV. Mean absorbed power of
 * the seed paper's gyroscopic harvester (FULL model, time domain) in the
 * paper's regular wave and in three JONSWAP sea states, set against the
 * vehicles (Table 1: demand, battery energy, endurance) and the sensors
 * (Table 4) of the paper's data: which loads it covers, and how much longer
 * each vehicle lasts when the harvest offsets its demand:
 *   endurance' = E / (P_demand - P_harvest), or indefinite when P_harvest >= P_demand.
 * The mean power is "the power" (never the RMS of P(t), which the paper quotes).
 *
 * Caveat: the harvest is that of the paper's 7 m, 1703 kg hull for every
 * vehicle (as the paper compares); a smaller hull would harvest less. Sea
 * states use a flat excitation RAO of 9434 N m per metre of wave amplitude
 * (see power_matrix and docs/analysis.md).
 *
 * Usage: auv_budget [DATA_DIR] [--case N] [--rpm R]
 *   DATA_DIR holds auv_vehicles.csv and auv_sensors.csv (default ../shared/data/paper,
 *   relative to the current directory, i.e. run it from the repository root);
 *   --case 0..4 selects the harvest used for the endurance and sensor tables
 *   (default 3: JONSWAP Hs 1 m, Tp 1.5 s).
 */
#include <gyrowec/gyrowec.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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
    FILE *f = fopen(path, "r");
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

int main(int argc, char **argv)
{
    const char *dir = "../shared/data/paper";
    int sel = 3;
    double rpm = 2400.0;
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--case") && i + 1 < argc) sel = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--rpm") && i + 1 < argc) rpm = atof(argv[++i]);
        else if (!strcmp(argv[i], "--help")) {
            fprintf(stderr, "usage: %s [DATA_DIR] [--case 0..4] [--rpm R]\n", argv[0]);
            return 0;
        } else dir = argv[i];
    }
    if (sel < 0 || sel >= NCASE) sel = 3;

    /* ---- data ---- */
    static char rows[MAXROWS][256];
    vehicle veh[MAXROWS];
    sensor sen[MAXROWS];
    char path[1024];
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
    const double num[4] = {6.3731e4, 1.4265e5, 9.8207e4, 0.0};
    const double den[5] = {1.0, 8.1557, 26.2967, 51.6648, 34.5994};
    gw_radfit *fit = NULL;
    sw_hull.inertia = 5418.0, sw_hull.a_inf = 4453.64, sw_hull.restoring = 176604.0;
    if (gw_radfit_from_tf(4, num, den, sw_hull.a_inf, &fit) != GW_OK ||
        gw_radfit_state_space(fit, &sw_hull.radiation) != GW_OK)
        return 1;
    gw_radfit_free(fit);
    sw_gyro.spin_inertia = 3.07, sw_gyro.transverse_inertia = 1.53;
    sw_gyro.spin_speed = rpm * 2 * PI / 60;
    p.duration = 300.0, p.window = 240.0;
    p.threads = 1;

    const char *cname[NCASE] = {"paper wave, paper gains", "paper wave, tuned", "JONSWAP Hs 0.5 Tp 1.5",
                                "JONSWAP Hs 1.0 Tp 1.5", "JONSWAP Hs 1.5 Tp 1.5"};
    double harvest[NCASE], rmsp[NCASE];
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
        gw_sweep_result r = {.struct_size = sizeof(gw_sweep_result)};
        if (gw_sweep_point(&p, 0, &r) != GW_OK || r.status != GW_OK) return 1;
        harvest[c] = r.mean_power;
        rmsp[c] = r.rms_power;
    }

    printf("Harvested mean power, paper AUV, %.0f rpm (FULL model, %.0f s window)\n", rpm, p.window);
    for (int c = 0; c < NCASE; ++c)
        printf("  [%d] %-26s %8.1f W   (RMS of P(t) %.1f W)%s\n", c, cname[c], harvest[c], rmsp[c],
               c == sel ? "  <- used below" : "");
    printf("  (paper: \"1300 W\" for its regular wave is the RMS of P(t), not the mean)\n\n");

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
