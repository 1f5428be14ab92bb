#!/usr/bin/env bash
# Runs that never lie (issue 30) and CLI habits (issue 32, item 5), through
# the sedrans executable: exit statuses, signals, output folders and their
# lock, names refused before anything is written, per-command help.
#   cli_runs_test.sh SEDRANS SOURCE_DIR [quick|slow]
# quick (default, a few seconds): everything but the fault injection with
# real kills; slow: kill -9 during runs at 2 and 4 threads and SIGTERM pairs
# as `timeout` sends them, each resumed and compared bit for bit with an
# uninterrupted run (about a minute).
set -u
exe=${1:?sedrans executable}; src=${2:?source dir}; tier=${3:-quick}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; pass=0
check() { if eval "$2"; then pass=$((pass+1)); else echo "FAIL: $1"; fail=$((fail+1)); fi; }
water="$src/validation/scenes/transport_water.toml"
# the issue's small water scene, shortened
base="--set grains.count=150 --set grains.length=20 --set grains.relax_time=100 --set coupling.layer_height=10 --set transport.checkpoint_interval=2"
small="$base --set transport.duration=10"
same_results() {  # dir_a dir_b: the tables and summary.json (without wall-clock keys) byte for byte
  local f ok=0
  for f in "$1"/*.dat; do cmp -s "$f" "$2/$(basename "$f")" || { echo "  differs: $(basename "$f")"; ok=1; }; done
  diff <(grep -v -e wall_s -e run_time_s -e fluid_share "$1/summary.json") \
       <(grep -v -e wall_s -e run_time_s -e fluid_share "$2/summary.json") > /dev/null || { echo "  differs: summary.json"; ok=1; }
  return $ok
}
wait_for() {  # wait_for FILE SECONDS
  local i; for i in $(seq 1 $(( $2 * 20 ))); do [ -s "$1" ] && return 0; sleep 0.05; done; return 1
}

if [ "$tier" = quick ]; then
# ---- issue 32, item 5: help, version, short usage errors -----------------
"$exe" run --help > "$tmp/h.txt"; rc=$?
check "run --help exits 0" "[ $rc = 0 ]"
check "run --help names --force and --resume" "grep -q -- '--force' $tmp/h.txt && grep -q -- '--resume DIR' $tmp/h.txt"
"$exe" check --help | grep -q "runs and writes nothing"; check "check --help" "[ $? = 0 ]"
"$exe" help run | grep -q -- "--force"; check "help run" "[ $? = 0 ]"
"$exe" -V > "$tmp/v.txt"; rc=$?
check "-V exits 0" "[ $rc = 0 ]"
check "-V names the commit and the compiler" "grep -q '^commit [0-9a-f]' $tmp/v.txt && grep -q '^compiler ' $tmp/v.txt"
"$exe" --version | cmp -s - "$tmp/v.txt"; check "--version is -V" "[ $? = 0 ]"
"$exe" run --bogus 2> "$tmp/u.txt"; rc=$?
check "unknown option exits 1" "[ $rc = 1 ]"
check "a usage error is two lines with a pointer to --help" "[ \$(wc -l < $tmp/u.txt) -le 2 ] && grep -q 'sedrans run --help' $tmp/u.txt"
"$exe" frobnicate 2> "$tmp/u2.txt"; rc=$?
check "unknown command: exit 1, two lines" "[ $rc = 1 ] && [ \$(wc -l < $tmp/u2.txt) -le 2 ]"

# ---- issue 30, item 6: names --------------------------------------------
"$exe" run "$src/validation/scenes/static_bed.toml" --out "" 2> "$tmp/e.txt"; rc=$?
check "--out '' exits 1" "[ $rc = 1 ] && grep -q -- \"--out needs a folder, got ''\" $tmp/e.txt"
check "--out '' writes nothing (no default folder)" "[ ! -e out/static_bed ]"
bad=$(printf 'bad\xff.toml'); cp "$src/validation/scenes/static_bed.toml" "$tmp/$bad"
(cd "$tmp" && "$exe" run "$bad" --out o_ff 2> e_ff.txt); rc=$?
check "a scene file name that is not UTF-8 exits 2" "[ $rc = 2 ]"
check "... naming the byte, writing nothing" "grep -q 'bad\\\\xff.toml' $tmp/e_ff.txt && [ ! -e $tmp/o_ff ]"
nl=$(printf 'bad\nname.toml'); cp "$src/validation/scenes/static_bed.toml" "$tmp/$nl"
(cd "$tmp" && "$exe" run "$nl" --out o_nl 2> /dev/null); rc=$?
check "a newline in the scene file name exits 2, nothing written" "[ $rc = 2 ] && [ ! -e $tmp/o_nl ]"
"$exe" check "$water" --set transport.theta=0.2 --set transport.theta=0.3 2> "$tmp/e.txt" > /dev/null; rc=$?
check "a repeated --set key exits 2" "[ $rc = 2 ] && grep -q 'given twice' $tmp/e.txt"
"$exe" check "$water" --set grains.seed=99999999999999999999 2> "$tmp/e.txt" > /dev/null; rc=$?
check "an integer beyond 64 bits exits 2 as written" "[ $rc = 2 ] && grep -q '99999999999999999999' $tmp/e.txt && ! grep -q 9223372036854775807 $tmp/e.txt"

# ---- item 3: output folders -----------------------------------------------
sw="$src/validation/scenes/smooth_wall_van_driest.toml"
"$exe" run "$sw" --out "$tmp/sw" -q; rc=$?
check "a first run into a new folder exits 0" "[ $rc = 0 ] && [ -s $tmp/sw/summary.json ]"
before=$(cksum < "$tmp/sw/summary.json")
"$exe" run "$src/validation/scenes/static_bed.toml" --out "$tmp/sw" 2> "$tmp/e.txt"; rc=$?
check "a folder holding a run is refused with exit 2" "[ $rc = 2 ] && grep -q 'holds a run' $tmp/e.txt && grep -q -- '--force' $tmp/e.txt"
check "... and left as it was" "[ \"\$(cksum < $tmp/sw/summary.json)\" = \"$before\" ] && [ -s $tmp/sw/log_intercept.dat ]"
"$exe" run "$src/validation/scenes/static_bed.toml" --out "$tmp/sw" --force -q; rc=$?
check "--force replaces the run" "[ $rc = 0 ] && grep -q z0_over_d $tmp/sw/summary.json"
check "--force left none of the earlier run's files" "[ ! -e $tmp/sw/log_intercept.dat ]"
# a settling run forced into a transport folder keeps no checkpoint or transport table
"$exe" run "$water" $base --set transport.duration=2 --out "$tmp/tr" -q; rc=$?
check "small transport run exits 0" "[ $rc = 0 ] && [ -s $tmp/tr/checkpoint.bin ]"
"$exe" run "$src/validation/scenes/settling_water.toml" --out "$tmp/tr" --force -q; rc=$?
check "settling --force into a transport folder: only its files" \
  "[ $rc = 0 ] && [ ! -e $tmp/tr/checkpoint.bin ] && [ ! -e $tmp/tr/timeseries.dat ] && [ -s $tmp/tr/settling.dat ]"
"$exe" run --resume "$tmp/tr" 2> "$tmp/e.txt"; rc=$?
check "--resume of a settling folder names the kind, not a transport key" \
  "[ $rc = 2 ] && grep -q 'continues transport runs only' $tmp/e.txt && ! grep -q checkpoint_interval $tmp/e.txt"
"$exe" run --resume "$tmp/sw" 2> "$tmp/e.txt"; rc=$?
check "--resume of a static-bed folder does not cite transport.checkpoint_interval" \
  "[ $rc = 2 ] && ! grep -q checkpoint_interval $tmp/e.txt"
# the lock: a run in progress (its bed preparation) holds the folder
"$exe" run "$water" --set grains.relax_time=1000 --out "$tmp/busy" -q 2> "$tmp/busy.err" & pid=$!
wait_for "$tmp/busy/.sedrans.lock" 20
"$exe" run "$sw" --out "$tmp/busy" 2> "$tmp/e.txt"; rc=$?
check "a second run into a locked folder exits 2 naming the holder's pid" "[ $rc = 2 ] && grep -q \"in use by another sedrans run (pid $pid\" $tmp/e.txt"
# item 2: the first SIGTERM is heeded in the bed preparation (no checkpoint
# can be written there: exit 5 at once)
t0=$(date +%s.%N); kill -TERM $pid; wait $pid; rc=$?; t1=$(date +%s.%N)
check "SIGTERM during the bed preparation exits 5" "[ $rc = 5 ]"
check "... within a second" "awk -v a=$t0 -v b=$t1 'BEGIN{exit !(b - a < 1.0)}'"
check "... saying that no checkpoint was written" "grep -q 'no checkpoint can be written' $tmp/busy.err"
# a long fluid solve (static bed at Re* = 1e6) heeds it too
"$exe" run "$src/validation/scenes/static_bed.toml" --set static_bed.Re_star=1e6 --set solver.rel_tol=1e-12 --out "$tmp/long" -q & pid=$!
sleep 0.5; kill -TERM $pid; wait $pid; rc=$?
check "SIGTERM during a fluid solve exits 5 (or the solve had ended: 0)" "[ $rc = 5 ] || [ $rc = 0 ]"

# ---- item 2: a second SIGTERM during the checkpoint write -----------------
"$exe" run "$water" $small --out "$tmp/a1" -q; rc=$?
check "uninterrupted small run exits 0" "[ $rc = 0 ]"
"$exe" run "$water" $small --out "$tmp/sig" -q --raise-in-checkpoint; rc=$?
check "two SIGTERMs during the checkpoint write: exit 143" "[ $rc = 143 ]"
check "... with the checkpoint written" "[ -s $tmp/sig/checkpoint.bin ] && grep -q '\"complete\": false' $tmp/sig/summary.json"
"$exe" run --resume "$tmp/sig" -q; rc=$?
check "... and resumable, bit-identical" "[ $rc = 0 ] && same_results $tmp/a1 $tmp/sig"

# ---- item 7: stale temporaries ----------------------------------------------
"$exe" run "$water" $small --out "$tmp/st" -q --stop-after 3; rc=$?
head -c 2000000 /dev/zero > "$tmp/st/.checkpoint.bin.tmp.4194000"
"$exe" run --resume "$tmp/st" 2> "$tmp/e.txt"; rc=$?
check "a stale .checkpoint.bin.tmp.PID is removed by the next run" "[ $rc = 0 ] && [ ! -e $tmp/st/.checkpoint.bin.tmp.4194000 ] && grep -q 'removed 1 temporary file' $tmp/e.txt"

# ---- item 5: memory -----------------------------------------------------------
SEDRANS_MEMORY_BYTES=2000000000 "$exe" run "$water" --set grains.count=100000000 --set grains.length=100000 --out "$tmp/big" 2> "$tmp/e.txt"; rc=$?
check "a scene beyond the memory exits 2 with the estimate, writing nothing" \
  "[ $rc = 2 ] && grep -q 'the run needs about' $tmp/e.txt && grep -q 'lower grains.count' $tmp/e.txt && [ ! -e $tmp/big ]"
SEDRANS_MEMORY_BYTES=2000000000 "$exe" check "$water" --set coupling.z_top=1e8 --set coupling.growth=1 --set coupling.dz_fraction=0.001 2> "$tmp/e.txt" > /dev/null; rc=$?
check "check refuses a column beyond the memory" "[ $rc = 2 ] && grep -q 'coupling.z_top' $tmp/e.txt"
cp -r "$tmp/a1" "$tmp/zero"; rm "$tmp/zero/checkpoint.bin"; ln -s /dev/zero "$tmp/zero/checkpoint.bin"
timeout 10 "$exe" run --resume "$tmp/zero" 2> "$tmp/e.txt"; rc=$?
check "a checkpoint linked to /dev/zero is refused at once (exit 2)" "[ $rc = 2 ] && grep -q 'not a regular file' $tmp/e.txt"
fi

if [ "$tier" = slow ]; then
# ---- item 1: kill -9 at 2 and 4 threads, then resume ----------------------
for th in 2 4; do
  "$exe" run "$water" $small --set transport.threads=$th --out "$tmp/u$th" -q; rc=$?
  check "uninterrupted run at $th threads exits 0" "[ $rc = 0 ]"
  "$exe" run "$water" $small --set transport.threads=$th --out "$tmp/k$th" -q & pid=$!
  # kill once the second checkpoint (t = 4) has replaced the first
  wait_for "$tmp/k$th/checkpoint.bin" 120; sleep 0.3
  first=$(stat -c %Y.%s "$tmp/k$th/checkpoint.bin" 2>/dev/null)
  for _ in $(seq 1 1200); do [ "$(stat -c %Y.%s "$tmp/k$th/checkpoint.bin" 2>/dev/null)" != "$first" ] && break; sleep 0.05; done
  sleep 0.2; kill -9 $pid; wait $pid 2>/dev/null
  check "kill -9 at $th threads left a checkpoint" "[ -s $tmp/k$th/checkpoint.bin ]"
  "$exe" run --resume "$tmp/k$th" -q; rc=$?
  check "resume after kill -9 at $th threads exits 0" "[ $rc = 0 ]"
  check "resume after kill -9 at $th threads is bit-identical" "same_results $tmp/u$th $tmp/k$th"
  "$exe" run "$water" $small --set transport.threads=$th --out "$tmp/s$th" -q --stop-after 5; rc=$?
  "$exe" run --resume "$tmp/s$th" -q; rc2=$?
  check "--stop-after 5 + resume at $th threads is bit-identical" "[ $rc = 0 ] && [ $rc2 = 0 ] && same_results $tmp/u$th $tmp/s$th"
done
# ---- item 2: two SIGTERMs at once (as timeout sends them), five times --------
for k in 1 2 3 4 5; do
  d="$tmp/tt$k"
  "$exe" run "$water" $small --set transport.threads=2 --out "$d" -q & pid=$!
  wait_for "$d/checkpoint.bin" 120; sleep "0.$((k * 13 % 10))"
  kill -TERM $pid; kill -TERM $pid; wait $pid; rc=$?
  if [ $rc = 0 ]; then continue; fi  # (the run had ended)
  check "two SIGTERMs ($k): exit 143" "[ $rc = 143 ]"
  check "two SIGTERMs ($k): stopped with its outputs (not killed by the second)" "grep -q '\"complete\": false' $d/summary.json"
  check "two SIGTERMs ($k): resumable and bit-identical" "\"$exe\" run --resume $d -q && same_results $tmp/u2 $d"
done
fi

echo "$pass passed, $fail failed"
[ $fail = 0 ]
