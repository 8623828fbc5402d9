/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * sweep: the grid layout (flat index, axis values, the k rules), the
 * statistics of one point against the linear theory in closed form (mean,
 * RMS and peak of P(t) = k eps eps' + c eps'^2, peak of c eps'^2, half
 * peak-to-peak amplitudes), results bitwise identical (memcmp) for 1, 2 and
 * 3 threads and for any sharding, failures reported per point, progress
 * reported, and bad inputs rejected with the outputs untouched.
 * gw_sweep_run_law: the law of the base PTO gives gw_sweep_run's results bit
 * for bit; a power rating holds at every sampled step (points it never
 * clips are unchanged, the energy balance converges across its kinks),
 * limiting damping lowers the largest precession; a bad law is
 * refused with nothing written. Drag (quadratic_damping): a point equals
 * a direct gw_sim run with the same drag bit for bit; drag 0 and the v0.2
 * layout give the drag-free results bit for bit.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <stddef.h>
#include <string.h>
#include <gyrowec/analysis.h>
#include <gyrowec/sweep.h>

#define PI 3.14159265358979323846


static gw_wave_component regular[3][1] = {{{9434.0, 2.5, -PI / 2}},
                                          {{9434.0, 4.31, -PI / 2}},
                                          {{9434.0, 6.0, 0.1}}};
static gw_wave waves[3];

/* the sets the sweep points to (reset by paper_sweep) */
static gw_sim_params g_sim;
static gw_hull_params g_hull;
static gw_gyro_params g_gyro;
static gw_pto_params g_pto;

static gw_sweep_params paper_sweep(void)
{
    gw_sweep_params p;
    gw_sweep_params_init(&p);
    gw_sim_params_init(&g_sim);
    gw_paper_hull_canonical(&g_hull);
    gw_gyro_params_init(&g_gyro);
    gw_pto_params_init(&g_pto);
    g_gyro.spin_inertia = 3.07;
    g_gyro.transverse_inertia = 1.53;
    g_gyro.spin_speed = 2400.0 * 2 * PI / 60.0;
    g_gyro.model = GW_GYRO_LINEAR;
    g_pto.stiffness = 57.02;
    g_pto.damping = 40.0;
    p.sim = &g_sim, p.hull = &g_hull, p.gyro = &g_gyro, p.pto = &g_pto;
    for (int i = 0; i < 3; ++i) waves[i].n = 1, waves[i].components = regular[i];
    p.waves = waves;
    p.n_waves = 3;
    p.duration = 30.0;
    p.window = 10.0;
    return p;
}

