/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Shared-pole fit of a group of radiation pairs (method GW_RADFIT_VECFIT of
 * gw_radfit_identify_body): vector fitting with relaxation (Gustavsen and
 * Semlyen 1999; relaxed VF, Gustavsen 2006) in the "fast" form that
 * eliminates each element's residues by its own QR (Deschrijver et al.
 * 2008), so that the common weighting function sigma(s) is fitted from the
 * stacked R22 blocks of all the elements at once.
 *
 * Every element e (one DOF pair i <= j of the group) is
 *   K_e(s) = sum_m r_em / (s - p_m)      (poles p_m common to the group),
 * fitted to K_e(jw) = B(w) + jw (A(w) - A_inf) when A_inf is known, or to
 * B + jw A = K_e(jw) + jw A_inf,e with A_inf,e an extra real unknown when it
 * is estimated. Rows are weighted so that the squared misfit is, to first
 * order, (1 - R^2_B) + (1 - R^2_A) of the element: real rows by 1/sqrt(SST_B),
 * imaginary rows by 1/(w sqrt(SST_A)) (Im K / w = A - A_inf); or, with
 * in->kmode, uniformly in K / max|K| of the element (the measure the error
 * against the data is reported in: the R^2 weights spend the fit on A at
 * low frequency, where |K| does not see it, and miss A at the top, where
 * an error in A costs w times as much in K). After the
 * poles are identified (unstable ones reflected into the left half plane),
 * the residues of each element are refitted for fixed poles by
 * equality-constrained least squares (LAPACK dgglse, columns equilibrated,
 * condition number by dtrcon) with K_e(0) = 0 (B(0) = 0). With
 * in->lawson, gwi_vf_fit also returns the residues of the same poles fitted
 * towards the minimax (smallest largest |K - K_data|) by Lawson's
 * reweighting (C. L. Lawson 1961), for the caller to choose between.
 */
#include "radfit/mimo_internal.h"
#include "common/gw_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

#define VF_ITER_MAX 12      /* pole relocations per order */
#define VF_ITER_TOL 1e-9    /* relative pole change that ends the relocation */
#define VF_DTOL 1e-8        /* |d~| below this: non-relaxed step (d~ = 1) */

/* real basis of element functions for the pole set: a real pole gives
   1/(s - p); a pair (p, conj p), +imag first, gives 1/(s-p) + 1/(s-p*) and
   j/(s-p) - j/(s-p*), with residue r = c1 + j c2 */
static void vf_basis(size_t n, const double complex *pole, double w, double complex *phi)
{
    size_t m = 0;
    while (m < n) {
        double complex g0 = gwi_cdiv(1.0, I * w - pole[m]);
        if (cimag(pole[m]) == 0.0) {
            phi[m] = g0;
            m += 1;
        } else {
            double complex g1 = gwi_cdiv(1.0, I * w - pole[m + 1]);
            phi[m] = g0 + g1;
            phi[m + 1] = I * g0 - I * g1;
            m += 2;
        }
    }
}

static void vf_theta_to_res(size_t n, const double complex *pole, const double *th,
                            double complex *res)
{
    size_t m = 0;
    while (m < n) {
        if (cimag(pole[m]) == 0.0) {
            res[m] = th[m];
            m += 1;
        } else {
            res[m] = th[m] + I * th[m + 1];
            res[m + 1] = th[m] - I * th[m + 1];
            m += 2;
        }
    }
}

/* starting poles: pairs -b/10 +- j b, b log-spaced over the band; a real pole
   at the geometric mean of the band when n is odd */
static void vf_start(size_t n, double wlo, double whi, int lin, double complex *pole)
{
    size_t np = n / 2, m = 0;
    for (size_t k = 0; k < np; ++k) {
        double b = np > 1 ? wlo * pow(whi / wlo, (double)k / (double)(np - 1)) : sqrt(wlo * whi);
        if (lin)
            b = wlo + (whi - wlo) * ((double)k + 0.5) / (double)np;
        pole[m++] = -0.1 * b + I * b;
        pole[m++] = -0.1 * b - I * b;
    }
    if (n % 2)
        pole[m++] = -sqrt(wlo * whi);
}

/* eigenvalues of the real n x n col-major matrix Z as a pole set: stable
   (Re > 0 reflected, Re = 0 moved to -1e-6 |p|), pairs exact conjugates
   +imag first, real poles first */
