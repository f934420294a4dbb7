#include "systems/tasks/move_sandbag/expert.h"

#include <cmath>

#include "components/episode.h"
#include "components/sim.h"
#include "engine/core/system_context.h"
#include "systems/tasks/task_common.h"

namespace ohprl {
namespace {

constexpr double kPi = 3.14159265358979323846;

// the gripper is symmetric under a half turn: the equivalent yaw nearest zero
double grip_yaw(double yaw) {
  while (yaw > kPi / 2) yaw -= kPi;
  while (yaw < -kPi / 2) yaw += kPi;
  return yaw;
}

}  // namespace

// PolicyAction or ReferenceAction, as `output` says
void MoveSandbagExpert::declare_extra(Declaration& d) const {
  task::declare_expert_output(d, params_.output);
}

MoveSandbagExpert::Stage MoveSandbagExpert::stage_now(const Params& p, const mjtNum* bag_at,
                                                      const mjtNum* bin, bool held,
                                                      bool bag_over_bin, const TcpState& tcp,
                                                      const ExpertMemory& memory) {
  const auto stage = static_cast<Stage>(memory.phase);
  const double* x = tcp.position.data();
  const double over_bag = std::hypot(x[0] - bag_at[0], x[1] - bag_at[1]);
  const double over_bin = std::hypot(x[0] - bin[0], x[1] - bin[1]);
  // the fingers take steps to close or open: a grip or a release once begun is seen through
  if (stage == close && memory.steps_in_phase < p.close_steps) return close;
  if (stage == release && memory.steps_in_phase < p.release_steps) return release;
  if (held) {
    const double reach = stage == lower ? 3 * p.tolerance : 2 * p.tolerance;
    if (over_bin < reach) return x[2] > p.place_height + p.tolerance ? lower : release;
    return x[2] > p.travel_height - 2 * p.tolerance ? carry : lift;
  }
  if (bag_over_bin) return rise;
  // a grip that closed on nothing: up and open before the next try
  if (stage == close || (stage == regrasp && x[2] < p.travel_height - 2 * p.tolerance)) {
    return regrasp;
  }
  const double reach = stage == descend ? 3 * p.tolerance : 2 * p.tolerance;
  if (over_bag < reach) return x[2] < p.grasp_height + 0.5 * p.tolerance ? close : descend;
  return approach;
}

namespace {

// the expert's step with the bag seen `bag_shift` from where it is and the bin `bin_shift` from
// where it is (both zero: the right strategy)
ArmAction act_shifted(const MoveSandbagExpert::Params& p, const mjModel* m, const mjData* d,
                      const task::SandbagIndex& bag, const TcpState& tcp, ExpertMemory& memory,
                      const std::array<double, 2>& bag_shift,
                      const std::array<double, 2>& bin_shift) {
  using Stage = MoveSandbagExpert::Stage;
  const mjtNum* bag_at = d->xpos + 3 * bag.bag.body;
  const mjtNum* bin_at = d->mocap_pos + 3 * bag.bin_mocap;
  const std::array<double, 3> at = {bag_at[0] + bag_shift[0], bag_at[1] + bag_shift[1], bag_at[2]};
  const std::array<double, 3> bin = {bin_at[0] + bin_shift[0], bin_at[1] + bin_shift[1], bin_at[2]};
  const double yaw = grip_yaw(task::yaw_of(d, bag.bag.body));
  // the stage is read from the scene, not remembered: whoever moved the arm last (the policy,
  // the operator, this expert), a held bag is carried and a loose one is fetched
  const Stage stage = MoveSandbagExpert::stage_now(
      p, at.data(), bin.data(), task::bag_grasped(m, d, bag),
      task::over_bin(d, bag, 0.005) && at[2] < p.place_height, tcp, memory);
  if (stage != memory.phase) {
    memory.phase = stage;
    memory.steps_in_phase = 0;
  }
  ++memory.steps_in_phase;

  std::array<double, 3> goal{};
  double gripper = 1.0, turn = yaw;
  switch (stage) {
    case MoveSandbagExpert::approach:
    case MoveSandbagExpert::regrasp:
      goal = {at[0], at[1], p.travel_height};
      break;
    case MoveSandbagExpert::descend:
      goal = {at[0], at[1], p.grasp_height};
      break;
    case MoveSandbagExpert::close:
      goal = {at[0], at[1], p.grasp_height};
      gripper = 0.0;
      break;
    case MoveSandbagExpert::lift:
      goal = {tcp.position[0], tcp.position[1], p.travel_height};
      gripper = 0.0;
      break;
    case MoveSandbagExpert::carry:
      goal = {bin[0], bin[1], p.travel_height};
      gripper = 0.0;
      turn = 0.0;
      break;
    case MoveSandbagExpert::lower:
      goal = {bin[0], bin[1], p.place_height};
      gripper = 0.0;
      turn = 0.0;
      break;
    case MoveSandbagExpert::release:
      goal = {bin[0], bin[1], p.place_height};
      turn = 0.0;
      break;
    case MoveSandbagExpert::rise:  // and wait for the judge
      goal = {bin[0], bin[1], p.travel_height};
      turn = 0.0;
      break;
  }
  return task::move_toward(tcp, goal, turn, gripper, p.gain);
}

}  // namespace

ArmAction MoveSandbagExpert::act(const Params& p, const mjModel* m, const mjData* d,
                                 const task::SandbagIndex& bag, const TcpState& tcp,
                                 ExpertMemory& memory) {
  if (memory.strategy == 0) return act_shifted(p, m, d, bag, tcp, memory, {0.0, 0.0}, {0.0, 0.0});
  // toward one end of the bag (along its long axis, its body x) and one side of the bin (its
  // y: the bag lies along the bin's x after the carry's turn, with room across it)
  const double side = memory.strategy == 1 ? 1.0 : -1.0;
  const double yaw = task::yaw_of(d, bag.bag.body);
  const std::array<double, 2> grasp = {side * p.strategy_grasp_shift * std::cos(yaw),
                                       side * p.strategy_grasp_shift * std::sin(yaw)};
  return act_shifted(p, m, d, bag, tcp, memory, grasp, {0.0, side * p.strategy_place_shift});
}

ArmAction MoveSandbagExpert::act_wrong(const Params& p, const mjModel* m, const mjData* d,
                                       const task::SandbagIndex& bag, const TcpState& tcp,
                                       ExpertMemory& memory) {
  // beside the bag: across its long axis (its body x)
  const double yaw = task::yaw_of(d, bag.bag.body);
  const std::array<double, 2> beside = {-p.wrong_grasp_offset * std::sin(yaw),
                                        p.wrong_grasp_offset * std::cos(yaw)};
  // short of the bin: toward the robot's base, where the carry comes from
  const mjtNum* bin = d->mocap_pos + 3 * bag.bin_mocap;
  const double from_base = std::hypot(bin[0], bin[1]);
  const std::array<double, 2> short_of = {-p.wrong_release_short * bin[0] / from_base,
                                          -p.wrong_release_short * bin[1] / from_base};
  ExpertMemory own{memory.wrong_phase, memory.wrong_steps_in_phase, 0, 0};
  const ArmAction a = act_shifted(p, m, d, bag, tcp, own, beside, short_of);
  memory.wrong_phase = own.phase;
  memory.wrong_steps_in_phase = own.steps_in_phase;
  return a;
}

void MoveSandbagExpert::run(SystemContext& context, const View& data) const {
  const MujocoScene& scene = data.get<MujocoScene>();
  const mjModel* m = scene.model.get();
  const task::SandbagIndex bag = task::index_sandbag(m);
  const auto states = data.get<SimState>();
  const auto tcps = data.get<TcpState>();
  const auto clocks = data.get<EpisodeClock>();
  const auto memories = data.get<ExpertMemory>();
  context.for_each_entity([&](Entity e) {
    if (clocks[e].step == 0) {  // a new episode, and with several strategies its own
      memories[e] = ExpertMemory{};
      if (params_.strategies > 1) {
        memories[e].strategy =
            static_cast<int>(context.rng(e).below(static_cast<std::uint64_t>(params_.strategies)));
      }
    }
    const mjData* d = states[e].data.get();
    // what a person sees of the task: how far (across the table) the bag still is from the bin
    const mjtNum* at = d->xpos + 3 * bag.bag.body;
    const mjtNum* bin = d->mocap_pos + 3 * bag.bin_mocap;
    const double to_bin = std::hypot(bin[0] - at[0], bin[1] - at[1]);
    const ArmAction action = act(params_, m, d, bag, tcps[e], memories[e]);
    if (params_.output == "reference") {
      const ArmAction wrong = act_wrong(params_, m, d, bag, tcps[e], memories[e]);
      task::store_expert_action(context, params_.output, e, action, to_bin, &wrong);
    } else {
      task::store_expert_action(context, params_.output, e, action, to_bin);
    }
  });
}

}  // namespace ohprl
