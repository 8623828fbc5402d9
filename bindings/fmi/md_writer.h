/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The modelDescription.xml writer both FMU generators share (host build tool,
 * not part of the library): the header with the unit definitions, one
 * ScalarVariable per call, and the model structure listing the outputs.
 * Each generator keeps only its own variable table (fmu_vars.h, body_vars.h).
 */
#ifndef GW_FMU_MD_WRITER_H
#define GW_FMU_MD_WRITER_H

#include <stdio.h>

#define GWM_MAX_OUTPUTS 256

typedef struct gwm_writer {
    FILE *f;
    const char *path;
    int index;                       /* 1-based index of the last variable written */
    int nout;                        /* outputs recorded (at most GWM_MAX_OUTPUTS) */
    int outputs[GWM_MAX_OUTPUTS];
} gwm_writer;

/* One unit: its name and its BaseUnit exponents ("" for dimensionless). */
typedef struct gwm_unit {
    const char *name, *base;
} gwm_unit;

/* Opens path and writes everything up to <ModelVariables>. model is the
 * modelName and modelIdentifier, desc the model's description, stop_time
 * the default experiment's stop time [s] (step 0.01 s). 0 or 1 (perror). */
static int gwm_begin(gwm_writer *w, const char *path, const char *model, const char *desc, const char *guid,
                     const char *version, const gwm_unit *units, size_t nunits, int stop_time)
{
    size_t i;
    FILE *f = fopen(path, "w");
    w->f = f;
    w->path = path;
    w->index = w->nout = 0;
    if (!f) {
        perror(path);
        return 1;
    }
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    fprintf(f,
            "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"%s\" guid=\"%s\"\n"
            "  description=\"%s\"\n"
            "  author=\"gyrowec\" version=\"%s\" generationTool=\"gyrowec %s\"\n"
            "  variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">\n",
            model, guid, desc, version, version);
    fprintf(f,
            "  <CoSimulation modelIdentifier=\"%s\" needsExecutionTool=\"false\"\n"
            "    canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\"\n"
            "    maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\"\n"
            "    canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"false\"\n"
            "    canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"/>\n",
            model);
    fprintf(f, "  <UnitDefinitions>\n");
    for (i = 0; i < nunits; ++i) {
        if (units[i].base[0]) fprintf(f, "    <Unit name=\"%s\"><BaseUnit %s/></Unit>\n", units[i].name, units[i].base);
        else fprintf(f, "    <Unit name=\"%s\"><BaseUnit/></Unit>\n", units[i].name);
    }
    fprintf(f, "  </UnitDefinitions>\n");
    fprintf(f, "  <LogCategories>\n"
               "    <Category name=\"logError\" description=\"errors: invalid calls, parameters and states\"/>\n"
               "    <Category name=\"logInfo\" description=\"information: instantiation, initialisation\"/>\n"
               "  </LogCategories>\n");
    fprintf(f, "  <DefaultExperiment startTime=\"0\" stopTime=\"%d\" stepSize=\"0.01\"/>\n", stop_time);
    fprintf(f, "  <ModelVariables>\n");
    return 0;
}

/* A Real variable of a table, with its index as a comment: causality 'P'
 * (parameter, fixed, start), 'I' (input, continuous, start) or else an
 * output (calculated; recorded for the model structure). unit NULL: none. */
static void gwm_real(gwm_writer *w, const char *name, unsigned vr, const char *desc, char causality, double start,
                     const char *unit)
{
    FILE *f = w->f;
    const char *u0 = unit ? " unit=\"" : "", *u1 = unit ? "\"" : "";
    if (!unit) unit = "";
    ++w->index;
    fprintf(f, "    <!-- %d --><ScalarVariable name=\"%s\" valueReference=\"%u\" description=\"%s\" ", w->index, name, vr,
            desc);
    if (causality == 'P')
        fprintf(f, "causality=\"parameter\" variability=\"fixed\" initial=\"exact\"><Real start=\"%.17g\"%s%s%s/>",
                start, u0, unit, u1);
    else if (causality == 'I')
        fprintf(f, "causality=\"input\" variability=\"continuous\"><Real start=\"%.17g\"%s%s%s/>", start, u0, unit, u1);
    else {
        fprintf(f, "causality=\"output\" variability=\"continuous\" initial=\"calculated\"><Real%s%s%s/>", u0, unit, u1);
        if (w->nout < GWM_MAX_OUTPUTS) w->outputs[w->nout++] = w->index;
    }
    fprintf(f, "</ScalarVariable>\n");
}

/* A fixed parameter without an index comment: type "Real", "Integer",
 * "Boolean" or "String", start already formatted; desc NULL: none. */
static void gwm_param(gwm_writer *w, const char *name, unsigned vr, const char *desc, const char *type,
                      const char *start)
{
    ++w->index;
    fprintf(w->f, "    <ScalarVariable name=\"%s\" valueReference=\"%u\" ", name, vr);
    if (desc) fprintf(w->f, "description=\"%s\" ", desc);
    fprintf(w->f, "causality=\"parameter\" variability=\"fixed\" initial=\"exact\"><%s start=\"%s\"/></ScalarVariable>\n",
            type, start);
}

/* Writes the model structure (the outputs and the initial unknowns) and
 * closes the file. 0 or 1 (perror). */
static int gwm_end(gwm_writer *w)
{
    FILE *f = w->f;
    int i;
    fprintf(f, "  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    for (i = 0; i < w->nout; ++i) fprintf(f, "      <Unknown index=\"%d\"/>\n", w->outputs[i]);
    fprintf(f, "    </Outputs>\n    <InitialUnknowns>\n");
    for (i = 0; i < w->nout; ++i) fprintf(f, "      <Unknown index=\"%d\"/>\n", w->outputs[i]);
    fprintf(f, "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    if (fclose(f) != 0) {
        perror(w->path);
        return 1;
    }
    return 0;
}

#endif