static gw_status vf_eig_poles(size_t n, double *Z, double complex *pole)
{
    double wr[GW_MAX_RAD_ORDER], wi[GW_MAX_RAD_ORDER];
    lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', (lapack_int)n, Z, (lapack_int)n, wr,
                                    wi, NULL, 1, NULL, 1);
    if (info != 0)
        return GW_ESING;
    size_t m = 0;
    for (size_t k = 0; k < n; ++k)
        if (wi[k] == 0.0)
            pole[m++] = wr[k];
    for (size_t k = 0; k < n; ++k)
        if (wi[k] > 0.0) {
            pole[m++] = wr[k] + I * wi[k];
            pole[m++] = wr[k] - I * wi[k];
        }
    if (m != n)
        return GW_ESING; /* unpaired complex eigenvalue: cannot happen for a real matrix */
    for (size_t k = 0; k < n; ++k) {
        double re = creal(pole[k]), im = cimag(pole[k]);
        if (!isfinite(re) || !isfinite(im))
            return GW_ESING;
        if (re > 0.0)
            re = -re;
        if (re == 0.0)
            re = -1e-6 * fmax(fabs(im), 1e-300);
        pole[k] = re + I * im;
    }
    return GW_OK;
}

/* weights of element e at point w */
static inline double vf_wt(const gwi_vf_in *in, size_t e)
{
    return in->wt[e] > 0.0 ? in->wt[e] : 1.0;
}

static inline void vf_weights(const gwi_vf_in *in, size_t e, double w, double *wr, double *wi)
{
    double u = in->scale[e] > 0.0 ? in->kappa / (in->npts[e] * in->scale[e] * in->scale[e]) : 0.0;
    double we = vf_wt(in, e);
    if (in->kmode) {
        /* uniform in K relative to the pair's max |K| (the error measure);
           times the Lawson weight of the point when present */
        *wr = *wi = we * sqrt(u > 0.0 ? u : 1.0 / (in->npts[e] * in->scale[e] * in->scale[e]));
        return;
    }
    *wr = we * sqrt(1.0 / in->sst_b[e] + u);
    *wi = we * sqrt(1.0 / (w * w * in->sst_a[e]) + u);
}

/* data value fitted for element e at point q: K (known A_inf) or B + jwA */
static inline double complex vf_data(const gwi_vf_in *in, size_t e, size_t q)
{
    double w = in->omega[q];
    double a = in->A[e][q] - (in->known ? in->ainf[e] : 0.0);
    return in->B[e][q] + I * w * a;
}

/* points of element e that are fitted (in->keep) */
static size_t vf_npts(const gwi_vf_in *in, size_t e)
{
    size_t m = 0;
    for (size_t q = 0; q < in->nw; ++q)
        m += in->keep[e][q] != 0;
    return m;
}

/* the model sum_c res_c / (jw - p_c) of one element at w */
static double complex vf_model(size_t n, const double complex *pole, const double complex *res,
                               double w)
{
    double complex k = 0.0;
    for (size_t c = 0; c < n; ++c)
        k += gwi_cdiv(res[c], I * w - pole[c]);
    return k;
}

/* the columns of the rows x ncol col-major M scaled to unit 2-norm (a zero
   column kept); cs[c]: the factor column c was multiplied by */
static void vf_equilibrate(size_t rows, size_t ncol, double *M, double *cs)
{
    for (size_t c = 0; c < ncol; ++c) {
        double s = 0.0;
        for (size_t r = 0; r < rows; ++r)
            s += M[r + c * rows] * M[r + c * rows];
        s = sqrt(s);
        cs[c] = s > 0.0 ? 1.0 / s : 1.0;
        for (size_t r = 0; r < rows; ++r)
            M[r + c * rows] *= cs[c];
    }
}

/* x (ncol) minimising ||M x - rhs||_2 for the rows x ncol col-major M,
   columns equilibrated, by QR (dgels); M and rhs are overwritten */
static gw_status vf_lstsq(size_t rows, size_t ncol, double *M, double *rhs, double *x)
{
    double cs[GW_MAX_RAD_ORDER + 1];
    vf_equilibrate(rows, ncol, M, cs);
    lapack_int info = LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', (lapack_int)rows, (lapack_int)ncol, 1,
                                    M, (lapack_int)rows, rhs, (lapack_int)rows);
    if (info != 0)
        return GW_ESING;
    for (size_t c = 0; c < ncol; ++c)
        x[c] = rhs[c] * cs[c];
    return GW_OK;
}

/* vf_relocate's rows of element e: its block of M (rows x ncol) filled,
   QR-factored, R22 into rows e ns.. of S (big_rows x ns); the relaxation
   sums, the data norm and the point count updated; phc/phv: the basis per
   frequency, computed on first use */
