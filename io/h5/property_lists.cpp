#include "io/h5/property_lists.hpp"

#include <algorithm>
#include <stdexcept>

namespace benthic::h5 {
namespace {

// Property lists fail only on programming errors (a wrong argument), never on user data.
hid_t must(hid_t id, const char* what) {
  if (id < 0) throw std::logic_error(std::string("HDF5 property list: ") + what);
  return id;
}
void must(herr_t status, const char* what) {
  if (status < 0) throw std::logic_error(std::string("HDF5 property list: ") + what);
}

Handle new_list(hid_t list_class, const char* what) {
  return Handle(must(H5Pcreate(list_class), what), H5Pclose);
}

}  // namespace

Handle file_access_list() {
  Handle list = new_list(H5P_FILE_ACCESS, "file access");
  must(H5Pset_libver_bounds(list.get(), H5F_LIBVER_V18, H5F_LIBVER_V18), "format bounds");
  must(H5Pset_file_locking(list.get(), false, true), "file locking");
  must(H5Pset_fclose_degree(list.get(), H5F_CLOSE_SEMI), "close degree");
  return list;
}

Handle group_creation_list() {
  Handle list = new_list(H5P_GROUP_CREATE, "group creation");
  must(H5Pset_obj_track_times(list.get(), false), "group times");
  return list;
}

Handle column_creation_list(const std::vector<hsize_t>& chunk, bool numbers) {
  Handle list = new_list(H5P_DATASET_CREATE, "column creation");
  must(H5Pset_obj_track_times(list.get(), false), "column times");
  must(H5Pset_chunk(list.get(), static_cast<int>(chunk.size()), chunk.data()), "chunk");
  if (numbers) must(H5Pset_shuffle(list.get()), "shuffle");
  must(H5Pset_deflate(list.get(), 4), "deflate");
  if (numbers) must(H5Pset_fletcher32(list.get()), "fletcher32");
  return list;
}

Handle array_creation_list() {
  Handle list = new_list(H5P_DATASET_CREATE, "array creation");
  must(H5Pset_obj_track_times(list.get(), false), "array times");
  return list;
}

hsize_t chunk_rows(std::size_t row_bytes) {
  constexpr std::size_t target = 64 * 1024;
  return static_cast<hsize_t>(
      std::clamp<std::size_t>(target / std::max<std::size_t>(row_bytes, 1), 1, 16384));
}

}  // namespace benthic::h5
