#include "args.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace rvio::tools {

ArgParser::ArgParser(std::string program, std::string summary)
    : program_(std::move(program)), summary_(std::move(summary)) {}

ArgParser& ArgParser::flag(const std::string& name, const std::string& help) {
  order_.push_back(name);
  opts_[name] = Opt{"", help, false, std::nullopt};
  return *this;
}

ArgParser& ArgParser::option(const std::string& name, const std::string& metavar,
                             const std::string& help, std::optional<std::string> default_value) {
  order_.push_back(name);
  opts_[name] = Opt{metavar, help, true, std::move(default_value)};
  return *this;
}

ArgParser& ArgParser::positional(const std::string& metavar, const std::string& help, int count,
                                 int min_count) {
  pos_metavar_ = metavar;
  pos_help_ = help;
  pos_count_ = count;
  pos_min_ = count < 0 ? min_count : count;
  return *this;
}

bool ArgParser::parse(const std::vector<std::string>& args) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::cout << help();
      return false;
    }
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      std::string name = a.substr(2), value;
      const size_t eq = name.find('=');
      bool has_inline = false;
      if (eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        has_inline = true;
      }
      const auto it = opts_.find(name);
      if (it == opts_.end()) throw UsageError("unknown option --" + name);
      if (it->second.takes_value) {
        if (!has_inline) {
          if (i + 1 >= args.size()) throw UsageError("option --" + name + " needs a value " +
                                                     it->second.metavar);
          value = args[++i];
        }
        values_[name] = value;
      } else {
        if (has_inline) throw UsageError("option --" + name + " takes no value");
        values_[name] = "1";
      }
    } else {
      positionals_.push_back(a);
    }
  }
  const int n = static_cast<int>(positionals_.size());
  if (pos_count_ >= 0 && n != pos_count_) {
    throw UsageError("expected " + std::to_string(pos_count_) + " " + pos_metavar_ +
                     " argument(s), got " + std::to_string(n));
  }
  if (pos_count_ < 0 && n < pos_min_) {
    throw UsageError("expected at least " + std::to_string(pos_min_) + " " + pos_metavar_ +
                     " argument(s), got " + std::to_string(n));
  }
  return true;
}

std::string ArgParser::help() const {
  std::ostringstream s;
  s << "usage: " << program_;
  for (const auto& name : order_) {
    const Opt& o = opts_.at(name);
    s << " [--" << name << (o.takes_value ? " " + o.metavar : "") << "]";
  }
  if (pos_count_ != 0) s << " " << pos_metavar_ << (pos_count_ < 0 ? "..." : "");
  s << "\n\n" << summary_ << "\n";
  if (pos_count_ != 0) s << "\n  " << pos_metavar_ << "\n      " << pos_help_ << "\n";
  if (!order_.empty()) s << "\noptions:\n";
  for (const auto& name : order_) {
    const Opt& o = opts_.at(name);
    s << "  --" << name << (o.takes_value ? " " + o.metavar : "") << "\n      " << o.help;
    if (o.default_value) s << " (default: " << *o.default_value << ")";
    s << "\n";
  }
  s << "  --help\n      show this help\n";
  return s.str();
}

bool ArgParser::has(const std::string& name) const { return values_.count(name) > 0; }

std::optional<std::string> ArgParser::getOptional(const std::string& name) const {
  const auto it = values_.find(name);
  if (it != values_.end()) return it->second;
  const auto o = opts_.find(name);
  if (o != opts_.end() && o->second.default_value) return o->second.default_value;
  return std::nullopt;
}

std::string ArgParser::get(const std::string& name) const {
  const auto v = getOptional(name);
  if (!v) throw UsageError("option --" + name + " is required");
  return *v;
}

long long ArgParser::getInt(const std::string& name, long long lo, long long hi) const {
  const std::string v = get(name);
  errno = 0;
  char* end = nullptr;
  const long long x = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno != 0 || x < lo || x > hi) {
    throw UsageError("option --" + name + " expects an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got '" + v + "'");
  }
  return x;
}

double ArgParser::getDouble(const std::string& name, double lo, double hi) const {
  const std::string v = get(name);
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(x) || x < lo || x > hi) {
    std::ostringstream s;
    s << "option --" << name << " expects a number in [" << lo << ", " << hi << "], got '" << v
      << "'";
    throw UsageError(s.str());
  }
  return x;
}

}  // namespace rvio::tools
