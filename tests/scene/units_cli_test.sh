#!/usr/bin/env bash
# A scene written in SI ([physical], docs/units.md) through the command line:
# `sedrans check` echoes the SI inputs, the derived s, Theta, Re and the units
# of the run; a short `sedrans run` writes them into scene.resolved.toml and
# the results in SI into summary.json (consistent with the dimensionless
# ones and the units); a run stopped and resumed reads its resolved scene
# back without a clash; the shear stress gives the same flow as its u*.
# usage: units_cli_test.sh SEDRANS_EXE SOURCE_DIR
set -u
exe=${1:?sedrans executable}; src=${2:?source dir}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; pass=0
check() { if eval "$2"; then pass=$((pass+1)); else echo "FAIL: $1"; fail=$((fail+1)); fi; }
jv() { sed -n "s/^  \"$2\": \(.*\)$/\1/p" "$1" | sed 's/,$//'; }  # a summary.json value
# |a/b - 1| <= 1e-12
same() { awk -v a="$1" -v b="$2" 'BEGIN { r = a / b - 1; if (r < 0) r = -r; exit !(b != 0 && r <= 1e-12) }'; }

air="$src/validation/scenes/transport_sand_air_si.toml"
gravel="$src/validation/scenes/transport_gravel_water_si.toml"
"$exe" check "$air" > "$tmp/air.toml" 2> "$tmp/air.err"; rc=$?
check "check of the sand-in-air scene exits 0" "[ $rc = 0 ]"
check "check echoes the SI inputs" "grep -q '^\[physical\]' $tmp/air.toml && grep -q '^d = 0.00025  # \[m\]' $tmp/air.toml && grep -q '^u_star = 0.4  # \[m/s\]' $tmp/air.toml"
check "check echoes the derived s, Theta, Re (hand values 2201, 0.029654, 38.305)" \
  "grep -q '^# s = 2200.99' $tmp/air.toml && grep -q '^# theta = 0.029654' $tmp/air.toml && grep -q '^# Re = 38.305' $tmp/air.toml"
check "check echoes the units of the run" "grep -q 'time sqrt(d/g) = 0.0050481' $tmp/air.toml && grep -q 'Re\* = d u\*/nu = Re sqrt(Theta) = 6.5963' $tmp/air.toml"

# the bed shear stress rho_f u*^2 = 999.7 x 0.05^2 Pa gives the flow of u* = 0.05 m/s
"$exe" check "$gravel" > "$tmp/g1.toml" 2> /dev/null
"$exe" check "$gravel" --set physical.u_star=-1 --set physical.shear_stress=2.49925 > "$tmp/g2.toml" 2> /dev/null; rc=$?
check "a scene with shear_stress instead of u_star is accepted" "[ $rc = 0 ] && grep -q 'u\* = sqrt(shear_stress/rho_f) = 0.05' $tmp/g2.toml"
check "shear_stress gives the Theta of its u* (0.07719)" \
  "[ \"\$(grep '^# theta' $tmp/g1.toml)\" = \"\$(grep '^# theta' $tmp/g2.toml)\" ] && grep -q '^# theta = 0.07718' $tmp/g1.toml"

# a dimensionless key beside [physical]: refused by name, nothing written
"$exe" run "$gravel" --set transport.Re=10 --out "$tmp/clash" 2> "$tmp/clash.err"; rc=$?
check "transport.Re beside [physical] exits 2" "[ $rc = 2 ]"
check "the clash message names the key and the fix" "grep -q \"'transport.Re' = 10.0: given beside \[physical\]\" $tmp/clash.err"
check "a refused scene writes nothing" "[ ! -e $tmp/clash ]"

# a short run of the gravel scene, stopped at t = 5 and resumed
tiny="--set grains.count=150 --set grains.length=20 --set grains.relax_time=100 --set transport.duration=10 --set transport.checkpoint_interval=2"
"$exe" run "$gravel" $tiny --out "$tmp/run" --quiet --stop-after 5 2> /dev/null; rc=$?
check "the stopped run exits 0" "[ $rc = 0 ] && [ \"\$(jv $tmp/run/summary.json complete)\" = false ]"
check "scene.resolved.toml holds the SI inputs and the derived values" \
  "grep -q '^rho_f = 999.7' $tmp/run/scene.resolved.toml && grep -q '^# s = 2.650795' $tmp/run/scene.resolved.toml && grep -q '^# Re = 275.60' $tmp/run/scene.resolved.toml"
"$exe" run --resume "$tmp/run" --quiet 2> "$tmp/resume.err"; rc=$?
check "the resume reads the resolved scene back (no clash) and completes" "[ $rc = 0 ] && [ \"\$(jv $tmp/run/summary.json complete)\" = true ]"
s=$tmp/run/summary.json
for k in q_sat_m2_per_s q_sat_kg_per_m_s u_bar_m_per_s lambda_m z0_m t_steady_s duration_s physical_d_m unit_time_s; do
  check "summary.json has $k" "[ -n \"\$(jv $s $k)\" ]"
done
check "summary keeps the dimensionless s, theta, Re of the conversion" \
  "same \$(jv $s s) 2.6507952385715714 && same \$(jv $s theta) 0.07718764629518138 && same \$(jv $s Re) 275.6023548505789"
check "q_sat in m^2/s = q_sat x d sqrt(g d)" "same \$(jv $s q_sat_m2_per_s) \$(awk -v q=\$(jv $s q_sat) -v u=\$(jv $s unit_flux_m2_per_s) 'BEGIN { printf \"%.17g\", q * u }')"
check "q_sat in kg/(m s) = rho_p phi_b q_sat [m^2/s]" \
  "same \$(jv $s q_sat_kg_per_m_s) \$(awk -v q=\$(jv $s q_sat_m2_per_s) -v p=\$(jv $s phi_b_initial) 'BEGIN { printf \"%.17g\", 2650 * p * q }')"
check "u* back in SI is the scene's 0.05 m/s" "same \$(jv $s u_star_m_per_s) 0.05"
check "lambda in m = lambda x d" "same \$(jv $s lambda_m) \$(awk -v l=\$(jv $s lambda) 'BEGIN { printf \"%.17g\", l * 0.002 }')"
check "the run's duration in s = 10 sqrt(d/g)" "same \$(jv $s duration_s) \$(awk 'BEGIN { printf \"%.17g\", 10 * sqrt(0.002 / 9.81) }')"

# a settling scene in SI: the terminal velocity in both units
"$exe" run "$src/validation/scenes/settling_sand_water_si.toml" --out "$tmp/settle" --quiet; rc=$?
check "the SI settling run exits 0" "[ $rc = 0 ]"
check "w_terminal in m/s = w_terminal x sqrt(g d)" \
  "same \$(jv $tmp/settle/summary.json w_terminal_m_per_s) \$(awk -v w=\$(jv $tmp/settle/summary.json w_terminal) 'BEGIN { printf \"%.17g\", w * sqrt(9.81 * 250e-6) }')"

echo "$pass passed, $fail failed"
[ $fail = 0 ]
