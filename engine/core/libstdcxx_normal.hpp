// The 2016 program's noise, written out (SPEC.md §8, `world.noise_keying = "birth_position"`).
//
// The 2016 program drew its cells' noise from `std::mt19937` through
// `std::normal_distribution` as GCC's libstdc++ computes it. `std::mt19937`'s sequence is fixed
// by the C++ standard, but the distributions are not: another standard library (libc++, MSVC)
// computes other numbers from the same generator. So the algorithm is written out here: the
// Marsaglia polar method over `generate_canonical`, with the cached second value, step for step as
// libstdc++ 12 does it (tests/engine/libstdcxx_normal_test.cpp checks it against libstdc++'s own
// output). `Real` is the distribution's result type: the 2016 code used `double` for growth and
// `float` for random division axes (its `float_t` there is the C library's, i.e. `float`).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace benthic {

// std::generate_canonical<Real, digits>(gen) for a 32-bit generator, as libstdc++ computes it:
// ceil(digits / 32) outputs summed with weights 1, 2^32, ..., divided by 2^(32 k), and a result of
// 1 (possible after rounding) replaced by the largest value below 1.
template <class Real>
Real canonical(std::mt19937& gen) {
  constexpr int kDigits = std::numeric_limits<Real>::digits;
  constexpr int kCalls = (kDigits + 31) / 32;
  const Real range = Real(4294967296.0);
  Real sum = 0;
  Real weight = 1;
  for (int k = 0; k < kCalls; ++k) {
    sum += Real(gen()) * weight;
    weight *= range;
  }
  Real value = sum / weight;
  if (value >= Real(1)) value = std::nextafter(Real(1), Real(0));
  return value;
}

// std::normal_distribution<Real> as libstdc++ computes it. Keeps the second value of each polar
// pair for the next call, as the library's distribution object does: a cell that keeps its
// distribution across divisions keeps that cached value too.
template <class Real>
class PolarNormal {
 public:
  // One draw of N(mean, sd): the standard normal times sd, plus mean.
  Real operator()(std::mt19937& gen, Real mean, Real sd) {
    Real standard;
    if (saved_available_) {
      saved_available_ = 0;
      standard = saved_;
    } else {
      Real x, y, r2;
      do {
        // libstdc++ writes `Real(2.0) * u - 1.0`: the product is exact, the difference is
        // rounded once to Real either way.
        x = static_cast<Real>(Real(2.0) * canonical<Real>(gen) - 1.0);
        y = static_cast<Real>(Real(2.0) * canonical<Real>(gen) - 1.0);
        r2 = x * x + y * y;
      } while (r2 > 1.0 || r2 == 0.0);
      const Real mult = std::sqrt(-2 * std::log(r2) / r2);
      saved_ = x * mult;
      saved_available_ = 1;
      standard = y * mult;
    }
    return standard * sd + mean;
  }

  bool has_saved() const { return saved_available_ != 0; }

 private:
  Real saved_ = 0;
  // A full word rather than a bool, so that the object has no padding (its bytes are its bits:
  // the whole-state golden test hashes them).
  std::uint64_t saved_available_ = 0;
};

}  // namespace benthic
