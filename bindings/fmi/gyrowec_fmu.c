/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gyrowec_gyro_wec.fmu: an FMI 2.0 co-simulation FMU of the pitch-only
 * vehicle (hull + gyro + PTO, gw_sim), built on the public gyrowec API and
 * the state save/restore of sim_io.h. Variables: fmu_vars.h. The fmi2*
 * entry points other than the variable accessors are the FMU core's
 * (fmu_common.c, over the operations at the end of this file). Only the
 * fmi2* functions are exported (fmu.map); gyrowec's runtime tier is linked in.
 *
 * Life cycle: instantiated -> (fmi2SetupExperiment) -> initialisation mode
 * -> (fmi2ExitInitializationMode builds the simulator) -> step mode ->
 * terminated; fmi2Reset goes back to instantiated with the start values.
 * Calls in the wrong state, unknown value references, non-finite or invalid
 * values return fmi2Error with a message to the logger and change nothing.
 * A step that makes the state non-finite puts the FMU in the error state,
 * left by fmi2SetFMUstate (a saved good state) or fmi2Reset. FMU states:
 * fmu_common.c (every FMI state; other parameters adopted while they are
 * writable, refused once fixed).
 *
 * The internal step is the parameter dt; a communication step must be an
 * integer multiple of it (relative tolerance 1e-9), and the inputs are held
 * over it (zero-order hold). Internal excitation: M(t) = A cos(w t + phase)
 * with the FMU time t (startTime of fmi2SetupExperiment included).
 */
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gyrowec/gyrowec.h>

#define GW_FMI2_FUNCTIONS
#include "fmi2_api.h"
#include "fmu_common.h"
#include "fmu_vars.h"

#define MODEL "gyrowec_gyro_wec"
#define FMU_MAGIC 0x67774d55u   /* "gwMU" */
#define NREAL 100               /* scalar Real references 0..99 */

enum { ST_INSTANTIATED = GWI_ST_INSTANTIATED, ST_INIT = GWI_ST_INIT, ST_STEP = GWI_ST_STEP,
       ST_TERMINATED = GWI_ST_TERMINATED, ST_ERROR = GWI_ST_ERROR };

enum { VR_DT = 0, VR_HULL_I, VR_HULL_AINF, VR_HULL_G, VR_HULL_BV, VR_J, VR_I, VR_IGX, VR_IGY, VR_IGZ, VR_SPIN,
       VR_LIMIT, VR_STOP_K, VR_STOP_B, VR_PTO_K, VR_PTO_C, VR_PTO_TMAX, VR_ETA_G, VR_ETA_M, VR_BEAR_V,
       VR_BEAR_C, VR_COUL_W, VR_WAVE_A, VR_WAVE_W, VR_WAVE_P, VR_PITCH0, VR_PITCH_RATE0, VR_PREC0,
       VR_PREC_RATE0, VR_PTO_PMAX, VR_PTO_X0, VR_PTO_INV_SPAN, VR_PTO_GAIN, VR_HULL_BQ, VR_IN_MOMENT = 50, VR_IN_TORQUE = 51,
       VR_OUT_FIRST = 60, VR_OUT_DRAG_LOSS = 70, VR_OUT_LAST = 70 };
enum { NINT = 4, NBOOL = 2 };

typedef struct params {
    double real[NREAL];
    double rad_a[GW_FMU_RAD_MAX * GW_FMU_RAD_MAX], rad_b[GW_FMU_RAD_MAX], rad_c[GW_FMU_RAD_MAX];
    int order, model, spin_mode, spring; /* Integer references 0..3 */
    int with_gyro, reactive;             /* Boolean references 0..1 */
    char radiation_file[GWI_FMU_STRING_MAX];
} params;

typedef struct fmu {
    gwi_fmu_core core; /* magic, callbacks, name, resources, logging, state, start time, simulator */
    params p;
} fmu;

#define SIM(m) ((gw_sim *)(m)->core.sim)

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
        int ints[NINT], bools[NBOOL];
        GW_FMU_INTEGER_TABLE(ISTART_)
        p->order = ints[0];
        p->model = ints[1];
        p->spin_mode = ints[2];
        p->spring = ints[3];
