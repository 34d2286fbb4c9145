// A fuzz target: one function that reads bytes as a hostile user's file would be read, and must
// never crash, hang or leak whatever the bytes (an error is thrown as the readers' own exception
// and caught here). Built two ways (tests/fuzz/CMakeLists.txt): with libFuzzer (clang,
// -DBENTHIC_FUZZ=ON), which calls LLVMFuzzerTestOneInput itself, or with mutation_driver.cpp, a
// plain mutation loop that any compiler builds (the default suite's short runs).
#pragma once

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
