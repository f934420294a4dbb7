// The operational-space (Cartesian impedance) control law, as a free function over
// (model, data): serl / gym-hil's opspace.py in C++. Called by the physics system before every
// substep's mj_step2, so the torque always uses the current state.
//
//   a   = [ kp_p (x_d - x) - kd_p v ;  -kp_r e_R - kd_r w ]      e_R: world-frame error
//   tau = J^T Lambda a + (I - J^T Jbar^T) (kp_n (q_0 - q) - kd_n dq) + bias(q, dq)
//   Lambda = (J M^-1 J^T)^-1 (pseudo-inverse near singularities), Jbar = M^-1 J^T Lambda
//
// kd = 2 * damping_ratio * sqrt(kp). tau is clipped to torque_scale times the joint limits.
#pragma once

#include <array>

#include <mujoco/mujoco.h>
#include <Eigen/Core>

#include "components/arm.h"
#include "components/sim.h"

namespace ohprl {

struct OpspaceTorque {
  std::array<double, 7> torque{};  // clipped, gravity and Coriolis included
  double max_ratio = 0.0;          // max |unclipped torque| / limit
  bool saturated = false;
  bool finite = true;  // false: the state or the target held a NaN or Inf
};

/// The arm's 7x7 block of the joint-space inertia, read from MuJoCo's sparse qM (each dof's row
/// holds itself and its ancestors) as mj_fullM does, without the nv x nv matrix.
[[nodiscard]] Eigen::Matrix<double, 7, 7> arm_mass_matrix(const mjModel* model, const mjData* data,
                                                          const RobotIndex& robot);

/// Needs position- and velocity-dependent quantities current in `data` (after mj_step1 or
/// mj_forward). Uses data's stack for the Jacobian; allocates nothing.
[[nodiscard]] OpspaceTorque opspace_torque(const mjModel* model, mjData* data,
                                           const RobotIndex& robot, const ImpedanceTarget& target,
                                           const ImpedanceGains& gains);

}  // namespace ohprl
