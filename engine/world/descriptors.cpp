#include "engine/world/descriptors.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace benthic {
namespace {

// The 2016 image: sub-pixels per pixel along each side.
constexpr int kSubPixels = 3;
// Below this fraction of sum |t|^3, a third moment is taken as 0 (symmetric shape).
constexpr double kNegligibleSkew = 1e-9;

// Dot, cross and normalisation written out in the 2016 code's order of operations.
double dot(const Vec3& a, const Vec3& b) {
  return a.x() * b.x() + a.y() * b.y() + a.z() * b.z();
}
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
          a.x() * b.y() - a.y() * b.x()};
}
Vec3 normalised_or_zero(const Vec3& v) {
  const double length = std::sqrt(dot(v, v));
  return length > 0.0 ? Vec3(v / length) : Vec3::Zero();
}

Vec3 centroid_of(std::span<const Vec3> positions) {
  Vec3 sum = Vec3::Zero();
  for (const Vec3& p : positions) sum += p;
  return sum / static_cast<double>(positions.size());
}

// The sign convention of pca_frame for one axis.
Vec3 oriented(const Vec3& axis, std::span<const Vec3> positions, const Vec3& centre) {
  double moment = 0.0, scale = 0.0;
  for (const Vec3& p : positions) {
    const double t = dot(p - centre, axis);
    moment += t * t * t;
    scale += std::abs(t * t * t);
  }
  if (moment > kNegligibleSkew * scale) return axis;
  if (moment < -kNegligibleSkew * scale) return -axis;
  int largest = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(axis[i]) > std::abs(axis[largest])) largest = i;
  return axis[largest] < 0.0 ? Vec3(-axis) : axis;
}

struct Plane2016 {
  Vec3 centre;
  Vec3 normal;
};

// The plane through the first two cells' midpoint with the 2016 code's perpendicular of their
// joining vector (not normalised: it only ever multiplies vectors orthogonal to it, up to
// rounding, as in the 2016 code).
Plane2016 plane_of_first_two(std::span<const Vec3> positions) {
  Vec3 direction = positions[1] - positions[0];
  const double length = std::sqrt(dot(direction, direction));
  if (length > 0.0) direction /= length;
  const Vec3 perpendicular = direction.x() == 0.0 && direction.y() == 0.0
                                 ? Vec3(0.0, 1.0, 0.0)
                                 : Vec3(-direction.y(), direction.x(), 0.0);
  return {positions[0] + direction * length * 0.5, perpendicular};
}

Plane2016 fit_plane_2016(std::span<const Vec3> positions) {
  const std::size_t n = positions.size();
  if (n == 1) return {positions[0], Vec3(0, 0, 1)};
  if (n == 2) return plane_of_first_two(positions);
  const Vec3 centroid = centroid_of(positions);
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  for (const Vec3& position : positions) {
    const Vec3 p = position - centroid;
    xx += p.x() * p.x(), xy += p.x() * p.y(), xz += p.x() * p.z();
    yy += p.y() * p.y(), yz += p.y() * p.z(), zz += p.z() * p.z();
  }
  const double det_x = yy * zz - yz * yz;
  const double det_y = xx * zz - xz * xz;
  const double det_z = xx * yy - xy * xy;
  const double det_max = std::max(det_x, std::max(det_y, det_z));
  if (det_max <= 0.0) return plane_of_first_two(positions);  // collinear: no plane
  Vec3 normal;
  if (det_max == det_x)
    normal = {1.0, (xz * yz - xy * zz) / det_x, (xy * yz - xz * yy) / det_x};
  else if (det_max == det_y)
    normal = {(yz * xz - xy * zz) / det_y, 1.0, (xy * xz - yz * xx) / det_y};
  else
    normal = {(yz * xy - xz * yy) / det_z, (xz * xy - yz * xx) / det_z, 1.0};
  return {centroid, normalised_or_zero(normal)};
}

