/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The shared-pole MIMO fit (GW_RADFIT_VECFIT of gwi_radfit_mimo_fit, relaxed
 * vector fitting, lib/radfit/vecfit.c) on synthetic data from a known passive
 * MIMO kernel K(s) = sum_m M_m a_m s / (s^2 + 2 z_m w_m s + w_m^2) over
 * surge, heave, pitch (tests/support/gw_mimo.h; M_m symmetric positive
 * definite: passive by construction, four poles shared by every pair,
 * K(0) = 0):
 * - noise-free: the four poles and every pair's residues recovered to 1e-6
 *   relative, no repair, 12 states (Gilbert: 2 poles x 2 x rank 3), the state space equal to
 *   gw_radfit_mimo_eval, the reports through the public getters;
 * - with noise (uniform, 1e-3 of each pair's max |K| on A w and B): poles
 *   within 5e-3 relative and K(jw) within 1.5e-3 of max |K| (stated tolerance;
 *   measured 1.1e-3 and 5.8e-4);
 * - slightly non-passive at one resonance (term 1 lightly damped, its M_1
 *   moved along its smallest eigenvector to a negative eigenvalue, both
 *   asymptotes still positive definite): in the congruence-scaled
 *   coordinates D K D (D = diag(1/sqrt(max|K_ii|)), where entry (i, j) is the
 *   change relative to sqrt(max|K_ii| max|K_jj|)) the fit without repair has
 *   lambda_min(Herm D K D) = -eps at some w; any passive model differs from
 *   it there by at least eps in spectral norm (Weyl's inequality), so
 *   max_w ||D (K_repaired - K_fit) D||_2 >= eps is a lower bound; the repair
 *   must stay within 1.1 x that bound (measured 1.014 x);
 * - forced asymptote matching: the leading coefficients of Re K at both
 *   ends equal the data's tail values to 1e-8, K(0) = 0 kept;
 * - the BEM files: tests/test_radfit_vecfit_data.c.
 */
#include "gw_test.h"
#include "gw_mimo.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>
#include <gyrowec/radfit.h>
#include "radfit/mimo_internal.h"

static void params(gw_radfit_params *p, double r2)
{
    gw_radfit_params_init(p);
    p->r2_min = r2;
    p->order_min = 4;
    p->order_max = 4;
    p->ainf_mode = GW_AINF_KNOWN;
}

static gwi_mimo_opts vf_opts(void)
{
    gwi_mimo_opts o;
    gwi_mimo_opts_init(&o);
    o.method = GW_RADFIT_VECFIT;
    return o;
}

/* the residue of pair (a, b) at the true pole p (gwt_true_poles) */
static double complex true_res(const gwt_truth *t, int a, int b, double complex p)
{
    for (int m = 0; m < 2; ++m) {
        double sg = t->z[m] * t->w[m], wd = t->w[m] * sqrt(1.0 - t->z[m] * t->z[m]);
        double complex pm = -sg + I * wd;
        if (cabs(p - pm) < 1e-9 || cabs(p - conj(pm)) < 1e-9)
            return t->M[m][a * 3 + b] * t->a[m] * p / (p - conj(p));
    }
    return NAN;
}

/* every pair of f has four poles and residues within 1e-6 of the truth's
   (poles relative to |p|, residues to the pair's largest), each true pole
   matched to the nearest fitted one; fitted: also every pair is fitted */
static void assert_recovered(const gw_radfit_mimo *f, const gwt_truth *t, int fitted)
{
    double complex tp[4];
    gwt_true_poles(t, tp);
    for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) {
            const gwi_mimo_pair *pp = &f->pair[gwi_pair_index(gwt_dofs[a], gwt_dofs[b])];
            if (fitted)
                assert_int_equal(pp->state, GWI_PAIR_FITTED);
            assert_int_equal(pp->n, 4);
            double rmax = 0.0;
            for (int m = 0; m < 4; ++m)
                rmax = fmax(rmax, cabs(true_res(t, a, b, tp[m])));
            for (int m = 0; m < 4; ++m) {
                int best = 0;
                for (int k = 1; k < 4; ++k)
                    if (cabs(pp->pole[k] - tp[m]) < cabs(pp->pole[best] - tp[m]))
                        best = k;
                assert_true(cabs(pp->pole[best] - tp[m]) <= 1e-6 * cabs(tp[m]));
                assert_true(cabs(pp->res[best] - true_res(t, a, b, tp[m])) <= 1e-6 * rmax);
            }
        }
}

/* min over a dense grid of lambda_min(Herm D K_f(jw) D), D = diag(ds) */
static double min_lam(const gw_radfit_mimo *f, const double *ds, double *wat)
{
    double lm = INFINITY;
    for (int g = 0; g <= 6000; ++g) {
        double w = 0.005 * pow(100.0 / 0.005, g / 6000.0), re[36], im[36], nrm;
        assert_int_equal(gw_radfit_mimo_eval(f, w, re, im), GW_OK);
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) {
                re[i * 6 + j] *= ds[i] * ds[j];
                im[i * 6 + j] *= ds[i] * ds[j];
            }
        double l = gwt_herm_min(re, im, GWT_MASK, &nrm);
        if (l < lm) {
            lm = l;
            *wat = w;
        }
    }
    return lm;
}

