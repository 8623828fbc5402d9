/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gyrowec_gyro_wec.fmu: an FMI 2.0 co-simulation FMU of the pitch-only
 * vehicle (hull + gyro + PTO, gw_sim), built on the public gyrowec API and
 * the state save/restore of sim_io.h. Variables: fmu_vars.h. Only the fmi2*
 * functions are exported (fmu.map); gyrowec's runtime tier is linked in.
 *
 * Life cycle: instantiated -> (fmi2SetupExperiment) -> initialisation mode
 * -> (fmi2ExitInitializationMode builds the simulator) -> step mode ->
 * terminated; fmi2Reset goes back to instantiated with the start values.
 * Calls in the wrong state, unknown value references, non-finite or invalid
 * values return fmi2Error with a message to the logger and change nothing.
 * A step that makes the state non-finite puts the FMU in the error state,
 * left by fmi2SetFMUstate (a saved good state) or fmi2Reset.
 *
 * The internal step is the parameter dt; a communication step must be an
 * integer multiple of it (relative tolerance 1e-9), and the inputs are held
 * over it (zero-order hold). Internal excitation: M(t) = A cos(w t + phase)
 * with the FMU time t (startTime of fmi2SetupExperiment included).
 */
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gyrowec/gyrowec.h>

#define GW_FMI2_FUNCTIONS
#include "fmi2_api.h"
#include "fmu_common.h"
#include "fmu_vars.h"

#define GUID_STR GW_FMU_GUID
#define FMU_MAGIC 0x67774d55u   /* "gwMU" */
#define NREAL 100               /* scalar Real references 0..99 */
#define STATE_HEADER GWI_STATE_HEADER

enum { ST_INSTANTIATED = GWI_ST_INSTANTIATED, ST_INIT = GWI_ST_INIT, ST_STEP = GWI_ST_STEP,
       ST_TERMINATED = GWI_ST_TERMINATED, ST_ERROR = GWI_ST_ERROR };

enum { VR_DT = 0, VR_HULL_I, VR_HULL_AINF, VR_HULL_G, VR_HULL_BV, VR_J, VR_I, VR_IGX, VR_IGY, VR_IGZ, VR_SPIN,
       VR_LIMIT, VR_STOP_K, VR_STOP_B, VR_PTO_K, VR_PTO_C, VR_PTO_TMAX, VR_ETA_G, VR_ETA_M, VR_BEAR_V,
       VR_BEAR_C, VR_COUL_W, VR_WAVE_A, VR_WAVE_W, VR_WAVE_P, VR_PITCH0, VR_PITCH_RATE0, VR_PREC0,
       VR_PREC_RATE0, VR_IN_MOMENT = 50, VR_IN_TORQUE = 51, VR_OUT_FIRST = 60, VR_OUT_LAST = 69 };

typedef struct params {
    double real[NREAL];
    double rad_a[GW_FMU_RAD_MAX * GW_FMU_RAD_MAX], rad_b[GW_FMU_RAD_MAX], rad_c[GW_FMU_RAD_MAX];
    int order, model, spin_mode, with_gyro;
    char radiation_file[256];
} params;

typedef struct fmu {
    gwi_fmu_core core; /* magic, callbacks, name, resources, logging, state, start time */
    params p;
    gw_sim *sim;
    void *sim_mem; /* raw block from allocateMemory */
    const char *str_out[1];
} fmu;

/* ---- defaults and kinds ----------------------------------------------------- */

static const char real_kind[NREAL] = {
#define KIND_(vr, name, caus, start, unit, desc) [vr] = #caus[0],
    GW_FMU_REAL_TABLE(KIND_)
#undef KIND_
};
static const char *const real_name[NREAL] = {
#define NAME_(vr, name, caus, start, unit, desc) [vr] = #name,
    GW_FMU_REAL_TABLE(NAME_)
#undef NAME_
};

static void defaults(params *p)
{
    memset(p, 0, sizeof *p);
#define START_(vr, name, caus, start, unit, desc) p->real[vr] = (start);
    GW_FMU_REAL_TABLE(START_)
#undef START_
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) p->rad_a[GW_FMU_RAD_MAX * i + j] = gw_fmu_paper_a[4 * i + j];
        p->rad_b[i] = gw_fmu_paper_b[i];
        p->rad_c[i] = gw_fmu_paper_c[i];
    }
