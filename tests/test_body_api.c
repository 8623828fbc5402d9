/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Body API contract: defaults, bad input (non-symmetric or indefinite
 * M + A_inf, mount not orthonormal or a reflection, mask 0, too many
 * units, inconsistent radiation sizes, NaN/Inf in every field) gives a
 * clear status, builds nothing and leaves outputs untouched; caller memory
 * (workspace_size <= GW_BODY_WORKSPACE_BYTES, a tight bound: its slack
 * for the largest configuration is the alignment pads; a static buffer,
 * too small, misaligned); output structs written only as far as struct_size; reset;
 * the 8 KiB target for 6 DOF, 2 units, 32 radiation states; live handles
 * (a memcpy'd or zeroed simulator gives GW_ESTATE on every call).
 */
#include "gw_test.h"
#include "gw_body_fixture.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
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

static void mk(setup *s)
{
    memset(s, 0, sizeof *s);
    gwt_body_twin(&s->sp, &s->b, &s->R, s->g, s->p, s->u);
    for (int k = 0; k < 2; ++k) s->om[k] = (gw_real)(1.0 + k);
    for (int i = 0; i < 12; ++i) {
        s->amp[i] = (gw_real)(100 * (i + 1));
        s->ph[i] = (gw_real)(0.1 * i);
    }
    s->w.struct_size = sizeof s->w;
    s->w.n = 2;
    s->w.omega = s->om;
    s->w.amplitude = s->amp;
    s->w.phase = s->ph;
}

/* create must fail with `want`, allocate nothing and leave out alone */
static void expect_fail(setup *s, size_t nunits, gw_status want)
{
    gw_body_sim *sentinel = (gw_body_sim *)(void *)&want;
    gw_body_sim *out = sentinel;
    size_t bytes = 12345;
    gw_alloc_reset();
    gw_assert_status(gw_body_sim_create(&s->sp, &s->b, s->u, nunits, &s->w, &out), want);
    assert_true(out == sentinel);
    assert_int_equal(gw_alloc_count(), 0);
    gw_assert_status(gw_body_sim_workspace_size(&s->sp, &s->b, s->u, nunits, &s->w, &bytes), want);
    assert_true(bytes == 12345);
}

static void test_defaults(void **st)
{
    (void)st;
    gw_body_params b;
    gw_assert_status(gw_body_params_init(NULL), GW_EINVAL);
    gw_assert_ok(gw_body_params_init(&b));
    assert_int_equal(b.struct_size, sizeof b);
    assert_int_equal(b.dof_mask, GW_DOF_PITCH);
    assert_null(b.radiation);
    /* defaults have no mass: not positive definite */
    gw_assert_status(gw_body_params_check(&b), GW_EINVAL);
    b.mass[4 * 7] = 10;
    gw_assert_ok(gw_body_params_check(&b));
    gw_unit_params u;
    gw_assert_status(gw_unit_params_init(NULL), GW_EINVAL);
    gw_assert_ok(gw_unit_params_init(&u));
    assert_null(u.gyro);
    assert_null(u.pto);
    for (int i = 0; i < 9; ++i) assert_true(u.mount[i] == (i % 4 == 0 ? 1 : 0));
    gw_assert_status(gw_unit_params_check(&u), GW_EINVAL); /* gyro required */
    assert_int_equal(GW_DOF_ALL, GW_DOF_SURGE | GW_DOF_SWAY | GW_DOF_HEAVE | GW_DOF_ROLL | GW_DOF_PITCH | GW_DOF_YAW);
}

static void test_bad_matrices(void **st)
{
    (void)st;
    setup s;
    mk(&s);
    s.b.mass[0 * 6 + 4] += 1; /* non-symmetric mass */
    expect_fail(&s, 2, GW_EINVAL);
    mk(&s);
    s.b.a_inf[2 * 6 + 4] += 1;
    expect_fail(&s, 2, GW_EINVAL);
    mk(&s);
    s.b.a_inf[3 * 7] = -2000; /* M + A_inf indefinite in roll */
    expect_fail(&s, 2, GW_EINVAL);
    s.b.dof_mask = GW_DOF_ALL & ~GW_DOF_ROLL; /* ... but roll inactive: fine */
    gw_body_sim *o = NULL;
    gw_assert_ok(gw_body_sim_create(&s.sp, &s.b, s.u, 2, &s.w, &o));
    gw_body_sim_free(o);
    mk(&s);
    s.b.mass[1 * 6 + 3] = s.b.mass[3 * 6 + 1] = 5000; /* symmetric, indefinite coupling */
    expect_fail(&s, 2, GW_EINVAL);
    /* a negative rigid-body mass that a large added mass would hide: refused */
    mk(&s);
    s.b.a_inf[2 * 7] += 3.0 * s.b.mass[2 * 7];
    gw_assert_ok(gw_body_params_check(&s.b));
    s.b.mass[2 * 7] = -s.b.mass[2 * 7]; /* M + A_inf still positive definite */
    expect_fail(&s, 2, GW_EINVAL);
    s.b.dof_mask = GW_DOF_ALL & ~GW_DOF_HEAVE; /* ... but heave inactive: fine */
    gw_assert_ok(gw_body_params_check(&s.b));
    /* restoring and damping may be non-symmetric */
    mk(&s);
    s.b.restoring[0 * 6 + 5] = 77;
    s.b.damping[1 * 6 + 2] = 5;
    gw_assert_ok(gw_body_params_check(&s.b));
    /* masks */
    mk(&s);
    s.b.dof_mask = 0;
    expect_fail(&s, 2, GW_EINVAL);
    s.b.dof_mask = 0x40;
    expect_fail(&s, 2, GW_EINVAL);
    mk(&s);
    s.b.struct_size = sizeof s.b - 1;
    expect_fail(&s, 2, GW_EINVAL);
}

static void test_nonfinite_everywhere(void **st)
{
    (void)st;
    setup s;
    const double bad[2] = {NAN, INFINITY};
    for (int k = 0; k < 2; ++k) {
        for (int m = 0; m < 4; ++m)
            for (int i = 0; i < 36; ++i) {
                mk(&s);
                gw_real *a = m == 0 ? s.b.mass : m == 1 ? s.b.a_inf : m == 2 ? s.b.restoring : s.b.damping;
                a[i] = (gw_real)bad[k];
                expect_fail(&s, 2, GW_ENONFINITE);
            }
        for (int i = 0; i < GWT_NRAD * GWT_NRAD; ++i) {
            mk(&s);
            s.R.a[i] = (gw_real)bad[k];
            expect_fail(&s, 2, GW_ENONFINITE);
        }
        for (int i = 0; i < GWT_NRAD * 6; ++i) {
            mk(&s);
            s.R.b[i] = (gw_real)bad[k];
            expect_fail(&s, 2, GW_ENONFINITE);
            mk(&s);
            s.R.c[i] = (gw_real)bad[k];
            expect_fail(&s, 2, GW_ENONFINITE);
        }
        for (int i = 0; i < 9; ++i) {
            mk(&s);
            s.u[1].mount[i] = (gw_real)bad[k];
            expect_fail(&s, 2, GW_ENONFINITE);
        }
        for (int i = 0; i < 2; ++i) {
            mk(&s);
            s.om[i] = (gw_real)bad[k];
            expect_fail(&s, 2, GW_ENONFINITE);
        }
        for (int i = 0; i < 12; ++i) {
            mk(&s);
            s.amp[i] = (gw_real)bad[k];
            expect_fail(&s, 2, GW_ENONFINITE);
            mk(&s);
            s.ph[i] = (gw_real)bad[k];
            expect_fail(&s, 2, GW_ENONFINITE);
        }
        mk(&s);
        s.sp.dt = (gw_real)bad[k];
        expect_fail(&s, 2, GW_ENONFINITE);
        mk(&s);
        s.g[1].spin_speed = (gw_real)bad[k];
        expect_fail(&s, 2, GW_ENONFINITE);
        mk(&s);
        s.p[0].stiffness = (gw_real)bad[k];
        expect_fail(&s, 2, GW_ENONFINITE);
    }
}

static void test_bad_units_radiation_wave(void **st)
{
    (void)st;
    setup s;
    mk(&s);
    s.u[1].mount[0] *= (gw_real)1.01; /* not orthonormal */
    expect_fail(&s, 2, GW_EINVAL);
    mk(&s);
    for (int i = 0; i < 3; ++i) s.u[1].mount[3 * i + 2] = -s.u[1].mount[3 * i + 2]; /* a reflection */
    expect_fail(&s, 2, GW_EINVAL);
    mk(&s);
    s.u[0].gyro = NULL;
    expect_fail(&s, 2, GW_EINVAL);
    mk(&s);
    s.g[0].spin_inertia = 0;
    expect_fail(&s, 2, GW_EINVAL);
    mk(&s);
    s.p[1].damping = -1;
    expect_fail(&s, 2, GW_EINVAL);
    mk(&s);
    s.u[0].struct_size = 3;
    expect_fail(&s, 2, GW_EINVAL);
    mk(&s);
    expect_fail(&s, GW_MAX_UNITS + 1, GW_ESIZE);
    {
        gw_body_sim *o = NULL;
        gw_assert_status(gw_body_sim_create(&s.sp, &s.b, NULL, 1, &s.w, &o), GW_EINVAL);
        assert_null(o);
        gw_assert_ok(gw_body_sim_create(&s.sp, &s.b, NULL, 0, &s.w, &o)); /* hull alone */
        gw_body_sim_free(o);
    }
    /* radiation sizes */
    mk(&s);
    s.R.r.a = NULL;
    expect_fail(&s, 2, GW_ESIZE);
    mk(&s);
    s.R.r.order = 0;
    expect_fail(&s, 2, GW_ESIZE);
    mk(&s);
    s.R.r.order = GW_BODY_MAX_RAD_ORDER + 1;
    expect_fail(&s, 2, GW_ESIZE);
    mk(&s);
    s.R.r.struct_size = 8;
    expect_fail(&s, 2, GW_EINVAL);
    /* wave */
    mk(&s);
    s.w.amplitude = NULL;
    expect_fail(&s, 2, GW_EINVAL);
    mk(&s);
    s.om[1] = -1;
    expect_fail(&s, 2, GW_EINVAL);
    mk(&s);
    s.w.struct_size = 0;
    expect_fail(&s, 2, GW_EINVAL);
    mk(&s);
    s.sp.dt = 0;
    expect_fail(&s, 2, GW_EINVAL);
    mk(&s);
    s.sp.struct_size = 1;
    expect_fail(&s, 2, GW_EINVAL);
}

static void test_memory(void **st)
{
    (void)st;
    setup s;
    mk(&s);
    /* a static buffer sized at compile time */
    static _Alignas(GW_BODY_ALIGN) unsigned char buf[GW_BODY_WORKSPACE_BYTES(GWT_NRAD, 2, 2)];
    size_t bytes = 0;
    gw_assert_ok(gw_body_sim_workspace_size(&s.sp, &s.b, s.u, 2, &s.w, &bytes));
    print_message("workspace: %zu B (bound %zu B)\n", bytes, sizeof buf);
    assert_true(bytes <= sizeof buf);
    gw_body_sim *o = NULL, *sentinel = (gw_body_sim *)(void *)&bytes;
    o = sentinel;
    gw_assert_status(gw_body_sim_init_static(&s.sp, &s.b, s.u, 2, &s.w, buf, bytes - 1, &o), GW_ENOMEM);
    assert_true(o == sentinel);
    gw_assert_status(gw_body_sim_init_static(&s.sp, &s.b, s.u, 2, &s.w, buf + 1, bytes, &o), GW_EINVAL);
    assert_true(o == sentinel);
    gw_alloc_reset();
    gw_assert_ok(gw_body_sim_init_static(&s.sp, &s.b, s.u, 2, &s.w, buf, sizeof buf, &o));
    gw_assert_ok(gw_body_sim_step(o, 100));
    assert_int_equal(gw_alloc_count(), 0);
    gw_body_sim_free(o); /* static: no-op */
    gw_body_sim_free(NULL);
    gw_assert_ok(gw_body_sim_step(o, 1));

    /* the macro bounds every configuration: masks, units, dense/modal, components */
    for (int dense = 0; dense < 2; ++dense)
        for (unsigned mask = 1; mask <= GW_DOF_ALL; mask = mask * 2 + 1)
            for (size_t nu = 0; nu <= GW_MAX_UNITS; ++nu) {
                gw_unit_params uu[GW_MAX_UNITS];
                for (size_t k = 0; k < nu; ++k) uu[k] = s.u[k % 2];
                mk(&s);
                gwt_radiation(&s.R, dense);
                s.b.dof_mask = mask;
                size_t need = 0;
                gw_assert_ok(gw_body_sim_workspace_size(&s.sp, &s.b, nu ? uu : NULL, nu, &s.w, &need));
                assert_true(need <= GW_BODY_WORKSPACE_BYTES(GWT_NRAD, nu, 2));
            }

    /* tight corners: order 1 and 2, four units, many components, pitch only */
    for (size_t order = 1; order <= 3; ++order) {
        static gw_real a1[9], b1[18], c1[18];
        for (size_t i = 0; i < 9; ++i) a1[i] = i % 4 == 0 ? (gw_real)-1 : (gw_real)(order == 3 && i == 1 ? 0.5 : 0);
        for (size_t i = 0; i < 18; ++i) b1[i] = c1[i] = (gw_real)1;
        gw_radiation_mimo r1 = {sizeof r1, order, a1, b1, c1};
        static gw_real om[64], am[64 * 6], pp[64 * 6];
        for (int i = 0; i < 64; ++i) om[i] = (gw_real)(0.5 + 0.01 * i);
        for (int i = 0; i < 64 * 6; ++i) am[i] = pp[i] = (gw_real)0.1;
        gw_body_wave w64 = {sizeof w64, 64, om, am, pp};
        gw_unit_params uu[GW_MAX_UNITS];
        for (size_t k = 0; k < GW_MAX_UNITS; ++k) uu[k] = s.u[k % 2];
        for (unsigned mask = 1; mask <= GW_DOF_ALL; mask = mask * 2 + 1) {
            mk(&s);
            s.b.dof_mask = mask;
            s.b.radiation = &r1;
            size_t need = 0;
            gw_assert_ok(gw_body_sim_workspace_size(&s.sp, &s.b, uu, GW_MAX_UNITS, &w64, &need));
            assert_true(need <= GW_BODY_WORKSPACE_BYTES(order, GW_MAX_UNITS, 64));
            gw_assert_ok(gw_body_sim_workspace_size(&s.sp, &s.b, NULL, 0, NULL, &need));
            assert_true(need <= GW_BODY_WORKSPACE_BYTES(order, 0, 0));
        }
    }

    /* heap failure: GW_ENOMEM, nothing built */
    mk(&s); /* (s pointed at the loop's radiation) */
    gw_alloc_set_fail(1);
    o = sentinel;
    gw_assert_status(gw_body_sim_create(&s.sp, &s.b, s.u, 2, &s.w, &o), GW_ENOMEM);
    gw_alloc_set_fail(0);
    assert_true(o == sentinel);
}

static void test_workspace_target(void **st)
{
    (void)st;
    /* 6 DOF, 2 units, 32 modal radiation states: <= 8 KiB (issue 12) */
    setup s;
    mk(&s);
    enum { N = 32 };
    static gw_real a[N * N], b[N * 6], c[6 * N];
    memset(a, 0, sizeof a);
    for (int k = 0; k < N / 2; ++k) {
        a[(2 * k) * N + 2 * k] = a[(2 * k + 1) * N + 2 * k + 1] = (gw_real)-1;
        a[(2 * k) * N + 2 * k + 1] = (gw_real)(1 + k);
        a[(2 * k + 1) * N + 2 * k] = (gw_real)-(1 + k);
    }
    for (int i = 0; i < N * 6; ++i) b[i] = c[i] = (gw_real)0.1;
    gw_radiation_mimo r = {sizeof r, N, a, b, c};
    s.b.radiation = &r;
    size_t bytes = 0;
    gw_assert_ok(gw_body_sim_workspace_size(&s.sp, &s.b, s.u, 2, NULL, &bytes));
    print_message("workspace, 6 DOF, 2 units, 32 radiation states (%s): %zu B\n",
                  sizeof(gw_real) == 8 ? "double" : "float", bytes);
    assert_true(bytes <= 8192);
    assert_true(bytes <= GW_BODY_WORKSPACE_BYTES(N, 2, 0));
}

/* GW_BODY_WORKSPACE_BYTES is a tight bound: over a grid of orders (to
 * GW_BODY_MAX_RAD_ORDER), units (to GW_MAX_UNITS) and wave components, the
 * largest configuration (six DOFs, every unit FREE with an end stop, dense
 * radiation) needs at most the macro and at least the macro less its
 * alignment allowance (17 blocks x (GW_BODY_ALIGN - 4) B) less 64 B; the
 * others (modal radiation, HELD spins, no stops, fewer DOFs) need no more. */
static void test_workspace_macro_tight(void **st)
{
    (void)st;
    enum { NMAX = GW_BODY_MAX_RAD_ORDER, CMAX = 64 };
    static gw_real a[NMAX * NMAX], b[NMAX * 6], c[6 * NMAX];
    static gw_real om[CMAX], am[CMAX * 6], ph[CMAX * 6];
    const size_t orders[] = {0, 1, 2, 3, 4, 7, 16, 32, 100, NMAX};
    const size_t comps[] = {0, 1, 2, 17, CMAX};
    const size_t allow = (size_t)17 * (GW_BODY_ALIGN - 4) + 64;
    size_t smin = (size_t)-1, smax = 0, nchecked = 0;
    for (size_t i = 0; i < CMAX; ++i) om[i] = (gw_real)(0.5 + 0.01 * (double)i);
    for (size_t i = 0; i < CMAX * 6; ++i) am[i] = ph[i] = (gw_real)0.1;
    for (size_t i = 0; i < NMAX * 6; ++i) b[i] = c[i] = (gw_real)0.1;
    gw_gyro_params g[2];
    gwt_gyro(&g[0], GW_GYRO_FULL, GW_SPIN_FREE);
    gwt_gyro(&g[1], GW_GYRO_REDUCED, GW_SPIN_HELD);
    for (size_t oi = 0; oi < sizeof orders / sizeof orders[0]; ++oi)
        for (int dense = 0; dense < 2; ++dense) {
            const size_t n = orders[oi];
            memset(a, 0, sizeof a);
            for (size_t k = 0; k < n; ++k) a[k * n + k] = (gw_real)-1;
            if (dense && n >= 3) a[n - 1] = (gw_real)0.01; /* row 0, last column: not block diagonal */
            gw_radiation_mimo r = {sizeof r, n, a, b, c};
            for (size_t ci = 0; ci < sizeof comps / sizeof comps[0]; ++ci)
                for (size_t nu = 0; nu <= GW_MAX_UNITS; ++nu)
                    for (int worst = 0; worst < 2; ++worst) {
                        setup s;
                        mk(&s);
                        s.b.dof_mask = worst ? GW_DOF_ALL : (GW_DOF_HEAVE | GW_DOF_PITCH);
                        s.b.radiation = n ? &r : NULL;
                        gw_body_wave w = {sizeof w, comps[ci], om, am, ph};
                        g[0].precession_limit = worst ? (gw_real)0.5 : (gw_real)INFINITY;
                        gw_unit_params uu[GW_MAX_UNITS];
                        for (size_t k = 0; k < nu; ++k) {
                            gw_unit_params_init(&uu[k]);
                            uu[k].gyro = &g[worst ? 0 : (int)(k % 2)];
                        }
                        size_t need = 0;
                        gw_assert_ok(gw_body_sim_workspace_size(&s.sp, &s.b, nu ? uu : NULL, nu,
                                                                comps[ci] ? &w : NULL, &need));
                        const size_t bound = GW_BODY_WORKSPACE_BYTES(n, nu, comps[ci]);
                        assert_true(need <= bound);
                        nchecked++;
                        if (!worst || !(dense || n <= 2)) continue;
                        if (bound - need < smin) smin = bound - need;
                        if (bound - need > smax) smax = bound - need;
                        assert_true(bound - need <= allow);
                    }
        }
    print_message("GW_BODY_WORKSPACE_BYTES: %zu configurations bounded; slack of the largest %zu..%zu B "
                  "(alignment allowance %zu B); (32, 2, 0) = %zu B\n",
                  nchecked, smin, smax, (size_t)17 * (GW_BODY_ALIGN - 4), (size_t)GW_BODY_WORKSPACE_BYTES(32, 2, 0));
}

static void test_outputs(void **st)
{
    (void)st;
    setup s;
    mk(&s);
    gw_body_sim *o = NULL;
    gw_assert_ok(gw_body_sim_create(&s.sp, &s.b, s.u, 2, &s.w, &o));
    gw_assert_ok(gw_body_sim_step(o, 50));
    /* partial struct: fields beyond struct_size untouched */
    gw_body_state x;
    memset(&x, 0x5a, sizeof x);
    x.struct_size = offsetof(gw_body_state, v);
    gw_assert_ok(gw_body_sim_get_state(o, &x));
    assert_int_equal(x.struct_size, offsetof(gw_body_state, v));
    gw_body_state ref;
    memset(&ref, 0x5a, sizeof ref);
    assert_memory_equal(&x.v, &ref.v, sizeof x.v);
    assert_true(x.t > (gw_real)0.49 && x.t < (gw_real)0.51);
    assert_true(x.x[4] != 0);
    x.struct_size = 0;
    gw_assert_status(gw_body_sim_get_state(o, &x), GW_EINVAL);
    GWT_OUT(gw_unit_state, us);
    gw_assert_status(gw_body_sim_get_unit(o, 2, &us), GW_ESIZE);
    gw_assert_status(gw_body_sim_get_unit(NULL, 0, &us), GW_EINVAL);
    gw_body_energy e;
    memset(&e, 0x5a, sizeof e);
    e.struct_size = offsetof(gw_body_energy, pto_energy);
    gw_assert_ok(gw_body_sim_get_energy(o, &e));
    gw_body_energy eref;
    memset(&eref, 0x5a, sizeof eref);
    assert_memory_equal(&e.pto_energy, &eref.pto_energy, sizeof e - offsetof(gw_body_energy, pto_energy));
    assert_true(e.excitation_work != 0);
    /* set_state: NaN refused, state unchanged */
    GWT_OUT(gw_body_state, a);
    GWT_OUT(gw_body_state, b2);
    gw_assert_ok(gw_body_sim_get_state(o, &a));
    gw_real xs[6] = {0, 0, 0, 0, 0, 0}, vs[6] = {0, 0, 0, 0, 0, 0};
    xs[2] = (gw_real)NAN;
    gw_assert_status(gw_body_sim_set_state(o, xs, vs), GW_ENONFINITE);
    gw_assert_ok(gw_body_sim_get_state(o, &b2));
    assert_memory_equal(&a, &b2, sizeof a);
    gw_real f[6] = {0, 0, (gw_real)INFINITY, 0, 0, 0};
    gw_assert_status(gw_body_sim_set_force(o, f), GW_ENONFINITE);
    gw_assert_status(gw_body_sim_set_unit_state(o, 2, 0, 0), GW_ESIZE);
    gw_assert_status(gw_body_sim_set_pto(o, 5, NULL), GW_ESIZE);
    gw_assert_status(gw_body_sim_step(NULL, 1), GW_EINVAL);
    /* a non-finite state stops the simulator: the last finite state is kept */
    {
        GWT_OUT(gw_body_state, before);
        GWT_OUT(gw_body_state, after);
        gw_real big[6] = {0, 0, (gw_real)1e30, 0, 0, 0};
        gw_assert_ok(gw_body_sim_set_force(o, big));
        gw_status st2 = GW_OK;
        for (int i = 0; i < 2000 && st2 == GW_OK; ++i) {
            gw_assert_ok(gw_body_sim_get_state(o, &before));
            st2 = gw_body_sim_step(o, 1);
        }
        gw_assert_status(st2, GW_ENONFINITE);
        gw_assert_ok(gw_body_sim_get_state(o, &after));
        assert_memory_equal(&before, &after, sizeof before);
        gw_assert_status(gw_body_sim_step(o, 1), GW_ENONFINITE);
        const gw_real zero[6] = {0, 0, 0, 0, 0, 0};
        gw_assert_ok(gw_body_sim_set_force(o, zero));
    }
    /* reset replays the same run */
    gw_assert_ok(gw_body_sim_reset(o));
    gw_assert_ok(gw_body_sim_step(o, 50));
    GWT_OUT(gw_body_state, c);
    gw_assert_ok(gw_body_sim_get_state(o, &c));
    assert_memory_equal(&a, &c, sizeof a);
    gw_body_sim_free(o);
}

/* every call on a block that is not a live simulator at its address: a
 * memcpy'd copy (the original freed), a zeroed static block; NULL stays
 * GW_EINVAL (issue 13 item 13) */
static void expect_dead(gw_body_sim *d)
{
    const gw_real z6[6] = {0, 0, 0, 0, 0, 0};
    gw_pto_params p;
    gw_pto_law l;
    gw_pto_params_init(&p);
    gw_pto_law_init(&l);
    GWT_OUT(gw_body_state, x);
    GWT_OUT(gw_unit_state, us);
    GWT_OUT(gw_body_energy, e);
    gw_assert_status(gw_body_sim_step(d, 1), GW_ESTATE);
    gw_assert_status(gw_body_sim_set_state(d, z6, z6), GW_ESTATE);
    gw_assert_status(gw_body_sim_set_unit_state(d, 0, 0, 0), GW_ESTATE);
    gw_assert_status(gw_body_sim_set_pto(d, 0, &p), GW_ESTATE);
    gw_assert_status(gw_body_sim_set_pto_law(d, 0, &l), GW_ESTATE);
    gw_assert_status(gw_body_sim_get_pto_law(d, 0, &l), GW_ESTATE);
    gw_assert_status(gw_body_sim_set_force(d, z6), GW_ESTATE);
    gw_assert_status(gw_body_sim_reset(d), GW_ESTATE);
    gw_assert_status(gw_body_sim_get_state(d, &x), GW_ESTATE);
    gw_assert_status(gw_body_sim_get_unit(d, 0, &us), GW_ESTATE);
    gw_assert_status(gw_body_sim_get_energy(d, &e), GW_ESTATE);
    assert_true(x.t == 0 && us.precession == 0 && e.pto_energy == 0); /* untouched */
    gw_body_sim_free(d); /* a no-op: not a live heap simulator */
}

static void test_live_handle(void **st)
{
    (void)st;
    setup S;
    mk(&S);
    gw_body_sim *s = NULL;
    gw_assert_ok(gw_body_sim_create(&S.sp, &S.b, S.u, 2, &S.w, &s));
    gw_assert_ok(gw_body_sim_step(s, 3));
    size_t bytes = 0;
    gw_assert_ok(gw_body_sim_workspace_size(&S.sp, &S.b, S.u, 2, &S.w, &bytes));
    /* a memcpy'd block (then the original freed): refused, not stepped */
    static _Alignas(GW_BODY_ALIGN) unsigned char copy[16384];
    assert_true(bytes <= sizeof copy);
    memcpy(copy, s, bytes);
    gw_body_sim_free(s);
    expect_dead((gw_body_sim *)(void *)copy);
    /* a zeroed static block (a simulator whose memory was cleared) */
    static _Alignas(GW_BODY_ALIGN) unsigned char buf[16384];
    gw_body_sim *z = NULL;
    gw_assert_ok(gw_body_sim_init_static(&S.sp, &S.b, S.u, 2, &S.w, buf, sizeof buf, &z));
    gw_assert_ok(gw_body_sim_step(z, 2));
    memset(buf, 0, sizeof buf);
    expect_dead(z);
    /* NULL: GW_EINVAL */
    gw_assert_status(gw_body_sim_step(NULL, 1), GW_EINVAL);
    gw_assert_status(gw_body_sim_reset(NULL), GW_EINVAL);
    gw_assert_status(gw_body_sim_set_pto_law(NULL, 0, NULL), GW_EINVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults),
        cmocka_unit_test(test_bad_matrices),
        cmocka_unit_test(test_nonfinite_everywhere),
        cmocka_unit_test(test_bad_units_radiation_wave),
        cmocka_unit_test(test_memory),
        cmocka_unit_test(test_workspace_target),
        cmocka_unit_test(test_workspace_macro_tight),
        cmocka_unit_test(test_outputs),
        cmocka_unit_test(test_live_handle),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
