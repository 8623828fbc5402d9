# SPDX-License-Identifier: BSD-3-Clause
"""The ONE place where gyrowec's C structs are mirrored for ctypes.

Every layout here is checked at import against gw_struct_size() of the
loaded library (_lib.check_layouts): a struct changed in the C headers
(e.g. the v0.2 ABI rule adding ``size_t struct_size`` first to the output
structs gw_sim_state, gw_sim_energy, gw_radfit_quality) makes the import
fail with the struct's name until its field list is updated here, and only
here. Output structs whose first field is ``struct_size`` get it set by
``_lib.out_struct()`` before the library fills them.

Array lengths are not copied from the headers: GW_MAX_RAD_ORDER comes from
gw_max_rad_order() of the loaded library. The enum values below are
compared with the C headers by tests/test_constants.py.
"""
import ctypes as C

# ---- enum values (checked against the headers by tests/test_constants.py) ----
GW_GYRO_FULL, GW_GYRO_REDUCED, GW_GYRO_LINEAR = 0, 1, 2
GW_SPIN_HELD, GW_SPIN_FREE = 0, 1
GW_SPECTRUM_PM, GW_SPECTRUM_JONSWAP = 0, 1
GW_AINF_AUTO, GW_AINF_KNOWN, GW_AINF_ESTIMATE = 0, 1, 2

# gw_struct_id (sim_io.h)
STRUCT_IDS = {
    "gw_hull_params": 0,
    "gw_radiation": 1,
    "gw_gyro_params": 2,
    "gw_pto_params": 3,
    "gw_wave_component": 4,
    "gw_wave": 5,
    "gw_sim_params": 6,
    "gw_sim_state": 7,
    "gw_sim_energy": 8,
    "gw_sim_loss_params": 9,
    "gw_sim_power": 10,
    "gw_control_params": 11,
    "gw_hydro_load_params": 12,
    "gw_radfit_params": 13,
    "gw_radfit_quality": 14,
    "gw_sea_params": 15,
}

LOG_FN = C.CFUNCTYPE(None, C.c_void_p, C.c_int, C.c_char_p)  # gw_log_fn