static void grid_layout_and_k_rules(void **state)
{
    (void)state;
    gw_sweep_params p = paper_sweep();
    const double speeds[2] = {150.0, 250.0};
    const double ks[3] = {10.0, 20.0, 30.0};
    const double cs[4] = {10.0, 40.0, 100.0, 400.0};
    p.speeds = speeds, p.n_speeds = 2;
    p.stiffness = ks, p.n_stiffness = 3;
    p.damping = cs, p.n_damping = 4;
    p.duration = 2.0, p.window = 1.0;
    size_t n = 0;
    gw_assert_ok(gw_sweep_check(&p, &n));
    assert_int_equal(n, 3 * 2 * 3 * 4);
    static gw_sweep_result r[72] = {{.struct_size = sizeof(gw_sweep_result)}};
    gw_assert_ok(gw_sweep_run(&p, r, 72));
    for (size_t iw = 0, idx = 0; iw < 3; ++iw)
        for (size_t is = 0; is < 2; ++is)
            for (size_t ik = 0; ik < 3; ++ik)
                for (size_t ic = 0; ic < 4; ++ic, ++idx) {
                    assert_int_equal(r[idx].index, idx);
                    assert_int_equal(r[idx].status, GW_OK);
                    assert_true(r[idx].i_wave == iw && r[idx].i_speed == is &&
                                r[idx].i_stiffness == ik && r[idx].i_damping == ic);
                    assert_true(r[idx].omega == regular[iw][0].omega);
                    assert_true(r[idx].spin_speed == speeds[is]);
                    assert_true(r[idx].stiffness == ks[ik] && r[idx].damping == cs[ic]);
                }
    /* k rules: resonant I_eps w^2 (I + I_gx), spin-inertia J w^2; the list is ignored */
    g_gyro.gimbal_inertia[0] = 0.47;
    p.k_rule = GW_SWEEP_K_RESONANT;
    gw_assert_ok(gw_sweep_check(&p, &n));
    assert_int_equal(n, 3 * 2 * 4);
    gw_assert_ok(gw_sweep_run(&p, r, 72));
    for (size_t i = 0; i < n; ++i)
        gw_assert_near(r[i].stiffness, 2.0 * r[i].omega * r[i].omega, 1e-15, 0.0);
    p.k_rule = GW_SWEEP_K_SPIN_INERTIA;
    gw_assert_ok(gw_sweep_run(&p, r, 72));
    for (size_t i = 0; i < n; ++i)
        gw_assert_near(r[i].stiffness, 3.07 * r[i].omega * r[i].omega, 1e-15, 0.0);
    /* explicit design frequencies override the largest component's */
    const double wd[3] = {1.0, 2.0, 0.0};
    p.wave_omega = wd;
    gw_assert_ok(gw_sweep_run(&p, r, 72));
    assert_true(r[0].omega == 1.0 && r[n - 1].omega == 0.0 && r[n - 1].stiffness == 0.0);
    /* empty axes take the base values */
    gw_sweep_params q = paper_sweep();
    q.n_waves = 1;
    gw_assert_ok(gw_sweep_check(&q, &n));
    assert_int_equal(n, 1);
    gw_assert_ok(gw_sweep_point(&q, 0, &r[0]));
    assert_true(r[0].stiffness == 57.02 && r[0].damping == 40.0 &&
                r[0].spin_speed == g_gyro.spin_speed);
}

static void statistics_match_the_linear_theory(void **state)
{
    (void)state;
    gw_sweep_params p = paper_sweep();
    const double cs[2] = {40.0, 300.0};
    p.damping = cs, p.n_damping = 2;
    g_sim.dt = 0.005;
    p.duration = 60.0;
    p.window = 20.0;
    static gw_sweep_result r[6] = {{.struct_size = sizeof(gw_sweep_result)}};
    gw_assert_ok(gw_sweep_run(&p, r, 6));
    for (int i = 0; i < 6; ++i) {
        gw_pto_params pto;
        gw_pto_params_init(&pto);
        pto.stiffness = r[i].stiffness, pto.damping = r[i].damping;
        double w = r[i].omega;
        gw_linear_result lin = {.struct_size = sizeof(gw_linear_result)};
        gw_assert_ok(gw_linear_response(&g_hull, &g_gyro, &pto, w, 9434.0, &lin));
        /* whole periods of w within the window */
        double periods = r[i].window * w / (2 * PI);
        assert_true(r[i].window <= 20.0 && r[i].window > 20.0 - 2 * PI / w - g_sim.dt);
        gw_assert_near(periods, round(periods), 0.0, 0.5 * g_sim.dt * w / (2 * PI) + 1e-9);
        /* P(t) = (k w e0^2/2) sin 2t + (c w^2 e0^2/2)(1 + cos 2t) */
        double e0 = lin.precession_amp, pk = 0.5 * pto.stiffness * w * e0 * e0;
        double pc = 0.5 * pto.damping * w * w * e0 * e0;
        gw_assert_near(r[i].mean_power, lin.mean_power, 1e-3, 0.0);
        gw_assert_near(r[i].rms_power, sqrt(pc * pc + 0.5 * (pk * pk + pc * pc)), 1e-3, 0.0);
        gw_assert_near(r[i].peak_power, pc + hypot(pk, pc), 1e-3, 0.0);
        gw_assert_near(r[i].damping_peak_power, lin.peak_power, 1e-3, 0.0);
        gw_assert_near(r[i].pitch_amp, lin.pitch_amp, 1e-3, 0.0);
        gw_assert_near(r[i].precession_amp, lin.precession_amp, 1e-3, 0.0);
        gw_assert_near(r[i].precession_max, lin.precession_amp, 1e-3, 0.0);
        assert_true(r[i].motor_torque_peak == 0.0); /* LINEAR: no spin motor torque */
        assert_true(r[i].energy_residual < 1e-5);
    }
}

