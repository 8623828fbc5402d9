#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Instructions per call of the runtime tier on a Cortex-M4F, counted under
# Unicorn (tools/m4count: bare-metal image, newlib-nano, float build, -O2),
# held against tools/m4count/budgets.txt, and the firmware build without the
# energy audit (GW_NO_ENERGY_AUDIT) against tools/m4count/budgets-noaudit.txt. Counts are deterministic (the
# same image gives the same numbers on any host): this is a budget check, not
# a timed test. Needs arm-none-eabi-gcc, libnewlib-arm-none-eabi,
# python3-unicorn and python3-capstone (Debian).
# Usage: tools/check-m4-count.sh [OUTDIR]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$here/build/m4count}
if ! /usr/bin/python3 -c 'import unicorn, capstone' 2>/dev/null; then
  echo "check-m4-count: python3-unicorn and python3-capstone are not installed: not counted" >&2
  exit 1
fi
elf=$("$here/tools/m4count/build.sh" "$out" float -O2)
status=0
/usr/bin/python3 "$here/tools/m4count/m4count.py" "$elf" --json "$out/m4count.json" \
  --budgets "$here/tools/m4count/budgets.txt" || status=1
# The firmware option without the energy audit (GW_NO_ENERGY_AUDIT), its own budgets.
echo "without the energy audit (GW_NO_ENERGY_AUDIT):"
elf=$("$here/tools/m4count/build.sh" "$out/noaudit" float -O2 -DGW_NO_ENERGY_AUDIT)
/usr/bin/python3 "$here/tools/m4count/m4count.py" "$elf" --json "$out/m4count-noaudit.json" \
  --budgets "$here/tools/m4count/budgets-noaudit.txt" || status=1
exit $status
