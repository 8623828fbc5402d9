/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Six-DOF linear frequency-domain response with LINEAR gyro units, and
 * six-DOF irregular excitation from a sea spectrum (include/gyrowec/
 * body_analysis.h, docs/body.md). Host tier: LAPACKE for the complex
 * solves, the heap for temporaries.
 */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include <stdint.h>
#include "analysis/body_lin.h"
#include "common/error_private.h"
#include "common/gw_internal.h"
#include "analysis/stability_internal.h"
#include "analysis/eqlin.h"
#include <gyrowec/body_analysis.h>

#define NG_MAX GWI_NG_MAX

static int finite_arr(const double *a, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        if (!isfinite(a[i])) return 0;
    return 1;
}

/* K(jw) (6 x 6, row-major) of the MIMO radiation: C (jwI - A)^{-1} B. */
gw_status gwi_body_radiation_kernel(const gw_radiation_mimo *r, double w, double complex K[36])
{
    const size_t n = r->order;
    lapack_complex_double *m, *y;
    lapack_int *ipiv, info;
    size_t i, j, k;
    memset(K, 0, 36 * sizeof *K);
    if (n == 0) return GW_OK;
    if (n > (size_t)INT32_MAX / 8) return GW_ESIZE;
    m = malloc(n * n * sizeof *m);
    y = malloc(n * 6 * sizeof *y);
    ipiv = malloc(n * sizeof *ipiv);
    if (!m || !y || !ipiv) {
        free(m);
        free(y);
        free(ipiv);
        return GW_ENOMEM;
    }
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) m[i * n + j] = (i == j ? I * w : 0.0) - (double)r->a[i * n + j];
    for (i = 0; i < n; ++i)
        for (j = 0; j < 6; ++j) y[i * 6 + j] = (double)r->b[i * 6 + j];
    info = LAPACKE_zgesv(LAPACK_ROW_MAJOR, (lapack_int)n, 6, m, (lapack_int)n, ipiv, y, 6);
    if (info == 0) {
        for (i = 0; i < 6; ++i)
            for (j = 0; j < 6; ++j) {
                double complex acc = 0;
                for (k = 0; k < n; ++k) acc += (double)r->c[i * n + k] * y[k * 6 + j];
                K[i * 6 + j] = acc;
            }
    }
    free(m);
    free(y);
    free(ipiv);
    return info == 0 ? GW_OK : GW_ESING;
}

/* The checked model's active DOFs and its real coefficient matrices without
 * the radiation: Z(s) = s^2 M2 + s D1 + K0 on q = (X_active, E_units),
 * ng = na + nunits, row-major with stride NG_MAX (docs/body.md, the header
 * of body_analysis.h). */
typedef gwi_body_lin body_lin;

