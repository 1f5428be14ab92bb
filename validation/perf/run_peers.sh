#!/usr/bin/env bash
# Peer comparison of the DEM engine: sedrans, LAMMPS and
# LIGGGHTS on the same settled bed (build/peer_scene.data, exported by
# build/sedrans_bench), single thread, same contact parameters, dt = t_c/50,
# skin 0.2 d, the same number of steps; runs interleaved.
#   usage: bash validation/perf/run_peers.sh [BUILD_DIR] [ROUNDS] [STEPS] [BLOCKS]
# Each code, in each round, runs 20 warm-up steps and then BLOCKS timed
# blocks of STEPS steps (LAMMPS/LIGGGHTS: one `run` per block, one "Loop
# time" line each; sedrans: --blocks). Per code we report the median over all
# blocks of all rounds and the fastest block: on a shared machine the fastest
# block is the one least slowed by other tenants, for every code alike.
# A peer that is not installed is skipped (and said so). Prints
#   speedup_vs_best_peer X          (medians: best peer / sedrans)
#   speedup_vs_best_peer_fastest X  (fastest blocks)
#   speedup_vs_best_peer_paired X   (the median over the rounds of each
#                                    round's own ratio of block medians: the
#                                    host drifts between rounds more than
#                                    within one; also for the 2-thread speed-up)
set -u
BUILD=${1:-build}
ROUNDS=${2:-3}
STEPS=${3:-200}
BLOCKS=${4:-5}
HERE=$(cd "$(dirname "$0")" && pwd)
BENCH="$BUILD/sedrans_bench"
DATA="$BUILD/peer_scene.data"
if [ ! -x "$BENCH" ]; then echo "run_peers: $BENCH not built (cmake --build $BUILD --target sedrans_bench)"; exit 1; fi
if [ ! -f "$DATA" ]; then echo "run_peers: $DATA missing; run $BENCH first (it settles and exports the bed)"; exit 1; fi
DATA=$(cd "$(dirname "$DATA")" && pwd)/$(basename "$DATA")
# dt = t_c/50, t_c = pi/sqrt(2k/m - (gamma/m)^2), k = 5000, gamma = 4.7 (pair of grains)
DT=$(awk 'BEGIN{printf "%.10g", atan2(0,-1)/sqrt(2*5000-4.7*4.7)/50}')
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
export OMP_NUM_THREADS=1

LMP=$(command -v lmp || command -v lmp_serial || true)
LIG=$(command -v liggghts || true)
[ -z "$LMP" ] && echo "LAMMPS not installed (apt-get install -y lammps): skipped"
[ -z "$LIG" ] && echo "LIGGGHTS not installed (apt-get install -y liggghts): skipped"

# ns per particle-step of each timed block of a LAMMPS/LIGGGHTS log (every
# "Loop time" line but the first, the warm-up), one per line
loop_ns() {
  awk '/^Loop time of/ {c++; if (c > 1 && $9 > 0) printf "%.2f\n", $4/($9*$12)*1e9}' "$1"
}
# the same for sedrans: its per-block lines
sedrans_blocks() {
  "$BENCH" --time "$DATA" --steps $((STEPS * BLOCKS)) --blocks "$BLOCKS" "$@" --print-blocks |
    awk '/^sedrans_block_ns_per_particle_step/ {print $2}'
}

median() { sort -g | awk '{a[NR]=$1} END {if (NR) print a[int((NR+1)/2)]; else print "nan"}'; }
fastest() { sort -g | head -1; }
short() { median < "$1"; }

