// @system base_rl_update
// phase:  update
// reads:  LearnerBatch
// writes: LearnerNetworks
// params: gamma, tau, backup_entropy, target_entropy_per_dimension, step_actor
// OHP-RL's base RL update on B_base (online transitions plus the preferred transitions of D_p):
// one critic step per batch (the critic-to-actor ratio), each followed by the Polyak update of
// the target critics; then the actor's loss alpha log pi - Q on the last batch, and the
// temperature toward the target entropy. With step_actor false the actor's gradient is left for
// gate_guided_actor_update, which adds lambda_pref times its own and takes the step, so the
// actor follows L_actor + lambda_pref L_prefer-actor in one step (the paper's combined loss).
// A non-finite loss or gradient skips that step and is counted.
#pragma once

#include "engine/core/system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class BaseRlUpdate final : public System {
 public:
  struct Params {
    double gamma = 0.97;
    double tau = 0.005;
    bool backup_entropy = true;
    double target_entropy_per_dimension = -0.5;
    bool step_actor = true;
    template <class V>
    void visit(V& v) {
      v("gamma", gamma, Spec("discount (HIL-SERL 0.97)").range(0, 1));
      v("tau", tau, Spec("Polyak rate of the target critics").range(0, 1));
      v("backup_entropy", backup_entropy,
        Spec("-alpha log pi in the Bellman target (the paper's equation; HIL-SERL: false)"));
      v("target_entropy_per_dimension", target_entropy_per_dimension,
        Spec("target entropy / |A| (HIL-SERL: -1/2)"));
      v("step_actor", step_actor,
        Spec("take the actor's step here; false when gate_guided_actor_update follows"));
    }
  };
  explicit BaseRlUpdate(Params params) : params_(params) {}
  void declare(Declaration& d) const override;
  void run(SystemContext& context) const override;

 private:
  Params params_;
};

}  // namespace ohprl
