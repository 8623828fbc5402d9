/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Broken-file corpus for the BEM readers, generated into the build tree:
 * every raw file truncated at many offsets, numeric fields replaced by
 * junk / overflow / NaN, and binary garbage spliced in. Each variant is
 * loaded with its neighbours (WAMIT .3/.hst, NEMOH folder) in place. A load
 * must either succeed with a consistent object or fail with GW_EPARSE,
 * GW_EIO or GW_EINVAL, leave *out untouched and log a message naming the
 * file. Run under ASan/UBSan this also proves bounded reads. Allocation
 * failures are injected on a small file to check the cleanup paths. The
 * multi-body layouts of fuzz/seeds (two-body WAMIT .out, AQWA .AH1 with a
 * header block per structure and the old GENERAL line, a NEMOH 2013 folder,
 * an AQWA 2023 R1 .LIS of two structures with several headings per force
 * table, Capytaine 1.2 bodies solved separately (classic NetCDF, labelled
 * hydrostatic_S, deep water), BEMIO .h5 files: dimensional without the
 * scaled flag, NEMOH-derived, the pre-1.0 layout) are corrupted the same
 * way, and every successful load is also read whole with gw_bem_load. The
 * NetCDF-4 seed (fuzz/seeds/capytaine21_strings.nc) is not: libhdf5 1.10.8
 * frees uninitialised pointers on some of these corruptions inside
 * nc_open_mem (a crash under ASan), before gyrowec can look at the file.
 */
#include "gw_test.h"

#include <gyrowec/bem.h>
#include <gyrowec/hydro.h>

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

typedef struct set {
    const char *dir;       /* under hydro/raw */
    const char *files[6];  /* all files of the set */
    const char *mutate[3]; /* which files to corrupt */
    const char *load;      /* what to pass to gw_hydro_load ("" = the folder) */
    double heading;
} set;

static const set sets[] = {
    {"wamit_numeric_fpso", {"fpso.1", "fpso.3", "fpso.hst"}, {"fpso.1", "fpso.3", "fpso.hst"},
     "fpso.1", 3.141592653589793},
    {"wamit_out_cylinder", {"cyl.out"}, {"cyl.out"}, "cyl.out", 0.0},
    {"aqwa_cylinder", {"cylinder.AH1"}, {"cylinder.AH1"}, "cylinder.AH1", 0.0},
    {"aqwa_cylinder", {"cylinder.LIS"}, {"cylinder.LIS"}, "cylinder.LIS", 0.0},
    {"nemoh_v3_cylinder",
     {"RadiationCoefficients.tec", "ExcitationForce.tec", "KH.dat", "Nemoh.cal"},
     {"RadiationCoefficients.tec", "ExcitationForce.tec", "Nemoh.cal"}, "", 0.0},
    {"capytaine_ellipsoid", {"ellipsoid_hydrodynamics.nc"}, {"ellipsoid_hydrodynamics.nc"},
     "ellipsoid_hydrodynamics.nc", 0.0},
};

/* The layouts of fuzz/seeds (written by tests/test_hydro_layouts.c, test_hydro_bem.c and
   test_hydro_capytaine.c). */
static const set seed_sets[] = {
    {"", {"two_body.out"}, {"two_body.out"}, "two_body.out", 0.0},
    {"", {"two_body_headers.AH1"}, {"two_body_headers.AH1"}, "two_body_headers.AH1", 0.0},
    {"", {"two_body_old_general.AH1"}, {"two_body_old_general.AH1"}, "two_body_old_general.AH1", 0.0},
    {"nemoh_2013",
     {"RadiationCoefficients.tec", "ExcitationForce.tec", "Nemoh.cal"},
     {"RadiationCoefficients.tec", "ExcitationForce.tec", "Nemoh.cal"}, "", 0.0},
    {"", {"two_structure_2023.LIS"}, {"two_structure_2023.LIS"}, "two_structure_2023.LIS", 0.0},
    {"", {"capytaine12_separate.nc"}, {"capytaine12_separate.nc"}, "capytaine12_separate.nc", 0.0},
    /* BEMIO .h5 (issue 21; written by tests/test_hydro_bemio.c): GW_EUNSUP
       without libhdf5 is an accepted refusal */
    {"", {"bemio_dimensional_noflag.h5"}, {"bemio_dimensional_noflag.h5"},
     "bemio_dimensional_noflag.h5", 0.0},
    {"", {"bemio_nemoh.h5"}, {"bemio_nemoh.h5"}, "bemio_nemoh.h5", 0.0},
    {"", {"bemio_pre10.h5"}, {"bemio_pre10.h5"}, "bemio_pre10.h5", 0.0},
};

static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)n + 1);
    assert_non_null(b);
    assert_int_equal(fread(b, 1, (size_t)n, f), (size_t)n);
    fclose(f);
    *len = (size_t)n;
    return b;
}

static void spit(const char *path, const char *b, size_t n)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    if (n) assert_int_equal(fwrite(b, 1, n, f), n);
    fclose(f);
}

