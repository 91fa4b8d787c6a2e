#!/usr/bin/env bash
# The legs of docs/determinism.md beyond `make test`: every golden scene of
# every style (tests/golden/HASHES) rendered by canopy_golden on
#   a64-gcc, a64-clang  arm64 cross builds run under qemu-user, -cpu max at
#                       SVE vector lengths of 128, 256, 512, 1024 and 2048 bits,
#                       every Highway target each CPU runs (SVE2, SVE, NEON,
#                       the scalar fallback) forced in turn;
#   a64-clang-sve2      clang built for an SVE2 baseline (-march=armv8-a+sve2):
#                       Highway 1.0.3 dispatches at run time on arm64 only in
#                       gcc builds, so this is how clang's SVE and SVE2 code
#                       is compiled at all; run as the a64 legs are;
#   O0-gcc ... Os-clang -O0, -O1, -O2, -O3, -Os builds of gcc and clang, every
#                       x86-64 target;
#   a64-neon            a64-gcc's goldens on NEON only (`make test-a64-neon`, the quickest arm64 leg);
#   consumer, fastmath  a program built with -O3 -march=native
#                       -ffp-contract=fast (and -ffast-math) against the
#                       library, plus scripts/check-inline-leaks.sh on it.
# Usage: scripts/test-cross.sh [LEG...] (default: all but a64-neon). Each leg
# builds only the library and the runner (a64-gcc also raster's SIMD-vs-scalar
# suites, run under qemu). Build logs and each run's output go to
# build-cross-logs/; prints one line per leg, exits non-zero if any fails.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-$(nproc)}
all_legs=(a64-gcc a64-clang a64-clang-sve2 O0-gcc O1-gcc O2-gcc O3-gcc Os-gcc O0-clang O1-clang O2-clang O3-clang Os-clang
          consumer fastmath)
