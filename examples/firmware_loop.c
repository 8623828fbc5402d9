/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * firmware_loop: the embedded pattern of gyrowec, runnable on a host.
 *
 * What a vehicle's PTO firmware does every tick, with the simulator standing
 * in for the plant (hull + gyro):
 *   - all objects live in static memory (gw_*_init_static; no heap at all);
 *   - a fixed-rate tick (100 Hz);
 *   - "measured" inputs, as firmware sees them: the precession angle from a
 *     12-bit absolute encoder, the precession rate by a filtered difference
 *     of that angle, the pitch rate from a noisy rate gyro;
 *   - the PTO controller (gw_control, frequency tracking with a precession
 *     limit and a torque rating) turns the measurements into a torque
 *     command;
 *   - the command is applied to the plant (gw_sim_set_pto_torque: on a rig,
 *     the drive) and the plant advances one tick.
 * Usage: firmware_loop [--seconds T] [--quiet]  (see --help). Writes no files.
 */
#include <gyrowec/gyrowec.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TICK 0.01                 /* [s] control rate 100 Hz = simulator step */
#define ENCODER_COUNTS 4096.0     /* counts per revolution */
#define RATE_FILTER_TAU 0.02      /* [s] first-order filter on the differenced angle */
#define PITCH_GYRO_NOISE 0.002    /* [rad/s] uniform noise on the pitch-rate sensor */
#define PI 3.14159265358979323846

/* Static memory sized at compile time by the library's bounds (one wave
 * component); still checked against gw_*_workspace_size at start-up. */
static _Alignas(GW_SIM_ALIGN) unsigned char plant_mem[GW_SIM_WORKSPACE_BYTES(1)];
static _Alignas(GW_CONTROL_ALIGN) unsigned char ctrl_mem[GW_CONTROL_WORKSPACE_BYTES];

/* the paper's hull: Eq. 19 kernel identified on the host, embedded as a modal state space */
static void paper_hull(gw_hull_params *h)
{
    static const double a[16] = {-4.4718779429949223, 0, 0, 0, 0, -1.2864733333907805, 2.3043134828729279, 0,
                                 0, -2.3043134828729279, -1.2864733333907805, 0, 0, 0, 0, -1.1108753902235173};
    static const double b[4] = {251.49384706740949, 201.4708209797364, 0, 33.733437847208037};
    static const double c[4] = {251.49384706740949, 8.0398228803009584, 201.31033990906278, -33.733437847208037};
    gw_hull_params_init(h);
    h->inertia = 5418;
    h->a_inf = 4453.64;
    h->restoring = 176604;
    h->radiation.order = 4;
    for (int i = 0; i < 16; ++i) h->radiation.a[i] = (gw_real)a[i];
    for (int i = 0; i < 4; ++i) h->radiation.b[i] = (gw_real)b[i], h->radiation.c[i] = (gw_real)c[i];
}

/* deterministic sensor noise (xorshift32): firmware-like, no libc rand */
static double noise(unsigned *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 17;
    *s ^= *s << 5;
    return (double)(*s) / 4294967295.0 * 2.0 - 1.0;
}

static void usage(FILE *f, const char *prog)
{
    fprintf(f,
            "usage: %s [--seconds T] [--quiet]\n"
            "The embedded pattern on a host: static memory, a 100 Hz tick, measured inputs (12-bit encoder,\n"
            "noisy pitch-rate gyro), frequency-tracking PTO control of the paper's AUV in its regular wave.\n"
            "  --seconds T   simulated time [s], 0 < T < 1e6 (default 120)\n"
            "  --quiet       only the final summary (no table every 10 s)\n"
            "  --help        this text\n"
            "Writes no files (the table goes to stdout).\n",
            prog);
}

static int check(gw_status st, const char *what)
{
    if (st != GW_OK) fprintf(stderr, "firmware_loop: %s: %s\n", what, gw_strerror(st));
    return st != GW_OK;
}

