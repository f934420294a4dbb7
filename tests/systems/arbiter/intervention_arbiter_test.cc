#include "systems/arbiter/intervention_arbiter.h"

#include <gtest/gtest.h>

#include "components/arm.h"
#include "components/episode.h"
#include "components/operator.h"
#include "engine/math/rotation.h"
#include "engine/testing/system_harness.h"

namespace ohprl::testing {
namespace {

InterventionArbiter::Params limits(bool with_operator) {
  InterventionArbiter::Params p;
  p.max_position_step = 0.02;
  p.max_rotation_step = 0.1;
  p.with_operator = with_operator;
  return p;
}

TEST(InterventionArbiter, ExecutesThePolicyWithinTheHardLimits) {
  auto h = SystemHarness::of<InterventionArbiter>(limits(false), 2);
  for (Entity e = 0; e < 2; ++e) h.component<TcpState>(e).position = {0.5, 0.0, 0.2};
  h.component<PolicyAction>(0).action = {{0.01, 0.0, -0.01}, {0.0, 0.05, 0.0}, 0.7};
  h.component<PolicyAction>(1).action = {{0.3, 0.4, 0.0}, {0.0, 0.0, 1.0}, 3.0};
  h.run();
  const ArmAction& a = h.component<ExecutedAction>(0).action;
  EXPECT_DOUBLE_EQ(a.delta_position[2], -0.01);
  EXPECT_DOUBLE_EQ(a.delta_rotation[1], 0.05);
  EXPECT_DOUBLE_EQ(a.gripper, 0.7);
  const ArmAction& b = h.component<ExecutedAction>(1).action;
  EXPECT_NEAR(math::norm(b.delta_position), 0.02, 1e-12);
  EXPECT_NEAR(b.delta_position[0] / b.delta_position[1], 0.75, 1e-12);  // same direction
  EXPECT_NEAR(math::norm(b.delta_rotation), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(b.gripper, 1.0);
  // a policy's transition keeps its command itself: the limits belong to its environment
  EXPECT_EQ(h.component<ExecutedAction>(1).commanded.delta_position,
            h.component<PolicyAction>(1).action.delta_position);
  EXPECT_DOUBLE_EQ(h.component<ExecutedAction>(1).commanded.gripper, 3.0);
  EXPECT_FALSE(h.component<Intervention>(0).takeover);
  EXPECT_DOUBLE_EQ(h.resource<ActionScale>().position, 0.02);
}

TEST(InterventionArbiter, ABinaryGripperOpensFullyOrClosesFully) {
  InterventionArbiter::Params p = limits(false);
  p.gripper = "binary";
  auto h = SystemHarness::of<InterventionArbiter>(p, 4);
  const double commands[4] = {0.45, 0.55, -2.0, 0.5};
  for (Entity e = 0; e < 4; ++e) {
    h.component<TcpState>(e).position = {0.5, 0.0, 0.2};
    h.component<PolicyAction>(e).action = {{0.01, 0.0, 0.0}, {}, commands[e]};
  }
  h.run();
  EXPECT_DOUBLE_EQ(h.component<ExecutedAction>(0).action.gripper, 0.0);  // a hesitant close grips
  EXPECT_DOUBLE_EQ(h.component<ExecutedAction>(1).action.gripper, 1.0);
  EXPECT_DOUBLE_EQ(h.component<ExecutedAction>(2).action.gripper, 0.0);
  EXPECT_DOUBLE_EQ(h.component<ExecutedAction>(3).action.gripper, 0.0);  // the middle closes
  EXPECT_TRUE(h.resource<ActionScale>().learned[6]);  // still the learner's to command
  EXPECT_DOUBLE_EQ(h.component<ExecutedAction>(0).commanded.gripper, 0.45);
}

TEST(InterventionArbiter, ABinaryGripperHoldsForCommandsInsideItsBand) {
  InterventionArbiter::Params p = limits(false);
  p.gripper = "binary";
  p.gripper_hold_band = 0.5;
  auto h = SystemHarness::of<InterventionArbiter>(p, 1);
  h.component<TcpState>(0).position = {0.5, 0.0, 0.2};
  const auto step = [&](double command) {
    h.component<PolicyAction>(0).action = {{0.0, 0.0, 0.0}, {}, command};
    h.run();
    ++h.component<EpisodeClock>(0).step;
    return h.component<ExecutedAction>(0).action.gripper;
  };
  EXPECT_DOUBLE_EQ(step(0.6), 1.0);  // an episode's first step thresholds
  EXPECT_DOUBLE_EQ(step(0.3), 1.0);  // inside the band: still open
  EXPECT_DOUBLE_EQ(step(0.74), 1.0);
  EXPECT_DOUBLE_EQ(step(0.2), 0.0);  // below it: closes
  EXPECT_DOUBLE_EQ(step(0.7), 0.0);  // a held bag is not let go by a hesitant command
  EXPECT_DOUBLE_EQ(step(0.5), 0.0);
  EXPECT_DOUBLE_EQ(step(0.9), 1.0);       // above it: opens
  h.component<EpisodeClock>(0).step = 0;  // a new episode: no last step to keep
  EXPECT_DOUBLE_EQ(step(0.4), 0.0);
  p.gripper = "free";
  EXPECT_THROW(InterventionArbiter{p}, std::invalid_argument);
}

TEST(InterventionArbiter, KeepsTheTargetInTheWorkspaceBox) {
  auto h = SystemHarness::of<InterventionArbiter>(limits(false));
  h.component<TcpState>(0).position = {0.79, 0.0, 0.01};  // box: x <= 0.8, z >= 0.005
  h.component<PolicyAction>(0).action = {{0.015, 0.0, -0.015}, {}, 1.0};
  h.run();
  const ArmAction& a = h.component<ExecutedAction>(0).action;
  EXPECT_NEAR(a.delta_position[0], 0.01, 1e-12);
  EXPECT_NEAR(a.delta_position[2], -0.005, 1e-12);
}

TEST(InterventionArbiter, ATakeoverExecutesTheOperatorAndRecordsThePreferenceTuple) {
  auto h = SystemHarness::of<InterventionArbiter>(limits(true));
  h.component<TcpState>(0).position = {0.5, 0.0, 0.2};
  const ArmAction policy{{0.01, 0.01, 0.0}, {0.0, 0.0, 0.02}, 1.0};
  h.component<PolicyAction>(0).action = policy;
  std::vector<bool> starts;
  for (int t = 0; t < 4; ++t) {
    OperatorAction& op = h.component<OperatorAction>(0);
    op.takeover = t >= 1 && t <= 2;           // steps 1 and 2 are one segment
    op.action = {{0.0, 0.0, 0.05}, {}, 0.0};  // up, fast: the step limit applies to it too
    op.cause = TakeoverCause::stall;          // what the operator says it took over for
    h.run();
    const Intervention& rec = h.component<Intervention>(0);
    const ArmAction& executed = h.component<ExecutedAction>(0).action;
    EXPECT_EQ(rec.takeover, op.takeover) << t;
    EXPECT_EQ(rec.cause, op.takeover ? TakeoverCause::stall : TakeoverCause::unknown) << t;
    starts.push_back(rec.segment_start);
    if (!op.takeover) {
      EXPECT_DOUBLE_EQ(executed.delta_position[0], policy.delta_position[0]);
      continue;
    }
    EXPECT_NEAR(executed.delta_position[2], 0.02, 1e-12);
    EXPECT_DOUBLE_EQ(executed.gripper, 0.0);
    EXPECT_EQ(rec.preferred.delta_position, executed.delta_position);  // a_p: as executed
    EXPECT_EQ(rec.weak.delta_position, policy.delta_position);         // a_w: the proposal
  }
  EXPECT_EQ(starts, (std::vector<bool>{false, true, false, false}));
}

// the operator's kind of correction reaches the record, and a segment handed back and taken
// again at once (the operator says so) begins a new one though no step came between
TEST(InterventionArbiter, RecordsTheCorrectionsKindAndASegmentTheOperatorBeginsAtOnce) {
  auto h = SystemHarness::of<InterventionArbiter>(limits(true));
  h.component<TcpState>(0).position = {0.5, 0.0, 0.2};
  const std::vector<TakeoverKind> kinds = {TakeoverKind::clean, TakeoverKind::wrong,
                                           TakeoverKind::wrong, TakeoverKind::unneeded};
  const std::vector<bool> operator_starts = {true, true, false, true};
  std::vector<bool> starts;
  for (std::size_t t = 0; t < kinds.size(); ++t) {
    OperatorAction& op = h.component<OperatorAction>(0);
    op.takeover = true;
    op.kind = kinds[t];
    op.segment_start = operator_starts[t];
    h.run();
    EXPECT_EQ(h.component<Intervention>(0).kind, kinds[t]) << t;
    starts.push_back(h.component<Intervention>(0).segment_start);
  }
  EXPECT_EQ(starts, operator_starts);
  h.component<OperatorAction>(0).takeover = false;
  h.run();
  EXPECT_EQ(h.component<Intervention>(0).kind, TakeoverKind::clean);  // nobody taking over
}

TEST(InterventionArbiter, BeforeThePolicyExistsTheWeakActionIsAPriorSample) {
  auto h = SystemHarness::of<InterventionArbiter>(limits(true));
  h.component<TcpState>(0).position = {0.5, 0.0, 0.2};
  h.component<PolicyAction>(0) = PolicyAction{{{0.0, 0.0, 0.0}, {}, 1.0}, /*prior=*/true};
  h.component<OperatorAction>(0) = OperatorAction{true, {{0.0, 0.0, 0.01}, {}, 1.0}};
  double spread = 0;
  for (int t = 0; t < 50; ++t) {
    h.run();
    const ArmAction& w = h.component<Intervention>(0).weak;
    for (double x : w.delta_position) {
      EXPECT_LE(std::abs(x), 0.02 + 1e-12);
      spread = std::max(spread, std::abs(x));
    }
    EXPECT_GE(w.gripper, 0.0);
    EXPECT_LE(w.gripper, 1.0);
  }
  EXPECT_GT(spread, 0.015);  // uniform over the whole range, not the (zero) proposal
}

TEST(InterventionArbiter, HeldOrientationAndGripperIgnoreTheCommandAndLeaveTheMoveToLearn) {
  InterventionArbiter::Params p = limits(true);
  p.orientation = "fixed";
  p.gripper = "closed";
  auto h = SystemHarness::of<InterventionArbiter>(p);
  TcpState& tcp = h.component<TcpState>(0);
  tcp.position = {0.5, 0.0, 0.2};
  // pointing down, then tilted 0.05 rad about world y
  tcp.orientation = math::multiply(math::from_axis_angle({0.0, 0.05, 0.0}), {0.0, 1.0, 0.0, 0.0});
  const ArmAction command{{0.01, 0.0, 0.0}, {0.0, 0.0, 0.08}, 0.9};
  h.component<PolicyAction>(0).action = command;
  h.run();
  const ExecutedAction& a = h.component<ExecutedAction>(0);
  EXPECT_NEAR(a.action.delta_rotation[0], 0.0, 1e-9);  // straight back, not the commanded yaw
  EXPECT_NEAR(a.action.delta_rotation[1], -0.05, 1e-9);
  EXPECT_NEAR(a.action.delta_rotation[2], 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(a.action.gripper, 0.0);
  EXPECT_DOUBLE_EQ(a.action.delta_position[0], 0.01);             // the move is the command's
  EXPECT_EQ(a.commanded.delta_position, command.delta_position);  // the command as it was
  EXPECT_EQ(a.commanded.delta_rotation, command.delta_rotation);
  EXPECT_DOUBLE_EQ(a.commanded.gripper, 0.9);

  OperatorAction& op = h.component<OperatorAction>(0);  // a_p is the operator's action as executed
  op.takeover = true;
  op.action = {{0.0, 0.0, -0.01}, {0.0, 0.0, -0.3}, 0.2};
  h.run();
  const Intervention& rec = h.component<Intervention>(0);
  const ArmAction& executed = h.component<ExecutedAction>(0).action;
  EXPECT_EQ(rec.preferred.delta_position, executed.delta_position);
  EXPECT_EQ(rec.preferred.delta_rotation, executed.delta_rotation);  // held: back to down
  EXPECT_NEAR(rec.preferred.delta_rotation[1], -0.05, 1e-9);
  EXPECT_DOUBLE_EQ(rec.preferred.gripper, 0.0);
  EXPECT_DOUBLE_EQ(executed.gripper, 0.0);
  // the learner is left the move alone
  EXPECT_EQ(h.resource<ActionScale>().learned_size(), 3);
  EXPECT_FALSE(h.resource<ActionScale>().learned[6]);
}

TEST(InterventionArbiter, HeldYawKeepsTheToolDownAndTurnsItAboutTheVerticalAsCommanded) {
  InterventionArbiter::Params p = limits(false);
  p.orientation = "yaw";
  auto h = SystemHarness::of<InterventionArbiter>(p);
  TcpState& tcp = h.component<TcpState>(0);
  tcp.position = {0.5, 0.0, 0.2};
  // pointing down at yaw 0.4, then tilted 0.03 rad about world y
  const math::Quat down_at_yaw =
      math::multiply(math::from_axis_angle({0.0, 0.0, 0.4}), {0.0, 1.0, 0.0, 0.0});
  tcp.orientation = math::multiply(math::from_axis_angle({0.0, 0.03, 0.0}), down_at_yaw);
  // the command asks for a roll, a pitch and a yaw of 0.05 (the roll and pitch are held)
  h.component<PolicyAction>(0).action = {{0.0, 0.0, 0.0}, {0.2, -0.2, 0.05}, 0.5};
  h.run();
  const math::Vec3 turn = h.component<ExecutedAction>(0).action.delta_rotation;
  const math::Quat after = math::multiply(math::from_axis_angle(turn), tcp.orientation);
  const math::Quat expected =
      math::multiply(math::from_axis_angle({0.0, 0.0, 0.45}), {0.0, 1.0, 0.0, 0.0});
  EXPECT_LT(math::angle_between(after, expected), 1e-3);  // the tilt moves the heading a little
  EXPECT_LE(math::norm(turn), p.max_rotation_step + 1e-12);

  // a yaw beyond the step limit is cut to it
  tcp.orientation = down_at_yaw;
  h.component<PolicyAction>(0).action.delta_rotation = {0.0, 0.0, -5.0};
  h.run();
  const math::Vec3 cut = h.component<ExecutedAction>(0).action.delta_rotation;
  EXPECT_NEAR(cut[2], -p.max_rotation_step, 1e-9);
  EXPECT_NEAR(cut[0], 0.0, 1e-9);
  EXPECT_NEAR(cut[1], 0.0, 1e-9);
  // across the half turn: from yaw 3.1 a turn of +0.08 is that, not the long way round
  tcp.orientation = math::multiply(math::from_axis_angle({0.0, 0.0, 3.1}), {0.0, 1.0, 0.0, 0.0});
  h.component<PolicyAction>(0).action.delta_rotation = {0.0, 0.0, 0.08};
  h.run();
  const math::Vec3 across = h.component<ExecutedAction>(0).action.delta_rotation;
  EXPECT_NEAR(across[0], 0.0, 1e-9);
  EXPECT_NEAR(across[1], 0.0, 1e-9);
  EXPECT_NEAR(across[2], 0.08, 1e-9);
  // the learner chooses the move, the yaw and the gripper
  const ActionScale& scale = h.resource<ActionScale>();
  EXPECT_EQ(scale.learned_size(), 5);
  EXPECT_FALSE(scale.learned[3]);
  EXPECT_FALSE(scale.learned[4]);
  EXPECT_TRUE(scale.learned[5]);
}

TEST(ActionSpace, OnlyTheLearnedDimensionsArePacked) {
  ActionScale scale{0.05, 0.3};
  scale.learned = {true, true, true, false, false, false, false};
  double packed[kActionSize] = {9, 9, 9, 9, 9, 9, 9};
  to_learned({{0.025, -0.05, 0.01}, {0.1, 0.0, 0.0}, 0.0}, scale, packed);
  EXPECT_DOUBLE_EQ(packed[0], 0.5);
  EXPECT_DOUBLE_EQ(packed[1], -1.0);
  EXPECT_DOUBLE_EQ(packed[2], 0.2);
  EXPECT_DOUBLE_EQ(packed[3], 9.0);  // nothing written past the learned dimensions
  const ArmAction back = from_learned(packed, scale);
  EXPECT_DOUBLE_EQ(back.delta_position[1], -0.05);
  EXPECT_DOUBLE_EQ(back.delta_rotation[0], 0.0);  // held: left for the arbiter
  EXPECT_DOUBLE_EQ(back.gripper, 0.5);
}

TEST(ActionSpace, NormalisedActionsRoundTripAndClip) {
  const ActionScale scale{0.05, 0.3};
  const ArmAction a{{0.01, -0.05, 0.02}, {0.3, 0.0, -0.15}, 0.25};
  std::array<double, kActionSize> n{};
  to_normalized(a, scale, n);
  const std::array<double, kActionSize> expected = {0.2, -1.0, 0.4, 1.0, 0.0, -0.5, -0.5};
  for (int k = 0; k < kActionSize; ++k) EXPECT_NEAR(n[k], expected[k], 1e-15) << k;
  const ArmAction back = from_normalized(n.data(), scale);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(back.delta_position[k], a.delta_position[k], 1e-15);
    EXPECT_NEAR(back.delta_rotation[k], a.delta_rotation[k], 1e-15);
  }
  EXPECT_NEAR(back.gripper, 0.25, 1e-15);
  to_normalized({{1.0, 0, 0}, {}, 2.0}, scale, n);
  EXPECT_EQ(n[0], 1.0);
  EXPECT_EQ(n[6], 1.0);
}

}  // namespace
}  // namespace ohprl::testing
