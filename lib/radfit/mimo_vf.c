/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * GW_RADFIT_VECFIT for a MIMO model (split from mimo.c): one pole set per
 * coupled group of DOFs (the connected components of the kept couplings),
 * fitted by vecfit.c, and the grouped realisation.
 */
#include "radfit/mimo_impl.h"
#include "common/gw_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

#define VF_NCAND 8        /* rank reduction: fitted variants kept per group */
#define VF_RANK_LADDER 16 /* rank reduction: tolerances tried per variant, at most */
#define VF_CHANGE_OK 0.01 /* a variant whose repair moves no pair by more than this (of its max|K|) is preferred (issue 24) */

/* every group's fitted variants (before their repair), for the rank
   reduction (vf_rank_pass) */
typedef struct vf_cands {
    size_t n[6];
    gwi_mimo_pair p[6][VF_NCAND][21];
    double err[6][VF_NCAND]; /* largest error after the variant's own repair */
    double chg[6][VF_NCAND]; /* largest change of that repair */
} vf_cands;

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
        gwi_mimo_pair_dofs(pis[e], &i, &j);
        pp->n = vo->n;
        memcpy(pp->pole, vo->pole, sizeof(pp->pole));
        memcpy(pp->res, vo->res[e], sizeof(pp->res));
        memcpy(pp->res0, vo->res[e], sizeof(pp->res0));
        pp->group = group;
        pp->ainf_fit = vo->ainf[e];
        pp->tail = in->tail; /* (vf_rank_pass clears it where the matching was a choice) */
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

/* weight of pair (i, j) in the group fit's choices: 1 for a diagonal pair
   and a coupling with max|K_ij| >= rel sqrt(max|K_ii| max|K_jj|); a weaker
   coupling max|K_ij| / (rel sqrt(max|K_ii| max|K_jj|)): its error relative
   to its own max|K| is weighted by its size in the matrix (rel <= 0: 1) */
static double vf_weak_weight(const gw_radfit_mimo *f, int i, int j, double rel)
{
    if (i == j || !(rel > 0.0))
        return 1.0;
    double ref = rel * sqrt(f->pair[gwi_pair_index(i, i)].scale * f->pair[gwi_pair_index(j, j)].scale);
    double s = f->pair[gwi_pair_index(i, j)].scale;
    return s >= ref || !(ref > 0.0) ? 1.0 : s / ref;
}

static double best_ainf(const gwi_mimo_pair *best, size_t pi, double dflt)
{
    return isfinite(best[pi].ainf_fit) ? best[pi].ainf_fit : dflt;
}

/* the group's pairs pis against the data (sym: symmetrised A, B per pair)
   on their points, each relative to its max|K|: *err the variant's measure
   (choice 0: the largest of the pairs' errors; 1: their mean), each
   pair's error times its weak-coupling weight vf_weak_weight(weak); *emax
   the largest error (unweighted); *chg the largest repair change (res
   against res0) */
static void vf_trial_measure(const gw_radfit_mimo *f, const gw_radfit_params *p, size_t n,
                             const double *omega, const double *sym,
                             const unsigned char *keepbuf, const size_t *pis, size_t ne,
                             int choice, double weak, double *err, double *emax, double *chg)
{
    double e = 0.0, em = 0.0, ch = 0.0, esum = 0.0;
    for (size_t k = 0; k < ne; ++k) {
        const gwi_mimo_pair *pp = &f->pair[pis[k]];
        double ek = 0.0, ek0 = 0.0, ck = 0.0;
        gwi_mimo_pair p0 = *pp;
        memcpy(p0.res, pp->res0, sizeof(p0.res));
        const double *As = sym + pis[k] * 2 * n, *Bs = As + n;
        const unsigned char *kp = keepbuf + pis[k] * n;
        for (size_t q = 0; q < n; ++q)
            if (kp[q]) {
                double complex kv = gwi_mimo_pair_eval(pp, I * omega[q]);
                double complex k0 = gwi_mimo_pair_eval(&p0, I * omega[q]);
                double complex kd = Bs[q] + I * omega[q] * (As[q] - pp->ainf_fit);
                ek = fmax(ek, cabs(kv - kd) / pp->scale);
                ek0 = fmax(ek0, cabs(k0 - kd) / pp->scale);
                ck = fmax(ck, cabs(kv - k0) / pp->scale);
            }
        int di = 0, dj = 0;
        gwi_mimo_pair_dofs(pis[k], &di, &dj);
        gwi_radfit_log(p, GW_OK, "mimo vecfit: trial pair (%d,%d): error %.4g before the group's "
                       "repair, %.4g after, change %.4g", di + 1, dj + 1, ek0, ek, ck);
        em = fmax(em, ek);
        ch = fmax(ch, ck);
        ek *= vf_weak_weight(f, di, dj, weak);
        e = fmax(e, ek);
        esum += ek;
    }
    *err = choice == 1 && ne > 0 ? esum / (double)ne : e;
    *emax = em;
    *chg = ch;
}

/* Check and repair of one group alone (the other pairs hidden), then its
   measure (vf_trial_measure: *err, *emax, *chg; INFINITY when it could not
   be repaired alone); the residues before the repair stay in res0. */
static gw_status vf_group_trial(gw_radfit_mimo *f, const gw_radfit_params *p, size_t n,
                                const double *omega, const double *sym,
                                const unsigned char *keepbuf, const size_t *pis, size_t ne,
                                int choice, double weak, double *err, double *emax, double *chg)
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
            gwi_mimo_pair_dofs(pi, &i, &j);
            gm |= (1u << i) | (1u << j);
        }
    }
    f->fitmask = gm;
    gwi_mimo_chk c;
    gw_status st = gwi_mimo_check(f, 1, MIMO_DELTA, &c);
    if (st == GW_OK && !c.passive && p->enforce_passivity) {
        gw_radfit_params pq = *p;
        pq.log = NULL; /* the trial rounds are not the result */
        st = gwi_mimo_repair(f, &pq, n, omega, keepbuf, &c);
    }
    double e = INFINITY, em = INFINITY, ch = INFINITY;
    if (st == GW_OK || st == GW_ENOCONV)
        vf_trial_measure(f, p, n, omega, sym, keepbuf, pis, ne, choice, weak, &e, &em, &ch);
    *err = st == GW_OK ? e : INFINITY;
    *emax = st == GW_OK ? em : INFINITY;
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

