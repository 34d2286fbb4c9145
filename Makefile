# The two commands of the README, and a few helpers. Every target installs what is missing first.
#   make run    install, build, and run the default small experiment (jobs/quickstart.toml)
#   make test   install (with the test tools: SLURM, ParaView), build, and run the whole default
#               suite: every test but those labelled `slow` (make test-all runs those too)
#   make test-asan  the debug build (AddressSanitizer + UndefinedBehaviorSanitizer): the unit tests
#               and the fuzz targets' short runs (labels unit and fuzz)
#   make install PREFIX=P  build (without installing packages) and install benthic, its job
#               files, scripts and docs under P/bin and P/share/benthic (default /usr/local)
#   make fuzz   the long fuzz run: every fuzz target for FUZZ_RUNS executions (1,000,000), with
#               libFuzzer when clang-14 is installed (docs/bad-input.md)
JOBS ?= $(shell nproc)
BUILD := build/release
BENTHIC := $(BUILD)/jobs/benthic

PREFIX ?= /usr/local

.PHONY: deps test-deps test-quick build run test test-mpi test-all test-asan fuzz bench format clean install

deps:
	@./tools/install-deps.sh

test-deps:
	@./tools/install-deps.sh --test-tools

build: deps
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

run: build
	@./tools/quickstart.sh $(BENTHIC)

# No package installation here: a cluster user without root has the libraries already (README,
# "Building without root on a cluster").
install:
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS) --target benthic
	@cmake --install $(BUILD) --prefix $(PREFIX)

test: test-deps build
	@ctest --preset release -j $(JOBS) -LE slow

test-quick: build
	@ctest --preset release -j $(JOBS) -LE 'slow|paraview|slurm|mpi'

test-mpi: build
	@ctest --preset release -L mpi

test-all: test-deps build
	@ctest --preset release -j $(JOBS)

test-asan: deps
	@cmake --preset debug >/dev/null
	@cmake --build --preset debug -j $(JOBS)
	@ctest --preset debug -j $(JOBS) -L 'unit|fuzz' -LE 'slow|mpi|slurm|paraview'

FUZZ_RUNS ?= 1000000
fuzz: deps
	@./tools/install-deps.sh --fuzz
	@./tools/fuzz.sh $(FUZZ_RUNS)

bench: build
	@./tools/run-benchmarks.sh $(BUILD)

format:
	@find engine evo io jobs tests -name '*.cpp' -o -name '*.hpp' | xargs clang-format -i

clean:
	@rm -rf build
