/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * hydro: the CSV reader. Valid files load exactly (checked against an
 * independent line-by-line parse in this file); every kind of broken file is
 * rejected with GW_EPARSE and a log message naming file and line; every CSV
 * in shared/data/hydro loads with the values of its rows.
 */
#include "gw_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gyrowec/hydro.h>

static gw_hydro *const SENTINEL = (gw_hydro *)(void *)&SENTINEL;

static const char *write_tmp(const char *name, const char *content, size_t len)
{
    static char path[1024]; /* test-only; tests run sequentially */
    snprintf(path, sizeof path, "%s/%s", gw_test_tmp_dir(), name);
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(content, 1, len, f), len);
    fclose(f);
    return path;
}
#define WRITE(name, text) write_tmp(name, text, sizeof(text) - 1)

static gw_status load_logged(const char *path, gw_test_log *log, gw_hydro **h)
{
    gw_hydro_load_params p;
    gw_assert_ok(gw_hydro_load_params_init(&p));
    memset(log, 0, sizeof *log);
    p.log = gw_test_log_fn;
    p.log_user = log;
    return gw_hydro_load(path, &p, h);
}

/* The message must name the file and the line: "<path>:<line>:" */
static void assert_names_line(const gw_test_log *log, const char *path, int line)
{
    char needle[1200];
    snprintf(needle, sizeof needle, "%s:%d:", path, line);
    if (!gw_test_log_contains(log, needle)) {
        print_error("log does not name %s\nlog was:\n%s", needle, log->text);
        fail();
    }
}

static void params_defaults(void **state)
{
    (void)state;
    gw_hydro_load_params p;
    gw_assert_ok(gw_hydro_load_params_init(&p));
    assert_int_equal(p.struct_size, sizeof p);
    assert_int_equal(p.dof_i, 5);
    assert_int_equal(p.dof_j, 5);
    assert_int_equal(p.body, 0);
    assert_true(p.rho == 0.0 && p.g == 0.0);
    assert_true(isnan(p.heading));
    assert_null(p.log);
    gw_assert_status(gw_hydro_load_params_init(NULL), GW_EINVAL);
}

static const char GOOD5[] =
    "# a comment\n"
    "# A55_inf = 4.5e3 kg m^2 (given)\n"
    "# C55 = -6.25e+02 N m/rad\n"
    "omega_rad_s,A55,B55,Fexc_re,Fexc_im\n"
    "0.5,1.0e3,2.5,10,-1\n"
    "1.0, 2.0e3 ,3.5,20,-2\n"
    "# comments may stand between rows\n"
    "\n"
    "2.0,3.0e3,4.5,30,-3\r\n"
    "4.0,4.0E+03,5.5,40.5,-4.25\n";

static void valid_file_round_trip(void **state)
{
    (void)state;
    const char *path = WRITE("good5.csv", GOOD5);
    gw_test_log log;
    gw_hydro *h = NULL;
    gw_assert_ok(load_logged(path, &log, &h));
    assert_int_equal(gw_hydro_size(h), 4);
    const double w[] = {0.5, 1.0, 2.0, 4.0}, a[] = {1e3, 2e3, 3e3, 4e3}, b[] = {2.5, 3.5, 4.5, 5.5};
    const double xr[] = {10, 20, 30, 40.5}, xi[] = {-1, -2, -3, -4.25};
    for (size_t i = 0; i < 4; ++i) {
        double x, y, z;
        gw_assert_ok(gw_hydro_get(h, i, &x, &y, &z));
        assert_true(x == w[i] && y == a[i] && z == b[i]);
        gw_assert_ok(gw_hydro_get_excitation(h, i, &x, &y));
        assert_true(x == xr[i] && y == xi[i]);
    }
    double v;
    assert_int_equal(gw_hydro_ainf(h, &v), 1);
    assert_true(v == 4.5e3);
    assert_int_equal(gw_hydro_restoring(h, &v), 1);
    assert_true(v == -625.0);
    gw_hydro_free(h);

    /* NULL params = defaults */
    h = NULL;
    gw_assert_ok(gw_hydro_load(path, NULL, &h));
    assert_int_equal(gw_hydro_size(h), 4);
    gw_hydro_free(h);
}

static void three_columns_have_no_excitation(void **state)
{
    (void)state;
    const char *path = WRITE("good3.csv", "omega,A55,B55\n0.1,1,0\n0.2,2,1\n0.3,3,2\n0.4,4,3\n0.5,5,2\n");
    gw_hydro *h = NULL;
    gw_test_log log;
    gw_assert_ok(load_logged(path, &log, &h));
    assert_int_equal(gw_hydro_size(h), 5);
    assert_int_equal(gw_hydro_has_excitation(h), 0);
    assert_int_equal(gw_hydro_ainf(h, NULL), 0);
    gw_hydro_free(h);
}

