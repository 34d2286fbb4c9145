// Descriptors Nm0, Nm1, Nm2 (SPEC §7) on hand-built organisms: counts, depths, snapshot timing,
// never-reached snapshots, images whose pixels are computed by hand for both image rules, the
// frames' conventions, and the distances.
#include "engine/world/descriptors.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace benthic {
namespace {

const DescriptorParams kPaper = world_params(Preset::paper).descriptors;
const DescriptorParams kOriginal = world_params(Preset::original_2016).descriptors;
const double kSubPitch = 500.0 / 45.0 + 1.0;  // the 2016 sub-pixel pitch g

std::vector<double> radii_of(std::size_t n, double r) {
  return std::vector<double>(n, r);
}

void observe(DescriptorRecorder& recorder, double clock, const std::vector<Vec3>& cells,
             double radius = 40.0) {
  const std::vector<double> radii = radii_of(cells.size(), radius);
  recorder.observe(clock, cells, radii, cells.size());
}

// Pixel (row, column) of an image of side `size`.
double pixel(const std::vector<double>& image, int size, int row, int column) {
  return image[static_cast<std::size_t>(row * size + column)];
}

// The pixels whose value is not 0, as (row, column, value).
struct Lit {
  int row, column;
  double value;
  friend bool operator==(const Lit&, const Lit&) = default;
};
std::vector<Lit> lit_pixels(const std::vector<double>& image, int size) {
  std::vector<Lit> lit;
  for (int row = 0; row < size; ++row)
    for (int column = 0; column < size; ++column)
      if (pixel(image, size, row, column) != 0.0)
        lit.push_back({row, column, pixel(image, size, row, column)});
  return lit;
}

// Rotation (or reflection when `mirror`) about a random axis, as a matrix.
Eigen::Matrix3d random_orthogonal(std::mt19937& rng, bool mirror) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const Vec3 axis = Vec3(normal(rng), normal(rng), normal(rng)).normalized();
  Eigen::Matrix3d m = Eigen::AngleAxisd(1.0 + normal(rng), axis).toRotationMatrix();
  if (mirror) m.col(0) = -m.col(0);
  return m;
}

// ---------------------------------------------------------------------------------------- Nm0

TEST(Nm0, SurvivalMaxCellsAndLowestCentre) {
  DescriptorRecorder recorder(kPaper);
  observe(recorder, 0.5, {{0, -100, 0}, {0, -300, 0}, {0, 10, 0}});
  observe(recorder, 1.0, {{0, -500, 0}, {0, -1600, 0}, {0, 0, 0}, {0, 5, 0}, {0, 7, 0}});
  observe(recorder, 1.5, {{0, -200, 0}, {0, -250, 0}});
  const Descriptors d = recorder.finish(1.5);
  EXPECT_EQ(d.nm0[0], 1.5);
  EXPECT_EQ(d.nm0[1], 5.0);
  EXPECT_EQ(d.nm0[2], -500.0 / 40.0);  // the cell at -1600 is below the floor
}

TEST(Nm0, MinimumStartsAtZeroAndTheSeedCounts) {
  // A seed that dies in its first step: the maximum is the seed, the depth minimum stays 0.
  DescriptorRecorder dead(kPaper);
  observe(dead, 1.0 / 150.0, {});
  EXPECT_EQ(dead.finish(1.0 / 150.0).nm0, (std::array<double, 3>{1.0 / 150.0, 1.0, 0.0}));
  // An organism that stays in the sea never gets below 0.
  DescriptorRecorder floating(kPaper);
  observe(floating, 1.0, {{0, 100, 0}, {50, 300, 0}});
  EXPECT_EQ(floating.finish(1.0).nm0[2], 0.0);
}

TEST(Nm0, CentresAtTheFloorAreIgnored) {
  DescriptorRecorder recorder(kPaper);
  observe(recorder, 1.0, {{0, -1500, 0}});
  EXPECT_EQ(recorder.finish(1.0).nm0[2], 0.0);
  observe(recorder, 2.0, {{0, -1499, 0}});
  EXPECT_EQ(recorder.finish(2.0).nm0[2], -1499.0 / 40.0);
}

// ---------------------------------------------------------------------------------------- Nm1

