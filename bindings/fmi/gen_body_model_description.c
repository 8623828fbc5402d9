/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Writes the modelDescription.xml of gyrowec_body.fmu from the variable
 * enumeration of body_vars.h (the FMU's own source of truth).
 * Usage: gen_body_model_description OUT.xml GUID VERSION
 */
#include <stdio.h>
#include <string.h>

#include "body_vars.h"

static const char *const units[][2] = {
    /* name, BaseUnit exponents */
    {"s", "s=\"1\""},
    {"m", "m=\"1\""},
    {"m/s", "m=\"1\" s=\"-1\""},
    {"rad", "rad=\"1\""},
    {"rad/s", "rad=\"1\" s=\"-1\""},
    {"s/rad", "s=\"1\" rad=\"-1\""},
    {"1/rad", "rad=\"-1\""},
    {"N", "kg=\"1\" m=\"1\" s=\"-2\""},
    {"N.m", "kg=\"1\" m=\"2\" s=\"-2\""},
    {"kg.m2", "kg=\"1\" m=\"2\""},
    {"N.m/rad", "kg=\"1\" m=\"2\" s=\"-2\" rad=\"-1\""},
    {"N.m.s/rad", "kg=\"1\" m=\"2\" s=\"-1\" rad=\"-1\""},
    {"N.s2/m2", "kg=\"1\" m=\"-1\""},
    {"N.m.s2/rad2", "kg=\"1\" m=\"2\" rad=\"-2\""},
    {"W", "kg=\"1\" m=\"2\" s=\"-3\""},
    {"J", "kg=\"1\" m=\"2\" s=\"-2\""},
    {"1", ""},
};

int main(int argc, char **argv)
{
    FILE *f;
    int index = 0, outputs[256], nout = 0, i;
    gwb_var v;
    if (argc != 4) {
        fprintf(stderr, "usage: gen_body_model_description OUT.xml GUID VERSION\n");
        return 2;
    }
    f = fopen(argv[1], "w");
    if (!f) {
        perror(argv[1]);
        return 1;
    }
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    fprintf(f,
            "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"gyrowec_body\" guid=\"%s\"\n"
            "  description=\"gyrowec six-DOF floating body with up to %d gyroscopic units (fixed-step RK4)\"\n"
            "  author=\"gyrowec\" version=\"%s\" generationTool=\"gyrowec %s\"\n"
            "  variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">\n",
            argv[2], GWB_NUNITS, argv[3], argv[3]);
    fprintf(f, "  <CoSimulation modelIdentifier=\"gyrowec_body\" needsExecutionTool=\"false\"\n"
               "    canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\"\n"
               "    maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\"\n"
               "    canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"false\"\n"
               "    canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"/>\n");
    fprintf(f, "  <UnitDefinitions>\n");
    for (i = 0; i < (int)(sizeof units / sizeof units[0]); ++i) {
        if (units[i][1][0]) fprintf(f, "    <Unit name=\"%s\"><BaseUnit %s/></Unit>\n", units[i][0], units[i][1]);
        else fprintf(f, "    <Unit name=\"%s\"><BaseUnit/></Unit>\n", units[i][0]);
    }
    fprintf(f, "  </UnitDefinitions>\n");
    fprintf(f, "  <LogCategories>\n"
               "    <Category name=\"logError\" description=\"errors: invalid calls, parameters and states\"/>\n"
               "    <Category name=\"logInfo\" description=\"information: instantiation, initialisation\"/>\n"
               "  </LogCategories>\n");
    fprintf(f, "  <DefaultExperiment startTime=\"0\" stopTime=\"100\" stepSize=\"0.01\"/>\n");
    fprintf(f, "  <ModelVariables>\n");
    for (i = 0; gwb_real_var(i, &v); ++i) {
        char unit[32] = "";
        ++index;
        if (v.unit) snprintf(unit, sizeof unit, " unit=\"%s\"", v.unit);
        if (v.causality == 'P')
            fprintf(f,
                    "    <!-- %d --><ScalarVariable name=\"%s\" valueReference=\"%u\" description=\"%s\" "
                    "causality=\"parameter\" variability=\"fixed\" initial=\"exact\"><Real start=\"%.17g\"%s/></ScalarVariable>\n",
                    index, v.name, v.vr, v.desc, v.start, unit);
        else if (v.causality == 'I')
            fprintf(f,
                    "    <!-- %d --><ScalarVariable name=\"%s\" valueReference=\"%u\" description=\"%s\" "
                    "causality=\"input\" variability=\"continuous\"><Real start=\"%.17g\"%s/></ScalarVariable>\n",
                    index, v.name, v.vr, v.desc, v.start, unit);
        else {
            fprintf(f,
                    "    <!-- %d --><ScalarVariable name=\"%s\" valueReference=\"%u\" description=\"%s\" "
                    "causality=\"output\" variability=\"continuous\" initial=\"calculated\"><Real%s/></ScalarVariable>\n",
                    index, v.name, v.vr, v.desc, unit);
            if (nout < (int)(sizeof outputs / sizeof outputs[0])) outputs[nout++] = index;
        }
    }
#define GW_XML_INT_(vr, name, start, desc)                                                                   \
    ++index;                                                                                                   \
    fprintf(f,                                                                                                 \
            "    <ScalarVariable name=\"%s\" valueReference=\"%d\" description=\"%s\" causality=\"parameter\" " \
            "variability=\"fixed\" initial=\"exact\"><Integer start=\"%d\"/></ScalarVariable>\n",              \
            #name, vr, desc, start);
    GWB_INTEGER_TABLE(GW_XML_INT_)
#undef GW_XML_INT_
    for (i = 0; i < 2 * GWB_NUNITS; ++i) {
        const int spin = i >= GWB_NUNITS, u = i % GWB_NUNITS;
        ++index;
        fprintf(f,
                "    <ScalarVariable name=\"unit[%d].%s\" valueReference=\"%u\" description=\"%s\" "
                "causality=\"parameter\" variability=\"fixed\" initial=\"exact\"><Integer start=\"0\"/></ScalarVariable>\n",
                u + 1, spin ? "gyro_spin_mode" : "gyro_model", (spin ? GWB_VR_INT_SPIN : GWB_VR_INT_MODEL) + (unsigned)u,
                spin ? "0 HELD (motor), 1 FREE (FULL model only)" : "0 FULL, 1 REDUCED, 2 LINEAR");
    }
    for (i = 0; i < GWB_NUNITS; ++i) {
        ++index;
        fprintf(f,
                "    <ScalarVariable name=\"unit[%d].pto_spring\" valueReference=\"%u\" description=\"PTO spring term: "
                "0 linear -k eps, 1 sine -k sin(eps)\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\">"
                "<Integer start=\"0\"/></ScalarVariable>\n",
                i + 1, GWB_VR_INT_SPRING + (unsigned)i);
    }
    for (i = 0; i < GWB_NUNITS; ++i) {
        ++index;
        fprintf(f,
                "    <ScalarVariable name=\"unit[%d].pto_reactive\" valueReference=\"%u\" description=\"allow negative "
                "PTO damping (reactive control: power fed into the gimbal)\" causality=\"parameter\" variability=\"fixed\" "
                "initial=\"exact\"><Boolean start=\"false\"/></ScalarVariable>\n",
                i + 1, GWB_VR_BOOL_REACTIVE + (unsigned)i);
    }
#define GW_XML_STR_(vr, name, start, desc)                                                                   \
    ++index;                                                                                                   \
    fprintf(f,                                                                                                 \
            "    <ScalarVariable name=\"%s\" valueReference=\"%d\" description=\"%s\" causality=\"parameter\" " \
            "variability=\"fixed\" initial=\"exact\"><String start=\"%s\"/></ScalarVariable>\n",               \
            #name, vr, desc, start);
    GWB_STRING_TABLE(GW_XML_STR_)
#undef GW_XML_STR_
    fprintf(f, "  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    for (i = 0; i < nout; ++i) fprintf(f, "      <Unknown index=\"%d\"/>\n", outputs[i]);
    fprintf(f, "    </Outputs>\n    <InitialUnknowns>\n");
    for (i = 0; i < nout; ++i) fprintf(f, "      <Unknown index=\"%d\"/>\n", outputs[i]);
    fprintf(f, "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    if (fclose(f) != 0) {
        perror(argv[1]);
        return 1;
    }
    return 0;
}
