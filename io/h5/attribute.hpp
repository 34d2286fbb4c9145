// Attributes of a file, group or dataset: scalars and short lists of numbers or strings.
// Writing an attribute that exists replaces its value (in place when type and shape agree).
#pragma once

#include <string_view>
#include <vector>

#include "io/h5/object.hpp"
#include "io/h5/types.hpp"

namespace benthic::h5 {

bool has_attribute(const Object& object, std::string_view name);
// The names of the object's attributes, in name order.
std::vector<std::string> attribute_names(const Object& object);
// type_name() of an attribute's stored type.
std::string attribute_type(const Object& object, std::string_view name);

template <Storable T>
void write_attribute(const Object& object, std::string_view name, const T& value);
template <Storable T>
void write_attribute(const Object& object, std::string_view name, const std::vector<T>& values);
// Convenience for string literals.
inline void write_attribute(const Object& object, std::string_view name, const char* value) {
  write_attribute(object, name, std::string(value));
}

// A scalar attribute (or a one-element list); StoreError when it is missing, of another kind
// (text where a number is expected) or has several values.
template <Storable T>
T read_attribute(const Object& object, std::string_view name);
template <Storable T>
std::vector<T> read_attribute_list(const Object& object, std::string_view name);

}  // namespace benthic::h5
