// @system replay_buffers
// phase:   record
// reads:   ObservationLayout (when observation_size is 0)
// creates: OnlineBuffer (D_online), PreferenceBuffer (D_p)
// params:  online_capacity, preference_capacity, observation_size, action_size, demonstrations
// Makes the two fixed-capacity rings and prefills D_p from a demonstrations file: each demo step
// becomes (s, a_p, a_w, r, d, s') with a_p the expert's action and a_w drawn from a uniform
// action prior, since no policy proposed anything then. What fills the buffers during training
// is the intervention arbiter's job. It does nothing per tick.
#pragma once

#include <cstdint>
#include <string>

#include "engine/core/system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class ReplayBuffers final : public System {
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
  void declare(Declaration& d) const override;
  void prepare(SystemContext& context) const override;
  void run(SystemContext& /*context*/) const override {}

 private:
  Params params_;
};

}  // namespace ohprl
