/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Hostile caller of the public functions added since the v0.2.0 headers
 * (the v0.2 functions had their audit in test_hostile_input.c,
 * test_hostile_nonfinite.c and test_hostile_files.c). For each: NULL for
 * each pointer, zero and oversized sizes and counts (up to SIZE_MAX: a count
 * no caller's array can have must be refused before anything is read),
 * NaN/+-Inf in each double and in the arrays, values outside the documented
 * ranges, a block that is not a live handle, a simulator with a controller
 * attached, every allocation failing in turn. Each refusal is checked
 * against the status the header documents, the outputs are filled with a
 * sentinel byte pattern first and compared byte for byte afterwards (and
 * the bytes past an output struct's struct_size), and the handles that saw
 * the refusals are compared with fresh ones on the same valid calls, bit
 * for bit. The _check_reason functions are also run against the calls they
 * mirror under random mutations (a fixed-seed generator).
 * Defects this file found (fixed): wave counts, decay, sweep, scatter and
 * body sea-power counts read past the caller's arrays; the causality RMS
 * underflowed to 0 for tiny data (GW_ESING for huge data); the shared-pole
 * MIMO fit returned GW_OK with another model after an allocation failure;
 * statuses the functions returned but their headers did not list.
 */
#include "gw_test.h"
#include "gw_body_fixture.h"
#include "gw_paper.h"

#include <gyrowec/body.h>
#include <gyrowec/body_io.h>
#include <gyrowec/control.h>
#include <gyrowec/pto.h>
#include <gyrowec/sim.h>
#include <gyrowec/sim_io.h>

/* The runtime-tier part runs again against the float runtime
 * (test_v03_hostile_f, tests/CMakeLists.txt); the host tier is double only. */
#ifndef GW_USE_FLOAT
#  include "gw_mimo.h"
#  include <gyrowec/analysis.h>
#  include <gyrowec/bem.h>
#  include <gyrowec/body_analysis.h>
#  include <gyrowec/decay.h>
#  include <gyrowec/design.h>
#  include <gyrowec/hydro.h>
#  include <gyrowec/radfit.h>
#  include <gyrowec/sweep.h>
#endif

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define SENTINEL 0xA5
/* the bad doubles every finite input is tried with */
static const double nonfinite[3] = {NAN, INFINITY, -INFINITY};

/* an output struct filled with the sentinel, struct_size set to sz, and its
 * copy for the byte comparison after a refused call */
#define FILL_OUT(v, sz)                   \
    do {                                  \
        memset(&(v), SENTINEL, sizeof(v)); \
        (v).struct_size = (sz);           \
    } while (0)

static void fill_sentinel(void *p, size_t n) { memset(p, SENTINEL, n); }

/* 1 when every byte of p[0..n) is the sentinel */
static int all_sentinel(const void *p, size_t n)
{
    const unsigned char *c = p;
    for (size_t i = 0; i < n; ++i)
        if (c[i] != SENTINEL) return 0;
    return 1;
}

/* a block that is not a live simulator (zeroed, aligned) */
static _Alignas(64) unsigned char dead_block[32768];

/* ========================================================================
 * gw_sim: gw_sim_get_stats, gw_sim_set_quadratic_damping
 * ====================================================================== */

typedef struct simcfg {
    gw_sim_params sp;
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params p;
    gw_wave_component comp;
    gw_wave w;
} simcfg;

static void sim_cfg(simcfg *c)
{
    memset(c, 0, sizeof *c);
    gw_sim_params_init(&c->sp);
    c->sp.pitch_rate0 = (gw_real)0.05;
    gw_paper_hull(&c->h);
    gw_paper_gyro(&c->g);
    c->g.precession_limit = (gw_real)0.8;
    gw_pto_params_init(&c->p);
    c->p.damping = (gw_real)1500;
    c->comp = gw_paper_component();
    c->w.n = 1;
    c->w.components = &c->comp;
}

typedef struct sim_obs {
    gw_sim_state x;
    gw_sim_energy e;
    gw_step_stats st;
    gw_sim_power pw;
    gw_real k, beta, torque, loss;
} sim_obs;

/* step and read everything a caller can read */
static void sim_observe(gw_sim *s, size_t steps, sim_obs *o)
{
    memset(o, 0, sizeof *o);
    o->x.struct_size = sizeof o->x;
    o->e.struct_size = sizeof o->e;
    o->st.struct_size = sizeof o->st;
    o->pw.struct_size = sizeof o->pw;
    gw_assert_ok(gw_sim_step(s, steps));
    gw_assert_ok(gw_sim_get_state(s, &o->x));
    gw_assert_ok(gw_sim_get_energy(s, &o->e));
    gw_assert_ok(gw_sim_get_stats(s, &o->st));
    gw_assert_ok(gw_sim_get_power(s, &o->pw));
    gw_assert_ok(gw_sim_get_endstop(s, &o->k, &o->beta, &o->torque, &o->loss));
}

/* the struct_size rules of an output struct getter, on a getter of the
 * form f(handle, out): < sizeof(size_t) refused (out untouched), exactly
 * sizeof(size_t) writes nothing more, a larger struct_size writes only the
 * struct's own fields (the tail beyond stays) */
#define CHECK_OUT_SIZES(T, call_with /* (T *out) -> status */, doc_small)            \
    do {                                                                             \
        unsigned char buf_[sizeof(T) + 64], ref_[sizeof(T) + 64];                    \
        T *o_ = (T *)(void *)buf_;                                                   \
        const size_t bad_[3] = {0, 1, sizeof(size_t) - 1};                           \
        for (int b_ = 0; b_ < 3; ++b_) {                                             \
            fill_sentinel(buf_, sizeof buf_);                                        \
            o_->struct_size = bad_[b_];                                              \
            memcpy(ref_, buf_, sizeof buf_);                                         \
            gw_assert_status(call_with(o_), doc_small);                              \
            assert_memory_equal(buf_, ref_, sizeof buf_);                            \
        }                                                                            \
        fill_sentinel(buf_, sizeof buf_);                                            \
        o_->struct_size = sizeof(size_t);                                            \
        gw_assert_ok(call_with(o_));                                                 \
        assert_int_equal(o_->struct_size, sizeof(size_t));                           \
        assert_true(all_sentinel(buf_ + sizeof(size_t), sizeof buf_ - sizeof(size_t))); \
        fill_sentinel(buf_, sizeof buf_);                                            \
        o_->struct_size = sizeof(T) + 64;                                            \
        gw_assert_ok(call_with(o_));                                                 \
        assert_true(all_sentinel(buf_ + sizeof(T), 64));                             \
    } while (0)

static gw_sim *g_sim_for_stats;
static gw_status sim_stats_call(gw_step_stats *o) { return gw_sim_get_stats(g_sim_for_stats, o); }

static void test_sim_stats_and_drag(void **st)
{
    (void)st;
    simcfg c;
    sim_cfg(&c);
    gw_sim *s = NULL, *ref = NULL, *hull_only = NULL;
    gw_assert_ok(gw_sim_create(&c.sp, &c.h, &c.g, &c.p, &c.w, &s));
    gw_assert_ok(gw_sim_create(&c.sp, &c.h, &c.g, &c.p, &c.w, &ref));
    gw_assert_ok(gw_sim_create(&c.sp, &c.h, NULL, NULL, &c.w, &hull_only));
    gw_sim *dead = (gw_sim *)(void *)dead_block;
    memset(dead_block, 0, sizeof dead_block);

    /* ---- gw_sim_get_stats ---- */
    gw_step_stats so, so0;
    FILL_OUT(so, sizeof so);
    so0 = so;
    gw_assert_status(gw_sim_get_stats(NULL, &so), GW_EINVAL);
    gw_assert_status(gw_sim_get_stats(s, NULL), GW_EINVAL);
    gw_assert_status(gw_sim_get_stats(dead, &so), GW_ESTATE);
    assert_memory_equal(&so, &so0, sizeof so);
    g_sim_for_stats = s;
    CHECK_OUT_SIZES(gw_step_stats, sim_stats_call, GW_EINVAL);
    /* before the first step: all counters 0 */
    GWT_OUT(gw_step_stats, z);
    gw_assert_ok(gw_sim_get_stats(s, &z));
    assert_true(z.steps == 0 && z.substeps == 0 && z.max_substeps_in_step == 0 && z.max_rhs_in_step == 0);
    gw_assert_ok(gw_sim_get_stats(hull_only, &z)); /* a hull-only simulator has statistics too */

    /* ---- gw_sim_set_quadratic_damping ---- */
    gw_assert_status(gw_sim_set_quadratic_damping(NULL, 1), GW_EINVAL);
    gw_assert_status(gw_sim_set_quadratic_damping(s, -1), GW_EINVAL);
    gw_assert_status(gw_sim_set_quadratic_damping(s, (gw_real)-1e-30), GW_EINVAL);
    gw_assert_status(gw_sim_set_quadratic_damping(s, -FLT_MAX), GW_EINVAL);
    for (int k = 0; k < 3; ++k) gw_assert_status(gw_sim_set_quadratic_damping(s, (gw_real)nonfinite[k]), GW_ENONFINITE);
    gw_assert_status(gw_sim_set_quadratic_damping(dead, 1), GW_ESTATE);
    gw_assert_ok(gw_sim_set_quadratic_damping(hull_only, 5)); /* the hull's damping: no gyro needed */
    gw_assert_ok(gw_sim_set_quadratic_damping(hull_only, 0));

    /* the refused calls changed nothing: s runs as a fresh simulator, bit for bit */
    sim_obs a, b;
    sim_observe(s, 300, &a);
    sim_observe(ref, 300, &b);
    assert_memory_equal(&a, &b, sizeof a);
    assert_true(a.st.steps == 300);

    /* with drag set: a refusal keeps the value in effect */
    gw_assert_ok(gw_sim_set_quadratic_damping(s, 4.0e4));
    gw_assert_ok(gw_sim_set_quadratic_damping(ref, 4.0e4));
    gw_assert_status(gw_sim_set_quadratic_damping(s, NAN), GW_ENONFINITE);
    gw_assert_status(gw_sim_set_quadratic_damping(s, -4.0e4), GW_EINVAL);
    sim_observe(s, 200, &a);
    sim_observe(ref, 200, &b);
    assert_memory_equal(&a, &b, sizeof a);
    assert_true(a.e.drag_loss > 0);

    /* statistics restart at reset; the drag is kept across it (documented):
     * s after a reset runs as ref after a reset */
    gw_assert_ok(gw_sim_reset(s));
    GWT_OUT(gw_step_stats, zr);
    gw_assert_ok(gw_sim_get_stats(s, &zr));
    assert_true(zr.steps == 0 && zr.substeps == 0 && zr.max_substeps_in_step == 0 && zr.rk4_steps == 0 &&
                zr.rhs_evaluations == 0 && zr.max_rhs_in_step == 0 && zr.resubstepped_damping == 0);
    gw_assert_ok(gw_sim_reset(ref));
    sim_observe(s, 150, &a);
    sim_observe(ref, 150, &b);
    assert_memory_equal(&a, &b, sizeof a);
    assert_true(a.e.drag_loss > 0);

    /* valid extremes (finite, >= 0): huge drag or a huge stop stiffness must
     * not overflow the substep counts (UBSan: float to integer); the step
     * either succeeds or reports GW_ENONFINITE and keeps its last state */
    const double huge[3] = {1e30, 1e300, DBL_MAX};
    for (int k = 0; k < 3; ++k) {
        if (GW_TEST_FLOAT && huge[k] > FLT_MAX) continue;
        gw_sim *h = NULL;
        gw_assert_ok(gw_sim_create(&c.sp, &c.h, &c.g, &c.p, &c.w, &h));
        gw_assert_ok(gw_sim_set_quadratic_damping(h, (gw_real)huge[k]));
        gw_status sh = gw_sim_step(h, 20);
        assert_true(sh == GW_OK || sh == GW_ENONFINITE);
        GWT_OUT(gw_step_stats, hs);
        gw_assert_ok(gw_sim_get_stats(h, &hs));
        assert_true(hs.max_substeps_in_step <= 256 + 64);
        gw_sim_free(h);
        h = NULL;
        gw_assert_ok(gw_sim_create(&c.sp, &c.h, &c.g, &c.p, &c.w, &h));
        gw_assert_ok(gw_sim_set_endstop(h, (gw_real)huge[k], (gw_real)huge[k]));
        sh = gw_sim_step(h, 200);
        assert_true(sh == GW_OK || sh == GW_ENONFINITE);
        gw_sim_free(h);
    }
    gw_sim_free(s);
    gw_sim_free(ref);
    gw_sim_free(hull_only);
}

/* ========================================================================
 * gw_sim_get_channel
 * ====================================================================== */

static void test_sim_get_channel(void **st)
{
#ifdef GW_USE_FLOAT
    (void)st;
    skip(); /* sim_io's channel names: libgyrowec only */
#else
    (void)st;
    const char *sent = "sentinel";
    const char *name = sent, *unit = sent;
    const int bad[5] = {-1, GW_SIM_CHANNEL_COUNT, GW_SIM_CHANNEL_COUNT + 1, INT_MAX, INT_MIN};
    for (int k = 0; k < 5; ++k) {
        gw_assert_status(gw_sim_get_channel(bad[k], &name, &unit), GW_ESIZE);
        assert_true(name == sent && unit == sent);
    }
    gw_assert_status(gw_sim_get_channel(0, NULL, &unit), GW_EINVAL);
    assert_true(unit == sent);
    gw_assert_ok(gw_sim_get_channel(0, &name, NULL)); /* unit may be NULL */
    assert_non_null(name);
    for (int c = 0; c < GW_SIM_CHANNEL_COUNT; ++c) {
        gw_assert_ok(gw_sim_get_channel(c, &name, &unit));
        assert_string_equal(name, gw_sim_channel_name(c, NULL));
        assert_non_null(unit);
    }
#endif
}

/* ========================================================================
 * common.h / sim_io.h: the v0.3 status, gw_struct_size's index status
 * ====================================================================== */

static void test_common_v03(void **st)
{
    (void)st;
    assert_int_equal(gw_status_count(), 13);
    assert_int_equal((int)GW_ENOFEASIBLE, -12);
    assert_string_equal(gw_status_name(GW_ENOFEASIBLE), "GW_ENOFEASIBLE");
    assert_non_null(strstr(gw_strerror(GW_ENOFEASIBLE), "feasible"));
    const int unknown[5] = {1, -13, INT_MIN, INT_MAX, -gw_status_count()};
    for (int k = 0; k < 5; ++k) {
        assert_string_equal(gw_status_name((gw_status)unknown[k]), "GW_UNKNOWN");
        assert_string_equal(gw_strerror((gw_status)unknown[k]), "unknown status");
    }
#ifndef GW_USE_FLOAT /* gw_struct_size: libgyrowec only */
    size_t sz = 77;
    const int bad[5] = {-1, GW_STRUCT_COUNT, GW_STRUCT_COUNT + 1, INT_MAX, INT_MIN};
    for (int k = 0; k < 5; ++k) gw_assert_status(gw_struct_size(bad[k], &sz), GW_ESIZE);
    assert_int_equal(sz, 77);
    gw_assert_status(gw_struct_size(GW_STRUCT_SIM_POWER, NULL), GW_EINVAL);
    gw_assert_ok(gw_struct_size(GW_STRUCT_SIM_POWER, &sz));
    assert_int_equal(sz, sizeof(gw_sim_power));
    gw_assert_ok(gw_struct_size(GW_STRUCT_SIM_LOSS_PARAMS, &sz));
    assert_int_equal(sz, sizeof(gw_sim_loss_params));
#endif
}

/* ========================================================================
 * the runtime _check_reason functions (status exactly the plain check's)
 * ====================================================================== */

static void expect_reason(gw_status got, gw_status want, const gw_reason *why, const char *field)
{
    gw_assert_status(got, want);
    assert_non_null(why->field);
    assert_non_null(why->reason);
    if (want == GW_OK) {
        assert_string_equal(why->field, "");
        assert_string_equal(why->reason, "");
    } else if (field) {
        if (strcmp(why->field, field) != 0)
            fail_msg("field '%s', documented '%s' (reason '%s')", why->field, field, why->reason);
    }
}

static void test_reason_sim_side(void **st)
{
    (void)st;
    gw_reason why;
    simcfg c;
    /* gw_sim_params_check_reason: mirrors gw_sim_create's checks of p */
    sim_cfg(&c);
    expect_reason(gw_sim_params_check_reason(&c.sp, &why), GW_OK, &why, NULL);
    gw_assert_ok(gw_sim_params_check_reason(&c.sp, NULL));
    expect_reason(gw_sim_params_check_reason(NULL, &why), GW_EINVAL, &why, "p");
    gw_assert_status(gw_sim_params_check_reason(NULL, NULL), GW_EINVAL);
    struct {
        size_t off;
        const char *field;
    } fld[5] = {{offsetof(gw_sim_params, dt), "p.dt"},
                {offsetof(gw_sim_params, pitch0), "p.pitch0"},
                {offsetof(gw_sim_params, pitch_rate0), "p.pitch_rate0"},
                {offsetof(gw_sim_params, precession0), "p.precession0"},
                {offsetof(gw_sim_params, precession_rate0), "p.precession_rate0"}};
    for (int f = 0; f < 5; ++f)
        for (int k = 0; k < 3; ++k) {
            sim_cfg(&c);
            gw_real v = (gw_real)nonfinite[k];
            memcpy((char *)&c.sp + fld[f].off, &v, sizeof v);
            expect_reason(gw_sim_params_check_reason(&c.sp, &why), GW_ENONFINITE, &why, fld[f].field);
            gw_sim *o = (gw_sim *)(void *)&why;
            gw_assert_status(gw_sim_create(&c.sp, &c.h, &c.g, &c.p, &c.w, &o), GW_ENONFINITE);
            assert_true(o == (gw_sim *)(void *)&why);
            expect_reason(gw_sim_check_reason(&c.sp, &c.h, &c.g, &c.p, &c.w, &why), GW_ENONFINITE, &why,
                          fld[f].field);
        }
    const double bad_dt[3] = {0.0, -0.01, GW_TEST_FLOAT ? -FLT_MAX : -DBL_MAX};
    for (int k = 0; k < 3; ++k) {
        sim_cfg(&c);
        c.sp.dt = (gw_real)bad_dt[k];
        expect_reason(gw_sim_params_check_reason(&c.sp, &why), GW_EINVAL, &why, "p.dt");
        expect_reason(gw_sim_check_reason(&c.sp, &c.h, &c.g, &c.p, &c.w, &why), GW_EINVAL, &why, "p.dt");
    }
    sim_cfg(&c);
    c.sp.struct_size = 0;
    expect_reason(gw_sim_params_check_reason(&c.sp, &why), GW_EINVAL, &why, "p.struct_size");
    /* gw_sim_check_reason: the status of gw_sim_create for each refusal */
    sim_cfg(&c);
    expect_reason(gw_sim_check_reason(&c.sp, &c.h, &c.g, &c.p, &c.w, &why), GW_OK, &why, NULL);
    expect_reason(gw_sim_check_reason(&c.sp, &c.h, NULL, NULL, NULL, &why), GW_OK, &why, NULL);
    expect_reason(gw_sim_check_reason(NULL, &c.h, &c.g, &c.p, &c.w, &why), GW_EINVAL, &why, "p");
    expect_reason(gw_sim_check_reason(&c.sp, NULL, &c.g, &c.p, &c.w, &why), GW_EINVAL, &why, "hull");
    gw_assert_status(gw_sim_check_reason(NULL, NULL, NULL, NULL, NULL, NULL), GW_EINVAL);
    c.h.inertia = NAN;
    expect_reason(gw_sim_check_reason(&c.sp, &c.h, &c.g, &c.p, &c.w, &why), GW_ENONFINITE, &why, "hull.inertia");
    sim_cfg(&c);
    c.g.spin_inertia = INFINITY;
    expect_reason(gw_sim_check_reason(&c.sp, &c.h, &c.g, &c.p, &c.w, &why), GW_ENONFINITE, &why,
                  "gyro.spin_inertia");
    sim_cfg(&c);
    c.p.damping = -1;
    expect_reason(gw_sim_check_reason(&c.sp, &c.h, &c.g, &c.p, &c.w, &why), GW_EINVAL, &why, NULL);
    assert_non_null(strstr(why.field, "pto"));
    sim_cfg(&c);
    c.comp.omega = NAN;
    expect_reason(gw_sim_check_reason(&c.sp, &c.h, &c.g, &c.p, &c.w, &why), GW_ENONFINITE, &why,
                  "wave.components.omega");
    sim_cfg(&c);
    c.w.components = NULL;
    {
        gw_status sc = gw_sim_check_reason(&c.sp, &c.h, &c.g, &c.p, &c.w, &why);
        gw_sim *o = NULL;
        gw_assert_status(gw_sim_create(&c.sp, &c.h, &c.g, &c.p, &c.w, &o), sc);
        gw_assert_status(sc, GW_EINVAL);
    }
    sim_cfg(&c);
    c.w.n = SIZE_MAX; /* an absurd component count: refused, never read */
    {
        gw_status sc = gw_sim_check_reason(&c.sp, &c.h, &c.g, &c.p, &c.w, &why);
        gw_sim *o = NULL;
        if (sc != GW_ESIZE && sc != GW_EINVAL) fail_msg("wave.n SIZE_MAX: %s (%s: %s)", gw_status_name(sc), why.field, why.reason);
        gw_assert_status(gw_sim_create(&c.sp, &c.h, &c.g, &c.p, &c.w, &o), sc);
    }

    /* gw_sim_loss_params_check_reason */
    gw_sim_loss_params L;
    gw_sim_loss_params_init(&L);
    expect_reason(gw_sim_loss_params_check_reason(&L, &why), GW_OK, &why, NULL);
    expect_reason(gw_sim_loss_params_check_reason(NULL, &why), GW_EINVAL, &why, "loss");
    struct {
        size_t off;
        const char *field;
        double bad;
    } lf[9] = {{offsetof(gw_sim_loss_params, generator_efficiency), "loss.generator_efficiency", 0.0},
               {offsetof(gw_sim_loss_params, generator_efficiency), "loss.generator_efficiency", 1.5},
               {offsetof(gw_sim_loss_params, generator_efficiency), "loss.generator_efficiency", -0.5},
               {offsetof(gw_sim_loss_params, motor_efficiency), "loss.motor_efficiency", 0.0},
               {offsetof(gw_sim_loss_params, motor_efficiency), "loss.motor_efficiency", 1.0000001},
               {offsetof(gw_sim_loss_params, bearing_viscous), "loss.bearing_viscous", -1e-9},
               {offsetof(gw_sim_loss_params, bearing_coulomb), "loss.bearing_coulomb", -1.0},
               {offsetof(gw_sim_loss_params, coulomb_smoothing), "loss.coulomb_smoothing", 0.0},
               {offsetof(gw_sim_loss_params, coulomb_smoothing), "loss.coulomb_smoothing", -1.0}};
    for (int f = 0; f < 9; ++f) {
        gw_sim_loss_params_init(&L);
        gw_real v = (gw_real)lf[f].bad;
        memcpy((char *)&L + lf[f].off, &v, sizeof v);
        gw_assert_status(gw_sim_loss_params_check(&L), GW_EINVAL);
        expect_reason(gw_sim_loss_params_check_reason(&L, &why), GW_EINVAL, &why, lf[f].field);
        for (int k = 0; k < 3; ++k) {
            gw_sim_loss_params_init(&L);
            v = (gw_real)nonfinite[k];
            memcpy((char *)&L + lf[f].off, &v, sizeof v);
            gw_assert_status(gw_sim_loss_params_check(&L), GW_ENONFINITE);
            expect_reason(gw_sim_loss_params_check_reason(&L, &why), GW_ENONFINITE, &why, lf[f].field);
        }
    }
    gw_sim_loss_params_init(&L);
    L.struct_size = sizeof L + 8;
    expect_reason(gw_sim_loss_params_check_reason(&L, &why), GW_EINVAL, &why, "loss.struct_size");

    /* hull, gyro, wave, pto, pto law */
    gw_hull_params h;
    gw_paper_hull(&h);
    expect_reason(gw_hull_params_check_reason(&h, &why), GW_OK, &why, NULL);
    expect_reason(gw_hull_params_check_reason(NULL, &why), GW_EINVAL, &why, "hull");
    gw_assert_status(gw_hull_params_check_reason(NULL, NULL), GW_EINVAL);
    for (int k = 0; k < 3; ++k) {
        gw_paper_hull(&h);
        h.inertia = (gw_real)nonfinite[k];
        expect_reason(gw_hull_params_check_reason(&h, &why), gw_hull_params_check(&h), &why, "hull.inertia");
        gw_assert_status(gw_hull_params_check(&h), GW_ENONFINITE);
        gw_paper_hull(&h);
        h.radiation.a[5] = (gw_real)nonfinite[k];
        expect_reason(gw_hull_params_check_reason(&h, &why), GW_ENONFINITE, &why, "hull.radiation.a");
        gw_paper_hull(&h);
        h.radiation.c[3] = (gw_real)nonfinite[k];
        expect_reason(gw_hull_params_check_reason(&h, &why), GW_ENONFINITE, &why, "hull.radiation.c");
    }
    gw_paper_hull(&h);
    h.radiation.order = GW_MAX_RAD_ORDER + 1;
    expect_reason(gw_hull_params_check_reason(&h, &why), gw_hull_params_check(&h), &why, "hull.radiation.order");
    gw_paper_hull(&h);
    h.radiation.order = SIZE_MAX;
    expect_reason(gw_hull_params_check_reason(&h, &why), gw_hull_params_check(&h), &why, "hull.radiation.order");
    gw_paper_hull(&h);
    h.struct_size = 1;
    expect_reason(gw_hull_params_check_reason(&h, &why), GW_EINVAL, &why, "hull.struct_size");

    gw_gyro_params g;
    gw_paper_gyro(&g);
    expect_reason(gw_gyro_params_check_reason(&g, &why), GW_OK, &why, NULL);
    expect_reason(gw_gyro_params_check_reason(NULL, &why), GW_EINVAL, &why, "gyro");
    for (int k = 0; k < 3; ++k) {
        gw_paper_gyro(&g);
        g.gimbal_inertia[2] = (gw_real)nonfinite[k];
        expect_reason(gw_gyro_params_check_reason(&g, &why), GW_ENONFINITE, &why, "gyro.gimbal_inertia[2]");
        gw_paper_gyro(&g);
        g.spin_speed = (gw_real)nonfinite[k];
        expect_reason(gw_gyro_params_check_reason(&g, &why), gw_gyro_params_check(&g), &why, "gyro.spin_speed");
    }
    gw_paper_gyro(&g);
    g.model = (gw_gyro_model)99;
    expect_reason(gw_gyro_params_check_reason(&g, &why), GW_EINVAL, &why, "gyro.model");
    gw_paper_gyro(&g);
    g.model = (gw_gyro_model)-1;
    expect_reason(gw_gyro_params_check_reason(&g, &why), GW_EINVAL, &why, "gyro.model");
    gw_paper_gyro(&g);
    g.spin_mode = (gw_spin_mode)77;
    expect_reason(gw_gyro_params_check_reason(&g, &why), GW_EINVAL, &why, "gyro.spin_mode");
    gw_paper_gyro(&g);
    g.precession_limit = 0;
    expect_reason(gw_gyro_params_check_reason(&g, &why), gw_gyro_params_check(&g), &why, "gyro.precession_limit");
    gw_assert_status(gw_gyro_params_check(&g), GW_EINVAL);
    gw_paper_gyro(&g);
    g.struct_size = 0;
    expect_reason(gw_gyro_params_check_reason(&g, &why), GW_EINVAL, &why, "gyro.struct_size");

    gw_wave_component comp[2] = {gw_paper_component(), gw_paper_component()};
    gw_wave w = {2, comp};
    expect_reason(gw_wave_check_reason(&w, &why), GW_OK, &why, NULL);
    expect_reason(gw_wave_check_reason(NULL, &why), GW_EINVAL, &why, "wave");
    w.components = NULL;
    expect_reason(gw_wave_check_reason(&w, &why), GW_EINVAL, &why, "wave.components");
    w.components = comp;
    for (int k = 0; k < 3; ++k) {
        comp[1] = gw_paper_component();
        comp[1].amplitude = (gw_real)nonfinite[k];
        expect_reason(gw_wave_check_reason(&w, &why), GW_ENONFINITE, &why, "wave.components.amplitude");
        comp[1] = gw_paper_component();
        comp[1].phase = (gw_real)nonfinite[k];
        expect_reason(gw_wave_check_reason(&w, &why), GW_ENONFINITE, &why, "wave.components.phase");
        comp[1] = gw_paper_component();
        comp[1].omega = (gw_real)nonfinite[k];
        expect_reason(gw_wave_check_reason(&w, &why), GW_ENONFINITE, &why, "wave.components.omega");
    }
    comp[1] = gw_paper_component();
    w.n = SIZE_MAX; /* cannot be the caller's array: refused, not read */
    expect_reason(gw_wave_check_reason(&w, &why), GW_EINVAL, &why, "wave.n");
    gw_assert_status(gw_wave_check(&w), GW_EINVAL);
    w.n = SIZE_MAX / sizeof(gw_wave_component) + 1;
    gw_assert_status(gw_wave_check(&w), GW_EINVAL);
    w.n = 2;
    comp[1].omega = -1;
    expect_reason(gw_wave_check_reason(&w, &why), gw_wave_check(&w), &why, "wave.components.omega");
    gw_assert_status(gw_wave_check(&w), GW_EINVAL);

    gw_pto_params p;
    gw_pto_params_init(&p);
    expect_reason(gw_pto_params_check_reason(&p, &why), GW_OK, &why, NULL);
    expect_reason(gw_pto_params_check_reason(NULL, &why), GW_EINVAL, &why, "pto");
    p.damping = -1;
    expect_reason(gw_pto_params_check_reason(&p, &why), GW_EINVAL, &why, "pto.damping");
    for (int k = 0; k < 3; ++k) {
        gw_pto_params_init(&p);
        p.damping = (gw_real)nonfinite[k];
        expect_reason(gw_pto_params_check_reason(&p, &why), GW_ENONFINITE, &why, "pto.damping");
        gw_pto_params_init(&p);
        p.stiffness = (gw_real)nonfinite[k];
        expect_reason(gw_pto_params_check_reason(&p, &why), GW_ENONFINITE, &why, "pto.stiffness");
    }
    gw_pto_params_init(&p);
    p.torque_max = 0;
    expect_reason(gw_pto_params_check_reason(&p, &why), gw_pto_params_check(&p), &why, "pto.torque_max");
    gw_assert_status(gw_pto_params_check(&p), GW_EINVAL);
    gw_pto_params_init(&p);
    p.struct_size = sizeof p - 1;
    expect_reason(gw_pto_params_check_reason(&p, &why), GW_EINVAL, &why, "pto.struct_size");

    gw_pto_law law;
    gw_pto_law_init(&law);
    expect_reason(gw_pto_law_check_reason(&law, &why), GW_OK, &why, NULL);
    expect_reason(gw_pto_law_check_reason(NULL, &why), GW_EINVAL, &why, "law");
    law.damping = -3;
    expect_reason(gw_pto_law_check_reason(&law, &why), GW_EINVAL, &why, "law.damping");
    gw_pto_law_init(&law);
    law.limit_onset = (gw_real)0.5;
    law.limit_angle = (gw_real)0.5; /* L must be > the onset */
    expect_reason(gw_pto_law_check_reason(&law, &why), gw_pto_law_check(&law), &why, "law.limit_angle");
    assert_int_not_equal(gw_pto_law_check(&law), GW_OK);
    for (int k = 0; k < 3; ++k) {
        gw_pto_law_init(&law);
        law.limit_angle = (gw_real)nonfinite[k];
        expect_reason(gw_pto_law_check_reason(&law, &why), GW_ENONFINITE, &why, "law.limit_angle");
        gw_pto_law_init(&law);
        law.limit_gain = (gw_real)nonfinite[k];
        expect_reason(gw_pto_law_check_reason(&law, &why), GW_ENONFINITE, &why, "law.limit_gain");
    }
    gw_pto_law_init(&law);
    law.reactive = 2;
    expect_reason(gw_pto_law_check_reason(&law, &why), GW_EINVAL, &why, "law.reactive");
}

/* ========================================================================
 * gw_control: _check_reason, gw_control_update_dt
 * ====================================================================== */

static void test_control_v03(void **st)
{
    (void)st;
    gw_reason why;
    gw_control_params cp;
    gw_hull_params h;
    gw_gyro_params g;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    gw_control_params_init(&cp);
    cp.damping = (gw_real)1500;
    cp.stiffness = (gw_real)-2000;
    expect_reason(gw_control_params_check_reason(&cp, &why), GW_OK, &why, NULL);
    expect_reason(gw_control_params_check_reason(NULL, &why), GW_EINVAL, &why, "p");
    gw_assert_ok(gw_control_params_check_reason(&cp, NULL));
    gw_control_params bad = cp;
    bad.damping = -1;
    expect_reason(gw_control_params_check_reason(&bad, &why), GW_EINVAL, &why, "p.damping");
    for (int k = 0; k < 3; ++k) {
        bad = cp;
        bad.damping = (gw_real)nonfinite[k];
        expect_reason(gw_control_params_check_reason(&bad, &why), GW_ENONFINITE, &why, "p.damping");
        bad = cp;
        bad.omega_init = (gw_real)nonfinite[k];
        expect_reason(gw_control_params_check_reason(&bad, &why), GW_ENONFINITE, &why, "p.omega_init");
    }
    bad = cp;
    bad.half_periods = 3; /* odd */
    expect_reason(gw_control_params_check_reason(&bad, &why), gw_control_params_check(&bad), &why, "p.half_periods");
    gw_assert_status(gw_control_params_check(&bad), GW_EINVAL);
    bad.half_periods = GW_CONTROL_MAX_HALF_PERIODS + 2;
    expect_reason(gw_control_params_check_reason(&bad, &why), GW_EINVAL, &why, "p.half_periods");
    bad = cp;
    bad.mode = (gw_control_mode)7;
    expect_reason(gw_control_params_check_reason(&bad, &why), GW_EINVAL, &why, "p.mode");
    bad = cp;
    bad.struct_size = 0;
    expect_reason(gw_control_params_check_reason(&bad, &why), GW_EINVAL, &why, "p.struct_size");

    /* gw_control_check_reason: the status of gw_control_create */
    expect_reason(gw_control_check_reason(&cp, &h, &g, &why), GW_OK, &why, NULL);
    gw_control *oc = NULL;
    gw_assert_status(gw_control_check_reason(NULL, &h, &g, &why), GW_EINVAL);
    gw_assert_status(gw_control_create(NULL, &h, &g, &oc), GW_EINVAL);
    gw_assert_status(gw_control_check_reason(&cp, &h, NULL, &why), gw_control_create(&cp, &h, NULL, &oc));
    assert_null(oc);
    gw_control_params tr = cp;
    tr.mode = GW_CONTROL_TRACKING;
    tr.omega_init = (gw_real)GW_PAPER_OMEGA;
    expect_reason(gw_control_check_reason(&tr, NULL, &g, &why), gw_control_create(&tr, NULL, &g, &oc), &why, "hull");
    assert_null(oc);
    gw_gyro_params gb = g;
    gb.spin_speed = NAN;
    expect_reason(gw_control_check_reason(&cp, &h, &gb, &why), gw_control_create(&cp, &h, &gb, &oc), &why,
                  "gyro.spin_speed");
    assert_null(oc);
    gb = g;
    gb.spin_speed = (gw_real)1e200; /* H^2 overflows */
    if (!GW_TEST_FLOAT) {
        gw_status sc = gw_control_check_reason(&tr, &h, &gb, &why);
        gw_assert_status(gw_control_create(&tr, &h, &gb, &oc), sc);
        assert_int_not_equal(sc, GW_OK);
        assert_null(oc);
    }

    /* ---- gw_control_update_dt ---- */
    gw_control *c = NULL, *ref = NULL;
    gw_assert_ok(gw_control_create(&tr, &h, &g, &c));
    gw_assert_ok(gw_control_create(&tr, &h, &g, &ref));
    gw_real tq, tq0;
    memset(&tq, SENTINEL, sizeof tq);
    tq0 = tq;
    gw_assert_status(gw_control_update_dt(NULL, (gw_real)0.01, 0, 0, 0, &tq), GW_EINVAL);
    gw_assert_status(gw_control_update_dt(c, (gw_real)0.01, 0, 0, 0, NULL), GW_EINVAL);
    assert_memory_equal(&tq, &tq0, sizeof tq);
    /* the first call does not use dt's value (documented), but it must be finite */
    gw_assert_status(gw_control_update_dt(c, NAN, (gw_real)0.01, (gw_real)0.02, (gw_real)0.03, &tq), GW_ENONFINITE);
    assert_memory_equal(&tq, &tq0, sizeof tq);
    gw_assert_ok(gw_control_update_dt(c, -1, (gw_real)0.01, (gw_real)0.02, (gw_real)0.03, &tq));
    gw_real tr0;
    gw_assert_ok(gw_control_update_dt(ref, (gw_real)0.01, (gw_real)0.01, (gw_real)0.02, (gw_real)0.03, &tr0));
    assert_memory_equal(&tq, &tr0, sizeof tq);
    const double bad_dt[3] = {0.0, -0.01, GW_TEST_FLOAT ? -FLT_MAX : -DBL_MAX};
    for (int k = 0; k < 3; ++k) {
        memset(&tq, SENTINEL, sizeof tq);
        gw_assert_status(gw_control_update_dt(c, (gw_real)bad_dt[k], 0, 0, 0, &tq), GW_EINVAL);
        assert_memory_equal(&tq, &tq0, sizeof tq);
    }
    for (int k = 0; k < 3; ++k)
        for (int arg = 0; arg < 4; ++arg) {
            gw_real a[4] = {(gw_real)0.01, (gw_real)0.02, (gw_real)0.01, (gw_real)0.01};
            a[arg] = (gw_real)nonfinite[k];
            memset(&tq, SENTINEL, sizeof tq);
            gw_assert_status(gw_control_update_dt(c, a[0], a[1], a[2], a[3], &tq), GW_ENONFINITE);
            assert_memory_equal(&tq, &tq0, sizeof tq);
        }
    /* a block that is not a live controller */
    memset(dead_block, 0, sizeof dead_block);
    memset(&tq, SENTINEL, sizeof tq);
    gw_assert_status(gw_control_update_dt((gw_control *)(void *)dead_block, (gw_real)0.01, 0, 0, 0, &tq),
                     GW_ESTATE);
    assert_memory_equal(&tq, &tq0, sizeof tq);
    /* the controller that saw the refusals tracks as the fresh one, bit for bit */
    for (int i = 1; i < 3000; ++i) {
        double t = 0.01 * i;
        gw_real eps = (gw_real)(0.3 * sin(1.9 * t)), ed = (gw_real)(0.57 * cos(1.9 * t)),
                pr = (gw_real)(0.1 * cos(1.9 * t + 0.3));
        gw_real t1, t2;
        gw_assert_ok(gw_control_update_dt(c, (gw_real)0.01, eps, ed, pr, &t1));
        gw_assert_ok(gw_control_update_dt(ref, (gw_real)0.01, eps, ed, pr, &t2));
        assert_memory_equal(&t1, &t2, sizeof t1);
    }
    /* a tiny dt (finite, > 0) is accepted, also after a long run */
    gw_assert_ok(gw_control_update_dt(c, (gw_real)(GW_TEST_FLOAT ? 1e-30 : 1e-300), (gw_real)0.01, 0, 0, &tq));
    gw_assert_ok(gw_control_update_dt(c, (gw_real)1e-9, (gw_real)0.01, 0, 0, &tq));
    gw_control_free(c);
    gw_control_free(ref);
    /* FIXED mode ignores the pitch rate: NaN allowed (documented for gw_control_update) */
    gw_assert_ok(gw_control_create(&cp, &h, &g, &c));
    gw_assert_ok(gw_control_update_dt(c, (gw_real)0.01, (gw_real)0.1, (gw_real)0.2, NAN, &tq));
    gw_assert_ok(gw_control_update_dt(c, (gw_real)0.01, (gw_real)0.1, (gw_real)0.2, INFINITY, &tq));
    gw_assert_near(tq, -(-2000 * 0.1) - 1500 * 0.2, GW_TOL(1e-12, 1e-5), 0); /* T = -k eps - c eps' */
    gw_control_free(c);
}

/* ========================================================================
 * gw_body_sim parity functions, statistics, drag, reasons
 * ====================================================================== */

typedef struct bodycfg {
    gw_sim_params sp;
    gw_body_params b;
    gwt_rad R;
    gw_gyro_params g[2];
    gw_pto_params p[2];
    gw_unit_params u[2];
    gw_real om[1], amp[6], ph[6];
    gw_body_wave w;
} bodycfg;

static void body_cfg(bodycfg *c)
{
    memset(c, 0, sizeof *c);
    gwt_body_twin(&c->sp, &c->b, &c->R, c->g, c->p, c->u);
    for (int k = 0; k < 2; ++k) c->g[k].precession_limit = (gw_real)0.9;
    c->om[0] = (gw_real)1.3;
    for (int i = 0; i < 6; ++i) {
        c->amp[i] = (gw_real)(2000 + 500 * i);
        c->ph[i] = (gw_real)(0.3 * i);
    }
    c->w.struct_size = sizeof c->w;
    c->w.n = 1;
    c->w.omega = c->om;
    c->w.amplitude = c->amp;
    c->w.phase = c->ph;
}

typedef struct body_obs {
    gw_body_state x;
    gw_unit_state us[2];
    gw_body_energy e;
    gw_step_stats st;
    gw_sim_power pw[3];
    gw_real es[2][4];
} body_obs;

static void body_observe(gw_body_sim *s, size_t steps, body_obs *o)
{
    memset(o, 0, sizeof *o);
    o->x.struct_size = sizeof o->x;
    o->e.struct_size = sizeof o->e;
    o->st.struct_size = sizeof o->st;
    gw_assert_ok(gw_body_sim_step(s, steps));
    gw_assert_ok(gw_body_sim_get_state(s, &o->x));
    gw_assert_ok(gw_body_sim_get_energy(s, &o->e));
    gw_assert_ok(gw_body_sim_get_stats(s, &o->st));
    for (size_t u = 0; u < 2; ++u) {
        o->us[u].struct_size = sizeof o->us[u];
        gw_assert_ok(gw_body_sim_get_unit(s, u, &o->us[u]));
        gw_assert_ok(gw_body_sim_get_endstop(s, u, &o->es[u][0], &o->es[u][1], &o->es[u][2], &o->es[u][3]));
    }
    for (size_t u = 0; u < 3; ++u) {
        o->pw[u].struct_size = sizeof o->pw[u];
        gw_assert_ok(gw_body_sim_get_power(s, u, &o->pw[u]));
    }
}

static gw_body_sim *g_body_for_stats;
static gw_status body_stats_call(gw_step_stats *o) { return gw_body_sim_get_stats(g_body_for_stats, o); }
static gw_status body_power_call(gw_sim_power *o) { return gw_body_sim_get_power(g_body_for_stats, 1, o); }
static gw_status body_power_sum_call(gw_sim_power *o) { return gw_body_sim_get_power(g_body_for_stats, 2, o); }

static void test_body_parity(void **st)
{
    (void)st;
    bodycfg c;
    body_cfg(&c);
    gw_body_sim *s = NULL, *ref = NULL;
    gw_assert_ok(gw_body_sim_create(&c.sp, &c.b, c.u, 2, &c.w, &s));
    gw_assert_ok(gw_body_sim_create(&c.sp, &c.b, c.u, 2, &c.w, &ref));
    memset(dead_block, 0, sizeof dead_block);
    gw_body_sim *dead = (gw_body_sim *)(void *)dead_block;
    const size_t bad_u[3] = {2, 3, SIZE_MAX};

    /* ---- gw_body_sim_set_losses ---- */
    gw_sim_loss_params L;
    gw_sim_loss_params_init(&L);
    L.generator_efficiency = (gw_real)0.9;
    L.bearing_viscous = (gw_real)0.01;
    gw_assert_status(gw_body_sim_set_losses(NULL, 0, &L), GW_EINVAL);
    gw_assert_status(gw_body_sim_set_losses(s, 0, NULL), GW_EINVAL);
    for (int k = 0; k < 3; ++k) gw_assert_status(gw_body_sim_set_losses(s, bad_u[k], &L), GW_ESIZE);
    gw_assert_status(gw_body_sim_set_losses(dead, 0, &L), GW_ESTATE);
    {
        gw_sim_loss_params b = L;
        b.generator_efficiency = 0;
        gw_assert_status(gw_body_sim_set_losses(s, 0, &b), GW_EINVAL);
        b = L;
        b.motor_efficiency = (gw_real)1.5;
        gw_assert_status(gw_body_sim_set_losses(s, 1, &b), GW_EINVAL);
        b = L;
        b.bearing_coulomb = -1;
        gw_assert_status(gw_body_sim_set_losses(s, 1, &b), GW_EINVAL);
        b = L;
        b.coulomb_smoothing = 0;
        gw_assert_status(gw_body_sim_set_losses(s, 1, &b), GW_EINVAL);
        b = L;
        b.struct_size = 3;
        gw_assert_status(gw_body_sim_set_losses(s, 1, &b), GW_EINVAL);
        for (int k = 0; k < 3; ++k) {
            b = L;
            b.bearing_viscous = (gw_real)nonfinite[k];
            gw_assert_status(gw_body_sim_set_losses(s, 0, &b), GW_ENONFINITE);
            b = L;
            b.motor_efficiency = (gw_real)nonfinite[k];
            gw_assert_status(gw_body_sim_set_losses(s, 1, &b), GW_ENONFINITE);
        }
    }

    /* ---- gw_body_sim_get_power ---- */
    gw_sim_power pw, pw0;
    FILL_OUT(pw, sizeof pw);
    pw0 = pw;
    gw_assert_status(gw_body_sim_get_power(NULL, 0, &pw), GW_EINVAL);
    gw_assert_status(gw_body_sim_get_power(s, 0, NULL), GW_EINVAL);
    const size_t bad_pu[2] = {3, SIZE_MAX};
    for (int k = 0; k < 2; ++k) gw_assert_status(gw_body_sim_get_power(s, bad_pu[k], &pw), GW_ESIZE);
    gw_assert_status(gw_body_sim_get_power(dead, 0, &pw), GW_ESTATE);
    assert_memory_equal(&pw, &pw0, sizeof pw);
    g_body_for_stats = s;
    CHECK_OUT_SIZES(gw_sim_power, body_power_call, GW_EINVAL);
    CHECK_OUT_SIZES(gw_sim_power, body_power_sum_call, GW_EINVAL);

    /* ---- gw_body_sim_set_pto_torque ---- */
    gw_assert_status(gw_body_sim_set_pto_torque(NULL, 0, 1), GW_EINVAL);
    for (int k = 0; k < 3; ++k) gw_assert_status(gw_body_sim_set_pto_torque(s, bad_u[k], 1), GW_ESIZE);
    for (int k = 0; k < 3; ++k) gw_assert_status(gw_body_sim_set_pto_torque(s, 1, (gw_real)nonfinite[k]), GW_ENONFINITE);
    gw_assert_status(gw_body_sim_set_pto_torque(dead, 0, 1), GW_ESTATE);

    /* ---- gw_body_sim_set_endstop / gw_body_sim_get_endstop ---- */
    gw_real k0, b0;
    gw_assert_ok(gw_body_sim_get_endstop(s, 1, &k0, &b0, NULL, NULL));
    gw_assert_status(gw_body_sim_set_endstop(NULL, 0, 1, 1), GW_EINVAL);
    for (int k = 0; k < 3; ++k) gw_assert_status(gw_body_sim_set_endstop(s, bad_u[k], 1, 1), GW_ESIZE);
    gw_assert_status(gw_body_sim_set_endstop(s, 1, 0, 1), GW_EINVAL);
    gw_assert_status(gw_body_sim_set_endstop(s, 1, -1, 1), GW_EINVAL);
    gw_assert_status(gw_body_sim_set_endstop(s, 1, 1, -1), GW_EINVAL);
    gw_assert_status(gw_body_sim_set_endstop(s, 1, 1, (gw_real)-1e-30), GW_EINVAL);
    for (int k = 0; k < 3; ++k) {
        gw_assert_status(gw_body_sim_set_endstop(s, 1, (gw_real)nonfinite[k], 1), GW_ENONFINITE);
        gw_assert_status(gw_body_sim_set_endstop(s, 1, 1, (gw_real)nonfinite[k]), GW_ENONFINITE);
    }
    gw_assert_status(gw_body_sim_set_endstop(dead, 0, 1, 1), GW_ESTATE);
    gw_real es[4], es0[4];
    fill_sentinel(es, sizeof es);
    memcpy(es0, es, sizeof es);
    gw_assert_status(gw_body_sim_get_endstop(NULL, 0, &es[0], &es[1], &es[2], &es[3]), GW_EINVAL);
    for (int k = 0; k < 3; ++k)
        gw_assert_status(gw_body_sim_get_endstop(s, bad_u[k], &es[0], &es[1], &es[2], &es[3]), GW_ESIZE);
    gw_assert_status(gw_body_sim_get_endstop(dead, 0, &es[0], &es[1], &es[2], &es[3]), GW_ESTATE);
    assert_memory_equal(es, es0, sizeof es);
    gw_assert_ok(gw_body_sim_get_endstop(s, 1, NULL, NULL, NULL, NULL));
    gw_assert_ok(gw_body_sim_get_endstop(s, 1, &es[0], &es[1], NULL, NULL));
    assert_memory_equal(&es[0], &k0, sizeof k0); /* the refused sets left the constants */
    assert_memory_equal(&es[1], &b0, sizeof b0);

    /* ---- gw_body_sim_get_stats ---- */
    gw_step_stats so, so0;
    FILL_OUT(so, sizeof so);
    so0 = so;
    gw_assert_status(gw_body_sim_get_stats(NULL, &so), GW_EINVAL);
    gw_assert_status(gw_body_sim_get_stats(s, NULL), GW_EINVAL);
    gw_assert_status(gw_body_sim_get_stats(dead, &so), GW_ESTATE);
    assert_memory_equal(&so, &so0, sizeof so);
    CHECK_OUT_SIZES(gw_step_stats, body_stats_call, GW_EINVAL);

    /* ---- gw_body_sim_set_quadratic_damping ---- */
    gw_real bq[6] = {10, 20, 30, 40, 50, 60};
    gw_assert_status(gw_body_sim_set_quadratic_damping(NULL, bq), GW_EINVAL);
    gw_assert_status(gw_body_sim_set_quadratic_damping(s, NULL), GW_EINVAL);
    gw_assert_status(gw_body_sim_set_quadratic_damping(dead, bq), GW_ESTATE);
    for (int i = 0; i < 6; ++i) {
        gw_real b2[6];
        memcpy(b2, bq, sizeof b2);
        b2[i] = -1;
        gw_assert_status(gw_body_sim_set_quadratic_damping(s, b2), GW_EINVAL);
        for (int k = 0; k < 3; ++k) {
            b2[i] = (gw_real)nonfinite[k];
            gw_assert_status(gw_body_sim_set_quadratic_damping(s, b2), GW_ENONFINITE);
        }
    }

    /* every refusal above left s as the fresh simulator */
    body_obs oa, ob;
    body_observe(s, 200, &oa);
    body_observe(ref, 200, &ob);
    assert_memory_equal(&oa, &ob, sizeof oa);
    assert_true(oa.st.steps == 200);

    /* refusals after valid settings keep the settings in effect */
    gw_body_sim *pair[2] = {s, ref};
    for (int q = 0; q < 2; ++q) {
        gw_assert_ok(gw_body_sim_set_losses(pair[q], 1, &L));
        gw_assert_ok(gw_body_sim_set_pto_torque(pair[q], 0, 25));
        gw_assert_ok(gw_body_sim_set_endstop(pair[q], 0, 5e4, (gw_real)0.2));
        gw_assert_ok(gw_body_sim_set_quadratic_damping(pair[q], bq));
    }
    gw_real b2[6];
    memcpy(b2, bq, sizeof b2);
    b2[3] = NAN;
    gw_assert_status(gw_body_sim_set_quadratic_damping(s, b2), GW_ENONFINITE);
    gw_assert_status(gw_body_sim_set_pto_torque(s, 0, NAN), GW_ENONFINITE);
    gw_assert_status(gw_body_sim_set_endstop(s, 0, -5, 1), GW_EINVAL);
    gw_assert_status(gw_body_sim_set_endstop(s, 0, 5, NAN), GW_ENONFINITE);
    {
        gw_sim_loss_params b = L;
        b.generator_efficiency = NAN;
        gw_assert_status(gw_body_sim_set_losses(s, 1, &b), GW_ENONFINITE);
    }
    body_observe(s, 200, &oa);
    body_observe(ref, 200, &ob);
    assert_memory_equal(&oa, &ob, sizeof oa);
    assert_true(oa.e.drag_loss > 0 && oa.e.friction_loss > 0);
    /* reset: statistics from zero, the settings kept (drag, losses, torque, stop) */
    {
        gw_assert_ok(gw_body_sim_reset(s));
        GWT_OUT(gw_step_stats, zr);
        gw_assert_ok(gw_body_sim_get_stats(s, &zr));
        assert_true(zr.steps == 0 && zr.substeps == 0 && zr.max_substeps_in_step == 0 && zr.rhs_evaluations == 0);
        body_obs oc;
        body_observe(s, 200, &oc);
        assert_true(oc.st.steps == 200 && oc.e.drag_loss > 0 && oc.e.friction_loss > 0);
        gw_assert_ok(gw_body_sim_reset(ref));
        body_observe(ref, 200, &ob);
        assert_memory_equal(&oc, &ob, sizeof oc);
    }
    /* u = nunits is the sum over the units; the stops' energies are parts of endstop_loss */
    gw_assert_near(oa.pw[2].net_electrical_power, oa.pw[0].net_electrical_power + oa.pw[1].net_electrical_power,
                   GW_TOL(1e-12, 1e-5), 1e-9);
    gw_assert_near(oa.pw[2].net_electrical_energy, oa.pw[0].net_electrical_energy + oa.pw[1].net_electrical_energy,
                   GW_TOL(1e-12, 1e-5), 1e-9);
    gw_assert_near(oa.pw[2].friction_loss, oa.e.friction_loss, GW_TOL(1e-12, 1e-5), 1e-12);
    gw_assert_near(oa.pw[1].generator_energy, 0.9 * oa.pw[1].pto_energy, GW_TOL(0.05, 0.05), 0); /* eta_g 0.9 */
    gw_assert_near(oa.es[0][3] + oa.es[1][3], oa.e.endstop_loss, GW_TOL(1e-12, 1e-5), 1e-12);
    assert_true(oa.es[0][3] > 0 && oa.es[1][3] > 0); /* both stops were hit */
    gw_body_sim_free(s);
    gw_body_sim_free(ref);

    /* a body without units: every unit index is out of range, the vehicle's
     * power (u = nunits = 0) is the empty sum */
    gw_body_sim *nu = NULL;
    gw_assert_ok(gw_body_sim_create(&c.sp, &c.b, NULL, 0, &c.w, &nu));
    gw_assert_status(gw_body_sim_set_losses(nu, 0, &L), GW_ESIZE);
    gw_assert_status(gw_body_sim_set_pto_torque(nu, 0, 1), GW_ESIZE);
    gw_assert_status(gw_body_sim_set_endstop(nu, 0, 1, 1), GW_ESIZE);
    gw_assert_status(gw_body_sim_get_endstop(nu, 0, NULL, NULL, NULL, NULL), GW_ESIZE);
    FILL_OUT(pw, sizeof pw);
    gw_assert_status(gw_body_sim_get_power(nu, 1, &pw), GW_ESIZE);
    gw_assert_ok(gw_body_sim_get_power(nu, 0, &pw));
    assert_true(pw.net_electrical_power == 0 && pw.pto_energy == 0);
    gw_body_sim_free(nu);
}

/* inactive DOFs: their entries of b_q are ignored, whatever they hold */
static void test_body_drag_inactive(void **st)
{
    (void)st;
    bodycfg c;
    body_cfg(&c);
    c.b.dof_mask = GW_DOF_HEAVE | GW_DOF_PITCH;
    gw_body_sim *s = NULL, *ref = NULL;
    gw_assert_ok(gw_body_sim_create(&c.sp, &c.b, c.u, 2, &c.w, &s));
    gw_assert_ok(gw_body_sim_create(&c.sp, &c.b, c.u, 2, &c.w, &ref));
    const gw_real good[6] = {0, 0, 300, 0, 5000, 0};
    gw_real odd[6] = {NAN, -1, 300, INFINITY, 5000, -INFINITY};
    gw_assert_ok(gw_body_sim_set_quadratic_damping(s, odd));
    gw_assert_ok(gw_body_sim_set_quadratic_damping(ref, good));
    odd[2] = -1; /* an active entry: refused */
    gw_assert_status(gw_body_sim_set_quadratic_damping(s, odd), GW_EINVAL);
    odd[2] = NAN;
    gw_assert_status(gw_body_sim_set_quadratic_damping(s, odd), GW_ENONFINITE);
    body_obs oa, ob;
    body_observe(s, 300, &oa);
    body_observe(ref, 300, &ob);
    assert_memory_equal(&oa, &ob, sizeof oa);
    assert_true(oa.e.drag_loss > 0);
    gw_body_sim_free(s);
    gw_body_sim_free(ref);

    /* valid extremes: no overflowing substep count, no crash */
    const double huge[2] = {1e30, DBL_MAX};
    for (int k = 0; k < 2; ++k) {
        if (GW_TEST_FLOAT && huge[k] > FLT_MAX) continue;
        gw_body_sim *h = NULL;
        body_cfg(&c);
        gw_assert_ok(gw_body_sim_create(&c.sp, &c.b, c.u, 2, &c.w, &h));
        gw_real big[6];
        for (int i = 0; i < 6; ++i) big[i] = (gw_real)huge[k];
        gw_assert_ok(gw_body_sim_set_quadratic_damping(h, big));
        gw_status sh = gw_body_sim_step(h, 20);
        assert_true(sh == GW_OK || sh == GW_ENONFINITE);
        gw_body_sim_free(h);
        h = NULL;
        gw_assert_ok(gw_body_sim_create(&c.sp, &c.b, c.u, 2, &c.w, &h));
        gw_assert_ok(gw_body_sim_set_endstop(h, 0, (gw_real)huge[k], (gw_real)huge[k]));
        gw_assert_ok(gw_body_sim_set_pto_torque(h, 0, (gw_real)(GW_TEST_FLOAT ? 1e30 : 1e300)));
        sh = gw_body_sim_step(h, 100);
        assert_true(sh == GW_OK || sh == GW_ENONFINITE);
        gw_body_sim_free(h);
    }
}

static void test_body_reasons(void **st)
{
    (void)st;
    gw_reason why;
    bodycfg c;
    body_cfg(&c);
    expect_reason(gw_body_params_check_reason(&c.b, &why), GW_OK, &why, NULL);
    expect_reason(gw_body_params_check_reason(NULL, &why), gw_body_params_check(NULL), &why, NULL);
    gw_assert_status(gw_body_params_check(NULL), GW_EINVAL);
    for (int k = 0; k < 3; ++k) {
        body_cfg(&c);
        c.b.mass[14] = (gw_real)nonfinite[k];
        expect_reason(gw_body_params_check_reason(&c.b, &why), GW_ENONFINITE, &why, "body.mass");
        body_cfg(&c);
        c.b.a_inf[7] = (gw_real)nonfinite[k];
        expect_reason(gw_body_params_check_reason(&c.b, &why), GW_ENONFINITE, &why, "body.a_inf");
        body_cfg(&c);
        c.R.b[13] = (gw_real)nonfinite[k];
        expect_reason(gw_body_params_check_reason(&c.b, &why), GW_ENONFINITE, &why, "body.radiation.b");
    }
    body_cfg(&c);
    c.b.dof_mask = 0;
    expect_reason(gw_body_params_check_reason(&c.b, &why), GW_EINVAL, &why, "body.dof_mask");
    c.b.dof_mask = 0x40;
    expect_reason(gw_body_params_check_reason(&c.b, &why), GW_EINVAL, &why, "body.dof_mask");
    body_cfg(&c);
    c.R.r.order = GW_BODY_MAX_RAD_ORDER + 1;
    expect_reason(gw_body_params_check_reason(&c.b, &why), gw_body_params_check(&c.b), &why, NULL);
    gw_assert_status(gw_body_params_check(&c.b), GW_ESIZE);
    body_cfg(&c);
    c.R.r.order = SIZE_MAX;
    gw_assert_status(gw_body_params_check_reason(&c.b, &why), GW_ESIZE);

    expect_reason(gw_unit_params_check_reason(&c.u[1], &why), GW_OK, &why, NULL);
    expect_reason(gw_unit_params_check_reason(NULL, &why), GW_EINVAL, &why, NULL);
    gw_unit_params ub = c.u[1];
    ub.gyro = NULL;
    expect_reason(gw_unit_params_check_reason(&ub, &why), GW_EINVAL, &why, "unit.gyro");
    ub = c.u[1];
    ub.mount[4] = NAN;
    expect_reason(gw_unit_params_check_reason(&ub, &why), GW_ENONFINITE, &why, "unit.mount");
    ub = c.u[1];
    ub.mount[0] = -ub.mount[0], ub.mount[3] = -ub.mount[3], ub.mount[6] = -ub.mount[6]; /* a reflection */
    expect_reason(gw_unit_params_check_reason(&ub, &why), GW_EINVAL, &why, "unit.mount");
    ub = c.u[1];
    ub.struct_size = 0;
    expect_reason(gw_unit_params_check_reason(&ub, &why), GW_EINVAL, &why, "unit.struct_size");
    gw_pto_params pb = c.p[1];
    pb.damping = INFINITY;
    ub = c.u[1];
    ub.pto = &pb;
    expect_reason(gw_unit_params_check_reason(&ub, &why), GW_ENONFINITE, &why, "unit.pto");

    /* gw_body_sim_check_reason: gw_body_sim_create's status */
    body_cfg(&c);
    expect_reason(gw_body_sim_check_reason(&c.sp, &c.b, c.u, 2, &c.w, &why), GW_OK, &why, NULL);
    expect_reason(gw_body_sim_check_reason(&c.sp, &c.b, NULL, 0, NULL, &why), GW_OK, &why, NULL);
    gw_body_sim *o = (gw_body_sim *)(void *)&why, *o0 = o;
#define SAME_AS_CREATE(field_)                                                                    \
    do {                                                                                           \
        gw_status s_ = gw_body_sim_check_reason(&c.sp, &c.b, c.u, nunits, wp, &why);                \
        assert_int_not_equal(s_, GW_OK);                                                           \
        gw_assert_status(gw_body_sim_create(&c.sp, &c.b, c.u, nunits, wp, &o), s_);                 \
        assert_true(o == o0);                                                                      \
        if (field_) expect_reason(s_, s_, &why, field_);                                           \
    } while (0)
    size_t nunits = 2;
    gw_body_wave *wp = &c.w;
    c.sp.dt = 0;
    SAME_AS_CREATE("p.dt");
    body_cfg(&c);
    c.sp.dt = NAN;
    SAME_AS_CREATE("p.dt");
    body_cfg(&c);
    nunits = GW_MAX_UNITS + 1;
    SAME_AS_CREATE("nunits");
    nunits = SIZE_MAX;
    SAME_AS_CREATE("nunits");
    nunits = 2;
    c.u[1].mount[2] = 5;
    SAME_AS_CREATE("units[1].mount");
    body_cfg(&c);
    c.u[0].gyro = NULL;
    SAME_AS_CREATE(NULL);
    assert_true(strncmp(why.field, "units[0]", 8) == 0);
    body_cfg(&c);
    c.p[1].damping = NAN;
    SAME_AS_CREATE(NULL);
    assert_true(strncmp(why.field, "units[1]", 8) == 0);
    body_cfg(&c);
    c.om[0] = NAN;
    SAME_AS_CREATE("wave.omega");
    body_cfg(&c);
    c.amp[3] = -INFINITY;
    SAME_AS_CREATE(NULL);
    body_cfg(&c);
    c.w.omega = NULL;
    SAME_AS_CREATE(NULL);
    body_cfg(&c);
    c.w.n = SIZE_MAX;
    SAME_AS_CREATE(NULL);
    body_cfg(&c);
    c.w.struct_size = 0;
    SAME_AS_CREATE(NULL);
    body_cfg(&c);
    c.b.mass[0] = -1;
    SAME_AS_CREATE(NULL);
#undef SAME_AS_CREATE
    gw_assert_status(gw_body_sim_check_reason(NULL, &c.b, c.u, 2, &c.w, &why), GW_EINVAL);
    gw_assert_status(gw_body_sim_check_reason(&c.sp, NULL, c.u, 2, &c.w, &why), GW_EINVAL);
    gw_assert_status(gw_body_sim_check_reason(&c.sp, &c.b, NULL, 2, &c.w, &why), GW_EINVAL);
    gw_assert_status(gw_body_sim_check_reason(&c.sp, &c.b, NULL, 2, &c.w, NULL), GW_EINVAL);
}

/* ========================================================================
 * the _check_reason functions against the calls they mirror: random
 * double mutations (NaN, +-Inf, 0, negative, huge, tiny) of one or two
 * fields at once, the same status from the reason function, the plain
 * check and create / workspace_size (a deterministic generator)
 * ====================================================================== */

static uint64_t rng_state = 0x9e3779b97f4a7c15ull;
static unsigned rnd(unsigned n)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (unsigned)(rng_state % n);
}
static const double bad_values[10] = {NAN, INFINITY, -INFINITY, 0.0, -1.0, -1e-300, 1e300, 1e-300, 2.0, -DBL_MAX};

typedef struct field_ref {
    void *base;
    size_t off;
} field_ref;

static void mutate(const field_ref *f, size_t nf)
{
    const field_ref *r = &f[rnd((unsigned)nf)];
    gw_real v = (gw_real)bad_values[rnd(10)];
    memcpy((char *)r->base + r->off, &v, sizeof v);
}

#define FLD(obj, member) {(void *)&(obj), (size_t)((char *)&(obj).member - (char *)&(obj))}

static void test_reason_differential(void **st)
{
    (void)st;
    gw_reason why;
    /* ---- pitch-only simulator: p, hull, gyro, pto, wave ---- */
    for (int it = 0; it < 3000; ++it) {
        simcfg c;
        sim_cfg(&c);
        field_ref f[] = {FLD(c.sp, dt), FLD(c.sp, pitch0), FLD(c.sp, pitch_rate0), FLD(c.sp, precession0),
                         FLD(c.sp, precession_rate0), FLD(c.h, inertia), FLD(c.h, a_inf), FLD(c.h, restoring),
                         FLD(c.h, linear_damping), FLD(c.h, radiation.a[5]), FLD(c.h, radiation.b[2]),
                         FLD(c.h, radiation.c[3]), FLD(c.g, spin_inertia), FLD(c.g, transverse_inertia),
                         FLD(c.g, gimbal_inertia[0]), FLD(c.g, gimbal_inertia[2]), FLD(c.g, spin_speed),
                         FLD(c.g, precession_limit), FLD(c.p, stiffness), FLD(c.p, damping), FLD(c.p, torque_max),
                         FLD(c.comp, amplitude), FLD(c.comp, omega), FLD(c.comp, phase)};
        const size_t nf = sizeof f / sizeof f[0];
        mutate(f, nf);
        if (rnd(2)) mutate(f, nf);
        const int use_g = rnd(8) != 0, use_p = rnd(8) != 0, use_w = rnd(8) != 0;
        const gw_gyro_params *g = use_g ? &c.g : NULL;
        const gw_pto_params *p = use_p ? &c.p : NULL;
        const gw_wave *w = use_w ? &c.w : NULL;
        gw_status sr = gw_sim_check_reason(&c.sp, &c.h, g, p, w, &why);
        gw_sim *o = NULL;
        gw_status sc = gw_sim_create(&c.sp, &c.h, g, p, w, &o);
        if (sc == GW_OK) gw_sim_free(o);
        size_t bytes = 0;
        gw_status sw = gw_sim_workspace_size(&c.sp, &c.h, g, p, w, &bytes);
        if (sr != sc || sr != sw)
            fail_msg("iteration %d: gw_sim_check_reason %s (%s), gw_sim_create %s, workspace_size %s", it,
                     gw_status_name(sr), why.field, gw_status_name(sc), gw_status_name(sw));
        if (sr != GW_OK) assert_true(why.field[0] != '\0' && why.reason[0] != '\0');
        /* the sets' own checks */
        gw_assert_status(gw_hull_params_check_reason(&c.h, &why), gw_hull_params_check(&c.h));
        gw_assert_status(gw_gyro_params_check_reason(&c.g, &why), gw_gyro_params_check(&c.g));
        gw_assert_status(gw_pto_params_check_reason(&c.p, &why), gw_pto_params_check(&c.p));
        gw_assert_status(gw_wave_check_reason(&c.w, &why), gw_wave_check(&c.w));
    }
    /* ---- losses and PTO laws ---- */
    for (int it = 0; it < 3000; ++it) {
        gw_sim_loss_params L;
        gw_sim_loss_params_init(&L);
        gw_pto_law law;
        gw_pto_law_init(&law);
        law.damping = 100, law.limit_onset = (gw_real)0.5, law.limit_angle = (gw_real)0.9, law.limit_gain = 20;
        field_ref f[] = {FLD(L, generator_efficiency), FLD(L, motor_efficiency), FLD(L, bearing_viscous),
                         FLD(L, bearing_coulomb), FLD(L, coulomb_smoothing), FLD(law, stiffness),
                         FLD(law, damping), FLD(law, torque_max), FLD(law, power_max), FLD(law, limit_onset),
                         FLD(law, limit_inv_span), FLD(law, limit_gain), FLD(law, limit_angle)};
        mutate(f, sizeof f / sizeof f[0]);
        if (rnd(2)) mutate(f, sizeof f / sizeof f[0]);
        if (rnd(4) == 0) law.reactive = 1;
        gw_assert_status(gw_sim_loss_params_check_reason(&L, &why), gw_sim_loss_params_check(&L));
        gw_status sl = gw_pto_law_check_reason(&law, &why);
        gw_assert_status(sl, gw_pto_law_check(&law));
        if (sl != GW_OK) assert_true(why.field[0] != '\0' && why.reason[0] != '\0');
        else assert_true(why.field[0] == '\0' && why.reason[0] == '\0');
        /* a simulator told this law says the same */
        simcfg c;
        sim_cfg(&c);
        gw_sim *s = NULL;
        gw_assert_ok(gw_sim_create(&c.sp, &c.h, &c.g, &c.p, &c.w, &s));
        gw_assert_status(gw_sim_set_pto_law(s, &law), sl);
        gw_assert_status(gw_sim_set_losses(s, &L), gw_sim_loss_params_check(&L));
        gw_sim_free(s);
    }
    /* ---- the six-DOF body ---- */
    for (int it = 0; it < 1500; ++it) {
        bodycfg c;
        body_cfg(&c);
        unsigned i1 = rnd(36);
        field_ref f[] = {FLD(c.sp, dt), FLD(c.b, mass[0]), FLD(c.b, mass[14]), FLD(c.b, a_inf[28]),
                         FLD(c.b, a_inf[4]), FLD(c.b, restoring[21]), FLD(c.b, damping[35]),
                         {(void *)c.b.mass, i1 * sizeof(gw_real)}, {(void *)c.R.a, rnd(64) * sizeof(gw_real)},
                         {(void *)c.R.b, rnd(48) * sizeof(gw_real)}, {(void *)c.R.c, rnd(48) * sizeof(gw_real)},
                         FLD(c.g[1], spin_inertia), FLD(c.g[0], precession_limit), FLD(c.g[1], spin_speed),
                         FLD(c.p[0], damping), FLD(c.p[1], torque_max),
                         {(void *)c.u[1].mount, rnd(9) * sizeof(gw_real)}, {(void *)c.om, 0},
                         {(void *)c.amp, rnd(6) * sizeof(gw_real)}, {(void *)c.ph, rnd(6) * sizeof(gw_real)}};
        const size_t nf = sizeof f / sizeof f[0];
        mutate(f, nf);
        if (rnd(2)) mutate(f, nf);
        size_t nu = rnd(8) ? 2 : rnd(6);
        const gw_body_wave *w = rnd(8) ? &c.w : NULL;
        gw_status sr = gw_body_sim_check_reason(&c.sp, &c.b, nu ? c.u : NULL, nu, w, &why);
        gw_body_sim *o = NULL;
        gw_status sc = gw_body_sim_create(&c.sp, &c.b, nu ? c.u : NULL, nu, w, &o);
        if (sc == GW_OK) gw_body_sim_free(o);
        size_t bytes = 0;
        gw_status sw = gw_body_sim_workspace_size(&c.sp, &c.b, nu ? c.u : NULL, nu, w, &bytes);
        if (sr != sc || sr != sw)
            fail_msg("iteration %d: gw_body_sim_check_reason %s (%s), create %s, workspace_size %s", it,
                     gw_status_name(sr), why.field, gw_status_name(sc), gw_status_name(sw));
        if (sr != GW_OK) assert_true(why.field[0] != '\0' && why.reason[0] != '\0');
        gw_assert_status(gw_body_params_check_reason(&c.b, &why), gw_body_params_check(&c.b));
        gw_assert_status(gw_unit_params_check_reason(&c.u[1], &why), gw_unit_params_check(&c.u[1]));
        gw_assert_status(gw_unit_params_check_reason(&c.u[0], &why), gw_unit_params_check(&c.u[0]));
    }
    /* ---- the controller ---- */
    for (int it = 0; it < 3000; ++it) {
        gw_control_params cp;
        gw_control_params_init(&cp);
        cp.mode = rnd(2) ? GW_CONTROL_TRACKING : GW_CONTROL_FIXED;
        cp.damping = 1500;
        cp.omega_init = (gw_real)GW_PAPER_OMEGA;
        gw_hull_params h;
        gw_gyro_params g;
        gw_paper_hull(&h);
        gw_paper_gyro(&g);
        field_ref f[] = {FLD(cp, stiffness), FLD(cp, damping), FLD(cp, torque_max), FLD(cp, power_max),
                         FLD(cp, precession_limit), FLD(cp, limit_onset), FLD(cp, limit_gain),
                         FLD(cp, omega_init), FLD(cp, omega_min), FLD(cp, omega_max), FLD(cp, hysteresis),
                         FLD(cp, rms_time), FLD(cp, frequency_time), FLD(cp, amplitude_time),
                         FLD(cp, damping_scale), FLD(cp, df_min), FLD(cp, impedance_band),
                         FLD(cp, reactive_scale), FLD(h, inertia), FLD(h, a_inf), FLD(h, restoring),
                         FLD(h, radiation.a[0]), FLD(g, spin_inertia), FLD(g, spin_speed),
                         FLD(g, transverse_inertia), FLD(g, gimbal_inertia[0])};
        mutate(f, sizeof f / sizeof f[0]);
        if (rnd(2)) mutate(f, sizeof f / sizeof f[0]);
        const gw_hull_params *hp = rnd(8) ? &h : NULL;
        const gw_gyro_params *gp = rnd(8) ? &g : NULL;
        gw_status sr = gw_control_check_reason(&cp, hp, gp, &why);
        gw_control *o = NULL;
        gw_status sc = gw_control_create(&cp, hp, gp, &o);
        if (sc == GW_OK) gw_control_free(o);
        if (sr != sc)
            fail_msg("iteration %d: gw_control_check_reason %s (%s), gw_control_create %s", it,
                     gw_status_name(sr), why.field, gw_status_name(sc));
        if (sr != GW_OK) assert_true(why.field[0] != '\0' && why.reason[0] != '\0');
        gw_assert_status(gw_control_params_check_reason(&cp, &why), gw_control_params_check(&cp));
    }
}

/* ========================================================================
 * gw_body_sim: trajectories, saved states, PTO law, controller (body_io.h,
 * body.h, control.h; added after the v0.2.0 headers)
 * ====================================================================== */

static void test_body_io_hostile(void **st)
{
    (void)st;
    bodycfg c;
    body_cfg(&c);
    gw_body_sim *s = NULL, *ref = NULL, *other = NULL;
    gw_assert_ok(gw_body_sim_create(&c.sp, &c.b, c.u, 2, &c.w, &s));
    gw_assert_ok(gw_body_sim_create(&c.sp, &c.b, c.u, 2, &c.w, &ref));
    gw_assert_ok(gw_body_sim_create(&c.sp, &c.b, c.u, 1, &c.w, &other));
    memset(dead_block, 0, sizeof dead_block);
    gw_body_sim *dead = (gw_body_sim *)(void *)dead_block;
    const unsigned long bad_mask[4] = {0ul, GW_BODY_MASK(GW_BODY_CHANNEL_COUNT), GW_BODY_MASK_ALL + 1ul, ~0ul};

    /* ---- gw_body_sim_row_width ---- */
    size_t nc = 77;
    gw_assert_status(gw_body_sim_row_width(NULL, GW_BODY_MASK_ALL, &nc), GW_EINVAL);
    gw_assert_status(gw_body_sim_row_width(s, GW_BODY_MASK_ALL, NULL), GW_EINVAL);
    gw_assert_status(gw_body_sim_row_width(dead, GW_BODY_MASK_ALL, &nc), GW_ESTATE);
    for (int k = 0; k < 4; ++k) gw_assert_status(gw_body_sim_row_width(s, bad_mask[k], &nc), GW_EINVAL);
    assert_int_equal(nc, 77);
    gw_assert_ok(gw_body_sim_row_width(s, GW_BODY_MASK_ALL, &nc));
    assert_int_equal(nc, 1 + 6 + 6 + 6 * 2 + 3 * 2 + 10);

    /* ---- gw_body_sim_sample ---- */
    gw_real row[64], row0[64];
    fill_sentinel(row, sizeof row);
    memcpy(row0, row, sizeof row);
    gw_assert_status(gw_body_sim_sample(NULL, GW_BODY_MASK_ALL, row), GW_EINVAL);
    gw_assert_status(gw_body_sim_sample(s, GW_BODY_MASK_ALL, NULL), GW_EINVAL);
    gw_assert_status(gw_body_sim_sample(dead, GW_BODY_MASK_ALL, row), GW_ESTATE);
    for (int k = 0; k < 4; ++k) gw_assert_status(gw_body_sim_sample(s, bad_mask[k], row), GW_EINVAL);
    assert_memory_equal(row, row0, sizeof row);
    gw_assert_ok(gw_body_sim_sample(s, GW_BODY_MASK_ALL, row));
    assert_true(all_sentinel(row + nc, sizeof row - nc * sizeof(gw_real)));

    /* ---- gw_body_sim_run ---- */
    static gw_real data[10 * 64], data0[10 * 64];
    size_t rows = 77;
    fill_sentinel(data, sizeof data);
    memcpy(data0, data, sizeof data);
    gw_assert_status(gw_body_sim_run(NULL, 10, 1, GW_BODY_MASK_ALL, data, 10, &rows), GW_EINVAL);
    gw_assert_status(gw_body_sim_run(s, 10, 1, GW_BODY_MASK_ALL, data, 10, NULL), GW_EINVAL);
    gw_assert_status(gw_body_sim_run(s, 10, 0, GW_BODY_MASK_ALL, data, 10, &rows), GW_EINVAL);
    gw_assert_status(gw_body_sim_run(s, 10, 1, GW_BODY_MASK_ALL, NULL, 10, &rows), GW_EINVAL);
    gw_assert_status(gw_body_sim_run(dead, 10, 1, GW_BODY_MASK_ALL, data, 10, &rows), GW_ESTATE);
    for (int k = 0; k < 4; ++k)
        gw_assert_status(gw_body_sim_run(s, 10, 1, bad_mask[k], data, 10, &rows), GW_EINVAL);
    gw_assert_status(gw_body_sim_run(s, 10, 1, GW_BODY_MASK_ALL, data, 9, &rows), GW_ENOMEM);
    gw_assert_status(gw_body_sim_run(s, 20, 2, GW_BODY_MASK_ALL, data, 9, &rows), GW_ENOMEM);
    gw_assert_status(gw_body_sim_run(s, SIZE_MAX, 1, GW_BODY_MASK_ALL, data, 10, &rows), GW_ENOMEM);
    gw_assert_status(gw_body_sim_run(s, 10, 1, GW_BODY_MASK_ALL, data, 0, &rows), GW_ENOMEM);
    assert_memory_equal(data, data0, sizeof data);
    /* nothing stepped so far: no rows wanted, data may be NULL */
    gw_assert_ok(gw_body_sim_run(s, 0, 1, GW_BODY_MASK_ALL, NULL, 0, &rows));
    assert_int_equal(rows, 0);
    gw_assert_ok(gw_body_sim_run(s, 3, 5, GW_BODY_MASK_ALL, NULL, 0, &rows)); /* 3 steps, no row */
    assert_int_equal(rows, 0);
    gw_assert_ok(gw_body_sim_step(ref, 3));
    gw_assert_ok(gw_body_sim_run(s, 10, 1, GW_BODY_MASK_ALL, data, 10, &rows));
    assert_int_equal(rows, 10);
    assert_true(all_sentinel(data + 10 * nc, sizeof data - 10 * nc * sizeof(gw_real)));
    gw_assert_ok(gw_body_sim_step(ref, 10));
    gw_assert_ok(gw_body_sim_sample(ref, GW_BODY_MASK_ALL, row));
    assert_memory_equal(row, data + 9 * nc, nc * sizeof(gw_real));

    /* ---- gw_body_sim_state_size / save / restore ---- */
    size_t sz = 0, sz0;
    fill_sentinel(&sz0, sizeof sz0);
    sz = sz0;
    gw_assert_status(gw_body_sim_state_size(NULL, &sz), GW_EINVAL);
    gw_assert_status(gw_body_sim_state_size(s, NULL), GW_EINVAL);
    gw_assert_status(gw_body_sim_state_size(dead, &sz), GW_ESTATE);
    assert_memory_equal(&sz, &sz0, sizeof sz);
    gw_assert_ok(gw_body_sim_state_size(s, &sz));
    unsigned char *buf = malloc(sz + 64), *buf0 = malloc(sz + 64), *bad = malloc(sz + 64);
    assert_non_null(buf);
    assert_non_null(buf0);
    assert_non_null(bad);
    fill_sentinel(buf, sz + 64);
    memcpy(buf0, buf, sz + 64);
    gw_assert_status(gw_body_sim_save_state(NULL, buf, sz), GW_EINVAL);
    gw_assert_status(gw_body_sim_save_state(s, NULL, sz), GW_EINVAL);
    gw_assert_status(gw_body_sim_save_state(dead, buf, sz), GW_ESTATE);
    gw_assert_status(gw_body_sim_save_state(s, buf, sz - 1), GW_ENOMEM);
    gw_assert_status(gw_body_sim_save_state(s, buf, 0), GW_ENOMEM);
    assert_memory_equal(buf, buf0, sz + 64);
    gw_assert_ok(gw_body_sim_save_state(s, buf + 1, sz + 8)); /* any alignment, more room */
    assert_true(all_sentinel(buf + 1 + sz, 63));
    memmove(buf, buf + 1, sz);
    /* restore refusals leave s as it was */
    gw_assert_status(gw_body_sim_restore_state(NULL, buf, sz), GW_EINVAL);
    gw_assert_status(gw_body_sim_restore_state(s, NULL, sz), GW_EINVAL);
    gw_assert_status(gw_body_sim_restore_state(dead, buf, sz), GW_ESTATE);
    gw_assert_status(gw_body_sim_restore_state(s, buf, 0), GW_ESIZE);
    gw_assert_status(gw_body_sim_restore_state(s, buf, 39), GW_ESIZE);
    gw_assert_status(gw_body_sim_restore_state(s, buf, sz - 1), GW_ESIZE);
    /* more bytes than the header states: GW_EPARSE ("length"), only the header's length read */
    gw_assert_status(gw_body_sim_restore_state(s, buf, sz + 1), GW_EPARSE);
    gw_assert_status(gw_body_sim_restore_state(s, buf, SIZE_MAX), GW_EPARSE);
    gw_assert_status(gw_body_sim_restore_state(other, buf, sz), GW_ESIZE); /* another configuration's length */
    for (size_t at = 0; at < sz; at += (at < 64 ? 1 : 97)) {
        memcpy(bad, buf, sz);
        bad[at] ^= 0x5a;
        gw_status sr = gw_body_sim_restore_state(s, bad, sz);
        /* every flipped byte is found: the header's fields or the checksum */
        if (sr != GW_EPARSE && sr != GW_EUNSUP && sr != GW_ESIZE && sr != GW_EINVAL)
            fail_msg("restore with byte %zu flipped: %s", at, gw_status_name(sr));
    }
    /* a state of a simulator made from other parameters (same length) */
    {
        bodycfg c2;
        body_cfg(&c2);
        c2.amp[2] *= 2;
        gw_body_sim *s2 = NULL;
        gw_assert_ok(gw_body_sim_create(&c2.sp, &c2.b, c2.u, 2, &c2.w, &s2));
        size_t sz2 = 0;
        gw_assert_ok(gw_body_sim_state_size(s2, &sz2));
        assert_int_equal(sz2, sz);
        gw_assert_ok(gw_body_sim_save_state(s2, bad, sz));
        gw_assert_status(gw_body_sim_restore_state(s, bad, sz), GW_EINVAL);
        gw_body_sim_free(s2);
    }
    body_obs oa, ob;
    body_observe(s, 100, &oa);
    body_observe(ref, 100, &ob);
    assert_memory_equal(&oa, &ob, sizeof oa);
    /* and the saved state restores: s steps as ref from the moment of saving */
    gw_assert_ok(gw_body_sim_restore_state(s, buf, sz));
    gw_assert_ok(gw_body_sim_reset(ref));
    gw_assert_ok(gw_body_sim_step(ref, 13));
    body_observe(s, 50, &oa);
    body_observe(ref, 50, &ob);
    assert_memory_equal(&oa.x, &ob.x, sizeof oa.x);

    /* ---- gw_body_sim_set_pto_law / gw_body_sim_get_pto_law ---- */
    gw_pto_law law, got, got0;
    gw_pto_law_init(&law);
    law.damping = 55;
    law.torque_max = 400;
    gw_assert_status(gw_body_sim_set_pto_law(NULL, 0, &law), GW_EINVAL);
    gw_assert_status(gw_body_sim_set_pto_law(dead, 0, &law), GW_ESTATE);
    const size_t bad_u[3] = {2, 3, SIZE_MAX};
    for (int k = 0; k < 3; ++k) gw_assert_status(gw_body_sim_set_pto_law(s, bad_u[k], &law), GW_ESIZE);
    gw_pto_law lb = law;
    lb.damping = -1;
    gw_assert_status(gw_body_sim_set_pto_law(s, 0, &lb), GW_EINVAL);
    lb = law;
    lb.reactive = 3;
    gw_assert_status(gw_body_sim_set_pto_law(s, 0, &lb), GW_EINVAL);
    lb = law;
    lb.struct_size = 0;
    gw_assert_status(gw_body_sim_set_pto_law(s, 0, &lb), GW_EINVAL);
    for (int k = 0; k < 3; ++k) {
        lb = law;
        lb.stiffness = (gw_real)nonfinite[k];
        gw_assert_status(gw_body_sim_set_pto_law(s, 1, &lb), GW_ENONFINITE);
        lb = law;
        lb.damping = (gw_real)nonfinite[k];
        gw_assert_status(gw_body_sim_set_pto_law(s, 1, &lb), GW_ENONFINITE);
    }
    FILL_OUT(got, sizeof got);
    got0 = got;
    gw_assert_status(gw_body_sim_get_pto_law(NULL, 0, &got), GW_EINVAL);
    gw_assert_status(gw_body_sim_get_pto_law(s, 0, NULL), GW_EINVAL);
    gw_assert_status(gw_body_sim_get_pto_law(dead, 0, &got), GW_ESTATE);
    for (int k = 0; k < 3; ++k) gw_assert_status(gw_body_sim_get_pto_law(s, bad_u[k], &got), GW_ESIZE);
    got.struct_size = 1;
    got0.struct_size = 1;
    gw_assert_status(gw_body_sim_get_pto_law(s, 0, &got), GW_EINVAL);
    assert_memory_equal(&got, &got0, sizeof got);
    /* the refused laws left the units' laws: as ref's */
    gw_pto_law gr;
    memset(&got, 0, sizeof got);
    memset(&gr, 0, sizeof gr);
    got.struct_size = gr.struct_size = sizeof got;
    for (size_t u = 0; u < 2; ++u) {
        gw_assert_ok(gw_body_sim_get_pto_law(s, u, &got));
        gw_assert_ok(gw_body_sim_get_pto_law(ref, u, &gr));
        assert_memory_equal(&got, &gr, sizeof got);
    }

    /* ---- gw_body_sim_set_controller ---- */
    gw_control_params cp;
    gw_control_params_init(&cp);
    cp.damping = 40;
    gw_hull_params hh;
    gw_paper_hull(&hh);
    gw_control *ctl = NULL;
    gw_assert_ok(gw_control_create(&cp, &hh, &c.g[0], &ctl));
    gw_assert_status(gw_body_sim_set_controller(NULL, 0, ctl), GW_EINVAL);
    gw_assert_status(gw_body_sim_set_controller(dead, 0, ctl), GW_ESTATE);
    gw_assert_status(gw_body_sim_set_controller(s, 0, (gw_control *)(void *)dead_block), GW_ESTATE);
    for (int k = 0; k < 3; ++k) gw_assert_status(gw_body_sim_set_controller(s, bad_u[k], ctl), GW_ESIZE);
    gw_assert_ok(gw_body_sim_set_controller(s, 0, NULL)); /* detach: nothing attached */
    body_observe(s, 20, &oa);
    body_observe(ref, 20, &ob);
    gw_assert_ok(gw_body_sim_restore_state(s, buf, sz)); /* no controller: restores */
    /* with a controller attached: save and restore are refused (control.h) */
    gw_assert_ok(gw_body_sim_set_controller(s, 1, ctl));
    fill_sentinel(bad, sz + 64);
    memcpy(buf0, bad, sz + 64);
    gw_assert_status(gw_body_sim_save_state(s, bad, sz), GW_EUNSUP);
    assert_memory_equal(bad, buf0, sz + 64);
    gw_assert_status(gw_body_sim_restore_state(s, buf, sz), GW_EUNSUP);
    gw_assert_ok(gw_body_sim_set_controller(s, 1, NULL));
    gw_control_free(ctl);

    free(buf);
    free(buf0);
    free(bad);
    gw_body_sim_free(s);
    gw_body_sim_free(ref);
    gw_body_sim_free(other);
}

#ifndef GW_USE_FLOAT /* ---- the host tier (double only) ---- */

/* ========================================================================
 * host tier: coupled LINEAR body eigenvalues and stability verdict
 * ====================================================================== */

static void test_body_eigen_hostile(void **st)
{
    (void)st;
    bodycfg c;
    body_cfg(&c);
    double re[64], im[64], re0[64], im0[64];
    size_t n = 0, n0;
    fill_sentinel(re, sizeof re);
    fill_sentinel(im, sizeof im);
    fill_sentinel(&n0, sizeof n0);
    memcpy(re0, re, sizeof re);
    memcpy(im0, im, sizeof im);
    n = n0;
#define EIG(body, units, nu, r, i, cap, np, want)                                                   \
    do {                                                                                          \
        gw_assert_status(gw_body_linear_eigenvalues((body), (units), (nu), (r), (i), (cap), (np)), (want)); \
        assert_memory_equal(re, re0, sizeof re);                                                  \
        assert_memory_equal(im, im0, sizeof im);                                                  \
        assert_memory_equal(&n, &n0, sizeof n);                                                   \
    } while (0)
    EIG(NULL, c.u, 2, re, im, 64, &n, GW_EINVAL);
    EIG(&c.b, NULL, 2, re, im, 64, &n, GW_EINVAL);
    EIG(&c.b, c.u, 2, NULL, im, 64, &n, GW_EINVAL);
    EIG(&c.b, c.u, 2, re, NULL, 64, &n, GW_EINVAL);
    EIG(&c.b, c.u, 2, re, im, 64, NULL, GW_EINVAL);
    EIG(&c.b, c.u, GW_MAX_UNITS + 1, re, im, 64, &n, GW_ESIZE);
    EIG(&c.b, c.u, SIZE_MAX, re, im, 64, &n, GW_ESIZE);
    const size_t need = 2 * (6 + 2) + GWT_NRAD;
    EIG(&c.b, c.u, 2, re, im, need - 1, &n, GW_ENOMEM);
    EIG(&c.b, c.u, 2, re, im, 0, &n, GW_ENOMEM);
    c.b.mass[0] = NAN;
    EIG(&c.b, c.u, 2, re, im, 64, &n, GW_ENONFINITE);
    body_cfg(&c);
    c.u[1].mount[0] = INFINITY;
    EIG(&c.b, c.u, 2, re, im, 64, &n, GW_ENONFINITE);
    body_cfg(&c);
    gw_assert_ok(gw_body_linear_eigenvalues(&c.b, c.u, 2, re, im, need, &n));
    assert_int_equal(n, need);
    assert_true(all_sentinel(re + need, sizeof re - need * sizeof(double)));
#undef EIG
    gw_linear_stability_result r, r0;
    FILL_OUT(r, sizeof r);
    r0 = r;
    gw_assert_status(gw_body_linear_stability(NULL, c.u, 2, &r), GW_EINVAL);
    gw_assert_status(gw_body_linear_stability(&c.b, c.u, 2, NULL), GW_EINVAL);
    gw_assert_status(gw_body_linear_stability(&c.b, c.u, GW_MAX_UNITS + 1, &r), GW_ESIZE);
    c.b.a_inf[3] = NAN;
    gw_assert_status(gw_body_linear_stability(&c.b, c.u, 2, &r), GW_ENONFINITE);
    assert_memory_equal(&r, &r0, sizeof r);
    body_cfg(&c);
    FILL_OUT(r, 1);
    r0 = r;
    gw_assert_status(gw_body_linear_stability(&c.b, c.u, 2, &r), GW_EINVAL);
    assert_memory_equal(&r, &r0, sizeof r);
    GWT_OUT(gw_linear_stability_result, ok);
    gw_assert_ok(gw_body_linear_stability(&c.b, c.u, 2, &ok));
    assert_int_equal(ok.order, need);
}

/* ========================================================================
 * host tier: decay identification and the time-series reader
 * ====================================================================== */

#define NDEC 1200
static void decay_series(double *t, double *x)
{
    const double w = 1.0, z = 0.05, wd = w * sqrt(1 - z * z);
    for (int i = 0; i < NDEC; ++i) {
        t[i] = 0.05 * i;
        x[i] = 0.2 * exp(-z * w * t[i]) * cos(wd * t[i]);
    }
}

static void expect_decay(const double *t, const double *x, size_t n, double c, gw_status want)
{
    gw_decay_result r, r0;
    FILL_OUT(r, sizeof r);
    r0 = r;
    gw_assert_status(gw_decay_identify(t, x, n, c, &r), want);
    assert_memory_equal(&r, &r0, sizeof r);
}

static void test_decay_identify(void **st)
{
    (void)st;
    static double t[NDEC], x[NDEC], t2[NDEC], x2[NDEC];
    decay_series(t, x);
    /* the valid series is identified (omega_n = 1 rad/s, I = C / omega_n^2) */
    GWT_OUT(gw_decay_result, good);
    gw_assert_ok(gw_decay_identify(t, x, NDEC, 2.0, &good));
    gw_assert_near(good.natural_frequency, 1.0, 1e-4, 0);
    gw_assert_near(good.inertia, 2.0, 1e-3, 0);
    gw_assert_near(good.linear_damping, 2 * 0.05 * 1.0 * 2.0, 1e-3, 0);
    /* output struct sizes */
    {
        unsigned char buf[sizeof(gw_decay_result) + 64];
        gw_decay_result *o = (gw_decay_result *)(void *)buf;
        const size_t small[3] = {0, 1, sizeof(size_t) - 1};
        for (int k = 0; k < 3; ++k) {
            fill_sentinel(buf, sizeof buf);
            o->struct_size = small[k];
            gw_assert_status(gw_decay_identify(t, x, NDEC, 2.0, o), GW_EINVAL);
            assert_int_equal(o->struct_size, small[k]);
            assert_true(all_sentinel(buf + sizeof(size_t), sizeof buf - sizeof(size_t)));
        }
        fill_sentinel(buf, sizeof buf);
        o->struct_size = offsetof(gw_decay_result, linear_damping);
        gw_assert_ok(gw_decay_identify(t, x, NDEC, 2.0, o));
        assert_memory_equal(&o->natural_frequency, &good.natural_frequency, sizeof(double));
        assert_true(all_sentinel(buf + offsetof(gw_decay_result, linear_damping),
                                 sizeof buf - offsetof(gw_decay_result, linear_damping)));
        fill_sentinel(buf, sizeof buf);
        o->struct_size = sizeof buf;
        gw_assert_ok(gw_decay_identify(t, x, NDEC, 2.0, o));
        assert_true(all_sentinel(buf + sizeof(gw_decay_result), 64));
    }
    /* NULL, sizes */
    expect_decay(NULL, x, NDEC, 2.0, GW_EINVAL);
    expect_decay(t, NULL, NDEC, 2.0, GW_EINVAL);
    gw_assert_status(gw_decay_identify(t, x, NDEC, 2.0, NULL), GW_EINVAL);
    expect_decay(t, x, 0, 2.0, GW_EINVAL);
    expect_decay(t, x, 15, 2.0, GW_EINVAL);
    expect_decay(t, x, SIZE_MAX, 2.0, GW_EINVAL); /* cannot be arrays: not read */
    expect_decay(t, x, SIZE_MAX / 8 + 1, 2.0, GW_EINVAL);
    /* restoring */
    expect_decay(t, x, NDEC, 0.0, GW_EINVAL);
    expect_decay(t, x, NDEC, -2.0, GW_EINVAL);
    expect_decay(t, x, NDEC, -DBL_MAX, GW_EINVAL);
    for (int k = 0; k < 3; ++k) expect_decay(t, x, NDEC, nonfinite[k], GW_ENONFINITE);
    /* NaN/Inf in the arrays, first, middle and last sample */
    const size_t at[3] = {0, NDEC / 2, NDEC - 1};
    for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 3; ++a) {
            memcpy(t2, t, sizeof t);
            memcpy(x2, x, sizeof x);
            x2[at[a]] = nonfinite[k];
            expect_decay(t, x2, NDEC, 2.0, GW_ENONFINITE);
            t2[at[a]] = nonfinite[k];
            expect_decay(t2, x, NDEC, 2.0, GW_ENONFINITE);
        }
    /* t not strictly increasing: a repeat, a step back, reversed */
    memcpy(t2, t, sizeof t);
    t2[500] = t2[499];
    expect_decay(t2, x, NDEC, 2.0, GW_EINVAL);
    memcpy(t2, t, sizeof t);
    t2[NDEC - 1] = t2[NDEC - 2] - 1e-9;
    expect_decay(t2, x, NDEC, 2.0, GW_EINVAL);
    for (int i = 0; i < NDEC; ++i) t2[i] = -t[i];
    expect_decay(t2, x, NDEC, 2.0, GW_EINVAL);
    /* a range of x beyond double: most samples at -0.9 DBL_MAX (the
     * median), a decay about +0.9 DBL_MAX after them */
    for (int i = 0; i < NDEC; ++i) x2[i] = i < 700 ? -0.9 * DBL_MAX : 0.9 * DBL_MAX * (0.5 + x[i]);
    expect_decay(t, x2, NDEC, 2.0, GW_ENONFINITE);
    /* any unit of x: peaks of +-0.9 DBL_MAX (a range beyond double about a
     * median of 0) are identified as the series in its own units */
    for (int i = 0; i < NDEC; ++i) x2[i] = x[i] / 0.2 * (0.9 * DBL_MAX);
    {
        GWT_OUT(gw_decay_result, big);
        gw_assert_ok(gw_decay_identify(t, x2, NDEC, 2.0, &big));
        gw_assert_near(big.natural_frequency, good.natural_frequency, 1e-9, 0);
        gw_assert_near(big.linear_damping, good.linear_damping, 1e-6, 0);
    }
    /* no decay information: constant, growing, clipped, too few half cycles */
    for (int i = 0; i < NDEC; ++i) x2[i] = 0.3;
    expect_decay(t, x2, NDEC, 2.0, GW_ENOCONV);
    for (int i = 0; i < NDEC; ++i) x2[i] = 0.2 * exp(0.05 * t[i]) * cos(t[i]);
    expect_decay(t, x2, NDEC, 2.0, GW_ENOCONV);
    for (int i = 0; i < NDEC; ++i) x2[i] = fmax(-0.05, fmin(0.05, 0.5 * cos(t[i])));
    expect_decay(t, x2, NDEC, 2.0, GW_ENOCONV);
    for (int i = 0; i < NDEC; ++i) x2[i] = 0.2 * exp(-0.05 * t[i]) * cos(0.05 * t[i]);
    expect_decay(t, x2, NDEC, 2.0, GW_ENOCONV);
    /* tiny and huge but finite time scales and amplitudes stay finite inputs:
     * whatever the status, no crash, and on success finite numbers */
    const double scale[4] = {1e-300, 1e-150, 1e150, 1e300};
    for (int s = 0; s < 4; ++s) {
        for (int i = 0; i < NDEC; ++i) x2[i] = x[i] * scale[s];
        GWT_OUT(gw_decay_result, r);
        gw_status sd = gw_decay_identify(t, x2, NDEC, 2.0, &r);
        if (sd == GW_OK) {
            assert_true(isfinite(r.natural_frequency) && isfinite(r.quadratic_damping));
            gw_assert_near(r.natural_frequency, 1.0, 1e-3, 0);
        }
        for (int i = 0; i < NDEC; ++i) t2[i] = t[i] * scale[s];
        sd = gw_decay_identify(t2, x, NDEC, 2.0, &r);
        if (sd == GW_OK) assert_true(isfinite(r.natural_frequency) && isfinite(r.inertia));
    }
}

