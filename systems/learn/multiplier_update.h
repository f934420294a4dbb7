// @system multiplier_update
// SiLRI's state-wise multiplier: one step of lambda(s) = softplus(h(s)) on -mean lambda(s) c(s)
// over the last batch (every state, online and D_p alike), the slack
// c(s) = ||mu_E(s) - mu(s)|| - sum sigma_E(s) - margin held fixed: lambda rises where the
// actor strays from pi_E further than pi_E's own spread, and falls where it keeps close. Its
// Adam is slow (SiLRI: 0.01 times the critic's rate, 3e-6).
#pragma once

#include "components/baselines.h"
#include "components/replay.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

// Multiplier is written and Created: made in prepare() from the learner's configuration
class MultiplierUpdate final
    : public TypedSystem<Phase::update, const LearnerBatch, const ActorNetwork,
                         const ImitationPolicy, Multiplier, Created<Multiplier>> {
 public:
  struct Params {
    double learning_rate = 3e-6;
    double margin = 0.2;
    template <class V>
    void visit(V& v) {
      v("learning_rate", learning_rate, Spec("Adam step size (SiLRI: 3e-6)").above(0));
      v("margin", margin, Spec("the constraint's slack beyond pi_E's spread (SiLRI: 0.2)"));
    }
  };
  explicit MultiplierUpdate(Params params) : params_(params) {}
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
