# benthic: evolving artificial multicellular organisms in a 3D cell world, at cluster scale.
# Table of contents: one static library per module, dependencies pointing down only:
#   jobs -> io -> evo -> engine   (engine and evo never see MPI or HDF5)
cmake_minimum_required(VERSION 3.25)
project(benthic VERSION 0.2.0 LANGUAGES C CXX)  # C is needed by find_package(HDF5 COMPONENTS C)

option(BENTHIC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BENTHIC_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(BENTHIC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The instruction set of the cluster's oldest node, e.g. x86-64-v3 (AVX2): passed as -march. The
# default (empty) is the portable x86-64 baseline. See docs/benchmarks.md for what it gains and
# how to check that results stay the same to the bit (run the test suite in that build).
set(BENTHIC_ARCH "" CACHE STRING "Target instruction set passed as -march (empty: portable)")
# The hottest kernels (contact forces, GRN step) compiled twice, for the portable baseline and for
# x86-64-v3, the loader picking what the CPU runs (engine/core/cpu_dispatch.hpp); same results.
option(BENTHIC_CPU_DISPATCH "Compile the hottest kernels for x86-64 and x86-64-v3 as well" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Bit-exact results: no fused multiply-add contraction, whatever the optimiser prefers.
add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers -ffp-contract=off)
if(BENTHIC_ARCH)
  add_compile_options(-march=${BENTHIC_ARCH})
endif()
if(NOT BENTHIC_CPU_DISPATCH)
  add_compile_definitions(BENTHIC_NO_CPU_DISPATCH)
endif()
# Fuzz targets built with libFuzzer (clang only; `cmake --preset fuzz`): everything compiled
# with its coverage instrumentation and AddressSanitizer + UndefinedBehaviorSanitizer.
option(BENTHIC_FUZZ "Build the fuzz targets with libFuzzer (clang)" OFF)
if(BENTHIC_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(BENTHIC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Boost 1.74 REQUIRED COMPONENTS serialization)
find_package(CLI11 REQUIRED)
find_package(toml11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

add_subdirectory(engine)
add_subdirectory(evo)
add_subdirectory(io)
add_subdirectory(jobs)

if(BENTHIC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(BENTHIC_BUILD_TESTS OR BENTHIC_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
