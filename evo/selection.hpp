// Tournament selection (SPEC.md §7): `size` contestants drawn uniformly with replacement, the one
// with the highest objective value wins.
#pragma once

#include <cstddef>
#include <span>

#include "engine/core/random.hpp"

namespace benthic {

// The index of the winner of one tournament on `objective` (maximised). On equal values the
// first contestant drawn wins (the 2016 rule, SPEC 8), so ties are broken uniformly at random:
// on the quiescent plateau, where every quiescent genome ties, the drift does not concentrate on
// the lowest index (the elite). A NaN never beats a number. Throws std::invalid_argument when
// `objective` is empty or `size` < 1.
std::size_t tournament(std::span<const double> objective, int size, RandomStream& rng);

}  // namespace benthic
