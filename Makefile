# Thin wrapper around CMake/CTest. The two commands a new user runs:
#   make validate   install missing Debian packages, build, write build/report/index.html
#   make test       install missing Debian packages, build, run the unit and regression tests
BUILD  ?= build
JOBS   ?= $(shell nproc 2>/dev/null || echo 2)
TIER   ?= quick
RESUME ?=
# python3-*: the Python package python/ and its tests (python.pytest). VTK's
# Python module (python3-vtk9, large) is optional: the test that reads the
# ParaView files with VTK itself skips without it; CI (.ci/run) installs it.
DEB_PACKAGES := cmake clang libomp-dev g++ make libeigen3-dev libgsl-dev libboost-test-dev libtoml11-dev \
  python3 python3-numpy python3-pandas python3-matplotlib python3-pytest parallel
# make validate renders the figures too; the build and make test do not need it
VALIDATE_PACKAGES := gnuplot-nox
# The compiler of $(BUILD) (make validate, test, bench). Clang by default: its
# vector contact passes are the faster ones, with the same values
# (docs/engine.md, "Compiler"); SEDRANS_CXX=g++ for GCC (a
# fresh BUILD: CMake keeps the compiler of an existing build folder). The
# sanitizer build (make sanitize) uses GCC, so CI runs the tests under both.
SEDRANS_CXX ?= clang++
# yade: the coupled peer (Yade's HydroForceEngine example, validation/perf/run_yade_peer.sh)
BENCH_PACKAGES := lammps liggghts yade
# sedrans' scene of the Yade example's channel (issue 35); the sedrans side of
# the coupled comparison is skipped with a message while it is missing
YADE_PEER_SCENE ?= validation/scenes/channel_peer_yade.toml
REPORT_PACKAGES := chromium

.PHONY: all deps build build-drivers test test-all validate validate-stability validate-jobs validate-status validate-save bench bench-deps bless report-check sanitize fuzz clean help

all: build

help:
	@echo "make validate [TIER=quick|full]     build and write the report to $(BUILD)/report/index.html"
	@echo "make validate TIER=full RESUME=1 keep finished runs, resume interrupted ones (a tier over several sittings)"
	@echo "make validate-stability [ONLY=\"d1 d2\"]  the tier (or these drivers) with Clang, GCC and another bed seed; names claims whose verdict differs"
	@echo "make validate ONLY=\"d1 d2\"       run these drivers only (others' folders in the report are kept)"
	@echo "make validate-jobs TIER=full     write the tier's runs as GNU parallel / Slurm job files ($(BUILD)/report/jobs), run nothing"
	@echo "make validate-status             where a long tier stands: drivers finished, runs to resume, not started"
	@echo "make validate-save               keep the full tier's finished drivers and complete runs in data/full_tier/ (commit it)"
	@echo "make test                        build and run the tests (ctest, label 'slow' excluded)"
	@echo "make ... SEDRANS_CXX=g++ BUILD=build-gcc   the same with GCC instead of Clang"
	@echo "make test-all                    all tests, the slow ones too"
	@echo "make bench                       performance figures (installs the LAMMPS/LIGGGHTS/Yade peers when root)"
	@echo "make bless                       regenerate the stored reference curves in data/ on purpose"
	@echo "make report-check                open the report in headless Chromium, check images and links"
	@echo "make sanitize                    ASan+UBSan build of the unit tests (GCC), run"
	@echo "make fuzz [FUZZ_SECONDS=60]      libFuzzer (clang) on the scene parser and the checkpoint reader, bounded"

# Install what is missing: directly as root, otherwise print the exact line and stop.
define install_missing
	@missing=""; for p in $(1); do dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "ok installed" || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing:$$missing"; \
	    (apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q $$missing) >/dev/null || { echo "apt-get install failed for:$$missing"; exit 1; }; \
	  else \
	    echo "missing Debian packages. Run:"; echo "  sudo apt-get install -y$$missing"; exit 1; \
	  fi; \
	fi
endef

deps:
	$(call install_missing,$(DEB_PACKAGES))

$(BUILD)/CMakeCache.txt: | deps
	CXX=$(SEDRANS_CXX) cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest -LE slow --output-on-failure -j $(JOBS)

test-all: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# validate builds only the drivers (target validation_drivers), not the tests
build-drivers: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS) --target validation_drivers

validate: build-drivers
	$(call install_missing,$(VALIDATE_PACKAGES))
	@if [ "$(TIER)" = full ] && [ -n "$(RESUME)" ]; then bash report/tier_restore.sh $(FULL_STORE) $(BUILD)/report; fi
	$(MAKE) -f report/report.mk BUILD=$(BUILD) TIER=$(TIER) RESUME=$(RESUME) DRIVER_JOBS=$(JOBS) $(if $(REPORT),R=$(REPORT)) \
	  $(if $(ONLY),ONLY="$(ONLY)") $(if $(BED_SEED),DRIVER_ARGS="--bed-seed $(BED_SEED)") -j $(JOBS) report

