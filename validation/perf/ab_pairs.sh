#!/usr/bin/env bash
# Two variants of the DEM engine compared on a shared, noisy machine: whole
# steps of the peer scene (or the quasi-2D paper bed), variant A then
# variant B, PAIRS times, each run the fastest of BLOCKS blocks of
# STEPS/BLOCKS steps (`sedrans_bench --time`). Prints every pair, the fastest
# run of each variant and the median of the ratios B/A (the machine's state
# changes between pairs far more than within one).
#   usage: bash validation/perf/ab_pairs.sh BUILD_DIR PAIRS "ARGS_A" "ARGS_B"
#   e.g.   bash validation/perf/ab_pairs.sh build 8 "--unfused" ""
#          bash validation/perf/ab_pairs.sh build 8 "--threads 2 --unfused" "--threads 2"
# Environment: SCENE (a LAMMPS data file, default BUILD_DIR/peer_scene.data,
# or quasi2d), STEPS (default 500), BLOCKS (default 5), BIN_A / BIN_B (two
# builds of sedrans_bench to compare instead of two argument sets), MEASURE
# (fastest, the default, or median: each run's median block, which keeps
# what a slowed host does to each variant, e.g. to 2 threads).
set -u
if [ $# -lt 4 ]; then
  echo "usage: bash validation/perf/ab_pairs.sh BUILD_DIR PAIRS \"ARGS_A\" \"ARGS_B\""
  exit 2
fi
BUILD=$1
PAIRS=$2
ARGS_A=$3
ARGS_B=$4
SCENE=${SCENE:-$BUILD/peer_scene.data}
STEPS=${STEPS:-500}
BLOCKS=${BLOCKS:-5}
BIN_A=${BIN_A:-$BUILD/sedrans_bench}
BIN_B=${BIN_B:-$BUILD/sedrans_bench}
for b in "$BIN_A" "$BIN_B"; do
  if [ ! -x "$b" ]; then echo "ab_pairs: $b not built (cmake --build $BUILD --target sedrans_bench)"; exit 1; fi
done
if [ "$SCENE" != quasi2d ] && [ ! -f "$SCENE" ]; then
  echo "ab_pairs: $SCENE missing; run $BUILD/sedrans_bench first (it settles and exports the bed)"
  exit 1
fi
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
MEASURE=${MEASURE:-fastest}
case "$MEASURE" in
  fastest) PATTERN='^sedrans_ns_per_particle_step_fastest_block ' ;;
  median) PATTERN='^sedrans_ns_per_particle_step ' ;;
  *) echo "ab_pairs: MEASURE=$MEASURE (allowed: fastest, median)"; exit 2 ;;
esac
measure() {  # BIN ARGS...: the fastest (or the median) block's ns per particle-step
  local bin=$1
  shift
  "$bin" --time "$SCENE" --steps "$STEPS" --blocks "$BLOCKS" "$@" | awk -v pat="$PATTERN" '$0 ~ pat {print $2}'
}
# median, lowest, highest and count of the numbers on stdin, one per line
stats() {
  sort -g | awk '{r[NR] = $1} END {printf "%.6f %.6f %.6f %d\n", NR % 2 ? r[(NR + 1) / 2] : 0.5 * (r[NR / 2] + r[NR / 2 + 1]), r[1], r[NR], NR}'
}
TMP=$(mktemp)
trap 'rm -f "$TMP"' EXIT
echo "pair  A [ns]  B [ns]  B/A   (A: $BIN_A $ARGS_A; B: $BIN_B $ARGS_B; $SCENE, $MEASURE of $BLOCKS blocks of $((STEPS / BLOCKS)) steps)"
for p in $(seq "$PAIRS"); do
  # shellcheck disable=SC2086  # (the argument sets are split on purpose)
  a=$(measure "$BIN_A" $ARGS_A)
  # shellcheck disable=SC2086
  b=$(measure "$BIN_B" $ARGS_B)
  if [ -z "$a" ] || [ -z "$b" ]; then echo "ab_pairs: a run printed no timing"; exit 1; fi
  echo "$a $b" >>"$TMP"
  awk -v p="$p" '{printf "%4d  %6.2f  %6.2f  %.4f\n", p, $1, $2, $2 / $1}' <<<"$a $b"
done
read -r ma la _ _ <<<"$(awk '{print $1}' "$TMP" | stats)"
read -r mb lb _ _ <<<"$(awk '{print $2}' "$TMP" | stats)"
read -r mr lr hr nr <<<"$(awk '{printf "%.6f\n", $2 / $1}' "$TMP" | stats)"
awk -v a="$la" -v b="$lb" 'BEGIN {printf "fastest A %.2f  fastest B %.2f\n", a, b}'
awk -v a="$ma" -v b="$mb" 'BEGIN {printf "median A %.2f  median B %.2f\n", a, b}'
awk -v m="$mr" -v n="$nr" -v l="$lr" -v h="$hr" 'BEGIN {printf "ab_median_ratio %.4f  (B/A over %d pairs, range %.4f..%.4f)\n", m, n, l, h}'
