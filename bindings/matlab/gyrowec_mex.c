/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gyrowec_mex: the Octave/MATLAB gateway of gyrowec (docs/embedding.md).
 *
 *   v   = gyrowec_mex('version')
 *   out = gyrowec_mex('simulate', p, t_end, every)
 *         p: struct (gyrowec_paper_case() makes one): dt, hull (inertia,
 *         a_inf, restoring, linear_damping, radiation.A/B/C), gyro
 *         (spin_inertia, transverse_inertia, gimbal_inertia (3), spin_speed,
 *         model 0/1/2, spin_mode 0/1, precession_limit) or [], pto
 *         (stiffness, damping, torque_max) or [], wave (n x 3: amplitude
 *         N m, omega rad/s, phase rad) or [], moment and pto_torque
 *         (constant inputs, N m), pitch0 ... precession_rate0.
 *         out: struct of column vectors, one per gw_sim_run channel, from
 *         t = 0 (included) to t_end every `every` steps.
 *   fit = gyrowec_mex('fit_radiation', omega, added_mass, damping, a_inf, opts)
 *         a_inf = NaN: unknown (estimated); opts: struct with order_min,
 *         order_max, r2_min, iterations, omega_min, omega_max (any subset) or [].
 *   fit = gyrowec_mex('radiation_from_tf', num, den, a_inf)
 *         fit: order, a_inf, num, den, poles_re, poles_im, r2_added_mass,
 *         r2_damping, passivity_margin, A, B, C (state space).
 * Errors: error ids gyrowec:<GW_STATUS> with the library's log in the message.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mex.h"

#include <gyrowec/gyrowec.h>
#include <gyrowec/sim_io.h>

/* resources released before an error unwinds the MEX call */
typedef struct cleanup {
    gw_sim *sim;
    gw_hydro *hydro;
    gw_radfit *fit;
    char log[4096];
} cleanup;

static void release(cleanup *c)
{
    gw_sim_free(c->sim);
    gw_hydro_free(c->hydro);
    gw_radfit_free(c->fit);
    c->sim = NULL;
    c->hydro = NULL;
    c->fit = NULL;
}

static void fail(cleanup *c, const char *what, gw_status st)
{
    char id[64], msg[6000];
    release(c);
    snprintf(id, sizeof id, "gyrowec:%s", gw_status_name(st));
    snprintf(msg, sizeof msg, "%s: %s (%s)%s%s", what, gw_status_name(st), gw_strerror(st),
             c->log[0] ? "\nlog:\n" : "", c->log);
    mexErrMsgIdAndTxt(id, "%s", msg);
}

static void usage(cleanup *c, const char *msg)
{
    release(c);
    mexErrMsgIdAndTxt("gyrowec:usage", "%s", msg);
}

static void log_cb(void *user, gw_status s, const char *message)
{
    cleanup *c = (cleanup *)user;
    size_t n = strlen(c->log);
    (void)s;
    if (n + 2 < sizeof c->log) snprintf(c->log + n, sizeof c->log - n, "%s\n", message);
}

/* a scalar field of a struct, or def when absent/empty */
static double field(cleanup *c, const mxArray *s, const char *name, double def)
{
    const mxArray *f;
    if (!s || !mxIsStruct(s)) return def;
    f = mxGetField(s, 0, name);
    if (!f || mxIsEmpty(f)) return def;
    if (!mxIsDouble(f) || mxIsComplex(f) || mxGetNumberOfElements(f) != 1) {
        char m[200];
        snprintf(m, sizeof m, "field %s must be a real double scalar", name);
        usage(c, m);
    }
    return mxGetScalar(f);
}

static const mxArray *sub(const mxArray *s, const char *name)
{
    const mxArray *f = (s && mxIsStruct(s)) ? mxGetField(s, 0, name) : NULL;
    return (f && !mxIsEmpty(f)) ? f : NULL;
}

static const double *doubles(cleanup *c, const mxArray *a, size_t n, const char *what)
{
    char m[200];
    if (!a || !mxIsDouble(a) || mxIsComplex(a) || (n != (size_t)-1 && mxGetNumberOfElements(a) != n)) {
        snprintf(m, sizeof m, "%s: expected a real double array%s", what, n != (size_t)-1 ? " of the right size" : "");
        usage(c, m);
    }
    return mxGetPr(a);
}

