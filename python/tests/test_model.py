# SPDX-License-Identifier: BSD-3-Clause
"""The v0.3 model surface of the package against independent truths: the
PTO law's formula, reset clearing held inputs (bit-for-bit equal to a fresh
simulator), the six-DOF energy balance, time domain against the linear
frequency-domain power (LINEAR units, small wave), twin units cancelling
the yaw moment, and the environment's seeding and reset."""
import math
import os
import unittest

import numpy as np

import gyrowec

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


class PtoLawFormula(unittest.TestCase):
    def test_sine_spring_reactive_damping_and_ratings(self):
        law = gyrowec.PtoLaw("sine", stiffness=120.0, damping=-7.0, reactive=True)
        eps, rate = np.linspace(-2.5, 2.5, 11), np.linspace(1.0, -3.0, 11)
        np.testing.assert_allclose(law.torque(eps, rate), -120.0 * np.sin(eps) + 7.0 * rate, rtol=1e-14, atol=1e-12)
        lin = gyrowec.PtoLaw(stiffness=120.0, damping=7.0, torque_max=50.0)
        t = lin.torque(eps, rate)
        np.testing.assert_allclose(t, np.clip(-120.0 * eps - 7.0 * rate, -50, 50), rtol=1e-14)
        pw = gyrowec.PtoLaw(damping=10.0, power_max=40.0)
        self.assertAlmostEqual(pw.torque(0.0, 4.0) * 4.0, -40.0, places=10)  # |T eps'| held at the rating
        self.assertAlmostEqual(pw.torque(0.0, 1.0), -10.0, places=12)

    def test_limiting_damping(self):
        law = gyrowec.PtoLaw(damping=10.0, precession_limit=1.0, limit_onset_ratio=0.5, limit_gain=8.0)
        u = (0.9 - 0.5) / 0.5
        self.assertAlmostEqual(law.torque(0.9, 1.0), -10.0 * (1 + 8.0 * u ** 3), places=10)
        self.assertAlmostEqual(law.torque(0.4, 1.0), -10.0, places=12)

    def test_simulator_reports_the_law_it_was_given(self):
        case = gyrowec.paper_case()
        law = gyrowec.PtoLaw("sine", stiffness=57.02, damping=-1.0, reactive=True, torque_max=300.0)
        s = gyrowec.Simulator(**dict(case, pto=law))
        self.assertEqual(s.pto_law, law)
        s.set_pto(10.0, 20.0)
        self.assertEqual(s.pto_law, gyrowec.PtoLaw(stiffness=10.0, damping=20.0))


class ResetClearsInputs(unittest.TestCase):
    def test_simulator_reset_equals_a_fresh_simulator(self):
        case = gyrowec.paper_case()
        a, b = gyrowec.Simulator(**case), gyrowec.Simulator(**case)
        a.set_moment(2000.0)
        a.set_pto_torque(30.0)
        a.step(150)
        a.reset()
        self.assertEqual(a.state()["pto_torque"], b.state()["pto_torque"])
        ra, rb = a.run(5.0, every=5), b.run(5.0, every=5)
        for k in ra:
            np.testing.assert_array_equal(ra[k], rb[k], err_msg=k)

    def test_env_reset_clears_the_last_action(self):
        env = gyrowec.GyroWecEnv(seas=[(1.0, 7.0)], episode_steps=50)
        env.reset(seed=5)
        for _ in range(20):
            env.step([1.0])
        o1, _ = env.reset(seed=9)
        r1 = [env.step([0.0])[1] for _ in range(30)]
        fresh = gyrowec.GyroWecEnv(seas=[(1.0, 7.0)], episode_steps=50)
        o2, _ = fresh.reset(seed=9)
        r2 = [fresh.step([0.0])[1] for _ in range(30)]
        np.testing.assert_array_equal(o1, o2)
        self.assertEqual(r1, r2)


