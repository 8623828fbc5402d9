/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Passivity repair of a MIMO radiation model (split from mimo.c): the
 * residues of all pairs change for fixed poles, the smallest R^2-weighted
 * change of A and B on each pair's points (QR by dgeqrf) subject to
 * K(0) = 0 and u^H H(w_k) u >= delta at the violating minima (u the
 * eigenvectors there), a least-distance problem solved exactly by
 * Lawson-Hanson LDP/NNLS (subproblems by dgelsy); the constraint set grows
 * over rounds until the check passes.
 */
#include "radfit/mimo_impl.h"
#include "common/gw_internal.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

/* ------------------------------------------------------------------------ */
/* residue parameters: theta (n reals per pair): a real pole carries Re r, a
   pair (p, conj p) carries (Re r, Im r).                                     */

/* value of the c-th parameter's basis in Re(sum_m r_m h(p_m)) for a pole
   function h given by hv[m] = h(p_m) */
static void basis_lin(const gwi_mimo_pair *pp, const double complex *hv, double *row)
{
    size_t m = 0;
    while (m < pp->n) {
        if (cimag(pp->pole[m]) == 0.0) {
            row[m] = creal(hv[m]);
            m += 1;
        } else {
            row[m] = creal(hv[m]) + creal(hv[m + 1]);
            row[m + 1] = -cimag(hv[m]) + cimag(hv[m + 1]);
            m += 2;
        }
    }
}

/* complex basis of K(jw): K = sum_c theta_c phi_c(jw) */
void gwi_mimo_basis_k(const gwi_mimo_pair *pp, double w, double complex *phi)
{
    size_t m = 0;
    while (m < pp->n) {
        double complex g0 = 1.0 / (I * w - pp->pole[m]);
        if (cimag(pp->pole[m]) == 0.0) {
            phi[m] = g0;
            m += 1;
        } else {
            double complex g1 = 1.0 / (I * w - pp->pole[m + 1]);
            phi[m] = g0 + g1;
            phi[m + 1] = I * g0 - I * g1;
            m += 2;
        }
    }
}

static void theta_get(const gwi_mimo_pair *pp, const double complex *res, double *th)
{
    size_t m = 0;
    while (m < pp->n) {
        th[m] = creal(res[m]);
        if (cimag(pp->pole[m]) == 0.0) {
            m += 1;
        } else {
            th[m + 1] = cimag(res[m]);
            m += 2;
        }
    }
}

void gwi_mimo_theta_set(gwi_mimo_pair *pp, const double *th)
{
    size_t m = 0;
    while (m < pp->n) {
        if (cimag(pp->pole[m]) == 0.0) {
            pp->res[m] = th[m];
            m += 1;
        } else {
            pp->res[m] = th[m] + I * th[m + 1];
            pp->res[m + 1] = th[m] - I * th[m + 1];
            m += 2;
        }
    }
}

/* the pair's factor e = u^H E_ij u over the active block */
double gwi_mimo_pair_weight_u(int a, int b, const double complex *u)
{
    if (a == b)
        return creal(conj(u[a]) * u[a]);
    return 2.0 * creal(conj(u[a]) * u[b]);
}

/* ------------------------------------------------------------------------ */
/* passivity repair                                                          */

typedef struct repair_ctx {
    gw_radfit_mimo *f;
    const gw_radfit_params *p;
    int act[6], k;
    size_t npar;                    /* total parameters */
    size_t off[21];                 /* parameter offset of each fitted pair */
    double *R;                      /* per pair n x n upper triangular (ld GW_MAX_RAD_ORDER) */
    double *th0;                    /* parameters of the SISO fits */
    double *GT;                     /* constraints: npar x MIMO_CON_MAX (col-major) */
    double *d;                      /* targets - value at th0 */
    unsigned char eq[MIMO_CON_MAX]; /* 1: equality row */
    size_t ncon;
    size_t nt;                      /* rank-one terms' scalars (0: the residues are free) */
    double *T;                      /* theta = theta0 + T dt: npar x nt (col-major) */
    double *Rt;                     /* metric of dt: nt x nt upper triangular */
} repair_ctx;

void gwi_mimo_pair_dofs(size_t pi, int *i, int *j)
{
    for (int a = 0; a < 6; ++a)
        for (int b = a; b < 6; ++b)
            if (gwi_pair_index(a, b) == pi) {
                *i = a;
                *j = b;
            }
}

