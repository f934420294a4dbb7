// Executors run a schedule over a world, one tick at a time. `serial` runs the systems in schedule
// order on the calling thread and is the reference; `tbb` runs the dependency graph as a
// tbb::flow::graph inside a task_arena of N workers. Both give bit-identical results, because the
// graph orders every pair of systems that conflict on some data.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "engine/core/world.h"
#include "engine/schedule/profiler.h"
#include "engine/schedule/schedule.h"

namespace ohprl {

enum class ExecutorKind { serial, tbb };

[[nodiscard]] const char* to_string(ExecutorKind kind);
[[nodiscard]] std::optional<ExecutorKind> executor_kind_from_string(std::string_view name);

struct ExecutorOptions {
  ExecutorKind kind = ExecutorKind::serial;
  int workers = 1;               // tbb only: the arena's concurrency, the calling thread included
  Profiler* profiler = nullptr;  // when set, every system run and every tick is timed
  Timeline timeline = Timeline::main;  // the world's tick counter this executor runs and advances
};

class Executor {
 public:
  virtual ~Executor() = default;

  /// Runs up to `ticks` ticks: every system due at world.tick(timeline), then that tick advances,
  /// then `keep_going()` decides whether to go on. Returns the ticks completed. A system's
  /// exception is rethrown here (the first one, if several workers fail); that tick does not
  /// advance. Prefer one call for many ticks: the tbb executor then stays in its arena for the
  /// whole call, which keeps its workers awake between ticks (see tbb_executor.h).
  virtual std::uint64_t run(World& world, std::uint64_t ticks, FunctionRef<bool()> keep_going) = 0;
  std::uint64_t run(World& world, std::uint64_t ticks) {
    return run(world, ticks, [] { return true; });
  }
  /// One tick.
  void run_tick(World& world) { run(world, 1); }
  [[nodiscard]] virtual int workers() const noexcept = 0;
  [[nodiscard]] virtual ExecutorKind kind() const noexcept = 0;
};

/// The schedule must outlive the executor.
[[nodiscard]] std::unique_ptr<Executor> make_executor(const Schedule& schedule,
                                                      const ExecutorOptions& options);

/// Whether a system with this declaration runs at `tick`.
[[nodiscard]] inline bool is_due(const Declaration& declaration, std::uint64_t tick) noexcept {
  return tick % declaration.period == 0;
}

/// Runs system i of the schedule if due, timing it when a profiler is given. Exceptions other
/// than AccessError are rethrown as RuntimeError naming the system and the tick.
void run_system(const Schedule& schedule, std::size_t i, World& world, std::uint64_t tick,
                int worker, const ParallelFor* parallel_for, Profiler* profiler);

}  // namespace ohprl
