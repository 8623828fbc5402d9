/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * WEC-Sim BEMIO .h5: a fixture written here with the HDF5 API in the layout
 * of WEC-Sim's writeBEMIOH5 (two bodies, known normalised arrays: A / rho,
 * B / (rho w), X / (rho g), C / (rho g); C-order dimensions (dof, Ntot, n)
 * and (dof, nh, n)) is read back and every value compared with the arrays
 * it was written from, dimensionalised. Without libhdf5 the library says
 * GW_EUNSUP (and the fixture cannot be written: the test is skipped).
 */
#include "gw_test.h"

#include <gyrowec/bem.h>
#include <gyrowec/hydro.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#if defined(GW_TEST_HAVE_HDF5)
#include <hdf5.h>

#define NB 2
#define NT (6 * NB)
#define NF 5
#define NH 2

static const double RHO = 1025.0, G = 9.81;
static double wf(int f) { return 0.3 + 0.4 * f; }
static double an(int i, int j, int f) { return 1.0 + 0.1 * i + 0.01 * j + 0.001 * f; }
static double bn(int i, int j, int f) { return 0.5 + 0.02 * i + 0.003 * j + 0.0001 * f; }
static double xre(int i, int h, int f) { return 1.0 + i + 0.1 * h + 0.01 * f; }
static double xim(int i, int h, int f) { return -0.5 * i + 0.2 * h - 0.03 * f; }
static double cn(int b, int i, int j) { return i == j ? 1.0 + i + b : 0.01 * (i + j); }

static void put(hid_t f, const char *path, int rank, const hsize_t *dims, const double *v)
{
    hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl, 1);
    hid_t sp = rank ? H5Screate_simple(rank, dims, NULL) : H5Screate(H5S_SCALAR);
    hid_t d = H5Dcreate2(f, path, H5T_IEEE_F64LE, sp, lcpl, H5P_DEFAULT, H5P_DEFAULT);
    assert_true(d >= 0);
    assert_true(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) >= 0);
    H5Dclose(d);
    H5Sclose(sp);
    H5Pclose(lcpl);
}

/* put() at /body<b + 1>/<rel> */
static void put_body(hid_t f, int b, const char *rel, int rank, const hsize_t *dims,
                     const double *v)
{
    char p[128];
    snprintf(p, sizeof p, "/body%d/%s", b + 1, rel);
    put(f, p, rank, dims, v);
}

/* The whole double dataset at path into v. */
static void get(hid_t f, const char *path, double *v)
{
    hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
    assert_true(d >= 0);
    assert_true(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) >= 0);
    H5Dclose(d);
}

static void put_string(hid_t f, const char *path, const char *text)
{
    hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl, 1);
    hid_t ty = H5Tcopy(H5T_C_S1);
    H5Tset_size(ty, strlen(text));
    hid_t sp = H5Screate(H5S_SCALAR);
    hid_t d = H5Dcreate2(f, path, ty, sp, lcpl, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, ty, H5S_ALL, H5S_ALL, H5P_DEFAULT, text);
    H5Dclose(d);
    H5Sclose(sp);
    H5Tclose(ty);
    H5Pclose(lcpl);
}

/* How the fixture states its scaling. */
typedef struct fixture_opts {
    int scaled;      /* -1: no /simulation_parameters/scaled; 0, 1: a double; 2: h5py's bool True */
    int dimensional; /* the values written are SI (else normalised by rho, rho w, rho g) */
    double disp_vol; /* /body<k>/properties/disp_vol when > 0 */
    const char *code; /* /bem_data/code, NULL = none */
} fixture_opts;

static const char *const NAMES[NB] = {"float", "spar"};

static void put_bool_enum(hid_t f, const char *path, signed char v)
{
    hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl, 1);
    hid_t ty = H5Tenum_create(H5T_NATIVE_SCHAR);
    signed char f0 = 0, t1 = 1;
    H5Tenum_insert(ty, "FALSE", &f0);
    H5Tenum_insert(ty, "TRUE", &t1);
    hid_t sp = H5Screate(H5S_SCALAR);
    hid_t d = H5Dcreate2(f, path, ty, sp, lcpl, H5P_DEFAULT, H5P_DEFAULT);
    assert_true(d >= 0);
    assert_true(H5Dwrite(d, ty, H5S_ALL, H5S_ALL, H5P_DEFAULT, &v) >= 0);
    H5Dclose(d);
    H5Sclose(sp);
    H5Tclose(ty);
    H5Pclose(lcpl);
}

