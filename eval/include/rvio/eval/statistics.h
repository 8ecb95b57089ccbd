// Statistics over a small sample of runs (a Monte Carlo campaign's seeds): summaries with the
// confidence interval of the mean, paired differences, and the Student t and χ² quantiles they
// need (computed here from the regularised incomplete beta and gamma functions).
//
//   mean x̄ = Σx/n;  std s = √(Σ(x − x̄)²/(n − 1))  (sample standard deviation, ddof = 1);
//   95 % CI of the mean: x̄ ± t(0.975; n − 1)·s/√n  (Student t; needs n ≥ 2).
//   median: mean of the two middle values for an even n; quantile(q): linear interpolation
//   between order statistics at position q·(n − 1) (numpy's default "linear" method).
//   paired difference d_i = reference_i − other_i (lower is better for every metric here, so a
//   negative mean means the reference is better); win rate = (wins + ties/2)/n, a win being
//   reference_i < other_i.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace rvio::eval {

/// P(T ≤ t) for Student's t with `df` > 0 degrees of freedom.
double studentTCdf(double t, double df);
/// The t with P(T ≤ t) = p, for 0 < p < 1 and df > 0 (e.g. studentTQuantile(0.975, 4) = 2.776).
/// Throws std::invalid_argument outside that domain.
double studentTQuantile(double p, double df);
/// P(X ≤ x) for χ² with `df` > 0 degrees of freedom.
double chiSquareCdf(double x, double df);
/// The x with P(X ≤ x) = p, for 0 < p < 1 and df > 0 (chiSquareQuantile(0.975, 3) = 9.348).
/// Throws std::invalid_argument outside that domain.
double chiSquareQuantile(double p, double df);

/// The q-quantile (0 ≤ q ≤ 1) of `values` by linear interpolation (numpy's default); throws
/// std::invalid_argument for an empty sample or q outside [0, 1].
double quantile(std::vector<double> values, double q);

struct SampleSummary {
  size_t n = 0;
  double mean = 0.0;
  double median = 0.0;
  double min = 0.0;
  double max = 0.0;
  std::optional<double> std;                ///< ddof = 1; nullopt for n = 1
  std::optional<double> ci_low, ci_high;    ///< 95 % CI of the mean (Student t); nullopt for n = 1
};

/// Summary of `values` (every value must be finite; std::invalid_argument otherwise); nullopt for
/// an empty sample. `confidence` is the two-sided level of the CI (default 95 %).
std::optional<SampleSummary> summarize(const std::vector<double>& values,
                                       double confidence = 0.95);

struct PairedDifference {
  size_t n = 0;            ///< pairs (both values present)
  double mean = 0.0;       ///< mean of reference − other
  std::optional<double> std, ci_low, ci_high;  ///< of the mean difference; nullopt for n = 1
  size_t wins = 0;         ///< reference < other
  size_t ties = 0;
  size_t losses = 0;
  double win_rate = 0.0;   ///< (wins + ties/2)/n
};

/// The paired difference reference_i − other_i; the two vectors must have the same length
/// (std::invalid_argument otherwise); nullopt when they are empty.
std::optional<PairedDifference> pairedDifference(const std::vector<double>& reference,
                                                 const std::vector<double>& other,
                                                 double confidence = 0.95);

}  // namespace rvio::eval
