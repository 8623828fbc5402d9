/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gw_bem_write_h5 (issue 21): read(write(x)) == x to rounding for the shared
 * WAMIT cylinder (.out), the shared Capytaine ellipsoid (NetCDF, when this
 * build reads it) and a created two-body gw_bem with neither A_inf,
 * restoring nor excitation (the placeholders WEC-Sim's reader needs must not
 * come back as data). The layout itself (every dataset WEC-Sim's
 * readBEMIOH5 reads, normalised values) is checked with the HDF5 API in
 * test_hydro_bemio.c. Without libhdf5 the writer says GW_EUNSUP and the
 * test is skipped.
 */
#include "gw_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gyrowec/bem.h>

static void near(double a, double b)
{
    gw_assert_near(a, b, 1e-13, 1e-300);
}

/* Every getter of x and y agrees (to rounding). */
static void same(const gw_bem *x, const gw_bem *y)
{
    size_t nb = gw_bem_bodies(x), n = gw_bem_frequencies(x), nh = gw_bem_headings(x);
    assert_int_equal(gw_bem_bodies(y), nb);
    assert_int_equal(gw_bem_frequencies(y), n);
    assert_int_equal(gw_bem_headings(y), nh);
    double *w1 = malloc(n * sizeof(double)), *w2 = malloc(n * sizeof(double));
    double *A1 = malloc(36 * n * sizeof(double)), *A2 = malloc(36 * n * sizeof(double));
    double *B1 = malloc(36 * n * sizeof(double)), *B2 = malloc(36 * n * sizeof(double));
    double *r1 = malloc(6 * n * sizeof(double)), *r2 = malloc(6 * n * sizeof(double));
    double *i1 = malloc(6 * n * sizeof(double)), *i2 = malloc(6 * n * sizeof(double));
    double m1[36], m2[36];
    assert_true(w1 && w2 && A1 && A2 && B1 && B2 && r1 && r2 && i1 && i2);
    gw_assert_ok(gw_bem_get_omega(x, w1));
    gw_assert_ok(gw_bem_get_omega(y, w2));
    for (size_t f = 0; f < n; ++f) assert_true(w1[f] == w2[f]);
    for (size_t bi = 0; bi < nb; ++bi)
        for (size_t bj = 0; bj < nb; ++bj) {
            gw_assert_ok(gw_bem_get_radiation(x, bi, bj, A1, B1));
            gw_assert_ok(gw_bem_get_radiation(y, bi, bj, A2, B2));
            for (size_t k = 0; k < 36 * n; ++k) near(A2[k], A1[k]), near(B2[k], B1[k]);
            gw_status s1 = gw_bem_get_ainf(x, bi, bj, m1), s2 = gw_bem_get_ainf(y, bi, bj, m2);
            assert_int_equal(s2, s1);
            if (s1 == GW_OK)
                for (size_t k = 0; k < 36; ++k) near(m2[k], m1[k]);
        }
    for (size_t bb = 0; bb < nb; ++bb) {
        gw_status s1 = gw_bem_get_restoring(x, bb, m1), s2 = gw_bem_get_restoring(y, bb, m2);
        assert_int_equal(s2, s1);
        if (s1 == GW_OK)
            for (size_t k = 0; k < 36; ++k) near(m2[k], m1[k]);
        for (size_t h = 0; h < nh; ++h) {
            double b1, b2;
            gw_assert_ok(gw_bem_get_heading(x, h, &b1));
            gw_assert_ok(gw_bem_get_heading(y, h, &b2));
            near(b2, b1);
            s1 = gw_bem_get_excitation(x, bb, h, r1, i1);
            s2 = gw_bem_get_excitation(y, bb, h, r2, i2);
            assert_int_equal(s2, s1);
            if (s1 == GW_OK)
                for (size_t k = 0; k < 6 * n; ++k) near(r2[k], r1[k]), near(i2[k], i1[k]);
        }
        const char *n1 = NULL, *n2 = NULL;
        if (gw_bem_get_body_name(x, bb, &n1) == GW_OK) {
            gw_assert_ok(gw_bem_get_body_name(y, bb, &n2));
            assert_string_equal(n2, n1);
        }
    }
    double rho1, g1, d1, rho2, g2, d2;
    if (gw_bem_get_fluid(x, &rho1, &g1, &d1) == GW_OK) {
        gw_assert_ok(gw_bem_get_fluid(y, &rho2, &g2, &d2));
        assert_true(rho1 == rho2 && g1 == g2);
        assert_true((isnan(d1) && isnan(d2)) || d1 == d2);
    }
    free(w1), free(w2), free(A1), free(A2), free(B1), free(B2);
    free(r1), free(r2), free(i1), free(i2);
}

