/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gw_radfit_identify: rational radiation kernel K(s) = s P'(s) / Q(s) from
 * frequency-domain data (physics.md section 3). Frequencies are scaled by a
 * reference frequency and K by max |K|; Levy's linearisation is followed by
 * Sanathanan-Koerner re-weighting, each step a real stacked least-squares
 * problem solved by column-equilibrated QR (LAPACK dgels, with the condition
 * number of R checked by dtrcon and a rank-revealing dgelsy fallback).
 * (The QR is dgeqrf + dormqr + dtrtrs, i.e. what dgels does without its
 * norm-based rescaling pass, which costs more than the solve at these sizes.)
 * Rows are weighted so that the objective is (1 - R^2_A) + (1 - R^2_B).
 * After every step unstable poles are reflected and the numerator (and, for
 * the estimated A_inf, A_inf itself) is refitted exactly for the fixed
 * denominator. Passivity is checked exactly (sign of the polynomial
 * Re(P(jw) Q(jw)*) in w^2) and repaired by an active-set sequence of
 * equality-constrained least-squares problems on the numerator (dgglse).
 * The order is raised from order_min until both R^2 reach r2_min.
 */
#include "radfit/radfit_internal.h"
#include "common/gw_internal.h"
#include "hydro/hydro_view.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

#define NCOL_MAX (2 * GWI_RF_MAX + 1)
#define NCON_MAX (2 * GWI_RF_MAX)
#define PASSIVE_DELTA 1e-6 /* Re K target at repaired points, fraction of max |K| */

gw_status gw_radfit_params_init(gw_radfit_params *p)
{
    if (!p)
        return GW_EINVAL;
    memset(p, 0, sizeof(*p));
    p->struct_size = sizeof(*p);
    p->order_min = 2;
    p->order_max = 12;
    p->r2_min = 0.99;
    p->iterations = 20;
    p->omega_min = 0.0;
    p->omega_max = 0.0;
    p->ainf_mode = GW_AINF_AUTO;
    p->enforce_stability = 1;
    p->enforce_passivity = 1;
    p->log = NULL;
    p->log_user = NULL;
    return GW_OK;
}

/* ------------------------------------------------------------------------ */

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

void gwi_radfit_log(const gw_radfit_params *p, gw_status s, const char *fmt, ...)
{
    if (!p || !p->log)
        return;
    va_list ap;
    va_start(ap, fmt);
    gwi_vlogf(p->log, p->log_user, s, fmt, ap);
    va_end(ap);
}

/* min || M x - r || for col-major M (rows x cols, ld = rows); M and r are
   destroyed. Columns are equilibrated; QR by dgeqrf/dormqr, rcond of R by dtrcon;
   rank-revealing dgelsy when R is (nearly) singular. */
static gw_status ls_solve(rf_work *wk, size_t rows, size_t cols, double *M, double *r, double *x)
{
    double cs[NCOL_MAX];
    /* LAPACK must never see (and print about) an illegal size */
    if (cols < 1 || cols > NCOL_MAX || rows < cols || (size_t)wk->lwork < rows + 4 * cols)
        return GW_ESIZE;
    for (size_t j = 0; j < cols; ++j) {
        double s = 0.0;
        for (size_t i = 0; i < rows; ++i)
            s += M[j * rows + i] * M[j * rows + i];
        s = sqrt(s);
        cs[j] = s > 0.0 ? 1.0 / s : 1.0;
        for (size_t i = 0; i < rows; ++i)
            M[j * rows + i] *= cs[j];
    }
    memcpy(wk->mcopy, M, sizeof(double) * rows * cols);
    memcpy(wk->rcopy, r, sizeof(double) * rows);
    /* Householder QR (dgeqrf), r <- Q^T r (dormqr), then R x = (Q^T r)_1..cols */
    double tau[NCOL_MAX];
    lapack_int info = LAPACKE_dgeqrf_work(LAPACK_COL_MAJOR, (lapack_int)rows, (lapack_int)cols, M,
                                          (lapack_int)rows, tau, wk->work, wk->lwork);
    if (info == 0)
        info = LAPACKE_dormqr_work(LAPACK_COL_MAJOR, 'L', 'T', (lapack_int)rows, 1,
                                   (lapack_int)cols, M, (lapack_int)rows, tau, r,
                                   (lapack_int)rows, wk->work, wk->lwork);
    double rc = 0.0;
    if (info == 0) {
        lapack_int iw[NCOL_MAX];
        if (LAPACKE_dtrcon_work(LAPACK_COL_MAJOR, '1', 'U', 'N', (lapack_int)cols, M,
                                (lapack_int)rows, &rc, wk->work, iw) != 0)
            rc = 0.0;
        if (rc >= 1e-13)
            info = LAPACKE_dtrtrs_work(LAPACK_COL_MAJOR, 'U', 'N', 'N', (lapack_int)cols, 1, M,
                                       (lapack_int)rows, r, (lapack_int)rows);
    }
    if (info < 0)
        return GW_ESING;
    if (info > 0 || rc < 1e-13) {
        /* rank-revealing QR with column pivoting */
        memcpy(M, wk->mcopy, sizeof(double) * rows * cols);
        memcpy(r, wk->rcopy, sizeof(double) * rows);
        for (size_t j = 0; j < cols; ++j)
            wk->jpvt[j] = 0;
        lapack_int rank = 0;
        info = LAPACKE_dgelsy_work(LAPACK_COL_MAJOR, (lapack_int)rows, (lapack_int)cols, 1, M,
                                   (lapack_int)rows, r, (lapack_int)rows, wk->jpvt, 1e-13, &rank,
                                   wk->work, wk->lwork);
        if (info != 0)
            return GW_ESING;
        if ((size_t)rank < cols)
            wk->rank_def = 1;
    }
    if (rc < wk->rcond_min)
        wk->rcond_min = rc;
    for (size_t j = 0; j < cols; ++j) {
        x[j] = r[j] * cs[j];
        if (!isfinite(x[j]))
            return GW_ESING;
    }
    return GW_OK;
}

