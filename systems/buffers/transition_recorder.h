// @system transition_recorder
// phase:  record (after the judge, beside the reset)
// reads:  Observation, ExecutedAction, Intervention, StepOutcome, ActionScale
// writes: PendingTransition, OnlineBuffer, PreferenceBuffer
// Turns steps into transitions and routes them: a takeover step goes to D_p as
// (s, a_p, a_w, r, d, s'), every other step to D_online as (s, a, r, d, s'), actions normalised
// by ActionScale. A step's s' is the next step's observation, so each step is staged and pushed
// one tick later; a step that ends its episode is pushed at once, with d = terminated (as
// HIL-SERL's masks) and s' = s, since the next observation already belongs to the next
// episode (for a time-limit step that bootstraps from s instead of s': one step per episode).
#pragma once

#include "engine/core/system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class TransitionRecorder final : public System {
 public:
  using Params = NoParams;
  explicit TransitionRecorder(Params) {}
  void declare(Declaration& d) const override;
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context) const override;
};

}  // namespace ohprl
