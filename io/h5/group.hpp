// A group (the file's root group included): its members, and the datasets the store creates in
// it — extendible compressed columns and tables, fixed arrays and scalars.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "io/h5/dataset.hpp"
#include "io/h5/object.hpp"
#include "io/h5/types.hpp"

namespace benthic::h5 {

class Group : public Object {
 public:
  Group(Handle handle, std::filesystem::path file, std::string path,
        StringStorage strings = StringStorage::variable)
      : Object(std::move(handle), std::move(file), std::move(path), strings) {}

  Group create_group(std::string_view name) const;
  // StoreError naming the group when it is missing or is not a group.
  Group open_group(std::string_view name) const;
  Dataset open_dataset(std::string_view name) const;
  // A direct member of that name exists (group, dataset or any other link).
  bool contains(std::string_view name) const;
  // The names of the direct members, in name order.
  std::vector<std::string> members() const;
  void remove(std::string_view name) const;

  // An empty extendible 1-D column, chunked and compressed (property_lists.hpp).
  template <Storable T>
  Dataset create_column(std::string_view name) const;
  // An empty extendible 2-D table whose rows hold `width` values (width 0 is allowed).
  template <Storable T>
  Dataset create_table(std::string_view name, std::size_t width) const;
  // A fixed-size array of shape `dims` (row-major `values`; dims {values.size()} when empty).
  template <Storable T>
  Dataset write_array(std::string_view name, std::span<const T> values,
                      std::vector<hsize_t> dims = {}) const;
  template <Storable T>
  Dataset write_array(std::string_view name, const std::vector<T>& values,
                      std::vector<hsize_t> dims = {}) const {
    return write_array(name, std::span<const T>(values), std::move(dims));
  }
  template <Storable T>
  Dataset write_scalar(std::string_view name, const T& value) const;

  template <Storable T>
  std::vector<T> read_array(std::string_view name) const {
    return open_dataset(name).read<T>();
  }
  template <Storable T>
  T read_scalar(std::string_view name) const {
    return open_dataset(name).read_scalar<T>();
  }
};

}  // namespace benthic::h5
