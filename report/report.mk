# Runs every validation driver (in parallel under make -j), renders its
# gnuplot scripts and assembles build/report/index.html. Called by the
# top-level `make validate` and `make bless`.
BUILD ?= build
TIER  ?= quick
# RESUME=1: keep each driver's folder and pass --reuse-runs: the drivers that
# sweep scene runs (transport_water, transport_air, density_sweep) take the
# runs already complete for the same scene and resume interrupted ones from
# their checkpoints (a tier longer than one sitting: rerun the same command).
RESUME ?=
REUSE_FLAG := $(if $(filter 1 yes true,$(RESUME)),--reuse-runs,)
# Independent runs a sweep driver may run at a time (--jobs; density_sweep:
# its density ratios in threads). Oversubscribing the cores while other
# drivers run costs little; it keeps them busy when the sweep runs alone.
DRIVER_JOBS ?= 1
R     ?= $(BUILD)/report
# Extra arguments for every driver (make validate BED_SEED=N: --bed-seed N).
DRIVER_ARGS ?=
BIN   := $(BUILD)/validation
ALL_DRIVERS := $(patsubst $(BIN)/validate_%,%,$(wildcard $(BIN)/validate_*))
# ONLY="density_sweep nonerodible": run these drivers only (the other
# drivers' folders in the report folder are left as they are and stay in the
# report); a name that is no driver of this build is an error.
ONLY ?=
ifneq ($(strip $(ONLY)),)
ifneq ($(filter-out $(ALL_DRIVERS),$(ONLY)),)
$(error ONLY: no such driver in $(BIN): $(filter-out $(ALL_DRIVERS),$(ONLY)) (drivers: $(ALL_DRIVERS)))
endif
DRIVERS := $(filter $(ONLY),$(ALL_DRIVERS))
else
DRIVERS := $(ALL_DRIVERS)
endif
# make -j starts prerequisites in the order listed: the longest drivers of
# the quick tier first (by their wall times, longest first), so
# that the short ones fill the other core at the end instead of the longest
# starting last.
LONGEST_FIRST := transport_air work_precision_transport saturation density_sweep transport_water sensitivity adaptive extremes nonerodible work_precision fluctuations
ORDERED := $(filter $(DRIVERS),$(LONGEST_FIRST)) $(filter-out $(LONGEST_FIRST),$(DRIVERS))

.PHONY: report bless jobs $(addprefix run-,$(DRIVERS))

# Drivers that read what other drivers wrote in the same report folder run
# after them (under make -j too): experiments compares the transport sweeps
# with published experiments and runs no simulation of its own.
AFTER_TRANSPORT := experiments
$(addprefix run-,$(filter $(AFTER_TRANSPORT),$(DRIVERS))): $(addprefix run-,$(filter transport_water transport_air,$(DRIVERS)))

report: $(addprefix run-,$(ORDERED))
	@bash report/build_report.sh $(R) $(TIER)

# A driver's verdict (exit code) is recorded, not fatal: the report shows it.
# With RESUME=1 a driver that already finished in this tier (its exit_code
# and tier files, written when it ends, exit 0 or 1: its claims passed or
# some failed) is kept as it is, with the commit it ran at (commit file); one
# that did not finish, crashed or was killed (exit >= 2) runs again, its
# sweep runs reused or resumed (--reuse-runs). A kept driver restored from
# data/full_tier/ (images are not stored) has its figures rendered again,
# except those whose run tables are not stored (figExt's exchange tables).
COMMIT := $(shell git rev-parse --short HEAD 2>/dev/null || echo unknown)
$(addprefix run-,$(DRIVERS)): run-%:
	@$(if $(REUSE_FLAG),,rm -rf $(R)/$* && )mkdir -p $(R)/$*
	@if [ -n "$(REUSE_FLAG)" ] && [ -f $(R)/$*/exit_code ] && [ "$$(cat $(R)/$*/exit_code)" -le 1 ] 2>/dev/null && \
	    [ "$$(cat $(R)/$*/tier 2>/dev/null)" = "$(TIER)" ]; then \
	   echo "validate: $* kept: finished earlier in the $(TIER) tier (exit $$(cat $(R)/$*/exit_code), commit $$(cat $(R)/$*/commit 2>/dev/null), $$(cat $(R)/$*/wall_s) s)"; \
	   cd $(R)/$* && for g in *.gp; do [ -f "$$g" ] && [ ! -f "$${g%.gp}.png" ] || continue; \
	     miss=$$(grep -o "'runs[^']*'" "$$g" | tr -d "'" | sort -u | while read -r f; do [ -f "$$f" ] || echo "$$f"; done | head -2 | tr '\n' ' '); \
	     if [ -n "$$miss" ]; then echo "  $*/$$g not drawn: $$miss... not stored (data/full_tier keeps no time series or exchange tables; rerun the driver to draw it)" | tee -a gnuplot.log; continue; fi; \
	     gnuplot "$$g" >> gnuplot.log 2>&1 || echo "  gnuplot failed on $*/$$g"; done; \
	 else \
	   rm -f $(R)/$*/exit_code $(R)/$*/tier; \
	   echo "validate: $* ($(TIER) tier)"; \
	   start=$$(date +%s.%N); \
	   $(BIN)/validate_$* --out $(R)/$* --tier $(TIER) $(REUSE_FLAG) --jobs $(DRIVER_JOBS) $(DRIVER_ARGS) > $(R)/$*/log.txt 2>&1; rc=$$?; \
	   end=$$(date +%s.%N); echo "$$start $$end" | awk '{printf "%.2f\n", $$2-$$1}' > $(R)/$*/wall_s; \
	   echo "$$start $$end" > $(R)/$*/span; \
	   echo $(COMMIT) > $(R)/$*/commit; echo $(TIER) > $(R)/$*/tier; echo $$rc > $(R)/$*/exit_code; \
	   grep -E '^(PASS|FAIL|DIFFERS|UNRESOLVED) ' $(R)/$*/log.txt | sed 's/^/  /' || true; \
	   [ $$rc -le 1 ] || { echo "  $* crashed (exit $$rc), see $(R)/$*/log.txt"; tail -5 $(R)/$*/log.txt; }; \
	   cd $(R)/$* && for g in *.gp; do [ -f "$$g" ] || continue; gnuplot "$$g" >> gnuplot.log 2>&1 || echo "  gnuplot failed on $*/$$g"; done; \
	 fi

