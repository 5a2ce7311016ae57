#pragma once
// The command-line parser of recto-cli: long options with values (--book B, --book=B),
// boolean flags, positionals; unknown options are bad input.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "recto/core/result.h"

namespace recto::cli {

/// One option a command accepts.
struct OptionSpec {
  std::string name;   // without the dashes
  bool takesValue = true;
  std::string help;   // one line for --help; "VALUE: text" puts VALUE in the synopsis
};

class Args {
 public:
  /// Parses `tokens` against `options` (plus --json and --help, always accepted).
  static Result<Args> parse(const std::vector<std::string>& tokens, const std::vector<OptionSpec>& options);

  [[nodiscard]] bool has(const std::string& name) const { return values_.count(name) != 0 || flags_.count(name) != 0; }
  [[nodiscard]] std::optional<std::string> value(const std::string& name) const;
  [[nodiscard]] bool flag(const std::string& name) const { return flags_.count(name) != 0; }
  [[nodiscard]] const std::vector<std::string>& positionals() const { return positionals_; }
  /// The value of a required option, or BadInput naming it.
  [[nodiscard]] Result<std::string> required(const std::string& name) const;
  /// An integer option within [min, max], or BadInput.
  [[nodiscard]] Result<std::optional<int>> integer(const std::string& name, int min, int max) const;
  /// A finite positive number option, `fallback` when absent, or BadInput.
  [[nodiscard]] Result<double> positive(const std::string& name, double fallback) const;

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positionals_;
};

}  // namespace recto::cli
