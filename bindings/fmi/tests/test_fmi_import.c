/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * fmi: a minimal FMI 2.0 co-simulation importer (dlopen of the unpacked
 * gyrowec_gyro_wec.fmu) that checks the FMU against gw_sim: the paper case
 * through the FMU equals gw_sim bit for bit (internal wave, external inputs,
 * radiation from the CSV resource, communication steps of several dt); a
 * restored FMU state replays bit for bit (also serialised into another
 * instance); calls in the wrong order, unknown references and bad values
 * give fmi2Error with a logged message (passed as a "%s" argument), never a
 * crash; the quadratic hull drag (hull_quadratic_damping, drag_loss) equals
 * gw_sim_set_quadratic_damping bit for bit and drag_loss is the integral of
 * b_q |pitch_rate|^3 of the FMU's own outputs. The unpacked FMU directory
 * comes from GW_FMU_DIR.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gyrowec/sim_io.h>

#include "fmi_importer.h"

static int load(void) { return load_fmu("gyrowec_gyro_wec"); }

/* value references (fmu_vars.h) */
enum { VR_DT = 0, VR_HULL_I = 1, VR_HULL_G = 3, VR_STOP_K = 12, VR_PTO_K = 14, VR_PTO_C = 15, VR_PTO_TMAX = 16,
       VR_ETA_G = 17, VR_WAVE_A = 22, VR_PTO_PMAX = 29, VR_PTO_X0 = 30, VR_PTO_INV_SPAN = 31, VR_PTO_GAIN = 32,
       VR_HULL_BQ = 33, VR_MOMENT = 50, VR_TORQUE = 51, VR_PITCH = 60, VR_DRAG_LOSS = 70 };
enum { VI_SPRING = 3, VB_REACTIVE = 1 };
static const fmi2ValueReference OUT_VR[7] = {60, 61, 62, 63, 64, 65, 66};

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

/* the reference gw_sim of the paper case; limit: gimbal end stops [rad] (0: none) */
static gw_sim *ref_sim_limit(int wave_on, double limit)
{
    gw_sim_params sp;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_pto_params pto;
    gw_wave_component wc = gw_paper_component();
    gw_wave wave = {wave_on ? 1u : 0u, &wc};
    gw_sim *s = NULL;
    gw_sim_params_init(&sp);
    gw_paper_hull(&hull);
    gw_paper_gyro(&gyro);
    if (limit > 0) gyro.precession_limit = limit;
    gw_pto_params_init(&pto);
    pto.stiffness = 57.02;
    pto.damping = 40.0;
    gw_assert_ok(gw_sim_create(&sp, &hull, &gyro, &pto, &wave, &s));
    return s;
}

static gw_sim *ref_sim(int wave_on) { return ref_sim_limit(wave_on, 0.0); }

static void ref_outputs(gw_sim *s, double out[7])
{
    const unsigned long m = GW_SIM_MASK(GW_SIM_CH_PITCH) | GW_SIM_MASK(GW_SIM_CH_PITCH_RATE) |
                            GW_SIM_MASK(GW_SIM_CH_PRECESSION) | GW_SIM_MASK(GW_SIM_CH_PRECESSION_RATE) |
                            GW_SIM_MASK(GW_SIM_CH_PTO_POWER) | GW_SIM_MASK(GW_SIM_CH_MOTOR_TORQUE) |
                            GW_SIM_MASK(GW_SIM_CH_PTO_ENERGY);
    gw_real v[7];
    gw_assert_ok(gw_sim_sample(s, m, v));
    /* channel order: pitch, pitch_rate, precession, precession_rate, pto_power, motor_torque, pto_energy */
    out[0] = v[0], out[1] = v[1], out[2] = v[2], out[3] = v[3], out[4] = v[4], out[5] = v[6], out[6] = v[5];
}

static void assert_same(const double *a, const double *b, int n, double t)
{
    for (int i = 0; i < n; ++i)
        if (memcmp(&a[i], &b[i], sizeof(double)) != 0)
            fail_msg("t = %g: output %d differs: %.17g vs %.17g", t, i, a[i], b[i]);
}

static void version_and_platform(void **state)
{
    (void)state;
    assert_string_equal(A.GetVersion(), "2.0");
    assert_string_equal(A.GetTypesPlatform(), "default");
}

static void paper_case_equals_gw_sim(void **state)
{
    (void)state;
    /* communication steps of 1 dt and of 5 dt */
    for (int k = 1; k <= 5; k += 4) {
        fmi2Component c = make("paper");
        gw_sim *s = ref_sim(1);
        double y[7], r[7], t = 0, h = 0.01 * k;
        start(c);
        for (int i = 0; i < 4000 / k; ++i) {
            assert_int_equal(A.DoStep(c, t, h, fmi2True), fmi2OK);
            t = (i + 1) * h;
            gw_assert_ok(gw_sim_step(s, (size_t)k));
            assert_int_equal(A.GetReal(c, OUT_VR, 7, y), fmi2OK);
            ref_outputs(s, r);
            assert_same(y, r, 7, t);
        }
        /* physics: after 40 s the PTO has absorbed energy, the hull pitches */
        assert_true(y[5] > 1e3);
        {
            double tl = 0;
            assert_int_equal(A.GetRealStatus(c, fmi2LastSuccessfulTime, &tl), fmi2OK);
            gw_assert_near(tl, 40.0, 1e-12, 0);
        }
        assert_int_equal(A.Terminate(c), fmi2OK);
        A.FreeInstance(c);
        gw_sim_free(s);
    }
    assert_int_equal(log_bad_format, 0);
}

