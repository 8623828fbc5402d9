/* SPDX-License-Identifier: BSD-3-Clause */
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
#  define GWI_R(x) (x##f)
#  define gwi_sqrt sqrtf
#  define gwi_sin sinf
#  define gwi_cos cosf
#  define gwi_fabs fabsf
#  define gwi_exp expf
#  define gwi_atan2 atan2f
#  define gwi_hypot hypotf
#  define gwi_fmax fmaxf
#  define gwi_fmin fminf
#  define GWI_REAL_MAX 3.402823466e+38f
#else
#  define GWI_R(x) (x)
#  define gwi_sqrt sqrt
#  define gwi_sin sin
#  define gwi_cos cos
#  define gwi_fabs fabs
#  define gwi_exp exp
#  define gwi_atan2 atan2
#  define gwi_hypot hypot
#  define gwi_fmax fmax
#  define gwi_fmin fmin
#  define GWI_REAL_MAX 1.7976931348623157e+308
#endif

/* A static function with one call site, inlined in every build: gcc -Os
 * may keep such a function out of line (or a specialised copy of it),
 * which costs flash for nothing (docs/embedding.md, satflash). */
#if defined(__GNUC__)
#  define GWI_INLINE_ONE static inline __attribute__((always_inline))
#else
#  define GWI_INLINE_ONE static inline
#endif
/* A static function with a large stack frame that its caller reaches on
 * one branch only: kept out of line, so that the caller's frame does not
 * reserve that stack on its other paths (docs/embedding.md "Stack"). */
#if defined(__GNUC__)
#  define GWI_NOINLINE static __attribute__((noinline))
#else
#  define GWI_NOINLINE static
#endif

/*
 * The runtime tier's only heap entry points, used by the create and free
 * conveniences (malloc + init_static). Firmware builds define GW_NO_HEAP:
 * then no allocator is referenced at all and *_create returns GW_EUNSUP;
 * objects are placed in caller memory with *_init_static.
 */
#ifdef GW_NO_HEAP
#  define GWI_HAVE_HEAP 0
#  define gwi_malloc(n) ((void)(n), (void *)0)
#  define gwi_free(p) ((void)(p))
#else
#  include <stdlib.h>
#  define GWI_HAVE_HEAP 1
#  define gwi_malloc(n) malloc(n)
#  define gwi_free(p) free(p)
#endif

/*
 * The library's one copy of pi (double; the runtime tier scales it with
 * GWI_R) and of the default fluid, used when neither the caller nor a BEM
 * file states one: sea water rho = 1025 kg/m^3, g = 9.81 m/s^2.
 */
#define GWI_M_PI 3.14159265358979323846
#define GWI_RHO_DEFAULT 1025.0
#define GWI_G_DEFAULT 9.81

/** 1 if x is finite (not NaN, not +-Inf). */
#define GWI_FINITE(x) (isfinite(x))

/*
 * struct_size rules (lib/common/struct_io.c; docs/user-guide.md "Versioning").
 *
 * gwi_struct_in: src is a caller's input struct (struct_size first). dst
 * (dst_size bytes, the current layout) must already hold the defaults. If
 * src->struct_size is dst_size, src is copied whole; if it is old_size (the
 * v0.1.0 layout's sizeof; old_end = the end of its last field), only the
 * old fields are copied and the newer ones keep their defaults; any other
 * size (0 = unset, smaller, larger, unknown) is GW_EINVAL. dst->struct_size
 * stays dst_size. For a struct unchanged since v0.1.0 pass
 * old_size = old_end = dst_size.
 *
 * gwi_struct_out: dst is a caller's output struct whose struct_size the
 * caller set; copies the bytes of src (src_size, the current layout) after
 * the struct_size field, up to min(dst->struct_size, src_size). The
 * caller's struct_size is kept. GW_EINVAL (nothing written) when dst is
 * NULL or its struct_size is smaller than the struct_size field itself.
 * gwi_struct_out_check: the same test alone, for an early refusal.
 */
gw_status gwi_struct_in(void *dst, size_t dst_size, const void *src, size_t old_size, size_t old_end);
gw_status gwi_struct_out(void *dst, const void *src, size_t src_size);
gw_status gwi_struct_out_check(const void *dst);

/* Copies of the caller's runtime parameter sets (any accepted struct_size)
 * over the defaults, validated like gw_*_params_check; *dst is a local of
 * the current layout. GW_EINVAL for src NULL. */
struct gw_hull_params;
struct gw_gyro_params;
struct gw_pto_params;
struct gw_sim_params;
gw_status gwi_hull_params_in(struct gw_hull_params *dst, const struct gw_hull_params *src);
gw_status gwi_gyro_params_in(struct gw_gyro_params *dst, const struct gw_gyro_params *src);
gw_status gwi_pto_params_in(struct gw_pto_params *dst, const struct gw_pto_params *src);
gw_status gwi_sim_params_in(struct gw_sim_params *dst, const struct gw_sim_params *src);

/** Layout arguments of gwi_struct_in for a struct unchanged since v0.1.0. */
#define GWI_LAYOUT_SAME(type) sizeof(type), sizeof(type)
/** Layout arguments for a struct whose v0.1.0 layout is the private mirror
 *  type v010 (same leading fields) ending with field last. */