gw_status gwi_body_lin_build(const gw_body_params *body, const gw_unit_params *units, size_t nunits,
                             gwi_body_lin *L, int check)
{
    gw_status st = check ? gw_body_params_check(body) : GW_OK;
    size_t i, j, u, na = 0;
    GWI_TRY(st);
    if (nunits > GW_MAX_UNITS) return GW_ESIZE;
    if (nunits > 0 && !units) return GW_EINVAL;
    for (u = 0; check && u < nunits; ++u) {
        GWI_TRY(gw_unit_params_check(&units[u]));
    }
    memset(L, 0, sizeof *L);
    for (i = 0; i < 6; ++i)
        if (body->dof_mask & (1u << i)) L->act[na++] = i;
    L->na = na;
    L->ng = na + nunits;
    /* hull: M + A_inf (symmetrised), B_v, C on the active DOFs */
    for (i = 0; i < na; ++i)
        for (j = 0; j < na; ++j) {
            const size_t a = L->act[i], b = L->act[j];
            L->M2[i * NG_MAX + j] = 0.5 * ((double)body->mass[6 * a + b] + (double)body->mass[6 * b + a] +
                                           (double)body->a_inf[6 * a + b] + (double)body->a_inf[6 * b + a]);
            L->D1[i * NG_MAX + j] = (double)body->damping[6 * a + b];
            L->K0[i * NG_MAX + j] = (double)body->restoring[6 * a + b];
        }
    for (u = 0; u < nunits; ++u) {
        const gw_gyro_params *g = units[u].gyro;
        const gw_real *R = units[u].mount;
        const double ie = (double)g->transverse_inertia + (double)g->gimbal_inertia[0];
        const double d[3] = {ie, (double)g->transverse_inertia + (double)g->gimbal_inertia[1],
                             (double)g->gimbal_inertia[2] + (double)g->spin_inertia};
        const double H = (double)g->spin_inertia * (double)g->spin_speed;
        const size_t iu = na + u;
        for (i = 0; i < na; ++i) {
            int di = (int)L->act[i] - 3;
            if (di < 0) continue;
            const double pi = (double)R[3 * di], qi = (double)R[3 * di + 1];
            for (j = 0; j < na; ++j) {
                int dj = (int)L->act[j] - 3;
                if (dj < 0) continue;
                const double pj = (double)R[3 * dj], qj = (double)R[3 * dj + 1];
                double rr = 0.0;
                int m;
                for (m = 0; m < 3; ++m) rr += (double)R[3 * di + m] * d[m] * (double)R[3 * dj + m];
                /* rotor inertia and the gyroscopic matrix H (p q^T - q p^T) */
                L->M2[i * NG_MAX + j] += rr;
                L->D1[i * NG_MAX + j] += H * (pi * qj - qi * pj);
            }
            /* coupling to the precession: s^2 I_eps p - s H q (hull row),
               s^2 I_eps p^T + s H q^T (gimbal row) */
            L->M2[i * NG_MAX + iu] = ie * pi, L->D1[i * NG_MAX + iu] = -H * qi;
            L->M2[iu * NG_MAX + i] = ie * pi, L->D1[iu * NG_MAX + i] = H * qi;
        }
        L->M2[iu * NG_MAX + iu] = ie;
        if (units[u].pto) {
            L->D1[iu * NG_MAX + iu] = (double)units[u].pto->damping;
            L->K0[iu * NG_MAX + iu] = (double)units[u].pto->stiffness;
        }
    }
    return GW_OK;
}

gw_status gwi_body_lin_solve(const gwi_body_lin *L, const double complex K[36], double omega,
                             const double complex F[6], double complex *q)
{
    double complex Z[NG_MAX * NG_MAX], b[NG_MAX];
    const double complex s = I * omega;
    const size_t na = L->na, ng = L->ng;
    lapack_int ipiv[NG_MAX], info;
    double big = 0.0;
    size_t i, j;
    for (i = 0; i < ng; ++i)
        for (j = 0; j < ng; ++j) {
            const size_t e = i * NG_MAX + j;
            double complex kr = i < na && j < na ? K[6 * L->act[i] + L->act[j]] : 0.0;
            Z[e] = s * s * L->M2[e] + s * (kr + L->D1[e]) + L->K0[e];
            big = fmax(big, cabs(Z[e]));
        }
    for (i = 0; i < ng; ++i) b[i] = i < na ? F[L->act[i]] : 0.0;
    if (!(big > 0.0) || !isfinite(big)) return GW_ESING;
    info = LAPACKE_zgesv(LAPACK_ROW_MAJOR, (lapack_int)ng, 1, (lapack_complex_double *)Z, NG_MAX, ipiv,
                         (lapack_complex_double *)b, 1);
    if (info != 0) return GW_ESING;
    for (i = 0; i < ng; ++i)
        if (!isfinite(creal(b[i])) || !isfinite(cimag(b[i]))) return GW_ESING;
    memcpy(q, b, ng * sizeof *q);
    return GW_OK;
}