static void mkdir_p(const char *p)
{
    if (mkdir(p, 0777) != 0 && errno != EEXIST) fail_msg("mkdir %s", p);
}

typedef struct tally {
    int loads, rejected;
} tally;

/* Load dir/<load> and check the outcome. */
static void check_load(const char *dir, const set *s, tally *t)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, s->load);
    gw_hydro_load_params p;
    gw_hydro_load_params_init(&p);
    p.heading = s->heading;
    gw_test_log lg;
    memset(&lg, 0, sizeof lg);
    p.log = gw_test_log_fn;
    p.log_user = &lg;
    gw_hydro *h = (gw_hydro *)&lg; /* sentinel: must be untouched on failure */
    gw_status st = gw_hydro_load(path, &p, &h);
    t->loads++;
    if (st == GW_OK) {
        assert_true(gw_hydro_size(h) >= GW_HYDRO_MIN_POINTS);
        double w, a, b;
        gw_assert_ok(gw_hydro_get(h, gw_hydro_size(h) - 1, &w, &a, &b));
        gw_hydro_free(h);
        gw_bem *bem = NULL;
        gw_assert_ok(gw_bem_load(path, &p, &bem));
        assert_true(gw_bem_frequencies(bem) >= GW_HYDRO_MIN_POINTS);
        gw_bem_free(bem);
        return;
    }
    t->rejected++;
    assert_ptr_equal(h, (gw_hydro *)&lg);
    if (st != GW_EPARSE && st != GW_EIO && st != GW_EINVAL && st != GW_EUNSUP)
        fail_msg("%s: unexpected status %d (%s)", path, st, gw_status_name(st));
    if (lg.count == 0) fail_msg("%s: rejected (%s) without a message", path, gw_status_name(st));
    if (!strstr(lg.text, dir)) fail_msg("%s: message does not name the file: %s", path, lg.text);
}

static void run_set_from(const char *src, const set *s, tally *t)
{
    char dir[1536], path[4096];
    snprintf(dir, sizeof dir, "%s/hydro_corpus", gw_test_tmp_dir());
    mkdir_p(dir);
    snprintf(dir, sizeof dir, "%s/hydro_corpus/%s_%s", gw_test_tmp_dir(),
             s->dir[0] ? s->dir : "seed", s->load[0] ? s->load : "dir");
    mkdir_p(dir);
    char *orig[6] = {0};
    size_t olen[6] = {0};
    size_t nfiles = 0;
    for (; nfiles < 6 && s->files[nfiles]; ++nfiles) {
        snprintf(path, sizeof path, "%s/%s", src, s->files[nfiles]);
        orig[nfiles] = slurp(path, &olen[nfiles]);
        snprintf(path, sizeof path, "%s/%s", dir, s->files[nfiles]);
        spit(path, orig[nfiles], olen[nfiles]);
    }
    check_load(dir, s, t); /* intact copy */
    unsigned rng = 12345u;
    for (size_t m = 0; m < 3 && s->mutate[m]; ++m) {
        size_t k = 0;
        while (strcmp(s->files[k], s->mutate[m]) != 0) ++k;
        const char *b = orig[k];
        size_t n = olen[k];
        snprintf(path, sizeof path, "%s/%s", dir, s->files[k]);
        char *w = malloc(n + 64);
        assert_non_null(w);
        /* truncations: the first bytes finely, then spread over the file */
        size_t cuts[40];
        size_t nc = 0;
        for (size_t c = 0; c < 8; ++c) cuts[nc++] = c * 7;
        for (size_t c = 1; c <= 24; ++c) cuts[nc++] = n * c / 25;
        for (size_t c = 0; c < 6; ++c) cuts[nc++] = n - 1 - c * 13 % (n ? n : 1);
        for (size_t c = 0; c < nc; ++c) {
            size_t cut = cuts[c] < n ? cuts[c] : n;
            spit(path, b, cut);
            check_load(dir, s, t);
        }
        /* field replacements: overwrite a run of characters at pseudo-random places */
        static const char *const junk[] = {"abc", "1e999", "nan", "-", "99999999999", "\"", "=",
                                           "1.5.6", "  ", "7"};
        for (size_t c = 0; c < 14; ++c) {
            memcpy(w, b, n);
            rng = rng * 1103515245u + 12345u;
            size_t at = n ? (rng >> 4) % n : 0;
            const char *j = junk[c % (sizeof junk / sizeof *junk)];
            size_t jl = strlen(j);
            for (size_t q = 0; q < jl && at + q < n; ++q) w[at + q] = j[q];
            spit(path, w, n);
            check_load(dir, s, t);
        }
        /* binary junk spliced in */
        for (size_t c = 0; c < 4; ++c) {
            memcpy(w, b, n);
            rng = rng * 1103515245u + 12345u;
            size_t at = n ? (rng >> 4) % n : 0;
            for (size_t q = 0; q < 32 && at + q < n; ++q) {
                rng = rng * 1103515245u + 12345u;
                w[at + q] = (char)(rng >> 16);
            }
            spit(path, w, n);
            check_load(dir, s, t);
        }
        spit(path, b, n); /* restore */
        free(w);
    }
    for (size_t k = 0; k < nfiles; ++k) free(orig[k]);
}

