/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * buoy_6dof: a real hull in six degrees of freedom with gyroscopic units
 * (docs/body.md). The Capytaine ellipsoid of the shared raw BEM files (a
 * half oblate spheroid, a = b = 4.5 m, c = 1.8 m, deep water) carries one
 * gyro unit or a counter-rotating twin pair, in a regular head sea and in
 * an oblique irregular (JONSWAP) sea: motions of every DOF, the yaw moment
 * the units put on the hull (single vs twin), PTO power.
 *
 * Hull data (all from the file): gw_bem_load reads the whole 6x6 BEM data
 * set; gw_radfit_identify_body fits the MIMO radiation of the body (every
 * significant pair, here the diagonals and the surge-pitch and sway-roll
 * couplings; yaw has no radiation on a body of revolution and is dropped),
 * a passive state space of ~40 states; A_inf is the one the fit used
 * (gw_radfit_mimo_ainf: the file's when it has one, else estimated),
 * restoring the file's 6x6 KH (gw_bem_get_restoring) plus moorings, the
 * excitation of every DOF gw_bem_get_excitation at the file's heading
 * nearest to the one asked for. When the file lacks the heading of the
 * oblique sea and the hull is a body of revolution about z (checked on the
 * radiation data), the head-sea excitation is rotated, which is exact for
 * such a body (F1 = X1 cos b, F2 = X1 sin b, M4 = -X5 sin b, M5 = X5 cos b,
 * M6 = 0); otherwise the nearest heading of the file is used and said so.
 * Assumed mass properties (not in the file): m = rho V = 76.3 t, CG at the
 * waterplane origin (consistent with the file's KH), radii of gyration
 * 1.8 m (roll, pitch) and 2.5 m (yaw); soft moorings in surge, sway, yaw
 * (2e4 N/m, 2e5 N m/rad) with linear damping (2e4 N s/m, 2e5 N m s/rad).
 *
 * Units (ISWEC-like, sized for this buoy, assumptions): flywheel J = 200,
 * I = 100 kg m^2 at 150 rad/s (H = 3.0e4 N m s), gimbal I_gx = 50 kg m^2,
 * FULL model, held spin, PTO k = I_eps w^2 (tuned to the wave), c = 4000
 * N m s/rad; identity mount (precession about the hull's x, spin vertical);
 * twin: R2 = diag(1, -1, -1).
 *
 * --design: instead of the four runs, size the twin units' flywheel and tune
 * their PTO for a small synthetic site on this six-DOF hull
 * (gw_design_optimize with gw_design_params.body, docs/design.md): 3 x 3
 * head-sea bins (Hs 0.5, 1, 1.5 m; Tp 3, 4, 5 s; probabilities of a
 * Rayleigh-like law), J in [100, 400] kg m^2 (I = J/2), speed in
 * [100, 200] rad/s, precession limit 60 deg, linear stage then a short
 * FULL time-domain refinement (--refine-evals, default 8; runs of
 * --seconds, default 120 s with --design, statistics over the last half).
 *
 * Usage: buoy_6dof [--data FILE] [--out DIR] [--seconds S] [--amplitude A]
 *                  [--omega W] [--hs HS] [--tp TP] [--heading DEG]
 *                  [--design [--refine-evals N]] [--method per-pair|vecfit] [--help]
 * Writes DIR/buoy_6dof_<case>.csv (time series), DIR/buoy_6dof_summary.csv
 * and, when gnuplot is on PATH, DIR/buoy_6dof_motions.png and
 * DIR/buoy_6dof_yaw.png.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gyrowec/gyrowec.h>

#include <gyrowec/bem.h>
#include <gyrowec/design.h>

#include "gw_example.h"

#ifndef GW_EXAMPLES_DATA_DIR
#  define GW_EXAMPLES_DATA_DIR "../shared/data"
#endif

#define PI 3.14159265358979323846
#define NCOMP 200

typedef struct opts {
    const char *data, *out;
    double seconds, amp, omega, hs, tp, heading_deg;
    int design;
    unsigned refine_evals;
    gw_radfit_method method;
} opts;

typedef struct hull {
    gw_body_params b;
    gw_radfit_mimo *mimo;       /* owns the radiation arrays of rad */
    gw_radiation_mimo rad;
    size_t nf;
    double *omega;              /* nf [rad/s] */
    double *xre0, *xim0;        /* nf x 6: excitation per m at the head-sea heading */
    double *xre, *xim;          /* nf x 6: excitation per m at the oblique sea's heading */
    double head_deg, obl_deg;   /* headings of the file used [deg] */
    int rotated;                /* oblique excitation rotated from the head sea */
} hull;

static void usage(const char *prog, FILE *f)
{
    fprintf(f,
            "usage: %s [options]\n"
            "  --data FILE     BEM file of the hull, any format gw_bem_load reads, body 0 used\n"
            "                  (default: $GW_DATA_DIR, else " GW_EXAMPLES_DATA_DIR ",\n"
            "                  + /hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc)\n"
            "  --out DIR       output folder (default: buoy_6dof_out/ under the build tree's\n"
            "                  examples folder)\n"
            "  --seconds S     simulated time per run [s], 10..1e5 (default 300, 120 with --design;\n"
            "                  statistics over the last half)\n"
            "  --amplitude A   regular wave amplitude [m] (default 0.25)\n"
            "  --omega W       regular wave frequency [rad/s] (default 2.2)\n"
            "  --hs HS         irregular sea significant height [m] (default 1.0)\n"
            "  --tp TP         irregular sea peak period [s] (default 3.5)\n"
            "  --heading DEG   irregular sea heading [deg], 0 = waves travelling along +x (head\n"
            "                  sea, the regular case) (default 30)\n"
            "  --design        site design of the twin units on this hull instead of the runs\n"
            "                  (3 x 3 head-sea scatter; see the file comment); --seconds is then\n"
            "                  the time-domain run length (default 120 s: the figures of\n"
            "                  docs/design.md)\n"
            "  --refine-evals N  with --design: time-domain refinement budget, 0..100000 (default 8;\n"
            "                  0: none)\n"
            "  --method M      whole-body radiation fit: per-pair (default) or vecfit (shared\n"
            "                  poles per coupled DOF group, minimal realisation; docs/radfit.md)\n"
            "  --help          this text\n\n"
            "  BLAS runs one thread unless OPENBLAS_NUM_THREADS (or OMP_NUM_THREADS) is set:\n"
            "  the fits' matrices are small (docs/user-guide.md, section 4)\n",
            prog);
}

static void fit_log(void *user, gw_status st, const char *msg)
{
    (void)user;
    if (st != GW_OK) fprintf(stderr, "  ! %s\n", msg);
}

/* body of revolution about z: A11 = A22, A44 = A55, B likewise, to 2 % of
 * the largest diagonal (the Capytaine ellipsoid mesh: 0.9 %) */
static int axisymmetric(const gw_bem *bem)
{
    size_t n = gw_bem_frequencies(bem);
    double *A = malloc(36 * n * sizeof *A), *B = malloc(36 * n * sizeof *B);
    int ok = A && B && gw_bem_get_radiation(bem, 0, 0, A, B) == GW_OK;
    double d = 0, ma = 0, mb = 0;
    for (size_t i = 0; ok && i < n; ++i)
        for (int k = 0; k < 36; k += 7) {
            ma = fmax(ma, fabs(A[36 * i + (size_t)k]));
            mb = fmax(mb, fabs(B[36 * i + (size_t)k]));
        }
    for (size_t i = 0; ok && i < n; ++i) {
        const double *a = A + 36 * i, *b = B + 36 * i;
        d = fmax(d, fmax(fabs(a[0] - a[7]), fabs(a[21] - a[28])) / ma);
        d = fmax(d, fmax(fabs(b[0] - b[7]), fabs(b[21] - b[28])) / mb);
    }
    fprintf(stderr, "  body of revolution about z? max |A11 - A22|, |A44 - A55| (and B) / max diagonal = %.2g\n", d);
    free(A);
    free(B);
    return ok && d < 2e-2; /* panel meshes are not exactly symmetric: ~1 % */
}

/* the file's heading nearest to beta [rad] (modulo 2 pi) */
static size_t nearest_heading(const gw_bem *bem, double beta, double *got)
{
    size_t best = 0;
    double dbest = INFINITY;
    for (size_t k = 0; k < gw_bem_headings(bem); ++k) {
        double h = 0;
        if (gw_bem_get_heading(bem, k, &h) != GW_OK) continue;
        double d = fabs(remainder(h - beta, 2 * PI));
        if (d < dbest) dbest = d, best = k, *got = h;
    }
    return best;
}

static int load_hull(const char *path, double obl_deg, gw_radfit_method method, hull *H)
{
    gw_body_params *b = &H->b;
    /* assumed mass properties (see the header comment) */
    const double rho = 1000.0, V = 2.0 / 3.0 * PI * 4.5 * 4.5 * 1.8, m = rho * V;
    const double kxx = 1.8, kzz = 2.5;
    const double moor[6] = {2.0e4, 2.0e4, 0, 0, 0, 2.0e5}; /* surge, sway [N/m], yaw [N m/rad] */
    const double moor_damp[6] = {2.0e4, 2.0e4, 0, 0, 0, 2.0e5}; /* [N s/m], [N m s/rad] */
    gw_body_params_init(b);
    b->dof_mask = GW_DOF_ALL;
    b->mass[0] = b->mass[7] = b->mass[14] = (gw_real)m;
    b->mass[21] = b->mass[28] = (gw_real)(m * kxx * kxx);
    b->mass[35] = (gw_real)(m * kzz * kzz);

    gw_hydro_load_params lp;
    gw_hydro_load_params_init(&lp);
    gw_bem *bem = NULL;
    gw_status st = gw_bem_load(path, &lp, &bem);
    if (st != GW_OK) {
        fprintf(stderr, "buoy_6dof: cannot read %s: %s (%s)\n", path, gw_strerror(st), gw_status_name(st));
        return -1;
    }
    size_t n = gw_bem_frequencies(bem);
    double c[36];
    H->nf = n;
    H->omega = malloc(n * sizeof *H->omega);
    H->xre0 = malloc(6 * n * sizeof(double));
    H->xim0 = malloc(6 * n * sizeof(double));
    H->xre = malloc(6 * n * sizeof(double));
    H->xim = malloc(6 * n * sizeof(double));
    if (!H->omega || !H->xre0 || !H->xim0 || !H->xre || !H->xim) goto fail;
    st = gw_bem_get_omega(bem, H->omega);
    if (st == GW_OK) st = gw_bem_get_restoring(bem, 0, c);
    if (st != GW_OK) {
        fprintf(stderr, "buoy_6dof: %s: no restoring for body 0 (%s)\n", path, gw_strerror(st));
        goto fail;
    }
    for (int k = 0; k < 36; ++k) b->restoring[k] = (gw_real)c[k];
    for (int d = 0; d < 6; ++d) {
        b->restoring[7 * d] += (gw_real)moor[d];
        b->damping[7 * d] = (gw_real)moor_damp[d];
    }
    /* excitation: head sea, and the oblique sea's heading */
    if (gw_bem_headings(bem) == 0) {
        fprintf(stderr, "buoy_6dof: %s has no excitation\n", path);
        goto fail;
    }
    double h0 = 0, h1 = 0, beta = obl_deg * PI / 180;
    size_t k0 = nearest_heading(bem, 0.0, &h0), k1 = nearest_heading(bem, beta, &h1);
    st = gw_bem_get_excitation(bem, 0, k0, H->xre0, H->xim0);
    if (st == GW_OK) st = gw_bem_get_excitation(bem, 0, k1, H->xre, H->xim);
    if (st != GW_OK) {
        fprintf(stderr, "buoy_6dof: %s: excitation of body 0: %s\n", path, gw_strerror(st));
        goto fail;
    }
    H->head_deg = h0 * 180 / PI;
    H->obl_deg = h1 * 180 / PI;
    H->rotated = 0;
    if (fabs(remainder(h1 - beta, 2 * PI)) > 1e-4) {
        if (axisymmetric(bem) && fabs(h0) < 1e-9) {
            const double cb = cos(beta), sb = sin(beta);
            for (size_t i = 0; i < n; ++i) {
                double *r = H->xre + 6 * i, *q = H->xim + 6 * i;
                const double *r0 = H->xre0 + 6 * i, *q0 = H->xim0 + 6 * i;
                const double rr[6] = {r0[0] * cb, r0[0] * sb, r0[2], -r0[4] * sb, r0[4] * cb, 0};
                const double qq[6] = {q0[0] * cb, q0[0] * sb, q0[2], -q0[4] * sb, q0[4] * cb, 0};
                memcpy(r, rr, sizeof rr);
                memcpy(q, qq, sizeof qq);
            }
            H->rotated = 1;
            H->obl_deg = obl_deg;
        } else {
            fprintf(stderr, "  the file has no heading %g deg: using its nearest, %g deg\n", obl_deg, H->obl_deg);
        }
    }
    /* MIMO radiation of the body: every significant pair */
    gw_radfit_params rp;
    gw_radfit_params_init(&rp);
    rp.log = fit_log;
    gw_radfit_body_params bp;
    gw_radfit_body_params_init(&bp);
    bp.method = method;
    st = gw_radfit_body_identify(bem, 0, GW_DOF_ALL, &rp, &bp, &H->mimo);
    if (st != GW_OK) {
        fprintf(stderr, "buoy_6dof: gw_radfit_body_identify: %s (%s)\n", gw_strerror(st), gw_status_name(st));
        goto fail;
    }
    double ai[36], margin = NAN;
    H->rad.struct_size = sizeof H->rad;
    (void)gw_radfit_mimo_radiation(H->mimo, &H->rad);
    (void)gw_radfit_mimo_ainf(H->mimo, ai);
    (void)gw_radfit_mimo_margin(H->mimo, &margin);
    for (int k = 0; k < 36; ++k) b->a_inf[k] = (gw_real)ai[k];
    b->radiation = &H->rad;
    fprintf(stderr, "  MIMO radiation: %zu states, passivity margin %.3g; pairs:", H->rad.order, margin);
    {
        gw_radfit_mimo_quality mq = {.struct_size = sizeof mq};
        if (gw_radfit_mimo_get_quality(H->mimo, &mq) == GW_OK)
            fprintf(stderr, " [%s; largest diagonal error %.2f %%, repair change %.2f %%, "
                            "A_inf %s]",
                    mq.method == GW_RADFIT_VECFIT
                        ? "shared-pole vecfit fit, minimal realisation (--method vecfit)"
                        : "per-pair fit (the v0.3 default; the shared-pole vecfit does not reach "
                          "issue 24's accuracy on every shared file, docs/radfit.md)",
                    100.0 * mq.error_max_diagonal, 100.0 * mq.repair_change_max,
                    mq.ainf_estimated ? "estimated" : "from the file");
    }
    for (int i = 1; i <= 6; ++i)
        for (int j = i; j <= 6; ++j) {
            gw_radfit_quality q = {.struct_size = sizeof q};
            if (gw_radfit_mimo_pair_quality(H->mimo, i, j, &q) == GW_OK)
                fprintf(stderr, " %d%d (R2 A %.4f B %.4f)", i, j, q.r2_added_mass, q.r2_damping);
        }
    fprintf(stderr, "\n  A_inf diagonal [kg, kg m^2]: %.4g %.4g %.4g %.4g %.4g %.4g; A15 %.4g kg m, A24 %.4g kg m\n",
            ai[0], ai[7], ai[14], ai[21], ai[28], ai[35], ai[4], ai[9]);
    fprintf(stderr, "  restoring diagonal (file + moorings) [N/m, N m/rad]: %.4g %.4g %.4g %.4g %.4g %.4g\n",
            (double)b->restoring[0], (double)b->restoring[7], (double)b->restoring[14], (double)b->restoring[21],
            (double)b->restoring[28], (double)b->restoring[35]);
    fprintf(stderr, "  excitation: head sea from the file's heading %g deg; oblique sea %g deg %s\n", H->head_deg,
            H->obl_deg, H->rotated ? "(head sea rotated: body of revolution)" : "(from the file)");
    gw_bem_free(bem);
    return 0;
fail:
    gw_bem_free(bem);
    return -1;
}

static void free_hull(hull *H)
{
    gw_radfit_mimo_free(H->mimo);
    free(H->omega);
    free(H->xre0);
    free(H->xim0);
    free(H->xre);
    free(H->xim);
}

/* head-sea excitation per metre at omega: magnitude and unwrapped phase
 * interpolated linearly (as gw_body_sea_wave does) */
static void excitation_at(const hull *H, double w, double amp[6], double ph[6])
{
    size_t j = 0;
    while (j + 2 < H->nf && H->omega[j + 1] < w) j++;
    double t = (w - H->omega[j]) / (H->omega[j + 1] - H->omega[j]);
    if (t < 0) t = 0;
    if (t > 1) t = 1;
    for (int d = 0; d < 6; ++d) {
        const double r0 = H->xre0[6 * j + d], i0 = H->xim0[6 * j + d];
        const double r1 = H->xre0[6 * (j + 1) + d], i1 = H->xim0[6 * (j + 1) + d];
        const double p0 = atan2(i0, r0), p1 = p0 + remainder(atan2(i1, r1) - p0, 2 * PI);
        amp[d] = hypot(r0, i0) + t * (hypot(r1, i1) - hypot(r0, i0));
        ph[d] = p0 + t * (p1 - p0);
    }
}

typedef struct result {
    double std[6], max_eps, yaw_rms_unit, yaw_rms_total, power;
    double e_exc, e_pto, e_rad, e_damp, e_mech, e_resid; /* energy flows over the run [J] */
    double lin_std[6], lin_power; /* linear frequency-domain prediction (LINEAR units); NAN: none */
} result;

static int run(const opts *o, const hull *H, int twin, int irregular, const char *tag, result *res)
{
    gw_gyro_params g;
    gw_gyro_params_init(&g);
    g.spin_inertia = 200;
    g.transverse_inertia = 100;
    g.gimbal_inertia[0] = 50;
    g.spin_speed = 150;
    const double wtune = irregular ? 2 * PI / o->tp : o->omega;
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = (gw_real)(150.0 * wtune * wtune);
    p.damping = 4000;
    gw_unit_params u[2];
    for (int k = 0; k < 2; ++k) {
        gw_unit_params_init(&u[k]);
        u[k].gyro = &g;
        u[k].pto = &p;
    }
    u[1].mount[4] = u[1].mount[8] = -1; /* twin: R2 = diag(1, -1, -1) */

    static gw_real om[NCOMP], amp[NCOMP * 6], ph[NCOMP * 6];
    gw_body_wave bw;
    memset(&bw, 0, sizeof bw);
    if (!irregular) {
        double xa[6], xp[6];
        excitation_at(H, o->omega, xa, xp);
        om[0] = (gw_real)o->omega;
        for (int d = 0; d < 6; ++d) {
            amp[d] = (gw_real)(o->amp * xa[d]);
            ph[d] = (gw_real)xp[d];
        }
        bw.struct_size = sizeof bw;
        bw.n = 1;
        bw.omega = om;
        bw.amplitude = amp;
        bw.phase = ph;
    } else {
        /* the excitation RAO of every DOF at the oblique heading, then the
         * sea's components for all DOFs (body_analysis.h) */
        gw_sea_params sea;
        gw_sea_params_init(&sea);
        sea.hs = o->hs;
        sea.tp = o->tp;
        sea.components = NCOMP;
        double lo, hi;
        gw_sea_band(&sea, &lo, &hi);
        if (hi > H->omega[H->nf - 1]) sea.omega_max = H->omega[H->nf - 1], sea.omega_min = lo;
        gw_status st = gw_body_sea_wave(&sea, H->nf, H->omega, H->xre, H->xim, om, amp, ph, NCOMP, &bw);
        if (st != GW_OK) {
            fprintf(stderr, "buoy_6dof: gw_body_sea_wave: %s\n", gw_strerror(st));
            return -1;
        }
    }
    /* the linear frequency-domain prediction of the same hull and units
     * (body_analysis.h: LINEAR equations about rest), for comparison */
    memset(res, 0, sizeof *res);
    for (int d = 0; d < 6; ++d) res->lin_std[d] = NAN;
    res->lin_power = NAN;
    if (!irregular) {
        double fr[6], fi[6];
        for (int d = 0; d < 6; ++d) {
            fr[d] = (double)amp[d] * cos((double)ph[d]);
            fi[d] = (double)amp[d] * sin((double)ph[d]);
        }
        gw_body_linear_result lr = {.struct_size = sizeof lr};
        if (gw_body_linear_response(&H->b, u, twin ? 2 : 1, o->omega, fr, fi, &lr) == GW_OK) {
            for (int d = 0; d < 6; ++d) res->lin_std[d] = hypot(lr.x_re[d], lr.x_im[d]) / sqrt(2.0);
            res->lin_power = lr.mean_power;
        }
    } else {
        double pw = NAN;
        if (gw_body_linear_sea_power(&H->b, u, twin ? 2 : 1, &bw, NULL, &pw) == GW_OK) res->lin_power = pw;
    }
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    gw_body_sim *s = NULL;
    gw_status st = gw_body_sim_create(&sp, &H->b, u, twin ? 2 : 1, &bw, &s);
    if (st != GW_OK) {
        fprintf(stderr, "buoy_6dof: gw_body_sim_create: %s\n", gw_strerror(st));
        return -1;
    }
    char path[8192];
    snprintf(path, sizeof path, "%s/buoy_6dof_%s.csv", o->out, tag);
    FILE *f = fopen(path, "w");
    if (!f) {
        fprintf(stderr, "buoy_6dof: cannot write %s: %s\n", path, strerror(errno));
        gw_body_sim_free(s);
        return -1;
    }
    fprintf(f, "t,surge,sway,heave,roll,pitch,yaw,eps1,eps2,yaw_moment1,yaw_moment2,yaw_moment_total,pto_power\n");
    const size_t n = (size_t)(o->seconds / (double)sp.dt + 0.5), n0 = n / 2;
    double s1[6] = {0}, s2[6] = {0}, y1 = 0, yt = 0;
    gw_body_energy e0, e1;
    memset(&e0, 0, sizeof e0);
    memset(&e1, 0, sizeof e1);
    e0.struct_size = e1.struct_size = sizeof e0;
    gw_body_energy ei;
    memset(&ei, 0, sizeof ei);
    ei.struct_size = sizeof ei;
    gw_body_sim_get_energy(s, &ei); /* at rest; the spinning rotors hold 1/2 J Omega^2 each */
    for (size_t i = 0; i < n; ++i) {
        if (gw_body_sim_step(s, 1) != GW_OK) break;
        if (i + 1 == n0) gw_body_sim_get_energy(s, &e0);
        if (i % 5) continue;
        gw_body_state x;
        gw_unit_state a, c;
        memset(&x, 0, sizeof x);
        memset(&a, 0, sizeof a);
        memset(&c, 0, sizeof c);
        x.struct_size = sizeof x;
        a.struct_size = c.struct_size = sizeof a;
        gw_body_sim_get_state(s, &x);
        gw_body_sim_get_unit(s, 0, &a);
        if (twin) gw_body_sim_get_unit(s, 1, &c);
        const double mz = (double)a.moment_on_hull[2] + (double)c.moment_on_hull[2];
        fprintf(f, "%.2f,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e\n", (double)x.t,
                x.x[0], x.x[1], x.x[2], x.x[3], x.x[4], x.x[5], a.precession, c.precession, a.moment_on_hull[2],
                c.moment_on_hull[2], mz, (double)a.pto_power + (double)c.pto_power);
        if (i < n0) continue;
        for (int d = 0; d < 6; ++d) {
            s1[d] += x.x[d];
            s2[d] += x.x[d] * x.x[d];
        }
        y1 += (double)a.moment_on_hull[2] * (double)a.moment_on_hull[2];
        yt += mz * mz;
        res->max_eps = fmax(res->max_eps, fabs(a.precession));
    }
    gw_body_sim_get_energy(s, &e1);
    fclose(f);
    /* energy identity (body.h gw_body_energy; the run starts at rest) */
    {
        const double in = (double)e1.excitation_work + (double)e1.external_work + (double)e1.motor_work;
        const double out = ((double)e1.mechanical_energy - (double)ei.mechanical_energy) + (double)e1.pto_energy + (double)e1.radiated_energy +
                           (double)e1.damping_loss + (double)e1.restoring_work + (double)e1.endstop_loss +
                           (double)e1.friction_loss;
        const double scale = fmax(fabs((double)e1.excitation_work),
                                  fmax(fabs((double)e1.motor_work), fabs((double)e1.pto_energy)));
        res->e_exc = (double)e1.excitation_work;
        res->e_pto = (double)e1.pto_energy;
        res->e_rad = (double)e1.radiated_energy;
        res->e_damp = (double)e1.damping_loss;
        res->e_mech = (double)e1.mechanical_energy - (double)ei.mechanical_energy;
        res->e_resid = (in - out) / fmax(scale, 1e-300);
    }
    const double m = (double)((n - n0 + 4) / 5);
    for (int d = 0; d < 6; ++d) res->std[d] = sqrt(fmax(0, s2[d] / m - (s1[d] / m) * (s1[d] / m)));
    res->yaw_rms_unit = sqrt(y1 / m);
    res->yaw_rms_total = sqrt(yt / m);
    res->power = ((double)e1.pto_energy - (double)e0.pto_energy) / ((double)(n - n0) * (double)sp.dt);
    gw_body_sim_free(s);
    return 0;
}

static void plots(const opts *o, double obl_deg)
{
    if (system("command -v gnuplot >/dev/null 2>&1") != 0) {
        printf("gnuplot not on PATH: no plots\n");
        return;
    }
    char gp[8192], cmd[8400];
    snprintf(gp, sizeof gp, "%s/buoy_6dof.gp", o->out);
    FILE *f = fopen(gp, "w");
    if (!f) return;
    fprintf(f, "set datafile separator ','\nset terminal pngcairo size 1400,900 font ',10'\n");
    fprintf(f, "set output '%s/buoy_6dof_motions.png'\nset multiplot layout 3,2 title "
               "'six-DOF hull, irregular sea at %g deg: single unit vs twin pair'\n", o->out, obl_deg);
    const char *name[6] = {"surge [m]", "sway [m]", "heave [m]", "roll [rad]", "pitch [rad]", "yaw [rad]"};
    for (int d = 0; d < 6; ++d)
        fprintf(f, "set title '%s'\nset xlabel 't [s]'\nplot '%s/buoy_6dof_irregular_single.csv' u 1:%d w l "
                   "t 'single', '%s/buoy_6dof_irregular_twin.csv' u 1:%d w l t 'twin'\n",
                name[d], o->out, d + 2, o->out, d + 2);
    fprintf(f, "unset multiplot\n");
    fprintf(f, "set output '%s/buoy_6dof_yaw.png'\nset multiplot layout 2,1 title 'yaw moment of the units on the hull'\n", o->out);
    fprintf(f, "set key opaque box\nset xrange [%g:%g]\n", fmax(0, o->seconds - 20), o->seconds);
    fprintf(f, "set title 'regular head sea (last 20 s)'\nset ylabel 'N m'\nplot '%s/buoy_6dof_regular_single.csv' u 1:12 w l t 'single unit', "
               "'%s/buoy_6dof_regular_twin.csv' u 1:12 w l lw 2 t 'twin pair (sum)', '%s/buoy_6dof_regular_twin.csv' u 1:10 w l t 'twin: unit 1'\n",
            o->out, o->out, o->out);
    fprintf(f, "set autoscale x\nset title 'irregular sea at %g deg'\nplot '%s/buoy_6dof_irregular_single.csv' u 1:12 w l t 'single unit', "
               "'%s/buoy_6dof_irregular_twin.csv' u 1:12 w l lw 2 t 'twin pair (sum)'\nunset multiplot\n",
            obl_deg, o->out, o->out);
    fclose(f);
    snprintf(cmd, sizeof cmd, "gnuplot '%s' 2>&1", gp);
    if (system(cmd) != 0) printf("gnuplot failed: no plots\n");
    else printf("plots: %s/buoy_6dof_motions.png, %s/buoy_6dof_yaw.png\n", o->out, o->out);
}

static void design_log(void *user, gw_status st, const char *msg)
{
    (void)user;
    fprintf(stderr, "  %s: %s\n", st == GW_OK ? "note" : gw_status_name(st), msg);
}

static void design_progress(void *user, int stage, size_t done, size_t budget)
{
    (void)user;
    if (stage == 2 || done % 100 == 0)
        fprintf(stderr, "\r  design: %s stage, %zu/%zu   ", stage == 1 ? "linear" : "time-domain", done, budget);
}

/* --design: the twin units' flywheel and PTO for a 3 x 3 head-sea site */
static int design(const opts *o, const hull *H)
{
    const double hs[3] = {0.5, 1.0, 1.5}, tp[3] = {3.0, 4.0, 5.0};
    double bh[9], bt[9], bp[9];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const double t = log(tp[j] / (3.2 + 0.8 * hs[i]));
            bh[3 * i + j] = hs[i], bt[3 * i + j] = tp[j];
            bp[3 * i + j] = hs[i] * exp(-hs[i] * hs[i] / 1.0) * exp(-t * t / (2 * 0.2 * 0.2));
        }
    gw_design_scatter *sc = NULL;
    if (gw_design_scatter_create(9, bh, bt, bp, GW_DESIGN_PERIOD_TP, NULL, NULL, &sc) != GW_OK) return 1;
    gw_gyro_params g;
    gw_gyro_params_init(&g);
    g.spin_inertia = 200, g.transverse_inertia = 100, g.gimbal_inertia[0] = 50, g.spin_speed = 150;
    gw_real mounts[18] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 0, -1, 0, 0, 0, -1}; /* identity + twin */
    gw_design_params p;
    gw_design_params_init(&p);
    p.gyro = &g, p.scatter = sc;
    p.body = &H->b, p.n_units = 2, p.mounts = mounts;
    p.rao_n = H->nf, p.rao_omega = H->omega, p.rao_re = H->xre0, p.rao_im = H->xim0;
    p.inertia_min = 100, p.inertia_max = 400, p.transverse_ratio = 0.5;
    p.speed_min = 100, p.speed_max = 200;
    p.precession_limit = 60 * PI / 180;
    p.refine = o->refine_evals > 0, p.refine_evals = o->refine_evals;
    p.duration = o->seconds, p.window = 0.5 * o->seconds;
    p.log = design_log, p.progress = design_progress;
    gw_design_result r = {.struct_size = sizeof r};
    gw_design_sea se[9];
    for (int i = 0; i < 9; ++i) se[i].struct_size = sizeof se[i];
    fprintf(stderr, "  design: 9 sea states, twin units, %s\n", p.refine ? "linear + time domain" : "linear");
    gw_status st = gw_design_optimize(&p, &r, se, 9);
    fprintf(stderr, "\n");
    gw_design_scatter_free(sc);
    if (st != GW_OK) {
        fprintf(stderr, "buoy_6dof: design failed: %s\n", gw_strerror(st));
        return 1;
    }
    printf("site design, twin units on the six-DOF buoy (head seas, 9 bins):\n");
    printf("  J %.4g kg m^2, speed %.4g rad/s, k %.5g N m/rad, c %.5g N m s/rad\n", r.spin_inertia, r.spin_speed,
           r.stiffness, r.damping);
    printf("  mean net power %.4g W (%s; linear optimum %.4g W), %.4g kWh per year\n", r.mean_net_power,
           r.refined ? "FULL time domain" : "linear", r.linear_optimum_power, r.aep_kwh);
    printf("  max precession %.1f deg (limit 60), slowest decay %.3g 1/s, active 0x%x, energy residual %.2g\n",
           r.max_precession * 180 / PI, r.max_real_eig, r.active, r.max_energy_residual);
    printf("%6s %6s %8s %10s %10s %8s\n", "Hs m", "Tp s", "p", "net W", "linear W", "eps deg");
    for (int i = 0; i < 9; ++i)
        printf("%6.2f %6.2f %8.4f %10.4g %10.4g %8.1f\n", se[i].hs, se[i].tp, se[i].probability, se[i].net_power,
               se[i].net_power_linear, se[i].precession * 180 / PI);
    char path[8192];
    snprintf(path, sizeof path, "%s/buoy_6dof_design.csv", o->out);
    FILE *f = fopen(path, "w");
    if (!f) return 1;
    fprintf(f, "hs_m,tp_s,probability,net_W,net_linear_W,precession_deg\n");
    for (int i = 0; i < 9; ++i)
        fprintf(f, "%g,%g,%.6g,%.6g,%.6g,%.6g\n", se[i].hs, se[i].tp, se[i].probability, se[i].net_power,
                se[i].net_power_linear, se[i].precession * 180 / PI);
    fclose(f);
    printf("CSV: %s\n", path);
    return 0;
}

int main(int argc, char **argv)
{
    static char defdata[4096], defout[4096];
    opts o = {NULL, NULL, NAN, 0.25, 2.2, 1.0, 3.5, 30, 0, 8, GW_RADFIT_PER_PAIR}; /* seconds: NAN = the default of the mode */
    const gwx_num_opt num[] = {{"--seconds", &o.seconds}, {"--amplitude", &o.amp}, {"--omega", &o.omega},
                               {"--hs", &o.hs}, {"--tp", &o.tp}, {"--heading", &o.heading_deg}};
    gwx_blas_one_thread(); /* unless OPENBLAS_NUM_THREADS is set: gw_example.h */
    for (int i = 1; i < argc; ++i) {
        const char *a = argv[i];
        int more = i + 1 < argc;
        const int nr = gwx_num_option("buoy_6dof", num, sizeof num / sizeof num[0], argc, argv, &i);
        if (nr < 0) return 2;
        if (nr > 0) continue;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(argv[0], stdout);
            return 0;
        } else if (strcmp(a, "--data") == 0 && more) o.data = argv[++i];
        else if (strcmp(a, "--out") == 0 && more) o.out = argv[++i];
        else if (strcmp(a, "--design") == 0) o.design = 1;
        else if (strcmp(a, "--refine-evals") == 0 && more) {
            if (gwx_arg_uint("buoy_6dof", a, argv[++i], 100000u, &o.refine_evals)) return 2;
        }
        else if (strcmp(a, "--method") == 0 && more) {
            const char *m = argv[++i];
            if (strcmp(m, "vecfit") == 0) o.method = GW_RADFIT_VECFIT;
            else if (strcmp(m, "per-pair") == 0) o.method = GW_RADFIT_PER_PAIR;
            else {
                fprintf(stderr, "buoy_6dof: --method wants per-pair or vecfit, not '%s'\n", m);
                return 2;
            }
        }
        else {
            usage(argv[0], stderr);
            return 2;
        }
    }
    if (isnan(o.seconds)) o.seconds = o.design ? 120.0 : 300.0; /* the documented defaults */
    if (!(o.seconds >= 10 && o.seconds <= 1e5) || !(o.amp > 0) || !(o.omega > 0) || !(o.hs > 0) || !(o.tp > 0) ||
        !isfinite(o.heading_deg)) {
        fprintf(stderr, "buoy_6dof: out-of-range option (see --help)\n");
        return 2;
    }
    if (!o.data) {
        const char *env = getenv("GW_DATA_DIR");
        snprintf(defdata, sizeof defdata, "%s/hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc",
                 env && *env ? env : GW_EXAMPLES_DATA_DIR);
        o.data = defdata;
    }
    if (gwx_out_dir("buoy_6dof", o.out, defout, sizeof defout) != 0) return 1;
    o.out = defout;
    static hull H;
    fprintf(stderr, "buoy_6dof: reading %s\n", o.data);
    if (load_hull(o.data, o.heading_deg, o.method, &H) != 0) {
        free_hull(&H);
        return 1;
    }

    if (o.design) {
        int rc = design(&o, &H);
        free_hull(&H);
        return rc;
    }
    const char *tags[4] = {"regular_single", "regular_twin", "irregular_single", "irregular_twin"};
    result r[4];
    for (int k = 0; k < 4; ++k) {
        fprintf(stderr, "  run %d/4: %s (%g s)\n", k + 1, tags[k], o.seconds);
        if (run(&o, &H, k % 2, k / 2, tags[k], &r[k]) != 0) {
            free_hull(&H);
            return 1;
        }
    }
    char path[8192];
    snprintf(path, sizeof path, "%s/buoy_6dof_summary.csv", o.out);
    FILE *f = fopen(path, "w");
    if (!f) return 1;
    fprintf(f, "case,std_surge_m,std_sway_m,std_heave_m,std_roll_rad,std_pitch_rad,std_yaw_rad,max_eps1_rad,"
               "rms_yaw_moment_unit1_Nm,rms_yaw_moment_total_Nm,mean_pto_power_W\n");
    printf("regular head sea: a = %g m, w = %g rad/s; irregular: JONSWAP Hs %g m, Tp %g s, heading %g deg; "
           "statistics over the last %g s\n",
           o.amp, o.omega, o.hs, o.tp, o.heading_deg, o.seconds / 2);
    printf("%-17s %9s %9s %9s %9s %9s %9s %8s %12s %12s %10s\n", "case", "surge m", "sway m", "heave m",
           "roll rad", "pitch rad", "yaw rad", "eps1 rad", "Myaw unit Nm", "Myaw tot Nm", "power W");
    for (int k = 0; k < 4; ++k) {
        fprintf(f, "%s,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e\n", tags[k], r[k].std[0], r[k].std[1],
                r[k].std[2], r[k].std[3], r[k].std[4], r[k].std[5], r[k].max_eps, r[k].yaw_rms_unit,
                r[k].yaw_rms_total, r[k].power);
        printf("%-17s %9.3g %9.3g %9.3g %9.3g %9.3g %9.3g %8.3g %12.4g %12.4g %10.4g\n", tags[k], r[k].std[0],
               r[k].std[1], r[k].std[2], r[k].std[3], r[k].std[4], r[k].std[5], r[k].max_eps, r[k].yaw_rms_unit,
               r[k].yaw_rms_total, r[k].power);
    }
    fclose(f);
    printf("(std: standard deviations of surge, sway, heave [m] and roll, pitch, yaw [rad]; eps1: largest\n"
           " |precession| of unit 1 [rad]; Myaw: RMS of the units' yaw moment on the hull [N m])\n");
    printf("\nenergy over each run [J]: excitation + motor = mechanical (change from t = 0) + PTO + "
           "radiated + damping + restoring + end stops; residual relative to the largest flow\n");
    printf("%-17s %12s %12s %12s %12s %12s %10s\n", "case", "excitation", "mechanical", "PTO", "radiated",
           "damping", "residual");
    for (int k = 0; k < 4; ++k)
        printf("%-17s %12.5g %12.5g %12.5g %12.5g %12.5g %10.2e\n", tags[k], r[k].e_exc, r[k].e_mech,
               r[k].e_pto, r[k].e_rad, r[k].e_damp, r[k].e_resid);
    printf("\nlinear frequency-domain check (gw_body_linear_response / _sea_power, LINEAR units about rest; "
           "the runs use FULL units):\n");
    printf("%-17s %9s %9s %9s %9s %9s %9s %10s\n", "case", "surge m", "sway m", "heave m", "roll rad", "pitch rad", "yaw rad",
           "power W");
    for (int k = 0; k < 4; ++k) {
        printf("%-17s", tags[k]);
        for (int d = 0; d < 6; ++d) {
            if (isnan(r[k].lin_std[d])) printf(" %9s", "-");
            else printf(" %9.3g", r[k].lin_std[d]);
        }
        printf(" %10.4g\n", r[k].lin_power);
    }
    printf("twin yaw cancellation: regular head sea %.3g, oblique irregular sea %.3g (RMS total / RMS unit 1)\n",
           r[1].yaw_rms_total / fmax(r[1].yaw_rms_unit, 1e-300),
           r[3].yaw_rms_total / fmax(r[3].yaw_rms_unit, 1e-300));
    printf("CSV: %s/buoy_6dof_*.csv\n", o.out);
    plots(&o, H.obl_deg);
    free_hull(&H);
    return 0;
}
