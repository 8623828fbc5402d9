/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file sim.h
 * @brief Coupled hull + gyro + PTO simulator with a fixed-step RK4
 *        (runtime tier).
 *
 * One RK4 advances the hull (pitch, pitch rate), the gimbal (precession,
 * precession rate), the spin (FREE mode), the radiation states and the energy
 * integrals together, so the energy balance
 *   W_exc + W_motor = dE_mech + W_pto + W_rad + W_visc (+ end stop)
 * closes to the integrator's truncation error (docs/physics.md section 5).
 *
 * Equations (docs/physics.md section 2): FULL, REDUCED or LINEAR gyro model;
 * sign convention: spin along +z_g, a positive pitch rate drives precession
 * negative (the gimbal gets -H delta' cos eps, the hull +H eps' cos eps).
 *
 * Radiation: the block structure of hull->radiation.a is detected at
 * creation. Block diagonal with 1x1/2x2 blocks (what gw_radfit_state_space
 * produces): stepped block by block, cost linear in the order. Any other A
 * is accepted and stepped densely (O(order^2)); nothing is rejected for
 * its structure. Stability of A is not checked here (radfit enforces it).
 *
 * End stop (gyro->precession_limit): see gw_sim_set_endstop(). Steps in
 * contact with the stop, or in which the PTO saturation switches, are
 * integrated with RK4 substeps so the energy balance still closes.
 *
 * Memory (zstd static mode): gw_sim_create() = malloc + gw_sim_init_static();
 * gw_sim_workspace_size() tells how many bytes gw_sim_init_static() needs.
 * Nothing allocates after creation; gw_sim_step() never allocates.
 *
 * @note Threads: one gw_sim belongs to one thread at a time; different
 *       simulators run concurrently.
 */
#ifndef GYROWEC_SIM_H
#define GYROWEC_SIM_H

#include <stdint.h>

#include "common.h"
#include "cummins.h"
#include "gyro.h"
#include "pto.h"
#include "wave.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Simulation parameters; fill with gw_sim_params_init(). */
typedef struct gw_sim_params {
    size_t struct_size;     /**< sizeof(gw_sim_params), set by init */
    gw_real dt;             /**< time step [s], > 0; default 0.01 */
    gw_real pitch0;         /**< initial pitch [rad]; default 0 */
    gw_real pitch_rate0;    /**< initial pitch rate [rad/s]; default 0 */
    gw_real precession0;    /**< initial precession [rad]; default 0 */
    gw_real precession_rate0; /**< initial precession rate [rad/s]; default 0 */
} gw_sim_params;

/** @brief Fill p with defaults (dt 0.01 s, start at rest). @return GW_OK; GW_EINVAL. */
GW_API gw_status gw_sim_params_init(gw_sim_params *p);

/**
 * @brief Check a simulation parameter set as gw_sim_create() does, saying
 *        which field it refused and why (v0.3).
 * @param p   the set to check.
 * @param why receives the first offending field, a C expression relative to
 *            gw_sim_create's argument ("p.dt", "p.pitch0", "p.struct_size";
 *            "p" when NULL), and the reason; both "" on GW_OK (and on
 *            failure too in a GW_NO_REASONS build). May be NULL.
 * @return GW_OK; GW_EINVAL (NULL, wrong struct_size, dt <= 0);
 *         GW_ENONFINITE (dt or an initial value not finite): exactly the
 *         status gw_sim_create gives for this p with valid other sets.
 */
GW_API gw_status gw_sim_params_check_reason(const gw_sim_params *p, gw_reason *why);

/** Opaque simulator handle. */
typedef struct gw_sim gw_sim;

/**
 * @brief Create a simulator on the heap.
 * @param p    simulation parameters (required).
 * @param hull hull parameters (required).
 * @param gyro gyro parameters, or NULL for the hull alone.
 * @param pto  PTO parameters, or NULL for a free gimbal (k = c = 0);
 *             ignored when gyro is NULL.
 * @param wave prescribed excitation (copied), or NULL: the moment then comes
 *             from gw_sim_set_moment() (co-simulation), initially 0.
 * @param out  receives the handle; untouched on failure.
 * @return GW_OK; GW_EINVAL / GW_ENONFINITE (a parameter set is invalid:
 *         nothing is built); GW_ESIZE (wave->n more components than the
 *         address space holds: not read); GW_ENOMEM.
 */
