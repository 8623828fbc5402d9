/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * BEM readers against the independently extracted CSVs of shared/data/hydro:
 * every raw file must load to the CSV's omega, A, B, excitation (e^{+iwt}),
 * A_inf and restoring within the precision the raw file itself carries, and
 * wrong DOF / body / heading requests must fail with a message.
 */
#include "gw_test.h"

#include <gyrowec/bem.h>
#include <gyrowec/hydro.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

typedef struct tol {
    double w_abs; /* omega: absolute, plus 5e-8 relative (the CSV prints 8 digits) */
    double a, b;  /* relative (b also relative to max|B|) */
    double x;        /* excitation: relative to |X| of the row, plus x_abs * max|X| */
    double x_abs;
    double ainf, c;  /* relative; < 0 = must be absent */
} tol;

static gw_hydro *load(const char *rel, double heading, gw_status expect, gw_test_log *lg)
{
    char path[1024];
    assert_non_null(gw_test_data_path(path, sizeof path, rel));
    gw_hydro_load_params p;
    gw_assert_ok(gw_hydro_load_params_init(&p));
    p.heading = heading;
    p.log = gw_test_log_fn;
    p.log_user = lg;
    gw_hydro *h = NULL;
    gw_status st = gw_hydro_load(path, &p, &h);
    if (st != expect) print_message("%s\n", lg->text);
    gw_assert_status(st, expect);
    return h;
}

static void compare(const char *raw, double heading, const char *csv, const tol *t,
                    int expect_x)
{
    gw_test_log lg, lc;
    memset(&lg, 0, sizeof lg);
    memset(&lc, 0, sizeof lc);
    gw_hydro *h = load(raw, heading, GW_OK, &lg);
    gw_hydro *ref = load(csv, NAN, GW_OK, &lc);
    size_t n = gw_hydro_size(ref);
    assert_int_equal(gw_hydro_size(h), n);
    double bmax = 0, xmax = 0;
    for (size_t i = 0; i < n; ++i) {
        double w, a, b, xr = 0, xi = 0;
        gw_assert_ok(gw_hydro_get(ref, i, &w, &a, &b));
        if (fabs(b) > bmax) bmax = fabs(b);
        if (gw_hydro_has_excitation(ref)) gw_assert_ok(gw_hydro_get_excitation(ref, i, &xr, &xi));
        if (hypot(xr, xi) > xmax) xmax = hypot(xr, xi);
    }
    assert_int_equal(gw_hydro_has_excitation(h), expect_x);
    for (size_t i = 0; i < n; ++i) {
        double w0, a0, b0, w1, a1, b1;
        gw_assert_ok(gw_hydro_get(ref, i, &w0, &a0, &b0));
        gw_assert_ok(gw_hydro_get(h, i, &w1, &a1, &b1));
        gw_assert_near(w1, w0, 5e-8, t->w_abs);
        gw_assert_near(a1, a0, t->a, 0.0);
        gw_assert_near(b1, b0, t->b, t->b * bmax);
        if (expect_x) {
            double r0, i0, r1, i1;
            gw_assert_ok(gw_hydro_get_excitation(ref, i, &r0, &i0));
            gw_assert_ok(gw_hydro_get_excitation(h, i, &r1, &i1));
            double tolx = t->x * hypot(r0, i0) + t->x_abs * xmax;
            gw_assert_near(r1, r0, 0.0, tolx);
            gw_assert_near(i1, i0, 0.0, tolx);
        }
    }
    double v0, v1;
    if (t->ainf >= 0) {
        assert_true(gw_hydro_ainf(ref, &v0));
        assert_true(gw_hydro_ainf(h, &v1));
        gw_assert_near(v1, v0, t->ainf, 0.0);
    } else {
        assert_false(gw_hydro_ainf(h, NULL));
    }
    assert_true(gw_hydro_restoring(ref, &v0));
    assert_true(gw_hydro_restoring(h, &v1));
    gw_assert_near(v1, v0, t->c, 0.0);
    int di, dj, body;
    assert_true(gw_hydro_dof_pair(h, &di, &dj, &body));
    assert_int_equal(di, 5);
    assert_int_equal(dj, 5);
    assert_int_equal(body, 0);
    assert_int_equal(gw_hydro_body_count(h), 1);
    gw_hydro_free(h);
    gw_hydro_free(ref);
}

