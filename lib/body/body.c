/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Six-DOF hull with 1..GW_MAX_UNITS gyro units (docs/body.md, physics.md
 * section 9): hull rotations in the body-frame (Hamel) form, precession
 * and spin by Lagrange, one classical RK4 over the active DOFs, the units'
 * precessions, the FREE spins, the energy integrals and the MIMO radiation
 * states. At each stage the accelerations solve one symmetric positive
 * definite system (the generalised mass matrix, at most 6 + GW_MAX_UNITS
 * unknowns: a FREE spin's absolute rate is conserved and eliminated): the
 * gimbal rows directly, the constant translational block folded in at
 * creation, the remaining rotational system (at most 3 x 3) by its
 * adjugate with one division (solve_acc). Everything lives in one caller- or
 * malloc-provided block; stepping never allocates.
 *
 * The stepping logic (substeps at the end stop, at a saturation switch and
 * for stiff PTO damping, the wave phasors, the NaN stop) is the pitch-only
 * simulator's (lib/sim/sim.c), so that a pitch mask with one unit mounted
 * with identity reproduces gw_sim to rounding.
 */
#include <stdint.h>
#include <string.h>

#include "common/gw_internal.h"
#include "engine/engine.h"
#include "pto/pto_internal.h"
#include <gyrowec/body.h>
#include <gyrowec/body_io.h>
#include "body/body_internal.h"

#define GWI_BODY_MAGIC 0x67774231u /* "gwB1" */
#define GWI_NG_MAX (6 + GW_MAX_UNITS)

/* End stop, damping and saturation substeps: the engine's (engine/engine.h). */

/* Tolerances of the input checks (relative). */
#ifdef GW_USE_FLOAT
#  define GWI_SYM_TOL GWI_R(1e-5)
#  define GWI_ORTH_TOL GWI_R(1e-5)
#else
#  define GWI_SYM_TOL GWI_R(1e-9)
#  define GWI_ORTH_TOL GWI_R(1e-9)
#endif

/* Energy integrals (s->w, integrated by the RK4 with the state but kept
 * apart from it: the stages never read them, so the stage scratch does not
 * hold them): the hull's, then per unit (at least one unit's slots; the
 * totals of the unit terms are sums over the units). */
enum { W_EXC = 0, W_EXT, W_RAD, W_DAMP, W_REST, W_DRAG, W_HULL };
enum { U_PTO = 0, U_MOT, U_STOP, U_FRIC, U_GEN, U_MEL, GWI_UW };
#define GWI_NW_MAX (W_HULL + GWI_UW * GW_MAX_UNITS)

/* A unit: the creation constants first (up to `law`, padding zeroed: the
 * state fingerprint hashes them as bytes), then the PTO law in effect and
 * the inputs set after creation (end stop, losses, commanded torque). */
typedef struct gwi_unit {
    size_t ir;          /* index of its spin state among the FREE ones */
    gw_real R[9];       /* mount, row-major (columns p, q, r in hull axes) */
    gw_real ie, iy, igz, J, izs;  /* I_eps, I + I_gy, I_gz, J, I_gz + J (HELD) or I_gz (FREE) */
    gw_real omega0, H, limit;
    gw_real inv_ie;     /* 1 / I_eps (damping substep rule) */
    int model, spin;
    int free_spin;      /* FULL with FREE spin: its spin state is the absolute rate's deviation */
    int spin_state;     /* FREE spin (any model): carries a spin state */
    gw_pto_law law;     /* the told PTO law (pto.h); free gimbal: zero law */
    size_t nsub;        /* end-stop substeps */
    gw_real stop_k, stop_beta, ext_torque;
    gwi_loss loss;
    /* law source (controller glue): when attached, *eff is the law in effect
     * (evaluated at every RK4 stage) instead of `law`; never saved */
    gwi_law_fn law_fn;
    void *law_user;
    const gw_pto_law *eff;
    int restart;
} gwi_unit;

#define GWI_LAW(un) ((un)->eff ? (un)->eff : &(un)->law)

typedef struct gwi_wcomp {
    gw_real omega, ch, sh, c1, s1, cn, sn;
} gwi_wcomp;

/* Per-unit quantities a right-hand side evaluation can report. */
typedef struct gwi_uaux {
    gw_real T, ts, tm, ceff, moment[3];
    gw_real tf, pfric, pmot, pel, mel;
} gwi_uaux;

struct gw_body_sim {
    unsigned magic;
    const struct gw_body_sim *self; /* == this object: a zeroed, freed or memcpy'd block is detected */
    int heap, stopped, modal;
    unsigned mask;
    size_t na, nu, nfree, nrad, npairs, nwave, ny, nhead, nw;
    size_t ox, ov, oe, orr, oz;
    uint64_t step_count; /* 64-bit: no wrap on a 32-bit target */
    unsigned char act[6];   /* active DOF indices */
    int rot[6];             /* act[i] - 3 for rotational active DOFs, -1 otherwise */
    gw_real dt;
    gw_real g0[36];         /* symmetrised M + A_inf + the constant unit inertias
                               (REDUCED/LINEAR units), na x na */
    gw_real bv[36], cr[36];  /* na x na: B_v, C */
    /* the solve (solve_acc): nt translational then nrot rotational active
     * DOFs; the constant translational block folded in at creation:
     * tinv = M_tt^-1 (nt x nt), kk = M_tt^-1 M_tr (nt x nrot), srr0 = the
     * rotational block without the units' I_eps p p^T, minus M_rt kk */
    size_t nt, nrot;
    gw_real tinv[9], kk[9], srr0[9];
    gw_real fext[6];
    gw_real bq[6];          /* quadratic drag of the active DOFs */
    gw_real inv_md[6];      /* 1 / (M + A_inf)_ii of the active DOFs (drag substep rule) */
    gwi_stats stats;
    gwi_unit *unit;
    gw_real *ra, *rb, *rc;  /* radiation: A (modal blocks or dense), B (nrad x na), C (na x nrad) */
    gwi_wcomp *wave;
    gw_real *wac, *was;     /* nwave x na: amplitude cos(phase), amplitude sin(phase) */
    gw_real *y, *y0, *w, *yt, *yk, *yo, *ys; /* w: the nw energy integrals */
#if GWI_LONG_RUN
    gw_real wlo[GWI_NW_MAX]; /* the compensations of w (engine.h gwi_acc_add) */
#endif
};

#define GWI_UP(x) (((x) + (size_t)(GW_BODY_ALIGN - 1)) & ~(size_t)(GW_BODY_ALIGN - 1))

_Static_assert(sizeof(struct gw_body_sim) <= GW_BODY_FIXED_BYTES, "raise GW_BODY_FIXED_BYTES");
_Static_assert(sizeof(gwi_unit) <= GW_BODY_UNIT_BYTES, "raise GW_BODY_UNIT_BYTES");


/* ------------------------------------------------------------------ */
/* parameters                                                            */

gw_status gw_body_params_init(gw_body_params *p)
{
    if (!p) return GW_EINVAL;
    memset(p, 0, sizeof *p);
    p->struct_size = sizeof *p;
    p->dof_mask = GW_DOF_PITCH;
    p->radiation = NULL;
    return GW_OK;
}

gw_status gw_unit_params_init(gw_unit_params *p)
{
    if (!p) return GW_EINVAL;
    memset(p, 0, sizeof *p);
    p->struct_size = sizeof *p;
    p->gyro = NULL;
    p->pto = NULL;
    p->mount[0] = p->mount[4] = p->mount[8] = GWI_R(1.0);
    return GW_OK;
}

static int all_finite(const gw_real *a, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        if (!GWI_FINITE(a[i])) return 0;
    return 1;
}

static int symmetric(const gw_real *m)
{
    gw_real big = GWI_R(0.0);
    int i, j;
    for (i = 0; i < 36; ++i) big = gwi_fmax(big, gwi_fabs(m[i]));
    for (i = 0; i < 6; ++i)
        for (j = i + 1; j < 6; ++j)
            if (gwi_fabs(m[6 * i + j] - m[6 * j + i]) > GWI_SYM_TOL * big) return 0;
    return 1;
}

/* In-place Cholesky of the n x n lower triangle of a (row stride ld);
 * returns 0 when a is not positive definite (to working precision). */
static int cholesky(gw_real *a, size_t n, size_t ld)
{
    size_t i, j, k;
    for (j = 0; j < n; ++j) {
        gw_real d = a[j * ld + j];
        for (k = 0; k < j; ++k) d -= a[j * ld + k] * a[j * ld + k];
        if (!(d > GWI_R(0.0))) return 0;
        d = gwi_sqrt(d);
        a[j * ld + j] = d;
        for (i = j + 1; i < n; ++i) {
            gw_real t = a[i * ld + j];
            for (k = 0; k < j; ++k) t -= a[i * ld + k] * a[j * ld + k];
            a[i * ld + j] = t / d;
        }
    }
    return 1;
}

static gw_status check_radiation(const gw_radiation_mimo *r)
{
    size_t n;
    if (!r) return GW_OK;
    if (r->struct_size != sizeof(gw_radiation_mimo)) return GW_EINVAL;
    n = r->order;
    if (n > GW_BODY_MAX_RAD_ORDER) return GW_ESIZE;
    if (n == 0) return (r->a || r->b || r->c) ? GW_ESIZE : GW_OK;
    if (!r->a || !r->b || !r->c) return GW_ESIZE;
    if (!all_finite(r->a, n * n) || !all_finite(r->b, 6 * n) || !all_finite(r->c, 6 * n))
        return GW_ENONFINITE;
    return GW_OK;
}

/* The caller's set (any accepted struct_size, v0.2 ABI rules) copied over
 * the defaults; every check below reads the copy. */
static gw_status body_params_in(gw_body_params *d, const gw_body_params *src)
{
    if (!src) return GW_EINVAL;
    (void)gw_body_params_init(d);
    return gwi_struct_in(d, sizeof *d, src, GWI_LAYOUT_SAME(gw_body_params));
}

static gw_status unit_params_in(gw_unit_params *d, const gw_unit_params *src)
{
    if (!src) return GW_EINVAL;
    (void)gw_unit_params_init(d);
    return gwi_struct_in(d, sizeof *d, src, GWI_LAYOUT_SAME(gw_unit_params));
}

gw_status gw_body_params_check(const gw_body_params *p_in)
{
    gw_real m[36], g[36];
    size_t act[6], na = 0, i, j;
    gw_body_params pc;
    const gw_body_params *p = &pc;
    gw_status st = body_params_in(&pc, p_in);
    if (st != GW_OK) return st;
    if (p->dof_mask == 0u || (p->dof_mask & ~GW_DOF_ALL) != 0u) return GW_EINVAL;
    if (!all_finite(p->mass, 36) || !all_finite(p->a_inf, 36) || !all_finite(p->restoring, 36) ||
        !all_finite(p->damping, 36))
        return GW_ENONFINITE;
    st = check_radiation(p->radiation);
    if (st != GW_OK) return st;
    if (!symmetric(p->mass) || !symmetric(p->a_inf)) return GW_EINVAL;
    for (i = 0; i < 36; ++i) m[i] = p->mass[i] + p->a_inf[i];
    for (i = 0; i < 6; ++i)
        if (p->dof_mask & (1u << i)) act[na++] = i;
    /* a body's own mass and inertias are not negative (a negative diagonal
     * hidden by a large added mass is a sign or unit error) */
    for (i = 0; i < na; ++i)
        if (p->mass[7 * act[i]] < GWI_R(0.0)) return GW_EINVAL;
    /* M + A_inf on the active DOFs must be positive definite (the units'
     * inertias only add a positive semidefinite part) */
    for (i = 0; i < na; ++i)
        for (j = 0; j < na; ++j)
            g[i * na + j] = GWI_R(0.5) * (m[6 * act[i] + act[j]] + m[6 * act[j] + act[i]]);
    if (!cholesky(g, na, na)) return GW_EINVAL;
    return GW_OK;
}

gw_status gw_unit_params_check(const gw_unit_params *p_in)
{
    const gw_real *R;
    gw_real det;
    int i, j, k;
    gw_unit_params pc;
    gw_gyro_params gc;
    gw_pto_params tc;
    const gw_unit_params *p = &pc;
    gw_status st = unit_params_in(&pc, p_in);
    if (st != GW_OK) return st;
    if (!p->gyro) return GW_EINVAL;
    st = gwi_gyro_params_in(&gc, p->gyro);
    if (st != GW_OK) return st;
    if (p->pto) {
        st = gwi_pto_params_in(&tc, p->pto);
        if (st != GW_OK) return st;
    }
    R = p->mount;
    if (!all_finite(R, 9)) return GW_ENONFINITE;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            gw_real d = i == j ? GWI_R(-1.0) : GWI_R(0.0);
            for (k = 0; k < 3; ++k) d += R[3 * k + i] * R[3 * k + j];
            if (gwi_fabs(d) > GWI_ORTH_TOL) return GW_EINVAL;
        }
    det = R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) +
          R[2] * (R[3] * R[7] - R[4] * R[6]);
    if (!(det > GWI_R(0.0))) return GW_EINVAL; /* a proper rotation (right-handed frame) */
    return GW_OK;
}

