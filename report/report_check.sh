#!/usr/bin/env bash
# make report-check: open the report in headless Chromium, save screenshots,
# and fail on a missing image or a broken local link.
set -euo pipefail
R=$(cd "${1:?report folder}" && pwd)
page="$R/index.html"
[ -f "$page" ] || { echo "report-check: $page does not exist (run make validate)"; exit 1; }
chrome=$(command -v chromium || command -v chromium-browser || true)
[ -n "$chrome" ] || { echo "report-check: chromium not found (sudo apt-get install -y chromium)"; exit 1; }

bad=0
# every local src= and href= target must exist
while IFS= read -r ref; do
  case "$ref" in http*|\#*|mailto:*) continue;; esac
  target="$R/${ref%%#*}"
  if [ ! -e "$target" ]; then echo "broken link or missing image: $ref"; bad=$((bad+1)); fi
done < <(grep -oE "(src|href)=['\"][^'\"]+['\"]" "$page" | sed -E "s/^(src|href)=['\"]//; s/['\"]$//" | sort -u)
# every image must be a readable PNG/SVG of non-zero size
while IFS= read -r img; do
  f="$R/$img"
  [ -s "$f" ] || { echo "empty image: $img"; bad=$((bad+1)); continue; }
  case "$img" in *.png) head -c 8 "$f" | od -An -tx1 | grep -q "89 50 4e 47" || { echo "not a PNG: $img"; bad=$((bad+1)); };; esac
done < <(grep -oE "src='[^']+'" "$page" | sed -E "s/^src='//; s/'$//" | sort -u)

flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
       --disable-component-update --disable-sync --hide-scrollbars)
profile=$(mktemp -d)
shots="$R/screenshots"; mkdir -p "$shots"
"$chrome" "${flags[@]}" --user-data-dir="$profile" --window-size=1300,1800 --screenshot="$shots/top.png" "file://$page" >/dev/null 2>&1 || true
"$chrome" "${flags[@]}" --user-data-dir="$profile" --window-size=1300,9000 --screenshot="$shots/full.png" "file://$page" >/dev/null 2>&1 || true
dom=$("$chrome" "${flags[@]}" --user-data-dir="$profile" --dump-dom "file://$page" 2>/dev/null || true)
rm -rf "$profile"
[ -s "$shots/top.png" ] || { echo "chromium did not render the page"; bad=$((bad+1)); }
nimg_dom=$(grep -o "<img" <<<"$dom" | wc -l)
nimg_src=$(grep -o "<img" "$page" | wc -l)
[ "$nimg_dom" = "$nimg_src" ] || { echo "chromium saw $nimg_dom images, the page has $nimg_src"; bad=$((bad+1)); }
echo "report-check: $nimg_src images, screenshots in $shots, $bad problem(s)"
[ "$bad" -eq 0 ]
