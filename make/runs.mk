# The runs: study fragments, the stage chain, the archive's restores, progress; included by the Makefile after its knobs and lists.

# The studies' case lists; rebuilt (with their scene files) when a study or the profile
# changes. Only read when a goal needs runs, so `make test` does not expand studies.
# Every fragment also holds the rules of its study's products (study/NAME.toml [[product]],
# lib/study/products.hpp), read with secondary expansion: a product may read another study's
# runs, whose fragment comes later.
.SECONDEXPANSION:
ifneq ($(filter-out $(BUILD_GOALS),$(MAKECMDGOALS)),)
include $(STUDIES:%=$(RUNS)/%.mk)
# A case directory deleted by hand (to rerun the case): its study's fragment is remade, which
# writes the scene again (rbc-study writes only what differs), and Make rereads it.
$(foreach s,$(STUDIES),$(if $(filter-out $(wildcard $($(s)_CASES:%=%/scene.toml)),$($(s)_CASES:%=%/scene.toml)),\
  $(eval $(RUNS)/$(s).mk: rescene)))
$(foreach s,$(STUDIES),$(if $(wildcard $(RUNS)/$(s).cases),,$(eval $(RUNS)/$(s).mk: rescene)))
endif
.PHONY: rescene
# A study's cases, or with SO_FAR=1 (make verdicts) those finished so far, in runs/ or the
# archive, so that its products read what there is and nothing is run; case_files: a file of each.
study_cases = $(if $(SO_FAR),$(strip $(foreach c,$($(1)_CASES),$(if $(wildcard $(c)/avg.json $(ARCHIVE)/$(notdir $(c))/avg.json),$(c)))),$($(1)_CASES))
case_files = $(addsuffix /$(1),$(call study_cases,$(2)))
# With SO_FAR=1, the scene files of a study's runs still to finish (not those stopped on a
# guard): given beside the averages, rbc-fit and rbc-validate leave out what they would complete.
pending_scenes = $(if $(SO_FAR),$(addsuffix /scene.toml,$(filter-out $(call study_cases,$(1)) $(patsubst %/raw.h5.failed,%,$(call failed_runs,$(1))),$($(1)_CASES))))
# A study's runs that stopped on a guard (their raw.h5.failed), and the avg.json of the others:
# for products that read both ({failed}, {finished}).
failed_runs = $(wildcard $($(1)_CASES:%=%/raw.h5.failed))
finished_runs = $(addsuffix /avg.json,$(filter-out $(patsubst %/raw.h5.failed,%,$(call failed_runs,$(1))),$(call study_cases,$(1))))

# Keep every run's init.h5 and raw.h5: intermediate to Make (reached through the stage chain
# below), results to us. A pattern, so that it holds whether or not the studies were read (a
# SLURM array task makes one avg.json as its goal), and only these two: a bare `.SECONDARY:`
# made every file secondary, avg.json included, and a run whose avg.json and raw.h5 were
# deleted was not redone while the figures made from it stood. Now a deleted avg.json is
# remade (from raw.h5, or by rerunning the case if raw.h5 is gone too), and a raw.h5 deleted
# alone (to save disk) leaves its avg.json standing. Precious also means Make never deletes
# them on an error or interrupt; it need not, since every stage writes <file>.partial and
# renames it when complete (lib/io/output_file.hpp).
.PRECIOUS: $(RUNS)/%/init.h5 $(RUNS)/%/raw.h5 $(RUNS)/%/extract.h5 $(RUNS)/%/field.h5

$(RUNS)/%.mk: study/%.toml $(PROFILE_FILE) $(SEEDS_READ) $(wildcard $(BIN)/rbc-study) | build
	@mkdir -p $(RUNS)
	$(Q)$(BIN)/rbc-study $< --profile $(PROFILE_FILE) --runs $(RUNS) --seeds $(or $(SEEDS_READ),$(SEEDS_FILE)) --make $@ --cases $(RUNS)/$*.cases > /dev/null
# A study's case list, rewritten by the rule above only when it changes: the products of a study
# depend on it, so that a case added (a top-up's seed) or dropped remakes them even where the
# case's files are older than the product (a run restored from the archive, a seed of another
# study). No prerequisite (a list older than its fragment is current); a missing one remakes the
# fragment (above).
$(RUNS)/%.cases: ;

