/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Bulk trajectories and state save/restore of the six-DOF body (body_io.h).
 * Truths: gw_body_sim_run equals n x gw_body_sim_step + gw_body_sim_sample
 * bit for bit, and its columns are the values of the getters; save, run,
 * restore, run replays bit-identically, in the same simulator and in a
 * second one made from the same parameters (from a buffer at an odd
 * address); foreign, truncated, corrupted and garbage buffers are refused
 * with the documented statuses and the target untouched; nothing allocates
 * while running, saving or restoring.
 */
#include "gw_test.h"
#include "gw_state_io.h"
#include "gw_body_fixture.h"

#include <gyrowec/body_io.h>
#include <gyrowec/sim_io.h>

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct setup {
    gw_sim_params sp;
    gw_body_params b;
    gwt_rad R;
    gw_gyro_params g[2];
    gw_pto_params p[2];
    gw_unit_params u[2];
    gw_real om[2], amp[12], ph[12];
    gw_body_wave w;
} setup;

/* six DOF, two tilted units (FULL HELD with a sine spring, FULL FREE), MIMO
 * radiation, a two-component wave */
static void mk(setup *s, double amp_scale)
{
    memset(s, 0, sizeof *s);
    gw_sim_params_init(&s->sp);
    gwt_hull(&s->b, GW_DOF_ALL);
    gwt_radiation(&s->R, 0);
    s->b.radiation = &s->R.r;
    for (int k = 0; k < 2; ++k) {
        gwt_gyro(&s->g[k], GW_GYRO_FULL, k == 0 ? GW_SPIN_HELD : GW_SPIN_FREE);
        gw_pto_params_init(&s->p[k]);
        s->p[k].stiffness = (gw_real)(20 + 10 * k);
        s->p[k].damping = (gw_real)(30 + 5 * k);
        gw_unit_params_init(&s->u[k]);
        s->u[k].gyro = &s->g[k];
        s->u[k].pto = &s->p[k];
    }
    gwt_mount(s->u[0].mount, 0.3, -0.2, 0.5);
    gwt_mount(s->u[1].mount, -0.7, 0.4, 2.0);
    for (int k = 0; k < 2; ++k) s->om[k] = (gw_real)(1.3 + 0.8 * k);
    for (int i = 0; i < 12; ++i) {
        s->amp[i] = (gw_real)(amp_scale * 300 * (i % 6 + 1));
        s->ph[i] = (gw_real)(0.3 * i);
    }
    s->w.struct_size = sizeof s->w;
    s->w.n = 2;
    s->w.omega = s->om;
    s->w.amplitude = s->amp;
    s->w.phase = s->ph;
}

static gw_body_sim *make(setup *S, size_t nunits)
{
    gw_body_sim *s = NULL;
    gw_assert_ok(gw_body_sim_create(&S->sp, &S->b, S->u, nunits, &S->w, &s));
    const gw_real x0[6] = {0.01, -0.02, 0.03, 0.02, -0.01, 0.015};
    const gw_real v0[6] = {0.02, 0.01, -0.03, 0.05, 0.04, -0.03};
    gw_assert_ok(gw_body_sim_set_state(s, x0, v0));
    gw_assert_ok(gw_body_sim_set_unit_state(s, 0, (gw_real)0.8, (gw_real)-0.5));
    return s;
}

/* inputs changed after creation: part of the saved state */
static void perturb(gw_body_sim *s)
{
    const gw_real f[6] = {100, -50, 200, 30, -80, 20};
    gw_pto_law l = {.struct_size = sizeof l};
    gw_assert_ok(gw_body_sim_set_force(s, f));
    gw_assert_ok(gw_body_sim_get_pto_law(s, 0, &l)); /* unit 0: the sine spring */
    l.spring = GW_PTO_SPRING_SINE;
    gw_assert_ok(gw_body_sim_set_pto_law(s, 0, &l));
    gw_assert_ok(gw_pto_law_init(&l));
    l.stiffness = (gw_real)25;
    l.damping = (gw_real)-2;
    l.reactive = 1;
    l.power_max = (gw_real)50;
    gw_assert_ok(gw_body_sim_set_pto_law(s, 1, &l));
}

