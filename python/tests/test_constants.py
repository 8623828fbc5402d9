# SPDX-License-Identifier: BSD-3-Clause
"""The constants the Python package copies (python/gyrowec/_layouts.py)
equal the C headers' (GYROWEC_INCLUDE_DIR = the source include/ directory),
and the ones it reads from the library equal them too."""
import os
import re
import unittest

import gyrowec
from gyrowec import _layouts, _lib


def header(name):
    d = os.environ.get("GYROWEC_INCLUDE_DIR")
    if not d:
        raise unittest.SkipTest("GYROWEC_INCLUDE_DIR not set")
    with open(os.path.join(d, "gyrowec", name)) as f:
        return f.read()


def enum_values(text, enum_name):
    """name -> value of a C enum (explicit values or counting up from 0)."""
    body = re.search(r"typedef enum %s \{(.*?)\}" % enum_name, text, re.S).group(1)
    body = re.sub(r"/\*.*?\*/", "", body, flags=re.S)
    out, nxt = {}, 0
    for item in body.split(","):
        item = item.strip()
        if not item or item.startswith("#"):
            continue
        m = re.match(r"(\w+)\s*(?:=\s*(-?\d+))?", item)
        v = int(m.group(2)) if m.group(2) is not None else nxt
        out[m.group(1)] = v
        nxt = v + 1
    return out


class Constants(unittest.TestCase):
    def test_enums_equal_the_headers(self):
        gyro = enum_values(header("gyro.h"), "gw_gyro_model")
        self.assertEqual(gyro, {"GW_GYRO_FULL": _layouts.GW_GYRO_FULL, "GW_GYRO_REDUCED": _layouts.GW_GYRO_REDUCED,
                                "GW_GYRO_LINEAR": _layouts.GW_GYRO_LINEAR})
        spin = enum_values(header("gyro.h"), "gw_spin_mode")
        self.assertEqual(spin, {"GW_SPIN_HELD": _layouts.GW_SPIN_HELD, "GW_SPIN_FREE": _layouts.GW_SPIN_FREE})
        sea = enum_values(header("sea.h"), "gw_spectrum")
        self.assertEqual(sea, {"GW_SPECTRUM_PM": _layouts.GW_SPECTRUM_PM,
                               "GW_SPECTRUM_JONSWAP": _layouts.GW_SPECTRUM_JONSWAP})
        ainf = enum_values(header("radfit.h"), "gw_ainf_mode")
        self.assertEqual(ainf, {"GW_AINF_AUTO": _layouts.GW_AINF_AUTO, "GW_AINF_KNOWN": _layouts.GW_AINF_KNOWN,
                                "GW_AINF_ESTIMATE": _layouts.GW_AINF_ESTIMATE})

    def test_v03_enums_equal_the_headers(self):
        self.assertEqual(enum_values(header("pto.h"), "gw_pto_spring"),
                         {"GW_PTO_SPRING_LINEAR": _layouts.GW_PTO_SPRING_LINEAR,
                          "GW_PTO_SPRING_SINE": _layouts.GW_PTO_SPRING_SINE})
        self.assertEqual(enum_values(header("control.h"), "gw_control_mode"),
                         {"GW_CONTROL_FIXED": _layouts.GW_CONTROL_FIXED,
                          "GW_CONTROL_TRACKING": _layouts.GW_CONTROL_TRACKING})
        d = header("design.h")
        self.assertEqual(enum_values(d, "gw_design_period"), {"GW_DESIGN_PERIOD_TP": _layouts.GW_DESIGN_PERIOD_TP,
                                                              "GW_DESIGN_PERIOD_TE": _layouts.GW_DESIGN_PERIOD_TE})
        self.assertEqual(enum_values(d, "gw_design_pto_mode"),
                         {"GW_DESIGN_PTO_ONE": _layouts.GW_DESIGN_PTO_ONE,
                          "GW_DESIGN_PTO_SCHEDULE": _layouts.GW_DESIGN_PTO_SCHEDULE})
        self.assertEqual(enum_values(d, "gw_design_stage"),
                         {"GW_DESIGN_STAGE_LINEAR": _layouts.GW_DESIGN_STAGE_LINEAR,
                          "GW_DESIGN_STAGE_TIME_DOMAIN": _layouts.GW_DESIGN_STAGE_TIME_DOMAIN})
        b = header("body.h")
        self.assertEqual(int(re.search(r"#define GW_MAX_UNITS (\d+)", b).group(1)), _layouts.MAX_UNITS)
        ch = enum_values(header("body_io.h"), "gw_body_channel")
        self.assertEqual(ch.pop("GW_BODY_CHANNEL_COUNT"), len(gyrowec.BODY_CHANNELS))
        self.assertEqual([k[len("GW_BODY_CH_"):].lower() for k, v in sorted(ch.items(), key=lambda kv: kv[1])],
                         list(gyrowec.BODY_CHANNELS))

    def test_struct_ids_equal_the_header(self):
        ids = enum_values(header("sim_io.h"), "gw_struct_id")
        ids.pop("GW_STRUCT_COUNT")
        want = {"GW_STRUCT_" + k[3:].upper(): v for k, v in _layouts.STRUCT_IDS.items()}
        self.assertEqual(ids, want)

    def test_library_constants_equal_the_headers(self):
        m = re.search(r"#define GW_MAX_RAD_ORDER (\d+)", header("cummins.h"))
        self.assertEqual(gyrowec.MAX_RAD_ORDER, int(m.group(1)))
        chans = re.findall(r'X\(GW_SIM_CH_\w+, (\d+), "(\w+)", "([^"]*)"\)', header("sim_io.h"))
        self.assertEqual([c[1] for c in sorted(chans, key=lambda c: int(c[0]))], gyrowec.CHANNELS)
        self.assertEqual({c[1]: c[2] for c in chans}, gyrowec.CHANNEL_UNITS)
        statuses = re.findall(r"X\((GW_\w+), (-?\d+), ", header("common.h"))
        self.assertEqual({int(v): n for n, v in statuses}, gyrowec.STATUS_NAMES)
        v = header("version.h")
        parts = [re.search(r"#define GW_VERSION_%s +(\d+)" % p, v).group(1) for p in ("MAJOR", "MINOR", "PATCH")]
        self.assertEqual(gyrowec.version(), ".".join(parts))


if __name__ == "__main__":
    unittest.main()
