#!/usr/bin/env bash
# check-inline-leaks.sh BUILD_DIR TARGET: can a consumer's flags reach the
# library's arithmetic through inline header code?
#
# An inline function (ours, GLM's, the standard library's) that a header
# defines is compiled into every object that calls it out of line, as a weak
# (COMDAT) copy, and the linker keeps one copy for the whole program: the
# first it sees, which is the consumer's, since their objects come before
# the library on the link line. So if the library calls such a function out
# of line and the consumer's copy was built with -ffp-contract=fast or
# -ffast-math, the library computes with the consumer's flags.
#
# This lists every weak symbol the consumer's object TARGET defines that the
# library's archives also define or call, and fails if the consumer's copy of
# any of them does float arithmetic, comparison or conversion (x86-64
# SSE/AVX/x87 instructions other than plain moves). docs/determinism.md.
set -euo pipefail
dir=$1 target=$2
obj=$(find "$dir/tests/CMakeFiles/$target.dir" -name '*.o' | head -1)
[ -n "$obj" ] || { echo "no object for $target in $dir"; exit 2; }
libs=$(find "$dir" -name 'libcanopy_*.a' | sort)
[ -n "$libs" ] || { echo "no libcanopy_*.a in $dir"; exit 2; }
tmp=$(mktemp -d /tmp/cross-inline.XXXXXX)
trap 'rm -rf "$tmp"' EXIT

nm --defined-only "$obj" | awk '$2 ~ /^[WVu]$/ {print $3}' | sort -u >"$tmp/consumer"
# shellcheck disable=SC2086
nm $libs 2>/dev/null | awk 'NF >= 2 && $(NF-1) ~ /^[WVuU]$/ {print $NF}' | sort -u >"$tmp/library"
comm -12 "$tmp/consumer" "$tmp/library" >"$tmp/shared"

# The consumer's code of each shared symbol, one function per block.
objdump -d --no-show-raw-insn "$obj" | awk -v list="$tmp/shared" '
  BEGIN { while ((getline s < list) > 0) want[s] = 1 }
  /^[0-9a-f]+ <.*>:$/ { sym = substr($2, 2, length($2) - 3); keep = (sym in want); next }
  keep && NF >= 2 {
    op = $2
    # Float arithmetic, compares, conversions, FMA, sqrt, x87; not the
    # moves, shuffles, logic and zeroing that only copy bits.
    if (op ~ /^v?(add|sub|mul|div|sqrt|min|max|rcp|rsqrt|round|cmp|ucomi|comi|cvt|fmadd|fmsub|fnmadd|fnmsub|vfmadd|vfmsub|vfnmadd|vfnmsub|dp|hadd|hsub)[a-z0-9]*(ss|sd|ps|pd|sh)$/ ||
        op ~ /^vf(n)?m(add|sub)/ || op ~ /^vcvt/ || op ~ /^cvt/ ||
        op ~ /^f(add|sub|mul|div|sqrt|com|ucom|ld|st|ild|ist|chs|abs)/)
      fp[sym] = fp[sym] " " op
  }
  END { for (s in fp) print s "\t" fp[s] }' | sort >"$tmp/float"

# CLI11's option validators (CLI::Range's comparisons) are shared because the
# runner runs `canopy render` in-process: they decide which flag values are
# accepted, never a pixel, so they are listed but do not fail the check.
grep -E '3CLI' "$tmp/float" | sed 's/^/allowed /' >"$tmp/allowed" || true
grep -vE '3CLI' "$tmp/float" >"$tmp/float.left" || true
mv "$tmp/float.left" "$tmp/float"
shared=$(wc -l <"$tmp/shared")
echo "$target: $shared weak symbols shared between the consumer's object and the library"
while read -r _ sym _; do
  echo "  CLI11 validator (allowed): $(echo "$sym" | c++filt | cut -c1-120)"
done <"$tmp/allowed"
if [ -s "$tmp/float" ]; then
  echo "of which the consumer's copy computes with floats (so the library may run it with the consumer's flags):"
  while IFS=$'\t' read -r sym ops; do
    echo "  $(echo "$sym" | c++filt)"
    echo "    $(echo "$ops" | tr ' ' '\n' | sort -u | tr '\n' ' ')"
  done <"$tmp/float"
  exit 1
fi
echo "none of them does float arithmetic in the consumer's copy"
