/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * fmi: a minimal FMI 2.0 co-simulation importer (dlopen of the unpacked
 * gyrowec_gyro_wec.fmu) that checks the FMU against gw_sim: the paper case
 * through the FMU equals gw_sim bit for bit (internal wave, external inputs,
 * radiation from the CSV resource, communication steps of several dt); a
 * restored FMU state replays bit for bit (also serialised into another
 * instance); calls in the wrong order, unknown references and bad values
 * give fmi2Error with a logged message (passed as a "%s" argument), never a
 * crash. The unpacked FMU directory comes from GW_FMU_DIR.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gyrowec/sim_io.h>

#include "fmi_importer.h"

static int load(void) { return load_fmu("gyrowec_gyro_wec"); }

/* value references (fmu_vars.h) */
enum { VR_DT = 0, VR_HULL_I = 1, VR_HULL_G = 3, VR_WAVE_A = 22, VR_MOMENT = 50, VR_TORQUE = 51, VR_PITCH = 60 };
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

/* the reference gw_sim of the paper case */
static gw_sim *ref_sim(int wave_on)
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
    gw_pto_params_init(&pto);
    pto.stiffness = 57.02;
    pto.damping = 40.0;
    gw_assert_ok(gw_sim_create(&sp, &hull, &gyro, &pto, &wave, &s));
    return s;
}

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

int main(void)
{
    if (load() != 0) return 1;
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(version_and_platform),
        cmocka_unit_test(paper_case_equals_gw_sim),
        cmocka_unit_test(inputs_and_csv_radiation_equal_gw_sim),
        cmocka_unit_test(state_restore_replays_bit_for_bit),
        cmocka_unit_test(wrong_order_and_bad_values_are_errors),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    dlclose(A.dl);
    return rc;
}
