/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The six-DOF body's setters and getters: state, PTO, force, reset, law
 * source, losses, power, commanded torque, end stop, statistics and
 * quadratic drag (body.h).
 */
#include "common/error_private.h"
#include "body/body_impl.h"

/* ------------------------------------------------------------------ */
/* state access                                                          */

gw_status gw_body_sim_set_state(gw_body_sim *s, const gw_real x[6], const gw_real v[6])
{
    size_t i;
    gw_status lv = gwi_body_live(s);
    if (lv != GW_OK) return lv;
    if (!x || !v) return GW_EINVAL;
    if (!gwi_body_finite(x, 6) || !gwi_body_finite(v, 6)) return GW_ENONFINITE;
    for (i = 0; i < s->na; ++i) {
        s->y[s->ox + i] = x[s->act[i]];
        s->y[s->ov + i] = v[s->act[i]];
    }
    if (s->step_count == 0) memcpy(s->y0, s->y, 2 * s->na * sizeof(gw_real));
    s->stopped = 0;
    return GW_OK;
}

gw_status gw_body_sim_set_unit_state(gw_body_sim *s, size_t u, gw_real precession,
                                     gw_real precession_rate)
{
    gw_status lv = gwi_body_live(s);
    if (lv != GW_OK) return lv;
    if (u >= s->nu) return GW_ESIZE;
    if (!GWI_FINITE(precession) || !GWI_FINITE(precession_rate)) return GW_ENONFINITE;
    s->y[s->oe + 2 * u] = precession;
    s->y[s->oe + 2 * u + 1] = precession_rate;
    if (s->step_count == 0) {
        s->y0[s->oe + 2 * u] = precession;
        s->y0[s->oe + 2 * u + 1] = precession_rate;
    }
    return GW_OK;
}

gw_status gw_body_sim_set_pto(gw_body_sim *s, size_t u, const gw_pto_params *pto)
{
    gw_pto_law l;
    GWI_TRY(gwi_body_live(s));
    if (u >= s->nu) return GW_ESIZE;
    (void)gw_pto_law_init(&l);
    if (pto) {
        GWI_TRY(gw_pto_law_from_params(pto, &l));
    }
    s->unit[u].law = l;
    return GW_OK;
}

gw_status gw_body_sim_set_pto_law(gw_body_sim *s, size_t u, const gw_pto_law *law)
{
    gw_pto_law l;
    GWI_TRY(gwi_body_live(s));
    if (u >= s->nu) return GW_ESIZE;
    if (law) {
        GWI_TRY(gwi_pto_law_in(&l, law));
    } else {
        (void)gw_pto_law_init(&l);
    }
    s->unit[u].law = l;
    return GW_OK;
}

gw_status gw_body_sim_get_pto_law(const gw_body_sim *s, size_t u, gw_pto_law *law)
{
    GWI_TRY(gwi_body_live(s));
    if (u >= s->nu) return GW_ESIZE;
    if (gwi_struct_out_check(law) != GW_OK) return GW_EINVAL;
    return gwi_struct_out(law, GWI_LAW(&s->unit[u]), sizeof s->unit[u].law);
}

gw_status gw_body_sim_set_force(gw_body_sim *s, const gw_real f[6])
{
    gw_status lv = gwi_body_live(s);
    if (lv != GW_OK) return lv;
    if (!f) return GW_EINVAL;
    if (!gwi_body_finite(f, 6)) return GW_ENONFINITE;
    memcpy(s->fext, f, sizeof s->fext);
    gwi_body_audit_span(s);
    return GW_OK;
}

gw_status gw_body_sim_reset(gw_body_sim *s)
{
    size_t u;
    gw_status lv = gwi_body_live(s);
    if (lv != GW_OK) return lv;
    memset(s->y, 0, s->ny * sizeof(gw_real));
    memset(s->w, 0, s->nw * sizeof(gw_real));
#if GWI_LONG_RUN
    memset(s->wlo, 0, sizeof s->wlo);
#endif
    s->wneed = 0u; /* the stepped integrals start again from the configuration's */
    s->nws = 0;
    memcpy(s->y, s->y0, s->nhead * sizeof(gw_real));
    s->step_count = 0;
    s->stopped = 0;
    memset(&s->stats, 0, sizeof s->stats);
    for (u = 0; u < s->nu; ++u) s->unit[u].restart = s->unit[u].law_fn != NULL; /* told at the next step */
    gwi_body_wave_sync(s);
    gwi_body_audit_span(s);
    return GW_OK;
}