TEST(Nm1, EachSnapshotIsTheFirstStepPastItsTime) {
  // paper times 10, 20, 50, 75, 100; the run stops at 80.
  DescriptorRecorder recorder(kPaper);
  observe(recorder, 5.0, {{0, -100, 0}});
  observe(recorder, 10.0, {{0, -120, 0}});  // not past 10
  observe(recorder, 10.5, {{0, -140, 0}, {0, -80, 0}});
  observe(recorder, 11.0, {{0, -999, 0}});
  observe(recorder, 20.25, {{0, -200, 0}, {0, 20, 0}, {0, -1700, 0}});
  observe(recorder, 60.0, {{0, 30, 0}});
  observe(recorder, 80.0, {{0, -40, 0}, {0, -60, 0}});
  const Descriptors d = recorder.finish(80.0);
  const std::array<double, 10> expected{2,         -140.0 / 40, 3,          -200.0 / 40, 1,
                                        30.0 / 40, 2,           -60.0 / 40, -10,         0};
  EXPECT_EQ(d.nm1, expected);
}

TEST(Nm1, NoCellAliveIsZeroZero) {
  DescriptorRecorder recorder(kPaper);
  observe(recorder, 9.0, {{0, -80, 0}});
  observe(recorder, 10.01, {});
  const Descriptors d = recorder.finish(10.01);
  EXPECT_EQ(d.nm1[0], 0.0);
  EXPECT_EQ(d.nm1[1], 0.0);
  EXPECT_EQ(d.nm1[2], -10.0);  // t = 20 never reached
}

TEST(Nm1, TheMinimumStartsAt10000WhenEveryCentreIsBelowTheFloor) {
  DescriptorRecorder recorder(kPaper);
  observe(recorder, 10.5, {{0, -1600, 0}, {0, -2000, 0}});
  EXPECT_EQ(recorder.finish(10.5).nm1[1], 10000.0 / 40.0);
}

TEST(Nm1, SnapshotsCloserThanAStepShareIt) {
  DescriptorParams params = kPaper;
  params.snapshot_times = {1.0, 1.001, 1.002, 50.0, 60.0};
  DescriptorRecorder recorder(params);
  observe(recorder, 0.99, {{0, -80, 0}});
  observe(recorder, 1.01, {{0, -90, 0}, {100, -70, 0}});
  const Descriptors d = recorder.finish(1.01);
  for (int s = 0; s < 3; ++s) {
    EXPECT_EQ(d.nm1[2 * s], 2.0);
    EXPECT_EQ(d.nm1[2 * s + 1], -90.0 / 40.0);
  }
  const std::size_t n = 400;
  EXPECT_TRUE(std::equal(d.nm2.begin(), d.nm2.begin() + n, d.nm2.begin() + n));
  EXPECT_TRUE(std::equal(d.nm2.begin(), d.nm2.begin() + n, d.nm2.begin() + 2 * n));
}

TEST(Nm1, OnlyTheFirstCellCountEntriesAreRead) {
  DescriptorRecorder recorder(kPaper);
  const std::vector<Vec3> cells{{0, -80, 0}, {0, -900, 0}};  // the second is spare capacity
  const std::vector<double> radii{40.0, 40.0};
  recorder.observe(10.5, cells, radii, 1);
  const Descriptors d = recorder.finish(10.5);
  EXPECT_EQ(d.nm1[0], 1.0);
  EXPECT_EQ(d.nm1[1], -2.0);
  EXPECT_EQ(d.nm0[2], -2.0);
}

TEST(DescriptorRecorder, NeedsFiveSnapshotTimes) {
  DescriptorParams params = kPaper;
  params.snapshot_times = {10.0, 20.0};
  EXPECT_THROW(DescriptorRecorder{params}, std::invalid_argument);
}

// ---------------------------------------------------------------------------------------- Nm2