class Env(unittest.TestCase):
    def test_api_and_reward_is_net_electrical_power(self):
        env = gyrowec.GyroWecEnv(seas=[(1.0, 6.0), (2.0, 9.0)], episode_steps=40)
        obs, info = env.reset(seed=1)
        self.assertEqual(obs.shape, env.observation_space.shape)
        self.assertEqual(env.action_space.shape, (1,))
        self.assertIn(info["hs"], (1.0, 2.0))
        e0 = env.sim.power()["net_electrical_energy"]
        total, n, trunc = 0.0, 0, False
        while not trunc:
            obs, r, term, trunc, _ = env.step(env.action_space.sample())
            self.assertFalse(term)
            total += r
            n += 1
        self.assertEqual(n, 40)
        # mean reward x episode time = the net electrical energy of the episode
        e1 = env.sim.power()["net_electrical_energy"]
        self.assertAlmostEqual(total * env.sim.dt, e1 - e0, delta=1e-9 * max(1.0, abs(e1)))
        with self.assertRaises(gyrowec.Error):
            env.step([0.0, 1.0])
        with self.assertRaises(gyrowec.Error):
            env.step([math.nan])

    def test_same_seed_same_episode(self):
        runs = []
        for _ in range(2):
            env = gyrowec.GyroWecEnv(seas=[(1.0, 6.0), (2.0, 9.0), (1.5, 7.0)], episode_steps=25)
            obs, info = env.reset(seed=42)
            runs.append((info, [env.step([0.3])[1] for _ in range(25)]))
        self.assertEqual(runs[0], runs[1])


