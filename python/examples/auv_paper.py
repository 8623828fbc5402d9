#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""auv_paper.py: the seed paper's AUV case with the gyrowec Python package;
prints the same table as the C example examples/auv_paper (the test
python_auv_paper compares them). Three 200 s runs at dt = 0.01 s from rest:
without the gyro, with the paper's PTO (k = 57.02, c = 40) and with the
resonant k = I_eps w^2 (c = 40); statistics over the last 20 wave periods.

Usage: auv_paper.py [--help]
Needs numpy and libgyrowec (GYROWEC_LIBRARY or GYROWEC_BUILD_DIR, or an
installed gyrowec; see docs/embedding.md). Run with /usr/bin/python3 on
Debian (python3-numpy).
"""
import math
import sys

import numpy as np

import gyrowec

DT, NSTEPS, OMEGA, NPER = 0.01, 20000, 4.31, 20


def simulate(case, k, c, gyro):
    kw = dict(case)
    if gyro:
        kw["pto"] = {"stiffness": k, "damping": c}
    else:
        kw["gyro"] = None
        kw["pto"] = None
    sim = gyrowec.Simulator(**kw)
    out = sim.run(NSTEPS * DT)  # rows 0..NSTEPS (the start included)
    nwin = int(NPER * 2 * math.pi / OMEGA / DT + 0.5)
    kwin = NSTEPS - nwin
    w = slice(kwin + 1, NSTEPS + 1)  # the window (kwin, NSTEPS]
    r = {}
    r["pitch_amp"] = 0.5 * (out["pitch"][w].max() - out["pitch"][w].min()) * 180 / math.pi
    r["prec_amp"] = 0.5 * (out["precession"][w].max() - out["precession"][w].min()) * 180 / math.pi if gyro else 0
    pd = out["pto_damping_power"][w]
    r["p_peak"] = max(0.0, pd.max())
    r["p_mean"] = (out["pto_energy"][NSTEPS] - out["pto_energy"][kwin]) / (nwin * DT)
    r["p_rms"] = math.sqrt(float(np.sum(pd * pd)) / pd.size)
    ps = out["pto_power"][w]
    r["shaft_peak"] = max(0.0, ps.max())
    r["shaft_rms"] = math.sqrt(float(np.sum(ps * ps)) / ps.size)
    r["motor_peak"] = max(0.0, np.abs(out["motor_torque"][w]).max())
    e = {n: out[n][-1] for n in ("excitation_work", "motor_work", "mechanical_energy", "pto_energy",
                                 "radiated_energy", "damping_loss")}
    res = (e["excitation_work"] + e["motor_work"] - (e["mechanical_energy"] - out["mechanical_energy"][0]) -
           e["pto_energy"] - e["radiated_energy"] - e["damping_loss"])
    r["energy_residual"] = abs(res) / abs(e["excitation_work"])
    return r


def main(argv):
    if len(argv) > 1:
        if argv[1] in ("--help", "-h"):
            print("usage: auv_paper.py   (no options: prints the paper-case table of examples/auv_paper)")
            return 0
        print("usage: auv_paper.py", file=sys.stderr)
        return 2
    case = gyrowec.paper_case()
    rad = case["hull"]["radiation"]
    k_res = gyrowec.resonant_stiffness(case["gyro"], OMEGA)
    kre = rad.kernel(OMEGA).real
    bound = 9434.0 * 9434.0 / (8 * kre)
    runs = [simulate(case, 0, 0, False), simulate(case, 57.02, 40, True), simulate(case, k_res, 40, True)]

    print("gyrowec %s: the seed paper's AUV case (docs/physics.md section 9)" % gyrowec.version())
    print("FULL gyro model, spin held at 2400 rpm, tau = 9434 sin(4.31 t) N m, dt = %.2f s, 200 s from rest" % DT)
    print("radiation: paper's Eq. 19 (order %d state space), A_inf = %.2f kg m^2, B(4.31) = %.1f N m s/rad"
          % (rad.order, case["hull"]["a_inf"], kre))
    print("statistics over the last %d wave periods (%.2f s); amplitude = half peak-to-peak;"
          % (NPER, NPER * 2 * math.pi / OMEGA))
    print("P_shaft(t) = -T eps' (PTO shaft power), P_d(t) = c eps'^2 (the paper's P_d); "
          "mean absorbed power = PTO energy / window\n")
    row = "%-40s %-5s %9s %12s %12s"
    print(row % ("quantity", "unit", "paper", "gyrowec", "gyrowec"))
    print(row % ("", "", "", "k = 57.02", "k = 28.42"))
    print(row % ("", "", "", "(paper's)", "(I_eps w^2)"))
    print("%-40s %-5s %9s %12.2f %12s" % ("pitch amplitude, without gyro", "deg", "10.63", runs[0]["pitch_amp"],
                                          "(same)"))
    print("%-40s %-5s %9s %12.2f %12.2f" % ("pitch amplitude, with gyro", "deg", "6.65", runs[1]["pitch_amp"],
                                            runs[2]["pitch_amp"]))
    print("%-40s %-5s %9s %12.1f %12.1f" % ("precession amplitude", "deg", "72.7", runs[1]["prec_amp"],
                                            runs[2]["prec_amp"]))
    print("%-40s %-5s %9s %12.0f %12.0f" % ("MEAN absorbed power (the power)", "W", "-", runs[1]["p_mean"],
                                            runs[2]["p_mean"]))
    print("%-40s %-5s %9s %12.0f %12.0f" % ("peak of P_d(t) = c eps'^2", "W", "3085", runs[1]["p_peak"],
                                            runs[2]["p_peak"]))
    print("%-40s %-5s %9s %12.0f %12.0f" % ("RMS of P_d(t) = c eps'^2", "W", "1300*", runs[1]["p_rms"],
                                            runs[2]["p_rms"]))
    print("%-40s %-5s %9s %12.0f %12.0f" % ("peak of P_shaft(t) = -T eps'", "W", "-", runs[1]["shaft_peak"],
                                            runs[2]["shaft_peak"]))
    print("%-40s %-5s %9s %12.0f %12.0f" % ("RMS of P_shaft(t) = -T eps'", "W", "-", runs[1]["shaft_rms"],
                                            runs[2]["shaft_rms"]))
    print("%-40s %-5s %9s %12.1f %12.1f" % ("spin-motor peak torque (held spin)", "N m", "-",
                                            runs[1]["motor_peak"], runs[2]["motor_peak"]))
    print("\n* the paper calls the RMS of P_d \"the power\"; the mean is the power, and no RMS is a power\n"
          "  level (docs/physics.md section 8).")
    print("upper bound on the mean power for any PTO, |F|^2/(8 R_h): %.0f W" % bound)
    print("energy balance residual |W_exc + W_mot - dE - W_pto - W_rad - W_loss| / W_exc: %.1e, %.1e, %.1e"
          % (runs[0]["energy_residual"], runs[1]["energy_residual"], runs[2]["energy_residual"]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
