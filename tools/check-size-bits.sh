#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
#
# The runtime tier's size-build code (`__OPTIMIZE_SIZE__`) against the speed
# build: tools/sizebits/size_bits.c linked against the static libraries of a
# -O2 build (O2DIR) and a -Os build (OSDIR), double and float, run, and the
# outputs compared byte for byte. Firmware is built with -Os, the test suite
# with the speed build; the size build's loops, shared copies and tableau
# loop are each written to give the same bits, and this holds them to it.
#
#   tools/check-size-bits.sh O2DIR OSDIR
#
# Both build directories need libgyrowec.a and libgyrowec_f.a (any CMake
# configuration of this tree; OSDIR with CMAKE_BUILD_TYPE=MinSizeRel).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
o2=${1:?usage: check-size-bits.sh O2DIR OSDIR}
os=${2:?usage: check-size-bits.sh O2DIR OSDIR}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cc=${CC:-cc}
fail=0
for prec in double float; do
  lib=libgyrowec.a
  def=()
  if [ "$prec" = float ]; then lib=libgyrowec_f.a; def=(-DGW_USE_FLOAT); fi
  for b in o2 os; do
    dir=$o2
    [ "$b" = os ] && dir=$os
    if [ ! -f "$dir/$lib" ]; then
      echo "check-size-bits: $dir/$lib missing" >&2
      exit 1
    fi
    "$cc" -std=c11 -O2 -Wall -Wextra -Werror "${def[@]}" -I"$here/include" -I"$dir/include" \
      "$here/tools/sizebits/size_bits.c" "$dir/$lib" -lm -o "$tmp/bits_$b"
    "$tmp/bits_$b" > "$tmp/out_${prec}_$b" || { echo "check-size-bits: the $prec $b run failed" >&2; exit 1; }
  done
  lines=$(wc -l < "$tmp/out_${prec}_o2")
  if cmp -s "$tmp/out_${prec}_o2" "$tmp/out_${prec}_os"; then
    echo "  $prec: -Os and -O2 give the same bits ($lines lines: state hashes every 50 steps, final values in %a)"
  else
    echo "  $prec: -Os and -O2 DIFFER:" >&2
    diff "$tmp/out_${prec}_o2" "$tmp/out_${prec}_os" | head -20 >&2
    fail=1
  fi
done
exit $fail
