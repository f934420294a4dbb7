// @system learner_log
// Appends what the learner's last iteration measured (losses, temperature, entropy, the gate's
// values) to LearnerLog after every `every` learner ticks, with the environment steps run so
// far: the rows of learner.csv. With them, the gate's beta and its target on the last batch's D_p
// rows by where each came from (a demonstration, or a takeover's kind of correction: clean,
// wrong, unneeded, novice, late), the gate run once more on those rows for it; with `terms`, a
// baseline's own terms (SiLRI's multiplier, PVP*'s values on onsets, HACO's cost), which its
// method overlay asks for.
#pragma once

#include <cstdint>
#include <string>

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
    std::string terms = "none";
    template <class V>
    void visit(V& v) {
      v("every", every, Spec("learner ticks between rows").min(1));
      v("terms", terms,
        Spec("a baseline's own terms to log too: silri (lambda, slack, ||mu_E - mu||), pvp (Q of "
             "a_p and a_w on takeover onsets), haco (the batch's cost, the cost critic's loss)")
            .one_of({"none", "silri", "pvp", "haco"}));
    }
  };
  explicit LearnerLogSystem(Params params) : params_(std::move(params)) {}
  void run(SystemContext& context, const View& data) const override;

 private:
  void declare_extra(Declaration& d) const override;
  void baseline_terms(SystemContext& context, const LearnerBatch& batch,
                      const CriticNetworks& critic, LearnerStats& s) const;
  Params params_;
};

}  // namespace ohprl
