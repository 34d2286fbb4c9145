// DoublePair (engine/core/double_pair.hpp): every operation and helper gives, in each lane, the
// bits the scalar double code gives, signed zeros, infinities, denormals and NaN payloads included.
// The lanes always hold different inputs, so that an operation reading the wrong lane is caught.
#include "engine/core/double_pair.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "bit_pattern.hpp"

namespace benthic {
namespace {

// Through a volatile, so that the compiler cannot fold the scalar reference at compile time (its
// folding need not give the NaN payloads the hardware gives).
double opaque(double v) {
  volatile double stored = v;
  return stored;
}

// The special values, then random ones from a fixed seed: raw bit patterns (any exponent, a few
// NaNs), uniform moderate values and log-uniform magnitudes down to the denormals.
const std::vector<double>& test_values() {
  static const std::vector<double> values = [] {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    constexpr double kMax = std::numeric_limits<double>::max();
    constexpr double kMinNormal = std::numeric_limits<double>::min();
    constexpr double kDenormMin = std::numeric_limits<double>::denorm_min();
    std::vector<double> v = {0.0,
                             -0.0,
                             1.0,
                             -1.0,
                             0.5,
                             -2.5,
                             3.0,
                             1.0 / 3.0,
                             std::numbers::pi,
                             -std::numbers::e,
                             kDenormMin,
                             -kDenormMin,
                             1e-310,
                             -3e-320,
                             kMinNormal,
                             -kMinNormal,
                             1e-300,
                             -1e-160,
                             kMax,
                             -kMax,
                             1e300,
                             -1e300,
                             1e154,
                             kInf,
                             -kInf,
                             4.0,
                             -4.0,
                             2.0,
                             1e-10,
                             -7.25};
    const std::uint64_t nans[] = {
        0x7ff8000000000000,  // the quiet NaN
        0xfff8000000000000,  // x86's default NaN (0/0, inf - inf, sqrt(-1))
        0x7ff8000000000123,  // quiet, with a payload
        0xfff800000000abcd,  // negative, with a payload
        0x7ff0000000000001,  // signalling (quieted by any arithmetic)
        0xfff4000000000000,  // negative signalling
    };
    for (std::uint64_t n : nans) v.push_back(std::bit_cast<double>(n));
    std::mt19937_64 rng(20240611);
    for (int i = 0; i < 64; ++i) v.push_back(std::bit_cast<double>(rng()));
    std::uniform_real_distribution<double> moderate(-100.0, 100.0);
    for (int i = 0; i < 48; ++i) v.push_back(moderate(rng));
    std::uniform_real_distribution<double> exponent(-1074.0, 1023.0);
    for (int i = 0; i < 32; ++i) v.push_back((i % 2 ? -1.0 : 1.0) * std::exp2(exponent(rng)));
    for (double& x : v) x = opaque(x);
    return v;
  }();
  return values;
}

// Counts bit mismatches; reports the first few in full (the rest would only flood the log).
struct BitChecker {
  int checks = 0;
  int failures = 0;