typedef struct broken_case {
    const char *name, *text;
    int line;          /* the line the message must name; 0 = file only */
    gw_status status;
} broken_case;

static void broken_files_are_rejected_naming_the_line(void **state)
{
    (void)state;
    static const broken_case cases[] = {
        {"bad_number.csv", "omega,A,B\n0.1,1,0\n0.2,2x,1\n0.3,3,2\n0.4,4,3\n", 3, GW_EPARSE},
        {"empty_field.csv", "omega,A,B\n0.1,1,0\n0.2,,1\n0.3,3,2\n0.4,4,3\n", 3, GW_EPARSE},
        {"short_row.csv", "omega,A,B\n0.1,1,0\n0.2,2,1\n0.3,3\n0.4,4,3\n0.5,5,4\n", 4, GW_EPARSE},
        {"long_row.csv", "omega,A,B\n0.1,1,0\n0.2,2,1,7\n0.3,3,2\n0.4,4,3\n0.5,5,4\n", 3, GW_EPARSE},
        /* found by fuzz/run.sh: a 6-field row after a 5-column header */
        {"long_row5.csv", "omega,A,B,X,Y\n0.1,1,0,1,1\n0.2,2,1,1,1\n0.3,3,2,1,1,9\n0.4,4,3,1,1\n", 4, GW_EPARSE},
        {"unsorted.csv", "omega,A,B\n0.1,1,0\n0.3,2,1\n0.2,3,2\n0.4,4,3\n0.5,5,4\n", 4, GW_EPARSE},
        {"repeated.csv", "omega,A,B\n0.1,1,0\n0.2,2,1\n0.2,3,2\n0.4,4,3\n0.5,5,4\n", 4, GW_EPARSE},
        {"zero_omega.csv", "omega,A,B\n0,1,0\n0.2,2,1\n0.3,3,2\n0.4,4,3\n", 2, GW_EPARSE},
        {"overflow.csv", "omega,A,B\n0.1,1,0\n0.2,1e999,1\n0.3,3,2\n0.4,4,3\n", 3, GW_EPARSE},
        {"neg_overflow.csv", "omega,A,B\n0.1,1,0\n0.2,2,1\n0.3,3,-1e400\n0.4,4,3\n", 4, GW_EPARSE},
        {"nan.csv", "omega,A,B\n0.1,1,0\n0.2,nan,1\n0.3,3,2\n0.4,4,3\n", 3, GW_EPARSE},
        {"inf.csv", "omega,A,B\n0.1,1,0\n0.2,2,1\n0.3,3,2\n0.4,-inf,3\n", 5, GW_EPARSE},
        {"hex.csv", "omega,A,B\n0.1,1,0\n0.2,0x10,1\n0.3,3,2\n0.4,4,3\n", 3, GW_EPARSE},
        {"too_few.csv", "omega,A,B\n0.1,1,0\n0.2,2,1\n0.3,3,2\n", 4, GW_EPARSE},
        {"no_header.csv", "0.1,1,0\n0.2,2,1\n0.3,3,2\n0.4,4,3\n", 1, GW_EPARSE},
        {"header_4cols.csv", "omega,A,B,X\n0.1,1,0,1\n0.2,2,1,1\n0.3,3,2,1\n0.4,4,3,1\n", 1, GW_EPARSE},
        {"only_comments.csv", "# nothing\n# here\n", 0, GW_EPARSE},
        {"wrong_pair.csv", "omega,A33,B33\n0.1,1,0\n0.2,2,1\n0.3,3,2\n0.4,4,3\n", 1, GW_EINVAL},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        const char *path = write_tmp(cases[i].name, cases[i].text, strlen(cases[i].text));
        gw_test_log log;
        gw_hydro *h = SENTINEL;
        gw_status st = load_logged(path, &log, &h);
        if (st != cases[i].status) print_error("case %s\n", cases[i].name);
        gw_assert_status(st, cases[i].status);
        assert_ptr_equal(h, SENTINEL);
        assert_true(log.count >= 1);
        if (cases[i].line) assert_names_line(&log, path, cases[i].line);
        else assert_true(gw_test_log_contains(&log, path));
    }
}

