# vft top-level entry points. Every target installs missing Debian packages first
# (scripts/install-deps, idempotent and quick when nothing is missing) and configures as needed.
#
#   make demo    build, then run the main job end to end on the embedded defaults
#   make test    build, then the whole test suite, then the unit tests under ASan + UBSan
#   make bench   build (Release) and run the benchmarks in bench/
#   make build   configure and build (RelWithDebInfo) in build/
#   make clean   remove the build trees
#   make format  clang-format every source file in place; make format-check only checks

BUILD       ?= build
ASAN_BUILD  ?= build-asan
BENCH_BUILD ?= build-bench
JOBS        ?= $(shell nproc)
CMAKE_FLAGS ?=

# Open MPI refuses to run as root without these; CI and fresh machines run as root.
export OMPI_ALLOW_RUN_AS_ROOT := 1
export OMPI_ALLOW_RUN_AS_ROOT_CONFIRM := 1
export OMPI_MCA_rmaps_base_oversubscribe := 1

# The tests labelled slurm run against a single-node SLURM on this machine, which
# scripts/slurm-local installs and starts (idempotent); its client commands read SLURM_CONF.
export SLURM_CONF ?= /tmp/slurm-local/etc/slurm.conf

.PHONY: deps build test test-main test-sanitize bench demo clean format format-check lint slurm-local

deps:
	@bash scripts/install-deps

# RelWithDebInfo with line tables only (-g1): backtraces and profiles still name file and line,
# and a unity batch compiles in 8.2 CPU-s instead of 14.4 with full debug information (-g; 7.6
# without any), measured 2026-12-14. Debug sessions that need variables: a Debug tree of your own.
BUILD_CXX_FLAGS ?= -O2 -g1 -DNDEBUG

build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$(BUILD_CXX_FLAGS)" $(CMAKE_FLAGS) >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

test: format-check test-main test-sanitize

test-main: build slurm-local
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

slurm-local:
	@bash scripts/slurm-local

# The sanitizer stage builds only what `ctest -L unit` runs (target vft_unit_tests), at -O0 with
# line tables only (-g1: the stacks in its reports still name file and line). Compiling dominates
# this stage: with ASan, one test file took 12.1 CPU-s at -O1 -g1, 9.6 at -O0 -g1, 10.5 at -O0 -g
# (2026-12-14); the build at -O1 took 21 minutes on 2 cores, its tests 173 s. Asserts stay on.
SANITIZE_CXX_FLAGS ?= -O0 -g1

test-sanitize: deps
	@cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DVFT_SANITIZE=ON \
	  -DCMAKE_CXX_FLAGS_DEBUG="$(SANITIZE_CXX_FLAGS)" -DVFT_BUILD_BENCH=OFF $(CMAKE_FLAGS) >/dev/null
	@cmake --build $(ASAN_BUILD) -j $(JOBS) --target vft_unit_tests
	cd $(ASAN_BUILD) && ctest -L unit --output-on-failure -j $(JOBS)

bench: deps
	@cmake -S . -B $(BENCH_BUILD) -DCMAKE_BUILD_TYPE=Release -DVFT_BUILD_TESTS=OFF \
	  $(CMAKE_FLAGS) >/dev/null
	@cmake --build $(BENCH_BUILD) -j $(JOBS)
	@bash scripts/run-bench $(BENCH_BUILD)

demo: build
	@bash scripts/demo $(BUILD)

format: deps
	@bash scripts/format

format-check: deps
	@bash scripts/format --check

lint: build
	@bash scripts/lint $(BUILD)

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(BENCH_BUILD)