/* min || M x - r || subject to C x = d (dgglse); M rows x cols, C ncon x cols. */
static gw_status lse_solve(rf_work *wk, size_t rows, size_t cols, double *M, double *r,
                           size_t ncon, double *C, double *d, double *x)
{
    double cs[NCOL_MAX];
    /* dgglse: 0 <= P <= N <= M + P, and the workspace of the query */
    if (cols < 1 || cols > NCOL_MAX || ncon < 1 || ncon > cols || cols > rows + ncon ||
        (size_t)wk->lwork < rows + cols + ncon)
        return GW_ESIZE;
    for (size_t j = 0; j < cols; ++j) {
        double s = 0.0;
        for (size_t i = 0; i < rows; ++i)
            s += M[j * rows + i] * M[j * rows + i];
        for (size_t i = 0; i < ncon; ++i)
            s += C[j * ncon + i] * C[j * ncon + i];
        s = sqrt(s);
        cs[j] = s > 0.0 ? 1.0 / s : 1.0;
        for (size_t i = 0; i < rows; ++i)
            M[j * rows + i] *= cs[j];
        for (size_t i = 0; i < ncon; ++i)
            C[j * ncon + i] *= cs[j];
    }
    /* equilibrate constraint rows too */
    for (size_t i = 0; i < ncon; ++i) {
        double s = 0.0;
        for (size_t j = 0; j < cols; ++j)
            s += C[j * ncon + i] * C[j * ncon + i];
        s = sqrt(s);
        if (s > 0.0) {
            for (size_t j = 0; j < cols; ++j)
                C[j * ncon + i] /= s;
            d[i] /= s;
        }
    }
    double y[NCOL_MAX];
    lapack_int info = LAPACKE_dgglse_work(LAPACK_COL_MAJOR, (lapack_int)rows, (lapack_int)cols,
                                          (lapack_int)ncon, M, (lapack_int)rows, C,
                                          (lapack_int)ncon, r, d, y, wk->work, wk->lwork);
    if (info != 0)
        return GW_ESING;
    for (size_t j = 0; j < cols; ++j) {
        x[j] = y[j] * cs[j];
        if (!isfinite(x[j]))
            return GW_ESING;
    }
    return GW_OK;
}

/* 1/z without the C99 Annex G overhead (|z| is far from over/underflow here) */
static inline double complex cinv(double complex z)
{
    double a = creal(z), b = cimag(z), d = a * a + b * b;
    return (a / d) - I * (b / d);
}

/* monic Q(z) with q[0..n-1] */
static double complex qeval(size_t n, const double *q, double complex z)
{
    double complex v = 1.0;
    for (size_t k = n; k-- > 0;)
        v = v * z + q[k];
    return v;
}

/* One Levy (qp == NULL) or SK step: the linearised problem for Q.
   Known A_inf: Q K - s P' = 0, unknowns q_0..q_{n-1}, p'_0..p'_{n-2}.
   Estimated A_inf: Q Ac - R = 0 with Ac = A + B/(jw), unknowns q_0..q_{n-1},
   r_0..r_{n-2}, r_n = A_inf and the degree constraint r_{n-1} = A_inf q_{n-1}
   imposed with the previous A_inf; the first (Levy) step leaves r_{n-1} free
   to obtain that first A_inf. */
static gw_status sk_step(rf_work *wk, size_t n, const double *qp, double ahat_prev, double *q)
{
    size_t m = wk->m, rows = 2 * m;
    int freer = !wk->known && qp == NULL;
    size_t cols = wk->known ? 2 * n - 1 : 2 * n + (size_t)freer;
    double *M = wk->mat, *r = wk->rhs;
    for (size_t i = 0; i < m; ++i) {
        double xi = wk->x[i];
        double complex z = I * xi;
        double complex inv = qp ? cinv(qeval(n, qp, z)) : 1.0;
        double complex G;
        double wre, wim;
        if (wk->known) {
            G = wk->b[i] + I * xi * (wk->a[i] - wk->ainf);
            wre = wk->wb;
            wim = wk->wa / xi;
        } else {
            G = wk->a[i] - I * wk->b[i] / xi;
            wre = wk->wa;
            wim = wk->wb * xi;
        }
        double complex zk = 1.0; /* z^k */
        double complex col[NCOL_MAX];
        for (size_t k = 0; k < n; ++k) {
            /* q_k */
            if (!wk->known && k == n - 1 && !freer)
                col[k] = zk * (G - ahat_prev) * inv;
            else
                col[k] = zk * G * inv;
            if (wk->known) {
                if (k + 1 < n)
                    col[n + k] = -zk * z * inv; /* p'_k multiplies z^{k+1} */
            } else if (k + 1 < n) {
                col[n + k] = -zk * inv; /* r_k, k <= n-2 */
            } else if (freer) {
                col[2 * n] = -zk * inv; /* r_{n-1}, Levy step only */
            }
            zk *= z;
        }
        /* zk = z^n */
        if (!wk->known)
            col[2 * n - 1] = -zk * inv; /* r_n = A_inf */
        double complex rh = -zk * G * inv;
        for (size_t j = 0; j < cols; ++j) {
            M[j * rows + i] = wre * creal(col[j]);
            M[j * rows + m + i] = wim * cimag(col[j]);
        }
        r[i] = wre * creal(rh);
        r[m + i] = wim * cimag(rh);
    }
    double sol[NCOL_MAX];
    GWI_TRY(ls_solve(wk, rows, cols, M, r, sol));
    for (size_t k = 0; k < n; ++k)
        q[k] = sol[k];
    return GW_OK;
}

/* Build the numerator rows for fixed Q: unknowns p'_0..p'_{n-2} and, when
   A_inf is estimated, a_hat last. Returns the column count. */
