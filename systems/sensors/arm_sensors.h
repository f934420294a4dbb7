// The arm's sensors, one system each, all in the sense phase and all reading only the scene and
// the entity's mjData, so they may run at the same time.
//
// @system joint_state_sensor   writes JointState   (joint angles, velocities, applied torques)
// @system tcp_sensor           writes TcpState     (TCP pose and twist, world frame)
// @system flange_wrench_sensor writes FlangeWrench (force/torque sensor at the flange site)
// @system gripper_sensor       writes GripperState (finger distance, last opening command)
// each:   phase sense; reads MujocoScene, SimState; no params
#pragma once

#include "engine/core/system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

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
