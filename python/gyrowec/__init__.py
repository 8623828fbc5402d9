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
from . import _lib
from ._lib import CHANNELS, CHANNEL_UNITS, LIBRARY_PATH, MAX_RAD_ORDER, STATUS_NAMES, Error
from ._lib import S as _S
from ._lib import LogCollector as _Log
from ._lib import check as _check
from ._lib import lib as _c
from ._lib import out_struct as _out
from ._lib import integer as _int
from ._lib import real as _real
from ._lib import path as _path
from ._lib import bad as _bad
from ._lib import INT_MAX as _INT_MAX

__all__ = ["Error", "Bem", "Hydro", "Radiation", "Simulator", "SeaState", "load_bem", "load_hydro", "fit_radiation",
           "radiation_from_tf", "paper_case", "resonant_stiffness", "CHANNELS", "CHANNEL_UNITS",
           "MAX_RAD_ORDER", "STATUS_NAMES", "version", "LIBRARY_PATH", "PtoLaw", "Body", "Unit", "BodyWave",
           "MimoRadiation", "fit_body_radiation", "body_sea_wave", "twin_mounts", "dof_mask", "DOFS",
           "BODY_CHANNELS", "GyroWecEnv", "Scatter", "design_optimize", "design_evaluate", "DesignResult"]

__version__ = _c.gw_version_string().decode()


def version():
    """Version string of the loaded library ("MAJOR.MINOR.PATCH")."""
    return _c.gw_version_string().decode()


def _ptr(a):
    return a.ctypes.data_as(C.POINTER(C.c_double))


def _f64(x, name, n=None):
    a = np.ascontiguousarray(x, dtype=np.float64)
    if a.ndim != 1 or (n is not None and a.size != n):
        _bad("arrays", "%s: expected a 1-D array%s" % (name, "" if n is None else " of %d values" % n), _lib.ESIZE)
    return a


# ---- hydrodynamic data ------------------------------------------------------------------
class Hydro:
    """Frequency-domain pitch data: numpy arrays omega [rad/s], added_mass
    [kg m^2], damping [N m s/rad]; a_inf and restoring (float or None);
    excitation (complex per metre of wave amplitude, or None); format.
    causality() is the Kramers-Kronig check of the data (gw_radfit_causality)."""

    def __init__(self, handle, bulk=None):
        # The handle is owned (freed in __del__) only once everything is checked: a refused
        # construction leaves the caller's handle alone (no use after free).
        self._h = None
        if isinstance(handle, bool) or not isinstance(handle, int) or handle <= 0:
            raise _lib.ArgTypeError("Hydro", _lib.EINVAL, None, "handle must be a gw_hydro pointer (a positive int "
                                    "from gw_hydro_load/_create), not %r" % (handle,))
        h = C.c_void_p(handle)
        n = _c.gw_hydro_size(h)
        if bulk is not None:
            # arrays already read in bulk (load_hydro: gw_bem getters), checked against the handle's size
            try:
                w, a, b, x = bulk
            except (TypeError, ValueError):
                raise _lib.ArgTypeError("Hydro", _lib.EINVAL, None, "bulk must be (omega, added_mass, damping, "
                                        "excitation or None)")
            arrs = [np.asarray(v) for v in (w, a, b)] + [None if x is None else np.asarray(x)]
            if any(v is not None and v.shape != (n,) for v in arrs):
                _bad("Hydro", "bulk arrays do not match the handle's %d frequencies" % n, _lib.ESIZE)
            self._h = h
            self.omega, self.added_mass, self.damping, self.excitation = arrs
            self._scalars()
            return
        self._h = h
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

    def causality(self, omega_min=0.0, omega_max=0.0):
        """Kramers-Kronig check of this pair's data (gw_radfit_causality):
        can A(w) and B(w) come from one causal kernel at all, before any fit?

        The residual e(w) = w (A(w) - A_KK(w) - c0 - c1 w^2) [K's unit: N s/m,
        N s or N m s/rad] is what no causal model can follow: A_KK is the
        principal value (2/pi) PV int_0^inf B(v) / (v^2 - w^2) dv of B taken
        piecewise linear through (0, 0) and the points and continued beyond
        the last one by B(Omega) (Omega/v)^2; c0 + c1 w^2 (least squares on
        the band) absorbs A_inf and that assumed tail's smooth error. Half of
        residual_max is roughly the floor any causal fit's worst error on the
        band can reach (a heuristic; docs/radfit.md, "Causality of the data").
        Every point of the file enters the integral.

        omega_min, omega_max: band of the residual and of the c0, c1 fit
        [rad/s]; 0 = no bound (omega_max 0 = up to the last point); >= 0,
        omega_max > omega_min when both are set.

        Returns a dict (the fields of gw_radfit_causality_report):
        residual_max (max |e| / scale on the band, a fraction: 0.05 = 5 %),
        omega_at_max [rad/s], residual_rms (RMS of e on the band / scale),
        scale (max |B + jw (A - a_inf)| on the band [K's unit]), a_inf (the
        fitted c0 [kg, kg m or kg m^2]), tail_c1 (c1 [A's unit s^2/rad^2]),
        tail_b (B at the last point [B's unit]), omega_min, omega_max (the
        band's first and last data points [rad/s]), points (data points in
        the band, int), and residual: e(w) at every point of self.omega
        (numpy array [K's unit], signed, NaN outside the band).

        Raises Error: GW_EINVAL (negative band, omega_max <= omega_min),
        GW_ENONFINITE (NaN/Inf band), GW_ESIZE (fewer than 4 points in the
        band), GW_ESING (K = 0 on the band to rounding)."""
        where = "Hydro.causality"
        lo = _real(omega_min, "omega_min", where, False)
        hi = _real(omega_max, "omega_max", where, False)
        if not self._h:
            _bad(where, "the Hydro has no data handle")
        n = int(_c.gw_hydro_size(self._h))
        r = _out("gw_radfit_causality_report")
        e = np.empty(n)
        _check("gw_radfit_causality", _c.gw_radfit_causality(self._h, lo, hi, C.byref(r), n, _ptr(e)))
        d = {k: getattr(r, k) for k, _ in r._fields_ if k != "struct_size"}
        d["residual"] = e
        return d

    def __del__(self):
        if getattr(self, "_h", None) and _c is not None:
            _c.gw_hydro_free(self._h)
            self._h = None

    def __len__(self):
        return self.omega.size

    def __repr__(self):
        return "Hydro(%d frequencies %.3g..%.3g rad/s, format %s)" % (
            len(self), self.omega[0], self.omega[-1], self.format)


def _dof_pair(dof, where):
    try:
        i, j = dof
    except (TypeError, ValueError):
        raise _lib.ArgTypeError(where, _lib.EINVAL, None, "dof must be a pair (i, j) of 1..6, not %r" % (dof,))
    return (_int(i, "dof[0]", where, 1, 6), _int(j, "dof[1]", where, 1, 6))


def _load_params(dof, body, rho, g, heading, log, where="load"):
    p = _S["gw_hydro_load_params"]()
    _check("gw_hydro_load_params_init", _c.gw_hydro_load_params_init(C.byref(p)))
    p.dof_i, p.dof_j = _dof_pair(dof, where)
    p.body = _int(body, "body", where, 0, _INT_MAX, _lib.ESIZE)
    p.rho, p.g = _real(rho, "rho", where, False), _real(g, "g", where, False)
    p.heading = math.nan if heading is None else _real(heading, "heading", where, False)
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
        body_i = _int(body_i, "body_i", "Bem.block", 0, _INT_MAX, _lib.ESIZE)
        body_j = _int(body_j, "body_j", "Bem.block", 0, _INT_MAX, _lib.ESIZE)
        if not (0 <= body_i < self.bodies and 0 <= body_j < self.bodies):
            _bad("Bem.block", "body indices are 0-based: this file has %d bod%s" %
                             (self.bodies, "y" if self.bodies == 1 else "ies"), _lib.ESIZE)
        s_i, s_j = slice(6 * body_i, 6 * body_i + 6), slice(6 * body_j, 6 * body_j + 6)
        return self.added_mass[:, s_i, s_j], self.damping[:, s_i, s_j]

    def pair(self, body=0, dof=(5, 5), heading=None):
        """One DOF pair of one body as a Hydro (gw_bem_pair): dof 1..6, body 0-based,
        heading [rad] of the excitation (None = the file's first)."""
        i, j = _dof_pair(dof, "Bem.pair")
        body = _int(body, "body", "Bem.pair", 0, _INT_MAX, _lib.ESIZE)
        if not 0 <= body < self.bodies:
            _bad("Bem.pair", "body %d: body indices are 0-based; this file has %d bod%s" %
                 (body, self.bodies, "y" if self.bodies == 1 else "ies"), _lib.ESIZE)
        h = C.c_void_p()
        hd = math.nan if heading is None else _real(heading, "heading", "Bem.pair", False)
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
    if _xr_dataset(path):
        return _bem_from_dataset(path)
    fpath = _path(path, "load_bem")
    log = _Log()
    p = _load_params(dof, 0, rho, g, None, log, "load_bem")
    b = C.c_void_p()
    _check("gw_bem_load", _c.gw_bem_load(fpath, C.byref(p), C.byref(b)), log, fpath.decode(errors="replace"))
    return Bem(b.value, log.messages)