static void write_fixture_opts(const char *path, int deep, const fixture_opts *o)
{
    hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    assert_true(f >= 0);
    double w[NF], T[NF], dir[NH] = {0.0, 45.0};
    for (int k = 0; k < NF; ++k) w[k] = wf(k), T[k] = 2 * 3.14159265358979323846 / w[k];
    hsize_t d1[2] = {NF, 1}, dh[2] = {NH, 1};
    put(f, "/simulation_parameters/w", 2, d1, w);
    put(f, "/simulation_parameters/T", 2, d1, T);
    put(f, "/simulation_parameters/wave_dir", 2, dh, dir);
    put(f, "/simulation_parameters/rho", 0, NULL, &RHO);
    put(f, "/simulation_parameters/g", 0, NULL, &G);
    if (deep) {
        put_string(f, "/simulation_parameters/water_depth", "infinite");
    } else {
        double h = 40.0;
        put(f, "/simulation_parameters/water_depth", 0, NULL, &h);
    }
    if (o->scaled == 0 || o->scaled == 1) {
        double sc = o->scaled;
        hsize_t one[2] = {1, 1};
        put(f, "/simulation_parameters/scaled", 2, one, &sc);
    } else if (o->scaled == 2) {
        put_bool_enum(f, "/simulation_parameters/scaled", 1);
    }
    if (o->code) put_string(f, "/bem_data/code", o->code);
    double sA = o->dimensional ? RHO : 1.0, sX = o->dimensional ? RHO * G : 1.0;
    static double A[6 * NT * NF], B[6 * NT * NF], AI[6 * NT], XR[6 * NH * NF], XI[6 * NH * NF], C[36];
    for (int b = 0; b < NB; ++b) {
        char p[128];
        double v = b + 1, six = 6, start = 6 * b + 1;
        put_body(f, b, "properties/body_number", 0, NULL, &v);
        put_body(f, b, "properties/dof", 0, NULL, &six);
        put_body(f, b, "properties/dof_start", 0, NULL, &start);
        snprintf(p, sizeof p, "/body%d/properties/name", b + 1);
        put_string(f, p, NAMES[b]);
        if (o->disp_vol > 0) put_body(f, b, "properties/disp_vol", 0, NULL, &o->disp_vol);
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < NT; ++j) {
                AI[i * NT + j] = sA * 0.5 * an(6 * b + i, j, 0);
                for (int k = 0; k < NF; ++k) {
                    A[(i * NT + j) * NF + k] = sA * an(6 * b + i, j, k);
                    B[(i * NT + j) * NF + k] = sA * (o->dimensional ? wf(k) : 1.0) * bn(6 * b + i, j, k);
                }
            }
        for (int i = 0; i < 6; ++i)
            for (int h = 0; h < NH; ++h)
                for (int k = 0; k < NF; ++k) {
                    XR[(i * NH + h) * NF + k] = sX * xre(6 * b + i, h, k);
                    XI[(i * NH + h) * NF + k] = sX * xim(6 * b + i, h, k);
                }
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) C[6 * i + j] = sX * cn(b, i, j);
        hsize_t dr[3] = {6, NT, NF}, di[2] = {6, NT}, dx[3] = {6, NH, NF}, dc[2] = {6, 6};
        put_body(f, b, "hydro_coeffs/added_mass/all", 3, dr, A);
        put_body(f, b, "hydro_coeffs/added_mass/inf_freq", 2, di, AI);
        put_body(f, b, "hydro_coeffs/radiation_damping/all", 3, dr, B);
        put_body(f, b, "hydro_coeffs/excitation/re", 3, dx, XR);
        put_body(f, b, "hydro_coeffs/excitation/im", 3, dx, XI);
        put_body(f, b, "hydro_coeffs/linear_restoring_stiffness", 2, dc, C);
    }
    H5Fclose(f);
}

static void write_fixture(const char *path, int deep)
{
    fixture_opts o = {-1, 0, 0.0, NULL};
    write_fixture_opts(path, deep, &o);
}