static size_t num_rows(rf_work *wk, size_t n, const double *q, double *M, double *r)
{
    size_t m = wk->m, rows = 2 * m;
    size_t np = n - 1, cols = wk->known ? np : np + 1;
    for (size_t i = 0; i < m; ++i) {
        double xi = wk->x[i];
        double complex z = I * xi;
        double complex inv = cinv(qeval(n, q, z));
        double complex zk = z;
        for (size_t k = 0; k < np; ++k) {
            double complex phi = zk * inv;
            M[k * rows + i] = wk->wb * creal(phi);          /* B row */
            M[k * rows + m + i] = wk->wa * cimag(phi) / xi; /* A row */
            zk *= z;
        }
        r[i] = wk->wb * wk->b[i];
        if (wk->known) {
            r[m + i] = wk->wa * (wk->a[i] - wk->ainf);
        } else {
            M[np * rows + i] = 0.0;
            M[np * rows + m + i] = wk->wa;
            r[m + i] = wk->wa * wk->a[i];
        }
    }
    return cols;
}

/* Objective (1 - R2_A) + (1 - R2_B) and the two R^2 of a scaled model. */
static double objective(const rf_work *wk, size_t n, const double *q, const double *pp,
                        double ahat, double *r2a, double *r2b)
{
    double sa = 0.0, sb = 0.0;
    for (size_t i = 0; i < wk->m; ++i) {
        double complex z = I * wk->x[i];
        double complex pv = 0.0;
        for (size_t k = n - 1; k-- > 0;)
            pv = pv * z + pp[k];
        double complex K = z * pv * cinv(qeval(n, q, z));
        double ea = wk->a[i] - (ahat + cimag(K) / wk->x[i]);
        double eb = wk->b[i] - creal(K);
        sa += ea * ea;
        sb += eb * eb;
    }
    sa *= wk->wa * wk->wa;
    sb *= wk->wb * wk->wb;
    if (r2a)
        *r2a = 1.0 - sa;
    if (r2b)
        *r2b = 1.0 - sb;
    double j = sa + sb;
    return isfinite(j) ? j : INFINITY;
}

/* scaled ascending P = s P'(s) */
static void full_num(size_t n, const double *pp, double *P)
{
    P[0] = 0.0;
    for (size_t k = 1; k < n; ++k)
        P[k] = pp[k - 1];
}

/* Passivity on the scaled model over the (scaled) margin grid. */
static int scaled_passive(const rf_work *wk, size_t n, const double *q, const double *pp,
                          double *margin, double *xneg, size_t cap, size_t *nneg)
{
    double P[GWI_RF_MAX], Q[GWI_RF_MAX + 1];
    full_num(n, pp, P);
    memcpy(Q, q, sizeof(double) * n);
    Q[n] = 1.0;
    int pas = 0;
    gwi_passivity(n, P, Q, 0.01 * wk->x[0], 100.0 * wk->x[wk->m - 1], margin, &pas, xneg, cap,
                  nneg);
    return pas;
}

/* Numerator (and a_hat) for fixed Q, unconstrained. */
static gw_status refit_num(rf_work *wk, size_t n, const double *q, double *pp, double *ahat)
{
    size_t cols = num_rows(wk, n, q, wk->mat, wk->rhs);
    double sol[NCOL_MAX];
    GWI_TRY(ls_solve(wk, 2 * wk->m, cols, wk->mat, wk->rhs, sol));
    for (size_t k = 0; k + 1 < n; ++k)
        pp[k] = sol[k];
    *ahat = wk->known ? wk->ainf : sol[n - 1];
    return GW_OK;
}

/* One constraint row for the numerator (p'_0..p'_{n-2}, then a_hat = 0):
   xc == 0 / inf: lowest / highest coefficient of Re(P(jw) Q(jw)*) in w^2;
   otherwise Re K(j xc). Returns the target value. */
static double con_row(size_t n, const double *q, const double *pp, double xc, double kmax,
                      double *row)
{
    size_t np = n - 1;
    for (size_t k = 0; k <= np; ++k)
        row[k] = 0.0;
    if (xc == 0.0 || isinf(xc)) {
        size_t l = isinf(xc) ? n - 1 : 1;
        for (size_t k = 1; k < n; ++k) {
            if (2 * l < k || 2 * l - k > n)
                continue;
            size_t mm = 2 * l - k;
            size_t dd = k > mm ? k - mm : mm - k;
            double sgn = ((dd / 2) % 2) ? -1.0 : 1.0;
            row[k - 1] = sgn * (mm == n ? 1.0 : q[mm]);
        }
        double s = 0.0;
        for (size_t k = 0; k < np; ++k)
            s += fabs(row[k] * pp[k]);
        return 1e-9 * s;
    }
    double complex z = I * xc;
    double complex inv = cinv(qeval(n, q, z));
    double complex zk = z;
    for (size_t k = 0; k < np; ++k) {
        row[k] = creal(zk * inv);
        zk *= z;
    }
    return PASSIVE_DELTA * kmax;
}

/* Passivity repair for fixed Q: min ||M x - r|| subject to Re K(j w) >= 0,
   by an active-set method on a working set of equality constraints (the
   minima of the violating intervals found by the exact check, or the
   lowest/highest coefficient of Re(P Q*) when the sign is wrong as w -> 0 or
   w -> infinity). Each working-set problem is solved by dgglse; the most
   violated constraint is added, constraints whose Lagrange multiplier has
   the wrong sign are dropped. Stops when the exact check passes. */
