#!/usr/bin/env bash
# Cost of the paper's coupled run in developed transport:
# the bench window of sedrans_bench_coupled is the start of transport (10
# sqrt(d/g) after the bed), where saltation is not yet developed. Here each
# regime runs once to t = SPIN on the paper's domain (`sedrans run` of
# validation/scenes/transport_{water,air}.toml, 15000 grains, L = 1000 d;
# the checkpoint is kept in BUILD/bench_developed/ and reused by later
# benches), then is resumed for WINDOW sqrt(d/g), and the DEM and fluid wall
# times of that window (the deltas of the run's own counters, summary.json)
# are printed with the projection of a 1000 sqrt(d/g) run.
# usage: developed_window.sh BUILD [SPIN] [WINDOW]
set -euo pipefail
build=${1:-build}
spin=${2:-200}
window=${3:-10}
exe="$build/sedrans"
src=$(cd "$(dirname "$0")/../.." && pwd)
store="$build/bench_developed"
mkdir -p "$store"

value() {  # value KEY FILE: a number of summary.json (one "key": value per line)
  sed -n "s/^ *\"$1\": *\([-0-9.eE+]*\),\{0,1\}$/\1/p" "$2" | head -1
}

echo "== developed transport: paper domain (L = 1000 d, 15000 grains), from t = $spin, $window sqrt(d/g) timed =="
spin_up() {  # spin_up REGIME BASE: the run to t = spin, kept in BASE
  echo "$1: running to t = $spin once (kept in $2) ..."
  rm -rf "$2"
  "$exe" run "$src/validation/scenes/transport_$1.toml" --out "$2" --quiet \
    --set grains.length=1000 --set grains.count=15000 --set transport.duration=1000 \
    --stop-after "$spin" 2>/dev/null || true
  [ -f "$2/checkpoint.bin" ] || { echo "$1: the spin-up run left no checkpoint" >&2; exit 1; }
}
timed() {  # timed BASE WORK: resume a copy of BASE in WORK for the window
  rm -rf "$2"; mkdir -p "$2"; cp -r "$1/." "$2/"
  "$exe" run --resume "$2" --quiet --stop-after "$(awk -v a="$spin" -v b="$window" 'BEGIN{print a+b}')" 2>/dev/null
}

for regime in water air; do
  base="$store/${regime}_t$spin"
  work="$store/${regime}_window"
  [ -f "$base/checkpoint.bin" ] && [ -f "$base/summary.json" ] || spin_up "$regime" "$base"
  if ! timed "$base" "$work"; then
    # a stored state this build refuses (scene or checkpoint format changed): spin up again
    spin_up "$regime" "$base"
    timed "$base" "$work" || { echo "$regime: resume failed" >&2; exit 1; }
  fi
  d0=$(value dem_wall_s "$base/summary.json"); f0=$(value fluid_wall_s "$base/summary.json")
  d1=$(value dem_wall_s "$work/summary.json"); f1=$(value fluid_wall_s "$work/summary.json")
  t1=$(value stopped_at_t "$work/summary.json")
  awk -v r="$regime" -v d0="$d0" -v d1="$d1" -v f0="$f0" -v f1="$f1" -v w="$window" -v t1="$t1" 'BEGIN{
    d = d1 - d0; f = f1 - f0; tot = d + f;
    printf "%-6s t = %.0f .. %.0f: wall_s_per_time_unit %.3f  share fluid solve %.1f %%  paper_run_minutes %.1f (1000 sqrt(d/g); target 10)\n",
           r, t1 - w, t1, tot / w, 100 * f / tot, tot / w * 1000 / 60 }'
done
