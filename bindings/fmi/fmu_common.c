/* SPDX-License-Identifier: BSD-3-Clause */
/* The FMU core shared by gyrowec's FMUs: see fmu_common.h. */
#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gyrowec/gyrowec.h>

#define GW_FMI2_FUNCTIONS
#include "fmi2_api.h"
#include "fmu_common.h"
#include "common/file_io.h"

#define GWI_CORE_MAGIC 0x47574d43u /* "GWMC": a live core */

static const char *const state_names[GWI_ST_COUNT] = {"instantiated", "initialization mode", "step mode",
                                                      "terminated", "error"};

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

gwi_fmu_core *gwi_fmu_get(fmi2Component c)
{
    gwi_fmu_core *m = (gwi_fmu_core *)c;
    return (m && m->magic == gwi_fmu_model.magic && m->ops == &gwi_fmu_model) ? m : NULL;
}

int gwi_fmu_params_writable(const gwi_fmu_core *m)
{
    return m->state == GWI_ST_INSTANTIATED || m->state == GWI_ST_INIT;
}

void *gwi_fmu_params(gwi_fmu_core *m) { return (unsigned char *)m + m->ops->params_offset; }

void gwi_fmu_free_sim(gwi_fmu_core *m)
{
    if (m->sim_mem) m->cb.freeMemory(m->sim_mem);
    m->sim_mem = NULL;
    m->sim = NULL;
}

void *gwi_fmu_alloc_sim(gwi_fmu_core *m, size_t bytes, size_t align)
{
    unsigned char *raw;
    if (bytes > SIZE_MAX - align) {
        gwi_fmu_log(m, fmi2Error, "logError", "out of memory (%zu bytes)", bytes);
        return NULL;
    }
    raw = (unsigned char *)m->cb.allocateMemory(bytes + align, 1);
    if (!raw) {
        gwi_fmu_log(m, fmi2Error, "logError", "out of memory (%zu bytes)", bytes + align);
        return NULL;
    }
    m->sim_mem = raw;
    return raw + ((align - ((uintptr_t)raw % align)) % align);
}

FILE *gwi_fmu_open_resource(gwi_fmu_core *m, const char *what, const char *name, char *path, size_t path_cap)
{
    char why[160];
    FILE *f;
    if (!m->resources[0]) {
        gwi_fmu_log(m, fmi2Error, "logError", "%s \"%s\": the FMU has no resource location", what, name);
        return NULL;
    }
    if (strchr(name, '/') || strstr(name, "..")) {
        gwi_fmu_log(m, fmi2Error, "logError", "%s \"%s\": give a file name inside resources/", what, name);
        return NULL;
    }
    if ((size_t)snprintf(path, path_cap, "%s/%s", m->resources, name) >= path_cap) {
        gwi_fmu_log(m, fmi2Error, "logError", "%s: path too long", what);
        return NULL;
    }
    f = gwi_fopen_regular(path, GWI_FMU_FILE_MAX, NULL, NULL, why, sizeof why);
    if (!f) gwi_fmu_log(m, fmi2Error, "logError", "%s: cannot read %s: %s", what, path, why);
    return f;
}

