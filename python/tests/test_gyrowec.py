# SPDX-License-Identifier: BSD-3-Clause
"""Tests of the gyrowec Python package (run by ctest with /usr/bin/python3:
python_unittest). Truths: the C example's printed numbers, gw_sim_step one
by one, the paper kernel's transfer-function poles (numpy.roots), the PM
energy period 0.8572 Tp, the Kramers-Kronig relation of a causal kernel and
of a bump on B (Dawson's function), and the library's own statuses."""
import math
import os
import subprocess
import sys
import unittest

import numpy as np

import gyrowec
from gyrowec import _lib

HERE = os.path.dirname(os.path.abspath(__file__))


class PaperCase(unittest.TestCase):
    def test_example_prints_the_c_examples_table(self):
        exe = os.environ.get("GW_AUV_PAPER")
        if not exe or not os.path.exists(exe):
            self.skipTest("GW_AUV_PAPER (the C example examples/auv_paper) not given")
        out_dir = os.environ.get("GW_TMP_DIR", HERE)
        c = subprocess.run([exe, "--out", os.path.join(out_dir, "auv_paper_c_out")], check=True,
                           capture_output=True, text=True).stdout
        py = subprocess.run([sys.executable, os.path.join(HERE, "..", "examples", "auv_paper.py")], check=True,
                            capture_output=True, text=True, env=os.environ).stdout
        c_table = c.split("\ndata:")[0].rstrip("\n").splitlines()
        self.assertGreater(len(c_table), 15)
        self.assertEqual(py.rstrip("\n").splitlines(), c_table)
        # and the numbers are the paper case's (docs/physics.md section 9)
        self.assertIn("pitch amplitude, with gyro               deg        6.65         6.80", py)

    def test_run_equals_steps_bit_for_bit(self):
        case = gyrowec.paper_case()
        a, b = gyrowec.Simulator(**case), gyrowec.Simulator(**case)
        out = a.run(3.0, every=3)
        self.assertEqual(len(out["t"]), 101)
        for j in range(1, 101):
            s = b.step(3)
            for name in gyrowec.CHANNELS:
                self.assertEqual(out[name][j], s[name], (j, name))
        sub = a.run(3.5, every=1, channels=["pto_energy", "pitch"], include_start=False)
        self.assertEqual(sorted(sub), ["pitch", "pto_energy"])
        self.assertEqual(len(sub["pitch"]), 50)

    def test_save_restore_replays(self):
        sim = gyrowec.Simulator(**gyrowec.paper_case())
        sim.step(250)
        sim.set_moment(123.0)
        sim.set_pto_torque(-4.0)
        saved = sim.save_state()
        first = sim.run(6.0)
        sim.set_moment(0.0)
        sim.restore_state(saved)
        again = sim.run(6.0)
        for name in gyrowec.CHANNELS:
            np.testing.assert_array_equal(first[name], again[name])
        other = gyrowec.Simulator(**dict(gyrowec.paper_case(), dt=0.02))
        with self.assertRaises(gyrowec.Error) as e:
            other.restore_state(saved)
        self.assertEqual(e.exception.status, "GW_EINVAL")
        with self.assertRaises(gyrowec.Error) as e:
            sim.restore_state(saved[:-1])
        self.assertEqual(e.exception.status, "GW_ESIZE")
        with self.assertRaises(gyrowec.Error) as e:
            sim.restore_state(b"\0" * len(saved))
        self.assertEqual(e.exception.status, "GW_EPARSE")

    def test_actions_drive_the_simulator(self):
        # the hull alone under a constant moment settles at M / G (static pitch)
        case = gyrowec.paper_case()
        sim = gyrowec.Simulator(hull=dict(case["hull"], linear_damping=2e5), dt=0.01)
        sim.set_moment(17660.4)
        sim.run(60.0, every=100)
        self.assertAlmostEqual(sim.state()["pitch"], 0.1, places=6)
        with self.assertRaises(gyrowec.Error) as e:
            sim.set_pto_torque(1.0)  # no gyro
        self.assertEqual(e.exception.status, "GW_ESTATE")
        with self.assertRaises(gyrowec.Error) as e:
            sim.set_moment(float("nan"))
        self.assertEqual(e.exception.status, "GW_ENONFINITE")


