/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Design for a site: the linear frequency-domain model of one sea state
 * (pitch-only hull or six-DOF body, equivalent linear drag, the
 * describing-function rule), the constraints and the stability margin.
 */
#include <complex.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "design/design_impl.h"
#include "analysis/body_lin.h"
#include "analysis/eqlin.h"
#include "pto/pto_internal.h"
#include "sweep/pool.h"
#include <lapacke.h>

/* ---- electrical power from mean and RMS of P(t) --------------------------------- */
/* Generator: eta P while absorbing (P > 0), P / eta while driving. Sinusoid
   P = a + b cos x: E[P+] = (a x0 + b sin x0)/pi, x0 = acos(-a/b). */
double gwi_design_net_sine(double a, double b, double eta)
{
    double pp;
    if (b <= fabs(a)) return a >= 0.0 ? eta * a : a / eta;
    double x0 = acos(-a / b);
    pp = (a * x0 + b * sin(x0)) / GWI_M_PI;
    return eta * pp + (a - pp) / eta;
}
/* Product of zero-mean jointly Gaussian T, u with sigma_T sigma_u = s and
   E[T u] = m = rho s: E|Tu| = (2 s / pi)(sqrt(1 - rho^2) + rho asin rho). */
double gwi_design_net_gauss(double m, double s, double eta)
{
    if (!(s > fabs(m))) return m >= 0.0 ? eta * m : m / eta;
    double rho = m / s, eabs = 2.0 * s / GWI_M_PI * (sqrt(1.0 - rho * rho) + rho * asin(rho));
    double pp = 0.5 * (m + eabs), pn = 0.5 * (m - eabs);
    return eta * pp + pn / eta;
}

/* ---- linear model of one sea state -------------------------------------------------- */
/* The linear model of one sea state on the six-DOF body: the coupled solve at
   every component; each unit's statistics as the pitch-only model's (below),
   summed (mean, net) or the worst unit (peaks). */
