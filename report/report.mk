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
DRIVERS := $(patsubst $(BIN)/validate_%,%,$(wildcard $(BIN)/validate_*))
# make -j starts prerequisites in the order listed: the longest drivers of
# the quick tier first (by their wall times, longest first), so
# that the short ones fill the other core at the end instead of the longest
# starting last.
LONGEST_FIRST := transport_air work_precision_transport saturation density_sweep transport_water sensitivity extremes work_precision
ORDERED := $(filter $(DRIVERS),$(LONGEST_FIRST)) $(filter-out $(LONGEST_FIRST),$(DRIVERS))

.PHONY: report bless $(addprefix run-,$(DRIVERS))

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
	   echo "$$start $$(date +%s.%N)" | awk '{printf "%.2f\n", $$2-$$1}' > $(R)/$*/wall_s; \
	   echo $(COMMIT) > $(R)/$*/commit; echo $(TIER) > $(R)/$*/tier; echo $$rc > $(R)/$*/exit_code; \
	   grep -E '^(PASS|FAIL|DIFFERS) ' $(R)/$*/log.txt | sed 's/^/  /' || true; \
	   [ $$rc -le 1 ] || { echo "  $* crashed (exit $$rc), see $(R)/$*/log.txt"; tail -5 $(R)/$*/log.txt; }; \
	   cd $(R)/$* && for g in *.gp; do [ -f "$$g" ] || continue; gnuplot "$$g" >> gnuplot.log 2>&1 || echo "  gnuplot failed on $*/$$g"; done; \
	 fi

bless:
	@$(BIN)/bless_reference_curves $(CURDIR)/data/blessed
