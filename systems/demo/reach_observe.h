// @system reach_observe
// phase:  sense
// reads:  PointMass, ReachTarget
// writes: ReachObservation
// params: noise_std
// The policy's view of a point-mass entity: the target offset (optionally noisy) and velocity.
#pragma once

#include "engine/core/system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class ReachObserve final : public System {
 public:
  struct Params {
    double noise_std = 0.0;
    template <class V>
    void visit(V& v) {
      v("noise_std", noise_std, Spec("std of Gaussian noise on the observed offset, m").min(0));
    }
  };
  explicit ReachObserve(Params params) : params_(params) {}
  void declare(Declaration& d) const override;
  void run(SystemContext& context) const override;

 private:
  Params params_;
};

}  // namespace ohprl
