/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The variables of gyrowec_gyro_wec.fmu, one table for the FMU and for the
 * program that writes its modelDescription.xml (gen_model_description.c),
 * so the two cannot disagree. Defaults: the seed paper's AUV case
 * (docs/physics.md section 7): FULL model, held spin 2400 rpm, PTO
 * k = 57.02 N m/rad, c = 40 N m s/rad, M(t) = 9434 cos(4.31 t - pi/2) N m.
 *
 * Real scalars: X(vr, name, causality, start, unit, description) with
 * causality P (parameter, fixed), I (input, continuous), O (output,
 * continuous, calculated: start unused). Value references are unique per
 * base type (FMI 2.0 section 2.2.7).
 */
#ifndef GW_FMU_VARS_H
#define GW_FMU_VARS_H

#define GW_FMU_REAL_TABLE(X)                                                                          \
    X(0, dt, P, 0.01, "s", "internal RK4 step; communication steps must be integer multiples")        \
    X(1, hull_inertia, P, 5418.0, "kg.m2", "rigid-body pitch inertia I55 (> 0)")                      \
    X(2, hull_added_inertia_inf, P, 4453.64, "kg.m2", "infinite-frequency added inertia A_inf (>= 0)") \
    X(3, hull_restoring, P, 176604.0, "N.m/rad", "hydrostatic pitch restoring G")                     \
    X(4, hull_linear_damping, P, 0.0, "N.m.s/rad", "extra viscous pitch damping b_v (>= 0)")          \
    X(5, gyro_spin_inertia, P, 3.07, "kg.m2", "flywheel inertia J about the spin axis (> 0)")         \
    X(6, gyro_transverse_inertia, P, 1.53, "kg.m2", "flywheel inertia I about a diameter (>= 0)")     \
    X(7, gyro_gimbal_inertia_x, P, 0.0, "kg.m2", "gimbal frame inertia about the precession axis")    \
    X(8, gyro_gimbal_inertia_y, P, 0.0, "kg.m2", "gimbal frame inertia about y_g")                     \
    X(9, gyro_gimbal_inertia_z, P, 0.0, "kg.m2", "gimbal frame inertia about the spin axis")          \
    X(10, gyro_spin_speed, P, 251.32741228718345, "rad/s", "spin speed (held, or initial when free)") \
    X(11, gyro_precession_limit, P, 0.0, "rad", "end stop |eps|; 0 = no end stop")                    \
    X(12, endstop_stiffness, P, 0.0, "N.m/rad", "end-stop stiffness; 0 = default I_eps (100 rad/s)^2") \
    X(13, endstop_damping, P, 0.3, "s/rad", "end-stop Hunt-Crossley damping factor (>= 0)")           \
    X(14, pto_stiffness, P, 57.02, "N.m/rad", "PTO spring k")                                          \
    X(15, pto_damping, P, 40.0, "N.m.s/rad", "PTO damping c (>= 0; negative with pto_reactive)")     \
    X(16, pto_torque_max, P, 0.0, "N.m", "PTO torque limit; 0 = unlimited")                            \
    X(17, generator_efficiency, P, 1.0, "1", "generator efficiency in (0, 1]")                         \
    X(18, motor_efficiency, P, 1.0, "1", "spin-motor efficiency in (0, 1]")                            \
    X(19, bearing_viscous, P, 0.0, "N.m.s/rad", "spin-bearing viscous friction (>= 0)")                \
    X(20, bearing_coulomb, P, 0.0, "N.m", "spin-bearing Coulomb friction (>= 0)")                      \
    X(21, coulomb_smoothing, P, 1.0, "rad/s", "Coulomb friction smoothing rate (> 0)")                 \
    X(22, wave_amplitude, P, 9434.0, "N.m", "internal excitation M = A cos(w t + phase); 0 = none")    \
    X(23, wave_omega, P, 4.31, "rad/s", "internal excitation angular frequency w")                     \
    X(24, wave_phase, P, -1.5707963267948966, "rad", "internal excitation phase")                      \
    X(25, pitch_start, P, 0.0, "rad", "initial pitch")                                                 \
    X(26, pitch_rate_start, P, 0.0, "rad/s", "initial pitch rate")                                     \
    X(27, precession_start, P, 0.0, "rad", "initial precession")                                       \
    X(28, precession_rate_start, P, 0.0, "rad/s", "initial precession rate")                           \
    X(29, pto_power_max, P, 0.0, "W", "PTO power rating |T eps'|; 0 = unlimited")                      \
    X(30, pto_limit_onset, P, 0.0, "rad", "limiting damping onset x0 (> 0); 0 = no limiting damping")  \
    X(31, pto_limit_inv_span, P, 0.0, "1/rad", "limiting damping 1/(L - x0), L the allowed |eps| (>= 0)") \
    X(32, pto_limit_gain, P, 0.0, "1", "limiting damping gain g_L: c(eps) = c (1 + g_L u^3) (>= 0)")   \
    X(33, hull_quadratic_damping, P, 0.0, "N.m.s2/rad2", "quadratic (drag) pitch damping b_q: moment -b_q |delta'| delta' (>= 0)") \
    X(50, excitation_moment, I, 0.0, "N.m", "external excitation moment on the hull (held over a step)") \
    X(51, pto_torque_command, I, 0.0, "N.m", "commanded PTO torque, added to the PTO law")             \
    X(60, pitch, O, 0.0, "rad", "hull pitch delta")                                                    \
    X(61, pitch_rate, O, 0.0, "rad/s", "hull pitch rate")                                              \
    X(62, precession, O, 0.0, "rad", "gimbal precession eps")                                          \
    X(63, precession_rate, O, 0.0, "rad/s", "gimbal precession rate")                                  \
    X(64, pto_power, O, 0.0, "W", "PTO shaft power -T eps' (absorbed > 0)")                            \
    X(65, pto_energy, O, 0.0, "J", "PTO energy absorbed since the start")                              \
    X(66, motor_torque, O, 0.0, "N.m", "spin-motor torque (held spin)")                                \
    X(67, pto_torque, O, 0.0, "N.m", "PTO torque on the precession axis (law + command)")              \
    X(68, total_excitation_moment, O, 0.0, "N.m", "internal wave + external excitation moment")        \
    X(69, spin_speed, O, 0.0, "rad/s", "flywheel spin speed relative to the gimbal")                   \
    X(70, drag_loss, O, 0.0, "J", "energy dissipated by the quadratic damping since the start, int b_q |delta'|^3 dt")