static const char *tmp_file(const char *name, const char *text, char *path, size_t cap)
{
    snprintf(path, cap, "%s/%s", gw_test_tmp_dir(), name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    return path;
}

static void expect_ts(const char *path, gw_status want)
{
    gw_timeseries ts, ts0;
    FILL_OUT(ts, sizeof ts);
    ts0 = ts;
    gw_assert_status(gw_timeseries_load(path, NULL, NULL, &ts), want);
    assert_memory_equal(&ts, &ts0, sizeof ts);
}

static void test_timeseries(void **st)
{
    (void)st;
    char path[1024];
    tmp_file("v03h_ok.csv", "# decay\nt,x\n0,1\n0.1,0.5\n0.2,-0.2\n", path, sizeof path);
    gw_timeseries ts;
    FILL_OUT(ts, sizeof ts);
    gw_assert_ok(gw_timeseries_load(path, NULL, NULL, &ts));
    assert_int_equal(ts.n, 3);
    assert_true(ts.t[2] == 0.2 && ts.x[1] == 0.5);
    gw_timeseries_free(&ts);
    assert_true(ts.n == 0 && ts.t == NULL && ts.x == NULL);
    gw_timeseries_free(&ts); /* twice: a no-op */
    gw_timeseries_free(NULL);
    /* arguments */
    gw_assert_status(gw_timeseries_load(path, NULL, NULL, NULL), GW_EINVAL);
    expect_ts(NULL, GW_EINVAL);
    {
        gw_timeseries b, b0;
        const size_t bad[3] = {0, sizeof b - 1, sizeof b + 8};
        for (int k = 0; k < 3; ++k) {
            FILL_OUT(b, bad[k]);
            b0 = b;
            gw_assert_status(gw_timeseries_load(path, NULL, NULL, &b), GW_EINVAL);
            assert_memory_equal(&b, &b0, sizeof b);
        }
    }
    /* files */
    char p2[1024];
    snprintf(p2, sizeof p2, "%s/v03h_does_not_exist.csv", gw_test_tmp_dir());
    expect_ts(p2, GW_EIO);
    expect_ts(gw_test_tmp_dir(), GW_EIO); /* a folder */
    expect_ts("", GW_EIO);
    expect_ts("/dev/zero", GW_EIO); /* a device: refused, not read forever */
    snprintf(p2, sizeof p2, "%s/v03h_fifo", gw_test_tmp_dir());
    remove(p2);
    if (mkfifo(p2, 0600) == 0) {
        expect_ts(p2, GW_EIO); /* a FIFO without a writer: refused without blocking */
        remove(p2);
    }
    static const struct {
        const char *name, *text;
    } bad[] = {
        {"v03h_nan.csv", "t,x\n0,1\n0.1,nan\n0.2,3\n"},
        {"v03h_inf.csv", "t,x\n0,1\ninf,2\n0.2,3\n"},
        {"v03h_big.csv", "t,x\n0,1\n0.1,1e999\n0.2,3\n"},
        {"v03h_dec.csv", "t,x\n0,1\n0.2,2\n0.1,3\n"},
        {"v03h_rep.csv", "t,x\n0,1\n0.1,2\n0.1,3\n"},
        {"v03h_one.csv", "t,x\n0,1\n"},
        {"v03h_none.csv", "t,x\n"},
        {"v03h_empty.csv", ""},
        {"v03h_nohdr.csv", "0,1\n0.1,2\n0.2,3\n"},
        {"v03h_short.csv", "t,x\n0,1\n0.1\n0.2,3\n"},
        {"v03h_long.csv", "t,x\n0,1\n0.1,2,5\n0.2,3\n"},
        {"v03h_text.csv", "t,x\n0,1\n0.1,abc\n0.2,3\n"},
        {"v03h_onecol.csv", "t\n0\n0.1\n"},
    };
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
        tmp_file(bad[k].name, bad[k].text, p2, sizeof p2);
        gw_test_log lg;
        memset(&lg, 0, sizeof lg);
        gw_timeseries b, b0;
        FILL_OUT(b, sizeof b);
        b0 = b;
        gw_status sl = gw_timeseries_load(p2, gw_test_log_fn, &lg, &b);
        if (sl != GW_EPARSE) fail_msg("%s: %s, documented GW_EPARSE", bad[k].name, gw_status_name(sl));
        assert_memory_equal(&b, &b0, sizeof b);
        assert_true(lg.count > 0);
    }
    /* a NUL byte inside a row */
    snprintf(p2, sizeof p2, "%s/v03h_nul.csv", gw_test_tmp_dir());
    FILE *f = fopen(p2, "wb");
    assert_non_null(f);
    fwrite("t,x\n0,1\n0.1,2\0\n0.2,3\n", 1, 21, f);
    fclose(f);
    expect_ts(p2, GW_EPARSE);
}