static mxArray *column(const double *v, size_t n)
{
    mxArray *a = mxCreateDoubleMatrix(n, 1, mxREAL);
    if (n) memcpy(mxGetPr(a), v, n * sizeof(double));
    return a;
}

static void simulate(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[], cleanup *c)
{
    const mxArray *p, *h, *g, *t, *w;
    gw_sim_params sp;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_pto_params pto;
    gw_wave wave = {0, NULL};
    gw_wave_component *comps = NULL;
    double t_end, every_d;
    size_t every, nsteps, nrow, rows = 0, i, k;
    const int nch = gw_sim_channel_count();
    double *data;
    mxArray *out;
    const char **names;
    gw_status st;
    if (nrhs != 4 || !mxIsStruct(prhs[1])) usage(c, "out = gyrowec_mex('simulate', p, t_end, every)");
    if (nlhs > 1) usage(c, "simulate returns one struct");
    p = prhs[1];
    t_end = mxGetScalar(prhs[2]);
    every_d = mxGetScalar(prhs[3]);
    if (!(every_d >= 1) || every_d != floor(every_d) || every_d > 1e12) usage(c, "every: a whole number >= 1");
    every = (size_t)every_d;
    gw_sim_params_init(&sp);
    sp.dt = field(c, p, "dt", sp.dt);
    sp.pitch0 = field(c, p, "pitch0", 0);
    sp.pitch_rate0 = field(c, p, "pitch_rate0", 0);
    sp.precession0 = field(c, p, "precession0", 0);
    sp.precession_rate0 = field(c, p, "precession_rate0", 0);
    if (!(t_end >= 0) || !(sp.dt > 0) || t_end / sp.dt > 1e9) usage(c, "t_end >= 0 and dt > 0 (at most 1e9 steps)");
    h = sub(p, "hull");
    if (!h) usage(c, "p.hull is required");
    gw_hull_params_init(&hull);
    hull.inertia = field(c, h, "inertia", 0);
    hull.a_inf = field(c, h, "a_inf", 0);
    hull.restoring = field(c, h, "restoring", 0);
    hull.linear_damping = field(c, h, "linear_damping", 0);
    {
        const mxArray *r = sub(h, "radiation");
        if (r) {
            const mxArray *B = sub(r, "B");
            size_t n = B ? mxGetNumberOfElements(B) : 0, j;
            const double *a, *b, *cc;
            if (n > GW_MAX_RAD_ORDER) usage(c, "radiation order above GW_MAX_RAD_ORDER");
            a = doubles(c, sub(r, "A"), n * n, "radiation.A (n x n)");
            b = doubles(c, B, n, "radiation.B");
            cc = doubles(c, sub(r, "C"), n, "radiation.C (n)");
            hull.radiation.order = n;
            for (i = 0; i < n; ++i)
                for (j = 0; j < n; ++j) hull.radiation.a[i * n + j] = a[j * n + i]; /* column-major in */
            for (i = 0; i < n; ++i) {
                hull.radiation.b[i] = b[i];
                hull.radiation.c[i] = cc[i];
            }
        }
    }
    g = sub(p, "gyro");
    if (g) {
        const mxArray *gi = sub(g, "gimbal_inertia");
        gw_gyro_params_init(&gyro);
        gyro.spin_inertia = field(c, g, "spin_inertia", 0);
        gyro.transverse_inertia = field(c, g, "transverse_inertia", 0);
        gyro.spin_speed = field(c, g, "spin_speed", 0);
        gyro.model = (gw_gyro_model)(int)field(c, g, "model", GW_GYRO_FULL);
        gyro.spin_mode = (gw_spin_mode)(int)field(c, g, "spin_mode", GW_SPIN_HELD);
        gyro.precession_limit = field(c, g, "precession_limit", INFINITY);
        if (gi) {
            const double *v = doubles(c, gi, 3, "gyro.gimbal_inertia (3 values)");
            for (i = 0; i < 3; ++i) gyro.gimbal_inertia[i] = v[i];
        }
    }
    t = sub(p, "pto");
    gw_pto_params_init(&pto);
    if (t) {
        pto.stiffness = field(c, t, "stiffness", 0);
        pto.damping = field(c, t, "damping", 0);
        pto.torque_max = field(c, t, "torque_max", INFINITY);
    }
    w = sub(p, "wave");
    if (w) {
        size_t n;
        const double *v;
        if (!mxIsDouble(w) || mxGetN(w) != 3) usage(c, "p.wave: an n x 3 matrix [amplitude omega phase]");
        n = mxGetM(w);
        v = mxGetPr(w);
        comps = (gw_wave_component *)mxCalloc(n, sizeof *comps);
        for (i = 0; i < n; ++i) {
            comps[i].amplitude = v[i];
            comps[i].omega = v[n + i];
            comps[i].phase = v[2 * n + i];
        }
        wave.n = n;
        wave.components = comps;
    }
    st = gw_sim_create(&sp, &hull, g ? &gyro : NULL, g && t ? &pto : NULL, &wave, &c->sim);
    if (st != GW_OK) fail(c, "gw_sim_create", st);
    st = gw_sim_set_moment(c->sim, field(c, p, "moment", 0));
    if (st != GW_OK) fail(c, "gw_sim_set_moment", st);
    if (g) {
        st = gw_sim_set_pto_torque(c->sim, field(c, p, "pto_torque", 0));
        if (st != GW_OK) fail(c, "gw_sim_set_pto_torque", st);
    }
    nsteps = (size_t)floor(t_end / sp.dt + 0.5);
    nrow = nsteps / every;
    data = (double *)mxCalloc((nrow + 1) * (size_t)nch, sizeof(double));
    st = gw_sim_sample(c->sim, GW_SIM_MASK_ALL, data);
    if (st != GW_OK) fail(c, "gw_sim_sample", st);
    st = gw_sim_run(c->sim, nsteps, every, GW_SIM_MASK_ALL, data + nch, nrow, &rows);
    if (st != GW_OK) fail(c, "gw_sim_run", st);
    names = (const char **)mxCalloc((size_t)nch, sizeof *names);
    for (k = 0; k < (size_t)nch; ++k) names[k] = gw_sim_channel_name((int)k, NULL);
    out = mxCreateStructMatrix(1, 1, nch, names);
    for (k = 0; k < (size_t)nch; ++k) {
        mxArray *col = mxCreateDoubleMatrix(rows + 1, 1, mxREAL);
        double *d = mxGetPr(col);
        for (i = 0; i <= rows; ++i) d[i] = data[i * (size_t)nch + k];
        mxSetField(out, 0, names[k], col);
    }
    release(c);
    plhs[0] = out;
}

