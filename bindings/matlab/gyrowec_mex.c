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
 *         (the PTO law, pto.h: stiffness, damping, torque_max, spring
 *         'linear'/'sine' (or 0/1), reactive 0/1 (damping < 0 allowed),
 *         power_max, limit_onset, limit_angle (L: limit_inv_span derived) or
 *         limit_inv_span, limit_gain) or [],
 *         losses (generator_efficiency, motor_efficiency, bearing_viscous,
 *         bearing_coulomb, coulomb_smoothing) or [], endstop (stiffness,
 *         damping) or [], wave (n x 3: amplitude N m, omega rad/s, phase
 *         rad) or [], moment and pto_torque (constant inputs, N m),
 *         pitch0 ... precession_rate0, quadratic_damping (the hull's drag
 *         b_q [N m s^2/rad^2] >= 0, moment -b_q |pitch'| pitch'; default 0).
 *         out: struct of column vectors, one per gw_sim_run channel, from
 *         t = 0 (included) to t_end every `every` steps, and drag_loss [J]
 *         (gw_sim_energy.drag_loss: the drag's dissipation, a term of the
 *         energy balance next to damping_loss).
 *   out = gyrowec_mex('simulate_body', p, t_end, every)
 *         the six-DOF body (body.h): p.dt, p.body (dof_mask (bits surge..yaw,
 *         default 63), mass, a_inf, restoring, damping (6 x 6 each, SI),
 *         radiation.A (n x n), .B (n x 6), .C (6 x n) or []), p.units
 *         (struct array, 0..4 units: the gyro fields of 'simulate', mount
 *         (3 x 3 R_u: columns precession axis, second axis, spin axis in
 *         hull axes; default eye(3)), pto (as 'simulate'); with a library
 *         of the v0.3 body parity (GWB_BODY_PARITY, detected from the
 *         headers) also losses,
 *         endstop (as 'simulate') and pto_torque [N m]), p.wave (omega
 *         n x 1, amplitude n x 6, phase n x 6) or [], p.force (6 constant
 *         generalised forces, N / N m), p.quadratic_damping (6 drag
 *         coefficients b_q surge..yaw [N s^2/m^2, N m s^2/rad^2] >= 0,
 *         f_k = -b_q,k |v_k| v_k; default zeros; v0.3 parity build).
 *         out: t, x, v (rows x 6), precession, precession_rate, spin_rate,
 *         pto_torque, pto_power, motor_torque (rows x nunits),
 *         moment_on_hull (rows x 3 nunits), the energy columns
 *         excitation_work ... mechanical_energy (gw_body_sim_run channels)
 *         and drag_loss [J] (gw_body_energy.drag_loss).
 *   fit = gyrowec_mex('fit_radiation', omega, added_mass, damping, a_inf, opts)
 *         a_inf = NaN: unknown (estimated); opts: struct with order_min,
 *         order_max, r2_min, iterations, omega_min, omega_max (any subset) or [].
 *   fit = gyrowec_mex('radiation_from_tf', num, den, a_inf)
 *         fit: order, a_inf, num, den, poles_re, poles_im, r2_added_mass,
 *         r2_damping, passivity_margin, A, B, C (state space).
 *   rep = gyrowec_mex('radiation_causality', omega, added_mass, damping, opts)
 *         the Kramers-Kronig check of one pair's data (gw_radfit_causality;
 *         docs/radfit.md, "Causality of the data"): omega [rad/s] > 0
 *         increasing, A, B of one pair; opts: struct with omega_min,
 *         omega_max (the band [rad/s], 0 = no bound) or [] / absent.
 *         rep: residual_max (max |e| / scale, a fraction), omega_at_max
 *         [rad/s], residual_rms (/ scale), scale (max |B + jw (A - a_inf)|
 *         on the band, K's unit), a_inf (the fitted c0), tail_c1, tail_b,
 *         omega_min, omega_max (the band's data points), points, and
 *         residual (column: e(w) = w (A - A_KK - c0 - c1 w^2) at every
 *         omega [K's unit], NaN outside the band).
 * Errors: error ids gyrowec:<GW_STATUS> with the library's log in the message.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "mex.h"

#include <gyrowec/gyrowec.h>
#include <gyrowec/body.h>
#include <gyrowec/body_io.h>
#include <gyrowec/sim_io.h>

/* The v0.3 body parity (gw_body_sim_set_losses, _set_endstop,
 * _set_pto_torque, _set_quadratic_damping) is detected from the headers,
 * so a by-hand mkoctfile or MATLAB mex build needs no -D flag: it came with
 * body state format 2 (docs/api-changes.md, "engine" branch). A library
 * before v0.3 (format 1) builds without it; -DGWB_BODY_PARITY=1 forces it. */
#if !defined(GWB_BODY_PARITY) && defined(GW_BODY_STATE_VERSION)
#  if GW_BODY_STATE_VERSION >= 2
#    define GWB_BODY_PARITY 1
#  endif
#endif

/* resources released before an error unwinds the MEX call */
typedef struct cleanup {
    gw_sim *sim;
    gw_body_sim *body;
    gw_hydro *hydro;
    gw_radfit *fit;
    char log[4096];
} cleanup;

static void release(cleanup *c)
{
    gw_sim_free(c->sim);
    gw_body_sim_free(c->body);
    gw_hydro_free(c->hydro);
    gw_radfit_free(c->fit);
    c->sim = NULL;
    c->body = NULL;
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

/* src with every `from` (may be NULL: none) replaced by `to`, appended to buf (n bytes) */
static void put_mapped(char *buf, size_t n, const char *src, const char *from, const char *to)
{
    size_t k = strlen(buf), lf = from ? strlen(from) : 0, lt = to ? strlen(to) : 0;
    while (*src && k + 1 < n) {
        if (lf && strncmp(src, from, lf) == 0) {
            size_t q;
            for (q = 0; q < lt && k + 1 < n; ++q) buf[k++] = to[q];
            src += lf;
        } else {
            buf[k++] = *src++;
        }
    }
    buf[k] = '\0';
}

/*
 * fail() with the runtime tier's reason for the same inputs (gw_reason,
 * common.h; issue 20): "what: GW_X (...): field: reason", the library's
 * argument prefix `from` ("law.") shown as the MEX struct `to`
 * ("p.units(1).pto.").
 */
static void fail_why(cleanup *c, const char *what, gw_status st, const gw_reason *why, const char *from,
                     const char *to)
{
    char id[64], msg[6000];
    release(c);
    snprintf(id, sizeof id, "gyrowec:%s", gw_status_name(st));
    snprintf(msg, sizeof msg, "%s: %s (%s)", what, gw_status_name(st), gw_strerror(st));
    if (why && why->field && why->field[0]) {
        put_mapped(msg, sizeof msg, ": ", NULL, NULL);
        put_mapped(msg, sizeof msg, why->field, from, to);
        if (why->reason && why->reason[0]) {
            put_mapped(msg, sizeof msg, ": ", NULL, NULL);
            put_mapped(msg, sizeof msg, why->reason, from, to);
        }
    }
    if (c->log[0]) {
        put_mapped(msg, sizeof msg, "\nlog:\n", NULL, NULL);
        put_mapped(msg, sizeof msg, c->log, NULL, NULL);
    }
    mexErrMsgIdAndTxt(id, "%s", msg);
}
#define SIM_WHY(call) ((void)(call))
#define BODY_WHY(call) ((void)(call))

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


/* a reason for the log that error messages carry */
#if defined(__GNUC__)
static void note(cleanup *c, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
#endif
static void note(cleanup *c, const char *fmt, ...)
{
    size_t n = strlen(c->log);
    va_list ap;
    if (n + 2 >= sizeof c->log) return;
    va_start(ap, fmt);
    vsnprintf(c->log + n, sizeof c->log - n, fmt, ap);
    va_end(ap);
    n = strlen(c->log);
    if (n + 2 < sizeof c->log) strcat(c->log, "\n");
}

/* The PTO law of a pto struct (where names the struct in messages): the
 * fields of pto.h, 0/absent ratings = unlimited. *create gets the
 * gw_pto_params the simulator is created with (damping clamped at 0: the
 * law is told after creation). */
static void pto_law_of(cleanup *c, const mxArray *t, const char *where, gw_pto_law *law, gw_pto_params *create)
{
    const mxArray *sp = sub(t, "spring");
    char buf[32];
    gw_status st;
    gw_pto_law_init(law);
    gw_pto_params_init(create);
    if (!t) return;
    law->stiffness = field(c, t, "stiffness", 0);
    law->damping = field(c, t, "damping", 0);
    law->torque_max = field(c, t, "torque_max", INFINITY);
    law->power_max = field(c, t, "power_max", INFINITY);
    law->limit_onset = field(c, t, "limit_onset", INFINITY);
    law->limit_inv_span = field(c, t, "limit_inv_span", 0);
    law->limit_gain = field(c, t, "limit_gain", 0);
    law->limit_angle = field(c, t, "limit_angle", 0);
    if (law->torque_max == 0) law->torque_max = INFINITY;
    if (law->power_max == 0) law->power_max = INFINITY;
    if (law->limit_onset == 0) law->limit_onset = INFINITY;
    {
        double r = field(c, t, "reactive", 0);
        if (r != 0 && r != 1) {
            note(c, "%s.reactive = %g: must be 0 or 1", where, r);
            fail(c, "PTO law", GW_EINVAL);
        }
        law->reactive = (int)r;
    }
    if (sp && mxIsChar(sp)) {
        if (mxGetString(sp, buf, sizeof buf) != 0) buf[0] = 0;
        if (strcmp(buf, "linear") == 0) law->spring = GW_PTO_SPRING_LINEAR;
        else if (strcmp(buf, "sine") == 0) law->spring = GW_PTO_SPRING_SINE;
        else {
            note(c, "%s.spring: 'linear' or 'sine'", where);
            fail(c, "PTO law", GW_EINVAL);
        }
    } else {
        double v = field(c, t, "spring", 0);
        if (v != 0 && v != 1) {
            note(c, "%s.spring = %g: must be 'linear' (0) or 'sine' (1)", where, v);
            fail(c, "PTO law", GW_EINVAL);
        }
        law->spring = v == 1 ? GW_PTO_SPRING_SINE : GW_PTO_SPRING_LINEAR;
    }
    st = gw_pto_law_check(law);
    if (st != GW_OK) {
        gw_reason why = {"", ""};
        char to[96];
        (void)gw_pto_law_check_reason(law, &why);
        snprintf(to, sizeof to, "%s.", where);
        fail_why(c, "gw_pto_law_check", st, &why, "law.", to);
    }
    create->stiffness = law->stiffness;
    create->damping = law->damping < 0 ? 0 : law->damping;
    create->torque_max = law->torque_max;
}

/* the gyro of a struct */
static void gyro_of(cleanup *c, const mxArray *g, gw_gyro_params *gyro)
{
    const mxArray *gi = sub(g, "gimbal_inertia");
    size_t i;
    gw_gyro_params_init(gyro);
    gyro->spin_inertia = field(c, g, "spin_inertia", 0);
    gyro->transverse_inertia = field(c, g, "transverse_inertia", 0);
    gyro->spin_speed = field(c, g, "spin_speed", 0);
    gyro->model = (gw_gyro_model)(int)field(c, g, "model", GW_GYRO_FULL);
    gyro->spin_mode = (gw_spin_mode)(int)field(c, g, "spin_mode", GW_SPIN_HELD);
    gyro->precession_limit = field(c, g, "precession_limit", INFINITY);
    if (gi) {
        const double *v = doubles(c, gi, 3, "gyro.gimbal_inertia (3 values)");
        for (i = 0; i < 3; ++i) gyro->gimbal_inertia[i] = v[i];
    }
}

/* losses of a struct, or none when absent */
static int losses_of(cleanup *c, const mxArray *l, gw_sim_loss_params *loss)
{
    gw_sim_loss_params_init(loss);
    if (!l) return 0;
    loss->generator_efficiency = field(c, l, "generator_efficiency", loss->generator_efficiency);
    loss->motor_efficiency = field(c, l, "motor_efficiency", loss->motor_efficiency);
    loss->bearing_viscous = field(c, l, "bearing_viscous", loss->bearing_viscous);
    loss->bearing_coulomb = field(c, l, "bearing_coulomb", loss->bearing_coulomb);
    loss->coulomb_smoothing = field(c, l, "coulomb_smoothing", loss->coulomb_smoothing);
    return 1;
}

/* The common arguments of the simulate commands: (cmd, p, t_end, every);
 * sp gets defaults and p.dt; *nsteps and *every the run. */
static const mxArray *run_args(cleanup *c, int nlhs, int nrhs, const mxArray *prhs[], const char *cmd,
                               gw_sim_params *sp, size_t *nsteps, size_t *every)
{
    char m[160];
    double t_end, every_d;
    snprintf(m, sizeof m, "out = gyrowec_mex('%s', p, t_end, every)", cmd);
    if (nrhs != 4 || !mxIsStruct(prhs[1])) usage(c, m);
    if (nlhs > 1) usage(c, "the simulate commands return one struct");
    t_end = mxGetScalar(prhs[2]);
    every_d = mxGetScalar(prhs[3]);
    if (!(every_d >= 1) || every_d != floor(every_d) || every_d > 1e12) usage(c, "every: a whole number >= 1");
    *every = (size_t)every_d;
    gw_sim_params_init(sp);
    sp->dt = field(c, prhs[1], "dt", sp->dt);
    if (!(t_end >= 0) || !(sp->dt > 0) || t_end / sp->dt > 1e9) usage(c, "t_end >= 0 and dt > 0 (at most 1e9 steps)");
    *nsteps = (size_t)floor(t_end / sp->dt + 0.5);
    return prhs[1];
}

static void simulate(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[], cleanup *c)
{
    const mxArray *p, *h, *g, *t, *w;
    gw_sim_params sp;
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_pto_params pto;
    gw_pto_law law;
    gw_sim_loss_params loss;
    gw_wave wave = {0, NULL};
    gw_wave_component *comps = NULL;
    size_t every, nsteps, nrow, rows = 0, i, k;
    const int nch = gw_sim_channel_count();
    double *data, *drag;
    mxArray *out;
    const char **names;
    gw_status st;
    p = run_args(c, nlhs, nrhs, prhs, "simulate", &sp, &nsteps, &every);
    sp.pitch0 = field(c, p, "pitch0", 0);
    sp.pitch_rate0 = field(c, p, "pitch_rate0", 0);
    sp.precession0 = field(c, p, "precession0", 0);
    sp.precession_rate0 = field(c, p, "precession_rate0", 0);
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
    if (g) gyro_of(c, g, &gyro);
    t = sub(p, "pto");
    pto_law_of(c, t, "p.pto", &law, &pto);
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
    if ((st = gw_hull_params_check(&hull)) != GW_OK) {
        gw_reason why = {"", ""};
        SIM_WHY(gw_hull_params_check_reason(&hull, &why));
        note(c, "p.hull: inertia > 0, a_inf >= 0, restoring finite, linear_damping >= 0, radiation A/B/C finite");
        fail_why(c, "gw_hull_params_check (p.hull)", st, &why, "hull.", "p.hull.");
    }
    if (g && (st = gw_gyro_params_check(&gyro)) != GW_OK) {
        gw_reason why = {"", ""};
        SIM_WHY(gw_gyro_params_check_reason(&gyro, &why));
        note(c, "p.gyro: spin_inertia > 0, transverse_inertia >= 0, gimbal_inertia >= 0, model 0/1/2, spin_mode 0/1, "
                "precession_limit > 0");
        fail_why(c, "gw_gyro_params_check (p.gyro)", st, &why, "gyro.", "p.gyro.");
    }
    st = gw_sim_create(&sp, &hull, g ? &gyro : NULL, g && t ? &pto : NULL, &wave, &c->sim);
    if (st != GW_OK) {
        gw_reason why = {"", ""};
        SIM_WHY(gw_sim_check_reason(&sp, &hull, g ? &gyro : NULL, g && t ? &pto : NULL, &wave, &why));
        fail_why(c, "gw_sim_create", st, &why, "pto.", "p.pto.");
    }
    st = gw_sim_set_moment(c->sim, field(c, p, "moment", 0));
    if (st != GW_OK) fail(c, "gw_sim_set_moment", st);
    if (g) {
        const mxArray *e = sub(p, "endstop");
        st = gw_sim_set_pto_torque(c->sim, field(c, p, "pto_torque", 0));
        if (st != GW_OK) fail(c, "gw_sim_set_pto_torque", st);
        if (t && (st = gw_sim_set_pto_law(c->sim, &law)) != GW_OK) {
            gw_reason why = {"", ""};
            (void)gw_pto_law_check_reason(&law, &why);
            fail_why(c, "gw_sim_set_pto_law (p.pto)", st, &why, "law.", "p.pto.");
        }
        if (losses_of(c, sub(p, "losses"), &loss) && (st = gw_sim_set_losses(c->sim, &loss)) != GW_OK) {
            gw_reason why = {"", ""};
            SIM_WHY(gw_sim_loss_params_check_reason(&loss, &why));
            note(c, "p.losses: efficiencies in (0, 1], frictions >= 0, coulomb_smoothing > 0");
            fail_why(c, "gw_sim_set_losses (p.losses)", st, &why, NULL, NULL);
        }
        if (e) {
            gw_real k0 = 0, b0 = 0;
            (void)gw_sim_get_endstop(c->sim, &k0, &b0, NULL, NULL);
            st = gw_sim_set_endstop(c->sim, field(c, e, "stiffness", k0), field(c, e, "damping", b0));
            if (st != GW_OK) {
                note(c, "p.endstop: stiffness > 0, damping >= 0");
                fail(c, "gw_sim_set_endstop (p.endstop)", st);
            }
        }
    } else if (sub(p, "losses") || sub(p, "endstop") || t) {
        usage(c, "p.pto, p.losses and p.endstop need p.gyro");
    }
    {
        double bq = field(c, p, "quadratic_damping", 0);
        if ((st = gw_sim_set_quadratic_damping(c->sim, bq)) != GW_OK) {
            note(c, "p.quadratic_damping = %g: the hull's drag b_q [N m s^2/rad^2] must be finite and >= 0", bq);
            fail(c, "gw_sim_set_quadratic_damping (p.quadratic_damping)", st);
        }
    }
    nrow = nsteps / every;
    data = (double *)mxCalloc((nrow + 1) * (size_t)nch, sizeof(double));
    drag = (double *)mxCalloc(nrow + 1, sizeof(double));
    st = gw_sim_sample(c->sim, GW_SIM_MASK_ALL, data);
    if (st != GW_OK) fail(c, "gw_sim_sample", st);
    /* one gw_sim_run row at a time, to read drag_loss (no channel) after each */
    for (rows = 0; rows < nrow; ++rows) {
        size_t got = 0;
        gw_sim_energy e;
        st = gw_sim_run(c->sim, every, every, GW_SIM_MASK_ALL, data + (rows + 1) * (size_t)nch, 1, &got);
        if (st != GW_OK) fail(c, "gw_sim_run", st);
        memset(&e, 0, sizeof e);
        e.struct_size = sizeof e;
        if ((st = gw_sim_get_energy(c->sim, &e)) != GW_OK) fail(c, "gw_sim_get_energy", st);
        drag[rows + 1] = e.drag_loss;
    }
    names = (const char **)mxCalloc((size_t)nch + 1, sizeof *names);
    for (k = 0; k < (size_t)nch; ++k) names[k] = gw_sim_channel_name((int)k, NULL);
    names[nch] = "drag_loss";
    out = mxCreateStructMatrix(1, 1, nch + 1, names);
    for (k = 0; k < (size_t)nch; ++k) {
        mxArray *col = mxCreateDoubleMatrix(rows + 1, 1, mxREAL);
        double *d = mxGetPr(col);
        for (i = 0; i <= rows; ++i) d[i] = data[i * (size_t)nch + k];
        mxSetField(out, 0, names[k], col);
    }
    mxSetField(out, 0, "drag_loss", column(drag, rows + 1));
    release(c);
    plhs[0] = out;
}


/* a 6 x 6 MATLAB matrix (column-major) into row-major */
static void mat6(cleanup *c, const mxArray *s, const char *name, gw_real out[36])
{
    const mxArray *a = sub(s, name);
    char what[64];
    size_t i, j;
    if (!a) return; /* zeros */
    snprintf(what, sizeof what, "p.body.%s (6 x 6)", name);
    {
        const double *v = doubles(c, a, 36, what);
        for (i = 0; i < 6; ++i)
            for (j = 0; j < 6; ++j) out[6 * i + j] = v[6 * j + i];
    }
}

static void simulate_body(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[], cleanup *c)
{
    static const char *const names[GW_BODY_CHANNEL_COUNT + 1] = {
        "t", "x", "v", "precession", "precession_rate", "spin_rate", "pto_torque", "pto_power", "motor_torque",
        "moment_on_hull", "excitation_work", "external_work", "pto_energy", "radiated_energy", "damping_loss",
        "restoring_work", "motor_work", "endstop_loss", "friction_loss", "mechanical_energy", "drag_loss"};
    const mxArray *p, *b, *us, *w, *r;
    gw_sim_params sp;
    gw_body_params body;
    gw_radiation_mimo mimo;
    gw_gyro_params gyro[GW_MAX_UNITS];
    gw_pto_params pto[GW_MAX_UNITS];
    gw_pto_law law[GW_MAX_UNITS];
    gw_unit_params units[GW_MAX_UNITS];
    gw_body_wave wave;
    gw_real *ra = NULL, *rb = NULL, *rc = NULL, *wom = NULL, *wamp = NULL, *wph = NULL, f[6] = {0, 0, 0, 0, 0, 0};
    double *data, *drag;
    size_t every, nsteps, nrow, rows = 0, nu = 0, ncol = 0, i, j, k, u;
    mxArray *out;
    gw_status st;
    p = run_args(c, nlhs, nrhs, prhs, "simulate_body", &sp, &nsteps, &every);
    b = sub(p, "body");
    if (!b) usage(c, "p.body is required");
    gw_body_params_init(&body);
    {
        double mask = field(c, b, "dof_mask", 63);
        if (!(mask >= 1 && mask <= 63) || mask != floor(mask)) usage(c, "p.body.dof_mask: a whole number 1..63");
        body.dof_mask = (unsigned)mask;
    }
    mat6(c, b, "mass", body.mass);
    mat6(c, b, "a_inf", body.a_inf);
    mat6(c, b, "restoring", body.restoring);
    mat6(c, b, "damping", body.damping);
    r = sub(b, "radiation");
    if (r) {
        const mxArray *A = sub(r, "A");
        size_t n = A ? mxGetM(A) : 0;
        const double *a, *bb, *cc;
        if (n == 0 || n > GW_BODY_MAX_RAD_ORDER) usage(c, "p.body.radiation.A: n x n with 1 <= n <= GW_BODY_MAX_RAD_ORDER");
        a = doubles(c, A, n * n, "p.body.radiation.A (n x n)");
        bb = doubles(c, sub(r, "B"), 6 * n, "p.body.radiation.B (n x 6)");
        cc = doubles(c, sub(r, "C"), 6 * n, "p.body.radiation.C (6 x n)");
        ra = (gw_real *)mxCalloc(n * n + 12 * n, sizeof *ra);
        rb = ra + n * n;
        rc = rb + 6 * n;
        for (i = 0; i < n; ++i)
            for (j = 0; j < n; ++j) ra[i * n + j] = a[j * n + i];
        for (i = 0; i < n; ++i)
            for (j = 0; j < 6; ++j) rb[i * 6 + j] = bb[j * n + i];
        for (i = 0; i < 6; ++i)
            for (j = 0; j < n; ++j) rc[i * n + j] = cc[j * 6 + i];
        memset(&mimo, 0, sizeof mimo);
        mimo.struct_size = sizeof mimo;
        mimo.order = n;
        mimo.a = ra;
        mimo.b = rb;
        mimo.c = rc;
        body.radiation = &mimo;
    }
    us = sub(p, "units");
    if (us) {
        if (!mxIsStruct(us)) usage(c, "p.units: a struct array (0..4 units)");
        nu = mxGetNumberOfElements(us);
        if (nu > GW_MAX_UNITS) usage(c, "p.units: at most GW_MAX_UNITS (4) units");
    }
    for (u = 0; u < nu; ++u) {
        char where[32];
        const mxArray *m;
        mxArray *one = mxCreateStructMatrix(1, 1, 0, NULL); /* unit u as a 1 x 1 struct view */
        int nf = mxGetNumberOfFields(us), q;
        for (q = 0; q < nf; ++q) {
            const char *fn = mxGetFieldNameByNumber(us, q);
            mxArray *v = mxGetFieldByNumber(us, u, q);
            mxAddField(one, fn);
            if (v) mxSetField(one, 0, fn, mxDuplicateArray(v));
        }
        gyro_of(c, one, &gyro[u]);
        snprintf(where, sizeof where, "p.units(%zu).pto", u + 1);
        pto_law_of(c, sub(one, "pto"), where, &law[u], &pto[u]);
        gw_unit_params_init(&units[u]);
        units[u].gyro = &gyro[u];
        units[u].pto = sub(one, "pto") ? &pto[u] : NULL;
        m = sub(one, "mount");
        if (m) {
            const double *v = doubles(c, m, 9, "p.units(k).mount (3 x 3)");
            for (i = 0; i < 3; ++i)
                for (j = 0; j < 3; ++j) units[u].mount[3 * i + j] = v[3 * j + i];
        }
        mxDestroyArray(one);
        st = gw_unit_params_check(&units[u]);
        if (st != GW_OK) {
            gw_reason why = {"", ""};
            BODY_WHY(gw_unit_params_check_reason(&units[u], &why));
            note(c, "p.units(%zu): gyro fields or mount (a rotation) out of range", u + 1);
            fail_why(c, "gw_unit_params_check", st, &why, NULL, NULL);
        }
    }
    memset(&wave, 0, sizeof wave);
    wave.struct_size = sizeof wave;
    w = sub(p, "wave");
    if (w) {
        const mxArray *om = sub(w, "omega");
        size_t n = om ? mxGetNumberOfElements(om) : 0;
        const double *o, *am, *ph;
        if (n == 0) usage(c, "p.wave.omega: n frequencies (rad/s)");
        o = doubles(c, om, n, "p.wave.omega");
        am = doubles(c, sub(w, "amplitude"), 6 * n, "p.wave.amplitude (n x 6)");
        ph = doubles(c, sub(w, "phase"), 6 * n, "p.wave.phase (n x 6)");
        wom = (gw_real *)mxCalloc(13 * n, sizeof *wom);
        wamp = wom + n;
        wph = wamp + 6 * n;
        for (i = 0; i < n; ++i) {
            wom[i] = o[i];
            for (j = 0; j < 6; ++j) {
                wamp[6 * i + j] = am[j * n + i];
                wph[6 * i + j] = ph[j * n + i];
            }
        }
        wave.n = n;
        wave.omega = wom;
        wave.amplitude = wamp;
        wave.phase = wph;
    }
    st = gw_body_sim_create(&sp, &body, nu ? units : NULL, nu, &wave, &c->body);
    if (st != GW_OK) {
        gw_reason why = {"", ""};
        BODY_WHY(gw_body_sim_check_reason(&sp, &body, nu ? units : NULL, nu, &wave, &why));
        note(c, "p.body: mass + a_inf positive definite and symmetric on the active DOFs, finite matrices");
        fail_why(c, "gw_body_sim_create", st, &why, "body.", "p.body.");
    }
    for (u = 0; u < nu; ++u) {
        const mxArray *ls = mxGetField(us, u, "losses"), *es = mxGetField(us, u, "endstop"),
                      *tq = mxGetField(us, u, "pto_torque");
        if (ls && mxIsEmpty(ls)) ls = NULL;
        if (es && mxIsEmpty(es)) es = NULL;
        if (tq && mxIsEmpty(tq)) tq = NULL;
        if (units[u].pto && (st = gw_body_sim_set_pto_law(c->body, u, &law[u])) != GW_OK)
            fail(c, "gw_body_sim_set_pto_law (p.units(k).pto)", st);
#ifdef GWB_BODY_PARITY
        /* v0.3 body parity (API.md): per-unit losses, end stop, commanded torque */
        {
            gw_sim_loss_params loss;
            if (losses_of(c, ls, &loss) && (st = gw_body_sim_set_losses(c->body, u, &loss)) != GW_OK) {
                note(c, "p.units(%zu).losses: efficiencies in (0, 1], frictions >= 0, coulomb_smoothing > 0", u + 1);
                fail(c, "gw_body_sim_set_losses", st);
            }
            if (es) {
                gw_real k0 = 0, b0 = 0;
                (void)gw_body_sim_get_endstop(c->body, u, &k0, &b0, NULL, NULL);
                st = gw_body_sim_set_endstop(c->body, u, field(c, es, "stiffness", k0), field(c, es, "damping", b0));
                if (st != GW_OK) {
                    note(c, "p.units(%zu).endstop: stiffness > 0, damping >= 0", u + 1);
                    fail(c, "gw_body_sim_set_endstop", st);
                }
            }
            if (tq) {
                double v = *doubles(c, tq, 1, "p.units(k).pto_torque (a scalar)");
                if ((st = gw_body_sim_set_pto_torque(c->body, u, v)) != GW_OK) fail(c, "gw_body_sim_set_pto_torque", st);
            }
        }
#else
        if (ls || es || tq)
            usage(c, "p.units(k).losses, .endstop and .pto_torque need a gyrowec with the v0.3 body parity "
                     "(gw_body_sim_set_losses); this one has none");
#endif
    }
    if (sub(p, "force")) {
        const double *v = doubles(c, sub(p, "force"), 6, "p.force (6 values)");
        for (i = 0; i < 6; ++i) f[i] = v[i];
    }
    if ((st = gw_body_sim_set_force(c->body, f)) != GW_OK) fail(c, "gw_body_sim_set_force (p.force)", st);
    if (sub(p, "quadratic_damping")) {
        const double *v = doubles(c, sub(p, "quadratic_damping"), 6, "p.quadratic_damping (6 values, surge..yaw)");
#ifdef GWB_BODY_PARITY
        gw_real bq[6];
        for (i = 0; i < 6; ++i) bq[i] = v[i];
        if ((st = gw_body_sim_set_quadratic_damping(c->body, bq)) != GW_OK) {
            note(c, "p.quadratic_damping: drag coefficients b_q [N s^2/m^2, N m s^2/rad^2] finite and >= 0 on the "
                    "active DOFs");
            fail(c, "gw_body_sim_set_quadratic_damping (p.quadratic_damping)", st);
        }
#else
        (void)v;
        usage(c, "p.quadratic_damping needs a gyrowec with the v0.3 body parity (gw_body_sim_set_quadratic_damping)");
#endif
    }
    if ((st = gw_body_sim_row_width(c->body, GW_BODY_MASK_ALL, &ncol)) != GW_OK) fail(c, "gw_body_sim_row_width", st);
    nrow = nsteps / every;
    data = (double *)mxCalloc((nrow + 1) * ncol, sizeof(double));
    drag = (double *)mxCalloc(nrow + 1, sizeof(double));
    if ((st = gw_body_sim_sample(c->body, GW_BODY_MASK_ALL, data)) != GW_OK) fail(c, "gw_body_sim_sample", st);
    /* one gw_body_sim_run row at a time, to read drag_loss (no channel) after each */
    for (rows = 0; rows < nrow; ++rows) {
        size_t got = 0;
        gw_body_energy e;
        st = gw_body_sim_run(c->body, every, every, GW_BODY_MASK_ALL, data + (rows + 1) * ncol, 1, &got);
        if (st != GW_OK) fail(c, "gw_body_sim_run", st);
        memset(&e, 0, sizeof e);
        e.struct_size = sizeof e;
        if ((st = gw_body_sim_get_energy(c->body, &e)) != GW_OK) fail(c, "gw_body_sim_get_energy", st);
        drag[rows + 1] = e.drag_loss;
    }
    out = mxCreateStructMatrix(1, 1, GW_BODY_CHANNEL_COUNT + 1, (const char **)names);
    mxSetField(out, 0, "drag_loss", column(drag, rows + 1));
    {
        size_t col = 0;
        for (k = 0; k < GW_BODY_CHANNEL_COUNT; ++k) {
            size_t width = k == 0 ? 1 : k <= 2 ? 6 : k <= 8 ? nu : k == 9 ? 3 * nu : 1;
            mxArray *m = mxCreateDoubleMatrix(rows + 1, width, mxREAL);
            double *d = mxGetPr(m);
            for (i = 0; i <= rows; ++i)
                for (j = 0; j < width; ++j) d[j * (rows + 1) + i] = data[i * ncol + col + j];
            mxSetField(out, 0, names[k], m);
            col += width;
        }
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

static void causality(int nrhs, const mxArray *prhs[], mxArray *plhs[], cleanup *c)
{
    static const char *names[] = {"residual_max", "omega_at_max", "residual_rms", "scale",     "a_inf", "tail_c1",
                                  "tail_b",       "omega_min",    "omega_max",    "points",    "residual"};
    const double *w, *a, *b;
    const mxArray *o;
    gw_radfit_causality_report r = {.struct_size = sizeof r};
    mxArray *out, *e;
    size_t n;
    double lo, hi;
    gw_status st;
    if (nrhs < 4 || nrhs > 5)
        usage(c, "rep = gyrowec_mex('radiation_causality', omega, added_mass, damping, opts)");
    n = mxGetNumberOfElements(prhs[1]);
    w = doubles(c, prhs[1], n, "omega");
    a = doubles(c, prhs[2], n, "added_mass");
    b = doubles(c, prhs[3], n, "damping");
    o = nrhs == 5 ? prhs[4] : NULL;
    if (o && !mxIsEmpty(o) && !mxIsStruct(o)) usage(c, "opts: a struct (omega_min, omega_max) or []");
    lo = field(c, o, "omega_min", 0.0);
    hi = field(c, o, "omega_max", 0.0);
    st = gw_hydro_create(n, w, a, b, &c->hydro);
    if (st != GW_OK) fail(c, "gw_hydro_create", st);
    e = mxCreateDoubleMatrix(n, 1, mxREAL);
    st = gw_radfit_causality(c->hydro, lo, hi, &r, n, mxGetPr(e));
    if (st != GW_OK) {
        mxDestroyArray(e);
        fail(c, "gw_radfit_causality", st);
    }
    out = mxCreateStructMatrix(1, 1, 11, names);
    mxSetField(out, 0, "residual_max", mxCreateDoubleScalar(r.residual_max));
    mxSetField(out, 0, "omega_at_max", mxCreateDoubleScalar(r.omega_at_max));
    mxSetField(out, 0, "residual_rms", mxCreateDoubleScalar(r.residual_rms));
    mxSetField(out, 0, "scale", mxCreateDoubleScalar(r.scale));
    mxSetField(out, 0, "a_inf", mxCreateDoubleScalar(r.a_inf));
    mxSetField(out, 0, "tail_c1", mxCreateDoubleScalar(r.tail_c1));
    mxSetField(out, 0, "tail_b", mxCreateDoubleScalar(r.tail_b));
    mxSetField(out, 0, "omega_min", mxCreateDoubleScalar(r.omega_min));
    mxSetField(out, 0, "omega_max", mxCreateDoubleScalar(r.omega_max));
    mxSetField(out, 0, "points", mxCreateDoubleScalar((double)r.points));
    mxSetField(out, 0, "residual", e);
    release(c);
    plhs[0] = out;
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    cleanup c;
    char cmd[64];
    memset(&c, 0, sizeof c);
    if (nrhs < 1 || !mxIsChar(prhs[0]) || mxGetString(prhs[0], cmd, sizeof cmd) != 0)
        usage(&c, "gyrowec_mex(command, ...): command 'version', 'simulate', 'simulate_body', 'fit_radiation', "
              "'radiation_from_tf' or 'radiation_causality'");
    if (strcmp(cmd, "version") == 0) {
        plhs[0] = mxCreateString(gw_version_string());
    } else if (strcmp(cmd, "simulate") == 0) {
        simulate(nlhs, plhs, nrhs, prhs, &c);
    } else if (strcmp(cmd, "simulate_body") == 0) {
        simulate_body(nlhs, plhs, nrhs, prhs, &c);
    } else if (strcmp(cmd, "fit_radiation") == 0) {
        fit_radiation(nrhs, prhs, plhs, &c);
    } else if (strcmp(cmd, "radiation_from_tf") == 0) {
        from_tf(nrhs, prhs, plhs, &c);
    } else if (strcmp(cmd, "radiation_causality") == 0) {
        causality(nrhs, prhs, plhs, &c);
    } else {
        usage(&c, "unknown command (use 'version', 'simulate', 'simulate_body', 'fit_radiation', 'radiation_from_tf' "
              "or 'radiation_causality')");
    }
}
