// A dataset: a scalar, a fixed-size array, or an extendible column (1-D) or table (2-D: rows of
// a fixed width) that grows by whole rows. Reads are exact: a dataset is read only as the type
// it was written with (type_name), and only rows that exist.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "io/h5/object.hpp"
#include "io/h5/types.hpp"

namespace benthic::h5 {

class Dataset : public Object {
 public:
  Dataset(Handle handle, std::filesystem::path file, std::string path,
          StringStorage strings = StringStorage::variable)
      : Object(std::move(handle), std::move(file), std::move(path), strings) {}

  std::vector<hsize_t> shape() const;  // empty for a scalar
  std::size_t rows() const;            // the first dimension; 1 for a scalar
  std::size_t row_width() const;       // values per row: the product of the other dimensions
  std::string stored_type() const;     // type_name() of the stored type

  // Appends `rows` rows of row_width() values each (row-major), growing the first dimension.
  template <Storable T>
  void append_rows(std::span<const T> values, std::size_t rows) const;
  // Appends values.size() / row_width() rows (row_width() must be positive).
  template <Storable T>
  void append(std::span<const T> values) const;
  template <Storable T>
  void append(const std::vector<T>& values) const {
    append(std::span<const T>(values));
  }
  // Overwrites `values.size() / row_width()` existing rows from `first`.
  template <Storable T>
  void write_rows(std::size_t first, std::span<const T> values) const;

  // Overwrites the value of a scalar dataset.
  template <Storable T>
  void write_scalar(const T& value) const;

  // Rows [first, first + count), row-major; StoreError when they do not all exist.
  template <Storable T>
  std::vector<T> read_rows(std::size_t first, std::size_t count) const;
  // Every value (a scalar gives one).
  template <Storable T>
  std::vector<T> read() const;
  template <Storable T>
  T read_scalar() const;

  // Truncates (or extends with fill values) the first dimension to `rows`.
  void resize_rows(std::size_t rows) const;
};

}  // namespace benthic::h5