static void eval_linear_body0(const problem *pb, size_t s, double j, double w, double k, double c,
                              const double *b_add, sea_eval *o, double *vmeas)
{
    const sea_data *d = &pb->sea[s];
    const gw_design_params *p = pb->p;
    const size_t nu = p->n_units;
    gw_gyro_params g = *p->gyro;
    gw_pto_params pto;
    gw_unit_params us[GW_MAX_UNITS];
    gwi_body_lin L;
    double m[GW_MAX_UNITS] = {0}, se[GW_MAX_UNITS] = {0}, su[GW_MAX_UNITS] = {0}, sx[GW_MAX_UNITS] = {0};
    double sv[GW_MAX_UNITS] = {0}, sa[GW_MAX_UNITS] = {0}, rb[GW_MAX_UNITS] = {0}, ru[GW_MAX_UNITS] = {0};
    double rv[GW_MAX_UNITS] = {0}, rx[GW_MAX_UNITS] = {0};
    g.spin_inertia = j, g.transverse_inertia = pb->ratio * j, g.spin_speed = w;
    (void)gw_pto_params_init(&pto);
    pto.stiffness = k, pto.damping = c;
    gwi_design_body_units(p, &g, &pto, us);
    memset(o, 0, sizeof *o);
    double sv2[6] = {0, 0, 0, 0, 0, 0};
    if (gwi_body_lin_build(p->body, us, nu, &L, 0) != GW_OK) goto bad;
    if (b_add) /* equivalent linear drag on the active diagonal */
        for (size_t a = 0; a < L.na; ++a) L.D1[a * GWI_NG_MAX + a] += b_add[a];
    for (size_t i = 0; i < d->n; ++i) {
        const double wi = d->w[i];
        double complex q[GWI_NG_MAX];
        if (gwi_body_lin_solve(&L, &d->k36[36 * i], wi, &d->f6[6 * i], q) != GW_OK) goto bad;
        if (vmeas)
            for (size_t a = 0; a < L.na; ++a) {
                const double v2 = wi * wi * creal(q[a] * conj(q[a]));
                if (pb->regular) sv2[a] = v2;          /* amplitude^2 of the one component */
                else sv2[a] += 0.5 * v2;               /* variance */
            }
        for (size_t u = 0; u < nu; ++u) {
            const double complex uu = I * wi * q[L.na + u]; /* precession rate */
            double complex vv = 0.0;                        /* hull rate about the input axis */
            for (size_t a = 0; a < L.na; ++a)
                if (L.act[a] >= 3) vv += (double)us[u].mount[3 * (L.act[a] - 3) + 1] * q[a];
            vv *= I * wi;
            const double u2 = creal(uu * conj(uu)), v2 = creal(vv * conj(vv)), zz = c * c + k * k / (wi * wi);
            m[u] += 0.5 * c * u2;
            su[u] += 0.5 * u2;
            se[u] += 0.5 * u2 / (wi * wi);
            sx[u] += 0.5 * zz * u2;
            sv[u] += 0.5 * v2;
            sa[u] += 0.5 * v2 * wi * wi;
            ru[u] = sqrt(u2), rv[u] = sqrt(v2), rx[u] = sqrt(zz * u2), rb[u] = 0.5 * sqrt(zz) * u2;
        }
    }
    o->status = GW_OK;
    for (size_t u = 0; u < nu; ++u) {
        double net, prec, torque, ppeak, motor;
        if (pb->regular) {
            const double wi = d->w[0];
            net = gwi_design_net_sine(m[u], rb[u], p->generator_efficiency);
            prec = ru[u] / wi, torque = rx[u], ppeak = m[u] + rb[u];
            motor = j * w * rv[u] * ru[u] / p->motor_efficiency;
        } else {
            const double pf = p->peak_factor, s_tu = sqrt(sx[u] * su[u]);
            const double rho = s_tu > 0.0 ? m[u] / s_tu : 1.0;
            net = gwi_design_net_gauss(m[u], s_tu, p->generator_efficiency);
            prec = pf * sqrt(se[u]), torque = pf * sqrt(sx[u]);
            ppeak = pf * pf * s_tu * 0.5 * (1.0 + rho);
            motor = j * w * 0.5 * pf * pf * (sqrt(sa[u] * se[u]) + sqrt(sv[u] * su[u])) / p->motor_efficiency;
        }
        o->mean += m[u], o->net += net;
        o->prec = fmax(o->prec, prec), o->torque = fmax(o->torque, torque);
        o->ppeak = fmax(o->ppeak, ppeak), o->motor = fmax(o->motor, motor);
    }
    if (vmeas)
        for (size_t a = 0; a < L.na; ++a) vmeas[a] = sqrt(sv2[a]);
    return;
bad:
    o->mean = o->net = o->prec = o->torque = o->ppeak = o->motor = NAN;
    o->status = GW_ESING;
}