/* Load params that log into lg. */
static gw_hydro_load_params logged(gw_test_log *lg)
{
    gw_hydro_load_params p;
    gw_hydro_load_params_init(&p);
    GW_TEST_LOG_INTO(p, *lg);
    return p;
}

/* A, B and A_inf of every body pair of b against the fixture's arrays in SI;
   transposed: held as BEMIO's readNEMOH stores them, A[I][J] = an(J, I). */
static void check_radiation(const gw_bem *b, int transposed)
{
    double A[36 * NF], B[36 * NF], ai[36];
    for (int bi = 0; bi < NB; ++bi)
        for (int bj = 0; bj < NB; ++bj) {
            gw_assert_ok(gw_bem_get_radiation(b, (size_t)bi, (size_t)bj, A, B));
            gw_assert_ok(gw_bem_get_ainf(b, (size_t)bi, (size_t)bj, ai));
            for (int r = 0; r < 6; ++r)
                for (int c = 0; c < 6; ++c) {
                    int I = 6 * bi + r, J = 6 * bj + c; /* force I, motion J */
                    if (transposed) {
                        int t = I;
                        I = J;
                        J = t;
                    }
                    gw_assert_near(ai[6 * r + c], RHO * 0.5 * an(I, J, 0), 1e-14, 0);
                    for (int k = 0; k < NF; ++k) {
                        gw_assert_near(A[36 * k + 6 * r + c], RHO * an(I, J, k), 1e-14, 0);
                        gw_assert_near(B[36 * k + 6 * r + c], RHO * wf(k) * bn(I, J, k), 1e-14, 0);
                    }
                }
        }
}

/* Every value of the file at path against the SI arrays the fixture was
   built from; returns the loaded gw_bem (gw_bem_free it). */
static gw_bem *load_si(const char *path, gw_test_log *lg)
{
    gw_hydro_load_params p = logged(lg);
    gw_bem *b = NULL;
    gw_status st = gw_bem_load(path, &p, &b);
    if (st != GW_OK) print_message("%s\n", lg->text);
    gw_assert_ok(st);
    assert_int_equal(gw_bem_bodies(b), NB);
    assert_int_equal(gw_bem_frequencies(b), NF);
    assert_int_equal(gw_bem_headings(b), NH);
    double w[NF], xr[6 * NF], xi[6 * NF], C[36];
    gw_assert_ok(gw_bem_get_omega(b, w));
    for (int k = 0; k < NF; ++k) gw_assert_near(w[k], wf(k), 1e-15, 0);
    check_radiation(b, 0);
    for (int bb = 0; bb < NB; ++bb) {
        gw_assert_ok(gw_bem_get_restoring(b, (size_t)bb, C));
        for (int i = 0; i < 36; ++i) gw_assert_near(C[i], RHO * G * cn(bb, i / 6, i % 6), 1e-14, 0);
        for (int h = 0; h < NH; ++h) {
            gw_assert_ok(gw_bem_get_excitation(b, (size_t)bb, (size_t)h, xr, xi));
            for (int k = 0; k < NF; ++k)
                for (int d = 0; d < 6; ++d) {
                    gw_assert_near(xr[6 * k + d], RHO * G * xre(6 * bb + d, h, k), 1e-14, 0);
                    gw_assert_near(xi[6 * k + d], RHO * G * xim(6 * bb + d, h, k), 1e-14, 1e-12);
                }
        }
    }
    return b;
}

/* A file gw_bem_load refuses with status st, saying why: lg gets the log. */
static void load_refused(const char *path, gw_status st, gw_test_log *lg)
{
    gw_hydro_load_params p = logged(lg);
    gw_bem *b = NULL;
    gw_assert_status(gw_bem_load(path, &p, &b), st);
    assert_null(b);
}

/* Issue 21 class 1: the scaled flag when present (a double or h5py's bool),
   the order of magnitude when absent (A33 / C33^1.5, A33 / disp_vol), and
   the decision logged. A33 of the fixture is 1.2 normalised (1254 kg SI),
   C33 = 3 (30166 N/m SI): the SI numbers must come out the same every way. */
