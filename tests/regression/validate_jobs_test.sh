#!/usr/bin/env bash
# make validate-jobs, then make validate RESUME=1 (report/report.mk, target
# jobs; docs/sweeps.md), with two stand-in drivers around a real `sedrans
# run`: validate_lister lists one tiny transport run (--list-runs), as the
# sweep drivers do, and reuses it under --reuse-runs; validate_whole makes no
# separate runs (exit 3 under --list-runs) and becomes one job running the
# whole driver through make. The job files run with GNU parallel and,
# after a reset, under the stand-in sbatch (tests/slurm_standin); either way
# the report is then rendered without rerunning anything, and listing again
# finds nothing left to run. Last, the real drivers of this build list the
# full tier (nothing runs): every run a `sedrans run` into its driver's folder.
# usage: validate_jobs_test.sh SOURCE_DIR BUILD_DIR
set -u
src=${1:?source dir}; build=${2:?build dir}
command -v parallel > /dev/null || { echo "GNU parallel is not installed (Debian package parallel; make deps)"; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; pass=0
check() { if eval "$2"; then pass=$((pass+1)); else echo "FAIL: $1"; fail=$((fail+1)); fi; }
B="$tmp/b"; R="$B/report"; J="$R/jobs"
mkdir -p "$B/validation"
ln -s "$(cd "$build" && pwd)/validation/job_files" "$B/validation/job_files"
export FAKE_SEDRANS="$(cd "$build" && pwd)/sedrans" FAKE_SCENE="$src/validation/scenes/transport_water.toml"
export FAKE_LOG="$tmp/driver_runs.log"
: > "$FAKE_LOG"

cat > "$B/validation/validate_lister" <<'SH'
#!/usr/bin/env bash
# stand-in sweep driver: one run, runs/a, of a 150-grain water box
out="" list="" reuse=""
while [ $# -gt 0 ]; do
  case $1 in --out) out=$2; shift ;; --list-runs) list=$2; shift ;; --reuse-runs) reuse=1 ;; esac; shift
done
run="$(cd "$out" && pwd)/runs/a"
cmd="'$FAKE_SEDRANS' run '$FAKE_SCENE' --out '$run' --quiet --set grains.count=150 --set grains.length=20 --set grains.relax_time=100 --set transport.duration=10 --set coupling.layer_height=10"
done_run() { grep -q '"complete": true' "$run/summary.json" 2> /dev/null; }
if [ -n "$list" ]; then
  : > "$list"; done_run || echo "$cmd" >> "$list"; exit 0
