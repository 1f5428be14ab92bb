#!/usr/bin/env bash
# make validate RESUME=1 at the level of whole drivers (report/report.mk):
# a driver that ended with exit 0 or 1 (claims passed / some failed) in the
# same tier is kept; one that crashed or was killed (exit >= 2), ran in
# another tier or never finished runs again. A fake driver counts its runs.
# Also what report/tier_status.sh (make validate-status) says of it, and the
# round trip through the repository (report/tier_save.sh, tier_restore.sh:
# make validate-save, then a fresh clone's make validate TIER=full RESUME=1).
# usage: resume_make_test.sh SOURCE_DIR
set -euo pipefail
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/validation"
cat > "$tmp/validation/validate_fake" <<'SH'
#!/bin/sh
echo run >> "$FAKE_COUNT"
exit "${FAKE_RC:-0}"
SH
chmod +x "$tmp/validation/validate_fake"
export FAKE_COUNT="$tmp/count"
: > "$FAKE_COUNT"
fails=0
step() {  # step TIER EXPECTED_RUNS WHAT
  make -s -C "$src" -f report/report.mk BUILD="$tmp" TIER="$1" RESUME=1 run-fake > "$tmp/make.log" 2>&1 || true
  local n
  n=$(wc -l < "$FAKE_COUNT")
  if [ "$n" -ne "$2" ]; then
    echo "FAIL: $3: the driver has run $n times, expected $2"; sed 's/^/  make: /' "$tmp/make.log"; fails=$((fails + 1))
  else
    echo "ok: $3 ($(head -1 "$tmp/make.log"))"
  fi
}
FAKE_RC=0 step quick 1 "first run"
step quick 1 "finished (exit 0) in the same tier: kept"
echo 1 > "$tmp/report/fake/exit_code"
step quick 1 "finished with failing claims (exit 1): kept"
echo 143 > "$tmp/report/fake/exit_code"
step quick 2 "killed (exit 143): run again"
FAKE_RC=3 step full 3 "another tier: run again"
step full 4 "crashed (exit 3, a stated numerical failure of the driver): run again"
rm -f "$tmp/report/fake/exit_code"
FAKE_RC=0 step full 5 "stopped before it ended (no exit_code): run again"
step full 5 "then kept"
# make validate-status reads the same files
status=$(bash "$src/report/tier_status.sh" "$tmp/report" "$tmp/validation")
if echo "$status" | grep -Eq '^fake +full +finished, all claims pass'; then
  echo "ok: tier_status.sh reports the driver as finished"
else
  echo "FAIL: tier_status.sh:"; echo "$status"; fails=$((fails + 1))
fi
echo 143 > "$tmp/report/fake/exit_code"
if bash "$src/report/tier_status.sh" "$tmp/report" | grep -Eq '^fake +full +ended with exit 143: runs again'; then
  echo "ok: tier_status.sh reports a killed driver as to run again"
else
  echo "FAIL: tier_status.sh on a killed driver"; fails=$((fails + 1))
fi
echo 0 > "$tmp/report/fake/exit_code"
check() {  # check CONDITION WHAT
  if eval "$1"; then echo "ok: $2"; else echo "FAIL: $2"; fails=$((fails + 1)); fi
}
# the finished driver has a figure; an unfinished sweep driver has a complete
# run, a run that holds only a checkpoint, and a kept part
R="$tmp/report"
printf "set terminal dumb\nset output 'fig.png'\nplot x\n" > "$R/fake/fig.gp"
echo image > "$R/fake/fig.png"; echo log > "$R/fake/gnuplot.log"; echo 1 2 > "$R/fake/fig.dat"
mkdir -p "$R/fake/runs/r1" "$R/fake/runs/r2"; echo "plot 'runs/r1/used.dat'" >> "$R/fake/fig.gp"
for f in used.dat other_profile.dat summary.json exchange.dat; do echo x > "$R/fake/runs/r1/$f"; done
for f in unused.dat summary.json; do echo x > "$R/fake/runs/r2/$f"; done
mkdir -p "$R/fake/runs/p1"; echo k > "$R/fake/runs/p1/key"; echo raw > "$R/fake/runs/p1/steps.dat"; echo q > "$R/fake/runs/p1/profile.dat"
mkdir -p "$R/sweep/runs/a" "$R/sweep/runs/b" "$R/sweep/runs/part"
echo started > "$R/sweep/log.txt"
printf '{\n  "complete": true,\n  "q_sat": 0.5\n}\n' > "$R/sweep/runs/a/summary.json"
echo scene > "$R/sweep/runs/a/scene.resolved.toml"; echo ts > "$R/sweep/runs/a/timeseries.dat"
echo bin > "$R/sweep/runs/a/checkpoint.bin"; echo prof > "$R/sweep/runs/a/fluid_profile.dat"
printf '{\n  "complete": false\n}\n' > "$R/sweep/runs/b/summary.json"; echo bin > "$R/sweep/runs/b/checkpoint.bin"
echo k > "$R/sweep/runs/part/key"; echo raw > "$R/sweep/runs/part/steps.dat"; echo q > "$R/sweep/runs/part/profile.dat"
echo ex > "$R/sweep/runs/a/exchange.dat"
S="$tmp/store/report"
# stored by an earlier save, while the driver was unfinished: a complete run its figure does not read
mkdir -p "$S/fake/runs/r0" "$S/fake/runs/r2"
echo old > "$S/fake/runs/r0/fluid_profile.dat"; echo old > "$S/fake/runs/r2/unused.dat"
(cd "$src" && bash report/tier_save.sh "$R" "$S" full) > "$tmp/save.log" 2>&1 || { echo "FAIL: tier_save.sh"; cat "$tmp/save.log"; fails=$((fails + 1)); }
check '[ -f "$S/fake/fig.gp" ] && [ -f "$S/fake/fig.dat" ] && [ -f "$S/fake/exit_code" ]' "save: a finished driver is kept whole"
check '[ ! -e "$S/fake/fig.png" ] && [ ! -e "$S/fake/gnuplot.log" ]' "save: without its images and gnuplot log"
check '[ -f "$S/fake/runs/r1/used.dat" ] && [ -f "$S/fake/runs/r1/other_profile.dat" ] && [ -f "$S/fake/runs/r1/summary.json" ]' \
  "save: of a finished driver's runs that its figures read, the tables and the summary"
