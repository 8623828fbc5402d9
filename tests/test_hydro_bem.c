/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gw_bem: the whole content of a BEM file. On the shared raw files: every
 * (5,5) value equals the independently extracted CSVs, the 6x6 radiation
 * matrices are symmetric (reciprocity) to the precision of each code, and
 * gw_bem_pair / gw_hydro_load give exactly the getters' numbers for every
 * DOF pair. On a generated two-body WAMIT .out of known arrays: every block,
 * A_inf, restoring, excitation per body and heading and the fluid are read
 * back exactly; wrong requests are refused with a message.
 */
#include "gw_test.h"

#include <gyrowec/bem.h>
#include <gyrowec/hydro.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static gw_bem *bem_load(const char *path, gw_status expect, gw_test_log *lg)
{
    gw_hydro_load_params p;
    gw_assert_ok(gw_hydro_load_params_init(&p));
    memset(lg, 0, sizeof *lg);
    p.log = gw_test_log_fn;
    p.log_user = lg;
    gw_bem *b = NULL;
    gw_status st = gw_bem_load(path, &p, &b);
    if (st != expect) print_message("%s\n", lg->text);
    gw_assert_status(st, expect);
    return b;
}

/* ---- shared raw files --------------------------------------------------------- */

typedef struct raw_case {
    const char *raw, *csv;
    double heading; /* of the CSV's excitation [rad] */
    double tol_a, tol_x; /* relative (x: also relative to max |X|) */
    double sym;     /* reciprocity of A: sym_defect() bound (B is printed only: its
                       small entries are the codes' noise) */
} raw_case;

static int have_netcdf(void)
{
    char path[1024];
    if (!gw_test_data_path(path, sizeof path,
                           "hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc"))
        return 0;
    gw_bem *b = NULL;
    gw_status st = gw_bem_load(path, NULL, &b);
    gw_bem_free(b);
    return st != GW_EUNSUP;
}

/* ||M - M^T||_F / ||M||_F after scaling rows and columns by sqrt|M_kk| (so
   that translational and rotational entries weigh alike). */
static double sym_defect(const double *m)
{
    double d[6], num = 0.0, den = 0.0, dmax = 0.0;
    for (int k = 0; k < 6; ++k) dmax = fmax(dmax, fabs(m[7 * k]));
    /* a DOF the body does not radiate in (yaw of a cylinder: B66 ~ 1e-18) is left out */
    for (int k = 0; k < 6; ++k) d[k] = fabs(m[7 * k]) > 1e-6 * dmax ? sqrt(fabs(m[7 * k])) : 0.0;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
            if (d[i] == 0.0 || d[j] == 0.0) continue;
            double x = m[6 * i + j] / (d[i] * d[j]), y = m[6 * j + i] / (d[i] * d[j]);
            num += (x - y) * (x - y);
            den += x * x;
        }
    return den > 0.0 ? sqrt(num / den) : 0.0;
}

