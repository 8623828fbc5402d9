# SPDX-License-Identifier: BSD-3-Clause
"""Hostile callers of the Python package (issue 22): integers are never
wrapped or truncated on their way into ctypes, paths with an embedded NUL
are refused, a refused Hydro never owns (and later frees) the caller's
handle, wrong types raise TypeError and bad values gyrowec.Error (a
ValueError) with the reason; errors carry the library's log lines."""
import ctypes
import gc
import math
import os
import tempfile
import unittest

import numpy as np

import gyrowec
from gyrowec import _lib

CSV = os.path.join(os.environ.get("GW_DATA_DIR", ""), "hydro", "cylinder_wamit.csv")
TMP = os.environ.get("GW_TMP_DIR") or tempfile.gettempdir()


def sim():
    return gyrowec.Simulator(**gyrowec.paper_case())


class Integers(unittest.TestCase):
    def test_step_refuses_negative_and_oversized_counts(self):
        s = sim()
        for n in (-1, 2 ** 64 + 5, 2 ** 64):
            with self.assertRaises(gyrowec.Error) as cm:
                s.step(n)
            self.assertIn(str(n), str(cm.exception))
        self.assertEqual(s.state()["t"], 0.0)  # nothing ran
        s.step(2)
        self.assertAlmostEqual(s.state()["t"], 0.02, places=15)

    def test_step_refuses_non_integers(self):
        s = sim()
        for n in (1.5, "3", None, 2.0):
            with self.assertRaises(TypeError):
                s.step(n)
        self.assertEqual(s.state()["t"], 0.0)

    def test_spin_mode_and_model_out_of_range(self):
        case = gyrowec.paper_case()
        for field, v in (("spin_mode", 2 ** 40), ("model", 2 ** 40), ("spin_mode", 7), ("model", "bogus")):
            gy = dict(case["gyro"], **{field: v})
            with self.assertRaises(gyrowec.Error) as cm:
                gyrowec.Simulator(**dict(case, gyro=gy))
            self.assertIn(field, str(cm.exception))
            self.assertIsInstance(cm.exception, ValueError)

    def test_c_int_fields_are_range_checked(self):
        with self.assertRaises(gyrowec.Error):
            gyrowec.fit_radiation(gyrowec.Hydro.from_arrays([1, 2, 3, 4], [1, 1, 1, 1], [1, 1, 1, 1]),
                                  order_max=2 ** 40)
        with self.assertRaises(gyrowec.Error):
            gyrowec.SeaState(components=2 ** 64 + 1)

    @unittest.skipUnless(os.path.exists(CSV), "shared data not found (GW_DATA_DIR)")
    def test_load_hydro_body_out_of_range(self):
        for body in (2 ** 40, 2 ** 31, -1):
            with self.assertRaises(gyrowec.Error) as cm:
                gyrowec.load_hydro(CSV, body=body)
            self.assertEqual(cm.exception.status, "GW_ESIZE")
        with self.assertRaises(TypeError):
            gyrowec.load_hydro(CSV, body=0.0)
        with self.assertRaises(gyrowec.Error):
            gyrowec.load_hydro(CSV, dof=(5, 2 ** 32 + 5))
        self.assertGreater(len(gyrowec.load_hydro(CSV, body=0)), 4)


class Paths(unittest.TestCase):
    def test_embedded_nul_is_refused(self):
        for f in (gyrowec.load_bem, gyrowec.load_hydro, gyrowec.Scatter.load):
            with self.assertRaises(gyrowec.Error) as cm:
                f(CSV + "\0.ignored")
            self.assertIn("NUL", str(cm.exception))
            with self.assertRaises(gyrowec.Error):
                f(os.fsencode(CSV) + b"\0x")

    def test_wrong_path_types(self):
        for bad in (None, 3, 2.5, ["a"]):
            with self.assertRaises(TypeError):
                gyrowec.load_bem(bad)

    @unittest.skipUnless(os.path.exists(CSV), "shared data not found (GW_DATA_DIR)")
    def test_pathlike_is_accepted(self):
        import pathlib
        self.assertGreater(gyrowec.load_bem(pathlib.Path(CSV)).omega.size, 4)


