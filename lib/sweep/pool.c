/* SPDX-License-Identifier: BSD-3-Clause */
/* Thread pool of the host tier (pool.h). */
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>

#include "common/gw_internal.h"
#include "sweep/pool.h"

unsigned gwi_online_cpus(void)
{
#ifdef _SC_NPROCESSORS_ONLN
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    if (n >= 1 && n <= 4096) return (unsigned)n;
#endif
    return 1;
}

void gwi_pool_run(unsigned threads, size_t items, void *(*fn)(void *), void *arg)
{
    size_t n = threads ? threads : gwi_online_cpus(), started = 0, i;
    pthread_t *tid = NULL;
    if (n > items) n = items;
    if (n < 1) n = 1;
    if (n > 1) {
        tid = malloc((n - 1) * sizeof *tid);
        if (tid)
            for (i = 0; i + 1 < n; ++i) {
                if (pthread_create(&tid[i], NULL, fn, arg) != 0) break;
                started++;
            }
    }
    (void)fn(arg); /* the calling thread works too */
    for (i = 0; i < started; ++i) pthread_join(tid[i], NULL);
    free(tid);
}

typedef struct pool_queue {
    gwi_pool_item_fn item;
    gwi_pool_done_fn done;
    void *arg;
    size_t n, next, ndone, fail_k;
    gw_status fail;
    int locked;
    pthread_mutex_t mu;
} pool_queue;

/* item k finished with st: the count, the lowest failure, the caller's done */
static void queue_finish(pool_queue *q, size_t k, gw_status st)
{
    q->ndone++;
    if (st != GW_OK && k < q->fail_k) q->fail_k = k, q->fail = st;
    if (q->done) q->done(q->arg, k, st, q->ndone);
}

static void *queue_worker(void *arg)
{
    pool_queue *q = arg;
    for (;;) {
        size_t k;
        if (q->locked) pthread_mutex_lock(&q->mu);
        k = q->next < q->n ? q->next++ : q->n;
        if (q->locked) pthread_mutex_unlock(&q->mu);
        if (k >= q->n) break;
        const gw_status st = q->item(q->arg, k);
        if (q->locked) pthread_mutex_lock(&q->mu);
        queue_finish(q, k, st);
        if (q->locked) pthread_mutex_unlock(&q->mu);
    }
    return NULL;
}

gw_status gwi_pool_for(unsigned threads, size_t n, gwi_pool_item_fn item, gwi_pool_done_fn done, void *arg)
{
    pool_queue q = {item, done, arg, n, 0, 0, SIZE_MAX, GW_OK, 1, PTHREAD_MUTEX_INITIALIZER};
    if (n == 0) return GW_OK;
    if (pthread_mutex_init(&q.mu, NULL) != 0) {
        q.locked = 0; /* no lock: the calling thread alone */
        (void)queue_worker(&q);
        return q.fail;
    }
    gwi_pool_run(threads, n, queue_worker, &q);
    pthread_mutex_destroy(&q.mu);
    return q.fail;
}
