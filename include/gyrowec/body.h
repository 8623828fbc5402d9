/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file body.h
 * @brief Six-DOF hull with 1..GW_MAX_UNITS gyro units and MIMO radiation,
 *        fixed-step RK4 (runtime tier).
 *
 * Added in v0.2 (docs/api-changes.md); model, equations and energy:
 * docs/body.md. DOF order surge, sway, heave, roll, pitch, yaw; 6x6
 * matrices row-major, SI, about the BEM reference point.
 *
 * Model (docs/body.md): (M + A_inf) v' + mu + B_v v + C x = f_exc + f_ext +
 * sum_u f_u on the active DOFs, MIMO radiation z' = A z + B v, mu = C z;
 * each unit's moment on the hull f_u = -R_u (l' + w x l) with the unit's
 * angular momentum l of the FULL, REDUCED or LINEAR kinetic energy; the
 * precession by Lagrange with the PTO law of pto.h and the end stop of
 * sim.h. One classical RK4 step (with lib/sim's substeps at end stops,
 * saturation switches and stiff damping: the stepping engine shared with
 * gw_sim), one solve of the generalised mass matrix per stage (gimbal rows
 * directly, at most a 3 x 3 rotational system), no heap after creation.
 *
 * Memory: gw_body_sim_workspace_size() / gw_body_sim_init_static() place the
 * simulator in caller memory (GW_BODY_ALIGN aligned);
 * GW_BODY_WORKSPACE_BYTES() bounds the size at compile time.
 * Thread safety: a simulator is used by one thread at a time; distinct
 * simulators are independent (no global state).
 *
 * Live handles: every call taking a gw_body_sim checks, cheaply, that it is
 * a live simulator at its own address (a magic number and a self-pointer):
 * NULL gives GW_EINVAL; a zeroed, freed or memcpy'd block gives GW_ESTATE
 * (and is not touched). Move a simulator with gw_body_sim_save_state() /
 * gw_body_sim_restore_state() (body_io.h), never with memcpy.
 */
#ifndef GYROWEC_BODY_H
#define GYROWEC_BODY_H

#include "common.h"
#include "gyro.h"
#include "pto.h"
#include "sim.h"