static void fpso_numeric(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    /* same digits as the CSV's source: only rounding of the 9-digit CSV */
    tol t = {0, 1e-8, 1e-7, 1e-7, 1e-9, 1e-7, 1e-7};
    compare("hydro/raw/wamit_numeric_fpso/fpso.1", M_PI, "hydro/fpso_wamit.csv", &t, 1);
    /* heading NAN = the file's first (0 deg), not the CSV's 180 */
    gw_test_log lg;
    memset(&lg, 0, sizeof lg);
    gw_hydro *h = load("hydro/raw/wamit_numeric_fpso/fpso.1", NAN, GW_OK, &lg);
    double hd = 1.0, rho, g;
    assert_true(gw_hydro_excitation_heading(h, &hd));
    gw_assert_near(hd, 0.0, 0.0, 1e-12);
    assert_true(gw_hydro_heading_count(h) >= 2);
    assert_true(gw_hydro_fluid(h, &rho, &g));
    gw_assert_near(rho, 1025.0, 0, 0);
    gw_assert_near(g, 9.81, 0, 0);
    assert_string_equal(gw_hydro_source_format(h), "WAMIT numeric (.1/.3/.hst)");
    gw_hydro_free(h);
    /* the .3 given instead of the .1 leads to the same data */
    memset(&lg, 0, sizeof lg);
    h = load("hydro/raw/wamit_numeric_fpso/fpso.3", M_PI, GW_OK, &lg);
    assert_int_equal(gw_hydro_size(h), 58);
    gw_hydro_free(h);
}

static void cylinder_out(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    /* .out phases are integer degrees: |dX| <= |X| sin(0.5 deg) ~ 0.0087 |X|;
       restoring has 5 digits in the .out */
    tol t = {1e-6, 2e-6, 2e-6, 0.0095, 2e-6, 2e-6, 1e-4};
    compare("hydro/raw/wamit_out_cylinder/cyl.out", NAN, "hydro/cylinder_wamit.csv", &t, 1);
}

static void cylinder_aqwa_ah1(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    tol t = {0, 1e-7, 1e-7, 1e-7, 1e-9, -1, 1e-7};
    compare("hydro/raw/aqwa_cylinder/cylinder.AH1", 0.0, "hydro/cylinder_aqwa.csv", &t, 1);
    gw_test_log lg;
    memset(&lg, 0, sizeof lg);
    gw_hydro *h = load("hydro/raw/aqwa_cylinder/cylinder.AH1", 0.0, GW_OK, &lg);
    double w, a;
    assert_true(gw_hydro_ainf_high_frequency(h, &w, &a));
    gw_assert_near(w, 100.0, 0, 0);
    gw_assert_near(a, 14.317, 1e-9, 0);
    assert_true(gw_test_log_contains(&lg, "not A_inf"));
    assert_int_equal(gw_hydro_heading_count(h), 3);
    gw_hydro_free(h);
    /* the file's first heading is -180 deg */
    memset(&lg, 0, sizeof lg);
    h = load("hydro/raw/aqwa_cylinder/cylinder.AH1", NAN, GW_OK, &lg);
    double hd;
    assert_true(gw_hydro_excitation_heading(h, &hd));
    gw_assert_near(hd, -M_PI, 1e-12, 0);
    gw_hydro_free(h);
}

