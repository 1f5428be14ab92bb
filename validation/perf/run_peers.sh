#!/usr/bin/env bash
# Peer comparison of the DEM engine (issue 3, "Speed"): sedrans, LAMMPS and
# LIGGGHTS on the same settled bed (build/peer_scene.data, exported by
# build/sedrans_bench), single thread, same contact parameters, dt = t_c/50,
# skin 0.2 d, the same number of steps; runs interleaved, medians reported.
#   usage: bash validation/perf/run_peers.sh [BUILD_DIR] [ROUNDS] [STEPS]
# A peer that is not installed is skipped (and said so). Prints
#   speedup_vs_best_peer X   (= best peer ns/particle-step / sedrans ns/particle-step)
set -u
BUILD=${1:-build}
ROUNDS=${2:-3}
STEPS=${3:-1000}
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

# ns per particle-step from a LAMMPS/LIGGGHTS log: the last "Loop time" line
loop_ns() {
  awk '/^Loop time of/ {t=$4; n=$9; m=$12} END {if (n > 0) printf "%.2f", t/(n*m)*1e9; else print "nan"}' "$1"
}

declare -a S1 S2 LA LI
echo "peer scene: $(grep -m1 atoms "$DATA"), dt = $DT, $STEPS steps, $ROUNDS interleaved rounds"
for r in $(seq 1 "$ROUNDS"); do
  s=$("$BENCH" --time "$DATA" --steps "$STEPS" --threads 1 | awk '/^sedrans_ns_per_particle_step/ {print $2}')
  S1+=("$s")
  line="round $r: sedrans(1t) $s"
  if [ -n "$LMP" ]; then
    (cd "$TMP" && "$LMP" -in "$HERE/peer_lammps.in" -var data "$DATA" -var dt "$DT" -var steps "$STEPS" \
       -log none -screen "$TMP/lammps.out" >/dev/null 2>&1)
    l=$(loop_ns "$TMP/lammps.out"); LA+=("$l"); line="$line  lammps $l"
    [ "$l" = nan ] && { echo "LAMMPS failed:"; tail -5 "$TMP/lammps.out"; }
  fi
  if [ -n "$LIG" ]; then
    (cd "$TMP" && "$LIG" -in "$HERE/peer_liggghts.in" -var data "$DATA" -var dt "$DT" -var steps "$STEPS" \
       -log none -screen "$TMP/liggghts.out" >/dev/null 2>&1)
    g=$(loop_ns "$TMP/liggghts.out"); LI+=("$g"); line="$line  liggghts $g"
    [ "$g" = nan ] && { echo "LIGGGHTS failed:"; tail -5 "$TMP/liggghts.out"; }
  fi
  s2=$("$BENCH" --time "$DATA" --steps "$STEPS" --threads 2 | awk '/^sedrans_ns_per_particle_step/ {print $2}')
  S2+=("$s2"); line="$line  sedrans(2t) $s2"
  echo "$line"
done

median() { printf '%s\n' "$@" | grep -v nan | sort -g | awk '{a[NR]=$1} END {if (NR) print a[int((NR+1)/2)]; else print "nan"}'; }
ms1=$(median "${S1[@]}"); ms2=$(median "${S2[@]}")
echo "ns per particle-step (median of $ROUNDS):"
echo "  sedrans   1 thread   $ms1"
echo "  sedrans   2 threads  $ms2   (2-thread speed-up $(awk -v a="$ms1" -v b="$ms2" 'BEGIN{printf "%.2f", a/b}'))"
best=""
if [ ${#LA[@]} -gt 0 ]; then ml=$(median "${LA[@]}"); echo "  LAMMPS    1 thread   $ml   (ratio $(awk -v a="$ml" -v b="$ms1" 'BEGIN{printf "%.2f", a/b}'))"; best=$ml; fi
if [ ${#LI[@]} -gt 0 ]; then mg=$(median "${LI[@]}"); echo "  LIGGGHTS  1 thread   $mg   (ratio $(awk -v a="$mg" -v b="$ms1" 'BEGIN{printf "%.2f", a/b}'))"
  if [ -z "$best" ] || awk -v a="$mg" -v b="$best" 'BEGIN{exit !(a<b)}'; then best=$mg; fi; fi
if [ -n "$best" ] && [ "$best" != nan ]; then
  echo "speedup_vs_best_peer $(awk -v a="$best" -v b="$ms1" 'BEGIN{printf "%.2f", a/b}')"
else
  echo "speedup_vs_best_peer n/a (no peer ran)"
fi