static void every_error_is_reported_not_just_the_first(void **state)
{
    (void)state;
    const char *path = WRITE("three_errors.csv",
                             "omega,A,B\n0.1,1,0\n0.2,a,1\n0.3,3,2\n0.4,4\n0.5,5,4\n0.6,1e999,4\n0.7,1,1\n");
    gw_test_log log;
    gw_hydro *h = SENTINEL;
    gw_assert_status(load_logged(path, &log, &h), GW_EPARSE);
    assert_names_line(&log, path, 3);
    assert_names_line(&log, path, 5);
    assert_names_line(&log, path, 7);
    assert_int_equal(log.count, 3);
    assert_ptr_equal(h, SENTINEL);
}

static void empty_and_binary_files_are_rejected(void **state)
{
    (void)state;
    gw_test_log log;
    gw_hydro *h = SENTINEL;
    const char *path = write_tmp("empty.csv", "", 0);
    gw_assert_status(load_logged(path, &log, &h), GW_EPARSE);
    assert_true(gw_test_log_contains(&log, path));

    unsigned char junk[4096];
    unsigned s = 12345u;
    for (size_t i = 0; i < sizeof junk; ++i) {
        s = s * 1103515245u + 12345u;
        junk[i] = (unsigned char)(s >> 16);
    }
    path = write_tmp("junk.bin", (const char *)junk, sizeof junk);
    gw_assert_status(load_logged(path, &log, &h), GW_EPARSE);
    assert_true(gw_test_log_contains(&log, path));

    /* a valid header, then binary garbage in a data row */
    static const char mixed[] = "omega,A,B\n0.1,1,0\n0.2,\0\1\2,1\n0.3,3,2\n0.4,4,3\n";
    path = write_tmp("mixed.csv", mixed, sizeof mixed - 1);
    gw_assert_status(load_logged(path, &log, &h), GW_EPARSE);
    assert_names_line(&log, path, 3);
    assert_ptr_equal(h, SENTINEL);
}

static void truncated_file_at_every_offset_never_crashes(void **state)
{
    (void)state;
    size_t len = sizeof GOOD5 - 1;
    for (size_t cut = 0; cut < len; ++cut) {
        const char *path = write_tmp("trunc.csv", GOOD5, cut);
        gw_test_log log;
        gw_hydro *h = NULL;
        gw_status st = load_logged(path, &log, &h);
        if (st == GW_OK) {
            /* a cut at a row boundary can still be a valid, shorter file */
            assert_true(gw_hydro_size(h) >= GW_HYDRO_MIN_POINTS);
            gw_hydro_free(h);
        } else {
            assert_true(st == GW_EPARSE);
            assert_null(h);
            assert_true(log.count >= 1);
        }
    }
}

static void io_and_argument_errors(void **state)
{
    (void)state;
    gw_test_log log;
    gw_hydro *h = SENTINEL;
    gw_assert_status(load_logged("/nonexistent/dir/file.csv", &log, &h), GW_EIO);
    assert_true(gw_test_log_contains(&log, "/nonexistent/dir/file.csv"));
    gw_assert_status(gw_hydro_load(NULL, NULL, &h), GW_EINVAL);
    const char *path = WRITE("args.csv", GOOD5);
    gw_assert_status(gw_hydro_load(path, NULL, NULL), GW_EINVAL);
    gw_hydro_load_params p;
    gw_hydro_load_params_init(&p);
    p.dof_i = 0;
    gw_assert_status(gw_hydro_load(path, &p, &h), GW_EINVAL);
    gw_hydro_load_params_init(&p);
    p.dof_j = 7;
    gw_assert_status(gw_hydro_load(path, &p, &h), GW_EINVAL);
    gw_hydro_load_params_init(&p);
    p.body = -1;
    gw_assert_status(gw_hydro_load(path, &p, &h), GW_EINVAL);
    gw_hydro_load_params_init(&p);
    p.rho = -1;
    gw_assert_status(gw_hydro_load(path, &p, &h), GW_EINVAL);
    gw_hydro_load_params_init(&p);
    p.g = NAN;
    gw_assert_status(gw_hydro_load(path, &p, &h), GW_ENONFINITE);
    gw_hydro_load_params_init(&p);
    p.struct_size = 3;
    gw_assert_status(gw_hydro_load(path, &p, &h), GW_EINVAL);
    assert_ptr_equal(h, SENTINEL);
}

static void allocation_failure_is_clean(void **state)
{
    (void)state;
    const char *path = WRITE("alloc.csv", GOOD5);
    for (long k = 1; k <= 8; ++k) {
        gw_hydro *h = SENTINEL;
        gw_alloc_reset();
        gw_alloc_fail_nth(k);
        gw_status st = gw_hydro_load(path, NULL, &h);
        gw_alloc_fail_nth(0);
        if (st == GW_OK) {
            gw_hydro_free(h);
            break; /* k exceeds the number of allocations */
        }
        assert_true(st == GW_ENOMEM);
        assert_ptr_equal(h, SENTINEL);
    }
}

