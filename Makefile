# rbc2d: the whole study, from raw runs to figures (docs/design.md).
#   make figures        every figure for PROFILE (default quick)
#   make figure-NAME    one figure, e.g. make figure-poiseuille PROFILE=smoke
#   make test           build and run every test (CTest)
#   make test-sanitize  unit and pipeline tests under AddressSanitizer + UndefinedBehaviorSanitizer
#                       (validation runs in the release build only: under the sanitizers its long
#                       runs take most of an hour; the pipeline tests run the same coupled code
#                       on small cases)
#   make test-float     the single-precision build (cmake -DRBC_FLOAT=ON) and its storage test
#   make build          build the stages only
#   make help           the targets, profiles, figures and studies
#   make archive        every finished run of PROFILE into results/PROFILE (the archive, in git)
#   make verify         CASES archived cases rerun and compared with the archive (VERIFY=cheapest)
#   make validate       the seed's claims checked against the runs (figures/PROFILE/validation.md) and
#                       the report figures/PROFILE/index.html (every figure, caption, claims table)
#   make bench          run the benchmarks (build/bin/rbc-bench)
#   make study-NAME     what study/NAME.toml declares it makes (its [[product]] entries: tables,
#                       figures, claims); `make help` lists the studies and what each makes
#   make top-up         after the runs: more seeds for the points whose seeds disagree beyond the
#                       profile's [replicas] target_error (up to max_seeds; runs/PROFILE/seeds.json)
#   make adaptive       make validate and make top-up in turn until no point needs more seeds
#   make submit         the runs of `make validate` as a SLURM job array, then one job for the
#                       fits, figures and claims (SBATCH_OPTIONS: account, time, partition)
#   make fits           the fits that need no runs (the seed's Table 1); a study's fits are
#                       fits/PROFILE/STUDY-{hematocrit,adhesion,viscosity}.json
# Knobs: PROFILE=smoke|quick|paper, JOBS (parallel runs), LAUNCH (prefix for each simulation,
# e.g. LAUNCH="srun -n1 -c1").

