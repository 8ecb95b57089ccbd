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

/// Builds the document from nlohmann's SAX events, refusing a duplicate key and a nesting deeper
/// than kMaxJsonDepth as it goes. Its own builder rather than nlohmann's: ordered_json looks each
/// new key up among the keys before it, quadratic in the keys of an object (100 000 keys: a
/// minute); the keys seen are kept here in a set, and each member is appended.
class Builder : public nlohmann::json_sax<Json> {
 public:
  Builder(const std::string& text, const std::string& source) : text_(text), source_(source) {}

  Json take() { return std::move(root_); }

  bool null() override { return put(Json(nullptr)); }
  bool boolean(bool value) override { return put(Json(value)); }
  bool number_integer(number_integer_t value) override { return put(Json(value)); }
  bool number_unsigned(number_unsigned_t value) override { return put(Json(value)); }
  bool number_float(number_float_t value, const string_t&) override { return put(Json(value)); }
  bool string(string_t& value) override { return put(Json(std::move(value))); }
  bool binary(binary_t& value) override { return put(Json::binary(std::move(value))); }
  bool start_object(std::size_t) override { return open(Json::object()); }
  bool start_array(std::size_t) override { return open(Json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& key) override {
    Level& level = open_.back();
    level.key = key;
    if (!level.keys.insert(key).second) {
      throw JsonError(source_ + ": duplicate key '" + place() + "'");
    }
    return true;
  }

  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    if (const auto* syntax = dynamic_cast<const Json::parse_error*>(&e)) {
      throw JsonError(source_ + ":" + lineColumn(text_, syntax->byte) + ": " + message(e.what()));
    }
    throw JsonError(source_ + ": " + message(e.what()));  // number overflow ("1e999")
  }

 private:
  /// An open object or array, to name a key's place ("configurations.rio.status").
  struct Level {
    Json* value = nullptr;
    std::set<std::string> keys;
    std::string key;   // object: the current member
    size_t index = 0;  // array: the elements so far, the current one included
  };

  std::string place() const {
    std::string out;
    for (const Level& l : open_) {
      if (l.value->is_object()) {
        out += (out.empty() ? "" : ".") + l.key;
      } else {
        out += "[" + std::to_string(l.index - 1) + "]";  // the element being read
      }
    }
    return out;
  }

  // Adds a value to the open object or array (or as the document) and returns where it is. A
  // pointer stays valid while it is open: only the innermost open value grows.
  Json* add(Json value) {
    if (open_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Level& level = open_.back();
    if (level.value->is_object()) {
      auto& members = static_cast<std::vector<std::pair<const std::string, Json>>&>(
          level.value->get_ref<Json::object_t&>());
      members.emplace_back(level.key, std::move(value));
      return &members.back().second;
    }
    ++level.index;
    auto& items = level.value->get_ref<Json::array_t&>();
    items.push_back(std::move(value));
    return &items.back();
  }

  bool put(Json value) {
    add(std::move(value));
    return true;
  }

  bool open(Json value) {
    if (open_.size() >= static_cast<size_t>(kMaxJsonDepth)) {
      throw JsonError(source_ + ": nesting deeper than " + std::to_string(kMaxJsonDepth) +
                      " levels");
    }
    Json* at = add(std::move(value));
    open_.push_back(Level{at, {}, {}, 0});
    return true;
  }

  bool close() {
    open_.pop_back();
    return true;
  }

  const std::string& text_;
  const std::string& source_;
  Json root_;
  std::vector<Level> open_;
};

}  // namespace

Json parseJson(const std::string& text, const std::string& source) {
  Builder builder(text, source);
  Json::sax_parse(text, &builder);
  return builder.take();
}

}  // namespace rvio::eval
