/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Linear frequency-domain analysis of the gyroscopic WEC (docs/physics.md
 * section 7, docs/analysis.md): the hull impedance from the radiation state space, the
 * gyrator response to a regular moment, the tuned and conjugate PTO optima,
 * the absorption bound, the momentum needed for a precession limit, the
 * describing-function rule H_eff = H 2 J1(eps0)/eps0 for large precession,
 * and the mean power of a sum of cosines. Complex arithmetic in C99
 * <complex.h>; nothing allocates except the sort of an unsorted wave.
 */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "common/gw_internal.h"
#include "common/error_private.h"
#include "cummins/cummins_internal.h"
#include "gyro/gyro_internal.h"
#include "analysis/eqlin.h"
#include <gyrowec/analysis.h>

/* first maximum of J1: J1'(x) = 0 at x = 1.84118...; 2 J1 there */
#define GWI_DF_XMAX 1.8411837813406593
#define GWI_DF_2J1MAX 1.1637304484960267
/* first zero of J1 */
#define GWI_DF_XZERO 3.8317059702075123

/* The caller's sets copied (any accepted struct_size) and validated; the
 * pointers of a public call are redirected to these copies. */
typedef struct an_in {
    gw_hull_params hull;
    gw_gyro_params gyro;
    gw_pto_params pto;
} an_in;

static gw_status copy_in(an_in *in, const gw_hull_params **hull, const gw_gyro_params **gyro,
                         const gw_pto_params **pto)
{
    if (hull && *hull) {
        GWI_TRY(gwi_hull_params_in(&in->hull, *hull));
        *hull = &in->hull;
    }
    if (gyro && *gyro) {
        GWI_TRY(gwi_gyro_params_in(&in->gyro, *gyro));
        *gyro = &in->gyro;
    }
    if (pto && *pto) {
        GWI_TRY(gwi_pto_params_in(&in->pto, *pto));
        *pto = &in->pto;
    }
    return GW_OK;
}

/* ---- hull impedance ------------------------------------------------------------ */
static gw_status hull_z(const gw_hull_params *hull, const gw_gyro_params *gyro, double w,
                        double complex *zh)
{
    gwi_rad_blocks bl;
    gw_real re = 0.0, im = 0.0;
    double m;
    if (!hull) return GW_EINVAL;
    if (!isfinite(w)) return GW_ENONFINITE;
    if (!(w > 0.0)) return GW_EINVAL;
    gwi_radiation_blocks(&hull->radiation, &bl);
    m = hull->inertia + hull->a_inf;
    if (gyro) m += gyro->transverse_inertia + gyro->gimbal_inertia[1];
    /* Z_h = jw (I_h + A_inf + I + I_gy) + K(jw) + b_v + G/(jw) */
    GWI_TRY(gwi_hull_impedance(&hull->radiation, &bl, m, hull->linear_damping, hull->restoring, w, &re, &im));
    *zh = re + I * im;
    return GW_OK;
}

gw_status gw_linear_hull_impedance(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                   double omega, double *re, double *im)
{
    an_in in_;
    GWI_TRY(copy_in(&in_, &hull, &gyro, NULL));
    double complex z;
    if (!re || !im) return GW_EINVAL;
    GWI_TRY(hull_z(hull, gyro, omega, &z));
    *re = creal(z);
    *im = cimag(z);
    return GW_OK;
}

/* ---- the gyrator response -------------------------------------------------------- */
static double momentum(const gw_gyro_params *g) { return g->spin_inertia * g->spin_speed; }
static double i_eps(const gw_gyro_params *g) { return g->transverse_inertia + g->gimbal_inertia[0]; }

/* v = F Zp / (Zh Zp + H^2), u = -H F / (Zh Zp + H^2) */
static gw_status core(double complex zh, double h, double ieps, double k, double c, double w,
                      double f, gw_linear_result *r)
{
    double complex zp = c + I * (w * ieps - k / w);
    double complex d = zh * zp + h * h;
    double complex v, u;
    double ad = cabs(d);
    if (!(ad > 0.0) || !isfinite(ad)) return GW_ESING;
    v = f * zp / d;
    u = -h * f / d;
    r->pitch_amp = cabs(v) / w;
    r->precession_amp = cabs(u) / w;
    r->mean_power = 0.5 * c * creal(u * conj(u));
    r->peak_power = c * creal(u * conj(u));
    /* d is finite and nonzero: a non-finite result is an overflow (e.g. F = 1e300) */
    if (!isfinite(r->pitch_amp) || !isfinite(r->precession_amp) || !isfinite(r->mean_power) ||
        !isfinite(r->peak_power))
        return GW_ENONFINITE;
    return GW_OK;
}

