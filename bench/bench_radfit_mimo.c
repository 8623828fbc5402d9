/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * bench_radfit_mimo: the two whole-body radiation methods (GW_RADFIT_VECFIT,
 * shared poles; GW_RADFIT_PER_PAIR, v0.2) on the shared raw files (FPSO WAMIT
 * .1/.3/.hst, cylinder WAMIT .out, ellipsoid Capytaine .nc), six DOFs, the
 * default gw_radfit_params (as buoy_6dof): states, the largest error of a
 * diagonal and of a coupling pair against the data (max_w |K - K_data| /
 * max |K_data| of the pair), the largest change of the passivity repair
 * (same measure), the smallest R^2 before/after the repair, the MIMO margin
 * and the seconds per fit, median of 5 repeats, as process CPU time and as
 * wall time (a multithreaded BLAS counts its worker threads' CPU time too:
 * OpenBLAS's pthread build doubles the FPSO's CPU seconds at 2 threads for
 * about the same wall time; OPENBLAS_NUM_THREADS=1 makes the two agree on an
 * idle machine); the files are
 * loaded pair by pair with gw_hydro_load into n x 36 arrays, not timed).
 * Targets (issue 24): fit < 0.5 s per body; ellipsoid <= 24 states, diagonal
 * error <= 2 %, repair change <= 1 %; FPSO <= 60 states.
 * Usage: bench_radfit_mimo [-v] [DATA_DIR] (default: $GW_DATA_DIR, else
 * ../shared/data beside the source tree); -v: the per-pair table (stderr),
 * -vv: also the fit's log; -np: without the passivity repair; -kw K: vecfit
 * misfit (1 - R2_B) + (1 - R2_A) + K mean|dK|^2 / max|K|^2; -room X: vecfit groups aim R^2 >= 1 - X (1 - r2_min);
 * -body K: only file K (0 FPSO, 1 cylinder, 2 ellipsoid); -orders LO HI:
 * the order range of p; -mask M: active DOFs (GW_DOF_* bits, default all);
 * -est: A_inf estimated even when the file has it; -kmode 1: vecfit rows
 * weighted uniformly in K / max|K| per pair instead of by R^2;
 * -law N: vecfit Lawson steps of the minimax residue candidates (default 20, 0: none);
 * -laworder: the Lawson candidates choose their own order by the R^2 rule; -wcut W: also
 * the largest diagonal error on w <= W only;
 * -rank T: vecfit rank-reduction tolerance (gwi_mimo_opts.vf_rank_tol, default 0.025;
 * < 0: the per-column realisation, no reduction); -ranklaw N: Lawson steps of its
 * scalar refit (default 0); -rankgn N, -polishlaw N: Gauss-Newton and Lawson steps
 * of the polish of each kept reduction (and of one-DOF groups; default 15, 3; 0 0: none); -cut W1 W2: the frequencies in [W1, W2] removed from
 * the data before fitting (an experiment on where an error floor comes from);
 * -choice C: vecfit's choice between a group's variants (gwi_mimo_opts.vf_choice:
 * 0 the largest, 1 the mean of the pairs' errors after the repair; default 1);
 * -weak X: couplings below X sqrt(max|K_ii| max|K_jj|) weighted by their size in
 * that choice (vf_weak_rel, default 0.1); -weakfit: that weight in the fit too
 * (vf_weak_fit); -aug N M: N extra poles with residues on the pairs within the
 * DOFs of mask M alone (bit i: DOF i, 0-based; one group), fitted to their
 * residual after the group fits (vf_aug, vf_aug_set; repeatable up to 4 times,
 * default none); -offrel X: the coupling drop threshold (off_rel, default 1e-3);
 * -dump DIR: per pair the residual against the data, one file per body,
 * method and pair (DIR/<body>_<method>_<ij>.txt: w, A, B data, A, B model,
 * |K - K_data| / max|K_data|).
 */
#include <gyrowec/gyrowec.h>
#include "radfit/mimo_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts); /* CPU time: the VM is shared */
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static double wall_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts); /* wall time: what a caller waits */
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

