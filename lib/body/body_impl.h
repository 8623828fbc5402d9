/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The six-DOF body's private definitions, shared by the files of lib/body
 * (not installed, not exported): struct gw_body_sim and the records in its
 * block, the energy-integral slots, and the hidden functions one file of
 * the module calls in another (body.c: parameters, layout and creation;
 * body_step.c: right-hand side, RK4 and stepping; body_api.c: setters and
 * getters; body_io.c: trajectories and state save/restore).
 */
#ifndef GW_BODY_IMPL_H
#define GW_BODY_IMPL_H

#include <stdint.h>
#include <string.h>

#include "common/gw_internal.h"
#include "common/reason_private.h"
#include "engine/engine.h"
#include "pto/pto_internal.h"
#include <gyrowec/body.h>
#include <gyrowec/body_io.h>
#include "body/body_internal.h"

#define GWI_BODY_MAGIC 0x67774231u /* "gwB1" */
#define GWI_NG_MAX (6 + GW_MAX_UNITS)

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
    unsigned char has_bv;   /* B_v (active DOFs) not all zero */
    unsigned char has_ca;   /* C (active DOFs) not symmetric; these two sit in act's padding */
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
    gw_real *ra, *rb, *rc;  /* radiation: A (modal blocks or dense), B (nrad x na), C (stored transposed, nrad x na) */
    gwi_wcomp *wave;
    gw_real *wac, *was;     /* nwave x na: amplitude cos(phase), amplitude sin(phase) */
    /* w: the nw energy integrals; after ys (aligned to GW_BODY_ALIGN), when
     * cws, the end-stop contact integrator's GWI_CONTACT_VECS x (ny + nw)
     * reals (engine_contact.c; it also locates PTO saturation switches) */
    gw_real *y, *y0, *w, *yt, *yk, *yo, *ys;
    /* the integrals stepped (gwi_body_audit_span): bit k of wneed for slot
     * k, their slots in wsel[0 .. nws); the others are identically zero in
     * this configuration and keep their value (zero from a reset), except a
     * lossless unit's U_GEN and U_MEL, which equal its U_PTO and U_MOT bit
     * for bit (eta = 1) and are copied from them after each step */
    uint32_t wneed;
    /* the rotational active DOFs' rows of every unit's mount R (any subset of
     * roll, pitch, yaw is evenly spaced): row i of them is R + poff + pstr i,
     * i < nrot (body.c setup_solve; these two sit in wneed's padding);
     * cws: the contact integrator's vectors are there (some unit has a
     * finite end stop or was created with a finite torque_max; body.c) */
    unsigned char poff, pstr, cws;
    size_t nws;
    unsigned char wsel[GWI_NW_MAX];
#if GWI_LONG_RUN
    gw_real wlo[GWI_NW_MAX]; /* the compensations of w (engine.h gwi_acc_add) */
#endif
};

/* The live-handle check of every call on a simulator (gw_sim's rule):
 * GW_EINVAL for NULL, GW_ESTATE for a block that is not a live simulator
 * at this address (zeroed, freed, copied with memcpy). */
static inline gw_status gwi_body_live(const gw_body_sim *s)
{
    if (!s) return GW_EINVAL;
    return (s->magic == GWI_BODY_MAGIC && s->self == s) ? GW_OK : GW_ESTATE;
}

static inline int gwi_body_finite(const gw_real *a, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        if (!GWI_FINITE(a[i])) return 0;
    return 1;
}

/* End-stop substeps of a unit (the engine's rule). */
static inline size_t gwi_body_stop_substeps(const gwi_unit *un, gw_real dt)
{
    return gwi_stop_substeps(un->stop_k / un->ie, dt);
}

/* Unit u's integral k (U_*); u = nu: the sum over the units. */
static inline gw_real gwi_body_unit_w(const gw_body_sim *s, size_t u, int k)
{
    gw_real t = GWI_R(0.0);
    size_t i;
    if (u < s->nu) return s->w[W_HULL + GWI_UW * u + (size_t)k];
    for (i = 0; i < s->nu; ++i) t += s->w[W_HULL + GWI_UW * i + (size_t)k];
    return t;
}

/* body_step.c */
/** Brings the stepped integrals (wneed, wsel, nws) up to what the
 *  configuration needs (never fewer than now; gw_body_sim_reset clears
 *  wneed first). Cheap when nothing changed: gw_body_sim_step calls it. */
void gwi_body_audit_span(gw_body_sim *s);
/** The wave phasors at s->step_count (exact phase). */
void gwi_body_wave_sync(gw_body_sim *s);
/** Per-unit torques, powers and moments at the current state and time
 *  (the right-hand side evaluated in the scratch s->yk); ua: GW_MAX_UNITS. */
void gwi_body_unit_aux(const gw_body_sim *s, gwi_uaux *ua);
/** Kinetic + potential energy of the state y (PTO spring excluded). */
gw_real gwi_body_mech_energy(const gw_body_sim *s, const gw_real *y);

/* body_io.c: one row of body_io.h channels; the getters use it too. */
void gwi_body_sample(const gw_body_sim *s, unsigned long mask, gw_real *row);
/** The channels t, x, v of mask into row; returns the columns written. */
size_t gwi_body_sample_txv(const gw_body_sim *s, unsigned long mask, gw_real *row);

#endif /* GW_BODY_IMPL_H */
