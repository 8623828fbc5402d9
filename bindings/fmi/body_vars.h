/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The variables of gyrowec_body.fmu (six-DOF body + up to GW_MAX_UNITS gyro
 * units), one enumeration for the FMU binary and for the program that writes
 * its modelDescription.xml (gen_body_model_description.c), so the two cannot
 * disagree. Defaults: the six-DOF test hull of tests/support/gw_body_fixture.h
 * (2000 kg, CG 0.3 m below the reference point, every coupling switched on),
 * one paper-like unit (J 3.07 kg m2, I 1.53 kg m2, gimbal 0.3/0.4/0.5 kg m2,
 * 2400 rpm held, PTO k 57.02 N m/rad, c 40 N m s/rad, identity mount), no
 * radiation, an internal wave of 1.2 rad/s with 5000 N in heave and 2000 N m
 * in pitch.
 *
 * Real value references (unique per base type):
 *   0 dt, 1 wave_omega, 10+k wave_amplitude[k+1], 20+k wave_phase[k+1],
 *   50+k force[k+1] (inputs), 60+k x[k+1], 66+k v[k+1], 72..81 energies,
 *   82 net_electrical_power, 83 drag_loss (outputs),
 *   100/200/300/400 + 6i + j mass/a_inf/restoring/damping[i+1,j+1],
 *   500+k quadratic_damping[k+1] (v0.3 drag, per DOF),
 *   1000 + 100u + o: unit u's parameters (o 0..22: o 19..22 the PTO law's
 *   power rating and limiting damping) and outputs (o 50..58).
 * Integer: 0 dof_mask, 1 n_units, 10+u unit[u+1].gyro_model,
 * 20+u unit[u+1].gyro_spin_mode, 30+u unit[u+1].pto_spring.
 * Boolean: 10+u unit[u+1].pto_reactive. String: 0 radiation_file.
 */
#ifndef GW_BODY_VARS_H
#define GW_BODY_VARS_H

#include <stdio.h>
#include <string.h>

#define GWB_NUNITS 4 /* = GW_MAX_UNITS (checked by the FMU) */
#define GWB_NREAL (1000 + 100 * GWB_NUNITS)
#define GWB_VR_DT 0u
#define GWB_VR_WAVE_OMEGA 1u
#define GWB_VR_WAVE_AMP 10u
#define GWB_VR_WAVE_PHASE 20u
#define GWB_VR_FORCE 50u
#define GWB_VR_X 60u
#define GWB_VR_V 66u
#define GWB_VR_ENERGY 72u
#define GWB_NENERGY 10
#define GWB_VR_MASS 100u
#define GWB_VR_AINF 200u
#define GWB_VR_RESTORING 300u
#define GWB_VR_DAMPING 400u
#define GWB_VR_UNIT(u) (1000u + 100u * (unsigned)(u))
enum { GWB_U_J, GWB_U_I, GWB_U_IGX, GWB_U_IGY, GWB_U_IGZ, GWB_U_SPIN, GWB_U_LIMIT, GWB_U_PTO_K, GWB_U_PTO_C,
       GWB_U_PTO_TMAX, GWB_U_MOUNT, GWB_U_PTO_PMAX = GWB_U_MOUNT + 9, GWB_U_PTO_X0, GWB_U_PTO_INV_SPAN,
       GWB_U_PTO_GAIN, GWB_U_NPARAM };
/* v0.3 feature parity of the six-DOF body (API.md "v0.3 additions":
 * gw_body_sim_set_losses, _set_endstop, _set_pto_torque, _get_power,
 * _set_quadratic_damping with gw_body_energy.drag_loss). The
 * build defines GWB_BODY_PARITY when include/gyrowec/body.h declares them
 * (bindings/fmi/CMakeLists.txt); without, these variables do not exist. */
#ifdef GWB_BODY_PARITY
enum { GWB_U_ETA_G = GWB_U_NPARAM, GWB_U_ETA_M, GWB_U_BEAR_V, GWB_U_BEAR_C, GWB_U_COUL_W, GWB_U_STOP_K,
       GWB_U_STOP_B, GWB_U_NPARAM_ALL };