static void test_run_equals_steps(void **st)
{
    (void)st;
    setup S;
    mk(&S, 1.0);
    gw_body_sim *a = make(&S, 2), *b = make(&S, 2);
    perturb(a);
    perturb(b);
    size_t ncol = 0;
    gw_assert_ok(gw_body_sim_row_width(a, GW_BODY_MASK_ALL, &ncol));
    assert_int_equal(ncol, 1 + 6 + 6 + 6 * 2 + 3 * 2 + 10);
    const size_t nsteps = 1003, every = 7, nrow = nsteps / every;
    gw_real *ra = calloc(nrow * ncol, sizeof *ra), *rb = calloc(nrow * ncol, sizeof *rb);
    assert_non_null(ra);
    assert_non_null(rb);
    size_t rows = 99;
    gw_alloc_reset();
    gw_assert_ok(gw_body_sim_run(a, nsteps, every, GW_BODY_MASK_ALL, ra, nrow, &rows));
    assert_int_equal(gw_alloc_count(), 0);
    assert_int_equal(rows, nrow);
    for (size_t j = 0; j < nrow; ++j) {
        gw_assert_ok(gw_body_sim_step(b, every));
        gw_assert_ok(gw_body_sim_sample(b, GW_BODY_MASK_ALL, rb + j * ncol));
    }
    gw_assert_ok(gw_body_sim_step(b, nsteps - nrow * every));
    assert_memory_equal(ra, rb, nrow * ncol * sizeof *ra);
    /* the end states are the same bytes */
    size_t n = 0;
    gw_assert_ok(gw_body_sim_state_size(a, &n));
    unsigned char *sa = malloc(n), *sb = malloc(n);
    assert_non_null(sa);
    assert_non_null(sb);
    gw_assert_ok(gw_body_sim_save_state(a, sa, n));
    gw_assert_ok(gw_body_sim_save_state(b, sb, n));
    assert_memory_equal(sa, sb, n);
    /* the columns are the getters' values (last row = the current state) */
    const gw_real *r = ra + (nrow - 1) * ncol;
    gw_assert_ok(gw_body_sim_step(a, 0));
    gw_body_sim *c = make(&S, 2);
    perturb(c);
    gw_assert_ok(gw_body_sim_step(c, nrow * every));
    GWT_OUT(gw_body_state, x);
    GWT_OUT(gw_unit_state, u1);
    GWT_OUT(gw_body_energy, e);
    gw_assert_ok(gw_body_sim_get_state(c, &x));
    gw_assert_ok(gw_body_sim_get_unit(c, 1, &u1));
    gw_assert_ok(gw_body_sim_get_energy(c, &e));
    assert_true(r[0] == x.t);
    for (int i = 0; i < 6; ++i) assert_true(r[1 + i] == x.x[i] && r[7 + i] == x.v[i]);
    assert_true(r[13 + 1] == u1.precession && r[15 + 1] == u1.precession_rate);
    assert_true(r[17 + 1] == u1.spin_rate && r[19 + 1] == u1.pto_torque);
    assert_true(r[21 + 1] == u1.pto_power && r[23 + 1] == u1.motor_torque);
    for (int i = 0; i < 3; ++i) assert_true(r[25 + 3 + i] == u1.moment_on_hull[i]);
    assert_true(r[31] == e.excitation_work && r[32] == e.external_work && r[33] == e.pto_energy);
    assert_true(r[34] == e.radiated_energy && r[35] == e.damping_loss && r[36] == e.restoring_work);
    assert_true(r[37] == e.motor_work && r[38] == e.endstop_loss && r[39] == e.friction_loss);
    assert_true(r[40] == e.mechanical_energy);
    assert_true(fabs((double)u1.pto_torque) > 0 && fabs((double)e.pto_energy) > 0);
    /* a subset of channels: the same numbers in fewer columns */
    const unsigned long m = GW_BODY_MASK(GW_BODY_CH_T) | GW_BODY_MASK(GW_BODY_CH_MOMENT_ON_HULL) |
                            GW_BODY_MASK(GW_BODY_CH_MECHANICAL_ENERGY);
    gw_real sub[1 + 6 + 1];
    gw_assert_ok(gw_body_sim_row_width(c, m, &ncol));
    assert_int_equal(ncol, 8);
    gw_assert_ok(gw_body_sim_sample(c, m, sub));
    assert_true(sub[0] == x.t && sub[4 + 2] == u1.moment_on_hull[2] && sub[7] == e.mechanical_energy);

    /* bad arguments: nothing is stepped */
    gw_assert_status(gw_body_sim_run(c, 10, 1, GW_BODY_MASK_ALL, ra, 9, &rows), GW_ENOMEM);
    gw_assert_status(gw_body_sim_run(c, 10, 0, GW_BODY_MASK_ALL, ra, 10, &rows), GW_EINVAL);
    gw_assert_status(gw_body_sim_run(c, 10, 1, 0, ra, 10, &rows), GW_EINVAL);
    gw_assert_status(gw_body_sim_run(c, 10, 1, GW_BODY_MASK_ALL + 1, ra, 10, &rows), GW_EINVAL);
    gw_assert_status(gw_body_sim_run(c, 10, 1, GW_BODY_MASK_ALL, NULL, 10, &rows), GW_EINVAL);
    gw_assert_status(gw_body_sim_run(c, 10, 1, GW_BODY_MASK_ALL, ra, 10, NULL), GW_EINVAL);
    gw_assert_status(gw_body_sim_run(NULL, 10, 1, GW_BODY_MASK_ALL, ra, 10, &rows), GW_EINVAL);
    gw_assert_status(gw_body_sim_sample(c, GW_BODY_MASK_ALL, NULL), GW_EINVAL);
    gw_assert_status(gw_body_sim_row_width(c, 0, &ncol), GW_EINVAL);
    GWT_OUT(gw_body_state, x2);
    gw_assert_ok(gw_body_sim_get_state(c, &x2));
    assert_true(x2.t == x.t);
    /* fewer steps than a stride: no row, data may be NULL, the steps are done */
    gw_assert_ok(gw_body_sim_run(c, 5, 7, GW_BODY_MASK_ALL, NULL, 0, &rows));
    assert_int_equal(rows, 0);
    gw_assert_ok(gw_body_sim_get_state(c, &x2));
    gw_assert_near(x2.t, (double)x.t + 5 * (double)S.sp.dt, 1e-6, 0);
    free(ra);
    free(rb);
    free(sa);
    free(sb);
    gw_body_sim_free(a);
    gw_body_sim_free(b);
    gw_body_sim_free(c);
}

