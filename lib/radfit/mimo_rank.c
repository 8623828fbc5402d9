/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Rank reduction and minimal realisation of the shared-pole MIMO model
 * (GW_RADFIT_VECFIT; docs/radfit.md "Minimal realisation"). With one pole
 * set per coupled group, K(s) = sum_k R_k / (s - p_k) (+ conjugates) with
 * complex symmetric residue matrices R_k over the group's DOFs. Gilbert's
 * realisation (Gilbert 1963) needs rank(R_k) states per real pole and
 * 2 rank(R_k) per conjugate pair, against one column per DOF (dim R_k) for
 * the per-column one. The residues of a fit are factored (Takagi: R = sum
 * sig_i u_i u_i^T, from the real symmetric embedding [Re R, Im R; Im R,
 * -Re R] whose positive eigenvalues are the sig_i), terms with a negligible
 * peak contribution on the band are dropped, and the kept terms' scalars
 * (t u u^T, u fixed) are refitted to the data by weighted least squares
 * with K(0) = 0 (heavily weighted rows, LAPACK dgels); the passivity repair then moves only these
 * scalars (gwi_mimo_term_map), so the repaired model keeps the rank.
 * Reciprocity holds by construction (every term is symmetric).
 */
#include "radfit/mimo_impl.h"
#include "common/gw_internal.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

#define RANK_LOSSLESS 1e-9 /* realisation: terms below this x the pole's largest are zero */
#define RANK_EQ_WEIGHT 1e3 /* weight of the refit's equality rows (data rows: K / max|K|) */

int gwi_mimo_takagi(int g, const double complex *R, int real, double *sig, double complex *U)
{
    if (g < 1 || g > 6)
        return -1;
    double M[144], ev[12];
    if (real) {
        for (int a = 0; a < g; ++a)
            for (int b = 0; b < g; ++b)
                M[a + b * g] = 0.5 * (creal(R[a + b * g]) + creal(R[b + a * g]));
        if (LAPACKE_dsyev(LAPACK_COL_MAJOR, 'V', 'U', g, M, g, ev) != 0)
            return -1;
        /* by |lambda| descending */
        int idx[6];
        for (int i = 0; i < g; ++i)
            idx[i] = i;
        for (int i = 0; i < g; ++i)
            for (int j = i + 1; j < g; ++j)
                if (fabs(ev[idx[j]]) > fabs(ev[idx[i]])) {
                    int t = idx[i];
                    idx[i] = idx[j];
                    idx[j] = t;
                }
        for (int i = 0; i < g; ++i) {
            sig[i] = ev[idx[i]];
            for (int a = 0; a < g; ++a)
                U[a + i * g] = M[a + idx[i] * g];
        }
        return 0;
    }
    int n2 = 2 * g;
    for (int a = 0; a < g; ++a)
        for (int b = 0; b < g; ++b) {
            double complex r = 0.5 * (R[a + b * g] + R[b + a * g]);
            M[a + b * n2] = creal(r);
            M[a + (b + g) * n2] = cimag(r);
            M[(a + g) + b * n2] = cimag(r);
            M[(a + g) + (b + g) * n2] = -creal(r);
        }
    if (LAPACKE_dsyev(LAPACK_COL_MAJOR, 'V', 'U', n2, M, n2, ev) != 0)
        return -1;
    for (int i = 0; i < g; ++i) {
        int c = n2 - 1 - i; /* ascending: the g largest, descending */
        sig[i] = fmax(ev[c], 0.0);
        for (int a = 0; a < g; ++a)
            U[a + i * g] = M[a + c * n2] + I * M[(a + g) + c * n2];
    }
    return 0;
}

/* largest of |1/(jw - p)| (+ |1/(jw - conj p)| for a pair) over [wlo, whi] */
static double peak_gain(double complex p, int real, double wlo, double whi)
{
    double ws[3] = {wlo, whi, fmin(fmax(fabs(cimag(p)), wlo), whi)}, h = 0.0;
    for (int k = 0; k < 3; ++k) {
        double v = 1.0 / cabs(I * ws[k] - p);
        if (!real)
            v += 1.0 / cabs(I * ws[k] - conj(p));
        h = fmax(h, v);
    }
    return h;
}

static int group_dofs(const gw_radfit_mimo *f, const size_t *pis, size_t ne, int *gd, unsigned *mask)
{
    int ng = 0;
    *mask = 0;
    for (size_t e = 0; e < ne; ++e) {
        int i = 0, j = 0;
        gwi_mimo_pair_dofs(pis[e], &i, &j);
        if (i == j)
            *mask |= 1u << i;
    }
    for (int i = 0; i < 6; ++i)
        if (*mask & (1u << i))
            gd[ng++] = i;
    (void)f;
    return ng;
}

/* basis of term tm in K_ab(jw): col 0 (Re t), col 1 (Im t; pairs only) */
static void term_basis(const gwi_mimo_term *tm, double complex p, int a, int b, double w,
                       double complex *c0, double complex *c1)
{
    double complex e = tm->u[a] * tm->u[b];
    double complex g0 = 1.0 / (I * w - p);
    if (tm->real) {
        *c0 = creal(e) * g0;
        *c1 = 0.0;
        return;
    }
    double complex g1 = 1.0 / (I * w - conj(p));
    *c0 = e * g0 + conj(e) * g1;
    *c1 = I * e * g0 - I * conj(e) * g1;
}

/* pole m of a group's fit (DOFs gd, ng of them; the residues res0[m] of
   pair[], laid out as f->pair, scaled by f->ds): the Takagi factors of its
   residue matrix (sig, U: gwi_mimo_takagi) and each term's peak
   contribution on the band, |sig_i| max_a |U_ai|^2 max_w |1/(jw - p)| (+ the
   conjugate's), into contrib (ng entries); -1 when the factorisation fails.
   The one measure of rank_truncate's tol and gwi_mimo_rank_contrib. */
static int pole_contrib(const gw_radfit_mimo *f, const gwi_mimo_pair *pair, const int *gd, int ng,
                      size_t m, double complex pole, int real, double *sig, double complex *U,
                      double *contrib)
{
    double complex R[36];
    for (int x = 0; x < ng; ++x)
        for (int y = 0; y < ng; ++y)
            R[x + y * ng] = pair[gwi_pair_index(gd[x], gd[y])].res0[m] * f->ds[gd[x]] * f->ds[gd[y]];
    if (gwi_mimo_takagi(ng, R, real, sig, U) != 0)
        return -1;
    double h = peak_gain(pole, real, f->wlo, f->whi);
    for (int i = 0; i < ng; ++i) {
        double umax = 0.0;
        for (int a = 0; a < ng; ++a)
            umax = fmax(umax, cabs(U[a + i * ng]));
        contrib[i] = fabs(sig[i]) * umax * umax * h;
    }
    return 0;
}

