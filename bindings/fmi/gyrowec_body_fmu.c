/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gyrowec_body.fmu: an FMI 2.0 co-simulation FMU of the six-DOF body with up
 * to GW_MAX_UNITS gyro units (gw_body_sim), on the public gyrowec API and the
 * state save/restore of body_io.h. Variables: body_vars.h. The FMI glue
 * shared with gyrowec_gyro_wec.fmu (logging, instantiation, FMU state
 * blocks) is fmu_common.c. Only fmi2* is exported (fmu.map).
 *
 * Life cycle as gyrowec_gyro_wec.fmu: the simulator is built at
 * fmi2ExitInitializationMode (its layout depends on the parameters; an
 * output read in initialisation mode uses a provisional one, rebuilt there);
 * parameters are fixed afterwards; inputs force[1..6] are held over a
 * communication step, which must be an integer multiple of dt. Wrong call
 * order, unknown references, non-finite or invalid values give fmi2Error.
 * Internal wave: f_k(t) = wave_amplitude[k] cos(wave_omega t + wave_phase[k])
 * with the FMU time t (startTime included).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gyrowec/gyrowec.h>
#include <gyrowec/body.h>
#include <gyrowec/body_io.h>

#define GW_FMI2_FUNCTIONS
#include "fmi2_api.h"
#include "fmu_common.h"
#include "body_vars.h"

#if GWB_NUNITS != GW_MAX_UNITS
#  error "body_vars.h: GWB_NUNITS must equal GW_MAX_UNITS"
#endif

#define GUID_STR GW_FMU_GUID
#define MODEL "gyrowec_body"
#define FMU_MAGIC 0x67774d42u /* "gwMB" */
#define MAX_ROW (23 + 9 * GW_MAX_UNITS)

typedef struct params {
    double real[GWB_NREAL];
    int dof_mask, n_units, model[GW_MAX_UNITS], spin_mode[GW_MAX_UNITS];
    char radiation_file[256];
} params;

typedef struct fmu {
    gwi_fmu_core core;
    params p;
    char kind[GWB_NREAL]; /* 'P', 'I', 'O' or 0 (no variable) */
    double defaults[GWB_NREAL];
    gw_body_sim *sim;
    void *sim_mem;
} fmu;

#define logf_(m, ...) gwi_fmu_log(&(m)->core, __VA_ARGS__)
#define FAIL(m, ...) GWI_FAIL(&(m)->core, __VA_ARGS__)

static fmu *get(fmi2Component c)
{
    fmu *m = (fmu *)c;
    return (m && m->core.magic == FMU_MAGIC) ? m : NULL;
}

static void defaults(fmu *m)
{
    memcpy(m->p.real, m->defaults, sizeof m->p.real);
    m->p.dof_mask = 63;
    m->p.n_units = 1;
    memset(m->p.model, 0, sizeof m->p.model);
    memset(m->p.spin_mode, 0, sizeof m->p.spin_mode);
    m->p.radiation_file[0] = 0;
}

static fmi2Status wrong_state(fmu *m, const char *fn) { return gwi_fmu_wrong_state(&m->core, fn); }
static int params_writable(const fmu *m)
{
    return m->core.state == GWI_ST_INSTANTIATED || m->core.state == GWI_ST_INIT;
}

FMI2_EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
FMI2_EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

/* ---- radiation CSV ------------------------------------------------------------------------
 * '#' comments and blank lines ignored; a line with the order n; n lines of A
 * (n values); n lines of B (6 values: input from each DOF velocity); 6 lines
 * of C (n values: force on each DOF). Into caller arrays of n*n, 6n, 6n. */
typedef struct radbuf {
    size_t order;
    gw_real *a, *b, *c; /* allocateMemory */
} radbuf;

static void rad_free(fmu *m, radbuf *r)
{
    if (r->a) m->core.cb.freeMemory(r->a);
    r->a = r->b = r->c = NULL;
}