def load_hydro(path, dof=(5, 5), body=0, rho=0.0, g=0.0, heading=None):
    """Reads a BEM data file (WAMIT, NEMOH, AQWA, Capytaine, CSV, ...: the
    format is detected from the content) and returns a Hydro of one pair.
    dof: (i, j), 1..6 (surge..yaw); body: 0-based; rho, g: for
    nondimensional formats (0 = the file's or 1025, 9.81); heading [rad] for
    the excitation (None = the file's first). The arrays come from the
    gw_bem bulk getters (one call per block, not one per row); a pair the
    file cannot give is refused by gw_hydro_load, whose log says why."""
    fpath = _path(path, "load_hydro")
    log = _Log()
    p = _load_params(dof, body, rho, g, heading, log, "load_hydro")
    b = C.c_void_p()
    st = _c.gw_bem_load(fpath, C.byref(p), C.byref(b))
    if st == 0:
        bem = Bem(b.value, log.messages)
        try:
            return bem.pair(body, dof, heading)
        except (Error, ValueError):
            pass  # refused: gw_hydro_load below logs the reason
    log = _Log()
    p = _load_params(dof, body, rho, g, heading, log, "load_hydro")
    h = C.c_void_p()
    st = _c.gw_hydro_load(fpath, C.byref(p), C.byref(h))
    _check("gw_hydro_load", st, log, fpath.decode(errors="replace"))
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
    w = "fit_radiation"
    p.order_min = _int(order_min, "order_min", w, 0, _INT_MAX)
    p.order_max = _int(order_max, "order_max", w, 0, _INT_MAX)
    p.iterations = _int(iterations, "iterations", w, 0, _INT_MAX)
    p.r2_min = _real(r2_min, "r2_min", w, False)
    p.omega_min, p.omega_max = _real(omega_min, "omega_min", w, False), _real(omega_max, "omega_max", w, False)
    if not isinstance(ainf, str) or ainf not in _AINF:
        _bad(w, "ainf: one of %s, not %r" % (", ".join(_AINF), ainf))
    p.ainf_mode = _AINF[ainf]
    p.enforce_stability, p.enforce_passivity = int(bool(enforce_stability)), int(bool(enforce_passivity))
    log = _Log()
    p.log = log.fn
    f = C.c_void_p()
    if not isinstance(hydro, Hydro) or not hydro._h:
        raise _lib.ArgTypeError(w, _lib.EINVAL, None, "hydro must be a Hydro (load_hydro, Bem.pair), not %s" %
                                type(hydro).__name__)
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
        w = "SeaState"
        if not isinstance(spectrum, str) or spectrum not in kinds:
            _bad(w, "spectrum: 'pm' or 'jonswap', not %r" % (spectrum,))
        p.spectrum = kinds[spectrum]
        p.hs, p.tp, p.gamma = _real(hs, "hs", w, False), _real(tp, "tp", w, False), _real(gamma, "gamma", w, False)
        p.components = _int(components, "components", w, 0, 1 << 24)
        p.omega_min, p.omega_max = _real(omega_min, "omega_min", w, False), _real(omega_max, "omega_max", w, False)
        p.seed = _int(seed, "seed", w, 0, 2 ** 64 - 1)
        self.hs, self.tp = p.hs, p.tp
        _check("gw_sea_params_check", _c.gw_sea_params_check(C.byref(p)), None,
               _sea_reason(p))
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
        if rao is not None and not isinstance(rao, Hydro):
            raise _lib.ArgTypeError("SeaState.wave", _lib.EINVAL, None, "rao must be a Hydro with excitation or "
                                    "None, not %s" % type(rao).__name__)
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
    """Sets the fields of a ctypes struct from a dict, checking each value against its
    C type (ctypes would wrap 2**40 into a c_int silently)."""
    if not isinstance(values, dict):
        raise _lib.ArgTypeError(what, _lib.EINVAL, None, "%s must be a dict of fields, not %s" %
                                (what, type(values).__name__))
    types = {k: t for k, t in struct._fields_ if k != "struct_size"}
    for k, v in values.items():
        if k in special:
            continue
        if k not in types:
            _bad(what, "unknown field %r (known: %s)" % (k, ", ".join(sorted(types))))
        t = types[k]
        where = "%s.%s" % (what, k)
        if t in (C.c_int,):
            v = _int(v, k, where, _lib.INT_MIN, _INT_MAX)
        elif t in (C.c_uint,):
            v = _int(v, k, where, 0, 2 ** 32 - 1)
        elif t in (C.c_size_t, C.c_ulonglong, C.c_ulong):
            v = _int(v, k, where, 0, 2 ** (8 * C.sizeof(t)) - 1)
        elif t in (C.c_double, C.c_float):
            v = _real(v, k, where, False)
        elif hasattr(t, "_length_"):
            a = np.asarray(v, dtype=float).ravel() if not isinstance(v, str) else None
            if a is None or a.size != t._length_:
                _bad(where, "%s needs %d numbers" % (k, t._length_), _lib.ESIZE)
            v = t(*a.tolist())
        setattr(struct, k, v)


def _enum(table, v, name, where):
    if isinstance(v, str):
        if v not in table:
            _bad(where, "%s: one of %s, not %r" % (name, ", ".join(repr(k) for k in table), v))
        return table[v]
    i = _int(v, name, where, _lib.INT_MIN, _INT_MAX)
    if i not in table.values():
        _bad(where, "%s: one of %s (or %s), not %d" % (name, ", ".join(repr(k) for k in table),
                                                        ", ".join(str(x) for x in table.values()), i))
    return i


def _gyro_struct(gyro, where="gyro"):
    if not isinstance(gyro, dict):
        raise _lib.ArgTypeError(where, _lib.EINVAL, None, "%s must be a dict of gw_gyro_params fields, not %s" %
                                (where, type(gyro).__name__))
    g = _S["gw_gyro_params"]()
    _c.gw_gyro_params_init(C.byref(g))
    gy = dict(gyro)
    if "model" in gy:
        gy["model"] = _enum(_MODELS, gy["model"], "model", where)
    if "spin_mode" in gy:
        gy["spin_mode"] = _enum(_SPIN, gy["spin_mode"], "spin_mode", where)
    _fill(g, gy, where)
    st = _c.gw_gyro_params_check(C.byref(g))
    if st:
        _check("gw_gyro_params_check", st, why=("gw_gyro_params_check_reason", g), fallback=lambda: _gyro_reason(g))
    return g


def _gyro_reason(g):
    for k in ("spin_inertia", "transverse_inertia", "spin_speed", "precession_limit"):
        v = getattr(g, k)
        if v != v:
            return "%s is NaN" % k
    if not g.spin_inertia > 0:
        return "spin_inertia = %g must be > 0 [kg m^2]" % g.spin_inertia
    if not g.transverse_inertia > 0:
        return "transverse_inertia = %g must be > 0 [kg m^2]" % g.transverse_inertia
    if any(not x >= 0 for x in g.gimbal_inertia):
        return "gimbal_inertia %s must be >= 0 [kg m^2]" % list(g.gimbal_inertia)
    if not g.precession_limit > 0:
        return "precession_limit = %g must be > 0 [rad]" % g.precession_limit
    if not math.isfinite(g.spin_speed):
        return "spin_speed = %g must be finite [rad/s]" % g.spin_speed
    return "gw_gyro_params_check refused the set (gyro.h lists the ranges)"


def _sea_reason(p):
    if not p.hs > 0:
        return "hs = %g must be > 0 [m]" % p.hs
    if not p.tp > 0:
        return "tp = %g must be > 0 [s]" % p.tp
    if p.spectrum == _layouts.GW_SPECTRUM_JONSWAP and not p.gamma >= 1:
        return "gamma = %g must be >= 1" % p.gamma
    if p.components < 1:
        return "components = %d must be >= 1" % p.components
    return "gw_sea_params_check refused the band or the components (sea.h lists the ranges)"


def _radiation_struct(r):
    s = _S["gw_radiation"]()
    if r is None:
        return s
    if isinstance(r, Radiation):
        return r._ss
    if not isinstance(r, dict):
        raise _lib.ArgTypeError("radiation", _lib.EINVAL, None, "radiation: a Radiation, a dict of A, B, C or None, "
                                "not %s" % type(r).__name__)
    if not all(k in r for k in ("A", "B", "C")):
        _bad("radiation", "the dict needs A, B and C (it has %s)" % ", ".join(map(str, r)))
    A, B, Cv = np.asarray(r["A"], float), np.asarray(r["B"], float).ravel(), np.asarray(r["C"], float).ravel()
    n = B.size
    if A.shape != (n, n) or Cv.size != n or n > MAX_RAD_ORDER:
        _bad("radiation", "radiation: A (n, n), B (n), C (n) with n <= %d" % MAX_RAD_ORDER)
    s.order = n
    s.a[: n * n] = A.ravel().tolist()
    s.b[:n] = B.tolist()
    s.c[:n] = Cv.tolist()
    return s


_SPRINGS = {"linear": _layouts.GW_PTO_SPRING_LINEAR, "sine": _layouts.GW_PTO_SPRING_SINE}


