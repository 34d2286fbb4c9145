// max(0, v) without a branch: std::max(0.0, v) compiles to a compare and jump when the optimiser
// merges it with what follows (a square that it then skips), and the jump mispredicts in loops
// over boxes and sources. maxsd(v, 0) gives the same value for every v: v when v > 0, else +0
// (NaN and -0 included), as std::max(0.0, v) = (0 < v) ? v : 0 does.
#pragma once

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace benthic {

inline double positive_part(double v) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(v), _mm_setzero_pd()));
#else
  return std::max(0.0, v);
#endif
}

}  // namespace benthic
