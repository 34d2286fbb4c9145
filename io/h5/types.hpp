// Which C++ types the store writes, and their HDF5 memory types: fixed-size integers, double,
// and std::string as variable-length UTF-8 strings. Files are written in the machine's native
// (little-endian) layout; h5py reads them as the numpy dtypes of the same names.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <type_traits>

#include "io/h5/handle.hpp"

namespace benthic::h5 {

template <class T>
struct NativeType;
template <>
struct NativeType<std::int8_t> {
  static hid_t id() { return H5T_NATIVE_INT8; }
};
template <>
struct NativeType<std::uint8_t> {
  static hid_t id() { return H5T_NATIVE_UINT8; }
};
template <>
struct NativeType<std::int32_t> {
  static hid_t id() { return H5T_NATIVE_INT32; }
};
template <>
struct NativeType<std::uint32_t> {
  static hid_t id() { return H5T_NATIVE_UINT32; }
};
template <>
struct NativeType<std::int64_t> {
  static hid_t id() { return H5T_NATIVE_INT64; }
};
template <>
struct NativeType<std::uint64_t> {
  static hid_t id() { return H5T_NATIVE_UINT64; }
};
template <>
struct NativeType<double> {
  static hid_t id() { return H5T_NATIVE_DOUBLE; }
};

// A number type the store can write (the predefined type ids are the library's: never closed).
template <class T>
concept Number = requires {
  NativeType<T>::id();
};

template <class T>
concept Storable = Number<T> || std::is_same_v<T, std::string>;

// A new variable-length UTF-8 string type.
Handle string_type();

// How a stored type reads in messages: "int32", "uint64", "float64", "string", "compound"...
std::string type_name(hid_t type);
// The name of the stored type that `T` is written as ("string" for std::string).
template <Storable T>
std::string type_name() {
  if constexpr (std::is_same_v<T, std::string>) {
    return "string";
  } else {
    return type_name(NativeType<T>::id());
  }
}
// True when a stored type reads into `T` without any conversion that could change a value: the
// same kind (integer, float, string), size and signedness. The store reads nothing else.
template <Storable T>
bool reads_exactly_as(hid_t stored) {
  if constexpr (std::is_same_v<T, std::string>) {
    return H5Tget_class(stored) == H5T_STRING;
  } else {
    return type_name(stored) == type_name(NativeType<T>::id());
  }
}

}  // namespace benthic::h5
