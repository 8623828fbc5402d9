/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file body_io.h
 * @brief Bulk trajectories and state save/restore of the six-DOF body
 *        simulator (runtime tier), as sim_io.h does for gw_sim: for FMI
 *        co-simulation, bindings (Python, Octave) and Monte-Carlo restarts.
 *
 * - gw_body_sim_run() advances n steps and writes chosen channels every
 *   k-th step into one caller array (no allocation).
 * - gw_body_sim_state_size() / gw_body_sim_save_state() /
 *   gw_body_sim_restore_state() serialise the complete dynamic state into
 *   relocatable bytes (the container of gw_sim_save_state(): 40-byte header
 *   with magic "gwBS", GW_BODY_STATE_VERSION, sizeof(gw_real), length, a
 *   fingerprint of the creation parameters and a checksum) and restore it
 *   into a simulator made from the same parameters.
 *
 * Nothing here allocates or does I/O.
 * @note Threads: as body.h (one gw_body_sim belongs to one thread at a time).
 */
#ifndef GYROWEC_BODY_IO_H
#define GYROWEC_BODY_IO_H

#include "common.h"
#include "body.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * Channels of gw_body_sim_run() / gw_body_sim_sample(): bit c of the mask
 * (GW_BODY_MASK(c)) selects channel c; a channel is a group of columns
 * (its width below, nu = the simulator's units), written in ascending
 * channel order. Values as in gw_body_state, gw_unit_state and
 * gw_body_energy (SI, radians). Append only; never renumber.
 */
typedef enum gw_body_channel {
    GW_BODY_CH_T = 0,                /**< 1 column: t [s] */
    GW_BODY_CH_X = 1,                /**< 6: displacements surge..yaw [m, rad] (inactive DOFs 0) */
    GW_BODY_CH_V = 2,                /**< 6: velocities [m/s, rad/s] */
    GW_BODY_CH_PRECESSION = 3,       /**< nu: eps of each unit [rad] */
    GW_BODY_CH_PRECESSION_RATE = 4,  /**< nu: eps' [rad/s] */
    GW_BODY_CH_SPIN_RATE = 5,        /**< nu: spin rate relative to the gimbal [rad/s] */
    GW_BODY_CH_PTO_TORQUE = 6,       /**< nu: PTO torque [N m] */
    GW_BODY_CH_PTO_POWER = 7,        /**< nu: -T eps' [W] */
    GW_BODY_CH_MOTOR_TORQUE = 8,     /**< nu: spin motor torque [N m] */
    GW_BODY_CH_MOMENT_ON_HULL = 9,   /**< 3 nu: roll, pitch, yaw moment of unit 0, then unit 1, ... [N m] */
    GW_BODY_CH_EXCITATION_WORK = 10, /**< 1: [J] */
    GW_BODY_CH_EXTERNAL_WORK = 11,   /**< 1: [J] */
    GW_BODY_CH_PTO_ENERGY = 12,      /**< 1: [J] */
    GW_BODY_CH_RADIATED_ENERGY = 13, /**< 1: [J] */
    GW_BODY_CH_DAMPING_LOSS = 14,    /**< 1: [J] */
    GW_BODY_CH_RESTORING_WORK = 15,  /**< 1: [J] */
    GW_BODY_CH_MOTOR_WORK = 16,      /**< 1: [J] */
    GW_BODY_CH_ENDSTOP_LOSS = 17,    /**< 1: [J] */
    GW_BODY_CH_FRICTION_LOSS = 18,   /**< 1: [J] (0) */
    GW_BODY_CH_MECHANICAL_ENERGY = 19, /**< 1: [J] */
    GW_BODY_CHANNEL_COUNT            /**< number of channels (20) */
} gw_body_channel;

/** Mask bit of channel c. */
#define GW_BODY_MASK(c) (1ul << (unsigned)(c))
/** Every channel. */
#define GW_BODY_MASK_ALL ((1ul << (unsigned)GW_BODY_CHANNEL_COUNT) - 1ul)

/**
 * @brief Columns of one row of the channels in mask for this simulator.
 * @param mask channel mask, nonzero, no bit >= GW_BODY_CHANNEL_COUNT.
 * @param ncol receives the width (1 + 6 + 6 + 6 nu + 3 nu + 10 at most).
 * @return GW_OK; GW_EINVAL (NULL, bad mask); GW_ESTATE (s not live).
 */
GW_API gw_status gw_body_sim_row_width(const gw_body_sim *s, unsigned long mask, size_t *ncol);

/**
 * @brief Write the current values of the channels in mask into one row
 *        (the values gw_body_sim_get_state, _get_unit and _get_energy give).
 * @param row gw_body_sim_row_width() values.
 * @return GW_OK; GW_EINVAL (NULL, bad mask); GW_ESTATE (s not live). row
 *         untouched on failure.
 */
GW_API gw_status gw_body_sim_sample(const gw_body_sim *s, unsigned long mask, gw_real *row);

/**
 * @brief Advance nsteps RK4 steps and write the channels in mask after
 *        every `every`-th step. Never allocates.
 *
 * Bit for bit the result of nsteps calls gw_body_sim_step(s, 1) with
 * gw_body_sim_sample() after the steps every, 2 every, ...:
 * floor(nsteps / every) rows; the initial state is not written. Row r,
 * column c is data[r * ncol + c], ncol = gw_body_sim_row_width().
 * @param nsteps   steps to advance (0: nothing happens, *rows = 0).
 * @param every    sampling stride in steps, >= 1.
 * @param mask     channel mask, as gw_body_sim_sample().
 * @param data     capacity * ncol values (may be NULL only when floor(nsteps / every) = 0).
 * @param capacity rows data holds; must be >= floor(nsteps / every).
 * @param rows     receives the rows written (required).
 * @return GW_OK; GW_EINVAL (NULL, every 0, bad mask); GW_ENOMEM (capacity
 *         too small: nothing is stepped); GW_ESTATE (s not live); the
 *         statuses of gw_body_sim_step() (GW_ENONFINITE): the simulator
 *         stops where gw_body_sim_step() stops and *rows tells how many
 *         rows were written before (those rows are valid).
 */
GW_API gw_status gw_body_sim_run(gw_body_sim *s, size_t nsteps, size_t every, unsigned long mask,
                                 gw_real *data, size_t capacity, size_t *rows);

/** Version of the gw_body_sim_save_state() format (in its header); 2 since
 *  v0.3 (statistics, drag, per-unit inputs and integrals in the payload). */
#define GW_BODY_STATE_VERSION 2u

/**
 * @brief Bytes gw_body_sim_save_state() writes for this simulator (the same
 *        for every simulator made from the same parameters by the same build).
 * @return GW_OK; GW_EINVAL (NULL); GW_ESTATE (s not live).
 */
GW_API gw_status gw_body_sim_state_size(const gw_body_sim *s, size_t *bytes);

/**
 * @brief Serialise the complete dynamic state into buf: time (step count),
 *        hull, unit, spin, radiation and energy states, the wave phasors,
 *        the inputs set since creation (external force, the units' PTO
 *        laws), the reset state and a GW_ENONFINITE stop. No pointers (the
 *        bytes may be copied, stored and restored in another process running
 *        the same library build); native byte order.
 * @param buf   at least gw_body_sim_state_size() bytes, any alignment.
 * @param bytes size of buf.
 * @return GW_OK; GW_EINVAL (NULL); GW_ENOMEM (bytes too small: buf
 *         untouched); GW_ESTATE (s not live); GW_EUNSUP (a unit is driven
 *         by a controller, gw_body_sim_set_controller: its state is not
 *         saved; buf untouched).
 */
GW_API gw_status gw_body_sim_save_state(const gw_body_sim *s, void *buf, size_t bytes);

/**
 * @brief Restore a state saved by gw_body_sim_save_state() into s, made from
 *        the same parameters (dt, hull, radiation, units, wave); s then
 *        steps bit-identically to the saved simulator from the moment of saving.
 * @return GW_OK; GW_EINVAL (NULL; a state of a simulator made from other
 *         parameters: fingerprint); GW_ESIZE (shorter than a header,
 *         truncated, or another configuration's length); GW_EPARSE (not a
 *         saved body state: magic, length, checksum or contents; also
 *         more bytes than the state's length); GW_EUNSUP (other format
 *         version or real precision; a unit of s driven by a controller);
 *         GW_ESTATE (s not live). s is unchanged on failure.
 */
GW_API gw_status gw_body_sim_restore_state(gw_body_sim *s, const void *buf, size_t bytes);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_BODY_IO_H */
