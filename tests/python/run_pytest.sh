#!/usr/bin/env bash
# ctest python.pytest: small real runs of the built sedrans (a transport run
# with ParaView snapshots, the same run stopped and resumed, and one run of
# each other scene kind), then pytest python/tests on them.
# usage: run_pytest.sh SEDRANS_EXE SOURCE_DIR PYTHON
set -euo pipefail
exe=$1 src=$2 py=$3
missing=""
for m in numpy pandas pytest matplotlib; do
  "$py" -c "import $m" 2>/dev/null || missing="$missing python3-$m"
done
if [ -n "$missing" ]; then
  echo "SKIP: $py cannot import:$missing (Debian: sudo apt-get install -y$missing, or make deps as root)"
  exit 77
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sedrans_pytest.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
scenes="$src/validation/scenes"
small=(--set grains.count=150 --set grains.length=20 --set grains.relax_time=100 --set transport.duration=20
       --set transport.vtk_interval=2 --set grains.seed=3)
"$exe" run "$scenes/transport_water.toml" --quiet --out "$tmp/transport" "${small[@]}"
"$exe" run "$scenes/transport_water.toml" --quiet --out "$tmp/transport_resumed" "${small[@]}" --stop-after 9
"$exe" run --resume "$tmp/transport_resumed" --quiet
"$exe" run "$scenes/smooth_wall_van_driest.toml" --quiet --out "$tmp/smooth_wall"
"$exe" run "$scenes/static_bed.toml" --quiet --out "$tmp/static_bed"
"$exe" run "$scenes/settling_water.toml" --quiet --out "$tmp/settling"
cd "$src"
SEDRANS_TEST_RUNS="$tmp" MPLBACKEND=Agg PYTHONPATH="$src/python" PYTHONDONTWRITEBYTECODE=1 \
  "$py" -m pytest -q -p no:cacheprovider python/tests
