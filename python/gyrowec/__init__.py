# SPDX-License-Identifier: BSD-3-Clause
"""gyrowec for Python: ctypes bindings of libgyrowec with numpy arrays.

    import gyrowec
    case = gyrowec.paper_case()                 # the seed paper's AUV case
    sim = gyrowec.Simulator(**case)
    out = sim.run(200.0, every=10)              # dict of numpy arrays
    print(out["pitch"].max())

No compiler is needed: the package loads the installed (or built) shared
library (see gyrowec._lib for the discovery order) and checks its struct
layouts against the library at import. Errors raise gyrowec.Error carrying
the gw_status name and the library's log. docs/embedding.md has more.
"""
import ctypes as C
import math

import numpy as np

from . import _layouts
from ._lib import CHANNELS, CHANNEL_UNITS, LIBRARY_PATH, MAX_RAD_ORDER, STATUS_NAMES, Error
from ._lib import S as _S
from ._lib import LogCollector as _Log
from ._lib import check as _check
from ._lib import lib as _c
from ._lib import out_struct as _out

__all__ = ["Error", "Bem", "Hydro", "Radiation", "Simulator", "SeaState", "load_bem", "load_hydro", "fit_radiation",
           "radiation_from_tf", "paper_case", "resonant_stiffness", "CHANNELS", "CHANNEL_UNITS",
           "MAX_RAD_ORDER", "STATUS_NAMES", "version", "LIBRARY_PATH"]

__version__ = _c.gw_version_string().decode()


def version():
    """Version string of the loaded library ("MAJOR.MINOR.PATCH")."""
    return _c.gw_version_string().decode()


def _ptr(a):
    return a.ctypes.data_as(C.POINTER(C.c_double))


def _f64(x, name, n=None):
    a = np.ascontiguousarray(x, dtype=np.float64)
    if a.ndim != 1 or (n is not None and a.size != n):
        raise ValueError("%s: expected a 1-D array%s" % (name, "" if n is None else " of %d values" % n))
    return a


# ---- hydrodynamic data ------------------------------------------------------------------
class Hydro:
    """Frequency-domain pitch data: numpy arrays omega [rad/s], added_mass
    [kg m^2], damping [N m s/rad]; a_inf and restoring (float or None);
    excitation (complex per metre of wave amplitude, or None); format."""

    def __init__(self, handle, bulk=None):
        self._h = C.c_void_p(handle)
        n = _c.gw_hydro_size(self._h)
        if bulk is not None:
            # arrays already read in bulk (load_hydro: gw_bem getters), checked against the handle's size
            w, a, b, x = bulk
            if w.shape != (n,) or a.shape != (n,) or b.shape != (n,) or (x is not None and x.shape != (n,)):
                raise ValueError("Hydro: bulk arrays do not match the handle's %d frequencies" % n)
            self.omega, self.added_mass, self.damping, self.excitation = w, a, b, x
            self._scalars()
            return
        self.omega, self.added_mass, self.damping = np.empty(n), np.empty(n), np.empty(n)
        w, a, b = C.c_double(), C.c_double(), C.c_double()
        for i in range(n):
            _check("gw_hydro_get", _c.gw_hydro_get(self._h, i, C.byref(w), C.byref(a), C.byref(b)))
            self.omega[i], self.added_mass[i], self.damping[i] = w.value, a.value, b.value
        self._scalars()
        self.excitation = None
        if _c.gw_hydro_has_excitation(self._h):
            x = np.empty(n, dtype=complex)
            re, im = C.c_double(), C.c_double()
            for i in range(n):
                _check("gw_hydro_get_excitation", _c.gw_hydro_get_excitation(self._h, i, C.byref(re), C.byref(im)))
                x[i] = complex(re.value, im.value)
            self.excitation = x

    def _scalars(self):
        v = C.c_double()
        self.a_inf = v.value if _c.gw_hydro_ainf(self._h, C.byref(v)) else None
        self.restoring = v.value if _c.gw_hydro_restoring(self._h, C.byref(v)) else None
        fmt = _c.gw_hydro_source_format(self._h)
        self.format = fmt.decode() if fmt else "unknown"

    @classmethod
    def from_arrays(cls, omega, added_mass, damping, a_inf=None, restoring=None, excitation=None):
        """Data from arrays (copied): omega > 0 strictly increasing, at least 4 points."""
        w = _f64(omega, "omega")
        a = _f64(added_mass, "added_mass", w.size)
        b = _f64(damping, "damping", w.size)
        h = C.c_void_p()
        _check("gw_hydro_create", _c.gw_hydro_create(w.size, _ptr(w), _ptr(a), _ptr(b), C.byref(h)))
        try:
            if a_inf is not None:
                _check("gw_hydro_set_ainf", _c.gw_hydro_set_ainf(h, float(a_inf)))
            if restoring is not None:
                _check("gw_hydro_set_restoring", _c.gw_hydro_set_restoring(h, float(restoring)))
            if excitation is not None:
                x = np.asarray(excitation, dtype=complex)
                re, im = _f64(x.real, "excitation", w.size), _f64(x.imag, "excitation", w.size)
                _check("gw_hydro_set_excitation", _c.gw_hydro_set_excitation(h, _ptr(re), _ptr(im)))
        except Error:
            _c.gw_hydro_free(h)
            raise
        return cls(h.value)

    def __del__(self):
        if getattr(self, "_h", None) and _c is not None:
            _c.gw_hydro_free(self._h)
            self._h = None

    def __len__(self):
        return self.omega.size

    def __repr__(self):
        return "Hydro(%d frequencies %.3g..%.3g rad/s, format %s)" % (
            len(self), self.omega[0], self.omega[-1], self.format)


