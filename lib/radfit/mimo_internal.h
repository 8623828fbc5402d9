/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Private interface of the MIMO radiation fit (mimo.c): the layout of a
 * gw_radfit_mimo, the array-based fitting core that gw_radfit_identify_body
 * (mimo_bem.c) feeds from a gw_bem, and its thresholds. Tests include this
 * header to drive the core with synthetic and per-pair loaded data.
 */
#ifndef GW_RADFIT_MIMO_INTERNAL_H
#define GW_RADFIT_MIMO_INTERNAL_H

#include <complex.h>
#include "radfit/radfit_internal.h"

/* Relative thresholds for dropping negligible pairs (docs/radfit.md). */
#define GWI_MIMO_DIAG_REL 1e-3 /* max|K_ii| < this x largest diagonal of the same kind */
#define GWI_MIMO_OFF_REL  1e-3 /* max|K_ij| < this x sqrt(max|K_ii| max|K_jj|) */

/* Pair states (i <= j, 0-based DOFs). */
enum { GWI_PAIR_INACTIVE = 0, GWI_PAIR_DROPPED = 1, GWI_PAIR_FITTED = 2 };

typedef struct gwi_mimo_opts {
    double diag_rel, off_rel; /* thresholds above; >= 0 */
    gw_radfit_method method;  /* default GW_RADFIT_PER_PAIR */
    double vf_kappa;          /* VECFIT: weight of the uniform-K misfit added to the R^2
                                 misfit (gwi_vf_in.kappa); default VF_KAPPA */
    unsigned vf_tail;         /* VECFIT: gwi_vf_in.tail; default VF_TAIL */
    double vf_room;           /* VECFIT groups aim R^2 >= 1 - vf_room (1 - r2_min); default 0.3 */
    int vf_kmode;             /* VECFIT: gwi_vf_in.kmode; 2 (default): both, per group the
                                 one with the smaller error after its repair */
    int vf_start_lin;         /* VECFIT: gwi_vf_in.start_lin */
    int vf_iter_max;          /* VECFIT: gwi_vf_in.iter_max */
    int vf_best_iter;         /* VECFIT: gwi_vf_in.best_iter; default 0 */
    int vf_lawson;            /* VECFIT: gwi_vf_in.lawson: each variant also with Lawson
                                 residues, a candidate when every pair keeps R^2 >= r2_min;
                                 default VF_LAWSON (20); 0: none */
    int vf_lawson_order;      /* VECFIT: gwi_vf_in.lawson_order; default 0 */
    int vf_choice;            /* VECFIT: the measure that chooses between a group's variants
                                 after their own repair: 0 the largest of its pairs' errors,
                                 1 (default VF_CHOICE) their mean; each coupling's error times
                                 its weak-coupling weight (vf_weak_rel) */
    double vf_weak_rel;       /* VECFIT: a coupling with max|K_ij| below this x
                                 sqrt(max|K_ii| max|K_jj|) is weak: its error counts in the
                                 choice times max|K_ij| / (this x sqrt(max|K_ii| max|K_jj|));
                                 default VF_WEAK_REL (0.1); 0: every pair counts alike */
    int vf_weak_fit;          /* VECFIT: 1: the same weight also in the fit (gwi_vf_in.wt:
                                 relocation rows, order rule, Lawson candidates' R^2 bar);
                                 default 0 (measured: 8 states more on the FPSO, no pair better) */
    int vf_escalate;          /* VECFIT: refits from higher orders (at most this many) while
                                 every variant's repair moves a pair by more than 1 % of its
                                 max|K|; default 0 */
    double vf_rank_tol;       /* VECFIT: rank reduction of the residue matrices (mimo_rank.c,
                                 mimo_vf.c vf_rank_pass): the smallest peak contribution (of
                                 max|K_ii|, scaled) below which a Takagi term may be dropped;
                                 the tolerances tried per group run from above its largest
                                 droppable term down through each term's contribution to this
                                 one, a reduction kept only where the body's reported maxima
                                 do not grow; 0: none (the minimal realisation of the fit as
                                 it is); < 0: the per-column realisation (v0.3 round 3);
                                 default VF_RANK_TOL */
    int vf_rank_lawson;       /* VECFIT: Lawson steps of the scalar refit (0: plain LS) */
    int vf_rank_gn;           /* VECFIT: Gauss-Newton steps of the polish of each kept
                                 reduction, moving its rank-one terms' vectors and its poles
                                 too (0: none); default VF_RANK_GN */
    int vf_rank_polish_lawson; /* VECFIT: Lawson steps of that polish (0: no polish without
                                 Gauss-Newton); default VF_RANK_POLISH_LAWSON */
    int vf_aug[4];             /* VECFIT: augmentation (issue 24, measured, off): after the
                                 groups' fits, for each set k with vf_aug[k] > 0, this many
                                 extra poles for the DOFs vf_aug_set[k] (bit i: DOF i,
                                 0-based; within one group), with residues on the pairs
                                 within the set alone, fitted to those pairs' residual
                                 (one DOF: e_i e_i^T r / (s - p), a diagonal augmentation);
                                 0: none (default) */
    unsigned vf_aug_set[4];
} gwi_mimo_opts;