static void scaled_flag(void **state)
{
    (void)state;
    static const struct {
        fixture_opts o;
        const char *log;
    } cases[] = {
        {{0, 0, 0.0, NULL}, "scaled = 0"},
        {{1, 1, 0.0, NULL}, "scaled = 1"},
        {{2, 1, 0.0, NULL}, "scaled = 1"},
        {{-1, 1, 0.0, NULL}, "A33 / C33^1.5"},
        {{-1, 0, 0.0, NULL}, "A33 / C33^1.5"},
        {{-1, 1, 2.0, NULL}, "A33 / disp_vol"},
        {{-1, 0, 2.0, NULL}, "A33 / disp_vol"},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
        char path[1024];
        snprintf(path, sizeof path, "%s/bemio_scaled_%zu.h5", gw_test_tmp_dir(), c);
        write_fixture_opts(path, 0, &cases[c].o);
        gw_test_log lg;
        gw_bem_free(load_si(path, &lg));
        assert_true(gw_test_log_contains(&lg, cases[c].log));
        assert_true(gw_test_log_contains(&lg, cases[c].o.dimensional ? "dimensional SI"
                                                                     : "normalised"));
    }
}

/* No /simulation_parameters/scaled and no heave added mass (A33 = 0 in
   added_mass/all): the order of magnitude is judged by C33 / disp_vol^(2/3),
   about 1 normalised (here 3 / 2^(2/3) = 1.9) and rho g times that
   dimensional (1.9e4), the split at sqrt(rho g) = 100. Both the normalised
   and the SI file must come out SI: C33 = rho g cn, A11 = rho an, X = rho g x. */
static void scaled_by_restoring(void **state)
{
    (void)state;
    for (int dim = 0; dim < 2; ++dim) {
        char path[1024];
        snprintf(path, sizeof path, "%s/bemio_scaled_c33_%d.h5", gw_test_tmp_dir(), dim);
        fixture_opts o = {-1, dim, 2.0, NULL};
        write_fixture_opts(path, 0, &o);
        static double A[6 * NT * NF];
        hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
        assert_true(f >= 0);
        get(f, "/body1/hydro_coeffs/added_mass/all", A);
        for (int k = 0; k < NF; ++k) A[(2 * NT + 2) * NF + k] = 0.0; /* A33 of body 1 */
        hid_t d = H5Dopen2(f, "/body1/hydro_coeffs/added_mass/all", H5P_DEFAULT);
        assert_true(d >= 0);
        assert_true(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, A) >= 0);
        H5Dclose(d);
        H5Fclose(f);
        gw_test_log lg;
        gw_hydro_load_params p = logged(&lg);
        gw_bem *b = NULL;
        gw_assert_ok(gw_bem_load(path, &p, &b));
        assert_true(gw_test_log_contains(&lg, "C33 / disp_vol^(2/3)"));
        assert_true(gw_test_log_contains(&lg, dim ? "dimensional SI" : "normalised"));
        double C[36], Ar[36 * NF], Br[36 * NF], xr[6 * NF], xi[6 * NF];
        gw_assert_ok(gw_bem_get_restoring(b, 0, C));
        gw_assert_near(C[6 * 2 + 2], RHO * G * cn(0, 2, 2), 1e-14, 0);
        gw_assert_near(C[6 * 4 + 4], RHO * G * cn(0, 4, 4), 1e-14, 0);
        gw_assert_ok(gw_bem_get_radiation(b, 0, 0, Ar, Br));
        gw_assert_near(Ar[36 * 1 + 0], RHO * an(0, 0, 1), 1e-14, 0);
        gw_assert_near(Br[36 * 1 + 0], RHO * wf(1) * bn(0, 0, 1), 1e-14, 0);
        gw_assert_near(Ar[36 * 1 + 6 * 2 + 2], 0.0, 0, 0);
        gw_assert_ok(gw_bem_get_excitation(b, 0, 0, xr, xi));
        gw_assert_near(xr[6 * 1 + 4], RHO * G * xre(4, 0, 1), 1e-14, 0);
        int rs = -1;
        const char *basis = NULL;
        gw_assert_ok(gw_bem_get_rescaled(b, &rs, &basis));
        assert_int_equal(rs, !dim);
        gw_bem_free(b);
    }
}

