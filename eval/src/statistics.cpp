#include "rvio/eval/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rvio::eval {

namespace {

constexpr double kTiny = 1e-300;
constexpr double kEps = 1e-15;
constexpr int kMaxTerms = 10000;

// The continued fraction of the regularised incomplete beta function I_x(a, b), evaluated by the
// modified Lentz method; converges fast for x < (a + 1)/(a + b + 2).
double betaContinuedFraction(double a, double b, double x) {
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double f = d;
  for (int m = 1; m <= kMaxTerms; ++m) {
    // the even term d_2m, then the odd term d_2m+1
    for (const double term :
         {m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m)),
          -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0))}) {
      d = 1.0 + term * d;
      if (std::abs(d) < kTiny) d = kTiny;
      c = 1.0 + term / c;
      if (std::abs(c) < kTiny) c = kTiny;
      d = 1.0 / d;
      f *= c * d;
      if (std::abs(c * d - 1.0) < kEps) return f;
    }
  }
  return f;
}

// I_x(a, b) = B(x; a, b)/B(a, b).
double regularizedBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x < (a + 1.0) / (a + b + 2.0)) {
    return std::exp(log_front) * betaContinuedFraction(a, b, x) / a;
  }
  return 1.0 - std::exp(log_front) * betaContinuedFraction(b, a, 1.0 - x) / b;  // symmetry
}

// P(a, x) = γ(a, x)/Γ(a): the series for x < a + 1, else 1 − the continued fraction of Q.
double regularizedGammaP(double a, double x) {
  if (x <= 0.0) return 0.0;
  const double log_front = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n <= kMaxTerms; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::abs(term) < std::abs(sum) * kEps) break;
    }
    return sum * std::exp(log_front);
  }
  double b = x + 1.0 - a;
  double c = 1.0 / kTiny;
  double d = 1.0 / b;
  double h = d;
  for (int n = 1; n <= kMaxTerms; ++n) {
    const double an = -n * (n - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    if (std::abs(d * c - 1.0) < kEps) break;
  }
  return 1.0 - std::exp(log_front) * h;
}

void checkDomain(const char* what, double p, double df) {
  if (!(p > 0.0 && p < 1.0) || !(df > 0.0) || !std::isfinite(df)) {
    throw std::invalid_argument(std::string(what) + ": needs 0 < p < 1 and df > 0, got p = " +
                                std::to_string(p) + ", df = " + std::to_string(df));
  }
}

// The x in [lo, hi] with cdf(x) = p for an increasing cdf, by bisection to double precision;
// hi is first doubled until cdf(hi) ≥ p.
template <typename Cdf>
double invert(const Cdf& cdf, double p, double lo, double hi) {
  while (cdf(hi) < p) {
    lo = hi;
    hi *= 2.0;
    if (!std::isfinite(hi)) return std::numeric_limits<double>::infinity();
  }
  for (int i = 0; i < 2000 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double studentTCdf(double t, double df) {
  if (std::isnan(t)) return t;
  const double tail = 0.5 * regularizedBeta(0.5 * df, 0.5, df / (df + t * t));  // P(T > |t|)
  return t >= 0.0 ? 1.0 - tail : tail;
}

double studentTQuantile(double p, double df) {
  checkDomain("studentTQuantile", p, df);
  if (p == 0.5) return 0.0;
  // symmetric: solve for the upper tail, where the bisection works on t ≥ 0
  const double upper = p > 0.5 ? p : 1.0 - p;
  const double t = invert([df](double x) { return studentTCdf(x, df); }, upper, 0.0, 1.0);
  return p > 0.5 ? t : -t;
}

double chiSquareCdf(double x, double df) {
  if (std::isnan(x)) return x;
  return x <= 0.0 ? 0.0 : regularizedGammaP(0.5 * df, 0.5 * x);
}

double chiSquareQuantile(double p, double df) {
  checkDomain("chiSquareQuantile", p, df);
  return invert([df](double x) { return chiSquareCdf(x, df); }, p, 0.0, std::max(1.0, df));
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) throw std::invalid_argument("quantile: empty sample");
  if (!(q >= 0.0 && q <= 1.0)) {
    throw std::invalid_argument("quantile: q must be in [0, 1], got " + std::to_string(q));
  }
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(position));
  const size_t above = std::min(below + 1, values.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return values[below] + fraction * (values[above] - values[below]);
}

namespace {

// Sets out.mean, the sample standard deviation out.std and the Student-t CI of the mean
// out.ci_low, out.ci_high (a SampleSummary or a PairedDifference).
template <typename Out>
void setMeanAndSpread(const std::vector<double>& x, double confidence, Out& out) {
  const double n = static_cast<double>(x.size());
  double sum = 0.0;
  for (const double v : x) sum += v;
  out.mean = sum / n;
  if (x.size() < 2) return;
  double squares = 0.0;
  for (const double v : x) squares += (v - out.mean) * (v - out.mean);
  out.std = std::sqrt(squares / (n - 1.0));
  const double half = studentTQuantile(0.5 + 0.5 * confidence, n - 1.0) * *out.std / std::sqrt(n);
  out.ci_low = out.mean - half;
  out.ci_high = out.mean + half;
}

void checkConfidence(double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw std::invalid_argument("confidence must be in (0, 1), got " + std::to_string(confidence));
  }
}

}  // namespace

std::optional<SampleSummary> summarize(const std::vector<double>& values, double confidence) {
  checkConfidence(confidence);
  if (values.empty()) return std::nullopt;
  for (const double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument("summarize: a value is not finite");
  }
  SampleSummary s;
  s.n = values.size();
  setMeanAndSpread(values, confidence, s);
  s.median = quantile(values, 0.5);
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  s.min = *lo;
  s.max = *hi;
  return s;
}

std::optional<PairedDifference> pairedDifference(const std::vector<double>& reference,
                                                 const std::vector<double>& other,
                                                 double confidence) {
  checkConfidence(confidence);
  if (reference.size() != other.size()) {
    throw std::invalid_argument("pairedDifference: " + std::to_string(reference.size()) +
                                " reference values but " + std::to_string(other.size()) +
                                " other values");
  }
  if (reference.empty()) return std::nullopt;
  std::vector<double> d;
  PairedDifference out;
  for (size_t i = 0; i < reference.size(); ++i) {
    d.push_back(reference[i] - other[i]);
    if (!std::isfinite(d.back())) throw std::invalid_argument("pairedDifference: a value is not finite");
    if (reference[i] < other[i]) {
      ++out.wins;
    } else if (reference[i] > other[i]) {
      ++out.losses;
    } else {
      ++out.ties;
    }
  }
  out.n = d.size();
  setMeanAndSpread(d, confidence, out);
  out.win_rate = (static_cast<double>(out.wins) + 0.5 * static_cast<double>(out.ties)) /
                 static_cast<double>(out.n);
  return out;
}

}  // namespace rvio::eval
