/* SPDX-License-Identifier: BSD-3-Clause */
/* Private types of the design module (scatter object). */
#ifndef GW_DESIGN_INTERNAL_H
#define GW_DESIGN_INTERNAL_H

#include <stdarg.h>
#include <gyrowec/design.h>

typedef struct gwi_scatter_bin {
    double hs, period, p;
} gwi_scatter_bin;

struct gw_design_scatter {
    size_t n;
    int kind;
    gwi_scatter_bin *bins;
};

#endif
