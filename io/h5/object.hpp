// What every HDF5 object of the store knows about itself: its identifier, and the file and
// path that name it in error messages.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "io/h5/error.hpp"
#include "io/h5/handle.hpp"

namespace benthic::h5 {

// How the strings written through an object are stored: variable-length (the default, what
// h5py reads as str) or fixed-length, inline in the object's header or data, where HDF5's
// checksums or the store's own cover them. Variable-length strings live in the file's global
// heap, which has no checksum: a damaged heap can crash the HDF5 library, so files that must
// survive damage (checkpoints) store their strings fixed-length.
enum class StringStorage { variable, fixed };

class Object {
 public:
  hid_t id() const { return handle_.get(); }
  const std::filesystem::path& file() const { return file_; }
  const std::string& path() const { return path_; }  // "/individuals/survival"
  StringStorage strings() const { return strings_; }

  // The path of a member of this object (a group's child, an attribute).
  std::string member_path(std::string_view name) const {
    return (path_ == "/" ? "/" : path_ + "/") + std::string(name);
  }
  template <class Result>
  Result check(Result result, std::string_view action) const {
    return h5::check(result, file_, path_, action);
  }
  [[noreturn]] void fail(std::string_view action) const { h5::fail(file_, path_, action); }
  // A problem found by the store itself (no HDF5 error stack).
  [[noreturn]] void reject(const std::string& problem) const {
    throw StoreError(file_, path_, problem);
  }

 protected:
  Object(Handle handle, std::filesystem::path file, std::string path,
         StringStorage strings = StringStorage::variable)
      : handle_(std::move(handle)),
        file_(std::move(file)),
        path_(std::move(path)),
        strings_(strings) {}

  Handle handle_;
  std::filesystem::path file_;
  std::string path_;
  StringStorage strings_;
};

}  // namespace benthic::h5
