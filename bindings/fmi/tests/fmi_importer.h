/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The minimal FMI 2.0 co-simulation importer shared by the FMU tests
 * (test_fmi_import.c: gyrowec_gyro_wec.fmu, test_fmi_body_import.c:
 * gyrowec_body.fmu): dlopen of an unpacked FMU's binary (directory from
 * GW_FMU_DIR), the function table A, a logger that records the messages and
 * counts calls that do not pass the message as a "%s" argument, and the
 * EXPECT_ERROR check. Include once, after gw_test.h.
 */
#ifndef GW_FMI_IMPORTER_H
#define GW_FMI_IMPORTER_H

#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2_api.h"

typedef struct api {
    void *dl;
    fmi2GetVersionTYPE *GetVersion;
    fmi2GetTypesPlatformTYPE *GetTypesPlatform;
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2ResetTYPE *Reset;
    fmi2GetRealTYPE *GetReal;
    fmi2SetRealTYPE *SetReal;
    fmi2GetIntegerTYPE *GetInteger;
    fmi2SetIntegerTYPE *SetInteger;
    fmi2SetBooleanTYPE *SetBoolean;
    fmi2GetBooleanTYPE *GetBoolean;
    fmi2SetStringTYPE *SetString;
    fmi2GetStringTYPE *GetString;
    fmi2DoStepTYPE *DoStep;
    fmi2GetFMUstateTYPE *GetFMUstate;
    fmi2SetFMUstateTYPE *SetFMUstate;
    fmi2FreeFMUstateTYPE *FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *DeSerializeFMUstate;
    fmi2GetRealStatusTYPE *GetRealStatus;
    fmi2SetDebugLoggingTYPE *SetDebugLogging;
    char guid[128];
    char resources[2048];
} api;

static api A;

/* ---- logger: records messages, checks the "%s" convention ---------------- */
static int log_count, log_bad_format;
static char log_last[2048];

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status st, fmi2String cat, fmi2String fmt, ...)
{
    va_list ap;
    (void)env, (void)name, (void)st, (void)cat;
    if (strcmp(fmt, "%s") != 0) log_bad_format++;
    va_start(ap, fmt);
    vsnprintf(log_last, sizeof log_last, fmt, ap);
    va_end(ap);
    log_count++;
}

static void *alloc_cb(size_t n, size_t s) { return calloc(n, s); }
static void free_cb(void *p) { free(p); }

static const fmi2CallbackFunctions CB = {logger, alloc_cb, free_cb, NULL, NULL};

#define LOAD(f)                                                                        \
    do {                                                                               \
        *(void **)(&A.f) = dlsym(A.dl, "fmi2" #f);                                     \
        if (!A.f) {                                                                    \
            fprintf(stderr, "fmi2" #f " missing\n");                                  \
            return -1;                                                                 \
        }                                                                              \
    } while (0)

static int load_fmu(const char *model)
{
    const char *dir = getenv("GW_FMU_DIR");
    char path[2048], *xml = NULL, *g;
    FILE *f;
    long n;
    if (!dir) {
        fprintf(stderr, "GW_FMU_DIR not set\n");
        return -1;
    }
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    f = fopen(path, "rb");
    if (!f) return -1;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    xml = calloc((size_t)n + 1, 1);
    if (fread(xml, 1, (size_t)n, f) != (size_t)n) return -1;
    fclose(f);
    g = strstr(xml, "guid=\"");
    if (!g) return -1;
    g += 6;
    snprintf(A.guid, sizeof A.guid, "%.*s", (int)(strchr(g, '"') - g), g);
    free(xml);
    snprintf(A.resources, sizeof A.resources, "file://%s/resources", dir);
    snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", dir, model);
    A.dl = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!A.dl) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return -1;
    }
    LOAD(GetVersion);
    LOAD(GetTypesPlatform);
    LOAD(Instantiate);
    LOAD(FreeInstance);
    LOAD(SetupExperiment);
    LOAD(EnterInitializationMode);
    LOAD(ExitInitializationMode);
    LOAD(Terminate);
    LOAD(Reset);
    LOAD(GetReal);
    LOAD(SetReal);
    LOAD(GetInteger);
    LOAD(SetInteger);
    LOAD(SetBoolean);
    LOAD(GetBoolean);
    LOAD(SetString);
    LOAD(GetString);
    LOAD(DoStep);
    LOAD(GetFMUstate);
    LOAD(SetFMUstate);
    LOAD(FreeFMUstate);
    LOAD(SerializedFMUstateSize);
    LOAD(SerializeFMUstate);
    LOAD(DeSerializeFMUstate);
    LOAD(GetRealStatus);
    LOAD(SetDebugLogging);
    return 0;
}

#define EXPECT_ERROR(call)                                                      \
    do {                                                                        \
        int n0_ = log_count;                                                    \
        assert_int_equal((call), fmi2Error);                                    \
        if (log_count <= n0_) fail_msg("no log message for %s", #call);         \
    } while (0)

#endif /* GW_FMI_IMPORTER_H */