fmi2Status gwi_fmu_read_table(gwi_fmu_core *m, const char *name, const gwi_fmu_table *t)
{
    char path[1400], line[16384];
    FILE *f = gwi_fmu_open_resource(m, t->what, name, path, sizeof path);
    size_t row = 0, n = 0, lineno = 0, total = 0;
    int have_order = 0;
    fmi2Status st = fmi2OK;
    if (!f) return fmi2Error;
    while (st == fmi2OK && fgets(line, sizeof line, f)) {
        char *p = line;
        double v;
        size_t k = 0, want;
        int got;
        ++lineno;
        while (*p == ' ' || *p == '\t') ++p;
        if (*p == '#' || *p == '\n' || *p == '\r' || *p == 0) continue;
        if (!have_order) {
            double extra;
            got = gwi_fmu_next_number(&p, &v);
            if (got != 1 || !(v >= (double)t->order_min) || v > (double)t->order_max || v != floor(v) ||
                gwi_fmu_next_number(&p, &extra) != 0) {
                st = GWI_FAIL(m, "%s:%zu: expected the order (an integer %zu..%zu)", path, lineno, t->order_min,
                              t->order_max);
                break;
            }
            n = (size_t)v;
            total = t->nrows(n);
            if (!t->begin(t->ctx, n)) {
                st = GWI_FAIL(m, "%s: out of memory (order %zu)", t->what, n);
                break;
            }
            have_order = 1;
            continue;
        }
        if (row >= total) {
            st = GWI_FAIL(m, "%s:%zu: more rows than order %zu needs (%s)", path, lineno, n, t->layout);
            break;
        }
        want = t->cols(row, n);
        while ((got = gwi_fmu_next_number(&p, &v)) == 1) {
            if (k >= want || !isfinite(v)) break;
            t->put(t->ctx, row, k, v);
            ++k;
        }
        if (got == 1) st = GWI_FAIL(m, "%s:%zu: expected %zu finite values", path, lineno, want);
        else if (got < 0 || k != want) st = GWI_FAIL(m, "%s:%zu: expected %zu values", path, lineno, want);
        ++row;
    }
    fclose(f);
    if (st == fmi2OK && (!have_order || row != total))
        st = GWI_FAIL(m, "%s: incomplete (the order, then %s)", path, t->layout);
    return st;
}

/* ---- life cycle ------------------------------------------------------------------------- */

FMI2_EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
FMI2_EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                                          fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                                          fmi2Boolean visible, fmi2Boolean loggingOn)
{
    const gwi_fmu_ops *ops = &gwi_fmu_model;
    gwi_fmu_core tmp, *m;
    (void)visible;
    if (!functions) return NULL;
    memset(&tmp, 0, sizeof tmp);
    tmp.cb = *functions;
    snprintf(tmp.name, sizeof tmp.name, "%s", instanceName ? instanceName : "?");
    if (!instanceName || !instanceName[0]) {
        gwi_fmu_log(&tmp, fmi2Error, "logError", "fmi2Instantiate: empty instance name");
        return NULL;
    }
    if (!functions->allocateMemory || !functions->freeMemory) {
        gwi_fmu_log(&tmp, fmi2Error, "logError", "fmi2Instantiate: allocateMemory and freeMemory are required");
        return NULL;
    }
    if (fmuType != fmi2CoSimulation) {
        gwi_fmu_log(&tmp, fmi2Error, "logError", "fmi2Instantiate: this FMU supports co-simulation only");
        return NULL;
    }
    if (!fmuGUID || strcmp(fmuGUID, ops->guid) != 0) {
        gwi_fmu_log(&tmp, fmi2Error, "logError", "fmi2Instantiate: GUID \"%s\" is not this FMU's (%s)",
                    fmuGUID ? fmuGUID : "(null)", ops->guid);
        return NULL;
    }
    if (!decode_location(fmuResourceLocation, tmp.resources, sizeof tmp.resources)) {
        gwi_fmu_log(&tmp, fmi2Error, "logError", "fmi2Instantiate: resource location too long");
        return NULL;
    }
    if (gw_version_number() != GW_VERSION_NUMBER) {
        gwi_fmu_log(&tmp, fmi2Error, "logError", "fmi2Instantiate: gyrowec library version mismatch");
        return NULL;
    }
    tmp.logging = loggingOn ? 1 : 0;
    tmp.magic = ops->magic;
    tmp.ops = ops;
    tmp.state = GWI_ST_INSTANTIATED;
    m = (gwi_fmu_core *)functions->allocateMemory(1, ops->instance_size);
    if (!m) {
        gwi_fmu_log(&tmp, fmi2Error, "logError", "fmi2Instantiate: out of memory");
        return NULL;
    }
    memset(m, 0, ops->instance_size);
    *m = tmp;
    ops->defaults(m);
    gwi_fmu_log(m, fmi2OK, "logInfo", "instantiated (gyrowec %s, resources \"%s\")", gw_version_string(), m->resources);
    return m;
}

