#!/usr/bin/env bash
# make test-gallery-page (part of make test): renders `canopy gallery` into a
# temporary folder, opens its index.html in headless Chromium (Debian's
# chromium, installed by scripts/setup.sh) and fails when any image on the
# page does not load (a missing, truncated or undecodable file). Leaves a
# screenshot of the page in $BUILD/gallery-page.png, to look at.
#
#   BUILD=build scripts/test-gallery-page.sh
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD:-build}
canopy=$build/canopy
[ -x "$canopy" ] || { echo "test-gallery-page: $canopy is not built (make build)" >&2; exit 2; }
command -v chromium >/dev/null || { echo "test-gallery-page: chromium is not installed (make setup)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
dir=$tmp/gallery
"$canopy" gallery "$dir" --threads "${JOBS:-2}" >"$tmp/gallery.log" 2>&1 ||
  { tail -20 "$tmp/gallery.log"; echo "test-gallery-page: canopy gallery failed" >&2; exit 1; }

# A page beside index.html that loads it in a frame and reports, once every
# image has loaded or failed, how many there are and which are broken
# (file:// pages may read each other with --allow-file-access-from-files).
cat >"$dir/check_images.html" <<'HTML'
<!doctype html><html><head><title>check</title></head><body><pre id="out">pending</pre>
<iframe id="f" src="index.html" style="width:1400px;height:900px"></iframe>
<script>
const f = document.getElementById('f');
f.onload = () => {
  const imgs = Array.from(f.contentDocument.images);
  Promise.all(imgs.map(i => i.complete ? Promise.resolve()
                                       : new Promise(r => { i.onload = r; i.onerror = r; })))
    .then(() => {
      const broken = imgs.filter(i => !(i.naturalWidth > 0 && i.naturalHeight > 0))
                         .map(i => i.getAttribute('src'));
      document.getElementById('out').textContent = 'RESULT images ' + imgs.length + ' broken ' +
          broken.length + (broken.length ? ': ' + broken.join(' ') : '');
    });
};
</script></body></html>
HTML
flags=(--headless --no-sandbox --disable-gpu --hide-scrollbars --allow-file-access-from-files)
result=$(chromium "${flags[@]}" --virtual-time-budget=30000 --dump-dom "file://$dir/check_images.html" \
           2>"$tmp/chromium.log" | grep -o 'RESULT images [0-9]* broken [^<]*' || true)
chromium "${flags[@]}" --window-size=1400,3000 --screenshot="$build/gallery-page.png" "file://$dir/index.html" \
  >/dev/null 2>>"$tmp/chromium.log" || true
files=$(find "$dir" -name '*.png' -o -name '*.gif' | wc -l)
if [ -z "$result" ]; then
  tail -20 "$tmp/chromium.log"
  echo "test-gallery-page: the page did not report (chromium failed or timed out)" >&2
  exit 1
fi
echo "test-gallery-page: $result ($files image files written; screenshot $build/gallery-page.png)"
case $result in
  *" broken 0"*) ;;
  *) exit 1 ;;
esac
# Every figure the gallery wrote is on the page (the paintings its commands
# read, landscape*.png, are inputs, not figures), and the page shows some.
count=${result#RESULT images }
count=${count%% *}
figures=$(find "$dir" -name '*.png' ! -name 'landscape*' | wc -l)
[ "$count" -eq "$figures" ] && [ "$count" -ge 50 ] ||
  { echo "test-gallery-page: $count images on the page for $figures figure files" >&2; exit 1; }
