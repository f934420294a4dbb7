// @system base_rl_update
// OHP-RL's base RL update on B_base (online transitions plus the preferred transitions of D_p):
// one critic step per batch (the critic-to-actor ratio), each followed by the Polyak update of
// the target critics; then the gradient of the actor's loss alpha log pi - Q on the last batch,
// added to ActorGradient (actor_step takes the step, after gate_guided_actor_update has added
// lambda_pref times its own: the paper's combined loss in one step), and the temperature's step
// toward the target entropy. A non-finite loss or gradient skips that step and is counted.
#pragma once

#include "components/learner.h"
#include "components/replay.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class BaseRlUpdate final : public TypedSystem<Phase::update, const LearnerBatch, const ActorNetwork,
                                              CriticNetworks, ActorGradient, Temperature> {
 public:
  struct Params {
    double gamma = 0.97;
    double tau = 0.005;
    bool backup_entropy = true;
    double target_entropy_per_dimension = -0.5;
    template <class V>
    void visit(V& v) {
      v("gamma", gamma, Spec("discount (HIL-SERL 0.97)").range(0, 1));
      v("tau", tau, Spec("Polyak rate of the target critics").range(0, 1));
      v("backup_entropy", backup_entropy,
        Spec("-alpha log pi in the Bellman target (the paper's equation; HIL-SERL: false)"));
      v("target_entropy_per_dimension", target_entropy_per_dimension,
        Spec("target entropy / |A| (HIL-SERL: -1/2)"));
    }
  };
  explicit BaseRlUpdate(Params params) : params_(params) {}
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