static gw_status repair_passivity(rf_work *wk, size_t n, const double *q, double *pp,
                                  double *ahat, int *passive, int *ncon_out)
{
    double xc[NCON_MAX];
    size_t nc = 0;
    size_t np = n - 1, cols = wk->known ? np : np + 1, rows = 2 * wk->m;
    double kmax = 0.0;
    for (size_t i = 0; i < wk->m; ++i)
        kmax = fmax(kmax, hypot(wk->b[i], wk->x[i] * (wk->a[i] - *ahat)));
    int added_total = 0;
    for (int it = 0; it < 4 * (int)n + 8; ++it) {
        double xneg[NCON_MAX];
        size_t nneg = 0;
        double mg;
        if (scaled_passive(wk, n, q, pp, &mg, xneg, NCON_MAX, &nneg)) {
            *passive = 1;
            *ncon_out = added_total;
            return GW_OK;
        }
        /* most violated new candidate: asymptotic ones first */
        int pick = -1;
        double worst = INFINITY;
        for (size_t k = 0; k < nneg; ++k) {
            int dup = 0;
            for (size_t l = 0; l < nc; ++l)
                if (xc[l] == xneg[k] ||
                    (isfinite(xc[l]) && xc[l] > 0 && fabs(xneg[k] / xc[l] - 1.0) < 1e-3))
                    dup = 1;
            if (dup)
                continue;
            double v = -INFINITY;
            if (isfinite(xneg[k]) && xneg[k] > 0.0) {
                double complex z = I * xneg[k];
                double complex pv = 0.0;
                for (size_t j = np; j-- > 0;)
                    pv = pv * z + pp[j];
                v = creal(z * pv / qeval(n, q, z));
            }
            if (v < worst) {
                worst = v;
                pick = (int)k;
            }
        }
        if (pick < 0 || nc + 1 >= cols)
            break;
        xc[nc++] = xneg[pick];
        added_total++;
        /* solve the working-set problem, dropping wrong-sign multipliers */
        for (int inner = 0; inner <= (int)NCON_MAX; ++inner) {
            double *C = wk->con, *d = wk->dcon;
            double row[NCOL_MAX];
            for (size_t c = 0; c < nc; ++c) {
                d[c] = con_row(n, q, pp, xc[c], kmax, row);
                for (size_t k = 0; k < cols; ++k)
                    C[k * nc + c] = k < np ? row[k] : 0.0;
            }
            num_rows(wk, n, q, wk->mat, wk->rhs);
            double sol[NCOL_MAX];
            gw_status st = lse_solve(wk, rows, cols, wk->mat, wk->rhs, nc, C, d, sol);
            if (st != GW_OK) {
                *passive = scaled_passive(wk, n, q, pp, &mg, NULL, 0, NULL);
                *ncon_out = added_total;
                return GW_OK;
            }
            for (size_t k = 0; k < np; ++k)
                pp[k] = sol[k];
            if (!wk->known)
                *ahat = sol[np];
            if (nc <= 1)
                break;
            /* multipliers: C^T lambda = 2 M^T (M x - r), in the LS sense */
            num_rows(wk, n, q, wk->mat, wk->rhs);
            double g[NCOL_MAX];
            for (size_t k = 0; k < cols; ++k) {
                double acc = 0.0;
                for (size_t i = 0; i < rows; ++i) {
                    double res = -wk->rhs[i];
                    for (size_t j = 0; j < cols; ++j)
                        res += wk->mat[j * rows + i] * sol[j];
                    acc += wk->mat[k * rows + i] * res;
                }
                g[k] = 2.0 * acc;
            }
            double ct[NCOL_MAX * NCON_MAX];
            for (size_t c = 0; c < nc; ++c) {
                (void)con_row(n, q, pp, xc[c], kmax, row);
                for (size_t k = 0; k < cols; ++k)
                    ct[c * cols + k] = k < np ? row[k] : 0.0; /* col-major cols x nc */
            }
            lapack_int info = LAPACKE_dgels_work(LAPACK_COL_MAJOR, 'N', (lapack_int)cols,
                                                 (lapack_int)nc, 1, ct, (lapack_int)cols, g,
                                                 (lapack_int)cols, wk->work, wk->lwork);
            if (info != 0)
                break;
            size_t drop = nc;
            double most = 0.0;
            for (size_t c = 0; c + 1 < nc; ++c) /* never drop the one just added */
                if (g[c] < most) {
                    most = g[c];
                    drop = c;
                }
            if (drop == nc)
                break;
            for (size_t c = drop; c + 1 < nc; ++c)
                xc[c] = xc[c + 1];
            nc--;
        }
    }
    double mg;
    *passive = scaled_passive(wk, n, q, pp, &mg, NULL, 0, NULL);
    *ncon_out = added_total;
    return GW_OK;
}

/* reflect roots with Re >= 0 into the left half-plane; returns how many */
static int stabilise(size_t n, double *q)
{
    double re[GWI_RF_MAX], im[GWI_RF_MAX];
    if (gwi_poly_roots(n, q, re, im) != GW_OK)
        return -1;
    int cnt = 0;
    for (size_t i = 0; i < n; ++i) {
        if (re[i] >= 0.0) {
            double mag = hypot(re[i], im[i]);
            re[i] = re[i] > 0.0 ? -re[i] : -1e-6 * (mag > 0.0 ? mag : 1.0);
            cnt++;
        }
    }
    if (cnt) {
        double nq[GWI_RF_MAX + 1];
        gwi_poly_from_roots(n, re, im, nq);
        memcpy(q, nq, sizeof(double) * n);
    }
    return cnt;
}

static double max_real_root(size_t n, const double *q)
{
    double re[GWI_RF_MAX], im[GWI_RF_MAX];
    if (gwi_poly_roots(n, q, re, im) != GW_OK)
        return NAN;
    double mx = -INFINITY;
    for (size_t i = 0; i < n; ++i)
        mx = fmax(mx, re[i]);
    return mx;
}

typedef struct order_fit {
    size_t n;
    double q[GWI_RF_MAX], pp[GWI_RF_MAX];
    double ahat, r2a, r2b, maxre, margin;
    int iterations, passive, stable, reflected, ncon;
} order_fit;

