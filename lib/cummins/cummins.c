/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Hull pitch model (Cummins equation with a state-space radiation model):
 * parameter defaults and validation, the radiation kernel K(jw) of a state
 * space and the hull's linear frequency response. Block-diagonal (modal)
 * state spaces are evaluated block by block in closed form; any other A is
 * handled by complex Gaussian elimination with partial pivoting on the stack
 * (no heap, no I/O).
 */
#include <string.h>

#include "common/error_private.h"
#include "common/gw_internal.h"
#include "common/reason_private.h"
#include "cummins/cummins_internal.h"

gw_status gw_hull_params_init(gw_hull_params *p)
{
    if (!p) return GW_EINVAL;
    memset(p, 0, sizeof *p);
    p->struct_size = sizeof *p;
    return GW_OK;
}

/* The radiation model's checks; fields relative to "hull" (the model is hull.radiation). */
static gw_status radiation_check(const gw_radiation *r, gw_reason *why)
{
    size_t n, i;
    n = r->order;
    if (n > GW_MAX_RAD_ORDER) return GWI_WHY(why, GW_EINVAL, "hull.radiation.order", "must be <= GW_MAX_RAD_ORDER");
    for (i = 0; i < n * n; ++i)
        if (!GWI_FINITE(r->a[i])) return GWI_WHY(why, GW_ENONFINITE, "hull.radiation.a", "must be finite");
    for (i = 0; i < n; ++i) {
        if (!GWI_FINITE(r->b[i])) return GWI_WHY(why, GW_ENONFINITE, "hull.radiation.b", "must be finite");
        if (!GWI_FINITE(r->c[i])) return GWI_WHY(why, GW_ENONFINITE, "hull.radiation.c", "must be finite");
    }
    return GW_OK;
}

gw_status gwi_radiation_check(const gw_radiation *r)
{
    if (!r) return GW_EINVAL;
    return radiation_check(r, NULL);
}

void gwi_radiation_blocks(const gw_radiation *r, gwi_rad_blocks *out)
{
    size_t n = r->order, i, row, col;
    unsigned char blk[GW_MAX_RAD_ORDER];
    memset(out, 0, sizeof *out);
    out->modal = 1;
    i = 0;
    while (i < n) {
        size_t sz = 1;
        if (i + 1 < n && (r->a[i * n + i + 1] != GWI_R(0.0) || r->a[(i + 1) * n + i] != GWI_R(0.0)))
            sz = 2;
        out->start[out->nblocks] = (unsigned char)i;
        out->size[out->nblocks] = (unsigned char)sz;
        blk[i] = (unsigned char)out->nblocks;
        if (sz == 2) blk[i + 1] = (unsigned char)out->nblocks;
        out->nblocks++;
        i += sz;
    }
    for (row = 0; row < n; ++row)
        for (col = 0; col < n; ++col)
            if (blk[row] != blk[col] && r->a[row * n + col] != GWI_R(0.0)) {
                out->modal = 0;
                return;
            }
}

#define HULL_REALS(X, A) X(A, inertia, 0) X(A, a_inf, 0) X(A, restoring, 0) X(A, linear_damping, 0)
GWI_REAL_FIELDS(hull_reals, gw_hull_params, "hull.", HULL_REALS);
_Static_assert(offsetof(gw_hull_params, radiation) <= 256, "gwi_real_fields offsets");

/* Non-finite first, then ranges, then the radiation model (the plain
 * check's statuses); fields relative to the argument "hull". */
static gw_status hull_validate(const gw_hull_params *p, gw_reason *why)
{
    GWI_TRY(gwi_check_reals(p, &hull_reals, why));
    if (!(p->inertia > GWI_R(0.0))) return GWI_WHY(why, GW_EINVAL, "hull.inertia", "must be > 0");
    if (p->a_inf < GWI_R(0.0)) return GWI_WHY(why, GW_EINVAL, "hull.a_inf", "must be >= 0");
    if (p->linear_damping < GWI_R(0.0)) return GWI_WHY(why, GW_EINVAL, "hull.linear_damping", "must be >= 0");
    return radiation_check(&p->radiation, why);
}

/* The caller's set validated where it is, without a copy: gw_hull_params
 * has one accepted layout, the current one (gwi_struct_in with
 * GWI_LAYOUT_SAME: struct_size must be sizeof(gw_hull_params)), so a copy
 * would hold the caller's bits. For a caller that must not put 1.2 KB
 * (float) of radiation model on its stack (gw_control_init_static and
 * _check_reason, the hull checks below). */
gw_status gwi_hull_params_check_why(const gw_hull_params *src, gw_reason *why)
{
    gwi_why_clear(why);
    if (!src) return GWI_WHY(why, GW_EINVAL, "hull", "must not be NULL");
    if (src->struct_size != sizeof *src)
        return GWI_WHY(why, GW_EINVAL, "hull.struct_size", "must be sizeof(gw_hull_params) (set by gw_hull_params_init)");
    return hull_validate(src, why);
}

