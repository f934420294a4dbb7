#include "systems/arbiter/intervention_arbiter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "components/arm.h"
#include "components/operator.h"
#include "engine/core/system_context.h"
#include "engine/math/rotation.h"

namespace ohprl {
namespace {

bool finite(const ArmAction& a) {
  for (std::size_t k = 0; k < 3; ++k) {
    if (!std::isfinite(a.delta_position[k]) || !std::isfinite(a.delta_rotation[k])) return false;
  }
  return std::isfinite(a.gripper);
}

// the tool pointing down: 180 degrees about x (the experts' orientation at yaw 0)
constexpr math::Quat kPointingDown{0.0, 1.0, 0.0, 0.0};

// the turn about world z of a tool pointing (about) down: the heading of its x axis
double yaw_of(const math::Quat& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return std::atan2(2.0 * (x * y + w * z), 1.0 - 2.0 * (y * y + z * z));
}

// the rotation that brings `current` to pointing down, turned by `yaw` about world z
math::Vec3 turn_to_down(const math::Quat& current, double yaw) {
  const math::Quat target = math::multiply(math::from_axis_angle({0.0, 0.0, yaw}), kPointingDown);
  math::Vec3 turn = math::orientation_error(current, target);
  for (double& x : turn) x = -x;
  return turn;
}

}  // namespace

InterventionArbiter::InterventionArbiter(Params params)
    : params_(std::move(params)),
      hold_orientation_(params_.orientation != "free"),
      learn_yaw_(params_.orientation == "yaw"),
      held_gripper_(params_.gripper == "open"     ? 1.0
                    : params_.gripper == "closed" ? 0.0
                                                  : -1.0),
      binary_gripper_(params_.gripper == "binary") {
  if (params_.gripper_hold_band > 0.0 && !binary_gripper_) {
    throw std::invalid_argument("gripper_hold_band: only a binary gripper holds (gripper is '" +
                                params_.gripper + "')");
  }
  for (std::size_t k = 0; k < 3; ++k) {
    if (params_.workspace_high[k] <= params_.workspace_low[k]) {
      throw std::invalid_argument("workspace_high must be above workspace_low on every axis");
    }
  }
}

void InterventionArbiter::declare_extra(Declaration& d) const {
  if (params_.with_operator) d.read<OperatorAction>();
}

void InterventionArbiter::prepare(SystemContext& context) const {
  ActionScale& scale = context.emplace<ActionScale>(
      ActionScale{params_.max_position_step, params_.max_rotation_step});
  // what the arbiter holds itself is not the learner's to choose
  if (hold_orientation_) scale.learned[3] = scale.learned[4] = false;
  if (hold_orientation_ && !learn_yaw_) scale.learned[5] = false;
  if (held_gripper_ >= 0.0) scale.learned[6] = false;
  WorkspaceBox& box = context.emplace<WorkspaceBox>();
  for (std::size_t k = 0; k < 3; ++k) {
    box.low[k] = params_.workspace_low[k];
    box.high[k] = params_.workspace_high[k];
  }
}

void InterventionArbiter::run(SystemContext& context, const View& data) const {
  const ActionScale& scale = data.get<ActionScale>();
  const WorkspaceBox& box = data.get<WorkspaceBox>();
  const auto proposals = data.get<PolicyAction>();
  const auto tcps = data.get<TcpState>();
  const auto clocks = data.get<EpisodeClock>();
  const auto executed = data.get<ExecutedAction>();
  const auto interventions = data.get<Intervention>();
  context.for_each_entity([&](Entity e) {
    const OperatorAction* op = params_.with_operator ? &context.read<OperatorAction>()[e] : nullptr;
    const bool takeover = op != nullptr && op->takeover;
    ArmAction a = takeover ? op->action : proposals[e].action;
    ArmAction& out = executed[e].action;
    if (!finite(a)) {  // hold still, the gripper as it was
      a = ArmAction{};
      a.gripper = out.gripper;
      ++executed[e].non_finite_replaced;
    }
    out.delta_position = math::clamp_norm(a.delta_position, params_.max_position_step);
    for (std::size_t k = 0; k < 3; ++k) {  // the target stays in the box
      const double p = tcps[e].position[k], target = p + out.delta_position[k];
      if (target < box.low[k]) out.delta_position[k] = box.low[k] - p;
      if (target > box.high[k]) out.delta_position[k] = box.high[k] - p;
    }
    // from outside the box (contact pushed it there) the way back is a step at a time too
    out.delta_position = math::clamp_norm(out.delta_position, params_.max_position_step);
    out.delta_rotation = math::clamp_norm(a.delta_rotation, params_.max_rotation_step);
    const double last_gripper = out.gripper;  // what the last step executed
    out.gripper = std::clamp(a.gripper, 0.0, 1.0);
    if (binary_gripper_) {
      const double half_band = params_.gripper_hold_band / 2;
      const bool hold = clocks[e].step > 0 && std::abs(out.gripper - 0.5) <= half_band;
      out.gripper = hold ? last_gripper : (out.gripper > 0.5 ? 1.0 : 0.0);
    }
    executed[e].commanded = a;
    // the whole way back to down, within the step limit (with "yaw", a large tilt to undo shares
    // that limit with the commanded yaw, and a_p records the yaw as executed)
    if (hold_orientation_) {
      const double yaw = learn_yaw_
                             ? yaw_of(tcps[e].orientation) + std::clamp(a.delta_rotation[2],
                                                                        -params_.max_rotation_step,
                                                                        params_.max_rotation_step)
                             : 0.0;
      out.delta_rotation =
          math::clamp_norm(turn_to_down(tcps[e].orientation, yaw), params_.max_rotation_step);
    }
    if (held_gripper_ >= 0.0) out.gripper = held_gripper_;

    Intervention& record = interventions[e];
    record.segment_start = takeover && (!record.takeover || op->segment_start);
    record.takeover = takeover;
    record.cause = takeover ? op->cause : TakeoverCause::unknown;
    record.kind = takeover ? op->kind : TakeoverKind::clean;
    if (!takeover) return;
    record.preferred = out;
    if (proposals[e].prior) {
      RandomStream rng = context.rng(e);
      double sample[kActionSize];
      for (double& x : sample) x = rng.uniform(-1.0, 1.0);
      record.weak = from_normalized(sample, scale);
    } else if (finite(proposals[e].action)) {
      record.weak = proposals[e].action;
    } else {
      record.weak = ArmAction{};  // a non-finite proposal is not stored either
      record.weak.gripper = out.gripper;
    }
  });
}

}  // namespace ohprl