GW_API gw_status gw_sim_create(const gw_sim_params *p, const gw_hull_params *hull,
                               const gw_gyro_params *gyro, const gw_pto_params *pto,
                               const gw_wave *wave, gw_sim **out);

/**
 * @brief Bytes gw_sim_init_static() needs for this configuration.
 * @return GW_OK; the statuses of gw_sim_create for invalid parameters.
 */
GW_API gw_status gw_sim_workspace_size(const gw_sim_params *p, const gw_hull_params *hull,
                                       const gw_gyro_params *gyro, const gw_pto_params *pto,
                                       const gw_wave *wave, size_t *bytes);

/**
 * @brief The status gw_sim_create() returns for these inputs, and the field
 *        it refuses (v0.3). Allocates nothing, builds nothing.
 * @param p, hull, gyro, pto, wave as gw_sim_create (gyro, pto, wave may be NULL).
 * @param why receives the first offending field relative to the arguments,
 *            checked in gw_sim_create's order: p ("p.dt"), hull
 *            ("hull.inertia", "hull.radiation.a"), gyro ("gyro.spin_inertia"),
 *            pto ("pto": the set as a whole until the pto module's field
 *            reasons are merged in, see docs/api-changes.md), wave
 *            ("wave.components.omega", "wave.n" for GW_ESIZE),
 *            "gw_sim_create" for GW_EUNSUP; and the reason. Both "" on GW_OK.
 *            May be NULL.
 * @return GW_OK; GW_EINVAL; GW_ENONFINITE; GW_ESIZE (wave too large);
 *         GW_EUNSUP (GW_NO_HEAP build: gw_sim_create cannot allocate). Every
 *         status of gw_sim_create but GW_ENOMEM and GW_EINVAL for out NULL.
 */
GW_API gw_status gw_sim_check_reason(const gw_sim_params *p, const gw_hull_params *hull,
                                     const gw_gyro_params *gyro, const gw_pto_params *pto,
                                     const gw_wave *wave, gw_reason *why);

/**
 * @brief Place a simulator in caller memory (no heap at all). Stack on a
 *        Cortex-M4F (-Os, GW_NO_REASONS, arm-none-eabi-gcc 12.2.1,
 *        2026-12-24): a 176 B static frame in float; 1344 B before v0.3's
 *        fix (a stack copy of the hull set).
 * @param mem   at least gw_sim_workspace_size() bytes, aligned to
 *              GW_SIM_ALIGN; must outlive the simulator and must not be
 *              moved or copied (the object points into it); never freed
 *              by gyrowec; must not overlap p, hull, gyro, pto or wave (the
 *              hull set and the wave are read where they are, after mem is
 *              cleared).
 * @param bytes size of mem.
 * @return GW_OK; GW_EINVAL (NULL, misaligned mem, invalid parameters);
 *         GW_ENONFINITE; GW_ESIZE (wave->n, as gw_sim_create); GW_ENOMEM
 *         (bytes too small).
 * @note Do not call gw_sim_free() on a static simulator: just drop the memory.
 */
GW_API gw_status gw_sim_init_static(const gw_sim_params *p, const gw_hull_params *hull,
                                    const gw_gyro_params *gyro, const gw_pto_params *pto,
                                    const gw_wave *wave, void *mem, size_t bytes, gw_sim **out);

/** Alignment required of the memory given to gw_sim_init_static(). */
#define GW_SIM_ALIGN 16

/**
 * Compile-time upper bound of gw_sim_workspace_size() for a wave of n_wave
 * components (any hull, gyro and PTO; radiation order <= GW_MAX_RAD_ORDER),
 * for firmware that places a simulator in a static buffer:
 *   static _Alignas(GW_SIM_ALIGN) unsigned char mem[GW_SIM_WORKSPACE_BYTES(1)];
 * The library checks at build time that its object fits (the run-time size
 * never exceeds this); the exact need is still gw_sim_workspace_size().
 */