def _load_params(dof, body, rho, g, heading, log):
    p = _S["gw_hydro_load_params"]()
    _check("gw_hydro_load_params_init", _c.gw_hydro_load_params_init(C.byref(p)))
    p.dof_i, p.dof_j = int(dof[0]), int(dof[1])
    p.body = int(body)
    p.rho, p.g = float(rho), float(g)
    p.heading = math.nan if heading is None else float(heading)
    p.log = log.fn
    return p


class Bem:
    """Everything a BEM file holds (load_bem), as numpy arrays, SI, e^{+iwt}:

    omega (n,) [rad/s]; headings (nh,) [rad] (0 = waves along +x);
    bodies Nb; added_mass, damping (n, 6Nb, 6Nb): row = force DOF
    6 body + (i-1), column = motion DOF (DOFs 1..6 surge..yaw; [kg, kg m,
    kg m^2] and [N s/m, N s, N m s/rad]); a_inf (6Nb, 6Nb) with NaN in the
    blocks the file does not give, or None when it gives none; restoring
    (Nb, 6, 6) [N/m, N/rad, N m/rad], NaN for a body without, or None;
    excitation (nh, n, 6Nb) complex per metre of wave amplitude [N/m, N m/m],
    NaN for a body without, or None when the file has none; rho [kg/m^3],
    g [m/s^2], depth [m] (inf = deep, nan = not stated; all None when the
    file states neither rho nor g); log: the reader's messages.
    block(bi, bj) gives the (n, 6, 6) radiation block of two bodies;
    pair(body, i, j, heading) a Hydro of one pair (for fit_radiation)."""

    def __init__(self, handle, log=None):
        self._b = C.c_void_p(handle)
        b = self._b
        self.log = list(log or [])
        nb, n, nh = _c.gw_bem_bodies(b), _c.gw_bem_frequencies(b), _c.gw_bem_headings(b)
        m = 6 * nb
        self.bodies = nb
        self.omega = np.empty(n)
        _check("gw_bem_get_omega", _c.gw_bem_get_omega(b, _ptr(self.omega)))
        self.headings = np.empty(nh)
        h = C.c_double()
        for k in range(nh):
            _check("gw_bem_get_heading", _c.gw_bem_get_heading(b, k, C.byref(h)))
            self.headings[k] = h.value
        self.added_mass, self.damping = np.empty((n, m, m)), np.empty((n, m, m))
        blk_a, blk_b = np.empty((n, 6, 6)), np.empty((n, 6, 6))
        ainf, any_ainf = np.full((m, m), np.nan), False
        blk = np.empty((6, 6))
        for bi in range(nb):
            for bj in range(nb):
                _check("gw_bem_get_radiation", _c.gw_bem_get_radiation(b, bi, bj, _ptr(blk_a), _ptr(blk_b)))
                self.added_mass[:, 6 * bi:6 * bi + 6, 6 * bj:6 * bj + 6] = blk_a
                self.damping[:, 6 * bi:6 * bi + 6, 6 * bj:6 * bj + 6] = blk_b
                st = _c.gw_bem_get_ainf(b, bi, bj, _ptr(blk))
                if st == 0:
                    ainf[6 * bi:6 * bi + 6, 6 * bj:6 * bj + 6] = blk
                    any_ainf = True
                elif STATUS_NAMES.get(st) != "GW_ESTATE":
                    _check("gw_bem_get_ainf", st)
        self.a_inf = ainf if any_ainf else None
        rest, any_rest = np.full((nb, 6, 6), np.nan), False
        for bi in range(nb):
            st = _c.gw_bem_get_restoring(b, bi, _ptr(blk))
            if st == 0:
                rest[bi] = blk
                any_rest = True
            elif STATUS_NAMES.get(st) != "GW_ESTATE":
                _check("gw_bem_get_restoring", st)
        self.restoring = rest if any_rest else None
        self.excitation = None
        if nh:
            x = np.full((nh, n, m), np.nan + 0j)
            re, im = np.empty((n, 6)), np.empty((n, 6))
            got = False
            for k in range(nh):
                for bi in range(nb):
                    st = _c.gw_bem_get_excitation(b, bi, k, _ptr(re), _ptr(im))
                    if st == 0:
                        x[k, :, 6 * bi:6 * bi + 6] = re + 1j * im
                        got = True
                    elif STATUS_NAMES.get(st) != "GW_ESTATE":
                        _check("gw_bem_get_excitation", st)
            self.excitation = x if got else None
        rho, g, depth = C.c_double(), C.c_double(), C.c_double()
        if _c.gw_bem_get_fluid(b, C.byref(rho), C.byref(g), C.byref(depth)) == 0:
            self.rho, self.g, self.depth = rho.value, g.value, depth.value
        else:
            self.rho = self.g = self.depth = None

    def block(self, body_i, body_j):
        """(added_mass, damping) of the radiation block of two bodies (0-based): (n, 6, 6) views."""
        if not (0 <= body_i < self.bodies and 0 <= body_j < self.bodies):
            raise ValueError("body indices are 0-based: this file has %d bod%s" %
                             (self.bodies, "y" if self.bodies == 1 else "ies"))
        s_i, s_j = slice(6 * body_i, 6 * body_i + 6), slice(6 * body_j, 6 * body_j + 6)
        return self.added_mass[:, s_i, s_j], self.damping[:, s_i, s_j]

    def pair(self, body=0, dof=(5, 5), heading=None):
        """One DOF pair of one body as a Hydro (gw_bem_pair): dof 1..6, body 0-based,
        heading [rad] of the excitation (None = the file's first)."""
        i, j = int(dof[0]), int(dof[1])
        if not (1 <= i <= 6 and 1 <= j <= 6):
            raise ValueError("DOFs are 1..6 (surge, sway, heave, roll, pitch, yaw), not %r" % (dof,))
        if not 0 <= int(body) < self.bodies:
            raise ValueError("body %d: body indices are 0-based; this file has %d bod%s" %
                             (body, self.bodies, "y" if self.bodies == 1 else "ies"))
        h = C.c_void_p()
        hd = math.nan if heading is None else float(heading)
        _check("gw_bem_pair", _c.gw_bem_pair(self._b, int(body), i, j, hd, C.byref(h)))
        return Hydro(h.value, self._pair_bulk(h, int(body), i, j))

    def _pair_bulk(self, h, body, i, j):
        I, J = 6 * body + i - 1, 6 * body + j - 1
        x = None
        if _c.gw_hydro_has_excitation(h) and self.excitation is not None:
            k, beta = 0, C.c_double()
            if _c.gw_hydro_excitation_heading(h, C.byref(beta)):
                d = np.abs(np.remainder(self.headings - beta.value + np.pi, 2 * np.pi) - np.pi)
                k = int(np.argmin(d))
            x = np.ascontiguousarray(self.excitation[k, :, I])
        return (self.omega.copy(), np.ascontiguousarray(self.added_mass[:, I, J]),
                np.ascontiguousarray(self.damping[:, I, J]), x)

    def __del__(self):
        if getattr(self, "_b", None) and _c is not None:
            _c.gw_bem_free(self._b)
            self._b = None

    def __repr__(self):
        return "Bem(%d bod%s, %d frequencies %.3g..%.3g rad/s, %d headings)" % (
            self.bodies, "y" if self.bodies == 1 else "ies", self.omega.size, self.omega[0], self.omega[-1],
            self.headings.size)