void gwi_mimo_opts_init(gwi_mimo_opts *o);

/* One fitted pair: K_ij(s) = sum_k res[k] / (s - pole[k]); complex poles come
   as (p, conj p) consecutive with conjugate residues, +imag first. */
typedef struct gwi_mimo_pair {
    int state;                         /* GWI_PAIR_* */
    int accepted;                      /* reached r2_min (else best kept, warned) */
    int repaired;                      /* residues changed by the MIMO repair */
    size_t n;                          /* order */
    double complex pole[GW_MAX_RAD_ORDER], res[GW_MAX_RAD_ORDER];
    double complex res0[GW_MAX_RAD_ORDER]; /* residues of the SISO fit (before repair) */
    double scale;                      /* max |K_ij| of the data on the band */
    double sst_a, sst_b;               /* sum of squares about the mean of A and B on the band */
    gw_radfit_quality q;
    size_t group;                      /* pole set (VECFIT: coupled group; PER_PAIR: own) */
    double r2a0, r2b0;                 /* R^2 of A and B before the repair */
    double change;                     /* max_w |K - K_before| / scale on the band points */
    double error;                      /* max_w |K - K_data| / scale on the points used */
    int ainf_est;                      /* A_inf of the pair estimated */
    double ainf_fit;                   /* A_inf of the pair's vecfit result (NaN: none) */
    unsigned tail;                     /* VECFIT: the asymptotes matched (gwi_vf_in.tail) */
} gwi_mimo_pair;

/* One rank-one term of a shared-pole group's residue matrices (GW_RADFIT_VECFIT
   with the rank reduction, mimo_rank.c): at pole m of group `group` (the
   first of a conjugate pair), the residue matrix over the group's DOFs holds
   t u u^T for a free scalar t (complex for a pair, real for a real pole, u
   real then); the terms span the residues the passivity repair may reach. */
typedef struct gwi_mimo_term {
    size_t group, m;
    int real;               /* real pole: u real, one parameter; else two (Re t, Im t) */
    unsigned dofs;          /* DOFs of the group (bit i: DOF i, 0-based) */
    int full;               /* 1: a pole that kept its full rank: every pair's residue
                               free there (u unused), as without the reduction */
    double complex u[6];    /* over the DOFs, 0 outside the group */
} gwi_mimo_term;

#define GWI_MIMO_TERMS (6 * GW_MAX_RAD_ORDER)

struct gw_radfit_mimo {
    unsigned mask;                     /* active DOFs (GW_DOF_*) */
    unsigned fitmask;                  /* active DOFs whose diagonal is fitted */
    gwi_mimo_pair pair[21];            /* i <= j, index gwi_pair_index(i, j) */
    double a_inf[36];                  /* symmetric */
    double wlo, whi;                   /* band fitted [rad/s] */
    double ds[6];                      /* 1/sqrt(max|K_ii|): congruence scaling of the checks */
    double coupling_scale;             /* factor applied to every coupling term by the
                                          last-resort repair (1: not applied) */
    double margin;                     /* MIMO passivity margin */
    int repaired;                      /* the MIMO repair ran */
    gw_radfit_method method;           /* GW_RADFIT_PER_PAIR or GW_RADFIT_VECFIT */
    size_t ngroups;                    /* pole sets */
    double margin_before;              /* public MIMO margin before the repair */
    size_t order;                      /* total states */
    gw_real *a, *b, *c;                /* order^2, order x 6, 6 x order (one block) */
    size_t nterm;                      /* rank-one terms (0: the residues are free) */
    gwi_mimo_term term[GWI_MIMO_TERMS];
    size_t order_columns;              /* states of the per-column realisation (comparison) */
};

