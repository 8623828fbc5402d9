/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The host tier's work queue (lib/sweep/pool.h, issue 27), which the sweep
 * and the site design share: every item runs exactly once for any thread
 * count, the done callback sees every item with a running count 1..n, and
 * the returned status is that of the lowest failing item whatever the
 * thread count or the order in which threads finish. Truth: the items
 * themselves (a known function of k) and counting.
 */
#include "gw_test.h"

#include <stdint.h>
#include <string.h>

#include "sweep/pool.h"

#define N 257

typedef struct job {
    unsigned runs[N];   /* per item: written by its own item only */
    double out[N];
    unsigned seen[N];   /* per item: written under the queue's lock */
    size_t last_ndone, calls;
    size_t fail_a, fail_b; /* items that fail (SIZE_MAX: none) */
} job;

static gw_status item(void *arg, size_t k)
{
    job *j = arg;
    j->runs[k]++;
    double x = 0.0;
    for (size_t i = 0; i < 200 * (k % 7 + 1); ++i) x += 1.0 / (double)(i + k + 1); /* uneven work */
    j->out[k] = x;
    if (k == j->fail_a) return GW_ENOCONV;
    if (k == j->fail_b) return GW_ENOMEM;
    return GW_OK;
}

static void done(void *arg, size_t k, gw_status st, size_t ndone)
{
    job *j = arg;
    j->seen[k]++;
    j->calls++;
    assert_int_equal(ndone, j->calls); /* a running count under the lock */
    j->last_ndone = ndone;
    assert_int_equal(st, k == j->fail_a ? GW_ENOCONV : k == j->fail_b ? GW_ENOMEM : GW_OK);
}

static void run(unsigned threads, size_t fa, size_t fb, gw_status want, const double *ref)
{
    static job j;
    memset(&j, 0, sizeof j);
    j.fail_a = fa, j.fail_b = fb;
    gw_assert_status(gwi_pool_for(threads, N, item, done, &j), want);
    assert_int_equal(j.last_ndone, N);
    for (size_t k = 0; k < N; ++k) {
        assert_int_equal(j.runs[k], 1); /* every item once, even after a failure */
        assert_int_equal(j.seen[k], 1);
        if (ref) assert_true(j.out[k] == ref[k]); /* bit for bit whatever the threads */
    }
}

static void every_item_once(void **state)
{
    (void)state;
    static job r;
    memset(&r, 0, sizeof r);
    r.fail_a = r.fail_b = SIZE_MAX;
    gw_assert_ok(gwi_pool_for(1, N, item, NULL, &r)); /* done may be NULL */
    for (unsigned t = 1; t <= 5; ++t) run(t, SIZE_MAX, SIZE_MAX, GW_OK, r.out);
    run(0, SIZE_MAX, SIZE_MAX, GW_OK, r.out); /* 0: the online processors */
}

static void lowest_failure_wins(void **state)
{
    (void)state;
    for (unsigned t = 1; t <= 4; ++t) {
        run(t, 200, 13, GW_ENOMEM, NULL);  /* item 13 fails before item 200 in index order */
        run(t, 13, 200, GW_ENOCONV, NULL);
        run(t, N - 1, SIZE_MAX, GW_ENOCONV, NULL);
    }
}

static void empty_and_shards(void **state)
{
    (void)state;
    gw_assert_ok(gwi_pool_for(3, 0, item, done, NULL)); /* nothing runs, arg never read */
    assert_int_equal(gwi_shard_items(10, 0, 1), 10);
    assert_int_equal(gwi_shard_items(10, 0, 3), 4); /* 0 3 6 9 */
    assert_int_equal(gwi_shard_items(10, 1, 3), 3); /* 1 4 7 */
    assert_int_equal(gwi_shard_items(10, 2, 3), 3); /* 2 5 8 */
    assert_int_equal(gwi_shard_items(2, 5, 8), 0);
    assert_int_equal(gwi_shard_items(0, 0, 2), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_item_once),
        cmocka_unit_test(lowest_failure_wins),
        cmocka_unit_test(empty_and_shards),
    };
    return gw_run_tests(tests);
}
