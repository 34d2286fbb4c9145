// A dataspace: the shape of a dataset or attribute, or the selection of rows an I/O call reads
// or writes.
#pragma once

#include <hdf5.h>

#include <vector>

#include "io/h5/object.hpp"

namespace benthic::h5 {

class Dataspace {
 public:
  // The scalar dataspace (one element).
  static Dataspace scalar(const Object& where);
  // A simple dataspace of `dims`, extendible up to `max` (the same as dims when empty).
  static Dataspace simple(const Object& where, const std::vector<hsize_t>& dims,
                          const std::vector<hsize_t>& max = {});
  // The dataspace of a dataset or attribute `where`.
  static Dataspace of_dataset(const Object& where);
  static Dataspace of_attribute(const Object& where, hid_t attribute);

  hid_t id() const { return handle_.get(); }
  std::vector<hsize_t> dims() const;
  bool is_scalar() const;
  // Selects `count` whole rows from `first` (a hyperslab along the first dimension).
  void select_rows(hsize_t first, hsize_t count);

 private:
  Dataspace(Handle handle, const Object& where) : handle_(std::move(handle)), where_(&where) {}
  Handle handle_;
  const Object* where_;
};

}  // namespace benthic::h5
