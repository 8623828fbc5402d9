/* SPDX-License-Identifier: BSD-3-Clause */
/* Thread pool of the host tier (pool.h). */
#include <pthread.h>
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