size_t gwi_mimo_rank_contrib(const gw_radfit_mimo *f, const gwi_mimo_pair *pair, const size_t *pis,
                             size_t ne, double *c, size_t cap)
{
    int gd[6];
    unsigned gmask = 0;
    int ng = group_dofs(f, pis, ne, gd, &gmask);
    if (ng < 2 || ne != (size_t)(ng * (ng + 1) / 2))
        return 0;
    const gwi_mimo_pair *p0 = &pair[gwi_pair_index(gd[0], gd[0])];
    size_t nc = 0;
    for (size_t m = 0; m < p0->n;) {
        int real = cimag(p0->pole[m]) == 0.0;
        double complex U[36];
        double sig[6], contrib[6];
        if (pole_contrib(f, pair, gd, ng, m, p0->pole[m], real, sig, U, contrib) != 0)
            return 0;
        for (int i = 1; i < ng && nc < cap; ++i)
            if (sig[i] != 0.0)
                c[nc++] = contrib[i];
        m += real ? 1 : 2;
    }
    return nc;
}

/* the Takagi terms of group grp (DOFs gd, mask gmask) kept at tolerance tol,
   appended to f->term: per pole every term but the largest whose peak
   contribution is below tol is dropped (*dropped set); a pole that keeps its
   full rank becomes one "full" term (its residues stay free) */
static gw_status rank_truncate(gw_radfit_mimo *f, const gw_radfit_params *p, const int *gd, int ng,
                               unsigned gmask, size_t grp, double tol, const double complex *pole,
                               size_t np, int *dropped)
{
    for (size_t m = 0; m < np;) {
        int real = cimag(pole[m]) == 0.0;
        double complex U[36];
        double sig[6], contrib[6];
        if (pole_contrib(f, f->pair, gd, ng, m, pole[m], real, sig, U, contrib) != 0)
            return GW_ESING;
        char buf[160];
        int len = 0, nz = 0;
        size_t pole_first = f->nterm;
        for (int i = 0; i < ng; ++i) {
            if (len < (int)sizeof(buf) - 16)
                len += snprintf(buf + len, sizeof(buf) - (size_t)len, " %.3g", contrib[i]);
            if (sig[i] == 0.0)
                continue;
            nz++;
            if ((i > 0 && !(contrib[i] >= tol)) || f->nterm >= GWI_MIMO_TERMS) {
                *dropped = 1;
                continue;
            }
            gwi_mimo_term *tm = &f->term[f->nterm++];
            memset(tm, 0, sizeof(*tm));
            tm->group = grp;
            tm->m = m;
            tm->real = real;
            tm->dofs = gmask;
            for (int a = 0; a < ng; ++a)
                tm->u[gd[a]] = U[a + i * ng] / f->ds[gd[a]];
        }
        if (ng > 1 && f->nterm - pole_first == (size_t)nz) {
            /* full rank kept: the pole's residues stay free */
            f->nterm = pole_first + 1;
            f->term[pole_first].full = 1;
        }
        gwi_radfit_log(p, GW_OK, "mimo rank: group %zu pole %.4g%+.4gj: term contributions%s",
                       grp, creal(pole[m]), cimag(pole[m]), buf);
        m += real ? 1 : 2;
    }
    return GW_OK;
}

/* the refit's least-squares system over the kept terms f->term[first ..
   first + nt): data rows M0 x = rhs0 (rows: Re, Im per used point and pair,
   in K / scale), equality rows Bq x = dq (neq: per pair K(0) and the kept
   asymptotes, each row normalised by its largest entry); col[k]: first
   column of term k, ncol columns in all */
typedef struct rank_sys {
    size_t first, nt, ncol, rows, neq, nkind;
    int kinds[3];
    const size_t *col;
    const double complex *pole;
    double *M0, *rhs0, *Bq, *dq;
    const int *gd; /* the group's DOFs (ng) */
    int ng;
} rank_sys;

/* the data rows of pair e (index pi, DOFs a, b) from row r on; returns the next row */
static size_t rank_data_rows(const gw_radfit_mimo *f, const rank_sys *s, size_t n,
                             const double *omega, const double *sym, const unsigned char *keepbuf,
                             size_t pi, size_t e, size_t ne, size_t r)
{
    int a = 0, b = 0;
    gwi_mimo_pair_dofs(pi, &a, &b);
    const gwi_mimo_pair *pp = &f->pair[pi];
    const double *As = sym + pi * 2 * n, *Bs = As + n;
    double ainf = f->a_inf[a * 6 + b];
    size_t rows = s->rows;
    for (size_t q = 0; q < n; ++q) {
        if (!keepbuf[pi * n + q])
            continue;
        double w = omega[q];
        double complex kd = (Bs[q] + I * w * (As[q] - ainf)) / pp->scale;
        for (size_t k = 0; k < s->nt; ++k) {
            const gwi_mimo_term *tm = &f->term[s->first + k];
            double complex c0, c1;
            size_t c = s->col[k];
            if (tm->full) {
                /* the free residue of this pair; the other pairs' columns 0 */
                size_t nc = tm->real ? 1 : 2;
                for (size_t e2 = 0; e2 < ne * nc; ++e2) {
                    s->M0[r + (c + e2) * rows] = 0.0;
                    s->M0[r + 1 + (c + e2) * rows] = 0.0;
                }
                c += e * nc;
                double complex g0 = 1.0 / (I * w - s->pole[tm->m]);
                if (tm->real) {
                    c0 = g0;
                    c1 = 0.0;
                } else {
                    double complex g1 = 1.0 / (I * w - conj(s->pole[tm->m]));
                    c0 = g0 + g1;
                    c1 = I * g0 - I * g1;
                }
            } else
                term_basis(tm, s->pole[tm->m], a, b, w, &c0, &c1);
            s->M0[r + c * rows] = creal(c0) / pp->scale;
            s->M0[r + 1 + c * rows] = cimag(c0) / pp->scale;
            if (!tm->real) {
                s->M0[r + (c + 1) * rows] = creal(c1) / pp->scale;
                s->M0[r + 1 + (c + 1) * rows] = cimag(c1) / pp->scale;
            }
        }
        s->rhs0[r] = creal(kd);
        s->rhs0[r + 1] = cimag(kd);
        r += 2;
    }
    return r;
}

/* the equality rows of pair e (index pi): K(0) (= 0), and the leading
   coefficients of Re K at w -> infinity (sum Re(r p)) and at w -> 0
   (sum Re(r / p^3)) where the fit matched them, each the fit's value */