static void inputs_and_csv_radiation_equal_gw_sim(void **state)
{
    (void)state;
    fmi2Component c = make("inputs"), d = make("csv");
    gw_sim *s = ref_sim(0), *w = ref_sim(1);
    const fmi2ValueReference vin[3] = {VR_WAVE_A, VR_MOMENT, VR_TORQUE};
    const double in[3] = {0.0, 1500.0, -20.0};
    const fmi2ValueReference vs = 0, vo = 0;
    const fmi2String file = "radiation_paper.csv";
    const fmi2Integer order0 = 0;
    double y[7], r[7], t = 0;
    assert_int_equal(A.SetReal(c, vin, 3, in), fmi2OK);
    start(c);
    gw_assert_ok(gw_sim_set_moment(s, 1500.0));
    gw_assert_ok(gw_sim_set_pto_torque(s, -20.0));
    /* radiation from the CSV resource (the order parameter is then ignored) */
    assert_int_equal(A.SetString(d, &vs, 1, &file), fmi2OK);
    assert_int_equal(A.SetInteger(d, &vo, 1, &order0), fmi2OK);
    start(d);
    for (int i = 0; i < 500; ++i) {
        double u = 1500.0 * cos(0.1 * i), yd[7], rw[7];
        assert_int_equal(A.SetReal(c, &vin[1], 1, &u), fmi2OK);
        gw_assert_ok(gw_sim_set_moment(s, u));
        assert_int_equal(A.DoStep(c, t, 0.02, fmi2False), fmi2OK);
        assert_int_equal(A.DoStep(d, t, 0.02, fmi2False), fmi2OK);
        t += 0.02;
        gw_assert_ok(gw_sim_step(s, 2));
        gw_assert_ok(gw_sim_step(w, 2));
        assert_int_equal(A.GetReal(c, OUT_VR, 7, y), fmi2OK);
        ref_outputs(s, r);
        assert_same(y, r, 7, t);
        assert_int_equal(A.GetReal(d, OUT_VR, 7, yd), fmi2OK);
        ref_outputs(w, rw);
        assert_same(yd, rw, 7, t);
    }
    A.FreeInstance(c);
    A.FreeInstance(d);
    gw_sim_free(s);
    gw_sim_free(w);
}

static void run_outputs(fmi2Component c, double *t, int n, double *out)
{
    for (int i = 0; i < n; ++i) {
        assert_int_equal(A.DoStep(c, *t, 0.01, fmi2False), fmi2OK);
        *t += 0.01;
        assert_int_equal(A.GetReal(c, OUT_VR, 7, out + 7 * i), fmi2OK);
    }
}

static void state_restore_replays_bit_for_bit(void **state)
{
    (void)state;
    enum { N = 300 };
    static double first[7 * N], again[7 * N], other[7 * N];
    fmi2Component c = make("a"), d = make("b"), e = make("other");
    fmi2FMUstate st = NULL, st2 = NULL, st3 = NULL;
    double t = 0, t_saved, u = 250.0;
    size_t n = 0;
    const fmi2ValueReference vi = VR_HULL_I, vm = VR_MOMENT;
    const double inertia = 5000.0;
    start(c);
    start(d);
    assert_int_equal(A.SetReal(e, &vi, 1, &inertia), fmi2OK);
    start(e);
    for (int i = 0; i < 123; ++i) {
        assert_int_equal(A.DoStep(c, t, 0.01, fmi2False), fmi2OK);
        t += 0.01;
    }
    assert_int_equal(A.SetReal(c, &vm, 1, &u), fmi2OK);
    assert_int_equal(A.GetFMUstate(c, &st), fmi2OK);
    t_saved = t;
    run_outputs(c, &t, N, first);
    /* the input changed after the save comes back with the state */
    u = -999.0;
    assert_int_equal(A.SetReal(c, &vm, 1, &u), fmi2OK);
    assert_int_equal(A.SetFMUstate(c, st), fmi2OK);
    t = t_saved;
    run_outputs(c, &t, N, again);
    assert_same(first, again, 7 * N, t);
    /* reuse of an existing state object */
    assert_int_equal(A.GetFMUstate(c, &st), fmi2OK);
    /* serialised into another instance with the same parameters */
    assert_int_equal(A.SetFMUstate(c, st), fmi2OK);
    assert_int_equal(A.SerializedFMUstateSize(c, st, &n), fmi2OK);
    fmi2Byte *buf = malloc(n);
    assert_non_null(buf);
    assert_int_equal(A.SerializeFMUstate(c, st, buf, n), fmi2OK);
    assert_int_equal(A.SerializeFMUstate(c, st, buf, n - 1), fmi2Error);
    assert_int_equal(A.DeSerializeFMUstate(d, buf, n, &st2), fmi2OK);
    assert_int_equal(A.SetFMUstate(d, st2), fmi2OK);
    t = t_saved + N * 0.01;
    {
        double tn = 0;
        assert_int_equal(A.GetRealStatus(d, fmi2LastSuccessfulTime, &tn), fmi2OK);
        assert_true(fabs(tn - t) < 1e-9);
        t = tn;
    }
    run_outputs(d, &t, N, other);
    t = t_saved + N * 0.01;
    run_outputs(c, &t, N, again);
    assert_same(again, other, 7 * N, t);
    /* an FMU with other parameters refuses the state */
    log_count = 0;
    assert_int_equal(A.DeSerializeFMUstate(e, buf, n, &st3), fmi2OK);
    assert_int_equal(A.SetFMUstate(e, st3), fmi2Error);
    assert_true(log_count > 0);
    assert_non_null(strstr(log_last, "other parameters"));
    /* corrupt and truncated serialisations */
    assert_int_equal(A.DeSerializeFMUstate(d, buf, n - 1, &st3), fmi2Error);
    assert_int_equal(A.DeSerializeFMUstate(d, buf, 10, &st3), fmi2Error);
    buf[n / 2] ^= 0x40;
    assert_int_equal(A.DeSerializeFMUstate(d, buf, n, &st3), fmi2OK);
    assert_int_equal(A.SetFMUstate(d, st3), fmi2Error); /* checksum */
    memset(buf, 0x33, n);
    assert_int_equal(A.DeSerializeFMUstate(d, buf, n, &st3), fmi2Error);
    assert_int_equal(A.SetFMUstate(d, NULL), fmi2Error);
    assert_int_equal(A.FreeFMUstate(c, &st), fmi2OK);
    assert_null(st);
    assert_int_equal(A.FreeFMUstate(c, &st), fmi2OK); /* NULL: no-op */
    assert_int_equal(A.FreeFMUstate(d, &st2), fmi2OK);
    assert_int_equal(A.FreeFMUstate(e, &st3), fmi2OK);
    free(buf);
    A.FreeInstance(c);
    A.FreeInstance(d);
    A.FreeInstance(e);
    assert_int_equal(log_bad_format, 0);
}