static void eval_linear_h0(const problem *pb, size_t s, double j, double w, double h, double k, double c,
                           double b_add, sea_eval *o, double *vmeas)
{
    const sea_data *d = &pb->sea[s];
    const gw_design_params *p = pb->p;
    const double ii = pb->ratio * j, ieps = ii + pb->igx, extra = ii + pb->igy;
    double m = 0, se = 0, su = 0, sx = 0, sv = 0, sa = 0;
    double reg_b = 0, reg_u = 0, reg_v = 0, reg_x = 0;
    for (size_t i = 0; i < d->n; ++i) {
        const double wi = d->w[i];
        double complex zh = d->zh0[i] + I * wi * extra;
        double complex zp = c + I * (wi * ieps - k / wi);
        if (b_add != 0.0) zh += b_add; /* equivalent linear drag */
        double complex den = zh * zp + h * h;
        double complex u = -h * d->f[i] / den, v = d->f[i] * zp / den;
        double u2 = creal(u * conj(u)), v2 = creal(v * conj(v));
        double zt2 = c * c + k * k / (wi * wi); /* |k/(jw) + c|^2: torque per precession rate */
        m += 0.5 * c * u2;
        su += 0.5 * u2;
        se += 0.5 * u2 / (wi * wi);
        sx += 0.5 * zt2 * u2;
        sv += 0.5 * v2;
        sa += 0.5 * v2 * wi * wi;
        reg_u = sqrt(u2), reg_v = sqrt(v2), reg_x = sqrt(zt2 * u2), reg_b = 0.5 * sqrt(zt2) * u2;
    }
    o->mean = m;
    o->resid = 0.0;
    o->status = GW_OK;
    if (pb->regular) {
        const double wi = d->w[0];
        o->net = gwi_design_net_sine(m, reg_b, p->generator_efficiency);
        o->prec = reg_u / wi;
        o->torque = reg_x;
        o->ppeak = m + reg_b;
        /* T_m = -J d/dt(delta' sin eps) ~ -J d/dt(delta' eps): amplitude J w^2 delta0 eps0 */
        o->motor = j * w * reg_v * reg_u / p->motor_efficiency;
    } else {
        const double pf = p->peak_factor, s_tu = sqrt(sx * su);
        double rho = s_tu > 0.0 ? m / s_tu : 1.0;
        o->net = gwi_design_net_gauss(m, s_tu, p->generator_efficiency);
        o->prec = pf * sqrt(se);
        o->torque = pf * sqrt(sx);
        o->ppeak = pf * pf * s_tu * 0.5 * (1.0 + rho);
        o->motor = j * w * 0.5 * pf * pf * (sqrt(sa * se) + sqrt(sv * su)) / p->motor_efficiency;
    }
    if (vmeas) *vmeas = pb->regular ? reg_v : sqrt(sv);
}

/* ---- the linear stage with quadratic damping: equivalent linearisation ----------------- */
typedef struct drag_eval {
    const problem *pb;
    size_t s;
    double j, w, h, k, c;
    sea_eval *o;
} drag_eval;

static gw_status drag_v_pitch(void *user, double b, double *v)
{
    drag_eval *e = user;
    eval_linear_h0(e->pb, e->s, e->j, e->w, e->h, e->k, e->c, b, e->o, v);
    if (e->o->status != GW_OK) return (gw_status)e->o->status;
    return isfinite(*v) ? GW_OK : GW_ENONFINITE;
}

static gw_status drag_v_body(void *user, const double *b, double *v)
{
    drag_eval *e = user;
    eval_linear_body0(e->pb, e->s, e->j, e->w, e->k, e->c, b, e->o, v);
    return (gw_status)e->o->status;
}

static void eval_bad(sea_eval *o, gw_status st)
{
    o->mean = o->net = o->prec = o->torque = o->ppeak = o->motor = NAN;
    o->status = st;
}

/* the linear-evaluation operation of the body (no describing function: h unused) */
void gwi_design_body_linear(const problem *pb, size_t s, double j, double w, double h, double k, double c,
                            sea_eval *o)
{
    (void)h;
    const gw_design_params *p = pb->p;
    if (!gwi_design_body_has_drag(p)) {
        eval_linear_body0(pb, s, j, w, k, c, NULL, o, NULL);
        return;
    }
    {
        drag_eval e = {pb, s, j, w, 0.0, k, c, o};
        double kq[6], b[6] = {0, 0, 0, 0, 0, 0}, v[6];
        size_t na = 0;
        gw_status st;
        for (int i = 0; i < 6; ++i)
            if (p->body->dof_mask & (1u << i))
                kq[na++] = (pb->regular ? GWI_EQLIN_REGULAR : GWI_EQLIN_GAUSS) * p->body_quadratic_damping[i];
        st = gwi_eqlin_solve_vec(drag_v_body, &e, na, kq, b, NULL);
        if (st == GW_OK) st = drag_v_body(&e, b, v);
        if (st != GW_OK) eval_bad(o, st);
    }
}