static mxArray *fit_struct(cleanup *c)
{
    static const char *names[] = {"order", "a_inf", "num", "den", "poles_re", "poles_im", "r2_added_mass",
                                  "r2_damping", "passivity_margin", "A", "B", "C"};
    size_t n = gw_radfit_order(c->fit), i, j;
    double num[GW_MAX_RAD_ORDER], den[GW_MAX_RAD_ORDER + 1], re[GW_MAX_RAD_ORDER], im[GW_MAX_RAD_ORDER];
    gw_radfit_quality q = {.struct_size = sizeof q};
    gw_radiation r;
    mxArray *out, *A;
    gw_status st;
    if ((st = gw_radfit_tf(c->fit, num, den)) != GW_OK) fail(c, "gw_radfit_tf", st);
    if ((st = gw_radfit_poles(c->fit, re, im)) != GW_OK) fail(c, "gw_radfit_poles", st);
    if ((st = gw_radfit_get_quality(c->fit, &q)) != GW_OK) fail(c, "gw_radfit_get_quality", st);
    if ((st = gw_radfit_state_space(c->fit, &r)) != GW_OK) fail(c, "gw_radfit_state_space", st);
    out = mxCreateStructMatrix(1, 1, 12, names);
    mxSetField(out, 0, "order", mxCreateDoubleScalar((double)n));
    mxSetField(out, 0, "a_inf", mxCreateDoubleScalar(gw_radfit_ainf(c->fit)));
    mxSetField(out, 0, "num", column(num, n));
    mxSetField(out, 0, "den", column(den, n + 1));
    mxSetField(out, 0, "poles_re", column(re, n));
    mxSetField(out, 0, "poles_im", column(im, n));
    mxSetField(out, 0, "r2_added_mass", mxCreateDoubleScalar(q.r2_added_mass));
    mxSetField(out, 0, "r2_damping", mxCreateDoubleScalar(q.r2_damping));
    mxSetField(out, 0, "passivity_margin", mxCreateDoubleScalar(q.passivity_margin));
    A = mxCreateDoubleMatrix(r.order, r.order, mxREAL);
    for (i = 0; i < r.order; ++i)
        for (j = 0; j < r.order; ++j) mxGetPr(A)[j * r.order + i] = r.a[i * r.order + j];
    mxSetField(out, 0, "A", A);
    mxSetField(out, 0, "B", column(r.b, r.order));
    mxSetField(out, 0, "C", column(r.c, r.order));
    return out;
}

