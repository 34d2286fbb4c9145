#include "io/h5/checksum.hpp"

#include <algorithm>

#include "io/h5/attribute.hpp"

namespace benthic::h5 {
namespace {

constexpr std::size_t kBlockValues = 1 << 20;  // values read at a time

template <class T>
void add_values(Fnv1a& hash, const std::vector<T>& values) {
  if constexpr (std::is_same_v<T, std::string>) {
    for (const std::string& v : values) hash.add(std::string_view(v));
  } else {
    hash.add(std::as_bytes(std::span<const T>(values)));
  }
}

// Calls `read` with a default-constructed value of the C++ type of a stored type name.
template <class Read>
void with_type(const Object& where, const std::string& type, Read&& read) {
  if (type == "int8") return read(std::int8_t{});
  if (type == "uint8") return read(std::uint8_t{});
  if (type == "int32") return read(std::int32_t{});
  if (type == "uint32") return read(std::uint32_t{});
  if (type == "int64") return read(std::int64_t{});
  if (type == "uint64") return read(std::uint64_t{});
  if (type == "float64") return read(double{});
  if (type == "string") return read(std::string{});
  where.reject("holds " + type + ", which benthic never writes");
}

void digest_attributes(const Object& object, const SkipObject& skip,
                       std::map<std::string, std::uint64_t>& digests) {
  for (const std::string& name : attribute_names(object)) {
    const std::string path = object.path() + "@" + name;
    if (skip && skip(path)) continue;
    const std::string type = attribute_type(object, name);
    Fnv1a hash;
    hash.add(std::string_view(type));
    with_type(object, type, [&](auto value) {
      add_values(hash, read_attribute_list<decltype(value)>(object, name));
    });
    digests[path] = hash.value();
  }
}

void digest_group(const Group& group, const SkipObject& skip,
                  std::map<std::string, std::uint64_t>& digests) {
  digest_attributes(group, skip, digests);
  for (const std::string& name : group.members()) {
    const std::string path = group.member_path(name);
    if (skip && skip(path)) continue;
    H5O_info_t info;
    group.check(H5Oget_info_by_name2(group.id(), name.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT),
                "cannot inspect '" + name + "'");
    if (info.type == H5O_TYPE_GROUP) {
      digest_group(group.open_group(name), skip, digests);
      continue;
    }
    if (info.type != H5O_TYPE_DATASET) group.reject("'" + name + "' is neither group nor dataset");
    const Dataset dataset = group.open_dataset(name);
    const std::string type = dataset.stored_type();
    Fnv1a hash;
    hash.add(std::string_view(type));
    const std::vector<hsize_t> shape = dataset.shape();
    hash.add_number(static_cast<std::uint64_t>(shape.size()));
    for (const hsize_t d : shape) hash.add_number(static_cast<std::uint64_t>(d));
    // In blocks of rows, so that a dataset of any size is hashed in bounded memory (the bytes
    // hashed, and so the checksum, do not depend on the block size).
    const std::size_t rows = dataset.rows();
    const std::size_t block =
        std::max<std::size_t>(1, kBlockValues / std::max<std::size_t>(1, dataset.row_width()));
    with_type(dataset, type, [&](auto value) {
      for (std::size_t first = 0; first < rows; first += block)
        add_values(hash, dataset.read_rows<decltype(value)>(first, std::min(block, rows - first)));
    });
    digests[path] = hash.value();
    digest_attributes(dataset, skip, digests);
  }
}

}  // namespace

std::map<std::string, std::uint64_t> content_digests(const Group& group, const SkipObject& skip) {
  std::map<std::string, std::uint64_t> digests;
  digest_group(group, skip, digests);
  return digests;
}

std::uint64_t content_checksum(const Group& group, const SkipObject& skip) {
  Fnv1a hash;
  for (const auto& [path, digest] : content_digests(group, skip)) {
    hash.add(std::string_view(path));
    hash.add_number(digest);
  }
  return hash.value();
}

}  // namespace benthic::h5