static void rank_eq_rows(const gw_radfit_mimo *f, const rank_sys *s, size_t pi, size_t e)
{
    int a = 0, b = 0;
    gwi_mimo_pair_dofs(pi, &a, &b);
    const gwi_mimo_pair *pp = &f->pair[pi];
    size_t neq = s->neq, ncol = s->ncol;
    for (size_t kk = 0; kk < s->nkind; ++kk) {
        int kind = s->kinds[kk];
        size_t row = e * s->nkind + kk;
        double tgt = 0.0, mx = 0.0;
        for (size_t m = 0; m < pp->n; ++m) {
            double complex pm = pp->pole[m];
            double complex h = kind == 0 ? 1.0 / pm : kind == 1 ? pm : 1.0 / (pm * pm * pm);
            tgt += creal(pp->res0[m] * h);
        }
        for (size_t c = 0; c < ncol; ++c)
            s->Bq[row + c * neq] = 0.0;
        for (size_t k = 0; k < s->nt; ++k) {
            const gwi_mimo_term *tm = &f->term[s->first + k];
            double complex pm = s->pole[tm->m];
            double complex h = kind == 0 ? 1.0 / pm : kind == 1 ? pm : 1.0 / (pm * pm * pm);
            double complex eh = tm->full ? h : tm->u[a] * tm->u[b] * h;
            size_t c = s->col[k] + (tm->full ? e * (tm->real ? 1 : 2) : 0);
            if (tm->real) {
                s->Bq[row + c * neq] = creal(eh);
            } else {
                s->Bq[row + c * neq] = 2.0 * creal(eh);
                s->Bq[row + (c + 1) * neq] = -2.0 * cimag(eh);
            }
        }
        for (size_t c = 0; c < ncol; ++c)
            mx = fmax(mx, fabs(s->Bq[row + c * neq]));
        if (!(mx > 0.0))
            mx = 1.0;
        for (size_t c = 0; c < ncol; ++c)
            s->Bq[row + c * neq] /= mx;
        s->dq[row] = tgt / mx;
    }
}

/* one weighted least-squares solve of the refit (row weights sw = sqrt(wt)
   per point; the equalities as heavily weighted rows, robust where they
   are dependent, e.g. as many as the scalars; the data rows give full
   column rank), QR by dgels; x: the scalars */
static gw_status rank_solve_once(const rank_sys *s, const double *wt, double *M, double *rhs,
                                 double *MM, double *bb, double *x)
{
    size_t rows = s->rows, ncol = s->ncol, neq = s->neq;
    for (size_t i = 0; i < rows; ++i) {
        double sw = sqrt(wt[i / 2]);
        rhs[i] = s->rhs0[i] * sw;
        for (size_t c = 0; c < ncol; ++c)
            M[i + c * rows] = s->M0[i + c * rows] * sw;
    }
    size_t ra = rows + neq;
    for (size_t c = 0; c < ncol; ++c) {
        memcpy(MM + c * ra, M + c * rows, sizeof(double) * rows);
        for (size_t q = 0; q < neq; ++q)
            MM[rows + q + c * ra] = RANK_EQ_WEIGHT * s->Bq[q + c * neq];
    }
    memcpy(bb, rhs, sizeof(double) * rows);
    for (size_t q = 0; q < neq; ++q)
        bb[rows + q] = RANK_EQ_WEIGHT * s->dq[q];
    lapack_int info = LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', (lapack_int)ra, (lapack_int)ncol, 1, MM,
                                    (lapack_int)ra, bb, (lapack_int)ra);
    if (info == 0)
        memcpy(x, bb, sizeof(double) * ncol);
    return info == 0 ? GW_OK : GW_ESING;
}

/* the refit with `lawson` Lawson reweightings (0: plain least squares):
   xb gets the scalars of the smallest largest error (*best) */
static gw_status rank_solve(const rank_sys *s, int lawson, double *wt, double *M, double *rhs,
                            double *x, double *xb, double *best)
{
    size_t rows = s->rows, ncol = s->ncol, ra = rows + s->neq;
    for (size_t i = 0; i < rows / 2; ++i)
        wt[i] = 1.0;
    *best = INFINITY;
    /* the least-squares matrix with the equality rows, for every step */
    double *MM = malloc(sizeof(double) * ra * ncol), *bb = malloc(sizeof(double) * ra);
    gw_status st = MM && bb ? GW_OK : GW_ENOMEM;
    for (int it = 0; it <= lawson && st == GW_OK; ++it) {
        st = rank_solve_once(s, wt, M, rhs, MM, bb, x);
        if (st != GW_OK)
            break;
        /* errors per point, Lawson update */
        double emax = 0.0, wsum = 0.0;
        for (size_t i = 0; i < rows / 2; ++i) {
            double re = -s->rhs0[2 * i], im = -s->rhs0[2 * i + 1];
            for (size_t c = 0; c < ncol; ++c) {
                re += s->M0[2 * i + c * rows] * x[c];
                im += s->M0[2 * i + 1 + c * rows] * x[c];
            }
            double er = hypot(re, im);
            emax = fmax(emax, er);
            wt[i] *= er;
            wsum += wt[i];
        }
        if (emax < *best) {
            *best = emax;
            memcpy(xb, x, sizeof(double) * ncol);
        }
        for (size_t i = 0; i < rows / 2 && wsum > 0.0; ++i)
            wt[i] = fmax(wt[i] / wsum * (double)(rows / 2), 1e-8);
    }
    free(MM);
    free(bb);
    return st;
}

/* ------------------------------------------------------------------------ */
/* Gauss-Newton refinement of the kept rank-one terms (vf_rank_gn steps):
   the refit above holds each term's Takagi vector u fixed (from the
   unreduced fit) and fits its scalar t; here the vectors move too. Each
   rank-one term is v v^T (v = sqrt(t) u; a real pole: s v v^T, s = +-1),
   a full term keeps its free residues; the model is linear in those and
   quadratic in v, and is linearised about the current point (Levenberg's
   damping: columns equilibrated, a small ridge), with the refit's rows and
   weights: the data in K / max|K_ij| (Lawson-reweighted towards the minimax
   as the refit when asked for), the equalities as rows of weight 10^3. */
typedef struct rank_gn {
    size_t ncol;                  /* parameters */
    size_t gcol[GWI_MIMO_TERMS];  /* first parameter of each term */
    size_t pcol[GWI_MIMO_TERMS];  /* its pole: Re p (and Im p of a pair) */
    double sg[GWI_MIMO_TERMS];    /* real rank-one terms: sign s */
    int gd[6], ng;                /* the group's DOFs */
} rank_gn;

/* v_x of rank-one term k (group DOF index x) at parameters th */
static double complex gn_v(const rank_gn *g, const gwi_mimo_term *tm, size_t k, const double *th, int x)
{
    return tm->real ? th[g->gcol[k] + (size_t)x] : th[g->gcol[k] + 2 * (size_t)x] + I * th[g->gcol[k] + 2 * (size_t)x + 1];
}

