/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * buoy_6dof: a real hull in six degrees of freedom with gyroscopic units
 * (docs/body.md). The Capytaine ellipsoid of the shared raw BEM files (a
 * half oblate spheroid, a = b = 4.5 m, c = 1.8 m, deep water) carries one
 * gyro unit or a counter-rotating twin pair, in a regular head sea and in
 * an oblique irregular (JONSWAP) sea: motions of every DOF, the yaw moment
 * the units put on the hull (single vs twin), PTO power.
 *
 * Hull data: each diagonal DOF pair (1,1)..(6,6) is read with gw_hydro_load
 * and its radiation kernel identified with gw_radfit_identify (A_inf
 * estimated); the pairs' state spaces are stacked into one block-diagonal
 * MIMO model (no off-diagonal radiation coupling: the ellipsoid's couplings
 * surge-pitch and sway-roll are left out), the excitation of every DOF at
 * heading 0 is read from the same file. The file has one heading; the
 * oblique sea rotates the head-sea excitation, which is exact for this
 * axisymmetric body (F1 = X1 cos b, F2 = X1 sin b, M4 = -X5 sin b,
 * M5 = X5 cos b). See the marked spot "gw_bem" below for the six-DOF path
 * (gw_bem_load + gw_radfit_identify_body) that replaces all of this.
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
 * Usage: buoy_6dof [--data FILE] [--out DIR] [--seconds S] [--amplitude A]
 *                  [--omega W] [--hs HS] [--tp TP] [--heading DEG] [--help]
 * Writes DIR/buoy_6dof_<case>.csv (time series), DIR/buoy_6dof_summary.csv
 * and, when gnuplot is on PATH, DIR/buoy_6dof_motions.png and
 * DIR/buoy_6dof_yaw.png.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <gyrowec/gyrowec.h>

#define PI 3.14159265358979323846
#define MAXN 1024  /* frequencies */
#define MAXR 96    /* radiation states */
#define NCOMP 200

typedef struct opts {
    const char *data, *out;
    double seconds, amp, omega, hs, tp, heading_deg;
} opts;

typedef struct hull {
    gw_body_params b;
    gw_real ra[MAXR * MAXR], rb[MAXR * 6], rc[6 * MAXR];
    gw_radiation_mimo rad;
    size_t nf;
    double omega[MAXN], xre[MAXN * 6], xim[MAXN * 6]; /* excitation per m, heading 0 */
} hull;

static void usage(const char *prog, FILE *f)
{
    fprintf(f,
            "usage: %s [options]\n"
            "  --data FILE     Capytaine NetCDF of the hull (default: $GW_DATA_DIR or ../shared/data,\n"
            "                  hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc)\n"
            "  --out DIR       output folder (default: buoy_6dof_out next to the program)\n"
            "  --seconds S     simulated time per run [s] (default 300; statistics over the last half)\n"
            "  --amplitude A   regular wave amplitude [m] (default 0.25)\n"
            "  --omega W       regular wave frequency [rad/s] (default 2.2)\n"
            "  --hs HS         irregular sea significant height [m] (default 1.0)\n"
            "  --tp TP         irregular sea peak period [s] (default 3.5)\n"
            "  --heading DEG   irregular sea heading from the bow [deg] (default 30)\n"
            "  --help          this text\n",
            prog);
}