typedef struct prog {
    size_t calls, last, total;
    int monotone;
} prog;

static void on_progress(void *user, size_t done, size_t total)
{
    prog *g = user;
    if (done != g->last + 1) g->monotone = 0;
    g->last = done, g->total = total, g->calls++;
}

static void bitwise_identical_for_any_threads_and_shards(void **state)
{
    (void)state;
    gw_sweep_params p = paper_sweep();
    g_gyro.model = GW_GYRO_FULL;
    const double speeds[3] = {100.0, 200.0, 300.0};
    const double cs[5] = {5.0, 20.0, 40.0, 80.0, 160.0};
    p.speeds = speeds, p.n_speeds = 3;
    p.damping = cs, p.n_damping = 5;
    p.k_rule = GW_SWEEP_K_RESONANT;
    p.duration = 4.0, p.window = 2.0;
    enum { N = 45 };
    static gw_sweep_result r1[N] = {{.struct_size = sizeof(gw_sweep_result)}}, r2[N] = {{.struct_size = sizeof(gw_sweep_result)}}, r3[N] = {{.struct_size = sizeof(gw_sweep_result)}}, rs[N] = {{.struct_size = sizeof(gw_sweep_result)}};
    memset(r1, 0xEE, sizeof r1), memset(r2, 0x11, sizeof r2), memset(r3, 0x77, sizeof r3);
    r1[0].struct_size = r2[0].struct_size = r3[0].struct_size = sizeof(gw_sweep_result);
    prog g = {0, 0, 0, 1};
    p.progress = on_progress, p.progress_user = &g;
    p.threads = 1;
    gw_assert_ok(gw_sweep_run(&p, r1, N));
    assert_true(g.calls == N && g.last == N && g.total == N && g.monotone);
    p.threads = 2;
    gw_assert_ok(gw_sweep_run(&p, r2, N));
    p.threads = 3;
    p.progress = NULL;
    gw_assert_ok(gw_sweep_run(&p, r3, N));
    assert_memory_equal(r1, r2, sizeof r1);
    assert_memory_equal(r1, r3, sizeof r1);
    /* shards: each fills only its own entries; together they are the whole sweep */
    memset(rs, 0, sizeof rs);
    p.threads = 2;
    p.shard_count = 4;
    for (size_t s = 0; s < 4; ++s) {
        static gw_sweep_result part[N] = {{.struct_size = sizeof(gw_sweep_result)}};
        memset(part, 0, sizeof part);
        part[0].struct_size = sizeof(gw_sweep_result);
        p.shard_index = s;
        gw_assert_ok(gw_sweep_run(&p, part, N));
        for (size_t i = 0; i < N; ++i) {
            gw_sweep_result zero;
            memset(&zero, 0, sizeof zero);
            if (i == 0) zero.struct_size = sizeof zero;
            if (i % 4 == s)
                memcpy(&rs[i], &part[i], sizeof part[i]);
            else
                assert_memory_equal(&part[i], &zero, sizeof zero); /* untouched */
        }
    }
    assert_memory_equal(r1, rs, sizeof r1);
    /* one point on its own equals its entry */
    gw_sweep_result one = {.struct_size = sizeof(gw_sweep_result)};
    gw_assert_ok(gw_sweep_point(&p, 17, &one));
    assert_memory_equal(&one, &r1[17], sizeof one);
    /* a different input changes the bits (the comparison can fail) */
    p.shard_count = 1, p.shard_index = 0;
    p.duration = 4.01;
    gw_assert_ok(gw_sweep_point(&p, 17, &one));
    assert_true(memcmp(&one, &r1[17], sizeof one) != 0);
}

static void a_failing_point_is_reported_and_the_others_run(void **state)
{
    (void)state;
    gw_sweep_params p = paper_sweep();
    const double ks[2] = {57.02, -1e9}; /* the second gimbal diverges */
    p.stiffness = ks, p.n_stiffness = 2;
    p.n_waves = 1;
    p.duration = 5.0, p.window = 1.0;
    gw_sweep_result r[2] = {{.struct_size = sizeof(gw_sweep_result)}};
    gw_assert_ok(gw_sweep_run(&p, r, 2));
    assert_int_equal(r[0].status, GW_OK);
    assert_true(isfinite(r[0].mean_power));
    assert_int_equal(r[1].status, GW_ENONFINITE);
    assert_true(isnan(r[1].mean_power) && isnan(r[1].pitch_amp));
    assert_true(r[1].stiffness == -1e9 && r[1].index == 1);
}

