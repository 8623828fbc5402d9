/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Polynomial helpers of the radfit module: roots of a real monic polynomial
 * as LAPACK eigenvalues of its balanced companion matrix (dgebal scaling
 * keeps the Hessenberg form, dhseqr computes the eigenvalues), a Newton
 * polish that is accepted only when it reduces |p(z)|, products of root
 * factors and complex Horner evaluation.
 */
#include "radfit/radfit_internal.h"

#include <math.h>
#include <string.h>
#include <lapacke.h>

double complex gwi_poly_eval(size_t deg, const double *c, double complex z)
{
    double complex v = c[deg];
    for (size_t k = deg; k-- > 0;)
        v = v * z + c[k];
    return v;
}

/* p and p' of the monic polynomial c (n entries + implicit leading 1). */
static void monic_eval(size_t n, const double *c, double complex z, double complex *p,
                       double complex *dp)
{
    double complex v = 1.0, d = 0.0;
    for (size_t k = n; k-- > 0;) {
        d = d * z + v;
        v = v * z + c[k];
    }
    *p = v;
    *dp = d;
}

static double complex polish(size_t n, const double *c, double complex z)
{
    double complex p, dp;
    monic_eval(n, c, z, &p, &dp);
    double best = cabs(p);
    for (int it = 0; it < 4 && best > 0.0; ++it) {
        if (cabs(dp) == 0.0)
            break;
        double complex zn = z - p / dp;
        double complex pn, dpn;
        monic_eval(n, c, zn, &pn, &dpn);
        if (!(cabs(pn) < best))
            break;
        z = zn;
        p = pn;
        dp = dpn;
        best = cabs(pn);
    }
    return z;
}

gw_status gwi_poly_roots(size_t n, const double *c, double *re, double *im)
{
    if (n == 0)
        return GW_OK;
    if (n == 1) {
        re[0] = -c[0];
        im[0] = 0.0;
        return GW_OK;
    }
    if (n > 2 * GWI_RF_MAX)
        return GW_ESIZE;
    enum { NM = 2 * GWI_RF_MAX };
    double h[NM * NM], wr[NM], wi[NM], scale[NM], zdummy[1];
    memset(h, 0, sizeof(double) * n * n);
    /* column-major companion: first row -c[n-1], ..., -c[0]; ones below the diagonal */
    for (size_t j = 0; j < n; ++j)
        h[j * n + 0] = -c[n - 1 - j];
    for (size_t i = 1; i < n; ++i)
        h[(i - 1) * n + i] = 1.0;
    lapack_int ilo = 1, ihi = (lapack_int)n;
    if (LAPACKE_dgebal_work(LAPACK_COL_MAJOR, 'S', (lapack_int)n, h, (lapack_int)n, &ilo, &ihi,
                            scale) != 0)
        return GW_ESING;
    double work[NM * 4];
    lapack_int info = LAPACKE_dhseqr_work(LAPACK_COL_MAJOR, 'E', 'N', (lapack_int)n, ilo, ihi, h,
                                          (lapack_int)n, wr, wi, zdummy, 1, work,
                                          (lapack_int)(NM * 4));
    if (info != 0)
        return GW_ESING;
    for (size_t i = 0; i < n; ++i) {
        if (!isfinite(wr[i]) || !isfinite(wi[i]))
            return GW_ESING;
    }
    size_t i = 0;
    while (i < n) {
        if (wi[i] == 0.0) {
            double complex z = polish(n, c, wr[i]);
            re[i] = creal(z);
            im[i] = 0.0;
            i += 1;
        } else {
            /* dhseqr returns conjugate pairs consecutively, +imag first */
            double complex z = polish(n, c, wr[i] + I * fabs(wi[i]));
            if (cimag(z) == 0.0 || i + 1 >= n) {
                z = wr[i] + I * fabs(wi[i]);
            }
            re[i] = creal(z);
            im[i] = fabs(cimag(z));
            re[i + 1] = re[i];
            im[i + 1] = -im[i];
            i += 2;
        }
    }
    return GW_OK;
}

void gwi_poly_from_roots(size_t n, const double *re, const double *im, double *out)
{
    double p[2 * GWI_RF_MAX + 1];
    size_t deg = 0;
    p[0] = 1.0;
    size_t i = 0;
    while (i < n) {
        if (im[i] == 0.0 || i + 1 >= n) {
            /* multiply by (s - r) */
            double r = re[i];
            p[deg + 1] = p[deg];
            for (size_t k = deg; k > 0; --k)
                p[k] = p[k - 1] - r * p[k];
            p[0] = -r * p[0];
            deg += 1;
            i += 1;
        } else {
            /* multiply by s^2 - 2 a s + (a^2 + b^2) */
            double a1 = -2.0 * re[i], a0 = re[i] * re[i] + im[i] * im[i];
            double q[2 * GWI_RF_MAX + 3];
            for (size_t k = 0; k <= deg + 2; ++k) {
                double v = 0.0;
                if (k >= 2)
                    v += p[k - 2];
                if (k >= 1 && k - 1 <= deg)
                    v += a1 * p[k - 1];
                if (k <= deg)
                    v += a0 * p[k];
                q[k] = v;
            }
            for (size_t k = 0; k <= deg + 2; ++k)
                p[k] = q[k];
            deg += 2;
            i += 2;
        }
    }
    for (size_t k = 0; k <= n; ++k)
        out[k] = p[k];
    out[n] = 1.0;
}
