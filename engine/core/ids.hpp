// Strong identifier types: a CellId cannot be passed where a GenomeId is expected.
#pragma once

#include <cstdint>

namespace benthic {

// A cell's identity within one evaluation, in creation order (the seed is 0). Never reused.
enum class CellId : std::uint32_t {};
inline constexpr CellId kNoCell{0xffffffffu};

constexpr std::uint32_t index_of(CellId id) {
  return static_cast<std::uint32_t>(id);
}

}  // namespace benthic
