/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file sim_io.h
 * @brief Bulk trajectories, state save/restore and binding helpers for the
 *        pitch-only simulator (runtime tier), for embedding gyrowec in other
 *        simulators and languages (FMI, Python, Octave/MATLAB: docs/embedding.md).
 *
 * - gw_sim_run() advances n steps and writes chosen channels every k-th
 *   step into one caller array: one call instead of a loop over
 *   gw_sim_step() + gw_sim_get_state() in the caller's language.
 * - gw_sim_state_size() / gw_sim_save_state() / gw_sim_restore_state()
 *   serialise the complete dynamic state of a simulator into a caller
 *   buffer and restore it into a simulator made from the same parameters
 *   (FMI get/set/serialise FMU state, Monte-Carlo restarts).
 * - gw_max_rad_order(), gw_status_count(), gw_sim_channel_count(),
 *   gw_struct_size(): constants and struct sizes as functions, so a binding
 *   checks its mirrored layouts against the library it loaded.
 *
 * Nothing here allocates or does I/O.
 * @note Threads: as sim.h (one gw_sim belongs to one thread at a time).
 */
#ifndef GYROWEC_SIM_IO_H
#define GYROWEC_SIM_IO_H

#include "common.h"
#include "sim.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- trajectory channels ---------------------------------------------- */

/**
 * Channels of gw_sim_run() / gw_sim_sample(): bit i of the mask selects
 * channel i; the selected channels are the columns of a row, in ascending
 * bit order. Values as in gw_sim_state and gw_sim_energy (SI, radians).
 * Append only; never renumber.
 */
#define GW_SIM_CHANNEL_TABLE(X)                                               \
    X(GW_SIM_CH_T, 0, "t", "s")                                                \
    X(GW_SIM_CH_PITCH, 1, "pitch", "rad")                                      \
    X(GW_SIM_CH_PITCH_RATE, 2, "pitch_rate", "rad/s")                          \
    X(GW_SIM_CH_PRECESSION, 3, "precession", "rad")                            \
    X(GW_SIM_CH_PRECESSION_RATE, 4, "precession_rate", "rad/s")                \
    X(GW_SIM_CH_SPIN_SPEED, 5, "spin_speed", "rad/s")                          \
    X(GW_SIM_CH_EXCITATION_MOMENT, 6, "excitation_moment", "N m")              \
    X(GW_SIM_CH_RADIATION_MOMENT, 7, "radiation_moment", "N m")                \
    X(GW_SIM_CH_GYRO_MOMENT, 8, "gyro_moment", "N m")                          \
    X(GW_SIM_CH_PTO_TORQUE, 9, "pto_torque", "N m")                            \
    X(GW_SIM_CH_PTO_POWER, 10, "pto_power", "W")                               \
    X(GW_SIM_CH_PTO_DAMPING_POWER, 11, "pto_damping_power", "W")               \
    X(GW_SIM_CH_MOTOR_TORQUE, 12, "motor_torque", "N m")                       \
    X(GW_SIM_CH_PTO_ENERGY, 13, "pto_energy", "J")                             \
    X(GW_SIM_CH_EXCITATION_WORK, 14, "excitation_work", "J")                   \
    X(GW_SIM_CH_RADIATED_ENERGY, 15, "radiated_energy", "J")                   \
    X(GW_SIM_CH_DAMPING_LOSS, 16, "damping_loss", "J")                         \
    X(GW_SIM_CH_MOTOR_WORK, 17, "motor_work", "J")                             \
    X(GW_SIM_CH_MECHANICAL_ENERGY, 18, "mechanical_energy", "J")

/** Channel numbers (bit positions of the mask). */
typedef enum gw_sim_channel {
#define GW_SIM_CHANNEL_ENUM_(name, bit, label, unit) name = bit,
    GW_SIM_CHANNEL_TABLE(GW_SIM_CHANNEL_ENUM_)
#undef GW_SIM_CHANNEL_ENUM_
    GW_SIM_CHANNEL_COUNT /**< number of channels (19) */
} gw_sim_channel;

/** Mask bit of channel c. */
#define GW_SIM_MASK(c) (1ul << (unsigned)(c))
/** Every channel. */
#define GW_SIM_MASK_ALL ((1ul << (unsigned)GW_SIM_CHANNEL_COUNT) - 1ul)

