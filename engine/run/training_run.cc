#include "engine/run/training_run.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <thread>

#include "engine/run/run_loop.h"
#include "engine/run/stop_signal.h"
#include "engine/schedule/world_setup.h"

namespace ohprl {
namespace {

bool on_learner_side(const SystemEntry& entry) {
  return entry.declaration.phase >= Phase::sample;
}

// a system that runs its inner system's ticks under a lock
class GuardedSystem final : public System {
 public:
  GuardedSystem(std::shared_ptr<const System> inner, std::mutex& lock)
      : inner_(std::move(inner)), lock_(lock) {}
  void declare(Declaration& d) const override { inner_->declare(d); }
  void prepare(SystemContext& context) const override { inner_->prepare(context); }
  void run(SystemContext& context) const override {
    const std::scoped_lock hold(lock_);
    inner_->run(context);
  }

 private:
  std::shared_ptr<const System> inner_;
  std::mutex& lock_;
};

// the data one side writes and the other touches, or the other writes and this side touches
std::vector<DataId> shared_data(const Schedule& full) {
  std::vector<DataId> out;
  for (DataId id : full.data()) {
    bool touched[2] = {false, false}, written[2] = {false, false};
    for (std::size_t i = 0; i < full.size(); ++i) {
      const SystemEntry& e = full.entry(i);
      const Access a = e.declaration.access(id);
      const int side = on_learner_side(e) ? 1 : 0;
      touched[side] = touched[side] || a != Access::none;
      written[side] = written[side] || a == Access::write;
    }
    if (touched[0] && touched[1] && (written[0] || written[1])) out.push_back(id);
  }
  return out;
}

// one side's entries, their after/before pruned to that side (the phases order the sides)
std::unique_ptr<Schedule> side_schedule(const Schedule& full, bool learner,
                                        const std::vector<DataId>& guarded_data, std::mutex* lock,
                                        std::vector<std::string>& guarded_names) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < full.size(); ++i) {
    if (on_learner_side(full.entry(i)) == learner) names.push_back(full.entry(i).name);
  }
  const auto on_side = [&](const OrderConstraint& c) {
    return std::find(names.begin(), names.end(), c.other) != names.end();
  };
  std::vector<SystemEntry> entries;
  for (std::size_t i = 0; i < full.size(); ++i) {
    SystemEntry e = full.entry(i);
    if (on_learner_side(e) != learner) continue;
    for (std::vector<OrderConstraint>* list : {&e.after, &e.before}) {
      list->erase(std::remove_if(list->begin(), list->end(),
                                 [&](const OrderConstraint& c) { return !on_side(c); }),
                  list->end());
    }
    const bool shares = std::any_of(guarded_data.begin(), guarded_data.end(), [&](DataId id) {
      return e.declaration.access(id) != Access::none;
    });
    if (lock != nullptr && shares) {
      e.system = std::make_shared<const GuardedSystem>(e.system, *lock);
      guarded_names.push_back(e.name);
    }
    entries.push_back(std::move(e));
  }
  return std::make_unique<Schedule>(std::move(entries));
}

}  // namespace

std::pair<std::size_t, std::size_t> TrainingRun::split_sizes(const Schedule& schedule) {
  std::size_t learner = 0;
  for (std::size_t i = 0; i < schedule.size(); ++i)
    learner += on_learner_side(schedule.entry(i)) ? 1 : 0;
  return {schedule.size() - learner, learner};
}