static void bad_inputs_leave_results_untouched(void **state)
{
    (void)state;
    gw_sweep_params p = paper_sweep(), q;
    static gw_sweep_result r[3] = {{.struct_size = sizeof(gw_sweep_result)}}, keep[3] = {{.struct_size = sizeof(gw_sweep_result)}};
    memset(r, 0x3C, sizeof r);
    for (int i = 0; i < 3; ++i) r[i].struct_size = sizeof(gw_sweep_result);
    memcpy(keep, r, sizeof r);
    size_t n = 99;
    const double bad_c[1] = {-1.0}, nan_v[1] = {NAN};
    gw_assert_status((gw_sweep_params_init)(NULL), GW_EINVAL);
    gw_assert_status(gw_sweep_run(NULL, r, 3), GW_EINVAL);
    gw_assert_status(gw_sweep_run(&p, NULL, 3), GW_EINVAL);
    gw_assert_status(gw_sweep_run(&p, r, 2), GW_ENOMEM); /* cap < count */
    q = p, q.struct_size = 0;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_EINVAL);
    q = p, q.n_waves = 0;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_EINVAL);
    q = p, q.waves = NULL;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_EINVAL);
    q = p, q.n_damping = 1, q.damping = bad_c;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_EINVAL);
    q = p, q.n_damping = 1, q.damping = NULL;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_EINVAL);
    q = p, q.n_speeds = 1, q.speeds = nan_v;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_ENONFINITE);
    q = p, q.n_stiffness = 1, q.stiffness = nan_v;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_ENONFINITE);
    q = p, q.k_rule = (gw_sweep_k_rule)9;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_EINVAL);
    q = p, q.window = 40.0; /* longer than duration */
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_EINVAL);
    q = p, q.duration = NAN;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_ENONFINITE);
    gw_sim_params bsim = g_sim;
    gw_hull_params bhull = g_hull;
    gw_gyro_params bgyro = g_gyro;
    gw_pto_params bpto = g_pto;
    bsim.dt = 0.0, bhull.inertia = -1.0, bgyro.spin_inertia = 0.0, bpto.torque_max = -1.0;
    q = p, q.sim = &bsim;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_EINVAL);
    /* the documented step limit duration / dt <= 1e15 (sweep.h), both sides of it */
    q = p, q.duration = 2e15 * g_sim.dt;
    gw_assert_status(gw_sweep_check(&q, &n), GW_EINVAL);
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_EINVAL);
    {
        size_t n_ok = 0;
        q = p, q.duration = 0.5e15 * g_sim.dt;
        gw_assert_ok(gw_sweep_check(&q, &n_ok));
        assert_int_equal(n_ok, 3);
    }
    q = p, q.shard_count = 0;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_EINVAL);
    q = p, q.shard_count = 2, q.shard_index = 2;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_EINVAL);
    q = p, q.hull = &bhull;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_EINVAL);
    q = p, q.gyro = &bgyro;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_EINVAL);
    q = p, q.pto = &bpto;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_EINVAL);
    q = p, q.hull = NULL;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_EINVAL);
    q = p, q.gyro = NULL;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_EINVAL);
    q = p;
    gw_wave_component badc = {1.0, NAN, 0.0};
    gw_wave badw[3] = {waves[0], {1, &badc}, waves[2]};
    q.waves = badw;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_ENONFINITE);
    q = p;
    const double wd_bad[3] = {1.0, -1.0, 1.0};
    q.wave_omega = wd_bad;
    gw_assert_status(gw_sweep_run(&q, r, 3), GW_EINVAL);
    gw_assert_status(gw_sweep_check(&q, &n), GW_EINVAL);
    gw_assert_status(gw_sweep_point(&p, 3, &r[0]), GW_ESIZE);
    assert_memory_equal(r, keep, sizeof r);
    assert_true(n == 99);
    /* allocation failure: every point reports GW_ENOMEM, the call says so */
    p.threads = 1;
    gw_alloc_set_fail(1);
    gw_status st = gw_sweep_run(&p, r, 3);
    gw_alloc_set_fail(0);
    gw_assert_status(st, GW_ENOMEM);
    for (int i = 0; i < 3; ++i) assert_int_equal(r[i].status, GW_ENOMEM);
    memcpy(r, keep, sizeof r);
    gw_alloc_set_fail(1);
    st = gw_sweep_point(&p, 0, &r[0]);
    gw_alloc_set_fail(0);
    gw_assert_status(st, GW_ENOMEM);
    assert_memory_equal(r, keep, sizeof r);
}

