/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Hostile caller, issue 22: "GW_OK on bad input" and "errors on valid
 * input".
 * - gw_bem_load of a header-less CSV with dof_i 0 or 7 (or dof_j -1) used
 *   to file the data as pair (5,5) while gw_hydro_load refused the same
 *   options: both refuse them now (GW_EINVAL, a log line naming the field,
 *   *out untouched).
 * - every 0/1 flag of every params struct is refused alike when it is 2
 *   (design describing_function / refine / power_saturates, radfit
 *   enforce_stability / enforce_passivity, control describing_function,
 *   PTO law reactive), with the field named in the log where the struct has
 *   a log callback.
 * - valid input accepted: the body getters take any struct_size >=
 *   sizeof(size_t) (SIZE_MAX, 2 MiB) and write only what fits; a WAMIT .1
 *   scaled with rho = 1e300 overflows: GW_ENONFINITE (the file is well
 *   formed: not GW_EPARSE).
 */
#include "gw_test.h"
#include "gw_body_fixture.h"
#include "gw_paper.h"

#include <gyrowec/bem.h>
#include <gyrowec/control.h>
#include <gyrowec/design.h>
#include <gyrowec/hydro.h>
#include <gyrowec/pto.h>
#include <gyrowec/radfit.h>

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *write_tmp(const char *name, const char *text, char *path, size_t cap)
{
    snprintf(path, cap, "%s/%s", gw_test_tmp_dir(), name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    return path;
}

/* a header that names no pair (omega,A,B): the pair comes from the options */
static const char headerless_csv[] = "omega,A,B\n0.5,100,20\n0.8,95,30\n1.0,90,35\n1.3,85,30\n1.6,82,25\n"
                                     "2.0,80,18\n2.5,79,12\n3.0,78,8\n";

static void test_bem_load_pair_checked(void **st)
{
    (void)st;
    char path[1024];
    write_tmp("hostile_headerless.csv", headerless_csv, path, sizeof path);
    gw_hydro_load_params p;
    gw_bem *b = NULL;
    gw_hydro *h = NULL;
    /* the default pair loads, and files the data as (5,5) */
    gw_assert_ok(gw_hydro_load_params_init(&p));
    gw_assert_ok(gw_bem_load(path, &p, &b));
    gw_bem_free(b);
    const int bad[4][3] = {{0, 5, 0}, {7, 5, 0}, {5, -1, 0}, {5, 5, -1}};
    for (int k = 0; k < 4; ++k) {
        gw_test_log lg;
        memset(&lg, 0, sizeof lg);
        gw_assert_ok(gw_hydro_load_params_init(&p));
        p.dof_i = bad[k][0], p.dof_j = bad[k][1], p.body = bad[k][2];
        p.log = gw_test_log_fn, p.log_user = &lg;
        gw_bem *sentinel = (gw_bem *)(void *)&lg;
        b = sentinel;
        gw_assert_status(gw_bem_load(path, &p, &b), GW_EINVAL);
        assert_true(b == sentinel);
        assert_true(gw_test_log_contains(&lg, bad[k][2] < 0 ? "body -1" : "DOF pair"));
        /* gw_hydro_load: the same status and message */
        gw_hydro *hs = (gw_hydro *)(void *)&lg;
        h = hs;
        memset(&lg, 0, sizeof lg);
        gw_assert_status(gw_hydro_load(path, &p, &h), GW_EINVAL);
        assert_true(h == hs);
        assert_true(gw_test_log_contains(&lg, bad[k][2] < 0 ? "body -1" : "DOF pair"));
    }
    remove(path);
}

/* rho, g refused with the field named */
static void test_load_params_named(void **st)
{
    (void)st;
    char path[1024];
    write_tmp("hostile_headerless2.csv", headerless_csv, path, sizeof path);
    gw_hydro_load_params p;
    gw_test_log lg;
    gw_bem *b = NULL;
    memset(&lg, 0, sizeof lg);
    gw_assert_ok(gw_hydro_load_params_init(&p));
    p.log = gw_test_log_fn, p.log_user = &lg;
    p.rho = -1.0;
    gw_assert_status(gw_bem_load(path, &p, &b), GW_EINVAL);
    assert_null(b);
    assert_true(gw_test_log_contains(&lg, "rho"));
    p.rho = 0.0, p.g = NAN;
    gw_assert_status(gw_bem_load(path, &p, &b), GW_ENONFINITE);
    assert_null(b);
    assert_true(gw_test_log_contains(&lg, "g is not finite"));
    remove(path);
}

/* ---- 0/1 flags --------------------------------------------------------------------- */
static void test_flags_alike(void **st)
{
    (void)st;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_paper_hull(&hull);
    gw_paper_gyro(&gyro);
    const double hs = 2.0, tp = 1.5, pr = 1.0;
    gw_design_scatter *s = NULL;
    gw_assert_ok(gw_design_scatter_create(1, &hs, &tp, &pr, GW_DESIGN_PERIOD_TP, NULL, NULL, &s));
    gw_design_params d;
    gw_design_result r, keep;
    memset(&r, 0x33, sizeof r);
    r.struct_size = sizeof r;
    keep = r;
    const char *names[3] = {"describing_function", "refine", "power_saturates"};
    for (int f = 0; f < 3; ++f) {
        for (int v = -1; v <= 2; v += 3) { /* -1 and 2 */
            gw_test_log lg;
            memset(&lg, 0, sizeof lg);
            gw_assert_ok(gw_design_params_init(&d));
            d.hull = &hull, d.gyro = &gyro, d.scatter = s;
            d.excitation_flat = GW_PAPER_MOMENT;
            d.log = gw_test_log_fn, d.log_user = &lg;
            if (f == 0) d.describing_function = v;
            if (f == 1) d.refine = v;
            if (f == 2) d.power_saturates = v;
            double k = 1000.0, c = 1000.0;
            gw_assert_status(gw_design_evaluate(&d, gyro.spin_inertia, gyro.spin_speed, 1, &k, &c,
                                                GW_DESIGN_STAGE_LINEAR, &r, NULL, 0),
                             GW_EINVAL);
            assert_memory_equal(&r, &keep, sizeof r);
            assert_true(gw_test_log_contains(&lg, names[f]));
        }
    }
    gw_design_scatter_free(s);

    /* radfit: the flags are checked before any fitting */
    char path[1024];
    write_tmp("hostile_radfit.csv", headerless_csv, path, sizeof path);
    gw_hydro *h = NULL;
    gw_assert_ok(gw_hydro_load(path, NULL, &h));
    remove(path);
    gw_radfit_params rp;
    gw_test_log lg;
    memset(&lg, 0, sizeof lg);
    gw_assert_ok(gw_radfit_params_init(&rp));
    rp.log = gw_test_log_fn, rp.log_user = &lg;
    rp.enforce_stability = 2;
    gw_radfit *sentinel = (gw_radfit *)(void *)&lg, *fit = sentinel;
    gw_assert_status(gw_radfit_identify(h, &rp, &fit), GW_EINVAL);
    assert_true(fit == sentinel);
    assert_true(gw_test_log_contains(&lg, "enforce_stability"));
    rp.enforce_stability = 1, rp.enforce_passivity = -1;
    gw_assert_status(gw_radfit_identify(h, &rp, &fit), GW_EINVAL);
    assert_true(fit == sentinel);
    assert_true(gw_test_log_contains(&lg, "enforce_passivity"));
    gw_hydro_free(h);

    gw_control_params cp;
    gw_assert_ok(gw_control_params_init(&cp));
    cp.describing_function = 2;
    gw_assert_status(gw_control_params_check(&cp), GW_EINVAL);
    gw_pto_law law;
    gw_assert_ok(gw_pto_law_init(&law));
    law.reactive = 2;
    gw_assert_status(gw_pto_law_check(&law), GW_EINVAL);
}

/* ---- valid input accepted ------------------------------------------------------------ */
static void test_body_getters_any_size(void **st)
{
    (void)st;
    gw_sim_params sp;
    gw_body_params b;
    gwt_rad R;
    gw_gyro_params g;
    gw_pto_params p;
    gw_unit_params u;
    gw_real om[1] = {(gw_real)1.0}, amp[6] = {100, 100, 100, 100, 100, 100}, ph[6] = {0};
    gw_body_wave w = {sizeof w, 1, om, amp, ph};
    gw_sim_params_init(&sp);
    gwt_hull(&b, GW_DOF_ALL);
    gwt_radiation(&R, 0);
    b.radiation = &R.r;
    gwt_gyro(&g, GW_GYRO_FULL, GW_SPIN_HELD);
    gw_pto_params_init(&p);
    p.damping = (gw_real)40;
    gw_unit_params_init(&u);
    u.gyro = &g, u.pto = &p;
    gw_body_sim *o = NULL;
    gw_assert_ok(gw_body_sim_create(&sp, &b, &u, 1, &w, &o));
    gw_assert_ok(gw_body_sim_step(o, 20));
    /* a newer caller's bigger struct (2 MiB): the known fields written, the tail untouched */
    const size_t big = (size_t)2 << 20;
    unsigned char *buf = malloc(big);
    assert_non_null(buf);
    GWT_OUT(gw_body_state, ref);
    gw_assert_ok(gw_body_sim_get_state(o, &ref));
    memset(buf, 0x5a, big);
    memcpy(buf, &big, sizeof big);
    gw_assert_ok(gw_body_sim_get_state(o, (gw_body_state *)(void *)buf));
    assert_memory_equal(buf + sizeof(size_t), (unsigned char *)&ref + sizeof(size_t), sizeof ref - sizeof(size_t));
    assert_true(buf[sizeof ref] == 0x5a && buf[big - 1] == 0x5a);
    memset(buf, 0x5a, big);
    memcpy(buf, &big, sizeof big);
    gw_assert_ok(gw_body_sim_get_unit(o, 0, (gw_unit_state *)(void *)buf));
    assert_true(buf[sizeof(gw_unit_state)] == 0x5a);
    memset(buf, 0x5a, big);
    memcpy(buf, &big, sizeof big);
    gw_assert_ok(gw_body_sim_get_energy(o, (gw_body_energy *)(void *)buf));
    assert_true(buf[sizeof(gw_body_energy)] == 0x5a);
    free(buf);
    /* SIZE_MAX, as gw_sim_get_state accepts it: what fits is sizeof */
    gw_body_state x;
    memset(&x, 0, sizeof x);
    x.struct_size = SIZE_MAX;
    gw_assert_ok(gw_body_sim_get_state(o, &x));
    assert_true(x.struct_size == SIZE_MAX);
    assert_memory_equal(&x.t, &ref.t, sizeof x - offsetof(gw_body_state, t));
    gw_unit_state us;
    memset(&us, 0, sizeof us);
    us.struct_size = SIZE_MAX;
    gw_assert_ok(gw_body_sim_get_unit(o, 0, &us));
    gw_body_energy e;
    memset(&e, 0, sizeof e);
    e.struct_size = SIZE_MAX;
    gw_assert_ok(gw_body_sim_get_energy(o, &e));
    assert_true(e.struct_size == SIZE_MAX);
    gw_body_sim_free(o);
}

/* a well-formed WAMIT .1 (nondimensional A, B ~ 1e9) scaled with rho =
   1e300: the SI values (~1e309) overflow. GW_ENONFINITE, not GW_EPARSE. */
static void test_wamit_rho_overflow(void **st)
{
    (void)st;
    char text[4096], path[1024];
    size_t n = 0;
    n += (size_t)snprintf(text + n, sizeof text - n, " -0.100000E+01     5     5  2.000000E+09\n");
    n += (size_t)snprintf(text + n, sizeof text - n, "  0.000000E+00     5     5  3.000000E+09\n");
    const double T[8] = {20, 15, 12, 10, 8, 6, 5, 4};
    for (int k = 0; k < 8; ++k)
        n += (size_t)snprintf(text + n, sizeof text - n, "  %.6E     5     5  %.6E  %.6E\n", T[k], 2.5e9 - 5e7 * k,
                              1e9 + 1e7 * k);
    write_tmp("hostile_rho.1", text, path, sizeof path);
    gw_hydro_load_params p;
    gw_bem *b = NULL;
    gw_assert_ok(gw_hydro_load_params_init(&p));
    gw_assert_ok(gw_bem_load(path, &p, &b)); /* the file itself is fine */
    gw_bem_free(b);
    b = NULL;
    gw_test_log lg;
    memset(&lg, 0, sizeof lg);
    p.rho = 1e300;
    p.log = gw_test_log_fn, p.log_user = &lg;
    gw_assert_status(gw_bem_load(path, &p, &b), GW_ENONFINITE);
    assert_null(b);
    assert_true(gw_test_log_contains(&lg, "overflows"));
    gw_hydro *h = NULL;
    gw_assert_status(gw_hydro_load(path, &p, &h), GW_ENONFINITE);
    assert_null(h);
    remove(path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bem_load_pair_checked),
        cmocka_unit_test(test_load_params_named),
        cmocka_unit_test(test_flags_alike),
        cmocka_unit_test(test_body_getters_any_size),
        cmocka_unit_test(test_wamit_rho_overflow),
    };
    return gw_run_tests(tests);
}