#define GW_SIM_WORKSPACE_BYTES(n_wave)                                                          \
    ((size_t)320 + ((size_t)GW_MAX_RAD_ORDER * GW_MAX_RAD_ORDER + 4u * GW_MAX_RAD_ORDER + 80u) * \
                       sizeof(gw_real) +                                                       \
     (size_t)(n_wave) * 9u * sizeof(gw_real))

/**
 * @brief Advance nsteps fixed RK4 steps of dt. Never allocates, no I/O.
 *
 * The excitation at each RK4 stage is the wave at the stage time plus the
 * moment of gw_sim_set_moment() (held over the step). Time is step count x dt.
 * @return GW_OK; GW_EINVAL (s NULL); GW_ENONFINITE (a step produced a
 *         non-finite state: that step is discarded, the last finite state
 *         is kept, and the simulator stays stopped, returning GW_ENONFINITE,
 *         until gw_sim_reset()).
 */
GW_API gw_status gw_sim_step(gw_sim *s, size_t nsteps);

/**
 * @brief Set the external excitation moment [N m], held constant over the
 *        following steps (co-simulation). Added to the wave's moment if any.
 * @return GW_OK; GW_EINVAL; GW_ENONFINITE.
 */
GW_API gw_status gw_sim_set_moment(gw_sim *s, gw_real m);

/**
 * @brief Tell the simulator the law of a PTO set (k, c, torque_max, spring,
 *        reactive; gw_pto_law_from_params) from the next step on; the state
 *        is not touched. gw_sim_set_pto_law() tells any law.
 * @return GW_OK; GW_EINVAL / GW_ENONFINITE (pto invalid: s unchanged);
 *         GW_ESTATE (the simulator has no gyro).
 */
GW_API gw_status gw_sim_set_pto(gw_sim *s, const gw_pto_params *pto);

/**
 * @brief Command a PTO torque [N m] on the precession axis from outside
 *        (firmware or a host controller driving the plant model), held
 *        constant over the following steps (zero-order hold, as a drive
 *        applies a commanded torque). It is added to the torque of the PTO
 *        law (give pto = NULL, i.e. k = c = 0, for a purely external
 *        command), and counted like it in pto_torque, pto_power, pto_energy
 *        and the losses; gw_sim_reset() keeps it, like gw_sim_set_moment().
 *        Default 0.
 * @return GW_OK; GW_EINVAL (s NULL); GW_ENONFINITE; GW_ESTATE (no gyro).
 */
GW_API gw_status gw_sim_set_pto_torque(gw_sim *s, gw_real torque);

/**
 * Instantaneous state and moments (SI, radians): t [s], pitch delta [rad],
 * pitch_rate [rad/s], precession eps [rad], precession_rate [rad/s],
 * spin_speed phi' relative to the gimbal [rad/s] (varies only for FULL +
 * FREE; constant otherwise; 0 without a gyro).
 * Output struct: set struct_size before gw_sim_get_state().
 */
typedef struct gw_sim_state {
    size_t struct_size;          /**< set by the caller (sizeof(gw_sim_state), or an older
                                      layout's size): the library writes only the fields that fit */
    gw_real t, pitch, pitch_rate, precession, precession_rate, spin_speed;
    gw_real excitation_moment;   /**< tau_exc on the hull [N m] */
    gw_real radiation_moment;    /**< mu, fluid-memory moment [N m] */
    gw_real gyro_moment;         /**< moment of the gyro on the hull [N m]:
                                      (I_h + A_inf) delta'' = tau - mu - b_v delta' - G delta + gyro_moment
                                      (includes the gyro's inertial reaction) */
    gw_real pto_torque;          /**< T on the precession axis [N m] */
    gw_real pto_power;           /**< shaft power -T eps' [W]; < 0 while the PTO drives the gimbal */
    gw_real pto_damping_power;   /**< c eps'^2 [W]: the damping term alone (the paper's P_d) */
    gw_real motor_torque;        /**< spin motor torque T_m = -J (delta'' sin eps + delta' eps' cos eps) [N m]
                                      (FULL + HELD; 0 otherwise) */
} gw_sim_state;

