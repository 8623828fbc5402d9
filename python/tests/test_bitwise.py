# SPDX-License-Identifier: BSD-3-Clause
"""Python results equal the C library's bit for bit on the same cases.

What is compared: tests/gw_py_driver.c builds each case through the C API
from the same literal inputs as the Python code below builds it through the
package, and prints every result as a hex float; the doubles must be equal
(float.hex equality, not a tolerance). This checks that the package passes
the same numbers into the same C functions (no lossy conversion, no
reordering, no different default) and reads the results back unchanged; it
does not check the C library against physics (the C tests do that).
Cases: pitch (the paper's AUV with a sine-spring reactive PtoLaw and a
commanded torque), the paper's AUV with quadratic hull drag, losses and a
commanded torque (energy with drag_loss, power, statistics), a six-DOF body
with the v0.3 parity (losses, end stops in contact, commanded torques,
per-DOF drag: energy, per-unit and summed power, end stops, statistics),
six DOF with twin units (Capytaine ellipsoid: MIMO fit,
Body run, a unit switched to a sine-spring reactive law, the linear
response), the site design (design_evaluate and design_optimize on that body),
the data's Kramers-Kronig check (Hydro.causality: the paper kernel's data
alone and with a bump on B; the Capytaine ellipsoid's heave pair).
"""
import math
import os
import subprocess
import unittest

import numpy as np

import gyrowec
from gyrowec import _lib

DRIVER = os.environ.get("GW_TEST_C_DRIVER", "")
NC = os.path.join(os.environ.get("GW_DATA_DIR", ""), "hydro", "raw", "capytaine_ellipsoid",
                  "ellipsoid_hydrodynamics.nc")


def _nc_readable(path):
    """The shared Capytaine file exists and this build reads NetCDF (GW_EUNSUP: built without it)."""
    if not os.path.exists(path):
        return False
    try:
        gyrowec.load_bem(path)
    except gyrowec.Error as e:
        if e.status == "GW_EUNSUP":
            return False
        raise
    return True


NC_READABLE = _nc_readable(NC)


def run_driver(*args):
    if not DRIVER or not os.path.exists(DRIVER):
        raise unittest.SkipTest("GW_TEST_C_DRIVER (python/tests/gw_py_driver.c) not given")
    out = subprocess.run([DRIVER] + list(args), check=True, capture_output=True, text=True).stdout
    res = {}
    for line in out.splitlines():
        key, *vals = line.split()
        res.setdefault(key, []).append(vals)
    return res


def hexes(values):
    return [float(v).hex() for v in np.ravel(values)]


def c_hex(vals):
    return [float.fromhex(v).hex() for v in vals]


class Layouts(unittest.TestCase):
    def test_struct_sizes_equal_the_c_sizeof(self):
        got = run_driver("sizes")
        self.assertGreater(len(got), 10)
        for name, [[n]] in got.items():
            self.assertEqual(C_sizeof(name), int(n), name)


CAUSALITY_KEYS = ("residual_max", "omega_at_max", "residual_rms", "scale", "a_inf", "tail_c1", "tail_b",
                  "omega_min", "omega_max", "points")


def causality_hexes(r):
    return hexes([r[k] for k in CAUSALITY_KEYS]), hexes(r["residual"])


