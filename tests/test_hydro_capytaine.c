/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Capytaine layouts (issue #11.5), from NetCDF fixtures written here with
 * libnetcdf: Capytaine 2.x leaves unsolved frequencies as NaN rows (they are
 * skipped, one message each, the rest loads); a body_name dimension of
 * length 1 on the coefficient variables (Capytaine 1.2) is accepted. The
 * dataset has two bodies ("a__Heave" style DOF names), so all blocks and the
 * e^{-iwt} -> e^{+iwt} conjugation are checked on known arrays.
 * Issue #21: the same dataset with NetCDF-4 variable-length string DOF names
 * (Capytaine 2.1); Capytaine 1.2 with two bodies solved separately
 * (body_name of length 2 on every coefficient, DOF names without prefix,
 * diffraction + Froude-Krylov forces): two bodies, no coupling blocks, a
 * message; Capytaine 1.2's hydrostatic_stiffness(body_name, hydrostatic_S)
 * with and without S<i><j> labels (symmetric 6x6); water_depth = inf (deep
 * water is +Inf), a finite depth, NaN (not stated).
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

static void write_nc(const char *path, int body_name, int nan_rows, int strings)
{
    int nc, d_om, d_rd, d_id, d_wd, d_cx, d_sl, d_bn = -1;
    NC(nc_create(path, NC_CLOBBER | (strings ? NC_NETCDF4 : 0), &nc));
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
    if (strings) { /* NetCDF-4 variable-length strings (Capytaine 2.1) */
        NC(nc_def_var(nc, "radiating_dof", NC_STRING, 1, &d_rd, &v_rn));
        NC(nc_def_var(nc, "influenced_dof", NC_STRING, 1, &d_id, &v_in));
    } else {
        NC(nc_def_var(nc, "radiating_dof", NC_CHAR, 2, dn, &v_rn));
        NC(nc_def_var(nc, "influenced_dof", NC_CHAR, 2, di, &v_in));
    }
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
    if (strings) {
        const char *sp[ND];
        for (int d = 0; d < ND; ++d) sp[d] = txt + d * SL;
        NC(nc_put_var_string(nc, v_rn, sp));
        NC(nc_put_var_string(nc, v_in, sp));
    } else {
        NC(nc_put_var_text(nc, v_rn, txt));
        NC(nc_put_var_text(nc, v_in, txt));
    }
    NC(nc_put_var_double(nc, v_rho, &rho));
    NC(nc_put_var_double(nc, v_g, &g));
    NC(nc_close(nc));
}

static void layouts(void **state)
{
    (void)state;
    for (int variant = 0; variant < 3; ++variant) {
        char path[1024];
        snprintf(path, sizeof path, "%s/capy_%d.nc", gw_test_tmp_dir(), variant);
        int nan_rows = variant == 0 ? 2 : 0;
        write_nc(path, variant == 1, nan_rows, variant == 2); /* 2: NC_STRING DOF names (#21.3) */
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

/* ---- Capytaine 1.2, bodies solved separately (issue #21.2, #21.4, #21.5) ---------- */

#define SF 6 /* frequencies */
#define SH 2 /* headings */

static double sw(int f) { return 0.3 + 0.25 * f; }
static double sa(int b, int f, int j, int i) { return 1000.0 * (b + 1) + 10.0 * f + j + 0.1 * i; }
static double sb(int b, int f, int j, int i) { return 50.0 * (b + 1) + 2.0 * f + 0.3 * j + 0.07 * i; }
static double sdf(int b, int f, int h, int i, int c) { return (c ? -0.5 : 1.0) * (b + 1) * (f + 1 + h + 0.1 * i); }
static double sfk(int b, int f, int h, int i, int c) { return (c ? 0.25 : 2.0) * (b + 2) * (1 + 0.5 * f - h + 0.2 * i); }
/* S<i><j> of body b */
static double sS(int b, int i, int j) { return 1000.0 * (b + 1) + 10.0 * i + j; }

typedef struct sep_opts {
    int nb;         /* length of body_name (1: one body, Capytaine 1.2 single) */
    int strings;    /* DOF names / body names / S labels as NC_STRING */
    int labels;     /* hydrostatic_S coordinate with labels (in a permuted order) */
    double depth;   /* water_depth */
    int no_depth;   /* no water_depth variable */
    int classic;    /* NetCDF classic (CDF-1) instead of NetCDF-4 (needs strings = 0) */
} sep_opts;

/* Label order of the labelled variant: a permutation of the six, to prove labels are used. */
static const int lab_order[6][2] = {{5, 5}, {3, 4}, {4, 4}, {3, 3}, {4, 5}, {3, 5}};
static const int def_order[6][2] = {{3, 3}, {3, 4}, {3, 5}, {4, 4}, {4, 5}, {5, 5}};

static void write_sep(const char *path, const sep_opts *o)
{
    int nc, d_bn, d_om, d_rd, d_id, d_wd, d_cx, d_sl, d_hs;
    const int nb = o->nb;
    NC(nc_create(path, NC_CLOBBER | (o->classic ? 0 : NC_NETCDF4), &nc));
    NC(nc_def_dim(nc, "body_name", (size_t)nb, &d_bn));
    NC(nc_def_dim(nc, "omega", SF, &d_om));
    NC(nc_def_dim(nc, "radiating_dof", 6, &d_rd));
    NC(nc_def_dim(nc, "influenced_dof", 6, &d_id));
    NC(nc_def_dim(nc, "wave_direction", SH, &d_wd));
    NC(nc_def_dim(nc, "complex", 2, &d_cx));
    NC(nc_def_dim(nc, "hydrostatic_S", 6, &d_hs));
    NC(nc_def_dim(nc, "string_len", SL, &d_sl));
    int v_om, v_wd, v_am, v_bd, v_df, v_fk, v_hs, v_rn, v_in, v_bname, v_sl = -1, v_rho, v_g, v_h;
    NC(nc_def_var(nc, "omega", NC_DOUBLE, 1, &d_om, &v_om));
    NC(nc_def_var(nc, "wave_direction", NC_DOUBLE, 1, &d_wd, &v_wd));
    int da[4] = {d_bn, d_om, d_rd, d_id}, dx[5] = {d_bn, d_om, d_wd, d_id, d_cx}, dh[2] = {d_bn, d_hs};
    NC(nc_def_var(nc, "added_mass", NC_DOUBLE, 4, da, &v_am));
    NC(nc_def_var(nc, "radiation_damping", NC_DOUBLE, 4, da, &v_bd));
    NC(nc_def_var(nc, "diffraction_force", NC_DOUBLE, 5, dx, &v_df));
    NC(nc_def_var(nc, "Froude_Krylov_force", NC_DOUBLE, 5, dx, &v_fk));
    NC(nc_def_var(nc, "hydrostatic_stiffness", NC_DOUBLE, 2, dh, &v_hs));
    nc_type tn = o->strings ? NC_STRING : NC_CHAR;
    int dn[2] = {d_rd, d_sl}, di[2] = {d_id, d_sl}, db[2] = {d_bn, d_sl}, ds[2] = {d_hs, d_sl};
    NC(nc_def_var(nc, "radiating_dof", tn, o->strings ? 1 : 2, dn, &v_rn));
    NC(nc_def_var(nc, "influenced_dof", tn, o->strings ? 1 : 2, di, &v_in));
    NC(nc_def_var(nc, "body_name", tn, o->strings ? 1 : 2, db, &v_bname));
    if (o->labels) NC(nc_def_var(nc, "hydrostatic_S", tn, o->strings ? 1 : 2, ds, &v_sl));
    NC(nc_def_var(nc, "rho", NC_DOUBLE, 0, NULL, &v_rho));
    NC(nc_def_var(nc, "g", NC_DOUBLE, 0, NULL, &v_g));
    if (!o->no_depth) NC(nc_def_var(nc, "water_depth", NC_DOUBLE, 0, NULL, &v_h));
    NC(nc_enddef(nc));
    double om[SF], wd[SH] = {0.0, 3.141592653589793}, rho = 1025.0, g = 9.81;
    for (int f = 0; f < SF; ++f) om[f] = sw(f);
    NC(nc_put_var_double(nc, v_om, om));
    NC(nc_put_var_double(nc, v_wd, wd));
    static double A[2 * SF * 36], B[2 * SF * 36], DF[2 * SF * SH * 12], FK[2 * SF * SH * 12], S[12];
    for (int b = 0; b < nb; ++b)
        for (int f = 0; f < SF; ++f)
            for (int j = 0; j < 6; ++j)
                for (int i = 0; i < 6; ++i) {
                    A[((b * SF + f) * 6 + j) * 6 + i] = sa(b, f, j, i);
                    B[((b * SF + f) * 6 + j) * 6 + i] = sb(b, f, j, i);
                }
    for (int b = 0; b < nb; ++b)
        for (int f = 0; f < SF; ++f)
            for (int h = 0; h < SH; ++h)
                for (int i = 0; i < 6; ++i)
                    for (int c = 0; c < 2; ++c) {
                        DF[(((b * SF + f) * SH + h) * 6 + i) * 2 + c] = sdf(b, f, h, i, c);
                        FK[(((b * SF + f) * SH + h) * 6 + i) * 2 + c] = sfk(b, f, h, i, c);
                    }
    const int(*ord)[2] = o->labels ? lab_order : def_order;
    for (int b = 0; b < nb; ++b)
        for (int k = 0; k < 6; ++k) S[b * 6 + k] = sS(b, ord[k][0], ord[k][1]);
    NC(nc_put_var_double(nc, v_am, A));
    NC(nc_put_var_double(nc, v_bd, B));
    NC(nc_put_var_double(nc, v_df, DF));
    NC(nc_put_var_double(nc, v_fk, FK));
    NC(nc_put_var_double(nc, v_hs, S));
    char dtxt[6 * SL], btxt[2 * SL], stxt[6 * SL];
    memset(dtxt, 0, sizeof dtxt);
    memset(btxt, 0, sizeof btxt);
    memset(stxt, 0, sizeof stxt);
    for (int d = 0; d < 6; ++d) snprintf(dtxt + d * SL, SL, "%s", names[d]); /* no body prefix */
    for (int b = 0; b < nb; ++b) snprintf(btxt + b * SL, SL, "%s", b ? "spar" : "float");
    for (int k = 0; k < 6; ++k) snprintf(stxt + k * SL, SL, "S%d%d", ord[k][0], ord[k][1]);
    if (o->strings) {
        const char *dp[6], *bp[2], *spt[6];
        for (int d = 0; d < 6; ++d) dp[d] = dtxt + d * SL, spt[d] = stxt + d * SL;
        for (int b = 0; b < nb; ++b) bp[b] = btxt + b * SL;
        NC(nc_put_var_string(nc, v_rn, dp));
        NC(nc_put_var_string(nc, v_in, dp));
        NC(nc_put_var_string(nc, v_bname, bp));
        if (o->labels) NC(nc_put_var_string(nc, v_sl, spt));
    } else {
        NC(nc_put_var_text(nc, v_rn, dtxt));
        NC(nc_put_var_text(nc, v_in, dtxt));
        NC(nc_put_var_text(nc, v_bname, btxt));
        if (o->labels) NC(nc_put_var_text(nc, v_sl, stxt));
    }
    NC(nc_put_var_double(nc, v_rho, &rho));
    NC(nc_put_var_double(nc, v_g, &g));
    if (!o->no_depth) NC(nc_put_var_double(nc, v_h, &o->depth));
    NC(nc_close(nc));
}

static gw_bem *load_sep(const sep_opts *o, const char *name, gw_test_log *lg)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", gw_test_tmp_dir(), name);
    write_sep(path, o);
    gw_hydro_load_params p;
    gw_hydro_load_params_init(&p);
    memset(lg, 0, sizeof *lg);
    p.log = gw_test_log_fn;
    p.log_user = lg;
    gw_bem *b = NULL;
    gw_status st = gw_bem_load(path, &p, &b);
    if (st != GW_OK) print_message("%s\n", lg->text);
    gw_assert_ok(st);
    return b;
}

/* #21.2: two bodies solved separately: each body's 6x6 from its body_name slice,
   zero coupling blocks, a message; excitation = diffraction + Froude-Krylov, conjugated. */
static void separate_bodies(void **state)
{
    (void)state;
    for (int v = 0; v < 3; ++v) {
        /* 0: NetCDF-4, char names; 1: NetCDF-4 strings; 2: classic, labelled S, deep */
        sep_opts o = {2, v == 1, v == 2, v == 2 ? INFINITY : 40.0, 0, v == 2};
        static const char *const fn[3] = {"capy12_sep.nc", "capy12_sep_str.nc", "capy12_sep_classic.nc"};
        gw_test_log lg;
        gw_bem *b = load_sep(&o, fn[v], &lg);
        assert_int_equal(gw_bem_bodies(b), 2);
        assert_int_equal(gw_bem_frequencies(b), SF);
        assert_int_equal(gw_bem_headings(b), SH);
        assert_true(gw_test_log_contains(&lg, "solved separately"));
        assert_true(gw_test_log_contains(&lg, "without coupling blocks"));
        assert_true(gw_test_log_contains(&lg, "'spar'"));
        const char *bn = NULL;
        gw_assert_ok(gw_bem_get_body_name(b, 0, &bn));
        assert_string_equal(bn, "float");
        gw_assert_ok(gw_bem_get_body_name(b, 1, &bn));
        assert_string_equal(bn, "spar");
        if (v == 2) {
            double depth, C[36];
            gw_assert_ok(gw_bem_get_fluid(b, NULL, NULL, &depth));
            assert_true(isinf(depth) && depth > 0);
            gw_assert_ok(gw_bem_get_restoring(b, 1, C));
            gw_assert_near(C[6 * 4 + 2], sS(1, 3, 5), 1e-15, 0); /* S35 of body 2, mirrored */
        }
        double w[SF], A[36 * SF], B[36 * SF], xr[6 * SF], xi[6 * SF];
        gw_assert_ok(gw_bem_get_omega(b, w));
        for (int bi = 0; bi < 2; ++bi) {
            gw_assert_ok(gw_bem_get_radiation(b, (size_t)bi, (size_t)bi, A, B));
            for (int f = 0; f < SF; ++f) {
                gw_assert_near(w[f], sw(f), 1e-15, 0);
                for (int i = 0; i < 6; ++i)
                    for (int j = 0; j < 6; ++j) {
                        /* row i = influenced (force), column j = radiating (motion) */
                        gw_assert_near(A[36 * f + 6 * i + j], sa(bi, f, j, i), 1e-15, 0);
                        gw_assert_near(B[36 * f + 6 * i + j], sb(bi, f, j, i), 1e-15, 0);
                    }
            }
            for (int h = 0; h < SH; ++h) {
                gw_assert_ok(gw_bem_get_excitation(b, (size_t)bi, (size_t)h, xr, xi));
                for (int f = 0; f < SF; ++f)
                    for (int i = 0; i < 6; ++i) {
                        gw_assert_near(xr[6 * f + i], sdf(bi, f, h, i, 0) + sfk(bi, f, h, i, 0), 1e-14, 0);
                        gw_assert_near(xi[6 * f + i], -(sdf(bi, f, h, i, 1) + sfk(bi, f, h, i, 1)), 1e-14, 0);
                    }
            }
        }
        gw_assert_ok(gw_bem_get_radiation(b, 0, 1, A, B)); /* no coupling: absent, zero */
        for (int k = 0; k < 36 * SF; ++k) {
            assert_true(A[k] == 0.0);
            assert_true(B[k] == 0.0);
        }
        gw_bem_free(b);
    }
}

/* #21.4: hydrostatic_stiffness over hydrostatic_S into the symmetric 6x6 (positional
   S33 S34 S35 S44 S45 S55 without labels; by label, permuted, with them). */
static void hydrostatic_s(void **state)
{
    (void)state;
    for (int variant = 0; variant < 3; ++variant) {
        /* 0: two bodies, no labels; 1: one body, char labels; 2: one body, string labels */
        sep_opts o = {variant == 0 ? 2 : 1, variant == 2, variant > 0, 40.0, 0, 0};
        gw_test_log lg;
        char name[64];
        snprintf(name, sizeof name, "capy12_hs_%d.nc", variant);
        gw_bem *b = load_sep(&o, name, &lg);
        assert_int_equal(gw_bem_bodies(b), (size_t)o.nb);
        if (variant == 0) assert_true(gw_test_log_contains(&lg, "no labels"));
        for (int bi = 0; bi < o.nb; ++bi) {
            double C[36];
            gw_assert_ok(gw_bem_get_restoring(b, (size_t)bi, C));
            for (int i = 1; i <= 6; ++i)
                for (int j = 1; j <= 6; ++j) {
                    int lo = i < j ? i : j, hi = i < j ? j : i;
                    double want = (lo >= 3 && hi <= 5) ? sS(bi, lo, hi) : 0.0;
                    gw_assert_near(C[6 * (i - 1) + (j - 1)], want, 1e-15, 0);
                }
        }
        gw_bem_free(b);
    }
}

/* #21.5: water_depth = inf is deep water (+Inf), a finite depth is kept, NaN or no
   variable is "not stated" (NaN). */
static void deep_water(void **state)
{
    (void)state;
    const double depths[3] = {INFINITY, 40.0, NAN};
    for (int k = 0; k < 4; ++k) {
        sep_opts o = {1, 0, 1, k < 3 ? depths[k] : 0.0, k == 3, k == 0};
        gw_test_log lg;
        char name[64];
        snprintf(name, sizeof name, "capy_depth_%d.nc", k);
        gw_bem *b = load_sep(&o, name, &lg);
        double rho, g, depth;
        gw_assert_ok(gw_bem_get_fluid(b, &rho, &g, &depth));
        gw_assert_near(rho, 1025.0, 0, 0);
        gw_assert_near(g, 9.81, 0, 0);
        if (k == 0) assert_true(isinf(depth) && depth > 0);
        else if (k == 1) gw_assert_near(depth, 40.0, 0, 0);
        else assert_true(isnan(depth));
        gw_bem_free(b);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(layouts), cmocka_unit_test(separate_bodies),
                                       cmocka_unit_test(hydrostatic_s), cmocka_unit_test(deep_water)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}

#else

int main(void)
{
    printf("[  SKIP    ] test_hydro_capytaine: built without libnetcdf (the fixtures cannot be written)\n");
    return 77;
}

#endif