static void wrong_order_and_bad_values_are_errors(void **state)
{
    (void)state;
    const fmi2ValueReference vdt = VR_DT, vi = VR_HULL_I, vm = VR_MOMENT, vp = VR_PITCH, bad = 777, vmodel = 1;
    const double one = 1.0, neg = -1.0, nan_ = NAN, inf_ = INFINITY;
    const fmi2Integer model7 = 7;
    double y;
    /* instantiation */
    assert_null(A.Instantiate("x", fmi2CoSimulation, "{not-the-guid}", A.resources, &CB, 0, 0));
    assert_null(A.Instantiate("x", fmi2ModelExchange, A.guid, A.resources, &CB, 0, 0));
    assert_null(A.Instantiate("", fmi2CoSimulation, A.guid, A.resources, &CB, 0, 0));
    assert_null(A.Instantiate("x", fmi2CoSimulation, A.guid, A.resources, NULL, 0, 0));
    {
        const fmi2CallbackFunctions nomem = {logger, NULL, NULL, NULL, NULL};
        assert_null(A.Instantiate("x", fmi2CoSimulation, A.guid, A.resources, &nomem, 0, 0));
    }
    fmi2Component c = make("order");
    /* before initialisation */
    EXPECT_ERROR(A.DoStep(c, 0, 0.01, 0));
    EXPECT_ERROR(A.ExitInitializationMode(c));
    EXPECT_ERROR(A.GetReal(c, &vp, 1, &y));
    EXPECT_ERROR(A.Terminate(c));
    {
        /* FMI 2.0 allows FMU states in every state, instantiated included
         * (issue 20: fmusim restores one right after fmi2Instantiate) */
        fmi2FMUstate s = NULL;
        assert_int_equal(A.GetFMUstate(c, &s), fmi2OK);
        assert_int_equal(A.FreeFMUstate(c, &s), fmi2OK);
    }
    /* bad references and values */
    EXPECT_ERROR(A.SetReal(c, &bad, 1, &one));
    EXPECT_ERROR(A.GetReal(c, &bad, 1, &y));
    EXPECT_ERROR(A.SetReal(c, &vp, 1, &one)); /* output */
    EXPECT_ERROR(A.SetReal(c, &vi, 1, &nan_));
    EXPECT_ERROR(A.SetReal(c, &vm, 1, &inf_));
    EXPECT_ERROR(A.SetReal(c, &vi, 1, NULL));
    EXPECT_ERROR(A.SetInteger(c, &vmodel, 1, &model7));
    EXPECT_ERROR(A.SetDebugLogging(c, fmi2True, 1, (const fmi2String[]){"logNoSuchThing"}));
    assert_int_equal(A.SetDebugLogging(c, fmi2True, 0, NULL), fmi2OK);
    /* an invalid parameter is reported when the simulator is built */
    assert_int_equal(A.SetReal(c, &vi, 1, &neg), fmi2OK);
    assert_int_equal(A.SetupExperiment(c, 0, 0, 0.0, 0, 0), fmi2OK);
    assert_int_equal(A.EnterInitializationMode(c), fmi2OK);
    EXPECT_ERROR(A.EnterInitializationMode(c));
    EXPECT_ERROR(A.ExitInitializationMode(c));
    assert_non_null(strstr(log_last, "hull parameters"));
    assert_int_equal(A.SetReal(c, &vi, 1, &one), fmi2OK); /* fixed: still in initialisation mode */
    assert_int_equal(A.ExitInitializationMode(c), fmi2OK);
    EXPECT_ERROR(A.ExitInitializationMode(c));
    EXPECT_ERROR(A.SetupExperiment(c, 0, 0, 0.0, 0, 0));
    /* parameters are fixed in step mode; inputs are not */
    EXPECT_ERROR(A.SetReal(c, &vdt, 1, &one));
    EXPECT_ERROR(A.SetInteger(c, &vmodel, 1, &(fmi2Integer){1}));
    assert_int_equal(A.SetReal(c, &vm, 1, &one), fmi2OK);
    /* communication steps: multiples of dt at the FMU's own time */
    EXPECT_ERROR(A.DoStep(c, 0, 0.015, 0));
    EXPECT_ERROR(A.DoStep(c, 0, 0.0, 0));
    EXPECT_ERROR(A.DoStep(c, 0, -0.01, 0));
    EXPECT_ERROR(A.DoStep(c, 0, NAN, 0));
    EXPECT_ERROR(A.DoStep(c, 0.5, 0.01, 0));
    assert_int_equal(A.DoStep(c, 0, 0.03, 0), fmi2OK);
    assert_int_equal(A.DoStep(c, 0.03, 0.01, 0), fmi2OK);
    /* terminated: no more steps; reset starts over with the start values */
    assert_int_equal(A.Terminate(c), fmi2OK);
    EXPECT_ERROR(A.DoStep(c, 0.04, 0.01, 0));
    EXPECT_ERROR(A.SetReal(c, &vm, 1, &one));
    assert_int_equal(A.Reset(c), fmi2OK);
    assert_int_equal(A.GetReal(c, &vi, 1, &y), fmi2OK);
    assert_true(y == 5418.0);
    start(c);
    assert_int_equal(A.DoStep(c, 0, 0.01, 0), fmi2OK);
    A.FreeInstance(c);

    /* a diverging simulation: fmi2Error, then the error state until a good
     * state is restored */
    fmi2Component d = make("diverge");
    const fmi2ValueReference vg = VR_HULL_G;
    const double g = -1e9;
    fmi2FMUstate good = NULL;
    double t = 0;
    assert_int_equal(A.SetReal(d, &vg, 1, &g), fmi2OK);
    start(d);
    assert_int_equal(A.GetFMUstate(d, &good), fmi2OK);
    int failed = 0;
    for (int i = 0; i < 100000 && !failed; ++i) {
        fmi2Status st = A.DoStep(d, t, 0.01, 0);
        if (st == fmi2Error) failed = 1;
        else t += 0.01;
    }
    assert_true(failed);
    EXPECT_ERROR(A.DoStep(d, t, 0.01, 0));
    assert_int_equal(A.SetFMUstate(d, good), fmi2OK);
    assert_int_equal(A.DoStep(d, 0, 0.01, 0), fmi2OK);
    assert_int_equal(A.FreeFMUstate(d, &good), fmi2OK);
    A.FreeInstance(d);
    /* NULL instances */
    assert_int_equal(A.DoStep(NULL, 0, 0.01, 0), fmi2Error);
    assert_int_equal(A.GetReal(NULL, &vp, 1, &y), fmi2Error);
    A.FreeInstance(NULL);
    assert_int_equal(log_bad_format, 0);
}