void pca_image(const DescriptorParams& params, std::span<const Vec3> positions,
               std::span<const double> radii, std::span<double> image) {
  const ImageFrame frame = pca_frame(positions);
  const int size = params.image_size;
  const double pitch = params.image_width / size;
  const double half = params.image_width / 2.0;
  const auto pixel_centre = [&](int i) { return (i + 0.5) * pitch - half; };
  // The pixels whose centres may lie within r of coordinate u, widened by one for rounding.
  const auto pixel_range = [&](double u, double r, int& first, int& last) {
    const double lo = std::ceil((u - r + half) / pitch - 0.5) - 1.0;
    const double hi = std::floor((u + r + half) / pitch - 0.5) + 1.0;
    first = static_cast<int>(std::max(0.0, lo));
    last = static_cast<int>(std::min(size - 1.0, hi));
  };
  for (std::size_t c = 0; c < positions.size(); ++c) {
    const Vec3 offset = positions[c] - frame.centre;
    const double u = dot(offset, frame.axis1), v = dot(offset, frame.axis2), r = radii[c];
    if (!(std::abs(u) < half + r && std::abs(v) < half + r)) continue;  // off the image
    int first_column, last_column, first_row, last_row;
    pixel_range(u, r, first_column, last_column);
    pixel_range(v, r, first_row, last_row);
    for (int row = first_row; row <= last_row; ++row) {
      const double dv = pixel_centre(row) - v;
      for (int column = first_column; column <= last_column; ++column) {
        const double du = pixel_centre(column) - u;
        if (du * du + dv * dv <= r * r) image[static_cast<std::size_t>(row * size + column)] += 1.0;
      }
    }
  }
}

void original_2016_image(const DescriptorParams& params, std::span<const Vec3> positions,
                         std::span<const double> radii, std::span<double> image) {
  const ImageFrame frame = original_2016_frame(positions);
  const int size = params.image_size;
  const int sub_size = kSubPixels * size;
  const double pitch = params.image_width / sub_size;
  const double origin = (sub_size / 2) * pitch;  // where the centre falls
  const auto sub_extent = static_cast<double>(sub_size);
  std::vector<double> sub(static_cast<std::size_t>(sub_size * sub_size), 0.0);  // [i][j]
  for (std::size_t c = 0; c < positions.size(); ++c) {
    const Vec3 offset = positions[c] - frame.centre;
    const double cx = origin + dot(offset, frame.axis1);
    const double cy = origin + dot(offset, frame.axis2);
    const double r = radii[c];
    if (!(std::isfinite(cx) && std::isfinite(cy) && std::isfinite(r))) continue;
    // The 2016 window: [floor(c / pitch) - k, floor(c / pitch) + k) with k = ceil(r / pitch) + 1
    // (it holds every sub-pixel within r), clipped to the image.
    const double reach = std::ceil(r / pitch) + 1.0;
    const double ix = std::floor(cx / pitch), iy = std::floor(cy / pitch);
    const int i0 = static_cast<int>(std::clamp(ix - reach, 0.0, sub_extent));
    const int i1 = static_cast<int>(std::clamp(ix + reach, 0.0, sub_extent));
    const int j0 = static_cast<int>(std::clamp(iy - reach, 0.0, sub_extent));
    const int j1 = static_cast<int>(std::clamp(iy + reach, 0.0, sub_extent));
    for (int i = i0; i < i1; ++i) {
      const double dx = (i + 0.5) * pitch - cx;
      for (int j = j0; j < j1; ++j) {
        const double dy = (j + 0.5) * pitch - cy;
        if (std::sqrt(dx * dx + dy * dy) <= r)
          sub[static_cast<std::size_t>(i * sub_size + j)] += 1.0;
      }
    }
  }
  for (int row = 0; row < size; ++row)
    for (int column = 0; column < size; ++column) {
      double sum = 0.0;
      for (int i = column * kSubPixels; i < (column + 1) * kSubPixels; ++i)
        for (int j = row * kSubPixels; j < (row + 1) * kSubPixels; ++j)
          sum += sub[static_cast<std::size_t>(i * sub_size + j)];
      image[static_cast<std::size_t>(row * size + column)] = sum / (kSubPixels * kSubPixels);
    }
}

}  // namespace

ImageFrame pca_frame(std::span<const Vec3> positions) {
  if (positions.empty()) return {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  const Vec3 centre = centroid_of(positions);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3& p : positions) covariance += (p - centre) * (p - centre).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  // Eigenvalues come in increasing order: the two main axes are the last two columns.
  const Vec3 axis1 = oriented(solver.eigenvectors().col(2), positions, centre);
  const Vec3 axis2 = oriented(solver.eigenvectors().col(1), positions, centre);
  return {centre, axis1, axis2};
}

