#!/usr/bin/env bash
# sedrans sweep and sedrans collect end to end (docs/sweeps.md): a sweep's
# job files run with GNU parallel (run_parallel.sh, and parallel < commands.txt
# as docs/sweeps.md types it) and with the Slurm array script under a
# stand-in sbatch (tests/slurm_standin/sbatch: each array index run with
# SLURM_ARRAY_TASK_ID set); collect merges the runs' summaries into one
# table whose varied columns match what each run did. Bad sweeps are refused
# before anything is written. Scenes: smooth wall and settling (a second or
# less), a 150-grain transport box (10 sqrt(d/g), < 1 s a run).
# usage: sweep_test.sh SEDRANS_EXE SOURCE_DIR
set -u
exe=${1:?sedrans executable}; src=${2:?source dir}
exe="$(cd "$(dirname "$exe")" && pwd)/$(basename "$exe")"; src="$(cd "$src" && pwd)"
command -v parallel > /dev/null || { echo "GNU parallel is not installed (Debian package parallel; make deps)"; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; pass=0
check() { if eval "$2"; then pass=$((pass+1)); else echo "FAIL: $1"; fail=$((fail+1)); fi; }
# column NAME of results.tsv: its values, one per line
col() { awk -F'\t' -v k="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == k) c = i; next } c { print $c }' "$1"; }

# ---- 1. GNU parallel: a 2 x 2 smooth-wall sweep -----------------------------
sw="$src/validation/scenes/smooth_wall_van_driest.toml"
"$exe" sweep "$sw" --vary smooth_wall.R_vD=22,26 --vary smooth_wall.kappa=0.38,0.41 --out "$tmp/sw" > "$tmp/sweep.out"; rc=$?
check "sweep exits 0" "[ $rc = 0 ]"
check "one command line per run (2 x 2)" "[ \$(wc -l < $tmp/sw/commands.txt) = 4 ]"
check "each run writes into its own folder" "[ \$(grep -o -- \"--out '[^']*'\" $tmp/sw/commands.txt | sort -u | wc -l) = 4 ]"
check "runs.tsv lists the runs and the varied keys" "head -1 $tmp/sw/runs.tsv | grep -q 'smooth_wall.R_vD.smooth_wall.kappa' && [ \$(wc -l < $tmp/sw/runs.tsv) = 5 ]"
check "the Slurm script is an array of 4 tasks" "grep -q '^#SBATCH --array=1-4$' $tmp/sw/slurm.sbatch"
check "the Slurm script picks its line by SLURM_ARRAY_TASK_ID" "grep -q 'SLURM_ARRAY_TASK_ID' $tmp/sw/slurm.sbatch"
check "sweep says how to run it" "grep -q 'run_parallel.sh' $tmp/sweep.out && grep -q 'sbatch' $tmp/sweep.out"
check "sweep runs nothing" "[ ! -e $tmp/sw/runs ]"

"$tmp/sw/run_parallel.sh" -j 2 > "$tmp/par.log" 2>&1; rc=$?
check "run_parallel.sh exits 0" "[ $rc = 0 ]"
check "GNU parallel ran every run" "[ \$(ls $tmp/sw/runs/*/summary.json | wc -l) = 4 ]"
check "the joblog records 4 jobs with exit 0" "[ \$(awk 'NR > 1 && \$7 == 0' $tmp/sw/parallel.joblog | wc -l) = 4 ]"
t1=$(stat -c %y "$tmp/sw/runs/001_R_vD_22_kappa_0.38/summary.json")
sleep 1
"$tmp/sw/run_parallel.sh" -j 2 > /dev/null 2>&1
check "run_parallel.sh again skips the finished runs (--resume-failed)" \
  "[ \"\$(stat -c %y $tmp/sw/runs/001_R_vD_22_kappa_0.38/summary.json)\" = '$t1' ]"

"$exe" collect "$tmp/sw" 2> "$tmp/collect.err"; rc=$?
r="$tmp/sw/results.tsv"
check "collect exits 0" "[ $rc = 0 ]"
check "collect reports 4 complete runs" "grep -q '4 runs (4 complete)' $tmp/collect.err"
check "results.tsv: a header and a row per run" "[ \$(wc -l < $r) = 5 ]"
check "results.tsv has the varied keys, the status and the summary keys as columns" \
  "head -1 $r | tr '\t' '\n' | grep -qx smooth_wall.R_vD && head -1 $r | tr '\t' '\n' | grep -qx status && head -1 $r | tr '\t' '\n' | grep -qx log_intercept_B"
check "every run is complete" "[ \"\$(col $r status | sort -u)\" = complete ]"
# the varied value reached each run: B of the van Driest closure grows with R_vD
b22=$(awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "smooth_wall.R_vD") a = i; if ($i == "smooth_wall.kappa") k = i; if ($i == "log_intercept_B") b = i }; next }
                  $a == 22 && $k == 0.41 { print $b }' "$r")