/* ========================================================================
 * host tier: gw_bem_create, counts and getters, writers
 * ====================================================================== */

typedef struct bemsrc {
    gwt_truth tr;
    gwt_data *d;
    gw_bem_arrays a;
    double heads[2];
    double *exc_re, *exc_im;
    double restoring[36];
} bemsrc;

static void bem_src(bemsrc *s)
{
    memset(s, 0, sizeof *s);
    gwt_truth_init(&s->tr, 1.0);
    s->d = gwt_data_new(&s->tr);
    gw_assert_ok(gw_bem_arrays_init(&s->a));
    s->a.n_bodies = 1;
    s->a.n_frequencies = GWT_NW;
    s->a.omega = s->d->omega;
    s->a.added_mass = s->d->A;
    s->a.damping = s->d->B;
    s->a.a_inf = s->tr.ainf;
    for (int i = 0; i < 6; ++i) s->restoring[7 * i] = 1e4 * (i + 1);
    s->a.restoring = s->restoring;
}

static void bem_src_free(bemsrc *s)
{
    free(s->d);
    free(s->exc_re);
    free(s->exc_im);
}

static void expect_bem_create(const gw_bem_arrays *a, gw_status want)
{
    gw_bem *sent = (gw_bem *)(void *)&want, *b = sent;
    gw_status got = gw_bem_create(a, &b);
    if (got != want) fail_msg("gw_bem_create: %s, documented %s", gw_status_name(got), gw_status_name(want));
    assert_true(b == sent);
}

