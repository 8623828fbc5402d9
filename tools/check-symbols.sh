#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Check the dynamic symbols exported by a gyrowec shared library: every one
# starts with gw_, and the sorted list equals the committed list
# (abi/gyrowec.symbols for libgyrowec.so, abi/gyrowec_f.symbols for
# libgyrowec_f.so: abi/<library name>.symbols).
# Usage: tools/check-symbols.sh path/to/libgyrowec.so [--update]
set -euo pipefail
lib=${1:?usage: $0 libgyrowec.so [--update]}
here=$(cd "$(dirname "$0")/.." && pwd)
base=$(basename "$lib"); base=${base%%.so*}; base=${base#lib}
want="$here/abi/$base.symbols"
got=$(mktemp)
trap 'rm -f "$got"' EXIT
nm -D --defined-only "$lib" | awk '$2 ~ /^[TDBRVWi]$/ {print $3}' | sed 's/@.*//' | LC_ALL=C sort -u > "$got"
bad=$(grep -v '^gw_' "$got" || true)
if [ -n "$bad" ]; then
  echo "check-symbols: exported symbols without the gw_ prefix:" >&2
  echo "$bad" >&2
  exit 1
fi
if [ "${2:-}" = "--update" ]; then
  cp "$got" "$want"
  echo "check-symbols: wrote $(wc -l < "$want") symbols to abi/$base.symbols"
  exit 0
fi
if ! diff -u "$want" "$got"; then
  echo "check-symbols: exported symbols differ from abi/$base.symbols (above: - committed, + built)." >&2
  echo "If the change is intended, run tools/check-symbols.sh $lib --update and record it in CHANGELOG.md." >&2
  exit 1
fi
echo "check-symbols: $base: $(wc -l < "$got") exported symbols, all gw_, matching abi/$base.symbols"
