#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Build the Cortex-M4F instruction-count image (tools/m4count/m4_bench.c with
# the runtime tier) with arm-none-eabi-gcc and newlib-nano.
# Usage: tools/m4count/build.sh OUTDIR [float|double] [-O2|-Os] [extra CFLAGS...]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:?usage: build.sh OUTDIR [float|double] [-O2|-Os] [CFLAGS...]}
prec=${2:-float}
opt=${3:--O2}
shift $(( $# < 3 ? $# : 3 ))
CC=${CC_ARM:-arm-none-eabi-gcc}
mkdir -p "$out"
extra=()
[ "$prec" = float ] && extra=(-DGW_USE_FLOAT)
shopt -s nullglob
srcs=()
for m in common engine cummins gyro pto wave sim control body; do
  srcs+=("$here"/lib/$m/*.c)
done
"$CC" -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard "$opt" -std=c11 -g \
  -Wall -Wextra -Wpedantic -Werror -ffunction-sections -fdata-sections \
  -I"$here/include" -I"$here/lib" -DGW_BUILDING_RUNTIME -DGW_NO_HEAP "${extra[@]}" "$@" \
  "${srcs[@]}" "$here/tools/m4count/m4_startup.c" "$here/tools/m4count/m4_bench.c" \
  -nostartfiles -T "$here/tools/m4count/m4.ld" --specs=nano.specs -Wl,--gc-sections -lm \
  -o "$out/m4_bench_${prec}${opt}.elf"
echo "$out/m4_bench_${prec}${opt}.elf"
