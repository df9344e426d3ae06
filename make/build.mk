# Building and testing the code; included by the Makefile after its knobs and lists.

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
ifeq ($(SKIP_BUILD),)
build: deps $(BUILD)/CMakeCache.txt
	$(Q)cmake --build $(BUILD) -j $(JOBS) --target stages > $(BUILD)/build.log 2>&1 || \
	  { tail -n 40 $(BUILD)/build.log; echo "build failed: $(BUILD)/build.log" >&2; exit 1; }
	@! grep -q "Building CXX" $(BUILD)/build.log || echo "stages built in $(BIN) (log: $(BUILD)/build.log)"
else
# SKIP_BUILD=1: the binaries in BUILD are current (the pipeline test runs make from inside a
# finished build; building there would race the tests running beside it).
build: ;
endif

# A stage's binary is made by the build. Products depend on the stage that makes them (fits,
# plots, the judge: seconds to redo), so new code remakes them; runs do not (order-only).
$(BIN)/rbc-%: | build ;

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

clean-runs:
	rm -rf $(RUNS)

clean:
	rm -rf $(BUILD) build-sanitize build-float
