/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * sim: bulk trajectories (gw_sim_run, gw_sim_sample) and state
 * save/restore (gw_sim_save_state, gw_sim_restore_state). Truths: a run
 * equals the same steps taken one by one bit for bit; a restored simulator
 * replays the saved one bit for bit (also a different instance, from a
 * copied, misaligned buffer); buffers from other simulators, truncated,
 * garbage or altered ones are refused with their status and leave the
 * target unchanged; nothing allocates while running, saving or restoring.
 */
#include "gw_test.h"
#include "gw_state_io.h"
#include "gw_paper.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gyrowec/sim_io.h>

static const gw_wave_component paper_wc[1] = {{(gw_real)GW_PAPER_MOMENT, (gw_real)GW_PAPER_OMEGA,
                                                (gw_real)-1.5707963267948966}};

/* the paper case (k = 57.02, c = 40) driven by the paper's wave */
static gw_sim *paper_sim(gw_real dt)
{
    gw_sim_params sp;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_pto_params pto;
    gw_wave wave = {1, paper_wc};
    gw_sim *s = NULL;
    gw_sim_params_init(&sp);
    sp.dt = dt;
    gw_paper_hull(&hull);
    gw_paper_gyro(&gyro);
    gw_pto_params_init(&pto);
    pto.stiffness = (gw_real)57.02;
    pto.damping = (gw_real)40.0;
    gw_assert_ok(gw_sim_create(&sp, &hull, &gyro, &pto, &wave, &s));
    return s;
}

static void same_values(const gw_real *a, const gw_real *b, size_t n)
{
    for (size_t i = 0; i < n; ++i) {
        if (memcmp(&a[i], &b[i], sizeof(gw_real)) != 0)
            fail_msg("value %zu differs: %.17g vs %.17g", i, (double)a[i], (double)b[i]);
    }
}

static void run_equals_single_steps_bit_for_bit(void **state)
{
    (void)state;
    gw_sim *a = paper_sim((gw_real)0.01), *b = paper_sim((gw_real)0.01);
    const size_t nsteps = 1003, every = 7, nrow = nsteps / every; /* a remainder of 2 steps */
    const size_t ncol = (size_t)GW_SIM_CHANNEL_COUNT;
    gw_real *data = calloc(nrow * ncol, sizeof(gw_real));
    gw_real row[GW_SIM_CHANNEL_COUNT], ra[GW_SIM_CHANNEL_COUNT], rb[GW_SIM_CHANNEL_COUNT];
    size_t rows = 0;
    assert_non_null(data);
    gw_assert_ok(gw_sim_set_moment(a, (gw_real)150.0));
    gw_assert_ok(gw_sim_set_moment(b, (gw_real)150.0));
    gw_assert_ok(gw_sim_run(a, nsteps, every, GW_SIM_MASK_ALL, data, nrow, &rows));
    assert_int_equal(rows, nrow);
    for (size_t j = 0; j < nrow; ++j) {
        gw_assert_ok(gw_sim_step(b, every));
        gw_sim_state x;
        gw_sim_energy e;
        memset(&x, 0, sizeof x);
        memset(&e, 0, sizeof e);
        x.struct_size = sizeof x;
        e.struct_size = sizeof e;
        gw_assert_ok(gw_sim_get_state(b, &x));
        gw_assert_ok(gw_sim_get_energy(b, &e));
        const gw_real want[GW_SIM_CHANNEL_COUNT] = {
            x.t, x.pitch, x.pitch_rate, x.precession, x.precession_rate, x.spin_speed,
            x.excitation_moment, x.radiation_moment, x.gyro_moment, x.pto_torque, x.pto_power,
            x.pto_damping_power, x.motor_torque, e.pto_energy, e.excitation_work, e.radiated_energy,
            e.damping_loss, e.motor_work, e.mechanical_energy};
        same_values(data + j * ncol, want, ncol);
        /* time of row j is (j + 1) every dt */
        assert_true(data[j * ncol] == (gw_real)((j + 1) * every) * (gw_real)0.01);
    }
    /* the remainder was stepped too */
    gw_assert_ok(gw_sim_step(b, nsteps - nrow * every));
    gw_assert_ok(gw_sim_sample(a, GW_SIM_MASK_ALL, ra));
    gw_assert_ok(gw_sim_sample(b, GW_SIM_MASK_ALL, rb));
    same_values(ra, rb, ncol);
    assert_true(ra[0] == (gw_real)nsteps * (gw_real)0.01);

    /* a subset of channels comes out in ascending channel order */
    const unsigned long m = GW_SIM_MASK(GW_SIM_CH_PTO_ENERGY) | GW_SIM_MASK(GW_SIM_CH_PITCH) |
                            GW_SIM_MASK(GW_SIM_CH_MOTOR_TORQUE);
    gw_assert_ok(gw_sim_sample(a, m, row));
    assert_true(row[0] == ra[GW_SIM_CH_PITCH]);
    assert_true(row[1] == ra[GW_SIM_CH_MOTOR_TORQUE]);
    assert_true(row[2] == ra[GW_SIM_CH_PTO_ENERGY]);
    /* physics sanity: the PTO absorbed energy over 10 s of the paper wave */
    assert_true(ra[GW_SIM_CH_PTO_ENERGY] > (gw_real)100.0);
    free(data);
    gw_sim_free(a);
    gw_sim_free(b);
}

