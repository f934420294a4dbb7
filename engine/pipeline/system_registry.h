// System types by name. A pipeline file names a type; the registry turns its parameter map into
// a typed Params struct (strictly) and constructs the system. Registration is explicit, through
// functions such as register_builtin_systems(), so nothing depends on static-initialisation order
// or on the linker keeping an unreferenced object file.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/core/system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

/// A system's parameters after loading, kept to write the resolved pipeline.
class ParamSet {
 public:
  virtual ~ParamSet() = default;
  virtual void write(YAML::Emitter& out) const = 0;
  [[nodiscard]] virtual bool empty() const = 0;
};

template <class P>
class TypedParamSet final : public ParamSet {
 public:
  explicit TypedParamSet(P value) : value_(std::move(value)) {}
  void write(YAML::Emitter& out) const override {
    P copy = value_;  // visit() takes fields by non-const reference
    ParamWriter writer(out);
    copy.visit(writer);
  }
  [[nodiscard]] bool empty() const override {
    P copy = value_;
    ParamSchema schema;
    copy.visit(schema);
    return schema.rows().empty();
  }

 private:
  P value_;
};

/// Whether S says its access without an instance (a TypedSystem does).
template <class S, class = void>
struct lists_its_access : std::false_type {};
template <class S>
struct lists_its_access<S, std::void_t<decltype(S::declare_listed(std::declval<Declaration&>()))>>
    : std::true_type {};

struct BuiltSystem {
  std::shared_ptr<const System> system;
  std::shared_ptr<const ParamSet> params;
};

struct SystemTypeInfo {
  std::string type;
  std::string doc;
  Declaration declaration;           // with default parameters (phase, access) for listings
  bool declaration_complete = true;  // false: the defaults make no system; only the listed part
  std::vector<ParamInfo> params;     // schema with defaults
  std::function<BuiltSystem(ParamReader&)> make;
};

class SystemRegistry {
 public:
  /// Registers S, which must have a nested `Params` struct and a constructor taking it.
  /// The constructor may throw std::invalid_argument for a bad combination of values.
  template <class S>
  void add(std::string type, std::string doc) {
    using P = typename S::Params;
    SystemTypeInfo info;
    info.type = type;
    info.doc = std::move(doc);
    P defaults{};
    ParamSchema schema;
    defaults.visit(schema);
    info.params = schema.rows();
    try {
      S(defaults).declare(info.declaration);  // for listings only
    } catch (const std::exception&) {
      // the defaults make no system (a required parameter): what its type lists, at least
      info.declaration = Declaration{};
      info.declaration_complete = false;
      if constexpr (lists_its_access<S>::value) S::declare_listed(info.declaration);
    }
    info.make = [](ParamReader& reader) {
      P params{};
      params.visit(reader);
      reader.finish();
      BuiltSystem built;
      built.system = std::make_shared<const S>(params);
      built.params = std::make_shared<const TypedParamSet<P>>(std::move(params));
      return built;
    };
    add(std::move(info));
  }

  [[nodiscard]] const SystemTypeInfo* find(std::string_view type) const;
  [[nodiscard]] std::vector<std::string> types() const;

  /// Where `method: NAME` finds its learner overlay, NAME.yaml (pipelines/methods).
  void set_methods_directory(std::string directory) { methods_directory_ = std::move(directory); }
  [[nodiscard]] const std::string& methods_directory() const noexcept { return methods_directory_; }
  /// The methods there, by name, each with its file's description.
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> methods() const;

  /// Where `operator: NAME` finds its operator profile, NAME.yaml (pipelines/operators).
  void set_operators_directory(std::string directory) {
    operators_directory_ = std::move(directory);
  }
  [[nodiscard]] const std::string& operators_directory() const noexcept {
    return operators_directory_;
  }
  /// The operator profiles there, by name, each with its file's description.
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> operators() const;

  /// A task a pipeline's `task:` may name (systems/tasks/task.h registers them), with a line.
  void add_task(std::string name, std::string doc) { tasks_[std::move(name)] = std::move(doc); }
  [[nodiscard]] const std::map<std::string, std::string, std::less<>>& tasks() const noexcept {
    return tasks_;
  }

 private:
  void add(SystemTypeInfo info);
  std::map<std::string, SystemTypeInfo, std::less<>> types_;
  std::map<std::string, std::string, std::less<>> tasks_;
  std::string methods_directory_;
  std::string operators_directory_;
};

}  // namespace ohprl
