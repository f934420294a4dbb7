// The parallel executor: the schedule's graph as a tbb::flow::graph of continue_nodes, run inside
// a tbb::task_arena of N workers (the calling thread is one of them). The graph is built once;
// a tick is one message into the start node and a wait, and run() stays inside the arena for all
// its ticks. Measured here (oneTBB 2021.8, 2 cores): with a 5 ms gap between ticks, entering the
// arena afresh each tick found the second worker asleep in about 1 tick in 7, so two systems that
// could overlap ran one after the other; staying inside the arena, none did.
#pragma once

#include <atomic>
#include <exception>
#include <memory>
#include <mutex>
#include <vector>

#include <oneapi/tbb/flow_graph.h>
#include <oneapi/tbb/task_arena.h>

#include "engine/schedule/executor.h"

namespace ohprl {

class TbbExecutor final : public Executor, private ParallelFor {
 public:
  TbbExecutor(const Schedule& schedule, int workers, Profiler* profiler,
              Timeline timeline = Timeline::main);
  ~TbbExecutor() override;

  using Executor::run;
  std::uint64_t run(World& world, std::uint64_t ticks, FunctionRef<bool()> keep_going) override;
  [[nodiscard]] int workers() const noexcept override { return workers_; }
  [[nodiscard]] ExecutorKind kind() const noexcept override { return ExecutorKind::tbb; }

 private:
  using Message = oneapi::tbb::flow::continue_msg;

  void run(std::size_t n, std::size_t grain,
           FunctionRef<void(std::size_t, std::size_t)> chunk) const override;
  void run_node(std::size_t i);

  const Schedule& schedule_;
  int workers_;
  Profiler* profiler_;
  Timeline timeline_;
  oneapi::tbb::task_arena arena_;
  std::unique_ptr<oneapi::tbb::flow::graph> graph_;
  std::unique_ptr<oneapi::tbb::flow::broadcast_node<Message>> start_;
  std::vector<std::unique_ptr<oneapi::tbb::flow::continue_node<Message>>> nodes_;

  // per-tick state, published to the nodes by the start message
  World* world_ = nullptr;
  std::uint64_t tick_ = 0;
  std::atomic<bool> failed_{false};
  std::mutex error_mutex_;
  std::exception_ptr error_;
};

}  // namespace ohprl
