/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Host-tier thread pool shared by the sweep and the site optimiser: run one
 * worker function on several POSIX threads (the calling thread is one of
 * them). The workers hand out their own work items; results never depend
 * on how many threads ran.
 */
#ifndef GW_SWEEP_POOL_H
#define GW_SWEEP_POOL_H

#include <stddef.h>

/* Online processors (1 when unknown). */
unsigned gwi_online_cpus(void);

/* Runs fn(arg) on min(threads ? threads : online processors, items) threads
   (at least 1; fewer when some cannot be created) and returns when every one
   has returned. */
void gwi_pool_run(unsigned threads, size_t items, void *(*fn)(void *), void *arg);

#endif /* GW_SWEEP_POOL_H */
