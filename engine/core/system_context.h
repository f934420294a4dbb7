// What a running system sees: the world, filtered through its declaration. Every access is
// checked (one table lookup per call, not per element), in every build: touching undeclared data,
// or writing what was declared read-only, throws AccessError naming the system and the data.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/declaration.h"
#include "engine/core/function_ref.h"
#include "engine/core/parallel_for.h"
#include "engine/core/random.h"
#include "engine/core/span.h"
#include "engine/core/world.h"

namespace ohprl {

/// The identity and access table of one system in a schedule.
struct SystemBinding {
  std::string name;                    // unique within the pipeline
  std::string type;                    // registered type name
  std::uint64_t stream_key = 0;        // stable_hash(name): keys the system's random streams
  std::vector<Access> access;          // during ticks, indexed by DataId
  std::vector<Access> prepare_access;  // during prepare()
  bool after_reset = false;  // the observe phase's second run: only the entities just reset

  SystemBinding(std::string name, std::string type, const Declaration& declaration,
                bool after_reset = false);
  [[nodiscard]] Access access_to(DataId id, bool preparing = false) const noexcept {
    const std::vector<Access>& table = preparing ? prepare_access : access;
    return id < table.size() ? table[id] : Access::none;
  }
};

/// The tick value a context reports during prepare().
inline constexpr std::uint64_t kPrepareTick = ~std::uint64_t{0};

class SystemContext {
 public:
  SystemContext(World& world, const SystemBinding& binding, std::uint64_t tick, int worker,
                const ParallelFor* parallel_for) noexcept
      : world_(world),
        binding_(binding),
        tick_(tick),
        worker_(worker),
        parallel_for_(parallel_for) {}

  [[nodiscard]] std::uint64_t tick() const noexcept { return tick_; }
  /// Another timeline's counter now: a learner system asking how many environment steps ran.
  [[nodiscard]] std::uint64_t tick_of(Timeline timeline) const noexcept {
    return world_.tick(timeline);
  }
  [[nodiscard]] bool preparing() const noexcept { return tick_ == kPrepareTick; }
  [[nodiscard]] std::size_t entities() const noexcept { return world_.entities(); }
  [[nodiscard]] int worker() const noexcept { return worker_; }
  [[nodiscard]] const std::string& system_name() const noexcept { return binding_.name; }

  /// A component array (Span<const T>) or a resource (const T&) the system declared.
  template <class T>
  [[nodiscard]] decltype(auto) read() const {
    check(data_id<T>(), Access::read);
    if constexpr (T::kDataKind == DataKind::component) {
      return std::as_const(world_).template components<T>();
    } else {
      return std::as_const(world_).template resource<T>();
    }
  }

  /// A component array (Span<T>) or a resource (T&) the system declared as written.
  template <class T>
  [[nodiscard]] decltype(auto) write() const {
    check(data_id<T>(), Access::write);
    if constexpr (T::kDataKind == DataKind::component) {
      return world_.template components<T>();
    } else {
      return world_.template resource<T>();
    }
  }

  /// Replaces a written resource with a new instance (typically in prepare(), sized from params).
  template <class T, class... Args>
  T& emplace(Args&&... args) const {
    static_assert(T::kDataKind == DataKind::resource);
    check(data_id<T>(), Access::write);
    return world_.template emplace_resource<T>(std::forward<Args>(args)...);
  }

  /// The random stream of this system for one entity at this tick. `index` separates several
  /// independent streams a system needs for the same entity.
  [[nodiscard]] RandomStream rng(Entity entity, std::uint64_t index = 0) const noexcept {
    return RandomStream::derive(world_.seed(), binding_.stream_key, entity, tick_, index);
  }
  /// A stream not tied to an entity (batch sampling, say).
  [[nodiscard]] RandomStream rng_global(std::uint64_t index = 0) const noexcept {
    return rng(~Entity{0}, index);
  }

  /// The executor's workers for data-parallel work inside a system (null: run serially).
  [[nodiscard]] const ParallelFor* parallel() const noexcept { return parallel_for_; }

  /// Whether this is an observe-phase system's run after a reset (for_each_entity then visits
  /// only the entities the reset restarted).
  [[nodiscard]] bool after_reset() const noexcept { return binding_.after_reset; }
  /// Marks an entity restarted this tick (a task's reset does), so that the after_reset run of
  /// the observe phase observes its new state before the next decision.
  void mark_reset(Entity entity) const noexcept { world_.mark_reset(entity); }

  /// Calls body(entity) for every entity (after a reset: every entity it restarted); chunks may
  /// run on several workers under the tbb executor. Each call must only touch its own entity's
  /// elements.
  template <class Body>
  void for_each_entity(Body&& body, std::size_t grain = 1) const {
    const std::size_t n = world_.entities();
    const bool only_reset = binding_.after_reset;
    const World& world = world_;
    auto chunk = [&body, only_reset, &world](std::size_t begin, std::size_t end) {
      for (std::size_t e = begin; e < end; ++e) {
        if (!only_reset || world.was_reset(e)) body(static_cast<Entity>(e));
      }
    };
    if (parallel_for_ == nullptr || n <= grain) {
      chunk(0, n);
    } else {
      parallel_for_->run(n, grain, chunk);
    }
  }

 private:
  void check(DataId id, Access needed) const {
    if (static_cast<std::uint8_t>(binding_.access_to(id, preparing())) <
        static_cast<std::uint8_t>(needed)) {
      throw_access_error(id, needed);
    }
  }
  [[noreturn]] void throw_access_error(DataId id, Access needed) const;

  World& world_;
  const SystemBinding& binding_;
  std::uint64_t tick_;
  int worker_;
  const ParallelFor* parallel_for_;
};

}  // namespace ohprl