static gw_status check_wave(const gw_body_wave *w)
{
    size_t k;
    if (!w) return GW_OK;
    if (w->struct_size != sizeof(gw_body_wave)) return GW_EINVAL;
    if (w->n > 0 && (!w->omega || !w->amplitude || !w->phase)) return GW_EINVAL;
    if (w->n > (SIZE_MAX / 4) / (19 * sizeof(gw_real))) return GW_ESIZE;
    for (k = 0; k < w->n; ++k) {
        if (!GWI_FINITE(w->omega[k])) return GW_ENONFINITE;
        if (w->omega[k] < GWI_R(0.0)) return GW_EINVAL;
    }
    if (!all_finite(w->amplitude, 6 * w->n) || !all_finite(w->phase, 6 * w->n)) return GW_ENONFINITE;
    return GW_OK;
}

/* 1 if the radiation A is block diagonal with 1x1 / 2x2 blocks; fills
 * start/size (at most n blocks). */
static int rad_blocks(const gw_radiation_mimo *r, unsigned short *start, unsigned char *size,
                      size_t *nblocks)
{
    const size_t n = r->order;
    const gw_real *a = r->a;
    size_t i = 0, nb = 0, row, col;
    while (i < n) {
        size_t bs = 1;
        if (i + 1 < n && (a[i * n + i + 1] != GWI_R(0.0) || a[(i + 1) * n + i] != GWI_R(0.0))) bs = 2;
        start[nb] = (unsigned short)i;
        size[nb] = (unsigned char)bs;
        nb++;
        i += bs;
    }
    /* every entry outside the blocks must be zero */
    for (i = 0; i < nb; ++i)
        for (row = start[i]; row < (size_t)start[i] + size[i]; ++row)
            for (col = 0; col < n; ++col) {
                if (col >= start[i] && col < (size_t)start[i] + size[i]) continue;
                if (a[row * n + col] != GWI_R(0.0)) return 0;
            }
    *nblocks = nb;
    return 1;
}

typedef struct gwi_layout {
    size_t na, nu, nfree, nrad, nwave, ny, nhead, ra_len;
    int modal;
    size_t nw;
    size_t o_unit, o_ra, o_rb, o_rc, o_wave, o_wac, o_was, o_y, o_y0, o_w, o_yt, o_yk, o_yo, o_ys, bytes;
} gwi_layout;

static gw_status check_all(const gw_sim_params *p, const gw_body_params *body,
                           const gw_unit_params *units, size_t nunits, const gw_body_wave *wave,
                           gwi_layout *L)
{
    gw_status st;
    size_t u, i, off;
    gw_sim_params spc;
    st = gwi_sim_params_in(&spc, p);
    if (st != GW_OK) return st;
    p = &spc;
    if (!GWI_FINITE(p->dt)) return GW_ENONFINITE;
    if (!(p->dt > GWI_R(0.0))) return GW_EINVAL;
    st = gw_body_params_check(body);
    if (st != GW_OK) return st;
    if (nunits > GW_MAX_UNITS) return GW_ESIZE;
    if (nunits > 0 && !units) return GW_EINVAL;
    memset(L, 0, sizeof *L);
    for (u = 0; u < nunits; ++u) {
        st = gw_unit_params_check(&units[u]);
        if (st != GW_OK) return st;
        if (units[u].gyro->spin_mode == GW_SPIN_FREE) L->nfree++;
    }
    st = check_wave(wave);
    if (st != GW_OK) return st;
    for (i = 0; i < 6; ++i)
        if (body->dof_mask & (1u << i)) L->na++;
    L->nu = nunits;
    L->nrad = body->radiation ? body->radiation->order : 0;
    L->nwave = wave ? wave->n : 0;
    L->modal = 1;
    L->ra_len = 2 * L->nrad;
    if (L->nrad > 0) {
        unsigned short start[GW_BODY_MAX_RAD_ORDER];
        unsigned char size[GW_BODY_MAX_RAD_ORDER];
        size_t nb;
        L->modal = rad_blocks(body->radiation, start, size, &nb);
        if (!L->modal) L->ra_len = L->nrad * L->nrad;
    }
    L->nhead = 2 * L->na + 2 * L->nu + L->nfree;
    L->ny = L->nhead + L->nrad;
    L->nw = W_HULL + GWI_UW * (L->nu > 1 ? L->nu : 1);
    off = GWI_UP(sizeof(struct gw_body_sim));
    L->o_unit = off;
    off += GWI_UP(L->nu * sizeof(gwi_unit));
    L->o_ra = off;
    off += GWI_UP(L->ra_len * sizeof(gw_real));
    L->o_rb = off;
    off += GWI_UP(L->nrad * L->na * sizeof(gw_real));
    L->o_rc = off;
    off += GWI_UP(L->nrad * L->na * sizeof(gw_real));
    L->o_wave = off;
    off += GWI_UP(L->nwave * sizeof(gwi_wcomp));
    L->o_wac = off;
    off += GWI_UP(L->nwave * L->na * sizeof(gw_real));
    L->o_was = off;
    off += GWI_UP(L->nwave * L->na * sizeof(gw_real));
    L->o_y = off;
    off += GWI_UP(L->ny * sizeof(gw_real));
    L->o_y0 = off;
    off += GWI_UP(L->nhead * sizeof(gw_real));
    L->o_w = off;
    off += GWI_UP(L->nw * sizeof(gw_real));
    L->o_yt = off;
    off += GWI_UP(L->ny * sizeof(gw_real));
    L->o_yk = off;
    off += GWI_UP(L->ny * sizeof(gw_real));
    L->o_yo = off;
    off += GWI_UP(L->ny * sizeof(gw_real));
    L->o_ys = off;
    off += GWI_UP(L->ny * sizeof(gw_real));
    L->bytes = off;
    return GW_OK;
}

gw_status gw_body_sim_workspace_size(const gw_sim_params *p, const gw_body_params *body,
                                     const gw_unit_params *units, size_t nunits,
                                     const gw_body_wave *wave, size_t *bytes)
{
    gwi_layout L;
    gw_status st;
    if (!bytes) return GW_EINVAL;
    st = check_all(p, body, units, nunits, wave, &L);
    if (st != GW_OK) return st;
    *bytes = L.bytes;
    return GW_OK;
}

/* ------------------------------------------------------------------ */
/* right-hand side                                                       */

/* Radiation z' = A z + B v, mu = C z (active DOFs). */
GWI_INLINE void rad_rhs(const gw_body_sim *restrict s, const gw_real *restrict z, const gw_real *restrict v,
                        gw_real *restrict dz, gw_real *restrict mu)
{
    const size_t na = s->na, nr = s->nrad;
    size_t i, j, k;
    if (nr == 0) {
        for (i = 0; i < na; ++i) mu[i] = GWI_R(0.0);
        return;
    }
    if (s->modal) {
        const size_t np = s->npairs;
        for (k = 0; k < np; ++k) {
            const gw_real *a = &s->ra[4 * k];
            const gw_real z1 = z[2 * k], z2 = z[2 * k + 1];
            dz[2 * k] = a[0] * z1 + a[1] * z2;
            dz[2 * k + 1] = a[2] * z1 + a[3] * z2;
        }
        for (k = 2 * np; k < nr; ++k) dz[k] = s->ra[2 * np + k] * z[k];
    } else {
        for (k = 0; k < nr; ++k) {
            gw_real acc = GWI_R(0.0);
            for (j = 0; j < nr; ++j) acc += s->ra[k * nr + j] * z[j];
            dz[k] = acc;
        }
    }
    for (k = 0; k < nr; ++k) {
        const gw_real *b = &s->rb[k * na];
        gw_real acc = dz[k];
        for (i = 0; i < na; ++i) acc += b[i] * v[i];
        dz[k] = acc;
    }
    for (i = 0; i < na; ++i) {
        const gw_real *c = &s->rc[i * nr];
        gw_real acc = GWI_R(0.0);
        for (k = 0; k < nr; ++k) acc += c[k] * z[k];
        mu[i] = acc;
    }
}

