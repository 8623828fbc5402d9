/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Implementation of the shared test helpers (see gw_test.h): assertions
 * that print both values, a wrapped heap that counts and can fail, log
 * capture and the shared-data location.
 */
#include "gw_test.h"

#include <math.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

void gw_test_assert_near_(double a, double b, double rtol, double atol, const char *sa,
                          const char *sb, const char *file, int line)
{
    double diff = fabs(a - b);
    double tol = atol + rtol * fabs(b);
    if (!(diff <= tol)) { /* NaN fails */
        print_error("%s = %.17g\n%s = %.17g\n|diff| = %.3e > tol %.3e (rtol %.1e, atol %.1e)\n",
                    sa, a, sb, b, diff, tol, rtol, atol);
        _fail(file, line);
    }
}

void gw_test_assert_status_(int got, int expected, const char *expr, const char *file, int line)
{
    if (got != expected) {
        print_error("%s\n  returned %s (%d: %s)\n  expected %s (%d: %s)\n", expr,
                    gw_status_name((gw_status)got), got, gw_strerror((gw_status)got),
                    gw_status_name((gw_status)expected), expected,
                    gw_strerror((gw_status)expected));
        _fail(file, line);
    }
}

/* ---- wrapped heap ------------------------------------------------------- */
/* atomic: the library's sweeps and the site optimiser allocate on threads */
static atomic_long alloc_calls, free_calls, fail_nth;
static atomic_int fail_all;

void *__real_malloc(size_t n);
void *__real_calloc(size_t m, size_t n);
void *__real_realloc(void *p, size_t n);
void __real_free(void *p);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t m, size_t n);
void *__wrap_realloc(void *p, size_t n);
void __wrap_free(void *p);

static int should_fail(void)
{
    atomic_fetch_add(&alloc_calls, 1);
    if (atomic_load(&fail_all)) return 1;
    if (atomic_load(&fail_nth) > 0 && atomic_fetch_sub(&fail_nth, 1) == 1) return 1;
    return 0;
}
void *__wrap_malloc(size_t n) { return should_fail() ? NULL : __real_malloc(n); }
void *__wrap_calloc(size_t m, size_t n) { return should_fail() ? NULL : __real_calloc(m, n); }
void *__wrap_realloc(void *p, size_t n) { return should_fail() ? NULL : __real_realloc(p, n); }
void __wrap_free(void *p)
{
    if (p) ++free_calls;
    __real_free(p);
}

void gw_alloc_reset(void) { alloc_calls = free_calls = 0; }
long gw_alloc_count(void) { return alloc_calls; }
long gw_free_count(void) { return free_calls; }
void gw_alloc_set_fail(int on) { fail_all = on; }
void gw_alloc_fail_nth(long k) { fail_nth = k; }

/* ---- log capture -------------------------------------------------------- */
void gw_test_log_fn(void *user, gw_status s, const char *message)
{
    gw_test_log *log = (gw_test_log *)user;
    if (!log) return;
    log->count++;
    log->last_status = s;
    size_t used = strlen(log->text);
    if (used + 2 < sizeof log->text)
        snprintf(log->text + used, sizeof log->text - used, "%s\n", message ? message : "(null)");
    if (getenv("GW_TEST_VERBOSE")) fprintf(stderr, "[log %s] %s\n", gw_status_name(s), message);
}

int gw_test_log_contains(const gw_test_log *log, const char *needle)
{
    return log && needle && strstr(log->text, needle) != NULL;
}

/* ---- steady sinusoid fit ---------------------------------------------------- */
void gw_sine_fit_init(gw_sine_fit *f) { memset(f, 0, sizeof *f); }

void gw_sine_fit_add(gw_sine_fit *f, double w, double t, double x)
{
    double phi[3] = {cos(w * t), sin(w * t), 1.0};
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) f->n[i][j] += phi[i] * phi[j];
        f->r[i] += phi[i] * x;
    }
}

void gw_sine_fit_solve(const gw_sine_fit *f, double *a, double *b, double *c0)
{
    double m[3][4], x[3];
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m[i][j] = f->n[i][j];
        m[i][3] = f->r[i];
    }
    for (int k = 0; k < 3; ++k) /* Gaussian elimination: the matrix is SPD */
        for (int i = k + 1; i < 3; ++i) {
            double q = m[i][k] / m[k][k];
            for (int j = k; j < 4; ++j) m[i][j] -= q * m[k][j];
        }
    for (int k = 2; k >= 0; --k) {
        double s = m[k][3];
        for (int j = k + 1; j < 3; ++j) s -= m[k][j] * x[j];
        x[k] = s / m[k][k];
    }
    if (a) *a = x[0];
    if (b) *b = x[1];
    if (c0) *c0 = x[2];
}

/* ---- shared data -------------------------------------------------------- */
#ifndef GW_TEST_DEFAULT_DATA_DIR
#define GW_TEST_DEFAULT_DATA_DIR "../shared/data"
#endif
#ifndef GW_TEST_TMP_DIR
#define GW_TEST_TMP_DIR "."
#endif

const char *gw_test_data_dir(void)
{
    const char *d = getenv("GW_DATA_DIR");
    if (!d || !*d) d = GW_TEST_DEFAULT_DATA_DIR;
    struct stat st;
    char sub[4096];
    if (stat(d, &st) != 0 || !S_ISDIR(st.st_mode)) return NULL;
    /* an empty or unrelated directory is "absent": the layout has hydro/ */
    int n = snprintf(sub, sizeof sub, "%s/hydro", d);
    if (n <= 0 || (size_t)n >= sizeof sub || stat(sub, &st) != 0 || !S_ISDIR(st.st_mode)) return NULL;
    return d;
}

/* test-support bookkeeping only (one test process, tests run in sequence) */
static int data_skips;

int gw_test_require_data(void)
{
    if (gw_test_data_dir()) return 1;
    if (data_skips++ == 0) {
        const char *d = getenv("GW_DATA_DIR");
        print_message("[  SKIP    ] shared data (a folder with hydro/) not found at %s: "
                      "set GW_DATA_DIR or put the data at ../shared/data\n",
                      (d && *d) ? d : GW_TEST_DEFAULT_DATA_DIR);
    }
    return 0;
}

int gw_test_data_skips(void)
{
    return data_skips;
}

int gw_test_exit_code(int failures)
{
    if (failures) return failures;
    if (data_skips) {
        print_message("[  SKIPPED ] %d test(s) skipped for missing shared data: exit %d (ctest: Skipped)\n",
                      data_skips, GW_TEST_SKIP_CODE);
        return GW_TEST_SKIP_CODE;
    }
    return 0;
}

const char *gw_test_data_path(char *buf, size_t cap, const char *rel)
{
    const char *d = gw_test_data_dir();
    if (!d || !buf || !rel) return NULL;
    int n = snprintf(buf, cap, "%s/%s", d, rel);
    return (n > 0 && (size_t)n < cap) ? buf : NULL;
}

const char *gw_test_tmp_dir(void) { return GW_TEST_TMP_DIR; }