/* Copy of the caller's set (its one accepted layout), validated; dst is not
 * written on failure. */
gw_status gwi_hull_params_in(gw_hull_params *dst, const gw_hull_params *src)
{
    GWI_TRY(gwi_hull_params_check_why(src, NULL));
    memcpy(dst, src, sizeof *dst);
    return GW_OK;
}

gw_status gw_hull_params_check(const gw_hull_params *p)
{
    return gwi_hull_params_check_why(p, NULL);
}

gw_status gw_hull_params_check_reason(const gw_hull_params *hull, gw_reason *why)
{
    return gwi_hull_params_check_why(hull, why);
}

/* K(jw) of a modal state space, block by block. */
static gw_status kernel_modal(const gw_radiation *r, const gwi_rad_blocks *bl, gw_real w,
                              gw_real *kre, gw_real *kim)
{
    size_t n = r->order, k;
    gw_real sre = GWI_R(0.0), sim = GWI_R(0.0);
    for (k = 0; k < bl->nblocks; ++k) {
        size_t i = bl->start[k];
        if (bl->size[k] == 1) {
            /* c b / (jw - a) = c b (-a - jw) / (a^2 + w^2) */
            gw_real a = r->a[i * n + i];
            gw_real den = a * a + w * w;
            gw_real cb = r->c[i] * r->b[i];
            if (!(den > GWI_R(0.0))) return GW_ESING;
            sre += cb * (-a) / den;
            sim += -cb * w / den;
        } else {
            /* M = jwI - A (2x2), z = M^{-1} b, K = c.z */
            gw_real a11 = r->a[i * n + i], a12 = r->a[i * n + i + 1];
            gw_real a21 = r->a[(i + 1) * n + i], a22 = r->a[(i + 1) * n + i + 1];
            /* det = (jw - a11)(jw - a22) - a12 a21 */
            gw_real dre = -w * w + a11 * a22 - a12 * a21;
            gw_real dim = -w * (a11 + a22);
            gw_real dd = dre * dre + dim * dim;
            gw_real b1 = r->b[i], b2 = r->b[i + 1], c1 = r->c[i], c2 = r->c[i + 1];
            /* adj(M) b: z1 = (jw - a22) b1 + a12 b2, z2 = a21 b1 + (jw - a11) b2 */
            gw_real n1re = -a22 * b1 + a12 * b2, n1im = w * b1;
            gw_real n2re = a21 * b1 - a11 * b2, n2im = w * b2;
            gw_real nre = c1 * n1re + c2 * n2re, nim = c1 * n1im + c2 * n2im;
            if (!(dd > GWI_R(0.0))) return GW_ESING;
            sre += (nre * dre + nim * dim) / dd;
            sim += (nim * dre - nre * dim) / dd;
        }
    }
    *kre = sre;
    *kim = sim;
    return GW_OK;
}

/* *a -= f x (complex: a[0] + j a[1], ...), the elimination's and the back
 * substitution's one update. */
static void csub_mul(gw_real *a, const gw_real *f, const gw_real *x)
{
    a[0] -= f[0] * x[0] - f[1] * x[1];
    a[1] -= f[0] * x[1] + f[1] * x[0];
}

/* *q = a / p (complex), pd = |p|^2. */
static void cdiv_by(gw_real *q, const gw_real *a, const gw_real *p, gw_real pd)
{
    const gw_real re = (a[0] * p[0] + a[1] * p[1]) / pd;
    q[1] = (a[1] * p[0] - a[0] * p[1]) / pd;
    q[0] = re;
}

/* K(jw) for a general A: solve (jwI - A) z = b by complex Gaussian
 * elimination with partial pivoting, on [M | b] with M = jwI - A: row i,
 * column j is m[i][j] (re, im), b is column n (and becomes z). Out of
 * line: its 2.2 KiB elimination matrix (float, GW_MAX_RAD_ORDER) would
 * otherwise sit in gwi_radiation_kernel's frame on every call, modal
 * models and the controller's retuning ticks included (2896 B of stack
 * for gw_control_update instead of 672 B on a Cortex-M4F, the rv_fw
 * review); 76 B of float -Os flash. */