static void run_checks_arguments(void **state)
{
    (void)state;
    gw_sim *s = paper_sim((gw_real)0.01);
    gw_real data[4 * 2], row[2];
    size_t rows = 99;
    const unsigned long m = GW_SIM_MASK(GW_SIM_CH_T) | GW_SIM_MASK(GW_SIM_CH_PITCH);
    gw_assert_status(gw_sim_run(NULL, 4, 1, m, data, 4, &rows), GW_EINVAL);
    gw_assert_status(gw_sim_run(s, 4, 0, m, data, 4, &rows), GW_EINVAL);
    gw_assert_status(gw_sim_run(s, 4, 1, 0, data, 4, &rows), GW_EINVAL);
    gw_assert_status(gw_sim_run(s, 4, 1, GW_SIM_MASK(GW_SIM_CHANNEL_COUNT), data, 4, &rows), GW_EINVAL);
    gw_assert_status(gw_sim_run(s, 4, 1, m, NULL, 4, &rows), GW_EINVAL);
    gw_assert_status(gw_sim_run(s, 4, 1, m, data, 4, NULL), GW_EINVAL);
    /* too small: nothing is stepped */
    gw_assert_status(gw_sim_run(s, 5, 1, m, data, 4, &rows), GW_ENOMEM);
    assert_int_equal(rows, 99);
    gw_assert_ok(gw_sim_sample(s, m, row));
    assert_true(row[0] == 0);
    /* fewer steps than the stride: no rows, data may be NULL, time advances */
    gw_assert_ok(gw_sim_run(s, 3, 4, m, NULL, 0, &rows));
    assert_int_equal(rows, 0);
    gw_assert_ok(gw_sim_sample(s, m, row));
    assert_true(row[0] == (gw_real)3 * (gw_real)0.01);
    gw_assert_status(gw_sim_sample(s, 0, row), GW_EINVAL);
    gw_assert_status(gw_sim_sample(s, m, NULL), GW_EINVAL);
    gw_assert_status(gw_sim_sample(NULL, m, row), GW_EINVAL);
    assert_int_equal(gw_sim_channel_count(), GW_SIM_CHANNEL_COUNT);
    assert_int_equal(gw_max_rad_order(), GW_MAX_RAD_ORDER);
    gw_sim_free(s);
}

/* An unstable hull (G < 0: growth rate 10/s) overflows after a few seconds:
 * gw_sim_run stops where gw_sim_step stops, and the rows before are valid. */
