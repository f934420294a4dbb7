// The controller against known outcomes: the impedance law with MuJoCo physics converges from
// large offsets, holds the arm against gravity, and never commands more than the torque limits.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Dense>
#include "components/arm.h"
#include "components/sim.h"
#include "engine/core/errors.h"
#include "engine/math/rotation.h"
#include "engine/testing/system_harness.h"
#include "systems/control/cartesian_impedance.h"

#include "systems/control/opspace.h"
#include "systems/sim/mujoco_physics.h"

namespace ohprl {
namespace {

using testing::SystemHarness;
constexpr double kPi = 3.14159265358979323846;

MujocoPhysics::Params arm_scene() {
  MujocoPhysics::Params p;
  p.scene = "tasks/reach.xml";
  return p;
}

struct Tcp {
  math::Vec3 position;
  math::Quat orientation;
};

Tcp tcp_of(SystemHarness& h, Entity e = 0) {
  const mjData* d = h.component<SimState>(e).data.get();
  const int site = h.resource<MujocoScene>().robot.tcp_site;
  Tcp t;
  for (int k = 0; k < 3; ++k) t.position[k] = d->site_xpos[3 * site + k];
  mju_mat2Quat(t.orientation.data(), d->site_xmat + 9 * site);
  return t;
}

double distance(const math::Vec3& a, const math::Vec3& b) {
  return math::norm({a[0] - b[0], a[1] - b[1], a[2] - b[2]});
}

// Runs the physics with a fixed target for `ticks` control steps (0.1 s each) and checks that the
// commanded torques stay within the limits at every tick.
void run_checked(SystemHarness& h, int ticks) {
  const RobotIndex& robot = h.resource<MujocoScene>().robot;
  for (int t = 0; t < ticks; ++t) {
    h.run();
    const mjData* d = h.component<SimState>(0).data.get();
    for (int i = 0; i < 7; ++i) {
      ASSERT_LE(std::abs(d->ctrl[robot.actuator[i]]), robot.torque_limit[i] + 1e-12);
    }
  }
}

TEST(ImpedanceLaw, FifteenCentimetreOffsetsConvergeUnderTwoMillimetresWithinOneSecond) {
  const math::Vec3 offsets[] = {{0.15, 0, 0},  {0, 0.15, 0},      {0, 0, -0.15},
                                {0, -0.15, 0}, {0.1, 0.1, -0.05}, {-0.05, 0.1, 0.1}};
  for (const math::Vec3& offset : offsets) {
    auto h = SystemHarness::of<MujocoPhysics>(arm_scene());
    const Tcp home = tcp_of(h);
    ImpedanceTarget& target = h.component<ImpedanceTarget>(0);
    for (int k = 0; k < 3; ++k) target.position[k] = home.position[k] + offset[k];
    target.orientation = home.orientation;
    target.active = true;
    run_checked(h, 10);  // 1 s
    const Tcp end = tcp_of(h);
    EXPECT_LT(distance(end.position, target.position), 0.002)
        << "offset " << offset[0] << " " << offset[1] << " " << offset[2];
    EXPECT_LT(math::angle_between(end.orientation, home.orientation), 1.0 * kPi / 180);
  }
}

TEST(ImpedanceLaw, ThirtyDegreeTurnsConvergeUnderOneDegreeWithinOneSecond) {
  const math::Vec3 axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.577, 0.577, 0.577}};
  for (const math::Vec3& axis : axes) {
    auto h = SystemHarness::of<MujocoPhysics>(arm_scene());
    const Tcp home = tcp_of(h);
    ImpedanceTarget& target = h.component<ImpedanceTarget>(0);
    target.position = home.position;
    const double turn = 30.0 * kPi / 180 / math::norm(axis);
    target.orientation = math::multiply(
        math::from_axis_angle({axis[0] * turn, axis[1] * turn, axis[2] * turn}), home.orientation);
    ASSERT_NEAR(math::angle_between(target.orientation, home.orientation), 30.0 * kPi / 180, 1e-9);
    target.active = true;
    run_checked(h, 10);
    const Tcp end = tcp_of(h);
    EXPECT_LT(math::angle_between(end.orientation, target.orientation), 1.0 * kPi / 180)
        << "axis " << axis[0] << " " << axis[1] << " " << axis[2];
    EXPECT_LT(distance(end.position, home.position), 0.002);
  }
}

