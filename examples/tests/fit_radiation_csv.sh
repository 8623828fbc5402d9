#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# ctest: fit_radiation --csv / --png on the repository's paper kernel
# (examples/data/paper_kernel.csv, no shared data needed):
#   --csv DIR/sub/fit.csv creates its folder and writes the table (exit 0);
#   a --csv that cannot be written is an error (exit != 0), not a stderr line
#   after a successful exit;
#   --png without --csv is a usage error (exit 2) found before any fit.
# Usage: fit_radiation_csv.sh FIT_RADIATION KERNEL_CSV OUT_DIR
set -u
exe=$1 kernel=$2 out=$3/fit_radiation_csv
rm -rf "$out"
mkdir -p "$out" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

"$exe" "$kernel" --csv "$out/sub/dir/fit.csv" > "$out/run1.log" 2>&1
rc=$?
[ $rc -eq 0 ] || { cat "$out/run1.log"; fail "--csv into a new folder exited $rc"; }
[ -f "$out/sub/dir/fit.csv" ] || fail "--csv into a new folder wrote no file"
grep -q '^omega_rad_s,A_data,B_data,A_fit,B_fit,in_band$' "$out/sub/dir/fit.csv" || fail "no CSV header"
[ "$(grep -c '^[0-9]' "$out/sub/dir/fit.csv")" -eq 60 ] || fail "not 60 data rows"

: > "$out/blocker"   # a regular file where a folder would have to be
"$exe" "$kernel" --csv "$out/blocker/fit.csv" > "$out/run2.log" 2>&1
rc=$?
[ $rc -ne 0 ] || { cat "$out/run2.log"; fail "an unwritable --csv exited 0"; }
grep -q "cannot" "$out/run2.log" || fail "no message for the unwritable --csv"

"$exe" "$kernel" --png "$out/x.png" > "$out/run3.log" 2>&1
rc=$?
[ $rc -eq 2 ] || { cat "$out/run3.log"; fail "--png without --csv exited $rc, not 2"; }
grep -q "K(s)" "$out/run3.log" && fail "--png without --csv fitted before refusing"
echo "fit_radiation --csv/--png: ok"
exit 0
