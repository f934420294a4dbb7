// Typed parameters. A system's parameters are a plain struct with in-code defaults and one visit()
// that names each field once (Drake's Serialize pattern); the same visit() reads a pipeline file
// strictly, writes the resolved pipeline, and describes the schema for `ohprl systems`.
//
//   struct Params {
//     double kp = 4.0;
//     std::string mode = "trajectory";
//     template <class V> void visit(V& v) {
//       v("kp", kp, Spec("proportional gain, 1/s^2").min(0));
//       v("mode", mode, Spec("target").one_of({"trajectory", "safe_region"}));
//     }
//   };
//
// Field types: bool, integers, float, double, std::string, std::vector of those (but not
// std::vector<bool>), a nested struct with its own visit(), and std::vector of such structs.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/core/errors.h"
#include "engine/pipeline/config_node.h"
#include "engine/pipeline/param_spec.h"
#include "engine/pipeline/scalar_format.h"

namespace YAML {
class Emitter;
}

namespace ohprl {

/// A struct with no parameters.
struct NoParams {
  template <class V>
  void visit(V& /*visitor*/) {}
};

namespace param_detail {

template <class T>
struct is_vector : std::false_type {};
template <class T, class A>
struct is_vector<std::vector<T, A>> : std::true_type {};

struct ProbeVisitor {
  template <class T>
  void operator()(const char*, T&, const Spec&) {}
};
template <class T, class = void>
struct has_visit : std::false_type {};
template <class T>
struct has_visit<T, std::void_t<decltype(std::declval<T&>().visit(std::declval<ProbeVisitor&>()))>>
    : std::true_type {};

template <class T>
constexpr bool is_scalar_v = std::is_same_v<T, bool> || std::is_integral_v<T> ||
                             std::is_floating_point_v<T> || std::is_same_v<T, std::string>;

template <class T>
const char* type_name() {
  if constexpr (std::is_same_v<T, bool>) {
    return "bool";
  } else if constexpr (std::is_integral_v<T>) {
    return std::is_signed_v<T> ? "integer" : "unsigned integer";
  } else if constexpr (std::is_floating_point_v<T>) {
    return "number";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return "string";
  } else {
    return "map";
  }
}

// Strict scalar conversions; each throws ConfigError at the node, naming `key`.
bool read_bool(const ConfigNode& node, const std::string& key);
std::int64_t read_signed(const ConfigNode& node, const std::string& key, std::int64_t lo,
                         std::int64_t hi);
std::uint64_t read_unsigned(const ConfigNode& node, const std::string& key, std::uint64_t hi);
double read_double(const ConfigNode& node, const std::string& key);
std::string read_string(const ConfigNode& node, const std::string& key);
[[noreturn]] void fail_kind(const ConfigNode& node, const std::string& key, const char* wanted);

}  // namespace param_detail

/// "unknown key 'kpp'; did you mean 'kp'? (known: kd, kp)"
[[nodiscard]] std::string unknown_name_message(const char* what, const std::string& wrong,
                                               const std::vector<std::string>& known);

/// Reads a parameter struct from a map node: every key must be a known field, every required
/// field must be present, every value must have the right type and satisfy its Spec.
class ParamReader {
 public:
  /// `map` may be null (no parameters given). `path` prefixes keys in errors ("systems[x].params");
  /// `owner` is where a missing required key is reported.
  ParamReader(const ConfigNode* map, std::string path, SourceMark owner);

  template <class T>
  void operator()(const char* name, T& value, const Spec& spec) {
    known_.emplace_back(name);
    const std::string key = path_.empty() ? std::string(name) : path_ + "." + name;
    const ConfigNode* node = map_ ? map_->find(name) : nullptr;
    if (node == nullptr) {
      if (spec.is_required()) {
        throw ConfigError(owner_, key,
                          "missing required key '" + std::string(name) + "'" +
                              (spec.doc().empty() ? "" : " (" + spec.doc() + ")"));
      }
      return;
    }
    read(*node, key, value, spec);
  }

  /// Throws for the first key no field claimed, suggesting the nearest known name.
  void finish() const;

