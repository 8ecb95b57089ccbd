// The project's JSON files (metrics.json, manifest.json) are nlohmann::ordered_json documents, so
// keys stay in the order they were written. Two thin layers over the library:
//  - dumpJson writes nlohmann's indented layout, except that a floating-point number is written
//    in std::to_chars' shortest round-trip form ("0", "14", "0.744", "1e-05"), the form these files
//    have always had (nlohmann's own writer gives "0.0", "14.0"); a non-finite number is null.
//  - parseJson is nlohmann's strict RFC 8259 parser (no comments, no trailing commas, UTF-8 only)
//    with errors that name the file ("metrics.json:3:7: ...") and two more refusals: a duplicate
//    key (nlohmann keeps the last one silently) and nesting deeper than kMaxJsonDepth (refused
//    while parsing, before anything recursive could run out of stack).
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace rvio::eval {

class JsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Objects and arrays nested deeper than this are refused.
inline constexpr int kMaxJsonDepth = 200;

/// Indented by 2 spaces, no trailing newline.
std::string dumpJson(const nlohmann::ordered_json& json);

/// Parses a whole document; throws JsonError "source:line:col: what" for a syntax error, and
/// "source: what" for a number out of range, too deep a nesting or a duplicate key (named by its
/// place: "duplicate key 'configurations.rio'").
nlohmann::ordered_json parseJson(const std::string& text, const std::string& source);

/// "null", "a boolean", "a number", "a string", "an array", "an object" (for error messages).
std::string jsonTypeName(const nlohmann::ordered_json& json);

}  // namespace rvio::eval
