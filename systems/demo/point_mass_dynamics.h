// @system point_mass_dynamics
// Semi-implicit Euler for a unit point mass with viscous damping, inside a square arena whose
// walls stop the mass.
#pragma once

#include "components/point_mass.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class PointMassDynamics final : public TypedSystem<Phase::act, const PointMassCommand, PointMass> {
 public:
  struct Params {
    double dt = 0.05;
    double damping = 0.1;
    double arena_half_size = 1.0;
    template <class V>
    void visit(V& v) {
      v("dt", dt, Spec("time step, s").above(0).max(1));
      v("damping", damping, Spec("viscous damping, 1/s").min(0));
      v("arena_half_size", arena_half_size, Spec("walls at +/- this, m").above(0));
    }
  };
  explicit PointMassDynamics(Params params) : params_(params) {}
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
