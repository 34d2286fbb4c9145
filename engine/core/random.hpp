// Random streams keyed by identity (DESIGN.md, "Identity-keyed randomness").
//
// A stream is a pure function of (seed, purpose, up to three integer ids): the same key always
// yields the same sequence, on any rank, in any order of evaluation. Floats and normals are
// derived from the raw 64-bit outputs here, never by <random>'s distributions, whose results
// differ between standard libraries.
#pragma once

#include <cstdint>

namespace benthic {

// Every use of randomness in the program names its purpose here, so that two uses can never
// share a stream by accident. Values are part of the stored-results contract: never renumber.
enum class Purpose : std::uint64_t {
  cell = 1,  // a cell's draws during an evaluation: (world seed, genome hash, cell id)
  initial_population = 2,  // a run's generation-0 genomes: (run seed, genome index)
  breeding = 3,            // one child's selection, crossover and mutation: (run seed, gen, child)
  farm_model = 4,          // the farm model's evaluation times (benthic plan; nothing stored)
  test = 99,               // reserved for tests
};

// SplitMix64's finaliser: a bijective 64-bit mixer with good avalanche.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

// Combines a running hash with one more value (order matters).
constexpr std::uint64_t hash_combine(std::uint64_t h, std::uint64_t v) {
  return mix64(h ^ (mix64(v) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2)));
}

class RandomStream {
 public:
  RandomStream() = default;
  RandomStream(std::uint64_t seed, Purpose purpose, std::uint64_t id0 = 0, std::uint64_t id1 = 0,
               std::uint64_t id2 = 0)
      : key_(hash_combine(
            hash_combine(
                hash_combine(hash_combine(mix64(seed), static_cast<std::uint64_t>(purpose)), id0),
                id1),
            id2)) {}

  // The next raw 64-bit output (SplitMix64 over a keyed counter).
  std::uint64_t next_u64() {
    ++counter_;
    return mix64(key_ + counter_ * 0x9e3779b97f4a7c15ULL);
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n > 0, without modulo bias (Lemire's method with rejection).
  std::uint64_t below(std::uint64_t n);
  // Uniform integer in [lo, hi] inclusive.
  std::int64_t between(std::int64_t lo, std::int64_t hi) {
    return lo + static_cast<std::int64_t>(below(static_cast<std::uint64_t>(hi - lo) + 1));
  }
  bool bernoulli(double p) { return uniform() < p; }
  // Standard normal by the Box-Muller transform (one output per call; the pair's twin is dropped
  // so that the stream's state is just the counter).
  double normal();
  double normal(double mean, double sd) { return mean + sd * normal(); }

  // The state, for checkpoints: restoring (key, counter) resumes the stream exactly.
  std::uint64_t key() const { return key_; }
  std::uint64_t counter() const { return counter_; }
  static RandomStream from_state(std::uint64_t key, std::uint64_t counter) {
    RandomStream s;
    s.key_ = key;
    s.counter_ = counter;
    return s;
  }
  friend bool operator==(const RandomStream&, const RandomStream&) = default;

 private:
  std::uint64_t key_ = 0;
  std::uint64_t counter_ = 0;
};

}  // namespace benthic
