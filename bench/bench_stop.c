/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * bench_stop: what steps at the end stop cost gw_sim_step, per case: the
 * right-hand sides of the worst and the mean step (gw_step_stats, exact
 * counts: max_rhs_in_step, rhs_evaluations), how many steps took more than
 * 60 and 100, the energy balance's relative residual (docs/physics.md
 * section 2) and the nanoseconds per step (fastest of the repeats). The
 * cases: the paper's hull (its order-4 radiation, or none), the paper's
 * gyro with gimbal inertia I_gx, the resonant PTO stiffness, PTO damping c,
 * the paper's wave moment 9434 N m at 4.31 rad/s, dt 0.01 s, precession
 * limit L (none in the reference case). A plain step costs 4 right-hand
 * sides. The motion error: the largest difference of the precession (and
 * of the pitch rate) sampled every second from a run of the same case at
 * dt / 64 (converged: the contact then rings at r h < 0.04), relative to
 * the reference's largest value. Never run by ctest;
 * results go to docs/benchmarks.md, section "end stop".
 *
 * Usage: bench_stop [steps (default 5000)] [repeats 1..51 (default 3)]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gyrowec/pto.h>
#include <gyrowec/sim.h>

#include "gw_example.h"

#define PI 3.14159265358979323846

typedef struct stop_case {
    const char *name;
    int radiation;  /* 1: the paper's order-4 fit, 0: none */
    double igx;     /* gimbal inertia about the precession axis [kg m^2] */
    double damping; /* PTO damping [N m s/rad] */
    double limit;   /* precession limit [deg]; INFINITY: none */
} stop_case;

typedef struct stop_result {
    unsigned long long worst, over60, over100, rhs;
    double residual, ns, eps_err, rate_err;
} stop_result;

/* Samples of the motion: every second of the run. */
#define REF_SUB 64
#define MAX_SAMPLES 100000

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static gw_status make(const stop_case *c, double dt, gw_sim **out)
{
    gw_sim_params sp;
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params p;
    static gw_wave_component wc = {9434.0, 4.31, -PI / 2};
    static gw_wave w = {1, &wc};
    gw_status st;
    gw_sim_params_init(&sp);
    sp.dt = dt;
    if (gwx_paper_hull(&h) != 0) return GW_EINVAL;
    if (!c->radiation) h.radiation.order = 0;
    gw_gyro_params_init(&g);
    g.spin_inertia = 3.07;
    g.transverse_inertia = 1.53;
    g.spin_speed = 2400 * 2 * PI / 60;
    g.gimbal_inertia[0] = c->igx;
    if (isfinite(c->limit)) g.precession_limit = c->limit * PI / 180;
    gw_pto_params_init(&p);
    st = gw_pto_resonant_stiffness(&g, wc.omega, &p.stiffness);
    if (st != GW_OK) return st;
    p.damping = c->damping;
    return gw_sim_create(&sp, &h, &g, &p, &w, out);
}

/* The precession and pitch rate every second (1 / dt steps) of steps steps
 * at dt into eps and rate (ns samples). */
static gw_status sample(const stop_case *c, double dt, size_t steps, double *eps, double *rate,
                        size_t ns)
{
    gw_sim *s = NULL;
    const size_t per = (size_t)(1.0 / dt + 0.5);
    gw_status st = make(c, dt, &s);
    if (st != GW_OK) return st;
    for (size_t k = 0; k < ns && (k + 1) * per <= steps; ++k) {
        gw_sim_state x = {.struct_size = sizeof x};
        if ((st = gw_sim_step(s, per)) != GW_OK || (st = gw_sim_get_state(s, &x)) != GW_OK) break;
        eps[k] = x.precession;
        rate[k] = x.pitch_rate;
    }
    gw_sim_free(s);
    return st;
}

/* The motion error of the run at 0.01 against the reference at 0.01 / 64. */
static gw_status motion_error(const stop_case *c, size_t steps, stop_result *r)
{
    static double e1[MAX_SAMPLES], v1[MAX_SAMPLES], e2[MAX_SAMPLES], v2[MAX_SAMPLES];
    const size_t ns = steps / 100 < MAX_SAMPLES ? steps / 100 : MAX_SAMPLES;
    double de = 0, dv = 0, me = 0, mv = 0;
    gw_status st = sample(c, 0.01, steps, e1, v1, ns);
    if (st == GW_OK) st = sample(c, 0.01 / REF_SUB, steps * REF_SUB, e2, v2, ns);
    if (st != GW_OK) return st;
    for (size_t k = 0; k < ns; ++k) {
        de = fmax(de, fabs(e1[k] - e2[k]));
        dv = fmax(dv, fabs(v1[k] - v2[k]));
        me = fmax(me, fabs(e2[k]));
        mv = fmax(mv, fabs(v2[k]));
    }
    r->eps_err = me > 0 ? de / me : 0;
    r->rate_err = mv > 0 ? dv / mv : 0;
    return GW_OK;
}

