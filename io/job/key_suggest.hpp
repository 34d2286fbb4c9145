// "Did you mean ...?": the closest valid name to a misspelt one, by edit distance.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace benthic {

// Levenshtein distance: insertions, deletions and substitutions, each of cost 1.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `name`, if it is close enough to be a plausible typo (at most a third
// of the name's letters wrong, and at least 1 allowed); ties go to the earliest candidate.
std::optional<std::string> closest_name(std::string_view name,
                                        const std::vector<std::string>& candidates);

// Whether `distance` edits still make a plausible typo of `name`.
bool plausible_typo(std::string_view name, std::size_t distance);

}  // namespace benthic
