/*
 * Private helpers shared by every module: real-type literals and libm
 * wrappers for the runtime tier (double or, under GW_USE_FLOAT, float, with
 * no implicit promotion), finiteness checks and struct_size validation.
 * This is the one place where libm enters the runtime tier.
 */
#ifndef GW_INTERNAL_H
#define GW_INTERNAL_H

#include <math.h>
#include <stddef.h>
#include <gyrowec/common.h>

#ifdef GW_USE_FLOAT
#  define GW_R(x) (x##f)
#  define gw_sqrt sqrtf
#  define gw_sin sinf
#  define gw_cos cosf
#  define gw_fabs fabsf
#  define gw_exp expf
#  define gw_atan2 atan2f
#  define gw_hypot hypotf
#  define gw_fmax fmaxf
#  define gw_fmin fminf
#  define GW_REAL_MAX 3.402823466e+38f
#else
#  define GW_R(x) (x)
#  define gw_sqrt sqrt
#  define gw_sin sin
#  define gw_cos cos
#  define gw_fabs fabs
#  define gw_exp exp
#  define gw_atan2 atan2
#  define gw_hypot hypot
#  define gw_fmax fmax
#  define gw_fmin fmin
#  define GW_REAL_MAX 1.7976931348623157e+308
#endif

/*
 * The runtime tier's only heap entry points, used by the create and free
 * conveniences (malloc + init_static). Firmware builds define GW_NO_HEAP:
 * then no allocator is referenced at all and *_create returns GW_EUNSUP;
 * objects are placed in caller memory with *_init_static.
 */
#ifdef GW_NO_HEAP
#  define GW_HAVE_HEAP 0
#  define gwi_malloc(n) ((void)(n), (void *)0)
#  define gwi_free(p) ((void)(p))
#else
#  include <stdlib.h>
#  define GW_HAVE_HEAP 1
#  define gwi_malloc(n) malloc(n)
#  define gwi_free(p) free(p)
#endif

/** 1 if x is finite (not NaN, not +-Inf). */
#define GW_FINITE(x) (isfinite(x))

/** Checks a params struct pointer and its struct_size field. */
#define GW_CHECK_PARAMS(p, type) ((p) != NULL && (p)->struct_size == sizeof(type))

#endif /* GW_INTERNAL_H */