  void same(const char* what, int lane, double got, double want, double a, double b = 0.0) {
    ++checks;
    if (bits(got) == bits(want)) return;
    // With two NaN operands x86 returns the first operand's (quieted), and the compiler may swap
    // the operands of a commutative + or * (an unoptimised build does): either NaN is right.
    if (std::isnan(a) && std::isnan(b) && std::isnan(got) &&
        (bits(got) == bits(a + 0.0) || bits(got) == bits(b + 0.0) || bits(got) == bits(want)))
      return;
    if (++failures <= 20)
      ADD_FAILURE() << what << " lane " << lane << ": got " << describe(got) << ", scalar gives "
                    << describe(want) << " for a = " << describe(a) << ", b = " << describe(b);
  }
  void same(const char* what, int lane, bool got, bool want, double a, double b) {
    ++checks;
    if (got == want) return;
    if (++failures <= 20)
      ADD_FAILURE() << what << " lane " << lane << ": got " << got << ", scalar gives " << want
                    << " for a = " << describe(a) << ", b = " << describe(b);
  }
};

// Lane 1's inputs are other values than lane 0's (shifted indices), for every pair (i, j).
template <class Check>
void for_all_pairs(Check&& check) {
  const std::vector<double>& v = test_values();
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) check(v[i], v[j], v[(i + 7) % n], v[(j + 3) % n]);
}

TEST(DoublePair, ConstructorsAndLanePlaceTheBitsInTheRightLane) {
  const DoublePair zero;
  EXPECT_EQ(bits(lane(zero, 0)), bits(0.0));  // +0, not -0
  EXPECT_EQ(bits(lane(zero, 1)), bits(0.0));
  const std::vector<double>& v = test_values();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double x = v[i], y = v[(i + 1) % v.size()];
    const DoublePair broadcast(x);
    EXPECT_EQ(bits(lane(broadcast, 0)), bits(x)) << describe(x);
    EXPECT_EQ(bits(lane(broadcast, 1)), bits(x)) << describe(x);
    const DoublePair pair(x, y);
    EXPECT_EQ(bits(lane(pair, 0)), bits(x)) << describe(x);
    EXPECT_EQ(bits(lane(pair, 1)), bits(y)) << describe(y);
    // The scalar lane() is the identity, whatever the lane index.
    EXPECT_EQ(bits(lane(x, 0)), bits(x));
    EXPECT_EQ(bits(lane(x, 1)), bits(x));
  }
  EXPECT_TRUE(lane(true, 0));
  EXPECT_FALSE(lane(false, 1));
}

TEST(DoublePair, ArithmeticMatchesScalarBitForBit) {
  BitChecker check;
  for_all_pairs([&](double a0, double b0, double a1, double b1) {
    const DoublePair a(a0, a1), b(b0, b1);
    const double a_[] = {a0, a1}, b_[] = {b0, b1};
    const DoublePair sum = a + b, difference = a - b, product = a * b, quotient = a / b;
    for (int l = 0; l < 2; ++l) {
      check.same("a + b", l, lane(sum, l), a_[l] + b_[l], a_[l], b_[l]);
      check.same("a - b", l, lane(difference, l), a_[l] - b_[l], a_[l], b_[l]);
      check.same("a * b", l, lane(product, l), a_[l] * b_[l], a_[l], b_[l]);
      check.same("a / b", l, lane(quotient, l), a_[l] / b_[l], a_[l], b_[l]);
    }
  });
  EXPECT_EQ(check.failures, 0);
  EXPECT_GT(check.checks, 100000);
}

TEST(DoublePair, NegationAndSqrtMatchScalarBitForBit) {
  BitChecker check;
  const std::vector<double>& v = test_values();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double x[] = {v[i], v[(i + 5) % v.size()]};
    const DoublePair p(x[0], x[1]);
    const DoublePair negated = -p, root = sqrt_of(p);
    for (int l = 0; l < 2; ++l) {
      check.same("-a", l, lane(negated, l), -x[l], x[l]);
      check.same("sqrt_of(a)", l, lane(root, l), std::sqrt(x[l]), x[l]);
      check.same("scalar sqrt_of(a)", l, sqrt_of(x[l]), std::sqrt(x[l]), x[l]);
    }
  }
  // Negation flips the sign bit of zeros and NaNs too, as scalar negation does.
  EXPECT_EQ(bits(lane(-DoublePair(0.0, -0.0), 0)), bits(-0.0));
  EXPECT_EQ(bits(lane(-DoublePair(0.0, -0.0), 1)), bits(0.0));
  EXPECT_EQ(bits(lane(-DoublePair(std::bit_cast<double>(0x7ff8000000000123ull), 1.0), 0)),
            0xfff8000000000123ull);
  EXPECT_EQ(check.failures, 0);
  EXPECT_GT(check.checks, 500);
}