class PtoLaw:
    """The PTO torque law of pto.h (gw_pto_law), a value:

        T = sat_P(sat_T(-k s(eps) - c(eps) eps')),  s = eps ("linear") or sin(eps) ("sine"),
        c(eps) = c (1 + limit_gain u^3), u = max(0, (|eps| - limit_onset) limit_inv_span),
        |T| <= torque_max [N m], |T eps'| <= power_max [W].

    spring: "linear" or "sine"; stiffness k [N m/rad] (finite, any sign);
    damping c [N m s/rad] (>= 0, or < 0 with reactive=True: reactive control);
    torque_max, power_max: ratings (> 0, inf = none); limiting damping:
    limit_onset x0 [rad] (inf = none), limit_angle L [rad] (> x0; the library
    derives limit_inv_span = 1/(L - x0) wherever it takes the law, and the
    laws it reports, e.g. Body.pto_law(), carry the derived value; the
    attribute here stays as given) or, the v0.2 way,
    limit_inv_span [1/rad] by hand (limit_angle 0), limit_gain g_L (>= 0); or
    give precession_limit=L [rad] with limit_onset_ratio (x0/L, default 0.7)
    and limit_gain (default 50), as control.h's limiting damping. Checked at
    construction (gw_pto_law_check) with the field and the reason
    (gw_pto_law_check_reason, "law.damping: ...") in the error."""

    FIELDS = ("spring", "reactive", "stiffness", "damping", "torque_max", "power_max", "limit_onset",
              "limit_inv_span", "limit_gain", "limit_angle")

    def __init__(self, spring="linear", stiffness=0.0, damping=0.0, reactive=False, torque_max=math.inf,
                 power_max=math.inf, limit_onset=math.inf, limit_inv_span=0.0, limit_gain=None,
                 precession_limit=None, limit_onset_ratio=0.7, limit_angle=0.0):
        w = "PtoLaw"
        self.spring = spring if isinstance(spring, str) else {v: k for k, v in _SPRINGS.items()}.get(
            _enum(_SPRINGS, spring, "spring", w))
        _enum(_SPRINGS, self.spring, "spring", w)
        if not isinstance(reactive, (bool, int, np.bool_)) or isinstance(reactive, int) and reactive not in (0, 1):
            _bad(w, "reactive must be True/False (or 1/0), not %r" % (reactive,))
        self.reactive = bool(reactive)
        self.stiffness = _real(stiffness, "stiffness", w, False)
        self.damping = _real(damping, "damping", w, False)
        self.torque_max = _real(torque_max, "torque_max", w, False)
        self.power_max = _real(power_max, "power_max", w, False)
        if precession_limit is not None:
            L = _real(precession_limit, "precession_limit", w)
            r = _real(limit_onset_ratio, "limit_onset_ratio", w)
            if not L > 0:
                _bad(w, "precession_limit = %g must be > 0 [rad]" % L)
            if not 0 <= r < 1:
                _bad(w, "limit_onset_ratio = %g must be in [0, 1)" % r)
            self.limit_onset = r * L if r > 0 else 1e-300
            self.limit_angle = L
            self.limit_gain = 50.0 if limit_gain is None else _real(limit_gain, "limit_gain", w, False)
            self.limit_inv_span = 0.0  # derived by the library (below)
        else:
            self.limit_onset = _real(limit_onset, "limit_onset", w, False)
            self.limit_inv_span = _real(limit_inv_span, "limit_inv_span", w, False)
            self.limit_gain = 0.0 if limit_gain is None else _real(limit_gain, "limit_gain", w, False)
            self.limit_angle = _real(limit_angle, "limit_angle", w, False)
        self._law = self._build()

    def _build(self):
        law = _S["gw_pto_law"]()
        _c.gw_pto_law_init(C.byref(law))
        law.spring = _SPRINGS[self.spring]
        law.reactive = int(self.reactive)
        for k in self.FIELDS[2:]:
            setattr(law, k, getattr(self, k))
        st = _c.gw_pto_law_check(C.byref(law))
        if st:
            _check("gw_pto_law_check", st, why=("gw_pto_law_check_reason", law), fallback=self._reason)
        return law

    def _reason(self):
        for k in self.FIELDS[2:]:
            if getattr(self, k) != getattr(self, k):
                return "%s is NaN" % k
        if not math.isfinite(self.stiffness):
            return "stiffness = %g must be finite [N m/rad]" % self.stiffness
        if not math.isfinite(self.damping):
            return "damping = %g must be finite [N m s/rad]" % self.damping
        if self.damping < 0 and not self.reactive:
            return "damping = %g < 0 needs reactive=True (power fed into the gimbal on average)" % self.damping
        if not self.torque_max > 0:
            return "torque_max = %g must be > 0 [N m] (inf: no rating)" % self.torque_max
        if not self.power_max > 0:
            return "power_max = %g must be > 0 [W] (inf: no rating)" % self.power_max
        if not self.limit_onset > 0:
            return "limit_onset = %g must be > 0 [rad] or inf" % self.limit_onset
        if not (math.isfinite(self.limit_inv_span) and self.limit_inv_span >= 0):
            return "limit_inv_span = %g must be finite and >= 0 [1/rad]" % self.limit_inv_span
        if not (math.isfinite(self.limit_gain) and self.limit_gain >= 0):
            return "limit_gain = %g must be finite and >= 0" % self.limit_gain
        return "gw_pto_law_check refused the law (pto.h lists the ranges)"

    @classmethod
    def _from_struct(cls, law):
        o = cls.__new__(cls)
        o.spring = {v: k for k, v in _SPRINGS.items()}.get(law.spring, "linear")
        o.reactive = bool(law.reactive)
        for k in cls.FIELDS[2:]:
            setattr(o, k, getattr(law, k))
        o._law = law
        return o

    def as_dict(self):
        return {k: getattr(self, k) for k in self.FIELDS}

    def __eq__(self, other):
        return isinstance(other, PtoLaw) and self.as_dict() == other.as_dict()

    def __repr__(self):
        return "PtoLaw(%s)" % ", ".join("%s=%r" % kv for kv in self.as_dict().items())

    def torque(self, angle, rate):
        """T [N m] at precession angle [rad] and rate [rad/s] (gw_pto_law_torque), vectorised."""
        a, r = np.broadcast_arrays(np.asarray(angle, dtype=float), np.asarray(rate, dtype=float))
        out = np.empty(a.shape)
        t, cu = C.c_double(), C.c_double()
        for i in np.ndindex(a.shape):
            _check("gw_pto_law_torque", _c.gw_pto_law_torque(C.byref(self._law), float(a[i]), float(r[i]),
                                                               C.byref(t), C.byref(cu)))
            out[i] = t.value
        return out if out.ndim else float(out)

    def _params(self, where):
        """The gw_pto_params (k, c, torque_max) of a law that is one (for the linear analyses)."""
        if self.damping < 0 or self.spring != "linear" or math.isfinite(self.power_max) or \
                math.isfinite(self.limit_onset) and self.limit_gain > 0:
            _bad(where, "the linear analyses take a linear spring-damper (c >= 0, no power rating, no limiting "
                        "damping): %r is not one" % (self,))
        p = _S["gw_pto_params"]()
        _c.gw_pto_params_init(C.byref(p))
        p.stiffness, p.damping, p.torque_max = self.stiffness, self.damping, self.torque_max
        return p


def _as_law(pto, where):
    """PtoLaw from a PtoLaw, a dict of its arguments, or None (free gimbal)."""
    if pto is None or isinstance(pto, PtoLaw):
        return pto
    if isinstance(pto, dict):
        try:
            return PtoLaw(**pto)
        except TypeError as e:
            if isinstance(e, Error):
                raise
            _bad(where, "pto: %s (PtoLaw takes %s)" % (e, ", ".join(PtoLaw.FIELDS)))
    raise _lib.ArgTypeError(where, _lib.EINVAL, None, "pto must be a PtoLaw, a dict or None, not %s" %
                            type(pto).__name__)


class Simulator:
    """The pitch-only simulator (gw_sim): hull + optional gyro + PTO, fixed-step RK4.

    hull: dict of gw_hull_params fields (inertia, a_inf, restoring,
    linear_damping) and 'radiation' (a Radiation, a dict with A, B, C, or None);
    gyro: dict of gw_gyro_params fields (spin_inertia, transverse_inertia,
    gimbal_inertia (3), spin_speed, model 'full'/'reduced'/'linear',
    spin_mode 'held'/'free', precession_limit) or None for the hull alone;
    pto: a PtoLaw (linear or sine spring, reactive damping, ratings, limiting
    damping), a dict of PtoLaw arguments (stiffness, damping, torque_max, ...)
    or None (free gimbal); wave: components
    [(amplitude N m, omega rad/s, phase rad), ...] (M = sum a cos(w t + p))
    or None (then only set_moment() drives the hull); dt [s]; the initial
    state pitch0, pitch_rate0, precession0, precession_rate0; losses: dict
    of gw_sim_loss_params fields or None; quadratic_damping: the hull's
    drag coefficient b_q [N m s^2/rad^2] (set_quadratic_damping).

    For learning controllers: step() advances and returns the channels,
    set_moment()/set_pto_torque() are the actions (held over the steps),
    save_state()/restore_state() snapshot the simulator.
    """

    def __init__(self, hull, gyro=None, pto=None, wave=None, dt=0.01, pitch0=0.0, pitch_rate0=0.0,
                 precession0=0.0, precession_rate0=0.0, losses=None, quadratic_damping=0.0):
        W = "Simulator"
        sp = _S["gw_sim_params"]()
        _c.gw_sim_params_init(C.byref(sp))
        sp.dt, sp.pitch0, sp.pitch_rate0 = _real(dt, "dt", W, False), _real(pitch0, "pitch0", W, False), \
            _real(pitch_rate0, "pitch_rate0", W, False)
        sp.precession0 = _real(precession0, "precession0", W, False)
        sp.precession_rate0 = _real(precession_rate0, "precession_rate0", W, False)
        h = _S["gw_hull_params"]()
        _c.gw_hull_params_init(C.byref(h))
        _fill(h, hull, "hull", special=("radiation",))
        h.radiation = _radiation_struct(hull.get("radiation"))
        g = None if gyro is None else _gyro_struct(gyro)
        law = _as_law(pto, W)
        w = None
        if wave is not None:
            comps = np.asarray(wave, dtype=float)
            if comps.size % 3 or comps.ndim > 2 or comps.ndim == 2 and comps.shape[1] != 3:
                _bad(W, "wave: rows of (amplitude, omega, phase), not an array of shape %s" % (comps.shape,),
                     _lib.ESIZE)
            comps = comps.reshape(-1, 3)
            self._wbuf = (_S["gw_wave_component"] * len(comps))(*[tuple(c) for c in comps])
            w = _S["gw_wave"](len(comps), self._wbuf)
        s = C.c_void_p()
        self._s = None
        _check("gw_sim_create", _c.gw_sim_create(C.byref(sp), C.byref(h), g, None, w, C.byref(s)), None,
               "hull %s, dt %g" % ({k: getattr(h, k) for k in ("inertia", "a_inf", "restoring", "linear_damping")},
                                   sp.dt), why=("gw_sim_check_reason", sp, h, g, None, w))
        self._s = s
        if law is not None:
            if g is None:
                _bad(W, "a PTO law needs a gyro")
            self.set_pto_law(law)
        self.dt = float(dt)
        self._all = (1 << len(CHANNELS)) - 1
        self._row = np.empty(len(CHANNELS))
        self._bq = 0.0
        if losses is not None:
            self.set_losses(**losses)
        if quadratic_damping:
            self.set_quadratic_damping(quadratic_damping)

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
        """Advances n steps of dt (an int >= 0); returns state()."""
        _check("gw_sim_step", _c.gw_sim_step(self._s, _int(n, "n", "Simulator.step", 0, _lib.SIZE_MAX)))
        return self.state()

    def step_fast(self, n=1):
        """Advances n steps without sampling (returns None): the cheapest step for control loops."""
        _check("gw_sim_step", _c.gw_sim_step(self._s, _int(n, "n", "Simulator.step", 0, _lib.SIZE_MAX)))

    def run(self, t_end, every=1, channels=None, include_start=True):
        """Advances to t_end [s] (rounded to whole steps) with one gw_sim_run
        call and returns {channel: numpy array} sampled every `every` steps
        (plus the start when include_start). channels: names (default all)."""
        names = list(CHANNELS) if channels is None else list(channels)
        for c in names:
            if c not in CHANNELS:
                _bad("Simulator.run", "unknown channel %r (known: %s)" % (c, ", ".join(CHANNELS)))
        mask = 0
        for c in names:
            mask |= 1 << CHANNELS.index(c)
        order = [c for c in CHANNELS if mask >> CHANNELS.index(c) & 1]
        nsteps = int(round((_real(t_end, "t_end", "Simulator.run") - self.t) / self.dt))
        if nsteps < 0:
            _bad("Simulator.run", "t_end %g is before the simulator's time %g" % (t_end, self.t))
        every = _int(every, "every", "Simulator.run", 1, _lib.SIZE_MAX)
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
        _check("gw_sim_set_moment", _c.gw_sim_set_moment(self._s, _real(m, "m", "Simulator.set_moment", False)))

    def set_pto_torque(self, torque):
        """Commanded PTO torque [N m], held over the following steps (added to the PTO law)."""
        _check("gw_sim_set_pto_torque", _c.gw_sim_set_pto_torque(
            self._s, _real(torque, "torque", "Simulator.set_pto_torque", False)))

    def set_pto(self, stiffness, damping, torque_max=math.inf):
        """A linear spring-damper law (as PtoLaw(stiffness=, damping=, torque_max=))."""
        self.set_pto_law(PtoLaw(stiffness=stiffness, damping=damping, torque_max=torque_max))

    def set_pto_law(self, law):
        """The PTO law from the next step (a PtoLaw or a dict of its arguments; None: free gimbal)."""
        law = _as_law(law, "Simulator.set_pto_law")
        if law is None:
            law = PtoLaw()
        _check("gw_sim_set_pto_law", _c.gw_sim_set_pto_law(self._s, C.byref(law._law)),
               why=("gw_pto_law_check_reason", law._law))

    @property
    def pto_law(self):
        """The PTO law in effect (gw_sim_get_pto_law), as a PtoLaw."""
        law = _S["gw_pto_law"]()
        _c.gw_pto_law_init(C.byref(law))
        _check("gw_sim_get_pto_law", _c.gw_sim_get_pto_law(self._s, C.byref(law)))
        return PtoLaw._from_struct(law)

    def power(self):
        """Mechanical and electrical power [W] and energies [J] now (gw_sim_get_power) as a dict;
        net_electrical_power is the generator's output minus the spin motor's input."""
        e = _out("gw_sim_power")
        _check("gw_sim_get_power", _c.gw_sim_get_power(self._s, C.byref(e)))
        return {k: getattr(e, k) for k, _ in e._fields_ if k != "struct_size"}

    def set_endstop(self, stiffness, damping):
        """End-stop constants of the precession axis (gw_sim_set_endstop): k [N m/rad] > 0, beta [s/rad] >= 0."""
        w = "Simulator.set_endstop"
        _check("gw_sim_set_endstop", _c.gw_sim_set_endstop(self._s, _real(stiffness, "stiffness", w, False),
                                                             _real(damping, "damping", w, False)))

    def endstop(self):
        """The end stop (gw_sim_get_endstop): {'stiffness' [N m/rad], 'damping' [s/rad],
        'torque' (now) [N m], 'energy' (dissipated since t = 0) [J]}."""
        v = [C.c_double() for _ in range(4)]
        _check("gw_sim_get_endstop", _c.gw_sim_get_endstop(self._s, *[C.byref(x) for x in v]))
        return dict(zip(("stiffness", "damping", "torque", "energy"), (x.value for x in v)))

    def set_losses(self, **fields):
        """Losses from the next step (gw_sim_set_losses): gw_sim_loss_params fields
        generator_efficiency, motor_efficiency, bearing_viscous [N m s/rad],
        bearing_coulomb [N m], coulomb_smoothing [rad/s]."""
        p = _S["gw_sim_loss_params"]()
        _c.gw_sim_loss_params_init(C.byref(p))
        _fill(p, fields, "losses")
        _check("gw_sim_set_losses", _c.gw_sim_set_losses(self._s, C.byref(p)),
               why=("gw_sim_loss_params_check_reason", p))

    def set_quadratic_damping(self, b_q):
        """Quadratic hull damping b_q [N m s^2/rad^2] >= 0: a moment -b_q |delta'| delta'
        (viscous drag, physics.md section 10) from the next step
        (gw_sim_set_quadratic_damping). Its dissipation is energy()['drag_loss'].
        Kept across reset(); 0 by default."""
        w = "Simulator.set_quadratic_damping"
        v = _real(b_q, "b_q", w)
        _check("gw_sim_set_quadratic_damping", _c.gw_sim_set_quadratic_damping(self._s, v), None,
               None if v >= 0 else "b_q = %g must be >= 0 [N m s^2/rad^2]" % v)
        self._bq = v

    @property
    def quadratic_damping(self):
        """The quadratic hull damping last set [N m s^2/rad^2] (0 by default)."""
        return self._bq

    def stats(self):
        """Integrator statistics since creation or reset() (gw_sim_get_stats): steps,
        substeps, max_substeps_in_step, resubstepped_damping (stiff PTO damping or drag),
        resubstepped_stop, resubstepped_saturation, rk4_steps (ints)."""
        e = _out("gw_step_stats")
        _check("gw_sim_get_stats", _c.gw_sim_get_stats(self._s, C.byref(e)))
        return {n: int(getattr(e, n)) for n in _layouts.STEP_STATS_FIELDS}

    def reset(self):
        """Back to t = 0, the initial state and zero energy integrals; clears every held
        input (external moment and commanded PTO torque back to 0). The PTO law, the losses,
        the end stop and the quadratic damping (parameters, not inputs) stay as set."""
        _check("gw_sim_reset", _c.gw_sim_reset(self._s))
        _check("gw_sim_set_moment", _c.gw_sim_set_moment(self._s, 0.0))
        _check("gw_sim_set_pto_torque", _c.gw_sim_set_pto_torque(self._s, 0.0))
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
        if not isinstance(data, (bytes, bytearray, memoryview)):
            raise _lib.ArgTypeError("Simulator.restore_state", _lib.EINVAL, None, "data must be bytes from "
                                    "save_state(), not %s" % type(data).__name__)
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
    g = _gyro_struct(gyro)
    k = C.c_double()
    _check("gw_pto_resonant_stiffness", _c.gw_pto_resonant_stiffness(
        C.byref(g), _real(omega, "omega", "resonant_stiffness", False), C.byref(k)))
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


