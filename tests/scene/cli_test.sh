#!/usr/bin/env bash
# End-to-end checks of the sedrans command line: a good run writes the
# resolved scene, the profile and summary.json with the wall-law scalars;
# bad input exits 2 and leaves the output folder untouched; an output folder
# that cannot be created exits 4.
set -u
exe=${1:?sedrans executable}; src=${2:?source dir}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; pass=0
check() { if eval "$2"; then pass=$((pass+1)); else echo "FAIL: $1"; fail=$((fail+1)); fi; }

"$exe" run "$src/validation/scenes/smooth_wall_van_driest.toml" --out "$tmp/vd" --quiet; rc=$?
check "smooth wall run exits 0" "[ $rc = 0 ]"
for f in scene.resolved.toml profile.dat summary.json; do check "smooth wall writes $f" "[ -s $tmp/vd/$f ]"; done
check "summary has log_intercept_B" "grep -q '\"log_intercept_B\"' $tmp/vd/summary.json"
check "summary has z0_plus" "grep -q '\"z0_plus\"' $tmp/vd/summary.json"
check "summary has run_time_s" "grep -q '\"run_time_s\"' $tmp/vd/summary.json"
check "profile header names columns with units" "grep -q '^# columns: z\[nu/u_\*\] u\[u_\*\] ' $tmp/vd/profile.dat"

"$exe" run "$src/validation/scenes/static_bed.toml" --out "$tmp/bed" --quiet; rc=$?
check "static bed run exits 0" "[ $rc = 0 ]"
check "static bed summary has z0_over_d" "grep -q '\"z0_over_d\"' $tmp/bed/summary.json"

printf '[static_bed]\nRe_star = -3\n' > "$tmp/bad.toml"
"$exe" run "$tmp/bad.toml" --out "$tmp/bad_out" 2> "$tmp/err.txt"; rc=$?
check "bad input exits 2" "[ $rc = 2 ]"
check "bad input leaves no output folder" "[ ! -e $tmp/bad_out ]"
check "message names file:line and key" "grep -q 'bad.toml:2:.*static_bed.Re_star' $tmp/err.txt"

mkdir -p "$tmp/keep"; echo precious > "$tmp/keep/summary.json"
"$exe" run "$tmp/bad.toml" --out "$tmp/keep" 2>/dev/null
check "bad input keeps an earlier result intact" "grep -q precious $tmp/keep/summary.json"

touch "$tmp/afile"
"$exe" run "$src/validation/scenes/smooth_wall_van_driest.toml" --out "$tmp/afile/sub" 2> "$tmp/err2.txt"; rc=$?
check "unwritable output folder exits 4" "[ $rc = 4 ]"
check "unwritable folder is named" "grep -q 'afile/sub' $tmp/err2.txt"

"$exe" --help > /dev/null; check "--help exits 0" "[ $? = 0 ]"
"$exe" --version | grep -q sedrans; check "--version prints the name" "[ $? = 0 ]"
"$exe" frobnicate 2>/dev/null; check "unknown command exits 1" "[ $? = 1 ]"
"$exe" check "$src/validation/scenes/static_bed.toml" > "$tmp/resolved.toml" 2>/dev/null
check "check prints the resolved scene" "grep -q 'phi_b = 0.6' $tmp/resolved.toml"
"$exe" check "$src/validation/scenes/transport_water.toml" --set grains.count=10 --set grains.length=200 \
  > /dev/null 2> "$tmp/thin.txt"; rc=$?
check "check runs the cross-key checks: a bed thinner than start_depth exits 2" "[ $rc = 2 ]"
check "the thin-bed message names grains.count and the fix" "grep -q 'grains.count >= 1223' $tmp/thin.txt"