def build(max_rad_order, real=C.c_double):
    """Returns {name: ctypes.Structure subclass} for the library's
    GW_MAX_RAD_ORDER and gw_real."""
    R = real
    M = max_rad_order
    z = C.c_size_t

    def make(name, fields):
        return type(name, (C.Structure,), {"_fields_": fields})

    L = {}
    L["gw_radiation"] = make("gw_radiation", [("order", z), ("a", R * (M * M)), ("b", R * M), ("c", R * M)])
    L["gw_hull_params"] = make("gw_hull_params", [
        ("struct_size", z), ("inertia", R), ("a_inf", R), ("restoring", R), ("linear_damping", R),
        ("radiation", L["gw_radiation"])])
    L["gw_gyro_params"] = make("gw_gyro_params", [
        ("struct_size", z), ("spin_inertia", R), ("transverse_inertia", R), ("gimbal_inertia", R * 3),
        ("spin_speed", R), ("spin_mode", C.c_int), ("model", C.c_int), ("precession_limit", R)])
    L["gw_pto_params"] = make("gw_pto_params", [
        ("struct_size", z), ("stiffness", R), ("damping", R), ("torque_max", R)])
    L["gw_wave_component"] = make("gw_wave_component", [("amplitude", R), ("omega", R), ("phase", R)])
    L["gw_wave"] = make("gw_wave", [("n", z), ("components", C.POINTER(L["gw_wave_component"]))])
    L["gw_sim_params"] = make("gw_sim_params", [
        ("struct_size", z), ("dt", R), ("pitch0", R), ("pitch_rate0", R), ("precession0", R),
        ("precession_rate0", R)])
    L["gw_sim_state"] = make("gw_sim_state", [("struct_size", z)] + [(n, R) for n in (
        "t", "pitch", "pitch_rate", "precession", "precession_rate", "spin_speed", "excitation_moment",
        "radiation_moment", "gyro_moment", "pto_torque", "pto_power", "pto_damping_power", "motor_torque")])
    L["gw_sim_energy"] = make("gw_sim_energy", [("struct_size", z)] + [(n, R) for n in (
        "excitation_work", "pto_energy", "radiated_energy", "damping_loss", "motor_work", "mechanical_energy",
        "drag_loss")])
    L["gw_sim_loss_params"] = make("gw_sim_loss_params", [("struct_size", z)] + [(n, R) for n in (
        "generator_efficiency", "motor_efficiency", "bearing_viscous", "bearing_coulomb", "coulomb_smoothing")])
    L["gw_hydro_load_params"] = make("gw_hydro_load_params", [
        ("struct_size", z), ("dof_i", C.c_int), ("dof_j", C.c_int), ("body", C.c_int), ("rho", C.c_double),
        ("g", C.c_double), ("heading", C.c_double), ("log", LOG_FN), ("log_user", C.c_void_p)])
    L["gw_radfit_params"] = make("gw_radfit_params", [
        ("struct_size", z), ("order_min", C.c_int), ("order_max", C.c_int), ("r2_min", C.c_double),
        ("iterations", C.c_int), ("omega_min", C.c_double), ("omega_max", C.c_double),
        ("ainf_mode", C.c_int), ("enforce_stability", C.c_int), ("enforce_passivity", C.c_int),
        ("log", LOG_FN), ("log_user", C.c_void_p)])
    L["gw_radfit_quality"] = make("gw_radfit_quality", [
        ("struct_size", z), ("r2_added_mass", C.c_double), ("r2_damping", C.c_double), ("max_pole_real", C.c_double),
        ("passivity_margin", C.c_double), ("iterations", C.c_int), ("points_used", z),
        ("omega_min", C.c_double), ("omega_max", C.c_double)])
    L["gw_sea_params"] = make("gw_sea_params", [
        ("struct_size", z), ("spectrum", C.c_int), ("hs", C.c_double), ("tp", C.c_double),
        ("gamma", C.c_double), ("components", z), ("omega_min", C.c_double), ("omega_max", C.c_double),
        ("seed", C.c_ulonglong)])
    P = C.c_void_p
    dp = C.POINTER(C.c_double)
    L["gw_pto_law"] = make("gw_pto_law", [
        ("struct_size", z), ("spring", C.c_int), ("reactive", C.c_int)] + [(n, R) for n in (
            "stiffness", "damping", "torque_max", "power_max", "limit_onset", "limit_inv_span", "limit_gain",
            "limit_angle")])
    L["gw_radiation_mimo"] = make("gw_radiation_mimo", [
        ("struct_size", z), ("order", z), ("a", dp), ("b", dp), ("c", dp)])
    L["gw_body_params"] = make("gw_body_params", [
        ("struct_size", z), ("dof_mask", C.c_uint), ("mass", R * 36), ("a_inf", R * 36), ("restoring", R * 36),
        ("damping", R * 36), ("radiation", C.POINTER(L["gw_radiation_mimo"]))])
    L["gw_unit_params"] = make("gw_unit_params", [
        ("struct_size", z), ("gyro", C.POINTER(L["gw_gyro_params"])), ("pto", C.POINTER(L["gw_pto_params"])),
        ("mount", R * 9)])
    L["gw_body_wave"] = make("gw_body_wave", [("struct_size", z), ("n", z), ("omega", dp), ("amplitude", dp),
                                              ("phase", dp)])
    L["gw_body_state"] = make("gw_body_state", [("struct_size", z), ("t", R), ("x", R * 6), ("v", R * 6)])
    L["gw_unit_state"] = make("gw_unit_state", [("struct_size", z)] + [(n, R) for n in (
        "precession", "precession_rate", "spin_rate", "pto_torque", "pto_power", "motor_torque")] + [
        ("moment_on_hull", R * 3)])
    L["gw_body_energy"] = make("gw_body_energy", [("struct_size", z)] + [(n, R) for n in BODY_ENERGY_FIELDS])
    L["gw_sim_power"] = make("gw_sim_power", [("struct_size", z)] + [(n, R) for n in SIM_POWER_FIELDS])
    L["gw_body_linear_result"] = make("gw_body_linear_result", [
        ("struct_size", z), ("x_re", C.c_double * 6), ("x_im", C.c_double * 6),
        ("precession_re", C.c_double * MAX_UNITS), ("precession_im", C.c_double * MAX_UNITS),
        ("unit_power", C.c_double * MAX_UNITS), ("mean_power", C.c_double)])
    L["gw_linear_stability_result"] = make("gw_linear_stability_result", [
        ("struct_size", z), ("verdict", C.c_int), ("max_real", C.c_double), ("max_real_imag", C.c_double),
        ("order", z), ("n_unstable", z), ("tolerance", C.c_double)])
    L["gw_control_params"] = make("gw_control_params", [
        ("struct_size", z), ("mode", C.c_int)] + [(n, R) for n in (
            "stiffness", "damping", "torque_max", "power_max", "precession_limit", "limit_onset", "limit_gain")] + [
        ("source", C.c_int), ("omega_init", R), ("omega_min", R), ("omega_max", R), ("half_periods", z),
        ("hysteresis", R), ("rms_time", R), ("frequency_time", R), ("amplitude_time", R), ("damping_scale", R),
        ("describing_function", C.c_int), ("df_min", R), ("impedance_band", R), ("reactive_scale", R)])
    d, u, i = C.c_double, C.c_uint, C.c_int
    L["gw_design_params"] = make("gw_design_params", [
        ("struct_size", z), ("hull", C.POINTER(L["gw_hull_params"])), ("gyro", C.POINTER(L["gw_gyro_params"])),
        ("scatter", P), ("sea_kind", i), ("spectrum", i), ("gamma", d), ("rao", P), ("excitation_flat", d),
        ("components", z), ("band_low", d), ("band_high", d), ("seed", C.c_ulonglong),
        ("inertia_min", d), ("inertia_max", d), ("speed_min", d), ("speed_max", d), ("rim_radius", d),
        ("rim_speed_max", d), ("transverse_ratio", d), ("pto_mode", i), ("stiffness_min", d), ("stiffness_max", d),
        ("damping_min", d), ("damping_max", d),
        ("precession_limit", d), ("torque_max", d), ("power_max", d), ("motor_power_max", d),
        ("generator_efficiency", d), ("motor_efficiency", d), ("peak_factor", d), ("min_decay_rate", d),
        ("describing_function", i), ("global_evals", u), ("local_evals", u), ("xtol_rel", d), ("refine", i),
        ("refine_evals", u), ("dt", d), ("duration", d), ("window", d), ("threads", u), ("shard_index", z),
        ("shard_count", z), ("combine", P), ("combine_user", P), ("log", LOG_FN), ("log_user", P),
        ("progress", P), ("progress_user", P),
        ("setting_min", d), ("setting_max", d), ("limit_onset", d), ("limit_gain", d), ("power_saturates", i),
        ("body", C.POINTER(L["gw_body_params"])), ("n_units", z), ("mounts", C.POINTER(R)), ("rao_n", z),
        ("rao_omega", dp), ("rao_re", dp), ("rao_im", dp),
        ("quadratic_damping", d), ("body_quadratic_damping", d * 6)])
    L["gw_design_result"] = make("gw_design_result", [("struct_size", z)] + [(n, d) for n in (
        "spin_inertia", "spin_speed", "transverse_inertia", "stiffness", "damping", "mean_net_power", "aep_kwh",
        "mean_absorbed_power", "mean_net_power_linear", "linear_optimum_power", "capture_width", "mean_flux",
        "max_precession")] + [("active", u), ("refined", i), ("max_real_eig", d), ("evaluations_linear", z),
        ("evaluations_time", z), ("setting", d), ("max_energy_residual", d)])
    L["gw_design_sea"] = make("gw_design_sea", [("struct_size", z)] + [(n, d) for n in (
        "hs", "tp", "probability", "stiffness", "damping", "absorbed_power", "net_power", "net_power_linear",
        "flux", "capture_width", "precession", "peak_torque", "peak_power", "motor_peak_power")] + [
        ("status", i), ("setting", d), ("energy_residual", d)])
    L["gw_step_stats"] = make("gw_step_stats", [("struct_size", z)] + [(n, C.c_uint64) for n in STEP_STATS_FIELDS])
    L["gw_radfit_causality_report"] = make("gw_radfit_causality_report", [("struct_size", z)] + [
        (n, d) for n in CAUSALITY_FIELDS] + [("points", z)])
    return L