#define GWI_LAYOUT_V010(v010, last) \
    sizeof(v010), (offsetof(v010, last) + sizeof(((v010 *)0)->last))

/*
 * Table-driven finiteness checks (lib/common/real_fields.c): one loop
 * instead of a compare-and-branch per field in every module (flash, issue
 * 26). A module lists the gw_real fields of a parameter struct in its check
 * order,
 *
 *     #define CTL_REALS(X, A) X(A, stiffness, 0) X(A, torque_max, 1) ...
 *     GWI_REAL_FIELDS(ctl_reals, gw_control_params, "p.", CTL_REALS)
 *
 * (third argument 1: +-INFINITY accepted, only NaN refused), and checks
 * them with gwi_check_reals(p, &ctl_reals, why): GW_OK, or GW_ENONFINITE
 * for the first refused field, named in why ("p.torque_max", "must not be
 * NaN" / "must be finite"; the tables carry no names under GW_NO_REASONS).
 * Byte offsets below 256; bit 0 of an offset (gw_real fields are at least
 * 4-aligned) holds the INFINITY flag.
 */
typedef struct gwi_real_fields {
    const unsigned char *off; /* byte offset | inf_ok, in check order */
    size_t n;
#ifndef GW_NO_REASONS
    const char *const *name; /* field names for gw_reason */
#endif
} gwi_real_fields;
gw_status gwi_check_reals(const void *base, const gwi_real_fields *t, gw_reason *why);
#define GWI_REAL_OFF_(T, f, inf) (unsigned char)(offsetof(T, f) | (inf)),
#define GWI_REAL_NAME_(P, f, inf) P #f,
#ifndef GW_NO_REASONS
#  define GWI_REAL_FIELD_NAME(t, i) ((t)->name[i])
#  define GWI_REAL_FIELDS(tab, T, P, LIST)                                   \
      static const unsigned char tab##_off[] = {LIST(GWI_REAL_OFF_, T)};   \
      static const char *const tab##_name[] = {LIST(GWI_REAL_NAME_, P)};   \
      static const gwi_real_fields tab = {tab##_off, sizeof tab##_off, tab##_name}
#else
#  define GWI_REAL_FIELD_NAME(t, i) ""
#  define GWI_REAL_FIELDS(tab, T, P, LIST)                                   \
      static const unsigned char tab##_off[] = {LIST(GWI_REAL_OFF_, T)};   \
      static const gwi_real_fields tab = {tab##_off, sizeof tab##_off}
#endif

/*
 * Table-driven range checks of single gw_real fields (real_fields.c), for
 * fields already known to be finite (or +-INFINITY where accepted), never
 * NaN: each entry is the field's byte offset, its lower and its upper
 * bound as GWI_B_* (| GWI_B_X: the bound itself is refused), and the
 * reason. A module lists them in its check order,
 *
 *     #define LOSS_RANGES(X, A) X(A, bearing_viscous, GWI_B_0, GWI_B_INF, "must be >= 0") ...
 *     GWI_REAL_RANGES(loss_ranges, gw_sim_loss_params, "loss.", LOSS_RANGES);
 *
 * and checks the entries [i0, i1) with gwi_check_ranges(p, &loss_ranges,
 * i0, i1, why): GW_OK, or GW_EINVAL for the first field out of range,
 * named in why (a list interleaved with checks of other kinds runs the
 * table in pieces, so the order stays). Used where a set has several
 * range checks and firmware rarely links it (controller, PTO law, losses):
 * a set with one or two (gyro, hull, sim) keeps its compare-and-branch.
 */
enum { GWI_B_0 = 0, GWI_B_1, GWI_B_2, GWI_B_09, GWI_B_INF, GWI_B_X = 8 };
typedef struct gwi_real_ranges {
    const unsigned char (*r)[3]; /* byte offset, lower bound, upper bound */
#ifndef GW_NO_REASONS
    const char *const *field, *const *reason;
#endif
} gwi_real_ranges;
gw_status gwi_check_ranges(const void *base, const gwi_real_ranges *t, size_t i0, size_t i1,
                           gw_reason *why);
#define GWI_RANGE_(T, f, lo, hi, r) \
    {(unsigned char)offsetof(T, f), (unsigned char)(lo), (unsigned char)(hi)},
#define GWI_RANGE_FIELD_(P, f, lo, hi, r) P #f,
#define GWI_RANGE_REASON_(P, f, lo, hi, r) r,
#ifndef GW_NO_REASONS
#  define GWI_REAL_RANGES(tab, T, P, LIST)                                                 \
      static const unsigned char tab##_r[][3] = {LIST(GWI_RANGE_, T)};                   \
      static const char *const tab##_field[] = {LIST(GWI_RANGE_FIELD_, P)};              \
      static const char *const tab##_reason[] = {LIST(GWI_RANGE_REASON_, P)};            \
      static const gwi_real_ranges tab = {tab##_r, tab##_field, tab##_reason}
#else
#  define GWI_REAL_RANGES(tab, T, P, LIST)                                                 \
      static const unsigned char tab##_r[][3] = {LIST(GWI_RANGE_, T)};                   \
      static const gwi_real_ranges tab = {tab##_r}
#endif

#endif /* GW_INTERNAL_H */