typedef struct body {
    size_t n;
    double *omega, *A, *B, ainf[36];
    int has_ainf;
} body;

static int load(const char *path, body *d)
{
    memset(d, 0, sizeof(*d));
    for (int i = 1; i <= 6; ++i)
        for (int j = 1; j <= 6; ++j) {
            gw_hydro_load_params lp;
            gw_hydro_load_params_init(&lp);
            lp.dof_i = i;
            lp.dof_j = j;
            gw_hydro *h = NULL;
            if (gw_hydro_load(path, &lp, &h) != GW_OK)
                continue; /* pair absent: zero */
            size_t n = gw_hydro_size(h);
            if (!d->omega) {
                d->n = n;
                d->omega = calloc(n, sizeof(double));
                d->A = calloc(36 * n, sizeof(double));
                d->B = calloc(36 * n, sizeof(double));
                if (!d->omega || !d->A || !d->B)
                    return 0;
            }
            if (n != d->n)
                return 0;
            for (size_t q = 0; q < n; ++q) {
                double w, a, b;
                gw_hydro_get(h, q, &w, &a, &b);
                d->omega[q] = w;
                d->A[q * 36 + (size_t)((i - 1) * 6 + j - 1)] = a;
                d->B[q * 36 + (size_t)((i - 1) * 6 + j - 1)] = b;
            }
            double ai;
            if (gw_hydro_ainf(h, &ai)) {
                d->ainf[(i - 1) * 6 + j - 1] = ai;
                d->has_ainf = 1;
            }
            gw_hydro_free(h);
        }
    return d->omega != NULL;
}

static void logfn(void *u, gw_status s, const char *m)
{
    (void)u;
    (void)s;
    fprintf(stderr, "    %s\n", m);
}