/* What one unit's stage evaluation passes from the mass matrix assembly to
 * the spin and moment outputs. */
typedef struct gwi_ustage {
    gw_real c, sn, a, q[3], T, ts, diss, tf, w, ceff;
} gwi_ustage;

/* Unit u at a stage: its PTO law (the one evaluator of lib/pto, plus the
 * commanded torque), end stop (the engine's contact), bearing friction,
 * angular momentum l and q = beta + w x l; adds its rows to G (row na + u,
 * and the FULL model's rotational inertia) and its moments to r. */
GWI_INLINE void unit_rhs(const gw_body_sim *restrict s, size_t u, const gw_real *restrict y,
                         const gw_real *restrict trig, const gw_real *restrict wh, gw_real *restrict S,
                         gw_real *restrict r, gwi_ustage *restrict us, unsigned *restrict sat)
{
    const size_t na = s->na, iu = na + u, nt = s->nt;
    const gwi_unit *un = &s->unit[u];
    const gw_real *R = un->R;
    const gw_real e = y[s->oe + 2 * u], ed = y[s->oe + 2 * u + 1];
    gw_real w1, w2, w3, l1, l2, l3, b1 = GWI_R(0.0), b2, b3, gb, T, ts = GWI_R(0.0), diss = GWI_R(0.0);
    gw_real q1, q2, q3, h1, h2, h3, tf = GWI_R(0.0), ws = un->omega0;
    size_t i, j;
    int clip = 0;
    /* w = R^T w_h */
    w1 = R[0] * wh[0] + R[3] * wh[1] + R[6] * wh[2];
    w2 = R[1] * wh[0] + R[4] * wh[1] + R[7] * wh[2];
    w3 = R[2] * wh[0] + R[5] * wh[1] + R[8] * wh[2];
    T = gwi_pto_law_eval(GWI_LAW(un), e, ed, &us->ceff, &clip) + un->ext_torque;
    if (clip) *sat |= 1u << u;
    gwi_endstop(e, ed, un->limit, un->stop_k, un->stop_beta, &ts, &diss);
    if (un->loss.has_fric) {
        /* bearing friction on the spin axis (relative rate ws) */
        ws = un->spin_state ? un->omega0 + y[s->orr + un->ir] : un->omega0;
        tf = gwi_friction(&un->loss, ws);
    }
    l1 = un->ie * (w1 + ed);
    if (un->model == GW_GYRO_FULL) {
        const gw_real sn = trig[2 * u], c = trig[2 * u + 1];
        const gw_real a = w2 * c + w3 * sn, b = -w2 * sn + w3 * c;
        const gw_real of = un->free_spin ? un->omega0 + y[s->orr + un->ir] + b : un->omega0 + b;
        const gw_real gy = un->iy * a, gz = un->igz * b + un->J * of;
        const gw_real ka = ed * (un->iy * b - gz), kb = ed * (gy - un->izs * a);
        /* hull-axis directions of the gimbal's y and z axes */
        const gw_real al[3] = {c * R[1] + sn * R[2], c * R[4] + sn * R[5], c * R[7] + sn * R[8]};
        const gw_real be[3] = {-sn * R[1] + c * R[2], -sn * R[4] + c * R[5], -sn * R[7] + c * R[8]};
        l2 = c * gy - sn * gz;
        l3 = sn * gy + c * gz;
        b2 = ka * c - kb * sn;
        b3 = ka * sn + kb * c;
        if (un->free_spin && un->loss.has_fric) {
            /* J Of' = T_f along the gimbal's z axis */
            b2 -= sn * tf;
            b3 += c * tf;
        }
        gb = (un->iy - un->igz) * a * b - un->J * of * a;
        us->c = c;
        us->sn = sn;
        us->a = a;
        /* R I~ R^T = I_eps p p^T + I_y' al al^T + I_z* be be^T on the
         * rotational rows; I_eps p p^T cancels in the solve (solve_acc) */
        for (i = nt; i < na; ++i) {
            const int di = s->rot[i];
            for (j = nt; j <= i; ++j) {
                const int dj = s->rot[j];
                S[3 * (i - nt) + (j - nt)] += un->iy * al[di] * al[dj] + un->izs * be[di] * be[dj];
            }
        }
    } else {
        /* REDUCED / LINEAR: H = J spin_speed, except a FREE spin that bearing
         * friction decelerates (H = J phi', as gw_sim) */
        const gw_real Hn = (un->spin_state && un->loss.has_fric) ? un->J * ws : un->H;
        if (un->model == GW_GYRO_REDUCED) {
            const gw_real sn = trig[2 * u], c = trig[2 * u + 1];
            l2 = un->iy * w2 - Hn * sn;
            l3 = un->izs * w3 + Hn * c;
            b2 = -Hn * c * ed;
            b3 = -Hn * sn * ed;
            gb = -Hn * (w2 * c + w3 * sn);
            us->c = c;
            us->sn = sn;
        } else {
            l2 = un->iy * w2 - Hn * e;
            l3 = un->izs * w3 + Hn;
            b2 = -Hn * ed;
            b3 = GWI_R(0.0);
            gb = -Hn * w2;
            us->c = GWI_R(1.0);
            us->sn = GWI_R(0.0);
        }
        us->a = GWI_R(0.0);
    }
    /* q = beta + w x l (unit axes); the hull gets -R (I~ w' + I_eps e1 eps'' + q) */
    q1 = b1 + w2 * l3 - w3 * l2;
    q2 = b2 + w3 * l1 - w1 * l3;
    q3 = b3 + w1 * l2 - w2 * l1;
    h1 = R[0] * q1 + R[1] * q2 + R[2] * q3;
    h2 = R[3] * q1 + R[4] * q2 + R[5] * q3;
    h3 = R[6] * q1 + R[7] * q2 + R[8] * q3;
    for (i = nt; i < na; ++i) {
        const int di = s->rot[i];
        r[i] -= di == 0 ? h1 : di == 1 ? h2 : h3;
    }
    r[iu] = T + ts + gb;
    us->q[0] = q1;
    us->q[1] = q2;
    us->q[2] = q3;
    us->T = T;
    us->ts = ts;
    us->diss = diss;
    us->tf = tf;
    us->w = ws;
}

/* Solve the symmetric positive definite n x n (n <= 3) system S x = z by
 * its adjugate: one division. S full (row stride 3). NaN when S is not
 * positive definite (the NaN guard then stops the step). */
GWI_INLINE void solve_sym3(const gw_real *restrict S, const gw_real *restrict z, gw_real *restrict x, size_t n)
{
    if (n == 3) {
        const gw_real s00 = S[0], s01 = S[3], s02 = S[6], s11 = S[4], s12 = S[7], s22 = S[8];
        const gw_real c00 = s11 * s22 - s12 * s12, c01 = s12 * s02 - s01 * s22, c02 = s01 * s12 - s11 * s02;
        const gw_real c11 = s00 * s22 - s02 * s02, c12 = s01 * s02 - s00 * s12, c22 = s00 * s11 - s01 * s01;
        const gw_real det = s00 * c00 + s01 * c01 + s02 * c02;
        gw_real inv;
        if (!(s00 > GWI_R(0.0)) || !(c22 > GWI_R(0.0)) || !(det > GWI_R(0.0))) {
            x[0] = x[1] = x[2] = (gw_real)NAN;
            return;
        }
        inv = GWI_R(1.0) / det;
        x[0] = (c00 * z[0] + c01 * z[1] + c02 * z[2]) * inv;
        x[1] = (c01 * z[0] + c11 * z[1] + c12 * z[2]) * inv;
        x[2] = (c02 * z[0] + c12 * z[1] + c22 * z[2]) * inv;
    } else if (n == 2) {
        const gw_real s00 = S[0], s01 = S[3], s11 = S[4];
        const gw_real det = s00 * s11 - s01 * s01;
        gw_real inv;
        if (!(s00 > GWI_R(0.0)) || !(det > GWI_R(0.0))) {
            x[0] = x[1] = (gw_real)NAN;
            return;
        }
        inv = GWI_R(1.0) / det;
        x[0] = (s11 * z[0] - s01 * z[1]) * inv;
        x[1] = (s00 * z[1] - s01 * z[0]) * inv;
    } else if (n == 1) {
        x[0] = S[0] > GWI_R(0.0) ? z[0] / S[0] : (gw_real)NAN;
    }
}

/* The accelerations (physics.md section 9) from the hull rows r[0..na)
 * and the unit rows r[na + u] = I_eps (p_u . w_h' + eps_u''), in place.
 * Each gimbal row is solved directly, eps'' = r_u / I_eps - p_u . a_rot,
 * so the units' I_eps p p^T cancels from the hull's rotational block S
 * (srr0 + the FULL units' terms); the constant translational block is
 * folded in at creation: S a_rot = r_rot - sum_u p_u r_u - kk^T r_t, then
 * a_t = tinv r_t - kk a_rot. */
GWI_INLINE void solve_acc(const gw_body_sim *restrict s, gw_real *restrict S, gw_real *restrict r)
{
    const size_t nt = s->nt, nr = s->nrot, na = s->na, nu = s->nu;
    gw_real z[3], ar[3] = {GWI_R(0.0), GWI_R(0.0), GWI_R(0.0)}, rt[3];
    size_t i, j, u;
    for (i = 0; i < nr; ++i)
        for (j = 0; j < i; ++j) S[3 * j + i] = S[3 * i + j];
    for (u = 0; u < nu; ++u) {
        const gw_real *R = s->unit[u].R, ru = r[na + u];
        for (i = 0; i < nr; ++i) r[nt + i] -= R[3 * s->rot[nt + i]] * ru;
    }
    for (i = 0; i < nr; ++i) {
        gw_real acc = r[nt + i];
        for (j = 0; j < nt; ++j) acc -= s->kk[3 * j + i] * r[j];
        z[i] = acc;
    }
    solve_sym3(S, z, ar, nr);
    for (j = 0; j < nt; ++j) rt[j] = r[j];
    for (j = 0; j < nt; ++j) {
        gw_real acc = GWI_R(0.0);
        for (i = 0; i < nt; ++i) acc += s->tinv[3 * j + i] * rt[i];
        for (i = 0; i < nr; ++i) acc -= s->kk[3 * j + i] * ar[i];
        r[j] = acc;
    }
    for (i = 0; i < nr; ++i) r[nt + i] = ar[i];
    for (u = 0; u < nu; ++u) {
        const gwi_unit *un = &s->unit[u];
        gw_real acc = r[na + u] * un->inv_ie;
        for (i = 0; i < nr; ++i) acc -= un->R[3 * s->rot[nt + i]] * ar[i];
        r[na + u] = acc;
    }
}

