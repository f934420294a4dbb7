#include "systems/human/simulated_operator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "components/arm.h"
#include "components/episode.h"
#include "components/operator.h"
#include "components/safety.h"
#include "components/sim.h"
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

// a person's version of the expert's move: scaled, biased, noisy (more so for a longer move),
// and coarse
ArmAction human_correction(const SimulatedOperator::Params& p, const ArmAction& reference,
                           RandomStream& rng) {
  ArmAction a = reference;
  const double sd = p.noise + p.noise_cv * vec(reference.delta_position).norm();
  for (std::size_t k = 0; k < 3; ++k) {
    double move = p.correction_gain * reference.delta_position[k] + p.bias[k] + sd * rng.normal();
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

// the expert's moves (and the wrong strategy's) of the last steps, for the perception lag
void remember(OperatorState& st, const ReferenceAction& reference) {
  st.recent_head = (st.recent_head + 1) % OperatorState::kLagHistory;
  st.recent[static_cast<std::size_t>(st.recent_head)] = reference.action;
  st.recent_wrong[static_cast<std::size_t>(st.recent_head)] = reference.wrong;
  st.recent_count = std::min(st.recent_count + 1, OperatorState::kLagHistory);
}

// what the operator saw `lag` steps ago (the oldest it has early in an episode)
const ArmAction& recalled(const OperatorState& st, int lag, bool wrong) {
  const int back = std::min(lag, st.recent_count - 1);
  const int slot =
      (st.recent_head - back + OperatorState::kLagHistory) % OperatorState::kLagHistory;
  return wrong ? st.recent_wrong[static_cast<std::size_t>(slot)]
               : st.recent[static_cast<std::size_t>(slot)];
}

// steps of a log-normal reaction time (median, log-sd), at least 0
int reaction_steps(double median_s, double log_sd, double dt, RandomStream& rng) {
  const double seconds = std::exp(std::log(median_s) + log_sd * rng.normal());
  return static_cast<int>(std::lround(seconds / dt));
}

}  // namespace

SimulatedOperator::SimulatedOperator(Params params) : params_(std::move(params)) {
  if (params_.max_segment < params_.min_segment) {
    throw std::invalid_argument("max_segment must be at least min_segment");
  }
  if (params_.mode != "trajectory" && (params_.wrong_prob > 0.0 || params_.perception_lag > 0 ||
                                       params_.correction_gain != 1.0 || params_.noise_cv > 0.0)) {
    throw std::invalid_argument(
        "wrong_prob, perception_lag, correction_gain and noise_cv shape trajectory corrections; "
        "safe_region mode gives none");
  }
}

bool SimulatedOperator::needs_clock() const {
  return params_.reaction_median_s > 0.0 || params_.fatigue_per_hour > 0.0 ||
         params_.late_after_s > 0.0;
}

void SimulatedOperator::declare_extra(Declaration& d) const {
  if (params_.mode == "trajectory") {
    d.read<ReferenceAction>();
  } else {
    d.read<WorkspaceMaps>();
  }
  if (needs_clock()) d.read<MujocoScene>();
}

void SimulatedOperator::run(SystemContext& context, const View& data) const {
  const auto statuses = data.get<SafetyStatus>();
  const auto proposals = data.get<PolicyAction>();
  const auto tcps = data.get<TcpState>();
  const auto clocks = data.get<EpisodeClock>();
  const auto outputs = data.get<OperatorAction>();
  const auto states = data.get<OperatorState>();
  const bool trajectory = params_.mode == "trajectory";
  const double dt = needs_clock() ? context.read<MujocoScene>().control_dt : 0.0;
  // fatigue: misses grow with the session's time
  const double miss_prob =
      std::min(1.0, params_.miss_prob + params_.fatigue_per_hour *
                                            static_cast<double>(context.tick()) * dt / 3600.0);
  context.for_each_entity([&](Entity e) {
    OperatorState& st = states[e];
    const TcpState& tcp = tcps[e];
    // the imperfections' draws; the corrections' noise keeps stream 0, so a pipeline without
    // imperfections draws exactly as before
    RandomStream draws = context.rng(e, 1);
    if (clocks[e].step == 0) {  // a new episode: nothing noticed, nothing under way
      const std::int64_t segments = st.segments;
      st = OperatorState{};
      st.segments = segments;
      st.stall_anchor = tcp.position;
      if (params_.unneeded_prob > 0.0 && draws.uniform() < params_.unneeded_prob) {
        st.unneeded_at =
            1 + static_cast<int>(draws.below(static_cast<std::uint64_t>(params_.unneeded_within)));
      }
    }
    const ReferenceAction* ref = trajectory ? &context.read<ReferenceAction>()[e] : nullptr;
    if (ref != nullptr) remember(st, *ref);
    if (ref != nullptr && params_.wrong_prob > 0.0 && !ref->has_wrong) {  // at once, not later
      throw std::runtime_error(
          "simulated_operator: wrong_prob is set, but its guide (the `reference` system: the "
          "task's expert, or a novice) defines no wrong strategy");
    }
    // progress: toward where the expert would go (trajectory), or anywhere (safe_region)
    const Eigen::Vector3d reference =
        trajectory ? vec(ref->action.delta_position) : Eigen::Vector3d::Zero();
    const double remaining = reference.norm();
    const Eigen::Vector3d travelled = vec(tcp.position) - vec(st.stall_anchor);
    const bool followed =
        params_.stall_travel > 0.0 && travelled.dot(vec(st.stall_heading)) > params_.stall_travel;
    const double to_go = trajectory ? ref->task_to_go : -1.0;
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

    // what the person notices of it: a stall after patience_steps more of it (danger is not
    // tolerated), and each event only if not missed (trouble that goes on is a new event every
    // stall_steps)
    st.trouble_steps = trouble ? st.trouble_steps + 1 : 0;
    if (!trouble) {
      st.trouble_events = 0;
      st.missed = false;
    }
    const bool danger = (params_.on_unsafe && s.unsafe) || (params_.on_imminent && s.imminent);
    const int tolerated = danger ? 0 : params_.patience_steps;
    bool noticed_now = trouble && st.trouble_steps > tolerated;
    if (noticed_now && miss_prob > 0.0) {
      const int every = params_.stall_steps > 0 ? params_.stall_steps : 10;
      const int event = 1 + (st.trouble_steps - tolerated - 1) / every;
      if (event > st.trouble_events) {
        st.trouble_events = event;
        st.missed = draws.uniform() < miss_prob;
      }
      noticed_now = !st.missed;
    }

    // what the segment under way follows: the task's wrong strategy, or the expert
    const bool follows_wrong = st.kind == TakeoverKind::wrong;
    const ArmAction* followed_move =
        trajectory ? &recalled(st, params_.perception_lag, follows_wrong) : nullptr;
    // a person hands back once the arm would do the right thing itself (as the person sees
    // it): in trajectory mode the policy's own proposal does what the segment's move does
    const bool agrees = !trajectory || acts_alike(proposals[e].action, *followed_move, params_);
    bool active = st.segment_steps > 0;
    if (active &&
        (st.segment_steps >= params_.max_segment ||
         (!params_.drive && st.segment_steps >= params_.min_segment && !trouble && agrees))) {
      active = false;  // done: hand back
      st.segment_steps = 0;
      restart_stall_count();
      // what it saw while correcting is not trouble it has yet to notice
      st.trouble_steps = trouble ? 1 : 0;
      st.trouble_events = 0;
      st.missed = false;
    }
    bool starts = false;
    if (params_.drive) {
      starts = !active;
    } else if (!active) {
      if (noticed_now) {
        // what is wrong now, the most urgent first (the enum's order: unsafe, imminent, stall)
        const TakeoverCause now = params_.on_unsafe && s.unsafe       ? TakeoverCause::unsafe
                                  : params_.on_imminent && s.imminent ? TakeoverCause::imminent
                                                                      : TakeoverCause::stall;
        if (st.reaction_left < 0) {
          st.reaction_left =
              params_.reaction_median_s > 0.0
                  ? reaction_steps(params_.reaction_median_s, params_.reaction_log_sd, dt, draws)
                  : params_.reaction_delay;
          st.noticed = now;
          // the trouble's steps before it was noticed, beyond those it chose to tolerate (a
          // miss or a slow reaction makes a segment late, patience does not)
          st.waited = st.trouble_steps - 1 - tolerated;
        } else if (now < st.noticed) {
          st.noticed = now;  // worse trouble while reacting: that is what the takeover is for
        }
      }
      if (st.reaction_left == 0) {
        st.reaction_left = -1;
        starts = true;
        st.kind = TakeoverKind::clean;
        if (params_.late_after_s > 0.0 &&
            static_cast<double>(st.waited) * dt > params_.late_after_s) {
          st.kind = TakeoverKind::late;
        }
      } else if (st.reaction_left > 0) {
        --st.reaction_left;
        ++st.waited;
      } else if (st.unneeded_at >= 0 && clocks[e].step >= st.unneeded_at) {
        if (!trouble) {  // nothing wrong: this episode's unneeded takeover
          st.unneeded_at = -1;
          starts = true;
          st.kind = TakeoverKind::unneeded;
          st.noticed = TakeoverCause::unknown;
        }
      }
    }
    if (starts) {
      active = true;
      ++st.segments;
      if (params_.drive) {
        st.kind = TakeoverKind::clean;
        st.noticed = TakeoverCause::unknown;
      }
      // a novice's guidance is the novice's, whatever else the segment is
      if (ref != nullptr && ref->novice && st.kind != TakeoverKind::unneeded) {
        st.kind = TakeoverKind::novice;
      }
      // a segment that answers trouble (or drives) may follow the wrong strategy
      if (st.kind != TakeoverKind::unneeded && params_.wrong_prob > 0.0 &&
          draws.uniform() < params_.wrong_prob) {
        st.kind = TakeoverKind::wrong;  // the guide has one: checked on every step above
      }
    }
    OperatorAction& out = outputs[e];
    out.takeover = active;
    out.cause = active ? st.noticed : TakeoverCause::unknown;
    out.kind = active ? st.kind : TakeoverKind::clean;
    out.segment_start = starts;
    if (!active) return;
    ++st.segment_steps;
    if (trajectory) {
      RandomStream rng = context.rng(e);
      const ArmAction& move = recalled(st, params_.perception_lag, st.kind == TakeoverKind::wrong);
      out.action = human_correction(params_, move, rng);
    } else {
      out.action = away_from_danger(params_, context.read<WorkspaceMaps>().entities[e].unsafe, tcp,
                                    proposals[e].action);
    }
  });
}

}  // namespace ohprl
