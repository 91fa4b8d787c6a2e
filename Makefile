# The two commands a new machine needs: `make demo` and `make test`.
# Both run scripts/setup.sh first, which installs missing Debian packages.
JOBS   ?= $(shell nproc)
CMAKE_FLAGS ?=
GCC_DIR   := build
CLANG_DIR := build-clang
# One clang build under ASan + UBSan serves both the sanitizer test suite and
# the fuzzers (-fsanitize=fuzzer-no-link only adds coverage hooks), so CI
# compiles the library three times, not four.
ASAN_DIR  := build-asan
FUZZ_DIR  := $(ASAN_DIR)
FUZZ_SECONDS ?= 60

.PHONY: all setup build build-clang build-asan demo test test-quick test-install test-gallery-page test-asan test-cross test-a64-neon test-farm bench fuzz format clean update-goldens

all: build

setup:
	@scripts/setup.sh

$(GCC_DIR)/CMakeCache.txt:
	@cmake -S . -B $(GCC_DIR) -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=g++ $(CMAKE_FLAGS) >/dev/null

build: setup $(GCC_DIR)/CMakeCache.txt
	@cmake --build $(GCC_DIR) -j $(JOBS)

# Not in CI, not part of `make test` (it installs and starts Slurm, as root):
# a single-node Slurm on this machine renders a small turntable as a 4-task
# job array (examples/farm/slurm_array.sh, --shard auto), and every frame
# must be the bytes of one process (docs/farm.md).
test-farm: build
	@CANOPY=$(GCC_DIR)/canopy scripts/test-farm.sh

$(CLANG_DIR)/CMakeCache.txt:
	@cmake -S . -B $(CLANG_DIR) -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DCANOPY_BENCH=OFF $(CMAKE_FLAGS) >/dev/null

build-clang: setup $(CLANG_DIR)/CMakeCache.txt
	@cmake --build $(CLANG_DIR) -j $(JOBS)

# Only the program, then the default tree in the three styles side by side
# (scripts/demo.sh: demo/*.png and demo/index.html).
demo: setup $(GCC_DIR)/CMakeCache.txt
	@cmake --build $(GCC_DIR) -j $(JOBS) --target canopy
	@CANOPY=$(GCC_DIR)/canopy scripts/demo.sh

# Every test, built by gcc and by clang: the golden images are compared by
# pixel hash, so passing under both proves both compilers give identical pixels.
# Then the whole suite once more under ASan + UBSan, and every fuzz corpus
# replayed with a short smoke run of each target (docs/fuzzing.md). The gcc
# build is also installed into a temporary prefix and a small program built
# against it both ways a user would (`make test-install`), and the gallery's
# page opened in headless Chromium (`make test-gallery-page`). Last,
# every golden on arm64's NEON target under qemu (`make test-a64-neon`: one
# more build, of the library and canopy_golden); the rest of the arm64 and -O
# legs are `make test-cross` (docs/determinism.md), too long for CI.
test: build build-clang build-asan
	@echo "== gcc =="
	@cd $(GCC_DIR) && ctest --output-on-failure -j $(JOBS)
	@echo "== install =="
	@BUILD=$(GCC_DIR) JOBS=$(JOBS) scripts/test-install.sh
	@echo "== gallery page, headless Chromium =="
	@BUILD=$(GCC_DIR) JOBS=$(JOBS) scripts/test-gallery-page.sh
	@echo "== clang =="
	@cd $(CLANG_DIR) && ctest --output-on-failure -j $(JOBS)
	@echo "== clang, ASan + UBSan =="
	@cd $(ASAN_DIR) && ctest --output-on-failure -j $(JOBS)
	@$(MAKE) --no-print-directory fuzz-replay
	@echo "== arm64, NEON, under qemu =="
	@$(MAKE) --no-print-directory test-a64-neon

# gcc only: the quick loop while developing.
test-quick: build
	@cd $(GCC_DIR) && ctest --output-on-failure -j $(JOBS)

# canopy gallery into a temporary folder, its index.html opened in headless
# Chromium: fails when any image on the page does not load; a screenshot of
# the page goes to build/gallery-page.png (scripts/test-gallery-page.sh).
test-gallery-page: build
	@BUILD=$(GCC_DIR) JOBS=$(JOBS) scripts/test-gallery-page.sh