static void test_recover(void **state)
{
    (void)state;
    gwt_truth t;
    gwt_truth_init(&t, 1.0);
    gwt_data *d = gwt_data_new(&t);
    gw_radfit_params p;
    params(&p, 0.999);
    gwi_mimo_opts o = vf_opts();
    gw_radfit_mimo *f = NULL;
    assert_int_equal(gwt_fit(d, &t, &p, &o, &f), GW_OK);
    assert_recovered(f, &t, 1);
    gw_radfit_mimo_quality q = {.struct_size = sizeof q};
    assert_int_equal(gw_radfit_mimo_get_quality(f, &q), GW_OK);
    assert_int_equal(q.method, GW_RADFIT_VECFIT);
    assert_int_equal(q.states, 12);
    assert_int_equal(q.pole_sets, 1);
    assert_int_equal(q.repaired, 0);
    assert_int_equal(q.ainf_estimated, 0);
    assert_true(q.margin >= 0.0);
    assert_true(q.margin_before == q.margin);
    assert_true(q.repair_change_max == 0.0);
    assert_true(q.error_max_diagonal < 1e-6);
    gw_radfit_mimo_pair_report r = {.struct_size = sizeof r};
    assert_int_equal(gw_radfit_mimo_get_pair_report(f, 5, 1, &r), GW_OK);
    assert_int_equal(r.order, 4);
    assert_true(r.error < 1e-6 && r.r2_added_mass > 1.0 - 1e-10 && r.r2_damping_fit > 1.0 - 1e-10);
    assert_int_equal(gw_radfit_mimo_get_pair_report(f, 2, 2, &r), GW_ESTATE); /* sway inactive */
    assert_int_equal(gw_radfit_mimo_get_pair_report(f, 0, 1, &r), GW_ESIZE);
    /* realisation (Gilbert, mimo_rank.c): 1x1/2x2 blocks, a state's B row
       over the active DOFs only (dense there: a Takagi vector of the
       residue matrix), 12 states (the truth's M_m have full rank 3: 2 poles
       x 2 x 3), equal to eval */
    gw_radiation_mimo v = {.struct_size = sizeof v};
    assert_int_equal(gw_radfit_mimo_radiation(f, &v), GW_OK);
    assert_int_equal(v.order, 12);
    for (size_t s = 0; s < v.order; ++s) {
        for (int c = 0; c < 6; ++c)
            if (!(GWT_MASK & (1u << c)))
                assert_true(v.b[s * 6 + (size_t)c] == 0);
        for (size_t c = 0; c < v.order; ++c)
            if (c + 1 < s || c > s + 1)
                assert_true(v.a[s * v.order + c] == 0);
    }
    for (int g = 0; g < 7; ++g) {
        double w = 0.1 * pow(2.0, g), re[36], im[36];
        double complex K[36];
        gwt_ss_eval(&v, w, K);
        assert_int_equal(gw_radfit_mimo_eval(f, w, re, im), GW_OK);
        for (int e = 0; e < 36; ++e)
            assert_true(cabs(K[e] - (re[e] + I * im[e])) <= 1e-9 * (1.0 + cabs(K[e])));
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                assert_true(re[gwt_dofs[a] * 6 + gwt_dofs[b]] ==
                            re[gwt_dofs[b] * 6 + gwt_dofs[a]]); /* reciprocity */
    }
    gw_radfit_mimo_free(f);
    free(d);
}

