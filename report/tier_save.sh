#!/usr/bin/env bash
# Keep what a long tier has finished in the repository, so that it survives
# the machine (make validate-save; the full tier takes 8-11 CPU-hours, 4-6
# hours of wall time on this 2-core machine, longer than a sitting, and a
# sitting's machine need not outlive it). Copies into STORE (data/full_tier/report):
#   - every driver that finished in the tier (exit 0/1): its folder, and of
#     its runs/ the files its gnuplot scripts read, each run's summary.json
#     and scene.resolved.toml, and its kept parts whole (a folder with a
#     `key` file);
#   - of the others, the complete runs (summary.json with "complete": true,
#     their scene.resolved.toml and profiles) and the kept parts (a folder
#     with a `key` file: saturation's step run and L_sat cases).
# Left out everywhere: checkpoint.bin (binary, a few MB: a run not complete
# restarts from zero in the next sitting), timeseries.dat (no driver or
# figure reads it from a kept run; the flux statistics are in summary.json),
# the rendered images (*.png, *.svg: report.mk renders them again) and
# gnuplot.log. Files already stored with the same content are not touched.
# A finished driver's folder in STORE is pruned to what this save selected:
# files stored while it was unfinished (complete runs its figures do not
# read) or by an earlier run of it are removed. A sitting's line is appended
# to STORE/../SITTINGS.tsv.
# usage: tier_save.sh REPORT_DIR STORE_DIR TIER
set -euo pipefail
R=${1:?report folder}
S=${2:?store folder}
TIER=${3:-full}
[ -d "$R" ] || { echo "tier_save: no report folder $R"; exit 1; }
mkdir -p "$S"
copy() {  # copy() SRC_FILE: mirror it under $S, keeping its path below $R
  local rel=${1#"$R"/}
  case "$rel" in
    */checkpoint.bin | */timeseries.dat | *.png | *.svg | */gnuplot.log) return ;;
  esac
  mkdir -p "$S/$(dirname "$rel")"
  cmp -s "$1" "$S/$rel" 2>/dev/null || cp "$1" "$S/$rel"
}
finished=0 runs=0 parts=0 pruned=0
for d in "$R"/*/; do
  d=${d%/}
  name=$(basename "$d")
  # a driver that has not run here yet may hold runs made by the job files
  # of make validate-jobs (GNU parallel, Slurm): its complete runs are kept
  [ -f "$d/log.txt" ] || [ -n "$(find "$d" -name summary.json -print -quit)" ] || continue
  if [ "$(cat "$d/tier" 2>/dev/null)" = "$TIER" ] && [ "$(cat "$d/exit_code" 2>/dev/null)" -le 1 ] 2>/dev/null; then
    # its runs/ only as far as the report needs them: the files its gnuplot
    # scripts read, and each run's summary and resolved scene (provenance)
    keep=$(mktemp)
    while IFS= read -r -d '' f; do
      rel=${f#"$d"/}
      case "$rel" in
        runs/*/summary.json | runs/*/scene.resolved.toml | runs/*/key | runs/*/part.json | runs/*/cpu_s) ;;
        # a kept part whole: a rerun of the driver (one of its parts changed)
        # takes the others from it (saturation's step run: 2000 s of CPU)
        runs/*) [ -f "$(dirname "$f")/key" ] || grep -qsF "$rel" "$d"/*.gp || continue ;;
      esac
      copy "$f"
      printf '%s\n' "$name/$rel" >> "$keep"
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
sittings="$(dirname "$S")/SITTINGS.tsv"
[ -f "$sittings" ] || printf 'date\tsaved_at_commit\ttier\tdrivers_finished\truns_complete_in_unfinished\tparts_kept\tstore_kB\n' > "$sittings"
kb=$(du -sk "$S" | cut -f1)
printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(date -u +%Y-%m-%dT%H:%MZ)" "$commit" "$TIER" "$finished" "$runs" "$parts" "$kb" >> "$sittings"
echo "tier_save: $finished drivers finished, $runs complete runs and $parts parts of unfinished drivers kept in $S ($kb kB; $pruned stale files of finished drivers removed)"
