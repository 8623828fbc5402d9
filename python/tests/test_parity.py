# SPDX-License-Identifier: BSD-3-Clause
"""The v0.3 parity and drag surface of the package against independent truths
(test_bitwise.py checks the same calls bit for bit against the C library):

- Body.set_losses: with the spin HELD at W0 (FULL model) the bearing friction
  dissipates (b W0^2 + c W0^2 / sqrt(W0^2 + w_s^2)) per second exactly, and the
  six-DOF energy balance closes only with friction_loss, endstop_loss and
  drag_loss in it;
- Body.power(): the u = nunits figures are the sums of the per-unit ones;
- drag: drag_loss equals the integral of b_q |v|^3 computed here from the
  sampled velocities (composite Simpson over every step), the balances of both
  simulators close with it, it is kept across reset, bad values are refused
  with the simulator unchanged;
- statistics count the steps, and stiff drag is substepped;
- GyroWecEnv on a Body: the action reaches every unit's PTO torque (law +
  command), and the reward integrates to the vehicle's net electrical energy.
"""
import math
import unittest

import numpy as np

import gyrowec

GYRO = dict(spin_inertia=200.0, transverse_inertia=100.0, gimbal_inertia=[50.0, 0, 0], spin_speed=150.0)
MASS = [1.0e4, 1.0e4, 1.0e4, 2.0e4, 2.0e4, 2.0e4]
REST = [1.0e4, 1.0e4, 1.0e5, 1.0e5, 1.0e5, 1.0e4]
AMP = [[2.0e3, 0.0, 1.0e4, 0.0, 3.0e4, 0.0]]
PHASE = [[0.0, 0.0, 0.3, 0.0, -0.5, 0.0]]


def make_body(precession_limit=math.inf, drag=None, dofs="all", dt=0.01):
    g = dict(GYRO, precession_limit=precession_limit)
    law = gyrowec.PtoLaw(stiffness=gyrowec.resonant_stiffness(g, 1.5), damping=3000.0)
    units = [gyrowec.Unit(g, law, m) for m in gyrowec.twin_mounts()]
    return gyrowec.Body(MASS, a_inf=[1.0e3] * 6, restoring=REST, damping=[1.0e3] * 6, units=units,
                        wave=gyrowec.BodyWave([1.5], AMP, PHASE), dt=dt, quadratic_damping=drag, dofs=dofs)


def body_balance(e, e0):
    """supplied - spent of gw_body_energy (body.h)."""
    supplied = e["excitation_work"] + e["external_work"] + e["motor_work"]
    spent = (e["mechanical_energy"] - e0 + e["pto_energy"] + e["radiated_energy"] + e["damping_loss"] +
             e["restoring_work"] + e["endstop_loss"] + e["friction_loss"] + e["drag_loss"])
    return supplied - spent


def simpson(y, h):
    """Composite Simpson over an odd number of equally spaced samples."""
    assert len(y) % 2 == 1
    return h / 3.0 * (y[0] + y[-1] + 4.0 * y[1:-1:2].sum() + 2.0 * y[2:-1:2].sum())


class BodyLosses(unittest.TestCase):
    def test_friction_loss_is_the_held_spin_formula_and_closes_the_balance(self):
        b = make_body(precession_limit=0.2, drag=[50.0, 0.0, 2.0e3, 0.0, 5.0e4, 0.0])
        bv, bc, ws = 0.02, 1.0, 3.0
        b.set_losses(0, generator_efficiency=0.9, motor_efficiency=0.85, bearing_viscous=bv, bearing_coulomb=bc,
                     coulomb_smoothing=ws)
        e0 = b.energy()["mechanical_energy"]
        b.step(300)
        b.set_pto_torque(0, 150.0)
        b.set_pto_torque(1, -80.0)
        b.step(300)
        e = b.energy()
        w0 = GYRO["spin_speed"]
        self.assertEqual(b.unit(0)["spin_rate"], w0)  # HELD, FULL: the spin rate stays W0
        expected = (bv * w0 ** 2 + bc * w0 ** 2 / math.sqrt(w0 ** 2 + ws ** 2)) * b.t
        self.assertAlmostEqual(e["friction_loss"] / expected, 1.0, delta=1e-10)  # rounding of 600 RK4 steps
        self.assertEqual(b.power(0)["friction_loss"], e["friction_loss"])
        self.assertEqual(b.power(1)["friction_loss"], 0.0)  # unit 1 is lossless
        # every term is needed: friction, end stop (both units reach their stops) and drag
        self.assertGreater(e["endstop_loss"], 0.0)
        self.assertGreater(e["drag_loss"], 0.0)
        r = body_balance(e, e0)
        self.assertLess(abs(r), 1e-6 * e["excitation_work"])
        for k in ("friction_loss", "endstop_loss", "drag_loss"):
            self.assertGreater(abs(r + e[k]), 100 * abs(r), k)
        self.assertAlmostEqual(b.endstop(0)["energy"] + b.endstop(1)["energy"], e["endstop_loss"],
                               delta=1e-9 * e["endstop_loss"])
        # the efficiency: generator output = eta_g x shaft power of a generating unit
        p0 = b.power(0)
        if p0["pto_power"] > 0:
            self.assertAlmostEqual(p0["generator_power"], 0.9 * p0["pto_power"], delta=1e-9 * p0["pto_power"])

    def test_power_of_all_units_is_the_sum(self):
        b = make_body(precession_limit=0.2)
        b.set_losses(1, generator_efficiency=0.8, bearing_viscous=0.01)
        b.set_pto_torque(1, 40.0)
        b.step(400)
        total = b.power()
        parts = [b.power(0), b.power(1)]
        self.assertEqual(list(total), list(parts[0]))
        for k in total:
            s = parts[0][k] + parts[1][k]
            self.assertAlmostEqual(total[k], s, delta=1e-12 * max(1.0, abs(parts[0][k]) + abs(parts[1][k])), msg=k)
        self.assertAlmostEqual(total["pto_energy"], b.energy()["pto_energy"], delta=1e-9 * abs(total["pto_energy"]))
        with self.assertRaises(gyrowec.Error) as cm:
            b.power(2)
        self.assertEqual(cm.exception.status, "GW_ESIZE")

    def test_commanded_torque_adds_to_the_law_and_reset_clears_it(self):
        b = make_body()
        law = b.pto_law(0)
        b.step(50)
        b.set_pto_torque(0, 250.0)
        b.step(1)
        d = b.unit(0)
        self.assertAlmostEqual(d["pto_torque"] - law.torque(d["precession"], d["precession_rate"]), 250.0,
                               delta=1e-9 * 250.0)
        b.reset()
        fresh = make_body()
        b.step(100)
        fresh.step(100)
        np.testing.assert_array_equal(b.state()["x"], fresh.state()["x"])


