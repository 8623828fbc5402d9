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
# pkg-config --cflags: only gyrowec's own include folder (the private
# dependencies' include folders, e.g. HDF5's from netcdf.pc, are not the
# consumer's business)
for pc in gyrowec gyrowec_f; do
  cf=$(pkg-config --cflags "$pc")
  for w in $cf; do
    case "$w" in
      -I"$prefix"/*|-DGW_USE_FLOAT) ;;
      *) echo "check-install: pkg-config --cflags $pc leaks '$w' (all: $cf)" >&2; exit 1 ;;
    esac
  done
done
# find_package: a consumer of every installed target (shared, static,
# float shared, float static); configure fails if a target's link
# interface names something the config file does not provide
cmake -S "$here/tests/consumer" -B "$tmp/cmake-build" -DCMAKE_PREFIX_PATH="$prefix" > "$tmp/cmake.log" \
  || { cat "$tmp/cmake.log"; exit 1; }
cmake --build "$tmp/cmake-build" > "$tmp/cmake-build.log" || { cat "$tmp/cmake-build.log"; exit 1; }
for t in consumer consumer_static consumer_f consumer_f_static; do
  [ -x "$tmp/cmake-build/$t" ] || { echo "check-install: find_package consumer $t was not built" >&2; exit 1; }
  LD_LIBRARY_PATH="$libdir" "$tmp/cmake-build/$t"
done
if ldd "$tmp/cmake-build/consumer_static" | grep -q libgyrowec; then
  echo "check-install: consumer_static links libgyrowec.so, not the static library" >&2; exit 1
fi
echo "check-install: pkg-config (shared, static; double and float; --cflags clean) and find_package consumers of all four targets (shared, static, float, float static) built and ran"
