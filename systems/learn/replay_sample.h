// @system replay_sample
// Draws one learner iteration's mini-batches, uniformly with replacement and seeded: `batches`
// of them (one per critic update), each online_fraction from D_online and the rest from D_p
// (default 1:1, 256 = 128 + 128, as RLPD and HIL-SERL). While one buffer is empty the other
// fills the whole batch. With mix: uniform the batch is drawn as from one buffer holding both
// (HACO's single replay buffer): each part in proportion to its buffer's size, rounded (a
// stratified draw: every stored row equally likely). Until the buffers hold start_after
// transitions together it draws nothing and the learner's updates skip the iteration
// (HIL-SERL's training_starts).
#pragma once

#include <cstdint>
#include <string>

#include "components/replay.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class ReplaySample final
    : public TypedSystem<Phase::sample, const OnlineBuffer, const PreferenceBuffer, LearnerBatch> {
 public:
  struct Params {
    std::int64_t batch_size = 256;
    double online_fraction = 0.5;
    std::int64_t batches = 2;
    std::int64_t start_after = 0;
    std::string mix = "fixed";
    template <class V>
    void visit(V& v) {
      v("batch_size", batch_size, Spec("transitions per batch").min(2));
      v("online_fraction", online_fraction, Spec("share drawn from D_online").range(0, 1));
      v("batches", batches,
        Spec("batches per iteration: the critic updates per actor update").min(1));
      v("start_after", start_after,
        Spec("transitions both buffers must hold before the first batch; 0: fail when empty")
            .min(0));
      v("mix", mix,
        Spec("fixed: online_fraction from D_online; uniform: in proportion to the two buffers' "
             "sizes, as one buffer (HACO)")
            .one_of({"fixed", "uniform"}));
    }
  };
  explicit ReplaySample(Params params) : params_(std::move(params)) {}
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