# Points whose finished seeds disagree beyond the profile's target get more seeds
# (study/top_up.hpp), and so do the points the claims ask more of (each verdict table's
# TABLE.asks.json, the newer of make validate's and make verdicts'); the next `make figures` or
# `make validate` runs only those. Studies in turn, so one writer at a time.
# TOP_UP_STUDIES=adhesion-range tops up that study's points instead (then `make adhesion-range`
# runs them).
TOP_UP_STUDIES ?= $(FIGURE_STUDIES)
top-up: | build
	@mkdir -p $(RUNS)
	@[ -f $(SEEDS_FILE) ] || [ ! -f $(ARCHIVE)/seeds.json ] || cp $(ARCHIVE)/seeds.json $(SEEDS_FILE)
	@# (Studies share points: each line once.)
	@asks=$$(for f in $(sort $(notdir $(wildcard $(FIG_DIR)/*.asks.json $(FIG_DIR)/so-far/*.asks.json))); do \
	  ls -t $(FIG_DIR)/$$f $(FIG_DIR)/so-far/$$f 2>/dev/null | head -1 | sed 's/^/--asks /'; done); \
	for s in $(TOP_UP_STUDIES); do \
	  $(BIN)/rbc-study study/$$s.toml --profile $(PROFILE_FILE) --runs $(RUNS) --seeds $(SEEDS_FILE) --top-up \
	    $$asks > $(RUNS)/top-up.$$s.out || { cat $(RUNS)/top-up.$$s.out; exit 1; }; \
	done; cat $(TOP_UP_STUDIES:%=$(RUNS)/top-up.%.out) | awk '!seen[$$0]++'; rm -f $(TOP_UP_STUDIES:%=$(RUNS)/top-up.%.out)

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

# What the membrane figures (extract.h5) and the streamlines (field.h5) read of a run
# (lib/io/figure_extract.hpp): from the archive where it holds one (checked by the average
# beside it), else from the run.
$(RUNS)/%/extract.h5: $(ARCHIVE)/%/extract.h5 $(RUNS)/%/scene.toml | build
	@$(BIN)/rbc-archive restore $< --scene $(RUNS)/$*/scene.toml -o $@ --overwrite
$(RUNS)/%/extract.h5: $(RUNS)/%/raw.h5 | build
	$(Q)$(BIN)/rbc-archive extract $< -o $@ --overwrite
$(RUNS)/%/field.h5: $(ARCHIVE)/%/field.h5 $(RUNS)/%/scene.toml | build
	@$(BIN)/rbc-archive restore $< --scene $(RUNS)/$*/scene.toml -o $@ --overwrite
$(RUNS)/%/field.h5: $(RUNS)/%/raw.h5 | build
	$(Q)$(BIN)/rbc-archive field $< -o $@ --overwrite

# [k/n] CASE  its time  ETA: the runs this make has finished of those it has to make, this one's
# wall time, and the time the rest would take at this make's pace so far (a shell command, in
# the raw.h5 recipe after t0 was set).
run_done = k=$$(( $$(ls $(GOAL_CASES:%=%/raw.h5) 2>/dev/null | wc -l) - $(RAW_AT_START) )); n=$(TO_RUN); \
	  now=$$(date +%s); left=$$(( n > k ? n - k : 0 )); \
	  printf '[%s/%s] %s  %s s  ETA %s min\n' "$$k" "$$n" "$(1)" "$$(( now - t0 ))" \
	    "$$(( ((now - $(MAKE_START)) * left / (k > 0 ? k : 1) + 59) / 60 ))"

# Every run of the profile's studies, once (for the report's cost).
ALL_RUNS = $(sort $(foreach s,$(FIGURE_STUDIES),$($(s)_CASES)))
# For the line each finished run prints: the cases of the goals (a figure's, a study's, a run's
# own files, or all the figures'), how many of them this make has to run (neither averages nor a run yet), how
# many runs there were when it started, and when.
GOAL_CASES := $(sort $(foreach g,$(MAKECMDGOALS),$($(patsubst study-%,%,$(patsubst figure-%,%,$(g)))_CASES)) \
  $(foreach f,$(filter %/avg.json %/raw.h5 %/extract.h5 %/field.h5,$(MAKECMDGOALS)),$(RUNS)/$(notdir $(patsubst %/,%,$(dir $(f))))))
GOAL_CASES := $(or $(GOAL_CASES),$(ALL_RUNS))
RAW_AT_START := $(words $(wildcard $(GOAL_CASES:%=%/raw.h5)))
# (an archived case is restored, not run)
ARCHIVED := $(patsubst $(ARCHIVE)/%/avg.json,$(RUNS)/%/,$(wildcard $(ARCHIVE)/*/avg.json))
TO_RUN := $(words $(filter-out $(ARCHIVED) $(dir $(wildcard $(GOAL_CASES:%=%/raw.h5) $(GOAL_CASES:%=%/avg.json))),$(GOAL_CASES:%=%/)))
MAKE_START := $(shell date +%s)