# ---- Capytaine xarray Datasets -------------------------------------------------------------
def _xr_dataset(obj):
    return hasattr(obj, "to_netcdf") and hasattr(obj, "data_vars")


def _bem_from_dataset(ds):
    """A Capytaine xarray Dataset (e.g. capytaine's assemble_dataset) read through
    the library's Capytaine NetCDF reader: written to a temporary file first, complex
    variables split on a 'complex' dimension (re, im) as Capytaine does."""
    import tempfile
    import os
    out = ds.copy()
    for name in list(out.data_vars):
        v = out[name]
        if np.iscomplexobj(v.values):
            import xarray
            out[name] = xarray.concat([v.real, v.imag], dim="complex").assign_coords(complex=["re", "im"])
    with tempfile.TemporaryDirectory() as d:
        f = os.path.join(d, "dataset.nc")
        for k in list(out.attrs):  # NetCDF attributes must be plain values
            if not isinstance(out.attrs[k], (str, int, float, np.number, np.ndarray)):
                out.attrs[k] = str(out.attrs[k])
        out.to_netcdf(f)
        return load_bem(f)


# ---- six DOF: MIMO radiation, sea states, the body -----------------------------------------------
DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
DOF_UNITS = ("m", "m", "m", "rad", "rad", "rad")


def dof_mask(dofs):
    """GW_DOF_* mask from "all", an int mask, or names/1-based numbers of DOFs."""
    w = "dof_mask"
    if isinstance(dofs, str):
        if dofs == "all":
            return 0x3F
        dofs = [dofs]
    if isinstance(dofs, (int, np.integer)) and not isinstance(dofs, bool):
        m = _int(dofs, "dof mask", w, 1, 0x3F)
        return m
    m = 0
    try:
        items = list(dofs)
    except TypeError:
        raise _lib.ArgTypeError(w, _lib.EINVAL, None, "dofs: 'all', a mask or DOF names, not %r" % (dofs,))
    for d in items:
        if isinstance(d, str):
            if d not in DOFS:
                _bad(w, "unknown DOF %r (DOFs: %s)" % (d, ", ".join(DOFS)))
            m |= 1 << DOFS.index(d)
        else:
            m |= 1 << (_int(d, "DOF number", w, 1, 6) - 1)
    if not m:
        _bad(w, "no DOF given")
    return m


