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
 *
 * This file: parameter defaults and checks, the block layout, creation and
 * free. The others (body_impl.h lists them): body_step.c (right-hand side,
 * RK4, stepping), body_api.c (setters, getters), body_io.c (trajectories,
 * saved states).
 */
#include "common/error_private.h"
#include "body/body_impl.h"

/* Tolerances of the input checks (relative). */
#ifdef GW_USE_FLOAT
#  define GWI_SYM_TOL GWI_R(1e-5)
#  define GWI_ORTH_TOL GWI_R(1e-5)
#else
#  define GWI_SYM_TOL GWI_R(1e-9)
#  define GWI_ORTH_TOL GWI_R(1e-9)
#endif

#define GWI_UP(x) (((x) + (size_t)(GW_BODY_ALIGN - 1)) & ~(size_t)(GW_BODY_ALIGN - 1))

_Static_assert(sizeof(struct gw_body_sim) <= GW_BODY_FIXED_BYTES, "raise GW_BODY_FIXED_BYTES");
_Static_assert(sizeof(gwi_unit) <= GW_BODY_UNIT_BYTES, "raise GW_BODY_UNIT_BYTES");
/* GW_BODY_WORKSPACE_BYTES's pads: every block is a multiple of 4 bytes */
_Static_assert(sizeof(struct gw_body_sim) % 4 == 0 && sizeof(gwi_unit) % 4 == 0 &&
                   sizeof(gw_real) % 4 == 0,
               "GW_BODY_WORKSPACE_BYTES: pads of at most GW_BODY_ALIGN - 4 bytes");
/* the flags after act[6] use its padding: the saved-state fingerprint hashes sizeof(gw_body_sim) */
_Static_assert(offsetof(gw_body_sim, act) % _Alignof(int) == 0 && _Alignof(int) == 4 &&
                   offsetof(gw_body_sim, rot) == offsetof(gw_body_sim, act) + 8,
               "the flags after act[6] must fill its padding");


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

