// A YAML document as a tree that remembers, for every node and every map key, the file, line and
// column it came from. Include merging keeps those marks, so an error in a merged pipeline still
// points at the line the user wrote. (yaml-cpp's own marks carry no file name.)
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/errors.h"

namespace ohprl {

class ConfigNode {
 public:
  enum class Kind { null, scalar, sequence, map };

  struct Entry;

  ConfigNode() = default;
  static ConfigNode make_scalar(std::string value, SourceMark mark, bool quoted = false);
  static ConfigNode make_null(SourceMark mark);
  static ConfigNode make_map(SourceMark mark);
  static ConfigNode make_sequence(SourceMark mark);

  /// Parses a file; syntax errors, duplicate keys and non-scalar keys are ConfigErrors.
  static ConfigNode parse_file(const std::string& path);
  /// Parses text; `source_name` stands in for the file name in marks.
  static ConfigNode parse_string(const std::string& text, const std::string& source_name);

  [[nodiscard]] Kind kind() const noexcept { return kind_; }
  [[nodiscard]] bool is_null() const noexcept { return kind_ == Kind::null; }
  [[nodiscard]] bool is_scalar() const noexcept { return kind_ == Kind::scalar; }
  [[nodiscard]] bool is_sequence() const noexcept { return kind_ == Kind::sequence; }
  [[nodiscard]] bool is_map() const noexcept { return kind_ == Kind::map; }
  [[nodiscard]] const SourceMark& mark() const noexcept { return mark_; }

  /// Scalar text, and whether it was quoted in the source (a quoted "5" is a string).
  [[nodiscard]] const std::string& scalar() const noexcept { return scalar_; }
  [[nodiscard]] bool quoted() const noexcept { return quoted_; }

  [[nodiscard]] const std::vector<ConfigNode>& items() const noexcept { return items_; }
  std::vector<ConfigNode>& items() noexcept { return items_; }
  [[nodiscard]] const std::vector<Entry>& entries() const noexcept { return entries_; }
  std::vector<Entry>& entries() noexcept { return entries_; }

  /// Map lookup; null when absent (or when this is not a map).
  [[nodiscard]] const ConfigNode* find(std::string_view key) const;
  ConfigNode* find(std::string_view key);
  [[nodiscard]] const Entry* find_entry(std::string_view key) const;
  /// Sets or replaces a map entry.
  void set(std::string key, SourceMark key_mark, ConfigNode value);
  /// Gives this node, its keys and everything below the same mark.
  void set_mark(const SourceMark& mark);
  void erase(std::string_view key);

  /// A human name for the kind, for error messages ("a map", "a list", ...).
  [[nodiscard]] const char* kind_name() const noexcept;

 private:
  Kind kind_ = Kind::null;
  SourceMark mark_;
  std::string scalar_;
  bool quoted_ = false;
  std::vector<ConfigNode> items_;
  std::vector<Entry> entries_;
};

struct ConfigNode::Entry {
  std::string key;
  SourceMark key_mark;
  ConfigNode value;
};

/// Deep merge: map keys of `overlay` replace or merge into `base`; anything else replaces,
/// except an empty value, which leaves `base` as it is (a `params:` whose lines are all
/// commented out changes nothing).
void merge_config(ConfigNode& base, const ConfigNode& overlay);

}  // namespace ohprl