def load_bem(path, rho=0.0, g=0.0, dof=(5, 5)):
    """Reads a whole BEM file (gw_bem_load: every body, DOF pair, heading)
    and returns a Bem of numpy arrays (see Bem). rho, g: for nondimensional
    WAMIT data (0 = the file's or 1025, 9.81); dof: the pair of a CSV file
    whose header does not name one."""
    log = _Log()
    p = _load_params(dof, 0, rho, g, None, log)
    b = C.c_void_p()
    _check("gw_bem_load", _c.gw_bem_load(str(path).encode(), C.byref(p), C.byref(b)), log, str(path))
    return Bem(b.value, log.messages)


def load_hydro(path, dof=(5, 5), body=0, rho=0.0, g=0.0, heading=None):
    """Reads a BEM data file (WAMIT, NEMOH, AQWA, Capytaine, CSV, ...: the
    format is detected from the content) and returns a Hydro of one pair.
    dof: (i, j), 1..6 (surge..yaw); body: 0-based; rho, g: for
    nondimensional formats (0 = the file's or 1025, 9.81); heading [rad] for
    the excitation (None = the file's first). The arrays come from the
    gw_bem bulk getters (one call per block, not one per row); a pair the
    file cannot give is refused by gw_hydro_load, whose log says why."""
    log = _Log()
    p = _load_params(dof, body, rho, g, heading, log)
    b = C.c_void_p()
    st = _c.gw_bem_load(str(path).encode(), C.byref(p), C.byref(b))
    if st == 0:
        bem = Bem(b.value, log.messages)
        try:
            return bem.pair(body, dof, heading)
        except (Error, ValueError):
            pass  # refused: gw_hydro_load below logs the reason
    log = _Log()
    p = _load_params(dof, body, rho, g, heading, log)
    h = C.c_void_p()
    st = _c.gw_hydro_load(str(path).encode(), C.byref(p), C.byref(h))
    _check("gw_hydro_load", st, log, str(path))
    return Hydro(h.value)  # (not reached for a file gw_bem_load reads: kept for safety)


