// Refusing to continue, replay or compare results that another model revision computed
// (engine/core/model_revision.hpp): the message names both revisions and the program version
// that wrote the file, instead of a determinism failure later.
#pragma once

#include <string>

#include "io/job/job_params.hpp"

namespace benthic {

// Throws std::runtime_error unless `stored` (read back from `file`, written by benthic
// `made_by`) has this program's model revision. `action` says what would not reproduce its
// numbers ("resume", "replay").
void require_current_model_revision(const JobParams& stored, const std::string& file,
                                    const std::string& made_by, const std::string& action);

// The message for two stored jobs of different revisions that must not be mixed.
std::string mixed_model_revisions(const std::string& file_a, int revision_a,
                                  const std::string& file_b, int revision_b);

}  // namespace benthic
