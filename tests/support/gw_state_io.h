/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The saved-state buffer checks test_sim_io and test_body_io share
 * (header-only, static inline): the simulator's save and restore calls
 * behind one pair of callbacks, so that the same helpers serve gw_sim
 * (sim_io.h) and gw_body_sim (body_io.h). The assertions stay in the
 * tests: each helper returns what the test checks.
 */
#ifndef GW_STATE_IO_H
#define GW_STATE_IO_H

#include <stdlib.h>
#include <string.h>

#include "gw_test.h"

/** A simulator's state calls over its handle (gw_sim *, gw_body_sim *). */
typedef struct gwt_state_io {
    gw_status (*save)(const void *obj, void *buf, size_t bytes);
    gw_status (*restore)(void *obj, const void *buf, size_t bytes);
} gwt_state_io;

/** Defines `static const gwt_state_io name` over the save and restore calls
 *  of the handle type T, e.g. GWT_STATE_IO(io, gw_sim, gw_sim_save_state,
 *  gw_sim_restore_state). */
#define GWT_STATE_IO(name, T, save_fn, restore_fn)                                                \
    static gw_status name##_save(const void *s, void *buf, size_t n)                              \
    {                                                                                             \
        return save_fn((const T *)s, buf, n);                                                     \
    }                                                                                             \
    static gw_status name##_restore(void *s, const void *buf, size_t n)                           \
    {                                                                                             \
        return restore_fn((T *)s, buf, n);                                                        \
    }                                                                                             \
    static const gwt_state_io name = {name##_save, name##_restore}

/** restore(obj) from a copy (into bad) of the n-byte state buf with byte i
 *  xor mask. */
static inline gw_status gwt_state_flipped(const gwt_state_io *io, void *obj,
                                          const unsigned char *buf, unsigned char *bad, size_t n,
                                          size_t i, unsigned mask)
{
    memcpy(bad, buf, n);
    bad[i] ^= (unsigned char)mask;
    return io->restore(obj, bad, n);
}

/** n pseudo-random bytes (srand(seed), rand()) into bad. */
static inline void gwt_fill_random(unsigned char *bad, size_t n, unsigned seed)
{
    srand(seed);
    for (size_t i = 0; i < n; ++i) bad[i] = (unsigned char)(rand() & 0xff);
}

/** Fails unless obj's saved state equals the n bytes ref (a refused
 *  restore leaves its target untouched). */
static inline void gwt_state_unchanged(const gwt_state_io *io, const void *obj,
                                       const unsigned char *ref, size_t n)
{
    unsigned char *now = malloc(n);
    assert_non_null(now);
    gw_assert_ok(io->save(obj, now, n));
    assert_memory_equal(now, ref, n);
    free(now);
}

#endif /* GW_STATE_IO_H */
