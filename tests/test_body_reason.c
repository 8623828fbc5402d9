/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Reasons of the six-DOF body's checks (issue 20): gw_body_params_check_reason,
 * gw_unit_params_check_reason and gw_body_sim_check_reason give exactly the
 * status of the call they mirror (gw_body_params_check, gw_unit_params_check,
 * gw_body_sim_create), name the refused field as a C expression relative to
 * the arguments, say what it must be, leave the inputs untouched, allocate
 * nothing, and give "" / "" on GW_OK.
 */
#include "gw_test.h"
#include "gw_body_fixture.h"

#include <math.h>
#include <string.h>

typedef struct setup {
    gw_sim_params sp;
    gw_body_params b;
    gwt_rad R;
    gw_gyro_params g[2];
    gw_pto_params p[2];
    gw_unit_params u[2];
    gw_real om[1], amp[6], ph[6];
    gw_body_wave w;
} setup;

static void mk(setup *s)
{
    memset(s, 0, sizeof *s);
    gwt_body_twin(&s->sp, &s->b, &s->R, s->g, s->p, s->u);
    s->om[0] = (gw_real)1.2;
    for (int i = 0; i < 6; ++i) {
        s->amp[i] = (gw_real)(100 * (i + 1));
        s->ph[i] = (gw_real)(0.1 * i);
    }
    s->w.struct_size = sizeof s->w;
    s->w.n = 1;
    s->w.omega = s->om;
    s->w.amplitude = s->amp;
    s->w.phase = s->ph;
}

static void expect_reason(const gw_reason *why, const char *field)
{
    assert_non_null(why->field);
    assert_non_null(why->reason);
    assert_string_equal(why->field, field);
    assert_true(strlen(why->reason) > 0);
}

/* gw_body_sim_check_reason on s with nunits: status want (= create's, which
 * is also checked: nothing created, nothing allocated), field named, the
 * inputs byte for byte unchanged. */
static void expect_sim(setup *s, size_t nunits, gw_status want, const char *field)
{
    setup copy;
    gw_reason why = {NULL, NULL};
    gw_body_sim *sentinel = (gw_body_sim *)(void *)&copy, *out = sentinel;
    memcpy(&copy, s, sizeof copy);
    gw_alloc_reset();
    gw_assert_status(gw_body_sim_check_reason(&s->sp, &s->b, s->u, nunits, &s->w, &why), want);
    assert_int_equal(gw_alloc_count(), 0);
    assert_memory_equal(&copy, s, sizeof copy);
    if (want == GW_OK) {
        assert_string_equal(why.field, "");
        assert_string_equal(why.reason, "");
    } else {
        expect_reason(&why, field);
    }
    gw_assert_status(gw_body_sim_check_reason(&s->sp, &s->b, s->u, nunits, &s->w, NULL), want);
    gw_assert_status(gw_body_sim_create(&s->sp, &s->b, s->u, nunits, &s->w, &out), want);
    if (want != GW_OK) {
        assert_true(out == sentinel);
    } else {
        gw_body_sim_free(out);
    }
}

static void test_ok(void **st)
{
    (void)st;
    setup s;
    gw_reason why = {"x", "y"};
    mk(&s);
    gw_assert_ok(gw_body_params_check_reason(&s.b, &why));
    assert_string_equal(why.field, "");
    assert_string_equal(why.reason, "");
    why.field = why.reason = "x";
    gw_assert_ok(gw_unit_params_check_reason(&s.u[1], &why));
    assert_string_equal(why.field, "");
    assert_string_equal(why.reason, "");
    expect_sim(&s, 2, GW_OK, "");
    expect_sim(&s, 0, GW_OK, "");
    gw_assert_ok(gw_body_params_check_reason(&s.b, NULL));
    gw_assert_ok(gw_unit_params_check_reason(&s.u[0], NULL));
}

/* A bad hull field: the status of gw_body_params_check, the field, the hull unchanged. */
static void expect_body(gw_body_params *b, gw_status want, const char *field)
{
    gw_body_params copy = *b;
    gw_reason why = {NULL, NULL};
    gw_assert_status(gw_body_params_check(b), want);
    gw_assert_status(gw_body_params_check_reason(b, &why), want);
    gw_assert_status(gw_body_params_check_reason(b, NULL), want);
    expect_reason(&why, field);
    assert_memory_equal(&copy, b, sizeof copy);
}

