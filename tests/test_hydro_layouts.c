/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The file layouts users have (issue #11), each from a small fixture written
 * here with known values: NEMOH folders with Results/ and Mesh/, v3's
 * Mechanics/Kh.dat, multi-body KH_<b>.dat beside a KH.dat copy of the last
 * body, Kh_<b>.dat, the 2013 release's zone titles and DoF numbering; AQWA
 * .AH1 files with a header block per structure and the pre-18.2 GENERAL
 * line; messages (a folder that is not NEMOH output, the NEMOH version).
 * Issue #21: AQWA 2023 R1 .LIS listings with several headings in one force
 * table (blank-line separated, or a row stating another direction) and two
 * structures whose DIRECTIONS tables sit inside the frequency table; the
 * 19.1 STIFFNESS MATRIX AT THE CENTRE OF GRAVITY (Z RX RY columns) read as
 * restoring; a message when a listed direction has no force table.
 */
#include "gw_test.h"

#include <gyrowec/bem.h>
#include <gyrowec/hydro.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static void mkdir_p(const char *p)
{
    if (mkdir(p, 0777) != 0 && errno != EEXIST) fail_msg("mkdir %s", p);
}

static FILE *open_in(const char *dir, const char *name)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *fp = fopen(path, "w");
    if (!fp) fail_msg("cannot write %s", path);
    return fp;
}

static gw_bem *load(const char *path, gw_status expect, gw_test_log *lg)
{
    gw_hydro_load_params p;
    gw_hydro_load_params_init(&p);
    memset(lg, 0, sizeof *lg);
    p.log = gw_test_log_fn;
    p.log_user = lg;
    gw_bem *b = NULL;
    gw_status st = gw_bem_load(path, &p, &b);
    if (st != expect) print_message("%s\n", lg->text);
    gw_assert_status(st, expect);
    return b;
}

/* ---- NEMOH fixtures ---------------------------------------------------------------- */

#define NF 6

static double nem_a(int I, int J, double w) { return 100.0 + 10.0 * I + J + w; }
static double nem_b(int I, int J, double w) { return I + 0.5 * J + w; }
static double nem_w(int f) { return 0.5 + 0.25 * f; }

typedef struct nemoh_opts {
    int nb;
    int v2013;        /* zone titles without " deg", body 2's DoFs numbered 7..12 */
    const char *res;  /* results sub-folder ("Results/") */
} nemoh_opts;

static void write_cal(const char *dir, int nb)
{
    FILE *fp = open_in(dir, "Nemoh.cal");
    fprintf(fp, "--- Environment ---\n1000.0 ! RHO\n9.81 ! G\n0. ! DEPTH\n0. 0. ! XEFF YEFF\n"
                "--- Description of floating bodies ---\n%d ! Number of bodies\n",
            nb);
    static const char *const ax[6] = {"1 1. 0. 0. 0. 0. 0.", "1 0. 1. 0. 0. 0. 0.",
                                      "1 0. 0. 1. 0. 0. 0.", "2 1. 0. 0. 0. 0. 0.",
                                      "2 0. 1. 0. 0. 0. 0.", "2 0. 0. 1. 0. 0. 0."};
    for (int b = 0; b < nb; ++b) {
        fprintf(fp, "--- Body %d ---\nmesh%d.dat ! mesh\n100 90 ! points panels\n6 ! DOF\n", b + 1,
                b);
        for (int k = 0; k < 6; ++k) fprintf(fp, "%s ! dof\n", ax[k]);
        fprintf(fp, "6 ! forces\n");
        for (int k = 0; k < 6; ++k) fprintf(fp, "%s ! force\n", ax[k]);
        fprintf(fp, "0 ! additional\n");
    }
    fprintf(fp, "--- Load cases to be solved ---\n1 %d 0.5 1.75 ! Freq type 1,2,3=[rad/s,Hz,s]\n"
                "1 0. 0. ! directions\n",
            NF);
    fclose(fp);
}