gw_status gw_body_linear_response(const gw_body_params *body, const gw_unit_params *units,
                                  size_t nunits, double omega, const double exc_re[6],
                                  const double exc_im[6], gw_body_linear_result *out)
{
    double complex K[36], F[NG_MAX];
    size_t na, i, u;
    gw_body_linear_result o;
    body_lin L;
    if (!out || !exc_re || !exc_im || out->struct_size < sizeof(size_t)) return GW_EINVAL;
    GWI_TRY(gwi_body_lin_build(body, units, nunits, &L, 1));
    if (!isfinite(omega) || !finite_arr(exc_re, 6) || !finite_arr(exc_im, 6)) return GW_ENONFINITE;
    if (!(omega > 0.0)) return GW_EINVAL;
    na = L.na;
    if (body->radiation) {
        GWI_TRY(gwi_body_radiation_kernel(body->radiation, omega, K));
    } else {
        memset(K, 0, sizeof K);
    }
    {
        double complex F6[6];
        for (i = 0; i < 6; ++i) F6[i] = exc_re[i] + I * exc_im[i];
        GWI_TRY(gwi_body_lin_solve(&L, K, omega, F6, F));
    }
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    for (i = 0; i < na; ++i) {
        o.x_re[L.act[i]] = creal(F[i]);
        o.x_im[L.act[i]] = cimag(F[i]);
    }
    for (u = 0; u < nunits; ++u) {
        const double complex e = F[na + u];
        const double c = units[u].pto ? (double)units[u].pto->damping : 0.0;
        o.precession_re[u] = creal(e);
        o.precession_im[u] = cimag(e);
        o.unit_power[u] = 0.5 * c * omega * omega * (creal(e) * creal(e) + cimag(e) * cimag(e));
        o.mean_power += o.unit_power[u];
    }
    /* Results are checked, not only inputs: an excitation of 1e300 is finite
       but its squared response overflows the power (as gw_linear_response). */
    for (i = 0; i < 6; ++i)
        if (!isfinite(o.x_re[i]) || !isfinite(o.x_im[i])) return GW_ENONFINITE;
    for (u = 0; u < nunits; ++u)
        if (!isfinite(o.precession_re[u]) || !isfinite(o.precession_im[u]) ||
            !isfinite(o.unit_power[u]))
            return GW_ENONFINITE;
    if (!isfinite(o.mean_power)) return GW_ENONFINITE;
    {
        size_t n = out->struct_size < sizeof o ? out->struct_size : sizeof o;
        memcpy((unsigned char *)out + sizeof(size_t), (unsigned char *)&o + sizeof(size_t),
               n - sizeof(size_t));
    }
    return GW_OK;
}

/* ---- stability of the coupled linear body (dgeev on the state matrix) ------------------- */
/* State z = (q, q', x_rad): q' = v, M2 v' = -K0 q - D1 v - C_r x (hull rows),
   x' = A x + B_r v (active DOFs). Eigenvalues into wr, wi (n = 2 ng + order). */
static gw_status body_eig(const gw_body_params *body, const gw_unit_params *units, size_t nunits,
                          double **wr_out, double **wi_out, size_t *n_out)
{
    body_lin L;
    const gw_radiation_mimo *r;
    size_t nr, ng, n, w, i, j, k;
    double *a = NULL, *rhs = NULL, *wr = NULL, *wi = NULL, *work = NULL, dummy = 0.0;
    double m2[NG_MAX * NG_MAX];
    lapack_int ipiv[NG_MAX], info;
    gw_status st = gwi_body_lin_build(body, units, nunits, &L, 1);
    GWI_TRY(st);
    r = body->radiation;
    nr = r ? r->order : 0;
    ng = L.ng;
    n = 2 * ng + nr;
    w = 2 * ng + nr;
    /* M2^{-1} [K0 | D1 | C_r]: ng x w, row-major */
    a = calloc(n * n, sizeof *a);
    rhs = calloc(ng * (2 * ng + nr), sizeof *rhs);
    wr = malloc(n * sizeof *wr);
    wi = malloc(n * sizeof *wi);
    work = malloc(64 * n * sizeof *work);
    if (!a || !rhs || !wr || !wi || !work) {
        st = GW_ENOMEM;
        goto done;
    }
    for (i = 0; i < ng; ++i) {
        for (j = 0; j < ng; ++j) {
            m2[i * ng + j] = L.M2[i * NG_MAX + j];
            rhs[i * w + j] = L.K0[i * NG_MAX + j];
            rhs[i * w + ng + j] = L.D1[i * NG_MAX + j];
        }
        if (i < L.na)
            for (k = 0; k < nr; ++k) rhs[i * w + 2 * ng + k] = (double)r->c[L.act[i] * nr + k];
    }
    info = LAPACKE_dgesv(LAPACK_ROW_MAJOR, (lapack_int)ng, (lapack_int)w, m2, (lapack_int)ng, ipiv, rhs,
                         (lapack_int)w);
    if (info != 0) {
        st = GW_ESING;
        goto done;
    }
#define AT(i, j) a[(j) * n + (i)] /* column-major for dgeev */
    for (i = 0; i < ng; ++i) {
        AT(i, ng + i) = 1.0;
        for (j = 0; j < w; ++j) AT(ng + i, j) = -rhs[i * w + j];
    }
    for (i = 0; i < nr; ++i) {
        for (j = 0; j < nr; ++j) AT(2 * ng + i, 2 * ng + j) = (double)r->a[i * nr + j];
        for (j = 0; j < L.na; ++j) AT(2 * ng + i, ng + j) = (double)r->b[i * 6 + L.act[j]];
    }
#undef AT
    for (i = 0; i < n * n; ++i)
        if (!isfinite(a[i])) {
            st = GW_ENONFINITE;
            goto done;
        }
    info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', (lapack_int)n, a, (lapack_int)n, wr, wi, &dummy, 1,
                              &dummy, 1, work, (lapack_int)(64 * n));
    if (info != 0) {
        st = GW_ENOCONV;
        goto done;
    }
    for (i = 0; i < n; ++i)
        if (!isfinite(wr[i]) || !isfinite(wi[i])) {
            st = GW_ENONFINITE;
            goto done;
        }
    *wr_out = wr, *wi_out = wi, *n_out = n;
    wr = wi = NULL;
