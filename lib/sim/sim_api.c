/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The pitch-only simulator's setters and getters (runtime tier: no heap, no
 * I/O). The getters that report derived quantities evaluate the right-hand
 * side at the current state through gwi_sim_rhs_now (sim_step.c).
 */
#include "common/error_private.h"
#include "sim/sim_impl.h"

/* Kinetic + potential energy of the state (PTO spring excluded: its energy
 * is in the PTO's shaft energy; end-stop spring included). */
#ifndef GW_NO_ENERGY_AUDIT
static gw_real mech_energy(const gw_sim *s, const gw_real *y)
{
    const gw_real d = y[Y_D], v = y[Y_DD], e = y[Y_E], ed = y[Y_ED];
    gw_real E = GWI_R(0.5) * s->g * d * d;
    gw_real pen;
    if (!s->has_gyro) return E + GWI_R(0.5) * s->m0 * v * v;
    pen = gwi_fabs(e) - s->limit;
    if (pen > GWI_R(0.0)) E += GWI_R(0.5) * s->stop_k * pen * pen;
    E += GWI_R(0.5) * s->ieps * ed * ed;
    {
        /* spin energy 1/2 J (W0 + r)^2 with r = dW (FULL: dW - delta' sin(eps))
           small: expanded so that changes are not lost against 1/2 J W0^2 */
        const int full = s->model == GW_GYRO_FULL;
        gw_real r = s->spin_mode == GW_SPIN_FREE ? y[Y_W] : GWI_R(0.0), meff = s->mr, kin, spin;
        if (full) {
            gw_real sn = gwi_sin(e), cs = gwi_cos(e);
            r -= v * sn;
            meff = s->m0 + s->ia * cs * cs + s->iz * sn * sn;
        }
        kin = GWI_R(0.5) * meff * v * v;
        spin = s->J * r * (s->omega_held + GWI_R(0.5) * r);
        /* (the FULL model's terms are added one by one, the others together) */
        E = full ? (E + kin) + spin : E + (kin + spin);
        E += GWI_R(0.5) * s->J * s->omega_held * s->omega_held;
    }
    return E;
}
#endif /* GW_NO_ENERGY_AUDIT */

/* W_GEN and W_MEL as stepped or as their lossless equals. */
#ifndef GW_NO_ENERGY_AUDIT
static gw_real w_gen(const gw_sim *s) { return s->y[Y_EN + (s->nwa > W_GEN ? W_GEN : W_PTO)]; }
static gw_real w_mel(const gw_sim *s) { return s->y[Y_EN + (s->nwa > W_MEL ? W_MEL : W_MOT)]; }
#endif

gw_status gw_sim_set_moment(gw_sim *s, gw_real m)
{
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    if (!GWI_FINITE(m)) return GW_ENONFINITE;
    s->ext_moment = m;
    return GW_OK;
}

gw_status gw_sim_set_pto_torque(gw_sim *s, gw_real torque)
{
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    if (!GWI_FINITE(torque)) return GW_ENONFINITE;
    if (!s->has_gyro) return GW_ESTATE;
    s->ext_torque = torque;
    return GW_OK;
}

gw_status gw_sim_set_pto(gw_sim *s, const gw_pto_params *pto)
{
    gw_pto_params lp;
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    GWI_TRY(gwi_pto_params_in(&lp, pto));
    if (!s->has_gyro) return GW_ESTATE;
    gwi_sim_set_pto_gains(s, &lp);
    return GW_OK;
}

gw_status gw_sim_set_endstop(gw_sim *s, gw_real stiffness, gw_real damping)
{
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    if (!GWI_FINITE(stiffness) || !GWI_FINITE(damping)) return GW_ENONFINITE;
    if (!(stiffness > GWI_R(0.0)) || damping < GWI_R(0.0)) return GW_EINVAL;
    if (!s->has_gyro) return GW_ESTATE;
    s->stop_k = stiffness;
    s->stop_beta = damping;
    s->nsub = gwi_sim_stop_substeps(s);
    return GW_OK;
}

