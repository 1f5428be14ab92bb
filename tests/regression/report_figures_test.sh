#!/usr/bin/env bash
# The report's "Figures of the paper" table (report/build_report.sh with
# report/paper_figures.tsv): on a fake report folder, each paper figure gets
# the verdict counts of the claims that name it (figQ not counted for figQZ)
# or match its row's pattern, a figure whose image is absent is marked
# missing, and a figure without claims reads "figure only".
# usage: report_figures_test.sh SOURCE_DIR
set -euo pipefail
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
R="$tmp/report"
hdr=$'driver\tclaim\tmetric\tvalue\terror_bar\treference\treference_source\tpaper_value\trel_error\ttolerance\tverdict\trun_time_s\tnote'
row() { printf '%s\t%s\tm\t1\t0\t1\tsrc\t1\t0\t1\t%s\t1\t\n' "$1" "$2" "$3"; }
mkdir -p "$R/transport_water" "$R/figUwall"
{ echo "$hdr"
  row transport_water "flux against the model (figQ a)" PASS
  row transport_water "transport-layer thickness at the lowest Theta (figQZ a inset)" FAIL
  row transport_water "coupling consistency: tau_f + tau_p with tau_p from the column's own feedback" PASS
} > "$R/transport_water/results.tsv"
{ echo "$hdr"
  row figUwall "roughness of eq:l" PASS
  row figUwall "roughness of van Driest" PASS
  row figUwall "log-law intercept" INFO
} > "$R/figUwall/results.tsv"
for d in transport_water figUwall; do echo 1 > "$R/$d/exit_code"; echo 1 > "$R/$d/wall_s"; : > "$R/$d/log.txt"; done
for s in figQ_water figQZ_water fig_hydro; do echo png > "$R/transport_water/$s.png"; done
echo png > "$R/figUwall/figUwall.png"; echo png > "$R/figUwall/figUwall_mixing_length.png"
(cd "$src" && bash report/build_report.sh "$R" quick) > "$tmp/log" 2>&1 || true  # exits 1: a claim fails
fails=0
# one line per table row: label|links...|counts|verdict
table=$(sed -n "/id='paper_figures'/,/id='summary'/p" "$R/index.html" | grep "^<tr class='" |
  sed -e "s|</td><td[^>]*>|@|g" -e 's|<[^>]*>||g' | awk -F'@' '{ sub(/ +$/, "", $3); print $1 "|" $3 "|" $4 "|" $5 }')
check() {  # check LABEL EXPECTED_SUFFIX WHAT
  local line
  line=$(printf '%s\n' "$table" | grep "^$1|" || true)
  if [[ "$line" == *"$2" ]]; then echo "ok: $3"; else echo "FAIL: $3: got '$line', expected '...$2'"; fails=$((fails + 1)); fi
}
check figQ "|1 / 0 / 0 / 0|pass" "figQ counts its own claim, not figQZ's"
check figQZ "|0 / 1 / 0 / 0|fails (1)" "figQZ: a failing claim fails the figure"
check fig_hydro "fig_hydro|1 / 0 / 0 / 0|pass" "fig_hydro: a claim matched by the row's pattern"
check figUwall "figUwall figUwall_mixing_length|2 / 0 / 0 / 1|pass" "figUwall: every row of its driver"
check figLS "figLS (missing)|0 / 0 / 0 / 0|figure only" "figLS: no image and no claim"
if printf '%s\n' "$table" | grep -q "^figQ|.*figQ_air (missing)"; then echo "ok: an absent image is marked missing"; else echo "FAIL: figQ_air not marked missing"; fails=$((fails + 1)); fi
n=$(printf '%s\n' "$table" | wc -l)
m=$(grep -cv '^#' "$src/report/paper_figures.tsv")
if [ "$n" -eq "$m" ]; then echo "ok: one row per figure of report/paper_figures.tsv ($n)"; else echo "FAIL: $n rows, $m figures listed"; fails=$((fails + 1)); fi
if grep -q "report figures of the paper are missing" "$R/index.html"; then echo "ok: the missing figures are counted above the table"; else echo "FAIL: no missing-figure warning"; fails=$((fails + 1)); fi
[ "$fails" -eq 0 ] || exit 1
