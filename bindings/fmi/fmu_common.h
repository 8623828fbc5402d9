/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Glue shared by gyrowec's FMUs (gyrowec_gyro_wec.fmu, gyrowec_body.fmu):
 * logging through the FMI logger (the message always as a "%s" argument),
 * the resource location, CSV numbers, the instantiation checks and the FMU
 * state block (get/free/serialise/deserialise). Internal (gwi_), linked into
 * each FMU binary; nothing here is exported (fmu.map).
 */
#ifndef GW_FMU_COMMON_H
#define GW_FMU_COMMON_H

#include <stddef.h>
#include <stdint.h>

#include "fmi2_api.h"

#if defined(__GNUC__)
#  define FMI2_EXPORT __attribute__((visibility("default")))
#  define GWI_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#  define FMI2_EXPORT
#  define GWI_PRINTF(a, b)
#endif

enum { GWI_ST_INSTANTIATED, GWI_ST_INIT, GWI_ST_STEP, GWI_ST_TERMINATED, GWI_ST_ERROR };

/* The model-independent part of an FMU instance (first member of each FMU's struct). */
typedef struct gwi_fmu_core {
    unsigned magic;
    fmi2CallbackFunctions cb;
    char name[128];
    char resources[1024]; /* resources directory (decoded file path) or "" */
    int logging;
    int state;
    double start_time;
} gwi_fmu_core;

/* Logs to the FMI logger (errors always, the rest when logging is on). */
void gwi_fmu_log(const gwi_fmu_core *m, fmi2Status st, const char *cat, const char *fmt, ...) GWI_PRINTF(4, 5);
#define GWI_FAIL(m, ...) (gwi_fmu_log((m), fmi2Error, "logError", __VA_ARGS__), fmi2Error)

/* "fn: not allowed in <state>" as fmi2Error */
fmi2Status gwi_fmu_wrong_state(const gwi_fmu_core *m, const char *fn);

/* Reads the next number of a CSV line into *v; 1 read, 0 line ends, -1 not a number. */
int gwi_fmu_next_number(char **pp, double *v);

/* The checks of fmi2Instantiate and the filled core (magic set, state
 * instantiated); 0 (logged) when the arguments are invalid. */
int gwi_fmu_instantiate_core(gwi_fmu_core *core, unsigned magic, const char *guid, fmi2String instanceName,
                             fmi2Type fmuType, fmi2String fmuGUID, fmi2String fmuResourceLocation,
                             const fmi2CallbackFunctions *functions, fmi2Boolean loggingOn);

fmi2Status gwi_fmu_set_debug_logging(gwi_fmu_core *m, fmi2Boolean loggingOn, size_t nCategories,
                                     const fmi2String categories[]);
fmi2Status gwi_fmu_setup_experiment(gwi_fmu_core *m, fmi2Real startTime, fmi2Boolean stopTimeDefined,
                                    fmi2Real stopTime);
/* step count of a communication step (integer multiple of dt), or fmi2Error */
fmi2Status gwi_fmu_step_count(const gwi_fmu_core *m, double now, double dt, fmi2Real point, fmi2Real h,
                              size_t *n);

/* FMU state: one block, the serialised form itself: GWI_STATE_HEADER bytes
 * (u32 magic, u32 version 1, u64 total bytes, f64 start time, 3 f64 model
 * words) and then the simulator's saved state. */
#define GWI_STATE_MAGIC 0x53554d46u
#define GWI_STATE_HEADER 48
typedef struct gwi_fmu_state {
    unsigned magic;
    size_t size;           /* bytes used in data */
    size_t capacity;
    unsigned char data[];
} gwi_fmu_state;

/* A state block of total bytes: *FMUstate reused when it fits, else a new one; NULL (logged) on failure. */
gwi_fmu_state *gwi_fmu_state_get(gwi_fmu_core *m, fmi2FMUstate *FMUstate, size_t total, const char *fn);
/* Releases a block that gwi_fmu_state_get made for a failed save (not the caller's). */
void gwi_fmu_state_drop(gwi_fmu_core *m, fmi2FMUstate *FMUstate, gwi_fmu_state *s);
/* Writes the header: start time and three model words. */
void gwi_fmu_state_header(gwi_fmu_state *s, size_t total, double t0, const double words[3]);
/* Checks a block for fmi2SetFMUstate (size, start time), reads the model words. */
fmi2Status gwi_fmu_state_check(gwi_fmu_core *m, fmi2FMUstate FMUstate, size_t total, double words[3],
                               const char *model);
fmi2Status gwi_fmu_free_state(gwi_fmu_core *m, fmi2FMUstate *FMUstate, const char *model);
fmi2Status gwi_fmu_serialized_size(gwi_fmu_core *m, fmi2FMUstate FMUstate, size_t *size);
fmi2Status gwi_fmu_serialize(gwi_fmu_core *m, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size);
fmi2Status gwi_fmu_deserialize(gwi_fmu_core *m, const fmi2Byte serializedState[], size_t size,
                               fmi2FMUstate *FMUstate, const char *model);

#endif /* GW_FMU_COMMON_H */