int main(int argc, char **argv)
{
    int verbose = 0, vlog = 0, nopass = 0;
    const char *dump = NULL;
    int only = -1, omin = 0, omax = 0;
    unsigned mask = GW_DOF_ALL;
    int kmode = 2, est = 0, lin = 0, itmax = 0, bestit = 0, esc = 0, law = -1, laword = 0;
    double wcut = 0.0;
    double kw = 0.0;
    double room = 0.3;
    unsigned tail = 7;
    int ai = 1;
    double rtol = NAN, cut_lo = 0.0, cut_hi = 0.0, offrel = NAN, weak = NAN;
    int vsel = -1, weakfit = 0, aug[4] = {0}, naug = 0;
    unsigned augmask[4] = {0};
    int rlaw = -1, rgn = -1, rpl = -1;
    while (ai < argc && argv[ai][0] == '-') {
        if (strcmp(argv[ai], "--help") == 0 || strcmp(argv[ai], "-h") == 0) {
            printf("usage: bench_radfit_mimo [options] [DATA_DIR]\n"
                   "  DATA_DIR      shared data folder (default $GW_DATA_DIR, else ../shared/data)\n"
                   "  -v, -vv       per-pair table (stderr); also the fit's log\n"
                   "  -body K       only file K (0 FPSO, 1 cylinder, 2 ellipsoid)\n"
                   "  -mask M       active DOFs (GW_DOF_* bits, default all)\n"
                   "  -orders LO HI order range of the fits (default 2 12)\n"
                   "  -np           no passivity repair\n"
                   "  -est          A_inf estimated even when the file has it\n"
                   "  -kw K, -room X, -kmode 1, -tail T, -lin, -iter N, -best, -esc N\n"
                   "                vecfit internals (see the source header)\n"
                   "  -law N        vecfit Lawson steps of the minimax candidates (default 20)\n"
                   "  -laworder     Lawson candidates choose their own order\n"
                   "  -rank T       vecfit rank-reduction tolerance [of max|K_ii|] (default 0.025,\n"
                   "                < 0: per-column realisation)\n"
                   "  -ranklaw N    Lawson steps of the reduction's refit (default 0)\n"
                   "  -rankgn N     Gauss-Newton steps of the reduction's polish (default 15)\n"
                   "  -polishlaw N  Lawson steps of the reduction's polish (default 3)\n"
                   "  -choice C     vecfit: a group's variant chosen by 0 the largest, 1 the mean\n"
                   "                (default) of its pairs' errors\n"
                   "  -weak X       vecfit: couplings below X sqrt(max|K_ii| max|K_jj|) count in the\n"
                   "                choice in proportion to their size (default 0.1; 0: alike)\n"
                   "  -weakfit      vecfit: that weight also in the fit (relocation, order rule)\n"
                   "  -aug N M      vecfit: N extra poles on the pairs within the DOFs of mask M\n"
                   "                (bit i: DOF i, 0-based; one group), fitted to their residual;\n"
                   "                up to 4 times (default: none)\n"
                   "  -offrel X     coupling drop threshold (default 1e-3)\n"
                   "  -cut W1 W2    frequencies in [W1, W2] rad/s removed before fitting\n"
                   "  -wcut W       also the largest diagonal error on w <= W rad/s\n"
                   "  -dump DIR     per-pair residual files into DIR (must exist)\n");
            return 0;
        }
        if (strcmp(argv[ai], "-v") == 0)
            verbose = 1;
        else if (strcmp(argv[ai], "-vv") == 0)
            verbose = vlog = 1;
        else if (strcmp(argv[ai], "-dump") == 0 && ai + 1 < argc)
            dump = argv[++ai];
        else if (strcmp(argv[ai], "-body") == 0 && ai + 1 < argc)
            only = atoi(argv[++ai]);
        else if (strcmp(argv[ai], "-orders") == 0 && ai + 2 < argc) {
            omin = atoi(argv[++ai]);
            omax = atoi(argv[++ai]);
        } else if (strcmp(argv[ai], "-mask") == 0 && ai + 1 < argc)
            mask = (unsigned)strtoul(argv[++ai], NULL, 0);
        else if (strcmp(argv[ai], "-kmode") == 0 && ai + 1 < argc)
            kmode = atoi(argv[++ai]);
        else if (strcmp(argv[ai], "-est") == 0)
            est = 1;
        else if (strcmp(argv[ai], "-lin") == 0)
            lin = 1;
        else if (strcmp(argv[ai], "-iter") == 0 && ai + 1 < argc)
            itmax = atoi(argv[++ai]);
        else if (strcmp(argv[ai], "-best") == 0)
            bestit = 1;
        else if (strcmp(argv[ai], "-esc") == 0 && ai + 1 < argc)
            esc = atoi(argv[++ai]);
        else if (strcmp(argv[ai], "-law") == 0 && ai + 1 < argc)
            law = atoi(argv[++ai]);
        else if (strcmp(argv[ai], "-laworder") == 0)
            laword = 1;
        else if (strcmp(argv[ai], "-wcut") == 0 && ai + 1 < argc)
            wcut = atof(argv[++ai]);
        else if (strcmp(argv[ai], "-cut") == 0 && ai + 2 < argc) {
            cut_lo = atof(argv[++ai]);
            cut_hi = atof(argv[++ai]);
        } else if (strcmp(argv[ai], "-rank") == 0 && ai + 1 < argc)
            rtol = atof(argv[++ai]);
        else if (strcmp(argv[ai], "-ranklaw") == 0 && ai + 1 < argc)
            rlaw = atoi(argv[++ai]);
        else if (strcmp(argv[ai], "-rankgn") == 0 && ai + 1 < argc)
            rgn = atoi(argv[++ai]);
        else if (strcmp(argv[ai], "-polishlaw") == 0 && ai + 1 < argc)
            rpl = atoi(argv[++ai]);
        else if (strcmp(argv[ai], "-choice") == 0 && ai + 1 < argc)
            vsel = atoi(argv[++ai]);
        else if (strcmp(argv[ai], "-weakfit") == 0)
            weakfit = 1;
        else if (strcmp(argv[ai], "-aug") == 0 && ai + 2 < argc && naug < 4) {
            aug[naug] = atoi(argv[++ai]);
            augmask[naug++] = (unsigned)strtoul(argv[++ai], NULL, 0);
        } else if (strcmp(argv[ai], "-weak") == 0 && ai + 1 < argc)
            weak = atof(argv[++ai]);
        else if (strcmp(argv[ai], "-offrel") == 0 && ai + 1 < argc)
            offrel = atof(argv[++ai]);
        else if (strcmp(argv[ai], "-np") == 0)
            nopass = 1;
        else if (strcmp(argv[ai], "-kw") == 0 && ai + 1 < argc)
            kw = atof(argv[++ai]);
        else if (strcmp(argv[ai], "-tail") == 0 && ai + 1 < argc)
            tail = (unsigned)atoi(argv[++ai]);
        else if (strcmp(argv[ai], "-room") == 0 && ai + 1 < argc)
            room = atof(argv[++ai]);
        ai++;
    }
    const char *dir = ai < argc ? argv[ai] : getenv("GW_DATA_DIR");
    char def[2048];
    if (!dir) {
        snprintf(def, sizeof(def), "%s", __FILE__);
        char *slash = strrchr(def, '/');
        if (slash)
            *slash = '\0';
        strncat(def, "/../../shared/data", sizeof(def) - strlen(def) - 1);
        dir = def;
    }
    const char *files[3] = {"hydro/raw/wamit_numeric_fpso/fpso.1",
                            "hydro/raw/wamit_out_cylinder/cyl.out",
                            "hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc"};
    printf("| body | method | pole sets | states | max diag error | max coupling error | max repair change | "
           "min R2 fit -> repaired | margin | CPU s per fit | wall s per fit |\n");
    printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    int worst = 0, worst_wall = 0;
    for (int fi = 0; fi < 3; ++fi) {
        if (only >= 0 && fi != only)
            continue;
        char path[4096];
        snprintf(path, sizeof(path), "%s/%s", dir, files[fi]);
        body d;
        if (!load(path, &d)) {
            fprintf(stderr, "cannot load %s (skipped)\n", path);
            continue;
        }
        if (cut_hi > cut_lo) {
            /* -cut W1 W2: the frequencies in [W1, W2] removed (a data
               experiment: is the error floor there?) */
            size_t k = 0;
            for (size_t q = 0; q < d.n; ++q) {
                if (d.omega[q] >= cut_lo && d.omega[q] <= cut_hi)
                    continue;
                d.omega[k] = d.omega[q];
                memmove(d.A + k * 36, d.A + q * 36, 36 * sizeof(double));
                memmove(d.B + k * 36, d.B + q * 36, 36 * sizeof(double));
                k++;
            }
            d.n = k;
        }
        for (int me = 0; me < 2; ++me) {
            gw_radfit_params p;
            gw_radfit_params_init(&p);
            if (vlog)
                p.log = logfn;
            if (nopass)
                p.enforce_passivity = 0;
            if (est)
                p.ainf_mode = GW_AINF_ESTIMATE;
            if (omin > 0) {
                p.order_min = omin;
                p.order_max = omax;
            }
            gwi_mimo_opts mo;
            gwi_mimo_opts_init(&mo);
            mo.method = me == 0 ? GW_RADFIT_VECFIT : GW_RADFIT_PER_PAIR;
            mo.vf_kappa = kw;
            mo.vf_room = room;
            mo.vf_tail = tail;
            mo.vf_kmode = kmode;
            mo.vf_start_lin = lin;
            mo.vf_iter_max = itmax;
            mo.vf_best_iter = bestit;
            mo.vf_escalate = esc;
            if (law >= 0)
                mo.vf_lawson = law;
            mo.vf_lawson_order = laword;
            if (!isnan(rtol))
                mo.vf_rank_tol = rtol;
            if (vsel >= 0)
                mo.vf_choice = vsel;
            if (!isnan(offrel))
                mo.off_rel = offrel;
            if (!isnan(weak))
                mo.vf_weak_rel = weak;
            mo.vf_weak_fit = weakfit;
            for (int k = 0; k < 4; ++k) {
                mo.vf_aug[k] = aug[k];
                mo.vf_aug_set[k] = augmask[k];
            }
            if (rlaw >= 0)
                mo.vf_rank_lawson = rlaw;
            if (rgn >= 0)
                mo.vf_rank_gn = rgn;
            if (rpl >= 0)
                mo.vf_rank_polish_lawson = rpl;
            double t[5], tw[5];
            gw_radfit_mimo *keep = NULL;
            int nrep = vlog ? 1 : 5;
            for (int r = 0; r < nrep; ++r) {
                gw_radfit_mimo *f = NULL;
                double t0 = now_s(), w0 = wall_s();
                gw_status st = gwi_radfit_mimo_fit(d.n, d.omega, d.A, d.B, d.has_ainf ? d.ainf : NULL,
                                                   mask, &p, &mo, &f);
                t[r] = now_s() - t0;
                tw[r] = wall_s() - w0;
                if (st != GW_OK) {
                    fprintf(stderr, "%s: %s\n", files[fi], gw_strerror(st));
                    return 1;
                }
                if (r == 0)
                    keep = f;
                else
                    gw_radfit_mimo_free(f);
            }
            qsort(t, (size_t)nrep, sizeof(double), cmp);
            qsort(tw, (size_t)nrep, sizeof(double), cmp);
            gw_radfit_mimo_quality mq = {.struct_size = sizeof mq};
            gw_radfit_mimo_get_quality(keep, &mq);
            double ec = 0.0, r2f = 1.0, r2r = 1.0;
            for (int i = 1; i <= 6; ++i)
                for (int j = i; j <= 6; ++j) {
                    gw_radfit_mimo_pair_report pr = {.struct_size = sizeof pr};
                    if (gw_radfit_mimo_get_pair_report(keep, i, j, &pr) != GW_OK)
                        continue;
                    if (i != j)
                        ec = fmax(ec, pr.error);
                    r2f = fmin(r2f, fmin(pr.r2_added_mass_fit, pr.r2_damping_fit));
                    r2r = fmin(r2r, fmin(pr.r2_added_mass, pr.r2_damping));
                    if (verbose)
                        fprintf(stderr, "  %s %s (%d,%d): order %zu set %zu, R2 A %.5f -> %.5f, B %.5f -> %.5f, "
                                "error %.4f, repair change %.4f, scale %.4g\n",
                                files[fi], me == 0 ? "vecfit" : "per-pair", i, j, pr.order, pr.pole_set,
                                pr.r2_added_mass_fit, pr.r2_added_mass, pr.r2_damping_fit, pr.r2_damping,
                                pr.error, pr.repair_change, pr.scale);
                }
            if (dump) {
                /* residual per pair and frequency: w, A, B data, A, B model,
                   |K - K_data| / scale (K_data with the A_inf used) */
                double ai6[36];
                gw_radfit_mimo_ainf(keep, ai6);
                for (int i = 1; i <= 6; ++i)
                    for (int j = i; j <= 6; ++j) {
                        gw_radfit_mimo_pair_report pr = {.struct_size = sizeof pr};
                        if (gw_radfit_mimo_get_pair_report(keep, i, j, &pr) != GW_OK)
                            continue;
                        char fn[4096];
                        snprintf(fn, sizeof(fn), "%s/%d_%s_%d%d.txt", dump, fi,
                                 me == 0 ? "vecfit" : "perpair", i, j);
                        FILE *fo = fopen(fn, "w");
                        if (!fo)
                            continue;
                        size_t e = (size_t)((i - 1) * 6 + j - 1), e2 = (size_t)((j - 1) * 6 + i - 1);
                        for (size_t q = 0; q < d.n; ++q) {
                            double re[36], im[36];
                            gw_radfit_mimo_eval(keep, d.omega[q], re, im);
                            double w = d.omega[q];
                            double A = 0.5 * (d.A[q * 36 + e] + d.A[q * 36 + e2]);
                            double B = 0.5 * (d.B[q * 36 + e] + d.B[q * 36 + e2]);
                            double am = ai6[e] + im[e] / w;
                            fprintf(fo, "%.6g %.8g %.8g %.8g %.8g %.6g\n", w, A, B, am, re[e],
                                    hypot(re[e] - B, w * (am - A)) / pr.scale);
                        }
                        fclose(fo);
                    }
            }
            if (verbose) {
                double ai6[36];
                gw_radfit_mimo_ainf(keep, ai6);
                for (int i = 0; i < 6; ++i) {
                    gw_radfit_mimo_pair_report pr = {.struct_size = sizeof pr};
                    if (gw_radfit_mimo_get_pair_report(keep, i + 1, i + 1, &pr) != GW_OK)
                        continue;
                    double emax = 0.0, wmax = 0.0, e2 = 0.0, info[4] = {0};
                    for (size_t q = 0; q < d.n; ++q) {
                        double re[36], im[36];
                        gw_radfit_mimo_eval(keep, d.omega[q], re, im);
                        double kr = d.B[q * 36 + (size_t)(7 * i)], ki = d.omega[q] * (d.A[q * 36 + (size_t)(7 * i)] - ai6[7 * i]);
                        double e = hypot(re[7 * i] - kr, im[7 * i] - ki) / pr.scale;
                        e2 += e * e;
                        if (e > emax) {
                            emax = e;
                            wmax = d.omega[q];
                            info[0] = d.A[q * 36 + (size_t)(7 * i)];
                            info[1] = ai6[7 * i] + im[7 * i] / d.omega[q];
                            info[2] = kr;
                            info[3] = re[7 * i];
                        }
                    }
                    fprintf(stderr, "    DOF %d: max error %.4f at w = %.4g (band %.4g..%.4g), rms %.4f; there A %.5g model %.5g "
                            "(A_inf %.5g), B %.5g model %.5g\n", i + 1, emax, wmax,
                            d.omega[0], d.omega[d.n - 1], sqrt(e2 / (double)d.n), info[0], info[1], ai6[7 * i], info[2], info[3]);
                }
            }
            if (wcut > 0.0) {
                /* the largest diagonal error on the points w <= wcut only
                   (same scale: max|K_ii,data| over the whole band) */
                double ai6[36], ecut = 0.0;
                int icut = 0;
                gw_radfit_mimo_ainf(keep, ai6);
                for (int i = 0; i < 6; ++i) {
                    gw_radfit_mimo_pair_report pr = {.struct_size = sizeof pr};
                    if (gw_radfit_mimo_get_pair_report(keep, i + 1, i + 1, &pr) != GW_OK)
                        continue;
                    for (size_t q = 0; q < d.n && d.omega[q] <= wcut; ++q) {
                        double re[36], im[36];
                        gw_radfit_mimo_eval(keep, d.omega[q], re, im);
                        double kr = d.B[q * 36 + (size_t)(7 * i)],
                               ki = d.omega[q] * (d.A[q * 36 + (size_t)(7 * i)] - ai6[7 * i]);
                        double e = hypot(re[7 * i] - kr, im[7 * i] - ki) / pr.scale;
                        if (e > ecut) {
                            ecut = e;
                            icut = i + 1;
                        }
                    }
                }
                printf("  (%s: largest diagonal error on w <= %g rad/s: %.2f %% (DOF %d))\n",
                       me == 0 ? "vecfit" : "per-pair", wcut, 100.0 * ecut, icut);
            }
            printf("| %s | %s | %zu | %zu | %.2f %% | %.2f %% | %.2f %% | %.4f -> %.4f | %.2g | %.3f | %.3f |\n",
                   files[fi], me == 0 ? "vecfit" : "per-pair", mq.pole_sets, mq.states,
                   100.0 * mq.error_max_diagonal, 100.0 * ec, 100.0 * mq.repair_change_max, r2f, r2r,
                   mq.margin, t[nrep / 2], tw[nrep / 2]);
            if (me == 0 && t[nrep / 2] >= 0.5)
                worst = 1;
            if (me == 0 && tw[nrep / 2] >= 0.5)
                worst_wall = 1;
            gw_radfit_mimo_free(keep);
        }
        free(d.omega);
        free(d.A);
        free(d.B);
    }
    printf("target < 0.5 s per body (vecfit): %s in CPU time, %s in wall time\n", worst ? "MISSED" : "met",
           worst_wall ? "MISSED" : "met");
    return 0;
}
