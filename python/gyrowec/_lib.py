# SPDX-License-Identifier: BSD-3-Clause
"""Loading libgyrowec, the function prototypes, layout checks and errors.

Library discovery, first match wins:
  1. the environment variable GYROWEC_LIBRARY (or GYROWEC_LIB): path of libgyrowec.so;
  2. a library bundled into the package (libgyrowec.so next to this file:
     a wheel built with GYROWEC_BUNDLE_LIBRARY, see setup.py);
  3. the installed layout: _install.py written by ``cmake --install`` next
     to this file names the library relative to the package;
  4. a build tree: GYROWEC_BUILD_DIR/libgyrowec.so;
  5. pkg-config's libdir of gyrowec (an installed prefix, PKG_CONFIG_PATH honoured);
  6. ctypes.util.find_library("gyrowec") (the system's search path).
"""
import ctypes as C
import ctypes.util
import operator
import os
import subprocess

from . import _layouts


class Error(ValueError):
    """A gyrowec call failed, or the package refused an argument before
    calling: .status is the gw_status name ("GW_EINVAL"), .code its value,
    .function the C function (or the Python call), .log the messages the
    library logged during the call (list of str); the message carries the
    reason and the log lines. A subclass of ValueError (bad arguments are
    the common cause); wrong argument types raise TypeError instead."""

    def __init__(self, function, code, log=None, detail=None):
        self.function = function
        self.code = int(code)
        self.status = status_name(code) if _dll is not None else str(code)
        self.log = list(log or [])
        msg = "%s: %s (%s)" % (function, self.status, strerror(code) if _dll is not None else "")
        if detail:
            msg += ": " + detail
        if self.log:
            msg += "\n  log: " + "\n  log: ".join(self.log)
        super().__init__(msg)


_dll = None


def _pkg_config_libdir():
    try:
        r = subprocess.run(["pkg-config", "--variable=libdir", "gyrowec"], capture_output=True, text=True,
                           timeout=20)
    except (OSError, subprocess.SubprocessError):
        return None
    d = r.stdout.strip() if r.returncode == 0 else ""
    return d or None


def _candidates():
    env = os.environ.get("GYROWEC_LIBRARY") or os.environ.get("GYROWEC_LIB")
    if env:
        yield env
        return
    here = os.path.dirname(os.path.abspath(__file__))
    bundled = os.path.join(here, "libgyrowec.so")
    if os.path.exists(bundled):
        yield bundled
    try:
        from . import _install  # written by cmake --install
        yield os.path.normpath(os.path.join(here, _install.LIBRARY))
    except ImportError:
        pass
    bdir = os.environ.get("GYROWEC_BUILD_DIR")
    if bdir:
        yield os.path.join(bdir, "libgyrowec.so")
    libdir = _pkg_config_libdir()
    if libdir:
        for name in ("libgyrowec.so", "libgyrowec.so.0"):
            if os.path.exists(os.path.join(libdir, name)):
                yield os.path.join(libdir, name)
                break
    found = ctypes.util.find_library("gyrowec")
    if found:
        yield found


def _load():
    errors = []
    for path in _candidates():
        try:
            return C.CDLL(path), path
        except OSError as e:
            errors.append("%s: %s" % (path, e))
    raise ImportError("gyrowec: libgyrowec not found (set GYROWEC_LIBRARY to its path, or GYROWEC_BUILD_DIR "
                      "to a build tree); tried: " + ("; ".join(errors) or "nothing"))


_dll, LIBRARY_PATH = _load()

# ---- prototypes -----------------------------------------------------------
_z = C.c_size_t
_d = C.c_double
_pd = C.POINTER(C.c_double)
_vp = C.c_void_p
_i = C.c_int

_dll.gw_strerror.restype = C.c_char_p
_dll.gw_strerror.argtypes = [_i]
_dll.gw_status_name.restype = C.c_char_p
_dll.gw_status_name.argtypes = [_i]


def status_name(code):
    return _dll.gw_status_name(int(code)).decode()


def strerror(code):
    return _dll.gw_strerror(int(code)).decode()


