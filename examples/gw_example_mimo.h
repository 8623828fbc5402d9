/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Whole-body (MIMO) radiation fit helpers shared by hydro_info and
 * fit_radiation (not part of the library): the --dofs mask parser, the log
 * callback that remembers the frequencies each diagonal fit dropped, the
 * per-pair order read from the state-space view, and the pair table.
 */
#ifndef GW_EXAMPLE_MIMO_H
#define GW_EXAMPLE_MIMO_H

#include <gyrowec/gyrowec.h>
#include <gyrowec/bem.h>
#include <gyrowec/radfit.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#define GWX_MAX_DROPPED 128

/* Log sink of the whole-body fit: prints (all messages when verbose, else
 * only warnings and errors) and records the points "radfit: dropped w = ..."
 * of each diagonal pair, which the pair fits report as
 * "mimo pair (i,i): radfit: dropped w = W rad/s: ...". */
typedef struct gwx_mimo_log {
    int verbose;
    size_t ndrop[6];
    double wdrop[6][GWX_MAX_DROPPED];
    double neg_ratio[6][6]; /* dropped as negligible: max|K| relative to its reference; 0 = not */
    int unfit[6][6];        /* coupling dropped because it could not be fitted */
} gwx_mimo_log;

static inline void gwx_mimo_log_fn(void *user, gw_status s, const char *msg)
{
    gwx_mimo_log *l = (gwx_mimo_log *)user;
    int i = 0, j = 0;
    double w = 0.0;
    double mk = 0.0;
    if (l && sscanf(msg, "mimo pair (%d,%d): radfit: dropped w = %lf", &i, &j, &w) == 3 &&
        i == j && i >= 1 && i <= 6 && l->ndrop[i - 1] < GWX_MAX_DROPPED)
        l->wdrop[i - 1][l->ndrop[i - 1]++] = w;
    else if (l && sscanf(msg, "mimo: pair (%d,%d) dropped: max|K| = %lf is %lf", &i, &j, &mk, &w) == 4 &&
             i >= 1 && i <= 6 && j >= 1 && j <= 6)
        l->neg_ratio[i - 1][j - 1] = l->neg_ratio[j - 1][i - 1] = w > 0 ? w : 1e-300;
    else if (l && sscanf(msg, "mimo: WARNING coupling pair (%d,%d)", &i, &j) == 2 && i >= 1 &&
             i <= 6 && j >= 1 && j <= 6)
        l->unfit[i - 1][j - 1] = l->unfit[j - 1][i - 1] = 1;
    if ((l && l->verbose) || s != GW_OK)
        fprintf(stderr, "  %s %s\n", s == GW_OK ? "." : "!", msg);
}

/* 1 when omega was dropped by the fit of diagonal DOF d (0-based). */
static inline int gwx_mimo_dropped(const gwx_mimo_log *l, int d, double omega)
{
    for (size_t k = 0; k < l->ndrop[d]; ++k)
        if (fabs(l->wdrop[d][k] - omega) <= 1e-5 * fabs(omega)) return 1;
    return 0;
}

/* --dofs: "all", or DOF numbers 1..6 (surge..yaw) with optional commas,
 * e.g. "135" or "1,3,5". 0 on success. */
static inline int gwx_parse_dofs(const char *s, unsigned *mask)
{
    unsigned m = 0;
    if (!s || !*s) return -1;
    if (strcmp(s, "all") == 0) {
        *mask = GW_DOF_ALL;
        return 0;
    }
    for (const char *c = s; *c; ++c) {
        if (*c == ',') continue;
        if (*c < '1' || *c > '6') return -1;
        m |= 1u << (*c - '1');
    }
    if (m == 0) return -1;
    *mask = m;
    return 0;
}

/* Order of each pair from the state-space view (gw_radfit_mimo_radiation
 * documents the layout: modal 1x1 / 2x2 blocks, each driven by one DOF
 * velocity [column of B] and feeding one DOF [row of C]; a coupling pair is
 * realised twice). ord[i][j]: states with input j and output i. */
static inline void gwx_mimo_pair_orders(const gw_radfit_mimo *f, size_t ord[6][6])
{
    gw_radiation_mimo v = {.struct_size = sizeof v};
    memset(ord, 0, 36 * sizeof ord[0][0]);
    if (gw_radfit_mimo_radiation(f, &v) != GW_OK) return;
    size_t n = v.order;
    for (size_t s = 0; s < n;) {
        size_t bs = (s + 1 < n && v.a[s * n + s + 1] != 0) ? 2 : 1;
        int in = -1, out = -1;
        for (int d = 0; d < 6 && in < 0; ++d)
            for (size_t k = s; k < s + bs; ++k)
                if (v.b[k * 6 + (size_t)d] != 0) in = d;
        for (int d = 0; d < 6 && out < 0; ++d)
            for (size_t k = s; k < s + bs; ++k)
                if (v.c[(size_t)d * n + k] != 0) out = d;
        if (in >= 0) ord[out >= 0 ? out : in][in] += bs;
        s += bs;
    }
}