#define ISTART_(vr, name, start, desc) ints[vr] = (start);
    {
        int ints[3];
        GW_FMU_INTEGER_TABLE(ISTART_)
        p->order = ints[0];
        p->model = ints[1];
        p->spin_mode = ints[2];
    }
#undef ISTART_
#define BSTART_(vr, name, start, desc) p->with_gyro = (start);
    GW_FMU_BOOLEAN_TABLE(BSTART_)
#undef BSTART_
#define SSTART_(vr, name, start, desc) snprintf(p->radiation_file, sizeof p->radiation_file, "%s", start);
    GW_FMU_STRING_TABLE(SSTART_)
#undef SSTART_
}

/* ---- logging (fmu_common.c) ------------------------------------------------------ */

#define logf_(m, ...) gwi_fmu_log(&(m)->core, __VA_ARGS__)
#define FAIL(m, ...) GWI_FAIL(&(m)->core, __VA_ARGS__)

static fmu *get(fmi2Component c)
{
    fmu *m = (fmu *)c;
    return (m && m->core.magic == FMU_MAGIC) ? m : NULL;
}

/* ---- version ------------------------------------------------------------------ */

FMI2_EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
FMI2_EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

/* ---- resources and the radiation CSV ------------------------------------------------ */

/* Radiation CSV: '#' comments and blank lines ignored; then a line with the
 * order n, n lines of A (n values each), one line of B, one line of C. */
static fmi2Status read_radiation_csv(fmu *m, gw_radiation *r)
{
    char path[1400], line[4096];
    FILE *f;
    int row = -1, lineno = 0;
    size_t n = 0;
    if (!m->core.resources[0]) return FAIL(m, "radiation_file \"%s\": the FMU has no resource location", m->p.radiation_file);
    if (strchr(m->p.radiation_file, '/') || strstr(m->p.radiation_file, ".."))
        return FAIL(m, "radiation_file \"%s\": give a file name inside resources/", m->p.radiation_file);
    snprintf(path, sizeof path, "%s/%s", m->core.resources, m->p.radiation_file);
    f = fopen(path, "r");
    if (!f) return FAIL(m, "radiation_file: cannot open %s", path);
    memset(r, 0, sizeof *r);
    while (fgets(line, sizeof line, f)) {
        char *p = line;
        double v;
        size_t k = 0;
        int got;
        ++lineno;
        while (*p == ' ' || *p == '\t') ++p;
        if (*p == '#' || *p == '\n' || *p == '\r' || *p == 0) continue;
        if (row == -1) {
            double extra;
            got = gwi_fmu_next_number(&p, &v);
            if (got != 1 || !(v >= 0) || v > GW_MAX_RAD_ORDER || v != floor(v) || gwi_fmu_next_number(&p, &extra) != 0) {
                fclose(f);
                return FAIL(m, "%s:%d: expected the order (an integer 0..%d)", path, lineno, GW_MAX_RAD_ORDER);
            }
            n = (size_t)v;
            r->order = n;
            row = 0;
            continue;
        }
        if ((size_t)row >= n + 2) {
            fclose(f);
            return FAIL(m, "%s:%d: more rows than order %zu needs (A, B, C)", path, lineno, n);
        }
        while ((got = gwi_fmu_next_number(&p, &v)) == 1) {
            if (k >= n || !isfinite(v)) {
                fclose(f);
                return FAIL(m, "%s:%d: expected %zu finite values", path, lineno, n);
            }
            if ((size_t)row < n) r->a[(size_t)row * n + k] = (gw_real)v;
            else if ((size_t)row == n) r->b[k] = (gw_real)v;
            else r->c[k] = (gw_real)v;
            ++k;
        }
        if (got < 0 || k != n) {
            fclose(f);
            return FAIL(m, "%s:%d: expected %zu values", path, lineno, n);
        }
        ++row;
    }
    fclose(f);
    if (row == -1 || (size_t)row != n + 2)
        return FAIL(m, "%s: incomplete (order, then %zu rows of A, B and C)", path, n);
    return fmi2OK;
}

/* ---- building the simulator ------------------------------------------------------------ */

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
            return FAIL(m, "%s: %s (%s)", what, gw_status_name(st_), gw_strerror(st_));               \
        }                                                                                            \
    } while (0)