done:
    free(a), free(rhs), free(wr), free(wi), free(work);
    return st;
}

gw_status gw_body_linear_eigenvalues(const gw_body_params *body, const gw_unit_params *units, size_t nunits,
                                     double *re, double *im, size_t cap, size_t *n)
{
    double *wr = NULL, *wi = NULL;
    size_t m = 0;
    gw_status st;
    if (!re || !im || !n) return GW_EINVAL;
    st = body_eig(body, units, nunits, &wr, &wi, &m);
    if (st == GW_OK && cap < m) st = GW_ENOMEM;
    if (st == GW_OK) {
        memcpy(re, wr, m * sizeof *re);
        memcpy(im, wi, m * sizeof *im);
        *n = m;
    }
    free(wr), free(wi);
    return st;
}

gw_status gw_body_linear_stability(const gw_body_params *body, const gw_unit_params *units, size_t nunits,
                                   gw_linear_stability_result *out)
{
    double *wr = NULL, *wi = NULL;
    size_t m = 0;
    gw_status st;
    gw_linear_stability_result r;
    if (!out || out->struct_size < sizeof(size_t)) return GW_EINVAL;
    st = body_eig(body, units, nunits, &wr, &wi, &m);
    if (st == GW_OK) {
        memset(&r, 0, sizeof r);
        gwi_stability_classify(wr, wi, m, &r);
        size_t nb = out->struct_size < sizeof r ? out->struct_size : sizeof r;
        memcpy((unsigned char *)out + sizeof(size_t), (unsigned char *)&r + sizeof(size_t), nb - sizeof(size_t));
    }
    free(wr), free(wi);
    return st;
}

gw_status gw_body_linear_sea_power(const gw_body_params *body, const gw_unit_params *units,
                                   size_t nunits, const gw_body_wave *wave, double *unit_power,
                                   double *power)
{
    double up[GW_MAX_UNITS] = {0, 0, 0, 0}, tot = 0.0;
    size_t k, i, u;
    if (!power || !wave || wave->struct_size != sizeof(gw_body_wave)) return GW_EINVAL;
    if (wave->n > 0 && (!wave->omega || !wave->amplitude || !wave->phase)) return GW_EINVAL;
    if (nunits > GW_MAX_UNITS) return GW_ESIZE;
    /* more components than the address space holds cannot be the caller's arrays: not read */
    if (wave->n > SIZE_MAX / (6 * sizeof(gw_real))) return GW_ESIZE;
    for (k = 0; k < wave->n; ++k) {
        double re[6], im[6];
        gw_body_linear_result r;
        for (i = 0; i < 6; ++i) {
            const double a = (double)wave->amplitude[6 * k + i], ph = (double)wave->phase[6 * k + i];
            re[i] = a * cos(ph);
            im[i] = a * sin(ph);
        }
        memset(&r, 0, sizeof r);
        r.struct_size = sizeof r;
        GWI_TRY(gw_body_linear_response(body, units, nunits, (double)wave->omega[k], re, im, &r));
        for (u = 0; u < nunits; ++u) up[u] += r.unit_power[u];
        tot += r.mean_power;
    }
    /* each component is finite (checked above); their sum may still overflow */
    for (u = 0; u < nunits; ++u)
        if (!isfinite(up[u])) return GW_ENONFINITE;
    if (!isfinite(tot)) return GW_ENONFINITE;
    if (wave->n == 0) {
        /* still validate the model */
        GWI_TRY(gw_body_params_check(body));
    }
    if (unit_power)
        for (u = 0; u < nunits; ++u) unit_power[u] = up[u];
    *power = tot;
    return GW_OK;
}

