/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gw_radfit_identify_body on the shared raw six-DOF files loaded with
 * gw_bem_load: the FPSO (WAMIT .1/.3/.hst), the cylinder (WAMIT .out) and
 * the ellipsoid (Capytaine .nc). The same requirements as
 * test_radfit_mimo_data.c (which feeds the same core pair by pair through
 * gw_hydro_load): every fitted pair stable, the MIMO model passive (margin
 * >= 0 and lambda_min >= 0 on an independent grid), every non-negligible
 * diagonal R2 >= 0.98 for A and B, the zero-by-symmetry pairs dropped; and
 * the wrapper gives the same model as the array core on the same arrays.
 * Built when lib/hydro provides gw_bem (see tests/CMakeLists.txt).
 */
#include "gw_test.h"
#include "gw_mimo.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gyrowec/bem.h>
#include <gyrowec/radfit.h>
#include "radfit/mimo_internal.h"

typedef struct expect {
    const char *rel;
    int dropped_diag[6];
    const char *couplings; /* coupling pairs that must be fitted; all others dropped */
} expect;

static void fit_file(const expect *e)
{
    GW_REQUIRE_DATA();
    char path[1024];
    assert_non_null(gw_test_data_path(path, sizeof(path), e->rel));
    gw_bem *b = NULL;
    gw_status lst = gw_bem_load(path, NULL, &b);
    if (lst == GW_EUNSUP) { /* a NetCDF file in a build without libnetcdf */
        print_message("SKIPPED: %s needs a reader this build lacks\n", e->rel);
        skip();
    }
    assert_int_equal(lst, GW_OK);
    gw_radfit_params p;
    gw_radfit_params_init(&p);
    p.r2_min = 0.98;
    p.order_max = 10;
    gw_radfit_mimo *f = NULL;
    assert_int_equal(gw_radfit_identify_body(b, 0, GW_DOF_ALL, &p, &f), GW_OK);
    double margin;
    assert_int_equal(gw_radfit_mimo_margin(f, &margin), GW_OK);
    print_message("%s: margin %.3g, %zu states\n", e->rel, margin, f->order);
    assert_true(margin >= 0.0);
    for (int i = 1; i <= 6; ++i)
        for (int j = i; j <= 6; ++j) {
            gw_radfit_quality q = {.struct_size = sizeof q};
            gw_status s = gw_radfit_mimo_pair_quality(f, i, j, &q);
            if (i == j)
                assert_int_equal(s, e->dropped_diag[i - 1] ? GW_ESTATE : GW_OK);
            else
                assert_int_equal(s, gwt_pair_listed(e->couplings, i, j) ? GW_OK : GW_ESTATE);
            if (s != GW_OK)
                continue;
            assert_true(q.max_pole_real < 0.0);
            if (i == j)
                assert_true(q.r2_added_mass >= 0.98 && q.r2_damping >= 0.98);
        }
    size_t n = gw_bem_frequencies(b);
    double *omega = malloc(sizeof(double) * n);
    assert_non_null(omega);
    assert_int_equal(gw_bem_get_omega(b, omega), GW_OK);
    double lmin = INFINITY, kmax = 0.0;
    for (int g = 0; g < 4999; ++g) {
        double w = 0.013 * omega[0] * pow(77.0 * omega[n - 1] / (0.013 * omega[0]), g / 4998.0);
        double re[36], im[36], nrm;
        assert_int_equal(gw_radfit_mimo_eval(f, w, re, im), GW_OK);
        lmin = fmin(lmin, gwt_herm_min(re, im, GW_DOF_ALL, &nrm));
        kmax = fmax(kmax, nrm);
    }
    assert_true(lmin >= -1e-12 * kmax);

    /* the same model as the array core on the getters' arrays */
    double *am = malloc(sizeof(double) * 36 * n), *dm = malloc(sizeof(double) * 36 * n);
    assert_non_null(am);
    assert_non_null(dm);
    assert_int_equal(gw_bem_get_radiation(b, 0, 0, am, dm), GW_OK);
    double ainf[36];
    gw_status sa = gw_bem_get_ainf(b, 0, 0, ainf);
    gw_radfit_mimo *g = NULL;
    assert_int_equal(gwi_radfit_mimo_fit(n, omega, am, dm, sa == GW_OK ? ainf : NULL, GW_DOF_ALL,
                                         &p, NULL, &g), GW_OK);
    assert_int_equal(g->order, f->order);
    for (int k = 0; k < 20; ++k) {
        double w = omega[0] + (omega[n - 1] - omega[0]) * k / 19.0;
        double r1[36], i1[36], r2[36], i2[36];
        assert_int_equal(gw_radfit_mimo_eval(f, w, r1, i1), GW_OK);
        assert_int_equal(gw_radfit_mimo_eval(g, w, r2, i2), GW_OK);
        for (int e2 = 0; e2 < 36; ++e2)
            assert_true(r1[e2] == r2[e2] && i1[e2] == i2[e2]);
    }
    gw_radfit_mimo_free(g);
    free(am);
    free(dm);
    free(omega);

    /* bad input */
    gw_radfit_mimo *sentinel = (gw_radfit_mimo *)&p, *h = sentinel;
    assert_int_equal(gw_radfit_identify_body(NULL, 0, GW_DOF_ALL, &p, &h), GW_EINVAL);
    assert_int_equal(gw_radfit_identify_body(b, gw_bem_bodies(b), GW_DOF_ALL, &p, &h), GW_ESIZE);
    assert_int_equal(gw_radfit_identify_body(b, 0, 0, &p, &h), GW_EINVAL);
    assert_int_equal(gw_radfit_identify_body(b, 0, GW_DOF_ALL, NULL, &h), GW_EINVAL);
    assert_ptr_equal(h, sentinel);
    gw_radfit_mimo_free(f);
    gw_bem_free(b);
}

static void test_fpso(void **state)
{
    (void)state;
    expect e = {"hydro/raw/wamit_numeric_fpso/fpso.1", {0}, "13 15 24 26 35 46"};
    fit_file(&e);
}

static void test_cylinder(void **state)
{
    (void)state;
    expect e = {"hydro/raw/wamit_out_cylinder/cyl.out", {0, 0, 0, 0, 0, 1}, "15 24"};
    fit_file(&e);
}

static void test_ellipsoid(void **state)
{
    (void)state;
    expect e = {"hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc", {0, 0, 0, 0, 0, 1}, "15 24"};
    fit_file(&e);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fpso),
        cmocka_unit_test(test_cylinder),
        cmocka_unit_test(test_ellipsoid),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