class Causality(unittest.TestCase):
    def test_paper_kernel_data_alone_and_with_a_bump(self):
        c = run_driver("causality")
        model = gyrowec.radiation_from_tf(gyrowec.PAPER_NUM, gyrowec.PAPER_DEN, 4453.64)
        w = 0.05 * np.arange(1, 241)
        a, b = model.evaluate(w)
        bump = np.array([400.0 * math.exp(-(x * x)) for x in (w - 2.0) / 0.2])
        for key, damping in (("causal", b), ("bump", b + bump)):
            r = gyrowec.Hydro.from_arrays(w, a, damping).causality(0.3, 9.0)
            rep, res = causality_hexes(r)
            self.assertEqual(rep, c_hex(c[key + "_report"][0]), key)
            self.assertEqual(res, c_hex(c[key + "_residual"][0]), key)
            self.assertIsInstance(r["points"], int)
            self.assertEqual(r["points"], 175)  # w = 0.30 .. 9.00
        # the bump (400 of max|K| 1.4e4) is seen: 0.61-0.7 of its height, 0.924 widths from its centre
        self.assertGreater(r["residual_max"] * r["scale"], 0.60 * 400.0)
        self.assertLess(r["residual_max"] * r["scale"], 0.70 * 400.0)
        self.assertAlmostEqual(r["omega_at_max"], 2.0 + 0.924 * 0.2, delta=0.025)

    @unittest.skipUnless(NC_READABLE, "shared Capytaine ellipsoid not found (GW_DATA_DIR) or no NetCDF")
    def test_ellipsoid_heave(self):
        c = run_driver("causality", NC)
        r = gyrowec.load_bem(NC).pair(0, (3, 3)).causality()
        rep, res = causality_hexes(r)
        self.assertEqual(rep, c_hex(c["heave_report"][0]))
        self.assertEqual(res, c_hex(c["heave_residual"][0]))
        # docs/radfit.md, "Causality of the data": heave 5.62 % at 4.47 rad/s, RMS 2.15 %
        self.assertEqual(round(100 * r["residual_max"], 2), 5.62)
        self.assertAlmostEqual(r["omega_at_max"], 4.47, delta=0.01)
        self.assertEqual(round(100 * r["residual_rms"], 2), 2.15)


def C_sizeof(name):
    import ctypes
    return ctypes.sizeof(_lib.S[name])


class Pitch(unittest.TestCase):
    def test_sine_spring_reactive_law_and_commanded_torque(self):
        c = run_driver("pitch")
        case = gyrowec.paper_case()
        case["pto"] = gyrowec.PtoLaw("sine", stiffness=57.02, damping=-0.5, reactive=True, torque_max=500.0)
        s = gyrowec.Simulator(**case)
        s.step(100)
        s.set_pto_torque(10.0)
        s.step(200)
        st = s.state()
        names = ("t", "pitch", "pitch_rate", "precession", "precession_rate", "spin_speed", "excitation_moment",
                 "radiation_moment", "gyro_moment", "pto_torque", "pto_power", "pto_damping_power", "motor_torque")
        self.assertEqual(hexes([st[n] for n in names]), c_hex(c["state"][0]))
        e = s.energy()
        self.assertEqual(hexes([e[k] for k in ("excitation_work", "pto_energy", "radiated_energy", "damping_loss",
                                               "motor_work", "mechanical_energy")]), c_hex(c["energy"][0]))
        p = s.power()
        self.assertEqual(hexes(list(p.values())), c_hex(c["power"][0]))
        self.assertEqual(s.pto_law.spring, "sine")
        self.assertEqual(s.pto_law.damping, -0.5)


STATS = ("steps", "substeps", "max_substeps_in_step", "resubstepped_damping", "resubstepped_stop",
         "resubstepped_saturation", "rk4_steps")


class PitchDrag(unittest.TestCase):
    def test_drag_losses_and_commanded_torque(self):
        c = run_driver("pitchdrag")
        case = gyrowec.paper_case()
        s = gyrowec.Simulator(**case, losses=dict(generator_efficiency=0.92, motor_efficiency=0.88,
                                                  bearing_viscous=0.002), quadratic_damping=2.0e4)
        self.assertEqual(s.quadratic_damping, 2.0e4)
        s.step(200)
        s.set_pto_torque(-12.5)
        s.step(300)
        st = s.state()
        names = ("t", "pitch", "pitch_rate", "precession", "precession_rate", "spin_speed", "excitation_moment",
                 "radiation_moment", "gyro_moment", "pto_torque", "pto_power", "pto_damping_power", "motor_torque")
        self.assertEqual(hexes([st[n] for n in names]), c_hex(c["state"][0]))
        e = s.energy()
        self.assertEqual(list(e)[-1], "drag_loss")
        self.assertEqual(hexes(list(e.values())), c_hex(c["energy"][0]))
        self.assertGreater(e["drag_loss"], 0.0)
        self.assertEqual(hexes(list(s.power().values())), c_hex(c["power"][0]))
        self.assertEqual([s.stats()[k] for k in STATS], [int(v) for v in c["stats"][0]])


