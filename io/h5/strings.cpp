#include "io/h5/strings.hpp"

#include <algorithm>
#include <cstring>

#include "io/h5/types.hpp"

namespace benthic::h5 {

std::vector<const char*> string_pointers(const std::vector<std::string>& values) {
  std::vector<const char*> pointers;
  pointers.reserve(values.size());
  for (const std::string& v : values) pointers.push_back(v.c_str());
  return pointers;
}

FixedStrings fixed_strings(const Object& where, const std::vector<std::string>& values,
                           std::size_t size) {
  if (size == 0) {
    size = 1;
    for (const std::string& v : values) size = std::max(size, v.size());
  }
  FixedStrings fixed{Handle(where.check(H5Tcopy(H5T_C_S1), "cannot copy a string type"), H5Tclose),
                     std::vector<char>(size * values.size(), '\0')};
  where.check(H5Tset_size(fixed.type.get(), size), "cannot size a string type");
  where.check(H5Tset_strpad(fixed.type.get(), H5T_STR_NULLPAD), "cannot pad a string type");
  where.check(H5Tset_cset(fixed.type.get(), H5T_CSET_UTF8), "cannot set a string type's charset");
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i].size() > size)
      where.reject("cannot store a text of " + std::to_string(values[i].size()) + " bytes in " +
                   std::to_string(size));
    std::copy(values[i].begin(), values[i].end(),
              fixed.buffer.begin() + static_cast<std::ptrdiff_t>(i * size));
  }
  return fixed;
}

std::vector<std::string> read_strings(const Object& where, hid_t file_type, std::size_t count,
                                      hid_t space,
                                      const std::function<herr_t(hid_t, void*)>& read) {
  if (where.check(H5Tget_class(file_type), "cannot read a type") != H5T_STRING)
    where.reject("holds numbers where text was expected");
  std::vector<std::string> values(count);
  if (count == 0) return values;
  if (where.check(H5Tis_variable_str(file_type), "cannot read a string type") > 0) {
    const Handle memory = string_type();
    std::vector<char*> buffer(count, nullptr);
    where.check(read(memory.get(), buffer.data()), "cannot read text");
    for (std::size_t i = 0; i < count; ++i)
      if (buffer[i] != nullptr) values[i] = buffer[i];
    H5Dvlen_reclaim(memory.get(), space, H5P_DEFAULT, buffer.data());
    return values;
  }
  // Fixed-length strings: read as they are stored, then cut at the first NUL.
  const std::size_t size = H5Tget_size(file_type);
  Handle memory(where.check(H5Tcopy(file_type), "cannot copy a string type"), H5Tclose);
  std::vector<char> buffer(size * count, '\0');
  where.check(read(memory.get(), buffer.data()), "cannot read text");
  for (std::size_t i = 0; i < count; ++i) {
    const char* begin = buffer.data() + i * size;
    values[i].assign(begin, strnlen(begin, size));
  }
  return values;
}

}  // namespace benthic::h5
