// A training run: one world, its pipeline cut at the sample phase into the acting systems (sense
// to record: robot, operator, arbiter, the buffers' writer) and the learner's (sample, update,
// publish), each with its own executor and tick counter (the learner's on Timeline::learner).
//
// sync:  every environment step is followed by run.updates_per_step learner iterations, on the
//        calling thread: bit-for-bit reproducible from the seed, whatever the workers.
// async: the learner runs free on a thread of its own while the acting systems step on the
//        calling thread, at most run.steps_per_second steps a second (the paper's and HIL-SERL's
//        actor/learner split). The acting side runs serially and the learner with the pipeline's
//        executor. The systems that touch data both sides share (the replay buffers, the
//        published snapshot) run under one lock, so each sees the other's writes whole; how
//        many updates land between two steps depends on the machine, so runs are not repeatable.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "engine/core/world.h"
#include "engine/pipeline/pipeline.h"
#include "engine/schedule/executor.h"
#include "engine/schedule/profiler.h"

namespace ohprl {

class TrainingRun {
 public:
  /// The pipeline is only read here. The profilers may be null; given, they need one slot per
  /// system of acting_schedule() and learner_schedule() respectively (count them with
  /// split_sizes()).
  TrainingRun(const Pipeline& pipeline, Profiler* acting_profiler, Profiler* learner_profiler);
  ~TrainingRun();

  /// Systems on each side of the cut: {acting, learner}.
  [[nodiscard]] static std::pair<std::size_t, std::size_t> split_sizes(const Schedule& schedule);

  [[nodiscard]] World& world() noexcept { return *world_; }
  [[nodiscard]] const Schedule& acting_schedule() const noexcept { return *acting_; }
  [[nodiscard]] const Schedule& learner_schedule() const noexcept { return *learner_; }
  [[nodiscard]] bool async() const noexcept { return async_; }
  /// Environment steps done so far; safe to read from the learner's thread.
  [[nodiscard]] std::uint64_t steps_done() const noexcept { return steps_done_.load(); }
  /// Names of the systems that run under the shared lock in async mode.
  [[nodiscard]] std::vector<std::string> guarded_systems() const;
  /// Every system's finish(): call once after the last run().
  void finish();
  /// Why the last run() ended, when the pipeline's systems ended it (RunControl); else empty.
  [[nodiscard]] const std::string& stop_reason() const noexcept { return stop_reason_; }

  /// Steps the environment until world.tick() reaches `last_step`, a stop is requested
  /// (stop_signal.h) or `after_step` returns false; after_step runs on the calling thread
  /// between steps, when the acting systems' data may be read. `after_update` runs after every
  /// learner iteration, on the learner's thread in async mode, when the learner's data may be
  /// read; `learner_idle` (may be empty) says the learner has nothing to learn from yet, and the
  /// async learner then waits a little instead of spinning. Rethrows the first failure of
  /// either side. Returns the steps run.
  std::uint64_t run(std::uint64_t last_step, const std::function<bool()>& after_step,
                    const std::function<void()>& after_update,
                    const std::function<bool(const World&)>& learner_idle = {});

 private:
  std::uint64_t run_sync(std::uint64_t last_step, const std::function<bool()>& after_step,
                         const std::function<void()>& after_update);
  std::uint64_t run_async(std::uint64_t last_step, const std::function<bool()>& after_step,
                          const std::function<void()>& after_update,
                          const std::function<bool(const World&)>& learner_idle);

  RunSettings settings_;  // a copy: the pipeline need not outlive the run
  bool async_ = false;
  std::unique_ptr<World> world_;
  std::mutex shared_;  // held by the guarded systems while they run (async)
  std::unique_ptr<Schedule> acting_, learner_;
  std::unique_ptr<Executor> acting_executor_, learner_executor_;
  std::vector<std::string> guarded_;
  std::atomic<std::uint64_t> steps_done_{0};  // world.tick(), published for the learner's thread
  std::string stop_reason_;
};

}  // namespace ohprl