bless:
	@$(BIN)/bless_reference_curves $(CURDIR)/data/blessed

# make validate-jobs: every run of the tier as job files in $(R)/jobs
# (commands.txt, run_parallel.sh, slurm.sbatch; scene/job_files.hpp) instead
# of running it here. Each driver is asked with --list-runs: one whose runs
# are separate `sedrans run`s (transport_water, transport_air, density_sweep,
# work_precision_transport, saturation) lists one command line per run not complete yet,
# writing into the run folder it reads; any other (exit 3) becomes one job
# that runs the whole driver through run-<driver> above (RESUME=1). A driver
# that finished in this tier already is kept, as run-<driver> keeps it. After the jobs, make validate RESUME=1 takes
# the complete runs and kept drivers as they are (--reuse-runs) and renders
# the report. Runs a driver adds after seeing results (density_sweep's extra
# Shields numbers) are not known before: make validate-jobs again lists them.
JOBS_DIR := $(R)/jobs
jobs:
	@mkdir -p $(JOBS_DIR) && rm -f $(JOBS_DIR)/*.runs $(JOBS_DIR)/*.log && : > $(JOBS_DIR)/drivers.txt
	@for d in $(ORDERED); do \
	   if [ -f $(R)/$$d/exit_code ] && [ "$$(cat $(R)/$$d/exit_code)" -le 1 ] 2>/dev/null && \
	      [ "$$(cat $(R)/$$d/tier 2>/dev/null)" = "$(TIER)" ]; then \
	     echo "validate-jobs: $$d: finished in the $(TIER) tier, kept"; continue; \
	   fi; \
	   if echo " $(AFTER_TRANSPORT) " | grep -q " $$d "; then \
	     echo "validate-jobs: $$d: no job (it reads the transport drivers' results: make validate RESUME=1 runs it after the jobs)"; continue; \
	   fi; \
	   mkdir -p $(R)/$$d; \
	   $(BIN)/validate_$$d --out $(R)/$$d --tier $(TIER) --list-runs $(JOBS_DIR)/$$d.runs > $(JOBS_DIR)/$$d.log 2>&1; rc=$$?; \
	   if [ $$rc = 0 ]; then \
	     echo "validate-jobs: $$d: $$(wc -l < $(JOBS_DIR)/$$d.runs) runs to make"; \
	   elif [ $$rc = 3 ]; then \
	     rm -f $(JOBS_DIR)/$$d.runs; \
	     echo "validate-jobs: $$d: one job (the whole driver)"; \
	     echo "make -s -C $(CURDIR) -f report/report.mk BUILD=$(abspath $(BUILD)) TIER=$(TIER) RESUME=1 run-$$d" >> $(JOBS_DIR)/drivers.txt; \
	   else \
	     echo "validate-jobs: $$d could not list its runs (exit $$rc):"; tail -5 $(JOBS_DIR)/$$d.log; exit 1; \
	   fi; \
	 done
	@{ cat $(JOBS_DIR)/drivers.txt; for d in $(ORDERED); do [ ! -f $(JOBS_DIR)/$$d.runs ] || cat $(JOBS_DIR)/$$d.runs; done; } > $(JOBS_DIR)/all.txt
	@$(BIN)/job_files $(JOBS_DIR)/all.txt $(JOBS_DIR) "validation runs of the $(TIER) tier (make validate-jobs TIER=$(TIER))" sedrans-validate-$(TIER)
	@n=$$(wc -l < $(JOBS_DIR)/commands.txt); \
	 if [ $$n = 0 ]; then \
	   echo "validate-jobs: every run of the $(TIER) tier is complete: make validate TIER=$(TIER) RESUME=1 renders the report"; \
	 else \
	   echo "validate-jobs: $$n jobs in $(JOBS_DIR)/commands.txt; run them with"; \
	   echo "  $(JOBS_DIR)/run_parallel.sh          (GNU parallel, here: a job per core; -j N)"; \
	   echo "  sbatch $(abspath $(JOBS_DIR))/slurm.sbatch   (Slurm array, a task per line)"; \
	   echo "then: make validate TIER=$(TIER) RESUME=1"; \
	 fi
