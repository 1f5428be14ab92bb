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
R     := $(BUILD)/report
BIN   := $(BUILD)/validation
DRIVERS := $(patsubst $(BIN)/validate_%,%,$(wildcard $(BIN)/validate_*))

.PHONY: report bless $(addprefix run-,$(DRIVERS))

report: $(addprefix run-,$(DRIVERS))
	@bash report/build_report.sh $(R) $(TIER)

# A driver's verdict (exit code) is recorded, not fatal: the report shows it.
$(addprefix run-,$(DRIVERS)): run-%:
	@$(if $(REUSE_FLAG),,rm -rf $(R)/$* && )mkdir -p $(R)/$*
	@echo "validate: $* ($(TIER) tier)"
	@start=$$(date +%s.%N); \
	 $(BIN)/validate_$* --out $(R)/$* --tier $(TIER) $(REUSE_FLAG) > $(R)/$*/log.txt 2>&1; rc=$$?; \
	 echo $$rc > $(R)/$*/exit_code; \
	 echo "$$start $$(date +%s.%N)" | awk '{printf "%.2f\n", $$2-$$1}' > $(R)/$*/wall_s; \
	 grep -E '^(PASS|FAIL) ' $(R)/$*/log.txt | sed 's/^/  /' || true; \
	 [ $$rc -le 1 ] || { echo "  $* crashed (exit $$rc), see $(R)/$*/log.txt"; tail -5 $(R)/$*/log.txt; }
	@cd $(R)/$* && for g in *.gp; do [ -f "$$g" ] || continue; gnuplot "$$g" >> gnuplot.log 2>&1 || echo "  gnuplot failed on $*/$$g"; done

bless:
	@$(BIN)/bless_reference_curves $(CURDIR)/data/blessed