ImageFrame original_2016_frame(std::span<const Vec3> positions) {
  if (positions.empty()) return {Vec3::Zero(), Vec3::UnitX(), -Vec3::UnitY()};
  const Plane2016 plane = fit_plane_2016(positions);
  const Vec3& normal = plane.normal;
  Vec3 longest(1.0, 0.0, 0.0);
  double longest_sq = 0.0;
  for (std::size_t i = 0; i < positions.size(); ++i)
    for (std::size_t j = i + 1; j < positions.size(); ++j) {
      // Over i < j only: the reversed pair has exactly the opposite vector, never longer.
      const Vec3 joining = positions[j] - positions[i];
      const Vec3 projected = joining - normal * dot(joining, normal);
      const double length_sq = dot(projected, projected);
      if (length_sq > longest_sq) longest_sq = length_sq, longest = projected;
    }
  const Vec3 axis1 = normalised_or_zero(longest);
  return {plane.centre, axis1, normalised_or_zero(cross(axis1, normal))};
}

void organism_image(const DescriptorParams& params, std::span<const Vec3> positions,
                    std::span<const double> radii, std::span<double> image) {
  std::fill(image.begin(), image.end(), 0.0);
  if (positions.empty()) return;
  if (params.image == ImageRule::pca)
    pca_image(params, positions, radii, image);
  else
    original_2016_image(params, positions, radii, image);
}

std::vector<double> organism_image(const DescriptorParams& params, std::span<const Vec3> positions,
                                   std::span<const double> radii) {
  std::vector<double> image(static_cast<std::size_t>(params.image_size * params.image_size));
  organism_image(params, positions, radii, image);
  return image;
}

DescriptorRecorder::DescriptorRecorder(const DescriptorParams& params, std::size_t initial_cells)
    : params_(params),
      image_values_(static_cast<std::size_t>(params.image_size * params.image_size)),
      max_cells_(initial_cells),
      nm2_(kSnapshots * image_values_, 0.0) {
  if (params.snapshot_times.size() != kSnapshots)
    throw std::invalid_argument("descriptors.snapshot_times needs " + std::to_string(kSnapshots) +
                                " times, not " + std::to_string(params.snapshot_times.size()));
}

void DescriptorRecorder::observe(double clock, std::span<const Vec3> positions,
                                 std::span<const double> radii, std::size_t cell_count) {
  const auto cells = positions.first(cell_count);
  const auto cell_radii = radii.first(cell_count);
  max_cells_ = std::max(max_cells_, cell_count);
  double lowest_now = kSnapshotMinimumStart;
  for (const Vec3& p : cells)
    if (p.y() > params_.depth_floor) lowest_now = std::min(lowest_now, p.y());
  lowest_ = std::min(lowest_, lowest_now);

  const int first_new = snapshots_taken_;
  while (snapshots_taken_ < kSnapshots &&
         clock > params_.snapshot_times[static_cast<std::size_t>(snapshots_taken_)]) {
    const auto s = static_cast<std::size_t>(snapshots_taken_);
    nm1_[2 * s] = static_cast<double>(cell_count);
    nm1_[2 * s + 1] = cell_count > 0 ? lowest_now / kDepthUnit : 0.0;
    const std::span<double> image(nm2_.data() + s * image_values_, image_values_);
    if (snapshots_taken_ == first_new)
      organism_image(params_, cells, cell_radii, image);
    else  // a second snapshot in the same step: the same image
      std::copy_n(nm2_.data() + (s - 1) * image_values_, image_values_, image.begin());
    ++snapshots_taken_;
  }
  if (snapshots_taken_ < kSnapshots) {
    last_positions_.assign(cells.begin(), cells.end());
    last_radii_.assign(cell_radii.begin(), cell_radii.end());
  }
}

