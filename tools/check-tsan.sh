#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# ThreadSanitizer on the tests that run the library on several threads (the
# sweep's pool, the site optimiser's sweeps and per-sea-state schedule):
# builds them into BUILD_DIR (default build/tsan) with -fsanitize=thread and
# runs them; any data race fails (halt_on_error). The MPI variants are left
# to the ASan job (OpenMPI's own threads are not instrumented).
#   tools/check-tsan.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build/tsan}
tests=(test_sweep_grid test_design_optimize test_design_body test_analysis_struct_size)
flags="-fsanitize=thread -O1 -g"
mkdir -p "$(dirname "$build")"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug -DGW_BUILD_BENCH=OFF \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread \
  -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=thread > "$build.configure.log" 2>&1 \
  || { tail -20 "$build.configure.log"; exit 1; }
cmake --build "$build" -j2 --target "${tests[@]}" > "$build.build.log" 2>&1 \
  || { tail -30 "$build.build.log"; exit 1; }
for t in "${tests[@]}"; do
  exe=$(find "$build" -name "$t" -type f -perm -u+x | head -1)
  [ -n "$exe" ] || { echo "check-tsan: $t not built" >&2; exit 1; }
  if ! TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" "$exe" > "$build/$t.log" 2>&1; then
    tail -60 "$build/$t.log"
    echo "check-tsan: $t failed under ThreadSanitizer" >&2
    exit 1
  fi
  echo "check-tsan: $t clean ($(grep -c '^\[       OK \]' "$build/$t.log") tests)"
done
