/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gyrowec_body.fmu: an FMI 2.0 co-simulation FMU of the six-DOF body with up
 * to GW_MAX_UNITS gyro units (gw_body_sim), on the public gyrowec API and the
 * state save/restore of body_io.h. Variables: body_vars.h. The fmi2* entry
 * points other than the variable accessors are the FMU core's, shared with
 * gyrowec_gyro_wec.fmu (fmu_common.c, over the operations at the end of
 * this file). Only fmi2* is exported (fmu.map).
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
#include <stddef.h>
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

#define MODEL "gyrowec_body"
#define FMU_MAGIC 0x67774d42u /* "gwMB" */
#define MAX_ROW (23 + 9 * GW_MAX_UNITS)

typedef struct params {
    double real[GWB_NREAL];
    int dof_mask, n_units, model[GW_MAX_UNITS], spin_mode[GW_MAX_UNITS], spring[GW_MAX_UNITS];
    int reactive[GW_MAX_UNITS];
    char radiation_file[GWI_FMU_STRING_MAX];
} params;

typedef struct fmu {
    gwi_fmu_core core;
    params p;
    char kind[GWB_NREAL]; /* 'P', 'I', 'O' or 0 (no variable) */
    double defaults[GWB_NREAL];
} fmu;

#define SIM(m) ((gw_body_sim *)(m)->core.sim)

#define logf_(m, ...) gwi_fmu_log(&(m)->core, __VA_ARGS__)
#define FAIL(m, ...) GWI_FAIL(&(m)->core, __VA_ARGS__)

static fmu *get(fmi2Component c) { return (fmu *)gwi_fmu_get(c); }

static void defaults(fmu *m)
{
    if (m->kind[GWB_VR_DT] == 0) { /* once per instance: the kinds and start values of the enumeration */
        gwb_var v;
        int i;
        for (i = 0; gwb_real_var(i, &v); ++i) {
            m->kind[v.vr] = v.causality;
            m->defaults[v.vr] = v.start;
        }
    }
    memset(&m->p, 0, sizeof m->p);
    memcpy(m->p.real, m->defaults, sizeof m->p.real);
    m->p.dof_mask = 63;
    m->p.n_units = 1;
    memset(m->p.model, 0, sizeof m->p.model);
    memset(m->p.spin_mode, 0, sizeof m->p.spin_mode);
    memset(m->p.spring, 0, sizeof m->p.spring);
    memset(m->p.reactive, 0, sizeof m->p.reactive);
    m->p.radiation_file[0] = 0;
}

static fmi2Status wrong_state(fmu *m, const char *fn) { return gwi_fmu_wrong_state(&m->core, fn); }
static int params_writable(const fmu *m) { return gwi_fmu_params_writable(&m->core); }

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

static size_t rad_rows(size_t n) { return 2 * n + 6; }
static size_t rad_cols(size_t row, size_t n) { return row < n ? n : row < 2 * n ? 6 : n; }
typedef struct radctx {
    fmu *m;
    radbuf *r;
} radctx;
static int rad_begin(void *ctx, size_t n)
{
    radctx *x = (radctx *)ctx;
    radbuf *r = x->r;
    r->a = (gw_real *)x->m->core.cb.allocateMemory(n * n + 12 * n, sizeof(gw_real));
    if (!r->a) return 0;
    r->b = r->a + n * n;
    r->c = r->b + 6 * n;
    r->order = n;
    return 1;
}
static void rad_put(void *ctx, size_t row, size_t k, double v)
{
    radbuf *r = ((radctx *)ctx)->r;
    size_t n = r->order;
    if (row < n) r->a[row * n + k] = (gw_real)v;
    else if (row < 2 * n) r->b[(row - n) * 6 + k] = (gw_real)v;
    else r->c[(row - 2 * n) * n + k] = (gw_real)v;
}

