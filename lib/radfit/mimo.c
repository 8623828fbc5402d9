/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * MIMO radiation of one body (physics.md section 9): every significant pair
 * i <= j of the active DOFs is fitted once (reciprocity K_ij = K_ji) with
 * the SISO identification (gwi_radfit_identify: Levy + SK, stability, order
 * search; SISO passivity for the diagonal pairs only, since a coupling term
 * may have Re K_ij < 0). Negligible pairs are dropped by relative
 * thresholds. Passivity of the MIMO model, Hermitian part of K(jw) positive
 * semidefinite at every w, is checked (LAPACK zheev, on D K D with D the
 * diagonal scaling) on a dense log grid refined around each local minimum
 * and each lightly damped pole, plus the exact limits w -> 0 and
 * w -> infinity (both leading matrix coefficients are linear in the
 * residues). A violation is repaired by changing the residues of all pairs
 * for fixed poles: the smallest R^2-weighted change of A and B on each
 * pair's points (QR by dgeqrf) subject to K(0) = 0 and u^H H(w_k) u >= delta
 * at the violating minima (u the eigenvectors there), a least-distance
 * problem solved exactly by Lawson-Hanson LDP/NNLS (subproblems by dgelsy);
 * the constraint set grows over rounds until the check passes. The state
 * space stacks a modal realisation per pair: a coupling pair gives two
 * copies (v_j -> mu_i and v_i -> mu_j).
 */
#include "radfit/mimo_internal.h"
#include "common/gw_internal.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

#define MIMO_DELTA 1e-5        /* repaired lambda_min target, fraction of the local spectral
                                  radius of the Hermitian part of D K D */
#define MIMO_ROUNDS 40         /* repair rounds */
#define MIMO_CON_MAX 400       /* constraints in the repair */
#define MIMO_PER_DECADE 60     /* margin grid density outside the band [points/decade] */
#define MIMO_BAND_PER_DECADE 400 /* ... on the band */
#define VF_TAIL 7u             /* GW_RADFIT_VECFIT: asymptote matching, both ends, chosen per group (gwi_mimo_opts.vf_tail) */
#define VF_KAPPA 0.0           /* GW_RADFIT_VECFIT: weight of the uniform-K misfit */
#define VF_CHANGE_OK 0.01      /* GW_RADFIT_VECFIT: a variant whose repair moves no pair by more than this (of max|K|) is preferred (issue 24) */
#define VF_KMODE 2             /* GW_RADFIT_VECFIT: both weightings per group, the better after repair (gwi_mimo_opts.vf_kmode) */
#define VF_R2_ROOM 0.3         /* GW_RADFIT_VECFIT groups aim R^2 >= 1 - VF_R2_ROOM (1 - r2_min) */

void gwi_mimo_opts_init(gwi_mimo_opts *o)
{
    o->diag_rel = GWI_MIMO_DIAG_REL;
    o->off_rel = GWI_MIMO_OFF_REL;
    o->method = GW_RADFIT_PER_PAIR;
    o->vf_kappa = VF_KAPPA;
    o->vf_tail = VF_TAIL;
    o->vf_room = VF_R2_ROOM;
    o->vf_kmode = VF_KMODE;
    o->vf_start_lin = 0;
    o->vf_iter_max = 0;
    o->vf_best_iter = 0;
    o->vf_escalate = 0;
}


/* per-pair log prefix for the SISO identification's messages */
typedef struct pair_log {
    const gw_radfit_params *p;
    int i, j;
} pair_log;

/* The pair fits aim at the internal target 1 - 0.1 (1 - r2_min) (see the
   call): a pair fit that misses it is not a miss of the caller's r2_min,
   which the caller's own check below reports (WARNING) when it is. The
   inner messages say which target they mean and are informational. */
static void pair_log_fn(void *user, gw_status s, const char *msg)
{
    const pair_log *pl = user;
    if (s == GW_ENOCONV)
        gwi_radfit_log(pl->p, GW_OK,
                       "mimo pair (%d,%d), internal target R^2 >= %g (10x closer than r2_min %g, "
                       "a margin for the MIMO passivity repair; not a miss of r2_min): %s",
                       pl->i + 1, pl->j + 1, 1.0 - 0.1 * (1.0 - pl->p->r2_min), pl->p->r2_min, msg);
    else
        gwi_radfit_log(pl->p, s, "mimo pair (%d,%d): %s", pl->i + 1, pl->j + 1, msg);
}

/* ------------------------------------------------------------------------ */
/* model evaluation                                                          */

static double complex pair_eval(const gwi_mimo_pair *pp, double complex s)
{
    double complex k = 0.0;
    for (size_t m = 0; m < pp->n; ++m)
        k += pp->res[m] / (s - pp->pole[m]);
    return k;
}

/* K(jw) of the active block (k x k, col-major, act[] the DOFs); scaled:
   D K D with D = diag(ds) (congruence: same PSD-ness, consistent units) */
static void kmat_active(const gw_radfit_mimo *f, const int *act, int k, double w, int scaled,
                        double complex *K)
{
    for (int a = 0; a < k; ++a)
        for (int b = a; b < k; ++b) {
            const gwi_mimo_pair *pp = &f->pair[gwi_pair_index(act[a], act[b])];
            double complex v = pp->state == GWI_PAIR_FITTED ? pair_eval(pp, I * w) : 0.0;
            if (scaled)
                v *= f->ds[act[a]] * f->ds[act[b]];
            K[a + b * k] = v;
            K[b + a * k] = v;
        }
}

static int active_list(unsigned mask, int *act)
{
    int k = 0;
    for (int i = 0; i < 6; ++i)
        if (mask & (1u << i))
            act[k++] = i;
    return k;
}

/* Eigenvalues of the Hermitian part of a k x k (col-major) matrix K (LAPACK
   zheev, ascending): lambda_min in *lam; all eigenvalues in ev (optional) and
   the eigenvectors as the columns of u (optional, k x k); the spectral norm
   of K in *nrm (optional, zgesvd). */
static gw_status herm_eig(int k, const double complex *K, double *lam, double *evs,
                          double complex *u, double *nrm)
{
    double complex H[36], C[36];
    double ev[6], sv[6], rwork[3 * 6];
    double complex work[64];
    if (k < 1 || k > 6)
        return GW_ESIZE;
    for (int a = 0; a < k; ++a)
        for (int b = 0; b < k; ++b)
            H[a + b * k] = 0.5 * (K[a + b * k] + conj(K[b + a * k]));
    lapack_int info = LAPACKE_zheev_work(LAPACK_COL_MAJOR, u ? 'V' : 'N', 'L', k,
                                         (lapack_complex_double *)H, k, ev,
                                         (lapack_complex_double *)work, 64, rwork);
    if (info != 0)
        return GW_ESING;
    *lam = ev[0];
    if (evs)
        memcpy(evs, ev, sizeof(double) * (size_t)k);
    if (u)
        memcpy(u, H, sizeof(double complex) * (size_t)(k * k));
    if (nrm) {
        memcpy(C, K, sizeof(double complex) * (size_t)(k * k));
        double rw5[5 * 6];
        info = LAPACKE_zgesvd_work(LAPACK_COL_MAJOR, 'N', 'N', k, k, (lapack_complex_double *)C, k,
                                   sv, NULL, 1, NULL, 1, (lapack_complex_double *)work, 64, rw5);
        if (info != 0)
            return GW_ESING;
        *nrm = sv[0];
    }
    return GW_OK;
}

static gw_status herm_min(int k, const double complex *K, double *lam, double complex *u,
                          double *nrm)
{
    double complex V[36];
    gw_status st = herm_eig(k, K, lam, NULL, u ? V : NULL, nrm);
    if (st == GW_OK && u)
        memcpy(u, V, sizeof(double complex) * (size_t)k);
    return st;
}

/* ------------------------------------------------------------------------ */
/* passivity check                                                           */

typedef struct viol {
    double w;                 /* [rad/s]; 0: the w -> 0 asymptote, INFINITY: w -> infinity */
    double lam;               /* lambda_min there (asymptote: of the leading coefficient) */
    double target;            /* value u^H H u should reach */
    double complex u[6];      /* eigenvector over the active DOFs (unscaled: D u~) */
} viol;

#define NVIOL 24

typedef struct check {
    double margin;            /* min lambda_min / max ||K|| */
    double wmin;              /* where the minimum is */
    double kmax;              /* max ||K|| on the grid */
    int passive;              /* lambda_min >= 0 everywhere, asymptotes included */
    size_t nv;                /* violations stored */
    viol v[NVIOL];
} check;

/* asymptotic leading coefficients: C0 = lim Re K / w^2 (w -> 0) = sum Re(r/p^3),
   Cinf = lim w^2 Re K (w -> inf) = -sum Re(r p) */
static void asym_mat(const gw_radfit_mimo *f, const int *act, int k, int which, int scaled,
                     double complex *Cm)
{
    for (int a = 0; a < k; ++a)
        for (int b = a; b < k; ++b) {
            const gwi_mimo_pair *pp = &f->pair[gwi_pair_index(act[a], act[b])];
            double v = 0.0;
            if (pp->state == GWI_PAIR_FITTED)
                for (size_t m = 0; m < pp->n; ++m) {
                    double complex p = pp->pole[m];
                    v += which == 0 ? creal(pp->res[m] / (p * p * p)) : -creal(pp->res[m] * p);
                }
            if (scaled)
                v *= f->ds[act[a]] * f->ds[act[b]];
            Cm[a + b * k] = v;
            Cm[b + a * k] = v;
        }
}

