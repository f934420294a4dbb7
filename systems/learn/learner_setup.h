// @system learner_setup
// Builds the learner's resources: the actor, the critic ensemble and its target, the gate, the
// temperature (each with its optimiser), the actor's gradient and the initial PolicySnapshot,
// initialised from `seed`; sizes from the pipeline's observation layout and arbiter when set to
// 0. It does nothing per tick.
#pragma once

#include <cstdint>
#include <vector>

#include "components/learner.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class LearnerSetup final
    : public TypedSystem<Phase::update, Created<ActorNetwork>, Created<CriticNetworks>,
                         Created<GateNetwork>, Created<Temperature>, Created<ActorGradient>,
                         Created<PolicySnapshot>> {
 public:
  struct Params {
    LearnerConfig config;
    template <class V>
    void visit(V& v) {
      v("observation_size", config.observation_size,
        Spec("observation vector size; 0: from the pipeline's ObservationLayout").min(0));
      v("action_size", config.action_size,
        Spec("action vector size; 0: the dimensions the pipeline's arbiter leaves to the policy")
            .min(0));
      v("hidden", config.hidden, Spec("hidden layer widths of every network"));
      v("layer_norm", config.layer_norm, Spec("LayerNorm after each hidden Dense (HIL-SERL)"));
      v("critics", config.critics, Spec("critic ensemble size").range(1, 16));
      v("actor_learning_rate", config.actor_learning_rate, Spec("Adam step size").above(0));
      v("critic_learning_rate", config.critic_learning_rate, Spec("Adam step size").above(0));
      v("gate_learning_rate", config.gate_learning_rate, Spec("Adam step size").above(0));
      v("temperature_learning_rate", config.temperature_learning_rate,
        Spec("Adam step size").above(0));
      v("initial_temperature", config.initial_temperature, Spec("alpha at the start").above(0));
      v("gradient_clip_norm", config.gradient_clip_norm,
        Spec("every network's gradient scaled to at most this norm before Adam (SiLRI: 40); "
             "0: none")
            .min(0));
      v("precision", config.precision,
        Spec("the networks' matrix products: fp32, or bf16 inputs accumulated in fp32 (weights, "
             "Adam, losses, LayerNorm and every reduction stay fp32; needs AVX-512 BF16)")
            .one_of({"fp32", "bf16"}));
      v("seed", config.seed, Spec("network initialisation seed"));
      v("batch_blocks", config.batch_blocks,
        Spec("column blocks each batch is cut into, run as parallel jobs; results depend on "
             "this, not on the worker count")
            .range(1, 64));
    }
  };
  explicit LearnerSetup(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& /*context*/, const View& /*data*/) const override {}

 private:
  void declare_extra(Declaration& d) const override;
  Params params_;
};

}  // namespace ohprl