static void write_tec(const char *dir, const nemoh_opts *o)
{
    char name[256];
    int nm = 6 * o->nb;
    snprintf(name, sizeof name, "%sRadiationCoefficients.tec", o->res);
    FILE *fp = open_in(dir, name);
    fprintf(fp, "VARIABLES=\"w (rad/s)\"\n");
    for (int I = 0; I < nm; ++I) fprintf(fp, "\"A %d %d\" \"B %d %d\"\n", I / 6 + 1, I % 6 + 1, I / 6 + 1, I % 6 + 1);
    for (int J = 0; J < nm; ++J) {
        int dof = o->v2013 ? J + 1 : J % 6 + 1;
        fprintf(fp, "Zone t=\"Motion of body %4d in DoF %3d\",I= %5d,F=POINT\n", J / 6 + 1, dof, NF);
        for (int f = 0; f < NF; ++f) {
            double w = nem_w(f);
            fprintf(fp, " %.8E", w);
            for (int I = 0; I < nm; ++I) fprintf(fp, " %.8E %.8E", nem_a(I, J, w), nem_b(I, J, w));
            fprintf(fp, "\n");
        }
    }
    fclose(fp);
    snprintf(name, sizeof name, "%sExcitationForce.tec", o->res);
    fp = open_in(dir, name);
    fprintf(fp, "VARIABLES=\"w (rad/s)\"\n");
    for (int I = 0; I < nm; ++I) fprintf(fp, "\"abs(F %d %d)\" \"angle(F %d %d)\"\n", I / 6 + 1, I % 6 + 1, I / 6 + 1, I % 6 + 1);
    for (int h = 0; h < 2; ++h) {
        if (o->v2013) fprintf(fp, "Zone t=\"Diffraction force - beta = %7.3f\",I= %5d,F=POINT\n", 30.0 * h, NF);
        else fprintf(fp, "Zone t=\"Excitation force - beta = %7.3f deg\",I= %5d,F=POINT\n", 30.0 * h, NF);
        for (int f = 0; f < NF; ++f) {
            fprintf(fp, " %.8E", nem_w(f));
            for (int I = 0; I < nm; ++I) fprintf(fp, " %.8E %.8E", 1.0 + I + h, 0.1 * I);
            fprintf(fp, "\n");
        }
    }
    fclose(fp);
}

/* KH file whose (3,3) entry is c. */
static void write_kh(const char *dir, const char *name, double c)
{
    FILE *fp = open_in(dir, name);
    for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j) fprintf(fp, " %.7E", (i == 2 && j == 2) ? c : (i == j ? 1.0 : 0.0));
        fprintf(fp, "\n");
    }
    fclose(fp);
}

static void nemoh_dir(char *dir, size_t cap, const char *name)
{
    snprintf(dir, cap, "%s/layouts", gw_test_tmp_dir());
    mkdir_p(dir);
    size_t l = strlen(dir);
    snprintf(dir + l, cap - l, "/%s", name);
    mkdir_p(dir);
}

static void check_nemoh_values(const gw_bem *b, int nb)
{
    assert_int_equal(gw_bem_bodies(b), (size_t)nb);
    assert_int_equal(gw_bem_frequencies(b), NF);
    double A[36 * NF], B[36 * NF], xr[6 * NF], xi[6 * NF];
    for (int bi = 0; bi < nb; ++bi)
        for (int bj = 0; bj < nb; ++bj) {
            gw_assert_ok(gw_bem_get_radiation(b, (size_t)bi, (size_t)bj, A, B));
            for (int f = 0; f < NF; ++f)
                for (int r = 0; r < 6; ++r)
                    for (int c = 0; c < 6; ++c) {
                        int I = 6 * bi + r, J = 6 * bj + c;
                        gw_assert_near(A[36 * f + 6 * r + c], nem_a(I, J, nem_w(f)), 1e-8, 0);
                        gw_assert_near(B[36 * f + 6 * r + c], nem_b(I, J, nem_w(f)), 1e-8, 0);
                    }
        }
    assert_int_equal(gw_bem_headings(b), 2);
    double beta;
    gw_assert_ok(gw_bem_get_heading(b, 1, &beta));
    gw_assert_near(beta, 30.0 * 3.14159265358979323846 / 180.0, 1e-12, 0);
    gw_assert_ok(gw_bem_get_excitation(b, (size_t)nb - 1, 1, xr, xi));
    int I = 6 * (nb - 1) + 4;
    /* NEMOH e^{-iwt} -> e^{+iwt}: X = |F| exp(-i angle) */
    gw_assert_near(xr[6 * 2 + 4], (1.0 + I + 1) * cos(0.1 * I), 1e-8, 0);
    gw_assert_near(xi[6 * 2 + 4], -(1.0 + I + 1) * sin(0.1 * I), 1e-8, 0);
    double rho, g, depth;
    gw_assert_ok(gw_bem_get_fluid(b, &rho, &g, &depth));
    gw_assert_near(rho, 1000.0, 0, 0);
    assert_true(isinf(depth)); /* NEMOH depth 0 = deep */
}

static double c33(const gw_bem *b, size_t body)
{
    double C[36];
    gw_assert_ok(gw_bem_get_restoring(b, body, C));
    return C[14];
}