/* Unit u after the solve: precession derivatives, the spin (FREE: phi'' =
 * -b' + T_f / J; HELD: motor T_m = J b' - T_f, b' = be . w' - eps' a), the
 * unit's powers (into du, its GWI_UW integrands) and, when ua is given,
 * its moment on the hull -R (l' + w x l). */
GWI_INLINE void unit_out(const gw_body_sim *restrict s, size_t u, const gw_real *restrict y,
                         const gw_real *restrict awh, const gw_real *restrict r,
                         const gwi_ustage *restrict us, gw_real *restrict dy, gw_real *restrict du,
                         gwi_uaux *restrict ua)
{
    const gwi_unit *un = &s->unit[u];
    const gw_real *R = un->R;
    const gw_real ed = y[s->oe + 2 * u + 1], eacc = r[s->na + u];
    gw_real wd1, wd2, wd3, tm = GWI_R(0.0), pmot = GWI_R(0.0);
    dy[s->oe + 2 * u] = ed;
    dy[s->oe + 2 * u + 1] = eacc;
    wd1 = R[0] * awh[0] + R[3] * awh[1] + R[6] * awh[2];
    wd2 = R[1] * awh[0] + R[4] * awh[1] + R[7] * awh[2];
    wd3 = R[2] * awh[0] + R[5] * awh[1] + R[8] * awh[2];
    if (un->model == GW_GYRO_FULL) {
        const gw_real bd = -wd2 * us->sn + wd3 * us->c - ed * us->a;
        if (un->free_spin) {
            dy[s->orr + un->ir] = -bd;
            if (un->loss.has_fric) dy[s->orr + un->ir] += us->tf / un->J;
        } else {
            tm = un->J * bd;
            if (un->loss.has_fric) tm -= us->tf;
            pmot = tm * un->omega0;
        }
    } else if (un->spin_state) {
        dy[s->orr + un->ir] = un->loss.has_fric ? us->tf / un->J : GWI_R(0.0);
    } else if (un->loss.has_fric) {
        tm = -us->tf;
        pmot = tm * un->omega0;
    }
    du[U_PTO] = -us->T * ed;
    du[U_MOT] = pmot;
    du[U_STOP] = us->diss;
    du[U_FRIC] = -us->tf * us->w;
    gwi_electrical(&un->loss, du[U_PTO], pmot, &du[U_GEN], &du[U_MEL]);
    if (ua) {
        /* l' = I~ w' + I_eps e1 eps'' + beta; moment = -R (l' + w x l) */
        gw_real m1, m2, m3;
        m1 = un->ie * (wd1 + eacc);
        if (un->model == GW_GYRO_FULL) {
            const gw_real c = us->c, sn = us->sn;
            const gw_real pa = un->iy * (wd2 * c + wd3 * sn);
            const gw_real pb = un->izs * (-wd2 * sn + wd3 * c);
            m2 = c * pa - sn * pb;
            m3 = sn * pa + c * pb;
        } else {
            m2 = un->iy * wd2;
            m3 = un->izs * wd3;
        }
        m1 += us->q[0];
        m2 += us->q[1];
        m3 += us->q[2];
        ua[u].moment[0] = -(R[0] * m1 + R[1] * m2 + R[2] * m3);
        ua[u].moment[1] = -(R[3] * m1 + R[4] * m2 + R[5] * m3);
        ua[u].moment[2] = -(R[6] * m1 + R[7] * m2 + R[8] * m3);
        ua[u].tm = tm;
        ua[u].T = us->T;
        ua[u].ts = us->ts;
        ua[u].ceff = us->ceff;
        ua[u].tf = us->tf;
        ua[u].pfric = du[U_FRIC];
        ua[u].pmot = pmot;
        ua[u].pel = du[U_GEN];
        ua[u].mel = du[U_MEL];
    }
}

/* Right-hand side at y with the active-DOF excitation f; trig holds
 * sin, cos of each unit's precession (2 per unit); ua (NULL or nu entries)
 * receives per-unit torques, powers and the moment on the hull; *sat gets
 * bit u set when unit u's PTO saturates. */
static void rhs(const gw_body_sim *restrict s, const gw_real *restrict y, const gw_real *restrict f,
                const gw_real *restrict trig, gw_real *restrict dy, gw_real *restrict dw,
                gwi_uaux *restrict ua, unsigned *restrict sat)
{
    const size_t na = s->na, nu = s->nu;
    const gw_real *x = y + s->ox, *v = y + s->ov;
    gw_real S[9], r[GWI_NG_MAX];
    gw_real wh[3] = {GWI_R(0.0), GWI_R(0.0), GWI_R(0.0)};
    gw_real mu[6], F;
    gwi_ustage us[GW_MAX_UNITS];
    gw_real p_exc = GWI_R(0.0), p_ext = GWI_R(0.0), p_rad = GWI_R(0.0), p_damp = GWI_R(0.0);
    gw_real p_rest = GWI_R(0.0), p_drag = GWI_R(0.0);
    size_t i, j, u;

    for (i = 0; i < na; ++i)
        if (s->rot[i] >= 0) wh[s->rot[i]] = v[i];
    rad_rhs(s, y + s->oz, v, dy + s->oz, mu);

    /* hull: the rotational block of the mass matrix (lower triangle) and forces */
    for (i = 0; i < 9; ++i) S[i] = s->srr0[i];
    for (i = 0; i < na; ++i) {
        gw_real bvv = GWI_R(0.0), cx = GWI_R(0.0), cax = GWI_R(0.0);
        for (j = 0; j < na; ++j) {
            bvv += s->bv[i * na + j] * v[j];
            cx += s->cr[i * na + j] * x[j];
            cax += GWI_R(0.5) * (s->cr[i * na + j] - s->cr[j * na + i]) * x[j];
        }
        F = f[i] + s->fext[s->act[i]] - mu[i] - bvv - cx;
        if (s->bq[i] != GWI_R(0.0)) {
            /* quadratic drag -b_q |v| v (physics.md section 10) */
            const gw_real fq = s->bq[i] * gwi_fabs(v[i]) * v[i];
            F -= fq;
            p_drag += fq * v[i];
        }
        r[i] = F;
        p_exc += f[i] * v[i];
        p_ext += s->fext[s->act[i]] * v[i];
        p_rad += mu[i] * v[i];
        p_damp += bvv * v[i];
        p_rest += cax * v[i];
    }

    for (u = 0; u < nu; ++u) unit_rhs(s, u, y, trig, wh, S, r, &us[u], sat);

    /* the accelerations: gimbal rows direct, one division for the hull */
    solve_acc(s, S, r);

    for (i = 0; i < na; ++i) {
        dy[s->ox + i] = v[i];
        dy[s->ov + i] = r[i];
    }
    if (nu > 0) {
        gw_real awh[3] = {GWI_R(0.0), GWI_R(0.0), GWI_R(0.0)};
        for (i = 0; i < na; ++i)
            if (s->rot[i] >= 0) awh[s->rot[i]] = r[i];
        for (u = 0; u < nu; ++u) unit_out(s, u, y, awh, r, &us[u], dy, dw + W_HULL + GWI_UW * u, ua);
    } else {
        for (i = 0; i < GWI_UW; ++i) dw[W_HULL + i] = GWI_R(0.0);
    }
    dw[W_EXC] = p_exc;
    dw[W_EXT] = p_ext;
    dw[W_RAD] = p_rad;
    dw[W_DAMP] = p_damp;
    dw[W_REST] = p_rest;
    dw[W_DRAG] = p_drag;
}

/* sin and cos of each unit's precession by libm. */
static void trig_exact(const gw_body_sim *s, const gw_real *y, gw_real *trig)
{
    size_t u;
    for (u = 0; u < s->nu; ++u) {
        const gw_real e = y[s->oe + 2 * u];
        trig[2 * u] = gwi_sin(e);
        trig[2 * u + 1] = gwi_cos(e);
    }
}

/* sin, cos of each unit's precession at a stage from those at the step
 * start (the engine's angle addition, as gw_sim). */
GWI_INLINE void trig_near(const gw_body_sim *restrict s, const gw_real *restrict y0,
                          const gw_real *restrict y, const gw_real *restrict t0, gw_real *restrict t)
{
    size_t u;
    for (u = 0; u < s->nu; ++u) {
        const gw_real e = y[s->oe + 2 * u];
        gwi_sincos_near(t0[2 * u], t0[2 * u + 1], e, e - y0[s->oe + 2 * u], &t[2 * u], &t[2 * u + 1]);
    }
}

/* Kinetic + potential energy (PTO spring excluded: its energy is in the
 * PTO's shaft energy, as in gw_sim; end-stop springs included). */
static gw_real mech_energy(const gw_body_sim *s, const gw_real *y)
{
    const size_t na = s->na;
    const gw_real *x = y + s->ox, *v = y + s->ov;
    gw_real E = GWI_R(0.0), wh[3] = {GWI_R(0.0), GWI_R(0.0), GWI_R(0.0)};
    size_t i, j, u;
    for (i = 0; i < na; ++i) {
        gw_real mv = GWI_R(0.0), cx = GWI_R(0.0);
        for (j = 0; j < na; ++j) {
            mv += s->g0[i * na + j] * v[j];
            cx += (s->cr[i * na + j] - GWI_R(0.5) * (s->cr[i * na + j] - s->cr[j * na + i])) * x[j];
        }
        E += GWI_R(0.5) * (v[i] * mv + x[i] * cx);
        if (s->rot[i] >= 0) wh[s->rot[i]] = v[i];
    }
    for (u = 0; u < s->nu; ++u) {
        const gwi_unit *un = &s->unit[u];
        const gw_real *R = un->R;
        const gw_real e = y[s->oe + 2 * u], ed = y[s->oe + 2 * u + 1];
        const gw_real w1 = R[0] * wh[0] + R[3] * wh[1] + R[6] * wh[2];
        const gw_real w2 = R[1] * wh[0] + R[4] * wh[1] + R[7] * wh[2];
        const gw_real w3 = R[2] * wh[0] + R[5] * wh[1] + R[8] * wh[2];
        const gw_real pen = gwi_fabs(e) - un->limit;
        if (pen > GWI_R(0.0)) E += GWI_R(0.5) * un->stop_k * pen * pen;
        E += GWI_R(0.5) * un->J * un->omega0 * un->omega0;
        if (un->model == GW_GYRO_FULL) {
            E += GWI_R(0.5) * un->ie * (w1 + ed) * (w1 + ed);
            const gw_real c = gwi_cos(e), sn = gwi_sin(e);
            const gw_real a = w2 * c + w3 * sn, b = -w2 * sn + w3 * c;
            /* 1/2 J Of^2 = 1/2 J W0^2 + J rho (W0 + rho/2), rho = Of - W0 small */
            const gw_real rho = b + (un->free_spin ? y[s->orr + un->ir] : GWI_R(0.0));
            E += GWI_R(0.5) * (un->iy * a * a + un->igz * b * b) + un->J * rho * (un->omega0 + GWI_R(0.5) * rho);
        } else {
            /* the quadratic form in w is in g0 (1/2 v' g0 v above) */
            E += un->ie * ed * (w1 + GWI_R(0.5) * ed);
            if (un->spin_state) {
                /* a FREE spin's deviation r (bearing friction): J r (W0 + r/2), as gw_sim */
                const gw_real rs = y[s->orr + un->ir];
                E += un->J * rs * (un->omega0 + GWI_R(0.5) * rs);
            }
        }
    }
    return E;
}

