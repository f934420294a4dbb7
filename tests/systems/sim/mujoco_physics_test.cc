#include "systems/sim/mujoco_physics.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "components/arm.h"
#include "components/sim.h"
#include "engine/testing/system_harness.h"
#include "systems/sim/mujoco_scene.h"

namespace ohprl {
namespace {

namespace fs = std::filesystem;

// A scratch directory whose robots/ and tasks/ link to the real assets, so test scenes written
// there can include the arm (MuJoCo 2.2.2 resolves includes relative to the model's directory).
class ScratchAssets : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ohprl-assets-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* sub : {"robots", "tasks"}) {
      fs::create_directory_symlink(fs::path(assets_directory()) / sub, dir_ / sub);
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string scene(const std::string& name, const std::string& xml) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << xml;
    return path.string();
  }

  fs::path dir_;
};

constexpr const char* kHead = R"(<mujoco>
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicit"/>
)";

TEST_F(ScratchAssets, ABadSceneIsAClearErrorAtConstruction) {
  MujocoPhysics::Params p;
  p.scene = scene("broken.xml", std::string(kHead) + "<worldbody><geom type='sphere'></worldbody>");
  try {
    MujocoPhysics physics(p);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cannot load scene"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("broken.xml"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists("MUJOCO_LOG.TXT"));
}

TEST_F(ScratchAssets, AMissingSceneNamesWhereItLooked) {
  MujocoPhysics::Params p;
  p.scene = "tasks/no_such_scene.xml";
  try {
    MujocoPhysics physics(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no scene file"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("OHPRL_ASSETS"), std::string::npos) << e.what();
  }
}

TEST_F(ScratchAssets, ASceneWithoutTheArmNamesWhatIsMissing) {
  MujocoPhysics::Params p;
  p.scene =
      scene("empty.xml", std::string(kHead) +
                             "<worldbody><geom type='plane' size='1 1 1'/></worldbody></mujoco>");
  try {
    MujocoPhysics physics(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no joint named 'joint1'"), std::string::npos) << e.what();
  }
}

TEST_F(ScratchAssets, ControlPeriodMustBeAWholeNumberOfTimesteps) {
  MujocoPhysics::Params p;
  p.scene = "tasks/reach.xml";
  p.control_dt = 0.0105;
  EXPECT_THROW(MujocoPhysics{p}, std::invalid_argument);
  p.control_dt = 0.05;
  EXPECT_EQ(MujocoPhysics(p).substeps(), 25);
}

TEST_F(ScratchAssets, MujocoErrorsBecomeExceptionsWithoutALogFile) {
  auto model = load_scene(resolve_asset("tasks/reach.xml"));
  MjDataPtr data(mj_makeData(model.get()));
  try {
    (void)mj_stackAlloc(data.get(), 1 << 30);  // more than the arena: mju_error
    FAIL() << "expected a MujocoError";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("MuJoCo:"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists("MUJOCO_LOG.TXT"));
}

TEST_F(ScratchAssets, AFullContactBufferFailsTheRunNamingTheFix) {
  // six boxes resting on the table, room for two contacts
  std::string boxes;
  for (int i = 0; i < 6; ++i) {
    boxes += "<body pos='0.5 " + std::to_string(-0.25 + 0.1 * i) +
             " 0.03'><freejoint/><geom type='box' size='0.02 0.02 0.02'/></body>";
  }
  MujocoPhysics::Params p;
  p.scene = scene("crowded.xml", std::string(kHead) + "<size nconmax='2' njmax='50'/>" +
                                     "<include file='tasks/table.xml'/>" +
                                     "<include file='robots/panda.xml'/><worldbody>" + boxes +
                                     "</worldbody></mujoco>");
  auto h = testing::SystemHarness::of<MujocoPhysics>(p);
  try {
    h.run();
    FAIL() << "expected the overflow to stop the run";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("contact buffer is full (nconmax 2)"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("raise <size nconmax>"), std::string::npos);
  }
  p.fail_on_overflow = false;  // counted instead
  auto counted = testing::SystemHarness::of<MujocoPhysics>(p);
  counted.run();
  const int overflowed = counted.component<PhysicsStatus>(0).overflow_substeps;
  EXPECT_GT(overflowed, 0);
  EXPECT_LE(overflowed, 50);
}

TEST_F(ScratchAssets, AnUnstableStepFailsTheRunInsteadOfResettingTheEntity) {
  MujocoPhysics::Params p;
  p.scene = "tasks/reach.xml";
  auto h = testing::SystemHarness::of<MujocoPhysics>(p);
  h.run();
  h.component<SimState>(0).data->qvel[0] = 1e300;  // blows up in the next substep
  try {
    h.run();
    FAIL() << "expected the run to stop";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("became unstable"), std::string::npos) << e.what();
  }
}

TEST_F(ScratchAssets, PeakArmOnTableForceIsTrackedOverTheSubsteps) {
  MujocoPhysics::Params p;
  p.scene = "tasks/reach.xml";
  auto h = testing::SystemHarness::of<MujocoPhysics>(p);
  const mjData* d = h.component<SimState>(0).data.get();
  const int site = h.resource<MujocoScene>().robot.tcp_site;
  ImpedanceTarget& target = h.component<ImpedanceTarget>(0);
  target.position = {d->site_xpos[3 * site], d->site_xpos[3 * site + 1], -0.05};  // into the table
  mju_mat2Quat(target.orientation.data(), d->site_xmat + 9 * site);
  target.active = true;
  double peak = 0.0;
  for (int t = 0; t < 15; ++t) {
    h.run();
    peak = std::max(peak, h.component<PhysicsStatus>(0).max_table_force);
  }
  EXPECT_GT(peak, 5.0);
  p.table_geom = "";
  auto untracked = testing::SystemHarness::of<MujocoPhysics>(p);
  untracked.run();
  EXPECT_EQ(untracked.component<PhysicsStatus>(0).max_table_force, 0.0);
  p.table_geom = "desk";
  EXPECT_THROW(MujocoPhysics{p}, std::invalid_argument);
}

TEST_F(ScratchAssets, EveryEntityGetsItsOwnDataAtHome) {
  MujocoPhysics::Params p;
  p.scene = "tasks/reach.xml";
  auto h = testing::SystemHarness::of<MujocoPhysics>(p, 3);
  const MujocoScene& scene = h.resource<MujocoScene>();
  EXPECT_EQ(scene.substeps, 50);
  EXPECT_DOUBLE_EQ(scene.control_dt, 0.1);
  EXPECT_NE(h.component<SimState>(0).data.get(), h.component<SimState>(1).data.get());
  const mjData* d = h.component<SimState>(2).data.get();
  EXPECT_NEAR(d->site_xpos[3 * scene.robot.tcp_site + 0], 0.3076, 1e-3);
  EXPECT_NEAR(d->site_xpos[3 * scene.robot.tcp_site + 2], 0.4896, 1e-3);
  h.run();
  EXPECT_NEAR(h.component<SimState>(0).data->time, 0.1, 1e-9);
}

}  // namespace
}  // namespace ohprl