/* Independent parse of a shared CSV: rows of 3 or 5 numbers after '#' lines and a header. */
static size_t parse_rows(const char *path, double (*rows)[5], size_t cap, int *ncols)
{
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    char line[4096];
    size_t n = 0;
    int header = 0;
    *ncols = 0;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#' || line[0] == '\n') continue;
        if (!header) {
            header = 1;
            int commas = 0;
            for (char *c = line; *c; ++c) commas += *c == ',';
            *ncols = commas + 1;
            continue;
        }
        assert_true(n < cap);
        char *s = line;
        for (int k = 0; k < *ncols; ++k) {
            char *end;
            rows[n][k] = strtod(s, &end);
            assert_true(end != s);
            s = end + 1;
        }
        ++n;
    }
    fclose(f);
    return n;
}

static void every_shared_csv_loads_with_its_values(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    static const char *files[] = {"fpso_wamit.csv", "tanker_wamit.csv", "s175_veres.csv",
                                  "cylinder_wamit.csv", "cylinder_aqwa.csv", "cylinder_nemoh.csv",
                                  "ellipsoid_capytaine.csv"};
    static double rows[2048][5];
    for (size_t fi = 0; fi < sizeof files / sizeof files[0]; ++fi) {
        char rel[256], path[1024];
        snprintf(rel, sizeof rel, "hydro/%s", files[fi]);
        assert_non_null(gw_test_data_path(path, sizeof path, rel));
        int ncols;
        size_t n = parse_rows(path, rows, 2048, &ncols);
        gw_test_log log;
        gw_hydro *h = NULL;
        gw_status st = load_logged(path, &log, &h);
        if (st != GW_OK) print_error("%s:\n%s", path, log.text);
        gw_assert_ok(st);
        assert_int_equal(gw_hydro_size(h), n);
        assert_int_equal(gw_hydro_has_excitation(h), ncols == 5);
        for (size_t i = 0; i < n; ++i) {
            double w, a, b;
            gw_assert_ok(gw_hydro_get(h, i, &w, &a, &b));
            assert_true(w == rows[i][0] && a == rows[i][1] && b == rows[i][2]);
            if (ncols == 5) {
                gw_assert_ok(gw_hydro_get_excitation(h, i, &w, &a));
                assert_true(w == rows[i][3] && a == rows[i][4]);
            }
        }
        gw_hydro_free(h);
    }
}

static void shared_csv_headers_give_ainf_and_restoring(void **state)
{
    (void)state;
    GW_REQUIRE_DATA();
    struct { const char *file; int has_ainf; double ainf, c; } cases[] = {
        {"hydro/fpso_wamit.csv", 1, 3.915368e+11, 2.476572e+11},
        {"hydro/tanker_wamit.csv", 1, 5.801047e+11, 4.369699e+11},
        {"hydro/cylinder_wamit.csv", 1, 1.427116e+01, -6.484843e+02},
        {"hydro/s175_veres.csv", 0, 0, 5.026455e+10},
        {"hydro/ellipsoid_capytaine.csv", 0, 0, 2.648817e+06},
        {"hydro/cylinder_aqwa.csv", 0, 0, -6.47610e+02},
        {"hydro/cylinder_nemoh.csv", 0, 0, -6.326667e+02},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        char path[1024];
        assert_non_null(gw_test_data_path(path, sizeof path, cases[i].file));
        gw_hydro *h = NULL;
        gw_assert_ok(gw_hydro_load(path, NULL, &h));
        double v = 0;
        assert_int_equal(gw_hydro_ainf(h, &v), cases[i].has_ainf);
        if (cases[i].has_ainf) assert_true(v == cases[i].ainf);
        assert_int_equal(gw_hydro_restoring(h, &v), 1);
        assert_true(v == cases[i].c);
        gw_hydro_free(h);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(params_defaults),
        cmocka_unit_test(valid_file_round_trip),
        cmocka_unit_test(three_columns_have_no_excitation),
        cmocka_unit_test(broken_files_are_rejected_naming_the_line),
        cmocka_unit_test(every_error_is_reported_not_just_the_first),
        cmocka_unit_test(empty_and_binary_files_are_rejected),
        cmocka_unit_test(truncated_file_at_every_offset_never_crashes),
        cmocka_unit_test(io_and_argument_errors),
        cmocka_unit_test(allocation_failure_is_clean),
        cmocka_unit_test(every_shared_csv_loads_with_its_values),
        cmocka_unit_test(shared_csv_headers_give_ainf_and_restoring),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