/* metric of a pair: R with R^T R = sum over the band points of
   (Re dK)^2 / SST_B + (Im dK / w)^2 / SST_A, i.e. to first order the loss of
   R^2_B + R^2_A (+ a 1e-7 ridge for columns the band does not see) */
static gw_status pair_metric(const gwi_mimo_pair *pp, size_t nall, const double *wall,
                             const unsigned char *keep, int kweight, double *R)
{
    size_t nw = 0;
    for (size_t q = 0; q < nall; ++q)
        nw += keep[q] != 0;
    double *w = malloc(sizeof(double) * (nw + 1));
    if (!w)
        return GW_ENOMEM;
    for (size_t q = 0, t = 0; q < nall; ++q)
        if (keep[q])
            w[t++] = wall[q];
    size_t n = pp->n, rows = 2 * nw + n;
    if (n < 1 || rows < n || !(pp->sst_a > 0.0) || !(pp->sst_b > 0.0)) {
        free(w);
        return GW_ESIZE;
    }
    double *M = malloc(sizeof(double) * rows * n);
    double tau[GW_MAX_RAD_ORDER];
    if (!M) {
        free(w);
        return GW_ENOMEM;
    }
    double complex phi[GW_MAX_RAD_ORDER];
    double cn[GW_MAX_RAD_ORDER] = {0};
    double sa = 1.0 / sqrt(pp->sst_a), sb = 1.0 / sqrt(pp->sst_b);
    for (size_t i = 0; i < nw; ++i) {
        gwi_mimo_basis_k(pp, w[i], phi);
        for (size_t c = 0; c < n; ++c) {
            double vr = sb * creal(phi[c]), vi = sa * cimag(phi[c]) / w[i];
            if (kweight) {
                vr = creal(phi[c]) / pp->scale;
                vi = cimag(phi[c]) / pp->scale;
            }
            M[i + c * rows] = vr;
            M[nw + i + c * rows] = vi;
            cn[c] += vr * vr + vi * vi;
        }
    }
    for (size_t c = 0; c < n; ++c)
        for (size_t r = 0; r < n; ++r)
            M[2 * nw + r + c * rows] = r == c ? 1e-7 * sqrt(cn[c]) : 0.0;
    lapack_int info = LAPACKE_dgeqrf(LAPACK_COL_MAJOR, (lapack_int)rows, (lapack_int)n, M,
                                     (lapack_int)rows, tau);
    free(w);
    if (info != 0) {
        free(M);
        return GW_ESING;
    }
    for (size_t c = 0; c < n; ++c)
        for (size_t r = 0; r < GW_MAX_RAD_ORDER; ++r)
            R[r + c * GW_MAX_RAD_ORDER] = (r <= c && r < n) ? M[r + c * rows] : 0.0;
    free(M);
    return GW_OK;
}

/* append a constraint u^H H(w; theta) u = target (linear in theta) */
static void add_con_point(repair_ctx *rc, double w, const double complex *u, double target)
{
    if (rc->ncon >= MIMO_CON_MAX)
        return;
    double *g = rc->GT + rc->ncon * rc->npar;
    memset(g, 0, sizeof(double) * rc->npar);
    double val = 0.0;
    for (int a = 0; a < rc->k; ++a)
        for (int b = a; b < rc->k; ++b) {
            size_t pi = gwi_pair_index(rc->act[a], rc->act[b]);
            gwi_mimo_pair *pp = &rc->f->pair[pi];
            if (pp->state != GWI_PAIR_FITTED)
                continue;
            double e = gwi_mimo_pair_weight_u(a, b, u);
            double *row = g + rc->off[pi];
            if (w == 0.0 || isinf(w)) {
                double complex hv[GW_MAX_RAD_ORDER];
                for (size_t m = 0; m < pp->n; ++m)
                    hv[m] = w == 0.0 ? 1.0 / (pp->pole[m] * pp->pole[m] * pp->pole[m])
                                     : -pp->pole[m];
                basis_lin(pp, hv, row);
            } else {
                double complex phi[GW_MAX_RAD_ORDER];
                gwi_mimo_basis_k(pp, w, phi);
                for (size_t c = 0; c < pp->n; ++c)
                    row[c] = creal(phi[c]);
            }
            for (size_t c = 0; c < pp->n; ++c) {
                row[c] *= e;
                val += row[c] * rc->th0[rc->off[pi] + c];
            }
        }
    rc->d[rc->ncon] = target - val;
    rc->eq[rc->ncon] = 0;
    rc->ncon++;
}

