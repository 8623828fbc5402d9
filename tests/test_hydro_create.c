/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * hydro: building a data set from arrays. Valid data round-trips exactly;
 * every invalid input gives its documented status and leaves *out (and the
 * handle) untouched; allocation failure is clean; setters validate.
 */
#include "gw_test.h"

#include <math.h>
#include <string.h>
#include <gyrowec/hydro.h>

#define N 6
static const double W[N] = {0.1, 0.2, 0.4, 0.8, 1.6, 3.2};
static const double A[N] = {10.0, 11.0, 12.5, 11.0, 9.0, 8.5};
static const double B[N] = {0.0, 0.5, 2.0, 3.0, 1.0, 0.25};

static gw_hydro *const SENTINEL = (gw_hydro *)(void *)&SENTINEL;

static void round_trip(void **state)
{
    (void)state;
    gw_hydro *h = NULL;
    gw_assert_ok(gw_hydro_create(N, W, A, B, &h));
    assert_int_equal(gw_hydro_size(h), N);
    for (size_t i = 0; i < N; ++i) {
        double w, a, b;
        gw_assert_ok(gw_hydro_get(h, i, &w, &a, &b));
        assert_true(w == W[i] && a == A[i] && b == B[i]); /* exact copies */
    }
    double x = -1;
    assert_int_equal(gw_hydro_ainf(h, &x), 0);
    assert_true(x == -1); /* unknown: untouched */
    assert_int_equal(gw_hydro_restoring(h, &x), 0);
    assert_int_equal(gw_hydro_has_excitation(h), 0);
    double re = 7, im = 7;
    gw_assert_status(gw_hydro_get_excitation(h, 0, &re, &im), GW_ESTATE);
    assert_true(re == 7 && im == 7);

    gw_assert_ok(gw_hydro_set_ainf(h, 7.25));
    assert_int_equal(gw_hydro_ainf(h, &x), 1);
    assert_true(x == 7.25);
    assert_int_equal(gw_hydro_ainf(h, NULL), 1);
    gw_assert_ok(gw_hydro_set_restoring(h, -648.5)); /* negative is legal */
    assert_int_equal(gw_hydro_restoring(h, &x), 1);
    assert_true(x == -648.5);

    double xr[N], xi[N];
    for (size_t i = 0; i < N; ++i) xr[i] = 100.0 * (double)i, xi[i] = -3.0 * (double)i;
    gw_assert_ok(gw_hydro_set_excitation(h, xr, xi));
    assert_int_equal(gw_hydro_has_excitation(h), 1);
    for (size_t i = 0; i < N; ++i) {
        gw_assert_ok(gw_hydro_get_excitation(h, i, &re, &im));
        assert_true(re == xr[i] && im == xi[i]);
    }
    gw_hydro_free(h);
}

static void the_caller_arrays_are_copied(void **state)
{
    (void)state;
    double w[N], a[N], b[N];
    memcpy(w, W, sizeof w), memcpy(a, A, sizeof a), memcpy(b, B, sizeof b);
    gw_hydro *h = NULL;
    gw_assert_ok(gw_hydro_create(N, w, a, b, &h));
    w[0] = 99, a[0] = 99, b[0] = 99;
    double x, y, z;
    gw_assert_ok(gw_hydro_get(h, 0, &x, &y, &z));
    assert_true(x == W[0] && y == A[0] && z == B[0]);
    gw_hydro_free(h);
}

static void invalid_create_leaves_out_untouched(void **state)
{
    (void)state;
    gw_hydro *h = SENTINEL;
    gw_assert_status(gw_hydro_create(N, NULL, A, B, &h), GW_EINVAL);
    gw_assert_status(gw_hydro_create(N, W, NULL, B, &h), GW_EINVAL);
    gw_assert_status(gw_hydro_create(N, W, A, NULL, &h), GW_EINVAL);
    gw_assert_status(gw_hydro_create(N, W, A, B, NULL), GW_EINVAL);
    gw_assert_status(gw_hydro_create(0, W, A, B, &h), GW_ESIZE);
    gw_assert_status(gw_hydro_create(3, W, A, B, &h), GW_ESIZE);
    assert_ptr_equal(h, SENTINEL);
    gw_assert_ok(gw_hydro_create(4, W, A, B, &h)); /* the minimum */
    assert_ptr_not_equal(h, SENTINEL);
    gw_hydro_free(h);
}

static void nonfinite_values_are_rejected(void **state)
{
    (void)state;
    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (int which = 0; which < 3; ++which) {
        for (int k = 0; k < 3; ++k) {
            for (size_t pos = 0; pos < N; pos += N - 1) {
                double w[N], a[N], b[N];
                memcpy(w, W, sizeof w), memcpy(a, A, sizeof a), memcpy(b, B, sizeof b);
                double *arr = which == 0 ? w : which == 1 ? a : b;
                arr[pos] = bad[k];
                gw_hydro *h = SENTINEL;
                gw_assert_status(gw_hydro_create(N, w, a, b, &h), GW_ENONFINITE);
                assert_ptr_equal(h, SENTINEL);
            }
        }
    }
}

