// Checksums of stored content, independent of how HDF5 laid it out in the file: every dataset's
// and attribute's path, type, shape and values, in name order. A checkpoint stores the checksum
// of its own content and is refused when it does not match (checkpoint.hpp); tests compare two
// files' digests object by object, timings aside.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>

#include "io/h5/group.hpp"

namespace benthic::h5 {

// 64-bit FNV-1a over bytes (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
class Fnv1a {
 public:
  void add(std::span<const std::byte> bytes) {
    for (const std::byte b : bytes) state_ = (state_ ^ static_cast<std::uint8_t>(b)) * kPrime;
  }
  void add(std::string_view text) {
    add_number(static_cast<std::uint64_t>(text.size()));
    add(std::as_bytes(std::span<const char>(text.data(), text.size())));
  }
  template <class T>
  void add_number(T value) {
    add(std::as_bytes(std::span<const T>(&value, 1)));
  }
  std::uint64_t value() const { return state_; }

 private:
  static constexpr std::uint64_t kPrime = 0x100000001b3ULL;
  std::uint64_t state_ = 0xcbf29ce484222325ULL;
};

// Which objects a digest leaves out: called with a dataset's or group's path ("/archive/genome")
// or an attribute's ("/archive@names", "/@checksum").
using SkipObject = std::function<bool(const std::string& path)>;

// A digest of every dataset and attribute under `group` (recursively), by path.
std::map<std::string, std::uint64_t> content_digests(const Group& group,
                                                     const SkipObject& skip = nullptr);

// One checksum over content_digests(group, skip), in path order.
std::uint64_t content_checksum(const Group& group, const SkipObject& skip = nullptr);

}  // namespace benthic::h5
