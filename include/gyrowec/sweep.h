/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file sweep.h
 * @brief Parameter sweeps: many independent time-domain simulations over a
 *        grid of waves, flywheel speeds, PTO stiffnesses and dampings, with
 *        the power statistics of docs/physics.md section 8, run on parallel
 *        threads and shardable over processes (host tier).
 *
 * The grid is the Cartesian product of four axes, outermost first:
 * wave (i_wave) x spin speed (i_speed) x PTO stiffness (i_stiffness) x
 * PTO damping (i_damping). The flat index of a point is
 *   ((i_wave * n_speed + i_speed) * n_stiffness + i_stiffness) * n_damping + i_damping,
 * where an axis given with n = 0 has one value: the base parameter's.
 *
 * Each point is one gw_sim run from the base initial state over `duration`
 * seconds (with the hull's quadratic_damping, when set, through
 * gw_sim_set_quadratic_damping); the statistics come from the last `window` seconds (shortened to
 * a whole number of periods of the wave's design frequency when it has one):
 * - mean_power: PTO shaft energy over the window / window length (from the
 *   simulator's energy integral, so exact to the RK4 truncation error);
 * - rms_power, peak_power: RMS and maximum of P_shaft(t) = -T eps' (the PTO
 *   shaft power) sampled at every step; damping_peak_power: maximum of
 *   P_d(t) = c eps'^2 (the paper's P_d);
 * - pitch_amp, precession_amp: half peak-to-peak over the window;
 *   precession_max: max |eps|; motor_torque_peak: max |T_m| (HELD spin).
 * Maxima and minima are refined by a parabola through the three samples
 * around each discrete extremum (exact to O((w dt)^4) for a sinusoid).
 *
 * Determinism: every point is computed by the same code from the same
 * inputs, independently of the others, so results are identical to the
 * last bit for any thread count, any shard layout and any scheduling
 * (points are handed to threads dynamically). Results are written with
 * their padding bytes zeroed, so memcmp of two result arrays is meaningful.
 *
 * Processes (MPI or any other launcher): set shard_index = rank and
 * shard_count = nranks; gw_sweep_run then computes only the points with
 * index % shard_count == shard_index and leaves the other entries of the
 * result array untouched. libgyrowec does not link MPI: zero-fill the
 * arrays, run the shard, and combine them (e.g. MPI_Reduce with MPI_BOR on
 * MPI_BYTE, or a gather); see examples/figure7_sweep_mpi.c and docs/sweeps.md.
 *
 * @note Threads: gw_sweep_run creates and joins its own POSIX threads; the
 *       arrays the params point to are read concurrently and must not change
 *       during the call. Different sweeps may run concurrently.
 * @note Memory: gw_sweep_run allocates one simulator per point (freed at
 *       once) and its thread handles; results are the caller's.
 */
#ifndef GYROWEC_SWEEP_H
#define GYROWEC_SWEEP_H

#if defined(GW_BUILDING_RUNTIME)
#  error "sweep.h is host tier: the runtime tier must not include it"
#endif
#if defined(GW_USE_FLOAT) && !defined(GW_BUILDING_LIBRARY)
#  error "sweep.h is host tier (double): it is not part of the float runtime libgyrowec_f"
#endif

#include "common.h"
#include "cummins.h"
#include "gyro.h"
#include "pto.h"
#include "sim.h"
#include "wave.h"