static void cylinder_aqwa_lis(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    /* the listing prints force amplitudes with 3 digits (0.5 %), phases with
       2 decimals, frequencies with 5 decimals (the AH1: 7 digits); A, B with
       the AH1's 5 digits, C with 6 (CSV: 5) */
    tol t = {5e-6, 1e-7, 1e-7, 0.0055, 1e-4, -1, 2e-5};
    compare("hydro/raw/aqwa_cylinder/cylinder.LIS", 0.0, "hydro/cylinder_aqwa.csv", &t, 1);
    gw_test_log lg;
    memset(&lg, 0, sizeof lg);
    gw_hydro *h = load("hydro/raw/aqwa_cylinder/cylinder.LIS", 0.0, GW_OK, &lg);
    double w, a, rho, g;
    assert_true(gw_hydro_ainf_high_frequency(h, &w, &a));
    gw_assert_near(a, 14.317, 1e-9, 0);
    assert_true(gw_hydro_fluid(h, &rho, &g));
    gw_assert_near(g, 9.807, 0, 0);
    assert_string_equal(gw_hydro_source_format(h), "AQWA .LIS");
    gw_hydro_free(h);
    /* #21: every heading of the listing (-180, 0, 180 deg, one table each), no
       message about missing force tables, and the TOTAL HYDROSTATIC STIFFNESS
       table as printed (HEAVE/ROLL/PITCH rows, Z RX RY RZ columns) */
    char path[1024];
    assert_non_null(gw_test_data_path(path, sizeof path, "hydro/raw/aqwa_cylinder/cylinder.LIS"));
    gw_hydro_load_params p;
    gw_hydro_load_params_init(&p);
    memset(&lg, 0, sizeof lg);
    p.log = gw_test_log_fn;
    p.log_user = &lg;
    gw_bem *b = NULL;
    gw_assert_ok(gw_bem_load(path, &p, &b));
    assert_int_equal(gw_bem_headings(b), 3);
    static const double deg[3] = {-180.0, 0.0, 180.0};
    for (size_t k = 0; k < 3; ++k) {
        double beta;
        gw_assert_ok(gw_bem_get_heading(b, k, &beta));
        gw_assert_near(beta, deg[k] * M_PI / 180.0, 1e-12, 1e-15);
    }
    assert_false(gw_test_log_contains(&lg, "force tables for"));
    double C[36];
    gw_assert_ok(gw_bem_get_restoring(b, 0, C));
    gw_assert_near(C[6 * 2 + 2], 3.85687e3, 1e-12, 0);
    gw_assert_near(C[6 * 2 + 3], 3.60563e-5, 1e-12, 0);
    gw_assert_near(C[6 * 3 + 3], -6.47657e2, 1e-12, 0);
    gw_assert_near(C[6 * 3 + 4], 1.37017e-3, 1e-12, 0);
    gw_assert_near(C[6 * 4 + 4], -6.47605e2, 1e-12, 0);
    gw_assert_near(C[6 * 4 + 5], -3.39171e-6, 1e-12, 0);
    gw_assert_near(C[0], 0.0, 0, 0);
    gw_bem_free(b);
}

static void cylinder_nemoh(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    tol t = {0, 1e-7, 1e-6, 1e-6, 1e-8, -1, 1e-6};
    compare("hydro/raw/nemoh_v3_cylinder", NAN, "hydro/cylinder_nemoh.csv", &t, 1);
    /* any file of the folder works */
    compare("hydro/raw/nemoh_v3_cylinder/RadiationCoefficients.tec", NAN,
            "hydro/cylinder_nemoh.csv", &t, 1);
    compare("hydro/raw/nemoh_v3_cylinder/Nemoh.cal", NAN, "hydro/cylinder_nemoh.csv", &t, 1);
    gw_test_log lg;
    memset(&lg, 0, sizeof lg);
    gw_hydro *h = load("hydro/raw/nemoh_v3_cylinder/KH.dat", NAN, GW_OK, &lg);
    double rho, g;
    assert_true(gw_hydro_fluid(h, &rho, &g));
    gw_assert_near(rho, 1000.0, 0, 0);
    gw_hydro_free(h);
}

/* The build decides (GW_HAVE_NETCDF is private to the library): ask it. */
static int have_netcdf(void)
{
    char path[1024];
    if (!gw_test_data_path(path, sizeof path,
                           "hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc"))
        return 0;
    gw_hydro *h = NULL;
    gw_status st = gw_hydro_load(path, NULL, &h);
    gw_hydro_free(h);
    return st != GW_EUNSUP;
}

static void ellipsoid_capytaine(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    if (!have_netcdf()) {
        /* built without libnetcdf: a clear GW_EUNSUP */
        gw_test_log lg;
        memset(&lg, 0, sizeof lg);
        gw_hydro *h = load("hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc", NAN,
                           GW_EUNSUP, &lg);
        assert_null(h);
        assert_true(gw_test_log_contains(&lg, "libnetcdf"));
        return;
    }
    tol t = {0, 1e-8, 1e-7, 1e-7, 1e-9, -1, 1e-7};
    compare("hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc", NAN,
            "hydro/ellipsoid_capytaine.csv", &t, 1);
    /* #21.5: the file says water_depth = inf (deep water, as its README says) */
    char path[1024];
    assert_non_null(gw_test_data_path(path, sizeof path,
                                      "hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc"));
    gw_bem *b = NULL;
    gw_assert_ok(gw_bem_load(path, NULL, &b));
    double depth;
    gw_assert_ok(gw_bem_get_fluid(b, NULL, NULL, &depth));
    assert_true(isinf(depth) && depth > 0);
    /* the writer and version the file states (shared/data/hydro/README.md: Capytaine 2.3.1) */
    const char *writer = NULL, *version = NULL;
    gw_assert_ok(gw_bem_get_writer(b, &writer, &version));
    assert_string_equal(writer, "Capytaine");
    assert_string_equal(version, "2.3.1");
    gw_bem_free(b);
}

