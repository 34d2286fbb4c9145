// Stable removal of the elements of parallel arrays, driven by one keep mask, so that structure-
// of-arrays storage keeps creation order when cells die.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace benthic {

template <class T>
void compact(std::vector<T>& values, const std::vector<std::uint8_t>& keep) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (keep[i]) values[out++] = std::move(values[i]);
  values.resize(out);
}

}  // namespace benthic
