/* SPDX-License-Identifier: BSD-3-Clause */
/* Glue shared by gyrowec's FMUs: see fmu_common.h. */
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gyrowec/gyrowec.h>

#include "fmu_common.h"

static const char *const state_names[] = {"instantiated", "initialization mode", "step mode", "terminated",
                                          "error"};

void gwi_fmu_log(const gwi_fmu_core *m, fmi2Status st, const char *cat, const char *fmt, ...)
{
    char msg[1024];
    va_list ap;
    if (!m->cb.logger) return;
    if (st == fmi2OK && !m->logging) return; /* errors are always reported */
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    /* the message as an argument: a '%' in it is never a format */
    m->cb.logger(m->cb.componentEnvironment, m->name, st, cat, "%s", msg);
}

fmi2Status gwi_fmu_wrong_state(const gwi_fmu_core *m, const char *fn)
{
    return GWI_FAIL(m, "%s: not allowed in %s", fn, state_names[m->state]);
}

static int hexval(int ch)
{
    if (ch >= '0' && ch <= '9') return ch - '0';
    ch = tolower(ch);
    if (ch >= 'a' && ch <= 'f') return ch - 'a' + 10;
    return -1;
}

/* file:///a/b, file:/a/b, file://localhost/a/b (percent-decoded) or a plain path */
static int decode_location(const char *uri, char *out, size_t cap)
{
    const char *p = uri;
    size_t n = 0;
    if (!uri) {
        out[0] = 0;
        return 1;
    }
    if (strncmp(p, "file://localhost/", 17) == 0) p += 16;
    else if (strncmp(p, "file:///", 8) == 0) p += 7;
    else if (strncmp(p, "file:/", 6) == 0) p += 5;
    for (; *p; ++p) {
        int ch = (unsigned char)*p;
        if (ch == '%' && hexval(p[1]) >= 0 && hexval(p[2]) >= 0) {
            ch = hexval(p[1]) * 16 + hexval(p[2]);
            p += 2;
        }
        if (n + 1 >= cap) return 0;
        out[n++] = (char)ch;
    }
    while (n > 1 && out[n - 1] == '/') --n;
    out[n] = 0;
    return 1;
}

int gwi_fmu_next_number(char **pp, double *v)
{
    char *p = *pp, *end;
    while (*p == ' ' || *p == '\t' || *p == ',') ++p;
    if (*p == 0 || *p == '\n' || *p == '\r' || *p == '#') return 0;
    *v = strtod(p, &end);
    if (end == p) return -1;
    *pp = end;
    return 1;
}

int gwi_fmu_instantiate_core(gwi_fmu_core *tmp, unsigned magic, const char *guid, fmi2String instanceName,
                             fmi2Type fmuType, fmi2String fmuGUID, fmi2String fmuResourceLocation,
                             const fmi2CallbackFunctions *functions, fmi2Boolean loggingOn)
{
    memset(tmp, 0, sizeof *tmp);
    tmp->cb = *functions;
    snprintf(tmp->name, sizeof tmp->name, "%s", instanceName ? instanceName : "?");
    if (!instanceName || !instanceName[0]) {
        gwi_fmu_log(tmp, fmi2Error, "logError", "fmi2Instantiate: empty instance name");
        return 0;
    }
    if (!functions->allocateMemory || !functions->freeMemory) {
        gwi_fmu_log(tmp, fmi2Error, "logError", "fmi2Instantiate: allocateMemory and freeMemory are required");
        return 0;
    }
    if (fmuType != fmi2CoSimulation) {
        gwi_fmu_log(tmp, fmi2Error, "logError", "fmi2Instantiate: this FMU supports co-simulation only");
        return 0;
    }
    if (!fmuGUID || strcmp(fmuGUID, guid) != 0) {
        gwi_fmu_log(tmp, fmi2Error, "logError", "fmi2Instantiate: GUID \"%s\" is not this FMU's (%s)",
                    fmuGUID ? fmuGUID : "(null)", guid);
        return 0;
    }
    if (!decode_location(fmuResourceLocation, tmp->resources, sizeof tmp->resources)) {
        gwi_fmu_log(tmp, fmi2Error, "logError", "fmi2Instantiate: resource location too long");
        return 0;
    }
    if (gw_version_number() != GW_VERSION_NUMBER) {
        gwi_fmu_log(tmp, fmi2Error, "logError", "fmi2Instantiate: gyrowec library version mismatch");
        return 0;
    }
    tmp->logging = loggingOn ? 1 : 0;
    tmp->magic = magic;
    tmp->state = GWI_ST_INSTANTIATED;
    return 1;
}

