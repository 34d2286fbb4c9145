// A trajectory whose damaged global heap makes libhdf5 1.10.8 loop in H5HG_read while it reads
// the file's `schema` attribute (found by fuzz_trajectory): the reading child is killed after
// its time (60 s for this small file) and the file refused. Label `slow`: it takes that minute.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>

#include "io/store_testing.hpp"
#include "io/store/trajectory_file.hpp"

namespace benthic {
namespace {

using ::testing::HasSubstr;

TEST(DamagedFilesSlow, ATrajectoryOnWhichTheHdf5LibraryLoopsIsRefusedAfterItsTime) {
  const auto start = std::chrono::steady_clock::now();
  const std::string error = test::store_error_of([] {
    read_trajectory(std::filesystem::path(BENTHIC_SOURCE_DIR) / "tests" / "data" / "damaged" /
                    "trajectory-hangs-hdf5.h5");
  });
  EXPECT_THAT(error, HasSubstr("damaged HDF5 file: the HDF5 library did not finish reading it in "
                               "60 s"));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(90));
}

}  // namespace
}  // namespace benthic
