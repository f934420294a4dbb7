// Simulation state: one MuJoCo model per pipeline (a resource), one mjData per entity.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "engine/core/data_registry.h"

namespace ohprl {

/// Where the arm lives in the model: addresses and ids, found by name once at load time.
struct RobotIndex {
  std::array<int, 7> qpos{};             // qpos address of joint1..joint7
  std::array<int, 7> dof{};              // dof address of joint1..joint7
  std::array<int, 7> actuator{};         // motor of each joint
  std::array<double, 7> torque_limit{};  // from the motors' ctrlrange, N m
  std::array<int, 2> finger_qpos{};
  int gripper_actuator = -1;
  int tcp_site = -1;
  int arm_root = -1;  // body link0: every arm body's top-level body
  int flange_site = -1;
  int force_sensor = -1;              // sensordata address of flange_force
  int torque_sensor = -1;             // sensordata address of flange_torque
  std::vector<int> arm_index_of_dof;  // nv entries: 0..6 for the arm's dofs, -1 elsewhere
};

struct MjDataDeleter {
  void operator()(mjData* data) const noexcept { mj_deleteData(data); }
};
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

/// The loaded scene, shared read-only by every system after the physics system's prepare().
struct MujocoScene {
  OHPRL_RESOURCE(MujocoScene);
  MujocoScene(std::shared_ptr<const mjModel> model_in, std::string path_in, int substeps_in);

  std::shared_ptr<const mjModel> model;
  std::string path;         // the scene file, resolved
  int substeps = 50;        // physics steps per control step
  double control_dt = 0.1;  // s
  RobotIndex robot;         // where the arm's joints, actuators and sites are
};

/// One entity's simulator state.
struct SimState {
  OHPRL_COMPONENT(SimState);
  MjDataPtr data;
};

/// What the physics system saw during the last control step of an entity (over its substeps).
struct PhysicsStatus {
  OHPRL_COMPONENT(PhysicsStatus);
  int contacts = 0;  // after the last substep
  int max_contacts = 0;
  int max_constraints = 0;
  int overflow_substeps = 0;      // substeps whose contacts or constraints overflowed the buffers
  double max_torque_ratio = 0.0;  // max |commanded torque| / limit before clipping
  int saturated_substeps = 0;     // substeps in which some joint torque was clipped
  double max_table_force = 0.0;   // peak normal force between the arm and the table geom, N
};

/// Pose and twist of one body, world frame.
struct BodyState {
  std::array<double, 3> position{};
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};
  std::array<double, 3> linear_velocity{};
  std::array<double, 3> angular_velocity{};
};

/// The task's objects, in the order a body_state_sensor lists them.
struct ObjectStates {
  OHPRL_COMPONENT(ObjectStates);
  static constexpr int kMaxBodies = 4;
  std::array<BodyState, kMaxBodies> bodies{};
  int count = 0;
};

/// The bodies the body_state_sensor reads, by id in the scene, in ObjectStates order.
struct ObservedBodies {
  OHPRL_RESOURCE(ObservedBodies);
  std::vector<int> ids;
};

}  // namespace ohprl
