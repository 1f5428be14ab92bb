#!/usr/bin/env bash
# make validate RESUME=1 at the level of whole drivers (report/report.mk):
# a driver that ended with exit 0 or 1 (claims passed / some failed) in the
# same tier is kept; one that crashed or was killed (exit >= 2), ran in
# another tier or never finished runs again. A fake driver counts its runs.
# Also what report/tier_status.sh (make validate-status) says of it.
# usage: resume_make_test.sh SOURCE_DIR
set -euo pipefail
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/validation"
cat > "$tmp/validation/validate_fake" <<'SH'
#!/bin/sh
echo run >> "$FAKE_COUNT"
exit "${FAKE_RC:-0}"
SH
chmod +x "$tmp/validation/validate_fake"
export FAKE_COUNT="$tmp/count"
: > "$FAKE_COUNT"
fails=0
step() {  # step TIER EXPECTED_RUNS WHAT
  make -s -C "$src" -f report/report.mk BUILD="$tmp" TIER="$1" RESUME=1 run-fake > "$tmp/make.log" 2>&1 || true
  local n
  n=$(wc -l < "$FAKE_COUNT")
  if [ "$n" -ne "$2" ]; then
    echo "FAIL: $3: the driver has run $n times, expected $2"; sed 's/^/  make: /' "$tmp/make.log"; fails=$((fails + 1))
  else
    echo "ok: $3 ($(head -1 "$tmp/make.log"))"
  fi
}
FAKE_RC=0 step quick 1 "first run"
step quick 1 "finished (exit 0) in the same tier: kept"
echo 1 > "$tmp/report/fake/exit_code"
step quick 1 "finished with failing claims (exit 1): kept"
echo 143 > "$tmp/report/fake/exit_code"
step quick 2 "killed (exit 143): run again"
FAKE_RC=3 step full 3 "another tier: run again"
step full 4 "crashed (exit 3, a stated numerical failure of the driver): run again"
rm -f "$tmp/report/fake/exit_code"
FAKE_RC=0 step full 5 "stopped before it ended (no exit_code): run again"
step full 5 "then kept"
# make validate-status reads the same files
status=$(bash "$src/report/tier_status.sh" "$tmp/report" "$tmp/validation")
if echo "$status" | grep -Eq '^fake +full +finished, all claims pass'; then
  echo "ok: tier_status.sh reports the driver as finished"
else
  echo "FAIL: tier_status.sh:"; echo "$status"; fails=$((fails + 1))
fi
echo 143 > "$tmp/report/fake/exit_code"
if bash "$src/report/tier_status.sh" "$tmp/report" | grep -Eq '^fake +full +ended with exit 143: runs again'; then
  echo "ok: tier_status.sh reports a killed driver as to run again"
else
  echo "FAIL: tier_status.sh on a killed driver"; fails=$((fails + 1))
fi
[ "$fails" -eq 0 ] || exit 1