static fmi2Status read_radiation_csv(fmu *m, radbuf *r)
{
    radctx x = {m, r};
    const gwi_fmu_table t = {"radiation_file", "n rows of A, n rows of B (6 values), 6 rows of C",
                             1, GW_BODY_MAX_RAD_ORDER, rad_rows, rad_cols, rad_begin, rad_put, &x};
    memset(r, 0, sizeof *r);
    if (gwi_fmu_read_table(&m->core, m->p.radiation_file, &t) != fmi2OK) {
        rad_free(m, r);
        return fmi2Error;
    }
    return fmi2OK;
}

/* ---- building the simulator ------------------------------------------------------------------ */

static void free_sim(fmu *m) { gwi_fmu_free_sim(&m->core); }

/* Unit u's PTO law from its parameters (unit[k].pto_*), each field checked with its variable's name. */
static fmi2Status unit_law(fmu *m, int u, gw_pto_law *law)
{
    const double *q = &m->p.real[GWB_VR_UNIT(u)];
    gw_status st;
    gw_pto_law_init(law);
    if (m->p.spring[u] < 0 || m->p.spring[u] > 1)
        return FAIL(m, "unit[%d].pto_spring %d: must be 0 (linear) or 1 (sine)", u + 1, m->p.spring[u]);
    if (q[GWB_U_PTO_TMAX] < 0) return FAIL(m, "unit[%d].pto_torque_max %g: must be > 0 (0 = unlimited)", u + 1, q[GWB_U_PTO_TMAX]);
    if (q[GWB_U_PTO_PMAX] < 0) return FAIL(m, "unit[%d].pto_power_max %g: must be > 0 (0 = unlimited)", u + 1, q[GWB_U_PTO_PMAX]);
    if (q[GWB_U_PTO_X0] < 0)
        return FAIL(m, "unit[%d].pto_limit_onset %g: must be > 0 (0 = no limiting damping)", u + 1, q[GWB_U_PTO_X0]);
    if (q[GWB_U_PTO_INV_SPAN] < 0) return FAIL(m, "unit[%d].pto_limit_inv_span %g: must be >= 0", u + 1, q[GWB_U_PTO_INV_SPAN]);
    if (q[GWB_U_PTO_GAIN] < 0) return FAIL(m, "unit[%d].pto_limit_gain %g: must be >= 0", u + 1, q[GWB_U_PTO_GAIN]);
    law->spring = m->p.spring[u] ? GW_PTO_SPRING_SINE : GW_PTO_SPRING_LINEAR;
    law->reactive = m->p.reactive[u];
    law->stiffness = (gw_real)q[GWB_U_PTO_K];
    law->damping = (gw_real)q[GWB_U_PTO_C];
    law->torque_max = q[GWB_U_PTO_TMAX] == 0.0 ? (gw_real)INFINITY : (gw_real)q[GWB_U_PTO_TMAX];
    law->power_max = q[GWB_U_PTO_PMAX] == 0.0 ? (gw_real)INFINITY : (gw_real)q[GWB_U_PTO_PMAX];
    law->limit_onset = q[GWB_U_PTO_X0] == 0.0 ? (gw_real)INFINITY : (gw_real)q[GWB_U_PTO_X0];
    law->limit_inv_span = (gw_real)q[GWB_U_PTO_INV_SPAN];
    law->limit_gain = (gw_real)q[GWB_U_PTO_GAIN];
    st = gw_pto_law_check(law);
    if (st != GW_OK) {
        /* the library's reason, its "law." shown as this unit's variables ("unit[2].pto_damping") */
        gw_reason why = {"", ""};
        char buf[256], pre[32];
        (void)gw_pto_law_check_reason(law, &why);
        snprintf(pre, sizeof pre, "unit[%d].pto_", u + 1);
        return FAIL(m, "unit[%d] PTO law (pto_stiffness, pto_damping, pto_torque_max, pto_power_max, pto_limit_*): %s (%s)%s",
                    u + 1, gw_status_name(st), gw_strerror(st), gwi_fmu_why(buf, sizeof buf, &why, "law.", pre));
    }
    return fmi2OK;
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

/* As CHECK_GW, with the runtime tier's reason for the same inputs (whycall
 * fills why_; issue 20) in the logger's message. */
#define CHECK_GW_WHY(call, what, whycall)                                                            \
    do {                                                                                             \
        gw_status st_ = (call);                                                                      \
        if (st_ != GW_OK) {                                                                          \
            gw_reason why_ = {"", ""};                                                               \
            char wbuf_[256];                                                                         \
            whycall;                                                                                 \
            free_sim(m);                                                                             \
            rad_free(m, &rad);                                                                       \
            return FAIL(m, "%s: %s (%s)%s", what, gw_status_name(st_), gw_strerror(st_),             \
                        gwi_fmu_why(wbuf_, sizeof wbuf_, &why_, "", ""));                            \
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
    gw_pto_law law[GW_MAX_UNITS];
    gw_unit_params units[GW_MAX_UNITS];
    gw_real wamp[6], wph[6], womega;
    gw_body_wave wave;
    radbuf rad = {0, NULL, NULL, NULL};
    size_t bytes = 0, nu = (size_t)m->p.n_units;
    int i, u, any = 0;
    void *al;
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
    CHECK_GW_WHY(gw_body_params_check(&body), "body parameters (dof_mask, mass, a_inf, restoring, damping, radiation)",
                 GWI_FMU_BODY_WHY(gw_body_params_check_reason(&body, &why_)));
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
        if (unit_law(m, u, &law[u]) != fmi2OK) {
            rad_free(m, &rad);
            return fmi2Error;
        }
        /* created with the law's k and torque limit; the law itself (spring,
         * reactive damping, ratings, limiting) is told after */
        gw_pto_params_init(&pto[u]);
        pto[u].stiffness = (gw_real)q[GWB_U_PTO_K];
        pto[u].damping = q[GWB_U_PTO_C] < 0 ? (gw_real)0 : (gw_real)q[GWB_U_PTO_C];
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
    al = gwi_fmu_alloc_sim(&m->core, bytes, GW_BODY_ALIGN);
    if (!al) {
        rad_free(m, &rad);
        return fmi2Error;
    }
    {
        gw_body_sim *sim = NULL;
        CHECK_GW_WHY(gw_body_sim_init_static(&sp, &body, nu ? units : NULL, nu, &wave, al, bytes, &sim),
                     "gw_body_sim_init_static",
                     GWI_FMU_BODY_WHY(gw_body_sim_check_reason(&sp, &body, nu ? units : NULL, nu, &wave, &why_)));
        m->core.sim = sim;
    }
    rad_free(m, &rad); /* copied at creation */
    for (u = 0; u < (int)nu; ++u) {
        char what[64];
        snprintf(what, sizeof what, "unit[%d] PTO law", u + 1);
        CHECK_GW(gw_body_sim_set_pto_law(SIM(m), (size_t)u, &law[u]), what);
    }
#ifdef GWB_BODY_PARITY
    /* v0.3 body parity: per-unit losses, end stop and commanded torque */
    for (u = 0; u < (int)nu; ++u) {
        const double *q = &r[GWB_VR_UNIT(u)];
        gw_sim_loss_params loss;
        gw_real k0 = 0;
        char what[96];
        gw_sim_loss_params_init(&loss);
        loss.generator_efficiency = (gw_real)q[GWB_U_ETA_G];
        loss.motor_efficiency = (gw_real)q[GWB_U_ETA_M];
        loss.bearing_viscous = (gw_real)q[GWB_U_BEAR_V];
        loss.bearing_coulomb = (gw_real)q[GWB_U_BEAR_C];
        loss.coulomb_smoothing = (gw_real)q[GWB_U_COUL_W];
        snprintf(what, sizeof what, "unit[%d] losses (generator_efficiency, motor_efficiency, bearing_*)", u + 1);
        CHECK_GW(gw_body_sim_set_losses(SIM(m), (size_t)u, &loss), what);
        CHECK_GW(gw_body_sim_get_endstop(SIM(m), (size_t)u, &k0, NULL, NULL, NULL), "gw_body_sim_get_endstop");
        snprintf(what, sizeof what, "unit[%d] end stop (endstop_stiffness, endstop_damping)", u + 1);
        CHECK_GW(gw_body_sim_set_endstop(SIM(m), (size_t)u, q[GWB_U_STOP_K] != 0.0 ? (gw_real)q[GWB_U_STOP_K] : k0,
                                         (gw_real)q[GWB_U_STOP_B]),
                 what);
        snprintf(what, sizeof what, "unit[%d].pto_torque_command", u + 1);
        CHECK_GW(gw_body_sim_set_pto_torque(SIM(m), (size_t)u, (gw_real)q[GWB_U_TORQUE_CMD]), what);
    }
    {
        gw_real bq[6];
        for (i = 0; i < 6; ++i) {
            bq[i] = (gw_real)r[GWB_VR_QDAMP + (unsigned)i];
            if (bq[i] < 0 && ((unsigned)m->p.dof_mask >> i & 1u)) {
                free_sim(m);
                return FAIL(m, "quadratic_damping[%d] %g: must be >= 0", i + 1, (double)bq[i]);
            }
        }
        CHECK_GW(gw_body_sim_set_quadratic_damping(SIM(m), bq), "quadratic_damping[1..6]");
    }
#endif
    {
        gw_real f[6];
        for (i = 0; i < 6; ++i) f[i] = (gw_real)r[GWB_VR_FORCE + (unsigned)i];
        CHECK_GW(gw_body_sim_set_force(SIM(m), f), "force");
    }
    logf_(m, fmi2OK, "logInfo", "simulator built: dt %g s, dof_mask %d, %zu unit(s), radiation order %zu, %zu bytes",
          r[GWB_VR_DT], m->p.dof_mask, nu, (size_t)mimo.order * (m->p.radiation_file[0] != 0), bytes);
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
        if (k == 'O' && !m->core.sim && build_sim(m) != fmi2OK) return fmi2Error;
    }
    for (i = 0; i < nvr; ++i) {
        if (kind_of(m, vr[i]) == 'O') {
            if (!have_row) {
                size_t ncol = 0;
                gw_status st = gw_body_sim_row_width(SIM(m), GW_BODY_MASK_ALL, &ncol);
                if (st != GW_OK || ncol > MAX_ROW) return FAIL(m, "outputs: row of %zu channels", ncol);
                st = gw_body_sim_sample(SIM(m), GW_BODY_MASK_ALL, row);
                if (st != GW_OK) return FAIL(m, "outputs: %s", gw_status_name(st));
                have_row = 1;
            }
#ifdef GWB_BODY_PARITY
            if (vr[i] == GWB_VR_NET_ELEC || (vr[i] >= 1000u && (vr[i] - 1000u) % 100u == GWB_UO_ELEC)) {
                const int total = vr[i] == GWB_VR_NET_ELEC;
                size_t u = total ? (size_t)m->p.n_units : (vr[i] - 1000u) / 100u;
                gw_sim_power pw;
                gw_status st;
                memset(&pw, 0, sizeof pw);
                pw.struct_size = sizeof pw;
                if (!total && u >= (size_t)m->p.n_units) { /* unit not fitted */
                    value[i] = 0.0;
                    continue;
                }
                st = gw_body_sim_get_power(SIM(m), u, &pw);
                if (st != GW_OK) return FAIL(m, "outputs: gw_body_sim_get_power: %s", gw_status_name(st));
                value[i] = pw.net_electrical_power;
                continue;
            }
            if (vr[i] == GWB_VR_DRAG_LOSS) {
                gw_body_energy e;
                gw_status st;
                memset(&e, 0, sizeof e);
                e.struct_size = sizeof e;
                st = gw_body_sim_get_energy(SIM(m), &e);
                if (st != GW_OK) return FAIL(m, "outputs: gw_body_sim_get_energy: %s", gw_status_name(st));
                value[i] = e.drag_loss;
                continue;
            }
#endif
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
    st = gw_body_sim_set_force(SIM(m), f);
    if (st != GW_OK) return FAIL(m, "force: %s (%s)", gw_status_name(st), gw_strerror(st));
#ifdef GWB_BODY_PARITY
    {
        size_t u;
        for (u = 0; u < (size_t)m->p.n_units; ++u) {
            st = gw_body_sim_set_pto_torque(SIM(m), u, (gw_real)m->p.real[GWB_VR_UNIT(u) + GWB_U_TORQUE_CMD]);
            if (st != GW_OK)
                return FAIL(m, "unit[%zu].pto_torque_command: %s (%s)", u + 1, gw_status_name(st), gw_strerror(st));
        }
    }
#endif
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
    return m->core.sim ? push_force(m) : fmi2OK;
}

/* Integer references: 0 dof_mask, 1 n_units, 10+u gyro_model, 20+u gyro_spin_mode, 30+u pto_spring;
 * NULL if unknown. */
static int *int_slot(fmu *m, fmi2ValueReference vr, int *lo, int *hi)
{
    if (vr == 0) return *lo = 1, *hi = 63, &m->p.dof_mask;
    if (vr == 1) return *lo = 0, *hi = GW_MAX_UNITS, &m->p.n_units;
    if (vr >= GWB_VR_INT_MODEL && vr < GWB_VR_INT_MODEL + GW_MAX_UNITS)
        return *lo = 0, *hi = 2, &m->p.model[vr - GWB_VR_INT_MODEL];
    if (vr >= GWB_VR_INT_SPIN && vr < GWB_VR_INT_SPIN + GW_MAX_UNITS)
        return *lo = 0, *hi = 1, &m->p.spin_mode[vr - GWB_VR_INT_SPIN];
    if (vr >= GWB_VR_INT_SPRING && vr < GWB_VR_INT_SPRING + GW_MAX_UNITS)
        return *lo = 0, *hi = 1, &m->p.spring[vr - GWB_VR_INT_SPRING];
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

/* Boolean references: 10+u unit[u+1].pto_reactive; NULL if unknown. */
static int *bool_slot(fmu *m, fmi2ValueReference vr)
{
    if (vr >= GWB_VR_BOOL_REACTIVE && vr < GWB_VR_BOOL_REACTIVE + GW_MAX_UNITS)
        return &m->p.reactive[vr - GWB_VR_BOOL_REACTIVE];
    return NULL;
}

FMI2_EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      fmi2Boolean value[])
{
    fmu *m = get(c);
    size_t i;
    if (!m) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return FAIL(m, "fmi2GetBoolean: NULL arrays");
    for (i = 0; i < nvr; ++i)
        if (!bool_slot(m, vr[i])) return FAIL(m, "fmi2GetBoolean: unknown value reference %u", vr[i]);
    for (i = 0; i < nvr; ++i) value[i] = *bool_slot(m, vr[i]) ? fmi2True : fmi2False;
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
        if (!bool_slot(m, vr[i])) return FAIL(m, "fmi2SetBoolean: unknown value reference %u", vr[i]);
    for (i = 0; i < nvr; ++i) *bool_slot(m, vr[i]) = value[i] ? 1 : 0;
    free_sim(m);
    return fmi2OK;
}

/* ---- the model's operations for the FMU core (fmu_common.h) ------------------------------- */

static void op_defaults(gwi_fmu_core *c) { defaults((fmu *)c); }
static fmi2Status op_build(gwi_fmu_core *c) { return build_sim((fmu *)c); }
static fmi2Status op_push_inputs(gwi_fmu_core *c) { return push_force((fmu *)c); }
static double op_dt(const gwi_fmu_core *c) { return ((const fmu *)c)->p.real[GWB_VR_DT]; }

static double op_sim_time(const gwi_fmu_core *c)
{
    gw_real t = 0;
    (void)gw_body_sim_sample((const gw_body_sim *)c->sim, GW_BODY_MASK(GW_BODY_CH_T), &t);
    return (double)t;
}

static gw_status op_step(gwi_fmu_core *c, size_t n) { return gw_body_sim_step((gw_body_sim *)c->sim, n); }
static gw_status op_state_size(const gwi_fmu_core *c, size_t *n)
{
    return gw_body_sim_state_size((const gw_body_sim *)c->sim, n);
}
static gw_status op_save(const gwi_fmu_core *c, void *buf, size_t n)
{
    return gw_body_sim_save_state((const gw_body_sim *)c->sim, buf, n);
}
static gw_status op_restore(gwi_fmu_core *c, const void *buf, size_t n)
{
    return gw_body_sim_restore_state((gw_body_sim *)c->sim, buf, n);
}

/* the variable name of Real reference vr (enumeration order) */
static void real_name(unsigned vr, char *out, size_t cap)
{
    gwb_var v;
    int i;
    for (i = 0; gwb_real_var(i, &v); ++i)
        if (v.vr == vr) {
            snprintf(out, cap, "%s", v.name);
            return;
        }
    snprintf(out, cap, "Real %u", vr);
}

static int op_params_differ(const gwi_fmu_core *c, const void *pb, char *what, size_t cap)
{
    const fmu *m = (const fmu *)c;
    const params *a = &m->p, *b = (const params *)pb;
    unsigned vr;
    int u;
    for (vr = 0; vr < GWB_NREAL; ++vr)
        if (m->kind[vr] == 'P' && memcmp(&a->real[vr], &b->real[vr], sizeof(double)) != 0) {
            char name[64];
            real_name(vr, name, sizeof name);
            return snprintf(what, cap, "%s %.17g, here %.17g", name, b->real[vr], a->real[vr]), 1;
        }
    if (a->dof_mask != b->dof_mask) return snprintf(what, cap, "dof_mask %d, here %d", b->dof_mask, a->dof_mask), 1;
    if (a->n_units != b->n_units) return snprintf(what, cap, "n_units %d, here %d", b->n_units, a->n_units), 1;
    for (u = 0; u < GW_MAX_UNITS; ++u) {
        if (a->model[u] != b->model[u]) return snprintf(what, cap, "unit[%d].gyro_model", u + 1), 1;
        if (a->spin_mode[u] != b->spin_mode[u]) return snprintf(what, cap, "unit[%d].gyro_spin_mode", u + 1), 1;
        if (a->spring[u] != b->spring[u]) return snprintf(what, cap, "unit[%d].pto_spring", u + 1), 1;
        if (a->reactive[u] != b->reactive[u]) return snprintf(what, cap, "unit[%d].pto_reactive", u + 1), 1;
    }
    if (strcmp(a->radiation_file, b->radiation_file) != 0) return snprintf(what, cap, "radiation_file"), 1;
    return 0;
}

static int op_params_invalid(const gwi_fmu_core *c, const void *pp, char *why, size_t cap)
{
    const fmu *m = (const fmu *)c;
    const params *p = (const params *)pp;
    unsigned vr;
    int u;
    for (vr = 0; vr < GWB_NREAL; ++vr)
        if ((m->kind[vr] == 'P' || m->kind[vr] == 'I') && !isfinite(p->real[vr])) {
            char name[64];
            real_name(vr, name, sizeof name);
            return snprintf(why, cap, "%s not finite", name), 1;
        }
    if (p->dof_mask < 1 || p->dof_mask > 63 || p->n_units < 0 || p->n_units > GW_MAX_UNITS)
        return snprintf(why, cap, "dof_mask or n_units out of range"), 1;
    for (u = 0; u < GW_MAX_UNITS; ++u)
        if (p->model[u] < 0 || p->model[u] > 2 || p->spin_mode[u] < 0 || p->spin_mode[u] > 1 || p->spring[u] < 0 ||
            p->spring[u] > 1 || (p->reactive[u] != 0 && p->reactive[u] != 1))
            return snprintf(why, cap, "unit[%d]: an Integer or Boolean parameter out of range", u + 1), 1;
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
