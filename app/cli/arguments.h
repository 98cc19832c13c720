#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace acrl::cli {

/// A command line that does not fit the command's options; exits with code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Exit codes shared by every subcommand.
enum ExitCode { kExitOk = 0, kExitFailure = 1, kExitUsage = 2 };

/// One --option of a subcommand.
struct OptionSpec {
  std::string name;       ///< without the leading dashes
  std::string valueName;  ///< empty for a flag
  std::string help;
  bool repeatable = false;
};

/// The parsed command line of one subcommand.
class Arguments {
 public:
  bool has(const std::string& name) const { return m_values.count(name) > 0; }
  /// The option's value, or `fallback` if it was not given.
  std::string value(const std::string& name, const std::string& fallback = {}) const;
  /// Every value of a repeatable option, in order.
  std::vector<std::string> values(const std::string& name) const;
  const std::vector<std::string>& positional() const { return m_positional; }

  /// Integer option within [lo, hi]; throws UsageError naming the option.
  long long integer(const std::string& name, long long fallback, long long lo, long long hi) const;
  /// Number option within [lo, hi]; `fallback` if absent. "nan", "inf" and every other
  /// non-finite value are refused alike (a NaN compares false with both bounds, so a range
  /// check alone lets it through). Throws UsageError naming the option, its value escaped.
  double number(const std::string& name, double fallback, double lo, double hi) const;

 private:
  friend class ArgumentParser;
  std::map<std::string, std::vector<std::string>> m_values;
  std::vector<std::string> m_positional;
};

/// Parses "--name value", "--name=value" and "--flag" forms. Throws UsageError for an unknown
/// option, a missing value or a repeated one-off option.
class ArgumentParser {
 public:
  ArgumentParser(std::string usage, std::string description);
  ArgumentParser& option(OptionSpec spec);

  Arguments parse(const std::vector<std::string>& args, bool allowPositional) const;
  std::string help() const;
  /// The options in help()'s order, --help first.
  const std::vector<OptionSpec>& options() const { return m_options; }

 private:
  std::string m_usage;
  std::string m_description;
  std::vector<OptionSpec> m_options;
};

}  // namespace acrl::cli