static int load_hull(const char *path, hull *H)
{
    gw_body_params *b = &H->b;
    size_t nr = 0;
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
    /* ===================================================================
     * gw_bem: with the six-DOF BEM reader and the MIMO fit (v0.2), this
     * whole loop becomes
     *   gw_bem_load(path, &lp, &bem);
     *   gw_bem_get_restoring(bem, 0, c36);  gw_bem_get_excitation(bem, 0, k, re, im);
     *   gw_radfit_identify_body(bem, 0, GW_DOF_ALL, &rp, &mimo);
     *   gw_radfit_mimo_radiation(mimo, &b->radiation view); gw_radfit_mimo_ainf(mimo, a_inf);
     * with every significant off-diagonal pair and every heading included.
     * =================================================================== */
    double bmax[6] = {0, 0, 0, 0, 0, 0};
    for (int d = 0; d < 6; ++d) {
        gw_hydro_load_params lp;
        gw_hydro_load_params_init(&lp);
        lp.dof_i = lp.dof_j = d + 1;
        lp.heading = 0.0;
        gw_hydro *h = NULL;
        gw_status st = gw_hydro_load(path, &lp, &h);
        if (st != GW_OK) {
            fprintf(stderr, "buoy_6dof: cannot read DOF %d of %s: %s\n", d + 1, path, gw_strerror(st));
            return -1;
        }
        size_t n = gw_hydro_size(h);
        if (n > MAXN) n = MAXN;
        if (d == 0) H->nf = n;
        for (size_t i = 0; i < H->nf && i < n; ++i) {
            double w, a, bb, re = 0, im = 0;
            gw_hydro_get(h, i, &w, &a, &bb);
            if (gw_hydro_get_excitation(h, i, &re, &im) != GW_OK) re = im = 0;
            H->omega[i] = w;
            H->xre[6 * i + d] = re;
            H->xim[6 * i + d] = im;
        }
        double c = 0;
        if (gw_hydro_restoring(h, &c)) b->restoring[7 * d] = (gw_real)c;
        b->restoring[7 * d] += (gw_real)moor[d];
        b->damping[7 * d] = (gw_real)moor_damp[d];
        for (size_t i = 0; i < n; ++i) {
            double w, a, bb;
            gw_hydro_get(h, i, &w, &a, &bb);
            bmax[d] = fmax(bmax[d], fabs(bb));
        }
        /* a negligible diagonal pair (physics.md section 9: below 1e-6 of the
         * largest of its kind, translation or rotation): the yaw of this
         * axisymmetric body is numerical noise */
        {
            const int k0 = d < 3 ? 0 : 3;
            double ref = 0;
            for (int k = k0; k < k0 + 3; ++k) {
                double w, a, bb;
                if (k == d) continue;
                if (k < d) ref = fmax(ref, bmax[k]);
                else {
                    gw_hydro_load_params lq = lp;
                    gw_hydro *hk = NULL;
                    lq.dof_i = lq.dof_j = k + 1;
                    if (gw_hydro_load(path, &lq, &hk) != GW_OK) continue;
                    for (size_t i = 0; i < gw_hydro_size(hk); ++i) {
                        gw_hydro_get(hk, i, &w, &a, &bb);
                        ref = fmax(ref, fabs(bb));
                    }
                    gw_hydro_free(hk);
                }
            }
            if (bmax[d] < 1e-6 * ref) {
                fprintf(stderr, "  DOF %d: radiation negligible (max B %.3g vs %.3g): dropped\n", d + 1, bmax[d], ref);
                gw_hydro_free(h);
                continue;
            }
        }
        /* radiation of the pair */
        gw_radfit_params rp;
        gw_radfit_params_init(&rp);
        rp.order_max = 8;
        rp.r2_min = 0.98;
        gw_radfit *f = NULL;
        st = gw_radfit_identify(h, &rp, &f);
        if (st != GW_OK) {
            /* yaw of an axisymmetric body: no radiation (numerical noise) */
            fprintf(stderr, "  DOF %d: no radiation model (%s): dropped\n", d + 1, gw_strerror(st));
            gw_hydro_free(h);
            continue;
        }
        gw_radiation r;
        gw_radfit_quality q;
        memset(&q, 0, sizeof q);
        gw_radfit_get_quality(f, &q);
        gw_radfit_state_space(f, &r);
        b->a_inf[7 * d] = (gw_real)gw_radfit_ainf(f);
        fprintf(stderr, "  DOF %d: radiation order %zu, R2 A %.4f B %.4f, A_inf %.4g\n", d + 1, r.order,
                q.r2_added_mass, q.r2_damping, gw_radfit_ainf(f));
        if (nr + r.order <= MAXR) {
            /* stack the pair's state space: block (nr..nr+order), input and output DOF d */
            for (size_t i = 0; i < r.order; ++i) {
                for (size_t j = 0; j < r.order; ++j) H->ra[(nr + i) * MAXR + nr + j] = r.a[i * r.order + j];
                H->rb[(nr + i) * 6 + (size_t)d] = r.b[i];
                H->rc[(size_t)d * MAXR + nr + i] = r.c[i];
            }
            nr += r.order;
        }
        gw_radfit_free(f);
        gw_hydro_free(h);
    }
    /* pack the stacked arrays to the model's order */
    static gw_real a[MAXR * MAXR], bm[MAXR * 6], cm[6 * MAXR];
    for (size_t i = 0; i < nr; ++i)
        for (size_t j = 0; j < nr; ++j) a[i * nr + j] = H->ra[i * MAXR + j];
    memcpy(bm, H->rb, nr * 6 * sizeof *bm);
    for (size_t d = 0; d < 6; ++d)
        for (size_t k = 0; k < nr; ++k) cm[d * nr + k] = H->rc[d * MAXR + k];
    memcpy(H->ra, a, sizeof a);
    memcpy(H->rb, bm, sizeof bm);
    memcpy(H->rc, cm, sizeof cm);
    H->rad.struct_size = sizeof H->rad;
    H->rad.order = nr;
    H->rad.a = H->ra;
    H->rad.b = H->rb;
    H->rad.c = H->rc;
    b->radiation = nr ? &H->rad : NULL;
    return 0;
}

