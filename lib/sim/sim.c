/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Coupled hull + gyro + PTO simulator: one classical RK4 over the hull
 * (pitch, pitch rate), the gimbal (precession, precession rate), the spin
 * rate (FREE mode), the radiation states and the energy integrals, so the
 * energy balance closes to the integrator's truncation error
 * (docs/physics.md sections 2 and 5). The radiation state space is stepped
 * block by block when A is block diagonal with 1x1/2x2 blocks (cost linear
 * in the order), densely otherwise. The object and the copied wave live in
 * one caller- or malloc-provided block; stepping never allocates.
 *
 * This file: parameters, checks, workspace, creation. The layout is in
 * sim_impl.h, the stepping in sim_step.c, the setters and getters in
 * sim_api.c, the save/restore hooks in sim_snapshot.c.
 */
#include <stdlib.h>

#include "common/error_private.h"
#include "sim/sim_impl.h"

/* The energy integrals the configuration needs stepped (see W_COUNT);
 * grow: never fewer than now (a running audit keeps what it has). When
 * W_GEN and W_MEL start to be stepped they start from W_PTO and W_MOT,
 * whose values they had. */
void gwi_sim_audit_span(gw_sim *s, int grow)
{
#ifndef GW_NO_ENERGY_AUDIT
    size_t n;
    if (!(s->loss.eta_g == GWI_R(1.0) && s->loss.eta_m == GWI_R(1.0))) n = W_COUNT;
    else if (s->bq > GWI_R(0.0)) n = W_DRAG + 1;
    else if (s->loss.has_fric) n = W_FRIC + 1;
    else if (s->limit < (gw_real)INFINITY) n = W_STOP + 1;
    else n = W_MOT + 1;
    if (grow && n < s->nwa) n = s->nwa;
    if (s->nwa <= W_GEN && n > W_GEN) {
        s->y[Y_EN + W_GEN] = s->y[Y_EN + W_PTO];
        s->wlo[W_GEN] = s->wlo[W_PTO];
        s->y[Y_EN + W_MEL] = s->y[Y_EN + W_MOT];
        s->wlo[W_MEL] = s->wlo[W_MOT];
    }
    s->nwa = n;
#else
    (void)grow;
    s->nwa = 0;
#endif
}

/* ------------------------------------------------------------------ */
/* creation                                                              */

gw_status gw_sim_params_init(gw_sim_params *p)
{
    if (!p) return GW_EINVAL;
    memset(p, 0, sizeof *p);
    p->struct_size = sizeof *p;
    p->dt = GWI_R(0.01);
    return GW_OK;
}

#define SIM_REALS(X, A) \
    X(A, dt, 0) X(A, pitch0, 0) X(A, pitch_rate0, 0) X(A, precession0, 0) X(A, precession_rate0, 0)
GWI_REAL_FIELDS(sim_reals, gw_sim_params, "p.", SIM_REALS);
_Static_assert(sizeof(gw_sim_params) <= 256, "gwi_real_fields offsets");

/* Non-finite first, then dt's range; fields relative to gw_sim_create's
 * argument "p". */
static gw_status sim_validate(const gw_sim_params *p, gw_reason *why)
{
    GWI_TRY(gwi_check_reals(p, &sim_reals, why));
    if (!(p->dt > GWI_R(0.0))) return GWI_WHY(why, GW_EINVAL, "p.dt", "must be > 0");
    return GW_OK;
}

gw_status gwi_sim_params_in_why(gw_sim_params *dst, const gw_sim_params *src, gw_reason *why)
{
    (void)gw_sim_params_init(dst); /* NULL: GW_EINVAL, nothing written */
    GWI_TRY(GWI_PARAMS_IN(dst, src, GWI_LAYOUT_SAME(gw_sim_params), why, "p", "p.struct_size",
                          "must be sizeof(gw_sim_params) (set by gw_sim_params_init)"));
    return sim_validate(dst, why);
}

gw_status gwi_sim_params_in(gw_sim_params *dst, const gw_sim_params *src)
{
    return gwi_sim_params_in_why(dst, src, NULL);
}

gw_status gw_sim_params_check_reason(const gw_sim_params *p, gw_reason *why)
{
    gwi_why_clear(why);
    gw_sim_params tmp;
    return gwi_sim_params_in_why(&tmp, p, why);
}

/* The PTO set's check, with its field named by the pto module ("pto.damping"). */
static gw_status pto_in(gw_pto_params *dst, const gw_pto_params *src, gw_reason *why)
{
    return gwi_pto_params_in_why(dst, src, why);
}

/* The caller's sets copied (any accepted struct_size) and validated; gyro
 * and pto point into it or are NULL. The hull set (its one accepted layout
 * is the current one: a copy would hold the caller's bits) is validated
 * where it is: a copy would put its radiation model, 1.2 KB in float, on
 * the stack of every set-up call. */
typedef struct sim_in {
    gw_sim_params p;
    const gw_hull_params *hull;
    gw_gyro_params gyro_v;
    gw_pto_params pto_v;
    const gw_gyro_params *gyro;
    const gw_pto_params *pto;
} sim_in;

