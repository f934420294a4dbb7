// The world: a fixed number of entities, one dense array per component type (structure of
// arrays), and one instance per resource type. Systems reach it only through SystemContext,
// which checks their declarations; the unchecked accessors here are for set-up, tests and apps.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/data_registry.h"
#include "engine/core/span.h"

namespace ohprl {

/// An entity is one environment instance; it indexes every component array.
using Entity = std::size_t;

/// The tick counters of a world. A pipeline runs on `main`; a training run steps its learner's
/// systems on `learner`, so they can take several steps per environment step (or run on a thread
/// of their own) with their own periods and random streams.
enum class Timeline : std::uint8_t { main, learner };

class World {
 public:
  World(std::size_t entities, std::uint64_t seed);
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  [[nodiscard]] std::size_t entities() const noexcept { return entities_; }
  [[nodiscard]] std::uint64_t seed() const noexcept { return seed_; }
  /// The tick being run (or the next one to run, between ticks). Atomic: a learner on its own
  /// thread may read how many environment steps have run.
  [[nodiscard]] std::uint64_t tick(Timeline t = Timeline::main) const noexcept {
    return ticks_[static_cast<std::size_t>(t)].load(std::memory_order_relaxed);
  }
  void advance_tick(Timeline t = Timeline::main) noexcept {
    ticks_[static_cast<std::size_t>(t)].fetch_add(1, std::memory_order_relaxed);
    if (t == Timeline::main) clear_resets();
  }
  void set_tick(std::uint64_t tick, Timeline t = Timeline::main) noexcept {
    ticks_[static_cast<std::size_t>(t)].store(tick, std::memory_order_relaxed);
    if (t == Timeline::main) clear_resets();
  }

  /// Entities restarted during the tick under way (a task's reset marks them); the schedule's
  /// after_reset systems then observe them again. Cleared when the main tick advances.
  void mark_reset(Entity entity) noexcept {
    reset_marks_[entity] = 1;
    any_reset_.store(true, std::memory_order_relaxed);
  }
  void mark_all_reset() noexcept;
  [[nodiscard]] bool was_reset(Entity entity) const noexcept { return reset_marks_[entity] != 0; }
  [[nodiscard]] bool any_reset() const noexcept {
    return any_reset_.load(std::memory_order_relaxed);
  }
  void clear_resets() noexcept;

  [[nodiscard]] bool has(DataId id) const noexcept {
    return id < storage_.size() && storage_[id] != nullptr;
  }
  template <class T>
  [[nodiscard]] bool has() const {
    return has(data_id<T>());
  }

  /// Creates a value-initialised array for a component, or a default-constructed resource.
  /// Returns false (and adds nothing) for a resource without a default constructor.
  bool add_default(DataId id);
  template <class T>
  void add_component() {
    static_assert(T::kDataKind == DataKind::component);
    add_default(data_id<T>());
  }
  template <class T, class... Args>
  T& emplace_resource(Args&&... args) {
    static_assert(T::kDataKind == DataKind::resource);
    auto storage = std::make_unique<ResourceStorage<T>>(std::forward<Args>(args)...);
    T& value = storage->value;
    put(data_id<T>(), std::move(storage));
    return value;
  }

  template <class T>
  [[nodiscard]] Span<T> components() {
    static_assert(T::kDataKind == DataKind::component);
    auto& values = static_cast<ComponentStorage<T>&>(require(data_id<T>())).values;
    return {values.data(), values.size()};
  }
  template <class T>
  [[nodiscard]] Span<const T> components() const {
    static_assert(T::kDataKind == DataKind::component);
    const auto& values = static_cast<const ComponentStorage<T>&>(require(data_id<T>())).values;
    return {values.data(), values.size()};
  }
  template <class T>
  [[nodiscard]] T& resource() {
    static_assert(T::kDataKind == DataKind::resource);
    return static_cast<ResourceStorage<T>&>(require(data_id<T>())).value;
  }
  template <class T>
  [[nodiscard]] const T& resource() const {
    static_assert(T::kDataKind == DataKind::resource);
    return static_cast<const ResourceStorage<T>&>(require(data_id<T>())).value;
  }

  /// Ids of everything the world holds, in id order.
  [[nodiscard]] std::vector<DataId> contents() const;

 private:
  void put(DataId id, std::unique_ptr<Storage> storage);
  [[nodiscard]] Storage& require(DataId id) const;

  std::size_t entities_;
  std::uint64_t seed_;
  std::atomic<std::uint64_t> ticks_[2] = {0, 0};  // by Timeline
  std::vector<std::uint8_t> reset_marks_;         // per entity, this tick
  std::atomic<bool> any_reset_{false};
  std::vector<std::unique_ptr<Storage>> storage_;  // indexed by DataId
};

}  // namespace ohprl
