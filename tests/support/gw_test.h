/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Shared helpers for gyrowec's cmocka tests: near-equality and status
 * assertions that print both sides, a counting (and failing) heap for the
 * no-allocation tests, a log-message collector, and the location of the
 * shared test data (../shared/data) with a visible skip when it is absent.
 */
#ifndef GW_TEST_H
#define GW_TEST_H

/* cmocka.h needs these first (Debian cmocka 1.1.5). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <string.h>

#include <gyrowec/common.h>

/* ---- assertions --------------------------------------------------------- */

/** Fails unless |a - b| <= atol + rtol*|b| (NaN always fails); prints both. */
#define gw_assert_near(a, b, rtol, atol) \
    gw_test_assert_near_((double)(a), (double)(b), (rtol), (atol), #a, #b, __FILE__, __LINE__)

/** Fails unless expr returns the status `expected`; prints both names and messages. */
#define gw_assert_status(expr, expected) \
    gw_test_assert_status_((int)(expr), (int)(expected), #expr, __FILE__, __LINE__)

/** Shorthand: the call must succeed. */
#define gw_assert_ok(expr) gw_assert_status((expr), GW_OK)

void gw_test_assert_near_(double a, double b, double rtol, double atol, const char *sa,
                          const char *sb, const char *file, int line);
void gw_test_assert_status_(int got, int expected, const char *expr, const char *file, int line);

/* ---- precision --------------------------------------------------------
 * Runtime-tier tests are built twice: against libgyrowec (gw_real = double)
 * and against libgyrowec_f (GW_USE_FLOAT). GW_TOL(d, f) is the tolerance
 * each precision must meet: the float value states what float costs. */
#ifdef GW_USE_FLOAT
#  define GW_TEST_FLOAT 1
#  define GW_TOL(dbl, flt) (flt)
#else
#  define GW_TEST_FLOAT 0
#  define GW_TOL(dbl, flt) (dbl)
#endif
/** Skip, visibly, a check that is meaningless in float (e.g. an observed
 *  convergence order below float round-off). */
#define GW_SKIP_IN_FLOAT(reason)                                                   \
    do {                                                                           \
        if (GW_TEST_FLOAT) {                                                       \
            print_message("[  SKIP    ] float build: %s (%s)\n", reason, __func__); \
            skip();                                                                \
        }                                                                          \
    } while (0)

/* ---- heap accounting ------------------------------------------------------
 * Test executables link the static library with -Wl,--wrap=malloc,calloc,
 * realloc,free (see tests/CMakeLists.txt), so every heap call the library
 * makes passes through these counters. Calls made inside shared libraries
 * (LAPACK, libc itself) are not seen. */

/** Zero the counters. */
void gw_alloc_reset(void);
/** Number of malloc + calloc + realloc calls since the last reset. */
long gw_alloc_count(void);
/** Number of free calls (of non-NULL pointers) since the last reset. */
long gw_free_count(void);
/** While on (nonzero), every malloc/calloc/realloc fails and returns NULL. */
void gw_alloc_set_fail(int on);
/** Fail only the k-th (1-based) allocation from now on; 0 disables. */
void gw_alloc_fail_nth(long k);

/* ---- log capture -------------------------------------------------------- */
typedef struct gw_test_log {
    int count;            /**< messages received */
    gw_status last_status;
    char text[8192];      /**< all messages, one per line (truncated when full) */
} gw_test_log;

/** A gw_log_fn that appends to the gw_test_log passed as user. */
void gw_test_log_fn(void *user, gw_status s, const char *message);
/** 1 if any captured message contains needle. */
int gw_test_log_contains(const gw_test_log *log, const char *needle);
/** Zero the gw_test_log lg and point the log of the params struct p (any
 *  struct with log and log_user fields: gw_radfit_params,
 *  gw_hydro_load_params, ...) at it. */
#define GW_TEST_LOG_INTO(p, lg)       \
    do {                              \
        memset(&(lg), 0, sizeof(lg)); \
        (p).log = gw_test_log_fn;     \
        (p).log_user = &(lg);         \
    } while (0)

/* ---- steady sinusoid fit ----------------------------------------------------
 * Least squares x(t) ~ a cos(wt) + b sin(wt) + c0 over samples (normal
 * equations of a 3x3 system, well conditioned over whole periods): the
 * steady amplitude and phase of a simulated response. */
typedef struct gw_sine_fit {
    double n[3][3], r[3];
} gw_sine_fit;
/** Start a fit (all sums zero). */
void gw_sine_fit_init(gw_sine_fit *f);
/** Add the sample x at time t for the angular frequency w. */
void gw_sine_fit_add(gw_sine_fit *f, double w, double t, double x);
/** Solve for a, b, c0 (any output may be NULL). */
void gw_sine_fit_solve(const gw_sine_fit *f, double *a, double *b, double *c0);

/* ---- shared data and visible skips --------------------------------------
 * The shared data (../shared/data, or GW_DATA_DIR) counts as present when
 * its hydro/ folder exists. A test that needs it starts with
 * GW_REQUIRE_DATA(); main ends with `return gw_run_tests(tests);`, which
 * returns GW_TEST_SKIP_CODE (77, ctest's SKIP_RETURN_CODE set on every test
 * by tests/CMakeLists.txt) when no test failed but one was skipped for
 * missing data: ctest then reports the executable as "Skipped", not
 * "Passed". A file whose every test needs the data may instead start main
 * with `if (!gw_test_require_data()) return GW_TEST_SKIP_CODE;`. */

/** Exit code of a test executable that skipped for missing data. */
#define GW_TEST_SKIP_CODE 77

/** Directory of the shared test data (env GW_DATA_DIR, else the build-time
 *  default), or NULL when it (or its hydro/ folder) does not exist. */
const char *gw_test_data_dir(void);
/** Join the data dir and a relative path into buf; returns buf or NULL
 *  (no data dir, or the path does not fit). */
const char *gw_test_data_path(char *buf, size_t cap, const char *rel);
/** 1 when the shared data is present; else prints why, records a data skip
 *  (see gw_run_tests) and returns 0. */
int gw_test_require_data(void);
/** Skip the current test, visibly, when the shared data is absent. */
#define GW_REQUIRE_DATA()                                                                  \
    do {                                                                                   \
        if (!gw_test_require_data()) {                                                     \
            print_message("[  SKIP    ] shared data not found (set GW_DATA_DIR): %s\n",   \
                          __func__);                                                       \
            skip();                                                                        \
        }                                                                                  \
    } while (0)
/** Number of data skips recorded so far by gw_test_require_data. */
int gw_test_data_skips(void);
/** Exit code of a test executable from cmocka's failure count: the failures
 *  if any, else GW_TEST_SKIP_CODE when a test skipped for missing data, else 0. */
int gw_test_exit_code(int failures);
/** Run a cmocka group and return gw_test_exit_code of its failures. */
#define gw_run_tests(group) gw_test_exit_code(cmocka_run_group_tests(group, NULL, NULL))

/** Directory for files a test writes (build tree), never NULL. */
const char *gw_test_tmp_dir(void);

#endif /* GW_TEST_H */
