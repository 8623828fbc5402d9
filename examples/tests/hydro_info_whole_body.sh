#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# ctest: hydro_info --whole-body on the shared Capytaine ellipsoid. Asserts on
# its output: every fitted pair stable, MIMO passivity margin >= 0, the
# diagonal pairs 11..55 fitted with R2 of A and B >= 0.98, the total states
# equal to sum n_ii + 2 sum n_ij of the pair table, yaw-yaw dropped (the
# ellipsoid is a body of revolution about z: no yaw radiation).
# Usage: hydro_info_whole_body.sh HYDRO_INFO DEFAULT_DATA_DIR
# Exit 77 (ctest: skipped) when the data is absent; GW_DATA_DIR overrides.
set -u
exe=$1
data=${GW_DATA_DIR:-$2}
file=$data/hydro/raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc
if [ ! -f "$file" ]; then
    echo "SKIPPED: $file not found (set GW_DATA_DIR)"
    exit 77
fi
out=$("$exe" "$file" --whole-body --rows 1 2>&1)
rc=$?
printf '%s\n' "$out"
if [ $rc -ne 0 ] && printf '%s\n' "$out" | grep -q "GW_EUNSUP"; then
    echo "SKIPPED: this build cannot read $file (built without libnetcdf)"
    exit 77
fi
[ $rc -eq 0 ] || { echo "FAIL: hydro_info exited $rc"; exit 1; }
printf '%s\n' "$out" | awk '
    $1 ~ /^[1-6][1-6]$/ && $3 == "fitted" {
        i = substr($1, 1, 1); j = substr($1, 2, 1)
        sum += (i == j ? 1 : 2) * $4
        if ($8 != "yes") { print "FAIL: pair " $1 " not stable"; bad = 1 }
        if (i == j && ($5 < 0.98 || $6 < 0.98)) { print "FAIL: pair " $1 " R2 " $5 " " $6; bad = 1 }
        if (i == j) diag[i] = 1
    }
    $1 == "66" && $3 == "dropped" { yawdrop = 1 }
    $1 == "total" && $2 == "states" { states = $3 }
    $1 == "stable" { stable = $2 }
    $1 == "MIMO" && $2 == "margin" { margin = $3; seen = 1 }
    END {
        for (d = 1; d <= 5; ++d) if (!diag[d]) { print "FAIL: pair " d d " not fitted"; bad = 1 }
        if (!yawdrop) { print "FAIL: yaw-yaw not dropped"; bad = 1 }
        if (states == "" || states + 0 != sum) { print "FAIL: total states " states " != table " sum; bad = 1 }
        if (stable != "yes") { print "FAIL: not stable"; bad = 1 }
        if (!seen || margin + 0 < 0) { print "FAIL: MIMO margin " margin; bad = 1 }
        if (!bad) print "OK: " states " states, margin " margin
        exit bad
    }'