/* #11.1: WEC-Sim's capitalised Results/ and Mesh/; NEMOH v3's Mechanics/Kh.dat */
static void nemoh_capitalised(void **state)
{
    (void)state;
    char dir[1024], sub[1100];
    nemoh_dir(dir, sizeof dir, "nemoh_caps");
    snprintf(sub, sizeof sub, "%s/Results", dir);
    mkdir_p(sub);
    snprintf(sub, sizeof sub, "%s/Mesh", dir);
    mkdir_p(sub);
    nemoh_opts o = {1, 0, "Results/"};
    write_cal(dir, 1);
    write_tec(dir, &o);
    write_kh(dir, "Mesh/KH.dat", 1234.5);
    gw_test_log lg;
    gw_bem *b = load(dir, GW_OK, &lg);
    check_nemoh_values(b, 1);
    gw_assert_near(c33(b, 0), 1234.5, 1e-7, 0);
    gw_hydro *h = NULL;
    gw_assert_ok(gw_bem_pair(b, 0, 5, 5, NAN, &h));
    assert_string_equal(gw_hydro_source_format(h), "NEMOH v3 results");
    gw_hydro_free(h);
    gw_bem_free(b);

    nemoh_dir(dir, sizeof dir, "nemoh_mechanics");
    snprintf(sub, sizeof sub, "%s/results", dir);
    mkdir_p(sub);
    snprintf(sub, sizeof sub, "%s/Mechanics", dir);
    mkdir_p(sub);
    o.res = "results/";
    write_cal(dir, 1);
    write_tec(dir, &o);
    write_kh(dir, "Mechanics/Kh.dat", 777.0);
    b = load(dir, GW_OK, &lg);
    gw_assert_near(c33(b, 0), 777.0, 1e-7, 0);
    gw_bem_free(b);
}

/* #11.2: KH_0.dat wins over KH.dat (a copy of the last body's); Kh_1.dat is found. */
static void nemoh_multibody_kh(void **state)
{
    (void)state;
    char dir[1024], sub[1100];
    nemoh_dir(dir, sizeof dir, "nemoh_two");
    snprintf(sub, sizeof sub, "%s/mesh", dir);
    mkdir_p(sub);
    nemoh_opts o = {2, 0, ""};
    write_cal(dir, 2);
    write_tec(dir, &o);
    write_kh(dir, "mesh/KH_0.dat", 100.0);
    write_kh(dir, "mesh/Kh_1.dat", 200.0);
    write_kh(dir, "mesh/KH.dat", 200.0);
    gw_test_log lg;
    gw_bem *b = load(dir, GW_OK, &lg);
    check_nemoh_values(b, 2);
    gw_assert_near(c33(b, 0), 100.0, 1e-7, 0);
    gw_assert_near(c33(b, 1), 200.0, 1e-7, 0);
    gw_bem_free(b);
    /* gw_hydro_load of body 1 (0-based), any file of the folder */
    char path[1200];
    snprintf(path, sizeof path, "%s/Nemoh.cal", dir);
    gw_hydro_load_params p;
    gw_hydro_load_params_init(&p);
    p.body = 1;
    p.dof_i = p.dof_j = 3;
    gw_hydro *h = NULL;
    gw_assert_ok(gw_hydro_load(path, &p, &h));
    double v;
    assert_true(gw_hydro_restoring(h, &v));
    gw_assert_near(v, 200.0, 1e-7, 0);
    gw_hydro_free(h);
}

/* #11.6: NEMOH 2013: 'beta = 30.000",I=' titles and body 2's zones DoF 7..12. */
static void nemoh_2013(void **state)
{
    (void)state;
    char dir[1024];
    nemoh_dir(dir, sizeof dir, "nemoh_2013");
    nemoh_opts o = {2, 1, ""};
    write_cal(dir, 2);
    write_tec(dir, &o);
    gw_test_log lg;
    gw_bem *b = load(dir, GW_OK, &lg);
    check_nemoh_values(b, 2);
    gw_hydro *h = NULL;
    gw_assert_ok(gw_bem_pair(b, 1, 3, 3, NAN, &h));
    assert_string_equal(gw_hydro_source_format(h), "NEMOH 2013 results");
    gw_hydro_free(h);
    gw_assert_status(gw_bem_get_restoring(b, 0, (double[36]){0}), GW_ESTATE);
    assert_true(gw_test_log_contains(&lg, "KH.dat"));
    gw_bem_free(b);
}