# ---- radiation models -------------------------------------------------------------------
class Radiation:
    """A radiation kernel K(s) = P(s)/Q(s): order, a_inf, num, den (descending
    powers), poles (complex), quality (dict), r2 = (R2 of A, R2 of B) (NaN
    for a model built from a transfer function), and its state space A, B, C
    (the realisation the simulator steps)."""

    def __init__(self, handle):
        self._f = C.c_void_p(handle)
        n = _c.gw_radfit_order(self._f)
        self.order = int(n)
        self.a_inf = float(_c.gw_radfit_ainf(self._f))
        num, den = np.empty(n), np.empty(n + 1)
        _check("gw_radfit_tf", _c.gw_radfit_tf(self._f, _ptr(num), _ptr(den)))
        self.num, self.den = num, den
        re, im = np.empty(n), np.empty(n)
        _check("gw_radfit_poles", _c.gw_radfit_poles(self._f, _ptr(re), _ptr(im)))
        self.poles = re + 1j * im
        q = _out("gw_radfit_quality")
        _check("gw_radfit_get_quality", _c.gw_radfit_get_quality(self._f, C.byref(q)))
        self.quality = {k: getattr(q, k) for k, _ in q._fields_ if k != "struct_size"}
        self.r2 = (q.r2_added_mass, q.r2_damping)
        self._ss = _S["gw_radiation"]()
        _check("gw_radfit_state_space", _c.gw_radfit_state_space(self._f, C.byref(self._ss)))
        m = self._ss.order
        self.A = np.array(self._ss.a[: m * m]).reshape(m, m)
        self.B = np.array(self._ss.b[:m])
        self.C = np.array(self._ss.c[:m])

    def kernel(self, omega):
        """K(j omega) [N m s/rad] (complex, vectorised)."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        out = np.empty(w.shape, dtype=complex)
        re, im = C.c_double(), C.c_double()
        for i, x in np.ndenumerate(w):
            _check("gw_radfit_kernel", _c.gw_radfit_kernel(self._f, float(x), C.byref(re), C.byref(im)))
            out[i] = complex(re.value, im.value)
        return out if np.ndim(omega) else out[0]

    def evaluate(self, omega):
        """(added mass A(w) [kg m^2], damping B(w) [N m s/rad]) of the model, vectorised, omega > 0."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        a, b = np.empty(w.shape), np.empty(w.shape)
        x, y = C.c_double(), C.c_double()
        for i, v in np.ndenumerate(w):
            _check("gw_radfit_eval", _c.gw_radfit_eval(self._f, float(v), C.byref(x), C.byref(y)))
            a[i], b[i] = x.value, y.value
        return (a, b) if np.ndim(omega) else (a[0], b[0])

    def __del__(self):
        if getattr(self, "_f", None) and _c is not None:
            _c.gw_radfit_free(self._f)
            self._f = None

    def __repr__(self):
        return "Radiation(order %d, a_inf %.6g, R2 %s)" % (self.order, self.a_inf, self.r2)