/* structural rows of pair pi, target 0: kind 0: K(0) = 0, sum Re(r/p) = 0;
   kind 1: no w^2 term of Re K at w -> 0, sum Re(r/p^3) = 0; kind 2: no
   1/w^2 term at w -> infinity, sum Re(r p) = 0 */
static void add_con_zero(repair_ctx *rc, size_t pi, int kind)
{
    if (rc->ncon >= MIMO_CON_MAX)
        return;
    gwi_mimo_pair *pp = &rc->f->pair[pi];
    double *g = rc->GT + rc->ncon * rc->npar;
    memset(g, 0, sizeof(double) * rc->npar);
    double *row = g + rc->off[pi];
    double complex hv[GW_MAX_RAD_ORDER];
    for (size_t m = 0; m < pp->n; ++m)
        hv[m] = kind == 0 ? 1.0 / pp->pole[m]
                          : kind == 1 ? 1.0 / (pp->pole[m] * pp->pole[m] * pp->pole[m]) : pp->pole[m];
    basis_lin(pp, hv, row);
    double val = 0.0;
    for (size_t c = 0; c < pp->n; ++c)
        val += row[c] * rc->th0[rc->off[pi] + c];
    rc->d[rc->ncon] = -val;
    rc->eq[rc->ncon] = 1;
    rc->ncon++;
}

/* Non-negative least squares min ||E x - f||, x >= 0 (Lawson & Hanson 1974,
   algorithm NNLS), E m x n col-major; each subproblem by LAPACK dgelsy. */
static gw_status nnls(size_t m, size_t n, const double *E, const double *fv, double *x)
{
    double *w = malloc(sizeof(double) * (n + m + m * n + m + n));
    unsigned char *inP = calloc(n, 1);
    lapack_int *jp = malloc(sizeof(lapack_int) * n);
    if (!w || !inP || !jp) {
        free(w);
        free(inP);
        free(jp);
        return GW_ENOMEM;
    }
    double *res = w + n, *M = res + m, *rhs = M + m * n, *z = rhs + m;
    size_t *idx = (size_t *)malloc(sizeof(size_t) * n);
    if (!idx) {
        free(w);
        free(inP);
        free(jp);
        return GW_ENOMEM;
    }
    memset(x, 0, sizeof(double) * n);
    gw_status st = GW_OK;
    double fn = 0.0;
    for (size_t i = 0; i < m; ++i)
        fn = fmax(fn, fabs(fv[i]));
    for (size_t outer = 0; outer < 3 * n + 10 && st == GW_OK; ++outer) {
        for (size_t i = 0; i < m; ++i) {
            double v = fv[i];
            for (size_t j = 0; j < n; ++j)
                v -= E[i + j * m] * x[j];
            res[i] = v;
        }
        size_t t = n;
        double wmax = 0.0, wscale = 0.0;
        for (size_t j = 0; j < n; ++j) {
            double v = 0.0;
            for (size_t i = 0; i < m; ++i)
                v += E[i + j * m] * res[i];
            w[j] = v;
            wscale = fmax(wscale, fabs(v));
            if (!inP[j] && v > wmax) {
                wmax = v;
                t = j;
            }
        }
        if (t == n || wmax <= 1e-12 * fmax(wscale, fn))
            break;
        inP[t] = 1;
        for (size_t inner = 0; inner < 3 * n + 10; ++inner) {
            size_t k = 0;
            for (size_t j = 0; j < n; ++j)
                if (inP[j])
                    idx[k++] = j;
            if (k == 0 || m < 1) {
                st = GW_ESIZE;
                break;
            }
            for (size_t c = 0; c < k; ++c)
                memcpy(M + c * m, E + idx[c] * m, sizeof(double) * m);
            size_t ldb = m > k ? m : k;
            double *bb = rhs; /* m >= k is guaranteed below; else use z as storage */
            if (ldb > m)
                bb = z;
            memset(bb, 0, sizeof(double) * ldb);
            memcpy(bb, fv, sizeof(double) * m);
            memset(jp, 0, sizeof(lapack_int) * k);
            lapack_int rank = 0;
            lapack_int info = LAPACKE_dgelsy(LAPACK_COL_MAJOR, (lapack_int)m, (lapack_int)k, 1, M,
                                             (lapack_int)m, bb, (lapack_int)ldb, jp, 1e-13, &rank);
            if (info != 0) {
                st = GW_ESING;
                break;
            }
            int allpos = 1;
            for (size_t c = 0; c < k; ++c)
                if (!(bb[c] > 0.0))
                    allpos = 0;
            if (allpos) {
                for (size_t c = 0; c < k; ++c)
                    x[idx[c]] = bb[c];
                break;
            }
            double alpha = 1.0;
            for (size_t c = 0; c < k; ++c)
                if (!(bb[c] > 0.0)) {
                    double xj = x[idx[c]];
                    double al = xj / (xj - bb[c]);
                    if (al < alpha)
                        alpha = al;
                }
            for (size_t c = 0; c < k; ++c) {
                size_t j = idx[c];
                x[j] += alpha * (bb[c] - x[j]);
                if (x[j] <= 1e-15 * fmax(1.0, fabs(bb[c]))) {
                    x[j] = 0.0;
                    inP[j] = 0;
                }
            }
        }
    }
    free(w);
    free(inP);
    free(jp);
    free(idx);
    return st;
}

