// @system replay_buffers
// Makes the two fixed-capacity rings and prefills D_p from a demonstrations file: each demo step
// becomes (s, a_p, a_w, r, d, s') with a_p the expert's action and a_w drawn from a uniform
// action prior, since no policy proposed anything then. What fills the buffers during training
// is the intervention arbiter's job. It does nothing per tick.
#pragma once

#include <cstdint>
#include <string>

#include "components/replay.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class ReplayBuffers final
    : public TypedSystem<Phase::record, Created<OnlineBuffer>, Created<PreferenceBuffer>> {
 public:
  struct Params {
    std::int64_t online_capacity = 200000;
    std::int64_t preference_capacity = 200000;
    std::int64_t observation_size = 0;
    std::int64_t action_size = 7;
    std::string demonstrations;
    template <class V>
    void visit(V& v) {
      v("online_capacity", online_capacity, Spec("D_online transitions (HIL-SERL: 200000)").min(1));
      v("preference_capacity", preference_capacity, Spec("D_p tuples").min(1));
      v("observation_size", observation_size,
        Spec("observation vector size; 0: from the pipeline's ObservationLayout").min(0));
      v("action_size", action_size,
        Spec("action vector size; 0: the dimensions the pipeline's arbiter leaves to the policy")
            .min(0));
      v("demonstrations", demonstrations, Spec("file that prefills D_p; empty: none"));
    }
  };
  explicit ReplayBuffers(Params params) : params_(std::move(params)) {}
  void prepare(SystemContext& context) const override;
  void run(SystemContext& /*context*/, const View& /*data*/) const override {}

 private:
  void declare_extra(Declaration& d) const override;
  Params params_;
};

}  // namespace ohprl