static void add_viol(check *c, double w, double lam, double target, const double complex *u, int k)
{
    /* keep the NVIOL most negative, distinct frequencies */
    for (size_t i = 0; i < c->nv; ++i)
        if (c->v[i].w == w || (isfinite(w) && fabs(c->v[i].w - w) <= 1e-6 * w)) {
            double complex ov = 0.0;
            double n1 = 0.0, n2 = 0.0;
            for (int a = 0; a < k; ++a) {
                ov += conj(c->v[i].u[a]) * u[a];
                n1 += creal(conj(c->v[i].u[a]) * c->v[i].u[a]);
                n2 += creal(conj(u[a]) * u[a]);
            }
            if (cabs(ov) > 0.99 * sqrt(n1 * n2))
                return;
        }
    size_t slot = c->nv;
    if (c->nv == NVIOL) {
        size_t worst = 0;
        for (size_t i = 1; i < NVIOL; ++i)
            if (c->v[i].lam - c->v[i].target > c->v[worst].lam - c->v[worst].target)
                worst = i;
        if (c->v[worst].lam - c->v[worst].target <= lam - target)
            return;
        slot = worst;
    } else {
        c->nv++;
    }
    c->v[slot].w = w;
    c->v[slot].lam = lam;
    c->v[slot].target = target;
    memcpy(c->v[slot].u, u, sizeof(double complex) * (size_t)k);
}

typedef struct lam_eval {
    const gw_radfit_mimo *f;
    const int *act;
    int k, scaled;
} lam_eval;

static gw_status lam_at(const lam_eval *le, double w, double *lam, double complex *u, double *nrm)
{
    double complex K[36];
    kmat_active(le->f, le->act, le->k, w, le->scaled, K);
    return herm_min(le->k, K, lam, u, nrm);
}

/* golden-section minimum of lambda_min over log w in [w0, w1] */
static gw_status golden(const lam_eval *le, double w0, double w1, double *wbest, double *lbest)
{
    const double gr = 0.6180339887498949;
    double a = log(w0), b = log(w1);
    double x1 = b - gr * (b - a), x2 = a + gr * (b - a), f1, f2;
    gw_status st = lam_at(le, exp(x1), &f1, NULL, NULL);
    if (st == GW_OK)
        st = lam_at(le, exp(x2), &f2, NULL, NULL);
    for (int it = 0; it < 30 && st == GW_OK; ++it) {
        if (f1 < f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - gr * (b - a);
            st = lam_at(le, exp(x1), &f1, NULL, NULL);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + gr * (b - a);
            st = lam_at(le, exp(x2), &f2, NULL, NULL);
        }
    }
    if (st != GW_OK)
        return st;
    *wbest = f1 < f2 ? exp(x1) : exp(x2);
    *lbest = fmin(f1, f2);
    return GW_OK;
}

/* record a candidate minimum (w, l): margin bookkeeping and, when below the
   local target trel ||K(w)||, a violation with its eigenvector */
static gw_status candidate(const lam_eval *le, check *c, double w, double l, double trel,
                           double *lmin, double *wmin)
{
    if (l < *lmin) {
        *lmin = l;
        *wmin = w;
    }
    if (!isfinite(trel))
        return GW_OK;
    /* every eigenvector below the target (repeated eigenvalues of
       symmetric bodies need all of theirs) */
    double complex K[36], V[36];
    double lu, ev[6];
    kmat_active(le->f, le->act, le->k, w, le->scaled, K);
    gw_status st = herm_eig(le->k, K, &lu, ev, V, NULL);
    if (st != GW_OK)
        return st;
    /* target relative to the spectral radius of the Hermitian part there */
    double t = trel * fmax(fabs(ev[0]), fabs(ev[le->k - 1]));
    for (int e = 0; e < le->k && ev[e] < t; ++e) {
        double complex *u = V + e * le->k;
        if (le->scaled)
            for (int a = 0; a < le->k; ++a)
                u[a] *= le->f->ds[le->act[a]];
        add_viol(c, w, ev[e], t, u, le->k);
    }
    return GW_OK;
}

/* Check lambda_min(Hermitian part) >= 0 on a 60/decade log grid over
   [0.01 wlo, 100 whi], refined (golden section) at each local minimum and
   at each lightly damped pole, plus the exact asymptotes. scaled: on D K D
   (violations and the passive flag); else the public margin. Violations
   below trel x the local norm are collected (trel = -INFINITY: none). */
static gw_status mimo_check(const gw_radfit_mimo *f, int scaled, double trel, check *c)
{
    int act[6];
    int k = active_list(f->fitmask, act);
    lam_eval le = {f, act, k, scaled};
    memset(c, 0, sizeof(*c));
    c->passive = 1;
    double wa = 0.01 * f->wlo, wb = 100.0 * f->whi;
    /* log grid: MIMO_PER_DECADE outside the band, MIMO_BAND_PER_DECADE on it */
    size_t n1 = (size_t)ceil(MIMO_PER_DECADE * 2.0), n3 = n1;
    size_t n2 = (size_t)ceil(MIMO_BAND_PER_DECADE * log10(f->whi / f->wlo)) + 1;
    size_t ng = n1 + n2 + n3;
    double *gw = malloc(sizeof(double) * 2 * ng);
    if (!gw)
        return GW_ENOMEM;
    double *gl = gw + ng;
    for (size_t g = 0; g < n1; ++g)
        gw[g] = wa * pow(f->wlo / wa, (double)g / (double)n1);
    for (size_t g = 0; g < n2; ++g)
        gw[n1 + g] = n2 > 1 ? f->wlo * pow(f->whi / f->wlo, (double)g / (double)(n2 - 1)) : f->wlo;
    for (size_t g = 1; g <= n3; ++g)
        gw[n1 + n2 + g - 1] = f->whi * pow(wb / f->whi, (double)g / (double)n3);
    gw_status st = GW_OK;
    double lmin = INFINITY, wmin = NAN;
    for (size_t g = 0; g < ng && st == GW_OK; ++g) {
        double nrm = 0.0;
        st = lam_at(&le, gw[g], &gl[g], NULL, &nrm);
        if (st == GW_OK)
            c->kmax = fmax(c->kmax, nrm);
    }
    for (size_t g = 0; g < ng && st == GW_OK; ++g) {
        int locmin = (g == 0 || gl[g] <= gl[g - 1]) && (g + 1 == ng || gl[g] <= gl[g + 1]);
        if (!locmin)
            continue;
        double w = gw[g], l = gl[g];
        if (g > 0 && g + 1 < ng) {
            double w2, l2;
            st = golden(&le, gw[g - 1], gw[g + 1], &w2, &l2);
            if (st == GW_OK && l2 < l) {
                w = w2;
                l = l2;
            }
        }
        if (st == GW_OK)
            st = candidate(&le, c, w, l, trel, &lmin, &wmin);
    }
    for (size_t pi = 0; pi < 21 && st == GW_OK; ++pi) {
        const gwi_mimo_pair *pp = &f->pair[pi];
        if (pp->state != GWI_PAIR_FITTED)
            continue;
        for (size_t m = 0; m < pp->n && st == GW_OK; ++m) {
            double sg = fabs(creal(pp->pole[m])), wd = cimag(pp->pole[m]);
            if (!(wd > 0.0) || sg > 0.2 * wd || wd < wa || wd > wb)
                continue;
            double w, l;
            st = golden(&le, fmax(wd - 3.0 * sg, 0.5 * wd), wd + 3.0 * sg, &w, &l);
            if (st == GW_OK)
                st = candidate(&le, c, w, l, trel, &lmin, &wmin);
        }
    }
    free(gw);
    if (st != GW_OK)
        return st;
    /* asymptotes (exact): the leading coefficient matrices must be PSD */
    for (int which = 0; which < 2 && st == GW_OK; ++which) {
        double complex Cm[36], V[36];
        asym_mat(f, act, k, which, scaled, Cm);
        double l, ev[6];
        st = herm_eig(k, Cm, &l, ev, V, NULL);
        if (st != GW_OK)
            break;
        if (l < 0.0)
            c->passive = 0;
        double rho = fmax(fabs(ev[0]), fabs(ev[k - 1]));
        for (int e = 0; e < k && isfinite(trel) && ev[e] < fabs(trel) * rho; ++e) {
            double complex *u = V + e * k;
            if (scaled)
                for (int a = 0; a < k; ++a)
                    u[a] *= f->ds[act[a]];
            add_viol(c, which == 0 ? 0.0 : INFINITY, ev[e], fabs(trel) * rho, u, k);
        }
    }
    if (lmin < 0.0)
        c->passive = 0;
    c->margin = c->kmax > 0.0 ? lmin / c->kmax : 0.0;
    c->wmin = wmin;
    return st;
}

gw_status gwi_mimo_margin(const gw_radfit_mimo *f, double *margin, double *wmin)
{
    check c;
    gw_status st = mimo_check(f, 0, -INFINITY, &c);
    if (st != GW_OK)
        return st;
    *margin = c.margin;
    if (wmin)
        *wmin = c.wmin;
    return GW_OK;
}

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
static void basis_k(const gwi_mimo_pair *pp, double w, double complex *phi)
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

static void theta_set(gwi_mimo_pair *pp, const double *th)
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
static double pair_weight_u(int a, int b, const double complex *u)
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
} repair_ctx;

