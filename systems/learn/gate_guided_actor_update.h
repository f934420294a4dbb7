// @system gate_guided_actor_update
// Adds lambda_pref times the gradient of mean beta(s) (||a~ - a_p|| - ||a~ - a_w||) over the
// last batch's preference states (a~ ~ pi(.|s) reparameterised, beta detached) to ActorGradient,
// beside base_rl_update's term; actor_step takes the one step. When base_rl_update kept its
// sample on this batch (learn::KeptSample), a~ is that sample on the preference columns and
// the term adds its d loss / d a~ there: one actor forward and backward serve both terms, the
// paper's combined loss with one reparameterised a~ per state. Otherwise (no base actor term:
// Without-RL) it samples a~ itself and differentiates the actor here. lambda_pref defaults to 1:
// the paper gives no value and leaves the state-dependent strength to the gate. With fixed_beta the
// term weighs every state alike and the gate is not read at all (the Fixed-beta ablation).
#pragma once

#include "components/learner.h"
#include "components/replay.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class GateGuidedActorUpdate final
    : public TypedSystem<Phase::update, const LearnerBatch, const ActorNetwork, ActorGradient> {
 public:
  struct Params {
    double lambda_pref = 1.0;
    double weak_weight = 1.0;
    double fixed_beta = -1.0;
    template <class V>
    void visit(V& v) {
      v("lambda_pref", lambda_pref, Spec("weight of the preference term").min(0));
      v("fixed_beta", fixed_beta,
        Spec("beta for every state instead of the gate's (Fixed-beta ablation: 0.5); < 0: the "
             "gate")
            .range(-1, 1));
      v("weak_weight", weak_weight,
        Spec("weight of the push away from a_w inside the term (1: the paper's loss; 0: a "
             "gated pull toward a_p alone, an ablation)")
            .range(0, 1));
    }
  };
  explicit GateGuidedActorUpdate(Params params) : params_(params) {}
  void run(SystemContext& context, const View& data) const override;

 private:
  void declare_extra(Declaration& d) const override;
  [[nodiscard]] bool gated() const { return params_.fixed_beta < 0; }
  // the term on base_rl_update's kept sample (prefs' column j is its column first + j)
  void add_to_kept_sample(SystemContext& context, ActorGradient& gradient,
                          const learn::Transitions<float>& prefs, Eigen::Index first,
                          const learn::Execution<float>& run) const;
  // the term on a sample of its own, differentiated here (no base actor term: Without-RL)
  void own_sample(SystemContext& context, const ActorNetwork& actor, ActorGradient& gradient,
                  const learn::Transitions<float>& prefs, const learn::Execution<float>& run) const;
  Params params_;
};

}  // namespace ohprl