#define GWB_U_TORQUE_CMD 31u      /* input unit[k].pto_torque_command [N m] */
#define GWB_UO_ELEC 59u           /* output unit[k].net_electrical_power [W] */
#define GWB_VR_NET_ELEC 82u       /* output net_electrical_power of the vehicle [W] */
#define GWB_VR_DRAG_LOSS 83u      /* output drag_loss [J] (gw_body_energy.drag_loss) */
#define GWB_VR_QDAMP 500u         /* + k: parameter quadratic_damping[k+1] (gw_body_sim_set_quadratic_damping) */
#else
#define GWB_U_NPARAM_ALL GWB_U_NPARAM
#endif
enum { GWB_UO_PREC = 50, GWB_UO_PREC_RATE, GWB_UO_PTO_POWER, GWB_UO_PTO_TORQUE, GWB_UO_MOTOR, GWB_UO_MOMENT,
       GWB_UO_SPIN_RATE = GWB_UO_MOMENT + 3, GWB_UO_END };

typedef struct gwb_var {
    unsigned vr;
    char name[48];
    char causality; /* 'P' parameter, 'I' input, 'O' output */
    double start;
    const char *unit;
    char desc[160];
} gwb_var;

static const char *const gwb_energy_name[GWB_NENERGY] = {
    "excitation_work", "external_work", "pto_energy", "radiated_energy", "damping_loss",
    "restoring_work", "motor_work", "endstop_loss", "friction_loss", "mechanical_energy"};
static const char *const gwb_energy_desc[GWB_NENERGY] = {
    "int f_exc . v dt (internal wave)", "int force . v dt (inputs)", "PTO energy absorbed, all units",
    "int mu . v dt (radiation)", "int v^T B_v v dt", "int v^T C_a x dt (non-symmetric restoring)",
    "spin-motor work (held spins)", "end-stop dissipation", "spin-bearing friction loss, all units",
    "current kinetic + potential energy"};
