// Running a loaded pipeline: build its world, pick its executor, tick until done or stopped.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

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

  /// Runs until `ticks` ticks are done, a stop is requested (stop_signal.h), the pipeline's
  /// systems say so (RunControl: run.episodes episodes finished, or a system's stop) or
  /// `keep_going` returns false. `keep_going` is called after every tick, between ticks, with
  /// the ticks done so far (progress output). Returns the ticks run.
  std::uint64_t run(std::uint64_t ticks, const std::function<bool(std::uint64_t)>& keep_going = {});

  /// Every system's finish(): call once after the last run().
  void finish();

  /// Why the last run() ended.
  [[nodiscard]] const std::string& stop_reason() const noexcept { return stop_reason_; }

 private:
  const Pipeline& pipeline_;
  std::unique_ptr<World> world_;
  std::unique_ptr<Executor> executor_;
  std::string stop_reason_;
};

/// How many of `episodes` each entity contributes: equal shares, the first ones one more. Taking
/// each entity's first episodes, rather than the first to finish overall, keeps long episodes
/// (often the failures) from being cut off by the run's end.
[[nodiscard]] std::vector<std::size_t> episode_quotas(std::size_t episodes, std::size_t entities);
/// The episodes finished in this run that count toward `episodes`: each entity's first shares.
[[nodiscard]] std::size_t counted_episodes(const World& world, std::size_t episodes);

/// Whether the pipeline's systems ask a run to end after this tick (RunControl), and why: a
/// system's stop, or `episodes` (> 0) counted episodes finished in this process.
[[nodiscard]] bool pipeline_says_stop(const World& world, std::int64_t episodes,
                                      std::string* why = nullptr);

}  // namespace ohprl
