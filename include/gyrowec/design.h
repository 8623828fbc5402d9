/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file design.h
 * @brief Design for a site (host tier): size the flywheel (spin inertia J,
 *        spin speed) and tune the PTO (stiffness k, damping c; one set for all
 *        sea states or a schedule per sea state) for the largest annual mean
 *        net electrical power over a scatter diagram, within the precession,
 *        spin-speed, motor-power and PTO torque/power ratings. Only stable
 *        designs (gw_linear_stability) are returned.
 *
 * Method (docs/design.md): stage 1, a global search (NLopt GN_DIRECT_L,
 * deterministic) and a local polish (LN_BOBYQA without constraints,
 * LN_COBYLA with them) on the linear frequency-domain model integrated over
 * the spectrum of each sea state (the wave components of gw_sea_wave, fixed
 * seed); stage 2 (optional), a local refinement (LN_COBYLA) on the
 * time-domain model chosen by gyro->model through gw_sweep_run_law: in ONE
 * mode one sweep of all sea states per evaluation (on threads), in SCHEDULE
 * mode one COBYLA per sea state at the stage-1 device (the sea states on
 * threads); the PTO law there has the torque rating, optionally the power
 * rating and the limiting damping of a precession limit setting (a decision
 * variable when its range is open). Every step is deterministic:
 * the same inputs give the same optimum bit for bit (NLopt's DIRECT, BOBYQA
 * and COBYLA use no random numbers; the sweep is thread-count independent).
 *
 * Scatter diagrams (gw_design_scatter_load; docs/design.md "Scatter
 * format"): a CSV in long format (rows hs,tp,p or hs,te,hours; header
 * optional) or matrix format (a header row of periods after a label cell,
 * then rows Hs, weights...); comment lines start with '#' or '%'. Weights
 * (probabilities, hours per year, counts) are normalised to probabilities
 * that sum to 1, with a log note when they did not; negative weights, a
 * negative Hs, a non-positive period or an empty diagram are refused.
 *
 * Hull: pitch-only (gw_hull_params, with rao or excitation_flat), or the
 * six-DOF body (body.h: p->body with n_units units on mounts and a per-DOF
 * excitation RAO at one heading): the linear stage then solves the coupled
 * LINEAR body at every wave component (body_analysis.h's model), the
 * stability verdict is gw_body_linear_stability's, the time domain runs
 * gw_body_sim with every unit's law. The describing-function rule is
 * pitch-only (GW_EINVAL with a body).
 *
 * @note Threads: every function is reentrant; gw_design_optimize and
 *       gw_design_evaluate run the time-domain stage on p->threads threads.
 * @note Memory: the scatter is a heap object; the optimiser allocates its
 *       work arrays and frees them before returning.
 * @note Without NLopt (GW_HAVE_NLOPT unset at build time) gw_design_optimize
 *       returns GW_EUNSUP; everything else works.
 */
#ifndef GYROWEC_DESIGN_H
#define GYROWEC_DESIGN_H

#if defined(GW_BUILDING_RUNTIME)
#  error "design.h is host tier: the runtime tier must not include it"
#endif
#if defined(GW_USE_FLOAT) && !defined(GW_BUILDING_LIBRARY)
#  error "design.h is host tier (double): it is not part of the float runtime libgyrowec_f"
#endif

#include "body.h"
#include "common.h"
#include "cummins.h"
#include "gyro.h"
#include "hydro.h"
#include "sea.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- scatter diagram ------------------------------------------------------------ */

/** Which period a scatter diagram gives. */
typedef enum gw_design_period {
    GW_DESIGN_PERIOD_TP = 0,  /**< peak period Tp [s] */
    GW_DESIGN_PERIOD_TE = 1   /**< energy period Te [s] (converted with the spectrum's Te/Tp) */
} gw_design_period;

/** A scatter diagram: sea states (Hs, period) with probabilities summing to 1. */
typedef struct gw_design_scatter gw_design_scatter;

/**
 * @brief Make a scatter diagram from arrays (copied). Bins of weight 0 are
 *        dropped; the weights are normalised to sum 1 (a log note when their
 *        sum differs from 1 by more than 1e-9).
 * @param n      number of bins, >= 1.
 * @param hs     significant wave heights [m], >= 0 (for GW_DESIGN_SEA_REGULAR:
 *               the wave height H, twice the amplitude).
 * @param period Tp or Te [s], > 0.
 * @param weight probability, hours per year or counts, >= 0, not all 0 (any
 *               finite size: scaled by the largest before summing).
 * @param kind   a gw_design_period.
 * @param log, log_user optional log callback.
 * @param out    receives the new scatter; untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL, n = 0 or beyond the address space: not
 *         read, hs < 0, period <= 0, weight < 0, all weights 0, unknown
 *         kind); GW_ENONFINITE; GW_ENOMEM.
 */
GW_API gw_status gw_design_scatter_create(size_t n, const double *hs, const double *period,
                                          const double *weight, int kind, gw_log_fn log,
                                          void *log_user, gw_design_scatter **out);

/**
 * @brief Read a scatter diagram CSV (long or matrix layout, see the file comment).
 * Only a regular file is read (a device such as /dev/zero, a FIFO, a socket
 * or a folder is refused without blocking), at most 64 MiB.
 * @return GW_OK; GW_EIO (cannot open/read, not a regular file, larger than
 *         64 MiB); GW_EPARSE (malformed, a NUL byte: the log names the
 *         line); the statuses of gw_design_scatter_create
 *         (GW_EINVAL for a negative weight or an empty diagram). *out
 *         untouched on failure.
 */
GW_API gw_status gw_design_scatter_load(const char *path, gw_log_fn log, void *log_user,
                                        gw_design_scatter **out);

/** @brief Number of bins (0 for NULL). @note Cannot fail. v0.2 name, kept as the
 *  alias of gw_design_scatter_count (the getter grammar). */
GW_API size_t gw_design_scatter_size(const gw_design_scatter *s);

/**
 * @brief One bin: Hs [m], period [s] as given, probability (sums to 1).
 * @return GW_OK; GW_EINVAL (NULL); GW_ESIZE (i out of range). Outputs
 *         untouched on failure (each output may be NULL).
 */
GW_API gw_status gw_design_scatter_get(const gw_design_scatter *s, size_t i, double *hs,
                                       double *period, double *probability);

/** @brief The period kind (gw_design_period) of s, -1 for NULL. @note Cannot fail.
 *  v0.2 name, kept as the alias of gw_design_scatter_get_period. */
GW_API int gw_design_scatter_period(const gw_design_scatter *s);

/**
 * @name The getter grammar (v0.3, issue 27)
 * gw_design_scatter_size, gw_design_scatter_get and gw_design_scatter_period
 * (v0.2) stay as aliases of these. Outputs are untouched on failure.
 * @{
 */
/** @brief Number of bins. @return GW_OK; GW_EINVAL (NULL). */
GW_API gw_status gw_design_scatter_count(const gw_design_scatter *s, size_t *n);
/** @brief Bin i, as gw_design_scatter_get. @return GW_OK; GW_EINVAL (s NULL); GW_ESIZE (i out of range). */
GW_API gw_status gw_design_scatter_get_bin(const gw_design_scatter *s, size_t i, double *hs, double *period,
                                           double *probability);
/** @brief The period kind (gw_design_period). @return GW_OK; GW_EINVAL (NULL). */
GW_API gw_status gw_design_scatter_get_period(const gw_design_scatter *s, int *kind);
/** @} */

/** @brief Free a scatter; NULL is a no-op. */
GW_API void gw_design_scatter_free(gw_design_scatter *s);

/* ---- design problem ---------------------------------------------------------------- */

/** How each bin is turned into an excitation. */
typedef enum gw_design_sea_kind {
    GW_DESIGN_SEA_SPECTRUM = 0,  /**< irregular sea: spectrum (Hs, Tp), gw_sea_wave components */
    GW_DESIGN_SEA_REGULAR = 1    /**< regular wave of height Hs and period Tp (tests, sanity checks) */
} gw_design_sea_kind;

/** PTO decision variables. */
typedef enum gw_design_pto_mode {
    GW_DESIGN_PTO_ONE = 0,       /**< one (k, c) for every sea state */
    GW_DESIGN_PTO_SCHEDULE = 1   /**< (k, c) per sea state (a controller schedule) */
} gw_design_pto_mode;

/** Which constraints are active (within 1e-3 relative of their limit) at a design. */
#define GW_DESIGN_ACTIVE_PRECESSION 0x01u /**< precession limit */
#define GW_DESIGN_ACTIVE_TORQUE 0x02u     /**< PTO torque rating */
#define GW_DESIGN_ACTIVE_POWER 0x04u      /**< PTO power rating */
#define GW_DESIGN_ACTIVE_MOTOR 0x08u      /**< spin-motor power rating */
#define GW_DESIGN_ACTIVE_SPEED 0x10u      /**< spin speed at its upper bound (max speed or rim speed) */
#define GW_DESIGN_ACTIVE_INERTIA 0x20u    /**< spin inertia at a bound of its range */
#define GW_DESIGN_ACTIVE_GAINS 0x40u      /**< a PTO gain at a bound of its range */
#define GW_DESIGN_ACTIVE_SETTING 0x80u    /**< the precession limit setting at a bound of its range */

/** Progress callback: stage 1 (linear) or 2 (time domain), evaluations done, budget. */
typedef void (*gw_design_progress_fn)(void *user, int stage, size_t done, size_t budget);

/**
 * Combine callback for sharded time-domain stages (MPI or any launcher):
 * `buf` holds `bytes` bytes, zero except for this process's shard; on return
 * it must hold the bitwise OR of every process's buffer (each byte is non-zero
 * in one shard at most), e.g. MPI_Allreduce(MPI_IN_PLACE, buf, bytes,
 * MPI_BYTE, MPI_BOR, comm). Called collectively after every time-domain
 * evaluation; every process then continues with the same numbers, so every
 * process returns the same optimum. Return GW_OK or an error to abort.
 */
typedef gw_status (*gw_design_combine_fn)(void *user, void *buf, size_t bytes);

/**
 * A design problem; fill with gw_design_params_init(), then set the pointers.
 *
 * The fields come in groups (the comment lines below): the site and its
 * seas, the decision variables, the ratings and the stability margin, the
 * optimiser, the time domain and its parallelism, the callbacks, then three
 * groups appended in later releases (the time-domain PTO, the six-DOF hull,
 * drag). The groups are comments, not sub-structs: named sub-structs would
 * rename every field (p->torque_max would become p->ratings.torque_max) and
 * the appended groups cannot move next to their kin without breaking the
 * accepted older layouts (docs/code.md, "gw_design_params").
 */
typedef struct gw_design_params {
    size_t struct_size;            /**< sizeof(gw_design_params), set by init */
    /* -- the hull and the site -- */
    const gw_hull_params *hull;    /**< pitch-only hull (required) */
    const gw_gyro_params *gyro;    /**< base gyro (required): I/J ratio, gimbal inertias, the
                                        time-domain model and spin mode, start J and speed */
    const gw_design_scatter *scatter; /**< the site (required) */
    /* -- the sea states -- */
    int sea_kind;                  /**< gw_design_sea_kind; default SPECTRUM */
    gw_spectrum spectrum;          /**< default GW_SPECTRUM_JONSWAP */
    double gamma;                  /**< JONSWAP gamma; default 3.3 */
    const gw_hydro *rao;           /**< excitation RAO (moment per m of wave amplitude), or NULL */
    double excitation_flat;        /**< flat |X| [N m/m] used when rao is NULL, > 0; default 0 (must set) */
    size_t components;             /**< wave components per sea state, 1..4096; default 64 */
    double band_low, band_high;    /**< band [band_low, band_high] w_p; default 0.5, 3 */
    unsigned long long seed;       /**< wave phases and frequencies; sea state i uses seed + i; default 1 */

    /* -- the decision variables: flywheel and PTO gains -- */
    double inertia_min, inertia_max; /**< J range [kg m^2], 0 < min <= max; default NAN = the base J (fixed) */
    double speed_min, speed_max;   /**< spin speed range [rad/s], 0 < min <= max; default NAN = base (fixed) */
    double rim_radius;             /**< flywheel rim radius [m], >= 0; 0 (default) = no rim-speed limit */
    double rim_speed_max;          /**< allowed rim speed [m/s]: speed <= rim_speed_max / rim_radius */
    double transverse_ratio;       /**< I = ratio * J when J varies; default NAN = base I / base J */
    int pto_mode;                  /**< gw_design_pto_mode; default ONE */
    double stiffness_min, stiffness_max; /**< k range [N m/rad]; default NAN = automatic (docs/design.md) */
    double damping_min, damping_max;     /**< c range [N m s/rad], >= 0; default NAN = automatic */

    /* -- ratings, efficiencies, stability margin -- */
    double precession_limit;       /**< peak |eps| [rad], > 0; default INFINITY */
    double torque_max;             /**< PTO torque rating [N m], > 0; default INFINITY (the time domain
                                        saturates the torque at it) */
    double power_max;              /**< PTO power rating (peak shaft power) [W], > 0; default INFINITY */
    double motor_power_max;        /**< spin-motor electrical power rating (peak) [W], > 0; default INFINITY */
    double generator_efficiency;   /**< (0, 1]; default 1 */
    double motor_efficiency;       /**< (0, 1]; default 1 */
    double peak_factor;            /**< linear stage: peak = factor * RMS in irregular seas; default 3.5 */
    double min_decay_rate;         /**< stability margin the optimiser requires: every eigenvalue of the
                                        coupled linear system has Re <= -min_decay_rate [1/s], >= 0;
                                        default 0.05 (a gimbal that drifts back within ~20 s) */

    /* -- the optimiser (stage 1 linear, stage 2 time domain) -- */
    int describing_function;       /**< 1 = linear stage with the describing-function rule
                                        H_eff = H 2 J1(eps_a)/eps_a (analysis.h), eps_a = the precession
                                        amplitude (regular) or sqrt(2) x RMS (irregular), solved per sea
                                        state (smallest root); 0 = plain linear (default); other values GW_EINVAL */
    unsigned global_evals;         /**< DIRECT budget (0 = skip the global stage); default 600 */
    unsigned local_evals;          /**< linear local polish budget; default 400 */
    double xtol_rel;               /**< relative tolerance on the variables; default 1e-10 */
    int refine;                    /**< 1 = time-domain refinement (stage 2), 0 (default) = none;
                                        other values GW_EINVAL */
    unsigned refine_evals;         /**< stage 2 budget; default 40 */
    /* -- the time-domain runs and their parallelism -- */
    double dt;                     /**< time step [s]; default 0.01 */
    double duration, window;       /**< per run and statistics window [s]; default 200, 150 */
    unsigned threads;              /**< stage 2 threads; 0 = online processors */
    size_t shard_index;            /**< stage 2: this process computes the sea states with
                                        index % shard_count == shard_index; default 0 */
    size_t shard_count;            /**< >= 1; default 1; > 1 needs combine */
    gw_design_combine_fn combine;  /**< required when shard_count > 1 (see the type) */
    void *combine_user;            /**< passed to combine */

    /* -- callbacks -- */
    gw_log_fn log;                 /**< optional notes (normalisation, infeasibility, stages) */
    void *log_user;
    gw_design_progress_fn progress; /**< optional */
    void *progress_user;

    /* the time-domain PTO (fields added after the first v0.2.0 layout, which
       is still accepted: its struct_size gives these their defaults) */
    double setting_min, setting_max; /**< precession limit setting L [rad] of the PTO's limiting
                                        damping (control.h's precession_limit): c(eps) = c (1 +
                                        limit_gain u^3), u = (|eps| - x0)/(L - x0), x0 = limit_onset L.
                                        Default NAN, NAN: no limiting damping. min = max (or one NAN):
                                        a fixed setting; min < max: a decision variable of the
                                        time-domain stage (one per sea state in SCHEDULE mode),
                                        started at precession_limit clamped to the range. The
                                        linear stage does not model it; precession_limit stays the
                                        hard limit on max |eps|. 0 < min <= max, finite. */
    double limit_onset;            /**< x0 / L, in (0, 1); default 0.7 (control.h's default) */
    double limit_gain;             /**< g_L >= 0, finite; default 50 (control.h's default) */
    int power_saturates;           /**< 1 = the time-domain PTO holds its power rating (the law clips
                                        |T eps'| at power_max, as gw_control does) and the power rating
                                        is not a constraint in either stage (the linear stage ignores
                                        it); 0 (default) = the peak shaft power is a constraint */

    /* the six-DOF hull (body.h): when body is set, hull, rao and excitation_flat are not used */
    const gw_body_params *body;    /**< six-DOF hull (gw_body_params_check), or NULL (default): the
                                        pitch-only hull */
    size_t n_units;                /**< units the body carries, 1..GW_MAX_UNITS; each is p->gyro with the
                                        candidate J, I and speed and the same PTO gains; default 1 */
    const gw_real *mounts;         /**< n_units x 9 row-major mounts R_u (gw_unit_params.mount), or NULL
                                        (default): identity */
    size_t rao_n;                  /**< frequencies of the body's excitation RAO, >= 2 */
    const double *rao_omega;       /**< rao_n [rad/s], strictly increasing, > 0 */
    const double *rao_re, *rao_im; /**< rao_n x 6 row-major, per metre of wave amplitude [N/m, N m/m]
                                        (gw_bem_get_excitation at one heading) */

    /* viscous drag (v0.3; fields added after the v0.2 layout, which is still accepted, as
       is the first v0.2.0 layout: their struct_size gives these their defaults) */
    double quadratic_damping;      /**< pitch-only hull: b_q [N m s^2/rad^2] of b_q |delta'| delta',
                                        finite, >= 0; default 0. The linear stage replaces it by the
                                        equivalent linear damping of each sea state (analysis.h:
                                        regular b_v + (8/(3 pi)) b_q omega |X|, irregular b_v +
                                        sqrt(8/pi) b_q sigma_v), solved to its fixed point at every
                                        evaluation, so that the optimum is that of the hull with drag.
                                        The stability verdict uses the hull without it (drag only adds
                                        damping). The time-domain stage (refine = 1,
                                        GW_DESIGN_STAGE_TIME_DOMAIN) runs it as it is: every run's
                                        simulator gets it through gw_sweep_params.quadratic_damping
                                        (gw_sim_set_quadratic_damping); 0 gives the drag-free runs bit
                                        for bit */
    double body_quadratic_damping[6]; /**< six-DOF body: b_q,i per DOF [N s^2/m^2, N m s^2/rad^2], finite,
                                        >= 0 (inactive DOFs ignored); default 0; linearised per DOF as
                                        body_analysis.h's gw_body_linear_response_drag; in the time
                                        domain set with gw_body_sim_set_quadratic_damping (active
                                        DOFs only) */
} gw_design_params;

/** The optimum (output struct: the caller sets struct_size). */
typedef struct gw_design_result {
    size_t struct_size;            /**< set by the caller */
    double spin_inertia;           /**< J [kg m^2] */
    double spin_speed;             /**< [rad/s] */
    double transverse_inertia;     /**< I = ratio J [kg m^2] */
    double stiffness, damping;     /**< ONE mode: the gains; SCHEDULE: probability-weighted means */
    double mean_net_power;         /**< annual mean net electrical power [W] (time domain when refined) */
    double aep_kwh;                /**< energy per year = mean_net_power * 8766 h [kWh] */
    double mean_absorbed_power;    /**< annual mean shaft power [W] */
    double mean_net_power_linear;  /**< the linear model's annual mean net power at this design [W] */
    double linear_optimum_power;   /**< stage 1 optimum objective [W] (before refinement) */
    double capture_width;          /**< mean_absorbed_power / mean wave energy flux [m] */
    double mean_flux;              /**< probability-weighted wave energy flux [W/m] */
    double max_precession;         /**< largest peak |eps| over the sea states [rad] */
    unsigned active;               /**< GW_DESIGN_ACTIVE_* bits */
    int refined;                   /**< 1 when stage 2 ran and its figures are reported */
    double max_real_eig;           /**< largest Re(lambda) over the design's gains [1/s] (< 0) */
    size_t evaluations_linear;     /**< stage 1 objective evaluations */
    size_t evaluations_time;       /**< stage 2 evaluations: ONE mode, sweeps of all sea states; SCHEDULE
                                        mode, single sea-state runs summed over the sea states */
    double setting;                /**< precession limit setting L [rad] (ONE mode; SCHEDULE: the
                                        probability-weighted mean), NAN when there is none */
    double max_energy_residual;    /**< largest energy-balance residual of the time-domain runs
                                        reported (gw_sweep_result.energy_residual; 0 when not
                                        refined): the integration's own accuracy check */
} gw_design_result;

/** One sea state of a design (output struct: each element's struct_size is
 *  set by the caller; the array stride is seas[0].struct_size). */
typedef struct gw_design_sea {
    size_t struct_size;            /**< set by the caller */
    double hs, tp, probability;    /**< the bin ([m], [s] peak period, -) */
    double stiffness, damping;     /**< gains in this sea state */
    double absorbed_power;         /**< mean shaft power [W] (time domain when refined) */
    double net_power;              /**< mean net electrical power [W] */
    double net_power_linear;       /**< the linear model's net power [W] */
    double flux;                   /**< wave energy flux [W/m] */
    double capture_width;          /**< absorbed_power / flux [m] */
    double precession;             /**< peak |eps| [rad] (linear: peak factor x RMS) */
    double peak_torque;            /**< peak PTO torque [N m] (linear estimate) */
    double peak_power;             /**< peak shaft power [W] */
    double motor_peak_power;       /**< peak spin-motor electrical power [W] */
    int status;                    /**< gw_status of the time-domain run (GW_OK when not refined) */
    double setting;                /**< precession limit setting L in this sea state [rad], NAN if none */
    double energy_residual;        /**< energy-balance residual of its time-domain run (0: linear) */
} gw_design_sea;

/**
 * @brief Defaults (see each field); pointers NULL.
 * @note Called through the macro below, which passes sizeof *p to
 *       gw_design_params_init_sized. The function itself (the symbol a
 *       program built against v0.2 headers calls) writes only the v0.2 layout
 *       and sets struct_size to its size, so an older, smaller struct is never
 *       overrun; the library accepts that layout (the v0.3 fields default).
 * @return GW_OK; GW_EINVAL (p NULL).
 */
GW_API gw_status gw_design_params_init(gw_design_params *p);

/**
 * @brief Defaults for a struct of `size` bytes: sizeof(gw_design_params), or
 *        an earlier layout's size (v0.2: offsetof(gw_design_params,
 *        quadratic_damping); the first v0.2.0: offsetof(gw_design_params,
 *        setting_min)). Writes exactly the fields of that layout and sets
 *        struct_size = size.
 * @return GW_OK; GW_EINVAL (p NULL, size not one of those).
 */
GW_API gw_status gw_design_params_init_sized(gw_design_params *p, size_t size);
#define gw_design_params_init(p) gw_design_params_init_sized((p), sizeof *(p))

/** Which model gw_design_evaluate uses. */
typedef enum gw_design_stage {
    GW_DESIGN_STAGE_LINEAR = 1,      /**< frequency domain */
    GW_DESIGN_STAGE_TIME_DOMAIN = 2  /**< gw_sweep_run with gyro->model */
} gw_design_stage;

/**
 * @brief Evaluate one design (no optimisation): powers, constraints, stability.
 * @param p           the problem (bounds are not enforced here).
 * @param spin_inertia J [kg m^2], > 0; spin_speed [rad/s], finite.
 * @param n_gains     1 (one set) or the scatter's size (a schedule).
 * @param stiffness,damping n_gains gains [N m/rad], [N m s/rad] (c >= 0).
 * @param stage       a gw_design_stage; the time domain runs with the precession limit
 *                    setting L = precession_limit clamped to [setting_min, setting_max]
 *                    (set setting_min = setting_max to evaluate a given one).
 * @param out         receives the figures (max_real_eig, active); untouched on failure.
 * @param seas        caller array of cap sea-state records (stride seas[0].struct_size), or NULL.
 * @param cap         entries in seas (>= the scatter size when seas is not NULL).
 * @return GW_OK; GW_EINVAL (NULL, invalid params or values, bad struct_size);
 *         GW_ENONFINITE; GW_ENOMEM; GW_ESIZE (band outside the RAO data; with a
 *         body also n_units outside 1..GW_MAX_UNITS); GW_ESING (with a body: a
 *         singular coupled matrix); GW_EUNSTABLE (the gains are not asymptotically
 *         stable, or the bare body already is not: nothing written); with a body
 *         also the statuses of gw_body_params_check / gw_unit_params_check (mounts);
 *         the status of p->combine (time domain with shard_count > 1: collective);
 * *         GW_ENOCONV (an equivalent-linearisation fixed point not reached).
 */
GW_API gw_status gw_design_evaluate(const gw_design_params *p, double spin_inertia, double spin_speed,
                                    size_t n_gains, const double *stiffness, const double *damping,
                                    int stage, gw_design_result *out, gw_design_sea *seas, size_t cap);

/**
 * @brief Optimise the design (stage 1, then stage 2 when p->refine). In SCHEDULE
 *        mode stage 2 tunes each sea state's (k, c[, L]) at the stage-1 device
 *        (J, speed), starting from the stage-1 schedule, p->refine_evals runs per
 *        sea state; with shard_count > 1 each process tunes its sea states and
 *        combine is called once, at the end.
 * @param out  receives the optimum; untouched on failure.
 * @param seas caller array of cap records (stride seas[0].struct_size) for the
 *             power matrix and the gains per sea state, or NULL.
 * @return GW_OK; the statuses of gw_design_evaluate; GW_ENOFEASIBLE (v0.3;
 *         GW_EINVAL before) with an "infeasible" log message when the search
 *         found no stable design within the bounds that meets the constraints
 *         (linear stage; in the time domain: no evaluated design, or for a
 *         schedule no evaluated gains of some sea state); GW_EINVAL for a bad
 *         argument, an inverted bound or a rim speed that allows no speed in
 *         the speed range; GW_ENOCONV (an NLopt call failed: logged with the
 *         stage and NLopt's result; GW_ENOMEM when NLopt ran out of memory);
 *         GW_EUNSUP (built without NLopt); the status of p->combine. Nothing
 *         is written on failure.
 * @note With shard_count > 1 every process must call it with the same
 *       parameters (except shard_index): the combine callback is collective.
 */
GW_API gw_status gw_design_optimize(const gw_design_params *p, gw_design_result *out,
                                    gw_design_sea *seas, size_t cap);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_DESIGN_H */