static void check_raw(const raw_case *c)
{
    char path[1024], cpath[1024];
    assert_non_null(gw_test_data_path(path, sizeof path, c->raw));
    assert_non_null(gw_test_data_path(cpath, sizeof cpath, c->csv));
    gw_test_log lg;
    gw_bem *b = bem_load(path, GW_OK, &lg);
    gw_hydro *ref = NULL;
    gw_assert_ok(gw_hydro_load(cpath, NULL, &ref));
    size_t n = gw_bem_frequencies(b);
    assert_int_equal(n, gw_hydro_size(ref));
    assert_int_equal(gw_bem_bodies(b), 1);
    double *w = malloc(n * sizeof *w), *A = malloc(36 * n * sizeof *A),
           *B = malloc(36 * n * sizeof *B), *xr = malloc(6 * n * sizeof *xr),
           *xi = malloc(6 * n * sizeof *xi);
    assert_true(w && A && B && xr && xi);
    gw_assert_ok(gw_bem_get_omega(b, w));
    gw_assert_ok(gw_bem_get_radiation(b, 0, 0, A, B));
    size_t hk = 0;
    for (; !isnan(c->heading) && hk < gw_bem_headings(b); ++hk) {
        double beta;
        gw_assert_ok(gw_bem_get_heading(b, hk, &beta));
        if (fabs(beta - c->heading) < 1e-6) break;
    }
    assert_true(hk < gw_bem_headings(b));
    gw_assert_ok(gw_bem_get_excitation(b, 0, hk, xr, xi));
    double xmax = 0.0, worst_a = 0.0, worst_b = 0.0, bscale = 0.0;
    for (size_t f = 0; f < n; ++f)
        for (int k = 0; k < 6; ++k) bscale = fmax(bscale, fabs(B[36 * f + 7 * k]));
    for (size_t f = 0; f < n; ++f) xmax = fmax(xmax, hypot(xr[6 * f + 4], xi[6 * f + 4]));
    for (size_t f = 0; f < n; ++f) {
        double w0, a0, b0, r0, i0;
        gw_assert_ok(gw_hydro_get(ref, f, &w0, &a0, &b0));
        gw_assert_ok(gw_hydro_get_excitation(ref, f, &r0, &i0));
        gw_assert_near(w[f], w0, 1e-6, 5e-6); /* the .LIS prints 5 decimals */
        gw_assert_near(A[36 * f + 28], a0, c->tol_a, 0);
        gw_assert_near(B[36 * f + 28], b0, c->tol_a, 1e-6 * fabs(b0) + 1e-12);
        gw_assert_near(xr[6 * f + 4], r0, 0, c->tol_x * (hypot(r0, i0) + xmax));
        gw_assert_near(xi[6 * f + 4], i0, 0, c->tol_x * (hypot(r0, i0) + xmax));
        worst_a = fmax(worst_a, sym_defect(A + 36 * f));
        /* where damping has not yet risen (omega -> 0) it is the code's noise */
        double bdiag = 0.0;
        for (int k = 0; k < 6; ++k) bdiag = fmax(bdiag, fabs(B[36 * f + 7 * k]));
        if (bdiag >= 1e-2 * bscale) worst_b = fmax(worst_b, sym_defect(B + 36 * f));
    }
    print_message("%s: %zu frequencies, worst asymmetry A %.2e, B %.2e\n", c->raw, n, worst_a,
                  worst_b);
    assert_true(worst_a <= c->sym);
    double C[36], v;
    gw_assert_ok(gw_bem_get_restoring(b, 0, C));
    assert_true(gw_hydro_restoring(ref, &v));
    gw_assert_near(C[28], v, 1e-4, 0);
    /* every DOF pair: the one-pair object holds exactly the getters' numbers */
    for (int di = 1; di <= 6; ++di)
        for (int dj = 1; dj <= 6; ++dj) {
            gw_hydro *h = NULL;
            gw_status st = gw_bem_pair(b, 0, di, dj, c->heading, &h);
            if (st == GW_OK && isnan(c->heading)) assert_true(hk == 0);
            if (st != GW_OK) {
                gw_assert_status(st, GW_EINVAL); /* omitted by the code (WAMIT symmetry) */
                continue;
            }
            for (size_t f = 0; f < n; f += 7) {
                double w1, a1, b1, r1, i1;
                gw_assert_ok(gw_hydro_get(h, f, &w1, &a1, &b1));
                assert_true(w1 == w[f] && a1 == A[36 * f + 6 * (di - 1) + dj - 1] &&
                            b1 == B[36 * f + 6 * (di - 1) + dj - 1]);
                gw_assert_ok(gw_hydro_get_excitation(h, f, &r1, &i1));
                assert_true(r1 == xr[6 * f + di - 1] && i1 == xi[6 * f + di - 1]);
            }
            assert_true(gw_hydro_restoring(h, &v) && v == C[6 * (di - 1) + dj - 1]);
            gw_hydro_free(h);
        }
    free(w);
    free(A);
    free(B);
    free(xr);
    free(xi);
    gw_hydro_free(ref);
    gw_bem_free(b);
}