static void fit_radiation(int nrhs, const mxArray *prhs[], mxArray *plhs[], cleanup *c)
{
    const double *w, *a, *b;
    size_t n;
    double a_inf;
    const mxArray *o;
    gw_radfit_params rp;
    gw_status st;
    if (nrhs < 5 || nrhs > 6) usage(c, "fit = gyrowec_mex('fit_radiation', omega, added_mass, damping, a_inf, opts)");
    n = mxGetNumberOfElements(prhs[1]);
    w = doubles(c, prhs[1], n, "omega");
    a = doubles(c, prhs[2], n, "added_mass");
    b = doubles(c, prhs[3], n, "damping");
    a_inf = mxGetScalar(prhs[4]);
    st = gw_hydro_create(n, w, a, b, &c->hydro);
    if (st != GW_OK) fail(c, "gw_hydro_create", st);
    if (!isnan(a_inf) && (st = gw_hydro_set_ainf(c->hydro, a_inf)) != GW_OK) fail(c, "gw_hydro_set_ainf", st);
    gw_radfit_params_init(&rp);
    o = nrhs == 6 ? prhs[5] : NULL;
    rp.order_min = (int)field(c, o, "order_min", rp.order_min);
    rp.order_max = (int)field(c, o, "order_max", rp.order_max);
    rp.r2_min = field(c, o, "r2_min", rp.r2_min);
    rp.iterations = (int)field(c, o, "iterations", rp.iterations);
    rp.omega_min = field(c, o, "omega_min", rp.omega_min);
    rp.omega_max = field(c, o, "omega_max", rp.omega_max);
    rp.log = log_cb;
    rp.log_user = c;
    st = gw_radfit_identify(c->hydro, &rp, &c->fit);
    if (st != GW_OK) fail(c, "gw_radfit_identify", st);
    plhs[0] = fit_struct(c);
    release(c);
}

static void from_tf(int nrhs, const mxArray *prhs[], mxArray *plhs[], cleanup *c)
{
    size_t n;
    gw_status st;
    if (nrhs != 4) usage(c, "fit = gyrowec_mex('radiation_from_tf', num, den, a_inf)");
    n = mxGetNumberOfElements(prhs[1]);
    st = gw_radfit_from_tf(n, doubles(c, prhs[1], n, "num"), doubles(c, prhs[2], n + 1, "den (numel(num) + 1)"),
                           mxGetScalar(prhs[3]), &c->fit);
    if (st != GW_OK) fail(c, "gw_radfit_from_tf", st);
    plhs[0] = fit_struct(c);
    release(c);
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    cleanup c;
    char cmd[64];
    memset(&c, 0, sizeof c);
    if (nrhs < 1 || !mxIsChar(prhs[0]) || mxGetString(prhs[0], cmd, sizeof cmd) != 0)
        usage(&c, "gyrowec_mex(command, ...): command 'version', 'simulate', 'fit_radiation' or 'radiation_from_tf'");
    if (strcmp(cmd, "version") == 0) {
        plhs[0] = mxCreateString(gw_version_string());
    } else if (strcmp(cmd, "simulate") == 0) {
        simulate(nlhs, plhs, nrhs, prhs, &c);
    } else if (strcmp(cmd, "fit_radiation") == 0) {
        fit_radiation(nrhs, prhs, plhs, &c);
    } else if (strcmp(cmd, "radiation_from_tf") == 0) {
        from_tf(nrhs, prhs, plhs, &c);
    } else {
        usage(&c, "unknown command (use 'version', 'simulate', 'fit_radiation' or 'radiation_from_tf')");
    }
}
