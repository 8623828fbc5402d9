# SPDX-License-Identifier: BSD-3-Clause
"""Errors carry the library's reason (issue 20): a refused field raises
gyrowec.Error whose message names the field as the runtime tier's
gw_*_check_reason functions give it ("law.damping: must be >= 0 ..."), for
the PTO law, the controller and the simulators; a reason function this
libgyrowec lacks (another module's, or an older library) is looked up
lazily and the package's own reason is used instead."""
import math
import unittest

import numpy as np

import gyrowec
from gyrowec import _lib

GYRO = dict(spin_inertia=3.07, transverse_inertia=1.53, spin_speed=251.3, model="full", spin_mode="held")


def small_body(units=1, dt=0.01):
    m = np.diag([1e4, 1e4, 1e4, 5e3, 5e3, 5e3])
    k = np.diag([0, 0, 2e5, 1e5, 1e5, 0])
    d = np.diag([1e3] * 6)
    return gyrowec.Body(m, restoring=k, damping=d, dofs="all",
                        units=[gyrowec.Unit(GYRO, gyrowec.PtoLaw(damping=40.0)) for _ in range(units)], dt=dt)


class Reasons(unittest.TestCase):
    def test_pto_law_names_the_field(self):
        with self.assertRaises(gyrowec.Error) as cm:
            gyrowec.PtoLaw(damping=-3.0)
        self.assertEqual(cm.exception.status, "GW_EINVAL")
        self.assertIn("law.damping: must be >= 0 unless law.reactive = 1", str(cm.exception))
        with self.assertRaises(gyrowec.Error) as cm:
            gyrowec.PtoLaw(damping=1.0, power_max=-1.0)
        self.assertIn("law.power_max: must be > 0", str(cm.exception))
        with self.assertRaises(gyrowec.Error) as cm:
            gyrowec.PtoLaw(damping=1.0, limit_onset=0.5, limit_angle=0.4)
        self.assertIn("law.limit_angle", str(cm.exception))

    def test_controller_names_the_field(self):
        b = small_body()
        with self.assertRaises(gyrowec.Error) as cm:
            b.set_controller(0, dict(mode="fixed", damping=10.0, half_periods=7))
        self.assertIn("p.half_periods: must be even", str(cm.exception))
        with self.assertRaises(gyrowec.Error) as cm:  # TRACKING needs the hull (create's reason)
            b.set_controller(0, dict(mode="tracking", omega_init=3.0))
        self.assertIn("gw_control_create", str(cm.exception))
        self.assertIn("hull: must not be NULL in GW_CONTROL_TRACKING", str(cm.exception))

    def test_lazy_lookup_of_absent_reason_functions(self):
        self.assertIsNone(_lib.reason("gw_no_such_module_check_reason", None))
        law = gyrowec.PtoLaw(damping=5.0)
        self.assertIsNone(_lib.reason("gw_pto_law_check_reason", law._law))  # GW_OK: no reason
        # a gyro set: the sim branch's gw_gyro_params_check_reason when this library has it,
        # else the package's own reason; either way the field is named
        with self.assertRaises(gyrowec.Error) as cm:
            gyrowec.Simulator(**dict(gyrowec.paper_case(), gyro=dict(GYRO, spin_inertia=-1.0)))
        self.assertIn("spin_inertia", str(cm.exception))

    def test_simulator_set_pto_law_and_losses(self):
        s = gyrowec.Simulator(**gyrowec.paper_case())
        law = gyrowec.PtoLaw(damping=5.0)
        law._law.damping = -1.0  # a law edited behind the check: the setter's reason names it
        with self.assertRaises(gyrowec.Error) as cm:
            s.set_pto_law(law)
        self.assertIn("law.damping", str(cm.exception))
        with self.assertRaises(gyrowec.Error) as cm:
            s.set_losses(generator_efficiency=1.5)
        msg = str(cm.exception)
        if hasattr(_lib.lib, "gw_sim_loss_params_check_reason"):
            self.assertIn("generator_efficiency: ", msg)
        else:
            print("\n  skipped: gw_sim_loss_params_check_reason not in this libgyrowec (the sim branch adds it)")

    def test_body_unit_law(self):
        b = small_body(units=2)
        law = gyrowec.PtoLaw(damping=5.0)
        law._law.torque_max = 0.0
        with self.assertRaises(gyrowec.Error) as cm:
            b.set_pto_law(1, law)
        self.assertIn("law.torque_max: must be > 0", str(cm.exception))


if __name__ == "__main__":
    unittest.main()
