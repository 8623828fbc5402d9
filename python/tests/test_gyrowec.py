# SPDX-License-Identifier: BSD-3-Clause
"""Tests of the gyrowec Python package (run by ctest with /usr/bin/python3:
python_unittest). Truths: the C example's printed numbers, gw_sim_step one
by one, the paper kernel's transfer-function poles (numpy.roots), the PM
energy period 0.8572 Tp, and the library's own statuses."""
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
