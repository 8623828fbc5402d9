# SPDX-License-Identifier: BSD-3-Clause
"""Build hooks of the gyrowec package (pyproject.toml has the metadata).

Version: the library's, from ../include/gyrowec/version.h of the source tree,
else from GYROWEC_VERSION, else `pkg-config --modversion gyrowec`.
Bundling: when GYROWEC_BUNDLE_LIBRARY names a libgyrowec.so (e.g. the one
CMake built), it is copied into the package as gyrowec/libgyrowec.so and the
wheel is tagged for this platform; the package then loads it first.
"""
import os
import re
import shutil
import subprocess

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

HERE = os.path.dirname(os.path.abspath(__file__))
BUNDLE = os.environ.get("GYROWEC_BUNDLE_LIBRARY", "")


def _version():
    hdr = os.path.join(HERE, "..", "include", "gyrowec", "version.h")
    if os.path.exists(hdr):
        with open(hdr) as f:
            text = f.read()
        parts = [re.search(r"#define GW_VERSION_%s (\d+)" % k, text) for k in ("MAJOR", "MINOR", "PATCH")]
        if all(parts):
            return ".".join(p.group(1) for p in parts)
    if os.environ.get("GYROWEC_VERSION"):
        return os.environ["GYROWEC_VERSION"]
    try:
        return subprocess.run(["pkg-config", "--modversion", "gyrowec"], check=True, capture_output=True,
                              text=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        raise SystemExit("gyrowec setup: no version: build from the gyrowec source tree (python/ beside "
                         "include/), or set GYROWEC_VERSION, or install libgyrowec's gyrowec.pc")


class BuildPy(build_py):
    def run(self):
        super().run()
        if BUNDLE:
            if not os.path.isfile(BUNDLE):
                raise SystemExit("gyrowec setup: GYROWEC_BUNDLE_LIBRARY=%s is not a file (looked up from %s; "
                                 "give an absolute path)" % (BUNDLE, os.getcwd()))
            dst = os.path.join(self.build_lib, "gyrowec", "libgyrowec.so")
            shutil.copyfile(os.path.realpath(BUNDLE), dst)
            os.chmod(dst, 0o755)


class BinaryDistribution(Distribution):
    def has_ext_modules(self):  # a bundled shared library: a platform wheel
        return bool(BUNDLE)


setup(version=_version(), cmdclass={"build_py": BuildPy}, distclass=BinaryDistribution)
