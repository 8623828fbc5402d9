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
    return L


# Structs whose layout is checked at import (the ones this package passes to
# or reads from the library).
CHECKED = ("gw_radiation", "gw_hull_params", "gw_gyro_params", "gw_pto_params", "gw_wave_component",
           "gw_wave", "gw_sim_params", "gw_sim_state", "gw_sim_energy", "gw_sim_loss_params",
           "gw_hydro_load_params", "gw_radfit_params", "gw_radfit_quality", "gw_sea_params")