/* Integer parameters: X(vr, name, start, description) */
#define GW_FMU_INTEGER_TABLE(X)                                                                        \
    X(0, radiation_order, 4, "radiation state-space order 0..16 (radiation_A/B/C; ignored with radiation_file)") \
    X(1, gyro_model, 0, "0 FULL, 1 REDUCED, 2 LINEAR")                                                 \
    X(2, gyro_spin_mode, 0, "0 HELD (motor), 1 FREE")                                                  \
    X(3, pto_spring, 0, "PTO spring term: 0 linear -k eps, 1 sine -k sin(eps)")

/* Boolean parameters: X(vr, name, start, description) */
#define GW_FMU_BOOLEAN_TABLE(X)                                                                        \
    X(0, with_gyro, 1, "fit the gyro (false: the hull alone)")                                         \
    X(1, pto_reactive, 0, "allow negative PTO damping (reactive control: power fed into the gimbal)")

/* String parameters: X(vr, name, start, description) */
#define GW_FMU_STRING_TABLE(X) \
    X(0, radiation_file, "", "CSV in the FMU's resources/ with the radiation state space; empty: radiation_A/B/C")

/* Radiation coefficients: Real parameters radiation_A[i,j], radiation_B[i],
 * radiation_C[i] (1-based, i, j <= GW_FMU_RAD_MAX) at these references. */
#define GW_FMU_RAD_MAX 16
#define GW_FMU_VR_RAD_A 1000u /* + 16 (i-1) + (j-1) */
#define GW_FMU_VR_RAD_B 1300u /* + (i-1) */
#define GW_FMU_VR_RAD_C 1400u /* + (i-1) */

/* The paper's Eq. 19 kernel as the order-4 modal realisation that
 * gw_radfit_state_space() produces (tests/support/gw_paper.h). */
static const double gw_fmu_paper_a[16] = {-4.4718779429949223, 0, 0, 0,
                                          0, -1.2864733333907805, 2.3043134828729279, 0,
                                          0, -2.3043134828729279, -1.2864733333907805, 0,
                                          0, 0, 0, -1.1108753902235173};
static const double gw_fmu_paper_b[4] = {251.49384706740949, 201.4708209797364, 0, 33.733437847208037};
static const double gw_fmu_paper_c[4] = {251.49384706740949, 8.0398228803009584, 201.31033990906278,
                                         -33.733437847208037};

#endif /* GW_FMU_VARS_H */
