// HDF5's error stack turned into exceptions. The library is told never to print its stack on
// stderr; instead a failed call throws StoreError with the file, the object path and the
// library's own messages, outermost first ("unable to open file; truncated file: eof = 96 ...").
#pragma once

#include <hdf5.h>

#include <filesystem>
#include <string>
#include <string_view>

#include "io/h5/store_error.hpp"

namespace benthic::h5 {

// Turns off the library's automatic printing of errors (idempotent; every File does it first).
void silence_error_printing();

// The messages of the library's current error stack, joined by "; " (empty when there is none),
// and the stack cleared.
std::string take_error_stack();

// Throws StoreError("file", "object", "action (HDF5: messages)").
[[noreturn]] void fail(const std::filesystem::path& file, const std::string& object,
                       std::string_view action);

// `result` when the call succeeded (non-negative), else fail().
template <class Result>
Result check(Result result, const std::filesystem::path& file, const std::string& object,
             std::string_view action) {
  if (result < 0) fail(file, object, action);
  return result;
}

}  // namespace benthic::h5
