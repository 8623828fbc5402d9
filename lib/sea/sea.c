/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Sea states: Pierson-Moskowitz and JONSWAP spectra normalised to
 * m0 = Hs^2/16, their moments (by Gauss-Legendre quadrature in x = w_p / w,
 * where every integrand is smooth and decays like exp(-1.25 x^4)), and the
 * irregular excitation moment of a sea state: jittered frequency bins, a
 * seeded splitmix64 generator for frequencies and phases, and the excitation
 * RAO interpolated in magnitude and unwrapped phase. No heap, no globals.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "common/gw_internal.h"
#include "common/error_private.h"
#include <gyrowec/sea.h>

#define GWI_TP_MIN 1e-300 /* smallest peak period [s] (sea.h) */

/* ---- random numbers: splitmix64 (Steele, Lea, Flood 2014) ----------------- */
static uint64_t splitmix64(uint64_t *state)
{
    uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* Uniform in (0, 1): 53 random bits, centred in their interval. */
static double uniform01(uint64_t *state)
{
    return ((double)(splitmix64(state) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

/* ---- parameters -------------------------------------------------------------- */
gw_status gw_sea_params_init(gw_sea_params *p)
{
    if (!p) return GW_EINVAL;
    memset(p, 0, sizeof *p);
    p->struct_size = sizeof *p;
    p->spectrum = GW_SPECTRUM_JONSWAP;
    p->hs = 1.0;
    p->tp = 8.0;
    p->gamma = 3.3;
    p->components = 200;
    p->omega_min = 0.0;
    p->omega_max = 0.0;
    p->seed = 1;
    return GW_OK;
}

static gw_status sea_validate(const gw_sea_params *p)
{
    if (p->spectrum != GW_SPECTRUM_PM && p->spectrum != GW_SPECTRUM_JONSWAP) return GW_EINVAL;
    if (!isfinite(p->hs) || !isfinite(p->tp) || !isfinite(p->gamma) || !isfinite(p->omega_min) ||
        !isfinite(p->omega_max))
        return GW_ENONFINITE;
    /* tp >= GWI_TP_MIN: the peak frequency 2 pi / tp and the default band
       [w_p / 2, 4 w_p] are representable (a denormal tp has w_p = inf) */
    if (p->hs < 0.0 || !(p->tp >= GWI_TP_MIN)) return GW_EINVAL;
    if (p->spectrum == GW_SPECTRUM_JONSWAP && !(p->gamma >= 1.0 && p->gamma <= 20.0))
        return GW_EINVAL;
    if (p->components < 1 || p->components > GW_SEA_MAX_COMPONENTS) return GW_EINVAL;
    if (p->omega_min < 0.0 || p->omega_max < 0.0) return GW_EINVAL;
    if (!(p->omega_min == 0.0 && p->omega_max == 0.0)) {
        if (!(p->omega_max > p->omega_min)) return GW_EINVAL;
    }
    return GW_OK;
}

/* Copy of the caller's set (any accepted struct_size) over the defaults, validated. */
static gw_status gwi_sea_params_in(gw_sea_params *dst, const gw_sea_params *src)
{
    if (!dst || !src) return GW_EINVAL;
    (void)gw_sea_params_init(dst);
    GWI_TRY(gwi_struct_in(dst, sizeof *dst, src, GWI_LAYOUT_SAME(gw_sea_params)));
    return sea_validate(dst);
}

gw_status gw_sea_params_check(const gw_sea_params *p)
{
    gw_sea_params tmp;
    return gwi_sea_params_in(&tmp, p);
}

/* ---- spectrum shape ------------------------------------------------------------ */
/* The PM shape in x = w_p / w: S_PM = (5/16) Hs^2 x^5 / w_p exp(-1.25 x^4). */
static double pm_of_x(double hs, double wp, double x)
{
    if (x > 6.0) return 0.0; /* exp(-1620) underflows: exactly 0 in double */
    return (5.0 / 16.0) * hs * hs * pow(x, 5.0) / wp * exp(-1.25 * x * x * x * x);
}

/* JONSWAP peak factor gamma^r at w = w_p / x (1 for PM). */
static double peak_factor(const gw_sea_params *p, double x)
{
    double d, sigma, r;
    if (p->spectrum != GW_SPECTRUM_JONSWAP || p->gamma == 1.0) return 1.0;
    d = 1.0 / x - 1.0; /* (w - w_p) / w_p */
    sigma = d <= 0.0 ? 0.07 : 0.09;
    r = exp(-d * d / (2.0 * sigma * sigma));
    return exp(r * log(p->gamma));
}

/* 8-point Gauss-Legendre on [-1, 1]. */
static const double gl_x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                               0.9602898564975363};
static const double gl_w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                               0.1012285362903763};

/*
 * I_k = int_0^inf w^k S_PM(w) g(w) dw / (Hs^2 w_p^k)
 *     = (5/16) int_0^inf x^(3-k) exp(-1.25 x^4) g(w_p/x) dx  (w = w_p/x),
 * g = the JONSWAP peak factor. The integrand is smooth on (0, 1) and (1, inf)
 * (sigma switches at x = 1) and below 1e-40 beyond x = 3.
 */
static double shape_integral(const gw_sea_params *p, int k)
{
    const int panels = 120;
    const double xmax = 3.0, h = xmax / panels;
    double sum = 0.0;
    int i, j;
    for (i = 0; i < panels; ++i) {
        double a = i * h, mid = a + 0.5 * h, half = 0.5 * h;
        for (j = 0; j < 8; ++j) {
            double t = j < 4 ? -gl_x[3 - j] : gl_x[j - 4];
            double w = j < 4 ? gl_w[3 - j] : gl_w[j - 4];
            double x = mid + half * t;
            double f = pow(x, 3.0 - k) * exp(-1.25 * x * x * x * x) * peak_factor(p, x);
            sum += w * half * f;
        }
    }
    return (5.0 / 16.0) * sum;
}

/* Gauss-Legendre (8 points per panel) of x^3 exp(-1.25 x^4) (gamma^r - 1) over [a, b]. */
static double peak_excess(const gw_sea_params *p, double a, double b, int panels)
{
    double h = (b - a) / panels, sum = 0.0;
    int i, j;
    for (i = 0; i < panels; ++i) {
        double mid = a + (i + 0.5) * h, half = 0.5 * h;
        for (j = 0; j < 8; ++j) {
            double t = j < 4 ? -gl_x[3 - j] : gl_x[j - 4];
            double w = j < 4 ? gl_w[3 - j] : gl_w[j - 4];
            double x = mid + half * t;
            sum += w * half * x * x * x * exp(-1.25 * x * x * x * x) * (peak_factor(p, x) - 1.0);
        }
    }
    return sum;
}

/*
 * Normalisation alpha so that m0 = Hs^2 / 16 (1 for PM: exact in closed form).
 * For JONSWAP, I_0 = 1/16 + (5/16) int x^3 exp(-1.25 x^4) (gamma^r - 1) dx, and
 * gamma^r - 1 < 1e-19 outside x in [0.53, 3.1] (r < 1e-20 where |w/w_p - 1| > 0.86
 * above the peak, > 0.67 below it), where also exp(-1.25 x^4) < 1e-17 beyond 2.6:
 * the excess is integrated on [0.53, 1] and [1, 2.6] (the kink of sigma at x = 1
 * is a panel edge), 384 points in all.
 */
static double normalisation(const gw_sea_params *p)
{
    double excess;
    if (p->spectrum != GW_SPECTRUM_JONSWAP || p->gamma == 1.0) return 1.0;
    excess = peak_excess(p, 0.53, 1.0, 16) + peak_excess(p, 1.0, 2.6, 32);
    return (1.0 / 16.0) / (1.0 / 16.0 + (5.0 / 16.0) * excess);
}

static double spectrum_value(const gw_sea_params *p, double alpha, double omega)
{
    double wp = 2.0 * GWI_M_PI / p->tp;
    double x;
    if (omega <= 0.0) return 0.0;
    x = wp / omega;
    return alpha * pm_of_x(p->hs, wp, x) * peak_factor(p, x);
}

gw_status gw_sea_spectrum(const gw_sea_params *p, double omega, double *s)
{
    gw_status st;
    double v;
    if (!s) return GW_EINVAL;
    gw_sea_params p_in;
    st = gwi_sea_params_in(&p_in, p);
    p = &p_in;
    GWI_TRY(st);
    if (!isfinite(omega)) return GW_ENONFINITE;
    if (omega < 0.0) return GW_EINVAL;
    v = spectrum_value(p, normalisation(p), omega);
    if (!isfinite(v)) return GW_ENONFINITE;
    *s = v;
    return GW_OK;
}

gw_status gw_sea_moment(const gw_sea_params *p, int k, double *m)
{
    gw_status st;
    double wp, v;
    if (!m) return GW_EINVAL;
    gw_sea_params p_in;
    st = gwi_sea_params_in(&p_in, p);
    p = &p_in;
    GWI_TRY(st);
    if (k < -4 || k > 3) return GW_EINVAL;
    wp = 2.0 * GWI_M_PI / p->tp;
    v = normalisation(p) * p->hs * p->hs * pow(wp, (double)k) * shape_integral(p, k);
    if (!isfinite(v)) return GW_ENONFINITE;
    *m = v;
    return GW_OK;
}

gw_status gw_sea_energy_period(const gw_sea_params *p, double *te)
{
    gw_status st;
    double m0, mm1, v;
    if (!te) return GW_EINVAL;
    gw_sea_params p_in;
    st = gwi_sea_params_in(&p_in, p);
    p = &p_in;
    GWI_TRY(st);
    if (!(p->hs > 0.0)) return GW_EINVAL;
    /* the ratio does not depend on Hs or alpha: use the shape integrals */
    m0 = shape_integral(p, 0);
    mm1 = shape_integral(p, -1) / (2.0 * GWI_M_PI / p->tp);
    v = 2.0 * GWI_M_PI * mm1 / m0;
    if (!isfinite(v)) return GW_ENONFINITE;
    *te = v;
    return GW_OK;
}

gw_status gw_sea_energy_flux(const gw_sea_params *p, double rho, double g, double *flux)
{
    gw_status st;
    double mm1, v;
    if (!flux) return GW_EINVAL;
    gw_sea_params p_in;
    st = gwi_sea_params_in(&p_in, p);
    p = &p_in;
    GWI_TRY(st);
    if (!isfinite(rho) || !isfinite(g)) return GW_ENONFINITE;
    if (!(rho > 0.0) || !(g > 0.0)) return GW_EINVAL;
    GWI_TRY(gw_sea_moment(p, -1, &mm1));
    v = 0.5 * rho * g * g * mm1;
    if (!isfinite(v)) return GW_ENONFINITE;
    *flux = v;
    return GW_OK;
}

static void resolve_band(const gw_sea_params *p, double *lo, double *hi)
{
    if (p->omega_min == 0.0 && p->omega_max == 0.0) {
        double wp = 2.0 * GWI_M_PI / p->tp;
        *lo = 0.5 * wp;
        *hi = 4.0 * wp;
    } else {
        *lo = p->omega_min;
        *hi = p->omega_max;
    }
}

gw_status gw_sea_band(const gw_sea_params *p, double *omega_min, double *omega_max)
{
    gw_status st;
    double lo, hi;
    if (!omega_min || !omega_max) return GW_EINVAL;
    gw_sea_params p_in;
    st = gwi_sea_params_in(&p_in, p);
    p = &p_in;
    GWI_TRY(st);
    resolve_band(p, &lo, &hi);
    *omega_min = lo;
    *omega_max = hi;
    return GW_OK;
}

/* ---- excitation RAO: linear in magnitude and in unwrapped phase ---------------- */
typedef struct rao_cursor {
    const gw_hydro *h;
    size_t n, j;         /* interval [j, j+1] of the data */
    double w0, w1;       /* its frequencies */
    double m0, m1;       /* magnitudes */
    double p0, p1;       /* unwrapped phases */
} rao_cursor;

static double wrap_pi(double a)
{
    while (a > GWI_M_PI) a -= 2.0 * GWI_M_PI;
    while (a <= -GWI_M_PI) a += 2.0 * GWI_M_PI;
    return a;
}

static void rao_row(const gw_hydro *h, size_t i, double *w, double *mag, double *ph)
{
    double a, b, re = 0.0, im = 0.0;
    (void)gw_hydro_get(h, i, w, &a, &b);
    (void)gw_hydro_get_excitation(h, i, &re, &im);
    *mag = hypot(re, im);
    *ph = atan2(im, re);
}

static void rao_start(rao_cursor *c, const gw_hydro *h)
{
    double ph1;
    c->h = h;
    c->n = gw_hydro_size(h);
    c->j = 0;
    rao_row(h, 0, &c->w0, &c->m0, &c->p0);
    rao_row(h, 1, &c->w1, &c->m1, &ph1);
    c->p1 = c->p0 + wrap_pi(ph1 - c->p0);
}

/* X at omega; omega must not decrease between calls and lie in the data range. */
static void rao_eval(rao_cursor *c, double omega, double *mag, double *phase)
{
    double t;
    while (omega > c->w1 && c->j + 2 < c->n) {
        double ph;
        c->j++;
        c->w0 = c->w1;
        c->m0 = c->m1;
        c->p0 = c->p1;
        rao_row(c->h, c->j + 1, &c->w1, &c->m1, &ph);
        c->p1 = c->p0 + wrap_pi(ph - c->p0);
    }
    t = (omega - c->w0) / (c->w1 - c->w0);
    if (t < 0.0) t = 0.0;
    if (t > 1.0) t = 1.0;
    *mag = c->m0 + t * (c->m1 - c->m0);
    *phase = c->p0 + t * (c->p1 - c->p0);
}

gw_status gw_sea_wave(const gw_sea_params *p, const gw_hydro *rao, gw_wave_component *buf,
                      size_t cap, gw_wave *out)
{
    gw_status st;
    double lo, hi, dw, alpha;
    uint64_t state;
    size_t i, n;
    int pass;
    rao_cursor cur;
    if (!buf || !out) return GW_EINVAL;
    gw_sea_params p_in;
    st = gwi_sea_params_in(&p_in, p);
    p = &p_in;
    GWI_TRY(st);
    n = p->components;
    if (cap < n) return GW_ENOMEM;
    resolve_band(p, &lo, &hi);
    if (rao) {
        double w_first, w_last, a, b;
        size_t nd = gw_hydro_size(rao);
        if (!gw_hydro_has_excitation(rao)) return GW_ESTATE;
        if (nd < 2) return GW_ESIZE;
        if (gw_hydro_get(rao, 0, &w_first, &a, &b) != GW_OK) return GW_EINVAL;
        if (gw_hydro_get(rao, nd - 1, &w_last, &a, &b) != GW_OK) return GW_EINVAL;
        if (lo < w_first || hi > w_last) return GW_ESIZE;
    }
    dw = (hi - lo) / (double)n;
    if (!(dw > 0.0) || !isfinite(dw)) return GW_EINVAL;
    alpha = normalisation(p);
    /* Two passes over the same random sequence: the first computes and
       checks every component (inputs are checked, but results can still
       overflow, e.g. Hs^2 for hs = 1e300), the second writes; a failure
       leaves buf untouched. */
    for (pass = 0; pass < 2; ++pass) {
        state = (uint64_t)p->seed;
        if (rao) rao_start(&cur, rao);
        for (i = 0; i < n; ++i) {
            double u = uniform01(&state);
            double theta = 2.0 * GWI_M_PI * uniform01(&state);
            double w = lo + ((double)i + u) * dw;
            double a, mag = 1.0, ph = 0.0;
            if (w > hi) w = hi; /* rounding guard */
            a = sqrt(2.0 * spectrum_value(p, alpha, w) * dw);
            if (rao) rao_eval(&cur, w, &mag, &ph);
            if (pass == 0) {
                gw_real ga = (gw_real)(mag * a), gw = (gw_real)w, gp = (gw_real)wrap_pi(ph + theta);
                if (!GWI_FINITE(ga) || !GWI_FINITE(gw) || !GWI_FINITE(gp)) return GW_ENONFINITE;
            } else {
                buf[i].amplitude = (gw_real)(mag * a);
                buf[i].omega = (gw_real)w;
                buf[i].phase = (gw_real)wrap_pi(ph + theta);
            }
        }
    }
    out->n = n;
    out->components = buf;
    return GW_OK;
}
