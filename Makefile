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
#   make progress       per study: its runs, how many have finished (in runs/ or the archive), their cost
#   make verdicts       the claims judged on the runs finished so far, nothing run
#                       (figures/PROFILE/so-far/validation.md and the claim studies' tables)
#   make validate       the seed's claims checked against the runs (figures/PROFILE/validation.md) and
#                       the report figures/PROFILE/index.html (every figure, caption, claims table)
#   make bench          run the benchmarks (build/bin/rbc-bench)
#   make study-NAME     what study/NAME.toml declares it makes (its [[product]] entries: tables,
#                       figures, claims); `make help` lists the studies and what each makes
#   make top-up         after the runs: more seeds for the points whose seeds disagree beyond the
#                       profile's [replicas] target_error, and for those the verdicts ask more of
#                       (up to max_seeds; runs/PROFILE/seeds.json)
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
# (Once: a sub-make, as make verdicts runs, shares its parent's job slots.)
ifeq ($(MAKELEVEL),0)
MAKEFLAGS += -j$(JOBS)
endif
LAUNCH  ?=
BUILD   ?= build
BIN     := $(abspath $(BUILD))/bin
# Where runs, fits and made figures go (default: here; the pipeline test uses a temporary one).
WORK    ?= .
RUNS    := $(WORK)/runs/$(PROFILE)
FITS_DIR := $(WORK)/fits/$(PROFILE)
# Each profile's figures in a folder of their own, so that no report mixes profiles.
FIG_DIR := $(WORK)/figures/$(PROFILE)
# make verdicts (SO_FAR=1) reads only the runs finished so far: its fits and tables go apart.
ifdef SO_FAR
FITS_DIR := $(FITS_DIR)/so-far
FIG_DIR := $(FIG_DIR)/so-far
endif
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
# Every study (study/seed/ holds the seed's numbers, not studies); `make study-NAME` makes what a study declares
# (its [[product]] entries), or its runs' averages. A figure's runs are those of its study.
STUDIES := $(basename $(notdir $(wildcard study/*.toml)))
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

.PHONY: help archive verify progress verdicts all build deps test test-sanitize test-float figures fits validate top-up adaptive submit bench clean clean-runs $(FIGURES:%=figure-%) $(STUDIES:%=study-%)
# Goals that read no study (the fragments are included for every other goal).
BUILD_GOALS := all help deps build test test-sanitize test-float bench clean clean-runs
.DELETE_ON_ERROR:

all: build

# What there is to make, read from the files: profiles, figures, studies.
help:
	@echo "targets:  build test figures figure-NAME study-NAME validate verdicts fits archive verify progress bench top-up adaptive submit"
	@echo "knobs:    PROFILE (default quick) JOBS (default: cores) LAUNCH (a prefix for each simulation) WORK (where runs go)"
	@echo "          VERBOSE=1 (show the commands) PROGRESS=SECONDS (each run's progress lines)"
	@echo "profiles: $(basename $(notdir $(wildcard study/profiles/*.toml)))"
	@echo "figures:  $(FIGURES)"
	@echo "studies (make study-NAME; study/NAME.toml):"
	@for s in $(STUDIES); do f=study/$$s.toml; printf '  %-26s %s\n' "$$(basename $$f .toml)" \
	  "$$(sed -n 's/^description = "\(.*\)"/\1/p' $$f | head -1)"; \
	  made=$$(sed -n 's/^output = "\(.*\)"/\1/p' $$f | tr '\n' ' '); \
	  [ -z "$$made" ] || printf '  %-26s makes %s\n' "" "$$made"; done

# The rules, one file per concern: building and testing, the runs (study fragments, the stage
# chain, restores from the archive), what the runs make, the archive, the cluster.
include make/build.mk make/runs.mk make/products.mk make/archive.mk make/cluster.mk