/* index of pair (i, j), 0-based DOFs, any order */
static inline size_t gwi_pair_index(int i, int j)
{
    if (i > j) {
        int t = i;
        i = j;
        j = t;
    }
    return (size_t)(i * 6 - i * (i - 1) / 2 + (j - i));
}

/* The array core of gw_radfit_identify_body: n frequencies omega (increasing,
   > 0), added_mass and damping n x 36 (row-major 6x6 per frequency, SI),
   a_inf 36 or NULL (then p->ainf_mode must not be KNOWN), active DOFs
   dof_mask (1..GW_DOF_ALL). Only the entries of active DOFs are read; the
   two triangles are averaged (K_ij = K_ji; the asymmetry is logged). o NULL:
   defaults. Statuses as gw_radfit_identify_body. */
gw_status gwi_radfit_mimo_fit(size_t n, const double *omega, const double *added_mass,
                              const double *damping, const double *a_inf, unsigned dof_mask,
                              const gw_radfit_params *p, const gwi_mimo_opts *o,
                              gw_radfit_mimo **out);

/* Poles and residues of a SISO model into pp (n, pole, res). A model whose
   realisation is not modal ((nearly) repeated poles) gets its coincident
   poles separated by 1e-6 relative and its residues least-squares fitted to
   the transfer function at the m frequencies w. */
gw_status gwi_mimo_pair_from_radfit(const gw_radfit *g, size_t m, const double *w,
                                    gwi_mimo_pair *pp);

/* MIMO passivity margin (the public definition) of f; when wmin is not NULL
   the frequency of the minimum of lambda_min is stored. */
gw_status gwi_mimo_margin(const gw_radfit_mimo *f, double *margin, double *wmin);

/* ---- shared-pole fit of one group of pairs (vecfit.c) ---------------- */

/* ne elements (pairs) on the nw frequencies omega; each with its symmetrised
   A, B (nw values), the points it uses (keep), its sums of squares about the
   mean on those points (> 0), and its A_inf when known. */
typedef struct gwi_vf_in {
    size_t nw;
    const double *omega;
    size_t ne;
    const double *A[21], *B[21];
    const unsigned char *keep[21];
    double sst_a[21], sst_b[21];
    double ainf[21];
    double scale[21]; /* max |K| of each element (> 0) */
    double npts[21];  /* points each element uses */
    double wt[21];    /* element weight in (0, 1] (1: a diagonal pair or a coupling of at
                         least weak_rel sqrt(max|K_ii| max|K_jj|); a weaker coupling
                         max|K_ij| / (weak_rel sqrt(max|K_ii| max|K_jj|))): its rows in
                         the pole relocation and its R^2 deficit in the order rule and
                         the candidates' bar, its error in err_max, are weighted by it
                         (by wt^2 for the R^2); 0 is taken as 1 */
    double kappa;     /* weight of the uniform-K term: squared misfit per element
                         (1 - R2_B) + (1 - R2_A) + kappa mean|dK|^2 / scale^2 */
    int known; /* 1: A_inf known (fit K); 0: estimated with the residues */
    unsigned tail; /* 1: match B w^2 at the top of the band; 2: B / w^2 at the bottom */
    int kmode;     /* 1: rows weighted uniformly in K / max|K| of the element (kappa ignored) */
    int start_lin; /* 1: starting pole pairs spread linearly over the band (else log) */
    int iter_max;  /* pole relocations per order (0: VF_ITER_MAX) */
    int best_iter; /* 1: keep the pole set of the best iteration, not the last */
    int lawson;    /* Lawson reweighting steps of the residue fit towards the minimax
                      (largest |K - K_data|) fit for fixed poles; 0: plain LS */
    int lawson_order; /* gwi_vf_fit's out_law: 0: the LS fit's poles and order; 1: its
                         own order by the R^2 rule over the LS fits' pole sets */
} gwi_vf_in;

