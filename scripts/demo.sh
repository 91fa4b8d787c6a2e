#!/usr/bin/env bash
# make demo: the default tree in the three styles, side by side: demo/blobs.png,
# demo/regions.png and demo/photo.png, and demo/index.html showing them in a
# row with the command that made each. Only the program is built (make demo
# does that first), so a new machine sees a picture in a minute or two.
set -euo pipefail
cd "$(dirname "$0")/.."
CANOPY=${CANOPY:-build/canopy}
out=demo
mkdir -p "$out"
cells=""
for style in blobs regions photo; do  # the painterly ones first: what Canopy is for
  cmd="canopy render --style $style --size 512x512 -o $out/$style.png"
  "$CANOPY" render --style "$style" --size 512x512 -o "$out/$style.png"
  cells="$cells<figure><img src=\"$style.png\" width=\"512\" height=\"512\" alt=\"$style\"><figcaption><b>$style</b><br><code>$cmd</code></figcaption></figure>"
done
cat >"$out/index.html" <<HTML
<!doctype html>
<meta charset="utf-8">
<title>Canopy: the default tree in three styles</title>
<style>body{font-family:sans-serif;margin:2em}main{display:flex;gap:1em;flex-wrap:wrap}figure{margin:0}code{font-size:11px}</style>
<h1>The default tree, three ways</h1>
<p>Dudley &amp; Grimm's blobs, Akagi et al.'s colour regions and the photoreal render, from the same tree and camera.
Every paper figure: <code>canopy gallery DIR</code>.</p>
<main>$cells</main>
HTML
echo "demo: wrote $out/blobs.png, $out/regions.png, $out/photo.png and $out/index.html (open it to see them side by side)"