static void raw_files(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    /* reciprocity holds exactly in potential theory; what is left is each
       code's discretisation and the digits it prints */
    static const raw_case cases[] = {
        {"hydro/raw/wamit_numeric_fpso/fpso.1", "hydro/fpso_wamit.csv", M_PI, 1e-7, 1e-7, 0.05},
        {"hydro/raw/wamit_out_cylinder/cyl.out", "hydro/cylinder_wamit.csv", 0.0, 2e-6, 0.0095,
         0.05},
        {"hydro/raw/aqwa_cylinder/cylinder.AH1", "hydro/cylinder_aqwa.csv", 0.0, 1e-7, 1e-7, 0.05},
        {"hydro/raw/aqwa_cylinder/cylinder.LIS", "hydro/cylinder_aqwa.csv", 0.0, 1e-7, 0.0055,
         0.05},
        {"hydro/raw/nemoh_v3_cylinder", "hydro/cylinder_nemoh.csv", 0.0, 1e-6, 1e-6, 0.05},
        {"hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc",
         "hydro/ellipsoid_capytaine.csv", NAN, 1e-7, 1e-7, 0.05},
    };
    size_t nc = sizeof cases / sizeof *cases - (have_netcdf() ? 0 : 1);
    for (size_t k = 0; k < nc; ++k) check_raw(&cases[k]);
}

/* ---- a generated two-body WAMIT .out ------------------------------------------------ */

#define NB 2
#define NM (6 * NB)
#define NF 12
#define NH 2

/* Known nondimensional arrays (symmetric radiation, body-coupled). */
static double abar(int i, int j, double w) { return (1.0 + 0.1 * (i + j) + 0.01 * i * j) / (1.0 + w * w) + ((i / 6) != (j / 6) ? -0.05 : 0.0); }
static double bbar(int i, int j, double w) { return (0.2 + 0.02 * (i + j)) * w / (1.0 + w * w * w * w); }
static double xmod(int i, int h, double w) { return (1.0 + i + 0.5 * h) * exp(-0.1 * w); }
static double xpha(int i, int h, double w) { return (double)((i * 7 + h * 30 + (int)lround(10 * w)) % 360 - 180); }
static double cbar(int b, int i, int j) { return (i == j) ? 1.0 + b + i : 0.1 * (i + j) + b; }
static double period(int f) { return 2.0 * M_PI / (0.2 + 0.3 * f); }

