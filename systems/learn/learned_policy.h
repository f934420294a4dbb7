// @system learned_policy
// phase:   decide
// creates: ActingPolicy (the acting copy of the actor, started from the learner's initial one)
// reads:   Observation, PolicySnapshot (its architecture and initial values at prepare), ActionScale
// writes:  PolicyAction, ActingPolicy
// params:  mode
// The learner's actor as the pipeline's policy: each entity's observation through the latest
// published snapshot (copied in when its version changes), `sample` drawing a ~ pi(.|s) for
// training (HIL-SERL's actor), `mean` the deterministic tanh(mu) for evaluation; the normalised
// action is scaled by ActionScale. Until a snapshot is published the proposal is marked
// PolicyAction::prior, so an intervention records a prior sample as a_w.
#pragma once

#include <string>

#include "engine/core/system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class LearnedPolicy final : public System {
 public:
  struct Params {
    std::string mode = "sample";
    template <class V>
    void visit(V& v) {
      v("mode", mode, Spec("sample: a ~ pi(.|s), for training; mean: tanh(mu), for evaluation")
                          .one_of({"sample", "mean"}));
    }
  };
  explicit LearnedPolicy(Params params) : params_(std::move(params)) {}
  void declare(Declaration& d) const override;
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context) const override;

 private:
  Params params_;
};

}  // namespace ohprl