check '[ ! -e "$S/fake/runs/r1/exchange.dat" ]' "save: without the exchange table"
check '[ -f "$S/fake/runs/r2/summary.json" ] && [ ! -e "$S/fake/runs/r2/unused.dat" ]' \
  "save: of a finished driver's other runs, the summary only"
check '[ ! -e "$S/fake/runs/r0" ] && [ ! -e "$S/fake/runs/r2/unused.dat" ]' \
  "save: a finished driver's stored files it no longer needs are pruned (and empty folders with them)"
check 'grep -q "2 stale files" "$tmp/save.log"' "save: it says how many it pruned"
check '[ -f "$S/fake/runs/p1/profile.dat" ] && [ -f "$S/fake/runs/p1/key" ] && [ ! -e "$S/fake/runs/p1/steps.dat" ]' \
  "save: a finished driver's kept part is kept, without its time series"
check '[ -f "$S/sweep/runs/a/summary.json" ] && [ -f "$S/sweep/runs/a/fluid_profile.dat" ]' "save: a complete run of an unfinished driver is kept"
check '[ ! -e "$S/sweep/runs/a/checkpoint.bin" ] && [ ! -e "$S/sweep/runs/a/timeseries.dat" ] && [ ! -e "$S/sweep/runs/a/exchange.dat" ]' \
  "save: without checkpoint, time series and exchange table"
check '[ ! -e "$S/sweep/runs/b" ] && [ ! -e "$S/sweep/log.txt" ]' "save: a run that is not complete, and the unfinished driver's own files, are not"
check '[ -f "$S/sweep/runs/part/profile.dat" ] && [ ! -e "$S/sweep/runs/part/steps.dat" ]' "save: a kept part (key file) is kept, without its time series"
head=$(git -C "$src" rev-parse --short HEAD 2>/dev/null || echo unknown)
check '[ "$(tail -n +2 "$tmp/store/RUNS.tsv" | cut -f1 | tr "\n" " ")" = "fake/runs/p1 fake/runs/r1 fake/runs/r2 sweep/runs/a sweep/runs/part " ]' \
  "save: RUNS.tsv lists every stored run and part"
check '[ "$(awk -F"\t" "NR > 1 { print \$5 }" "$tmp/store/RUNS.tsv" | sort -u)" = "$head" ]' "save: RUNS.tsv names the commit that saved them"
# a second save: an unchanged run keeps the commit of its line
sed -i 's|^\(sweep/runs/a\t.*\t\)[^\t]*$|\1abc1234|' "$tmp/store/RUNS.tsv"
(cd "$src" && bash report/tier_save.sh "$R" "$S" full) > "$tmp/save.log" 2>&1
check 'grep -q "^sweep/runs/a	run	true		abc1234$" "$tmp/store/RUNS.tsv"' "save again: an unchanged run keeps its commit"
# a fresh machine: the report folder is gone; restore, then make keeps the
# driver and renders its figure again; a file already there is not overwritten
rm -rf "$R"
mkdir -p "$R/sweep/runs/a"; echo newer > "$R/sweep/runs/a/fluid_profile.dat"
bash "$src/report/tier_restore.sh" "$S" "$R" > /dev/null
check '[ -f "$R/fake/exit_code" ] && [ -f "$R/sweep/runs/part/profile.dat" ]' "restore: the stored state is back"
check '[ "$(cat "$R/sweep/runs/a/fluid_profile.dat")" = newer ]' "restore: a file already in the report folder is not overwritten"
check 'bash "$src/report/tier_status.sh" "$R" "$tmp/validation" | grep -Eq "^sweep +- +restored, not run here yet +1 complete, 0 to resume"' \
  "status: an unfinished driver restored with its complete runs is named, with its runs"
step full 5 "restored finished driver: kept, not run again"
if command -v gnuplot > /dev/null; then
  check 'grep -q "+---" "$R/fake/fig.png" 2>/dev/null' "restored finished driver: its figure rendered again"
else
  echo "skipped: restored finished driver's figure rendered again (gnuplot is not installed; make validate installs it)"
fi
[ "$fails" -eq 0 ] || exit 1
