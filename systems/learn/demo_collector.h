// Collects demonstrations from a running pipeline: after each tick, every entity's step
// (observation, executed action normalised, reward, termination) joins its episode, completed
// by the next step's observation; an episode is kept when it ends in success and dropped
// otherwise. Transitions follow the transition recorder's conventions (an episode's last step
// has s' = s and d = terminated).
#pragma once

#include <array>
#include <vector>

#include "engine/core/world.h"
#include "systems/learn/demonstrations.h"

namespace ohprl::learn {

class DemoCollector {
 public:
  /// Reads the world's layout (ObservationLayout, ActionScale); throws RuntimeError naming what
  /// the pipeline lacks.
  explicit DemoCollector(World& world);

  /// Takes the step the last tick made.
  void observe(World& world);

  [[nodiscard]] std::size_t kept_episodes() const noexcept { return kept_; }
  [[nodiscard]] std::size_t dropped_episodes() const noexcept { return dropped_; }
  [[nodiscard]] const Demonstrations& demonstrations() const noexcept { return demos_; }

 private:
  struct Step {
    std::vector<double> obs;
    std::array<double, 7> action{};
    double reward = 0.0;
    bool done = false;
  };
  struct Episode {
    std::vector<Step> steps;  // each completed by the next one's observation
  };
  void close(Episode& episode, bool success);

  Demonstrations demos_;
  std::vector<Episode> episodes_;  // per entity, the one under way
  std::size_t kept_ = 0, dropped_ = 0;
};

}  // namespace ohprl::learn
