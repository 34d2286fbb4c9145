// A plain mutation loop around a fuzz target, for builds without libFuzzer (any compiler): every
// seed once as it is, then random stacks of mutations of the seeds (bit flips, interesting
// bytes and integers, insertions, deletions, duplicated and spliced ranges, tokens of a small
// dictionary of what has broken readers before) until --runs executions or --seconds. No
// coverage feedback: libFuzzer (-DBENTHIC_FUZZ=ON) is the thorough run, this one keeps the
// readers honest in every build. A crash leaves the input that caused it in
// crash-<target>-<pid> in the working directory (the signal handler writes it) and ends the
// process as the signal would.
//
// --memory-mb M caps the process's data segment (RLIMIT_DATA, inherited by the reading child of
// the HDF5 targets): a damaged variable-length length makes libhdf5 allocate and zero up to
// 4 GiB before it fails, which at a million executions costs hours; with a cap the allocation
// fails at once and the reader's error path runs all the same.
//
//   fuzz_job_file [--runs N] [--seconds S] [--seed K] [--max-length L] [--timeout S]
//                 [--memory-mb M] SEED_FILE_OR_DIR...
#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_target.hpp"

namespace {

using Bytes = std::vector<std::uint8_t>;

// The input being run, for the crash handler.
const std::uint8_t* current_data = nullptr;
std::size_t current_size = 0;
char crash_file[256] = "crash";

extern "C" void on_crash(int signal) {
  const int fd = ::open(crash_file, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    if (current_data && current_size > 0) {
      const ssize_t written = ::write(fd, current_data, current_size);
      (void)written;
    }
    ::close(fd);
  }
  constexpr char message[] = "fuzz driver: crashed; the input is in the crash file\n";
  const ssize_t written = ::write(STDERR_FILENO, message, sizeof message - 1);
  (void)written;
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void add_seeds(const std::filesystem::path& path, std::vector<Bytes>& seeds) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(path, error))
      if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());  // the same order, the same run, for a seed
    for (const auto& file : files) add_seeds(file, seeds);
    return;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << "fuzz driver: cannot read " << path << "\n";
    std::exit(2);
  }
  seeds.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

const std::vector<std::string>& dictionary() {
  static const std::vector<std::string> tokens{"[",
                                               "]",
                                               "{",
                                               "}",
                                               "[[",
                                               "]]",
                                               "\"",
                                               "'''",
                                               "\"\"\"",
                                               "=",
                                               ".",
                                               ",",
                                               "\n",
                                               "#",
                                               "\\",
                                               "\\u0000",
                                               "\xff",
                                               "\xc0\xaf",
                                               "\xed\xa0\x80",
                                               "1e999",
                                               "-1e999",
                                               "nan",
                                               "inf",
                                               "-0.0",
                                               "0x7fffffffffffffff",
                                               "99999999999999999999",
                                               "-9223372036854775809",
                                               "9223372036854775807",
                                               "true",
                                               "null",
                                               ":",
                                               "\x00",
                                               "[world]",
                                               "[evolution]",
                                               "[experiment]",
                                               "population = ",
                                               "\"beta\": ",
                                               "\"regul\"",
                                               "\"proteins\"",
                                               "\"format\": \"benthic-genome\"",
                                               "HDF",
                                               "\x89HDF\r\n\x1a\n"};
  return tokens;
}

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  std::size_t below(std::size_t n) {
    return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
  }

  void mutate(Bytes& data, const std::vector<Bytes>& seeds, std::size_t max_length) {
    const std::size_t count = 1 + below(8);
    for (std::size_t k = 0; k < count; ++k) mutate_once(data, seeds);
    if (data.size() > max_length) data.resize(max_length);
  }

 private:
  void mutate_once(Bytes& data, const std::vector<Bytes>& seeds) {
    static constexpr std::uint8_t interesting[] = {0, 1, 0x7f, 0x80, 0xff, '[', '{', '"', '\n'};
    switch (below(10)) {
      case 0:  // flip a bit
        if (!data.empty()) data[below(data.size())] ^= static_cast<std::uint8_t>(1u << below(8));
        break;
      case 1:  // a random byte
        if (!data.empty()) data[below(data.size())] = static_cast<std::uint8_t>(below(256));
        break;
      case 2:  // an interesting byte
        if (!data.empty()) data[below(data.size())] = interesting[below(sizeof interesting)];
        break;
      case 3: {  // an interesting 32-bit integer, little-endian (HDF5 sizes and offsets)
        static constexpr std::uint32_t values[] = {
            0, 1, 0x7fffffff, 0x80000000, 0xffffffff, 0xfffffffe, 0x10000, 0x7fff, 4096};
        if (data.size() >= 4) {
          const std::uint32_t v = values[below(sizeof values / sizeof values[0])];
          const std::size_t at = below(data.size() - 3);
          for (int b = 0; b < 4; ++b) data[at + b] = static_cast<std::uint8_t>(v >> (8 * b));
        }
        break;
      }
      case 4: {  // insert random bytes
        const std::size_t at = below(data.size() + 1);
        const std::size_t n = 1 + below(16);
        Bytes bytes(n);
        for (auto& b : bytes) b = static_cast<std::uint8_t>(below(256));
        data.insert(data.begin() + at, bytes.begin(), bytes.end());
        break;
      }
      case 5: {  // delete a range
        if (data.empty()) break;
        const std::size_t at = below(data.size());
        const std::size_t n = 1 + below(std::min<std::size_t>(64, data.size() - at));
        data.erase(data.begin() + at, data.begin() + at + n);
        break;
      }
      case 6: {  // duplicate a range, maybe many times (deep nesting, long lines)
        if (data.empty()) break;
        const std::size_t at = below(data.size());
        const std::size_t n = 1 + below(std::min<std::size_t>(8, data.size() - at));
        const Bytes piece(data.begin() + at, data.begin() + at + n);
        const std::size_t times = below(4) == 0 ? 1 + below(2000) : 1 + below(4);
        Bytes repeated;
        for (std::size_t t = 0; t < times; ++t)
          repeated.insert(repeated.end(), piece.begin(), piece.end());
        data.insert(data.begin() + at, repeated.begin(), repeated.end());
        break;
      }
      case 7: {  // splice in a range of another seed
        const Bytes& other = seeds[below(seeds.size())];
        if (other.empty()) break;
        const std::size_t from = below(other.size());
        const std::size_t n = 1 + below(std::min<std::size_t>(256, other.size() - from));
        const std::size_t at = below(data.size() + 1);
        data.insert(data.begin() + at, other.begin() + from, other.begin() + from + n);
        break;
      }
      case 8: {  // a token of the dictionary
        const std::string& token = dictionary()[below(dictionary().size())];
        const std::size_t at = below(data.size() + 1);
        data.insert(data.begin() + at, token.begin(), token.end());
        break;
      }
      case 9:  // truncate
        if (!data.empty()) data.resize(below(data.size()));
        break;
    }
  }

  std::mt19937_64 rng_;
};

