/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Scatter diagrams (gw_design_scatter_create / _load): long and matrix CSV
 * layouts, comments, Tp or Te, probabilities or hours per year (normalised,
 * with a log note), zero bins dropped; empty, negative, malformed and
 * missing input give clear statuses and write nothing.
 */
#include "gw_test.h"

#include <gyrowec/design.h>

#include <stdio.h>
#include <string.h>

static const char *write_file(const char *name, const char *text)
{
    static char path[1024];
    snprintf(path, sizeof path, "%s/%s", gw_test_tmp_dir(), name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    return path;
}

static void bin(const gw_design_scatter *s, size_t i, double hs, double t, double p)
{
    double a, b, c;
    gw_assert_ok(gw_design_scatter_get(s, i, &a, &b, &c));
    gw_assert_near(a, hs, 1e-15, 0);
    gw_assert_near(b, t, 1e-15, 0);
    gw_assert_near(c, p, 1e-14, 0);
}

static void test_long_format(void **state)
{
    (void)state;
    gw_test_log log;
    memset(&log, 0, sizeof log);
    gw_design_scatter *s = NULL;
    const char *path = write_file("scatter_long.csv",
                                  "# site A, probabilities\n"
                                  "hs,tp,p\n"
                                  "0.5, 1.5, 0.25\n"
                                  "\n"
                                  "% another comment style\n"
                                  "0.5, 2.0, 0.25\n"
                                  "1.0, 1.5, 0.5\n"
                                  "1.0, 2.0, 0\n");
    gw_assert_ok(gw_design_scatter_load(path, gw_test_log_fn, &log, &s));
    assert_int_equal(gw_design_scatter_size(s), 3); /* the zero bin is dropped */
    assert_int_equal(gw_design_scatter_period(s), GW_DESIGN_PERIOD_TP);
    bin(s, 0, 0.5, 1.5, 0.25);
    bin(s, 2, 1.0, 1.5, 0.5);
    assert_false(gw_test_log_contains(&log, "normalised"));
    gw_design_scatter_free(s);

    /* columns in another order, Te and hours per year: normalised with a note */
    s = NULL;
    path = write_file("scatter_hours.csv", "te;hours;Hs\n1.2;4383;0.5\n1.7;4383;1.0\n");
    gw_assert_ok(gw_design_scatter_load(path, gw_test_log_fn, &log, &s));
    assert_int_equal(gw_design_scatter_period(s), GW_DESIGN_PERIOD_TE);
    bin(s, 1, 1.0, 1.7, 0.5);
    assert_true(gw_test_log_contains(&log, "normalised"));
    assert_true(gw_test_log_contains(&log, "hours per year"));
    gw_design_scatter_free(s);

    /* no header, blank separated */
    s = NULL;
    path = write_file("scatter_plain.txt", "0.25 1.0 3\n0.75 2.0 1\n");
    gw_assert_ok(gw_design_scatter_load(path, NULL, NULL, &s));
    bin(s, 0, 0.25, 1.0, 0.75);
    bin(s, 1, 0.75, 2.0, 0.25);
    gw_design_scatter_free(s);
}

static void test_matrix_format(void **state)
{
    (void)state;
    gw_design_scatter *s = NULL;
    const char *path = write_file("scatter_matrix.csv",
                                  "# hours per year, Hs rows x Tp columns\n"
                                  "Hs\\Tp, 1.0, 1.5, 2.0\n"
                                  "0.25, 100, 200, 0\n"
                                  "0.75, 0, 300, 400\n");
    gw_assert_ok(gw_design_scatter_load(path, NULL, NULL, &s));
    assert_int_equal(gw_design_scatter_size(s), 4);
    assert_int_equal(gw_design_scatter_period(s), GW_DESIGN_PERIOD_TP);
    bin(s, 0, 0.25, 1.0, 0.1);
    bin(s, 1, 0.25, 1.5, 0.2);
    bin(s, 2, 0.75, 1.5, 0.3);
    bin(s, 3, 0.75, 2.0, 0.4);
    gw_design_scatter_free(s);
    s = NULL;
    path = write_file("scatter_matrix_te.csv", "Hs/Te\t1.0\t2.0\n0.5\t0.5\t0.5\n");
    gw_assert_ok(gw_design_scatter_load(path, NULL, NULL, &s));
    assert_int_equal(gw_design_scatter_period(s), GW_DESIGN_PERIOD_TE);
    bin(s, 1, 0.5, 2.0, 0.5);
    gw_design_scatter_free(s);
}

static void test_bad_input(void **state)
{
    (void)state;
    gw_test_log log;
    memset(&log, 0, sizeof log);
    gw_design_scatter *keep = (gw_design_scatter *)&log, *s = keep;
    gw_assert_status(gw_design_scatter_load(write_file("e1.csv", ""), gw_test_log_fn, &log, &s), GW_EINVAL);
    assert_true(gw_test_log_contains(&log, "empty"));
    gw_assert_status(gw_design_scatter_load(write_file("e2.csv", "# only a comment\nhs,tp,p\n"), NULL, NULL, &s),
                     GW_EINVAL);
    gw_assert_status(gw_design_scatter_load(write_file("e3.csv", "hs,tp,p\n1,2,-0.5\n1,3,1.5\n"), gw_test_log_fn,
                                            &log, &s),
                     GW_EINVAL);
    assert_true(gw_test_log_contains(&log, "negative probability"));
    gw_assert_status(gw_design_scatter_load(write_file("e4.csv", "hs,tp,p\n1,2,0\n"), NULL, NULL, &s), GW_EINVAL);
    gw_assert_status(gw_design_scatter_load(write_file("e5.csv", "hs,tp,p\n1,x,1\n"), gw_test_log_fn, &log, &s),
                     GW_EPARSE);
    assert_true(gw_test_log_contains(&log, "e5.csv:2"));
    gw_assert_status(gw_design_scatter_load(write_file("e6.csv", "hs,tp,p\n1,2\n"), NULL, NULL, &s), GW_EPARSE);
    gw_assert_status(gw_design_scatter_load(write_file("e7.csv", "Hs\\Tp,1,2\n0.5,1\n"), NULL, NULL, &s),
                     GW_EPARSE);
    gw_assert_status(gw_design_scatter_load(write_file("e8.csv", "1 2 3 4\n"), NULL, NULL, &s), GW_EPARSE);
    gw_assert_status(gw_design_scatter_load(write_file("e9.csv", "hs,tp,p\n-1,2,1\n"), NULL, NULL, &s), GW_EINVAL);
    gw_assert_status(gw_design_scatter_load(write_file("e10.csv", "hs,tp,p\n1,0,1\n"), NULL, NULL, &s), GW_EINVAL);
    gw_assert_status(gw_design_scatter_load(write_file("e11.csv", "hs,tp,p\n1,2,nan\n"), NULL, NULL, &s),
                     GW_ENONFINITE);
    gw_assert_status(gw_design_scatter_load("/nonexistent/dir/x.csv", NULL, NULL, &s), GW_EIO);
    gw_assert_status(gw_design_scatter_load(NULL, NULL, NULL, &s), GW_EINVAL);
    assert_ptr_equal(s, keep);
    const double hs = 1, tp = 2, p = 1;
    gw_assert_status(gw_design_scatter_create(0, &hs, &tp, &p, 0, NULL, NULL, &s), GW_EINVAL);
    gw_assert_status(gw_design_scatter_create(1, &hs, &tp, &p, 5, NULL, NULL, &s), GW_EINVAL);
    gw_assert_status(gw_design_scatter_create(1, NULL, &tp, &p, 0, NULL, NULL, &s), GW_EINVAL);
    assert_ptr_equal(s, keep);
    /* allocation failure */
    gw_alloc_set_fail(1);
    gw_assert_status(gw_design_scatter_create(1, &hs, &tp, &p, 0, NULL, NULL, &s), GW_ENOMEM);
    gw_alloc_set_fail(0);
    assert_ptr_equal(s, keep);
    s = NULL;
    gw_assert_ok(gw_design_scatter_create(1, &hs, &tp, &p, 0, NULL, NULL, &s));
    double a = -7;
    gw_assert_status(gw_design_scatter_get(s, 1, &a, NULL, NULL), GW_ESIZE);
    gw_assert_status(gw_design_scatter_get(NULL, 0, &a, NULL, NULL), GW_EINVAL);
    assert_true(a == -7);
    assert_int_equal(gw_design_scatter_size(NULL), 0);
    assert_int_equal(gw_design_scatter_period(NULL), -1);
    gw_design_scatter_free(s);
    gw_design_scatter_free(NULL);
}

static void test_load_allocation_failures(void **state)
{
    (void)state;
    char text[8192] = "hs,tp,p\n";
    for (int i = 0; i < 150; ++i) {
        char row[64];
        snprintf(row, sizeof row, "%.2f,%.2f,1\n", 0.1 + 0.01 * i, 1.0 + 0.01 * i);
        strcat(text, row);
    }
    const char *path = write_file("scatter_big.csv", text);
    gw_design_scatter *s = NULL, *keep = (gw_design_scatter *)&text;
    gw_alloc_reset();
    gw_assert_ok(gw_design_scatter_load(path, NULL, NULL, &s));
    assert_int_equal(gw_design_scatter_size(s), 150);
    bin(s, 149, 0.1 + 1.49, 1.0 + 1.49, 1.0 / 150);
    gw_design_scatter_free(s);
    const long n = gw_alloc_count();
    for (long k = 1; k <= n; ++k) {
        s = keep;
        gw_alloc_reset();
        gw_alloc_fail_nth(k);
        gw_status st = gw_design_scatter_load(path, NULL, NULL, &s);
        gw_alloc_fail_nth(0);
        if (st == GW_OK) {
            gw_design_scatter_free(s);
        } else {
            gw_assert_status(st, GW_ENOMEM);
            assert_ptr_equal(s, keep);
        }
        /* (leaks: the reader grows its rows with realloc, which the counters cannot
           balance; the asan preset checks them) */
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_long_format),
        cmocka_unit_test(test_matrix_format),
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_load_allocation_failures),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
