/* SPDX-License-Identifier: BSD-3-Clause */
/* The stability verdict shared by the pitch-only and the six-DOF linear models. */
#ifndef GW_STABILITY_INTERNAL_H
#define GW_STABILITY_INTERNAL_H

#include <stddef.h>
#include <gyrowec/analysis.h>

/* Fills r (all but struct_size) from the n eigenvalues wr + j wi (n >= 1):
   anything within 1e-9 max|lambda| of the imaginary axis is MARGINAL. */
void gwi_stability_classify(const double *wr, const double *wi, size_t n, gw_linear_stability_result *r);

#endif /* GW_STABILITY_INTERNAL_H */