gw_status gwi_body_set_law_source(gw_body_sim *s, size_t u, gwi_law_fn fn, void *user,
                                  const gw_pto_law *initial)
{
    gw_status lv = gwi_body_live(s);
    gwi_unit *un;
    if (lv != GW_OK) return lv;
    if (u >= s->nu) return GW_ESIZE;
    if (fn && !initial) return GW_EINVAL;
    un = &s->unit[u];
    un->law_fn = fn;
    un->law_user = fn ? user : NULL;
    un->eff = fn ? initial : NULL;
    un->restart = 0;
    return GW_OK;
}
/* the getters' structs hold the channels' values in channel order */
_Static_assert(offsetof(gw_body_state, x) == offsetof(gw_body_state, t) + sizeof(gw_real) &&
                   offsetof(gw_body_state, v) == offsetof(gw_body_state, x) + 6 * sizeof(gw_real),
               "gw_body_state in channel order");
_Static_assert(offsetof(gw_body_energy, mechanical_energy) ==
                   offsetof(gw_body_energy, excitation_work) + 9 * sizeof(gw_real),
               "gw_body_energy in channel order");


/* Output structs: the caller sets struct_size; only the fields that fit are written. */
/* The documented rule (gwi_struct_out_check, as gw_sim_get_state): any
   struct_size >= sizeof(size_t) is accepted, SIZE_MAX included; only the
   fields that fit are written (write_out copies min(struct_size, sizeof)). */
#define GWI_OUT_OK(o, type) ((o) && (o)->struct_size >= sizeof(size_t))

static void write_out(void *dst, const void *src, size_t caller_size, size_t full)
{
    size_t n = caller_size < full ? caller_size : full;
    /* struct_size (first) stays the caller's value */
    memcpy((unsigned char *)dst + sizeof(size_t), (const unsigned char *)src + sizeof(size_t),
           n - sizeof(size_t));
}

gw_status gw_body_sim_get_state(const gw_body_sim *s, gw_body_state *out)
{
    gw_body_state o;
    gw_status lv = gwi_body_live(s);
    if (lv != GW_OK) return lv;
    if (!GWI_OUT_OK(out, gw_body_state)) return GW_EINVAL;
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    /* t, x, v: the channels of body_io.h in the struct's order */
    (void)gwi_body_sample_txv(s, GW_BODY_MASK(GW_BODY_CH_T) | GW_BODY_MASK(GW_BODY_CH_X) | GW_BODY_MASK(GW_BODY_CH_V), &o.t);
    write_out(out, &o, out->struct_size, sizeof o);
    return GW_OK;
}


gw_status gw_body_sim_get_unit(const gw_body_sim *s, size_t u, gw_unit_state *out)
{
    gwi_uaux ua[GW_MAX_UNITS];
    gw_unit_state o;
    const gwi_unit *un;
    gw_status lv = gwi_body_live(s);
    if (lv != GW_OK) return lv;
    if (!GWI_OUT_OK(out, gw_unit_state)) return GW_EINVAL;
    if (u >= s->nu) return GW_ESIZE;
    un = &s->unit[u];
    gwi_body_unit_aux(s, ua);
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    o.precession = s->y[s->oe + 2 * u];
    o.precession_rate = s->y[s->oe + 2 * u + 1];
    o.spin_rate = un->spin_state ? un->omega0 + s->y[s->orr + un->ir] : un->omega0;
    o.pto_torque = ua[u].T;
    o.pto_power = -ua[u].T * o.precession_rate;
    o.motor_torque = ua[u].tm;
    o.moment_on_hull[0] = ua[u].moment[0];
    o.moment_on_hull[1] = ua[u].moment[1];
    o.moment_on_hull[2] = ua[u].moment[2];
    write_out(out, &o, out->struct_size, sizeof o);
    return GW_OK;
}

gw_status gw_body_sim_get_energy(const gw_body_sim *s, gw_body_energy *out)
{
    gw_body_energy o;
    gw_status lv = gwi_body_live(s);
    if (lv != GW_OK) return lv;
    if (!GWI_OUT_OK(out, gw_body_energy)) return GW_EINVAL;
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    /* the energy channels of body_io.h, in the struct's order */
    gwi_body_sample(s, GW_BODY_MASK_ALL & ~(GW_BODY_MASK(GW_BODY_CH_EXCITATION_WORK) - 1ul), &o.excitation_work);
    o.drag_loss = s->w[W_DRAG];
    write_out(out, &o, out->struct_size, sizeof o);
    return GW_OK;
}

/* ------------------------------------------------------------------ */
/* feature parity with gw_sim (v0.3): losses, power, commanded torque,   */
/* end stop, statistics, quadratic drag                                  */

