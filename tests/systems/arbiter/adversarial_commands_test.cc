// The hard limits under adversarial commands: 10^5 steps for each task's arbiter settings
// (Press Bell and Push Ball: orientation fixed, gripper closed; Move Sand Bag: yaw, gripper
// free; and everything free), each step a command drawn from random, extreme (1e300, the
// largest double), NaN and infinite values, mixed per component, at a TCP drawn inside and
// outside the workspace box, with the operator taking over half the time. Every step: the move
// is within max_position_step, the turn within max_rotation_step, the gripper in [0, 1], all
// finite; the target is in the box whenever the TCP is (and closer to it when not); a
// non-finite command is replaced (counted, exactly as many as were sent) and neither executed
// nor recorded as a_p, a_w or the policy's command. (The same commands through the physics, the
// controller and the torque limits: tests/systems/tasks/adversarial_policy_test.cc.)
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "components/arm.h"
#include "components/operator.h"
#include "engine/math/rotation.h"
#include "engine/testing/system_harness.h"
#include "systems/arbiter/intervention_arbiter.h"
#include "tests/support/adversarial_actions.h"

namespace ohprl::testing {
namespace {

constexpr int kSteps = 100000;

double distance_to_box(const Vec3& p, const WorkspaceBox& box) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double out = std::max({box.low[k] - p[k], 0.0, p[k] - box.high[k]});
    d2 += out * out;
  }
  return std::sqrt(d2);
}

void drive(const InterventionArbiter::Params& params) {
  auto h = SystemHarness::of<InterventionArbiter>(params, 1);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::int64_t sent_non_finite = 0;
  for (int step = 0; step < kSteps; ++step) {
    // a TCP anywhere from well inside the box to 10 cm outside it, any orientation
    TcpState& tcp = h.component<TcpState>(0);
    for (int k = 0; k < 3; ++k) {
      const double low = params.workspace_low[k] - 0.1, high = params.workspace_high[k] + 0.1;
      tcp.position[k] = low + (high - low) * u(rng);
    }
    const Vec3 axis = {u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
    tcp.orientation = math::from_axis_angle({3.0 * axis[0], 3.0 * axis[1], 3.0 * axis[2]});
    const bool takeover = params.with_operator && u(rng) < 0.5;
    ArmAction proposal = adversarial_action(rng);
    h.component<PolicyAction>(0).action = proposal;
    if (params.with_operator) {
      h.component<OperatorAction>(0).takeover = takeover;
      h.component<OperatorAction>(0).action = adversarial_action(rng);
    }
    const ArmAction& chosen = takeover ? h.component<OperatorAction>(0).action : proposal;
    const bool replaced = !all_finite(chosen);
    sent_non_finite += replaced ? 1 : 0;
    const double gripper_before = h.component<ExecutedAction>(0).action.gripper;
    h.run();

    const ExecutedAction& ex = h.component<ExecutedAction>(0);
    const ArmAction& a = ex.action;
    ASSERT_TRUE(all_finite(a)) << "step " << step;
    ASSERT_TRUE(all_finite(ex.commanded)) << "step " << step;
    ASSERT_LE(math::norm(a.delta_position), params.max_position_step * (1 + 1e-12)) << step;
    ASSERT_LE(math::norm(a.delta_rotation), params.max_rotation_step * (1 + 1e-12)) << step;
    ASSERT_GE(a.gripper, 0.0);
    ASSERT_LE(a.gripper, 1.0);
    const WorkspaceBox& box = h.resource<WorkspaceBox>();
    const Vec3 target = {tcp.position[0] + a.delta_position[0],
                         tcp.position[1] + a.delta_position[1],
                         tcp.position[2] + a.delta_position[2]};
    const double before = distance_to_box(tcp.position, box);
    if (before == 0.0) {
      ASSERT_LE(distance_to_box(target, box), 1e-12) << "step " << step;
    } else {
      ASSERT_LE(distance_to_box(target, box), before) << "step " << step;
    }
    ASSERT_EQ(ex.non_finite_replaced, sent_non_finite) << "step " << step;
    if (replaced) {  // held still, the gripper as it was, whatever the command's finite parts
      if (distance_to_box(tcp.position, box) == 0.0) {
        ASSERT_EQ(math::norm(a.delta_position), 0.0) << "step " << step;
      }
      if (params.orientation == "free") {
        ASSERT_EQ(math::norm(a.delta_rotation), 0.0) << "step " << step;
      }
      if (params.gripper == "free") {
        ASSERT_EQ(a.gripper, gripper_before) << "step " << step;
      }
    }
    const Intervention& rec = h.component<Intervention>(0);
    if (rec.takeover) {
      ASSERT_TRUE(all_finite(rec.preferred));
      ASSERT_TRUE(all_finite(rec.weak));
    }
  }
  // the adversary sent many of each kind
  EXPECT_GT(sent_non_finite, kSteps / 2);
  EXPECT_LT(sent_non_finite, kSteps);
}

InterventionArbiter::Params task_limits(const char* orientation, const char* gripper) {
  InterventionArbiter::Params p;  // the shipped limits: 5 cm, 0.3 rad, the base box
  p.orientation = orientation;
  p.gripper = gripper;
  p.with_operator = true;
  return p;
}

TEST(AdversarialCommands, PressBellAndPushBallLimitsHold) {
  drive(task_limits("fixed", "closed"));
}

TEST(AdversarialCommands, MoveSandBagLimitsHold) {
  drive(task_limits("yaw", "free"));
}

TEST(AdversarialCommands, FreeLimitsHoldWithoutAnOperator) {
  InterventionArbiter::Params p = task_limits("free", "binary");
  p.with_operator = false;
  p.workspace_low = {0.25, -0.35, 0.02};
  drive(p);
}

}  // namespace
}  // namespace ohprl::testing
