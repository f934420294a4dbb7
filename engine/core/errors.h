// Error types shared by the engine. Every error a user can cause says where it came from.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace ohprl {

/// A position in a configuration source. Lines and columns are 1-based, as editors show them;
/// line 0 means "not from a file" (a command-line override, a default).
struct SourceMark {
  std::string file;
  int line = 0;
  int column = 0;

  [[nodiscard]] std::string to_string() const;
};

/// A configuration mistake: bad pipeline file, unknown key, wrong type, cyclic schedule.
/// The CLI maps it to exit code 2.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(SourceMark mark, std::string key, std::string message);

  [[nodiscard]] const SourceMark& mark() const noexcept { return mark_; }
  [[nodiscard]] const std::string& key() const noexcept { return key_; }
  [[nodiscard]] const std::string& message() const noexcept { return message_; }

 private:
  SourceMark mark_;
  std::string key_;
  std::string message_;
};

/// A system touched data outside its declaration.
class AccessError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// A command used wrongly: a missing or malformed flag, a file that is not there. Exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A failure while running (a system threw, a file could not be written). Exit code 1.
class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ohprl