/* the linear-evaluation operation of the pitch-only hull (momentum h, equivalent linear drag) */
void gwi_design_pitch_linear(const problem *pb, size_t s, double j, double w, double h, double k, double c,
                             sea_eval *o)
{
    if (!(pb->p->quadratic_damping > 0.0)) {
        eval_linear_h0(pb, s, j, w, h, k, c, 0.0, o, NULL);
        return;
    }
    {
        drag_eval e = {pb, s, j, w, h, k, c, o};
        double b = 0.0, v;
        const double kq = (pb->regular ? GWI_EQLIN_REGULAR : GWI_EQLIN_GAUSS) * pb->p->quadratic_damping;
        gw_status st = gwi_eqlin_solve(drag_v_pitch, &e, kq, &b, NULL);
        if (st == GW_OK) st = drag_v_pitch(&e, b, &v); /* the evaluation at the fixed point */
        if (st != GW_OK) eval_bad(o, st);
    }
}

/* equivalent precession amplitude of a linear evaluation */
static double eps_amp(const problem *pb, const sea_eval *o)
{
    return pb->regular ? o->prec : sqrt(2.0) * o->prec / pb->p->peak_factor;
}

/* 2 J1(x)/x (x >= 0, < 4 pi) through the analysis module */
static double df(double x)
{
    gw_real r = 1.0;
    if (gw_gyro_df_ratio(x, &r) != GW_OK) r = 0.0;
    return r;
}

/* linear model, or with the describing-function rule: the smallest eps_a > 0
   with eps_a = eps_lin(H 2 J1(eps_a)/eps_a), by a scan and bisection on
   (0, 3.8317) (the first zero of J1); the eps_lin(H) branch when none */
void gwi_design_eval_linear(const problem *pb, size_t s, double j, double w, double k, double c, sea_eval *o)
{
    const double h = j * w, xz = 3.8317059702075123;
    if (!pb->p->describing_function) {
        pb->ops->linear(pb, s, j, w, h, k, c, o);
        return;
    }
    sea_eval t;
    double lo = 0.0, glo, hi = 0.0, ghi = 0.0;
    pb->ops->linear(pb, s, j, w, h, k, c, &t);
    glo = 0.0 - eps_amp(pb, &t); /* g(0) = -eps_lin(H) <= 0 */
    int found = 0;
    for (int i = 1; i <= 24 && !found; ++i) {
        double x = xz * i / 25.0;
        pb->ops->linear(pb, s, j, w, h * df(x), k, c, &t);
        double g = x - eps_amp(pb, &t);
        if (g >= 0.0) hi = x, ghi = g, found = 1;
        else lo = x, glo = g;
    }
    if (!found || glo == 0.0) {
        pb->ops->linear(pb, s, j, w, h, k, c, o);
        return;
    }
    (void)ghi;
    for (int it = 0; it < 40; ++it) {
        double x = 0.5 * (lo + hi);
        pb->ops->linear(pb, s, j, w, h * df(x), k, c, &t);
        if (x - eps_amp(pb, &t) >= 0.0) hi = x;
        else lo = x;
    }
    pb->ops->linear(pb, s, j, w, h * df(hi), k, c, o);
}
/* constraint values g <= 0 (relative), over the n sea-state records o[0..n) */
void gwi_design_constraints(const problem *pb, const sea_eval *o, size_t n, double g[NCON])
{
    const gw_design_params *p = pb->p;
    double mp = 0, mt = 0, mw = 0, mm = 0;
    for (size_t s = 0; s < n; ++s) {
        if (o[s].status != GW_OK) {
            mp = mt = mw = mm = INFINITY;
            break;
        }
        mp = fmax(mp, o[s].prec), mt = fmax(mt, o[s].torque);
        mw = fmax(mw, o[s].ppeak), mm = fmax(mm, o[s].motor);
    }
    g[0] = isinf(p->precession_limit) ? -1.0 : mp / p->precession_limit - 1.0;
    /* the time domain saturates the torque at the rating: not a constraint there */
    g[1] = isinf(p->torque_max) || pb->stage == 2 ? -1.0 : mt / p->torque_max - 1.0;
    /* a saturating PTO holds its power rating: not a constraint then */
    g[2] = isinf(p->power_max) || p->power_saturates ? -1.0 : mw / p->power_max - 1.0;
    g[3] = isinf(p->motor_power_max) ? -1.0 : mm / p->motor_power_max - 1.0;
    for (int i = 0; i < NCON; ++i)
        if (isnan(g[i])) g[i] = INFINITY;
}

