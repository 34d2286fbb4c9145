#include "io/h5/isolation.hpp"

#include <malloc.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "io/h5/crash_site.hpp"
#include "io/h5/store_error.hpp"

namespace benthic::h5 {
namespace {

// The byte a child writes when its read is over and it checks its heap (before its message): a
// crash after it is damage the read left in the heap.
constexpr char kHeapCheckTag = 'h';

// The child died in glibc's allocator, or in the check of its heap: `where` says which.
IsolatedReadError heap_damaged(const std::filesystem::path& file, const std::string& where) {
  return IsolatedReadError(file, IsolatedReadError::Ending::heap_damaged,
                           "damaged HDF5 file, or a bug: reading it damaged the heap (" + where +
                               ", in a child process that only read it); which code damaged it "
                               "is not known without AddressSanitizer (docs/bad-input.md)");
}

// Appends a frame: the 64-bit length of `bytes`, then `bytes`.
void append_frame_to(std::string& out, std::string_view bytes) {
  const std::uint64_t size = bytes.size();
  out.append(reinterpret_cast<const char*>(&size), sizeof size);
  out.append(bytes);
}

// The message a child that finished sends: a kind byte, then frames (a 64-bit length and as many
// bytes). kResult: one frame, what `read` returned. kStoreError: three frames, the file, the
// object and the problem. kOutOfMemory: none. kOtherError: one frame, what() of the exception.
constexpr char kResult = 'r';
constexpr char kStoreError = 's';
constexpr char kOutOfMemory = 'm';
constexpr char kOtherError = 'x';

struct ChildMessage {
  char kind = kResult;
  std::vector<std::string_view> frames;
};

// The message that `bytes` starts with, when it is all there.
std::optional<ChildMessage> whole_message(std::string_view bytes) {
  if (bytes.empty()) return std::nullopt;
  ChildMessage message{bytes[0], {}};
  std::size_t frames = 0;
  switch (message.kind) {
    case kResult:
    case kOtherError:
      frames = 1;
      break;
    case kStoreError:
      frames = 3;
      break;
    case kOutOfMemory:
      break;
    default:
      return std::nullopt;  // a crash report (kCrashReportTag), not a message
  }
  std::size_t at = 1;
  for (std::size_t i = 0; i < frames; ++i) {
    std::uint64_t size = 0;
    if (bytes.size() < at + sizeof size) return std::nullopt;
    std::memcpy(&size, bytes.data() + at, sizeof size);
    at += sizeof size;
    if (bytes.size() - at < size) return std::nullopt;
    message.frames.push_back(bytes.substr(at, size));
    at += size;
  }
  return message;
}

// What the child's message gives the caller: the bytes `read` returned, or its exception again.
std::string result_of(const std::filesystem::path& file, const ChildMessage& message) {
  switch (message.kind) {
    case kResult:
      return std::string(message.frames[0]);
    case kStoreError:
      throw StoreError(std::string(message.frames[0]), std::string(message.frames[1]),
                       std::string(message.frames[2]));
    case kOutOfMemory:
      throw std::bad_alloc();
    default:
      throw std::runtime_error(file.string() + ": " + std::string(message.frames[0]));
  }
}

// In the child: runs `read` and makes the message that says how it ended.
std::string read_and_encode(const std::function<std::string()>& read) {
  std::string message;
  try {
    std::string result = read();
    message.push_back(kResult);
    append_frame_to(message, result);
  } catch (const StoreError& error) {
    message.assign(1, kStoreError);
    append_frame_to(message, error.file().string());
    append_frame_to(message, error.object());
    append_frame_to(message, error.problem());
  } catch (const std::bad_alloc&) {
    message.assign(1, kOutOfMemory);
  } catch (const std::exception& error) {
    message.assign(1, kOtherError);
    append_frame_to(message, error.what());
  } catch (...) {
    message.assign(1, kOtherError);
    append_frame_to(message, "an exception of unknown type");
  }
  return message;
}

// Writes all of `bytes` to `fd` (a pipe the parent reads as it comes).
void write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the parent is gone
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

}  // namespace

double base_read_seconds() {
  // Read at each call (no state kept): a slow shared filesystem may need more, the fuzz targets
  // less (docs/bad-input.md).
  const char* text = std::getenv("BENTHIC_HDF5_READ_SECONDS");
  if (text == nullptr || *text == '\0') return kBaseReadSeconds;
  char* end = nullptr;
  const double seconds = std::strtod(text, &end);
  if (*end != '\0' || !(seconds > 0) || !std::isfinite(seconds))
    throw StoreError("BENTHIC_HDF5_READ_SECONDS", "",
                     "must be a positive number of seconds, not '" + std::string(text) + "'");
  return seconds;
}

std::string read_in_child(const std::filesystem::path& file,
                          const std::function<std::string()>& read, double seconds) {
  if (seconds <= 0) {
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(file, error);
    seconds = base_read_seconds() + (error ? 0.0 : static_cast<double>(size) / 5e6);
  }
  int ends[2];
  if (::pipe(ends) != 0) return read();  // no pipe, no child: read here as before
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(ends[0]);
    ::close(ends[1]);
    return read();
  }
  if (pid == 0) {
    // The child holds no descriptor of the parent's but the pipe: not the experiment
    // directory's lock above all (flock: held while any copy is open, so a resume started
    // right after the parent was killed would find the directory in use). It dies with the
    // parent.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    const int keep = ends[1];
    if (keep > 3) ::close_range(3, static_cast<unsigned>(keep) - 1, 0);
    ::close_range(static_cast<unsigned>(keep) + 1, ~0u, 0);
    // A crash ends the child as the signal does, whatever handlers the parent has, after its
    // stack has gone to the parent (io/h5/crash_site.hpp).
    const int report = report_crash_site_to(keep);
    std::string message = read_and_encode(read);
    // A read that damaged the heap without crashing may have damaged what it read, and would
    // end the process later, far from the file (fuzzing found a trajectory that did, when the
    // parent read the file again itself: docs/bad-input.md). So the child consolidates and walks
    // glibc's free lists and allocates once more: damage left in them ends the child here, in
    // the allocator (heap_damaged), and the file is refused. Damage to a block in use is not seen
    // this way; it dies with the child, since the parent decodes the child's bytes and never runs
    // the library on the file. The check's byte first: a crash after it is the heap's damage,
    // whatever frames the allocator's internals show.
    write_all(report, std::string_view(&kHeapCheckTag, 1));
    ::malloc_trim(0);
    if (std::FILE* sink = std::fopen("/dev/null", "w")) {
      ::malloc_info(0, sink);
      std::fclose(sink);
    }
    write_all(report, message);
    ::_exit(0);
  }
  ::close(ends[1]);
  // The child's message says it finished; kCrashReportTag and its stack, that it crashed; end of
  // file without either, that it died otherwise (killed, or a sanitizer's exit).
  // kHeapCheckTag before either, that it had read and was checking its heap.
  std::string report;
  const auto checking_heap = [&report] { return !report.empty() && report[0] == kHeapCheckTag; };
  const auto after_check = [&report, &checking_heap] {
    return std::string_view(report).substr(checking_heap() ? 1 : 0);
  };
  bool timed_out = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    const double left =
        std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd wait{ends[0], POLLIN, 0};
    const int ready = ::poll(&wait, 1, static_cast<int>(left * 1000) + 1);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    char buffer[65536];
    const ssize_t n = ::read(ends[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    report.append(buffer, static_cast<std::size_t>(n));
    if (whole_message(after_check())) break;  // nothing follows it
  }
  ::close(ends[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (const std::optional<ChildMessage> message = whole_message(after_check()))
    return result_of(file, *message);
  if (timed_out)
    throw IsolatedReadError(file, IsolatedReadError::Ending::hung,
                            "damaged HDF5 file: the HDF5 library did not finish reading it in " +
                                std::to_string(static_cast<int>(seconds)) + " s");
  const std::string how = WIFSIGNALED(status)
                              ? std::string(strsignal(WTERMSIG(status)))
                              : "exit status " + std::to_string(WEXITSTATUS(status));
  if (checking_heap()) throw heap_damaged(file, how + " in the check of the heap after the read");
  const std::string_view stack = after_check();
  const CrashSite site = !stack.empty() && stack[0] == kCrashReportTag
                             ? crash_site_of(std::string(stack.substr(1)))
                             : CrashSite{};
  switch (site.where) {
    case CrashSite::Where::hdf5_library:
      throw IsolatedReadError(file, IsolatedReadError::Ending::library_crashed,
                              "damaged HDF5 file: reading it crashed the HDF5 library (" + how +
                                  " in " + site.frame + ", in a child process that only read it)");
    case CrashSite::Where::benthic:
      throw IsolatedReadError(
          file, IsolatedReadError::Ending::benthic_crashed,
          "reading it crashed benthic's own reading code (" + how + " in " + site.frame +
              ", in a child process that only read it): a bug of benthic, not of the file; please "
              "report it with the file");
    case CrashSite::Where::allocator:
      throw heap_damaged(file, how + " in " + site.allocator_frame + " called from " + site.frame);
    case CrashSite::Where::unknown:
      break;
  }
  throw IsolatedReadError(
      file, IsolatedReadError::Ending::died,
      "damaged HDF5 file: the child process reading it died (" + how + ", where is not known)");
}

}  // namespace benthic::h5
