/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The FMU core shared by gyrowec's FMUs (gyrowec_gyro_wec.fmu,
 * gyrowec_body.fmu): every fmi2* entry point except the variable accessors
 * (fmi2Get/Set Real/Integer/Boolean/String, which each model implements
 * over its own variable table), on the operations a model supplies
 * (gwi_fmu_ops): life cycle, stepping, status queries, FMU state (saved and
 * restored in every FMI state, checksummed), logging through the FMI logger
 * (the message always as a "%s" argument), the resource location and its
 * files. Internal (gwi_), compiled into each FMU binary; only fmi2* is
 * exported (fmu.map).
 */
#ifndef GW_FMU_COMMON_H
#define GW_FMU_COMMON_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include <gyrowec/common.h>

#include "fmi2_api.h"

#if defined(__GNUC__)
#  define FMI2_EXPORT __attribute__((visibility("default")))
#  define GWI_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#  define FMI2_EXPORT
#  define GWI_PRINTF(a, b)
#endif

enum { GWI_ST_INSTANTIATED, GWI_ST_INIT, GWI_ST_STEP, GWI_ST_TERMINATED, GWI_ST_ERROR, GWI_ST_COUNT };

typedef struct gwi_fmu_core gwi_fmu_core;

/* What a model (one FMU binary) supplies to the core: its instance size,
 * its parameter block (plain data inside the instance: every parameter and
 * input value, no pointers), the simulator built from it and that
 * simulator's stepping and state bytes. The core (fmu_common.c) implements
 * every fmi2* entry point that is not a variable accessor from these. */
typedef struct gwi_fmu_ops {
    const char *model;      /* model identifier, e.g. "gyrowec_gyro_wec" */
    const char *guid;
    unsigned magic;         /* instance tag */
    size_t instance_size;   /* sizeof the model's instance struct (gwi_fmu_core first) */
    size_t params_offset;   /* offsetof the parameter block in the instance */
    size_t params_size;     /* sizeof the parameter block */
    /* start values into the parameter block (also once at instantiation) */
    void (*defaults)(gwi_fmu_core *m);
    /* the simulator from the parameter block into m->sim / m->sim_mem (logged on failure) */
    fmi2Status (*build)(gwi_fmu_core *m);
    /* the held inputs of the parameter block into the live simulator */
    fmi2Status (*push_inputs)(gwi_fmu_core *m);
    /* internal step dt [s] of the parameter block */
    double (*dt)(const gwi_fmu_core *m);
    /* simulator time [s] (0 without a simulator) */
    double (*sim_time)(const gwi_fmu_core *m);
    gw_status (*step)(gwi_fmu_core *m, size_t nsteps);
    gw_status (*state_size)(const gwi_fmu_core *m, size_t *bytes);
    gw_status (*save)(const gwi_fmu_core *m, void *buf, size_t bytes);
    gw_status (*restore)(gwi_fmu_core *m, const void *buf, size_t bytes);
    /* 1 when parameter block b differs from m's in a parameter (inputs are
     * not compared), its name and both values in what[cap] */
    int (*params_differ)(const gwi_fmu_core *m, const void *b, char *what, size_t cap);
    /* 1 when parameter block p holds a value m's setters would refuse, the reason in why[cap] */
    int (*params_invalid)(const gwi_fmu_core *m, const void *p, char *why, size_t cap);
    /* the GWI_FMU_STRING_MAX-byte buffer of String reference vr, NULL if unknown */
    char *(*string_slot)(gwi_fmu_core *m, fmi2ValueReference vr);
} gwi_fmu_ops;

/* bytes of a String parameter's buffer (terminating NUL included) */
#define GWI_FMU_STRING_MAX 256

/* The model-independent part of an FMU instance (first member of each FMU's struct). */
struct gwi_fmu_core {
    unsigned magic;
    const gwi_fmu_ops *ops;
    fmi2CallbackFunctions cb;
    char name[128];
    char resources[1024]; /* resources directory (decoded file path) or "" */
    int logging;
    int state;
    double start_time;
    void *sim;     /* gw_sim / gw_body_sim, or NULL (built at fmi2ExitInitializationMode) */
    void *sim_mem; /* its raw block from allocateMemory */
};

/* The model's operations (each FMU source defines it). */
extern const gwi_fmu_ops gwi_fmu_model;