b26=$(awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "smooth_wall.R_vD") a = i; if ($i == "smooth_wall.kappa") k = i; if ($i == "log_intercept_B") b = i }; next }
                  $a == 26 && $k == 0.41 { print $b }' "$r")
check "each run used its own values (B at R_vD = 26 above B at 22: $b26 > $b22)" "awk -v x='$b26' -v y='$b22' 'BEGIN { exit !(x + 0 > y + 0 && y != \"\") }'"
check "the resolved scene of a run holds its varied value" "grep -q '^R_vD = 26.0' $tmp/sw/runs/004_R_vD_26_kappa_0.41/scene.resolved.toml"

"$exe" collect "$tmp/sw" --columns log_intercept_B,no_such_key --out "$tmp/sel.tsv" 2> "$tmp/sel.err"
check "collect --columns keeps only the named keys, in order" \
  "[ \"\$(head -1 $tmp/sel.tsv)\" = \"\$(printf 'run\tdir\tsmooth_wall.R_vD\tsmooth_wall.kappa\tstatus\tlog_intercept_B\tno_such_key')\" ]"
check "collect --columns warns of a key no run has" "grep -q \"no run's summary has the key 'no_such_key'\" $tmp/sel.err"

# ---- 2. GNU parallel on the job file itself: a tiny transport sweep ----------
water="$src/validation/scenes/transport_water.toml"
"$exe" sweep "$water" --set grains.count=150 --set grains.length=20 --set grains.relax_time=100 \
  --set transport.duration=10 --set coupling.layer_height=10 --vary transport.theta=0.3,0.5 --out "$tmp/tr" > /dev/null; rc=$?
check "transport sweep exits 0" "[ $rc = 0 ]"
parallel -j 2 < "$tmp/tr/commands.txt" > "$tmp/tr.log" 2>&1; rc=$?
check "parallel < commands.txt exits 0" "[ $rc = 0 ]"
"$exe" collect "$tmp/tr" 2> /dev/null
check "transport runs complete, with q_sat and their own Theta" \
  "[ \"\$(col $tmp/tr/results.tsv status | sort -u)\" = complete ] && [ \"\$(col $tmp/tr/results.tsv theta | tr '\n' ' ')\" = '0.3 0.5 ' ] && [ -n \"\$(col $tmp/tr/results.tsv q_sat | head -1)\" ]"

# ---- 3. Slurm: the array script under a stand-in sbatch, a sweep in SI -------
si="$src/validation/scenes/settling_sand_water_si.toml"
"$exe" sweep "$si" --vary physical.d=1e-4,2.5e-4,5e-4 --out "$tmp/sl" > /dev/null; rc=$?
check "SI settling sweep exits 0" "[ $rc = 0 ]"
(cd "$tmp" && PATH="$src/tests/slurm_standin:$PATH" sbatch "$tmp/sl/slurm.sbatch") > "$tmp/sbatch.out" 2>&1; rc=$?
check "sbatch slurm.sbatch (stand-in) runs every task, exit 0" "[ $rc = 0 ]"
check "one log per task in slurm/" "[ \$(ls $tmp/sl/slurm/*.out | wc -l) = 3 ]"
check "task 2 ran line 2 of commands.txt" "grep -q 'task 2 .*002_d_2.5e-4' $tmp/sl/slurm/*_2.out"
"$exe" collect "$tmp/sl" --out "$tmp/sl_results.tsv" 2> /dev/null
check "collect --out writes the table there" "[ -s $tmp/sl_results.tsv ] && [ ! -e $tmp/sl/results.tsv ]"
w=$(col "$tmp/sl_results.tsv" w_terminal_m_per_s | tr '\n' ' ')
check "SI results per run: the settling speed grows with d ($w)" \
  "echo $w | awk '{ exit !(NF == 3 && \$1 < \$2 && \$2 < \$3) }'"