/* #11.9: a folder that is not NEMOH output is not reported as a NEMOH problem. */
static void not_a_nemoh_folder(void **state)
{
    (void)state;
    char dir[1024];
    nemoh_dir(dir, sizeof dir, "just_a_folder");
    FILE *fp = open_in(dir, "notes.txt");
    fprintf(fp, "hello\n");
    fclose(fp);
    gw_test_log lg;
    gw_bem *b = load(dir, GW_EIO, &lg);
    assert_null(b);
    assert_true(gw_test_log_contains(&lg, "a folder without BEM output"));
    assert_false(gw_test_log_contains(&lg, "no RadiationCoefficients.tec"));
}

/* ---- AQWA .AH1 ---------------------------------------------------------------------- */

static double aq_a(int bi, int bj, int r, int c, int f) { return 10.0 * (bi + 1) + bj + 0.1 * r + 0.01 * c + f; }

static void write_ah1(const char *path, int nb, int repeat_header, int old_general)
{
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    fprintf(fp, "* AQWA HYDRODYNAMIC DATABASE (test fixture)\n*\n");
    for (int b = 0; b < (repeat_header ? nb : 1); ++b)
        fprintf(fp, "  %d  2   4   -90.00000     0.00000\n              0.5000000   1.0000000   1.5000000   2.0000000\n",
                repeat_header ? b + 1 : nb);
    fprintf(fp, "GENERAL\n");
    if (old_general) fprintf(fp, "      50.000    1025.000       9.807     1\n");
    else fprintf(fp, "  1              50.000    1025.000       9.807     0     0\n");
    fprintf(fp, "HYDSTIFFNESS\n");
    for (int b = 0; b < nb; ++b)
        for (int r = 0; r < 6; ++r) {
            if (r == 0) fprintf(fp, "  %d        ", b + 1);
            else fprintf(fp, "           ");
            for (int c = 0; c < 6; ++c) fprintf(fp, " %.4E", (r == c) ? 1000.0 * (b + 1) + r : 0.0);
            fprintf(fp, "\n");
        }
    static const char *const kw[2] = {"ADDEDMASS", "DAMPING"};
    for (int k = 0; k < 2; ++k) {
        fprintf(fp, "%s\n", kw[k]);
        for (int bi = 0; bi < nb; ++bi)
            for (int bj = 0; bj < nb; ++bj)
                for (int f = 0; f < 4; ++f)
                    for (int r = 0; r < 6; ++r) {
                        if (r == 0) fprintf(fp, "  %d  %d   %d", bi + 1, bj + 1, f + 1);
                        else fprintf(fp, "           ");
                        for (int c = 0; c < 6; ++c) fprintf(fp, " %.6E", (k + 1) * aq_a(bi, bj, r, c, f));
                        fprintf(fp, "\n");
                    }
    }
    fprintf(fp, "FORCERAO\n");
    for (int b = 0; b < nb; ++b)
        for (int h = 0; h < 2; ++h)
            for (int f = 0; f < 4; ++f) {
                fprintf(fp, "  %d  %d   %d", b + 1, h + 1, f + 1);
                for (int d = 0; d < 6; ++d) fprintf(fp, " %.4E", 1.0 + d + b);
                fprintf(fp, "\n           ");
                for (int d = 0; d < 6; ++d) fprintf(fp, " %8.2f", 10.0 * d);
                fprintf(fp, "\n");
            }
    fprintf(fp, "FINISH\n");
    fclose(fp);
}

/* #11.3: a header block per structure; #11.4: the pre-18.2 GENERAL line. */
static void aqwa_ah1_layouts(void **state)
{
    (void)state;
    char dir[1024], path[1200];
    nemoh_dir(dir, sizeof dir, "aqwa");
    for (int variant = 0; variant < 3; ++variant) {
        int repeat = variant == 1, old = variant == 2;
        snprintf(path, sizeof path, "%s/two_%d.AH1", dir, variant);
        write_ah1(path, 2, repeat, old);
        gw_test_log lg;
        gw_bem *b = load(path, GW_OK, &lg);
        assert_int_equal(gw_bem_bodies(b), 2);
        assert_int_equal(gw_bem_frequencies(b), 4);
        double A[36 * 4], B[36 * 4], xr[24], xi[24], rho, g, depth;
        gw_assert_ok(gw_bem_get_radiation(b, 1, 0, A, B));
        gw_assert_near(A[36 * 2 + 6 * 3 + 4], aq_a(1, 0, 3, 4, 2), 1e-6, 0);
        gw_assert_near(B[36 * 2 + 6 * 3 + 4], 2 * aq_a(1, 0, 3, 4, 2), 1e-6, 0);
        gw_assert_ok(gw_bem_get_fluid(b, &rho, &g, &depth));
        gw_assert_near(rho, 1025.0, 0, 0);
        gw_assert_near(g, 9.807, 0, 0);
        gw_assert_near(depth, 50.0, 0, 0);
        gw_assert_near(c33(b, 1), 2002.0, 1e-6, 0);
        gw_assert_ok(gw_bem_get_excitation(b, 1, 1, xr, xi));
        /* AQWA phase negated: X = amp exp(-i phase) */
        gw_assert_near(xr[6 * 3 + 2], 4.0 * cos(20.0 * 3.14159265358979323846 / 180.0), 1e-4, 0);
        gw_assert_near(xi[6 * 3 + 2], -4.0 * sin(20.0 * 3.14159265358979323846 / 180.0), 1e-4, 0);
        gw_bem_free(b);
    }
}