static gw_status vf_reloc_rows(const gwi_vf_in *in, size_t e, size_t n, size_t ne,
                               const double complex *pole, double complex *phc, unsigned char *phv,
                               double *M, size_t mroom, double *S, size_t big_rows, double *relax,
                               double *hnorm2, size_t *npts)
{
    size_t ns = n + 1;
    size_t mpts = vf_npts(in, e);
    size_t rows = 2 * mpts, n1 = n + ne, ncol = n1 + ns;
    if (rows < ncol || rows * ncol > mroom)
        return GW_ESIZE;
    size_t t = 0;
    for (size_t q = 0; q < in->nw; ++q) {
        if (!in->keep[e][q])
            continue;
        double w = in->omega[q], wr, wi;
        vf_weights(in, e, w, &wr, &wi);
        double complex h = vf_data(in, e, q);
        if (!phv[q]) {
            vf_basis(n, pole, w, phc + q * n);
            phv[q] = 1;
        }
        const double complex *phi = phc + q * n;
        for (size_t c = 0; c < n; ++c) {
            M[t + c * rows] = wr * creal(phi[c]);
            M[mpts + t + c * rows] = wi * cimag(phi[c]);
            double complex hp = h * phi[c];
            M[t + (n1 + c) * rows] = -wr * creal(hp);
            M[mpts + t + (n1 + c) * rows] = -wi * cimag(hp);
            relax[c] += creal(phi[c]);
        }
        if (ne) {
            M[t + n * rows] = 0.0;
            M[mpts + t + n * rows] = wi * w;
        }
        M[t + (n1 + n) * rows] = -wr * creal(h);
        M[mpts + t + (n1 + n) * rows] = -wi * cimag(h);
        *hnorm2 += wr * wr * creal(h) * creal(h) + wi * wi * cimag(h) * cimag(h);
        relax[n] += 1.0;
        (*npts)++;
        t++;
    }
    double tau[2 * GW_MAX_RAD_ORDER + 2];
    /* columns of the element's residues equilibrated (does not change
       the projection that R22 represents) */
    for (size_t c = 0; c < ncol; ++c) {
        double s = 0.0;
        for (size_t r = 0; r < rows; ++r)
            s += M[r + c * rows] * M[r + c * rows];
        s = sqrt(s);
        if (c < n1 && s > 0.0)
            for (size_t r = 0; r < rows; ++r)
                M[r + c * rows] /= s;
    }
    lapack_int info = LAPACKE_dgeqrf(LAPACK_COL_MAJOR, (lapack_int)rows, (lapack_int)ncol, M,
                                     (lapack_int)rows, tau);
    if (info != 0)
        return GW_ESING;
    for (size_t c = 0; c < ns; ++c)
        for (size_t r = 0; r <= c; ++r)
            S[e * ns + r + c * big_rows] = M[(n1 + r) + (n1 + c) * rows];
    return GW_OK;
}

/* One pole relocation: new poles from the zeros of sigma. */
static gw_status vf_relocate(const gwi_vf_in *in, size_t n, double complex *pole, double *work,
                             size_t lwork, double complex *phc, unsigned char *phv)
{
    size_t ne = in->known ? 0 : 1;
    size_t ns = n + 1;
    size_t big_rows = in->ne * ns + 1;
    double *S = work;                     /* big_rows x ns */
    double *rhs = S + big_rows * ns;      /* big_rows */
    double *S2 = rhs + big_rows;          /* copy of S for the non-relaxed retry */
    double *M = S2 + big_rows * ns;       /* rows x ncol of one element */
    double relax[GW_MAX_RAD_ORDER + 1] = {0};
    double hnorm2 = 0.0;
    size_t npts = 0;
    memset(S, 0, sizeof(double) * big_rows * ns);
    memset(rhs, 0, sizeof(double) * big_rows);
    /* the basis at each frequency, computed once for all elements (phc:
       nw x n, phv: nw flags, the caller's) */
    memset(phv, 0, in->nw + 1);
    gw_status st = GW_OK;
    size_t mroom = (size_t)(M - work) <= lwork ? lwork - (size_t)(M - work) : 0;
    for (size_t e = 0; e < in->ne && st == GW_OK; ++e)
        st = vf_reloc_rows(in, e, n, ne, pole, phc, phv, M, mroom, S, big_rows, relax, &hnorm2, &npts);
    GWI_TRY(st);

    if (npts == 0)
        return GW_ESIZE;
    /* relaxation: Re sum_q sigma(jw_q) = npts, weighted like the data */
    double sc = sqrt(hnorm2) / (double)npts;
    size_t rr = in->ne * ns;
    for (size_t c = 0; c < ns; ++c)
        S[rr + c * big_rows] = sc * relax[c];
    rhs[rr] = sc * (double)npts;
    /* equilibrate and solve (QR, dgels) */
    double x[GW_MAX_RAD_ORDER + 1] = {0};
    memcpy(S2, S, sizeof(double) * big_rows * ns);
    if (vf_lstsq(big_rows, ns, S, rhs, x) != GW_OK)
        return GW_ESING;
    if (!(fabs(x[n]) > VF_DTOL)) {
        /* non-relaxed: d~ = 1, R22 [c~] = -R22 [col n] */
        size_t rows = in->ne * ns;
        double *T = S;
        for (size_t c = 0; c < n; ++c)
            for (size_t r = 0; r < rows; ++r)
                T[r + c * rows] = S2[r + c * big_rows];
        for (size_t r = 0; r < rows; ++r)
            rhs[r] = -S2[r + n * big_rows];
        if (vf_lstsq(rows, n, T, rhs, x) != GW_OK)
            return GW_ESING;
        x[n] = 1.0;
    }
    for (size_t c = 0; c <= n; ++c)
        if (!isfinite(x[c]))
            return GW_ESING;
    /* zeros of sigma: eig(Lambda - b c~^T / d~) */
    double Z[GW_MAX_RAD_ORDER * GW_MAX_RAD_ORDER];
    double bv[GW_MAX_RAD_ORDER];
    memset(Z, 0, sizeof(double) * n * n);
    size_t m = 0;
    while (m < n) {
        if (cimag(pole[m]) == 0.0) {
            Z[m + m * n] = creal(pole[m]);
            bv[m] = 1.0;
            m += 1;
        } else {
            double a = creal(pole[m]), b = cimag(pole[m]);
            Z[m + m * n] = a;
            Z[m + (m + 1) * n] = b;
            Z[(m + 1) + m * n] = -b;
            Z[(m + 1) + (m + 1) * n] = a;
            bv[m] = 2.0;
            bv[m + 1] = 0.0;
            m += 2;
        }
    }
    for (size_t r = 0; r < n; ++r)
        for (size_t c = 0; c < n; ++c)
            Z[r + c * n] -= bv[r] * x[c] / x[n];
    return vf_eig_poles(n, Z, pole);
}