#define BSTART_(vr, name, start, desc) bools[vr] = (start);
        GW_FMU_BOOLEAN_TABLE(BSTART_)
#undef BSTART_
        p->with_gyro = bools[0];
        p->reactive = bools[1];
    }
#undef ISTART_
#define SSTART_(vr, name, start, desc) snprintf(p->radiation_file, sizeof p->radiation_file, "%s", start);
    GW_FMU_STRING_TABLE(SSTART_)
#undef SSTART_
}

/* ---- logging (fmu_common.c) ------------------------------------------------------ */

#define logf_(m, ...) gwi_fmu_log(&(m)->core, __VA_ARGS__)
#define FAIL(m, ...) GWI_FAIL(&(m)->core, __VA_ARGS__)

static fmu *get(fmi2Component c) { return (fmu *)gwi_fmu_get(c); }

/* ---- resources and the radiation CSV ------------------------------------------------ */

/* Radiation CSV (fmu_common.h table): the order n (0..16), n rows of A (n
 * values each), one row of B, one row of C. */
static size_t rad_rows(size_t n) { return n + 2; }
static size_t rad_cols(size_t row, size_t n) { (void)row; return n; }
static int rad_begin(void *ctx, size_t n)
{
    gw_radiation *r = (gw_radiation *)ctx;
    memset(r, 0, sizeof *r);
    r->order = n;
    return 1;
}
static void rad_put(void *ctx, size_t row, size_t k, double v)
{
    gw_radiation *r = (gw_radiation *)ctx;
    size_t n = r->order;
    if (row < n) r->a[row * n + k] = (gw_real)v;
    else if (row == n) r->b[k] = (gw_real)v;
    else r->c[k] = (gw_real)v;
}

static fmi2Status read_radiation_csv(fmu *m, gw_radiation *r)
{
    const gwi_fmu_table t = {"radiation_file", "n rows of A, a row of B, a row of C", 0, GW_MAX_RAD_ORDER,
                             rad_rows, rad_cols, rad_begin, rad_put, r};
    return gwi_fmu_read_table(&m->core, m->p.radiation_file, &t);
}

/* ---- building the simulator ------------------------------------------------------------ */

static void free_sim(fmu *m) { gwi_fmu_free_sim(&m->core); }

#define CHECK_GW(call, what)                                                                         \
    do {                                                                                             \
        gw_status st_ = (call);                                                                      \
        if (st_ != GW_OK) {                                                                          \
            free_sim(m);                                                                             \
            return FAIL(m, "%s: %s (%s)", what, gw_status_name(st_), gw_strerror(st_));               \
        }                                                                                            \
    } while (0)

/* As CHECK_GW, and the runtime tier's reason for the same inputs (whycall
 * fills why_; issue 20) in the logger's message, the library's "from"
 * prefix shown as the FMU's "to" ("law." as "pto_"). */
#define CHECK_GW_WHY(call, what, whycall, from, to)                                                  \
    do {                                                                                             \
        gw_status st_ = (call);                                                                      \
        if (st_ != GW_OK) {                                                                          \
            gw_reason why_ = {"", ""};                                                               \
            char wbuf_[256];                                                                         \
            whycall;                                                                                 \
            free_sim(m);                                                                             \
            return FAIL(m, "%s: %s (%s)%s", what, gw_status_name(st_), gw_strerror(st_),             \
                        gwi_fmu_why(wbuf_, sizeof wbuf_, &why_, from, to));                          \
        }                                                                                            \
    } while (0)

/* The PTO law of the parameters (pto_*): the FMU's own conventions (0 =
 * unlimited / none) checked here with the variables' names, the rest by the
 * library's check, whose reason names the variable ("pto_damping: must be
 * >= 0 unless pto_reactive = 1"). */
