// Testing one system alone (Drake style): a world holding only the data the system declares,
// inputs fixed by the test, k ticks through the serial executor, outputs read back.
//
//   SystemHarness h = SystemHarness::of<PdPolicy>({/*kp=*/2.0}, /*entities=*/2);
//   h.component<ReachObservation>(0).offset = {1.0, 0.0};
//   h.run();
//   EXPECT_DOUBLE_EQ(h.component<PointMassCommand>(0).accel.x, 2.0);
//
// The system's access checks stay on, so a system touching undeclared data fails here too.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "engine/core/world.h"
#include "engine/schedule/executor.h"
#include "engine/schedule/schedule.h"
#include "engine/schedule/world_setup.h"

namespace ohprl::testing {

class SystemHarness {
 public:
  /// `before_prepare` may put data in the world (resources without a default constructor, say)
  /// before the system's prepare() runs.
  explicit SystemHarness(std::shared_ptr<const System> system, std::size_t entities = 1,
                         std::uint64_t seed = 0, std::string name = "system_under_test",
                         const std::function<void(World&)>& before_prepare = {})
      : world_(entities, seed) {
    SystemEntry entry;
    entry.name = std::move(name);
    entry.type = "harness";
    entry.system = std::move(system);
    entry.system->declare(entry.declaration);
    std::vector<SystemEntry> entries;
    entries.push_back(std::move(entry));
    schedule_ = std::make_unique<Schedule>(std::move(entries));
    if (before_prepare) before_prepare(world_);
    populate_world(*schedule_, world_);
    executor_ = make_executor(*schedule_, ExecutorOptions{});
  }

  template <class S>
  static SystemHarness of(typename S::Params params = {}, std::size_t entities = 1,
                          std::uint64_t seed = 0) {
    return SystemHarness(std::make_shared<const S>(std::move(params)), entities, seed);
  }

  SystemHarness(SystemHarness&&) = delete;  // the executor refers to the schedule

  /// Runs `ticks` ticks (the system only on ticks its period selects).
  void run(std::size_t ticks = 1) {
    for (std::size_t i = 0; i < ticks; ++i) executor_->run_tick(world_);
  }

  template <class T>
  Span<T> components() {
    return world_.components<T>();
  }
  template <class T>
  T& component(Entity entity) {
    return world_.components<T>().at(entity);
  }
  template <class T>
  T& resource() {
    return world_.resource<T>();
  }

  [[nodiscard]] World& world() noexcept { return world_; }
  [[nodiscard]] const Declaration& declaration() const { return schedule_->entry(0).declaration; }
  [[nodiscard]] std::uint64_t tick() const noexcept { return world_.tick(); }

 private:
  World world_;
  std::unique_ptr<Schedule> schedule_;
  std::unique_ptr<Executor> executor_;
};

}  // namespace ohprl::testing