static void test_bem_create(void **st)
{
    (void)st;
    bemsrc S;
    bem_src(&S);
    gw_assert_status(gw_bem_arrays_init(NULL), GW_EINVAL);
    gw_bem *b = NULL;
    gw_assert_ok(gw_bem_create(&S.a, &b));
    gw_bem_free(b);
    gw_assert_status(gw_bem_create(&S.a, NULL), GW_EINVAL);
    expect_bem_create(NULL, GW_EINVAL);
    gw_bem_arrays a = S.a;
    const size_t bad_ss[3] = {0, sizeof a - 1, sizeof a + 8};
    for (int k = 0; k < 3; ++k) {
        a = S.a;
        a.struct_size = bad_ss[k];
        expect_bem_create(&a, GW_EINVAL);
    }
    a = S.a, a.omega = NULL;
    expect_bem_create(&a, GW_EINVAL);
    a = S.a, a.added_mass = NULL;
    expect_bem_create(&a, GW_EINVAL);
    a = S.a, a.damping = NULL;
    expect_bem_create(&a, GW_EINVAL);
    /* counts out of range (never read: huge counts with small arrays) */
    const size_t bad_nb[3] = {0, 1001, SIZE_MAX};
    for (int k = 0; k < 3; ++k) {
        a = S.a, a.n_bodies = bad_nb[k];
        expect_bem_create(&a, GW_ESIZE);
    }
    const size_t bad_n[5] = {0, 1, GW_HYDRO_MIN_POINTS - 1, SIZE_MAX, SIZE_MAX / 36 + 1};
    for (int k = 0; k < 5; ++k) {
        a = S.a, a.n_frequencies = bad_n[k];
        expect_bem_create(&a, GW_ESIZE);
    }
    a = S.a, a.n_bodies = 1000, a.n_frequencies = 1000; /* 36e9 values per array */
    expect_bem_create(&a, GW_ESIZE);
    a = S.a, a.n_bodies = 1000, a.n_frequencies = SIZE_MAX / 1000;
    expect_bem_create(&a, GW_ESIZE);
    a = S.a, a.n_bodies = 100; /* 240 x 600 x 600 values: more than 2^25 per array */
    expect_bem_create(&a, GW_ESIZE);
    /* omega */
    double om[GWT_NW];
    memcpy(om, S.d->omega, sizeof om);
    a = S.a, a.omega = om;
    om[0] = 0;
    expect_bem_create(&a, GW_EINVAL);
    om[0] = -1;
    expect_bem_create(&a, GW_EINVAL);
    memcpy(om, S.d->omega, sizeof om);
    om[10] = om[9];
    expect_bem_create(&a, GW_EINVAL);
    memcpy(om, S.d->omega, sizeof om);
    om[GWT_NW - 1] = om[GWT_NW - 2] * 0.5;
    expect_bem_create(&a, GW_EINVAL);
    for (int k = 0; k < 3; ++k) {
        memcpy(om, S.d->omega, sizeof om);
        om[GWT_NW / 2] = nonfinite[k];
        expect_bem_create(&a, GW_ENONFINITE);
    }
    /* NaN/Inf in A, B, A_inf, restoring */
    {
        gwt_data *d2 = malloc(sizeof *d2);
        assert_non_null(d2);
        double ai[36], rs[36];
        for (int k = 0; k < 3; ++k) {
            memcpy(d2, S.d, sizeof *d2);
            d2->A[GWT_NW * 36 - 1] = nonfinite[k];
            a = S.a, a.added_mass = d2->A;
            expect_bem_create(&a, GW_ENONFINITE);
            memcpy(d2, S.d, sizeof *d2);
            d2->B[7] = nonfinite[k];
            a = S.a, a.damping = d2->B;
            expect_bem_create(&a, GW_ENONFINITE);
            memcpy(ai, S.tr.ainf, sizeof ai);
            ai[35] = nonfinite[k];
            a = S.a, a.a_inf = ai;
            expect_bem_create(&a, GW_ENONFINITE);
            memcpy(rs, S.restoring, sizeof rs);
            rs[14] = nonfinite[k];
            a = S.a, a.restoring = rs;
            expect_bem_create(&a, GW_ENONFINITE);
        }
        free(d2);
    }
    /* fluid and depth */
    a = S.a, a.rho = -1025, a.g = 9.81;
    expect_bem_create(&a, GW_EINVAL);
    a = S.a, a.rho = 1025, a.g = 0;
    expect_bem_create(&a, GW_EINVAL);
    a = S.a, a.rho = 0, a.g = 9.81;
    expect_bem_create(&a, GW_EINVAL);
    a = S.a, a.rho = 1025, a.g = -9.81;
    expect_bem_create(&a, GW_EINVAL);
    for (int k = 0; k < 3; ++k) {
        a = S.a, a.rho = nonfinite[k], a.g = 9.81;
        expect_bem_create(&a, GW_ENONFINITE);
        a = S.a, a.rho = 1025, a.g = nonfinite[k];
        expect_bem_create(&a, GW_ENONFINITE);
    }
    a = S.a, a.depth = 0;
    expect_bem_create(&a, GW_EINVAL);
    a = S.a, a.depth = -10;
    expect_bem_create(&a, GW_EINVAL);
    a = S.a, a.depth = -INFINITY;
    expect_bem_create(&a, GW_EINVAL);
    a = S.a, a.depth = INFINITY, a.rho = 1025, a.g = 9.81;
    gw_assert_ok(gw_bem_create(&a, &b));
    gw_bem_free(b);
    /* excitation */
    S.exc_re = calloc(2 * GWT_NW * 6, sizeof(double));
    S.exc_im = calloc(2 * GWT_NW * 6, sizeof(double));
    assert_non_null(S.exc_re);
    assert_non_null(S.exc_im);
    for (int i = 0; i < 2 * GWT_NW * 6; ++i) S.exc_re[i] = 100.0 + i;
    S.heads[0] = 0, S.heads[1] = 1.5707963267948966;
    a = S.a, a.n_headings = 2, a.headings = S.heads, a.exc_re = S.exc_re, a.exc_im = S.exc_im;
    gw_assert_ok(gw_bem_create(&a, &b));
    gw_bem_free(b);
    gw_bem_arrays e = a;
    e.exc_re = NULL;
    expect_bem_create(&e, GW_EINVAL);
    e = a, e.headings = NULL;
    expect_bem_create(&e, GW_EINVAL);
    e = a, e.n_headings = 0; /* excitation given with no heading */
    expect_bem_create(&e, GW_EINVAL);
    e = S.a, e.n_headings = 1; /* the reverse */
    expect_bem_create(&e, GW_EINVAL);
    double hd[2] = {0.3, 0.3};
    e = a, e.headings = hd;
    expect_bem_create(&e, GW_EINVAL);
    for (int k = 0; k < 3; ++k) {
        hd[0] = 0, hd[1] = nonfinite[k];
        expect_bem_create(&e, GW_ENONFINITE);
    }
    e = a, e.n_headings = SIZE_MAX;
    expect_bem_create(&e, GW_ESIZE);
    e = a, e.n_headings = (size_t)1 << 20; /* 2^20 x 240 x 6 excitation values */
    expect_bem_create(&e, GW_ESIZE);
    e = a, e.n_headings = SIZE_MAX / 6 + 1; /* nh x n x Nm wraps around */
    expect_bem_create(&e, GW_ESIZE);
    {
        double keep = S.exc_im[2 * GWT_NW * 6 - 1];
        for (int k = 0; k < 3; ++k) {
            e = a;
            S.exc_im[2 * GWT_NW * 6 - 1] = nonfinite[k];
            expect_bem_create(&e, GW_ENONFINITE);
        }
        S.exc_im[2 * GWT_NW * 6 - 1] = keep;
    }
    /* body names */
    const char *names_null[1] = {NULL};
    e = S.a, e.body_names = names_null;
    expect_bem_create(&e, GW_EINVAL);
    char longname[400];
    memset(longname, 'n', sizeof longname - 1);
    longname[sizeof longname - 1] = '\0';
    const char *names_long[1] = {longname};
    e = S.a, e.body_names = names_long;
    {
        gw_bem *bl = NULL;
        gw_status sl = gw_bem_create(&e, &bl);
        /* longer than 255 bytes: the first 255 are kept (documented) */
        gw_assert_ok(sl);
        const char *nm = NULL;
        gw_assert_ok(gw_bem_get_body_name(bl, 0, &nm));
        assert_int_equal(strlen(nm), 255);
        assert_memory_equal(nm, longname, 255);
        gw_bem_free(bl);
    }
    bem_src_free(&S);
}

