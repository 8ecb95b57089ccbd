// Summary statistics of a set of per-pose (APE) or per-pair (RPE) errors, as evo reports them.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace rvio::eval {

struct ErrorStats {
  double rmse = 0.0;  ///< √(Σe²/n)
  double mean = 0.0;
  double median = 0.0;  ///< mean of the two middle values for even n (numpy.median)
  double std = 0.0;     ///< population standard deviation (numpy.std, ddof = 0)
  double min = 0.0;
  double max = 0.0;
  double sse = 0.0;  ///< Σe²
  size_t count = 0;
};

/// Statistics of `errors`; nullopt if there are none.
std::optional<ErrorStats> computeStats(const std::vector<double>& errors);

}  // namespace rvio::eval