gw_status gw_body_sim_set_losses(gw_body_sim *s, size_t u, const gw_sim_loss_params *loss)
{
    gw_sim_loss_params ll;
    GWI_TRY(gwi_body_live(s));
    GWI_TRY(gwi_loss_params_in(&ll, loss));
    if (u >= s->nu) return GW_ESIZE;
    gwi_loss_set(&s->unit[u].loss, &ll);
    gwi_body_audit_span(s);
    return GW_OK;
}

gw_status gw_body_sim_get_power(const gw_body_sim *s, size_t u, gw_sim_power *out)
{
    gwi_uaux ua[GW_MAX_UNITS];
    gw_sim_power o;
    size_t k, u0, u1;
    GWI_TRY(gwi_body_live(s));
    if (!out || gwi_struct_out_check(out) != GW_OK) return GW_EINVAL;
    if (u > s->nu) return GW_ESIZE;
    if (s->nu > 0) gwi_body_unit_aux(s, ua);
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    u0 = u == s->nu ? 0 : u;
    u1 = u == s->nu ? s->nu : u + 1;
    for (k = u0; k < u1; ++k) {
        o.pto_power += -ua[k].T * s->y[s->oe + 2 * k + 1];
        o.generator_power += ua[k].pel;
        o.motor_power += ua[k].pmot;
        o.motor_electrical_power += ua[k].mel;
        o.friction_torque += ua[k].tf;
        o.friction_power += ua[k].pfric;
    }
    o.net_electrical_power = o.generator_power - o.motor_electrical_power;
    o.pto_energy = gwi_body_unit_w(s, u, U_PTO);
    o.generator_energy = gwi_body_unit_w(s, u, U_GEN);
    o.motor_work = gwi_body_unit_w(s, u, U_MOT);
    o.motor_electrical_energy = gwi_body_unit_w(s, u, U_MEL);
    o.friction_loss = gwi_body_unit_w(s, u, U_FRIC);
    o.net_electrical_energy = o.generator_energy - o.motor_electrical_energy;
    return gwi_struct_out(out, &o, sizeof o);
}

gw_status gw_body_sim_set_pto_torque(gw_body_sim *s, size_t u, gw_real torque)
{
    GWI_TRY(gwi_body_live(s));
    if (!GWI_FINITE(torque)) return GW_ENONFINITE;
    if (u >= s->nu) return GW_ESIZE;
    s->unit[u].ext_torque = torque;
    return GW_OK;
}

gw_status gw_body_sim_set_endstop(gw_body_sim *s, size_t u, gw_real stiffness, gw_real damping)
{
    gwi_unit *un;
    GWI_TRY(gwi_body_live(s));
    if (!GWI_FINITE(stiffness) || !GWI_FINITE(damping)) return GW_ENONFINITE;
    if (!(stiffness > GWI_R(0.0)) || damping < GWI_R(0.0)) return GW_EINVAL;
    if (u >= s->nu) return GW_ESIZE;
    un = &s->unit[u];
    un->stop_k = stiffness;
    un->stop_beta = damping;
    un->nsub = gwi_body_stop_substeps(un, s->dt);
    return GW_OK;
}

gw_status gw_body_sim_get_endstop(const gw_body_sim *s, size_t u, gw_real *stiffness, gw_real *damping,
                                  gw_real *torque, gw_real *energy)
{
    GWI_TRY(gwi_body_live(s));
    if (u >= s->nu) return GW_ESIZE;
    if (torque) {
        gwi_uaux ua[GW_MAX_UNITS];
        gwi_body_unit_aux(s, ua);
        *torque = ua[u].ts;
    }
    if (stiffness) *stiffness = s->unit[u].stop_k;
    if (damping) *damping = s->unit[u].stop_beta;
    if (energy) *energy = gwi_body_unit_w(s, u, U_STOP);
    return GW_OK;
}

gw_status gw_body_sim_get_stats(const gw_body_sim *s, gw_step_stats *out)
{
    GWI_TRY(gwi_body_live(s));
    return gwi_stats_out(&s->stats, s->step_count, out);
}

gw_status gw_body_sim_set_quadratic_damping(gw_body_sim *s, const gw_real b_q[6])
{
    size_t i;
    GWI_TRY(gwi_body_live(s));
    if (!b_q) return GW_EINVAL;
    for (i = 0; i < s->na; ++i)
        if (!GWI_FINITE(b_q[s->act[i]])) return GW_ENONFINITE;
    for (i = 0; i < s->na; ++i)
        if (b_q[s->act[i]] < GWI_R(0.0)) return GW_EINVAL;
    for (i = 0; i < s->na; ++i) s->bq[i] = b_q[s->act[i]];
    gwi_body_audit_span(s);
    return GW_OK;
}