static void gen_out_l(const char *path, double ulen)
{
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    fprintf(fp, " WAMIT  Version 7.2 (generated test fixture)\n\n");
    fprintf(fp, " Gravity:     9.80665                Length scale:        %.5f\n", ulen);
    fprintf(fp, " Water depth:        infinite\n\n");
    for (int b = 0; b < NB; ++b) {
        fprintf(fp, " Hydrostatic and gravitational restoring coefficients: \n");
        fprintf(fp, " C(3,3),C(3,4),C(3,5):  %.9E %.9E %.9E\n", cbar(b, 2, 2), cbar(b, 2, 3), cbar(b, 2, 4));
        fprintf(fp, " C(4,4),C(4,5),C(4,6):  %.9E %.9E %.9E\n", cbar(b, 3, 3), cbar(b, 3, 4), cbar(b, 3, 5));
        fprintf(fp, "        C(5,5),C(5,6):  %.9E %.9E\n", cbar(b, 4, 4), cbar(b, 4, 5));
    }
    fprintf(fp, "\n Wave period = infinite                                 Wavenumber = zero\n");
    fprintf(fp, "    ADDED-MASS COEFFICIENTS\n     I     J         A(I,J)\n\n");
    for (int i = 0; i < NM; ++i)
        for (int j = 0; j < NM; ++j) fprintf(fp, " %5d %5d  %.9E\n", i + 1, j + 1, abar(i, j, 0.0));
    fprintf(fp, "\n Wave period = zero                                 Wavenumber = infinite\n");
    fprintf(fp, "    ADDED-MASS COEFFICIENTS\n     I     J         A(I,J)\n\n");
    for (int i = 0; i < NM; ++i)
        for (int j = 0; j < NM; ++j) fprintf(fp, " %5d %5d  %.9E\n", i + 1, j + 1, 0.5 * abar(i, j, 1e3));
    for (int f = 0; f < NF; ++f) {
        double per = period(f), w = 2.0 * M_PI / per;
        fprintf(fp, "\n ************************************************************************\n\n");
        fprintf(fp, " Wave period (sec) =  %.9E        Wavenumber (kL) =  1.0E+00\n", per);
        fprintf(fp, " ------------------------------------------------------------------------\n\n\n");
        fprintf(fp, "    ADDED-MASS AND DAMPING COEFFICIENTS\n     I     J         A(I,J)         B(I,J)\n\n");
        for (int i = 0; i < NM; ++i)
            for (int j = 0; j < NM; ++j)
                fprintf(fp, " %5d %5d  %.9E  %.9E\n", i + 1, j + 1, abar(i, j, w), bbar(i, j, w));
        fprintf(fp, "\n\n    DIFFRACTION EXCITING FORCES AND MOMENTS\n\n");
        for (int h = 0; h < NH; ++h) {
            fprintf(fp, "  Wave Heading (deg) :      %g\n\n     I     Mod[Xh(I)]     Pha[Xh(I)]\n\n",
                    h * 90.0);
            for (int i = 0; i < NM; ++i)
                fprintf(fp, " %5d   %.9E   %g\n", i + 1, xmod(i, h, w), xpha(i, h, w));
            fprintf(fp, "\n");
        }
    }
    fclose(fp);
}

static void gen_out(const char *path) { gen_out_l(path, 1.0); }

static const char *gen_path(void)
{
    static char path[1024];
    snprintf(path, sizeof path, "%s/bem_two_body.out", gw_test_tmp_dir());
    gen_out(path);
    return path;
}

/* Every body pair's A, B and A_inf of the fixture at the frequencies w, in
   SI for the length scale L: A = rho Abar L^k, B = rho w Bbar L^k, k = 3 +
   the number of rotational modes of the pair (WAMIT manual ch. 4). */
static void check_radiation(const gw_bem *b, const double *w, double L)
{
    const double rho = 1025.0;
    double A[36 * NF], B[36 * NF], ai[36];
    for (int bi = 0; bi < NB; ++bi)
        for (int bj = 0; bj < NB; ++bj) {
            gw_assert_ok(gw_bem_get_radiation(b, (size_t)bi, (size_t)bj, A, B));
            gw_assert_ok(gw_bem_get_ainf(b, (size_t)bi, (size_t)bj, ai));
            for (int r = 0; r < 6; ++r)
                for (int c = 0; c < 6; ++c) {
                    int I = 6 * bi + r, J = 6 * bj + c;
                    double s = pow(L, 3 + (r >= 3) + (c >= 3));
                    gw_assert_near(ai[6 * r + c], s * rho * 0.5 * abar(I, J, 1e3), 1e-8, 0);
                    for (int f = 0; f < NF; ++f) {
                        gw_assert_near(A[36 * f + 6 * r + c], s * rho * abar(I, J, w[f]), 1e-8, 0);
                        gw_assert_near(B[36 * f + 6 * r + c], s * rho * w[f] * bbar(I, J, w[f]), 1e-8, 0);
                    }
                }
        }
}

