#include "systems/tasks/move_sandbag/expert.h"

#include <cmath>

#include "components/episode.h"
#include "components/sim.h"
#include "engine/core/system_context.h"
#include "systems/tasks/task_common.h"

namespace ohprl {
namespace {

constexpr double kPi = 3.14159265358979323846;

double distance(const TcpState& tcp, const std::array<double, 3>& goal) {
  return std::sqrt(std::pow(goal[0] - tcp.position[0], 2) + std::pow(goal[1] - tcp.position[1], 2) +
                   std::pow(goal[2] - tcp.position[2], 2));
}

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

ArmAction MoveSandbagExpert::act(const Params& p, const mjModel* m, const mjData* d,
                                 const task::SandbagIndex& bag, const TcpState& tcp,
                                 ExpertMemory& memory) {
  const mjtNum* at = d->xpos + 3 * bag.bag.body;
  const mjtNum* bin = d->mocap_pos + 3 * bag.bin_mocap;
  const double yaw = grip_yaw(task::yaw_of(d, bag.bag.body));
  const bool held = task::bag_grasped(m, d, bag);
  auto next = [&](int stage) {
    memory.phase = stage;
    memory.steps_in_phase = 0;
  };
  ++memory.steps_in_phase;

  // a grasp lost on the way starts over
  if ((memory.phase == lift || memory.phase == carry) && !held && memory.steps_in_phase > 2) {
    next(approach);
  }
  std::array<double, 3> goal{};
  double gripper = 1.0, turn = yaw;
  switch (memory.phase) {
    case approach:
      goal = {at[0], at[1], p.travel_height};
      if (distance(tcp, goal) < 2 * p.tolerance) next(descend);
      break;
    case descend:
      goal = {at[0], at[1], p.grasp_height};
      if (std::abs(tcp.position[2] - p.grasp_height) < 0.5 * p.tolerance) next(close);
      break;
    case close:
      goal = {at[0], at[1], p.grasp_height};
      gripper = 0.0;
      if (memory.steps_in_phase >= p.close_steps) next(lift);
      break;
    case lift:
      goal = {tcp.position[0], tcp.position[1], p.travel_height};
      gripper = 0.0;
      if (tcp.position[2] > p.travel_height - 2 * p.tolerance) next(carry);
      break;
    case carry:
      goal = {bin[0], bin[1], p.travel_height};
      gripper = 0.0;
      turn = 0.0;
      if (distance(tcp, goal) < 2 * p.tolerance) next(lower);
      break;
    case lower:
      goal = {bin[0], bin[1], p.place_height};
      gripper = 0.0;
      turn = 0.0;
      if (std::abs(tcp.position[2] - p.place_height) < p.tolerance) next(release);
      break;
    case release:
      goal = {bin[0], bin[1], p.place_height};
      turn = 0.0;
      if (memory.steps_in_phase >= p.release_steps) next(rise);
      break;
    default:  // rise and wait for the judge
      goal = {bin[0], bin[1], p.travel_height};
      turn = 0.0;
      break;
  }
  return task::move_toward(tcp, goal, turn, gripper, p.gain);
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
    if (clocks[e].step == 0) memories[e] = ExpertMemory{};  // a new episode
    task::store_expert_action(context, params_.output, e,
                              act(params_, m, states[e].data.get(), bag, tcps[e], memories[e]));
  });
}

}  // namespace ohprl