static fmi2Status build_sim(fmu *m)
{
    const double *r = m->p.real;
    gw_sim_params sp;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_pto_params pto;
    gw_wave_component wc;
    gw_wave wave = {0, &wc};
    size_t bytes = 0, i, j;
    unsigned char *raw;
    free_sim(m);
    gw_sim_params_init(&sp);
    sp.dt = r[VR_DT];
    sp.pitch0 = r[VR_PITCH0];
    sp.pitch_rate0 = r[VR_PITCH_RATE0];
    sp.precession0 = r[VR_PREC0];
    sp.precession_rate0 = r[VR_PREC_RATE0];
    gw_hull_params_init(&hull);
    hull.inertia = r[VR_HULL_I];
    hull.a_inf = r[VR_HULL_AINF];
    hull.restoring = r[VR_HULL_G];
    hull.linear_damping = r[VR_HULL_BV];
    if (m->p.radiation_file[0]) {
        if (read_radiation_csv(m, &hull.radiation) != fmi2OK) return fmi2Error;
    } else {
        size_t n;
        if (m->p.order < 0 || m->p.order > GW_FMU_RAD_MAX)
            return FAIL(m, "radiation_order %d: must be 0..%d", m->p.order, GW_FMU_RAD_MAX);
        n = (size_t)m->p.order;
        hull.radiation.order = n;
        for (i = 0; i < n; ++i) {
            for (j = 0; j < n; ++j) hull.radiation.a[i * n + j] = m->p.rad_a[GW_FMU_RAD_MAX * i + j];
            hull.radiation.b[i] = m->p.rad_b[i];
            hull.radiation.c[i] = m->p.rad_c[i];
        }
    }
    CHECK_GW(gw_hull_params_check(&hull), "hull parameters (hull_*, radiation_*)");
    gw_gyro_params_init(&gyro);
    gyro.spin_inertia = r[VR_J];
    gyro.transverse_inertia = r[VR_I];
    gyro.gimbal_inertia[0] = r[VR_IGX];
    gyro.gimbal_inertia[1] = r[VR_IGY];
    gyro.gimbal_inertia[2] = r[VR_IGZ];
    gyro.spin_speed = r[VR_SPIN];
    gyro.precession_limit = r[VR_LIMIT] == 0.0 ? (gw_real)INFINITY : r[VR_LIMIT];
    if (m->p.model < 0 || m->p.model > 2) return FAIL(m, "gyro_model %d: must be 0, 1 or 2", m->p.model);
    if (m->p.spin_mode < 0 || m->p.spin_mode > 1)
        return FAIL(m, "gyro_spin_mode %d: must be 0 or 1", m->p.spin_mode);
    gyro.model = (gw_gyro_model)m->p.model;
    gyro.spin_mode = (gw_spin_mode)m->p.spin_mode;
    gw_pto_params_init(&pto);
    pto.stiffness = r[VR_PTO_K];
    pto.damping = r[VR_PTO_C];
    pto.torque_max = r[VR_PTO_TMAX] == 0.0 ? (gw_real)INFINITY : r[VR_PTO_TMAX];
    if (m->p.with_gyro) {
        CHECK_GW(gw_gyro_params_check(&gyro), "gyro parameters (gyro_*)");
        CHECK_GW(gw_pto_params_check(&pto), "PTO parameters (pto_*)");
    }
    if (r[VR_WAVE_A] != 0.0) {
        wc.amplitude = r[VR_WAVE_A];
        wc.omega = r[VR_WAVE_W];
        /* FMU time t = start + simulator time */
        wc.phase = r[VR_WAVE_P] + r[VR_WAVE_W] * m->core.start_time;
        wave.n = 1;
        CHECK_GW(gw_wave_check(&wave), "internal excitation (wave_*)");
    }
    CHECK_GW(gw_sim_workspace_size(&sp, &hull, m->p.with_gyro ? &gyro : NULL, m->p.with_gyro ? &pto : NULL,
                                   &wave, &bytes),
             "simulation parameters (dt, *_start)");
    raw = (unsigned char *)m->core.cb.allocateMemory(bytes + GW_SIM_ALIGN, 1);
    if (!raw) return FAIL(m, "out of memory (%zu bytes)", bytes + GW_SIM_ALIGN);
    m->sim_mem = raw;
    {
        unsigned char *al = raw + ((GW_SIM_ALIGN - ((uintptr_t)raw % GW_SIM_ALIGN)) % GW_SIM_ALIGN);
        CHECK_GW(gw_sim_init_static(&sp, &hull, m->p.with_gyro ? &gyro : NULL, m->p.with_gyro ? &pto : NULL,
                                    &wave, al, bytes, &m->sim),
                 "gw_sim_init_static");
    }
    if (m->p.with_gyro) {
        gw_sim_loss_params loss;
        gw_real k0 = 0;
        gw_sim_loss_params_init(&loss);
        loss.generator_efficiency = r[VR_ETA_G];
        loss.motor_efficiency = r[VR_ETA_M];
        loss.bearing_viscous = r[VR_BEAR_V];
        loss.bearing_coulomb = r[VR_BEAR_C];
        loss.coulomb_smoothing = r[VR_COUL_W];
        CHECK_GW(gw_sim_set_losses(m->sim, &loss), "losses (generator_efficiency, motor_efficiency, bearing_*)");
        CHECK_GW(gw_sim_get_endstop(m->sim, &k0, NULL, NULL, NULL), "gw_sim_get_endstop");
        CHECK_GW(gw_sim_set_endstop(m->sim, r[VR_STOP_K] != 0.0 ? r[VR_STOP_K] : k0, r[VR_STOP_B]),
                 "end stop (endstop_stiffness, endstop_damping)");
        CHECK_GW(gw_sim_set_pto_torque(m->sim, r[VR_IN_TORQUE]), "pto_torque_command");
    }
    CHECK_GW(gw_sim_set_moment(m->sim, r[VR_IN_MOMENT]), "excitation_moment");
    logf_(m, fmi2OK, "logInfo", "simulator built: dt %g s, radiation order %zu, %s, wave %g N m at %g rad/s",
          r[VR_DT], (size_t)hull.radiation.order, m->p.with_gyro ? "with gyro" : "hull alone", r[VR_WAVE_A],
          r[VR_WAVE_W]);
    return fmi2OK;
}

