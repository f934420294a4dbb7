// The arm's sensors, one system each, all in the sense phase and all reading only the scene and
// the entity's mjData, so they may run at the same time.
//
// @system joint_state_sensor   writes JointState   (joint angles, velocities, applied torques)
// @system tcp_sensor           writes TcpState     (TCP pose and twist, world frame)
// @system flange_wrench_sensor writes FlangeWrench (force/torque sensor at the flange site)
// @system gripper_sensor       writes GripperState (finger distance, last opening command)
// each:   phase sense; reads MujocoScene, SimState; no params
#pragma once

#include <mujoco/mujoco.h>

#include "components/arm.h"
#include "components/sim.h"
#include "engine/core/system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

/// What each sensor reads from one mjData, for whoever needs a reading outside the sense phase
/// (the reward features read the state a step left, in the judge phase).
void sense_joints(const MujocoScene& scene, const mjData& data, JointState& out);
void sense_tcp(const MujocoScene& scene, const mjData& data, TcpState& out);
void sense_wrench(const MujocoScene& scene, const mjData& data, FlangeWrench& out);
void sense_gripper(const MujocoScene& scene, const mjData& data, GripperState& out);

class JointStateSensor final : public System {
 public:
  using Params = NoParams;
  explicit JointStateSensor(Params) {}
  void declare(Declaration& d) const override;
  void run(SystemContext& context) const override;
};

class TcpSensor final : public System {
 public:
  using Params = NoParams;
  explicit TcpSensor(Params) {}
  void declare(Declaration& d) const override;
  void run(SystemContext& context) const override;
};

class FlangeWrenchSensor final : public System {
 public:
  using Params = NoParams;
  explicit FlangeWrenchSensor(Params) {}
  void declare(Declaration& d) const override;
  void run(SystemContext& context) const override;
};

class GripperSensor final : public System {
 public:
  using Params = NoParams;
  explicit GripperSensor(Params) {}
  void declare(Declaration& d) const override;
  void run(SystemContext& context) const override;
};

}  // namespace ohprl
