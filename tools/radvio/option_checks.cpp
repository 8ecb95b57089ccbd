#include "option_checks.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace rvio::tools {

CLI::Validator integerIn(long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& v) {
        errno = 0;
        char* end = nullptr;
        const long long x = std::strtoll(v.c_str(), &end, 10);
        if (v.empty() || *end != '\0' || errno != 0 || x < lo || x > hi) {
          return "expects an integer in " + range + ", got '" + v + "'";
        }
        return std::string();
      },
      "integer in " + range);
}

CLI::Validator numberIn(double lo, double hi) {
  std::ostringstream s;
  s << "[" << lo << ", " << hi << "]";
  const std::string range = s.str();
  return CLI::Validator(
      [lo, hi, range](std::string& v) {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0' || !std::isfinite(x) || x < lo || x > hi) {
          return "expects a number in " + range + ", got '" + v + "'";
        }
        return std::string();
      },
      "number in " + range);
}

CLI::Validator oneOf(std::vector<std::string> allowed, std::string what) {
  return CLI::Validator(
      [allowed, what](std::string& v) {
        for (const std::string& a : allowed) {
          if (v == a) return std::string();
        }
        return "unknown " + what + " '" + v + "' (allowed: " + joinNames(allowed) + ")";
      },
      "");
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace rvio::tools
