#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# ctest: hydro_info --export-h5 on the shared WAMIT cylinder, then hydro_info
# on the exported file: the same table of the pitch-pitch pair (omega, A55,
# B55, |X5|, arg X5 as printed) and the same fluid line.
# Usage: hydro_info_export.sh HYDRO_INFO DEFAULT_DATA_DIR OUT_DIR
# Exit 77 (ctest: skipped) when the data is absent or the build has no libhdf5.
set -u
exe=$1
data=${GW_DATA_DIR:-$2}
out=$3/hydro_info_export/cyl.h5
file=$data/hydro/raw/wamit_out_cylinder/cyl.out
if [ ! -f "$file" ]; then
    echo "SKIPPED: $file not found (set GW_DATA_DIR)"
    exit 77
fi
rm -f "$out"
a=$("$exe" "$file" --rows 0 --export-h5 "$out" 2>&1)
rc=$?
if [ $rc -ne 0 ] && printf '%s\n' "$a" | grep -q "GW_EUNSUP"; then
    echo "SKIPPED: built without libhdf5"
    exit 77
fi
[ $rc -eq 0 ] || { printf '%s\n' "$a"; echo "FAIL: export exited $rc"; exit 1; }
printf '%s\n' "$a" | grep -q "exported" || { echo "FAIL: no 'exported' line"; exit 1; }
b=$("$exe" "$out" --rows 0 2>&1) || { printf '%s\n' "$b"; echo "FAIL: reading the export"; exit 1; }
rows() { printf '%s\n' "$1" | awk '$1 ~ /^[0-9]/ && NF == 5' ; }
fluid() { printf '%s\n' "$1" | grep '^  fluid'; }
[ "$(rows "$a" | wc -l)" -gt 100 ] || { echo "FAIL: no table"; exit 1; }
if [ "$(rows "$a")" != "$(rows "$b")" ]; then echo "FAIL: tables differ"; exit 1; fi
if [ "$(fluid "$a")" != "$(fluid "$b")" ]; then echo "FAIL: fluid differs"; exit 1; fi
echo "OK: $(rows "$a" | wc -l) rows equal after export and re-read"
