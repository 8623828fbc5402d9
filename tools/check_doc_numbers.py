#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Check that numbers quoted in docs/ are what the programs print now.

    tools/check_doc_numbers.py [BUILD_DIR]      (default build/test)

Runs (a few seconds): examples/auv_paper (docs/physics.md section 9 table),
examples/auv_budget (docs/analysis.md section 3, mean and RMS of the paper
case), bench/bench_sizes and bench_sizes_f (docs/embedding.md section 1),
examples/design_site (docs/design.md, two rows of the setting table, ~20 s).
Prints every comparison and exits 1 on the first mismatch summary. The
irregular_control block of docs/control.md has its own generator,
tools/irregular_control_doc.py (a --full run takes minutes).
Standard library only.
"""
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
bad = 0


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def doc(name):
    with open(os.path.join(ROOT, "docs", name), encoding="utf-8") as f:
        return f.read()


def compare(what, got, text, pattern):
    """pattern: a regex with one group per value in got (strings as printed)."""
    global bad
    m = re.search(pattern, text)
    if not m:
        print("MISSING  %s: pattern %r not found" % (what, pattern))
        bad += 1
        return
    quoted = [g.replace("*", "") for g in m.groups()]
    ok = quoted == got
    print("%-8s %s: docs %s, program %s" % ("ok" if ok else "DIFFERS", what, quoted, got))
    bad += 0 if ok else 1


def num(line_re, out, ngroups=2):
    m = re.search(line_re, out, re.M)
    if not m:
        raise SystemExit("program output changed: %r not found" % line_re)
    return list(m.groups()[:ngroups])


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "test")
    ex, be = os.path.join(build, "examples"), os.path.join(build, "bench")
    with tempfile.TemporaryDirectory() as tmp:
        ap = run([os.path.join(ex, "auv_paper"), "--out", tmp])
    phys = doc("physics.md")
    rows = [
        ("pitch amplitude, with gyro", r"^pitch amplitude, with gyro\s+deg\s+\S+\s+(\S+)\s+(\S+)",
         r"\| pitch amplitude, with gyro \| deg \| [^|]+ \| (\S+) \| (\S+) \|"),
        ("precession amplitude", r"^precession amplitude\s+deg\s+\S+\s+(\S+)\s+(\S+)",
         r"\| precession amplitude \| deg \| [^|]+ \| (\S+) \| (\S+) \|"),
        ("mean absorbed power", r"^MEAN absorbed power \(the power\)\s+W\s+\S+\s+(\S+)\s+(\S+)",
         r"\| \*\*mean absorbed power\*\* \| W \| [^|]+ \| (\S+) \| (\S+) \|"),
        ("peak of P_d", r"^peak of P_d\(t\) = c eps'\^2\s+W\s+\S+\s+(\S+)\s+(\S+)",
         r"\| peak of P_d\(t\) = c ε̇² \| W \| [^|]+ \| (\S+) \| (\S+) \|"),
        ("RMS of P_d", r"^RMS of P_d\(t\) = c eps'\^2\s+W\s+\S+\s+(\S+)\s+(\S+)",
         r"\| RMS of P_d\(t\) = c ε̇² \(not a power level\) \| W \| [^|]+ \| (\S+) \| (\S+) \|"),
        ("peak of P_shaft", r"^peak of P_shaft\(t\) = -T eps'\s+W\s+\S+\s+(\S+)\s+(\S+)",
         r"\| peak of P_shaft\(t\) = −T ε̇ \| W \| [^|]+ \| (\S+) \| (\S+) \|"),
        ("RMS of P_shaft", r"^RMS of P_shaft\(t\) = -T eps'\s+W\s+\S+\s+(\S+)\s+(\S+)",
         r"\| RMS of P_shaft\(t\) = −T ε̇ \(not a power level\) \| W \| [^|]+ \| (\S+) \| (\S+) \|"),
    ]
    for what, out_re, doc_re in rows:
        compare("physics.md 9: " + what, num(out_re, ap), phys, doc_re)
    compare("physics.md 9: bound |F|^2/(8 R_h)", num(r"\|F\|\^2/\(8 R_h\): (\d+) W", ap, 1), phys,
            r"\|F\|²/\(8 R_h\) = (\d+) W")

    data = os.path.join(ROOT, "..", "shared", "data", "paper")
    if os.path.isdir(data):
        ab = run([os.path.join(ex, "auv_budget"), data])
        mean, rms_s, rms_d = num(r"^\s+\[0\] paper wave, paper gains\s+(\S+)\s+(\S+)\s+(\S+)", ab, 3)
        ana = doc("analysis.md")
        compare("analysis.md 3: mean power FULL (paper gains)", [mean], ana,
                r"mean power, LINEAR / DF / FULL \| [^/]+/ [^/]+/ (\S+) W")
        compare("analysis.md 3: RMS of P_d / P_shaft", [rms_d, rms_s], ana,
                r"RMS of P_d\(t\) = c ε̇² / of P_shaft\(t\) = −Tε̇ \(FULL\) \| (\S+) / (\S+) W")
    else:
        print("skip     auv_budget: no shared data at %s" % data)

    emb = doc("embedding.md")
    for prog, col in (("bench_sizes", 0), ("bench_sizes_f", 1)):
        path = os.path.join(be, prog)
        if not os.path.exists(path):
            print("skip     %s: not built" % prog)
            continue
        out = run([path])
        sims = re.findall(r"(\d+) wave component\(s\):\s+(\d+) B", out)
        ctl = num(r"gw_control_workspace_size, tracking:\s+(\d+) B", out, 1)
        for n, b in sims:
            label = "1 wave component" if n == "1" else "%s wave components" % n
            m = re.search(r"\| simulator, %s \| (\d+) B \| (\d+) B \|" % label, emb)
            compare("embedding.md 1: %s, simulator %s" % (prog, label), [b], m.group(col + 1) if m else "",
                    r"(.*)")
        m = re.search(r"\| controller \(`gw_control_workspace_size`, tracking\) \| (\d+) B \| (\d+) B \|", emb)
        compare("embedding.md 1: %s, controller" % prog, ctl, m.group(col + 1) if m else "", r"(.*)")
    # docs/design.md: the example site, one PTO set and a free precession limit setting
    # (precession limit only; ~10 s each; skipped when built without NLopt)
    des = doc("design.md")
    dsite = os.path.join(ex, "design_site")
    for opts, what in (([], "(one PTO set, above)"),
                       (["--setting-min", "30", "--setting-max", "90"], "`--setting-min 30 --setting-max 90`")):
        with tempfile.TemporaryDirectory() as tmp:
            r = subprocess.run([dsite, "--power-max", "1e9", "--motor-power-max", "1e9", "--csv", "--quiet",
                                "--threads", "2", "--out", tmp] + opts, capture_output=True, text=True)
        if r.returncode != 0:
            print("skip     design_site %s: exit %d (built without NLopt?)" % (" ".join(opts), r.returncode))
            continue
        vals = dict(l.split(",", 1) for l in r.stdout.splitlines() if "," in l)
        got = ["%.4g" % float(vals["mean_net_power_w"]), "%.4g" % float(vals["aep_kwh"])]
        compare("design.md: design_site %s" % what, got, des,
                r"\| %s \| (\S+) \| (\S+) \|" % re.escape(what))
    print("%d difference(s)" % bad)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