class Radiation(unittest.TestCase):
    def test_fit_recovers_the_paper_kernel(self):
        model = gyrowec.radiation_from_tf(gyrowec.PAPER_NUM, gyrowec.PAPER_DEN, 4453.64)
        w = np.linspace(0.2, 8.0, 80)
        a, b = model.evaluate(w)
        data = gyrowec.Hydro.from_arrays(w, a, b, a_inf=4453.64)
        fit = gyrowec.fit_radiation(data, order_max=8, r2_min=0.9999)
        self.assertEqual(fit.order, 4)
        self.assertGreater(min(fit.r2), 0.9999)
        want = np.sort_complex(np.roots(gyrowec.PAPER_DEN))
        np.testing.assert_allclose(np.sort_complex(fit.poles), want, rtol=1e-4)
        self.assertEqual(fit.A.shape, (4, 4))
        # the state space realises the kernel: C (jw - A)^-1 B = K(jw)
        K = fit.C @ np.linalg.solve(1j * 4.31 * np.eye(4) - fit.A, fit.B)
        self.assertAlmostEqual(abs(K - fit.kernel(4.31)) / abs(K), 0.0, places=10)
        self.assertTrue(fit.log)  # the library's per-order report

    def test_fit_failure_carries_status_and_log(self):
        model = gyrowec.radiation_from_tf(gyrowec.PAPER_NUM, gyrowec.PAPER_DEN, 4453.64)
        w = np.linspace(0.2, 8.0, 40)
        a, b = model.evaluate(w)
        b = b * (1 + 0.2 * np.sin(7 * w))  # not a low-order kernel
        with self.assertRaises(gyrowec.Error) as e:
            gyrowec.fit_radiation(gyrowec.Hydro.from_arrays(w, a, b, a_inf=4453.64), order_max=3,
                                  r2_min=0.999999)
        self.assertEqual(e.exception.status, "GW_ENOCONV")
        self.assertTrue(e.exception.log)
        self.assertIn("GW_ENOCONV", str(e.exception))

    def test_load_hydro(self):
        with self.assertRaises(gyrowec.Error) as e:
            gyrowec.load_hydro(os.path.join(HERE, "no_such_file.out"))
        self.assertIn(e.exception.status, ("GW_EIO", "GW_EPARSE"))
        data = os.environ.get("GW_DATA_DIR", "")
        path = os.path.join(data, "hydro", "cylinder_wamit.csv")
        if not os.path.exists(path):
            self.skipTest("shared data not found (GW_DATA_DIR)")
        h = gyrowec.load_hydro(path)
        self.assertGreaterEqual(len(h), 4)
        self.assertTrue(np.all(np.diff(h.omega) > 0))
        self.assertEqual(h.omega.shape, h.damping.shape)


def _dawson(x, m=2000):
    """Dawson's function D(x) = exp(-x^2) int_0^x exp(t^2) dt (Simpson, |x| < 10; asymptotic beyond)."""
    x = np.asarray(x, dtype=float)
    ax = np.abs(x)
    out = np.empty_like(ax)
    near = ax < 10
    t = np.linspace(0.0, 1.0, m + 1)[None, :] * ax[near, None]
    c = np.ones(m + 1)
    c[1:-1:2], c[2:-1:2] = 4.0, 2.0
    out[near] = (np.exp(t * t - ax[near, None] ** 2) @ c) * (ax[near] / m) / 3.0
    y = 1.0 / ax[~near] ** 2
    out[~near] = 0.5 / ax[~near] * (1 + y * (0.5 + y * (0.75 + y * (1.875 + y * 6.5625))))
    return np.sign(x) * out