TEST(ImpedanceLaw, ReducedTorqueScaleIsRespectedAndStillConverges) {
  auto h = SystemHarness::of<MujocoPhysics>(arm_scene());
  h.resource<ImpedanceGains>().torque_scale = 0.3;
  const Tcp home = tcp_of(h);
  ImpedanceTarget& target = h.component<ImpedanceTarget>(0);
  target.position = {home.position[0] + 0.15, home.position[1], home.position[2]};
  target.orientation = home.orientation;
  target.active = true;
  const RobotIndex& robot = h.resource<MujocoScene>().robot;
  int saturated = 0;
  for (int t = 0; t < 20; ++t) {
    h.run();
    saturated += h.component<PhysicsStatus>(0).saturated_substeps;
    const mjData* d = h.component<SimState>(0).data.get();
    for (int i = 0; i < 7; ++i) {
      ASSERT_LE(std::abs(d->ctrl[robot.actuator[i]]), 0.3 * robot.torque_limit[i] + 1e-12);
    }
  }
  EXPECT_GT(saturated, 0) << "the offset should have needed more than 30% of the limits";
  EXPECT_LT(distance(tcp_of(h).position, target.position), 0.002);
}

TEST(ImpedanceLaw, GravityCompensationHoldsTheArmStill) {
  auto h = SystemHarness::of<MujocoPhysics>(arm_scene());
  const Tcp home = tcp_of(h);
  // inactive target: bias forces only
  h.run(10);
  EXPECT_LT(distance(tcp_of(h).position, home.position), 0.003);
  const mjData* d = h.component<SimState>(0).data.get();
  for (int i = 0; i < 7; ++i) EXPECT_LT(std::abs(d->qvel[i]), 0.02) << "joint " << i;
}

TEST(ImpedanceLaw, EntitiesAreIndependent) {
  auto h = SystemHarness::of<MujocoPhysics>(arm_scene(), 2);
  const Tcp home = tcp_of(h, 0);
  h.component<ImpedanceTarget>(1).position = {home.position[0], home.position[1] + 0.1,
                                              home.position[2]};
  h.component<ImpedanceTarget>(1).orientation = home.orientation;
  h.component<ImpedanceTarget>(1).active = true;
  h.run(10);
  EXPECT_LT(distance(tcp_of(h, 0).position, home.position), 0.003);  // entity 0 untouched
  EXPECT_NEAR(tcp_of(h, 1).position[1], home.position[1] + 0.1, 0.002);
}

// a state away from home, moving
void perturb(const mjModel* m, mjData* d, const RobotIndex& r) {
  const double dq[7] = {0.3, -0.2, 0.25, 0.3, -0.4, 0.2, 0.5};
  for (int i = 0; i < 7; ++i) {
    d->qpos[r.qpos[i]] += 0.5 * dq[i];
    d->qvel[r.dof[i]] = dq[i];
  }
  mj_forward(m, d);
}

TEST(ImpedanceLaw, ArmMassMatrixEqualsTheBlockOfMujocosFullInertia) {
  for (const char* scene : {"tasks/reach.xml", "tasks/move_sandbag.xml"}) {
    MujocoPhysics::Params p;
    p.scene = scene;
    auto h = SystemHarness::of<MujocoPhysics>(p);
    const MujocoScene& s = h.resource<MujocoScene>();
    const mjModel* m = s.model.get();
    mjData* d = h.component<SimState>(0).data.get();
    perturb(m, d, s.robot);
    std::vector<mjtNum> full(static_cast<std::size_t>(m->nv * m->nv));
    mj_fullM(m, full.data(), d->qM);
    const auto mass = arm_mass_matrix(m, d, s.robot);
    for (int i = 0; i < 7; ++i) {
      for (int j = 0; j < 7; ++j) {
        EXPECT_DOUBLE_EQ(mass(i, j), full[s.robot.dof[i] * m->nv + s.robot.dof[j]])
            << scene << " " << i << "," << j;
      }
    }
  }
}

TEST(ImpedanceLaw, PostureTorqueDoesNotAccelerateTheTcp) {
  auto h = SystemHarness::of<MujocoPhysics>(arm_scene());
  const MujocoScene& s = h.resource<MujocoScene>();
  const mjModel* m = s.model.get();
  mjData* d = h.component<SimState>(0).data.get();
  perturb(m, d, s.robot);
  ImpedanceTarget target;
  target.active = true;
  for (int k = 0; k < 3; ++k) target.position[k] = d->site_xpos[3 * s.robot.tcp_site + k] + 0.01;
  mju_mat2Quat(target.orientation.data(), d->site_xmat + 9 * s.robot.tcp_site);
  ImpedanceGains without, with;
  without.null_kp = 0.0;
  with.null_kp = 5.0;  // the posture is far: a large nullspace torque
  const OpspaceTorque a = opspace_torque(m, d, s.robot, target, without);
  const OpspaceTorque b = opspace_torque(m, d, s.robot, target, with);
  ASSERT_FALSE(a.saturated || b.saturated);
  // the difference is the nullspace torque: J M^-1 (tau_b - tau_a) must vanish
  std::vector<mjtNum> jp(static_cast<std::size_t>(3 * m->nv)), jr(jp.size());
  mj_jacSite(m, d, jp.data(), jr.data(), s.robot.tcp_site);
  Eigen::Matrix<double, 6, 7> jac;
  for (int r = 0; r < 3; ++r) {
    for (int i = 0; i < 7; ++i) {
      jac(r, i) = jp[r * m->nv + s.robot.dof[i]];
      jac(r + 3, i) = jr[r * m->nv + s.robot.dof[i]];
    }
  }
  Eigen::Matrix<double, 7, 1> delta;
  for (int i = 0; i < 7; ++i) delta(i) = b.torque[i] - a.torque[i];
  ASSERT_GT(delta.norm(), 0.1);
  const Eigen::Matrix<double, 6, 1> accel = jac * arm_mass_matrix(m, d, s.robot).llt().solve(delta);
  EXPECT_LT(accel.norm(), 1e-9 * delta.norm() + 1e-9) << accel.transpose();
}

