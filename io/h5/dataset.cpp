#include "io/h5/dataset.hpp"

#include <functional>
#include <numeric>

#include "io/h5/dataspace.hpp"
#include "io/h5/strings.hpp"

namespace benthic::h5 {
namespace {

std::string row_range(std::size_t first, std::size_t count) {
  return "rows " + std::to_string(first) + ".." + std::to_string(first + count);
}

}  // namespace

std::vector<hsize_t> Dataset::shape() const {
  return Dataspace::of_dataset(*this).dims();
}

std::size_t Dataset::rows() const {
  const std::vector<hsize_t> dims = shape();
  return dims.empty() ? 1 : static_cast<std::size_t>(dims.front());
}

std::size_t Dataset::row_width() const {
  const std::vector<hsize_t> dims = shape();
  if (dims.empty()) return 1;
  return std::accumulate(dims.begin() + 1, dims.end(), std::size_t{1},
                         [](std::size_t a, hsize_t b) { return a * static_cast<std::size_t>(b); });
}

std::string Dataset::stored_type() const {
  const Handle type(check(H5Dget_type(id()), "cannot read the type"), H5Tclose);
  return type_name(type.get());
}

void Dataset::resize_rows(std::size_t rows) const {
  std::vector<hsize_t> dims = shape();
  if (dims.empty()) reject("a scalar has no rows to resize");
  dims.front() = rows;
  check(H5Dset_extent(id(), dims.data()), "cannot resize to " + std::to_string(rows) + " rows");
}

template <Storable T>
void Dataset::write_rows(std::size_t first, std::span<const T> values) const {
  const std::size_t width = row_width();
  if (width == 0 || values.size() % width != 0)
    reject("cannot write " + std::to_string(values.size()) + " values as rows of " +
           std::to_string(width));
  const std::size_t count = values.size() / width;
  if (count == 0) return;
  Dataspace file_space = Dataspace::of_dataset(*this);
  if (first + count > rows()) reject("cannot write " + row_range(first, count) + " beyond the end");
  file_space.select_rows(first, count);
  std::vector<hsize_t> memory_dims = file_space.dims();
  memory_dims.front() = count;
  const Dataspace memory_space = Dataspace::simple(*this, memory_dims);
  herr_t status = 0;
  if constexpr (std::is_same_v<T, std::string>) {
    const std::vector<std::string> copy(values.begin(), values.end());
    const Handle stored(check(H5Dget_type(id()), "cannot read the type"), H5Tclose);
    if (check(H5Tis_variable_str(stored.get()), "cannot read the type") > 0) {
      const std::vector<const char*> pointers = string_pointers(copy);
      status = H5Dwrite(id(), stored.get(), memory_space.id(), file_space.id(), H5P_DEFAULT,
                        pointers.data());
    } else {
      const FixedStrings fixed = fixed_strings(*this, copy, H5Tget_size(stored.get()));
      status = H5Dwrite(id(), fixed.type.get(), memory_space.id(), file_space.id(), H5P_DEFAULT,
                        fixed.buffer.data());
    }
  } else {
    status = H5Dwrite(id(), NativeType<T>::id(), memory_space.id(), file_space.id(), H5P_DEFAULT,
                      values.data());
  }
  check(status, "cannot write " + row_range(first, count));
}

template <Storable T>
void Dataset::write_scalar(const T& value) const {
  if (!Dataspace::of_dataset(*this).is_scalar()) reject("is not a scalar");
  herr_t status = 0;
  if constexpr (std::is_same_v<T, std::string>) {
    const Handle stored(check(H5Dget_type(id()), "cannot read the type"), H5Tclose);
    if (check(H5Tis_variable_str(stored.get()), "cannot read the type") > 0) {
      const char* pointer = value.c_str();
      status = H5Dwrite(id(), stored.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &pointer);
    } else {
      const FixedStrings fixed = fixed_strings(*this, {value}, H5Tget_size(stored.get()));
      status = H5Dwrite(id(), fixed.type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, fixed.buffer.data());
    }
  } else {
    status = H5Dwrite(id(), NativeType<T>::id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &value);
  }
  check(status, "cannot write");
}

template <Storable T>
void Dataset::append_rows(std::span<const T> values, std::size_t count) const {
  const std::size_t width = row_width();
  if (values.size() != count * width)
    reject("cannot append " + std::to_string(values.size()) + " values as " +
           std::to_string(count) + " rows of " + std::to_string(width));
  const std::size_t first = rows();
  resize_rows(first + count);
  if (width > 0) write_rows(first, values);
}

template <Storable T>
void Dataset::append(std::span<const T> values) const {
  const std::size_t width = row_width();
  if (width == 0) reject("rows of width 0 need an explicit row count");
  append_rows(values, values.size() / width);
}

template <Storable T>
std::vector<T> Dataset::read_rows(std::size_t first, std::size_t count) const {
  const Handle stored(check(H5Dget_type(id()), "cannot read the type"), H5Tclose);
  if (!reads_exactly_as<T>(stored.get()))
    reject("is " + type_name(stored.get()) + ", expected " + type_name<T>());
  Dataspace file_space = Dataspace::of_dataset(*this);
  const bool scalar = file_space.is_scalar();
  const std::size_t available = rows();
  if (first + count > available)
    reject("has " + std::to_string(available) + " rows, " + row_range(first, count) +
           " were asked for");
  const std::size_t values = count * row_width();
  if (values == 0) return {};
  std::vector<hsize_t> memory_dims{static_cast<hsize_t>(values)};
  if (!scalar) file_space.select_rows(first, count);
  const Dataspace memory_space =
      scalar ? Dataspace::scalar(*this) : Dataspace::simple(*this, memory_dims);
  auto read = [&](hid_t memory_type, void* buffer) {
    return H5Dread(id(), memory_type, memory_space.id(), file_space.id(), H5P_DEFAULT, buffer);
  };
  const std::string action = "cannot read " + row_range(first, count);
  if constexpr (std::is_same_v<T, std::string>) {
    try {
      return read_strings(*this, stored.get(), values, memory_space.id(), read);
    } catch (const StoreError& e) {
      reject(action + " (" + e.problem() + ")");
    }
  } else {
    std::vector<T> buffer(values);
    check(read(NativeType<T>::id(), buffer.data()), action);
    return buffer;
  }
}

template <Storable T>
std::vector<T> Dataset::read() const {
  return read_rows<T>(0, rows());
}

template <Storable T>
T Dataset::read_scalar() const {
  std::vector<T> values = read<T>();
  if (values.size() != 1)
    reject("holds " + std::to_string(values.size()) + " values where one was expected");
  return std::move(values.front());
}

#define BENTHIC_H5_DATASET(T)                                                    \
  template void Dataset::write_rows<T>(std::size_t, std::span<const T>) const;   \
  template void Dataset::append_rows<T>(std::span<const T>, std::size_t) const;  \
  template void Dataset::append<T>(std::span<const T>) const;                    \
  template void Dataset::write_scalar<T>(const T&) const;                        \
  template std::vector<T> Dataset::read_rows<T>(std::size_t, std::size_t) const; \
  template std::vector<T> Dataset::read<T>() const;                              \
  template T Dataset::read_scalar<T>() const;
BENTHIC_H5_DATASET(std::int8_t)
BENTHIC_H5_DATASET(std::uint8_t)
BENTHIC_H5_DATASET(std::int32_t)
BENTHIC_H5_DATASET(std::uint32_t)
BENTHIC_H5_DATASET(std::int64_t)
BENTHIC_H5_DATASET(std::uint64_t)
BENTHIC_H5_DATASET(double)
BENTHIC_H5_DATASET(std::string)
#undef BENTHIC_H5_DATASET

}  // namespace benthic::h5