for _name, _res, _args in (
        ("gw_version_string", C.c_char_p, []),
        ("gw_version_number", C.c_uint, []),
        ("gw_real_size", _z, []),
        ("gw_max_rad_order", _z, []),
        ("gw_status_count", _i, []),
        ("gw_sim_channel_count", _i, []),
        ("gw_sim_channel_name", C.c_char_p, [_i, C.POINTER(C.c_char_p)]),
        ("gw_struct_size", _i, [_i, C.POINTER(_z)])):
    getattr(_dll, _name).restype = _res
    getattr(_dll, _name).argtypes = _args

if _dll.gw_real_size() != C.sizeof(C.c_double):
    raise ImportError("gyrowec: %s is a float build (gw_real of %d bytes); the Python package needs libgyrowec "
                      "(double)" % (LIBRARY_PATH, _dll.gw_real_size()))

MAX_RAD_ORDER = int(_dll.gw_max_rad_order())
S = _layouts.build(MAX_RAD_ORDER)


def check_layouts():
    """Compares every mirrored struct with gw_struct_size(); raises ImportError naming the first mismatch."""
    for name in _layouts.CHECKED:
        n = _z(0)
        st = _dll.gw_struct_size(_layouts.STRUCT_IDS[name], C.byref(n))
        if st != 0:
            raise ImportError("gyrowec: gw_struct_size(%s) failed: %s" % (name, status_name(st)))
        if n.value != C.sizeof(S[name]):
            raise ImportError("gyrowec: struct %s is %d bytes in %s but %d in python/gyrowec/_layouts.py: "
                              "update its fields there" % (name, n.value, LIBRARY_PATH, C.sizeof(S[name])))



def check_init_layouts():
    """Input structs without a gw_struct_id: their init sets struct_size = sizeof (C)."""
    for name in _layouts.INIT_CHECKED:
        buf = (C.c_char * 65536)()
        if name == "gw_design_params":  # grown in v0.3: the sized init (refuses a size it does not know)
            st = _dll.gw_design_params_init_sized(buf, C.c_size_t(C.sizeof(S[name])))
        else:
            st = getattr(_dll, name + "_init")(buf)
        if st != 0:
            raise ImportError("gyrowec: %s_init failed: %s" % (name, status_name(st)))
        n = C.c_size_t.from_buffer(buf).value
        if n != C.sizeof(S[name]):
            raise ImportError("gyrowec: struct %s is %d bytes in %s but %d in python/gyrowec/_layouts.py: "
                              "update its fields there" % (name, n, LIBRARY_PATH, C.sizeof(S[name])))


for _name in _layouts.INIT_CHECKED:
    getattr(_dll, _name + "_init").restype = C.c_int
    getattr(_dll, _name + "_init").argtypes = [C.c_void_p]
_dll.gw_design_params_init_sized.restype = C.c_int
_dll.gw_design_params_init_sized.argtypes = [C.c_void_p, C.c_size_t]
check_layouts()
check_init_layouts()

CHANNELS = []
CHANNEL_UNITS = {}
for _k in range(_dll.gw_sim_channel_count()):
    _u = C.c_char_p()
    _n = _dll.gw_sim_channel_name(_k, C.byref(_u)).decode()
    CHANNELS.append(_n)
    CHANNEL_UNITS[_n] = _u.value.decode()
STATUS_NAMES = {-k: status_name(-k) for k in range(_dll.gw_status_count())}

