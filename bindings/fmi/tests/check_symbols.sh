#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# The FMU binary must export fmi2* functions only (and all the co-simulation ones).
set -eu
so=$1
syms=$(nm -D --defined-only "$so" | awk '$2 ~ /^[TDBRVWi]$/ {print $3}' | sed 's/@.*//' | sort -u)
bad=$(printf '%s\n' "$syms" | grep -v '^fmi2' | grep -v '^$' || true)
if [ -n "$bad" ]; then
  echo "fmi_symbols: exported symbols that are not fmi2*:" >&2
  echo "$bad" >&2
  exit 1
fi
for f in fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance \
         fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset \
         fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean \
         fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize \
         fmi2SerializeFMUstate fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative \
         fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep fmi2GetStatus \
         fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus fmi2GetStringStatus; do
  if ! printf '%s\n' "$syms" | grep -qx "$f"; then
    echo "fmi_symbols: $f is not exported" >&2
    exit 1
  fi
done
if nm -D "$so" | grep -q ' gw_'; then
  echo "fmi_symbols: gyrowec symbols are visible in the FMU" >&2
  exit 1
fi
echo "fmi_symbols: $(printf '%s\n' "$syms" | wc -l) exported symbols, all fmi2*"
