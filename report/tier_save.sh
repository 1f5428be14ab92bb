#!/usr/bin/env bash
# Keep what a long tier has finished in the repository, so that it survives
# the machine (make validate-save; the full tier is longer than a sitting,
# and a sitting's machine need not outlive it). Copies into STORE
# (data/full_tier/report) what the report and a resumed tier need:
#   - every driver that finished in the tier (exit 0/1): its own files
#     (results, figure data, gnuplot scripts, log, tier, exit code, commit,
#     wall time); of its runs (runs*/...) each run's summary.json,
#     scene.resolved.toml and cpu_s, the tables its gnuplot scripts read, and
#     the other tables of a run whose folder a script reads (so that a rerun
#     of the driver can take the run again: run_point needs both profiles);
#     its kept parts (a folder with a `key` file);
#   - of the others, the complete runs (summary.json with "complete": true)
#     and the kept parts.
# Never stored: checkpoint.bin (binary: a run that was not complete starts
# again in the next sitting), the time series and exchange tables
# (timeseries.dat, exchange.dat, and the step run's series.dat and steps.dat:
# their results are in summary.json and part.json; a part without them runs
# again if its driver does), the rendered images (report.mk renders them
# again) and gnuplot.log. Files already stored with the same content are not
# touched. A finished driver's folder in STORE is pruned to what this save
# selected. STORE/../RUNS.tsv lists every stored run and part with the commit
# of the checkout that saved it (the code it ran at); a run stored by an
# earlier save and unchanged keeps its line.
# usage: tier_save.sh REPORT_DIR STORE_DIR TIER
set -euo pipefail
R=${1:?report folder}
S=${2:?store folder}
TIER=${3:-full}
[ -d "$R" ] || { echo "tier_save: no report folder $R"; exit 1; }
mkdir -p "$S"
changed=$(mktemp)  # the run folders whose summary.json or key this save copies
trap 'rm -f "$changed"' EXIT
copy() {  # copy() SRC_FILE: mirror it under $S, keeping its path below $R
  local rel=${1#"$R"/}
  case "$rel" in
    */checkpoint.bin | */timeseries.dat | */exchange.dat | */series.dat | */steps.dat | *.png | *.svg | */gnuplot.log) return ;;
  esac
  mkdir -p "$S/$(dirname "$rel")"
  cmp -s "$1" "$S/$rel" 2>/dev/null && return
  cp "$1" "$S/$rel"
  case "$rel" in */summary.json | */key) dirname "$rel" >> "$changed" ;; esac
}
finished=0 runs=0 parts=0 pruned=0
for d in "$R"/*/; do
  d=${d%/}
  name=$(basename "$d")
  # a driver that has not run here yet may hold runs made by the job files
  # of make validate-jobs (GNU parallel, Slurm): its complete runs are kept
  [ -f "$d/log.txt" ] || [ -n "$(find "$d" -name summary.json -print -quit)" ] || continue
  if [ "$(cat "$d/tier" 2>/dev/null)" = "$TIER" ] && [ "$(cat "$d/exit_code" 2>/dev/null)" -le 1 ] 2>/dev/null; then
    # its runs only as far as the report and a rerun need them
    keep=$(mktemp)
    while IFS= read -r -d '' f; do
      rel=${f#"$d"/}
      case "$rel" in
        runs*/*/summary.json | runs*/*/scene.resolved.toml | runs*/*/key | runs*/*/part.json | runs*/*/cpu_s) ;;
        # a kept part: a rerun of the driver takes it (the L_sat cases)
        runs*/*) [ -f "$(dirname "$f")/key" ] || grep -qsF "$(dirname "$rel")/" "$d"/*.gp || continue ;;
      esac
      copy "$f"
      case "$rel" in
        */checkpoint.bin | */timeseries.dat | */exchange.dat | */series.dat | */steps.dat | *.png | *.svg | */gnuplot.log) ;;
        *) printf '%s\n' "$name/$rel" >> "$keep" ;;
      esac
    done < <(find "$d" -type f -print0)
    # prune what this save did not select (copy() skips images and the like,
    # so they are never in the store)
    while IFS= read -r -d '' f; do
      rel=${f#"$S"/}
      grep -qxF "$rel" "$keep" || { rm -f "$f"; pruned=$((pruned + 1)); }
    done < <(find "$S/$name" -type f -print0 2>/dev/null)
    find "$S/$name" -mindepth 1 -type d -empty -delete 2>/dev/null || true
    rm -f "$keep"
    finished=$((finished + 1))
    continue
  fi
  # unfinished: its complete runs and kept parts only
  while IFS= read -r -d '' f; do
    grep -q '"complete": true' "$f" || continue
    run=$(dirname "$f")
    while IFS= read -r -d '' g; do copy "$g"; done < <(find "$run" -maxdepth 1 -type f -print0)
    runs=$((runs + 1))
  done < <(find "$d" -name summary.json -print0)
  while IFS= read -r -d '' k; do
    part=$(dirname "$k")
    while IFS= read -r -d '' g; do copy "$g"; done < <(find "$part" -maxdepth 1 -type f -print0)
    parts=$((parts + 1))
  done < <(find "$d" -name key -print0)
done
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
# RUNS.tsv: one line per stored run or part, with the commit it came from
runs_tsv="$(dirname "$S")/RUNS.tsv"
old=$(mktemp)
[ -f "$runs_tsv" ] && tail -n +2 "$runs_tsv" > "$old"
{
  printf 'run\tkind\tcomplete\trun_time_s\tcommit\n'
  while IFS= read -r -d '' f; do
    dir=$(dirname "${f#"$S"/}")
    case "$f" in
      */summary.json)
        kind=run
        complete=$(grep -q '"complete": true' "$f" && echo true || echo false)
        t=$(sed -n 's/^ *"run_time_s": *\([0-9.eE+-]*\).*/\1/p' "$f" | head -1) ;;
      *)
        [ -f "$(dirname "$f")/summary.json" ] && continue
        kind=part complete=true
        t=$(sed -n 's/^ *"run_s": *\([0-9.eE+-]*\).*/\1/p' "$(dirname "$f")/part.json" 2>/dev/null | head -1) ;;
    esac
    [ -n "$t" ] && t=$(awk -v t="$t" 'BEGIN { printf "%.0f", t }')
    if grep -qxF "$dir" "$changed"; then c=$commit
    else c=$(awk -F'\t' -v r="$dir" '$1 == r { print $5 }' "$old" | head -1); fi
    printf '%s\t%s\t%s\t%s\t%s\n' "$dir" "$kind" "$complete" "$t" "${c:-unknown}"
  done < <(find "$S" \( -name summary.json -o -name key \) -path '*/runs*' -print0 | sort -z)
} > "$runs_tsv.tmp" && mv "$runs_tsv.tmp" "$runs_tsv"
rm -f "$old"
kb=$(du -sk "$S" | cut -f1)
echo "tier_save: $finished drivers finished, $runs complete runs and $parts parts of unfinished drivers kept in $S ($kb kB; $pruned stale files of finished drivers removed); $(($(wc -l < "$runs_tsv") - 1)) runs and parts listed in $runs_tsv"
