#!/usr/bin/env bash
# Where a long tier stands (make validate-status): per driver, whether it has
# finished (its tier, exit code, commit and wall time) or not, and for the
# unfinished drivers that keep runs, how many are complete and how many hold
# only a checkpoint (they resume under RESUME=1; a run younger than its first
# checkpoint is not counted) and how many parts are kept (saturation).
# usage: tier_status.sh REPORT_DIR [DRIVER_BIN_DIR]  (with the second, the
# drivers not started yet are listed too)
set -uo pipefail
R=${1:-build/report}
BIN=${2:-}
[ -d "$R" ] || { echo "tier_status: no report folder $R (run make validate first)"; exit 1; }
printf '%-26s %-8s %-44s %s\n' driver tier state runs
for d in "$R"/*/; do
  name=$(basename "$d")
  # a folder without log.txt was restored from data/full_tier/ (its complete
  # runs only): the driver has not run here yet
  [ -f "$d/log.txt" ] || [ -d "$d/runs" ] || continue
  tier=$(cat "$d/tier" 2>/dev/null || echo -)
  if [ -f "$d/exit_code" ]; then
    rc=$(cat "$d/exit_code")
    case "$rc" in
      0) state="finished, all claims pass" ;;
      1) state="finished, some claims fail" ;;
      *) state="ended with exit $rc: runs again" ;;
    esac
    state="$state ($(cat "$d/commit" 2>/dev/null || echo ?), $(cat "$d/wall_s" 2>/dev/null || echo ?) s)"
  elif [ -f "$d/log.txt" ]; then
    state="not finished"
  else
    state="restored, not run here yet"
  fi
  if [ -f "$d/exit_code" ] && [ "$(cat "$d/exit_code")" -le 1 ] 2>/dev/null; then
    printf '%-26s %-8s %s\n' "$name" "$tier" "$state"
    continue
  fi
  complete=0 partial=0
  while IFS= read -r f; do
    run=$(dirname "$f")
    if grep -q '"complete": true' "$f" 2>/dev/null; then complete=$((complete + 1)); else partial=$((partial + 1)); fi
  done < <(find "$d" -name summary.json 2>/dev/null)
  while IFS= read -r f; do
    [ -f "$(dirname "$f")/summary.json" ] || partial=$((partial + 1))
  done < <(find "$d" -name checkpoint.bin 2>/dev/null)
  parts=$(find "$d" -name key 2>/dev/null | wc -l)
  runs=""
  [ $((complete + partial)) -gt 0 ] && runs="$complete complete, $partial to resume"
  [ "$parts" -gt 0 ] && runs="${runs:+$runs; }$parts parts kept"
  printf '%-26s %-8s %-44s %s\n' "$name" "$tier" "$state" "$runs"
done
if [ -n "$BIN" ]; then
  for b in "$BIN"/validate_*; do
    [ -x "$b" ] || continue
    name=${b##*/validate_}
    [ -f "$R/$name/log.txt" ] || [ -d "$R/$name/runs" ] || printf '%-26s %-8s %s\n' "$name" - "not started"
  done
fi