TEST(DoublePair, ComparisonsMatchScalarAndAreFalseWithNaN) {
  BitChecker check;
  for_all_pairs([&](double a0, double b0, double a1, double b1) {
    const DoublePair a(a0, a1), b(b0, b1);
    const double a_[] = {a0, a1}, b_[] = {b0, b1};
    const PairMask less = (a < b), less_equal = (a <= b), greater = (a > b);
    for (int l = 0; l < 2; ++l) {
      check.same("a < b", l, lane(less, l), a_[l] < b_[l], a_[l], b_[l]);
      check.same("a <= b", l, lane(less_equal, l), a_[l] <= b_[l], a_[l], b_[l]);
      check.same("a > b", l, lane(greater, l), a_[l] > b_[l], a_[l], b_[l]);
    }
  });
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const DoublePair with_nan(nan, 1.0), ones(1.0, nan);
  for (int l = 0; l < 2; ++l) {
    EXPECT_FALSE(lane(with_nan < ones, l));
    EXPECT_FALSE(lane(with_nan <= ones, l));
    EXPECT_FALSE(lane(with_nan > ones, l));
  }
  // -0 and +0 are equal.
  EXPECT_FALSE(lane(DoublePair(-0.0) < DoublePair(0.0), 0));
  EXPECT_TRUE(lane(DoublePair(0.0) <= DoublePair(-0.0), 1));
  EXPECT_EQ(check.failures, 0);
  EXPECT_GT(check.checks, 100000);
}

TEST(DoublePair, MinOfAndMaxOfAreStdMinAndStdMax) {
  BitChecker check;
  for_all_pairs([&](double a0, double b0, double a1, double b1) {
    const DoublePair a(a0, a1), b(b0, b1);
    const double a_[] = {a0, a1}, b_[] = {b0, b1};
    const DoublePair lo = min_of(a, b), hi = max_of(a, b);
    for (int l = 0; l < 2; ++l) {
      const double x = a_[l], y = b_[l];
      check.same("min_of(a, b)", l, lane(lo, l), std::min(x, y), x, y);
      check.same("max_of(a, b)", l, lane(hi, l), std::max(x, y), x, y);
      // The documented meaning, written out.
      check.same("min_of(a, b) as (b < a) ? b : a", l, lane(lo, l), (y < x) ? y : x, x, y);
      check.same("max_of(a, b) as (a < b) ? b : a", l, lane(hi, l), (x < y) ? y : x, x, y);
      check.same("scalar min_of(a, b)", l, min_of(x, y), std::min(x, y), x, y);
      check.same("scalar max_of(a, b)", l, max_of(x, y), std::max(x, y), x, y);
    }
  });
  EXPECT_EQ(check.failures, 0);
  EXPECT_GT(check.checks, 200000);

  // The cases where the operand order matters: equal zeros and NaN give the first argument,
  // except when the second one compares below (min) or above (max) it.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const DoublePair zeros(0.0, -0.0), other_zeros(-0.0, 0.0);
  EXPECT_EQ(bits(lane(min_of(zeros, other_zeros), 0)), bits(0.0));
  EXPECT_EQ(bits(lane(min_of(zeros, other_zeros), 1)), bits(-0.0));
  EXPECT_EQ(bits(lane(max_of(zeros, other_zeros), 0)), bits(0.0));
  EXPECT_EQ(bits(lane(max_of(zeros, other_zeros), 1)), bits(-0.0));
  const DoublePair nan_one(nan, 1.0), one_nan(1.0, nan);
  EXPECT_TRUE(std::isnan(lane(min_of(nan_one, one_nan), 0)));  // std::min(NaN, 1) = NaN
  EXPECT_EQ(lane(min_of(nan_one, one_nan), 1), 1.0);           // std::min(1, NaN) = 1
  EXPECT_TRUE(std::isnan(lane(max_of(nan_one, one_nan), 0)));
  EXPECT_EQ(lane(max_of(nan_one, one_nan), 1), 1.0);
}

// A mask with the given truth value in each lane, made the way kernels make them (a comparison).
PairMask mask_of(bool lane0, bool lane1) {
  return DoublePair(lane0 ? 0.0 : 1.0, lane1 ? 0.0 : 1.0) < DoublePair(0.5);
}

