/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Private layout of the pitch-only simulator, shared by its translation
 * units (as CVODE's cvode_impl.h): sim.c (parameters, checks, workspace,
 * creation), sim_step.c (right-hand side, RK4, substeps, gw_sim_step),
 * sim_api.c (setters and getters) and sim_snapshot.c (save/restore hooks).
 * Not installed; nothing here is exported from the shared library.
 */
#ifndef GW_SIM_IMPL_H
#define GW_SIM_IMPL_H

#include <stdint.h>
#include <string.h>

#include "common/gw_internal.h"
#include "common/reason_private.h"
#include "cummins/cummins_internal.h"
#include "gyro/gyro_internal.h"
#include "engine/engine.h"
#include "pto/pto_internal.h"
#include "sim/sim_internal.h"

#define GWI_SIM_MAGIC 0x67775331u /* "gwS1" */

/* Energy integrals, offset from Y_EN. The fixed head y[0 .. Y_X) has a
 * compile-time length, so the RK4 loops over it are unrolled. */
enum { W_EXC = 0, W_PTO, W_RAD, W_LOSS, W_MOT, W_STOP, W_FRIC, W_DRAG, W_GEN, W_MEL, W_COUNT };
/* Only the first s->nwa integrals are stepped (audit_span): the others are
 * identically zero in the simulator's configuration (no stop, no friction,
 * no drag), or, with lossless electrics, W_GEN and W_MEL equal W_PTO and
 * W_MOT bit for bit (eta = 1: eta P+ + (P - P+) / eta = P) and are read
 * from them. */
/* W_FRIC: bearing friction loss (also inside W_LOSS); W_GEN: generator
 * electrical energy; W_MEL: spin-motor electrical energy; W_DRAG: the
 * quadratic drag's loss (a term of its own). Firmware built with
 * GW_NO_ENERGY_AUDIT carries none of them (docs/embedding.md): the state is
 * the mechanics and the radiation only. */
#ifdef GW_NO_ENERGY_AUDIT
#  define GWI_NW 0
#  define GWI_NWA(s) ((void)(s), (size_t)0)
#else
#  define GWI_NW W_COUNT
#  define GWI_NWA(s) ((s)->nwa) /* the integrals stepped (audit_span) */
#endif

/* State vector layout. */
enum {
    Y_D = 0,   /* pitch delta [rad] */
    Y_DD = 1,  /* pitch rate [rad/s] */
    Y_E = 2,   /* precession eps [rad] */
    Y_ED = 3,  /* precession rate [rad/s] */
    Y_W = 4,   /* spin rate phi' relative to the gimbal, as the deviation from its initial
                  value (omega_held) [rad/s]: a small state rounds finely in float */
    Y_EN = 5,  /* the energy integrals (GWI_NW of them) */
    Y_X = 5 + GWI_NW /* radiation states (order of them) */
};
_Static_assert(Y_EN + GWI_NW == Y_X, "state layout");
#define GWI_NY_MAX (Y_X + GW_MAX_RAD_ORDER)

/* The substep constants (GWI_STOP_*, GWI_DAMP_H, GWI_SAT_SUB) are the engine's (engine/engine.h). */

typedef struct gwi_wave_comp {
    gw_real amp, omega, phase;
    gw_real ch, sh; /* cos, sin of omega dt/2 */
    gw_real c1, s1; /* cos, sin of omega dt */
    gw_real cn, sn; /* cos, sin of omega t_k + phase at the current step k */
} gwi_wave_comp;


/* Quantities derived in the right-hand side besides the derivatives. */
typedef struct gwi_aux {
    gw_real mu, hull_force, pto_torque, stop_torque, motor_torque, pitch_acc;
    gw_real pto_damping, fric_torque, spin, motor_power;
} gwi_aux;

