/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * fmi: gyrowec_body.fmu through the minimal importer of fmi_importer.h,
 * against gw_body_sim driven directly with the test hull of
 * tests/support/gw_body_fixture.h: the defaults (six DOFs, one unit,
 * internal wave) and a two-unit case with MIMO radiation from the CSV
 * resource, a partial DOF mask and time-varying force inputs held over
 * communication steps of several dt equal gw_body_sim bit for bit (x, v,
 * every unit output, every energy term, read back from gw_body_sim's own
 * state/unit/energy structs); a restored FMU state replays bit for bit (also
 * serialised into another instance); wrong call order, unknown references and
 * bad values give fmi2Error with a logged message, never a crash; the v0.3
 * parity (losses, end stops, commanded torque, electrical power) and the
 * per-DOF quadratic drag (quadratic_damping[k], drag_loss) equal gw_body_sim
 * bit for bit and the energy balance of the FMU's own outputs closes with
 * drag_loss. The unpacked FMU directory comes from GW_FMU_DIR.
 */
#include "gw_test.h"
#include "gw_body_fixture.h"

#include <math.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gyrowec/body.h>
#include <gyrowec/body_io.h>

#include "fmi_importer.h"
#include "body_vars.h"

#define NOUT (12 + GWB_NENERGY + 2 * 9)
static fmi2ValueReference OUT_VR[NOUT];

static void out_refs(void)
{
    int k = 0;
    for (unsigned i = 0; i < 6; ++i) OUT_VR[k++] = GWB_VR_X + i;
    for (unsigned i = 0; i < 6; ++i) OUT_VR[k++] = GWB_VR_V + i;
    for (unsigned i = 0; i < GWB_NENERGY; ++i) OUT_VR[k++] = GWB_VR_ENERGY + i;
    for (unsigned u = 0; u < 2; ++u)
        for (unsigned o = GWB_UO_PREC; o < GWB_UO_END; ++o) OUT_VR[k++] = GWB_VR_UNIT(u) + o;
}

/* the same outputs from gw_body_sim's structs (order of OUT_VR) */
static void ref_outputs(const gw_body_sim *s, size_t nu, double out[NOUT])
{
    GWT_OUT(gw_body_state, bs);
    GWT_OUT(gw_body_energy, e);
    int k = 0;
    gw_assert_ok(gw_body_sim_get_state(s, &bs));
    gw_assert_ok(gw_body_sim_get_energy(s, &e));
    for (int i = 0; i < 6; ++i) out[k++] = bs.x[i];
    for (int i = 0; i < 6; ++i) out[k++] = bs.v[i];
    out[k++] = e.excitation_work;
    out[k++] = e.external_work;
    out[k++] = e.pto_energy;
    out[k++] = e.radiated_energy;
    out[k++] = e.damping_loss;
    out[k++] = e.restoring_work;
    out[k++] = e.motor_work;
    out[k++] = e.endstop_loss;
    out[k++] = e.friction_loss;
    out[k++] = e.mechanical_energy;
    for (size_t u = 0; u < 2; ++u) {
        GWT_OUT(gw_unit_state, us);
        if (u < nu) gw_assert_ok(gw_body_sim_get_unit(s, u, &us));
        out[k++] = us.precession;
        out[k++] = us.precession_rate;
        out[k++] = us.pto_power;
        out[k++] = us.pto_torque;
        out[k++] = us.motor_torque;
        out[k++] = us.moment_on_hull[0];
        out[k++] = us.moment_on_hull[1];
        out[k++] = us.moment_on_hull[2];
        out[k++] = us.spin_rate;
    }
}

static void assert_same(const double *a, const double *b, int n, double t)
{
    for (int i = 0; i < n; ++i)
        if (memcmp(&a[i], &b[i], sizeof(double)) != 0)
            fail_msg("t = %g: output %d (vr %u) differs: %.17g vs %.17g", t, i, OUT_VR[i], a[i], b[i]);
}

static fmi2Component make(const char *name)
{
    fmi2Component c = A.Instantiate(name, fmi2CoSimulation, A.guid, A.resources, &CB, fmi2False, fmi2False);
    assert_non_null(c);
    return c;
}

