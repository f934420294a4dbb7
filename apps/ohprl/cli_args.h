// Flags and positional arguments of one subcommand, parsed strictly: an unknown flag, a missing
// value or a missing positional argument is a UsageError (exit code 2).
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/errors.h"

namespace ohprl::cli {

using ohprl::UsageError;

struct FlagSpec {
  std::string name;        // without the dashes
  std::string value_name;  // empty for a switch
  std::string help;
  bool repeatable = false;
};

struct CommandSpec {
  std::string name;
  std::string summary;
  std::vector<std::string> positionals;  // required, in order ("PIPELINE")
  std::vector<std::string> optional_positionals;
  std::vector<FlagSpec> flags;
  std::string details;  // extra paragraphs for --help

  [[nodiscard]] std::string usage() const;
  [[nodiscard]] std::string help() const;
};

class Args {
 public:
  /// Parses argv after the subcommand name. `--help` sets help_requested() and skips checks.
  Args(const CommandSpec& spec, const std::vector<std::string>& argv);

  [[nodiscard]] bool help_requested() const noexcept { return help_; }
  [[nodiscard]] const std::string& positional(std::size_t i) const { return positionals_.at(i); }
  [[nodiscard]] std::size_t positional_count() const noexcept { return positionals_.size(); }
  [[nodiscard]] bool has(const std::string& flag) const;
  [[nodiscard]] std::optional<std::string> value(const std::string& flag) const;
  [[nodiscard]] std::vector<std::string> values(const std::string& flag) const;
  /// A flag's value as an integer >= lo, or nothing when absent; UsageError when malformed.
  [[nodiscard]] std::optional<long long> integer(const std::string& flag, long long lo) const;
  /// A flag's value as a number in [lo, hi], or nothing when absent; UsageError otherwise.
  [[nodiscard]] std::optional<double> number(const std::string& flag, double lo, double hi) const;
  /// A flag's comma-separated integers, each in [lo, hi] ("64,64"), or nothing when absent.
  [[nodiscard]] std::optional<std::vector<std::int64_t>> integers(const std::string& flag,
                                                                  std::int64_t lo,
                                                                  std::int64_t hi) const;

 private:
  bool help_ = false;
  std::vector<std::string> positionals_;
  std::vector<std::pair<std::string, std::string>> flags_;
};

}  // namespace ohprl::cli