FMI2_EXPORT void fmi2FreeInstance(fmi2Component c)
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    if (!m) return;
    gwi_fmu_free_sim(m);
    m->magic = 0;
    m->cb.freeMemory(m);
}

FMI2_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                                           const fmi2String categories[])
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    size_t i;
    if (!m) return fmi2Error;
    if (nCategories > 0 && !categories) return GWI_FAIL(m, "fmi2SetDebugLogging: categories NULL");
    for (i = 0; i < nCategories; ++i)
        if (!categories[i] || (strcmp(categories[i], "logError") && strcmp(categories[i], "logInfo")))
            return GWI_FAIL(m, "fmi2SetDebugLogging: unknown category \"%s\"",
                            categories[i] ? categories[i] : "(null)");
    m->logging = loggingOn ? 1 : 0;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                                           fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    (void)toleranceDefined;
    (void)tolerance;
    if (!m) return fmi2Error;
    if (m->state != GWI_ST_INSTANTIATED) return gwi_fmu_wrong_state(m, "fmi2SetupExperiment");
    if (!isfinite(startTime)) return GWI_FAIL(m, "fmi2SetupExperiment: startTime not finite");
    if (stopTimeDefined && !(stopTime >= startTime))
        return GWI_FAIL(m, "fmi2SetupExperiment: stopTime %g before startTime %g", stopTime, startTime);
    m->start_time = startTime;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    if (!m) return fmi2Error;
    if (m->state != GWI_ST_INSTANTIATED) return gwi_fmu_wrong_state(m, "fmi2EnterInitializationMode");
    m->state = GWI_ST_INIT;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    if (!m) return fmi2Error;
    if (m->state != GWI_ST_INIT) return gwi_fmu_wrong_state(m, "fmi2ExitInitializationMode");
    /* an output read in initialisation mode built a provisional simulator
     * from the same parameters (a parameter change frees it) */
    if (!m->sim && m->ops->build(m) != fmi2OK) return fmi2Error;
    m->state = GWI_ST_STEP;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component c)
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    if (!m) return fmi2Error;
    if (m->state != GWI_ST_STEP && m->state != GWI_ST_INIT && m->state != GWI_ST_ERROR)
        return gwi_fmu_wrong_state(m, "fmi2Terminate");
    m->state = GWI_ST_TERMINATED;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component c)
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    if (!m) return fmi2Error;
    gwi_fmu_free_sim(m);
    m->ops->defaults(m);
    m->start_time = 0;
    m->state = GWI_ST_INSTANTIATED;
    return fmi2OK;
}

/* ---- String variables (the models' buffers) ---------------------------------------------- */

FMI2_EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                     fmi2String value[])
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    size_t i;
    if (!m) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return GWI_FAIL(m, "fmi2GetString: NULL arrays");
    for (i = 0; i < nvr; ++i)
        if (!m->ops->string_slot(m, vr[i])) return GWI_FAIL(m, "fmi2GetString: unknown value reference %u", vr[i]);
    for (i = 0; i < nvr; ++i) value[i] = m->ops->string_slot(m, vr[i]);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                     const fmi2String value[])
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    size_t i;
    if (!m) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return GWI_FAIL(m, "fmi2SetString: NULL arrays");
    if (!gwi_fmu_params_writable(m)) return gwi_fmu_wrong_state(m, "fmi2SetString (parameters)");
    for (i = 0; i < nvr; ++i) {
        if (!m->ops->string_slot(m, vr[i])) return GWI_FAIL(m, "fmi2SetString: unknown value reference %u", vr[i]);
        if (!value[i] || strlen(value[i]) >= GWI_FMU_STRING_MAX)
            return GWI_FAIL(m, "fmi2SetString: value of reference %u NULL or longer than %d bytes", vr[i],
                            GWI_FMU_STRING_MAX - 1);
    }
    for (i = 0; i < nvr; ++i) snprintf(m->ops->string_slot(m, vr[i]), GWI_FMU_STRING_MAX, "%s", value[i]);
    gwi_fmu_free_sim(m); /* a provisional simulator of initialisation mode */
    return fmi2OK;
}