# ---- checkpoints and --resume ----------------------------------
# A 200-grain water run (a few seconds): uninterrupted, then stopped by a real
# SIGINT once it has written its first checkpoint and resumed; the tables and
# summary.json (without wall-clock keys) must be byte-identical.
water="$src/validation/scenes/transport_water.toml"
small="--set grains.length=20 --set grains.count=200 --set coupling.layer_height=10 --set grains.seed=11 --set transport.duration=40 --set transport.checkpoint_interval=1"
same_results() {  # dir_a dir_b
  local f ok=0
  for f in "$1"/*.dat; do cmp -s "$f" "$2/$(basename "$f")" || { echo "  differs: $(basename "$f")"; ok=1; }; done
  diff <(grep -v -e wall_s -e run_time_s -e fluid_share -e start_time_utc "$1/summary.json") \
       <(grep -v -e wall_s -e run_time_s -e fluid_share -e start_time_utc "$2/summary.json") > /dev/null || { echo "  differs: summary.json"; ok=1; }
  return $ok
}
"$exe" run "$water" $small --out "$tmp/ck_a" --quiet; rc=$?
check "uninterrupted transport run exits 0" "[ $rc = 0 ]"
"$exe" run "$water" $small --out "$tmp/ck_b" --quiet & pid=$!
for _ in $(seq 1 600); do [ -s "$tmp/ck_b/checkpoint.bin" ] && break; sleep 0.05; done
kill -INT $pid; wait $pid; rc=$?
check "SIGINT stops the run with exit 130" "[ $rc = 130 ]"
check "SIGINT leaves a checkpoint" "[ -s $tmp/ck_b/checkpoint.bin ]"
check "SIGINT run is marked incomplete" "grep -q '\"complete\": false' $tmp/ck_b/summary.json"
"$exe" run --resume "$tmp/ck_b" --quiet; rc=$?
check "--resume completes the run" "[ $rc = 0 ]"
check "resumed run is bit-identical to the uninterrupted one" "same_results $tmp/ck_a $tmp/ck_b"

# a blow-up keeps the last good checkpoint, and the run continues from it
"$exe" run "$water" $small --out "$tmp/ck_c" --quiet --inject-blowup-at 2.5 2> "$tmp/err_c.txt"; rc=$?
check "provoked blow-up exits 3" "[ $rc = 3 ]"
check "blow-up names the kept checkpoint" "grep -q 'last good checkpoint .*ck_c/checkpoint.bin (t = 2.000' $tmp/err_c.txt"
"$exe" run --resume "$tmp/ck_c" --quiet; rc=$?
check "resume after a blow-up completes" "[ $rc = 0 ]"
check "run resumed after the blow-up is bit-identical" "same_results $tmp/ck_a $tmp/ck_c"

# bad checkpoints: exit 2, a message naming the file and the fault, results untouched
cp -r "$tmp/ck_a" "$tmp/ck_bad"; sum_before=$(cksum < "$tmp/ck_bad/summary.json")
python3 -c "import sys; b=bytearray(open(sys.argv[1],'rb').read()); b[len(b)//2]^=1; open(sys.argv[1],'wb').write(b)" "$tmp/ck_bad/checkpoint.bin"
"$exe" run --resume "$tmp/ck_bad" 2> "$tmp/err_bad.txt"; rc=$?
check "corrupt checkpoint exits 2" "[ $rc = 2 ]"
check "corrupt checkpoint: file and checksum named" "grep -q 'ck_bad/checkpoint.bin: payload checksum mismatch' $tmp/err_bad.txt"
check "corrupt checkpoint leaves the results untouched" "[ \"$(cksum < $tmp/ck_bad/summary.json)\" = \"$sum_before\" ]"
cp "$src/tests/fuzz/corpus_checkpoint/valid_t0.3.bin" "$tmp/ck_bad/checkpoint.bin"
"$exe" run --resume "$tmp/ck_bad" 2> "$tmp/err_for.txt"; rc=$?
check "foreign checkpoint exits 2" "[ $rc = 2 ]"
check "foreign checkpoint is named as such" "grep -q 'ck_bad/checkpoint.bin: foreign checkpoint' $tmp/err_for.txt"
head -c 100 "$tmp/ck_a/checkpoint.bin" > "$tmp/ck_bad/checkpoint.bin"
"$exe" run --resume "$tmp/ck_bad" 2> "$tmp/err_tr.txt"; rc=$?
check "truncated checkpoint exits 2 naming the truncation" "[ $rc = 2 ] && grep -q 'checkpoint.bin: truncated' $tmp/err_tr.txt"
rm "$tmp/ck_bad/checkpoint.bin"
"$exe" run --resume "$tmp/ck_bad" 2> "$tmp/err_miss.txt"; rc=$?
check "missing checkpoint exits 2" "[ $rc = 2 ] && grep -q 'checkpoint.bin is missing' $tmp/err_miss.txt"
check "refused resumes leave the results untouched" "[ \"$(cksum < $tmp/ck_bad/summary.json)\" = \"$sum_before\" ]"
"$exe" run --resume "$tmp/nowhere" 2>/dev/null; rc=$?
check "--resume of a missing folder exits 2" "[ $rc = 2 ]"
"$exe" run --resume "$tmp/ck_a" "$water" 2>/dev/null; rc=$?
check "--resume with a scene file is a usage error" "[ $rc = 1 ]"

echo "$pass passed, $fail failed"
[ $fail = 0 ]