/* Residues (and A_inf when estimated) of element e for fixed poles:
   weighted LS with K_e(0) = 0 (dgglse), columns equilibrated; rcond of the
   equilibrated LS matrix into *rcond. */
static gw_status vf_residues_once(const gwi_vf_in *in, size_t e, size_t n,
                                  const double complex *pole, const double *lw,
                                  double complex *res, double *ainf, double *rcond, double *work,
                                  size_t lwork)
{
    size_t ne = in->known ? 0 : 1, ncol = n + ne;
    size_t mpts = vf_npts(in, e);
    size_t rows = 2 * mpts;
    if (rows < ncol || 2 * rows * ncol + rows > lwork)
        return GW_ESIZE;
    double *M = work, *Mc = M + rows * ncol, *r = Mc + rows * ncol;
    double complex phi[GW_MAX_RAD_ORDER];
    size_t t = 0;
    for (size_t q = 0; q < in->nw; ++q) {
        if (!in->keep[e][q])
            continue;
        double w = in->omega[q], wr, wi;
        vf_weights(in, e, w, &wr, &wi);
        if (lw) {
            wr *= sqrt(lw[t]);
            wi *= sqrt(lw[t]);
        }
        double complex h = vf_data(in, e, q);
        vf_basis(n, pole, w, phi);
        for (size_t c = 0; c < n; ++c) {
            M[t + c * rows] = wr * creal(phi[c]);
            M[mpts + t + c * rows] = wi * cimag(phi[c]);
        }
        if (ne) {
            M[t + n * rows] = 0.0;
            M[mpts + t + n * rows] = wi * w;
        }
        r[t] = wr * creal(h);
        r[mpts + t] = wi * cimag(h);
        t++;
    }
    /* equality rows over the real basis (column-major, ncon x ncol):
       K(0) = -sum r/p = 0; with in->tail & 1, Re K w^2 -> the data's B w^2
       at the top of the band (-sum Re(r p) = mean of B w^2 over the last 3
       points); with in->tail & 2, Re K / w^2 -> the data's B / w^2 at the
       bottom (sum Re(r / p^3) = mean over the first 3 points) */
    size_t ncon = 1 + ((in->tail & 1) ? 1 : 0) + ((in->tail & 2) ? 1 : 0);
    if (ncol < ncon || ncol > rows + ncon)
        return GW_ESIZE;
    double C[3 * (GW_MAX_RAD_ORDER + 1)] = {0}, dv[3] = {0};
    {
        double t_inf = 0.0, t_0 = 0.0;
        size_t c1 = 0, c0 = 0;
        for (size_t q = in->nw; q-- > 0 && c1 < 3;)
            if (in->keep[e][q]) {
                t_inf += in->B[e][q] * in->omega[q] * in->omega[q];
                c1++;
            }
        for (size_t q = 0; q < in->nw && c0 < 3; ++q)
            if (in->keep[e][q]) {
                t_0 += in->B[e][q] / (in->omega[q] * in->omega[q]);
                c0++;
            }
        t_inf /= (double)(c1 ? c1 : 1);
        t_0 /= (double)(c0 ? c0 : 1);
        size_t kr = 0;
        for (int kind = 0; kind < 3; ++kind) {
            if ((kind == 1 && !(in->tail & 1)) || (kind == 2 && !(in->tail & 2)))
                continue;
            size_t m = 0;
            while (m < n) {
                double complex h0, h1 = 0.0;
                double complex p0 = pole[m];
                h0 = kind == 0 ? 1.0 / p0 : kind == 1 ? p0 : 1.0 / (p0 * p0 * p0);
                if (cimag(p0) == 0.0) {
                    C[kr + m * ncon] = creal(h0);
                    m += 1;
                } else {
                    double complex p1 = pole[m + 1];
                    h1 = kind == 0 ? 1.0 / p1 : kind == 1 ? p1 : 1.0 / (p1 * p1 * p1);
                    C[kr + m * ncon] = creal(h0) + creal(h1);
                    C[kr + (m + 1) * ncon] = -cimag(h0) + cimag(h1);
                    m += 2;
                }
            }
            dv[kr] = kind == 0 ? 0.0 : kind == 1 ? -t_inf : t_0;
            kr++;
        }
    }
    double cs[GW_MAX_RAD_ORDER + 1], y[GW_MAX_RAD_ORDER + 1];
    vf_equilibrate(rows, ncol, M, cs);
    for (size_t c = 0; c < ncol; ++c)
        for (size_t k2 = 0; k2 < ncon; ++k2)
            C[k2 + c * ncon] *= cs[c];
    for (size_t k2 = 0; k2 < ncon; ++k2) {
        double s = 0.0;
        for (size_t c = 0; c < ncol; ++c)
            s += C[k2 + c * ncon] * C[k2 + c * ncon];
        s = sqrt(s);
        if (s > 0.0) {
            for (size_t c = 0; c < ncol; ++c)
                C[k2 + c * ncon] /= s;
            dv[k2] /= s;
        }
    }
    /* condition of the equilibrated LS matrix (QR + dtrcon on a copy) */
    memcpy(Mc, M, sizeof(double) * rows * ncol);
    double tau[GW_MAX_RAD_ORDER + 1];
    lapack_int info = LAPACKE_dgeqrf(LAPACK_COL_MAJOR, (lapack_int)rows, (lapack_int)ncol, Mc,
                                     (lapack_int)rows, tau);
    double rc = 0.0;
    if (info == 0 &&
        LAPACKE_dtrcon(LAPACK_COL_MAJOR, '1', 'U', 'N', (lapack_int)ncol, Mc, (lapack_int)rows, &rc) != 0)
        rc = 0.0;
    if (info != 0)
        return GW_ESING;
    *rcond = rc;
    double Cs[3 * (GW_MAX_RAD_ORDER + 1)], ds[3];
    memcpy(Cs, C, sizeof(double) * ncon * ncol);
    memcpy(ds, dv, sizeof(double) * ncon);
    info = LAPACKE_dgglse(LAPACK_COL_MAJOR, (lapack_int)rows, (lapack_int)ncol, (lapack_int)ncon, M,
                          (lapack_int)rows, C, (lapack_int)ncon, r, dv, y);
    if (info != 0)
        return GW_ESING;
    /* one refinement of the equality rows (minimum-norm correction): with
       poorly scaled weights dgglse meets them only to ~1e-9 relative */
    {
        double Cw[3 * (GW_MAX_RAD_ORDER + 1)], bz[GW_MAX_RAD_ORDER + 1] = {0};
        memcpy(Cw, Cs, sizeof(double) * ncon * ncol);
        for (size_t k2 = 0; k2 < ncon; ++k2) {
            double v = ds[k2];
            for (size_t c = 0; c < ncol; ++c)
                v -= Cs[k2 + c * ncon] * y[c];
            bz[k2] = v;
        }
        if (LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', (lapack_int)ncon, (lapack_int)ncol, 1, Cw,
                          (lapack_int)ncon, bz, (lapack_int)ncol) == 0)
            for (size_t c = 0; c < ncol; ++c)
                if (isfinite(bz[c]))
                    y[c] += bz[c];
    }
    double th[GW_MAX_RAD_ORDER + 1];
    for (size_t c = 0; c < ncol; ++c) {
        th[c] = y[c] * cs[c];
        if (!isfinite(th[c]))
            return GW_ESING;
    }
    vf_theta_to_res(n, pole, th, res);
    *ainf = ne ? th[n] : in->ainf[e];
    return GW_OK;
}