/* ---- stepping and status ------------------------------------------------------------------- */

static double fmu_time(const gwi_fmu_core *m) { return m->start_time + (m->sim ? m->ops->sim_time(m) : 0.0); }

FMI2_EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                                  fmi2Real communicationStepSize, fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    double ratio, nr, now, dt, h = communicationStepSize, point = currentCommunicationPoint;
    gw_status st;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!m) return fmi2Error;
    if (m->state != GWI_ST_STEP) return gwi_fmu_wrong_state(m, "fmi2DoStep");
    now = fmu_time(m);
    dt = m->ops->dt(m);
    if (!isfinite(point) || !isfinite(h) || !(h > 0))
        return GWI_FAIL(m, "fmi2DoStep: step size %g at t = %g: must be finite and > 0", h, point);
    if (fabs(point - now) > 1e-9 * fmax(1.0, fabs(now)))
        return GWI_FAIL(m, "fmi2DoStep: communication point %.17g is not the FMU time %.17g", point, now);
    ratio = h / dt;
    nr = floor(ratio + 0.5);
    if (nr < 1 || fabs(ratio - nr) > 1e-9 * fmax(1.0, ratio) || nr > 1e12)
        return GWI_FAIL(m, "fmi2DoStep: communication step %.17g s is not an integer multiple of dt = %.17g s", h,
                        dt);
    if (m->ops->push_inputs(m) != fmi2OK) return fmi2Error;
    st = m->ops->step(m, (size_t)nr);
    if (st != GW_OK) {
        m->state = GWI_ST_ERROR;
        return GWI_FAIL(m, "fmi2DoStep: the simulator's step failed at t = %g: %s (%s); restore a saved FMU state or reset",
                        fmu_time(m), gw_status_name(st), gw_strerror(st));
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2CancelStep(fmi2Component c)
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    if (!m) return fmi2Error;
    return GWI_FAIL(m, "fmi2CancelStep: steps are synchronous (canRunAsynchronuously = false)");
}

FMI2_EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                                   const fmi2Integer order[], const fmi2Real value[])
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    (void)vr, (void)nvr, (void)order, (void)value;
    if (!m) return fmi2Error;
    return GWI_FAIL(m, "fmi2SetRealInputDerivatives: not supported (canInterpolateInputs = false)");
}

FMI2_EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                                    const fmi2Integer order[], fmi2Real value[])
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    (void)vr, (void)nvr, (void)order, (void)value;
    if (!m) return fmi2Error;
    return GWI_FAIL(m, "fmi2GetRealOutputDerivatives: not supported (maxOutputDerivativeOrder = 0)");
}

FMI2_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                                    size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                                    size_t nKnown, const fmi2Real dvKnown[], fmi2Real dvUnknown[])
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    (void)vUnknown_ref, (void)nUnknown, (void)vKnown_ref, (void)nKnown, (void)dvKnown, (void)dvUnknown;
    if (!m) return fmi2Error;
    return GWI_FAIL(m, "fmi2GetDirectionalDerivative: not provided");
}

FMI2_EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    (void)s;
    if (!gwi_fmu_get(c) || !value) return fmi2Error;
    return fmi2Discard; /* no asynchronous steps: no status to report */
}

FMI2_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    if (!m || !value) return fmi2Error;
    if (s != fmi2LastSuccessfulTime) return fmi2Discard;
    *value = fmu_time(m);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    (void)s;
    if (!gwi_fmu_get(c) || !value) return fmi2Error;
    return fmi2Discard;
}