/* the pole of term k at th */
static double complex gn_pole(const rank_gn *g, const gwi_mimo_term *tm, size_t k, const double *th)
{
    return tm->real ? th[g->pcol[k]] : th[g->pcol[k]] + I * th[g->pcol[k] + 1];
}

/* index of DOF d in the group */
static int gn_index(const rank_gn *g, int d)
{
    for (int x = 0; x < g->ng; ++x)
        if (g->gd[x] == d)
            return x;
    return 0;
}

/* Jacobian J (ld ldj; NULL: not built) and residual r (model - data) of
   the data rows of pair e, weighted by sqrt(wt) per point, from row r0;
   err: the unweighted |K - K_data| / scale per point; returns the next row */
static size_t gn_data_rows(const gw_radfit_mimo *f, const rank_sys *s, const rank_gn *g,
                           const double *th, size_t n, const double *omega, const double *sym,
                           const unsigned char *keepbuf, size_t pi, size_t e,
                           const double *wt, double *J, size_t ldj, double *r, double *err, size_t r0)
{
    int a = 0, b = 0;
    gwi_mimo_pair_dofs(pi, &a, &b);
    int ia = gn_index(g, a), ib = gn_index(g, b);
    const gwi_mimo_pair *pp = &f->pair[pi];
    const double *As = sym + pi * 2 * n, *Bs = As + n;
    double ainf = f->a_inf[a * 6 + b];
    size_t row = r0;
    for (size_t q = 0; q < n; ++q) {
        if (!keepbuf[pi * n + q])
            continue;
        double w = omega[q], sw = sqrt(wt[row / 2]);
        double complex kd = Bs[q] + I * w * (As[q] - ainf), kv = 0.0;
        if (J)
            for (size_t c = 0; c < g->ncol; ++c)
                J[row + c * ldj] = J[row + 1 + c * ldj] = 0.0;
        for (size_t k = 0; k < s->nt; ++k) {
            const gwi_mimo_term *tm = &f->term[s->first + k];
            double complex p = gn_pole(g, tm, k, th);
            double complex g0 = 1.0 / (I * w - p), g1 = tm->real ? 0.0 : 1.0 / (I * w - conj(p));
            double complex ev; /* the pair's residue of the term */
            if (tm->full) {
                size_t c = g->gcol[k] + e * (tm->real ? 1 : 2);
                double complex c0 = tm->real ? g0 : g0 + g1, c1 = I * g0 - I * g1;
                ev = tm->real ? th[c] : th[c] + I * th[c + 1];
                kv += th[c] * c0 + (tm->real ? 0.0 : th[c + 1] * c1);
                if (J) {
                    J[row + c * ldj] = sw * creal(c0) / pp->scale;
                    J[row + 1 + c * ldj] = sw * cimag(c0) / pp->scale;
                    if (!tm->real) {
                        J[row + (c + 1) * ldj] = sw * creal(c1) / pp->scale;
                        J[row + 1 + (c + 1) * ldj] = sw * cimag(c1) / pp->scale;
                    }
                }
            } else {
                double complex va = gn_v(g, tm, k, th, ia), vb = gn_v(g, tm, k, th, ib);
                double sgn = tm->real ? g->sg[k] : 1.0;
                ev = sgn * va * vb;
                kv += tm->real ? ev * g0 : ev * g0 + conj(ev) * g1;
                for (int x = 0; x < g->ng && J; ++x) {
                    double complex d = sgn * ((x == ia ? vb : 0.0) + (x == ib ? va : 0.0));
                    if (d == 0.0)
                        continue;
                    if (tm->real) {
                        size_t c = g->gcol[k] + (size_t)x;
                        J[row + c * ldj] = sw * creal(d * g0) / pp->scale;
                        J[row + 1 + c * ldj] = sw * cimag(d * g0) / pp->scale;
                    } else {
                        size_t c = g->gcol[k] + 2 * (size_t)x;
                        double complex jx = d * g0 + conj(d) * g1, jy = I * d * g0 - I * conj(d) * g1;
                        J[row + c * ldj] = sw * creal(jx) / pp->scale;
                        J[row + 1 + c * ldj] = sw * cimag(jx) / pp->scale;
                        J[row + (c + 1) * ldj] = sw * creal(jy) / pp->scale;
                        J[row + 1 + (c + 1) * ldj] = sw * cimag(jy) / pp->scale;
                    }
                }
            }
            if (J) {
                /* d/d Re p and d/d Im p: d g0/dp = g0^2 */
                size_t c = g->pcol[k];
                double complex js = tm->real ? ev * g0 * g0 : ev * g0 * g0 + conj(ev) * g1 * g1;
                J[row + c * ldj] = sw * creal(js) / pp->scale;
                J[row + 1 + c * ldj] = sw * cimag(js) / pp->scale;
                if (!tm->real) {
                    double complex jo = I * ev * g0 * g0 - I * conj(ev) * g1 * g1;
                    J[row + (c + 1) * ldj] = sw * creal(jo) / pp->scale;
                    J[row + 1 + (c + 1) * ldj] = sw * cimag(jo) / pp->scale;
                }
            }
        }
        double complex ek = (kv - kd) / pp->scale;
        r[row] = sw * creal(ek);
        r[row + 1] = sw * cimag(ek);
        err[row / 2] = cabs(ek);
        row += 2;
    }
    return row;
}

/* the equality rows of pair e (rank_eq_rows' rows at the parameters th,
   residual value - the fit's value), weighted RANK_EQ_WEIGHT / the row's
   largest entry, at row r0 + e nkind + kk */
