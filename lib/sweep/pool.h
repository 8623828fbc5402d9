/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Host-tier helpers shared by the sweep and the site optimiser: the peak
 * estimator of the statistics, and a thread pool that runs one worker
 * function on several POSIX threads (the calling thread is one of them; the
 * workers hand out their own work items, so results never depend on how
 * many threads ran).
 */
#ifndef GW_SWEEP_POOL_H
#define GW_SWEEP_POOL_H

#include <math.h>
#include <stddef.h>

#include <gyrowec/common.h>

/* Running maximum of samples, refined by the vertex of the parabola through
 * the three samples around each discrete local maximum (the sweep's and the
 * site optimiser's peak statistics). Zero-initialise, then push every sample. */
typedef struct gwi_peak {
    double a, b, best;
    size_t n;
} gwi_peak;

static inline void gwi_peak_push(gwi_peak *t, double y)
{
    if (t->n == 0 || y > t->best) t->best = y;
    if (t->n >= 2 && t->b >= t->a && t->b >= y) {
        double den = 2.0 * t->b - t->a - y;
        if (den > 0.0) {
            double v = t->b + (y - t->a) * (y - t->a) / (8.0 * den);
            if (v > t->best) t->best = v;
        }
    }
    t->a = t->b;
    t->b = y;
    t->n++;
}

/* Steps of a statistics run: ntot for the duration, nwin (1..ntot) for the
 * window at its end, the window made whole periods of wd when wd > 0 and it
 * holds one (the sweep's rule, docs/physics.md section 8). */
static inline void gwi_run_steps(double duration, double window, double dt, double wd, size_t *ntot,
                                 size_t *nwin)
{
    double win = window;
    *ntot = (size_t)llround(duration / dt);
    if (wd > 0.0) {
        const double per = 6.28318530717958647692 / wd, np = floor(win / per + 1e-9);
        if (np >= 1.0) win = np * per;
    }
    *nwin = (size_t)llround(win / dt);
    if (*nwin < 1) *nwin = 1;
    if (*nwin > *ntot) *nwin = *ntot;
}

/* Online processors (1 when unknown). */
unsigned gwi_online_cpus(void);

/* Runs fn(arg) on min(threads ? threads : online processors, items) threads
   (at least 1; fewer when some cannot be created) and returns when every one
   has returned. */
void gwi_pool_run(unsigned threads, size_t items, void *(*fn)(void *), void *arg);

/* The host tier's one work queue, over gwi_pool_run (the sweep's points, the
   design's sea states): item(arg, k) runs once for every k in [0, n), on the
   pool's threads, items handed out in order as threads come free; it may
   write only what belongs to item k. After each item, done(arg, k, st,
   ndone) runs under the queue's lock (NULL: none; progress callbacks and
   shared bookkeeping go there), ndone counting the finished items. Every
   item runs even after a failure. Returns the status of the lowest k whose
   item failed, GW_OK when none did: the same for any thread count. When the
   lock cannot be made, the items run in order on the calling thread. */
typedef gw_status (*gwi_pool_item_fn)(void *arg, size_t k);
typedef void (*gwi_pool_done_fn)(void *arg, size_t k, gw_status st, size_t ndone);
gw_status gwi_pool_for(unsigned threads, size_t n, gwi_pool_item_fn item, gwi_pool_done_fn done, void *arg);

/* The items of shard (index, count) among n: k -> index + k * count for k < gwi_shard_items(...) */
static inline size_t gwi_shard_items(size_t n, size_t index, size_t count)
{
    return n > index ? (n - index + count - 1) / count : 0;
}

#endif /* GW_SWEEP_POOL_H */
