#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# cmake --install into a scratch prefix, then import the installed package
# with no environment hints: it must find the installed libgyrowec.
# Usage: install_check.sh CMAKE BUILD_DIR PREFIX PYTHON_INSTALL_DIR PYTHON
set -eu
cmake=$1 build=$2 prefix=$3 pydir=$4 py=$5
rm -rf "$prefix"
"$cmake" --install "$build" --prefix "$prefix" > "$prefix.log" 2>&1 || { cat "$prefix.log"; exit 1; }
case $pydir in /*) ;; *) pydir=$prefix/$pydir ;; esac
cd /
env -u GYROWEC_LIBRARY -u GYROWEC_BUILD_DIR PYTHONDONTWRITEBYTECODE=1 PYTHONPATH="$pydir" "$py" -c "
import os, sys, gyrowec
lib = os.path.realpath(gyrowec.LIBRARY_PATH)
assert lib.startswith(os.path.realpath(sys.argv[1])), lib
out = gyrowec.Simulator(**gyrowec.paper_case()).run(20.0, every=100)
assert len(out['t']) == 21 and out['pto_energy'][-1] > 0
print('python_install: gyrowec', gyrowec.version(), 'from', lib)
" "$prefix"