static const char *const gwb_dof_unit_x[6] = {"m", "m", "m", "rad", "rad", "rad"};
static const char *const gwb_dof_unit_v[6] = {"m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"};
static const char *const gwb_dof_unit_f[6] = {"N", "N", "N", "N.m", "N.m", "N.m"};
static const char *const gwb_dof_name[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

/* The default hull matrices (row-major 6x6), the fixture's test hull. */
static inline void gwb_default_hull(double mass[36], double a_inf[36], double restoring[36], double damping[36])
{
    const double m = 2000, zg = -0.3;
    const double md[6] = {m, m, m, 800, 2400, 2600};
    const double ad[6] = {300, 900, 1500, 150, 700, 250};
    const double cd[6] = {4000, 4000, 30000, 9000, 40000, 3000};
    const double bd[6] = {50, 50, 300, 80, 300, 60};
    int i;
    memset(mass, 0, 36 * sizeof *mass);
    memset(a_inf, 0, 36 * sizeof *a_inf);
    memset(restoring, 0, 36 * sizeof *restoring);
    memset(damping, 0, 36 * sizeof *damping);
    for (i = 0; i < 6; ++i) {
        mass[7 * i] = md[i];
        a_inf[7 * i] = ad[i];
        restoring[7 * i] = cd[i];
        damping[7 * i] = bd[i];
    }
    mass[0 * 6 + 4] = mass[4 * 6 + 0] = m * zg;
    mass[1 * 6 + 3] = mass[3 * 6 + 1] = -m * zg;
    a_inf[0 * 6 + 4] = a_inf[4 * 6 + 0] = 60;
    a_inf[1 * 6 + 3] = a_inf[3 * 6 + 1] = -40;
    a_inf[2 * 6 + 4] = a_inf[4 * 6 + 2] = 30;
    a_inf[3 * 6 + 5] = a_inf[5 * 6 + 3] = 12;
    restoring[2 * 6 + 4] = restoring[4 * 6 + 2] = 1500;
    restoring[3 * 6 + 5] = 400;
    damping[2 * 6 + 4] = damping[4 * 6 + 2] = 20;
}

static inline void gwb_set(gwb_var *v, unsigned vr, char caus, double start, const char *unit, const char *desc)
{
    v->vr = vr;
    v->causality = caus;
    v->start = start;
    v->unit = unit;
    snprintf(v->desc, sizeof v->desc, "%s", desc);
}

/* The index-th Real variable (0, 1, ...) in modelDescription order; 0 past the end. */
static inline int gwb_real_var(int index, gwb_var *v)
{
    static const char *const mat_name[4] = {"mass", "a_inf", "restoring", "damping"};
    static const char *const mat_desc[4] = {"rigid-body mass matrix about the reference point (SI)",
                                            "infinite-frequency added mass (SI)",
                                            "hydrostatic and mooring restoring (SI)", "extra linear damping B_v (SI)"};
    static const char *const up_name[GWB_U_MOUNT] = {
        "gyro_spin_inertia", "gyro_transverse_inertia", "gyro_gimbal_inertia_x", "gyro_gimbal_inertia_y",
        "gyro_gimbal_inertia_z", "gyro_spin_speed", "gyro_precession_limit", "pto_stiffness", "pto_damping",
        "pto_torque_max"};
    static const char *const up_unit[GWB_U_MOUNT] = {"kg.m2", "kg.m2", "kg.m2", "kg.m2", "kg.m2",
                                                     "rad/s", "rad", "N.m/rad", "N.m.s/rad", "N.m"};
    static const double up_start[GWB_U_MOUNT] = {3.07, 1.53, 0.3, 0.4, 0.5, 251.32741228718345, 0.0, 57.02, 40.0, 0.0};
    static const char *const up_desc[GWB_U_MOUNT] = {
        "flywheel inertia J about the spin axis (> 0)", "flywheel inertia I about a diameter (>= 0)",
        "gimbal inertia about the precession axis", "gimbal inertia about the second axis",
        "gimbal inertia about the spin axis", "spin speed (held)", "end stop |eps|; 0 = none",
        "PTO spring k", "PTO damping c (>= 0; negative with unit[k].pto_reactive)", "PTO torque limit; 0 = unlimited"};
    static const char *const ul_name[GWB_U_NPARAM - GWB_U_PTO_PMAX] = {"pto_power_max", "pto_limit_onset",
                                                                     "pto_limit_inv_span", "pto_limit_gain"};
    static const char *const ul_unit[GWB_U_NPARAM - GWB_U_PTO_PMAX] = {"W", "rad", "1/rad", "1"};
    static const char *const ul_desc[GWB_U_NPARAM - GWB_U_PTO_PMAX] = {
        "PTO power rating |T eps'|; 0 = unlimited", "limiting damping onset x0 (> 0); 0 = no limiting damping",
        "limiting damping 1/(L - x0), L the allowed |eps| (>= 0)",
        "limiting damping gain g_L: c(eps) = c (1 + g_L u^3) (>= 0)"};
#ifdef GWB_BODY_PARITY
    static const char *const up2_name[GWB_U_NPARAM_ALL - GWB_U_NPARAM] = {
        "generator_efficiency", "motor_efficiency", "bearing_viscous", "bearing_coulomb", "coulomb_smoothing",
        "endstop_stiffness", "endstop_damping"};
    static const char *const up2_unit[GWB_U_NPARAM_ALL - GWB_U_NPARAM] = {"1", "1", "N.m.s/rad", "N.m", "rad/s",
                                                                         "N.m/rad", "s/rad"};
    static const double up2_start[GWB_U_NPARAM_ALL - GWB_U_NPARAM] = {1.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.3};
    static const char *const up2_desc[GWB_U_NPARAM_ALL - GWB_U_NPARAM] = {
        "generator efficiency in (0, 1]", "spin-motor efficiency in (0, 1]", "spin-bearing viscous friction (>= 0)",
        "spin-bearing Coulomb friction (>= 0)", "Coulomb friction smoothing rate (> 0)",
        "end-stop stiffness; 0 = default I_eps (100 rad/s)^2", "end-stop Hunt-Crossley damping factor (>= 0)"};
#endif
    static const char *const uo_name[GWB_UO_END - GWB_UO_PREC] = {
        "precession", "precession_rate", "pto_power", "pto_torque", "motor_torque",
        "moment_on_hull[1]", "moment_on_hull[2]", "moment_on_hull[3]", "spin_rate"};
    static const char *const uo_unit[GWB_UO_END - GWB_UO_PREC] = {"rad", "rad/s", "W", "N.m", "N.m",
                                                                  "N.m", "N.m", "N.m", "rad/s"};
    static const char *const uo_desc[GWB_UO_END - GWB_UO_PREC] = {
        "gimbal precession eps (0 for units >= n_units)", "precession rate", "PTO power -T eps' (absorbed > 0)",
        "PTO torque on the precession axis", "spin-motor torque (held spin)",
        "gyro moment on the hull, roll", "gyro moment on the hull, pitch", "gyro moment on the hull, yaw",
        "spin rate relative to the gimbal"};
    double mats[4][36];
    memset(v, 0, sizeof *v);
    if (index == 0) {
        snprintf(v->name, sizeof v->name, "dt");
        gwb_set(v, GWB_VR_DT, 'P', 0.01, "s", "internal RK4 step; communication steps must be integer multiples");
        return 1;
    }
    if (index == 1) {
        snprintf(v->name, sizeof v->name, "wave_omega");
        gwb_set(v, GWB_VR_WAVE_OMEGA, 'P', 1.2, "rad/s", "internal regular wave: f_k = a_k cos(w t + phase_k)");
        return 1;
    }
    index -= 2;
    if (index < 6) {
        snprintf(v->name, sizeof v->name, "wave_amplitude[%d]", index + 1);
        gwb_set(v, GWB_VR_WAVE_AMP + (unsigned)index, 'P', index == 2 ? 5000.0 : index == 4 ? 2000.0 : 0.0,
                gwb_dof_unit_f[index], "internal wave force/moment amplitude on this DOF; 0 = none");
        return 1;
    }
    index -= 6;
    if (index < 6) {
        snprintf(v->name, sizeof v->name, "wave_phase[%d]", index + 1);
        gwb_set(v, GWB_VR_WAVE_PHASE + (unsigned)index, 'P', 0.0, "rad", "internal wave phase on this DOF");
        return 1;
    }
    index -= 6;
    if (index < 4 * 36) {
        int k = index / 36, ij = index % 36;
        gwb_default_hull(mats[0], mats[1], mats[2], mats[3]);
        snprintf(v->name, sizeof v->name, "%s[%d,%d]", mat_name[k], ij / 6 + 1, ij % 6 + 1);
        gwb_set(v, GWB_VR_MASS + 100u * (unsigned)k + (unsigned)ij, 'P', mats[k][ij], NULL, mat_desc[k]);
        return 1;
    }
    index -= 4 * 36;
#ifdef GWB_BODY_PARITY
    if (index < 6) {
        char d[160];
        snprintf(v->name, sizeof v->name, "quadratic_damping[%d]", index + 1);
        snprintf(d, sizeof d, "quadratic (drag) damping of %s: f = -b_q |v| v (>= 0; ignored on inactive DOFs)",
                 gwb_dof_name[index]);
        gwb_set(v, GWB_VR_QDAMP + (unsigned)index, 'P', 0.0, index < 3 ? "N.s2/m2" : "N.m.s2/rad2", d);
        return 1;
    }
    index -= 6;
#endif
    if (index < GWB_NUNITS * GWB_U_NPARAM) {
        int u = index / GWB_U_NPARAM, o = index % GWB_U_NPARAM;
        if (o < GWB_U_MOUNT) {
            snprintf(v->name, sizeof v->name, "unit[%d].%s", u + 1, up_name[o]);
            gwb_set(v, GWB_VR_UNIT(u) + (unsigned)o, 'P', up_start[o], up_unit[o], up_desc[o]);
        } else if (o >= GWB_U_PTO_PMAX) {
            int e = o - GWB_U_PTO_PMAX;
            snprintf(v->name, sizeof v->name, "unit[%d].%s", u + 1, ul_name[e]);
            gwb_set(v, GWB_VR_UNIT(u) + (unsigned)o, 'P', 0.0, ul_unit[e], ul_desc[e]);
        } else {
            int e = o - GWB_U_MOUNT;
            snprintf(v->name, sizeof v->name, "unit[%d].mount[%d]", u + 1, e + 1);
            gwb_set(v, GWB_VR_UNIT(u) + (unsigned)o, 'P', (e % 4 == 0) ? 1.0 : 0.0, "1",
                    "R_u row-major: columns precession axis, second axis, spin axis in hull axes");
        }
        return 1;
    }
    index -= GWB_NUNITS * GWB_U_NPARAM;
#ifdef GWB_BODY_PARITY
    if (index < GWB_NUNITS * (GWB_U_NPARAM_ALL - GWB_U_NPARAM)) {
        int u = index / (GWB_U_NPARAM_ALL - GWB_U_NPARAM), o = index % (GWB_U_NPARAM_ALL - GWB_U_NPARAM);
        snprintf(v->name, sizeof v->name, "unit[%d].%s", u + 1, up2_name[o]);
        gwb_set(v, GWB_VR_UNIT(u) + (unsigned)(GWB_U_NPARAM + o), 'P', up2_start[o], up2_unit[o], up2_desc[o]);
        return 1;
    }
    index -= GWB_NUNITS * (GWB_U_NPARAM_ALL - GWB_U_NPARAM);
    if (index < GWB_NUNITS) {
        snprintf(v->name, sizeof v->name, "unit[%d].pto_torque_command", index + 1);
        gwb_set(v, GWB_VR_UNIT(index) + GWB_U_TORQUE_CMD, 'I', 0.0, "N.m",
                "commanded PTO torque, added to the unit's PTO law (held over a step)");
        return 1;
    }
    index -= GWB_NUNITS;
#endif
    if (index < 6) {
        char d[160];
        snprintf(v->name, sizeof v->name, "force[%d]", index + 1);
        snprintf(d, sizeof d, "external generalised force, %s (held over a step)", gwb_dof_name[index]);
        gwb_set(v, GWB_VR_FORCE + (unsigned)index, 'I', 0.0, gwb_dof_unit_f[index], d);
        return 1;
    }
    index -= 6;
    if (index < 12) {
        int k = index % 6;
        char d[160];
        snprintf(v->name, sizeof v->name, "%s[%d]", index < 6 ? "x" : "v", k + 1);
        snprintf(d, sizeof d, "%s %s", gwb_dof_name[k], index < 6 ? "displacement" : "velocity");
        gwb_set(v, (index < 6 ? GWB_VR_X : GWB_VR_V) + (unsigned)k, 'O', 0.0,
                index < 6 ? gwb_dof_unit_x[k] : gwb_dof_unit_v[k], d);
        return 1;
    }
    index -= 12;
    if (index < GWB_NENERGY) {
        snprintf(v->name, sizeof v->name, "%s", gwb_energy_name[index]);
        gwb_set(v, GWB_VR_ENERGY + (unsigned)index, 'O', 0.0, "J", gwb_energy_desc[index]);
        return 1;
    }
    index -= GWB_NENERGY;
    if (index < GWB_NUNITS * (GWB_UO_END - GWB_UO_PREC)) {
        int u = index / (GWB_UO_END - GWB_UO_PREC), o = index % (GWB_UO_END - GWB_UO_PREC);
        snprintf(v->name, sizeof v->name, "unit[%d].%s", u + 1, uo_name[o]);
        gwb_set(v, GWB_VR_UNIT(u) + GWB_UO_PREC + (unsigned)o, 'O', 0.0, uo_unit[o], uo_desc[o]);
        return 1;
    }
    index -= GWB_NUNITS * (GWB_UO_END - GWB_UO_PREC);
#ifdef GWB_BODY_PARITY
    if (index < GWB_NUNITS) {
        snprintf(v->name, sizeof v->name, "unit[%d].net_electrical_power", index + 1);
        gwb_set(v, GWB_VR_UNIT(index) + GWB_UO_ELEC, 'O', 0.0, "W",
                "generator output - spin-motor input (gw_body_sim_get_power; 0 for units >= n_units)");
        return 1;
    }
    index -= GWB_NUNITS;
    if (index == 0) {
        snprintf(v->name, sizeof v->name, "net_electrical_power");
        gwb_set(v, GWB_VR_NET_ELEC, 'O', 0.0, "W", "net electrical power of the vehicle, all units");
        return 1;
    }
    if (index == 1) {
        snprintf(v->name, sizeof v->name, "drag_loss");
        gwb_set(v, GWB_VR_DRAG_LOSS, 'O', 0.0, "J", "quadratic-damping dissipation int sum_k b_q,k |v_k|^3 dt");
        return 1;
    }
#endif
    return 0;
}

/* Integer parameters: X(vr, name, start, description) */
#define GWB_INTEGER_TABLE(X)                                                                     \
    X(0, dof_mask, 63, "active DOFs: bit 0 surge .. bit 5 yaw (1..63)")                         \
    X(1, n_units, 1, "gyro units 0..4 (unit[1..n_units] parameters are used)")

/* Per-unit Integer parameters unit[k].gyro_model (0 FULL, 1 REDUCED, 2
 * LINEAR; default 0) and unit[k].gyro_spin_mode (0 HELD, 1 FREE; default 0). */
#define GWB_VR_INT_MODEL 10u
#define GWB_VR_INT_SPIN 20u
/* unit[k].pto_spring (0 linear, 1 sine; default 0) */
#define GWB_VR_INT_SPRING 30u
/* Boolean unit[k].pto_reactive (negative PTO damping allowed; default false) */
#define GWB_VR_BOOL_REACTIVE 10u

/* String parameters */
#define GWB_STRING_TABLE(X) \
    X(0, radiation_file, "", "CSV in resources/: order, A (order rows), B (order x 6), C (6 x order); empty: none")

#endif /* GW_BODY_VARS_H */
