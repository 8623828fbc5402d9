/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The coupled LINEAR six-DOF model as real coefficient matrices (host tier,
 * internal): Z(s) = s^2 M2 + s (D1 + K(s) on the hull block) + K0 on
 * q = (active DOFs, unit precessions). gw_body_linear_response, the body
 * stability and the site optimiser's six-DOF linear stage use it.
 */
#ifndef GW_ANALYSIS_BODY_LIN_H
#define GW_ANALYSIS_BODY_LIN_H

#include <complex.h>
#include <stddef.h>

#include <gyrowec/body.h>

#define GWI_NG_MAX (6 + GW_MAX_UNITS)

typedef struct gwi_body_lin {
    size_t act[6], na, ng;
    double M2[GWI_NG_MAX * GWI_NG_MAX], D1[GWI_NG_MAX * GWI_NG_MAX], K0[GWI_NG_MAX * GWI_NG_MAX];
} gwi_body_lin;

/* The matrices of a body and its units (checked in full when check != 0;
   otherwise they must already be valid). */
gw_status gwi_body_lin_build(const gw_body_params *body, const gw_unit_params *units, size_t nunits,
                             gwi_body_lin *L, int check);

/* K(jw) (6 x 6, row-major) of a MIMO radiation model (heap temporaries). */
gw_status gwi_body_radiation_kernel(const gw_radiation_mimo *r, double w, double complex K[36]);

/* Solves Z(jw) q = (F on the active DOFs, 0 on the units) with K = K(jw):
   q[0..na) the hull phasors, q[na + u] unit u's precession. GW_ESING when
   the matrix is singular or the solution not finite. */
gw_status gwi_body_lin_solve(const gwi_body_lin *L, const double complex K[36], double omega,
                             const double complex F[6], double complex *q);

#endif /* GW_ANALYSIS_BODY_LIN_H */