static fmi2Status read_radiation_csv(fmu *m, radbuf *r)
{
    char path[1400], line[16384];
    FILE *f;
    size_t row = 0, n = 0, lineno = 0;
    int have_order = 0;
    memset(r, 0, sizeof *r);
    if (!m->core.resources[0])
        return FAIL(m, "radiation_file \"%s\": the FMU has no resource location", m->p.radiation_file);
    if (strchr(m->p.radiation_file, '/') || strstr(m->p.radiation_file, ".."))
        return FAIL(m, "radiation_file \"%s\": give a file name inside resources/", m->p.radiation_file);
    snprintf(path, sizeof path, "%s/%s", m->core.resources, m->p.radiation_file);
    f = fopen(path, "r");
    if (!f) return FAIL(m, "radiation_file: cannot open %s", path);
    while (fgets(line, sizeof line, f)) {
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
            if (got != 1 || !(v >= 1) || v > GW_BODY_MAX_RAD_ORDER || v != floor(v) ||
                gwi_fmu_next_number(&p, &extra) != 0) {
                fclose(f);
                return FAIL(m, "%s:%zu: expected the order (an integer 1..%d)", path, lineno, GW_BODY_MAX_RAD_ORDER);
            }
            n = (size_t)v;
            r->a = (gw_real *)m->core.cb.allocateMemory(n * n + 12 * n, sizeof(gw_real));
            if (!r->a) {
                fclose(f);
                return FAIL(m, "radiation_file: out of memory (order %zu)", n);
            }
            r->b = r->a + n * n;
            r->c = r->b + 6 * n;
            r->order = n;
            have_order = 1;
            continue;
        }
        if (row >= 2 * n + 6) {
            fclose(f);
            rad_free(m, r);
            return FAIL(m, "%s:%zu: more rows than order %zu needs (A, B, C)", path, lineno, n);
        }
        want = (row < n) ? n : (row < 2 * n) ? 6 : n;
        while ((got = gwi_fmu_next_number(&p, &v)) == 1) {
            if (k >= want || !isfinite(v)) {
                fclose(f);
                rad_free(m, r);
                return FAIL(m, "%s:%zu: expected %zu finite values", path, lineno, want);
            }
            if (row < n) r->a[row * n + k] = (gw_real)v;
            else if (row < 2 * n) r->b[(row - n) * 6 + k] = (gw_real)v;
            else r->c[(row - 2 * n) * n + k] = (gw_real)v;
            ++k;
        }
        if (got < 0 || k != want) {
            fclose(f);
            rad_free(m, r);
            return FAIL(m, "%s:%zu: expected %zu values", path, lineno, want);
        }
        ++row;
    }
    fclose(f);
    if (!have_order || row != 2 * n + 6) {
        rad_free(m, r);
        return FAIL(m, "%s: incomplete (order, then %zu rows of A, %zu of B, 6 of C)", path, n, n);
    }
    return fmi2OK;
}

/* ---- building the simulator ------------------------------------------------------------------ */

static void free_sim(fmu *m)
{
    if (m->sim_mem) m->core.cb.freeMemory(m->sim_mem);
    m->sim_mem = NULL;
    m->sim = NULL;
}

#define CHECK_GW(call, what)                                                                         \
    do {                                                                                             \
        gw_status st_ = (call);                                                                      \
        if (st_ != GW_OK) {                                                                          \
            free_sim(m);                                                                             \
            rad_free(m, &rad);                                                                       \
            return FAIL(m, "%s: %s (%s)", what, gw_status_name(st_), gw_strerror(st_));               \
        }                                                                                            \
    } while (0)