fmi2Status gwi_fmu_set_debug_logging(gwi_fmu_core *m, fmi2Boolean loggingOn, size_t nCategories,
                                     const fmi2String categories[])
{
    size_t i;
    if (nCategories > 0 && !categories) return GWI_FAIL(m, "fmi2SetDebugLogging: categories NULL");
    for (i = 0; i < nCategories; ++i)
        if (!categories[i] || (strcmp(categories[i], "logError") && strcmp(categories[i], "logInfo")))
            return GWI_FAIL(m, "fmi2SetDebugLogging: unknown category \"%s\"",
                            categories[i] ? categories[i] : "(null)");
    m->logging = loggingOn ? 1 : 0;
    return fmi2OK;
}

fmi2Status gwi_fmu_setup_experiment(gwi_fmu_core *m, fmi2Real startTime, fmi2Boolean stopTimeDefined,
                                    fmi2Real stopTime)
{
    if (m->state != GWI_ST_INSTANTIATED) return gwi_fmu_wrong_state(m, "fmi2SetupExperiment");
    if (!isfinite(startTime)) return GWI_FAIL(m, "fmi2SetupExperiment: startTime not finite");
    if (stopTimeDefined && !(stopTime >= startTime))
        return GWI_FAIL(m, "fmi2SetupExperiment: stopTime %g before startTime %g", stopTime, startTime);
    m->start_time = startTime;
    return fmi2OK;
}

fmi2Status gwi_fmu_step_count(const gwi_fmu_core *m, double now, double dt, fmi2Real point, fmi2Real h,
                              size_t *n)
{
    double ratio, nr;
    if (m->state != GWI_ST_STEP) return gwi_fmu_wrong_state(m, "fmi2DoStep");
    if (!isfinite(point) || !isfinite(h) || !(h > 0))
        return GWI_FAIL(m, "fmi2DoStep: step size %g at t = %g: must be finite and > 0", h, point);
    if (fabs(point - now) > 1e-9 * fmax(1.0, fabs(now)))
        return GWI_FAIL(m, "fmi2DoStep: communication point %.17g is not the FMU time %.17g", point, now);
    ratio = h / dt;
    nr = floor(ratio + 0.5);
    if (nr < 1 || fabs(ratio - nr) > 1e-9 * fmax(1.0, ratio) || nr > 1e12)
        return GWI_FAIL(m, "fmi2DoStep: communication step %.17g s is not an integer multiple of dt = %.17g s", h,
                        dt);
    *n = (size_t)nr;
    return fmi2OK;
}

/* ---- FMU state -------------------------------------------------------------------------- */

gwi_fmu_state *gwi_fmu_state_get(gwi_fmu_core *m, fmi2FMUstate *FMUstate, size_t total, const char *fn)
{
    gwi_fmu_state *s = (gwi_fmu_state *)*FMUstate;
    if (s && (s->magic != GWI_STATE_MAGIC || s->capacity < total)) {
        gwi_fmu_log(m, fmi2Error, "logError", "%s: *FMUstate is not a reusable state of this FMU (pass NULL)", fn);
        return NULL;
    }
    if (!s) {
        s = (gwi_fmu_state *)m->cb.allocateMemory(1, sizeof *s + total);
        if (!s) {
            gwi_fmu_log(m, fmi2Error, "logError", "%s: out of memory", fn);
            return NULL;
        }
        s->magic = GWI_STATE_MAGIC;
        s->capacity = total;
    }
    return s;
}

void gwi_fmu_state_drop(gwi_fmu_core *m, fmi2FMUstate *FMUstate, gwi_fmu_state *s)
{
    if (!*FMUstate) m->cb.freeMemory(s);
}