static gw_status fit_order(rf_work *wk, size_t n, order_fit *of)
{
    const gw_radfit_params *p = wk->p;
    double q[GWI_RF_MAX], pp[GWI_RF_MAX], ahat;
    double bq[GWI_RF_MAX], bpp[GWI_RF_MAX], bahat = 0.0, bj = INFINITY;
    double ahat_prev = wk->known ? wk->ainf : wk->a[wk->m - 1];
    const double *qp = NULL;
    double qprev[GWI_RF_MAX];
    double jprev = INFINITY;
    int it, reflected = 0;
    for (it = 0; it <= p->iterations; ++it) {
        GWI_TRY(sk_step(wk, n, qp, ahat_prev, q));
        if (p->enforce_stability) {
            int c = stabilise(n, q);
            if (c < 0)
                return GW_ESING;
            reflected += c;
        }
        GWI_TRY(refit_num(wk, n, q, pp, &ahat));
        double j = objective(wk, n, q, pp, ahat, NULL, NULL);
        if (j < bj) {
            bj = j;
            memcpy(bq, q, sizeof(q));
            memcpy(bpp, pp, sizeof(pp));
            bahat = ahat;
        }
        /* converged when the denominator (and A_inf) no longer move */
        double dq = 0.0, nq = 1.0;
        for (size_t k = 0; k < n; ++k) {
            dq += (q[k] - qprev[k]) * (q[k] - qprev[k]);
            nq += q[k] * q[k];
        }
        dq += (ahat - ahat_prev) * (ahat - ahat_prev);
        nq += ahat * ahat;
        int conv = it > 0 && (dq <= 1e-22 * nq || fabs(j - jprev) <= 1e-10 * j);
        memcpy(qprev, q, sizeof(q));
        qp = qprev;
        ahat_prev = ahat;
        jprev = j;
        if (conv)
            break;
    }
    if (!isfinite(bj))
        return GW_ESING;
    of->n = n;
    of->iterations = it > p->iterations ? p->iterations : it;
    of->reflected = reflected;
    memcpy(of->q, bq, sizeof(bq));
    memcpy(of->pp, bpp, sizeof(bpp));
    of->ahat = bahat;
    of->ncon = 0;
    double mg;
    of->passive = scaled_passive(wk, n, of->q, of->pp, &mg, NULL, 0, NULL);
    if (!of->passive && p->enforce_passivity) {
        /* numerator only: an estimated A_inf stays at the unconstrained joint
           optimum (it is set by the high-frequency data, the violations are
           a property of P) */
        int known = wk->known;
        double ainf = wk->ainf;
        wk->known = 1;
        wk->ainf = of->ahat;
        gw_status st = repair_passivity(wk, n, of->q, of->pp, &of->ahat, &of->passive, &of->ncon);
        wk->known = known;
        wk->ainf = ainf;
        if (st != GW_OK)
            return st;
    }
    /* the flag and the margin logged come from the same check */
    of->passive = scaled_passive(wk, n, of->q, of->pp, &of->margin, NULL, 0, NULL);
    objective(wk, n, of->q, of->pp, of->ahat, &of->r2a, &of->r2b);
    of->maxre = max_real_root(n, of->q) * wk->ws;
    of->stable = of->maxre < 0.0;
    return GW_OK;
}

/* ------------------------------------------------------------------------ */
/* bad points                                                                */

