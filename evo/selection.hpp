// Tournament selection (SPEC.md §7): `size` contestants drawn uniformly with replacement, the one
// with the highest objective value wins.
#pragma once

#include <cstddef>
#include <span>

#include "engine/core/random.hpp"

namespace benthic {

// The index of the winner of one tournament on `objective` (maximised). On equal values the lowest
// index wins, so the result does not depend on the order of the draws. A NaN never beats a
// number. Throws std::invalid_argument when `objective` is empty or `size` < 1.
std::size_t tournament(std::span<const double> objective, int size, RandomStream& rng);

}  // namespace benthic
