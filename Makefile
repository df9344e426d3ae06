# rbc2d: the whole study, from raw runs to figures (DESIGN.md sec. 4-5).
#   make figures        every figure for PROFILE (default quick)
#   make figure-NAME    one figure, e.g. make figure-poiseuille PROFILE=smoke
#   make test           build and run every test (CTest)
#   make test-sanitize  unit and pipeline tests under AddressSanitizer + UndefinedBehaviorSanitizer
#                       (validation runs in the release build only: under the sanitizers its long
#                       runs take most of an hour; the pipeline tests run the same coupled code
#                       on small cases)
#   make build          build only
#   make validate       the seed's claims checked against the runs (figures/validation.md) and
#                       the report figures/index.html (every figure, caption, claims table)
#   make bench          run the benchmarks (build/bin/rbc-bench)
#   make fits           the fits that need no runs (the seed's Table 1); a study's fits are
#                       fits/PROFILE/STUDY-{hematocrit,adhesion,viscosity}.json
# Knobs: PROFILE=smoke|quick|paper, JOBS (parallel runs), LAUNCH (prefix for each simulation,
# e.g. LAUNCH="srun -n1 -c1").

PROFILE ?= quick
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
# Cases run JOBS at a time (GNU Make >= 4.3 honours -j set here): a coupled step gains nothing
# from a second thread on this machine (docs/performance.md), so cases run side by side.
MAKEFLAGS += -j$(JOBS)
LAUNCH  ?=
BUILD   ?= build
BIN     := $(BUILD)/bin
RUNS    := runs/$(PROFILE)
FITS_DIR := fits/$(PROFILE)
PROFILE_FILE := study/profiles/$(PROFILE).toml
STUDIES := poiseuille single-cell snapshots-dense flux-hematocrit flux-hematocrit-lambda10
FIGURES := poiseuille single-cell snapshots-dense flux-hematocrit flux-hematocrit-lambda10 \
           velocity-hematocrit viscosity-hematocrit viscosity-adhesion concentration-dense

# Debian 12 packages the project needs (installed with apt-get when missing).
PACKAGES := cmake g++ make libeigen3-dev libhdf5-dev libgsl-dev gnuplot-nox libcli11-dev \
            libtomlplusplus-dev nlohmann-json3-dev libfmt-dev libgtest-dev libgmock-dev \
            libbenchmark-dev

.PHONY: all build deps test test-sanitize figures fits validate bench clean clean-runs $(FIGURES:%=figure-%)
.DELETE_ON_ERROR:
# Keep every run file: init.h5 and raw.h5 are intermediate to Make but are results to us.
.SECONDARY:

all: build

