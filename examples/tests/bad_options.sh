#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# ctest: the examples refuse malformed option values with exit 2 before any
# work (they used atof/atoi: "abc" read as 0, "30x" as 30, a count of -1 as
# 4294967295 evaluations), and design_site refuses an unknown --model and
# creates a nested --out folder as the other examples do. No shared data needed.
# Usage: bad_options.sh EXAMPLES_BIN_DIR KERNEL_CSV OUT_DIR
set -u
bin=$1 kernel=$2 out=$3/bad_options
rm -rf "$out"
mkdir -p "$out" || exit 1
bad=0
expect2() {
    "$@" > "$out/log" 2>&1
    rc=$?
    if [ $rc -ne 2 ]; then
        echo "FAIL (exit $rc, want 2): $*"
        head -5 "$out/log"
        bad=1
    fi
}
expect2 "$bin/fit_radiation" "$kernel" --r2 abc
expect2 "$bin/fit_radiation" "$kernel" --band abc 3
expect2 "$bin/fit_radiation" "$kernel" --heading 30x
expect2 "$bin/fit_radiation" "$kernel" --dof x 5
expect2 "$bin/fit_radiation" "$kernel" --order-max 8.5
expect2 "$bin/hydro_info" "$kernel" --rows abc
expect2 "$bin/hydro_info" "$kernel" --rows -1
expect2 "$bin/hydro_info" "$kernel" --heading 30x
expect2 "$bin/hydro_info" "$kernel" --band 0 3x
if [ -x "$bin/buoy_6dof" ]; then
    expect2 "$bin/buoy_6dof" --heading 30x --out "$out/b"
    expect2 "$bin/buoy_6dof" --design --refine-evals -1 --out "$out/b"
fi
if [ -x "$bin/design_site" ]; then
    expect2 "$bin/design_site" --threads -1 --no-refine --out "$out/d"
    expect2 "$bin/design_site" --refine-evals -1 --out "$out/d"
    expect2 "$bin/design_site" --j-min abc --no-refine --out "$out/d"
    expect2 "$bin/design_site" --model xyz --no-refine --out "$out/d"
fi
[ $bad -eq 0 ] || exit 1
echo "bad option values: all refused with exit 2"
exit 0
