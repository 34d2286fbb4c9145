// Where a reading child crashed (io/h5/isolation.hpp): in the HDF5 library, which damaged files
// are known to crash (Debian 12's libhdf5 1.10.8), or in benthic's own reading code, which no
// file may crash. The child's signal handler writes its stack, as backtrace_symbols_fd prints it,
// to the pipe its parent reads; the parent names the first frame that is not the C or C++
// runtime's (free, abort, memcpy are where a crash shows, not where it is made).
#pragma once

#include <string>

namespace benthic::h5 {

// The byte a crashing child writes before its stack: the parent tells it from the byte of a
// finished read.
inline constexpr char kCrashReportTag = 'c';

// In a child process about to read: on SIGSEGV, SIGBUS, SIGFPE, SIGILL or SIGABRT, write
// kCrashReportTag and the stack to `fd`, then die of the signal as before. Runs on its own
// stack (a stack overflow is reported too); loads what backtrace needs first, so the handler
// allocates nothing. `fd` is moved to a fixed descriptor: returns the one to write to from now on.
int report_crash_site_to(int fd);

struct CrashSite {
  // `allocator`: the crash is inside glibc's malloc or free (its consistency checks abort, or it
  // follows a damaged chunk): the heap was damaged before, by code the stack does not show, so
  // the caller in `frame` is where the damage was found, not who made it. Fuzzing found such a
  // child: libhdf5's H5HG_read copied out of bounds, and the free that found it was benthic's.
  // AddressSanitizer stops at the bad copy itself, so a sanitizer build names the culprit.
  enum class Where { hdf5_library, benthic, allocator, unknown };
  Where where = Where::unknown;
  // The frame as backtrace printed it, without its path and address, e.g.
  // "libhdf5_serial.so.103(H5MM_xfree+0x1e)".
  std::string frame;
  // For `allocator`, the allocator's own frame, e.g. "libc.so.6(__libc_free+0x6f)".
  std::string allocator_frame;
};

// The frame that decides, from the text report_crash_site_to wrote after its tag: skips the
// handler's own two frames (the handler, the signal trampoline) and then the runtimes' (libc,
// libm, libstdc++, libgcc_s, the sanitizers'), noting whether glibc's allocator was among them.
// `unknown` when nothing is left (an empty or cut report).
CrashSite crash_site_of(const std::string& stack);

}  // namespace benthic::h5
