#!/usr/bin/env bash
# make test-install: Canopy as a user gets it. Installs the already built
# $BUILD (default build/, a Release build) into a temporary prefix, checks
# what was installed (public headers only: no SIMD -inl.h, no cli/, no
# module-private header; all of them compile together from the prefix alone),
# then builds tests/install_consumer twice against the prefix, through
# find_package(Canopy CONFIG) and through `c++ $(pkg-config --cflags --libs canopy)`,
# runs both, and wants the same line from each, the one in
# tests/install_consumer/expected.txt (docs/embedding.md). Then the same for
# examples/embed, whose frame must be `canopy render`'s pixels.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
CXX=${CXX:-c++}
JOBS=${JOBS:-2}
consumer=tests/install_consumer
tmp=$(mktemp -d "${TMPDIR:-/tmp}/canopy-install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "test-install: FAIL: $*" >&2; exit 1; }

cmake --install "$BUILD" --prefix "$prefix" >"$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install $BUILD"; }
pc=$(find "$prefix" -name canopy.pc -path '*/pkgconfig/*' | head -1)
[ -n "$pc" ] || fail "no canopy.pc installed"
libdir=$(dirname "$(dirname "$pc")")
export PKG_CONFIG_PATH=$libdir/pkgconfig${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}
export LD_LIBRARY_PATH=$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}

# What was installed.
inc=$prefix/include
for h in canopy/version.hpp canopy/raster/rasterizer.hpp canopy/plant/presets.hpp canopy/io/image_io.hpp; do
  [ -f "$inc/$h" ] || fail "public header $h not installed"
done
bad=$(cd "$inc" && find . -name '*-inl.h' -o -path '*/cli/*' -o -name pipeline.hpp -o -name grammar.hpp \
      -o -name toml_values.hpp -o ! -type d ! -name '*.hpp')
[ -z "$bad" ] || fail "not public, but installed: $bad"
if [ -e "$inc/cli" ] || [ -e "$inc/canopy/cli" ]; then fail "cli/ installed"; fi
headers=$(cd "$inc" && find canopy -name '*.hpp' | LC_ALL=C sort)
# shellcheck disable=SC2086
if (cd "$inc" && grep -H '#include "\(core\|raster\|plant\|npr\|io\|scene\|gallery\)/' $headers); then
  fail "installed headers include by source-tree path"
fi
cflags=$(pkg-config --cflags canopy)
for f in -ffp-contract=off -fno-fast-math; do
  case " $cflags " in *" $f "*) ;; *) fail "pkg-config --cflags canopy lacks $f: $cflags" ;; esac
done
# shellcheck disable=SC2086
printf '#include <%s>\n' $headers >"$tmp/all_headers.cpp"
# shellcheck disable=SC2086
"$CXX" -std=c++20 -fsyntax-only -Wall -Wextra $cflags "$tmp/all_headers.cpp" ||
  fail "the installed headers do not compile from the prefix alone"
echo "test-install: $(echo "$headers" | wc -l) public headers, $(cd "$libdir" && echo libcanopy_*)"

# find_package(Canopy CONFIG).
cmake -S "$consumer" -B "$tmp/cmake" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$CXX" \
  -DCMAKE_PREFIX_PATH="$prefix" >"$tmp/cmake.log" 2>&1 || { cat "$tmp/cmake.log"; fail "find_package(Canopy)"; }
cmake --build "$tmp/cmake" -j "$JOBS" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "consumer via CMake"; }
grep -q -- '-ffp-contract=off' "$tmp/cmake/CMakeFiles/consumer.dir/flags.make" ||
  fail "Canopy::canopy did not carry -ffp-contract=off"
via_cmake=$("$tmp/cmake/consumer") || fail "consumer via CMake exited $?"

# pkg-config, with a plain compiler line.
# shellcheck disable=SC2046
"$CXX" -std=c++20 -O2 -Wall -Wextra "$consumer/main.cpp" -o "$tmp/consumer-pc" $(pkg-config --cflags --libs canopy) ||
  fail "consumer via pkg-config"
via_pc=$("$tmp/consumer-pc") || fail "consumer via pkg-config exited $?"

expected=$(cat "$consumer/expected.txt")
echo "test-install: find_package: $via_cmake"
echo "test-install: pkg-config:   $via_pc"
[ "$via_cmake" = "$via_pc" ] || fail "the two consumers differ"
[ "$via_cmake" = "$expected" ] || fail "expected $expected"
# examples/embed: one frame through scene::render, built both ways against
# the prefix, must be `canopy render`'s pixels for the same scene.
embed=examples/embed
cmake -S "$embed" -B "$tmp/embed" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$CXX" \
  -DCMAKE_PREFIX_PATH="$prefix" >"$tmp/embed-cmake.log" 2>&1 || { cat "$tmp/embed-cmake.log"; fail "examples/embed: find_package"; }
cmake --build "$tmp/embed" -j "$JOBS" >"$tmp/embed-build.log" 2>&1 || { cat "$tmp/embed-build.log"; fail "examples/embed via CMake"; }
# shellcheck disable=SC2046
"$CXX" -std=c++20 -O2 -Wall -Wextra "$embed/main.cpp" -o "$tmp/embed-pc" $(pkg-config --cflags --libs canopy) ||
  fail "examples/embed via pkg-config"
"$tmp/embed/embed" "$tmp/embed-cmake.png" >"$tmp/embed-cmake.txt" || fail "examples/embed (CMake) exited $?"
"$tmp/embed-pc" "$tmp/embed-pc.png" >"$tmp/embed-pc.txt" || fail "examples/embed (pkg-config) exited $?"
"$BUILD/canopy" render --style blobs --size 320x240 --azimuth 30 -o "$tmp/cli.png" ||
  fail "canopy render of the example's scene"
for built in cmake pc; do
  "$BUILD/canopy" diff "$tmp/embed-$built.png" "$tmp/cli.png" >"$tmp/diff-$built.txt" ||
    { cat "$tmp/diff-$built.txt"; fail "examples/embed ($built) differs from canopy render"; }
done
cli_hash=$("$BUILD/canopy" hash "$tmp/cli.png" | cut -d' ' -f1)
for built in cmake pc; do
  [ "$(cut -d' ' -f1 "$tmp/embed-$built.txt")" = "$cli_hash" ] || fail "examples/embed ($built) printed another hash"
done
echo "test-install: examples/embed (find_package and pkg-config) = canopy render: $cli_hash"
echo "test-install: ok"
