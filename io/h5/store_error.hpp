// Every problem with a stored file (an experiment, run, checkpoint or trajectory file, or the
// HDF5 library refusing an operation on one): what() names the file, the object inside it and
// what is wrong, e.g.
//   "results/x/runs/nm0-1.h5: /individuals/survival: cannot read rows 0..200 (HDF5: ...)".
// Nothing damaged is ever read silently: every reader throws this instead (DESIGN.md, "Bad input
// gets a clear error and loses nothing").
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace benthic {

class StoreError : public std::runtime_error {
 public:
  StoreError(std::filesystem::path file, std::string object, std::string problem)
      : std::runtime_error(describe(file, object, problem)),
        file_(std::move(file)),
        object_(std::move(object)),
        problem_(std::move(problem)) {}

  const std::filesystem::path& file() const { return file_; }
  const std::string& object() const { return object_; }  // "" for the file as a whole
  const std::string& problem() const { return problem_; }

 private:
  static std::string describe(const std::filesystem::path& file, const std::string& object,
                              const std::string& problem) {
    std::string text = file.string();
    if (!object.empty()) text += ": " + object;
    return text + ": " + problem;
  }

  std::filesystem::path file_;
  std::string object_;
  std::string problem_;
};

}  // namespace benthic