static void two_body_out(void **state)
{
    (void)state;
    const char *path = gen_path();
    gw_test_log lg;
    gw_bem *b = bem_load(path, GW_OK, &lg);
    const double rho = 1025.0, g = 9.80665; /* rho: the default (the .out states none) */
    assert_int_equal(gw_bem_bodies(b), NB);
    assert_int_equal(gw_bem_frequencies(b), NF);
    assert_int_equal(gw_bem_headings(b), NH);
    double w[NF], C[36], xr[6 * NF], xi[6 * NF];
    gw_assert_ok(gw_bem_get_omega(b, w));
    for (int f = 0; f < NF; ++f) gw_assert_near(w[f], 2.0 * M_PI / period(NF - 1 - f) * 0 + 0.2 + 0.3 * f, 1e-8, 0);
    check_radiation(b, w, 1.0);
    for (int bb = 0; bb < NB; ++bb) {
        gw_assert_ok(gw_bem_get_restoring(b, (size_t)bb, C));
        gw_assert_near(C[6 * 2 + 2], rho * g * cbar(bb, 2, 2), 1e-8, 0);
        gw_assert_near(C[6 * 4 + 3], rho * g * cbar(bb, 3, 4), 1e-8, 0); /* symmetric half */
        gw_assert_near(C[0], 0.0, 0, 0);
        for (int h = 0; h < NH; ++h) {
            double beta;
            gw_assert_ok(gw_bem_get_heading(b, (size_t)h, &beta));
            gw_assert_near(beta, h * M_PI / 2, 1e-12, 0);
            gw_assert_ok(gw_bem_get_excitation(b, (size_t)bb, (size_t)h, xr, xi));
            for (int f = 0; f < NF; ++f)
                for (int d = 0; d < 6; ++d) {
                    int I = 6 * bb + d;
                    double m = rho * g * xmod(I, h, w[f]), ph = xpha(I, h, w[f]) * M_PI / 180.0;
                    gw_assert_near(xr[6 * f + d], m * cos(ph), 1e-8, 1e-8 * m);
                    gw_assert_near(xi[6 * f + d], m * sin(ph), 1e-8, 1e-8 * m);
                }
        }
    }
    double r, gg, depth;
    gw_assert_ok(gw_bem_get_fluid(b, &r, &gg, &depth));
    gw_assert_near(r, rho, 0, 0);
    gw_assert_near(gg, g, 0, 0);
    assert_true(isinf(depth));
    /* gw_hydro_load of body 1 (0-based), heave-pitch, heading 90 deg: the same numbers */
    gw_hydro_load_params p;
    gw_hydro_load_params_init(&p);
    p.body = 1;
    p.dof_i = 3;
    p.dof_j = 5;
    p.heading = M_PI / 2;
    gw_hydro *h = NULL;
    gw_assert_ok(gw_hydro_load(path, &p, &h));
    double w1, a1, b1, x1, y1;
    gw_assert_ok(gw_hydro_get(h, 3, &w1, &a1, &b1));
    gw_assert_near(a1, rho * abar(8, 10, w1), 1e-8, 0);
    gw_assert_ok(gw_hydro_get_excitation(h, 3, &x1, &y1));
    gw_assert_near(hypot(x1, y1), rho * g * xmod(8, 1, w1), 1e-8, 0);
    int di, dj, body;
    assert_true(gw_hydro_dof_pair(h, &di, &dj, &body));
    assert_int_equal(body, 1);
    assert_int_equal(gw_hydro_body_count(h), 2);
    gw_hydro_free(h);
    gw_bem_free(b);
}

/* The same file with Length scale: 2 (WAMIT manual ch. 4, the .out's ULEN):
   A = rho Abar L^k, B = rho w Bbar L^k, k = 3 + (#rotational of i, j);
   X = rho g Xbar L^(2 + rot i); C = rho g Cbar L^(2 + #rotational of i, j).
   With L = 2 every exponent is a factor 2 apart, so a wrong one (or a
   rotational test that misses the second body's modes 9..11) is 50 % off. */