class BodyParity(unittest.TestCase):
    def test_losses_endstops_commanded_torque_drag_power_stats(self):
        c = run_driver("bodyparity")
        gyro = dict(spin_inertia=200.0, transverse_inertia=100.0, gimbal_inertia=[50.0, 0, 0], spin_speed=150.0,
                    precession_limit=0.2)
        law = gyrowec.PtoLaw(stiffness=gyrowec.resonant_stiffness(gyro, 1.5), damping=3000.0)
        units = [gyrowec.Unit(gyro, law, m) for m in gyrowec.twin_mounts()]
        wave = gyrowec.BodyWave([1.5], [[2.0e3, 0.0, 1.0e4, 0.0, 3.0e4, 0.0]], [[0.0, 0.0, 0.3, 0.0, -0.5, 0.0]])
        b = gyrowec.Body([1.0e4, 1.0e4, 1.0e4, 2.0e4, 2.0e4, 2.0e4], a_inf=[1.0e3] * 6,
                         restoring=[1.0e4, 1.0e4, 1.0e5, 1.0e5, 1.0e5, 1.0e4], damping=[1.0e3] * 6, units=units,
                         wave=wave, dt=0.01)
        b.set_losses(0, generator_efficiency=0.9, motor_efficiency=0.85, bearing_viscous=0.02, bearing_coulomb=1.0)
        b.set_endstop(1, 2.0e5, 0.2)
        b.set_quadratic_damping([50.0, 0.0, 2.0e3, 0.0, 5.0e4, 0.0])
        b.step(300)
        b.set_pto_torque(0, 150.0)
        b.set_pto_torque(1, -80.0)
        b.step(300)
        st = b.state()
        self.assertEqual(hexes([st["t"]] + list(st["x"]) + list(st["v"])), c_hex(c["state"][0]))
        e = b.energy()
        self.assertEqual(hexes(list(e.values())), c_hex(c["energy"][0]))
        self.assertEqual(hexes(list(b.power(0).values())), c_hex(c["power0"][0]))
        self.assertEqual(hexes(list(b.power(1).values())), c_hex(c["power1"][0]))
        self.assertEqual(hexes(list(b.power().values())), c_hex(c["power_sum"][0]))
        for u in (0, 1):
            es = b.endstop(u)
            self.assertEqual(hexes([es[k] for k in ("stiffness", "damping", "torque", "energy")]),
                             c_hex(c["endstop%d" % u][0]))
            self.assertGreater(es["energy"], 0.0)  # the case reaches both stops
            d = b.unit(u)
            vals = [d[k] for k in ("precession", "precession_rate", "spin_rate", "pto_torque", "pto_power",
                                   "motor_torque")] + list(d["moment_on_hull"])
            self.assertEqual(hexes(vals), c_hex(c["unit%d" % u][0]))
        self.assertEqual([b.stats()[k] for k in STATS], [int(v) for v in c["stats"][0]])
        self.assertGreater(e["drag_loss"], 0.0)


def body_case():
    """The six-DOF case of gw_py_driver.c (body_setup), through the package."""
    bem = gyrowec.load_bem(NC)
    mimo = gyrowec.fit_body_radiation(bem, 0, "all")
    mass = np.diag([76340.0, 76340.0, 76340.0, 247341.6, 247341.6, 477125.0])
    moor = np.diag([2.0e4, 2.0e4, 0, 0, 0, 2.0e5])
    gyro = dict(spin_inertia=200.0, transverse_inertia=100.0, gimbal_inertia=[50.0, 0, 0], spin_speed=150.0)
    k = gyrowec.resonant_stiffness(gyro, 2.2)
    law = gyrowec.PtoLaw(stiffness=k, damping=4000.0)
    kk = int(np.argmin(np.abs(bem.omega - 2.2)))
    return bem, mimo, mass, moor, gyro, law, kk


