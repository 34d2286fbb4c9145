#include "io/h5/attribute.hpp"

#include <type_traits>

#include "io/h5/dataspace.hpp"
#include "io/h5/strings.hpp"

namespace benthic::h5 {
namespace {

std::string quoted(std::string_view name) {
  return "attribute '" + std::string(name) + "'";
}

template <Storable T>
void write_values(const Object& object, std::string_view name, const std::vector<T>& values,
                  bool scalar) {
  const std::string key(name);
  // The stored type: a predefined number type, or a string type owned here.
  Handle type_owner;
  FixedStrings fixed;
  hid_t type = H5I_INVALID_HID;
  if constexpr (std::is_same_v<T, std::string>) {
    if (object.strings() == StringStorage::fixed) {
      fixed = fixed_strings(object, values);
      type = fixed.type.get();
    } else {
      type_owner = string_type();
      type = type_owner.get();
    }
  } else {
    type = NativeType<T>::id();
  }
  const Dataspace space = scalar ? Dataspace::scalar(object)
                                 : Dataspace::simple(object, {static_cast<hsize_t>(values.size())});
  Handle attribute;
  if (has_attribute(object, name)) {
    attribute = Handle(
        object.check(H5Aopen(object.id(), key.c_str(), H5P_DEFAULT), "cannot open " + quoted(name)),
        H5Aclose);
    const Dataspace old_space = Dataspace::of_attribute(object, attribute.get());
    const Handle old_type(object.check(H5Aget_type(attribute.get()), "cannot read a type"),
                          H5Tclose);
    const bool same = H5Tequal(old_type.get(), type) > 0 &&
                      old_space.is_scalar() == space.is_scalar() &&
                      old_space.dims() == space.dims();
    if (!same) {
      attribute.reset();
      object.check(H5Adelete(object.id(), key.c_str()), "cannot replace " + quoted(name));
    }
  }
  if (!attribute.valid())
    attribute = Handle(object.check(H5Acreate2(object.id(), key.c_str(), type, space.id(),
                                               H5P_DEFAULT, H5P_DEFAULT),
                                    "cannot create " + quoted(name)),
                       H5Aclose);
  herr_t status = 0;
  if constexpr (std::is_same_v<T, std::string>) {
    if (object.strings() == StringStorage::fixed) {
      status = H5Awrite(attribute.get(), type, fixed.buffer.data());
    } else {
      const std::vector<const char*> pointers = string_pointers(values);
      status = H5Awrite(attribute.get(), type, pointers.data());
    }
  } else {
    status = H5Awrite(attribute.get(), type, values.data());
  }
  object.check(status, "cannot write " + quoted(name));
}

template <Storable T>
std::vector<T> read_values(const Object& object, std::string_view name) {
  const std::string key(name);
  if (!has_attribute(object, name)) object.reject(quoted(name) + " is missing");
  const Handle attribute(
      object.check(H5Aopen(object.id(), key.c_str(), H5P_DEFAULT), "cannot open " + quoted(name)),
      H5Aclose);
  const Dataspace space = Dataspace::of_attribute(object, attribute.get());
  const auto count = static_cast<std::size_t>(
      object.check(H5Sget_simple_extent_npoints(space.id()), "cannot size " + quoted(name)));
  const Handle stored(object.check(H5Aget_type(attribute.get()), "cannot read a type"), H5Tclose);
  if (!reads_exactly_as<T>(stored.get()))
    object.reject(quoted(name) + " is " + type_name(stored.get()) + ", expected " + type_name<T>());
  if constexpr (std::is_same_v<T, std::string>) {
    return read_strings(object, stored.get(), count, space.id(), [&](hid_t memory, void* buffer) {
      return H5Aread(attribute.get(), memory, buffer);
    });
  } else {
    std::vector<T> values(count);
    if (count > 0)
      object.check(H5Aread(attribute.get(), NativeType<T>::id(), values.data()),
                   "cannot read " + quoted(name));
    return values;
  }
}

herr_t collect_name(hid_t, const char* name, const H5A_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->emplace_back(name);
  return 0;
}

}  // namespace

bool has_attribute(const Object& object, std::string_view name) {
  const std::string key(name);
  return object.check(H5Aexists(object.id(), key.c_str()), "cannot look for " + quoted(name)) > 0;
}

std::vector<std::string> attribute_names(const Object& object) {
  std::vector<std::string> names;
  hsize_t index = 0;
  object.check(H5Aiterate2(object.id(), H5_INDEX_NAME, H5_ITER_INC, &index, collect_name, &names),
               "cannot list attributes");
  return names;
}

std::string attribute_type(const Object& object, std::string_view name) {
  const std::string key(name);
  const Handle attribute(
      object.check(H5Aopen(object.id(), key.c_str(), H5P_DEFAULT), "cannot open " + quoted(name)),
      H5Aclose);
  const Handle stored(object.check(H5Aget_type(attribute.get()), "cannot read a type"), H5Tclose);
  return type_name(stored.get());
}

template <Storable T>
void write_attribute(const Object& object, std::string_view name, const T& value) {
  write_values<T>(object, name, std::vector<T>{value}, true);
}

template <Storable T>
void write_attribute(const Object& object, std::string_view name, const std::vector<T>& values) {
  write_values<T>(object, name, values, false);
}

template <Storable T>
T read_attribute(const Object& object, std::string_view name) {
  std::vector<T> values = read_values<T>(object, name);
  if (values.size() != 1)
    object.reject(quoted(name) + " has " + std::to_string(values.size()) + " values, expected one");
  return std::move(values.front());
}

template <Storable T>
std::vector<T> read_attribute_list(const Object& object, std::string_view name) {
  return read_values<T>(object, name);
}

#define BENTHIC_H5_ATTRIBUTE(T)                                                             \
  template void write_attribute<T>(const Object&, std::string_view, const T&);              \
  template void write_attribute<T>(const Object&, std::string_view, const std::vector<T>&); \
  template T read_attribute<T>(const Object&, std::string_view);                            \
  template std::vector<T> read_attribute_list<T>(const Object&, std::string_view);
BENTHIC_H5_ATTRIBUTE(std::int8_t)
BENTHIC_H5_ATTRIBUTE(std::uint8_t)
BENTHIC_H5_ATTRIBUTE(std::int32_t)
BENTHIC_H5_ATTRIBUTE(std::uint32_t)
BENTHIC_H5_ATTRIBUTE(std::int64_t)
BENTHIC_H5_ATTRIBUTE(std::uint64_t)
BENTHIC_H5_ATTRIBUTE(double)
BENTHIC_H5_ATTRIBUTE(std::string)
#undef BENTHIC_H5_ATTRIBUTE

}  // namespace benthic::h5
