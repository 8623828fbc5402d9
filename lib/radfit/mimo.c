/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * MIMO radiation of one body (docs/radfit.md "MIMO radiation of one
 * body"): every significant pair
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
 * copies (v_j -> mu_i and v_i -> mu_j); GW_RADFIT_VECFIT realises its
 * groups minimally instead (mimo_rank.c).
 *
 * Files: this one holds the fit's stages (arguments and band -> scales ->
 * dropped pairs -> pair fits -> passivity -> qualities -> realisation) and
 * the accessors; mimo_check.c the passivity check, mimo_repair.c the
 * residue repair, mimo_vf.c the shared-pole groups of GW_RADFIT_VECFIT;
 * mimo_impl.h what they share.
 */
#include "radfit/mimo_impl.h"
#include "common/gw_internal.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

#define VF_TAIL 7u             /* GW_RADFIT_VECFIT: asymptote matching, both ends, chosen per group (gwi_mimo_opts.vf_tail) */
#define VF_KAPPA 0.0           /* GW_RADFIT_VECFIT: weight of the uniform-K misfit */
#define VF_KMODE 2             /* GW_RADFIT_VECFIT: both weightings per group, the better after repair (gwi_mimo_opts.vf_kmode) */
#define VF_R2_ROOM 0.3         /* GW_RADFIT_VECFIT groups aim R^2 >= 1 - VF_R2_ROOM (1 - r2_min) */
#define VF_RANK_TOL 0.025      /* GW_RADFIT_VECFIT: the smallest peak contribution (of max|K_ii|)
                                  of a Takagi term the rank reduction may drop
                                  (gwi_mimo_opts.vf_rank_tol; 0: none; < 0: per column) */
#define VF_RANK_LAWSON 0       /* GW_RADFIT_VECFIT: Lawson steps of the scalar refit */
#define VF_RANK_GN 15          /* GW_RADFIT_VECFIT: Gauss-Newton steps of the reduction's polish */
#define VF_RANK_POLISH_LAWSON 3 /* GW_RADFIT_VECFIT: Lawson steps of the reduction's polish */
#define VF_CHOICE 1            /* GW_RADFIT_VECFIT: a group's variant chosen by the mean of its
                                  pairs' errors (gwi_mimo_opts.vf_choice; 0: the largest) */
#define VF_WEAK_REL 0.1        /* GW_RADFIT_VECFIT: couplings below this x sqrt(max|K_ii| max|K_jj|)
                                  count in the choice in proportion (gwi_mimo_opts.vf_weak_rel) */
#define VF_LAWSON 20           /* GW_RADFIT_VECFIT: Lawson steps of the minimax residue
                                  candidates (gwi_mimo_opts.vf_lawson; 0: none) */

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
    o->vf_lawson = VF_LAWSON;
    o->vf_lawson_order = 0;
    o->vf_choice = VF_CHOICE;
    o->vf_weak_rel = VF_WEAK_REL;
    o->vf_weak_fit = 0;
    for (int k = 0; k < 4; ++k) {
        o->vf_aug[k] = 0;
        o->vf_aug_set[k] = 0u;
    }
    o->vf_rank_tol = VF_RANK_TOL;
    o->vf_rank_lawson = VF_RANK_LAWSON;
    o->vf_rank_gn = VF_RANK_GN;
    o->vf_rank_polish_lawson = VF_RANK_POLISH_LAWSON;
}



/* The pair fits aim at the internal target 1 - 0.1 (1 - r2_min) (see the
   call): a pair fit that misses it is not a miss of the caller's r2_min,
   which the caller's own check below reports (WARNING) when it is. The
   inner messages say which target they mean and are informational. */