static void omega_must_be_positive_and_strictly_increasing(void **state)
{
    (void)state;
    double w[N];
    gw_hydro *h = SENTINEL;
    memcpy(w, W, sizeof w);
    w[0] = 0.0;
    gw_assert_status(gw_hydro_create(N, w, A, B, &h), GW_EINVAL);
    w[0] = -0.1;
    gw_assert_status(gw_hydro_create(N, w, A, B, &h), GW_EINVAL);
    memcpy(w, W, sizeof w);
    w[3] = w[2]; /* repeated */
    gw_assert_status(gw_hydro_create(N, w, A, B, &h), GW_EINVAL);
    memcpy(w, W, sizeof w);
    w[4] = 0.5; /* decreasing */
    gw_assert_status(gw_hydro_create(N, w, A, B, &h), GW_EINVAL);
    assert_ptr_equal(h, SENTINEL);
}

static void setters_and_getters_validate(void **state)
{
    (void)state;
    gw_hydro *h = NULL;
    gw_assert_ok(gw_hydro_create(N, W, A, B, &h));
    gw_assert_status(gw_hydro_set_ainf(NULL, 1.0), GW_EINVAL);
    gw_assert_status(gw_hydro_set_ainf(h, NAN), GW_ENONFINITE);
    gw_assert_status(gw_hydro_set_ainf(h, INFINITY), GW_ENONFINITE);
    assert_int_equal(gw_hydro_ainf(h, NULL), 0); /* failed set left it unknown */
    gw_assert_status(gw_hydro_set_restoring(NULL, 1.0), GW_EINVAL);
    gw_assert_status(gw_hydro_set_restoring(h, -INFINITY), GW_ENONFINITE);
    assert_int_equal(gw_hydro_restoring(h, NULL), 0);

    double xr[N] = {0}, xi[N] = {0};
    gw_assert_status(gw_hydro_set_excitation(NULL, xr, xi), GW_EINVAL);
    gw_assert_status(gw_hydro_set_excitation(h, NULL, xi), GW_EINVAL);
    gw_assert_status(gw_hydro_set_excitation(h, xr, NULL), GW_EINVAL);
    xi[N - 1] = NAN;
    gw_assert_status(gw_hydro_set_excitation(h, xr, xi), GW_ENONFINITE);
    assert_int_equal(gw_hydro_has_excitation(h), 0);

    double w = -1, a = -1, b = -1;
    gw_assert_status(gw_hydro_get(h, N, &w, &a, &b), GW_ESIZE);
    gw_assert_status(gw_hydro_get(h, (size_t)-1, &w, &a, &b), GW_ESIZE);
    gw_assert_status(gw_hydro_get(NULL, 0, &w, &a, &b), GW_EINVAL);
    gw_assert_status(gw_hydro_get(h, 0, NULL, &a, &b), GW_EINVAL);
    gw_assert_status(gw_hydro_get(h, 0, &w, NULL, &b), GW_EINVAL);
    gw_assert_status(gw_hydro_get(h, 0, &w, &a, NULL), GW_EINVAL);
    assert_true(w == -1 && a == -1 && b == -1);
    gw_assert_status(gw_hydro_get_excitation(h, 0, NULL, &b), GW_EINVAL);
    gw_assert_status(gw_hydro_get_excitation(NULL, 0, &a, &b), GW_EINVAL);

    assert_int_equal(gw_hydro_size(NULL), 0);
    assert_int_equal(gw_hydro_ainf(NULL, &a), 0);
    assert_int_equal(gw_hydro_restoring(NULL, &a), 0);
    assert_int_equal(gw_hydro_has_excitation(NULL), 0);
    gw_hydro_free(NULL); /* no-op */
    gw_hydro_free(h);
}

static void allocation_failure_is_clean(void **state)
{
    (void)state;
    for (long k = 1; k <= 2; ++k) {
        gw_hydro *h = SENTINEL;
        gw_alloc_reset();
        gw_alloc_fail_nth(k);
        gw_assert_status(gw_hydro_create(N, W, A, B, &h), GW_ENOMEM);
        gw_alloc_fail_nth(0);
        assert_ptr_equal(h, SENTINEL);
        assert_int_equal(gw_free_count(), gw_alloc_count() - 1); /* nothing leaked */
    }
    gw_alloc_reset();
    gw_hydro *h = NULL;
    gw_assert_ok(gw_hydro_create(N, W, A, B, &h));
    gw_hydro_free(h);
    assert_int_equal(gw_alloc_count(), gw_free_count());
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(round_trip),
        cmocka_unit_test(the_caller_arrays_are_copied),
        cmocka_unit_test(invalid_create_leaves_out_untouched),
        cmocka_unit_test(nonfinite_values_are_rejected),
        cmocka_unit_test(omega_must_be_positive_and_strictly_increasing),
        cmocka_unit_test(setters_and_getters_validate),
        cmocka_unit_test(allocation_failure_is_clean),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
