#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Cross-compile the runtime tier (common cummins gyro pto wave engine sim control body)
# for a Cortex-M4F with arm-none-eabi-gcc, in double and in float
# (GW_USE_FLOAT), as firmware would build it (GW_NO_HEAP: no allocator;
# GW_NO_REASONS: the check functions' field and reason strings left out,
# firmware has no one to show them to; the size with them is printed too), and
#  - check with arm-none-eabi-nm -u on the whole tier (one relocatable
#    object) that it needs nothing beyond libm, memcpy and memset (plus, in
#    the double build only, libgcc's soft-double helpers __aeabi_d*: the
#    M4F FPU is single precision); never malloc, free, printf, abort;
#  - link a firmware-style main (tools/firmware/fw_main.c) against newlib
#    nano with nosys specs and print arm-none-eabi-size figures.
# The compiler line below is the documented no-CMake build of the runtime
# (docs/embedding.md). -Os, as firmware is built: it also keeps one copy of the
# simulator right-hand side instead of four inlined ones.
# Usage: tools/check-runtime-cross.sh [OUTDIR]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$here/build/cross}
mkdir -p "$out"
CC=${CC_ARM:-arm-none-eabi-gcc}
NM=${NM_ARM:-arm-none-eabi-nm}
SIZE=${SIZE_ARM:-arm-none-eabi-size}
LD=${LD_ARM:-arm-none-eabi-ld}
FLAGS=(-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -Os -std=c11
       -Wall -Wextra -Wpedantic -Werror -Wdouble-promotion -ffunction-sections -fdata-sections
       -I"$here/include" -I"$here/lib" -DGW_BUILDING_RUNTIME -DGW_NO_HEAP -DGW_NO_REASONS)
