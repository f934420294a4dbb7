// The operator (a simulated person, or one at a SpaceMouse) and the interventions the arbiter
// records, plus the normalised action space the learner and the buffers use.
#pragma once

#include <array>
#include <cstdint>

#include "components/arm.h"
#include "engine/core/data_registry.h"

namespace ohprl {

/// Why a takeover began, as far as the operator that took over can say: the simulated one
/// knows what it noticed; a person's device does not tell (unknown).
/// The known causes in order of urgency (the simulated operator keeps the most urgent it saw).
enum class TakeoverCause : std::uint8_t { unknown, unsafe, imminent, stall };

/// What the operator wants this step.
struct OperatorAction {
  OHPRL_COMPONENT(OperatorAction);
  bool takeover = false;                         // true: the operator commands this step
  ArmAction action;                              // meaningful only while takeover
  TakeoverCause cause = TakeoverCause::unknown;  // while takeover: why this segment began
};

/// The operator's own judgement of the state, for reward labels (a success key held).
struct OperatorLabel {
  OHPRL_COMPONENT(OperatorLabel);
  bool success_held = false;
};

/// The simulated operator's memory between ticks (systems keep none themselves).
struct OperatorState {
  OHPRL_COMPONENT(OperatorState);
  int reaction_left = -1;     // steps until a noticed problem becomes a takeover; -1: none noticed
  int segment_steps = 0;      // steps of the takeover under way; 0: not taking over
  int stalled_steps = 0;      // consecutive steps with too little progress
  Vec3 stall_anchor{};        // TCP position when the stall count last restarted
  double remaining = 0.0;     // trajectory: the expert's remaining move then
  Vec3 stall_heading{};       // trajectory: the expert's direction then (unit, or zero)
  double task_to_go = -1.0;   // trajectory: the task's distance to go then (ReferenceAction)
  std::int64_t segments = 0;  // takeovers started this run
  TakeoverCause noticed = TakeoverCause::unknown;  // what the reaction under way is to
};

/// What the arbiter decided, for the transition recorder: a takeover step becomes a preference
/// tuple (s, a_p, a_w), every other step an online transition.
struct Intervention {
  OHPRL_COMPONENT(Intervention);
  bool takeover = false;
  bool segment_start = false;                    // the first step of a takeover segment
  TakeoverCause cause = TakeoverCause::unknown;  // while takeover: the operator's reason
  ArmAction preferred;  // a_p: the executed operator action (within the hard limits)
  ArmAction weak;       // a_w: the policy's proposal, or a prior sample before it exists
};

/// A full normalised action is 7 numbers in [-1, 1]: the TCP move and turn scaled by the
/// arbiter's largest step, then the gripper opening mapped from [0, 1]. The learner sees only the
/// dimensions the arbiter leaves to the commander (ActionScale::learned): a task whose arbiter
/// holds the orientation and the gripper is learned as 3 numbers, the move.
inline constexpr int kActionSize = 7;

struct ActionScale {
  OHPRL_RESOURCE(ActionScale);
  double position = 0.05;  // m per unit
  double rotation = 0.3;   // rad per unit
  std::array<bool, kActionSize> learned{true, true, true, true, true, true, true};
  [[nodiscard]] int learned_size() const noexcept {
    int n = 0;
    for (bool b : learned) n += b ? 1 : 0;
    return n;
  }
};

/// The box the TCP's target stays in, as the arbiter enforces it (the unsafe check predicts
/// motion inside it).
struct WorkspaceBox {
  OHPRL_RESOURCE(WorkspaceBox);
  Vec3 low{0.25, -0.35, 0.005};
  Vec3 high{0.8, 0.35, 0.5};
};

/// Normalises (and clips to [-1, 1]) an arm action.
void to_normalized(const ArmAction& action, const ActionScale& scale,
                   std::array<double, kActionSize>& out);
/// The arm action of a normalised one (clipped to [-1, 1] first).
[[nodiscard]] ArmAction from_normalized(const double* normalized, const ActionScale& scale);

/// The learned dimensions of a normalised action, packed: `out` gets scale.learned_size() values.
void to_learned(const ArmAction& action, const ActionScale& scale, double* out);
/// The arm action of packed learned dimensions; the held ones are left at 0 (the arbiter sets
/// them).
[[nodiscard]] ArmAction from_learned(const double* learned, const ActionScale& scale);

}  // namespace ohprl
