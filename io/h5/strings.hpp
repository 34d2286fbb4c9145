// Reading and writing strings through HDF5: variable-length UTF-8 strings are what the store
// writes; fixed-length strings (as other tools may write them) are read too.
#pragma once

#include <hdf5.h>

#include <functional>
#include <string>
#include <vector>

#include "io/h5/object.hpp"

namespace benthic::h5 {

// The C pointers of `values`, as H5Dwrite and H5Awrite take variable-length strings.
std::vector<const char*> string_pointers(const std::vector<std::string>& values);

// `values` as fixed-length strings of `size` bytes (0: the longest value's, at least 1),
// NUL-padded. StoreError (from `where`) when a value is longer than `size`.
struct FixedStrings {
  Handle type;
  std::vector<char> buffer;
};
FixedStrings fixed_strings(const Object& where, const std::vector<std::string>& values,
                           std::size_t size = 0);

// Reads `count` strings stored with `file_type`; `read(memory_type, buffer)` performs the
// H5Dread or H5Aread into `buffer` with that memory type and returns its status.
std::vector<std::string> read_strings(const Object& where, hid_t file_type, std::size_t count,
                                      hid_t space, const std::function<herr_t(hid_t, void*)>& read);

}  // namespace benthic::h5