/* Residues of element e for fixed poles (vf_residues_once); with
   in->lawson, that many Lawson steps towards the minimax fit: each point's
   weight times its error |K - K_data| (normalised to mean 1, floored at
   1e-6), the LS refitted (Lawson 1961; for fixed poles the fit is linear,
   so the weighted LS converges to the Chebyshev fit). lw: m points of work
   after the LS's. */
static gw_status vf_residues(const gwi_vf_in *in, size_t e, size_t n, const double complex *pole,
                             double complex *res, double *ainf, double *rcond, double *work,
                             size_t lwork)
{
    int nlaw = in->lawson > 0 ? in->lawson : 0;
    if (nlaw == 0)
        return vf_residues_once(in, e, n, pole, NULL, res, ainf, rcond, work, lwork);
    size_t mpts = vf_npts(in, e);
    if (mpts == 0 || mpts > lwork)
        return GW_ESIZE;
    double *lw = work + (lwork - mpts);
    for (size_t q = 0; q < mpts; ++q)
        lw[q] = 1.0;
    gw_status st = GW_OK;
    for (int law = 0; law <= nlaw; ++law) {
        st = vf_residues_once(in, e, n, pole, lw, res, ainf, rcond, work, lwork - mpts);
        if (st != GW_OK || law == nlaw)
            break;
        double sum = 0.0;
        size_t t = 0;
        for (size_t q = 0; q < in->nw; ++q) {
            if (!in->keep[e][q])
                continue;
            double w = in->omega[q];
            double complex k = vf_model(n, pole, res, w);
            double complex kd = in->B[e][q] + I * w * (in->A[e][q] - *ainf);
            lw[t] *= cabs(k - kd);
            sum += lw[t];
            t++;
        }
        if (!(sum > 0.0) || !isfinite(sum))
            break;
        for (size_t q = 0; q < mpts; ++q)
            lw[q] = fmax(lw[q] * (double)mpts / sum, 1e-6);
    }
    return st;
}