TrainingRun::TrainingRun(const Pipeline& pipeline, Profiler* acting_profiler,
                         Profiler* learner_profiler)
    : settings_(pipeline.run),
      async_(pipeline.run.training == "async"),
      world_(std::make_unique<World>(static_cast<std::size_t>(pipeline.run.entities),
                                     pipeline.run.seed)) {
  const Schedule& full = *pipeline.schedule;
  populate_world(full, *world_);  // every system prepared once, in the whole pipeline's order
  const std::vector<DataId> shared = async_ ? shared_data(full) : std::vector<DataId>{};
  std::mutex* lock = async_ ? &shared_ : nullptr;
  acting_ = side_schedule(full, false, shared, lock, guarded_);
  learner_ = side_schedule(full, true, shared, lock, guarded_);

  ExecutorOptions acting;
  acting.kind = async_ ? ExecutorKind::serial : pipeline.run.executor_kind();
  acting.workers = async_ ? 1 : static_cast<int>(pipeline.run.workers);
  acting.profiler = acting_profiler;
  acting_executor_ = make_executor(*acting_, acting);
  ExecutorOptions learner;
  learner.kind = pipeline.run.executor_kind();
  learner.workers = static_cast<int>(pipeline.run.workers);
  learner.profiler = learner_profiler;
  learner.timeline = Timeline::learner;
  learner_executor_ = make_executor(*learner_, learner);
  steps_done_ = world_->tick();
}

TrainingRun::~TrainingRun() = default;

std::vector<std::string> TrainingRun::guarded_systems() const {
  return guarded_;
}

void TrainingRun::finish() {
  finish_systems(*acting_, *world_);
  finish_systems(*learner_, *world_);
}

std::uint64_t TrainingRun::run(std::uint64_t last_step, const std::function<bool()>& after_step,
                               const std::function<void()>& after_update,
                               const std::function<bool(const World&)>& learner_idle) {
  steps_done_ = world_->tick();  // a checkpoint may have moved it since construction
  if (stop_requested() || world_->tick() >= last_step) return 0;
  return async_ ? run_async(last_step, after_step, after_update, learner_idle)
                : run_sync(last_step, after_step, after_update);
}

std::uint64_t TrainingRun::run_sync(std::uint64_t last_step,
                                    const std::function<bool()>& after_step,
                                    const std::function<void()>& after_update) {
  const auto updates = static_cast<std::uint64_t>(settings_.updates_per_step);
  std::uint64_t steps = 0;
  while (world_->tick() < last_step) {
    acting_executor_->run(*world_, 1);
    steps_done_ = world_->tick();
    learner_executor_->run(*world_, updates, [&] {
      if (after_update) after_update();
      return true;
    });
    ++steps;
    if (pipeline_says_stop(*world_, settings_.episodes, &stop_reason_)) break;
    if ((after_step && !after_step()) || stop_requested()) break;
  }
  return steps;
}

std::uint64_t TrainingRun::run_async(std::uint64_t last_step,
                                     const std::function<bool()>& after_step,
                                     const std::function<void()>& after_update,
                                     const std::function<bool(const World&)>& learner_idle) {
  std::atomic<bool> done{false};
  std::exception_ptr learner_error;
  std::thread learner([&] {
    try {
      while (!done.load(std::memory_order_relaxed)) {
        if (learner_idle && learner_idle(*world_)) {  // nothing to learn from yet
          std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        learner_executor_->run(*world_, 1);
        if (after_update) after_update();
      }
    } catch (...) {
      learner_error = std::current_exception();
      done.store(true);
    }
  });
  const double pace = settings_.steps_per_second;
  const auto period = std::chrono::duration<double>(pace > 0 ? 1.0 / pace : 0.0);
  auto next = std::chrono::steady_clock::now();
  std::uint64_t steps = 0;
  std::exception_ptr acting_error;
  try {
    while (world_->tick() < last_step && !done.load()) {
      acting_executor_->run(*world_, 1);
      steps_done_ = world_->tick();
      ++steps;
      if (pipeline_says_stop(*world_, settings_.episodes, &stop_reason_)) break;
      if ((after_step && !after_step()) || stop_requested()) break;
      if (pace > 0) {
        // the next step's time, never in the past: after a stall the pace resumes, no burst
        next =
            std::max(next + std::chrono::duration_cast<std::chrono::steady_clock::duration>(period),
                     std::chrono::steady_clock::now());
        std::this_thread::sleep_until(next);
      }
    }
  } catch (...) {
    acting_error = std::current_exception();
  }
  done.store(true);
  learner.join();
  if (acting_error) std::rethrow_exception(acting_error);
  if (learner_error) std::rethrow_exception(learner_error);
  return steps;
}

}  // namespace ohprl