FMI2_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    if (!gwi_fmu_get(c) || !value) return fmi2Error;
    if (s != fmi2Terminated) return fmi2Discard;
    *value = fmi2False;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    (void)s;
    if (!gwi_fmu_get(c) || !value) return fmi2Error;
    return fmi2Discard;
}

/* ---- FMU state ---------------------------------------------------------------------------
 * Allowed in every FMI state (the standard's state machine: fmi2GetFMUstate
 * and fmi2SetFMUstate wherever fmi2FreeInstance is). A state holds the FMI
 * state, the start time, the parameter block (parameters and held inputs)
 * and, from step mode on, the simulator's saved state. fmi2SetFMUstate
 * adopts all of it, never a part. A state saved before step mode (no
 * simulator in it) is adopted whatever its parameters: the FMU goes back to
 * that mode with those parameters. A state of step mode or later saved
 * under other parameters is adopted with its parameters (the simulator
 * rebuilt from them) while this FMU's parameters are writable
 * (instantiated, initialisation mode), and refused once they are fixed
 * (step mode, terminated, error: fmi2Error, the first differing parameter
 * logged, the FMU unchanged). */

static uint64_t fnv1a(uint64_t h, const unsigned char *p, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        h ^= p[i];
        h *= 0x100000001b3ull;
    }
    return h;
}

static uint64_t state_checksum(const unsigned char *data, size_t total)
{
    uint64_t h = fnv1a(0xcbf29ce484222325ull, data, 40);
    return fnv1a(h, data + GWI_STATE_HEADER, total - GWI_STATE_HEADER);
}

/* a block of at least total bytes: *FMUstate reused (or grown) when it is one of ours */
static gwi_fmu_state *state_block(gwi_fmu_core *m, fmi2FMUstate *FMUstate, size_t total, const char *fn)
{
    gwi_fmu_state *s = (gwi_fmu_state *)*FMUstate, *n;
    if (s && s->magic != GWI_STATE_MAGIC) {
        gwi_fmu_log(m, fmi2Error, "logError", "%s: *FMUstate is not a state of %s (pass NULL)", fn, m->ops->model);
        return NULL;
    }
    if (s && s->capacity >= total) return s;
    n = (gwi_fmu_state *)m->cb.allocateMemory(1, sizeof *n + total);
    if (!n) {
        gwi_fmu_log(m, fmi2Error, "logError", "%s: out of memory", fn);
        return NULL;
    }
    n->magic = GWI_STATE_MAGIC;
    n->capacity = total;
    n->size = 0;
    return n;
}

/* installs block n in *FMUstate (freeing a smaller one it replaces) */
static void state_install(gwi_fmu_core *m, fmi2FMUstate *FMUstate, gwi_fmu_state *n)
{
    gwi_fmu_state *old = (gwi_fmu_state *)*FMUstate;
    if (old && old != n) {
        old->magic = 0;
        m->cb.freeMemory(old);
    }
    *FMUstate = n;
}

static void state_discard(gwi_fmu_core *m, fmi2FMUstate *FMUstate, gwi_fmu_state *n)
{
    if (n != (gwi_fmu_state *)*FMUstate) m->cb.freeMemory(n);
}

static int has_sim_bytes(int state) { return state == GWI_ST_STEP || state == GWI_ST_TERMINATED || state == GWI_ST_ERROR; }

