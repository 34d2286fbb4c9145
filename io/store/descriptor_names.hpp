// The names of the values of a stored behaviour descriptor (SPEC.md §7), one per column of
// `individuals/descriptor` and `archive/descriptor` in a run file, written there as the attribute
// `names` and used as column names by `benthic export`:
//
//   Nm0 (conditions survival and nm0): nm0_survival, nm0_max_cells, nm0_lowest_centre
//   Nm1 (nm1): nm1_s<k>_cells, nm1_s<k>_min_y for the snapshots k = 0..4
//   Nm2 (nm2): nm2_s<k>_r<row>_c<column>, snapshot by snapshot, each image row-major
//
// A function of the condition and the stored dimension only, so that files written before the
// attribute existed get the same names. The names themselves are the descriptor's own
// (DescriptorShape::value_names, engine/world/descriptors.hpp), its choice the condition's table
// row (evo/condition.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace benthic {

// Which descriptor a run of `condition` stores: "nm0" (survival, nm0), "nm1" or "nm2".
std::string stored_descriptor_of(const std::string& condition);

// The `dimension` column names; generic `descriptor_<i>` when the dimension does not fit the
// condition's descriptor (an Nm2 dimension that is not 5 square images).
std::vector<std::string> descriptor_names(const std::string& condition, std::size_t dimension);

}  // namespace benthic