_AINF = {"auto": _layouts.GW_AINF_AUTO, "known": _layouts.GW_AINF_KNOWN, "estimate": _layouts.GW_AINF_ESTIMATE}


def fit_radiation(hydro, order_min=2, order_max=12, r2_min=0.99, iterations=20, omega_min=0.0, omega_max=0.0,
                  ainf="auto", enforce_stability=True, enforce_passivity=True):
    """Identifies K(s) from a Hydro (gw_radfit_identify): the lowest order in
    order_min..order_max whose R2 of A and B both reach r2_min with a stable,
    passive model. ainf: "auto", "known" or "estimate". Returns a Radiation;
    raises Error (its .log has the library's per-order report)."""
    p = _S["gw_radfit_params"]()
    _check("gw_radfit_params_init", _c.gw_radfit_params_init(C.byref(p)))
    p.order_min, p.order_max, p.r2_min, p.iterations = int(order_min), int(order_max), float(r2_min), int(iterations)
    p.omega_min, p.omega_max = float(omega_min), float(omega_max)
    if ainf not in _AINF:
        raise ValueError("ainf: one of %s" % ", ".join(_AINF))
    p.ainf_mode = _AINF[ainf]
    p.enforce_stability, p.enforce_passivity = int(bool(enforce_stability)), int(bool(enforce_passivity))
    log = _Log()
    p.log = log.fn
    f = C.c_void_p()
    _check("gw_radfit_identify", _c.gw_radfit_identify(hydro._h, C.byref(p), C.byref(f)), log)
    r = Radiation(f.value)
    r.log = log.messages
    return r


def radiation_from_tf(num, den, a_inf):
    """A Radiation from K(s) = num(s)/den(s) (descending powers; len(den) = len(num) + 1)."""
    n = _f64(num, "num")
    d = _f64(den, "den", n.size + 1)
    f = C.c_void_p()
    _check("gw_radfit_from_tf", _c.gw_radfit_from_tf(n.size, _ptr(n), _ptr(d), float(a_inf), C.byref(f)))
    return Radiation(f.value)