class Causality(unittest.TestCase):
    """Hydro.causality (gw_radfit_causality). Truths: a stable passive kernel's
    A and B are a causal pair (residual -> 0 as h^2 with the grid step, A_inf
    recovered); a Gaussian bump on B alone has a missing added mass known in
    closed form (Dawson's function); the least-squares removal of c0 + c1 w^2
    leaves e / w orthogonal to 1 and w^2 on the band."""

    @staticmethod
    def sampled(h, top):
        model = gyrowec.radiation_from_tf(gyrowec.PAPER_NUM, gyrowec.PAPER_DEN, 4453.64)
        w = h * np.arange(1, int(round(top / h)) + 1)
        a, b = model.evaluate(w)
        return w, a, b

    def test_causal_data_has_a_small_residual(self):
        w, a, b = self.sampled(0.025, 40.0)
        r = gyrowec.Hydro.from_arrays(w, a, b).causality(0.0, 10.0)
        band = w <= 10.0
        e = r["residual"]
        self.assertEqual(e.shape, w.shape)
        self.assertTrue(np.all(np.isnan(e[~band])) and np.all(np.isfinite(e[band])))
        self.assertEqual(r["points"], int(band.sum()))
        self.assertEqual((r["omega_min"], r["omega_max"]), (w[band][0], w[band][-1]))
        # causal: the residual is the grid's O(h^2) (6.8e-5 of max|K| here; 1.1e-3 at h = 0.1, docs/radfit.md)
        self.assertLess(r["residual_max"], 1e-4)
        self.assertLess(r["residual_rms"], r["residual_max"])
        self.assertAlmostEqual(r["a_inf"] / 4453.64, 1.0, delta=1e-5)  # (2.3e-6)
        # the report's figures are those of the returned curve and data
        wb, ab, bb, eb = w[band], a[band], b[band], e[band]
        scale = np.max(np.abs(bb + 1j * wb * (ab - r["a_inf"])))
        self.assertAlmostEqual(r["scale"] / scale, 1.0, places=12)
        k = int(np.argmax(np.abs(eb)))
        self.assertEqual(r["omega_at_max"], wb[k])
        self.assertAlmostEqual(r["residual_max"] / (abs(eb[k]) / r["scale"]), 1.0, places=12)
        self.assertAlmostEqual(r["residual_rms"] / (math.sqrt(np.mean(eb ** 2)) / r["scale"]), 1.0, places=12)
        self.assertEqual(r["tail_b"], b[-1])
        # the least-squares normal equations of c0 + c1 w^2: e / w orthogonal to 1 and w^2
        d = eb / wb
        self.assertLess(abs(np.sum(d)) / np.sum(np.abs(d)), 1e-9)
        self.assertLess(abs(np.sum(d * wb ** 2)) / np.sum(np.abs(d) * wb ** 2), 1e-9)
        # halving the step quarters the residual (B piecewise linear: O(h^2))
        w2, a2, b2 = self.sampled(0.05, 40.0)
        r2 = gyrowec.Hydro.from_arrays(w2, a2, b2).causality(omega_max=10.0)
        self.assertAlmostEqual(math.log2(r2["residual_max"] / r["residual_max"]), 2.0, delta=0.15)

    def test_bump_on_damping_is_found_at_its_frequency(self):
        h, wb, sig = 0.0125, 2.0, 0.15
        w, a, b = self.sampled(h, 20.0)
        r0 = gyrowec.Hydro.from_arrays(w, a, b).causality(omega_max=10.0)
        beta = 0.05 * r0["scale"]  # 5 % of max|K|
        r = gyrowec.Hydro.from_arrays(w, a, b + beta * np.exp(-((w - wb) / sig) ** 2)).causality(omega_max=10.0)
        self.assertGreater(r["residual_max"], 50 * r0["residual_max"])
        # the near term (2/sqrt(pi)) D((w - wb)/sig) peaks at 0.6105 beta, 0.924 sig from the centre
        self.assertLess(abs(abs(r["omega_at_max"] - wb) - 0.924 * sig), 0.1 * sig)
        self.assertGreater(r["residual_max"] * r["scale"], 0.60 * beta)
        self.assertLess(r["residual_max"] * r["scale"], 0.70 * beta)
        # the whole curve: e = -w (dA - c0' - c1' w^2), dA the bump's PV in closed form
        band = w <= 10.0
        x = w[band]
        dA = -2.0 * beta / (math.sqrt(math.pi) * x) * (_dawson((x - wb) / sig) + _dawson((x + wb) / sig))
        M = np.column_stack([np.ones_like(x), x ** 2])
        c = np.linalg.lstsq(M, dA, rcond=None)[0]
        want = -x * (dA - M @ c)
        self.assertLess(np.max(np.abs(r["residual"][band] - want)), 0.005 * beta)

    def test_errors(self):
        w, a, b = self.sampled(0.1, 10.0)
        hyd = gyrowec.Hydro.from_arrays(w, a, b)
        for lo, hi, status in ((2.0, 1.0, "GW_EINVAL"), (-1.0, 0.0, "GW_EINVAL"), (float("nan"), 0.0, "GW_ENONFINITE"),
                               (0.0, float("inf"), "GW_ENONFINITE"), (1.0, 1.25, "GW_ESIZE")):
            with self.assertRaises(gyrowec.Error) as e:
                hyd.causality(lo, hi)
            self.assertEqual(e.exception.status, status, (lo, hi))
            self.assertEqual(e.exception.function, "gw_radfit_causality")
        with self.assertRaises(gyrowec.Error) as e:
            gyrowec.Hydro.from_arrays(w, 0 * a, 0 * b).causality()
        self.assertEqual(e.exception.status, "GW_ESING")
        with self.assertRaises(TypeError):
            hyd.causality("1")


class Sea(unittest.TestCase):
    def test_pm_energy_period_and_variance(self):
        s = gyrowec.SeaState("pm", hs=2.0, tp=10.0, components=400)
        self.assertAlmostEqual(s.energy_period() / 10.0, 0.8572, places=3)
        w = np.linspace(1e-3, 6.0, 20001)
        m0 = np.trapz(s.spectrum(w), w) if hasattr(np, "trapz") else np.trapezoid(s.spectrum(w), w)
        self.assertAlmostEqual(m0, 2.0 ** 2 / 16, places=3)
        comps = s.wave()
        self.assertEqual(comps.shape, (400, 3))
        sim = gyrowec.Simulator(**dict(gyrowec.paper_case(), wave=comps * [1000.0, 1, 1]))
        self.assertTrue(np.isfinite(sim.run(5.0)["pitch"]).all())
        with self.assertRaises(gyrowec.Error) as e:
            gyrowec.SeaState(hs=-1)
        self.assertEqual(e.exception.status, "GW_EINVAL")


class Layouts(unittest.TestCase):
    def test_a_changed_struct_is_named_at_import(self):
        saved = _lib.S["gw_sim_state"]
        try:
            import ctypes
            _lib.S["gw_sim_state"] = type("gw_sim_state", (ctypes.Structure,),
                                          {"_fields_": [("struct_size", ctypes.c_size_t)] + saved._fields_})
            with self.assertRaises(ImportError) as e:
                _lib.check_layouts()
            self.assertIn("gw_sim_state", str(e.exception))
        finally:
            _lib.S["gw_sim_state"] = saved
        _lib.check_layouts()


if __name__ == "__main__":
    unittest.main()