static void test_noise(void **state)
{
    (void)state;
    gwt_truth t;
    gwt_truth_init(&t, 1.0);
    gwt_data *d = gwt_data_new(&t);
    /* uniform noise of 1e-3 of each pair's max |K| on B and on w (A - A_inf) */
    unsigned long long lcg = 12345;
    for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) {
            double mx = 0.0;
            for (int q = 0; q < GWT_NW; ++q)
                mx = fmax(mx, cabs(gwt_kt(&t, a, b, I * d->omega[q])));
            for (int q = 0; q < GWT_NW; ++q) {
                double u[2];
                for (int k = 0; k < 2; ++k) {
                    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
                    u[k] = 2.0 * ((double)(lcg >> 11) / 9007199254740992.0) - 1.0;
                }
                size_t e1 = (size_t)q * 36 + (size_t)(gwt_dofs[a] * 6 + gwt_dofs[b]);
                size_t e2 = (size_t)q * 36 + (size_t)(gwt_dofs[b] * 6 + gwt_dofs[a]);
                d->B[e1] += 1e-3 * mx * u[0];
                d->A[e1] += 1e-3 * mx * u[1] / d->omega[q];
                d->B[e2] = d->B[e1];
                d->A[e2] = d->A[e1];
            }
        }
    gw_radfit_params p;
    params(&p, 0.99);
    gwi_mimo_opts o = vf_opts();
    gw_radfit_mimo *f = NULL;
    assert_int_equal(gwt_fit(d, &t, &p, &o, &f), GW_OK);
    double complex tp[4];
    gwt_true_poles(&t, tp);
    double pe = 0.0, ke = 0.0;
    const gwi_mimo_pair *p00 = &f->pair[gwi_pair_index(0, 0)];
    for (int m = 0; m < 4; ++m) {
        double best = INFINITY;
        for (int k = 0; k < 4; ++k)
            best = fmin(best, cabs(p00->pole[k] - tp[m]) / cabs(tp[m]));
        pe = fmax(pe, best);
    }
    for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) {
            double mx = 0.0, em = 0.0;
            for (int q = 0; q < GWT_NW; ++q) {
                double re[36], im[36];
                assert_int_equal(gw_radfit_mimo_eval(f, d->omega[q], re, im), GW_OK);
                int e = gwt_dofs[a] * 6 + gwt_dofs[b];
                double complex kf = re[e] + I * im[e];
                double complex k0 = gwt_kt(&t, a, b, I * d->omega[q]);
                mx = fmax(mx, cabs(k0));
                em = fmax(em, cabs(kf - k0));
            }
            ke = fmax(ke, em / mx);
        }
    print_message("noise 1e-3: poles within %.3g relative, K within %.3g of max|K|\n", pe, ke);
    assert_true(pe <= 5e-3);
    assert_true(ke <= 1.5e-3);
    gw_radfit_mimo_free(f);
    free(d);
}

/* A kernel made slightly non-passive at one resonance only: term 1 made
   lightly damped (z = 0.05, so it dominates Re K near 2.1 rad/s and is
   dominated by term 0 at both asymptotes), and its matrix M_1 moved along
   its smallest eigenvector v to the eigenvalue -frac x lambda_min(M_1). */
static void truth_local(gwt_truth *t, double frac)
{
    gwt_truth_init(t, 1.0);
    t->z[1] = 0.05;
    double Mv[9], ev[3];
    memcpy(Mv, t->M[1], sizeof Mv);
    assert_int_equal(LAPACKE_dsyev(LAPACK_COL_MAJOR, 'V', 'U', 3, Mv, 3, ev), 0);
    double d = ev[0] * (1.0 + frac);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            t->M[1][i * 3 + j] -= d * Mv[i] * Mv[j];
}

/* lambda_min of the two asymptotic coefficient matrices of the truth:
   Re K ~ w^2 sum M_m a_m 2 z_m / w_m^3 (w -> 0), sum M_m a_m 2 z_m w_m / w^2 (w -> inf) */
static double truth_asym_min(const gwt_truth *t)
{
    double lm = INFINITY;
    for (int which = 0; which < 2; ++which) {
        double C[9] = {0}, ev[3];
        for (int m = 0; m < 2; ++m) {
            double c = which ? t->a[m] * 2.0 * t->z[m] * t->w[m]
                             : t->a[m] * 2.0 * t->z[m] / (t->w[m] * t->w[m] * t->w[m]);
            for (int e = 0; e < 9; ++e)
                C[e] += c * t->M[m][e];
        }
        assert_int_equal(LAPACKE_dsyev(LAPACK_COL_MAJOR, 'N', 'U', 3, C, 3, ev), 0);
        double mx = fmax(fabs(ev[0]), fabs(ev[2]));
        lm = fmin(lm, ev[0] / mx);
    }
    return lm;
}

/* min over a dense grid of lambda_min(Herm K_truth(jw)) / max ||K|| */
static double truth_min_lam(const gwt_truth *t)
{
    double lm = INFINITY, km = 0.0;
    for (int g = 0; g <= 4000; ++g) {
        double w = 0.005 * pow(100.0 / 0.005, g / 4000.0), re[36] = {0}, im[36] = {0}, nrm;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
                double complex k = gwt_kt(t, a, b, I * w);
                re[gwt_dofs[a] * 6 + gwt_dofs[b]] = creal(k);
                im[gwt_dofs[a] * 6 + gwt_dofs[b]] = cimag(k);
            }
        lm = fmin(lm, gwt_herm_min(re, im, GWT_MASK, &nrm));
        km = fmax(km, nrm);
    }
    return lm / km;
}