static gw_status check_radiation(const gw_radiation_mimo *r, gw_reason *why)
{
    size_t n;
    if (!r) return GW_OK;
    if (r->struct_size != sizeof(gw_radiation_mimo))
        return GWI_WHY(why, GW_EINVAL, "body.radiation.struct_size", "must be sizeof(gw_radiation_mimo)");
    n = r->order;
    if (n > GW_BODY_MAX_RAD_ORDER)
        return GWI_WHY(why, GW_ESIZE, "body.radiation.order", "must be <= GW_BODY_MAX_RAD_ORDER");
    if (n == 0) {
        if (r->a || r->b || r->c)
            return GWI_WHY(why, GW_ESIZE, "body.radiation.order", "is 0 but a, b or c is given");
        return GW_OK;
    }
    if (!r->a) return GWI_WHY(why, GW_ESIZE, "body.radiation.a", "must not be NULL when order > 0");
    if (!r->b) return GWI_WHY(why, GW_ESIZE, "body.radiation.b", "must not be NULL when order > 0");
    if (!r->c) return GWI_WHY(why, GW_ESIZE, "body.radiation.c", "must not be NULL when order > 0");
    if (!gwi_body_finite(r->a, n * n)) return GWI_WHY(why, GW_ENONFINITE, "body.radiation.a", "must be finite");
    if (!gwi_body_finite(r->b, 6 * n)) return GWI_WHY(why, GW_ENONFINITE, "body.radiation.b", "must be finite");
    if (!gwi_body_finite(r->c, 6 * n)) return GWI_WHY(why, GW_ENONFINITE, "body.radiation.c", "must be finite");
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

/* The hull check (gw_body_params_check), fields named "body.*". */
static gw_status body_check(const gw_body_params *p_in, gw_reason *why)
{
    gw_real m[36], g[36];
    size_t act[6], na = 0, i, j;
    gw_body_params pc;
    const gw_body_params *p = &pc;
    gw_status st;
    gwi_why_clear(why);
    if (!p_in) return GWI_WHY(why, GW_EINVAL, "body", "must not be NULL");
    st = body_params_in(&pc, p_in);
    if (st != GW_OK)
        return GWI_WHY(why, st, "body.struct_size", "must be sizeof(gw_body_params) (gw_body_params_init)");
    if (p->dof_mask == 0u || (p->dof_mask & ~GW_DOF_ALL) != 0u)
        return GWI_WHY(why, GW_EINVAL, "body.dof_mask", "must be a nonzero combination of GW_DOF_* bits");
    if (!gwi_body_finite(p->mass, 36)) return GWI_WHY(why, GW_ENONFINITE, "body.mass", "must be finite");
    if (!gwi_body_finite(p->a_inf, 36)) return GWI_WHY(why, GW_ENONFINITE, "body.a_inf", "must be finite");
    if (!gwi_body_finite(p->restoring, 36))
        return GWI_WHY(why, GW_ENONFINITE, "body.restoring", "must be finite");
    if (!gwi_body_finite(p->damping, 36)) return GWI_WHY(why, GW_ENONFINITE, "body.damping", "must be finite");
    GWI_TRY(check_radiation(p->radiation, why));
    if (!symmetric(p->mass)) return GWI_WHY(why, GW_EINVAL, "body.mass", "must be symmetric");
    if (!symmetric(p->a_inf)) return GWI_WHY(why, GW_EINVAL, "body.a_inf", "must be symmetric");
    for (i = 0; i < 36; ++i) m[i] = p->mass[i] + p->a_inf[i];
    for (i = 0; i < 6; ++i)
        if (p->dof_mask & (1u << i)) act[na++] = i;
    /* a body's own mass and inertias are not negative (a negative diagonal
     * hidden by a large added mass is a sign or unit error) */
    for (i = 0; i < na; ++i)
        if (p->mass[7 * act[i]] < GWI_R(0.0))
            return GWI_WHY(why, GW_EINVAL, "body.mass", "must have a diagonal >= 0 on the active DOFs");
    /* M + A_inf on the active DOFs must be positive definite (the units'
     * inertias only add a positive semidefinite part) */
    for (i = 0; i < na; ++i)
        for (j = 0; j < na; ++j)
            g[i * na + j] = GWI_R(0.5) * (m[6 * act[i] + act[j]] + m[6 * act[j] + act[i]]);
    if (!cholesky(g, na, na))
        return GWI_WHY(why, GW_EINVAL, "body.mass", "mass + a_inf must be positive definite on the active DOFs");
    return GW_OK;
}

gw_status gw_body_params_check(const gw_body_params *p) { return body_check(p, NULL); }

gw_status gw_body_params_check_reason(const gw_body_params *p, gw_reason *why) { gwi_why_clear(why); return body_check(p, why); }

/* Field names of a unit's check: "unit.*" alone (index -1), "units[i].*" in
 * gw_body_sim_check_reason. */
enum { UF_STRUCT = 0, UF_GYRO, UF_PTO, UF_MOUNT, UF_N };
#ifndef GW_NO_REASONS
#  define GWI_UNIT_FIELDS(f) {"unit." f, "units[0]." f, "units[1]." f, "units[2]." f, "units[3]." f}
_Static_assert(GW_MAX_UNITS == 4, "one field name per unit index below");
static const char *const unit_field[UF_N][GW_MAX_UNITS + 1] = {
    GWI_UNIT_FIELDS("struct_size"), GWI_UNIT_FIELDS("gyro"), GWI_UNIT_FIELDS("pto"), GWI_UNIT_FIELDS("mount")};
#  undef GWI_UNIT_FIELDS
#  define GWI_UWHY(why, st, k, idx, reason) gwi_why_set((why), (st), unit_field[k][(idx) + 1], (reason))
#else
#  define GWI_UWHY(why, st, k, idx, reason) ((void)(idx), gwi_why_set((why), (st), "", ""))
#endif

/* The unit check (gw_unit_params_check); idx: the unit's index in a create
 * call, -1 alone. */
static gw_status unit_check(const gw_unit_params *p_in, int idx, gw_reason *why)
{
    const gw_real *R;
    gw_real det;
    int i, j, k;
    gw_unit_params pc;
    gw_gyro_params gc;
    gw_pto_params tc;
    const gw_unit_params *p = &pc;
    gw_status st;
    gwi_why_clear(why);
    if (!p_in) return GWI_WHY(why, GW_EINVAL, "unit", "must not be NULL");
    st = unit_params_in(&pc, p_in);
    if (st != GW_OK) return GWI_UWHY(why, st, UF_STRUCT, idx, "must be sizeof(gw_unit_params) (gw_unit_params_init)");
    if (!p->gyro) return GWI_UWHY(why, GW_EINVAL, UF_GYRO, idx, "must not be NULL");
    st = gwi_gyro_params_in(&gc, p->gyro);
    if (st != GW_OK) return GWI_UWHY(why, st, UF_GYRO, idx, "is refused by gw_gyro_params_check");
    if (p->pto) {
        st = gwi_pto_params_in(&tc, p->pto);
        if (st != GW_OK) return GWI_UWHY(why, st, UF_PTO, idx, "is refused by gw_pto_params_check");
    }
    R = p->mount;
    if (!gwi_body_finite(R, 9)) return GWI_UWHY(why, GW_ENONFINITE, UF_MOUNT, idx, "must be finite");
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            gw_real d = i == j ? GWI_R(-1.0) : GWI_R(0.0);
            for (k = 0; k < 3; ++k) d += R[3 * k + i] * R[3 * k + j];
            if (gwi_fabs(d) > GWI_ORTH_TOL) return GWI_UWHY(why, GW_EINVAL, UF_MOUNT, idx, "must be orthonormal");
        }
    det = R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) +
          R[2] * (R[3] * R[7] - R[4] * R[6]);
    if (!(det > GWI_R(0.0))) /* a proper rotation (right-handed frame) */
        return GWI_UWHY(why, GW_EINVAL, UF_MOUNT, idx, "must be a rotation (determinant +1)");
    return GW_OK;
}

