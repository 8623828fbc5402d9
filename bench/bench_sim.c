/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * bench_sim: nanoseconds per RK4 step of gw_sim_step (FULL gyro model, held
 * spin, PTO, one-component wave, energy integrals) for modal radiation of
 * orders 2, 4, 8 and 16, and the same equations at order 4 written as a bare
 * loop without the library's API, for comparison. Each figure is the median
 * of repeated timed runs. Never run by ctest (timing is not a test); results
 * go to docs/benchmarks.md, section "sim".
 *
 * Usage: bench_sim [steps_per_repeat (default 200000)] [repeats (default 11)]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gyrowec/sim.h>

#define PI 3.14159265358979323846

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Modal radiation of even order n: n/2 lightly damped 2x2 companion blocks. */
static void modal_radiation(gw_radiation *r, size_t n)
{
    size_t k;
    memset(r, 0, sizeof *r);
    r->order = n;
    for (k = 0; k < n / 2; ++k) {
        size_t i = 2 * k;
        double wn = 1.0 + 0.7 * (double)k, z = 0.3;
        r->a[i * n + i + 1] = 1.0;
        r->a[(i + 1) * n + i] = -wn * wn;
        r->a[(i + 1) * n + i + 1] = -2 * z * wn;
        r->b[i + 1] = 1.0;
        r->c[i + 1] = 2.0e4 / (double)(k + 1);
    }
}

static void paper_setup(gw_hull_params *h, gw_gyro_params *g, gw_pto_params *p, size_t order)
{
    gw_hull_params_init(h);
    h->inertia = 5418;
    h->a_inf = 4453.64;
    h->restoring = 176604;
    modal_radiation(&h->radiation, order);
    gw_gyro_params_init(g);
    g->spin_inertia = 3.07;
    g->transverse_inertia = 1.53;
    g->spin_speed = 2400 * 2 * PI / 60;
    g->model = GW_GYRO_FULL;
    gw_pto_params_init(p);
    p->stiffness = 28.42;
    p->damping = 40;
}

static const gw_wave_component WC = {9434, 4.31, -PI / 2};

/* One timed run of gw_sim_step on a prepared simulator: ns per step. */
static double time_lib(gw_sim *s, size_t steps)
{
    double t0;
    gw_sim_reset(s);
    t0 = now_ns();
    gw_sim_step(s, steps);
    return (now_ns() - t0) / (double)steps;
}

static gw_sim *make_lib(size_t order)
{
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params p;
    gw_sim_params sp;
    gw_wave w = {1, &WC};
    gw_sim *s = NULL;
    paper_setup(&h, &g, &p, order);
    gw_sim_params_init(&sp);
    if (gw_sim_create(&sp, &h, &g, &p, &w, &s) != GW_OK) {
        fprintf(stderr, "gw_sim_create failed\n");
        exit(1);
    }
    return s;
}

/* ---- the same equations as a bare loop (order 4, FULL, held spin) ------- */

#define BN 4
#define BY (5 + BN + 6)

typedef struct bare {
    double m0, g, bv, ieps, J, ia, iz, kc, W, pk, pc, ptmax;
    double a[4 * (BN / 2)], b[BN], c[BN];
    double amp, om, ph, ch, sh, c1, s1, dt;
} bare;

/* same stage trigonometry as the library: angle addition from the step start */
static inline void bare_sincos(double s0, double c0, double e, double d, double *sn, double *cs)
{
    if (fabs(d) <= 0.3) {
        double d2 = d * d;
        double sd = d * (1 + d2 * (-1.0 / 6 + d2 * (1.0 / 120 + d2 * (-1.0 / 5040 + d2 * (1.0 / 362880 + d2 * (-1.0 / 39916800))))));
        double cd = 1 + d2 * (-0.5 + d2 * (1.0 / 24 + d2 * (-1.0 / 720 + d2 * (1.0 / 40320 + d2 * (-1.0 / 3628800 + d2 * (1.0 / 479001600))))));
        *sn = s0 * cd + c0 * sd;
        *cs = c0 * cd - s0 * sd;
    } else {
        *sn = sin(e);
        *cs = cos(e);
    }
}

