// @system imitation_update
// SiLRI's imitation actor pi_E, fitted by log-likelihood to D_p's preferred actions (the
// demonstrations and every intervention): `pretrain_steps` steps on its first run, then
// `steps` more whenever `every` new rows have reached D_p (SiLRI's expert_training: 50 after
// every 50), each on `batch_size` rows drawn here from D_p. It does nothing in between.
// With pretrain_actor, each of the first training's steps also takes one step of the actor on
// the same rows by the log-likelihood of a_p under N(tanh(mu(s)), actor_sigma^2 I), and the
// target actor is then copied from it (SiLRI's pretraining, nuomizai/HIL-RL@f219dfd
// learner.py:932-980): the policy starts where the demonstrations are.
#pragma once

#include <cstdint>

#include "components/baselines.h"
#include "components/replay.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

// ImitationPolicy is written and Created: made in prepare() from the learner's configuration
class ImitationUpdate final
    : public TypedSystem<Phase::update, const PreferenceBuffer, const ActorNetwork, ImitationPolicy,
                         Created<ImitationPolicy>> {
 public:
  struct Params {
    std::int64_t pretrain_steps = 500;
    std::int64_t every = 50;
    std::int64_t steps = 50;
    std::int64_t batch_size = 256;
    double learning_rate = 3e-4;
    bool pretrain_actor = false;
    double actor_sigma = 0.05;
    template <class V>
    void visit(V& v) {
      v("pretrain_steps", pretrain_steps, Spec("steps on D_p's first contents").min(0));
      v("every", every, Spec("new D_p rows between trainings").min(1));
      v("steps", steps, Spec("steps per training").min(1));
      v("batch_size", batch_size, Spec("rows per step").min(1));
      v("learning_rate", learning_rate, Spec("Adam step size").above(0));
      v("pretrain_actor", pretrain_actor,
        Spec("the actor too, by likelihood, in the first training's steps; then the target "
             "actor copied (SiLRI)"));
      v("actor_sigma", actor_sigma,
        Spec("the fixed sigma of that likelihood (SiLRI: 0.05, its acting noise)").above(0));
    }
  };
  explicit ImitationUpdate(Params params) : params_(params) {}
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  void declare_extra(Declaration& d) const override;
  void pretrain_actor_step(SystemContext& context, const learn::Transitions<float>& batch,
                           ImitationPolicy& pi) const;
  Params params_;
};

}  // namespace ohprl