Descriptors DescriptorRecorder::finish(double survival) const {
  Descriptors d;
  d.nm0 = {survival, static_cast<double>(max_cells_), lowest_ / kDepthUnit};
  d.nm1 = nm1_;
  d.nm2 = nm2_;
  if (snapshots_taken_ < kSnapshots) {
    const std::vector<double> final_image = organism_image(params_, last_positions_, last_radii_);
    for (int s = snapshots_taken_; s < kSnapshots; ++s) {
      const auto index = static_cast<std::size_t>(s);
      d.nm1[2 * index] = kUnreachedSnapshotCount;
      d.nm1[2 * index + 1] = 0.0;
      std::copy(final_image.begin(), final_image.end(),
                d.nm2.begin() + static_cast<std::ptrdiff_t>(index * image_values_));
    }
  }
  return d;
}

namespace {

constexpr std::size_t kSnapshotCount = kSnapshots;

std::string snapshot(std::size_t k) {
  std::string name = "s";
  return name += std::to_string(k);
}

std::size_t no_dimension(const DescriptorParams&) {
  return 0;
}
std::vector<std::string> no_names(std::size_t) {
  return {};
}
std::vector<double> no_values(const Descriptors&) {
  return {};
}

std::size_t nm0_dimension(const DescriptorParams&) {
  return Descriptors{}.nm0.size();
}
std::vector<std::string> nm0_names(std::size_t dimension) {
  if (dimension != Descriptors{}.nm0.size()) return {};
  std::vector<std::string> names(dimension);
  names[kNm0Survival] = "nm0_survival";
  names[kNm0MaxCells] = "nm0_max_cells";
  names[kNm0LowestCentre] = "nm0_lowest_centre";
  return names;
}
std::vector<double> nm0_values(const Descriptors& measured) {
  return {measured.nm0.begin(), measured.nm0.end()};
}

std::size_t nm1_dimension(const DescriptorParams&) {
  return Descriptors{}.nm1.size();
}
std::vector<std::string> nm1_names(std::size_t dimension) {
  if (dimension != Descriptors{}.nm1.size()) return {};
  std::vector<std::string> names;
  for (std::size_t k = 0; k < kSnapshotCount; ++k) {
    names.push_back("nm1_" + snapshot(k) + "_cells");
    names.push_back("nm1_" + snapshot(k) + "_min_y");
  }
  return names;
}
std::vector<double> nm1_values(const Descriptors& measured) {
  return {measured.nm1.begin(), measured.nm1.end()};
}

std::size_t nm2_dimension(const DescriptorParams& params) {
  const auto side = static_cast<std::size_t>(params.image_size);
  return kSnapshotCount * side * side;
}
// The image side follows from the dimension alone, so that a file's names need no parameters.
std::vector<std::string> nm2_names(std::size_t dimension) {
  const std::size_t pixels = dimension / kSnapshotCount;
  const auto side = static_cast<std::size_t>(std::llround(std::sqrt(static_cast<double>(pixels))));
  if (dimension == 0 || pixels * kSnapshotCount != dimension || side * side != pixels) return {};
  std::vector<std::string> names;
  for (std::size_t k = 0; k < kSnapshotCount; ++k)
    for (std::size_t row = 0; row < side; ++row)
      for (std::size_t column = 0; column < side; ++column)
        names.push_back("nm2_" + snapshot(k) + "_r" + std::to_string(row) + "_c" +
                        std::to_string(column));
  return names;
}
std::vector<double> nm2_values(const Descriptors& measured) {
  return measured.nm2;
}

constexpr std::array<DescriptorShape, 4> kDescriptorShapes{{
    {Descriptor::none, "none", no_dimension, no_names, no_values},
    {Descriptor::nm0, "nm0", nm0_dimension, nm0_names, nm0_values},
    {Descriptor::nm1, "nm1", nm1_dimension, nm1_names, nm1_values},
    {Descriptor::nm2, "nm2", nm2_dimension, nm2_names, nm2_values},
}};

}  // namespace

std::span<const DescriptorShape> descriptor_shapes() {
  return kDescriptorShapes;
}

const DescriptorShape& shape_of(Descriptor descriptor) {
  const auto index = static_cast<std::size_t>(descriptor);
  if (index >= kDescriptorShapes.size() || kDescriptorShapes[index].descriptor != descriptor)
    throw std::invalid_argument("shape_of: unknown descriptor " + std::to_string(index));
  return kDescriptorShapes[index];
}

}  // namespace benthic
