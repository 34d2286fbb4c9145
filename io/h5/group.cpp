#include "io/h5/group.hpp"

#include "io/h5/dataspace.hpp"
#include "io/h5/property_lists.hpp"
#include "io/h5/strings.hpp"

namespace benthic::h5 {
namespace {

herr_t collect_member(hid_t, const char* name, const H5L_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->emplace_back(name);
  return 0;
}

// The stored type of `T`, owned by `owner` when it is not predefined.
template <Storable T>
hid_t file_type(Handle& owner) {
  if constexpr (std::is_same_v<T, std::string>) {
    owner = string_type();
    return owner.get();
  } else {
    return NativeType<T>::id();
  }
}

template <Storable T>
constexpr std::size_t value_bytes() {
  if constexpr (std::is_same_v<T, std::string>) {
    return 16;  // a variable-length string is stored as a reference into the global heap
  } else {
    return sizeof(T);
  }
}

}  // namespace

Group Group::create_group(std::string_view name) const {
  const std::string key(name);
  const Handle list = group_creation_list();
  const hid_t id = H5Gcreate2(this->id(), key.c_str(), H5P_DEFAULT, list.get(), H5P_DEFAULT);
  return {Handle(check(id, "cannot create group '" + key + "'"), H5Gclose), file_,
          member_path(name), strings_};
}

Group Group::open_group(std::string_view name) const {
  const std::string key(name);
  if (!contains(name)) reject("group '" + key + "' is missing");
  const hid_t id = H5Gopen2(this->id(), key.c_str(), H5P_DEFAULT);
  return {Handle(check(id, "cannot open group '" + key + "'"), H5Gclose), file_, member_path(name),
          strings_};
}

Dataset Group::open_dataset(std::string_view name) const {
  const std::string key(name);
  if (!contains(name)) reject("dataset '" + key + "' is missing");
  const hid_t id = H5Dopen2(this->id(), key.c_str(), H5P_DEFAULT);
  return {Handle(check(id, "cannot open dataset '" + key + "'"), H5Dclose), file_,
          member_path(name), strings_};
}

bool Group::contains(std::string_view name) const {
  const std::string key(name);
  return check(H5Lexists(id(), key.c_str(), H5P_DEFAULT), "cannot look for '" + key + "'") > 0;
}

std::vector<std::string> Group::members() const {
  std::vector<std::string> names;
  hsize_t index = 0;
  check(H5Literate(id(), H5_INDEX_NAME, H5_ITER_INC, &index, collect_member, &names),
        "cannot list the members");
  return names;
}

void Group::remove(std::string_view name) const {
  const std::string key(name);
  check(H5Ldelete(id(), key.c_str(), H5P_DEFAULT), "cannot remove '" + key + "'");
}

template <Storable T>
Dataset Group::create_column(std::string_view name) const {
  const std::string key(name);
  Handle type_owner;
  const hid_t type = file_type<T>(type_owner);
  const Dataspace space = Dataspace::simple(*this, {0}, {H5S_UNLIMITED});
  const Handle list = column_creation_list({chunk_rows(value_bytes<T>())}, Number<T>);
  const hid_t id =
      H5Dcreate2(this->id(), key.c_str(), type, space.id(), H5P_DEFAULT, list.get(), H5P_DEFAULT);
  return {Handle(check(id, "cannot create column '" + key + "'"), H5Dclose), file_,
          member_path(name), strings_};
}

template <Storable T>
Dataset Group::create_table(std::string_view name, std::size_t width) const {
  const std::string key(name);
  Handle type_owner;
  const hid_t type = file_type<T>(type_owner);
  // A chunk dimension may not exceed a fixed maximum, so a table of width 0 may grow sideways.
  const hsize_t columns = static_cast<hsize_t>(width);
  const Dataspace space =
      Dataspace::simple(*this, {0, columns}, {H5S_UNLIMITED, width > 0 ? columns : H5S_UNLIMITED});
  const Handle list =
      column_creation_list({chunk_rows(value_bytes<T>() * std::max<std::size_t>(width, 1)),
                            std::max<hsize_t>(columns, 1)},
                           Number<T>);
  const hid_t id =
      H5Dcreate2(this->id(), key.c_str(), type, space.id(), H5P_DEFAULT, list.get(), H5P_DEFAULT);
  return {Handle(check(id, "cannot create table '" + key + "'"), H5Dclose), file_,
          member_path(name), strings_};
}

template <Storable T>
Dataset Group::write_array(std::string_view name, std::span<const T> values,
                           std::vector<hsize_t> dims) const {
  const std::string key(name);
  if (dims.empty()) dims = {static_cast<hsize_t>(values.size())};
  std::size_t expected = 1;
  for (hsize_t d : dims) expected *= static_cast<std::size_t>(d);
  if (expected != values.size())
    reject("cannot write " + std::to_string(values.size()) + " values as array '" + key + "'");
  Handle type_owner;
  hid_t type = file_type<T>(type_owner);
  FixedStrings fixed;
  if constexpr (std::is_same_v<T, std::string>) {
    if (strings_ == StringStorage::fixed) {
      fixed = fixed_strings(*this, std::vector<std::string>(values.begin(), values.end()));
      type = fixed.type.get();
    }
  }
  const Dataspace space = Dataspace::simple(*this, dims);
  const Handle list = array_creation_list();
  Dataset dataset(Handle(check(H5Dcreate2(this->id(), key.c_str(), type, space.id(), H5P_DEFAULT,
                                          list.get(), H5P_DEFAULT),
                               "cannot create array '" + key + "'"),
                         H5Dclose),
                  file_, member_path(name), strings_);
  if (values.empty()) return dataset;
  herr_t status = 0;
  if constexpr (std::is_same_v<T, std::string>) {
    if (strings_ == StringStorage::fixed) {
      status = H5Dwrite(dataset.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, fixed.buffer.data());
    } else {
      const std::vector<std::string> copy(values.begin(), values.end());
      const std::vector<const char*> pointers = string_pointers(copy);
      status = H5Dwrite(dataset.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data());
    }
  } else {
    status = H5Dwrite(dataset.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  }
  dataset.check(status, "cannot write");
  return dataset;
}

template <Storable T>
Dataset Group::write_scalar(std::string_view name, const T& value) const {
  const std::string key(name);
  Handle type_owner;
  hid_t type = file_type<T>(type_owner);
  FixedStrings fixed;
  if constexpr (std::is_same_v<T, std::string>) {
    if (strings_ == StringStorage::fixed) {
      fixed = fixed_strings(*this, {value});
      type = fixed.type.get();
    }
  }
  const Dataspace space = Dataspace::scalar(*this);
  const Handle list = array_creation_list();
  Dataset dataset(Handle(check(H5Dcreate2(this->id(), key.c_str(), type, space.id(), H5P_DEFAULT,
                                          list.get(), H5P_DEFAULT),
                               "cannot create scalar '" + key + "'"),
                         H5Dclose),
                  file_, member_path(name), strings_);
  herr_t status = 0;
  if constexpr (std::is_same_v<T, std::string>) {
    if (strings_ == StringStorage::fixed) {
      status = H5Dwrite(dataset.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, fixed.buffer.data());
    } else {
      const char* pointer = value.c_str();
      status = H5Dwrite(dataset.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &pointer);
    }
  } else {
    status = H5Dwrite(dataset.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value);
  }
  dataset.check(status, "cannot write");
  return dataset;
}

#define BENTHIC_H5_GROUP(T)                                                     \
  template Dataset Group::create_column<T>(std::string_view) const;             \
  template Dataset Group::create_table<T>(std::string_view, std::size_t) const; \
  template Dataset Group::write_array<T>(std::string_view, std::span<const T>,  \
                                         std::vector<hsize_t>) const;           \
  template Dataset Group::write_scalar<T>(std::string_view, const T&) const;
BENTHIC_H5_GROUP(std::int8_t)
BENTHIC_H5_GROUP(std::uint8_t)
BENTHIC_H5_GROUP(std::int32_t)
BENTHIC_H5_GROUP(std::uint32_t)
BENTHIC_H5_GROUP(std::int64_t)
BENTHIC_H5_GROUP(std::uint64_t)
BENTHIC_H5_GROUP(double)
BENTHIC_H5_GROUP(std::string)
#undef BENTHIC_H5_GROUP

}  // namespace benthic::h5