/* Issue 21 class 8: /bem_data/code = NEMOH. BEMIO's readNEMOH stores A and B
   as (motion, force), so the fixture's non-symmetric an(i, j) written at
   (i, j) is A of force j due to motion i: gw_bem must hold A[J][I] = an(I, J),
   off-diagonal terms and the cross-body blocks included. The provenance
   getters report what the file states. */
static void nemoh_transposed(void **state)
{
    (void)state;
    char path[1024];
    snprintf(path, sizeof path, "%s/bemio_nemoh.h5", gw_test_tmp_dir());
    fixture_opts o = {0, 0, 0.0, "NEMOH"};
    write_fixture_opts(path, 1, &o);
    gw_test_log lg;
    gw_hydro_load_params p = logged(&lg);
    gw_bem *b = NULL;
    gw_assert_ok(gw_bem_load(path, &p, &b));
    assert_true(gw_test_log_contains(&lg, "read transposed"));
    check_radiation(b, 1);
    double A[36 * NF];
    /* the transposition is real: A12 (force 1, motion 2) differs from A21 */
    gw_assert_ok(gw_bem_get_radiation(b, 0, 0, A, NULL));
    assert_true(fabs(A[1] - A[6]) > 1.0);
    const char *s = NULL, *v = NULL;
    int rs = -1;
    gw_assert_ok(gw_bem_get_solver(b, &s));
    assert_string_equal(s, "NEMOH");
    gw_assert_ok(gw_bem_get_writer(b, &s, &v));
    assert_string_equal(s, "WEC-Sim BEMIO (writeBEMIOH5)");
    assert_string_equal(v, "");
    for (size_t k = 0; k < NB; ++k) {
        gw_assert_ok(gw_bem_get_body_name(b, k, &s));
        assert_string_equal(s, NAMES[k]);
    }
    gw_assert_status(gw_bem_get_body_name(b, NB, &s), GW_ESIZE);
    gw_assert_ok(gw_bem_get_rescaled(b, &rs, &s));
    assert_int_equal(rs, 1);
    assert_string_equal(s, "/simulation_parameters/scaled = 0");
    gw_assert_ok(gw_bem_get_format(b, &s));
    assert_string_equal(s, "WEC-Sim BEMIO .h5");
    gw_bem_free(b);
    /* without the code the same file reads untransposed (as WAMIT data) */
    snprintf(path, sizeof path, "%s/bemio_nemoh_nocode.h5", gw_test_tmp_dir());
    write_fixture_opts(path, 1, &o);
    hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
    H5Ldelete(f, "/bem_data/code", H5P_DEFAULT);
    H5Fclose(f);
    gw_assert_ok(gw_bem_load(path, NULL, &b));
    gw_assert_ok(gw_bem_get_radiation(b, 0, 1, A, NULL));
    gw_assert_near(A[6 * 0 + 1], RHO * an(0, 7, 0), 1e-14, 0);
    gw_assert_status(gw_bem_get_solver(b, &s), GW_ESTATE);
    gw_bem_free(b);
}

/* Issue 21 class 9: the pre-1.0 bemio layout (/body0/hydro/am) is named, not
   reported as a broken Capytaine dataset. */
static void pre10_layout(void **state)
{
    (void)state;
    char path[1024];
    snprintf(path, sizeof path, "%s/bemio_pre10.h5", gw_test_tmp_dir());
    hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    double v[6 * 6 * 4] = {1.0};
    hsize_t d[3] = {6, 6, 4};
    put(f, "/body0/hydro/am/all", 3, d, v);
    put(f, "/body0/hydro/rd/all", 3, d, v);
    H5Fclose(f);
    gw_test_log lg;
    load_refused(path, GW_EUNSUP, &lg);
    assert_true(gw_test_log_contains(&lg, "pre-1.0 bemio"));
    assert_true(gw_test_log_contains(&lg, "/body0/hydro/am found"));
    assert_false(gw_test_log_contains(&lg, "Capytaine"));
}

/* gw_bem_write_h5 writes what WEC-Sim's readBEMIOH5 reads outside a `try`
   (source/functions/BEMIO/readBEMIOH5.m), normalised as writeBEMIOH5 does
   (scaled = 0: A / rho, B / (rho w), X and C / (rho g)). */