/* ---- AQWA .LIS ---------------------------------------------------------------------- */

static void lis_matrix(FILE *fp, const char *title, double base)
{
    static const char *const lab[6] = {"X", "Y", "Z", "RX", "RY", "RZ"};
    fprintf(fp, "\n                                                   %s\n"
                "                                                   -----------\n\n"
                "                       X            Y             Z            RX            RY            RZ\n"
                "                   ---------------------------------------------------------------------------------\n\n",
            title);
    for (int r = 0; r < 6; ++r) {
        fprintf(fp, "           %2s  ", lab[r]);
        for (int c = 0; c < 6; ++c) fprintf(fp, "  %.4E", base + 10.0 * r + c);
        fprintf(fp, "\n\n");
    }
}

static void lis_stiffness(FILE *fp, double c33)
{
    fprintf(fp, "                                             3. TOTAL HYDROSTATIC STIFFNESS\n"
                "                                             ------------------------------\n\n"
                "                                                       Z            RX            RY            RZ\n"
                "                                   HEAVE( Z) =    %.5E   0.00000E+00   0.00000E+00   0.00000E+00\n"
                "                                   ROLL (RX) =    0.00000E+00   1.00000E+02   0.00000E+00   0.00000E+00\n"
                "                                   PITCH(RY) =    0.00000E+00   0.00000E+00   2.00000E+02   0.00000E+00\n\n",
            c33);
}

/* Two structures; the first structure's stiffness table is printed before any
   structure heading (#11.9: such a listing gave no restoring). */
static void write_lis(const char *path)
{
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    fprintf(fp, " ******************* File generated by Aqwa (test fixture) ****************\n\n");
    fprintf(fp, "                                WATER  DEPTH  . . . . . . . . . . . . . . . . =     50.0000\n");
    fprintf(fp, "                                DENSITY  OF  WATER  . . . . . . . . . . . . . =    1025.000\n");
    fprintf(fp, "                                ACCELERATION  DUE  TO GRAVITY . . . . . . . . =       9.807\n\n");
    lis_stiffness(fp, 3000.0);
    fprintf(fp, "    * * * * W A V E   F R E Q U E N C I E S / P E R I O D S   A N D   D I R E C T I O N S * * * *\n"
                " ------------------------------------------------------------------------------------------------------\n"
                " STRUCTURE    FREQUENCY FREQUENCY  PERIOD      WAVE      WAVE    MAX ELEM    DEPTH RATIOS    PARAMETERS\n"
                "              (RAD/SEC)  (HERTZ)  (SECONDS)   NUMBER    LENGTH     SIZE      D/L      K*D\n"
                " ------------------------------------------------------------------------------------------------------\n");
    for (int st = 1; st <= 2; ++st)
        for (int f = 0; f < 4; ++f) {
            double w = 0.5 * (f + 1);
            if (f == 0) fprintf(fp, "      %d     1   %.5f   %.5f  %6.2f\n", st, w, w / 6.2832, 6.2832 / w);
            else fprintf(fp, "            %d   %.5f   %.5f  %6.2f\n", f + 1, w, w / 6.2832, 6.2832 / w);
        }
    fprintf(fp, "\n");
    for (int st = 1; st <= 2; ++st) {
        fprintf(fp, "1\n              * * * * H Y D R O D Y N A M I C   P A R A M E T E R S   F O R   S T R U C T U R E   %d * * * *\n\n", st);
        if (st == 2) lis_stiffness(fp, 4000.0);
        for (int f = 0; f < 4; ++f) {
            double w = 0.5 * (f + 1);
            fprintf(fp, "                                    WAVE PERIOD = %7.3f   WAVE FREQUENCY = %7.4f\n", 6.2832 / w, w);
            lis_matrix(fp, "ADDED  MASS", 1000.0 * st + f);
            lis_matrix(fp, "DAMPING", 100.0 * st + f);
        }
        fprintf(fp, "                         FROUDE KRYLOV + DIFFRACTION FORCES-VARIATION WITH WAVE PERIOD/FREQUENCY\n"
                    "                         -----------------------------------------------------------------------\n"
                    " PERIOD   FREQ   DIRECTION          X                 Y                 Z                RX                RY                RZ\n"
                    " (SECS)  (RAD/S) (DEGREES)    AMP      PHASE    AMP      PHASE    AMP      PHASE    AMP      PHASE    AMP      PHASE    AMP      PHASE\n"
                    " -------------------------------------------------------------------------------------------------------------------------------------\n\n");
        for (int f = 0; f < 4; ++f) {
            double w = 0.5 * (f + 1);
            fprintf(fp, "  %6.2f  %6.3f", 6.2832 / w, w);
            if (f == 0) fprintf(fp, "   %7.2f", 0.0);
            else fprintf(fp, "          ");
            for (int d = 0; d < 6; ++d) fprintf(fp, "  %.2E  %6.2f", 1.0 + d + st, 10.0 * d);
            fprintf(fp, "\n");
        }
        fprintf(fp, "\n");
    }
    fclose(fp);
}

