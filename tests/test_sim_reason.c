/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Reasons of the simulator-side checks (issue 20): hull, gyro, wave, sim
 * parameters, losses and gw_sim_check_reason (gw_sim_create's inputs).
 * Each bad field gives the status the plain check (or gw_sim_create) gives,
 * the field named relative to the arguments and a reason; GW_OK gives ""
 * and ""; the input is left untouched; a NULL why is accepted. Non-finite
 * values are reported before range errors, as the plain checks order them.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#include <gyrowec/sim.h>

/* The reason: "" on GW_OK, a sentence otherwise. */
static void expect_reason(const gw_reason *why, gw_status st, const char *field)
{
    assert_string_equal(why->field, field);
    if (st == GW_OK)
        assert_string_equal(why->reason, "");
    else
        assert_true(strlen(why->reason) > 5);
}

static void expect_hull(const gw_hull_params *h, gw_status st, const char *field)
{
    gw_reason why = {"x", "x"};
    gw_hull_params copy = *h;
    gw_assert_status(gw_hull_params_check(h), st);
    gw_assert_status(gw_hull_params_check_reason(h, &why), st);
    expect_reason(&why, st, field);
    assert_memory_equal(&copy, h, sizeof copy);
    gw_assert_status(gw_hull_params_check_reason(h, NULL), st);
}

static void test_hull_reason(void **state)
{
    (void)state;
    gw_hull_params h, q;
    gw_reason why = {"x", "x"};
    gw_paper_hull(&h);
    expect_hull(&h, GW_OK, "");
    q = h; q.inertia = 0;
    expect_hull(&q, GW_EINVAL, "hull.inertia");
    q = h; q.inertia = NAN;
    expect_hull(&q, GW_ENONFINITE, "hull.inertia");
    q = h; q.a_inf = -1;
    expect_hull(&q, GW_EINVAL, "hull.a_inf");
    q = h; q.restoring = INFINITY;
    expect_hull(&q, GW_ENONFINITE, "hull.restoring");
    q = h; q.linear_damping = -2;
    expect_hull(&q, GW_EINVAL, "hull.linear_damping");
    q = h; q.radiation.order = GW_MAX_RAD_ORDER + 1;
    expect_hull(&q, GW_EINVAL, "hull.radiation.order");
    q = h; q.radiation.a[5] = NAN;
    expect_hull(&q, GW_ENONFINITE, "hull.radiation.a");
    q = h; q.radiation.b[3] = INFINITY;
    expect_hull(&q, GW_ENONFINITE, "hull.radiation.b");
    q = h; q.radiation.c[0] = NAN;
    expect_hull(&q, GW_ENONFINITE, "hull.radiation.c");
    /* an entry beyond the order is not used, so not checked */
    q = h; q.radiation.b[h.radiation.order] = NAN;
    expect_hull(&q, GW_OK, "");
    q = h; q.struct_size = 5;
    expect_hull(&q, GW_EINVAL, "hull.struct_size");
    /* the plain check's order: the hull's non-finite values, then its
     * ranges, then the radiation model */
    q = h; q.inertia = -1; q.restoring = NAN;
    expect_hull(&q, GW_ENONFINITE, "hull.restoring");
    q = h; q.inertia = -1; q.radiation.a[0] = NAN;
    expect_hull(&q, GW_EINVAL, "hull.inertia");
    gw_assert_status(gw_hull_params_check_reason(NULL, &why), GW_EINVAL);
    assert_string_equal(why.field, "hull");
}

static void expect_gyro(const gw_gyro_params *g, gw_status st, const char *field)
{
    gw_reason why = {"x", "x"};
    gw_gyro_params copy = *g;
    gw_assert_status(gw_gyro_params_check(g), st);
    gw_assert_status(gw_gyro_params_check_reason(g, &why), st);
    expect_reason(&why, st, field);
    assert_memory_equal(&copy, g, sizeof copy);
    gw_assert_status(gw_gyro_params_check_reason(g, NULL), st);
}

static void test_gyro_reason(void **state)
{
    (void)state;
    gw_gyro_params g, q;
    gw_reason why = {"x", "x"};
    gw_paper_gyro(&g);
    expect_gyro(&g, GW_OK, "");
    q = g; q.spin_inertia = 0;
    expect_gyro(&q, GW_EINVAL, "gyro.spin_inertia");
    q = g; q.spin_inertia = NAN;
    expect_gyro(&q, GW_ENONFINITE, "gyro.spin_inertia");
    q = g; q.transverse_inertia = -1;
    expect_gyro(&q, GW_EINVAL, "gyro.transverse_inertia");
    q = g; q.spin_speed = INFINITY;
    expect_gyro(&q, GW_ENONFINITE, "gyro.spin_speed");
    q = g; q.gimbal_inertia[2] = -1;
    expect_gyro(&q, GW_EINVAL, "gyro.gimbal_inertia[2]");
    q = g; q.gimbal_inertia[1] = NAN;
    expect_gyro(&q, GW_ENONFINITE, "gyro.gimbal_inertia[1]");
    /* no inertia about the precession axis */
    q = g; q.transverse_inertia = 0; q.gimbal_inertia[0] = 0;
    expect_gyro(&q, GW_EINVAL, "gyro.transverse_inertia");
    q = g; q.spin_mode = (gw_spin_mode)7;
    expect_gyro(&q, GW_EINVAL, "gyro.spin_mode");
    q = g; q.model = (gw_gyro_model)-1;
    expect_gyro(&q, GW_EINVAL, "gyro.model");
    q = g; q.precession_limit = 0;
    expect_gyro(&q, GW_EINVAL, "gyro.precession_limit");
    q = g; q.precession_limit = NAN;
    expect_gyro(&q, GW_ENONFINITE, "gyro.precession_limit");
    q = g; q.precession_limit = INFINITY; /* no end stop: valid */
    expect_gyro(&q, GW_OK, "");
    q = g; q.struct_size = 0;
    expect_gyro(&q, GW_EINVAL, "gyro.struct_size");
    q = g; q.spin_inertia = -1; q.gimbal_inertia[0] = INFINITY;
    expect_gyro(&q, GW_ENONFINITE, "gyro.gimbal_inertia[0]");
    gw_assert_status(gw_gyro_params_check_reason(NULL, &why), GW_EINVAL);
    assert_string_equal(why.field, "gyro");
}

static void expect_wave(const gw_wave *w, gw_status st, const char *field)
{
    gw_reason why = {"x", "x"};
    gw_assert_status(gw_wave_check(w), st);
    gw_assert_status(gw_wave_check_reason(w, &why), st);
    expect_reason(&why, st, field);
    gw_assert_status(gw_wave_check_reason(w, NULL), st);
}

static void test_wave_reason(void **state)
{
    (void)state;
    gw_wave_component c[2] = {gw_paper_component(), gw_paper_component()}, keep[2];
    gw_wave w = {2, c};
    gw_reason why = {"x", "x"};
    memcpy(keep, c, sizeof keep);
    expect_wave(&w, GW_OK, "");
    c[1].omega = -1;
    expect_wave(&w, GW_EINVAL, "wave.components.omega");
    c[1].omega = NAN;
    expect_wave(&w, GW_ENONFINITE, "wave.components.omega");
    memcpy(c, keep, sizeof c);
    c[0].amplitude = INFINITY;
    expect_wave(&w, GW_ENONFINITE, "wave.components.amplitude");
    memcpy(c, keep, sizeof c);
    c[1].phase = NAN;
    expect_wave(&w, GW_ENONFINITE, "wave.components.phase");
    /* component by component: the first one's range error comes first */
    c[0].omega = -2;
    expect_wave(&w, GW_EINVAL, "wave.components.omega");
    memcpy(c, keep, sizeof c);
    w.components = NULL;
    expect_wave(&w, GW_EINVAL, "wave.components");
    w.n = 0; /* no components: valid */
    expect_wave(&w, GW_OK, "");
    gw_assert_status(gw_wave_check_reason(NULL, &why), GW_EINVAL);
    assert_string_equal(why.field, "wave");
    assert_memory_equal(keep, c, sizeof keep);
}

static void expect_loss(const gw_sim_loss_params *l, gw_status st, const char *field)
{
    gw_reason why = {"x", "x"};
    gw_sim_loss_params copy = *l;
    gw_assert_status(gw_sim_loss_params_check(l), st);
    gw_assert_status(gw_sim_loss_params_check_reason(l, &why), st);
    expect_reason(&why, st, field);
    assert_memory_equal(&copy, l, sizeof copy);
    gw_assert_status(gw_sim_loss_params_check_reason(l, NULL), st);
}

static void test_loss_reason(void **state)
{
    (void)state;
    gw_sim_loss_params l, q;
    gw_reason why = {"x", "x"};
    gw_sim_loss_params_init(&l);
    l.generator_efficiency = 0.9f;
    l.bearing_viscous = 1e-3f;
    expect_loss(&l, GW_OK, "");
    q = l; q.generator_efficiency = 0;
    expect_loss(&q, GW_EINVAL, "loss.generator_efficiency");
    q = l; q.generator_efficiency = 1.5;
    expect_loss(&q, GW_EINVAL, "loss.generator_efficiency");
    q = l; q.motor_efficiency = NAN;
    expect_loss(&q, GW_ENONFINITE, "loss.motor_efficiency");
    q = l; q.motor_efficiency = -0.5;
    expect_loss(&q, GW_EINVAL, "loss.motor_efficiency");
    q = l; q.bearing_viscous = -1;
    expect_loss(&q, GW_EINVAL, "loss.bearing_viscous");
    q = l; q.bearing_coulomb = INFINITY;
    expect_loss(&q, GW_ENONFINITE, "loss.bearing_coulomb");
    q = l; q.bearing_coulomb = -1;
    expect_loss(&q, GW_EINVAL, "loss.bearing_coulomb");
    q = l; q.coulomb_smoothing = 0;
    expect_loss(&q, GW_EINVAL, "loss.coulomb_smoothing");
    q = l; q.struct_size = 1;
    expect_loss(&q, GW_EINVAL, "loss.struct_size");
    q = l; q.generator_efficiency = 2; q.coulomb_smoothing = NAN;
    expect_loss(&q, GW_ENONFINITE, "loss.coulomb_smoothing");
    gw_assert_status(gw_sim_loss_params_check_reason(NULL, &why), GW_EINVAL);
    assert_string_equal(why.field, "loss");
}

static void test_sim_params_reason(void **state)
{
    (void)state;
    gw_sim_params p, q, copy;
    gw_reason why = {"x", "x"};
    gw_sim_params_init(&p);
    gw_assert_ok(gw_sim_params_check_reason(&p, &why));
    expect_reason(&why, GW_OK, "");
    q = p; q.dt = 0;
    copy = q;
    gw_assert_status(gw_sim_params_check_reason(&q, &why), GW_EINVAL);
    expect_reason(&why, GW_EINVAL, "p.dt");
    assert_memory_equal(&copy, &q, sizeof copy);
    q = p; q.dt = NAN;
    gw_assert_status(gw_sim_params_check_reason(&q, &why), GW_ENONFINITE);
    expect_reason(&why, GW_ENONFINITE, "p.dt");
    q = p; q.pitch_rate0 = INFINITY; q.dt = -1;
    gw_assert_status(gw_sim_params_check_reason(&q, &why), GW_ENONFINITE);
    expect_reason(&why, GW_ENONFINITE, "p.pitch_rate0");
    q = p; q.precession0 = NAN;
    gw_assert_status(gw_sim_params_check_reason(&q, &why), GW_ENONFINITE);
    expect_reason(&why, GW_ENONFINITE, "p.precession0");
    q = p; q.struct_size = 2;
    gw_assert_status(gw_sim_params_check_reason(&q, &why), GW_EINVAL);
    expect_reason(&why, GW_EINVAL, "p.struct_size");
    gw_assert_status(gw_sim_params_check_reason(&q, NULL), GW_EINVAL);
    gw_assert_status(gw_sim_params_check_reason(NULL, &why), GW_EINVAL);
    assert_string_equal(why.field, "p");
}

/* gw_sim_check_reason gives the status gw_sim_create gives (and that of
 * gw_sim_workspace_size, which checks the same), with the field. */
static void expect_sim(const gw_sim_params *p, const gw_hull_params *h, const gw_gyro_params *g,
                       const gw_pto_params *pto, const gw_wave *w, gw_status st, const char *field)
{
    gw_reason why = {"x", "x"};
    gw_sim *s = (gw_sim *)(uintptr_t)0x10; /* must stay untouched on failure */
    size_t bytes = 7;
    gw_status cst = gw_sim_create(p, h, g, pto, w, &s);
    gw_assert_status(cst, st);
    if (cst == GW_OK) gw_sim_free(s);
    else assert_true(s == (gw_sim *)(uintptr_t)0x10);
    gw_assert_status(gw_sim_workspace_size(p, h, g, pto, w, &bytes), st);
    if (st != GW_OK) assert_int_equal(bytes, 7);
    gw_assert_status(gw_sim_check_reason(p, h, g, pto, w, &why), st);
    expect_reason(&why, st, field);
    gw_assert_status(gw_sim_check_reason(p, h, g, pto, w, NULL), st);
}

static void test_sim_check_reason(void **state)
{
    (void)state;
    gw_sim_params p, bp;
    gw_hull_params h, bh;
    gw_gyro_params g, bg;
    gw_pto_params pto, bpto;
    gw_wave_component c = gw_paper_component(), bc;
    gw_wave w = {1, &c}, bw;
    gw_sim_params_init(&p);
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    gw_pto_params_init(&pto);
    pto.damping = 40;
    expect_sim(&p, &h, &g, &pto, &w, GW_OK, "");
    expect_sim(&p, &h, NULL, NULL, NULL, GW_OK, ""); /* hull alone */
    bp = p; bp.dt = -0.01f;
    expect_sim(&bp, &h, &g, &pto, &w, GW_EINVAL, "p.dt");
    expect_sim(NULL, &h, &g, &pto, &w, GW_EINVAL, "p");
    bh = h; bh.radiation.c[2] = NAN;
    expect_sim(&p, &bh, &g, &pto, &w, GW_ENONFINITE, "hull.radiation.c");
    expect_sim(&p, NULL, &g, &pto, &w, GW_EINVAL, "hull");
    bg = g; bg.spin_inertia = -3;
    expect_sim(&p, &h, &bg, &pto, &w, GW_EINVAL, "gyro.spin_inertia");
    bpto = pto; bpto.damping = -1;
    expect_sim(&p, &h, &g, &bpto, &w, GW_EINVAL, "pto.damping");
    bc = c; bc.omega = -4.31f;
    bw.n = 1;
    bw.components = &bc;
    expect_sim(&p, &h, &g, &pto, &bw, GW_EINVAL, "wave.components.omega");
    /* (GW_ESIZE, "wave.n", needs more components than memory holds: every
     * component is checked before the size, so it cannot be reached
     * without reading out of bounds) */
    /* the order of gw_sim_create: p before hull before gyro before pto before wave */
    expect_sim(&bp, &bh, &bg, &bpto, &bw, GW_EINVAL, "p.dt");
    bw.n = 1;
    bc.omega = -1;
    expect_sim(&p, &bh, &bg, &bpto, &bw, GW_ENONFINITE, "hull.radiation.c");
    expect_sim(&p, &h, &bg, &bpto, &bw, GW_EINVAL, "gyro.spin_inertia");
    expect_sim(&p, &h, &g, &bpto, &bw, GW_EINVAL, "pto.damping");
    /* a PTO set is ignored without a gyro, but checked all the same */
    expect_sim(&p, &h, NULL, &bpto, NULL, GW_EINVAL, "pto.damping");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hull_reason),
        cmocka_unit_test(test_gyro_reason),
        cmocka_unit_test(test_wave_reason),
        cmocka_unit_test(test_loss_reason),
        cmocka_unit_test(test_sim_params_reason),
        cmocka_unit_test(test_sim_check_reason),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
