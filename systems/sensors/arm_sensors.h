// The arm's sensors, one system each, all in the observe phase and all reading only the scene
// and the entity's mjData, so they may run at the same time.
//
// @system joint_state_sensor   joint angles, velocities, applied torques
// @system tcp_sensor           TCP pose and twist, world frame
// @system flange_wrench_sensor force/torque sensor at the flange site
// @system gripper_sensor       finger distance, last opening command
#pragma once

#include <mujoco/mujoco.h>

#include "components/arm.h"
#include "components/sim.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

/// What each sensor reads from one mjData, as free functions over (scene, data): tests and tools
/// take a reading of a state without a pipeline.
void sense_joints(const MujocoScene& scene, const mjData& data, JointState& out);
void sense_tcp(const MujocoScene& scene, const mjData& data, TcpState& out);
void sense_wrench(const MujocoScene& scene, const mjData& data, FlangeWrench& out);
void sense_gripper(const MujocoScene& scene, const mjData& data, GripperState& out);

/// What every arm sensor declares: it reads the scene and the entities' mjData and writes Output.
template <class Output>
using ArmSensor = TypedSystem<Phase::observe, const MujocoScene, const SimState, Output>;

class JointStateSensor final : public ArmSensor<JointState> {
 public:
  using Params = NoParams;
  explicit JointStateSensor(Params) {}
  void run(SystemContext& context, const View& data) const override;
};

class TcpSensor final : public ArmSensor<TcpState> {
 public:
  using Params = NoParams;
  explicit TcpSensor(Params) {}
  void run(SystemContext& context, const View& data) const override;
};

class FlangeWrenchSensor final : public ArmSensor<FlangeWrench> {
 public:
  using Params = NoParams;
  explicit FlangeWrenchSensor(Params) {}
  void run(SystemContext& context, const View& data) const override;
};

class GripperSensor final : public ArmSensor<GripperState> {
 public:
  using Params = NoParams;
  explicit GripperSensor(Params) {}
  void run(SystemContext& context, const View& data) const override;
};

}  // namespace ohprl