TEST(DoublePair, SelectPicksEachLaneByItsOwnMask) {
  BitChecker check;
  const std::vector<double>& v = test_values();
  const std::size_t n = v.size();
  for (int m = 0; m < 4; ++m) {
    const bool set[] = {(m & 1) != 0, (m & 2) != 0};
    const PairMask mask = mask_of(set[0], set[1]);
    ASSERT_EQ(lane(mask, 0), set[0]);
    ASSERT_EQ(lane(mask, 1), set[1]);
    for (std::size_t i = 0; i < n; ++i) {
      // Four different values, so that a lane taken from the other lane or side shows.
      const double x[] = {v[i], v[(i + 1) % n]}, y[] = {v[(i + 2) % n], v[(i + 3) % n]};
      const DoublePair picked = select(mask, DoublePair(x[0], x[1]), DoublePair(y[0], y[1]));
      for (int l = 0; l < 2; ++l) {
        check.same("select(mask, x, y)", l, lane(picked, l), select(set[l], x[l], y[l]), x[l],
                   y[l]);
        check.same("scalar select(mask, x, y)", l, select(set[l], x[l], y[l]), set[l] ? x[l] : y[l],
                   x[l], y[l]);
      }
    }
  }
  // Masks of NaN comparisons are clear: select gives the second value.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const DoublePair picked =
      select(DoublePair(nan, 0.0) < DoublePair(1.0, nan), DoublePair(-0.0), DoublePair(2.0));
  EXPECT_EQ(bits(lane(picked, 0)), bits(2.0));
  EXPECT_EQ(bits(lane(picked, 1)), bits(2.0));
  EXPECT_EQ(check.failures, 0);
  EXPECT_GT(check.checks, 1000);
}

TEST(DoublePair, BothIsALaneByLaneAnd) {
  for (int m = 0; m < 16; ++m) {
    const bool a[] = {(m & 1) != 0, (m & 2) != 0}, b[] = {(m & 4) != 0, (m & 8) != 0};
    const PairMask combined = both(mask_of(a[0], a[1]), mask_of(b[0], b[1]));
    const DoublePair picked = select(combined, DoublePair(1.0, 2.0), DoublePair(-1.0, -2.0));
    const double set_value[] = {1.0, 2.0}, clear_value[] = {-1.0, -2.0};
    for (int l = 0; l < 2; ++l) {
      EXPECT_EQ(lane(combined, l), a[l] && b[l]) << "combination " << m << ", lane " << l;
      EXPECT_EQ(both(a[l], b[l]), a[l] && b[l]);
      // The combined mask selects whole lanes (all bits set or clear), not a mixture of bits.
      EXPECT_EQ(bits(lane(picked, l)), bits(a[l] && b[l] ? set_value[l] : clear_value[l]));
    }
  }
}

TEST(DoublePair, LanesGatherPutsItemLInLaneL) {
  static_assert(Lanes<double>::count == 1);
  static_assert(Lanes<DoublePair>::count == 2);
  const std::vector<double>& v = test_values();
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    std::vector<int> asked;
    const DoublePair p = Lanes<DoublePair>::gather([&](int l) {
      asked.push_back(l);
      return v[i + l];
    });
    // Both items asked for, in whatever order the constructor's arguments are evaluated.
    std::sort(asked.begin(), asked.end());
    EXPECT_EQ(asked, (std::vector<int>{0, 1}));
    EXPECT_EQ(bits(lane(p, 0)), bits(v[i])) << describe(v[i]);
    EXPECT_EQ(bits(lane(p, 1)), bits(v[i + 1])) << describe(v[i + 1]);
    std::vector<int> asked_scalar;
    const double s = Lanes<double>::gather([&](int l) {
      asked_scalar.push_back(l);
      return v[i + l];
    });
    EXPECT_EQ(asked_scalar, std::vector<int>{0});
    EXPECT_EQ(bits(s), bits(v[i]));
  }
}

}  // namespace
}  // namespace benthic