static void aqwa_lis_two_structures(void **state)
{
    (void)state;
    char dir[1024], path[1200];
    nemoh_dir(dir, sizeof dir, "aqwa");
    snprintf(path, sizeof path, "%s/two.LIS", dir);
    write_lis(path);
    gw_test_log lg;
    gw_bem *b = load(path, GW_OK, &lg);
    assert_int_equal(gw_bem_bodies(b), 2);
    assert_int_equal(gw_bem_frequencies(b), 4);
    gw_assert_near(c33(b, 0), 3000.0, 1e-9, 0);
    gw_assert_near(c33(b, 1), 4000.0, 1e-9, 0);
    double A[36 * 4], B[36 * 4], xr[24], xi[24];
    gw_assert_ok(gw_bem_get_radiation(b, 1, 1, A, B));
    gw_assert_near(A[36 * 2 + 6 * 4 + 4], 2000.0 + 2 + 44, 1e-9, 0);
    gw_assert_near(B[36 * 3 + 6 * 2 + 1], 200.0 + 3 + 21, 1e-9, 0);
    gw_assert_ok(gw_bem_get_excitation(b, 1, 0, xr, xi));
    gw_assert_near(xr[6 * 1 + 4], 7.0 * cos(40.0 * 3.14159265358979323846 / 180.0), 1e-3, 0);
    gw_assert_near(xi[6 * 1 + 4], -7.0 * sin(40.0 * 3.14159265358979323846 / 180.0), 1e-3, 0);
    gw_bem_free(b);
}

/* ---- AQWA 2023 R1 .LIS (issue #21.6, #21.7) and 19.1 restoring ---------------------- */

#define LF 4 /* frequencies */
#define LH 3 /* headings */

static const double lis_dirs[LH] = {-90.0, 0.0, 90.0};
static double lw(int f) { return 0.5 + 0.25 * f; }
static double lamp(int st, int h, int d, int f) { return 1.0 + d + st + 2.0 * h + 0.25 * f; }
static double lpha(int h, int d, int f) { return 10.0 * d + 5.0 * h - 3.0 * f; }
/* 19.1 stiffness rows Z RX RY of structure st: C[r][c] for r, c in 0..2 (Z, RX, RY) */
static double lstiff(int st, int r, int c)
{
    int lo = r < c ? r : c, hi = r < c ? c : r;
    return (r == c) ? 1000.0 * st + 100.0 * r : 0.5 * st + 0.1 * lo + 0.01 * hi;
}

typedef struct lis_opts {
    int blank_sep;    /* headings of one table separated by blank lines (else back to back) */
    int drop_last;    /* structure 2's table lacks its last heading */
    int repeat_head;  /* the column heading again before structure 2's frequencies */
} lis_opts;

