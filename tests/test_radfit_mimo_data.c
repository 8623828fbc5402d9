/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The MIMO radiation fit (array core of gw_radfit_identify_body) on the real
 * six-DOF data of ../shared/data/hydro/raw, loaded pair by pair with
 * gw_hydro_load (dof_i, dof_j = 1..6) into n x 36 arrays: the FPSO (WAMIT
 * .1/.3/.hst), the cylinder (WAMIT .out) and the ellipsoid (Capytaine .nc).
 * Required (physics.md section 9): every fitted pair stable, the MIMO model
 * passive (margin >= 0, and lambda_min of the Hermitian part of K(jw) >= 0
 * re-checked here on an independent grid), every non-negligible diagonal
 * pair R2 >= 0.98 for A and B, the negligible ones dropped (the cylinder's
 * yaw, the zero-by-symmetry couplings), and the model's A(w), B(w) against
 * the data.
 */
#include "gw_test.h"
#include "gw_mimo.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gyrowec/radfit.h>
#include "radfit/mimo_internal.h"

typedef struct expect {
    const char *rel;
    unsigned mask;
    int dropped_diag[6]; /* 1: the diagonal (i,i) must be dropped as negligible */
    double omega_max;    /* band; 0 = all */
    const char *couplings; /* the coupling pairs that must be fitted, e.g. "15 24"; all
                              others are zero by symmetry and must be dropped */
} expect;

static void fit_file(const expect *e)
{
    GW_REQUIRE_DATA();
    gwt_bem_data d;
    if (!gwt_bem_data_load(e->rel, &d))
        skip();
    gw_radfit_params p;
    gw_radfit_params_init(&p);
    p.r2_min = 0.98;
    p.order_max = 10;
    p.omega_max = e->omega_max;
    gw_test_log lg;
    GW_TEST_LOG_INTO(p, lg);
    gw_radfit_mimo *f = NULL;
    unsigned mask = e->mask;
    gw_status st = gwi_radfit_mimo_fit(d.n, d.omega, d.A, d.B, d.has_ainf ? d.ainf : NULL, mask,
                                       &p, NULL, &f);
    if (st != GW_OK || getenv("GW_TEST_VERBOSE"))
        print_message("%s\n", lg.text);
    assert_int_equal(st, GW_OK);

    double margin;
    assert_int_equal(gw_radfit_mimo_margin(f, &margin), GW_OK);
    print_message("%s: margin %.3g, %zu states\n", e->rel, margin, f->order);
    assert_true(margin >= 0.0);

    /* pairs */
    for (int i = 1; i <= 6; ++i)
        for (int j = i; j <= 6; ++j) {
            gw_radfit_quality q = {.struct_size = sizeof q};
            gw_status s = gw_radfit_mimo_pair_quality(f, i, j, &q);
            if (!(e->mask & (1u << (i - 1))) || !(e->mask & (1u << (j - 1)))) {
                assert_int_equal(s, GW_ESTATE);
                continue;
            }
            if (i == j && e->dropped_diag[i - 1]) {
                assert_int_equal(s, GW_ESTATE);
                continue;
            }
            if (i == j)
                assert_int_equal(s, GW_OK);
            else
                assert_int_equal(s, gwt_pair_listed(e->couplings, i, j) ? GW_OK : GW_ESTATE);
            if (s != GW_OK)
                continue;
            print_message("  (%d,%d): order %zu R2_A %.4f R2_B %.4f max Re p %.3g\n", i, j,
                          f->pair[gwi_pair_index(i - 1, j - 1)].n, q.r2_added_mass,
                          q.r2_damping, q.max_pole_real);
            assert_true(q.max_pole_real < 0.0);
            if (i == j) {
                assert_true(q.r2_added_mass >= 0.98);
                assert_true(q.r2_damping >= 0.98);
                assert_true(q.passivity_margin >= 0.0);
            }
        }

    /* independent passivity re-check on a grid offset from the library's */
    double lmin = INFINITY, kmax = 0.0, wl = 0.0;
    for (int g = 0; g < 4999; ++g) {
        double w = 0.013 * d.omega[0] * pow(77.0 * d.omega[d.n - 1] / (0.013 * d.omega[0]), g / 4998.0);
        double re[36], im[36], nrm;
        assert_int_equal(gw_radfit_mimo_eval(f, w, re, im), GW_OK);
        double l = gwt_herm_min(re, im, mask, &nrm);
        if (l < lmin) {
            lmin = l;
            wl = w;
        }
        kmax = fmax(kmax, nrm);
    }
    print_message("  independent check: min lambda / max ||K|| = %.3g at w = %.5g rad/s\n",
                  lmin / kmax, wl);
    assert_true(lmin >= -1e-12 * kmax);
    assert_true(lmin / kmax >= margin - 1e-9);

    gw_radfit_mimo_free(f);
    gwt_bem_data_free(&d);
}

static void test_fpso(void **state)
{
    (void)state;
    expect e = {"hydro/raw/wamit_numeric_fpso/fpso.1", GW_DOF_ALL, {0}, 0.0,
                "13 15 24 26 35 46"}; /* port-starboard symmetric hull */
    fit_file(&e);
}

static void test_cylinder(void **state)
{
    (void)state;
    /* axisymmetric: yaw radiation is numerical noise */
    expect e = {"hydro/raw/wamit_out_cylinder/cyl.out", GW_DOF_ALL, {0, 0, 0, 0, 0, 1}, 0.0, "15 24"};
    fit_file(&e);
}

static void test_ellipsoid(void **state)
{
    (void)state;
    /* a spheroid (axisymmetric about z): yaw radiation is numerical noise */
    expect e = {"hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc", GW_DOF_ALL, {0, 0, 0, 0, 0, 1}, 0.0, "15 24"};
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
