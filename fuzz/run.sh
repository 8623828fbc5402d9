#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Build the hydro-reader fuzz targets (libFuzzer, ASan, UBSan) and run each
# for a bounded time, seeded from shared/data/hydro/raw.
#   fuzz/run.sh SECONDS [BUILD_DIR]
# SECONDS is per target (17 targets; CI gives each 20 s: about 6 min).
# BUILD_DIR defaults to ./build-fuzz. GW_FUZZ_ONLY="wamit1 nemoh" runs only those targets. GW_DATA_DIR overrides the data location
# (default: ../shared/data beside the repository, as the tests use).
# Exits non-zero when a target fails to build or finds a crash, leak or
# sanitizer error; the reproducer is left in BUILD_DIR/<target>/.
# Needs clang with the libFuzzer runtime (Debian: clang-14 + libclang-rt-14-dev
# on bookworm and later; on bullseye libFuzzer ships inside clang-14 itself).
set -eu
secs=${1:?usage: fuzz/run.sh SECONDS [BUILD_DIR]}
here=$(cd "$(dirname "$0")/.." && pwd)
out=${2:-$here/build-fuzz}
data=${GW_DATA_DIR:-$here/../shared/data}
raw=$data/hydro/raw
CC=${CC:-clang}
mkdir -p "$out"
out=$(cd "$out" && pwd)

nc_cflags= ; nc_libs=
if pkg-config --exists netcdf 2>/dev/null; then
  nc_cflags="-DGW_HAVE_NETCDF=1 $(pkg-config --cflags netcdf)"
  nc_libs=$(pkg-config --libs netcdf)
fi

echo 'int LLVMFuzzerTestOneInput(const unsigned char *d, unsigned long n) { (void)d; (void)n; return 0; }' > "$out/probe.c"
if ! $CC -fsanitize=fuzzer "$out/probe.c" -o "$out/probe" 2>/dev/null; then
  echo "fuzz/run.sh: $CC cannot link -fsanitize=fuzzer (install libclang-rt-14-dev)" >&2
  exit 2
fi

h5_cflags= ; h5_libs=
if pkg-config --exists hdf5 2>/dev/null; then
  h5_cflags="-DGW_HAVE_HDF5=1 $(pkg-config --cflags hdf5)"
  h5_libs=$(pkg-config --libs hdf5)
fi
seeds=$here/fuzz/seeds

srcs="$here/lib/hydro/*.c $here/lib/io/*.c $here/lib/common/*.c"
flags="-std=c11 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -D_POSIX_C_SOURCE=200809L -DGW_BUILDING_LIBRARY -I$here/include -I$here/lib $nc_cflags $h5_cflags"

# target | name of the file the target writes | seed | companion folder (copied beside it)
targets="wamit1:fpso.1:$raw/wamit_numeric_fpso/fpso.1:$raw/wamit_numeric_fpso
wamitout:cyl.out:$raw/wamit_out_cylinder/cyl.out:
wamit2body:two.out:$seeds/two_body.out:
aqwaah1:cylinder.AH1:$raw/aqwa_cylinder/cylinder.AH1:
aqwah1multi:two.AH1:$seeds/two_body_headers.AH1:
aqwah1old:old.AH1:$seeds/two_body_old_general.AH1:
aqwalis:cylinder.LIS:$raw/aqwa_cylinder/cylinder.LIS:
aqwalis2023:two.LIS:$seeds/two_structure_2023.LIS:
nemoh:RadiationCoefficients.tec:$raw/nemoh_v3_cylinder/RadiationCoefficients.tec:$raw/nemoh_v3_cylinder
nemoh2013:RadiationCoefficients.tec:$seeds/nemoh_2013/RadiationCoefficients.tec:$seeds/nemoh_2013
capytaine:x.nc:$raw/capytaine_ellipsoid/ellipsoid_hydrodynamics.nc:
capy12sep:x.nc:$seeds/capytaine12_separate.nc:
capy21str:x.nc:$seeds/capytaine21_strings.nc:
bemio:x.h5:$seeds/bemio_dimensional_noflag.h5:
bemiobool:x.h5:$seeds/bemio_h5py_bool.h5:
bemionemoh:x.h5:$seeds/bemio_nemoh.h5:
bemiopre10:x.h5:$seeds/bemio_pre10.h5:
bemioexport:x.h5:$seeds/bemio_gyrowec_export.h5:"

