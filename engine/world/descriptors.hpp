// The behaviour descriptors Nm0, Nm1 and Nm2 of an evaluation (SPEC.md §7), measured by a
// recorder the world calls after every step (novelty measures their distances: evo/novelty).
//
//   Nm0: survival time; the largest number of cells after any step (the seed counts: it starts at
//        the number of cells at the start, 1); the lowest cell centre ever seen / 40 (the minimum
//        starts at 0; centres at or below depth_floor are ignored).
//   Nm1: at each of the 5 snapshot times t, at the end of the first step whose clock is > t: the
//        number of cells and min y / 40 over centres above depth_floor (the minimum starts at
//        10000, so it is 250 when every centre is below the floor). No cell alive: {0, 0}. A
//        snapshot the run never reaches: {-10, 0}.
//   Nm2: an image of the organism at the same snapshots (organism_image); a snapshot the run
//        never reaches repeats the image of the final state (the last observed step).
// Several snapshots can fall in one step (when times are closer than dt); each gets that step.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/vec.hpp"
#include "engine/core/world_params.hpp"

namespace benthic {

inline constexpr int kSnapshots = 5;
inline constexpr double kDepthUnit = 40.0;  // SPEC §7 measures depths in base-cell radii
inline constexpr double kUnreachedSnapshotCount = -10.0;
inline constexpr double kSnapshotMinimumStart = 10000.0;
// Where Nm0's values sit (SPEC §7): what a stored Nm0 is read back by.
inline constexpr std::size_t kNm0Survival = 0, kNm0MaxCells = 1, kNm0LowestCentre = 2;

struct Descriptors {
  std::array<double, 3> nm0{};  // {survival, max cells, lowest centre / 40}: see kNm0MaxCells
  std::array<double, 2 * kSnapshots> nm1{};  // {count, min y / 40} per snapshot
  std::vector<double> nm2;  // kSnapshots images of image_size^2 values, one after another
  friend bool operator==(const Descriptors&, const Descriptors&) = default;
};

// The plane and axes an Nm2 image is drawn in. Pixel (row, column) covers axis 2 and axis 1.
struct ImageFrame {
  Vec3 centre;
  Vec3 axis1;  // unit, along image columns
  Vec3 axis2;  // unit, along image rows
};

// `pca` rule: the centroid and the two main axes of a PCA of the centres (largest variance
// first). Signs: each axis points toward the positive third moment of the centres' projections
// (the longer tail), or, when that moment is negligible (|m3| <= 1e-9 sum |t|^3, e.g. symmetric
// shapes), so that its largest-magnitude component (first on ties) is positive. With one cell the
// axes are arbitrary and the image is a centred disk whatever they are; with two cells, or any
// collinear organism, axis 2 is an arbitrary perpendicular and the image is symmetric across
// axis 1 whatever it is. With equal leading variances (a disk-like organism) the in-plane
// orientation is as arbitrary as PCA makes it; it is still a deterministic function of the input.
ImageFrame pca_frame(std::span<const Vec3> positions);

// `original-2016` rule: the normal of the least-squares plane z = ax + by + c along the
// coordinate whose 2x2 covariance minor is largest (ties to x, then y), through the centroid.
// One cell: normal z through the cell. Two cells, or all minors <= 0 (collinear cells): through
// the midpoint of the first two cells, normal (-d.y, d.x, 0) for their unit joining vector d
// ((0, 1, 0) when d is along z), as the 2016 code did. Axis 1: the longest cell-to-cell vector
// (cell j minus cell i, first found over i < j in creation order) projected on the plane; (1, 0, 0)
// when every projection is 0. Axis 2 = axis 1 x normal.
ImageFrame original_2016_frame(std::span<const Vec3> positions);

// One Nm2 image: image_size^2 values, row-major (row index along axis 2, column along axis 1).
//   pca: pixel pitch image_width / image_size, the centroid at the image centre; a pixel counts
//        the cells whose disk of radius R_d around the projected centre covers the pixel centre
//        (distance <= R_d).
//   original-2016: 3 x 3 sub-pixels per pixel, of pitch image_width / (3 image_size), the centre
//        at the lower corner of sub-pixel floor(3 image_size / 2) (22 of 45); a sub-pixel counts
//        the cells whose projected centre lies within R_d of its centre; pixels average their 9
//        sub-pixels. Cells beyond the image edges are cut off.
// No cell: an image of zeros.
void organism_image(const DescriptorParams& params, std::span<const Vec3> positions,
                    std::span<const double> radii, std::span<double> image);
std::vector<double> organism_image(const DescriptorParams& params, std::span<const Vec3> positions,
                                   std::span<const double> radii);

class DescriptorRecorder {
 public:
  // Needs exactly kSnapshots snapshot times. `initial_cells` is the organism at the start.
  explicit DescriptorRecorder(const DescriptorParams& params, std::size_t initial_cells = 1);

  // After every step, with the step's clock and the living cells: the first cell_count entries of
  // positions and radii (R_d).
  void observe(double clock, std::span<const Vec3> positions, std::span<const double> radii,
               std::size_t cell_count);

  // The descriptors of the run, `survival` its final clock.
  Descriptors finish(double survival) const;

 private:
  DescriptorParams params_;
  std::size_t image_values_;
  std::size_t max_cells_;
  double lowest_ = 0.0;
  int snapshots_taken_ = 0;
  std::array<double, 2 * kSnapshots> nm1_{};
  std::vector<double> nm2_;
  // The last observed state, kept while a snapshot is pending (for unreached snapshots).
  std::vector<Vec3> last_positions_;
  std::vector<double> last_radii_;
};

// The descriptors a run can store and compare (SPEC §7). `none`: no descriptor.
enum class Descriptor { none, nm0, nm1, nm2 };

// The shape of a descriptor, beside the code that measures it: its name, its number of values
// for a world's descriptor parameters, the names of those values (the column names of run files
// and exports) and where its values are among the measured ones. Every other place (the
// conditions, the farm, the store, `benthic plan`) reads this table.
struct DescriptorShape {
  Descriptor descriptor = Descriptor::none;
  std::string_view name;  // "nm0"
  std::size_t (*dimension)(const DescriptorParams& params) = nullptr;
  // The names of `dimension` values; empty when that many values cannot be this descriptor (an
  // Nm2 dimension that is not kSnapshots square images).
  std::vector<std::string> (*value_names)(std::size_t dimension) = nullptr;
  std::vector<double> (*values)(const Descriptors& measured) = nullptr;
};

// Every descriptor, none first (dimension 0, no values), in the order of the enum.
std::span<const DescriptorShape> descriptor_shapes();
const DescriptorShape& shape_of(Descriptor descriptor);

}  // namespace benthic
