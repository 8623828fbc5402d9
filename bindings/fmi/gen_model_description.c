/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Writes the modelDescription.xml of gyrowec_gyro_wec.fmu from the variable
 * tables of fmu_vars.h (the FMU's own source of truth), with the writer both
 * generators share (md_writer.h).
 * Usage: gen_model_description OUT.xml GUID VERSION
 */
#include <stdio.h>
#include <string.h>

#include "fmu_vars.h"
#include "md_writer.h"

static const gwm_unit units[] = {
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

/* The radiation matrices' parameters: radiation_A[i,j], _B[i], _C[i]
 * (1-based), the paper's order-4 fit in the leading block, zeros beyond. */
static void radiation_params(gwm_writer *w)
{
    char name[48], start[32];
    int i, j;
    for (i = 0; i < GW_FMU_RAD_MAX; ++i)
        for (j = 0; j < GW_FMU_RAD_MAX; ++j) {
            snprintf(name, sizeof name, "radiation_A[%d,%d]", i + 1, j + 1);
            snprintf(start, sizeof start, "%.17g", (i < 4 && j < 4) ? gw_fmu_paper_a[4 * i + j] : 0.0);
            gwm_param(w, name, GW_FMU_VR_RAD_A + (unsigned)(GW_FMU_RAD_MAX * i + j), NULL, "Real", start);
        }
    for (i = 0; i < GW_FMU_RAD_MAX; ++i) {
        snprintf(name, sizeof name, "radiation_B[%d]", i + 1);
        snprintf(start, sizeof start, "%.17g", i < 4 ? gw_fmu_paper_b[i] : 0.0);
        gwm_param(w, name, GW_FMU_VR_RAD_B + (unsigned)i, NULL, "Real", start);
    }
    for (i = 0; i < GW_FMU_RAD_MAX; ++i) {
        snprintf(name, sizeof name, "radiation_C[%d]", i + 1);
        snprintf(start, sizeof start, "%.17g", i < 4 ? gw_fmu_paper_c[i] : 0.0);
        gwm_param(w, name, GW_FMU_VR_RAD_C + (unsigned)i, NULL, "Real", start);
    }
}

int main(int argc, char **argv)
{
    gwm_writer w;
    char start[32];
    if (argc != 4) {
        fprintf(stderr, "usage: gen_model_description OUT.xml GUID VERSION\n");
        return 2;
    }
    if (gwm_begin(&w, argv[1], "gyrowec_gyro_wec",
                  "gyrowec pitch-only gyroscopic wave energy converter (hull + gyro + PTO, fixed-step RK4)", argv[2],
                  argv[3], units, sizeof units / sizeof units[0], 200))
        return 1;
#define GW_XML_REAL_(vr, name, caus, start, unit, desc) gwm_real(&w, #name, vr, desc, #caus[0], (double)(start), unit);
    GW_FMU_REAL_TABLE(GW_XML_REAL_)
#undef GW_XML_REAL_
    radiation_params(&w);
#define GW_XML_INT_(vr, name, st, desc)                                                                       \
    snprintf(start, sizeof start, "%d", st);                                                                   \
    gwm_param(&w, #name, vr, desc, "Integer", start);
    GW_FMU_INTEGER_TABLE(GW_XML_INT_)
#undef GW_XML_INT_
#define GW_XML_BOOL_(vr, name, st, desc) gwm_param(&w, #name, vr, desc, "Boolean", (st) ? "true" : "false");
    GW_FMU_BOOLEAN_TABLE(GW_XML_BOOL_)
#undef GW_XML_BOOL_
#define GW_XML_STR_(vr, name, st, desc) gwm_param(&w, #name, vr, desc, "String", st);
    GW_FMU_STRING_TABLE(GW_XML_STR_)
#undef GW_XML_STR_
    return gwm_end(&w);
}