/* Everything gw_sim_create checks, in its order (the status create gives);
 * why (may be NULL) names the first refused field. */
static gw_status check_all(const gw_sim_params *p, const gw_hull_params *hull,
                           const gw_gyro_params *gyro, const gw_pto_params *pto,
                           const gw_wave *wave, size_t *bytes, sim_in *in, gw_reason *why)
{
    GWI_TRY(gwi_sim_params_in_why(&in->p, p, why));
    GWI_TRY(gwi_hull_params_check_why(hull, why));
    in->hull = hull;
    in->gyro = NULL;
    in->pto = NULL;
    if (gyro) {
        GWI_TRY(gwi_gyro_params_in_why(&in->gyro_v, gyro, why));
        in->gyro = &in->gyro_v;
    }
    if (pto) {
        GWI_TRY(pto_in(&in->pto_v, pto, why));
        in->pto = &in->pto_v;
    }
    if (wave) {
        /* the count first: a caller's array of more components than the
         * address space holds cannot exist, so it is not read */
        if (wave->n > (SIZE_MAX - 2 * GW_SIM_ALIGN - sizeof(gw_sim)) / sizeof(gwi_wave_comp))
            return GWI_WHY(why, GW_ESIZE, "wave.n", "is too large for the address space");
        GWI_TRY(gw_wave_check_reason(wave, why));
    }
    *bytes = GWI_ALIGN_UP(sizeof(gw_sim)) + (wave ? wave->n : 0) * sizeof(gwi_wave_comp);
    return GW_OK;
}

gw_status gw_sim_check_reason(const gw_sim_params *p, const gw_hull_params *hull, const gw_gyro_params *gyro,
                              const gw_pto_params *pto, const gw_wave *wave, gw_reason *why)
{
    gwi_why_clear(why);
    size_t bytes = 0;
    sim_in in;
    GWI_TRY(check_all(p, hull, gyro, pto, wave, &bytes, &in, why));
    if (!GWI_HAVE_HEAP) return GWI_WHY(why, GW_EUNSUP, "gw_sim_create", "GW_NO_HEAP build: use gw_sim_init_static");
    return GW_OK;
}

gw_status gw_sim_workspace_size(const gw_sim_params *p, const gw_hull_params *hull,
                                const gw_gyro_params *gyro, const gw_pto_params *pto,
                                const gw_wave *wave, size_t *bytes)
{
    size_t b = 0;
    sim_in in;
    if (!bytes) return GW_EINVAL;
    GWI_TRY(check_all(p, hull, gyro, pto, wave, &b, &in, NULL));
    *bytes = b;
    return GW_OK;
}

/* Copies the radiation model into s, in modal (pairs first) or dense form.
 * Out of line in a size build (inlined into its one caller it costs 40 B
 * more at -Os, float). */
#if defined(__GNUC__) && defined(__OPTIMIZE_SIZE__)
__attribute__((noinline))
#endif
static void setup_radiation(gw_sim *s, const gw_radiation *r)
{
    gwi_rad_blocks bl;
    size_t n = r->order, k, pos = 0, ia = 0, sz;
    s->nrad = n;
    s->npairs = 0;
    s->modal = 1;
    if (n == 0) return;
    gwi_radiation_blocks(r, &bl);
    if (!bl.modal) {
        s->modal = 0;
        memcpy(s->ra, r->a, n * n * sizeof(gw_real));
        memcpy(s->rb, r->b, n * sizeof(gw_real));
        memcpy(s->rc, r->c, n * sizeof(gw_real));
        return;
    }
    /* the 2x2 blocks first (row-major entries), then the 1x1 */
    for (sz = 2; sz >= 1; --sz) {
        for (k = 0; k < bl.nblocks; ++k) {
            size_t i = bl.start[k], r0, c0;
            if (bl.size[k] != sz) continue;
            for (r0 = 0; r0 < sz; ++r0) {
                for (c0 = 0; c0 < sz; ++c0) s->ra[ia++] = r->a[(i + r0) * n + i + c0];
                s->rb[pos] = r->b[i + r0];
                s->rc[pos] = r->c[i + r0];
                pos++;
            }
            if (sz == 2) s->npairs++;
        }
    }
    s->rad4 = (n == 4 && (s->npairs == 1 || s->npairs == 2)) ? (int)s->npairs : 0;
}

/* Substeps that resolve the contact: w_s (dt / nsub) <= GWI_STOP_WH. */
size_t gwi_sim_stop_substeps(const gw_sim *s) { return gwi_stop_substeps(s->stop_k * s->inv_ieps, s->dt); }

/* The law of a (validated) PTO set, or the free gimbal's (NULL). */
void gwi_sim_set_pto_gains(gw_sim *s, const gw_pto_params *pto)
{
    if (pto) gwi_pto_law_of(pto, &s->told);
    else (void)gw_pto_law_init(&s->told);
    if (!s->law_fn) s->law = s->told;
}

