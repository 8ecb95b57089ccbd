// CLI11 checks with the project's wording of a bad value, which CLI11 prefixes with the option:
//   --png-compression: expects an integer in [0, 12], got '13'
// (CLI11's own Range says "Value 13 not in range 0 to 12" and prints doubles as 1000.000000.)
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace rvio::tools {

/// A whole number in [lo, hi]; the help shows "integer in [lo, hi]".
CLI::Validator integerIn(long long lo, long long hi);
/// A finite number in [lo, hi]; the help shows "number in [lo, hi]".
CLI::Validator numberIn(double lo, double hi);
/// One of `allowed`; a bad value reads "unknown <what> 'x' (allowed: a, b, c)".
CLI::Validator oneOf(std::vector<std::string> allowed, std::string what);

/// "a, b, c"
std::string joinNames(const std::vector<std::string>& names);

}  // namespace rvio::tools