struct gw_sim {
    unsigned magic;
    const struct gw_sim *self; /* == this object: a block copied with memcpy is detected */
    int heap;         /* 1: made by gw_sim_create (gw_sim_free frees it) */
    int stopped;      /* non-finite state seen: stays stopped until reset */
    int has_gyro;
    int model, spin_mode;
    int modal;
    int rad4; /* order 4, modal, with 1 or 2 pairs (rad_rhs unrolled); 0 otherwise (derived) */
    size_t nrad, npairs, ny, nwave;
    uint64_t step_count; /* 64-bit: no wrap on a 32-bit target (497 days at dt 0.01) */
    gw_real dt;
    /* hull */
    gw_real m0, inv_m0, g, bv;
    /* gyro */
    gw_real ieps, inv_ieps, J, ia, iz, kc, mr, inv_mr, omega_held, H, limit;
    gw_real hkc, jiz; /* kc / 2, J + iz (derived, FULL model) */
    gw_real stop_k, stop_beta;
    size_t nsub; /* RK4 substeps per step while in (or near) contact */
    /* PTO: the law in effect, and the law the simulator was told
     * (gw_sim_set_pto / gw_sim_set_pto_law); a law source (the controller
     * glue, lib/control/control_sim.c) may replace the law at each step */
    gw_pto_law law, told;
    gwi_law_fn law_fn;
    void *law_user;
    int restart; /* reset since the law source last ran */
    /* losses (the engine's loss model), quadratic hull drag */
    gwi_loss loss;
    gw_real bq;
    gw_real ext_moment;
    gw_real ext_torque; /* commanded PTO torque added to the law (gw_sim_set_pto_torque) */
    /* radiation: modal form (pairs first, then 1x1) or dense A (ra: last) */
    gw_real rb[GW_MAX_RAD_ORDER], rc[GW_MAX_RAD_ORDER];
    gw_real y[GWI_NY_MAX], y0[GWI_NY_MAX];
    /* compensations of the energy integrals y[Y_EN ..] (engine.h
     * gwi_acc_add; 0 in the double build) */
    gw_real wlo[GWI_NW > 0 ? GWI_NW : 1];
    size_t nwa; /* energy integrals stepped (audit_span) */
    gwi_stats stats;
    gwi_wave_comp *wave;
    /* last: 1 KB in float, which would put the fields after it (y, the
     * statistics) beyond the +-1020 B offsets of the FPU's loads and stores
     * (an address add per access on a Cortex-M4F) */
    gw_real ra[GW_MAX_RAD_ORDER * GW_MAX_RAD_ORDER];
};

_Static_assert(sizeof(gwi_wave_comp) <= 9u * sizeof(gw_real), "GW_SIM_WORKSPACE_BYTES per component");

#define GWI_ALIGN_UP(x) (((x) + (size_t)(GW_SIM_ALIGN - 1)) & ~(size_t)(GW_SIM_ALIGN - 1))

_Static_assert(GWI_ALIGN_UP(sizeof(gw_sim)) <= GW_SIM_WORKSPACE_BYTES(0), "GW_SIM_WORKSPACE_BYTES base");

/* sim.c: substeps that resolve the contact: w_s (dt / nsub) <= GWI_STOP_WH. */
size_t gwi_sim_stop_substeps(const gw_sim *s);

/* sim.c: gwi_sim_params_in (gw_internal.h) naming a refused field in why
 * (may be NULL): "p.dt", "p.struct_size", "p". */
gw_status gwi_sim_params_in_why(gw_sim_params *dst, const gw_sim_params *src, gw_reason *why);

/* sim.c: the energy integrals the configuration needs stepped (see
 * W_COUNT); grow: never fewer than now. */
void gwi_sim_audit_span(gw_sim *s, int grow);

/* sim.c: the law of a (validated) PTO set, or the free gimbal's (NULL). */
void gwi_sim_set_pto_gains(gw_sim *s, const gw_pto_params *pto);

/* sim_step.c: wave phasors at step s->step_count (exact). */
void gwi_sim_wave_sync(gw_sim *s);

/* sim_step.c: the right-hand side at the current state and time, with the
 * derived quantities (the getters); dy has GWI_NY_MAX entries. Returns the
 * excitation moment at the current step. */
gw_real gwi_sim_rhs_now(const gw_sim *s, gw_real *dy, gwi_aux *aux);

#endif /* GW_SIM_IMPL_H */