TEST(Nm2, UnreachedSnapshotsRepeatTheFinalState) {
  DescriptorRecorder recorder(kPaper);
  const std::vector<Vec3> early{{0, -80, 0}};
  const std::vector<Vec3> later{{0, -80, 0}, {60, -80, 0}};
  const std::vector<Vec3> final_state{{0, -80, 0}, {60, -80, 0}, {0, -20, 50}};
  observe(recorder, 10.5, early);
  observe(recorder, 20.5, later);
  observe(recorder, 30.0, final_state);
  const Descriptors d = recorder.finish(30.0);
  ASSERT_EQ(d.nm2.size(), 5u * 400u);
  const auto image = [&](int s) {
    return std::vector<double>(d.nm2.begin() + s * 400, d.nm2.begin() + (s + 1) * 400);
  };
  EXPECT_EQ(image(0), organism_image(kPaper, early, radii_of(1, 40.0)));
  EXPECT_EQ(image(1), organism_image(kPaper, later, radii_of(2, 40.0)));
  const std::vector<double> last = organism_image(kPaper, final_state, radii_of(3, 40.0));
  for (int s = 2; s < 5; ++s) EXPECT_EQ(image(s), last) << "snapshot " << s;
  EXPECT_NE(image(1), last);
}

TEST(Nm2, ARunThatDiesOutRepeatsAnEmptyImage) {
  DescriptorRecorder recorder(kOriginal);
  observe(recorder, 10.5, {{0, -60, 0}});
  observe(recorder, 12.0, {});
  const Descriptors d = recorder.finish(12.0);
  ASSERT_EQ(d.nm2.size(), 5u * 225u);
  EXPECT_GT(std::accumulate(d.nm2.begin(), d.nm2.begin() + 225, 0.0), 0.0);
  EXPECT_EQ(std::accumulate(d.nm2.begin() + 225, d.nm2.end(), 0.0), 0.0);
}

// pca images: 20 x 20 pixels of pitch 27; pixel i has its centre at (i + 0.5) 27 - 270 along its
// axis, so the centroid sits on the corner shared by pixels 9 and 10.

TEST(PcaImage, OneCellIsACentredDisk) {
  const std::vector<Vec3> cell{{123, -45, 67}};
  // R = 40 covers the 4 pixel centres at (+-13.5, +-13.5) only ((13.5, 40.5) is 42.7 away).
  EXPECT_EQ(lit_pixels(organism_image(kPaper, cell, radii_of(1, 40.0)), 20),
            (std::vector<Lit>{{9, 9, 1}, {9, 10, 1}, {10, 9, 1}, {10, 10, 1}}));
  // R = 45 also covers the 8 at (+-13.5, +-40.5) and (+-40.5, +-13.5), not (40.5, 40.5).
  const auto lit = lit_pixels(organism_image(kPaper, cell, radii_of(1, 45.0)), 20);
  EXPECT_EQ(lit.size(), 12u);
  for (const Lit& p : lit) {
    EXPECT_TRUE(p.row >= 8 && p.row <= 11) << p.row;
    EXPECT_TRUE(p.column >= 8 && p.column <= 11) << p.column;
    EXPECT_FALSE((p.row == 8 || p.row == 11) && (p.column == 8 || p.column == 11));
  }
}

TEST(PcaImage, TwoCellsLieAlongAxisOneWhateverTheirOrientation) {
  // 108 apart: each centre is 54 from the centroid, between pixel centres 40.5 and 67.5
  // (columns 11, 12 and 8, 7); R = 40 covers rows 9 and 10.
  const std::vector<Lit> expected{{9, 7, 1},  {9, 8, 1},  {9, 11, 1},  {9, 12, 1},
                                  {10, 7, 1}, {10, 8, 1}, {10, 11, 1}, {10, 12, 1}};
  const std::vector<Vec3> pair{{-54, -100, 0}, {54, -100, 0}};
  EXPECT_EQ(lit_pixels(organism_image(kPaper, pair, radii_of(2, 40.0)), 20), expected);
  std::mt19937 rng(1);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Matrix3d turn = random_orthogonal(rng, trial % 2 == 1);
    const std::vector<Vec3> moved{turn * pair[0] + Vec3(7, 8, 9), turn * pair[1] + Vec3(7, 8, 9)};
    EXPECT_EQ(lit_pixels(organism_image(kPaper, moved, radii_of(2, 40.0)), 20), expected);
  }
}