BODY_ENERGY_FIELDS = ("excitation_work", "external_work", "pto_energy", "radiated_energy", "damping_loss",
                      "restoring_work", "motor_work", "endstop_loss", "friction_loss", "mechanical_energy", "drag_loss")
SIM_POWER_FIELDS = ("pto_power", "generator_power", "motor_power", "motor_electrical_power", "friction_torque",
                    "friction_power", "net_electrical_power", "pto_energy", "generator_energy", "motor_work",
                    "motor_electrical_energy", "friction_loss", "net_electrical_energy")
STEP_STATS_FIELDS = ("steps", "substeps", "max_substeps_in_step", "resubstepped_damping", "resubstepped_stop",
                     "resubstepped_saturation", "rk4_steps", "rhs_evaluations", "max_rhs_in_step")
CAUSALITY_FIELDS = ("residual_max", "omega_at_max", "residual_rms", "scale", "a_inf", "tail_c1", "tail_b",
                    "omega_min", "omega_max")  # gw_radfit_causality_report (radfit.h), then size_t points
MAX_UNITS = 4  # GW_MAX_UNITS (checked against body.h by tests/test_constants.py)
GW_PTO_SPRING_LINEAR, GW_PTO_SPRING_SINE = 0, 1
GW_CONTROL_FIXED, GW_CONTROL_TRACKING = 0, 1
GW_CONTROL_SOURCE_PITCH_RATE, GW_CONTROL_SOURCE_PRECESSION_RATE = 0, 1
GW_DESIGN_PERIOD_TP, GW_DESIGN_PERIOD_TE = 0, 1
GW_DESIGN_SEA_SPECTRUM, GW_DESIGN_SEA_REGULAR = 0, 1
GW_DESIGN_PTO_ONE, GW_DESIGN_PTO_SCHEDULE = 0, 1
GW_DESIGN_STAGE_LINEAR, GW_DESIGN_STAGE_TIME_DOMAIN = 1, 2
GW_BODY_CHANNEL_COUNT = 20
# input structs whose init sets struct_size = sizeof: checked at import against that
INIT_CHECKED = ("gw_pto_law", "gw_body_params", "gw_unit_params", "gw_design_params", "gw_control_params")
# output structs that cannot be checked at import (no init, no gw_struct_id): checked
# against sizeof() printed by tests/layouts.c (python_unittest)
OUTPUT_ONLY = ("gw_radiation_mimo", "gw_body_wave", "gw_body_state", "gw_unit_state", "gw_body_energy",
               "gw_body_linear_result", "gw_linear_stability_result", "gw_design_result", "gw_design_sea",
               "gw_step_stats", "gw_radfit_causality_report")


# Structs whose layout is checked at import (the ones this package passes to
# or reads from the library).
CHECKED = ("gw_radiation", "gw_hull_params", "gw_gyro_params", "gw_pto_params", "gw_wave_component",
           "gw_wave", "gw_sim_params", "gw_sim_state", "gw_sim_energy", "gw_sim_loss_params",
           "gw_hydro_load_params", "gw_radfit_params", "gw_radfit_quality", "gw_sea_params", "gw_sim_power",
           "gw_control_params")