status=0
echo "$targets" | while IFS=: read -r t name seed comp; do
  [ -n "$t" ] || continue
  case " ${GW_FUZZ_ONLY:-$t} " in *" $t "*) ;; *) continue ;; esac
  # capy21str (a NetCDF-4 = HDF5 seed): libhdf5 1.10.8 itself breaks on
  # mutated HDF5 within seconds (H5G__link_release_table frees uninitialised
  # pointers under NC4_open, before gyrowec sees a value; a bare nc_open_mem
  # program shows it under valgrind), so it runs only when GW_FUZZ_ONLY names it.
  if [ "$t" = capy21str ] && [ -z "${GW_FUZZ_ONLY:-}" ]; then
    echo "fuzz/run.sh: $t skipped (crashes inside libhdf5; GW_FUZZ_ONLY=$t runs it)"; continue
  fi
  # The BEMIO .h5 targets likewise: libhdf5 1.10.8 itself runs out of memory
  # (a 2 GiB malloc inside libhdf5_serial, no gyrowec frame) on some mutated
  # files within 20 s, so they run only when GW_FUZZ_ONLY names them; the
  # ctest corpus test still loads corrupted BEMIO seeds under ASan.
  case $t in bemio*)
    if [ -z "${GW_FUZZ_ONLY:-}" ]; then
      echo "fuzz/run.sh: $t skipped (libhdf5 runs out of memory on mutated HDF5; GW_FUZZ_ONLY=$t runs it)"
      continue
    fi ;;
  esac
  case $t in capytaine|capy12sep|capy21str) is_nc=1 ;; *) is_nc= ;; esac
  if [ -n "$is_nc" ] && [ -z "$nc_libs" ]; then
    echo "fuzz/run.sh: $t skipped (no libnetcdf)"; continue
  fi
  write=
  case $t in bemio*)
    if [ -z "$h5_libs" ]; then echo "fuzz/run.sh: $t skipped (no libhdf5)"; continue; fi
    write=-DGW_FUZZ_WRITE=1 ;; # what was read is also written with gw_bem_write_h5 and re-read
  esac
  d="$out/$t"; mkdir -p "$d/corpus" "$d/work"
  # shellcheck disable=SC2086
  $CC $flags $write -DGW_FUZZ_NAME="\"$name\"" "$here/fuzz/fuzz_hydro.c" $srcs -o "$d/fuzz_$t" \
      $nc_libs $h5_libs -lm
  if [ -f "$seed" ]; then
    cp "$seed" "$d/corpus/seed_full"
    # small seeds make mutation effective: the head of the file
    head -c 6000 "$seed" > "$d/corpus/seed_head"
  fi
  echo "fuzz/run.sh: $t for ${secs}s"
  # libnetcdf/libhdf5 are not instrumented; their leaks on junk are not ours
  extra=; case $t in capytaine|capy12sep|capy21str|bemio*) extra="-detect_leaks=0" ;; esac
  ( cd "$d" && GW_FUZZ_DIR="$d/work" GW_FUZZ_COMPANIONS="$comp" ASAN_OPTIONS=abort_on_error=0 \
      UBSAN_OPTIONS=print_stacktrace=1 \
      "./fuzz_$t" -max_total_time="$secs" -timeout=20 -rss_limit_mb=2048 -max_len=1300000 \
      -print_final_stats=1 $extra "$d/corpus" > "$d/log.txt" 2>&1 ) || {
    echo "fuzz/run.sh: $t FAILED, see $d/log.txt" >&2
    tail -40 "$d/log.txt" >&2
    exit 1
  }
  grep -E 'stat::number_of_executed_units|cov:' "$d/log.txt" | tail -2
done || status=1
exit $status