/* Least-distance programming min ||y|| subject to G y >= h (Lawson & Hanson,
   algorithm LDP, through NNLS); G mc x N col-major. GW_ENOCONV: infeasible. */
static gw_status ldp(size_t mc, size_t N, const double *G, const double *h, double *y)
{
    size_t m = N + 1;
    double *E = malloc(sizeof(double) * m * mc), *fv = calloc(m, sizeof(double));
    double *u = malloc(sizeof(double) * mc);
    if (!E || !fv || !u) {
        free(E);
        free(fv);
        free(u);
        return GW_ENOMEM;
    }
    for (size_t c = 0; c < mc; ++c) {
        for (size_t r = 0; r < N; ++r)
            E[r + c * m] = G[c + r * mc];
        E[N + c * m] = h[c];
    }
    fv[N] = 1.0;
    gw_status st = nnls(m, mc, E, fv, u);
    if (st == GW_OK) {
        double rN = -1.0;
        for (size_t c = 0; c < mc; ++c)
            rN += h[c] * u[c];
        if (!(rN < -1e-12))
            st = GW_ENOCONV;
        for (size_t r = 0; r < N && st == GW_OK; ++r) {
            double v = 0.0;
            for (size_t c = 0; c < mc; ++c)
                v += G[c + r * mc] * u[c];
            y[r] = -v / rN;
        }
    }
    free(E);
    free(fv);
    free(u);
    return st;
}

/* min sum ||R_p dth_p||^2 subject to G dth >= d (rows flagged eq: = d), as
   least-distance programming in y = R dth; theta = th0 + dth into f */