static void bare_rhs(const bare *m, const double *y, double tau, double sn, double cs, double *dy)
{
    const double *x = y + 5;
    double *dx = dy + 5, *dw = dy + 5 + BN;
    double d = y[0], v = y[1], e = y[2], ed = y[3], mu = 0, T, sc, num, eacc, meff, vdot, tm;
    int k;
    for (k = 0; k < BN / 2; ++k) {
        const double *a = &m->a[4 * k];
        dx[2 * k] = a[0] * x[2 * k] + a[1] * x[2 * k + 1] + m->b[2 * k] * v;
        dx[2 * k + 1] = a[2] * x[2 * k] + a[3] * x[2 * k + 1] + m->b[2 * k + 1] * v;
    }
    for (k = 0; k < BN; ++k) mu += m->c[k] * x[k];
    T = -m->pk * e - m->pc * ed;
    if (T > m->ptmax) T = m->ptmax;
    if (T < -m->ptmax) T = -m->ptmax;
    sc = sn * cs;
    num = tau - mu - m->bv * v - m->g * d - m->kc * sc * ed * v + m->J * m->W * ed * cs;
    eacc = (T + 0.5 * m->kc * sc * v * v - m->J * m->W * v * cs) / m->ieps;
    meff = m->m0 + m->ia * cs * cs + (m->J + m->iz) * sn * sn;
    vdot = num / meff;
    tm = -m->J * (vdot * sn + v * ed * cs);
    dy[0] = v;
    dy[1] = vdot;
    dy[2] = ed;
    dy[3] = eacc;
    dy[4] = 0;
    dw[0] = tau * v;
    dw[1] = -T * ed;
    dw[2] = mu * v;
    dw[3] = m->bv * v * v;
    dw[4] = 0;
    dw[5] = tm * m->W;
}

static double bench_bare(size_t steps, int reps, double *check)
{
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params p;
    bare m;
    double y[BY], t[64];
    int r, k;
    paper_setup(&h, &g, &p, BN);
    memset(&m, 0, sizeof m);
    m.m0 = h.inertia + h.a_inf;
    m.g = h.restoring;
    m.bv = h.linear_damping;
    m.ieps = g.transverse_inertia;
    m.J = g.spin_inertia;
    m.ia = g.transverse_inertia;
    m.iz = 0;
    m.kc = 2 * (m.J + m.iz - m.ia);
    m.W = g.spin_speed;
    m.pk = p.stiffness;
    m.pc = p.damping;
    m.ptmax = INFINITY;
    for (k = 0; k < BN / 2; ++k) {
        size_t i = 2 * (size_t)k;
        m.a[4 * k + 0] = h.radiation.a[i * BN + i];
        m.a[4 * k + 1] = h.radiation.a[i * BN + i + 1];
        m.a[4 * k + 2] = h.radiation.a[(i + 1) * BN + i];
        m.a[4 * k + 3] = h.radiation.a[(i + 1) * BN + i + 1];
    }
    for (k = 0; k < BN; ++k) {
        m.b[k] = h.radiation.b[k];
        m.c[k] = h.radiation.c[k];
    }
    m.dt = 0.01;
    m.amp = WC.amplitude;
    m.om = WC.omega;
    m.ph = WC.phase;
    m.ch = cos(0.5 * m.om * m.dt);
    m.sh = sin(0.5 * m.om * m.dt);
    m.c1 = cos(m.om * m.dt);
    m.s1 = sin(m.om * m.dt);
    for (r = 0; r < reps; ++r) {
        size_t n, i;
        double t0, h_ = m.dt;
        memset(y, 0, sizeof y);
        t0 = now_ns();
        double cw = cos(m.ph), sw = sin(m.ph);
        for (n = 0; n < steps; ++n) {
            double k1[BY], k2[BY], k3[BY], k4[BY], yt[BY];
            double c0 = cw, s0 = sw;
            double tau0 = m.amp * c0, tau1 = m.amp * (c0 * m.ch - s0 * m.sh), tau2 = m.amp * (c0 * m.c1 - s0 * m.s1);
            double se = sin(y[2]), ce = cos(y[2]), sn, cs;
            bare_rhs(&m, y, tau0, se, ce, k1);
            for (i = 0; i < BY; ++i) yt[i] = y[i] + 0.5 * h_ * k1[i];
            bare_sincos(se, ce, yt[2], yt[2] - y[2], &sn, &cs);
            bare_rhs(&m, yt, tau1, sn, cs, k2);
            for (i = 0; i < BY; ++i) yt[i] = y[i] + 0.5 * h_ * k2[i];
            bare_sincos(se, ce, yt[2], yt[2] - y[2], &sn, &cs);
            bare_rhs(&m, yt, tau1, sn, cs, k3);
            for (i = 0; i < BY; ++i) yt[i] = y[i] + h_ * k3[i];
            bare_sincos(se, ce, yt[2], yt[2] - y[2], &sn, &cs);
            bare_rhs(&m, yt, tau2, sn, cs, k4);
            for (i = 0; i < BY; ++i) y[i] += h_ / 6 * (k1[i] + 2 * (k2[i] + k3[i]) + k4[i]);
            if ((n + 1) % 256 == 0) { /* same phasor scheme as the library */
                double th = m.om * (double)(n + 1) * h_ + m.ph;
                cw = cos(th);
                sw = sin(th);
            } else {
                cw = c0 * m.c1 - s0 * m.s1;
                sw = s0 * m.c1 + c0 * m.s1;
            }
        }
        t[r] = (now_ns() - t0) / (double)steps;
    }
    *check = y[0];
    return median(t, reps);
}