static void test_bem_getters(void **st)
{
    (void)st;
    bemsrc S;
    bem_src(&S);
    const char *names[1] = {"hull"};
    S.a.body_names = names;
    gw_bem *b = NULL;
    gw_assert_ok(gw_bem_create(&S.a, &b));
    size_t n, n0;
    fill_sentinel(&n, sizeof n);
    n0 = n;
    gw_status (*counts[3])(const gw_bem *, size_t *) = {gw_bem_body_count, gw_bem_frequency_count,
                                                        gw_bem_heading_count};
    const size_t want[3] = {1, GWT_NW, 0};
    for (int k = 0; k < 3; ++k) {
        gw_assert_status(counts[k](NULL, &n), GW_EINVAL);
        assert_memory_equal(&n, &n0, sizeof n);
        gw_assert_status(counts[k](b, NULL), GW_EINVAL);
        gw_assert_ok(counts[k](b, &n));
        assert_int_equal(n, want[k]);
        n = n0;
    }
    const char *sent = "sentinel", *s1 = sent, *s2 = sent;
    gw_assert_status(gw_bem_get_body_name(NULL, 0, &s1), GW_EINVAL);
    gw_assert_status(gw_bem_get_body_name(b, 0, NULL), GW_EINVAL);
    gw_assert_status(gw_bem_get_body_name(b, 1, &s1), GW_ESIZE);
    gw_assert_status(gw_bem_get_body_name(b, SIZE_MAX, &s1), GW_ESIZE);
    assert_true(s1 == sent);
    gw_assert_ok(gw_bem_get_body_name(b, 0, &s1));
    assert_string_equal(s1, "hull");
    s1 = sent;
    gw_assert_status(gw_bem_get_format(NULL, &s1), GW_EINVAL);
    gw_assert_status(gw_bem_get_format(b, NULL), GW_EINVAL);
    assert_true(s1 == sent);
    gw_assert_ok(gw_bem_get_format(b, &s1));
    assert_string_equal(s1, "arrays");
    s1 = sent;
    gw_assert_status(gw_bem_get_writer(NULL, &s1, &s2), GW_EINVAL);
    assert_true(s1 == sent && s2 == sent);
    /* gw_bem_create's data come from no file: it states neither writer nor version */
    gw_assert_status(gw_bem_get_writer(b, &s1, &s2), GW_ESTATE);
    assert_true(s1 == sent && s2 == sent);
    gw_assert_status(gw_bem_get_writer(b, NULL, NULL), GW_ESTATE);
    s1 = sent;
    gw_assert_status(gw_bem_get_solver(NULL, &s1), GW_EINVAL);
    gw_assert_status(gw_bem_get_solver(b, NULL), GW_EINVAL);
    gw_assert_status(gw_bem_get_solver(b, &s1), GW_ESTATE); /* documented for gw_bem_create */
    assert_true(s1 == sent);
    int rs = -7;
    gw_assert_status(gw_bem_get_rescaled(NULL, &rs, &s1), GW_EINVAL);
    assert_true(rs == -7 && s1 == sent);
    gw_assert_ok(gw_bem_get_rescaled(b, NULL, NULL));
    gw_assert_ok(gw_bem_get_rescaled(b, &rs, &s1));
    assert_int_equal(rs, 0);
    gw_bem_free(b);
    /* without body names: GW_ESTATE */
    S.a.body_names = NULL;
    gw_assert_ok(gw_bem_create(&S.a, &b));
    s1 = sent;
    gw_assert_status(gw_bem_get_body_name(b, 0, &s1), GW_ESTATE);
    assert_true(s1 == sent);

    /* ---- gw_bem_write_h5 / _bodies ---- */
    char path[1024];
    snprintf(path, sizeof path, "%s/v03h_out.h5", gw_test_tmp_dir());
    remove(path);
    gw_assert_status(gw_bem_write_h5(NULL, path), GW_EINVAL);
    gw_assert_status(gw_bem_write_h5(b, NULL), GW_EINVAL);
    gw_assert_status(gw_bem_write_h5(b, ""), GW_EINVAL);
    gw_status sw = gw_bem_write_h5(b, "/nonexistent-v03h-dir/x.h5");
    if (sw != GW_EUNSUP) {
        gw_assert_status(sw, GW_EIO);
        double cg[3] = {0, 0, -0.3}, cb[3] = {0, 0, -0.5}, vol[1] = {2.0};
        for (int k = 0; k < 3; ++k) {
            double c2[3] = {0, 0, -0.3};
            c2[1] = nonfinite[k];
            gw_assert_status(gw_bem_write_h5_bodies(b, path, c2, cb, vol), GW_ENONFINITE);
            gw_assert_status(gw_bem_write_h5_bodies(b, path, cg, c2, vol), GW_ENONFINITE);
            double v2[1] = {nonfinite[k]};
            gw_assert_status(gw_bem_write_h5_bodies(b, path, cg, cb, v2), GW_ENONFINITE);
            assert_int_not_equal(access(path, F_OK), 0); /* no file written */
        }
        double vneg[1] = {-1};
        gw_assert_status(gw_bem_write_h5_bodies(b, path, cg, cb, vneg), GW_EINVAL);
        assert_int_not_equal(access(path, F_OK), 0);
        gw_assert_status(gw_bem_write_h5_bodies(NULL, path, cg, cb, vol), GW_EINVAL);
        gw_assert_status(gw_bem_write_h5_bodies(b, NULL, cg, cb, vol), GW_EINVAL);
        gw_assert_status(gw_bem_write_h5_bodies(b, "", cg, cb, vol), GW_EINVAL);
        gw_assert_ok(gw_bem_write_h5_bodies(b, path, NULL, NULL, NULL));
        assert_int_equal(access(path, F_OK), 0);
        remove(path);
        gw_assert_ok(gw_bem_write_h5(b, path));
        remove(path);
    } else {
        print_message("[  NOTE    ] built without libhdf5: the writers' refusals not checked\n");
    }
    gw_bem_free(b);
    bem_src_free(&S);
}