gw_status gw_sim_init_static(const gw_sim_params *p, const gw_hull_params *hull,
                             const gw_gyro_params *gyro, const gw_pto_params *pto,
                             const gw_wave *wave, void *mem, size_t bytes, gw_sim **out)
{
    size_t need = 0, i;
    gw_sim *s;
    if (!mem || !out) return GW_EINVAL;
    if (((uintptr_t)mem & (uintptr_t)(GW_SIM_ALIGN - 1)) != 0) return GW_EINVAL;
    sim_in in;
    GWI_TRY(check_all(p, hull, gyro, pto, wave, &need, &in, NULL));
    if (bytes < need) return GW_ENOMEM;
    p = &in.p;
    hull = in.hull;
    gyro = in.gyro;
    pto = in.pto;

    s = (gw_sim *)mem;
    memset(s, 0, sizeof *s);
    s->dt = p->dt;
    s->m0 = hull->inertia + hull->a_inf;
    s->inv_m0 = GWI_R(1.0) / s->m0;
    s->g = hull->restoring;
    s->bv = hull->linear_damping;
    setup_radiation(s, &hull->radiation);
    s->ny = Y_X + s->nrad;
    s->limit = (gw_real)INFINITY;
    (void)gw_pto_law_init(&s->told);
    s->law = s->told;
    gwi_loss_default(&s->loss);
    if (gyro) {
        s->has_gyro = 1;
        s->model = (int)gyro->model;
        s->spin_mode = (int)gyro->spin_mode;
        s->J = gyro->spin_inertia;
        s->ieps = gyro->transverse_inertia + gyro->gimbal_inertia[0];
        s->inv_ieps = GWI_R(1.0) / s->ieps;
        s->ia = gyro->transverse_inertia + gyro->gimbal_inertia[1];
        s->iz = gyro->gimbal_inertia[2];
        s->kc = GWI_R(2.0) * (s->J + s->iz - s->ia);
        s->hkc = GWI_R(0.5) * s->kc;
        s->jiz = s->J + s->iz;
        s->mr = s->m0 + s->ia;
        s->inv_mr = GWI_R(1.0) / s->mr;
        s->omega_held = gyro->spin_speed;
        s->H = s->J * gyro->spin_speed;
        s->limit = gyro->precession_limit;
        s->stop_k = s->ieps * GWI_STOP_W * GWI_STOP_W;
        s->stop_beta = GWI_STOP_BETA;
        s->nsub = gwi_sim_stop_substeps(s);
        gwi_sim_set_pto_gains(s, pto);
    }
    s->nwave = wave ? wave->n : 0;
    s->wave = (gwi_wave_comp *)(void *)((unsigned char *)mem + GWI_ALIGN_UP(sizeof(gw_sim)));
    for (i = 0; i < s->nwave; ++i) {
        const gw_wave_component *c = &wave->components[i];
        gwi_wave_comp *w = &s->wave[i];
        w->amp = c->amplitude;
        w->omega = c->omega;
        w->phase = c->phase;
        w->ch = gwi_cos(GWI_R(0.5) * c->omega * p->dt);
        w->sh = gwi_sin(GWI_R(0.5) * c->omega * p->dt);
        w->c1 = gwi_cos(c->omega * p->dt);
        w->s1 = gwi_sin(c->omega * p->dt);
    }
    s->y0[Y_D] = p->pitch0;
    s->y0[Y_DD] = p->pitch_rate0;
    if (gyro) {
        s->y0[Y_E] = p->precession0;
        s->y0[Y_ED] = p->precession_rate0;
        s->y0[Y_W] = GWI_R(0.0); /* deviation from omega_held = spin_speed */
    }
    memcpy(s->y, s->y0, sizeof s->y);
    gwi_sim_audit_span(s, 0);
    gwi_sim_wave_sync(s);
    s->magic = GWI_SIM_MAGIC;
    s->self = s;
    *out = s;
    return GW_OK;
}

gw_status gw_sim_create(const gw_sim_params *p, const gw_hull_params *hull,
                        const gw_gyro_params *gyro, const gw_pto_params *pto,
                        const gw_wave *wave, gw_sim **out)
{
    size_t bytes = 0;
    gw_status st;
    void *mem;
    gw_sim *s = NULL;
    sim_in in;
    if (!out) return GW_EINVAL;
    GWI_TRY(st = check_all(p, hull, gyro, pto, wave, &bytes, &in, NULL));
    if (!GWI_HAVE_HEAP) return GW_EUNSUP; /* GW_NO_HEAP build: use gw_sim_init_static */
    /* malloc's alignment (>= 16 on the supported ABIs) satisfies GW_SIM_ALIGN */
    mem = gwi_malloc(bytes);
    if (!mem) return GW_ENOMEM;
    st = gw_sim_init_static(p, hull, gyro, pto, wave, mem, bytes, &s);
    if (st != GW_OK) {
        gwi_free(mem);
        return st;
    }
    s->heap = 1;
    *out = s;
    return GW_OK;
}

void gw_sim_free(gw_sim *s)
{
    if (gwi_sim_live(s) != GW_OK || !s->heap) return;
    s->magic = 0;
    s->self = NULL;
    gwi_free(s);
}