# ---- sea states -------------------------------------------------------------------------
class SeaState:
    """A Pierson-Moskowitz or JONSWAP sea state (gw_sea_*): hs [m], tp [s],
    gamma, components, band [rad/s] (0, 0 = automatic), seed."""

    def __init__(self, spectrum="jonswap", hs=1.0, tp=8.0, gamma=3.3, components=200, omega_min=0.0,
                 omega_max=0.0, seed=1):
        p = _S["gw_sea_params"]()
        _check("gw_sea_params_init", _c.gw_sea_params_init(C.byref(p)))
        kinds = {"pm": _layouts.GW_SPECTRUM_PM, "jonswap": _layouts.GW_SPECTRUM_JONSWAP}
        if spectrum not in kinds:
            raise ValueError("spectrum: 'pm' or 'jonswap'")
        p.spectrum = kinds[spectrum]
        p.hs, p.tp, p.gamma = float(hs), float(tp), float(gamma)
        p.components = int(components)
        p.omega_min, p.omega_max = float(omega_min), float(omega_max)
        p.seed = int(seed)
        _check("gw_sea_params_check", _c.gw_sea_params_check(C.byref(p)))
        self._p = p

    def spectrum(self, omega):
        """S(omega) [m^2 s], vectorised."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        out = np.empty(w.shape)
        v = C.c_double()
        for i, x in np.ndenumerate(w):
            _check("gw_sea_spectrum", _c.gw_sea_spectrum(C.byref(self._p), float(x), C.byref(v)))
            out[i] = v.value
        return out if np.ndim(omega) else out[0]

    def energy_period(self):
        v = C.c_double()
        _check("gw_sea_energy_period", _c.gw_sea_energy_period(C.byref(self._p), C.byref(v)))
        return v.value

    def energy_flux(self, rho=1025.0, g=9.81):
        """Deep-water energy flux [W/m]."""
        v = C.c_double()
        _check("gw_sea_energy_flux", _c.gw_sea_energy_flux(C.byref(self._p), float(rho), float(g), C.byref(v)))
        return v.value

    def band(self):
        a, b = C.c_double(), C.c_double()
        _check("gw_sea_band", _c.gw_sea_band(C.byref(self._p), C.byref(a), C.byref(b)))
        return a.value, b.value

    def wave(self, rao=None):
        """The excitation components as an (n, 3) array of [amplitude, omega,
        phase] (amplitude in N m with a Hydro rao carrying excitation; the
        wave elevation in m with rao None), for Simulator(wave=...)."""
        n = int(self._p.components)
        buf = (_S["gw_wave_component"] * n)()
        w = _S["gw_wave"]()
        _check("gw_sea_wave", _c.gw_sea_wave(C.byref(self._p), rao._h if rao is not None else None, buf, n,
                                               C.byref(w)))
        return np.array([[c.amplitude, c.omega, c.phase] for c in buf[: w.n]])


# ---- simulator ---------------------------------------------------------------------------
_MODELS = {"full": _layouts.GW_GYRO_FULL, "reduced": _layouts.GW_GYRO_REDUCED, "linear": _layouts.GW_GYRO_LINEAR}
_SPIN = {"held": _layouts.GW_SPIN_HELD, "free": _layouts.GW_SPIN_FREE}


def _fill(struct, values, what, special=()):
    names = {k for k, _ in struct._fields_} - {"struct_size"}
    for k, v in values.items():
        if k in special:
            continue
        if k not in names:
            raise ValueError("%s: unknown field %r (known: %s)" % (what, k, ", ".join(sorted(names))))
        setattr(struct, k, v)


def _radiation_struct(r):
    s = _S["gw_radiation"]()
    if r is None:
        return s
    if isinstance(r, Radiation):
        return r._ss
    A, B, Cv = np.asarray(r["A"], float), np.asarray(r["B"], float).ravel(), np.asarray(r["C"], float).ravel()
    n = B.size
    if A.shape != (n, n) or Cv.size != n or n > MAX_RAD_ORDER:
        raise ValueError("radiation: A (n, n), B (n), C (n) with n <= %d" % MAX_RAD_ORDER)
    s.order = n
    s.a[: n * n] = A.ravel().tolist()
    s.b[:n] = B.tolist()
    s.c[:n] = Cv.tolist()
    return s


class Simulator:
    """The pitch-only simulator (gw_sim): hull + optional gyro + PTO, fixed-step RK4.

    hull: dict of gw_hull_params fields (inertia, a_inf, restoring,
    linear_damping) and 'radiation' (a Radiation, a dict with A, B, C, or None);
    gyro: dict of gw_gyro_params fields (spin_inertia, transverse_inertia,
    gimbal_inertia (3), spin_speed, model 'full'/'reduced'/'linear',
    spin_mode 'held'/'free', precession_limit) or None for the hull alone;
    pto: dict (stiffness, damping, torque_max) or None; wave: components
    [(amplitude N m, omega rad/s, phase rad), ...] (M = sum a cos(w t + p))
    or None (then only set_moment() drives the hull); dt [s]; the initial
    state pitch0, pitch_rate0, precession0, precession_rate0; losses: dict
    of gw_sim_loss_params fields or None.

    For learning controllers: step() advances and returns the channels,
    set_moment()/set_pto_torque() are the actions (held over the steps),
    save_state()/restore_state() snapshot the simulator.
    """

    def __init__(self, hull, gyro=None, pto=None, wave=None, dt=0.01, pitch0=0.0, pitch_rate0=0.0,
                 precession0=0.0, precession_rate0=0.0, losses=None):
        sp = _S["gw_sim_params"]()
        _c.gw_sim_params_init(C.byref(sp))
        sp.dt, sp.pitch0, sp.pitch_rate0 = float(dt), float(pitch0), float(pitch_rate0)
        sp.precession0, sp.precession_rate0 = float(precession0), float(precession_rate0)
        h = _S["gw_hull_params"]()
        _c.gw_hull_params_init(C.byref(h))
        _fill(h, hull, "hull", special=("radiation",))
        h.radiation = _radiation_struct(hull.get("radiation"))
        g = None
        if gyro is not None:
            g = _S["gw_gyro_params"]()
            _c.gw_gyro_params_init(C.byref(g))
            gy = dict(gyro)
            if isinstance(gy.get("model"), str):
                gy["model"] = _MODELS[gy["model"]]
            if isinstance(gy.get("spin_mode"), str):
                gy["spin_mode"] = _SPIN[gy["spin_mode"]]
            if "gimbal_inertia" in gy:
                gi = [float(x) for x in gy.pop("gimbal_inertia")]
                g.gimbal_inertia[:] = gi
            _fill(g, gy, "gyro")
        p = None
        if pto is not None:
            p = _S["gw_pto_params"]()
            _c.gw_pto_params_init(C.byref(p))
            _fill(p, pto, "pto")
        w = None
        if wave is not None:
            comps = np.asarray(wave, dtype=float).reshape(-1, 3)
            self._wbuf = (_S["gw_wave_component"] * len(comps))(*[tuple(c) for c in comps])
            w = _S["gw_wave"](len(comps), self._wbuf)
        s = C.c_void_p()
        _check("gw_sim_create", _c.gw_sim_create(C.byref(sp), C.byref(h), g, p, w, C.byref(s)))
        self._s = s
        self.dt = float(dt)
        self._all = (1 << len(CHANNELS)) - 1
        self._row = np.empty(len(CHANNELS))
        if losses is not None:
            self.set_losses(**losses)

    def __del__(self):
        if getattr(self, "_s", None) and _c is not None:
            _c.gw_sim_free(self._s)
            self._s = None

    # ---- queries ----
    def state(self):
        """All channels now, as a dict of floats (CHANNELS, SI units)."""
        _check("gw_sim_sample", _c.gw_sim_sample(self._s, self._all, _ptr(self._row)))
        return dict(zip(CHANNELS, self._row.tolist()))

    @property
    def t(self):
        return self.state()["t"]

    # ---- stepping ----
    def step(self, n=1):
        """Advances n steps of dt; returns state()."""
        _check("gw_sim_step", _c.gw_sim_step(self._s, int(n)))
        return self.state()

    def run(self, t_end, every=1, channels=None, include_start=True):
        """Advances to t_end [s] (rounded to whole steps) with one gw_sim_run
        call and returns {channel: numpy array} sampled every `every` steps
        (plus the start when include_start). channels: names (default all)."""
        names = list(CHANNELS) if channels is None else list(channels)
        for c in names:
            if c not in CHANNELS:
                raise ValueError("unknown channel %r (known: %s)" % (c, ", ".join(CHANNELS)))
        mask = 0
        for c in names:
            mask |= 1 << CHANNELS.index(c)
        order = [c for c in CHANNELS if mask >> CHANNELS.index(c) & 1]
        nsteps = int(round((float(t_end) - self.t) / self.dt))
        if nsteps < 0:
            raise ValueError("t_end %g is before the simulator's time %g" % (t_end, self.t))
        every = int(every)
        if every < 1:
            raise ValueError("every must be >= 1")
        nrow = nsteps // every
        start = 1 if include_start else 0
        data = np.empty((nrow + start, len(order)))
        if start:
            _check("gw_sim_sample", _c.gw_sim_sample(self._s, mask, _ptr(data[0])))
        rows = C.c_size_t(0)
        st = _c.gw_sim_run(self._s, nsteps, every, mask, _ptr(data[start:]) if nrow else None, nrow,
                             C.byref(rows))
        _check("gw_sim_run", st, None, "stopped after %d of %d rows" % (rows.value, nrow))
        return {c: np.ascontiguousarray(data[:, k]) for k, c in enumerate(order) if c in names}

    # ---- inputs (actions) ----
    def set_moment(self, m):
        """External excitation moment [N m], held over the following steps (added to the wave)."""
        _check("gw_sim_set_moment", _c.gw_sim_set_moment(self._s, float(m)))

    def set_pto_torque(self, torque):
        """Commanded PTO torque [N m], held over the following steps (added to the PTO law)."""
        _check("gw_sim_set_pto_torque", _c.gw_sim_set_pto_torque(self._s, float(torque)))

    def set_pto(self, stiffness, damping, torque_max=math.inf):
        p = _S["gw_pto_params"]()
        _c.gw_pto_params_init(C.byref(p))
        p.stiffness, p.damping, p.torque_max = float(stiffness), float(damping), float(torque_max)
        _check("gw_sim_set_pto", _c.gw_sim_set_pto(self._s, C.byref(p)))

    def set_losses(self, **fields):
        p = _S["gw_sim_loss_params"]()
        _c.gw_sim_loss_params_init(C.byref(p))
        _fill(p, fields, "losses")
        _check("gw_sim_set_losses", _c.gw_sim_set_losses(self._s, C.byref(p)))

    def reset(self):
        """Back to t = 0 and the initial state (inputs stay as set)."""
        _check("gw_sim_reset", _c.gw_sim_reset(self._s))
        return self.state()

    # ---- snapshots ----
    def save_state(self):
        """The complete dynamic state as bytes (gw_sim_save_state)."""
        n = C.c_size_t(0)
        _check("gw_sim_state_size", _c.gw_sim_state_size(self._s, C.byref(n)))
        buf = C.create_string_buffer(n.value)
        _check("gw_sim_save_state", _c.gw_sim_save_state(self._s, buf, n.value))
        return buf.raw

    def restore_state(self, data):
        """Restores bytes from save_state() of a simulator made from the same parameters."""
        b = bytes(data)
        _check("gw_sim_restore_state", _c.gw_sim_restore_state(self._s, b, len(b)))

    def energy(self):
        """Energy integrals since t0 [J] (gw_sim_energy) as a dict."""
        e = _out("gw_sim_energy")
        _check("gw_sim_get_energy", _c.gw_sim_get_energy(self._s, C.byref(e)))
        return {k: getattr(e, k) for k, _ in e._fields_ if k != "struct_size"}


# ---- the paper's case -------------------------------------------------------------------
PAPER_NUM = (6.3731e04, 1.4265e05, 9.8207e04, 0.0)
PAPER_DEN = (1.0, 8.1557, 26.2967, 51.6648, 34.5994)


def resonant_stiffness(gyro, omega):
    """PTO stiffness k = I_eps omega^2 that tunes the gimbal to omega (gw_pto_resonant_stiffness)."""
    g = _S["gw_gyro_params"]()
    _c.gw_gyro_params_init(C.byref(g))
    gy = dict(gyro)
    gy.pop("model", None)
    gy.pop("spin_mode", None)
    if "gimbal_inertia" in gy:
        g.gimbal_inertia[:] = [float(x) for x in gy.pop("gimbal_inertia")]
    _fill(g, gy, "gyro")
    k = C.c_double()
    _check("gw_pto_resonant_stiffness", _c.gw_pto_resonant_stiffness(C.byref(g), float(omega), C.byref(k)))
    return k.value


def paper_case():
    """The seed paper's AUV case (docs/physics.md section 7) as Simulator
    keyword arguments: hull I55 = 5418 kg m^2, A_inf = 4453.64 kg m^2,
    G = 176604 N m/rad, the radiation kernel of the paper's Eq. 19
    (radiation_from_tf + state space), gyro J = 3.07, I = 1.53 kg m^2 held
    at 2400 rpm (FULL model), PTO k = 57.02, c = 40, excitation
    9434 sin(4.31 t) N m, dt = 0.01 s."""
    rad = radiation_from_tf(PAPER_NUM, PAPER_DEN, 4453.64)
    return {
        "hull": {"inertia": 5418.0, "a_inf": 4453.64, "restoring": 176604.0, "radiation": rad},
        "gyro": {"spin_inertia": 3.07, "transverse_inertia": 1.53, "spin_speed": 2400.0 * 2 * math.pi / 60,
                 "model": "full", "spin_mode": "held"},
        "pto": {"stiffness": 57.02, "damping": 40.0},
        "wave": [(9434.0, 4.31, -math.pi / 2)],
        "dt": 0.01,
    }
