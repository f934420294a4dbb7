// @system novice_reference
// A trained policy as the simulated operator's guide in place of the task's expert (RLIF's weak
// experts; ../shared/notes/operator-models.md, K9): a checkpoint's published actor
// (`snapshot.actor`, of this pipeline's learner architecture) acts on each entity's observation,
// by its mean action or a sample, and writes that as ReferenceAction marked `novice`, so that the
// operator's corrections are the novice's and every segment it gives is of kind novice. Its own
// success is the checkpoint's evaluation (`ohprl eval CHECKPOINT`). It replaces the task's
// expert as `reference`: a pipeline disables that one and orders the operator after this.
#pragma once

#include <string>

#include "components/arm.h"
#include "components/learner.h"
#include "components/operator.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

/// The novice's network and scratch (apart from the learner's acting copy).
struct NovicePolicy {
  OHPRL_RESOURCE(NovicePolicy);
  explicit NovicePolicy(const LearnerConfig& config) : acting(config) {}
  ActingPolicy acting;
  std::string checkpoint;  // where its weights came from
};

class NoviceReference final
    : public TypedSystem<Phase::decide, NovicePolicy, Created<NovicePolicy>, const Observation,
                         const PolicySnapshot, const ActionScale, ReferenceAction> {
 public:
  struct Params {
    std::string checkpoint;
    std::string mode = "mean";
    template <class V>
    void visit(V& v) {
      v("checkpoint", checkpoint,
        Spec("a training run's checkpoint.safetensors (or its directory) whose published actor "
             "is the novice")
            .required());
      v("mode", mode,
        Spec("mean: tanh(mu), the novice's best guess; sample: a ~ pi(.|s)")
            .one_of({"mean", "sample"}));
    }
  };
  explicit NoviceReference(Params params) : params_(std::move(params)) {}
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
