# The two commands of the README, and a few helpers. Every target installs what is missing first.
#   make run    install, build, and run the default small experiment (jobs/quickstart.toml)
#   make test   install, build, and run the everyday test suite (no `slow`/`paraview`/`slurm`/`mpi`
#               labels: the MPI farm's tests are still being stabilised, run them with make test-mpi)
JOBS ?= $(shell nproc)
BUILD := build/release
BENTHIC := $(BUILD)/jobs/benthic

.PHONY: deps build run test test-mpi test-all bench format clean

deps:
	@./tools/install-deps.sh

build: deps
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

run: build
	@./tools/quickstart.sh $(BENTHIC)

test: build
	@ctest --preset release -j $(JOBS) -LE 'slow|paraview|slurm|mpi' -E 'Resume.KilledAtAnyInstant'

test-mpi: build
	@ctest --preset release -L mpi

test-all: build
	@ctest --preset release -j $(JOBS)

bench: build
	@./tools/run-benchmarks.sh $(BUILD)

format:
	@find engine evo io jobs tests -name '*.cpp' -o -name '*.hpp' | xargs clang-format -i

clean:
	@rm -rf build