@unittest.skipUnless(NC_READABLE, "shared data not found (GW_DATA_DIR) or built without NetCDF")
class SixDof(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        bem = gyrowec.load_bem(NC)
        cls.bem = bem
        cls.mimo = gyrowec.fit_body_radiation(bem, 0, "all")
        cls.mass = np.diag([76340.0, 76340.0, 76340.0, 247341.6, 247341.6, 477125.0])
        cls.moor = np.diag([2.0e4, 2.0e4, 0, 0, 0, 2.0e5])
        cls.k = int(np.argmin(np.abs(bem.omega - 2.2)))

    def body(self, model, amplitude, units=2):
        gyro = dict(spin_inertia=200.0, transverse_inertia=100.0, gimbal_inertia=[50.0, 0, 0], spin_speed=150.0,
                    model=model)
        om = self.bem.omega[self.k]
        law = gyrowec.PtoLaw(stiffness=gyrowec.resonant_stiffness(gyro, om), damping=4000.0)
        mounts = gyrowec.twin_mounts()[:units]
        wave = gyrowec.BodyWave.regular(om, self.bem.excitation[0, self.k], amplitude)
        return gyrowec.Body(self.mass, restoring=self.bem.restoring[0] + self.moor, damping=self.moor,
                            radiation=self.mimo, units=[gyrowec.Unit(gyro, law, m) for m in mounts], wave=wave,
                            dt=0.01), om

    def test_mimo_fit_quality_and_passivity(self):
        self.assertGreaterEqual(self.mimo.margin, 0.0)
        for (i, j), q in self.mimo.quality.items():
            self.assertGreater(q["r2_damping"], 0.98, (i, j))
        self.assertIn((5, 5), self.mimo.quality)

    def test_energy_balance_closes(self):
        b, _ = self.body("full", 0.25)
        e0 = b.energy()["mechanical_energy"]
        b.step(3000)
        e = b.energy()
        supplied = e["excitation_work"] + e["external_work"] + e["motor_work"]
        spent = (e["mechanical_energy"] - e0 + e["pto_energy"] + e["radiated_energy"] + e["damping_loss"] +
                 e["restoring_work"] + e["endstop_loss"] + e["friction_loss"])
        self.assertLess(abs(supplied - spent), 1e-6 * e["excitation_work"])
        self.assertGreater(e["pto_energy"], 0.0)

    def test_time_domain_power_equals_linear_theory(self):
        b, om = self.body("linear", 0.05)
        period = 2 * math.pi / om
        out = b.run(steps=12000, every=1, channels=["t", "pto_power"])
        t = out["t"]
        win = t >= t[-1] - 10 * period  # ten periods of the steady state
        td = out["pto_power"][win].sum(axis=1).mean()
        lin = b.linear_response(om, self.bem.excitation[0, self.k] * 0.05)["mean_power"]
        self.assertAlmostEqual(td / lin, 1.0, delta=0.01)

    def test_twin_units_cancel_the_yaw_moment(self):
        single, _ = self.body("full", 0.25, units=1)
        twin, _ = self.body("full", 0.25, units=2)
        ys = np.abs(single.run(steps=2000, every=5, channels=["moment_on_hull"])["moment_on_hull"][:, :, 2].sum(1))
        yt = np.abs(twin.run(steps=2000, every=5, channels=["moment_on_hull"])["moment_on_hull"][:, :, 2].sum(1))
        self.assertLess(yt.max(), 0.05 * ys.max())

    def test_save_restore_and_reset(self):
        b, _ = self.body("full", 0.25)
        b.step(100)
        snap = b.save_state()
        b.set_force([1e4, 0, 0, 0, 0, 0])
        b.step(100)
        after = b.state()
        b.restore_state(snap)
        b.step(100)
        self.assertEqual(b.state()["t"], after["t"])
        b.reset()
        fresh, _ = self.body("full", 0.25)
        b.step(50)
        fresh.step(50)
        np.testing.assert_array_equal(b.state()["x"], fresh.state()["x"])  # the force was cleared

    def test_fixed_controller_equals_the_same_law(self):
        a, _ = self.body("full", 0.25)
        b, _ = self.body("full", 0.25)
        law = a.pto_law(0)
        for u in (0, 1):
            b.set_controller(u, dict(mode="fixed", stiffness=law.stiffness, damping=law.damping))
        ra, rb = a.run(steps=500, every=5), b.run(steps=500, every=5)
        np.testing.assert_array_equal(ra["x"], rb["x"])
        np.testing.assert_array_equal(ra["pto_torque"], rb["pto_torque"])
        with self.assertRaises(gyrowec.Error):  # the controller's state is not saved: refused
            b.save_state()

    def test_mimo_kernel_reproduces_the_data(self):
        w = self.bem.omega
        band = (w > 0.5) & (w < 4.0)
        K = self.mimo.kernel(w[band])
        A, B = self.bem.added_mass[band], self.bem.damping[band]
        for i in (0, 2, 4):  # surge, heave, pitch: B = Re K, A - A_inf = Im K / w
            err = np.abs(K[:, i, i].real - B[:, i, i]).max() / np.abs(B[:, i, i]).max()
            self.assertLess(err, 0.05, i)
            am = K[:, i, i].imag / w[band] + self.mimo.a_inf[i, i]
            err = np.abs(am - A[:, i, i]).max() / np.abs(A[:, i, i]).max()
            self.assertLess(err, 0.05, i)

    def test_body_sea_wave_and_linear_sea_power(self):
        b, _ = self.body("linear", 0.25)
        sea = gyrowec.SeaState("jonswap", hs=1.0, tp=3.5, components=64, seed=3)
        w = gyrowec.body_sea_wave(sea, self.bem.omega, self.bem.excitation[0])
        self.assertEqual(len(w), 64)
        # the same component frequencies and elevation amplitudes as the pitch-only sea
        elev = sea.wave()
        np.testing.assert_array_equal(w.omega, elev[:, 1])
        p, per_unit = b.linear_sea_power(w)
        self.assertGreater(p, 0)
        self.assertAlmostEqual(per_unit.sum(), p, delta=1e-9 * p)
        self.assertEqual(b.stability()["verdict"], "stable")
        self.assertTrue(np.all(b.eigenvalues().real < 0))


if __name__ == "__main__":
    unittest.main()
