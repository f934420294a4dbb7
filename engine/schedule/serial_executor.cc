#include "engine/schedule/serial_executor.h"

namespace ohprl {

std::uint64_t SerialExecutor::run(World& world, std::uint64_t ticks,
                                  FunctionRef<bool()> keep_going) {
  for (std::uint64_t done = 0; done < ticks;) {
    const std::uint64_t tick = world.tick(timeline_);
    const std::uint64_t start = profiler_ ? profiler_->clock().now_ns() : 0;
    for (std::size_t i = 0; i < schedule_.size(); ++i) {
      run_system(schedule_, i, world, tick, 0, nullptr, profiler_);
    }
    if (profiler_) profiler_->record_tick(start, profiler_->clock().now_ns());
    world.advance_tick(timeline_);
    ++done;
    if (!keep_going()) return done;
  }
  return ticks;
}

}  // namespace ohprl