static gw_status repair_solve(repair_ctx *rc)
{
    size_t N = rc->npar, nc = rc->ncon;
    if (N < 1 || nc < 1)
        return GW_ESIZE;
    size_t mi = 0;
    for (size_t r = 0; r < nc; ++r)
        mi += rc->eq[r] ? 2 : 1;
    double *Gi = malloc(sizeof(double) * mi * N);       /* inequality rows: mi x N, col-major */
    double *hi = malloc(sizeof(double) * mi);
    double *GTc = malloc(sizeof(double) * N * nc);
    double *y = calloc(N, sizeof(double));
    if (!Gi || !hi || !GTc || !y) {
        free(Gi);
        free(hi);
        free(GTc);
        free(y);
        return GW_ENOMEM;
    }
    gw_status st = GW_OK;
    if (rc->nt) {
        /* structured: the constraints on dt are G T; Rt^T X = (G T)^T */
        N = rc->nt;
        for (size_t r = 0; r < nc; ++r)
            for (size_t c = 0; c < N; ++c) {
                double v = 0.0;
                for (size_t q = 0; q < rc->npar; ++q)
                    v += rc->T[q + c * rc->npar] * rc->GT[q + r * rc->npar];
                GTc[c + r * N] = v;
            }
        lapack_int info = LAPACKE_dtrtrs(LAPACK_COL_MAJOR, 'U', 'T', 'N', (lapack_int)N, (lapack_int)nc,
                                         rc->Rt, (lapack_int)N, GTc, (lapack_int)N);
        if (info != 0)
            st = GW_ESING;
    } else
        memcpy(GTc, rc->GT, sizeof(double) * N * nc);
    for (size_t pi = 0; pi < 21 && st == GW_OK && !rc->nt; ++pi) {
        gwi_mimo_pair *pp = &rc->f->pair[pi];
        if (pp->state != GWI_PAIR_FITTED)
            continue;
        /* R_p^T X = G_block^T (the block rows of GTc) */
        lapack_int info = LAPACKE_dtrtrs(LAPACK_COL_MAJOR, 'U', 'T', 'N', (lapack_int)pp->n,
                                         (lapack_int)nc, rc->R + pi * GW_MAX_RAD_ORDER * GW_MAX_RAD_ORDER,
                                         GW_MAX_RAD_ORDER, GTc + rc->off[pi], (lapack_int)N);
        if (info != 0)
            st = GW_ESING;
    }
    if (st == GW_OK) {
        size_t q = 0;
        for (size_t r = 0; r < nc; ++r) {
            double nr = 0.0;
            for (size_t c = 0; c < N; ++c)
                nr += GTc[c + r * N] * GTc[c + r * N];
            nr = sqrt(nr);
            if (!(nr > 0.0))
                nr = 1.0;
            for (int sgn = 0; sgn < (rc->eq[r] ? 2 : 1); ++sgn) {
                double sg = sgn ? -1.0 : 1.0;
                for (size_t c = 0; c < N; ++c)
                    Gi[q + c * mi] = sg * GTc[c + r * N] / nr;
                hi[q] = sg * rc->d[r] / nr;
                q++;
            }
        }
        st = ldp(mi, N, Gi, hi, y);
    }
    if (st == GW_OK && rc->nt) {
        lapack_int info = LAPACKE_dtrtrs(LAPACK_COL_MAJOR, 'U', 'N', 'N', (lapack_int)N, 1, rc->Rt,
                                         (lapack_int)N, y, (lapack_int)N);
        if (info != 0)
            st = GW_ESING;
        for (size_t pi = 0; pi < 21 && st == GW_OK; ++pi) {
            gwi_mimo_pair *pp = &rc->f->pair[pi];
            if (pp->state != GWI_PAIR_FITTED)
                continue;
            double th[GW_MAX_RAD_ORDER];
            for (size_t c = 0; c < pp->n; ++c) {
                double v = rc->th0[rc->off[pi] + c];
                for (size_t t = 0; t < N; ++t)
                    v += rc->T[rc->off[pi] + c + t * rc->npar] * y[t];
                th[c] = v;
            }
            gwi_mimo_theta_set(pp, th);
        }
    }
    for (size_t pi = 0; pi < 21 && st == GW_OK && !rc->nt; ++pi) {
        gwi_mimo_pair *pp = &rc->f->pair[pi];
        if (pp->state != GWI_PAIR_FITTED)
            continue;
        lapack_int info = LAPACKE_dtrtrs(LAPACK_COL_MAJOR, 'U', 'N', 'N', (lapack_int)pp->n, 1,
                                         rc->R + pi * GW_MAX_RAD_ORDER * GW_MAX_RAD_ORDER,
                                         GW_MAX_RAD_ORDER, y + rc->off[pi], (lapack_int)pp->n);
        if (info != 0) {
            st = GW_ESING;
            break;
        }
        double th[GW_MAX_RAD_ORDER];
        for (size_t c = 0; c < pp->n; ++c)
            th[c] = rc->th0[rc->off[pi] + c] + y[rc->off[pi] + c];
        gwi_mimo_theta_set(pp, th);
    }
    free(Gi);
    free(hi);
    free(GTc);
    free(y);
    return st;
}

static void save_res(const gw_radfit_mimo *f, double complex (*r)[GW_MAX_RAD_ORDER])
{
    for (size_t pi = 0; pi < 21; ++pi)
        memcpy(r[pi], f->pair[pi].res, sizeof(f->pair[pi].res));
}

