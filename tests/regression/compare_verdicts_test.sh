#!/usr/bin/env bash
# report/compare_verdicts.sh names a claim whose verdict flips between two
# runs (PASS against FAIL: CONTRADICTS) and exits 1; a change to or from
# UNRESOLVED is named apart and exits 0, as do identical verdicts (values may
# differ); ONLY restricts the comparison to some drivers.
# usage: compare_verdicts_test.sh SOURCE_DIR
set -euo pipefail
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
hdr=$'driver\tclaim\tmetric\tvalue\terror_bar\treference\treference_source\tpaper_value\trel_error\ttolerance\tverdict\trun_time_s\tnote\tmargin_se\texplanation'
row() { printf '%s\t%s\tm\t%s\t0.1\t1\tsrc\t1\t0\t1\t%s\t1\t\t%s\t\n' "$1" "$2" "$3" "$4" "$5"; }
{ echo "$hdr"; row d "claim one" 1.0 PASS 2.0; row d "claim two" 1.1 PASS 0.4; row e "claim three" 3 INFO ""; } > "$tmp/a.tsv"
{ echo "$hdr"; row d "claim one" 1.02 PASS 1.8; row d "claim two" 1.3 FAIL -0.3; row e "claim three" 4 INFO ""; } > "$tmp/b.tsv"
{ echo "$hdr"; row d "claim one" 1.05 PASS 1.5; row d "claim two" 1.15 PASS 0.2; row e "claim three" 2 INFO ""; } > "$tmp/c.tsv"
{ echo "$hdr"; row d "claim one" 1.05 PASS 1.5; row d "claim two" 1.2 UNRESOLVED 0.6; row e "claim three" 2 INFO ""; } > "$tmp/u.tsv"
fails=0
if bash "$src/report/compare_verdicts.sh" "$tmp/a.tsv" "$tmp/b.tsv" gcc clang > "$tmp/log"; then
  echo "FAIL: a flipped verdict was not reported"; fails=$((fails + 1))
else
  grep -q "^CONTRADICTS d: claim two: gcc PASS (value 1.1, margin 0.4) vs clang FAIL (value 1.3, margin -0.3)$" "$tmp/log" &&
    echo "ok: the flipped claim is named with both values and margins" ||
    { echo "FAIL: unexpected report:"; cat "$tmp/log"; fails=$((fails + 1)); }
  grep -q "^verdicts: 2 claims agree, 1 contradict, 0 change to or from UNRESOLVED, 0 change otherwise between gcc and clang$" "$tmp/log" && echo "ok: counts" ||
    { echo "FAIL: counts:"; cat "$tmp/log"; fails=$((fails + 1)); }
fi
if bash "$src/report/compare_verdicts.sh" "$tmp/a.tsv" "$tmp/c.tsv" > "$tmp/log2"; then echo "ok: same verdicts, other values: exit 0"
else echo "FAIL: identical verdicts reported as different:"; cat "$tmp/log2"; fails=$((fails + 1)); fi
if bash "$src/report/compare_verdicts.sh" "$tmp/a.tsv" "$tmp/u.tsv" clang seed2 > "$tmp/log3"; then
  grep -q "^UNRESOLVED d: claim two: clang PASS (value 1.1, margin 0.4) vs seed2 UNRESOLVED (value 1.2, margin 0.6)$" "$tmp/log3" &&
    grep -q "1 change to or from UNRESOLVED" "$tmp/log3" && echo "ok: a change to UNRESOLVED is named apart, not fatal" ||
    { echo "FAIL: unexpected report:"; cat "$tmp/log3"; fails=$((fails + 1)); }
else echo "FAIL: a change to UNRESOLVED was taken for a contradiction:"; cat "$tmp/log3"; fails=$((fails + 1)); fi
if ONLY="e" bash "$src/report/compare_verdicts.sh" "$tmp/a.tsv" "$tmp/b.tsv" > "$tmp/log4"; then
  grep -q "^verdicts: 1 claims agree, 0 contradict" "$tmp/log4" && echo "ok: ONLY compares the named drivers only" ||
    { echo "FAIL: ONLY: $(cat "$tmp/log4")"; fails=$((fails + 1)); }
else echo "FAIL: ONLY=e still compared driver d: $(cat "$tmp/log4")"; fails=$((fails + 1)); fi
[ "$fails" -eq 0 ]
