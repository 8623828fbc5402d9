#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Compare the ABI of the built shared libraries (libgyrowec, libgyrowec_f)
# with the stored baselines abi/libgyrowec.abi and abi/libgyrowec_f.abi
# (libabigail's abidw/abidiff, Debian package abigail-tools). Any difference
# fails: an intended change is recorded by regenerating the baseline with
# --update in the same commit, with its entry in docs/api-changes.md.
# The libraries need debug information (the test preset, RelWithDebInfo).
# Usage: tools/check-abi.sh BUILD_DIR [--update]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:?usage: $0 BUILD_DIR [--update]}
mode=${2:-check}
for t in abidw abidiff; do
  command -v "$t" >/dev/null || { echo "check-abi: $t not found (apt-get install abigail-tools)" >&2; exit 2; }
done
status=0
for lib in gyrowec gyrowec_f; do
  so=$(readlink -f "$build/lib$lib.so" 2>/dev/null || true); [ -f "$so" ] || so=""
  base="$here/abi/lib$lib.abi"
  if [ -z "$so" ]; then
    [ "$lib" = gyrowec_f ] && { echo "check-abi: no libgyrowec_f in $build (float build off): skipped"; continue; }
    echo "check-abi: no lib$lib.so.X.Y.Z in $build" >&2; exit 2
  fi
  if [ "$mode" = --update ]; then
    abidw --headers-dir "$here/include/gyrowec" --no-corpus-path --no-comp-dir-path --short-locs \
      --drop-private-types --out-file "$base" "$so"
    echo "check-abi: wrote $base from $(basename "$so")"
    continue
  fi
  [ -f "$base" ] || { echo "check-abi: no baseline $base (run with --update)" >&2; exit 2; }
  set +e
  report=$(abidiff --headers-dir2 "$here/include/gyrowec" --drop-private-types "$base" "$so" 2>&1)
  rc=$?
  set -e
  if [ $rc -ne 0 ]; then
    echo "check-abi: lib$lib differs from abi/lib$lib.abi (abidiff status $rc): an unrecorded ABI change." >&2
    echo "  If intended: record it in docs/api-changes.md and run tools/check-abi.sh $build --update" >&2
    printf '%s\n' "$report" >&2
    status=1
  else
    echo "check-abi: lib$lib matches abi/lib$lib.abi"
  fi
done
exit $status
