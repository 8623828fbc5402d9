/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file body.h
 * @brief Six-DOF hull with 1..GW_MAX_UNITS gyro units and MIMO radiation,
 *        fixed-step RK4 (runtime tier).
 *
 * Contract: design/API.md "v0.2 additions"; equations: docs/physics.md
 * (six DOF section). DOF order surge, sway, heave, roll, pitch, yaw; 6x6
 * matrices row-major, SI, about the BEM reference point.
 *
 * (Contract skeleton: declarations from API.md; the six-DOF work fills in
 * the documentation of statuses and the implementation.)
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

#define GW_DOF_SURGE 0x01u
#define GW_DOF_SWAY  0x02u
#define GW_DOF_HEAVE 0x04u
#define GW_DOF_ROLL  0x08u
#define GW_DOF_PITCH 0x10u
#define GW_DOF_YAW   0x20u
#define GW_DOF_ALL   0x3Fu

/** Most gyro units one body can carry. */
#define GW_MAX_UNITS 4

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

GW_API gw_status gw_body_params_init(gw_body_params *p);

/** One gyro unit on the hull; fill with gw_unit_params_init(). */
typedef struct gw_unit_params {
    size_t struct_size;            /**< sizeof(gw_unit_params), set by init */
    const gw_gyro_params *gyro;    /**< required */
    const gw_pto_params *pto;      /**< NULL: free gimbal */
    gw_real mount[9];              /**< R_u row-major; columns = precession axis, second axis,
                                        spin axis at eps = 0, in hull axes; default identity */
} gw_unit_params;

GW_API gw_status gw_unit_params_init(gw_unit_params *p);

/** Per-DOF excitation f_i(t) = sum_k amplitude[6k+i] cos(omega[k] t + phase[6k+i]). */
typedef struct gw_body_wave {
    size_t struct_size;      /**< sizeof(gw_body_wave) */
    size_t n;                /**< components */
    const gw_real *omega;    /**< n [rad/s] */
    const gw_real *amplitude;/**< n x 6 [N or N m] */
    const gw_real *phase;    /**< n x 6 [rad] */
} gw_body_wave;

typedef struct gw_body_sim gw_body_sim;

GW_API gw_status gw_body_sim_workspace_size(const gw_sim_params *p, const gw_body_params *body,
    const gw_unit_params *units, size_t nunits, const gw_body_wave *wave, size_t *bytes);
GW_API gw_status gw_body_sim_init_static(const gw_sim_params *p, const gw_body_params *body,
    const gw_unit_params *units, size_t nunits, const gw_body_wave *wave,
    void *mem, size_t bytes, gw_body_sim **out);
/** Only p->dt of gw_sim_params is used; start at rest (set_state to change). */
GW_API gw_status gw_body_sim_create(const gw_sim_params *p, const gw_body_params *body,
    const gw_unit_params *units, size_t nunits, const gw_body_wave *wave, gw_body_sim **out);
GW_API gw_status gw_body_sim_set_state(gw_body_sim *s, const gw_real x[6], const gw_real v[6]);
GW_API gw_status gw_body_sim_step(gw_body_sim *s, size_t nsteps);
GW_API gw_status gw_body_sim_set_force(gw_body_sim *s, const gw_real f[6]);
GW_API gw_status gw_body_sim_reset(gw_body_sim *s);

typedef struct gw_body_state {
    size_t struct_size;      /**< caller sets sizeof(gw_body_state) */
    gw_real t;               /**< [s] */
    gw_real x[6];            /**< displacements [m, rad] */
    gw_real v[6];            /**< velocities [m/s, rad/s] */
} gw_body_state;

typedef struct gw_unit_state {
    size_t struct_size;      /**< caller sets sizeof(gw_unit_state) */
    gw_real precession, precession_rate, spin_rate, pto_torque, pto_power, motor_torque;
    gw_real moment_on_hull[3];   /**< -R_u (dl/dt + w x l), hull axes [N m] */
} gw_unit_state;

/** Energy flows [J]: excitation_work + external_work + motor_work =
 *  (mechanical_energy - initial) + pto_energy + radiated_energy + damping_loss
 *  + restoring_work + endstop_loss + friction_loss. */
typedef struct gw_body_energy {
    size_t struct_size;      /**< caller sets sizeof(gw_body_energy) */
    gw_real excitation_work, external_work, pto_energy, radiated_energy, damping_loss,
            restoring_work, motor_work, endstop_loss, friction_loss, mechanical_energy;
} gw_body_energy;

GW_API gw_status gw_body_sim_get_state(const gw_body_sim *s, gw_body_state *out);
GW_API gw_status gw_body_sim_get_unit(const gw_body_sim *s, size_t u, gw_unit_state *out);
GW_API gw_status gw_body_sim_get_energy(const gw_body_sim *s, gw_body_energy *out);
GW_API void gw_body_sim_free(gw_body_sim *s);

#ifdef __cplusplus
}
#endif

#endif /* GYROWEC_BODY_H */
