/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Writes the modelDescription.xml of gyrowec_gyro_wec.fmu from the variable
 * tables of fmu_vars.h (the FMU's own source of truth).
 * Usage: gen_model_description OUT.xml GUID VERSION
 */
#include <stdio.h>
#include <string.h>

#include "fmu_vars.h"

static const char *const units[][2] = {
    /* name, BaseUnit exponents */
    {"s", "s=\"1\""},
    {"kg.m2", "kg=\"1\" m=\"2\""},
    {"N.m/rad", "kg=\"1\" m=\"2\" s=\"-2\" rad=\"-1\""},
    {"N.m.s/rad", "kg=\"1\" m=\"2\" s=\"-1\" rad=\"-1\""},
    {"N.m.s2/rad2", "kg=\"1\" m=\"2\" rad=\"-2\""},
    {"s/rad", "s=\"1\" rad=\"-1\""},
    {"rad", "rad=\"1\""},
    {"rad/s", "rad=\"1\" s=\"-1\""},
    {"1/rad", "rad=\"-1\""},
    {"N.m", "kg=\"1\" m=\"2\" s=\"-2\""},
    {"W", "kg=\"1\" m=\"2\" s=\"-3\""},
    {"J", "kg=\"1\" m=\"2\" s=\"-2\""},
    {"1", ""},
};

int main(int argc, char **argv)
{
    FILE *f;
    int index = 0, outputs[64], nout = 0, i, j;
    if (argc != 4) {
        fprintf(stderr, "usage: gen_model_description OUT.xml GUID VERSION\n");
        return 2;
    }
    f = fopen(argv[1], "w");
    if (!f) {
        perror(argv[1]);
        return 1;
    }
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    fprintf(f,
            "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"gyrowec_gyro_wec\" guid=\"%s\"\n"
            "  description=\"gyrowec pitch-only gyroscopic wave energy converter (hull + gyro + PTO, fixed-step RK4)\"\n"
            "  author=\"gyrowec\" version=\"%s\" generationTool=\"gyrowec %s\"\n"
            "  variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">\n",
            argv[2], argv[3], argv[3]);
    fprintf(f, "  <CoSimulation modelIdentifier=\"gyrowec_gyro_wec\" needsExecutionTool=\"false\"\n"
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
    fprintf(f, "  <DefaultExperiment startTime=\"0\" stopTime=\"200\" stepSize=\"0.01\"/>\n");
    fprintf(f, "  <ModelVariables>\n");
#define GW_XML_REAL_(vr, name, caus, start, unit, desc)                                                      \
    ++index;                                                                                                   \
    if (#caus[0] == 'P')                                                                                       \
        fprintf(f,                                                                                             \
                "    <!-- %d --><ScalarVariable name=\"%s\" valueReference=\"%d\" description=\"%s\" "             \
                "causality=\"parameter\" variability=\"fixed\" initial=\"exact\"><Real start=\"%.17g\" unit=\"%s\"/></ScalarVariable>\n", \
                index, #name, vr, desc, (double)(start), unit);                                                \
    else if (#caus[0] == 'I')                                                                                  \
        fprintf(f,                                                                                             \
                "    <!-- %d --><ScalarVariable name=\"%s\" valueReference=\"%d\" description=\"%s\" "             \
                "causality=\"input\" variability=\"continuous\"><Real start=\"%.17g\" unit=\"%s\"/></ScalarVariable>\n", \
                index, #name, vr, desc, (double)(start), unit);                                                \
    else {                                                                                                     \
        fprintf(f,                                                                                             \
                "    <!-- %d --><ScalarVariable name=\"%s\" valueReference=\"%d\" description=\"%s\" "             \
                "causality=\"output\" variability=\"continuous\" initial=\"calculated\"><Real unit=\"%s\"/></ScalarVariable>\n", \
                index, #name, vr, desc, unit);                                                                 \
        outputs[nout++] = index;                                                                               \
    }
    GW_FMU_REAL_TABLE(GW_XML_REAL_)
#undef GW_XML_REAL_
    for (i = 0; i < GW_FMU_RAD_MAX; ++i)
        for (j = 0; j < GW_FMU_RAD_MAX; ++j) {
            double a = (i < 4 && j < 4) ? gw_fmu_paper_a[4 * i + j] : 0.0;
            ++index;
            fprintf(f,
                    "    <ScalarVariable name=\"radiation_A[%d,%d]\" valueReference=\"%u\" causality=\"parameter\" "
                    "variability=\"fixed\" initial=\"exact\"><Real start=\"%.17g\"/></ScalarVariable>\n",
                    i + 1, j + 1, GW_FMU_VR_RAD_A + (unsigned)(GW_FMU_RAD_MAX * i + j), a);
        }
    for (i = 0; i < GW_FMU_RAD_MAX; ++i) {
        ++index;
        fprintf(f,
                "    <ScalarVariable name=\"radiation_B[%d]\" valueReference=\"%u\" causality=\"parameter\" "
                "variability=\"fixed\" initial=\"exact\"><Real start=\"%.17g\"/></ScalarVariable>\n",
                i + 1, GW_FMU_VR_RAD_B + (unsigned)i, i < 4 ? gw_fmu_paper_b[i] : 0.0);
    }
    for (i = 0; i < GW_FMU_RAD_MAX; ++i) {
        ++index;
        fprintf(f,
                "    <ScalarVariable name=\"radiation_C[%d]\" valueReference=\"%u\" causality=\"parameter\" "
                "variability=\"fixed\" initial=\"exact\"><Real start=\"%.17g\"/></ScalarVariable>\n",
                i + 1, GW_FMU_VR_RAD_C + (unsigned)i, i < 4 ? gw_fmu_paper_c[i] : 0.0);
    }
#define GW_XML_INT_(vr, name, start, desc)                                                                   \
    ++index;                                                                                                   \
    fprintf(f,                                                                                                 \
            "    <ScalarVariable name=\"%s\" valueReference=\"%d\" description=\"%s\" causality=\"parameter\" " \
            "variability=\"fixed\" initial=\"exact\"><Integer start=\"%d\"/></ScalarVariable>\n",              \
            #name, vr, desc, start);
    GW_FMU_INTEGER_TABLE(GW_XML_INT_)
#undef GW_XML_INT_
#define GW_XML_BOOL_(vr, name, start, desc)                                                                  \
    ++index;                                                                                                   \
    fprintf(f,                                                                                                 \
            "    <ScalarVariable name=\"%s\" valueReference=\"%d\" description=\"%s\" causality=\"parameter\" " \
            "variability=\"fixed\" initial=\"exact\"><Boolean start=\"%s\"/></ScalarVariable>\n",              \
            #name, vr, desc, (start) ? "true" : "false");
    GW_FMU_BOOLEAN_TABLE(GW_XML_BOOL_)
#undef GW_XML_BOOL_
#define GW_XML_STR_(vr, name, start, desc)                                                                   \
    ++index;                                                                                                   \
    fprintf(f,                                                                                                 \
            "    <ScalarVariable name=\"%s\" valueReference=\"%d\" description=\"%s\" causality=\"parameter\" " \
            "variability=\"fixed\" initial=\"exact\"><String start=\"%s\"/></ScalarVariable>\n",               \
            #name, vr, desc, start);
    GW_FMU_STRING_TABLE(GW_XML_STR_)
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