int main(int argc, char **argv)
{
    double seconds = 120;
    int quiet = 0;
    for (int i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            usage(stdout, argv[0]);
            return 0;
        } else if (strcmp(argv[i], "--seconds") == 0 && i + 1 < argc) seconds = atof(argv[++i]);
        else if (strcmp(argv[i], "--quiet") == 0) quiet = 1;
        else {
            fprintf(stderr, "firmware_loop: unknown option %s\n", argv[i]);
            usage(stderr, argv[0]);
            return 2;
        }
    }
    if (!(seconds > 0 && seconds < 1e6)) {
        fprintf(stderr, "firmware_loop: --seconds must be in (0, 1e6)\n");
        return 2;
    }

    /* ---- configuration (on a vehicle: constants in flash) ---- */
    gw_sim_params sp;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_sim_params_init(&sp);
    sp.dt = TICK;
    paper_hull(&hull);
    gw_gyro_params_init(&gyro);
    gyro.spin_inertia = 3.07;
    gyro.transverse_inertia = 1.53;
    gyro.spin_speed = 2400 * 2 * PI / 60;
    gyro.precession_limit = 85 * PI / 180; /* the mechanical end stop */
    const gw_wave_component sea = {9434, 4.31, -PI / 2};
    const gw_wave wave = {1, &sea};

    gw_control_params cp;
    gw_control_params_init(&cp);
    cp.mode = GW_CONTROL_TRACKING;
    cp.omega_init = 3.5;                    /* a deliberately wrong first guess [rad/s] */
    cp.torque_max = 400;                    /* generator rating [N m] */
    cp.precession_limit = 75 * PI / 180;    /* keep clear of the end stop */

    /* ---- start-up: place the objects in static memory ---- */
    size_t plant_bytes = 0, ctrl_bytes = 0;
    gw_sim *plant = NULL;
    gw_control *ctrl = NULL;
    if (check(gw_sim_workspace_size(&sp, &hull, &gyro, NULL, &wave, &plant_bytes), "plant size") ||
        check(gw_control_workspace_size(&cp, &hull, &gyro, &ctrl_bytes), "controller size"))
        return 1;
    if (plant_bytes > sizeof plant_mem || ctrl_bytes > sizeof ctrl_mem) {
        fprintf(stderr, "firmware_loop: static buffers too small (%zu, %zu)\n", plant_bytes, ctrl_bytes);
        return 1;
    }
    if (check(gw_sim_init_static(&sp, &hull, &gyro, NULL, &wave, plant_mem, sizeof plant_mem, &plant), "plant") ||
        check(gw_control_init_static(&cp, &hull, &gyro, ctrl_mem, sizeof ctrl_mem, &ctrl), "controller"))
        return 1;
    printf("gyrowec %s firmware loop: %.0f Hz tick, plant %zu B + controller %zu B of static memory, no heap\n",
           gw_version_string(), 1 / TICK, plant_bytes, ctrl_bytes);
    printf("sensors: %g-count encoder, rate by filtered difference (tau %.0f ms), pitch gyro +-%g rad/s noise\n",
           ENCODER_COUNTS, RATE_FILTER_TAU * 1e3, PITCH_GYRO_NOISE);
    printf("controller: tracking from w = %.2f rad/s, torque rating %.0f N m, precession limit %.0f deg\n\n",
           (double)cp.omega_init, (double)cp.torque_max, (double)cp.precession_limit * 180 / PI);
    if (!quiet)
        printf("%8s %10s %10s %10s %12s %12s %12s\n", "t [s]", "w_est", "k", "c", "max|eps|", "mean P",
               "max|T|");

    /* ---- the fixed-rate loop ---- */
    unsigned seed = 2463534242u;
    double eps_prev = 0, rate_f = 0, max_eps = 0, max_t = 0, e_report = 0, t_report = 0;
    const size_t nticks = (size_t)(seconds / TICK + 0.5);
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
    gw_sim_energy e = {.struct_size = sizeof(gw_sim_energy)};
    for (size_t tick = 0; tick < nticks; ++tick) {
        if (check(gw_sim_get_state(plant, &x), "read plant")) return 1;
        /* measurements */
        double eps_meas = floor(x.precession / (2 * PI) * ENCODER_COUNTS + 0.5) * (2 * PI) / ENCODER_COUNTS;
        double raw_rate = tick ? (eps_meas - eps_prev) / TICK : 0;
        rate_f += (raw_rate - rate_f) * TICK / (RATE_FILTER_TAU + TICK);
        eps_prev = eps_meas;
        double pitch_rate_meas = x.pitch_rate + PITCH_GYRO_NOISE * noise(&seed);
        /* control law */
        gw_real torque = 0;
        if (check(gw_control_update(ctrl, x.t, (gw_real)eps_meas, (gw_real)rate_f, (gw_real)pitch_rate_meas, &torque),
                  "controller"))
            return 1;
        /* actuate and advance the plant one tick */
        if (check(gw_sim_set_pto_torque(plant, torque), "actuate") || check(gw_sim_step(plant, 1), "plant step"))
            return 1;
        max_eps = fmax(max_eps, fabs(x.precession));
        max_t = fmax(max_t, fabs(torque));
        if (!quiet && (tick + 1) % 1000 == 0) {
            gw_control_status cs;
            cs.struct_size = sizeof cs;
            gw_control_get_status(ctrl, &cs);
            gw_sim_get_energy(plant, &e);
            double t_now = (double)(tick + 1) * TICK;
            printf("%8.0f %10.3f %10.2f %10.2f %10.1f d %10.1f W %10.1f N m\n", t_now, (double)cs.omega_filtered,
                   (double)cs.stiffness, (double)cs.damping, max_eps * 180 / PI,
                   (e.pto_energy - e_report) / (t_now - t_report), max_t);
            e_report = e.pto_energy;
            t_report = t_now;
            max_eps = max_t = 0;
        }
    }
    gw_sim_get_energy(plant, &e);
    gw_control_status cs;
    cs.struct_size = sizeof cs;
    gw_control_get_status(ctrl, &cs);
    printf("\nafter %.0f s: frequency estimate %.3f rad/s (wave 4.31), k = %.2f N m/rad (I_eps w^2 = %.2f),\n"
           "mean absorbed power %.1f W over the whole run\n",
           seconds, (double)cs.omega_filtered, (double)cs.stiffness, 1.53 * 4.31 * 4.31, e.pto_energy / seconds);
    return 0;
}