FMI2_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    const gwi_fmu_ops *ops;
    gwi_fmu_state *s;
    size_t sim_bytes = 0, total;
    int with_sim;
    uint32_t u32;
    uint64_t u64;
    if (!m) return fmi2Error;
    ops = m->ops;
    if (!FMUstate) return GWI_FAIL(m, "fmi2GetFMUstate: NULL");
    with_sim = has_sim_bytes(m->state) && m->sim;
    if (with_sim) {
        gw_status st = ops->state_size(m, &sim_bytes);
        if (st != GW_OK) return GWI_FAIL(m, "fmi2GetFMUstate: the simulator's state size: %s", gw_status_name(st));
    }
    total = GWI_STATE_HEADER + ops->params_size + sim_bytes;
    s = state_block(m, FMUstate, total, "fmi2GetFMUstate");
    if (!s) return fmi2Error;
    if (with_sim) {
        gw_status st = ops->save(m, s->data + GWI_STATE_HEADER + ops->params_size, sim_bytes);
        if (st != GW_OK) {
            state_discard(m, FMUstate, s);
            return GWI_FAIL(m, "fmi2GetFMUstate: saving the simulator: %s (%s)", gw_status_name(st), gw_strerror(st));
        }
    }
    memset(s->data, 0, GWI_STATE_HEADER);
    u32 = GWI_STATE_MAGIC;
    memcpy(s->data + 0, &u32, 4);
    u32 = GWI_STATE_VERSION;
    memcpy(s->data + 4, &u32, 4);
    u64 = total;
    memcpy(s->data + 8, &u64, 8);
    memcpy(s->data + 16, &m->start_time, 8);
    u32 = (uint32_t)m->state;
    memcpy(s->data + 24, &u32, 4);
    u32 = with_sim ? 1u : 0u;
    memcpy(s->data + 28, &u32, 4);
    u64 = ops->params_size;
    memcpy(s->data + 32, &u64, 8);
    memcpy(s->data + GWI_STATE_HEADER, gwi_fmu_params(m), ops->params_size);
    u64 = state_checksum(s->data, total);
    memcpy(s->data + 40, &u64, 8);
    s->size = total;
    state_install(m, FMUstate, s);
    return fmi2OK;
}

/* header fields of a block (size, magic, version; the checksum when sum is 1) checked; 0 with a reason.
 * fmi2DeSerializeFMUstate checks the framing, fmi2SetFMUstate everything. */
static int state_header(const unsigned char *d, size_t size, size_t params_size, int check_sum, char *why, size_t cap)
{
    uint32_t magic, version, fmi_state, with_sim;
    uint64_t tot, psize, sum;
    double t0;
    if (size < GWI_STATE_HEADER) return snprintf(why, cap, "%zu bytes: shorter than a header", size), 0;
    memcpy(&magic, d, 4);
    memcpy(&version, d + 4, 4);
    memcpy(&tot, d + 8, 8);
    memcpy(&t0, d + 16, 8);
    memcpy(&fmi_state, d + 24, 4);
    memcpy(&with_sim, d + 28, 4);
    memcpy(&psize, d + 32, 8);
    memcpy(&sum, d + 40, 8);
    if (magic != GWI_STATE_MAGIC) return snprintf(why, cap, "not an FMU state of gyrowec"), 0;
    if (version != GWI_STATE_VERSION) return snprintf(why, cap, "format version %u, this FMU reads %u", version, GWI_STATE_VERSION), 0;
    if (tot != (uint64_t)size) return snprintf(why, cap, "truncated or padded (%zu bytes, header says %llu)", size, (unsigned long long)tot), 0;
    if (psize != (uint64_t)params_size || size < GWI_STATE_HEADER + params_size)
        return snprintf(why, cap, "a state of another model or build (parameter block of %llu bytes, %zu here)",
                        (unsigned long long)psize, params_size), 0;
    if (check_sum && sum != state_checksum(d, size)) return snprintf(why, cap, "checksum mismatch (corrupt)"), 0;
    if (!isfinite(t0) || fmi_state >= GWI_ST_COUNT || with_sim > 1 || (with_sim != 0) != has_sim_bytes((int)fmi_state) ||
        (!with_sim && size != GWI_STATE_HEADER + params_size))
        return snprintf(why, cap, "inconsistent header"), 0;
    return 1;
}