static void test_repair_bound(void **state)
{
    (void)state;
    gwt_truth t;
    double frac = 0.05;
    for (int it = 0; it < 40; ++it) {
        truth_local(&t, frac);
        if (truth_min_lam(&t) < -2e-4)
            break;
        frac *= 1.25;
    }
    print_message("M_1 moved to -%.3g lambda_min(M_1): truth lambda_min / max||K|| = %.3g\n", frac,
                  truth_min_lam(&t));
    print_message("asymptotes: smallest relative eigenvalue %.3g\n", truth_asym_min(&t));
    assert_true(truth_asym_min(&t) > 0.0); /* both asymptotes passive: the violation is local */
    gwt_data *d = gwt_data_new(&t);
    gw_radfit_params p;
    params(&p, 0.999);
    gwi_mimo_opts o = vf_opts();
    gw_radfit_mimo *f0 = NULL, *f1 = NULL;
    p.enforce_passivity = 0;
    assert_int_equal(gwt_fit(d, &t, &p, &o, &f0), GW_OK);
    p.enforce_passivity = 1;
    assert_int_equal(gwt_fit(d, &t, &p, &o, &f1), GW_OK);
    /* congruence scaling D = diag(1 / sqrt(max |K_ii|)) of the data: the
       change of pair (i, j) relative to sqrt(max|K_ii| max|K_jj|) is the
       (i, j) entry of D dK D */
    double ds[6] = {0};
    for (int a = 0; a < 3; ++a) {
        double mx = 0.0;
        for (int q = 0; q < GWT_NW; ++q)
            mx = fmax(mx, cabs(gwt_kt(&t, a, a, I * d->omega[q])));
        ds[gwt_dofs[a]] = 1.0 / sqrt(mx);
    }
    double w0 = 0.0, w1 = 0.0;
    double eps = -min_lam(f0, ds, &w0);
    assert_true(eps > 0.0); /* the fit reproduces the violation */
    double lam1 = min_lam(f1, ds, &w1);
    /* the change, spectral norm, on the same dense grid */
    double ch = 0.0, kmax = 0.0;
    for (int g = 0; g <= 6000; ++g) {
        double w = 0.005 * pow(100.0 / 0.005, g / 6000.0), r0[36], i0[36], r1[36], i1[36];
        assert_int_equal(gw_radfit_mimo_eval(f0, w, r0, i0), GW_OK);
        assert_int_equal(gw_radfit_mimo_eval(f1, w, r1, i1), GW_OK);
        lapack_complex_double D[9], K[9];
        double sv[3], sup[3];
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
                int e = gwt_dofs[a] * 6 + gwt_dofs[b];
                double sc = ds[gwt_dofs[a]] * ds[gwt_dofs[b]];
                D[a + 3 * b] = sc * ((r1[e] - r0[e]) + I * (i1[e] - i0[e]));
                K[a + 3 * b] = sc * (r0[e] + I * i0[e]);
            }
        assert_int_equal(LAPACKE_zgesvd(LAPACK_COL_MAJOR, 'N', 'N', 3, 3, D, 3, sv, NULL, 1, NULL, 1, sup), 0);
        ch = fmax(ch, sv[0]);
        assert_int_equal(LAPACKE_zgesvd(LAPACK_COL_MAJOR, 'N', 'N', 3, 3, K, 3, sv, NULL, 1, NULL, 1, sup), 0);
        kmax = fmax(kmax, sv[0]);
    }
    print_message("violation eps = %.4g (%.3g of max||K||) at w = %.4g; repaired "
                  "lambda_min %.3g; change %.4g = %.3f x eps\n",
                  eps, eps / kmax, w0, lam1, ch, ch / eps);
    assert_true(lam1 >= -1e-9 * kmax);        /* passive (to rounding) */
    print_message("scaled: violation %.4g of max||D K D|| %.4g\n", eps, kmax);
    assert_true(ch >= eps * (1.0 - 1e-6));    /* the lower bound holds (consistency) */
    /* measured 1.014 x eps: the repair changes the fit by no more than 10 %
       beyond what any passive model must (its target lambda_min is 1e-5 of
       the local spectral radius, and the least-squares change spreads a
       little around w*) */
    assert_true(ch <= 1.1 * eps);
    gw_radfit_mimo_quality q = {.struct_size = sizeof q};
    assert_int_equal(gw_radfit_mimo_get_quality(f1, &q), GW_OK);
    assert_int_equal(q.repaired, 1);
    assert_true(q.margin_before < 0.0 && q.margin >= 0.0);
    /* each pair's report against the two models on the data points: scale
       = max |K_data|, repair_change = max |K_repaired - K_fit| / scale (the
       unrepaired fit f0 is the repair's starting point), error = max
       |K_repaired - K_data| / scale; repair_change_max the largest change.
       The report is over the points the pair's fit used (bad points
       removed), here every point: the spike rule keeps the (1,3)
       coupling's resonance peak at 2.12 rad/s (a resolved peak, half-power
       band 4.5 spacings; the rule before v0.3 dropped it as a spike and the
       report was 2.2 % below this recomputation). Asserted equal to 1e-9
       for every pair, which a change or error not divided by the scale
       (1e5 x) or over fewer points cannot meet. */
    double ai[36], chmax = 0.0;
    gw_assert_ok(gw_radfit_mimo_ainf(f1, ai));
    for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) {
            int e = gwt_dofs[a] * 6 + gwt_dofs[b];
            double sc = 0.0, cg = 0.0, er = 0.0;
            for (int qq = 0; qq < GWT_NW; ++qq) {
                double w = d->omega[qq], r0[36], i0[36], r1[36], i1[36];
                gw_assert_ok(gw_radfit_mimo_eval(f0, w, r0, i0));
                gw_assert_ok(gw_radfit_mimo_eval(f1, w, r1, i1));
                double kr = d->B[qq * 36 + e], ki = w * (d->A[qq * 36 + e] - ai[e]);
                sc = fmax(sc, hypot(kr, ki));
                cg = fmax(cg, hypot(r1[e] - r0[e], i1[e] - i0[e]));
                er = fmax(er, hypot(r1[e] - kr, i1[e] - ki));
            }
            gw_radfit_mimo_pair_report r = {.struct_size = sizeof r};
            gw_assert_ok(gw_radfit_mimo_get_pair_report(f1, gwt_dofs[a] + 1, gwt_dofs[b] + 1, &r));
            print_message("  (%d,%d): scale %.6g (recomputed %.6g), change %.6g (%.6g), error %.6g (%.6g)\n",
                          gwt_dofs[a] + 1, gwt_dofs[b] + 1, r.scale, sc, r.repair_change, cg / sc,
                          r.error, er / sc);
            gw_assert_near(r.scale, sc, 1e-12, 0);
            gw_assert_near(r.repair_change, cg / sc, 1e-9, 0);
            gw_assert_near(r.error, er / sc, 1e-9, 0);
            chmax = fmax(chmax, r.repair_change);
        }
    assert_true(chmax > 1e-4); /* a real repair */
    gw_assert_near(q.repair_change_max, chmax, 1e-12, 0);
    gw_radfit_mimo_free(f0);
    gw_radfit_mimo_free(f1);
    free(d);
}