/**
 * @brief Current state (derived moments evaluated at the current time).
 * @return GW_OK; GW_EINVAL (NULL, out->struct_size < sizeof(size_t));
 *         GW_ESTATE (s is not a live simulator: see gw_sim_step).
 */
GW_API gw_status gw_sim_get_state(const gw_sim *s, gw_sim_state *out);

/**
 * Energy integrals since t0 [J]. Balance (closes to RK4 truncation error):
 * excitation_work + motor_work = (mechanical_energy - initial) + pto_energy
 *                                + radiated_energy + damping_loss.
 * Output struct: set struct_size before gw_sim_get_energy().
 */
typedef struct gw_sim_energy {
    size_t struct_size;        /**< set by the caller (sizeof(gw_sim_energy), or an older
                                    layout's size): the library writes only the fields that fit */
    gw_real excitation_work;   /**< int tau_exc delta' dt */
    gw_real pto_energy;        /**< int -T eps' dt (absorbed by the PTO) */
    gw_real radiated_energy;   /**< int mu delta' dt */
    gw_real damping_loss;      /**< int b_v delta'^2 dt + end-stop dissipation (the stop part alone:
                                    gw_sim_get_endstop()) + spin-bearing friction loss when
                                    gw_sim_set_losses() set one (alone: gw_sim_power.friction_loss) */
    gw_real motor_work;        /**< int T_m phi' dt */
    gw_real mechanical_energy; /**< current kinetic (incl. A_inf and the spin) + potential
                                    (G delta^2 / 2 + end-stop spring); the PTO spring is not
                                    included: its energy is part of pto_energy */
    gw_real drag_loss;         /**< (v0.3) int b_q |delta'|^3 dt, the quadratic damping's
                                    dissipation (gw_sim_set_quadratic_damping), a term of its own:
                                    not in damping_loss; the balance with drag is
                                    excitation_work + motor_work = (mechanical_energy - initial)
                                    + pto_energy + radiated_energy + damping_loss + drag_loss */
} gw_sim_energy;

/** @brief Energy integrals. @return GW_OK; GW_EINVAL (NULL, out->struct_size < sizeof(size_t));
 *         GW_ESTATE (s is not a live simulator). */
GW_API gw_status gw_sim_get_energy(const gw_sim *s, gw_sim_energy *out);

/**
 * @brief Back to t0 and the initial state; clears a GW_ENONFINITE stop.
 *
 * Restores time, state and every energy integral. Inputs stay as last set:
 * the PTO gains (gw_sim_set_pto), the external moment (gw_sim_set_moment)
 * and the end-stop constants (gw_sim_set_endstop).
 * @return GW_OK; GW_EINVAL.
 */
GW_API gw_status gw_sim_reset(gw_sim *s);

/**
 * @brief Free a gw_sim_create() handle. NULL is a no-op; a simulator placed
 *        with gw_sim_init_static() is left alone (its memory is the caller's).
 */
GW_API void gw_sim_free(gw_sim *s);

/* ---- extensions (added after v0.1, docs/api-changes.md; no struct changes) */

/**
 * @brief Replace the end-stop constants of the precession axis.
 *
 * Beyond |eps| = precession_limit the stop acts as a Hunt-Crossley contact:
 * with penetration p = |eps| - limit and outward rate v = sign(eps) eps',
 * the stop torque is -sign(eps) k p max(0, 1 + beta v). Its spring energy
 * (k p^2 / 2) is part of mechanical_energy; its dissipation
 * k beta p v^2 (>= 0) is counted in gw_sim_energy.damping_loss and, alone,
 * by gw_sim_get_endstop(). Defaults at creation: k = I_eps (100 rad/s)^2,
 * beta = 0.3 s/rad. A step during which the gimbal is in contact, or could
 * reach the stop (|eps| + dt |eps'| > limit at a stage), is integrated as
 * n RK4 substeps with sqrt(k / I_eps) dt / n <= 0.03 (n <= 256), so the
 * contact is resolved and the energy balance still closes.
 * @param stiffness k [N m/rad], finite, > 0.
 * @param damping   beta [s/rad], finite, >= 0.
 * @return GW_OK; GW_EINVAL (s NULL, out of range); GW_ENONFINITE;
 *         GW_ESTATE (no gyro). Takes effect from the next step.
 */