static void export_layout(void **state)
{
    (void)state;
    char src[1024], out[1024];
    snprintf(src, sizeof src, "%s/bemio_export_src.h5", gw_test_tmp_dir());
    snprintf(out, sizeof out, "%s/bemio_export_out.h5", gw_test_tmp_dir());
    write_fixture(src, 0);
    gw_bem *b = NULL;
    gw_assert_ok(gw_bem_load(src, NULL, &b));
    const double cg[6] = {0.1, 0.2, -0.3, 5.0, 0.0, -1.0}, cb[6] = {0.0, 0.0, -0.6, 5.0, 0.0, -2.0};
    const double vol[2] = {12.5, 3.25}, badv[2] = {1.0, -1.0}, nanv[2] = {1.0, NAN};
    gw_assert_status(gw_bem_write_h5_bodies(b, out, cg, cb, badv), GW_EINVAL);
    gw_assert_status(gw_bem_write_h5_bodies(b, out, cg, cb, nanv), GW_ENONFINITE);
    gw_assert_ok(gw_bem_write_h5_bodies(b, out, cg, cb, vol));
    gw_bem_free(b);
    static const char *const req[] = {
        "/simulation_parameters/scaled", "/simulation_parameters/wave_dir",
        "/simulation_parameters/water_depth", "/simulation_parameters/w",
        "/simulation_parameters/T", "/simulation_parameters/rho", "/simulation_parameters/g",
        "/body2/properties/name", "/body2/properties/body_number", "/body2/properties/cg",
        "/body2/properties/cb", "/body2/properties/disp_vol", "/body2/properties/dof",
        "/body2/properties/dof_start", "/body2/properties/dof_end",
        "/body2/hydro_coeffs/linear_restoring_stiffness", "/body2/hydro_coeffs/excitation/re",
        "/body2/hydro_coeffs/excitation/im", "/body2/hydro_coeffs/added_mass/all",
        "/body2/hydro_coeffs/added_mass/inf_freq", "/body2/hydro_coeffs/radiation_damping/all",
        "/body2/hydro_coeffs/radiation_damping/impulse_response_fun/K",
        "/body2/hydro_coeffs/radiation_damping/impulse_response_fun/t", "/bem_data/code"};
    hid_t f = H5Fopen(out, H5F_ACC_RDONLY, H5P_DEFAULT);
    assert_true(f >= 0);
    for (size_t k = 0; k < sizeof req / sizeof req[0]; ++k) {
        hid_t d = H5Dopen2(f, req[k], H5P_DEFAULT);
        if (d < 0) print_message("missing %s\n", req[k]);
        assert_true(d >= 0);
        H5Dclose(d);
    }
    double sc = -1, A[6 * NT * NF], X[6 * NH * NF], C[36], K0[6 * NT * 1001];
    get(f, "/simulation_parameters/scaled", &sc);
    assert_true(sc == 0.0);
    hid_t d = H5Dopen2(f, "/body2/hydro_coeffs/added_mass/all", H5P_DEFAULT);
    hid_t sp = H5Dget_space(d);
    hsize_t dims[3];
    assert_int_equal(H5Sget_simple_extent_dims(sp, dims, NULL), 3);
    assert_true(dims[0] == 6 && dims[1] == NT && dims[2] == NF);
    H5Sclose(sp);
    H5Dclose(d);
    get(f, "/body2/hydro_coeffs/added_mass/all", A);
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < NT; ++j)
            for (int k = 0; k < NF; ++k)
                gw_assert_near(A[(i * NT + j) * NF + k], an(6 + i, j, k), 1e-14, 0);
    get(f, "/body2/hydro_coeffs/excitation/re", X);
    for (int i = 0; i < 6; ++i)
        for (int h = 0; h < NH; ++h)
            for (int k = 0; k < NF; ++k)
                gw_assert_near(X[(i * NH + h) * NF + k], xre(6 + i, h, k), 1e-14, 0);
    get(f, "/body1/hydro_coeffs/linear_restoring_stiffness", C);
    for (int i = 0; i < 36; ++i) gw_assert_near(C[i], cn(0, i / 6, i % 6), 1e-14, 0);
    /* K(0)/rho = (2/pi) int B/rho dw: the trapezoid of the (linear) B/rho */
    get(f, "/body1/hydro_coeffs/radiation_damping/impulse_response_fun/K", K0);
    double trap = 0.0;
    for (int k = 0; k + 1 < NF; ++k)
        trap += 0.5 * (wf(k) * bn(2, 2, k) + wf(k + 1) * bn(2, 2, k + 1)) * (wf(k + 1) - wf(k));
    gw_assert_near(K0[(2 * NT + 2) * 1001], 2.0 / 3.14159265358979323846 * trap, 1e-13, 0);
    double g3[3], v1 = 0;
    get(f, "/body2/properties/cg", g3);
    assert_true(g3[0] == 5.0 && g3[1] == 0.0 && g3[2] == -1.0);
    get(f, "/body2/properties/disp_vol", &v1);
    assert_true(v1 == 3.25);
    assert_true(H5Aexists_by_name(f, "/body2/properties/disp_vol", "gyrowec_placeholder",
                                  H5P_DEFAULT) == 0);
    H5Fclose(f);
    /* with the volume stated the magnitude rule agrees with the flag: no warning */
    gw_test_log lg;
    gw_hydro_load_params p = logged(&lg);
    gw_assert_ok(gw_bem_load(out, &p, &b));
    assert_false(gw_test_log_contains(&lg, "warning"));
    gw_bem_free(b);
}