/* forced asymptote matching (vf_tail = 3): every pair's leading
   coefficients of Re K equal the data's tail values, as constrained */
static void test_tail(void **state)
{
    (void)state;
    gwt_truth t;
    gwt_truth_init(&t, 1.0);
    gwt_data *d = gwt_data_new(&t);
    gw_radfit_params p;
    params(&p, 0.999);
    p.order_min = 6;
    p.order_max = 6;
    p.enforce_passivity = 0;
    gwi_mimo_opts o = vf_opts();
    o.vf_tail = 3;
    gw_radfit_mimo *f = NULL;
    assert_int_equal(gwt_fit(d, &t, &p, &o, &f), GW_OK);
    for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) {
            const gwi_mimo_pair *pp = &f->pair[gwi_pair_index(gwt_dofs[a], gwt_dofs[b])];
            size_t e = (size_t)(gwt_dofs[a] * 6 + gwt_dofs[b]);
            double top = 0.0, bot = 0.0, cinf = 0.0, c0 = 0.0, k0 = 0.0;
            for (int q = GWT_NW - 3; q < GWT_NW; ++q)
                top += d->B[(size_t)q * 36 + e] * d->omega[q] * d->omega[q] / 3.0;
            for (int q = 0; q < 3; ++q)
                bot += d->B[(size_t)q * 36 + e] / (d->omega[q] * d->omega[q]) / 3.0;
            for (size_t m = 0; m < pp->n; ++m) {
                cinf -= creal(pp->res[m] * pp->pole[m]);
                c0 += creal(pp->res[m] / (pp->pole[m] * pp->pole[m] * pp->pole[m]));
                k0 -= creal(pp->res[m] / pp->pole[m]);
            }
            assert_true(fabs(cinf - top) <= 1e-8 * fabs(top));
            assert_true(fabs(c0 - bot) <= 1e-8 * fabs(bot));
            double rmax = 0.0;
            for (size_t m = 0; m < pp->n; ++m)
                rmax = fmax(rmax, cabs(pp->res[m] / pp->pole[m]));
            assert_true(fabs(k0) <= 1e-10 * rmax); /* K(0) = 0 still */
        }
    gw_radfit_mimo_free(f);
    free(d);
}

/* the other weightings and pole-set choices recover the same model
   noise-free: uniform-K rows alone (vf_kmode 1), R^2 rows alone (0), the
   best-iteration pole set, poles started linearly over the band; each
   to 1e-6 of the true poles and residues like test_recover; bad option
   values are refused */
