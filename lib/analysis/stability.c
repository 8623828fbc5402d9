/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Stability of the coupled linear hull-gyro system (physics.md section 2,
 * LINEAR variant, with the radiation state space and the PTO spring-damper):
 * the eigenvalues of its state matrix (LAPACKE dgeev), a verdict, and the
 * largest flywheel momentum whose conjugate optimum is stable,
 * H_max = sqrt(I_eps w |Z_h|^2 / X_h) (docs/analysis.md "Stability").
 * State z = (delta, delta', x_rad[0..n-1], eps, eps'):
 *   M delta'' = -G delta - b_v delta' - C x + H eps'    (M = I_h + A_inf + I + I_gy)
 *   x'        = A x + B delta'
 *   I_eps eps'' = -k eps - c eps' - H delta'
 * Nothing allocates: the largest system is 4 + GW_MAX_RAD_ORDER states.
 */
#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <string.h>

#include "analysis/stability_internal.h"
#include "common/error_private.h"
#include "common/gw_internal.h"
#include <gyrowec/analysis.h>

#define GWI_STAB_MAXN (4 + GW_MAX_RAD_ORDER)

static gw_status check_set(const gw_hull_params *hull, const gw_gyro_params *gyro,
                           const gw_pto_params *pto)
{
    gw_status st;
    if (!hull || !gyro || !pto) return GW_EINVAL;
    st = gw_hull_params_check(hull);
    if (st == GW_OK) st = gw_gyro_params_check(gyro);
    if (st == GW_OK) st = gw_pto_params_check(pto);
    return st;
}

/* column-major state matrix, n = 4 + order */
static size_t state_matrix(const gw_hull_params *hull, const gw_gyro_params *gyro,
                           const gw_pto_params *pto, double *a)
{
    const gw_radiation *r = &hull->radiation;
    const size_t nr = r->order, n = 4 + nr, ie = 2 + nr, ied = 3 + nr;
    const double m = (double)hull->inertia + (double)hull->a_inf + (double)gyro->transverse_inertia +
                     (double)gyro->gimbal_inertia[1];
    const double ieps = (double)gyro->transverse_inertia + (double)gyro->gimbal_inertia[0];
    const double h = (double)gyro->spin_inertia * (double)gyro->spin_speed;
#define AT(i, j) a[(j) * n + (i)]
    memset(a, 0, n * n * sizeof *a);
    AT(0, 1) = 1.0;
    AT(1, 0) = -(double)hull->restoring / m;
    AT(1, 1) = -(double)hull->linear_damping / m;
    for (size_t j = 0; j < nr; ++j) AT(1, 2 + j) = -(double)r->c[j] / m;
    AT(1, ied) = h / m;
    for (size_t i = 0; i < nr; ++i) {
        for (size_t j = 0; j < nr; ++j) AT(2 + i, 2 + j) = (double)r->a[i * nr + j];
        AT(2 + i, 1) = (double)r->b[i];
    }
    AT(ie, ied) = 1.0;
    AT(ied, ie) = -(double)pto->stiffness / ieps;
    AT(ied, ied) = -(double)pto->damping / ieps;
    AT(ied, 1) = -h / ieps;
#undef AT
    return n;
}

static gw_status eig(const gw_hull_params *hull, const gw_gyro_params *gyro, const gw_pto_params *pto,
                     double *wr, double *wi, size_t *n_out)
{
    double a[GWI_STAB_MAXN * GWI_STAB_MAXN], work[64 * GWI_STAB_MAXN], dummy = 0.0;
    size_t n;
    lapack_int info;
    GWI_TRY(check_set(hull, gyro, pto));
    if (hull->radiation.order > GW_MAX_RAD_ORDER) return GW_EINVAL;
    n = state_matrix(hull, gyro, pto, a);
    for (size_t i = 0; i < n * n; ++i)
        if (!isfinite(a[i])) return GW_ENONFINITE;
    /* sizes checked above: n <= GWI_STAB_MAXN, lwork = 64 n >= 3 n (no vectors) */
    info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', (lapack_int)n, a, (lapack_int)n, wr, wi,
                              &dummy, 1, &dummy, 1, work, (lapack_int)(64 * n));
    if (info != 0) return GW_ENOCONV;
    for (size_t i = 0; i < n; ++i)
        if (!isfinite(wr[i]) || !isfinite(wi[i])) return GW_ENONFINITE;
    *n_out = n;
    return GW_OK;
}

