// @system reach_judge
// Sparse reward: 1 and termination when the mass rests within `tolerance` of the target;
// truncation after `time_limit` steps.
#pragma once

#include <cstdint>

#include "components/episode.h"
#include "components/point_mass.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class ReachJudge final : public TypedSystem<Phase::judge, const PointMass, const ReachTarget,
                                            StepOutcome, EpisodeClock> {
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
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
