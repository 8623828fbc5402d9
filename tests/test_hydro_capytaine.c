/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Capytaine layouts (issue #11.5), from NetCDF fixtures written here with
 * libnetcdf: Capytaine 2.x leaves unsolved frequencies as NaN rows (they are
 * skipped, one message each, the rest loads); a body_name dimension of
 * length 1 on the coefficient variables (Capytaine 1.2) is accepted. The
 * dataset has two bodies ("a__Heave" style DOF names), so all blocks and the
 * e^{-iwt} -> e^{+iwt} conjugation are checked on known arrays.
 */
#include "gw_test.h"

#include <gyrowec/bem.h>
#include <gyrowec/hydro.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#if defined(GW_TEST_HAVE_NETCDF)
#include <netcdf.h>

#define NF 7
#define ND 12
#define NH 2
#define SL 16

static const char *const names[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
static double wf(int f) { return 0.2 + 0.3 * f; }
static double av(int f, int j, int i) { return 100.0 + f + 0.1 * j + 0.01 * i; }
static double bv(int f, int j, int i) { return 10.0 + 0.5 * f + 0.2 * j + 0.03 * i; }

#define NC(x) assert_int_equal((x), NC_NOERR)

static void write_nc(const char *path, int body_name, int nan_rows)
{
    int nc, d_om, d_rd, d_id, d_wd, d_cx, d_sl, d_bn = -1;
    NC(nc_create(path, NC_CLOBBER, &nc));
    NC(nc_def_dim(nc, "omega", NF, &d_om));
    NC(nc_def_dim(nc, "radiating_dof", ND, &d_rd));
    NC(nc_def_dim(nc, "influenced_dof", ND, &d_id));
    NC(nc_def_dim(nc, "wave_direction", NH, &d_wd));
    NC(nc_def_dim(nc, "complex", 2, &d_cx));
    NC(nc_def_dim(nc, "string_len", SL, &d_sl));
    if (body_name) NC(nc_def_dim(nc, "body_name", 1, &d_bn));
    int v_om, v_wd, v_am, v_bd, v_ex, v_rn, v_in, v_rho, v_g;
    NC(nc_def_var(nc, "omega", NC_DOUBLE, 1, &d_om, &v_om));
    NC(nc_def_var(nc, "wave_direction", NC_DOUBLE, 1, &d_wd, &v_wd));
    int da[4], k = 0;
    if (body_name) da[k++] = d_bn;
    da[k++] = d_om;
    da[k++] = d_rd;
    da[k++] = d_id;
    NC(nc_def_var(nc, "added_mass", NC_DOUBLE, k, da, &v_am));
    NC(nc_def_var(nc, "radiation_damping", NC_DOUBLE, k, da, &v_bd));
    int dx[5], kx = 0;
    if (body_name) dx[kx++] = d_bn;
    dx[kx++] = d_om;
    dx[kx++] = d_wd;
    dx[kx++] = d_id;
    dx[kx++] = d_cx;
    NC(nc_def_var(nc, "excitation_force", NC_DOUBLE, kx, dx, &v_ex));
    int dn[2] = {d_rd, d_sl}, di[2] = {d_id, d_sl};
    NC(nc_def_var(nc, "radiating_dof", NC_CHAR, 2, dn, &v_rn));
    NC(nc_def_var(nc, "influenced_dof", NC_CHAR, 2, di, &v_in));
    NC(nc_def_var(nc, "rho", NC_DOUBLE, 0, NULL, &v_rho));
    NC(nc_def_var(nc, "g", NC_DOUBLE, 0, NULL, &v_g));
    NC(nc_enddef(nc));
    double om[NF], wd[NH] = {0.0, 1.5707963267948966}, rho = 1000.0, g = 9.81;
    for (int f = 0; f < NF; ++f) om[f] = wf(f);
    NC(nc_put_var_double(nc, v_om, om));
    NC(nc_put_var_double(nc, v_wd, wd));
    static double A[NF * ND * ND], B[NF * ND * ND], X[NF * NH * ND * 2];
    for (int f = 0; f < NF; ++f)
        for (int j = 0; j < ND; ++j)
            for (int i = 0; i < ND; ++i) {
                int bad = f < nan_rows;
                A[(f * ND + j) * ND + i] = bad ? NAN : av(f, j, i);
                B[(f * ND + j) * ND + i] = bad ? NAN : bv(f, j, i);
            }
    for (int f = 0; f < NF; ++f)
        for (int h = 0; h < NH; ++h)
            for (int i = 0; i < ND; ++i) {
                X[((f * NH + h) * ND + i) * 2] = f + h + i;
                X[((f * NH + h) * ND + i) * 2 + 1] = 0.5 * (f - h - i);
            }
    NC(nc_put_var_double(nc, v_am, A));
    NC(nc_put_var_double(nc, v_bd, B));
    NC(nc_put_var_double(nc, v_ex, X));
    char txt[ND * SL];
    memset(txt, 0, sizeof txt);
    for (int d = 0; d < ND; ++d) snprintf(txt + d * SL, SL, "%s__%s", d < 6 ? "float" : "buoy", names[d % 6]);
    NC(nc_put_var_text(nc, v_rn, txt));
    NC(nc_put_var_text(nc, v_in, txt));
    NC(nc_put_var_double(nc, v_rho, &rho));
    NC(nc_put_var_double(nc, v_g, &g));
    NC(nc_close(nc));
}

static void layouts(void **state)
{
    (void)state;
    for (int variant = 0; variant < 2; ++variant) {
        char path[1024];
        snprintf(path, sizeof path, "%s/capy_%d.nc", gw_test_tmp_dir(), variant);
        int nan_rows = variant == 0 ? 2 : 0;
        write_nc(path, variant == 1, nan_rows);
        gw_hydro_load_params p;
        gw_hydro_load_params_init(&p);
        gw_test_log lg;
        memset(&lg, 0, sizeof lg);
        p.log = gw_test_log_fn;
        p.log_user = &lg;
        gw_bem *b = NULL;
        gw_status st = gw_bem_load(path, &p, &b);
        if (st == GW_EUNSUP) {
            assert_true(gw_test_log_contains(&lg, "libnetcdf"));
            skip();
        }
        if (st != GW_OK) print_message("%s\n", lg.text);
        gw_assert_ok(st);
        size_t n = NF - (size_t)nan_rows;
        assert_int_equal(gw_bem_bodies(b), 2);
        assert_int_equal(gw_bem_frequencies(b), n);
        if (nan_rows) {
            assert_true(gw_test_log_contains(&lg, "omega[0]"));
            assert_true(gw_test_log_contains(&lg, "omega[1]"));
            assert_true(gw_test_log_contains(&lg, "NaN"));
        }
        double w[NF], A[36 * NF], B[36 * NF], xr[6 * NF], xi[6 * NF];
        gw_assert_ok(gw_bem_get_omega(b, w));
        gw_assert_ok(gw_bem_get_radiation(b, 1, 0, A, B)); /* rows: buoy forces, cols: float motions */
        for (size_t q = 0; q < n; ++q) {
            int f = (int)q + nan_rows;
            gw_assert_near(w[q], wf(f), 1e-15, 0);
            /* A[I][J]: I influenced (force) = buoy Heave (8), J radiating = float Pitch (4) */
            gw_assert_near(A[36 * q + 6 * 2 + 4], av(f, 4, 8), 1e-15, 0);
            gw_assert_near(B[36 * q + 6 * 2 + 4], bv(f, 4, 8), 1e-15, 0);
        }
        gw_assert_ok(gw_bem_get_excitation(b, 1, 1, xr, xi));
        for (size_t q = 0; q < n; ++q) {
            int f = (int)q + nan_rows;
            gw_assert_near(xr[6 * q + 3], f + 1 + 9, 1e-15, 0);
            gw_assert_near(xi[6 * q + 3], -0.5 * (f - 1 - 9), 1e-15, 0); /* conjugated */
        }
        gw_bem_free(b);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(layouts)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}

#else

int main(void)
{
    printf("[  SKIP    ] test_hydro_capytaine: built without libnetcdf (the fixtures cannot be written)\n");
    return 77;
}

#endif