/* excitation per metre at omega (linear interpolation) and heading beta
 * (rotation of the head-sea RAO: exact for an axisymmetric hull) */
static void excitation_at(const hull *H, double w, double beta, double re[6], double im[6])
{
    size_t j = 0;
    while (j + 2 < H->nf && H->omega[j + 1] < w) j++;
    double t = (w - H->omega[j]) / (H->omega[j + 1] - H->omega[j]);
    if (t < 0) t = 0;
    if (t > 1) t = 1;
    double r0[6], i0[6];
    for (int d = 0; d < 6; ++d) {
        r0[d] = H->xre[6 * j + d] + t * (H->xre[6 * (j + 1) + d] - H->xre[6 * j + d]);
        i0[d] = H->xim[6 * j + d] + t * (H->xim[6 * (j + 1) + d] - H->xim[6 * j + d]);
    }
    const double cb = cos(beta), sb = sin(beta);
    const double rr[6] = {r0[0] * cb, r0[0] * sb, r0[2], -r0[4] * sb, r0[4] * cb, 0};
    const double ii[6] = {i0[0] * cb, i0[0] * sb, i0[2], -i0[4] * sb, i0[4] * cb, 0};
    memcpy(re, rr, sizeof rr);
    memcpy(im, ii, sizeof ii);
}

typedef struct result {
    double std[6], max_eps, yaw_rms_unit, yaw_rms_total, power;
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
        double re[6], im[6];
        excitation_at(H, o->omega, 0.0, re, im);
        om[0] = (gw_real)o->omega;
        for (int d = 0; d < 6; ++d) {
            amp[d] = (gw_real)(o->amp * hypot(re[d], im[d]));
            ph[d] = (gw_real)atan2(im[d], re[d]);
        }
        bw.struct_size = sizeof bw;
        bw.n = 1;
        bw.omega = om;
        bw.amplitude = amp;
        bw.phase = ph;
    } else {
        /* the RAO at the heading on the file's grid, then the sea (body_analysis.h) */
        static double re[MAXN * 6], im[MAXN * 6];
        const double beta = o->heading_deg * PI / 180;
        for (size_t i = 0; i < H->nf; ++i) excitation_at(H, H->omega[i], beta, re + 6 * i, im + 6 * i);
        gw_sea_params sea;
        gw_sea_params_init(&sea);
        sea.hs = o->hs;
        sea.tp = o->tp;
        sea.components = NCOMP;
        double lo, hi;
        gw_sea_band(&sea, &lo, &hi);
        if (hi > H->omega[H->nf - 1]) sea.omega_max = H->omega[H->nf - 1], sea.omega_min = lo;
        gw_status st = gw_body_sea_wave(&sea, H->nf, H->omega, re, im, om, amp, ph, NCOMP, &bw);
        if (st != GW_OK) {
            fprintf(stderr, "buoy_6dof: gw_body_sea_wave: %s\n", gw_strerror(st));
            return -1;
        }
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
    memset(res, 0, sizeof *res);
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
    const double m = (double)((n - n0 + 4) / 5);
    for (int d = 0; d < 6; ++d) res->std[d] = sqrt(fmax(0, s2[d] / m - (s1[d] / m) * (s1[d] / m)));
    res->yaw_rms_unit = sqrt(y1 / m);
    res->yaw_rms_total = sqrt(yt / m);
    res->power = ((double)e1.pto_energy - (double)e0.pto_energy) / ((double)(n - n0) * (double)sp.dt);
    gw_body_sim_free(s);
    return 0;
}

static void plots(const opts *o)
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
               "'Capytaine ellipsoid, oblique irregular sea: single unit vs twin pair'\n", o->out);
    const char *name[6] = {"surge [m]", "sway [m]", "heave [m]", "roll [rad]", "pitch [rad]", "yaw [rad]"};
    for (int d = 0; d < 6; ++d)
        fprintf(f, "set title '%s'\nset xlabel 't [s]'\nplot '%s/buoy_6dof_irregular_single.csv' u 1:%d w l "
                   "t 'single', '%s/buoy_6dof_irregular_twin.csv' u 1:%d w l t 'twin'\n",
                name[d], o->out, d + 2, o->out, d + 2);
    fprintf(f, "unset multiplot\n");
    fprintf(f, "set output '%s/buoy_6dof_yaw.png'\nset multiplot layout 2,1 title 'yaw moment of the units on the hull'\n", o->out);
    fprintf(f, "set title 'regular head sea'\nset ylabel 'N m'\nplot '%s/buoy_6dof_regular_single.csv' u 1:12 w l t 'single unit', "
               "'%s/buoy_6dof_regular_twin.csv' u 1:12 w l lw 2 t 'twin pair (sum)', '%s/buoy_6dof_regular_twin.csv' u 1:10 w l t 'twin: unit 1'\n",
            o->out, o->out, o->out);
    fprintf(f, "set title 'oblique irregular sea'\nplot '%s/buoy_6dof_irregular_single.csv' u 1:12 w l t 'single unit', "
               "'%s/buoy_6dof_irregular_twin.csv' u 1:12 w l lw 2 t 'twin pair (sum)'\nunset multiplot\n",
            o->out, o->out);
    fclose(f);
    snprintf(cmd, sizeof cmd, "gnuplot '%s' 2>&1", gp);
    if (system(cmd) != 0) printf("gnuplot failed: no plots\n");
    else printf("plots: %s/buoy_6dof_motions.png, %s/buoy_6dof_yaw.png\n", o->out, o->out);
}