static void test_body_fields(void **st)
{
    (void)st;
    setup s;
    gw_reason why = {NULL, NULL};
    gw_assert_status(gw_body_params_check_reason(NULL, &why), GW_EINVAL);
    expect_reason(&why, "body");

    mk(&s);
    s.b.struct_size = 3;
    expect_body(&s.b, GW_EINVAL, "body.struct_size");
    mk(&s);
    s.b.dof_mask = 0;
    expect_body(&s.b, GW_EINVAL, "body.dof_mask");
    s.b.dof_mask = 1u << 6;
    expect_body(&s.b, GW_EINVAL, "body.dof_mask");
    mk(&s);
    s.b.mass[3] = (gw_real)NAN;
    expect_body(&s.b, GW_ENONFINITE, "body.mass");
    mk(&s);
    s.b.a_inf[5] = (gw_real)INFINITY;
    expect_body(&s.b, GW_ENONFINITE, "body.a_inf");
    mk(&s);
    s.b.restoring[7] = (gw_real)NAN;
    expect_body(&s.b, GW_ENONFINITE, "body.restoring");
    mk(&s);
    s.b.damping[0] = (gw_real)-INFINITY;
    expect_body(&s.b, GW_ENONFINITE, "body.damping");
    mk(&s);
    s.b.mass[1] += (gw_real)100; /* mass[6] unchanged: not symmetric */
    expect_body(&s.b, GW_EINVAL, "body.mass");
    mk(&s);
    s.b.a_inf[2] += (gw_real)100;
    expect_body(&s.b, GW_EINVAL, "body.a_inf");
    mk(&s);
    s.b.mass[0] = (gw_real)-1; /* negative own mass on an active DOF */
    s.b.a_inf[0] = (gw_real)1e6;
    expect_body(&s.b, GW_EINVAL, "body.mass");
    mk(&s);
    s.b.mass[14] = s.b.a_inf[14] = 0; /* heave mass 0: not positive definite */
    expect_body(&s.b, GW_EINVAL, "body.mass");
    /* radiation */
    mk(&s);
    s.R.r.struct_size = 0;
    expect_body(&s.b, GW_EINVAL, "body.radiation.struct_size");
    mk(&s);
    s.R.r.order = GW_BODY_MAX_RAD_ORDER + 1;
    expect_body(&s.b, GW_ESIZE, "body.radiation.order");
    mk(&s);
    s.R.r.order = 0;
    expect_body(&s.b, GW_ESIZE, "body.radiation.order");
    mk(&s);
    s.R.r.b = NULL;
    expect_body(&s.b, GW_ESIZE, "body.radiation.b");
    mk(&s);
    s.R.a[1] = (gw_real)NAN;
    expect_body(&s.b, GW_ENONFINITE, "body.radiation.a");
    mk(&s);
    s.R.c[2] = (gw_real)INFINITY;
    expect_body(&s.b, GW_ENONFINITE, "body.radiation.c");
}

static void expect_unit(gw_unit_params *u, gw_status want, const char *field)
{
    gw_unit_params copy = *u;
    gw_reason why = {NULL, NULL};
    gw_assert_status(gw_unit_params_check(u), want);
    gw_assert_status(gw_unit_params_check_reason(u, &why), want);
    gw_assert_status(gw_unit_params_check_reason(u, NULL), want);
    expect_reason(&why, field);
    assert_memory_equal(&copy, u, sizeof copy);
}

static void test_unit_fields(void **st)
{
    (void)st;
    setup s;
    gw_reason why = {NULL, NULL};
    gw_assert_status(gw_unit_params_check_reason(NULL, &why), GW_EINVAL);
    expect_reason(&why, "unit");
    mk(&s);
    s.u[0].struct_size = 1;
    expect_unit(&s.u[0], GW_EINVAL, "unit.struct_size");
    mk(&s);
    s.u[0].gyro = NULL;
    expect_unit(&s.u[0], GW_EINVAL, "unit.gyro");
    mk(&s);
    s.g[0].spin_inertia = (gw_real)NAN;
    expect_unit(&s.u[0], GW_ENONFINITE, "unit.gyro");
    mk(&s);
    s.p[0].damping = (gw_real)-1;
    expect_unit(&s.u[0], gw_pto_params_check(&s.p[0]), "unit.pto");
    assert_int_not_equal(gw_pto_params_check(&s.p[0]), GW_OK);
    mk(&s);
    s.u[0].mount[4] = (gw_real)NAN;
    expect_unit(&s.u[0], GW_ENONFINITE, "unit.mount");
    mk(&s);
    s.u[0].mount[1] = (gw_real)0.5; /* not orthonormal */
    expect_unit(&s.u[0], GW_EINVAL, "unit.mount");
    mk(&s);
    s.u[0].mount[0] = (gw_real)-1; /* a reflection: det -1 */
    expect_unit(&s.u[0], GW_EINVAL, "unit.mount");
}