static void gn_eq_rows(const gw_radfit_mimo *f, const rank_sys *s, const rank_gn *g,
                       const double *th, size_t pi, size_t e, double *J, size_t ldj, double *r,
                       size_t r0)
{
    int a = 0, b = 0;
    gwi_mimo_pair_dofs(pi, &a, &b);
    int ia = gn_index(g, a), ib = gn_index(g, b);
    const gwi_mimo_pair *pp = &f->pair[pi];
    for (size_t kk = 0; kk < s->nkind; ++kk) {
        int kind = s->kinds[kk];
        size_t row = r0 + e * s->nkind + kk;
        double tgt = 0.0, val = 0.0, mx = 0.0;
        for (size_t m = 0; m < pp->n; ++m) {
            double complex pm = pp->pole[m];
            tgt += creal(pp->res0[m] * (kind == 0 ? 1.0 / pm : kind == 1 ? pm : 1.0 / (pm * pm * pm)));
        }
        for (size_t c = 0; c < g->ncol; ++c)
            J[row + c * ldj] = 0.0;
        for (size_t k = 0; k < s->nt; ++k) {
            const gwi_mimo_term *tm = &f->term[s->first + k];
            double complex pm = gn_pole(g, tm, k, th);
            double complex h = kind == 0 ? 1.0 / pm : kind == 1 ? pm : 1.0 / (pm * pm * pm);
            double complex hp = kind == 0 ? -1.0 / (pm * pm) : kind == 1 ? 1.0 : -3.0 / (pm * pm * pm * pm);
            double complex ev;
            if (tm->full) {
                size_t c = g->gcol[k] + e * (tm->real ? 1 : 2);
                ev = tm->real ? th[c] : th[c] + I * th[c + 1];
                if (tm->real) {
                    J[row + c * ldj] = creal(h);
                    val += th[c] * creal(h);
                } else {
                    J[row + c * ldj] = 2.0 * creal(h);
                    J[row + (c + 1) * ldj] = -2.0 * cimag(h);
                    val += 2.0 * creal((th[c] + I * th[c + 1]) * h);
                }
            } else {
                double complex va = gn_v(g, tm, k, th, ia), vb = gn_v(g, tm, k, th, ib);
                double sgn = tm->real ? g->sg[k] : 1.0;
                ev = sgn * va * vb;
                val += (tm->real ? 1.0 : 2.0) * creal(ev * h);
                for (int x = 0; x < g->ng; ++x) {
                    double complex d = sgn * ((x == ia ? vb : 0.0) + (x == ib ? va : 0.0)) * h;
                    if (tm->real) {
                        J[row + (g->gcol[k] + (size_t)x) * ldj] = creal(d);
                    } else {
                        J[row + (g->gcol[k] + 2 * (size_t)x) * ldj] = 2.0 * creal(d);
                        J[row + (g->gcol[k] + 2 * (size_t)x + 1) * ldj] = -2.0 * cimag(d);
                    }
                }
            }
            {
                size_t c = g->pcol[k];
                J[row + c * ldj] = (tm->real ? 1.0 : 2.0) * creal(ev * hp);
                if (!tm->real)
                    J[row + (c + 1) * ldj] = 2.0 * creal(I * ev * hp);
            }
        }
        for (size_t c = 0; c < g->ncol; ++c)
            mx = fmax(mx, fabs(J[row + c * ldj]));
        if (!(mx > 0.0))
            mx = 1.0;
        for (size_t c = 0; c < g->ncol; ++c)
            J[row + c * ldj] *= RANK_EQ_WEIGHT / mx;
        r[row] = RANK_EQ_WEIGHT * (val - tgt) / mx;
    }
}

/* J, r and err at th for every pair of the group; returns sum r^2 */
static double gn_build(const gw_radfit_mimo *f, const rank_sys *s, const rank_gn *g,
                       const double *th, size_t n, const double *omega, const double *sym,
                       const unsigned char *keepbuf, const size_t *pis, size_t ne,
                       const double *wt, double *J, double *r, double *err)
{
    size_t ldj = s->rows + s->neq, row = 0;
    for (size_t e = 0; e < ne; ++e)
        row = gn_data_rows(f, s, g, th, n, omega, sym, keepbuf, pis[e], e, wt, J, ldj, r, err, row);
    for (size_t e = 0; e < ne; ++e)
        gn_eq_rows(f, s, g, th, pis[e], e, J, ldj, r, s->rows);
    double phi = 0.0;
    for (size_t i = 0; i < ldj; ++i)
        phi += r[i] * r[i];
    return phi;
}

/* the damped Gauss-Newton step d minimising |J d + r|^2 + lam^2 |d|^2 in
   equilibrated columns (Levenberg 1944, Marquardt 1963); A: (ldj + ncol) x ncol work, b: ldj + ncol */
static gw_status gn_step(const rank_gn *g, size_t ldj, const double *J, const double *r, double lam,
                         double *A, double *b, double *d)
{
    size_t nc = g->ncol, ra = ldj + nc;
    double cs[6 * GW_MAX_RAD_ORDER * 3];
    for (size_t c = 0; c < nc; ++c) {
        double s2 = 0.0;
        for (size_t i = 0; i < ldj; ++i)
            s2 += J[i + c * ldj] * J[i + c * ldj];
        cs[c] = s2 > 0.0 ? 1.0 / sqrt(s2) : 1.0;
        for (size_t i = 0; i < ldj; ++i)
            A[i + c * ra] = J[i + c * ldj] * cs[c];
        for (size_t i = 0; i < nc; ++i)
            A[ldj + i + c * ra] = i == c ? lam : 0.0;
    }
    for (size_t i = 0; i < ldj; ++i)
        b[i] = -r[i];
    for (size_t i = 0; i < nc; ++i)
        b[ldj + i] = 0.0;
    lapack_int info = LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', (lapack_int)ra, (lapack_int)nc, 1, A,
                                    (lapack_int)ra, b, (lapack_int)ra);
    if (info != 0)
        return GW_ESING;
    for (size_t c = 0; c < nc; ++c)
        d[c] = b[c] * cs[c];
    return GW_OK;
}

/* the parameters from the refit's scalars xb (or back: to_xb, the terms'
   vectors set to v and their scalars to 1 (a real pole: s)) */
static void gn_convert(gw_radfit_mimo *f, const rank_sys *s, rank_gn *g, double *th, double *xb,
                       const size_t *pis, size_t ne, int to_xb)
{
    for (size_t k = 0; k < s->nt; ++k) {
        gwi_mimo_term *tm = &f->term[s->first + k];
        size_t c = s->col[k], gc = g->gcol[k];
        {
            size_t pc = g->pcol[k];
            if (!to_xb) {
                th[pc] = creal(s->pole[tm->m]);
                if (!tm->real)
                    th[pc + 1] = cimag(s->pole[tm->m]);
            } else
                for (size_t e = 0; e < ne; ++e) {
                    /* the group's pairs share the poles */
                    gwi_mimo_pair *pp = &f->pair[pis[e]];
                    pp->pole[tm->m] = gn_pole(g, tm, k, th);
                    if (!tm->real)
                        pp->pole[tm->m + 1] = conj(pp->pole[tm->m]);
                }
        }
        if (tm->full) {
            size_t m = ne * (tm->real ? 1 : 2);
            for (size_t i = 0; i < m; ++i) {
                if (to_xb)
                    xb[c + i] = th[gc + i];
                else
                    th[gc + i] = xb[c + i];
            }
            continue;
        }
        if (!to_xb) {
            double complex t = tm->real ? xb[c] : xb[c] + I * xb[c + 1];
            g->sg[k] = tm->real && creal(t) < 0.0 ? -1.0 : 1.0;
            double complex sq = tm->real ? sqrt(fabs(creal(t))) : csqrt(t);
            for (int x = 0; x < g->ng; ++x) {
                double complex v = sq * tm->u[g->gd[x]];
                if (tm->real)
                    th[gc + (size_t)x] = creal(v);
                else {
                    th[gc + 2 * (size_t)x] = creal(v);
                    th[gc + 2 * (size_t)x + 1] = cimag(v);
                }
            }
            continue;
        }
        for (int x = 0; x < g->ng; ++x)
            tm->u[g->gd[x]] = gn_v(g, tm, k, th, x);
        xb[c] = tm->real ? g->sg[k] : 1.0;
        if (!tm->real)
            xb[c + 1] = 0.0;
    }
}

