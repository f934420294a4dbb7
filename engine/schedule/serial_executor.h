// The reference executor: systems in schedule order, one after another, on the calling thread.
#pragma once

#include "engine/schedule/executor.h"

namespace ohprl {

class SerialExecutor final : public Executor {
 public:
  SerialExecutor(const Schedule& schedule, Profiler* profiler, Timeline timeline = Timeline::main)
      : schedule_(schedule), profiler_(profiler), timeline_(timeline) {}

  using Executor::run;
  std::uint64_t run(World& world, std::uint64_t ticks, FunctionRef<bool()> keep_going) override;
  [[nodiscard]] int workers() const noexcept override { return 1; }
  [[nodiscard]] ExecutorKind kind() const noexcept override { return ExecutorKind::serial; }

 private:
  const Schedule& schedule_;
  Profiler* profiler_;
  Timeline timeline_;
};

}  // namespace ohprl