static void load_res(gw_radfit_mimo *f, double complex (*r)[GW_MAX_RAD_ORDER], double alpha)
{
    for (size_t pi = 0; pi < 21; ++pi) {
        int i = 0, j = 0;
        gwi_mimo_pair_dofs(pi, &i, &j);
        double s = i == j ? 1.0 : alpha;
        for (size_t m = 0; m < GW_MAX_RAD_ORDER; ++m)
            f->pair[pi].res[m] = s * r[pi][m];
    }
}

/* Stage 1: smallest weighted change of the residues (poles fixed) under
   u^H H u = target at the violating minima, rounds with a growing constraint
   set; the best iterate (largest scaled margin) is kept. Stage 2, only when
   stage 1 has not reached passivity: every coupling term is multiplied by
   the largest alpha in [0, 1] (bisection) for which the model is passive
   (D + alpha O is PSD on an interval of alpha containing 0 when the
   diagonal part D is: lambda_min is concave in alpha). c: scaled check of
   the current model on entry, of the result on return. */
gw_status gwi_mimo_repair(gw_radfit_mimo *f, const gw_radfit_params *p, size_t nall,
                             const double *wall, const unsigned char *keep, gwi_mimo_chk *c)
{
    repair_ctx rc;
    memset(&rc, 0, sizeof(rc));
    rc.f = f;
    rc.p = p;
    rc.k = gwi_mimo_active(f->fitmask, rc.act);
    for (size_t pi = 0; pi < 21; ++pi)
        if (f->pair[pi].state == GWI_PAIR_FITTED) {
            rc.off[pi] = rc.npar;
            rc.npar += f->pair[pi].n;
        }
    if (rc.npar == 0)
        return GW_ENOCONV;
    rc.R = calloc(21 * GW_MAX_RAD_ORDER * GW_MAX_RAD_ORDER, sizeof(double));
    rc.th0 = malloc(sizeof(double) * rc.npar);
    rc.GT = calloc(rc.npar * MIMO_CON_MAX, sizeof(double));
    rc.d = malloc(sizeof(double) * MIMO_CON_MAX);
    double complex(*best)[GW_MAX_RAD_ORDER] = malloc(sizeof(double complex) * 21 * GW_MAX_RAD_ORDER);
    gw_status st = GW_OK;
    if (!rc.R || !rc.th0 || !rc.GT || !rc.d || !best)
        st = GW_ENOMEM;
    for (size_t pi = 0; pi < 21 && st == GW_OK; ++pi) {
        gwi_mimo_pair *pp = &f->pair[pi];
        if (pp->state != GWI_PAIR_FITTED)
            continue;
        theta_get(pp, pp->res, rc.th0 + rc.off[pi]);
        st = pair_metric(pp, nall, wall, keep + pi * nall, f->method == GW_RADFIT_VECFIT,
                         rc.R + pi * GW_MAX_RAD_ORDER * GW_MAX_RAD_ORDER);
    }
    /* the rank-one structure (mimo_rank.c): dt of the terms' scalars, metric
       from the QR of [R_pair T; ridge] */
    if (st == GW_OK && f->nterm) {
        size_t offs[21];
        for (size_t pi = 0; pi < 21; ++pi)
            offs[pi] = f->pair[pi].state == GWI_PAIR_FITTED ? rc.off[pi] : SIZE_MAX;
        rc.T = malloc(sizeof(double) * rc.npar * (rc.npar + 2 * GWI_MIMO_TERMS));
        if (!rc.T)
            st = GW_ENOMEM;
        else
            rc.nt = gwi_mimo_term_map(f, offs, rc.npar, rc.T);
        if (rc.nt > rc.npar)
            rc.nt = 0; /* more scalars than residue parameters: free residues */
        if (rc.nt) {
            size_t N = rc.nt, rows = rc.npar + N;
            double *Mq = calloc(rows * N, sizeof(double));
            double *tau = malloc(sizeof(double) * N);
            rc.Rt = calloc(N * N, sizeof(double));
            if (!Mq || !tau || !rc.Rt)
                st = GW_ENOMEM;
            for (size_t cc = 0; cc < N && st == GW_OK; ++cc) {
                double cn = 0.0;
                for (size_t pi = 0; pi < 21; ++pi) {
                    if (offs[pi] == SIZE_MAX)
                        continue;
                    const double *Rp = rc.R + pi * GW_MAX_RAD_ORDER * GW_MAX_RAD_ORDER;
                    size_t np = f->pair[pi].n;
                    for (size_t r = 0; r < np; ++r) {
                        double v = 0.0;
                        for (size_t q = r; q < np; ++q)
                            v += Rp[r + q * GW_MAX_RAD_ORDER] * rc.T[offs[pi] + q + cc * rc.npar];
                        Mq[offs[pi] + r + cc * rows] = v;
                        cn += v * v;
                    }
                }
                Mq[rc.npar + cc + cc * rows] = 1e-7 * sqrt(cn);
            }
            if (st == GW_OK &&
                LAPACKE_dgeqrf(LAPACK_COL_MAJOR, (lapack_int)rows, (lapack_int)N, Mq, (lapack_int)rows, tau) != 0)
                st = GW_ESING;
            for (size_t cc = 0; cc < N && st == GW_OK; ++cc)
                for (size_t r = 0; r <= cc; ++r)
                    rc.Rt[r + cc * N] = Mq[r + cc * rows];
            free(Mq);
            free(tau);
        }
    }
    /* stage 1: K(0) = 0 per pair (equalities), then in each round the
       current violations join the inequality set; every round solves from
       the SISO residues th0 */
    for (size_t pi = 0; pi < 21 && st == GW_OK; ++pi)
        if (f->pair[pi].state == GWI_PAIR_FITTED)
            add_con_zero(&rc, pi, 0);
    int round = 0;
    while (st == GW_OK && !c->passive && round < MIMO_ROUNDS && rc.ncon < MIMO_CON_MAX) {
        for (size_t v = 0; v < c->nv; ++v)
            add_con_point(&rc, c->v[v].w, c->v[v].u, c->v[v].target);
        st = repair_solve(&rc);
        round++;
        if (st == GW_ENOCONV) {
            gwi_radfit_log(p, GW_OK, "mimo: passivity repair round %d: constraints infeasible", round);
            st = GW_OK;
            break;
        }
        if (st == GW_OK)
            st = gwi_mimo_check(f, 1, MIMO_DELTA, c);
        gwi_radfit_log(p, GW_OK, "mimo: passivity repair round %d: %zu constraints, scaled margin %.3g%s",
             round, rc.ncon, c->margin, c->passive ? " (passive)" : "");
        for (size_t v = 0; v < c->nv; ++v)
            if (c->v[v].lam < 0.0)
                gwi_radfit_log(p, GW_OK, "mimo: violation at w = %.4g rad/s: scaled lambda_min %.3g",
                               c->v[v].w, c->v[v].lam);
    }
    if (st == GW_OK && !c->passive) {
        /* stage 2 from the stage-1 residues when their diagonal part is
           passive, else from the SISO fits */
        save_res(f, best);
        load_res(f, best, 0.0);
        st = gwi_mimo_check(f, 1, -INFINITY, c);
        if (st == GW_OK && !c->passive) {
            for (size_t pi = 0; pi < 21; ++pi)
                memcpy(best[pi], f->pair[pi].res0, sizeof(best[pi]));
            load_res(f, best, 0.0);
            st = gwi_mimo_check(f, 1, -INFINITY, c);
            if (st == GW_OK && !c->passive) {
                gwi_radfit_log(p, GW_ENOCONV, "mimo: the diagonal terms alone are not passive: no repair");
                st = GW_ENOCONV;
            }
        }
        double lo = 0.0, hi = 1.0;
        for (int it = 0; it < 16 && st == GW_OK; ++it) {
            double mid = 0.5 * (lo + hi);
            load_res(f, best, mid);
            st = gwi_mimo_check(f, 1, -INFINITY, c);
            if (st == GW_OK && c->passive)
                lo = mid;
            else
                hi = mid;
        }
        if (st == GW_OK) {
            load_res(f, best, lo);
            st = gwi_mimo_check(f, 1, -INFINITY, c);
            f->coupling_scale = lo;
            gwi_radfit_log(p, GW_ENOCONV,
                 "mimo: WARNING the residue repair did not reach passivity in %d rounds; every "
                 "coupling term scaled by %.6f", round, lo);
        }
    }
    if (st == GW_OK && !c->passive)
        st = GW_ENOCONV;
    free(rc.R);
    free(rc.T);
    free(rc.Rt);
    free(rc.th0);
    free(rc.GT);
    free(rc.d);
    free(best);
    return st;
}
