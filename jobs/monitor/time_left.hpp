// The estimate of a run's time left, learnt from the cost of the generations seen so far.
// Organisms get slower as they evolve (more cells, longer lives), so a generation costs more than
// the ones before it: assuming the remaining generations cost what the mean one did was 5-10x
// optimistic on long jobs. The trend is a least-squares line through the cost of the last
// kTrendWindow generations, extrapolated over the generations left; it never slopes down (a
// falling cost is taken as level, so noise cannot predict an end that comes too soon), and no
// generation is predicted to cost less than nothing. docs/mpi-farm.md, "Progress".
#pragma once

#include <cstddef>
#include <deque>

namespace benthic {

class GenerationCostTrend {
 public:
  // The generations the line is fitted to: enough to smooth a generation's noise, few enough to
  // follow the growth of the organisms.
  static constexpr std::size_t kTrendWindow = 10;

  // The cost (seconds of evaluation, or any other measure) of one generation, in order.
  void add(int generation, double cost);
  bool empty() const { return recent_.empty(); }
  // The predicted cost of generations from .. to - 1 together; 0 when nothing was seen.
  double predicted(int from, int to) const;

 private:
  struct Point {
    int generation;
    double cost;
  };
  std::deque<Point> recent_;
};

}  // namespace benthic