/* ---- instantiation ---------------------------------------------------------------------- */

FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                                          fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                                          fmi2Boolean visible, fmi2Boolean loggingOn)
{
    gwi_fmu_core core;
    fmu *m;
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
    defaults(&m->p);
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

/* ---- initialisation and termination ------------------------------------------------------- */

static fmi2Status wrong_state(fmu *m, const char *fn)
{
    return gwi_fmu_wrong_state(&m->core, fn);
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
    if (m->core.state != ST_INSTANTIATED) return wrong_state(m, "fmi2EnterInitializationMode");
    m->core.state = ST_INIT;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    fmu *m = get(c);
    if (!m) return fmi2Error;
    if (m->core.state != ST_INIT) return wrong_state(m, "fmi2ExitInitializationMode");
    if (!m->sim && build_sim(m) != fmi2OK) return fmi2Error;
    m->core.state = ST_STEP;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component c)
{
    fmu *m = get(c);
    if (!m) return fmi2Error;
    if (m->core.state != ST_STEP && m->core.state != ST_INIT && m->core.state != ST_ERROR) return wrong_state(m, "fmi2Terminate");
    m->core.state = ST_TERMINATED;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component c)
{
    fmu *m = get(c);
    if (!m) return fmi2Error;
    free_sim(m);
    defaults(&m->p);
    m->core.start_time = 0;
    m->core.state = ST_INSTANTIATED;
    return fmi2OK;
}

/* ---- getters and setters ------------------------------------------------------------------- */

/* kind of a Real reference: 'P', 'I', 'O', 'R' (radiation parameter) or 0 */
static char kind_of(fmi2ValueReference vr, double **slot, params *p)
{
    if (vr < NREAL && real_kind[vr]) {
        if (slot) *slot = &p->real[vr];
        return real_kind[vr];
    }
    if (vr >= GW_FMU_VR_RAD_A && vr < GW_FMU_VR_RAD_A + GW_FMU_RAD_MAX * GW_FMU_RAD_MAX) {
        if (slot) *slot = &p->rad_a[vr - GW_FMU_VR_RAD_A];
        return 'R';
    }
    if (vr >= GW_FMU_VR_RAD_B && vr < GW_FMU_VR_RAD_B + GW_FMU_RAD_MAX) {
        if (slot) *slot = &p->rad_b[vr - GW_FMU_VR_RAD_B];
        return 'R';
    }
    if (vr >= GW_FMU_VR_RAD_C && vr < GW_FMU_VR_RAD_C + GW_FMU_RAD_MAX) {
        if (slot) *slot = &p->rad_c[vr - GW_FMU_VR_RAD_C];
        return 'R';
    }
    return 0;
}

static const char *vr_name(fmi2ValueReference vr)
{
    return (vr < NREAL && real_name[vr]) ? real_name[vr] : "radiation coefficient";
}

/* parameters may change until the simulator is built */
static int params_writable(const fmu *m) { return m->core.state == ST_INSTANTIATED || m->core.state == ST_INIT; }

static fmi2Status outputs(fmu *m, double out[VR_OUT_LAST - VR_OUT_FIRST + 1])
{
    /* one gw_sim_sample call (no output structs: immune to their layout) */
    gw_real v[11];
    const unsigned long mask = GW_SIM_MASK(GW_SIM_CH_T) | GW_SIM_MASK(GW_SIM_CH_PITCH) |
                               GW_SIM_MASK(GW_SIM_CH_PITCH_RATE) | GW_SIM_MASK(GW_SIM_CH_PRECESSION) |
                               GW_SIM_MASK(GW_SIM_CH_PRECESSION_RATE) | GW_SIM_MASK(GW_SIM_CH_SPIN_SPEED) |
                               GW_SIM_MASK(GW_SIM_CH_EXCITATION_MOMENT) | GW_SIM_MASK(GW_SIM_CH_PTO_TORQUE) |
                               GW_SIM_MASK(GW_SIM_CH_PTO_POWER) | GW_SIM_MASK(GW_SIM_CH_MOTOR_TORQUE) |
                               GW_SIM_MASK(GW_SIM_CH_PTO_ENERGY);
    gw_status st;
    if (!m->sim && build_sim(m) != fmi2OK) return fmi2Error;
    st = gw_sim_sample(m->sim, mask, v);
    if (st != GW_OK) return FAIL(m, "outputs: %s", gw_status_name(st));
    /* v: t, pitch, pitch_rate, precession, precession_rate, spin, excitation, pto_torque, pto_power,
     * motor_torque, pto_energy (ascending channel order) */
    out[0] = v[1];
    out[1] = v[2];
    out[2] = v[3];
    out[3] = v[4];
    out[4] = v[8];
    out[5] = v[10];
    out[6] = v[9];
    out[7] = v[7];
    out[8] = v[6];
    out[9] = v[5];
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    fmu *m = get(c);
    double out[VR_OUT_LAST - VR_OUT_FIRST + 1];
    int have_out = 0;
    size_t i;
    if (!m) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return FAIL(m, "fmi2GetReal: NULL arrays");
    for (i = 0; i < nvr; ++i) {
        char k = kind_of(vr[i], NULL, &m->p);
        if (!k) return FAIL(m, "fmi2GetReal: unknown value reference %u", vr[i]);
        if (k == 'O' && m->core.state == ST_INSTANTIATED)
            return FAIL(m, "fmi2GetReal: output %s not available before fmi2EnterInitializationMode", vr_name(vr[i]));
    }
    for (i = 0; i < nvr; ++i) {
        double *slot = NULL;
        char k = kind_of(vr[i], &slot, &m->p);
        if (k == 'O') {
            if (!have_out) {
                if (outputs(m, out) != fmi2OK) return fmi2Error;
                have_out = 1;
            }
            value[i] = out[vr[i] - VR_OUT_FIRST];
        } else {
            value[i] = *slot;
        }
    }
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                   const fmi2Real value[])
{
    fmu *m = get(c);
    size_t i;
    if (!m) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return FAIL(m, "fmi2SetReal: NULL arrays");
    if (m->core.state == ST_TERMINATED || m->core.state == ST_ERROR) return wrong_state(m, "fmi2SetReal");
    for (i = 0; i < nvr; ++i) {
        char k = kind_of(vr[i], NULL, &m->p);
        if (!k) return FAIL(m, "fmi2SetReal: unknown value reference %u", vr[i]);
        if (k == 'O') return FAIL(m, "fmi2SetReal: %s is an output", vr_name(vr[i]));
        if ((k == 'P' || k == 'R') && !params_writable(m))
            return FAIL(m, "fmi2SetReal: parameter %s is fixed after fmi2ExitInitializationMode", vr_name(vr[i]));
        if (!isfinite(value[i])) return FAIL(m, "fmi2SetReal: %s = %g is not finite", vr_name(vr[i]), value[i]);
    }
    for (i = 0; i < nvr; ++i) {
        double *slot = NULL;
        char k = kind_of(vr[i], &slot, &m->p);
        *slot = value[i];
        if (k == 'P' || k == 'R') free_sim(m); /* rebuilt with the new value when needed */
    }
    /* inputs reach a live simulator at the next fmi2DoStep (or output query) */
    if (m->sim) {
        (void)gw_sim_set_moment(m->sim, m->p.real[VR_IN_MOMENT]);
        if (m->p.with_gyro) (void)gw_sim_set_pto_torque(m->sim, m->p.real[VR_IN_TORQUE]);
    }
    return fmi2OK;
}

static int int_vr_ok(fmi2ValueReference vr) { return vr <= 2; }

FMI2_EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      fmi2Integer value[])
{
    fmu *m = get(c);
    size_t i;
    if (!m) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return FAIL(m, "fmi2GetInteger: NULL arrays");
    for (i = 0; i < nvr; ++i)
        if (!int_vr_ok(vr[i])) return FAIL(m, "fmi2GetInteger: unknown value reference %u", vr[i]);
    for (i = 0; i < nvr; ++i) value[i] = vr[i] == 0 ? m->p.order : vr[i] == 1 ? m->p.model : m->p.spin_mode;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      const fmi2Integer value[])
{
    fmu *m = get(c);
    size_t i;
    if (!m) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return FAIL(m, "fmi2SetInteger: NULL arrays");
    if (!params_writable(m)) return wrong_state(m, "fmi2SetInteger (parameters)");
    for (i = 0; i < nvr; ++i) {
        if (!int_vr_ok(vr[i])) return FAIL(m, "fmi2SetInteger: unknown value reference %u", vr[i]);
        if ((vr[i] == 0 && (value[i] < 0 || value[i] > GW_FMU_RAD_MAX)) ||
            (vr[i] == 1 && (value[i] < 0 || value[i] > 2)) || (vr[i] == 2 && (value[i] < 0 || value[i] > 1)))
            return FAIL(m, "fmi2SetInteger: value %d out of range for reference %u", value[i], vr[i]);
    }
    for (i = 0; i < nvr; ++i) {
        if (vr[i] == 0) m->p.order = value[i];
        else if (vr[i] == 1) m->p.model = value[i];
        else m->p.spin_mode = value[i];
    }
    free_sim(m);
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      fmi2Boolean value[])
{
    fmu *m = get(c);
    size_t i;
    if (!m) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return FAIL(m, "fmi2GetBoolean: NULL arrays");
    for (i = 0; i < nvr; ++i)
        if (vr[i] != 0) return FAIL(m, "fmi2GetBoolean: unknown value reference %u", vr[i]);
    for (i = 0; i < nvr; ++i) value[i] = m->p.with_gyro ? fmi2True : fmi2False;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      const fmi2Boolean value[])
{
    fmu *m = get(c);
    size_t i;
    if (!m) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return FAIL(m, "fmi2SetBoolean: NULL arrays");
    if (!params_writable(m)) return wrong_state(m, "fmi2SetBoolean (parameters)");
    for (i = 0; i < nvr; ++i)
        if (vr[i] != 0) return FAIL(m, "fmi2SetBoolean: unknown value reference %u", vr[i]);
    for (i = 0; i < nvr; ++i) m->p.with_gyro = value[i] ? 1 : 0;
    free_sim(m);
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

/* ---- stepping ------------------------------------------------------------------------------ */

static double fmu_time(const fmu *m)
{
    gw_real t = 0;
    if (m->sim) (void)gw_sim_sample(m->sim, GW_SIM_MASK(GW_SIM_CH_T), &t);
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
    if (gwi_fmu_step_count(&m->core, fmu_time(m), m->p.real[VR_DT], currentCommunicationPoint,
                           communicationStepSize, &n) != fmi2OK)
        return fmi2Error;
    st = gw_sim_set_moment(m->sim, m->p.real[VR_IN_MOMENT]);
    if (st == GW_OK && m->p.with_gyro) st = gw_sim_set_pto_torque(m->sim, m->p.real[VR_IN_TORQUE]);
    if (st == GW_OK) st = gw_sim_step(m->sim, n);
    if (st != GW_OK) {
        m->core.state = ST_ERROR;
        return FAIL(m, "fmi2DoStep: gw_sim_step failed at t = %g: %s (%s); restore a saved FMU state or reset",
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
    fmu *m = get(c);
    (void)s;
    if (!m || !value) return fmi2Error;
    return fmi2Discard; /* no asynchronous steps: no status to report */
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

/* ---- FMU state ------------------------------------------------------------------------------
 * Serialised form (native byte order): u32 magic, u32 version (1), u64 total
 * bytes, f64 start time, f64 excitation_moment, f64 pto_torque_command,
 * u64 reserved, then gw_sim_save_state() bytes (which carry their own
 * header: fingerprint of the parameters and a checksum). */

static fmi2Status state_bytes(fmu *m, size_t *total)
{
    size_t n = 0;
    gw_status st;
    if (!m->sim) return FAIL(m, "FMU state: no simulator yet (call fmi2ExitInitializationMode first)");
    st = gw_sim_state_size(m->sim, &n);
    if (st != GW_OK) return FAIL(m, "gw_sim_state_size: %s", gw_status_name(st));
    *total = STATE_HEADER + n;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    fmu *m = get(c);
    gwi_fmu_state *s;
    size_t total = 0;
    gw_status st;
    double words[3];
    if (!m) return fmi2Error;
    if (!FMUstate) return FAIL(m, "fmi2GetFMUstate: NULL");
    if (m->core.state == ST_INSTANTIATED) return wrong_state(m, "fmi2GetFMUstate");
    if (state_bytes(m, &total) != fmi2OK) return fmi2Error;
    s = gwi_fmu_state_get(&m->core, FMUstate, total, "fmi2GetFMUstate");
    if (!s) return fmi2Error;
    st = gw_sim_save_state(m->sim, s->data + STATE_HEADER, total - STATE_HEADER);
    if (st != GW_OK) {
        gwi_fmu_state_drop(&m->core, FMUstate, s);
        return FAIL(m, "gw_sim_save_state: %s (%s)", gw_status_name(st), gw_strerror(st));
    }
    words[0] = m->p.real[VR_IN_MOMENT];
    words[1] = m->p.real[VR_IN_TORQUE];
    words[2] = 0;
    gwi_fmu_state_header(s, total, m->core.start_time, words);
    *FMUstate = s;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate)
{
    fmu *m = get(c);
    const gwi_fmu_state *s = (const gwi_fmu_state *)FMUstate;
    size_t total = 0;
    double words[3];
    gw_status st;
    if (!m) return fmi2Error;
    if (!s || s->magic != GWI_STATE_MAGIC) return FAIL(m, "fmi2SetFMUstate: not an FMU state of gyrowec_gyro_wec");
    if (m->core.state == ST_INSTANTIATED) return wrong_state(m, "fmi2SetFMUstate");
    if (state_bytes(m, &total) != fmi2OK) return fmi2Error;
    if (gwi_fmu_state_check(&m->core, FMUstate, total, words, "gyrowec_gyro_wec") != fmi2OK) return fmi2Error;
    if (!isfinite(words[0]) || !isfinite(words[1])) return FAIL(m, "fmi2SetFMUstate: corrupt state (inputs)");
    st = gw_sim_restore_state(m->sim, s->data + STATE_HEADER, total - STATE_HEADER);
    if (st != GW_OK)
        return FAIL(m, "fmi2SetFMUstate: gw_sim_restore_state: %s (%s)%s", gw_status_name(st), gw_strerror(st),
                    st == GW_EINVAL ? ": the state was saved by an FMU with other parameters" : "");
    m->p.real[VR_IN_MOMENT] = words[0];
    m->p.real[VR_IN_TORQUE] = words[1];
    if (m->core.state == ST_ERROR) m->core.state = ST_STEP;
    return fmi2OK;
}

FMI2_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    fmu *m = get(c);
    if (!m) return fmi2Error;
    return gwi_fmu_free_state(&m->core, FMUstate, "gyrowec_gyro_wec");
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
    return gwi_fmu_deserialize(&m->core, serializedState, size, FMUstate, "gyrowec_gyro_wec");
}