void gwi_mimo_pair_log_fn(void *user, gw_status s, const char *msg)
{
    const gwi_mimo_pair_log *pl = user;
    if (s == GW_ENOCONV)
        gwi_radfit_log(pl->p, GW_OK,
                       "mimo pair (%d,%d), internal target R^2 >= %g (10x closer than r2_min %g, "
                       "a margin for the MIMO passivity repair; not a miss of r2_min): %s",
                       pl->i + 1, pl->j + 1, 1.0 - 0.1 * (1.0 - pl->p->r2_min), pl->p->r2_min, msg);
    else
        gwi_radfit_log(pl->p, s, "mimo pair (%d,%d): %s", pl->i + 1, pl->j + 1, msg);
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
        gwi_mimo_pair_dofs(pi, &i, &j);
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
    gwi_mimo_take(f, A, B, C, order);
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
        gwi_mimo_basis_k(pp, w[i], phi);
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
        gwi_mimo_theta_set(pp, rhs);
    free(M);
    free(rhs);
    free(jp);
    return info == 0 ? GW_OK : GW_ESING;
}

/* R^2 of A and B of pair pp against the data on the band points */
void gwi_mimo_pair_r2(const gwi_mimo_pair *pp, double ainf, size_t nall, const double *w,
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
        double complex kv = gwi_mimo_pair_eval(pp, I * w[i]);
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

/* One MIMO fit's inputs and work buffers, shared by its stages (band ->
   scale -> drop -> pair fits -> passivity -> qualities -> build). */
typedef struct mimo_job {
    size_t n;
    const double *omega, *added_mass, *damping, *a_inf;
    const gw_radfit_params *p;
    const gwi_mimo_opts *od;
    int act[6], k;     /* active DOFs */
    size_t q0, m;      /* band: omega[q0 .. q0 + m - 1] */
    gw_radfit_mimo *f;
    double *As, *Bs;   /* one pair's symmetrised data (n each) */
    unsigned char *keepbuf; /* points used by each pair (21 x n) */
} mimo_job;

/* symmetrised data of pair (i, j) into As, Bs (all n points) */
static void mimo_sym(const mimo_job *J, int i, int j)
{
    for (size_t q = 0; q < J->n; ++q) {
        J->As[q] = 0.5 * (J->added_mass[q * 36 + (size_t)(i * 6 + j)] + J->added_mass[q * 36 + (size_t)(j * 6 + i)]);
        J->Bs[q] = 0.5 * (J->damping[q * 36 + (size_t)(i * 6 + j)] + J->damping[q * 36 + (size_t)(j * 6 + i)]);
    }
}

/* arguments and options; finite, increasing data; the band -> q0, m */
static gw_status mimo_band(mimo_job *J, unsigned dof_mask)
{
    const gw_radfit_params *p = J->p;
    const gwi_mimo_opts *od = J->od;
    size_t n = J->n;
    const double *omega = J->omega;
    if (dof_mask == 0 || (dof_mask & ~GW_DOF_ALL))
        return GW_EINVAL;
    if (!(od->diag_rel >= 0.0) || !(od->off_rel >= 0.0) || !isfinite(od->diag_rel) ||
        !isfinite(od->off_rel) ||
        (od->method != GW_RADFIT_PER_PAIR && od->method != GW_RADFIT_VECFIT) ||
        !(od->vf_kappa >= 0.0) || !isfinite(od->vf_kappa) ||
        !(od->vf_room > 0.0 && od->vf_room <= 1.0) || od->vf_kmode < 0 || od->vf_kmode > 2 ||
        od->vf_iter_max < 0 || od->vf_iter_max > 200 || od->vf_escalate < 0 || od->vf_escalate > 10 ||
        od->vf_lawson < 0 || od->vf_lawson > 100 || od->vf_lawson_order < 0 ||
        od->vf_lawson_order > 1 || !isfinite(od->vf_rank_tol) || od->vf_rank_lawson < 0 ||
        od->vf_rank_lawson > 100 || od->vf_rank_gn < 0 || od->vf_rank_gn > 100 ||
        od->vf_rank_polish_lawson < 0 || od->vf_rank_polish_lawson > 100)
        return GW_EINVAL;
    if (n < GW_HYDRO_MIN_POINTS)
        return GW_ESIZE;
    if (p->ainf_mode == GW_AINF_KNOWN && !J->a_inf) {
        gwi_radfit_log(p, GW_ESTATE, "mimo: GW_AINF_KNOWN but no A_inf matrix was given");
        return GW_ESTATE;
    }
    const int *act = J->act;
    int k = J->k = gwi_mimo_active(dof_mask, J->act);
    for (size_t q = 0; q < n; ++q) {
        if (!isfinite(omega[q]))
            return GW_ENONFINITE;
        if (!(omega[q] > 0.0) || (q > 0 && !(omega[q] > omega[q - 1])))
            return GW_EINVAL;
        for (int a = 0; a < k; ++a)
            for (int b = 0; b < k; ++b) {
                size_t e = q * 36 + (size_t)(act[a] * 6 + act[b]);
                if (!isfinite(J->added_mass[e]) || !isfinite(J->damping[e]))
                    return GW_ENONFINITE;
            }
    }
    if (J->a_inf)
        for (int a = 0; a < k; ++a)
            for (int b = 0; b < k; ++b)
                if (!isfinite(J->a_inf[act[a] * 6 + act[b]]))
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
    J->q0 = q0;
    J->m = m;
    return GW_OK;
}

/* symmetrised data's scales (max|K| per pair, the diagonal scaling D), A_inf
   reference, largest asymmetry (logged) */
static void mimo_scale(mimo_job *J)
{
    gw_radfit_mimo *f = J->f;
    const int *act = J->act;
    int k = J->k;
    size_t q0 = J->q0, m = J->m;
    const double *omega = J->omega, *added_mass = J->added_mass, *damping = J->damping, *a_inf = J->a_inf;
    double asym = 0.0, dmxs[21] = {0};
    int ai = 0, aj = 0;
    for (int a = 0; a < k; ++a)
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
        gwi_radfit_log(J->p, GW_OK,
             "mimo: largest asymmetry max|K_ij - K_ji| / 2 sqrt(max|K_ii| max|K_jj|) = %.3g at "
             "(%d,%d) (the two triangles are averaged)", asym, ai + 1, aj + 1);
}

/* negligible pairs dropped by the relative thresholds (logged) */
static void mimo_drop(mimo_job *J)
{
    gw_radfit_mimo *f = J->f;
    const gw_radfit_params *p = J->p;
    const gwi_mimo_opts *od = J->od;
    const int *act = J->act;
    int k = J->k;
    double dmax[2] = {0.0, 0.0};
    for (int a = 0; a < k; ++a)
        dmax[act[a] >= 3] = fmax(dmax[act[a] >= 3], f->pair[gwi_pair_index(act[a], act[a])].scale);
    for (int a = 0; a < k; ++a) {
        int i = act[a];
        gwi_mimo_pair *pp = &f->pair[gwi_pair_index(i, i)];
        if (!(pp->scale > od->diag_rel * dmax[i >= 3]) || pp->scale == 0.0) {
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
                !(pp->scale > od->off_rel * ref)) {
                pp->state = GWI_PAIR_DROPPED;
                gwi_radfit_log(p, GW_OK, "mimo: pair (%d,%d) dropped: max|K| = %.3g is %.2g of sqrt(max|K_ii| max|K_jj|)%s",
                     i + 1, j + 1, pp->scale, ref > 0.0 ? pp->scale / ref : 0.0,
                     (di->state == GWI_PAIR_DROPPED || dj->state == GWI_PAIR_DROPPED) ? " (a diagonal is dropped)" : "");
            } else {
                gwi_radfit_log(p, GW_OK, "mimo: pair (%d,%d) kept: max|K| = %.3g is %.2g of sqrt(max|K_ii| max|K_jj|)",
                     i + 1, j + 1, pp->scale, pp->scale / ref);
            }
        }
}

/* GW_RADFIT_PER_PAIR: the SISO fit (order search inside gwi_radfit_identify)
   of pair (i, j). GW_OK also when a coupling pair is dropped; a failure
   returned fails the whole fit. */
static gw_status mimo_fit_pair(mimo_job *J, int i, int j)
{
    gw_radfit_mimo *f = J->f;
    const gw_radfit_params *p = J->p;
    size_t n = J->n, q0 = J->q0, m = J->m;
    double *As = J->As, *Bs = J->Bs;
    gwi_mimo_pair *pp = &f->pair[gwi_pair_index(i, j)];
    gw_status st;
    mimo_sym(J, i, j);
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
    st = gw_hydro_create(n, J->omega, As, Bs, &h);
    if (st == GW_OK && J->a_inf)
        st = gw_hydro_set_ainf(h, f->a_inf[i * 6 + j]);
    if (st != GW_OK) {
        gw_hydro_free(h);
        return st;
    }
    gw_radfit_params pq = *p;
    /* the pair fits aim 10x closer to the data than r2_min: the MIMO
       repair spends part of the misfit budget (coupled blocks such as
       surge-pitch are nearly singular, so independent 1 % errors make
       them indefinite) */
    pq.r2_min = 1.0 - 0.1 * (1.0 - p->r2_min);
    gwi_mimo_pair_log pl = {p, i, j};
    if (p->log) {
        pq.log = gwi_mimo_pair_log_fn;
        pq.log_user = &pl;
    }
    if (i != j)
        pq.enforce_passivity = 0; /* Re K_ij < 0 is physical; MIMO check below */
    gwi_rf_opts ro = {i != j, 1, J->keepbuf + gwi_pair_index(i, j) * n};
    gw_radfit *g = NULL;
    int acc = 0;
    gw_status s2 = gwi_radfit_identify(h, &pq, &ro, &g, &acc);
    gw_hydro_free(h);
    if (s2 == GW_OK) {
        s2 = gwi_mimo_pair_from_radfit(g, m, J->omega + q0, pp);
        pp->q = g->quality;
        pp->accepted = acc;
        f->a_inf[i * 6 + j] = f->a_inf[j * 6 + i] = g->a_inf;
    }
    gw_radfit_free(g);
    if (s2 == GW_ENOMEM || (s2 != GW_OK && s2 != GW_ENOCONV && s2 != GW_ESING &&
                            s2 != GW_ESIZE))
        return s2; /* bad parameters or memory: the whole fit fails */
    if (s2 != GW_OK) {
        if (i == j) {
            gwi_radfit_log(p, s2, "mimo: diagonal pair (%d,%d) could not be fitted (%s)", i + 1,
                 j + 1, gw_strerror(s2));
            return s2;
        }
        pp->state = GWI_PAIR_DROPPED;
        gwi_radfit_log(p, s2, "mimo: WARNING coupling pair (%d,%d) could not be fitted (%s): dropped",
             i + 1, j + 1, gw_strerror(s2));
        return GW_OK;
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
    return GW_OK;
}

/* per-pair SISO fits (GW_RADFIT_PER_PAIR), or the shared-pole fit of each
   coupled group (GW_RADFIT_VECFIT, vecfit.c) */
static gw_status mimo_fit_pairs(mimo_job *J)
{
    gw_radfit_mimo *f = J->f;
    gw_status st = GW_OK;
    f->method = J->od->method;
    if (J->od->method == GW_RADFIT_VECFIT)
        return gwi_mimo_vf_groups(f, J->p, J->n, J->omega, J->added_mass, J->damping, J->a_inf, J->q0, J->m,
                         J->keepbuf, J->act, J->k, J->od);
    for (int a = 0; a < J->k && st == GW_OK; ++a)
        for (int b = a; b < J->k && st == GW_OK; ++b) {
            int i = J->act[a], j = J->act[b];
            if (f->pair[gwi_pair_index(i, j)].state != GWI_PAIR_FITTED)
                continue;
            st = mimo_fit_pair(J, i, j);
        }
    if (st == GW_OK) {
        f->ngroups = 0;
        for (size_t pi = 0; pi < 21; ++pi)
            if (f->pair[pi].state == GWI_PAIR_FITTED)
                f->pair[pi].group = f->ngroups++;
    }
    return st;
}

/* swap the current and the pre-repair residues of every pair */
static void mimo_swap_res(gw_radfit_mimo *f)
{
    for (size_t pi = 0; pi < 21; ++pi)
        for (size_t m2 = 0; m2 < GW_MAX_RAD_ORDER; ++m2) {
            double complex t2 = f->pair[pi].res[m2];
            f->pair[pi].res[m2] = f->pair[pi].res0[m2];
            f->pair[pi].res0[m2] = t2;
        }
}

/* MIMO passivity: check, repair (on the DOFs with a fitted diagonal: the
   others have zero rows) */
static gw_status mimo_passivity(mimo_job *J)
{
    gw_radfit_mimo *f = J->f;
    const gw_radfit_params *p = J->p;
    gw_status st;
    f->fitmask = 0;
    for (int a = 0; a < J->k; ++a)
        if (f->pair[gwi_pair_index(J->act[a], J->act[a])].state == GWI_PAIR_FITTED)
            f->fitmask |= 1u << J->act[a];
    gwi_mimo_chk c;
    if (f->fitmask == 0) {
        gwi_radfit_log(p, GW_ESING, "mimo: no diagonal pair has radiation: nothing to fit");
        return GW_ESING;
    }
    /* before any repair (the vecfit group trials may have repaired
       already: their fits are in res0) */
    mimo_swap_res(f);
    st = gwi_mimo_margin(f, &f->margin_before, NULL);
    mimo_swap_res(f);
    GWI_TRY(st);
    GWI_TRY(gwi_mimo_check(f, 1, MIMO_DELTA, &c));
    gwi_radfit_log(p, GW_OK, "mimo: MIMO passivity %s, scaled margin %.3g at w = %.4g rad/s",
         c.passive ? "holds" : "VIOLATED", c.margin, c.wmin);
    for (size_t v = 0; v < c.nv; ++v)
        if (c.v[v].lam < 0.0)
            gwi_radfit_log(p, GW_OK, "mimo: violation at w = %.4g rad/s: scaled lambda_min %.3g",
                           c.v[v].w, c.v[v].lam);
    if (!c.passive && p->enforce_passivity) {
        st = gwi_mimo_repair(f, p, J->n, J->omega, J->keepbuf, &c);
        f->repaired = 1;
        if (st == GW_ENOCONV)
            gwi_radfit_log(p, GW_ENOCONV, "mimo: the passivity repair did not converge (margin %.3g)",
                 c.margin);
        return st;
    }
    return GW_OK;
}

/* qualities of pair (i, j) before and after the repair, on the points it used */
static void mimo_pair_quality(mimo_job *J, int i, int j)
{
    gw_radfit_mimo *f = J->f;
    const gw_radfit_params *p = J->p;
    size_t n = J->n;
    const double *omega = J->omega;
    double *As = J->As, *Bs = J->Bs;
    gwi_mimo_pair *pp = &f->pair[gwi_pair_index(i, j)];
    pp->ainf_est = !(J->a_inf && p->ainf_mode != GW_AINF_ESTIMATE);
    double dr = 0.0, r0 = 0.0;
    for (size_t cc = 0; cc < pp->n; ++cc) {
        dr = fmax(dr, cabs(pp->res[cc] - pp->res0[cc]));
        r0 = fmax(r0, cabs(pp->res0[cc]));
    }
    pp->repaired = dr > 0.0;
    mimo_sym(J, i, j);
    const unsigned char *kp = J->keepbuf + gwi_pair_index(i, j) * n;
    double r2a, r2b, r2a0, r2b0;
    gwi_mimo_pair_r2(pp, f->a_inf[i * 6 + j], n, omega, kp, As, Bs, &r2a, &r2b);
    gwi_mimo_pair p0 = *pp;
    memcpy(p0.res, pp->res0, sizeof(p0.res));
    gwi_mimo_pair_r2(&p0, f->a_inf[i * 6 + j], n, omega, kp, As, Bs, &r2a0, &r2b0);
    pp->r2a0 = r2a0;
    pp->r2b0 = r2b0;
    pp->change = 0.0;
    pp->error = 0.0;
    for (size_t q = 0; q < n; ++q) {
        if (!kp[q])
            continue;
        double complex kv = gwi_mimo_pair_eval(pp, I * omega[q]), k0 = gwi_mimo_pair_eval(&p0, I * omega[q]);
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
            double complex kv = gwi_mimo_pair_eval(pp, I * ww);
            mn = fmin(mn, creal(kv));
            mk = fmax(mk, cabs(kv));
        }
        pp->q.passivity_margin = mk > 0.0 ? mn / mk : 0.0;
    }
}

/* qualities, final margin, the stacked state space */
static gw_status mimo_build(mimo_job *J)
{
    gw_radfit_mimo *f = J->f;
    for (int a = 0; a < J->k; ++a)
        for (int b = a; b < J->k; ++b) {
            int i = J->act[a], j = J->act[b];
            if (f->pair[gwi_pair_index(i, j)].state == GWI_PAIR_FITTED)
                mimo_pair_quality(J, i, j);
        }
    GWI_TRY(gwi_mimo_margin(f, &f->margin, NULL));
    if (J->od->method != GW_RADFIT_VECFIT)
        return stack(f);
    return J->od->vf_rank_tol >= 0.0 ? gwi_mimo_stack_gilbert(f) : gwi_mimo_stack_groups(f);
}

gw_status gwi_radfit_mimo_fit(size_t n, const double *omega, const double *added_mass,
                              const double *damping, const double *a_inf, unsigned dof_mask,
                              const gw_radfit_params *p, const gwi_mimo_opts *o,
                              gw_radfit_mimo **out)
{
    if (!omega || !added_mass || !damping || !p || !out)
        return GW_EINVAL;
    gw_radfit_params p_in;
    GWI_TRY(gwi_radfit_params_in(&p_in, p));
    p = &p_in;
    if (dof_mask == 0 || (dof_mask & ~GW_DOF_ALL))
        return GW_EINVAL;
    gwi_mimo_opts od;
    gwi_mimo_opts_init(&od);
    if (o)
        od = *o;
    mimo_job J = {.n = n, .omega = omega, .added_mass = added_mass, .damping = damping,
                  .a_inf = a_inf, .p = p, .od = &od};
    GWI_TRY(mimo_band(&J, dof_mask));
    gw_radfit_mimo *f = calloc(1, sizeof(*f));
    double *buf = malloc(sizeof(double) * 2 * n);
    unsigned char *keepbuf = calloc(21 * n, 1);
    gw_status st = GW_OK;
    if (!f || !buf || !keepbuf)
        GWI_FAIL_GOTO(st, GW_ENOMEM);
    f->mask = dof_mask;
    f->wlo = omega[J.q0];
    f->whi = omega[J.q0 + J.m - 1];
    J.f = f;
    J.As = buf;
    J.Bs = buf + n;
    J.keepbuf = keepbuf;
    mimo_scale(&J);
    mimo_drop(&J);
    GWI_CHECK(st, mimo_fit_pairs(&J));
    GWI_CHECK(st, mimo_passivity(&J));
    GWI_CHECK(st, mimo_build(&J));
    size_t nfit = 0, ndrop = 0;
    for (size_t pi = 0; pi < 21; ++pi) {
        nfit += f->pair[pi].state == GWI_PAIR_FITTED;
        ndrop += f->pair[pi].state == GWI_PAIR_DROPPED;
    }
    gwi_radfit_log(p, GW_OK, "mimo: %zu pairs fitted, %zu dropped, %zu states, margin %.3g", nfit, ndrop,
         f->order, f->margin);
    *out = f;
    f = NULL;
done:
    free(buf);
    free(keepbuf);
    if (f)
        gw_radfit_mimo_free(f);
    return st;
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
                v = gwi_mimo_pair_eval(pp, I * omega);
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
    if (!f || !q || gwi_struct_out_check(q) != GW_OK)
        return GW_EINVAL;
    if (dof_i < 1 || dof_i > 6 || dof_j < 1 || dof_j > 6)
        return GW_ESIZE; /* an index out of range (the getter grammar, issue 27) */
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
        gwi_mimo_pair_dofs(pi, &i, &j);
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
    if (!f || !r || gwi_struct_out_check(r) != GW_OK)
        return GW_EINVAL;
    if (dof_i < 1 || dof_i > 6 || dof_j < 1 || dof_j > 6)
        return GW_ESIZE; /* an index out of range (the getter grammar, issue 27) */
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