gw_status gw_unit_params_check(const gw_unit_params *p) { return unit_check(p, -1, NULL); }

gw_status gw_unit_params_check_reason(const gw_unit_params *p, gw_reason *why) { gwi_why_clear(why); return unit_check(p, -1, why); }

static gw_status check_wave(const gw_body_wave *w, gw_reason *why)
{
    size_t k;
    if (!w) return GW_OK;
    if (w->struct_size != sizeof(gw_body_wave))
        return GWI_WHY(why, GW_EINVAL, "wave.struct_size", "must be sizeof(gw_body_wave)");
    if (w->n > 0 && !w->omega) return GWI_WHY(why, GW_EINVAL, "wave.omega", "must not be NULL when n > 0");
    if (w->n > 0 && !w->amplitude) return GWI_WHY(why, GW_EINVAL, "wave.amplitude", "must not be NULL when n > 0");
    if (w->n > 0 && !w->phase) return GWI_WHY(why, GW_EINVAL, "wave.phase", "must not be NULL when n > 0");
    if (w->n > (SIZE_MAX / 4) / (19 * sizeof(gw_real))) return GWI_WHY(why, GW_ESIZE, "wave.n", "is too large");
    for (k = 0; k < w->n; ++k) {
        if (!GWI_FINITE(w->omega[k])) return GWI_WHY(why, GW_ENONFINITE, "wave.omega", "must be finite");
        if (w->omega[k] < GWI_R(0.0)) return GWI_WHY(why, GW_EINVAL, "wave.omega", "must be >= 0");
    }
    if (!gwi_body_finite(w->amplitude, 6 * w->n))
        return GWI_WHY(why, GW_ENONFINITE, "wave.amplitude", "must be finite");
    if (!gwi_body_finite(w->phase, 6 * w->n)) return GWI_WHY(why, GW_ENONFINITE, "wave.phase", "must be finite");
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
    size_t o_unit, o_ra, o_rb, o_rc, o_wave, o_wac, o_was, o_y, o_y0, o_w, o_yt, o_yk, o_yo, o_ys, o_yc, bytes;
    int cws; /* the contact integrator's vectors are placed (o_yc) */
} gwi_layout;