static void test_save_restore_replay(void **st)
{
    (void)st;
    setup S;
    mk(&S, 1.0);
    gw_body_sim *a = make(&S, 2);
    perturb(a);
    gw_assert_ok(gw_body_sim_step(a, 500));
    size_t n = 0, ncol = 0;
    gw_assert_ok(gw_body_sim_state_size(a, &n));
    gw_assert_ok(gw_body_sim_row_width(a, GW_BODY_MASK_ALL, &ncol));
    unsigned char *buf = malloc(n + 1), *other = malloc(n);
    const size_t nrow = 300;
    gw_real *r1 = calloc(nrow * ncol, sizeof *r1), *r2 = calloc(nrow * ncol, sizeof *r2),
            *r3 = calloc(nrow * ncol, sizeof *r3);
    assert_non_null(buf);
    assert_non_null(other);
    assert_true(r1 && r2 && r3);
    size_t rows = 0;
    gw_alloc_reset();
    gw_assert_ok(gw_body_sim_save_state(a, buf + 1, n)); /* any alignment */
    gw_assert_ok(gw_body_sim_run(a, 3 * nrow, 3, GW_BODY_MASK_ALL, r1, nrow, &rows));
    /* a new law after the save: the restore brings the saved laws back */
    gw_assert_ok(gw_body_sim_set_pto(a, 0, NULL));
    gw_assert_ok(gw_body_sim_restore_state(a, buf + 1, n));
    gw_assert_ok(gw_body_sim_run(a, 3 * nrow, 3, GW_BODY_MASK_ALL, r2, nrow, &rows));
    assert_int_equal(gw_alloc_count(), 0);
    assert_memory_equal(r1, r2, nrow * ncol * sizeof *r1);
    /* into a second simulator made from the same parameters, in caller memory */
    size_t wb = 0;
    gw_assert_ok(gw_body_sim_workspace_size(&S.sp, &S.b, S.u, 2, &S.w, &wb));
    static _Alignas(GW_BODY_ALIGN) unsigned char mem[16384];
    assert_true(wb <= sizeof mem);
    gw_body_sim *c = NULL;
    gw_assert_ok(gw_body_sim_init_static(&S.sp, &S.b, S.u, 2, &S.w, mem, sizeof mem, &c));
    memcpy(other, buf + 1, n); /* relocated bytes */
    gw_assert_ok(gw_body_sim_restore_state(c, other, n));
    gw_assert_ok(gw_body_sim_run(c, 3 * nrow, 3, GW_BODY_MASK_ALL, r3, nrow, &rows));
    assert_memory_equal(r1, r3, nrow * ncol * sizeof *r1);
    GWT_OUT(gw_body_state, x);
    gw_assert_ok(gw_body_sim_get_state(c, &x));
    gw_assert_near(x.t, 1400 * (double)S.sp.dt, 1e-6, 0);
    /* reset goes back to the saved simulator's reset state */
    gw_assert_ok(gw_body_sim_reset(c));
    gw_assert_ok(gw_body_sim_get_state(c, &x));
    assert_true(x.t == 0 && x.x[2] == (gw_real)0.03);
    free(buf);
    free(other);
    free(r1);
    free(r2);
    free(r3);
    gw_body_sim_free(a);
}

