#include "engine/schedule/executor.h"

#include <optional>

#include "engine/core/deferred_signals.h"
#include "engine/schedule/serial_executor.h"
#include "engine/schedule/tbb_executor.h"

namespace ohprl {

const char* to_string(ExecutorKind kind) {
  return kind == ExecutorKind::serial ? "serial" : "tbb";
}

std::optional<ExecutorKind> executor_kind_from_string(std::string_view name) {
  if (name == "serial") return ExecutorKind::serial;
  if (name == "tbb") return ExecutorKind::tbb;
  return std::nullopt;
}

std::unique_ptr<Executor> make_executor(const Schedule& schedule, const ExecutorOptions& options) {
  if (options.kind == ExecutorKind::serial) {
    return std::make_unique<SerialExecutor>(schedule, options.profiler, options.timeline);
  }
  return std::make_unique<TbbExecutor>(schedule, options.workers, options.profiler,
                                       options.timeline);
}

void run_system(const Schedule& schedule, std::size_t i, World& world, std::uint64_t tick,
                int worker, const ParallelFor* parallel_for, Profiler* profiler) {
  const SystemEntry& entry = schedule.entry(i);
  if (!is_due(entry.declaration, tick)) return;
  if (entry.after_reset && !world.any_reset()) return;  // nobody restarted this tick
  SystemContext context(world, schedule.binding(i), tick, worker, parallel_for);
  // the learner's gradient steps run hundreds of oneDNN products, each of which would otherwise
  // mask signals itself; they are pure computation, so Ctrl-C waits for the system (a few ms)
  std::optional<DeferredSignals> deferred;
  if (entry.declaration.phase == Phase::update) deferred.emplace();
  try {
    if (profiler == nullptr) {
      entry.system->run(context);
    } else {
      const std::uint64_t start = profiler->clock().now_ns();
      entry.system->run(context);
      profiler->record_system(i, worker, tick, start, profiler->clock().now_ns());
    }
  } catch (const AccessError&) {
    throw;
  } catch (const std::exception& e) {
    throw RuntimeError("system '" + entry.name + "' (type " + entry.type + ") failed at tick " +
                       std::to_string(tick) + ": " + e.what());
  }
}

}  // namespace ohprl
