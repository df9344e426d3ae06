# What the runs make: figures, fits, the claims and the report; included by the Makefile after its knobs and lists.

figures: $(FIG_DIR)/figures.txt
# make figures' closing summary. It is kept as a file (the figures made, in the report's order),
# so `make --question figures` still says whether work is left, which a phony recipe would not.
$(FIG_DIR)/figures.txt: $(FIGURES:%=$(FIG_DIR)/%.pdf)
	@printf '%s\n' $(notdir $^) > $@
	@echo "figures: $(words $^) in $(FIG_DIR)/ (PDF and PNG; the list: $@); the claims and the report: make validate PROFILE=$(PROFILE)"

$(FIGURES:%=figure-%): figure-%: $(FIG_DIR)/%.pdf

# Fits (rbc-fit): of a study's averages, rebuilt when any of them changes.
fits: $(WORK)/fits/table1.json
$(WORK)/fits/table1.json: study/seed/table1.toml $(BIN)/rbc-fit | build
	@mkdir -p $(WORK)/fits
	$(Q)$(BIN)/rbc-fit table1 $< -o $@ --overwrite
$(FITS_DIR)/%-hematocrit.json: $$(call case_files,avg.json,$$*) $(RUNS)/%.cases $(BIN)/rbc-fit | build
	@mkdir -p $(FITS_DIR)
	$(Q)$(BIN)/rbc-fit hematocrit $(filter %.json,$^) $(call pending_scenes,$*) -o $@ --overwrite
$(FITS_DIR)/%-viscosity.json: $$(call case_files,avg.json,$$*) $(RUNS)/%.cases $(BIN)/rbc-fit | build
	@mkdir -p $(FITS_DIR)
	$(Q)$(BIN)/rbc-fit viscosity $(filter %.json,$^) $(call pending_scenes,$*) -o $@ --overwrite
$(FITS_DIR)/%-adhesion.json: $(FITS_DIR)/%-hematocrit.json $(BIN)/rbc-fit | build
	$(Q)$(BIN)/rbc-fit adhesion $< -o $@ --overwrite

# The seed's claims (docs/design.md): validation.md is the product of the study that declares
# it (it reads the fits and runs of the studies it names); the report draws every figure beside it.
validate: $(FIG_DIR)/index.html
$(FIG_DIR)/index.html: $(FIG_DIR)/validation.md $(FIG_DIR)/figures.txt $(WORK)/fits/table1.json \
                       $(FIG_DIR)/cost.md $(BIN)/rbc-report | build
	$(Q)$(BIN)/rbc-report --profile $(PROFILE) --validation $< --table1 $(WORK)/fits/table1.json \
	  --cost $(FIG_DIR)/cost.md -o $@ --overwrite $(FIGURES)
	@echo "report: $@ (the claims: $<)"

# The cost per study (rbc-archive tally): of the figures' studies and of the studies beyond them
# that judge claims (their products run rbc-validate), whose runs make validate does not make, so
# their rows say how many have finished. make progress prints the table now, finished or not.
CLAIM_STUDIES := $(filter-out $(FIGURES),$(basename $(notdir $(shell grep -l 'rbc-validate' study/*.toml))))
comma := ,
empty :=
space := $(empty) $(empty)
tally = $(BIN)/rbc-archive tally --runs $(RUNS) --archive $(ARCHIVE) --profile $(PROFILE) \
  $(foreach s,$(FIGURE_STUDIES) $(CLAIM_STUDIES),$(s)=$(subst $(space),$(comma),$(strip $(notdir $($(s)_CASES)))))
$(FIG_DIR)/cost.md: $(ALL_RUNS:%=%/avg.json) | build
	@mkdir -p $(FIG_DIR)
	$(Q)$(tally) -o $@ --overwrite
progress: | build
	@$(tally)

# The claims judged on the runs finished so far (in runs/ or the archive), with nothing run: the
# answer of a study that runs over days, as it stands. Its fits and tables go to
# fits/PROFILE/so-far and figures/PROFILE/so-far, apart from the complete study's; a claim study
# one of whose studies ($(s)_READS) has no finished run yet is left out.
so_far_ready = $(if $(strip $(foreach r,$($(1)_READS),$(if $(call study_cases,$(r)),,$(r)))),,yes)
verdicts: | build
	@$(MAKE) --no-print-directory SO_FAR=1 so-far-verdicts
so-far-verdicts: $(if $(call so_far_ready,flux-hematocrit),$(FIG_DIR)/validation.md) \
                 $(foreach s,$(CLAIM_STUDIES),$(if $(call so_far_ready,$(s)),$(FIG_DIR)/$(s).md))
	@$(if $^,echo "verdicts on the runs finished so far: $^",echo "verdicts: no claim's studies have finished runs yet (make progress PROFILE=$(PROFILE))" >&2; exit 1)
.PHONY: verdicts so-far-verdicts