static fmi2Status pto_law(fmu *m, gw_pto_law *law)
{
    const double *r = m->p.real;
    gw_status st;
    gw_pto_law_init(law);
    if (m->p.spring < 0 || m->p.spring > 1) return FAIL(m, "pto_spring %d: must be 0 (linear) or 1 (sine)", m->p.spring);
    if (r[VR_PTO_TMAX] < 0) return FAIL(m, "pto_torque_max %g: must be > 0 (0 = unlimited)", r[VR_PTO_TMAX]);
    if (r[VR_PTO_PMAX] < 0) return FAIL(m, "pto_power_max %g: must be > 0 (0 = unlimited)", r[VR_PTO_PMAX]);
    if (r[VR_PTO_X0] < 0) return FAIL(m, "pto_limit_onset %g: must be > 0 (0 = no limiting damping)", r[VR_PTO_X0]);
    if (r[VR_PTO_INV_SPAN] < 0) return FAIL(m, "pto_limit_inv_span %g: must be >= 0", r[VR_PTO_INV_SPAN]);
    if (r[VR_PTO_GAIN] < 0) return FAIL(m, "pto_limit_gain %g: must be >= 0", r[VR_PTO_GAIN]);
    law->spring = m->p.spring ? GW_PTO_SPRING_SINE : GW_PTO_SPRING_LINEAR;
    law->reactive = m->p.reactive;
    law->stiffness = r[VR_PTO_K];
    law->damping = r[VR_PTO_C];
    law->torque_max = r[VR_PTO_TMAX] == 0.0 ? (gw_real)INFINITY : r[VR_PTO_TMAX];
    law->power_max = r[VR_PTO_PMAX] == 0.0 ? (gw_real)INFINITY : r[VR_PTO_PMAX];
    law->limit_onset = r[VR_PTO_X0] == 0.0 ? (gw_real)INFINITY : r[VR_PTO_X0];
    law->limit_inv_span = r[VR_PTO_INV_SPAN];
    law->limit_gain = r[VR_PTO_GAIN];
    st = gw_pto_law_check(law);
    if (st != GW_OK) {
        gw_reason why = {"", ""};
        char buf[256];
        (void)gw_pto_law_check_reason(law, &why);
        return FAIL(m, "PTO law (pto_stiffness, pto_damping, pto_torque_max, pto_power_max, pto_limit_*): %s (%s)%s",
                    gw_status_name(st), gw_strerror(st), gwi_fmu_why(buf, sizeof buf, &why, "law.", "pto_"));
    }
    return fmi2OK;
}