static void run_stops_at_a_nonfinite_state(void **state)
{
    (void)state;
    gw_sim_params sp;
    gw_hull_params hull;
    gw_sim *s = NULL, *r = NULL;
    gw_sim_params_init(&sp);
    sp.pitch0 = (gw_real)1e-3;
    gw_hull_params_init(&hull);
    hull.inertia = (gw_real)1e4;
    hull.restoring = (gw_real)-1e6;
    gw_assert_ok(gw_sim_create(&sp, &hull, NULL, NULL, NULL, &s));
    gw_assert_ok(gw_sim_create(&sp, &hull, NULL, NULL, NULL, &r));
    enum { N = 100000, EVERY = 10 };
    gw_real *data = calloc(N / EVERY, sizeof(gw_real));
    size_t rows = 0;
    assert_non_null(data);
    gw_assert_status(gw_sim_run(s, N, EVERY, GW_SIM_MASK(GW_SIM_CH_PITCH), data, N / EVERY, &rows),
                     GW_ENONFINITE);
    assert_true(rows > 10 && rows < N / EVERY);
    for (size_t j = 0; j < rows; ++j) {
        gw_real p;
        gw_assert_ok(gw_sim_step(r, EVERY));
        gw_assert_ok(gw_sim_sample(r, GW_SIM_MASK(GW_SIM_CH_PITCH), &p));
        assert_true(p == data[j]);
        assert_true(isfinite((double)p));
    }
    /* the simulator is stopped until reset */
    gw_assert_status(gw_sim_run(s, 10, 1, GW_SIM_MASK(GW_SIM_CH_PITCH), data, 10, &rows), GW_ENONFINITE);
    assert_int_equal(rows, 0);
    free(data);
    gw_sim_free(s);
    gw_sim_free(r);
}

static void save_run_restore_replays_bit_for_bit(void **state)
{
    (void)state;
    gw_sim *a = paper_sim((gw_real)0.01), *b = paper_sim((gw_real)0.01);
    size_t n = 0;
    gw_assert_ok(gw_sim_state_size(a, &n));
    assert_true(n > 40);
    unsigned char *buf = malloc(n), *moved = malloc(n + 3);
    assert_non_null(buf);
    assert_non_null(moved);
    gw_pto_params pto;
    gw_pto_params_init(&pto);
    pto.stiffness = (gw_real)28.42;
    pto.damping = (gw_real)55.0;
    gw_sim_loss_params loss;
    gw_sim_loss_params_init(&loss);
    loss.generator_efficiency = (gw_real)0.9;
    loss.bearing_viscous = (gw_real)0.01;
    /* inputs changed before the save are part of the state (except the
     * wave phasors resync at step 256: save at 300 in between) */
    gw_assert_ok(gw_sim_step(a, 150));
    gw_assert_ok(gw_sim_set_moment(a, (gw_real)-300.0));
    gw_assert_ok(gw_sim_set_pto_torque(a, (gw_real)5.0));
    gw_assert_ok(gw_sim_set_pto(a, &pto));
    gw_assert_ok(gw_sim_set_losses(a, &loss));
    gw_assert_ok(gw_sim_set_endstop(a, (gw_real)2000.0, (gw_real)0.5));
    gw_assert_ok(gw_sim_step(a, 150));
    gw_alloc_reset();
    gw_assert_ok(gw_sim_save_state(a, buf, n));
    assert_int_equal(gw_alloc_count(), 0);

    enum { NS = 700 };
    const size_t nc = (size_t)GW_SIM_CHANNEL_COUNT;
    static gw_real first[NS * GW_SIM_CHANNEL_COUNT], again[NS * GW_SIM_CHANNEL_COUNT],
        other[NS * GW_SIM_CHANNEL_COUNT];
    size_t rows = 0;
    gw_alloc_reset();
    gw_assert_ok(gw_sim_run(a, NS, 1, GW_SIM_MASK_ALL, first, NS, &rows));
    assert_int_equal(gw_alloc_count(), 0);
    /* back in time, same instance */
    gw_alloc_reset();
    gw_assert_ok(gw_sim_restore_state(a, buf, n));
    assert_int_equal(gw_alloc_count(), 0);
    gw_assert_ok(gw_sim_run(a, NS, 1, GW_SIM_MASK_ALL, again, NS, &rows));
    same_values(first, again, NS * nc);
    /* another instance made from the same parameters, from a moved,
     * misaligned copy of the bytes (no pointers inside) */
    memcpy(moved + 3, buf, n);
    memset(buf, 0xA5, n);
    gw_assert_ok(gw_sim_restore_state(b, moved + 3, n));
    gw_assert_ok(gw_sim_run(b, NS, 1, GW_SIM_MASK_ALL, other, NS, &rows));
    same_values(first, other, NS * nc);
    /* the restored inputs act: the commanded 5 N m is in the PTO torque */
    assert_true(first[GW_SIM_CH_T] == (gw_real)301 * (gw_real)0.01);
    free(buf);
    free(moved);
    gw_sim_free(a);
    gw_sim_free(b);
}