P = C.POINTER
_proto = {
    # hydro
    "gw_hydro_load_params_init": (_i, [P(S["gw_hydro_load_params"])]),
    "gw_hydro_load": (_i, [C.c_char_p, P(S["gw_hydro_load_params"]), P(_vp)]),
    "gw_hydro_create": (_i, [_z, _pd, _pd, _pd, P(_vp)]),
    "gw_hydro_set_ainf": (_i, [_vp, _d]),
    "gw_hydro_set_restoring": (_i, [_vp, _d]),
    "gw_hydro_set_excitation": (_i, [_vp, _pd, _pd]),
    "gw_hydro_size": (_z, [_vp]),
    "gw_hydro_get": (_i, [_vp, _z, _pd, _pd, _pd]),
    "gw_hydro_ainf": (_i, [_vp, _pd]),
    "gw_hydro_restoring": (_i, [_vp, _pd]),
    "gw_hydro_has_excitation": (_i, [_vp]),
    "gw_hydro_get_excitation": (_i, [_vp, _z, _pd, _pd]),
    "gw_hydro_source_format": (C.c_char_p, [_vp]),
    "gw_hydro_free": (None, [_vp]),
    "gw_hydro_excitation_heading": (_i, [_vp, _pd]),
    # bem (whole files, bulk getters)
    "gw_bem_load": (_i, [C.c_char_p, P(S["gw_hydro_load_params"]), P(_vp)]),
    "gw_bem_bodies": (_z, [_vp]),
    "gw_bem_frequencies": (_z, [_vp]),
    "gw_bem_headings": (_z, [_vp]),
    "gw_bem_get_omega": (_i, [_vp, _pd]),
    "gw_bem_get_heading": (_i, [_vp, _z, _pd]),
    "gw_bem_get_radiation": (_i, [_vp, _z, _z, _pd, _pd]),
    "gw_bem_get_ainf": (_i, [_vp, _z, _z, _pd]),
    "gw_bem_get_restoring": (_i, [_vp, _z, _pd]),
    "gw_bem_get_excitation": (_i, [_vp, _z, _z, _pd, _pd]),
    "gw_bem_get_fluid": (_i, [_vp, _pd, _pd, _pd]),
    "gw_bem_pair": (_i, [_vp, _z, _i, _i, _d, P(_vp)]),
    "gw_bem_free": (None, [_vp]),
    # radfit
    "gw_radfit_params_init": (_i, [P(S["gw_radfit_params"])]),
    "gw_radfit_identify": (_i, [_vp, P(S["gw_radfit_params"]), P(_vp)]),
    "gw_radfit_from_tf": (_i, [_z, _pd, _pd, _d, P(_vp)]),
    "gw_radfit_order": (_z, [_vp]),
    "gw_radfit_tf": (_i, [_vp, _pd, _pd]),
    "gw_radfit_ainf": (_d, [_vp]),
    "gw_radfit_poles": (_i, [_vp, _pd, _pd]),
    "gw_radfit_kernel": (_i, [_vp, _d, _pd, _pd]),
    "gw_radfit_eval": (_i, [_vp, _d, _pd, _pd]),
    "gw_radfit_get_quality": (_i, [_vp, P(S["gw_radfit_quality"])]),
    "gw_radfit_state_space": (_i, [_vp, P(S["gw_radiation"])]),
    "gw_radfit_free": (None, [_vp]),
    "gw_radiation_kernel": (_i, [P(S["gw_radiation"]), _d, _pd, _pd]),
    "gw_radfit_causality": (_i, [_vp, _d, _d, P(S["gw_radfit_causality_report"]), _z, _pd]),
    # sea
    "gw_sea_params_init": (_i, [P(S["gw_sea_params"])]),
    "gw_sea_params_check": (_i, [P(S["gw_sea_params"])]),
    "gw_sea_spectrum": (_i, [P(S["gw_sea_params"]), _d, _pd]),
    "gw_sea_energy_period": (_i, [P(S["gw_sea_params"]), _pd]),
    "gw_sea_energy_flux": (_i, [P(S["gw_sea_params"]), _d, _d, _pd]),
    "gw_sea_band": (_i, [P(S["gw_sea_params"]), _pd, _pd]),
    "gw_sea_wave": (_i, [P(S["gw_sea_params"]), _vp, P(S["gw_wave_component"]), _z, P(S["gw_wave"])]),
    # runtime parameters
    "gw_hull_params_init": (_i, [P(S["gw_hull_params"])]),
    "gw_gyro_params_init": (_i, [P(S["gw_gyro_params"])]),
    "gw_pto_params_init": (_i, [P(S["gw_pto_params"])]),
    "gw_pto_resonant_stiffness": (_i, [P(S["gw_gyro_params"]), _d, _pd]),
    "gw_sim_params_init": (_i, [P(S["gw_sim_params"])]),
    "gw_sim_loss_params_init": (_i, [P(S["gw_sim_loss_params"])]),
    # simulator
    "gw_sim_create": (_i, [P(S["gw_sim_params"]), P(S["gw_hull_params"]), P(S["gw_gyro_params"]),
                           P(S["gw_pto_params"]), P(S["gw_wave"]), P(_vp)]),
    "gw_sim_free": (None, [_vp]),
    "gw_sim_step": (_i, [_vp, _z]),
    "gw_sim_set_moment": (_i, [_vp, _d]),
    "gw_sim_set_pto_torque": (_i, [_vp, _d]),
    "gw_sim_set_pto": (_i, [_vp, P(S["gw_pto_params"])]),
    "gw_sim_set_losses": (_i, [_vp, P(S["gw_sim_loss_params"])]),
    "gw_sim_reset": (_i, [_vp]),
    "gw_sim_get_state": (_i, [_vp, P(S["gw_sim_state"])]),
    "gw_sim_get_energy": (_i, [_vp, P(S["gw_sim_energy"])]),
    "gw_sim_sample": (_i, [_vp, C.c_ulong, _pd]),
    "gw_sim_run": (_i, [_vp, _z, _z, C.c_ulong, _pd, _z, P(_z)]),
    "gw_sim_state_size": (_i, [_vp, P(_z)]),
    "gw_sim_save_state": (_i, [_vp, _vp, _z]),
    "gw_sim_restore_state": (_i, [_vp, _vp, _z]),
    "gw_sim_set_pto_law": (_i, [_vp, P(S["gw_pto_law"])]),
    "gw_sim_get_pto_law": (_i, [_vp, P(S["gw_pto_law"])]),
    "gw_sim_get_power": (_i, [_vp, P(S["gw_sim_power"])]),
    "gw_sim_set_endstop": (_i, [_vp, _d, _d]),
    "gw_sim_get_endstop": (_i, [_vp, _pd, _pd, _pd, _pd]),
    "gw_sim_set_controller": (_i, [_vp, _vp]),
    "gw_sim_loss_params_check": (_i, [P(S["gw_sim_loss_params"])]),
    # pto law
    "gw_pto_law_check": (_i, [P(S["gw_pto_law"])]),
    "gw_pto_law_torque": (_i, [P(S["gw_pto_law"]), _d, _d, _pd, _pd]),
    "gw_pto_params_check": (_i, [P(S["gw_pto_params"])]),
    "gw_gyro_params_check": (_i, [P(S["gw_gyro_params"])]),
    # controller
    "gw_control_params_check": (_i, [P(S["gw_control_params"])]),
    "gw_control_create": (_i, [P(S["gw_control_params"]), P(S["gw_hull_params"]), P(S["gw_gyro_params"]),
                               P(_vp)]),
    "gw_control_free": (None, [_vp]),
    "gw_body_sim_set_controller": (_i, [_vp, _z, _vp]),
    # six-DOF body
    "gw_body_params_check": (_i, [P(S["gw_body_params"])]),
    "gw_unit_params_check": (_i, [P(S["gw_unit_params"])]),
    "gw_body_sim_create": (_i, [P(S["gw_sim_params"]), P(S["gw_body_params"]), P(S["gw_unit_params"]), _z,
                                P(S["gw_body_wave"]), P(_vp)]),
    "gw_body_sim_free": (None, [_vp]),
    "gw_body_sim_set_state": (_i, [_vp, _pd, _pd]),
    "gw_body_sim_set_unit_state": (_i, [_vp, _z, _d, _d]),
    "gw_body_sim_set_pto_law": (_i, [_vp, _z, P(S["gw_pto_law"])]),
    "gw_body_sim_get_pto_law": (_i, [_vp, _z, P(S["gw_pto_law"])]),
    "gw_body_sim_step": (_i, [_vp, _z]),
    "gw_body_sim_set_force": (_i, [_vp, _pd]),
    "gw_body_sim_reset": (_i, [_vp]),
    "gw_body_sim_get_state": (_i, [_vp, P(S["gw_body_state"])]),
    "gw_body_sim_get_unit": (_i, [_vp, _z, P(S["gw_unit_state"])]),
    "gw_body_sim_get_energy": (_i, [_vp, P(S["gw_body_energy"])]),
    "gw_body_sim_row_width": (_i, [_vp, C.c_ulong, P(_z)]),
    "gw_body_sim_sample": (_i, [_vp, C.c_ulong, _pd]),
    "gw_body_sim_run": (_i, [_vp, _z, _z, C.c_ulong, _pd, _z, P(_z)]),
    "gw_body_sim_state_size": (_i, [_vp, P(_z)]),
    "gw_body_sim_save_state": (_i, [_vp, _vp, _z]),
    "gw_body_sim_restore_state": (_i, [_vp, _vp, _z]),
    # six-DOF analyses
    "gw_body_linear_response": (_i, [P(S["gw_body_params"]), P(S["gw_unit_params"]), _z, _d, _pd, _pd,
                                     P(S["gw_body_linear_result"])]),
    "gw_body_linear_sea_power": (_i, [P(S["gw_body_params"]), P(S["gw_unit_params"]), _z, P(S["gw_body_wave"]),
                                      _pd, _pd]),
    "gw_body_linear_eigenvalues": (_i, [P(S["gw_body_params"]), P(S["gw_unit_params"]), _z, _pd, _pd, _z,
                                        P(_z)]),
    "gw_body_linear_stability": (_i, [P(S["gw_body_params"]), P(S["gw_unit_params"]), _z,
                                      P(S["gw_linear_stability_result"])]),
    "gw_body_sea_wave": (_i, [P(S["gw_sea_params"]), _z, _pd, _pd, _pd, _pd, _pd, _pd, _z,
                              P(S["gw_body_wave"])]),
    # MIMO radiation
    "gw_radfit_identify_body": (_i, [_vp, _z, C.c_uint, P(S["gw_radfit_params"]), P(_vp)]),
    "gw_radfit_mimo_radiation": (_i, [_vp, P(S["gw_radiation_mimo"])]),
    "gw_radfit_mimo_eval": (_i, [_vp, _d, _pd, _pd]),
    "gw_radfit_mimo_pair_quality": (_i, [_vp, _i, _i, P(S["gw_radfit_quality"])]),
    "gw_radfit_mimo_margin": (_i, [_vp, _pd]),
    "gw_radfit_mimo_ainf": (_i, [_vp, _pd]),
    "gw_radfit_mimo_free": (None, [_vp]),
    # site design
    "gw_design_scatter_create": (_i, [_z, _pd, _pd, _pd, _i, _layouts.LOG_FN, _vp, P(_vp)]),
    "gw_design_scatter_load": (_i, [C.c_char_p, _layouts.LOG_FN, _vp, P(_vp)]),
    "gw_design_scatter_size": (_z, [_vp]),
    "gw_design_scatter_get": (_i, [_vp, _z, _pd, _pd, _pd]),
    "gw_design_scatter_period": (_i, [_vp]),
    "gw_design_scatter_free": (None, [_vp]),
    "gw_design_evaluate": (_i, [P(S["gw_design_params"]), _d, _d, _z, _pd, _pd, _i, P(S["gw_design_result"]),
                                P(S["gw_design_sea"]), _z]),
    "gw_design_optimize": (_i, [P(S["gw_design_params"]), P(S["gw_design_result"]), P(S["gw_design_sea"]), _z]),
    # v0.3: the six-DOF body's feature parity, integrator statistics, quadratic drag
    "gw_body_sim_set_losses": (_i, [_vp, _z, P(S["gw_sim_loss_params"])]),
    "gw_body_sim_get_power": (_i, [_vp, _z, P(S["gw_sim_power"])]),
    "gw_body_sim_set_pto_torque": (_i, [_vp, _z, _d]),
    "gw_body_sim_set_endstop": (_i, [_vp, _z, _d, _d]),
    "gw_body_sim_get_endstop": (_i, [_vp, _z, _pd, _pd, _pd, _pd]),
    "gw_sim_get_stats": (_i, [_vp, P(S["gw_step_stats"])]),
    "gw_body_sim_get_stats": (_i, [_vp, P(S["gw_step_stats"])]),
    "gw_sim_set_quadratic_damping": (_i, [_vp, _d]),
    "gw_body_sim_set_quadratic_damping": (_i, [_vp, _pd]),
}
for _name, (_res, _args) in _proto.items():
    _f = getattr(_dll, _name, None)
    if _f is None:
        raise ImportError("gyrowec: %s has no %s: the package needs libgyrowec %s or later built from the same "
                          "source tree" % (LIBRARY_PATH, _name, "0.3"))
    _f.restype = _res
    _f.argtypes = _args
