// @system learned_policy
// The learner's actor as the pipeline's policy: each entity's observation through the latest
// published snapshot (copied in when its version changes), `sample` drawing a ~ pi(.|s) for
// training (HIL-SERL's actor), `mean` the deterministic tanh(mu) for evaluation, `fixed_sigma`
// tanh(mu) + sigma eps, clipped (SiLRI's acting: a Gaussian of fixed width); the normalised
// action is scaled by ActionScale. Until a snapshot is published the proposal is marked
// PolicyAction::prior, so an intervention records a prior sample as a_w.
#pragma once

#include <string>

#include "components/arm.h"
#include "components/learner.h"
#include "components/operator.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

// ActingPolicy is written and Created: made in prepare() from the learner's initial actor,
// updated when a new snapshot is published
class LearnedPolicy final
    : public TypedSystem<Phase::decide, ActingPolicy, Created<ActingPolicy>, const Observation,
                         const PolicySnapshot, const ActionScale, PolicyAction> {
 public:
  struct Params {
    std::string mode = "sample";
    double sigma = 0.05;
    template <class V>
    void visit(V& v) {
      v("mode", mode,
        Spec("sample: a ~ pi(.|s), for training; mean: tanh(mu), for evaluation; fixed_sigma: "
             "tanh(mu) + sigma eps (SiLRI)")
            .one_of({"sample", "mean", "fixed_sigma"}));
      v("sigma", sigma, Spec("fixed_sigma's noise").min(0));
    }
  };
  explicit LearnedPolicy(Params params) : params_(std::move(params)) {}
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