static fmi2Status build_sim(fmu *m)
{
    const double *r = m->p.real;
    gw_sim_params sp;
    gw_body_params body;
    gw_radiation_mimo mimo;
    gw_gyro_params gyro[GW_MAX_UNITS];
    gw_pto_params pto[GW_MAX_UNITS];
    gw_unit_params units[GW_MAX_UNITS];
    gw_real wamp[6], wph[6], womega;
    gw_body_wave wave;
    radbuf rad = {0, NULL, NULL, NULL};
    size_t bytes = 0, nu = (size_t)m->p.n_units;
    int i, u, any = 0;
    unsigned char *raw;
    free_sim(m);
    memset(&mimo, 0, sizeof mimo);
    gw_sim_params_init(&sp);
    sp.dt = (gw_real)r[GWB_VR_DT];
    gw_body_params_init(&body);
    body.dof_mask = (unsigned)m->p.dof_mask;
    for (i = 0; i < 36; ++i) {
        body.mass[i] = (gw_real)r[GWB_VR_MASS + (unsigned)i];
        body.a_inf[i] = (gw_real)r[GWB_VR_AINF + (unsigned)i];
        body.restoring[i] = (gw_real)r[GWB_VR_RESTORING + (unsigned)i];
        body.damping[i] = (gw_real)r[GWB_VR_DAMPING + (unsigned)i];
    }
    if (m->p.radiation_file[0]) {
        if (read_radiation_csv(m, &rad) != fmi2OK) return fmi2Error;
        mimo.struct_size = sizeof mimo;
        mimo.order = rad.order;
        mimo.a = rad.a;
        mimo.b = rad.b;
        mimo.c = rad.c;
        body.radiation = &mimo;
    }
    CHECK_GW(gw_body_params_check(&body), "body parameters (dof_mask, mass, a_inf, restoring, damping, radiation)");
    for (u = 0; u < (int)nu; ++u) {
        const double *q = &r[GWB_VR_UNIT(u)];
        char what[64];
        gw_gyro_params_init(&gyro[u]);
        gyro[u].spin_inertia = (gw_real)q[GWB_U_J];
        gyro[u].transverse_inertia = (gw_real)q[GWB_U_I];
        gyro[u].gimbal_inertia[0] = (gw_real)q[GWB_U_IGX];
        gyro[u].gimbal_inertia[1] = (gw_real)q[GWB_U_IGY];
        gyro[u].gimbal_inertia[2] = (gw_real)q[GWB_U_IGZ];
        gyro[u].spin_speed = (gw_real)q[GWB_U_SPIN];
        gyro[u].precession_limit = q[GWB_U_LIMIT] == 0.0 ? (gw_real)INFINITY : (gw_real)q[GWB_U_LIMIT];
        gyro[u].model = (gw_gyro_model)m->p.model[u];
        gyro[u].spin_mode = (gw_spin_mode)m->p.spin_mode[u];
        gw_pto_params_init(&pto[u]);
        pto[u].stiffness = (gw_real)q[GWB_U_PTO_K];
        pto[u].damping = (gw_real)q[GWB_U_PTO_C];
        pto[u].torque_max = q[GWB_U_PTO_TMAX] == 0.0 ? (gw_real)INFINITY : (gw_real)q[GWB_U_PTO_TMAX];
        gw_unit_params_init(&units[u]);
        units[u].gyro = &gyro[u];
        units[u].pto = &pto[u];
        for (i = 0; i < 9; ++i) units[u].mount[i] = (gw_real)q[GWB_U_MOUNT + i];
        snprintf(what, sizeof what, "unit[%d] parameters", u + 1);
        CHECK_GW(gw_unit_params_check(&units[u]), what);
    }
    womega = (gw_real)r[GWB_VR_WAVE_OMEGA];
    for (i = 0; i < 6; ++i) {
        wamp[i] = (gw_real)r[GWB_VR_WAVE_AMP + (unsigned)i];
        /* FMU time t = start + simulator time */
        wph[i] = (gw_real)(r[GWB_VR_WAVE_PHASE + (unsigned)i] + r[GWB_VR_WAVE_OMEGA] * m->core.start_time);
        if (wamp[i] != 0) any = 1;
    }
    memset(&wave, 0, sizeof wave);
    wave.struct_size = sizeof wave;
    wave.n = any ? 1 : 0;
    wave.omega = &womega;
    wave.amplitude = wamp;
    wave.phase = wph;
    CHECK_GW(gw_body_sim_workspace_size(&sp, &body, nu ? units : NULL, nu, &wave, &bytes),
             "simulation parameters (dt, wave_*)");
    raw = (unsigned char *)m->core.cb.allocateMemory(bytes + GW_BODY_ALIGN, 1);
    if (!raw) {
        rad_free(m, &rad);
        return FAIL(m, "out of memory (%zu bytes)", bytes + GW_BODY_ALIGN);
    }
    m->sim_mem = raw;
    {
        unsigned char *al = raw + ((GW_BODY_ALIGN - ((uintptr_t)raw % GW_BODY_ALIGN)) % GW_BODY_ALIGN);
        CHECK_GW(gw_body_sim_init_static(&sp, &body, nu ? units : NULL, nu, &wave, al, bytes, &m->sim),
                 "gw_body_sim_init_static");
    }
    rad_free(m, &rad); /* copied at creation */
    {
        gw_real f[6];
        for (i = 0; i < 6; ++i) f[i] = (gw_real)r[GWB_VR_FORCE + (unsigned)i];
        CHECK_GW(gw_body_sim_set_force(m->sim, f), "force");
    }
    logf_(m, fmi2OK, "logInfo", "simulator built: dt %g s, dof_mask %d, %zu unit(s), radiation order %zu, %zu bytes",
          r[GWB_VR_DT], m->p.dof_mask, nu, (size_t)mimo.order * (m->p.radiation_file[0] != 0), bytes);
    return fmi2OK;
}