GW_API gw_status gw_sim_set_endstop(gw_sim *s, gw_real stiffness, gw_real damping);

/**
 * @brief End-stop constants, current stop torque and its dissipated energy.
 * @param stiffness k [N m/rad] (NULL: not wanted).
 * @param damping   beta [s/rad] (NULL: not wanted).
 * @param torque    current stop torque on the precession axis [N m] (NULL ok).
 * @param loss      energy dissipated by the stop since t0 [J] (NULL ok);
 *                  already included in gw_sim_energy.damping_loss.
 * @return GW_OK; GW_EINVAL (s NULL).
 */
GW_API gw_status gw_sim_get_endstop(const gw_sim *s, gw_real *stiffness, gw_real *damping,
                                    gw_real *torque, gw_real *loss);

/* ---- controller, losses, electrical power (extensions, new structs) --- */

/**
 * @brief Tell the simulator its PTO law (control.h's controllers compute
 *        such laws; a six-DOF unit uses the same type) from the next step on;
 *        the state is not touched. Evaluated at every RK4 stage. Replaces
 *        the law of gw_sim_set_pto() (which is the law of its gw_pto_params).
 *        While a controller is attached (gw_sim_set_controller), it sets the
 *        law at each step and this one applies after it is detached.
 * @return GW_OK; GW_EINVAL / GW_ENONFINITE (law invalid: s unchanged);
 *         GW_ESTATE (s not a live simulator, or no gyro).
 */
GW_API gw_status gw_sim_set_pto_law(gw_sim *s, const gw_pto_law *law);

/**
 * @brief The PTO law in effect (the told one, or the attached controller's
 *        of the last step).
 * @param law output: set law->struct_size (gw_pto_law_init) before the call.
 * @return GW_OK; GW_EINVAL (NULL, struct_size < sizeof(size_t)); GW_ESTATE.
 */
GW_API gw_status gw_sim_get_pto_law(const gw_sim *s, gw_pto_law *law);

/** Losses of the PTO generator, the spin motor and the spin bearings;
 *  fill with gw_sim_loss_params_init(). */
typedef struct gw_sim_loss_params {
    size_t struct_size;             /**< sizeof(gw_sim_loss_params), set by init */
    gw_real generator_efficiency;   /**< eta_g in (0, 1]: P_elec = eta_g P while the PTO absorbs
                                         (P = -T eps' >= 0), P / eta_g while it drives; default 1 */
    gw_real motor_efficiency;       /**< eta_m in (0, 1]: spin-motor electrical power
                                         P_m / eta_m while it drives (P_m = T_m phi' >= 0),
                                         eta_m P_m while it brakes; default 1 */
    gw_real bearing_viscous;        /**< b_s [N m s/rad], >= 0: T_f = -b_s phi' - ...; default 0 */
    gw_real bearing_coulomb;        /**< T_c [N m], >= 0: ... - T_c phi'/sqrt(phi'^2 + w_c^2); default 0 */
    gw_real coulomb_smoothing;      /**< w_c [rad/s], > 0 (smooth sign); default 1 */
} gw_sim_loss_params;

/** @brief Fill p with defaults (lossless). @return GW_OK; GW_EINVAL. */
GW_API gw_status gw_sim_loss_params_init(gw_sim_loss_params *p);

/**
 * @brief Check a loss parameter set.
 * @return GW_OK; GW_EINVAL (NULL, wrong struct_size, efficiency outside (0, 1],
 *         negative friction, w_c <= 0); GW_ENONFINITE.
 */