/* steps Gauss-Newton steps from the refit xb (Lawson reweighting of wt
   when lawson); xb and the terms' vectors get the parameters of the
   smallest largest error, *best (unchanged when no step improves it) */
static gw_status rank_gn_refine(gw_radfit_mimo *f, const rank_sys *s, const int *gd, int ng,
                                size_t n, const double *omega, const double *sym,
                                const unsigned char *keepbuf, const size_t *pis, size_t ne,
                                int steps, int lawson, double *wt, double *xb, double *best)
{
    rank_gn g;
    memset(&g, 0, sizeof(g));
    g.ng = ng;
    memcpy(g.gd, gd, sizeof(int) * (size_t)ng);
    for (size_t k = 0; k < s->nt; ++k) {
        const gwi_mimo_term *tm = &f->term[s->first + k];
        g.gcol[k] = g.ncol;
        g.ncol += tm->full ? ne * (tm->real ? 1 : 2) : (size_t)ng * (tm->real ? 1 : 2);
        g.pcol[k] = g.ncol; /* its pole */
        g.ncol += tm->real ? 1 : 2;
    }
    size_t ldj = s->rows + s->neq, npt = s->rows / 2;
    if (steps < 1 || g.ncol > 6 * GW_MAX_RAD_ORDER * 3 || ldj < g.ncol)
        return GW_OK;
    double *J = malloc(sizeof(double) * ldj * g.ncol), *r = malloc(sizeof(double) * ldj);
    double *A = malloc(sizeof(double) * (ldj + g.ncol) * g.ncol), *b = malloc(sizeof(double) * (ldj + g.ncol));
    double *th = malloc(sizeof(double) * g.ncol * 4), *err = malloc(sizeof(double) * 2 * npt);
    double *r1 = malloc(sizeof(double) * ldj); /* a trial's residuals */
    gw_status st = GW_OK;
    if (!J || !r || !A || !b || !th || !err || !r1)
        st = GW_ENOMEM;
    double *err1 = err ? err + npt : NULL; /* a trial's errors */
    double *thb = th ? th + g.ncol : NULL, *d = th ? th + 2 * g.ncol : NULL, *t1 = th ? th + 3 * g.ncol : NULL;
    if (st == GW_OK) {
        gn_convert(f, s, &g, th, xb, pis, ne, 0);
        memcpy(thb, th, sizeof(double) * g.ncol);
        double phi = gn_build(f, s, &g, th, n, omega, sym, keepbuf, pis, ne, wt, J, r, err);
        int improved = 0;
        double lam = 1e-3;
        for (int it = 0; it < steps && st == GW_OK; ++it) {
            double phi1 = INFINITY;
            for (int h = 0; h < 8; ++h, lam *= 10.0) {
                st = gn_step(&g, ldj, J, r, lam, A, b, d);
                if (st != GW_OK)
                    break;
                for (size_t c = 0; c < g.ncol; ++c)
                    t1[c] = th[c] + d[c];
                int stable = 1;
                for (size_t k = 0; k < s->nt; ++k)
                    stable &= t1[g.pcol[k]] < 0.0 &&
                              (f->term[s->first + k].real || t1[g.pcol[k] + 1] > 0.0);
                if (!stable)
                    continue; /* more damping */
                /* the trial's J (into A, rebuilt by gn_step), r and errors
                   apart: J, r and err at th stay for the next damping */
                phi1 = gn_build(f, s, &g, t1, n, omega, sym, keepbuf, pis, ne, wt, A, r1, err1);
                if (phi1 < phi)
                    break;
            }
            if (st != GW_OK || !(phi1 < phi))
                break; /* no descent: converged */
            lam = fmax(lam * 0.1, 1e-9);
            memcpy(th, t1, sizeof(double) * g.ncol);
            memcpy(err, err1, sizeof(double) * npt);
            double emax = 0.0, wsum = 0.0;
            for (size_t i = 0; i < npt; ++i)
                emax = fmax(emax, err[i]);
            if (emax < *best) {
                *best = emax;
                memcpy(thb, th, sizeof(double) * g.ncol);
                improved = 1;
            }
            if (lawson > 0) {
                for (size_t i = 0; i < npt; ++i) {
                    wt[i] *= err[i];
                    wsum += wt[i];
                }
                for (size_t i = 0; i < npt && wsum > 0.0; ++i)
                    wt[i] = fmax(wt[i] / wsum * (double)npt, 1e-8);
            }
            phi = gn_build(f, s, &g, th, n, omega, sym, keepbuf, pis, ne, wt, J, r, err);
        }
        if (st == GW_OK && improved)
            gn_convert(f, s, &g, thb, xb, pis, ne, 1);
    }
    free(J);
    free(r);
    free(r1);
    free(A);
    free(b);
    free(th);
    free(err);
    return st;
}

/* the residues (res = res0) of the group's pairs from the terms' scalars xb */
static void rank_set_residues(gw_radfit_mimo *f, const rank_sys *s, const size_t *pis, size_t ne,
                              const double *xb)
{
    for (size_t e = 0; e < ne; ++e) {
        int a = 0, b = 0;
        gwi_mimo_pair_dofs(pis[e], &a, &b);
        gwi_mimo_pair *pp = &f->pair[pis[e]];
        for (size_t m = 0; m < pp->n; ++m)
            pp->res[m] = 0.0;
        for (size_t k = 0; k < s->nt; ++k) {
            const gwi_mimo_term *tm = &f->term[s->first + k];
            double complex e2 = tm->full ? 1.0 : tm->u[a] * tm->u[b];
            size_t c = s->col[k] + (tm->full ? e * (tm->real ? 1 : 2) : 0);
            if (tm->real) {
                pp->res[tm->m] += xb[c] * creal(e2);
            } else {
                double complex rr = (xb[c] + I * xb[c + 1]) * e2;
                pp->res[tm->m] += rr;
                pp->res[tm->m + 1] += conj(rr);
            }
        }
        memcpy(pp->res0, pp->res, sizeof(pp->res));
    }
}

/* the refit of the kept terms' scalars (s: terms, columns and row counts
   set; its arrays are allocated here) and the group's residues from it */
