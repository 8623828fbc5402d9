/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Writes the modelDescription.xml of gyrowec_body.fmu from the variable
 * enumeration of body_vars.h (the FMU's own source of truth), with the
 * writer both generators share (md_writer.h).
 * Usage: gen_body_model_description OUT.xml GUID VERSION
 */
#include <stdio.h>
#include <string.h>

#include "body_vars.h"
#include "md_writer.h"

static const gwm_unit units[] = {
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

/* The per-unit Integer and Boolean parameters: unit[k].gyro_model,
 * .gyro_spin_mode, .pto_spring and .pto_reactive (k = 1..GWB_NUNITS). */
static void unit_params(gwm_writer *w)
{
    char name[48];
    int i;
    for (i = 0; i < 2 * GWB_NUNITS; ++i) {
        const int spin = i >= GWB_NUNITS, u = i % GWB_NUNITS;
        snprintf(name, sizeof name, "unit[%d].%s", u + 1, spin ? "gyro_spin_mode" : "gyro_model");
        gwm_param(w, name, (spin ? GWB_VR_INT_SPIN : GWB_VR_INT_MODEL) + (unsigned)u,
                  spin ? "0 HELD (motor), 1 FREE (FULL model only)" : "0 FULL, 1 REDUCED, 2 LINEAR", "Integer", "0");
    }
    for (i = 0; i < GWB_NUNITS; ++i) {
        snprintf(name, sizeof name, "unit[%d].pto_spring", i + 1);
        gwm_param(w, name, GWB_VR_INT_SPRING + (unsigned)i, "PTO spring term: 0 linear -k eps, 1 sine -k sin(eps)",
                  "Integer", "0");
    }
    for (i = 0; i < GWB_NUNITS; ++i) {
        snprintf(name, sizeof name, "unit[%d].pto_reactive", i + 1);
        gwm_param(w, name, GWB_VR_BOOL_REACTIVE + (unsigned)i,
                  "allow negative PTO damping (reactive control: power fed into the gimbal)", "Boolean", "false");
    }
}

int main(int argc, char **argv)
{
    gwm_writer w;
    gwb_var v;
    char desc[96], start[32];
    int i;
    if (argc != 4) {
        fprintf(stderr, "usage: gen_body_model_description OUT.xml GUID VERSION\n");
        return 2;
    }
    snprintf(desc, sizeof desc, "gyrowec six-DOF floating body with up to %d gyroscopic units (fixed-step RK4)",
             GWB_NUNITS);
    if (gwm_begin(&w, argv[1], "gyrowec_body", desc, argv[2], argv[3], units, sizeof units / sizeof units[0], 100))
        return 1;
    for (i = 0; gwb_real_var(i, &v); ++i) gwm_real(&w, v.name, v.vr, v.desc, v.causality, v.start, v.unit);
#define GW_XML_INT_(vr, name, st, desc)                                                                       \
    snprintf(start, sizeof start, "%d", st);                                                                   \
    gwm_param(&w, #name, vr, desc, "Integer", start);
    GWB_INTEGER_TABLE(GW_XML_INT_)
#undef GW_XML_INT_
    unit_params(&w);
#define GW_XML_STR_(vr, name, st, desc) gwm_param(&w, #name, vr, desc, "String", st);
    GWB_STRING_TABLE(GW_XML_STR_)
#undef GW_XML_STR_
    return gwm_end(&w);
}
