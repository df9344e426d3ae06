# The runs on a SLURM cluster; included by the Makefile after its knobs and lists.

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