/* Excitation of the active DOFs at the current step time (the phasors are
 * at s->step_count). */
static void force_now(const gw_body_sim *s, gw_real *f)
{
    size_t i, k;
    for (i = 0; i < s->na; ++i) f[i] = GWI_R(0.0);
    for (k = 0; k < s->nwave; ++k) {
        const gw_real c = s->wave[k].cn, sn = s->wave[k].sn;
        for (i = 0; i < s->na; ++i) f[i] += s->wac[k * s->na + i] * c - s->was[k * s->na + i] * sn;
    }
}

/* Substeps of a step that starts at t: the excitation at the half-substep
 * points t + (j0 + q/2) hs, q = 0..2 nsub (nsub <= GWI_SUB_CHUNK), into
 * fq[6 q + i]. Each component's phasor is rotated by omega hs/2 from its
 * value at the chunk's first point (the step's phasor when j0 = 0): two
 * sines and cosines per component and chunk instead of six per substep. */
#define GWI_SUB_CHUNK 4u
static void force_sub(const gw_body_sim *s, gw_real t, gw_real hs, size_t j0, size_t nsub, gw_real *fq)
{
    const size_t nq = 2 * nsub + 1, na = s->na;
    const gw_real hh = GWI_R(0.5) * hs, t0 = t + (gw_real)j0 * hs;
    size_t i, k, q;
    for (q = 0; q < nq; ++q)
        for (i = 0; i < na; ++i) fq[6 * q + i] = GWI_R(0.0);
    for (k = 0; k < s->nwave; ++k) {
        const gwi_wcomp *w = &s->wave[k];
        const gw_real rc = gwi_cos(w->omega * hh), rs = gwi_sin(w->omega * hh);
        const gw_real *ac = &s->wac[k * na], *as = &s->was[k * na];
        gw_real c, sn;
        if (j0 == 0) {
            c = w->cn, sn = w->sn;
        } else {
#if GWI_LONG_RUN
            /* the exact phase of the step (engine.h), plus the part within it */
            const gw_real th = gwi_wave_phase(w->omega, s->dt, GWI_R(0.0), s->step_count) +
                               w->omega * ((gw_real)j0 * hs);
            (void)t0;
            c = gwi_cos(th), sn = gwi_sin(th);
#else
            c = gwi_cos(w->omega * t0), sn = gwi_sin(w->omega * t0);
#endif
        }
        for (q = 0; q < nq; ++q) {
            for (i = 0; i < na; ++i) fq[6 * q + i] += ac[i] * c - as[i] * sn;
            gwi_rotate(&c, &sn, rc, rs);
        }
    }
}

static void wave_sync(gw_body_sim *s)
{
    size_t k;
    for (k = 0; k < s->nwave; ++k) {
        gwi_wcomp *w = &s->wave[k];
#if GWI_LONG_RUN
        const gw_real th = gwi_wave_phase(w->omega, s->dt, GWI_R(0.0), s->step_count);
#else
        const gw_real th = w->omega * (gwi_count_real(s->step_count) * s->dt);
#endif
        w->cn = gwi_cos(th);
        w->sn = gwi_sin(th);
    }
}

static void wave_advance(gw_body_sim *s)
{
    size_t k;
    if (s->step_count % GWI_WAVE_RESYNC == 0) {
        wave_sync(s);
        return;
    }
    for (k = 0; k < s->nwave; ++k) {
        gwi_wcomp *w = &s->wave[k];
        gwi_rotate(&w->cn, &w->sn, w->c1, w->s1);
    }
}

/* ------------------------------------------------------------------ */
/* creation                                                              */

static size_t stop_substeps(const gwi_unit *un, gw_real dt) { return gwi_stop_substeps(un->stop_k / un->ie, dt); }

static void setup_unit(gwi_unit *un, const gw_unit_params *up, gw_real dt)
{
    const gw_gyro_params *g = up->gyro;
    memset(un, 0, sizeof *un);
    memcpy(un->R, up->mount, sizeof un->R);
    un->model = (int)g->model;
    un->spin = (int)g->spin_mode;
    un->free_spin = g->model == GW_GYRO_FULL && g->spin_mode == GW_SPIN_FREE;
    un->spin_state = g->spin_mode == GW_SPIN_FREE;
    gwi_loss_default(&un->loss);
    un->J = g->spin_inertia;
    un->ie = g->transverse_inertia + g->gimbal_inertia[0];
    un->iy = g->transverse_inertia + g->gimbal_inertia[1];
    un->igz = g->gimbal_inertia[2];
    un->izs = un->free_spin ? un->igz : un->igz + un->J;
    un->omega0 = g->spin_speed;
    un->H = un->J * g->spin_speed;
    un->limit = g->precession_limit;
    un->stop_k = un->ie * GWI_STOP_W * GWI_STOP_W;
    un->stop_beta = GWI_STOP_BETA;
    un->nsub = stop_substeps(un, dt);
    un->inv_ie = GWI_R(1.0) / un->ie;
    /* the law of the unit's PTO set (checked at creation), the zero law without one */
    (void)gw_pto_law_init(&un->law);
    if (up->pto) (void)gw_pto_law_from_params(up->pto, &un->law);
}

static void setup_g0(gw_body_sim *s)
{
    const size_t na = s->na;
    size_t i, j, u;
    for (u = 0; u < s->nu; ++u) {
        const gwi_unit *un = &s->unit[u];
        const gw_real *R = un->R;
        /* REDUCED/LINEAR: R diag(I_eps, I_y', I_gz + J) R^T, constant */
        const gw_real d[3] = {un->ie, un->iy, un->igz + un->J};
        if (un->model == GW_GYRO_FULL) continue;
        for (i = 0; i < na; ++i)
            for (j = 0; j < na; ++j) {
                const int a = s->rot[i], b = s->rot[j];
                if (a < 0 || b < 0) continue;
                s->g0[i * na + j] += R[3 * a] * d[0] * R[3 * b] + R[3 * a + 1] * d[1] * R[3 * b + 1] +
                                     R[3 * a + 2] * d[2] * R[3 * b + 2];
            }
    }
}

/* The solve's constants (solve_acc): with g0 minus the REDUCED/LINEAR
 * units' I_eps p p^T (FULL units add their inertia at each stage, without
 * it), tinv = M_tt^-1 (Gauss-Jordan of an SPD block of at most 3 x 3),
 * kk = tinv M_tr, srr0 = M_rr - M_rt kk. */
static void setup_solve(gw_body_sim *s)
{
    const size_t na = s->na;
    gw_real m[36], a[9], inv[9];
    size_t i, j, k, u, nt = 0;
    for (i = 0; i < na; ++i)
        if (s->rot[i] < 0) nt++;
    if (nt > 3) nt = 3; /* no-op: surge, sway and heave are the only translations (tells -O3 the bound) */
    s->nt = nt;
    s->nrot = na - nt;
    memcpy(m, s->g0, na * na * sizeof(gw_real));
    for (u = 0; u < s->nu; ++u) {
        const gwi_unit *un = &s->unit[u];
        if (un->model == GW_GYRO_FULL) continue;
        for (i = nt; i < na; ++i)
            for (j = nt; j < na; ++j)
                m[i * na + j] -= un->ie * un->R[3 * s->rot[i]] * un->R[3 * s->rot[j]];
    }
    for (i = 0; i < nt; ++i)
        for (j = 0; j < nt; ++j) {
            a[3 * i + j] = m[i * na + j];
            inv[3 * i + j] = i == j ? GWI_R(1.0) : GWI_R(0.0);
        }
    for (k = 0; k < nt; ++k) { /* no pivoting: M_tt is positive definite */
        const gw_real d = GWI_R(1.0) / a[3 * k + k];
        for (j = 0; j < nt; ++j) {
            a[3 * k + j] *= d;
            inv[3 * k + j] *= d;
        }
        for (i = 0; i < nt; ++i) {
            const gw_real f = a[3 * i + k];
            if (i == k) continue;
            for (j = 0; j < nt; ++j) {
                a[3 * i + j] -= f * a[3 * k + j];
                inv[3 * i + j] -= f * inv[3 * k + j];
            }
        }
    }
    memset(s->tinv, 0, sizeof s->tinv);
    memset(s->kk, 0, sizeof s->kk);
    memset(s->srr0, 0, sizeof s->srr0);
    for (i = 0; i < nt; ++i)
        for (j = 0; j < nt; ++j) s->tinv[3 * i + j] = inv[3 * i + j];
    for (i = 0; i < nt; ++i)
        for (j = 0; j < s->nrot; ++j) {
            gw_real acc = GWI_R(0.0);
            for (k = 0; k < nt; ++k) acc += inv[3 * i + k] * m[k * na + nt + j];
            s->kk[3 * i + j] = acc;
        }
    for (i = 0; i < s->nrot; ++i)
        for (j = 0; j < s->nrot; ++j) {
            gw_real acc = m[(nt + i) * na + nt + j];
            for (k = 0; k < nt; ++k) acc -= m[(nt + i) * na + k] * s->kk[3 * k + j];
            s->srr0[3 * i + j] = acc;
        }
}