/* R^2 of A and B of element e (kv: the model at each of its points) */
static void vf_r2(const gwi_vf_in *in, size_t e, const double complex *kv, double ainf, double *r2a,
                  double *r2b)
{
    double ma = 0.0, mb = 0.0, ea = 0.0, eb = 0.0, sa = 0.0, sb = 0.0;
    size_t m = 0;
    for (size_t q = 0; q < in->nw; ++q)
        if (in->keep[e][q]) {
            ma += in->A[e][q];
            mb += in->B[e][q];
            m++;
        }
    ma /= (double)m;
    mb /= (double)m;
    for (size_t q = 0; q < in->nw; ++q) {
        if (!in->keep[e][q])
            continue;
        double w = in->omega[q];
        double complex k = kv[q];
        double am = ainf + cimag(k) / w, bm = creal(k);
        ea += (in->A[e][q] - am) * (in->A[e][q] - am);
        eb += (in->B[e][q] - bm) * (in->B[e][q] - bm);
        sa += (in->A[e][q] - ma) * (in->A[e][q] - ma);
        sb += (in->B[e][q] - mb) * (in->B[e][q] - mb);
    }
    *r2a = sa > 0.0 ? 1.0 - ea / sa : NAN;
    *r2b = sb > 0.0 ? 1.0 - eb / sb : NAN;
}

/* residues, A_inf and R^2 of every element for the poles into o (the
   model at each point evaluated once for the R^2 and the error) */
static gw_status vf_eval_poles(const gwi_vf_in *in, size_t n, const double complex *pole,
                               gwi_vf_out *o, double *work, size_t lwork)
{
    o->n = n;
    memcpy(o->pole, pole, sizeof(double complex) * n);
    o->rcond_min = INFINITY;
    o->r2_min = INFINITY;
    o->r2w_min = INFINITY;
    double complex *kv = malloc(sizeof(double complex) * (in->nw + 1));
    gw_status st = kv ? GW_OK : GW_ENOMEM;
    double err = 0.0;
    for (size_t e = 0; e < in->ne && st == GW_OK; ++e) {
        double rc = 0.0;
        st = vf_residues(in, e, n, pole, o->res[e], &o->ainf[e], &rc, work, lwork);
        if (st != GW_OK)
            break;
        o->rcond_min = fmin(o->rcond_min, rc);
        for (size_t q = 0; q < in->nw; ++q)
            if (in->keep[e][q])
                kv[q] = vf_model(n, pole, o->res[e], in->omega[q]);
        vf_r2(in, e, kv, o->ainf[e], &o->r2a[e], &o->r2b[e]);
        double r2 = fmin(o->r2a[e], o->r2b[e]);
        o->r2_min = fmin(o->r2_min, isnan(r2) ? -INFINITY : r2);
        double we = vf_wt(in, e);
        o->r2w_min = fmin(o->r2w_min, isnan(r2) ? -INFINITY : we == 1.0 ? r2 : 1.0 - we * we * (1.0 - r2));
        for (size_t q = 0; q < in->nw; ++q) {
            if (!in->keep[e][q])
                continue;
            double w = in->omega[q];
            double complex kd = in->B[e][q] + I * w * (in->A[e][q] - o->ainf[e]);
            err = fmax(err, (we == 1.0 ? 1.0 : we) * cabs(kv[q] - kd) / in->scale[e]);
        }
    }
    free(kv);
    o->err_max = st == GW_OK ? err : 0.0;
    return st;
}