static double wrap_pi(double a)
{
    while (a > GWI_M_PI) a -= 2.0 * GWI_M_PI;
    while (a <= -GWI_M_PI) a += 2.0 * GWI_M_PI;
    return a;
}

gw_status gw_body_sea_wave(const gw_sea_params *sea, size_t nfreq, const double *omega,
                           const double *exc_re, const double *exc_im, gw_real *omega_out,
                           gw_real *amp_out, gw_real *phase_out, size_t cap, gw_body_wave *out)
{
    gw_status st;
    gw_wave_component *buf;
    gw_wave w;
    double lo, hi;
    double ph_prev[6], ph_next[6], mg_prev[6], mg_next[6];
    size_t i, k, j = 0, n;
    if (!omega || !exc_re || !exc_im || !omega_out || !amp_out || !phase_out || !out) return GW_EINVAL;
    GWI_TRY(gw_sea_params_check(sea));
    if (nfreq < 2) return GW_ESIZE;
    if (!finite_arr(omega, nfreq) || !finite_arr(exc_re, 6 * nfreq) || !finite_arr(exc_im, 6 * nfreq))
        return GW_ENONFINITE;
    for (i = 0; i < nfreq; ++i)
        if (!(omega[i] > 0.0) || (i > 0 && !(omega[i] > omega[i - 1]))) return GW_EINVAL;
    n = sea->components;
    if (cap < n) return GW_ENOMEM;
    GWI_TRY(gw_sea_band(sea, &lo, &hi));
    if (lo < omega[0] || hi > omega[nfreq - 1]) return GW_ESIZE;
    buf = malloc(n * sizeof *buf);
    if (!buf) return GW_ENOMEM;
    /* the spectrum's components (a_k, w_k, theta_k), as gw_sea_wave makes them */
    st = gw_sea_wave(sea, NULL, buf, n, &w);
    if (st != GW_OK) {
        free(buf);
        return st;
    }
    /* per-DOF magnitude and unwrapped phase of the RAO, interpolated linearly.
       Pass 0 only checks that every amplitude is finite (an RAO of 1e300
       times a spectrum amplitude may overflow); pass 1 writes: a failing
       call leaves the caller's arrays untouched. */
    for (int pass = 0; pass < 2; ++pass) {
        j = 0;
        for (i = 0; i < 6; ++i) {
            mg_prev[i] = hypot(exc_re[i], exc_im[i]);
            ph_prev[i] = atan2(exc_im[i], exc_re[i]);
            mg_next[i] = hypot(exc_re[6 + i], exc_im[6 + i]);
            ph_next[i] = ph_prev[i] + wrap_pi(atan2(exc_im[6 + i], exc_re[6 + i]) - ph_prev[i]);
        }
        for (k = 0; k < n; ++k) {
            const double wk = (double)buf[k].omega;
            double t;
            while (wk > omega[j + 1] && j + 2 < nfreq) {
                j++;
                for (i = 0; i < 6; ++i) {
                    const size_t r = 6 * (j + 1) + i;
                    mg_prev[i] = mg_next[i];
                    ph_prev[i] = ph_next[i];
                    mg_next[i] = hypot(exc_re[r], exc_im[r]);
                    ph_next[i] = ph_prev[i] + wrap_pi(atan2(exc_im[r], exc_re[r]) - ph_prev[i]);
                }
            }
            t = (wk - omega[j]) / (omega[j + 1] - omega[j]);
            if (t < 0.0) t = 0.0;
            if (t > 1.0) t = 1.0;
            if (pass == 1) omega_out[k] = buf[k].omega;
            for (i = 0; i < 6; ++i) {
                const double mg = mg_prev[i] + t * (mg_next[i] - mg_prev[i]);
                const double ph = ph_prev[i] + t * (ph_next[i] - ph_prev[i]);
                const gw_real a = (gw_real)(mg * (double)buf[k].amplitude);
                if (pass == 0) {
                    if (!isfinite(a) || !isfinite(ph)) {
                        free(buf);
                        return GW_ENONFINITE;
                    }
                    continue;
                }
                amp_out[6 * k + i] = a;
                phase_out[6 * k + i] = (gw_real)wrap_pi(ph + (double)buf[k].phase);
            }
        }
    }
    free(buf);
    out->struct_size = sizeof *out;
    out->n = n;
    out->omega = omega_out;
    out->amplitude = amp_out;
    out->phase = phase_out;
    return GW_OK;
}