gw_status gw_linear_eigenvalues(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                const gw_pto_params *pto, double *re, double *im, size_t cap,
                                size_t *n)
{
    double wr[GWI_STAB_MAXN], wi[GWI_STAB_MAXN];
    size_t m = 0;
    if (!re || !im || !n) return GW_EINVAL;
    GWI_TRY(eig(hull, gyro, pto, wr, wi, &m));
    if (cap < m) return GW_ENOMEM;
    memcpy(re, wr, m * sizeof *re);
    memcpy(im, wi, m * sizeof *im);
    *n = m;
    return GW_OK;
}

void gwi_stability_classify(const double *wr, const double *wi, size_t n, gw_linear_stability_result *r)
{
    double scale = 0.0, tol;
    size_t imax = 0, nun = 0;
    for (size_t i = 0; i < n; ++i) {
        scale = fmax(scale, hypot(wr[i], wi[i]));
        if (wr[i] > wr[imax]) imax = i;
    }
    /* eigenvalues are accurate to about n eps ||A|| (balanced): anything
       within that of the imaginary axis is marginal, not decided */
    tol = 1e-9 * (scale > 0.0 ? scale : 1.0);
    for (size_t i = 0; i < n; ++i)
        if (wr[i] > tol) ++nun;
    r->verdict = wr[imax] > tol ? GW_STABILITY_UNSTABLE
                 : wr[imax] >= -tol ? GW_STABILITY_MARGINAL : GW_STABILITY_STABLE;
    r->max_real = wr[imax];
    r->max_real_imag = fabs(wi[imax]);
    r->order = n;
    r->n_unstable = nun;
    r->tolerance = tol;
}

gw_status gw_linear_stability(const gw_hull_params *hull, const gw_gyro_params *gyro,
                              const gw_pto_params *pto, gw_linear_stability_result *out)
{
    double wr[GWI_STAB_MAXN], wi[GWI_STAB_MAXN];
    size_t n = 0;
    gw_linear_stability_result r;
    if (gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
    GWI_TRY(eig(hull, gyro, pto, wr, wi, &n));
    memset(&r, 0, sizeof r);
    gwi_stability_classify(wr, wi, n, &r);
    return gwi_struct_out(out, &r, sizeof r);
}

gw_status gw_linear_momentum_max(const gw_hull_params *hull, const gw_gyro_params *gyro,
                                 double omega, double *h_max)
{
    double re = 0.0, im = 0.0, ieps;
    if (!h_max || !gyro) return GW_EINVAL;
    GWI_TRY(gw_linear_hull_impedance(hull, gyro, omega, &re, &im));
    ieps = (double)gyro->transverse_inertia + (double)gyro->gimbal_inertia[0];
    /* k* = I_eps w^2 - w H^2 X_h / |Z_h|^2 > 0  <=>  H^2 < I_eps w |Z_h|^2 / X_h */
    if (!(im > 0.0)) {
        *h_max = INFINITY;
        return GW_OK;
    }
    {
        /* |Z_h| by hypot and the root split so that only a bound that is
           itself beyond DBL_MAX overflows; then GW_ENONFINITE, *h_max untouched */
        const double z = hypot(re, im);
        const double h = sqrt(ieps * omega / im) * z;
        if (!isfinite(h)) return GW_ENONFINITE;
        *h_max = h;
    }
    return GW_OK;
}
