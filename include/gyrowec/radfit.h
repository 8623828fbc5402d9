/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file radfit.h
 * @brief Radiation identification: a stable, passive rational kernel
 *        K(s) = P(s)/Q(s) fitted to A(w), B(w) (host tier).
 *
 * K(jw) = B(w) + jw (A(w) - A_inf). deg Q = n (monic), deg P = n-1,
 * P(0) = 0. Levy then Sanathanan-Koerner iterations, real stacked least
 * squares by QR (LAPACK), stability enforced inside the iteration,
 * passivity checked exactly and repaired. See docs/physics.md section 3
 * and docs/radfit.md (method, references, results on the shared data).
 *
 * Lifecycle: gw_radfit_identify() or gw_radfit_from_tf() -> accessors ->
 * gw_radfit_state_space() for the runtime tier -> gw_radfit_free().
 *
 * @note Threads: no global state; every function is reentrant. A gw_radfit
 *       is immutable after creation and may be shared read-only between
 *       threads. Host tier: allocates only in identify/from_tf (and the
 *       Ogilvie helper); never prints (progress goes to the log callback).
 */
#ifndef GYROWEC_RADFIT_H
#define GYROWEC_RADFIT_H

#if defined(GW_BUILDING_RUNTIME)
#  error "radfit.h is host tier: the runtime tier must not include it"
#endif
#if defined(GW_USE_FLOAT) && !defined(GW_BUILDING_LIBRARY)
#  error "radfit.h is host tier (double): it is not part of the float runtime libgyrowec_f"
#endif

#include "common.h"
#include "hydro.h"
#include "cummins.h"
#include "bem.h"
#include "body.h"