#ifdef __cplusplus
extern "C" {
#endif

/** @name DOF mask bits (gw_body_params.dof_mask), in the order of x and v */
/** @{ */
#define GW_DOF_SURGE 0x01u
#define GW_DOF_SWAY  0x02u
#define GW_DOF_HEAVE 0x04u
#define GW_DOF_ROLL  0x08u
#define GW_DOF_PITCH 0x10u
#define GW_DOF_YAW   0x20u
#define GW_DOF_ALL   0x3Fu
/** @} */

/** Most gyro units one body can carry. */
#define GW_MAX_UNITS 4

/** Most radiation states of a gw_radiation_mimo (bounds the workspace arithmetic). */
#define GW_BODY_MAX_RAD_ORDER 256

/** Alignment [bytes] that gw_body_sim_init_static() requires of its memory. */
#define GW_BODY_ALIGN 16

/** Bytes of the fixed part of the simulator object (an upper bound for the
 *  precision of the build, checked at compile time inside the library;
 *  the float build's object is smaller). */
#ifdef GW_USE_FLOAT
#  define GW_BODY_FIXED_BYTES 1176
#else
#  define GW_BODY_FIXED_BYTES 1664
#endif

/** Bytes per gyro unit inside the simulator (an upper bound, checked at compile time). */
#ifdef GW_USE_FLOAT
#  define GW_BODY_UNIT_BYTES 232
#else
#  define GW_BODY_UNIT_BYTES 376
#endif

/**
 * Upper bound of gw_body_sim_workspace_size() at compile time, for a static
 * buffer in firmware: @p order radiation states (dense or block diagonal),
 * @p nunits gyro units, @p ncomponents wave components, any DOF mask and
 * spin modes. Tight for six DOFs, every unit with a FREE spin and an end
 * stop, and dense radiation (order >= 3): the exact size but for the
 * alignment pads (at most GW_BODY_ALIGN - 4 bytes for each of the 17
 * blocks) on a 64-bit host; on a 32-bit target the object and the unit
 * records are smaller than these 64-bit figures and the slack is larger
 * (Cortex-M4F: 304-444 B float, 284-396 B double for 1-4 units, docs/embedding.md).
 * Terms: the object, per-unit records, radiation A (order^2 dense,
 * 2 order modal: max(order^2, 2 order)), B and C (6 order each),
 * per-component wave records (7 + 2 x 6 reals), five state-length arrays
 * (state and RK4 scratch: 12 hull states, 3 per unit, the radiation), the
 * initial head (12 + 3 per unit), the 6 + 6 max(nunits, 1) energy
 * integrals, and with units the end-stop contact integrator's 10 vectors
 * of the state and the energy integrals (counted always, as an upper
 * bound: the simulator takes them only when a unit has a finite precession
 * limit or torque_max at creation).
 * Example: `static unsigned char buf[GW_BODY_WORKSPACE_BYTES(16, 2, 0)]`
 * (align it to GW_BODY_ALIGN).
 */
#define GW_BODY_WORKSPACE_BYTES(order, nunits, ncomponents)                                        \
    ((size_t)GW_BODY_FIXED_BYTES + (size_t)17 * (size_t)(GW_BODY_ALIGN - 4) +                     \
     (size_t)(nunits) * (size_t)GW_BODY_UNIT_BYTES +                                              \
     sizeof(gw_real) *                                                                            \
         ((size_t)(order) * ((size_t)(order) > 2 ? (size_t)(order) : (size_t)2) +                 \
          (size_t)12 * (size_t)(order) + (size_t)19 * (size_t)(ncomponents) +                     \
          (size_t)5 * ((size_t)12 + (size_t)3 * (size_t)(nunits) + (size_t)(order)) +             \
          (size_t)12 + (size_t)3 * (size_t)(nunits) +                                             \
          (size_t)6 + (size_t)6 * ((size_t)(nunits) > 0 ? (size_t)(nunits) : (size_t)1) +         \
          ((size_t)(nunits) > 0                                                                   \
               ? (size_t)10 * ((size_t)18 + (size_t)9 * (size_t)(nunits) + (size_t)(order))       \
               : (size_t)0)))

/** MIMO radiation state space z' = A z + B v, mu = C z (v: the 6 DOF velocities). */
typedef struct gw_radiation_mimo {
    size_t struct_size;      /**< sizeof(gw_radiation_mimo) */
    size_t order;            /**< radiation states */
    const gw_real *a;        /**< order x order, row-major; 1x1/2x2 block diagonal is stepped in O(order) */
    const gw_real *b;        /**< order x 6: input from each DOF velocity */
    const gw_real *c;        /**< 6 x order: mu = c z, force/moment on each DOF */
} gw_radiation_mimo;

/** Six-DOF hull parameters; fill with gw_body_params_init(). */
typedef struct gw_body_params {
    size_t struct_size;      /**< sizeof(gw_body_params), set by init */
    unsigned dof_mask;       /**< active DOFs (GW_DOF_*); default GW_DOF_PITCH */
    gw_real mass[36];        /**< rigid-body mass matrix about r0 [kg, kg m, kg m^2] (units' rotating inertia excluded) */
    gw_real a_inf[36];       /**< infinite-frequency added mass, 6x6 row-major, SI */
    gw_real restoring[36];   /**< hydrostatic (and mooring) restoring, 6x6, SI */
    gw_real damping[36];     /**< extra linear damping B_v, 6x6, SI */
    const gw_radiation_mimo *radiation;   /**< NULL: none; copied at creation */
} gw_body_params;

/**
 * @brief Fill p with defaults: pitch only, all matrices zero, no radiation
 *        (the caller must at least give a positive mass on the active DOFs).
 * @return GW_OK; GW_EINVAL (p NULL).
 */
GW_API gw_status gw_body_params_init(gw_body_params *p);

/**
 * @brief Check a hull parameter set in full (what gw_body_sim_create checks).
 * @return GW_OK; GW_EINVAL (NULL, wrong struct_size, dof_mask 0 or with bits
 *         beyond GW_DOF_ALL, mass or a_inf not symmetric to 1e-9 (float:
 *         1e-5) of its largest entry, a negative diagonal of mass on an active
 *         DOF, M + A_inf not positive definite on the active DOFs, radiation
 *         struct_size wrong); GW_ENONFINITE (NaN/Inf in
 *         any matrix or radiation array); GW_ESIZE (radiation order >
 *         GW_BODY_MAX_RAD_ORDER, arrays NULL with order > 0 or non-NULL with
 *         order 0). restoring and damping may be non-symmetric.
 */
GW_API gw_status gw_body_params_check(const gw_body_params *p);

/**
 * @brief gw_body_params_check that also says which field it refused and why
 *        (issue 20; gw_reason, common.h).
 * @param why NULL, or receives on failure the field as a C expression
 *        ("body.mass", "body.radiation.b", "body.dof_mask") and what it must
 *        be; both "" on GW_OK (and on failure in a GW_NO_REASONS build).
 * @return exactly gw_body_params_check(p)'s status.
 */
GW_API gw_status gw_body_params_check_reason(const gw_body_params *p, gw_reason *why);

/** One gyro unit on the hull; fill with gw_unit_params_init(). */
typedef struct gw_unit_params {
    size_t struct_size;            /**< sizeof(gw_unit_params), set by init */
    const gw_gyro_params *gyro;    /**< required */
    const gw_pto_params *pto;      /**< NULL: free gimbal */
    gw_real mount[9];              /**< R_u row-major; columns = precession axis, second axis,
                                        spin axis at eps = 0, in hull axes; default identity */
} gw_unit_params;

/**
 * @brief Fill p with defaults: no gyro (must be set), no PTO, identity mount.
 * @return GW_OK; GW_EINVAL (p NULL).
 */
GW_API gw_status gw_unit_params_init(gw_unit_params *p);

/**
 * @brief Check a unit in full: its gyro (gw_gyro_params_check), its PTO
 *        (gw_pto_params_check) and its mount.
 * @return GW_OK; GW_EINVAL (NULL, wrong struct_size, gyro NULL, invalid gyro
 *         or PTO, mount not orthonormal to 1e-9 (float 1e-5), mount a
 *         reflection (det < 0)); GW_ENONFINITE (NaN/Inf in the mount, gyro or PTO).
 *         A FREE spin has spin dynamics in the FULL model only; REDUCED and
 *         LINEAR keep H = J spin_speed (as gw_sim).
 */
GW_API gw_status gw_unit_params_check(const gw_unit_params *p);

/**
 * @brief gw_unit_params_check that also says which field it refused and why.
 * @param why NULL, or receives on failure the field ("unit.mount",
 *        "unit.gyro", "unit.pto", "unit.struct_size"; a refused gyro or PTO
 *        set is named as a whole: its own _check_reason names its field) and
 *        what it must be; both "" on GW_OK.
 * @return exactly gw_unit_params_check(p)'s status.
 */
GW_API gw_status gw_unit_params_check_reason(const gw_unit_params *p, gw_reason *why);

/** Per-DOF excitation f_i(t) = sum_k amplitude[6k+i] cos(omega[k] t + phase[6k+i]). */
typedef struct gw_body_wave {
    size_t struct_size;      /**< sizeof(gw_body_wave) */
    size_t n;                /**< components */
    const gw_real *omega;    /**< n [rad/s] */
    const gw_real *amplitude;/**< n x 6 [N or N m] */
    const gw_real *phase;    /**< n x 6 [rad] */
} gw_body_wave;

/** Opaque six-DOF simulator (in caller memory or from gw_body_sim_create). */
typedef struct gw_body_sim gw_body_sim;

/**
 * @brief Bytes gw_body_sim_init_static() needs for this configuration
 *        (at most GW_BODY_WORKSPACE_BYTES(order, nunits, wave->n)).
 * @param p      only p->dt [s] (> 0, finite) is used.
 * @param body   hull (gw_body_params_check).
 * @param units  array of nunits units (NULL when nunits = 0).
 * @param nunits 0..GW_MAX_UNITS.
 * @param wave   per-DOF excitation, or NULL (force from gw_body_sim_set_force only).
 * @param bytes  receives the size.
 * @return GW_OK; GW_EINVAL, GW_ENONFINITE, GW_ESIZE as in the checks of the
 *         parameters (GW_ESIZE also for nunits > GW_MAX_UNITS); *bytes
 *         untouched on failure.
 */
GW_API gw_status gw_body_sim_workspace_size(const gw_sim_params *p, const gw_body_params *body,
    const gw_unit_params *units, size_t nunits, const gw_body_wave *wave, size_t *bytes);

/**
 * @brief Build a simulator in caller memory (no heap). Everything given is
 *        copied (the radiation, the wave, the gyro and PTO parameters).
 * @param mem   GW_BODY_ALIGN-aligned block that outlives the simulator.
 * @param bytes its size (>= gw_body_sim_workspace_size()).
 * @param out   receives the handle (inside mem); do not gw_body_sim_free() it.
 * @return GW_OK; GW_EINVAL (NULL, misaligned mem, bad parameters);
 *         GW_ENONFINITE; GW_ESIZE; GW_ENOMEM (bytes too small). Nothing is
 *         built and *out is untouched on failure.
 */
GW_API gw_status gw_body_sim_init_static(const gw_sim_params *p, const gw_body_params *body,
    const gw_unit_params *units, size_t nunits, const gw_body_wave *wave,
    void *mem, size_t bytes, gw_body_sim **out);

/**
 * @brief Build a simulator on the heap (one malloc). Only p->dt of
 *        gw_sim_params is used; start at rest at t = 0 (gw_body_sim_set_state,
 *        gw_body_sim_set_unit_state to change).
 * @return as gw_body_sim_init_static(); GW_ENOMEM (allocation failed);
 *         GW_EUNSUP (GW_NO_HEAP build). *out untouched on failure.
 */
GW_API gw_status gw_body_sim_create(const gw_sim_params *p, const gw_body_params *body,
    const gw_unit_params *units, size_t nunits, const gw_body_wave *wave, gw_body_sim **out);

/**
 * @brief What gw_body_sim_create would return for these inputs, and why
 *        (no allocation, nothing created).
 * @param why NULL, or receives on failure the field as a C expression
 *        relative to the arguments ("p.dt", "body.a_inf", "nunits",
 *        "units[1].mount", "wave.omega"; "p" for a gw_sim_params set that
 *        gw_sim_params_check refuses; "" with GW_EUNSUP in a GW_NO_HEAP
 *        build) and what it must be; both "" on GW_OK.
 * @return the status of gw_body_sim_create(p, body, units, nunits, wave, &s)
 *         with a valid out, short of GW_ENOMEM: GW_OK; GW_EINVAL;
 *         GW_ENONFINITE; GW_ESIZE; GW_EUNSUP (GW_NO_HEAP build).
 */
GW_API gw_status gw_body_sim_check_reason(const gw_sim_params *p, const gw_body_params *body,
    const gw_unit_params *units, size_t nunits, const gw_body_wave *wave, gw_reason *why);

/**
 * @brief Set the hull displacements x [m, rad] and velocities v [m/s, rad/s]
 *        (entries of inactive DOFs are ignored: they stay 0). Before the first
 *        step this is also the state gw_body_sim_reset() returns to.
 * @return GW_OK; GW_EINVAL (NULL); GW_ESTATE (s not live); GW_ENONFINITE (state unchanged).
 */
GW_API gw_status gw_body_sim_set_state(gw_body_sim *s, const gw_real x[6], const gw_real v[6]);

/**
 * @brief Set unit u's precession [rad] and precession rate [rad/s]; before the
 *        first step also the reset state.
 * @return GW_OK; GW_EINVAL (s NULL); GW_ESTATE (s not a live simulator); GW_ESIZE (u >= nunits); GW_ENONFINITE.
 */
GW_API gw_status gw_body_sim_set_unit_state(gw_body_sim *s, size_t u, gw_real precession,
                                            gw_real precession_rate);

/**
 * @brief New PTO law for unit u from the next step: the law of a parameter
 *        set (gw_pto_law_from_params: k, c, torque_max, spring, reactive),
 *        as gw_sim_set_pto().
 * @param pto NULL: free gimbal (the zero law).
 * @return GW_OK; GW_EINVAL (s NULL, bad PTO); GW_ENONFINITE; GW_ESIZE (u >=
 *         nunits); GW_ESTATE (s not a live simulator). Unchanged on failure.
 */
GW_API gw_status gw_body_sim_set_pto(gw_body_sim *s, size_t u, const gw_pto_params *pto);

/**
 * @brief Tell unit u its PTO law (pto.h: linear or sine spring, damping,
 *        negative damping with reactive = 1, torque and power ratings,
 *        limiting damping) from the next step; evaluated at every RK4 stage
 *        by the one evaluator of lib/pto, as gw_sim_set_pto_law().
 * @param law NULL: free gimbal (the zero law).
 * @return GW_OK; GW_EINVAL (s NULL, law invalid: gw_pto_law_check);
 *         GW_ENONFINITE; GW_ESIZE (u >= nunits); GW_ESTATE (s not live).
 *         Unchanged on failure.
 */
GW_API gw_status gw_body_sim_set_pto_law(gw_body_sim *s, size_t u, const gw_pto_law *law);

/**
 * @brief The PTO law in effect for unit u.
 * @param law output: the caller sets law->struct_size; only what fits is written.
 * @return GW_OK; GW_EINVAL (NULL, struct_size < sizeof(size_t)); GW_ESIZE (u);
 *         GW_ESTATE (s not live).
 */
GW_API gw_status gw_body_sim_get_pto_law(const gw_body_sim *s, size_t u, gw_pto_law *law);

/**
 * @brief Advance nsteps fixed RK4 steps of dt. Never allocates.
 * @return GW_OK; GW_EINVAL (s NULL); GW_ESTATE (s not a live simulator); GW_ENONFINITE (the state became
 *         non-finite: the last finite state is kept and the simulator stays
 *         stopped until gw_body_sim_reset or gw_body_sim_set_state).
 */
GW_API gw_status gw_body_sim_step(gw_body_sim *s, size_t nsteps);

/**
 * @brief External force/moment on the six DOFs [N, N m] (co-simulation), held
 *        constant until the next call; added to the wave excitation.
 * @return GW_OK; GW_EINVAL (NULL); GW_ESTATE (s not live); GW_ENONFINITE (unchanged).
 */
GW_API gw_status gw_body_sim_set_force(gw_body_sim *s, const gw_real f[6]);

/**
 * @brief Back to t = 0, the initial state and zero energy integrals.
 * @return GW_OK; GW_EINVAL (s NULL); GW_ESTATE (s not a live simulator).
 */
GW_API gw_status gw_body_sim_reset(gw_body_sim *s);

/** Hull state (output struct: the caller sets struct_size). */
typedef struct gw_body_state {
    size_t struct_size;      /**< caller sets sizeof(gw_body_state) */
    gw_real t;               /**< [s] */
    gw_real x[6];            /**< displacements [m, rad] */
    gw_real v[6];            /**< velocities [m/s, rad/s] */
} gw_body_state;

/** State of one unit (output struct: the caller sets struct_size). */
typedef struct gw_unit_state {
    size_t struct_size;      /**< caller sets sizeof(gw_unit_state) */
    gw_real precession;          /**< eps [rad] */
    gw_real precession_rate;     /**< eps' [rad/s] */
    gw_real spin_rate;           /**< phi' relative to the gimbal [rad/s] */
    gw_real pto_torque;          /**< T on the precession axis [N m] */
    gw_real pto_power;           /**< -T eps' [W] (< 0 while the PTO drives the gimbal: reactive power) */
    gw_real motor_torque;        /**< spin motor torque (FULL, HELD) [N m] */
    gw_real moment_on_hull[3];   /**< -R_u (dl/dt + w x l), hull axes (roll, pitch, yaw) [N m] */
} gw_unit_state;

/** Energy flows [J] integrated from t = 0 as RK4 states:
 *  excitation_work + external_work + motor_work =
 *  (mechanical_energy - initial) + pto_energy + radiated_energy + damping_loss
 *  + restoring_work + endstop_loss + friction_loss + drag_loss, to truncation error.
 *  pto_energy is the shaft energy int -T eps' dt of every stage's law (it
 *  includes the PTO spring's stored energy, k eps^2/2 for the linear and
 *  k (1 - cos eps) for the sine spring, and it decreases while a reactive
 *  law feeds power into the gimbal: exactly as gw_sim); restoring_work is the work of the
 *  antisymmetric part of C; mechanical_energy is the kinetic energy of hull
 *  and units (REDUCED/LINEAR: without the velocity-linear H terms) plus
 *  1/2 x' C_s x and the end-stop springs (and J r (W0 + r/2) of a FREE
 *  spin's deviation r in REDUCED/LINEAR, as gw_sim); friction_loss is the
 *  bearing friction of gw_body_sim_set_losses (0 without). */
typedef struct gw_body_energy {
    size_t struct_size;      /**< caller sets sizeof(gw_body_energy) */
    gw_real excitation_work;   /**< int f_exc . v dt (wave) */
    gw_real external_work;     /**< int f_ext . v dt (gw_body_sim_set_force) */
    gw_real pto_energy;        /**< sum over units of int -T eps' dt */
    gw_real radiated_energy;   /**< int mu . v dt (>= 0 for a passive model) */
    gw_real damping_loss;      /**< int v^T B_v v dt */
    gw_real restoring_work;    /**< int v^T C_a x dt, C_a = (C - C^T)/2 */
    gw_real motor_work;        /**< sum of int T_m phi' dt (HELD spins, FULL) */
    gw_real endstop_loss;      /**< end-stop dissipation */
    gw_real friction_loss;     /**< bearing friction loss of all units, int -T_f phi' dt (gw_body_sim_set_losses) */
    gw_real mechanical_energy; /**< current kinetic + potential energy */
    gw_real drag_loss;         /**< (v0.3) int sum_i b_q,i |v_i|^3 dt (gw_body_sim_set_quadratic_damping) */
} gw_body_energy;

/**
 * @brief Current hull state (inactive DOFs read 0).
 * @param out caller sets out->struct_size; only the fields that fit are written.
 * @return GW_OK; GW_EINVAL (s or out NULL, struct_size < sizeof(size_t)); GW_ESTATE (s not live).
 */
GW_API gw_status gw_body_sim_get_state(const gw_body_sim *s, gw_body_state *out);

/**
 * @brief Current state of unit u, with its PTO torque and power, motor torque
 *        and moment on the hull (evaluated at the current state and time).
 * @return GW_OK; GW_EINVAL (as get_state); GW_ESIZE (u >= nunits).
 * @note It evaluates the right-hand side in the simulator's scratch memory:
 *       like every call on one simulator, not concurrently with another.
 */
GW_API gw_status gw_body_sim_get_unit(const gw_body_sim *s, size_t u, gw_unit_state *out);

/**
 * @brief Energy flows since t = 0 and the current mechanical energy.
 * @return GW_OK; GW_EINVAL (as get_state).
 */
GW_API gw_status gw_body_sim_get_energy(const gw_body_sim *s, gw_body_energy *out);

/* ---- v0.3: feature parity with gw_sim, statistics, drag ---------------- */

/**
 * @brief Set unit u's losses (generator and spin-motor efficiencies, spin
 *        bearing friction) from the next step on, as gw_sim_set_losses():
 *        the bearing friction torque T_f acts between gimbal and flywheel
 *        (HELD: the motor supplies it; FREE: it decelerates the flywheel,
 *        in REDUCED/LINEAR through H = J phi' as gw_sim). Its loss is
 *        gw_body_energy.friction_loss; the efficiencies change only the
 *        electrical integrals (gw_body_sim_get_power). Default lossless.
 * @return GW_OK; GW_EINVAL / GW_ENONFINITE (loss invalid, s NULL);
 *         GW_ESIZE (u >= nunits); GW_ESTATE (s not live). Unchanged on failure.
 */
GW_API gw_status gw_body_sim_set_losses(gw_body_sim *s, size_t u, const gw_sim_loss_params *loss);

/**
 * @brief Mechanical and electrical power of unit u, instantaneous [W] (at
 *        the current state, with the law in effect) and integrated since
 *        t = 0 [J], as gw_sim_get_power(); u = nunits gives the sum over the
 *        units (net_electrical_power: of the vehicle).
 * @param out caller sets out->struct_size; only the fields that fit are written.
 * @return GW_OK; GW_EINVAL (NULL, struct_size < sizeof(size_t)); GW_ESIZE
 *         (u > nunits); GW_ESTATE (s not live). *out untouched on failure.
 */
GW_API gw_status gw_body_sim_get_power(const gw_body_sim *s, size_t u, gw_sim_power *out);

/**
 * @brief Command a PTO torque [N m] on unit u's precession axis, held over
 *        the following steps (zero-order hold) and added to the unit's law,
 *        as gw_sim_set_pto_torque(): counted in pto_torque, pto_power,
 *        pto_energy and the losses; kept by gw_body_sim_reset(). Default 0.
 * @return GW_OK; GW_EINVAL (s NULL); GW_ENONFINITE; GW_ESIZE (u >= nunits);
 *         GW_ESTATE (s not live).
 */
GW_API gw_status gw_body_sim_set_pto_torque(gw_body_sim *s, size_t u, gw_real torque);

/**
 * @brief Replace unit u's end-stop constants (Hunt-Crossley contact beyond
 *        |eps| = precession_limit), as gw_sim_set_endstop(): defaults
 *        k = I_eps (100 rad/s)^2, beta = 0.3 s/rad; steps at or near the
 *        stop take n substeps with sqrt(k / I_eps) dt / n <= 0.03 (n <= 256).
 * @param stiffness k [N m/rad], finite, > 0.
 * @param damping   beta [s/rad], finite, >= 0.
 * @return GW_OK; GW_EINVAL (s NULL, out of range); GW_ENONFINITE; GW_ESIZE
 *         (u >= nunits); GW_ESTATE (s not live). Takes effect from the next step.
 */
GW_API gw_status gw_body_sim_set_endstop(gw_body_sim *s, size_t u, gw_real stiffness, gw_real damping);

/**
 * @brief Unit u's end-stop constants, current stop torque [N m] and the
 *        energy its stop dissipated since t = 0 [J] (part of
 *        gw_body_energy.endstop_loss), as gw_sim_get_endstop(). Any output
 *        pointer may be NULL.
 * @return GW_OK; GW_EINVAL (s NULL); GW_ESIZE (u >= nunits); GW_ESTATE (s not live).
 */
GW_API gw_status gw_body_sim_get_endstop(const gw_body_sim *s, size_t u, gw_real *stiffness,
                                         gw_real *damping, gw_real *torque, gw_real *energy);

/**
 * @brief Integrator statistics since creation or gw_body_sim_reset() (sim.h
 *        gw_step_stats: the same rules as gw_sim's, over all units).
 * @return GW_OK; GW_EINVAL (NULL, struct_size < sizeof(size_t)); GW_ESTATE.
 */
GW_API gw_status gw_body_sim_get_stats(const gw_body_sim *s, gw_step_stats *out);

/**
 * @brief Quadratic damping per DOF, f_drag,i = -b_q[i] |v_i| v_i
 *        [N s^2/m^2, N m s^2/rad^2] (docs/drag.md), from the next
 *        step on; entries of inactive DOFs are ignored. Its dissipation is
 *        gw_body_energy.drag_loss. Kept across gw_body_sim_reset(); 0 by
 *        default. Steps with 2 b_q,i |v_i| dt / (M + A_inf)_ii > 0.5 on some
 *        DOF are substepped (gw_step_stats.resubstepped_damping).
 * @return GW_OK; GW_EINVAL (NULL, a negative active entry); GW_ENONFINITE
 *         (NaN/Inf in an active entry); GW_ESTATE (s not live). Unchanged on failure.
 */
GW_API gw_status gw_body_sim_set_quadratic_damping(gw_body_sim *s, const gw_real b_q[6]);

/** @brief Free a gw_body_sim_create() simulator; NULL, a static one or a block that is not a live simulator: no-op. */
GW_API void gw_body_sim_free(gw_body_sim *s);

#ifdef __cplusplus
}
#endif

#endif /* GYROWEC_BODY_H */
