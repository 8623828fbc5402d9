# SPDX-License-Identifier: BSD-3-Clause
"""GyroWecEnv: a reinforcement-learning environment with the Gymnasium API.

No hard dependency: with gymnasium importable the class is a gymnasium.Env and
observation_space/action_space are gymnasium.spaces.Box; without it they are
plain Box objects of this module (low, high, shape, dtype, sample()).
"""
import ctypes as C
import math

import numpy as np

from . import _lib

try:  # optional
    import gymnasium as _gym
    from gymnasium import spaces as _spaces
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None
    _spaces = None


class Box:
    """A box space (used when gymnasium is not installed): low, high, shape, dtype."""

    def __init__(self, low, high, shape, dtype=np.float64):
        self.low = np.full(shape, low, dtype=dtype)
        self.high = np.full(shape, high, dtype=dtype)
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self._rng = np.random.default_rng()

    def sample(self):
        lo = np.where(np.isfinite(self.low), self.low, -1.0)
        hi = np.where(np.isfinite(self.high), self.high, 1.0)
        return self._rng.uniform(lo, hi).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def __repr__(self):
        return "Box(%s, %s, %s, %s)" % (self.low.min(), self.high.max(), self.shape, self.dtype)


def _box(low, high, shape):
    if _spaces is not None:
        return _spaces.Box(low=low, high=high, shape=shape, dtype=np.float64)
    return Box(low, high, shape)


_Base = _gym.Env if _gym is not None else object


def paper_env_factory(hs, tp, seed, dt=0.01, excitation_flat=9434.0 / 0.5):
    """The default episode model: the seed paper's AUV (gyrowec.paper_case) in an
    irregular JONSWAP sea (hs [m], tp [s], seed) with a flat excitation RAO of
    excitation_flat [N m per m of wave amplitude] (the paper's 9434 N m for a 0.5 m
    amplitude), 100 components. Returns a Simulator."""
    import gyrowec
    case = gyrowec.paper_case()
    sea = gyrowec.SeaState("jonswap", hs=hs, tp=tp, components=100, seed=seed)
    w = sea.wave()
    w[:, 0] *= excitation_flat
    case["wave"] = w
    case["dt"] = dt
    return gyrowec.Simulator(**case)