static fmi2Status build_sim(fmu *m)
{
    const double *r = m->p.real;
    gw_sim_params sp;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_pto_params pto;
    gw_pto_law law;
    gw_wave_component wc;
    gw_wave wave = {0, &wc};
    size_t bytes = 0, i, j;
    void *al;
    free_sim(m);
    gw_pto_law_init(&law);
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
    CHECK_GW_WHY(gw_hull_params_check(&hull), "hull parameters (hull_*, radiation_*)",
                 GWI_FMU_SIM_WHY(gw_hull_params_check_reason(&hull, &why_)), "hull.", "hull.");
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
    /* the simulator is created with the law's k and torque limit; the law
     * itself (spring, reactive damping, ratings, limiting) is told after */
    pto.damping = r[VR_PTO_C] < 0 ? 0.0 : r[VR_PTO_C];
    pto.torque_max = r[VR_PTO_TMAX] == 0.0 ? (gw_real)INFINITY : r[VR_PTO_TMAX];
    if (m->p.with_gyro) {
        CHECK_GW_WHY(gw_gyro_params_check(&gyro), "gyro parameters (gyro_*)",
                     GWI_FMU_SIM_WHY(gw_gyro_params_check_reason(&gyro, &why_)), "gyro.", "gyro_");
        if (pto_law(m, &law) != fmi2OK) return fmi2Error;
        CHECK_GW_WHY(gw_pto_params_check(&pto), "PTO parameters (pto_*)",
                     (void)gw_pto_params_check_reason(&pto, &why_), "pto.", "pto_");
    }
    if (r[VR_WAVE_A] != 0.0) {
        wc.amplitude = r[VR_WAVE_A];
        wc.omega = r[VR_WAVE_W];
        /* FMU time t = start + simulator time */
        wc.phase = r[VR_WAVE_P] + r[VR_WAVE_W] * m->core.start_time;
        wave.n = 1;
        CHECK_GW_WHY(gw_wave_check(&wave), "internal excitation (wave_*)",
                     GWI_FMU_SIM_WHY(gw_wave_check_reason(&wave, &why_)), "wave.", "wave.");
    }
    CHECK_GW(gw_sim_workspace_size(&sp, &hull, m->p.with_gyro ? &gyro : NULL, m->p.with_gyro ? &pto : NULL,
                                   &wave, &bytes),
             "simulation parameters (dt, *_start)");
    al = gwi_fmu_alloc_sim(&m->core, bytes, GW_SIM_ALIGN);
    if (!al) return fmi2Error;
    {
        gw_sim *sim = NULL;
        CHECK_GW_WHY(gw_sim_init_static(&sp, &hull, m->p.with_gyro ? &gyro : NULL, m->p.with_gyro ? &pto : NULL,
                                        &wave, al, bytes, &sim),
                     "gw_sim_init_static",
                     GWI_FMU_SIM_WHY(gw_sim_check_reason(&sp, &hull, m->p.with_gyro ? &gyro : NULL,
                                                         m->p.with_gyro ? &pto : NULL, &wave, &why_)),
                     "pto.", "pto_");
        m->core.sim = sim;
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
        CHECK_GW_WHY(gw_sim_set_pto_law(SIM(m), &law), "PTO law (pto_*)",
                     (void)gw_pto_law_check_reason(&law, &why_), "law.", "pto_");
        CHECK_GW_WHY(gw_sim_set_losses(SIM(m), &loss), "losses (generator_efficiency, motor_efficiency, bearing_*)",
                     GWI_FMU_SIM_WHY(gw_sim_loss_params_check_reason(&loss, &why_)), "loss.", "");
        CHECK_GW(gw_sim_get_endstop(SIM(m), &k0, NULL, NULL, NULL), "gw_sim_get_endstop");
        CHECK_GW(gw_sim_set_endstop(SIM(m), r[VR_STOP_K] != 0.0 ? r[VR_STOP_K] : k0, r[VR_STOP_B]),
                 "end stop (endstop_stiffness, endstop_damping)");
        CHECK_GW(gw_sim_set_pto_torque(SIM(m), r[VR_IN_TORQUE]), "pto_torque_command");
    }
    if (r[VR_HULL_BQ] < 0) {
        free_sim(m);
        return FAIL(m, "hull_quadratic_damping %g: must be >= 0 [N m s^2/rad^2]", r[VR_HULL_BQ]);
    }
    CHECK_GW(gw_sim_set_quadratic_damping(SIM(m), r[VR_HULL_BQ]), "hull_quadratic_damping");
    CHECK_GW(gw_sim_set_moment(SIM(m), r[VR_IN_MOMENT]), "excitation_moment");
    logf_(m, fmi2OK, "logInfo", "simulator built: dt %g s, radiation order %zu, %s, wave %g N m at %g rad/s, "
          "quadratic damping %g N m s^2/rad^2", r[VR_DT], (size_t)hull.radiation.order,
          m->p.with_gyro ? "with gyro" : "hull alone", r[VR_WAVE_A], r[VR_WAVE_W], r[VR_HULL_BQ]);
    return fmi2OK;
}

static fmi2Status wrong_state(fmu *m, const char *fn) { return gwi_fmu_wrong_state(&m->core, fn); }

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
static int params_writable(const fmu *m) { return gwi_fmu_params_writable(&m->core); }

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
    if (!m->core.sim && build_sim(m) != fmi2OK) return fmi2Error;
    st = gw_sim_sample(SIM(m), mask, v);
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
    {
        gw_sim_energy e;
        memset(&e, 0, sizeof e);
        e.struct_size = sizeof e;
        st = gw_sim_get_energy(SIM(m), &e);
        if (st != GW_OK) return FAIL(m, "outputs: gw_sim_get_energy: %s", gw_status_name(st));
        out[VR_OUT_DRAG_LOSS - VR_OUT_FIRST] = e.drag_loss;
    }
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
    if (m->core.sim) {
        (void)gw_sim_set_moment(SIM(m), m->p.real[VR_IN_MOMENT]);
        if (m->p.with_gyro) (void)gw_sim_set_pto_torque(SIM(m), m->p.real[VR_IN_TORQUE]);
    }
    return fmi2OK;
}

