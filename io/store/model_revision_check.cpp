#include "io/store/model_revision_check.hpp"

#include <stdexcept>

namespace benthic {
namespace {

std::string revision_text(int revision) {
  return "model revision " + std::to_string(revision) + " (" +
         std::string(model_revision_change(revision)) + ")";
}

}  // namespace

void require_current_model_revision(const JobParams& stored, const std::string& file,
                                    const std::string& made_by, const std::string& action) {
  if (stored.model_revision == kModelRevision) return;
  throw std::runtime_error(
      file + " was written by benthic " + made_by + " under " +
      revision_text(stored.model_revision) + "; this benthic computes " +
      revision_text(kModelRevision) + ", so " + action +
      " would not reproduce its numbers. Use the benthic that made it (version " + made_by +
      ") for this experiment, or start a new one with this version.");
}

std::string mixed_model_revisions(const std::string& file_a, int revision_a,
                                  const std::string& file_b, int revision_b) {
  return "cannot mix results of different model revisions: " + file_a + " is " +
         revision_text(revision_a) + ", " + file_b + " is " + revision_text(revision_b) +
         "; compare runs of one revision (rerun the older experiment with this benthic)";
}

}  // namespace benthic
