#include "engine/run/run_loop.h"

#include <algorithm>

#include "engine/core/run_control.h"
#include "engine/run/stop_signal.h"
#include "engine/schedule/world_setup.h"

namespace ohprl {

PipelineRun::PipelineRun(const Pipeline& pipeline, Profiler* profiler)
    : pipeline_(pipeline),
      world_(std::make_unique<World>(static_cast<std::size_t>(pipeline.run.entities),
                                     pipeline.run.seed)) {
  populate_world(*pipeline.schedule, *world_);
  ExecutorOptions options;
  options.kind = pipeline.run.executor_kind();
  options.workers = static_cast<int>(pipeline.run.workers);
  options.profiler = profiler;
  executor_ = make_executor(*pipeline.schedule, options);
}

std::vector<std::size_t> episode_quotas(std::size_t episodes, std::size_t entities) {
  std::vector<std::size_t> quotas(entities, entities == 0 ? 0 : episodes / entities);
  for (std::size_t e = 0; e < entities && e < episodes % entities; ++e) ++quotas[e];
  return quotas;
}

std::size_t counted_episodes(const World& world, std::size_t episodes) {
  if (!world.has<RunControl>()) return 0;
  const std::vector<std::int64_t>& finished = world.resource<RunControl>().episodes_by_entity;
  const std::vector<std::size_t> quotas = episode_quotas(episodes, world.entities());
  std::size_t counted = 0;
  for (std::size_t e = 0; e < quotas.size() && e < finished.size(); ++e) {
    counted += std::min(quotas[e], static_cast<std::size_t>(finished[e]));
  }
  return counted;
}

bool pipeline_says_stop(const World& world, std::int64_t episodes, std::string* why) {
  if (!world.has<RunControl>()) return false;
  const RunControl& control = world.resource<RunControl>();
  if (control.stop) {
    if (why != nullptr) *why = control.reason;
    return true;
  }
  const auto wanted = static_cast<std::size_t>(std::max<std::int64_t>(episodes, 0));
  if (wanted > 0 && counted_episodes(world, wanted) >= wanted) {
    if (why != nullptr) *why = std::to_string(episodes) + " episodes finished";
    return true;
  }
  return false;
}

std::uint64_t PipelineRun::run(std::uint64_t ticks,
                               const std::function<bool(std::uint64_t)>& keep_going) {
  stop_reason_ = "ticks";
  if (stop_requested()) {
    stop_reason_ = "stop signal";
    return 0;
  }
  std::uint64_t done = 0;
  return executor_->run(*world_, ticks, [&] {
    ++done;
    // the caller sees every tick (a video takes its frame), then the pipeline may end the run
    if (keep_going && !keep_going(done)) {
      stop_reason_ = "caller";
      return false;
    }
    if (pipeline_says_stop(*world_, pipeline_.run.episodes, &stop_reason_)) return false;
    if (stop_requested()) {
      stop_reason_ = "stop signal";
      return false;
    }
    return true;
  });
}

void PipelineRun::finish() {
  finish_systems(*pipeline_.schedule, *world_);
}

}  // namespace ohprl
