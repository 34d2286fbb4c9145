// Files that crash the HDF5 library itself (Debian 12's libhdf5 1.10.8), found by the fuzz
// targets (tests/fuzz): here an experiment file whose variable-length string makes H5HG_read
// copy out of bounds (others, e.g. a checkpoint whose dense link storage made H5Literate free a
// wild pointer, crash only after other reads). Read directly it ends the process with SIGSEGV; the
// readers read them in a child process first (io/h5/isolation.hpp) and refuse them with a
// StoreError.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

#include "io/h5/isolation.hpp"
#include "io/store/experiment_file.hpp"
#include "io/store/trajectory_file.hpp"
#include "io/store_testing.hpp"

namespace benthic {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kDamaged =
    std::filesystem::path(BENTHIC_SOURCE_DIR) / "tests" / "data" / "damaged";

TEST(DamagedFiles, AnExperimentFileThatCrashesTheHdf5LibraryIsAStoreError) {
  const std::string error =
      test::store_error_of([] { read_experiment_file(kDamaged / "experiment-crashes-hdf5.h5"); });
  EXPECT_THAT(error, HasSubstr("damaged HDF5 file: reading it crashed the HDF5 library"));
}

TEST(DamagedFiles, AReadThatOnlyThrowsIsLeftToTheCaller) {
  int calls = 0;
  EXPECT_NO_THROW(h5::survive_reading("x.h5", [&] {
    ++calls;  // in the child: the parent's count stays 0
    throw StoreError("x.h5", "", "bad");
  }));
  EXPECT_EQ(calls, 0);
  EXPECT_THAT(test::store_error_of([] { h5::survive_reading("x.h5", [] { std::abort(); }); }),
              HasSubstr("x.h5: damaged HDF5 file: reading it crashed the HDF5 library (Aborted"));
  EXPECT_THAT(test::store_error_of([] {
                h5::survive_reading(
                    "x.h5", [] { ::pause(); }, 0.2);
              }),
              HasSubstr("did not finish reading it in 0 s"));
}

// BENTHIC_HDF5_READ_SECONDS replaces the 60 s a reading child gets (a slow shared filesystem may
// need more, the fuzz targets take 2): the trajectory on which libhdf5 loops (the slow test waits
// the whole minute for it) is refused after 1 s, and a value that is not a positive number is an
// error naming the variable.
class ReadSecondsVariable {
 public:
  explicit ReadSecondsVariable(const char* value) {
    ::setenv("BENTHIC_HDF5_READ_SECONDS", value, 1);
  }
  ~ReadSecondsVariable() { ::unsetenv("BENTHIC_HDF5_READ_SECONDS"); }
};

TEST(DamagedFiles, TheReadTimeLimitComesFromTheEnvironmentWhenSet) {
  EXPECT_EQ(h5::base_read_seconds(), h5::kBaseReadSeconds);
  {
    const ReadSecondsVariable one("1");
    EXPECT_EQ(h5::base_read_seconds(), 1.0);
    EXPECT_THAT(
        test::store_error_of([] { read_trajectory(kDamaged / "trajectory-hangs-hdf5.h5"); }),
        HasSubstr("damaged HDF5 file: the HDF5 library did not finish reading it in 1 s"));
  }
  for (const char* bad : {"0", "-3", "soon", "2s", "nan", "inf"}) {
    const ReadSecondsVariable wrong(bad);
    EXPECT_THAT(test::store_error_of([] { h5::base_read_seconds(); }),
                HasSubstr("BENTHIC_HDF5_READ_SECONDS: must be a positive number of seconds, not '" +
                          std::string(bad) + "'"))
        << bad;
  }
}

// The child held the parent's descriptors, the experiment directory's lock among them: a
// resume started just after a kill -9 of a process reading a file found the directory in use.
TEST(DamagedFiles, TheReadingChildHoldsNoneOfTheParentsDescriptors) {
  test::TempDirectory here;
  const int fd = ::open((here / "lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  ASSERT_GE(fd, 0);
  EXPECT_NO_THROW(h5::survive_reading("x.h5", [fd] {
    if (::fcntl(fd, F_GETFD) != -1) std::abort();  // still open in the child
  }));
  ::close(fd);
}

}  // namespace
}  // namespace benthic
