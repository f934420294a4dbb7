// What a system says about itself: its phase, period, and the data it reads and writes.
// The scheduler derives the dependency graph from these sets, and SystemContext enforces them.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/core/data_registry.h"
#include "engine/core/phase.h"

namespace ohprl {

enum class Access : std::uint8_t { none = 0, read = 1, write = 2 };

struct Declaration {
  Phase phase = Phase::decide;
  std::uint32_t period = 1;     // run on ticks where tick % period == 0
  bool exclusive = false;       // runs alone: everything before it finishes first
  std::vector<DataId> reads;    // read-only, sorted, disjoint from writes
  std::vector<DataId> writes;   // read-write, sorted
  std::vector<DataId> creates;  // written in prepare() only, read afterwards; also in reads

  Declaration& in_phase(Phase p) {
    phase = p;
    return *this;
  }
  Declaration& every(std::uint32_t ticks) {
    period = ticks;
    return *this;
  }
  Declaration& run_alone() {
    exclusive = true;
    return *this;
  }
  template <class T>
  Declaration& read() {
    return read(data_id<T>());
  }
  template <class T>
  Declaration& write() {
    return write(data_id<T>());
  }
  /// Made (emplaced, filled) in prepare(), then only read: a loaded model, a fixed layout.
  /// Other readers are not ordered against a creator, as they would be against a writer.
  template <class T>
  Declaration& create() {
    return create(data_id<T>());
  }
  Declaration& read(DataId id);
  /// Writing implies reading; a later or earlier read() of the same data is absorbed.
  Declaration& write(DataId id);
  Declaration& create(DataId id);

  /// Access during ticks.
  [[nodiscard]] Access access(DataId id) const;
  /// Access during prepare(): created data is writable then.
  [[nodiscard]] Access prepare_access(DataId id) const;
  /// Reads and writes together, sorted.
  [[nodiscard]] std::vector<DataId> touched() const;
};

}  // namespace ohprl