static void test_recover_modes(void **state)
{
    (void)state;
    gwt_truth t;
    gwt_truth_init(&t, 1.0);
    gwt_data *d = gwt_data_new(&t);
    gw_radfit_params p;
    params(&p, 0.999);
    for (int mode = 0; mode < 4; ++mode) {
        gwi_mimo_opts o = vf_opts();
        o.vf_kmode = mode == 0 ? 1 : mode == 1 ? 0 : 2;
        o.vf_best_iter = mode == 2;
        o.vf_start_lin = mode == 3;
        gw_radfit_mimo *f = NULL;
        assert_int_equal(gwt_fit(d, &t, &p, &o, &f), GW_OK);
        assert_recovered(f, &t, 0);
        gw_radfit_mimo_quality q = {.struct_size = sizeof q};
        assert_int_equal(gw_radfit_mimo_get_quality(f, &q), GW_OK);
        assert_int_equal(q.states, 12);
        assert_true(q.error_max_diagonal < 1e-6);
        gw_radfit_mimo_free(f);
    }
    gwi_mimo_opts o = vf_opts();
    gw_radfit_mimo *f = NULL;
    o.vf_kmode = 3;
    assert_int_equal(gwt_fit(d, &t, &p, &o, &f), GW_EINVAL);
    o = vf_opts();
    o.vf_iter_max = -1;
    assert_int_equal(gwt_fit(d, &t, &p, &o, &f), GW_EINVAL);
    o = vf_opts();
    o.vf_escalate = 11;
    assert_int_equal(gwt_fit(d, &t, &p, &o, &f), GW_EINVAL);
    assert_null(f);
    free(d);
}

static void test_bad_method(void **state)
{
    (void)state;
    gwt_truth t;
    gwt_truth_init(&t, 1.0);
    gwt_data *d = gwt_data_new(&t);
    gw_radfit_params p;
    params(&p, 0.999);
    gwi_mimo_opts o = vf_opts();
    o.method = (gw_radfit_method)7;
    gw_radfit_mimo *f = (gw_radfit_mimo *)0x1;
    assert_int_equal(gwt_fit(d, &t, &p, &o, &f), GW_EINVAL);
    assert_true(f == (gw_radfit_mimo *)0x1);
    gw_radfit_body_params bp;
    assert_int_equal(gw_radfit_body_params_init(NULL), GW_EINVAL);
    assert_int_equal(gw_radfit_body_params_init(&bp), GW_OK);
    assert_int_equal(bp.struct_size, sizeof bp);
    assert_int_equal(bp.method, GW_RADFIT_PER_PAIR);
    gw_radfit_mimo_quality q = {.struct_size = 0};
    assert_int_equal(gw_radfit_mimo_get_quality(NULL, &q), GW_EINVAL);
    free(d);
}

/* Lawson residues (gwi_vf_fit's out_law) on one element, the heave term
   of the truth (four poles) with noise 5e-3 of max|K|, fitted at order 3
   (a model error larger than the noise), rows uniform in K (kmode 1, A_inf
   known): for the same poles the LS residues minimise the RMS of
   |K - K_data| and the Lawson ones approach the minimax. Checked: the same
   poles and order; the Lawson RMS error >= the LS RMS error (LS
   optimality, to 1e-12 relative); the LS RMS error <= the Lawson largest
   error (RMS <= max for any residues, so the LS RMS is a lower bound of the
   minimax error); the Lawson largest error <= 0.9 x the LS one (measured
   0.0385 against 0.0481: 0.80 x). At order 2 (one pole pair, two real
   residue parameters, one of them fixed by K(0) = 0) there is nothing to
   trade and the two agree to 1e-3. */
