#include "io/h5/error.hpp"

#include <vector>

namespace benthic::h5 {
namespace {

herr_t collect_message(unsigned, const H5E_error2_t* error, void* messages) {
  auto& list = *static_cast<std::vector<std::string>*>(messages);
  if (error->desc != nullptr && *error->desc != '\0') {
    std::string text = error->desc;
    // The same message often repeats at several levels of the library: keep it once.
    bool seen = false;
    for (const std::string& m : list) seen = seen || m == text;
    if (!seen) list.push_back(std::move(text));
  }
  return 0;
}

}  // namespace

void silence_error_printing() {
  // No clean-up of the library at exit: it would close again a file whose H5Fclose failed (a
  // full disk), which stays in the library's table of identifiers, and crash (SIGSEGV at exit).
  // Every file is closed by its owner before that. Effective when called before any other HDF5
  // call, as main() does; harmless after.
  static const bool no_exit_handler = [] {
    H5dont_atexit();
    return true;
  }();
  (void)no_exit_handler;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

std::string take_error_stack() {
  std::vector<std::string> messages;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect_message, &messages);
  H5Eclear2(H5E_DEFAULT);
  std::string text;
  for (const std::string& m : messages) text += (text.empty() ? "" : "; ") + m;
  return text;
}

void fail(const std::filesystem::path& file, const std::string& object, std::string_view action) {
  const std::string stack = take_error_stack();
  std::string problem(action);
  if (!stack.empty()) problem += " (HDF5: " + stack + ")";
  throw StoreError(file, object, problem);
}

}  // namespace benthic::h5