#ifdef __cplusplus
extern "C" {
#endif

/** How A_inf is obtained. */
typedef enum gw_ainf_mode {
    GW_AINF_AUTO,      /**< KNOWN if the data has A_inf, else ESTIMATE */
    GW_AINF_KNOWN,     /**< use the data's A_inf (GW_ESTATE if it has none) */
    GW_AINF_ESTIMATE   /**< estimate A_inf jointly with K(s) */
} gw_ainf_mode;

/** Identification options; fill with gw_radfit_params_init(). */
typedef struct gw_radfit_params {
    size_t struct_size;        /**< sizeof(gw_radfit_params), set by init */
    int order_min, order_max;  /**< 1 <= min <= max <= GW_MAX_RAD_ORDER; default 2, 12.
                                    Order 1 cannot have both K(0) = 0 and relative
                                    degree 1, so the search starts at max(2, order_min)
                                    and order_max must be >= 2. */
    double r2_min;             /**< R^2 of BOTH A and B must reach it; (0, 1]; default 0.99 */
    int iterations;            /**< Sanathanan-Koerner iterations after the Levy step,
                                    1..10000; default 20 (stops earlier when converged) */
    double omega_min, omega_max; /**< fitting band [rad/s], >= 0; 0 = no lower / upper
                                      bound (whole data range); max > min when both set */
    gw_ainf_mode ainf_mode;    /**< default GW_AINF_AUTO */
    int enforce_stability;     /**< 0 or 1 (else GW_EINVAL); default 1 */
    int enforce_passivity;     /**< 0 or 1 (else GW_EINVAL); default 1 */
    gw_log_fn log;             /**< optional progress and bad-point reports */
    void *log_user;
} gw_radfit_params;

/**
 * @brief Fill p with the defaults documented on each field.
 * @return GW_OK; GW_EINVAL (p NULL).
 */
GW_API gw_status gw_radfit_params_init(gw_radfit_params *p);

/** Opaque fitted (or given) radiation model. */
typedef struct gw_radfit gw_radfit;

/**
 * @brief Identify K(s) from data.
 *
 * Points of the band [omega_min, omega_max] with negative damping (B < 0 on
 * the diagonal is unphysical) and isolated spikes (irregular frequencies:
 * a point further than 5 % of the range, and 50x the median, from the cubic
 * through its two neighbours on each side) are dropped, each reported
 * through the log. Orders order_min..order_max are fitted in turn until R^2
 * of A and of B both reach r2_min with a stable (if enforce_stability) and
 * passive (if enforce_passivity) model; each order's result is logged.
 * @param data   frequency-domain data (A, B; A_inf when known).
 * @param p      options (see gw_radfit_params).
 * @param out    out: the model (free with gw_radfit_free); untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL, bad params); GW_ENONFINITE (NaN/Inf in
 *         params or data); GW_ESIZE (empty band, or too few points in the
 *         band for order_min: need 2 n (known A_inf) or 2 n + 1 points);
 *         GW_ESTATE (KNOWN without A_inf); GW_ESING (A or B constant on the
 *         band, LAPACK failure); GW_ENOCONV (no order reaches r2_min: *out
 *         is untouched; the log names the best order); GW_ENOMEM.
 */
GW_API gw_status gw_radfit_identify(const gw_hydro *data, const gw_radfit_params *p, gw_radfit **out);

/**
 * @brief Build a model from a transfer function.
 * @param order n, 1..GW_MAX_RAD_ORDER.
 * @param num   n coefficients of P, descending powers (degree n-1).
 * @param den   n+1 coefficients of Q, descending powers; normalised to monic.
 * @param a_inf infinite-frequency added mass [kg m^2], finite.
 * @param out   out: the model (poles and realisation computed here); untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL, order out of range, den[0] == 0);
 *         GW_ENONFINITE; GW_ENOMEM.
 * @note The structural properties (P(0) = 0, stability, passivity) are not
 *       required here; gw_radfit_get_quality reports stability and the margin.
 */
GW_API gw_status gw_radfit_from_tf(size_t order, const double *num, const double *den, double a_inf,
                                   gw_radfit **out);

/** @brief Order n of the model (1..GW_MAX_RAD_ORDER); 0 when f is NULL.
 *  @note API.md name, kept; gw_radfit_get_order in the getter grammar. */
GW_API size_t gw_radfit_order(const gw_radfit *f);

/**
 * @brief Transfer function in descending powers of s.
 * @param num out: n values [N m s/rad * (rad/s)^k], degree n-1 first.
 * @param den out: n + 1 values, den[0] = 1 (monic).
 * @return GW_OK; GW_EINVAL (NULL).
 */
GW_API gw_status gw_radfit_tf(const gw_radfit *f, double *num, double *den);

/** @brief A_inf, known or estimated [kg m^2]; NAN when f is NULL.
 *  @note API.md name, kept; gw_radfit_get_ainf in the getter grammar. */
GW_API double gw_radfit_ainf(const gw_radfit *f);

/**
 * @brief The getter grammar (v0.3, issue 27): the order n (1..GW_MAX_RAD_ORDER)
 *        and A_inf [kg m^2] (known or estimated) of the model.
 * @return GW_OK; GW_EINVAL (NULL). The output is untouched on failure.
 */
GW_API gw_status gw_radfit_get_order(const gw_radfit *f, size_t *order);
GW_API gw_status gw_radfit_get_ainf(const gw_radfit *f, double *a_inf); /**< @copydoc gw_radfit_get_order */

/**
 * @brief Poles of K(s) [rad/s]: eigenvalues (LAPACK dhseqr) of the
 *        companion matrix balanced by dgebal, Newton-polished.
 * @param re, im out: n entries each; a complex pair is stored as two
 *        consecutive entries, +imag first, exact conjugates; real poles have
 *        im = 0 exactly.
 * @return GW_OK; GW_EINVAL (NULL); GW_ESING (eigenvalue failure).
 */
GW_API gw_status gw_radfit_poles(const gw_radfit *f, double *re, double *im);

/**
 * @brief K(jw) [N m s/rad] = B(w) + jw (A(w) - A_inf).
 * @param omega [rad/s], finite (any sign; K(-jw) = conj K(jw)).
 * @return GW_OK; GW_EINVAL (NULL); GW_ENONFINITE (omega not finite, or on a pole).
 */
GW_API gw_status gw_radfit_kernel(const gw_radfit *f, double omega, double *re, double *im);

/**
 * @brief Model added mass A(w) = A_inf + Im K(jw) / w [kg m^2] and damping
 *        B(w) = Re K(jw) [N m s] at one frequency.
 * @param omega [rad/s], finite, > 0.
 * @return GW_OK; GW_EINVAL (NULL, omega <= 0); GW_ENONFINITE. Outputs untouched on failure.
 */
GW_API gw_status gw_radfit_eval(const gw_radfit *f, double omega, double *added_mass, double *damping);

/**
 * @brief Impulse response (retardation function) k(t) [N m/rad], analytic
 *        from the modal realisation: sum of c b e^{pt} (real poles) and
 *        e^{st} C [cos wt, sin wt; -sin wt, cos wt] B (pairs); k(0) = num[0].
 *        For (nearly) repeated poles the balanced realisation is used with a
 *        scaling-and-squaring matrix exponential.
 * @param t [s], finite, >= 0.
 * @return GW_OK; GW_EINVAL (NULL, t < 0); GW_ENONFINITE; GW_ESING (no realisation).
 */
GW_API gw_status gw_radfit_impulse(const gw_radfit *f, double t, double *k);

/** Fit quality (output: set struct_size before the call). */
typedef struct gw_radfit_quality {
    size_t struct_size;          /**< set by the caller (sizeof, or an older layout's size): the library writes only the fields that fit */
    double r2_added_mass, r2_damping;  /**< 1 - SSE/SST of A and of B on the points used */
    double max_pole_real;              /**< < 0 when stable [rad/s] */
    double passivity_margin;           /**< min Re K(jw) / max |K(jw)| on a dense log grid
                                            (60 points/decade) spanning 0.01x..100x the
                                            band, and at the minima located by the exact
                                            check; >= 0 passive */
    int iterations;                    /**< SK iterations performed at the chosen order */
    size_t points_used;                /**< data points in the band after bad-point removal */
    double omega_min, omega_max;       /**< band actually fitted [rad/s] */
} gw_radfit_quality;

/**
 * @brief Quality of the model. For a model from gw_radfit_from_tf (no data)
 *        r2_*, omega_* are NaN, points_used and iterations 0, and the margin
 *        grid spans 0.01 min|p| .. 100 max|p| of the poles.
 * @return GW_OK; GW_EINVAL (NULL, q->struct_size < sizeof(size_t)).
 */
GW_API gw_status gw_radfit_get_quality(const gw_radfit *f, gw_radfit_quality *q);

/**
 * @brief Real state-space realisation into a gw_radiation for the runtime tier:
 *        x' = A x + B v, mu = C x, D = 0, with C (sI - A)^{-1} B = K(s).
 *
 * Block-diagonal modal form: 1x1 blocks [p] for real poles, 2x2 blocks
 * [s w; -w s] for pairs s +- jw, with B and C of equal norm in each block
 * (B = [g, 0], g = sqrt(2 |residue|)). When poles are repeated to within
 * 1e-7 relative (modal residues ill-conditioned) the observer canonical form
 * balanced by a diagonal similarity (dgebal) is returned instead.
 * @param out out: the realisation (order n); untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL); GW_ESIZE (order > GW_MAX_RAD_ORDER);
 *         GW_ESING (no realisation could be computed).
 */
GW_API gw_status gw_radfit_state_space(const gw_radfit *f, gw_radiation *out);

/** @brief Release f; NULL is a no-op. */
GW_API void gw_radfit_free(gw_radfit *f);

/* ---- non-parametric cross-checks (no fitted model involved) ---------- */

/**
 * @brief Retardation function from the damping data alone,
 *        k(t) = (2/pi) int_0^inf B(w) cos(w t) dw [N m/rad].
 *
 * B is interpolated linearly between the data points, linearly from B(0) = 0
 * to the first point, and taken as zero above the last one (truncation: the
 * data should extend to where B has decayed). Each segment is integrated in
 * closed form, so large t is as accurate as small t.
 * @param data damping data (added mass is not used).
 * @param nt   number of times (0 allowed).
 * @param t    nt times [s], finite, >= 0.
 * @param k    out: nt values [N m/rad]; untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL, t < 0); GW_ENONFINITE (t not finite).
 * @note Reentrant, no allocation.
 */
GW_API gw_status gw_radfit_impulse_from_data(const gw_hydro *data, size_t nt, const double *t,
                                             double *k);

/**
 * @brief Ogilvie's (1964) infinite-frequency added mass from the data alone,
 *        A_inf = A(w) + (1/w) int_0^inf k(t) sin(w t) dt, at each data
 *        frequency in [omega_min, omega_max].
 *
 * With k(t) from gw_radfit_impulse_from_data the time integral (taken to
 * t = infinity) equals the Kramers-Kronig principal value
 * (2/pi) PV int_0^inf B(v) / (w^2 - v^2) dv, which is evaluated in closed form
 * for the piecewise-linear B. Estimates are NaN outside the band and at the
 * last data point (the truncation edge). Truncating B biases the estimate most
 * near the top of the data; the median over the band is a robust summary.
 * @param omega_min, omega_max band [rad/s]; 0 = no bound (omega_max 0 = all).
 * @param ainf   out (optional): gw_hydro_size(data) values [kg m^2], NaN where not estimated.
 * @param median out (optional): median of the finite estimates [kg m^2].
 * @return GW_OK; GW_EINVAL (NULL data, both outputs NULL, bad band);
 *         GW_ENONFINITE; GW_ESIZE (no frequency in the band); GW_ENOMEM.
 *         Outputs untouched on failure.
 */
GW_API gw_status gw_radfit_ogilvie_ainf(const gw_hydro *data, double omega_min, double omega_max,
                                        double *ainf, double *median);

/** Causality of the data (v0.3, issue 24; output: set struct_size before the
 *  call). Residual e(w) = w (A(w) - A_KK(w)); scale = max over the band of
 *  |B + jw (A - a_inf)|; see gw_radfit_causality. */
typedef struct gw_radfit_causality_report {
    size_t struct_size;   /**< set by the caller; the library writes only the fields that fit */
    double residual_max;  /**< max over the band of |e(w)| / scale (a fraction: 0.05 = 5 %) */
    double omega_at_max;  /**< frequency of that maximum [rad/s] */
    double residual_rms;  /**< sqrt(mean over the band's points of e^2) / scale */
    double scale;         /**< max |K| on the band [N s/m, N s or N m s/rad] */
    double a_inf;         /**< fitted A_inf: the constant c0 of the tail fit [kg, kg m, kg m^2] */
    double tail_c1;       /**< fitted w^2 coefficient c1 of the tail [A's unit x s^2/rad^2] */
    double tail_b;        /**< B at the last data point, the amplitude of the B tail
                               B(v) = tail_b (Omega/v)^2 beyond it [B's unit] */
    double omega_min, omega_max; /**< band actually used [rad/s] (data points in it) */
    size_t points;        /**< data points in the band */
} gw_radfit_causality_report;

/**
 * @brief Kramers-Kronig check of the data: are A(w) and B(w) a causal pair?
 *
 * For a causal kernel k(t) (every stable rational fit, and the true
 * radiation), A(w) - A_inf = (2/pi) PV int_0^inf B(v) / (v^2 - w^2) dv. The
 * integral is evaluated in closed form (the internals of
 * gw_radfit_ogilvie_ainf) on B taken piecewise linear between the file's
 * points, linear from B(0) = 0 to the first point, and beyond the last
 * point Omega continued by the tail B(v) = B(Omega) (Omega / v)^2 (the
 * high-frequency asymptote of a rational kernel of relative degree one;
 * B stays continuous, so the result has no log singularity at the top and
 * the whole band is used). That tail is not the truth: the difference of
 * the true tail is smooth below Omega, c0' + c1 w^2 + O(w^4) (its expansion
 * in w^2 / v^2), so c0 + c1 w^2 is fitted by least squares (unweighted, on
 * the band's points) to A - A_KK and removed; c0 is the fitted A_inf. The
 * residual e(w) = w (A - A_KK - c0 - c1 w^2), in K's units, is what no
 * causal model can follow: a causal fit's worst error on the band is
 * (heuristically, not a theorem in the max norm) at least about half of
 * residual_max. docs/radfit.md, "Causality of the data".
 * @param data   one DOF pair (gw_hydro_load, gw_bem_pair); the whole file
 *               enters the integral; any pair (a coupling's B may be negative).
 * @param omega_min, omega_max band of the residual and of the tail fit
 *               [rad/s]; 0 = no bound (omega_max 0 = all); >= 0, max > min when
 *               both set.
 * @param r      out: the report.
 * @param n      entries of residual: gw_hydro_size(data) when residual is
 *               not NULL; ignored when it is NULL.
 * @param residual out (optional): e(w_i) at each data point [K's unit],
 *               signed; NaN outside the band.
 * @return GW_OK; GW_EINVAL (NULL data or r, r->struct_size < sizeof(size_t),
 *         negative band, max <= min); GW_ENONFINITE (band NaN/Inf);
 *         GW_ESIZE (residual given and n != gw_hydro_size(data); fewer than
 *         GW_HYDRO_MIN_POINTS points in the band); GW_ESING (K = 0 on the
 *         band to rounding: max|K| <= 1e-12 max|B + jw A|; or the
 *         least-squares solve fails); GW_ENOMEM. Outputs
 *         untouched on failure.
 * @note Host tier; allocates (O(n) doubles); O(n^2) time; reentrant.
 */
GW_API gw_status gw_radfit_causality(const gw_hydro *data, double omega_min, double omega_max,
                                     gw_radfit_causality_report *r, size_t n, double *residual);


/* ---- MIMO radiation of one body (added in v0.2, docs/api-changes.md) ---- */

/**
 * MIMO radiation model of one body: K_ij(s) for every significant DOF pair
 * i <= j (K_ji = K_ij), a real state space for the six-DOF runtime, the
 * quality of each pair and the MIMO passivity margin. Immutable after
 * creation; may be shared read-only between threads. docs/radfit.md
 * ("MIMO radiation of one body") describes the method.
 */
typedef struct gw_radfit_mimo gw_radfit_mimo;

/** Method of the whole-body (MIMO) radiation fit (v0.3). */
typedef enum gw_radfit_method {
    GW_RADFIT_PER_PAIR = 1, /**< every pair its own SISO fit (gw_radfit_identify), v0.2; default */
    GW_RADFIT_VECFIT = 2    /**< shared poles per coupled DOF group, vector fitting with
                                 relaxation, symmetric residues (docs/radfit.md) */
} gw_radfit_method;

/** Whole-body fit options beyond gw_radfit_params (v0.3); fill with
 *  gw_radfit_body_params_init(). A separate struct because gw_radfit_params
 *  cannot grow (its _init would write past a v0.2 caller's struct). */
typedef struct gw_radfit_body_params {
    size_t struct_size;        /**< sizeof(gw_radfit_body_params), set by init */
    gw_radfit_method method;   /**< default GW_RADFIT_PER_PAIR (v0.3: the shared-pole fit,
                                    with its minimal realisation, has fewer states and a
                                    smaller error on the shared ellipsoid and FPSO but not
                                    on the cylinder; see docs/radfit.md) */
} gw_radfit_body_params;

/**
 * @brief Fill bp with the defaults documented on each field.
 * @return GW_OK; GW_EINVAL (bp NULL).
 */
GW_API gw_status gw_radfit_body_params_init(gw_radfit_body_params *bp);

/**
 * @brief Fit the radiation of one body: every significant pair i <= j of
 *        the active DOFs (reciprocity K_ij = K_ji, the two triangles of the
 *        data averaged), with a passive MIMO result.
 *
 * Since v0.3 this is gw_radfit_body_identify with the default method,
 * GW_RADFIT_PER_PAIR (the v0.2 behaviour, described here; the shared-pole
 * GW_RADFIT_VECFIT is described there): each pair is
 * fitted by the SISO identification of gw_radfit_identify
 * (band, bad points, Levy + SK, stability, order search; SISO passivity only
 * for the diagonal pairs). Negligible pairs are dropped and reported (log,
 * and GW_ESTATE from gw_radfit_mimo_pair_quality): a diagonal pair when
 * max|K_ii| < 1e-3 x the largest diagonal of the same kind (translation or
 * rotation), a coupling when max|K_ij| < 1e-3 x sqrt(max|K_ii| max|K_jj|) or
 * when one of its diagonals is dropped. The pair fits aim at
 * 1 - (1 - r2_min)/10 so that the passivity repair has room; a pair that
 * does not reach r2_min keeps its best stable (passive, when diagonal) order,
 * with a logged warning, without failing the fit. MIMO passivity (the
 * Hermitian part of K(jw) positive semidefinite at every w, including the
 * limits w -> 0 and w -> infinity) is checked and, if p->enforce_passivity,
 * repaired by the smallest R^2-weighted change of the residues of all pairs
 * (poles unchanged, K(0) = 0 kept).
 * @param b        BEM data (all frequencies of the file are used, limited to
 *                 p's band); A_inf from the file when it has one.
 * @param body     0-based body index, < gw_bem_bodies(b).
 * @param dof_mask active DOFs (GW_DOF_*), nonzero, within GW_DOF_ALL; only
 *                 their entries are read.
 * @param p        options as for gw_radfit_identify (order range per pair,
 *                 r2_min, band, A_inf mode, stability and passivity, log).
 * @param out      out: the model (free with gw_radfit_mimo_free); untouched on failure.
 * @return GW_OK; GW_EINVAL (NULL, bad mask or params, omega
 *         not increasing); GW_ESIZE (body out of range; v0.3, was GW_EINVAL); GW_ENONFINITE (NaN/Inf in an active entry);
 *         GW_ESIZE (fewer than GW_HYDRO_MIN_POINTS frequencies in the band);
 *         GW_ESTATE (GW_AINF_KNOWN and the file has no A_inf); GW_ESING (no
 *         diagonal pair has radiation, LAPACK failure); GW_ESING, GW_ESIZE or
 *         GW_ENOCONV of gw_radfit_identify when a non-negligible diagonal pair
 *         cannot be fitted at all (a coupling pair that cannot is dropped with
 *         a warning); GW_ENOCONV (the passivity repair failed); GW_ENOMEM;
 *         the statuses of the gw_bem getters.
 * @note Host tier; allocates; reentrant.
 */
GW_API gw_status gw_radfit_identify_body(const gw_bem *b, size_t body, unsigned dof_mask,
                                         const gw_radfit_params *p, gw_radfit_mimo **out);

/**
 * @brief gw_radfit_identify_body with a choice of method (v0.3).
 *
 * GW_RADFIT_PER_PAIR is the v0.2 fit described above and the default (of
 * gw_radfit_body_params_init and gw_radfit_identify_body). GW_RADFIT_VECFIT groups the active DOFs by
 * their kept couplings (connected components; the negligible-pair rules
 * and band are those above) and fits each group with ONE set of poles:
 * vector fitting with relaxation of every pair i <= j of the group at once
 * (one residue vector per upper-triangle pair: K_ij = K_ji by construction),
 * rows weighted so that the misfit is (1 - R^2_A) + (1 - R^2_B) per pair,
 * and again with rows weighted uniformly in K / max|K| per pair (the
 * error measure of gw_radfit_mimo_pair_report), keeping per group the
 * fit with the smaller error after its own passivity repair,
 * aiming at R^2 >= 1 - 0.3 (1 - r2_min) so that the repair has room,
 * unstable poles reflected, residues refitted for fixed poles by
 * equality-constrained least squares with K_ij(0) = 0, A_inf known or
 * estimated per pair (p->ainf_mode); where the data's tail matrices are
 * positive definite a second fit also matches the asymptotes of Re K
 * (B w^2 at the top of the band, B / w^2 at the bottom), and of the two the
 * one with the smaller error after its own passivity repair is kept.
 * Orders max(2, order_min)..order_max
 * are tried per group until every pair of the group reaches that aim; else
 * the best order is kept with a warning. Bad points are removed per pair as
 * in gw_radfit_identify (negative damping on diagonals, spikes). The MIMO
 * passivity check and the smallest R^2-weighted residue repair are those
 * described above. The realisation (gw_radfit_mimo_radiation) is the
 * minimal one (Gilbert): per pole one state (real pole) or one 2x2 block
 * per rank of its residue matrix over the group, A block diagonal, a
 * state's B row dense over its group's DOFs; each group's residues are
 * rank-reduced (small Takagi terms dropped, the rest refitted and
 * repaired) where that leaves the body's largest diagonal and coupling
 * errors and the repair change no larger, so at most sum over groups of
 * (DOFs x order) states. Of p, VECFIT uses order_min,
 * order_max, r2_min, the band, ainf_mode, enforce_passivity and the log; it
 * ignores iterations (at most 12 pole relocations per order) and
 * enforce_stability (its poles are always stable).
 * @param bp options (NULL: defaults); struct_size rules of input structs.
 * @return as gw_radfit_identify_body; GW_EINVAL also for a bad bp.
 */
GW_API gw_status gw_radfit_body_identify(const gw_bem *b, size_t body, unsigned dof_mask,
                                         const gw_radfit_params *p,
                                         const gw_radfit_body_params *bp, gw_radfit_mimo **out);

/**
 * @brief State-space view z' = A z + B v, mu = C z (D = 0) with
 *        C (sI - A)^{-1} B = K(s), for gw_body_params.radiation.
 *
 * A is block diagonal with 1x1 blocks [p] (real poles) and 2x2 blocks
 * [s w; -w s] (pairs s +- jw); every state is driven by one DOF velocity.
 * GW_RADFIT_VECFIT: per coupled group of DOFs with n shared poles and per
 * DOF j of the group, n states driven by v_j feeding every DOF i of the
 * group (C holds the residues of K_ij); total order = sum over groups of
 * (DOFs x n). GW_RADFIT_PER_PAIR: each diagonal pair contributes its
 * order n_ii of states; each coupling pair i != j two copies of its modal
 * realisation (2 n_ij states): one driven by v_j feeding mu_i, one driven by
 * v_i feeding mu_j; total order = sum n_ii + 2 sum n_ij.
 * @param view out: caller sets view->struct_size = sizeof(gw_radiation_mimo);
 *             order, a (order x order), b (order x 6), c (6 x order), all
 *             row-major, point into f and are valid until gw_radfit_mimo_free.
 * @return GW_OK; GW_EINVAL (NULL, struct_size smaller than the v0.2 layout).
 */
GW_API gw_status gw_radfit_mimo_radiation(const gw_radfit_mimo *f, gw_radiation_mimo *view);

/**
 * @brief K(jw) = B(w) + jw (A(w) - A_inf) of the model, 6x6 row-major, SI
 *        (zero rows and columns for inactive DOFs and dropped pairs);
 *        equal to C (jwI - A)^{-1} B of gw_radfit_mimo_radiation.
 * @param omega [rad/s], finite (any sign).
 * @return GW_OK; GW_EINVAL (NULL); GW_ENONFINITE (omega not finite, or on a
 *         pole). Outputs untouched on failure.
 */
GW_API gw_status gw_radfit_mimo_eval(const gw_radfit_mimo *f, double omega, double re[36], double im[36]);

/**
 * @brief Quality of one pair (either order of dof_i, dof_j).
 *
 * r2_*: on the points the pair's fit used (band, bad points removed),
 * recomputed after a passivity repair; max_pole_real of the pair's poles;
 * passivity_margin: the SISO margin min Re K_ii / max |K_ii| for a diagonal
 * pair, NaN for a coupling (Re K_ij < 0 is physical; see gw_radfit_mimo_margin).
 * @param dof_i, dof_j 1..6 (surge..yaw).
 * @return GW_OK; GW_EINVAL (NULL); GW_ESIZE (dof out of range; v0.3, was
 *         GW_EINVAL); GW_ESTATE (the pair is
 *         inactive or was dropped). *q untouched on failure.
 */
GW_API gw_status gw_radfit_mimo_pair_quality(const gw_radfit_mimo *f, int dof_i, int dof_j,
                                             gw_radfit_quality *q);

/**
 * @brief MIMO passivity margin: min over w of lambda_min(1/2 (K + K^H)) /
 *        max over w of ||K||_2, on a log grid over 0.01x..100x the band
 *        (400 points/decade on the band, 60 outside) refined at every local
 *        minimum and at each lightly damped pole; >= 0 when passive.
 * @return GW_OK; GW_EINVAL (NULL).
 */
GW_API gw_status gw_radfit_mimo_margin(const gw_radfit_mimo *f, double *margin);

/**
 * @brief A_inf used, 6x6 row-major, symmetric [kg, kg m, kg m^2]: given (from
 *        the data) or estimated per pair; for a dropped pair the given value,
 *        else A at the highest frequency of the band; 0 for inactive DOFs.
 * @return GW_OK; GW_EINVAL (NULL).
 */
GW_API gw_status gw_radfit_mimo_ainf(const gw_radfit_mimo *f, double a_inf[36]);

/** Whole-model quality of a MIMO fit (v0.3; output: set struct_size before the call). */
typedef struct gw_radfit_mimo_quality {
    size_t struct_size;          /**< set by the caller; the library writes only the fields that fit */
    gw_radfit_method method;     /**< method used */
    size_t states;               /**< total states of gw_radfit_mimo_radiation */
    size_t pole_sets;            /**< VECFIT: coupled DOF groups; PER_PAIR: fitted pairs */
    int ainf_estimated;          /**< 1: A_inf estimated with the fit (no A_inf in the data,
                                      or GW_AINF_ESTIMATE); 0: the data's */
    int repaired;                /**< 1: the passivity repair changed residues */
    double margin_before;        /**< MIMO passivity margin (gw_radfit_mimo_margin's
                                      definition) of the fit before the repair */
    double margin;               /**< the same after the repair (= gw_radfit_mimo_margin) */
    double repair_change_max;    /**< max over pairs of the pair's repair_change */
    double error_max_diagonal;   /**< max over fitted diagonal pairs of the pair's error */
} gw_radfit_mimo_quality;

/**
 * @brief Quality of the whole MIMO model.
 * @return GW_OK; GW_EINVAL (NULL, q->struct_size < sizeof(size_t)). *q untouched on failure.
 */
GW_API gw_status gw_radfit_mimo_get_quality(const gw_radfit_mimo *f, gw_radfit_mimo_quality *q);

/** One pair of a MIMO fit (v0.3; output: set struct_size before the call). All
 *  values on the points the pair's fit used (band, bad points removed). */
typedef struct gw_radfit_mimo_pair_report {
    size_t struct_size;          /**< set by the caller; the library writes only the fields that fit */
    size_t order;                /**< poles of K_ij */
    size_t pole_set;             /**< index of its pole set (0-based; pairs of one VECFIT
                                      group share it) */
    double r2_added_mass_fit, r2_damping_fit; /**< R^2 of A and B before the repair */
    double r2_added_mass, r2_damping;         /**< after the repair (as gw_radfit_mimo_pair_quality) */
    double repair_change;        /**< max |K_ij after - K_ij before the repair| / scale */
    double error;                /**< max |K_ij model - K_ij data| / scale, after the repair,
                                      K_data = B + jw (A - A_inf used) */
    double scale;                /**< max |K_ij data| on the band [SI: N s/m, N s, N m s/rad] */
    int ainf_estimated;          /**< 1: this pair's A_inf was estimated */
} gw_radfit_mimo_pair_report;

/**
 * @brief Report of one pair (either order of dof_i, dof_j).
 * @param dof_i, dof_j 1..6 (surge..yaw).
 * @return GW_OK; GW_EINVAL (NULL, r->struct_size < sizeof(size_t)); GW_ESIZE (dof out
 *         of range; v0.3, was GW_EINVAL);
 *         GW_ESTATE (the pair is inactive or was dropped). *r untouched on failure.
 */
GW_API gw_status gw_radfit_mimo_get_pair_report(const gw_radfit_mimo *f, int dof_i, int dof_j,
                                                gw_radfit_mimo_pair_report *r);

/** @brief Release f; NULL is a no-op. */
GW_API void gw_radfit_mimo_free(gw_radfit_mimo *f);

#ifdef __cplusplus
}
#endif
#endif /* GYROWEC_RADFIT_H */