shopt -s nullglob
srcs=()
for m in common cummins gyro pto wave engine sim control body; do
  srcs+=("$here"/lib/$m/*.c)
done
libm='sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|exp|expm1|log|log1p|log10|pow|sqrt|hypot|fabs|fmod|floor|ceil|round|lround|trunc|fmax|fmin|copysign|sincos|ldexp|frexp|cbrt|remainder'
status=0
for prec in double float; do
  dir="$out/$prec"
  rm -rf "$dir"; mkdir -p "$dir"
  extra=()
  [ "$prec" = float ] && extra=(-DGW_USE_FLOAT)
  objs=()
  for s in "${srcs[@]}"; do
    o="$dir/$(basename "$(dirname "$s")")_$(basename "${s%.c}").o"
    "$CC" "${FLAGS[@]}" "${extra[@]}" -fstack-usage -c "$s" -o "$o"
    objs+=("$o")
  done
  # Stack: gcc's static frame (-fstack-usage, a .su beside each object) of
  # the functions a step or a control tick runs through, in float, against
  # budgets (measured + about 7 %). A large frame belongs out of line on the
  # branch that needs it: kernel_dense's 2264 B elimination matrix inlined
  # into gwi_radiation_kernel made every retuning tick take 2896 B of stack
  # instead of 672 B (docs/embedding.md "Stack"). The last two are setup,
  # held so that a firmware can validate and create its controller from a
  # small task stack: gw_control_check_reason's frame held a scratch
  # controller (3104 B) and gw_control_init_static's a copy of the hull's
  # radiation model (1360 B) until the ctlstack branch (224 B, 184 B);
  # gw_sim_init_static's a copy of the hull set (1344 B) until session 8
  # (176 B), and the simulator's save/restore (a firmware's checkpoint) a
  # whole gw_sim (snap_write 1840 B, snap_read 1848 B; now 8 B and 56 B),
  # and gw_body_sim_init_static a permutation array of 256 size_t (464 B
  # plus setup_radiation's 1856 B; now 1048 B, the two inlined).
  if [ "$prec" = float ]; then
    while read -r f fn budget; do
      fr=$(awk -F'\t' -v f="$f" -v fn="$fn" '{n = split($1, a, ":"); if (a[n] == fn && index(a[1], f) > 0) print $2}' \
           "$dir"/*.su | sort -n | tail -1)
      if [ -z "$fr" ]; then
        echo "check-runtime-cross: no stack figure for $fn ($f)" >&2
        status=1
      elif [ "$fr" -gt "$budget" ]; then
        echo "check-runtime-cross: $fn ($f) reserves $fr B of stack, over its $budget B budget" >&2
        status=1
      fi
      printf '%s %s B (budget %s); ' "$fn" "${fr:-?}" "$budget"
    done > "$dir/frames.txt" <<'FRAMES'
lib/sim/sim_step.c gw_sim_step 1800
lib/sim/sim_step.c rk4 816
lib/body/body_step.c gw_body_sim_step 880
lib/control/control.c gw_control_update 64
lib/control/control.c update 488
lib/cummins/cummins.c gwi_radiation_kernel 64
lib/control/control.c gw_control_check_reason 240
lib/control/control.c gw_control_init_static 200
lib/sim/sim.c gw_sim_init_static 192
lib/sim/sim_snapshot.c snap_write 16
lib/sim/sim_snapshot.c snap_read 64
lib/body/body.c gw_body_sim_init_static 1124
FRAMES
    echo "  stack frames (float, -Os, gcc -fstack-usage): $(cat "$dir/frames.txt")"
  fi
  arm-none-eabi-ar rcs "$dir/libgyrowec_rt.a" "${objs[@]}"
  "$LD" -r -o "$dir/runtime_all.o" "${objs[@]}"
  und=$("$NM" -u "$dir/runtime_all.o" | awk '{print $NF}' | sort -u)
  if [ "$prec" = double ]; then
    allow="^(($libm)f?|memcpy|memset|__aeabi_(d[a-z0-9]+|f2d|i2d|ui2d|l2d|ul2d|d2f|memcpy[48]?|memset[48]?|memclr[48]?))$"
  else
    allow="^(($libm)f|memcpy|memset|__aeabi_(memcpy[48]?|memset[48]?|memclr[48]?))$"
  fi
  badsyms=$(printf '%s\n' "$und" | grep -v -E "$allow" | grep -v '^$' || true)
  echo "runtime tier ($prec): ${#srcs[@]} sources; needs: $(printf '%s ' $und)"
  if [ -n "$badsyms" ]; then
    echo "check-runtime-cross: FORBIDDEN undefined symbols in the $prec runtime: $(printf '%s ' $badsyms)" >&2
    status=1
  fi
  text=$("$SIZE" -t "$dir/libgyrowec_rt.a" | tail -1 | awk '{print $1}')
  # Budgets per part a firmware links (gc-sections drops the others): the
  # pitch-only simulator path (common cummins gyro pto wave sim, sim_io
  # included) 16 KiB; the PTO controller (lib/control) 4 KiB; the six-DOF
  # body (lib/body) 17 KiB (12 KiB before its units got the controller hook
  # of issue 12: +0.4 KiB; 13 KiB before issue 26 gave each unit losses,
  # power, a commanded torque, an end-stop setter, statistics and drag,
  # +2.5 KiB, and the gimbal-row solve, +1 KiB) -> 20 KiB: the reasons of its
  # checks (issue 20: gw_*_check_reason) cost 2.6 KiB, 2.3 KiB of it the field
  # and reason strings that GW_NO_REASONS leaves out (17.6 KiB then).
  # Round 3 of v0.3 moved two gates, both over by what issue-mandated features
  # cost, not by waste found later: the pitch-only path 16 KiB -> 17 KiB
  # (16297 B before; 16521 B with the reason functions of issue 20, whose
  # code stays under GW_NO_REASONS though their strings go, after the sim's
  # own cuts of ~130 B) and the controller 4 KiB -> 5 KiB (4076 B before;
  # 4711 B with the float clock of issue 25, gw_control_update_dt and the
  # reasons). Issue 26's target (pitch-only + controller <= 16 KiB) is NOT
  # met in this all-functions object figure: 21328 B before the "flash"
  # branch, 20235 B after it (table-driven finiteness checks, one shared PTO
  # law evaluation and limiting damping at -Os, the radiation arrays last in
  # gw_sim and gw_control); the controller is back under 4 KiB (3951 B), so
  # its gate is 4 KiB again; the pitch-only path (16284 B) keeps 17 KiB, as
  # the end-stop contact integrator of this round adds to it. What the
  # firmware links (fw_control.c, below) is smaller: 13.2 KiB of runtime tier.
  # The "stop2" branch (issue 25, the engine's end-stop contact integrator,
  # engine_contact.c 2.8 KiB, and its call sites and contact right-hand
  # sides in sim_step.c, +0.7 KiB) took the pitch-only path from 16284 B to
  # 19875 B: its gate moves 17 KiB -> 20 KiB for that feature (the worst
  # end-stop step 37.5x -> 28.1x a normal one, a gimbal resting on its stop
  # 140 -> 21 right-hand sides per step), and issue 26's 16 KiB is further
  # away (23826 B). The "flash16" branch (issue 26) cut waste with the
  # same bits: the pitch-only path 20329 -> 19432 B, the controller 3951 ->
  # 3666 B (object sum 24280 -> 23098 B: still not the 16 KiB, which the
  # contact integrator's 3.7 KiB alone rules out for this all-functions
  # figure); what fw_control links of the tier, issue 26's figure as
  # firmware flashes it, 17197 -> 16217 B: gated at 16 KiB below. The
  # pitch-only gate stays 20 KiB (19 KiB would leave 24 B for the contact
  # integrator, which issue 25's work still changes). docs/embedding.md
  # lists the figures and the largest functions.
  btext=$("$SIZE" -t "$dir"/body_*.o | tail -1 | awk '{print $1}')
  ctext=$("$SIZE" -t "$dir"/control_*.o | tail -1 | awk '{print $1}')
  ptext=$((text - btext - ctext))
  echo "  flash of the runtime tier ($prec, all functions, -Os): $text B text ($ptext B pitch-only simulator + $ctext B controller + $btext B six-DOF body)"
  echo "  pitch-only simulator + controller ($prec, all functions, -Os): $((ptext + ctext)) B (issue 26 target: 16384 B in float)"
  if [ "$prec" = float ] && [ "$ptext" -gt 20480 ]; then
    echo "check-runtime-cross: the float pitch-only simulator tier is $ptext B of flash, over the 20 KiB budget" >&2
    status=1
  fi
  if [ "$prec" = float ] && [ "$ctext" -gt 4096 ]; then
    echo "check-runtime-cross: the float controller is $ctext B of flash, over its 4 KiB budget" >&2
    status=1
  fi
  if [ "$prec" = float ] && [ "$btext" -gt 20480 ]; then
    echo "check-runtime-cross: the float six-DOF body module is $btext B of flash, over its 20 KiB budget" >&2
    status=1
  fi
  "$CC" "${FLAGS[@]}" "${extra[@]}" "${srcs[@]}" "$here/tools/firmware/fw_main.c" \
      --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections -lm -o "$dir/fw_main.elf"
  "$SIZE" "$dir/fw_main.elf" | tail -1 | awk -v p="$prec" \
      '{print "  firmware main (" p ", newlib nano, gc-sections): text " $1 " B, data " $2 " B, bss " $3 " B"}'
  # The pitch-only simulator with the controller in the loop (fw_control.c),
  # linked against the tier's archive with a map file: the image's text and
  # the runtime tier's share of it (its .text/.rodata input sections).
  "$CC" "${FLAGS[@]}" "${extra[@]}" "$here/tools/firmware/fw_control.c" "$dir/libgyrowec_rt.a" \
      --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections -Wl,-Map="$dir/fw_control.map" -lm \
      -o "$dir/fw_control.elf"
  fwtext=$("$SIZE" "$dir/fw_control.elf" | tail -1 | awk '{print $1}')
  rtshare=0
  mshare=0
  while read -r tag h; do
    if [ "$tag" = rt ]; then rtshare=$((rtshare + h)); else mshare=$((mshare + h)); fi
  done < <(awk '
    function put(f, h) { if (f ~ /libgyrowec_rt\.a\(/) print "rt", h; else if (f ~ /libm[._]/) print "m", h }
    /^Linker script and memory map/ { on = 1 }
    !on { next }
    pend != "" { if ($2 ~ /^0x/) put($3, $2); pend = ""; next }
    /^ \.(text|rodata)[^ ]*$/ { pend = $1; next }
    /^ \.(text|rodata)[^ ]* +0x/ { put($4, $3) }' "$dir/fw_control.map")
  echo "  simulator + controller firmware ($prec, fw_control.c; newlib nano, gc-sections): text $fwtext B, of it $rtshare B the runtime tier, $mshare B libm (map file)"
  if [ "$prec" = float ] && [ "$rtshare" -gt 16384 ]; then
    echo "check-runtime-cross: fw_control links $rtshare B of the float runtime tier, over issue 26's 16 KiB" >&2
    status=1
  fi
  "$CC" "${FLAGS[@]}" "${extra[@]}" "${srcs[@]}" "$here/tools/firmware/fw_body.c" \
      --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections -lm -o "$dir/fw_body.elf"
  "$SIZE" "$dir/fw_body.elf" | tail -1 | awk -v p="$prec" \
      '{print "  six-DOF firmware (" p ", 3 DOF, twin units, 8 states; newlib nano, gc-sections): text " $1 " B, data " $2 " B, bss " $3 " B"}'
done
# The firmware option GW_NO_ENERGY_AUDIT (docs/embedding.md): the float
# pitch-only simulator path and the controller without the energy integrals.
dir="$out/float-noaudit"
rm -rf "$dir"; mkdir -p "$dir"
nobjs=()
for m in common cummins gyro pto wave engine sim control; do
  for s in "$here"/lib/$m/*.c; do
    o="$dir/${m}_$(basename "${s%.c}").o"
    "$CC" "${FLAGS[@]}" -DGW_USE_FLOAT -DGW_NO_ENERGY_AUDIT -c "$s" -o "$o"
    nobjs+=("$o")
  done
done
ntext=$("$SIZE" -t "${nobjs[@]}" | tail -1 | awk '{print $1}')
nctext=$("$SIZE" -t "$dir"/control_*.o | tail -1 | awk '{print $1}')
echo "  flash without the energy audit (float, -Os, GW_NO_ENERGY_AUDIT): $((ntext - nctext)) B pitch-only simulator + $nctext B controller = $ntext B"
# The same pitch-only simulator path with the reason strings (the default
# of a host build; gw_..._check_reason, issue 20): what GW_NO_REASONS saves.
dir="$out/float-reasons"
rm -rf "$dir"; mkdir -p "$dir"
robjs=()
for m in common cummins gyro pto wave engine sim; do
  for s in "$here"/lib/$m/*.c; do
    o="$dir/${m}_$(basename "${s%.c}").o"
    "$CC" "${FLAGS[@]/-DGW_NO_REASONS/-UGW_NO_REASONS}" -DGW_USE_FLOAT -c "$s" -o "$o"
    robjs+=("$o")
  done
done
rtext=$("$SIZE" -t "${robjs[@]}" | tail -1 | awk '{print $1}')
echo "  flash with the reason strings (float, -Os, without GW_NO_REASONS): $rtext B pitch-only simulator"
exit $status
