# The results archive: storing and verifying; included by the Makefile after its knobs and lists.

# Every finished run of the profile's studies into the archive (make archive); an entry already
# there is kept, and one that differs is reported. So is an entry that no study names any more
# (its scene changed with the profile): nothing reads it, and git keeps it once it is removed.
ALL_CASES = $(sort $(foreach s,$(STUDIES),$($(s)_CASES)))
archive: | build
	@fail=0; for c in $(ALL_CASES); do \
	  if [ -f $$c/avg.json ]; then $(BIN)/rbc-archive store $$c $(ARCHIVE) > /dev/null || fail=1; fi; \
	done; [ ! -f $(SEEDS_FILE) ] || { mkdir -p $(ARCHIVE) && cp $(SEEDS_FILE) $(ARCHIVE)/seeds.json; }; \
	echo "$(ARCHIVE): $$(ls -d $(ARCHIVE)/*/ 2>/dev/null | wc -l) cases"; \
	unnamed=$$(for d in $(ARCHIVE)/*/; do [ -d "$$d" ] || continue; n=$$(basename $$d); \
	  case " $(notdir $(ALL_CASES)) " in *" $$n "*) ;; *) echo $$n;; esac; done); \
	[ -z "$$unnamed" ] || echo "$(ARCHIVE): no study of $(PROFILE) names $$(echo $$unnamed | wc -w) of its cases (git rm them):" $$unnamed; \
	exit $$fail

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