/* better pole set of an order: R^2 weighting by the minimum R^2, uniform-K
   weighting by the largest |K - K_data| / max|K| (the measure it fits) */
static int vf_better(const gwi_vf_in *in, const gwi_vf_out *a, const gwi_vf_out *b)
{
    return in->kmode ? a->err_max < b->err_max : a->r2w_min > b->r2w_min;
}

/* Fit of one order n from the starting poles; result into o: the poles of
   the last relocation (converged, or after the iteration limit), or with
   in->best_iter those of the iteration with the best fit (vf_better): on
   noisy data the relocation does not settle (the poles wander between
   nearby sets from one iteration to the next). */
static gw_status vf_order(const gwi_vf_in *in, size_t n, double wlo, double whi, gwi_vf_out *o,
                          gwi_vf_out *tmp, double *work, size_t lwork, double complex *phc,
                          unsigned char *phv)
{
    double complex pole[GW_MAX_RAD_ORDER], prev[GW_MAX_RAD_ORDER];
    vf_start(n, wlo, whi, in->start_lin, pole);
    gw_status st = GW_OK;
    int it = 0, have = 0;
    int itmax = in->iter_max > 0 ? in->iter_max : VF_ITER_MAX;
    for (it = 0; it < itmax; ++it) {
        memcpy(prev, pole, sizeof(double complex) * n);
        st = vf_relocate(in, n, pole, work, lwork, phc, phv);
        if (st != GW_OK)
            break;
        gw_status se = GW_OK;
        if (in->best_iter || it + 1 == itmax)
            se = vf_eval_poles(in, n, pole, tmp, work, lwork);
        if (se == GW_ENOMEM)
            return se; /* not a worse pole set: the fit cannot be made as documented */
        if ((in->best_iter || it + 1 == itmax) && se == GW_OK && (!have || vf_better(in, tmp, o))) {
            *o = *tmp;
            o->iterations = it + 1;
            have = 1;
        }
        /* convergence: every pole moved less than the tolerance (pole sets
           in the same order: real first, then pairs, as eig returns them) */
        double dmax = 0.0;
        for (size_t k = 0; k < n; ++k) {
            double best = INFINITY;
            for (size_t l = 0; l < n; ++l)
                best = fmin(best, cabs(pole[k] - prev[l]) / cabs(pole[k]));
            dmax = fmax(dmax, best);
        }
        if (dmax < VF_ITER_TOL) {
            if (!in->best_iter) {
                se = vf_eval_poles(in, n, pole, o, work, lwork);
                if (se == GW_ENOMEM)
                    return se;
                if (se == GW_OK) {
                    o->iterations = it + 1;
                    have = 1;
                }
            }
            break;
        }
    }
    if (st == GW_ENOMEM)
        return st; /* a relocation ran out of memory: no fallback to other poles */
    if (!have && !in->best_iter && st != GW_OK && it > 0) {
        /* the last relocation failed: the poles of the one before */
        gw_status se = vf_eval_poles(in, n, prev, o, work, lwork);
        if (se == GW_ENOMEM)
            return se;
        if (se == GW_OK) {
            o->iterations = it;
            have = 1;
        }
    }
    if (have)
        return GW_OK;
    return st != GW_OK ? st : GW_ESING;
}