FMI2_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate)
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    const gwi_fmu_ops *ops;
    const gwi_fmu_state *s = (const gwi_fmu_state *)FMUstate;
    const unsigned char *saved_params, *sim_bytes;
    char why[256];
    uint32_t fmi_state, with_sim;
    double t0;
    size_t nsim;
    void *params, *old_params = NULL, *old_sim, *old_mem;
    int same;
    gw_status st;
    if (!m) return fmi2Error;
    ops = m->ops;
    if (!s || s->magic != GWI_STATE_MAGIC) return GWI_FAIL(m, "fmi2SetFMUstate: not an FMU state of %s", ops->model);
    if (!state_header(s->data, s->size, ops->params_size, 1, why, sizeof why))
        return GWI_FAIL(m, "fmi2SetFMUstate: %s", why);
    memcpy(&t0, s->data + 16, 8);
    memcpy(&fmi_state, s->data + 24, 4);
    memcpy(&with_sim, s->data + 28, 4);
    saved_params = s->data + GWI_STATE_HEADER;
    sim_bytes = saved_params + ops->params_size;
    nsim = s->size - GWI_STATE_HEADER - ops->params_size;
    if (ops->params_invalid(m, saved_params, why, sizeof why))
        return GWI_FAIL(m, "fmi2SetFMUstate: corrupt state: %s", why);
    params = gwi_fmu_params(m);
    same = !ops->params_differ(m, saved_params, why, sizeof why) && t0 == m->start_time;
    /* a state of step mode or later carries a simulator of its parameters:
     * into an FMU whose parameters are fixed it only fits when they agree */
    if (!same && with_sim && !gwi_fmu_params_writable(m)) {
        if (t0 != m->start_time)
            return GWI_FAIL(m, "fmi2SetFMUstate: the state was saved by an FMU with other parameters "
                               "(start time %.17g, here %.17g); parameters are fixed in %s",
                            t0, m->start_time, state_names[m->state]);
        return GWI_FAIL(m, "fmi2SetFMUstate: the state was saved by an FMU with other parameters (%s); "
                           "parameters are fixed in %s (restore it in an instantiated FMU to adopt them)",
                        why, state_names[m->state]);
    }
    if (!with_sim) {
        /* instantiated / initialisation mode: parameters and inputs only */
        memcpy(params, saved_params, ops->params_size);
        m->start_time = t0;
        gwi_fmu_free_sim(m);
        m->state = (int)fmi_state;
        return fmi2OK;
    }
    if (same && m->sim) {
        /* the same parameters: the simulator is restored in place (unchanged on failure) */
        st = ops->restore(m, sim_bytes, nsim);
        if (st != GW_OK)
            return GWI_FAIL(m, "fmi2SetFMUstate: restoring the simulator: %s (%s)%s", gw_status_name(st),
                            gw_strerror(st), st == GW_EINVAL ? ": the state was saved by an FMU with other parameters" : "");
        memcpy(params, saved_params, ops->params_size); /* the held inputs */
        (void)ops->push_inputs(m);
        m->state = (int)fmi_state;
        return fmi2OK;
    }
    /* adopt the saved parameters: a simulator built from them, restored, then swapped in */
    old_params = m->cb.allocateMemory(1, ops->params_size);
    if (!old_params) return GWI_FAIL(m, "fmi2SetFMUstate: out of memory");
    memcpy(old_params, params, ops->params_size);
    old_sim = m->sim;
    old_mem = m->sim_mem;
    {
        double old_t0 = m->start_time;
        m->sim = m->sim_mem = NULL;
        memcpy(params, saved_params, ops->params_size);
        m->start_time = t0;
        if (ops->build(m) != fmi2OK) {
            st = GW_EINVAL;
            snprintf(why, sizeof why, "its parameters do not build a simulator (logged above)");
        } else if ((st = ops->restore(m, sim_bytes, nsim)) != GW_OK) {
            snprintf(why, sizeof why, "restoring the simulator: %s (%s)", gw_status_name(st), gw_strerror(st));
        }
        if (st != GW_OK) {
            gwi_fmu_free_sim(m);
            memcpy(params, old_params, ops->params_size);
            m->cb.freeMemory(old_params);
            m->start_time = old_t0;
            m->sim = old_sim;
            m->sim_mem = old_mem;
            return GWI_FAIL(m, "fmi2SetFMUstate: %s; the FMU is unchanged", why);
        }
    }
    m->cb.freeMemory(old_params);
    if (old_mem) m->cb.freeMemory(old_mem);
    (void)ops->push_inputs(m);
    m->state = (int)fmi_state;
    gwi_fmu_log(m, fmi2OK, "logInfo", "fmi2SetFMUstate: adopted the state's parameters");
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    gwi_fmu_state *s;
    if (!m) return fmi2Error;
    if (!FMUstate || !*FMUstate) return fmi2OK;
    s = (gwi_fmu_state *)*FMUstate;
    if (s->magic != GWI_STATE_MAGIC) return GWI_FAIL(m, "fmi2FreeFMUstate: not an FMU state of %s", m->ops->model);
    s->magic = 0;
    m->cb.freeMemory(s);
    *FMUstate = NULL;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size)
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    const gwi_fmu_state *s = (const gwi_fmu_state *)FMUstate;
    if (!m) return fmi2Error;
    if (!s || s->magic != GWI_STATE_MAGIC || !size) return GWI_FAIL(m, "fmi2SerializedFMUstateSize: invalid arguments");
    *size = s->size;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[],
                                             size_t size)
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    const gwi_fmu_state *s = (const gwi_fmu_state *)FMUstate;
    if (!m) return fmi2Error;
    if (!s || s->magic != GWI_STATE_MAGIC || !serializedState)
        return GWI_FAIL(m, "fmi2SerializeFMUstate: invalid arguments");
    if (size < s->size) return GWI_FAIL(m, "fmi2SerializeFMUstate: buffer of %zu bytes, %zu needed", size, s->size);
    memcpy(serializedState, s->data, s->size);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                               fmi2FMUstate *FMUstate)
{
    gwi_fmu_core *m = gwi_fmu_get(c);
    gwi_fmu_state *s;
    char why[256];
    if (!m) return fmi2Error;
    if (!serializedState || !FMUstate) return GWI_FAIL(m, "fmi2DeSerializeFMUstate: NULL");
    if (!state_header((const unsigned char *)serializedState, size, m->ops->params_size, 0, why, sizeof why))
        return GWI_FAIL(m, "fmi2DeSerializeFMUstate: not a serialised state of %s: %s", m->ops->model, why);
    s = state_block(m, FMUstate, size, "fmi2DeSerializeFMUstate");
    if (!s) return fmi2Error;
    memcpy(s->data, serializedState, size);
    s->size = size;
    state_install(m, FMUstate, s);
    return fmi2OK;
}

