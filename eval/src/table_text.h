// Cell text of the results tables (results_table.cpp, campaign_results.cpp): fixed decimals, CSV
// quoting, markdown rows. Private to eval.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace rvio::eval::table_text {

inline std::string fixed(double x, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

/// The field quoted (RFC 4180) when it holds a comma, a quote or a newline.
inline std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

inline std::string markdownRow(const std::vector<std::string>& cells) {
  std::string row = "|";
  for (const std::string& c : cells) row += " " + c + " |";
  return row + "\n";
}

/// The rule under a markdown header: `left` left-aligned columns, then `numeric` right-aligned.
inline std::string markdownRule(size_t left, size_t numeric) {
  std::string row = "|";
  for (size_t i = 0; i < left; ++i) row += " --- |";
  for (size_t i = 0; i < numeric; ++i) row += " ---: |";
  return row + "\n";
}

}  // namespace rvio::eval::table_text