deps:
	@missing=$$(for p in $(PACKAGES); do dpkg-query -W -f='$${Status}' $$p 2>/dev/null | \
	  grep -q "install ok installed" || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  if [ "$$(id -u)" != 0 ]; then echo "need root to apt-get install:$$missing" >&2; exit 1; fi; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	fi

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

build-sanitize/CMakeCache.txt: | deps
	cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRBC_SANITIZE=ON

test-sanitize: deps build-sanitize/CMakeCache.txt
	cmake --build build-sanitize -j $(JOBS)
	cd build-sanitize && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -L 'unit|pipeline'

bench: build
	$(BIN)/rbc-bench

figures: $(FIGURES:%=figure-%)

# The studies' case lists; rebuilt (with their scene files) when a study or the profile
# changes. Only read when a goal needs runs, so `make test` does not expand studies.
ifneq ($(filter figures figure-% validate fits/%,$(MAKECMDGOALS)),)
include $(STUDIES:%=$(RUNS)/%.mk)
endif

$(RUNS)/%.mk: study/%.toml $(PROFILE_FILE) | build
	@mkdir -p $(RUNS)
	$(BIN)/rbc-study $< --profile $(PROFILE_FILE) --runs $(RUNS) --make $@ > /dev/null

# The stages, chained by files. Binaries are order-only prerequisites: rebuilding the code
# does not rerun finished cases (make clean-runs does); a changed scene does.
$(RUNS)/%/init.h5: $(RUNS)/%/scene.toml | build
	$(BIN)/rbc-init $< -o $@ --overwrite

$(RUNS)/%/raw.h5: $(RUNS)/%/init.h5 | build
	$(LAUNCH) $(BIN)/rbc-simulate $< -o $@ --overwrite --progress-every 30

$(RUNS)/%/avg.json: $(RUNS)/%/raw.h5 | build
	$(BIN)/rbc-average $< -o $@ --overwrite

figure-poiseuille: figures/poiseuille.pdf
figures/poiseuille.pdf: $(poiseuille_CASES:%=%/avg.json) figures/poiseuille.gp | build
	$(BIN)/rbc-plot poiseuille $(filter %.json,$^) -o $@ --overwrite

figure-single-cell: figures/single-cell.pdf
figures/single-cell.pdf: $(single-cell_CASES:%=%/raw.h5) $(single-cell_CASES:%=%/avg.json) \
                         figures/single-cell.gp | build
	$(BIN)/rbc-plot single-cell $(filter %.h5,$^) -o $@ --overwrite

figure-snapshots-dense: figures/snapshots-dense.pdf
figures/snapshots-dense.pdf: $(snapshots-dense_CASES:%=%/raw.h5) figures/snapshots-dense.gp | build
	$(BIN)/rbc-plot snapshots-dense $(filter %.h5,$^) -o $@ --overwrite

# Observables against phi with error bars (lib/plot/curves_figure.cpp); the flux figures carry
# their optimal-hematocrit fits. Figures 11 and 12 plot the runs of the flux-hematocrit study.
CURVES_GP := figures/curves.gp
figure-flux-hematocrit: figures/flux-hematocrit.pdf
figures/flux-hematocrit.pdf: $(flux-hematocrit_CASES:%=%/avg.json) $(FITS_DIR)/flux-hematocrit-hematocrit.json \
                             figures/flux-hematocrit.gp $(CURVES_GP) | build
	$(BIN)/rbc-plot flux-hematocrit $(filter %.json,$^) -o $@ --overwrite
figure-flux-hematocrit-lambda10: figures/flux-hematocrit-lambda10.pdf
figures/flux-hematocrit-lambda10.pdf: $(flux-hematocrit-lambda10_CASES:%=%/avg.json) \
    $(FITS_DIR)/flux-hematocrit-lambda10-hematocrit.json figures/flux-hematocrit-lambda10.gp $(CURVES_GP) | build
	$(BIN)/rbc-plot flux-hematocrit-lambda10 $(filter %.json,$^) -o $@ --overwrite
figure-velocity-hematocrit: figures/velocity-hematocrit.pdf
figures/velocity-hematocrit.pdf: $(flux-hematocrit_CASES:%=%/avg.json) figures/velocity-hematocrit.gp $(CURVES_GP) | build
	$(BIN)/rbc-plot velocity-hematocrit $(filter %.json,$^) -o $@ --overwrite
figure-viscosity-hematocrit: figures/viscosity-hematocrit.pdf
figures/viscosity-hematocrit.pdf: $(flux-hematocrit_CASES:%=%/avg.json) figures/viscosity-hematocrit.gp $(CURVES_GP) | build
	$(BIN)/rbc-plot viscosity-hematocrit $(filter %.json,$^) -o $@ --overwrite

# Fig. 13 plots the phi = 0.46 runs of flux-hematocrit; Fig. 9 the averages of snapshots-dense.
figure-viscosity-adhesion: figures/viscosity-adhesion.pdf
figures/viscosity-adhesion.pdf: $(filter %_phi0.46_reynolds1/avg.json %_phi0.46_reynolds0.4/avg.json,\
                                  $(flux-hematocrit_CASES:%=%/avg.json)) figures/viscosity-adhesion.gp $(CURVES_GP) | build
	$(BIN)/rbc-plot viscosity-adhesion $(filter %.json,$^) -o $@ --overwrite
figure-concentration-dense: figures/concentration-dense.pdf
figures/concentration-dense.pdf: $(snapshots-dense_CASES:%=%/avg.json) figures/concentration-dense.gp | build
	$(BIN)/rbc-plot concentration-dense $(filter %.json,$^) -o $@ --overwrite

# Fits (rbc-fit): of a study's averages, rebuilt when any of them changes.
fits: fits/table1.json
fits/table1.json: study/table1.toml | build
	@mkdir -p fits
	$(BIN)/rbc-fit table1 $< -o $@ --overwrite
.SECONDEXPANSION:
$(FITS_DIR)/%-hematocrit.json: $$(addsuffix /avg.json,$$($$*_CASES)) | build
	@mkdir -p $(FITS_DIR)
	$(BIN)/rbc-fit hematocrit $^ -o $@ --overwrite
$(FITS_DIR)/%-viscosity.json: $$(addsuffix /avg.json,$$($$*_CASES)) | build
	@mkdir -p $(FITS_DIR)
	$(BIN)/rbc-fit viscosity $^ -o $@ --overwrite
$(FITS_DIR)/%-adhesion.json: $(FITS_DIR)/%-hematocrit.json | build
	$(BIN)/rbc-fit adhesion $< -o $@ --overwrite

# The seed's claims (DESIGN.md sec. 6), from the fits and averages of the studies.
validate: figures/index.html
figures/index.html: figures/validation.md $(FIGURES:%=figures/%.pdf) | build
	$(BIN)/rbc-report --profile $(PROFILE) --validation $< $(FIGURES) -o $@ --overwrite
figures/validation.md: $(FITS_DIR)/flux-hematocrit-hematocrit.json $(FITS_DIR)/flux-hematocrit-adhesion.json \
                       $(FITS_DIR)/flux-hematocrit-viscosity.json $(FITS_DIR)/flux-hematocrit-lambda10-hematocrit.json \
                       $(flux-hematocrit_CASES:%=%/avg.json) $(flux-hematocrit-lambda10_CASES:%=%/avg.json) \
                       $(snapshots-dense_CASES:%=%/avg.json) | build
	$(BIN)/rbc-validate --profile $(PROFILE) -o $@ --overwrite \
	  --flux-fit $(FITS_DIR)/flux-hematocrit-hematocrit.json --adhesion-fit $(FITS_DIR)/flux-hematocrit-adhesion.json \
	  --viscosity-fit $(FITS_DIR)/flux-hematocrit-viscosity.json --lambda10-fit $(FITS_DIR)/flux-hematocrit-lambda10-hematocrit.json \
	  --flux-runs $(flux-hematocrit_CASES:%=%/avg.json) --lambda10-runs $(flux-hematocrit-lambda10_CASES:%=%/avg.json) \
	  --dense-runs $(snapshots-dense_CASES:%=%/avg.json)

clean-runs:
	rm -rf $(RUNS)

clean:
	rm -rf $(BUILD) build-sanitize
