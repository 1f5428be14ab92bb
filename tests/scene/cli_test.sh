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
check "profile header names columns" "grep -q 'u \[u\*\]' $tmp/vd/profile.dat"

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

echo "$pass passed, $fail failed"
[ $fail = 0 ]
