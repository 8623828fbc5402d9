/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The fit of one order of the SISO identification (split from identify.c;
 * docs/physics.md section 3): Levy's linearisation then Sanathanan-Koerner
 * re-weighting, each step a real stacked least-squares problem solved by
 * column-equilibrated QR (dgeqrf + dormqr + dtrtrs, condition of R by
 * dtrcon, rank-revealing dgelsy fallback); unstable poles reflected, the
 * numerator (and an estimated A_inf) refitted exactly for the fixed
 * denominator; passivity checked exactly (sign of Re(P(jw) Q(jw)*) in w^2)
 * and repaired by an active-set sequence of equality-constrained
 * least-squares problems on the numerator (dgglse).
 */
#include "radfit/identify_impl.h"
#include "common/gw_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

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
void gwi_rf_full_num(size_t n, const double *pp, double *P)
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
    gwi_rf_full_num(n, pp, P);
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


gw_status gwi_rf_fit_order(rf_work *wk, size_t n, order_fit *of)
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
        GWI_TRY(st);
    }
    /* the flag and the margin logged come from the same check */
    of->passive = scaled_passive(wk, n, of->q, of->pp, &of->margin, NULL, 0, NULL);
    objective(wk, n, of->q, of->pp, of->ahat, &of->r2a, &of->r2b);
    of->maxre = max_real_root(n, of->q) * wk->ws;
    of->stable = of->maxre < 0.0;
    return GW_OK;
}
