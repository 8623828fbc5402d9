# SPDX-License-Identifier: BSD-3-Clause
"""Loading libgyrowec, the function prototypes, layout checks and errors.

Library discovery, first match wins:
  1. the environment variable GYROWEC_LIBRARY (path of libgyrowec.so);
  2. the installed layout: _install.py written by ``cmake --install`` next
     to this file names the library relative to the package;
  3. a build tree: GYROWEC_BUILD_DIR/libgyrowec.so;
  4. ctypes.util.find_library("gyrowec") (the system's search path).
"""
import ctypes as C
import ctypes.util
import os

from . import _layouts


class Error(Exception):
    """A gyrowec call failed: .status is the gw_status name ("GW_EINVAL"),
    .code its value, .function the C function, .log the messages the
    library logged during the call (list of str)."""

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


def _candidates():
    env = os.environ.get("GYROWEC_LIBRARY")
    if env:
        yield env
        return
    here = os.path.dirname(os.path.abspath(__file__))
    try:
        from . import _install  # written by cmake --install
        yield os.path.normpath(os.path.join(here, _install.LIBRARY))
    except ImportError:
        pass
    bdir = os.environ.get("GYROWEC_BUILD_DIR")
    if bdir:
        yield os.path.join(bdir, "libgyrowec.so")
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


check_layouts()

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
}
for _name, (_res, _args) in _proto.items():
    _f = getattr(_dll, _name)
    _f.restype = _res
    _f.argtypes = _args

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


def check(function, code, log=None, detail=None):
    if code != 0:
        raise Error(function, code, log.messages if isinstance(log, LogCollector) else log, detail)