static int int_vr_ok(fmi2ValueReference vr) { return vr < NINT; }

FMI2_EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      fmi2Integer value[])
{
    fmu *m = get(c);
    size_t i;
    if (!m) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return FAIL(m, "fmi2GetInteger: NULL arrays");
    for (i = 0; i < nvr; ++i)
        if (!int_vr_ok(vr[i])) return FAIL(m, "fmi2GetInteger: unknown value reference %u", vr[i]);
    for (i = 0; i < nvr; ++i)
        value[i] = vr[i] == 0 ? m->p.order : vr[i] == 1 ? m->p.model : vr[i] == 2 ? m->p.spin_mode : m->p.spring;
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
            (vr[i] == 1 && (value[i] < 0 || value[i] > 2)) || (vr[i] >= 2 && (value[i] < 0 || value[i] > 1)))
            return FAIL(m, "fmi2SetInteger: value %d out of range for reference %u", value[i], vr[i]);
    }
    for (i = 0; i < nvr; ++i) {
        if (vr[i] == 0) m->p.order = value[i];
        else if (vr[i] == 1) m->p.model = value[i];
        else if (vr[i] == 2) m->p.spin_mode = value[i];
        else m->p.spring = value[i];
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
        if (vr[i] >= NBOOL) return FAIL(m, "fmi2GetBoolean: unknown value reference %u", vr[i]);
    for (i = 0; i < nvr; ++i) value[i] = (vr[i] == 0 ? m->p.with_gyro : m->p.reactive) ? fmi2True : fmi2False;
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
        if (vr[i] >= NBOOL) return FAIL(m, "fmi2SetBoolean: unknown value reference %u", vr[i]);
    for (i = 0; i < nvr; ++i) *(vr[i] == 0 ? &m->p.with_gyro : &m->p.reactive) = value[i] ? 1 : 0;
    free_sim(m);
    return fmi2OK;
}

/* ---- the model's operations for the FMU core (fmu_common.h) ------------------------------- */

static void op_defaults(gwi_fmu_core *c) { defaults(&((fmu *)c)->p); }
static fmi2Status op_build(gwi_fmu_core *c) { return build_sim((fmu *)c); }
static double op_dt(const gwi_fmu_core *c) { return ((const fmu *)c)->p.real[VR_DT]; }

static fmi2Status op_push_inputs(gwi_fmu_core *c)
{
    fmu *m = (fmu *)c;
    gw_status st = gw_sim_set_moment(SIM(m), m->p.real[VR_IN_MOMENT]);
    if (st == GW_OK && m->p.with_gyro) st = gw_sim_set_pto_torque(SIM(m), m->p.real[VR_IN_TORQUE]);
    if (st != GW_OK) return FAIL(m, "inputs (excitation_moment, pto_torque_command): %s", gw_status_name(st));
    return fmi2OK;
}

static double op_sim_time(const gwi_fmu_core *c)
{
    gw_real t = 0;
    (void)gw_sim_sample((const gw_sim *)c->sim, GW_SIM_MASK(GW_SIM_CH_T), &t);
    return (double)t;
}

static gw_status op_step(gwi_fmu_core *c, size_t n) { return gw_sim_step((gw_sim *)c->sim, n); }
static gw_status op_state_size(const gwi_fmu_core *c, size_t *n) { return gw_sim_state_size((const gw_sim *)c->sim, n); }
static gw_status op_save(const gwi_fmu_core *c, void *buf, size_t n)
{
    return gw_sim_save_state((const gw_sim *)c->sim, buf, n);
}
static gw_status op_restore(gwi_fmu_core *c, const void *buf, size_t n)
{
    return gw_sim_restore_state((gw_sim *)c->sim, buf, n);
}