/* The body's margin: no eigenvalue right of the marginal band, no more
   eigenvalues in the band than the bare hull has (free surge, sway or yaw
   stay marginal; a gimbal that never re-centres is refused), and every other
   one with Re <= -d_req, d_req = min(min_decay_rate, half the bare hull's
   slowest decay): the units may not make the body drift back slower than
   that (docs/design.md). */
double gwi_design_body_margin(const problem *pb, const gw_gyro_params *g, const gw_pto_params *pt, double *max_re)
{
    gw_unit_params us[GW_MAX_UNITS];
    double re[2 * GWI_NG_MAX + GW_BODY_MAX_RAD_ORDER], im[2 * GWI_NG_MAX + GW_BODY_MAX_RAD_ORDER];
    double scale = 0.0, top = -INFINITY, slow = -INFINITY, tol;
    size_t n = 0, nm = 0;
    gwi_design_body_units(pb->p, g, pt, us);
    if (gw_body_linear_eigenvalues(pb->p->body, us, pb->p->n_units, re, im, sizeof re / sizeof re[0], &n) !=
        GW_OK) {
        *max_re = NAN;
        return 1.0;
    }
    for (size_t i = 0; i < n; ++i) scale = fmax(scale, hypot(re[i], im[i]));
    tol = 1e-9 * (scale > 0.0 ? scale : 1.0);
    for (size_t i = 0; i < n; ++i) {
        top = fmax(top, re[i]);
        if (fabs(re[i]) <= tol) ++nm;
        else slow = fmax(slow, re[i]);
    }
    *max_re = top;
    if (top > tol) return 1.0 + top;
    if (nm > pb->body_nmarg) return 1.0;
    if (!(slow > -INFINITY)) return -1.0;
    return (slow + pb->body_dreq) / fmax(pb->body_dreq, 1.0);
}

/* the margin operation of the pitch-only hull: gw_linear_stability's verdict and rate */
double gwi_design_pitch_margin(const problem *pb, const gw_gyro_params *g, const gw_pto_params *pt, double *max_re)
{
    gw_linear_stability_result r;
    r.struct_size = sizeof r;
    const gw_status st = gw_linear_stability(pb->p->hull, g, pt, &r);
    if (st != GW_OK) {
        *max_re = NAN;
        return 1.0;
    }
    *max_re = r.max_real;
    if (r.verdict != GW_STABILITY_STABLE) return 1.0 + fmax(r.max_real, 0.0);
    /* <= 0 when Re(lambda) <= -min_decay_rate everywhere */
    return (r.max_real + pb->p->min_decay_rate) / fmax(pb->p->min_decay_rate, 1.0);
}

double gwi_design_stability_margin(const problem *pb, double j, double w, double k, double c, double *max_re)
{
    gw_gyro_params g = *pb->p->gyro;
    gw_pto_params pt;
    g.spin_inertia = j, g.transverse_inertia = pb->ratio * j, g.spin_speed = w;
    gw_pto_params_init(&pt);
    pt.stiffness = k, pt.damping = c;
    return pb->ops->margin(pb, &g, &pt, max_re);
}
