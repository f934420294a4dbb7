// @system reach_observe
// The policy's view of a point-mass entity: the target offset (optionally noisy) and velocity.
#pragma once

#include "components/point_mass.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class ReachObserve final
    : public TypedSystem<Phase::observe, const PointMass, const ReachTarget, ReachObservation> {
 public:
  struct Params {
    double noise_std = 0.0;
    template <class V>
    void visit(V& v) {
      v("noise_std", noise_std, Spec("std of Gaussian noise on the observed offset, m").min(0));
    }
  };
  explicit ReachObserve(Params params) : params_(params) {}
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