/**
 * @brief Write the current values of the channels in mask into one row.
 * @param s    simulator.
 * @param mask channel mask (GW_SIM_MASK bits), nonzero, no bit >= GW_SIM_CHANNEL_COUNT.
 * @param row  at least popcount(mask) values, in ascending channel order.
 * @return GW_OK; GW_EINVAL (NULL, mask 0 or unknown bits). row untouched on failure.
 */
GW_API gw_status gw_sim_sample(const gw_sim *s, unsigned long mask, gw_real *row);

/**
 * @brief Advance nsteps RK4 steps and write a trajectory of the channels in
 *        mask after every `every`-th step. Never allocates.
 *
 * The result is bit for bit that of nsteps calls gw_sim_step(s, 1) with
 * gw_sim_sample() after the steps every, 2 every, ...: floor(nsteps / every)
 * rows, row j (0-based) at step (j + 1) every of this call. The initial
 * state is not written (take it with gw_sim_sample() first if wanted).
 * Row r, column c is data[r * popcount(mask) + c] (row-major).
 * @param s        simulator.
 * @param nsteps   steps to advance (0: nothing happens, *rows = 0).
 * @param every    sampling stride in steps, >= 1.
 * @param mask     channel mask, as gw_sim_sample().
 * @param data     capacity * popcount(mask) values (may be NULL only when
 *                 floor(nsteps / every) = 0).
 * @param capacity rows data holds; must be >= floor(nsteps / every).
 * @param rows     receives the rows written (required).
 * @return GW_OK; GW_EINVAL (NULL, every 0, bad mask); GW_ENOMEM (capacity
 *         too small: nothing is stepped); the statuses of gw_sim_step()
 *         (GW_ENONFINITE, GW_ESTATE): the simulator stops where
 *         gw_sim_step() stops, and *rows tells how many rows were written
 *         before (those rows are valid).
 */
GW_API gw_status gw_sim_run(gw_sim *s, size_t nsteps, size_t every, unsigned long mask,
                            gw_real *data, size_t capacity, size_t *rows);

/* ---- state save / restore ---------------------------------------------- */

/** Version of the gw_sim_save_state() format (in its header); 2 since v0.3
 *  (statistics, drag, the loss model and the drag integral in the payload). */
#define GW_SIM_STATE_VERSION 2u

/**
 * @brief Bytes gw_sim_save_state() writes for this simulator (the same for
 *        every simulator made from the same parameters by the same library).
 * @return GW_OK; GW_EINVAL (NULL).
 */
GW_API gw_status gw_sim_state_size(const gw_sim *s, size_t *bytes);

/**
 * @brief Serialise the complete dynamic state into buf.
 *
 * Saved: time (step count), the integrated state (pitch, precession, spin,
 * radiation states, energy integrals), the wave phasors, the inputs set
 * since creation (moment, commanded torque, PTO gains, losses, end stop)
 * and a GW_ENONFINITE stop. The bytes hold no pointers (a buffer may be
 * copied, stored and restored in another process running the same library
 * build): a 40-byte header (magic "gwSS", GW_SIM_STATE_VERSION,
 * sizeof(gw_real), total length, a 64-bit fingerprint of the parameters the
 * simulator was made from, a 64-bit checksum of the payload) and the
 * payload (native byte order).
 * @param s     simulator; with an attached controller (gw_sim_set_controller)
 *              the state cannot be saved: GW_EUNSUP (the controller's own
 *              adaptation state is not part of the simulator).
 * @param buf   at least gw_sim_state_size() bytes, any alignment.
 * @param bytes size of buf.
 * @return GW_OK; GW_EINVAL (NULL); GW_ENOMEM (bytes too small: buf
 *         untouched); GW_EUNSUP (controller attached).
 */
GW_API gw_status gw_sim_save_state(const gw_sim *s, void *buf, size_t bytes);

/**
 * @brief Restore a state saved by gw_sim_save_state() into s, which must
 *        have been made from the same parameters (hull, gyro, wave, dt,
 *        initial state). After it, s steps bit-identically to the saved
 *        simulator from the moment of saving.
 * @param s     simulator (not a controller-driven one).
 * @param buf   the saved bytes, any alignment.
 * @param bytes their length.
 * @return GW_OK; GW_EINVAL (NULL; or a buffer from a simulator made from
 *         different parameters: fingerprint mismatch); GW_ESIZE (truncated:
 *         fewer bytes than the header says, or shorter than a header; or a
 *         state of another configuration, whose length differs); GW_EPARSE
 *         (not a saved state: bad magic, more bytes than the header says,
 *         checksum or contents); GW_EUNSUP (other
 *         format version or real precision; or a controller is attached).
 *         s is unchanged on failure.
 */
