// @system cost_critic_update
// HACO's cost critic: one step per learner iteration on the last batch of the twin ensemble
// Qc(s, a_n) toward c + gamma (1 - d) min Qcbar(s', a'), where a_n is the policy's own action
// (the rejected a_w on D_p rows; the executed action on D_online rows and on demonstrations,
// whose a_w is a random stand-in) and the cost c is 1 - cos(a_w, a_p) on the first step of each
// takeover (0 when either action is near zero, as HACO's code), 0 elsewhere, demonstrations
// included. Then the Polyak step of its target. cost_actor_update adds +min Qc to the actor's loss.
#pragma once

#include "components/baselines.h"
#include "components/replay.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

// CostCritic is written and Created: made in prepare() from the learner's configuration
class CostCriticUpdate final
    : public TypedSystem<Phase::update, const LearnerBatch, const ActorNetwork, CostCritic,
                         Created<CostCritic>> {
 public:
  struct Params {
    double gamma = 0.97;
    double tau = 0.005;
    template <class V>
    void visit(V& v) {
      v("gamma", gamma, Spec("discount of the cost").range(0, 1));
      v("tau", tau, Spec("Polyak rate of the target cost critics").range(0, 1));
    }
  };
  explicit CostCriticUpdate(Params params) : params_(params) {}
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

/// HACO's cost of a takeover onset: 1 - cos(a_w, a_p), 0 when |a_w| |a_p| < 1e-6.
[[nodiscard]] float takeover_cost(const float* weak, const float* preferred, Eigen::Index size);

}  // namespace ohprl