/* ---- instantiation and life cycle ------------------------------------------------------------- */

FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                                          fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                                          fmi2Boolean visible, fmi2Boolean loggingOn)
{
    gwi_fmu_core core;
    fmu *m;
    gwb_var v;
    int i;
    (void)visible;
    if (!functions) return NULL;
    if (!gwi_fmu_instantiate_core(&core, FMU_MAGIC, GUID_STR, instanceName, fmuType, fmuGUID, fmuResourceLocation,
                                  functions, loggingOn))
        return NULL;
    m = (fmu *)functions->allocateMemory(1, sizeof *m);
    if (!m) {
        gwi_fmu_log(&core, fmi2Error, "logError", "fmi2Instantiate: out of memory");
        return NULL;
    }
    memset(m, 0, sizeof *m);
    m->core = core;
    for (i = 0; gwb_real_var(i, &v); ++i) {
        m->kind[v.vr] = v.causality;
        m->defaults[v.vr] = v.start;
    }
    defaults(m);
    logf_(m, fmi2OK, "logInfo", "instantiated (gyrowec %s, resources \"%s\")", gw_version_string(), m->core.resources);
    return m;
}

FMI2_EXPORT void fmi2FreeInstance(fmi2Component c)
{
    fmu *m = get(c);
    if (!m) return;
    free_sim(m);
    m->core.magic = 0;
    m->core.cb.freeMemory(m);
}

FMI2_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                                           const fmi2String categories[])
{
    fmu *m = get(c);
    if (!m) return fmi2Error;
    return gwi_fmu_set_debug_logging(&m->core, loggingOn, nCategories, categories);
}

FMI2_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                                           fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    fmu *m = get(c);
    (void)toleranceDefined;
    (void)tolerance;
    if (!m) return fmi2Error;
    return gwi_fmu_setup_experiment(&m->core, startTime, stopTimeDefined, stopTime);
}

FMI2_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    fmu *m = get(c);
    if (!m) return fmi2Error;
    if (m->core.state != GWI_ST_INSTANTIATED) return wrong_state(m, "fmi2EnterInitializationMode");
    m->core.state = GWI_ST_INIT;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    fmu *m = get(c);
    if (!m) return fmi2Error;
    if (m->core.state != GWI_ST_INIT) return wrong_state(m, "fmi2ExitInitializationMode");
    if (build_sim(m) != fmi2OK) return fmi2Error;
    m->core.state = GWI_ST_STEP;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component c)
{
    fmu *m = get(c);
    if (!m) return fmi2Error;
    if (m->core.state != GWI_ST_STEP && m->core.state != GWI_ST_INIT && m->core.state != GWI_ST_ERROR)
        return wrong_state(m, "fmi2Terminate");
    m->core.state = GWI_ST_TERMINATED;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component c)
{
    fmu *m = get(c);
    if (!m) return fmi2Error;
    free_sim(m);
    defaults(m);
    m->core.start_time = 0;
    m->core.state = GWI_ST_INSTANTIATED;
    return fmi2OK;
}

