// Each arm sensor alone on an mjData set by hand, against MuJoCo's own quantities and known
// physics.
#include "systems/sensors/arm_sensors.h"

#include <gtest/gtest.h>

#include <cmath>

#include "components/arm.h"
#include "tests/systems/tasks/scene_fixture.h"

namespace ohprl::testing {
namespace {

constexpr const char* kScene = "tasks/reach.xml";

mjData* data_of(SystemHarness& h, Entity e = 0) {
  return h.component<SimState>(e).data.get();
}

TEST(JointStateSensor, ReadsAnglesVelocitiesAndTorques) {
  auto h = harness_on_scene<JointStateSensor>(kScene, {}, 2);
  const RobotIndex& r = h->resource<MujocoScene>().robot;
  mjData* d = data_of(*h, 1);
  for (int i = 0; i < 7; ++i) {
    d->qpos[r.qpos[i]] = 0.1 * i;
    d->qvel[r.dof[i]] = -0.2 * i;
    d->ctrl[r.actuator[i]] = 1.5 * i;
  }
  h->run();
  const JointState& s = h->component<JointState>(1);
  for (int i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(s.position[i], 0.1 * i);
    EXPECT_DOUBLE_EQ(s.velocity[i], -0.2 * i);
    EXPECT_DOUBLE_EQ(s.torque[i], 1.5 * i);
  }
  EXPECT_DOUBLE_EQ(h->component<JointState>(0).position[3], kHomePosture[3]);
}

TEST(TcpSensor, PoseIsTheSiteAndTheTwistMatchesFiniteDifferences) {
  auto h = harness_on_scene<TcpSensor>(kScene);
  const MujocoScene& scene = h->resource<MujocoScene>();
  const mjModel* m = scene.model.get();
  mjData* d = data_of(*h);
  const double qvel[7] = {0.3, -0.2, 0.1, 0.25, -0.4, 0.2, 0.5};
  for (int i = 0; i < 7; ++i) d->qvel[scene.robot.dof[i]] = qvel[i];
  mj_forward(m, d);
  h->run();
  const TcpState s = h->component<TcpState>(0);
  const int site = scene.robot.tcp_site;
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(s.position[k], d->site_xpos[3 * site + k]);

  // central difference of the site's position and orientation along qvel
  const double dt = 1e-6;
  std::vector<mjtNum> q0(d->qpos, d->qpos + m->nq);
  auto site_at = [&](double t, double* pos, double* quat) {
    mju_copy(d->qpos, q0.data(), m->nq);
    mj_integratePos(m, d->qpos, d->qvel, t);
    mj_kinematics(m, d);
    for (int k = 0; k < 3; ++k) pos[k] = d->site_xpos[3 * site + k];
    mju_mat2Quat(quat, d->site_xmat + 9 * site);
  };
  double p1[3], p2[3], q1[4], q2[4];
  site_at(dt, p2, q2);
  site_at(-dt, p1, q1);
  for (int k = 0; k < 3; ++k) {
    const double fd = (p2[k] - p1[k]) / (2 * dt);
    EXPECT_NEAR(s.linear_velocity[k], fd, 1e-6 * std::max(1.0, std::abs(fd))) << "axis " << k;
  }
  // world-frame angular velocity: q2 * conj(q1) ~ exp(w * 2 dt)
  double c1[4], dq[4], w[3];
  mju_negQuat(c1, q1);
  mju_mulQuat(dq, q2, c1);
  mju_quat2Vel(w, dq, 2 * dt);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.angular_velocity[k], w[k], 1e-5) << "axis " << k;
}

TEST(FlangeWrenchSensor, HeldStillItCarriesTheHandsWeight) {
  auto h = harness_on_scene<FlangeWrenchSensor>(kScene);
  const mjModel* m = h->resource<MujocoScene>().model.get();
  mjData* d = data_of(*h);
  // hold the arm: apply exactly the bias forces, so nothing accelerates
  mj_forward(m, d);
  mju_copy(d->qfrc_applied, d->qfrc_bias, m->nv);
  mj_forward(m, d);
  ASSERT_LT(mju_norm(d->qacc, m->nv), 1e-3);
  h->run();
  const FlangeWrench& w = h->component<FlangeWrench>(0);
  const int hand = mj_name2id(m, mjOBJ_BODY, "hand");
  const double weight = m->body_subtreemass[hand] * 9.81;
  EXPECT_NEAR(std::hypot(w.force[0], w.force[1], w.force[2]), weight, 0.02 * weight);
  // in the world frame: vertical, pointing up
  const mjtNum* r = d->site_xmat + 9 * h->resource<MujocoScene>().robot.flange_site;
  double world[3];
  for (int k = 0; k < 3; ++k)
    world[k] = r[3 * k] * w.force[0] + r[3 * k + 1] * w.force[1] + r[3 * k + 2] * w.force[2];
  EXPECT_NEAR(world[2], 1.0 * weight, 0.02 * weight)
      << world[0] << " " << world[1] << " " << world[2];
  EXPECT_LT(std::hypot(world[0], world[1]), 0.02 * weight);
}

TEST(GripperSensor, WidthIsTheSumOfTheFingerOpenings) {
  auto h = harness_on_scene<GripperSensor>(kScene);
  const RobotIndex& r = h->resource<MujocoScene>().robot;
  mjData* d = data_of(*h);
  d->qpos[r.finger_qpos[0]] = 0.01;
  d->qpos[r.finger_qpos[1]] = 0.015;
  d->ctrl[r.gripper_actuator] = 127.5;
  h->run();
  EXPECT_DOUBLE_EQ(h->component<GripperState>(0).width, 0.025);
  EXPECT_DOUBLE_EQ(h->component<GripperState>(0).command, 0.5);
}

}  // namespace
}  // namespace ohprl::testing
