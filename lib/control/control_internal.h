/*
 * Private interface of the PTO controller shared with the simulator: the
 * torque law as a plain struct of gains plus an inline evaluator (so the
 * simulator evaluates it at every RK4 stage without a call through the
 * handle), and the once-per-step adaptation entry point.
 */
#ifndef GW_CONTROL_INTERNAL_H
#define GW_CONTROL_INTERNAL_H

#include "common/gw_internal.h"
#include <gyrowec/control.h>

/** Torque law: T = sat_P(sat_T(-k e - c (1 + g s(|e|)) e')). */
typedef struct gwi_control_law {
    gw_real k, c;          /* stiffness [N m/rad], base damping [N m s/rad] */
    gw_real tmax, pmax;    /* ratings [N m], [W]; INFINITY = none */
    gw_real x0;            /* onset of the limiting damping [rad] (INFINITY: off) */
    gw_real inv_span;      /* 1 / (L - x0) [1/rad] */
    gw_real gain;          /* g_L */
} gwi_control_law;

/** Law with no limiting and no power rating (the gw_pto_params law). */
static inline void gwi_control_law_pd(gwi_control_law *l, gw_real k, gw_real c, gw_real tmax)
{
    l->k = k;
    l->c = c;
    l->tmax = tmax;
    l->pmax = (gw_real)INFINITY;
    l->x0 = (gw_real)INFINITY;
    l->inv_span = GW_R(0.0);
    l->gain = GW_R(0.0);
}

/* Evaluates the law at (e, ed). *ceff receives the effective damping
 * c(eps); *sat is set to 1 when a rating clips the torque (left alone
 * otherwise). Identical arithmetic to the plain PD law when limiting and
 * the power rating are off. */
static inline gw_real gwi_control_law_eval(const gwi_control_law *l, gw_real e, gw_real ed,
                                           gw_real *ceff, int *sat)
{
    gw_real c = l->c, T, ae = gw_fabs(e);
    if (ae > l->x0) {
        gw_real u = (ae - l->x0) * l->inv_span;
        c = c * (GW_R(1.0) + l->gain * u * u * u);
    }
    T = -l->k * e - c * ed;
    if (T > l->tmax) {
        T = l->tmax;
        *sat = 1;
    } else if (T < -l->tmax) {
        T = -l->tmax;
        *sat = 1;
    }
    if (gw_fabs(T * ed) > l->pmax) {
        T = (T > GW_R(0.0) ? l->pmax : -l->pmax) / gw_fabs(ed);
        *sat = 1;
    }
    *ceff = c;
    return T;
}

/** 1 if c is a live controller handle. */
int gwi_control_valid(const gw_control *c);

/** Adaptation step (no argument checks beyond finiteness; t must increase).
 *  Returns GW_OK, GW_EINVAL (t not increasing) or GW_ENONFINITE. */
gw_status gwi_control_adapt(gw_control *c, gw_real t, gw_real eps, gw_real eps_dot, gw_real pitch_rate);

/** The law currently in effect. */
const gwi_control_law *gwi_control_law_get(const gw_control *c);

#endif /* GW_CONTROL_INTERNAL_H */