static int write_or_skip(const gw_bem *b, const char *path)
{
    gw_status st = gw_bem_write_h5(b, path);
    if (st == GW_EUNSUP) return 0;
    gw_assert_ok(st);
    return 1;
}

static void check_file(const char *rel, const char *tag)
{
    GW_REQUIRE_DATA();
    char path[1024], out[1024];
    assert_non_null(gw_test_data_path(path, sizeof path, rel));
    gw_bem *x = NULL, *y = NULL;
    gw_status st = gw_bem_load(path, NULL, &x);
    if (st == GW_EUNSUP) {
        print_message("SKIPPED: %s needs a reader this build lacks\n", rel);
        skip();
    }
    gw_assert_ok(st);
    snprintf(out, sizeof out, "%s/export_%s.h5", gw_test_tmp_dir(), tag);
    if (!write_or_skip(x, out)) {
        gw_bem_free(x);
        print_message("SKIPPED: built without libhdf5\n");
        skip();
    }
    gw_hydro_load_params p;
    gw_hydro_load_params_init(&p);
    gw_test_log lg;
    memset(&lg, 0, sizeof lg);
    p.log = gw_test_log_fn;
    p.log_user = &lg;
    gw_assert_ok(gw_bem_load(out, &p, &y));
    assert_true(gw_test_log_contains(&lg, "scaled = 0"));
    same(x, y);
    const char *s = NULL, *v = NULL, *s0 = NULL;
    gw_assert_ok(gw_bem_get_writer(y, &s, &v));
    assert_string_equal(s, "gyrowec");
    assert_true(v[0] != '\0');
    gw_assert_ok(gw_bem_get_solver(x, &s0));
    gw_assert_ok(gw_bem_get_solver(y, &s));
    assert_string_equal(s, s0);
    int rs = 0;
    gw_assert_ok(gw_bem_get_rescaled(y, &rs, NULL));
    assert_int_equal(rs, 1);
    gw_bem_free(y);
    gw_bem_free(x);
}

static void wamit_out(void **state)
{
    (void)state;
    check_file("hydro/raw/wamit_out_cylinder/cyl.out", "wamit");
}

static void capytaine_nc(void **state)
{
    (void)state;
    check_file("hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc", "capytaine");
}

/* Two bodies from arrays, nothing but A and B: the zeros written for
   WEC-Sim's reader stay placeholders. */
static void created_sparse(void **state)
{
    (void)state;
    enum { NB = 2, NM = 12, NF = 5 };
    static double w[NF], A[NF * NM * NM], B[NF * NM * NM];
    for (int f = 0; f < NF; ++f) w[f] = 0.4 + 0.3 * f;
    for (int k = 0; k < NF * NM * NM; ++k) {
        A[k] = 1e3 * (1.0 + 0.01 * (k % 97)) - 3.0 * (k % 7);
        B[k] = 2e2 * (1.0 + 0.02 * (k % 89));
    }
    static const char *const names[NB] = {"float", "reaction plate"};
    gw_bem_arrays a;
    gw_bem_arrays_init(&a);
    a.n_bodies = NB;
    a.n_frequencies = NF;
    a.omega = w;
    a.added_mass = A;
    a.damping = B;
    a.rho = 1000.0;
    a.g = 9.80665;
    a.depth = 30.0;
    a.body_names = names;
    gw_bem *x = NULL, *y = NULL;
    gw_assert_ok(gw_bem_create(&a, &x));
    char out[1024];
    snprintf(out, sizeof out, "%s/export_created.h5", gw_test_tmp_dir());
    if (!write_or_skip(x, out)) {
        gw_bem_free(x);
        skip();
    }
    gw_assert_ok(gw_bem_load(out, NULL, &y));
    same(x, y);
    double m[36];
    gw_assert_status(gw_bem_get_ainf(y, 0, 0, m), GW_ESTATE);
    gw_assert_status(gw_bem_get_restoring(y, 1, m), GW_ESTATE);
    assert_int_equal(gw_bem_headings(y), 0);
    gw_bem_free(y);
    gw_assert_status(gw_bem_write_h5(NULL, out), GW_EINVAL);
    gw_assert_status(gw_bem_write_h5(x, NULL), GW_EINVAL);
    gw_assert_status(gw_bem_write_h5(x, ""), GW_EINVAL);
    gw_assert_status(gw_bem_write_h5(x, "/nonexistent-dir/x.h5"), GW_EIO);
    gw_bem_free(x);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(wamit_out), cmocka_unit_test(capytaine_nc),
                                       cmocka_unit_test(created_sparse)};
    return gw_run_tests(tests);
}