static void round_trip(void **state)
{
    (void)state;
    for (int deep = 0; deep < 2; ++deep) {
        char path[1024];
        snprintf(path, sizeof path, "%s/bemio_fixture_%d.h5", gw_test_tmp_dir(), deep);
        write_fixture(path, deep);
        gw_test_log lg;
        gw_bem *b = load_si(path, &lg);
        double beta, rho, g, depth;
        gw_assert_ok(gw_bem_get_heading(b, 1, &beta));
        gw_assert_near(beta, 3.14159265358979323846 / 4, 1e-15, 0);
        gw_assert_ok(gw_bem_get_fluid(b, &rho, &g, &depth));
        gw_assert_near(rho, RHO, 0, 0);
        gw_assert_near(g, G, 0, 0);
        if (deep) assert_true(isinf(depth));
        else gw_assert_near(depth, 40.0, 0, 0);
        gw_bem_free(b);
        /* gw_hydro_load: body 1 (0-based), pitch-pitch */
        gw_hydro_load_params p = logged(&lg);
        p.body = 1;
        gw_hydro *hy = NULL;
        gw_assert_ok(gw_hydro_load(path, &p, &hy));
        assert_string_equal(gw_hydro_source_format(hy), "WEC-Sim BEMIO .h5");
        double w1, a1, b1;
        gw_assert_ok(gw_hydro_get(hy, 2, &w1, &a1, &b1));
        gw_assert_near(a1, RHO * an(10, 10, 2), 1e-14, 0);
        gw_hydro_free(hy);
    }
}

/* A dimension that does not match (a transposed writer): refused with a message. */
static void wrong_shape(void **state)
{
    (void)state;
    char path[1024];
    snprintf(path, sizeof path, "%s/bemio_bad.h5", gw_test_tmp_dir());
    write_fixture(path, 1);
    hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
    H5Ldelete(f, "/body2/hydro_coeffs/radiation_damping/all", H5P_DEFAULT);
    static double v[NF * NT * 6];
    hsize_t d[3] = {NF, NT, 6};
    put(f, "/body2/hydro_coeffs/radiation_damping/all", 3, d, v);
    H5Fclose(f);
    gw_test_log lg;
    load_refused(path, GW_EPARSE, &lg);
    assert_true(gw_test_log_contains(&lg, "dimensions do not match"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(round_trip), cmocka_unit_test(wrong_shape),
                                       cmocka_unit_test(scaled_flag), cmocka_unit_test(scaled_by_restoring), cmocka_unit_test(nemoh_transposed),
                                       cmocka_unit_test(pre10_layout), cmocka_unit_test(export_layout)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}

#else

int main(void)
{
    printf("[  SKIP    ] test_hydro_bemio: built without libhdf5 (the fixture cannot be written)\n");
    return 77;
}

#endif