static void setup_radiation(gw_body_sim *s, const gw_radiation_mimo *r)
{
    const size_t n = s->nrad, na = s->na;
    size_t perm[GW_BODY_MAX_RAD_ORDER];
    size_t i, k, pos = 0;
    s->npairs = 0;
    if (n == 0) return;
    if (!s->modal) {
        memcpy(s->ra, r->a, n * n * sizeof(gw_real));
        for (k = 0; k < n; ++k) perm[k] = k;
    } else {
        unsigned short start[GW_BODY_MAX_RAD_ORDER];
        unsigned char size[GW_BODY_MAX_RAD_ORDER];
        size_t nb = 0, b;
        (void)rad_blocks(r, start, size, &nb);
        for (b = 0; b < nb; ++b) {
            size_t i0 = start[b];
            if (size[b] != 2) continue;
            s->ra[4 * s->npairs + 0] = r->a[i0 * n + i0];
            s->ra[4 * s->npairs + 1] = r->a[i0 * n + i0 + 1];
            s->ra[4 * s->npairs + 2] = r->a[(i0 + 1) * n + i0];
            s->ra[4 * s->npairs + 3] = r->a[(i0 + 1) * n + i0 + 1];
            perm[pos++] = i0;
            perm[pos++] = i0 + 1;
            s->npairs++;
        }
        for (b = 0; b < nb; ++b) {
            size_t i0 = start[b];
            if (size[b] != 1) continue;
            s->ra[2 * s->npairs + pos] = r->a[i0 * n + i0];
            perm[pos++] = i0;
        }
    }
    for (k = 0; k < n; ++k)
        for (i = 0; i < na; ++i) {
            s->rb[k * na + i] = r->b[perm[k] * 6 + s->act[i]];
            s->rc[i * n + k] = r->c[(size_t)s->act[i] * n + perm[k]];
        }
}

gw_status gw_body_sim_init_static(const gw_sim_params *p, const gw_body_params *body,
                                  const gw_unit_params *units, size_t nunits,
                                  const gw_body_wave *wave, void *mem, size_t bytes,
                                  gw_body_sim **out)
{
    gwi_layout L;
    gw_status st;
    gw_body_sim *s;
    unsigned char *base = (unsigned char *)mem;
    size_t i, j, u, k, na, nfree = 0;
    if (!mem || !out) return GW_EINVAL;
    if (((uintptr_t)mem & (uintptr_t)(GW_BODY_ALIGN - 1)) != 0) return GW_EINVAL;
    st = check_all(p, body, units, nunits, wave, &L);
    if (st != GW_OK) return st;
    if (bytes < L.bytes) return GW_ENOMEM;

    s = (gw_body_sim *)mem;
    memset(mem, 0, L.bytes);
    s->dt = p->dt;
    s->mask = body->dof_mask;
    s->na = na = L.na;
    s->nu = L.nu;
    s->nfree = L.nfree;
    s->nrad = L.nrad;
    s->modal = L.modal;
    s->nwave = L.nwave;
    s->ny = L.ny;
    s->nhead = L.nhead;
    s->unit = (gwi_unit *)(void *)(base + L.o_unit);
    s->ra = (gw_real *)(void *)(base + L.o_ra);
    s->rb = (gw_real *)(void *)(base + L.o_rb);
    s->rc = (gw_real *)(void *)(base + L.o_rc);
    s->wave = (gwi_wcomp *)(void *)(base + L.o_wave);
    s->wac = (gw_real *)(void *)(base + L.o_wac);
    s->was = (gw_real *)(void *)(base + L.o_was);
    s->y = (gw_real *)(void *)(base + L.o_y);
    s->y0 = (gw_real *)(void *)(base + L.o_y0);
    s->w = (gw_real *)(void *)(base + L.o_w);
    s->nw = L.nw;
    s->yt = (gw_real *)(void *)(base + L.o_yt);
    s->yk = (gw_real *)(void *)(base + L.o_yk);
    s->yo = (gw_real *)(void *)(base + L.o_yo);
    s->ys = (gw_real *)(void *)(base + L.o_ys);
    s->ox = 0;
    s->ov = na;
    s->oe = 2 * na;
    s->orr = s->oe + 2 * s->nu;
    s->oz = s->orr + s->nfree;
    k = 0;
    for (i = 0; i < 6; ++i)
        if (body->dof_mask & (1u << i)) s->act[k++] = (unsigned char)i;
    for (i = 0; i < na; ++i) {
        s->rot[i] = s->act[i] >= 3 ? (int)s->act[i] - 3 : -1;
        for (j = 0; j < na; ++j) {
            const size_t a = s->act[i], b = s->act[j];
            const gw_real mij = body->mass[6 * a + b] + body->a_inf[6 * a + b];
            const gw_real mji = body->mass[6 * b + a] + body->a_inf[6 * b + a];
            const gw_real cij = body->restoring[6 * a + b], cji = body->restoring[6 * b + a];
            s->g0[i * na + j] = GWI_R(0.5) * (mij + mji);
            s->bv[i * na + j] = body->damping[6 * a + b];
            s->cr[i * na + j] = cij;
            (void)cji;
        }
        s->inv_md[i] = GWI_R(1.0) / (body->mass[7 * s->act[i]] + body->a_inf[7 * s->act[i]]);
    }
    for (u = 0; u < s->nu; ++u) {
        setup_unit(&s->unit[u], &units[u], p->dt);
        if (s->unit[u].spin_state) s->unit[u].ir = nfree++;
    }
    setup_g0(s);
    setup_solve(s);
    setup_radiation(s, body->radiation);
    for (k = 0; k < s->nwave; ++k) {
        gwi_wcomp *w = &s->wave[k];
        w->omega = wave->omega[k];
        w->ch = gwi_cos(GWI_R(0.5) * w->omega * p->dt);
        w->sh = gwi_sin(GWI_R(0.5) * w->omega * p->dt);
        w->c1 = gwi_cos(w->omega * p->dt);
        w->s1 = gwi_sin(w->omega * p->dt);
        for (i = 0; i < na; ++i) {
            const gw_real a = wave->amplitude[6 * k + s->act[i]], ph = wave->phase[6 * k + s->act[i]];
            s->wac[k * na + i] = a * gwi_cos(ph);
            s->was[k * na + i] = a * gwi_sin(ph);
        }
    }
    /* start at rest */
    memset(s->y, 0, s->ny * sizeof(gw_real));
    memset(s->y0, 0, s->nhead * sizeof(gw_real));
    wave_sync(s);
    s->magic = GWI_BODY_MAGIC;
    s->self = s;
    *out = s;
    return GW_OK;
}

gw_status gw_body_sim_create(const gw_sim_params *p, const gw_body_params *body,
                             const gw_unit_params *units, size_t nunits, const gw_body_wave *wave,
                             gw_body_sim **out)
{
    gwi_layout L;
    gw_status st;
    void *mem;
    gw_body_sim *s = NULL;
    if (!out) return GW_EINVAL;
    st = check_all(p, body, units, nunits, wave, &L);
    if (st != GW_OK) return st;
    if (!GWI_HAVE_HEAP) return GW_EUNSUP;
    mem = gwi_malloc(L.bytes);
    if (!mem) return GW_ENOMEM;
    st = gw_body_sim_init_static(p, body, units, nunits, wave, mem, L.bytes, &s);
    if (st != GW_OK) {
        gwi_free(mem);
        return st;
    }
    s->heap = 1;
    *out = s;
    return GW_OK;
}

/* The live-handle check of every call on a simulator (gw_sim's rule):
 * GW_EINVAL for NULL, GW_ESTATE for a block that is not a live simulator
 * at this address (zeroed, freed, copied with memcpy). */
static gw_status live(const gw_body_sim *s)
{
    if (!s) return GW_EINVAL;
    return (s->magic == GWI_BODY_MAGIC && s->self == s) ? GW_OK : GW_ESTATE;
}

void gw_body_sim_free(gw_body_sim *s)
{
    if (live(s) != GW_OK || !s->heap) return;
    s->magic = 0;
    s->self = NULL;
    gwi_free(s);
}

/* ------------------------------------------------------------------ */
/* stepping                                                              */

GWI_INLINE int near_stop(const gw_body_sim *restrict s, const gw_real *restrict y, gw_real h)
{
    size_t u;
    for (u = 0; u < s->nu; ++u)
        if (gwi_fabs(y[s->oe + 2 * u]) + h * gwi_fabs(y[s->oe + 2 * u + 1]) > s->unit[u].limit) return 1;
    return 0;
}

/* One RK4 step of size h from y into out (out != y) with the excitation at
 * t, t + h/2, t + h. Returns 1 near an end stop, 2 when a PTO saturation
 * switched between stages, 0 otherwise (lib/sim's rule). */
static gwi_step_kind rk4(gw_body_sim *restrict s, const gw_real *restrict y, const gw_real *restrict w,
                         gw_real h, const gw_real *f0, const gw_real *f1, const gw_real *f2,
                         gw_real *restrict out, gw_real *restrict wout)
{
    gw_real *yt = s->yt, *k = s->yk, kw[GWI_NW_MAX];
    const size_t ny = s->ny, nw = s->nw;
    const gw_real hh = GWI_R(0.5) * h, h6 = h / GWI_R(6.0), h3 = h / GWI_R(3.0);
    unsigned sat[4] = {0u, 0u, 0u, 0u};
    int near = near_stop(s, y, h);
    gw_real t0[2 * GW_MAX_UNITS] = {GWI_R(0.0)}, t[2 * GW_MAX_UNITS] = {GWI_R(0.0)};
    size_t i;
    trig_exact(s, y, t0);
    rhs(s, y, f0, t0, k, kw, NULL, &sat[0]);
    for (i = 0; i < ny; ++i) {
        out[i] = y[i] + h6 * k[i];
        yt[i] = y[i] + hh * k[i];
    }
#if GWI_LONG_RUN
    /* wout gets the increments (the caller adds them, compensated) */
    (void)w;
    for (i = 0; i < nw; ++i) wout[i] = h6 * kw[i];
#else
    for (i = 0; i < nw; ++i) wout[i] = w[i] + h6 * kw[i];
#endif
    near |= near_stop(s, yt, h);
    trig_near(s, y, yt, t0, t);
    rhs(s, yt, f1, t, k, kw, NULL, &sat[1]);
    for (i = 0; i < ny; ++i) {
        out[i] += h3 * k[i];
        yt[i] = y[i] + hh * k[i];
    }
    for (i = 0; i < nw; ++i) wout[i] += h3 * kw[i];
    near |= near_stop(s, yt, h);
    trig_near(s, y, yt, t0, t);
    rhs(s, yt, f1, t, k, kw, NULL, &sat[2]);
    for (i = 0; i < ny; ++i) {
        out[i] += h3 * k[i];
        yt[i] = y[i] + h * k[i];
    }
    for (i = 0; i < nw; ++i) wout[i] += h3 * kw[i];
    near |= near_stop(s, yt, h);
    trig_near(s, y, yt, t0, t);
    rhs(s, yt, f2, t, k, kw, NULL, &sat[3]);
    for (i = 0; i < ny; ++i) out[i] += h6 * k[i];
    for (i = 0; i < nw; ++i) wout[i] += h6 * kw[i];
    near |= near_stop(s, out, h);
    if (near) return GWI_STEP_NEAR_STOP;
    return (sat[0] | sat[1] | sat[2] | sat[3]) != (sat[0] & sat[1] & sat[2] & sat[3]) ? GWI_STEP_SAT_SWITCH
                                                                                      : GWI_STEP_SMOOTH;
}