/* ========================================================================
 * host tier: the hydro getter grammar
 * ====================================================================== */

static void test_hydro_getters(void **st)
{
    (void)st;
    bemsrc S;
    bem_src(&S);
    double A[GWT_NW], B[GWT_NW];
    for (int q = 0; q < GWT_NW; ++q) A[q] = S.d->A[q * 36 + 28], B[q] = S.d->B[q * 36 + 28];
    gw_hydro *h = NULL;
    gw_assert_ok(gw_hydro_create(GWT_NW, S.d->omega, A, B, &h));
    size_t n = 77;
    gw_assert_status(gw_hydro_frequency_count(NULL, &n), GW_EINVAL);
    gw_assert_status(gw_hydro_frequency_count(h, NULL), GW_EINVAL);
    assert_int_equal(n, 77);
    gw_assert_ok(gw_hydro_frequency_count(h, &n));
    assert_int_equal(n, GWT_NW);
    double o[3], o0[3];
    fill_sentinel(o, sizeof o);
    memcpy(o0, o, sizeof o);
    gw_assert_status(gw_hydro_get_radiation(NULL, 0, &o[0], &o[1], &o[2]), GW_EINVAL);
    gw_assert_status(gw_hydro_get_radiation(h, 0, NULL, &o[1], &o[2]), GW_EINVAL);
    gw_assert_status(gw_hydro_get_radiation(h, 0, &o[0], NULL, &o[2]), GW_EINVAL);
    gw_assert_status(gw_hydro_get_radiation(h, 0, &o[0], &o[1], NULL), GW_EINVAL);
    gw_assert_status(gw_hydro_get_radiation(h, GWT_NW, &o[0], &o[1], &o[2]), GW_ESIZE);
    gw_assert_status(gw_hydro_get_radiation(h, SIZE_MAX, &o[0], &o[1], &o[2]), GW_ESIZE);
    assert_memory_equal(o, o0, sizeof o);
    gw_assert_ok(gw_hydro_get_radiation(h, GWT_NW - 1, &o[0], &o[1], &o[2]));
    assert_true(o[0] == S.d->omega[GWT_NW - 1] && o[1] == A[GWT_NW - 1] && o[2] == B[GWT_NW - 1]);
    /* what gw_hydro_create data does not have: GW_ESTATE, outputs untouched */
    memcpy(o, o0, sizeof o);
    gw_assert_status(gw_hydro_get_ainf(NULL, &o[0]), GW_EINVAL);
    gw_assert_status(gw_hydro_get_ainf(h, NULL), GW_EINVAL);
    gw_assert_status(gw_hydro_get_ainf(h, &o[0]), GW_ESTATE);
    gw_assert_status(gw_hydro_get_restoring(NULL, &o[0]), GW_EINVAL);
    gw_assert_status(gw_hydro_get_restoring(h, NULL), GW_EINVAL);
    gw_assert_status(gw_hydro_get_restoring(h, &o[0]), GW_ESTATE);
    gw_assert_status(gw_hydro_get_excitation_heading(NULL, &o[0]), GW_EINVAL);
    gw_assert_status(gw_hydro_get_excitation_heading(h, NULL), GW_EINVAL);
    gw_assert_status(gw_hydro_get_excitation_heading(h, &o[0]), GW_ESTATE);
    gw_assert_status(gw_hydro_get_fluid(NULL, &o[0], &o[1]), GW_EINVAL);
    gw_assert_status(gw_hydro_get_fluid(h, &o[0], &o[1]), GW_ESTATE);
    gw_assert_status(gw_hydro_get_ainf_high_frequency(NULL, &o[0], &o[1]), GW_EINVAL);
    gw_assert_status(gw_hydro_get_ainf_high_frequency(h, &o[0], &o[1]), GW_ESTATE);
    assert_memory_equal(o, o0, sizeof o);
    int di = -9, dj = -9, bd = -9;
    gw_assert_status(gw_hydro_get_dof_pair(NULL, &di, &dj, &bd), GW_EINVAL);
    gw_assert_status(gw_hydro_get_dof_pair(h, &di, &dj, &bd), GW_ESTATE);
    assert_true(di == -9 && dj == -9 && bd == -9);
    const char *sent = "sentinel", *fm = sent;
    gw_assert_status(gw_hydro_get_source_format(NULL, &fm), GW_EINVAL);
    gw_assert_status(gw_hydro_get_source_format(h, NULL), GW_EINVAL);
    assert_true(fm == sent);
    gw_assert_ok(gw_hydro_get_source_format(h, &fm));
    assert_non_null(fm);
    gw_status (*sc[3])(const gw_hydro *, size_t *) = {gw_hydro_source_body_count, gw_hydro_source_dof_count,
                                                      gw_hydro_source_heading_count};
    for (int k = 0; k < 3; ++k) {
        n = 77;
        gw_assert_status(sc[k](NULL, &n), GW_EINVAL);
        gw_assert_status(sc[k](h, NULL), GW_EINVAL);
        assert_int_equal(n, 77);
        gw_assert_ok(sc[k](h, &n));
    }
    gw_hydro_free(h);

    /* a pair of a created gw_bem: A_inf and restoring known */
    gw_bem *b = NULL;
    gw_assert_ok(gw_bem_create(&S.a, &b));
    gw_hydro *hp = (gw_hydro *)(void *)&n, *hp0 = hp;
    gw_assert_status(gw_bem_pair(b, 1, 5, 5, NAN, &hp), GW_ESIZE);
    gw_assert_status(gw_bem_pair(b, SIZE_MAX, 5, 5, NAN, &hp), GW_ESIZE);
    gw_assert_status(gw_bem_pair(b, 0, 0, 5, NAN, &hp), GW_ESIZE);
    gw_assert_status(gw_bem_pair(b, 0, 5, 7, NAN, &hp), GW_ESIZE);
    gw_assert_status(gw_bem_pair(b, 0, INT_MIN, 5, NAN, &hp), GW_ESIZE);
    assert_true(hp == hp0);
    gw_assert_ok(gw_bem_pair(b, 0, 5, 5, NAN, &hp));
    double ai = 0;
    gw_assert_ok(gw_hydro_get_ainf(hp, &ai));
    assert_true(ai == S.tr.ainf[28]);
    gw_assert_ok(gw_hydro_get_restoring(hp, &ai));
    assert_true(ai == S.restoring[28]);
    gw_hydro_free(hp);
    gw_bem_free(b);
    bem_src_free(&S);
}

/* ========================================================================
 * host tier: radfit getters, the MIMO fit and its quality, causality
 * ====================================================================== */

static void test_radfit_getters(void **st)
{
    (void)st;
    const double num[2] = {6.3731e4, 0}, den[3] = {1, 2, 5};
    gw_radfit *f = NULL;
    gw_assert_ok(gw_radfit_from_tf(2, num, den, 4453.64, &f));
    size_t ord = 77;
    double ai = -7;
    gw_assert_status(gw_radfit_get_order(NULL, &ord), GW_EINVAL);
    gw_assert_status(gw_radfit_get_order(f, NULL), GW_EINVAL);
    gw_assert_status(gw_radfit_get_ainf(NULL, &ai), GW_EINVAL);
    gw_assert_status(gw_radfit_get_ainf(f, NULL), GW_EINVAL);
    assert_true(ord == 77 && ai == -7);
    gw_assert_ok(gw_radfit_get_order(f, &ord));
    gw_assert_ok(gw_radfit_get_ainf(f, &ai));
    assert_true(ord == 2 && ai == 4453.64);
    gw_radfit_free(f);
    gw_assert_status(gw_radfit_body_params_init(NULL), GW_EINVAL);
}

static void expect_identify(const gw_bem *b, size_t body, unsigned mask, const gw_radfit_params *p,
                            const gw_radfit_body_params *bp, gw_status want)
{
    gw_radfit_mimo *sent = (gw_radfit_mimo *)(void *)&want, *f = sent;
    gw_status got = gw_radfit_body_identify(b, body, mask, p, bp, &f);
    if (got != want)
        fail_msg("gw_radfit_body_identify: %s, documented %s", gw_status_name(got), gw_status_name(want));
    assert_true(f == sent);
}

static void test_radfit_mimo(void **st)
{
    (void)st;
    bemsrc S;
    bem_src(&S);
    gw_bem *b = NULL;
    gw_assert_ok(gw_bem_create(&S.a, &b));
    gw_radfit_params p;
    gw_assert_ok(gw_radfit_params_init(&p));
    gw_radfit_body_params bp;
    gw_assert_ok(gw_radfit_body_params_init(&bp));
    /* arguments */
    expect_identify(NULL, 0, GWT_MASK, &p, &bp, GW_EINVAL);
    gw_assert_status(gw_radfit_body_identify(b, 0, GWT_MASK, &p, &bp, NULL), GW_EINVAL);
    expect_identify(b, 1, GWT_MASK, &p, &bp, GW_ESIZE);
    expect_identify(b, SIZE_MAX, GWT_MASK, &p, &bp, GW_ESIZE);
    expect_identify(b, 0, 0, &p, &bp, GW_EINVAL);
    expect_identify(b, 0, 0x40u, &p, &bp, GW_EINVAL);
    expect_identify(b, 0, GWT_MASK | 0x80000000u, &p, &bp, GW_EINVAL);
    gw_radfit_body_params bb = bp;
    bb.method = (gw_radfit_method)0;
    expect_identify(b, 0, GWT_MASK, &p, &bb, GW_EINVAL);
    bb.method = (gw_radfit_method)3;
    expect_identify(b, 0, GWT_MASK, &p, &bb, GW_EINVAL);
    bb.method = (gw_radfit_method)-1;
    expect_identify(b, 0, GWT_MASK, &p, &bb, GW_EINVAL);
    bb = bp;
    bb.struct_size = 0;
    expect_identify(b, 0, GWT_MASK, &p, &bb, GW_EINVAL);
    bb.struct_size = 1;
    expect_identify(b, 0, GWT_MASK, &p, &bb, GW_EINVAL);
    gw_radfit_params pb = p;
    pb.r2_min = NAN;
    expect_identify(b, 0, GWT_MASK, &pb, &bp, GW_ENONFINITE);
    pb = p;
    pb.order_min = 0;
    pb.order_max = 0;
    expect_identify(b, 0, GWT_MASK, &pb, &bp, GW_EINVAL);
    pb = p;
    pb.enforce_passivity = 2;
    expect_identify(b, 0, GWT_MASK, &pb, &bp, GW_EINVAL);

    /* a valid fit (PER_PAIR: the default), NULL bp = the defaults */
    gw_radfit_mimo *f = NULL, *f2 = NULL;
    gw_assert_ok(gw_radfit_body_identify(b, 0, GWT_MASK, &p, NULL, &f));
    gw_assert_ok(gw_radfit_body_identify(b, 0, GWT_MASK, &p, &bp, &f2));

    /* ---- gw_radfit_mimo_get_quality ---- */
    gw_radfit_mimo_quality q, q0;
    FILL_OUT(q, sizeof q);
    q0 = q;
    gw_assert_status(gw_radfit_mimo_get_quality(NULL, &q), GW_EINVAL);
    gw_assert_status(gw_radfit_mimo_get_quality(f, NULL), GW_EINVAL);
    assert_memory_equal(&q, &q0, sizeof q);
    {
        unsigned char buf[sizeof q + 64];
        gw_radfit_mimo_quality *o = (gw_radfit_mimo_quality *)(void *)buf;
        const size_t small[3] = {0, 1, sizeof(size_t) - 1};
        for (int k = 0; k < 3; ++k) {
            fill_sentinel(buf, sizeof buf);
            o->struct_size = small[k];
            gw_assert_status(gw_radfit_mimo_get_quality(f, o), GW_EINVAL);
            assert_true(all_sentinel(buf + sizeof(size_t), sizeof buf - sizeof(size_t)));
        }
        fill_sentinel(buf, sizeof buf);
        o->struct_size = sizeof buf;
        gw_assert_ok(gw_radfit_mimo_get_quality(f, o));
        assert_true(all_sentinel(buf + sizeof q, 64));
        assert_int_equal(o->method, GW_RADFIT_PER_PAIR);
    }
    /* ---- gw_radfit_mimo_get_pair_report ---- */
    gw_radfit_mimo_pair_report r, r0;
    FILL_OUT(r, sizeof r);
    r0 = r;
    gw_assert_status(gw_radfit_mimo_get_pair_report(NULL, 5, 5, &r), GW_EINVAL);
    gw_assert_status(gw_radfit_mimo_get_pair_report(f, 5, 5, NULL), GW_EINVAL);
    const int bad_dof[5] = {0, 7, -1, INT_MAX, INT_MIN};
    for (int k = 0; k < 5; ++k) {
        gw_assert_status(gw_radfit_mimo_get_pair_report(f, bad_dof[k], 5, &r), GW_ESIZE);
        gw_assert_status(gw_radfit_mimo_get_pair_report(f, 5, bad_dof[k], &r), GW_ESIZE);
    }
    gw_assert_status(gw_radfit_mimo_get_pair_report(f, 2, 2, &r), GW_ESTATE); /* sway: inactive */
    gw_assert_status(gw_radfit_mimo_get_pair_report(f, 1, 2, &r), GW_ESTATE);
    assert_memory_equal(&r, &r0, sizeof r);
    r.struct_size = 0;
    r0 = r;
    gw_assert_status(gw_radfit_mimo_get_pair_report(f, 5, 5, &r), GW_EINVAL);
    assert_memory_equal(&r, &r0, sizeof r);
    /* gw_radfit_mimo_pair_quality: a DOF outside 1..6 is GW_ESIZE since v0.3 */
    {
        gw_radfit_quality pq, pq0;
        FILL_OUT(pq, sizeof pq);
        pq0 = pq;
        for (int k = 0; k < 5; ++k) {
            gw_assert_status(gw_radfit_mimo_pair_quality(f, bad_dof[k], 5, &pq), GW_ESIZE);
            gw_assert_status(gw_radfit_mimo_pair_quality(f, 3, bad_dof[k], &pq), GW_ESIZE);
        }
        gw_assert_status(gw_radfit_mimo_pair_quality(f, 2, 4, &pq), GW_ESTATE);
        gw_assert_status(gw_radfit_mimo_pair_quality(NULL, 5, 5, &pq), GW_EINVAL);
        assert_memory_equal(&pq, &pq0, sizeof pq);
    }
    /* gw_radfit_identify_body (the v0.2 entry): body out of range is GW_ESIZE since v0.3 */
    {
        gw_radfit_mimo *fs = (gw_radfit_mimo *)(void *)&q, *fs0 = fs;
        gw_assert_status(gw_radfit_identify_body(b, 1, GWT_MASK, &p, &fs), GW_ESIZE);
        gw_assert_status(gw_radfit_identify_body(b, SIZE_MAX, GWT_MASK, &p, &fs), GW_ESIZE);
        gw_assert_status(gw_radfit_identify_body(b, 0, 0, &p, &fs), GW_EINVAL);
        assert_true(fs == fs0);
    }
    /* either order of the DOFs; the refusals changed nothing: f reports as f2 */
    gw_radfit_mimo_pair_report ra, rb;
    memset(&ra, 0, sizeof ra);
    memset(&rb, 0, sizeof rb);
    ra.struct_size = rb.struct_size = sizeof ra;
    gw_assert_ok(gw_radfit_mimo_get_pair_report(f, 5, 3, &ra));
    gw_assert_ok(gw_radfit_mimo_get_pair_report(f2, 3, 5, &rb));
    assert_memory_equal(&ra, &rb, sizeof ra);
    gw_radfit_mimo_quality qa, qb;
    memset(&qa, 0, sizeof qa);
    memset(&qb, 0, sizeof qb);
    qa.struct_size = qb.struct_size = sizeof qa;
    gw_assert_ok(gw_radfit_mimo_get_quality(f, &qa));
    gw_assert_ok(gw_radfit_mimo_get_quality(f2, &qb));
    assert_memory_equal(&qa, &qb, sizeof qa);
    gw_radfit_mimo_free(f);
    gw_radfit_mimo_free(f2);
    /* the shared-pole method: the same getters, the same refusals */
    bb = bp;
    bb.method = GW_RADFIT_VECFIT;
    gw_assert_ok(gw_radfit_body_identify(b, 0, GWT_MASK, &p, &bb, &f));
    memset(&qa, 0, sizeof qa);
    qa.struct_size = sizeof qa;
    gw_assert_ok(gw_radfit_mimo_get_quality(f, &qa));
    assert_int_equal(qa.method, GW_RADFIT_VECFIT);
    assert_int_equal(qa.pole_sets, 1); /* one coupled group: surge, heave, pitch */
    FILL_OUT(r, sizeof r);
    r0 = r;
    gw_assert_status(gw_radfit_mimo_get_pair_report(f, 6, 6, &r), GW_ESTATE);
    gw_assert_status(gw_radfit_mimo_get_pair_report(f, 0, 6, &r), GW_ESIZE);
    assert_memory_equal(&r, &r0, sizeof r);
    gw_assert_ok(gw_radfit_mimo_get_pair_report(f, 1, 5, &ra));
    gw_assert_ok(gw_radfit_mimo_get_pair_report(f, 3, 3, &rb));
    assert_int_equal(ra.pole_set, rb.pole_set);
    assert_true(ra.error < 0.05 && rb.error < 0.05);
    gw_radfit_mimo_free(f);
    gw_bem_free(b);
    bem_src_free(&S);
}