static void lis_stiffness_191(FILE *fp, int st)
{
    fprintf(fp, "1\n  * * * * H Y D R O S T A T I C   P R O P E R T I E S   I N   T H E   F R E E   F L O A T I N G   P O S I T I O N * * * *\n"
                "          - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -\n"
                "                                       * * * * F O R   S T R U C T U R E   %d * * * *\n"
                "                                               - - - - - - - - - - - - - - -\n\n"
                "                                        1. STIFFNESS MATRIX AT THE CENTRE OF GRAVITY\n"
                "                                        --------------------------------------------\n"
                "                                     C.O.G       GX=   -0.0000  GY=    0.0000  GZ=   -0.0100\n\n",
            st);
    static const char *const lab[3] = {"HEAVE( Z) =", "ROLL(RX)  =", "PITCH(RY) ="};
    for (int r = 0; r < 3; ++r) {
        fprintf(fp, "                                   %s", lab[r]);
        for (int c = 0; c < 3; ++c) fprintf(fp, "   %.5E", lstiff(st, r, c));
        fprintf(fp, "\n");
    }
    fprintf(fp, "\n                                           2. HYDROSTATIC DISPLACEMENT PROPERTIES\n"
                "                                   MESH BASED DISPLACEMENT  . . . . . . . . =   2.36675E-02\n");
}

static void write_lis_2023(const char *path, const lis_opts *o)
{
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    fprintf(fp, " ******************* File generated by Aqwa 2023 R1 (test fixture) ****************\n\n");
    fprintf(fp, "                                WATER  DEPTH  . . . . . . . . . . . . . . . . =     30.0000\n");
    fprintf(fp, "                                DENSITY  OF  WATER  . . . . . . . . . . . . . =    1025.000\n");
    fprintf(fp, "                                ACCELERATION  DUE  TO GRAVITY . . . . . . . . =       9.807\n\n");
    fprintf(fp, "1\n    * * * * W A V E   F R E Q U E N C I E S / P E R I O D S   A N D   D I R E C T I O N S * * * *\n"
                "            - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - - -\n");
    for (int st = 1; st <= 2; ++st) {
        /* one column heading: structure 2's rows follow structure 1's DIRECTIONS */
        if (st == 1 || o->repeat_head)
            fprintf(fp, " ------------------------------------------------------------------------------------------------------\n"
                    " STRUCTURE    FREQUENCY FREQUENCY  PERIOD      WAVE      WAVE    MAX ELEM    DEPTH RATIOS    PARAMETERS\n"
                    "              (RAD/SEC)  (HERTZ)  (SECONDS)   NUMBER    LENGTH     SIZE      D/L      K*D\n"
                    " ------------------------------------------------------------------------------------------------------\n");
        for (int f = 0; f < LF; ++f) {
            double w = lw(f);
            if (f == 0) fprintf(fp, "      %d     1  %8.5f  %8.5f  %6.2f   *UNDEFINED\n", st, w, w / 6.2832, 6.2832 / w);
            else fprintf(fp, "           %2d  %8.5f  %8.5f  %6.2f   *UNDEFINED\n", f + 1, w, w / 6.2832, 6.2832 / w);
        }
        fprintf(fp, " ------------------------------------------------------------------------------------------------------\n"
                    " STRUCTURE  DIRECTIONS   1       2       3\n"
                    " ------------------------------------------------------------------------------------------------------\n"
                    "      %d              %7.2f %7.2f %7.2f\n",
                st, lis_dirs[0], lis_dirs[1], lis_dirs[2]);
    }
    fprintf(fp, " ------------------------------------------------------------------------------------------------------\n");
    for (int st = 1; st <= 2; ++st) lis_stiffness_191(fp, st);
    for (int st = 1; st <= 2; ++st) {
        for (int f = 0; f < LF; ++f) {
            double w = lw(f);
            fprintf(fp, "1\n              * * * * H Y D R O D Y N A M I C   P A R A M E T E R S   F O R   S T R U C T U R E   %d * * * *\n\n", st);
            fprintf(fp, "                          WAVE PERIOD = %7.3f   WAVE FREQUENCY = %7.4f\n", 6.2832 / w, w);
            lis_matrix(fp, "ADDED  MASS", 1000.0 * st + f);
            lis_matrix(fp, "DAMPING", 100.0 * st + f);
        }
        fprintf(fp, "1\n              * * * * H Y D R O D Y N A M I C   P A R A M E T E R S   F O R   S T R U C T U R E   %d * * * *\n\n", st);
        fprintf(fp, "                         FROUDE KRYLOV + DIFFRACTION FORCES-VARIATION WITH WAVE PERIOD/FREQUENCY\n"
                    "                         -----------------------------------------------------------------------\n"
                    " PERIOD   FREQ   DIRECTION          X                 Y                 Z                RX                RY                RZ\n"
                    " ------   -----  --------- -----------------------------------------------------------------------------------------------------------\n"
                    " (SECS)  (RAD/S) (DEGREES)    AMP      PHASE    AMP      PHASE    AMP      PHASE    AMP      PHASE    AMP      PHASE    AMP      PHASE\n"
                    " -------------------------------------------------------------------------------------------------------------------------------------\n\n");
        int nh = (o->drop_last && st == 2) ? LH - 1 : LH;
        for (int h = 0; h < nh; ++h) {
            if (h > 0 && o->blank_sep) fprintf(fp, "\n");
            for (int f = 0; f < LF; ++f) {
                double w = lw(f);
                fprintf(fp, "  %6.2f  %6.3f", 6.2832 / w, w);
                if (f == 0) fprintf(fp, "   %7.2f", lis_dirs[h]);
                else fprintf(fp, "          ");
                for (int d = 0; d < 6; ++d) fprintf(fp, "  %.2E  %6.2f", lamp(st, h, d, f), lpha(h, d, f));
                fprintf(fp, "\n");
            }
        }
        fprintf(fp, "\n");
    }
    fclose(fp);
}