GWI_NOINLINE gw_status kernel_dense(const gw_radiation *r, gw_real w, gw_real *kre, gw_real *kim)
{
    const size_t n = r->order;
    gw_real m[GW_MAX_RAD_ORDER][GW_MAX_RAD_ORDER + 1][2];
    gw_real scale = GWI_R(0.0), sre = GWI_R(0.0), sim = GWI_R(0.0);
    size_t i, j, k;
    for (i = 0; i < n; ++i) {
        for (j = 0; j < n; ++j) {
            m[i][j][0] = -r->a[i * n + j];
            m[i][j][1] = GWI_R(0.0);
            scale = gwi_fmax(scale, gwi_fabs(r->a[i * n + j]));
        }
        m[i][i][1] = w;
        m[i][n][0] = r->b[i];
        m[i][n][1] = GWI_R(0.0);
    }
    scale = gwi_fmax(scale, gwi_fabs(w));
    for (k = 0; k < n; ++k) {
        size_t piv = k;
        gw_real best = gwi_hypot(m[k][k][0], m[k][k][1]), pd;
        for (i = k + 1; i < n; ++i) {
            gw_real a = gwi_hypot(m[i][k][0], m[i][k][1]);
            if (a > best) {
                best = a;
                piv = i;
            }
        }
        if (!(best > scale * GWI_R(1e-13))) return GW_ESING;
        if (piv != k) {
            for (j = 0; j <= n; ++j) {
                gw_real t0 = m[k][j][0], t1 = m[k][j][1];
                m[k][j][0] = m[piv][j][0];
                m[k][j][1] = m[piv][j][1];
                m[piv][j][0] = t0;
                m[piv][j][1] = t1;
            }
        }
        pd = m[k][k][0] * m[k][k][0] + m[k][k][1] * m[k][k][1];
        for (i = k + 1; i < n; ++i) {
            /* f = m(i,k) / pivot; row i -= f row k (b's column too) */
            gw_real f[2];
            cdiv_by(f, m[i][k], m[k][k], pd);
            for (j = k; j <= n; ++j) csub_mul(m[i][j], f, m[k][j]);
        }
    }
    for (k = n; k-- > 0;) {
        gw_real a[2], pd;
        a[0] = m[k][n][0];
        a[1] = m[k][n][1];
        for (j = k + 1; j < n; ++j) csub_mul(a, m[k][j], m[j][n]);
        pd = m[k][k][0] * m[k][k][0] + m[k][k][1] * m[k][k][1];
        cdiv_by(m[k][n], a, m[k][k], pd);
    }
    for (i = 0; i < n; ++i) {
        sre += r->c[i] * m[i][n][0];
        sim += r->c[i] * m[i][n][1];
    }
    *kre = sre;
    *kim = sim;
    return GW_OK;
}

gw_status gwi_radiation_kernel(const gw_radiation *r, const gwi_rad_blocks *bl, gw_real omega,
                               gw_real *re, gw_real *im)
{
    gw_real kre = GWI_R(0.0), kim = GWI_R(0.0);
    if (r->order > 0) {
        GWI_TRY(bl->modal ? kernel_modal(r, bl, omega, &kre, &kim) : kernel_dense(r, omega, &kre, &kim));
        if (!GWI_FINITE(kre) || !GWI_FINITE(kim)) return GW_ESING;
    }
    *re = kre;
    *im = kim;
    return GW_OK;
}

gw_status gwi_hull_impedance(const gw_radiation *r, const gwi_rad_blocks *bl, gw_real mass,
                             gw_real bv, gw_real g, gw_real omega, gw_real *re, gw_real *im)
{
    gw_real kre = GWI_R(0.0), kim = GWI_R(0.0), zr, zi;
    GWI_TRY(gwi_radiation_kernel(r, bl, omega, &kre, &kim));
    /* Z_h = jw m + K(jw) + b_v + G/(jw) */
    zr = kre + bv;
    zi = omega * mass + kim - g / omega;
    if (!GWI_FINITE(zr) || !GWI_FINITE(zi)) return GW_ESING;
    *re = zr;
    *im = zi;
    return GW_OK;
}

gw_status gw_radiation_kernel(const gw_radiation *r, gw_real omega, gw_real *re, gw_real *im)
{
    gwi_rad_blocks bl;
    if (!r || !re || !im) return GW_EINVAL;
    GWI_TRY(gwi_radiation_check(r));
    if (!GWI_FINITE(omega)) return GW_ENONFINITE;
    if (omega < GWI_R(0.0)) return GW_EINVAL;
    if (r->order > 0) gwi_radiation_blocks(r, &bl);
    else bl.modal = 1, bl.nblocks = 0;
    return gwi_radiation_kernel(r, &bl, omega, re, im);
}

gw_status gw_hull_response(const gw_hull_params *p, gw_real omega, gw_real *re, gw_real *im)
{
    gw_real kre, kim, dre, dim, dd;
    gw_hull_params lp;
    if (!re || !im) return GW_EINVAL;
    GWI_TRY(gwi_hull_params_in(&lp, p));
    p = &lp;
    if (!GWI_FINITE(omega)) return GW_ENONFINITE;
    if (!(omega > GWI_R(0.0))) return GW_EINVAL;
    GWI_TRY(gw_radiation_kernel(&p->radiation, omega, &kre, &kim));
    /* D = -w^2 (I + A_inf) + G + jw (K + b_v) */
    dre = -omega * omega * (p->inertia + p->a_inf) + p->restoring - omega * kim;
    dim = omega * (kre + p->linear_damping);
    dd = dre * dre + dim * dim;
    if (!(dd > GWI_R(0.0)) || !GWI_FINITE(dd)) return GW_ESING;
    *re = dre / dd;
    *im = -dim / dd;
    return GW_OK;
}