# Do the verdicts depend on the compiler or the bed? The tier (TIER, quick by
# default) three times: the Clang build, a GCC build (build-gcc), and the
# Clang build with another bed seed (BED_SEED=2, report in
# $(BUILD)/report-seed2); report/compare_verdicts.sh names every claim whose
# verdict differs from the first run: CONTRADICTS (PASS in one, FAIL in the
# other) and, apart, changes to or from UNRESOLVED (a claim within one error
# bar of its bound). Exits non-zero if any claim contradicts. About three
# times the tier's wall time. ONLY="driver ..." runs and compares these
# drivers only (e.g. ONLY="density_sweep nonerodible").
STABILITY_SEED ?= 2
validate-stability:
	-$(MAKE) validate BUILD=$(BUILD) TIER=$(TIER) ONLY="$(ONLY)"
	-$(MAKE) validate BUILD=build-gcc SEDRANS_CXX=g++ TIER=$(TIER) ONLY="$(ONLY)"
	-$(MAKE) validate BUILD=$(BUILD) TIER=$(TIER) ONLY="$(ONLY)" BED_SEED=$(STABILITY_SEED) REPORT=$(BUILD)/report-seed$(STABILITY_SEED)
	@rc=0; export ONLY="$(ONLY)"; \
	bash report/compare_verdicts.sh $(BUILD)/report/results.tsv build-gcc/report/results.tsv clang gcc || rc=1; \
	bash report/compare_verdicts.sh $(BUILD)/report/results.tsv $(BUILD)/report-seed$(STABILITY_SEED)/results.tsv \
	  seed-default seed-$(STABILITY_SEED) || rc=1; \
	exit $$rc

# The runs of a tier handed to a scheduler (docs/sweeps.md): every run the
# drivers would make, not complete yet, as one command line in
# $(BUILD)/report/jobs/commands.txt, with run_parallel.sh (GNU parallel) and
# slurm.sbatch (a Slurm array) beside it; each run writes into the folder its
# driver reads. Then make validate TIER=... RESUME=1 takes them as they are.
validate-jobs: build-drivers
	@if [ "$(TIER)" = full ]; then bash report/tier_restore.sh $(FULL_STORE) $(BUILD)/report; fi
	@$(MAKE) -s -f report/report.mk BUILD=$(BUILD) TIER=$(TIER) jobs

# The full tier is longer than a sitting (and than a machine's life here):
# validate-save keeps its finished drivers and complete runs in the
# repository (data/full_tier/, commit it); make validate TIER=full RESUME=1
# puts them back first (report/tier_restore.sh) and continues.
FULL_STORE := data/full_tier/report
validate-save:
	bash report/tier_save.sh $(BUILD)/report $(FULL_STORE) full

# Where a long tier stands (TIER=full over several sittings): finished
# drivers, runs complete and to resume, drivers not started.
validate-status:
	@bash report/tier_status.sh $(BUILD)/report $(BUILD)/validation

bless: build
	$(MAKE) -f report/report.mk BUILD=$(BUILD) bless

bench-deps:
	-$(call install_missing,$(BENCH_PACKAGES))

bench: build bench-deps
	$(BUILD)/sedrans_bench
	$(BUILD)/sedrans_bench_coupled --bed $(BUILD)/bench_coupled_bed.data
	$(BUILD)/sedrans_bench_coupled --bed $(BUILD)/bench_coupled_bed.data --threads 2
	bash validation/perf/developed_window.sh $(BUILD)
	@if [ -x validation/perf/run_peers.sh ]; then bash validation/perf/run_peers.sh $(BUILD); fi
	bash validation/perf/run_yade_peer.sh $(BUILD) $(YADE_PEER_SCENE)

report-check: validate
	$(call install_missing,$(REPORT_PACKAGES))
	bash report/report_check.sh $(BUILD)/report

sanitize: deps
	CXX=g++ cmake -S . -B $(BUILD)-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSEDRANS_SANITIZE=ON
	cmake --build $(BUILD)-asan -j $(JOBS)
	cd $(BUILD)-asan && ctest -LE slow --output-on-failure -j $(JOBS)

FUZZ_SECONDS ?= 60
# FUZZ_RUNS=N FUZZ_SEED=S: a bounded, repeatable run (CI) instead of a timed one.
# Two targets, one after the other: the scene parser (FUZZ_RUNS inputs, or
# FUZZ_SECONDS) and the checkpoint reader (FUZZ_CKPT_RUNS, default a third of
# FUZZ_RUNS: an input there restores a whole run, ~10x the cost of a scene).
FUZZ_RUNS ?=
FUZZ_CKPT_RUNS ?= $(if $(FUZZ_RUNS),$(shell expr $(FUZZ_RUNS) / 3),)
FUZZ_SEED ?= 0
fuzz: deps
	$(call install_missing,clang libclang-rt-14-dev)
	CC=clang CXX=clang++ cmake -S . -B $(BUILD)-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSEDRANS_FUZZ=ON
	cmake --build $(BUILD)-fuzz -j $(JOBS) --target fuzz_scene fuzz_checkpoint
	mkdir -p $(BUILD)-fuzz/corpus_scene_new $(BUILD)-fuzz/corpus_checkpoint_new
	$(BUILD)-fuzz/tests/fuzz/fuzz_scene $(if $(FUZZ_RUNS),-runs=$(FUZZ_RUNS),-max_total_time=$(FUZZ_SECONDS)) -seed=$(FUZZ_SEED) -max_len=4096 -timeout=10 \
	  $(BUILD)-fuzz/corpus_scene_new tests/fuzz/corpus_scene
	$(BUILD)-fuzz/tests/fuzz/fuzz_checkpoint $(if $(FUZZ_CKPT_RUNS),-runs=$(FUZZ_CKPT_RUNS),-max_total_time=$(FUZZ_SECONDS)) -seed=$(FUZZ_SEED) -max_len=65536 -timeout=10 \
	  $(BUILD)-fuzz/corpus_checkpoint_new tests/fuzz/corpus_checkpoint

clean:
	rm -rf $(BUILD) $(BUILD)-asan $(BUILD)-fuzz