static void aqwa_lis_2023(void **state)
{
    (void)state;
    static const lis_opts variants[3] = {{1, 0, 0}, {0, 0, 1}, {1, 1, 0}};
    for (int v = 0; v < 3; ++v) {
        const lis_opts *o = &variants[v];
        char dir[1024], path[1200];
        nemoh_dir(dir, sizeof dir, "aqwa2023");
        snprintf(path, sizeof path, "%s/two_%d.LIS", dir, v);
        write_lis_2023(path, o);
        gw_test_log lg;
        gw_bem *b = load(path, GW_OK, &lg);
        assert_int_equal(gw_bem_bodies(b), 2);
        assert_int_equal(gw_bem_frequencies(b), LF);
        assert_int_equal(gw_bem_headings(b), LH);
        for (size_t k = 0; k < LH; ++k) {
            double beta;
            gw_assert_ok(gw_bem_get_heading(b, k, &beta));
            gw_assert_near(beta, lis_dirs[k] * 3.14159265358979323846 / 180.0, 1e-12, 1e-15);
        }
        double A[36 * LF], B[36 * LF], xr[6 * LF], xi[6 * LF], C[36];
        for (int st = 1; st <= 2; ++st) {
            gw_assert_ok(gw_bem_get_radiation(b, (size_t)st - 1, (size_t)st - 1, A, B));
            for (int f = 0; f < LF; ++f) {
                gw_assert_near(A[36 * f + 6 * 4 + 2], 1000.0 * st + f + 42, 1e-9, 0);
                gw_assert_near(B[36 * f + 6 * 1 + 5], 100.0 * st + f + 15, 1e-9, 0);
            }
            /* 19.1 restoring: rows/columns Z RX RY = DOFs 3..5, nothing else */
            gw_assert_ok(gw_bem_get_restoring(b, (size_t)st - 1, C));
            for (int i = 0; i < 6; ++i)
                for (int j = 0; j < 6; ++j) {
                    double want = (i >= 2 && i <= 4 && j >= 2 && j <= 4) ? lstiff(st, i - 2, j - 2) : 0.0;
                    gw_assert_near(C[6 * i + j], want, 1e-6, 0);
                }
            for (int h = 0; h < LH; ++h) {
                gw_status xs = gw_bem_get_excitation(b, (size_t)st - 1, (size_t)h, xr, xi);
                if (o->drop_last && st == 2 && h == LH - 1) {
                    gw_assert_status(xs, GW_ESTATE);
                    continue;
                }
                gw_assert_ok(xs);
                for (int f = 0; f < LF; ++f)
                    for (int d = 0; d < 6; ++d) {
                        /* the amplitude as the listing prints it (3 digits) */
                        char txt[32];
                        snprintf(txt, sizeof txt, "%.2E", lamp(st, h, d, f));
                        double amp = strtod(txt, NULL), ph = lpha(h, d, f) * 3.14159265358979323846 / 180.0;
                        gw_assert_near(xr[6 * f + d], amp * cos(ph), 1e-12, 1e-12);
                        gw_assert_near(xi[6 * f + d], -amp * sin(ph), 1e-12, 1e-12);
                    }
            }
        }
        if (o->drop_last) assert_true(gw_test_log_contains(&lg, "structure 2: force tables for 2 of the 3"));
        else assert_false(gw_test_log_contains(&lg, "force tables for"));
        gw_bem_free(b);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(nemoh_capitalised), cmocka_unit_test(nemoh_multibody_kh),
        cmocka_unit_test(nemoh_2013),        cmocka_unit_test(not_a_nemoh_folder),
        cmocka_unit_test(aqwa_ah1_layouts), cmocka_unit_test(aqwa_lis_two_structures),
        cmocka_unit_test(aqwa_lis_2023),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
