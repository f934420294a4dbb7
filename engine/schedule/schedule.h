// The schedule: systems in execution order plus the dependency graph derived from their
// declarations. Order is phase first, then declaration order, adjusted by explicit after/before
// constraints. Along that order, a write-write or read-write conflict on any component or resource
// becomes an edge; systems that only share reads stay unordered and may run together. Exclusive
// systems get an edge from everything before them and to everything after them.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/declaration.h"
#include "engine/core/errors.h"
#include "engine/core/system.h"
#include "engine/core/system_context.h"

namespace ohprl {

/// How errors name a system entry: "systems[policy]".
[[nodiscard]] inline std::string system_key(const std::string& name) {
  return "systems[" + name + "]";
}

/// "This system runs after `other`" (or before, in SystemEntry::before).
struct OrderConstraint {
  std::string other;
  SourceMark mark;  // where the constraint is written, for error messages
};

/// One system as the pipeline file (or a test) describes it.
struct SystemEntry {
  std::string name;
  std::string type;
  std::shared_ptr<const System> system;
  Declaration declaration;  // as declared by the system, with the file's overrides applied
  std::vector<OrderConstraint> after;
  std::vector<OrderConstraint> before;
  SourceMark mark;  // where the entry starts
  /// The observe phase's second run (phase after_reset), made by the schedule for every
  /// observe-phase entry: it runs on ticks where a reset restarted some entity, on those only.
  bool after_reset = false;
};

/// The name of an observe-phase system's run after resets.
[[nodiscard]] inline std::string after_reset_name(const std::string& name) {
  return name + "@reset";
}

/// Why an edge exists: the data two systems conflict on, or an explicit constraint.
struct DependencyEdge {
  std::size_t from = 0;
  std::size_t to = 0;
  std::vector<DataId> data;  // conflicting data (empty for after/before/exclusive)
  bool explicit_order = false;
  bool exclusive = false;
};

class Schedule {
 public:
  /// Orders the entries and derives the graph. Every entry in the observe phase also runs after
  /// the record phase for the entities a reset restarted (an after_reset twin, added here unless
  /// the entries already hold twins). Throws ConfigError for duplicate names, unknown names in
  /// after/before, and cycles (naming the systems on the cycle).
  explicit Schedule(std::vector<SystemEntry> entries);

  [[nodiscard]] std::size_t size() const noexcept { return entries_.size(); }
  /// Entries and bindings in execution order.
  [[nodiscard]] const SystemEntry& entry(std::size_t i) const { return entries_[i]; }
  [[nodiscard]] const SystemBinding& binding(std::size_t i) const { return bindings_[i]; }
  /// Direct predecessors and successors after transitive reduction.
  [[nodiscard]] const std::vector<std::size_t>& predecessors(std::size_t i) const {
    return predecessors_[i];
  }
  [[nodiscard]] const std::vector<std::size_t>& successors(std::size_t i) const {
    return successors_[i];
  }
  [[nodiscard]] const std::vector<DependencyEdge>& edges() const noexcept { return edges_; }
  /// Index of a system by name, or size() when absent.
  [[nodiscard]] std::size_t find(const std::string& name) const;
  /// Every component and resource some system touches, sorted.
  [[nodiscard]] std::vector<DataId> data() const;
  /// Whether some execution may run systems i and j at the same time.
  [[nodiscard]] bool may_overlap(std::size_t i, std::size_t j) const;
  /// Graphviz rendering: nodes by phase, edges labelled with the data that orders them.
  [[nodiscard]] std::string to_dot() const;

 private:
  std::vector<SystemEntry> entries_;
  std::vector<SystemBinding> bindings_;
  std::vector<std::vector<std::size_t>> predecessors_;
  std::vector<std::vector<std::size_t>> successors_;
  std::vector<std::vector<bool>> reaches_;  // reaches_[i][j]: a path i -> j exists
  std::vector<DependencyEdge> edges_;
};

}  // namespace ohprl