/* GW_RADFIT_VECFIT: each fitted pair's symmetrised data (sym: A, B per pair),
   points used (the band minus bad points) and sums of squares; a pair
   without variation is dropped (a diagonal one fails the fit) */
static gw_status vf_sym(gw_radfit_mimo *f, const gw_radfit_params *p, size_t n,
                        const double *omega, const double *added_mass, const double *damping,
                        size_t q0, size_t m, unsigned char *keepbuf, const int *act, int k,
                        double *sym, double *tmp)
{
    gw_status st = GW_OK;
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
            gwi_mimo_pair_log pl = {p, i, j};
            gw_radfit_params pq = *p;
            if (p->log) {
                pq.log = gwi_mimo_pair_log_fn;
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
    return st;
}

/* asymptote matching of the group rooted at root: in->tail gains bit kind
   where the data's own tail matrices (B w^2 over the top 3 points, B / w^2
   over the bottom 3) are positive semidefinite over the group: then the
   model's asymptotes are */
static void vf_tails(const gw_radfit_mimo *f, const gw_radfit_params *p, size_t n,
                     const double *omega, const double *sym, const unsigned char *keepbuf,
                     int *par, const int *act, int k, int root, unsigned vf_tail,
                     const char *names, gwi_vf_in *in)
{
    for (int kind = 0; kind < 2 && vf_tail; ++kind) {
        if (!(vf_tail & (1u << kind)))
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
}

/* the group's fit: variants without the asymptote matching and (vf_tail & 4:
   choose) with it where the data's tails allow, each (vf_kmode 2) with the
   R^2 and the uniform-K row weights, and each of these (vf_lawson) also
   with the Lawson (minimax) residues of the same poles when every pair
   keeps R^2 >= r2_min; each is checked and repaired on its
   own (the model is block diagonal over the groups, so the groups'
   passivity is independent) and the variant whose repair moves no pair by
   more than VF_CHANGE_OK of its max|K| (if any does), then the one with the
   smaller largest error against the data after its repair, is kept. With
   od->vf_escalate, while no variant's repair stays within VF_CHANGE_OK, the
   best variant is fitted again from the next order up (a closer fit
   leaves the repair less to do), at most vf_escalate times. */
static gw_status vf_variants(gw_radfit_mimo *f, const gw_radfit_params *p, size_t n,
                             const double *omega, const double *sym, unsigned char *keepbuf,
                             gwi_vf_in *in, gwi_vf_out *vo, gwi_mimo_pair *best,
                             const size_t *pis, const char *names, double r2t,
                             const gwi_mimo_opts *od, vf_cands *cs)
{
    gw_status st = GW_OK;
    unsigned tails[4] = {in->tail, 0u, 0u, 0u};
    int kmodes[4] = {od->vf_kmode, od->vf_kmode, od->vf_kmode, od->vf_kmode};
    int nvar = 1;
    if ((od->vf_tail & 4u) && in->tail) {
        tails[0] = 0u;
        tails[1] = in->tail;
        nvar = 2;
    }
    if (od->vf_kmode == 2) {
        for (int v = 0; v < nvar; ++v) {
            tails[nvar + v] = tails[v];
            kmodes[v] = 0;
            kmodes[nvar + v] = 1;
        }
        nvar *= 2;
    }
    double best_err = INFINITY;
    int have = 0, best_ok = 0, best_var = 0;

    gw_radfit_params pv = *p;
    for (int esc = 0; esc <= od->vf_escalate && st == GW_OK; ++esc) {
        size_t nlow = (size_t)-1;
        for (int var = 0; var < nvar && st == GW_OK; ++var) {
            if (esc > 0 && var != best_var)
                continue; /* escalation: the best variant only */
            in->tail = tails[var];
            in->kmode = kmodes[var];
            int law = od->vf_lawson > 0 && nvar > 1;
            in->lawson = law ? od->vf_lawson : 0;
            gw_status sv = gwi_vf_fit(in, &pv, r2t, vo, law ? vo + 1 : NULL);
            in->lawson = 0;
        in->lawson_order = od->vf_lawson_order;
            if (sv == GW_ENOMEM || sv == GW_EINVAL) {
                st = sv;
                break;
            }
            if (sv != GW_OK) {
                gwi_radfit_log(p, sv, "mimo vecfit: group {%s}%s could not be fitted (%s)", names,
                               tails[var] ? " with tail matching" : "", gw_strerror(sv));
                continue;
            }
            nlow = vo->n < nlow ? vo->n : nlow;
            /* candidates: the LS residues, and (vf_lawson) the Lawson ones */
            for (int lw = 0; lw <= law; ++lw) {
                const gwi_vf_out *vc = vo + lw;
                if (vc->n == 0)
                    continue;
                if (lw && !(vc->r2w_min >= p->r2_min)) {
                    gwi_radfit_log(p, GW_OK, "mimo vecfit: group {%s}%s, %s weighting with Lawson "
                                   "residues: min R2 %.5f below r2_min (not a candidate)", names,
                                   tails[var] ? " with tail matching" : " without tail matching",
                                   kmodes[var] ? "uniform-K" : "R^2", vc->r2w_min);
                    continue;
                }
                vf_fill(f, p, in, vc, pis, n, omega, f->ngroups);
                size_t icand = (size_t)-1;
                if (cs && f->ngroups < 6 && cs->n[f->ngroups] < VF_NCAND) {
                    icand = cs->n[f->ngroups]++;
                    memcpy(cs->p[f->ngroups][icand], f->pair, sizeof(f->pair));
                    cs->err[f->ngroups][icand] = 0.0;
                    cs->chg[f->ngroups][icand] = 0.0;
                }
                if (nvar == 1) {
                    have = 1;
                    break;
                }
                double err = INFINITY, emax = INFINITY, chg = INFINITY;
                sv = vf_group_trial(f, p, n, omega, sym, keepbuf, pis, in->ne, od->vf_choice,
                                    od->vf_weak_rel, &err, &emax, &chg);
                if (sv == GW_ENOMEM) {
                    st = sv;
                    break;
                }
                if (icand != (size_t)-1)
                {
                    cs->err[f->ngroups][icand] = emax;
                    cs->chg[f->ngroups][icand] = chg;
                }
                size_t nst = 0; /* states of the variant: DOFs of the group x order */
                for (size_t e = 0; e < in->ne; ++e) {
                    int i = 0, j = 0;
                    gwi_mimo_pair_dofs(pis[e], &i, &j);
                    nst += i == j ? vc->n : 0;
                }

                gwi_radfit_log(p, GW_OK, "mimo vecfit: group {%s}%s, %s weighting%s: %zu states, "
                               "largest error after its repair %.4g, repair change %.4g",
                               names, tails[var] ? " with tail matching" : " without tail matching",
                               kmodes[var] ? "uniform-K" : "R^2", lw ? " with Lawson residues" : "",
                               nst, err, chg);
                int ok = chg <= VF_CHANGE_OK;
                if (!have || (ok && !best_ok) || (ok == best_ok && err < best_err)) {
                    best_ok = ok;
                    best_var = var;
                    best_err = err;
                    have = 1;
                    memcpy(best, f->pair, sizeof(f->pair));
                }
            }
            if (nvar == 1 && have)
                break;
        }
        if (best_ok || !have || nvar == 1 || nlow == (size_t)-1 || (int)nlow + 1 > p->order_max)
            break;
        if (esc < od->vf_escalate) {
            pv.order_min = (int)nlow + 1;
            gwi_radfit_log(p, GW_OK, "mimo vecfit: group {%s}: every variant's repair moves a pair "
                           "by more than %g of its max|K|: refitted from order %d", names,
                           VF_CHANGE_OK, pv.order_min);
        }
    }
    if (st == GW_OK && !have) {
        st = GW_ESING;
        gwi_radfit_log(p, st, "mimo vecfit: group {%s} could not be fitted", names);
    }
    GWI_TRY(st);
    if (nvar >= 2)
        for (size_t e = 0; e < in->ne; ++e) {
            f->pair[pis[e]] = best[pis[e]];
            int i = 0, j = 0;
            gwi_mimo_pair_dofs(pis[e], &i, &j);
            /* the chosen fit's A_inf */
            f->a_inf[i * 6 + j] = f->a_inf[j * 6 + i] = best_ainf(best, pis[e], f->a_inf[i * 6 + j]);
        }
    return st;
}

/* the largest error against the data of the diagonal (ed) and the
   coupling (ec) pairs of pis, and the largest change of the repair (chg:
   res against res0), each relative to the pair's max|K|, on its points */
static void vf_group_errors(const gw_radfit_mimo *f, size_t n, const double *omega,
                            const double *sym, const unsigned char *keepbuf, const size_t *pis,
                            size_t ne, double *ed, double *ec, double *chg)
{
    for (size_t k = 0; k < ne; ++k) {
        const gwi_mimo_pair *pp = &f->pair[pis[k]];
        gwi_mimo_pair p0 = *pp;
        memcpy(p0.res, pp->res0, sizeof(p0.res));
        int i = 0, j = 0;
        gwi_mimo_pair_dofs(pis[k], &i, &j);
        const double *As = sym + pis[k] * 2 * n, *Bs = As + n;
        const unsigned char *kp = keepbuf + pis[k] * n;
        double ainf = f->a_inf[i * 6 + j];
        for (size_t q = 0; q < n; ++q)
            if (kp[q]) {
                double complex kv = gwi_mimo_pair_eval(pp, I * omega[q]);
                double complex kd = Bs[q] + I * omega[q] * (As[q] - ainf);
                double e = cabs(kv - kd) / pp->scale;
                if (i == j)
                    *ed = fmax(*ed, e);
                else
                    *ec = fmax(*ec, e);
                *chg = fmax(*chg, cabs(kv - gwi_mimo_pair_eval(&p0, I * omega[q])) / pp->scale);
            }
    }
}

/* the fitted pairs of group g */
static size_t vf_group_pairs(const gw_radfit_mimo *f, size_t g, size_t *pis)
{
    size_t ne = 0;
    for (size_t pi = 0; pi < 21; ++pi)
        if (f->pair[pi].state == GWI_PAIR_FITTED && f->pair[pi].group == g)
            pis[ne++] = pi;
    return ne;
}

/* the falling tolerances of one variant's reduction (fewest states first),
   lev[0 .. return): just above every droppable term of the variant's
   residues cp, then each droppable term's contribution (>= vf_rank_tol) in
   turn, then vf_rank_tol */
static size_t vf_rank_ladder(const gw_radfit_mimo *f, const gwi_mimo_pair *cp, const size_t *pis,
                             size_t ne, const gwi_mimo_opts *od, double *lev)
{
    double c[GWI_MIMO_TERMS];
    size_t nc = gwi_mimo_rank_contrib(f, cp, pis, ne, c, GWI_MIMO_TERMS);
    /* descending */
    for (size_t a2 = 0; a2 < nc; ++a2)
        for (size_t b2 = a2 + 1; b2 < nc; ++b2)
            if (c[b2] > c[a2]) {
                double t2 = c[a2];
                c[a2] = c[b2];
                c[b2] = t2;
            }
    size_t nlev = 0;
    if (nc > 0)
        lev[nlev++] = c[0] * (1.0 + 1e-9);
    for (size_t a2 = 0; a2 < nc && nlev < VF_RANK_LADDER - 1; ++a2)
        if (c[a2] >= od->vf_rank_tol && c[a2] < lev[nlev - 1])
            lev[nlev++] = c[a2];
    if (nlev == 0 || lev[nlev - 1] > od->vf_rank_tol)
        lev[nlev++] = od->vf_rank_tol;
    return nlev;
}

/* the body's state before group g's reduction (pairs, A_inf, terms) and the
   group's own numbers without it: the reference of every trial */
typedef struct vf_rank_ref {
    const gwi_mimo_pair *save; /* every pair as fitted and chosen */
    double ainf0[36];
    size_t nt0;               /* terms of the groups before g */
    size_t cols;              /* states of the group per column */
    double edb, ecb;          /* the body's largest diagonal, coupling errors */
    double ch0;               /* the group's repair change without the reduction */
} vf_rank_ref;

/* the model reset to the reference, with variant v of group g (when the
   groups' variants were kept: res = res0 = its fit, and its A_inf) */
static void vf_rank_load(gw_radfit_mimo *f, const vf_rank_ref *rf, const vf_cands *cs, size_t g,
                         size_t v, const size_t *pis, size_t ne, const gwi_mimo_opts *od)
{
    memcpy(f->pair, rf->save, sizeof(f->pair));
    memcpy(f->a_inf, rf->ainf0, sizeof(rf->ainf0));
    f->nterm = rf->nt0;
    if (!cs->n[g])
        return;
    const gwi_mimo_pair *cp = cs->p[g][v];
    for (size_t e = 0; e < ne; ++e) {
        int i = 0, j = 0;
        gwi_mimo_pair_dofs(pis[e], &i, &j);
        f->pair[pis[e]] = cp[pis[e]];
        f->pair[pis[e]].group = g;
        /* the asymptote matching is kept by the refit when it was asked for
           (vf_tail without bit 2); when it was a choice of the variant
           (bit 2), the refit's own passivity and error checks stand for it */
        if (od->vf_tail & 4u)
            f->pair[pis[e]].tail = 0;
        if (isfinite(cp[pis[e]].ainf_fit))
            f->a_inf[i * 6 + j] = f->a_inf[j * 6 + i] = cp[pis[e]].ainf_fit;
    }
}

/* every pair of the group keeps R^2 >= r2_min for A and B after the
   repair, or (one already below without the reduction) its unreduced
   R^2: the reduction must not cost what the report shows (a minimax
   refit can trade a pair's R^2 for its largest error) */
static int vf_rank_r2_ok(const gw_radfit_mimo *f, const gw_radfit_params *p, size_t n,
                         const double *omega, const double *sym, const unsigned char *keepbuf,
                         const vf_rank_ref *rf, const size_t *pis, size_t ne)
{
    for (size_t e = 0; e < ne; ++e) {
        int i = 0, j = 0;
        gwi_mimo_pair_dofs(pis[e], &i, &j);
        const double *As = sym + pis[e] * 2 * n, *Bs = As + n;
        double r2a = 0.0, r2b = 0.0;
        gwi_mimo_pair_r2(&f->pair[pis[e]], f->a_inf[i * 6 + j], n, omega, keepbuf + pis[e] * n, As,
                         Bs, &r2a, &r2b);
        const gwi_mimo_pair *p0 = &rf->save[pis[e]];
        double lim = fmin(p->r2_min, fmin(p0->q.r2_added_mass, p0->q.r2_damping));
        if (!(r2a >= lim) || !(r2b >= lim))
            return 0;
    }
    return 1;
}

/* one trial of the reduction of group g (variant v loaded) at tolerance
   tol: *ok when it has fewer states than best_nst and, after the group's
   own repair, stays within the body's errors and the allowed change;
   *nst: its states (also without a refit) */
static gw_status vf_rank_try(gw_radfit_mimo *f, const gw_radfit_params *p, size_t n,
                             const double *omega, const double *sym, unsigned char *keepbuf,
                             const vf_rank_ref *rf, const size_t *pis,
                             size_t ne, size_t g, size_t v, double chv, double tol, int lawson,
                             int gn, size_t best_nst, size_t prev, size_t *nst, int *ok,
                             double *emax)
{
    *nst = 0;
    gw_status st = gwi_mimo_rank_group(f, p, n, omega, sym, keepbuf, pis, ne, g, tol, lawson, gn,
                                       best_nst, prev, nst);
    if (st == GW_ENOMEM)
        return st;
    *ok = st == GW_OK && f->nterm > rf->nt0 && *nst < best_nst;
    double ed = 0.0, ec = 0.0, ch = 0.0, err = 0.0, chg = 0.0;
    if (*ok) {
        /* the refit already outside the bounds (errors, R^2): no repair
           tried (it moves the model away from the refit, measured only ever
           increasing the largest error) */
        vf_group_errors(f, n, omega, sym, keepbuf, pis, ne, &ed, &ec, &ch);
        gwi_radfit_log(p, GW_OK, "mimo rank: group %zu, variant %zu, tolerance %g: %zu states, "
                       "refit errors %.4g / %.4g", g, v, tol, *nst, ed, ec);
        *ok = ed <= rf->edb && ec <= rf->ecb && vf_rank_r2_ok(f, p, n, omega, sym, keepbuf, rf, pis, ne);
        ed = ec = ch = 0.0;
    }
    if (*ok) {
        double emx = INFINITY;
        st = vf_group_trial(f, p, n, omega, sym, keepbuf, pis, ne, 0, 0.0, &err, &emx, &chg);
        if (st == GW_ENOMEM)
            return st;
        vf_group_errors(f, n, omega, sym, keepbuf, pis, ne, &ed, &ec, &ch);
        *ok = st == GW_OK && isfinite(err) && ed <= rf->edb && ec <= rf->ecb &&
              ch <= fmax(VF_CHANGE_OK, fmin(rf->ch0, chv)) &&
              vf_rank_r2_ok(f, p, n, omega, sym, keepbuf, rf, pis, ne);
        *emax = fmax(ed, ec);
        gwi_radfit_log(p, GW_OK, "mimo rank: group %zu, variant %zu, tolerance %g: %zu states against %zu "
                       "per column; after its repair diagonal error %.4g (body %.4g), "
                       "coupling %.4g (body %.4g), change %.4g (was %.4g)%s", g, v, tol, *nst,
                       rf->cols, ed, rf->edb, ec, rf->ecb, ch, fmin(rf->ch0, chv), *ok ? ": the best so far" : "");
    }
    return GW_OK;
}

/* the best reduction found for a group */
typedef struct vf_rank_best {
    gwi_mimo_pair *pair; /* every pair */
    gwi_mimo_term *term; /* the group's terms */
    size_t nt, nst, v;     /* terms, states, variant */
    double tol, emax;      /* tolerance, largest error after the repair */
    double ainf[36];
} vf_rank_best;

/* 1: the variant's pairs cp are the fit kept (save) of the group */
static int vf_same_fit(const gwi_mimo_pair *cp, const gwi_mimo_pair *save, const size_t *pis, size_t ne)
{
    for (size_t e = 0; e < ne; ++e)
        if (memcmp(cp[pis[e]].res0, save[pis[e]].res0, sizeof(save[pis[e]].res0)) != 0 ||
            memcmp(cp[pis[e]].pole, save[pis[e]].pole, sizeof(save[pis[e]].pole)) != 0)
            return 0;
    return 1;
}

/* the current model as the best reduction of its group */
static void vf_rank_keep(const gw_radfit_mimo *f, const vf_rank_ref *rf, vf_rank_best *bb, size_t nst,
                         double tol, size_t v, double emax)
{
    bb->nst = nst;
    bb->tol = tol;
    bb->v = v;
    bb->emax = emax;
    memcpy(bb->ainf, f->a_inf, sizeof(bb->ainf));
    memcpy(bb->pair, f->pair, sizeof(f->pair));
    bb->nt = f->nterm - rf->nt0;
    memcpy(bb->term, f->term + rf->nt0, bb->nt * sizeof(gwi_mimo_term));
}

/* the reduction of group g (vf_rank_pass): per variant the ladder of
   tolerances to the first accepted; the model left with the best one (the
   fewest states), or as it was */
static gw_status vf_rank_group(gw_radfit_mimo *f, const gw_radfit_params *p, size_t n,
                               const double *omega, const double *sym, unsigned char *keepbuf,
                               const gwi_mimo_opts *od, const vf_cands *cs, size_t g,
                               vf_rank_ref *rf, vf_rank_best *bb)
{
    size_t pis[21];
    size_t ne = vf_group_pairs(f, g, pis);
    double ed0 = 0.0, ec0 = 0.0, ch0 = 0.0;
    vf_group_errors(f, n, omega, sym, keepbuf, pis, ne, &ed0, &ec0, &ch0);
    rf->ch0 = ch0;
    rf->nt0 = f->nterm;
    rf->cols = 0;
    for (size_t e = 0; e < ne; ++e) {
        int i = 0, j = 0;
        gwi_mimo_pair_dofs(pis[e], &i, &j);
        rf->cols += i == j ? f->pair[pis[e]].n : 0;
    }
    memcpy(rf->ainf0, f->a_inf, sizeof(rf->ainf0));
    bb->nst = rf->cols;
    bb->nt = 0;
    bb->tol = 0.0;
    bb->v = SIZE_MAX; /* none */
    bb->emax = INFINITY;
    size_t ncand = cs->n[g] ? cs->n[g] : 1;
    gw_status st = GW_OK;
    for (size_t v = 0; v < ncand && st == GW_OK; ++v) {
        /* a variant already outside the body's bounds after its own repair:
           not tried (the reduction did not improve one on the shared files;
           this keeps the pass within the fit's time) */
        if (cs->n[g] && !(cs->err[g][v] <= fmax(rf->edb, rf->ecb)))
            continue;
        double lev[VF_RANK_LADDER];
        size_t nlev = vf_rank_ladder(f, cs->n[g] ? cs->p[g][v] : rf->save, pis, ne, od, lev);
        size_t prev = 0;
        for (size_t lad = 0; lad < nlev; ++lad) {
            vf_rank_load(f, rf, cs, g, v, pis, ne, od);
            size_t nst = 0;
            int ok = 0;
            double em = INFINITY;
            st = vf_rank_try(f, p, n, omega, sym, keepbuf, rf, pis, ne, g, v,
                             cs->n[g] ? cs->chg[g][v] : rf->ch0, lev[lad],
                             od->vf_rank_lawson, 0, bb->nst, prev, &nst, &ok, &em);
            if (st != GW_OK)
                break;
            prev = nst;
            if (ok) {
                vf_rank_keep(f, rf, bb, nst, lev[lad], v, em);
                break; /* the first accepted of this variant */
            }
        }
    }
    /* the polish of the reduction kept: its terms refitted towards the
       minimax (vf_rank_polish_lawson Lawson steps) with the vectors and
       poles moved too (vf_rank_gn Gauss-Newton steps), else the scalars
       alone; kept when it passes the same bounds with a smaller largest
       error after its repair */
    if (bb->tol == 0.0 && cs->n[g] && ne == 1) {
        /* a one-DOF group (its residues are rank one already, nothing to
           reduce): the polish of its fit as it is (every term kept:
           tolerance -1); measured on the shared files, the polish of an
           unreduced coupled group did not improve it (cylinder, FPSO) */
        bb->v = SIZE_MAX;
        for (size_t v = 0; v < cs->n[g] && bb->v == SIZE_MAX; ++v)
            if (vf_same_fit(cs->p[g][v], rf->save, pis, ne))
                bb->v = v;
        bb->emax = fmax(ed0, ec0);
        bb->nst = rf->cols + 1;
    }
    for (int pass = 0; pass < 2 && st == GW_OK && bb->v != SIZE_MAX; ++pass) {
        int gn = pass ? 0 : od->vf_rank_gn, law = od->vf_rank_polish_lawson;
        /* (an unreduced group's Lawson residues of its own poles are a
           candidate of vf_variants already) */
        if ((pass == 0 && gn == 0) || (pass == 1 && (law == 0 || bb->tol == 0.0)))
            continue;
        double tol = bb->tol != 0.0 ? bb->tol : -1.0;
        vf_rank_load(f, rf, cs, g, bb->v, pis, ne, od);
        size_t nst = 0;
        int ok = 0;
        double em = INFINITY;
        st = vf_rank_try(f, p, n, omega, sym, keepbuf, rf, pis, ne, g, bb->v,
                         cs->n[g] ? cs->chg[g][bb->v] : rf->ch0, tol, law, gn,
                         bb->nst + (bb->tol != 0.0), 0, &nst, &ok, &em);
        gwi_radfit_log(p, GW_OK, "mimo rank: group %zu, polish (Lawson %d, Gauss-Newton %d): largest "
                       "error after its repair %.4g (was %.4g)%s", g, law, gn, em, bb->emax,
                       ok && em < bb->emax ? ": kept" : "");
        if (st == GW_OK && ok && em < bb->emax) {
            vf_rank_keep(f, rf, bb, nst, tol, bb->v, em);
            break;
        }
    }
    if (bb->tol != 0.0) {
        memcpy(f->pair, bb->pair, sizeof(f->pair));
        memcpy(f->a_inf, bb->ainf, sizeof(bb->ainf));
        memcpy(f->term + rf->nt0, bb->term, bb->nt * sizeof(gwi_mimo_term));
        f->nterm = rf->nt0 + bb->nt;
        gwi_radfit_log(p, GW_OK, "mimo rank: group %zu reduced to %zu states (tolerance %g)", g,
                       bb->nst, bb->tol);
    } else {
        memcpy(f->pair, rf->save, sizeof(f->pair));
        memcpy(f->a_inf, rf->ainf0, sizeof(rf->ainf0));
        f->nterm = rf->nt0;
        gwi_radfit_log(p, GW_OK, "mimo rank: group %zu kept at %zu states (no reduction within "
                       "the body's quality)", g, rf->cols);
    }
    return st; /* GW_OK, or GW_ENOMEM from a trial (the group restored above) */
}

/* The rank reduction (mimo_rank.c) of each group's chosen fit, kept only
   where it costs the body nothing in its reported quality: after the
   group's own repair its largest diagonal and coupling errors stay within
   the body's largest ones without the reduction, its repair change within
   max(VF_CHANGE_OK, the change without it), and it has fewer states; per
   variant (those within the body's errors after their own repair) the
   tolerances from just above its largest droppable term down through each
   droppable term's contribution (>= vf_rank_tol), the first accepted; of
   the variants, the fewest states. */
static gw_status vf_rank_pass(gw_radfit_mimo *f, const gw_radfit_params *p, size_t n,
                              const double *omega, const double *sym, unsigned char *keepbuf,
                              const gwi_mimo_opts *od, const vf_cands *cs)
{
    vf_rank_ref rf;
    memset(&rf, 0, sizeof(rf));
    double chb = 0.0;
    size_t pis[21];
    for (size_t g = 0; g < f->ngroups; ++g) {
        size_t ne = vf_group_pairs(f, g, pis);
        vf_group_errors(f, n, omega, sym, keepbuf, pis, ne, &rf.edb, &rf.ecb, &chb);
    }
    gwi_mimo_pair *save = malloc(sizeof(f->pair));
    vf_rank_best bb = {.pair = malloc(sizeof(f->pair)), .term = malloc(sizeof(f->term))};
    gw_status st = GW_OK;
    if (!save || !bb.pair || !bb.term)
        st = GW_ENOMEM;
    rf.save = save;
    for (size_t g = 0; g < f->ngroups && st == GW_OK; ++g) {
        memcpy(save, f->pair, sizeof(f->pair));
        st = vf_rank_group(f, p, n, omega, sym, keepbuf, od, cs, g, &rf, &bb);
    }
    free(save);
    free(bb.pair);
    free(bb.term);
    return st;
}

/* vf_augment's input: the residual K_data - K of the set's pairs sp[0..ns)
   as A, B data with A_inf 0 (in res), each relative to its own largest
   residual; names: the set's diagonal DOFs (1-based) for the log. */
static void aug_inputs(const gw_radfit_mimo *f, size_t n, const double *omega, const double *sym,
                       const unsigned char *keepbuf, const size_t *sp, size_t ns, double *res,
                       gwi_vf_in *in, char *names, size_t nsz)
{
    memset(in, 0, sizeof(*in));
    names[0] = '\0';
    for (size_t e = 0; e < ns; ++e) {
        /* the residual K_data - K, as A, B data with A_inf 0 */
        const gwi_mimo_pair *pd = &f->pair[sp[e]];
        int a = 0, b = 0;
        gwi_mimo_pair_dofs(sp[e], &a, &b);
        if (a == b) {
            size_t l = strlen(names);
            snprintf(names + l, nsz - l, "%s%d", l ? "," : "", a + 1);
        }
        const double *As = sym + sp[e] * 2 * n, *Bs = As + n;
        const unsigned char *kp = keepbuf + sp[e] * n;
        double ainf = f->a_inf[a * 6 + b];
        double *Ar = res + e * 2 * n, *Br = Ar + n;
        double ma = 0.0, mb = 0.0;
        size_t cnt = 0;
        for (size_t q = 0; q < n; ++q) {
            double complex kv = gwi_mimo_pair_eval(pd, I * omega[q]);
            Br[q] = Bs[q] - creal(kv);
            Ar[q] = As[q] - ainf - cimag(kv) / omega[q];
            if (kp[q]) {
                ma += Ar[q];
                mb += Br[q];
                cnt++;
            }
        }
        ma /= (double)(cnt ? cnt : 1);
        mb /= (double)(cnt ? cnt : 1);
        double ecur = 0.0;
        for (size_t q = 0; q < n; ++q)
            if (kp[q])
                ecur = fmax(ecur, hypot(Br[q], omega[q] * Ar[q]));
        in->A[e] = Ar;
        in->B[e] = Br;
        in->keep[e] = kp;
        for (size_t q = 0; q < n; ++q)
            if (kp[q]) {
                in->sst_a[e] += (Ar[q] - ma) * (Ar[q] - ma);
                in->sst_b[e] += (Br[q] - mb) * (Br[q] - mb);
            }
        in->ainf[e] = 0.0;
        /* each pair relative to its own largest residual: the fit lowers
           the set's pairs' errors in proportion */
        in->scale[e] = ecur > 0.0 ? ecur : pd->scale;
        in->npts[e] = (double)cnt;
        in->wt[e] = 1.0;
    }
}

/* vf_augment's result va (poles appended after the group's n0) attached to
   group g (DOFs gm, pairs pis[0..ne)) with residues on the set's pairs
   sp[0..ns) (DOFs sm) alone, and the repair's terms that keep that
   structure; 0 (nothing changed) when the terms do not fit. */
static int aug_attach(gw_radfit_mimo *f, size_t g, unsigned gm, unsigned sm, const size_t *pis, size_t ne,
                      const size_t *sp, size_t ns, size_t n0, const gwi_vf_out *va)
{
    /* structure for the repair: a group without terms gets a full term per pole */
    const gwi_mimo_pair *p0 = &f->pair[pis[0]];
    int has = 0;
    for (size_t t = 0; t < f->nterm; ++t)
        has |= f->term[t].group == g;
    size_t need = 0;
    for (size_t m = 0; m < va->n; m += cimag(va->pole[m]) != 0.0 ? 2 : 1)
        need++;
    if (!has)
        for (size_t m = 0; m < n0; m += cimag(p0->pole[m]) != 0.0 ? 2 : 1)
            need++;
    if (f->nterm + need > GWI_MIMO_TERMS)
        return 0;
    if (!has)
        for (size_t m = 0; m < n0;) {
            gwi_mimo_term *tm = &f->term[f->nterm++];
            memset(tm, 0, sizeof(*tm));
            tm->group = g;
            tm->m = m;
            tm->real = cimag(p0->pole[m]) == 0.0;
            tm->dofs = gm;
            tm->full = 1;
            m += tm->real ? 1 : 2;
        }
    for (size_t m = 0; m < va->n;) {
        gwi_mimo_term *tm = &f->term[f->nterm++];
        memset(tm, 0, sizeof(*tm));
        tm->group = g;
        tm->m = n0 + m;
        tm->real = cimag(va->pole[m]) == 0.0;
        tm->dofs = sm;
        tm->full = 1;
        m += tm->real ? 1 : 2;
    }
    for (size_t e = 0; e < ne; ++e) {
        gwi_mimo_pair *pp = &f->pair[pis[e]];
        size_t es = 0;
        while (es < ns && sp[es] != pis[e])
            es++;
        for (size_t m = 0; m < va->n; ++m) {
            pp->pole[n0 + m] = va->pole[m];
            pp->res[n0 + m] = pp->res0[n0 + m] = es < ns ? va->res[es][m] : 0.0;
        }
        pp->n = n0 + va->n;
    }
    return 1;
}

/* Augmentation (od->vf_aug[k] extra poles for the DOF set od->vf_aug_set[k];
   measured, off by default): the residual against the data, after the
   group's fit (and its own repair), of the pairs within the set is fitted
   by vecfit at that order (uniform-K rows, A_inf known: the residual's is
   0), the LS or the Lawson residues, whichever has the smaller largest
   error; its poles are appended to the group's pole set with residues on
   the set's pairs alone (zero on the group's other pairs): for one DOF i a
   rank-one term e_i e_i^T r / (s - p) (2 states per conjugate pair, 1 per
   real pole in the minimal realisation). The repair's parameters keep that
   structure: a full term over the set at each added pole (and, for a group
   without a reduction, a full term over the group at each of its poles,
   which leaves them free). The passivity check and repair over the whole
   model follow as for every vecfit model. */
static gw_status vf_augment(gw_radfit_mimo *f, const gw_radfit_params *p, size_t n,
                            const double *omega, const double *sym, const unsigned char *keepbuf,
                            const gwi_mimo_opts *od)
{
    int any = 0;
    for (int k = 0; k < 4; ++k)
        any |= od->vf_aug[k] > 0 && od->vf_aug_set[k];
    if (!any)
        return GW_OK;
    double *res = malloc(sizeof(double) * 2 * n * 21);
    gwi_vf_in *in = malloc(sizeof(*in));
    gwi_vf_out *vo = malloc(2 * sizeof(*vo));
    gw_status st = GW_OK;
    if (!res || !in || !vo)
        st = GW_ENOMEM;
    for (int k = 0; k < 4 && st == GW_OK; ++k) {
        unsigned sm = od->vf_aug_set[k] & 63u;
        if (od->vf_aug[k] < 1 || !sm)
            continue;
        int i0 = 0;
        while (!(sm & (1u << i0)))
            i0++;
        if (f->pair[gwi_pair_index(i0, i0)].state != GWI_PAIR_FITTED)
            continue;
        size_t g = f->pair[gwi_pair_index(i0, i0)].group, pis[21], sp[21], ns = 0;
        size_t ne = vf_group_pairs(f, g, pis);
        unsigned gm = 0;
        for (size_t e = 0; e < ne; ++e) {
            int a = 0, b = 0;
            gwi_mimo_pair_dofs(pis[e], &a, &b);
            gm |= (1u << a) | (1u << b);
            if ((sm >> a & 1u) && (sm >> b & 1u))
                sp[ns++] = pis[e];
        }
        size_t n0 = f->pair[pis[0]].n;
        if ((sm & ~gm) || ns == 0 || n0 + (size_t)od->vf_aug[k] > GW_MAX_RAD_ORDER)
            continue;
        char names[64];
        aug_inputs(f, n, omega, sym, keepbuf, sp, ns, res, in, names, sizeof names);
        in->nw = n;
        in->omega = omega;
        in->ne = ns;
        in->known = 1;
        in->kappa = od->vf_kappa;
        in->kmode = 1;
        in->start_lin = od->vf_start_lin;
        in->iter_max = od->vf_iter_max;
        in->best_iter = od->vf_best_iter;
        in->lawson = od->vf_lawson;
        gw_radfit_params pv = *p;
        pv.order_min = pv.order_max = od->vf_aug[k];
        pv.log = NULL;
        vo[1].n = 0;
        gw_status sv = gwi_vf_fit(in, &pv, 1.0, vo, in->lawson > 0 ? vo + 1 : NULL);
        if (sv == GW_ENOMEM || sv == GW_EINVAL) {
            st = sv;
            break;
        }
        if (sv != GW_OK || vo->n == 0) {
            gwi_radfit_log(p, GW_OK, "mimo vecfit: augmentation {%s}: residual not fitted (%s)",
                           names, gw_strerror(sv));
            continue;
        }
        const gwi_vf_out *va = vo[1].n == vo->n && vo[1].err_max < vo->err_max ? vo + 1 : vo;
        double e0 = 0.0;
        for (size_t e = 0; e < ns; ++e)
            for (size_t q = 0; q < n; ++q)
                if (in->keep[e][q])
                    e0 = fmax(e0, hypot(in->B[e][q], omega[q] * in->A[e][q]) / in->scale[e]);
        /* (relative to each pair's residual: e0 = 1, err_max the largest ratio) */
        gwi_radfit_log(p, GW_OK,
                       "mimo vecfit: augmentation {%s}: %zu poles (%s residues), "
                       "largest error %.4g -> %.4g before the repair",
                       names, va->n, va == vo ? "LS" : "Lawson", e0, va->err_max);
        (void)aug_attach(f, g, gm, sm, pis, ne, sp, ns, n0, va);
    }
    free(res);
    free(in);
    free(vo);
    return st;
}

gw_status gwi_mimo_vf_groups(gw_radfit_mimo *f, const gw_radfit_params *p, size_t n,
                           const double *omega, const double *added_mass, const double *damping,
                           const double *a_inf, size_t q0, size_t m, unsigned char *keepbuf,
                           const int *act, int k, const gwi_mimo_opts *od)
{
    int known = a_inf && p->ainf_mode != GW_AINF_ESTIMATE;
    double *sym = malloc(sizeof(double) * 2 * n * 21);
    double *tmp = malloc(sizeof(double) * (3 * m + 16));
    gwi_vf_in *in = malloc(sizeof(*in));
    gwi_vf_out *vo = malloc(2 * sizeof(*vo)); /* LS and Lawson results */
    gwi_mimo_pair *best = malloc(sizeof(f->pair));
    vf_cands *cs = od->vf_rank_tol > 0.0 ? calloc(1, sizeof(*cs)) : NULL;
    gw_status st = GW_OK;
    if (!sym || !tmp || !in || !vo || !best || (od->vf_rank_tol > 0.0 && !cs))
        st = GW_ENOMEM;
    if (st == GW_OK)
        st = vf_sym(f, p, n, omega, added_mass, damping, q0, m, keepbuf, act, k, sym, tmp);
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
        in->lawson = 0;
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
                in->wt[e] = vf_weak_weight(f, i, j, od->vf_weak_fit ? od->vf_weak_rel : 0.0);
                if (i == j) {
                    size_t l = strlen(names);
                    snprintf(names + l, sizeof(names) - l, "%s%d", l ? "," : "", i + 1);
                }
            }
        vf_tails(f, p, n, omega, sym, keepbuf, par, act, k, root, od->vf_tail, names, in);
        gwi_radfit_log(p, GW_OK, "mimo vecfit: group of DOFs {%s}: %zu pairs, one pole set", names, in->ne);
        st = vf_variants(f, p, n, omega, sym, keepbuf, in, vo, best, pis, names, r2t, od, cs);
        if (st != GW_OK)
            break;
        f->ngroups++;
    }
    if (st == GW_OK && od->vf_rank_tol > 0.0)
        st = vf_rank_pass(f, p, n, omega, sym, keepbuf, od, cs);
    if (st == GW_OK)
        st = vf_augment(f, p, n, omega, sym, keepbuf, od);
    free(cs);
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
gw_status gwi_mimo_stack_groups(gw_radfit_mimo *f)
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
    gwi_mimo_take(f, A, B, C, order);
    return GW_OK;
}