TEST(ImpedanceLaw, ANonFiniteTargetIsReportedNotApplied) {
  auto h = SystemHarness::of<MujocoPhysics>(arm_scene());
  h.component<ImpedanceTarget>(0).active = true;
  h.component<ImpedanceTarget>(0).position = {std::nan(""), 0.0, 0.3};
  try {
    h.run();
    FAIL() << "expected the run to stop";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite torque"), std::string::npos) << e.what();
  }
}

TEST(CartesianImpedance, TargetIsTheCurrentPosePlusTheClippedDeltaInsideTheBox) {
  CartesianImpedance::Params p;
  p.max_position_step = 0.05;
  p.max_rotation_step = 0.2;
  p.workspace_low = {0.3, -0.2, 0.1};
  p.workspace_high = {0.6, 0.2, 0.5};
  auto h = SystemHarness::of<CartesianImpedance>(p, 3);
  for (Entity e = 0; e < 3; ++e) {
    h.component<TcpState>(e).position = {0.4, 0.0, 0.3};
    h.component<TcpState>(e).orientation = {0, 1, 0, 0};
  }
  h.component<ExecutedAction>(0).action = {{0.01, -0.02, 0.0}, {0, 0, 0.1}, 0.25};
  h.component<ExecutedAction>(1).action = {{0.3, 0.0, 0.4}, {0, 0, 0}, 2.0};  // too far, too wide
  h.component<TcpState>(2).position = {0.59, 0.0, 0.3};
  h.component<ExecutedAction>(2).action = {{0.04, 0.0, 0.0}, {1.0, 0, 0}, -1.0};
  h.run();

  const ImpedanceTarget& a = h.component<ImpedanceTarget>(0);
  EXPECT_NEAR(a.position[0], 0.41, 1e-12);
  EXPECT_NEAR(a.position[1], -0.02, 1e-12);
  EXPECT_NEAR(math::angle_between(a.orientation, {0, 1, 0, 0}), 0.1, 1e-9);
  EXPECT_NEAR(a.gripper_ctrl, 0.25 * 255, 1e-12);
  EXPECT_TRUE(a.active);
  // the step is clipped to 5 cm along its own direction: (0.3, 0, 0.4) -> (0.03, 0, 0.04)
  const ImpedanceTarget& b = h.component<ImpedanceTarget>(1);
  EXPECT_NEAR(b.position[0], 0.43, 1e-12);
  EXPECT_NEAR(b.position[2], 0.34, 1e-12);
  EXPECT_NEAR(b.gripper_ctrl, 255.0, 1e-12);
  // the box wins over the step, and the turn is clipped to 0.2 rad
  const ImpedanceTarget& c = h.component<ImpedanceTarget>(2);
  EXPECT_NEAR(c.position[0], 0.6, 1e-12);
  EXPECT_NEAR(math::angle_between(c.orientation, {0, 1, 0, 0}), 0.2, 1e-9);
  EXPECT_NEAR(c.gripper_ctrl, 0.0, 1e-12);
}

TEST(CartesianImpedance, GainsComeFromTheParameters) {
  CartesianImpedance::Params p;
  p.kp_position = 123.0;
  p.torque_scale = 0.5;
  auto h = SystemHarness::of<CartesianImpedance>(p, 1);
  EXPECT_DOUBLE_EQ(h.resource<ImpedanceGains>().kp_position, 123.0);
  EXPECT_DOUBLE_EQ(h.resource<ImpedanceGains>().torque_scale, 0.5);
  EXPECT_THROW(CartesianImpedance([] {
                 CartesianImpedance::Params bad;
                 bad.workspace_low = {1, 0, 0};
                 bad.workspace_high = {0, 1, 1};
                 return bad;
               }()),
               std::invalid_argument);
}

}  // namespace
}  // namespace ohprl