/* ---- getters and setters ------------------------------------------------------------------------ */

static char kind_of(const fmu *m, fmi2ValueReference vr) { return vr < GWB_NREAL ? m->kind[vr] : 0; }

/* Output value of reference vr from a gw_body_sim_sample row of every channel. */
static double output_of(const fmu *m, const gw_real *row, fmi2ValueReference vr)
{
    size_t nu = (size_t)m->p.n_units;
    if (vr >= GWB_VR_X && vr < GWB_VR_X + 6) return row[1 + (vr - GWB_VR_X)];
    if (vr >= GWB_VR_V && vr < GWB_VR_V + 6) return row[7 + (vr - GWB_VR_V)];
    if (vr >= GWB_VR_ENERGY && vr < GWB_VR_ENERGY + GWB_NENERGY) return row[13 + 9 * nu + (vr - GWB_VR_ENERGY)];
    {
        size_t u = (vr - 1000u) / 100u, o = (vr - 1000u) % 100u;
        if (u >= nu) return 0.0; /* unit not fitted */
        switch (o) {
        case GWB_UO_PREC: return row[13 + u];
        case GWB_UO_PREC_RATE: return row[13 + nu + u];
        case GWB_UO_SPIN_RATE: return row[13 + 2 * nu + u];
        case GWB_UO_PTO_TORQUE: return row[13 + 3 * nu + u];
        case GWB_UO_PTO_POWER: return row[13 + 4 * nu + u];
        case GWB_UO_MOTOR: return row[13 + 5 * nu + u];
        default: return row[13 + 6 * nu + 3 * u + (o - GWB_UO_MOMENT)];
        }
    }
}

FMI2_EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    fmu *m = get(c);
    gw_real row[MAX_ROW];
    int have_row = 0;
    size_t i;
    if (!m) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return FAIL(m, "fmi2GetReal: NULL arrays");
    for (i = 0; i < nvr; ++i) {
        char k = kind_of(m, vr[i]);
        if (!k) return FAIL(m, "fmi2GetReal: unknown value reference %u", vr[i]);
        if (k == 'O' && m->core.state == GWI_ST_INSTANTIATED)
            return FAIL(m, "fmi2GetReal: output %u not available before fmi2EnterInitializationMode", vr[i]);
        /* initialisation mode: the initial outputs of a provisional simulator,
         * rebuilt by fmi2ExitInitializationMode */
        if (k == 'O' && !m->sim && build_sim(m) != fmi2OK) return fmi2Error;
    }
    for (i = 0; i < nvr; ++i) {
        if (kind_of(m, vr[i]) == 'O') {
            if (!have_row) {
                gw_status st = gw_body_sim_sample(m->sim, GW_BODY_MASK_ALL, row);
                if (st != GW_OK) return FAIL(m, "outputs: %s", gw_status_name(st));
                have_row = 1;
            }
            value[i] = output_of(m, row, vr[i]);
        } else {
            value[i] = m->p.real[vr[i]];
        }
    }
    return fmi2OK;
}

static fmi2Status push_force(fmu *m)
{
    gw_real f[6];
    int i;
    gw_status st;
    for (i = 0; i < 6; ++i) f[i] = (gw_real)m->p.real[GWB_VR_FORCE + (unsigned)i];
    st = gw_body_sim_set_force(m->sim, f);
    if (st != GW_OK) return FAIL(m, "force: %s (%s)", gw_status_name(st), gw_strerror(st));
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                   const fmi2Real value[])
{
    fmu *m = get(c);
    size_t i;
    if (!m) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return FAIL(m, "fmi2SetReal: NULL arrays");
    if (m->core.state == GWI_ST_TERMINATED || m->core.state == GWI_ST_ERROR) return wrong_state(m, "fmi2SetReal");
    for (i = 0; i < nvr; ++i) {
        char k = kind_of(m, vr[i]);
        if (!k) return FAIL(m, "fmi2SetReal: unknown value reference %u", vr[i]);
        if (k == 'O') return FAIL(m, "fmi2SetReal: reference %u is an output", vr[i]);
        if (k == 'P' && !params_writable(m))
            return FAIL(m, "fmi2SetReal: parameter %u is fixed after fmi2ExitInitializationMode", vr[i]);
        if (!isfinite(value[i])) return FAIL(m, "fmi2SetReal: reference %u = %g is not finite", vr[i], value[i]);
    }
    for (i = 0; i < nvr; ++i) {
        m->p.real[vr[i]] = value[i];
        if (kind_of(m, vr[i]) == 'P') free_sim(m); /* a provisional simulator of initialisation mode */
    }
    return m->sim ? push_force(m) : fmi2OK;
}

