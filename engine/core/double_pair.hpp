// Two doubles side by side (one SSE2 register on x86-64), for kernels that process two items at
// once. Each lane performs exactly the IEEE operation the scalar code performs (+, -, *, /,
// sqrt are correctly rounded either way), so a kernel written once for a lane type T gives the
// same bits for T = double and in each lane of T = DoublePair. The helpers (select, both,
// min_of, max_of, sqrt_of, lane) exist for both types and keep the scalar semantics of the
// comparisons, std::min and std::max, NaN included.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace benthic {

// ---- one lane: double, with bool masks ----------------------------------------------------------
inline double select(bool mask, double if_set, double if_clear) {
  return mask ? if_set : if_clear;
}
inline bool both(bool a, bool b) {
  return a && b;
}
inline double min_of(double a, double b) {
  return std::min(a, b);
}  // (b < a) ? b : a
inline double max_of(double a, double b) {
  return std::max(a, b);
}  // (a < b) ? b : a
inline double sqrt_of(double v) {
  return std::sqrt(v);
}
inline double lane(double v, int) {
  return v;
}
inline bool lane(bool m, int) {
  return m;
}

// ---- two lanes ----------------------------------------------------------------------------------
#if defined(__SSE2__)

// A per-lane truth value: all bits set or clear, as SSE2's comparisons give it. Comparisons and
// selects are GCC/Clang generic vector operations on the intrinsics' types: the compiler then
// sees the whole mask and emits a blend where the function's target has one (x86-64-v3, see
// BENTHIC_CPU_DISPATCH), and/andnot/or on plain SSE2. Either is the same per-lane choice.
using PairBits = long long __attribute__((vector_size(2 * sizeof(long long))));
struct PairMask {
  PairBits bits;
};

struct DoublePair {
  __m128d v;

  DoublePair() : v(_mm_setzero_pd()) {}
  DoublePair(double both_lanes) : v(_mm_set1_pd(both_lanes)) {}  // NOLINT: broadcast on purpose
  DoublePair(double lane0, double lane1) : v(_mm_set_pd(lane1, lane0)) {}
  explicit DoublePair(__m128d value) : v(value) {}

  friend DoublePair operator+(DoublePair a, DoublePair b) {
    return DoublePair(_mm_add_pd(a.v, b.v));
  }
  friend DoublePair operator-(DoublePair a, DoublePair b) {
    return DoublePair(_mm_sub_pd(a.v, b.v));
  }
  friend DoublePair operator*(DoublePair a, DoublePair b) {
    return DoublePair(_mm_mul_pd(a.v, b.v));
  }
  friend DoublePair operator/(DoublePair a, DoublePair b) {
    return DoublePair(_mm_div_pd(a.v, b.v));
  }
  // -x flips the sign bit, as scalar negation does (also of 0 and NaN).
  friend DoublePair operator-(DoublePair a) {
    return DoublePair(_mm_xor_pd(a.v, _mm_set1_pd(-0.0)));
  }
  // Ordered comparisons: false in a lane where either value is NaN, as in scalar code.
  friend PairMask operator<(DoublePair a, DoublePair b) { return {a.v < b.v}; }
  friend PairMask operator<=(DoublePair a, DoublePair b) { return {a.v <= b.v}; }
  friend PairMask operator>(DoublePair a, DoublePair b) { return {a.v > b.v}; }
};