/* One counted run (exact figures) and reps timed runs (the fastest). */
static gw_status run(const stop_case *c, size_t steps, int reps, stop_result *r)
{
    gw_sim *s = NULL;
    gw_sim_energy e0 = {.struct_size = sizeof e0}, e = {.struct_size = sizeof e};
    gw_step_stats x = {.struct_size = sizeof x};
    unsigned long long prev = 0;
    double in, out, scale;
    gw_status st = make(c, 0.01, &s);
    if (st != GW_OK) return st;
    memset(r, 0, sizeof *r);
    gw_sim_get_energy(s, &e0);
    for (size_t k = 0; k < steps; ++k) {
        unsigned long long d;
        if ((st = gw_sim_step(s, 1)) != GW_OK || (st = gw_sim_get_stats(s, &x)) != GW_OK) break;
        d = (unsigned long long)x.rhs_evaluations - prev;
        prev = (unsigned long long)x.rhs_evaluations;
        r->over60 += d > 60;
        r->over100 += d > 100;
    }
    if (st == GW_OK) st = gw_sim_get_energy(s, &e);
    if (st != GW_OK) {
        gw_sim_free(s);
        return st;
    }
    r->worst = (unsigned long long)x.max_rhs_in_step;
    r->rhs = prev;
    in = e.excitation_work + e.motor_work;
    out = e.pto_energy + e.radiated_energy + e.damping_loss + e.drag_loss +
          (e.mechanical_energy - e0.mechanical_energy);
    scale = fabs(e.excitation_work) + fabs(e.motor_work) + fabs(e.pto_energy) + fabs(e.radiated_energy) +
            fabs(e.damping_loss) + fabs(e.drag_loss) + fabs(e.mechanical_energy - e0.mechanical_energy);
    r->residual = scale > 0 ? (in - out) / scale : 0;
    r->ns = INFINITY;
    for (int k = 0; k < reps; ++k) {
        double t0;
        gw_sim_reset(s);
        t0 = now_ns();
        gw_sim_step(s, steps);
        t0 = (now_ns() - t0) / (double)steps;
        if (t0 < r->ns) r->ns = t0;
    }
    gw_sim_free(s);
    return motion_error(c, steps, r);
}

int main(int argc, char **argv)
{
    static const stop_case cases[] = {
        {"paper hull, no stop, c 40 (reference)", 1, 0.0, 40.0, INFINITY},
        {"paper hull, L 30 deg, c 0", 1, 0.0, 0.0, 30},
        {"paper hull, L 60 deg, c 0", 1, 0.0, 0.0, 60},
        {"paper hull, L 30 deg, c 40", 1, 0.0, 40.0, 30},
        {"no radiation, Igx 0.3, L 30, c 0", 0, 0.3, 0.0, 30},
        {"no radiation, Igx 0.3, L 30, c 40", 0, 0.3, 40.0, 30},
        {"no radiation, Igx 0.3, L 60, c 0", 0, 0.3, 0.0, 60},
    };
    long steps = 5000, reps = 3;
    if (argc > 1 && (argv[1][0] == '-' || gwx_parse_long(argv[1], 1, 100000000, &steps) != 0)) {
        const int help = strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0;
        fprintf(help ? stdout : stderr,
                "usage: bench_stop [steps 1..1e8 (default 5000)] [repeats 1..51 (default 3)]\n"
                "  dt 0.01 s; prints per case the worst and mean right-hand sides per step,\n"
                "  the steps over 60 and 100, the balance residual, ns per step and the\n"
                "  motion error against a run at dt / 64 (precession, pitch rate)\n");
        return help ? 0 : 2;
    }
    if (argc > 2 && gwx_parse_long(argv[2], 1, 51, &reps) != 0) {
        fprintf(stderr, "bench_stop: repeats must be 1..51\n");
        return 2;
    }
    printf("bench_stop: %ld steps of 0.01 s, fastest of %ld timed repeats (a plain step: 4 right-hand sides)\n",
           steps, reps);
    printf("  %-36s %6s %7s %7s %7s %10s %9s %9s %9s\n", "case", "worst", "mean", ">60", ">100",
           "residual", "ns/step", "eps err", "rate err");
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        stop_result r;
        gw_status st = run(&cases[i], (size_t)steps, (int)reps, &r);
        if (st != GW_OK) {
            fprintf(stderr, "bench_stop: %s: %s\n", cases[i].name, gw_strerror(st));
            return 1;
        }
        printf("  %-36s %6llu %7.1f %7llu %7llu %10.2e %9.0f %9.2e %9.2e\n", cases[i].name, r.worst,
               (double)r.rhs / (double)steps, r.over60, r.over100, r.residual, r.ns, r.eps_err,
               r.rate_err);
    }
    return 0;
}