gw_status gw_sim_get_endstop(const gw_sim *s, gw_real *stiffness, gw_real *damping,
                             gw_real *torque, gw_real *loss)
{
    gwi_aux aux;
    gw_real dy[GWI_NY_MAX];
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    memset(&aux, 0, sizeof aux);
    if (s->has_gyro) (void)gwi_sim_rhs_now(s, dy, &aux);
    if (stiffness) *stiffness = s->stop_k;
    if (damping) *damping = s->stop_beta;
    if (torque) *torque = aux.stop_torque;
#ifndef GW_NO_ENERGY_AUDIT
    if (loss) *loss = s->y[Y_EN + W_STOP];
#else
    if (loss) *loss = GWI_R(0.0); /* no energy audit in this build */
#endif
    return GW_OK;
}

gw_status gw_sim_get_state(const gw_sim *s, gw_sim_state *out)
{
    gwi_aux aux;
    gw_real dy[GWI_NY_MAX];
    gw_real t, tau;
    gw_sim_state o;
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    if (!out || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
    t = gwi_count_real(s->step_count) * s->dt;
    tau = gwi_sim_rhs_now(s, dy, &aux);
    memset(&o, 0, sizeof o);
    o.t = t;
    o.pitch = s->y[Y_D];
    o.pitch_rate = s->y[Y_DD];
    o.precession = s->y[Y_E];
    o.precession_rate = s->y[Y_ED];
    o.spin_speed = s->has_gyro ? (s->spin_mode == GW_SPIN_FREE ? s->omega_held + s->y[Y_W] : s->omega_held)
                               : GWI_R(0.0);
    o.excitation_moment = tau;
    o.radiation_moment = aux.mu;
    /* moment of the gyro on the hull: (I_h + A_inf) delta'' = hull_force + gyro_moment */
    o.gyro_moment = s->has_gyro ? s->m0 * aux.pitch_acc - aux.hull_force : GWI_R(0.0);
    o.pto_torque = aux.pto_torque;
    o.pto_power = -aux.pto_torque * s->y[Y_ED];
    o.pto_damping_power = s->has_gyro ? aux.pto_damping * s->y[Y_ED] * s->y[Y_ED] : GWI_R(0.0);
    o.motor_torque = aux.motor_torque;
    return gwi_struct_out(out, &o, sizeof o);
}

gw_status gw_sim_get_energy(const gw_sim *s, gw_sim_energy *out)
{
    const gw_real *w;
    gw_sim_energy o;
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    if (!out || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
#ifdef GW_NO_ENERGY_AUDIT
    (void)w;
    (void)o;
    return GW_EUNSUP; /* firmware build without the energy audit */
#else
    w = s->y + Y_EN;
    memset(&o, 0, sizeof o);
    o.excitation_work = w[W_EXC];
    o.pto_energy = w[W_PTO];
    o.radiated_energy = w[W_RAD];
    o.damping_loss = w[W_LOSS];
    o.motor_work = w[W_MOT];
    o.mechanical_energy = mech_energy(s, s->y);
    o.drag_loss = w[W_DRAG];
    return gwi_struct_out(out, &o, sizeof o);
#endif
}

gw_status gw_sim_reset(gw_sim *s)
{
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    memcpy(s->y, s->y0, sizeof s->y);
    memset(s->wlo, 0, sizeof s->wlo);
    s->nwa = 0;
    gwi_sim_audit_span(s, 0);
    s->step_count = 0;
    s->stopped = 0;
    memset(&s->stats, 0, sizeof s->stats);
    gwi_sim_wave_sync(s);
    if (s->law_fn) s->restart = 1; /* the law source is told at the next step */
    else s->law = s->told;
    return GW_OK;
}

/* ------------------------------------------------------------------ */
/* controller, losses and electrical power                               */

gw_status gwi_sim_set_law_source(gw_sim *s, gwi_law_fn fn, void *user, const gw_pto_law *initial)
{
    GWI_TRY(gwi_sim_live(s));
    if (!s->has_gyro) return GW_ESTATE;
    s->law_fn = fn;
    s->law_user = fn ? user : NULL;
    s->restart = 0;
    s->law = (fn && initial) ? *initial : s->told;
    return GW_OK;
}

gw_status gw_sim_set_pto_law(gw_sim *s, const gw_pto_law *law)
{
    gw_pto_law l;
    GWI_TRY(gwi_sim_live(s));
    GWI_TRY(gwi_pto_law_in(&l, law));
    if (!s->has_gyro) return GW_ESTATE;
    s->told = l;
    if (!s->law_fn) s->law = l;
    return GW_OK;
}

gw_status gw_sim_get_pto_law(const gw_sim *s, gw_pto_law *law)
{
    GWI_TRY(gwi_sim_live(s));
    if (!law || gwi_struct_out_check(law) != GW_OK) return GW_EINVAL;
    return gwi_struct_out(law, &s->law, sizeof s->law);
}

gw_status gw_sim_set_losses(gw_sim *s, const gw_sim_loss_params *loss)
{
    gw_sim_loss_params ll;
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    GWI_TRY(gwi_loss_params_in(&ll, loss));
    if (!s->has_gyro) return GW_ESTATE;
    gwi_loss_set(&s->loss, &ll);
    gwi_sim_audit_span(s, 1);
    return GW_OK;
}

gw_status gw_sim_get_stats(const gw_sim *s, gw_step_stats *out)
{
    GWI_TRY(gwi_sim_live(s));
    return gwi_stats_out(&s->stats, s->step_count, out);
}

gw_status gw_sim_set_quadratic_damping(gw_sim *s, gw_real b_q)
{
    GWI_TRY(gwi_sim_live(s));
    if (!GWI_FINITE(b_q)) return GW_ENONFINITE;
    if (b_q < GWI_R(0.0)) return GW_EINVAL;
    s->bq = b_q;
    gwi_sim_audit_span(s, 1);
    return GW_OK;
}

gw_status gw_sim_get_power(const gw_sim *s, gw_sim_power *out)
{
    gwi_aux aux;
    gw_real dy[GWI_NY_MAX];
    const gw_real *w;
    gw_sim_power o;
    gw_status live_ = gwi_sim_live(s);
    if (live_ != GW_OK) return live_;
    if (!out || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
#ifdef GW_NO_ENERGY_AUDIT
    (void)aux;
    (void)dy;
    (void)w;
    (void)o;
    return GW_EUNSUP; /* firmware build without the energy audit */
#else
    memset(&aux, 0, sizeof aux);
    memset(dy, 0, sizeof dy);
    (void)gwi_sim_rhs_now(s, dy, &aux);
    w = s->y + Y_EN;
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    o.pto_power = dy[Y_EN + W_PTO];
    o.generator_power = dy[Y_EN + W_GEN];
    o.motor_power = dy[Y_EN + W_MOT];
    o.motor_electrical_power = dy[Y_EN + W_MEL];
    o.friction_torque = aux.fric_torque;
    o.friction_power = dy[Y_EN + W_FRIC];
    o.net_electrical_power = o.generator_power - o.motor_electrical_power;
    o.pto_energy = w[W_PTO];
    o.generator_energy = w_gen(s);
    o.motor_work = w[W_MOT];
    o.motor_electrical_energy = w_mel(s);
    o.friction_loss = w[W_FRIC];
    o.net_electrical_energy = o.generator_energy - o.motor_electrical_energy;
    return gwi_struct_out(out, &o, sizeof o);
#endif
}

/* ------------------------------------------------------------------ */
/* test hooks (internal)                                                 */

gw_status gwi_sim_set_test_flags(gw_sim *s, unsigned flags)
{
    GWI_TRY(gwi_sim_live(s));
    /* the test variant is a model of its own, chosen here once, so the
     * right-hand side tests no flags */
    if ((flags & GWI_SIM_TEST_ONE_SIDED_COS) && s->model == GW_GYRO_REDUCED)
        s->model = GWI_SIM_MODEL_ONE_SIDED_COS;
    else if (!(flags & GWI_SIM_TEST_ONE_SIDED_COS) && s->model == GWI_SIM_MODEL_ONE_SIDED_COS)
        s->model = GW_GYRO_REDUCED;
    return GW_OK;
}

int gwi_sim_radiation_modal(const gw_sim *s)
{
    if (gwi_sim_live(s) != GW_OK) return -1;
    return s->modal;
}