static int same_bits(const double *a, const double *b) { return memcmp(a, b, sizeof *a) == 0; }

static int op_params_differ(const gwi_fmu_core *c, const void *pb, char *what, size_t cap)
{
    const params *a = &((const fmu *)c)->p, *b = (const params *)pb;
    unsigned vr;
    size_t i;
    for (vr = 0; vr < NREAL; ++vr)
        if (real_kind[vr] == 'P' && !same_bits(&a->real[vr], &b->real[vr]))
            return snprintf(what, cap, "%s %.17g, here %.17g", real_name[vr], b->real[vr], a->real[vr]), 1;
    for (i = 0; i < GW_FMU_RAD_MAX * GW_FMU_RAD_MAX; ++i)
        if (!same_bits(&a->rad_a[i], &b->rad_a[i])) return snprintf(what, cap, "radiation_A"), 1;
    for (i = 0; i < GW_FMU_RAD_MAX; ++i)
        if (!same_bits(&a->rad_b[i], &b->rad_b[i]) || !same_bits(&a->rad_c[i], &b->rad_c[i]))
            return snprintf(what, cap, "radiation_B/C"), 1;
    if (a->order != b->order) return snprintf(what, cap, "radiation_order"), 1;
    if (a->model != b->model) return snprintf(what, cap, "gyro_model"), 1;
    if (a->spin_mode != b->spin_mode) return snprintf(what, cap, "gyro_spin_mode"), 1;
    if (a->spring != b->spring) return snprintf(what, cap, "pto_spring"), 1;
    if (a->with_gyro != b->with_gyro) return snprintf(what, cap, "with_gyro"), 1;
    if (a->reactive != b->reactive) return snprintf(what, cap, "pto_reactive"), 1;
    if (strcmp(a->radiation_file, b->radiation_file) != 0) return snprintf(what, cap, "radiation_file"), 1;
    return 0;
}

static int op_params_invalid(const gwi_fmu_core *c, const void *pp, char *why, size_t cap)
{
    const params *p = (const params *)pp;
    (void)c;
    unsigned vr;
    size_t i;
    for (vr = 0; vr < NREAL; ++vr)
        if (real_kind[vr] && real_kind[vr] != 'O' && !isfinite(p->real[vr]))
            return snprintf(why, cap, "%s not finite", real_name[vr]), 1;
    for (i = 0; i < GW_FMU_RAD_MAX * GW_FMU_RAD_MAX; ++i)
        if (!isfinite(p->rad_a[i])) return snprintf(why, cap, "radiation_A not finite"), 1;
    for (i = 0; i < GW_FMU_RAD_MAX; ++i)
        if (!isfinite(p->rad_b[i]) || !isfinite(p->rad_c[i])) return snprintf(why, cap, "radiation_B/C not finite"), 1;
    if (p->order < 0 || p->order > GW_FMU_RAD_MAX || p->model < 0 || p->model > 2 || p->spin_mode < 0 ||
        p->spin_mode > 1 || p->spring < 0 || p->spring > 1 || (p->with_gyro != 0 && p->with_gyro != 1) ||
        (p->reactive != 0 && p->reactive != 1))
        return snprintf(why, cap, "an Integer or Boolean parameter out of range"), 1;
    if (!memchr(p->radiation_file, 0, sizeof p->radiation_file)) return snprintf(why, cap, "radiation_file"), 1;
    return 0;
}

static char *op_string_slot(gwi_fmu_core *c, fmi2ValueReference vr)
{
    return vr == 0 ? ((fmu *)c)->p.radiation_file : NULL;
}

const gwi_fmu_ops gwi_fmu_model = {
    MODEL, GW_FMU_GUID, FMU_MAGIC, sizeof(fmu), offsetof(fmu, p), sizeof(params),
    op_defaults, op_build, op_push_inputs, op_dt, op_sim_time, op_step,
    op_state_size, op_save, op_restore, op_params_differ, op_params_invalid, op_string_slot,
};