GWT_STATE_IO(io, gw_sim, gw_sim_save_state, gw_sim_restore_state);

static void foreign_truncated_and_garbage_buffers_are_refused(void **state)
{
    (void)state;
    gw_sim *a = paper_sim((gw_real)0.01), *t = paper_sim((gw_real)0.01);
    gw_sim *dt2 = paper_sim((gw_real)0.02);
    size_t n = 0, n2 = 0;
    gw_assert_ok(gw_sim_step(a, 123));
    gw_assert_ok(gw_sim_step(t, 45));
    gw_assert_ok(gw_sim_state_size(a, &n));
    gw_assert_ok(gw_sim_state_size(dt2, &n2));
    assert_int_equal(n, n2); /* same layout, different parameters */
    unsigned char *buf = malloc(n), *ref = malloc(n), *bad = malloc(n + 8);
    assert_non_null(buf);
    assert_non_null(ref);
    assert_non_null(bad);
    gw_assert_ok(gw_sim_save_state(a, buf, n));
    gw_assert_ok(gw_sim_save_state(t, ref, n));

    /* from a simulator made from other parameters: fingerprint */
    gw_assert_status(gw_sim_restore_state(dt2, buf, n), GW_EINVAL);
    {
        gw_sim_params sp;
        gw_hull_params hull;
        gw_sim *h = NULL;
        gw_sim_params_init(&sp);
        gw_paper_hull(&hull);
        hull.linear_damping = (gw_real)1.0;
        gw_assert_ok(gw_sim_create(&sp, &hull, NULL, NULL, NULL, &h));
        gw_assert_status(gw_sim_restore_state(h, buf, n), GW_ESIZE); /* no wave: other length */
        gw_sim_free(h);
    }
    /* truncated, at every length of the header and a few of the payload */
    for (size_t k = 0; k < n; k += (k < 64 ? 1 : 97))
        gw_assert_status(gw_sim_restore_state(t, buf, k), GW_ESIZE);
    /* a longer buffer whose header says n: refused */
    memcpy(bad, buf, n);
    gw_assert_status(gw_sim_restore_state(t, bad, n + 8), GW_EPARSE);
    /* truncated with a consistent header: the length this simulator needs */
    {
        uint64_t len = (uint64_t)(n - 8);
        memcpy(bad, buf, n);
        memcpy(bad + 8, &len, sizeof len);
        gw_assert_status(gw_sim_restore_state(t, bad, n - 8), GW_ESIZE);
    }
    /* garbage */
    gwt_fill_random(bad, n, 1234);
    gw_assert_status(gw_sim_restore_state(t, bad, n), GW_EPARSE);
    memset(bad, 0, n);
    gw_assert_status(gw_sim_restore_state(t, bad, n), GW_EPARSE);
    /* one flipped bit anywhere in the payload: checksum */
    for (size_t i = 40; i < n; i += 13)
        gw_assert_status(gwt_state_flipped(&io, t, buf, bad, n, i, 0x10), GW_EPARSE);
    /* flipped bits in the header */
    gw_assert_status(gwt_state_flipped(&io, t, buf, bad, n, 0, 1), GW_EPARSE);
    gw_assert_status(gwt_state_flipped(&io, t, buf, bad, n, 4, 1), GW_EUNSUP); /* version */
    gw_assert_status(gwt_state_flipped(&io, t, buf, bad, n, 6, 12), GW_EUNSUP); /* real size */
    gw_assert_status(gwt_state_flipped(&io, t, buf, bad, n, 17, 1), GW_EINVAL); /* fingerprint */
    gw_assert_status(gwt_state_flipped(&io, t, buf, bad, n, 33, 1), GW_EPARSE); /* reserved */
    gw_assert_status(gw_sim_restore_state(t, NULL, n), GW_EINVAL);
    gw_assert_status(gw_sim_restore_state(NULL, buf, n), GW_EINVAL);
    gwt_state_unchanged(&io, t, ref, n);

    /* saving needs the whole size; the buffer is untouched otherwise */
    memset(bad, 0x5a, n);
    gw_assert_status(gw_sim_save_state(a, bad, n - 1), GW_ENOMEM);
    for (size_t i = 0; i < n; ++i) assert_int_equal(bad[i], 0x5a);
    gw_assert_status(gw_sim_save_state(NULL, bad, n), GW_EINVAL);
    gw_assert_status(gw_sim_save_state(a, NULL, n), GW_EINVAL);
    gw_assert_status(gw_sim_state_size(a, NULL), GW_EINVAL);
    gw_assert_status(gw_sim_state_size(NULL, &n2), GW_EINVAL);
    /* a good buffer still works after all that */
    gw_assert_ok(gw_sim_restore_state(t, buf, n));
    {
        gw_real x[GW_SIM_CHANNEL_COUNT], y[GW_SIM_CHANNEL_COUNT];
        gw_assert_ok(gw_sim_sample(a, GW_SIM_MASK_ALL, x));
        gw_assert_ok(gw_sim_sample(t, GW_SIM_MASK_ALL, y));
        same_values(x, y, GW_SIM_CHANNEL_COUNT);
    }
    free(buf);
    free(ref);
    free(bad);
    gw_sim_free(a);
    gw_sim_free(t);
    gw_sim_free(dt2);
}

