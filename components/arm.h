// The arm's commands and sensor readings. Actions are in physical units: a 6-D delta pose in the
// world frame (metres, axis-angle radians) and a gripper opening in [0, 1] (0 closed, 1 open).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "engine/core/data_registry.h"

namespace ohprl {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // w, x, y, z (MuJoCo's order)

/// One control step's command.
struct ArmAction {
  Vec3 delta_position{};  // m, world frame
  Vec3 delta_rotation{};  // axis * angle, rad, world frame
  double gripper = 1.0;   // 0 closed .. 1 open
};

/// What the policy proposes.
struct PolicyAction {
  OHPRL_COMPONENT(PolicyAction);
  ArmAction action;
  bool prior = false;  // no trained policy yet: the proposal says nothing (a_w is drawn instead)
};

/// What the task's scripted expert would do: the simulated operator's corrections start here.
struct ReferenceAction {
  OHPRL_COMPONENT(ReferenceAction);
  ArmAction action;
  // how far the task's object still is from where it must go, m, as a person watching sees it
  // (Push Ball: the ball from the goal); negative: this expert does not say
  double task_to_go = -1.0;
  // a plausible wrong correction the task defines (its expert's mistaken strategy: the bell's
  // rim, the ball from the wrong side, a grasp beside the bag), for an operator that sometimes
  // takes over with it (SimulatedOperator's wrong_prob); has_wrong false: this expert has none
  ArmAction wrong;
  bool has_wrong = false;
  // the guide is a learned novice (novice_reference), not the task's expert: every correction
  // the operator gives from it is of kind novice
  bool novice = false;
};

/// What the arm executes (the arbiter's choice, within the hard limits).
struct ExecutedAction {
  OHPRL_COMPONENT(ExecutedAction);
  ArmAction action;
  // What a policy's transition stores: its command as it was (the hard limits are part of the
  // environment it acts in, so the critic never has to guess what an over-long command would
  // have done). An operator's or an expert's stores `action`, as executed (the paper's a_p).
  ArmAction commanded;
  // Commands with a NaN or an infinity the arbiter replaced by holding still, this run: never
  // executed, never stored.
  std::int64_t non_finite_replaced = 0;
};

/// The arm's rest posture: TCP above the table, pointing down (rad).
inline constexpr std::array<double, 7> kHomePosture = {0.0, -0.785, 0.0, -2.35, 0.0, 1.57, 0.785};

/// Gains of the Cartesian impedance law (systems/control/opspace.h), made by the controller
/// system from its parameters and applied by the physics system in every substep.
struct ImpedanceGains {
  OHPRL_RESOURCE(ImpedanceGains);
  double kp_position = 200.0;  // 1/s^2
  double kp_rotation = 200.0;  // 1/s^2
  double damping_ratio = 1.0;
  double null_kp = 0.5;  // posture stiffness in the nullspace, N m/rad
  double null_damping_ratio = 1.0;
  std::array<double, 7> posture = kHomePosture;  // nullspace target, rad
  double torque_scale = 1.0;  // fraction of the joint torque limits the law may use
};

/// The controller's set-point for the physics substeps of one control step.
struct ImpedanceTarget {
  OHPRL_COMPONENT(ImpedanceTarget);
  Vec3 position{};
  Quat orientation{1.0, 0.0, 0.0, 0.0};
  double gripper_ctrl = 255.0;  // the gripper actuator's command, 0 closed .. 255 open
  bool active = false;          // false: gravity and Coriolis compensation only (the arm may drift)
};

struct JointState {
  OHPRL_COMPONENT(JointState);
  std::array<double, 7> position{};
  std::array<double, 7> velocity{};
  std::array<double, 7> torque{};  // last applied actuator torque
};

/// Tool centre point pose and twist in the world frame.
struct TcpState {
  OHPRL_COMPONENT(TcpState);
  Vec3 position{};
  Quat orientation{1.0, 0.0, 0.0, 0.0};
  Vec3 linear_velocity{};
  Vec3 angular_velocity{};
};

/// Force and torque the arm exerts on the hand at the flange, in the flange frame (MuJoCo's
/// force/torque sensors at the flange site): at rest it holds up the hand, so its weight reads as
/// an upward force.
struct FlangeWrench {
  OHPRL_COMPONENT(FlangeWrench);
  Vec3 force{};
  Vec3 torque{};
};

struct GripperState {
  OHPRL_COMPONENT(GripperState);
  double width = 0.0;    // distance between the fingers, m
  double command = 1.0;  // last opening command, 0 .. 1
};

/// The policy's input: named features concatenated (layout in ObservationLayout).
/// The observation vector, written in the observe phase from the state the step left: `values`
/// is the latest (s' after a step; a new episode's first observation after a reset), which the
/// next decision reads; `previous` the one the step was decided on (s). Both sized once, in the
/// builder's prepare().
struct Observation {
  OHPRL_COMPONENT(Observation);
  std::vector<double> values;
  std::vector<double> previous;
};

/// Where each feature sits in Observation::values; fixed when the pipeline is built.
struct ObservationLayout {
  OHPRL_RESOURCE(ObservationLayout);
  struct Feature {
    std::string name;
    std::size_t offset = 0;
    std::size_t size = 0;
    double scale = 1.0;  // the sensor reading times this
  };
  std::vector<Feature> features;
  std::size_t size = 0;
};

}  // namespace ohprl