/* The field of a gw_sim_params set that gwi_sim_params_in refused with st
 * (its rule: every field finite, then dt > 0). */
static gw_status sim_params_why(const gw_sim_params *p, gw_status st, gw_reason *why)
{
    if (p->struct_size != sizeof *p)
        return GWI_WHY(why, st, "p.struct_size", "must be sizeof(gw_sim_params) (gw_sim_params_init)");
    if (!GWI_FINITE(p->dt)) return GWI_WHY(why, st, "p.dt", "must be finite");
    if (!GWI_FINITE(p->pitch0)) return GWI_WHY(why, st, "p.pitch0", "must be finite");
    if (!GWI_FINITE(p->pitch_rate0)) return GWI_WHY(why, st, "p.pitch_rate0", "must be finite");
    if (!GWI_FINITE(p->precession0)) return GWI_WHY(why, st, "p.precession0", "must be finite");
    if (!GWI_FINITE(p->precession_rate0)) return GWI_WHY(why, st, "p.precession_rate0", "must be finite");
    if (!(p->dt > GWI_R(0.0))) return GWI_WHY(why, st, "p.dt", "must be > 0");
    return GWI_WHY(why, st, "p", "is refused");
}

static gw_status check_all(const gw_sim_params *p, const gw_body_params *body,
                           const gw_unit_params *units, size_t nunits, const gw_body_wave *wave,
                           gwi_layout *L, gw_reason *why)
{
    gw_status st;
    size_t u, i, off;
    gw_sim_params spc;
    gwi_why_clear(why);
    if (!p) return GWI_WHY(why, GW_EINVAL, "p", "must not be NULL");
    st = gwi_sim_params_in(&spc, p);
    if (st != GW_OK) return sim_params_why(p, st, why);
    p = &spc;
    if (!GWI_FINITE(p->dt)) return GWI_WHY(why, GW_ENONFINITE, "p.dt", "must be finite");
    if (!(p->dt > GWI_R(0.0))) return GWI_WHY(why, GW_EINVAL, "p.dt", "must be > 0");
    GWI_TRY(st = body_check(body, why));
    if (nunits > GW_MAX_UNITS) return GWI_WHY(why, GW_ESIZE, "nunits", "must be <= GW_MAX_UNITS");
    if (nunits > 0 && !units) return GWI_WHY(why, GW_EINVAL, "units", "must not be NULL when nunits > 0");
    memset(L, 0, sizeof *L);
    for (u = 0; u < nunits; ++u) {
        GWI_TRY(st = unit_check(&units[u], (int)u, why));
        if (units[u].gyro->spin_mode == GW_SPIN_FREE) L->nfree++;
    }
    GWI_TRY(check_wave(wave, why));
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
    /* the contact integrator's vectors, when a unit has a finite end stop
     * or its PTO set a finite torque_max: the integrator takes a step at
     * the stop and one in which a rating starts or stops clipping. Not
     * otherwise (the issue 12 size target; a rating made finite only after
     * creation, by gw_body_sim_set_pto, gw_body_sim_set_pto_law or a
     * controller's law, keeps the 8 uniform substeps across the kink:
     * docs/physics.md section 4) */
    L->o_yc = off;
    for (u = 0; u < nunits; ++u)
        if (units[u].gyro->precession_limit < (gw_real)INFINITY ||
            (units[u].pto && units[u].pto->torque_max < (gw_real)INFINITY))
            L->cws = 1;
    if (L->cws) off += GWI_UP((size_t)GWI_CONTACT_VECS * (L->ny + L->nw) * sizeof(gw_real));
    L->bytes = off;
    return GW_OK;
}

gw_status gw_body_sim_workspace_size(const gw_sim_params *p, const gw_body_params *body,
                                     const gw_unit_params *units, size_t nunits,
                                     const gw_body_wave *wave, size_t *bytes)
{
    gwi_layout L;
    if (!bytes) return GW_EINVAL;
    GWI_TRY(check_all(p, body, units, nunits, wave, &L, NULL));
    *bytes = L.bytes;
    return GW_OK;
}


