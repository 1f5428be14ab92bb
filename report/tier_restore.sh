#!/usr/bin/env bash
# Put the stored state of a long tier (tier_save.sh, data/full_tier/report)
# back into the report folder before make validate TIER=full RESUME=1, so a
# fresh clone continues where the last sitting stopped. A file already in the
# report folder is never overwritten (it is this machine's newer state).
# usage: tier_restore.sh STORE_DIR REPORT_DIR
set -euo pipefail
S=${1:?store folder}
R=${2:?report folder}
[ -d "$S" ] || exit 0
mkdir -p "$R"
n=0
while IFS= read -r -d '' f; do
  rel=${f#"$S"/}
  [ -e "$R/$rel" ] && continue
  mkdir -p "$R/$(dirname "$rel")"
  cp "$f" "$R/$rel"
  n=$((n + 1))
done < <(find "$S" -type f -print0)
echo "tier_restore: $n files of the stored tier state copied into $R"