static gw_status rank_refit(gw_radfit_mimo *f, const gw_radfit_params *p, rank_sys *s, size_t n,
                            const double *omega, const double *sym, const unsigned char *keepbuf,
                            const size_t *pis, size_t ne, size_t grp, int lawson, int gn, size_t np)
{
    size_t rows = s->rows, ncol = s->ncol, neq = s->neq;
    s->M0 = malloc(sizeof(double) * rows * ncol);
    s->rhs0 = malloc(sizeof(double) * rows);
    double *M = malloc(sizeof(double) * rows * ncol), *rhs = malloc(sizeof(double) * rows);
    s->Bq = malloc(sizeof(double) * (neq ? neq : 1) * ncol);
    s->dq = calloc(neq ? neq : 1, sizeof(double));
    double *wt = malloc(sizeof(double) * rows / 2), *x = malloc(sizeof(double) * ncol);
    double *xb = malloc(sizeof(double) * ncol);
    gw_status st = GW_OK;
    if (!s->M0 || !s->rhs0 || !M || !rhs || !s->Bq || !s->dq || !wt || !x || !xb)
        st = GW_ENOMEM;
    if (st == GW_OK) {
        size_t r = 0;
        for (size_t e = 0; e < ne; ++e) {
            r = rank_data_rows(f, s, n, omega, sym, keepbuf, pis[e], e, ne, r);
            rank_eq_rows(f, s, pis[e], e);
        }
        double best = INFINITY;
        st = rank_solve(s, lawson, wt, M, rhs, x, xb, &best);
        double best_ls = best;
        if (st == GW_OK && gn > 0) {
            if (lawson == 0)
                for (size_t i = 0; i < rows / 2; ++i)
                    wt[i] = 1.0; /* least squares */
            st = rank_gn_refine(f, s, s->gd, s->ng, n, omega, sym, keepbuf, pis, ne, gn, lawson, wt,
                                xb, &best);
        }
        if (st == GW_OK) {
            rank_set_residues(f, s, pis, ne, xb);
            size_t nst = 0;
            for (size_t k = 0; k < s->nt; ++k)
                nst += gwi_mimo_term_states(&f->term[s->first + k]);
            gwi_radfit_log(p, GW_OK, "mimo rank: group %zu: %zu terms, %zu states (per column %zu), "
                           "largest error of the refit %.4g (scalars only %.4g)", grp, s->nt, nst,
                           np * (size_t)s->ng, best, best_ls);
        }
    }
    free(s->M0);
    free(s->rhs0);
    free(M);
    free(rhs);
    free(s->Bq);
    free(s->dq);
    free(wt);
    free(x);
    free(xb);
    return st;
}

gw_status gwi_mimo_rank_group(gw_radfit_mimo *f, const gw_radfit_params *p, size_t n,
                              const double *omega, const double *sym,
                              const unsigned char *keepbuf, const size_t *pis, size_t ne,
                              size_t grp, double tol, int lawson, int gn, size_t nst_max,
                              size_t nst_skip, size_t *nst_out)
{
    *nst_out = 0;
    int gd[6];
    unsigned gmask = 0;
    int ng = group_dofs(f, pis, ne, gd, &gmask);
    if (ng < 1)
        return GW_OK;
    /* every pair of the group must be fitted: a dropped coupling is a
       structural zero that rank-one terms cannot hold */
    if (ne != (size_t)(ng * (ng + 1) / 2))
        return GW_OK;
    /* drop this group's old terms */
    size_t nk = 0;
    for (size_t k = 0; k < f->nterm; ++k)
        if (f->term[k].group != grp)
            f->term[nk++] = f->term[k];
    f->nterm = nk;
    const gwi_mimo_pair *p0 = &f->pair[gwi_pair_index(gd[0], gd[0])];
    size_t np = p0->n, first = f->nterm;
    double complex pole[GW_MAX_RAD_ORDER];
    memcpy(pole, p0->pole, sizeof(pole));
    int dropped = 0; /* tol < 0: every term kept, refitted all the same (a polish) */
    GWI_TRY(rank_truncate(f, p, gd, ng, gmask, grp, tol, pole, np, &dropped));
    /* refit of the scalars: columns */
    size_t ncol = 0, col[GWI_MIMO_TERMS];
    for (size_t k = first; k < f->nterm; ++k) {
        col[k - first] = ncol;
        ncol += (f->term[k].full ? ne : 1) * (f->term[k].real ? 1 : 2);
    }
    size_t nt = f->nterm - first;
    size_t rows = 0;
    for (size_t e = 0; e < ne; ++e)
        for (size_t q = 0; q < n; ++q)
            rows += keepbuf[pis[e] * n + q] ? 2 : 0;
    size_t nkept = 0;
    for (size_t k = first; k < f->nterm; ++k)
        nkept += gwi_mimo_term_states(&f->term[k]);
    *nst_out = nkept;
    if (dropped && (nkept >= nst_max || nkept == nst_skip)) {
        /* no fewer states than already found, or the same terms as the
           previous tolerance (the kept sets nest): no refit */
        f->nterm = first;
        return GW_OK;
    }
    if (!dropped && !(tol < 0.0)) {
        /* nothing dropped: the residues are the fit's, exactly, and stay free
           (fixed Takagi vectors would restrict a full-rank pole's repair:
           2 g reals against g (g + 1)) */
        for (size_t e = 0; e < ne; ++e)
            memcpy(f->pair[pis[e]].res, f->pair[pis[e]].res0, sizeof(f->pair[pis[e]].res));
        f->nterm = first;
        gwi_radfit_log(p, GW_OK, "mimo rank: group %zu: every term kept (%zu)", grp, nt);
        return GW_OK;
    }
    /* equality rows per pair: K(0), then the asymptotes the fit matched to
       the data's tails (bit 0: w -> infinity, bit 1: w -> 0), kept */
    rank_sys s = {.first = first, .nt = nt, .ncol = ncol, .rows = rows, .col = col, .pole = pole,
                  .kinds = {0, 1, 2}, .nkind = 1, .gd = gd, .ng = ng};
    unsigned tl = f->pair[pis[0]].tail;
    if (tl & 1u)
        s.kinds[s.nkind++] = 1;
    if (tl & 2u)
        s.kinds[s.nkind++] = 2;
    s.neq = ne * s.nkind;
    if (ncol == 0 || rows < ncol)
        return GW_ESIZE;
    return rank_refit(f, p, &s, n, omega, sym, keepbuf, pis, ne, grp, lawson, gn, np);
}

size_t gwi_mimo_term_states(const gwi_mimo_term *tm)
{
    size_t g = 0;
    for (int a = 0; a < 6; ++a)
        g += (tm->dofs >> a) & 1u;
    return (tm->full ? g : 1) * (tm->real ? 1 : 2);
}

