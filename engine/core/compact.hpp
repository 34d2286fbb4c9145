// Stable removal of the elements of parallel arrays, driven by one keep mask, so that structure-
// of-arrays storage keeps creation order when cells die.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace benthic {

// The index of the first element whose keep flag is 0 (keep.size() when there is none): the
// elements before it stay where they are.
inline std::size_t first_removed(const std::vector<std::uint8_t>& keep, std::size_t size) {
  std::size_t i = 0;
  while (i < size && keep[i]) ++i;
  return i;
}

template <class T>
void compact(std::vector<T>& values, const std::vector<std::uint8_t>& keep) {
  // Moving starts at the first removed element; nothing before it moves.
  std::size_t out = first_removed(keep, values.size());
  for (std::size_t i = out; i < values.size(); ++i)
    if (keep[i]) values[out++] = std::move(values[i]);
  values.resize(out);
}

}  // namespace benthic