/* ---- quadratic damping by equivalent linearisation (v0.3) ------------------------------ */
typedef struct body_drag_ctx {
    const gw_body_params *body0;
    gw_body_params b;          /* the body with B_v,ii + b_i on the active diagonal */
    const gw_unit_params *units;
    size_t nunits, na, act[6];
    double omega;
    const double *exc_re, *exc_im;
    const gw_body_wave *wave;
    gw_body_linear_result r;   /* regular: the last response */
    double up[GW_MAX_UNITS], tot;
} body_drag_ctx;

static void body_drag_set(body_drag_ctx *c, const double *b)
{
    size_t i;
    for (i = 0; i < c->na; ++i) {
        const size_t d = c->act[i];
        c->b.damping[7 * d] = (gw_real)((double)c->body0->damping[7 * d] + b[i]);
    }
}

/* regular: V_i = omega |X_i| */
static gw_status body_drag_v_regular(void *user, const double *b, double *v)
{
    body_drag_ctx *c = user;
    size_t i;
    body_drag_set(c, b);
    memset(&c->r, 0, sizeof c->r);
    c->r.struct_size = sizeof c->r;
    GWI_TRY(gw_body_linear_response(&c->b, c->units, c->nunits, c->omega, c->exc_re, c->exc_im, &c->r));
    for (i = 0; i < c->na; ++i) v[i] = c->omega * hypot(c->r.x_re[c->act[i]], c->r.x_im[c->act[i]]);
    return GW_OK;
}

/* irregular: V_i = sigma_v,i, sigma^2 = sum_k omega_k^2 |X_i,k|^2 / 2; the powers summed */
static gw_status body_drag_v_sea(void *user, const double *b, double *v)
{
    body_drag_ctx *c = user;
    const gw_body_wave *wave = c->wave;
    double v2[6] = {0, 0, 0, 0, 0, 0};
    size_t k, i, u;
    body_drag_set(c, b);
    memset(c->up, 0, sizeof c->up);
    c->tot = 0.0;
    for (k = 0; k < wave->n; ++k) {
        double re[6], im[6];
        const double w = (double)wave->omega[k];
        gw_body_linear_result r;
        for (i = 0; i < 6; ++i) {
            const double a = (double)wave->amplitude[6 * k + i], ph = (double)wave->phase[6 * k + i];
            re[i] = a * cos(ph);
            im[i] = a * sin(ph);
        }
        memset(&r, 0, sizeof r);
        r.struct_size = sizeof r;
        GWI_TRY(gw_body_linear_response(&c->b, c->units, c->nunits, w, re, im, &r));
        for (u = 0; u < c->nunits; ++u) c->up[u] += r.unit_power[u];
        c->tot += r.mean_power;
        for (i = 0; i < c->na; ++i) {
            const size_t d = c->act[i];
            v2[i] += 0.5 * w * w * (r.x_re[d] * r.x_re[d] + r.x_im[d] * r.x_im[d]);
        }
    }
    for (i = 0; i < c->na; ++i) v[i] = sqrt(v2[i]);
    return GW_OK;
}