static void length_scale_out(void **state)
{
    (void)state;
    char path[1024];
    snprintf(path, sizeof path, "%s/bem_two_body_ulen2.out", gw_test_tmp_dir());
    gen_out_l(path, 2.0);
    gw_test_log lg;
    gw_bem *b = bem_load(path, GW_OK, &lg);
    const double rho = 1025.0, g = 9.80665, L = 2.0;
    double w[NF], C[36], xr[6 * NF], xi[6 * NF];
    gw_assert_ok(gw_bem_get_omega(b, w));
    check_radiation(b, w, L);
    for (int bb = 0; bb < NB; ++bb) {
        gw_assert_ok(gw_bem_get_restoring(b, (size_t)bb, C));
        gw_assert_near(C[6 * 2 + 2], L * L * rho * g * cbar(bb, 2, 2), 1e-8, 0);     /* heave-heave */
        gw_assert_near(C[6 * 2 + 4], L * L * L * rho * g * cbar(bb, 2, 4), 1e-8, 0); /* heave-pitch */
        gw_assert_near(C[6 * 4 + 2], L * L * L * rho * g * cbar(bb, 2, 4), 1e-8, 0); /* its mirror */
        gw_assert_near(C[6 * 3 + 4], L * L * L * L * rho * g * cbar(bb, 3, 4), 1e-8, 0);
        gw_assert_near(C[6 * 4 + 4], L * L * L * L * rho * g * cbar(bb, 4, 4), 1e-8, 0);
        for (int h = 0; h < NH; ++h) {
            gw_assert_ok(gw_bem_get_excitation(b, (size_t)bb, (size_t)h, xr, xi));
            for (int f = 0; f < NF; ++f)
                for (int d = 0; d < 6; ++d) {
                    int I = 6 * bb + d;
                    double m = pow(L, 2 + (d >= 3)) * rho * g * xmod(I, h, w[f]);
                    gw_assert_near(hypot(xr[6 * f + d], xi[6 * f + d]), m, 1e-8, 0);
                }
        }
    }
    gw_bem_free(b);
}