/* ---- reasons ---------------------------------------------------------------------------- */

static size_t put(char *buf, size_t n, size_t k, const char *s, size_t len)
{
    while (len-- && k + 1 < n) buf[k++] = *s++;
    buf[k < n ? k : n - 1] = '\0';
    return k;
}

/* src with every `from` replaced by `to` appended at buf[k] */
static size_t put_mapped(char *buf, size_t n, size_t k, const char *src, const char *from, const char *to)
{
    const size_t lf = strlen(from), lt = strlen(to);
    while (*src) {
        if (lf && strncmp(src, from, lf) == 0) {
            k = put(buf, n, k, to, lt);
            src += lf;
        } else {
            k = put(buf, n, k, src++, 1);
        }
    }
    return k;
}

const char *gwi_fmu_why(char *buf, size_t n, const gw_reason *why, const char *from, const char *to)
{
    size_t k = 0;
    if (!buf || n == 0) return "";
    buf[0] = '\0';
    if (!why || !why->field || !why->field[0]) return buf;
    k = put(buf, n, k, ": ", 2);
    k = put_mapped(buf, n, k, why->field, from, to);
    if (why->reason && why->reason[0]) {
        k = put(buf, n, k, ": ", 2);
        k = put_mapped(buf, n, k, why->reason, from, to);
    }
    return buf;
}