GW_API gw_status gw_sim_loss_params_check(const gw_sim_loss_params *p);

/**
 * @brief gw_sim_loss_params_check() that also says which field it refused
 *        and why (v0.3).
 * @param loss the set to check (gw_sim_set_losses' argument).
 * @param why  receives the first offending field ("loss.motor_efficiency",
 *             "loss.struct_size"; "loss" when NULL) and the reason; both ""
 *             on GW_OK. May be NULL.
 * @return exactly the status of gw_sim_loss_params_check(loss).
 */
GW_API gw_status gw_sim_loss_params_check_reason(const gw_sim_loss_params *loss, gw_reason *why);

/**
 * @brief Set the losses from the next step on (default: lossless).
 *
 * The bearing friction torque T_f acts between gimbal and flywheel on the
 * spin axis (relative rate phi'). HELD spin: the motor supplies it
 * (T_m = -J(delta'' sin eps + delta' eps' cos eps) - T_f in FULL, -T_f in
 * REDUCED/LINEAR). FREE spin: it decelerates the flywheel
 * (J (phi'' - delta'' sin eps - delta' eps' cos eps) = T_f in FULL;
 * J phi'' = T_f with H = J phi' in REDUCED/LINEAR). Its loss -T_f phi' >= 0
 * is integrated into gw_sim_energy.damping_loss, so the energy balance
 * still closes. Efficiencies change only the electrical integrals.
 * @return GW_OK; GW_EINVAL / GW_ENONFINITE (loss invalid: s unchanged);
 *         GW_ESTATE (no gyro).
 */
GW_API gw_status gw_sim_set_losses(gw_sim *s, const gw_sim_loss_params *loss);

/** Mechanical and electrical power, instantaneous [W] and integrated since t0 [J].
 *  Set struct_size (sizeof(gw_sim_power), or an older layout's size) before
 *  gw_sim_get_power(): the library writes only the fields that fit. */
typedef struct gw_sim_power {
    size_t struct_size;               /**< caller sets sizeof(gw_sim_power) */
    gw_real pto_power;                /**< -T eps' [W] (mechanical, absorbed by the PTO) */
    gw_real generator_power;          /**< generator electrical output [W] (< 0: drawn) */
    gw_real motor_power;              /**< T_m phi' [W] (mechanical, delivered by the spin motor) */
    gw_real motor_electrical_power;   /**< spin-motor electrical input [W] (< 0: regenerated) */
    gw_real friction_torque;          /**< T_f on the flywheel [N m] */
    gw_real friction_power;           /**< -T_f phi' >= 0 [W] */
    gw_real net_electrical_power;     /**< generator_power - motor_electrical_power [W] */
    gw_real pto_energy;               /**< int pto_power dt [J] (= gw_sim_energy.pto_energy) */
    gw_real generator_energy;         /**< int generator_power dt [J] */
    gw_real motor_work;               /**< int motor_power dt [J] (= gw_sim_energy.motor_work) */
    gw_real motor_electrical_energy;  /**< int motor_electrical_power dt [J] */
    gw_real friction_loss;            /**< int friction_power dt [J] */
    gw_real net_electrical_energy;    /**< generator_energy - motor_electrical_energy [J] */
} gw_sim_power;

/**
 * @brief Power and energy figures of the current state (instantaneous ones
 *        with the law in effect during the last step).
 * @return GW_OK; GW_EINVAL (NULL, struct_size < sizeof(size_t)). *out untouched on failure.
 */
GW_API gw_status gw_sim_get_power(const gw_sim *s, gw_sim_power *out);

/* ---- v0.3: integrator statistics, quadratic drag ---------------------- */

