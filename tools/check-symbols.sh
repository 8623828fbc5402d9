#!/usr/bin/env bash
# Check the dynamic symbols exported by libgyrowec.so: every one starts with
# gw_, and the sorted list equals the committed abi/gyrowec.symbols.
# Usage: tools/check-symbols.sh path/to/libgyrowec.so [--update]
set -euo pipefail
lib=${1:?usage: $0 libgyrowec.so [--update]}
here=$(cd "$(dirname "$0")/.." && pwd)
want="$here/abi/gyrowec.symbols"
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
  echo "check-symbols: wrote $(wc -l < "$want") symbols to abi/gyrowec.symbols"
  exit 0
fi
if ! diff -u "$want" "$got"; then
  echo "check-symbols: exported symbols differ from abi/gyrowec.symbols (above: - committed, + built)." >&2
  echo "If the change is intended, run tools/check-symbols.sh $lib --update and record it in CHANGELOG.md." >&2
  exit 1
fi
echo "check-symbols: $(wc -l < "$got") exported symbols, all gw_, matching abi/gyrowec.symbols"