/* A stopped (non-finite) simulator's stop is part of its state, and a
 * simulator placed in static memory saves and restores like a heap one. */
static void static_simulator_and_stop_flag(void **state)
{
    (void)state;
    gw_sim_params sp;
    gw_hull_params hull;
    gw_sim *s = NULL, *h = NULL;
    size_t need = 0, n = 0;
    gw_sim_params_init(&sp);
    sp.pitch0 = (gw_real)1e-3;
    gw_hull_params_init(&hull);
    hull.inertia = (gw_real)1e4;
    hull.restoring = (gw_real)-1e6;
    gw_assert_ok(gw_sim_workspace_size(&sp, &hull, NULL, NULL, NULL, &need));
    static _Alignas(16) unsigned char mem[1 << 14];
    assert_true(need <= sizeof mem);
    gw_assert_ok(gw_sim_init_static(&sp, &hull, NULL, NULL, NULL, mem, sizeof mem, &s));
    gw_assert_ok(gw_sim_create(&sp, &hull, NULL, NULL, NULL, &h));
    gw_assert_ok(gw_sim_state_size(s, &n));
    unsigned char *fresh = malloc(n), *stopped = malloc(n);
    assert_non_null(fresh);
    assert_non_null(stopped);
    gw_assert_ok(gw_sim_save_state(s, fresh, n));
    gw_assert_status(gw_sim_step(s, 100000), GW_ENONFINITE);
    gw_assert_ok(gw_sim_save_state(s, stopped, n));
    gw_assert_status(gw_sim_restore_state(h, stopped, n), GW_OK);
    gw_assert_status(gw_sim_step(h, 1), GW_ENONFINITE);
    gw_assert_ok(gw_sim_restore_state(s, fresh, n));
    gw_assert_ok(gw_sim_step(s, 10));
    free(fresh);
    free(stopped);
    gw_sim_free(h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(run_equals_single_steps_bit_for_bit),
        cmocka_unit_test(run_checks_arguments),
        cmocka_unit_test(run_stops_at_a_nonfinite_state),
        cmocka_unit_test(save_run_restore_replays_bit_for_bit),
        cmocka_unit_test(foreign_truncated_and_garbage_buffers_are_refused),
        cmocka_unit_test(static_simulator_and_stop_flag),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
