/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Private to the SISO identification's two files: identify.c (arguments,
 * band, bad points, scales, order search, model) and identify_sk.c (the
 * fit of one order: Levy + Sanathanan-Koerner least squares, stability
 * reflection, exact passivity check and repair). Every symbol is gwi_ and
 * hidden.
 */
#ifndef GW_RADFIT_IDENTIFY_IMPL_H
#define GW_RADFIT_IDENTIFY_IMPL_H

#include <lapacke.h>
#include "radfit/radfit_internal.h"

#define NCOL_MAX (2 * GWI_RF_MAX + 1)
#define NCON_MAX (2 * GWI_RF_MAX)
#define PASSIVE_DELTA 1e-6 /* Re K target at repaired points, fraction of max |K| */

typedef struct rf_work {
    size_t m;          /* points used */
    double *w;         /* omega of the points [rad/s] */
    double *x;         /* scaled frequency w / ws */
    double *a, *b;     /* scaled A (incl. A_inf) and B */
    double ws, ks;     /* frequency and kernel scales */
    double wa, wb;     /* 1/sqrt(SST) of scaled A and B */
    int known;         /* A_inf known */
    double ainf;       /* scaled known A_inf */
    double ainf_exact; /* known A_inf as given [kg m^2] */
    double *mat, *mcopy, *rhs, *rcopy, *con, *dcon, *work;
    lapack_int *jpvt;
    lapack_int lwork;
    double rcond_min;  /* worst reciprocal condition number seen */
    int rank_def;      /* a rank-deficient solve occurred */
    const gw_radfit_params *p;
} rf_work;

/* one order's fit (scaled: denominator q, numerator pp, A_inf ahat) */
typedef struct order_fit {
    size_t n;
    double q[GWI_RF_MAX], pp[GWI_RF_MAX];
    double ahat, r2a, r2b, maxre, margin;
    int iterations, passive, stable, reflected, ncon;
} order_fit;

/* the fit of order n (gwi_radfit_identify's search calls it per order) */
gw_status gwi_rf_fit_order(rf_work *wk, size_t n, order_fit *of);
/* the full numerator P of the scaled model from its free coefficients pp */
void gwi_rf_full_num(size_t n, const double *pp, double *P);

#endif /* GW_RADFIT_IDENTIFY_IMPL_H */