legs=("$@")
[ ${#legs[@]} -eq 0 ] && legs=("${all_legs[@]}")
# qemu -cpu settings: SVE vector length in bytes (qemu-user's default is 64).
A64_CPUS=${A64_CPUS:-"max,sve-default-vector-length=16 max,sve-default-vector-length=32 max max,sve-default-vector-length=128 max,sve-default-vector-length=256"}
LOG=${LOG:-build-cross-logs}
mkdir -p "$LOG"
summary=()
failed=0

# configure DIR ARGS...: once; a changed leg definition needs `rm -rf DIR`.
configure() {
  local dir=$1
  shift
  [ -f "$dir/CMakeCache.txt" ] || cmake -S . -B "$dir" "$@" >"$LOG/$(basename "$dir").configure.log"
}

# build DIR TARGET...: on failure, the log's tail.
build() {
  local dir=$1
  shift
  if ! cmake --build "$dir" -j "$JOBS" --target "$@" >"$LOG/$(basename "$dir").build.log" 2>&1; then
    tail -40 "$LOG/$(basename "$dir").build.log"
    return 1
  fi
}

# run LEG COMMAND...: one summary line, the output in $LOG/LEG.log.
run() {
  local leg=$1
  shift
  local t0=$SECONDS
  if "$@" >"$LOG/$leg.log" 2>&1; then
    local targets
    targets=$(grep '^target' "$LOG/$leg.log" | awk '{printf "%s%s", s, $2; s=","}' || true)
    summary+=("PASS $leg ($((SECONDS - t0)) s)${targets:+: targets $targets}")
  else
    failed=1
    summary+=("FAIL $leg ($((SECONDS - t0)) s): see $LOG/$leg.log")
    grep -E "^(DIFF|FAIL|MISSING)" "$LOG/$leg.log" | head -20 || tail -20 "$LOG/$leg.log"
  fi
  grep -E "^target" "$LOG/$leg.log" || true
}

# HWY_COMPILE_ALL_ATTAINABLE also compiles the fallback target (SCALAR with
# gcc 12, EMU128 with clang), which arm64 builds otherwise leave out.
a64_leg() {
  local cc=$1 dir=build-a64-$1 march=""
  [ "$cc" = gcc ] && dir=build-a64
  if [ "$cc" = clang-sve2 ]; then
    cc=clang
    march=" -march=armv8-a+sve2"
  fi
  local t0=$SECONDS tests=""
  [ "$cc" = gcc ] && tests="test_raster test_raster_dmath"
  configure "$dir" -DCANOPY_BENCH=OFF -DCMAKE_BUILD_TYPE=Release -DCMAKE_TOOLCHAIN_FILE=cmake/aarch64-linux-gnu-$cc.cmake \
    "-DCMAKE_CXX_FLAGS=-DHWY_COMPILE_ALL_ATTAINABLE$march"
  local leg=a64-$cc${march:+-sve2}
  [ -n "$march" ] && tests="test_raster test_raster_dmath"
  # shellcheck disable=SC2086
  build "$dir" canopy_golden $tests || { failed=1; summary+=("FAIL $leg: build"); return; }
  echo "$leg: built in $((SECONDS - t0)) s"
  for cpu in $A64_CPUS; do
    local vl=${cpu#*=}
    [ "$vl" = "$cpu" ] && vl=64
    run "$leg-sve$((vl * 8))" qemu-aarch64 -cpu "$cpu" "$dir/tests/canopy_golden" --targets all
  done
  # The SIMD-vs-scalar suites of raster/ (every target against the scalar
  # reference, bit for bit), at qemu's default 512-bit SVE.
  for t in $tests; do
    run "$leg-$t" qemu-aarch64 -cpu max "$dir/tests/$t"
  done
}

# The quickest arm64 leg (make test-a64-neon): the gcc cross build's goldens on NEON only.
a64_neon_leg() {
  local dir=build-a64 t0=$SECONDS
  configure "$dir" -DCANOPY_BENCH=OFF -DCMAKE_BUILD_TYPE=Release -DCMAKE_TOOLCHAIN_FILE=cmake/aarch64-linux-gnu-gcc.cmake \
    -DCMAKE_CXX_FLAGS=-DHWY_COMPILE_ALL_ATTAINABLE
  build "$dir" canopy_golden || { failed=1; summary+=("FAIL a64-neon: build"); return; }
  echo "a64-neon: built in $((SECONDS - t0)) s"
  run a64-neon qemu-aarch64 -cpu max "$dir/tests/canopy_golden" --targets NEON
}

# -O3 is `make test`'s own Release builds (build/, build-clang/).
opt_leg() {
  local level=$1 cc=$2 dir=build-$1-$2 cxx=g++ flags
  [ "$cc" = clang ] && cxx=clang++
  if [ "$level" = O3 ]; then
    dir=build
    # configured as the Makefile configures them
    if [ "$cc" = clang ]; then
      dir=build-clang
      configure "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DCANOPY_BENCH=OFF
    else
      configure "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=g++
    fi
    build "$dir" canopy_golden || { failed=1; summary+=("FAIL $level-$cc: build"); return; }
    run "$level-$cc" "$dir/tests/canopy_golden" --targets all
    return
  fi
  # -O0 as a debug build (assertions on); the others as release builds.
  if [ "$level" = O0 ]; then flags="-O0 -g"; else flags="-$level -DNDEBUG"; fi
  local t0=$SECONDS
  configure "$dir" -DCANOPY_BENCH=OFF -DCMAKE_BUILD_TYPE=Leg "-DCMAKE_CXX_FLAGS_LEG=$flags" -DCMAKE_CXX_COMPILER=$cxx
  build "$dir" canopy_golden || { failed=1; summary+=("FAIL $level-$cc: build"); return; }
  echo "$level-$cc: built in $((SECONDS - t0)) s"
  run "$level-$cc" "$dir/tests/canopy_golden" --targets all
}

# Against `make test`'s gcc Release library (build/).
consumer_leg() {
  local leg=$1 dir=build
  configure "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=g++
  build "$dir" "canopy_golden_$leg" || { failed=1; summary+=("FAIL $leg: build"); return; }
  run "$leg" "$dir/tests/canopy_golden_$leg"
  run "$leg-inline" scripts/check-inline-leaks.sh "$dir" "canopy_golden_$leg"
}

t_start=$SECONDS
for leg in "${legs[@]}"; do
  echo "== $leg"
  case $leg in
  a64-gcc | a64-clang | a64-clang-sve2) a64_leg "${leg#a64-}" ;;
  a64-neon) a64_neon_leg ;;
  O?-gcc | O?-clang | Os-gcc | Os-clang) opt_leg "${leg%-*}" "${leg#*-}" ;;
  consumer | fastmath) consumer_leg "$leg" ;;
  *)
    echo "unknown leg $leg; legs: ${all_legs[*]}"
    exit 2
    ;;
  esac
done
echo "== test-cross: $((SECONDS - t_start)) s"
printf '%s\n' "${summary[@]}"
exit $failed
