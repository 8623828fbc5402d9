/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file common.h
 * @brief Status codes, the log callback, the real type and version queries
 *        shared by every gyrowec module.
 *
 * Every gyrowec function that can fail returns a ::gw_status. Codes are
 * defined once in the X-macro table GW_STATUS_TABLE (code, name, message);
 * the enum and gw_strerror() are both generated from it, so they cannot
 * disagree. Codes are never renumbered; new ones are appended.
 */
#ifndef GYROWEC_COMMON_H
#define GYROWEC_COMMON_H

#include <stddef.h>
#include "version.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- export macro --------------------------------------------------- */
/*
 * GW_NO_API_ATTRIBUTES: define it before including any gyrowec header to
 * make GW_API expand to nothing, for binding generators that parse the
 * declarations but not compiler attributes (cffi's cdef, ctypesgen, SWIG
 * without GCC extensions), e.g. `gcc -E -P -DGW_NO_API_ATTRIBUTES gyrowec.h`.
 * Never define it when compiling or linking against the shared library on
 * Windows (the dllimport is then lost). See docs/embedding.md.
 */
#if defined(GW_NO_API_ATTRIBUTES) || defined(GW_STATIC_DEFINE) || defined(GW_BUILDING_STATIC)
#  define GW_API
#elif defined(_WIN32)
#  ifdef GW_BUILDING_LIBRARY
#    define GW_API __declspec(dllexport)
#  else
#    define GW_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__) && __GNUC__ >= 4
#  define GW_API __attribute__((visibility("default")))
#else
#  define GW_API
#endif

/**
 * Opt-in check that statuses are used: define GW_WARN_UNUSED before including
 * gyrowec headers to mark creating calls warn_unused_result (libsodium
 * practice). Off by default because GCC warns even on an explicit (void) cast.
 */
#if defined(__GNUC__) && defined(GW_WARN_UNUSED)
#  define GW_NODISCARD __attribute__((warn_unused_result))
#else
#  define GW_NODISCARD
#endif

/* ---- real type of the runtime tier ---------------------------------- */
#ifdef GW_USE_FLOAT
typedef float gw_real;     /**< runtime-tier real: float build (libgyrowec_f) */
#else
typedef double gw_real;    /**< runtime-tier real: double (default) */
#endif

/* ---- status codes ---------------------------------------------------- */
/**
 * X-macro table: X(code, value, message). Append only; never renumber.
 */
#define GW_STATUS_TABLE(X)                                                        \
    X(GW_OK, 0, "success")                                                        \
    X(GW_EINVAL, -1, "invalid argument (NULL pointer or value out of range)")     \
    X(GW_ENONFINITE, -2, "non-finite value (NaN or infinity)")                    \
    X(GW_ESIZE, -3, "size or index out of range")                                 \
    X(GW_ENOMEM, -4, "out of memory or caller buffer too small")                  \
    X(GW_ESTATE, -5, "object is not in a state that allows this call")            \
    X(GW_ESING, -6, "singular or ill-conditioned problem")                        \
    X(GW_ENOCONV, -7, "iteration did not converge or accuracy target not met")    \
    X(GW_EUNSTABLE, -8, "unstable model")                                         \
    X(GW_EIO, -9, "input/output error")                                           \
    X(GW_EPARSE, -10, "malformed input file")                                     \
    X(GW_EUNSUP, -11, "unsupported format or feature in this build")             \
    X(GW_ENOFEASIBLE, -12, "no feasible design: nothing within the bounds meets the constraints")

/** Status returned by every gyrowec call that can fail; GW_OK = 0, errors < 0. */
typedef enum gw_status {
#define GW_STATUS_ENUM_(code, value, msg) code = value,
    GW_STATUS_TABLE(GW_STATUS_ENUM_)
#undef GW_STATUS_ENUM_
} gw_status;

/**
 * @brief Human-readable message for a status.
 * @param s any value, including ones not in the table.
 * @return a static string, never NULL ("unknown status" for unknown codes).
 * @note Cannot fail; thread-safe.
 */
GW_API const char *gw_strerror(gw_status s);

/**
 * @brief Symbolic name of a status ("GW_EINVAL").
 * @return a static string, never NULL ("GW_UNKNOWN" for unknown codes).
 * @note Cannot fail; thread-safe.
 */
GW_API const char *gw_status_name(gw_status s);

/**
 * @brief Log callback: detail on errors and warnings from host-tier calls.
 * @param user    the pointer given beside the callback in the params struct.
 * @param s       status the message is about (GW_OK for information/warnings).
 * @param message NUL-terminated text, valid only during the call.
 * @note Called synchronously from the thread that made the gyrowec call.
 */
typedef void (*gw_log_fn)(void *user, gw_status s, const char *message);

/**
 * @brief Why a runtime-tier check refused its input (v0.3).
 *
 * The runtime tier (cummins, gyro, pto, sim, body, control, wave) has no
 * log channel: it runs on firmware without stdio. Its checks report the
 * first offending field through this pair instead, filled by the
 * `..._check_reason` functions (gw_pto_params_check_reason,
 * gw_sim_check_reason, ...), which return the same status as the check or
 * create call they mirror.
 *
 * field:  the offending field as a C expression relative to the arguments,
 *         e.g. "pto.damping", "hull.radiation.A[2]", "units[1].mount";
 * reason: what is wrong with it, e.g. "must be finite and >= 0".
 * Both point to static strings (never freed, valid for the life of the
 * library). On GW_OK both are "". A library built with GW_NO_REASONS
 * (firmware, to save flash) sets both to "" on failure too.
 * Fixed layout: this struct will not grow (it has no struct_size).
 */
typedef struct gw_reason {
    const char *field;
    const char *reason;
} gw_reason;

/**
 * @brief Version of the loaded library as GW_VERSION_NUMBER (major*10000+minor*100+patch).
 * @note Cannot fail. Compare with GW_VERSION_NUMBER to detect header/library skew.
 */
GW_API unsigned gw_version_number(void);

/** @brief Version of the loaded library as "MAJOR.MINOR.PATCH"; static, never NULL. */
GW_API const char *gw_version_string(void);

/**
 * @brief Size in bytes of gw_real in the loaded library (8 for double, 4 for
 *        the float build). Lets a program check it links the build it expects.
 */
GW_API size_t gw_real_size(void);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_COMMON_H */
