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
