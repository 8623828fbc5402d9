#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# The pip route, offline: build a wheel of python/ with the library CMake built
# bundled into it (pip wheel --no-build-isolation), install it into a fresh venv
# (python3 -m venv --system-site-packages, for Debian's numpy) and run the
# package's tests there, from outside the source tree, with no environment
# hint to the library (the installed package must find its bundled one).
# Then `pip install --no-build-isolation` of the source tree itself (no
# bundle) must install and find the library through GYROWEC_LIB.
# Usage: wheel_check.sh PYTHON SOURCE_DIR LIBRARY SCRATCH
set -eu
py=$1 src=$2 lib=$3 scratch=$4
rm -rf "$scratch"
mkdir -p "$scratch/src/include/gyrowec"
# a copy of python/ (setuptools writes build/ and *.egg-info beside setup.py) and
# the version header the version is read from
cp -R "$src/python" "$scratch/src/python"
rm -rf "$scratch/src/python/build" "$scratch/src/python"/*.egg-info
cp "$src/include/gyrowec/version.h" "$scratch/src/include/gyrowec/"
export PIP_NO_INDEX=1 PIP_DISABLE_PIP_VERSION_CHECK=1 PYTHONDONTWRITEBYTECODE=1
# ctest's PYTHONPATH (the source tree's python/) must not reach pip either: after
# a `pip install ./python` in the source tree (docs/python.md section 1) it holds
# python/gyrowec.egg-info, pip then takes gyrowec as "already installed" and
# skips the wheel, and the venv has no gyrowec.
unset PYTHONPATH
# scratch files of the tests go here, not where python_unittest (maybe running in parallel) writes
export GW_TMP_DIR="$scratch"
"$py" -m venv --system-site-packages "$scratch/venv" > "$scratch/venv.log" 2>&1 || { cat "$scratch/venv.log"; exit 1; }
vpy=$scratch/venv/bin/python
GYROWEC_BUNDLE_LIBRARY=$lib "$vpy" -m pip wheel --no-build-isolation --no-deps -w "$scratch/wheels" \
    "$scratch/src/python" > "$scratch/wheel.log" 2>&1 || { cat "$scratch/wheel.log"; exit 1; }
whl=$(ls "$scratch"/wheels/gyrowec-*.whl)
echo "wheel: $(basename "$whl")"
"$vpy" -m pip install --no-deps "$whl" > "$scratch/install.log" 2>&1 || { cat "$scratch/install.log"; exit 1; }
cd "$scratch"
env -u GYROWEC_LIBRARY -u GYROWEC_LIB -u GYROWEC_BUILD_DIR -u PYTHONPATH "$vpy" -c "
import os, sys, gyrowec
venv = os.path.realpath(sys.argv[1])
assert os.path.realpath(gyrowec.__file__).startswith(venv), gyrowec.__file__
assert os.path.realpath(gyrowec.LIBRARY_PATH).startswith(venv), gyrowec.LIBRARY_PATH
from importlib.metadata import version
assert version('gyrowec') == gyrowec.__version__, (version('gyrowec'), gyrowec.__version__)
print('installed gyrowec', gyrowec.__version__, 'with', gyrowec.LIBRARY_PATH)
" "$scratch/venv"
# the same tests as the source tree, against the installed package
env -u GYROWEC_LIBRARY -u GYROWEC_LIB -u GYROWEC_BUILD_DIR -u PYTHONPATH \
    "$vpy" -m unittest discover -s "$src/python/tests" -t "$src/python/tests" > "$scratch/unittest.log" 2>&1 \
    || { cat "$scratch/unittest.log"; exit 1; }
tail -3 "$scratch/unittest.log"
# the source tree with pip, offline, not bundled: found through GYROWEC_LIB
"$vpy" -m pip install --no-build-isolation --no-deps --force-reinstall "$scratch/src/python" \
    > "$scratch/install_src.log" 2>&1 || { cat "$scratch/install_src.log"; exit 1; }
env -u GYROWEC_LIBRARY -u GYROWEC_BUILD_DIR -u PYTHONPATH GYROWEC_LIB="$lib" "$vpy" -c "
import os, sys, gyrowec
assert not os.path.exists(os.path.join(os.path.dirname(gyrowec.__file__), 'libgyrowec.so'))
assert os.path.realpath(gyrowec.LIBRARY_PATH) == os.path.realpath(sys.argv[1]), gyrowec.LIBRARY_PATH
print('pip install --no-build-isolation of the source tree: gyrowec', gyrowec.__version__)
" "$lib"
