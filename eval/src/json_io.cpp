#include "rvio/eval/json_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <vector>

namespace rvio::eval {

using Json = nlohmann::ordered_json;

std::string jsonTypeName(const Json& json) {
  switch (json.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "a number";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::object:
      return "an object";
    default:
      return json.type_name();
  }
}

// ---- writer ----

namespace {

void newline(std::string& out, int level) {
  out += '\n';
  out.append(static_cast<size_t>(2 * level), ' ');
}

// nlohmann's layout for dump(2), with floating-point numbers as std::to_chars writes them.
void dumpTo(std::string& out, const Json& j, int level) {
  switch (j.type()) {
    case Json::value_t::number_float: {
      const double x = j.get<double>();
      if (!std::isfinite(x)) {
        out += "null";
        return;
      }
      char buf[64];
      const auto r = std::to_chars(buf, buf + sizeof buf, x);  // shortest exact round trip
      out.append(buf, r.ptr);
      return;
    }
    case Json::value_t::array: {
      if (j.empty()) {
        out += "[]";
        return;
      }
      out += '[';
      bool first = true;
      for (const Json& item : j) {
        if (!first) out += ',';
        first = false;
        newline(out, level + 1);
        dumpTo(out, item, level + 1);
      }
      newline(out, level);
      out += ']';
      return;
    }
    case Json::value_t::object: {
      if (j.empty()) {
        out += "{}";
        return;
      }
      out += '{';
      bool first = true;
      for (const auto& [key, value] : j.items()) {
        if (!first) out += ',';
        first = false;
        newline(out, level + 1);
        dumpTo(out, Json(key), level + 1);
        out += ": ";
        dumpTo(out, value, level + 1);
      }
      newline(out, level);
      out += '}';
      return;
    }
    default:  // null, boolean, integer, string: nlohmann's own form (invalid UTF-8 as U+FFFD)
      out += j.dump(-1, ' ', false, Json::error_handler_t::replace);
  }
}

}  // namespace

std::string dumpJson(const Json& json) {
  std::string out;
  dumpTo(out, json, 0);
  return out;
}

// ---- reader ----

namespace {

/// An open object or array while parsing, to name a key's place ("configurations.rio.status").
struct Level {
  bool object = false;
  std::set<std::string> keys;
  std::string key;   // object: the current member
  size_t index = 0;  // array: the current element
};

std::string placeOf(const std::vector<Level>& open) {
  std::string out;
  for (const Level& l : open) {
    if (l.object) {
      out += (out.empty() ? "" : ".") + l.key;
    } else {
      out += "[" + std::to_string(l.index) + "]";
    }
  }
  return out;
}

/// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 3,
/// column 7: " prefix.
std::string message(std::string what) {
  if (what.rfind("[json.exception.", 0) == 0) {
    const size_t end = what.find("] ");
    if (end != std::string::npos) what.erase(0, end + 2);
  }
  if (what.rfind("parse error", 0) == 0) {
    const size_t end = what.find(": ");
    if (end != std::string::npos) what.erase(0, end + 2);
  }
  return what;
}

/// "line:col" (1-based) of byte `byte` (1-based, as nlohmann's parse_error::byte counts; one
/// past the end for an unexpected end of input). nlohmann's own column is 0 when the parser has
/// looked ahead to a newline, so the position is counted here.
std::string lineColumn(const std::string& text, size_t byte) {
  const size_t at = std::min(byte > 0 ? byte - 1 : 0, text.size());
  size_t line = 1, line_start = 0;
  for (size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return std::to_string(line) + ":" + std::to_string(at - line_start + 1);
}

}  // namespace

Json parseJson(const std::string& text, const std::string& source) {
  std::vector<Level> open;
  const auto element_done = [&] {
    if (!open.empty() && !open.back().object) ++open.back().index;
  };
  const Json::parser_callback_t check = [&](int depth, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        if (depth >= kMaxJsonDepth) {
          throw JsonError(source + ": nesting deeper than " + std::to_string(kMaxJsonDepth) +
                          " levels");
        }
        open.push_back(Level{event == Json::parse_event_t::object_start, {}, {}, 0});
        break;
      case Json::parse_event_t::key: {
        Level& level = open.back();
        level.key = parsed.get<std::string>();
        if (!level.keys.insert(level.key).second) {
          throw JsonError(source + ": duplicate key '" + placeOf(open) + "'");
        }
        break;
      }
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        open.pop_back();
        element_done();
        break;
      case Json::parse_event_t::value:
        element_done();
        break;
    }
    return true;
  };
  try {
    return Json::parse(text, check);
  } catch (const Json::parse_error& e) {  // syntax errors
    throw JsonError(source + ":" + lineColumn(text, e.byte) + ": " + message(e.what()));
  } catch (const Json::exception& e) {  // number overflow ("1e999")
    throw JsonError(source + ": " + message(e.what()));
  }
}

}  // namespace rvio::eval