class HydroOwnership(unittest.TestCase):
    def test_refused_bulk_does_not_own_the_handle(self):
        owner = gyrowec.Hydro.from_arrays([1, 2, 3, 4], [1, 2, 3, 4], [4, 3, 2, 1])
        raw = owner._h.value
        for bulk in ((np.ones(3), np.ones(4), np.ones(4), None), ("a", "b"), 5):
            o = gyrowec.Hydro.__new__(gyrowec.Hydro)
            with self.assertRaises((gyrowec.Error, TypeError)):
                o.__init__(raw, bulk)
            self.assertIsNone(o._h)  # __del__ will not free the caller's handle
            del o
            gc.collect()
        # the owner's handle is still the live object it was
        self.assertEqual(_lib.lib.gw_hydro_size(ctypes.c_void_p(raw)), 4)
        w, a, b = ctypes.c_double(), ctypes.c_double(), ctypes.c_double()
        self.assertEqual(_lib.lib.gw_hydro_get(ctypes.c_void_p(raw), 3, ctypes.byref(w), ctypes.byref(a),
                                               ctypes.byref(b)), 0)
        self.assertEqual(w.value, 4.0)

    def test_bad_handles(self):
        for h in (None, 0, -5, "x", 1.0, True):
            with self.assertRaises(TypeError):
                gyrowec.Hydro(h)


class Types(unittest.TestCase):
    def test_type_errors_not_attribute_or_key_errors(self):
        case = gyrowec.paper_case()
        with self.assertRaises(TypeError):
            gyrowec.Simulator(hull="heavy")
        with self.assertRaises(TypeError):
            gyrowec.Simulator(**dict(case, gyro=[1, 2]))
        with self.assertRaises(TypeError):
            gyrowec.Simulator(**dict(case, pto=3))
        with self.assertRaises(TypeError):
            gyrowec.PtoLaw(stiffness="stiff")
        with self.assertRaises(TypeError):
            gyrowec.fit_radiation(None)
        with self.assertRaises(TypeError):
            sim().set_pto_torque("1")
        with self.assertRaises(TypeError):
            sim().restore_state("abc")
        with self.assertRaises(gyrowec.Error):
            gyrowec.Simulator(**dict(case, hull=dict(case["hull"], mass=1.0)))  # unknown field
        with self.assertRaises(gyrowec.Error):
            gyrowec.SeaState(spectrum="bretschneider")
        with self.assertRaises(gyrowec.Error):
            gyrowec.dof_mask(["pitch", "wobble"])
        with self.assertRaises(TypeError):
            gyrowec.SeaState().wave(rao="cylinder")
        with self.assertRaises(gyrowec.Error):
            gyrowec.Simulator(**dict(case, hull=dict(case["hull"], radiation={"A": [[1.0]]})))
        with self.assertRaises(TypeError):
            gyrowec.Simulator(**dict(case, hull=dict(case["hull"], radiation=[1, 2])))
        with self.assertRaises(TypeError):
            gyrowec.Body(np.eye(6), units=["gyro"])


class Reasons(unittest.TestCase):
    def test_pto_law_errors_name_the_field(self):
        cases = ((dict(damping=-1.0), "reactive"), (dict(torque_max=0.0), "torque_max"),
                 (dict(power_max=-1.0), "power_max"), (dict(stiffness=math.inf), "stiffness"),
                 (dict(limit_gain=-1.0), "limit_gain"), (dict(spring="cubic"), "spring"))
        for kw, word in cases:
            with self.assertRaises(gyrowec.Error) as cm:
                gyrowec.PtoLaw(**kw)
            self.assertIn(word, str(cm.exception), kw)
            self.assertIsInstance(cm.exception, ValueError)
        self.assertEqual(gyrowec.PtoLaw(damping=-1.0, reactive=True).damping, -1.0)

    def test_gyro_errors_name_the_field(self):
        case = gyrowec.paper_case()
        with self.assertRaises(gyrowec.Error) as cm:
            gyrowec.Simulator(**dict(case, gyro=dict(case["gyro"], spin_inertia=-3.0)))
        self.assertIn("spin_inertia", str(cm.exception))
        self.assertEqual(cm.exception.status, "GW_EINVAL")

    def test_library_log_lines_reach_the_message(self):
        path = os.path.join(TMP, "py_hardening_bad.csv")
        with open(path, "w") as f:
            f.write("omega,added_mass,damping\n1.0,2.0,3.0\n2.0,abc,4.0\n")
        with self.assertRaises(gyrowec.Error) as cm:
            gyrowec.load_hydro(path)
        e = cm.exception
        self.assertTrue(e.log, "no log lines collected")
        self.assertIn("log: ", str(e))
        self.assertIn(e.log[0], str(e))
        os.remove(path)


if __name__ == "__main__":
    unittest.main()