class MimoRadiation:
    """Whole-body MIMO radiation of one body (gw_radfit_identify_body):
    order (states), A (order, order), B (order, 6), C (6, order) with
    C (sI - A)^-1 B = K(s); a_inf (6, 6) the A_inf the fit used; margin (MIMO
    passivity margin, >= 0 when passive); quality {(i, j): dict} per fitted
    pair (1-based DOFs, i <= j; dropped pairs absent); log: the fit's report."""

    def __init__(self, handle, log=()):
        self._f = C.c_void_p(handle)
        self.log = list(log)
        v = _S["gw_radiation_mimo"]()
        v.struct_size = C.sizeof(v)
        _check("gw_radfit_mimo_radiation", _c.gw_radfit_mimo_radiation(self._f, C.byref(v)))
        self._view = v
        n = int(v.order)
        self.order = n
        self.A = np.ctypeslib.as_array(v.a, (n, n)).copy() if n else np.zeros((0, 0))
        self.B = np.ctypeslib.as_array(v.b, (n, 6)).copy() if n else np.zeros((0, 6))
        self.C = np.ctypeslib.as_array(v.c, (6, n)).copy() if n else np.zeros((6, 0))
        a = np.empty(36)
        _check("gw_radfit_mimo_ainf", _c.gw_radfit_mimo_ainf(self._f, _ptr(a)))
        self.a_inf = a.reshape(6, 6)
        m = C.c_double()
        _check("gw_radfit_mimo_margin", _c.gw_radfit_mimo_margin(self._f, C.byref(m)))
        self.margin = m.value
        self.quality = {}
        for i in range(1, 7):
            for j in range(i, 7):
                q = _out("gw_radfit_quality")
                if _c.gw_radfit_mimo_pair_quality(self._f, i, j, C.byref(q)) == 0:
                    self.quality[(i, j)] = {k: getattr(q, k) for k, _ in q._fields_ if k != "struct_size"}

    def kernel(self, omega):
        """K(jw) = B(w) + jw (A(w) - A_inf) as complex (..., 6, 6) [SI]."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        out = np.empty(w.shape + (6, 6), dtype=complex)
        re, im = np.empty(36), np.empty(36)
        for i, x in np.ndenumerate(w):
            _check("gw_radfit_mimo_eval", _c.gw_radfit_mimo_eval(self._f, float(x), _ptr(re), _ptr(im)))
            out[i] = (re + 1j * im).reshape(6, 6)
        return out if np.ndim(omega) else out[0]

    def __del__(self):
        if getattr(self, "_f", None) and _c is not None:
            _c.gw_radfit_mimo_free(self._f)
            self._f = None

    def __repr__(self):
        return "MimoRadiation(%d states, %d pairs, margin %.3g)" % (self.order, len(self.quality), self.margin)


def _radfit_params(where, order_min=2, order_max=12, r2_min=0.99, iterations=20, omega_min=0.0, omega_max=0.0,
                   ainf="auto", enforce_stability=True, enforce_passivity=True):
    p = _S["gw_radfit_params"]()
    _check("gw_radfit_params_init", _c.gw_radfit_params_init(C.byref(p)))
    p.order_min = _int(order_min, "order_min", where, 0, _INT_MAX)
    p.order_max = _int(order_max, "order_max", where, 0, _INT_MAX)
    p.iterations = _int(iterations, "iterations", where, 0, _INT_MAX)
    p.r2_min = _real(r2_min, "r2_min", where, False)
    p.omega_min = _real(omega_min, "omega_min", where, False)
    p.omega_max = _real(omega_max, "omega_max", where, False)
    if not isinstance(ainf, str) or ainf not in _AINF:
        _bad(where, "ainf: one of %s, not %r" % (", ".join(_AINF), ainf))
    p.ainf_mode = _AINF[ainf]
    p.enforce_stability, p.enforce_passivity = int(bool(enforce_stability)), int(bool(enforce_passivity))
    return p


def fit_body_radiation(bem, body=0, dofs="all", **options):
    """Whole-body (MIMO) radiation fit of one body of a Bem (gw_radfit_identify_body):
    every significant pair of the active DOFs, passive. options as fit_radiation
    (order_min, order_max, r2_min, iterations, omega_min, omega_max, ainf,
    enforce_stability, enforce_passivity). Returns a MimoRadiation."""
    w = "fit_body_radiation"
    if not isinstance(bem, Bem) or not bem._b:
        raise _lib.ArgTypeError(w, _lib.EINVAL, None, "bem must be a Bem (load_bem), not %s" % type(bem).__name__)
    p = _radfit_params(w, **options)
    log = _Log()
    p.log = log.fn
    body = _int(body, "body", w, 0, _lib.SIZE_MAX, _lib.ESIZE)
    f = C.c_void_p()
    _check("gw_radfit_identify_body", _c.gw_radfit_identify_body(bem._b, body, dof_mask(dofs), C.byref(p),
                                                                 C.byref(f)), log)
    return MimoRadiation(f.value, log.messages)


class BodyWave:
    """Per-DOF excitation of a Body: f_i(t) = sum_k amplitude[k, i] cos(omega[k] t + phase[k, i]),
    omega (n,) [rad/s], amplitude (n, 6) [N, N m], phase (n, 6) [rad]."""

    def __init__(self, omega, amplitude, phase):
        w = "BodyWave"
        self.omega = np.ascontiguousarray(omega, dtype=float).ravel()
        n = self.omega.size
        self.amplitude = np.ascontiguousarray(amplitude, dtype=float)
        self.phase = np.ascontiguousarray(phase, dtype=float)
        if self.amplitude.shape != (n, 6) or self.phase.shape != (n, 6):
            _bad(w, "amplitude and phase must be (%d, 6) arrays, not %s and %s" %
                 (n, self.amplitude.shape, self.phase.shape), _lib.ESIZE)
        self._s = _S["gw_body_wave"](C.sizeof(_S["gw_body_wave"]), n, _ptr(self.omega), _ptr(self.amplitude),
                                     _ptr(self.phase))

    @classmethod
    def regular(cls, omega, excitation, amplitude=1.0):
        """A regular wave of amplitude [m] at omega [rad/s] from the excitation phasor per
        metre (6 complex values [N/m, N m/m], e^{+iwt})."""
        x = np.asarray(excitation, dtype=complex).ravel()
        if x.size != 6:
            _bad("BodyWave.regular", "excitation: 6 complex values", _lib.ESIZE)
        a = _real(amplitude, "amplitude", "BodyWave.regular")
        return cls([_real(omega, "omega", "BodyWave.regular")], [a * np.abs(x)], [np.angle(x)])

    def __len__(self):
        return self.omega.size


def body_sea_wave(sea, omega, excitation):
    """Irregular six-DOF excitation (gw_body_sea_wave): the wave components of
    SeaState sea (the same as SeaState.wave for the same parameters) through the
    per-DOF excitation RAO excitation (nfreq, 6) complex per metre at omega
    (nfreq,) [rad/s] (e.g. Bem.excitation[heading] and Bem.omega). Returns a BodyWave."""
    w = "body_sea_wave"
    if not isinstance(sea, SeaState):
        raise _lib.ArgTypeError(w, _lib.EINVAL, None, "sea must be a SeaState, not %s" % type(sea).__name__)
    om = _f64(omega, "omega")
    x = np.asarray(excitation, dtype=complex)
    if x.shape != (om.size, 6):
        _bad(w, "excitation must be (%d, 6) complex, not %s" % (om.size, x.shape), _lib.ESIZE)
    re, im = np.ascontiguousarray(x.real), np.ascontiguousarray(x.imag)
    n = int(sea._p.components)
    wo, amp, ph = np.empty(n), np.empty((n, 6)), np.empty((n, 6))
    out = _S["gw_body_wave"]()
    out.struct_size = C.sizeof(out)
    _check("gw_body_sea_wave", _c.gw_body_sea_wave(C.byref(sea._p), om.size, _ptr(om), _ptr(re), _ptr(im),
                                                   _ptr(wo), _ptr(amp), _ptr(ph), n, C.byref(out)), None,
           "band %s rad/s, RAO %.4g..%.4g rad/s" % (sea.band(), om[0], om[-1]))
    k = int(out.n)
    return BodyWave(wo[:k], amp[:k], ph[:k])


def _mat(v, name, where, n=6):
    a = np.asarray(0.0 if v is None else v, dtype=float)
    if a.ndim == 0:
        a = np.eye(n) * float(a) if v is not None and a != 0 else np.zeros((n, n))
    elif a.ndim == 1 and a.size == n:
        a = np.diag(a)
    if a.shape != (n, n):
        _bad(where, "%s must be a (%d, %d) matrix, its diagonal (%d) or a scalar, not shape %s" %
             (name, n, n, n, a.shape), _lib.ESIZE)
    return a


class Unit:
    """One gyro unit on a Body: gyro (dict of gw_gyro_params fields, as Simulator's),
    pto (PtoLaw, dict of its arguments, or None: free gimbal), mount (3x3 rotation
    R_u: columns = precession axis, second axis, spin axis at eps = 0 in hull axes;
    default identity), initial precession [rad] and precession_rate [rad/s],
    controller (dict of gw_control_params fields, optional 'hull' dict for
    TRACKING; mode 'fixed'/'tracking'), or None."""

    def __init__(self, gyro, pto=None, mount=None, precession=0.0, precession_rate=0.0, controller=None):
        w = "Unit"
        self._g = _gyro_struct(gyro, "Unit.gyro")
        self.gyro = dict(gyro)
        self.pto = _as_law(pto, w)
        m = np.eye(3) if mount is None else np.asarray(mount, dtype=float)
        if m.shape != (3, 3):
            _bad(w, "mount must be a 3x3 rotation matrix, not shape %s" % (m.shape,), _lib.ESIZE)
        self.mount = m
        self.precession = _real(precession, "precession", w)
        self.precession_rate = _real(precession_rate, "precession_rate", w)
        if controller is not None and not isinstance(controller, dict):
            raise _lib.ArgTypeError(w, _lib.EINVAL, None, "controller: a dict of gw_control_params fields")
        self.controller = controller

    def _params(self, with_pto):
        u = _S["gw_unit_params"]()
        _c.gw_unit_params_init(C.byref(u))
        u.gyro = C.pointer(self._g)
        if with_pto and self.pto is not None:
            self._pp = self.pto._params("linear analysis")
            u.pto = C.pointer(self._pp)
        u.mount[:] = self.mount.ravel().tolist()
        return u


def twin_mounts():
    """The mounts of a counter-rotating twin pair: identity and diag(1, -1, -1)
    (the second unit precesses about the same axis, spins the other way)."""
    return [np.eye(3), np.diag([1.0, -1.0, -1.0])]


_BODY_CH = (("t", 1), ("x", 6), ("v", 6), ("precession", "u"), ("precession_rate", "u"), ("spin_rate", "u"),
            ("pto_torque", "u"), ("pto_power", "u"), ("motor_torque", "u"), ("moment_on_hull", "3u"),
            ("excitation_work", 1), ("external_work", 1), ("pto_energy", 1), ("radiated_energy", 1),
            ("damping_loss", 1), ("restoring_work", 1), ("motor_work", 1), ("endstop_loss", 1),
            ("friction_loss", 1), ("mechanical_energy", 1))
BODY_CHANNELS = tuple(c for c, _ in _BODY_CH)
_CONTROL_MODES = {"fixed": _layouts.GW_CONTROL_FIXED, "tracking": _layouts.GW_CONTROL_TRACKING}
_CONTROL_SOURCES = {"pitch_rate": _layouts.GW_CONTROL_SOURCE_PITCH_RATE,
                    "precession_rate": _layouts.GW_CONTROL_SOURCE_PRECESSION_RATE}


class Body:
    """The six-DOF hull with gyro units (gw_body_sim), fixed-step RK4, SI about the
    BEM reference point, DOFs surge, sway, heave [m], roll, pitch, yaw [rad]:

        (M + A_inf) v' + mu + B_v v + C x = f_exc + f_ext + sum_u f_u   (docs/body.md)

    mass, a_inf, restoring, damping: (6, 6) [kg, kg m, kg m^2], [N/m, N/rad, N m/rad],
    [N s/m, N m s/rad] (or their diagonal, or a scalar); a_inf None takes the
    radiation's (MimoRadiation.a_inf); radiation: a MimoRadiation, a dict of A
    (n, n), B (n, 6), C (6, n), or None; dofs: active DOFs ("all", names, a
    GW_DOF_* mask); units: Unit list (0..4); wave: BodyWave or None; dt [s];
    x0, v0: initial displacements and velocities (6).

    step(n), run(t_end, every, channels) (one gw_body_sim_run call: dict of numpy
    arrays; per-unit channels (rows, nunits)), state(), unit(u), energy(),
    power(u) (u None: the sums over the units, the vehicle's net electrical power),
    stats() (integrator statistics), save_state()/restore_state(), reset()
    (clears every held input), set_force(f), set_pto_law(u, law), pto_law(u),
    set_pto_torque(u, T), set_losses(u, ...), set_endstop(u, k, beta),
    endstop(u), set_quadratic_damping(b_q) (6 per-DOF drag coefficients,
    also the quadratic_damping argument); the linear
    analyses linear_response(omega, excitation), linear_sea_power(wave),
    eigenvalues(), stability() (units with LINEAR equations)."""

    def __init__(self, mass, a_inf=None, restoring=None, damping=None, radiation=None, dofs="all", units=(),
                 wave=None, dt=0.01, x0=None, v0=None, quadratic_damping=None):
        W = "Body"
        self._s = None
        self._ctrl = []
        b = _S["gw_body_params"]()
        _c.gw_body_params_init(C.byref(b))
        b.dof_mask = dof_mask(dofs)
        self.dof_mask = b.dof_mask
        if a_inf is None and isinstance(radiation, MimoRadiation):
            a_inf = radiation.a_inf
        self.mass = _mat(mass, "mass", W)
        self.a_inf = _mat(a_inf, "a_inf", W)
        self.restoring = _mat(restoring, "restoring", W)
        self.damping = _mat(damping, "damping", W)
        for k in ("mass", "a_inf", "restoring", "damping"):
            getattr(b, k)[:] = getattr(self, k).ravel().tolist()
        self.radiation = radiation
        self._rad = None
        if isinstance(radiation, MimoRadiation):
            self._rad = _S["gw_radiation_mimo"](C.sizeof(_S["gw_radiation_mimo"]), radiation.order,
                                                radiation._view.a, radiation._view.b, radiation._view.c)
            self._radref = radiation
        elif isinstance(radiation, dict):
            if not all(k in radiation for k in ("A", "B", "C")):
                _bad(W, "radiation: the dict needs A, B and C (it has %s)" % ", ".join(map(str, radiation)))
            A = np.ascontiguousarray(radiation["A"], dtype=float)
            n = A.shape[0] if A.ndim == 2 else -1
            Bm = np.ascontiguousarray(radiation["B"], dtype=float)
            Cm = np.ascontiguousarray(radiation["C"], dtype=float)
            if A.shape != (n, n) or Bm.shape != (n, 6) or Cm.shape != (6, n):
                _bad(W, "radiation: A (n, n), B (n, 6), C (6, n)", _lib.ESIZE)
            self._radref = (A, Bm, Cm)
            self._rad = _S["gw_radiation_mimo"](C.sizeof(_S["gw_radiation_mimo"]), n, _ptr(A), _ptr(Bm), _ptr(Cm))
        elif radiation is not None:
            raise _lib.ArgTypeError(W, _lib.EINVAL, None, "radiation: a MimoRadiation, a dict or None, not %s" %
                                    type(radiation).__name__)
        if self._rad is not None:
            b.radiation = C.pointer(self._rad)
        self._b = b
        st = _c.gw_body_params_check(C.byref(b))
        if st:
            _check("gw_body_params_check", st, why=("gw_body_params_check_reason", b), fallback=self._body_reason)
        units = list(units)
        if len(units) > _layouts.MAX_UNITS:
            _bad(W, "at most %d units, not %d" % (_layouts.MAX_UNITS, len(units)), _lib.ESIZE)
        for u in units:
            if not isinstance(u, Unit):
                raise _lib.ArgTypeError(W, _lib.EINVAL, None, "units: Unit objects, not %s" % type(u).__name__)
        self.units = units
        nu = len(units)
        self.nunits = nu
        self._uarr = (_S["gw_unit_params"] * max(nu, 1))()
        for k, u in enumerate(units):
            self._uarr[k] = u._params(False)
            st = _c.gw_unit_params_check(C.byref(self._uarr[k]))
            if st:
                _check("gw_unit_params_check", st, None, "unit %d" % k,
                       why=("gw_unit_params_check_reason", self._uarr[k]),
                       fallback="mount must be a rotation (orthonormal, det +1) to 1e-9: %s" % (u.mount.tolist(),))
        if wave is not None and not isinstance(wave, BodyWave):
            raise _lib.ArgTypeError(W, _lib.EINVAL, None, "wave: a BodyWave or None, not %s" % type(wave).__name__)
        self.wave = wave
        sp = _S["gw_sim_params"]()
        _c.gw_sim_params_init(C.byref(sp))
        sp.dt = _real(dt, "dt", W, False)
        if not (sp.dt > 0 and math.isfinite(sp.dt)):
            _bad(W, "dt = %g must be finite and > 0 [s]" % sp.dt)
        self.dt = sp.dt
        s = C.c_void_p()
        _check("gw_body_sim_create", _c.gw_body_sim_create(C.byref(sp), C.byref(b), self._uarr if nu else None, nu,
                                                           C.byref(wave._s) if wave is not None else None,
                                                           C.byref(s)),
               why=("gw_body_sim_check_reason", sp, b, self._uarr if nu else None, nu,
                    wave._s if wave is not None else None))
        self._s = s
        self._bq = np.zeros(6)
        if quadratic_damping is not None:
            self.set_quadratic_damping(quadratic_damping)
        if x0 is not None or v0 is not None:
            self.set_state(np.zeros(6) if x0 is None else x0, np.zeros(6) if v0 is None else v0)
        for k, u in enumerate(units):
            if u.pto is not None:
                self.set_pto_law(k, u.pto)
            if u.precession or u.precession_rate:
                _check("gw_body_sim_set_unit_state", _c.gw_body_sim_set_unit_state(s, k, u.precession,
                                                                                   u.precession_rate))
            if u.controller is not None:
                self.set_controller(k, u.controller)
        # channels
        self._cols = {}
        col = 0
        for name, wdt in _BODY_CH:
            n = {1: 1, 6: 6, "u": nu, "3u": 3 * nu}[wdt]
            self._cols[name] = (col, n, wdt)
            col += n
        self._width = col
        self._fst = _out("gw_body_state")
        self._f6 = np.zeros(6)

    def _body_reason(self):
        m = self.dof_mask
        act = [i for i in range(6) if m >> i & 1]
        for k in ("mass", "a_inf", "restoring", "damping"):
            if not np.all(np.isfinite(getattr(self, k))):
                return "%s has NaN/Inf" % k
        for k in ("mass", "a_inf"):
            a = getattr(self, k)
            if np.max(np.abs(a - a.T)) > 1e-9 * max(np.max(np.abs(a)), 1e-300):
                return "%s is not symmetric to 1e-9 of its largest entry" % k
        if any(self.mass[i, i] < 0 for i in act):
            return "mass has a negative diagonal on an active DOF"
        g = (self.mass + self.a_inf)[np.ix_(act, act)]
        if np.any(np.linalg.eigvalsh((g + g.T) / 2) <= 0):
            return "M + A_inf is not positive definite on the active DOFs %s" % [DOFS[i] for i in act]
        return "gw_body_params_check refused the hull (radiation arrays or sizes; body.h lists the rules)"

    def __del__(self):
        if getattr(self, "_s", None) and _c is not None:
            _c.gw_body_sim_free(self._s)
            self._s = None
        for c in getattr(self, "_ctrl", []):
            if c and _c is not None:
                _c.gw_control_free(c)
        self._ctrl = []

    # ---- inputs ----
    def _unit_index(self, u, where):
        return _int(u, "unit", where, 0, max(self.nunits - 1, 0) if self.nunits else -1, _lib.ESIZE)

    def set_force(self, f):
        """External force/moment on the six DOFs [N, N m], held until the next call (added to the wave)."""
        a = np.ascontiguousarray(f, dtype=float).ravel()
        if a.size != 6:
            _bad("Body.set_force", "f: 6 values [N, N, N, N m, N m, N m]", _lib.ESIZE)
        _check("gw_body_sim_set_force", _c.gw_body_sim_set_force(self._s, _ptr(a)))

    def set_pto_law(self, u, law):
        """Unit u's PTO law from the next step (PtoLaw, dict of its arguments, None = free gimbal)."""
        w = "Body.set_pto_law"
        u = self._unit_index(u, w)
        law = _as_law(law, w)
        _check("gw_body_sim_set_pto_law", _c.gw_body_sim_set_pto_law(self._s, u, None if law is None else
                                                                     C.byref(law._law)),
               why=None if law is None else ("gw_pto_law_check_reason", law._law))

    def pto_law(self, u=0):
        """Unit u's PTO law in effect (a PtoLaw)."""
        u = self._unit_index(u, "Body.pto_law")
        law = _S["gw_pto_law"]()
        _c.gw_pto_law_init(C.byref(law))
        _check("gw_body_sim_get_pto_law", _c.gw_body_sim_get_pto_law(self._s, u, C.byref(law)))
        return PtoLaw._from_struct(law)

    def set_pto_torque(self, u, torque):
        """Commanded PTO torque of unit u [N m], held (zero-order) and added to its law
        (gw_body_sim_set_pto_torque): counted in pto_torque, pto_power, pto_energy and
        the losses. reset() sets it back to 0."""
        w = "Body.set_pto_torque"
        _check("gw_body_sim_set_pto_torque", _c.gw_body_sim_set_pto_torque(
            self._s, self._unit_index(u, w), _real(torque, "torque", w, False)))

    def set_losses(self, u, **fields):
        """Losses of unit u from the next step (gw_body_sim_set_losses): gw_sim_loss_params
        fields generator_efficiency, motor_efficiency (0 < eta <= 1), bearing_viscous
        [N m s/rad], bearing_coulomb [N m], coulomb_smoothing [rad/s]; the others keep
        their lossless defaults. The friction loss is energy()['friction_loss']; the
        efficiencies change the electrical figures of power()."""
        p = _S["gw_sim_loss_params"]()
        _c.gw_sim_loss_params_init(C.byref(p))
        _fill(p, fields, "losses")
        _check("gw_body_sim_set_losses", _c.gw_body_sim_set_losses(self._s, self._unit_index(u, "Body.set_losses"),
                                                                   C.byref(p)),
               why=("gw_sim_loss_params_check_reason", p))

    def set_endstop(self, u, stiffness, damping):
        """End stop of unit u (gw_body_sim_set_endstop): k [N m/rad] > 0, beta [s/rad] >= 0."""
        w = "Body.set_endstop"
        _check("gw_body_sim_set_endstop", _c.gw_body_sim_set_endstop(
            self._s, self._unit_index(u, w), _real(stiffness, "stiffness", w, False),
            _real(damping, "damping", w, False)))

    def endstop(self, u=0):
        """Unit u's end stop (gw_body_sim_get_endstop): {'stiffness' [N m/rad], 'damping'
        [s/rad], 'torque' (now) [N m], 'energy' (dissipated since t = 0) [J]}."""
        v = [C.c_double() for _ in range(4)]
        _check("gw_body_sim_get_endstop", _c.gw_body_sim_get_endstop(self._s, self._unit_index(u, "Body.endstop"),
                                                                     *[C.byref(x) for x in v]))
        return dict(zip(("stiffness", "damping", "torque", "energy"), (x.value for x in v)))

    def power(self, u=None):
        """Power [W] and energy [J] of unit u, or of all units (u None: the sums, with
        net_electrical_power the vehicle's), as gw_sim_power fields (gw_body_sim_get_power)."""
        k = self.nunits if u is None else self._unit_index(u, "Body.power")
        e = _out("gw_sim_power")
        _check("gw_body_sim_get_power", _c.gw_body_sim_get_power(self._s, k, C.byref(e)))
        return {n: getattr(e, n) for n, _ in e._fields_ if n != "struct_size"}

    def set_quadratic_damping(self, b_q):
        """Quadratic (viscous drag) damping per DOF, f_i = -b_q[i] |v_i| v_i (6 values
        [N s^2/m^2, N m s^2/rad^2], >= 0; inactive DOFs ignored; a scalar applies to
        all six), from the next step (gw_body_sim_set_quadratic_damping). Its
        dissipation is energy()['drag_loss']. Kept across reset(); 0 by default."""
        w = "Body.set_quadratic_damping"
        try:
            a = np.asarray(b_q, dtype=float)
        except (TypeError, ValueError):
            raise _lib.ArgTypeError(w, _lib.EINVAL, None, "b_q: 6 numbers or one, not %r" % (b_q,))
        a = np.full(6, float(a)) if a.ndim == 0 else np.ascontiguousarray(a.ravel())
        if a.size != 6:
            _bad(w, "b_q: 6 values (surge..yaw) or one scalar, not %d" % a.size, _lib.ESIZE)
        act = [i for i in range(6) if self.dof_mask >> i & 1]
        log_detail = None
        if any(not math.isfinite(a[i]) for i in act):
            log_detail = "b_q %s: NaN/Inf on an active DOF" % a.tolist()
        elif any(a[i] < 0 for i in act):
            log_detail = "b_q %s must be >= 0 on the active DOFs" % a.tolist()
        _check("gw_body_sim_set_quadratic_damping", _c.gw_body_sim_set_quadratic_damping(self._s, _ptr(a)), None,
               log_detail)
        self._bq = a.copy()

    @property
    def quadratic_damping(self):
        """The quadratic damping per DOF last set (6 values; zeros by default)."""
        return self._bq.copy()

    def stats(self):
        """Integrator statistics since creation or reset() (gw_body_sim_get_stats): steps,
        substeps, max_substeps_in_step, resubstepped_damping (stiff PTO damping or drag),
        resubstepped_stop, resubstepped_saturation, rk4_steps (ints)."""
        e = _out("gw_step_stats")
        _check("gw_body_sim_get_stats", _c.gw_body_sim_get_stats(self._s, C.byref(e)))
        return {n: int(getattr(e, n)) for n in _layouts.STEP_STATS_FIELDS}

    def set_controller(self, u, params):
        """Let a gw_control controller drive unit u's law (dict of gw_control_params fields,
        mode 'fixed'/'tracking', source 'pitch_rate'/'precession_rate'; 'hull': a pitch-only
        hull dict for TRACKING). save_state() is then refused by the library."""
        w = "Body.set_controller"
        u = self._unit_index(u, w)
        p = _S["gw_control_params"]()
        _c.gw_control_params_init(C.byref(p))
        d = dict(params)
        hull = d.pop("hull", None)
        if "mode" in d:
            d["mode"] = _enum(_CONTROL_MODES, d["mode"], "mode", w)
        if "source" in d:
            d["source"] = _enum(_CONTROL_SOURCES, d["source"], "source", w)
        _fill(p, d, "controller")
        _check("gw_control_params_check", _c.gw_control_params_check(C.byref(p)),
               why=("gw_control_params_check_reason", p))
        h = None
        if hull is not None:
            h = _S["gw_hull_params"]()
            _c.gw_hull_params_init(C.byref(h))
            _fill(h, hull, "controller.hull", special=("radiation",))
            h.radiation = _radiation_struct(hull.get("radiation"))
        ctrl = C.c_void_p()
        _check("gw_control_create", _c.gw_control_create(C.byref(p), h, C.byref(self.units[u]._g), C.byref(ctrl)),
               why=("gw_control_check_reason", p, h, self.units[u]._g))
        st = _c.gw_body_sim_set_controller(self._s, u, ctrl)
        if st:
            _c.gw_control_free(ctrl)
            _check("gw_body_sim_set_controller", st)
        self._ctrl.append(ctrl)

    def set_state(self, x, v):
        """Hull displacements x [m, rad] and velocities v [m/s, rad/s] (6 each)."""
        xa, va = np.ascontiguousarray(x, dtype=float).ravel(), np.ascontiguousarray(v, dtype=float).ravel()
        if xa.size != 6 or va.size != 6:
            _bad("Body.set_state", "x and v: 6 values each", _lib.ESIZE)
        _check("gw_body_sim_set_state", _c.gw_body_sim_set_state(self._s, _ptr(xa), _ptr(va)))

    # ---- stepping ----
    def step(self, n=1):
        """Advances n steps of dt (an int >= 0)."""
        _check("gw_body_sim_step", _c.gw_body_sim_step(self._s, _int(n, "n", "Body.step", 0, _lib.SIZE_MAX)))

    def reset(self):
        """Back to t = 0, the initial state, zero energy and statistics; clears every held
        input (the external force and every unit's commanded torque). Laws, losses, end
        stops and the quadratic damping (parameters) stay."""
        _check("gw_body_sim_reset", _c.gw_body_sim_reset(self._s))
        _check("gw_body_sim_set_force", _c.gw_body_sim_set_force(self._s, _ptr(np.zeros(6))))
        for u in range(self.nunits):
            _check("gw_body_sim_set_pto_torque", _c.gw_body_sim_set_pto_torque(self._s, u, 0.0))

    @property
    def t(self):
        _check("gw_body_sim_get_state", _c.gw_body_sim_get_state(self._s, C.byref(self._fst)))
        return self._fst.t

    def state(self):
        """{'t': s, 'x': (6,) [m, rad], 'v': (6,) [m/s, rad/s]}."""
        st = _out("gw_body_state")
        _check("gw_body_sim_get_state", _c.gw_body_sim_get_state(self._s, C.byref(st)))
        return {"t": st.t, "x": np.array(st.x[:]), "v": np.array(st.v[:])}

    def unit(self, u=0):
        """State of unit u: precession [rad], precession_rate [rad/s], spin_rate [rad/s],
        pto_torque [N m], pto_power [W], motor_torque [N m], moment_on_hull (3,) [N m]."""
        u = self._unit_index(u, "Body.unit")
        st = _out("gw_unit_state")
        _check("gw_body_sim_get_unit", _c.gw_body_sim_get_unit(self._s, u, C.byref(st)))
        d = {k: getattr(st, k) for k, _ in st._fields_ if k not in ("struct_size", "moment_on_hull")}
        d["moment_on_hull"] = np.array(st.moment_on_hull[:])
        return d

    def energy(self):
        """Energy flows since t = 0 [J] (gw_body_energy) as a dict."""
        e = _out("gw_body_energy")
        _check("gw_body_sim_get_energy", _c.gw_body_sim_get_energy(self._s, C.byref(e)))
        return {k: getattr(e, k) for k, _ in e._fields_ if k != "struct_size"}

    def run(self, t_end=None, every=1, channels=None, include_start=True, steps=None):
        """Advances to t_end [s] (or by steps) with one gw_body_sim_run call; returns
        {channel: array}: 1-column channels (rows,), x and v (rows, 6), per-unit
        channels (rows, nunits), moment_on_hull (rows, nunits, 3). channels: names of
        BODY_CHANNELS (default all); every: sampling stride in steps."""
        w = "Body.run"
        names = list(BODY_CHANNELS) if channels is None else list(channels)
        mask = 0
        for c in names:
            if c not in BODY_CHANNELS:
                _bad(w, "unknown channel %r (known: %s)" % (c, ", ".join(BODY_CHANNELS)))
            mask |= 1 << BODY_CHANNELS.index(c)
        if steps is None:
            if t_end is None:
                _bad(w, "give t_end or steps")
            nsteps = int(round((_real(t_end, "t_end", w) - self.t) / self.dt))
            if nsteps < 0:
                _bad(w, "t_end %g is before the simulator's time %g" % (t_end, self.t))
        else:
            nsteps = _int(steps, "steps", w, 0, _lib.SIZE_MAX)
        every = _int(every, "every", w, 1, _lib.SIZE_MAX)
        ncol = C.c_size_t(0)
        _check("gw_body_sim_row_width", _c.gw_body_sim_row_width(self._s, mask, C.byref(ncol)))
        nrow = nsteps // every
        start = 1 if include_start else 0
        data = np.empty((nrow + start, ncol.value))
        if start:
            _check("gw_body_sim_sample", _c.gw_body_sim_sample(self._s, mask, _ptr(data[0])))
        rows = C.c_size_t(0)
        st = _c.gw_body_sim_run(self._s, nsteps, every, mask, _ptr(data[start:]) if nrow else None, nrow,
                                C.byref(rows))
        _check("gw_body_sim_run", st, None, "stopped after %d of %d rows" % (rows.value, nrow))
        out, col = {}, 0
        for name, wdt in _BODY_CH:
            if not mask >> BODY_CHANNELS.index(name) & 1:
                continue
            n = self._cols[name][1]
            blk = data[:, col:col + n]
            col += n
            if wdt == 1:
                out[name] = np.ascontiguousarray(blk[:, 0])
            elif wdt == "3u":
                out[name] = np.ascontiguousarray(blk).reshape(-1, self.nunits, 3)
            else:
                out[name] = np.ascontiguousarray(blk)
        return out

    # ---- snapshots ----
    def save_state(self):
        """The complete dynamic state as bytes (gw_body_sim_save_state)."""
        n = C.c_size_t(0)
        _check("gw_body_sim_state_size", _c.gw_body_sim_state_size(self._s, C.byref(n)))
        buf = C.create_string_buffer(n.value)
        _check("gw_body_sim_save_state", _c.gw_body_sim_save_state(self._s, buf, n.value))
        return buf.raw

    def restore_state(self, data):
        """Restores bytes from save_state() of a body made from the same parameters."""
        if not isinstance(data, (bytes, bytearray, memoryview)):
            raise _lib.ArgTypeError("Body.restore_state", _lib.EINVAL, None, "data must be bytes from save_state()")
        b = bytes(data)
        _check("gw_body_sim_restore_state", _c.gw_body_sim_restore_state(self._s, b, len(b)))

    # ---- linear analyses (units with LINEAR equations, PTO k and c of their laws) ----
    def _lin_units(self):
        arr = (_S["gw_unit_params"] * max(self.nunits, 1))()
        for k, u in enumerate(self.units):
            arr[k] = u._params(True)
        return arr

    def linear_response(self, omega, excitation):
        """Steady response to the excitation phasor (6 complex [N, N m], e^{+iwt}) at omega
        [rad/s] (gw_body_linear_response): {'x': (6,) complex [m, rad], 'precession':
        (nunits,) complex [rad], 'unit_power': (nunits,) [W], 'mean_power': W}."""
        w = "Body.linear_response"
        x = np.asarray(excitation, dtype=complex).ravel()
        if x.size != 6:
            _bad(w, "excitation: 6 complex values", _lib.ESIZE)
        re, im = np.ascontiguousarray(x.real), np.ascontiguousarray(x.imag)
        r = _out("gw_body_linear_result")
        _check("gw_body_linear_response", _c.gw_body_linear_response(
            C.byref(self._b), self._lin_units(), self.nunits, _real(omega, "omega", w), _ptr(re), _ptr(im),
            C.byref(r)))
        nu = self.nunits
        return {"x": np.array(r.x_re[:]) + 1j * np.array(r.x_im[:]),
                "precession": np.array(r.precession_re[:nu]) + 1j * np.array(r.precession_im[:nu]),
                "unit_power": np.array(r.unit_power[:nu]), "mean_power": r.mean_power}

    def linear_sea_power(self, wave):
        """Mean PTO power [W] in an irregular sea by superposition (gw_body_linear_sea_power):
        (total, per-unit array)."""
        if not isinstance(wave, BodyWave):
            raise _lib.ArgTypeError("Body.linear_sea_power", _lib.EINVAL, None, "wave: a BodyWave")
        up = np.empty(max(self.nunits, 1))
        p = C.c_double()
        _check("gw_body_linear_sea_power", _c.gw_body_linear_sea_power(
            C.byref(self._b), self._lin_units(), self.nunits, C.byref(wave._s), _ptr(up), C.byref(p)))
        return p.value, up[:self.nunits]

    def eigenvalues(self):
        """Eigenvalues [1/s] of the coupled LINEAR model (gw_body_linear_eigenvalues), complex array."""
        cap = 2 * (6 + self.nunits) + (self._rad.order if self._rad is not None else 0)
        re, im = np.empty(cap), np.empty(cap)
        n = C.c_size_t(0)
        _check("gw_body_linear_eigenvalues", _c.gw_body_linear_eigenvalues(
            C.byref(self._b), self._lin_units(), self.nunits, _ptr(re), _ptr(im), cap, C.byref(n)))
        return re[:n.value] + 1j * im[:n.value]

    def stability(self):
        """Stability verdict of the coupled LINEAR model (gw_body_linear_stability) as a dict;
        verdict 'stable', 'marginal' or 'unstable'."""
        r = _out("gw_linear_stability_result")
        _check("gw_body_linear_stability", _c.gw_body_linear_stability(
            C.byref(self._b), self._lin_units(), self.nunits, C.byref(r)))
        d = {k: getattr(r, k) for k, _ in r._fields_ if k != "struct_size"}
        d["verdict"] = {0: "stable", 1: "marginal", 2: "unstable"}.get(r.verdict, r.verdict)
        return d

    def __repr__(self):
        return "Body(DOFs %s, %d unit%s, radiation %s, dt %g)" % (
            "+".join(DOFS[i] for i in range(6) if self.dof_mask >> i & 1), self.nunits,
            "" if self.nunits == 1 else "s", "none" if self._rad is None else "%d states" % self._rad.order,
            self.dt)


# ---- site design (design.h) ---------------------------------------------------------------------
class Scatter:
    """A scatter diagram (gw_design_scatter): Scatter(hs, period, weight, kind='tp'|'te')
    from arrays (weights normalised to probabilities), or Scatter.load(path) (CSV, long or
    matrix layout, docs/design.md). hs, period, probability: numpy arrays; log: notes."""

    def __init__(self, hs=None, period=None, weight=None, kind="tp", _handle=None, _log=()):
        w = "Scatter"
        self._h = None
        if _handle is None:
            h_, p_, w_ = _f64(hs, "hs"), None, None
            p_ = _f64(period, "period", h_.size)
            w_ = _f64(weight, "weight", h_.size)
            k = _enum({"tp": _layouts.GW_DESIGN_PERIOD_TP, "te": _layouts.GW_DESIGN_PERIOD_TE}, kind, "kind", w)
            log = _Log()
            h = C.c_void_p()
            _check("gw_design_scatter_create", _c.gw_design_scatter_create(h_.size, _ptr(h_), _ptr(p_), _ptr(w_), k,
                                                                         log.fn, None, C.byref(h)), log)
            _handle, _log = h.value, log.messages
        self._h = C.c_void_p(_handle)
        self.log = list(_log)
        n = _c.gw_design_scatter_size(self._h)
        self.hs, self.period, self.probability = np.empty(n), np.empty(n), np.empty(n)
        a, b, c = C.c_double(), C.c_double(), C.c_double()
        for i in range(n):
            _check("gw_design_scatter_get", _c.gw_design_scatter_get(self._h, i, C.byref(a), C.byref(b), C.byref(c)))
            self.hs[i], self.period[i], self.probability[i] = a.value, b.value, c.value
        self.kind = "te" if _c.gw_design_scatter_period(self._h) == _layouts.GW_DESIGN_PERIOD_TE else "tp"

    @classmethod
    def load(cls, path):
        fpath = _path(path, "Scatter.load")
        log = _Log()
        h = C.c_void_p()
        _check("gw_design_scatter_load", _c.gw_design_scatter_load(fpath, log.fn, None, C.byref(h)), log,
               fpath.decode(errors="replace"))
        return cls(_handle=h.value, _log=log.messages)

    def __len__(self):
        return self.hs.size

    def __del__(self):
        if getattr(self, "_h", None) and _c is not None:
            _c.gw_design_scatter_free(self._h)
            self._h = None


class DesignResult(dict):
    """gw_design_result fields (spin_inertia [kg m^2], spin_speed [rad/s], stiffness,
    damping, mean_net_power [W], aep_kwh, ...; active: names of the active constraints)
    plus 'seas': one dict per sea state (gw_design_sea fields) and 'log'."""


_ACTIVE = ("precession", "torque", "power", "motor", "speed", "inertia", "gains", "setting")
_DESIGN_ENUMS = {"sea_kind": {"spectrum": _layouts.GW_DESIGN_SEA_SPECTRUM, "regular": _layouts.GW_DESIGN_SEA_REGULAR},
                 "pto_mode": {"one": _layouts.GW_DESIGN_PTO_ONE, "schedule": _layouts.GW_DESIGN_PTO_SCHEDULE},
                 "spectrum": {"pm": _layouts.GW_SPECTRUM_PM, "jonswap": _layouts.GW_SPECTRUM_JONSWAP}}


def _design_params(where, scatter, gyro, body=None, excitation=None, omega=None, hull=None, rao=None, **fields):
    if not isinstance(scatter, Scatter):
        raise _lib.ArgTypeError(where, _lib.EINVAL, None, "scatter must be a Scatter, not %s" % type(scatter).__name__)
    p = _S["gw_design_params"]()
    _check("gw_design_params_init_sized", _c.gw_design_params_init_sized(C.cast(C.byref(p), C.c_void_p), C.sizeof(p)))
    keep = [scatter]
    p.scatter = scatter._h
    g = _gyro_struct(gyro, where + ".gyro")
    keep.append(g)
    p.gyro = C.pointer(g)
    for k, table in _DESIGN_ENUMS.items():
        if k in fields:
            fields[k] = _enum(table, fields[k], k, where)
    for k in ("log", "log_user", "progress", "progress_user", "combine", "combine_user", "body", "hull", "gyro",
              "scatter", "rao", "mounts", "rao_n", "rao_omega", "rao_re", "rao_im", "n_units"):
        if k in fields:
            _bad(where, "%s is set by the wrapper, not a keyword" % k)
    _fill(p, fields, where)
    if body is not None:
        if not isinstance(body, Body):
            raise _lib.ArgTypeError(where, _lib.EINVAL, None, "body must be a Body, not %s" % type(body).__name__)
        if not body.nunits:
            _bad(where, "the body carries no unit", _lib.ESIZE)
        p.body = C.pointer(body._b)
        p.n_units = body.nunits
        mounts = np.ascontiguousarray([u.mount.ravel() for u in body.units], dtype=float)
        om = _f64(omega, "omega")
        x = np.asarray(excitation, dtype=complex)
        if x.shape != (om.size, 6):
            _bad(where, "excitation must be (%d, 6) complex per metre, not %s" % (om.size, x.shape), _lib.ESIZE)
        re, im = np.ascontiguousarray(x.real), np.ascontiguousarray(x.imag)
        keep += [body, mounts, om, re, im]
        p.mounts = mounts.ctypes.data_as(C.POINTER(C.c_double))
        p.rao_n, p.rao_omega, p.rao_re, p.rao_im = om.size, _ptr(om), _ptr(re), _ptr(im)
    else:
        if hull is None:
            _bad(where, "give body (a Body, with excitation and omega) or hull (a pitch-only hull dict)")
        h = _S["gw_hull_params"]()
        _c.gw_hull_params_init(C.byref(h))
        _fill(h, hull, where + ".hull", special=("radiation",))
        h.radiation = _radiation_struct(hull.get("radiation"))
        keep.append(h)
        p.hull = C.pointer(h)
        if rao is not None:
            if not isinstance(rao, Hydro):
                raise _lib.ArgTypeError(where, _lib.EINVAL, None, "rao must be a Hydro with excitation")
            keep.append(rao)
            p.rao = rao._h
    log = _Log()
    p.log = log.fn
    return p, keep, log


def _design_out(r, seas, n, log):
    d = DesignResult({k: getattr(r, k) for k, _ in r._fields_ if k != "struct_size"})
    d["active"] = [name for b, name in enumerate(_ACTIVE) if r.active >> b & 1]
    d["seas"] = [{k: getattr(seas[i], k) for k, _ in seas[i]._fields_ if k != "struct_size"} for i in range(n)]
    d["log"] = log.messages
    return d


def design_optimize(scatter, gyro, body=None, excitation=None, omega=None, hull=None, rao=None, **fields):
    """Site design (gw_design_optimize): size the flywheel and tune the PTO for the
    largest annual mean net electrical power over scatter, within the ratings.
    Six DOF: body (a Body carrying n units on their mounts; each unit is gyro with the
    candidate J, I, speed and the same gains), excitation (nfreq, 6) complex per metre
    at omega (nfreq,) [rad/s], one heading. Pitch-only: hull (dict) and rao (Hydro) or
    excitation_flat. fields: gw_design_params fields (inertia_min, inertia_max,
    speed_min, speed_max, precession_limit [rad], torque_max [N m], power_max [W],
    pto_mode 'one'/'schedule', refine, refine_evals, duration, window, components, ...).
    Returns a DesignResult."""
    w = "design_optimize"
    p, keep, log = _design_params(w, scatter, gyro, body, excitation, omega, hull, rao, **fields)
    n = len(scatter)
    r = _out("gw_design_result")
    seas = (_S["gw_design_sea"] * n)()
    for s_ in seas:
        s_.struct_size = C.sizeof(s_)
    _check("gw_design_optimize", _c.gw_design_optimize(C.byref(p), C.byref(r), seas, n), log)
    del keep
    return _design_out(r, seas, n, log)


def design_evaluate(scatter, gyro, spin_inertia, spin_speed, stiffness, damping, stage="linear", body=None,
                    excitation=None, omega=None, hull=None, rao=None, **fields):
    """Evaluate one design (gw_design_evaluate): J [kg m^2], speed [rad/s], gains (one
    value each, or one per sea state); stage 'linear' or 'time'. Returns a DesignResult."""
    w = "design_evaluate"
    p, keep, log = _design_params(w, scatter, gyro, body, excitation, omega, hull, rao, **fields)
    n = len(scatter)
    k = np.atleast_1d(np.asarray(stiffness, dtype=float)).copy()
    c = np.atleast_1d(np.asarray(damping, dtype=float)).copy()
    if k.size != c.size or k.size not in (1, n):
        _bad(w, "stiffness and damping: one value each or one per sea state (%d)" % n, _lib.ESIZE)
    st = _enum({"linear": _layouts.GW_DESIGN_STAGE_LINEAR, "time": _layouts.GW_DESIGN_STAGE_TIME_DOMAIN}, stage,
               "stage", w)
    r = _out("gw_design_result")
    seas = (_S["gw_design_sea"] * n)()
    for s_ in seas:
        s_.struct_size = C.sizeof(s_)
    _check("gw_design_evaluate", _c.gw_design_evaluate(C.byref(p), _real(spin_inertia, "spin_inertia", w),
                                                       _real(spin_speed, "spin_speed", w), k.size, _ptr(k), _ptr(c),
                                                       st, C.byref(r), seas, n), log)
    del keep
    return _design_out(r, seas, n, log)


from ._env import GyroWecEnv  # noqa: E402  (uses the classes above)