: > "$TMP/s1"; : > "$TMP/s0"; : > "$TMP/s2"; : > "$TMP/la"; : > "$TMP/li"; : > "$TMP/pp"; : > "$TMP/p2"
echo "peer scene: $(grep -m1 atoms "$DATA"), dt = $DT, $ROUNDS interleaved rounds of $BLOCKS blocks x $STEPS steps per code"
"$BENCH" --time "$DATA" --steps 1 --blocks 1 | grep -m1 '^machine:'
for r in $(seq 1 "$ROUNDS"); do
  sedrans_blocks --threads 1 > "$TMP/b"; cat "$TMP/b" >> "$TMP/s1"
  r1=$(short "$TMP/b"); rp=""
  line="round $r (block medians): sedrans(1t) $r1"
  # the same engine with a one-level neighbour list (no inner list: every
  # pair within the 0.2 d skin walked every step, as in the peers)
  sedrans_blocks --threads 1 --inner-skin 0 > "$TMP/b"; cat "$TMP/b" >> "$TMP/s0"
  line="$line  sedrans(1t, one-level list) $(short "$TMP/b")"
  if [ -n "$LMP" ]; then
    (cd "$TMP" && "$LMP" -in "$HERE/peer_lammps.in" -var data "$DATA" -var dt "$DT" -var steps "$STEPS" \
       -var blocks "$BLOCKS" -log none -screen "$TMP/lammps.out" >/dev/null 2>&1)
    loop_ns "$TMP/lammps.out" > "$TMP/b"; cat "$TMP/b" >> "$TMP/la"
    if [ -s "$TMP/b" ]; then line="$line  lammps $(short "$TMP/b")"; rp=$(short "$TMP/b"); else echo "LAMMPS failed:"; tail -5 "$TMP/lammps.out"; fi
  fi
  if [ -n "$LIG" ]; then
    (cd "$TMP" && "$LIG" -in "$HERE/peer_liggghts.in" -var data "$DATA" -var dt "$DT" -var steps "$STEPS" \
       -var blocks "$BLOCKS" -log none -screen "$TMP/liggghts.out" >/dev/null 2>&1)
    loop_ns "$TMP/liggghts.out" > "$TMP/b"; cat "$TMP/b" >> "$TMP/li"
    if [ -s "$TMP/b" ]; then
      line="$line  liggghts $(short "$TMP/b")"
      if [ -z "$rp" ] || awk -v a="$(short "$TMP/b")" -v b="$rp" 'BEGIN{exit !(a<b)}'; then rp=$(short "$TMP/b"); fi
    else echo "LIGGGHTS failed:"; tail -5 "$TMP/liggghts.out"; fi
  fi
  OMP_NUM_THREADS=2 sedrans_blocks --threads 2 > "$TMP/b"; cat "$TMP/b" >> "$TMP/s2"
  line="$line  sedrans(2t) $(short "$TMP/b")"
  echo "$line"
  # the round's own ratios (paired: the host drifts between rounds more than within one)
  awk -v a="$r1" -v b="$(short "$TMP/b")" 'BEGIN{printf "%.6f\n", a/b}' >> "$TMP/p2"
  [ -n "$rp" ] && awk -v a="$rp" -v b="$r1" 'BEGIN{printf "%.6f\n", a/b}' >> "$TMP/pp"
done

row() {  # label file
  printf '  %-44s %9s %9s\n' "$1" "$(median < "$2")" "$(fastest < "$2")"
}
echo "ns per particle-step over all blocks:                 median   fastest"
row "sedrans   1 thread" "$TMP/s1"
row "sedrans   1 thread, one-level list (--inner-skin 0)" "$TMP/s0"
row "sedrans   2 threads" "$TMP/s2"
[ -s "$TMP/la" ] && row "LAMMPS    1 thread" "$TMP/la"
[ -s "$TMP/li" ] && row "LIGGGHTS  1 thread" "$TMP/li"
ratio() { awk -v a="$1" -v b="$2" 'BEGIN{printf "%.2f", a/b}'; }
m1=$(median < "$TMP/s1"); f1=$(fastest < "$TMP/s1"); m0=$(median < "$TMP/s0"); f0=$(fastest < "$TMP/s0")
m2=$(median < "$TMP/s2"); f2=$(fastest < "$TMP/s2")
echo "2-thread speed-up: $(ratio "$m1" "$m2") (medians), $(ratio "$f1" "$f2") (fastest blocks), $(ratio "$(median < "$TMP/p2")" 1) (median of the rounds' own ratios)"
bm=""; bf=""
for f in "$TMP/la" "$TMP/li"; do
  [ -s "$f" ] || continue
  m=$(median < "$f"); x=$(fastest < "$f")
  if [ -z "$bm" ] || awk -v a="$m" -v b="$bm" 'BEGIN{exit !(a<b)}'; then bm=$m; fi
  if [ -z "$bf" ] || awk -v a="$x" -v b="$bf" 'BEGIN{exit !(a<b)}'; then bf=$x; fi
done
if [ -n "$bm" ]; then
  [ -s "$TMP/la" ] && echo "ratio LAMMPS/sedrans: $(ratio "$(median < "$TMP/la")" "$m1") (medians), $(ratio "$(fastest < "$TMP/la")" "$f1") (fastest)"
  [ -s "$TMP/li" ] && echo "ratio LIGGGHTS/sedrans: $(ratio "$(median < "$TMP/li")" "$m1") (medians), $(ratio "$(fastest < "$TMP/li")" "$f1") (fastest)"
  echo "speedup_vs_best_peer $(ratio "$bm" "$m1")"
  echo "speedup_vs_best_peer_fastest $(ratio "$bf" "$f1")"
  echo "speedup_vs_best_peer_one_level_list $(ratio "$bm" "$m0")"
  echo "speedup_vs_best_peer_paired $(ratio "$(median < "$TMP/pp")" 1)  (median over the rounds of each round's best peer / sedrans block medians)"
else
  echo "speedup_vs_best_peer n/a (no peer ran)"
fi
