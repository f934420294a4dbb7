#include "systems/human/simulated_operator.h"

#include <array>
#include <cmath>
#include <stdexcept>

#include "components/arm.h"
#include "components/episode.h"
#include "components/operator.h"
#include "components/safety.h"
#include "engine/core/system_context.h"
#include "engine/math/rotation.h"

namespace ohprl {
namespace {

Eigen::Vector3d vec(const Vec3& v) {
  return {v[0], v[1], v[2]};
}

// an expert move this small means it is where it wants to be: nothing to make progress on
constexpr double kSettled = 0.002;

// the policy would do what the expert does: its move heads the same way (the cosine of their
// angle is at least `agreement`, or the expert's move is too small to say) and its gripper
// command is within `gripper_agreement` of the expert's (a grip about to be let go is not a
// policy doing the right thing)
bool acts_alike(const ArmAction& policy, const ArmAction& reference,
                const SimulatedOperator::Params& params) {
  if (std::abs(policy.gripper - reference.gripper) > params.gripper_agreement) return false;
  const Eigen::Vector3d p = vec(policy.delta_position), r = vec(reference.delta_position);
  if (r.norm() < kSettled) return true;
  if (p.norm() < 1e-9) return false;
  return p.dot(r) >= params.agreement * p.norm() * r.norm();
}

// a person's version of the expert's move: biased, noisy, and coarse
ArmAction human_correction(const SimulatedOperator::Params& p, const ArmAction& reference,
                           RandomStream& rng) {
  ArmAction a = reference;
  for (std::size_t k = 0; k < 3; ++k) {
    double move = reference.delta_position[k] + p.bias[k] + p.noise * rng.normal();
    if (p.quantum > 0) move = p.quantum * std::round(move / p.quantum);
    a.delta_position[k] = move;
  }
  return a;
}

// away from the unsafe region: straight away from its nearest point, or, where another part of
// the region lies that way (between two obstacles), whichever of a few simple moves (away, away
// and up, up, along an axis; full or half step) gains the most clearance
ArmAction away_from_danger(const SimulatedOperator::Params& p, const geometry::UnsafeGrid& grid,
                           const TcpState& tcp, const ArmAction& proposal) {
  constexpr double kLook = 0.3;
  const Eigen::Vector3d at = vec(tcp.position);
  std::uint8_t label = geometry::UnsafeGrid::kSafe;
  Eigen::Vector3d nearest = at;
  const double now = grid.clearance(at, kLook, &label, &nearest);
  Eigen::Vector3d away = at - nearest;
  if (label == geometry::UnsafeGrid::kSafe || away.norm() < 1e-9) away = Eigen::Vector3d::UnitZ();
  away.normalize();
  Eigen::Vector3d best = p.safe_step * away;
  double best_clearance = grid.clearance(at + best, kLook);
  if (best_clearance <= now) {
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    const std::array<Eigen::Vector3d, 7> directions = {(away + up).normalized(),
                                                       up,
                                                       Eigen::Vector3d::UnitX(),
                                                       -Eigen::Vector3d::UnitX(),
                                                       Eigen::Vector3d::UnitY(),
                                                       -Eigen::Vector3d::UnitY(),
                                                       -up};
    for (const Eigen::Vector3d& d : directions) {
      for (double length : {p.safe_step, 0.5 * p.safe_step}) {
        const double c = grid.clearance(at + length * d, kLook);
        if (c > best_clearance) {
          best_clearance = c;
          best = length * d;
        }
      }
    }
  }
  ArmAction a;
  a.delta_position = {best.x(), best.y(), best.z()};
  a.gripper = proposal.gripper;
  return a;
}

}  // namespace

SimulatedOperator::SimulatedOperator(Params params) : params_(std::move(params)) {
  if (params_.max_segment < params_.min_segment) {
    throw std::invalid_argument("max_segment must be at least min_segment");
  }
}

void SimulatedOperator::declare_extra(Declaration& d) const {
  if (params_.mode == "trajectory") {
    d.read<ReferenceAction>();
  } else {
    d.read<WorkspaceMaps>();
  }
}

void SimulatedOperator::run(SystemContext& context, const View& data) const {
  const auto statuses = data.get<SafetyStatus>();
  const auto proposals = data.get<PolicyAction>();
  const auto tcps = data.get<TcpState>();
  const auto clocks = data.get<EpisodeClock>();
  const auto outputs = data.get<OperatorAction>();
  const auto states = data.get<OperatorState>();
  const bool trajectory = params_.mode == "trajectory";
  context.for_each_entity([&](Entity e) {
    OperatorState& st = states[e];
    const TcpState& tcp = tcps[e];
    if (clocks[e].step == 0) {  // a new episode: nothing noticed, nothing under way
      const std::int64_t segments = st.segments;
      st = OperatorState{};
      st.segments = segments;
      st.stall_anchor = tcp.position;
    }
    // progress: toward where the expert would go (trajectory), or anywhere (safe_region)
    const Eigen::Vector3d reference =
        trajectory ? vec(context.read<ReferenceAction>()[e].action.delta_position)
                   : Eigen::Vector3d::Zero();
    const double remaining = reference.norm();
    const Eigen::Vector3d travelled = vec(tcp.position) - vec(st.stall_anchor);
    const bool followed =
        params_.stall_travel > 0.0 && travelled.dot(vec(st.stall_heading)) > params_.stall_travel;
    const double to_go = trajectory ? context.read<ReferenceAction>()[e].task_to_go : -1.0;
    const bool closer = params_.stall_progress > 0.0 && to_go >= 0.0 && st.task_to_go >= 0.0 &&
                        st.task_to_go - to_go > params_.stall_progress;
    const bool progress = trajectory ? (remaining < kSettled ||
                                        remaining < (1.0 - params_.stall_fraction) * st.remaining ||
                                        followed || closer)
                                     : travelled.norm() > params_.stall_distance;
    auto restart_stall_count = [&] {
      st.stall_anchor = tcp.position;
      st.remaining = remaining;
      const Eigen::Vector3d heading =
          remaining > 0.0 ? Eigen::Vector3d(reference / remaining) : Eigen::Vector3d::Zero();
      st.stall_heading = {heading.x(), heading.y(), heading.z()};
      st.task_to_go = to_go;
      st.stalled_steps = 0;
    };
    if (progress || clocks[e].step == 0) {
      restart_stall_count();
    } else {
      ++st.stalled_steps;
    }
    const SafetyStatus& s = statuses[e];
    const bool stalled = params_.stall_steps > 0 && st.stalled_steps >= params_.stall_steps;
    const bool trouble =
        (params_.on_unsafe && s.unsafe) || (params_.on_imminent && s.imminent) || stalled;

    // a person hands back once the arm would do the right thing itself: in trajectory mode the
    // policy's own proposal does what the expert's does
    const bool agrees =
        !trajectory ||
        acts_alike(proposals[e].action, context.read<ReferenceAction>()[e].action, params_);
    bool active = st.segment_steps > 0;
    if (active && (st.segment_steps >= params_.max_segment ||
                   (st.segment_steps >= params_.min_segment && !trouble && agrees))) {
      active = false;  // done: hand back
      st.segment_steps = 0;
      restart_stall_count();
    }
    if (!active) {
      if (trouble) {
        // what is wrong now, the most urgent first (the enum's order: unsafe, imminent, stall)
        const TakeoverCause now = params_.on_unsafe && s.unsafe       ? TakeoverCause::unsafe
                                  : params_.on_imminent && s.imminent ? TakeoverCause::imminent
                                                                      : TakeoverCause::stall;
        if (st.reaction_left < 0) {
          st.reaction_left = params_.reaction_delay;
          st.noticed = now;
        } else if (now < st.noticed) {
          st.noticed = now;  // worse trouble while reacting: that is what the takeover is for
        }
      }
      if (st.reaction_left == 0) {
        st.reaction_left = -1;
        active = true;
        ++st.segments;
      } else if (st.reaction_left > 0) {
        --st.reaction_left;
      }
    }
    OperatorAction& out = outputs[e];
    out.takeover = active;
    out.cause = active ? st.noticed : TakeoverCause::unknown;
    if (!active) return;
    ++st.segment_steps;
    if (trajectory) {
      RandomStream rng = context.rng(e);
      out.action = human_correction(params_, context.read<ReferenceAction>()[e].action, rng);
    } else {
      out.action = away_from_danger(params_, context.read<WorkspaceMaps>().entities[e].unsafe, tcp,
                                    proposals[e].action);
    }
  });
}

}  // namespace ohprl