inline DoublePair select(PairMask mask, DoublePair if_set, DoublePair if_clear) {
  return DoublePair(mask.bits ? if_set.v : if_clear.v);
}
inline PairMask both(PairMask a, PairMask b) {
  return {a.bits & b.bits};
}
// minpd(x, y) is x < y ? x : y, so std::min(a, b) = (b < a) ? b : a is minpd(b, a); likewise
// std::max(a, b) = (a < b) ? b : a is maxpd(b, a) (maxpd(x, y) is x > y ? x : y).
inline DoublePair min_of(DoublePair a, DoublePair b) {
  return DoublePair(_mm_min_pd(b.v, a.v));
}
inline DoublePair max_of(DoublePair a, DoublePair b) {
  return DoublePair(_mm_max_pd(b.v, a.v));
}
inline DoublePair sqrt_of(DoublePair a) {
  return DoublePair(_mm_sqrt_pd(a.v));
}
inline double lane(DoublePair a, int l) {
  return l == 0 ? _mm_cvtsd_f64(a.v) : _mm_cvtsd_f64(_mm_unpackhi_pd(a.v, a.v));
}
inline bool lane(PairMask m, int l) {
  return m.bits[l] != 0;
}

#else  // no SSE2: two plain doubles, the same semantics lane by lane

struct PairMask {
  bool bits[2];
};

struct DoublePair {
  double v[2];

  DoublePair() : v{0.0, 0.0} {}
  DoublePair(double both_lanes) : v{both_lanes, both_lanes} {}  // NOLINT: broadcast on purpose
  DoublePair(double lane0, double lane1) : v{lane0, lane1} {}

  template <class Op>
  static DoublePair each(DoublePair a, DoublePair b, Op op) {
    return {op(a.v[0], b.v[0]), op(a.v[1], b.v[1])};
  }
  template <class Op>
  static PairMask compare(DoublePair a, DoublePair b, Op op) {
    return {{op(a.v[0], b.v[0]), op(a.v[1], b.v[1])}};
  }
  friend DoublePair operator+(DoublePair a, DoublePair b) { return each(a, b, std::plus<>()); }
  friend DoublePair operator-(DoublePair a, DoublePair b) { return each(a, b, std::minus<>()); }
  friend DoublePair operator*(DoublePair a, DoublePair b) {
    return each(a, b, std::multiplies<>());
  }
  friend DoublePair operator/(DoublePair a, DoublePair b) { return each(a, b, std::divides<>()); }
  friend DoublePair operator-(DoublePair a) { return {-a.v[0], -a.v[1]}; }
  friend PairMask operator<(DoublePair a, DoublePair b) { return compare(a, b, std::less<>()); }
  friend PairMask operator<=(DoublePair a, DoublePair b) {
    return compare(a, b, std::less_equal<>());
  }
  friend PairMask operator>(DoublePair a, DoublePair b) { return compare(a, b, std::greater<>()); }
};

inline DoublePair select(PairMask m, DoublePair if_set, DoublePair if_clear) {
  return {m.bits[0] ? if_set.v[0] : if_clear.v[0], m.bits[1] ? if_set.v[1] : if_clear.v[1]};
}
inline PairMask both(PairMask a, PairMask b) {
  return {{a.bits[0] && b.bits[0], a.bits[1] && b.bits[1]}};
}
inline DoublePair min_of(DoublePair a, DoublePair b) {
  return {std::min(a.v[0], b.v[0]), std::min(a.v[1], b.v[1])};
}
inline DoublePair max_of(DoublePair a, DoublePair b) {
  return {std::max(a.v[0], b.v[0]), std::max(a.v[1], b.v[1])};
}
inline DoublePair sqrt_of(DoublePair a) {
  return {std::sqrt(a.v[0]), std::sqrt(a.v[1])};
}
inline double lane(DoublePair a, int l) {
  return a.v[l];
}
inline bool lane(PairMask m, int l) {
  return m.bits[l];
}

#endif

// How many items a lane type holds, and how to build one from f(0), f(1), ...
template <class T>
struct Lanes;
template <>
struct Lanes<double> {
  static constexpr int count = 1;
  template <class F>
  static double gather(F&& f) {
    return f(0);
  }
};
template <>
struct Lanes<DoublePair> {
  static constexpr int count = 2;
  template <class F>
  static DoublePair gather(F&& f) {
    return DoublePair(f(0), f(1));
  }
};

}  // namespace benthic