# `cmake --install` of the gcc build into a temporary prefix, then
# tests/install_consumer built against it through find_package(Canopy CONFIG)
# and through pkg-config, run, and compared (scripts/test-install.sh,
# docs/embedding.md). Reuses build/: no second build of the library.
test-install: build
	@BUILD=$(GCC_DIR) JOBS=$(JOBS) scripts/test-install.sh

$(ASAN_DIR)/CMakeCache.txt:
	@cmake -S . -B $(ASAN_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	  -DCANOPY_SANITIZE=ON -DCANOPY_FUZZ=ON -DCANOPY_BENCH=OFF \
	  -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link >/dev/null

build-asan: setup $(ASAN_DIR)/CMakeCache.txt
	@cmake --build $(ASAN_DIR) -j $(JOBS)

# The whole suite once more under AddressSanitizer and UndefinedBehaviorSanitizer.
test-asan: build-asan
	@cd $(ASAN_DIR) && ctest --output-on-failure -j $(JOBS)

# The determinism matrix beyond `make test` (docs/determinism.md): the golden
# scenes (tests/golden/HASHES) on arm64 under qemu with every NEON/SVE/SVE2
# target and vector length, at -O0/-O1/-O2/-O3/-Os with gcc and clang, and
# from a program built with a consumer's flags. One leg or a few:
# `make test-cross LEGS="a64-gcc O0-gcc"` (scripts/test-cross.sh lists them).
LEGS ?=
test-cross:
	@scripts/setup.sh --cross
	@JOBS=$(JOBS) scripts/test-cross.sh $(LEGS)

# The quickest arm64 leg: every golden on arm64's NEON target, under qemu.
test-a64-neon:
	@scripts/setup.sh --cross
	@JOBS=$(JOBS) scripts/test-cross.sh a64-neon

bench: build
	./$(GCC_DIR)/bench/canopy_bench

# Re-render every golden scene, rewrite tests/golden/HASHES (and the PNGs whose
# pixels moved) and write a heat map of each golden that moved, listed at the
# end (scripts/update-goldens.sh; heat maps in $(GCC_DIR)/golden-diff/).
update-goldens: build
	@BUILD=$(GCC_DIR) scripts/update-goldens.sh

# libFuzzer targets (fuzz/, clang): the library under ASan + UBSan, coverage
# reaching into it. See docs/fuzzing.md.
FUZZ_TARGETS := fuzz_obj fuzz_lsystem fuzz_image fuzz_raster fuzz_scene fuzz_render
FUZZ_COMMON  := -rss_limit_mb=2560 -print_final_stats=1
FUZZ_FLAGS   := -timeout=25 $(FUZZ_COMMON)
.PHONY: fuzz-build fuzz-replay fuzz-long

fuzz-build: build-asan

# Each target for FUZZ_SECONDS, one after the other. New inputs go to
# $(FUZZ_DIR)/corpus/<target> (fuzz/corpus is only read); a crash is written
# to $(FUZZ_DIR)/artifacts/ and stops with a non-zero exit.
fuzz: fuzz-build
	@for t in $(FUZZ_TARGETS); do \
	  c=$${t#fuzz_}; mkdir -p $(FUZZ_DIR)/corpus/$$c $(FUZZ_DIR)/artifacts; \
	  echo "== $$t ($(FUZZ_SECONDS) s)"; \
	  $(FUZZ_DIR)/fuzz/$$t $(FUZZ_FLAGS) -max_total_time=$(FUZZ_SECONDS) \
	    -artifact_prefix=$(FUZZ_DIR)/artifacts/$$c- $(FUZZ_DIR)/corpus/$$c fuzz/corpus/$$c || exit 1; \
	done

# Nightly length: every target for FUZZ_LONG_SECONDS (an hour by default),
# FUZZ_LONG_JOBS of them side by side (default: one per core). Each grows
# $(FUZZ_DIR)/corpus/<target> from it and fuzz/corpus/<target>, logs to
# $(FUZZ_DIR)/fuzz-long/<target>.log and writes a crash to
# $(FUZZ_DIR)/artifacts/; at the end one line per target gives its
# executions, and the exit status is non-zero if any target found something.
# A unit slower than FUZZ_LONG_TIMEOUT seconds (wall clock) is a finding: the
# longest legitimate units take about 3 s of CPU under ASan (a ternary tree
# derived 12 steps), and beside other jobs on 2 cores their wall time
# reached 34 s, so the nightly run allows 60 s; a hang is still caught.
FUZZ_LONG_SECONDS ?= 3600
FUZZ_LONG_JOBS    ?= $(JOBS)
FUZZ_LONG_TIMEOUT ?= 60
fuzz-long: fuzz-build
	@mkdir -p $(FUZZ_DIR)/fuzz-long $(FUZZ_DIR)/artifacts
	@echo "== $(words $(FUZZ_TARGETS)) targets, $(FUZZ_LONG_SECONDS) s each, $(FUZZ_LONG_JOBS) at a time"
	@printf '%s\n' $(FUZZ_TARGETS) | xargs -P $(FUZZ_LONG_JOBS) -I{} sh -c ' \
	  t={}; c=$${t#fuzz_}; mkdir -p $(FUZZ_DIR)/corpus/$$c; \
	  if $(FUZZ_DIR)/fuzz/$$t -timeout=$(FUZZ_LONG_TIMEOUT) $(FUZZ_COMMON) -max_total_time=$(FUZZ_LONG_SECONDS) \
	       -artifact_prefix=$(FUZZ_DIR)/artifacts/$$c- $(FUZZ_DIR)/corpus/$$c fuzz/corpus/$$c \
	       >$(FUZZ_DIR)/fuzz-long/$$t.log 2>&1; \
	  then echo "$$t: done"; else echo "$$t: FOUND SOMETHING, see $(FUZZ_DIR)/fuzz-long/$$t.log"; exit 1; fi'; \
	  status=$$?; \
	  for t in $(FUZZ_TARGETS); do \
	    printf '%-14s %s executions, %s new units, peak %s MB\n' $$t \
	      "$$(sed -n 's/^stat::number_of_executed_units: *//p' $(FUZZ_DIR)/fuzz-long/$$t.log)" \
	      "$$(sed -n 's/^stat::new_units_added: *//p' $(FUZZ_DIR)/fuzz-long/$$t.log)" \
	      "$$(sed -n 's/^stat::peak_rss_mb: *//p' $(FUZZ_DIR)/fuzz-long/$$t.log)"; \
	  done; exit $$status

# CI: every corpus file once, then a smoke run of SMOKE_RUNS inputs each from a
# fixed seed, so every CI run does the same bounded work from the same start
# (coverage feedback still varies a little between runs); non-zero on any
# finding.
SMOKE_RUNS ?= 5000
fuzz-replay: fuzz-build
	@for t in $(FUZZ_TARGETS); do \
	  c=$${t#fuzz_}; mkdir -p $(FUZZ_DIR)/replay/$$c $(FUZZ_DIR)/artifacts; \
	  echo "== $$t: replay fuzz/corpus/$$c"; \
	  $(FUZZ_DIR)/fuzz/$$t $(FUZZ_FLAGS) -runs=0 fuzz/corpus/$$c >$(FUZZ_DIR)/replay/$$c.log 2>&1 \
	    || { cat $(FUZZ_DIR)/replay/$$c.log; exit 1; }; \
	  grep -E "INITED|Done" $(FUZZ_DIR)/replay/$$c.log; \
	  echo "== $$t: smoke run, $(SMOKE_RUNS) inputs from seed 1"; \
	  rm -rf $(FUZZ_DIR)/replay/$$c; mkdir -p $(FUZZ_DIR)/replay/$$c; \
	  $(FUZZ_DIR)/fuzz/$$t $(FUZZ_FLAGS) -seed=1 -runs=$(SMOKE_RUNS) -artifact_prefix=$(FUZZ_DIR)/artifacts/$$c- \
	    $(FUZZ_DIR)/replay/$$c fuzz/corpus/$$c >$(FUZZ_DIR)/replay/$$c.log 2>&1 \
	    || { tail -60 $(FUZZ_DIR)/replay/$$c.log; exit 1; }; \
	  grep -E "^#[0-9]+.*(INITED|DONE)|^Done" $(FUZZ_DIR)/replay/$$c.log; \
	done

format:
	@clang-format -i $$(git ls-files '*.hpp' '*.cpp')

clean:
	rm -rf $(GCC_DIR) $(CLANG_DIR) $(ASAN_DIR) build-a64* build-O* build-cross-logs