/* ------------------------------------------------------------------ */
/* creation                                                              */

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
    un->nsub = gwi_body_stop_substeps(un, dt);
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
    s->poff = (unsigned char)(s->nrot > 0 ? 3 * s->rot[nt] : 0);
    s->pstr = (unsigned char)(s->nrot > 1 ? 3 * (s->rot[nt + 1] - s->rot[nt]) : 3);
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

/* Column pos of the stepped radiation's B and C from the model's state i0
 * (B's rows and C's columns of the active DOFs). */
static void rad_column(gw_body_sim *s, const gw_radiation_mimo *r, size_t pos, size_t i0)
{
    const size_t n = s->nrad, na = s->na;
    size_t i;
    for (i = 0; i < na; ++i) {
        s->rb[pos * na + i] = r->b[i0 * 6 + s->act[i]];
        s->rc[pos * na + i] = r->c[(size_t)s->act[i] * n + i0];
    }
}

static void setup_radiation(gw_body_sim *s, const gw_radiation_mimo *r)
{
    const size_t n = s->nrad;
    size_t k, pos = 0;
    s->npairs = 0;
    if (n == 0) return;
    if (!s->modal) {
        memcpy(s->ra, r->a, n * n * sizeof(gw_real));
        for (k = 0; k < n; ++k) rad_column(s, r, k, k);
    } else {
        /* the 2x2 blocks first, then the 1x1 ones, each state's B and C
         * column moved with it (no permutation array on the stack: 1 KB of
         * size_t for 256 states on a Cortex-M4F until session 8) */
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
            rad_column(s, r, pos++, i0);
            rad_column(s, r, pos++, i0 + 1);
            s->npairs++;
        }
        for (b = 0; b < nb; ++b) {
            size_t i0 = start[b];
            if (size[b] != 1) continue;
            s->ra[2 * s->npairs + pos] = r->a[i0 * n + i0];
            rad_column(s, r, pos++, i0);
        }
    }
}

gw_status gw_body_sim_init_static(const gw_sim_params *p, const gw_body_params *body,
                                  const gw_unit_params *units, size_t nunits,
                                  const gw_body_wave *wave, void *mem, size_t bytes,
                                  gw_body_sim **out)
{
    gwi_layout L;
    gw_body_sim *s;
    unsigned char *base = (unsigned char *)mem;
    size_t i, j, u, k, na, nfree = 0;
    if (!mem || !out) return GW_EINVAL;
    if (((uintptr_t)mem & (uintptr_t)(GW_BODY_ALIGN - 1)) != 0) return GW_EINVAL;
    GWI_TRY(check_all(p, body, units, nunits, wave, &L, NULL));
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
    s->cws = (unsigned char)L.cws;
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
            if (s->bv[i * na + j] != GWI_R(0.0)) s->has_bv = 1;
            if (cij != cji) s->has_ca = 1;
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
    gwi_body_wave_sync(s);
    gwi_body_audit_span(s);
    s->magic = GWI_BODY_MAGIC;
    s->self = s;
    *out = s;
    return GW_OK;
}

gw_status gw_body_sim_check_reason(const gw_sim_params *p, const gw_body_params *body,
                                   const gw_unit_params *units, size_t nunits, const gw_body_wave *wave,
                                   gw_reason *why)
{
    gwi_why_clear(why);
    gwi_layout L;
    GWI_TRY(check_all(p, body, units, nunits, wave, &L, why));
    if (!GWI_HAVE_HEAP) return GWI_WHY(why, GW_EUNSUP, "", "no heap in this build (GW_NO_HEAP): use gw_body_sim_init_static");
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
    GWI_TRY(st = check_all(p, body, units, nunits, wave, &L, NULL));
    if (!GWI_HAVE_HEAP) return GW_EUNSUP; /* as gw_body_sim_check_reason */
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

void gw_body_sim_free(gw_body_sim *s)
{
    if (gwi_body_live(s) != GW_OK || !s->heap) return;
    s->magic = 0;
    s->self = NULL;
    gwi_free(s);
}
