#include "engine/run/run_loop.h"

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

std::uint64_t PipelineRun::run(std::uint64_t ticks,
                               const std::function<bool(std::uint64_t)>& keep_going) {
  if (stop_requested()) return 0;
  std::uint64_t done = 0;
  return executor_->run(*world_, ticks, [&] {
    ++done;
    if (keep_going && !keep_going(done)) return false;
    return !stop_requested();
  });
}

}  // namespace ohprl