GWT_STATE_IO(io, gw_body_sim, gw_body_sim_save_state, gw_body_sim_restore_state);

static void test_refused_buffers(void **st)
{
    (void)st;
    setup S, S2;
    mk(&S, 1.0);
    mk(&S2, 1.5); /* other wave amplitudes: same layout, other parameters */
    gw_body_sim *a = make(&S, 2), *t = make(&S, 2), *o = make(&S2, 2), *one = make(&S, 1);
    gw_assert_ok(gw_body_sim_step(a, 77));
    gw_assert_ok(gw_body_sim_step(t, 33));
    size_t n = 0, n2 = 0, n1 = 0;
    gw_assert_ok(gw_body_sim_state_size(a, &n));
    gw_assert_ok(gw_body_sim_state_size(o, &n2));
    gw_assert_ok(gw_body_sim_state_size(one, &n1));
    assert_int_equal(n, n2);
    assert_true(n1 < n);
    print_message("saved state: %zu B (6 DOF, 2 units, %d radiation states, 2 wave components), %zu B with 1 unit\n",
                  n, GWT_NRAD, n1);
    unsigned char *buf = malloc(n), *ref = malloc(n), *bad = malloc(n + 8), *b2 = malloc(n);
    assert_true(buf && ref && bad && b2);
    gw_assert_ok(gw_body_sim_save_state(a, buf, n));
    gw_assert_ok(gw_body_sim_save_state(t, ref, n));
    gw_assert_ok(gw_body_sim_save_state(o, b2, n));
    /* foreign: other parameters (fingerprint), other unit count (length) */
    gw_assert_status(gw_body_sim_restore_state(t, b2, n), GW_EINVAL);
    gw_assert_status(gw_body_sim_restore_state(o, buf, n), GW_EINVAL);
    gw_assert_status(gw_body_sim_restore_state(one, buf, n), GW_ESIZE);
    /* a pitch-only simulator's state: another magic */
    {
        gw_sim_params sp;
        gw_hull_params h;
        gw_sim *ps = NULL;
        gw_sim_params_init(&sp);
        gw_hull_params_init(&h);
        h.inertia = 1000;
        gw_assert_ok(gw_sim_create(&sp, &h, NULL, NULL, NULL, &ps));
        size_t np = 0;
        gw_assert_ok(gw_sim_state_size(ps, &np));
        unsigned char *pb = calloc(1, np > n ? np : n);
        assert_non_null(pb);
        gw_assert_ok(gw_sim_save_state(ps, pb, np));
        gw_assert_status(gw_body_sim_restore_state(t, pb, np), GW_EPARSE);
        free(pb);
        gw_sim_free(ps);
    }
    /* truncated at every header length and some payload lengths */
    for (size_t k = 0; k < n; k += (k < 64 ? 1 : 101))
        gw_assert_status(gw_body_sim_restore_state(t, buf, k), GW_ESIZE);
    memcpy(bad, buf, n);
    gw_assert_status(gw_body_sim_restore_state(t, bad, n + 8), GW_EPARSE); /* longer than the header says */
    /* garbage, zeros */
    gwt_fill_random(bad, n, 4321);
    gw_assert_status(gw_body_sim_restore_state(t, bad, n), GW_EPARSE);
    memset(bad, 0, n);
    gw_assert_status(gw_body_sim_restore_state(t, bad, n), GW_EPARSE);
    /* one flipped bit in the payload: checksum */
    for (size_t i = 40; i < n; i += 17)
        gw_assert_status(gwt_state_flipped(&io, t, buf, bad, n, i, 0x08), GW_EPARSE);
    /* header fields */
    gw_assert_status(gwt_state_flipped(&io, t, buf, bad, n, 4, 1), GW_EUNSUP);
    gw_assert_status(gwt_state_flipped(&io, t, buf, bad, n, 6, 12), GW_EUNSUP);
    gw_assert_status(gwt_state_flipped(&io, t, buf, bad, n, 20, 1), GW_EINVAL);
    gw_assert_status(gw_body_sim_restore_state(t, NULL, n), GW_EINVAL);
    gw_assert_status(gw_body_sim_restore_state(NULL, buf, n), GW_EINVAL);
    gwt_state_unchanged(&io, t, ref, n);
    /* saving needs the whole size; the buffer stays untouched otherwise */
    memset(bad, 0x5a, n);
    gw_assert_status(gw_body_sim_save_state(a, bad, n - 1), GW_ENOMEM);
    for (size_t i = 0; i < n; ++i) assert_int_equal(bad[i], 0x5a);
    gw_assert_status(gw_body_sim_save_state(a, NULL, n), GW_EINVAL);
    gw_assert_status(gw_body_sim_state_size(a, NULL), GW_EINVAL);
    /* a dead handle (a memcpy'd copy): GW_ESTATE */
    {
        static _Alignas(GW_BODY_ALIGN) unsigned char cp[16384];
        size_t wb = 0;
        gw_assert_ok(gw_body_sim_workspace_size(&S.sp, &S.b, S.u, 2, &S.w, &wb));
        memcpy(cp, t, wb);
        gw_body_sim *d = (gw_body_sim *)(void *)cp;
        size_t rows = 0;
        gw_assert_status(gw_body_sim_state_size(d, &n1), GW_ESTATE);
        gw_assert_status(gw_body_sim_save_state(d, bad, n), GW_ESTATE);
        gw_assert_status(gw_body_sim_restore_state(d, buf, n), GW_ESTATE);
        gw_assert_status(gw_body_sim_run(d, 1, 1, GW_BODY_MASK_ALL, (gw_real *)(void *)bad, 0, &rows), GW_ESTATE);
    }
    /* the good buffer still restores */
    gw_assert_ok(gw_body_sim_restore_state(t, buf, n));
    gwt_state_unchanged(&io, t, buf, n);
    free(buf);
    free(ref);
    free(bad);
    free(b2);
    gw_body_sim_free(a);
    gw_body_sim_free(t);
    gw_body_sim_free(o);
    gw_body_sim_free(one);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_run_equals_steps),
        cmocka_unit_test(test_save_restore_replay),
        cmocka_unit_test(test_refused_buffers),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
