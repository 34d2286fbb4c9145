// A small experiment made once for every test process of a test file (ctest runs each test in a
// process of its own): made under a temporary name in the build tree, then renamed into place;
// reused while the benthic program is unchanged, remade when it is rebuilt. Processes that start
// together (ctest -j) wait for the one that makes it (flock on NAME.lock) instead of each making
// their own.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <system_error>

namespace benthic::test {

inline const std::string kBenthic = BENTHIC_BINARY_DIR "/jobs/benthic";

// What a shell command prints on stdout; `status` is its raw wait status (0 on success).
inline std::string capture(const std::string& command, int& status) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 512> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  status = pclose(pipe.release());
  return out;
}

inline std::filesystem::path shared_experiment(
    const std::string& name, const std::function<void(const std::filesystem::path&)>& make) {
  namespace fs = std::filesystem;
  const fs::path program = BENTHIC_BINARY_DIR "/jobs/benthic";
  const auto stamp = fs::last_write_time(program).time_since_epoch().count();
  const fs::path root = fs::path(BENTHIC_BINARY_DIR) / "test-experiments";
  const fs::path dir = root / (name + "-" + std::to_string(stamp));
  if (fs::exists(dir / ".complete")) return dir;
  fs::create_directories(root);
  const int lock = ::open((root / (name + ".lock")).c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  if (lock >= 0) ::flock(lock, LOCK_EX);  // released when the descriptor closes
  struct Unlock {
    int fd;
    ~Unlock() {
      if (fd >= 0) ::close(fd);
    }
  } unlock{lock};
  if (fs::exists(dir / ".complete")) return dir;  // made while this process waited
  const fs::path made = root / (name + ".making-" + std::to_string(getpid()));
  fs::remove_all(made);
  fs::create_directories(made);
  make(made);
  std::ofstream(made / ".complete") << "made\n";
  std::error_code error;
  fs::rename(made, dir, error);
  if (error) fs::remove_all(made);  // another process made it first
  for (const auto& entry : fs::directory_iterator(root)) {
    const std::string other = entry.path().filename().string();
    if (entry.path() != dir && other.rfind(name + "-", 0) == 0 && other != name + ".lock")
      fs::remove_all(entry.path(), error);
  }
  return dir;
}

// Writes `job_toml` to DIR/tiny.toml and runs `benthic run` on it into DIR/out, failing the test
// when it does not succeed: the usual body of a shared experiment.
inline void run_job(const std::filesystem::path& dir, const std::string& job_toml) {
  std::ofstream(dir / "tiny.toml") << job_toml;
  int status = 0;
  const std::string out = capture(kBenthic + " run " + (dir / "tiny.toml").string() + " --out " +
                                      (dir / "out").string() + " 2>&1",
                                  status);
  if (status != 0) ADD_FAILURE() << out;
}

}  // namespace benthic::test