#ifdef __cplusplus
extern "C" {
#endif

/** How the PTO stiffness of each point is chosen. */
typedef enum gw_sweep_k_rule {
    GW_SWEEP_K_LIST,          /**< from the stiffness list (or the base pto's when the list is empty) */
    GW_SWEEP_K_RESONANT,      /**< k = I_eps w_d^2, I_eps = I + I_gx: tunes the gimbal (physics.md 4) */
    GW_SWEEP_K_SPIN_INERTIA   /**< k = J w_d^2: the seed paper's choice (not resonant) */
} gw_sweep_k_rule;

/**
 * Progress callback: `done` of `total` points of this shard are finished.
 * Called after every point from a worker thread, serialised by a mutex
 * (never concurrently); it must not call gw_sweep_run on the same params.
 */
typedef void (*gw_sweep_progress_fn)(void *user, size_t done, size_t total);

/** A sweep; fill with gw_sweep_params_init(), then set the base model and the axes. */
typedef struct gw_sweep_params {
    size_t struct_size;          /**< sizeof(gw_sweep_params), set by init */
    const gw_sim_params *sim;    /**< time step and initial state of every run; NULL (default):
                                      gw_sim_params_init's */
    const gw_hull_params *hull;  /**< the hull (not swept); required */
    const gw_gyro_params *gyro;  /**< base gyro, required; spin_speed is replaced by the speed axis */
    const gw_pto_params *pto;    /**< base PTO; stiffness and damping replaced by their axes;
                                      NULL (default): gw_pto_params_init's */
    /* the four sets are read (copied) by each call, never kept */

    size_t n_waves;              /**< >= 1 */
    const gw_wave *waves;        /**< n_waves excitations (each copied by its simulator) */
    const double *wave_omega;    /**< design frequency w_d of each wave [rad/s], >= 0, for the
                                      k rules and whole-period windows (use w_p for a sea;
                                      0 = none); NULL: the frequency of each wave's largest
                                      component */
    size_t n_speeds;             /**< 0 = the base gyro's spin_speed */
    const double *speeds;        /**< flywheel speeds [rad/s], finite */
    gw_sweep_k_rule k_rule;      /**< default GW_SWEEP_K_LIST */
    size_t n_stiffness;          /**< GW_SWEEP_K_LIST only; 0 = the base pto's stiffness */
    const double *stiffness;     /**< [N m/rad], finite */
    size_t n_damping;            /**< 0 = the base pto's damping */
    const double *damping;       /**< [N m s/rad], finite, >= 0 */

    double duration;             /**< simulated time per point [s], >= dt, at most 1e15 steps
                                      (duration / sim.dt <= 1e15, else GW_EINVAL); default 60 */
    double window;               /**< statistics over the last window [s], dt <= window <= duration;
                                      default 20 */
    unsigned threads;            /**< worker threads; 0 (default) = online processors */
    size_t shard_index;          /**< run points with index % shard_count == shard_index; default 0 */
    size_t shard_count;          /**< >= 1, shard_index < shard_count; default 1 */
    gw_sweep_progress_fn progress; /**< optional */
    void *progress_user;         /**< passed to progress */
    /* ---- v0.3 (read only when struct_size covers it; the v0.2 layout ends above) ---- */
    double quadratic_damping;    /**< the hull's quadratic (viscous) pitch damping b_q
                                      [N m s^2/rad^2] (physics.md section 10), finite, >= 0,
                                      set in every point's simulator with
                                      gw_sim_set_quadratic_damping; default 0 (none: the
                                      results are bit-identical to a v0.2 sweep) */
} gw_sweep_params;

/** Statistics of one grid point (docs/physics.md section 8); output: set struct_size
 *  (of the first entry of an array: it is the array's stride) before the call. */
typedef struct gw_sweep_result {
    size_t struct_size;          /**< set by the caller (sizeof, or an older layout's size): the library writes only the fields that fit */
    gw_status status;            /**< GW_OK, or the simulator's failure (e.g. GW_ENONFINITE:
                                      the run blew up; the statistics are then NAN) */
    size_t index;                /**< flat index */
    size_t i_wave, i_speed, i_stiffness, i_damping;  /**< axis indices */
    double omega;                /**< design frequency of the wave [rad/s] (0 = none) */
    double spin_speed;           /**< [rad/s] */
    double stiffness;            /**< PTO k used [N m/rad] */
    double damping;              /**< PTO c used [N m s/rad] */
    double window;               /**< statistics window actually used [s] */
    double mean_power;           /**< mean absorbed (shaft) power over the window [W] */
    double rms_power;            /**< RMS of P_shaft(t) = -T eps' [W] (not "the power") */
    double peak_power;           /**< max P_shaft(t) [W] */
    double damping_peak_power;   /**< max P_d(t) = c eps'^2 [W] (the paper's P_d) */
    double pitch_amp;            /**< half peak-to-peak pitch [rad] */
    double precession_amp;       /**< half peak-to-peak precession [rad] */
    double precession_max;       /**< max |eps| [rad] (end stop / tumbling check) */
    double motor_torque_peak;    /**< max |T_m| of the spin motor [N m] (0 for FREE spin) */
    double energy_residual;      /**< |W_exc + W_m - dE - W_pto - W_rad - W_loss - W_drag| / max(|W_exc|, |W_pto|)
                                      over the whole run: the energy balance check */
} gw_sweep_result;

/**
 * @brief Defaults: sim/hull/gyro/pto NULL (set hull and gyro), no axes, K_LIST,
 *        duration 60 s, window 20 s, threads 0, one shard, no drag.
 * @note Called through the macro below, which passes sizeof *p to
 *       gw_sweep_params_init_sized. The function itself (the symbol a program
 *       built against v0.2 headers calls) writes only the v0.2 layout (up to
 *       progress_user) and sets struct_size to its size, so an older, smaller
 *       struct is never overrun; the library accepts that layout (drag 0).
 * @return GW_OK; GW_EINVAL (p NULL).
 */
GW_API gw_status gw_sweep_params_init(gw_sweep_params *p);

/**
 * @brief Defaults for a struct of `size` bytes: sizeof(gw_sweep_params), or the
 *        v0.2 layout's size offsetof(gw_sweep_params, quadratic_damping).
 *        Writes exactly the fields of that layout and sets struct_size = size.
 * @return GW_OK; GW_EINVAL (p NULL, size not one of those).
 */
GW_API gw_status gw_sweep_params_init_sized(gw_sweep_params *p, size_t size);
#define gw_sweep_params_init(p) gw_sweep_params_init_sized((p), sizeof *(p))

/**
 * @brief Check a sweep in full (every base set, every axis value, every wave)
 *        and count its points.
 * @param count receives the number of grid points (all shards); may be NULL.
 * @return GW_OK; GW_EINVAL (NULL, wrong struct_size, hull or gyro NULL, no waves, NULL array
 *         with n > 0, negative damping, bad window/duration/shard, more
 *         than 1e15 steps per point (duration / sim.dt > 1e15), invalid
 *         base parameter sets, quadratic_damping < 0); GW_ENONFINITE (also a
 *         non-finite quadratic_damping); GW_ESIZE (the grid overflows
 *         size_t, or a count (n_waves, n_speeds, n_stiffness, n_damping)
 *         beyond the address space: its array is not read). *count
 *         untouched on failure.
 */
GW_API gw_status gw_sweep_check(const gw_sweep_params *p, size_t *count);

/**
 * @brief Compute one grid point on the calling thread (ignores threads and shards).
 * @param index 0 <= index < count.
 * @param out   receives the point (padding zeroed) as far as out->struct_size
 *              (set by the caller) reaches; untouched on failure.
 * @return GW_OK (also when the run itself failed: see out->status);
 *         the statuses of gw_sweep_check; GW_ESIZE (index out of range);
 *         GW_ENOMEM.
 */
GW_API gw_status gw_sweep_point(const gw_sweep_params *p, size_t index, gw_sweep_result *out);

/**
 * @brief Run this shard's points on p->threads threads.
 * @param results array of cap >= count entries whose element size the caller
 *                gives in results[0].struct_size (sizeof(gw_sweep_result), or an
 *                older layout's size): it is the array's stride. Entry i receives
 *                point i (with that struct_size, the fields that fit) for every i
 *                of this shard, the others are untouched.
 * @return GW_OK (per-point failures are in results[i].status); the statuses
 *         of gw_sweep_check; GW_EINVAL (results[0].struct_size < sizeof(size_t)); GW_ENOMEM (cap < count, or no memory for a
 *         simulator: then the affected entries have status GW_ENOMEM).
 * @note Fewer threads are used if some cannot be created; the results do
 *       not depend on it.
 */
GW_API gw_status gw_sweep_run(const gw_sweep_params *p, gw_sweep_result *results, size_t cap);

/**
 * @brief gw_sweep_run with a full PTO law (pto.h): every point runs with
 *        *law (spring, reactive damping, torque and power ratings, limiting
 *        damping), its stiffness and damping replaced by the point's k and c
 *        (the axes and k rule as in gw_sweep_run; an empty axis takes
 *        p->pto's value, not the law's). p->pto's torque_max is superseded
 *        by law->torque_max. With a law equal to gw_pto_law_from_params of
 *        p->pto the results are bit-identical to gw_sweep_run's.
 *        damping_peak_power is c eps'^2 with the point's base c (not the
 *        limiting c(eps)); peak_power is at most law->power_max (the law
 *        holds |T eps'| to it at every instant, and the parabolic refinement
 *        of the sampled peak would overshoot the clipped flat top).
 * @param law  the base law (copied and checked, gw_pto_law_check).
 * @return the statuses of gw_sweep_run; GW_EINVAL / GW_ENONFINITE (law NULL
 *         or invalid: nothing written).
 */
GW_API gw_status gw_sweep_run_law(const gw_sweep_params *p, const gw_pto_law *law,
                                  gw_sweep_result *results, size_t cap);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_SWEEP_H */