/* Integer references: 0 dof_mask, 1 n_units, 10+u gyro_model, 20+u gyro_spin_mode; NULL if unknown. */
static int *int_slot(fmu *m, fmi2ValueReference vr, int *lo, int *hi)
{
    if (vr == 0) return *lo = 1, *hi = 63, &m->p.dof_mask;
    if (vr == 1) return *lo = 0, *hi = GW_MAX_UNITS, &m->p.n_units;
    if (vr >= GWB_VR_INT_MODEL && vr < GWB_VR_INT_MODEL + GW_MAX_UNITS)
        return *lo = 0, *hi = 2, &m->p.model[vr - GWB_VR_INT_MODEL];
    if (vr >= GWB_VR_INT_SPIN && vr < GWB_VR_INT_SPIN + GW_MAX_UNITS)
        return *lo = 0, *hi = 1, &m->p.spin_mode[vr - GWB_VR_INT_SPIN];
    return NULL;
}

FMI2_EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      fmi2Integer value[])
{
    fmu *m = get(c);
    size_t i;
    int lo, hi;
    if (!m) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return FAIL(m, "fmi2GetInteger: NULL arrays");
    for (i = 0; i < nvr; ++i)
        if (!int_slot(m, vr[i], &lo, &hi)) return FAIL(m, "fmi2GetInteger: unknown value reference %u", vr[i]);
    for (i = 0; i < nvr; ++i) value[i] = *int_slot(m, vr[i], &lo, &hi);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      const fmi2Integer value[])
{
    fmu *m = get(c);
    size_t i;
    int lo, hi;
    if (!m) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return FAIL(m, "fmi2SetInteger: NULL arrays");
    if (!params_writable(m)) return wrong_state(m, "fmi2SetInteger (parameters)");
    for (i = 0; i < nvr; ++i) {
        if (!int_slot(m, vr[i], &lo, &hi)) return FAIL(m, "fmi2SetInteger: unknown value reference %u", vr[i]);
        if (value[i] < lo || value[i] > hi)
            return FAIL(m, "fmi2SetInteger: value %d of reference %u out of %d..%d", value[i], vr[i], lo, hi);
    }
    for (i = 0; i < nvr; ++i) *int_slot(m, vr[i], &lo, &hi) = value[i];
    free_sim(m);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      fmi2Boolean value[])
{
    fmu *m = get(c);
    (void)value;
    if (!m) return fmi2Error;
    if (nvr > 0) return FAIL(m, "fmi2GetBoolean: %s has no Boolean variables (reference %u)", MODEL, vr ? vr[0] : 0u);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      const fmi2Boolean value[])
{
    fmu *m = get(c);
    (void)value;
    if (!m) return fmi2Error;
    if (nvr > 0) return FAIL(m, "fmi2SetBoolean: %s has no Boolean variables (reference %u)", MODEL, vr ? vr[0] : 0u);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                     fmi2String value[])
{
    fmu *m = get(c);
    size_t i;
    if (!m) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return FAIL(m, "fmi2GetString: NULL arrays");
    for (i = 0; i < nvr; ++i)
        if (vr[i] != 0) return FAIL(m, "fmi2GetString: unknown value reference %u", vr[i]);
    for (i = 0; i < nvr; ++i) value[i] = m->p.radiation_file;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                     const fmi2String value[])
{
    fmu *m = get(c);
    size_t i;
    if (!m) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return FAIL(m, "fmi2SetString: NULL arrays");
    if (!params_writable(m)) return wrong_state(m, "fmi2SetString (parameters)");
    for (i = 0; i < nvr; ++i) {
        if (vr[i] != 0) return FAIL(m, "fmi2SetString: unknown value reference %u", vr[i]);
        if (!value[i] || strlen(value[i]) >= sizeof m->p.radiation_file)
            return FAIL(m, "fmi2SetString: radiation_file NULL or too long");
    }
    for (i = 0; i < nvr; ++i) snprintf(m->p.radiation_file, sizeof m->p.radiation_file, "%s", value[i]);
    free_sim(m);
    return fmi2OK;
}