/* Lagrange cubic through 4 neighbours, evaluated at xi */
static double lagr4(const double *xs, const double *ys, double xi)
{
    double v = 0.0;
    for (int a = 0; a < 4; ++a) {
        double l = 1.0;
        for (int b = 0; b < 4; ++b)
            if (b != a)
                l *= (xi - xs[b]) / (xs[a] - xs[b]);
        v += l * ys[a];
    }
    return v;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Mark points: keep[i] = 0 for negative damping and isolated spikes. */
static size_t detect_bad(const gw_radfit_params *p, int offdiag, size_t n, const double *w,
                         const double *A, const double *B, unsigned char *keep, double *tmp)
{
    size_t dropped = 0;
    double bmax = 0.0, amin = INFINITY, amax = -INFINITY;
    for (size_t i = 0; i < n; ++i) {
        bmax = fmax(bmax, offdiag ? fabs(B[i]) : B[i]);
        amin = fmin(amin, A[i]);
        amax = fmax(amax, A[i]);
    }
    for (size_t i = 0; i < n && !offdiag; ++i) {
        if (keep[i] && B[i] < 0.0) {
            keep[i] = 0;
            dropped++;
            gwi_radfit_log(p, GW_OK, "radfit: dropped w = %.6g rad/s: negative damping B = %.4g (%.2g %% of max B)",
                   w[i], B[i], 100.0 * B[i] / bmax);
        }
    }
    if (n < 9)
        return dropped;
    /* spikes: deviation from the cubic through the two neighbours on each
       side, compared with the median deviation (robust scale) */
    for (int which = 0; which < 2; ++which) {
        const double *y = which ? A : B;
        double range = which ? amax - amin : bmax;
        size_t cnt = 0;
        for (size_t i = 2; i + 2 < n; ++i) {
            double xs[4] = {w[i - 2], w[i - 1], w[i + 1], w[i + 2]};
            double ys[4] = {y[i - 2], y[i - 1], y[i + 1], y[i + 2]};
            tmp[cnt++] = fabs(y[i] - lagr4(xs, ys, w[i]));
        }
        double *dev = tmp + n;
        memcpy(dev, tmp, sizeof(double) * cnt);
        qsort(tmp, cnt, sizeof(double), cmp_double);
        double med = tmp[cnt / 2];
        for (size_t i = 2; i + 2 < n; ++i) {
            double d = dev[i - 2];
            if (keep[i] && d > 50.0 * med && d > 0.05 * range) {
                keep[i] = 0;
                dropped++;
                gwi_radfit_log(p, GW_OK,
                       "radfit: dropped w = %.6g rad/s: %s spike (%.3g off its neighbours, %.2g %% of range)",
                       w[i], which ? "added-mass" : "damping", d, 100.0 * d / range);
            }
        }
    }
    return dropped;
}

size_t gwi_radfit_bad_points(const gw_radfit_params *p, int offdiag, size_t n, const double *w,
                             const double *A, const double *B, unsigned char *keep, double *tmp)
{
    return detect_bad(p, offdiag, n, w, A, B, keep, tmp);
}

/* ------------------------------------------------------------------------ */

/* Every refusal names the field in the caller's log (issues 20, 22). */
static gw_status rf_bad(const gw_radfit_params *p, gw_status st, const char *what)
{
    if (p->log) {
        char msg[256];
        snprintf(msg, sizeof msg, "radfit params: %s", what);
        p->log(p->log_user, st, msg);
    }
    return st;
}

static gw_status radfit_validate(const gw_radfit_params *p)
{
    if (!isfinite(p->r2_min)) return rf_bad(p, GW_ENONFINITE, "r2_min is not finite");
    if (!isfinite(p->omega_min) || !isfinite(p->omega_max))
        return rf_bad(p, GW_ENONFINITE, "omega_min or omega_max is not finite (0 = no bound)");
    if (p->order_min < 1 || p->order_max < p->order_min || p->order_max > GWI_RF_MAX)
        return rf_bad(p, GW_EINVAL, "order_min, order_max: need 1 <= order_min <= order_max <= "
                                    "GW_MAX_RAD_ORDER");
    if (p->order_max < 2)
        return rf_bad(p, GW_EINVAL, "order_max < 2: order 1 cannot have both K(0) = 0 and "
                                    "relative degree 1");
    if (!(p->r2_min > 0.0 && p->r2_min <= 1.0)) return rf_bad(p, GW_EINVAL, "r2_min: (0, 1]");
    if (p->iterations < 1 || p->iterations > 10000)
        return rf_bad(p, GW_EINVAL, "iterations: 1..10000");
    if (p->omega_min < 0.0 || p->omega_max < 0.0)
        return rf_bad(p, GW_EINVAL, "omega_min, omega_max: >= 0 (0 = no bound)");
    if (p->omega_max > 0.0 && p->omega_max <= p->omega_min)
        return rf_bad(p, GW_EINVAL, "omega_max <= omega_min: the band is empty");
    if (p->ainf_mode != GW_AINF_AUTO && p->ainf_mode != GW_AINF_KNOWN &&
        p->ainf_mode != GW_AINF_ESTIMATE)
        return rf_bad(p, GW_EINVAL, "ainf_mode is not a gw_ainf_mode");
    /* the 0/1 flags, checked alike (as gw_pto_law.reactive, gw_design_params') */
    if (p->enforce_stability != 0 && p->enforce_stability != 1)
        return rf_bad(p, GW_EINVAL, "enforce_stability: a 0/1 flag");
    if (p->enforce_passivity != 0 && p->enforce_passivity != 1)
        return rf_bad(p, GW_EINVAL, "enforce_passivity: a 0/1 flag");
    return GW_OK;
}

/* Copy of the caller's set (any accepted struct_size) over the defaults, validated. */
gw_status gwi_radfit_params_in(gw_radfit_params *dst, const gw_radfit_params *src)
{
    if (!dst || !src) return GW_EINVAL;
    (void)gw_radfit_params_init(dst);
    GWI_TRY(gwi_struct_in(dst, sizeof *dst, src, GWI_LAYOUT_SAME(gw_radfit_params)));
    return radfit_validate(dst);
}

static gw_status build_model(const rf_work *wk, const order_fit *of, gw_radfit **out)
{
    size_t n = of->n;
    double num[GWI_RF_MAX], den[GWI_RF_MAX + 1];
    double P[GWI_RF_MAX];
    full_num(n, of->pp, P);
    for (size_t k = 0; k < n; ++k) {
        double sc = pow(wk->ws, (double)(n - k));
        den[k] = of->q[k] * sc;
        num[k] = wk->ks * P[k] * sc;
    }
    den[n] = 1.0;
    gw_radfit *f = NULL;
    double ainf = wk->known ? wk->ainf_exact : of->ahat * wk->ks / wk->ws;
    GWI_TRY(gwi_radfit_make(n, num, den, ainf, &f));
    f->has_quality = 1;
    f->quality.r2_added_mass = of->r2a;
    f->quality.r2_damping = of->r2b;
    f->quality.iterations = of->iterations;
    f->quality.points_used = wk->m;
    f->quality.omega_min = wk->w[0];
    f->quality.omega_max = wk->w[wk->m - 1];
    f->quality.passivity_margin = of->margin;
    double mx = -INFINITY;
    if (f->pole_status == GW_OK)
        for (size_t i = 0; i < n; ++i)
            mx = fmax(mx, f->pole_re[i]);
    else
        mx = of->maxre;
    f->quality.max_pole_real = mx;
    *out = f;
    return GW_OK;
}

gw_status gw_radfit_identify(const gw_hydro *hdata, const gw_radfit_params *p, gw_radfit **out)
{
    return gwi_radfit_identify(hdata, p, NULL, out, NULL);
}

gw_status gwi_radfit_identify(const gw_hydro *hdata, const gw_radfit_params *p,
                              const gwi_rf_opts *o, gw_radfit **out, int *accepted_out)
{
    gwi_hydro_view dv;
    const gwi_hydro_view *data = &dv;
    if (!hdata || !out)
        return GW_EINVAL;
    const int offdiag = o ? o->offdiag : 0;
    const int keep_best = o ? o->keep_best : 0;
    gw_radfit_params p_in;
    gw_status st = gwi_radfit_params_in(&p_in, p);
    p = &p_in;
    if (st != GW_OK)
        return st;
    gwi_hydro_view_of(hdata, &dv);
    size_t N = data->n;
    if (N < 1 || !data->omega || !data->added_mass || !data->damping)
        return GW_EINVAL;
    for (size_t i = 0; i < N; ++i)
        if (!isfinite(data->omega[i]) || !isfinite(data->added_mass[i]) ||
            !isfinite(data->damping[i]))
            return GW_ENONFINITE;
    int known;
    double ainf = 0.0;
    switch (p->ainf_mode) {
    case GW_AINF_KNOWN:
        if (!data->has_ainf) {
            gwi_radfit_log(p, GW_ESTATE, "radfit: GW_AINF_KNOWN but the data has no A_inf");
            return GW_ESTATE;
        }
        known = 1;
        break;
    case GW_AINF_ESTIMATE:
        known = 0;
        break;
    default:
        known = data->has_ainf;
        break;
    }
    if (known) {
        ainf = data->a_inf;
        if (!isfinite(ainf))
            return GW_ENONFINITE;
    }
    double wlo = p->omega_min, whi = p->omega_max > 0.0 ? p->omega_max : INFINITY;

    /* allocations: per-point arrays, then the LS matrices */
    size_t ncolmax = 2 * (size_t)p->order_max + 1;
    unsigned char *keep = calloc(N, 1);
    double *pts = malloc(sizeof(double) * (6 * N + 16));
    if (!keep || !pts) {
        free(keep);
        free(pts);
        return GW_ENOMEM;
    }
    size_t inband = 0;
    for (size_t i = 0; i < N; ++i) {
        double w = data->omega[i];
        keep[i] = (w >= wlo && w <= whi);
        inband += keep[i];
    }
    if (inband == 0) {
        gwi_radfit_log(p, GW_ESIZE, "radfit: no data points in the band [%g, %g] rad/s", wlo, whi);
        free(keep);
        free(pts);
        return GW_ESIZE;
    }
    size_t dropped = 0;
    {
        /* compact the band, then look for bad points among the band's points */
        double *cw = pts, *ca = pts + N, *cb = pts + 2 * N;
        size_t *idx = malloc(sizeof(size_t) * N);
        unsigned char *ck = malloc(N);
        if (!idx || !ck) {
            free(idx);
            free(ck);
            free(keep);
            free(pts);
            return GW_ENOMEM;
        }
        size_t c = 0;
        for (size_t i = 0; i < N; ++i)
            if (keep[i]) {
                cw[c] = data->omega[i];
                ca[c] = data->added_mass[i];
                cb[c] = data->damping[i];
                ck[c] = 1;
                idx[c++] = i;
            }
        dropped = detect_bad(p, offdiag, c, cw, ca, cb, ck, pts + 3 * N);
        for (size_t j = 0; j < c; ++j)
            keep[idx[j]] = ck[j];
        free(idx);
        free(ck);
    }
    size_t m = 0;
    for (size_t i = 0; i < N; ++i)
        m += keep[i];
    if (o && o->keep_out)
        memcpy(o->keep_out, keep, N);
    size_t nmin = (size_t)(p->order_min < 2 ? 2 : p->order_min);
    size_t need = known ? 2 * nmin - 1 : 2 * nmin;
    /* 2m real rows; ask for at least one more point than unknowns */
    if (m < need + 1) {
        gwi_radfit_log(p, GW_ESIZE,
               "radfit: %zu usable points in the band (%zu dropped) are too few for order %zu "
               "(need %zu)",
               m, dropped, nmin, need + 1);
        free(keep);
        free(pts);
        return GW_ESIZE;
    }
    rf_work wk;
    memset(&wk, 0, sizeof(wk));
    wk.p = p;
    wk.m = m;
    wk.w = pts;
    wk.x = pts + m;
    wk.a = pts + 2 * m;
    wk.b = pts + 3 * m;
    wk.known = known;
    {
        size_t j = 0;
        for (size_t i = 0; i < N; ++i)
            if (keep[i]) {
                wk.w[j] = data->omega[i];
                wk.a[j] = data->added_mass[i];
                wk.b[j] = data->damping[i];
                j++;
            }
    }
    free(keep);
    /* scales: ws = frequency of the largest damping, ks = max |K| */
    size_t imax = 0;
    for (size_t i = 0; i < m; ++i)
        if ((offdiag ? fabs(wk.b[i]) > fabs(wk.b[imax]) : wk.b[i] > wk.b[imax]))
            imax = i;
    wk.ws = wk.w[imax];
    double aref = known ? ainf : wk.a[m - 1];
    double ks = 0.0;
    for (size_t i = 0; i < m; ++i)
        {
        double kr = wk.b[i], ki = wk.w[i] * (wk.a[i] - aref);
        ks = fmax(ks, sqrt(kr * kr + ki * ki));
    }
    if (!(ks > 0.0) || !(wk.ws > 0.0)) {
        gwi_radfit_log(p, GW_ESING, "radfit: the data has no radiation (K = 0 on the band)");
        free(pts);
        return GW_ESING;
    }
    wk.ks = ks;
    double ma = 0.0, mb = 0.0;
    for (size_t i = 0; i < m; ++i) {
        wk.x[i] = wk.w[i] / wk.ws;
        wk.a[i] *= wk.ws / ks;
        wk.b[i] /= ks;
        ma += wk.a[i];
        mb += wk.b[i];
    }
    ma /= (double)m;
    mb /= (double)m;
    double sa = 0.0, sb = 0.0;
    for (size_t i = 0; i < m; ++i) {
        sa += (wk.a[i] - ma) * (wk.a[i] - ma);
        sb += (wk.b[i] - mb) * (wk.b[i] - mb);
    }
    if (!(sa > 0.0) || !(sb > 0.0)) {
        gwi_radfit_log(p, GW_ESING, "radfit: A or B is constant on the band; R^2 is undefined");
        free(pts);
        return GW_ESING;
    }
    wk.wa = 1.0 / sqrt(sa);
    wk.wb = 1.0 / sqrt(sb);
    wk.ainf = known ? ainf * wk.ws / ks : 0.0;
    wk.ainf_exact = ainf;

    size_t rows = 2 * m;
    double qwork = 0.0, qw2 = 0.0, qw3 = 0.0;
    double dummy[1] = {0};
    lapack_int dj[1] = {0}, rk = 0;
    /* workspace queries: LDB >= max(M, N) even when the band has few points */
    size_t ldq = rows > ncolmax ? rows : ncolmax;
    LAPACKE_dgels_work(LAPACK_COL_MAJOR, 'N', (lapack_int)rows, (lapack_int)ncolmax, 1, dummy,
                       (lapack_int)rows, dummy, (lapack_int)ldq, &qwork, -1);
    LAPACKE_dgelsy_work(LAPACK_COL_MAJOR, (lapack_int)rows, (lapack_int)ncolmax, 1, dummy,
                        (lapack_int)rows, dummy, (lapack_int)ldq, dj, 1e-13, &rk, &qw2, -1);
    LAPACKE_dgglse_work(LAPACK_COL_MAJOR, (lapack_int)rows, (lapack_int)ncolmax,
                        (lapack_int)(ncolmax - 1), dummy, (lapack_int)rows, dummy,
                        (lapack_int)(ncolmax - 1), dummy, dummy, dummy, &qw3, -1);
    size_t lwork = (size_t)fmax(fmax(qwork, qw2), fmax(qw3, (double)(rows + 4 * ncolmax))) + 64;
    size_t tot = 2 * rows * ncolmax + 2 * rows + 2 * ncolmax * ncolmax + lwork;
    double *blk = malloc(sizeof(double) * tot);
    lapack_int *jp = malloc(sizeof(lapack_int) * (ncolmax + 1));
    if (!blk || !jp) {
        free(blk);
        free(jp);
        free(pts);
        return GW_ENOMEM;
    }
    wk.mat = blk;
    wk.mcopy = wk.mat + rows * ncolmax;
    wk.rhs = wk.mcopy + rows * ncolmax;
    wk.rcopy = wk.rhs + rows;
    wk.con = wk.rcopy + rows;
    wk.dcon = wk.con + ncolmax * ncolmax;
    wk.work = wk.dcon + ncolmax * ncolmax;
    wk.lwork = (lapack_int)lwork;
    wk.jpvt = jp;
    wk.rcond_min = INFINITY;

    gwi_radfit_log(p, GW_OK,
           "radfit: %zu points on [%.4g, %.4g] rad/s (%zu dropped), A_inf %s, scales w = %.4g rad/s, |K| = %.4g",
           m, wk.w[0], wk.w[m - 1], dropped, known ? "known" : "estimated", wk.ws, ks);

    order_fit best, cur;
    memset(&best, 0, sizeof(best));
    double bestscore = -INFINITY;
    int accepted = 0;
    st = GW_OK;
    for (size_t n = nmin; n <= (size_t)p->order_max; ++n) {
        size_t unk = known ? 2 * n - 1 : 2 * n;
        if (m < unk + 1) {
            gwi_radfit_log(p, GW_OK, "radfit: order %zu needs %zu points, only %zu: search stops", n,
                   unk + 1, m);
            break;
        }
        wk.rank_def = 0;
        wk.rcond_min = INFINITY;
        gw_status s2 = fit_order(&wk, n, &cur);
        if (s2 != GW_OK) {
            gwi_radfit_log(p, s2, "radfit: order %zu: least-squares failure (%s)", n, gw_strerror(s2));
            if (s2 == GW_ENOMEM) {
                st = s2;
                break;
            }
            continue;
        }
        int ok = cur.r2a >= p->r2_min && cur.r2b >= p->r2_min &&
                 (!p->enforce_stability || cur.stable) &&
                 (!p->enforce_passivity || cur.passive);
        gwi_radfit_log(p, GW_OK,
               "radfit: order %zu: R2_A = %.5f, R2_B = %.5f, max Re(pole) = %.3g rad/s%s, "
               "%s (margin %.2g%s), %d SK iterations, min rcond %.2g%s, A_inf %s %.6g",
               n, cur.r2a, cur.r2b, cur.maxre,
               cur.reflected ? " (unstable poles reflected in the iteration)" : "",
               cur.passive ? (cur.ncon ? "passive after repair" : "passive")
                           : (cur.ncon ? "NOT passive (the repair did not reach passivity)"
                                       : "NOT passive"),
               cur.margin, "", cur.iterations, wk.rcond_min,
               wk.rank_def ? " (rank-deficient, dgelsy)" : "", known ? "known" : "estimate",
               cur.ahat * wk.ks / wk.ws);
        double score = fmin(cur.r2a, cur.r2b);
        if (((cur.stable || !p->enforce_stability) && (cur.passive || !p->enforce_passivity) &&
             score > bestscore)) {
            bestscore = score;
            best = cur;
        }
        if (ok) {
            best = cur;
            accepted = 1;
            break;
        }
    }
    if (st == GW_OK && !accepted && keep_best && isfinite(bestscore)) {
        gwi_radfit_log(p, GW_ENOCONV,
               "radfit: no order in %d..%d reaches R^2 >= %g for A and B; keeping the best "
               "stable%s fit, order %zu (R2_A = %.5f, R2_B = %.5f)",
               p->order_min, p->order_max, p->r2_min, p->enforce_passivity ? ", passive" : "",
               best.n, best.r2a, best.r2b);
    } else if (st == GW_OK && !accepted) {
        if (isfinite(bestscore))
            gwi_radfit_log(p, GW_ENOCONV,
                   "radfit: no order in %d..%d reaches R^2 >= %g for A and B; best order %zu "
                   "(R2_A = %.5f, R2_B = %.5f)",
                   p->order_min, p->order_max, p->r2_min, best.n, best.r2a, best.r2b);
        else
            gwi_radfit_log(p, GW_ENOCONV, "radfit: no stable passive fit at orders %d..%d",
                   p->order_min, p->order_max);
        st = GW_ENOCONV;
    }
    if (st == GW_OK) {
        gw_radfit *f = NULL;
        st = build_model(&wk, &best, &f);
        if (st == GW_OK) {
            *out = f;
            if (accepted_out)
                *accepted_out = accepted;
        }
    }
    free(blk);
    free(jp);
    free(pts);
    return st;
}
