# Thin wrapper over CMake presets. `make run` and `make test` are the two set-up commands.
JOBS ?= $(shell nproc)
LEVEL ?= levels/twin-lakes
DEPS_STAMP := build/.deps-ok

.PHONY: all deps configure build run test test-asan test-fuzz fuzz fuzz-build unit bless format levels big-level clean

all: build

# Installing is idempotent and quiet when everything is present; the stamp skips even the
# package query on later runs (delete it, or `make deps`, to re-check).
$(DEPS_STAMP): scripts/install-deps.sh
	@scripts/install-deps.sh
	@mkdir -p build && touch $@

deps:
	@scripts/install-deps.sh

configure: $(DEPS_STAMP)
	@cmake --preset default >/dev/null

build: configure
	@cmake --build --preset default -j $(JOBS)

# Opens the editor on the default sample level. On a machine with no display it renders the
# level headless and prints where the PNG went.
run: build
	@scripts/run.sh $(LEVEL)

test: build test-asan test-fuzz
	@ctest --preset default -j $(JOBS)

# The pure libraries' unit tests under AddressSanitizer + UndefinedBehaviorSanitizer.
test-asan: $(DEPS_STAMP)
	@cmake --preset asan >/dev/null
	@cmake --build --preset asan -j $(JOBS)
	@ctest --preset asan -j $(JOBS)

# The libFuzzer harnesses (tests/fuzz, docs/reliability.md), built alone in build-fuzz/ with
# clang 14. `make test` runs each for a fixed number of runs from its corpus; `make fuzz` runs
# each for FUZZ_SECONDS, keeping what it finds in build-fuzz/found/NAME/ (crashes beside it).
FUZZ_SECONDS ?= 60
FUZZERS := level_json level_images gltf_asset tool_options

fuzz-build: $(DEPS_STAMP)
	@cmake --preset fuzz >/dev/null
	@cmake --build --preset fuzz --target tarn_fuzzers -j $(JOBS)

test-fuzz: fuzz-build
	@ctest --preset fuzz -j $(JOBS)

fuzz: fuzz-build
	@for f in $(FUZZERS); do \
	  mkdir -p build-fuzz/found/$$f build-fuzz/crashes/$$f && \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/unit/lsan.supp:print_suppressions=0 \
	  build-fuzz/bin/$$f -max_total_time=$(FUZZ_SECONDS) -timeout=60 -rss_limit_mb=2048 \
	    -artifact_prefix=build-fuzz/crashes/$$f/ build-fuzz/found/$$f tests/fuzz/corpus/$$f || exit 1; \
	done

# Re-renders the golden images and traces. Look at every changed PNG before committing.
bless: build
	@scripts/bless-goldens.sh

# Regenerates the sample levels from their generator (the committed files are its output).
levels: build
	@build/bin/tarn-levelgen levels

# The big sample level (4097² samples, 138 surfaces, ~6 MB of PNGs) into build/levels/big-valley:
# generated, never committed, and no test needs it.
big-level: build
	@build/bin/tarn-levelgen --big-level build/levels

format:
	@git ls-files '*.cpp' '*.h' | xargs clang-format -i

clean:
	@rm -rf build build-asan build-fuzz