/* ---- stepping ------------------------------------------------------------------------------------- */

static double fmu_time(const fmu *m)
{
    gw_real t = 0;
    if (m->sim) (void)gw_body_sim_sample(m->sim, GW_BODY_MASK(GW_BODY_CH_T), &t);
    return m->core.start_time + (double)t;
}

FMI2_EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                                  fmi2Real communicationStepSize, fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    fmu *m = get(c);
    size_t n = 0;
    gw_status st;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!m) return fmi2Error;
    if (gwi_fmu_step_count(&m->core, fmu_time(m), m->p.real[GWB_VR_DT], currentCommunicationPoint,
                           communicationStepSize, &n) != fmi2OK)
        return fmi2Error;
    if (push_force(m) != fmi2OK) return fmi2Error;
    st = gw_body_sim_step(m->sim, n);
    if (st != GW_OK) {
        m->core.state = GWI_ST_ERROR;
        return FAIL(m, "fmi2DoStep: gw_body_sim_step failed at t = %g: %s (%s); restore a saved FMU state or reset",
                    fmu_time(m), gw_status_name(st), gw_strerror(st));
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2CancelStep(fmi2Component c)
{
    fmu *m = get(c);
    if (!m) return fmi2Error;
    return FAIL(m, "fmi2CancelStep: steps are synchronous (canRunAsynchronuously = false)");
}

FMI2_EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                                   const fmi2Integer order[], const fmi2Real value[])
{
    fmu *m = get(c);
    (void)vr, (void)nvr, (void)order, (void)value;
    if (!m) return fmi2Error;
    return FAIL(m, "fmi2SetRealInputDerivatives: not supported (canInterpolateInputs = false)");
}

FMI2_EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                                    const fmi2Integer order[], fmi2Real value[])
{
    fmu *m = get(c);
    (void)vr, (void)nvr, (void)order, (void)value;
    if (!m) return fmi2Error;
    return FAIL(m, "fmi2GetRealOutputDerivatives: not supported (maxOutputDerivativeOrder = 0)");
}

FMI2_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                                    size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                                    size_t nKnown, const fmi2Real dvKnown[], fmi2Real dvUnknown[])
{
    fmu *m = get(c);
    (void)vUnknown_ref, (void)nUnknown, (void)vKnown_ref, (void)nKnown, (void)dvKnown, (void)dvUnknown;
    if (!m) return fmi2Error;
    return FAIL(m, "fmi2GetDirectionalDerivative: not provided");
}

FMI2_EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    (void)s;
    if (!get(c) || !value) return fmi2Error;
    return fmi2Discard;
}

FMI2_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    fmu *m = get(c);
    if (!m || !value) return fmi2Error;
    if (s != fmi2LastSuccessfulTime) return fmi2Discard;
    *value = fmu_time(m);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    (void)s;
    if (!get(c) || !value) return fmi2Error;
    return fmi2Discard;
}

FMI2_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    if (!get(c) || !value) return fmi2Error;
    if (s != fmi2Terminated) return fmi2Discard;
    *value = fmi2False;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    (void)s;
    if (!get(c) || !value) return fmi2Error;
    return fmi2Discard;
}

/* ---- FMU state: header (fmu_common.h) + gw_body_sim_save_state bytes; the
 * forces are not in the header words (6 of them): they follow the header. */

#define FORCE_BYTES (6 * sizeof(double))

