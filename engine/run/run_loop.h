// Running a loaded pipeline: build its world, pick its executor, tick until done or stopped.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include "engine/core/world.h"
#include "engine/pipeline/pipeline.h"
#include "engine/schedule/executor.h"
#include "engine/schedule/profiler.h"

namespace ohprl {

/// A pipeline made runnable: its world populated and prepared, its executor built.
class PipelineRun {
 public:
  /// `profiler` may be null; when given it must have one slot per system.
  PipelineRun(const Pipeline& pipeline, Profiler* profiler);

  [[nodiscard]] World& world() noexcept { return *world_; }
  [[nodiscard]] const Schedule& schedule() const noexcept { return *pipeline_.schedule; }

  /// Runs until `ticks` ticks are done, a stop is requested (stop_signal.h) or `keep_going`
  /// returns false. `keep_going` is called after every tick, between ticks, with the ticks done
  /// so far (progress output, stop conditions). Returns the ticks run.
  std::uint64_t run(std::uint64_t ticks,
                    const std::function<bool(std::uint64_t)>& keep_going = {});

 private:
  const Pipeline& pipeline_;
  std::unique_ptr<World> world_;
  std::unique_ptr<Executor> executor_;
};

}  // namespace ohprl