/* Wrong DOF pair / body / heading: GW_EINVAL with a message naming the file. */
static void wrong_requests(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    static const char *const files[] = {
        "hydro/raw/wamit_numeric_fpso/fpso.1",   "hydro/raw/wamit_out_cylinder/cyl.out",
        "hydro/raw/aqwa_cylinder/cylinder.AH1",  "hydro/raw/aqwa_cylinder/cylinder.LIS",
        "hydro/raw/nemoh_v3_cylinder",
        "hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc",
    };
    size_t nfiles = sizeof files / sizeof *files - (have_netcdf() ? 0 : 1);
    for (size_t k = 0; k < nfiles; ++k) {
        char path[1024];
        assert_non_null(gw_test_data_path(path, sizeof path, files[k]));
        for (int c = 0; c < 2; ++c) {
            gw_hydro_load_params p;
            gw_hydro_load_params_init(&p);
            gw_test_log lg;
            memset(&lg, 0, sizeof lg);
            p.log = gw_test_log_fn;
            p.log_user = &lg;
            if (c == 0) p.body = 3;
            else p.heading = 1.2345; /* 70.7 deg: in none of the files */
            gw_hydro *h = NULL;
            gw_status st = gw_hydro_load(path, &p, &h);
            if (st != GW_EINVAL) print_message("%s: %s\n", files[k], lg.text);
            gw_assert_status(st, GW_EINVAL);
            assert_null(h);
            assert_true(lg.count > 0);
            assert_true(gw_test_log_contains(&lg, c == 0 ? "body" : "heading"));
        }
    }
    /* a pair WAMIT omits by symmetry: (1,2) of the FPSO */
    char path[1024];
    assert_non_null(gw_test_data_path(path, sizeof path, "hydro/raw/wamit_numeric_fpso/fpso.1"));
    gw_hydro_load_params p;
    gw_hydro_load_params_init(&p);
    p.dof_i = 1;
    p.dof_j = 2;
    gw_hydro *h = NULL;
    gw_assert_status(gw_hydro_load(path, &p, &h), GW_EINVAL);
    assert_null(h);
}

/* Other DOF pairs and dimensionalisation exponents: FPSO heave-heave and
   surge-pitch against hand-scaled .1 values (rho = 1000 from the params). */
static void wamit_scaling(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    char path[1024];
    assert_non_null(gw_test_data_path(path, sizeof path, "hydro/raw/wamit_numeric_fpso/fpso.1"));
    gw_hydro_load_params p;
    gw_hydro_load_params_init(&p);
    p.dof_i = 3;
    p.dof_j = 3;
    p.rho = 1000.0;
    p.g = 10.0;
    gw_hydro *h = NULL;
    gw_assert_ok(gw_hydro_load(path, &p, &h));
    /* fpso.1: "0.105000E+01 3 3 ..." is the last row; PER=0 row 1.686129E+05 */
    double w, a, b, v;
    gw_assert_ok(gw_hydro_get(h, gw_hydro_size(h) - 1, &w, &a, &b));
    gw_assert_near(w, 2 * M_PI / 1.05, 1e-12, 0);
    assert_true(gw_hydro_ainf(h, &v));
    gw_assert_near(v, 1000.0 * 1.686129e5, 1e-12, 0);
    assert_true(gw_hydro_restoring(h, &v));
    gw_assert_near(v, 1000.0 * 10.0 * 8.316730e3, 1e-12, 0);
    gw_hydro_free(h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(fpso_numeric),     cmocka_unit_test(cylinder_out),
        cmocka_unit_test(cylinder_aqwa_ah1), cmocka_unit_test(cylinder_aqwa_lis),
        cmocka_unit_test(cylinder_nemoh),   cmocka_unit_test(ellipsoid_capytaine),
        cmocka_unit_test(wrong_requests),   cmocka_unit_test(wamit_scaling),
    };
    return gw_run_tests(tests);
}
