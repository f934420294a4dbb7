// @system pd_policy
// A proportional-derivative controller toward the target with Gaussian exploration noise,
// clipped per axis: the demo's stand-in for a learned policy.
#pragma once

#include "components/point_mass.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class PdPolicy final : public TypedSystem<Phase::decide, const ReachObservation, PointMassCommand> {
 public:
  struct Params {
    double kp = 6.0;
    double kd = 4.0;
    double max_accel = 2.0;
    double noise_std = 0.1;
    template <class V>
    void visit(V& v) {
      v("kp", kp, Spec("proportional gain, 1/s^2").min(0));
      v("kd", kd, Spec("derivative gain, 1/s").min(0));
      v("max_accel", max_accel, Spec("per-axis acceleration limit, m/s^2").above(0));
      v("noise_std", noise_std, Spec("std of Gaussian action noise, m/s^2").min(0));
    }
  };
  explicit PdPolicy(Params params) : params_(params) {}
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
