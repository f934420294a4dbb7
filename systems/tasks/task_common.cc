#include "systems/tasks/task_common.h"

#include <cmath>
#include <stdexcept>

#include "engine/math/rotation.h"

namespace ohprl {

namespace task {

int find_id(const mjModel* model, mjtObj type, const std::string& name) {
  const int id = mj_name2id(model, type, name.c_str());
  if (id < 0) throw std::invalid_argument("the scene has no object named '" + name + "'");
  return id;
}

FreeBody find_free_body(const mjModel* model, const std::string& name) {
  FreeBody out;
  out.body = find_id(model, mjOBJ_BODY, name);
  const int joint = model->body_jntadr[out.body];
  if (joint < 0 || model->jnt_type[joint] != mjJNT_FREE) {
    throw std::invalid_argument("body '" + name + "' has no free joint");
  }
  out.qpos = model->jnt_qposadr[joint];
  out.dof = model->jnt_dofadr[joint];
  return out;
}

void place(const mjModel* model, mjData* data, const FreeBody& body,
           const std::array<double, 3>& position, double yaw) {
  (void)model;
  mjtNum* q = data->qpos + body.qpos;
  q[0] = position[0];
  q[1] = position[1];
  q[2] = position[2];
  q[3] = std::cos(0.5 * yaw);
  q[4] = 0.0;
  q[5] = 0.0;
  q[6] = std::sin(0.5 * yaw);
  for (int k = 0; k < 6; ++k) data->qvel[body.dof + k] = 0.0;
}

double yaw_of(const mjData* data, int body) {
  const mjtNum* r = data->xmat + 9 * body;
  return std::atan2(r[3], r[0]);
}

void end_step(bool success, TaskEvent failure, std::int64_t time_limit, StepOutcome& outcome,
              EpisodeClock& clock, TaskStatus& status) {
  ++clock.step;
  outcome.success = success;
  outcome.reward = success ? 1.0 : 0.0;
  outcome.terminated = success || failure != TaskEvent::none;
  outcome.out_of_time = clock.step >= time_limit;
  outcome.truncated = !outcome.terminated && outcome.out_of_time;
  clock.episode_return += outcome.reward;
  status.event = success ? TaskEvent::success
                         : (failure != TaskEvent::none
                                ? failure
                                : (outcome.truncated ? TaskEvent::time_limit : TaskEvent::none));
}

void declare_expert_output(Declaration& d, const std::string& output) {
  if (output == "reference") {
    d.write<ReferenceAction>();
  } else {
    d.write<PolicyAction>();
  }
}

void store_expert_action(const SystemContext& context, const std::string& output, Entity entity,
                         const ArmAction& action, double task_to_go, const ArmAction* wrong) {
  if (output == "reference") {
    ReferenceAction& r = context.write<ReferenceAction>()[entity];
    r.action = action;
    r.task_to_go = task_to_go;
    r.has_wrong = wrong != nullptr;
    if (wrong != nullptr) r.wrong = *wrong;
  } else {
    PolicyAction& p = context.write<PolicyAction>()[entity];
    p.action = action;
    p.prior = false;
  }
}

void restart_clock(EpisodeClock& clock, bool first) {
  clock = EpisodeClock{first ? 0 : clock.episode + 1, 0, 0.0};
}

ArmAction move_toward(const TcpState& tcp, const std::array<double, 3>& position, double yaw,
                      double gripper, double gain) {
  ArmAction a;
  for (int k = 0; k < 3; ++k) a.delta_position[k] = gain * (position[k] - tcp.position[k]);
  // pointing down (180 degrees about x), then turned about world z by yaw
  const math::Quat down = math::multiply(math::from_axis_angle({0.0, 0.0, yaw}), {0, 1, 0, 0});
  const math::Vec3 error = math::orientation_error(tcp.orientation, down);
  for (int k = 0; k < 3; ++k) a.delta_rotation[k] = -gain * error[k];
  a.gripper = gripper;
  return a;
}

}  // namespace task
}  // namespace ohprl