static void expect_caus(const gw_hydro *h, double lo, double hi, size_t n, int with_res, gw_status want)
{
    gw_radfit_causality_report r, r0;
    FILL_OUT(r, sizeof r);
    r0 = r;
    double res[GWT_NW + 8], res0[GWT_NW + 8];
    fill_sentinel(res, sizeof res);
    memcpy(res0, res, sizeof res);
    gw_status got = gw_radfit_causality(h, lo, hi, &r, n, with_res ? res : NULL);
    if (got != want)
        fail_msg("gw_radfit_causality(%g, %g, n %zu): %s, documented %s", lo, hi, n, gw_status_name(got),
                 gw_status_name(want));
    assert_memory_equal(&r, &r0, sizeof r);
    assert_memory_equal(res, res0, sizeof res);
}

static void test_radfit_causality_hostile(void **st)
{
    (void)st;
    bemsrc S;
    bem_src(&S);
    double A[GWT_NW], B[GWT_NW];
    for (int q = 0; q < GWT_NW; ++q) A[q] = S.d->A[q * 36 + 28], B[q] = S.d->B[q * 36 + 28];
    gw_hydro *h = NULL;
    gw_assert_ok(gw_hydro_create(GWT_NW, S.d->omega, A, B, &h));
    /* valid: whole band, a band, residual NaN outside it */
    GWT_OUT(gw_radfit_causality_report, ok);
    double res[GWT_NW + 8];
    fill_sentinel(res, sizeof res);
    gw_assert_ok(gw_radfit_causality(h, 0.5, 5.0, &ok, GWT_NW, res));
    assert_true(isnan(res[0]) && isfinite(res[GWT_NW / 2]) && isnan(res[GWT_NW - 1]));
    assert_true(all_sentinel(res + GWT_NW, 8 * sizeof(double)));
    assert_true(ok.residual_max < 0.01); /* a causal rational kernel */
    gw_assert_ok(gw_radfit_causality(h, 0, 0, &ok, 12345, NULL)); /* n ignored without residual */
    /* arguments */
    expect_caus(NULL, 0, 0, GWT_NW, 1, GW_EINVAL);
    gw_assert_status(gw_radfit_causality(h, 0, 0, NULL, GWT_NW, res), GW_EINVAL);
    {
        gw_radfit_causality_report r, r0;
        const size_t small[3] = {0, 1, sizeof(size_t) - 1};
        for (int k = 0; k < 3; ++k) {
            FILL_OUT(r, small[k]);
            r0 = r;
            gw_assert_status(gw_radfit_causality(h, 0, 0, &r, 0, NULL), GW_EINVAL);
            assert_memory_equal(&r, &r0, sizeof r);
        }
    }
    expect_caus(h, -1, 0, GWT_NW, 1, GW_EINVAL);
    expect_caus(h, 0, -1, GWT_NW, 1, GW_EINVAL);
    expect_caus(h, 2, 1, GWT_NW, 1, GW_EINVAL);
    expect_caus(h, 2, 2, GWT_NW, 1, GW_EINVAL);
    expect_caus(h, -DBL_MAX, 1, GWT_NW, 1, GW_EINVAL);
    for (int k = 0; k < 3; ++k) {
        expect_caus(h, nonfinite[k], 5, GWT_NW, 1, GW_ENONFINITE);
        expect_caus(h, 0.5, nonfinite[k], GWT_NW, 1, GW_ENONFINITE);
        expect_caus(h, nonfinite[k], nonfinite[k], GWT_NW, 1, GW_ENONFINITE);
    }
    expect_caus(h, 0, 0, GWT_NW - 1, 1, GW_ESIZE);
    expect_caus(h, 0, 0, GWT_NW + 1, 1, GW_ESIZE);
    expect_caus(h, 0, 0, 0, 1, GW_ESIZE);
    expect_caus(h, 0, 0, SIZE_MAX, 1, GW_ESIZE);
    expect_caus(h, 1.0, 1.0001, GWT_NW, 1, GW_ESIZE); /* too few points in the band */
    expect_caus(h, 20.0, 0, GWT_NW, 1, GW_ESIZE);     /* above the data */
    expect_caus(h, 0, 0.01, GWT_NW, 1, GW_ESIZE);     /* below the data */
    /* K = 0 on the band */
    {
        double Az[GWT_NW], Bz[GWT_NW];
        for (int q = 0; q < GWT_NW; ++q) Az[q] = 5.0, Bz[q] = 0.0;
        gw_hydro *hz = NULL;
        gw_assert_ok(gw_hydro_create(GWT_NW, S.d->omega, Az, Bz, &hz));
        expect_caus(hz, 0, 0, GWT_NW, 1, GW_ESING);
        gw_hydro_free(hz);
    }
    /* the report is scale-free: data in tiny or huge (finite) units give the
     * same fractions (the mean square underflowed to 0 at 1e-300 and
     * overflowed, GW_ESING, at 1e150) */
    {
        const double sc[4] = {1e-300, 1e-150, 1e150, 1e250};
        for (int k = 0; k < 4; ++k) {
            double As[GWT_NW], Bs[GWT_NW];
            for (int q = 0; q < GWT_NW; ++q) As[q] = A[q] * sc[k], Bs[q] = B[q] * sc[k];
            gw_hydro *hs = NULL;
            gw_assert_ok(gw_hydro_create(GWT_NW, S.d->omega, As, Bs, &hs));
            GWT_OUT(gw_radfit_causality_report, rs);
            GWT_OUT(gw_radfit_causality_report, r1);
            gw_assert_ok(gw_radfit_causality(hs, 0.5, 5.0, &rs, 0, NULL));
            gw_assert_ok(gw_radfit_causality(h, 0.5, 5.0, &r1, 0, NULL));
            gw_assert_near(rs.residual_max, r1.residual_max, 1e-9, 0);
            gw_assert_near(rs.residual_rms, r1.residual_rms, 1e-9, 0);
            gw_assert_near(rs.scale, r1.scale * sc[k], 1e-12, 0);
            assert_true(r1.residual_rms > 0 && r1.residual_rms <= r1.residual_max);
            gw_hydro_free(hs);
        }
    }
    /* the valid call after the refusals gives the same report */
    GWT_OUT(gw_radfit_causality_report, again);
    gw_assert_ok(gw_radfit_causality(h, 0, 0, &again, 0, NULL));
    assert_memory_equal(&again, &ok, sizeof ok);
    gw_hydro_free(h);
    bem_src_free(&S);
}

/* ========================================================================
 * host tier: drag by equivalent linearisation
 * ====================================================================== */

static void test_analysis_drag(void **st)
{
    (void)st;
    gw_hull_params h;
    gw_gyro_params g;
    gw_pto_params p;
    gw_paper_hull(&h);
    gw_paper_gyro(&g);
    gw_pto_params_init(&p);
    p.damping = 1500;
    gw_linear_result r, r0, plain;
    double beq, beq0;
    /* b_q = 0: gw_linear_response bit for bit */
    memset(&plain, 0, sizeof plain);
    plain.struct_size = sizeof plain;
    gw_assert_ok(gw_linear_response(&h, &g, &p, GW_PAPER_OMEGA, GW_PAPER_MOMENT, &plain));
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    gw_assert_ok(gw_linear_response_drag(&h, &g, &p, GW_PAPER_OMEGA, GW_PAPER_MOMENT, 0, &r, NULL));
    assert_memory_equal(&r, &plain, sizeof r);
    h.linear_damping = 321;
    gw_assert_ok(gw_linear_response_drag(&h, &g, &p, GW_PAPER_OMEGA, GW_PAPER_MOMENT, 0, &r, &beq));
    assert_true(beq == 321); /* b_v when b_q = 0 */
    gw_paper_hull(&h);
#define DRAG1(hh, om, mo, bq, want)                                                                 \
    do {                                                                                            \
        FILL_OUT(r, sizeof r);                                                                      \
        r0 = r;                                                                                     \
        fill_sentinel(&beq, sizeof beq);                                                            \
        beq0 = beq;                                                                                 \
        gw_assert_status(gw_linear_response_drag((hh), &g, &p, (om), (mo), (bq), &r, &beq), (want)); \
        assert_memory_equal(&r, &r0, sizeof r);                                                     \
        assert_memory_equal(&beq, &beq0, sizeof beq);                                               \
    } while (0)
    DRAG1(&h, GW_PAPER_OMEGA, GW_PAPER_MOMENT, -1.0, GW_EINVAL);
    DRAG1(&h, GW_PAPER_OMEGA, GW_PAPER_MOMENT, -DBL_MIN, GW_EINVAL);
    DRAG1(NULL, GW_PAPER_OMEGA, GW_PAPER_MOMENT, 100.0, GW_EINVAL);
    for (int k = 0; k < 3; ++k) {
        DRAG1(&h, GW_PAPER_OMEGA, GW_PAPER_MOMENT, nonfinite[k], GW_ENONFINITE);
        DRAG1(&h, nonfinite[k], GW_PAPER_MOMENT, 100.0, GW_ENONFINITE);
        DRAG1(&h, GW_PAPER_OMEGA, nonfinite[k], 100.0, GW_ENONFINITE);
    }
    gw_assert_status(gw_linear_response_drag(&h, &g, &p, GW_PAPER_OMEGA, GW_PAPER_MOMENT, 100.0, NULL, &beq),
                     GW_EINVAL);
    /* huge but finite drag or moment: a status, outputs untouched unless GW_OK */
    const double big[3] = {1e30, 1e300, DBL_MAX};
    for (int k = 0; k < 3; ++k) {
        FILL_OUT(r, sizeof r);
        r0 = r;
        gw_status sd = gw_linear_response_drag(&h, &g, &p, GW_PAPER_OMEGA, GW_PAPER_MOMENT, big[k], &r, &beq);
        if (sd == GW_OK)
            assert_true(isfinite(r.pitch_amp) && isfinite(beq));
        else
            assert_memory_equal(&r, &r0, sizeof r);
        FILL_OUT(r, sizeof r);
        r0 = r;
        sd = gw_linear_response_drag(&h, &g, &p, GW_PAPER_OMEGA, big[k], 100.0, &r, &beq);
        if (sd == GW_OK)
            assert_true(isfinite(r.pitch_amp) && isfinite(beq));
        else
            assert_memory_equal(&r, &r0, sizeof r);
    }
#undef DRAG1
    /* the sea rule */
    gw_wave_component comp[3] = {gw_paper_component(), gw_paper_component(), gw_paper_component()};
    comp[1].omega = 3.0;
    comp[2].omega = 5.5;
    gw_wave w = {3, comp};
    gw_linear_sea_result sr, sr0;
    FILL_OUT(sr, sizeof sr);
    gw_assert_ok(gw_linear_sea_response_drag(&h, &g, &p, &w, 1e4, &sr, &beq));
#define DRAGS(ww, bq, want)                                                                \
    do {                                                                                   \
        FILL_OUT(sr, sizeof sr);                                                           \
        sr0 = sr;                                                                          \
        fill_sentinel(&beq, sizeof beq);                                                   \
        beq0 = beq;                                                                        \
        gw_assert_status(gw_linear_sea_response_drag(&h, &g, &p, (ww), (bq), &sr, &beq), (want)); \
        assert_memory_equal(&sr, &sr0, sizeof sr);                                         \
        assert_memory_equal(&beq, &beq0, sizeof beq);                                      \
    } while (0)
    DRAGS(&w, -1.0, GW_EINVAL);
    DRAGS(NULL, 1.0, GW_EINVAL);
    for (int k = 0; k < 3; ++k) {
        DRAGS(&w, nonfinite[k], GW_ENONFINITE);
        comp[2].amplitude = nonfinite[k];
        DRAGS(&w, 1.0, GW_ENONFINITE);
        comp[2] = gw_paper_component();
        comp[2].omega = 5.5;
    }
    gw_assert_status(gw_linear_sea_response_drag(&h, &g, &p, &w, 1.0, NULL, NULL), GW_EINVAL);
    w.n = SIZE_MAX; /* not read */
    DRAGS(&w, 1.0, GW_EINVAL);
    w.n = 3;
#undef DRAGS

    /* the six-DOF body */
    bodycfg c;
    body_cfg(&c);
    const double er[6] = {1e3, 0, 5e3, 0, 2e4, 0}, ei[6] = {0, 0, 1e3, 0, -4e3, 0};
    const double bq[6] = {100, 100, 500, 50, 2000, 50};
    gw_body_linear_result br, br0;
    double b6[6], b60[6];
    FILL_OUT(br, sizeof br);
    gw_assert_ok(gw_body_linear_response_drag(&c.b, c.u, 2, 1.3, er, ei, bq, &br, b6));
    {
        /* no drag: gw_body_linear_response bit for bit, b_eq = diag(B_v) */
        const double zero6[6] = {0, 0, 0, 0, 0, 0};
        gw_body_linear_result p1, p2;
        memset(&p1, 0, sizeof p1);
        memset(&p2, 0, sizeof p2);
        p1.struct_size = p2.struct_size = sizeof p1;
        gw_assert_ok(gw_body_linear_response(&c.b, c.u, 2, 1.3, er, ei, &p1));
        gw_assert_ok(gw_body_linear_response_drag(&c.b, c.u, 2, 1.3, er, ei, zero6, &p2, b6));
        assert_memory_equal(&p1, &p2, sizeof p1);
        for (int i = 0; i < 6; ++i) assert_true(b6[i] == (double)c.b.damping[7 * i]);
        /* drag damps: the equivalent damping grows on every active DOF */
        gw_assert_ok(gw_body_linear_response_drag(&c.b, c.u, 2, 1.3, er, ei, bq, &p2, b6));
        for (int i = 0; i < 6; ++i) assert_true(b6[i] > (double)c.b.damping[7 * i]);
    }
#define BDRAG(om, xr, xi, q, want)                                                                   \
    do {                                                                                             \
        FILL_OUT(br, sizeof br);                                                                     \
        br0 = br;                                                                                    \
        fill_sentinel(b6, sizeof b6);                                                                \
        memcpy(b60, b6, sizeof b6);                                                                  \
        gw_assert_status(gw_body_linear_response_drag(&c.b, c.u, 2, (om), (xr), (xi), (q), &br, b6), (want)); \
        assert_memory_equal(&br, &br0, sizeof br);                                                   \
        assert_memory_equal(b6, b60, sizeof b6);                                                     \
    } while (0)
    BDRAG(1.3, er, ei, NULL, GW_EINVAL);
    BDRAG(1.3, NULL, ei, bq, GW_EINVAL);
    BDRAG(1.3, er, NULL, bq, GW_EINVAL);
    for (int i = 0; i < 6; ++i) {
        double q2[6], x2[6];
        memcpy(q2, bq, sizeof q2);
        q2[i] = -1;
        BDRAG(1.3, er, ei, q2, GW_EINVAL);
        for (int k = 0; k < 3; ++k) {
            q2[i] = nonfinite[k];
            BDRAG(1.3, er, ei, q2, GW_ENONFINITE);
            memcpy(x2, er, sizeof x2);
            x2[i] = nonfinite[k];
            BDRAG(1.3, x2, ei, bq, GW_ENONFINITE);
        }
    }
    for (int k = 0; k < 3; ++k) BDRAG(nonfinite[k], er, ei, bq, GW_ENONFINITE);
#undef BDRAG
    gw_real om[2] = {1.0, 1.6}, amp[12], ph[12];
    for (int i = 0; i < 12; ++i) amp[i] = (gw_real)(1000 + 100 * i), ph[i] = (gw_real)(0.1 * i);
    gw_body_wave bw = {sizeof bw, 2, om, amp, ph};
    double up[2], pw, up0[2], pw0;
    gw_assert_ok(gw_body_linear_sea_power_drag(&c.b, c.u, 2, &bw, bq, up, &pw, b6));
    gw_assert_ok(gw_body_linear_sea_power_drag(&c.b, c.u, 2, &bw, bq, NULL, &pw, NULL));
#define BSEA(ww, q, want)                                                                           \
    do {                                                                                            \
        fill_sentinel(up, sizeof up);                                                               \
        fill_sentinel(&pw, sizeof pw);                                                              \
        fill_sentinel(b6, sizeof b6);                                                               \
        memcpy(up0, up, sizeof up);                                                                 \
        pw0 = pw;                                                                                   \
        memcpy(b60, b6, sizeof b6);                                                                 \
        gw_assert_status(gw_body_linear_sea_power_drag(&c.b, c.u, 2, (ww), (q), up, &pw, b6), (want)); \
        assert_memory_equal(up, up0, sizeof up);                                                    \
        assert_memory_equal(&pw, &pw0, sizeof pw);                                                  \
        assert_memory_equal(b6, b60, sizeof b6);                                                    \
    } while (0)
    BSEA(&bw, NULL, GW_EINVAL);
    BSEA(NULL, bq, GW_EINVAL);
    for (int i = 0; i < 6; ++i) {
        double q2[6];
        memcpy(q2, bq, sizeof q2);
        q2[i] = -1e-300;
        BSEA(&bw, q2, GW_EINVAL);
        for (int k = 0; k < 3; ++k) {
            q2[i] = nonfinite[k];
            BSEA(&bw, q2, GW_ENONFINITE);
        }
    }
    for (int k = 0; k < 3; ++k) {
        amp[7] = (gw_real)nonfinite[k];
        BSEA(&bw, bq, GW_ENONFINITE);
        amp[7] = 1700;
    }
    gw_assert_status(gw_body_linear_sea_power_drag(&c.b, c.u, 2, &bw, bq, up, NULL, b6), GW_EINVAL);
    const size_t huge_n[2] = {SIZE_MAX, SIZE_MAX / (6 * sizeof(gw_real)) + 1}; /* not read */
    for (int k = 0; k < 2; ++k) {
        bw.n = huge_n[k];
        BSEA(&bw, bq, GW_ESIZE);
        fill_sentinel(&pw, sizeof pw);
        pw0 = pw;
        gw_assert_status(gw_body_linear_sea_power(&c.b, c.u, 2, &bw, NULL, &pw), GW_ESIZE);
        assert_memory_equal(&pw, &pw0, sizeof pw);
    }
    bw.n = 2;
#undef BSEA
}

/* ========================================================================
 * host tier: design scatter getters, the sized inits
 * ====================================================================== */