class Drag(unittest.TestCase):
    def test_pitch_drag_loss_is_the_integral_and_the_balance_closes(self):
        case = gyrowec.paper_case()
        bq = 2.0e4
        s = gyrowec.Simulator(**case, quadratic_damping=bq)
        e0 = s.energy()["mechanical_energy"]  # the spin's kinetic energy
        n = 2000  # 20 s, even: Simpson over n + 1 samples
        out = s.run(n * s.dt, every=1, channels=["pitch_rate"])
        e = s.energy()
        ref = simpson(bq * np.abs(out["pitch_rate"]) ** 3, s.dt)
        self.assertAlmostEqual(e["drag_loss"] / ref, 1.0, delta=1e-5)
        supplied = e["excitation_work"] + e["motor_work"]
        spent = e["mechanical_energy"] - e0 + e["pto_energy"] + e["radiated_energy"] + e["damping_loss"] + e["drag_loss"]
        self.assertLess(abs(supplied - spent), 1e-6 * e["excitation_work"])
        self.assertGreater(abs(supplied - spent + e["drag_loss"]), 1e3 * abs(supplied - spent))
        # drag takes energy out of the hull: less pitch than without it
        free = gyrowec.Simulator(**case).run(n * case["dt"], every=1, channels=["pitch"])["pitch"]
        p = s.run(2 * n * s.dt, every=1, channels=["pitch"])["pitch"]
        self.assertLess(np.abs(p).max(), np.abs(free[n // 2:]).max())
        # kept across reset: the same run again, bit for bit
        s.reset()
        self.assertEqual(s.quadratic_damping, bq)
        again = s.run(n * s.dt, every=1, channels=["pitch_rate"])
        np.testing.assert_array_equal(again["pitch_rate"], out["pitch_rate"])
        self.assertEqual(s.energy()["drag_loss"], e["drag_loss"])

    def test_body_drag_loss_is_the_integral_per_dof(self):
        bq = np.array([50.0, 0.0, 2.0e3, 0.0, 5.0e4, 0.0])
        b = make_body(drag=bq)
        np.testing.assert_array_equal(b.quadratic_damping, bq)
        e0 = b.energy()["mechanical_energy"]
        n = 2000
        out = b.run(steps=n, every=1, channels=["v"])
        e = b.energy()
        ref = simpson((bq * np.abs(out["v"]) ** 3).sum(axis=1), b.dt)
        self.assertAlmostEqual(e["drag_loss"] / ref, 1.0, delta=1e-5)
        self.assertLess(abs(body_balance(e, e0)), 1e-6 * e["excitation_work"])
        # a scalar sets all six
        b.set_quadratic_damping(7.0)
        np.testing.assert_array_equal(b.quadratic_damping, np.full(6, 7.0))

    def test_bad_values_are_refused_and_leave_the_simulator_unchanged(self):
        s = gyrowec.Simulator(**gyrowec.paper_case(), quadratic_damping=10.0)
        for v, status in ((-1.0, "GW_EINVAL"), (math.nan, "GW_ENONFINITE"), (math.inf, "GW_ENONFINITE")):
            with self.assertRaises(gyrowec.Error) as cm:
                s.set_quadratic_damping(v)
            self.assertEqual(cm.exception.status, status)
            self.assertEqual(s.quadratic_damping, 10.0)
        ref = gyrowec.Simulator(**gyrowec.paper_case(), quadratic_damping=10.0)
        np.testing.assert_array_equal(s.run(2.0)["pitch"], ref.run(2.0)["pitch"])
        b = make_body(drag=[1.0] * 6, dofs=["heave", "pitch"])
        for v, status in (([0, 0, -1.0, 0, 0, 0], "GW_EINVAL"), ([0, 0, 0, 0, math.nan, 0], "GW_ENONFINITE")):
            with self.assertRaises(gyrowec.Error) as cm:
                b.set_quadratic_damping(v)
            self.assertEqual(cm.exception.status, status)
            np.testing.assert_array_equal(b.quadratic_damping, np.ones(6))
        with self.assertRaises(gyrowec.Error):
            b.set_quadratic_damping([1.0, 2.0])
        b.set_quadratic_damping([-5.0, 0, 1.0, 0, 1.0, math.nan])  # inactive DOFs are ignored
        with self.assertRaises(TypeError):
            b.set_quadratic_damping("x")


class Stats(unittest.TestCase):
    def test_steps_counted_and_stiff_drag_substepped(self):
        s = gyrowec.Simulator(**gyrowec.paper_case())
        s.step(123)
        st = s.stats()
        self.assertEqual((st["steps"], st["substeps"], st["resubstepped_damping"]), (123, 123, 0))
        # 2 b_q |delta'| dt / (I + A_inf) > 0.5: b_q of 1e8 at a pitch rate of ~0.1 rad/s
        s.set_quadratic_damping(1.0e8)
        s.step(100)
        st = s.stats()
        self.assertEqual(st["steps"], 223)
        self.assertGreater(st["resubstepped_damping"], 0)
        self.assertGreater(st["substeps"], 223)
        self.assertGreater(st["max_substeps_in_step"], 1)
        s.reset()
        self.assertEqual(s.stats()["steps"], 0)
        b = make_body(precession_limit=0.2)
        b.step(400)
        bs = b.stats()
        self.assertEqual(bs["steps"], 400)
        self.assertGreater(bs["resubstepped_stop"], 0)  # the units reach their stops
        self.assertGreaterEqual(bs["rk4_steps"], bs["substeps"])


class BodyEnv(unittest.TestCase):
    def test_actions_reach_the_units_and_reward_is_net_electrical_power(self):
        def make(hs, tp, seed):
            b = make_body(precession_limit=0.3)
            b.set_losses(0, generator_efficiency=0.9, bearing_viscous=0.01)
            b.set_losses(1, generator_efficiency=0.9, bearing_viscous=0.01)
            return b

        env = gyrowec.GyroWecEnv(seas=[(1.0, 4.0)], make=make, episode_steps=200, steps_per_action=2,
                                 torque_scale=300.0)
        self.assertEqual(env.action_space.shape, (2,))
        obs, _ = env.reset(seed=3)
        self.assertEqual(obs.shape, (16,))
        e0 = env.sim.power()["net_electrical_energy"]
        total, trunc, k = 0.0, False, 0
        while not trunc:
            a = [0.5 * math.sin(0.1 * k), -0.7]
            obs, r, term, trunc, _ = env.step(a)
            self.assertFalse(term)
            total += r
            k += 1
        self.assertEqual(k, 200)
        e1 = env.sim.power()["net_electrical_energy"]
        self.assertAlmostEqual(total * env.sim.dt * 2, e1 - e0, delta=1e-9 * max(1.0, abs(e1)))
        parts = env.sim.power(0)["net_electrical_energy"] + env.sim.power(1)["net_electrical_energy"]
        self.assertAlmostEqual(e1, parts, delta=1e-9 * max(1.0, abs(e1)))
        # the last action is held on each unit: PTO torque = law + command
        for u, cmd in ((0, 300.0 * 0.5 * math.sin(0.1 * 199)), (1, -210.0)):
            d = env.sim.unit(u)
            law = env.sim.pto_law(u).torque(d["precession"], d["precession_rate"])
            self.assertAlmostEqual(d["pto_torque"] - law, cmd, delta=1e-9 * 300.0)
        # actions change the episode (and clip at +-1)
        env.reset(seed=3)
        r_zero = [env.step([0.0, 0.0])[1] for _ in range(50)]
        env.reset(seed=3)
        r_cmd = [env.step([5.0, -5.0])[1] for _ in range(50)]
        self.assertNotEqual(r_zero, r_cmd)
        d = env.sim.unit(1)
        self.assertAlmostEqual(d["pto_torque"] - env.sim.pto_law(1).torque(d["precession"], d["precession_rate"]),
                               -300.0, delta=1e-9 * 300.0)
        with self.assertRaises(gyrowec.Error):
            env.step([0.0])


if __name__ == "__main__":
    unittest.main()