static gw_status check_common(const gw_gyro_params *gyro, const gw_pto_params *pto, double f)
{
    (void)pto; /* checked by copy_in */
    if (!gyro) return GW_EINVAL;
    if (!isfinite(f)) return GW_ENONFINITE;
    if (f < 0.0) return GW_EINVAL;
    return GW_OK;
}

gw_status gw_linear_response(const gw_hull_params *hull, const gw_gyro_params *gyro,
                             const gw_pto_params *pto, double omega, double moment_amp,
                             gw_linear_result *out)
{
    an_in in_;
    GWI_TRY(copy_in(&in_, &hull, &gyro, &pto));
    double complex zh;
    gw_linear_result r;
    if (!out || !pto || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
    GWI_TRY(check_common(gyro, pto, moment_amp));
    GWI_TRY(hull_z(hull, gyro, omega, &zh));
    GWI_TRY(core(zh, momentum(gyro), i_eps(gyro), pto->stiffness, pto->damping, omega, moment_amp, &r));
    return gwi_struct_out(out, &r, sizeof r);
}

/* ---- optima ------------------------------------------------------------------------ */
/* Results are checked, not only inputs: F = 1e300 overflows F^2, a
   denormal precession limit overflows min_momentum. nan_ok: the _df rule
   sets unreachable optima to NAN on purpose (documented); infinities are
   never accepted. */
static gw_status optimum_finite(const gw_linear_optimum *o, int nan_ok)
{
    const double v[7] = {o->k_resonant,  o->c_tuned,     o->power_tuned, o->c_conjugate,
                         o->k_conjugate, o->power_bound, o->min_momentum};
    int i;
    for (i = 0; i < 7; ++i) {
        if (isinf(v[i])) return GW_ENONFINITE;
        if (isnan(v[i]) && !(nan_ok && i >= 1 && i <= 4)) return GW_ENONFINITE;
    }
    return GW_OK;
}

static gw_status optimum_setup(const gw_hull_params *hull, const gw_gyro_params *gyro,
                               double omega, double f, double lim, double complex *zh)
{
    GWI_TRY(check_common(gyro, NULL, f));
    if (isnan(lim)) return GW_ENONFINITE;
    if (!(lim > 0.0)) return GW_EINVAL;
    if (!(momentum(gyro) != 0.0)) return GW_EINVAL;
    GWI_TRY(hull_z(hull, gyro, omega, zh));
    if (!(creal(*zh) > 0.0)) return GW_ESING;
    return GW_OK;
}

gw_status gw_linear_optimize(const gw_hull_params *hull, const gw_gyro_params *gyro, double omega,
                             double moment_amp, double precession_limit, gw_linear_optimum *out)
{
    an_in in_;
    GWI_TRY(copy_in(&in_, &hull, &gyro, NULL));
    double complex zh;
    double r, x, az, h, f = moment_amp, w = omega;
    gw_linear_optimum o = {.struct_size = sizeof o};
    if (!out || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
    GWI_TRY(optimum_setup(hull, gyro, omega, moment_amp, precession_limit, &zh));
    r = creal(zh), x = cimag(zh), az = cabs(zh), h = momentum(gyro);
    o.k_resonant = i_eps(gyro) * w * w;
    o.c_tuned = h * h / az;
    o.power_tuned = f * f / (4.0 * (az + r));
    o.c_conjugate = h * h * r / (az * az);
    o.k_conjugate = o.k_resonant - w * h * h * x / (az * az);
    o.power_bound = f * f / (8.0 * r);
    o.min_momentum = isinf(precession_limit) ? 0.0 : f * az / (2.0 * r * w * precession_limit);
    GWI_TRY(optimum_finite(&o, 0));
    return gwi_struct_out(out, &o, sizeof o);
}

/* ---- describing function --------------------------------------------------------- */


/* Solve 2 J1(x) = q on the rising branch [0, GWI_DF_XMAX]; -1 if q > max. */
static double df_invert(double q)
{
    double lo = 0.0, hi = GWI_DF_XMAX;
    int i;
    if (q <= 0.0) return 0.0;
    if (q > GWI_DF_2J1MAX) return -1.0;
    for (i = 0; i < 200 && hi - lo > 1e-15; ++i) {
        double mid = 0.5 * (lo + hi);
        if (mid * gwi_df_ratio(mid) < q)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

gw_status gw_linear_response_df(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                const gw_pto_params *pto, double omega, double moment_amp,
                                gw_linear_result *out)
{
    an_in in_;
    GWI_TRY(copy_in(&in_, &hull, &gyro, &pto));
    double complex zh;
    double h, ie, lo, hi;
    gw_linear_result r;
    const int scan = 400;
    int i;
    if (!out || !pto || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
    GWI_TRY(check_common(gyro, pto, moment_amp));
    GWI_TRY(hull_z(hull, gyro, omega, &zh));
    h = momentum(gyro), ie = i_eps(gyro);
    /* g(e) = eps_lin(H ratio(e)) - e: g(0) >= 0, g(XZERO) = -XZERO < 0 */
    GWI_TRY(core(zh, h, ie, pto->stiffness, pto->damping, omega, moment_amp, &r));
    if (r.precession_amp == 0.0) {
        return gwi_struct_out(out, &r, sizeof r);
    }
    lo = 0.0, hi = GWI_DF_XZERO;
    for (i = 1; i <= scan; ++i) {
        double e = GWI_DF_XZERO * i / scan;
        gw_linear_result t;
        GWI_TRY(core(zh, h * gwi_df_ratio(e), ie, pto->stiffness, pto->damping, omega, moment_amp, &t));
        if (t.precession_amp - e <= 0.0) {
            hi = e;
            break;
        }
        lo = e;
    }
    for (i = 0; i < 200 && hi - lo > 1e-14 * hi; ++i) {
        double mid = 0.5 * (lo + hi);
        gw_linear_result t;
        GWI_TRY(core(zh, h * gwi_df_ratio(mid), ie, pto->stiffness, pto->damping, omega, moment_amp, &t));
        if (t.precession_amp - mid > 0.0)
            lo = mid;
        else
            hi = mid;
    }
    GWI_TRY(core(zh, h * gwi_df_ratio(0.5 * (lo + hi)), ie, pto->stiffness, pto->damping, omega,
              moment_amp, &r));
    return gwi_struct_out(out, &r, sizeof r);
}

gw_status gw_linear_optimize_df(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                double omega, double moment_amp, double precession_limit,
                                gw_linear_optimum *out)
{
    an_in in_;
    GWI_TRY(copy_in(&in_, &hull, &gyro, NULL));
    double complex zh;
    double r, x, az, h, f = moment_amp, w = omega, qc, qt, ec, et, lim;
    gw_linear_optimum o = {.struct_size = sizeof o};
    if (!out || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
    GWI_TRY(optimum_setup(hull, gyro, omega, moment_amp, precession_limit, &zh));
    r = creal(zh), x = cimag(zh), az = cabs(zh), h = fabs(momentum(gyro));
    o.k_resonant = i_eps(gyro) * w * w;
    o.power_bound = f * f / (8.0 * r);
    /* linear precession amplitudes of the two optima: the right-hand sides of 2 J1(e) = q */
    qc = f * az / (2.0 * r * w * h);
    qt = f * az / (w * h * sqrt(2.0 * az * (az + r)));
    ec = df_invert(qc);
    et = df_invert(qt);
    if (ec < 0.0) {
        o.c_conjugate = o.k_conjugate = NAN;
    } else {
        double he = h * (ec > 0.0 ? qc / ec : 1.0);
        o.c_conjugate = he * he * r / (az * az);
        o.k_conjugate = o.k_resonant - w * he * he * x / (az * az);
    }
    if (et < 0.0) {
        o.c_tuned = o.power_tuned = NAN;
    } else {
        double he = h * (et > 0.0 ? qt / et : 1.0);
        o.c_tuned = he * he / az;
        o.power_tuned = f * f / (4.0 * (az + r));
    }
    lim = precession_limit < GWI_DF_XMAX ? precession_limit : GWI_DF_XMAX;
    o.min_momentum = f * az / (2.0 * r * w * lim * gwi_df_ratio(lim));
    GWI_TRY(optimum_finite(&o, 1));
    return gwi_struct_out(out, &o, sizeof o);
}

/* ---- irregular sea ------------------------------------------------------------------ */
typedef struct phasor {
    double w;
    double complex a;
    size_t idx;
} phasor;

static int phasor_cmp(const void *pa, const void *pb)
{
    const phasor *a = pa, *b = pb;
    if (a->w < b->w) return -1;
    if (a->w > b->w) return 1;
    return (a->idx > b->idx) - (a->idx < b->idx);
}

static gw_status add_component(const gw_hull_params *hull, const gw_gyro_params *gyro,
                               const gw_pto_params *pto, double w, double f, double *p,
                               double *d2, double *e2, double *v2)
{
    gw_linear_result r = {.struct_size = sizeof r};
    if (w == 0.0 || f == 0.0) return GW_OK;
    GWI_TRY(gw_linear_response(hull, gyro, pto, w, f, &r));
    *p += r.mean_power;
    *d2 += 0.5 * r.pitch_amp * r.pitch_amp;
    *e2 += 0.5 * r.precession_amp * r.precession_amp;
    *v2 += 0.5 * w * w * r.pitch_amp * r.pitch_amp;
    return GW_OK;
}

/* the statistics of a wave and the pitch-rate variance sv2 [rad^2/s^2] */
static gw_status sea_core(const gw_hull_params *hull, const gw_gyro_params *gyro, const gw_pto_params *pto,
                          const gw_wave *wave, gw_linear_sea_result *out, double *sv2)
{
    gw_status st = GW_OK;
    double p = 0.0, d2 = 0.0, e2 = 0.0, v2 = 0.0;
    size_t i, n, sorted = 1;
    if (!out || !pto || !wave || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
    GWI_TRY(check_common(gyro, pto, 0.0));
    if (!hull) return GW_EINVAL;
    GWI_TRY(gw_wave_check(wave));
    n = wave->n;
    for (i = 1; i < n; ++i)
        if (!(wave->components[i].omega > wave->components[i - 1].omega)) sorted = 0;
    if (sorted) {
        for (i = 0; i < n; ++i) {
            const gw_wave_component *c = &wave->components[i];
            GWI_TRY(add_component(hull, gyro, pto, c->omega, fabs(c->amplitude), &p, &d2, &e2, &v2));
        }
    } else {
        phasor *ph = malloc(n * sizeof *ph);
        if (!ph) return GW_ENOMEM;
        for (i = 0; i < n; ++i) {
            const gw_wave_component *c = &wave->components[i];
            ph[i].w = c->omega;
            ph[i].a = c->amplitude * cexp(I * c->phase);
            ph[i].idx = i;
        }
        qsort(ph, n, sizeof *ph, phasor_cmp);
        for (i = 0; i < n && st == GW_OK;) {
            size_t j = i + 1;
            double complex a = ph[i].a;
            while (j < n && ph[j].w == ph[i].w) a += ph[j++].a;
            st = add_component(hull, gyro, pto, ph[i].w, cabs(a), &p, &d2, &e2, &v2);
            i = j;
        }
        free(ph);
        GWI_TRY(st);
    }
    if (!isfinite(p) || !isfinite(d2) || !isfinite(e2) || !isfinite(v2)) return GW_ENONFINITE; /* sums overflowed */
    {
        gw_linear_sea_result r = {.struct_size = sizeof r};
        r.mean_power = p;
        r.pitch_rms = sqrt(d2);
        r.precession_rms = sqrt(e2);
        if (sv2) *sv2 = v2;
        return gwi_struct_out(out, &r, sizeof r);
    }
}

gw_status gw_linear_sea_response(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                 const gw_pto_params *pto, const gw_wave *wave,
                                 gw_linear_sea_result *out)
{
    an_in in_;
    GWI_TRY(copy_in(&in_, &hull, &gyro, &pto));
    return sea_core(hull, gyro, pto, wave, out, NULL);
}

/* ---- quadratic damping by equivalent linearisation (v0.3) ---------------------------- */
typedef struct drag_ctx {
    const gw_gyro_params *gyro;
    const gw_pto_params *pto;
    const gw_wave *wave;
    double omega, f, b_lin;
    gw_hull_params h;        /* the hull with b_v = b_lin + b */
    gw_linear_result r;
    gw_linear_sea_result sr;
} drag_ctx;

/* regular wave: V = omega |X| */
static gw_status drag_v_regular(void *user, double b, double *v)
{
    drag_ctx *c = user;
    c->h.linear_damping = (gw_real)(c->b_lin + b);
    c->r.struct_size = sizeof c->r;
    GWI_TRY(gw_linear_response(&c->h, c->gyro, c->pto, c->omega, c->f, &c->r));
    *v = c->omega * c->r.pitch_amp;
    return GW_OK;
}

/* irregular sea: V = sigma_v */
static gw_status drag_v_sea(void *user, double b, double *v)
{
    drag_ctx *c = user;
    double sv2 = 0.0;
    c->h.linear_damping = (gw_real)(c->b_lin + b);
    c->sr.struct_size = sizeof c->sr;
    GWI_TRY(sea_core(&c->h, c->gyro, c->pto, c->wave, &c->sr, &sv2));
    *v = sqrt(sv2);
    return GW_OK;
}

static gw_status drag_check(double bq)
{
    if (!isfinite(bq)) return GW_ENONFINITE;
    if (bq < 0.0) return GW_EINVAL;
    return GW_OK;
}

gw_status gw_linear_response_drag(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                  const gw_pto_params *pto, double omega, double moment_amp,
                                  double quadratic_damping, gw_linear_result *out, double *b_eq)
{
    an_in in_;
    gw_status st = copy_in(&in_, &hull, &gyro, &pto);
    drag_ctx c;
    double b = 0.0, v;
    GWI_TRY(st);
    if (!hull || !out || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
    GWI_TRY(drag_check(quadratic_damping));
    if (quadratic_damping == 0.0) { /* exactly the linear response */
        st = gw_linear_response(hull, gyro, pto, omega, moment_amp, out);
        if (st == GW_OK && b_eq) *b_eq = (double)hull->linear_damping;
        return st;
    }
    memset(&c, 0, sizeof c);
    c.h = *hull, c.gyro = gyro, c.pto = pto, c.omega = omega, c.f = moment_amp;
    c.b_lin = (double)hull->linear_damping;
    st = gwi_eqlin_solve(drag_v_regular, &c, GWI_EQLIN_REGULAR * quadratic_damping, &b, NULL);
    if (st == GW_OK) st = drag_v_regular(&c, b, &v); /* the response at the fixed point */
    GWI_TRY(st);
    st = gwi_struct_out(out, &c.r, sizeof c.r);
    if (st == GW_OK && b_eq) *b_eq = c.b_lin + b;
    return st;
}

gw_status gw_linear_sea_response_drag(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                      const gw_pto_params *pto, const gw_wave *wave,
                                      double quadratic_damping, gw_linear_sea_result *out, double *b_eq)
{
    an_in in_;
    gw_status st = copy_in(&in_, &hull, &gyro, &pto);
    drag_ctx c;
    double b = 0.0, v;
    GWI_TRY(st);
    if (!hull || !out || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
    GWI_TRY(drag_check(quadratic_damping));
    if (quadratic_damping == 0.0) {
        st = sea_core(hull, gyro, pto, wave, out, NULL);
        if (st == GW_OK && b_eq) *b_eq = (double)hull->linear_damping;
        return st;
    }
    memset(&c, 0, sizeof c);
    c.h = *hull, c.gyro = gyro, c.pto = pto, c.wave = wave;
    c.b_lin = (double)hull->linear_damping;
    st = gwi_eqlin_solve(drag_v_sea, &c, GWI_EQLIN_GAUSS * quadratic_damping, &b, NULL);
    if (st == GW_OK) st = drag_v_sea(&c, b, &v);
    GWI_TRY(st);
    st = gwi_struct_out(out, &c.sr, sizeof c.sr);
    if (st == GW_OK && b_eq) *b_eq = c.b_lin + b;
    return st;
}
gw_status gw_linear_sea_power(const gw_hull_params *hull, const gw_gyro_params *gyro,
                              const gw_pto_params *pto, const gw_wave *wave, double *mean_power)
{
    gw_linear_sea_result r = {.struct_size = sizeof r};
    if (!mean_power) return GW_EINVAL;
    GWI_TRY(gw_linear_sea_response(hull, gyro, pto, wave, &r));
    *mean_power = r.mean_power;
    return GW_OK;
}
