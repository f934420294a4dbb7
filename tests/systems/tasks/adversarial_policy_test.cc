// The hard limits through the whole acting loop: each task's pipeline driven by a policy whose
// every output is random, extreme (the largest double, 1e300), NaN or infinite: 1500 steps on
// Press Bell and Push Ball, 400 on Move Sand Bag (whose deformable bag, thrashed about, costs
// ten times as much a step).
// A watcher between the controller and the physics checks every step that the impedance target
// (the commanded pose) is inside the workspace box whenever the TCP is, that it is at most one
// max_position_step from the TCP, that the torques applied are within the motors' limits, and
// that the arbiter replaced (and counted) exactly the non-finite commands the policy sent; the
// simulation must not fail. (10^5 steps per task's arbiter settings, without the physics:
// tests/systems/arbiter/adversarial_commands_test.cc.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "components/arm.h"
#include "components/operator.h"
#include "components/sim.h"
#include "engine/core/system_context.h"
#include "engine/math/rotation.h"
#include "engine/pipeline/pipeline.h"
#include "engine/run/run_loop.h"
#include "systems/register_builtin.h"
#include "tests/support/adversarial_actions.h"

namespace ohprl::testing {
namespace {

constexpr double kMaxStep = 0.05;  // the base arbiter's max_position_step

// what the policy sent and the watcher saw, over one run
struct Tally {
  std::int64_t sent_non_finite = 0;
  std::int64_t steps = 0;
  std::int64_t target_outside_box = 0;  // while the TCP was inside it
  std::int64_t step_too_long = 0;
  std::int64_t torque_over_limit = 0;
  std::int64_t count_mismatch = 0;
  double longest_step = 0;
};
Tally tally;

class AdversarialPolicy final : public System {
 public:
  struct Params {
    template <class V>
    void visit(V&) {}
  };
  explicit AdversarialPolicy(Params) {}
  void declare(Declaration& d) const override { d.in_phase(Phase::decide).write<PolicyAction>(); }
  void run(SystemContext& c) const override {
    const auto actions = c.write<PolicyAction>();
    for (Entity e = 0; e < c.entities(); ++e) {
      std::mt19937_64 rng(1000003 * c.tick() + e);
      const ArmAction a = adversarial_action(rng);
      tally.sent_non_finite += all_finite(a) ? 0 : 1;
      actions[e].action = a;
    }
  }
};

class LimitsWatcher final : public System {
 public:
  struct Params {
    template <class V>
    void visit(V&) {}
  };
  explicit LimitsWatcher(Params) {}
  void declare(Declaration& d) const override {
    d.in_phase(Phase::act)
        .read<ImpedanceTarget>()
        .read<TcpState>()
        .read<JointState>()
        .read<ExecutedAction>()
        .read<WorkspaceBox>()
        .read<MujocoScene>();
  }
  void run(SystemContext& c) const override {
    const auto targets = c.read<ImpedanceTarget>();
    const auto tcps = c.read<TcpState>();
    const auto joints = c.read<JointState>();
    const auto executed = c.read<ExecutedAction>();
    const WorkspaceBox& box = c.read<WorkspaceBox>();
    const RobotIndex& robot = c.read<MujocoScene>().robot;
    std::int64_t replaced = 0;
    for (Entity e = 0; e < c.entities(); ++e) {
      ++tally.steps;
      bool tcp_inside = true, target_inside = true;
      double step2 = 0;
      for (int k = 0; k < 3; ++k) {
        const double p = tcps[e].position[k], t = targets[e].position[k];
        tcp_inside = tcp_inside && p >= box.low[k] && p <= box.high[k];
        target_inside = target_inside && t >= box.low[k] - 1e-12 && t <= box.high[k] + 1e-12;
        step2 += (t - p) * (t - p);
      }
      tally.longest_step = std::max(tally.longest_step, std::sqrt(step2));
      if (tcp_inside && !target_inside) ++tally.target_outside_box;
      if (std::sqrt(step2) > kMaxStep * (1 + 1e-9)) ++tally.step_too_long;
      for (int i = 0; i < 7; ++i) {
        if (!(std::abs(joints[e].torque[i]) <= robot.torque_limit[i] * (1 + 1e-12))) {
          ++tally.torque_over_limit;
        }
      }
      replaced += executed[e].non_finite_replaced;
    }
    if (replaced != tally.sent_non_finite) ++tally.count_mismatch;
  }
};

const SystemRegistry& adversarial_registry() {
  static const SystemRegistry registry = [] {
    SystemRegistry r;
    register_builtin_systems(r);
    r.add<AdversarialPolicy>("adversarial_policy", "random, extreme, NaN and infinite actions");
    r.add<LimitsWatcher>("limits_watcher", "checks the hard limits every step");
    return r;
  }();
  return registry;
}

void drive(const std::string& task, std::uint64_t ticks) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("ohprl-adv-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / (task + ".yaml");
  std::ofstream(file) << "include: " << OHPRL_SOURCE_DIR << "/pipelines/tasks/" << task << ".yaml\n"
                      << "run: {policy: adversary, seed: 5}\n"
                      << "policies:\n  adversary: {type: adversarial_policy}\n"
                      << "systems:\n"
                      << "  - {name: watcher, type: limits_watcher, after: [controller], "
                         "before: [physics]}\n";
  const Pipeline p = load_pipeline(file.string(), adversarial_registry());
  fs::remove_all(dir);
  tally = Tally{};
  PipelineRun run(p, nullptr);
  ASSERT_NO_THROW(run.run(ticks)) << task;
  run.finish();
  EXPECT_EQ(tally.steps, static_cast<std::int64_t>(ticks)) << task;
  EXPECT_EQ(tally.target_outside_box, 0) << task;
  EXPECT_EQ(tally.step_too_long, 0) << task << ": longest " << tally.longest_step;
  EXPECT_EQ(tally.torque_over_limit, 0) << task;
  EXPECT_EQ(tally.count_mismatch, 0) << task;
  EXPECT_GT(tally.sent_non_finite, static_cast<std::int64_t>(ticks / 2)) << task;  // many sent
}

TEST(AdversarialPolicy, PressBellKeepsItsHardLimits) {
  drive("press_bell", 1500);
}

TEST(AdversarialPolicy, PushBallKeepsItsHardLimits) {
  drive("push_ball", 1500);
}

TEST(AdversarialPolicy, MoveSandBagKeepsItsHardLimits) {
  drive("move_sandbag", 400);
}

}  // namespace
}  // namespace ohprl::testing