TEST(PcaImage, FourCellRectangleInATiltedPlane) {
  // Cells at (+-81, +-27) in the plane of two tilted unit vectors; R = 20 covers the four pixel
  // centres around each ((13.5^2 + 13.5^2) < 20^2): columns 6, 7 | 12, 13 and rows 8, 9 | 10, 11.
  const Vec3 long_side = Vec3(1, 1, 0).normalized();
  const Vec3 short_side = Vec3(-1, 1, 2).normalized();
  std::vector<Vec3> cells;
  for (double u : {-81.0, 81.0})
    for (double v : {-27.0, 27.0})
      cells.push_back(Vec3(5, -300, 9) + u * long_side + v * short_side);
  const auto lit = lit_pixels(organism_image(kPaper, cells, radii_of(4, 20.0)), 20);
  EXPECT_EQ(lit.size(), 16u);
  for (const Lit& p : lit) {
    EXPECT_EQ(p.value, 1.0);
    EXPECT_TRUE(p.row >= 8 && p.row <= 11) << p.row;
    EXPECT_TRUE(p.column == 6 || p.column == 7 || p.column == 12 || p.column == 13) << p.column;
  }
}

TEST(PcaImage, PixelsCountOverlappingCells) {
  const std::vector<Vec3> twins{{0, -80, 0}, {0, -80, 0}};
  const auto lit = lit_pixels(organism_image(kPaper, twins, radii_of(2, 40.0)), 20);
  ASSERT_EQ(lit.size(), 4u);
  for (const Lit& p : lit) EXPECT_EQ(p.value, 2.0);
}

TEST(PcaImage, CellsBeyondTheEdgesAreCutOff) {
  const std::vector<Vec3> far_pair{{-1000, 0, 0}, {1000, 0, 0}};
  for (const DescriptorParams& params : {kPaper, kOriginal})
    EXPECT_TRUE(
        lit_pixels(organism_image(params, far_pair, radii_of(2, 40.0)), params.image_size).empty());
}

TEST(PcaImage, InvariantUnderRigidMotionsAndMirrors) {
  std::mt19937 rng(21);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Vec3> cells;
  for (int i = 0; i < 40; ++i)  // an elongated, skewed cloud
    cells.push_back(Vec3(60 * std::exp(0.8 * normal(rng)), 35 * normal(rng), 10 * normal(rng)));
  const std::vector<double> radii = radii_of(cells.size(), 40.0);
  const std::vector<double> image = organism_image(kPaper, cells, radii);
  EXPECT_GT(lit_pixels(image, 20).size(), 30u);
  for (int trial = 0; trial < 6; ++trial) {
    const Eigen::Matrix3d turn = random_orthogonal(rng, trial % 2 == 1);
    std::vector<Vec3> moved;
    for (const Vec3& p : cells) moved.push_back(turn * p + Vec3(300, -700, 50));
    EXPECT_EQ(organism_image(kPaper, moved, radii), image) << "trial " << trial;
  }
}

TEST(PcaFrame, AxesAreOrthonormalAndPointTowardTheLongTail) {
  // Three cells on a line, the far one at +200: the positive third moment is on its side.
  const std::vector<Vec3> cells{{0, -80, 0}, {0, -80, 50}, {0, -80, 200}};
  const ImageFrame f = pca_frame(cells);
  EXPECT_NEAR(f.axis1.norm(), 1.0, 1e-12);
  EXPECT_NEAR(f.axis2.norm(), 1.0, 1e-12);
  EXPECT_NEAR(f.axis1.dot(f.axis2), 0.0, 1e-12);
  EXPECT_NEAR(f.axis1.z(), 1.0, 1e-12);
  EXPECT_EQ(f.centre, Vec3(0, -80, 250.0 / 3.0));
  // Mirrored, the axis follows the tail.
  const std::vector<Vec3> mirrored{{0, -80, 0}, {0, -80, -50}, {0, -80, -200}};
  EXPECT_NEAR(pca_frame(mirrored).axis1.z(), -1.0, 1e-12);
  // Symmetric: the largest component is made positive.
  const std::vector<Vec3> symmetric{{-30, 0, -100}, {30, 0, 100}};
  EXPECT_GT(pca_frame(symmetric).axis1.z(), 0.9);
}

// original-2016 images: 15 x 15 pixels, each the mean of 3 x 3 sub-pixels of pitch g = 500/45 + 1;
// the centre sits on the lower corner of sub-pixel 22 (block 7, one sub-pixel in).
//
// One cell of R = 40 (R/g = 3.30): a sub-pixel at (a, b) sub-pixel centres away (half-integers)
// counts when a^2 + b^2 <= 10.908. In blocks 6, 7, 8 along both axes (the cell's corner being
// one sub-pixel into block 7) that gives, in ninths:
//     3 6 1
//     6 9 3
//     1 3 0
constexpr double kOneCellPattern[3][3] = {{3, 6, 1}, {6, 9, 3}, {1, 3, 0}};

