/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The seed paper's AUV case (docs/physics.md section 9) for the runtime
 * tests and the firmware link check, without the host tier: the radiation
 * state space is the order-4 modal realisation of the paper's Eq. 19 as
 * gw_radfit_state_space() produces it (test_radfit_model checks that
 * realisation against the transfer function). Header-only, static inline.
 */
#ifndef GW_PAPER_H
#define GW_PAPER_H

#include <gyrowec/sim.h>

#define GW_PAPER_OMEGA 4.31            /* [rad/s] */
#define GW_PAPER_MOMENT 9434.0         /* [N m] */
#define GW_PAPER_SPIN 251.32741228718345 /* 2400 rpm [rad/s] */

static inline void gw_paper_hull(gw_hull_params *h)
{
    static const double a[16] = {-4.4718779429949223, 0, 0, 0,
                                 0, -1.2864733333907805, 2.3043134828729279, 0,
                                 0, -2.3043134828729279, -1.2864733333907805, 0,
                                 0, 0, 0, -1.1108753902235173};
    static const double b[4] = {251.49384706740949, 201.4708209797364, 0, 33.733437847208037};
    static const double c[4] = {251.49384706740949, 8.0398228803009584, 201.31033990906278,
                                -33.733437847208037};
    gw_hull_params_init(h);
    h->inertia = (gw_real)5418.0;
    h->a_inf = (gw_real)4453.64;
    h->restoring = (gw_real)176604.0;
    h->radiation.order = 4;
    for (int i = 0; i < 16; ++i) h->radiation.a[i] = (gw_real)a[i];
    for (int i = 0; i < 4; ++i) {
        h->radiation.b[i] = (gw_real)b[i];
        h->radiation.c[i] = (gw_real)c[i];
    }
}

/* The same hull with Eq. 19 in controllable canonical form (a dense A:
 * exercises the simulator's dense radiation path). */
static inline void gw_paper_hull_canonical(gw_hull_params *h)
{
    static const double num[4] = {6.3731e04, 1.4265e05, 9.8207e04, 0};
    static const double den[5] = {1, 8.1557, 26.2967, 51.6648, 34.5994};
    gw_hull_params_init(h);
    h->inertia = (gw_real)5418.0;
    h->a_inf = (gw_real)4453.64;
    h->restoring = (gw_real)176604.0;
    gw_radiation *r = &h->radiation;
    r->order = 4;
    for (int j = 0; j < 4; ++j) r->a[j] = (gw_real)-den[j + 1];
    for (int i = 1; i < 4; ++i) r->a[i * 4 + i - 1] = 1;
    for (int i = 0; i < 4; ++i) {
        r->b[i] = (gw_real)(i == 0);
        r->c[i] = (gw_real)num[i];
    }
}

static inline void gw_paper_gyro(gw_gyro_params *g)
{
    gw_gyro_params_init(g);
    g->spin_inertia = (gw_real)3.07;
    g->transverse_inertia = (gw_real)1.53;
    g->spin_speed = (gw_real)GW_PAPER_SPIN;
}

/* 9434 sin(4.31 t) as one cosine component */
static inline gw_wave_component gw_paper_component(void)
{
    gw_wave_component c;
    c.amplitude = (gw_real)GW_PAPER_MOMENT;
    c.omega = (gw_real)GW_PAPER_OMEGA;
    c.phase = (gw_real)-1.5707963267948966;
    return c;
}

#endif /* GW_PAPER_H */