/* The engine's rules: per unit c(eps) h / I_eps <= GWI_DAMP_H with c(eps)
 * of the law at |eps| + h |eps'| (limiting damping included), per DOF
 * 2 b_q |v| h / (M + A_inf)_ii <= GWI_DAMP_H. */
static size_t damping_substeps(const gw_body_sim *s, const gw_real *y, gw_real h)
{
    size_t u, i, best = 1;
    for (u = 0; u < s->nu; ++u) {
        const size_t n = gwi_damping_substeps(GWI_LAW(&s->unit[u]), y[s->oe + 2 * u], y[s->oe + 2 * u + 1], h,
                                              s->unit[u].inv_ie);
        if (n > best) best = n;
    }
    for (i = 0; i < s->na; ++i) {
        const size_t n = gwi_drag_substeps(s->bq[i], y[s->ov + i], h, s->inv_md[i]);
        if (n > best) best = n;
    }
    return best;
}

static size_t max_nsub(const gw_body_sim *s)
{
    size_t u, n = 1;
    for (u = 0; u < s->nu; ++u)
        if (s->unit[u].nsub > n) n = s->unit[u].nsub;
    return n;
}

gw_status gw_body_sim_step(gw_body_sim *s, size_t nsteps)
{
    size_t st, i, k;
    gw_real h;
    gw_status lv = live(s);
    if (lv != GW_OK) return lv;
    if (s->stopped) return GW_ENONFINITE;
    h = s->dt;
    for (st = 0; st < nsteps; ++st) {
        const size_t na = s->na, ny = s->ny;
        const gw_real t = gwi_count_real(s->step_count) * h;
        gw_real f0[6], f1[6], f2[6], fq[6 * (2 * GWI_SUB_CHUNK + 1)];
        gw_real *yn = s->yo, wa[GWI_NW_MAX], wb[GWI_NW_MAX], *wn = wa;
        size_t mdamp, nsub, m, nrk = 1;
        int why, sub = 0;
        gwi_step_kind ev;
#if GWI_LONG_RUN
        gw_real lo[GWI_NW_MAX];
#endif
        for (k = 0; k < s->nu; ++k) {
            /* a law source sets the unit's law once per step from the state at its start */
            gwi_unit *un = &s->unit[k];
            gw_real w = GWI_R(0.0);
            gwi_law_sample x;
            gw_status cst;
            if (!un->law_fn) continue;
            for (i = 0; i < na; ++i)
                if (s->rot[i] >= 0) w += un->R[3 * s->rot[i] + 1] * s->y[s->ov + i];
            x.t = t;
            x.pitch_rate = w;
            x.precession = s->y[s->oe + 2 * k];
            x.precession_rate = s->y[s->oe + 2 * k + 1];
            x.restart = un->restart;
            x.dt = s->dt;
            cst = un->law_fn(un->law_user, &x, &un->eff);
            if (cst != GW_OK) return cst;
            un->restart = 0;
        }
        nsub = max_nsub(s);
        for (i = 0; i < na; ++i) f0[i] = f1[i] = f2[i] = GWI_R(0.0);
        for (k = 0; k < s->nwave; ++k) {
            const gwi_wcomp *w = &s->wave[k];
            const gw_real c0 = w->cn, s0 = w->sn;
            const gw_real c1 = c0 * w->ch - s0 * w->sh, s1 = s0 * w->ch + c0 * w->sh;
            const gw_real c2 = c0 * w->c1 - s0 * w->s1, s2 = s0 * w->c1 + c0 * w->s1;
            const gw_real *ac = &s->wac[k * na], *as = &s->was[k * na];
            for (i = 0; i < na; ++i) {
                f0[i] += ac[i] * c0 - as[i] * s0;
                f1[i] += ac[i] * c1 - as[i] * s1;
                f2[i] += ac[i] * c2 - as[i] * s2;
            }
        }
        mdamp = damping_substeps(s, s->y, h);
        if (mdamp > 1) {
            ev = near_stop(s, s->y, h) && nsub > mdamp ? GWI_STEP_STIFF_AT_STOP : GWI_STEP_STIFF_DAMPING;
            nrk = 0;
        } else {
            ev = rk4(s, s->y, s->w, h, f0, f1, f2, yn, wn);
        }
        m = gwi_step_substeps(ev, nsub, mdamp, &why);
        if (why != GWI_WHY_NONE) {
            const gw_real hs = h / (gw_real)m;
            size_t j;
            gw_real *cur = s->ys, *nxt = s->yo, *wc = wa, *wx = wb;
            memcpy(cur, s->y, ny * sizeof(gw_real));
            memcpy(wc, s->w, s->nw * sizeof(gw_real));
#if GWI_LONG_RUN
            memcpy(lo, s->wlo, sizeof lo);
#endif
            for (j = 0; j < m; ++j) {
                const size_t q = 2 * (j % GWI_SUB_CHUNK);
                gw_real *tmp;
                if (q == 0) force_sub(s, t, hs, j, m - j < GWI_SUB_CHUNK ? m - j : GWI_SUB_CHUNK, fq);
                (void)rk4(s, cur, wc, hs, &fq[6 * q], &fq[6 * (q + 1)], &fq[6 * (q + 2)], nxt, wx);
                tmp = cur;
                cur = nxt;
                nxt = tmp;
#if GWI_LONG_RUN
                for (i = 0; i < s->nw; ++i) gwi_acc_add(&wc[i], &lo[i], wx[i]);
#else
                tmp = wc;
                wc = wx;
                wx = tmp;
#endif
            }
            yn = cur;
            wn = wc;
            sub = 1;
        }
        if (gwi_nonfinite(yn, ny) || gwi_nonfinite(wn, s->nw)) {
            s->stopped = 1;
            return GW_ENONFINITE;
        }
        memcpy(s->y, yn, ny * sizeof(gw_real));
#if GWI_LONG_RUN
        if (sub) {
            memcpy(s->w, wn, s->nw * sizeof(gw_real));
            memcpy(s->wlo, lo, sizeof lo);
        } else {
            for (i = 0; i < s->nw; ++i) gwi_acc_add(&s->w[i], &s->wlo[i], wn[i]);
        }
#else
        (void)sub;
        memcpy(s->w, wn, s->nw * sizeof(gw_real));
#endif
        s->step_count++;
        wave_advance(s);
        if (why != GWI_WHY_NONE) gwi_stats_step(&s->stats, m, why, nrk + m);
    }
    return GW_OK;
}

/* ------------------------------------------------------------------ */
/* state access                                                          */

gw_status gw_body_sim_set_state(gw_body_sim *s, const gw_real x[6], const gw_real v[6])
{
    size_t i;
    gw_status lv = live(s);
    if (lv != GW_OK) return lv;
    if (!x || !v) return GW_EINVAL;
    if (!all_finite(x, 6) || !all_finite(v, 6)) return GW_ENONFINITE;
    for (i = 0; i < s->na; ++i) {
        s->y[s->ox + i] = x[s->act[i]];
        s->y[s->ov + i] = v[s->act[i]];
    }
    if (s->step_count == 0) memcpy(s->y0, s->y, 2 * s->na * sizeof(gw_real));
    s->stopped = 0;
    return GW_OK;
}

gw_status gw_body_sim_set_unit_state(gw_body_sim *s, size_t u, gw_real precession,
                                     gw_real precession_rate)
{
    gw_status lv = live(s);
    if (lv != GW_OK) return lv;
    if (u >= s->nu) return GW_ESIZE;
    if (!GWI_FINITE(precession) || !GWI_FINITE(precession_rate)) return GW_ENONFINITE;
    s->y[s->oe + 2 * u] = precession;
    s->y[s->oe + 2 * u + 1] = precession_rate;
    if (s->step_count == 0) {
        s->y0[s->oe + 2 * u] = precession;
        s->y0[s->oe + 2 * u + 1] = precession_rate;
    }
    return GW_OK;
}

gw_status gw_body_sim_set_pto(gw_body_sim *s, size_t u, const gw_pto_params *pto)
{
    gw_pto_law l;
    gw_status st = live(s);
    if (st != GW_OK) return st;
    if (u >= s->nu) return GW_ESIZE;
    (void)gw_pto_law_init(&l);
    if (pto) {
        st = gw_pto_law_from_params(pto, &l);
        if (st != GW_OK) return st;
    }
    s->unit[u].law = l;
    return GW_OK;
}

gw_status gw_body_sim_set_pto_law(gw_body_sim *s, size_t u, const gw_pto_law *law)
{
    gw_pto_law l;
    gw_status st = live(s);
    if (st != GW_OK) return st;
    if (u >= s->nu) return GW_ESIZE;
    if (law) {
        st = gwi_pto_law_in(&l, law);
        if (st != GW_OK) return st;
    } else {
        (void)gw_pto_law_init(&l);
    }
    s->unit[u].law = l;
    return GW_OK;
}

gw_status gw_body_sim_get_pto_law(const gw_body_sim *s, size_t u, gw_pto_law *law)
{
    gw_status st = live(s);
    if (st != GW_OK) return st;
    if (u >= s->nu) return GW_ESIZE;
    if (gwi_struct_out_check(law) != GW_OK) return GW_EINVAL;
    return gwi_struct_out(law, GWI_LAW(&s->unit[u]), sizeof s->unit[u].law);
}

gw_status gw_body_sim_set_force(gw_body_sim *s, const gw_real f[6])
{
    gw_status lv = live(s);
    if (lv != GW_OK) return lv;
    if (!f) return GW_EINVAL;
    if (!all_finite(f, 6)) return GW_ENONFINITE;
    memcpy(s->fext, f, sizeof s->fext);
    return GW_OK;
}

gw_status gw_body_sim_reset(gw_body_sim *s)
{
    size_t u;
    gw_status lv = live(s);
    if (lv != GW_OK) return lv;
    memset(s->y, 0, s->ny * sizeof(gw_real));
    memset(s->w, 0, s->nw * sizeof(gw_real));
#if GWI_LONG_RUN
    memset(s->wlo, 0, sizeof s->wlo);
#endif
    memcpy(s->y, s->y0, s->nhead * sizeof(gw_real));
    s->step_count = 0;
    s->stopped = 0;
    memset(&s->stats, 0, sizeof s->stats);
    for (u = 0; u < s->nu; ++u) s->unit[u].restart = s->unit[u].law_fn != NULL; /* told at the next step */
    wave_sync(s);
    return GW_OK;
}