GW_API gw_status gw_sim_restore_state(gw_sim *s, const void *buf, size_t bytes);

/* ---- constants as functions (for bindings) ----------------------------- */

/** @brief GW_MAX_RAD_ORDER of the loaded library. @note Cannot fail. */
GW_API size_t gw_max_rad_order(void);

/** @brief Number of entries of GW_STATUS_TABLE (codes 0 .. -(count-1)). @note Cannot fail. */
GW_API int gw_status_count(void);

/** @brief GW_SIM_CHANNEL_COUNT of the loaded library. @note Cannot fail. */
GW_API int gw_sim_channel_count(void);

#if !defined(GW_USE_FLOAT)
/* ---- binding helpers of libgyrowec (double) only ------------------------ */

/**
 * @brief Name of a channel ("pitch_rate") and its SI unit ("rad/s").
 * @param c    channel number, 0 <= c < GW_SIM_CHANNEL_COUNT.
 * @param unit receives the unit string (static), or NULL.
 * @return a static string; NULL when c is out of range (then *unit untouched).
 * @note Cannot fail otherwise; thread-safe.
 */
GW_API const char *gw_sim_channel_name(int c, const char **unit);

/**
 * @brief Name and SI unit of a channel, in the getter grammar (v0.3;
 *        gw_sim_channel_name() is the older form and stays).
 * @param c    channel number, 0 <= c < GW_SIM_CHANNEL_COUNT.
 * @param name receives the name ("pitch_rate"), a static string.
 * @param unit receives the unit ("rad/s"), a static string, or NULL.
 * @return GW_OK; GW_EINVAL (name NULL); GW_ESIZE (c out of range). On
 *         failure *name and *unit are untouched. Thread-safe.
 */
GW_API gw_status gw_sim_get_channel(int c, const char **name, const char **unit);

/**
 * Struct identifiers for gw_struct_size() (double library only: the float
 * runtime has no binding helpers). Append only; never renumber.
 */
typedef enum gw_struct_id {
    GW_STRUCT_HULL_PARAMS = 0,      /**< gw_hull_params */
    GW_STRUCT_RADIATION = 1,        /**< gw_radiation */
    GW_STRUCT_GYRO_PARAMS = 2,      /**< gw_gyro_params */
    GW_STRUCT_PTO_PARAMS = 3,       /**< gw_pto_params */
    GW_STRUCT_WAVE_COMPONENT = 4,   /**< gw_wave_component */
    GW_STRUCT_WAVE = 5,             /**< gw_wave */
    GW_STRUCT_SIM_PARAMS = 6,       /**< gw_sim_params */
    GW_STRUCT_SIM_STATE = 7,        /**< gw_sim_state */
    GW_STRUCT_SIM_ENERGY = 8,       /**< gw_sim_energy */
    GW_STRUCT_SIM_LOSS_PARAMS = 9,      /**< gw_sim_loss_params */
    GW_STRUCT_SIM_POWER = 10,       /**< gw_sim_power */
    GW_STRUCT_CONTROL_PARAMS = 11,  /**< gw_control_params */
    GW_STRUCT_HYDRO_LOAD_PARAMS = 12, /**< gw_hydro_load_params */
    GW_STRUCT_RADFIT_PARAMS = 13,   /**< gw_radfit_params */
    GW_STRUCT_RADFIT_QUALITY = 14,  /**< gw_radfit_quality */
    GW_STRUCT_SEA_PARAMS = 15,      /**< gw_sea_params */
    GW_STRUCT_COUNT                 /**< number of identifiers */
} gw_struct_id;

/**
 * @brief sizeof the struct `id` names, as compiled into the loaded library.
 * @param id   a gw_struct_id.
 * @param size receives the size in bytes.
 * @return GW_OK; GW_EINVAL (size NULL); GW_ESIZE (id out of range; GW_EINVAL
 *         before v0.3). *size is untouched on failure.
 * @note In libgyrowec (double) only; libgyrowec_f does not export it.
 */
GW_API gw_status gw_struct_size(int id, size_t *size);
#endif /* !GW_USE_FLOAT */

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_SIM_IO_H */
