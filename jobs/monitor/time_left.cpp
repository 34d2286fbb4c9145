#include "jobs/monitor/time_left.hpp"

#include <algorithm>

namespace benthic {

void GenerationCostTrend::add(int generation, double cost) {
  recent_.push_back({generation, cost});
  if (recent_.size() > kTrendWindow) recent_.pop_front();
}

double GenerationCostTrend::predicted(int from, int to) const {
  if (recent_.empty() || to <= from) return 0.0;
  const double n = static_cast<double>(recent_.size());
  double mean_g = 0, mean_c = 0;
  for (const Point& p : recent_) {
    mean_g += p.generation / n;
    mean_c += p.cost / n;
  }
  double covariance = 0, variance = 0;
  for (const Point& p : recent_) {
    covariance += (p.generation - mean_g) * (p.cost - mean_c);
    variance += (p.generation - mean_g) * (p.generation - mean_g);
  }
  const double slope = variance > 0 ? std::max(0.0, covariance / variance) : 0.0;
  // The line through the window's centre; each generation's cost summed, floored at zero.
  double total = 0;
  for (int g = from; g < to; ++g) total += std::max(0.0, mean_c + slope * (g - mean_g));
  return total;
}

}  // namespace benthic
