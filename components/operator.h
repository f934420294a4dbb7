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

/// What kind of correction a takeover segment gave, as the simulated operator knows it (a
/// person's device does not tell: clean). Kept with every D_p row, so that the gate's trust in
/// good and bad corrections can be compared (learner.csv's beta by kind).
///   clean     the expert's move, with the operator's everyday errors (noise, gain, rounding)
///   wrong     a plausible wrong strategy the task defines (ReferenceAction::wrong)
///   unneeded  taken over while nothing was wrong
///   novice    a learned policy's move instead of the expert's
///   late      begun later than late_after_s after the trouble began (a slow reaction, a miss)
enum class TakeoverKind : std::uint8_t { clean, wrong, unneeded, novice, late };
inline constexpr int kTakeoverKinds = 5;
/// "clean", "wrong", ... (metrics.csv's and learner.csv's column names)
[[nodiscard]] const char* takeover_kind_name(TakeoverKind kind);

/// What the operator wants this step.
struct OperatorAction {
  OHPRL_COMPONENT(OperatorAction);
  bool takeover = false;                         // true: the operator commands this step
  ArmAction action;                              // meaningful only while takeover
  TakeoverCause cause = TakeoverCause::unknown;  // while takeover: why this segment began
  TakeoverKind kind = TakeoverKind::clean;       // while takeover: what this segment gives
  // a new segment begins this step even if the last step was a takeover too (one segment
  // handed back and the next taken at once); a takeover after a step without one always begins
  // a segment, so a device that cannot say leaves it false
  bool segment_start = false;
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
  // the imperfections' memory (SimulatedOperator's knobs; all idle at their defaults)
  int trouble_steps = 0;   // consecutive steps with trouble (patience, lateness)
  int trouble_events = 0;  // the trouble under way's events so far (a stall re-counts)
  bool missed = false;     // the trouble under way's latest event was missed
  int waited = 0;          // steps from the trouble's start to this takeover
  TakeoverKind kind = TakeoverKind::clean;  // the segment under way's kind
  int unneeded_at = -1;  // the step of this episode's unneeded takeover; -1: none
  static constexpr int kLagHistory = 8;
  std::array<ArmAction, kLagHistory> recent{};  // the expert's last moves, newest at recent_head
  int recent_head = -1;                         // -1: none this episode
  int recent_count = 0;
  std::array<ArmAction, kLagHistory> recent_wrong{};  // the same for the wrong strategy
};

/// What the arbiter decided, for the transition recorder: a takeover step becomes a preference
/// tuple (s, a_p, a_w), every other step an online transition.
struct Intervention {
  OHPRL_COMPONENT(Intervention);
  bool takeover = false;
  bool segment_start = false;                    // the first step of a takeover segment
  TakeoverCause cause = TakeoverCause::unknown;  // while takeover: the operator's reason
  TakeoverKind kind = TakeoverKind::clean;       // while takeover: the correction's kind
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
