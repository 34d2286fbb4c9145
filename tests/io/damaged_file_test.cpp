// Files that crash the HDF5 library itself (Debian 12's libhdf5 1.10.8), found by the fuzz
// targets (tests/fuzz): here an experiment file whose variable-length string makes H5HG_read
// copy out of bounds (others, e.g. a checkpoint whose dense link storage made H5Literate free a
// wild pointer, crash only after other reads). Read directly it ends the process with SIGSEGV; the
// readers read them in a child process first (io/h5/isolation.hpp) and refuse them with a
// StoreError naming the frame where the child crashed (io/h5/crash_site.hpp).
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>

#include "io/h5/crash_site.hpp"
#include "io/h5/isolation.hpp"
#include "io/store/experiment_file.hpp"
#include "io/store/trajectory_file.hpp"
#include "io/store_testing.hpp"

namespace benthic {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kDamaged =
    std::filesystem::path(BENTHIC_SOURCE_DIR) / "tests" / "data" / "damaged";

// `read` in a reading child, as the readers run theirs, with nothing to send back.
void run_in_child(const std::function<void()>& read, double seconds = 0) {
  h5::read_in_child(
      "x.h5",
      [&] {
        read();
        return std::string();
      },
      seconds);
}

TEST(DamagedFiles, AnExperimentFileThatCrashesTheHdf5LibraryIsAStoreError) {
  const std::string error =
      test::store_error_of([] { read_experiment_file(kDamaged / "experiment-crashes-hdf5.h5"); });
  EXPECT_THAT(error, HasSubstr("damaged HDF5 file: reading it crashed the HDF5 library ("));
  // The child names the frame: inside libhdf5, not benthic's code.
  EXPECT_THAT(error, HasSubstr(" in libhdf5"));
}

// A crash in benthic's own code in the child is not blamed on the file or the library (before,
// every crash was "reading it crashed the HDF5 library", and the fuzz targets could not see a
// crash of benthic's readers at all).
void crash_in_benthic() {
  volatile int* nowhere = nullptr;
  *nowhere = 1;
}

TEST(DamagedFiles, ACrashInBenthicsOwnCodeIsNamedAsABugOfBenthic) {
  try {
    run_in_child([] { crash_in_benthic(); });
    FAIL() << "no error";
  } catch (const h5::IsolatedReadError& error) {
    EXPECT_EQ(error.ending(), h5::IsolatedReadError::Ending::benthic_crashed);
    EXPECT_THAT(
        error.what(),
        HasSubstr("x.h5: reading it crashed benthic's own reading code (Segmentation fault in "));
    EXPECT_THAT(error.what(), HasSubstr("a bug of benthic, not of the file"));
  }
  EXPECT_THAT(test::store_error_of([] { run_in_child([] { std::abort(); }); }),
              HasSubstr("x.h5: reading it crashed benthic's own reading code (Aborted in "));
}

// Deep enough to overflow any stack: the report's handler runs on a stack of its own.
[[gnu::noinline]] int recurse_without_end(int depth) {
  if (depth == std::numeric_limits<int>::max()) return 0;  // never: the stack ends long before
  volatile char frame[512];
  frame[depth % 512] = static_cast<char>(depth);
  return recurse_without_end(depth + 1) + frame[(depth * 7) % 512];
}

TEST(DamagedFiles, AStackOverflowInTheChildIsReportedWithItsFrame) {
  EXPECT_THAT(
      test::store_error_of([] { run_in_child([] { recurse_without_end(0); }); }),
      HasSubstr("x.h5: reading it crashed benthic's own reading code (Segmentation fault in "));
}

TEST(DamagedFiles, TheCrashSiteIsTheFirstFrameOutsideTheRuntime) {
  const std::string handler =
      "./benthic(+0x1234)[0x55]\n/lib/x86_64-linux-gnu/libc.so.6(+0x3bfd0)[0x7f]\n";
  const h5::CrashSite library =
      h5::crash_site_of(handler +
                        "/lib/x86_64-linux-gnu/libc.so.6(memcpy+0x1a)[0x7f1]\n"
                        "/lib/x86_64-linux-gnu/libhdf5_serial.so.103(H5MM_xfree+0x1e)[0x7f2]\n"
                        "./benthic(_ZN7benthic12read_somethingEv+0x10)[0x56]\n");
  EXPECT_EQ(library.where, h5::CrashSite::Where::hdf5_library);
  EXPECT_EQ(library.frame, "libhdf5_serial.so.103(H5MM_xfree+0x1e)");
  EXPECT_EQ(library.allocator_frame, "");
  const h5::CrashSite ours = h5::crash_site_of(
      handler + "/lib/x86_64-linux-gnu/libstdc++.so.6(+0x9a)[0x7f3]\n./benthic(+0x99)[0x57]\n");
  EXPECT_EQ(ours.where, h5::CrashSite::Where::benthic);
  EXPECT_EQ(ours.frame, "benthic(+0x99)");
  const h5::CrashSite linked_in =
      h5::crash_site_of(handler + "/opt/bin/benthic(H5HG_read+0x3c)[0x58]\n");
  EXPECT_EQ(linked_in.where, h5::CrashSite::Where::hdf5_library);
  EXPECT_EQ(linked_in.frame, "benthic(H5HG_read+0x3c)");
  EXPECT_EQ(h5::crash_site_of("").where, h5::CrashSite::Where::unknown);
  EXPECT_EQ(h5::crash_site_of(handler).where, h5::CrashSite::Where::unknown);
}

// glibc's allocator aborts ("corrupted double-linked list") or faults on a heap that other code
// damaged before: its caller is where the damage was found, not who made it. Fuzzing found a
// trajectory on which libhdf5's H5HG_read copied out of bounds and a later free in benthic's
// code aborted: that was named a crash of benthic's code.
TEST(DamagedFiles, ACrashInTheAllocatorNamesNoCulprit) {
  const std::string handler =
      "./benthic(+0x1234)[0x55]\n/lib/x86_64-linux-gnu/libc.so.6(+0x3bfd0)[0x7f]\n";
  const std::string glibc_abort =
      "/lib/x86_64-linux-gnu/libc.so.6(gsignal+0x12)[0x7f1]\n"
      "/lib/x86_64-linux-gnu/libc.so.6(abort+0xd3)[0x7f2]\n"
      "/lib/x86_64-linux-gnu/libc.so.6(+0x7f42f)[0x7f3]\n"
      "/lib/x86_64-linux-gnu/libc.so.6(+0x96af6)[0x7f4]\n";
  for (const char* entry : {"__libc_free+0x6f", "malloc+0x2d0", "__libc_realloc+0x20"}) {
    const h5::CrashSite site = h5::crash_site_of(
        handler + glibc_abort + "/lib/x86_64-linux-gnu/libc.so.6(" + entry + ")[0x7f5]\n" +
        "/lib/x86_64-linux-gnu/libstdc++.so.6(_ZdlPv+0x9)[0x7f6]\n./benthic(+0xd303d)[0x56]\n");
    EXPECT_EQ(site.where, h5::CrashSite::Where::allocator) << entry;
    EXPECT_EQ(site.frame, "benthic(+0xd303d)");
    EXPECT_EQ(site.allocator_frame, std::string("libc.so.6(") + entry + ")");
  }
  // An interceptor of a sanitizer stops at the bad call itself: its caller is the culprit.
  const h5::CrashSite sanitized =
      h5::crash_site_of(handler +
                        "/lib/x86_64-linux-gnu/libasan.so.8(__interceptor_free+0xa8)[0x7f1]\n"
                        "/lib/x86_64-linux-gnu/libhdf5_serial.so.103(H5HG_read+0xce)[0x7f2]\n");
  EXPECT_EQ(sanitized.where, h5::CrashSite::Where::hdf5_library);
}

// A real damaged heap in the child: freed twice. glibc's check aborts in free; under
// AddressSanitizer the double free is reported at the second free, in this file.
[[gnu::noinline]] void free_twice() {
  void* volatile block = std::malloc(48);
  std::free(block);
  std::free(block);
}

// How run_in_child ended `read` (a test failure if the child finished), and how a child that
// damaged its heap ends: in glibc's allocator in a plain build; under AddressSanitizer, at the
// bad access itself, in this file.
h5::IsolatedReadError isolated_error_of(const std::function<void()>& read) {
  try {
    run_in_child(read);
  } catch (const h5::IsolatedReadError& error) {
    return error;
  }
  ADD_FAILURE() << "the child finished";
  return h5::IsolatedReadError("x.h5", h5::IsolatedReadError::Ending::died, "finished");
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
constexpr auto kHeapDamageEnding = kSanitized ? h5::IsolatedReadError::Ending::benthic_crashed
                                              : h5::IsolatedReadError::Ending::heap_damaged;

TEST(DamagedFiles, AChildThatDamagedTheHeapIsNamedAsSuch) {
  const h5::IsolatedReadError error = isolated_error_of([] { free_twice(); });
  EXPECT_EQ(error.ending(), kHeapDamageEnding) << error.what();
  if (kSanitized) return;
  EXPECT_THAT(error.what(), HasSubstr("x.h5: damaged HDF5 file, or a bug: reading it damaged "
                                      "the heap (Aborted in libc.so.6("));
  EXPECT_THAT(error.what(), HasSubstr(" called from "));
  EXPECT_THAT(error.what(), HasSubstr("not known without AddressSanitizer"));
}

// A read that damages the heap and still finishes: here a write into a freed block's list links.
// Its parent would read the same and crash later, far from the file; the child walks its heap
// after the read, so it dies there and the file is refused. Fuzzing found a trajectory that did
// this to the fuzz target's own process (docs/bad-input.md).
[[gnu::noinline]] void damage_a_free_list_and_return() {
  // Above the thread cache's sizes, and between two blocks in use (so that it merges with no
  // neighbour): the freed block waits in a bin, linked through its first 16 bytes. Blocks are
  // taken until three lie side by side (a chunk is the block and its 16-byte header); the others
  // are left, as the child ends.
  constexpr std::size_t kBlock = 4000;
  constexpr std::ptrdiff_t kChunk = kBlock + 16;
  // AddressSanitizer's allocator puts red zones between blocks, and stops at the write below
  // (a use after free) whatever block it is.
  char* block = kSanitized ? static_cast<char*>(std::malloc(kBlock)) : nullptr;
  for (int attempt = 0; attempt < 1000 && block == nullptr; ++attempt) {
    char* const before = static_cast<char*>(std::malloc(kBlock));
    char* const middle = static_cast<char*>(std::malloc(kBlock));
    char* const after = static_cast<char*>(std::malloc(kBlock));
    if (middle - before == kChunk && after - middle == kChunk) block = middle;
  }
  ASSERT_NE(block, nullptr) << "no three blocks side by side";
  // Through a volatile and a compiler barrier: the compiler drops stores to freed memory that
  // nothing reads, and this one must happen.
  char* volatile freed = block;
  std::free(freed);
  std::memset(freed, 0x41, 16);
  asm volatile("" : : "r"(freed) : "memory");
}

TEST(DamagedFiles, AReadThatDamagedTheHeapAndFinishedIsCaughtInTheChild) {
  const h5::IsolatedReadError error = isolated_error_of([] { damage_a_free_list_and_return(); });
  EXPECT_EQ(error.ending(), kHeapDamageEnding) << error.what();
  if (kSanitized) return;
  // Named so whichever frames glibc's internals show (in the fuzz target's run the crash was
  // inside malloc_info, whose frames are bare offsets of libc).
  EXPECT_THAT(error.what(), HasSubstr("reading it damaged the heap (Segmentation fault in the "
                                      "check of the heap after the read, in a child"));
}

// The parent never runs the read: a read whose damage the child's heap check cannot see (a block
// still in use) would damage the parent's heap as well. Fuzzing found that: after an experiment
// file read cleanly in the child and again in the fuzz target's own process, every child forked
// from it died in free (docs/bad-input.md). What the read returned, or threw, comes back.
TEST(DamagedFiles, TheParentGetsWhatTheChildReadAndNeverReadsItself) {
  int calls = 0;
  const std::string pid = h5::read_in_child("x.h5", [&] {
    ++calls;  // in the child: the parent's count stays 0
    return std::to_string(::getpid());
  });
  EXPECT_EQ(calls, 0);
  EXPECT_NE(pid, std::to_string(::getpid()));
  EXPECT_FALSE(pid.empty());
  // Larger than a pipe's buffer, with every byte value: the parent reads as the child writes.
  std::string big(5'000'000, '\0');
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>(i * 7919 % 256);
  EXPECT_EQ(h5::read_in_child("x.h5", [&] { return big; }), big);
  EXPECT_EQ(h5::read_in_child("x.h5", [] { return std::string(); }), "");
}

TEST(DamagedFiles, WhatTheChildsReadThrewIsThrownInTheParent) {
  try {
    h5::read_in_child("x.h5", [&]() -> std::string {
      throw StoreError("runs/a.h5", "/statistics/best", "damaged: 3 rows, 4 expected");
    });
    FAIL() << "no error";
  } catch (const h5::IsolatedReadError& error) {
    FAIL() << error.what();
  } catch (const StoreError& error) {
    EXPECT_EQ(error.file(), "runs/a.h5");
    EXPECT_EQ(error.object(), "/statistics/best");
    EXPECT_EQ(error.problem(), "damaged: 3 rows, 4 expected");
  }
  EXPECT_THROW(h5::read_in_child("x.h5", []() -> std::string { throw std::bad_alloc(); }),
               std::bad_alloc);
  try {
    h5::read_in_child("x.h5", []() -> std::string { throw std::invalid_argument("odd"); });
    FAIL() << "no error";
  } catch (const StoreError& error) {
    FAIL() << error.what();
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "x.h5: odd");
  }
  EXPECT_THAT(
      test::store_error_of([] { run_in_child([] { ::_exit(3); }); }),
      HasSubstr("x.h5: damaged HDF5 file: the child process reading it died (exit status 3, "
                "where is not known)"));
  EXPECT_THAT(test::store_error_of([] { run_in_child([] { ::pause(); }, 0.2); }),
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
  struct stat lock {};
  ASSERT_EQ(::fstat(fd, &lock), 0);
  // The child may reuse the number (its report pipe moves to descriptor 3), not hold the file.
  EXPECT_NO_THROW(run_in_child([fd, lock] {
    struct stat held {};
    if (::fstat(fd, &held) == 0 && held.st_ino == lock.st_ino && held.st_dev == lock.st_dev)
      std::abort();  // still open in the child
  }));
  ::close(fd);
}

}  // namespace
}  // namespace benthic
