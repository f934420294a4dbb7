// @system reach_judge
// phase:  judge
// reads:  PointMass, ReachTarget
// writes: StepOutcome, EpisodeClock
// params: tolerance, max_speed, time_limit
// Sparse reward: 1 and termination when the mass rests within `tolerance` of the target;
// truncation after `time_limit` steps.
#pragma once

#include <cstdint>

#include "engine/core/system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class ReachJudge final : public System {
 public:
  struct Params {
    double tolerance = 0.05;
    double max_speed = 0.1;
    std::int64_t time_limit = 200;
    template <class V>
    void visit(V& v) {
      v("tolerance", tolerance, Spec("success radius around the target, m").above(0));
      v("max_speed", max_speed, Spec("speed below which the mass counts as resting, m/s").above(0));
      v("time_limit", time_limit, Spec("steps before an episode is truncated").min(1));
    }
  };
  explicit ReachJudge(Params params) : params_(params) {}
  void declare(Declaration& d) const override;
  void run(SystemContext& context) const override;

 private:
  Params params_;
};

}  // namespace ohprl
