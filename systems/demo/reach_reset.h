// @system reach_reset
// phase:  record
// reads:  StepOutcome
// writes: PointMass, ReachTarget, EpisodeClock
// params: spawn_half_size, min_distance
// Starts a new episode for every entity whose episode ended: mass at rest at a random point,
// target at a random point at least `min_distance` away. prepare() starts the first episodes.
#pragma once

#include "engine/core/system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class ReachReset final : public System {
 public:
  struct Params {
    double spawn_half_size = 0.8;
    double min_distance = 0.3;
    template <class V>
    void visit(V& v) {
      v("spawn_half_size", spawn_half_size, Spec("starts and targets within +/- this, m").above(0));
      v("min_distance", min_distance,
        Spec("least start-to-target distance, m; at most spawn_half_size").min(0));
    }
  };
  explicit ReachReset(Params params);
  void declare(Declaration& d) const override;
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context) const override;

 private:
  void reset(SystemContext& context, bool only_finished) const;
  Params params_;
};

}  // namespace ohprl