static void test_lawson(void **state)
{
    (void)state;
    gwt_truth t;
    gwt_truth_init(&t, 1.0);
    static double A[GWT_NW], B[GWT_NW], om[GWT_NW];
    static unsigned char keep[GWT_NW];
    unsigned long long lcg = 777;
    double mx = 0.0;
    for (int q = 0; q < GWT_NW; ++q) {
        om[q] = 0.05 * pow(8.0 / 0.05, q / (GWT_NW - 1.0));
        mx = fmax(mx, cabs(gwt_kt(&t, 1, 1, I * om[q])));
    }
    double ma = 0.0, mb = 0.0;
    for (int q = 0; q < GWT_NW; ++q) {
        double u[2];
        for (int k = 0; k < 2; ++k) {
            lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
            u[k] = 2.0 * ((double)(lcg >> 11) / 9007199254740992.0) - 1.0;
        }
        double complex k0 = gwt_kt(&t, 1, 1, I * om[q]);
        B[q] = creal(k0) + 5e-3 * mx * u[0];
        A[q] = t.ainf[2 * 6 + 2] + (cimag(k0) + 5e-3 * mx * u[1]) / om[q];
        keep[q] = 1;
        ma += A[q] / GWT_NW;
        mb += B[q] / GWT_NW;
    }
    gwi_vf_in *in = calloc(1, sizeof(*in));
    gwi_vf_out *o = malloc(2 * sizeof(*o));
    assert_non_null(in);
    assert_non_null(o);
    in->nw = GWT_NW;
    in->omega = om;
    in->ne = 1;
    in->A[0] = A;
    in->B[0] = B;
    in->keep[0] = keep;
    for (int q = 0; q < GWT_NW; ++q) {
        in->sst_a[0] += (A[q] - ma) * (A[q] - ma);
        in->sst_b[0] += (B[q] - mb) * (B[q] - mb);
    }
    in->ainf[0] = t.ainf[2 * 6 + 2];
    in->scale[0] = mx;
    in->npts[0] = GWT_NW;
    in->known = 1;
    in->kmode = 1;
    in->lawson = 30;
    gw_radfit_params p;
    params(&p, 0.99);
    p.order_min = 3;
    p.order_max = 3;
    assert_int_equal(gwi_vf_fit(in, &p, 0.9, &o[0], &o[1]), GW_OK);
    assert_int_equal(o[1].n, o[0].n);
    for (size_t m = 0; m < o[0].n; ++m)
        assert_true(o[1].pole[m] == o[0].pole[m]);
    double rms[2] = {0.0, 0.0}, emax[2] = {0.0, 0.0};
    for (int v = 0; v < 2; ++v) {
        for (int q = 0; q < GWT_NW; ++q) {
            double complex k = 0.0;
            for (size_t m = 0; m < o[v].n; ++m)
                k += o[v].res[0][m] / (I * om[q] - o[v].pole[m]);
            double complex kd = B[q] + I * om[q] * (A[q] - in->ainf[0]);
            double e = cabs(k - kd) / mx;
            rms[v] += e * e / GWT_NW;
            emax[v] = fmax(emax[v], e);
        }
        rms[v] = sqrt(rms[v]);
    }
    print_message("Lawson: largest error %.4g (LS %.4g), RMS %.4g (LS %.4g), of max|K|\n", emax[1],
                  emax[0], rms[1], rms[0]);
    assert_true(fabs(emax[0] - o[0].err_max) <= 1e-9);
    /* the fit's own R^2 of A and B (what the order rule reads: o->r2a, r2b,
       r2_min), recomputed from its poles and residues: 1 - SSE / SST about
       the data's mean, A's model A_inf + Im K / w */
    {
        double ea = 0.0, eb = 0.0, sa = 0.0, sb = 0.0;
        for (int q = 0; q < GWT_NW; ++q) {
            double complex k = 0.0;
            for (size_t m = 0; m < o[0].n; ++m)
                k += o[0].res[0][m] / (I * om[q] - o[0].pole[m]);
            double am = o[0].ainf[0] + cimag(k) / om[q], bm = creal(k);
            ea += (A[q] - am) * (A[q] - am);
            eb += (B[q] - bm) * (B[q] - bm);
            sa += (A[q] - ma) * (A[q] - ma);
            sb += (B[q] - mb) * (B[q] - mb);
        }
        double r2a = 1.0 - ea / sa, r2b = 1.0 - eb / sb;
        print_message("LS fit: R2_A %.9f (recomputed %.9f), R2_B %.9f (%.9f)\n", o[0].r2a[0], r2a,
                      o[0].r2b[0], r2b);
        assert_true(r2a < 1.0 - 1e-6 && r2b < 1.0 - 1e-6); /* the noise: not an exact fit */
        gw_assert_near(o[0].r2a[0], r2a, 1e-9, 1e-9 * (1.0 - r2a));
        gw_assert_near(o[0].r2b[0], r2b, 1e-9, 1e-9 * (1.0 - r2b));
        assert_true(o[0].r2_min == fmin(o[0].r2a[0], o[0].r2b[0]));
    }
    assert_true(rms[1] >= rms[0] * (1.0 - 1e-12));
    assert_true(rms[0] <= emax[1]);
    assert_true(emax[1] <= 0.9 * emax[0]);
    /* out_law needs in->lawson >= 1 */
    in->lawson = 0;
    assert_int_equal(gwi_vf_fit(in, &p, 0.9, &o[0], &o[1]), GW_EINVAL);
    free(in);
    free(o);
}

/* R^2 = 1 - SSE/SST of A and of B of each pair (radfit.h), recomputed from the
   data and gw_radfit_mimo_eval, for a fit of too low an order (2 poles for a
   4-pole truth: 1 - R^2 well above rounding): r2_* after the repair always,
   r2_*_fit (the vector fit's own figure) where the pair was not repaired
   (repair_change 0: the fitted model is the one evaluated). */