static const char *const gwx_dof_name[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

static inline const char *gwx_unit_a(int i, int j) /* DOFs 1..6 */
{
    int r = (i > 3) + (j > 3);
    return r == 0 ? "kg" : r == 1 ? "kg m" : "kg m^2";
}
static inline const char *gwx_unit_b(int i, int j)
{
    int r = (i > 3) + (j > 3);
    return r == 0 ? "N s/m" : r == 1 ? "N s" : "N m s/rad";
}

/* The pair table, total states, MIMO margin and A_inf of a whole-body fit.
 * lg: the log of the fit (drop reasons), or NULL. Returns 1 when every
 * fitted pair is stable and the margin is >= 0. */
static inline int gwx_mimo_report(FILE *o, const gw_radfit_mimo *f, unsigned mask,
                                  const gwx_mimo_log *lg)
{
    size_t ord[6][6];
    gwx_mimo_pair_orders(f, ord);
    int all_stable = 1;
    size_t nfit = 0, ndrop = 0;
    fprintf(o, "\n  pair  DOFs           status     order  R2(A)    R2(B)    max Re(p) [rad/s]  "
               "stable  SISO margin  error    repair\n");
    for (int i = 1; i <= 6; ++i)
        for (int j = i; j <= 6; ++j) {
            if (!(mask & (1u << (i - 1))) || !(mask & (1u << (j - 1)))) continue;
            gw_radfit_quality q = {.struct_size = sizeof q};
            char dn[32];
            snprintf(dn, sizeof dn, "%s-%s", gwx_dof_name[i - 1], gwx_dof_name[j - 1]);
            if (gw_radfit_mimo_pair_quality(f, i, j, &q) != GW_OK) {
                double r = lg ? lg->neg_ratio[i - 1][j - 1] : 0.0;
                if (r > 0)
                    fprintf(o, "  %d%d    %-14s dropped    negligible: max|K| %.2g of its reference (< 1e-3)\n",
                            i, j, dn, r);
                else if (lg && lg->unfit[i - 1][j - 1])
                    fprintf(o, "  %d%d    %-14s dropped    could not be fitted (warning logged)\n", i,
                            j, dn);
                else
                    fprintf(o, "  %d%d    %-14s dropped    (see the log: --verbose)\n", i, j, dn);
                ++ndrop;
                continue;
            }
            ++nfit;
            int stable = q.max_pole_real < 0;
            all_stable &= stable;
            char sm[24];
            if (isnan(q.passivity_margin)) snprintf(sm, sizeof sm, "- (coupling)");
            else snprintf(sm, sizeof sm, "%.3g", q.passivity_margin);
            gw_radfit_mimo_pair_report pr = {.struct_size = sizeof pr};
            size_t po = ord[i - 1][j - 1];
            double er = NAN, rc = NAN;
            if (gw_radfit_mimo_get_pair_report(f, i, j, &pr) == GW_OK) {
                po = pr.order;
                er = pr.error;
                rc = pr.repair_change;
            }
            fprintf(o, "  %d%d    %-14s fitted     %5zu  %.5f  %.5f  %17.4g  %-6s  %-11s  %6.2f%%  %6.2f%%\n",
                    i, j, dn, po, q.r2_added_mass, q.r2_damping, q.max_pole_real,
                    stable ? "yes" : "NO", sm, 100.0 * er, 100.0 * rc);
        }
    gw_radiation_mimo v = {.struct_size = sizeof v};
    (void)gw_radfit_mimo_radiation(f, &v);
    double margin = NAN, ai[36];
    (void)gw_radfit_mimo_margin(f, &margin);
    fprintf(o, "\n  pairs           %zu fitted, %zu dropped\n", nfit, ndrop);
    gw_radfit_mimo_quality mq = {.struct_size = sizeof mq};
    if (gw_radfit_mimo_get_quality(f, &mq) == GW_OK) {
        fprintf(o, "  total states    %zu (%s, %zu pole sets)\n", v.order,
                mq.method == GW_RADFIT_VECFIT ? "vecfit: DOFs x order per coupled group"
                                              : "per-pair: diagonal pairs once, couplings twice",
                mq.pole_sets);
        fprintf(o, "  error           max_w |K - K_data| / max|K_data| per pair (column 'error'); "
                   "largest diagonal %.2f %%\n", 100.0 * mq.error_max_diagonal);
        fprintf(o, "  repair          %s; largest change %.2f %% of a pair's max|K|; margin before %.3g\n",
                mq.repaired ? "passivity repaired" : "no repair needed", 100.0 * mq.repair_change_max,
                mq.margin_before);
        fprintf(o, "  A_inf           %s\n", mq.ainf_estimated ? "estimated with the fit" : "from the data");
    } else {
        fprintf(o, "  total states    %zu\n", v.order);
    }
    fprintf(o, "  stable          %s\n", all_stable ? "yes (every pair)" : "NO");
    fprintf(o, "  MIMO margin     %.4g (min lambda_min(Herm K) / max ||K||; >= 0 passive: %s)\n",
            margin, margin >= 0 ? "passive" : "NOT passive");
    if (gw_radfit_mimo_ainf(f, ai) == GW_OK) {
        fprintf(o, "  A_inf used      [kg, kg m, kg m^2], rows/columns of the active DOFs:\n");
        for (int i = 0; i < 6; ++i) {
            if (!(mask & (1u << i))) continue;
            fprintf(o, "    %-6s", gwx_dof_name[i]);
            for (int j = 0; j < 6; ++j)
                if (mask & (1u << j)) fprintf(o, " %12.5g", ai[6 * i + j]);
            fprintf(o, "\n");
        }
    }
    return all_stable && margin >= 0;
}

#endif /* GW_EXAMPLE_MIMO_H */