PROFILE ?= quick
# Quiet by default: no command lines (VERBOSE=1 shows them), one line per finished case;
# PROGRESS=SECONDS adds each run's own progress lines (named by its case) at that interval.
Q := $(if $(VERBOSE),,@)
PROGRESS ?=
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
# Cases run JOBS at a time (GNU Make >= 4.3 honours -j set here): a coupled step gains nothing
# from a second thread on this machine (docs/performance.md), so cases run side by side.
MAKEFLAGS += -j$(JOBS)
LAUNCH  ?=
BUILD   ?= build
BIN     := $(abspath $(BUILD))/bin
# Where runs, fits and made figures go (default: here; the pipeline test uses a temporary one).
WORK    ?= .
RUNS    := $(WORK)/runs/$(PROFILE)
FITS_DIR := $(WORK)/fits/$(PROFILE)
# Each profile's figures in a folder of their own, so that no report mixes profiles.
FIG_DIR := $(WORK)/figures/$(PROFILE)
PROFILE_FILE := study/profiles/$(PROFILE).toml
ifeq ($(wildcard $(PROFILE_FILE)),)
$(error PROFILE=$(PROFILE): no such profile (profiles: $(basename $(notdir $(wildcard study/profiles/*.toml)))))
endif
# The results archive (results/PROFILE/, in git; lib/io/archive.hpp, rules below).
ARCHIVE ?= results/$(PROFILE)
# Seeds beyond the profile's, per point: written by `make top-up`, kept in the archive by `make
# archive`, read by every expansion (the run tree's, else the archive's).
SEEDS_FILE := $(RUNS)/seeds.json
SEEDS_READ := $(firstword $(wildcard $(SEEDS_FILE) $(ARCHIVE)/seeds.json))
# Every study but table1 (which has no runs); `make study-NAME` makes what a study declares
# (its [[product]] entries), or its runs' averages. A figure's runs are those of its study.
STUDIES := $(filter-out table1,$(basename $(notdir $(wildcard study/*.toml))))
# The figures, in the report's order: the studies that say `figure = N` (the seed's figures
# 1-15, then the two validation figures), each drawing the study's own product NAME.pdf.
FIGURES := $(shell for f in study/*.toml; do n=$$(sed -n 's/^figure = \([0-9]*\).*/\1/p' $$f); \
             [ -z "$$n" ] || echo "$$n $$(basename $$f .toml)"; done | sort -n | cut -d' ' -f2)
# The studies a figure draws (one per figure, of the figure's name).
FIGURE_STUDIES := $(FIGURES)

# An unknown figure or study is refused before anything is built.
UNKNOWN_STUDIES := $(filter-out $(STUDIES),$(patsubst study-%,%,$(filter study-%,$(MAKECMDGOALS))))
ifneq ($(UNKNOWN_STUDIES),)
$(error no study $(UNKNOWN_STUDIES) (studies: $(STUDIES)))
endif
UNKNOWN_FIGURES := $(filter-out $(FIGURES),$(patsubst figure-%,%,$(filter figure-%,$(MAKECMDGOALS))))
ifneq ($(UNKNOWN_FIGURES),)
$(error no figure $(UNKNOWN_FIGURES) (figures: $(FIGURES)))
endif

# Debian 12 packages the project needs (installed with apt-get when missing).
PACKAGES := cmake g++ make libeigen3-dev libhdf5-dev libgsl-dev gnuplot-nox libcli11-dev \
            libtomlplusplus-dev nlohmann-json3-dev libfmt-dev libgtest-dev libgmock-dev \
            libbenchmark-dev

.PHONY: help archive verify all build deps test test-sanitize test-float figures fits validate top-up adaptive submit bench clean clean-runs $(FIGURES:%=figure-%) $(STUDIES:%=study-%)
# Goals that read no study (the fragments are included for every other goal).
BUILD_GOALS := all help deps build test test-sanitize test-float bench clean clean-runs
.DELETE_ON_ERROR:

all: build

# What there is to make, read from the files: profiles, figures, studies.
help:
	@echo "targets:  build test figures figure-NAME study-NAME validate fits archive verify bench top-up adaptive submit"
	@echo "knobs:    PROFILE (default quick) JOBS (default: cores) LAUNCH (a prefix for each simulation) WORK (where runs go)"
	@echo "          VERBOSE=1 (show the commands) PROGRESS=SECONDS (each run's progress lines)"
	@echo "profiles: $(basename $(notdir $(wildcard study/profiles/*.toml)))"
	@echo "figures:  $(FIGURES)"
	@echo "studies (make study-NAME; study/NAME.toml):"
	@for s in $(STUDIES); do f=study/$$s.toml; printf '  %-26s %s\n' "$$(basename $$f .toml)" \
	  "$$(sed -n 's/^description = "\(.*\)"/\1/p' $$f | head -1)"; \
	  made=$$(sed -n 's/^output = "\(.*\)"/\1/p' $$f | tr '\n' ' '); \
	  [ -z "$$made" ] || printf '  %-26s makes %s\n' "" "$$made"; done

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

# make build: the stages only; make test adds the tests, make bench the benchmark.
STAGES := rbc-study rbc-init rbc-simulate rbc-average rbc-fit rbc-plot rbc-validate rbc-report rbc-archive
ifeq ($(SKIP_BUILD),)
build: deps $(BUILD)/CMakeCache.txt
	$(Q)cmake --build $(BUILD) -j $(JOBS) --target $(STAGES) > $(BUILD)/build.log 2>&1 || \
	  { tail -n 40 $(BUILD)/build.log; echo "build failed: $(BUILD)/build.log" >&2; exit 1; }
	@! grep -q "Building CXX" $(BUILD)/build.log || echo "stages built in $(BIN) (log: $(BUILD)/build.log)"
else
# SKIP_BUILD=1: the binaries in BUILD are current (the pipeline test runs make from inside a
# finished build; building there would race the tests running beside it).
build: ;
endif

test: build
	cmake --build $(BUILD) -j $(JOBS)
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)   # ends with the suite's time by label

build-sanitize/CMakeCache.txt: | deps
	cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRBC_SANITIZE=ON

test-sanitize: deps build-sanitize/CMakeCache.txt
	cmake --build build-sanitize -j $(JOBS)
	cd build-sanitize && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -L 'unit|pipeline'

# The single-precision build (populations in float, docs/performance.md): its storage test.
# (The validation tests assert double round-off, 1e-10 and below; the float build's accuracy is
# measured on Qc/Q0 instead, docs/performance.md.)
build-float/CMakeCache.txt: | deps
	cmake -S . -B build-float -DCMAKE_BUILD_TYPE=Release -DRBC_FLOAT=ON

test-float: deps build-float/CMakeCache.txt
	cmake -S . -B build-float > /dev/null
	cmake --build build-float -j $(JOBS) --target unit_fluid
	OMP_NUM_THREADS=1 build-float/bin/unit_fluid

bench: build
	cmake --build $(BUILD) -j $(JOBS) --target rbc-bench
	$(BIN)/rbc-bench

figures: $(FIGURES:%=figure-%)

# The studies' case lists; rebuilt (with their scene files) when a study or the profile
# changes. Only read when a goal needs runs, so `make test` does not expand studies.
# Every fragment also holds the rules of its study's products (study/NAME.toml [[product]],
# lib/study/products.hpp), read with secondary expansion: a product may read another study's
# runs, whose fragment comes later.
.SECONDEXPANSION:
ifneq ($(filter-out $(BUILD_GOALS),$(MAKECMDGOALS)),)
include $(STUDIES:%=$(RUNS)/%.mk)
endif
# A study's runs that stopped on a guard (their raw.h5.failed), and the avg.json of the others:
# for products that read both ({failed}, {finished}).
failed_runs = $(wildcard $($(1)_CASES:%=%/raw.h5.failed))
finished_runs = $(addsuffix /avg.json,$(filter-out $(patsubst %/raw.h5.failed,%,$(call failed_runs,$(1))),$($(1)_CASES)))

# Keep every run's init.h5 and raw.h5: intermediate to Make (reached through the stage chain
# below), results to us. A pattern, so that it holds whether or not the studies were read (a
# SLURM array task makes one avg.json as its goal), and only these two: a bare `.SECONDARY:`
# made every file secondary, avg.json included, and a run whose avg.json and raw.h5 were
# deleted was not redone while the figures made from it stood. Now a deleted avg.json is
# remade (from raw.h5, or by rerunning the case if raw.h5 is gone too), and a raw.h5 deleted
# alone (to save disk) leaves its avg.json standing. Precious also means Make never deletes
# them on an error or interrupt; it need not, since every stage writes <file>.partial and
# renames it when complete (lib/io/output_file.hpp).
.PRECIOUS: $(RUNS)/%/init.h5 $(RUNS)/%/raw.h5 $(RUNS)/%/extract.h5

$(RUNS)/%.mk: study/%.toml $(PROFILE_FILE) $(SEEDS_READ) $(wildcard $(BIN)/rbc-study) | build
	@mkdir -p $(RUNS)
	$(Q)$(BIN)/rbc-study $< --profile $(PROFILE_FILE) --runs $(RUNS) --seeds $(or $(SEEDS_READ),$(SEEDS_FILE)) --make $@ > /dev/null

# Points whose finished seeds disagree beyond the profile's target get more seeds
# (study/top_up.hpp); the next `make figures` or `make validate` runs only those. Studies in
# turn, so one writer at a time. TOP_UP_STUDIES=adhesion-range tops up that study's points
# instead (then `make adhesion-range` runs them).
TOP_UP_STUDIES ?= $(FIGURE_STUDIES)
top-up: | build
	@mkdir -p $(RUNS)
	@[ -f $(SEEDS_FILE) ] || [ ! -f $(ARCHIVE)/seeds.json ] || cp $(ARCHIVE)/seeds.json $(SEEDS_FILE)
	@for s in $(TOP_UP_STUDIES); do \
	  $(BIN)/rbc-study study/$$s.toml --profile $(PROFILE_FILE) --runs $(RUNS) --seeds $(SEEDS_FILE) --top-up || exit 1; \
	done

# Until a top-up adds nothing: each round runs the new seeds and remakes what depends on them.
adaptive:
	@while :; do \
	  $(MAKE) validate || exit 1; \
	  before=$$(cat $(SEEDS_FILE) 2>/dev/null); \
	  $(MAKE) top-up || exit 1; \
	  [ "$$before" = "$$(cat $(SEEDS_FILE))" ] && break; \
	done

# The stages, chained by files. Binaries are order-only prerequisites: rebuilding the code
# does not rerun finished cases (make clean-runs does); a changed scene does.
$(RUNS)/%/init.h5: $(RUNS)/%/scene.toml | build
	$(Q)$(BIN)/rbc-init $< -o $@ --overwrite

$(RUNS)/%/raw.h5: $(RUNS)/%/init.h5 | build
	@t0=$$(date +%s); \
	$(if $(VERBOSE),echo "$(LAUNCH) $(BIN)/rbc-simulate $< -o $@ ..."; )$(LAUNCH) $(BIN)/rbc-simulate $< -o $@ --overwrite --resume \
	  $(if $(PROGRESS),--progress-every $(PROGRESS),--quiet) && $(call run_done,$*)

# The results archive (results/PROFILE/CASE/, in git; lib/io/archive.hpp): a case archived there
# is not rerun; its averages are taken as they are once rbc-archive finds them made by this
# results version from the scene asked for now (a stale entry is refused, never mixed in). This
# rule comes first, so that it wins wherever an entry exists; deleting the entry reruns the case.
$(RUNS)/%/avg.json: $(ARCHIVE)/%/avg.json $(RUNS)/%/scene.toml | build
	@$(BIN)/rbc-archive restore $< --scene $(RUNS)/$*/scene.toml -o $@ --overwrite

$(RUNS)/%/avg.json: $(RUNS)/%/raw.h5 | build
	$(Q)$(BIN)/rbc-average $< -o $@ --overwrite

# What the membrane and field figures read of a run (lib/io/figure_extract.hpp): from the
# archive where it holds one (checked by the average beside it), else from the run.
$(RUNS)/%/extract.h5: $(ARCHIVE)/%/extract.h5 $(RUNS)/%/scene.toml | build
	@$(BIN)/rbc-archive restore $< --scene $(RUNS)/$*/scene.toml -o $@ --overwrite
$(RUNS)/%/extract.h5: $(RUNS)/%/raw.h5 | build
	$(Q)$(BIN)/rbc-archive extract $< -o $@ --overwrite

# [k/n] CASE  its time  ETA: the runs this make has finished of those it has to make, this one's
# wall time, and the time the rest would take at this make's pace so far (a shell command, in
# the raw.h5 recipe after t0 was set).
run_done = k=$$(( $$(ls $(GOAL_CASES:%=%/raw.h5) 2>/dev/null | wc -l) - $(RAW_AT_START) )); n=$(TO_RUN); \
	  now=$$(date +%s); left=$$(( n > k ? n - k : 0 )); \
	  printf '[%s/%s] %s  %s s  ETA %s min\n' "$$k" "$$n" "$(1)" "$$(( now - t0 ))" \
	    "$$(( ((now - $(MAKE_START)) * left / (k > 0 ? k : 1) + 59) / 60 ))"

$(FIGURES:%=figure-%): figure-%: $(FIG_DIR)/%.pdf

# Fits (rbc-fit): of a study's averages, rebuilt when any of them changes.
fits: $(WORK)/fits/table1.json
$(WORK)/fits/table1.json: study/table1.toml | build
	@mkdir -p $(WORK)/fits
	$(Q)$(BIN)/rbc-fit table1 $< -o $@ --overwrite
$(FITS_DIR)/%-hematocrit.json: $$(addsuffix /avg.json,$$($$*_CASES)) | build
	@mkdir -p $(FITS_DIR)
	$(Q)$(BIN)/rbc-fit hematocrit $^ -o $@ --overwrite
$(FITS_DIR)/%-viscosity.json: $$(addsuffix /avg.json,$$($$*_CASES)) | build
	@mkdir -p $(FITS_DIR)
	$(Q)$(BIN)/rbc-fit viscosity $^ -o $@ --overwrite
$(FITS_DIR)/%-adhesion.json: $(FITS_DIR)/%-hematocrit.json | build
	$(Q)$(BIN)/rbc-fit adhesion $< -o $@ --overwrite

# The seed's claims (docs/design.md): validation.md is the product of the study that declares
# it (it reads the fits and runs of the studies it names); the report draws every figure beside it.
validate: $(FIG_DIR)/index.html
# Every run of the profile's studies, once (for the report's cost).
ALL_RUNS = $(sort $(foreach s,$(FIGURE_STUDIES),$($(s)_CASES)))
# For the line each finished run prints: the cases of the goals (a figure's, a study's, or all
# the figures'), how many of them this make has to run (neither averages nor a run yet), how
# many runs there were when it started, and when.
GOAL_CASES := $(sort $(foreach g,$(MAKECMDGOALS),$($(patsubst study-%,%,$(patsubst figure-%,%,$(g)))_CASES)))
GOAL_CASES := $(or $(GOAL_CASES),$(ALL_RUNS))
RAW_AT_START := $(words $(wildcard $(GOAL_CASES:%=%/raw.h5)))
# (an archived case is restored, not run)
ARCHIVED := $(patsubst $(ARCHIVE)/%/avg.json,$(RUNS)/%/,$(wildcard $(ARCHIVE)/*/avg.json))
TO_RUN := $(words $(filter-out $(ARCHIVED) $(dir $(wildcard $(GOAL_CASES:%=%/raw.h5) $(GOAL_CASES:%=%/avg.json))),$(GOAL_CASES:%=%/)))
MAKE_START := $(shell date +%s)
$(FIG_DIR)/index.html: $(FIG_DIR)/validation.md $(FIGURES:%=$(FIG_DIR)/%.pdf) $(WORK)/fits/table1.json \
                       $(ALL_RUNS:%=%/avg.json) | build
	$(Q)$(BIN)/rbc-report --profile $(PROFILE) --validation $< --table1 $(WORK)/fits/table1.json \
	  -o $@ --overwrite $(FIGURES) --runs $(filter %/avg.json,$^)

# The profile's runs on SLURM: one job array, a task per case (make of its avg.json: init, run,
# averages; one CPU each), then one job, once the whole array has ended, that makes the fits,
# the figures and the claims (make validate). A task reaching its time limit gets SIGTERM two
# minutes before, so its run checkpoints; `make submit` again resumes it, and finished cases
# are found done. SUBMIT_FIGURES="a b" submits only those figures' runs and then makes those
# figures (default: every run, then make validate); tests/slurm/slurm_test.sh submits two
# figures of the smoke profile this way.
SBATCH_OPTIONS ?=
SUBMIT_FIGURES ?=
# Checked while the Makefile is read, before any study is expanded.
ifneq ($(filter-out $(FIGURES),$(SUBMIT_FIGURES)),)
$(error SUBMIT_FIGURES: no figure $(filter-out $(FIGURES),$(SUBMIT_FIGURES)) (figures: $(FIGURES)))
endif
SUBMIT_RUNS = $(if $(SUBMIT_FIGURES),$(sort $(foreach f,$(SUBMIT_FIGURES),$($(f)_CASES))),$(ALL_RUNS))
SUBMIT_GOAL = $(if $(SUBMIT_FIGURES),$(SUBMIT_FIGURES:%=figure-%),validate)
# (sbatch hands the jobs this make's environment: its jobserver is not theirs.)
SUBMIT_MAKE = env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL $(MAKE) -C $(CURDIR) --no-print-directory PROFILE=$(PROFILE) WORK=$(abspath $(WORK)) \
              BUILD=$(abspath $(BUILD)) SKIP_BUILD=1 JOBS=1
submit: | build
	@printf '%s\n' $(SUBMIT_RUNS:%=%/avg.json) > $(RUNS)/submit.list
	@n=$$(wc -l < $(RUNS)/submit.list); \
	array=$$(sbatch --parsable $(SBATCH_OPTIONS) --array=1-$$n --job-name=rbc2d-$(PROFILE) \
	  --ntasks=1 --cpus-per-task=1 --signal=B:TERM@120 --output=$(abspath $(RUNS))/slurm-%A_%a.log \
	  --wrap="exec $(SUBMIT_MAKE) \$$(sed -n \$${SLURM_ARRAY_TASK_ID}p $(abspath $(RUNS))/submit.list)") && \
	final=$$(sbatch --parsable $(SBATCH_OPTIONS) --dependency=afterany:$$array \
	  --job-name=rbc2d-$(PROFILE)-figures --ntasks=1 --cpus-per-task=1 \
	  --output=$(abspath $(RUNS))/slurm-figures-%j.log --wrap="exec $(SUBMIT_MAKE) $(SUBMIT_GOAL)") && \
	echo "submitted $$n runs (job array $$array) and the figures after them (job $$final); logs in $(RUNS)"

# Every finished run of the profile's studies into the archive (make archive); an entry already
# there is kept, and one that differs is reported.
archive: | build
	@fail=0; for c in $(sort $(foreach s,$(STUDIES),$($(s)_CASES))); do \
	  if [ -f $$c/avg.json ]; then $(BIN)/rbc-archive store $$c $(ARCHIVE) > /dev/null || fail=1; fi; \
	done; [ ! -f $(SEEDS_FILE) ] || cp $(SEEDS_FILE) $(ARCHIVE)/seeds.json; \
	echo "$(ARCHIVE): $$(ls -d $(ARCHIVE)/*/ 2>/dev/null | wc -l) cases"; exit $$fail

# make verify CASES=N: N archived cases, at random (VERIFY=cheapest: the N cheapest with cells), rerun from
# their archived scene in $(WORK)/verify and compared with the archive in every field but cost
# and provenance.
CASES ?= 1
VERIFY ?= random
verify: | build
	@cases=$$(if [ "$(VERIFY)" = cheapest ]; then \
	    for d in $(ARCHIVE)/*/; do grep -q '"cells": *[1-9]' $$d/avg.json || continue; \
	      echo "$$(grep -o '"cpu_seconds": *[0-9.e+-]*' $$d/avg.json | grep -o '[0-9.e+-]*$$') $$d"; done \
	      | sort -g | head -n $(CASES) | cut -d' ' -f2; \
	  else ls -d $(ARCHIVE)/*/ 2>/dev/null | shuf -n $(CASES); fi); \
	[ -n "$$cases" ] || { echo "verify: no archived cases in $(ARCHIVE)" >&2; exit 1; }; \
	for d in $$cases; do c=$$(basename $$d); w=$(WORK)/verify/$(PROFILE)/$$c; rm -rf $$w; mkdir -p $$w; \
	  $(BIN)/rbc-init $$d/scene.toml -o $$w/init.h5 && $(LAUNCH) $(BIN)/rbc-simulate $$w/init.h5 -o $$w/raw.h5 --progress-every 0 && \
	  $(BIN)/rbc-average $$w/raw.h5 -o $$w/avg.json && $(BIN)/rbc-archive compare $$d/avg.json $$w/avg.json || \
	  { echo "verify: $$c rerun differs from $(ARCHIVE)/$$c (or did not run)" >&2; exit 1; }; \
	  echo "verified $$c: the rerun equals the archive"; \
	done

clean-runs:
	rm -rf $(RUNS)

clean:
	rm -rf $(BUILD) build-sanitize build-float