static void test_r2_truth(void **state)
{
    (void)state;
    gwt_truth t;
    gwt_truth_init(&t, 1.0);
    gwt_data *d = gwt_data_new(&t);
    gw_radfit_params p;
    params(&p, 0.01);
    p.order_min = p.order_max = 2;
    gwi_mimo_opts o = vf_opts();
    gw_radfit_mimo *f = NULL;
    assert_int_equal(gwt_fit(d, &t, &p, &o, &f), GW_OK);
    double ai[36];
    gw_assert_ok(gw_radfit_mimo_ainf(f, ai));
    static double re[GWT_NW][36], im[GWT_NW][36];
    for (int q = 0; q < GWT_NW; ++q)
        gw_assert_ok(gw_radfit_mimo_eval(f, d->omega[q], re[q], im[q]));
    int unrepaired = 0;
    for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) {
            int e = gwt_dofs[a] * 6 + gwt_dofs[b];
            double ma = 0.0, mb = 0.0, ea = 0.0, eb = 0.0, sa = 0.0, sb = 0.0;
            for (int q = 0; q < GWT_NW; ++q) {
                ma += d->A[q * 36 + e] / GWT_NW;
                mb += d->B[q * 36 + e] / GWT_NW;
            }
            for (int q = 0; q < GWT_NW; ++q) {
                double w = d->omega[q], A = d->A[q * 36 + e], B = d->B[q * 36 + e];
                double am = ai[e] + im[q][e] / w, bm = re[q][e];
                ea += (A - am) * (A - am);
                eb += (B - bm) * (B - bm);
                sa += (A - ma) * (A - ma);
                sb += (B - mb) * (B - mb);
            }
            double r2a = 1.0 - ea / sa, r2b = 1.0 - eb / sb;
            gw_radfit_mimo_pair_report r = {.struct_size = sizeof r};
            gw_assert_ok(gw_radfit_mimo_get_pair_report(f, gwt_dofs[a] + 1, gwt_dofs[b] + 1, &r));
            print_message("  (%d,%d): order %zu, R2_A %.9f (recomputed %.9f, fit %.9f), R2_B %.9f "
                          "(%.9f, fit %.9f), repair change %.3g\n",
                          gwt_dofs[a] + 1, gwt_dofs[b] + 1, r.order, r.r2_added_mass, r2a,
                          r.r2_added_mass_fit, r.r2_damping, r2b, r.r2_damping_fit, r.repair_change);
            assert_int_equal(r.order, 2);
            assert_true(r2a < 1.0 - 1e-6 || r2b < 1.0 - 1e-6); /* not an exact fit */
            gw_assert_near(r.r2_added_mass, r2a, 1e-9, 1e-9 * (1.0 - r2a));
            gw_assert_near(r.r2_damping, r2b, 1e-9, 1e-9 * (1.0 - r2b));
            if (a == b) {
                /* the SISO margin min Re K_ii / max |K_ii| of gw_radfit_mimo_pair_quality,
                   on 0.01x..100x the band (recomputed on a 10x finer log grid) */
                gw_radfit_quality pq = {.struct_size = sizeof pq};
                gw_assert_ok(gw_radfit_mimo_pair_quality(f, gwt_dofs[a] + 1, gwt_dofs[a] + 1, &pq));
                double lo = 0.01 * d->omega[0], hi = 100.0 * d->omega[GWT_NW - 1];
                double mn = INFINITY, mk = 0.0, kr[36], ki[36];
                for (int g = 0; g <= 6000; ++g) {
                    gw_assert_ok(gw_radfit_mimo_eval(f, lo * pow(hi / lo, g / 6000.0), kr, ki));
                    mn = fmin(mn, kr[e]);
                    mk = fmax(mk, hypot(kr[e], ki[e]));
                }
                print_message("        margin %.6g (recomputed %.6g)\n", pq.passivity_margin, mn / mk);
                gw_assert_near(pq.passivity_margin, mn / mk, 0.02, 0);
                gw_assert_near(pq.r2_added_mass, r2a, 1e-9, 1e-9 * (1.0 - r2a));
                gw_assert_near(pq.r2_damping, r2b, 1e-9, 1e-9 * (1.0 - r2b));
            }
            if (r.repair_change == 0.0) {
                unrepaired++;
                gw_assert_near(r.r2_added_mass_fit, r2a, 1e-9, 1e-9 * (1.0 - r2a));
                gw_assert_near(r.r2_damping_fit, r2b, 1e-9, 1e-9 * (1.0 - r2b));
            }
        }
    assert_true(unrepaired > 0);
    gw_radfit_mimo_free(f);
    free(d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_recover),
        cmocka_unit_test(test_noise),
        cmocka_unit_test(test_repair_bound),
        cmocka_unit_test(test_tail),
        cmocka_unit_test(test_recover_modes),
        cmocka_unit_test(test_bad_method),
        cmocka_unit_test(test_lawson),
        cmocka_unit_test(test_r2_truth),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