int main(int argc, char **argv)
{
    size_t steps = argc > 1 ? (size_t)strtoul(argv[1], NULL, 10) : 200000;
    int reps = argc > 2 ? atoi(argv[2]) : 11;
    const size_t orders[4] = {2, 4, 8, 16};
    gw_sim *sims[4];
    double t[5][64], med[5], c_lib4 = 0, c_bare = 0;
    int i, r;
    if (reps < 1) reps = 1;
    if (reps > 64) reps = 64;
    if (steps < 1000) steps = 1000;
    printf("bench_sim: ns per RK4 step, FULL model, held spin, PTO, 1-component wave,\n"
           "modal radiation; median of %d repeats of %zu steps (library and bare loop interleaved)\n\n",
           reps, steps);
    for (i = 0; i < 4; ++i) {
        sims[i] = make_lib(orders[i]);
        gw_sim_step(sims[i], steps / 10); /* warm up */
    }
    for (r = 0; r < reps; ++r) {
        for (i = 0; i < 4; ++i) t[i][r] = time_lib(sims[i], steps);
        t[4][r] = bench_bare(steps, 1, &c_bare);
    }
    for (i = 0; i < 5; ++i) med[i] = median(t[i], reps);
    {
        gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
        gw_sim_get_state(sims[1], &x);
        c_lib4 = x.pitch;
    }
    printf("%-34s %10s\n", "case", "ns/step");
    for (i = 0; i < 4; ++i) printf("gw_sim_step, radiation order %-5zu %10.1f\n", orders[i], med[i]);
    printf("bare loop,   radiation order 4     %10.1f\n", med[4]);
    printf("\nlibrary / bare loop at order 4: %.2f\n", med[1] / med[4]);
    printf("check: final pitch library %.12e, bare loop %.12e (same equations: relative difference %.1e)\n",
           c_lib4, c_bare, fabs(c_lib4 - c_bare) / fabs(c_bare));
    for (i = 0; i < 4; ++i) gw_sim_free(sims[i]);
    return 0;
}