/* ---- the PTO law through the FMU ---------------------------------------------------------- */

/* set a law's fields as the FMU's variables of gw_pto_law_check's names */
static void law_fields(gw_pto_law *law, gw_pto_spring spring, int reactive, double c, double tmax, double pmax,
                       double x0, double inv_span, double gain)
{
    gw_assert_ok(gw_pto_law_init(law));
    law->spring = spring;
    law->reactive = reactive;
    law->stiffness = 57.02;
    law->damping = c;
    law->torque_max = tmax;
    law->power_max = pmax;
    law->limit_onset = x0;
    law->limit_inv_span = inv_span;
    law->limit_gain = gain;
}

/* Through the FMU variables (1) a sine spring with reactive (negative)
 * damping and torque and power ratings, gimbal stops at 1.2 rad, and (2) a
 * linear spring with limiting damping equal gw_sim told the same laws
 * through the C API (gw_sim_set_pto_law), bit for bit. Physics: with c < 0
 * the PTO feeds energy in on balance; limiting damping holds the gimbal well
 * inside the 1.35 rad the paper case swings to. */
static void sine_spring_reactive_law_equals_gw_sim(void **state)
{
    (void)state;
    const fmi2ValueReference vr[4] = {VR_PTO_C, VR_PTO_TMAX, VR_PTO_PMAX, 11 /* gyro_precession_limit */};
    const double val[4] = {-2.0, 900.0, 2500.0, 1.2};
    const fmi2ValueReference vl[3] = {VR_PTO_X0, VR_PTO_INV_SPAN, VR_PTO_GAIN};
    const double lval[3] = {0.3, 5.0, 4.0};
    const fmi2ValueReference vspring = VI_SPRING, vreact = VB_REACTIVE;
    fmi2Component c = make("law"), lim = make("limiting"), plain = make("plain");
    gw_sim *s = ref_sim_limit(1, 1.2), *sl = ref_sim(1);
    gw_pto_law law;
    double y[7], r[7], yl[7], yp[7], t = 0, lmax = 0, pmax = 0;
    assert_int_equal(A.SetReal(c, vr, 4, val), fmi2OK);
    assert_int_equal(A.SetInteger(c, &vspring, 1, &(fmi2Integer){1}), fmi2OK);
    /* negative damping is refused unless reactive control is asked for, with the variables named */
    assert_int_equal(A.SetupExperiment(c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
    assert_int_equal(A.EnterInitializationMode(c), fmi2OK);
    EXPECT_ERROR(A.ExitInitializationMode(c));
    assert_non_null(strstr(log_last, "pto_damping"));
    assert_non_null(strstr(log_last, "pto_reactive"));
    /* the library's reason (gw_pto_law_check_reason), "law." shown as the FMU's "pto_" */
    assert_non_null(strstr(log_last, ": pto_damping: must be >= 0 unless pto_reactive = 1"));
    assert_int_equal(A.SetBoolean(c, &vreact, 1, &(fmi2Boolean){fmi2True}), fmi2OK);
    {
        fmi2Boolean b = fmi2False;
        assert_int_equal(A.GetBoolean(c, &vreact, 1, &b), fmi2OK);
        assert_true(b == fmi2True);
    }
    assert_int_equal(A.ExitInitializationMode(c), fmi2OK);
    law_fields(&law, GW_PTO_SPRING_SINE, 1, -2.0, 900.0, 2500.0, INFINITY, 0.0, 0.0);
    gw_assert_ok(gw_sim_set_pto_law(s, &law));
    assert_int_equal(A.SetReal(lim, vl, 3, lval), fmi2OK);
    start(lim);
    law_fields(&law, GW_PTO_SPRING_LINEAR, 0, 40.0, INFINITY, INFINITY, 0.3, 5.0, 4.0);
    gw_assert_ok(gw_sim_set_pto_law(sl, &law));
    start(plain);
    for (int i = 0; i < 6000; ++i) {
        assert_int_equal(A.DoStep(c, t, 0.01, fmi2True), fmi2OK);
        assert_int_equal(A.DoStep(lim, t, 0.01, fmi2True), fmi2OK);
        assert_int_equal(A.DoStep(plain, t, 0.01, fmi2True), fmi2OK);
        t += 0.01;
        gw_assert_ok(gw_sim_step(s, 1));
        gw_assert_ok(gw_sim_step(sl, 1));
        assert_int_equal(A.GetReal(c, OUT_VR, 7, y), fmi2OK);
        ref_outputs(s, r);
        assert_same(y, r, 7, t);
        assert_int_equal(A.GetReal(lim, OUT_VR, 7, yl), fmi2OK);
        ref_outputs(sl, r);
        assert_same(yl, r, 7, t);
        assert_int_equal(A.GetReal(plain, OUT_VR, 7, yp), fmi2OK);
        if (fabs(yl[2]) > lmax) lmax = fabs(yl[2]);
        if (fabs(yp[2]) > pmax) pmax = fabs(yp[2]);
    }
    assert_true(y[5] < 0 && yp[5] > 0); /* pto_energy: fed in with c < 0, absorbed with c > 0 */
    assert_true(pmax > 1.3 && lmax < 0.7);
    A.FreeInstance(c);
    A.FreeInstance(lim);
    A.FreeInstance(plain);
    gw_sim_free(s);
    gw_sim_free(sl);
    assert_int_equal(log_bad_format, 0);
}

/* ---- FMU state in every FMI state, other parameters, integrity -------------------------------- */

static void step_n(fmi2Component c, double *t, int n)
{
    for (int i = 0; i < n; ++i) {
        assert_int_equal(A.DoStep(c, *t, 0.01, fmi2False), fmi2OK);
        *t += 0.01;
    }
}

/* hull_quadratic_damping: the FMU equals gw_sim with gw_sim_set_quadratic_damping
 * bit for bit (outputs and drag_loss); drag_loss is the integral of
 * b_q |delta'|^3 over the FMU's own pitch-rate outputs (composite Simpson of
 * the samples every dt: 1e-4); a negative b_q is refused with the variable named */
static void quadratic_damping_equals_gw_sim(void **state)
{
    (void)state;
    enum { N = 3000 };
    const double bq = 2.0e4;
    const fmi2ValueReference vq = VR_HULL_BQ, vd = VR_DRAG_LOSS, vrate = 61;
    fmi2Component c = make("drag"), bad = make("negative drag");
    gw_sim *s = ref_sim(1);
    double y[7], r[7], t = 0, dl = 0, simpson = 0;
    assert_int_equal(A.SetReal(c, &vq, 1, &bq), fmi2OK);
    start(c);
    gw_assert_ok(gw_sim_set_quadratic_damping(s, bq));
    assert_int_equal(A.GetReal(c, &vd, 1, &dl), fmi2OK);
    assert_true(dl == 0.0);
    for (int i = 0; i <= N; ++i) {
        double rate;
        gw_sim_energy e;
        assert_int_equal(A.GetReal(c, &vrate, 1, &rate), fmi2OK);
        simpson += (i == 0 || i == N ? 1.0 : i % 2 ? 4.0 : 2.0) * bq * fabs(rate) * rate * rate;
        if (i == N) break;
        assert_int_equal(A.DoStep(c, t, 0.01, fmi2True), fmi2OK);
        t += 0.01;
        gw_assert_ok(gw_sim_step(s, 1));
        assert_int_equal(A.GetReal(c, OUT_VR, 7, y), fmi2OK);
        ref_outputs(s, r);
        assert_same(y, r, 7, t);
        memset(&e, 0, sizeof e);
        e.struct_size = sizeof e;
        gw_assert_ok(gw_sim_get_energy(s, &e));
        assert_int_equal(A.GetReal(c, &vd, 1, &dl), fmi2OK);
        assert_memory_equal(&dl, &(double){e.drag_loss}, sizeof(double));
    }
    simpson *= 0.01 / 3.0;
    assert_true(dl > 1e3);
    gw_assert_near(dl, simpson, 1e-4, 0);
    /* a negative coefficient: refused at fmi2ExitInitializationMode, named */
    assert_int_equal(A.SetReal(bad, &vq, 1, &(double){-1.0}), fmi2OK);
    assert_int_equal(A.SetupExperiment(bad, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
    assert_int_equal(A.EnterInitializationMode(bad), fmi2OK);
    EXPECT_ERROR(A.ExitInitializationMode(bad));
    assert_non_null(strstr(log_last, "hull_quadratic_damping"));
    A.FreeInstance(bad);
    A.FreeInstance(c);
    gw_sim_free(s);
    assert_int_equal(log_bad_format, 0);
}

static void state_calls_in_every_fmi_state(void **state)
{
    (void)state;
    enum { N = 200 };
    static double first[7 * N], again[7 * N];
    fmi2Component c = make("modes"), d = make("resume"), e = make("init");
    fmi2FMUstate s_inst = NULL, s_init = NULL, s_step = NULL, s_term = NULL, tmp = NULL;
    const fmi2ValueReference vm = VR_MOMENT, vi = VR_HULL_I;
    double t = 0, t_saved, y;
    size_t n = 0;
    /* instantiated: parameters are the state */
    assert_int_equal(A.SetReal(c, &vi, 1, &(double){5300.0}), fmi2OK);
    assert_int_equal(A.GetFMUstate(c, &s_inst), fmi2OK);
    /* initialisation mode (an input set there is part of it) */
    assert_int_equal(A.SetupExperiment(c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
    assert_int_equal(A.EnterInitializationMode(c), fmi2OK);
    assert_int_equal(A.SetReal(c, &vm, 1, &(double){120.0}), fmi2OK);
    assert_int_equal(A.GetFMUstate(c, &s_init), fmi2OK);
    assert_int_equal(A.SetFMUstate(c, s_init), fmi2OK);
    assert_int_equal(A.ExitInitializationMode(c), fmi2OK);
    /* step mode */
    step_n(c, &t, 77);
    assert_int_equal(A.GetFMUstate(c, &s_step), fmi2OK);
    t_saved = t;
    run_outputs(c, &t, N, first);
    /* terminated */
    assert_int_equal(A.Terminate(c), fmi2OK);
    assert_int_equal(A.GetFMUstate(c, &s_term), fmi2OK);
    assert_int_equal(A.SetFMUstate(c, s_term), fmi2OK);
    EXPECT_ERROR(A.DoStep(c, t, 0.01, fmi2False)); /* still terminated */
    /* a step-mode state brings a terminated FMU back to step mode, at its time */
    assert_int_equal(A.SetFMUstate(c, s_step), fmi2OK);
    t = t_saved;
    run_outputs(c, &t, N, again);
    assert_same(first, again, 7 * N, t);
    /* back to the instantiated state: the parameters of then, setup allowed again */
    assert_int_equal(A.SetFMUstate(c, s_inst), fmi2OK);
    assert_int_equal(A.GetReal(c, &vi, 1, &y), fmi2OK);
    assert_true(y == 5300.0);
    assert_int_equal(A.GetReal(c, &vm, 1, &y), fmi2OK);
    assert_true(y == 0.0);
    start(c);
    /* fmusim's resume: a fresh instance, the step-mode state right after
     * fmi2Instantiate, then steps from the saved time (serialised in between) */
    assert_int_equal(A.SerializedFMUstateSize(c, s_step, &n), fmi2OK);
    fmi2Byte *buf = malloc(n);
    assert_non_null(buf);
    assert_int_equal(A.SerializeFMUstate(c, s_step, buf, n), fmi2OK);
    assert_int_equal(A.DeSerializeFMUstate(d, buf, n, &tmp), fmi2OK);
    assert_int_equal(A.SetFMUstate(d, tmp), fmi2OK);
    t = t_saved;
    run_outputs(d, &t, N, again);
    assert_same(first, again, 7 * N, t);
    assert_int_equal(A.GetReal(d, &vi, 1, &y), fmi2OK);
    assert_true(y == 5300.0); /* the adopted parameters are the ones reported */
    /* into an instance in initialisation mode (other parameters: adopted too) */
    assert_int_equal(A.SetupExperiment(e, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
    assert_int_equal(A.EnterInitializationMode(e), fmi2OK);
    assert_int_equal(A.SetFMUstate(e, tmp), fmi2OK);
    t = t_saved;
    run_outputs(e, &t, N, again);
    assert_same(first, again, 7 * N, t);
    /* the initialisation-mode state: initialisation mode again, the input of then */
    assert_int_equal(A.SetFMUstate(e, s_init), fmi2OK);
    assert_int_equal(A.GetReal(e, &vm, 1, &y), fmi2OK);
    assert_true(y == 120.0);
    assert_int_equal(A.ExitInitializationMode(e), fmi2OK);
    t = 0;
    step_n(e, &t, 77);
    run_outputs(e, &t, N, again);
    assert_same(first, again, 7 * N, t);
    free(buf);
    A.FreeFMUstate(c, &s_inst);
    A.FreeFMUstate(c, &s_init);
    A.FreeFMUstate(c, &s_step);
    A.FreeFMUstate(c, &s_term);
    A.FreeFMUstate(d, &tmp);
    A.FreeInstance(c);
    A.FreeInstance(d);
    A.FreeInstance(e);
    assert_int_equal(log_bad_format, 0);
}

/* a state saved under other PTO, loss or end-stop parameters is refused once
 * the parameters are fixed (the FMU unchanged), adopted with them before */
static void state_of_other_parameters_refused_or_adopted(void **state)
{
    (void)state;
    enum { N = 100 };
    static double want[7 * N], got[7 * N];
    enum { NR = 6 }; /* Real parameters, then pto_spring, then pto_reactive */
    const fmi2ValueReference vr[NR] = {VR_PTO_C, VR_PTO_K, VR_ETA_G, VR_STOP_K, VR_PTO_PMAX, VR_HULL_BQ};
    const double other[NR] = {35.0, 50.0, 0.9, 2.0e6, 800.0, 1.0e4};
    const char *const name[NR] = {"pto_damping", "pto_stiffness", "generator_efficiency", "endstop_stiffness",
                                  "pto_power_max", "hull_quadratic_damping"};
    fmi2Component c = make("saver");
    fmi2FMUstate st = NULL;
    double t = 0;
    start(c);
    step_n(c, &t, 50);
    assert_int_equal(A.GetFMUstate(c, &st), fmi2OK);
    run_outputs(c, &t, N, want);
    for (int k = 0; k < NR + 2; ++k) {
        fmi2Component d = make("other");
        double td = 0, before[7], after[7];
        if (k < NR) {
            assert_int_equal(A.SetReal(d, &vr[k], 1, &other[k]), fmi2OK);
        } else if (k == NR) {
            const fmi2ValueReference v = VI_SPRING;
            assert_int_equal(A.SetInteger(d, &v, 1, &(fmi2Integer){1}), fmi2OK);
        } else {
            const fmi2ValueReference v = VB_REACTIVE;
            assert_int_equal(A.SetBoolean(d, &v, 1, &(fmi2Boolean){fmi2True}), fmi2OK);
        }
        start(d);
        step_n(d, &td, 10);
        assert_int_equal(A.GetReal(d, OUT_VR, 7, before), fmi2OK);
        EXPECT_ERROR(A.SetFMUstate(d, st));
        assert_non_null(strstr(log_last, "other parameters"));
        assert_non_null(strstr(log_last, k < NR ? name[k] : k == NR ? "pto_spring" : "pto_reactive"));
        /* unchanged: the same outputs, the same time, still stepping */
        assert_int_equal(A.GetReal(d, OUT_VR, 7, after), fmi2OK);
        assert_same(before, after, 7, td);
        step_n(d, &td, 1);
        A.FreeInstance(d);
        /* before fmi2ExitInitializationMode the state's parameters are adopted, all of them */
        d = make("adopter");
        if (k < NR) assert_int_equal(A.SetReal(d, &vr[k], 1, &other[k]), fmi2OK);
        assert_int_equal(A.SetFMUstate(d, st), fmi2OK);
        if (k < NR) {
            double v;
            assert_int_equal(A.GetReal(d, &vr[k], 1, &v), fmi2OK);
            assert_true(v != other[k]);
        }
        td = 0.5;
        run_outputs(d, &td, N, got);
        assert_same(want, got, 7 * N, td);
        A.FreeInstance(d);
    }
    A.FreeFMUstate(c, &st);
    A.FreeInstance(c);
    assert_int_equal(log_bad_format, 0);
}

/* every byte of a serialised state is covered: a flipped bit anywhere is
 * refused by fmi2DeSerializeFMUstate or fmi2SetFMUstate, and the FMU is unchanged */
static void flipped_bytes_anywhere_are_refused(void **state)
{
    (void)state;
    enum { N = 50 };
    static double want[7 * N], got[7 * N];
    fmi2Component c = make("flip");
    fmi2FMUstate st = NULL, st2 = NULL;
    const fmi2ValueReference vm = VR_MOMENT, vt = VR_TORQUE;
    double t = 0, t_saved;
    size_t n = 0, refused = 0;
    start(c);
    step_n(c, &t, 30);
    assert_int_equal(A.SetReal(c, &vm, 1, &(double){100.0}), fmi2OK);
    assert_int_equal(A.SetReal(c, &vt, 1, &(double){-7.0}), fmi2OK);
    assert_int_equal(A.GetFMUstate(c, &st), fmi2OK);
    t_saved = t;
    run_outputs(c, &t, N, want);
    assert_int_equal(A.SerializedFMUstateSize(c, st, &n), fmi2OK);
    fmi2Byte *buf = malloc(n);
    assert_non_null(buf);
    assert_int_equal(A.SerializeFMUstate(c, st, buf, n), fmi2OK);
    for (size_t i = 0; i < n; ++i) {
        for (int bit = 0; bit < 8; bit += 3) {
            buf[i] = (fmi2Byte)(buf[i] ^ (1 << bit));
            if (A.DeSerializeFMUstate(c, buf, n, &st2) != fmi2OK || A.SetFMUstate(c, st2) != fmi2OK) ++refused;
            else fail_msg("a state with bit %d of byte %zu flipped was restored", bit, i);
            buf[i] = (fmi2Byte)(buf[i] ^ (1 << bit));
        }
    }
    assert_int_equal(refused, 3 * n);
    /* the FMU is unchanged by all of that: its own state still replays */
    assert_int_equal(A.DeSerializeFMUstate(c, buf, n, &st2), fmi2OK);
    assert_int_equal(A.SetFMUstate(c, st2), fmi2OK);
    t = t_saved;
    run_outputs(c, &t, N, got);
    assert_same(want, got, 7 * N, t);
    free(buf);
    A.FreeFMUstate(c, &st);
    A.FreeFMUstate(c, &st2);
    A.FreeInstance(c);
}

/* radiation_file naming a device (symlink to /dev/zero) or a FIFO is refused
 * at once (no endless read, no blocking open); a regular file still loads */
static void radiation_file_must_be_regular(void **state)
{
    (void)state;
    const char *dir = getenv("GW_FMU_DIR");
    char res[2048], uri[2100], path[2100], src[2100];
    const fmi2ValueReference vs = 0;
    const char *const names[3] = {"zero.csv", "fifo.csv", "folder.csv"};
    snprintf(res, sizeof res, "%s/hostile_resources", dir);
    snprintf(uri, sizeof uri, "file://%s", res);
    (void)mkdir(res, 0700);
    snprintf(path, sizeof path, "%s/zero.csv", res);
    (void)unlink(path);
    assert_int_equal(symlink("/dev/zero", path), 0);
    snprintf(path, sizeof path, "%s/fifo.csv", res);
    (void)unlink(path);
    assert_int_equal(mkfifo(path, 0600), 0);
    snprintf(path, sizeof path, "%s/folder.csv", res);
    (void)mkdir(path, 0700);
    snprintf(path, sizeof path, "%s/good.csv", res);
    snprintf(src, sizeof src, "%s/resources/radiation_paper.csv", dir);
    (void)unlink(path);
    assert_int_equal(symlink(src, path), 0); /* a symlink to a regular file is followed */
    for (int k = 0; k < 4; ++k) {
        fmi2Component c = A.Instantiate("hostile", fmi2CoSimulation, A.guid, uri, &CB, fmi2False, fmi2False);
        const fmi2String file = k < 3 ? names[k] : "good.csv";
        assert_non_null(c);
        assert_int_equal(A.SetString(c, &vs, 1, &file), fmi2OK);
        assert_int_equal(A.SetupExperiment(c, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
        assert_int_equal(A.EnterInitializationMode(c), fmi2OK);
        if (k < 3) {
            EXPECT_ERROR(A.ExitInitializationMode(c));
            assert_non_null(strstr(log_last, "not a regular file"));
        } else {
            assert_int_equal(A.ExitInitializationMode(c), fmi2OK);
        }
        A.FreeInstance(c);
    }
    for (int k = 0; k < 2; ++k) {
        snprintf(path, sizeof path, "%s/%s", res, names[k]);
        assert_int_equal(unlink(path), 0);
    }
    snprintf(path, sizeof path, "%s/folder.csv", res);
    assert_int_equal(rmdir(path), 0);
    snprintf(path, sizeof path, "%s/good.csv", res);
    assert_int_equal(unlink(path), 0);
    assert_int_equal(rmdir(res), 0);
    assert_int_equal(log_bad_format, 0);
}

/* the error state: a state saved there brings the error state back; a good one leaves it */
static void state_calls_in_the_error_state(void **state)
{
    (void)state;
    fmi2Component d = make("diverge2");
    const fmi2ValueReference vg = VR_HULL_G;
    const double g = -1e9;
    fmi2FMUstate good = NULL, bad = NULL;
    double t = 0, y0[7], y1[7];
    int failed = 0;
    assert_int_equal(A.SetReal(d, &vg, 1, &g), fmi2OK);
    start(d);
    assert_int_equal(A.GetFMUstate(d, &good), fmi2OK);
    for (int i = 0; i < 100000 && !failed; ++i) {
        if (A.DoStep(d, t, 0.01, 0) == fmi2Error) failed = 1;
        else t += 0.01;
    }
    assert_true(failed);
    assert_int_equal(A.GetFMUstate(d, &bad), fmi2OK);
    assert_int_equal(A.SetFMUstate(d, good), fmi2OK);
    assert_int_equal(A.GetReal(d, OUT_VR, 7, y0), fmi2OK);
    assert_int_equal(A.SetFMUstate(d, bad), fmi2OK);
    EXPECT_ERROR(A.DoStep(d, t, 0.01, 0)); /* the error state again */
    assert_int_equal(A.SetFMUstate(d, good), fmi2OK);
    assert_int_equal(A.GetReal(d, OUT_VR, 7, y1), fmi2OK);
    assert_same(y0, y1, 7, 0);
    assert_int_equal(A.DoStep(d, 0, 0.01, 0), fmi2OK);
    A.FreeFMUstate(d, &good);
    A.FreeFMUstate(d, &bad);
    A.FreeInstance(d);
}

int main(void)
{
    if (load() != 0) return 1;
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(version_and_platform),
        cmocka_unit_test(paper_case_equals_gw_sim),
        cmocka_unit_test(inputs_and_csv_radiation_equal_gw_sim),
        cmocka_unit_test(state_restore_replays_bit_for_bit),
        cmocka_unit_test(wrong_order_and_bad_values_are_errors),
        cmocka_unit_test(sine_spring_reactive_law_equals_gw_sim),
        cmocka_unit_test(quadratic_damping_equals_gw_sim),
        cmocka_unit_test(state_calls_in_every_fmi_state),
        cmocka_unit_test(state_calls_in_the_error_state),
        cmocka_unit_test(state_of_other_parameters_refused_or_adopted),
        cmocka_unit_test(flipped_bytes_anywhere_are_refused),
        cmocka_unit_test(radiation_file_must_be_regular),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    dlclose(A.dl);
    return rc;
}
