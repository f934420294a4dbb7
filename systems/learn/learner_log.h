// @system learner_log
// Appends what the learner's last iteration measured (losses, temperature, entropy, the gate's
// values) to LearnerLog after every `every` learner ticks, with the environment steps run so
// far: the rows of learner.csv. With them, the gate's beta and its target on the last batch's D_p
// rows by where each came from (a demonstration, or a takeover's kind of correction: clean,
// wrong, unneeded, novice, late), the gate run once more on those rows for it.
#pragma once

#include <cstdint>

#include "components/learner.h"
#include "components/replay.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class LearnerLogSystem final
    : public TypedSystem<Phase::publish, const ActorNetwork, const CriticNetworks,
                         const ActorGradient, const GateNetwork, const Temperature,
                         const LearnerBatch, LearnerLog> {
 public:
  struct Params {
    std::int64_t every = 100;
    template <class V>
    void visit(V& v) {
      v("every", every, Spec("learner ticks between rows").min(1));
    }
  };
  explicit LearnerLogSystem(Params params) : params_(params) {}
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