# (kept for callers of v0.3 prereleases: every v0.3 function is required now)
HAVE = {_name: True for _name in _proto}

lib = _dll


def out_struct(name):
    """A zeroed output struct; struct_size set when the layout has it (v0.2 ABI rule)."""
    s = S[name]()
    if S[name]._fields_[0][0] == "struct_size":
        s.struct_size = C.sizeof(s)
    return s


class LogCollector:
    """A gw_log_fn that collects the library's messages for Error.log."""

    def __init__(self):
        self.messages = []

        def cb(user, status, message):
            text = message.decode(errors="replace") if message else ""
            self.messages.append(text)

        self.fn = _layouts.LOG_FN(cb)


class _Reason(C.Structure):
    """gw_reason (common.h): the field a runtime check refused and why."""
    _fields_ = [("field", C.c_char_p), ("reason", C.c_char_p)]


def reason(function, *args):
    """"field: reason" from the library's function(*args, &why) (a
    gw_*_check_reason of the runtime tier, which mirrors a check or create
    call), or None when it returns GW_OK, names no field, or this libgyrowec
    has no such function (an older library; looked up lazily). Structures
    are passed by reference, ints as size_t."""
    f = getattr(_dll, function, None) if _dll is not None else None
    if f is None:
        return None
    f.restype = C.c_int
    conv = []
    for a in args:
        if isinstance(a, C.Structure):
            a = C.byref(a)
        elif isinstance(a, bool) or isinstance(a, int):
            a = C.c_size_t(a)
        conv.append(a)
    why = _Reason()
    try:
        st = f(*conv, C.byref(why))
    except (C.ArgumentError, TypeError):
        return None
    if st == 0 or not why.field:
        return None
    field = why.field.decode(errors="replace")
    text = why.reason.decode(errors="replace") if why.reason else ""
    return "%s: %s" % (field, text) if text else field


