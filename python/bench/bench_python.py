#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Timing of the Python package against the C calls it wraps (not a test:
figures for docs/benchmarks.md). Usage (from the source tree):

    GYROWEC_LIBRARY=build/dev/libgyrowec.so PYTHONPATH=python \
        /usr/bin/python3 python/bench/bench_python.py [--data DIR] [--repeat N]

1. Body.run of 20000 steps (the Capytaine ellipsoid, 42-state MIMO
   radiation, twin FULL units, regular wave, every channel sampled every
   step) against the bare gw_body_sim_run call on a preallocated buffer
   (one ctypes call: the C call's own time plus ~1 us).
2. A Python step loop with one action per step: GyroWecEnv.step (set the
   commanded torque, gw_sim_step, sample the observation, read the net
   electrical energy) on the paper's AUV (one wave component) and on the
   default irregular sea (100 components), against gw_sim_step alone.
Best of N repeats (default 5) of each figure.
"""
import argparse
import ctypes as C
import os
import platform
import time

import numpy as np

import gyrowec
from gyrowec import _lib


def best(f, repeat):
    t = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        t.append(time.perf_counter() - t0)
    return min(t)


def body_case(data):
    bem = gyrowec.load_bem(os.path.join(data, "hydro", "raw", "capytaine_ellipsoid", "ellipsoid_hydrodynamics.nc"))
    mimo = gyrowec.fit_body_radiation(bem)
    k = int(np.argmin(np.abs(bem.omega - 2.2)))
    gyro = dict(spin_inertia=200.0, transverse_inertia=100.0, gimbal_inertia=[50.0, 0, 0], spin_speed=150.0)
    law = gyrowec.PtoLaw(stiffness=gyrowec.resonant_stiffness(gyro, bem.omega[k]), damping=4000.0)
    moor = np.diag([2.0e4, 2.0e4, 0, 0, 0, 2.0e5])

    def make():
        return gyrowec.Body(np.diag([76340.0, 76340.0, 76340.0, 247341.6, 247341.6, 477125.0]),
                            restoring=bem.restoring[0] + moor, damping=moor, radiation=mimo,
                            units=[gyrowec.Unit(gyro, law, m) for m in gyrowec.twin_mounts()],
                            wave=gyrowec.BodyWave.regular(bem.omega[k], bem.excitation[0, k], 0.25))
    return make, mimo


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", default=os.environ.get("GW_DATA_DIR", "../shared/data"),
                    help="shared data folder (default $GW_DATA_DIR or ../shared/data)")
    ap.add_argument("--repeat", type=int, default=5, help="repeats per figure, best taken (default 5)")
    a = ap.parse_args()
    print("machine: %s, %s, Python %s, numpy %s, gyrowec %s (%s)" % (
        platform.node(), platform.processor() or platform.machine(), platform.python_version(), np.__version__,
        gyrowec.__version__, gyrowec.LIBRARY_PATH))
    print("date: %s" % time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()))

    make, mimo = body_case(a.data)
    n = 20000
    bodies = [make() for _ in range(a.repeat)]
    it = iter(bodies)
    t_py = best(lambda: next(it).run(steps=n, every=1), a.repeat)
    bodies = [make() for _ in range(a.repeat)]
    mask = (1 << len(gyrowec.BODY_CHANNELS)) - 1
    ncol = C.c_size_t()
    _lib.lib.gw_body_sim_row_width(bodies[0]._s, mask, C.byref(ncol))
    buf = np.empty((n, ncol.value))
    rows = C.c_size_t()
    it = iter(bodies)
    t_c = best(lambda: _lib.lib.gw_body_sim_run(next(it)._s, n, 1, mask, buf.ctypes.data_as(C.POINTER(C.c_double)),
                                                n, C.byref(rows)), a.repeat)
    print("Body.run %d steps (%d radiation states, 2 FULL units, %d columns every step): Python %.1f ms, "
          "gw_body_sim_run %.1f ms, ratio %.3f" % (n, mimo.order, ncol.value, 1e3 * t_py, 1e3 * t_c, t_py / t_c))

    m = 20000
    for label, make_sim in (("paper AUV, 1 wave component",
                             lambda hs, tp, seed: gyrowec.Simulator(**gyrowec.paper_case())),
                            ("JONSWAP Hs 1 m Tp 8 s, 100 components", None)):
        env = gyrowec.GyroWecEnv(make=make_sim, episode_steps=10 ** 12)
        env.reset(seed=1)
        act = np.array([0.1])

        def loop():
            for _ in range(m):
                env.step(act)
        t_env = best(loop, a.repeat)
        h, step = env.sim._s, _lib.lib.gw_sim_step
        one = C.c_size_t(1)

        def cloop():
            for _ in range(m):
                step(h, one)
        t_step = best(cloop, a.repeat)
        t_bulk = best(lambda: step(h, m), a.repeat)
        print("GyroWecEnv.step (%s): %.2f us per step; a Python loop of bare gw_sim_step calls %.2f us; "
              "the C step alone (gw_sim_step(%d)) %.2f us" % (label, 1e6 * t_env / m, 1e6 * t_step / m, m,
                                                             1e6 * t_bulk / m))


if __name__ == "__main__":
    main()