class GyroWecEnv(_Base):
    """Gymnasium-style environment over a gyrowec simulator.

    Each episode draws one sea state (hs, tp) from `seas` (a list of (hs [m], tp [s])
    or a Scatter: drawn with its probabilities) and a wave seed, and builds the model
    with make(hs, tp, seed) -> Simulator (pitch-only) or Body (six DOF, any number of
    units). Default make: paper_env_factory.

    action: the commanded PTO torque of each unit in units of torque_scale [N m]
    (shape (nunits,); added to each unit's PTO law, held over the step, clipped to
    [-1, 1]); observation: pitch-only (pitch [rad], pitch_rate [rad/s], precession
    [rad], precession_rate [rad/s]); six DOF (x (6), v (6), then each unit's
    precession and rate); reward: net electrical power [W] averaged over the step
    (energy difference / step time; for a Body without v0.3's gw_body_sim_get_power,
    the shaft power of the PTO energy integral) times reward_scale; terminated: a
    non-finite state; truncated: after episode_steps steps. reset(seed) seeds the
    draw, builds the episode's model (every held input starts at 0) and returns
    (obs, info) with info {'hs', 'tp', 'wave_seed'}.
    """

    metadata = {"render_modes": []}

    def __init__(self, seas=((1.0, 8.0),), make=None, episode_steps=2000, steps_per_action=1, torque_scale=1000.0,
                 reward_scale=1.0):
        w = "GyroWecEnv"
        import gyrowec
        self._gw = gyrowec
        if isinstance(seas, gyrowec.Scatter):
            self._seas = list(zip(seas.hs.tolist(), seas.period.tolist()))
            self._prob = seas.probability.copy()
        else:
            try:
                self._seas = [(float(h), float(t)) for h, t in seas]
            except (TypeError, ValueError):
                raise _lib.ArgTypeError(w, _lib.EINVAL, None, "seas: a Scatter or a list of (hs, tp)")
            if not self._seas:
                _lib.bad(w, "seas is empty")
            self._prob = np.full(len(self._seas), 1.0 / len(self._seas))
        self._make = make or paper_env_factory
        self.episode_steps = _lib.integer(episode_steps, "episode_steps", w, 1)
        self.steps_per_action = _lib.integer(steps_per_action, "steps_per_action", w, 1)
        self.torque_scale = _lib.real(torque_scale, "torque_scale", w)
        self.reward_scale = _lib.real(reward_scale, "reward_scale", w)
        self._rng = np.random.default_rng()
        self.sim = None
        self._build(*self._seas[0], 1)
        n_obs = self._obs.size
        self.observation_space = _box(-np.inf, np.inf, (n_obs,))
        self.action_space = _box(-1.0, 1.0, (self.nunits,))

    # ---- model plumbing: direct ctypes calls, buffers made once per episode ----
    def _build(self, hs, tp, seed):
        gw = self._gw
        sim = self._make(hs, tp, seed)
        self.sim = sim
        c = _lib.lib
        if isinstance(sim, gw.Simulator):
            self.nunits = 1
            names = ("pitch", "pitch_rate", "precession", "precession_rate")
            mask = 0
            for n in names:
                mask |= 1 << gw.CHANNELS.index(n)
            self._obs = np.zeros(4)
            obs_p = self._obs.ctypes.data_as(C.POINTER(C.c_double))
            h = sim._s
            pw = _lib.out_struct("gw_sim_power")
            pref = C.byref(pw)
            step, settq, sample, power = c.gw_sim_step, c.gw_sim_set_pto_torque, c.gw_sim_sample, c.gw_sim_get_power
            k = self.steps_per_action

            kz, mz = C.c_size_t(k), C.c_ulong(mask)  # exact ctypes types: the cheapest argument conversion

            def apply(a):
                st = settq(h, a[0])
                if st:
                    _lib.check("gw_sim_set_pto_torque", st)

            def advance():
                return step(h, kz)

            def observe():
                sample(h, mz, obs_p)

            def energy():
                power(h, pref)
                return pw.net_electrical_energy
        elif isinstance(sim, gw.Body):
            self.nunits = sim.nunits
            h = sim._s
            nu = sim.nunits
            self._obs = np.zeros(12 + 2 * nu)
            bm = 0
            for n in ("x", "v", "precession", "precession_rate"):
                bm |= 1 << gw.BODY_CHANNELS.index(n)
            obs_p = self._obs.ctypes.data_as(C.POINTER(C.c_double))
            step, sample, settq, power = (c.gw_body_sim_step, c.gw_body_sim_sample, c.gw_body_sim_set_pto_torque,
                                          c.gw_body_sim_get_power)
            kz, mz, uall = C.c_size_t(self.steps_per_action), C.c_ulong(bm), C.c_size_t(nu)
            pw = _lib.out_struct("gw_sim_power")
            pref = C.byref(pw)
            uz = [C.c_size_t(u) for u in range(nu)]

            def apply(a):
                for u in range(nu):
                    st = settq(h, uz[u], a[u])
                    if st:
                        _lib.check("gw_body_sim_set_pto_torque", st)

            def advance():
                return step(h, kz)

            def observe():
                sample(h, mz, obs_p)

            def energy():  # the vehicle's net electrical energy: the sum over the units (u = nunits)
                st = power(h, uall, pref)
                if st:
                    _lib.check("gw_body_sim_get_power", st)
                return pw.net_electrical_energy
        else:
            raise _lib.ArgTypeError("GyroWecEnv", _lib.EINVAL, None, "make must return a Simulator or a Body")
        self._apply, self._advance, self._observe, self._energy = apply, advance, observe, energy
        self._step_time = sim.dt * self.steps_per_action
        self._scale = self.torque_scale
        self._e = energy()
        self._t = 0

    def reset(self, seed=None, options=None):
        if seed is not None:
            self._rng = np.random.default_rng(_lib.integer(seed, "seed", "GyroWecEnv.reset", 0, 2 ** 64 - 1))
            if hasattr(self.action_space, "seed"):
                self.action_space.seed(seed)
        i = int(self._rng.choice(len(self._seas), p=self._prob))
        hs, tp = self._seas[i]
        wseed = int(self._rng.integers(1, 2 ** 31))
        self._build(hs, tp, wseed)
        self._observe()
        return self._obs.copy(), {"hs": hs, "tp": tp, "wave_seed": wseed}

    def step(self, action):
        # the hot path of a learning loop: plain floats, no numpy calls per step
        try:
            if isinstance(action, np.ndarray):
                vals = action.ravel().tolist()
            elif isinstance(action, (float, int)):
                vals = [float(action)]
            else:
                vals = [float(v) for v in (action if np.ndim(action) else (action,))]
        except (TypeError, ValueError):
            raise _lib.ArgTypeError("GyroWecEnv.step", _lib.EINVAL, None, "action: %d number%s" %
                                    (self.nunits, "" if self.nunits == 1 else "s"))
        if len(vals) != self.nunits:
            _lib.bad("GyroWecEnv.step", "action: %d value%s (one per unit), not %d" %
                     (self.nunits, "" if self.nunits == 1 else "s", len(vals)), _lib.ESIZE)
        sc = self._scale
        out = []
        for v in vals:
            if not math.isfinite(v):
                _lib.bad("GyroWecEnv.step", "action is not finite", _lib.ENONFINITE)
            out.append(sc * (1.0 if v > 1.0 else -1.0 if v < -1.0 else v))
        self._apply(out)
        st = self._advance()
        terminated = False
        if st:
            if st == -2:  # GW_ENONFINITE: the model blew up; the episode ends
                terminated = True
            else:
                _lib.check("step", st)
        self._observe()
        e = self._energy()
        reward = (e - self._e) / self._step_time * self.reward_scale
        self._e = e
        self._t += 1
        truncated = self._t >= self.episode_steps
        return self._obs.copy(), float(reward), terminated, truncated, {}

    def close(self):
        self.sim = None