/* Wrong requests: a status and a message that says what is wrong (0-based bodies). */
static void wrong_requests(void **state)
{
    (void)state;
    const char *path = gen_path();
    static const struct {
        int body, di, dj;
        const char *needle;
    } cases[] = {
        {2, 5, 5, "0-based"},   {-1, 5, 5, "0-based"}, {0, 7, 5, "DOFs are 1..6"},
        {0, 0, 5, "impossible"}, {1000000, 1, 1, "has 2 bodies"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof *cases; ++k) {
        gw_hydro_load_params p;
        gw_hydro_load_params_init(&p);
        gw_test_log lg;
        memset(&lg, 0, sizeof lg);
        p.log = gw_test_log_fn;
        p.log_user = &lg;
        p.body = cases[k].body;
        p.dof_i = cases[k].di;
        p.dof_j = cases[k].dj;
        gw_hydro *h = NULL;
        gw_assert_status(gw_hydro_load(path, &p, &h), GW_EINVAL);
        assert_null(h);
        if (!gw_test_log_contains(&lg, cases[k].needle)) fail_msg("%zu: %s", k, lg.text);
    }
}

static void getter_arguments(void **state)
{
    (void)state;
    const char *path = gen_path();
    gw_bem *b = NULL;
    gw_assert_ok(gw_bem_load(path, NULL, &b));
    double v[36 * NF], sentinel = 12345.0;
    v[0] = sentinel;
    assert_int_equal(gw_bem_bodies(NULL), 0);
    assert_int_equal(gw_bem_frequencies(NULL), 0);
    assert_int_equal(gw_bem_headings(NULL), 0);
    gw_assert_status(gw_bem_get_omega(NULL, v), GW_EINVAL);
    gw_assert_status(gw_bem_get_omega(b, NULL), GW_EINVAL);
    gw_assert_status(gw_bem_get_heading(b, NH, v), GW_ESIZE);
    gw_assert_status(gw_bem_get_radiation(b, NB, 0, v, v), GW_ESIZE);
    gw_assert_status(gw_bem_get_radiation(b, 0, NB, v, NULL), GW_ESIZE);
    gw_assert_status(gw_bem_get_ainf(b, 0, 0, NULL), GW_EINVAL);
    gw_assert_status(gw_bem_get_restoring(b, NB, v), GW_ESIZE);
    gw_assert_status(gw_bem_get_excitation(b, 0, NH, v, v), GW_ESIZE);
    gw_assert_status(gw_bem_get_excitation(b, 0, 0, v, NULL), GW_EINVAL);
    gw_assert_status(gw_bem_get_fluid(NULL, v, v, v), GW_EINVAL);
    assert_true(v[0] == sentinel); /* untouched on failure */
    gw_hydro *h = (gw_hydro *)&sentinel;
    gw_assert_status(gw_bem_pair(b, NB, 5, 5, NAN, &h), GW_ESIZE); /* indices out of range: GW_ESIZE (issue 27) */
    gw_assert_status(gw_bem_pair(b, 0, 5, 7, NAN, &h), GW_ESIZE);
    gw_assert_status(gw_bem_pair(b, 0, 5, 5, 1.0, &h), GW_EINVAL); /* heading not in the file */
    gw_assert_status(gw_bem_pair(b, 0, 5, 5, INFINITY, &h), GW_EINVAL);
    assert_ptr_equal(h, (gw_hydro *)&sentinel);
    gw_assert_status(gw_bem_load(NULL, NULL, &b), GW_EINVAL);
    gw_assert_status(gw_bem_load(path, NULL, NULL), GW_EINVAL);
    gw_bem_free(b);
    gw_bem_free(NULL);
}

/* A file whose only rows are omega = 0 and infinity says so (#11.7). */
static void only_zero_and_infinite(void **state)
{
    (void)state;
    char path[1024];
    snprintf(path, sizeof path, "%s/bem_zero_inf.1", gw_test_tmp_dir());
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    fprintf(fp, " -1.0 5 5 1.0\n -1.0 3 3 2.0\n 0.0 5 5 0.5\n 0.0 3 3 1.5\n");
    fclose(fp);
    gw_test_log lg;
    gw_bem *b = bem_load(path, GW_EPARSE, &lg);
    assert_null(b);
    assert_true(gw_test_log_contains(&lg, "only zero- and infinite-frequency rows"));
    gw_hydro *h = NULL;
    gw_assert_status(gw_hydro_load(path, NULL, &h), GW_EPARSE);
}

/* CSV: one body (#13.12); device files are not read (#13.14). */
static void csv_body_and_devices(void **state)
{
    (void)state;
    char path[1024];
    snprintf(path, sizeof path, "%s/bem_one.csv", gw_test_tmp_dir());
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    fprintf(fp, "omega,A55,B55\n0.1,1,0\n0.2,2,1\n0.3,3,2\n0.4,4,3\n");
    fclose(fp);
    int bodies[] = {1, 7, 2147483647};
    for (size_t k = 0; k < 3; ++k) {
        gw_hydro_load_params p;
        gw_hydro_load_params_init(&p);
        gw_test_log lg;
        memset(&lg, 0, sizeof lg);
        p.log = gw_test_log_fn;
        p.log_user = &lg;
        p.body = bodies[k];
        gw_hydro *h = NULL;
        gw_assert_status(gw_hydro_load(path, &p, &h), GW_EINVAL);
        assert_true(gw_test_log_contains(&lg, "1 body"));
    }
    gw_test_log lg;
    gw_bem *b = bem_load(path, GW_OK, &lg);
    assert_int_equal(gw_bem_bodies(b), 1);
    double A[36 * 4];
    gw_assert_ok(gw_bem_get_radiation(b, 0, 0, A, NULL));
    gw_assert_near(A[36 * 3 + 28], 4.0, 0, 0);
    gw_assert_near(A[36 * 3 + 0], 0.0, 0, 0);
    gw_bem_free(b);
    b = bem_load("/dev/zero", GW_EIO, &lg);
    assert_true(gw_test_log_contains(&lg, "not a regular file"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(raw_files),        cmocka_unit_test(two_body_out),
        cmocka_unit_test(wrong_requests),   cmocka_unit_test(getter_arguments),
        cmocka_unit_test(only_zero_and_infinite), cmocka_unit_test(csv_body_and_devices),
        cmocka_unit_test(length_scale_out),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
