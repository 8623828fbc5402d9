#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Install a build tree into a temporary prefix and build the consumer in
# tests/consumer against the *installed* library, both through pkg-config
# (shared and static) and through CMake find_package(gyrowec).
# Usage: tools/check-install.sh BUILD_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:?usage: $0 BUILD_DIR}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix="$tmp/prefix"
cmake --install "$build" --prefix "$prefix" > "$tmp/install.log"
pcdir=$(dirname "$(find "$prefix" -name gyrowec.pc | head -1)")
libdir=$(dirname "$(find "$prefix" -name 'libgyrowec.so' | head -1)")
export PKG_CONFIG_PATH="$pcdir"
echo "check-install: installed to $prefix ($(find "$prefix" -type f | wc -l) files); pkg-config says version $(pkg-config --modversion gyrowec)"
cc -std=c11 -Wall -Wextra -Wpedantic -Werror "$here/tests/consumer/consumer.c" \
   $(pkg-config --cflags gyrowec) $(pkg-config --libs gyrowec) -lm -o "$tmp/consumer_pc"
LD_LIBRARY_PATH="$libdir" "$tmp/consumer_pc"
cc -std=c11 -Wall -Wextra -Wpedantic -Werror "$here/tests/consumer/consumer.c" \
   $(pkg-config --cflags gyrowec) -Wl,-Bstatic $(pkg-config --libs-only-l gyrowec) -Wl,-Bdynamic \
   -L"$libdir" $(pkg-config --static --libs-only-l lapacke) -lblas -lm -o "$tmp/consumer_static" \
   $(pkg-config --exists netcdf && pkg-config --libs netcdf) $(pkg-config --exists nlopt && pkg-config --libs nlopt)
"$tmp/consumer_static"
# float runtime through gyrowec_f.pc (shared, then static)
cc -std=c11 -Wall -Wextra -Wpedantic -Werror -Wdouble-promotion "$here/tests/consumer/consumer_f.c" \
   $(pkg-config --cflags gyrowec_f) $(pkg-config --libs gyrowec_f) -lm -o "$tmp/consumer_f_pc"
LD_LIBRARY_PATH="$libdir" "$tmp/consumer_f_pc"
cc -std=c11 -Wall -Wextra -Wpedantic -Werror "$here/tests/consumer/consumer_f.c" \
   $(pkg-config --cflags gyrowec_f) -L"$libdir" -Wl,-Bstatic -lgyrowec_f -Wl,-Bdynamic -lm -o "$tmp/consumer_f_static"
"$tmp/consumer_f_static"
cmake -S "$here/tests/consumer" -B "$tmp/cmake-build" -DCMAKE_PREFIX_PATH="$prefix" > "$tmp/cmake.log"
cmake --build "$tmp/cmake-build" > "$tmp/cmake-build.log"
LD_LIBRARY_PATH="$libdir" "$tmp/cmake-build/consumer"
LD_LIBRARY_PATH="$libdir" "$tmp/cmake-build/consumer_f"
echo "check-install: pkg-config (shared, static; double and float) and find_package consumers built and ran"