// An execution that outlives --timeout: its input is kept like a crash's.
extern "C" void on_timeout(int) {
  std::memcpy(crash_file, "hang-", 5);  // crash-NAME-PID becomes hang--NAME-PID
  on_crash(SIGABRT);
}

[[noreturn]] void usage(const char* program) {
  std::cerr << "usage: " << program
            << " [--runs N] [--seconds S] [--seed K] [--max-length L] [--timeout S] "
               "[--memory-mb M] SEED_FILE_OR_DIR...\n";
  std::exit(2);
}

unsigned timeout_seconds = 100;  // more than a read in a child may take (io/h5/isolation)

void run_one(const Bytes& data) {
  current_data = data.data();
  current_size = data.size();
  ::alarm(timeout_seconds);
  LLVMFuzzerTestOneInput(data.data(), data.size());
  ::alarm(0);
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t runs = 0;  // 0: until --seconds
  double seconds = 0;
  std::uint64_t seed = 1;
  std::size_t max_length = 1 << 20;
  std::uint64_t memory_mb = 0;  // 0: no cap
  std::vector<Bytes> seeds;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--runs" && has_value)
      runs = std::strtoull(argv[++i], nullptr, 10);
    else if (arg == "--seconds" && has_value)
      seconds = std::strtod(argv[++i], nullptr);
    else if (arg == "--seed" && has_value)
      seed = std::strtoull(argv[++i], nullptr, 10);
    else if (arg == "--timeout" && has_value)
      timeout_seconds = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
    else if (arg == "--max-length" && has_value)
      max_length = std::strtoull(argv[++i], nullptr, 10);
    else if (arg == "--memory-mb" && has_value)
      memory_mb = std::strtoull(argv[++i], nullptr, 10);
    else if (arg.rfind("--", 0) == 0)
      usage(argv[0]);
    else
      add_seeds(arg, seeds);
  }
  if (seeds.empty()) usage(argv[0]);
  if (memory_mb > 0) {
    const rlimit cap{memory_mb << 20, memory_mb << 20};
    if (::setrlimit(RLIMIT_DATA, &cap) != 0) {
      std::perror("fuzz driver: setrlimit(RLIMIT_DATA)");
      return 2;
    }
  }
  if (runs == 0 && seconds <= 0) seconds = 10;
  const std::string name = std::filesystem::path(argv[0]).filename().string();
  std::snprintf(crash_file, sizeof crash_file, "crash-%s-%d", name.c_str(),
                static_cast<int>(::getpid()));
  for (const int signal : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL}) std::signal(signal, on_crash);
  std::signal(SIGALRM, on_timeout);

  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::uint64_t executions = 0;
  for (const Bytes& s : seeds) {
    run_one(s);
    ++executions;
  }
  Mutator mutator(seed);
  Bytes data;
  while ((runs == 0 || executions < runs) && (seconds <= 0 || elapsed() < seconds)) {
    // Half the time a fresh seed, half the time the last mutant mutated further.
    if (data.empty() || mutator.below(2) == 0) data = seeds[mutator.below(seeds.size())];
    mutator.mutate(data, seeds, max_length);
    run_one(data);
    ++executions;
  }
  const double took = elapsed();
  std::printf("%s: %llu executions in %.1f s (%.0f/s) from %zu seeds, seed %llu: no crash\n",
              name.c_str(), static_cast<unsigned long long>(executions), took,
              took > 0 ? executions / took : 0.0, seeds.size(),
              static_cast<unsigned long long>(seed));
  return 0;
}