static fmi2Status state_bytes(fmu *m, size_t *total)
{
    size_t n = 0;
    gw_status st;
    if (!m->sim) return FAIL(m, "FMU state: no simulator yet (call fmi2ExitInitializationMode first)");
    st = gw_body_sim_state_size(m->sim, &n);
    if (st != GW_OK) return FAIL(m, "gw_body_sim_state_size: %s", gw_status_name(st));
    *total = GWI_STATE_HEADER + FORCE_BYTES + n;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    fmu *m = get(c);
    gwi_fmu_state *s;
    size_t total = 0;
    gw_status st;
    const double words[3] = {0, 0, 0};
    if (!m) return fmi2Error;
    if (!FMUstate) return FAIL(m, "fmi2GetFMUstate: NULL");
    if (m->core.state == GWI_ST_INSTANTIATED) return wrong_state(m, "fmi2GetFMUstate");
    if (state_bytes(m, &total) != fmi2OK) return fmi2Error;
    s = gwi_fmu_state_get(&m->core, FMUstate, total, "fmi2GetFMUstate");
    if (!s) return fmi2Error;
    st = gw_body_sim_save_state(m->sim, s->data + GWI_STATE_HEADER + FORCE_BYTES,
                                total - GWI_STATE_HEADER - FORCE_BYTES);
    if (st != GW_OK) {
        gwi_fmu_state_drop(&m->core, FMUstate, s);
        return FAIL(m, "gw_body_sim_save_state: %s (%s)", gw_status_name(st), gw_strerror(st));
    }
    gwi_fmu_state_header(s, total, m->core.start_time, words);
    memcpy(s->data + GWI_STATE_HEADER, &m->p.real[GWB_VR_FORCE], FORCE_BYTES);
    *FMUstate = s;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate)
{
    fmu *m = get(c);
    const gwi_fmu_state *s = (const gwi_fmu_state *)FMUstate;
    size_t total = 0;
    double words[3], f[6];
    gw_status st;
    int i;
    if (!m) return fmi2Error;
    if (!s || s->magic != GWI_STATE_MAGIC) return FAIL(m, "fmi2SetFMUstate: not an FMU state of %s", MODEL);
    if (m->core.state == GWI_ST_INSTANTIATED) return wrong_state(m, "fmi2SetFMUstate");
    if (state_bytes(m, &total) != fmi2OK) return fmi2Error;
    if (gwi_fmu_state_check(&m->core, FMUstate, total, words, MODEL) != fmi2OK) return fmi2Error;
    memcpy(f, s->data + GWI_STATE_HEADER, FORCE_BYTES);
    for (i = 0; i < 6; ++i)
        if (!isfinite(f[i])) return FAIL(m, "fmi2SetFMUstate: corrupt state (inputs)");
    st = gw_body_sim_restore_state(m->sim, s->data + GWI_STATE_HEADER + FORCE_BYTES,
                                   total - GWI_STATE_HEADER - FORCE_BYTES);
    if (st != GW_OK)
        return FAIL(m, "fmi2SetFMUstate: gw_body_sim_restore_state: %s (%s)%s", gw_status_name(st), gw_strerror(st),
                    st == GW_EINVAL ? ": the state was saved by an FMU with other parameters" : "");
    memcpy(&m->p.real[GWB_VR_FORCE], f, FORCE_BYTES);
    (void)push_force(m);
    if (m->core.state == GWI_ST_ERROR) m->core.state = GWI_ST_STEP;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    fmu *m = get(c);
    if (!m) return fmi2Error;
    return gwi_fmu_free_state(&m->core, FMUstate, MODEL);
}

FMI2_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size)
{
    fmu *m = get(c);
    if (!m) return fmi2Error;
    return gwi_fmu_serialized_size(&m->core, FMUstate, size);
}

FMI2_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[],
                                             size_t size)
{
    fmu *m = get(c);
    if (!m) return fmi2Error;
    return gwi_fmu_serialize(&m->core, FMUstate, serializedState, size);
}

FMI2_EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                               fmi2FMUstate *FMUstate)
{
    fmu *m = get(c);
    if (!m) return fmi2Error;
    return gwi_fmu_deserialize(&m->core, serializedState, size, FMUstate, MODEL);
}
