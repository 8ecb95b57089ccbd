// A small, strict command-line parser: every option is declared, an unknown one is an error.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rvio::tools {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ArgParser {
 public:
  ArgParser(std::string program, std::string summary);

  /// A flag without a value, e.g. --preview.
  ArgParser& flag(const std::string& name, const std::string& help);
  /// An option with a value, e.g. --out DIR.
  ArgParser& option(const std::string& name, const std::string& metavar, const std::string& help,
                    std::optional<std::string> default_value = std::nullopt);
  /// Positional arguments: `count` of them (-1: any number >= min_count).
  ArgParser& positional(const std::string& metavar, const std::string& help, int count = 1,
                        int min_count = 1);

  /// Parses; throws UsageError on unknown options, missing values or wrong positional counts.
  /// Returns false if --help was asked (help already printed to stdout).
  bool parse(const std::vector<std::string>& args);

  std::string help() const;
  bool has(const std::string& name) const;
  std::string get(const std::string& name) const;  ///< value or default; throws if neither
  std::optional<std::string> getOptional(const std::string& name) const;
  /// Integer value with range check; throws UsageError naming the option.
  long long getInt(const std::string& name, long long lo, long long hi) const;
  double getDouble(const std::string& name, double lo, double hi) const;
  const std::vector<std::string>& positionals() const { return positionals_; }

 private:
  struct Opt {
    std::string metavar, help;
    bool takes_value = false;
    std::optional<std::string> default_value;
  };
  std::string program_, summary_;
  std::vector<std::string> order_;
  std::map<std::string, Opt> opts_;
  std::string pos_metavar_, pos_help_;
  int pos_count_ = 0, pos_min_ = 0;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positionals_;
};

}  // namespace rvio::tools
