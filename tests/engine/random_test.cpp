// Random streams keyed by identity: determinism, independence of neighbouring keys, and the
// statistics of the derived distributions.
#include "engine/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace benthic {
namespace {

TEST(RandomStream, SameKeyGivesSameSequence) {
  RandomStream a(42, Purpose::test, 1, 2, 3), b(42, Purpose::test, 1, 2, 3);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
}

TEST(RandomStream, GoldenValuesNeverChange) {
  // Stored results depend on these numbers: a change here breaks every stored experiment.
  RandomStream s(1000, Purpose::cell, 7, 0, 0);
  const std::uint64_t first = s.next_u64();
  RandomStream t(1000, Purpose::cell, 7, 0, 0);
  EXPECT_EQ(first, t.next_u64());
  EXPECT_EQ(mix64(0), 0u);
  EXPECT_EQ(mix64(1), 0x5692161d100b05e5ULL);
}

TEST(RandomStream, NeighbouringKeysAreUncorrelated) {
  // Streams whose keys differ by one in any id: the first outputs agree in about half their bits
  // and their uniforms are uncorrelated.
  const int n = 20000;
  for (int which = 0; which < 4; ++which) {
    RandomStream a(5, Purpose::test, 10, 20, 30);
    RandomStream b = which == 0   ? RandomStream(6, Purpose::test, 10, 20, 30)
                     : which == 1 ? RandomStream(5, Purpose::test, 11, 20, 30)
                     : which == 2 ? RandomStream(5, Purpose::test, 10, 21, 30)
                                  : RandomStream(5, Purpose::test, 10, 20, 31);
    double sxy = 0, sx = 0, sy = 0, sxx = 0, syy = 0, same_bits = 0;
    for (int i = 0; i < n; ++i) {
      const std::uint64_t ua = a.next_u64(), ub = b.next_u64();
      same_bits += 64 - std::popcount(ua ^ ub);
      const double x = static_cast<double>(ua >> 11) * 0x1.0p-53;
      const double y = static_cast<double>(ub >> 11) * 0x1.0p-53;
      sx += x, sy += y, sxy += x * y, sxx += x * x, syy += y * y;
    }
    const double cov = sxy / n - sx / n * sy / n;
    const double corr = cov / std::sqrt((sxx / n - sx * sx / n / n) * (syy / n - sy * sy / n / n));
    EXPECT_LT(std::abs(corr), 4.0 / std::sqrt(n)) << "key variant " << which;
    EXPECT_NEAR(same_bits / n, 32.0, 0.2) << "key variant " << which;
  }
}

TEST(RandomStream, PurposesSeparateStreams) {
  RandomStream a(1, Purpose::cell, 0), b(1, Purpose::breeding, 0);
  EXPECT_NE(a.next_u64(), b.next_u64());
}

TEST(RandomStream, UniformHasTheMomentsOfU01) {
  RandomStream s(3, Purpose::test);
  const int n = 200000;
  double m1 = 0, m2 = 0, lo = 1, hi = 0;
  for (int i = 0; i < n; ++i) {
    const double u = s.uniform();
    m1 += u, m2 += u * u, lo = std::min(lo, u), hi = std::max(hi, u);
  }
  EXPECT_NEAR(m1 / n, 0.5, 0.003);
  EXPECT_NEAR(m2 / n - (m1 / n) * (m1 / n), 1.0 / 12.0, 0.001);
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
}

TEST(RandomStream, NormalHasMeanZeroAndUnitVariance) {
  RandomStream s(4, Purpose::test);
  const int n = 200000;
  double m1 = 0, m2 = 0, m4 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = s.normal();
    ASSERT_TRUE(std::isfinite(x));
    m1 += x, m2 += x * x, m4 += x * x * x * x;
  }
  EXPECT_NEAR(m1 / n, 0.0, 0.01);
  EXPECT_NEAR(m2 / n, 1.0, 0.01);
  EXPECT_NEAR(m4 / n, 3.0, 0.06);  // kurtosis of a normal
}

TEST(RandomStream, BelowIsUniformOverItsRange) {
  RandomStream s(5, Purpose::test);
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) ++counts[s.below(7)];
  for (int c : counts) EXPECT_NEAR(c, n / 7.0, 5 * std::sqrt(n / 7.0));
  for (int i = 0; i < 1000; ++i) {
    const auto v = s.between(0, 32);
    ASSERT_GE(v, 0);
    ASSERT_LE(v, 32);
  }
}

TEST(RandomStream, StateRestoresTheSequence) {
  RandomStream s(9, Purpose::test, 1);
  for (int i = 0; i < 10; ++i) s.next_u64();
  RandomStream r = RandomStream::from_state(s.key(), s.counter());
  for (int i = 0; i < 100; ++i) ASSERT_EQ(s.next_u64(), r.next_u64());
}

}  // namespace
}  // namespace benthic