static void a_law_runs_every_point(void **state)
{
    (void)state;
    gw_sweep_params p = paper_sweep();
    const double cs[2] = {20.0, 40.0};
    p.damping = cs, p.n_damping = 2;
    p.threads = 2;
    static gw_sweep_result a[6] = {{.struct_size = sizeof(gw_sweep_result)}};
    static gw_sweep_result b[6] = {{.struct_size = sizeof(gw_sweep_result)}};
    gw_pto_law law;
    gw_pto_law_init(&law);
    gw_assert_ok(gw_pto_law_from_params(&g_pto, &law));
    gw_assert_ok(gw_sweep_run(&p, a, 6));
    gw_assert_ok(gw_sweep_run_law(&p, &law, b, 6));
    assert_memory_equal(a, b, sizeof a);

    /* a power rating at half the largest unrated peak: held at every sampled
       step, the mean power falls; the energy balance closes at RK4's rate
       away from the rating's kinks, and at second order or better across
       them (halving dt divides the residual by > 4; measured 7-15) */
    double pk = 0;
    for (int i = 0; i < 6; ++i) pk = fmax(pk, a[i].peak_power);
    law.power_max = 0.5 * pk;
    static gw_sweep_result h[6] = {{.struct_size = sizeof(gw_sweep_result)}};
    gw_assert_ok(gw_sweep_run_law(&p, &law, b, 6));
    g_sim.dt *= 0.5;
    gw_assert_ok(gw_sweep_run_law(&p, &law, h, 6));
    g_sim.dt *= 2.0;
    /* the rating itself, independently of the sweep's statistics (whose peak
       is capped at it): the simulator of point 0 with the same law, sampled at
       every step, reaches the rating and never exceeds it */
    {
        gw_pto_params p0 = g_pto;
        p0.damping = cs[0];
        gw_pto_law l0 = law;
        l0.damping = cs[0];
        gw_sim *sim = NULL;
        gw_assert_ok(gw_sim_create(&g_sim, &g_hull, &g_gyro, &p0, &waves[0], &sim));
        gw_assert_ok(gw_sim_set_pto_law(sim, &l0));
        double top = 0.0;
        for (size_t i = 0; i < (size_t)(p.duration / g_sim.dt + 0.5); ++i) {
            gw_sim_state x = {.struct_size = sizeof x};
            gw_assert_ok(gw_sim_step(sim, 1));
            gw_assert_ok(gw_sim_get_state(sim, &x));
            top = fmax(top, fabs((double)x.pto_power));
        }
        gw_sim_free(sim);
        assert_true(top <= law.power_max * (1 + 1e-12));
        assert_true(top >= 0.999 * law.power_max);
        assert_true(a[0].peak_power > law.power_max); /* point 0 is clipped */
    }
    int clipped = 0;
    for (int i = 0; i < 6; ++i) {
        gw_assert_ok(b[i].status);
        assert_true(b[i].peak_power <= law.power_max * (1 + 1e-12)); /* the cap (sweep.h) */
        if (a[i].peak_power > law.power_max) {
            /* clipping changes the motion: the mean may fall or, above the
               optimal damping, rise */
            ++clipped;
            assert_true(fabs(b[i].mean_power - a[i].mean_power) > 1e-3 * a[i].mean_power);
            assert_true(b[i].energy_residual < 1e-4);
            assert_true(h[i].energy_residual < 0.25 * b[i].energy_residual);
        } else {
            assert_true(b[i].mean_power == a[i].mean_power); /* never clipped: the same run */
            assert_true(b[i].energy_residual < 1e-6);
        }
    }
    assert_true(clipped >= 2);

    /* limiting damping from 0.5 of the largest unlimited precession up to it */
    double em = 0;
    for (int i = 0; i < 6; ++i) em = fmax(em, a[i].precession_max);
    gw_pto_law_init(&law);
    gw_assert_ok(gw_pto_law_from_params(&g_pto, &law));
    law.limit_onset = 0.5 * em, law.limit_inv_span = 1.0 / (0.5 * em), law.limit_gain = 50.0;
    gw_assert_ok(gw_sweep_run_law(&p, &law, b, 6));
    for (int i = 0; i < 6; ++i) {
        gw_assert_ok(b[i].status);
        if (a[i].precession_max < law.limit_onset) {
            assert_true(b[i].precession_max == a[i].precession_max); /* never past the onset */
        } else {
            assert_true(b[i].precession_max < a[i].precession_max);
            if (a[i].precession_max == em) assert_true(b[i].precession_max < 0.8 * em); /* measured 0.74 */
        }
        assert_true(b[i].energy_residual < 1e-6);
    }

    /* refused: NULL or invalid law, nothing written */
    memcpy(b, a, sizeof b);
    gw_assert_status(gw_sweep_run_law(&p, NULL, b, 6), GW_EINVAL);
    law.damping = -1.0; /* not reactive */
    gw_assert_status(gw_sweep_run_law(&p, &law, b, 6), GW_EINVAL);
    law.damping = NAN;
    gw_assert_status(gw_sweep_run_law(&p, &law, b, 6), GW_ENONFINITE);
    assert_memory_equal(a, b, sizeof a);
}

