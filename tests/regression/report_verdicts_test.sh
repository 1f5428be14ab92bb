#!/usr/bin/env bash
# report/build_report.sh and the verdicts: a DIFFERS row (a disagreement the
# report explains) is listed with its explanation and does not fail the
# report; an UNRESOLVED row (within one error bar of its bound) is counted
# and listed with its margin and does not fail it either; a FAIL row does
# (exit 1). The margin column is shown, "exact" for a row without error bar.
# usage: report_verdicts_test.sh SOURCE_DIR
set -euo pipefail
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
R="$tmp/report"
hdr=$'driver\tclaim\tmetric\tvalue\terror_bar\treference\treference_source\tpaper_value\trel_error\ttolerance\tverdict\trun_time_s\tnote\tmargin_se\texplanation'
row() { printf '%s\t%s\tm\t1\t0.1\t1\tsrc\t1\t0\t1\t%s\t1\t\t%s\t%s\n' "$1" "$2" "$3" "$4" "$5"; }
mkdir -p "$R/d"
echo 0 > "$R/d/exit_code"; echo 1 > "$R/d/wall_s"; : > "$R/d/log.txt"
{ echo "$hdr"
  row d "a passing claim" PASS 2.5 ""
  row d "an explained claim" DIFFERS -3 "inconsistent paper number; evidence: paper_open"
  row d "a borderline claim" UNRESOLVED -0.43 ""
  row d "an exact claim" PASS "" ""
} > "$R/d/results.tsv"
fails=0
if (cd "$src" && bash report/build_report.sh "$R" quick) > "$tmp/log" 2>&1; then echo "ok: DIFFERS does not fail the report"
else echo "FAIL: the report failed on a DIFFERS row: $(cat "$tmp/log")"; fails=$((fails + 1)); fi
grep -q "1 differ (explained)" "$tmp/log" && echo "ok: DIFFERS counted" || { echo "FAIL: DIFFERS not counted: $(cat "$tmp/log")"; fails=$((fails + 1)); }
sed -n "/id='explained'/,/<\/table>/p" "$R/index.html" | grep -q "inconsistent paper number; evidence: paper_open" &&
  echo "ok: the explanation is listed" || { echo "FAIL: explanation not in the report"; fails=$((fails + 1)); }
grep -q "<td class=num>+2.50</td>" "$R/index.html" && echo "ok: margin shown" || { echo "FAIL: margin not shown"; fails=$((fails + 1)); }
grep -q "1 unresolved" "$tmp/log" && echo "ok: UNRESOLVED counted" || { echo "FAIL: UNRESOLVED not counted: $(cat "$tmp/log")"; fails=$((fails + 1)); }
sed -n "/id='unresolved'/,/<\/table>/p" "$R/index.html" | grep -q "a borderline claim.*-0.43" &&
  echo "ok: the unresolved claim is listed with its margin" || { echo "FAIL: unresolved claim not listed"; fails=$((fails + 1)); }
sed -n "/id='summary'/,/<\/table>/p" "$R/index.html" | grep "an exact claim" | grep -q "<td class=num>exact</td>" &&
  echo "ok: a row without error bar reads exact" || { echo "FAIL: exact not shown"; fails=$((fails + 1)); }
row d "a failing claim" FAIL -1 "" >> "$R/d/results.tsv"
if (cd "$src" && bash report/build_report.sh "$R" quick) > "$tmp/log" 2>&1; then echo "FAIL: a FAIL row did not fail the report"; fails=$((fails + 1))
else echo "ok: a FAIL row fails the report"; fi
[ "$fails" -eq 0 ]