static void test_sim_fields(void **st)
{
    (void)st;
    setup s;
    gw_reason why = {NULL, NULL};
    mk(&s);
    gw_assert_status(gw_body_sim_check_reason(NULL, &s.b, s.u, 2, &s.w, &why), GW_EINVAL);
    expect_reason(&why, "p");
    gw_assert_status(gw_body_sim_check_reason(&s.sp, NULL, s.u, 2, &s.w, &why), GW_EINVAL);
    expect_reason(&why, "body");
    gw_assert_status(gw_body_sim_check_reason(&s.sp, &s.b, NULL, 2, &s.w, &why), GW_EINVAL);
    expect_reason(&why, "units");
    expect_sim(&s, GW_MAX_UNITS + 1, GW_ESIZE, "nunits");
    s.sp.dt = (gw_real)NAN;
    expect_sim(&s, 2, GW_ENONFINITE, "p.dt");
    mk(&s);
    s.sp.dt = (gw_real)-0.01;
    expect_sim(&s, 2, GW_EINVAL, "p.dt");
    mk(&s);
    s.sp.dt = 0;
    expect_sim(&s, 2, GW_EINVAL, "p.dt");
    mk(&s);
    s.sp.pitch0 = (gw_real)INFINITY;
    expect_sim(&s, 2, GW_ENONFINITE, "p.pitch0");
    mk(&s);
    s.sp.struct_size = 1;
    expect_sim(&s, 2, GW_EINVAL, "p.struct_size");
    mk(&s);
    s.b.a_inf[2] += (gw_real)100;
    expect_sim(&s, 2, GW_EINVAL, "body.a_inf");
    /* the unit's index in the field */
    mk(&s);
    s.u[1].mount[2] = (gw_real)0.3;
    expect_sim(&s, 2, GW_EINVAL, "units[1].mount");
    expect_sim(&s, 1, GW_OK, ""); /* unit 1 not used */
    mk(&s);
    s.u[0].gyro = NULL;
    expect_sim(&s, 2, GW_EINVAL, "units[0].gyro");
    mk(&s);
    s.p[1].damping = (gw_real)NAN;
    expect_sim(&s, 2, gw_pto_params_check(&s.p[1]), "units[1].pto");
    mk(&s);
    s.u[1].struct_size = 0;
    expect_sim(&s, 2, GW_EINVAL, "units[1].struct_size");
    /* wave */
    mk(&s);
    s.w.struct_size = 0;
    expect_sim(&s, 2, GW_EINVAL, "wave.struct_size");
    mk(&s);
    s.w.phase = NULL;
    expect_sim(&s, 2, GW_EINVAL, "wave.phase");
    mk(&s);
    s.om[0] = (gw_real)-1;
    expect_sim(&s, 2, GW_EINVAL, "wave.omega");
    mk(&s);
    s.om[0] = (gw_real)NAN;
    expect_sim(&s, 2, GW_ENONFINITE, "wave.omega");
    mk(&s);
    s.amp[3] = (gw_real)INFINITY;
    expect_sim(&s, 2, GW_ENONFINITE, "wave.amplitude");
    mk(&s);
    s.ph[5] = (gw_real)NAN;
    expect_sim(&s, 2, GW_ENONFINITE, "wave.phase");
    /* the first refused field wins, as in create */
    mk(&s);
    s.u[0].mount[0] = (gw_real)NAN;
    s.ph[0] = (gw_real)NAN;
    expect_sim(&s, 2, GW_ENONFINITE, "units[0].mount");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ok),
        cmocka_unit_test(test_body_fields),
        cmocka_unit_test(test_unit_fields),
        cmocka_unit_test(test_sim_fields),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
