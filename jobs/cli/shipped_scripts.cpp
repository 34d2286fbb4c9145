#include "jobs/cli/shipped_scripts.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "jobs/cli/shell_quote.hpp"

namespace benthic {
namespace {

// The modules the scripts import beyond the standard library and numpy (which both pull in).
constexpr const char* kModules = "h5py matplotlib";

std::filesystem::path executable_path() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error)
    throw std::runtime_error(
        "cannot tell where the benthic executable is (/proc/self/exe: " + error.message() + ")");
  return self;
}

// The modules of kModules that `python` cannot import ("" when it has them all), or "not
// runnable" when it does not start. find_spec looks the modules up without importing them:
// matplotlib's import alone takes half a second.
std::string missing_modules(const std::string& python) {
  const std::string command = shell_quoted(python) +
                              " -c 'import importlib.util, sys; print(\" \".join(m for m in "
                              "sys.argv[1:] if importlib.util.find_spec(m) is None))' " +
                              kModules + " 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "not runnable";
  std::string output;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe.get())) output += buffer;
  if (pclose(pipe.release()) != 0) return "not runnable";
  while (!output.empty() && (output.back() == '\n' || output.back() == ' ')) output.pop_back();
  return output;
}

// Every executable python3 in the directories of $PATH, in order.
std::vector<std::string> python3_on_path() {
  std::vector<std::string> found;
  const char* path = std::getenv("PATH");
  std::stringstream directories(path ? path : "");
  std::string directory;
  while (std::getline(directories, directory, ':')) {
    if (directory.empty()) continue;
    const std::string candidate = directory + "/python3";
    if (::access(candidate.c_str(), X_OK) == 0) found.push_back(candidate);
  }
  return found;
}

}  // namespace

std::filesystem::path scripts_directory() {
  const std::filesystem::path bin = executable_path().parent_path();
  const std::filesystem::path scripts = (bin / BENTHIC_SCRIPTS_FROM_BINARY).lexically_normal();
  std::error_code error;
  if (!std::filesystem::is_directory(scripts, error))
    throw std::runtime_error("the scripts benthic ships are not in " + scripts.string() +
                             ", where they belong beside " + (bin / "benthic").string() +
                             " (installed with `cmake --install`, or the build tree's copy); "
                             "install benthic again or run it from its build tree");
  return scripts;
}

std::string python_interpreter() {
  if (const char* chosen = std::getenv("BENTHIC_PYTHON"); chosen && *chosen) return chosen;
  std::vector<std::string> candidates = python3_on_path();
  candidates.push_back("/usr/bin/python3");
  std::string tried;
  for (const std::string& python : candidates) {
    const std::string missing = missing_modules(python);
    if (missing.empty()) return python;
    tried +=
        "\n  " + python + ": " + (missing == "not runnable" ? missing : "cannot import " + missing);
  }
  throw std::runtime_error(
      std::string("no Python interpreter can run benthic's scripts, which need ") + kModules +
      "; tried:" + tried +
      "\ninstall them (Debian: apt-get install python3-h5py python3-matplotlib; elsewhere: "
      "python3 -m pip install --user h5py matplotlib), or name an interpreter that has them "
      "with BENTHIC_PYTHON=/path/to/python3");
}

std::string python_script_command(const std::string& script) {
  return shell_quoted(python_interpreter()) + " " + shell_quoted(scripts_directory() / script);
}

}  // namespace benthic
