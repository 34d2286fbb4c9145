#include "io/h5/dataspace.hpp"

namespace benthic::h5 {

Dataspace Dataspace::scalar(const Object& where) {
  return {Handle(where.check(H5Screate(H5S_SCALAR), "cannot make a scalar dataspace"), H5Sclose),
          where};
}

Dataspace Dataspace::simple(const Object& where, const std::vector<hsize_t>& dims,
                            const std::vector<hsize_t>& max) {
  const hid_t id = H5Screate_simple(static_cast<int>(dims.size()), dims.data(),
                                    max.empty() ? nullptr : max.data());
  return {Handle(where.check(id, "cannot make a dataspace"), H5Sclose), where};
}

Dataspace Dataspace::of_dataset(const Object& where) {
  return {
      Handle(where.check(H5Dget_space(where.id()), "cannot read the dataset's shape"), H5Sclose),
      where};
}

Dataspace Dataspace::of_attribute(const Object& where, hid_t attribute) {
  return {
      Handle(where.check(H5Aget_space(attribute), "cannot read an attribute's shape"), H5Sclose),
      where};
}

std::vector<hsize_t> Dataspace::dims() const {
  const int rank = where_->check(H5Sget_simple_extent_ndims(id()), "cannot read a rank");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) where_->check(H5Sget_simple_extent_dims(id(), dims.data(), nullptr), "dims");
  return dims;
}

bool Dataspace::is_scalar() const {
  return where_->check(H5Sget_simple_extent_type(id()), "cannot read a dataspace's class") ==
         H5S_SCALAR;
}

void Dataspace::select_rows(hsize_t first, hsize_t count) {
  std::vector<hsize_t> start(dims().size(), 0);
  std::vector<hsize_t> extent = dims();
  start.at(0) = first;
  extent.at(0) = count;
  where_->check(
      H5Sselect_hyperslab(id(), H5S_SELECT_SET, start.data(), nullptr, extent.data(), nullptr),
      "cannot select rows");
}

}  // namespace benthic::h5