@unittest.skipUnless(NC_READABLE, "shared data not found (GW_DATA_DIR) or built without NetCDF")
class SixDof(unittest.TestCase):
    def test_mimo_fit_body_run_and_linear_response(self):
        c = run_driver("body", NC)
        bem, mimo, mass, moor, gyro, law, kk = body_case()
        self.assertEqual(mimo.order, int(c["order"][0][0]))
        self.assertEqual(hexes(mimo.A), c_hex(c["A"][0]))
        self.assertEqual(hexes(mimo.B), c_hex(c["B"][0]))
        self.assertEqual(hexes(mimo.C), c_hex(c["C"][0]))
        self.assertEqual(hexes(mimo.a_inf), c_hex(c["a_inf"][0]))
        self.assertEqual(hexes([mimo.margin]), c_hex(c["margin"][0]))
        pairs = sorted(k for k in c if k.startswith("r2_"))
        self.assertEqual(pairs, ["r2_%d%d" % ij for ij in sorted(mimo.quality)])
        for ij, q in mimo.quality.items():
            self.assertEqual(hexes([q["r2_added_mass"], q["r2_damping"]]), c_hex(c["r2_%d%d" % ij][0]))
        # the regular wave of 0.25 m at the file's frequency nearest 2.2 rad/s (libm hypot/atan2 as in C)
        x = bem.excitation[0, kk]
        om = bem.omega[kk]
        wave = gyrowec.BodyWave([om], [[0.25 * math.hypot(v.real, v.imag) for v in x]],
                                [[math.atan2(v.imag, v.real) for v in x]])
        units = [gyrowec.Unit(gyro, law, m) for m in gyrowec.twin_mounts()]
        body = gyrowec.Body(mass, restoring=bem.restoring[0] + moor, damping=moor, radiation=mimo, units=units,
                            wave=wave, dt=0.01)
        body.step(1000)
        body.set_pto_law(1, gyrowec.PtoLaw("sine", stiffness=law.stiffness, damping=-50.0, reactive=True))
        body.step(300)
        st = body.state()
        self.assertEqual(hexes([st["t"]] + list(st["x"]) + list(st["v"])), c_hex(c["state"][0]))
        self.assertEqual(hexes(list(body.energy().values())[:10]), c_hex(c["energy"][0]))
        for u in (0, 1):
            d = body.unit(u)
            vals = [d[k] for k in ("precession", "precession_rate", "spin_rate", "pto_torque", "pto_power",
                                   "motor_torque")] + list(d["moment_on_hull"])
            self.assertEqual(hexes(vals), c_hex(c["unit%d" % u][0]))
        r = body.linear_response(om, x)
        self.assertEqual(hexes(list(r["x"].real) + list(r["x"].imag)), c_hex(c["linear"][0]))
        self.assertEqual(hexes([r["mean_power"]]), c_hex(c["linear_power"][0]))

    def test_site_design(self):
        c = run_driver("design", NC)
        bem, mimo, mass, moor, gyro, law, kk = body_case()
        units = [gyrowec.Unit(gyro, None, m) for m in gyrowec.twin_mounts()]
        body = gyrowec.Body(mass, restoring=bem.restoring[0] + moor, damping=moor, radiation=mimo, units=units)
        sc = gyrowec.Scatter([0.5, 1.0, 1.5], [3.0, 4.0, 5.0], [0.2, 0.5, 0.3])
        opts = dict(body=body, excitation=bem.excitation[0], omega=bem.omega, inertia_min=100, inertia_max=400,
                    transverse_ratio=0.5, speed_min=100, speed_max=200, precession_limit=1.0, global_evals=40,
                    local_evals=40)
        fields = ("spin_inertia", "spin_speed", "transverse_inertia", "stiffness", "damping", "mean_net_power",
                  "aep_kwh", "mean_absorbed_power", "mean_net_power_linear", "linear_optimum_power",
                  "capture_width", "mean_flux", "max_precession")
        sea_fields = ("hs", "tp", "probability", "stiffness", "damping", "absorbed_power", "net_power",
                      "net_power_linear", "flux", "capture_width", "precession", "peak_torque", "peak_power",
                      "motor_peak_power")
        ev = gyrowec.design_evaluate(sc, gyro, 200.0, 150.0, law.stiffness, law.damping, "linear", **opts)
        self.assertEqual(hexes([ev[f] for f in fields]), c_hex(c["eval"][0]))
        for i in range(3):
            self.assertEqual(hexes([ev["seas"][i][f] for f in sea_fields]), c_hex(c["eval_sea"][i]))
        op = gyrowec.design_optimize(sc, gyro, **opts)
        self.assertEqual(hexes([op[f] for f in fields]), c_hex(c["opt"][0]))
        for i in range(3):
            self.assertEqual(hexes([op["seas"][i][f] for f in sea_fields]), c_hex(c["opt_sea"][i]))
        # and the optimum is at least the evaluated design (the optimiser's start is within the bounds)
        self.assertGreaterEqual(op["mean_net_power"], ev["mean_net_power"])


if __name__ == "__main__":
    unittest.main()