/* Logs to the FMI logger (errors always, the rest when logging is on). */
void gwi_fmu_log(const gwi_fmu_core *m, fmi2Status st, const char *cat, const char *fmt, ...) GWI_PRINTF(4, 5);
#define GWI_FAIL(m, ...) (gwi_fmu_log((m), fmi2Error, "logError", __VA_ARGS__), fmi2Error)

/*
 * The runtime tier's reason for a refused call (gw_reason, common.h, issue
 * 20), as text for the logger: ": field: reason", with every occurrence of
 * the prefix `from` ("law.") replaced by `to` ("pto_", "unit[2].pto_") so
 * the library's field names become the FMU's variable names; "" when why
 * names no field. Returns buf.
 */
const char *gwi_fmu_why(char *buf, size_t n, const gw_reason *why, const char *from, const char *to);
#define GWI_FMU_SIM_WHY(call) ((void)(call))
#define GWI_FMU_BODY_WHY(call) ((void)(call))

/* "fn: not allowed in <state>" as fmi2Error */
fmi2Status gwi_fmu_wrong_state(const gwi_fmu_core *m, const char *fn);

/* The instance of c when it is one of this FMU's, else NULL. */
gwi_fmu_core *gwi_fmu_get(fmi2Component c);

/* parameters may change until the simulator is built (instantiated, initialisation mode) */
int gwi_fmu_params_writable(const gwi_fmu_core *m);

/* The parameter block of an instance. */
void *gwi_fmu_params(gwi_fmu_core *m);

/* Frees the simulator (parameter changes, reset, free). */
void gwi_fmu_free_sim(gwi_fmu_core *m);
/* A block of bytes aligned to align for the simulator (m->sim_mem); NULL (logged) when out of memory. */
void *gwi_fmu_alloc_sim(gwi_fmu_core *m, size_t bytes, size_t align);

/* Reads the next number of a CSV line into *v; 1 read, 0 line ends, -1 not a number. */
int gwi_fmu_next_number(char **pp, double *v);

/* Largest resource file the FMUs read (radiation CSV). */
#define GWI_FMU_FILE_MAX ((size_t)64 * 1024 * 1024)

/* Opens resources/<name> for reading when it is a regular file (a symlink is
 * followed) of at most GWI_FMU_FILE_MAX bytes: a device (/dev/zero), a FIFO,
 * a socket or a folder is refused without blocking. name must be a plain file
 * name (no '/', no ".."). NULL (logged, "what" first) on failure; *path
 * receives the full path. */
FILE *gwi_fmu_open_resource(gwi_fmu_core *m, const char *what, const char *name, char *path, size_t path_cap);

/* A numeric table in resources/<name> (the radiation CSVs): '#' comments
 * and blank lines ignored; a line with the order n (an integer
 * order_min..order_max), then nrows(n) rows of cols(row, n) finite values
 * each (commas, blanks or tabs between). begin(ctx, n) is called once the
 * order is read (0: out of memory, logged by the core), put(ctx, row, k, v)
 * for every value. On failure (logged with the file and line) the model
 * releases what begin made. */
typedef struct gwi_fmu_table {
    const char *what;      /* variable name for messages, e.g. "radiation_file" */
    const char *layout;    /* the rows for messages, e.g. "n rows of A, B, C" */
    size_t order_min, order_max;
    size_t (*nrows)(size_t n);
    size_t (*cols)(size_t row, size_t n);
    int (*begin)(void *ctx, size_t n);
    void (*put)(void *ctx, size_t row, size_t k, double v);
    void *ctx;
} gwi_fmu_table;
fmi2Status gwi_fmu_read_table(gwi_fmu_core *m, const char *name, const gwi_fmu_table *t);

/* FMU state: one block that is its own serialised form (native byte order):
 *   0 u32 magic "FMUS", 4 u32 version (2), 8 u64 total bytes, 16 f64 start
 *   time, 24 u32 FMI state (GWI_ST_*), 28 u32 1 when simulator bytes follow,
 *   32 u64 parameter block bytes P, 40 u64 checksum (FNV-1a of every other
 *   byte), 48 the parameter block (P bytes: parameters and held inputs),
 *   48 + P the simulator's saved state (gw_sim_save_state /
 *   gw_body_sim_save_state, with its own header and checksum), if any. */
#define GWI_STATE_MAGIC 0x53554d46u
#define GWI_STATE_VERSION 2u
#define GWI_STATE_HEADER 48
typedef struct gwi_fmu_state {
    unsigned magic;
    size_t size;           /* bytes used in data */
    size_t capacity;
    unsigned char data[];
} gwi_fmu_state;

#endif /* GW_FMU_COMMON_H */
