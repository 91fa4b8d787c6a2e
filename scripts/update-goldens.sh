#!/usr/bin/env bash
# make update-goldens: re-render every golden scene, rewrite tests/golden/HASHES
# (and NAME.png where the pixels moved), then for every golden that moved write
# a heat map of old against new with `canopy diff --heatmap` and list them.
#
#   BUILD=build scripts/update-goldens.sh
#
# The goldens are drawn by the test suites that call check_golden
# (tests/support/golden.hpp), run with CANOPY_UPDATE_GOLDEN=1; canopy_golden
# (tests/golden_runner) then checks the new HASHES on the best SIMD target.
# Heat maps and the old images go to $BUILD/golden-diff/. Say in the commit why
# the pixels moved: a hash that differs between legs of docs/determinism.md is
# a bug to fix, never a line to update.
set -uo pipefail
cd "$(dirname "$0")/.."
build=${BUILD:-build}
golden=tests/golden
out=$build/golden-diff
canopy=$build/canopy
[ -x "$canopy" ] || { echo "update-goldens: $canopy is not built (make build)" >&2; exit 2; }

rm -rf "$out"
mkdir -p "$out/old"
cp "$golden"/HASHES "$golden"/*.png "$out/old/"

# The suites holding golden checks, from the sources (tests/NAME/ -> test_NAME).
status=0
suites=$(grep -l 'check_golden(' tests/*/*.cpp | sed 's|^tests/\([^/]*\)/.*|\1|' | sort -u)
for s in $suites; do
  echo "== $s"
  if ! CANOPY_UPDATE_GOLDEN=1 "$build/tests/test_$s" >"$out/$s.log" 2>&1; then
    echo "update-goldens: test_$s failed with CANOPY_UPDATE_GOLDEN=1 (see $out/$s.log)" >&2
    status=1
  fi
done
echo "== canopy_golden --targets best"
if ! "$build/tests/canopy_golden" --targets best >"$out/canopy_golden.log" 2>&1; then
  grep -E '^(DIFF|FAIL|MISSING)' "$out/canopy_golden.log" >&2
  echo "update-goldens: canopy_golden disagrees with the new HASHES (see $out/canopy_golden.log)" >&2
  status=1
fi

# Every line whose hash or size moved (or that is new).
moved=0
while read -r name scene style size hash; do
  case "$name" in ''|'#'*) continue ;; esac
  old=$(awk -v n="$name" '$1 == n { print $4 " " $5 }' "$out/old/HASHES")
  [ "$old" = "$size $hash" ] && continue
  moved=$((moved + 1))
  if [ -z "$old" ]; then
    echo "new:   $name ($size): $golden/$name.png"
  elif [ -f "$out/old/$name.png" ]; then
    line=$("$canopy" diff "$out/old/$name.png" "$golden/$name.png" --heatmap "$out/$name.heatmap.png")
    echo "moved: $name: $line"
    echo "       heat map $out/$name.heatmap.png"
  else
    echo "moved: $name ($size), no old image to compare"
  fi
done <"$golden/HASHES"
rm -f "$golden/HASHES.lock" # check_golden's lock between suites run side by side
if [ "$moved" -eq 0 ]; then
  # Nothing moved: keep the file as it was (the rewrite re-aligns its columns).
  cp "$out/old/HASHES" "$golden/HASHES"
  echo "update-goldens: no golden moved"
else
  echo "update-goldens: $moved golden(s) moved; old images in $out/old/, review with git diff $golden/HASHES"
fi
exit $status
