// A small JSON value with an exact writer and a strict reader (RFC 8259), for metrics.json.
// Objects keep their keys in insertion order so written files read in a stable, sensible order.
// Numbers are doubles written in the shortest form that reads back bit-exactly; a non-finite
// number is written as null (JSON has no NaN).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rvio::eval {

class JsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Json {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  using Members = std::vector<std::pair<std::string, Json>>;

  Json() = default;  ///< null
  Json(std::nullptr_t) {}
  Json(bool b) : type_(Type::kBool), bool_(b) {}
  Json(double x) : type_(Type::kNumber), number_(x) {}
  Json(int x) : type_(Type::kNumber), number_(x) {}
  Json(long long x) : type_(Type::kNumber), number_(static_cast<double>(x)) {}
  Json(unsigned long x) : type_(Type::kNumber), number_(static_cast<double>(x)) {}
  Json(const char* s) : type_(Type::kString), string_(s) {}
  Json(std::string s) : type_(Type::kString), string_(std::move(s)) {}

  static Json array() {
    Json j;
    j.type_ = Type::kArray;
    return j;
  }
  static Json object() {
    Json j;
    j.type_ = Type::kObject;
    return j;
  }

  Type type() const { return type_; }
  bool isNull() const { return type_ == Type::kNull; }

  // Typed access; throws JsonError naming the expected type.
  bool asBool() const;
  double asNumber() const;
  const std::string& asString() const;
  const std::vector<Json>& items() const;
  const Members& members() const;

  /// Appends to an array.
  Json& push(Json value);
  /// Sets an object member (replacing an existing key in place).
  Json& set(const std::string& key, Json value);
  /// The member, or nullptr if absent (throws if this is not an object).
  const Json* find(const std::string& key) const;

  /// Pretty-printed with `indent` spaces per level (0: one line).
  std::string dump(int indent = 2) const;

  /// Parses a whole document; throws JsonError "source:line:col: what".
  static Json parse(const std::string& text, const std::string& source = "<json>");

  friend bool operator==(const Json& a, const Json& b);

 private:
  void dumpTo(std::string& out, int indent, int level) const;

  Type type_ = Type::kNull;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<Json> items_;
  Members members_;
};

const char* jsonTypeName(Json::Type type);

}  // namespace rvio::eval