/* checks and the context; *any = 0 when no active DOF has drag */
static gw_status body_drag_setup(body_drag_ctx *c, const gw_body_params *body, const gw_unit_params *units,
                                 size_t nunits, const double b_q[6], double *k, int *any, double kappa)
{
    size_t i;
    if (!b_q) return GW_EINVAL;
    for (i = 0; i < 6; ++i)
        if (!isfinite(b_q[i])) return GW_ENONFINITE;
    for (i = 0; i < 6; ++i)
        if (b_q[i] < 0.0) return GW_EINVAL;
    GWI_TRY(gw_body_params_check(body));
    memset(c, 0, sizeof *c);
    c->body0 = body, c->b = *body, c->units = units, c->nunits = nunits;
    *any = 0;
    for (i = 0; i < 6; ++i)
        if (body->dof_mask & (1u << i)) {
            k[c->na] = kappa * b_q[i];
            if (b_q[i] > 0.0) *any = 1;
            c->act[c->na++] = i;
        }
    return GW_OK;
}

static void body_drag_beq(const gw_body_params *body, const body_drag_ctx *c, const double *b, double *b_eq)
{
    size_t i;
    if (!b_eq) return;
    for (i = 0; i < 6; ++i) b_eq[i] = (double)body->damping[7 * i];
    for (i = 0; c && i < c->na; ++i) b_eq[c->act[i]] += b[i];
}

gw_status gw_body_linear_response_drag(const gw_body_params *body, const gw_unit_params *units,
                                       size_t nunits, double omega, const double exc_re[6],
                                       const double exc_im[6], const double quadratic_damping[6],
                                       gw_body_linear_result *out, double b_eq[6])
{
    body_drag_ctx c;
    double k[6], b[6] = {0, 0, 0, 0, 0, 0}, v[6];
    int any = 0;
    gw_status st;
    if (!out || !exc_re || !exc_im || out->struct_size < sizeof(size_t)) return GW_EINVAL;
    GWI_TRY(body_drag_setup(&c, body, units, nunits, quadratic_damping, k, &any, GWI_EQLIN_REGULAR));
    if (!any) { /* exactly the linear response */
        st = gw_body_linear_response(body, units, nunits, omega, exc_re, exc_im, out);
        if (st == GW_OK) body_drag_beq(body, NULL, b, b_eq);
        return st;
    }
    c.omega = omega, c.exc_re = exc_re, c.exc_im = exc_im;
    st = gwi_eqlin_solve_vec(body_drag_v_regular, &c, c.na, k, b, NULL);
    if (st == GW_OK) st = body_drag_v_regular(&c, b, v);
    GWI_TRY(st);
    {
        size_t n = out->struct_size < sizeof c.r ? out->struct_size : sizeof c.r;
        memcpy((unsigned char *)out + sizeof(size_t), (unsigned char *)&c.r + sizeof(size_t), n - sizeof(size_t));
    }
    body_drag_beq(body, &c, b, b_eq);
    return GW_OK;
}

gw_status gw_body_linear_sea_power_drag(const gw_body_params *body, const gw_unit_params *units,
                                        size_t nunits, const gw_body_wave *wave,
                                        const double quadratic_damping[6], double *unit_power,
                                        double *power, double b_eq[6])
{
    body_drag_ctx c;
    double k[6], b[6] = {0, 0, 0, 0, 0, 0}, v[6];
    int any = 0;
    gw_status st;
    size_t u;
    if (!power || !wave || wave->struct_size != sizeof(gw_body_wave)) return GW_EINVAL;
    if (wave->n > 0 && (!wave->omega || !wave->amplitude || !wave->phase)) return GW_EINVAL;
    if (nunits > GW_MAX_UNITS) return GW_ESIZE;
    /* more components than the address space holds cannot be the caller's arrays: not read */
    if (wave->n > SIZE_MAX / (6 * sizeof(gw_real))) return GW_ESIZE;
    GWI_TRY(body_drag_setup(&c, body, units, nunits, quadratic_damping, k, &any, GWI_EQLIN_GAUSS));
    if (!any) {
        st = gw_body_linear_sea_power(body, units, nunits, wave, unit_power, power);
        if (st == GW_OK) body_drag_beq(body, NULL, b, b_eq);
        return st;
    }
    c.wave = wave;
    st = gwi_eqlin_solve_vec(body_drag_v_sea, &c, c.na, k, b, NULL);
    if (st == GW_OK) st = body_drag_v_sea(&c, b, v);
    GWI_TRY(st);
    if (unit_power)
        for (u = 0; u < nunits; ++u) unit_power[u] = c.up[u];
    *power = c.tot;
    body_drag_beq(body, &c, b, b_eq);
    return GW_OK;
}