int main(int argc, char **argv)
{
    static char defdata[4096], defout[4096];
    opts o = {NULL, NULL, 300, 0.25, 2.2, 1.0, 3.5, 30};
    for (int i = 1; i < argc; ++i) {
        const char *a = argv[i];
        int more = i + 1 < argc;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(argv[0], stdout);
            return 0;
        } else if (strcmp(a, "--data") == 0 && more) o.data = argv[++i];
        else if (strcmp(a, "--out") == 0 && more) o.out = argv[++i];
        else if (strcmp(a, "--seconds") == 0 && more) o.seconds = atof(argv[++i]);
        else if (strcmp(a, "--amplitude") == 0 && more) o.amp = atof(argv[++i]);
        else if (strcmp(a, "--omega") == 0 && more) o.omega = atof(argv[++i]);
        else if (strcmp(a, "--hs") == 0 && more) o.hs = atof(argv[++i]);
        else if (strcmp(a, "--tp") == 0 && more) o.tp = atof(argv[++i]);
        else if (strcmp(a, "--heading") == 0 && more) o.heading_deg = atof(argv[++i]);
        else {
            usage(argv[0], stderr);
            return 2;
        }
    }
    if (!(o.seconds >= 10 && o.seconds <= 1e5) || !(o.amp > 0) || !(o.omega > 0) || !(o.hs > 0) || !(o.tp > 0) ||
        !isfinite(o.heading_deg)) {
        fprintf(stderr, "buoy_6dof: out-of-range option (see --help)\n");
        return 2;
    }
    if (!o.data) {
        const char *env = getenv("GW_DATA_DIR");
        snprintf(defdata, sizeof defdata, "%s/hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc",
                 env && *env ? env : "../shared/data");
        o.data = defdata;
    }
    if (!o.out) {
        const char *sl = strrchr(argv[0], '/');
        if (sl) snprintf(defout, sizeof defout, "%.*s/buoy_6dof_out", (int)(sl - argv[0]), argv[0]);
        else snprintf(defout, sizeof defout, "buoy_6dof_out");
        o.out = defout;
    }
    if (mkdir(o.out, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "buoy_6dof: cannot create %s: %s\n", o.out, strerror(errno));
        return 1;
    }
    static hull H;
    fprintf(stderr, "buoy_6dof: reading %s\n", o.data);
    if (load_hull(o.data, &H) != 0) return 1;

    const char *tags[4] = {"regular_single", "regular_twin", "irregular_single", "irregular_twin"};
    result r[4];
    for (int k = 0; k < 4; ++k) {
        fprintf(stderr, "  run %d/4: %s (%g s)\n", k + 1, tags[k], o.seconds);
        if (run(&o, &H, k % 2, k / 2, tags[k], &r[k]) != 0) return 1;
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
    printf("%-17s %9s %9s %9s %9s %9s %9s %8s %12s %12s %10s\n", "case", "surge m", "sway m", "heave m", "roll",
           "pitch", "yaw", "eps1", "Myaw unit", "Myaw total", "power W");
    for (int k = 0; k < 4; ++k) {
        fprintf(f, "%s,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e\n", tags[k], r[k].std[0], r[k].std[1],
                r[k].std[2], r[k].std[3], r[k].std[4], r[k].std[5], r[k].max_eps, r[k].yaw_rms_unit,
                r[k].yaw_rms_total, r[k].power);
        printf("%-17s %9.3g %9.3g %9.3g %9.3g %9.3g %9.3g %8.3g %12.4g %12.4g %10.4g\n", tags[k], r[k].std[0],
               r[k].std[1], r[k].std[2], r[k].std[3], r[k].std[4], r[k].std[5], r[k].max_eps, r[k].yaw_rms_unit,
               r[k].yaw_rms_total, r[k].power);
    }
    fclose(f);
    printf("(std: standard deviations; Myaw: RMS of the units' yaw moment on the hull [N m])\n");
    printf("CSV: %s/buoy_6dof_*.csv\n", o.out);
    plots(&o);
    return 0;
}