typedef struct gwi_vf_out {
    size_t n;                                  /* order (common poles) */
    double complex pole[GW_MAX_RAD_ORDER];     /* pairs +imag first, real ones first */
    double complex res[21][GW_MAX_RAD_ORDER];  /* residues per element */
    double ainf[21];                           /* A_inf per element (known or estimated) */
    double r2a[21], r2b[21];
    double r2_min;                             /* min over elements of R2_A, R2_B */
    double r2w_min;                            /* the same of 1 - wt^2 (1 - R2): the order
                                                  rule's and the candidates' measure */
    double rcond_min;                          /* smallest rcond of the residue LS */
    double err_max;                            /* max over elements and points of
                                                  wt |K - K_data| / scale (before any repair) */
    int iterations;                            /* pole relocations at the chosen order */
    int accepted;                              /* r2_min >= the target */
} gwi_vf_out;

/* Orders max(2, p->order_min)..p->order_max (capped by the points) in turn
   until every element reaches R2_A, R2_B >= r2_target; else the order with
   the best minimum R^2 (accepted = 0). Log through p. GW_ESING (no order
   could be fitted), GW_ESIZE (too few points), GW_ENOMEM, GW_EINVAL.
   out_law (not NULL only with in->lawson >= 1): the Lawson (minimax)
   residues for out's poles, or (in->lawson_order) for the pole set of the
   order the same rule chooses from the Lawson fits' R^2 (orders where the LS
   fit is below p->r2_min skipped); out_law->n = 0: none. The relocations
   run once for both. */
gw_status gwi_vf_fit(const gwi_vf_in *in, const gw_radfit_params *p, double r2_target,
                     gwi_vf_out *out, gwi_vf_out *out_law);

/* mimo_rank.c: the minimal (Gilbert) realisation: per group and pole the
   residue matrix factored (Takagi), one state per real-pole term and two
   per conjugate-pair term of relative size > 1e-9 (lossless); also counts
   the per-column realisation's states (f->order_columns). */
gw_status gwi_mimo_stack_gilbert(gw_radfit_mimo *f);
/* mimo_rank.c: Takagi factorisation of a complex symmetric g x g R (col-major):
   R = sum sig_i u_i u_i^T, sig descending >= 0, U g x g col-major (unit columns);
   real: R real (imaginary parts ignored), then signed eigenvalues by |.|
   descending and real U. 0 on success. */
int gwi_mimo_takagi(int g, const double complex *R, int real, double *sig, double complex *U);

/* mimo_rank.c: states of one term (2 per pair, 1 per real pole; a full pole:
   that times the group's DOFs). */
size_t gwi_mimo_term_states(const gwi_mimo_term *tm);
/* mimo_rank.c: the map theta = T t from the scalars of the terms whose pairs
   are all fitted to the residue parameters (pair pi at off[pi], npar in
   all; off[pi] = SIZE_MAX: pair not a parameter; a parameter pair outside
   every term stays free: unit columns); T npar x nt col-major (room:
   npar x (npar + 2 GWI_MIMO_TERMS)), nt returned. 0: no term applies (or
   one applies to part of its pairs only): the residues are free. */
size_t gwi_mimo_term_map(const gw_radfit_mimo *f, const size_t *off, size_t npar, double *T);
/* mimo_rank.c: the peak contributions (the measure of gwi_mimo_rank_group's
   tol) of the droppable terms (all but each pole's largest) of the group's
   fit (res0 of pair[], a 21-pair array laid out as f->pair; f gives the
   scaling and the band), at most cap into c; 0 for a one-DOF group or one
   with a dropped pair. */
size_t gwi_mimo_rank_contrib(const gw_radfit_mimo *f, const gwi_mimo_pair *pair, const size_t *pis,
                             size_t ne, double *c, size_t cap);

#endif /* GW_RADFIT_MIMO_INTERNAL_H */