size_t gwi_mimo_term_map(const gw_radfit_mimo *f, const size_t *off, size_t npar, double *T)
{
    size_t nt = 0;
    unsigned char covered[21] = {0};
    for (size_t k = 0; k < f->nterm; ++k) {
        const gwi_mimo_term *tm = &f->term[k];
        int in = 0, out = 0;
        for (int a = 0; a < 6; ++a)
            for (int b = a; b < 6; ++b)
                if ((tm->dofs >> a & 1u) && (tm->dofs >> b & 1u)) {
                    if (off[gwi_pair_index(a, b)] == SIZE_MAX)
                        out = 1;
                    else
                        in = 1;
                }
        if (in && out)
            return 0; /* partly a parameter: the structure does not apply */
        if (!in)
            continue;
        if (tm->full) {
            /* free residues of every pair at the pole: unit columns */
            for (int a = 0; a < 6; ++a)
                for (int b = a; b < 6; ++b) {
                    if (!((tm->dofs >> a & 1u) && (tm->dofs >> b & 1u)))
                        continue;
                    size_t pi = gwi_pair_index(a, b);
                    for (size_t cc = 0; cc < (tm->real ? 1u : 2u); ++cc) {
                        double *col = T + nt * npar;
                        memset(col, 0, sizeof(double) * npar);
                        col[off[pi] + tm->m + cc] = 1.0;
                        nt++;
                    }
                    covered[pi] = 1;
                }
            continue;
        }
        for (int cc = 0; cc < (tm->real ? 1 : 2); ++cc) {
            double *col = T + nt * npar;
            memset(col, 0, sizeof(double) * npar);
            for (int a = 0; a < 6; ++a)
                for (int b = a; b < 6; ++b) {
                    if (!((tm->dofs >> a & 1u) && (tm->dofs >> b & 1u)))
                        continue;
                    size_t pi = gwi_pair_index(a, b);
                    double complex e = tm->u[a] * tm->u[b];
                    if (cc)
                        e *= I;
                    col[off[pi] + tm->m] = creal(e);
                    if (!tm->real)
                        col[off[pi] + tm->m + 1] = cimag(e);
                    covered[pi] = 1;
                }
            nt++;
        }
    }
    if (nt == 0)
        return 0;
    /* pairs outside every term (groups without a reduction): free, unit
       columns for each of their residue parameters */
    for (size_t pi = 0; pi < 21; ++pi) {
        if (off[pi] == SIZE_MAX || covered[pi])
            continue;
        size_t np = f->pair[pi].n;
        for (size_t c = 0; c < np; ++c) {
            double *col = T + nt * npar;
            memset(col, 0, sizeof(double) * npar);
            col[off[pi] + c] = 1.0;
            nt++;
        }
    }
    return nt;
}

/* the terms (g: scaled Takagi vectors times sqrt(sig), unscaled) of pole m
   of the group with DOFs gd (ng): returns their count */
static int pole_terms(const gw_radfit_mimo *f, const int *gd, int ng, size_t m, int real,
                      double complex *G, double *sgn)
{
    double complex R[36], U[36];
    double sig[6];
    for (int x = 0; x < ng; ++x)
        for (int y = 0; y < ng; ++y) {
            const gwi_mimo_pair *pp = &f->pair[gwi_pair_index(gd[x], gd[y])];
            R[x + y * ng] = pp->state == GWI_PAIR_FITTED && m < pp->n
                                ? pp->res[m] * f->ds[gd[x]] * f->ds[gd[y]]
                                : 0.0;
        }
    if (gwi_mimo_takagi(ng, R, real, sig, U) != 0)
        return -1;
    int nk = 0;
    double s0 = fabs(sig[0]);
    for (int i = 0; i < ng; ++i) {
        if (!(fabs(sig[i]) > RANK_LOSSLESS * s0))
            continue;
        double complex sq = real ? sqrt(fabs(sig[i])) : sqrt(sig[i]);
        for (int a = 0; a < ng; ++a)
            G[a + nk * ng] = sq * U[a + i * ng] / f->ds[gd[a]];
        sgn[nk] = real && sig[i] < 0.0 ? -1.0 : 1.0;
        nk++;
    }
    return nk;
}

gw_status gwi_mimo_stack_gilbert(gw_radfit_mimo *f)
{
    /* groups: the DOFs with a fitted diagonal, by pole set */
    int gd[6][6], ng[6] = {0};
    size_t gid[6], ngr = 0, cols = 0;
    for (int j = 0; j < 6; ++j) {
        const gwi_mimo_pair *pd = &f->pair[gwi_pair_index(j, j)];
        if (pd->state != GWI_PAIR_FITTED)
            continue;
        cols += pd->n;
        size_t g = 0;
        while (g < ngr && gid[g] != pd->group)
            g++;
        if (g == ngr)
            gid[ngr++] = pd->group;
        gd[g][ng[g]++] = j;
    }
    f->order_columns = cols;
    size_t order = 0;
    double complex G[36];
    double sgn[6];
    for (int pass = 0; pass < 2; ++pass) {
        gw_real *A = NULL, *B = NULL, *C = NULL, *blk = NULL;
        if (pass == 1) {
            size_t tot = order * order + 12 * order;
            blk = tot ? calloc(tot, sizeof(gw_real)) : NULL;
            if (tot && !blk)
                return GW_ENOMEM;
            A = blk;
            B = blk ? blk + order * order : NULL;
            C = blk ? B + 6 * order : NULL;
        }
        size_t s = 0;
        for (size_t g = 0; g < ngr; ++g) {
            const gwi_mimo_pair *p0 = &f->pair[gwi_pair_index(gd[g][0], gd[g][0])];
            for (size_t m = 0; m < p0->n;) {
                double complex pl = p0->pole[m];
                int real = cimag(pl) == 0.0;
                int nk = pole_terms(f, gd[g], ng[g], m, real, G, sgn);
                if (nk < 0) {
                    free(blk);
                    return GW_ESING;
                }
                for (int t = 0; t < nk; ++t) {
                    if (pass == 1) {
                        A[s * order + s] = (gw_real)creal(pl);
                        for (int a = 0; a < ng[g]; ++a) {
                            size_t dof = (size_t)gd[g][a];
                            double complex gv = G[a + t * ng[g]];
                            B[s * 6 + dof] = (gw_real)creal(gv);
                            C[dof * order + s] = (gw_real)((real ? sgn[t] : 2.0) * creal(gv));
                            if (!real) {
                                B[(s + 1) * 6 + dof] = (gw_real)(-cimag(gv));
                                C[dof * order + s + 1] = (gw_real)(2.0 * cimag(gv));
                            }
                        }
                        if (!real) {
                            A[s * order + s + 1] = (gw_real)cimag(pl);
                            A[(s + 1) * order + s] = (gw_real)(-cimag(pl));
                            A[(s + 1) * order + s + 1] = (gw_real)creal(pl);
                        }
                    }
                    s += real ? 1 : 2;
                }
                m += real ? 1 : 2;
            }
        }
        if (pass == 0)
            order = s;
        else
            gwi_mimo_take(f, A, B, C, order);
    }
    return GW_OK;
}