check "the SI inputs are columns too" "col $tmp/sl_results.tsv physical_d_m | awk '{ v[NR] = \$1 } END { exit !(NR == 3 && v[1] == 1e-4 && v[2] == 2.5e-4 && v[3] == 5e-4) }'"
# a task with no line: refused with a message
(SLURM_ARRAY_TASK_ID=9 bash "$tmp/sl/slurm.sbatch") > "$tmp/task9.out" 2>&1; rc=$?
check "a task index past the list fails and says so" "[ $rc != 0 ] && grep -q 'no line 9' $tmp/task9.out"
(bash "$tmp/sl/slurm.sbatch") > "$tmp/nosl.out" 2>&1; rc=$?
check "run outside Slurm, the script says to submit it with sbatch" "[ $rc != 0 ] && grep -q sbatch $tmp/nosl.out"

# ---- 3b. a path inside the scene means what it meant where sweep ran ---------
mkdir -p "$tmp/work"
cp "$src/data/bed_profile_quasi2d.dat" "$tmp/work/phi.dat"
printf '[static_bed]\nprofile = "file"\nprofile_file = "phi.dat"\nz_start = -20.0\n' > "$tmp/work/bed.toml"
(cd "$tmp/work" && "$exe" sweep bed.toml --vary static_bed.Re_star=10,100 --out ../rel > /dev/null && ../rel/run_parallel.sh > /dev/null 2>&1); rc=$?
"$exe" collect "$tmp/rel" 2> /dev/null
check "a scene with a relative profile_file runs under run_parallel.sh (which works in DIR)" \
  "[ $rc = 0 ] && [ \"\$(col $tmp/rel/results.tsv status | sort -u)\" = complete ]"

# ---- 4. collect with a run missing --------------------------------------------
rm "$tmp/sw/runs/002_R_vD_22_kappa_0.41/summary.json"
"$exe" collect "$tmp/sw" 2> "$tmp/collect2.err"; rc=$?
check "collect with a run missing exits 0 and counts it" "[ $rc = 0 ] && grep -q '3 complete, 1 missing' $tmp/collect2.err"
check "the missing run's row says missing" "[ \"\$(col $tmp/sw/results.tsv status | sed -n 2p)\" = missing ]"

# ---- 5. refused sweeps: nothing written ---------------------------------------
"$exe" sweep "$sw" --vary smooth_wall.R_vd=22,26 --out "$tmp/bad1" 2> "$tmp/bad1.err"; rc=$?
check "an unknown varied key exits 2" "[ $rc = 2 ]"
check "the message names the key and the fix" "grep -q \"smooth_wall.R_vd\" $tmp/bad1.err && grep -q \"did you mean 'R_vD'\" $tmp/bad1.err"
check "a refused sweep writes nothing" "[ ! -e $tmp/bad1 ]"
"$exe" sweep "$sw" --vary smooth_wall.R_vD=22,-1 --out "$tmp/bad2" 2> "$tmp/bad2.err"; rc=$?
check "a value out of range in one run exits 2 and names that run" "[ $rc = 2 ] && grep -q '^run 2: ' $tmp/bad2.err && [ ! -e $tmp/bad2 ]"
"$exe" sweep "$src/validation/scenes/transport_sand_air_si.toml" --vary transport.theta=0.02,0.03 --out "$tmp/bad3" 2> "$tmp/bad3.err"; rc=$?
check "varying a key [physical] derives exits 2 and names it" "[ $rc = 2 ] && grep -q 'transport.theta' $tmp/bad3.err && grep -q 'physical' $tmp/bad3.err"
"$exe" sweep "$sw" --vary smooth_wall.R_vD=22 --out "$tmp/sw" 2> "$tmp/bad4.err"; rc=$?
check "another sweep into a sweep's folder exits 2" "[ $rc = 2 ] && grep -q 'holds another sweep' $tmp/bad4.err"
"$exe" sweep "$sw" --vary smooth_wall.R_vD=22 2> /dev/null; rc=$?
check "sweep without --out is a usage error (exit 1)" "[ $rc = 1 ]"
"$exe" sweep "$sw" --vary smooth_wall.R_vD=22 --vary smooth_wall.R_vD=24 --out "$tmp/bad5" 2> /dev/null; rc=$?
check "a key varied twice is a usage error" "[ $rc = 1 ]"
"$exe" collect "$tmp" 2> "$tmp/bad6.err"; rc=$?
check "collect on a folder that is no sweep exits 2 and names runs.tsv" "[ $rc = 2 ] && grep -q runs.tsv $tmp/bad6.err"
"$exe" sweep --help | grep -q 'sedrans sweep'; check "sweep --help prints its usage" "[ $? = 0 ]"

echo "$pass passed, $fail failed"
[ $fail = 0 ]
