#include "systems/control/opspace.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "engine/math/rotation.h"

namespace ohprl {
namespace {

using Mat7 = Eigen::Matrix<double, 7, 7>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat67 = Eigen::Matrix<double, 6, 7>;
using Vec7 = Eigen::Matrix<double, 7, 1>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

}  // namespace

Mat7 arm_mass_matrix(const mjModel* m, const mjData* d, const RobotIndex& robot) {
  Mat7 mass = Mat7::Zero();
  for (int i = 0; i < 7; ++i) {
    int dof = robot.dof[i];
    int address = m->dof_Madr[dof];
    mass(i, i) = d->qM[address];
    for (int parent = m->dof_parentid[dof]; parent >= 0; parent = m->dof_parentid[parent]) {
      ++address;
      const int j = robot.arm_index_of_dof[static_cast<std::size_t>(parent)];
      if (j >= 0) mass(i, j) = mass(j, i) = d->qM[address];
    }
  }
  return mass;
}

namespace {

Mat6 damped_inverse(const Mat6& inverse_inertia) {
  if (std::abs(inverse_inertia.determinant()) >= 1e-2) return inverse_inertia.inverse();
  // near a singularity: pseudo-inverse with singular values below 1e-2 of the largest dropped
  Eigen::JacobiSVD<Mat6> svd(inverse_inertia, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Vec6 s = svd.singularValues();
  const double cutoff = 1e-2 * s(0);
  for (int k = 0; k < 6; ++k) s(k) = s(k) > cutoff ? 1.0 / s(k) : 0.0;
  return svd.matrixV() * s.asDiagonal() * svd.matrixU().transpose();
}

}  // namespace

OpspaceTorque opspace_torque(const mjModel* m, mjData* d, const RobotIndex& robot,
                             const ImpedanceTarget& target, const ImpedanceGains& gains) {
  Vec7 q, dq, bias;
  for (int i = 0; i < 7; ++i) {
    q(i) = d->qpos[robot.qpos[i]];
    dq(i) = d->qvel[robot.dof[i]];
    bias(i) = d->qfrc_bias[robot.dof[i]];
  }

  Vec7 tau = bias;
  if (target.active) {
    mjMARKSTACK;
    mjtNum* jacp = mj_stackAlloc(d, 3 * m->nv);
    mjtNum* jacr = mj_stackAlloc(d, 3 * m->nv);
    mj_jacSite(m, d, jacp, jacr, robot.tcp_site);
    Mat67 jac;
    for (int r = 0; r < 3; ++r) {
      for (int i = 0; i < 7; ++i) {
        jac(r, i) = jacp[r * m->nv + robot.dof[i]];
        jac(r + 3, i) = jacr[r * m->nv + robot.dof[i]];
      }
    }
    mjFREESTACK;

    const Mat7 mass = arm_mass_matrix(m, d, robot);
    const Eigen::LLT<Mat7> mass_llt(mass);
    const Eigen::Matrix<double, 7, 6> minv_jt = mass_llt.solve(jac.transpose());
    const Mat6 lambda = damped_inverse(jac * minv_jt);

    const mjtNum* x = d->site_xpos + 3 * robot.tcp_site;
    mjtNum current[4];
    mju_mat2Quat(current, d->site_xmat + 9 * robot.tcp_site);
    const math::Vec3 rotation_error = math::orientation_error(
        {current[0], current[1], current[2], current[3]}, target.orientation);
    const Vec6 twist = jac * dq;
    const double kd_p = 2.0 * gains.damping_ratio * std::sqrt(gains.kp_position);
    const double kd_r = 2.0 * gains.damping_ratio * std::sqrt(gains.kp_rotation);
    Vec6 accel;
    for (int k = 0; k < 3; ++k) {
      accel(k) = gains.kp_position * (target.position[k] - x[k]) - kd_p * twist(k);
      accel(k + 3) = -gains.kp_rotation * rotation_error[k] - kd_r * twist(k + 3);
    }
    tau += jac.transpose() * (lambda * accel);

    if (gains.null_kp > 0.0) {
      const double kd_n = 2.0 * gains.null_damping_ratio * std::sqrt(gains.null_kp);
      Vec7 posture_torque;
      for (int i = 0; i < 7; ++i) {
        posture_torque(i) = gains.null_kp * (gains.posture[i] - q(i)) - kd_n * dq(i);
      }
      const Eigen::Matrix<double, 7, 6> jbar = minv_jt * lambda;
      tau += (Mat7::Identity() - jac.transpose() * jbar.transpose()) * posture_torque;
    }
  }

  OpspaceTorque out;
  for (int i = 0; i < 7; ++i) {
    out.finite = out.finite && std::isfinite(tau(i));
    const double limit = gains.torque_scale * robot.torque_limit[i];
    out.max_ratio = std::max(out.max_ratio, std::abs(tau(i)) / robot.torque_limit[i]);
    out.saturated = out.saturated || std::abs(tau(i)) > limit;
    out.torque[i] = std::clamp(tau(i), -limit, limit);
  }
  return out;
}

}  // namespace ohprl