/**
 * Integrator statistics of a simulator (gw_sim_get_stats,
 * gw_body_sim_get_stats), cumulative since creation or the last reset;
 * output struct: set struct_size (sizeof(gw_step_stats), or an older
 * layout's size) before the call, only the fields that fit are written.
 *
 * A step is one dt of gw_sim_step / gw_body_sim_step. It is taken as one
 * RK4 step, or as m RK4 substeps of dt / m when one rule asks for it; the
 * rule that set m is counted (exactly one per substepped step):
 * - damping: stiff PTO damping c(eps) dt / I_eps > 0.5, or stiff quadratic
 *   drag 2 b_q |v| dt / (M + A_inf) > 0.5 (m = the smallest count that
 *   brings it to 0.5, at most 256);
 * - stop: a gimbal in contact with its end stop or able to reach it within
 *   the step: the step is cut where a gimbal enters the contact, reaches
 *   the no-pull clamp or leaves (located, at most 3 per step) and where a
 *   PTO saturation switches on or off (located, at most 4 per step) into
 *   pieces: RK4 steps of at most dt/2 out of contact, order-6 Runge-Kutta
 *   steps (7 right-hand sides each) in contact, at least 3 per dt and more
 *   for a stiffer or overdamped contact (m = the pieces; docs/physics.md
 *   section 4); a step with more changes than that takes the stop's
 *   uniform RK4 substeps (m = 34 by default);
 * - saturation: a PTO saturation switching on or off inside a step away
 *   from the stops: the switch located by the stop's contact integrator as
 *   above (m = its pieces, RK4 steps of at most dt/2), with or without a
 *   stop; in gw_body_sim only m = 8 uniform substeps when the body has
 *   neither the integrator's work space (a finite stop or torque_max at
 *   creation) nor a state short enough for it on the stack (ny plus the
 *   stepped energy integrals <= 32; docs/physics.md section 4).
 * Worst-case timing of a step is its right-hand side count: max_rhs_in_step
 * (4 for a plain RK4 step; a gimbal resting against the default stop at
 * dt = 0.01: 21; a step at the stop also counts a discarded trial RK4 step
 * when it ran one, which rk4_steps counts too).
 */
typedef struct gw_step_stats {
    size_t struct_size;               /**< set by the caller */
    uint64_t steps;                   /**< accepted steps */
    uint64_t substeps;                /**< RK4 (sub)steps making up the accepted steps (1 for a plain step) */
    uint64_t max_substeps_in_step;    /**< largest substep count of one step (0 before the first step) */
    uint64_t resubstepped_damping;    /**< steps substepped for stiff damping or drag */
    uint64_t resubstepped_stop;       /**< steps substepped at or near an end stop */
    uint64_t resubstepped_saturation; /**< steps substepped for a saturation switch */
    uint64_t rk4_steps;               /**< RK (sub)steps executed, discarded trial steps included */
    uint64_t rhs_evaluations;         /**< right-hand sides evaluated (4 per RK4 step, 7 per order-6 contact piece; v0.3) */
    uint64_t max_rhs_in_step;         /**< most right-hand sides of one step (0 before the first step; v0.3) */
} gw_step_stats;

/**
 * @brief Integrator statistics since creation or gw_sim_reset().
 * @return GW_OK; GW_EINVAL (NULL, out->struct_size < sizeof(size_t));
 *         GW_ESTATE (s not a live simulator). *out untouched on failure.
 */
GW_API gw_status gw_sim_get_stats(const gw_sim *s, gw_step_stats *out);

/**
 * @brief Quadratic hull damping b_q [N m s^2/rad^2]: a moment
 *        -b_q |delta'| delta' on the hull (docs/drag.md), from the
 *        next step on. Its dissipation is gw_sim_energy.drag_loss. Kept
 *        across gw_sim_reset(); 0 by default. Steps with
 *        2 b_q |delta'| dt / (I_h + A_inf) > 0.5 are substepped
 *        (gw_step_stats.resubstepped_damping).
 * @return GW_OK; GW_EINVAL (s NULL, b_q < 0); GW_ENONFINITE (NaN/Inf);
 *         GW_ESTATE (not a live simulator). s unchanged on failure.
 */
GW_API gw_status gw_sim_set_quadratic_damping(gw_sim *s, gw_real b_q);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_SIM_H */