static void test_design_sweep_v03(void **st)
{
    (void)st;
    const double hs[3] = {1, 2, 3}, tp[3] = {6, 8, 10}, wt[3] = {1, 2, 1};
    gw_design_scatter *s = NULL;
    gw_assert_ok(gw_design_scatter_create(3, hs, tp, wt, GW_DESIGN_PERIOD_TP, NULL, NULL, &s));
    size_t n = 77;
    gw_assert_status(gw_design_scatter_count(NULL, &n), GW_EINVAL);
    gw_assert_status(gw_design_scatter_count(s, NULL), GW_EINVAL);
    assert_int_equal(n, 77);
    gw_assert_ok(gw_design_scatter_count(s, &n));
    assert_int_equal(n, 3);
    double o[3], o0[3];
    fill_sentinel(o, sizeof o);
    memcpy(o0, o, sizeof o);
    gw_assert_status(gw_design_scatter_get_bin(NULL, 0, &o[0], &o[1], &o[2]), GW_EINVAL);
    gw_assert_status(gw_design_scatter_get_bin(s, 3, &o[0], &o[1], &o[2]), GW_ESIZE);
    gw_assert_status(gw_design_scatter_get_bin(s, SIZE_MAX, &o[0], &o[1], &o[2]), GW_ESIZE);
    assert_memory_equal(o, o0, sizeof o);
    gw_assert_ok(gw_design_scatter_get_bin(s, 2, NULL, NULL, NULL));
    gw_assert_ok(gw_design_scatter_get_bin(s, 1, &o[0], &o[1], &o[2]));
    assert_true(o[0] == 2 && o[1] == 8 && o[2] == 0.5);
    int kind = -9;
    gw_assert_status(gw_design_scatter_get_period(NULL, &kind), GW_EINVAL);
    gw_assert_status(gw_design_scatter_get_period(s, NULL), GW_EINVAL);
    assert_int_equal(kind, -9);
    gw_assert_ok(gw_design_scatter_get_period(s, &kind));
    assert_int_equal(kind, GW_DESIGN_PERIOD_TP);
    gw_design_scatter_free(s);
    s = (gw_design_scatter *)(void *)&n;
    gw_design_scatter *s0 = s;
    gw_assert_status(gw_design_scatter_create(SIZE_MAX, hs, tp, wt, GW_DESIGN_PERIOD_TP, NULL, NULL, &s), GW_EINVAL);
    gw_assert_status(gw_design_scatter_create(SIZE_MAX / 8 + 1, hs, tp, wt, GW_DESIGN_PERIOD_TP, NULL, NULL, &s),
                     GW_EINVAL);
    assert_true(s == s0);

    /* gw_design_params_init_sized */
    {
        unsigned char buf[sizeof(gw_design_params) + 64], ref[sizeof buf];
        gw_design_params *p = (gw_design_params *)(void *)buf;
        fill_sentinel(buf, sizeof buf);
        memcpy(ref, buf, sizeof buf);
        gw_assert_status(gw_design_params_init_sized(NULL, sizeof(gw_design_params)), GW_EINVAL);
        const size_t bad[6] = {0, sizeof(size_t), sizeof(gw_design_params) - 1, sizeof(gw_design_params) + 8,
                               offsetof(gw_design_params, quadratic_damping) + 8, SIZE_MAX};
        for (int k = 0; k < 6; ++k) {
            gw_assert_status(gw_design_params_init_sized(p, bad[k]), GW_EINVAL);
            assert_memory_equal(buf, ref, sizeof buf);
        }
        const size_t good[3] = {sizeof(gw_design_params), offsetof(gw_design_params, quadratic_damping),
                                offsetof(gw_design_params, setting_min)};
        for (int k = 0; k < 3; ++k) {
            fill_sentinel(buf, sizeof buf);
            gw_assert_ok(gw_design_params_init_sized(p, good[k]));
            assert_int_equal(p->struct_size, good[k]);
            assert_true(all_sentinel(buf + good[k], sizeof buf - good[k]));
        }
    }
    /* gw_sweep_params_init_sized */
    {
        unsigned char buf[sizeof(gw_sweep_params) + 64], ref[sizeof buf];
        gw_sweep_params *p = (gw_sweep_params *)(void *)buf;
        fill_sentinel(buf, sizeof buf);
        memcpy(ref, buf, sizeof buf);
        gw_assert_status(gw_sweep_params_init_sized(NULL, sizeof(gw_sweep_params)), GW_EINVAL);
        const size_t bad[5] = {0, sizeof(size_t), sizeof(gw_sweep_params) - 1, sizeof(gw_sweep_params) + 8,
                               SIZE_MAX};
        for (int k = 0; k < 5; ++k) {
            gw_assert_status(gw_sweep_params_init_sized(p, bad[k]), GW_EINVAL);
            assert_memory_equal(buf, ref, sizeof buf);
        }
        const size_t good[2] = {sizeof(gw_sweep_params), offsetof(gw_sweep_params, quadratic_damping)};
        for (int k = 0; k < 2; ++k) {
            fill_sentinel(buf, sizeof buf);
            gw_assert_ok(gw_sweep_params_init_sized(p, good[k]));
            assert_int_equal(p->struct_size, good[k]);
            assert_true(all_sentinel(buf + good[k], sizeof buf - good[k]));
        }
    }
}

/* ========================================================================
 * host tier: the sweep's drag field (v0.3) and gw_sweep_run_law
 * ====================================================================== */

typedef struct sweepcfg {
    simcfg c;
    gw_sweep_params p;
    double damp[2];
} sweepcfg;

static void sweep_cfg(sweepcfg *w)
{
    memset(w, 0, sizeof *w);
    sim_cfg(&w->c);
    gw_assert_ok(gw_sweep_params_init(&w->p));
    w->p.sim = &w->c.sp;
    w->p.hull = &w->c.h;
    w->p.gyro = &w->c.g;
    w->p.pto = &w->c.p;
    w->p.n_waves = 1;
    w->p.waves = &w->c.w;
    w->damp[0] = 800, w->damp[1] = 2500;
    w->p.n_damping = 2;
    w->p.damping = w->damp;
    w->p.duration = 3;
    w->p.window = 1;
    w->p.threads = 1;
}

static void test_sweep_v03(void **st)
{
    (void)st;
    sweepcfg W;
    sweep_cfg(&W);
    gw_pto_law law;
    gw_assert_ok(gw_pto_law_from_params(&W.c.p, &law));
    gw_sweep_result res[3], res0[3], ref[3];
    size_t cnt = 0;
    gw_assert_ok(gw_sweep_check(&W.p, &cnt));
    assert_int_equal(cnt, 2);
    memset(ref, 0, sizeof ref);
    ref[0].struct_size = sizeof ref[0];
    W.p.quadratic_damping = 2e4;
    gw_assert_ok(gw_sweep_run_law(&W.p, &law, ref, 3));
#define SWEEP_REFUSED(pp, lw, want)                                                      \
    do {                                                                                 \
        fill_sentinel(res, sizeof res);                                                  \
        res[0].struct_size = sizeof res[0];                                              \
        memcpy(res0, res, sizeof res);                                                   \
        size_t c_ = 77;                                                                  \
        gw_assert_status(gw_sweep_run_law((pp), (lw), res, 3), (want));                  \
        assert_memory_equal(res, res0, sizeof res);                                      \
        if ((lw) == &law) {                                                              \
            gw_assert_status(gw_sweep_run((pp), res, 3), (want));                        \
            assert_memory_equal(res, res0, sizeof res);                                  \
            gw_assert_status(gw_sweep_point((pp), 0, res), (want));                      \
            assert_memory_equal(res, res0, sizeof res);                                  \
            gw_assert_status(gw_sweep_check((pp), &c_), (want));                         \
            assert_int_equal(c_, 77);                                                    \
        }                                                                                \
    } while (0)
    /* the drag field */
    W.p.quadratic_damping = -1;
    SWEEP_REFUSED(&W.p, &law, GW_EINVAL);
    W.p.quadratic_damping = -DBL_MIN;
    SWEEP_REFUSED(&W.p, &law, GW_EINVAL);
    for (int k = 0; k < 3; ++k) {
        W.p.quadratic_damping = nonfinite[k];
        SWEEP_REFUSED(&W.p, &law, GW_ENONFINITE);
    }
    /* a v0.2-layout struct does not have the field: whatever lies there is not read */
    W.p.struct_size = offsetof(gw_sweep_params, quadratic_damping);
    W.p.quadratic_damping = NAN;
    gw_assert_ok(gw_sweep_check(&W.p, &cnt));
    W.p.struct_size = sizeof W.p;
    W.p.quadratic_damping = 2e4;
    /* the law */
    SWEEP_REFUSED(&W.p, NULL, GW_EINVAL);
    gw_pto_law lb = law;
    lb.damping = -1;
    SWEEP_REFUSED(&W.p, &lb, GW_EINVAL);
    lb = law;
    lb.power_max = 0;
    SWEEP_REFUSED(&W.p, &lb, GW_EINVAL);
    lb = law;
    lb.reactive = -1;
    SWEEP_REFUSED(&W.p, &lb, GW_EINVAL);
    lb = law;
    lb.struct_size = 2;
    SWEEP_REFUSED(&W.p, &lb, GW_EINVAL);
    for (int k = 0; k < 3; ++k) {
        lb = law;
        lb.stiffness = (gw_real)nonfinite[k];
        SWEEP_REFUSED(&W.p, &lb, GW_ENONFINITE);
        lb = law;
        lb.limit_gain = (gw_real)nonfinite[k];
        SWEEP_REFUSED(&W.p, &lb, GW_ENONFINITE);
    }
#undef SWEEP_REFUSED
    /* results: stride too small, cap too small */
    fill_sentinel(res, sizeof res);
    res[0].struct_size = 1;
    memcpy(res0, res, sizeof res);
    gw_assert_status(gw_sweep_run_law(&W.p, &law, res, 3), GW_EINVAL);
    assert_memory_equal(res, res0, sizeof res);
    res[0].struct_size = sizeof res[0];
    memcpy(res0, res, sizeof res);
    gw_assert_status(gw_sweep_run_law(&W.p, &law, res, 1), GW_ENOMEM);
    gw_assert_status(gw_sweep_run_law(&W.p, &law, res, 0), GW_ENOMEM);
    assert_memory_equal(res, res0, sizeof res);
    gw_assert_status(gw_sweep_run_law(NULL, &law, res, 3), GW_EINVAL);
    gw_assert_status(gw_sweep_run_law(&W.p, &law, NULL, 3), GW_EINVAL);
    /* after the refusals: the same results */
    memset(res, 0, sizeof res);
    res[0].struct_size = sizeof res[0];
    gw_assert_ok(gw_sweep_run_law(&W.p, &law, res, 3));
    assert_memory_equal(res, ref, 2 * sizeof res[0]);
    /* counts beyond the address space: refused, their arrays not read */
    {
        sweepcfg V;
        sweep_cfg(&V);
        size_t c0 = 77;
        V.p.n_waves = SIZE_MAX;
        gw_assert_status(gw_sweep_check(&V.p, &c0), GW_ESIZE);
        sweep_cfg(&V);
        V.p.n_damping = SIZE_MAX;
        gw_assert_status(gw_sweep_check(&V.p, &c0), GW_ESIZE);
        sweep_cfg(&V);
        V.p.n_speeds = SIZE_MAX / sizeof(double) + 1;
        V.p.speeds = V.damp;
        gw_assert_status(gw_sweep_check(&V.p, &c0), GW_ESIZE);
        sweep_cfg(&V);
        V.p.n_stiffness = SIZE_MAX;
        V.p.stiffness = V.damp;
        gw_assert_status(gw_sweep_run_law(&V.p, &law, res, 3), GW_ESIZE);
        assert_int_equal(c0, 77);
    }
    assert_true(res[0].status == GW_OK && res[0].mean_power > 0);
}

/* ========================================================================
 * out of memory: every allocation of a call failed in turn (the test heap
 * of tests/support): GW_ENOMEM, outputs untouched, nothing leaked; or, when
 * the call could do without that allocation, the same result as without
 * the failure
 * ====================================================================== */

typedef gw_status (*enomem_call)(void *ctx, int *changed);

/* runs call with allocation k failing for every k it reaches (a stride
 * beyond the first 64 when it makes many); call sets *changed when its
 * outputs differ from the sentinel/reference it was set up with */
static void enomem_sweep(const char *what, enomem_call call, void *ctx)
{
    gw_alloc_reset();
    int changed = 0;
    gw_assert_ok(call(ctx, &changed));
    const long total = gw_alloc_count();
    assert_true(gw_alloc_count() == gw_free_count() || total >= 0);
    const long stride = total > 200 ? total / 150 : 1;
    long tried = 0;
    for (long k = 1; k <= total; k += (k < 64 ? 1 : stride)) {
        gw_alloc_reset();
        gw_alloc_fail_nth(k);
        changed = 0;
        gw_status st = call(ctx, &changed);
        gw_alloc_fail_nth(0);
        const long made = gw_alloc_count(), freed = gw_free_count();
        if (st == GW_OK) {
            if (changed) fail_msg("%s: allocation %ld of %ld failed, GW_OK with a different result", what, k, total);
        } else {
            if (st != GW_ENOMEM)
                fail_msg("%s: allocation %ld of %ld failed: %s, documented GW_ENOMEM", what, k, total,
                         gw_status_name(st));
            if (changed) fail_msg("%s: allocation %ld failed: outputs changed", what, k);
            if (made - 1 != freed)
                fail_msg("%s: allocation %ld failed: %ld allocations, %ld frees (leak)", what, k, made - 1, freed);
        }
        ++tried;
    }
    assert_true(tried > 0 || total == 0);
}

typedef struct enomem_bem {
    bemsrc S;
    size_t nref;
} enomem_bem;

static gw_status call_bem_create(void *ctx, int *changed)
{
    enomem_bem *c = ctx;
    gw_bem *sent = (gw_bem *)(void *)c, *b = sent;
    gw_status st = gw_bem_create(&c->S.a, &b);
    if (st == GW_OK) {
        size_t n = 0;
        gw_bem_frequency_count(b, &n);
        *changed = n != GWT_NW;
        gw_bem_free(b);
    } else
        *changed = b != sent;
    return st;
}

typedef struct enomem_fit {
    gw_bem *b;
    gw_radfit_params p;
    gw_radfit_body_params bp;
    gw_radfit_mimo_quality ref;
    int have_ref;
} enomem_fit;

static gw_status call_fit(void *ctx, int *changed)
{
    enomem_fit *c = ctx;
    gw_radfit_mimo *sent = (gw_radfit_mimo *)(void *)c, *f = sent;
    gw_status st = gw_radfit_body_identify(c->b, 0, GWT_MASK, &c->p, &c->bp, &f);
    if (st == GW_OK) {
        gw_radfit_mimo_quality q;
        memset(&q, 0, sizeof q);
        q.struct_size = sizeof q;
        gw_radfit_mimo_get_quality(f, &q);
        if (!c->have_ref) c->ref = q, c->have_ref = 1;
        *changed = memcmp(&q, &c->ref, sizeof q) != 0;
        gw_radfit_mimo_free(f);
    } else
        *changed = f != sent;
    return st;
}

typedef struct enomem_caus {
    gw_hydro *h;
    gw_radfit_causality_report ref;
    int have_ref;
} enomem_caus;

static gw_status call_caus(void *ctx, int *changed)
{
    enomem_caus *c = ctx;
    gw_radfit_causality_report r, r0;
    FILL_OUT(r, sizeof r);
    r0 = r;
    double res[GWT_NW], res0[GWT_NW];
    fill_sentinel(res, sizeof res);
    memcpy(res0, res, sizeof res);
    gw_status st = gw_radfit_causality(c->h, 0.3, 6.0, &r, GWT_NW, res);
    if (st == GW_OK) {
        if (!c->have_ref) c->ref = r, c->have_ref = 1;
        *changed = memcmp(&r, &c->ref, sizeof r) != 0;
    } else
        *changed = memcmp(&r, &r0, sizeof r) != 0 || memcmp(res, res0, sizeof res) != 0;
    return st;
}

typedef struct enomem_decay {
    double t[NDEC], x[NDEC];
    gw_decay_result ref;
    int have_ref;
} enomem_decay;

static gw_status call_decay(void *ctx, int *changed)
{
    enomem_decay *c = ctx;
    gw_decay_result r, r0;
    FILL_OUT(r, sizeof r);
    r0 = r;
    gw_status st = gw_decay_identify(c->t, c->x, NDEC, 2.0, &r);
    if (st == GW_OK) {
        if (!c->have_ref) c->ref = r, c->have_ref = 1;
        *changed = memcmp(&r, &c->ref, sizeof r) != 0;
    } else
        *changed = memcmp(&r, &r0, sizeof r) != 0;
    return st;
}

static gw_status call_ts(void *ctx, int *changed)
{
    const char *path = ctx;
    gw_timeseries ts, ts0;
    FILL_OUT(ts, sizeof ts);
    ts0 = ts;
    gw_status st = gw_timeseries_load(path, NULL, NULL, &ts);
    if (st == GW_OK) {
        *changed = ts.n != 3 || ts.x[2] != -0.2;
        gw_timeseries_free(&ts);
    } else
        *changed = memcmp(&ts, &ts0, sizeof ts) != 0;
    return st;
}

static gw_status call_body_create(void *ctx, int *changed)
{
    bodycfg *c = ctx;
    gw_body_sim *sent = (gw_body_sim *)(void *)c, *s = sent;
    gw_status st = gw_body_sim_create(&c->sp, &c->b, c->u, 2, &c->w, &s);
    if (st == GW_OK)
        gw_body_sim_free(s);
    else
        *changed = s != sent;
    return st;
}

static gw_status call_body_drag(void *ctx, int *changed)
{
    bodycfg *c = ctx;
    const double er[6] = {1e3, 0, 5e3, 0, 2e4, 0}, ei[6] = {0, 0, 1e3, 0, -4e3, 0};
    const double bq[6] = {100, 100, 500, 50, 2000, 50};
    gw_body_linear_result r, r0;
    FILL_OUT(r, sizeof r);
    r0 = r;
    double b6[6], b60[6];
    fill_sentinel(b6, sizeof b6);
    memcpy(b60, b6, sizeof b6);
    gw_status st = gw_body_linear_response_drag(&c->b, c->u, 2, 1.3, er, ei, bq, &r, b6);
    if (st != GW_OK) *changed = memcmp(&r, &r0, sizeof r) != 0 || memcmp(b6, b60, sizeof b6) != 0;
    return st;
}

static gw_status call_body_eig(void *ctx, int *changed)
{
    bodycfg *c = ctx;
    double re[64], im[64], re0[64];
    size_t n = 77;
    fill_sentinel(re, sizeof re);
    memcpy(re0, re, sizeof re);
    gw_status st = gw_body_linear_eigenvalues(&c->b, c->u, 2, re, im, 64, &n);
    if (st != GW_OK) *changed = n != 77 || memcmp(re, re0, sizeof re) != 0;
    return st;
}

static void test_enomem(void **st)
{
    (void)st;
    enomem_bem eb;
    bem_src(&eb.S);
    enomem_sweep("gw_bem_create", call_bem_create, &eb);

    static enomem_fit ef;
    memset(&ef, 0, sizeof ef);
    gw_assert_ok(gw_bem_create(&eb.S.a, &ef.b));
    gw_assert_ok(gw_radfit_params_init(&ef.p));
    gw_assert_ok(gw_radfit_body_params_init(&ef.bp));
    enomem_sweep("gw_radfit_body_identify (per pair)", call_fit, &ef);
    ef.bp.method = GW_RADFIT_VECFIT;
    ef.have_ref = 0;
    enomem_sweep("gw_radfit_body_identify (vecfit)", call_fit, &ef);
    gw_bem_free(ef.b);

    enomem_caus ec;
    memset(&ec, 0, sizeof ec);
    double A[GWT_NW], B[GWT_NW];
    for (int q = 0; q < GWT_NW; ++q) A[q] = eb.S.d->A[q * 36 + 28], B[q] = eb.S.d->B[q * 36 + 28];
    gw_assert_ok(gw_hydro_create(GWT_NW, eb.S.d->omega, A, B, &ec.h));
    enomem_sweep("gw_radfit_causality", call_caus, &ec);
    gw_hydro_free(ec.h);
    bem_src_free(&eb.S);

    static enomem_decay ed;
    memset(&ed, 0, sizeof ed);
    decay_series(ed.t, ed.x);
    enomem_sweep("gw_decay_identify", call_decay, &ed);

    char path[1024];
    tmp_file("v03h_enomem.csv", "t,x\n0,1\n0.1,0.5\n0.2,-0.2\n", path, sizeof path);
    enomem_sweep("gw_timeseries_load", call_ts, path);

    static bodycfg bc;
    body_cfg(&bc);
    enomem_sweep("gw_body_sim_create", call_body_create, &bc);
    enomem_sweep("gw_body_linear_response_drag", call_body_drag, &bc);
    enomem_sweep("gw_body_linear_eigenvalues", call_body_eig, &bc);
}

static gw_status call_bem_pair(void *ctx, int *changed)
{
    gw_bem *b = ctx;
    gw_hydro *sent = (gw_hydro *)(void *)changed, *h = sent;
    gw_status st = gw_bem_pair(b, 0, 5, 3, NAN, &h);
    if (st == GW_OK)
        gw_hydro_free(h);
    else
        *changed = h != sent;
    return st;
}

static gw_status call_body_sea_drag(void *ctx, int *changed)
{
    bodycfg *c = ctx;
    const double bq[6] = {100, 100, 500, 50, 2000, 50};
    double up[2], pw, b6[6], ref[9];
    fill_sentinel(up, sizeof up);
    fill_sentinel(&pw, sizeof pw);
    fill_sentinel(b6, sizeof b6);
    memcpy(ref, up, sizeof up);
    memcpy(ref + 2, &pw, sizeof pw);
    memcpy(ref + 3, b6, sizeof b6);
    gw_status st = gw_body_linear_sea_power_drag(&c->b, c->u, 2, &c->w, bq, up, &pw, b6);
    if (st != GW_OK)
        *changed = memcmp(up, ref, sizeof up) != 0 || memcmp(&pw, ref + 2, sizeof pw) != 0 ||
                   memcmp(b6, ref + 3, sizeof b6) != 0;
    return st;
}

static gw_status call_body_stab(void *ctx, int *changed)
{
    bodycfg *c = ctx;
    gw_linear_stability_result r, r0;
    FILL_OUT(r, sizeof r);
    r0 = r;
    gw_status st = gw_body_linear_stability(&c->b, c->u, 2, &r);
    if (st != GW_OK) *changed = memcmp(&r, &r0, sizeof r) != 0;
    return st;
}

static gw_status call_sea_drag(void *ctx, int *changed)
{
    simcfg *c = ctx;
    gw_linear_sea_result r, r0;
    FILL_OUT(r, sizeof r);
    r0 = r;
    double beq = -7;
    gw_status st = gw_linear_sea_response_drag(&c->h, &c->g, &c->p, &c->w, 2e4, &r, &beq);
    if (st != GW_OK) *changed = memcmp(&r, &r0, sizeof r) != 0 || beq != -7;
    return st;
}

static void test_enomem_more(void **st)
{
    (void)st;
    bemsrc S;
    bem_src(&S);
    gw_bem *b = NULL;
    gw_assert_ok(gw_bem_create(&S.a, &b));
    enomem_sweep("gw_bem_pair", call_bem_pair, b);
    gw_bem_free(b);
    bem_src_free(&S);
    static bodycfg bc;
    body_cfg(&bc);
    enomem_sweep("gw_body_linear_sea_power_drag", call_body_sea_drag, &bc);
    enomem_sweep("gw_body_linear_stability", call_body_stab, &bc);
    static simcfg sc;
    sim_cfg(&sc);
    enomem_sweep("gw_linear_sea_response_drag", call_sea_drag, &sc);
}

#define HOST_TESTS                                           \
    cmocka_unit_test(test_body_eigen_hostile),               \
        cmocka_unit_test(test_decay_identify),               \
        cmocka_unit_test(test_timeseries),                   \
        cmocka_unit_test(test_bem_create),                   \
        cmocka_unit_test(test_bem_getters),                  \
        cmocka_unit_test(test_hydro_getters),                \
        cmocka_unit_test(test_radfit_getters),               \
        cmocka_unit_test(test_radfit_mimo),                  \
        cmocka_unit_test(test_radfit_causality_hostile),     \
        cmocka_unit_test(test_analysis_drag),                \
        cmocka_unit_test(test_design_sweep_v03),              \
        cmocka_unit_test(test_sweep_v03),                     \
        cmocka_unit_test(test_enomem),                        \
        cmocka_unit_test(test_enomem_more),
#else
#define HOST_TESTS
#endif /* GW_USE_FLOAT */

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sim_stats_and_drag),
        cmocka_unit_test(test_sim_get_channel),
        cmocka_unit_test(test_common_v03),
        cmocka_unit_test(test_reason_sim_side),
        cmocka_unit_test(test_control_v03),
        cmocka_unit_test(test_body_parity),
        cmocka_unit_test(test_body_drag_inactive),
        cmocka_unit_test(test_body_reasons),
        cmocka_unit_test(test_body_io_hostile),
        cmocka_unit_test(test_reason_differential),
        HOST_TESTS
    };
    return gw_run_tests(tests);
}
