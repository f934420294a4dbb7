#include "systems/sensors/arm_sensors.h"

#include <mujoco/mujoco.h>

#include "components/arm.h"
#include "components/sim.h"
#include "engine/core/system_context.h"

namespace ohprl {
namespace {

// The shared pattern: for every entity, read its mjData and fill one component.
template <class Output, class Fill>
void sense(const SystemContext& context, const typename ArmSensor<Output>::View& data, Fill fill) {
  const MujocoScene& scene = data.template get<MujocoScene>();
  const auto states = data.template get<SimState>();
  const auto outputs = data.template get<Output>();
  context.for_each_entity([&](Entity e) { fill(scene, *states[e].data, outputs[e]); });
}

}  // namespace

void sense_joints(const MujocoScene& scene, const mjData& d, JointState& out) {
  const RobotIndex& r = scene.robot;
  for (int i = 0; i < 7; ++i) {
    out.position[i] = d.qpos[r.qpos[i]];
    out.velocity[i] = d.qvel[r.dof[i]];
    out.torque[i] = d.ctrl[r.actuator[i]];
  }
}

void sense_tcp(const MujocoScene& scene, const mjData& d, TcpState& out) {
  const int site = scene.robot.tcp_site;
  for (int k = 0; k < 3; ++k) out.position[k] = d.site_xpos[3 * site + k];
  mju_mat2Quat(out.orientation.data(), d.site_xmat + 9 * site);
  mjtNum twist[6];  // rotation first, then translation
  mj_objectVelocity(scene.model.get(), &d, mjOBJ_SITE, site, twist, 0);
  for (int k = 0; k < 3; ++k) {
    out.angular_velocity[k] = twist[k];
    out.linear_velocity[k] = twist[3 + k];
  }
}

void sense_wrench(const MujocoScene& scene, const mjData& d, FlangeWrench& out) {
  for (int k = 0; k < 3; ++k) {
    out.force[k] = d.sensordata[scene.robot.force_sensor + k];
    out.torque[k] = d.sensordata[scene.robot.torque_sensor + k];
  }
}

void sense_gripper(const MujocoScene& scene, const mjData& d, GripperState& out) {
  const RobotIndex& r = scene.robot;
  out.width = d.qpos[r.finger_qpos[0]] + d.qpos[r.finger_qpos[1]];
  out.command = d.ctrl[r.gripper_actuator] / 255.0;
}

void JointStateSensor::run(SystemContext& context, const View& data) const {
  sense<JointState>(context, data, sense_joints);
}

void TcpSensor::run(SystemContext& context, const View& data) const {
  sense<TcpState>(context, data, sense_tcp);
}

void FlangeWrenchSensor::run(SystemContext& context, const View& data) const {
  sense<FlangeWrench>(context, data, sense_wrench);
}

void GripperSensor::run(SystemContext& context, const View& data) const {
  sense<GripperState>(context, data, sense_gripper);
}

}  // namespace ohprl
