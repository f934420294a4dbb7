// @system transition_recorder
// Turns each step into a transition and routes it: a takeover step goes to D_p as
// (s, a_p, a_w, r, d, s'), every other step to D_online as (s, a, r, d, s'), actions normalised
// by ActionScale. s is the observation the step was decided on and s' the one the observe phase
// made of the state it left (Observation::previous and ::values), so every step is stored in
// its own tick with its true s', the last step of an episode included; by default d is 1 only
// when the task is done (success): a step the time limit truncated, or a failure the judge ended
// (the table pressed too hard, a dropped bag), keeps d = 0 and bootstraps from its s' (the
// setting chosen on OHP-RL; HIL-SERL's own code ends both: ../shared/notes/baseline-audit.md). A
// failure with d = 1 is worth nothing after it, which with SAC's entropy in the backup (about
// -alpha log pi a step, negative for a narrow policy) beats going on: Move Sand Bag's policy
// learned to end its episodes on the table-force limit (docs/training-notes.md). failures_terminal
// restores d = 1 for failures, and truncation_terminal gives d = 1 at the time limit too
// (HIL-SERL's training loop stores masks = 1 - done with done true at its environment's time
// limit). Each row keeps whether it began a takeover segment (RowFlags). With takeovers_online a
// takeover step goes to D_online too (HIL-SERL).
#pragma once

#include "components/arm.h"
#include "components/episode.h"
#include "components/operator.h"
#include "components/replay.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class TransitionRecorder final
    : public TypedSystem<Phase::record, const Observation, const ExecutedAction, const Intervention,
                         const StepOutcome, const ActionScale, OnlineBuffer, PreferenceBuffer> {
 public:
  struct Params {
    bool takeovers_online = false;
    bool failures_terminal = false;
    bool truncation_terminal = false;
    template <class V>
    void visit(V& v) {
      v("takeovers_online", takeovers_online,
        Spec("a takeover step also goes to D_online (HIL-SERL: interventions in both buffers)"));
      v("failures_terminal", failures_terminal,
        Spec("a failure the judge ends is stored with d = 1, not bootstrapped (false: only a "
             "success is terminal)"));
      v("truncation_terminal", truncation_terminal,
        Spec("a step the time limit ended is stored with d = 1, not bootstrapped (HIL-SERL's "
             "masks at its time limit)"));
    }
  };
  explicit TransitionRecorder(Params params) : params_(params) {}
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