static void run_set(const set *s, tally *t)
{
    char src[1024], rel[512];
    snprintf(rel, sizeof rel, "hydro/raw/%s", s->dir);
    if (!gw_test_data_path(src, sizeof src, rel)) return;
    run_set_from(src, s, t);
}

/* The multi-body layouts (no shared data needed). */
static void seed_layouts(void **state)
{
    (void)state;
#if defined(GW_FUZZ_SEEDS_DIR)
    tally t = {0, 0};
    for (size_t k = 0; k < sizeof seed_sets / sizeof *seed_sets; ++k) {
        char src[1024];
        snprintf(src, sizeof src, "%s/%s", GW_FUZZ_SEEDS_DIR, seed_sets[k].dir);
        run_set_from(src, &seed_sets[k], &t);
    }
    print_message("seed layouts: %d loads, %d rejected\n", t.loads, t.rejected);
    assert_true(t.loads > 200);
    assert_true(t.rejected * 10 > t.loads * 5);
#else
    skip();
#endif
}

static void corpus(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    tally t = {0, 0};
    for (size_t k = 0; k < sizeof sets / sizeof *sets; ++k) run_set(&sets[k], &t);
    print_message("corpus: %d loads, %d rejected\n", t.loads, t.rejected);
    /* most variants are broken beyond repair: a reader that accepts nearly
       everything is not checking */
    assert_true(t.loads > 300);
    assert_true(t.rejected * 10 > t.loads * 6);
}

/* Garbage that is not derived from a real file. */
static void garbage(void **state)
{
    (void)state;
    char dir[1536], path[4096];
    snprintf(dir, sizeof dir, "%s/hydro_corpus", gw_test_tmp_dir());
    mkdir_p(dir);
    static const char *const inputs[] = {
        "VARIABLES=\"w\"\nZone t=\"x\",I=999999999999\n",
        "VARIABLES=\"w (rad/s)\" \"A 1 1\" \"B 1 1\"\nZone t=\"Motion of body 1 in DoF 5\",I= 2,F=POINT\n1 2 3\n",
        " 1.0 5 5 1.0 2.0\n 2.0 5 5 1.0\n",
        "1 2 3\n4 5 6\n",
        "* AQWA\n 1 1 5 0.0\n 1 2 3\nGENERAL\n",
        "* AQWA\n 99999 99999 99999\n",
        " WAMIT\n Wave period (sec) = -1\n",
        " WAMIT\n Wave period (sec) = 1.0\n    ADDED-MASS AND DAMPING COEFFICIENTS\n     5     5   1.0\n",
        "--- Environment\n1000 ! RHO\n9.81\n3\n0 0\n100000\n",
        "CDF\x01junkjunkjunk",
        "\x89HDF\r\n\x1a\n",
        "1.0 1 1 1.0 1.0\n",
    };
    for (size_t k = 0; k < sizeof inputs / sizeof *inputs; ++k) {
        snprintf(path, sizeof path, "%s/garbage_%zu.1", dir, k);
        spit(path, inputs[k], strlen(inputs[k]));
        gw_hydro_load_params p;
        gw_hydro_load_params_init(&p);
        gw_test_log lg;
        memset(&lg, 0, sizeof lg);
        p.log = gw_test_log_fn;
        p.log_user = &lg;
        gw_hydro *h = NULL;
        gw_status st = gw_hydro_load(path, &p, &h);
        if (st == GW_OK) fail_msg("garbage %zu accepted", k);
        assert_null(h);
        assert_true(lg.count > 0);
    }
}

/* Every allocation failing in turn: GW_ENOMEM (or success), never a leak or crash. */
static void alloc_failures(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    static const char *const files[] = {"hydro/raw/aqwa_cylinder/cylinder.AH1",
                                        "hydro/raw/nemoh_v3_cylinder",
                                        "hydro/raw/wamit_numeric_fpso/fpso.1"};
    for (size_t k = 0; k < sizeof files / sizeof *files; ++k) {
        char path[1024];
        assert_non_null(gw_test_data_path(path, sizeof path, files[k]));
        gw_hydro_load_params p;
        gw_hydro_load_params_init(&p);
        p.heading = k == 2 ? 3.141592653589793 : 0.0;
        int ok = 0;
        for (long nth = 1; nth < 200 && !ok; ++nth) {
            gw_hydro *h = NULL;
            gw_alloc_fail_nth(nth);
            gw_status st = gw_hydro_load(path, &p, &h);
            gw_alloc_fail_nth(0);
            if (st == GW_OK) {
                ok = 1;
                gw_hydro_free(h);
            } else {
                if (st != GW_ENOMEM) fail_msg("%s: allocation %ld failing gave %s", files[k], nth,
                                              gw_status_name(st));
                assert_null(h);
            }
        }
        assert_true(ok);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(corpus),
        cmocka_unit_test(seed_layouts),
        cmocka_unit_test(garbage),
        cmocka_unit_test(alloc_failures),
    };
    return gw_run_tests(tests);
}