/* drag (gw_sweep_params.quadratic_damping, v0.3): a point equals a direct gw_sim run
   with gw_sim_set_quadratic_damping and the same steps bit for bit; drag lowers the
   power and the balance with drag_loss closes; drag 0 and the v0.2 layout (which
   ends before the field, whatever lies past it) give the drag-free sweep bit for bit;
   a bad drag is refused with nothing written */
static void drag_points_equal_direct_runs(void **state)
{
    (void)state;
    const double bq = 20000.0; /* N m s^2/rad^2: b_eq of the order of the radiation damping */
    gw_sweep_params p = paper_sweep();
    const double cs[2] = {20.0, 40.0};
    p.damping = cs, p.n_damping = 2;
    p.threads = 2;
    static gw_sweep_result a[6] = {{.struct_size = sizeof(gw_sweep_result)}};
    static gw_sweep_result d[6] = {{.struct_size = sizeof(gw_sweep_result)}};
    gw_assert_ok(gw_sweep_run(&p, a, 6));
    p.quadratic_damping = bq;
    gw_assert_ok(gw_sweep_run(&p, d, 6));
    for (size_t i = 0; i < 6; ++i) {
        gw_assert_ok(d[i].status);
        /* the direct run of point i: same sets, same steps */
        gw_pto_params pto = g_pto;
        pto.damping = cs[d[i].i_damping];
        gw_sim *sim = NULL;
        gw_sim_energy e0 = {.struct_size = sizeof e0}, e1 = e0;
        gw_sim_state x = {.struct_size = sizeof x};
        gw_assert_ok(gw_sim_create(&g_sim, &g_hull, &g_gyro, &pto, &waves[d[i].i_wave], &sim));
        gw_assert_ok(gw_sim_set_quadratic_damping(sim, bq));
        const size_t ntot = (size_t)llround(p.duration / g_sim.dt);
        const size_t nwin = (size_t)llround(d[i].window / g_sim.dt);
        double emax = 0.0;
        gw_assert_ok(gw_sim_step(sim, ntot - nwin));
        gw_assert_ok(gw_sim_get_energy(sim, &e0));
        gw_assert_ok(gw_sim_get_state(sim, &x));
        emax = fabs((double)x.precession);
        /* rms_power: over the window's nwin + 1 states (its start included) */
        double p2 = (double)x.pto_power * (double)x.pto_power;
        size_t np = 1;
        for (size_t k = 0; k < nwin; ++k) {
            gw_assert_ok(gw_sim_step(sim, 1));
            gw_assert_ok(gw_sim_get_state(sim, &x));
            emax = fmax(emax, fabs((double)x.precession));
            p2 += (double)x.pto_power * (double)x.pto_power;
            np++;
        }
        gw_assert_ok(gw_sim_get_energy(sim, &e1));
        gw_sim_free(sim);
        const double mean = (e1.pto_energy - e0.pto_energy) / d[i].window;
        assert_true(d[i].mean_power == mean); /* bit for bit */
        gw_assert_near(d[i].rms_power, sqrt(p2 / (double)np), 1e-13, 0.0);
            {
            /* the parabolic refinement lies between the sampled maximum and the sampling
               error bound of a sinusoid, (w dt)^2 / 8 (measured 4e-7..2e-6) */
            const double wdt = d[i].omega * g_sim.dt;
            assert_true(d[i].precession_max >= emax);
            assert_true(d[i].precession_max <= emax * (1 + wdt * wdt / 8));
        }
        assert_true(e1.drag_loss > 0.0);
        /* drag dissipates: less power and less pitch than without it, balance closed */
        assert_true(d[i].mean_power < a[i].mean_power);
        assert_true(d[i].pitch_amp < a[i].pitch_amp);
        assert_true(d[i].energy_residual < 1e-6);
    }
    /* at the resonant wave (4.31 rad/s) the drag costs a good share of the power */
    assert_true(d[2].mean_power < 0.9 * a[2].mean_power);

    /* drag 0, and the v0.2 layout with a value past its end: the drag-free sweep */
    static gw_sweep_result z[6] = {{.struct_size = sizeof(gw_sweep_result)}};
    p.quadratic_damping = 0.0;
    gw_assert_ok(gw_sweep_run(&p, z, 6));
    assert_memory_equal(a, z, sizeof a);
    gw_sweep_params old;
    memset(&old, 0xA5, sizeof old);
    gw_assert_ok(gw_sweep_params_init_sized(&old, offsetof(gw_sweep_params, quadratic_damping)));
    assert_true(old.struct_size == offsetof(gw_sweep_params, quadratic_damping));
    {
        unsigned char tail[sizeof old - offsetof(gw_sweep_params, quadratic_damping)];
        memset(tail, 0xA5, sizeof tail);
        /* the sized init wrote nothing past the old layout */
        assert_memory_equal((unsigned char *)&old + offsetof(gw_sweep_params, quadratic_damping), tail,
                            sizeof tail);
    }
    {
        const size_t n = offsetof(gw_sweep_params, quadratic_damping);
        gw_sweep_params q = p;
        q.struct_size = n;
        q.quadratic_damping = bq; /* past the v0.2 layout: not read */
        memset(z, 0, sizeof z);
        z[0].struct_size = sizeof(gw_sweep_result);
        gw_assert_ok(gw_sweep_run(&q, z, 6));
        assert_memory_equal(a, z, sizeof a);
        /* the exported v0.2 symbol writes that layout only */
        memset(&old, 0xA5, sizeof old);
        gw_assert_ok((gw_sweep_params_init)(&old));
        assert_true(old.struct_size == n);
        gw_assert_status(gw_sweep_params_init_sized(&old, n + 1), GW_EINVAL);
        gw_assert_status(gw_sweep_params_init_sized(NULL, sizeof old), GW_EINVAL);
    }

    /* refused, nothing written */
    memcpy(z, d, sizeof z);
    p.quadratic_damping = -1.0;
    gw_assert_status(gw_sweep_run(&p, z, 6), GW_EINVAL);
    p.quadratic_damping = NAN;
    gw_assert_status(gw_sweep_run(&p, z, 6), GW_ENONFINITE);
    p.quadratic_damping = INFINITY;
    gw_assert_status(gw_sweep_check(&p, NULL), GW_ENONFINITE);
    assert_memory_equal(z, d, sizeof z);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(grid_layout_and_k_rules),
        cmocka_unit_test(statistics_match_the_linear_theory),
        cmocka_unit_test(bitwise_identical_for_any_threads_and_shards),
        cmocka_unit_test(a_failing_point_is_reported_and_the_others_run),
        cmocka_unit_test(bad_inputs_leave_results_untouched),
        cmocka_unit_test(a_law_runs_every_point),
        cmocka_unit_test(drag_points_equal_direct_runs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