static void pair_dofs(size_t pi, int *i, int *j)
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
        basis_k(pp, w[i], phi);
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
            double e = pair_weight_u(a, b, u);
            double *row = g + rc->off[pi];
            if (w == 0.0 || isinf(w)) {
                double complex hv[GW_MAX_RAD_ORDER];
                for (size_t m = 0; m < pp->n; ++m)
                    hv[m] = w == 0.0 ? 1.0 / (pp->pole[m] * pp->pole[m] * pp->pole[m])
                                     : -pp->pole[m];
                basis_lin(pp, hv, row);
            } else {
                double complex phi[GW_MAX_RAD_ORDER];
                basis_k(pp, w, phi);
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
    memcpy(GTc, rc->GT, sizeof(double) * N * nc);
    gw_status st = GW_OK;
    for (size_t pi = 0; pi < 21 && st == GW_OK; ++pi) {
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
    for (size_t pi = 0; pi < 21 && st == GW_OK; ++pi) {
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
        theta_set(pp, th);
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
        pair_dofs(pi, &i, &j);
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
static gw_status mimo_repair(gw_radfit_mimo *f, const gw_radfit_params *p, size_t nall,
                             const double *wall, const unsigned char *keep, check *c)
{
    repair_ctx rc;
    memset(&rc, 0, sizeof(rc));
    rc.f = f;
    rc.p = p;
    rc.k = active_list(f->fitmask, rc.act);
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
            st = mimo_check(f, 1, MIMO_DELTA, c);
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
        st = mimo_check(f, 1, -INFINITY, c);
        if (st == GW_OK && !c->passive) {
            for (size_t pi = 0; pi < 21; ++pi)
                memcpy(best[pi], f->pair[pi].res0, sizeof(best[pi]));
            load_res(f, best, 0.0);
            st = mimo_check(f, 1, -INFINITY, c);
            if (st == GW_OK && !c->passive) {
                gwi_radfit_log(p, GW_ENOCONV, "mimo: the diagonal terms alone are not passive: no repair");
                st = GW_ENOCONV;
            }
        }
        double lo = 0.0, hi = 1.0;
        for (int it = 0; it < 16 && st == GW_OK; ++it) {
            double mid = 0.5 * (lo + hi);
            load_res(f, best, mid);
            st = mimo_check(f, 1, -INFINITY, c);
            if (st == GW_OK && c->passive)
                lo = mid;
            else
                hi = mid;
        }
        if (st == GW_OK) {
            load_res(f, best, lo);
            st = mimo_check(f, 1, -INFINITY, c);
            f->coupling_scale = lo;
            gwi_radfit_log(p, GW_ENOCONV,
                 "mimo: WARNING the residue repair did not reach passivity in %d rounds; every "
                 "coupling term scaled by %.6f", round, lo);
        }
    }
    if (st == GW_OK && !c->passive)
        st = GW_ENOCONV;
    free(rc.R);
    free(rc.th0);
    free(rc.GT);
    free(rc.d);
    free(best);
    return st;
}

/* ------------------------------------------------------------------------ */
/* realisation: per pair a modal block (1x1 [p] per real pole, 2x2 [s w; -w s]
   per pair, B = [g, 0], C = [2 Re r, 2 Im r] / g, g = sqrt(2|r|)); a coupling
   pair (i != j) twice: input v_j -> output mu_i, and v_i -> mu_j.            */

static gw_status stack(gw_radfit_mimo *f)
{
    size_t order = 0;
    for (size_t pi = 0; pi < 21; ++pi) {
        const gwi_mimo_pair *pp = &f->pair[pi];
        if (pp->state != GWI_PAIR_FITTED)
            continue;
        int i = 0, j = 0;
        pair_dofs(pi, &i, &j);
        order += (i == j ? 1 : 2) * pp->n;
    }
    size_t tot = order * order + 12 * order;
    gw_real *blk = tot ? calloc(tot, sizeof(gw_real)) : NULL;
    if (tot && !blk)
        return GW_ENOMEM;
    gw_real *A = blk, *B = blk ? blk + order * order : NULL, *C = blk ? B + 6 * order : NULL;
    size_t s = 0;
    for (int i = 0; i < 6; ++i)
        for (int j = i; j < 6; ++j) {
            const gwi_mimo_pair *pp = &f->pair[gwi_pair_index(i, j)];
            if (pp->state != GWI_PAIR_FITTED)
                continue;
            for (int copy = 0; copy < (i == j ? 1 : 2); ++copy) {
                int in = copy ? i : j, outp = copy ? j : i;
                size_t m = 0;
                while (m < pp->n) {
                    double complex pl = pp->pole[m], r = pp->res[m];
                    if (cimag(pl) == 0.0) {
                        double g = sqrt(fabs(creal(r)));
                        if (g == 0.0)
                            g = 1.0;
                        A[s * order + s] = (gw_real)creal(pl);
                        B[s * 6 + (size_t)in] = (gw_real)g;
                        C[(size_t)outp * order + s] = (gw_real)(creal(r) / g);
                        s += 1;
                        m += 1;
                    } else {
                        double g = sqrt(2.0 * cabs(r));
                        if (g == 0.0)
                            g = 1.0;
                        A[s * order + s] = (gw_real)creal(pl);
                        A[s * order + s + 1] = (gw_real)cimag(pl);
                        A[(s + 1) * order + s] = (gw_real)(-cimag(pl));
                        A[(s + 1) * order + s + 1] = (gw_real)creal(pl);
                        B[s * 6 + (size_t)in] = (gw_real)g;
                        C[(size_t)outp * order + s] = (gw_real)(2.0 * creal(r) / g);
                        C[(size_t)outp * order + s + 1] = (gw_real)(2.0 * cimag(r) / g);
                        s += 2;
                        m += 2;
                    }
                }
            }
        }
    free(f->a);
    f->a = A;
    f->b = B;
    f->c = C;
    f->order = order;
    return GW_OK;
}

/* ------------------------------------------------------------------------ */
/* pair model from a SISO fit: poles and modal residues (for a model whose
   realisation is not modal, i.e. (nearly) repeated poles, the poles are
   separated by 1e-6 relative and the residues least-squares fitted to the
   transfer function on the band)                                            */

gw_status gwi_mimo_pair_from_radfit(const gw_radfit *g, size_t m, const double *w,
                                    gwi_mimo_pair *pp)
{
    size_t n = g->n;
    pp->n = n;
    for (size_t k = 0; k < n; ++k)
        pp->pole[k] = g->pole_re[k] + I * g->pole_im[k];
    if (g->pole_status != GW_OK)
        return GW_ESING;
    if (g->modal) {
        for (size_t k = 0; k < n; ++k)
            pp->res[k] = g->residue[k];
        return GW_OK;
    }
    /* nudge coincident poles apart, keeping conjugate pairs exact */
    for (size_t k = 0; k < n; ++k)
        for (size_t l = 0; l < k; ++l)
            if (cabs(pp->pole[k] - pp->pole[l]) <= 1e-6 * cabs(pp->pole[k]) &&
                !(cimag(pp->pole[k]) < 0.0)) {
                double fct = 1.0 + 1e-6 * (double)(k + 1);
                pp->pole[k] = creal(pp->pole[k]) * fct + I * cimag(pp->pole[k]);
                if (cimag(pp->pole[k]) > 0.0 && k + 1 < n)
                    pp->pole[k + 1] = conj(pp->pole[k]);
            }
    size_t rows = 2 * m;
    if (rows < n)
        return GW_ESIZE;
    double *M = malloc(sizeof(double) * rows * n), *rhs = malloc(sizeof(double) * rows);
    lapack_int *jp = calloc(n, sizeof(lapack_int));
    if (!M || !rhs || !jp) {
        free(M);
        free(rhs);
        free(jp);
        return GW_ENOMEM;
    }
    double complex phi[GW_MAX_RAD_ORDER];
    for (size_t i = 0; i < m; ++i) {
        double complex kv = gwi_poly_eval(n - 1, g->num, I * w[i]) / gwi_poly_eval(n, g->den, I * w[i]);
        basis_k(pp, w[i], phi);
        for (size_t c = 0; c < n; ++c) {
            M[i + c * rows] = creal(phi[c]);
            M[m + i + c * rows] = cimag(phi[c]);
        }
        rhs[i] = creal(kv);
        rhs[m + i] = cimag(kv);
    }
    lapack_int rank = 0;
    lapack_int info = LAPACKE_dgelsy(LAPACK_COL_MAJOR, (lapack_int)rows, (lapack_int)n, 1, M,
                                     (lapack_int)rows, rhs, (lapack_int)rows, jp, 1e-14, &rank);
    if (info == 0)
        theta_set(pp, rhs);
    free(M);
    free(rhs);
    free(jp);
    return info == 0 ? GW_OK : GW_ESING;
}

/* R^2 of A and B of pair pp against the data on the band points */
static void pair_r2(const gwi_mimo_pair *pp, double ainf, size_t nall, const double *w,
                    const unsigned char *keep, const double *A, const double *B, double *r2a,
                    double *r2b)
{
    double ma = 0.0, mb = 0.0, sa = 0.0, sb = 0.0, ea = 0.0, eb = 0.0;
    size_t m = 0;
    for (size_t i = 0; i < nall; ++i)
        if (keep[i]) {
            ma += A[i];
            mb += B[i];
            m++;
        }
    if (m == 0) {
        *r2a = *r2b = NAN;
        return;
    }
    ma /= (double)m;
    mb /= (double)m;
    for (size_t i = 0; i < nall; ++i) {
        if (!keep[i])
            continue;
        double complex kv = pair_eval(pp, I * w[i]);
        double am = ainf + cimag(kv) / w[i], bm = creal(kv);
        ea += (A[i] - am) * (A[i] - am);
        eb += (B[i] - bm) * (B[i] - bm);
        sa += (A[i] - ma) * (A[i] - ma);
        sb += (B[i] - mb) * (B[i] - mb);
    }
    *r2a = sa > 0.0 ? 1.0 - ea / sa : NAN;
    *r2b = sb > 0.0 ? 1.0 - eb / sb : NAN;
}

/* ------------------------------------------------------------------------ */
/* GW_RADFIT_VECFIT: one pole set per coupled group of DOFs (the connected
   components of the kept couplings), fitted by vecfit.c                     */

static int uf_find(int *par, int i)
{
    while (par[i] != i)
        i = par[i] = par[par[i]];
    return i;
}

/* pairs of one group from a vecfit result */
static void vf_fill(gw_radfit_mimo *f, const gw_radfit_params *p, const gwi_vf_in *in,
                    const gwi_vf_out *vo, const size_t *pis, size_t n, const double *omega,
                    size_t group)
{
    for (size_t e = 0; e < in->ne; ++e) {
        gwi_mimo_pair *pp = &f->pair[pis[e]];
        int i = 0, j = 0;
        pair_dofs(pis[e], &i, &j);
        pp->n = vo->n;
        memcpy(pp->pole, vo->pole, sizeof(pp->pole));
        memcpy(pp->res, vo->res[e], sizeof(pp->res));
        memcpy(pp->res0, vo->res[e], sizeof(pp->res0));
        pp->group = group;
        pp->ainf_fit = vo->ainf[e];
        f->a_inf[i * 6 + j] = f->a_inf[j * 6 + i] = vo->ainf[e];
        pp->q.r2_added_mass = vo->r2a[e];
        pp->q.r2_damping = vo->r2b[e];
        pp->q.iterations = vo->iterations;
        pp->q.passivity_margin = NAN;
        double wl = INFINITY, wh = 0.0;
        for (size_t q = 0; q < n; ++q)
            if (in->keep[e][q]) {
                wl = fmin(wl, omega[q]);
                wh = fmax(wh, omega[q]);
            }
        pp->q.omega_min = wl;
        pp->q.omega_max = wh;
        pp->accepted = vo->r2a[e] >= p->r2_min && vo->r2b[e] >= p->r2_min;
        gwi_radfit_log(p, pp->accepted ? GW_OK : GW_ENOCONV,
                       "mimo: pair (%d,%d): order %zu (shared), R2_A = %.5f, R2_B = %.5f%s", i + 1,
                       j + 1, pp->n, vo->r2a[e], vo->r2b[e],
                       pp->accepted ? "" : " (WARNING below r2_min: best order kept)");
    }
}

static double best_ainf(const gwi_mimo_pair *best, size_t pi, double dflt)
{
    return isfinite(best[pi].ainf_fit) ? best[pi].ainf_fit : dflt;
}

/* Check and repair of one group alone (the other pairs hidden), then the
   largest error of its pairs against the data (sym: symmetrised A, B per
   pair) on their points; the residues before the repair stay in res0. */
static gw_status vf_group_trial(gw_radfit_mimo *f, const gw_radfit_params *p, size_t n,
                                const double *omega, const double *sym,
                                const unsigned char *keepbuf, const size_t *pis, size_t ne,
                                double *err, double *chg)
{
    int states[21];
    unsigned fm = f->fitmask;
    unsigned gm = 0;
    double cs0 = f->coupling_scale;
    /* the repair's last resort rescales every coupling: keep the other
       groups' residues out of its reach */
    gwi_mimo_pair *save = malloc(sizeof(f->pair));
    if (!save)
        return GW_ENOMEM;
    memcpy(save, f->pair, sizeof(f->pair));
    for (size_t pi = 0; pi < 21; ++pi)
        states[pi] = f->pair[pi].state;
    for (size_t pi = 0; pi < 21; ++pi) {
        int in = 0;
        for (size_t e = 0; e < ne; ++e)
            in |= pis[e] == pi;
        if (!in && f->pair[pi].state == GWI_PAIR_FITTED)
            f->pair[pi].state = GWI_PAIR_DROPPED;
        if (in) {
            int i = 0, j = 0;
            pair_dofs(pi, &i, &j);
            gm |= (1u << i) | (1u << j);
        }
    }
    f->fitmask = gm;
    check c;
    gw_status st = mimo_check(f, 1, MIMO_DELTA, &c);
    if (st == GW_OK && !c.passive && p->enforce_passivity) {
        gw_radfit_params pq = *p;
        pq.log = NULL; /* the trial rounds are not the result */
        st = mimo_repair(f, &pq, n, omega, keepbuf, &c);
    }
    double e = 0.0, ch = 0.0;
    for (size_t k = 0; k < ne && (st == GW_OK || st == GW_ENOCONV); ++k) {
        const gwi_mimo_pair *pp = &f->pair[pis[k]];
        gwi_mimo_pair p0 = *pp;
        memcpy(p0.res, pp->res0, sizeof(p0.res));
        const double *As = sym + pis[k] * 2 * n, *Bs = As + n;
        const unsigned char *kp = keepbuf + pis[k] * n;
        for (size_t q = 0; q < n; ++q)
            if (kp[q]) {
                double complex kv = pair_eval(pp, I * omega[q]);
                double complex kd = Bs[q] + I * omega[q] * (As[q] - pp->ainf_fit);
                e = fmax(e, cabs(kv - kd) / pp->scale);
                ch = fmax(ch, cabs(kv - pair_eval(&p0, I * omega[q])) / pp->scale);
            }
    }
    *err = st == GW_OK ? e : INFINITY;
    *chg = st == GW_OK ? ch : INFINITY;
    if (st == GW_ENOCONV)
        st = GW_OK;
    for (size_t pi = 0; pi < 21; ++pi) {
        int in = 0;
        for (size_t k = 0; k < ne; ++k)
            in |= pis[k] == pi;
        if (!in || !isfinite(*err))
            f->pair[pi] = save[pi]; /* not repairable alone: left to the global repair */
        f->pair[pi].state = states[pi];
    }
    f->fitmask = fm;
    f->coupling_scale = cs0;
    free(save);
    return st;
}

static gw_status vf_groups(gw_radfit_mimo *f, const gw_radfit_params *p, size_t n,
                           const double *omega, const double *added_mass, const double *damping,
                           const double *a_inf, size_t q0, size_t m, unsigned char *keepbuf,
                           const int *act, int k, const gwi_mimo_opts *od)
{
    int known = a_inf && p->ainf_mode != GW_AINF_ESTIMATE;
    double *sym = malloc(sizeof(double) * 2 * n * 21);
    double *tmp = malloc(sizeof(double) * (2 * m + 16));
    gwi_vf_in *in = malloc(sizeof(*in));
    gwi_vf_out *vo = malloc(sizeof(*vo));
    gwi_mimo_pair *best = malloc(sizeof(f->pair));
    gw_status st = GW_OK;
    if (!sym || !tmp || !in || !vo || !best)
        st = GW_ENOMEM;
    /* symmetrised data, points used (band minus bad points), sums of squares */
    for (int a = 0; a < k && st == GW_OK; ++a)
        for (int b = a; b < k && st == GW_OK; ++b) {
            int i = act[a], j = act[b];
            size_t pi = gwi_pair_index(i, j);
            gwi_mimo_pair *pp = &f->pair[pi];
            if (pp->state != GWI_PAIR_FITTED)
                continue;
            double *As = sym + pi * 2 * n, *Bs = As + n;
            unsigned char *kp = keepbuf + pi * n;
            for (size_t q = 0; q < n; ++q) {
                As[q] = 0.5 * (added_mass[q * 36 + (size_t)(i * 6 + j)] + added_mass[q * 36 + (size_t)(j * 6 + i)]);
                Bs[q] = 0.5 * (damping[q * 36 + (size_t)(i * 6 + j)] + damping[q * 36 + (size_t)(j * 6 + i)]);
                kp[q] = q >= q0 && q < q0 + m;
            }
            pair_log pl = {p, i, j};
            gw_radfit_params pq = *p;
            if (p->log) {
                pq.log = pair_log_fn;
                pq.log_user = &pl;
            }
            (void)gwi_radfit_bad_points(&pq, i != j, m, omega + q0, As + q0, Bs + q0, kp + q0, tmp);
            double ma = 0.0, mb = 0.0;
            size_t cnt = 0;
            for (size_t q = q0; q < q0 + m; ++q)
                if (kp[q]) {
                    ma += As[q];
                    mb += Bs[q];
                    cnt++;
                }
            pp->sst_a = pp->sst_b = 0.0;
            if (cnt > 0) {
                ma /= (double)cnt;
                mb /= (double)cnt;
                for (size_t q = q0; q < q0 + m; ++q)
                    if (kp[q]) {
                        pp->sst_a += (As[q] - ma) * (As[q] - ma);
                        pp->sst_b += (Bs[q] - mb) * (Bs[q] - mb);
                    }
            }
            pp->q.points_used = cnt;
            if (!(pp->sst_a > 0.0) || !(pp->sst_b > 0.0) || cnt < GW_HYDRO_MIN_POINTS) {
                if (i == j) {
                    gwi_radfit_log(p, GW_ESING, "mimo: diagonal pair (%d,%d): A or B constant on the band (or too few points)",
                                   i + 1, j + 1);
                    st = GW_ESING;
                } else {
                    pp->state = GWI_PAIR_DROPPED;
                    gwi_radfit_log(p, GW_ESING, "mimo: WARNING coupling pair (%d,%d) could not be fitted (A or B constant on the band): dropped",
                                   i + 1, j + 1);
                }
            }
        }
    /* groups */
    int par[6];
    for (int i = 0; i < 6; ++i)
        par[i] = i;
    for (int a = 0; a < k; ++a)
        for (int b = a + 1; b < k; ++b)
            if (f->pair[gwi_pair_index(act[a], act[b])].state == GWI_PAIR_FITTED)
                par[uf_find(par, act[b])] = uf_find(par, act[a]);
    /* the groups aim 1 - 0.3 (1 - r2_min): room for the passivity repair
       (the per-pair fits aim 1 - 0.1 (1 - r2_min); with shared poles that
       costs states and, measured on the shared files, a larger repair) */
    double r2t = 1.0 - od->vf_room * (1.0 - p->r2_min);
    f->ngroups = 0;
    for (int a = 0; a < k && st == GW_OK; ++a) {
        int root = act[a];
        if (uf_find(par, root) != root || f->pair[gwi_pair_index(root, root)].state != GWI_PAIR_FITTED)
            continue;
        memset(in, 0, sizeof(*in));
        in->nw = n;
        in->omega = omega;
        in->known = known;
        in->kappa = od->vf_kappa;
        in->kmode = od->vf_kmode;
        in->start_lin = od->vf_start_lin;
        in->iter_max = od->vf_iter_max;
        in->best_iter = od->vf_best_iter;
        in->tail = 0;
        size_t pis[21];
        char names[64] = "";
        for (int x = 0; x < k; ++x)
            for (int y = x; y < k; ++y) {
                int i = act[x], j = act[y];
                size_t pi = gwi_pair_index(i, j);
                if (uf_find(par, i) != root || uf_find(par, j) != root ||
                    f->pair[pi].state != GWI_PAIR_FITTED)
                    continue;
                size_t e = in->ne++;
                pis[e] = pi;
                in->A[e] = sym + pi * 2 * n;
                in->B[e] = sym + pi * 2 * n + n;
                in->keep[e] = keepbuf + pi * n;
                in->sst_a[e] = f->pair[pi].sst_a;
                in->sst_b[e] = f->pair[pi].sst_b;
                in->ainf[e] = f->a_inf[i * 6 + j];
                in->scale[e] = f->pair[pi].scale;
                in->npts[e] = (double)f->pair[pi].q.points_used;
                if (i == j) {
                    size_t l = strlen(names);
                    snprintf(names + l, sizeof(names) - l, "%s%d", l ? "," : "", i + 1);
                }
            }
        /* asymptote matching where the data's own tail matrices (B w^2 over
           the top 3 points, B / w^2 over the bottom 3) are positive
           semidefinite over the group: then the model's asymptotes are */
        for (int kind = 0; kind < 2 && od->vf_tail; ++kind) {
            if (!(od->vf_tail & (1u << kind)))
                continue;
            int gd[6], ng = 0;
            for (int x = 0; x < k; ++x)
                if (uf_find(par, act[x]) == root)
                    gd[ng++] = act[x];
            double T[36] = {0}, ev[6];
            for (int x = 0; x < ng; ++x)
                for (int y = x; y < ng; ++y) {
                    size_t pi = gwi_pair_index(gd[x], gd[y]);
                    if (f->pair[pi].state != GWI_PAIR_FITTED)
                        continue;
                    const double *Bp = sym + pi * 2 * n + n;
                    const unsigned char *kp = keepbuf + pi * n;
                    double t = 0.0;
                    size_t cnt = 0;
                    if (kind == 0) {
                        for (size_t q = n; q-- > 0 && cnt < 3;)
                            if (kp[q]) {
                                t += Bp[q] * omega[q] * omega[q];
                                cnt++;
                            }
                    } else {
                        for (size_t q = 0; q < n && cnt < 3; ++q)
                            if (kp[q]) {
                                t += Bp[q] / (omega[q] * omega[q]);
                                cnt++;
                            }
                    }
                    t /= (double)(cnt ? cnt : 1);
                    double sc = f->ds[gd[x]] * f->ds[gd[y]];
                    T[x + y * ng] = T[y + x * ng] = t * sc;
                }
            if (LAPACKE_dsyev(LAPACK_COL_MAJOR, 'N', 'U', ng, T, ng, ev) == 0 &&
                ev[0] >= 1e-6 * fabs(ev[ng - 1])) {
                in->tail |= 1u << kind;
                gwi_radfit_log(p, GW_OK, "mimo vecfit: group {%s}: the data's %s tail is positive definite: matched",
                               names, kind ? "low-frequency (B / w^2)" : "high-frequency (B w^2)");
            }
        }
        gwi_radfit_log(p, GW_OK, "mimo vecfit: group of DOFs {%s}: %zu pairs, one pole set", names, in->ne);
        /* variants: without the asymptote matching, and (od->vf_tail & 4:
           choose) with it where the data's tails allow; each is checked and
           repaired on its own (the model is block diagonal over the groups,
           so the groups' passivity is independent) and the variant with the
           smaller largest error against the data after its repair is kept */
        unsigned tails[4] = {in->tail, 0u, 0u, 0u};
        int kmodes[4] = {od->vf_kmode, od->vf_kmode, od->vf_kmode, od->vf_kmode};
        int nvar = 1;
        if ((od->vf_tail & 4u) && in->tail) {
            tails[0] = 0u;
            tails[1] = in->tail;
            nvar = 2;
        }
        if (od->vf_kmode == 2) {
            /* both weightings (R^2 and uniform K) for every tail variant */
            for (int v = 0; v < nvar; ++v) {
                tails[nvar + v] = tails[v];
                kmodes[v] = 0;
                kmodes[nvar + v] = 1;
            }
            nvar *= 2;
        }
        double best_err = INFINITY;
        int have = 0, best_ok = 0, best_var = 0;
        /* when no variant's repair stays within VF_CHANGE_OK, the variants
           are fitted again from the next order up (a closer fit leaves the
           repair less to do), at most od->vf_escalate times, the best variant only */
        gw_radfit_params pv = *p;
        for (int esc = 0; esc <= od->vf_escalate && st == GW_OK; ++esc) {
        size_t nlow = (size_t)-1;
        for (int var = 0; var < nvar && st == GW_OK; ++var) {
            if (esc > 0 && var != best_var)
                continue; /* escalation: the best variant only */
            in->tail = tails[var];
            in->kmode = kmodes[var];
            gw_status sv = gwi_vf_fit(in, &pv, r2t, vo);
            if (sv == GW_ENOMEM || sv == GW_EINVAL) {
                st = sv;
                break;
            }
            if (sv != GW_OK) {
                gwi_radfit_log(p, sv, "mimo vecfit: group {%s}%s could not be fitted (%s)", names,
                               tails[var] ? " with tail matching" : "", gw_strerror(sv));
                continue;
            }
            vf_fill(f, p, in, vo, pis, n, omega, f->ngroups);
            nlow = vo->n < nlow ? vo->n : nlow;
            if (nvar == 1) {
                have = 1;
                break;
            }
            double err = INFINITY, chg = INFINITY;
            sv = vf_group_trial(f, p, n, omega, sym, keepbuf, pis, in->ne, &err, &chg);
            if (sv == GW_ENOMEM) {
                st = sv;
                break;
            }
            size_t nst = 0; /* states of the variant: DOFs of the group x order */
            for (size_t e = 0; e < in->ne; ++e) {
                int i = 0, j = 0;
                pair_dofs(pis[e], &i, &j);
                nst += i == j ? vo->n : 0;
            }
            gwi_radfit_log(p, GW_OK, "mimo vecfit: group {%s}%s, %s weighting: %zu states, largest "
                           "error after its repair %.4g, repair change %.4g",
                           names, tails[var] ? " with tail matching" : " without tail matching",
                           kmodes[var] ? "uniform-K" : "R^2", nst, err, chg);
            /* the variant whose repair stays within VF_CHANGE_OK if any
               does, then the smaller error */
            int ok = chg <= VF_CHANGE_OK;
            if (!have || (ok && !best_ok) || (ok == best_ok && err < best_err)) {
                best_ok = ok;
                best_var = var;
                best_err = err;
                have = 1;
                memcpy(best, f->pair, sizeof(f->pair));
            }
        }
        if (best_ok || !have || nvar == 1 || nlow == (size_t)-1 || (int)nlow + 1 > p->order_max)
            break;
        pv.order_min = (int)nlow + 1;
        gwi_radfit_log(p, GW_OK, "mimo vecfit: group {%s}: every variant's repair moves a pair by "
                       "more than %g of its max|K|: refitted from order %d", names, VF_CHANGE_OK,
                       pv.order_min);
        }
        if (st == GW_OK && !have) {
            st = GW_ESING;
            gwi_radfit_log(p, st, "mimo vecfit: group {%s} could not be fitted", names);
        }
        if (st != GW_OK)
            break;
        if (nvar >= 2)
            for (size_t e = 0; e < in->ne; ++e) {
                f->pair[pis[e]] = best[pis[e]];
                int i = 0, j = 0;
                pair_dofs(pis[e], &i, &j);
                /* the chosen fit's A_inf */
                f->a_inf[i * 6 + j] = f->a_inf[j * 6 + i] = best_ainf(best, pis[e], f->a_inf[i * 6 + j]);
            }
        f->ngroups++;
    }
    free(sym);
    free(tmp);
    free(in);
    free(vo);
    free(best);
    return st;
}

/* Realisation of the grouped model: per group and per DOF column j of it,
   one modal block per pole (1x1 [p] or 2x2 [s w; -w s]) driven by v_j
   alone (B = [g, 0]), with C rows for every DOF i of the group holding the
   residues of K_ij (C = [2 Re r, 2 Im r] / g for a pair, r / g for a real
   pole); g = sqrt(2 max_i |r_ij|) (sqrt(max_i |r_ij|) for a real pole)
   balances B and C. Order = sum over groups of (DOFs x poles). */
static gw_status stack_groups(gw_radfit_mimo *f)
{
    size_t order = 0;
    for (int j = 0; j < 6; ++j) {
        const gwi_mimo_pair *pd = &f->pair[gwi_pair_index(j, j)];
        if (pd->state == GWI_PAIR_FITTED)
            order += pd->n;
    }
    size_t tot = order * order + 12 * order;
    gw_real *blk = tot ? calloc(tot, sizeof(gw_real)) : NULL;
    if (tot && !blk)
        return GW_ENOMEM;
    gw_real *A = blk, *B = blk ? blk + order * order : NULL, *C = blk ? B + 6 * order : NULL;
    size_t s = 0;
    for (int j = 0; j < 6; ++j) {
        const gwi_mimo_pair *pd = &f->pair[gwi_pair_index(j, j)];
        if (pd->state != GWI_PAIR_FITTED)
            continue;
        size_t mm = 0;
        while (mm < pd->n) {
            double complex pl = pd->pole[mm];
            int cplx = cimag(pl) != 0.0;
            double rmax = 0.0;
            for (int i = 0; i < 6; ++i) {
                const gwi_mimo_pair *pp = &f->pair[gwi_pair_index(i, j)];
                if (pp->state == GWI_PAIR_FITTED && pp->group == pd->group)
                    rmax = fmax(rmax, cabs(pp->res[mm]));
            }
            double g = sqrt((cplx ? 2.0 : 1.0) * rmax);
            if (!(g > 0.0))
                g = 1.0;
            A[s * order + s] = (gw_real)creal(pl);
            B[s * 6 + (size_t)j] = (gw_real)g;
            if (cplx) {
                A[s * order + s + 1] = (gw_real)cimag(pl);
                A[(s + 1) * order + s] = (gw_real)(-cimag(pl));
                A[(s + 1) * order + s + 1] = (gw_real)creal(pl);
            }
            for (int i = 0; i < 6; ++i) {
                const gwi_mimo_pair *pp = &f->pair[gwi_pair_index(i, j)];
                if (pp->state != GWI_PAIR_FITTED || pp->group != pd->group)
                    continue;
                double complex r = pp->res[mm];
                if (cplx) {
                    C[(size_t)i * order + s] = (gw_real)(2.0 * creal(r) / g);
                    C[(size_t)i * order + s + 1] = (gw_real)(2.0 * cimag(r) / g);
                } else {
                    C[(size_t)i * order + s] = (gw_real)(creal(r) / g);
                }
            }
            s += cplx ? 2 : 1;
            mm += cplx ? 2 : 1;
        }
    }
    free(f->a);
    f->a = A;
    f->b = B;
    f->c = C;
    f->order = order;
    return GW_OK;
}

/* ------------------------------------------------------------------------ */

gw_status gwi_radfit_mimo_fit(size_t n, const double *omega, const double *added_mass,
                              const double *damping, const double *a_inf, unsigned dof_mask,
                              const gw_radfit_params *p, const gwi_mimo_opts *o,
                              gw_radfit_mimo **out)
{
    if (!omega || !added_mass || !damping || !p || !out)
        return GW_EINVAL;
    gw_radfit_params p_in;
    gw_status pst = gwi_radfit_params_in(&p_in, p);
    if (pst != GW_OK)
        return pst;
    p = &p_in;
    if (dof_mask == 0 || (dof_mask & ~GW_DOF_ALL))
        return GW_EINVAL;
    gwi_mimo_opts od;
    gwi_mimo_opts_init(&od);
    if (o)
        od = *o;
    if (!(od.diag_rel >= 0.0) || !(od.off_rel >= 0.0) || !isfinite(od.diag_rel) ||
        !isfinite(od.off_rel) ||
        (od.method != GW_RADFIT_PER_PAIR && od.method != GW_RADFIT_VECFIT) ||
        !(od.vf_kappa >= 0.0) || !isfinite(od.vf_kappa) ||
        !(od.vf_room > 0.0 && od.vf_room <= 1.0) || od.vf_kmode < 0 || od.vf_kmode > 2 ||
        od.vf_iter_max < 0 || od.vf_iter_max > 200 || od.vf_escalate < 0 || od.vf_escalate > 10)
        return GW_EINVAL;
    if (n < GW_HYDRO_MIN_POINTS)
        return GW_ESIZE;
    if (p->ainf_mode == GW_AINF_KNOWN && !a_inf) {
        gwi_radfit_log(p, GW_ESTATE, "mimo: GW_AINF_KNOWN but no A_inf matrix was given");
        return GW_ESTATE;
    }
    int act[6];
    int k = active_list(dof_mask, act);
    for (size_t q = 0; q < n; ++q) {
        if (!isfinite(omega[q]))
            return GW_ENONFINITE;
        if (!(omega[q] > 0.0) || (q > 0 && !(omega[q] > omega[q - 1])))
            return GW_EINVAL;
        for (int a = 0; a < k; ++a)
            for (int b = 0; b < k; ++b) {
                size_t e = q * 36 + (size_t)(act[a] * 6 + act[b]);
                if (!isfinite(added_mass[e]) || !isfinite(damping[e]))
                    return GW_ENONFINITE;
            }
    }
    if (a_inf)
        for (int a = 0; a < k; ++a)
            for (int b = 0; b < k; ++b)
                if (!isfinite(a_inf[act[a] * 6 + act[b]]))
                    return GW_ENONFINITE;
    /* validate the rest of p through the SISO checks on a throw-away call
       is not possible without data: done by the first pair fit below */
    double wlo = p->omega_min, whi = p->omega_max > 0.0 ? p->omega_max : INFINITY;
    if (!isfinite(wlo) || !(p->omega_max >= 0.0) || !isfinite(p->omega_max))
        return isfinite(wlo) && isfinite(p->omega_max) ? GW_EINVAL : GW_ENONFINITE;
    size_t m = 0, q0 = 0;
    for (size_t q = 0; q < n; ++q)
        if (omega[q] >= wlo && omega[q] <= whi) {
            if (m == 0)
                q0 = q;
            m++;
        }
    if (m < GW_HYDRO_MIN_POINTS) {
        gwi_radfit_log(p, GW_ESIZE, "mimo: %zu frequencies in the band [%g, %g] rad/s", m, wlo, whi);
        return GW_ESIZE;
    }
    gw_radfit_mimo *f = calloc(1, sizeof(*f));
    double *buf = malloc(sizeof(double) * 2 * n);
    unsigned char *keepbuf = calloc(21 * n, 1);
    if (!f || !buf || !keepbuf) {
        free(f);
        free(buf);
        free(keepbuf);
        return GW_ENOMEM;
    }
    f->mask = dof_mask;
    f->wlo = omega[q0];
    f->whi = omega[q0 + m - 1];
    const double *wb = omega + q0; /* band points (contiguous: omega increasing) */
    double *As = buf, *Bs = buf + n;
    gw_status st = GW_OK;

    /* symmetrised data, scales, asymmetry */
    double asym = 0.0, dmxs[21] = {0};
    int ai = 0, aj = 0;
    for (int a = 0; a < k && st == GW_OK; ++a)
        for (int b = a; b < k; ++b) {
            int i = act[a], j = act[b];
            gwi_mimo_pair *pp = &f->pair[gwi_pair_index(i, j)];
            double aref = a_inf ? 0.5 * (a_inf[i * 6 + j] + a_inf[j * 6 + i])
                                : 0.5 * (added_mass[(q0 + m - 1) * 36 + (size_t)(i * 6 + j)] +
                                         added_mass[(q0 + m - 1) * 36 + (size_t)(j * 6 + i)]);
            double mx = 0.0, dmx = 0.0;
            for (size_t q = q0; q < q0 + m; ++q) {
                double A1 = added_mass[q * 36 + (size_t)(i * 6 + j)], A2 = added_mass[q * 36 + (size_t)(j * 6 + i)];
                double B1 = damping[q * 36 + (size_t)(i * 6 + j)], B2 = damping[q * 36 + (size_t)(j * 6 + i)];
                double kr = 0.5 * (B1 + B2), ki = omega[q] * (0.5 * (A1 + A2) - aref);
                mx = fmax(mx, sqrt(kr * kr + ki * ki));
                dmx = fmax(dmx, hypot(B1 - B2, omega[q] * (A1 - A2)));
            }
            pp->scale = mx;
            pp->state = GWI_PAIR_FITTED; /* provisional */
            dmxs[gwi_pair_index(i, j)] = dmx;
            f->a_inf[i * 6 + j] = f->a_inf[j * 6 + i] = aref;
        }
    for (int i = 0; i < 6; ++i) {
        double sc = f->pair[gwi_pair_index(i, i)].scale;
        f->ds[i] = sc > 0.0 ? 1.0 / sqrt(sc) : 0.0;
    }
    f->coupling_scale = 1.0;
    for (int a = 0; a < k; ++a)
        for (int b = a + 1; b < k; ++b) {
            int i = act[a], j = act[b];
            double ref = sqrt(f->pair[gwi_pair_index(i, i)].scale * f->pair[gwi_pair_index(j, j)].scale);
            if (ref > 0.0 && 0.5 * dmxs[gwi_pair_index(i, j)] / ref > asym) {
                asym = 0.5 * dmxs[gwi_pair_index(i, j)] / ref;
                ai = i;
                aj = j;
            }
        }
    if (k > 1)
        gwi_radfit_log(p, GW_OK,
             "mimo: largest asymmetry max|K_ij - K_ji| / 2 sqrt(max|K_ii| max|K_jj|) = %.3g at "
             "(%d,%d) (the two triangles are averaged)", asym, ai + 1, aj + 1);
    /* negligible pairs */
    double dmax[2] = {0.0, 0.0};
    for (int a = 0; a < k; ++a)
        dmax[act[a] >= 3] = fmax(dmax[act[a] >= 3], f->pair[gwi_pair_index(act[a], act[a])].scale);
    for (int a = 0; a < k; ++a) {
        int i = act[a];
        gwi_mimo_pair *pp = &f->pair[gwi_pair_index(i, i)];
        if (!(pp->scale > od.diag_rel * dmax[i >= 3]) || pp->scale == 0.0) {
            pp->state = GWI_PAIR_DROPPED;
            gwi_radfit_log(p, GW_OK, "mimo: pair (%d,%d) dropped: max|K| = %.3g is %.2g of the largest %s diagonal",
                 i + 1, i + 1, pp->scale, dmax[i >= 3] > 0.0 ? pp->scale / dmax[i >= 3] : 0.0,
                 i >= 3 ? "rotation" : "translation");
        }
    }
    for (int a = 0; a < k; ++a)
        for (int b = a + 1; b < k; ++b) {
            int i = act[a], j = act[b];
            gwi_mimo_pair *pp = &f->pair[gwi_pair_index(i, j)];
            const gwi_mimo_pair *di = &f->pair[gwi_pair_index(i, i)], *dj = &f->pair[gwi_pair_index(j, j)];
            double ref = sqrt(di->scale * dj->scale);
            if (di->state == GWI_PAIR_DROPPED || dj->state == GWI_PAIR_DROPPED ||
                !(pp->scale > od.off_rel * ref)) {
                pp->state = GWI_PAIR_DROPPED;
                gwi_radfit_log(p, GW_OK, "mimo: pair (%d,%d) dropped: max|K| = %.3g is %.2g of sqrt(max|K_ii| max|K_jj|)%s",
                     i + 1, j + 1, pp->scale, ref > 0.0 ? pp->scale / ref : 0.0,
                     (di->state == GWI_PAIR_DROPPED || dj->state == GWI_PAIR_DROPPED) ? " (a diagonal is dropped)" : "");
            } else {
                gwi_radfit_log(p, GW_OK, "mimo: pair (%d,%d) kept: max|K| = %.3g is %.2g of sqrt(max|K_ii| max|K_jj|)",
                     i + 1, j + 1, pp->scale, pp->scale / ref);
            }
        }

    /* per-pair SISO fits (GW_RADFIT_PER_PAIR), or the shared-pole fit of
       each coupled group (GW_RADFIT_VECFIT, vecfit.c) */
    f->method = od.method;
    if (st == GW_OK && od.method == GW_RADFIT_VECFIT)
        st = vf_groups(f, p, n, omega, added_mass, damping, a_inf, q0, m, keepbuf, act, k, &od);
    else
    {
        for (int a = 0; a < k && st == GW_OK; ++a)
            for (int b = a; b < k && st == GW_OK; ++b) {
                int i = act[a], j = act[b];
                gwi_mimo_pair *pp = &f->pair[gwi_pair_index(i, j)];
                if (pp->state != GWI_PAIR_FITTED)
                    continue;
                for (size_t q = 0; q < n; ++q) {
                    As[q] = 0.5 * (added_mass[q * 36 + (size_t)(i * 6 + j)] + added_mass[q * 36 + (size_t)(j * 6 + i)]);
                    Bs[q] = 0.5 * (damping[q * 36 + (size_t)(i * 6 + j)] + damping[q * 36 + (size_t)(j * 6 + i)]);
                }
                {
                    double ma = 0.0, mb = 0.0;
                    for (size_t q = q0; q < q0 + m; ++q) {
                        ma += As[q];
                        mb += Bs[q];
                    }
                    ma /= (double)m;
                    mb /= (double)m;
                    pp->sst_a = pp->sst_b = 0.0;
                    for (size_t q = q0; q < q0 + m; ++q) {
                        pp->sst_a += (As[q] - ma) * (As[q] - ma);
                        pp->sst_b += (Bs[q] - mb) * (Bs[q] - mb);
                    }
                }
                gw_hydro *h = NULL;
                st = gw_hydro_create(n, omega, As, Bs, &h);
                if (st == GW_OK && a_inf)
                    st = gw_hydro_set_ainf(h, f->a_inf[i * 6 + j]);
                if (st != GW_OK) {
                    gw_hydro_free(h);
                    break;
                }
                gw_radfit_params pq = *p;
                /* the pair fits aim 10x closer to the data than r2_min: the MIMO
                   repair spends part of the misfit budget (coupled blocks such as
                   surge-pitch are nearly singular, so independent 1 % errors make
                   them indefinite) */
                pq.r2_min = 1.0 - 0.1 * (1.0 - p->r2_min);
                pair_log pl = {p, i, j};
                if (p->log) {
                    pq.log = pair_log_fn;
                    pq.log_user = &pl;
                }
                if (i != j)
                    pq.enforce_passivity = 0; /* Re K_ij < 0 is physical; MIMO check below */
                gwi_rf_opts ro = {i != j, 1, keepbuf + gwi_pair_index(i, j) * n};
                gw_radfit *g = NULL;
                int acc = 0;
                gw_status s2 = gwi_radfit_identify(h, &pq, &ro, &g, &acc);
                gw_hydro_free(h);
                if (s2 == GW_OK) {
                    s2 = gwi_mimo_pair_from_radfit(g, m, wb, pp);
                    pp->q = g->quality;
                    pp->accepted = acc;
                    f->a_inf[i * 6 + j] = f->a_inf[j * 6 + i] = g->a_inf;
                }
                gw_radfit_free(g);
                if (s2 == GW_ENOMEM || (s2 != GW_OK && s2 != GW_ENOCONV && s2 != GW_ESING &&
                                        s2 != GW_ESIZE)) {
                    st = s2; /* bad parameters or memory: the whole fit fails */
                    break;
                }
                if (s2 != GW_OK) {
                    if (i == j) {
                        gwi_radfit_log(p, s2, "mimo: diagonal pair (%d,%d) could not be fitted (%s)", i + 1,
                             j + 1, gw_strerror(s2));
                        st = s2;
                        break;
                    }
                    pp->state = GWI_PAIR_DROPPED;
                    gwi_radfit_log(p, s2, "mimo: WARNING coupling pair (%d,%d) could not be fitted (%s): dropped",
                         i + 1, j + 1, gw_strerror(s2));
                    continue;
                }
                for (size_t c = 0; c < pp->n; ++c)
                    pp->res0[c] = pp->res[c];
                if (i != j)
                    pp->q.passivity_margin = NAN; /* not a criterion for a coupling term */
                acc = pp->q.r2_added_mass >= p->r2_min && pp->q.r2_damping >= p->r2_min;
                pp->accepted = acc;
                if (!acc)
                    gwi_radfit_log(p, GW_ENOCONV,
                         "mimo: WARNING pair (%d,%d) does not reach R^2 >= %g: best stable%s fit kept, "
                         "order %zu, R2_A = %.4f, R2_B = %.4f",
                         i + 1, j + 1, p->r2_min, i == j && p->enforce_passivity ? ", passive" : "",
                         pp->n, pp->q.r2_added_mass, pp->q.r2_damping);
                else
                    gwi_radfit_log(p, GW_OK, "mimo: pair (%d,%d): order %zu, R2_A = %.5f, R2_B = %.5f", i + 1,
                         j + 1, pp->n, pp->q.r2_added_mass, pp->q.r2_damping);
            }

    }
    if (st == GW_OK && od.method == GW_RADFIT_PER_PAIR) {
        f->ngroups = 0;
        for (size_t pi = 0; pi < 21; ++pi)
            if (f->pair[pi].state == GWI_PAIR_FITTED)
                f->pair[pi].group = f->ngroups++;
    }

    /* MIMO passivity: check, repair (on the DOFs with a fitted diagonal:
       the others have zero rows) */
    f->fitmask = 0;
    for (int a = 0; a < k; ++a)
        if (f->pair[gwi_pair_index(act[a], act[a])].state == GWI_PAIR_FITTED)
            f->fitmask |= 1u << act[a];
    check c;
    if (st == GW_OK && f->fitmask == 0) {
        gwi_radfit_log(p, GW_ESING, "mimo: no diagonal pair has radiation: nothing to fit");
        st = GW_ESING;
    }
    if (st == GW_OK) {
        /* before any repair (the vecfit group trials may have repaired
           already: their fits are in res0) */
        for (size_t pi = 0; pi < 21; ++pi)
            for (size_t m2 = 0; m2 < GW_MAX_RAD_ORDER; ++m2) {
                double complex t2 = f->pair[pi].res[m2];
                f->pair[pi].res[m2] = f->pair[pi].res0[m2];
                f->pair[pi].res0[m2] = t2;
            }
        st = gwi_mimo_margin(f, &f->margin_before, NULL);
        for (size_t pi = 0; pi < 21; ++pi)
            for (size_t m2 = 0; m2 < GW_MAX_RAD_ORDER; ++m2) {
                double complex t2 = f->pair[pi].res[m2];
                f->pair[pi].res[m2] = f->pair[pi].res0[m2];
                f->pair[pi].res0[m2] = t2;
            }
    }
    if (st == GW_OK)
        st = mimo_check(f, 1, MIMO_DELTA, &c);
    if (st == GW_OK) {
        gwi_radfit_log(p, GW_OK, "mimo: MIMO passivity %s, scaled margin %.3g at w = %.4g rad/s",
             c.passive ? "holds" : "VIOLATED", c.margin, c.wmin);
        for (size_t v = 0; v < c.nv; ++v)
            if (c.v[v].lam < 0.0)
                gwi_radfit_log(p, GW_OK, "mimo: violation at w = %.4g rad/s: scaled lambda_min %.3g",
                               c.v[v].w, c.v[v].lam);
        if (!c.passive && p->enforce_passivity) {
            st = mimo_repair(f, p, n, omega, keepbuf, &c);
            f->repaired = 1;
            if (st == GW_ENOCONV)
                gwi_radfit_log(p, GW_ENOCONV, "mimo: the passivity repair did not converge (margin %.3g)",
                     c.margin);
        }
    }
    /* qualities before and after the repair, on the points each pair used */
    for (int a = 0; a < k && st == GW_OK; ++a)
        for (int b = a; b < k; ++b) {
            int i = act[a], j = act[b];
            gwi_mimo_pair *pp = &f->pair[gwi_pair_index(i, j)];
            if (pp->state != GWI_PAIR_FITTED)
                continue;
            pp->ainf_est = !(a_inf && p->ainf_mode != GW_AINF_ESTIMATE);
            double dr = 0.0, r0 = 0.0;
            for (size_t cc = 0; cc < pp->n; ++cc) {
                dr = fmax(dr, cabs(pp->res[cc] - pp->res0[cc]));
                r0 = fmax(r0, cabs(pp->res0[cc]));
            }
            pp->repaired = dr > 0.0;
            for (size_t q = 0; q < n; ++q) {
                As[q] = 0.5 * (added_mass[q * 36 + (size_t)(i * 6 + j)] + added_mass[q * 36 + (size_t)(j * 6 + i)]);
                Bs[q] = 0.5 * (damping[q * 36 + (size_t)(i * 6 + j)] + damping[q * 36 + (size_t)(j * 6 + i)]);
            }
            const unsigned char *kp = keepbuf + gwi_pair_index(i, j) * n;
            double r2a, r2b, r2a0, r2b0;
            pair_r2(pp, f->a_inf[i * 6 + j], n, omega, kp, As, Bs, &r2a, &r2b);
            gwi_mimo_pair p0 = *pp;
            memcpy(p0.res, pp->res0, sizeof(p0.res));
            pair_r2(&p0, f->a_inf[i * 6 + j], n, omega, kp, As, Bs, &r2a0, &r2b0);
            pp->r2a0 = r2a0;
            pp->r2b0 = r2b0;
            pp->change = 0.0;
            pp->error = 0.0;
            for (size_t q = 0; q < n; ++q) {
                if (!kp[q])
                    continue;
                double complex kv = pair_eval(pp, I * omega[q]), k0 = pair_eval(&p0, I * omega[q]);
                double complex kd = Bs[q] + I * omega[q] * (As[q] - f->a_inf[i * 6 + j]);
                pp->change = fmax(pp->change, cabs(kv - k0) / pp->scale);
                pp->error = fmax(pp->error, cabs(kv - kd) / pp->scale);
            }
            pp->q.r2_added_mass = r2a;
            pp->q.r2_damping = r2b;
            if (pp->repaired)
                gwi_radfit_log(p, GW_OK,
                     "mimo: pair (%d,%d) repaired: residues moved %.2g relative, K moved %.2g of max|K|; "
                     "R2_A %.5f -> %.5f, R2_B %.5f -> %.5f",
                     i + 1, j + 1, r0 > 0.0 ? dr / r0 : 0.0, pp->change, r2a0, r2a, r2b0, r2b);
            if (i == j && (pp->repaired || f->method == GW_RADFIT_VECFIT)) {
                /* SISO margin of the (repaired) diagonal term */
                double mn = INFINITY, mk = 0.0;
                double wa = 0.01 * f->wlo, wbb = 100.0 * f->whi;
                for (int g = 0; g <= 600; ++g) {
                    double ww = wa * pow(wbb / wa, g / 600.0);
                    double complex kv = pair_eval(pp, I * ww);
                    mn = fmin(mn, creal(kv));
                    mk = fmax(mk, cabs(kv));
                }
                pp->q.passivity_margin = mk > 0.0 ? mn / mk : 0.0;
            }
        }
    if (st == GW_OK)
        st = gwi_mimo_margin(f, &f->margin, NULL);
    if (st == GW_OK)
        st = od.method == GW_RADFIT_VECFIT ? stack_groups(f) : stack(f);
    free(buf);
    free(keepbuf);
    if (st != GW_OK) {
        gw_radfit_mimo_free(f);
        return st;
    }
    size_t nfit = 0, ndrop = 0;
    for (size_t pi = 0; pi < 21; ++pi) {
        nfit += f->pair[pi].state == GWI_PAIR_FITTED;
        ndrop += f->pair[pi].state == GWI_PAIR_DROPPED;
    }
    gwi_radfit_log(p, GW_OK, "mimo: %zu pairs fitted, %zu dropped, %zu states, margin %.3g", nfit, ndrop,
         f->order, f->margin);
    *out = f;
    return GW_OK;
}

/* ------------------------------------------------------------------------ */
/* public accessors                                                          */

gw_status gw_radfit_mimo_radiation(const gw_radfit_mimo *f, gw_radiation_mimo *view)
{
    if (!f || !view)
        return GW_EINVAL;
    if (view->struct_size < sizeof(gw_radiation_mimo))
        return GW_EINVAL;
    view->struct_size = sizeof(gw_radiation_mimo);
    view->order = f->order;
    view->a = f->a;
    view->b = f->b;
    view->c = f->c;
    return GW_OK;
}

gw_status gw_radfit_mimo_eval(const gw_radfit_mimo *f, double omega, double re[36], double im[36])
{
    if (!f || !re || !im)
        return GW_EINVAL;
    if (!isfinite(omega))
        return GW_ENONFINITE;
    double complex K[36];
    for (int i = 0; i < 6; ++i)
        for (int j = i; j < 6; ++j) {
            const gwi_mimo_pair *pp = &f->pair[gwi_pair_index(i, j)];
            double complex v = 0.0;
            if (pp->state == GWI_PAIR_FITTED) {
                for (size_t m = 0; m < pp->n; ++m)
                    if (pp->pole[m] == I * omega)
                        return GW_ENONFINITE;
                v = pair_eval(pp, I * omega);
            }
            K[i * 6 + j] = K[j * 6 + i] = v;
        }
    for (int e = 0; e < 36; ++e) {
        if (!isfinite(creal(K[e])) || !isfinite(cimag(K[e])))
            return GW_ENONFINITE;
    }
    for (int e = 0; e < 36; ++e) {
        re[e] = creal(K[e]);
        im[e] = cimag(K[e]);
    }
    return GW_OK;
}

gw_status gw_radfit_mimo_pair_quality(const gw_radfit_mimo *f, int dof_i, int dof_j,
                                      gw_radfit_quality *q)
{
    if (!f || !q || dof_i < 1 || dof_i > 6 || dof_j < 1 || dof_j > 6 || gwi_struct_out_check(q) != GW_OK)
        return GW_EINVAL;
    const gwi_mimo_pair *pp = &f->pair[gwi_pair_index(dof_i - 1, dof_j - 1)];
    if (pp->state != GWI_PAIR_FITTED)
        return GW_ESTATE;
    gw_radfit_quality out = pp->q;
    double mx = -INFINITY;
    for (size_t m = 0; m < pp->n; ++m)
        mx = fmax(mx, creal(pp->pole[m]));
    out.max_pole_real = mx;
    out.struct_size = sizeof out;
    return gwi_struct_out(q, &out, sizeof out);
}

gw_status gw_radfit_mimo_margin(const gw_radfit_mimo *f, double *margin)
{
    if (!f || !margin)
        return GW_EINVAL;
    *margin = f->margin;
    return GW_OK;
}

gw_status gw_radfit_mimo_ainf(const gw_radfit_mimo *f, double a_inf[36])
{
    if (!f || !a_inf)
        return GW_EINVAL;
    memcpy(a_inf, f->a_inf, sizeof(f->a_inf));
    return GW_OK;
}

gw_status gw_radfit_mimo_get_quality(const gw_radfit_mimo *f, gw_radfit_mimo_quality *q)
{
    if (!f || !q || gwi_struct_out_check(q) != GW_OK)
        return GW_EINVAL;
    gw_radfit_mimo_quality o;
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    o.method = f->method;
    o.states = f->order;
    o.pole_sets = f->ngroups;
    o.repaired = 0;
    o.margin_before = f->margin_before;
    o.margin = f->margin;
    for (size_t pi = 0; pi < 21; ++pi) {
        const gwi_mimo_pair *pp = &f->pair[pi];
        if (pp->state != GWI_PAIR_FITTED)
            continue;
        int i = 0, j = 0;
        pair_dofs(pi, &i, &j);
        o.ainf_estimated |= pp->ainf_est;
        o.repaired |= pp->repaired;
        o.repair_change_max = fmax(o.repair_change_max, pp->change);
        if (i == j)
            o.error_max_diagonal = fmax(o.error_max_diagonal, pp->error);
    }
    return gwi_struct_out(q, &o, sizeof o);
}

gw_status gw_radfit_mimo_get_pair_report(const gw_radfit_mimo *f, int dof_i, int dof_j,
                                         gw_radfit_mimo_pair_report *r)
{
    if (!f || !r || dof_i < 1 || dof_i > 6 || dof_j < 1 || dof_j > 6 || gwi_struct_out_check(r) != GW_OK)
        return GW_EINVAL;
    const gwi_mimo_pair *pp = &f->pair[gwi_pair_index(dof_i - 1, dof_j - 1)];
    if (pp->state != GWI_PAIR_FITTED)
        return GW_ESTATE;
    gw_radfit_mimo_pair_report o;
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    o.order = pp->n;
    o.pole_set = pp->group;
    o.r2_added_mass_fit = pp->r2a0;
    o.r2_damping_fit = pp->r2b0;
    o.r2_added_mass = pp->q.r2_added_mass;
    o.r2_damping = pp->q.r2_damping;
    o.repair_change = pp->change;
    o.error = pp->error;
    o.scale = pp->scale;
    o.ainf_estimated = pp->ainf_est;
    return gwi_struct_out(r, &o, sizeof o);
}

void gw_radfit_mimo_free(gw_radfit_mimo *f)
{
    if (!f)
        return;
    free(f->a);
    free(f);
}
