#include "rvio/eval/error_stats.h"

#include <algorithm>
#include <cmath>

namespace rvio::eval {

std::optional<ErrorStats> computeStats(const std::vector<double>& errors) {
  if (errors.empty()) return std::nullopt;
  ErrorStats s;
  s.count = errors.size();
  const double n = static_cast<double>(s.count);
  double sum = 0.0;
  for (double e : errors) {
    sum += e;
    s.sse += e * e;
  }
  s.mean = sum / n;
  s.rmse = std::sqrt(s.sse / n);
  double var = 0.0;
  for (double e : errors) var += (e - s.mean) * (e - s.mean);
  s.std = std::sqrt(var / n);
  std::vector<double> sorted = errors;
  std::sort(sorted.begin(), sorted.end());
  s.min = sorted.front();
  s.max = sorted.back();
  const size_t mid = s.count / 2;
  s.median = (s.count % 2 == 1) ? sorted[mid] : 0.5 * (sorted[mid - 1] + sorted[mid]);
  return s;
}

}  // namespace rvio::eval