  template <class T>
  static void read(const ConfigNode& node, const std::string& key, T& out, const Spec& spec) {
    using param_detail::fail_kind;
    if constexpr (std::is_same_v<T, bool>) {
      out = param_detail::read_bool(node, key);
    } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
      out = static_cast<T>(param_detail::read_signed(node, key, std::numeric_limits<T>::min(),
                                                     std::numeric_limits<T>::max()));
      check_number(node, key, static_cast<double>(out), spec);
    } else if constexpr (std::is_integral_v<T>) {
      out = static_cast<T>(param_detail::read_unsigned(node, key, std::numeric_limits<T>::max()));
      check_number(node, key, static_cast<double>(out), spec);
    } else if constexpr (std::is_floating_point_v<T>) {
      out = static_cast<T>(param_detail::read_double(node, key));
      check_number(node, key, static_cast<double>(out), spec);
    } else if constexpr (std::is_same_v<T, std::string>) {
      out = param_detail::read_string(node, key);
      if (auto why = spec.violation(out)) throw ConfigError(node.mark(), key, *why);
    } else if constexpr (param_detail::is_vector<T>::value) {
      static_assert(!std::is_same_v<typename T::value_type, bool>,
                    "std::vector<bool> is not a parameter type; use std::vector<int>");
      if (!node.is_sequence()) fail_kind(node, key, "a list");
      const auto& items = node.items();
      if (spec.fixed_length() && items.size() != *spec.fixed_length()) {
        throw ConfigError(node.mark(), key,
                          "expected a list of " + std::to_string(*spec.fixed_length()) +
                              " elements, got " + std::to_string(items.size()));
      }
      T values(items.size());
      for (std::size_t i = 0; i < items.size(); ++i) {
        read(items[i], key + "[" + std::to_string(i) + "]", values[i], spec);
      }
      out = std::move(values);
    } else {
      static_assert(param_detail::has_visit<T>::value, "unsupported parameter type");
      if (!node.is_map()) fail_kind(node, key, "a map");
      ParamReader nested(&node, key, node.mark());
      out.visit(nested);
      nested.finish();
    }
  }

 private:
  static void check_number(const ConfigNode& node, const std::string& key, double value,
                           const Spec& spec) {
    if (auto why = spec.violation(value)) throw ConfigError(node.mark(), key, *why);
  }

  const ConfigNode* map_;
  std::string path_;
  SourceMark owner_;
  std::vector<std::string> known_;
};

/// Writes every field, defaults included, as YAML.
class ParamWriter {
 public:
  explicit ParamWriter(YAML::Emitter& out) : out_(out) {}

  template <class T>
  void operator()(const char* name, T& value, const Spec& /*spec*/) {
    key(name);
    write(value);
  }

 private:
  void key(const char* name);
  void scalar(const std::string& text, bool is_string);
  void begin_map();
  void end_map();
  void begin_list(bool flow);
  void end_list();

  template <class T>
  void write(T& value) {
    if constexpr (std::is_same_v<T, bool>) {
      scalar(value ? "true" : "false", false);
    } else if constexpr (std::is_integral_v<T>) {
      scalar(std::to_string(value), false);
    } else if constexpr (std::is_floating_point_v<T>) {
      scalar(format_double(static_cast<double>(value)), false);
    } else if constexpr (std::is_same_v<T, std::string>) {
      scalar(value, true);
    } else if constexpr (param_detail::is_vector<T>::value) {
      begin_list(param_detail::is_scalar_v<typename T::value_type>);
      for (auto& item : value) write(item);
      end_list();
    } else {
      begin_map();
      value.visit(*this);
      end_map();
    }
  }

  YAML::Emitter& out_;
};

/// One row of a parameter schema.
struct ParamInfo {
  std::string name;  // dotted for nested fields: "limits.max_step"
  std::string type;
  std::string default_value;
  std::string doc;
  std::string constraints;
  bool required = false;
};

/// Collects the schema of a parameter struct (from its defaults).
class ParamSchema {
 public:
  template <class T>
  void operator()(const char* name, T& value, const Spec& spec) {
    const std::string full = prefix_ + name;
    ParamInfo info{full,       type_of<T>(),       default_text(value),
                   spec.doc(), spec.constraints(), spec.is_required()};
    rows_.push_back(std::move(info));
    if constexpr (param_detail::has_visit<T>::value) {
      ParamSchema nested;
      nested.prefix_ = full + ".";
      value.visit(nested);
      for (ParamInfo& row : nested.rows_) rows_.push_back(std::move(row));
    }
  }

  [[nodiscard]] const std::vector<ParamInfo>& rows() const noexcept { return rows_; }

 private:
  template <class T>
  static std::string type_of() {
    if constexpr (param_detail::is_vector<T>::value) {
      return std::string("list of ") + type_of<typename T::value_type>();
    } else {
      return param_detail::type_name<T>();
    }
  }
  template <class T>
  static std::string default_text(T& value) {
    if constexpr (std::is_same_v<T, bool>) {
      return value ? "true" : "false";
    } else if constexpr (std::is_integral_v<T>) {
      return std::to_string(value);
    } else if constexpr (std::is_floating_point_v<T>) {
      return format_double(static_cast<double>(value));
    } else if constexpr (std::is_same_v<T, std::string>) {
      return "\"" + value + "\"";
    } else if constexpr (param_detail::is_vector<T>::value) {
      if constexpr (param_detail::is_scalar_v<typename T::value_type>) {
        std::string out = "[";
        for (std::size_t i = 0; i < value.size(); ++i) {
          out += (i ? ", " : "") + default_text(value[i]);
        }
        return out + "]";
      } else {
        return std::to_string(value.size()) + " entries";
      }
    } else {
      return "";
    }
  }

  std::string prefix_;
  std::vector<ParamInfo> rows_;
};

}  // namespace ohprl