fi
if [ -n "$reuse" ] && done_run; then echo "lister reused runs/a" >> "$FAKE_LOG"
else echo "lister ran runs/a" >> "$FAKE_LOG"; eval "$cmd" || exit 3; fi
q=$(sed -n 's/^  "q_sat": \(.*\),$/\1/p' "$run/summary.json")
printf 'driver\tclaim\tmetric\tvalue\terror_bar\treference\treference_source\tpaper_value\trel_error\ttolerance\tverdict\trun_time_s\tnote\n' > "$out/results.tsv"
printf 'lister\tthe run has a flux\tq_sat\t%s\t\t\t\t\t\t\tINFO\t0\t\n' "$q" >> "$out/results.tsv"
: > "$out/figures.tsv"
SH
cat > "$B/validation/validate_whole" <<'SH'
#!/usr/bin/env bash
# stand-in driver that makes no separate `sedrans run`s
for a in "$@"; do [ "$a" = --list-runs ] && exit 3; done
out=""; while [ $# -gt 0 ]; do [ "$1" = --out ] && out=$2; shift; done
echo "whole ran" >> "$FAKE_LOG"
printf 'driver\tclaim\tmetric\tvalue\terror_bar\treference\treference_source\tpaper_value\trel_error\ttolerance\tverdict\trun_time_s\tnote\n' > "$out/results.tsv"
: > "$out/figures.tsv"
SH
chmod +x "$B/validation/validate_lister" "$B/validation/validate_whole"
mk() { make -s -C "$src" -f report/report.mk BUILD="$B" TIER=quick "$@"; }
count() { grep -c "$1" "$FAKE_LOG"; }

for way in parallel slurm; do
  rm -rf "$R"; : > "$FAKE_LOG"
  mk jobs > "$tmp/jobs.out" 2>&1; rc=$?
  check "$way: make validate-jobs (report.mk jobs) exits 0" "[ $rc = 0 ]"
  check "$way: two jobs: the listed run and the whole driver" "[ \$(wc -l < $J/commands.txt) = 2 ]"
  check "$way: the whole driver's job runs it through make with RESUME=1" "grep -q 'report.mk .*TIER=quick RESUME=1 run-whole' $J/commands.txt"
  check "$way: the listed run writes into the folder its driver reads" "grep -q -- \"--out '$R/lister/runs/a'\" $J/commands.txt"
  check "$way: listing ran nothing" "[ ! -s $FAKE_LOG ] && [ ! -e $R/lister/runs/a ]"
  if [ $way = parallel ]; then
    "$J/run_parallel.sh" -j 2 > "$tmp/run.out" 2>&1; rc=$?
    check "parallel: run_parallel.sh exits 0" "[ $rc = 0 ]"
  else
    (cd "$tmp" && PATH="$src/tests/slurm_standin:$PATH" sbatch "$J/slurm.sbatch") > "$tmp/run.out" 2>&1; rc=$?
    check "slurm: sbatch slurm.sbatch (stand-in) exits 0" "[ $rc = 0 ]"
    check "slurm: a log per task" "[ \$(ls $J/slurm/*.out | wc -l) = 2 ]"
  fi
  check "$way: the listed run is complete" "grep -q '\"complete\": true' $R/lister/runs/a/summary.json"
  check "$way: the whole driver ran once and finished (exit_code 0, tier quick)" \
    "[ \$(count 'whole ran') = 1 ] && [ \"\$(cat $R/whole/exit_code)\" = 0 ] && [ \"\$(cat $R/whole/tier)\" = quick ]"
  check "$way: the sweep driver itself did not run yet" "[ \$(count lister) = 0 ]"
  mk jobs > "$tmp/jobs2.out" 2>&1
  check "$way: listing again finds nothing left to run" "[ ! -s $J/commands.txt ] && grep -q 'every run of the quick tier is complete' $tmp/jobs2.out"
  check "$way: ... and keeps the finished driver" "grep -q 'whole: finished in the quick tier, kept' $tmp/jobs2.out"
  t_run=$(stat -c %y "$R/lister/runs/a/summary.json")
  mk RESUME=1 report > "$tmp/report.out" 2>&1
  check "$way: make validate RESUME=1 renders the report" "[ -s $R/index.html ] && grep -q 'the run has a flux' $R/results.tsv"
  check "$way: ... reusing the run (not run again)" \
    "[ \$(count 'lister reused') = 1 ] && [ \$(count 'lister ran') = 0 ] && [ \"\$(stat -c %y $R/lister/runs/a/summary.json)\" = '$t_run' ]"
  check "$way: ... and keeping the whole driver" "[ \$(count 'whole ran') = 1 ] && grep -q 'whole kept' $tmp/report.out"
done

# the real drivers of this build list the full tier; nothing runs
real="$tmp/real"
total=0
for d in transport_water transport_air density_sweep work_precision_transport; do
  "$build/validation/validate_$d" --out "$real/$d" --tier full --list-runs "$real/$d.runs" > "$real.$d.log" 2>&1; rc=$?
  n=$(wc -l < "$real/$d.runs" 2> /dev/null || echo 0)
  total=$((total + n))
  check "validate_$d --list-runs (full tier) exits 0 and lists runs ($n)" "[ $rc = 0 ] && [ $n -gt 0 ]"
  check "validate_$d: every line is a sedrans run into its own folder" \
    "[ \$(grep -c \"^'$FAKE_SEDRANS' run '.*' --out '$real/$d/runs[^']*/[^']*' --quiet\" $real/$d.runs) = $n ] && [ \$(grep -o -- \"--out '[^']*'\" $real/$d.runs | sort -u | wc -l) = $n ]"
  check "validate_$d: listing writes no results" "[ ! -e $real/$d/results.tsv ] && [ ! -e $real/$d/runs ]"
done
check "the full tier lists 85 runs (8 water, 8 air, 30 density sweep, 39 work-precision)" "[ $total = 85 ]"
# saturation: the step run (transport.theta_step) and the three L_sat cases are sedrans runs too
d=saturation
"$build/validation/validate_$d" --out "$real/$d" --tier full --list-runs "$real/$d.runs" > "$real.$d.log" 2>&1; rc=$?
n=$(wc -l < "$real/$d.runs" 2> /dev/null || echo 0)
check "validate_saturation --list-runs (full tier) exits 0 and lists its 4 runs (the step run, 3 L_sat cases) ($n)" "[ $rc = 0 ] && [ $n = 4 ]"
check "validate_saturation: every line is a sedrans run into its own folder" \
  "[ \$(grep -c \"^'$FAKE_SEDRANS' run '.*' --out '$real/$d/runs[^']*/[^']*' --quiet\" $real/$d.runs) = $n ] && [ \$(grep -o -- \"--out '[^']*'\" $real/$d.runs | sort -u | wc -l) = $n ]"
check "validate_saturation: listing writes no results" "[ ! -e $real/$d/results.tsv ] && [ ! -e $real/$d/runs ]"

echo "$pass passed, $fail failed"
[ $fail = 0 ]