def check(function, code, log=None, detail=None, why=None, fallback=None):
    """Raise Error when code is not GW_OK. why = (name, args...) of the
    matching gw_*_check_reason: its "field: reason" leads the message (then
    detail); fallback (a str or a callable) is the package's own reason,
    used only when the library gives none (an older libgyrowec)."""
    if code != 0:
        r = reason(*why) if why else None
        if r is None and fallback is not None:
            r = fallback() if callable(fallback) else fallback
        if r and detail:
            r = r + "; " + detail
        raise Error(function, code, log.messages if isinstance(log, LogCollector) else log, r or detail)


# ---- argument checks (before anything reaches ctypes, which wraps integers silently) ----
EINVAL, ENONFINITE, ESIZE = -1, -2, -3
SIZE_MAX = 2 ** (8 * C.sizeof(C.c_size_t)) - 1
INT_MIN, INT_MAX = -2 ** 31, 2 ** 31 - 1


class ArgTypeError(Error, TypeError):
    """A wrong argument type: both a gyrowec.Error and a TypeError."""


def bad(where, detail, code=EINVAL):
    """Raise the package's own refusal of an argument (a gyrowec.Error, ValueError)."""
    raise Error(where, code, None, detail)


def integer(v, name, where, lo=0, hi=SIZE_MAX, code=EINVAL):
    """v as a Python int in [lo, hi]: TypeError for a non-integer (float, str, None),
    Error (ValueError) out of range; never wrapped or truncated."""
    if isinstance(v, bool):
        v = int(v)
    try:
        i = operator.index(v)
    except TypeError:
        raise ArgTypeError(where, EINVAL, None, "%s must be an integer, not %s" % (name, type(v).__name__))
    if not lo <= i <= hi:
        raise Error(where, code, None, "%s = %d is outside %d..%d" % (name, i, lo, hi))
    return i


def real(v, name, where, finite=True):
    """v as a float: TypeError for a non-number, Error for NaN/Inf when finite."""
    if isinstance(v, (str, bytes)) or v is None:
        raise ArgTypeError(where, EINVAL, None, "%s must be a number, not %s" % (name, type(v).__name__))
    try:
        x = float(v)
    except (TypeError, ValueError):
        raise ArgTypeError(where, EINVAL, None, "%s must be a number, not %s" % (name, type(v).__name__))
    if finite and x != x or finite and x in (float("inf"), float("-inf")):
        raise Error(where, ENONFINITE, None, "%s = %r is not finite" % (name, x))
    return x


def path(p, where):
    """A file path as bytes for the C API: str, bytes or os.PathLike; an embedded NUL is refused
    (C would read the truncated path)."""
    try:
        b = os.fsencode(p)
    except TypeError:
        raise ArgTypeError(where, EINVAL, None, "path must be str, bytes or os.PathLike, not %s" %
                           type(p).__name__)
    if b"\0" in b:
        raise Error(where, EINVAL, None, "path %r contains a NUL character" % (p,))
    return b