static void start(fmi2Component c)
{
    assert_int_equal(A.SetupExperiment(c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
    assert_int_equal(A.EnterInitializationMode(c), fmi2OK);
    assert_int_equal(A.ExitInitializationMode(c), fmi2OK);
}

/* the reference: fixture hull, paper-like units, the FMU's documented defaults */
typedef struct refcase {
    unsigned mask;
    size_t nu;
    int radiation;
    double mount2[3]; /* roll, pitch, yaw of unit 2 */
    gw_gyro_model model2; /* model of unit 2 */
} refcase;

/* limit2: precession limit of unit 2 [rad] (0: none) */
static gw_body_sim *ref_sim_limit(const refcase *rc, double limit2)
{
    gw_sim_params sp;
    gw_body_params body;
    gwt_rad R;
    gw_gyro_params gyro[2];
    gw_pto_params pto[2];
    gw_unit_params units[2];
    const gw_real omega = (gw_real)1.2;
    const gw_real amp[6] = {0, 0, 5000, 0, 2000, 0}, ph[6] = {0, 0, 0, 0, 0, 0};
    gw_body_wave wave;
    gw_body_sim *s = NULL;
    gw_sim_params_init(&sp);
    gwt_hull(&body, rc->mask);
    if (rc->radiation) {
        gwt_radiation(&R, 0);
        body.radiation = &R.r;
    }
    for (size_t u = 0; u < 2; ++u) {
        gwt_gyro(&gyro[u], u == 1 ? rc->model2 : GW_GYRO_FULL, GW_SPIN_HELD);
        if (u == 1 && limit2 > 0) gyro[u].precession_limit = (gw_real)limit2;
        gw_pto_params_init(&pto[u]);
        pto[u].stiffness = (gw_real)57.02;
        pto[u].damping = (gw_real)40.0;
        gw_unit_params_init(&units[u]);
        units[u].gyro = &gyro[u];
        units[u].pto = &pto[u];
    }
    gwt_mount(units[1].mount, rc->mount2[0], rc->mount2[1], rc->mount2[2]);
    memset(&wave, 0, sizeof wave);
    wave.struct_size = sizeof wave;
    wave.n = 1;
    wave.omega = &omega;
    wave.amplitude = amp;
    wave.phase = ph;
    gw_assert_ok(gw_body_sim_create(&sp, &body, rc->nu ? units : NULL, rc->nu, &wave, &s));
    return s;
}

/* the FMU of the same case (defaults + what refcase changes) */
static gw_body_sim *ref_sim(const refcase *rc) { return ref_sim_limit(rc, 0.0); }

/* an FMU instance with the parameters of rc, not yet initialised */
static fmi2Component fmu_case_setup(const char *name, const refcase *rc)
{
    fmi2Component c = make(name);
    const fmi2ValueReference vi[2] = {0, 1};
    const fmi2Integer iv[2] = {(fmi2Integer)rc->mask, (fmi2Integer)rc->nu};
    assert_int_equal(A.SetInteger(c, vi, 2, iv), fmi2OK);
    {
        const fmi2ValueReference vm = GWB_VR_INT_MODEL + 1;
        const fmi2Integer model = (fmi2Integer)rc->model2;
        assert_int_equal(A.SetInteger(c, &vm, 1, &model), fmi2OK);
    }
    if (rc->radiation) {
        const fmi2ValueReference vs = 0;
        const fmi2String file = "radiation_body_test.csv";
        assert_int_equal(A.SetString(c, &vs, 1, &file), fmi2OK);
    }
    {
        gw_real R[9];
        fmi2ValueReference vr[9];
        double v[9];
        gwt_mount(R, rc->mount2[0], rc->mount2[1], rc->mount2[2]);
        for (unsigned i = 0; i < 9; ++i) {
            vr[i] = GWB_VR_UNIT(1) + GWB_U_MOUNT + i;
            v[i] = R[i];
        }
        assert_int_equal(A.SetReal(c, vr, 9, v), fmi2OK);
    }
    return c;
}

static fmi2Component fmu_case(const char *name, const refcase *rc)
{
    fmi2Component c = fmu_case_setup(name, rc);
    start(c);
    return c;
}

static void force_at(int step, gw_real f[6], double fd[6])
{
    for (int i = 0; i < 6; ++i) {
        fd[i] = 300.0 * sin(0.05 * step + i) * (i < 3 ? 1.0 : 0.5);
        f[i] = (gw_real)fd[i];
    }
}

static void run_and_compare(const refcase *rc, int every)
{
    fmi2Component c = fmu_case("case", rc);
    gw_body_sim *s = ref_sim(rc);
    fmi2ValueReference fv[6];
    double fo[NOUT], ro[NOUT], t = 0, h = 0.01 * every;
    for (unsigned i = 0; i < 6; ++i) fv[i] = GWB_VR_FORCE + i;
    assert_int_equal(A.GetReal(c, OUT_VR, NOUT, fo), fmi2OK);
    ref_outputs(s, rc->nu, ro);
    assert_same(fo, ro, NOUT, 0);
    const double e_mech0 = fo[21];
    for (int k = 0; k < 400 / every; ++k) {
        gw_real f[6];
        double fd[6];
        force_at(k, f, fd);
        assert_int_equal(A.SetReal(c, fv, 6, fd), fmi2OK);
        assert_int_equal(A.DoStep(c, t, h, fmi2True), fmi2OK);
        t = (k + 1) * h;
        gw_assert_ok(gw_body_sim_set_force(s, f));
        gw_assert_ok(gw_body_sim_step(s, (size_t)every));
        assert_int_equal(A.GetReal(c, OUT_VR, NOUT, fo), fmi2OK);
        ref_outputs(s, rc->nu, ro);
        assert_same(fo, ro, NOUT, t);
    }
    /* the case moved: every DOF of the mask and the units respond */
    for (int i = 0; i < 6; ++i)
        if (rc->mask & (1u << i)) assert_true(fabs(fo[6 + i]) > 1e-6);
        else assert_true(fo[6 + i] == 0.0);
    if (rc->nu) assert_true(fo[14] > 0); /* pto_energy */
    {
        /* the energy terms read through the FMU close the balance (RK4 at dt = 0.01 s) */
        GWT_OUT(gw_body_energy, e);
        double sc = 0;
        e.excitation_work = (gw_real)fo[12];
        e.external_work = (gw_real)fo[13];
        e.pto_energy = (gw_real)fo[14];
        e.radiated_energy = (gw_real)fo[15];
        e.damping_loss = (gw_real)fo[16];
        e.restoring_work = (gw_real)fo[17];
        e.motor_work = (gw_real)fo[18];
        e.endstop_loss = (gw_real)fo[19];
        e.friction_loss = (gw_real)fo[20];
        e.mechanical_energy = (gw_real)fo[21];
        const double res = gwt_balance(&e, e_mech0, &sc);
        if (!(res < 1e-6)) fail_msg("energy balance residual %.3g of %.3g J", res, sc);
        assert_true(fo[12] > 100.0); /* the wave did work */
    }
    {
        double tl = 0;
        assert_int_equal(A.GetRealStatus(c, fmi2LastSuccessfulTime, &tl), fmi2OK);
        assert_true(fabs(tl - 4.0) < 1e-9);
    }
    gw_body_sim_free(s);
    assert_int_equal(A.Terminate(c), fmi2OK);
    A.FreeInstance(c);
}

static void defaults_equal_gw_body_sim(void **state)
{
    (void)state;
    const refcase rc = {GW_DOF_ALL, 1, 0, {0, 0, 0}, GW_GYRO_FULL};
    run_and_compare(&rc, 1);
}

static void two_units_csv_radiation_mask_equal_gw_body_sim(void **state)
{
    (void)state;
    const refcase rc = {GW_DOF_SURGE | GW_DOF_HEAVE | GW_DOF_ROLL | GW_DOF_PITCH | GW_DOF_YAW, 2, 1,
                        {0.3, -0.2, 1.1}, GW_GYRO_REDUCED};
    run_and_compare(&rc, 4);
}

static void hull_alone_equals_gw_body_sim(void **state)
{
    (void)state;
    const refcase rc = {GW_DOF_HEAVE | GW_DOF_PITCH, 0, 1, {0, 0, 0}, GW_GYRO_FULL};
    run_and_compare(&rc, 2);
}

static void run_outputs(fmi2Component c, double *t, int n, double *out)
{
    for (int i = 0; i < n; ++i) {
        assert_int_equal(A.DoStep(c, *t, 0.02, fmi2False), fmi2OK);
        *t += 0.02;
        assert_int_equal(A.GetReal(c, OUT_VR, NOUT, out + NOUT * i), fmi2OK);
    }
}

static void state_restore_replays_bit_for_bit(void **state)
{
    (void)state;
    enum { N = 150 };
    static double first[NOUT * N], again[NOUT * N], other[NOUT * N];
    const refcase rc = {GW_DOF_ALL, 2, 1, {0.1, 0.2, 0.3}, GW_GYRO_LINEAR};
    fmi2Component c = fmu_case("a", &rc), d = fmu_case("b", &rc), e = make("other");
    fmi2FMUstate st = NULL, st2 = NULL, st3 = NULL;
    const fmi2ValueReference vf = GWB_VR_FORCE + 2;
    const double f = 800.0;
    double t = 0, t_saved;
    size_t n = 0;
    run_outputs(c, &t, 50, first);
    assert_int_equal(A.SetReal(c, &vf, 1, &f), fmi2OK); /* the held input is part of the state */
    assert_int_equal(A.GetFMUstate(c, &st), fmi2OK);
    t_saved = t;
    run_outputs(c, &t, N, first);
    /* restore into the same instance */
    assert_int_equal(A.SetFMUstate(c, st), fmi2OK);
    t = t_saved;
    run_outputs(c, &t, N, again);
    assert_memory_equal(first, again, sizeof first);
    /* serialise, deserialise into another instance of the same parameters */
    assert_int_equal(A.SerializedFMUstateSize(c, st, &n), fmi2OK);
    fmi2Byte *buf = malloc(n);
    assert_non_null(buf);
    assert_int_equal(A.SerializeFMUstate(c, st, buf, n), fmi2OK);
    EXPECT_ERROR(A.SerializeFMUstate(c, st, buf, n - 1));
    assert_int_equal(A.DeSerializeFMUstate(d, buf, n, &st2), fmi2OK);
    assert_int_equal(A.SetFMUstate(d, st2), fmi2OK);
    t = t_saved;
    run_outputs(d, &t, N, other);
    assert_memory_equal(first, other, sizeof first);
    /* reuse of a state block */
    assert_int_equal(A.GetFMUstate(c, &st), fmi2OK);
    /* another layout (defaults: one unit, no radiation) refuses it */
    start(e);
    EXPECT_ERROR(A.SetFMUstate(e, st2));
    EXPECT_ERROR(A.DeSerializeFMUstate(e, buf, n - 1, &st3));
    buf[0] ^= 0xff;
    EXPECT_ERROR(A.DeSerializeFMUstate(e, buf, n, &st3));
    free(buf);
    assert_int_equal(A.FreeFMUstate(c, &st), fmi2OK);
    assert_null(st);
    assert_int_equal(A.FreeFMUstate(d, &st2), fmi2OK);
    A.FreeInstance(c);
    A.FreeInstance(d);
    A.FreeInstance(e);
    assert_int_equal(log_bad_format, 0);
}

static void wrong_order_and_bad_values_are_errors(void **state)
{
    (void)state;
    const fmi2ValueReference vdt = GWB_VR_DT, vmass = GWB_VR_MASS, vf = GWB_VR_FORCE, vx = GWB_VR_X, bad = 777,
                             bad2 = GWB_VR_UNIT(0) + 30, vmask = 0, vnu = 1, vs = 0, vb = 0;
    const double one = 1.0, neg = -1.0, nan_ = NAN, inf_ = INFINITY;
    double y;
    fmi2Boolean b = fmi2True;
    assert_null(A.Instantiate("x", fmi2CoSimulation, "{not-the-guid}", A.resources, &CB, 0, 0));
    assert_null(A.Instantiate("x", fmi2ModelExchange, A.guid, A.resources, &CB, 0, 0));
    assert_null(A.Instantiate("", fmi2CoSimulation, A.guid, A.resources, &CB, 0, 0));
    fmi2Component c = make("order");
    EXPECT_ERROR(A.DoStep(c, 0, 0.01, 0));
    EXPECT_ERROR(A.ExitInitializationMode(c));
    EXPECT_ERROR(A.GetReal(c, &vx, 1, &y));
    {
        /* FMI 2.0 allows FMU states in every state, instantiated included */
        fmi2FMUstate s = NULL;
        assert_int_equal(A.GetFMUstate(c, &s), fmi2OK);
        assert_int_equal(A.FreeFMUstate(c, &s), fmi2OK);
    }
    EXPECT_ERROR(A.SetReal(c, &bad, 1, &one));
    EXPECT_ERROR(A.SetReal(c, &bad2, 1, &one));
    EXPECT_ERROR(A.GetReal(c, &bad, 1, &y));
    EXPECT_ERROR(A.SetReal(c, &vx, 1, &one)); /* output */
    EXPECT_ERROR(A.SetReal(c, &vmass, 1, &nan_));
    EXPECT_ERROR(A.SetReal(c, &vf, 1, &inf_));
    EXPECT_ERROR(A.SetInteger(c, &vmask, 1, &(fmi2Integer){0}));
    EXPECT_ERROR(A.SetInteger(c, &vmask, 1, &(fmi2Integer){64}));
    EXPECT_ERROR(A.SetInteger(c, &vnu, 1, &(fmi2Integer){GW_MAX_UNITS + 1}));
    {
        const fmi2ValueReference vmod = GWB_VR_INT_MODEL + 3, vspin = GWB_VR_INT_SPIN, vbad = GWB_VR_INT_MODEL + 4;
        fmi2Integer iv = -5;
        EXPECT_ERROR(A.SetInteger(c, &vmod, 1, &(fmi2Integer){3}));
        EXPECT_ERROR(A.SetInteger(c, &vspin, 1, &(fmi2Integer){2}));
        EXPECT_ERROR(A.SetInteger(c, &vbad, 1, &(fmi2Integer){0}));
        EXPECT_ERROR(A.GetInteger(c, &vbad, 1, &iv));
        assert_int_equal(A.GetInteger(c, &vmod, 1, &iv), fmi2OK);
        assert_int_equal(iv, 0);
    }
    EXPECT_ERROR(A.SetBoolean(c, &vb, 1, &b));
    EXPECT_ERROR(A.SetString(c, &vs, 1, (const fmi2String[]){NULL}));
    /* a bad mass matrix (M + A_inf not positive definite) is reported when
     * the simulator is built */
    assert_int_equal(A.SetReal(c, &vmass, 1, &(double){-5000.0}), fmi2OK);
    assert_int_equal(A.SetupExperiment(c, 0, 0, 0.0, 0, 0), fmi2OK);
    assert_int_equal(A.EnterInitializationMode(c), fmi2OK);
    EXPECT_ERROR(A.ExitInitializationMode(c));
    assert_non_null(strstr(log_last, "GW_E"));
    /* a negative spin inertia of a fitted unit */
    {
        const fmi2ValueReference vj = GWB_VR_UNIT(0) + GWB_U_J;
        const double m11 = 2000.0;
        assert_int_equal(A.SetReal(c, &vmass, 1, &m11), fmi2OK);
        assert_int_equal(A.SetReal(c, &vj, 1, &neg), fmi2OK);
        EXPECT_ERROR(A.ExitInitializationMode(c));
        assert_non_null(strstr(log_last, "unit[1]"));
        assert_int_equal(A.SetReal(c, &vj, 1, &(double){3.07}), fmi2OK);
    }
    {
        const double m11 = 2000.0;
        assert_int_equal(A.SetReal(c, &vmass, 1, &m11), fmi2OK);
    }
    /* a radiation file outside resources/ or missing */
    assert_int_equal(A.SetString(c, &vs, 1, (const fmi2String[]){"../etc/passwd"}), fmi2OK);
    EXPECT_ERROR(A.ExitInitializationMode(c));
    assert_int_equal(A.SetString(c, &vs, 1, (const fmi2String[]){"no_such.csv"}), fmi2OK);
    EXPECT_ERROR(A.ExitInitializationMode(c));
    assert_int_equal(A.SetString(c, &vs, 1, (const fmi2String[]){""}), fmi2OK);
    /* initial outputs in initialisation mode (a provisional simulator), then
     * a parameter change there still counts */
    {
        const fmi2ValueReference vx5 = GWB_VR_X + 4, vxs[2] = {GWB_VR_ENERGY + 9, GWB_VR_UNIT(0) + GWB_UO_SPIN_RATE};
        double e[2];
        assert_int_equal(A.GetReal(c, &vx5, 1, &y), fmi2OK);
        assert_true(y == 0.0);
        assert_int_equal(A.GetReal(c, vxs, 2, e), fmi2OK);
        assert_true(e[1] == (double)(gw_real)251.32741228718345);
        assert_true(e[0] > 9.6e4); /* spin energy J w^2 / 2 = 96960 J */
        const fmi2ValueReference vw = GWB_VR_UNIT(0) + GWB_U_SPIN;
        assert_int_equal(A.SetReal(c, &vw, 1, &(double){100.0}), fmi2OK);
        assert_int_equal(A.GetReal(c, vxs, 2, e), fmi2OK);
        assert_true(e[1] == 100.0);
        assert_int_equal(A.SetReal(c, &vw, 1, &(double){251.32741228718345}), fmi2OK);
    }
    assert_int_equal(A.ExitInitializationMode(c), fmi2OK);
    EXPECT_ERROR(A.ExitInitializationMode(c));
    /* parameters fixed in step mode, inputs not */
    EXPECT_ERROR(A.SetReal(c, &vdt, 1, &one));
    EXPECT_ERROR(A.SetInteger(c, &vnu, 1, &(fmi2Integer){2}));
    assert_int_equal(A.SetReal(c, &vf, 1, &one), fmi2OK);
    EXPECT_ERROR(A.DoStep(c, 0, 0.015, 0));
    EXPECT_ERROR(A.DoStep(c, 0, 0.0, 0));
    EXPECT_ERROR(A.DoStep(c, 0, NAN, 0));
    EXPECT_ERROR(A.DoStep(c, 0.5, 0.01, 0));
    assert_int_equal(A.DoStep(c, 0, 0.03, 0), fmi2OK);
    /* unit outputs of units not fitted read 0 */
    {
        const fmi2ValueReference vu = GWB_VR_UNIT(3) + GWB_UO_PREC;
        y = 1;
        assert_int_equal(A.GetReal(c, &vu, 1, &y), fmi2OK);
        assert_true(y == 0.0);
    }
    assert_int_equal(A.Terminate(c), fmi2OK);
    EXPECT_ERROR(A.DoStep(c, 0.03, 0.01, 0));
    assert_int_equal(A.Reset(c), fmi2OK);
    assert_int_equal(A.GetReal(c, &vmass, 1, &y), fmi2OK);
    assert_true(y == 2000.0);
    start(c);
    assert_int_equal(A.DoStep(c, 0, 0.01, 0), fmi2OK);
    A.FreeInstance(c);
    assert_int_equal(A.DoStep(NULL, 0, 0.01, 0), fmi2Error);
    A.FreeInstance(NULL);
    assert_int_equal(log_bad_format, 0);
}

/* ---- the PTO law per unit, FMU state across FMI states and parameters, integrity ------------ */

/* unit 2 with a sine spring, reactive damping, torque and power ratings and
 * limiting damping (unit 1 keeps the defaults) equals gw_body_sim told the
 * same laws through the C API (gw_body_sim_set_pto_law), bit for bit */
static void unit_pto_law_equals_gw_body_sim(void **state)
{
    (void)state;
    const refcase rc = {GW_DOF_ALL, 2, 1, {0.1, 0.2, 0.3}, GW_GYRO_FULL};
    const unsigned u1 = GWB_VR_UNIT(1);
    const fmi2ValueReference vr[6] = {u1 + GWB_U_PTO_C, u1 + GWB_U_PTO_TMAX, u1 + GWB_U_PTO_PMAX, u1 + GWB_U_PTO_X0,
                                      u1 + GWB_U_PTO_INV_SPAN, u1 + GWB_U_PTO_GAIN};
    const double val[6] = {-2.5, 700.0, 1500.0, 0.5, 1.0 / 0.4, 3.0};
    const fmi2ValueReference vspring = GWB_VR_INT_SPRING + 1, vreact = GWB_VR_BOOL_REACTIVE + 1;
    fmi2Component c = fmu_case_setup("law", &rc);
    gw_body_sim *s = ref_sim(&rc);
    gw_pto_law law;
    double fo[NOUT], ro[NOUT], t = 0;
    assert_int_equal(A.SetReal(c, vr, 6, val), fmi2OK);
    assert_int_equal(A.SetInteger(c, &vspring, 1, &(fmi2Integer){1}), fmi2OK);
    assert_int_equal(A.SetupExperiment(c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
    assert_int_equal(A.EnterInitializationMode(c), fmi2OK);
    EXPECT_ERROR(A.ExitInitializationMode(c)); /* negative damping without pto_reactive, named */
    assert_non_null(strstr(log_last, "unit[2].pto_damping"));
    /* the library's reason (gw_pto_law_check_reason), its field as the unit's variable */
    assert_non_null(strstr(log_last, ": unit[2].pto_damping: must be >= 0 unless unit[2].pto_reactive = 1"));
    assert_int_equal(A.SetBoolean(c, &vreact, 1, &(fmi2Boolean){fmi2True}), fmi2OK);
    {
        fmi2Boolean b = fmi2False;
        assert_int_equal(A.GetBoolean(c, &vreact, 1, &b), fmi2OK);
        assert_true(b == fmi2True);
    }
    assert_int_equal(A.ExitInitializationMode(c), fmi2OK);
    gw_assert_ok(gw_pto_law_init(&law));
    law.spring = GW_PTO_SPRING_SINE;
    law.reactive = 1;
    law.stiffness = (gw_real)57.02;
    law.damping = (gw_real)-2.5;
    law.torque_max = (gw_real)700.0;
    law.power_max = (gw_real)1500.0;
    law.limit_onset = (gw_real)0.5;
    law.limit_inv_span = (gw_real)(1.0 / 0.4);
    law.limit_gain = (gw_real)3.0;
    gw_assert_ok(gw_body_sim_set_pto_law(s, 1, &law));
    for (int k = 0; k < 300; ++k) {
        assert_int_equal(A.DoStep(c, t, 0.01, fmi2True), fmi2OK);
        t += 0.01;
        gw_assert_ok(gw_body_sim_step(s, 1));
        assert_int_equal(A.GetReal(c, OUT_VR, NOUT, fo), fmi2OK);
        ref_outputs(s, rc.nu, ro);
        assert_same(fo, ro, NOUT, t);
    }
    gw_body_sim_free(s);
    A.FreeInstance(c);
    assert_int_equal(log_bad_format, 0);
}

static void body_state_modes_parameters_and_integrity(void **state)
{
    (void)state;
    enum { N = 60 };
    static double want[NOUT * N], got[NOUT * N];
    const refcase rc = {GW_DOF_ALL, 2, 1, {0.1, 0.2, 0.3}, GW_GYRO_LINEAR};
    fmi2Component c = fmu_case("saver", &rc);
    fmi2FMUstate st = NULL, st2 = NULL, s_inst = NULL;
    const fmi2ValueReference vf = GWB_VR_FORCE + 4, vc = GWB_VR_UNIT(1) + GWB_U_PTO_C,
                             vspring = GWB_VR_INT_SPRING, vreact = GWB_VR_BOOL_REACTIVE + 1;
    double t = 0, t_saved;
    size_t n = 0;
    run_outputs(c, &t, 20, got);
    assert_int_equal(A.SetReal(c, &vf, 1, &(double){100.0}), fmi2OK);
    assert_int_equal(A.GetFMUstate(c, &st), fmi2OK);
    t_saved = t;
    run_outputs(c, &t, N, want);
    /* fmusim's resume: restored right after fmi2Instantiate (defaults: one
     * unit, no radiation), the state's parameters adopted and reported */
    {
        fmi2Component d = make("resume");
        fmi2Integer nu = 0;
        const fmi2ValueReference vnu = 1;
        assert_int_equal(A.GetFMUstate(d, &s_inst), fmi2OK);
        assert_int_equal(A.SetFMUstate(d, st), fmi2OK);
        assert_int_equal(A.GetInteger(d, &vnu, 1, &nu), fmi2OK);
        assert_int_equal(nu, 2);
        t = t_saved;
        run_outputs(d, &t, N, got);
        assert_memory_equal(want, got, sizeof want);
        /* and back to its own instantiated state */
        assert_int_equal(A.SetFMUstate(d, s_inst), fmi2OK);
        assert_int_equal(A.GetInteger(d, &vnu, 1, &nu), fmi2OK);
        assert_int_equal(nu, 1);
        start(d);
        A.FreeInstance(d);
    }
    /* other PTO (or drag) parameters in step mode: refused, named, the FMU unchanged */
#ifdef GWB_BODY_PARITY
    const int nother = 4;
    const fmi2ValueReference vq = GWB_VR_QDAMP + 4;
#else
    const int nother = 3;
#endif
    for (int k = 0; k < nother; ++k) {
        fmi2Component d = fmu_case_setup("other", &rc);
        double before[3 * NOUT], after[NOUT], td = 0;
        if (k == 0) assert_int_equal(A.SetReal(d, &vc, 1, &(double){39.0}), fmi2OK);
        if (k == 1) assert_int_equal(A.SetInteger(d, &vspring, 1, &(fmi2Integer){1}), fmi2OK);
        if (k == 2) assert_int_equal(A.SetBoolean(d, &vreact, 1, &(fmi2Boolean){fmi2True}), fmi2OK);
#ifdef GWB_BODY_PARITY
        if (k == 3) assert_int_equal(A.SetReal(d, &vq, 1, &(double){500.0}), fmi2OK);
#endif
        start(d);
        run_outputs(d, &td, 3, before);
        EXPECT_ERROR(A.SetFMUstate(d, st));
        assert_non_null(strstr(log_last, "other parameters"));
        assert_non_null(strstr(log_last, k == 0 ? "unit[2].pto_damping" : k == 1 ? "unit[1].pto_spring" :
                                         k == 2 ? "unit[2].pto_reactive" : "quadratic_damping[5]"));
        assert_int_equal(A.GetReal(d, OUT_VR, NOUT, after), fmi2OK);
        assert_memory_equal(before + 2 * NOUT, after, sizeof after);
        A.FreeInstance(d);
    }
    /* every byte covered: a flipped bit anywhere is refused (force block included) */
    assert_int_equal(A.SerializedFMUstateSize(c, st, &n), fmi2OK);
    fmi2Byte *buf = malloc(n);
    assert_non_null(buf);
    assert_int_equal(A.SerializeFMUstate(c, st, buf, n), fmi2OK);
    for (size_t i = 0; i < n; ++i) {
        buf[i] = (fmi2Byte)(buf[i] ^ 0x10);
        if (A.DeSerializeFMUstate(c, buf, n, &st2) == fmi2OK && A.SetFMUstate(c, st2) == fmi2OK)
            fail_msg("a state with byte %zu flipped was restored", i);
        buf[i] = (fmi2Byte)(buf[i] ^ 0x10);
    }
    assert_int_equal(A.DeSerializeFMUstate(c, buf, n, &st2), fmi2OK);
    assert_int_equal(A.SetFMUstate(c, st2), fmi2OK);
    t = t_saved;
    run_outputs(c, &t, N, got);
    assert_memory_equal(want, got, sizeof want);
    free(buf);
    A.FreeFMUstate(c, &st);
    A.FreeFMUstate(c, &st2);
    A.FreeFMUstate(c, &s_inst);
    A.FreeInstance(c);
    assert_int_equal(log_bad_format, 0);
}

/* radiation_file naming a device or a FIFO is refused at once */
static void body_radiation_file_must_be_regular(void **state)
{
    (void)state;
    const char *dir = getenv("GW_FMU_DIR");
    char res[2048], uri[2100], path[2100];
    const fmi2ValueReference vs = 0;
    snprintf(res, sizeof res, "%s/hostile_resources", dir);
    snprintf(uri, sizeof uri, "file://%s", res);
    (void)mkdir(res, 0700);
    for (int k = 0; k < 2; ++k) {
        fmi2Component c = A.Instantiate("hostile", fmi2CoSimulation, A.guid, uri, &CB, fmi2False, fmi2False);
        const fmi2String file = k == 0 ? "zero.csv" : "fifo.csv";
        snprintf(path, sizeof path, "%s/%s", res, file);
        (void)unlink(path);
        if (k == 0) assert_int_equal(symlink("/dev/zero", path), 0);
        else assert_int_equal(mkfifo(path, 0600), 0);
        assert_non_null(c);
        assert_int_equal(A.SetString(c, &vs, 1, &file), fmi2OK);
        assert_int_equal(A.SetupExperiment(c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
        assert_int_equal(A.EnterInitializationMode(c), fmi2OK);
        EXPECT_ERROR(A.ExitInitializationMode(c));
        assert_non_null(strstr(log_last, "not a regular file"));
        A.FreeInstance(c);
        assert_int_equal(unlink(path), 0);
    }
    assert_int_equal(rmdir(res), 0);
}

#ifdef GWB_BODY_PARITY
/* v0.3 body parity through the FMU (API.md "v0.3 additions"): unit 1 with
 * losses, unit 2 with an end stop at 0.3 rad of other constants and a
 * commanded PTO torque equal gw_body_sim told the same through the C API,
 * bit for bit, including the electrical power per unit and of the vehicle */
static void unit_losses_endstop_torque_equal_gw_body_sim(void **state)
{
    (void)state;
    const refcase rc = {GW_DOF_ALL, 2, 1, {0.1, 0.2, 0.3}, GW_GYRO_FULL};
    fmi2Component c = fmu_case_setup("parity", &rc);
    gw_body_sim *s = ref_sim_limit(&rc, 0.3);
    const unsigned u0 = GWB_VR_UNIT(0), u1 = GWB_VR_UNIT(1);
    const fmi2ValueReference vr[7] = {u0 + GWB_U_ETA_G, u0 + GWB_U_BEAR_V, u0 + GWB_U_BEAR_C, u1 + GWB_U_LIMIT,
                                      u1 + GWB_U_STOP_K, u1 + GWB_U_STOP_B, u1 + GWB_U_TORQUE_CMD};
    const double val[7] = {0.9, 0.002, 0.05, 0.3, 5.0e4, 0.5, 3.0};
    const fmi2ValueReference ve[3] = {u0 + GWB_UO_ELEC, u1 + GWB_UO_ELEC, GWB_VR_NET_ELEC};
    gw_sim_loss_params loss;
    double fo[NOUT], ro[NOUT], e[3], t = 0;
    assert_int_equal(A.SetReal(c, vr, 7, val), fmi2OK);
    start(c);
    gw_assert_ok(gw_sim_loss_params_init(&loss));
    loss.generator_efficiency = (gw_real)0.9;
    loss.bearing_viscous = (gw_real)0.002;
    loss.bearing_coulomb = (gw_real)0.05;
    gw_assert_ok(gw_body_sim_set_losses(s, 0, &loss));
    gw_assert_ok(gw_body_sim_set_endstop(s, 1, (gw_real)5.0e4, (gw_real)0.5));
    gw_assert_ok(gw_body_sim_set_pto_torque(s, 1, (gw_real)3.0));
    for (int k = 0; k < 400; ++k) {
        GWT_OUT(gw_sim_power, pw);
        assert_int_equal(A.DoStep(c, t, 0.01, fmi2True), fmi2OK);
        t += 0.01;
        gw_assert_ok(gw_body_sim_step(s, 1));
        assert_int_equal(A.GetReal(c, OUT_VR, NOUT, fo), fmi2OK);
        ref_outputs(s, rc.nu, ro);
        assert_same(fo, ro, NOUT, t);
        assert_int_equal(A.GetReal(c, ve, 3, e), fmi2OK);
        for (size_t u = 0; u <= 2; ++u) {
            gw_assert_ok(gw_body_sim_get_power(s, u, &pw));
            assert_memory_equal(&e[u], &(double){pw.net_electrical_power}, sizeof(double));
        }
    }
    assert_true(fo[19] > 0); /* endstop_loss: unit 2 hit its stop */
    assert_true(fo[20] > 0); /* friction_loss of unit 1's bearings */
    gw_body_sim_free(s);
    A.FreeInstance(c);
    assert_int_equal(log_bad_format, 0);
}

/* quadratic_damping[1..6] through the FMU equal gw_body_sim_set_quadratic_damping
 * bit for bit (every output and drag_loss); the energy balance of the FMU's
 * own outputs closes with drag_loss (body.h: to truncation, here 1e-6 of the
 * excitation work) and not without it; the FMU's state of another drag is
 * refused (body_state_modes_parameters_and_integrity); a negative coefficient
 * of an active DOF is refused at fmi2ExitInitializationMode, named, and one
 * of an inactive DOF is ignored as by the C API */
static void quadratic_damping_equals_gw_body_sim(void **state)
{
    (void)state;
    const refcase rc = {GW_DOF_ALL, 2, 1, {0.1, 0.2, 0.3}, GW_GYRO_FULL};
    fmi2Component c = fmu_case_setup("drag", &rc);
    gw_body_sim *s = ref_sim_limit(&rc, 0.0);
    fmi2ValueReference vq[6];
    const double bq[6] = {800.0, 300.0, 6000.0, 40.0, 900.0, 25.0};
    const gw_real bqr[6] = {800.0, 300.0, 6000.0, 40.0, 900.0, 25.0};
    const fmi2ValueReference vd = GWB_VR_DRAG_LOSS;
    double fo[NOUT], ro[NOUT], dl = 0, e0 = 0, t = 0;
    for (unsigned i = 0; i < 6; ++i) vq[i] = GWB_VR_QDAMP + i;
    assert_int_equal(A.SetReal(c, vq, 6, bq), fmi2OK);
    start(c);
    gw_assert_ok(gw_body_sim_set_quadratic_damping(s, bqr));
    assert_int_equal(A.GetReal(c, OUT_VR, NOUT, fo), fmi2OK);
    e0 = fo[12 + 9]; /* initial mechanical energy */
    for (int k = 0; k < 1500; ++k) {
        GWT_OUT(gw_body_energy, e);
        assert_int_equal(A.DoStep(c, t, 0.01, fmi2True), fmi2OK);
        t += 0.01;
        gw_assert_ok(gw_body_sim_step(s, 1));
        assert_int_equal(A.GetReal(c, OUT_VR, NOUT, fo), fmi2OK);
        ref_outputs(s, rc.nu, ro);
        assert_same(fo, ro, NOUT, t);
        gw_assert_ok(gw_body_sim_get_energy(s, &e));
        assert_int_equal(A.GetReal(c, &vd, 1, &dl), fmi2OK);
        assert_memory_equal(&dl, &(double){e.drag_loss}, sizeof(double));
    }
    {
        const double *en = fo + 12; /* excitation, external, pto, radiated, damping, restoring, motor, endstop,
                                       friction, mechanical */
        double supplied = en[0] + en[1] + en[6];
        double spent = en[9] - e0 + en[2] + en[3] + en[4] + en[5] + en[7] + en[8] + dl;
        assert_true(dl > 0.05 * en[0]); /* the drag takes a good part of the wave's work */
        gw_assert_near(supplied, spent, 1e-6, 0);
        assert_true(fabs(supplied - (spent - dl)) > 1e3 * fabs(supplied - spent));
    }
    A.FreeInstance(c);
    gw_body_sim_free(s);
    /* a negative coefficient: refused on an active DOF (named), ignored on an inactive one */
    for (int k = 0; k < 2; ++k) {
        const refcase rm = {k ? (unsigned)(GW_DOF_ALL & ~GW_DOF_HEAVE) : GW_DOF_ALL, 1, 0, {0, 0, 0}, GW_GYRO_FULL};
        fmi2Component d = fmu_case_setup(k ? "inactive" : "negative", &rm);
        const fmi2ValueReference v3 = GWB_VR_QDAMP + 2;
        assert_int_equal(A.SetReal(d, &v3, 1, &(double){-2.0}), fmi2OK);
        assert_int_equal(A.SetupExperiment(d, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
        assert_int_equal(A.EnterInitializationMode(d), fmi2OK);
        if (k == 0) {
            EXPECT_ERROR(A.ExitInitializationMode(d));
            assert_non_null(strstr(log_last, "quadratic_damping[3]"));
        } else {
            assert_int_equal(A.ExitInitializationMode(d), fmi2OK);
            assert_int_equal(A.DoStep(d, 0.0, 0.01, fmi2True), fmi2OK);
        }
        A.FreeInstance(d);
    }
    assert_int_equal(log_bad_format, 0);
}
#endif

int main(void)
{
    out_refs();
    if (load_fmu("gyrowec_body") != 0) return 1;
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(defaults_equal_gw_body_sim),
        cmocka_unit_test(two_units_csv_radiation_mask_equal_gw_body_sim),
        cmocka_unit_test(hull_alone_equals_gw_body_sim),
        cmocka_unit_test(state_restore_replays_bit_for_bit),
        cmocka_unit_test(wrong_order_and_bad_values_are_errors),
        cmocka_unit_test(unit_pto_law_equals_gw_body_sim),
        cmocka_unit_test(body_state_modes_parameters_and_integrity),
        cmocka_unit_test(body_radiation_file_must_be_regular),
#ifdef GWB_BODY_PARITY
        cmocka_unit_test(unit_losses_endstop_torque_equal_gw_body_sim),
        cmocka_unit_test(quadratic_damping_equals_gw_body_sim),
#endif
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    dlclose(A.dl);
    return rc;
}