gw_status gwi_body_set_law_source(gw_body_sim *s, size_t u, gwi_law_fn fn, void *user,
                                  const gw_pto_law *initial)
{
    gw_status lv = live(s);
    gwi_unit *un;
    if (lv != GW_OK) return lv;
    if (u >= s->nu) return GW_ESIZE;
    if (fn && !initial) return GW_EINVAL;
    un = &s->unit[u];
    un->law_fn = fn;
    un->law_user = fn ? user : NULL;
    un->eff = fn ? initial : NULL;
    un->restart = 0;
    return GW_OK;
}

/* One row of body_io.h channels (body_io.inc); the getters use it too. */
static void body_sample(const gw_body_sim *s, unsigned long mask, gw_real *row);
static size_t body_sample_txv(const gw_body_sim *s, unsigned long mask, gw_real *row);

/* the getters' structs hold the channels' values in channel order */
_Static_assert(offsetof(gw_body_state, x) == offsetof(gw_body_state, t) + sizeof(gw_real) &&
                   offsetof(gw_body_state, v) == offsetof(gw_body_state, x) + 6 * sizeof(gw_real),
               "gw_body_state in channel order");
_Static_assert(offsetof(gw_body_energy, mechanical_energy) ==
                   offsetof(gw_body_energy, excitation_work) + 9 * sizeof(gw_real),
               "gw_body_energy in channel order");


/* Output structs: the caller sets struct_size; only the fields that fit are written. */
/* The documented rule (gwi_struct_out_check, as gw_sim_get_state): any
   struct_size >= sizeof(size_t) is accepted, SIZE_MAX included; only the
   fields that fit are written (write_out copies min(struct_size, sizeof)). */
#define GWI_OUT_OK(o, type) ((o) && (o)->struct_size >= sizeof(size_t))

static void write_out(void *dst, const void *src, size_t caller_size, size_t full)
{
    size_t n = caller_size < full ? caller_size : full;
    /* struct_size (first) stays the caller's value */
    memcpy((unsigned char *)dst + sizeof(size_t), (const unsigned char *)src + sizeof(size_t),
           n - sizeof(size_t));
}

gw_status gw_body_sim_get_state(const gw_body_sim *s, gw_body_state *out)
{
    gw_body_state o;
    gw_status lv = live(s);
    if (lv != GW_OK) return lv;
    if (!GWI_OUT_OK(out, gw_body_state)) return GW_EINVAL;
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    /* t, x, v: the channels of body_io.h in the struct's order */
    (void)body_sample_txv(s, GW_BODY_MASK(GW_BODY_CH_T) | GW_BODY_MASK(GW_BODY_CH_X) | GW_BODY_MASK(GW_BODY_CH_V), &o.t);
    write_out(out, &o, out->struct_size, sizeof o);
    return GW_OK;
}

/* Per-unit torques and moments at the current state and time (the
 * right-hand side evaluated in the scratch s->yk). */
static void unit_aux(const gw_body_sim *s, gwi_uaux *ua)
{
    gw_real f[6], trig[2 * GW_MAX_UNITS];
    unsigned sat = 0u;
    force_now(s, f);
    memset(ua, 0, GW_MAX_UNITS * sizeof *ua);
    trig_exact(s, s->y, trig);
    gw_real kw[GWI_NW_MAX];
    rhs(s, s->y, f, trig, s->yk, kw, ua, &sat);
}

gw_status gw_body_sim_get_unit(const gw_body_sim *s, size_t u, gw_unit_state *out)
{
    gwi_uaux ua[GW_MAX_UNITS];
    gw_unit_state o;
    const gwi_unit *un;
    gw_status lv = live(s);
    if (lv != GW_OK) return lv;
    if (!GWI_OUT_OK(out, gw_unit_state)) return GW_EINVAL;
    if (u >= s->nu) return GW_ESIZE;
    un = &s->unit[u];
    unit_aux(s, ua);
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    o.precession = s->y[s->oe + 2 * u];
    o.precession_rate = s->y[s->oe + 2 * u + 1];
    o.spin_rate = un->spin_state ? un->omega0 + s->y[s->orr + un->ir] : un->omega0;
    o.pto_torque = ua[u].T;
    o.pto_power = -ua[u].T * o.precession_rate;
    o.motor_torque = ua[u].tm;
    o.moment_on_hull[0] = ua[u].moment[0];
    o.moment_on_hull[1] = ua[u].moment[1];
    o.moment_on_hull[2] = ua[u].moment[2];
    write_out(out, &o, out->struct_size, sizeof o);
    return GW_OK;
}

gw_status gw_body_sim_get_energy(const gw_body_sim *s, gw_body_energy *out)
{
    gw_body_energy o;
    gw_status lv = live(s);
    if (lv != GW_OK) return lv;
    if (!GWI_OUT_OK(out, gw_body_energy)) return GW_EINVAL;
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    /* the energy channels of body_io.h, in the struct's order */
    body_sample(s, GW_BODY_MASK_ALL & ~(GW_BODY_MASK(GW_BODY_CH_EXCITATION_WORK) - 1ul), &o.excitation_work);
    o.drag_loss = s->w[W_DRAG];
    write_out(out, &o, out->struct_size, sizeof o);
    return GW_OK;
}

/* ------------------------------------------------------------------ */
/* feature parity with gw_sim (v0.3): losses, power, commanded torque,   */
/* end stop, statistics, quadratic drag                                  */

gw_status gw_body_sim_set_losses(gw_body_sim *s, size_t u, const gw_sim_loss_params *loss)
{
    gw_sim_loss_params ll;
    gw_status st = live(s);
    if (st != GW_OK) return st;
    st = gwi_loss_params_in(&ll, loss);
    if (st != GW_OK) return st;
    if (u >= s->nu) return GW_ESIZE;
    gwi_loss_set(&s->unit[u].loss, &ll);
    return GW_OK;
}

/* Unit u's integral k (U_*); u = nu: the sum over the units. */
static gw_real unit_w(const gw_body_sim *s, size_t u, int k)
{
    gw_real t = GWI_R(0.0);
    size_t i;
    if (u < s->nu) return s->w[W_HULL + GWI_UW * u + (size_t)k];
    for (i = 0; i < s->nu; ++i) t += s->w[W_HULL + GWI_UW * i + (size_t)k];
    return t;
}

gw_status gw_body_sim_get_power(const gw_body_sim *s, size_t u, gw_sim_power *out)
{
    gwi_uaux ua[GW_MAX_UNITS];
    gw_sim_power o;
    size_t k, u0, u1;
    gw_status st = live(s);
    if (st != GW_OK) return st;
    if (!out || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
    if (u > s->nu) return GW_ESIZE;
    if (s->nu > 0) unit_aux(s, ua);
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    u0 = u == s->nu ? 0 : u;
    u1 = u == s->nu ? s->nu : u + 1;
    for (k = u0; k < u1; ++k) {
        o.pto_power += -ua[k].T * s->y[s->oe + 2 * k + 1];
        o.generator_power += ua[k].pel;
        o.motor_power += ua[k].pmot;
        o.motor_electrical_power += ua[k].mel;
        o.friction_torque += ua[k].tf;
        o.friction_power += ua[k].pfric;
    }
    o.net_electrical_power = o.generator_power - o.motor_electrical_power;
    o.pto_energy = unit_w(s, u, U_PTO);
    o.generator_energy = unit_w(s, u, U_GEN);
    o.motor_work = unit_w(s, u, U_MOT);
    o.motor_electrical_energy = unit_w(s, u, U_MEL);
    o.friction_loss = unit_w(s, u, U_FRIC);
    o.net_electrical_energy = o.generator_energy - o.motor_electrical_energy;
    return gwi_struct_out(out, &o, sizeof o);
}

gw_status gw_body_sim_set_pto_torque(gw_body_sim *s, size_t u, gw_real torque)
{
    gw_status st = live(s);
    if (st != GW_OK) return st;
    if (!GWI_FINITE(torque)) return GW_ENONFINITE;
    if (u >= s->nu) return GW_ESIZE;
    s->unit[u].ext_torque = torque;
    return GW_OK;
}

gw_status gw_body_sim_set_endstop(gw_body_sim *s, size_t u, gw_real stiffness, gw_real damping)
{
    gwi_unit *un;
    gw_status st = live(s);
    if (st != GW_OK) return st;
    if (!GWI_FINITE(stiffness) || !GWI_FINITE(damping)) return GW_ENONFINITE;
    if (!(stiffness > GWI_R(0.0)) || damping < GWI_R(0.0)) return GW_EINVAL;
    if (u >= s->nu) return GW_ESIZE;
    un = &s->unit[u];
    un->stop_k = stiffness;
    un->stop_beta = damping;
    un->nsub = stop_substeps(un, s->dt);
    return GW_OK;
}

gw_status gw_body_sim_get_endstop(const gw_body_sim *s, size_t u, gw_real *stiffness, gw_real *damping,
                                  gw_real *torque, gw_real *energy)
{
    gw_status st = live(s);
    if (st != GW_OK) return st;
    if (u >= s->nu) return GW_ESIZE;
    if (torque) {
        gwi_uaux ua[GW_MAX_UNITS];
        unit_aux(s, ua);
        *torque = ua[u].ts;
    }
    if (stiffness) *stiffness = s->unit[u].stop_k;
    if (damping) *damping = s->unit[u].stop_beta;
    if (energy) *energy = unit_w(s, u, U_STOP);
    return GW_OK;
}

gw_status gw_body_sim_get_stats(const gw_body_sim *s, gw_step_stats *out)
{
    gw_status st = live(s);
    if (st != GW_OK) return st;
    return gwi_stats_out(&s->stats, s->step_count, out);
}

gw_status gw_body_sim_set_quadratic_damping(gw_body_sim *s, const gw_real b_q[6])
{
    size_t i;
    gw_status st = live(s);
    if (st != GW_OK) return st;
    if (!b_q) return GW_EINVAL;
    for (i = 0; i < s->na; ++i)
        if (!GWI_FINITE(b_q[s->act[i]])) return GW_ENONFINITE;
    for (i = 0; i < s->na; ++i)
        if (b_q[s->act[i]] < GWI_R(0.0)) return GW_EINVAL;
    for (i = 0; i < s->na; ++i) s->bq[i] = b_q[s->act[i]];
    return GW_OK;
}

/* bulk trajectories and state save/restore (body_io.h) */
#include "body/body_io.inc"
