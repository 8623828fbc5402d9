#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# GW_NO_API_ATTRIBUTES empties GW_API: the preprocessed umbrella header then
# has no visibility attribute (what cffi's cdef needs) but still declares the
# API; without the macro the attribute is there (so this check can fail).
# Usage: check_no_api_attributes.sh CC INCLUDE_DIR
set -eu
cc=$1 inc=$2
with=$(printf '#include <gyrowec/gyrowec.h>\n' | "$cc" -E -P -I"$inc" -DGW_NO_API_ATTRIBUTES -x c -)
without=$(printf '#include <gyrowec/gyrowec.h>\n' | "$cc" -E -P -I"$inc" -x c -)
if printf '%s' "$with" | grep -q '__attribute__((visibility'; then
  echo "GW_NO_API_ATTRIBUTES: a visibility attribute is left in the preprocessed headers" >&2
  exit 1
fi
printf '%s' "$with" | grep -q 'gw_status gw_sim_run(' || { echo "gw_sim_run not declared" >&2; exit 1; }
printf '%s' "$without" | grep -q '__attribute__((visibility("default"))) gw_status gw_sim_run(' \
  || { echo "without GW_NO_API_ATTRIBUTES the attribute should be there" >&2; exit 1; }
echo "GW_NO_API_ATTRIBUTES: $(printf '%s\n' "$with" | grep -c 'gw_') declaration lines without attributes"
