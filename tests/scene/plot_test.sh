#!/usr/bin/env bash
# ctest cli.plot: `sedrans plot DIR` on a run of each scene kind writes a
# script, a PNG and an SVG per figure into DIR/plots/;
# without gnuplot it says what to install and still leaves the scripts; a
# folder that is not a run is refused by name. Skipped (77) without gnuplot.
# usage: plot_test.sh SEDRANS_EXE SOURCE_DIR
set -uo pipefail
exe=$1 src=$2
command -v gnuplot >/dev/null 2>&1 || { echo "SKIP: gnuplot not installed (Debian: gnuplot-nox)"; exit 77; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sedrans_plot.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail=0
check() {  # check NAME COMMAND...
  if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi
}
"$exe" run "$src/validation/scenes/transport_water.toml" --quiet --out "$tmp/tr" --set grains.count=150 \
  --set grains.length=20 --set grains.relax_time=100 --set transport.duration=10 || { echo "FAIL: transport run"; exit 1; }
"$exe" run "$src/validation/scenes/smooth_wall_van_driest.toml" --quiet --out "$tmp/sw" || { echo "FAIL: smooth wall run"; exit 1; }

check "plot a transport run" "'$exe' plot '$tmp/tr' --quiet"
for f in phi_profile flux_density_profile fluid_velocity_profile stress_profile timeseries_flux timeseries_grains; do
  check "$f.png is a PNG" "head -c 8 '$tmp/tr/plots/$f.png' | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a'"
  check "$f.svg is an SVG with a curve" "grep -q '<svg' '$tmp/tr/plots/$f.svg' && grep -q '<path' '$tmp/tr/plots/$f.svg'"
  check "$f.gp re-runs in place" "(cd '$tmp/tr/plots' && gnuplot '$f.gp')"
done
check "the flux figure draws q_sat of the summary" \
  "grep -q \", \$(sed -n 's/^ *\\\"q_sat\\\": *\\([-0-9.eE+]*\\),\$/\\1/p' '$tmp/tr/summary.json') w l lw 2\" '$tmp/tr/plots/timeseries_flux.gp'"
check "columns are found by name (vartheta is column 4)" "grep -q \"u 4:1 w l lw 2 lc rgb 'red'\" '$tmp/tr/plots/flux_density_profile.gp'"

check "plot a smooth-wall run" "'$exe' plot '$tmp/sw' --quiet"
for f in velocity_profile stress_profile mixing_length_profile; do
  check "smooth wall $f.png" "[ -s '$tmp/sw/plots/$f.png' ] && [ -s '$tmp/sw/plots/$f.svg' ]"
done

for k in static_bed settling_water; do
  "$exe" run "$src/validation/scenes/$k.toml" --quiet --out "$tmp/$k" || { echo "FAIL: $k run"; exit 1; }
done
check "plot a static-bed run" "'$exe' plot '$tmp/static_bed' --quiet && [ -s '$tmp/static_bed/plots/velocity_profile.png' ]"
check "plot a settling run" "'$exe' plot '$tmp/settling_water' --quiet && [ -s '$tmp/settling_water/plots/settling.svg' ]"

mkdir -p "$tmp/empty"
out=$("$exe" plot "$tmp/empty" 2>&1); rc=$?
check "a folder without summary.json is refused (exit 2)" "[ $rc = 2 ] && grep -q 'no summary.json' <<<\"\$out\""
out=$("$exe" plot 2>&1); rc=$?
check "plot without a folder is a usage error (exit 1)" "[ $rc = 1 ] && grep -q 'usage: sedrans plot DIR' <<<\"\$out\""
rm -rf "$tmp/sw/plots"
out=$(SEDRANS_GNUPLOT=/nonexistent/gnuplot "$exe" plot "$tmp/sw" 2>&1); rc=$?
check "without gnuplot: exit 4, names the package, keeps the scripts" \
  "[ $rc = 4 ] && grep -q 'gnuplot-nox' <<<\"\$out\" && [ -s '$tmp/sw/plots/velocity_profile.gp' ] && [ ! -e '$tmp/sw/plots/velocity_profile.png' ]"
exit $fail