void gwi_fmu_state_header(gwi_fmu_state *s, size_t total, double t0, const double words[3])
{
    uint32_t magic = GWI_STATE_MAGIC, version = 1;
    uint64_t tot64 = total;
    memcpy(s->data + 0, &magic, 4);
    memcpy(s->data + 4, &version, 4);
    memcpy(s->data + 8, &tot64, 8);
    memcpy(s->data + 16, &t0, 8);
    memcpy(s->data + 24, &words[0], 8);
    memcpy(s->data + 32, &words[1], 8);
    memcpy(s->data + 40, &words[2], 8);
    s->size = total;
}

fmi2Status gwi_fmu_state_check(gwi_fmu_core *m, fmi2FMUstate FMUstate, size_t total, double words[3],
                               const char *model)
{
    const gwi_fmu_state *s = (const gwi_fmu_state *)FMUstate;
    double t0;
    if (!s || s->magic != GWI_STATE_MAGIC) return GWI_FAIL(m, "fmi2SetFMUstate: not an FMU state of %s", model);
    if (s->size != total)
        return GWI_FAIL(m, "fmi2SetFMUstate: state of %zu bytes, this FMU's are %zu (other parameters)", s->size,
                        total);
    memcpy(&t0, s->data + 16, 8);
    memcpy(&words[0], s->data + 24, 8);
    memcpy(&words[1], s->data + 32, 8);
    memcpy(&words[2], s->data + 40, 8);
    if (t0 != m->start_time) return GWI_FAIL(m, "fmi2SetFMUstate: state of an experiment with another start time");
    return fmi2OK;
}

fmi2Status gwi_fmu_free_state(gwi_fmu_core *m, fmi2FMUstate *FMUstate, const char *model)
{
    gwi_fmu_state *s;
    if (!FMUstate || !*FMUstate) return fmi2OK;
    s = (gwi_fmu_state *)*FMUstate;
    if (s->magic != GWI_STATE_MAGIC) return GWI_FAIL(m, "fmi2FreeFMUstate: not an FMU state of %s", model);
    s->magic = 0;
    m->cb.freeMemory(s);
    *FMUstate = NULL;
    return fmi2OK;
}

fmi2Status gwi_fmu_serialized_size(gwi_fmu_core *m, fmi2FMUstate FMUstate, size_t *size)
{
    const gwi_fmu_state *s = (const gwi_fmu_state *)FMUstate;
    if (!s || s->magic != GWI_STATE_MAGIC || !size) return GWI_FAIL(m, "fmi2SerializedFMUstateSize: invalid arguments");
    *size = s->size;
    return fmi2OK;
}

fmi2Status gwi_fmu_serialize(gwi_fmu_core *m, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size)
{
    const gwi_fmu_state *s = (const gwi_fmu_state *)FMUstate;
    if (!s || s->magic != GWI_STATE_MAGIC || !serializedState)
        return GWI_FAIL(m, "fmi2SerializeFMUstate: invalid arguments");
    if (size < s->size) return GWI_FAIL(m, "fmi2SerializeFMUstate: buffer of %zu bytes, %zu needed", size, s->size);
    memcpy(serializedState, s->data, s->size);
    return fmi2OK;
}

fmi2Status gwi_fmu_deserialize(gwi_fmu_core *m, const fmi2Byte serializedState[], size_t size,
                               fmi2FMUstate *FMUstate, const char *model)
{
    gwi_fmu_state *s;
    uint32_t magic, version;
    uint64_t tot;
    if (!serializedState || !FMUstate) return GWI_FAIL(m, "fmi2DeSerializeFMUstate: NULL");
    if (size < GWI_STATE_HEADER) return GWI_FAIL(m, "fmi2DeSerializeFMUstate: %zu bytes: too short", size);
    memcpy(&magic, serializedState, 4);
    memcpy(&version, serializedState + 4, 4);
    memcpy(&tot, serializedState + 8, 8);
    if (magic != GWI_STATE_MAGIC || version != 1 || tot != (uint64_t)size)
        return GWI_FAIL(m, "fmi2DeSerializeFMUstate: not a serialised state of %s (or truncated)", model);
    s = gwi_fmu_state_get(m, FMUstate, size, "fmi2DeSerializeFMUstate");
    if (!s) return fmi2Error;
    s->size = size;
    memcpy(s->data, serializedState, size);
    *FMUstate = s;
    return fmi2OK;
}
