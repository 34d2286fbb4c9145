#include "io/h5/crash_site.hpp"

#include <execinfo.h>
#include <signal.h>
#include <unistd.h>

#include <sstream>
#include <vector>

namespace benthic::h5 {
namespace {

// The descriptor the report goes to, fixed so that the handler needs no state of its own: the
// child moves the pipe's end there.
constexpr int kReportFd = 3;
constexpr int kMaxFrames = 64;

extern "C" void write_crash_site(int signal) {
  void* frames[kMaxFrames];
  const int n = ::backtrace(frames, kMaxFrames);
  const ssize_t written = ::write(kReportFd, &kCrashReportTag, 1);
  (void)written;
  ::backtrace_symbols_fd(frames, n, kReportFd);
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

// `frame` as short_frame shows it: whose it is, by the object's name.
bool is_runtime(const std::string& frame) {
  // The sanitizers' runtimes too: under ASan a bad free or copy in libhdf5 shows first in its
  // interceptor (with ASAN_OPTIONS=abort_on_error=1 its report ends in SIGABRT, not exit 1).
  for (const char* runtime : {"libc.so", "libm.so", "libstdc++.so", "libgcc_s.so", "ld-linux",
                              "libasan.so", "libubsan.so", "liblsan.so", "linux-vdso"})
    if (frame.rfind(runtime, 0) == 0) return true;
  return false;
}

// glibc's allocator by the entry points it exports (its checks, malloc_printerr and
// _int_free, are not exported and show as bare offsets below them). The sanitizers' interceptors
// are not in the list: they stop at the bad call itself, so their caller is the culprit.
bool is_glibc_allocator(const std::string& frame) {
  if (frame.rfind("libc.so", 0) != 0) return false;
  const std::size_t open = frame.find('(');
  const std::size_t end = frame.find_first_of("+)", open);
  if (open == std::string::npos || end == std::string::npos) return false;
  const std::string symbol = frame.substr(open + 1, end - open - 1);
  for (const char* entry :
       {"malloc",        "free",           "calloc",          "realloc",        "cfree",
        "reallocarray",  "memalign",       "aligned_alloc",   "posix_memalign", "valloc",
        "pvalloc",       "malloc_trim",    "malloc_info",     "__libc_malloc",  "__libc_free",
        "__libc_calloc", "__libc_realloc", "__libc_memalign", "__libc_valloc",  "__libc_pvalloc"})
    if (symbol == entry) return true;
  return false;
}

// "/lib/x86_64-linux-gnu/libhdf5_serial.so.103(H5MM_xfree+0x1e)[0x7f...]" ->
// "libhdf5_serial.so.103(H5MM_xfree+0x1e)": the object's name and the symbol, no addresses.
std::string short_frame(const std::string& frame) {
  const std::size_t open = frame.find('(');
  const std::size_t slash = frame.rfind('/', open);
  std::string shown = frame.substr(slash == std::string::npos ? 0 : slash + 1);
  const std::size_t bracket = shown.find(" [");
  if (bracket != std::string::npos) shown.resize(bracket);
  const std::size_t address = shown.find('[');
  if (address != std::string::npos) shown.resize(address);
  return shown;
}

}  // namespace

int report_crash_site_to(int fd) {
  if (fd != kReportFd) {
    ::dup2(fd, kReportFd);
    ::close(fd);
  }
  // backtrace loads libgcc_s on its first call, which allocates: done here, not in the handler.
  void* warm[1];
  ::backtrace(warm, 1);
  // Its own stack, so that a stack overflow can be reported. The child lives for one read, and
  // the stack with it.
  auto* stack = new std::vector<char>(std::size_t{1} << 16);
  stack_t alternate{};
  alternate.ss_sp = stack->data();
  alternate.ss_size = stack->size();
  ::sigaltstack(&alternate, nullptr);
  struct sigaction action {};
  action.sa_handler = write_crash_site;
  action.sa_flags = SA_ONSTACK | SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  for (const int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT})
    ::sigaction(signal, &action, nullptr);
  return kReportFd;
}

CrashSite crash_site_of(const std::string& stack) {
  std::vector<std::string> frames;
  std::istringstream lines(stack);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) frames.push_back(line);
  // The handler and the signal trampoline come first.
  std::string allocator_frame;
  for (std::size_t i = 2; i < frames.size(); ++i) {
    const std::string frame = short_frame(frames[i]);
    if (is_runtime(frame)) {
      if (allocator_frame.empty() && is_glibc_allocator(frame)) allocator_frame = frame;
      continue;
    }
    if (!allocator_frame.empty()) return {CrashSite::Where::allocator, frame, allocator_frame};
    // By its object, or, for an HDF5 linked into the program (a static build), by its symbol's
    // H5 prefix (a stripped static build shows no symbols: its crashes read as benthic's).
    const bool library = frame.rfind("libhdf5", 0) == 0 || frame.rfind("libsz", 0) == 0 ||
                         frame.rfind("libz.so", 0) == 0 || frame.rfind("libaec", 0) == 0 ||
                         frame.find("(H5") != std::string::npos;
    return {library ? CrashSite::Where::hdf5_library : CrashSite::Where::benthic, frame, ""};
  }
  return {};
}

}  // namespace benthic::h5