// The image made of one-cell patterns whose centre blocks are (row, column) pairs.
std::vector<double> patterns_at(const std::vector<std::pair<int, int>>& centres) {
  std::vector<double> image(225, 0.0);
  for (const auto& [row, column] : centres)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        image[static_cast<std::size_t>((row - 1 + a) * 15 + column - 1 + b)] +=
            kOneCellPattern[a][b] / 9.0;
  return image;
}

void expect_images_near(const std::vector<double>& actual, const std::vector<double>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i)
    EXPECT_NEAR(actual[i], expected[i], 1e-12) << "row " << i / 15 << " column " << i % 15;
}

TEST(Original2016Image, OneCellIsTheSubPixelDisk) {
  const std::vector<Vec3> cell{{10, -60, -20}};
  expect_images_near(organism_image(kOriginal, cell, radii_of(1, 40.0)), patterns_at({{7, 7}}));
  const ImageFrame f = original_2016_frame(cell);
  EXPECT_EQ(f.centre, cell[0]);
  EXPECT_EQ(f.axis1, Vec3(1, 0, 0));
  EXPECT_EQ(f.axis2, Vec3(0, -1, 0));  // x cross z
}

TEST(Original2016Image, TwoCellsTwelveSubPixelsApart) {
  // 12 g apart along x: each is 6 g (2 blocks) from the midpoint, the first cell toward -x
  // (axis 1 is cell 1 minus cell 0).
  const std::vector<Vec3> pair{{-6 * kSubPitch, -60, 0}, {6 * kSubPitch, -60, 0}};
  expect_images_near(organism_image(kOriginal, pair, radii_of(2, 40.0)),
                     patterns_at({{7, 5}, {7, 9}}));
  const std::vector<Vec3> reversed{pair[1], pair[0]};  // axis 1 flips: the same picture
  expect_images_near(organism_image(kOriginal, reversed, radii_of(2, 40.0)),
                     patterns_at({{7, 5}, {7, 9}}));
}

TEST(Original2016Image, CollinearCellsAreCentredOnTheFirstTwo) {
  // Three cells on the x axis at 0, 6 g, 18 g: no plane fits, so the image is centred on the
  // midpoint of the first two (3 g), not on the centroid (8 g): the cells sit -1, +1, +5 blocks
  // from the centre, and the first two patterns overlap in column 7.
  const std::vector<Vec3> line{{0, 0, 0}, {6 * kSubPitch, 0, 0}, {18 * kSubPitch, 0, 0}};
  expect_images_near(organism_image(kOriginal, line, radii_of(3, 40.0)),
                     patterns_at({{7, 6}, {7, 8}, {7, 12}}));
  EXPECT_EQ(original_2016_frame(line).centre, Vec3(3 * kSubPitch, 0, 0));
}

TEST(Original2016Frame, PlanarCellsGiveThePlaneNormalAndTheLongestPair) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Vec3 e1 = Vec3(1, 2, 3).normalized();
  const Vec3 e2 = e1.cross(Vec3(0, 0, 1)).normalized();
  std::vector<Vec3> cells;
  for (int i = 0; i < 8; ++i)
    cells.push_back(Vec3(10, -200, 30) + 100 * unit(rng) * e1 + 60 * unit(rng) * e2);
  const ImageFrame f = original_2016_frame(cells);
  const Vec3 normal = f.axis1.cross(f.axis2);
  EXPECT_NEAR(std::abs(normal.dot(e1.cross(e2))), 1.0, 1e-9);
  Vec3 longest = Vec3::Zero();
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (std::size_t j = i + 1; j < cells.size(); ++j)
      if ((cells[j] - cells[i]).norm() > longest.norm()) longest = cells[j] - cells[i];
  EXPECT_NEAR(f.axis1.dot(longest.normalized()), 1.0, 1e-9);  // in-plane: projection is itself
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : cells) centroid += p / 8.0;
  EXPECT_NEAR((f.centre - centroid).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace benthic
