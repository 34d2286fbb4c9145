#include "io/h5/file.hpp"

#include "io/h5/attribute.hpp"
#include "io/h5/property_lists.hpp"

namespace benthic::h5 {

File File::create(const std::filesystem::path& path, StringStorage strings) {
  silence_error_printing();
  const Handle access = file_access_list();
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get());
  return File(Handle(h5::check(id, path, "", "cannot create the file"), H5Fclose), path, "/",
              strings);
}

File File::open(const std::filesystem::path& path, Access access) {
  silence_error_printing();
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw StoreError(path, "", "no such file");
  if (std::filesystem::is_directory(path, error))
    throw StoreError(path, "", "is a directory, not a file");
  const htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
  if (is_hdf5 == 0) throw StoreError(path, "", "not an HDF5 file");
  if (is_hdf5 < 0) h5::fail(path, "", "cannot read the file");
  const Handle list = file_access_list();
  const hid_t id = H5Fopen(path.c_str(),
                           access == Access::read_only ? H5F_ACC_RDONLY : H5F_ACC_RDWR, list.get());
  return File(Handle(h5::check(id, path, "", "damaged HDF5 file, cannot open it"), H5Fclose), path,
              "/");
}

void File::flush() const {
  check(H5Fflush(id(), H5F_SCOPE_LOCAL), "cannot flush the file");
}

void File::close() {
  check(handle_.reset(), "cannot close the file");
}

std::optional<std::string> schema_of(const File& file) {
  if (!has_attribute(file, "schema")) return std::nullopt;
  return read_attribute<std::string>(file, "schema");
}

File open_schema(const std::filesystem::path& path, const std::string& expected, int max_version,
                 Access access) {
  File file = File::open(path, access);
  const std::optional<std::string> schema = schema_of(file);
  if (!schema)
    throw StoreError(path, "", "an HDF5 file, but not one of benthic's (no 'schema' attribute)");
  if (*schema != expected)
    throw StoreError(path, "", "a '" + *schema + "' file where a '" + expected + "' was expected");
  const auto version = read_attribute<std::int32_t>(file, "schema_version");
  if (version > max_version || version < 1)
    throw StoreError(path, "",
                     "schema version " + std::to_string(version) + " of '" + expected +
                         "', this program reads versions up to " + std::to_string(max_version));
  return file;
}

}  // namespace benthic::h5