gw_status gwi_vf_fit(const gwi_vf_in *in, const gw_radfit_params *p, double r2_target,
                     gwi_vf_out *out, gwi_vf_out *out_law)
{
    if (!in || !p || !out || in->ne < 1 || in->ne > 21 || in->nw < 1 || (out_law && in->lawson < 1))
        return GW_EINVAL;
    double wlo = INFINITY, whi = 0.0;
    size_t mmin = (size_t)-1;
    for (size_t e = 0; e < in->ne; ++e) {
        size_t m = 0;
        if (!(in->sst_a[e] > 0.0) || !(in->sst_b[e] > 0.0))
            return GW_ESING;
        for (size_t q = 0; q < in->nw; ++q)
            if (in->keep[e][q]) {
                wlo = fmin(wlo, in->omega[q]);
                whi = fmax(whi, in->omega[q]);
                m++;
            }
        mmin = m < mmin ? m : mmin;
    }
    if (mmin == 0 || !(whi > wlo))
        return GW_ESIZE;
    size_t nmin = (size_t)(p->order_min < 2 ? 2 : p->order_min), nmax = (size_t)p->order_max;
    /* 2 m rows >= 2 n + 2 (+1) columns in the relocation */
    while (nmax >= nmin && 2 * mmin < 2 * nmax + 3)
        nmax--;
    if (nmax < nmin)
        return GW_ESIZE;
    size_t ns = nmax + 1;
    size_t lwork = 2 * (in->ne * ns + 1) * ns + (in->ne * ns + 1) + 2 * in->nw * (2 * nmax + 2) +
                   2 * (2 * in->nw) * (nmax + 1) + 3 * in->nw + 64;
    double *work = malloc(sizeof(double) * lwork);
    gwi_vf_out *cur = malloc(sizeof(*cur));
    gwi_vf_out *tmp = malloc(sizeof(*tmp));
    gwi_vf_in *inp = malloc(sizeof(*inp)); /* the plain fit's options (no Lawson) */
    /* the relocations' basis buffers (vf_relocate), once per fit */
    double complex *phc = malloc(sizeof(double complex) * (in->nw * nmax + 1));
    unsigned char *phv = malloc(in->nw + 1);
    if (!work || !cur || !tmp || !inp || !phc || !phv) {
        free(phc);
        free(phv);
        free(work);
        free(cur);
        free(tmp);
        free(inp);
        return GW_ENOMEM;
    }
    *inp = *in;
    inp->lawson = 0;
    gw_status st = GW_OK;
    int have = 0, have_law = 0, done = 0, done_law = out_law == NULL || !in->lawson_order;
    for (size_t n = nmin; n <= nmax && !(done && done_law); ++n) {
        st = vf_order(inp, n, wlo, whi, cur, tmp, work, lwork, phc, phv);
        if (st == GW_ESING || st == GW_ESIZE) {
            gwi_radfit_log(p, st, "mimo vecfit: order %zu failed (%s)", n, gw_strerror(st));
            st = GW_OK;
            continue;
        }
        if (st != GW_OK)
            break;
        cur->accepted = cur->r2w_min >= r2_target;
        gwi_radfit_log(p, GW_OK,
                       "mimo vecfit: order %zu, %d relocations, min R2 over the group %.6f, "
                       "rcond of the residue LS %.2g",
                       n, cur->iterations, cur->r2_min, cur->rcond_min);
        if (!done_law && in->lawson_order && cur->r2w_min >= p->r2_min) {
            /* the same poles, the residues refitted towards the minimax fit
               (Lawson); its own order choice by the same R^2 rule. Skipped
               where the LS fit is below r2_min: the Lawson residues lower
               R^2, and a Lawson fit below r2_min is no candidate */
            *tmp = *cur;
            gw_status sl = vf_eval_poles(in, n, cur->pole, tmp, work, lwork);
            if (sl == GW_ENOMEM) {
                st = sl;
                break;
            }
            if (sl == GW_OK) {
                tmp->iterations = cur->iterations;
                tmp->accepted = tmp->r2w_min >= r2_target;
                gwi_radfit_log(p, GW_OK,
                               "mimo vecfit: order %zu with Lawson residues, min R2 %.6f, "
                               "largest error %.4g", n, tmp->r2_min, tmp->err_max);
                if (!have_law || tmp->r2w_min > out_law->r2w_min || tmp->accepted) {
                    *out_law = *tmp;
                    have_law = 1;
                }
                done_law = tmp->accepted;
            }
        }
        if (!done) {
            if (!have || cur->r2w_min > out->r2w_min || cur->accepted) {
                *out = *cur;
                have = 1;
            }
            done = cur->accepted;
        }
    }
    if (st == GW_OK && have && out_law && !in->lawson_order) {
        /* the Lawson residues for the LS fit's poles (same order) */
        *out_law = *out;
        gw_status sl = vf_eval_poles(in, out->n, out->pole, out_law, work, lwork);
        if (sl == GW_ENOMEM)
            st = sl;
        else if (sl == GW_OK) {
            out_law->iterations = out->iterations;
            out_law->accepted = out_law->r2w_min >= r2_target;
            have_law = 1;
            gwi_radfit_log(p, GW_OK, "mimo vecfit: order %zu with Lawson residues, min R2 %.6f, "
                           "largest error %.4g", out->n, out_law->r2_min, out_law->err_max);
        }
    }
    free(phc);
    free(phv);
    free(work);
    free(cur);
    free(tmp);
    free(inp);
    if (st != GW_OK)
        return st;
    if (!have)
        return GW_ESING;
    if (out_law && !have_law)
        out_law->n = 0; /* no Lawson fit */
    if (out->rcond_min < 1e-13)
        gwi_radfit_log(p, GW_OK, "mimo vecfit: WARNING residue LS ill-conditioned (rcond %.2g)",
                       out->rcond_min);
    return GW_OK;
}
