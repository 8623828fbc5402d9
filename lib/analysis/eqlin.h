/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Equivalent linearisation of quadratic damping (docs/drag.md
 * section 2): the fixed point of b = k V(b), where V(b) is the velocity
 * measure (regular: amplitude; irregular: standard deviation) of the linear
 * response with the extra damping b and k = (8 / (3 pi)) b_q (regular) or
 * sqrt(8 / pi) b_q (irregular). Shared by the analyses and the design.
 */
#ifndef GW_ANALYSIS_EQLIN_H
#define GW_ANALYSIS_EQLIN_H

#include <stddef.h>

#include <gyrowec/common.h>

#define GWI_EQLIN_REGULAR 0.84882636315677518  /* 8 / (3 pi) */
#define GWI_EQLIN_GAUSS 1.5957691216057308     /* sqrt(8 / pi) */
#define GWI_EQLIN_RTOL 1e-12
#define GWI_EQLIN_MAX_IT 200

/* V(b) >= 0 of the linear response with the extra damping b >= 0; a status
   other than GW_OK aborts the iteration and is returned. */
typedef gw_status (*gwi_eqlin_fn)(void *user, double b, double *v);

/* Scalar fixed point b = k V(b) (V non-increasing in b, k >= 0): a damped
   fixed-point iteration b <- b + w (k V(b) - b) with w = 1 / (1 - g') from
   the last two iterates (the secant method on b - k V(b)), safeguarded by
   bisection in the bracket [0, k V(0)]; converged when |k V(b) - b| <=
   GWI_EQLIN_RTOL b (b the extra damping). *b receives the extra damping, *iters the evaluations of V.
   GW_ENOCONV after GWI_EQLIN_MAX_IT evaluations. */
gw_status gwi_eqlin_solve(gwi_eqlin_fn f, void *user, double k, double *b, unsigned *iters);

/* Vector fixed point b_i = k_i V_i(b) over n <= 6 DOFs (coupled: V_i depends on
   every b): b <- b + w (g(b) - b) with w = 1/2, halved (down to 1/64) whenever
   the residual max_i |g_i - b_i| grows; converged when it is <= GWI_EQLIN_RTOL
   max_i b_i; GW_ENOCONV after 4 GWI_EQLIN_MAX_IT evaluations. */
typedef gw_status (*gwi_eqlin_vec_fn)(void *user, const double *b, double *v);
gw_status gwi_eqlin_solve_vec(gwi_eqlin_vec_fn f, void *user, size_t n, const double *k, double *b,
                              unsigned *iters);

#endif /* GW_ANALYSIS_EQLIN_H */
